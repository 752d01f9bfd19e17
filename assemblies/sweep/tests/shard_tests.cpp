// rollbench sweep — tests of shards and their merge (shard.hpp; ctest label `assemblies`).
//
// What is checked: --shard and --cases are refused with the option, the value and what is
// allowed; the shards of any N partition the plan in the i mod N rule; a shard runs only its
// cases and the samples they need, and --resume keeps its selection; merging the shards gives
// the unsharded sweep folder file for file; conflicting duplicates, other plans and foreign
// output folders are refused before anything is copied; an incomplete merge names what is
// missing; the Slurm script runs shard K of N. The sweep is driven by a synthetic backend
// (deterministic files, no physics): what is tested is the bookkeeping. The real solver through
// GNU parallel is the ctest `sweep_shards` (shard_test.sh).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <set>

#include "rollbench/sweep/io.hpp"
#include "rollbench/sweep/plan.hpp"
#include "rollbench/sweep/runner.hpp"
#include "rollbench/sweep/shard.hpp"

namespace rs = rollbench::sweep;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rollbench_shard_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Files that depend only on (plan, case, sample), as the solver's do. Not physics.
class FileBackend final : public rs::CaseBackend {
 public:
  std::atomic<int> runs{0};
  std::set<std::string> samples, ran;
  std::mutex m;

  std::string name() const override { return "synthetic (test double)"; }
  void prepare_sample(const rs::Preset&, const rs::InitialState& s, const rs::SizeDistribution& d, int,
                      const fs::path& file) override {
    {
      std::lock_guard lk(m);
      samples.insert(s.name + "_" + d.name);
    }
    rs::write_file_atomic(file, "synthetic sample " + s.name + " " + d.name + "\n");
  }
  rs::CaseOutcome run_case(const rs::Preset& p, const rs::CaseSpec& c, const fs::path& sample_file,
                           const fs::path& snapshot, const std::function<void(double)>&) override {
    ++runs;
    {
      std::lock_guard lk(m);
      ran.insert(c.id());
    }
    EXPECT_TRUE(fs::exists(sample_file)) << sample_file;
    rs::CaseOutcome o;
    for (int k = 0; k <= p.curve_points; ++k) {
      rs::CurveRow r;
      r.step = k * 10;
      r.gamma = p.strain_max * k / p.curve_points;
      r.tau_over_p = 0.3 * (1 - std::exp(-r.gamma / 0.01)) * (1 + c.inertial_number) + 0.01 * c.rate_index;
      o.curve.push_back(r);
    }
    rs::write_file_atomic(snapshot, "ITEM: TIMESTEP\n" + c.id() + "\n");
    o.steps = 10LL * p.curve_points;
    o.wall_seconds = 0.01;
    o.n_particles = p.n_particles;
    return o;
  }
};

// tiny with both size distributions: 2 models x 1 state x 2 psds x 2 rates = 8 cases, 2 samples
rs::Preset plan() { return rs::make_preset("tiny"); }

rs::SweepOptions opts(const fs::path& out, bool resume = false, rs::CaseSelection s = {}) {
  rs::SweepOptions o;
  o.out = out;
  o.resume = resume;
  o.quiet = true;
  o.selection = std::move(s);
  return o;
}

void expect_refused(const std::function<void()>& f, const std::vector<std::string>& words) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected an error naming: " << ::testing::PrintToString(words);
  } catch (const std::exception& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << "'" << w << "' not in: " << e.what();
  }
}

// Every regular file under `dir`, relative path → contents.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = rs::read_file(e.path());
  return out;
}

void replace_in_file(const fs::path& f, const std::string& from, const std::string& to) {
  std::string s = rs::read_file(f);
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << f;
  s.replace(at, from.size(), to);
  std::ofstream(f, std::ios::binary | std::ios::trunc) << s;
}

}  // namespace

TEST(ShardSelection, BadShardNamesOptionValueAndAllowed) {
  for (const char* bad : {"0/2", "3/2", "1/0", "x", "1/2/3", "-1/2", " 1/2", "1/", "/2", "1.5/2"})
    expect_refused([&] { rs::parse_shard(bad); }, {"--shard", std::string("'") + bad + "'", "allowed", "1 <= K <= N"});
  const auto s = rs::parse_shard("2/4");
  EXPECT_EQ(s.shard_k, 2);
  EXPECT_EQ(s.shard_n, 4);
  EXPECT_EQ(s.describe(), "shard 2/4");
  // N above the number of cases: refused with the count
  const auto cases = rs::enumerate_cases(plan());
  expect_refused([&] { rs::select_cases(cases, rs::parse_shard("1/9")); }, {"--shard 1/9", "8 cases", "N <= 8"});
}

