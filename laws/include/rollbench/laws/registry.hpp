// rollbench — the one registry of every law.
//
// Adding a law: write its header (with the traits of traits.hpp, for a rolling or twisting
// law), add its type to the variant of its kind below (and to the fast-path lists if the solver
// should compile a vectorised loop for it). A code that reuses these headers can add laws of its
// own without editing this file: compile with ROLLBENCH_EXTRA_LAWS_HEADER="its_laws.hpp", a
// header that includes its law headers and defines ROLLBENCH_EXTRA_ROLLING_LAWS (and/or
// _TWISTING_, _NORMAL_) as a comma-led list of types, e.g. `#define ROLLBENCH_EXTRA_ROLLING_LAWS
// , MyLaw` (the one-place test, tests/one_place/, does exactly that). Run-time selection by name, `rollbench laws` (and
// the README's law table it generates), the typed property tests, the verification battery,
// the sweep's strength matching, the solver's time step and the benchmarks all iterate these
// variants and read the laws' traits; nothing else lists laws. A variant is visited once at the
// top of a run, never per contact.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "rollbench/laws/law.hpp"
#include "rollbench/laws/normal/hertz_mindlin.hpp"
#include "rollbench/laws/normal/linear_spring_dashpot.hpp"
#include "rollbench/laws/normal/luding_adhesive.hpp"
#include "rollbench/laws/rolling/capped_viscous_torque.hpp"
#include "rollbench/laws/rolling/constant_directional_torque.hpp"
#include "rollbench/laws/rolling/epsd.hpp"
#include "rollbench/laws/rolling/iwashita_oda.hpp"
#include "rollbench/laws/rolling/none.hpp"
#include "rollbench/laws/rolling/relative_constant_torque.hpp"
#include "rollbench/laws/rolling/rolling_spring.hpp"
#include "rollbench/laws/rolling/spin_torque_elastic_force.hpp"
#include "rollbench/laws/rolling/spin_torque_total_force.hpp"
#include "rollbench/laws/rolling/viscous_torque.hpp"
#include "rollbench/laws/tangential/spring_dashpot_slider.hpp"
#include "rollbench/laws/twisting/constant_twist_torque.hpp"
#include "rollbench/laws/twisting/luding_torsion.hpp"
#include "rollbench/laws/twisting/marshall_twist.hpp"
#include "rollbench/laws/twisting/none.hpp"

#ifdef ROLLBENCH_EXTRA_LAWS_HEADER
#include ROLLBENCH_EXTRA_LAWS_HEADER
#endif
#ifndef ROLLBENCH_EXTRA_NORMAL_LAWS
#define ROLLBENCH_EXTRA_NORMAL_LAWS
#endif
#ifndef ROLLBENCH_EXTRA_ROLLING_LAWS
#define ROLLBENCH_EXTRA_ROLLING_LAWS
#endif
#ifndef ROLLBENCH_EXTRA_TWISTING_LAWS
#define ROLLBENCH_EXTRA_TWISTING_LAWS
#endif

