// rollbench — normal laws (Hertz–Mindlin force and restitution, linear restitution with the
// no-tension cut, Luding's branches and energy), the tangential slider, and the registry.
#include <cmath>
#include <cstdio>

#include "test_support.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::test {
namespace {

// Kinematics of a head-on normal contact (only the fields the normal laws read).
ContactKinematics normal_kin(double delta, double delta_dot, double R_i, double R_j, double m_eff, double dt) {
  ContactKinematics k;
  k.n = {0, 0, 1};
  k.delta = delta;
  k.delta_dot = delta_dot;
  k.R_i = R_i;
  k.R_j = R_j;
  k.a_i = R_i - 0.5 * delta;
  k.a_j = R_j - 0.5 * delta;
  k.R_star = detail::harmonic_product(k.a_i, k.a_j);
  k.m_eff = m_eff;
  k.dt = dt;
  return k;
}

// Head-on collision m_eff δ̈ = −F_n(δ, δ̇) from δ = 0, δ̇ = v_0, by RK4 with Δt = t_c/20000;
// returns the rebound ratio |δ̇_out|/v_0, taken when the force vanishes with δ̇ < 0 (no-tension
// cut: free flight from there) or δ returns to 0.
template <class N>
double restitution(const N& law, double v0, double R, double m_eff, double t_scale) {
  const double dt = t_scale / 20000.0;
  auto acc = [&](double d, double dd) {
    typename N::State s{};
    return -law.evaluate(normal_kin(d, dd, R, R, m_eff, dt), s).f / m_eff;
  };
  double d = 0.0, dd = v0;
  for (int step = 0; step < 10000000; ++step) {
    const double k1x = dd, k1v = acc(d, dd);
    const double k2x = dd + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1x, dd + 0.5 * dt * k1v);
    const double k3x = dd + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2x, dd + 0.5 * dt * k2v);
    const double k4x = dd + dt * k3v, k4v = acc(d + dt * k3x, dd + dt * k3v);
    d += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    dd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d <= 0.0 || (dd < 0.0 && acc(d, dd) == 0.0)) return -dd / v0;
  }
  return std::nan("");
}

TEST(HertzMindlin, ForceStiffnessAndEnergyClosedForm) {
  const HertzMindlin law{{7e7, 0.3, 0.9}};
  const double Es = 7e7 / (2 * (1 - 0.09)), Gs = 7e7 / (4 * (2 - 0.3) * 1.3);
  for (const double delta : {1e-9, 1e-7, 1e-5}) {
    // radii 1 mm and 3 mm: Hertz R = 0.75 mm (undeformed radii)
    auto k = normal_kin(delta, 0.0, 1e-3, 3e-3, 1e-5, 1e-6);
    HertzMindlin::State s{};
    const NormalOutput out = law.evaluate(k, s);
    const double R = 0.75e-3;
    const double f = 4.0 / 3.0 * Es * std::sqrt(R * delta) * delta;
    EXPECT_NEAR(out.f, f, 1e-12 * f) << "Hertz force at δ = " << delta;
    EXPECT_NEAR(out.k_n, 2 * Es * std::sqrt(R * delta), 1e-12 * out.k_n);
    EXPECT_NEAR(out.k_t, 8 * Gs * std::sqrt(R * delta), 1e-12 * out.k_t);
    EXPECT_NEAR(out.stored_energy, 8.0 / 15.0 * Es * std::sqrt(R) * std::pow(delta, 2.5), 1e-12 * out.stored_energy);
  }
  // a wall: R = R_i
  HertzMindlin::State s{};
  const NormalOutput w = law.evaluate(normal_kin(1e-6, 0.0, 1e-3, kInf, 1e-5, 1e-6), s);
  EXPECT_NEAR(w.f, 4.0 / 3.0 * Es * std::sqrt(1e-3 * 1e-6) * 1e-6, 1e-12 * w.f);
  // no overlap, no NaN
  const NormalOutput z = law.evaluate(normal_kin(0.0, -1.0, 1e-3, 1e-3, 1e-5, 1e-6), s);
  EXPECT_EQ(z.f, 0.0);
  EXPECT_EQ(z.k_t, 0.0);
}

