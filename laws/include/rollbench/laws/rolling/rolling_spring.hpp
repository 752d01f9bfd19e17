// rollbench — rolling spring–dashpot–slider on a chosen rolling velocity: Models 4 and 5 of
// seed 000 and the contact-point variant.
//
// Source: Luding (2008) Granular Matter 10:235 §2.3 eqs. 15–17; docs/laws.md §4.5 "the rolling
// spring–dashpot–slider":
//   1. ξ_r ← projection of ξ_r onto the current tangent plane, keeping its length, then turned
//      about n by the frame spin ½(ω_i + ω_j)·n Δt (history_to_current_frame, kinematics.hpp);
//   2. ξ_r += v_r Δt;   3. f_r0 = −k_r ξ_r − γ_r v_r;
//   4. |f_r0| > μ_r,s F_lim: f_r = μ_r,d F_lim f̂_r0, ξ_r = −(f_r + γ_r v_r)/k_r; else f_r = f_r0;
//   5. torque on i  q_i = R* n × f_r, on j −q_i (M4, M5); for the contact-point reading
//      q_i = a_i n × f_r, q_j = −a_j n × f_r (see below).
// Maximum rolling torque μ_r R* F_lim (contact point: μ_r a_i F_lim on i); angular stiffness
// k_r R*² (contact point: k_r a_i² for i turning against a fixed j). F_lim = F_n^el + k_c δ.
// Parameters: k_r (N/m, a pseudo-force stiffness), gamma_r (kg/s), mu_r_s, mu_r_d (−).
// State: ξ_r (m), the rolling spring.
//
// The three laws differ only in v_r (docs/laws.md §3):
//   M4 `kuhn_bagi_spring`       v_r^KB (this project's reading of seed 000's Model 4)
//   M5 `luding_spring`          v_r^L  (Luding/Wang; LAMMPS `rolling sds`)
//   `contact_point_spring`      v_r^CP (the other candidate reading of Model 4)
// Expected verdicts (docs/laws.md §6): M4, M5 objective, rate independent with dashpots off, hold a
// static state, parallelogram loop 4 M_m (θ_a − θ_y); contact_point_spring objective only for
// equal radii.
//
// Energy: the torques R* n × f_r, −R* n × f_r do work q_i·ω_i + q_j·ω_j = f_r·v_r^L on the
// pair. For v_r = v_r^L the spring ledger closes; for v_r^KB (sliding, unequal radii) the spring
// is driven by a velocity that is not the one its torque works against, and the battery
// measures the consequence.
//
// The contact-point reading (rollbench's decision, issue 9). The original catalogue
// (docs/laws.md §4.6, §8) put R* n × f_r on every variant; on v_r^CP that is not work-conjugate: for equal radii v_r^CP = 2 v_r^L, so
// the spring is charged twice as fast as its torque works and the law is M5 with k_r doubled
// and an energy ledger that cannot close (measured in the assemblies: residual 0.34–0.36 in
// every quick-sweep case). rollbench therefore applies the force f_r at the contact point of
// each body, the form whose power is exactly f_r·v_r^CP:
//   q_i = a_i n × f_r,  q_j = −a_j n × f_r
// (q_i·ω_i + q_j·ω_j = f_r·[(a_i ω_i − a_j ω_j) × n]). The ledger closes; the law stays
// objective only for equal radii, and for unequal radii q_i + q_j = (a_i − a_j) n × f_r ≠ 0
// (no angular-momentum balance of the pair, like M1 and M2). For equal radii (a = 2R*) it is
// M5 with the lever a in place of R*: the same maximum torque with μ_r/2 and the same angular
// stiffness with k_r/4. On a wall a_i = R*, a_j ω_j = 0: identical to M5.
#pragma once

#include "rollbench/laws/law.hpp"