namespace rollbench {

// The first alternative of each kind is its default (ModelSpec, the sweep's preset).
using NormalLaw = std::variant<LinearSpringDashpot, HertzMindlin, LudingAdhesive ROLLBENCH_EXTRA_NORMAL_LAWS>;
using TangentialLaw = std::variant<TangentialSpringDashpotSlider>;
// Models 1–5 of seed 000 first (M1, M2, M3, M4, M5), then the other readings and laws.
using RollingLaw =
    std::variant<NoRolling, SpinTorqueTotalForce, SpinTorqueElasticForce, RelativeConstantTorque, KuhnBagiSpring,
                 LudingSpring, ContactPointSpring, ConstantDirectionalTorque, ViscousTorque, CappedViscousTorque, Epsd,
                 IwashitaOda ROLLBENCH_EXTRA_ROLLING_LAWS>;
using TwistingLaw = std::variant<NoTwisting, LudingTorsion, MarshallTwist, ConstantTwistTorque ROLLBENCH_EXTRA_TWISTING_LAWS>;

// Every law states its traits (traits.hpp): a law without them does not compile here.
template <class Variant>
inline constexpr bool all_normal_traits = false;
template <class... L>
inline constexpr bool all_normal_traits<std::variant<L...>> = (NormalLawTraits<L> && ...);
template <class Variant>
inline constexpr bool all_rolling_traits = false;
template <class... L>
inline constexpr bool all_rolling_traits<std::variant<L...>> = (RollingLawTraits<L> && ...);
template <class Variant>
inline constexpr bool all_torque_traits = false;
template <class... L>
inline constexpr bool all_torque_traits<std::variant<L...>> = (TorqueLawTraits<L> && ...);
template <class Variant>
inline constexpr bool all_twisting_traits = false;
template <class... L>
inline constexpr bool all_twisting_traits<std::variant<L...>> = (TwistingLawTraits<L> && ...);
static_assert(all_normal_traits<NormalLaw>, "a normal law lacks the trait of traits.hpp (with_stiffness)");
static_assert(all_rolling_traits<RollingLaw>,
              "a rolling law lacks a trait of traits.hpp (label, expected, with_strength, angular_stiffness, loop_form, "
              "engine_counterparts and, if it has any, for_engine)");
static_assert(all_twisting_traits<TwistingLaw>,
              "a twisting law lacks a trait of traits.hpp (label, expected, with_strength, angular_stiffness, "
              "engine_counterparts and, if it has any, for_engine)");

// A list of law types (no values), for the solver's path sets below.
template <class... L>
struct LawList {};

// The assembly solver's fast path: every normal law of FastNormalLaws × every rolling law of
// FastRollingLaws × FastTwistingLaws, with the tangential slider, gets a dedicated contact loop
// that GCC vectorises (8 contacts per AVX-512 instruction); every other combination runs one
// switch on the variant index per contact (assemblies/src/any_law.hpp). The laws listed here are
// written with selects (law.hpp) so that the loop vectorises: checked by
// assemblies/tools/check_fast_path_vectorised.sh after a change. Each entry costs one step-loop
// instantiation per dimension and per entry of the other lists (measured on an idle core: 4.4 s
// of compile time in 2D, 5.7 s in 3D). These are the laws of the shear-rate comparison, its
// reference `none`, and Luding's normal law of seed 000. The run's result says which path it
// took (`fast_path`).
//
// ComparisonRollingLaws is a separate declaration: the rolling laws of the shear-rate comparison
// (the sweep's models, sweep/plan.hpp comparison_models) are seed 000's five models and the other
// readings of them. A law put on the fast path for speed alone (Iwashita–Oda, for the biaxial
// test) does not join the comparison by that.
//
// ROLLBENCH_MINIMAL_FAST_PATH (a compile definition for builds that must compile fast: the
// sanitizer build, the one-place test) keeps one fast loop, the reference laws', and sends every
// other law through the per-contact switch: the same numbers, more slowly.
using ComparisonRollingLaws = LawList<SpinTorqueTotalForce, SpinTorqueElasticForce, RelativeConstantTorque,
                                      KuhnBagiSpring, LudingSpring, ContactPointSpring, Epsd>;
#ifndef ROLLBENCH_MINIMAL_FAST_PATH
using FastNormalLaws = LawList<LinearSpringDashpot, LudingAdhesive>;
using FastTangentialLaws = LawList<TangentialSpringDashpotSlider>;
using FastRollingLaws = LawList<NoRolling, SpinTorqueTotalForce, SpinTorqueElasticForce, RelativeConstantTorque,
                                KuhnBagiSpring, LudingSpring, ContactPointSpring, Epsd, IwashitaOda>;
using FastTwistingLaws = LawList<NoTwisting>;
// Off the fast path the solver still compiles dedicated loops for these (the rest of a kind goes
// through the per-contact switch): the reference normal law, the reference rolling law and the
// two spring laws most used with Hertz–Mindlin.
using DedicatedNormalLaws = LawList<LinearSpringDashpot>;
using DedicatedRollingLaws = LawList<NoRolling, LudingSpring, Epsd>;
#else
using FastNormalLaws = LawList<LinearSpringDashpot>;
using FastTangentialLaws = LawList<TangentialSpringDashpotSlider>;
using FastRollingLaws = LawList<NoRolling>;
using FastTwistingLaws = LawList<NoTwisting>;
using DedicatedNormalLaws = LawList<LinearSpringDashpot>;
using DedicatedRollingLaws = LawList<NoRolling>;
#endif

// The registry names of a list's laws, in its order.
template <class... L>
std::vector<std::string> law_names(LawList<L...>) {
  return {std::string(L::info.name)...};
}

template <class Law, class List>
inline constexpr bool law_in_list = false;
template <class Law, class... L>
inline constexpr bool law_in_list<Law, LawList<L...>> = (std::is_same_v<Law, L> || ...);

template <class List, class Of>
inline constexpr bool list_within = false;
template <class... L, class Of>
inline constexpr bool list_within<LawList<L...>, Of> = (law_in_list<L, Of> && ...);
#ifndef ROLLBENCH_MINIMAL_FAST_PATH
static_assert(list_within<ComparisonRollingLaws, FastRollingLaws>,
              "the shear-rate comparison's laws run on the fast path (its sweeps are the longest runs)");
#endif

// Whether the solver's fast path takes this law (with the other kinds' fast-path laws).
template <class Law>
inline constexpr bool on_fast_list = law_in_list<Law, FastNormalLaws> || law_in_list<Law, FastTangentialLaws> ||
                                     law_in_list<Law, FastRollingLaws> || law_in_list<Law, FastTwistingLaws>;

// One rolling or twisting law's traits (traits.hpp) as values, for code that lists laws or
// picks them by a property.
struct LawTraitsView {
  std::string_view name;
  std::string_view label;
  Expectation expected;
  LimitForce limit_force;
  bool fast_path;
};
template <TorqueLawTraits Law>
constexpr LawTraitsView traits_view_of() {
  return {Law::info.name, Law::label, Law::expected, Law::limit_force, on_fast_list<Law>};
}

// The law of a variant with seed 000's label `label` ("M1".."M5"), at compile time: the index,
// or the variant's size when no law has it (LawWithLabel then does not compile).
template <class... L>
constexpr std::size_t index_with_label(std::variant<L...>*, std::string_view label) {
  constexpr std::size_t n = sizeof...(L);
  const std::string_view labels[n] = {L::label...};
  for (std::size_t i = 0; i < n; ++i)
    if (!label.empty() && labels[i] == label) return i;
  return n;
}
template <class Variant, std::size_t I>
struct LawAt {
  static_assert(I < std::variant_size_v<Variant>, "no law of this kind has that label");
  using type = std::variant_alternative_t<I, Variant>;
};
// A label as a template argument: LawWithLabel<RollingLaw, "M5">.
template <std::size_t N>
struct LabelText {
  char text[N]{};
  constexpr LabelText(const char (&s)[N]) {  // NOLINT: implicit from a string literal by design
    for (std::size_t i = 0; i < N; ++i) text[i] = s[i];
  }
  constexpr std::string_view view() const { return {text, N - 1}; }
};
template <class Variant, LabelText label>
using LawWithLabel = typename LawAt<Variant, index_with_label(static_cast<Variant*>(nullptr), label.view())>::type;

// One parameter as `rollbench laws` shows it.
struct ParamDescription {
  std::string name, unit, range, doc;
  double default_value = 0;
};

template <class Law>
std::vector<ParamDescription> describe_params() {
  std::vector<ParamDescription> out;
  const typename Law::Params defaults{};
  for (const auto& f : Law::Params::fields())
    out.push_back({std::string(f.name), std::string(f.unit), describe_range(f), std::string(f.doc), defaults.*(f.member)});
  return out;
}

// Name-based access to the alternatives of one law variant.
template <class Variant>
struct Catalogue;

template <class... Laws>
struct Catalogue<std::variant<Laws...>> {
  using Variant = std::variant<Laws...>;

