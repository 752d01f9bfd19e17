// rollbench sweep — the plan of the shear-rate sweep of docs/solver.md §3: presets, the models
// and their common parameters, and the list of cases.
//
// A case is (model, initial state, size distribution, inertial number). Every model and rate of
// one (state, size distribution) starts from the same prepared packing (docs/solver.md §2).
//
// Units: SI (m, kg, s, Pa). The assemblies are 2D disks (the solver's 2D mode); the inertial
// number is I = γ̇ d̄ sqrt(ρ/P) with d̄ the number-mean diameter and P the target pressure.
//
// Rolling friction is set once, as the dimensionless coefficient μ_r of the spring laws
// (maximum torque μ_r R* F_n), and each law's trait with_strength (traits.hpp) sets its own
// parameters so that every model has the same maximum rolling torque at an equal-radius contact
// of the mean radius R̄ (R* = R̄/2): e.g. a lever R_i law takes μ_r/2, a friction length μ_r R̄/2,
// a lever R* law μ_r itself. The comparison isolates the form of the law from its strength.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "rollbench/laws/registry.hpp"

namespace rollbench::assemblies {
template <class T>
struct FieldSpec;  // fields.hpp: one list per type drives its JSON keys, ranges and units
}  // namespace rollbench::assemblies

namespace rollbench::sweep {

// The models of the comparison: registry.hpp's ComparisonRollingLaws (seed 000's five models and
// the other readings of them, in registry order).
std::vector<std::string> comparison_models();
// The references of the difference-in-differences: the free law (the registry's rolling law of
// response `free`) first, then seed 000's M5.
const std::vector<std::string>& reference_models();

// Seed 000's label of a registry name ("M1".."M5"), or "" for the others.
std::string seed_label(std::string_view model);

// Radius range of a size distribution (Mohamed & Gutierrez 2010, seed 001: 0.3–0.4 and 0.3–0.8
// mm), uniform by number.
struct SizeDistribution {
  std::string name;  // "narrow", "wide"
  double r_min = 0;  // m
  double r_max = 0;  // m
  double mean_diameter() const { return r_min + r_max; }  // d̄ = 2 (r_min + r_max)/2
  static const std::vector<assemblies::FieldSpec<SizeDistribution>>& fields();  // JSON: name, r_min_m, r_max_m
  void check(std::string_view what) const;                                     // r_max >= r_min
};

// An initial state: the preparation friction of the isotropic compression (docs/solver.md §2).
struct InitialState {
  std::string name;           // "dense", "loose"
  double prep_friction = 0;   // sliding friction during preparation, −
  static const std::vector<assemblies::FieldSpec<InitialState>>& fields();  // JSON: name, prep_friction
};

// Extra cases that tell a sign law's rate effect from the integrator's (issue 9): each listed
// model runs at `inertial_number` with Δt = t_c × dt_fraction (for every state, size
// distribution and packing), beside the plan's own cases at the default Δt. With the plan's
// fastest rate I_f and dt_fraction = ½ × the default, one probe at I_f isolates Δt at fixed I;
// a probe at I_f/2 with the same halved Δt keeps the chatter number ω_chatter/γ̇ ∝ Δt/γ̇ of the
// default-Δt case at I_f while I changes.
struct DtProbe {
  double inertial_number = 0;
  double dt_fraction = 0;
  std::vector<std::string> models;
  static const std::vector<assemblies::FieldSpec<DtProbe>>& fields();  // JSON: inertial_number, dt_fraction, models
};

// A plan. Its JSON keys (presets/*.json, plan.json, in that order), their ranges and meanings
// are Preset::fields() (plan.cpp): reading, writing and validate() all take them from there.
struct Preset {
  std::string name;
  std::string about;           // one line: what the preset is for
  int dimension = 2;
  int n_particles = 0;
  // Rolling models (registry names). "NAME+elastic_force" runs NAME with its switch
  // use_elastic_force = 1 (the torque limit from the elastic normal force, not the total one).
  std::vector<std::string> models;
  std::vector<InitialState> states;
  std::vector<SizeDistribution> psds;
  int n_packings = 1;          // independent packings per (state, psd): preparation seeds seed, seed+1, …
  std::vector<double> inertial_numbers;  // ascending, I of each rate
  std::vector<DtProbe> dt_probes;        // see DtProbe
  double hold_time = 0;        // > 0: after strain_max the shear stops and the servo holds for this
                               // many contact times t_c (cases at the fastest rate and the probes)
  std::string normal_law = NormalLaws::default_name();  // any normal law of the registry
  double plastic_ratio = 5.0;  // elasto-plastic normal laws: k_p/k_1 (Luding 2008 uses k_2 up to 5 k_1)
  double plastic_depth = 0.05; // elasto-plastic normal laws: φ_f
  double strain_max = 0;       // total shear strain of each case
  double steady_from = 0;      // γ_ss: steady-state averages over [γ_ss, strain_max]
  int n_blocks = 0;            // blocks of the steady-state average
  double rdi_bin = 0;          // bin width of the rate-dependence index, strain
  int curve_points = 0;        // output samples per case
  // material and contact (SI)
  double density = 2650;       // kg/m³
  double pressure = 0;         // target normal stress, Pa (2D: N/m, the solver's convention)
  double stiffness_level = 0;  // κ = k_n/P (2D, P in N/m), −: typical overlap δ/d̄ ~ 1/κ
  double kt_over_kn = 2.0 / 7.0;
  double kr_over_kn = 0.25;    // spring laws' rolling pseudo-force stiffness
  double restitution = 0.5;
  double mu = 0.5;             // sliding friction during shear
  double mu_r = 0.1;           // rolling friction (lever R*, see the header comment)
  double dt_fraction = 1.0 / 50.0;  // Δt = t_c × this
  std::uint64_t seed = 1;
  int jobs = 2;                // cases run concurrently (not part of the plan's JSON)
  static const std::vector<assemblies::FieldSpec<Preset>>& fields();
  void check(std::string_view what) const;  // the rules between fields: models known, rates ascending, …
};

// A built-in preset by name ("quick", "paper", "decisive", "tiny"; their JSON files are
// assemblies/sweep/presets/NAME.json, compiled in), or a preset file of the same format (a
// path ending in .json: copy a built-in one with `rollbench sweep --print-preset NAME` and
// edit it). Unknown name or bad file: std::invalid_argument naming the field, the value and
// what is allowed.
Preset make_preset(std::string_view name_or_file);
std::vector<std::string> preset_names();
// The preset of a JSON text (the format of plan.json and of presets/*.json). `where` names the
// source in error messages. Unknown keys are errors.
Preset preset_from_json(const std::string& text, const std::string& where);

// Registry name and switch of a model entry ("NAME+elastic_force" → {"NAME", true}: the law
// NAME with its switch use_elastic_force on).
struct ModelEntry {
  std::string law;
  bool elastic_force = false;
};
ModelEntry parse_model(const std::string& entry);

// Checks every field against Preset::fields() and then Preset::check (names the field, value and
// allowed range); std::invalid_argument.
void validate(const Preset& p);

struct CaseSpec {
  std::string model;
  std::string state;
  std::string psd;
  double inertial_number = 0;
  int rate_index = 0;  // 0 = slowest; −1: a Δt probe (DtProbe), not one of the plan's rates
  int packing = 0;     // 0 … n_packings − 1
  double dt_fraction = 0;  // Δt/t_c of this case; 0: the preset's dt_fraction
  bool multi_packing = false;  // the plan has n_packings > 1 (the ids then name the packing)
  bool hold = false;   // a hold phase follows the shear (Preset::hold_time)
  // e.g. "luding_spring__dense__narrow__I0.002"; with packings "…__p3", with a probe "…__dt0.01"
  std::string id() const;
  std::string sample_id() const;  // "dense_narrow", with packings "dense_narrow_p3"
};

// Every case of the plan, in a fixed order (model, state, psd, rate; then packing; then the
// Δt probes in the same order).
std::vector<CaseSpec> enumerate_cases(const Preset& p);

const SizeDistribution& psd_of(const Preset& p, const std::string& name);
const InitialState& state_of(const Preset& p, const std::string& name);

// Shear rate of an inertial number: γ̇ = I sqrt(P/ρ)/d̄.
double shear_rate(const Preset& p, const SizeDistribution& d, double inertial_number);

// Time steps a case needs: γ_max/(γ̇ Δt), Δt = dt_fraction π sqrt(m_min/k_n), m_min = ρ π r_min²
// (2D, unit depth), k_n = κ P. An estimate for planning (the solver's Δt may differ slightly).
double estimated_steps(const Preset& p, const CaseSpec& c);

// The rolling law's parameters for `model` (registry parameter names), from μ_r and the
// stiffness ratios as in the header comment; k_n is the normal stiffness (N/m).
std::map<std::string, double> rolling_params(const Preset& p, const std::string& model, double k_n, double mean_radius);

// Deterministic text of the plan (JSON): written to plan.json, compared on --resume.
std::string plan_json(const Preset& p);

}  // namespace rollbench::sweep
