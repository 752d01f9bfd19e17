// rollbench — Luding's torsion spring–dashpot–slider.
//
// Source: Luding (2008) Granular Matter 10:235 §2.3 (torsion, eqs. 15–17 with the torsion
// velocity); docs/laws.md §4.13:
//   v_o = R* (ω_rel·n)                       (torsion velocity, along n)
//   ξ_o += v_o Δt;  f_o0 = −k_o ξ_o − γ_o v_o;
//   |f_o0| > μ_o,s F_lim: f_o = μ_o,d F_lim sign(f_o0), ξ_o = −(f_o + γ_o v_o)/k_o
//   q_i = R* f_o n,  q_j = −q_i,  max |q_i| = μ_o,s R* F_lim
// The spring is a scalar along n (the torsion spring "projected onto n" of Luding): ω_rel·n and
// ξ_o are unchanged by i ↔ j (both n and ω_rel flip) and by any rotation of the frame.
// Parameters: k_o (N/m), gamma_o (kg/s), mu_o_s, mu_o_d (−). State: xi_o (m).
// Expected verdicts: objective; rate independent with the dashpot off; static state;
// parallelogram loop.
// Energy: as the slider of law.hpp: stored ½ k_o ξ_o², dissipated γ_o v_o² + slip.
// Engine counterpart: LAMMPS pair granular `twisting sds k_tw γ_tw μ_tw` (LAMMPS 2022-01
// src/GRANULAR/pair_granular.cpp, read: θ_tw += (ω_i − ω_j)·n Δt, M = −k_tw θ_tw − γ_tw ω_rel·n,
// |M| ≤ μ_tw |F_n| with the slider reset to the limit, q_i = M n) is this law in angles:
// k_tw = k_o R*², γ_tw = γ_o R*², μ_tw = μ_o R* (one coefficient: μ_o_s = μ_o_d). LAMMPS's
// limit takes |F_n| total (this law: its normal law's f_limit).
#pragma once

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct LudingTorsion {
  static constexpr LawInfo info{
      "luding_torsion", LawKind::twisting, "torsion spring-dashpot-slider on v_o = R* ω_rel·n",
      "Luding 2008 Granular Matter 10:235 §2.3; docs/laws.md §4.13",
      "v_o = R* ω_rel·n; f_o = −k_o ξ_o − γ_o v_o, |f_o| ≤ μ_o F_lim; q_i = R* f_o n", "xi_o: torsion spring along n, m",
      "objective"};
  struct Params {
    double k_o = 4e4;      // torsion pseudo-force stiffness, N/m (angular: k_o R*²)
    double gamma_o = 0.0;  // torsion dashpot, kg/s
    double mu_o_s = 0.1;   // static torsion friction coefficient, −
    double mu_o_d = 0.1;   // dynamic torsion friction coefficient, −
    static constexpr auto fields() {
      return std::array{positive("k_o", &Params::k_o, "N/m", "torsion spring stiffness (angular: k_o R*^2)"),
                        nonneg("gamma_o", &Params::gamma_o, "kg/s", "torsion dashpot coefficient"),
                        nonneg("mu_o_s", &Params::mu_o_s, "-", "static torsion friction coefficient"),
                        nonneg("mu_o_d", &Params::mu_o_d, "-", "dynamic torsion friction coefficient")};
    }
    void check(std::string_view law) const {
      if (mu_o_d > mu_o_s)
        throw ParameterError("law '" + std::string(law) + "': parameter 'mu_o_d' = " + format_number(mu_o_d) +
                             " is not allowed; allowed range [0, mu_o_s = " + format_number(mu_o_s) + "]");
    }
  };
  struct State {
    double xi_o = 0;  // torsion spring, m (along n)
  };
  static State swapped(const State& s) { return s; }

  static constexpr std::string_view label = "";
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::limit;
  static constexpr std::array engine_counterparts{EngineCounterpart{"lammps", "twisting sds"}};
  // k_o = k_tw/R*², γ_o = γ_tw/R*², μ_o = μ_tw/R*
  static Params for_engine(const EngineTwisting& e) {
    if (!(e.R_star > 0))
      throw ParameterError("law 'luding_torsion': engine input 'R_star' = " + format_number(e.R_star) +
                           " is not allowed; allowed range (0, inf) m");
    const double r2 = e.R_star * e.R_star;
    return {e.k_tw / r2, e.gamma_tw / r2, e.mu_tw / e.R_star, e.mu_tw / e.R_star};
  }
  // limit μ_o R* F_lim = t.M_m(), angular stiffness k_o R*² = t.k_r R*²; dashpot off
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.k_o = t.k_r;
    q.gamma_o = 0.0;
    q.mu_o_s = q.mu_o_d = t.mu_r;
    return q;
  }
  double angular_stiffness(const ReferenceContact& c) const { return p.k_o * c.R_star * c.R_star; }
  Params p;
  LudingTorsion() = default;
  explicit LudingTorsion(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    // v_o = R* ω_rel·n; the scalar slider is the vector one on a line
    const double v_o = k.R_star * k.w_rel_n;
    Vec3 xi{s.xi_o, 0.0, 0.0};
    SliderStep st = spring_dashpot_slider(xi, Vec3{v_o, 0.0, 0.0}, p.k_o, p.gamma_o, p.mu_o_s * fn.f_limit,
                                                p.mu_o_d * fn.f_limit, k.dt);
    s.xi_o = xi.x;
    TorqueOutput out;
    // q_i = R* f_o n
    out.torque_i = (k.R_star * st.f.x) * k.n;
    out.torque_j = -out.torque_i;
    out.power_dissipated = st.power_dissipated;
    out.stored_energy = st.stored_energy;
    out.max_torque = p.mu_o_s * k.R_star * fn.f_limit;
    out.slipping = st.slipping;
    return out;
  }
};

}  // namespace rollbench