TEST(ShardSelection, ShardsOfEveryNPartitionThePlanByIndexModN) {
  for (const char* preset : {"tiny", "quick"}) {
    const auto cases = rs::enumerate_cases(rs::make_preset(preset));
    for (std::size_t n = 1; n <= cases.size(); ++n) {
      std::vector<int> owner(cases.size(), 0);
      for (std::size_t k = 1; k <= n; ++k) {
        const auto sel = rs::select_cases(cases, rs::parse_shard(std::to_string(k) + "/" + std::to_string(n)));
        std::size_t last = 0;
        for (const auto& c : sel) {
          std::size_t i = 0;
          while (cases[i].id() != c.id()) ++i;
          EXPECT_EQ(i % n, k - 1) << preset << " shard " << k << "/" << n << ": " << c.id();
          EXPECT_TRUE(i >= last) << "not in plan order";
          last = i;
          ++owner[i];
        }
      }
      for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(owner[i], 1) << preset << " N=" << n << " case " << i;
    }
  }
}

TEST(ShardSelection, CaseListRunsNamedCasesInPlanOrderAndRefusesBadLists) {
  const auto dir = fresh_dir("list");
  fs::create_directories(dir);
  const auto cases = rs::enumerate_cases(plan());
  {
    std::ofstream f(dir / "ok.txt");
    f << "# two cases, in reverse order, CRLF and blanks\r\n\n  " << cases[5].id() << "  \r\n" << cases[1].id() << "\n";
  }
  const auto sel = rs::select_cases(cases, rs::read_case_list(dir / "ok.txt"));
  ASSERT_EQ(sel.size(), 2u);
  EXPECT_EQ(sel[0].id(), cases[1].id());
  EXPECT_EQ(sel[1].id(), cases[5].id());
  { std::ofstream(dir / "unknown.txt") << cases[0].id() << "\nno_such_case\n"; }
  expect_refused([&] { rs::select_cases(cases, rs::read_case_list(dir / "unknown.txt")); },
                 {"--cases", "'no_such_case'", "not a case", "--list-cases"});
  { std::ofstream(dir / "twice.txt") << cases[0].id() << "\n" << cases[0].id() << "\n"; }
  expect_refused([&] { rs::read_case_list(dir / "twice.txt"); }, {"twice.txt", "line 2", "listed twice", "line 1"});
  { std::ofstream(dir / "empty.txt") << "# nothing\n"; }
  expect_refused([&] { rs::read_case_list(dir / "empty.txt"); }, {"empty.txt", "no case id"});
  expect_refused([&] { rs::read_case_list(dir / "absent.txt"); }, {"absent.txt", "cannot read"});
  fs::remove_all(dir);
}

TEST(ShardRun, RunsOnlyItsCasesAndSamplesAndResumeKeepsTheSelection) {
  const auto dir = fresh_dir("run");
  const auto p = plan();
  const auto cases = rs::enumerate_cases(p);
  // shard 1/4 of 8: indices 0 and 4, both on the narrow packing
  {
    FileBackend b;
    const auto s = rs::run_sweep(p, opts(dir, false, rs::parse_shard("1/4")), b);
    EXPECT_EQ(b.ran, (std::set<std::string>{cases[0].id(), cases[4].id()}));
    EXPECT_EQ(b.samples, (std::set<std::string>{cases[0].sample_id()})) << "a sample no case of the shard needs was prepared";
    EXPECT_EQ(s.cases.size(), 2u);
    EXPECT_FALSE(fs::exists(dir / "samples" / (cases[2].sample_id() + ".sample")));
    EXPECT_TRUE(fs::exists(dir / rs::kSelectionRecord));
  }
  fs::remove(rs::case_dir(dir, cases[4]) / "result.json");  // interrupted
  {
    FileBackend b;
    const auto s = rs::run_sweep(p, opts(dir, true, rs::parse_shard("1/4")), b);
    EXPECT_EQ(b.ran, (std::set<std::string>{cases[4].id()})) << "resume within a shard runs its unfinished case only";
    EXPECT_EQ(s.reused, 1);
  }
  FileBackend b;
  expect_refused([&] { rs::run_sweep(p, opts(dir, true), b); }, {"cannot resume", "shard 1/4", "the whole plan"});
  expect_refused([&] { rs::run_sweep(p, opts(dir, true, rs::parse_shard("2/4")), b); }, {"shard 1/4", "shard 2/4"});
  EXPECT_EQ(b.runs.load(), 0);
  // a case list naming the same cases is the same selection
  { std::ofstream(dir.string() + ".txt") << cases[4].id() << "\n" << cases[0].id() << "\n"; }
  rs::run_sweep(p, opts(dir, true, rs::read_case_list(dir.string() + ".txt")), b);
  EXPECT_EQ(b.runs.load(), 0);
  // an unsharded folder refuses to be resumed as a shard; a fresh unsharded run drops the record
  rs::run_sweep(p, opts(dir), b);
  EXPECT_FALSE(fs::exists(dir / rs::kSelectionRecord));
  expect_refused([&] { rs::run_sweep(p, opts(dir, true, rs::parse_shard("1/4")), b); }, {"the whole plan", "shard 1/4"});
  fs::remove_all(dir);
  fs::remove(dir.string() + ".txt");
}

