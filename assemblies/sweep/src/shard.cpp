// rollbench sweep — shards, their merge and the Slurm job-array script (shard.hpp).
#include "rollbench/sweep/shard.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rollbench/sweep/runner.hpp"

namespace rollbench::sweep {

std::string CaseSelection::describe() const {
  if (shard_n > 0) return "shard " + std::to_string(shard_k) + "/" + std::to_string(shard_n);
  if (!origin.empty()) return "case list " + origin.substr(origin.find(' ') + 1);
  return "the whole plan";
}

CaseSelection parse_shard(std::string_view text) {
  const std::string v(text);
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("--shard '" + v + "' is not allowed: " + why +
                                 "; allowed: K/N with integers 1 <= K <= N (shard K of N, e.g. --shard 1/4)");
  };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw bad("no '/' between K and N");
  auto integer = [&](std::string_view s, const char* name) {
    int x = 0;
    const auto* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, x);
    if (s.empty() || r.ec != std::errc() || r.ptr != end) throw bad(std::string(name) + " is not a whole number");
    return x;
  };
  CaseSelection s;
  s.shard_k = integer(text.substr(0, slash), "K");
  s.shard_n = integer(text.substr(slash + 1), "N");
  if (s.shard_n < 1) throw bad("N must be at least 1");
  if (s.shard_k < 1 || s.shard_k > s.shard_n) throw bad("K must be between 1 and N");
  s.origin = "--shard " + v;
  return s;
}

CaseSelection read_case_list(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("--cases '" + file.string() + "': cannot read the file");
  CaseSelection s;
  s.origin = "--cases " + file.string();
  std::map<std::string, int> seen;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const std::string id = line.substr(b, line.find_last_not_of(" \t\r") + 1 - b);
    if (const auto it = seen.find(id); it != seen.end())
      throw std::invalid_argument("--cases '" + file.string() + "' line " + std::to_string(n) + ": case '" + id +
                                  "' is listed twice (first on line " + std::to_string(it->second) +
                                  "); allowed: each case id once");
    seen.emplace(id, n);
    s.ids.push_back(id);
  }
  if (s.ids.empty())
    throw std::invalid_argument("--cases '" + file.string() +
                                "' lists no case id; allowed: one id per line, as `rollbench sweep --list-cases` prints");
  return s;
}

std::vector<CaseSpec> select_cases(const std::vector<CaseSpec>& plan_cases, const CaseSelection& s) {
  const std::size_t n = plan_cases.size();
  if (s.shard_n > 0) {
    if (static_cast<std::size_t>(s.shard_n) > n)
      throw std::invalid_argument(s.origin + " is not allowed: N = " + std::to_string(s.shard_n) + " exceeds the plan's " +
                                  std::to_string(n) + " cases, so some shards would hold none; allowed: 1 <= K <= N <= " +
                                  std::to_string(n));
    std::vector<CaseSpec> out;
    for (std::size_t i = 0; i < n; ++i)
      if (i % static_cast<std::size_t>(s.shard_n) == static_cast<std::size_t>(s.shard_k - 1)) out.push_back(plan_cases[i]);
    return out;
  }
  if (s.origin.empty()) return plan_cases;
  std::set<std::string> wanted(s.ids.begin(), s.ids.end());
  std::vector<CaseSpec> out;
  for (const auto& c : plan_cases)
    if (wanted.erase(c.id())) out.push_back(c);
  if (!wanted.empty()) {
    // name them in file order
    std::string list;
    for (const auto& id : s.ids)
      if (wanted.count(id)) list += (list.empty() ? "'" : ", '") + id + "'";
    throw std::invalid_argument(s.origin + ": " + list + (wanted.size() == 1 ? " is not a case" : " are not cases") +
                                " of this plan; allowed: the " + std::to_string(n) +
                                " ids that `rollbench sweep --list-cases` prints with the same --preset and --models");
  }
  return out;
}

namespace {

std::vector<std::string> ids_of(const std::vector<CaseSpec>& cases) {
  std::vector<std::string> v;
  for (const auto& c : cases) v.push_back(c.id());
  return v;
}

}  // namespace

void write_selection_record(const fs::path& out, const CaseSelection& s, const std::vector<CaseSpec>& selected) {
  const fs::path f = out / kSelectionRecord;
  if (s.all()) {
    fs::remove(f);
    return;
  }
  nlohmann::ordered_json j;
  j["selection"] = s.describe();
  j["cases"] = ids_of(selected);
  write_file_atomic(f, j.dump(2) + "\n");
}

