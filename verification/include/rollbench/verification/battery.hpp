// rollbench — the single-contact verification battery (docs/battery.md §A1–A8, B, C, D).
//
// run_battery() runs every protocol for every rolling and twisting law of the registry
// (RollingLaws, TwistingLaws): the drivers are generic, new laws take part automatically. What a
// protocol needs to know about a law it measures from the law's own outputs (M_max from
// TorqueOutput.max_torque, the elastic stiffness from the initial slope, stored energy); the
// only law-specific data is the table of verification/src/law_table.cpp (parameters matched to
// the reference contact, and the docs/laws.md §6 expectation the measured verdict is compared with).
//
// A record's verdict is the measurement's: `pass` when the law has the property the protocol
// checks (objective, identical curves across rates, loop area equal to its closed form, holds on
// the incline, ...), `fail` when it measurably has not, `info` when the figure has no pass/fail
// (a table, a convergence order) or the protocol does not apply to the law (the note says why).
// `expected` is docs/laws.md §6's expectation for that protocol (pass/fail, empty if §6 says nothing);
// a verdict that differs from it is a finding, reported, never bent.
// Units: SI; each figure's unit is in its record.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rollbench::verification {

struct VerdictRecord {
  std::string law;       // registry name
  std::string kind;      // "rolling", "twisting" or "kinematics" (the A2 rolling-velocity table)
  std::string protocol;  // one of protocol_names()
  std::string figure;    // what was measured
  double value = 0;      // measured
  double reference = 0;  // closed form / reference value (NaN when none)
  double error = 0;      // |value − reference| (relative when `relative`), or the figure itself for a deviation
  std::string unit;      // unit of value and reference
  std::string verdict;   // pass | fail | info
  std::string expected;  // docs/laws.md §6 expectation for this protocol: pass | fail | "" (none stated)
  std::string note;      // tolerance, error model, or why a protocol does not apply
  bool headline = false; // the record shown in the law × protocol table
  std::string engine;     // "lammps" | "liggghts" for an engine law's record (engines.hpp); empty: rollbench's own
  std::string engine_law; // the engine's keyword, e.g. "rolling sds" (empty for rollbench's own)
};

// A user's parameter set (`rollbench verify --params FILE`, docs/battery.md §F): one law with
// the user's coefficients, put on the user's contact: a sphere of the user's radius and density
// on a wall, the linear normal law (k_n, restitution), the Coulomb slider (k_t, mu), gravity,
// launch speed and the ball runs' Δt. The file's keys are these names; the law's parameters are
// the names `rollbench laws NAME` shows. Everything but `law` has the battery's default (§0).
struct UserCase {
  std::string source;            // the file it was read from (for messages)
  std::string law;               // registry name
  std::string kind = "rolling";  // "rolling" or "twisting"
  std::map<std::string, double> params;  // the law's parameters, by name (defaults for the rest)
  double radius = 0.01;          // m
  double density = 2500;         // kg/m³
  double k_n = 1e4;              // N/m
  double k_t = NAN;              // N/m; NaN: 2/7 k_n
  double mu = 0.5;               // sliding friction coefficient
  double restitution = 0.5;      // normal restitution of the dynamic runs
  double gravity = 9.81;         // m/s²
  double v0 = 1.0;               // m/s, launch speed of the ball runs
  double dt = NAN;               // s, Δt of the ball runs; NaN: t_c/50 with t_c = π sqrt(m/k_n)
};

// Reads and validates a user parameter file (JSON). Throws std::invalid_argument naming the
// file, the key, the value and what is allowed (unknown keys, a law that does not exist, a
// law parameter out of its range, a Δt above t_c/10, ...).
UserCase read_user_case(const std::string& path);
// The same, from a JSON text (`source` names it in messages).
UserCase parse_user_case(const std::string& text, const std::string& source);
// The validated case as JSON, every default written out (params.json of a --params run).
std::string user_case_json(const UserCase& user);

// What the battery will run for a user's case, as printed before the table: the contact
// (mass, static overlap, lever, contact time, Δt) and the law's measured limit and stiffness.
std::string describe_user_contact(const UserCase& user);

struct BatteryOptions {
  std::vector<std::string> laws;       // empty: every rolling and twisting law
  std::vector<std::string> protocols;  // empty: every protocol
  std::string curve_dir;               // where the protocols write their curve CSVs (empty: none)
  std::optional<UserCase> user;        // set: run the user's law on the user's contact only (laws must be empty)
};

// Every protocol name, in battery order.
const std::vector<std::string>& protocol_names();
// Every law the battery runs ("none" appears once per kind), in registry order.
std::vector<std::string> law_names();

// Runs the battery. Throws std::invalid_argument for an unknown law or protocol name (the
// message lists the valid ones). A protocol that fails inside (a law throwing) becomes a `fail`
// record naming the error; the rest still runs.
std::vector<VerdictRecord> run_battery(const BatteryOptions& options);

// Writes verdicts.md, verdicts.json, verdicts.csv into out_dir (temp file then rename), and the
// plots from the curve CSVs in out_dir/curves via gnuplot when it is installed. Returns the
// list of files written; a missing gnuplot is noted, not an error.
std::vector<std::string> write_battery_outputs(const std::vector<VerdictRecord>& records, const std::string& out_dir);

// The law × protocol table as printed by `rollbench verify` (plain text).
std::string format_verdict_table(const std::vector<VerdictRecord>& records);

}  // namespace rollbench::verification
