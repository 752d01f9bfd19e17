// rollbench — the 2D step loops of the fast path, one per combination of any_law.hpp's
// FastNormalLaws × FastRollingLaws × FastTwistingLaws (dispatch_fast_path).
#include "run_impl.hpp"

namespace rollbench::assemblies {

template <>
CaseResult run_dim<2, true>(const ModelChoice& model, const Sample& sample, const CaseConfig& cfg, const CaseObserver& observer,
                            const TimeStepInfo& ts, double dt, double gdot, double P0) {
  return detail::dispatch_fast_path(model, [&](const auto& m) { return detail::run_impl<2>(m, sample, cfg, observer, ts, dt, gdot, P0); });
}

}  // namespace rollbench::assemblies
