// rollbench — Model 1 of seed 000: constant torque against each particle's own spin, scaled by
// the total normal force and the particle's radius.
//
// Source: seed 000 eq. (1) (docs/references.md; after Zhou et al. 1999 and ref. [18,26] there);
// docs/laws.md §4.2:
//   q_i = −μ_r R_i |F_n| ω̂_i,   q_j = −μ_r R_j |F_n| ω̂_j
// F_n is the total normal force (elastic + damping), R the particle's own radius (not a lever
// arm). Each particle is braked on its own spin: the law is not a pair law (q_j ≠ −q_i). A
// wall (R_j = ∞, ω_j = 0) takes no torque.
// Parameters: mu_r (−). State: the previous torques, for the energy booking only (law.hpp).
// Expected verdicts (docs/laws.md §6): NOT objective — a pair in rigid rotation Ω is braked by
// −μ_r R_i |F_n| Ω̂ on i and −μ_r R_j |F_n| Ω̂ on j; no static state (chatter), dynamics depend
// on Δt and rate; rectangular loop.
// Energy: all work is dissipated; booked as the work of the leapfrog kicks, −½(q_prev + q)·ω on
// each particle (law.hpp): μ_r |F_n| (R_i |ω_i| + R_j |ω_j|) in steady rolling, zero over a chatter.
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct SpinTorqueTotalForce {
  static constexpr LawInfo info{
      "spin_torque_total_force", LawKind::rolling, "Model 1: constant torque against each particle's spin, total force",
      "seed 000 eq. (1); docs/laws.md §4.2 M1", "q_i = −μ_r R_i |F_n| ω̂_i, q_j = −μ_r R_j |F_n| ω̂_j (wall: q_j = 0)", "q_i, q_j of the previous step (N·m, booking only)",
      "not objective (**measured**: brakes a rigid rotation by exactly −μ_r R |F_n| Ω̂); no "
      "static state"};
  struct Params {
    double mu_r = 0.1;  // rolling friction coefficient, −
    static constexpr auto fields() {
      return std::array{nonneg("mu_r", &Params::mu_r, "-", "rolling friction coefficient (lever arm R_i)")};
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
  static constexpr std::string_view label = "M1";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::never, false, Response::constant_torque, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  // lever R_i: μ_r R_i F_n = t.M_m() (R_i = 2 R* at equal radii)
  static Params with_strength(const StrengthTarget& t) { return {t.mu_r * (t.contact.R_star / t.contact.R_i)}; }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  // q_i = −μ_r R_i |F_n| ω̂_i, q_j = −μ_r R_j |F_n| ω̂_j: power μ_r |F_n| (R_i |ω_i| + R_j |ω_j|)
  LoopForm loop_form(const PairPoint& pp, const PairMotion& m) const {
    const double F = std::abs(pp.F_n);
    LoopForm f;
    f.response = Response::constant_torque;
    f.M_conj = p.mu_r * F * (pp.R_i * m.s_i + pp.R_j * m.s_j);
    f.M_i_cap = p.mu_r * pp.R_i * F;
    f.form = "4 μ_r |F_n| (R_i s_i + R_j s_j) θ_a";
    return f;
  }
  Params p;
  SpinTorqueTotalForce() = default;
  explicit SpinTorqueTotalForce(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const double F = std::abs(fn.f);
    TorqueOutput out;
    // q_i = −μ_r R_i |F_n| ω̂_i
    const double M_i = p.mu_r * k.R_i * F;
    out.torque_i = -M_i * unit_or_zero(k.w_i);
    // q_j = −μ_r R_j |F_n| ω̂_j; a wall (R_j = ∞) takes none
    out.torque_j = select(std::isinf(k.R_j), Vec3{}, -(p.mu_r * k.R_j * F) * unit_or_zero(k.w_j));
    // the work of the kicks (law.hpp): −½(q_prev + q)·ω on each particle
    const Vec3 q_i_prev = s.q_i, q_j_prev = s.q_j;  // copies, not references into s: law.hpp
    out.power_dissipated = sign_law_booked_power(q_i_prev, out.torque_i, k.w_i) +
                           sign_law_booked_power(q_j_prev, out.torque_j, k.w_j);
    out.max_torque = M_i;
    out.slipping = dot(q_i_prev, out.torque_i) > 0.0;
    s = {out.torque_i, out.torque_j};
    return out;
  }
};

}  // namespace rollbench
