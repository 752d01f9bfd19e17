// rollbench — ctest `robustness` (assemblies): files the solver reads back cannot lie.
// A checkpoint and a sample file with one byte changed at any of many offsets, or cut short,
// are an InputError naming the file — never a run that resumes with other numbers, never a
// crash; the untouched files still load and resume (so the tests can fail both ways).
// The checksum and the content checks: assemblies/src/run_impl.hpp (checkpoint, format 09),
// assemblies/src/sample.cpp (sample file, format 2); assemblies/README.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <fstream>
#include <sstream>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"

using namespace rollbench;
using namespace rollbench::assemblies;

namespace {

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rollbench_robust_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
void write_all(const std::string& p, const std::string& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << b;
}

ModelSpec model() {
  ModelSpec m;
  m.normal_params = {{"k_n", 1e3}, {"e", 0.5}};
  m.tangential_params = {{"k_t", 500.0}, {"mu_s", 0.4}, {"mu_d", 0.4}};
  m.rolling = "luding_spring";
  m.rolling_params = {{"k_r", 250.0}, {"mu_r_s", 0.1}, {"mu_r_d", 0.1}};
  return m;
}

const Sample& sample() {
  static const Sample s = [] {
    PrepConfig c;
    c.dim = 2;
    c.n = 64;
    c.r_min = 0.8e-3;
    c.r_max = 1.2e-3;
    c.density = 2500;
    c.model = model();
    c.model.rolling = "none";
    c.model.rolling_params.clear();
    c.pressure = 1.0;
    c.seed = 5;
    return prepare_sample(c);
  }();
  return s;
}

CaseConfig shear() {
  CaseConfig c;
  c.inertial_number = 1e-2;
  c.strain_end = 0.02;
  c.output_interval = 0.01;
  c.model = model();
  return c;
}

// Offsets to change: every byte of the first 64, then 200 spread over the rest, the last 16.
std::vector<std::size_t> offsets(std::size_t size) {
  std::vector<std::size_t> o;
  for (std::size_t k = 0; k < std::min<std::size_t>(64, size); ++k) o.push_back(k);
  for (std::size_t k = 0; k < 200; ++k) o.push_back(64 + (size - 80) * k / 200);
  for (std::size_t k = size >= 16 ? size - 16 : 0; k < size; ++k) o.push_back(k);
  return o;
}

}  // namespace

TEST(RobustnessCheckpoint, EveryChangedByteIsAnError) {
  CaseConfig c = shear();
  const CaseResult full = run_case(sample(), c);
  ASSERT_EQ(full.status, CaseStatus::ok);
  c.checkpoint_path = tmp_path("ckpt");
  std::filesystem::remove(c.checkpoint_path);
  c.stop_after_steps = full.timing.steps / 2;
  ASSERT_EQ(run_case(sample(), c).status, CaseStatus::interrupted);
  c.stop_after_steps = 0;
  const std::string good = read_all(c.checkpoint_path);
  ASSERT_GT(good.size(), 1000u);

  int errors = 0, tried = 0;
  for (const std::size_t at : offsets(good.size())) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    write_all(c.checkpoint_path, bad);
    ++tried;
    try {
      const CaseResult r = run_case(sample(), c);
      ADD_FAILURE() << "checkpoint with byte " << at << " of " << good.size() << " changed resumed with status "
                    << to_string(r.status) << " and final tau/P " << r.rows.back().tau_over_p << " (uninterrupted "
                    << full.rows.back().tau_over_p << ")";
    } catch (const InputError& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find(c.checkpoint_path), std::string::npos) << e.what();
    }
  }
  for (const std::size_t len : {std::size_t{0}, std::size_t{7}, std::size_t{30}, good.size() / 2, good.size() - 1}) {
    write_all(c.checkpoint_path, good.substr(0, len));
    ++tried;
    try {
      (void)run_case(sample(), c);
      ADD_FAILURE() << "checkpoint cut to " << len << " bytes was accepted";
    } catch (const InputError& e) {
      ++errors;
    }
  }
  EXPECT_EQ(errors, tried);
  // the untouched checkpoint resumes to the uninterrupted run's rows
  write_all(c.checkpoint_path, good);
  const CaseResult resumed = run_case(sample(), c);
  std::filesystem::remove(c.checkpoint_path);
  ASSERT_EQ(resumed.status, CaseStatus::ok);
  ASSERT_EQ(resumed.rows.size(), full.rows.size());
  EXPECT_EQ(resumed.rows.back().tau_over_p, full.rows.back().tau_over_p);
  std::printf("checkpoint of %zu bytes: %d of %d changed or cut copies refused\n", good.size(), errors, tried);
}

