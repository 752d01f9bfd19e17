// rollbench sweep — the decision on seed 000's question from a multi-packing sweep (issue 9):
// is a model's shear curve rate dependent beyond what inertia gives every law?
//
// Design (presets/decisive.json). Every model runs every rate from the same n_p independent
// packings per size distribution. For model m, packing p, rate r: μ_{m,p,r} = window mean of
// τ/P over [steady_from, strain_max] (analysis.hpp window_mean, trapezoidal in γ). Then
//   Δ_{m,p}   = μ_{m,p,fast} − μ_{m,p,slow}                     (the model's rate effect)
//   DiD_{m,p} = Δ_{m,p} − Δ_{ref,p}                             (beyond the reference law's)
// with the reference `none` (free rolling: inertia and whatever the sliding law gives) and
// Model 5 (the law labelled M5). Packings are the independent replicates: DiD_m is the mean over the
// packings where all four cases are usable and their servo in band (report.hpp), its standard
// error SE = s/sqrt(n) from the scatter over packings (s the sample standard deviation). The same
// for the volumetric strain ε_v (window mean) and for the slope dμ/d ln I (least-squares line
// through the rates of one packing).
//
// Decision rule (stated in the report; δ = kEquivalenceMargin):
//   rate_dependent    |DiD| > 3 SE and |DiD| > kMinEffect
//   rate_independent  |DiD| + 2 SE < δ   (the 2-SE interval lies inside ±δ: any effect is smaller than δ)
//   undecided         otherwise (or fewer than 3 packings)
// Power: the smallest |DiD| the design calls rate_dependent is max(3 SE, kMinEffect); it can
// call rate_independent only if 2 SE < δ.
//
// Mechanism of a sign law's (M1–M3) rate effect, from the extra cases:
//  - Δt probes (DtProbe): E_dt = μ(I_f, Δt/2) − μ(I_f, Δt) (same I, smaller Δt) and
//    E_chat = μ(I_f/2, Δt/2) − μ(I_f, Δt) (same chatter number ω_chatter/γ̇ ∝ Δt/γ̇, other I),
//    each minus the reference's, per packing: "dt_regularisation" when E_dt is significant
//    (> 2 SE) and E_chat is not — the effect follows Δt/γ̇, not I;
//  - the elastic-force variant ("+elastic_force"): "dashpot_in_limit" when the total-force law
//    is rate_dependent and its elastic-force variant is rate_independent;
//  - otherwise, for a rate_dependent verdict, "law" (a genuine effect of the law's form), by
//    elimination once that evidence is finished ("undetermined" until then; an elastic-force
//    variant the plan does not probe takes its base law's Δt evidence); "-" for other verdicts.
// The hold phase (hold_rows) and the paired curves' decorrelation (decorrelation_rows) are
// reported beside the verdicts; they do not enter them.
#pragma once

#include <string>
#include <vector>

#include "rollbench/sweep/report.hpp"

