// rollbench — no twisting resistance. Source: none. Parameters: none. State: none.
#pragma once

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct NoTwisting {
  static constexpr LawInfo info{"none", LawKind::twisting, "no twisting resistance", "docs/laws.md §4.13", "q = 0",
                                "none",
      ""};
  using Params = NoParams;
  struct State {};
  static constexpr std::string_view label = "";
  static constexpr Expectation expected{Objectivity::always, false, Response::free, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::none;
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static Params with_strength(const StrengthTarget&) { return {}; }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }
  Params p;
  NoTwisting() = default;
  explicit NoTwisting(const Params&) {}
  TorqueOutput evaluate(const ContactKinematics&, const NormalOutput&, State&) const { return {}; }
};

}  // namespace rollbench
