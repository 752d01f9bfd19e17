// rollbench — no rolling resistance: the free-rotation reference.
// Source: none (docs/laws.md §4.12). Parameters: none. State: none. Torque: zero.
#pragma once

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct NoRolling {
  static constexpr LawInfo info{"none", LawKind::rolling, "no rolling resistance (free rotation reference)",
                                "docs/laws.md §4.12", "q_i = q_j = 0", "none",
      "free rotation reference"};
  using Params = NoParams;
  struct State {};
  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::always, false, Response::free, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::none;
  static Params with_strength(const StrengthTarget&) { return {}; }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }
  LoopForm loop_form(const PairPoint&, const PairMotion&) const {
    LoopForm f;
    f.response = Response::free;
    f.M_conj = f.M_i_cap = 0.0;
    f.form = "0 (no resistance)";
    return f;
  }
  Params p;
  NoRolling() = default;
  explicit NoRolling(const Params&) {}
  TorqueOutput evaluate(const ContactKinematics&, const NormalOutput&, State&) const { return {}; }
};

}  // namespace rollbench
