// rollbench — the single-contact battery run against the rolling laws as LAMMPS and LIGGGHTS
// implement them (issue 12 §1, docs/battery.md §E). Each protocol an engine can express is
// written as an input deck, run with the engine's binary (`lmp`, `liggghts`; `mpirun -np 2` for
// the processor-boundary case) in a temporary folder, its per-step dump of the atoms (x, v, ω,
// torque) read back, and the figures the battery computes for rollbench's own laws computed
// from it, against the same closed forms (the counterpart law's `loop_form`, the ball's stop
// time v0/((5/7) μ_r g)).
//
// Which engine laws exist is the rolling laws' trait `engine_counterparts` (traits.hpp): every
// (law, engine, keyword) it lists is run, and the parameters go through the law's `for_engine`.
// Sources of the engines' equations: LAMMPS 2022-01 src/GRANULAR/pair_granular.cpp (rolling sds),
// LIGGGHTS 3.8 src/rolling_model_{cdt,epsd,epsd2,epsd3}.h, read, not copied.
// Units: SI (m, kg, s, N, rad); each figure's unit is in its record.
#pragma once

#include <string>
#include <vector>

#include "rollbench/verification/battery.hpp"

namespace rollbench::verification {

// One engine law and the rollbench law that computes it (its trait engine_counterparts).
struct EngineLaw {
  std::string engine;       // "lammps" | "liggghts"
  std::string keyword;      // e.g. "rolling sds", "rolling_friction epsd2"
  std::string counterpart;  // rollbench registry name
};

// Every engine law of `engine` (empty: both engines), from the registry's engine_counterparts.
std::vector<EngineLaw> engine_laws(const std::string& engine);

// The protocols the engine battery runs, in order.
const std::vector<std::string>& engine_protocol_names();

struct EngineOptions {
  std::string engine;                  // "lammps" | "liggghts"
  std::vector<std::string> protocols;  // empty: every engine protocol
  std::vector<std::string> laws;       // empty: every engine law; else keywords ("rolling sds") or their last word ("sds", "epsd2")
  std::string work_dir;                // where each deck runs (a fresh sub-folder per run)
  std::string curve_dir;               // curve CSVs (empty: none)
};

// The binary of an engine ("lmp", "liggghts") when it is on PATH, else "".
std::string engine_binary(const std::string& engine);

// Runs the engine battery. Throws std::invalid_argument for an unknown engine or protocol (the
// message lists the valid ones) and std::runtime_error when the binary is missing. An engine run
// that fails (non-zero exit, no output) becomes a `fail` record naming the deck and the engine's
// ERROR line; the rest still runs.
std::vector<VerdictRecord> run_engine_battery(const EngineOptions& options);

// Writes verdicts_engines.md/.csv/.json into out_dir (atomic writes): one row per engine law,
// one column per protocol, beside the verdict of rollbench's own counterpart law from `own`
// (the battery's records of the counterparts; may be empty). Returns the files written.
std::vector<std::string> write_engine_outputs(const std::vector<VerdictRecord>& engine_records,
                                              const std::vector<VerdictRecord>& own, const std::string& out_dir);

// The engine law × protocol table (plain text), for the terminal.
std::string format_engine_table(const std::vector<VerdictRecord>& engine_records);

}  // namespace rollbench::verification
