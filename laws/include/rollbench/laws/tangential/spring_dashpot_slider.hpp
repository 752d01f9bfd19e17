// rollbench — tangential spring–dashpot–slider (Cundall–Strack, in Luding's form).
//
// Source: Cundall & Strack (1979); Luding (2008) Granular Matter 10:235 §2.2 eqs. 6–10;
// docs/laws.md §2.4.
//   ξ_t ← carried into the current contact frame (history_to_current_frame: projected onto the
//         tangent plane keeping its length, turned about n by the frame spin);
//   ξ_t += v_t Δt;  f_t0 = −k_t ξ_t − γ_t v_t;
//   |f_t0| ≤ μ_s F_lim: f_t = f_t0;  else f_t = μ_d F_lim f̂_t0, ξ_t = −(f_t + γ_t v_t)/k_t.
// F_lim = F_n^el + k_c δ (the normal law's f_limit). Torque from the sliding force: on i
// −a_i n × f_t, on j −a_j n × f_t (applied by the contact model).
// Parameters: k_t (N/m), gamma_t (kg/s), mu_s, mu_d (−), use_normal_stiffness (switch: take
// k_t from the normal law, e.g. Mindlin's 8 G* sqrt(R* δ)). State: ξ_t (m).
#pragma once

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct TangentialSpringDashpotSlider {
  static constexpr LawInfo info{
      "spring_dashpot_slider", LawKind::tangential, "tangential spring–dashpot–slider (Coulomb)",
      "Cundall & Strack 1979; Luding 2008 Granular Matter 10:235 eqs. 6-10; docs/laws.md §2.4",
      "f_t = −k_t ξ_t − γ_t v_t, |f_t| ≤ μ F_lim, ξ_t kept in the tangent plane",
      "xi_t: tangential spring elongation, m",
      "k_t may come from Mindlin (k_t = 0 at δ → 0 handled); **measured**: when the dashpot "
      "alone exceeds the limit (γ|v| > μ F_lim) the reset ξ = −(f + γv)/k charges the spring, "
      "dissipated power < 0 (same element in every rolling/torsion slider)"};

  struct Params {
    double k_t = 4e4;      // tangential stiffness, N/m
    double gamma_t = 0.0;  // tangential dashpot, kg/s
    double mu_s = 0.5;     // static Coulomb coefficient, −
    double mu_d = 0.5;     // dynamic Coulomb coefficient, −
    double use_normal_stiffness = 0;  // 1: k_t from the normal law (Mindlin)
    static constexpr auto fields() {
      return std::array{positive("k_t", &Params::k_t, "N/m", "tangential spring stiffness"),
                        nonneg("gamma_t", &Params::gamma_t, "kg/s", "tangential dashpot coefficient"),
                        nonneg("mu_s", &Params::mu_s, "-", "static sliding friction coefficient"),
                        nonneg("mu_d", &Params::mu_d, "-", "dynamic sliding friction coefficient"),
                        switch_field("use_normal_stiffness", &Params::use_normal_stiffness,
                                     "take k_t from the normal law (Hertz–Mindlin)")};
    }
    void check(std::string_view law) const {
      if (mu_d > mu_s)
        throw ParameterError("law '" + std::string(law) + "': parameter 'mu_d' = " + format_number(mu_d) +
                             " is not allowed; allowed range [0, mu_s = " + format_number(mu_s) + "]");
    }
  };
  // LAMMPS `tangential linear_history k_t x_gamma_t mu` and LIGGGHTS `tangential history` (kt,
  // coefficientFriction) are this slider with one Coulomb coefficient (mu_s = mu_d) and their
  // own stiffness (use_normal_stiffness off); their limit is mu |F_n| (total), rollbench's mu F_lim.
  static constexpr std::array engine_counterparts{EngineCounterpart{"lammps", "tangential linear_history"},
                                                  EngineCounterpart{"liggghts", "tangential history"}};
  static EngineTangential engine_inputs(const Params& q, EngineTangential e) {
    e.k_t = q.k_t;
    e.gamma_t = q.gamma_t;
    e.mu = q.mu_s;
    return e;
  }
  static Params for_engine(const EngineTangential& e) { return Params{e.k_t, e.gamma_t, e.mu, e.mu, 0.0}; }
  struct State {
    Vec3 xi;  // spring elongation, m
  };
  // i ↔ j: v_t → −v_t (the material points' relative velocity is reversed), so ξ_t → −ξ_t and
  // the force on the new i is the force on the old j.
  static State swapped(const State& s) { return {-s.xi}; }

  Params p;
  TangentialSpringDashpotSlider() = default;
  explicit TangentialSpringDashpotSlider(const Params& params) : p(params) { validate_params(info.name, p); }

  TangentialOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const double kt = (p.use_normal_stiffness != 0.0) ? fn.k_t : p.k_t;
    s.xi = history_to_current_frame(s.xi, k);
    SliderStep st = spring_dashpot_slider(s.xi, k.v_t, kt, p.gamma_t, p.mu_s * fn.f_limit,
                                                p.mu_d * fn.f_limit, k.dt);
    return {st.f, st.power_dissipated, st.stored_energy, st.slipping};
  }
  // The static Coulomb limit μ_s F_n^lim at a contact with normal output fn, N: a contact's
  // friction mobilisation is |f_t| over it (the micro-structure measures, assemblies/fabric.hpp).
  double static_limit(const NormalOutput& fn) const { return p.mu_s * fn.f_limit; }
};

}  // namespace rollbench
