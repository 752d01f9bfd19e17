// rollbench sweep — from a finished sweep folder to numbers: steady-state values, the
// rate-dependence index per (model, state, size distribution), the model-comparison table, the
// test of seed 000's finding, tidy CSVs, gnuplot figures and report.md.
//
// Everything is computed from the files in the sweep folder (never from memory), so a resumed
// sweep and an uninterrupted one give the same report.
//
// Definitions (numbers in analysis.hpp):
//  - steady values: block averages over [steady_from, strain_max] (plan.json);
//  - peak stress ratio: the largest τ/P bin mean (bins of rdi_bin strain) of the curve;
//  - dilatancy: steady volumetric strain ε_v = ln(V/V_0) and the largest dε_v/dγ (least-squares
//    slope over 5 consecutive samples);
//  - rate-dependence index R between the slowest and fastest rate, over the whole window
//    [0, strain_max], with the inertial part b ΔI/μ̄ expected from μ(I) and a noise floor;
//  - a curve pair is called "rate dependent" when R > |inertial part| + 2 × noise floor: the
//    separation exceeds what inertia and the run's own fluctuations explain.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rollbench/sweep/analysis.hpp"
#include "rollbench/sweep/runner.hpp"

namespace rollbench::sweep {

// One verification-battery record as the report reads it (docs/battery.md §D).
struct BatteryRecord {
  std::string law, protocol, figure;
  double value = 0, reference = 0, error = 0;
  std::string verdict;  // pass | fail | info
  bool headline = false;  // the battery's record for its law × protocol table
};

struct CaseData {
  CaseSpec spec;
  CaseStatus status = CaseStatus::missing;
  std::string message;
  double wall_seconds = 0;
  long long steps = 0;
  int n_particles = 0;
  int fast_path = -1;  // result.json's fast_path: 1, 0, or −1 when not stated (results of older binaries)
  std::vector<CurveRow> curve;
};

struct SteadyRow {
  CaseSpec spec;
  CaseStatus status = CaseStatus::missing;
  BlockAverage stress_ratio, volumetric_strain, coordination, sliding, rolling_mobilised, spin, solid_fraction;
  double peak_stress_ratio = 0;
  double stress_drift = 0;            // τ/P: last block mean − first block mean of the steady window
  double max_dilatancy_rate = 0;
  double us_per_step = 0;             // wall microseconds per time step
  double ns_per_particle_step = 0;
  bool usable = false;                // finished, not failed, and reached the steady window
  // How well the servo held σ_gg = σ_0 (issue 9): the largest |m − 1| of the block means m of
  // σ_gg/σ_0 over the steady window (the blocks of the steady averages), and of its bin means
  // (bins of rdi_bin strain) over [0, steady_from], through the peak. servo_ok: within
  // kServoSteadyBand and kServoPeakBand; a case outside is flagged and kept out of verdicts.
  double servo_steady_dev = 0, servo_peak_dev = 0, servo_mean = 0;
  bool servo_ok = false;
  double inertial_number_measured = 0;  // steady-window mean of the measured I
};
inline constexpr double kServoSteadyBand = 0.02;
inline constexpr double kServoPeakBand = 0.05;

struct RateRow {
  std::string model, state, psd;
  double I_slow = 0, I_fast = 0;
  bool available = false;             // both curves usable
  RateDependence r;
  double inertial_expected = 0;
  bool rate_dependent = false;
};

struct SweepAnalysis {
  Preset plan;
  std::vector<CaseData> cases;
  std::vector<SteadyRow> steady;
  std::vector<RateRow> rates;
  InertialRheology rheology;
};

// Read every finished case of the plan from `sweep_dir` and compute the above. Cases that are
// not finished are listed with status "missing".
SweepAnalysis analyse_sweep(const Preset& p, const fs::path& sweep_dir);

// steady_state.csv, rate_dependence.csv, cases.csv, curves.csv (all curves, tidy, one row per
// case and strain), units.csv (the data dictionary) into `dir`.
void write_sweep_tables(const SweepAnalysis& a, const fs::path& dir);

struct ModelRow {
  std::string model, label;
  std::string objectivity = "n/a", hysteresis = "n/a";  // battery verdicts: the headline record's, else the worst
  double rate_dependence_narrow = 0, rate_dependence_wide = 0;  // mean over initial states
  double inertial_expected_narrow = 0, inertial_expected_wide = 0;
  double noise_narrow = 0, noise_wide = 0;
  std::string rate_dependent_narrow = "n/a", rate_dependent_wide = "n/a";  // yes/no/mixed/n/a
  double peak_stress_ratio = 0, steady_stress_ratio = 0, steady_stress_ratio_err = 0;  // headline case
  double steady_volumetric_strain = 0, max_dilatancy_rate = 0;
  double us_per_step = 0, ns_per_particle_step = 0;
  double ns_ratio_to_m5 = 0;  // ns_per_particle_step ÷ Model 5's, the same cases of the same run
  std::string fast_path;      // "yes" (every finished case on the fast path), "no", "mixed", "n/a" (not stated)
};

// Headline case of the peak/steady/dilatancy columns: first state (dense), first size
// distribution (narrow), slowest rate.
std::vector<ModelRow> comparison_table(const SweepAnalysis& a, const std::vector<BatteryRecord>& battery);
CsvTable comparison_csv(const std::vector<ModelRow>& rows);

// Seed 000's finding tested on the numbers. Ordering claims: narrow PSD, min R(M1–M3) >
// max R(M4, M5); wide PSD, R(M5) < min R(M1–M4). The gap between the two sides is compared
// with its uncertainty σ = sqrt(σ_a² + σ_b²), σ of a model's mean R taken as its noise floor /
// sqrt(number of initial states): "agrees" if gap > 2σ, "contradicts" if gap < −2σ, else
// "inconclusive" (the sweep cannot resolve the difference).
struct SeedFindingTest {
  std::string text;
  std::string narrow = "not evaluated", wide = "not evaluated";  // agrees | contradicts | inconclusive
  bool evaluated = false;                                         // enough models present to judge
};
SeedFindingTest test_seed_000(const std::vector<ModelRow>& rows, int n_states);

struct ReportInputs {
  fs::path out;                 // report folder
  fs::path sweep_dir;           // its sweep folder (inside out)
  std::vector<BatteryRecord> battery;
  std::string battery_note;     // e.g. "battery: 12 laws × 9 protocols in 54 s", or why it is absent
  double sweep_wall_seconds = 0, battery_wall_seconds = 0;
  int sweep_computed = 0, sweep_reused = 0;
};

// Writes report.md, comparison.csv, the sweep tables, plots/*.gp and (gnuplot present) plots/*.png.
// Returns the comparison rows.
std::vector<ModelRow> write_report(const SweepAnalysis& a, const ReportInputs& in);

// The gnuplot scripts of the figures (one per quantity, a panel per state × size distribution,
// a line per model and rate); run them if `gnuplot` is on PATH. Returns the PNGs written.
std::vector<std::string> write_plots(const SweepAnalysis& a, const fs::path& plot_dir, const fs::path& sweep_dir);

}  // namespace rollbench::sweep
