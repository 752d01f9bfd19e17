// `rollbench report`: the main job. Runs the single-contact verification battery, the quick
// sweep, and writes one report folder (report.md, comparison.csv, plots, every CSV behind it).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "commands.hpp"
#include "rollbench/sweep/report.hpp"
#include "rollbench/sweep/solver_backend.hpp"
#include "rollbench/verification/battery.hpp"

namespace rollbench::app {

sweep::Preset sweep_preset(const std::string& preset, const std::vector<std::string>& models, int jobs);  // cmd_sweep.cpp

namespace {

template <class V>
std::string verdict_text(const V& v) {
  if constexpr (std::is_convertible_v<V, std::string>)
    return std::string(v);
  else
    return std::string(to_string(v));  // the battery's enum, by ADL
}

// Runs the battery, writes its outputs to dir, returns its records as the report reads them.
std::vector<sweep::BatteryRecord> run_battery_into(const std::filesystem::path& dir, std::string& note) {
  namespace ver = rollbench::verification;
  std::filesystem::create_directories(dir / "curves");
  ver::BatteryOptions opt;
  opt.curve_dir = (dir / "curves").string();
  const auto records = ver::run_battery(opt);
  ver::write_battery_outputs(records, dir.string());
  std::vector<sweep::BatteryRecord> out;
  for (const auto& r : records)
    out.push_back({r.law, r.protocol, r.figure, r.value, r.reference, r.error, verdict_text(r.verdict), r.headline});
  note = "Battery: " + std::to_string(out.size()) + " records (battery/).";
  return out;
}

// The decisive run is hours of computing: `rollbench report` does not repeat it but shows the
// committed one (results/seed000/, its RUN.md and verdict.md) after its own quick run, labelled.
void append_committed_decision(const std::filesystem::path& report_md) {
  const std::filesystem::path res = std::filesystem::path(ROLLBENCH_SOURCE_DIR) / "results" / "seed000";
  std::string add = "\n# Committed results of the decisive preset (not recomputed by this run)\n\n";
  if (!std::filesystem::exists(res / "verdict.md")) {
    add += "No committed decisive results in `" + res.string() +
           "` yet. Run `results/seed000/run.sh` (the decisive preset into results/seed000/sweep, resumable; README).\n";
  } else {
    add += "From `results/seed000/` (its sweep folder `sweep/`, of `rollbench sweep --preset decisive`), as committed; its "
           "provenance (command, commits, dates, machine, wall time) is in `results/seed000/RUN.md`. Figures are relative "
           "to that folder.\n\n";
    add += sweep::read_file(res / "verdict.md");
  }
  sweep::write_file_atomic(report_md, sweep::read_file(report_md) + add);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "the main job: verification battery + quick sweep -> report folder");
  static std::string out = "report", preset = "quick";
  static bool resume = false, quiet = false, no_battery = false;
  static int jobs = 0;
  cmd->add_option("--out", out, "report folder (default report/)");
  cmd->add_option("--preset", preset, "sweep preset (default quick)");
  cmd->add_option("--jobs", jobs, "sweep cases run concurrently (default 2)")->check(CLI::Range(1, 1024));
  cmd->add_flag("--resume", resume, "reuse the finished cases of an interrupted report run in the same folder");
  cmd->add_flag("--no-battery", no_battery, "skip the battery (its verdict columns read n/a)");
  cmd->add_flag("--quiet", quiet, "no progress lines");
  cmd->callback([] {
    using Clock = std::chrono::steady_clock;
    const std::filesystem::path dir = out;
    // every input checked before any work
    const sweep::Preset p = sweep_preset(preset, {}, jobs);
    auto backend = sweep::make_solver_backend();
    {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error("--out '" + dir.string() + "': cannot create the report folder: " +
                                 (ec ? ec.message() : std::string("a file of that name exists")) +
                                 "; allowed: a folder that exists or can be created");
    }

    sweep::ReportInputs in;
    in.out = dir;
    in.sweep_dir = dir / "sweep";
    const auto tb = Clock::now();
    if (no_battery) {
      in.battery_note = "Battery skipped (--no-battery): the objectivity and hysteresis columns read n/a.";
    } else {
      if (!quiet) std::fprintf(stderr, "[report] running the verification battery\n");
      in.battery = run_battery_into(dir / "battery", in.battery_note);
    }
    in.battery_wall_seconds = std::chrono::duration<double>(Clock::now() - tb).count();

    const auto summary = sweep::run_sweep(p, {in.sweep_dir, resume, quiet}, *backend);
    in.sweep_wall_seconds = summary.wall_seconds;
    in.sweep_computed = summary.computed;
    in.sweep_reused = summary.reused;
    const auto a = sweep::analyse_sweep(p, in.sweep_dir);
    const auto rows = sweep::write_report(a, in);
    append_committed_decision(dir / "report.md");
    std::printf("report written to %s/report.md (battery %.0f s, sweep %.0f s: %d computed, %d reused, %d failed)\n",
                out.c_str(), in.battery_wall_seconds, in.sweep_wall_seconds, summary.computed, summary.reused,
                summary.failed);
    std::printf("%-30s %-12s %-12s %8s %8s %8s\n", "model", "objectivity", "hysteresis", "R_narrow", "R_wide", "tau/P_ss");
    for (const auto& r : rows)
      std::printf("%-30s %-12s %-12s %8.3f %8.3f %8.3f\n", r.model.c_str(), r.objectivity.c_str(), r.hysteresis.c_str(),
                  r.rate_dependence_narrow, r.rate_dependence_wide, r.steady_stress_ratio);
  });
}

}  // namespace rollbench::app