TEST(ShardMerge, ThreeShardsMergeIntoTheUnshardedFolderFileForFile) {
  const auto dir = fresh_dir("merge");
  const auto p = plan();
  FileBackend b;
  rs::run_sweep(p, opts(dir / "full"), b);
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(dir / (std::to_string(k) + "_shard"));
    rs::run_sweep(p, opts(shards.back(), false, rs::parse_shard(std::to_string(k) + "/3")), b);
  }
  const auto m = rs::merge_shards(p, dir / "merged", shards);
  EXPECT_EQ(m.cases_total, 8u);
  EXPECT_EQ(m.cases_copied, 8u);
  EXPECT_EQ(m.duplicates, 0u);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(m.samples_copied, 2u);  // each shard prepared both; identical, kept once
  // the backend's wall time is fixed, so here even result.json is byte-identical
  EXPECT_EQ(tree(dir / "merged"), tree(dir / "full"));
  // the merged folder is a finished sweep: --resume computes nothing
  FileBackend r;
  const auto s = rs::run_sweep(p, opts(dir / "merged", true), r);
  EXPECT_EQ(r.runs.load(), 0);
  EXPECT_EQ(s.reused, 8);
  // merging again (or an overlapping set) only finds identical duplicates
  const auto again = rs::merge_shards(p, dir / "merged", {shards[0], dir / "full"});
  EXPECT_EQ(again.cases_copied, 0u);
  EXPECT_EQ(again.duplicates, 8u + 3u);
  fs::remove_all(dir);
}

TEST(ShardMerge, ConflictingDuplicatesAreRefusedBeforeAnyCopyAndWallTimeIsNoConflict) {
  const auto dir = fresh_dir("conflict");
  const auto p = plan();
  const auto cases = rs::enumerate_cases(p);
  FileBackend b;
  rs::run_sweep(p, opts(dir / "a", false, rs::parse_shard("1/2")), b);
  rs::run_sweep(p, opts(dir / "b", false, rs::parse_shard("2/2")), b);
  fs::copy(dir / "a", dir / "a2", fs::copy_options::recursive);
  const fs::path res = rs::case_dir(dir / "a2", cases[0]) / "result.json";
  // only the wall-clock time differs: the same case, kept once
  replace_in_file(res, "\"wall_seconds\": 0.01", "\"wall_seconds\": 7.5");
  auto m = rs::merge_shards(p, dir / "m1", {dir / "a", dir / "a2", dir / "b"});
  EXPECT_EQ(m.duplicates, 4u);
  EXPECT_TRUE(m.missing.empty());
  EXPECT_EQ(rs::read_file(rs::case_dir(dir / "m1", cases[0]) / "result.json"),
            rs::read_file(rs::case_dir(dir / "a", cases[0]) / "result.json"))
      << "the first copy is kept";
  // any other field, a curve byte, or a sample byte: refused, naming both paths, nothing copied
  replace_in_file(res, "\"steps\": 300", "\"steps\": 301");
  const fs::path curve = rs::case_dir(dir / "a2", cases[2]) / "curve.csv";
  std::string c = rs::read_file(curve);
  c[c.size() - 2] = c[c.size() - 2] == '1' ? '2' : '1';
  std::ofstream(curve, std::ios::binary | std::ios::trunc) << c;
  replace_in_file(dir / "a2" / "samples" / (cases[0].sample_id() + ".sample"), "synthetic", "Synthetic");
  expect_refused([&] { rs::merge_shards(p, dir / "m2", {dir / "a", dir / "b", dir / "a2"}); },
                 {"nothing copied", "3 conflicting", (rs::case_dir(dir / "a", cases[0]) / "result.json").string(),
                  res.string(), "other than wall_seconds", curve.string(), "byte-wise",
                  (dir / "a2" / "samples" / (cases[0].sample_id() + ".sample")).string()});
  EXPECT_FALSE(fs::exists(dir / "m2"));
  // a conflict with what the output already holds is refused too
  expect_refused([&] { rs::merge_shards(p, dir / "m1", {dir / "a2"}); }, {(dir / "m1").string(), "conflicting"});
  fs::remove_all(dir);
}

