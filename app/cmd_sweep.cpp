// `rollbench sweep`: the shear-rate sweep of the rolling models (docs/solver.md §3).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/sweep/decide.hpp"
#include "rollbench/sweep/report.hpp"
#include "rollbench/sweep/solver_backend.hpp"

namespace rollbench::app {

// Preset with the command-line overrides; models absent from this build's registry are refused
// when asked for by name, dropped with a warning when they come from the preset.
sweep::Preset sweep_preset(const std::string& preset, const std::vector<std::string>& models, int jobs) {
  sweep::Preset p = sweep::make_preset(preset);
  if (!models.empty()) {
    p.models = models;
  } else {
    std::vector<std::string> kept;
    for (const auto& m : p.models)
      if (RollingLaws::contains(sweep::parse_model(m).law))
        kept.push_back(m);
      else
        std::fprintf(stderr, "[sweep] warning: model '%s' of preset '%s' is not in this build's law registry; skipped\n",
                     m.c_str(), preset.c_str());
    p.models = kept;
  }
  if (jobs > 0) p.jobs = jobs;
  sweep::validate(p);
  return p;
}

// The sweep's tables from the finished cases in `out`; with several packings also the verdicts
// by difference in differences (decide.hpp).
sweep::SweepAnalysis write_tables(const sweep::Preset& p, const std::string& out) {
  auto a = sweep::analyse_sweep(p, out);
  sweep::write_sweep_tables(a, out);
  if (p.n_packings > 1) {
    const auto rows = sweep::decide(a);
    sweep::write_decision_tables(a, rows, out);
    sweep::write_decision_report(a, rows, out);
  }
  return a;
}

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "shear-rate sweep of the rolling models (quick or paper preset)");
  static std::string preset = "quick", out = "sweep", shard, cases_file;
  static std::vector<std::string> models;
  static bool resume = false, quiet = false, list_cases = false, tables_only = false;
  static int jobs = 0, emit_slurm = 0;
  cmd->add_option("--preset", preset,
                  "quick (minutes, 2D, 256 disks), decisive (seed 000's decision, ~5 core-hours), paper (quasi-static, "
                  "hours), tiny (tests), or a preset file NAME.json");
  static std::string print_preset;
  cmd->add_option("--print-preset", print_preset, "print a built-in preset's JSON (copy it, edit it, pass it to --preset) and exit");
  cmd->add_option("--out", out, "sweep folder (plan.json, samples/, cases/, tables)");
  cmd->add_option("--models", models, "rolling laws to sweep (registry names); default: the preset's seven")->delimiter(',');
  cmd->add_option("--jobs", jobs, "cases run concurrently (default 2)")->check(CLI::Range(1, 1024));
  auto* o_resume = cmd->add_flag("--resume", resume,
                                 "continue an interrupted sweep: finished cases are kept, never recomputed (a failed case "
                                 "stays failed: see --retry-failed)");
  static bool retry_failed = false;
  cmd->add_flag("--retry-failed", retry_failed, "with --resume: compute again the cases whose result.json says failed")
      ->needs(o_resume);
  cmd->add_flag("--quiet", quiet, "no progress lines");
  cmd->add_flag("--tables-only", tables_only,
                "write the tables (and, with packings, the verdicts) of the cases finished so far in --out; compute nothing");
  auto* o_shard = cmd->add_option("--shard", shard,
                                  "K/N: run only shard K of N, the cases whose index i in --list-cases has i mod N = K-1 "
                                  "(merge the shard folders with `rollbench merge`)");
  auto* o_cases = cmd->add_option("--cases", cases_file, "run only the cases listed in FILE (one id per line, as --list-cases prints)");
  o_shard->excludes(o_cases);
  cmd->add_flag("--list-cases", list_cases, "print the ids of the plan's cases (of the --shard or --cases selection) in plan order and stop");
  auto* o_slurm = cmd->add_option("--emit-slurm", emit_slurm,
                                  "print a Slurm job-array script that runs the sweep as N shards into --out (as an "
                                  "absolute path) and merges them, and stop")
                    ->check(CLI::Range(1, 1000000));
  o_slurm->excludes(o_shard)->excludes(o_cases);
  cmd->callback([o_slurm] {
    // every input checked before any work
    if (!print_preset.empty()) {
      std::fputs(sweep::plan_json(sweep::make_preset(print_preset)).c_str(), stdout);
      return;
    }
    const sweep::Preset p = sweep_preset(preset, models, jobs);
    sweep::CaseSelection selection;
    if (!shard.empty()) selection = sweep::parse_shard(shard);
    if (!cases_file.empty()) selection = sweep::read_case_list(cases_file);
    if (o_slurm->count() > 0) {
      sweep::SlurmScript s;
      s.rollbench = std::filesystem::canonical("/proc/self/exe").string();
      s.preset = preset;
      s.models = models;
      s.out = std::filesystem::absolute(out).lexically_normal();
      s.shards = emit_slurm;
      s.jobs = p.jobs;
      std::fputs(sweep::slurm_script(s, sweep::enumerate_cases(p).size()).c_str(), stdout);
      return;
    }
    if (tables_only) {
      // the tables of the cases finished so far, from the files (another process may be running
      // the sweep in the folder: nothing is computed, no case file is touched)
      if (!std::filesystem::exists(std::filesystem::path(out) / "plan.json") ||
          sweep::read_file(std::filesystem::path(out) / "plan.json") != sweep::plan_json(p))
        throw std::invalid_argument("--tables-only: '" + out + "' holds no sweep of this plan (plan.json differs or is missing)");
      write_tables(p, out);
      std::printf("tables of the finished cases written to %s/\n", out.c_str());
      return;
    }
    if (list_cases) {
      for (const auto& c : sweep::select_cases(sweep::enumerate_cases(p), selection)) std::printf("%s\n", c.id().c_str());
      return;
    }
    auto backend = sweep::make_solver_backend();
    const auto summary = sweep::run_sweep(p, {out, resume, quiet, selection, retry_failed}, *backend);
    if (!selection.all()) {
      // a shard holds part of the sweep: its tables would describe missing cases, so none are written
      std::printf("sweep '%s', %s: %zu of %zu cases (%d computed, %d reused, %d failed) in %.0f s in %s/; merge the "
                  "shard folders with `rollbench merge --preset %s --out DIR SHARD...`\n",
                  p.name.c_str(), selection.describe().c_str(), summary.cases.size(), sweep::enumerate_cases(p).size(),
                  summary.computed, summary.reused, summary.failed, summary.wall_seconds, out.c_str(), p.name.c_str());
      return;
    }
    const auto a = write_tables(p, out);
    if (p.n_packings > 1) std::printf("decision tables: %s/verdict.csv, verdict.md\n", out.c_str());
    std::printf("sweep '%s': %zu cases (%d computed, %d reused, %d failed) in %.0f s; tables in %s/\n", p.name.c_str(),
                summary.cases.size(), summary.computed, summary.reused, summary.failed, summary.wall_seconds, out.c_str());
    for (const auto& r : a.rates)
      if (r.available)
        std::printf("  %-28s %-6s %-7s R = %.3f (inertia %.3f, noise %.3f) %s\n", r.model.c_str(), r.state.c_str(),
                    r.psd.c_str(), r.r.index, r.inertial_expected, r.r.noise_floor,
                    r.rate_dependent ? "rate dependent" : "");
  });
}

}  // namespace rollbench::app
