// rollbench — `rollbench bench`: run the Google Benchmark suites (JSON via --benchmark_out), the
// race against LAMMPS and LIGGGHTS (benchmarks/race/race.py), and write a Markdown report whose
// tables come from that JSON and the race's CSV. Benchmarks measure; nothing here asserts.
//
// Units in the report: ns per contact evaluation, million particle-steps per second, GB/s
// (1e9 bytes/s), GFlop/s.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rollbench::bench {

struct BenchOptions {
  std::string out_dir = "out/bench";
  bool quick = false;         // short timings, small assemblies, quick race (a smoke run, not a measurement)
  bool race = false;          // also run the race (minutes; LAMMPS and LIGGGHTS from Debian)
  int race_pairs = 3;         // interleaved pairs per case and thread count
  std::string race_threads = "1,2";
  std::string bench_exe;      // the suites' binary (default: the one built with this tree)
  std::string race_script;    // race.py (default: the one in this source tree)
  std::string rollbench_exe;  // rollbench's race driver (default: rollbench_race built with this tree)
  std::string filter;         // extra --benchmark_filter (empty: all suites)
  int repetitions = 1;        // > 1: --benchmark_repetitions with random interleaving
};

// Runs what the options ask for and writes <out_dir>/report.md (and suites.json, race/...).
// Returns the report's path. Throws std::runtime_error when a suite cannot be run at all.
std::string run_bench(const BenchOptions& opt);

// Pure: the report's Markdown from the suites' JSON and the race's Markdown section (may be
// empty), with `race_note` saying where the race came from.
std::string render_report(const nlohmann::json& suites, const std::string& race_md, const std::string& race_note);

// Least-squares slope of log(y) against log(x): the scaling exponent of cost against N.
// Returns NaN with fewer than two distinct x.
double fit_exponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace rollbench::bench
