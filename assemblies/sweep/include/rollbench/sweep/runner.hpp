// rollbench sweep — running the cases of a plan: samples prepared once and reused, cases run
// concurrently, progress on the terminal, resume without recomputing, failures isolated.
//
// Layout of a sweep folder:
//   plan.json                     the plan (compared on --resume)
//   samples/<state>_<psd>.sample  one prepared packing per (state, size distribution)
//   cases/<case id>/curve.csv     the case's curves (one row per output strain)
//   cases/<case id>/snapshot.dump the final particle snapshot (LAMMPS text dump)
//   cases/<case id>/result.json   written last: its existence marks the case finished
//   shard.json                    a shard's selection of the plan's cases (shard.hpp); absent: all
// A case is finished only when result.json exists; anything else in its folder is discarded and
// recomputed on --resume. A case whose curves contain NaN/Inf (or whose solver run throws) is
// finished with status "failed": its partial curves are kept and the sweep goes on.
//
// Cases depend only on (plan, case spec, sample), never on the order or concurrency in which
// they run; each case's solver runs with one thread while `jobs` cases run side by side.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rollbench/assemblies/fabric.hpp"
#include "rollbench/sweep/io.hpp"
#include "rollbench/sweep/plan.hpp"
#include "rollbench/sweep/shard.hpp"
#include "rollbench/sweep/status.hpp"

namespace rollbench::assemblies {
template <class T>
struct FieldSpec;  // fields.hpp
}  // namespace rollbench::assemblies

namespace rollbench::sweep {

// One output sample of a case (the solver's definitions, assemblies.hpp). Its columns — the
// curve.csv header, units.csv's rows, reading curve.csv back — are fields() (runner.cpp), named
// from the quantities it shares with the solver's rows (fields.hpp quantity::).
struct CurveRow {
  long long step = 0;
  double time = 0;                        // s
  double gamma = 0;                       // shear strain γ, −
  double tau_over_p = 0;                  // shear stress ratio τ/P, −
  double volumetric_strain = 0;           // ε_v = ln(V/V_0), −, > 0 dilation
  double solid_fraction = 0;              // φ, −
  double coordination = 0;                // Z = 2 N_c / N, −
  double sliding_fraction = 0;            // contacts at the Coulomb limit / contacts, −
  double rolling_mobilised_fraction = 0;  // contacts at the rolling limit / contacts, −
  double spin_over_vorticity = 0;         // ⟨ω·(ĝ×x̂)⟩ / (γ̇/2), − (1: grains turn with the mean flow)
  double pressure = 0;                    // tr σ / dim, Pa (2D: N/m)
  double normal_stress_ratio = 0;         // σ_gg/σ_0: the normal stress the servo holds over its target, −
  double tau_gx_over_p = 0;               // −σ_gx/P: differs from τ/P = −σ_xg/P when the laws put net torques on particles (M1, M2)
  double inertial_number = 0;             // measured γ̇ d̄ sqrt(ρ/P), − (column inertial_number_measured)
  double kinetic_energy = 0;              // translational + rotational, J
  double stored_energy = 0;               // normal + tangential + rolling + twisting springs, J
  double dissipated_energy = 0;           // cumulative, J
  double dissipated_rolling = 0;          // cumulative, rolling channel only, J
  double external_work = 0;               // cumulative boundary work, J
  double ledger_residual = 0;             // (E_kin + E_stored + E_diss − E_0 − W_ext)/scale, −
  static const std::vector<assemblies::FieldSpec<CurveRow>>& fields();
};

std::vector<std::string> curve_columns();  // the names of CurveRow::fields()
CsvTable curve_table(const std::vector<CurveRow>& rows);
std::vector<CurveRow> curve_rows(const CsvTable& t);

// What a backend returns for one case.
struct CaseOutcome {
  CaseStatus status = CaseStatus::ok;  // ok, failed, ledger_open (finished, energy ledger not closed); status.hpp
  std::string message;        // why it failed (step, particle, quantity), or ""
  std::vector<CurveRow> curve;
  std::vector<CurveRow> hold;  // the hold phase after the shear (Preset::hold_time), if any
  // the micro-structure at every row of curve and hold, in that order (fabric.csv); empty if
  // the backend measures none
  std::vector<assemblies::FabricCurveRow> fabric;
  long long steps = 0;
  double wall_seconds = 0;
  int n_particles = 0;
  double dt = 0;              // s
  double shear_rate = 0;      // 1/s
  double solid_fraction_initial = 0;
  int fast_path = -1;         // 1: the solver's vectorised fast path ran the case, 0: its generic path, −1: not stated
};

// A sweep's view of the solver. prepare_sample writes the packing for (state, psd) to `file`
// atomically (rollbench::write_file_atomic: a sample file that exists is whole);
// run_case runs one case from the sample in `sample_file`, writes a snapshot to `snapshot`,
// and reports the strain reached through `progress` (a few times per second at most).
class CaseBackend {
 public:
  virtual ~CaseBackend() = default;
  virtual std::string name() const = 0;
  // packing: 0 … n_packings − 1 (independent preparations, seed + packing)
  virtual void prepare_sample(const Preset& p, const InitialState& s, const SizeDistribution& d, int packing,
                              const fs::path& file) = 0;
  virtual CaseOutcome run_case(const Preset& p, const CaseSpec& c, const fs::path& sample_file,
                               const fs::path& snapshot, const std::function<void(double strain)>& progress) = 0;
};

struct SweepOptions {
  fs::path out;
  bool resume = false;
  bool quiet = false;
  CaseSelection selection{};  // the plan's cases this run does (shard.hpp); default: all of them
  // with resume: also compute again the cases whose result.json says "failed" (without it a
  // failed case stays failed, and the sweep says so)
  bool retry_failed = false;
};

// What happened to one case in this invocation.
struct CaseRecord {
  CaseSpec spec;
  CaseStatus status = CaseStatus::ok;
  double wall_seconds = 0;
  long long steps = 0;
  int n_particles = 0;
};

struct SweepSummary {
  std::vector<CaseRecord> cases;
  int computed = 0, reused = 0, failed = 0;
  double wall_seconds = 0;
};

// Run (or resume) the sweep of `p` in options.out. Errors before any work: invalid plan, an
// invalid selection, a folder holding a different plan or selection on --resume, a non-empty
// folder that is not a sweep.
// Without --resume, an earlier sweep's cases in the folder are removed first.
SweepSummary run_sweep(const Preset& p, const SweepOptions& options, CaseBackend& backend);

fs::path case_dir(const fs::path& out, const CaseSpec& c);
bool case_finished(const fs::path& out, const CaseSpec& c);

}  // namespace rollbench::sweep
