// rollbench command-line front end: each command registers itself on the CLI11 app and lives
// in its own cmd_*.cpp; the work is done by the module libraries, the commands stay thin.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"

namespace rollbench::app {

void add_laws_command(CLI::App& app);    // cmd_laws.cpp    (laws/)
void add_verify_command(CLI::App& app);  // cmd_verify.cpp  (singlecontact/, verification/)
void add_run_command(CLI::App& app);     // cmd_run.cpp     (assemblies/: one case)
void add_sweep_command(CLI::App& app);   // cmd_sweep.cpp   (assemblies/: shear-rate sweeps)
void add_merge_command(CLI::App& app);   // cmd_merge.cpp   (assemblies/: the shards of a sweep)
void add_report_command(CLI::App& app);  // cmd_report.cpp  (the main job)
void add_bench_command(CLI::App& app);   // cmd_bench.cpp   (benchmarks/)
void add_fabric_command(CLI::App& app);  // cmd_fabric.cpp  (assemblies/: micro-structure of a saved state)
void add_export_command(CLI::App& app);  // cmd_export.cpp  (an assembly case as a LAMMPS/LIGGGHTS deck)
void add_import_command(CLI::App& app);  // cmd_import.cpp  (the engine's outputs as rollbench's curve and result)
void add_biaxial_command(CLI::App& app); // cmd_biaxial.cpp (assemblies/: seed 001's biaxial test and its alpha sweep)

// A case file as `rollbench run --case` reads it (cmd_run.cpp): the document, the validated case
// and the sample it names (loaded, read from LAMMPS data, or prepared and saved).
struct CaseInput {
  nlohmann::json file;
  rollbench::assemblies::CaseConfig config;
  rollbench::assemblies::Sample sample;
};
CaseInput read_case(const std::string& case_file, int threads);

}  // namespace rollbench::app
