// rollbench — the assembly solver's time step: the definitions of Engine's integrator (engine.hpp
// declares them). Velocity Verlet in kick–drift–kick form with the half kicks of consecutive steps
// fused (leapfrog; docs/solver.md §1): v(t+½Δt) = v(t−½Δt) + a(t) Δt, x(t+Δt) = x(t) + v(t+½Δt) Δt,
// the same for ω with I; then the boundary's motion (Lees–Edwards offset, walls), the skin test
// and rebuild, and the forces. Also the servos' affine stretch and the non-finite check.
// Internal to rollbench_assemblies. Units: SI.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine.hpp"

namespace rollbench::assemblies::detail {

// Wrap positions into the box (LE: crossing g shifts x by the offset and v_x by γ̇ L_g; the
// kinetic-energy change is boundary work).
template <int DIM, class Model>
inline void Engine<DIM, Model>::wrap_positions() {
  const double V = shear_rate * L[G];
  double dke = 0;
  for (std::size_t p = 0; p < n(); ++p) {
    Vec3& q = x[p];
    if (lees()) {
      double& g = comp(q, G);
      while (g >= lo[G] + L[G]) {
        g -= L[G]; q.x -= lees_offset;
        const double vx_old = v[p].x + 0.5 * setup.dt * f[p].x * inv_m[p];
        const double vx_new = vx_old - V;
        dke += 0.5 * m[p] * (vx_new * vx_new - vx_old * vx_old);
        v[p].x -= V;
      }
      while (g < lo[G]) {
        g += L[G]; q.x += lees_offset;
        const double vx_old = v[p].x + 0.5 * setup.dt * f[p].x * inv_m[p];
        const double vx_new = vx_old + V;
        dke += 0.5 * m[p] * (vx_new * vx_new - vx_old * vx_old);
        v[p].x += V;
      }
    }
    if (periodic(0)) q.x -= L[0] * std::floor((q.x - lo[0]) / L[0]);
    if (DIM == 3) q.y -= L[1] * std::floor((q.y - lo[1]) / L[1]);
  }
  ext_work += dke;
}

// v += kick_factor a Δt (the fused half kicks), then x += v Δt if drift.
// Returns the largest squared displacement relative to the imposed flow since the rebuild;
// `bad` is set if any position or spin is not finite (NaN compares false).
template <int DIM, class Model>
inline double Engine<DIM, Model>::kick_drift(double kick_factor, bool drift, double dstrain, bool& bad) {
  const double dt = setup.dt;
  const std::size_t N = n();
  const int nt = setup.threads;
  double max_u2 = 0;
  int nbad = 0;
  const double gm = g_mid();
  const double sb = strain_since_build + dstrain;
  Vec3* __restrict px = x.data();
  Vec3* __restrict pv = v.data();
  Vec3* __restrict pw = w.data();
  const Vec3* __restrict pf_ = f.data();
  const Vec3* __restrict pt_ = t.data();
  const Vec3* __restrict px0 = x0.data();
  const double* __restrict pim = inv_m.data();
  const double* __restrict piI = inv_I.data();
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1) reduction(max : max_u2) reduction(+ : nbad)
  for (std::size_t p = 0; p < N; ++p) {
    pv[p] += (kick_factor * dt * pim[p]) * pf_[p];
    pw[p] += (kick_factor * dt * piI[p]) * pt_[p];
    if constexpr (DIM == 2) { pw[p].x = 0; pw[p].y = 0; }
    if (drift) {
      px[p] += dt * pv[p];
      Vec3 u = px[p] - px0[p];
      u.x -= sb * (comp(px0[p], G) - gm);
      const double u2 = norm2(u);
      max_u2 = std::max(max_u2, u2);
      if (!(u2 + norm2(pw[p]) <= 1e300)) ++nbad;
    }
  }
  bad = nbad > 0;
  return max_u2;
}

// The first non-finite quantity (particle, name) or none.
template <int DIM, class Model>
inline typename Engine<DIM, Model>::Failure Engine<DIM, Model>::check_finite() const {
  for (std::size_t p = 0; p < n(); ++p) {
    const char* q = nullptr;
    if (!is_finite(f[p])) q = "force";
    else if (!is_finite(t[p])) q = "torque";
    else if (!is_finite(x[p])) q = "position";
    else if (!is_finite(v[p])) q = "velocity";
    else if (!is_finite(w[p])) q = "angular velocity";
    if (q) {
      return {true, std::string(q) + " of particle id " + std::to_string(id[p]) + " is not finite at step " +
                        std::to_string(step_count) + " (time " + format_number(time) + " s)"};
    }
  }
  return {};
}

