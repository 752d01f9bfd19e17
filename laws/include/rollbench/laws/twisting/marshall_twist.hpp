// rollbench — Marshall's twisting spring–dashpot–slider (as LAMMPS `twisting marshall`).
//
// Source: Marshall (2009) J. Comput. Phys. 228:1541; LAMMPS pair granular `twisting marshall`
// documentation; docs/laws.md §4.13:
//   a = sqrt(R* δ)                         (contact radius; the Hertz radius of the lever-arm R*)
//   k_tw = ½ k_t a²,  γ_tw = ½ γ_t a²,  μ_tw = (2/3) μ_t a
//   θ_tw += (ω_rel·n) Δt;  M0 = −k_tw θ_tw − γ_tw (ω_rel·n)
//   |M0| > μ_tw F_lim: M = μ_tw F_lim sign(M0), θ_tw = −(M + γ_tw ω_rel·n)/k_tw (0 if k_tw = 0)
//   q_i = M n,  q_j = −q_i
// The contact radius is a choice kept visible (docs/laws.md §4.13): a = sqrt(R* δ) with R* the
// reduced lever-arm radius, for every normal law (LAMMPS takes a from its normal model).
// k_t, γ_t, μ_t are the sliding law's coefficients (given here again; `use_normal_stiffness`
// takes k_t from the normal law, e.g. Mindlin's 8 G* sqrt(R δ)).
// Parameters: k_t (N/m), gamma_t (kg/s), mu_t (−), use_normal_stiffness (switch).
// State: theta_tw (rad), the twisting spring angle (a scalar along n: unchanged by i ↔ j).
// Expected verdicts: objective; rate independent with the dashpot off; static state;
// parallelogram loop. k_tw ∝ δ: under normal-load cycling the stored energy changes at fixed
// θ_tw (the ledger does not close, as for every overlap-dependent stiffness).
// Energy: stored ½ k_tw θ_tw²; dissipated γ_tw (ω_rel·n)² plus slip.
// Engine counterpart: LAMMPS pair granular `twisting marshall` (no coefficients of its own: it
// takes k_t, the tangential damping and μ_t of the tangential model `linear_history k_t x_γ μ_t`
// and the contact radius a = sqrt(R* δ) of a non-JKR normal model; LAMMPS 2022-01
// src/GRANULAR/pair_granular.cpp, read). Mapping: k_t = k_t, gamma_t = the tangential damping in
// kg/s, mu_t = μ_t. LAMMPS's limit takes |F_n| total.
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct MarshallTwist {
  static constexpr LawInfo info{
      "marshall_twist", LawKind::twisting, "Marshall twisting spring-dashpot-slider (LAMMPS twisting marshall)",
      "Marshall 2009 J. Comput. Phys. 228:1541; LAMMPS twisting marshall; docs/laws.md §4.13",
      "a = sqrt(R* δ); k = ½ k_t a², γ = ½ γ_t a², μ = (2/3) μ_t a; M = −k θ_tw − γ ω_rel·n, |M| ≤ μ F_lim; q_i = M n",
      "theta_tw: twisting spring angle, rad",
      "**contact radius a = √(R* δ)** for every normal law"};
  struct Params {
    double k_t = 4e4;                 // tangential stiffness, N/m
    double gamma_t = 0.0;             // tangential dashpot, kg/s
    double mu_t = 0.5;                // sliding friction coefficient, −
    double use_normal_stiffness = 0;  // 1: k_t from the normal law (Mindlin)
    static constexpr auto fields() {
      return std::array{positive("k_t", &Params::k_t, "N/m", "tangential stiffness (k_tw = k_t a^2/2)"),
                        nonneg("gamma_t", &Params::gamma_t, "kg/s", "tangential dashpot (gamma_tw = gamma_t a^2/2)"),
                        nonneg("mu_t", &Params::mu_t, "-", "sliding friction coefficient (mu_tw = 2 mu_t a/3)"),
                        switch_field("use_normal_stiffness", &Params::use_normal_stiffness,
                                     "take k_t from the normal law (Hertz-Mindlin)")};
    }
  };
  struct State {
    double theta_tw = 0;  // twisting spring angle, rad
  };
  static State swapped(const State& s) { return s; }

  static constexpr std::string_view label = "";
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::limit;
  static constexpr std::array engine_counterparts{EngineCounterpart{"lammps", "twisting marshall"}};
  static Params for_engine(const EngineTwisting& e) { return {e.k_t, e.gamma_t, e.mu_t, 0.0}; }
  // the source builds the twist from the sliding law (k_tw = ½ k_t a², μ_tw = ⅔ μ_t a): it takes
  // the contact's tangential stiffness and friction, not a rolling strength; dashpot off
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.k_t = t.k_t;
    q.gamma_t = 0.0;
    q.mu_t = t.mu;
    return q;
  }
  // LAMMPS `twisting marshall` (no parameters of its own) is this law on the tangential model's
  // k_t, damping and friction: exportable when they are the contact's slider's (`rollbench
  // export` compares with its EngineTangential; the battery sets it up from EngineTwisting,
  // above); LAMMPS takes a from its own overlap and R*
  static EngineTangential engine_inputs(const Params& q, EngineTangential e) {
    e.k_t = q.k_t;
    e.gamma_t = q.gamma_t;
    e.mu = q.mu_t;
    return e;
  }
  static Params for_engine(const EngineTangential& e) { return Params{e.k_t, e.gamma_t, e.mu, 0.0}; }
  // ½ k_t a², a² = R* δ
  double angular_stiffness(const ReferenceContact& c) const { return 0.5 * p.k_t * c.R_star * std::max(c.delta, 0.0); }
  Params p;
  MarshallTwist() = default;
  explicit MarshallTwist(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const double kt = p.use_normal_stiffness != 0.0 ? fn.k_t : p.k_t;
    // a² = R* δ
    const double a2 = k.R_star * std::max(k.delta, 0.0);
    // k_tw = ½ k_t a², γ_tw = ½ γ_t a², μ_tw = (2/3) μ_t a
    const double k_tw = 0.5 * kt * a2;
    const double g_tw = 0.5 * p.gamma_t * a2;
    const double mu_tw = (2.0 / 3.0) * p.mu_t * std::sqrt(a2);
    Vec3 th{s.theta_tw, 0.0, 0.0};
    SliderStep st = spring_dashpot_slider(th, Vec3{k.w_rel_n, 0.0, 0.0}, k_tw, g_tw, mu_tw * fn.f_limit,
                                                mu_tw * fn.f_limit, k.dt);
    s.theta_tw = th.x;
    TorqueOutput out;
    // q_i = M n
    out.torque_i = st.f.x * k.n;
    out.torque_j = -out.torque_i;
    out.power_dissipated = st.power_dissipated;
    out.stored_energy = st.stored_energy;
    out.max_torque = mu_tw * fn.f_limit;
    out.slipping = st.slipping;
    return out;
  }
};

}  // namespace rollbench
