// rollbench — elastic–plastic spring–dashpot rolling model (EPSD), Ai et al. (2011) model C.
//
// Source: Ai, Chen, Rotter & Ooi (2011) Powder Technol. 206:269 model C, as written in Wu et al.
// (2019) eqs. 1–4 (seed 003, docs/references.md; LIGGGHTS `rolling_friction epsd`); Iwashita &
// Oda (1998); docs/laws.md §4.10:
//   Δθ_r = ω_rel,t Δt                                   (relative rolling rotation increment)
//   M^k ← M^k carried into the current contact frame (projected, keeping its length, and
//         turned about n by the frame spin: history_to_current_frame)
//   M^k_trial = M^k − k_r Δθ_r,   |M^k| ≤ M_m: M^k = M_m M̂^k_trial if |M^k_trial| > M_m   (eq. 1)
//   k_r = c k_n μ_r² R*²    (c = 2.25 in 3D, Ai et al. 2011; c = 3 in 2D, Wu et al. 2019, seed 003)
//   M_m = μ_r R* |F_n|
//   M^d = −C_r ω_rel,t below the limit, −f C_r ω_rel,t at full mobilisation            (eq. 2)
//   C_r = η_r 2 sqrt(I_r k_r)                                                           (eq. 3)
//   I_r = [1/(I_i + m_i a_i²) + 1/(I_j + m_j a_j²)]⁻¹  (eq. 4, from kinematics.hpp; wall: I_i + m_i a_i²)
//   q_i = M^k + M^d,   q_j = −q_i
// k_n is the normal law's current tangent stiffness (NormalOutput.k_n; a negative value on an
// adhesive branch gives k_r = 0). F_n is the total normal force (docs/laws.md §4.10), or the elastic
// one with `use_elastic_force`. The projection step is this project's correction of the
// suspect noted in docs/battery.md §E (LIGGGHTS never rotates the stored torque).
// Parameters: mu_r (−), c (−), eta_r (−), f (−, in [0, 1]), use_elastic_force (switch).
// State: M (N·m), the spring torque on i.
// Expected verdicts (docs/laws.md §6): objective (with the projection); rate independent with the
// dashpot off; holds a static state; parallelogram loop 4 M_m (θ_a − θ_y), θ_y = M_m/k_r.
// Energy: stored |M^k|²/(2 k_r); dissipated: dashpot (f) C_r |ω_rel,t|² plus, on slip, the
// mean spring torque times the slip rotation, (M_old + M)·(M_trial − M)/(2 k_r Δt) (law.hpp). With k_r fixed (linear k_n, constant R*) the ledger closes
// as the slider of law.hpp does; with an overlap-dependent k_n (Hertz) the stored energy jumps
// when k_r changes at fixed M — the known suspect of docs/battery.md §A5.
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct Epsd {
  static constexpr LawInfo info{
      "epsd", LawKind::rolling, "elastic-plastic spring-dashpot rolling model (Ai et al. 2011 model C)",
      "Ai et al. 2011 Powder Technol. 206:269 model C; Wu et al. 2019 eqs. 1-4 (seed 003); LIGGGHTS epsd; docs/laws.md §4.10",
      "M^k += −k_r ω_rel,t Δt, |M^k| ≤ μ_r R* |F_n|, k_r = c k_n μ_r² R*²; M^d = −(f) η_r 2 sqrt(I_r k_r) ω_rel,t; "
      "q_i = M^k + M^d",
      "M: spring torque on i, N*m (kept in the tangent plane)",
      "**c = 2.25 (3D, Ai) default, 3 (2D, seed 003)**; M projected into the tangent plane "
      "(LIGGGHTS does not); objective"};
  struct Params {
    double mu_r = 0.1;             // rolling friction coefficient, −
    double c = 2.25;               // stiffness prefactor: 2.25 (3D, Ai et al.) or 3 (2D, Wu et al. 2019, seed 003), −
    double eta_r = 0.0;            // rolling viscous damping ratio, −
    double f = 0.0;                // dashpot factor at full mobilisation, −
    double use_elastic_force = 0;  // 1: M_m from |F_n^el| instead of |F_n|
    static constexpr auto fields() {
      return std::array{nonneg("mu_r", &Params::mu_r, "-", "rolling friction coefficient (lever arm R*)"),
                        positive("c", &Params::c, "-", "k_r = c k_n mu_r^2 R*^2: 2.25 in 3D (Ai), 3 in 2D (Wu et al. 2019)"),
                        nonneg("eta_r", &Params::eta_r, "-", "rolling viscous damping ratio"),
                        in_range("f", &Params::f, "-", 0.0, 1.0, "dashpot factor at full mobilisation"),
                        switch_field("use_elastic_force", &Params::use_elastic_force,
                                     "limit from the elastic normal force instead of the total one")};
    }
  };
  struct State {
    Vec3 M;  // spring torque on i, N·m
  };
  // i ↔ j: ω_rel,t → −ω_rel,t, so the accumulated torque on the new i is the old torque on j.
  static State swapped(const State& s) { return {-s.M}; }

  static constexpr std::string_view label = "";
  // LIGGGHTS (src/rolling_model_epsd*.h, 3.8) has three versions of this law, all with the
  // stored torque kept unprojected (the header's notes):
  //   `epsd2`: rolling stiffness k_t R*², no dashpot: c = e.k_r/(k_n μ_r²) with e.k_r = k_t;
  //   `epsd`:  c = 2.25, dashpot coefficientRollingViscousDamping·2 sqrt(I_r k_r) off at full
  //            mobilisation (f = 0), η_r = e.eta_r;
  //   `epsd3`: c = rollingStiffness = e.c, the dashpot of `epsd`.
  static constexpr std::array engine_counterparts{EngineCounterpart{"liggghts", "rolling_friction epsd2"},
                                                  EngineCounterpart{"liggghts", "rolling_friction epsd"},
                                                  EngineCounterpart{"liggghts", "rolling_friction epsd3"}};
  static Params for_engine(const EngineRolling& e) {
    Params q;
    q.mu_r = e.mu_r;
    q.f = 0.0;
    if (e.keyword.empty() || e.keyword == "rolling_friction epsd2") {
      q.c = e.k_r / (e.k_n * e.mu_r * e.mu_r);
      q.eta_r = 0.0;
    } else {
      q.c = e.keyword == "rolling_friction epsd" ? 2.25 : e.c;
      q.eta_r = e.eta_r;
    }
    return q;
  }
  // the inverse (`rollbench export`), for each of the three LIGGGHTS laws (e.keyword)
  static EngineRolling engine_inputs(const Params& q, EngineRolling e) {
    e.mu_r = q.mu_r;
    e.k_r = q.c * e.k_n * q.mu_r * q.mu_r;  // epsd2: its stiffness kt R*² must be this
    e.c = q.c;                               // epsd3: rollingStiffness (epsd: its fixed 2.25)
    e.eta_r = q.eta_r;                       // epsd, epsd3: coefficientRollingViscousDamping
    e.gamma_r = 0.0;
    return e;
  }
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  static constexpr LimitForce limit_force = LimitForce::total;
  // M_m = μ_r R* |F_n|: μ_r = t.mu_r. The stiffness is the source's own, k_r = c k_n μ_r² R*²
  // with c = 2.25 in 3D (Ai et al. 2011) and 3 in 2D (seed 003), not t.k_r; C_r = η_r 2 sqrt(I_r k_r)
  // gives the damping ratio η_r = t.zeta directly.
  static Params with_strength(const StrengthTarget& t) {
    Params q;
    q.mu_r = t.mu_r;
    q.c = t.contact.dimension == 2 ? 3.0 : 2.25;
    q.eta_r = t.zeta;
    q.f = 0.0;
    return q;
  }
  double angular_stiffness(const ReferenceContact& c) const {
    return p.c * std::max(c.k_n, 0.0) * p.mu_r * p.mu_r * c.R_star * c.R_star;
  }
  // closed form with the dashpot off: k_r = c k_n μ_r² R*², limit μ_r R* |F_n|
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const {
    LoopForm f;
    if (p.eta_r != 0.0) return f;
    const double Rs = pp.R_star();
    const double k = p.c * pp.k_n * p.mu_r * p.mu_r * Rs * Rs;
    f.response = Response::elastic_plastic;
    f.M_conj = f.M_i_cap = p.mu_r * Rs * std::abs(p.use_elastic_force != 0.0 ? pp.F_el : pp.F_n);
    f.theta_y0 = f.theta_y = f.M_conj / k;
    f.k_i = k;
    f.form = "4 μ_r R* |F_n| (θ_a − θ_y), k_r = c k_n μ_r² R*²";
    return f;
  }
  Params p;
  Epsd() = default;
  explicit Epsd(const Params& params) : p(params) { validate_params(info.name, p); }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    TorqueOutput out;
    const double F = std::abs(p.use_elastic_force != 0.0 ? fn.f_elastic : fn.f);
    // k_r = c k_n μ_r² R*²
    const double k_r = fn.k_n > 0.0 ? p.c * fn.k_n * p.mu_r * p.mu_r * k.R_star * k.R_star : 0.0;
    // M_m = μ_r R* |F_n|
    const double M_m = p.mu_r * k.R_star * F;
    // M^k += −k_r Δθ_r, Δθ_r = ω_rel,t Δt, capped at M_m (law.hpp: branch-free and stored once;
    // in-place updates of the history blocked GCC's vectorisation of the solver's contact loop,
    // "compilation time alias")
    const CappedSpringStep sp = capped_rotational_spring(history_to_current_frame(s.M, k), k.w_rel_t, k_r, M_m, k.dt);
    const Vec3 M = sp.M;
    s.M = M;
    out.slipping = sp.slipping;
    // C_r = η_r 2 sqrt(I_r k_r), times f at full mobilisation
    const double C_r = p.eta_r * 2.0 * std::sqrt(k.I_r * k_r) * (out.slipping ? p.f : 1.0);
    // q_i = M^k − C_r ω_rel,t
    out.torque_i = M - C_r * k.w_rel_t;
    out.torque_j = -out.torque_i;
    out.stored_energy = sp.stored_energy;
    out.power_dissipated = C_r * norm2(k.w_rel_t) + (k.dt > 0.0 ? sp.slip_energy / k.dt : 0.0);
    // the spring is capped at M_m; the dashpot adds C_r |ω_rel,t| on top
    out.max_torque = M_m + C_r * norm(k.w_rel_t);
    return out;
  }
};

}  // namespace rollbench