void check_selection_record(const fs::path& out, const CaseSelection& s, const std::vector<CaseSpec>& selected) {
  const fs::path f = out / kSelectionRecord;
  std::string recorded = "the whole plan";
  std::vector<std::string> recorded_ids;
  bool whole = true;
  if (fs::exists(f)) {
    const auto j = read_json_file(f);
    recorded = j.at("selection").get<std::string>();
    recorded_ids = j.at("cases").get<std::vector<std::string>>();
    whole = false;
  }
  const bool same = whole ? s.all() : (!s.all() && recorded_ids == ids_of(selected));
  if (!same)
    throw std::invalid_argument("cannot resume: the sweep in '" + out.string() + "' was started for " + recorded +
                                " and " + s.describe() + " was asked now (" + std::string(kSelectionRecord) +
                                "); resume with the same --shard or --cases, or choose another --out");
}

namespace {

// The first line where two texts differ, for messages.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int n = 1;; ++n) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "they differ only in line endings";
    if (!ga || !gb || la != lb)
      return "first difference on line " + std::to_string(n) + ": '" + (ga ? la : "<end>") + "' against '" +
             (gb ? lb : "<end>") + "'";
  }
}

bool is_temporary(const fs::path& f) { return f.extension() == ".tmp"; }

// The files of a finished case folder, by name (temporaries left by an interrupted write skipped).
std::map<std::string, fs::path> case_files(const fs::path& dir) {
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && !is_temporary(e.path())) out[e.path().filename().string()] = e.path();
  return out;
}

// result.json without its wall-clock time, the one field that depends on the machine and its
// load rather than on (plan, case, sample).
std::string result_without_wall_time(const fs::path& f) {
  auto j = read_json_file(f);
  j.erase("wall_seconds");
  return j.dump(2);
}

// "" if the two finished case folders are the same case result, else what differs.
std::string case_conflict(const fs::path& a, const fs::path& b) {
  const auto fa = case_files(a), fb = case_files(b);
  for (const auto& [name, pa] : fa) {
    const auto it = fb.find(name);
    if (it == fb.end()) return "'" + (b / name).string() + "' is missing (present in '" + a.string() + "')";
    const bool equal = name == "result.json" ? result_without_wall_time(pa) == result_without_wall_time(it->second)
                                             : read_file(pa) == read_file(it->second);
    if (!equal)
      return "'" + pa.string() + "' and '" + it->second.string() + "' differ" +
             (name == "result.json" ? " (in fields other than wall_seconds)" : " byte-wise");
  }
  for (const auto& [name, pb] : fb)
    if (!fa.count(name)) return "'" + (a / name).string() + "' is missing (present in '" + b.string() + "')";
  return "";
}

void copy_file_atomic(const fs::path& from, const fs::path& to) { write_file_atomic(to, read_file(from)); }

}  // namespace