namespace rollbench {

struct RollingSpringParams {
  double k_r = 4e4;      // rolling pseudo-force stiffness, N/m (angular stiffness k_r R*²)
  double gamma_r = 0.0;  // rolling dashpot, kg/s
  double mu_r_s = 0.1;   // static rolling friction coefficient, −
  double mu_r_d = 0.1;   // dynamic rolling friction coefficient, −
  static constexpr auto fields() {
    using P = RollingSpringParams;
    return std::array{positive("k_r", &P::k_r, "N/m", "rolling spring stiffness (angular: k_r R*^2)"),
                      nonneg("gamma_r", &P::gamma_r, "kg/s", "rolling dashpot coefficient"),
                      nonneg("mu_r_s", &P::mu_r_s, "-", "static rolling friction coefficient"),
                      nonneg("mu_r_d", &P::mu_r_d, "-", "dynamic rolling friction coefficient")};
  }
  void check(std::string_view law) const {
    if (mu_r_d > mu_r_s)
      throw ParameterError("law '" + std::string(law) + "': parameter 'mu_r_d' = " + format_number(mu_r_d) +
                           " is not allowed; allowed range [0, mu_r_s = " + format_number(mu_r_s) + "]");
  }
};

struct RollingSpringState {
  Vec3 xi;  // rolling spring, m
};

// Shared implementation; `Velocity` is one of the named rolling velocities of kinematics.hpp.
// `ContactPointLevers`: torques a_i n × f_r, −a_j n × f_r (work-conjugate to v_r^CP) instead of
// ±R* n × f_r (work-conjugate to v_r^L).
template <Vec3 (*Velocity)(const ContactKinematics&), bool ContactPointLevers = false>
struct RollingSpringOn {
  using Params = RollingSpringParams;
  using State = RollingSpringState;
  static constexpr auto velocity = Velocity;  // the rolling velocity this spring is driven by
  static constexpr LimitForce limit_force = LimitForce::limit;  // |f_r| ≤ μ_r F_lim
  // the velocity the torques work against: power q_i·ω_i + q_j·ω_j = f_r · conjugate_velocity
  static constexpr auto conjugate_velocity = ContactPointLevers ? &rolling_velocity_contact_point : &rolling_velocity_luding;
  // lever arm of f_r on body i: |q_i| = lever_i |f_r|
  static double lever_i(const ContactKinematics& k) { return ContactPointLevers ? k.a_i : k.R_star; }
  Params p;

  // i ↔ j: n → −n, ω_rel → −ω_rel, ṅ → −ṅ, and every one of the three rolling velocities is
  // unchanged (v_r^L = −R*(−n)×(−ω_rel); v_r^KB and v_r^CP likewise), so ξ_r is unchanged and
  // q = R*(−n)×f_r is the old torque on j.
  static State swapped(const State& s) { return s; }

  // Strength (traits.hpp): the slider's limit μ_r lever_i F_lim is t.M_m(), the angular stiffness
  // lever_i² k_r is t.k_r R*², the dashpot gives the rolling mode the damping ratio t.zeta. With
  // the levers ±R* (M4, M5) that is μ_r = t.mu_r, k_r = t.k_r; with the contact-point levers
  // (lever a_i = 2 R* at equal radii, a_i = R* on a wall) μ_r = t.mu_r R*/a_i, k_r = t.k_r (R*/a_i)².
  static Params with_strength(const StrengthTarget& t) {
    const double ratio = ContactPointLevers ? t.contact.R_star / t.contact.a_i : 1.0;
    const double lever = ContactPointLevers ? t.contact.a_i : t.contact.R_star;
    Params q;
    q.k_r = t.k_r * (ratio * ratio);
    q.mu_r_s = q.mu_r_d = t.mu_r * ratio;
    q.gamma_r = t.dashpot(q.k_r * lever * lever) / (lever * lever);
    return q;
  }
  // The loop of a spring–slider driven by v_r = κ v_r^L (κ: the motion's ratio of this
  // spring's velocity to Luding's, PairMotion): its elongation is ξ = κ R* θ_rel, it yields at
  // θ_y = θ_y0/κ with θ_y0 = μ_r F_lim/(k_r R*), and its work per cycle is the power of its
  // torques integrated: with q_i = R* n × f_r = −q_j the power is f_r·v_r^L, 4 μ_r R* F_lim
  // (θ_a − θ_y0/κ); with the contact-point levers q_i = a_i n × f_r, q_j = −a_j n × f_r it is
  // f_r·v_r^CP, κ times that. Closed form for μ_s = μ_d and no dashpot.
  LoopForm spring_loop_form(const PairPoint& pp, double kappa) const {
    LoopForm f;
    if (p.mu_r_s != p.mu_r_d || p.gamma_r != 0.0) return f;
    const double Rs = pp.R_star(), Fl = pp.F_lim;
    f.response = Response::elastic_plastic;
    f.theta_y0 = p.mu_r_s * Fl / (p.k_r * Rs);
    f.theta_y = f.theta_y0 / kappa;
    if constexpr (ContactPointLevers) {
      // limit μ_r a_i F_lim on i, conjugate torque κ μ_r R* F_lim; the spring ξ = κ R* θ_rel loads
      // the torque on i at a_i k_r κ R*
      f.M_conj = kappa * p.mu_r_d * Rs * Fl;
      f.M_i_cap = p.mu_r_d * pp.a_i() * Fl;
      f.k_i = pp.a_i() * p.k_r * kappa * Rs;
    } else {
      f.M_conj = f.M_i_cap = p.mu_r_d * Rs * Fl;
      f.k_i = kappa * p.k_r * Rs * Rs;
    }
    f.form = "4 " + std::string(ContactPointLevers ? "κ " : "") + "μ_r R* F_lim (θ_a − θ_y0/κ), κ = " + format_number(kappa);
    return f;
  }

