// rollbench — the biaxial test's step loops of the models off the fast path (any_law.hpp dispatch_other).
#include "biaxial_impl.hpp"

namespace rollbench::assemblies {

template <>
BiaxialResult run_biaxial_dispatch<false>(const ModelChoice& model, const ModelChoice& wall_model, const Sample& s,
                                          const BiaxialConfig& cfg, const CaseObserver& obs, const TimeStepInfo& ts,
                                          double dt, double rate, double S3) {
  return detail::dispatch_other<false, BiaxialResult>(model, [&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    return detail::biaxial_impl(m, detail::model_like<M>(wall_model), s, cfg, obs, ts, dt, rate, S3);
  });
}

}  // namespace rollbench::assemblies