MergeSummary merge_shards(const Preset& p, const fs::path& out, const std::vector<fs::path>& sources) {
  validate(p);
  if (sources.empty()) throw std::invalid_argument("merge: no shard folders given; allowed: one or more sweep folders");
  if (out.empty()) throw std::invalid_argument("merge: no output folder given (--out)");
  const std::string plan = plan_json(p);

  // 1. every source is a sweep folder of the same plan, and that plan is the one asked for
  for (const auto& s : sources) {
    if (!fs::is_directory(s)) throw std::invalid_argument("merge: shard folder '" + s.string() + "' does not exist");
    if (!fs::is_regular_file(s / "plan.json"))
      throw std::invalid_argument("merge: '" + s.string() + "' holds no sweep (no plan.json)");
    if (fs::exists(out) && fs::equivalent(s, out))
      throw std::invalid_argument("merge: the output folder '" + out.string() + "' is also given as a shard; choose another --out");
  }
  const std::string first = read_file(sources.front() / "plan.json");
  for (std::size_t i = 1; i < sources.size(); ++i) {
    const std::string other = read_file(sources[i] / "plan.json");
    if (other != first)
      throw std::invalid_argument("merge: '" + (sources[i] / "plan.json").string() + "' differs from '" +
                                  (sources.front() / "plan.json").string() + "' (" + first_difference(first, other) +
                                  "); allowed: shards of one sweep, all run with the same --preset and --models");
  }
  if (first != plan)
    throw std::invalid_argument("merge: the shards' plan.json is not the plan of --preset '" + p.name +
                                "' with these --models (" + first_difference(plan, first) +
                                "); pass the --preset and --models the shards were run with");

  // 2. the output: absent, empty, or a sweep folder (not a shard) of the same plan
  if (fs::exists(out) && !fs::is_directory(out))
    throw std::invalid_argument("merge: output '" + out.string() + "' exists and is not a folder");
  // one process per sweep folder: a running sweep or merge into `out` is refused (a new `out` is
  // locked when it is created, in step 4: a refused merge leaves no folder behind)
  std::optional<FolderLock> lock;
  if (fs::exists(out)) lock.emplace(out);
  bool out_has_plan = false;
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw std::invalid_argument("merge: output '" + out.string() + "' exists and is not a folder");
    if (fs::exists(out / kSelectionRecord))
      throw std::invalid_argument("merge: output '" + out.string() + "' is a shard folder (it holds " +
                                  std::string(kSelectionRecord) + "); merge into a folder of the whole sweep");
    if (fs::exists(out / "plan.json")) {
      const std::string o = read_file(out / "plan.json");
      if (o != plan)
        throw std::invalid_argument("merge: output '" + out.string() + "' holds the sweep of another plan (" +
                                    first_difference(plan, o) + "); choose another --out");
      out_has_plan = true;
    } else if (!fs::is_empty(out)) {
      throw std::invalid_argument("merge: output '" + out.string() +
                                  "' is a non-empty folder that holds no sweep (no plan.json); allowed: a new or empty "
                                  "folder, or an earlier merge of the same plan");
    }
  }

  // 3. plan every copy and find every conflict before touching anything
  MergeSummary sum;
  const auto cases = enumerate_cases(p);
  sum.cases_total = cases.size();
  std::vector<std::string> conflicts;
  struct Copy {
    fs::path from, to;
  };
  std::vector<std::pair<CaseSpec, fs::path>> case_copies;  // case, source folder
  std::vector<Copy> sample_copies;
  std::set<std::string> plan_ids;
  for (const auto& c : cases) {
    plan_ids.insert(c.id());
    std::optional<fs::path> kept;  // the copy that ends up in the output
    if (case_finished(out, c)) kept = case_dir(out, c);
    for (const auto& s : sources) {
      if (!case_finished(s, c)) {
        if (fs::exists(case_dir(s, c)))
          sum.notes.push_back("'" + case_dir(s, c).string() + "' is not finished (no result.json): not copied");
        continue;
      }
      if (!kept) {
        kept = case_dir(s, c);
        case_copies.emplace_back(c, s);
        continue;
      }
      const std::string why = case_conflict(*kept, case_dir(s, c));
      if (why.empty())
        ++sum.duplicates;
      else
        conflicts.push_back("case " + c.id() + ": " + why);
    }
    if (kept)
      ++sum.cases_present;
    else
      sum.missing.push_back(c.id());
  }
  std::set<std::string> sample_names;
  for (const auto& c : cases) sample_names.insert(c.sample_id() + ".sample");
  for (const auto& name : sample_names) {
    std::optional<fs::path> kept;
    if (fs::is_regular_file(out / "samples" / name)) kept = out / "samples" / name;
    for (const auto& s : sources) {
      const fs::path f = s / "samples" / name;
      if (!fs::is_regular_file(f)) continue;
      if (!kept) {
        kept = f;
        sample_copies.push_back({f, out / "samples" / name});
      } else if (read_file(*kept) != read_file(f)) {
        conflicts.push_back("sample " + name + ": '" + kept->string() + "' and '" + f.string() + "' differ byte-wise");
      }
    }
  }
  for (const auto& s : sources) {
    if (fs::is_directory(s / "cases"))
      for (const auto& e : fs::directory_iterator(s / "cases"))
        if (!plan_ids.count(e.path().filename().string()))
          sum.notes.push_back("'" + e.path().string() + "' is not a case of the plan: ignored");
    if (fs::is_directory(s / "samples"))
      for (const auto& e : fs::directory_iterator(s / "samples"))
        if (!sample_names.count(e.path().filename().string()) && !is_temporary(e.path()))
          sum.notes.push_back("'" + e.path().string() + "' is not a sample of the plan: ignored");
  }
  if (!conflicts.empty()) {
    std::string msg = "merge refused, nothing copied: " + std::to_string(conflicts.size()) +
                      " conflicting duplicate(s) (the same case or sample with different contents):";
    for (const auto& c : conflicts) msg += "\n  " + c;
    throw std::runtime_error(msg);
  }

  // 4. copy: plan.json first, then samples, then each case with its result.json last
  if (!lock) lock.emplace(out);  // creates it
  if (!out_has_plan) write_file_atomic(out / "plan.json", plan);
  for (const auto& c : sample_copies) {
    fs::create_directories(c.to.parent_path());
    copy_file_atomic(c.from, c.to);
    ++sum.samples_copied;
  }
  for (const auto& [c, src] : case_copies) {
    const fs::path to = case_dir(out, c);
    fs::remove_all(to);  // an unfinished folder of an interrupted earlier merge or run
    fs::create_directories(to);
    const auto files = case_files(case_dir(src, c));
    for (const auto& [name, from] : files)
      if (name != "result.json") copy_file_atomic(from, to / name);
    copy_file_atomic(files.at("result.json"), to / "result.json");
    ++sum.cases_copied;
  }
  return sum;
}