  // dM_i/dθ_rel: k_r lever_i² (the contact-point spring's stiffest motion, i turning alone)
  double angular_stiffness(const ReferenceContact& c) const {
    const double lever = ContactPointLevers ? c.a_i : c.R_star;
    return p.k_r * lever * lever;
  }

  TorqueOutput evaluate(const ContactKinematics& k, const NormalOutput& fn, State& s) const {
    const Vec3 v_r = Velocity(k);
    s.xi = history_to_current_frame(s.xi, k);
    const SliderStep st =
        spring_dashpot_slider(s.xi, v_r, p.k_r, p.gamma_r, p.mu_r_s * fn.f_limit, p.mu_r_d * fn.f_limit, k.dt);
    TorqueOutput out;
    const Vec3 nf = cross(k.n, st.f);
    if constexpr (ContactPointLevers) {
      // q_i = a_i n × f_r, q_j = −a_j n × f_r; a wall (a_j = ∞) does not turn: no torque on it
      out.torque_i = k.a_i * nf;
      out.torque_j = select(std::isinf(k.a_j), Vec3{}, -k.a_j * nf);
    } else {
      // q_i = R* n × f_r, q_j = −q_i
      out.torque_i = k.R_star * nf;
      out.torque_j = -out.torque_i;
    }
    out.power_dissipated = st.power_dissipated;
    out.stored_energy = st.stored_energy;
    out.max_torque = p.mu_r_s * lever_i(k) * fn.f_limit;
    out.slipping = st.slipping;
    return out;
  }
};

struct LudingSpring : RollingSpringOn<&rolling_velocity_luding> {
  static constexpr LawInfo info{
      "luding_spring", LawKind::rolling, "Model 5: rolling spring–dashpot–slider on Luding's rolling velocity",
      "seed 000 Model 5 (reconstructed, docs/laws.md §4.1); Luding 2008 eq. 15; Wang et al. 2015; LAMMPS rolling sds",
      "v_r = −R* n × ω_rel; f_r = −k_r ξ_r − γ_r v_r, |f_r| ≤ μ_r F_lim; q_i = R* n × f_r", "xi_r: rolling spring, m",
      "objective, static state, parallelogram; ledger closes to O(Δt)"};
  static constexpr std::string_view label = "M5";
  // LAMMPS pair granular `rolling sds k_roll gamma_roll mu_roll` is this law on v_r^L with
  // k_r = k_roll, mu_r = mu_roll; LAMMPS takes R* from the radii and its limit from |F_n|
  // (total), rollbench R* from the lever arms a = R − δ/2 and the limit from F_lim (elastic).
  static constexpr std::array engine_counterparts{EngineCounterpart{"lammps", "rolling sds"}};
  static Params for_engine(const EngineRolling& e) { return {e.k_r, e.gamma_r, e.mu_r, e.mu_r}; }
  // the inverse (`rollbench export`): one mu_roll, so mu_r_d must equal mu_r_s
  static EngineRolling engine_inputs(const Params& q, EngineRolling e) {
    e.k_r = q.k_r;
    e.gamma_r = q.gamma_r;
    e.mu_r = q.mu_r_s;
    return e;
  }
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  LoopForm loop_form(const PairPoint& pp, const PairMotion&) const { return spring_loop_form(pp, 1.0); }
  LudingSpring() = default;
  explicit LudingSpring(const Params& params) { p = params; validate_params(info.name, p); }
};

struct KuhnBagiSpring : RollingSpringOn<&rolling_velocity_kuhn_bagi> {
  static constexpr LawInfo info{
      "kuhn_bagi_spring", LawKind::rolling, "Model 4: rolling spring–dashpot–slider on the Kuhn–Bagi rolling velocity",
      "seed 000 Model 4 (this project's reading, docs/laws.md §4.1); Bagi & Kuhn 2004 J. Appl. Mech. 71:493",
      "v_r = ½[a_i(ω_i×n − ṅ) − a_j(ω_j×n − ṅ)]; f_r = −k_r ξ_r − γ_r v_r, |f_r| ≤ μ_r F_lim; q_i = R* n × f_r",
      "xi_r: rolling spring, m",
      "**M4 = Kuhn–Bagi is this project's reading**; objective; **measured**: energy ledger "
      "defect ∫f_r·(v_r^KB − v_r^L)dt under sliding of unequal radii"};
  static constexpr std::string_view label = "M4";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::always, true, Response::elastic_plastic, Passivity::always};
  // v_r^KB = v_r^L + (a_j − a_i)/(2(a_i + a_j)) v_t: a sliding displacement u of the contact loads
  // the spring by (a_j − a_i)/(2(a_i + a_j)) u, |q_i| by k_r R* times that
  LoopForm loop_form(const PairPoint& pp, const PairMotion& m) const {
    LoopForm f = spring_loop_form(pp, m.kappa_kb);
    if (f.response) f.k_slip = p.k_r * pp.R_star() * (pp.a_j() - pp.a_i()) / (2.0 * (pp.a_i() + pp.a_j()));
    return f;
  }
  KuhnBagiSpring() = default;
  explicit KuhnBagiSpring(const Params& params) { p = params; validate_params(info.name, p); }
};

