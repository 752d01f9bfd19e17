// rollbench — Model 3 of seed 000: constant torque against the relative rolling spin.
//
// Source: seed 000 eq. (3) (docs/references.md): q_i = −μ'_r |F_n| ω̂_rel,t, q_j = −q_i;
// μ'_r has the dimension of length. The seed's text is cut inside this definition, so whether F_n is the total or the
// elastic normal force is not shown: the total force is taken (as Model 1), the elastic one
// is the switch `use_elastic_force` (docs/laws.md §4.4).
// Parameters: mu_r_len (m), use_elastic_force (switch). State: the previous torque, for the energy booking only (law.hpp).
// Expected verdicts (docs/laws.md §6): objective; the torque magnitude is rate independent but the
// response is not; no static state (the torque flips with the sign of a vanishing spin, so a
// particle at rest chatters); rectangular loop 4 M_m θ_a.
// Energy: all work is dissipated; booked as the work of the leapfrog kick, −½(q_prev + q)·ω_rel Δt
// (law.hpp): μ'_r |F_n| |ω_rel,t| in steady rolling, zero over a chatter (its net work).
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct RelativeConstantTorque {
  static constexpr LawInfo info{
      "relative_constant_torque", LawKind::rolling, "Model 3: constant torque against the relative rolling spin",
      "seed 000 eq. (3) (cut; total normal force assumed, docs/laws.md §4.4)", "q_i = −μ'_r |F_n| ω̂_rel,t, q_j = −q_i",
      "q_prev (N·m, booking only)",
      "**total F_n (switch `use_elastic_force`)**; objective; no static state; rectangle loop"};
  struct Params {
    double mu_r_len = 1e-4;        // rolling friction length μ'_r, m
    double use_elastic_force = 0;  // 1: |F_n^el| in place of the total |F_n|
    static constexpr auto fields() {
      return std::array{nonneg("mu_r_len", &Params::mu_r_len, "m", "rolling friction length mu'_r"),
                        switch_field("use_elastic_force", &Params::use_elastic_force,
                                     "use the elastic normal force instead of the total one")};
    }
  };
  // q_i of the previous step, for the energy booking only (law.hpp): never changes the torque
  struct State {
    Vec3 q_prev;  // N·m
  };
  static constexpr bool state_books_only = true;
  // i ↔ j: the torque on the new i is the old q_j = −q_i
  static State swapped(const State& s) { return {-1.0 * s.q_prev}; }
  static constexpr std::string_view label = "M3";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::always, false, Response::constant_torque, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  // a friction length: μ'_r |F_n| = t.M_m(); the limit from the total force
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.mu_r_len = t.mu_r * t.contact.R_star;
    q.use_elastic_force = 0.0;
    return q;
  }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const {
    LoopForm f;
    f.response = Response::constant_torque;
    f.M_conj = f.M_i_cap = p.mu_r_len * std::abs(p.use_elastic_force != 0.0 ? pp.F_el : pp.F_n);
    f.form = "4 μ'_r |F_n| θ_a";
    return f;
  }
  Params p;
  RelativeConstantTorque() = default;
  explicit RelativeConstantTorque(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const double F = std::abs(p.use_elastic_force != 0.0 ? fn.f_elastic : fn.f);
    const double M = p.mu_r_len * F;
    // q_i = −μ'_r |F_n| ω̂_rel,t
    return constant_torque_against_rolling(M, k, s);
  }
};

}  // namespace rollbench
