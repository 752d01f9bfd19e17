// rollbench — viscous rolling torque (rolling friction "case (ii)").
//
// Source: Ai et al. (2011) Powder Technol. 206:269 model B; Holmes et al. (2016) eq. 7
// (seed 002); docs/laws.md §4.8:
//   q_i = −μ_r R* |F_n| (a_i ω_i − a_j ω_j)_t,   q_j = −q_i
// (·)_t: the part in the tangent plane; a_i, a_j the lever arms (wall: a_j ω_j → 0). Here μ_r
// has units s/m, so that μ_r R* |F_n| is a rotational damping coefficient (N·m·s/rad) per unit
// lever arm.
// Parameters: mu_r (s/m). State: none.
// Expected verdicts (docs/laws.md §6): objective only for equal radii (a pair in rigid rotation Ω
// gets q_i = −μ_r R* |F_n| (a_i − a_j) Ω_t); torque ∝ rate (never rate independent); no static
// state (it never holds); elliptic loop π c Ω θ_a².
// Energy: power = −q_i·ω_rel = μ_r R* |F_n| (a_i ω_i − a_j ω_j)_t·ω_rel,t. This is ≥ 0 for
// equal radii or a wall, but NOT for unequal radii: the law is then not passive (it can feed
// energy into the pair). The reported power is this exact value, sign included.
#pragma once

#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct ViscousTorque {
  static constexpr LawInfo info{
      "viscous_torque", LawKind::rolling, "viscous torque on the contact-point rolling velocity (Ai model B)",
      "Ai et al. 2011 model B; Holmes et al. 2016 (seed 002) eq. 7; docs/laws.md §4.8",
      "q_i = −μ_r R* |F_n| (a_i ω_i − a_j ω_j)_t, q_j = −q_i, μ_r in s/m", "none",
      "objective only for equal radii; **measured: not passive for unequal radii** (feeds energy)"};
  struct Params {
    double mu_r = 0.1;  // viscous rolling coefficient, s/m
    static constexpr auto fields() {
      return std::array{nonneg("mu_r", &Params::mu_r, "s/m", "viscous rolling coefficient")};
    }
  };
  struct State {};
  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::equal_radii, false, Response::viscous, Passivity::not_for_unequal_pairs};
  static constexpr LimitForce limit_force = LimitForce::total;
  // no maximum torque: the torque on i turning alone at t.omega_c, μ_r R* |F_n| a_i ω_c, is t.M_m()
  static Params with_strength(const StrengthTarget& t) { return {t.mu_r / (t.contact.a_i * t.omega_c)}; }
  double angular_stiffness(const ReferenceContact&) const { return 0.0; }  // no spring
  // q_i = −μ_r R* |F_n| (a_i ω_i − a_j ω_j)_t: power μ_r R* |F_n| (a_i s_i + a_j s_j) ω² = μ_r R*² |F_n| κ_CP ω²
  LoopForm loop_form(const PairPoint& pp, const PairMotion& m) const {
    const double Rs = pp.R_star();
    LoopForm f;
    f.response = Response::viscous;
    f.c_conj = p.mu_r * Rs * Rs * std::abs(pp.F_n) * m.kappa_cp;
    f.M_i_cap = INFINITY;
    f.form = "4 μ_r R*² |F_n| κ_CP θ̇ θ_a";
    return f;
  }
  Params p;
  ViscousTorque() = default;
  explicit ViscousTorque(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State&) const {
    const double c = p.mu_r * k.R_star * std::abs(fn.f);
    TorqueOutput out;
    // q_i = −μ_r R* |F_n| (a_i ω_i − a_j ω_j)_t
    out.torque_i = -c * tangential_part(k.aw_i - k.aw_j, k.n);
    out.torque_j = -out.torque_i;
    // power taken from the pair: −(q_i·ω_i + q_j·ω_j) = −q_i·ω_rel
    out.power_dissipated = -dot(out.torque_i, k.w_rel);
    out.max_torque = kInf;
    return out;
  }
};

}  // namespace rollbench
