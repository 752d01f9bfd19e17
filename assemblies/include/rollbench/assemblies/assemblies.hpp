// rollbench — the assembly solver's public API: sample preparation, one sheared case, its outputs.
//
// Source: docs/solver.md §1, §2, §5 (solver, preparation, outputs) and
// docs/battery.md §C (energy ledger). The laws are the unchanged headers of rollbench::laws; the
// run's ModelChoice is visited once (visit_model) and the step loop is compiled per model.
//
// Units: SI throughout (m, kg, s, N, Pa). In 2D (disks in the x–y plane, ω along z) lengths per
// unit depth: stresses are N/m, "volumes" are areas (m²), masses use a disk of unit thickness
// times the density (kg/m³ · m² = kg per m of depth, reported as kg).
//
// Geometry convention (same for 2D and 3D, one code path): shear along x, velocity gradient
// along the last axis g (y in 2D, z in 3D); the imposed flow is v_x = γ̇ (g − g_mid), the
// vorticity axis is ĝ × x̂ (−z in 2D, +y in 3D), so a particle co-rotating with the flow spins
// at ω·(ĝ × x̂) = γ̇/2.
//
// This header is additive-only from its first commit: the sweep layer (assemblies/sweep) and the
// report build on it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rollbench/assemblies/fabric.hpp"
#include "rollbench/laws/contact_model.hpp"
#include "rollbench/laws/vec3.hpp"

namespace rollbench::assemblies {

// Thrown for invalid input before any work; the message names the field, the value and what is
// allowed.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The field list of a config or output row type (fields.hpp): name, unit, range, meaning of
// every member, from which its JSON keys, validation, CSV header and units.csv rows come.
template <class T>
struct FieldSpec;

// (a) periodic in every axis, Lees–Edwards images across g (the default);
// (b) wall-driven shear cell: periodic in x (and y in 3D), flat rigid walls (R = ∞ bodies, the
//     same contact code) normal to g at the bottom and top, moving at ∓V/2 and ±V/2 along x;
// (c) box (2D, the biaxial test, biaxial.hpp): walls normal to g (the platens) and to x (the
//     lateral walls), nothing periodic.
enum class Boundary { lees_edwards, walls, box };

// Normal stress control on g: servo on the box height (LE) or the top wall (walls), or the
// volume held constant.
enum class Control { stress_servo, constant_volume };

std::string to_string(Boundary b);
Boundary boundary_from_string(const std::string& s);  // "lees_edwards" | "walls" | "box"
std::string to_string(Control c);
Control control_from_string(const std::string& s);    // "stress_servo" | "constant_volume"

// A run's laws by name and parameters (what JSON files and the sweep layer hold); make() builds
// the ModelChoice through the registry (unknown law or parameter: ParameterError naming it).
// Defaults: each kind's default law (the first of its registry variant), no rolling or twisting
// resistance.
struct ModelSpec {
  std::string normal = NormalLaws::default_name();
  std::string tangential = TangentialLaws::default_name();
  std::string rolling = RollingLaws::free_law();
  std::string twisting = TwistingLaws::free_law();
  std::map<std::string, double> normal_params, tangential_params, rolling_params, twisting_params;
  ModelChoice make() const;
};

// ------------------------------------------------------------------------------------------------
// Sample preparation (docs/solver.md §2): random non-overlapping insertion at low density, then
// isotropic compression (every axis servo-controlled to the target pressure, or driven to a
// target volume fraction) with the preparation friction, until static.

struct PrepConfig {
  int dim = 3;                 // 2 (disks) or 3 (spheres)
  int n = 1000;                // number of particles
  double r_min = 0.9e-3;       // smallest radius, m (radii uniform in [r_min, r_max])
  double r_max = 1.1e-3;       // largest radius, m
  double density = 2500.0;     // particle density, kg/m³
  Boundary boundary = Boundary::lees_edwards;  // walls: prepared between the two flat walls
  std::array<double, 3> aspect{1.0, 1.0, 1.0};  // box edge ratios (x, y, z); 2D uses x, y
  double insertion_volume_fraction = 0.0;  // 0: 0.25 (3D) / 0.40 (2D); must be below the RSA limit
  double pressure = 1e4;                   // target isotropic pressure P0, Pa (2D: N/m)
  double target_volume_fraction = 0.0;     // > 0: compress to this φ instead, then relax
  ModelSpec model;                         // normal/tangential laws of the run; rolling forced none
  double prep_friction = 0.0;              // sliding friction during compression (0: densest)
  double dt_factor = 0.02;                 // Δt = dt_factor t_c
  double compression_inertial_number = 1e-2;  // cap on the compression rate, I = ε̇ d̄ sqrt(ρ/P0)
  double pressure_tolerance = 0.01;        // stop when |P/P0 − 1| < tol and the assembly is static
  double static_kinetic_ratio = 1e-5;      // "static": E_kin < ratio · N · P0 · d̄^dim
  std::int64_t max_steps = 5'000'000;      // error if not static by then
  std::uint64_t seed = 1;
  int threads = 1;
  static const std::vector<FieldSpec<PrepConfig>>& fields();
  void validate() const;  // InputError: every field in its range (fields()), then check()
  void check(std::string_view what) const;  // the rules between fields (RSA limit, r_max >= r_min, the model)
};

// A prepared packing (or one read from a LAMMPS data file); saved and reused by every case.
struct Sample {
  int dim = 3;
  Boundary boundary = Boundary::lees_edwards;
  Vec3 lo, hi;  // box; for walls the g bounds are the wall planes
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, w;
  std::vector<double> radius, density;
  double pressure = 0;         // pressure it was prepared at (measured), Pa
  double volume_fraction = 0;  // measured
  double prep_friction = 0;
  std::uint64_t seed = 0;