namespace rollbench::sweep {

inline constexpr double kMinEffect = 0.01;          // τ/P
inline constexpr double kEquivalenceMargin = 0.03;  // τ/P, ≈ 8 % of the steady stress ratio

// Mean, sample standard deviation and standard error of a set of per-packing values.
struct Replicates {
  std::vector<double> values;  // one per usable packing
  double mean = 0, sd = 0, se = 0;
  int n() const { return static_cast<int>(values.size()); }
};
Replicates replicates(std::vector<double> values);

struct DidRow {
  std::string model, label, psd, normal_law, force_in_limit, reference;
  Replicates delta;        // Δ_m (τ/P, fast − slow)
  Replicates did;          // DiD vs the reference (τ/P)
  Replicates did_ev;       // the same for ε_v
  Replicates did_slope;    // the same for dμ/d ln I
  Replicates dt_effect;    // E_dt − E_dt,ref (sign laws with probes; n = 0 otherwise)
  Replicates chatter_effect;  // E_chat − E_chat,ref
  Verdict verdict = Verdict::undecided;  // rate_dependent | rate_independent | undecided (status.hpp)
  Mechanism mechanism = Mechanism::none;  // dt_regularisation | dashpot_in_limit | law | undetermined (the evidence is not finished) | - (none)
  double power = 0;        // max(3 SE, kMinEffect): the smallest |DiD| the design calls rate dependent
};

// Window means per (model, psd, packing, rate) and the DiD rows. Models that are not in the plan
// or references that are not in it are skipped.
std::vector<DidRow> decide(const SweepAnalysis& a);
Verdict verdict_of(const Replicates& did);

// verdict.csv (model, psd, normal_law, force_in_limit, reference, did, se, n_packings, verdict,
// mechanism, then delta, ε_v and slope columns, power), did_packings.csv (every per-packing value)
// and seed_000_claims.csv into dir.
void write_decision_tables(const SweepAnalysis& a, const std::vector<DidRow>& rows, const fs::path& dir);

// Seed 000's two claims on the verdicts: narrow PSD, M1–M3 rate dependent and M4, M5 not; wide
// PSD, only M5 rate independent. Each: confirmed | refuted | undecided, with the reason.
struct SeedClaim {
  std::string psd, claim;
  ClaimStatus status = ClaimStatus::undecided;
  std::string reason;
};
std::vector<SeedClaim> seed_000_claims(const std::vector<DidRow>& rows);

// The static state in an assembly (issue 9): every case with a hold phase (the plan's
// hold_time_tc > 0: the shear stops, the servo goes on) is read from its hold.csv. Over the
// hold's second half — the first holds the decay of the shear's kinetic energy — a law with a
// static state arrests, a sign law keeps creeping: the changes of ε_v and of τ/P there, mean ±
// SE over the packings, per (model, psd, inertial number, Δt fraction): the plan's fastest rate
// at its Δt and each Δt probe (two Δt at the same I).
struct HoldRow {
  std::string model, label, psd;
  double inertial_number = 0, dt_fraction = 0;
  double duration_s = 0;    // the hold's length (mean over the packings), s
  Replicates creep_ev;      // ε_v(end) − ε_v(mid), −
  Replicates relax_tau;     // τ/P(end) − τ/P(mid), −
  Replicates ke_end;        // kinetic energy at the end / at the start of the hold, −
};
std::vector<HoldRow> hold_rows(const SweepAnalysis& a, const fs::path& sweep_dir);

// Paired small-strain curves (issue 9): every rate and every Δt of one packing start from the
// same sample, so two curves of one packing are one trajectory until they decorrelate. Per
// (model, psd) and pair — "dt" (the fastest rate at the plan's Δt and at a probe's smaller Δt:
// chaos alone) and "rate" (the slowest and the fastest rate at the plan's Δt: chaos and the rate
// effect) — the decorrelation strain (analysis.hpp decorrelation_strain) of τ/P with the
// threshold one standard deviation of τ/P's samples over the steady window of the first curve
// (its own fluctuation), mean ± SE over the packings where both curves are usable. Packings
// whose curves never part within the window are counted apart (n_never).
struct DecorrelationRow {
  std::string model, label, psd, pair;  // pair: "dt" | "rate"
  Replicates strain;     // γ_dec per packing, −
  Replicates threshold;  // the threshold used per packing (τ/P), −
  int n_never = 0;       // packings whose curves stay within the threshold up to the window's end
};
std::vector<DecorrelationRow> decorrelation_rows(const SweepAnalysis& a);

// The pictures of the decision: small multiples of τ/P(γ) (a panel per model, its rates
// overlaid, mean ± one standard deviation over the packings) and DiD per model with ±2 SE
// error bars, as gnuplot scripts and data in dir/plots (PNG when gnuplot is on PATH); and the
// decision's markdown section. Returns the markdown.
std::string write_decision_report(const SweepAnalysis& a, const std::vector<DidRow>& rows, const fs::path& dir);

}  // namespace rollbench::sweep
