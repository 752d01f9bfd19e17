// `rollbench bench [--out DIR] [--quick] [--race]`: the Google Benchmark suites (JSON via
// --benchmark_out), optionally the race against LAMMPS and LIGGGHTS, and the Markdown report.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "rollbench/bench/report.hpp"

namespace rollbench::app {

void add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<bench::BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "run the benchmark suites (and the race) and write the bench report");
  cmd->add_option("--out", opt->out_dir, "output folder (report.md, suites.json, race/)")->capture_default_str();
  cmd->add_flag("--quick", opt->quick, "short timings and small assemblies: a smoke run, not a measurement");
  cmd->add_flag("--race", opt->race, "also run the race against LAMMPS and LIGGGHTS (several minutes)");
  cmd->add_option("--pairs", opt->race_pairs, "interleaved pairs per case and thread count in the race")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--threads", opt->race_threads, "thread counts of the race, comma separated")->capture_default_str();
  cmd->add_option("--repetitions", opt->repetitions,
                  "repetitions of every benchmark, interleaved in random order (medians in the report)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--filter", opt->filter, "regular expression selecting the suites' benchmarks");
  cmd->add_option("--bench-exe", opt->bench_exe, "the suites' binary (default: the one built with this tree)");
  cmd->callback([opt] {
    // every option checked here, before the suites run (the race's script gets only checked values)
    {
      std::string item;
      std::istringstream list(opt->race_threads);
      int n = 0;
      while (std::getline(list, item, ',')) {
        ++n;
        const bool digits = !item.empty() && item.size() <= 4 && item.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoi(item) < 1)
          throw CLI::ValidationError("--threads", "'" + opt->race_threads + "': item '" + item +
                                                      "' is not allowed; allowed a comma-separated list of whole numbers >= 1, e.g. 1,2");
      }
      if (n == 0 || opt->race_threads.back() == ',')
        throw CLI::ValidationError("--threads", "'" + opt->race_threads + "' is not allowed; allowed a comma-separated list of "
                                                                          "whole numbers >= 1, e.g. 1,2");
    }
    if (!opt->bench_exe.empty() && ::access(opt->bench_exe.c_str(), X_OK) != 0)
      throw CLI::ValidationError("--bench-exe", "'" + opt->bench_exe + "' is not an executable file; allowed the path of the suites' binary");
    bench::run_bench(*opt);
  });
}

}  // namespace rollbench::app