// Tsuji/Antypov damping: the restitution coefficient depends on β only, not on the impact
// velocity (the Hertz ODE scales v_0 out exactly); RK4 at t_c/20000 is accurate to ~1e-10, so
// two velocities a decade apart agree to 1e-8. The value is not exactly the requested e: the
// no-tension cut ends the contact early (for the linear law the closed form below shows the
// same excess); measured and printed; for e = 0.9 it is within 1 %.
TEST(HertzMindlin, RestitutionIsVelocityIndependent) {
  const double R = 1e-3, m_eff = 0.5 * 2500 * 4.0 / 3.0 * kPi * R * R * R;
  for (const double e : {0.9, 0.5, 0.2}) {
    const HertzMindlin law{{7e7, 0.3, e}};
    const double Es = law.E_star();
    auto t_c = [&](double v0) { return 3.21 * std::pow(m_eff * m_eff / (0.5 * R * Es * Es * v0), 0.2); };
    const double e_slow = restitution(law, 0.1, R, m_eff, t_c(0.1));
    const double e_fast = restitution(law, 1.0, R, m_eff, t_c(1.0));
    std::printf("[hertz restitution] requested e = %.2f: measured %.6f (v0 = 0.1 m/s), %.6f (v0 = 1 m/s)\n", e,
                e_slow, e_fast);
    EXPECT_NEAR(e_slow, e_fast, 1e-8);
    if (e == 0.9) {
      EXPECT_NEAR(e_slow, e, 0.01) << "measured " << e_slow << ", requested " << e;
    }
  }
  const HertzMindlin elastic{{7e7, 0.3, 1.0}};
  EXPECT_NEAR(restitution(elastic, 1.0, R, m_eff, 1e-5), 1.0, 1e-8);
}

// Linear spring–dashpot: closed-form rebound with the no-tension cut. δ(t) = (v_0/ω_d) e^(−s t)
// sin ω_d t, s = γ_n/(2 m); F_n = 0 first at tan(ω_d t*) = −2 s ω_d/(ω_0² − 2 s²), rebound
// |δ̇(t*)|/v_0 = e^(−s t*) |cos ω_d t* − (s/ω_d) sin ω_d t*| (slightly above e, which assumes
// separation at δ = 0).
TEST(LinearSpringDashpot, ReboundMatchesClosedFormWithNoTensionCut) {
  const double m = 1e-5;
  for (const double e : {0.9, 0.5, 0.2}) {
    const LinearSpringDashpot law{{1e5, e}};
    const double w0 = std::sqrt(1e5 / m), s = law.damping(m) / (2 * m), wd = std::sqrt(w0 * w0 - s * s);
    // the root in (π/2, π): sin ω_d t* ∝ 2 s ω_d > 0, cos ω_d t* ∝ −(ω_0² − 2 s²)
    const double ts = std::atan2(2 * s * wd, -(w0 * w0 - 2 * s * s)) / wd;
    const double ref = std::exp(-s * ts) * std::abs(std::cos(wd * ts) - s / wd * std::sin(wd * ts));
    const double got = restitution(law, 1.0, 1e-3, m, kPi / wd);
    EXPECT_NEAR(got, ref, 1e-6) << "requested e " << e << ": reference " << ref << ", got " << got;
    EXPECT_GE(ref, e);
  }
}

