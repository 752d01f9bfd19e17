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
    // worked on in a local and stored once, branch-free (stick and slip both evaluated), so that
    // the solver's contact loop vectorises (epsd.hpp: in-place history updates and a
    // `slip ? a : 1.0` scale both stop GCC's vectorisation)
    Vec3 M = history_to_current_frame(s.M, k);
    const Vec3 M_old = M;
    // M += −K_r Δθ_r
    M += (-K_r * k.dt) * k.w_rel_t;
    const Vec3 M_trial = M;
    const double m2 = norm2(M);
    const bool slip = m2 > M_max * M_max;
    // at the limit |M| = α r N: scale = M_max/|M| there, else 1, as min(1, M_max/|M|) (0/0 gives
    // 1: a zero moment stays zero; with N = 0 every moment goes to zero)
    const double scale = std::min(1.0, M_max / std::sqrt(m2));
    M = scale * M;
    s.M = M;
    // mean spring torque × slip rotation (the trapezoidal booking of law.hpp's slider; exactly 0
    // below the limit, where M = M_trial); a step that reverses the spring, M_old·M_trial < 0,
    // books the energy the cap removes
    const double w = dot(M_old, M_trial) >= 0.0 ? dot(M_old + M, M_trial - M) : norm2(M_trial) - norm2(M);
    const double slip_energy = K_r > 0.0 ? w / (2.0 * K_r) : 0.0;
    out.slipping = slip;
    out.torque_i = M;
    out.torque_j = -M;
    out.stored_energy = K_r > 0.0 ? norm2(M) / (2.0 * K_r) : 0.0;
    out.power_dissipated = k.dt > 0.0 ? slip_energy / k.dt : 0.0;
    out.max_torque = M_max;
    return out;
  }
};

}  // namespace rollbench
