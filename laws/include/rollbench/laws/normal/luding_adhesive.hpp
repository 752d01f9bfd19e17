// rollbench — Luding's adhesive elasto-plastic normal law.
//
// Source: Luding (2008) Granular Matter 10:235, §2.1 (the normal law seed 000 uses); docs/laws.md
// §2.3.
// Hysteretic (elastic–plastic–adhesive) force, with δ_max the largest overlap reached:
//   δ_max^p = k_p/(k_p − k_1) · φ_f · 2 R_i R_j/(R_i + R_j)          (Luding 2008 eq. 7)
//   d       = min(δ_max, δ_max^p)
//   k_2     = k_1 + (k_p − k_1) d/δ_max^p                           (k_2 interpolated by δ_max)
//   δ_0     = (1 − k_1/k_2) d                                       (force-free overlap)
//   F_el    = k_1 δ            while loading at δ = δ_max < δ_max^p  (virgin branch)
//           = k_2 (δ − δ_0)    when unloading / reloading below δ_max
//           = −k_c δ           when k_2 (δ − δ_0) < −k_c δ           (adhesive branch)
// i.e. after δ_max ← max(δ_max, δ): F_el = max(k_2 (δ − δ_0), −k_c δ), which equals k_1 δ at
// δ = δ_max. Beyond δ_max^p the contact is elastic along k_p (δ − δ_0) (Luding 2008: k_2 = k_p
// for δ_max ≥ δ_max^p).
// Simplification kept visible: Luding's optional reduction of δ_max while the force slides
// down the adhesive branch is not implemented: here −k_c δ is a reversible branch.
//   Damping: F_n = F_el + γ_n dδ/dt (a viscous normal dashpot, Luding's γ_0; tension allowed).
//   Coulomb and rolling limits: F_lim = F_el + k_c δ ≥ 0 (Luding 2008 §2.2).
// The plastic radius uses the undeformed radii (wall: 2 R_i), so δ_max^p is fixed per contact.
// Parameters: k_1, k_p (≥ k_1), k_c (N/m), phi_f (−), gamma_n (kg/s).
// State: delta_max (m), the largest overlap reached.
// Energy: stored U(δ; d) = ∫_0^δ F_el ds (negative inside the adhesive well, zero at contact
// loss). Plastic dissipation depends on δ_max only: D(d) = ½ k_1 d² − U(d; d), and
// dD/dd = −∫_0^d ∂F_el/∂d ds ≥ 0 (∂F_el/∂d = k_2'(s − d) − (k_2 − k_1) ≤ 0); the step's
// dissipated power is [D(d_new) − D(d_old)]/Δt + γ_n δ̇².
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench {

struct LudingAdhesive {
  static constexpr LawInfo info{
      "luding_adhesive", LawKind::normal, "Luding's adhesive elasto-plastic normal law",
      "Luding 2008 Granular Matter 10:235 §2.1 eqs. 1-7 (seed 000's normal law); docs/laws.md §2.3",
      "F_el = k_1 δ (loading), k_2(δ − δ_0) (un/reloading), −k_c δ (adhesive); k_2 = k_1 + (k_p − k_1) δ_max/δ_max^p; "
      "F_n = F_el + γ_n dδ/dt",
      "delta_max: largest overlap reached, m",
      "elastic along k_p beyond δ_max^p; adhesive branch reversible (δ_max not lowered on it)"};

  struct Params {
    double k_1 = 1e5;      // loading (plastic) stiffness, N/m
    double k_p = 5e5;      // unloading stiffness at full plasticity, N/m (≥ k_1)
    double k_c = 0.0;      // adhesion ("cohesion") stiffness, N/m
    double phi_f = 0.05;   // dimensionless plastic flow depth, −
    double gamma_n = 0.0;  // normal viscous damping, kg/s
    static constexpr auto fields() {
      return std::array{positive("k_1", &Params::k_1, "N/m", "loading stiffness"),
                        positive("k_p", &Params::k_p, "N/m", "unloading stiffness at full plasticity (>= k_1)"),
                        nonneg("k_c", &Params::k_c, "N/m", "adhesion stiffness"),
                        positive("phi_f", &Params::phi_f, "-", "plastic flow depth relative to 2 R_i R_j/(R_i+R_j)"),
                        nonneg("gamma_n", &Params::gamma_n, "kg/s", "normal dashpot coefficient")};
    }
    void check(std::string_view law) const {
      if (k_p < k_1)
        throw ParameterError("law '" + std::string(law) + "': parameter 'k_p' = " + format_number(k_p) +
                             " is not allowed; allowed range [k_1 = " + format_number(k_1) + ", inf) (N/m)");
    }
  };
  struct State {
    double delta_max = 0;  // largest overlap reached, m
  };
  // traits.hpp: loading stiffness k_1 = k_n, k_p = plastic_ratio k_1, φ_f = plastic_depth, no
  // adhesion, and the constant dashpot of the linear oscillator at the loading stiffness for the
  // target's m_eff, γ_n = −2 ln e sqrt(m_eff k_1)/sqrt(π² + ln² e) (0 for e = 1)
  static Params with_stiffness(const NormalTarget& t) {
    const double le = std::log(t.restitution);
    const double gamma_n = t.restitution < 1 ? -2.0 * le * std::sqrt(t.m_eff * t.k_n) / std::sqrt(kPi * kPi + le * le) : 0.0;
    return Params{t.k_n, t.plastic_ratio * t.k_n, 0.0, t.plastic_depth, gamma_n};
  }
  // A scalar of the overlap history: the same for either order of the bodies.
  static State swapped(const State& s) { return s; }

  Params p;
  LudingAdhesive() = default;
  explicit LudingAdhesive(const Params& params) : p(params) { validate_params(info.name, p); }

  // The unloading branch fixed by d = min(δ_max, δ_max^p).
  struct Branch {
    double k2 = 0, delta0 = 0, delta_c = 0;  // stiffness, force-free overlap, start of the adhesive branch
  };
  Branch branch(double d, double delta_p) const {
    Branch b;
    // k_2 = k_1 + (k_p − k_1) d/δ_max^p (k_p = k_1: purely elastic, δ_max^p = ∞)
    b.k2 = p.k_p > p.k_1 ? p.k_1 + (p.k_p - p.k_1) * (d / delta_p) : p.k_1;
    // δ_0 = (1 − k_1/k_2) d
    b.delta0 = (1.0 - p.k_1 / b.k2) * d;
    // k_2(δ_c − δ_0) = −k_c δ_c
    b.delta_c = b.k2 * b.delta0 / (b.k2 + p.k_c);
    return b;
  }
  // F_el = max(k_2 (δ − δ_0), −k_c δ)
  double elastic_force(double delta, const Branch& b) const {
    return std::max(b.k2 * (delta - b.delta0), -p.k_c * delta);
  }
  // U = ∫_0^δ F_el ds: −½ k_c δ² on the adhesive branch (δ ≤ δ_c), else
  // −½ k_c δ_c² + ½ k_2 [(δ − δ_0)² − (δ_c − δ_0)²]. Both sides evaluated and selected (no
  // branch: the solver's contact loop vectorises; law.hpp).
  double energy(double delta, const Branch& b) const {
    const double adhesive = -0.5 * p.k_c * delta * delta;
    const double a = b.delta_c - b.delta0, c = delta - b.delta0;
    const double elastic = -0.5 * p.k_c * b.delta_c * b.delta_c + 0.5 * b.k2 * (c * c - a * a);
    return delta <= b.delta_c ? adhesive : elastic;
  }
  // Cumulative plastic dissipation D(d) = ½ k_1 d² − U(d; d)
  double plastic_work(double d, double delta_p) const {
    return 0.5 * p.k_1 * d * d - energy(d, branch(d, delta_p));
  }
  // δ_max^p = k_p/(k_p − k_1) φ_f 2 R_i R_j/(R_i + R_j)
  // (k_p = k_1: purely elastic, δ_max^p = ∞; a select, not an early return)
  double plastic_limit(const ContactKinematics& k) const {
    const double limit = p.k_p / (p.k_p - p.k_1) * p.phi_f * 2.0 * detail::harmonic_product(k.R_i, k.R_j);
    return p.k_p > p.k_1 ? limit : kInf;
  }

  NormalOutput evaluate(const ContactKinematics& k, State& s) const {
    NormalOutput out;
    const double delta = std::max(k.delta, 0.0);
    const double delta_p = plastic_limit(k);
    const double d_old = std::min(s.delta_max, delta_p);
    s.delta_max = std::max(s.delta_max, delta);
    const double d = std::min(s.delta_max, delta_p);
    const Branch b = branch(d, delta_p);
    const double f_el = elastic_force(delta, b);
    out.f_elastic = f_el;
    // F_lim = F_el + k_c δ
    out.f_limit = f_el + p.k_c * delta;
    // tangent stiffness dF_el/dδ of the branch in use: −k_c (adhesive), k_1 (virgin loading), k_2
    const bool adhesive = b.k2 * (delta - b.delta0) < -p.k_c * delta;
    // `&` of the three, not `&&` (GCC turns that into branches, which stop the vectorisation
    // of the solver's contact loop: a select between two branch masks is not supported)
    const bool virgin = (delta >= s.delta_max) & (d < delta_p) & (k.delta_dot > 0.0);
    out.k_n = adhesive ? -p.k_c : (virgin ? p.k_1 : b.k2);
    // F_n = F_el + γ_n dδ/dt
    out.f = f_el + p.gamma_n * k.delta_dot;
    out.stored_energy = energy(delta, b);
    const double plastic = d > d_old ? plastic_work(d, delta_p) - plastic_work(d_old, delta_p) : 0.0;
    out.power_dissipated = p.gamma_n * k.delta_dot * k.delta_dot + (k.dt > 0.0 ? plastic / k.dt : 0.0);
    return out;
  }
};

}  // namespace rollbench
