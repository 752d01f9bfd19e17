// rollbench — Model 2 of seed 000: constant torque against each particle's own spin, scaled by
// the elastic normal force and a rolling friction length.
//
// Source: seed 000 eq. (2) (docs/references.md; after ref. [9] there); docs/laws.md §4.3:
//   q_i = −μ'_r |F_n^el| ω̂_i,   q_j = −μ'_r |F_n^el| ω̂_j
// μ'_r has the dimension of length; F_n^el is the elastic normal force only. Each particle is
// braked on its own spin (q_j ≠ −q_i); a wall (R_j = ∞, ω_j = 0) takes no torque.
// Parameters: mu_r_len (m). State: the previous torques, for the energy booking only (law.hpp).
// Expected verdicts (docs/laws.md §6): NOT objective (a pair in rigid rotation Ω is braked by
// −μ'_r |F_n^el| Ω̂ on each particle); no static state (chatter); rate and Δt dependent;
// rectangular loop.
// Energy: all work is dissipated; booked as the work of the leapfrog kicks, −½(q_prev + q)·ω on
// each particle (law.hpp): μ'_r |F_n^el| (|ω_i| + |ω_j|) in steady rolling, zero over a chatter.
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct SpinTorqueElasticForce {
  static constexpr LawInfo info{
      "spin_torque_elastic_force", LawKind::rolling,
      "Model 2: constant torque against each particle's spin, elastic force, friction length",
      "seed 000 eq. (2); docs/laws.md §4.3 M2", "q_i = −μ'_r |F_n^el| ω̂_i, q_j = −μ'_r |F_n^el| ω̂_j (wall: q_j = 0)", "q_i, q_j of the previous step (N·m, booking only)",
      "not objective (**measured**, closed form); no static state"};
  struct Params {
    double mu_r_len = 1e-4;  // rolling friction length μ'_r, m
    static constexpr auto fields() {
      return std::array{nonneg("mu_r_len", &Params::mu_r_len, "m", "rolling friction length mu'_r")};
    }
  };
  // each particle's torque of the previous step, for the energy booking only (law.hpp): never
  // changes the torque
  struct State {
    Vec3 q_i, q_j;  // N·m
  };
  static constexpr bool state_books_only = true;
  // i ↔ j: the particles' torques change places
  static State swapped(const State& s) { return {s.q_j, s.q_i}; }
  static constexpr std::string_view label = "M2";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::never, false, Response::constant_torque, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::elastic;
  // a friction length: μ'_r |F_n^el| = t.M_m() (elastic and total force taken equal)
  static Params with_strength(const StrengthTarget& t) { return {t.mu_r * t.contact.R_star}; }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  // q = −μ'_r |F_n^el| ω̂ on each body: power μ'_r |F_n^el| (|ω_i| + |ω_j|)
  LoopForm loop_form(const PairPoint& pp, const PairMotion& m) const {
    const double F = std::abs(pp.F_el);
    LoopForm f;
    f.response = Response::constant_torque;
    f.M_conj = p.mu_r_len * F * (m.s_i + m.s_j);
    f.M_i_cap = p.mu_r_len * F;
    f.form = "4 μ'_r |F_n^el| (s_i + s_j) θ_a";
    return f;
  }
  Params p;
  SpinTorqueElasticForce() = default;
  explicit SpinTorqueElasticForce(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    // M = μ'_r |F_n^el|, the same on both particles
    const double M = p.mu_r_len * std::abs(fn.f_elastic);
    TorqueOutput out;
    // q_i = −μ'_r |F_n^el| ω̂_i, q_j = −μ'_r |F_n^el| ω̂_j; a wall (R_j = ∞) takes none
    out.torque_i = -M * unit_or_zero(k.w_i);
    out.torque_j = select(std::isinf(k.R_j), Vec3{}, -M * unit_or_zero(k.w_j));
    // the work of the kicks (law.hpp): −½(q_prev + q)·ω on each particle
    const Vec3 q_i_prev = s.q_i, q_j_prev = s.q_j;  // copies, not references into s: law.hpp
    out.power_dissipated = sign_law_booked_power(q_i_prev, out.torque_i, k.w_i) +
                           sign_law_booked_power(q_j_prev, out.torque_j, k.w_j);
    out.max_torque = M;
    out.slipping = dot(q_i_prev, out.torque_i) > 0.0;
    s = {out.torque_i, out.torque_j};
    return out;
  }
};

}  // namespace rollbench