TEST(ShardMerge, OtherPlansForeignOutputsAndIncompleteMerges) {
  const auto dir = fresh_dir("plans");
  const auto p = plan();
  FileBackend b;
  rs::run_sweep(p, opts(dir / "a", false, rs::parse_shard("1/2")), b);
  rs::run_sweep(p, opts(dir / "b", false, rs::parse_shard("2/2")), b);
  fs::copy(dir / "b", dir / "b_other", fs::copy_options::recursive);
  replace_in_file(dir / "b_other" / "plan.json", "\"mu\": 0.5", "\"mu\": 0.4");
  expect_refused([&] { rs::merge_shards(p, dir / "m", {dir / "a", dir / "b_other"}); },
                 {(dir / "b_other" / "plan.json").string(), "differs from", "line", "\"mu\": 0.4"});
  auto q = p;
  q.mu = 0.4;
  expect_refused([&] { rs::merge_shards(q, dir / "m", {dir / "a", dir / "b"}); }, {"--preset 'tiny'", "\"mu\": 0.4"});
  expect_refused([&] { rs::merge_shards(p, dir / "a", {dir / "a", dir / "b"}); }, {"also given as a shard"});
  expect_refused([&] { rs::merge_shards(p, dir / "m", {dir / "a", dir / "nowhere"}); }, {"nowhere", "does not exist"});
  expect_refused([&] { rs::merge_shards(p, dir / "m", {dir / "a", dir / "b" / "cases"}); }, {"no plan.json"});
  fs::create_directories(dir / "foreign");
  { std::ofstream(dir / "foreign" / "notes.txt") << "x"; }
  expect_refused([&] { rs::merge_shards(p, dir / "foreign", {dir / "a", dir / "b"}); }, {"foreign", "holds no sweep"});
  expect_refused([&] { rs::merge_shards(p, dir / "b", {dir / "a"}); }, {"is a shard folder", "shard.json"});
  EXPECT_FALSE(fs::exists(dir / "m"));
  // incomplete: shard 1 alone leaves shard 2's cases missing, named; the rest arrives later
  const auto cases = rs::enumerate_cases(p);
  const auto m1 = rs::merge_shards(p, dir / "m", {dir / "a"});
  ASSERT_EQ(m1.missing.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(m1.missing[i], cases[2 * i + 1].id());
  const auto m2 = rs::merge_shards(p, dir / "m", {dir / "b"});
  EXPECT_TRUE(m2.missing.empty());
  EXPECT_EQ(m2.cases_copied, 4u);
  EXPECT_EQ(m2.cases_present, 8u);
  fs::remove_all(dir);
}

TEST(ShardSlurm, ScriptIsAJobArrayOfNShardsWithADependentMerge) {
  const auto n = rs::enumerate_cases(plan()).size();
  rs::SlurmScript s{"/opt/rb/rollbench", "tiny", {"luding_spring", "epsd"}, "/scratch/my sweep", 3, 2};
  const auto t = rs::slurm_script(s, n);
  for (const char* want : {"#!/bin/bash\n", "\n#SBATCH --array=1-3\n", "\n#SBATCH --cpus-per-task=2\n",
                           "rollbench=${ROLLBENCH:-/opt/rb/rollbench}", "out='/scratch/my sweep'",
                           "plan=(--preset tiny --models luding_spring,epsd)", "--shard \"$k/$n\"",
                           "--out \"$out/shards/$k\" --resume", "--dependency=\"afterany:$SLURM_ARRAY_JOB_ID\"",
                           "merge \"${plan[@]}\" --out \"$out/sweep\""})
    EXPECT_NE(t.find(want), std::string::npos) << want << "\n" << t;
  for (int bad : {0, 9}) {
    s.shards = bad;
    expect_refused([&] { rs::slurm_script(s, n); }, {"--emit-slurm " + std::to_string(bad), "between 1 and", "8 cases"});
  }
  EXPECT_EQ(rs::shell_quote("a/b-c.d"), "a/b-c.d");
  EXPECT_EQ(rs::shell_quote("it's here"), "'it'\\''s here'");
  EXPECT_EQ(rs::shell_quote(""), "''");
}
