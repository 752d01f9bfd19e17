// rollbench — a law of one kind chosen at run time, for the model combinations the solver does
// not compile a dedicated step loop for.
//
// Why: visiting every registry combination (normal × tangential × rolling × twisting × 2D/3D)
// would compile a few hundred step loops. The solver compiles dedicated loops for the fast path
// (declared once, below: FastNormalLaws × FastRollingLaws, no twisting) and routes every other
// law of a kind through AnyLaw: one switch on the variant index per contact (a
// branch that is the same for the whole run, so always predicted), no virtual call, no name
// lookup, no allocation. The law's State lives in a zeroed byte block big enough for every
// alternative of the kind and is copied in and out around the evaluation (trivially copyable).
#pragma once

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "rollbench/laws/contact_model.hpp"
#include "rollbench/laws/law.hpp"

namespace rollbench::assemblies::detail {

template <class Variant>
struct MaxStateSize;
template <class... L>
struct MaxStateSize<std::variant<L...>> {
  static constexpr std::size_t value = std::max({sizeof(typename L::State)...});
};

template <class Variant>
struct AnyLaw {
  Variant law;
  struct State {
    alignas(8) unsigned char bytes[MaxStateSize<Variant>::value];
  };
  static_assert(std::is_trivially_copyable_v<State>);

  template <class L, class F>
  static auto with_state(State& s, F&& f) {
    using S = typename L::State;
    S st;
    std::memcpy(static_cast<void*>(&st), s.bytes, sizeof(S));
    auto out = f(st);
    std::memcpy(s.bytes, static_cast<const void*>(&st), sizeof(S));
    return out;
  }

  // normal laws
  NormalOutput evaluate(const ContactKinematics& k, State& s) const
    requires requires(const std::variant_alternative_t<0, Variant>& l, typename std::variant_alternative_t<0, Variant>::State& st) { l.evaluate(k, st); }
  {
    return std::visit(
        [&](const auto& l) {
          using L = std::decay_t<decltype(l)>;
          return with_state<L>(s, [&](typename L::State& st) { return l.evaluate(k, st); });
        },
        law);
  }

  // rolling and twisting laws
  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    return std::visit(
        [&](const auto& l) {
          using L = std::decay_t<decltype(l)>;
          return with_state<L>(s, [&](typename L::State& st) { return l.evaluate(k, fn, st); });
        },
        law);
  }
};

}  // namespace rollbench::assemblies::detail