  static std::vector<LawInfo> infos() { return {Laws::info...}; }

  static std::vector<std::string> names() { return {std::string(Laws::info.name)...}; }

  static std::string names_joined() {
    std::string s;
    for (const auto& n : names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  static bool contains(std::string_view name) { return ((Laws::info.name == name) || ...); }

  // The kind's default law, the first alternative of its variant.
  static std::string default_name() { return std::string(std::variant_alternative_t<0, Variant>::info.name); }

  // Build the law `name` with parameters set by name over its defaults, validated.
  // Unknown law: ParameterError listing the valid names.
  static Variant make(std::string_view name, const std::map<std::string, double>& params = {}) {
    Variant out;
    bool found = false;
    try {
      (void)((Laws::info.name == name
                  ? (out = Laws(params_from_map<typename Laws::Params>(name, params)), found = true)
                  : false) ||
             ...);
    } catch (const ParameterError& e) {
      // "rolling law 'none': unknown parameter 'c'": which of a model's laws the error is about
      throw ParameterError(std::string(kind_name()) + " " + e.what());
    }
    if (!found)
      throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) +
                           "'; valid: " + names_joined());
    return out;
  }

  static std::vector<ParamDescription> params_of(std::string_view name) {
    std::vector<ParamDescription> out;
    (void)((Laws::info.name == name ? (out = describe_params<Laws>(), true) : false) || ...);
    return out;
  }

