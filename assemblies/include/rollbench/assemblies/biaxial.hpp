// rollbench — 2D biaxial compression (seed 001; docs/biaxial.md §8): a rectangular
// disk sample between four walls, the top and bottom platens driven toward each other at a
// constant axial strain rate, the lateral walls servo-controlled at a constant confining stress
// σ_3. Internal step loop: biaxial_impl.hpp; the measures of the curve and the shear band:
// biaxial_analysis.hpp.
//
// Source: seed 001 (Mohamed & Gutierrez 2010, PFC 2D): 12 cm × 6 cm, radii 0.3–0.8 mm,
// frictionless walls, lateral walls of stiffness K_w = K_n/10 ("semi-rigid", a membrane's
// compliance), isotropic consolidation, then shear at constant ε̇_1 and σ_3.
//
// Conventions (soil mechanics): compression positive. Axes: x lateral (σ_3), y axial (σ_1, the
// solver's gradient axis g). Strains from the wall positions: ε_1 = (H_0 − H)/H_0,
// ε_3 = (W_0 − W)/W_0, ε_v = ε_1 + ε_3 (seed 001: dε_v = dε_1 + dε_3), H_0, W_0 at the start of
// the shear. Boundary stresses from the wall forces: σ_1 = ½ (F_bottom + F_top)/W,
// σ_3 = ½ (F_left + F_right)/H (2D: forces per metre of depth, stresses N/m).
// Units: SI (m, kg, s; 2D stresses N/m).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"

namespace rollbench::assemblies {

struct BiaxialConfig {
  double sigma3 = 0.0;             // confining stress σ_3 of the lateral walls, N/m; 0: the sample's pressure
  double axial_strain_rate = 0.0;  // ε̇_1 of the platens, 1/s (their velocity ½ ε̇_1 H_0 each, constant); or
  double inertial_number = 0.0;    // I = ε̇_1 d̄ sqrt(ρ/σ_3): exactly one of the two > 0
  double strain_end = 0.15;        // axial strain ε_1 at the end
  double output_interval = 0.001;  // axial strain between curve rows
  ModelSpec model;                 // the particles' laws
  // the walls' laws: the same laws as `model` with their own parameters (seed 001: frictionless,
  // normal stiffness K_w = K_n/10); the law names must be the model's
  ModelSpec wall_model;
  double dt_factor = 0.02;   // Δt = dt_factor t_c
  double dt = 0.0;           // > 0: explicit Δt, s (error above the stability estimate)
  double skin = 0.1;         // Verlet skin, in units of d̄
  double servo_time = 0.0;   // lateral servo's relaxation time τ_s, s; 0: max(10, W/d̄) sqrt(m̄/k_n)
  // integral time in units of τ_s (driver.hpp Servo); 0: proportional only. 1: on the paper
  // preset (α = 0.1, to ε1 = 0.03) the pre-peak bias of σ3 was +5.5 % at 4 (the critical damping
  // of a plant of gain 1: the sample behind soft walls has less), +1.4 % at 1, +0.8 % at 0.5 with
  // twice the sign changes (docs/biaxial.md §8.3)
  double servo_integral = 1.0;
  int threads = 1;
  double snapshot_interval = 0.0;  // axial strain between LAMMPS dumps; 0: none
  std::string snapshot_path;       // dump file (its contacts in <path>.contacts, fabric.hpp)
  int fabric_curves = 0;           // 1: a micro-structure row (fabric.hpp) at every curve row
  double frame_interval = 0.01;    // axial strain between the position frames kept for the shear band (BiaxialResult::frames)
  double ledger_tolerance = 1e-2;  // |ledger residual| above this flags the run
  // isotropic consolidation before the shear: all four walls servo-controlled to σ_3 until
  // |σ/σ_3 − 1| < tolerance on both axes and E_kin < static_kinetic_ratio · N σ_3 d̄²
  double consolidation_tolerance = 0.01;
  double static_kinetic_ratio = 1e-5;
  std::int64_t consolidation_max_steps = 5'000'000;
  static const std::vector<FieldSpec<BiaxialConfig>>& fields();
  void validate() const;  // InputError: every field in its range, then check()
  void check(std::string_view what) const;
};

// One output row. Columns (CSV header, units): fields().
struct BiaxialRow {
  std::int64_t step = 0;
  double time = 0;
  double eps1 = 0, eps3 = 0, eps_v = 0;  // axial, lateral, volumetric strain (compression positive)
  double sigma1 = 0, sigma3 = 0;         // platen and lateral-wall stresses, N/m
  double sigma3_target = 0;              // the servo's σ_3
  double deviator = 0;                   // σ_1 − σ_3
  double stress_ratio = 0;               // (σ_1 − σ_3)/(σ_1 + σ_3) = sin φ_mobilised
  double sigma_xx = 0, sigma_yy = 0;     // Love–Weber average over the sample (compression positive)
  double solid_fraction = 0, coordination = 0, sliding_fraction = 0, rolling_mobilised_fraction = 0;
  double mean_abs_spin = 0;              // ⟨|ω|⟩, rad/s
  double inertial_number = 0;            // measured ε̇_1 d̄ sqrt(ρ/p), p = (σ_1 + σ_3)/2
  double kinetic_energy = 0;             // J per metre of depth
  double external_work = 0;              // work of the walls on the sample since the start, J
  double dissipated = 0;                 // by the contact laws since the start, J
  double stored = 0;                     // in the contact springs, J
  double ledger_residual = 0;            // (E_kin + E_stored + E_diss − E_0 − W_ext)/scale
  static const std::vector<FieldSpec<BiaxialRow>>& fields();
};

// The particles' positions at one instant, in id order (BiaxialResult::frames), and the box then.
struct PositionFrame {
  double eps1 = 0;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // the walls, m
  std::vector<double> x, y;                        // m
};

struct BiaxialResult {
  CaseStatus status = CaseStatus::ok;
  std::string message;
  double dt = 0, t_c = 0;
  double axial_strain_rate = 0;  // ε̇_1 used, 1/s
  double height0 = 0, width0 = 0;  // H_0, W_0 at the start of the shear (after consolidation), m
  double consolidated_solid_fraction = 0;  // φ at the start of the shear
  std::int64_t consolidation_steps = 0;
  double mean_diameter = 0;        // d̄ of the sample, m
  double k_n = 0;                  // the particles' normal stiffness at the expected overlap (TimeStepInfo), N/m
  bool fast_path = false;
  bool ledger_closed = true;
  double max_ledger_residual = 0;
  std::vector<BiaxialRow> rows;
  std::vector<FabricCurveRow> fabric;  // one per row (fabric_curves = 1)
  std::vector<PositionFrame> frames;   // at the start of the shear, every frame_interval and at the end
  std::vector<double> radius;          // in id order, m
  Timing timing;
};

// The biaxial test on a sample prepared with boundary = box (PrepConfig; dim 2).
BiaxialResult run_biaxial(const Sample& sample, const BiaxialConfig& cfg, const CaseObserver& observer = {});

// Curve rows as CSV (header: BiaxialRow::fields()), written atomically.
void write_biaxial_csv(const std::vector<BiaxialRow>& rows, const std::string& path);

}  // namespace rollbench::assemblies
