// rollbench — a contact's full model: normal + tangential + rolling + twisting, assembled once
// from the registry's laws and evaluated per contact with no virtual call or name lookup.
//
// Forces and torques (docs/laws.md §1–§2): force on i  F = F_n n + f_t  (on j −F); torque on i
// −a_i n × f_t + q_roll,i + q_twist,i, on j −a_j n × f_t + q_roll,j + q_twist,j (a wall takes
// no torque). Every channel reports its dissipated power and stored energy.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <variant>

#include "rollbench/laws/registry.hpp"

namespace rollbench {

struct ContactOutput {
  Vec3 force_i;   // N, on j: −force_i
  Vec3 torque_i;  // N·m
  Vec3 torque_j;  // N·m (zero for a wall)
  NormalOutput normal;
  TangentialOutput tangential;
  TorqueOutput rolling;
  TorqueOutput twisting;
  double power_dissipated() const {
    return normal.power_dissipated + tangential.power_dissipated + rolling.power_dissipated +
           twisting.power_dissipated;
  }
  double stored_energy() const {
    return normal.stored_energy + tangential.stored_energy + rolling.stored_energy + twisting.stored_energy;
  }
};

template <class N, class T, class R, class W>
struct ContactModel {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  using Twisting = W;

  // A law without history has an empty State; [[no_unique_address]] lets it take no bytes, so
  // a contact's history is only its laws' real state (48 bytes for a tangential spring and a
  // rolling spring, not 64) and holds no padding: the histories the solver streams every step
  // are smaller, and a checkpoint's bytes are all defined.
  struct State {
    [[no_unique_address]] typename N::State normal;
    [[no_unique_address]] typename T::State tangential;
    [[no_unique_address]] typename R::State rolling;
    [[no_unique_address]] typename W::State twisting;
  };
  static_assert(std::is_trivially_copyable_v<State>);
  template <class S>
  static constexpr std::size_t state_bytes = std::is_empty_v<S> ? 0 : sizeof(S);
  static constexpr std::size_t history_bytes = state_bytes<typename N::State> + state_bytes<typename T::State> +
                                               state_bytes<typename R::State> + state_bytes<typename W::State>;
  static_assert(sizeof(State) == (history_bytes > 0 ? history_bytes : 1), "a contact's history holds padding");

  N normal;
  T tangential;
  R rolling;
  W twisting;

  // Evaluate one contact in touch (δ > 0). Only `s` changes.
  ContactOutput evaluate(const ContactKinematics& k, State& s) const {
    ContactOutput out;
    out.normal = normal.evaluate(k, s.normal);
    out.tangential = tangential.evaluate(k, out.normal, s.tangential);
    out.rolling = rolling.evaluate(k, out.normal, s.rolling);
    out.twisting = twisting.evaluate(k, out.normal, s.twisting);
    out.force_i = out.normal.f * k.n + out.tangential.f;
    const Vec3 nxf = cross(k.n, out.tangential.f);
    out.torque_i = -k.a_i * nxf + out.rolling.torque_i + out.twisting.torque_i;
    out.torque_j = select(std::isinf(k.a_j), Vec3{}, -k.a_j * nxf + out.rolling.torque_j + out.twisting.torque_j);
    return out;
  }
};

// A run's choice of laws, by value. visit_model() turns it into one concrete ContactModel type
// and calls f(model) once — the solver's and the battery's loops are then compiled per model.
struct ModelChoice {
  NormalLaw normal;
  TangentialLaw tangential;
  RollingLaw rolling;
  TwistingLaw twisting;
};

template <class F>
decltype(auto) visit_model(const ModelChoice& c, F&& f) {
  return std::visit(
      [&](const auto& n, const auto& t, const auto& r, const auto& w) -> decltype(auto) {
        using M = ContactModel<std::decay_t<decltype(n)>, std::decay_t<decltype(t)>, std::decay_t<decltype(r)>,
                               std::decay_t<decltype(w)>>;
        return f(M{n, t, r, w});
      },
      c.normal, c.tangential, c.rolling, c.twisting);
}

}  // namespace rollbench