  // The parameters of the law `name` matched to the strength target t (its trait with_strength,
  // traits.hpp), by name. Unknown law: ParameterError listing the valid names.
  static std::map<std::string, double> params_for_strength(std::string_view name, const StrengthTarget& t)
    requires(TorqueLawTraits<Laws> && ...)
  {
    std::map<std::string, double> out;
    const bool found = ((Laws::info.name == name ? (out = params_to_map(Laws::with_strength(t)), true) : false) || ...);
    if (!found)
      throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) +
                           "'; valid: " + names_joined());
    return out;
  }

  // Every engine law that a law of this kind computes (its trait engine_counterparts).
  struct Counterpart {
    std::string law, engine, keyword;
  };
  static std::vector<Counterpart> engine_counterparts()
    requires((RollingLawTraits<Laws> && ...) || (TwistingLawTraits<Laws> && ...))
  {
    std::vector<Counterpart> out;
    const auto add = [&out](std::string_view law, const auto& list) {
      for (const EngineCounterpart& c : list) out.push_back({std::string(law), std::string(c.engine), std::string(c.keyword)});
    };
    (add(Laws::info.name, Laws::engine_counterparts), ...);
    return out;
  }
  // The parameters of the law `name` that reproduce the engine law it stands for, for the
  // engine's inputs e (its trait for_engine: EngineRolling for a rolling law, EngineTwisting for a
  // twisting one). A law with no engine counterpart, or an unknown law: ParameterError.
  template <class EngineInput>
  static std::map<std::string, double> params_for_engine(std::string_view name, const EngineInput& e)
    requires((RollingLawTraits<Laws> && ...) || (TwistingLawTraits<Laws> && ...))
  {
    std::map<std::string, double> out;
    bool found = false, mapped = false;
    const auto one = [&]<class L>() {
      if (L::info.name != name) return;
      found = true;
      if constexpr (L::engine_counterparts.size() > 0) {
        const L law(L::for_engine(e));  // validated: an engine input it cannot take is an error naming the field
        out = params_to_map(law.p);
        mapped = true;
      }
    };
    (one.template operator()<Laws>(), ...);
    if (!found)
      throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) + "'; valid: " + names_joined());
    if (!mapped)
      throw ParameterError(std::string(kind_name()) + " law '" + std::string(name) +
                           "' computes no engine's law (its engine_counterparts is empty); laws that do: " +
                           counterpart_names());
    return out;
  }
  static std::string counterpart_names()
    requires((RollingLawTraits<Laws> && ...) || (TwistingLawTraits<Laws> && ...))
  {
    std::string s;
    for (const auto& c : engine_counterparts()) s += (s.empty() ? "" : ", ") + c.law + " (" + c.engine + " " + c.keyword + ")";
    return s.empty() ? std::string("(none)") : s;
  }

  // The engine's inputs for the law `name` with `params` (its traits engine_counterparts,
  // engine_inputs and for_engine; traits.hpp), for engine "lammps" | "liggghts": returns the
  // engine keyword, `io` (the contact context on entry) filled. ParameterError when the law has no
  // counterpart in that engine (naming the kind's laws that have one, those of the same response
  // form first: the nearest equivalents), or when the engine cannot hold one of its parameters
  // (for_engine(engine_inputs(p)) differs: each such parameter, its value and the nearest value).
  template <class Inputs>
  static std::string engine_inputs_for(std::string_view name, std::string_view engine,
                                       const std::map<std::string, double>& params, Inputs& io) {
    std::string keyword, mismatch, nearest;
    bool found = false;
    int form = -1;  // the law's response form (torque laws), for the nearest equivalents
    const auto one = [&]<class L>() {
      if (L::info.name != name) return;
      found = true;
      if constexpr (TorqueLawTraits<L>) form = static_cast<int>(L::expected.response);
      if constexpr (requires(const typename L::Params& q) {
                      L::engine_counterparts;
                      { L::engine_inputs(q, io) } -> std::same_as<Inputs>;
                    }) {
        // the law's counterparts in this engine in their order (or the one io.keyword names, for
        // inputs that carry a keyword): the first whose round trip holds
        const typename L::Params q = params_from_map<typename L::Params>(name, params);
        const Inputs context = io;
        for (const EngineCounterpart& c : L::engine_counterparts) {
          if (c.engine != engine) continue;
          if constexpr (requires { io.keyword; })
            if (!context.keyword.empty() && context.keyword != c.keyword) continue;
          Inputs trial = context;
          if constexpr (requires { trial.keyword; }) trial.keyword = c.keyword;
          trial = L::engine_inputs(q, trial);
          const auto back = params_to_map(L::for_engine(trial));
          std::string m, n;
          for (const auto& [k, v] : params_to_map(q)) {
            const double w = back.at(k);
            if (std::abs(v - w) > 1e-9 * std::max(std::abs(v), std::abs(w))) {
              m += (m.empty() ? "" : ", ") + ("'" + k + "' = " + format_number(v));
              n += (n.empty() ? "" : ", ") + (k + " = " + format_number(w));
            }
          }
          if (m.empty()) {
            keyword = c.keyword;
            io = trial;
            mismatch.clear();
            return;
          }
          if (keyword.empty()) {  // the first counterpart's mismatch is the one reported
            keyword = c.keyword;
            mismatch = m;
            nearest = n;
          }
        }
      }
    };
    (one.template operator()<Laws>(), ...);
    if (!found)
      throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) + "'; valid: " + names_joined());
    if (keyword.empty()) {
      std::string same, other;
      const auto list = [&]<class L>() {
        if constexpr (requires { L::engine_counterparts; }) {
          for (const EngineCounterpart& c : L::engine_counterparts) {
            if (c.engine != engine) continue;
            bool same_form = false;
            if constexpr (TorqueLawTraits<L>) same_form = static_cast<int>(L::expected.response) == form;
            std::string& to = same_form ? same : other;
            to += (to.empty() ? "" : ", ") + (std::string(c.keyword) + " (rollbench's " + std::string(L::info.name) + ")");
          }
        }
      };
      (list.template operator()<Laws>(), ...);
      std::string near = same.empty() ? (other.empty() ? std::string("none") : other)
                                      : same + " (the same response form)" + (other.empty() ? "" : "; other: " + other);
      throw ParameterError(std::string(kind_name()) + " law '" + std::string(name) + "' has no " + std::string(engine) +
                           " counterpart (its trait engine_counterparts); nearest " + std::string(engine) +
                           " laws: " + near + "; what differs is stated in each law's header (rollbench laws NAME)");
    }
    if (!mismatch.empty())
      throw ParameterError(std::string(kind_name()) + " law '" + std::string(name) + "' as " + std::string(engine) + " `" +
                           keyword + "`: the engine cannot hold " + mismatch + "; nearest it expresses: " + nearest);
    return keyword;
  }

  // The parameters of the normal law `name` set up for the target t (its trait with_stiffness,
  // traits.hpp), by name. Unknown law: ParameterError listing the valid names.
  static std::map<std::string, double> params_for_stiffness(std::string_view name, const NormalTarget& t)
    requires(NormalLawTraits<Laws> && ...)
  {
    std::map<std::string, double> out;
    const bool found = ((Laws::info.name == name ? (out = params_to_map(Laws::with_stiffness(t)), true) : false) || ...);
    if (!found)
      throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) +
                           "'; valid: " + names_joined());
    return out;
  }

  static std::vector<LawTraitsView> traits()
    requires(TorqueLawTraits<Laws> && ...)
  {
    return {traits_view_of<Laws>()...};
  }
  // The traits of the law `name`. Unknown law: ParameterError listing the valid names.
  static LawTraitsView traits_of(std::string_view name)
    requires(TorqueLawTraits<Laws> && ...)
  {
    for (const auto& t : traits())
      if (t.name == name) return t;
    throw ParameterError("unknown " + std::string(kind_name()) + " law '" + std::string(name) + "'; valid: " + names_joined());
  }
  // The law with seed 000's label `label` ("M1".."M5"); "" if none has it.
  static std::string name_with_label(std::string_view label)
    requires(TorqueLawTraits<Laws> && ...)
  {
    for (const auto& t : traits())
      if (!label.empty() && t.label == label) return std::string(t.name);
    return "";
  }
  // The reference law without resistance (the first whose response is `free`).
  static std::string free_law()
    requires(TorqueLawTraits<Laws> && ...)
  {
    for (const auto& t : traits())
      if (t.expected.response == Response::free) return std::string(t.name);
    return "";
  }

  // seed 000's label ("M1".."M5") of the law `name`, "" for the others, for unknown names and
  // for the kinds without labels (normal, tangential)
  static std::string label_of(std::string_view name) {
    if constexpr ((TorqueLawTraits<Laws> && ...)) {
      for (const auto& t : traits())
        if (t.name == name) return std::string(t.label);
    }
    return "";
  }

  static LawInfo info_of(const Variant& v) {
    return std::visit([](const auto& law) { return std::decay_t<decltype(law)>::info; }, v);
  }

 private:
  static std::string_view kind_name() {
    using First = std::variant_alternative_t<0, Variant>;
    switch (First::info.kind) {
      case LawKind::normal: return "normal";
      case LawKind::tangential: return "tangential";
      case LawKind::rolling: return "rolling";
      case LawKind::twisting: return "twisting";
    }
    return "";
  }
};

using NormalLaws = Catalogue<NormalLaw>;
using TangentialLaws = Catalogue<TangentialLaw>;
using RollingLaws = Catalogue<RollingLaw>;
using TwistingLaws = Catalogue<TwistingLaw>;

}  // namespace rollbench
