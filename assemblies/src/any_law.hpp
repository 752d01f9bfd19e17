// rollbench — a law of one kind chosen at run time, for the model combinations the solver does
// not compile a dedicated step loop for.
//
// Why: visiting every registry combination (normal × tangential × rolling × twisting × 2D/3D)
// would compile a few hundred step loops. The solver compiles dedicated loops for the fast path
// (declared in the registry, registry.hpp: FastNormalLaws × FastRollingLaws, no twisting) and routes every other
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

  // rolling and twisting laws: the trait of traits.hpp, of the alternative held
  double angular_stiffness(const ReferenceContact& c) const {
    return std::visit([&](const auto& l) { return l.angular_stiffness(c); }, law);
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

// The fast path and the dedicated slow-path laws are declared in the registry (registry.hpp
// FastNormalLaws, FastTangentialLaws, FastRollingLaws, FastTwistingLaws, DedicatedNormalLaws,
// DedicatedRollingLaws); the step loops are compiled for exactly those.
// Whether a model type is a fast-path combination (the result's `fast_path`).
template <class Model>
inline constexpr bool is_fast_model =
    law_in_list<typename Model::Normal, FastNormalLaws> && law_in_list<typename Model::Tangential, FastTangentialLaws> &&
    law_in_list<typename Model::Rolling, FastRollingLaws> && law_in_list<typename Model::Twisting, FastTwistingLaws>;

template <class... L, class Variant>
bool holds_one_of(LawList<L...>, const Variant& v) {
  return (std::holds_alternative<L>(v) || ...);
}

// Whether the run's laws are a fast-path combination.
inline bool on_fast_path(const ModelChoice& c) {
  return holds_one_of(FastNormalLaws{}, c.normal) && holds_one_of(FastTangentialLaws{}, c.tangential) &&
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

template <class List>
struct FirstOfList;
template <class L0, class... L>
struct FirstOfList<LawList<L0, L...>> {
  using type = L0;
};
template <class List>
using FirstOf = typename FirstOfList<List>::type;

// f(law) with the alternative of v if it is in the list, else f(AnyLaw<Variant>{v}).
template <class L0, class... L, class Variant, class F>
decltype(auto) with_dedicated_or_any(LawList<L0, L...>, const Variant& v, F&& f) {
  if (const auto* l = std::get_if<L0>(&v)) return f(*l);
  if constexpr (sizeof...(L) == 0)
    return f(AnyLaw<Variant>{v});
  else
    return with_dedicated_or_any(LawList<L...>{}, v, f);
}

// Fast path (above): call f(model) once with the run's ContactModel of its own laws. Requires
// on_fast_path(c).
template <class F>
decltype(auto) dispatch_fast_path(const ModelChoice& c, F&& f) {
  return with_law_of(FastNormalLaws{}, c.normal, [&](const auto& normal) -> decltype(auto) {
    return with_law_of(FastTangentialLaws{}, c.tangential, [&](const auto& tang) -> decltype(auto) {
      return with_law_of(FastRollingLaws{}, c.rolling, [&](const auto& rolling) -> decltype(auto) {
        return with_law_of(FastTwistingLaws{}, c.twisting, [&](const auto& twisting) -> decltype(auto) {
          using N = std::decay_t<decltype(normal)>;
          using T = std::decay_t<decltype(tang)>;
          using R = std::decay_t<decltype(rolling)>;
          using W = std::decay_t<decltype(twisting)>;
          return f(ContactModel<N, T, R, W>{normal, tang, rolling, twisting});
        });
      });
    });
  });
}

// Every other combination (Hertz–Mindlin, the rolling laws outside the comparison, twisting):
// call f(model) once, with the registry's DedicatedNormalLaws and DedicatedRollingLaws as their
// own types and every other law of a kind through AnyLaw; the twisting law is the first of
// FastTwistingLaws (no twisting) as its own type, any other through AnyLaw (3D only: run_case
// refuses a twisting law for disks, WithTwisting = false). The tangential law is one of
// FastTangentialLaws (run_case refuses another). With today's registry: 13 model types in 3D
// (16 less the 3 fast-path types, which never come here and are not compiled twice), 5 in 2D;
// with the fast path's 16, 29 step loops in 3D and 21 in 2D. Result is f's result type (given,
// so that no fast-path type is instantiated here to deduce it).
template <bool WithTwisting, class Result, class F>
Result dispatch_other(const ModelChoice& c, F&& f) {
  auto with_twist = [&](const auto& normal, const auto& tang, const auto& rolling) -> Result {
    using N = std::decay_t<decltype(normal)>;
    using T = std::decay_t<decltype(tang)>;
    using R = std::decay_t<decltype(rolling)>;
    using W = FirstOf<FastTwistingLaws>;
    if constexpr (WithTwisting) {
      if (!std::holds_alternative<W>(c.twisting))
        return f(ContactModel<N, T, R, AnyLaw<TwistingLaw>>{normal, tang, rolling, AnyLaw<TwistingLaw>{c.twisting}});
    }
    using M = ContactModel<N, T, R, W>;
    if constexpr (is_fast_model<M>)
      throw std::logic_error("dispatch_other: a fast-path combination (dispatch_fast_path runs it)");
    else
      return f(M{normal, tang, rolling, std::get<W>(c.twisting)});
  };
  return with_dedicated_or_any(DedicatedNormalLaws{}, c.normal, [&](const auto& normal) -> Result {
    return with_law_of(FastTangentialLaws{}, c.tangential, [&](const auto& tang) -> Result {
      return with_dedicated_or_any(DedicatedRollingLaws{}, c.rolling,
                                   [&](const auto& rolling) -> Result { return with_twist(normal, tang, rolling); });
    });
  });
}

}  // namespace rollbench::assemblies::detail
