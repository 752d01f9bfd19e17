// rollbench — the assembly solver's ledger: the sums one force evaluation produces (Accum, taken
// per block and added in block order) and the energy bookkeeping of the run (dissipated per
// channel, boundary work, the remaps' work no spring receives), plus the cost counters. A part of
// the engine (engine.hpp); internal to rollbench_assemblies. Energy balance: docs/solver.md §1.7.
// Units: SI (J, W, N, N·m).
#pragma once

namespace rollbench::assemblies::detail {

// Sums a step or an output produces; one per block, added in block order.
struct Accum {
  double diss[4]{};    // normal, tangential, rolling, twisting: power, W
  double stored[4]{};  // J (measure steps only)
  double ext_power = 0;  // boundary power on the assembly, W
  // Σ F ⊗ d, N·m (measure steps only): [0..5] the symmetric part xx, yy, zz, xy, xz, yz;
  // [6..8] the antisymmetric part ½(F_x d_y − F_y d_x), ½(F_x d_z − F_z d_x), ½(F_y d_z − F_z d_y),
  // non-zero when the contact laws put a net torque on the particles (M1, M2; the contact-point
  // spring for unequal radii): then Σ F_x d_y = [3] + [6] and Σ F_y d_x = [3] − [6].
  double stress[9]{};
  // the elastic normal forces' part of the diagonal of Σ F ⊗ d: Σ F_n^el n_a d_a =
  // Σ F_n^el d_a²/|d|, N·m (measure steps only). An affine stretch of axis a changes every
  // overlap at rest: the normal springs take this part of the stretch's work. The rest of
  // (σ_aa V) does no work on anything the ledger holds: the normal dashpots and the tangential
  // springs respond to relative velocities, and the remap moves positions without any.
  double stress_elastic_normal[3]{};
  // Σ k_n d_a⁴/|d|², N·m² (measure steps only): a stretch by sf changes each overlap by
  // Δδ = −(sf − 1) d_a²/|d|, and a spring of tangent stiffness k_n takes ½ k_n Δδ² beyond F_n Δδ
  double remap_stiffness[3]{};
  double wall_force[4][3]{};  // force of the particles on each wall (Engine::wall_axis), N
  double n_contacts = 0, n_sliding = 0, n_rolling = 0, n_wall_contacts = 0;
  // one contact's F ⊗ d into `stress` (force F on the particle, d its branch vector)
  void add_virial(double Fx, double Fy, double Fz, double dx, double dy, double dz) {
    stress[0] += Fx * dx; stress[1] += Fy * dy; stress[2] += Fz * dz;
    stress[3] += 0.5 * (Fx * dy + Fy * dx);
    stress[4] += 0.5 * (Fx * dz + Fz * dx);
    stress[5] += 0.5 * (Fy * dz + Fz * dy);
    stress[6] += 0.5 * (Fx * dy - Fy * dx);
    stress[7] += 0.5 * (Fx * dz - Fz * dx);
    stress[8] += 0.5 * (Fy * dz - Fz * dy);
  }
  void add(const Accum& o) {
    for (int c = 0; c < 4; ++c) { diss[c] += o.diss[c]; stored[c] += o.stored[c]; }
    ext_power += o.ext_power;
    for (int c = 0; c < 9; ++c) stress[c] += o.stress[c];
    for (int c = 0; c < 3; ++c) stress_elastic_normal[c] += o.stress_elastic_normal[c], remap_stiffness[c] += o.remap_stiffness[c];
    for (int w = 0; w < 4; ++w)
      for (int c = 0; c < 3; ++c) wall_force[w][c] += o.wall_force[w][c];
    n_contacts += o.n_contacts; n_sliding += o.n_sliding; n_rolling += o.n_rolling;
    n_wall_contacts += o.n_wall_contacts;
  }
};

struct Ledger {
  // cumulative since the run's start, J
  double diss_total[4]{};  // normal, tangential, rolling, twisting
  double ext_work = 0;     // boundary work on the assembly
  double remap_work = 0;   // the affine remaps' work that reaches no spring (Engine::stretch_axis)
  // running cost counters: contact-steps and pair-steps evaluated
  double contact_steps = 0, pair_steps = 0;
  Accum last;  // the last step's sums (stress and stored energy filled on measure steps)

  // The ledger starts here: dissipation, external and remap work zeroed (the cost counters and
  // the last step's sums are kept).
  void reset_ledger() {
    for (double& d : diss_total) d = 0.0;
    ext_work = 0.0;
    remap_work = 0.0;
  }

  // The part's checkpoint fields in file order (S: this part or a class built on it, const when
  // writing).
  template <class A, class S>
  static void fields(A& ar, S& s) {
    ar(s.diss_total, s.ext_work, s.remap_work, s.contact_steps, s.pair_steps, s.last);
  }
};

}  // namespace rollbench::assemblies::detail
