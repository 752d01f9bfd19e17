// rollbench — viscous rolling torque capped at the constant-torque limit.
//
// Source: Holmes et al. (2016) eq. 8 (seed 002, after their ref. [9]); docs/laws.md §4.9:
//   q_i = −min(μ_r R* |F_n|, η_v |ω_rel,t|) ω̂_rel,t,   q_j = −q_i
// Seed 002 writes eq. 8 with one coefficient for both arguments, which is dimensionally
// inconsistent; here the viscous branch has its own coefficient η_v (N·m·s/rad), so the law is
// a constant directional torque regularised below the spin ω_c = μ_r R* |F_n|/η_v.
// Parameters: mu_r (−), eta_v (N·m·s/rad, > 0). State: none.
// Expected verdicts: objective; no static state (below ω_c it is a linear viscous torque, which
// never holds); rectangle loop with rounded corners; rate independent only above ω_c.
// Energy: all work is dissipated, power = min(M_m, η_v |ω_rel,t|) |ω_rel,t| ≥ 0.
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct CappedViscousTorque {
  static constexpr LawInfo info{
      "capped_viscous_torque", LawKind::rolling, "viscous rolling torque capped at μ_r R* |F_n|",
      "Holmes et al. 2016 (seed 002) eq. 8; docs/laws.md §4.9",
      "q_i = −min(μ_r R* |F_n|, η_v |ω_rel,t|) ω̂_rel,t, q_j = −q_i", "none",
      "own viscous coefficient η_v (N·m·s/rad): eq. 8 uses one symbol for both"};
  struct Params {
    double mu_r = 0.1;    // rolling friction coefficient of the cap, −
    double eta_v = 1e-4;  // viscous coefficient below the cap, N·m·s/rad
    static constexpr auto fields() {
      return std::array{nonneg("mu_r", &Params::mu_r, "-", "rolling friction coefficient of the cap (lever arm R*)"),
                        positive("eta_v", &Params::eta_v, "N*m*s/rad", "viscous rolling coefficient below the cap")};
    }
  };
  struct State {};
  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::always, false, Response::capped_viscous, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  // cap μ_r R* |F_n| = t.M_m(), reached at the spin t.omega_c
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.mu_r = t.mu_r;
    q.eta_v = t.M_m() / t.omega_c;
    return q;
  }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const {
    LoopForm f;
    f.response = Response::capped_viscous;
    f.M_conj = f.M_i_cap = p.mu_r * pp.R_star() * std::abs(pp.F_n);
    f.c_conj = p.eta_v;
    f.form = "4 min(μ_r R* |F_n|, η_v θ̇) θ_a";
    return f;
  }
  Params p;
  CappedViscousTorque() = default;
  explicit CappedViscousTorque(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State&) const {
    const double M_m = p.mu_r * k.R_star * std::abs(fn.f);
    const double w = norm(k.w_rel_t);
    // |q| = min(μ_r R* |F_n|, η_v |ω_rel,t|)
    const double M = std::min(M_m, p.eta_v * w);
    TorqueOutput out;
    out.torque_i = -M * unit_or_zero(k.w_rel_t);
    out.torque_j = -out.torque_i;
    out.power_dissipated = M * w;
    out.max_torque = M_m;
    out.slipping = p.eta_v * w >= M_m && w > 0.0;
    return out;
  }
};

}  // namespace rollbench