// Luding (2008) branches, k_1 = 1e5, k_p = 5e5, k_c = 2e4 N/m, φ_f = 0.05, R_i = R_j = 1 mm:
// δ_max^p = (k_p/(k_p − k_1)) φ_f 2 R_i R_j/(R_i + R_j) = 6.25e-5 m.
TEST(LudingAdhesive, LoadingUnloadingAdhesiveAndPlasticLimit) {
  const LudingAdhesive law{{1e5, 5e5, 2e4, 0.05, 0.0}};
  LudingAdhesive::State s{};
  auto F = [&](double d, double dd) { return law.evaluate(normal_kin(d, dd, 1e-3, 1e-3, 1e-5, 1e-6), s); };
  // virgin loading k_1 δ
  for (const double d : {1e-5, 2e-5, 3e-5}) EXPECT_NEAR(F(d, 1.0).f, 1e5 * d, 1e-9) << "k_1 branch at " << d;
  EXPECT_DOUBLE_EQ(s.delta_max, 3e-5);
  // unloading along k_2 = k_1 + (k_p − k_1) δ_max/δ_max^p, δ_0 = (1 − k_1/k_2) δ_max
  const double k2 = 1e5 + 4e5 * (3e-5 / 6.25e-5), d0 = (1 - 1e5 / k2) * 3e-5;
  EXPECT_NEAR(F(2.5e-5, -1.0).f, k2 * (2.5e-5 - d0), 1e-9);
  EXPECT_NEAR(F(d0, -1.0).f, 0.0, 1e-9);
  // adhesive branch −k_c δ below δ_c = k_2 δ_0/(k_2 + k_c); F_lim = F_el + k_c δ = 0 there
  const NormalOutput adh = F(1e-5, -1.0);
  EXPECT_NEAR(adh.f, -2e4 * 1e-5, 1e-12);
  EXPECT_NEAR(adh.f_limit, 0.0, 1e-12);
  // reloading below δ_max is elastic along k_2
  EXPECT_NEAR(F(2.5e-5, 1.0).f, k2 * (2.5e-5 - d0), 1e-9);
  EXPECT_DOUBLE_EQ(s.delta_max, 3e-5);
  // beyond δ_max^p: elastic along k_p (δ − δ_0^p), δ_0^p = (1 − k_1/k_p) δ_max^p
  F(7e-5, 1.0);
  EXPECT_NEAR(F(8e-5, 1.0).f, 5e5 * (8e-5 - 0.8 * 6.25e-5), 1e-9);
  EXPECT_NEAR(F(7e-5, -1.0).f, 5e5 * (7e-5 - 0.8 * 6.25e-5), 1e-9);
}

// Energy over a cycle (load to 3e-5, unload into the adhesive branch, reload past δ_max to
// 5e-5, unload to contact loss): work ∫F_el dδ by the trapezoidal rule on 2e5 steps equals
// ΔU + Σ P Δt. The trapezoid is exact on each linear branch; the error is O(dδ²) at the few
// kinks: 1e-9 of the work.
TEST(LudingAdhesive, EnergyLedgerAndPassivityOverACycle) {
  const LudingAdhesive law{{1e5, 5e5, 2e4, 0.05, 0.0}};
  LudingAdhesive::State s{};
  const double path[] = {0.0, 3e-5, 0.5e-5, 5e-5, 0.0};
  const int per_leg = 50000;
  const double dt = 1e-6;
  double work = 0, diss = 0, f_prev = 0, d_prev = 0, work_abs = 0;
  double U = 0;
  for (int leg = 0; leg < 4; ++leg) {
    for (int q = 1; q <= per_leg; ++q) {
      const double d = path[leg] + (path[leg + 1] - path[leg]) * q / per_leg;
      const NormalOutput out = law.evaluate(normal_kin(d, (d - d_prev) / dt, 1e-3, 1e-3, 1e-5, dt), s);
      ASSERT_GE(out.power_dissipated, 0.0) << "at δ = " << d;
      work += 0.5 * (out.f_elastic + f_prev) * (d - d_prev);
      work_abs += std::abs(0.5 * (out.f_elastic + f_prev) * (d - d_prev));
      diss += out.power_dissipated * dt;
      f_prev = out.f_elastic;
      d_prev = d;
      U = out.stored_energy;
    }
  }
  std::printf("[luding ledger] work %.6e J, stored %.3e J, dissipated %.6e J\n", work, U, diss);
  EXPECT_NEAR(U, 0.0, 1e-18);
  EXPECT_NEAR(work, U + diss, 1e-9 * work_abs) << "work " << work << " vs ΔU + D " << U + diss;
  EXPECT_GT(diss, 0.0);
}

