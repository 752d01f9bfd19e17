// rollbench — linear spring–dashpot normal law.
//
// Source: Cundall & Strack (1979) Géotechnique 29:47; restitution-based damping as in seeds
// 001 and 002 (Holmes et al. 2016 eq. 3), docs/laws.md §2.1.
//   F_n = k_n δ + γ_n δ̇,   γ_n = 2 sqrt(m_eff k_n) (−ln e)/sqrt(π² + ln² e),
// no tension: F_n = max(F_n, 0) (the elastic part is never negative in contact).
// Parameters: k_n (N/m), e (coefficient of normal restitution, −). State: none.
// Energy: stored ½ k_n δ²; dissipated power γ_n δ̇² while F_n > 0. When the no-tension cut
// acts (separating fast) no force acts, and the dissipated power is the
// elastic power the cut removes, −F_el δ̇ (the contact force is zero).
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench {

struct LinearSpringDashpot {
  static constexpr LawInfo info{
      "linear_spring_dashpot", LawKind::normal, "linear spring–dashpot with restitution damping",
      "Cundall & Strack 1979; Holmes et al. 2016 (seed 002) eqs. 2-3; docs/laws.md §2.1",
      "F_n = max(0, k_n δ + γ_n dδ/dt), γ_n = 2 sqrt(m_eff k_n)(−ln e)/sqrt(π² + ln² e)", "none",
      "no tension; with the cut the rebound is above e (closed form tested: 0.9 → 0.902)"};

  struct Params {
    double k_n = 1e5;  // normal stiffness, N/m
    double e = 0.9;    // coefficient of normal restitution, −
    static constexpr auto fields() {
      return std::array{positive("k_n", &Params::k_n, "N/m", "normal spring stiffness"),
                        Field<Params>{"e", &Params::e, "-", 0.0, 1.0, true, "coefficient of normal restitution"}};
    }
  };
  struct State {};
  // traits.hpp: k_n is the target's stiffness; the dashpot gives the restitution itself (γ_n from
  // e and each pair's m_eff, below), so m_eff, δ and R are not needed
  static Params with_stiffness(const NormalTarget& t) { return Params{t.k_n, t.restitution}; }
  // LAMMPS `hooke k_n g damping mass_velocity` and LIGGGHTS `model hooke/stiffness` (kn, gamman =
  // g) are this spring with a dashpot g m_eff: rollbench's γ_n(m_eff) at the reference pair of
  // reduced mass e.m_eff only (γ_n/m_eff ∝ m_eff^−1/2 here, g the same for every pair there).
  static constexpr std::array engine_counterparts{EngineCounterpart{"lammps", "hooke"},
                                                  EngineCounterpart{"liggghts", "model hooke/stiffness"}};
  static EngineNormal engine_inputs(const Params& q, EngineNormal e) {
    e.k_n = q.k_n;
    e.g = LinearSpringDashpot(q).damping(e.m_eff) / e.m_eff;
    return e;
  }
  // e from g at m_eff: c = g sqrt(m_eff/k_n)/2, e = exp(−π c/sqrt(1 − c²))
  static Params for_engine(const EngineNormal& e) {
    const double c = 0.5 * e.g * std::sqrt(e.m_eff / e.k_n);
    return Params{e.k_n, c >= 1.0 ? 0.0 : std::exp(-kPi * c / std::sqrt(1.0 - c * c))};
  }

  Params p;
  LinearSpringDashpot() = default;
  explicit LinearSpringDashpot(const Params& params) : p(params) { validate_params(info.name, p); }

  // γ_n from the restitution coefficient (exact for the linear oscillator).
  double damping(double m_eff) const {
    const double l = std::log(p.e);
    return 2.0 * std::sqrt(m_eff * p.k_n) * (-l) / std::sqrt(kPi * kPi + l * l);
  }

  NormalOutput evaluate(const ContactKinematics& k, State& /*s*/) const {
    NormalOutput out;
    const double f_el = p.k_n * k.delta;
    const double gamma = damping(k.m_eff);
    const double f_total = f_el + gamma * k.delta_dot;
    out.f_elastic = f_el;
    out.f_limit = f_el;
    out.k_n = p.k_n;
    out.stored_energy = 0.5 * p.k_n * k.delta * k.delta;
    // F_n = 0 (no tension): the spring's released power −F_el δ̇ goes nowhere but out of the
    // ledger. Selects, not branches (vectorisable).
    const bool pushing = f_total > 0.0;
    out.f = pushing ? f_total : 0.0;
    out.power_dissipated = pushing ? gamma * k.delta_dot * k.delta_dot : -f_el * k.delta_dot;
    return out;
  }
};

}  // namespace rollbench
