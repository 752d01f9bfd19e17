// rollbench tests — the one-place probe: a rolling law that exists only in the one-place test.
//
// Source: none of its own. It is Model 5's equations (rolling_spring.hpp `LudingSpring`,
// docs/laws.md §4.1) under another name and without Model 5's label, so that everything the harness
// computes for it must come out equal to what it computes for Model 5: the battery's figures and
// verdicts, the sweep's curves, the property suite's results. A harness that knew a law by a
// name-keyed table elsewhere would treat the probe differently (defaults instead of matched
// parameters, a missing closed form), and the comparison in one_place.sh would fail.
//
// Units: SI, as the law it reuses.
#pragma once

#include <string_view>

#include "rollbench/laws/rolling/rolling_spring.hpp"

namespace rollbench {

struct OnePlaceProbe : LudingSpring {
  static constexpr LawInfo info{
      "one_place_probe", LawKind::rolling, "test-only: Model 5's equations under another name (tests/one_place)",
      "tests/one_place/probe_law.hpp; the equations of docs/laws.md §4.1", LudingSpring::info.equation,
      LudingSpring::info.state, "exists only in the one-place test build"};
  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // Model 5's LAMMPS counterpart is Model 5's
  OnePlaceProbe() = default;
  // validated under its own name (errors name the law the user asked for)
  explicit OnePlaceProbe(const Params& params) {
    p = params;
    validate_params(info.name, p);
  }
};

}  // namespace rollbench