// ---- tangential slider ---------------------------------------------------------------------
TEST(TangentialSlider, StickSlipResetAndProjection) {
  const TangentialSpringDashpotSlider law{{4e4, 0.0, 0.5, 0.4, 0}};
  ContactKinematics k;
  k.n = {0, 0, 1};
  k.v_t = {1e-2, 0, 0};
  k.dt = 1e-5;
  NormalOutput fn;
  fn.f_limit = 1.0;
  TangentialSpringDashpotSlider::State s{};
  // stick: f = −k_t ξ, ξ = v_t t
  for (int q = 1; q <= 100; ++q) {
    const auto out = law.evaluate(k, fn, s);
    EXPECT_NEAR(out.f.x, -4e4 * 1e-7 * q, 1e-15);
    EXPECT_FALSE(out.slipping);
  }
  // slip at |f| > μ_s F_lim = 0.5 N (ξ > 1.25e-5 m), then f = μ_d F_lim = 0.4 N, ξ = −f/k_t
  TangentialOutput out;
  for (int q = 0; q < 200 && !out.slipping; ++q) out = law.evaluate(k, fn, s);
  ASSERT_TRUE(out.slipping);
  EXPECT_NEAR(norm(out.f), 0.4, 1e-12);
  EXPECT_NEAR(s.xi.x, 0.4 / 4e4, 1e-15);
  // projection into a new tangent plane keeps the length
  k.n = unit_or_zero(Vec3{0, 1, 1});
  k.v_t = {};
  const double L0 = norm(s.xi);
  law.evaluate(k, fn, s);
  EXPECT_NEAR(dot(s.xi, k.n), 0.0, 1e-18);
  EXPECT_NEAR(norm(s.xi), L0, 1e-15);
}

// FINDING (docs/laws.md §2.4 reset rule, measured): when the dashpot alone exceeds the Coulomb limit,
// γ|v| > μ F_lim, the reset ξ = −(f + γ v)/k loads the spring AGAINST the motion: here
// (k = 4e4 N/m, γ = 1 kg/s, v = 10 m/s, μ F_lim = 0.5 N, Δt = 1e-6 s, ξ_0 = 0) ξ jumps to
// −(−0.5 + 10)/k = −2.375e-4 m, storing ½ k ξ² = 1.128e-3 J while the force does 5e-6 J of work:
// the step's dissipated power (law.hpp's trapezoidal booking, ξ_old = 0, ξ_trial = vΔt) is
// γ v² + ½k(ξ_old + ξ)·(ξ_trial − ξ)/Δt = 100 − 1176 W < 0. Not passive
// in that regime (tangential, and every rolling/torsion slider with a dashpot); with γ = 0 it
// cannot happen (the reset then only shortens the spring).
TEST(TangentialSlider, FindingDashpotBeyondLimitChargesTheSpring) {
  const TangentialSpringDashpotSlider law{{4e4, 1.0, 0.5, 0.5, 0}};
  ContactKinematics k;
  k.n = {0, 0, 1};
  k.v_t = {10, 0, 0};
  k.dt = 1e-6;
  NormalOutput fn;
  fn.f_limit = 1.0;
  TangentialSpringDashpotSlider::State s{};
  const auto out = law.evaluate(k, fn, s);
  ASSERT_TRUE(out.slipping);
  const double xi = -(-0.5 + 10.0) / 4e4;
  EXPECT_NEAR(s.xi.x, xi, 1e-15);
  const double expected_power = 1.0 * 100.0 + 0.5 * 4e4 * (0.0 + xi) * (1e-5 - xi) / 1e-6;
  EXPECT_NEAR(out.power_dissipated, expected_power, 1e-9 * std::abs(expected_power));
  EXPECT_LT(out.power_dissipated, 0.0) << "measured: negative dissipation (energy created)";
  std::printf("[slider finding] dashpot beyond the limit: dissipated power %.4g W, stored %.4g J after one step\n",
              out.power_dissipated, out.stored_energy);
}

// k_t from the normal law (Mindlin) vanishes at δ = 0: the slider must stay finite.
TEST(TangentialSlider, ZeroMindlinStiffnessDoesNotDivideByZero) {
  const TangentialSpringDashpotSlider law{{4e4, 1e-3, 0.5, 0.5, 1}};
  const HertzMindlin hertz{};
  ContactKinematics k;
  k.n = {0, 0, 1};
  k.v_t = {0.1, 0, 0};
  k.R_i = k.R_j = 1e-3;
  k.m_eff = 1e-5;
  k.dt = 1e-5;
  HertzMindlin::State hs{};
  const NormalOutput fn = hertz.evaluate(k, hs);  // δ = 0
  ASSERT_EQ(fn.k_t, 0.0);
  TangentialSpringDashpotSlider::State s{{1e-6, 0, 0}};
  const auto out = law.evaluate(k, fn, s);
  EXPECT_TRUE(is_finite(out.f) && is_finite(s.xi) && std::isfinite(out.power_dissipated));
  EXPECT_EQ(norm(out.f), 0.0);  // F_lim = 0: no force
}

