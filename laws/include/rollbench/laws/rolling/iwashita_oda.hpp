// rollbench — Iwashita & Oda rolling resistance (spring and slider on the relative rotation).
//
// Source: Iwashita & Oda (1998) J. Eng. Mech. 124:285, as written in Mohamed & Gutierrez (2010)
// eqs. 4–9 (seed 001, docs/references.md; their PFC implementation); docs/laws.md §4.11:
//   Δθ_r = ω_rel,t Δt;  M ← M carried into the current contact frame (history_to_current_frame)
//   M += −K_r Δθ_r                                   (eq. 4, incremental; resisting)
//   K_r = 2 r N J_n                                  (eq. 5, J_n ∈ [0.25, 0.5], 0.5 for discs)
//   |M| > α r N  ⇒  M = α r N M̂  (slip)             (eqs. 6, 7, 9)
//   r = 2 R_i R_j/(R_i + R_j)                         (eq. 8; wall limit r = 2 R_i)
//   q_i = M, q_j = −q_i
// N is the elastic normal force, with the seed's "no-tension joint": N = max(F_n^el, 0), so a
// contact without compression carries no moment. The seed's rolling dashpot is not given by an
// equation there and is not implemented. K_r has units N·m/rad; r uses the undeformed radii.
// Parameters: alpha (−), J_n (−). State: M (N·m), the rolling moment on i.
// Expected verdicts (docs/laws.md §6): objective (with the projection); rate independent; holds a
// static state; parallelogram loop 4 α r N (θ_a − θ_y).
// Energy: stored |M|²/(2 K_r); dissipated on slip (M_old + M)·(M_trial − M)/(2 K_r Δt) (law.hpp). Because
// K_r ∝ N, the stored energy changes with N at fixed M: under normal-load cycling the ledger does
// not close (measured by the battery, docs/battery.md §A5).
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct IwashitaOda {
  static constexpr LawInfo info{
      "iwashita_oda", LawKind::rolling, "Iwashita-Oda rolling spring and slider on the relative rotation",
      "Iwashita & Oda 1998; Mohamed & Gutierrez 2010 eqs. 4-9 (seed 001); docs/laws.md §4.11",
      "M += −K_r ω_rel,t Δt, K_r = 2 r N J_n, |M| ≤ α r N, r = 2R_iR_j/(R_i+R_j); q_i = M, q_j = −q_i",
      "M: rolling moment on i, N*m (kept in the tangent plane)",
      "N = max(F_n^el, 0) (no-tension joint); no dashpot (none given); K_r ∝ N"};
  struct Params {
    double alpha = 0.1;  // rolling friction coefficient α, −
    double J_n = 0.5;    // stiffness shape factor, −
    static constexpr auto fields() {
      return std::array{nonneg("alpha", &Params::alpha, "-", "rolling friction coefficient (lever arm r = 2R_iR_j/(R_i+R_j))"),
                        in_range("J_n", &Params::J_n, "-", 0.25, 0.5, "rolling stiffness factor, K_r = 2 r N J_n")};
    }
  };
  struct State {
    Vec3 M;  // rolling moment on i, N·m
  };
  // i ↔ j: ω_rel,t → −ω_rel,t, so the moment on the new i is the old moment on j.
  static State swapped(const State& s) { return {-s.M}; }

  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::elastic;
  // M_m = α r N = t.M_m(): α = μ_r R*/r (r = 2 R_i R_j/(R_i + R_j)); the stiffness is the source's
  // own, K_r = 2 r N J_n with J_n = 0.5 (discs), not t.k_r
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.alpha = t.mu_r * t.contact.R_star / t.contact.r_io();
    return q;
  }
  double angular_stiffness(const ReferenceContact& c) const { return 2.0 * c.r_io() * std::max(c.F_n, 0.0) * p.J_n; }
  // r = 2 R_i R_j/(R_i + R_j) (undeformed radii), N = max(F_n^el, 0)
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const {
    const double r = 2.0 * pp.R_i * pp.R_j / (pp.R_i + pp.R_j), N = std::max(pp.F_el, 0.0);
    LoopForm f;
    f.response = Response::elastic_plastic;
    f.M_conj = f.M_i_cap = p.alpha * r * N;
    f.k_i = 2.0 * r * N * p.J_n;
    f.theta_y0 = f.theta_y = p.alpha / (2.0 * p.J_n);
    f.form = "4 α r N (θ_a − α/(2 J_n)), r = 2 R_i R_j/(R_i + R_j)";
    return f;
  }
  Params p;
  IwashitaOda() = default;
  explicit IwashitaOda(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    TorqueOutput out;
    // r = 2 R_i R_j/(R_i + R_j) (wall: 2 R_i)
    const double r = 2.0 * detail::harmonic_product(k.R_i, k.R_j);
    const double N = std::max(fn.f_elastic, 0.0);
    // K_r = 2 r N J_n
    const double K_r = 2.0 * r * N * p.J_n;
    // slip threshold α r N
    const double M_max = p.alpha * r * N;
    // M += −K_r Δθ_r, capped at α r N (law.hpp: branch-free, stored once, so that the solver's
    // contact loop vectorises)
    const CappedSpringStep sp = capped_rotational_spring(history_to_current_frame(s.M, k), k.w_rel_t, K_r, M_max, k.dt);
    s.M = sp.M;
    out.slipping = sp.slipping;
    out.torque_i = sp.M;
    out.torque_j = -sp.M;
    out.stored_energy = sp.stored_energy;
    out.power_dissipated = k.dt > 0.0 ? sp.slip_energy / k.dt : 0.0;
    out.max_torque = M_max;
    return out;
  }
};

}  // namespace rollbench
