// rollbench — the one step loop of every loading path: the engine's step with a control policy
// around it. The preparation's compression (prep.cpp), the shear cell with its stress servo and
// hold phase (run_impl.hpp), and the biaxial test's consolidation and platens (biaxial_impl.hpp)
// are each a policy of this loop. Internal to rollbench_assemblies.
//
// A control policy answers two questions per step `next` (= the step count after the step):
//   measure(next)            — is it a measure step? The step then fills the stress and stored
//                              energy sums (Engine::last), which servos and output rows read;
//                              otherwise only the forces and the ledger's powers are computed;
//   after_step(next, measured) — what the loading path does with the step's forces: servo the
//                              boundary, record a row, stop (return false), or throw.
// The loop owns what every path shares: the step and the stop on a non-finite quantity, with the
// message naming the first particle and quantity that is not finite (Engine::check_finite).
// Units: none of its own.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

namespace rollbench::assemblies::detail {

template <class Measure, class AfterStep>
struct ControlPolicy {
  Measure measure;      // bool(std::int64_t next)
  AfterStep after_step;  // bool(std::int64_t next, bool measured): false stops the loop
};
template <class Measure, class AfterStep>
ControlPolicy<Measure, AfterStep> control_policy(Measure measure, AfterStep after_step) {
  return {std::move(measure), std::move(after_step)};
}

enum class LoopEnd {
  reached,    // the step count reached end_step
  stopped,    // the policy stopped the loop
  nonfinite,  // a step produced a non-finite position, spin, force or contact power
};
struct LoopResult {
  LoopEnd end = LoopEnd::reached;
  std::string message;  // LoopEnd::nonfinite: what is not finite, and where
};

// Steps e (started: Engine::start) until its step count is end_step or the policy stops it.
template <class E, class Policy>
LoopResult step_loop(E& e, std::int64_t end_step, Policy&& policy) {
  while (e.step_count < end_step) {
    const std::int64_t next = e.step_count + 1;
    const bool measured = policy.measure(next);
    const bool ok = measured ? e.template step<true>() : e.template step<false>();
    if (!ok) {
      const auto fail = e.check_finite();
      return {LoopEnd::nonfinite, fail.failed ? fail.message
                                              : "a contact's force or power is not finite at step " + std::to_string(e.step_count)};
    }
    if (!policy.after_step(next, measured)) return {LoopEnd::stopped, {}};
  }
  return {};
}

}  // namespace rollbench::assemblies::detail
