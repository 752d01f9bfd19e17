// rollbench — constant directional torque (rolling friction "case (i)").
//
// Source: Ai et al. (2011) Powder Technol. 206:269 model A; Holmes et al. (2016) eqs. 4–6
// (seed 002); docs/laws.md §4.7:
//   q_i = −μ_r R* |F_n| ω̂_rel,t,   q_j = −q_i
// with R* the reduced lever-arm radius of kinematics.hpp (docs/laws.md §1; Holmes's "rolling radius"
// r_i r_j/(r_i + r_j) with corrected radii) and F_n the total normal force. Equals Model 3
// (`relative_constant_torque`) with μ'_r = μ_r R*.
// Parameters: mu_r (−). State: the previous torque, for the energy booking only (law.hpp).
// Expected verdicts (docs/laws.md §6): objective; torque magnitude rate independent, response not;
// no static state (the torque flips with the sign of a vanishing spin: chatter); rectangular
// loop 4 M_m θ_a.
// Energy: all work is dissipated; booked as the work of the leapfrog kick, −½(q_prev + q)·ω_rel Δt
// (law.hpp): μ_r R* |F_n| |ω_rel,t| in steady rolling, zero over a chatter (its net work).
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct ConstantDirectionalTorque {
  static constexpr LawInfo info{
      "constant_directional_torque", LawKind::rolling, "constant torque against the relative rolling spin (Ai model A)",
      "Ai et al. 2011 model A; Holmes et al. 2016 (seed 002) eqs. 4-6; docs/laws.md §4.7",
      "q_i = −μ_r R* |F_n| ω̂_rel,t, q_j = −q_i", "q_prev (N·m, booking only)",
      "= M3 with μ'_r = μ_r R*; no static state"};
  struct Params {
    double mu_r = 0.1;  // rolling friction coefficient, −
    static constexpr auto fields() {
      return std::array{nonneg("mu_r", &Params::mu_r, "-", "rolling friction coefficient (lever arm R*)")};
    }
  };
  // q_i of the previous step, for the energy booking only (law.hpp): never changes the torque
  struct State {
    Vec3 q_prev;  // N·m
  };
  static constexpr bool state_books_only = true;
  // i ↔ j: the torque on the new i is the old q_j = −q_i
  static State swapped(const State& s) { return {-1.0 * s.q_prev}; }
  static constexpr std::string_view label = "";
  // LIGGGHTS `rolling_friction cdt` (src/rolling_model_cdt.h, 3.8) is this law with R* from the
  // radii and, on a wall, |F_n| from the elastic force k_n (R − r); μ_r = coefficientRollingFriction.
  static constexpr std::array engine_counterparts{EngineCounterpart{"liggghts", "rolling_friction cdt"}};
  static Params for_engine(const EngineRolling& e) { return {e.mu_r}; }
  static EngineRolling engine_inputs(const Params& q, EngineRolling e) {  // the inverse (`rollbench export`)
    e.mu_r = q.mu_r;
    return e;
  }
  static constexpr Expectation expected{Objectivity::always, false, Response::constant_torque, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  static Params with_strength(const StrengthTarget& t) { return {t.mu_r}; }  // lever R*
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const {
    LoopForm f;
    f.response = Response::constant_torque;
    f.M_conj = f.M_i_cap = p.mu_r * pp.R_star() * std::abs(pp.F_n);
    f.form = "4 μ_r R* |F_n| θ_a";
    return f;
  }
  Params p;
  ConstantDirectionalTorque() = default;
  explicit ConstantDirectionalTorque(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const double M = p.mu_r * k.R_star * std::abs(fn.f);
    // q_i = −μ_r R* |F_n| ω̂_rel,t
    return constant_torque_against_rolling(M, k, s);
  }
};

}  // namespace rollbench
