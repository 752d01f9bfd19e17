// rollbench — the 3D step loops of the combinations outside the fast path (any_law.hpp
// dispatch_other).
#include "run_impl.hpp"

namespace rollbench::assemblies {

template <>
CaseResult run_dim<3, false>(const ModelChoice& model, const Sample& sample, const CaseConfig& cfg, const CaseObserver& observer,
                             const TimeStepInfo& ts, double dt, double gdot, double P0) {
  return detail::dispatch_other<true, CaseResult>(model, [&](const auto& m) { return detail::run_impl<3>(m, sample, cfg, observer, ts, dt, gdot, P0); });
}

}  // namespace rollbench::assemblies