// Affine stretch of axis a by factor sf about lo[a] (servo, compression), with the virial of
// the last measure step (last: Accum::stress, stress_elastic_normal, remap_stiffness; the caller
// stretches after a measure step). The boundary's work on the contacts is −(sf − 1) Σ F_a d_a,
// but the remap moves positions at zero relative velocity, so only the elastic normal forces'
// part, −(sf − 1) Σ F_n^el n_a d_a, reaches anything the ledger holds (the overlaps change, and
// with them the normal springs' energy or, on a plastic branch, the law's booked dissipation).
// The rest — the normal dashpots' part and the tangential forces' (their springs, and the
// rolling and twisting ones, integrate relative velocities) — is received by nothing: it is
// booked as `remap_work` (J, reported apart: an inconsistency of the affine remap itself, not a
// loss of any law). The springs' share is booked as external work to second order,
// + ½ (sf − 1)² Σ k_n d_a⁴/|d|² (the trapezoid of their force over the jump; that sum is
// Accum::remap_stiffness).
template <int DIM, class Model>
inline void Engine<DIM, Model>::stretch_axis(int a, double sf) {
  const double sigma_aa_V = last.stress[a], sigma_el_aa_V = last.stress_elastic_normal[a], remap_k_aa = last.remap_stiffness[a];
  const double l0 = lo[a];
  for (std::size_t p = 0; p < n(); ++p) {
    comp(x[p], a) = l0 + (comp(x[p], a) - l0) * sf;
    comp(x0[p], a) = l0 + (comp(x0[p], a) - l0) * sf;
  }
  L[a] *= sf;
  ext_work += -(sf - 1.0) * sigma_el_aa_V + 0.5 * (sf - 1.0) * (sf - 1.0) * remap_k_aa;
  remap_work += -(sf - 1.0) * (sigma_aa_V - sigma_el_aa_V);
  stretch_since_build += std::abs(sf - 1.0);
}

template <int DIM, class Model>
inline bool Engine<DIM, Model>::needs_rebuild(double max_u2, double dstrain) const {
  const double aff = (std::abs(strain_since_build + dstrain) + stretch_since_build) * r_cut;
  bool rb = 2.0 * std::sqrt(max_u2) + aff >= 0.95 * setup.skin;
  if (!lees()) {
    // a particle not near a wall at the rebuild was ≥ R + skin from it: it can touch only after
    // it and the wall have closed the skin between them (the wall moves with the servo)
    double shift = 0;
    for (int wl = 0; wl < n_walls(); ++wl) shift = std::max(shift, std::abs(wall_plane(wl) - wall_build[wl]));
    rb = rb || std::sqrt(max_u2) + shift >= 0.95 * setup.skin;
  }
  return rb;
}

// One step: kick + drift, boundary motion, rebuild if needed, forces. Before the first step
// call start().
template <int DIM, class Model>
template <bool Measure>
inline bool Engine<DIM, Model>::step() {
  const double dt = setup.dt;
  const double dstrain = shear_rate * dt;
  bool bad = false;
  const double max_u2 = kick_drift(1.0, true, dstrain, bad);
  time += dt;
  ++step_count;
  if (lees()) {
    lees_offset += shear_rate * L[G] * dt;
    lees_offset -= L[0] * std::floor(lees_offset / L[0]);
  } else {
    // the walls move along their axes (bottom/low first: lo moves, L takes the difference)
    for (int wl = 0; wl < n_walls(); wl += 2) {
      const int a = wall_axis(wl);
      const double v_lo = comp(wall_vel[wl], a), v_hi = comp(wall_vel[wl + 1], a);
      if (v_lo != 0.0) lo[a] += v_lo * dt;
      L[a] += (v_hi - v_lo) * dt;
    }
  }
  strain += dstrain;
  if (bad) return false;
  const bool rb = needs_rebuild(max_u2, dstrain);
  strain_since_build += dstrain;
  if (rb) rebuild();
  compute_forces<Measure>();
  const double chk = last.diss[0] + last.diss[1] + last.diss[2] + last.diss[3] + last.ext_power;
  return std::isfinite(chk);
}

template <int DIM, class Model>
inline void Engine<DIM, Model>::start() {
  rebuild();
  compute_forces<true>();
  // between steps v holds v(t − ½Δt): the first step's kick then gives v(½Δt) = v(0) + ½ a(0) Δt
  bool bad = false;
  kick_drift(-0.5, false, 0.0, bad);
}

}  // namespace rollbench::assemblies::detail
