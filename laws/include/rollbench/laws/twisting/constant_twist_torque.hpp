// rollbench — constant twisting torque against the relative spin about the normal.
//
// Source: Holmes et al. (2016) (seed 002, twisting friction); docs/laws.md §4.13:
//   q_i = −μ_o R* |F_n| sign(ω_rel·n) n,   q_j = −q_i     (sign(0) = 0)
// F_n is the total normal force.
// Parameters: mu_o (−). State: none.
// Expected verdicts: objective; no static state (chatter about n); rectangle loop.
// Energy: all work is dissipated, power = μ_o R* |F_n| |ω_rel·n| ≥ 0.
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct ConstantTwistTorque {
  static constexpr LawInfo info{
      "constant_twist_torque", LawKind::twisting, "constant twisting torque against the relative spin about n",
      "Holmes et al. 2016 (seed 002); docs/laws.md §4.13 (twisting)", "q_i = −μ_o R* |F_n| sign(ω_rel·n) n, q_j = −q_i",
      "none",
      "no static state"};
  struct Params {
    double mu_o = 0.1;  // twisting friction coefficient, −
    static constexpr auto fields() {
      return std::array{nonneg("mu_o", &Params::mu_o, "-", "twisting friction coefficient (lever arm R*)")};
    }
  };
  struct State {};
  static constexpr std::string_view label = "";
  static constexpr Expectation expected{Objectivity::always, false, Response::constant_torque, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static Params with_strength(const StrengthTarget& t) { return {t.mu_r}; }  // lever R*
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  Params p;
  ConstantTwistTorque() = default;
  explicit ConstantTwistTorque(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State&) const {
    const double M = p.mu_o * k.R_star * std::abs(fn.f);
    const double sgn = k.w_rel_n > 0.0 ? 1.0 : (k.w_rel_n < 0.0 ? -1.0 : 0.0);
    TorqueOutput out;
    // q_i = −μ_o R* |F_n| sign(ω_rel·n) n
    out.torque_i = (-M * sgn) * k.n;
    out.torque_j = -out.torque_i;
    out.power_dissipated = M * std::abs(k.w_rel_n);
    out.max_torque = M;
    out.slipping = sgn != 0.0;
    return out;
  }
};

}  // namespace rollbench