  std::size_t size() const { return radius.size(); }
  double mean_diameter() const;
  double solid_volume() const;  // Σ 4/3 π R³ (3D) or Σ π R² (2D)
  double box_volume() const;
  void validate(double overlap_tolerance = 5e-2) const;  // InputError (overlap beyond tol · R_min, R ≤ 0, …)
  void save(const std::string& path) const;  // text format; temp file then rename
  static Sample load(const std::string& path);
};

struct PrepProgress {
  std::int64_t step = 0;
  double pressure = 0, volume_fraction = 0, kinetic_ratio = 0, wall_seconds = 0;
};

Sample prepare_sample(const PrepConfig& cfg, const std::function<void(const PrepProgress&)>& progress = {});

// LAMMPS data file, atom_style sphere ("id type diameter density x y z"), with a Velocities
// section ("id vx vy vz wx wy wz"). Walls: the box in g is the wall gap. dim 2: z = 0.
void write_lammps_data(const Sample& s, const std::string& path);
Sample read_lammps_data(const std::string& path, int dim, Boundary boundary);

// ------------------------------------------------------------------------------------------------
// One sheared case.

struct CaseConfig {
  Boundary boundary = Boundary::lees_edwards;  // must match the sample's
  Control control = Control::stress_servo;
  double shear_rate = 0.0;        // γ̇, 1/s (walls: V = γ̇ H at the start); or
  double inertial_number = 0.0;   // I = γ̇ d̄ sqrt(ρ/P): exactly one of the two > 0
  double pressure = 0.0;          // target normal stress σ_gg, Pa; 0: the sample's pressure
  double strain_end = 1.0;        // total shear strain γ of the run
  double output_interval = 0.01;  // strain between curve rows
  // Hold phase (the assembly's static-state test): after strain_end the shear stops (γ̇ = 0,
  // the LE images and the walls at rest) and the run goes on for hold_time with the normal
  // control unchanged; hold_outputs rows, equally spaced in time, follow the shear rows.
  double hold_time = 0.0;         // s; 0: no hold
  int hold_outputs = 50;
  ModelSpec model;
  double dt_factor = 0.02;        // Δt = dt_factor t_c (t_c = π sqrt(m_min/k_n))
  double dt = 0.0;                // > 0: explicit Δt, s (error above the stability estimate)
  double skin = 0.1;              // Verlet skin, in units of d̄
  double servo_time = 0.0;        // servo relaxation time τ_s, s; 0: the documented default
  double servo_integral = 4.0;    // servo integral time T_i in units of τ_s (4: critical damping); 0: proportional only
  int threads = 1;
  std::uint64_t seed = 1;
  double snapshot_interval = 0.0;  // strain between LAMMPS dumps; 0: none
  std::string snapshot_path;       // dump file (all snapshots appended), required if interval > 0;
                                   // the contacts of each snapshot go to <snapshot_path>.contacts (fabric.hpp)
  int fabric_curves = 0;           // 1: a micro-structure row (fabric.hpp) at every curve row (CaseResult::fabric)
  double checkpoint_interval = 0.0;  // strain between checkpoints; 0: none
  std::string checkpoint_path;       // written atomically (temp + rename)
  std::int64_t stop_after_steps = 0;  // > 0: write the checkpoint and stop (status interrupted)
  double ledger_tolerance = 1e-2;     // |residual| / scale above this flags the run
  static const std::vector<FieldSpec<CaseConfig>>& fields();
  void validate() const;  // InputError: every field in its range (fields()), then check()
  void check(std::string_view what) const;  // the rules between fields (one rate, paths, the model)
};

// One output row (one output step). Stress is compressive-positive, Love–Weber average over the
// particle volume plus the kinetic part of the velocity fluctuations about the imposed flow.
// Its columns (CSV header, JSON keys, units) are fields(): the names the sweep's curves use
// (gamma, tau_over_p, solid_fraction, spin_over_vorticity, …; fields.hpp quantity::).
struct CurveRow {
  std::int64_t step = 0;
  double time = 0, gamma = 0;     // s; shear strain γ
  double tau_over_p = 0;          // τ/P, τ = −σ_xg (the component the boundary works against)
  double volumetric_strain = 0;   // ln(V/V0), > 0 dilation
  double solid_fraction = 0;      // φ
  double coordination = 0;        // Z = 2 contacts/N (walls count once)
  double sliding_fraction = 0;    // contacts at the Coulomb limit
  double rolling_mobilised_fraction = 0;  // contacts whose rolling law is at its limit
  double spin_over_vorticity = 0; // ⟨ω·(ĝ × x̂)⟩ / (γ̇/2)
  double pressure = 0;            // tr σ / dim
  double shear_stress = 0;        // τ = −σ_xg: Σ F_x d_g/V, the stress the imposed shear works against
  double shear_stress_gx = 0;     // −σ_gx (Σ F_g d_x/V); ≠ τ when the laws put net torques on particles (M1, M2)
  double normal_stress_g = 0;     // σ_gg, the stress the servo holds
  double normal_stress_target = 0;  // σ_0 of the servo (0 at constant volume)
  double inertial_number = 0;     // measured γ̇ d̄ sqrt(ρ/P), P = tr σ/dim
  double stress[6]{};             // symmetric part: σ_xx, σ_yy, σ_zz, σ_xy, σ_xz, σ_yz
  // Energy ledger (docs/battery.md §C), J, cumulative since the start of the run.
  double kinetic_translational = 0, kinetic_rotational = 0;
  double stored_normal = 0, stored_tangential = 0, stored_rolling = 0, stored_twisting = 0;
  double dissipated_normal = 0, dissipated_tangential = 0, dissipated_rolling = 0, dissipated_twisting = 0;
  double external_work = 0;       // boundary (LE images, walls, servo) work on the assembly
  // the tangential forces' share of the servo's affine remaps, −Σ (sf − 1)(σ_gg − σ_gg^normal) V:
  // work the boundary stress does that no spring receives (src/integrator.hpp stretch_axis); not in the ledger
  double remap_work = 0;
  double ledger_residual = 0;     // (E_kin + E_stored + E_diss − E_0 − W_ext) / scale
  static const std::vector<FieldSpec<CurveRow>>& fields();
};

enum class CaseStatus { ok, failed_nonfinite, interrupted };
std::string to_string(CaseStatus s);

struct Timing {
  double wall_seconds = 0;          // of the step loop
  std::int64_t steps = 0;
  double particle_steps_per_s = 0;
  double ns_per_contact = 0;        // wall time per (contact · step)
  double contacts_per_particle = 0; // mean over the run (pair contacts + wall contacts)/N
  double pairs_per_particle = 0;    // neighbour-list pairs per particle (mean)
  std::int64_t rebuilds = 0;        // neighbour-list rebuilds
  // the solver's own arrays at the run's end (particles, pair list, histories, walls, the
  // threads' shares), capacity × element size, bytes: what a step works on (a rebuild holds the
  // old and the new pair list at once, a transient not counted here)
  double solver_bytes = 0;
};

struct CaseResult {
  CaseStatus status = CaseStatus::ok;
  std::string message;        // failure: step, particle and quantity named
  bool ledger_closed = true;  // false: max |ledger_residual| > tolerance (the run is flagged)
  double max_ledger_residual = 0;
  double dt = 0;              // time step used, s
  double t_c = 0;             // contact time it came from, s
  double shear_rate = 0;      // γ̇ used, 1/s
  bool fast_path = false;     // true: the model ran on a dedicated, vectorised contact loop (see on_fast_path)
  std::vector<CurveRow> rows;
  std::vector<FabricCurveRow> fabric;  // one per row (fabric_curves = 1), else empty
  std::size_t hold_from = 0;  // rows[hold_from…] belong to the hold phase (rows.size(): none)
  Timing timing;
};

struct CaseProgress {
  double strain = 0, strain_end = 0;
  double wall_seconds = 0, eta_seconds = 0;
  std::int64_t step = 0;
};

struct CaseObserver {
  std::function<void(const CaseProgress&)> progress;  // at every output row
  std::function<void(const CurveRow&)> row;           // every output row as it is produced
};

// Whether a model runs on the solver's fast path: a contact loop compiled for exactly its laws,
// vectorised (8 contacts per AVX-512 instruction). The set is declared once, in the registry
// (registry.hpp: FastNormalLaws × FastTangentialLaws × FastRollingLaws × FastTwistingLaws);
// every other combination runs its other laws through a per-contact switch (AnyLaw),
// scalar. CaseResult::fast_path reports the same for a run.
bool on_fast_path(const ModelSpec& model);

// Runs the case from the sample; or, if cfg.checkpoint_path names an existing checkpoint of the
// same case, resumes from it (the resumed run reproduces the uninterrupted one exactly).
CaseResult run_case(const Sample& sample, const CaseConfig& cfg, const CaseObserver& observer = {});

// Time-step information for a sample and model: contact time (linear: k_n; otherwise the
// tangent stiffness at the overlap that carries the expected contact force at pressure P) and
// the stability estimate the user's Δt is checked against.
struct TimeStepInfo {
  double t_c = 0;        // π sqrt(m_min/k_n), s
  double k_n = 0;        // stiffness used, N/m
  double dt_default = 0; // dt_factor · t_c
  double dt_stable = 0;  // stability estimate (all springs of the model), s
};
TimeStepInfo time_step_info(const Sample& s, const ModelChoice& model, double pressure, double dt_factor);

// Curve rows as CSV: the header is CurveRow::fields()' names (unit suffixes: time_s, pressure_pa,
// …_j), numbers with 10 significant digits.
void write_curve_csv(const std::vector<CurveRow>& rows, const std::string& path);

}  // namespace rollbench::assemblies