namespace rollbench::assemblies::detail {

template <class... L>
struct LawList {};

template <class Law, class List>
inline constexpr bool in_list = false;
template <class Law, class... L>
inline constexpr bool in_list<Law, LawList<L...>> = (std::is_same_v<Law, L> || ...);

// ---------------------------------------------------------------------------------------------
// The fast path — the one place that says which combinations get a dedicated, vectorised
// contact loop (engine.hpp evaluate_chunk: 8 contacts per AVX-512 instruction): every normal
// law of FastNormalLaws × every rolling law of FastRollingLaws, with the tangential slider and
// no twisting. These are the laws the shear-rate comparison runs (sweep/plan.hpp
// comparison_models, the reference `none`, and Luding's normal law of seed 000). Their code is
// written with selects (law.hpp), so GCC 12 vectorises the loop for each of them: checked with
// -fopt-info-vec-optimized on evaluate_chunk<false> and <true> for all 16 combinations (every
// loop GCC distributes it into is vectorised with 64-byte vectors; a `&&` in luding_adhesive
// had left part of it scalar, 2.6× slower); assemblies/tools/check_fast_path_vectorised.sh
// repeats that check. Their cost per particle-step against Model 5's is
// benchmarks/bench_rolling_laws.cpp. A law added here costs a step-loop instantiation per
// dimension and per law of the other lists (measured on an idle core: 4.4 s of compile time
// each in 2D, 5.7 s in 3D).
using FastNormalLaws = LawList<LinearSpringDashpot, LudingAdhesive>;
using FastRollingLaws = LawList<NoRolling, SpinTorqueTotalForce, SpinTorqueElasticForce, RelativeConstantTorque,
                                KuhnBagiSpring, LudingSpring, ContactPointSpring, Epsd>;
using FastTwistingLaws = LawList<NoTwisting>;

// Whether a model type is a fast-path combination (the result's `fast_path`).
template <class Model>
inline constexpr bool is_fast_model =
    in_list<typename Model::Normal, FastNormalLaws> && std::is_same_v<typename Model::Tangential, TangentialSpringDashpotSlider> &&
    in_list<typename Model::Rolling, FastRollingLaws> && in_list<typename Model::Twisting, FastTwistingLaws>;

template <class... L, class Variant>
bool holds_one_of(LawList<L...>, const Variant& v) {
  return (std::holds_alternative<L>(v) || ...);
}

// Whether the run's laws are a fast-path combination.
inline bool on_fast_path(const ModelChoice& c) {
  return holds_one_of(FastNormalLaws{}, c.normal) && std::holds_alternative<TangentialSpringDashpotSlider>(c.tangential) &&
         holds_one_of(FastRollingLaws{}, c.rolling) && holds_one_of(FastTwistingLaws{}, c.twisting);
}

// f(law) with the alternative of v that is in the list (the caller has checked that one is: the
// last one is taken with std::get, which would throw otherwise).
template <class L0, class... L, class Variant, class F>
decltype(auto) with_law_of(LawList<L0, L...>, const Variant& v, F&& f) {
  if constexpr (sizeof...(L) == 0) {
    return f(std::get<L0>(v));
  } else {
    if (const auto* l = std::get_if<L0>(&v)) return f(*l);
    return with_law_of(LawList<L...>{}, v, f);
  }
}

// The step loops are compiled in four files (run_case_{2d,3d}{_fast,}.cpp) so that a parallel
// build compiles them side by side: the fast path's and the other combinations', per dimension.

// Fast path (above): call f(model) once with the run's ContactModel of its own laws. Requires
// on_fast_path(c).
template <class F>
decltype(auto) dispatch_fast_path(const ModelChoice& c, F&& f) {
  const auto& tang = std::get<TangentialSpringDashpotSlider>(c.tangential);
  return with_law_of(FastNormalLaws{}, c.normal, [&](const auto& normal) -> decltype(auto) {
    return with_law_of(FastRollingLaws{}, c.rolling, [&](const auto& rolling) -> decltype(auto) {
      return with_law_of(FastTwistingLaws{}, c.twisting, [&](const auto& twisting) -> decltype(auto) {
        using N = std::decay_t<decltype(normal)>;
        using R = std::decay_t<decltype(rolling)>;
        using W = std::decay_t<decltype(twisting)>;
        return f(ContactModel<N, TangentialSpringDashpotSlider, R, W>{normal, tang, rolling, twisting});
      });
    });
  });
}

// Every other combination (Hertz–Mindlin, the rolling laws outside the comparison, twisting):
// call f(model) once with the dispatch it had before the fast path grew — linear normal and
// `none`, `luding_spring`, `epsd` rolling as dedicated types, every other law of a kind through
// AnyLaw: 13 model types in 3D (16 less the 3 fast-path types, which never come here and are
// not compiled twice), 5 in 2D (WithTwisting = false: run_case refuses a twisting law for
// disks). With the fast path's 16: 29 step loops in 3D and 21 in 2D (16 each before). Result is
// f's result type (given, so that no fast-path type is instantiated here to deduce it).
template <bool WithTwisting, class Result, class F>
Result dispatch_other(const ModelChoice& c, F&& f) {
  const auto& tang = std::get<TangentialSpringDashpotSlider>(c.tangential);
  auto with_twist = [&](const auto& normal, const auto& rolling) -> Result {
    using N = std::decay_t<decltype(normal)>;
    using R = std::decay_t<decltype(rolling)>;
    if constexpr (WithTwisting) {
      if (!std::holds_alternative<NoTwisting>(c.twisting))
        return f(ContactModel<N, TangentialSpringDashpotSlider, R, AnyLaw<TwistingLaw>>{normal, tang, rolling,
                                                                                        AnyLaw<TwistingLaw>{c.twisting}});
    }
    using M = ContactModel<N, TangentialSpringDashpotSlider, R, NoTwisting>;
    if constexpr (is_fast_model<M>)
      throw std::logic_error("dispatch_other: a fast-path combination (dispatch_fast_path runs it)");
    else
      return f(M{normal, tang, rolling, std::get<NoTwisting>(c.twisting)});
  };
  auto with_rolling = [&](const auto& normal) -> Result {
    if (const auto* r = std::get_if<NoRolling>(&c.rolling)) return with_twist(normal, *r);
    if (const auto* r = std::get_if<LudingSpring>(&c.rolling)) return with_twist(normal, *r);
    if (const auto* r = std::get_if<Epsd>(&c.rolling)) return with_twist(normal, *r);
    return with_twist(normal, AnyLaw<RollingLaw>{c.rolling});
  };
  if (const auto* n = std::get_if<LinearSpringDashpot>(&c.normal)) return with_rolling(*n);
  return with_rolling(AnyLaw<NormalLaw>{c.normal});
}

}  // namespace rollbench::assemblies::detail