// A checkpoint is a function of the trajectory alone: the same case stopped at the same step
// writes the same bytes, whatever the memory it was built in held before. (Before format 08 the
// laws' empty history states left padding in every pair's history: 13 767 of 163 111 bytes of a
// 400-disk checkpoint differed between two runs of one binary.) The heap is filled with a
// pattern and released between the runs, so bytes the solver never writes would differ.
TEST(RobustnessCheckpoint, SameStateSameBytes) {
  CaseConfig c = shear();
  c.stop_after_steps = 300;
  std::string bytes[2];
  for (int run = 0; run < 2; ++run) {
    if (run == 1) {
      std::vector<std::unique_ptr<unsigned char[]>> junk;
      for (int k = 0; k < 64; ++k) {
        junk.emplace_back(new unsigned char[1 << 16]);
        std::memset(junk.back().get(), 0xa5, 1 << 16);
      }
    }
    c.checkpoint_path = tmp_path("same" + std::to_string(run));
    std::filesystem::remove(c.checkpoint_path);
    ASSERT_EQ(run_case(sample(), c).status, CaseStatus::interrupted);
    bytes[run] = read_all(c.checkpoint_path);
    std::filesystem::remove(c.checkpoint_path);
  }
  ASSERT_GT(bytes[0].size(), 1000u);
  ASSERT_EQ(bytes[0].size(), bytes[1].size());
  std::size_t differ = 0, first = bytes[0].size();
  for (std::size_t k = 0; k < bytes[0].size(); ++k)
    if (bytes[0][k] != bytes[1][k]) first = std::min(first, k), ++differ;
  EXPECT_EQ(differ, 0u) << differ << " of " << bytes[0].size() << " bytes differ, the first at offset " << first;
}

TEST(RobustnessSample, EveryChangedByteIsAnError) {
  const std::string p = tmp_path("s.sample");
  sample().save(p);
  const std::string good = read_all(p);
  int errors = 0, tried = 0;
  for (const std::size_t at : offsets(good.size())) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    write_all(p, bad);
    ++tried;
    try {
      const Sample s = Sample::load(p);
      ADD_FAILURE() << "sample file with byte " << at << " of " << good.size() << " ('" << good[at] << "') changed was read ("
                    << s.size() << " particles)";
    } catch (const InputError& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
  for (const std::size_t len : {std::size_t{0}, std::size_t{20}, good.size() / 2, good.size() - 5, good.size() - 1}) {
    write_all(p, good.substr(0, len));
    ++tried;
    try {
      (void)Sample::load(p);
      ADD_FAILURE() << "sample file cut to " << len << " bytes was read";
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_EQ(errors, tried);
  write_all(p, good);
  const Sample back = Sample::load(p);
  std::filesystem::remove(p);
  ASSERT_EQ(back.size(), sample().size());
  EXPECT_EQ(back.x[7].x, sample().x[7].x);
  std::printf("sample file of %zu bytes: %d of %d changed or cut copies refused\n", good.size(), errors, tried);
}

// A version-1 sample file (no checksum: the committed results/seed000 samples) is still read,
// and its particle count must match its lines.
TEST(RobustnessSample, VersionOneCountsAreChecked) {
  const std::string p = tmp_path("v1.sample");
  sample().save(p);
  std::string t = read_all(p);
  t.replace(0, t.find('\n'), "rollbench-sample 1");
  const auto cs = t.rfind("checksum ");
  t.erase(cs, t.find('\n', cs) + 1 - cs);
  write_all(p, t);
  EXPECT_EQ(Sample::load(p).size(), sample().size());
  const std::string n = "particles " + std::to_string(sample().size());
  for (const std::string other : {"particles 63", "particles 65", "particles 6.4e1", "particles -1"}) {
    std::string bad = t;
    bad.replace(bad.find(n), n.size(), other);
    write_all(p, bad);
    EXPECT_THROW((void)Sample::load(p), InputError) << other;
  }
  std::filesystem::remove(p);
}
