// rollbench benchmarks — one contact evaluation per law: geometry + kinematics + normal +
// tangential + rolling + twisting through ContactModel, ns per contact, in stick and in slip.
//
// The laws are taken from the registry's variants (registry.hpp), so a law added there is
// benchmarked without touching this file: every rolling law with the preferred twisting law,
// and every twisting law with Model 5 (the rolling law labelled M5). Normal and tangential laws are the
// linear spring–dashpot and the spring–dashpot–slider (the race's contact). Counters:
//   ns_per_contact  wall time per contact evaluation
//   slip_t, slip_r  fraction of evaluations whose tangential / rolling law took its slip branch
//                   (measured: shows that the regime is the one the name says)
// Benchmarks measure; they never assert.
#include <benchmark/benchmark.h>

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "contact_fixtures.hpp"
#include "rollbench/laws/contact_model.hpp"

namespace rollbench::bench {
namespace {

// Call f(std::type_identity<Alt>{}) for every alternative of a std::variant.
template <class Variant, class F>
void for_each_alternative(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::type_identity<std::variant_alternative_t<I, Variant>>{}), ...);
  }(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// The twisting law paired with every rolling law: the first twisting spring–dashpot–slider
// (response elastic_plastic, like Model 5's), else the first law with a torque, else the free one.
template <class Variant>
constexpr std::size_t preferred_twisting_index() {
  constexpr std::size_t n = std::variant_size_v<Variant>;
  std::size_t pick = n, first_real = n;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    auto consider = [&](std::size_t idx, const Expectation& e) {
      if (e.response == Response::elastic_plastic && pick == n) pick = idx;
      if (e.response != Response::free && first_real == n) first_real = idx;
    };
    (consider(I, std::variant_alternative_t<I, Variant>::expected), ...);
  }(std::make_index_sequence<n>{});
  return pick < n ? pick : (first_real < n ? first_real : 0);
}

using PreferredTwisting = std::variant_alternative_t<preferred_twisting_index<TwistingLaw>(), TwistingLaw>;

// Each law with its registered default parameters, validated through the registry.
template <class Law, class Variant, class Cat>
Law registered_default() {
  return std::get<Law>(Cat::make(Law::info.name));
}

template <class Model>
void run_contacts(benchmark::State& st, const Model& model, const FixtureSpec& spec) {
  const Fixture fx = make_fixture(spec);
  const std::size_t n = fx.pass[0].size();
  std::vector<typename Model::State> states(n);
  Vec3 sink_f, sink_q;
  double slipped_t = 0, slipped_r = 0;
  std::size_t pass = 0;
  auto one_pass = [&](bool count) {
    const auto& batch = fx.pass[pass & 1];
    ++pass;
    for (std::size_t c = 0; c < n; ++c) {
      const ContactKinematics k = kinematics_of(batch[c], fx.dt);
      const ContactOutput out = model.evaluate(k, states[c]);
      sink_f += out.force_i;
      sink_q += out.torque_i + out.torque_j;
      if (count) {
        slipped_t += out.tangential.slipping ? 1.0 : 0.0;
        slipped_r += out.rolling.slipping ? 1.0 : 0.0;
      }
    }
  };
  // warm-up: slip fixtures need ~20 passes to bring the springs to their limits
  for (int w = 0; w < 64; ++w) one_pass(false);
  std::size_t evaluated = 0;
  for (auto _ : st) {
    one_pass(true);
    evaluated += n;
    benchmark::DoNotOptimize(sink_f);
    benchmark::DoNotOptimize(sink_q);
  }
  st.SetItemsProcessed(static_cast<int64_t>(evaluated));
  // ns per contact: the rate counter of (contacts × 1e-9), inverted
  st.counters["ns_per_contact"] = benchmark::Counter(static_cast<double>(evaluated) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  const double denom = evaluated > 0 ? static_cast<double>(evaluated) : 1.0;
  st.counters["slip_t"] = slipped_t / denom;
  st.counters["slip_r"] = slipped_r / denom;
  st.counters["contacts_per_batch"] = static_cast<double>(n);
}

template <class R, class W>
void register_model(std::string_view series, std::string_view law_name, bool wall = false) {
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, R, W>;
  const M model{registered_default<LinearSpringDashpot, NormalLaw, NormalLaws>(),
                registered_default<TangentialSpringDashpotSlider, TangentialLaw, TangentialLaws>(),
                registered_default<R, RollingLaw, RollingLaws>(), registered_default<W, TwistingLaw, TwistingLaws>()};
  for (const Regime regime : {Regime::stick, Regime::slip}) {
    const std::string name = "contact/" + std::string(series) + "/" + std::string(law_name) + "/" +
                             (regime == Regime::stick ? "stick" : "slip");
    FixtureSpec spec;
    spec.regime = regime;
    spec.wall = wall;
    benchmark::RegisterBenchmark(name.c_str(), [model, spec](benchmark::State& st) { run_contacts(st, model, spec); })
        ->Unit(benchmark::kMicrosecond);
  }
}

// Geometry and kinematics alone: the part every law shares.
void kinematics_only(benchmark::State& st) {
  const Fixture fx = make_fixture(FixtureSpec{});
  Vec3 sink;
  std::size_t evaluated = 0;
  for (auto _ : st) {
    for (const auto& p : fx.pass[0]) {
      const ContactKinematics k = kinematics_of(p, fx.dt);
      sink += k.v_t + k.w_rel_t;
    }
    evaluated += fx.pass[0].size();
    benchmark::DoNotOptimize(sink);
  }
  st.SetItemsProcessed(static_cast<int64_t>(evaluated));
  st.counters["ns_per_contact"] = benchmark::Counter(static_cast<double>(evaluated) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("contact/kinematics_only", kinematics_only)->Unit(benchmark::kMicrosecond);
  // every registered rolling law, with the preferred twisting law
  for_each_alternative<RollingLaw>([](auto t) {
    using R = typename decltype(t)::type;
    register_model<R, PreferredTwisting>(std::string("rolling+") + std::string(PreferredTwisting::info.name),
                                         R::info.name);
  });
  // every registered twisting law, with Model 5 rolling
  using M5 = LawWithLabel<RollingLaw, "M5">;
  for_each_alternative<TwistingLaw>([](auto t) {
    using W = typename decltype(t)::type;
    register_model<M5, W>("twisting+M5", W::info.name);
  });
  // the wall is a body of infinite radius: the same code path, Model 5 against a flat wall
  register_model<M5, PreferredTwisting>("wall", "M5", true);
  return true;
}();

}  // namespace
}  // namespace rollbench::bench