// The slider's energy bookkeeping (law.hpp): in a sticking step, with end-of-step forces the
// work exceeds ΔU + P Δt by exactly ½ k |Δξ|² (the O(Δt) term the ledger tests converge
// against); with the trapezoidal work it closes exactly. Checked on the rolling spring M5
// against the work its torque does, to 1e-12 relative.
TEST(RollingSpringLedger, StickStepDiscretisationTermIsHalfKDeltaXiSquared) {
  const LudingSpring law{{4e4, 1e-3, 0.1, 0.1}};
  std::mt19937_64 rng(5);
  for (int c = 0; c < 200; ++c) {
    Pair p = random_pair(rng, family_of(c), 0.0);
    p.i.w = 1e-3 * p.i.w;  // slow: stays below the limit
    const double dt = 1e-6;
    LinearSpringDashpot::State ls{};
    const auto k = p.kinematics(dt);
    NormalOutput fn = LinearSpringDashpot{}.evaluate(k, ls);
    fn.f_limit = 1e6;  // keep it sticking
    LudingSpring::State s{};
    s.xi = 1e-9 * any_tangent(k.n);
    const double U0 = 0.5 * 4e4 * norm2(s.xi);
    // the step's increment Δξ is measured in the current contact frame (the history is first
    // carried into it, which keeps its length and so its energy)
    const Vec3 xi0 = history_to_current_frame(s.xi, k);
    const TorqueOutput out = law.evaluate(k, fn, s);
    ASSERT_FALSE(out.slipping);
    const double W = -(dot(out.torque_i, k.w_i) + dot(out.torque_j, k.w_j)) * dt;
    const double term = 0.5 * 4e4 * norm2(s.xi - xi0);
    const double resid = W - (out.stored_energy - U0) - out.power_dissipated * dt;
    EXPECT_NEAR(resid, term, 1e-9 * (std::abs(W) + term) + 1e-30) << "W " << W << ", term " << term;
  }
}

// ---- registry -------------------------------------------------------------------------------
TEST(Registry, EveryRequiredLawIsRegistered) {
  const char* rolling[] = {"none", "spin_torque_total_force", "spin_torque_elastic_force", "relative_constant_torque",
                           "kuhn_bagi_spring", "luding_spring", "contact_point_spring", "constant_directional_torque",
                           "viscous_torque", "capped_viscous_torque", "epsd", "iwashita_oda"};
  const char* twisting[] = {"none", "luding_torsion", "marshall_twist", "constant_twist_torque"};
  for (const char* n : rolling) EXPECT_TRUE(RollingLaws::contains(n)) << n;
  for (const char* n : twisting) EXPECT_TRUE(TwistingLaws::contains(n)) << n;
  for (const char* n : {"linear_spring_dashpot", "hertz_mindlin", "luding_adhesive"})
    EXPECT_TRUE(NormalLaws::contains(n)) << n;
  EXPECT_GE(RollingLaws::names().size() + TwistingLaws::names().size(), 15u);
}

TEST(Registry, UnknownNamesListTheValidOnes) {
  try {
    RollingLaws::make("luding");
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown rolling law 'luding'; valid: " + RollingLaws::names_joined());
    EXPECT_NE(std::string(e.what()).find("kuhn_bagi_spring"), std::string::npos);
  }
  try {
    RollingLaws::make("epsd", {{"mu", 0.2}});
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "rolling law 'epsd': unknown parameter 'mu'; valid: mu_r, c, eta_r, f, use_elastic_force");
  }
  const auto law = RollingLaws::make("epsd", {{"mu_r", 0.2}, {"c", 3.0}});
  EXPECT_EQ(std::get<Epsd>(law).p.c, 3.0);
}

TEST(Registry, CrossFieldChecksNameBothFields) {
  try {
    LudingSpring{{4e4, 0.0, 0.1, 0.2}};
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "law 'luding_spring': parameter 'mu_r_d' = 0.2 is not allowed; allowed range [0, mu_r_s = 0.1]");
  }
  try {
    LudingAdhesive{{1e5, 5e4, 0.0, 0.05, 0.0}};
    ADD_FAILURE() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "law 'luding_adhesive': parameter 'k_p' = 50000 is not allowed; allowed range [k_1 = 100000, inf) (N/m)");
  }
}

}  // namespace
}  // namespace rollbench::test