std::string shell_quote(std::string_view w) {
  const bool safe = !w.empty() && std::all_of(w.begin(), w.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || std::string_view("_-./,:=+@%").find(ch) != std::string_view::npos;
  });
  if (safe) return std::string(w);
  std::string q = "'";
  for (char ch : w) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string slurm_script(const SlurmScript& s, std::size_t n_cases) {
  if (s.shards < 1 || static_cast<std::size_t>(s.shards) > n_cases)
    throw std::invalid_argument("--emit-slurm " + std::to_string(s.shards) + " is not allowed: the number of shards N must be " +
                                "between 1 and the plan's " + std::to_string(n_cases) + " cases");
  if (s.jobs < 1) throw std::invalid_argument("--jobs " + std::to_string(s.jobs) + " is not allowed: at least 1");
  std::string plan_words = "--preset " + shell_quote(s.preset), models;
  for (const auto& m : s.models) models += (models.empty() ? "" : ",") + m;
  if (!models.empty()) plan_words += " --models " + shell_quote(models);
  const std::string n = std::to_string(s.shards), jobs = std::to_string(s.jobs);
  const std::string name = "rollbench-" + s.preset;
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# rollbench sweep (" << plan_words << ") as a Slurm job array of " << n << " shards over " << n_cases
    << " cases:\n"
    << "# shard K runs the cases whose index i in `rollbench sweep " << plan_words << " --list-cases`\n"
    << "# satisfies i mod " << n << " = K - 1. Generated by `rollbench sweep " << plan_words << " --emit-slurm " << n
    << " --out " << shell_quote(s.out.string()) << "`.\n"
    << "#\n"
    << "# Submit with:  sbatch THIS_FILE\n"
    << "# Task K runs `rollbench sweep --shard K/" << n << " --resume` into OUT/shards/K; a requeued or resubmitted\n"
    << "# task keeps the cases it finished. The task with the lowest index submits the merge\n"
    << "# (`rollbench merge` into OUT/sweep) as a job that starts once every task of the array has ended\n"
    << "# (afterany): the merge copies what is finished, names any case still missing and then fails, so a\n"
    << "# failed shard shows in the merge's log. Rerun shard K with `sbatch --array=K THIS_FILE` (that submits\n"
    << "# a new merge after it). If your site does not let a job submit jobs, delete the sbatch line below and\n"
    << "# submit the merge by hand: sbatch --dependency=afterany:<array job id> --wrap '<the merge command>'.\n"
    << "# Afterwards, on any machine: rollbench report --resume " << plan_words << " --out OUT\n"
    << "# reads the merged sweep in OUT/sweep and computes no case.\n"
    << "#SBATCH --job-name=" << name << "\n"
    << "#SBATCH --array=1-" << n << "\n"
    << "#SBATCH --cpus-per-task=" << jobs << "\n"
    << "#SBATCH --output=" << name << "-%A_%a.log\n"
    << "# add your site's lines here, e.g. #SBATCH --partition=..., #SBATCH --time=..., #SBATCH --account=...\n"
    << "set -euo pipefail\n"
    << "rollbench=${ROLLBENCH:-" << shell_quote(s.rollbench) << "}\n"
    << "out=" << shell_quote(s.out.string()) << "\n"
    << "plan=(" << plan_words << ")\n"
    << "n=" << n << "\n"
    << "k=${SLURM_ARRAY_TASK_ID:?this script is a Slurm job array: submit it with sbatch}\n"
    << "mkdir -p \"$out/shards\"\n"
    << "# once per array job, also when tasks are requeued\n"
    << "if [[ $k == \"${SLURM_ARRAY_TASK_MIN:-1}\" ]] && mkdir \"$out/shards/.merge-submitted-${SLURM_ARRAY_JOB_ID:?}\" 2>/dev/null; then\n"
    << "  merge=\"$(printf '%q ' \"$rollbench\" merge \"${plan[@]}\" --out \"$out/sweep\")\"\n"
    << "  for ((i = 1; i <= n; ++i)); do merge+=\"$(printf '%q ' \"$out/shards/$i\")\"; done\n"
    << "  sbatch --job-name=" << name << "-merge --dependency=\"afterany:$SLURM_ARRAY_JOB_ID\" \\\n"
    << "         --output=" << name << "-merge-%j.log --wrap=\"$merge\"\n"
    << "fi\n"
    << "exec \"$rollbench\" sweep \"${plan[@]}\" --shard \"$k/$n\" --out \"$out/shards/$k\" --resume \\\n"
    << "     --jobs \"${SLURM_CPUS_PER_TASK:-" << jobs << "}\"\n";
  return o.str();
}

}  // namespace rollbench::sweep