struct ContactPointSpring : RollingSpringOn<&rolling_velocity_contact_point, true> {
  static constexpr LawInfo info{
      "contact_point_spring", LawKind::rolling,
      "rolling spring–dashpot–slider on the contact-point velocity (other reading of Model 4)",
      "Holmes et al. 2016 (seed 002) eq. 7 velocity; Kratos model B; docs/laws.md §4.6",
      "v_r = (a_i ω_i − a_j ω_j) × n; f_r = −k_r ξ_r − γ_r v_r, |f_r| ≤ μ_r F_lim; q_i = a_i n × f_r, q_j = −a_j n × f_r",
      "xi_r: rolling spring, m",
      "**the other reading of M4**; objective only for equal radii (**measured**); ledger "
      "closes; for unequal radii q_i + q_j ≠ 0 (no angular-momentum balance, **measured** in a "
      "free 1:3 pair); equal radii: M5 with lever a = 2R* (matched by μ_r/2, k_r/4). the literal "
      "reading, R* n × f_r on v_r^CP, is M5 with k_r doubled and an open ledger (v_r^CP = 2 "
      "v_r^L)"};
  static constexpr std::string_view label = "";
  static constexpr std::array<EngineCounterpart, 0> engine_counterparts{};  // computes no engine's law
  static constexpr Expectation expected{Objectivity::equal_radii, true, Response::elastic_plastic, Passivity::always};
  LoopForm loop_form(const PairPoint& pp, const PairMotion& m) const { return spring_loop_form(pp, m.kappa_cp); }
  ContactPointSpring() = default;
  explicit ContactPointSpring(const Params& params) { p = params; validate_params(info.name, p); }
};

}  // namespace rollbench
