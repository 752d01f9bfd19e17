// rollbench — ctest label `verification`: what physics fixes in the single-contact battery
// (docs/battery.md §D), each a named test with the tolerance of its error model. Every check
// prints reference and error on failure. Verdicts that the physics does not fix are not
// asserted here; where a law measurably violates a requirement (a finding), the test asserts
// that the battery reports the measurement as `fail`, never the other way round.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "internal.hpp"
#include "rollbench/singlecontact/ball_on_plane.hpp"
#include "rollbench/singlecontact/reference_ode.hpp"
#include "rollbench/verification/battery.hpp"
#include "test_support.hpp"
#include "rollbench/util/constants.hpp"

using namespace rollbench;
using namespace rollbench::verification;
using namespace rollbench::singlecontact;
using namespace rollbench::verification::testing;


// A1: a pair in rigid rotation (equal and 1:3 spheres and disks, axis ⊥ n and along n, one full
// turn of 4000 steps) gets no torque from an objective law. Error model: round-off of the
// kinematics (|ω_rel| = 0 exactly, Kuhn–Bagi's ω×n − ṅ cancels to ~1e-16): tolerance 1e-12 of M_max.
TEST(Objectivity, SpringLawsAndEpsdAndIwashitaOdaAreObjectiveToRoundOff) {
  const auto rs = battery({"luding_spring", "kuhn_bagi_spring", "epsd", "iwashita_oda"}, {"objectivity"});
  for (const std::string law : {"luding_spring", "kuhn_bagi_spring", "epsd", "iwashita_oda"}) {
    const auto& r = find(rs, law, "objectivity", "max |torque|/M_max, unloaded");
    EXPECT_LE(r.value, 1e-12) << describe(r);
    // the preloaded spring keeps its length and stays in the tangent plane exactly (rescale, projection)
    const auto& m = find(rs, law, "objectivity", "preloaded spring: max | |q|");
    EXPECT_LE(m.value, 1e-12) << describe(m);
    const auto& p = find(rs, law, "objectivity", "preloaded spring: max tangent-plane");
    EXPECT_LE(p.value, 1e-12) << describe(p);
  }
}

// A1 with the spring preloaded to half its limit, then turned rigidly (one full turn) about n
// and about an axis ⊥ n: the stored history must turn with the pair. Projection onto the tangent
// plane alone (docs/laws.md §5.3, step 1) cannot do this about n — before history_to_current_frame
// turned the history by the frame spin ½(ω_i + ω_j)·n Δt the battery measured a turn error of
// 1.01 M_max, 202× its bound. Error model: the frame update is first order, so over a turn the
// error is bounded by 2π Ω Δt |q0| (the figure is error/bound, must be ≤ 1).
TEST(Objectivity, PreloadedHistoryTurnsWithThePairAboutEveryAxis) {
  const std::vector<std::string> laws{"luding_spring", "kuhn_bagi_spring", "epsd", "iwashita_oda"};
  const auto rs = battery(laws, {"objectivity"});
  for (const auto& law : laws) {
    const auto& t = find(rs, law, "objectivity", "preloaded spring: turn error");
    EXPECT_LE(t.value, 1.0) << describe(t);
    EXPECT_EQ(t.verdict, "pass") << describe(t);
    EXPECT_EQ(cell(rs, law, "objectivity"), "pass") << law;
  }
}

// A1 for M1 and M2: each particle is braked on its own spin, so a pair in rigid rotation Ω gets
// q_i = −μ_r R_i |F_n| Ω̂ (M1) and −μ'_r |F_n^el| Ω̂ (M2): measurably not objective, and the
// torque equals that closed form to round-off (1e-12 relative).
TEST(Objectivity, Models1And2BrakeRigidRotationByTheirClosedForm) {
  const auto rs = battery({"spin_torque_total_force", "spin_torque_elastic_force"}, {"objectivity"});
  // worst case over the battery's pairs: the 1:3 pair, where j is braked by μ_r R_j |F_n| (M1: 3 M_max,
  // M_max being i's μ_r R_i |F_n|) or μ'_r |F_n^el| (M2: 1 M_max); round-off over 4000 steps: 1e-9
  const std::map<std::string, double> worst{{"spin_torque_total_force", 3.0}, {"spin_torque_elastic_force", 1.0}};
  for (const auto& [law, w] : worst) {
    const auto& r = find(rs, law, "objectivity", "max |torque|/M_max, unloaded");
    EXPECT_EQ(r.verdict, "fail") << describe(r);
    EXPECT_NEAR(r.value, w, 1e-9) << describe(r);
  }
  // closed form, directly: equal spheres, n = e_x, rigid rotation Ω = 0.7 e_z
  const double R = ref().R, delta = ref().delta0(), Om = 0.7;
  Body j = make_sphere({0, 0, 0}, R, ref().rho), i = make_sphere({2 * R - delta, 0, 0}, R, ref().rho);
  i.w = j.w = Vec3{0, 0, Om};
  i.v = cross(i.w, i.x);
  const auto k = make_kinematics(sphere_sphere_geometry(i, j), i, j, 1e-4);
  LinearSpringDashpot::State ns;
  const auto fn = make_normal(ContactChoice{}).evaluate(k, ns);
  SpinTorqueTotalForce::Params p1;
  p1.mu_r = 0.1;
  SpinTorqueTotalForce::State s1;
  const auto q1 = SpinTorqueTotalForce(p1).evaluate(k, fn, s1);
  const double ref1 = 0.1 * R * fn.f;
  EXPECT_NEAR(q1.torque_i.z, -ref1, 1e-12 * ref1) << "M1 closed form −μ_r R_i |F_n| = " << -ref1;
  EXPECT_NEAR(q1.torque_j.z, -ref1, 1e-12 * ref1);
  SpinTorqueElasticForce::Params p2;
  p2.mu_r_len = 1e-3;
  SpinTorqueElasticForce::State s2;
  const auto q2 = SpinTorqueElasticForce(p2).evaluate(k, fn, s2);
  const double ref2 = 1e-3 * fn.f_elastic;
  EXPECT_NEAR(q2.torque_i.z, -ref2, 1e-12 * ref2) << "M2 closed form −μ'_r |F_n^el| = " << -ref2;
}

// A4 worked example (docs/battery.md §0): R = 0.01 m, m = 1.047e-2 kg, k_n = 1e4 N/m, μ_r = 0.1,
// wall, EPSD c = 2.25: k_r = 2.25e-2 N·m/rad, M_m = 1.027e-4 N·m, θ_y = 4.566e-3 rad,
// W = 7.505e-6 J per cycle at θ_a = 5 θ_y. The worked example takes R* = R; the law uses the
// lever arm R* = a = R − δ (docs/laws.md §1, δ/R = 1.03e-3), so k_r ∝ R*² and M_m ∝ R* differ from the
// quoted figures by (1 − δ/R)² and (1 − δ/R): after that correction the probe must give them to the
// 4 digits quoted (5e-4 relative). W = 16 M_m²/k_r does not depend on R*: within 0.5 % (corner
// resolution Δθ = θ_a/2000 and the 4-digit rounding of the quoted value).
TEST(Hysteresis, EpsdWorkedExample) {
  const auto cases = build_cases({"epsd"});
  const Probe pr = probe_law(cases.at(0));
  const double c = 1.0 - ref().delta0() / ref().R;
  EXPECT_NEAR(pr.k_ang, 2.25e-2 * c * c, 5e-4 * 2.25e-2) << "k_r, reference 2.25e-2 (1 − δ/R)²";
  EXPECT_NEAR(pr.M_max, 1.027e-4 * c, 5e-4 * 1.027e-4) << "M_m, reference 1.027e-4 (1 − δ/R)";
  EXPECT_NEAR(pr.theta_y, 4.566e-3 / c, 5e-4 * 4.566e-3) << "θ_y, reference 4.566e-3/(1 − δ/R)";
  const auto rs = battery({"epsd"}, {"hysteresis"});
  const auto& r = find(rs, "epsd", "hysteresis", "loop area (triangle");
  EXPECT_NEAR(r.value, 7.505e-6, 5e-3 * 7.505e-6) << describe(r);
  EXPECT_LE(r.error, 5e-3) << describe(r);
}

// A4: EPSD and the spring–slider laws trace the parallelogram 4 M_m (θ_a − θ_y) within 0.5 %,
// triangle and sinusoid, with no ratcheting after 10 cycles (1e-6 of M_max).
TEST(Hysteresis, SpringSliderLoopAreasMatchParallelogram) {
  const std::vector<std::string> laws{"epsd", "luding_spring", "kuhn_bagi_spring", "contact_point_spring", "iwashita_oda"};
  const auto rs = battery(laws, {"hysteresis"});
  for (const auto& law : laws) {
    for (const std::string shape : {"triangle", "sinusoid"}) {
      const auto& r = find(rs, law, "hysteresis", "loop area (" + shape);
      EXPECT_NE(r.figure.find("4 M_m (θ_a − θ_y)"), std::string::npos) << describe(r);
      EXPECT_LE(r.error, 5e-3) << describe(r);
      const auto& d = find(rs, law, "hysteresis", "ratcheting: max |M_cycle10 - M_cycle2|/M_max (" + shape);
      EXPECT_LE(d.value, 1e-6) << describe(d);
    }
  }
}

// A3 kinematic: with dashpots off the spring–slider M(θ) curves are identical across rates
// 1–100× (the same θ increments at every rate; round-off 1e-9 of M_max).
TEST(RateIndependence, SpringSliderCurvesIdenticalAcrossRates) {
  const std::vector<std::string> laws{"luding_spring", "kuhn_bagi_spring", "contact_point_spring", "epsd", "iwashita_oda"};
  const auto rs = battery(laws, {"rate_kinematic"});
  for (const auto& law : laws)
    for (const auto& r : rs) {
      if (r.law == law && r.protocol == "rate_kinematic") {
        EXPECT_LE(r.value, 1e-9) << describe(r);
      }
    }
  // and a viscous law is measurably rate dependent (its torque scales with the rate)
  const auto rv = battery({"viscous_torque"}, {"rate_kinematic"});
  EXPECT_GT(find(rv, "viscous_torque", "rate_kinematic", "max |M").value, 1.0);
}

// B: constant resisting torque μ_r R m g on a rolling sphere: stop time 7 v0/(5 μ_r g) within 1 %
// at Δt ≤ t_c/50. Error model: soft-contact lever arm a = R − δ (δ/R = 1e-3, 0.2 %), tangential
// compliance, stop detection to Δt (1e-4).
TEST(BallOnPlane, ConstantTorqueStopTimeWithinOnePercent) {
  const double t_ref = 7 * ref().v0 / (5 * ref().mu_r * ref().g);
  for (const std::string law : {"constant_directional_torque", "relative_constant_torque", "spin_torque_total_force"}) {
    const auto cases = build_cases({law});
    for (double div : {50.0, 100.0}) {
      BallConfig c;
      c.v0 = ref().v0;
      c.delta0 = make_sphere({}, ref().R, ref().rho).m * ref().g / ref().k_n;
      c.dt = ref().t_contact() / div;
      c.t_end = 2 * t_ref;
      c.stop_at_rest = true;
      BallResult b;
      visit_case(cases.at(0), ContactChoice{}, false, [&](const auto& model) { b = run_ball(model, c); });
      ASSERT_TRUE(b.stopped) << law;
      EXPECT_NEAR(b.t_stop, t_ref, 1e-2 * t_ref) << law << " Δt = t_c/" << div << ": reference " << t_ref << ", error "
                                                << (b.t_stop - t_ref) / t_ref;
    }
  }
}

// Sign laws (M1–M3, Ai model A) on a ball started in pure rolling: it stops at t_ref and then
// chatters about rest (its spin flips with the torque). The driver's energy is exact up to the
// scheme's own error (symplectic Euler: the torque's work is the mean of the torques at the two
// ends of a rotation increment, law.hpp), so the ledger must close once the booking is the work
// of the kicks; the earlier booking M|ω|Δt counted every flip as dissipated. Measured figures
// (Δt = t_c/50, 1.5 t_ref of chatter after the stop) are printed; the tolerances:
// - over the chatter window the energy stays at the chatter's scale: the rolling dissipation
//   booked there is at most 10 × ½ I ω_c² with ω_c = M Δt/I (one kick's spin);
// - the whole run's ledger closes to 1e-4 of the initial kinetic energy (the normal oscillation's
//   first-order dashpot and slider terms, two_particle.hpp);
// - a chattering contact is not "at its limit": its torque reverses, so the fraction of chatter
//   steps counted mobilised is below 0.1 (it was 1 when "mobilised" meant |ω| > 0).
TEST(BallOnPlane, SignLawsBookTheWorkOfTheKicksNotTheChatter) {
  const double t_ref = 7 * ref().v0 / (5 * ref().mu_r * ref().g);
  for (const std::string law :
       {"constant_directional_torque", "relative_constant_torque", "spin_torque_total_force", "spin_torque_elastic_force"}) {
    const auto cases = build_cases({law});
    BallConfig c;
    c.v0 = ref().v0;
    c.delta0 = make_sphere({}, ref().R, ref().rho).m * ref().g / ref().k_n;
    c.dt = ref().t_contact() / 50;
    BallResult stop, end;
    c.t_end = 1.5 * t_ref;
    visit_case(cases.at(0), ContactChoice{}, false, [&](const auto& model) { stop = run_ball(model, c); });
    c.t_end = 3.0 * t_ref;
    c.record_every = 1;
    visit_case(cases.at(0), ContactChoice{}, false, [&](const auto& model) { end = run_ball(model, c); });
    ASSERT_TRUE(stop.stopped) << law;
    const double M = std::abs(stop.last.max_roll);
    const double w_c = M * c.dt / end.inertia;
    const double e_chatter = 0.5 * end.inertia * w_c * w_c;
    const double chatter_diss = end.ledger.dissipated.rolling - stop.ledger.dissipated.rolling;
    // the chatter, and what M|ω|Δt would have booked for it
    long n_window = 0, n_mobilised = 0, n_flips = 0;
    double naive = 0.0, prev_q = 0.0;
    for (const auto& s : end.trace)
      if (s.t > 1.5 * t_ref) {
        ++n_window;
        n_mobilised += s.rolling_slipping ? 1 : 0;
        n_flips += s.roll_torque * prev_q < 0.0 ? 1 : 0;
        prev_q = s.roll_torque;
        naive += std::abs(s.roll_torque * s.spin) * c.dt;
      }
    const double mobilised = double(n_window > 0 ? n_mobilised : 1) / double(std::max(n_window, 1L));
    const double imbalance = end.ledger.imbalance() / end.ledger.kinetic0;
    std::printf("[sign-law booking] %s: chatter-window rolling dissipation %.3e J (chatter scale %.3e J), "
                "run ledger imbalance %.2e of KE0, mobilised fraction in chatter %.4f; %ld torque reversals in %ld "
                "steps, M|w|dt over them %.3e J\n",
                law.c_str(), chatter_diss, e_chatter, imbalance, mobilised, n_flips, n_window, naive);
    EXPECT_GT(n_flips, n_window / 4) << law << ": the ball must chatter for this test to mean anything";
    EXPECT_LE(std::abs(chatter_diss), 10 * e_chatter) << law;
    EXPECT_LE(std::abs(imbalance), 1e-4) << law;
    EXPECT_LT(mobilised, 0.1) << law;
  }
}

// B worked example: R = 0.01 m, ρ = 2500 kg/m³, μ = 0.5, μ_r = 0.1, v0 = 1 m/s: launched sliding,
// t1 = 0.06796 s, v1 = 0.66667 m/s, x1 = 0.05663 m, stop at 1.01937 s after 0.37377 m; started in
// pure rolling, stop at 1.42712 s after 0.71356 m. Reproduced by the constant-torque law within
// 0.5 % (the soft-contact model error above; Δt = t_c/50).
TEST(BallOnPlane, WorkedExampleReproduced) {
  const auto rs = battery({"constant_directional_torque"}, {"ball_slide_roll", "ball_stop"});
  const std::map<std::string, double> expect{{"stop time, sliding start", 1.01937},
                                             {"stop distance, sliding start", 0.37377},
                                             {"end of sliding t1", 0.06796},
                                             {"velocity at end of sliding v1", 0.66667},
                                             {"distance at end of sliding x1", 0.05663}};
  for (const auto& [fig, val] : expect) {
    const auto& r = find(rs, "constant_directional_torque", "ball_slide_roll", fig);
    EXPECT_NEAR(r.reference, val, 1e-4 * val) << "closed form " << describe(r);
    EXPECT_NEAR(r.value, val, 5e-3 * val) << describe(r);
  }
  const auto& s = find(rs, "constant_directional_torque", "ball_stop", "stop time, sphere");
  EXPECT_NEAR(s.reference, 1.42712, 1e-5 * 1.42712);
  EXPECT_NEAR(s.value, 1.42712, 5e-3 * 1.42712) << describe(s);
  // the distance, from the note's measured figure through the driver directly
  BallConfig c;
  c.v0 = 1.0;
  c.delta0 = make_sphere({}, ref().R, ref().rho).m * ref().g / ref().k_n;
  c.dt = ref().t_contact() / 50;
  c.t_end = 3;
  c.stop_at_rest = true;
  BallResult b;
  const auto cases = build_cases({"constant_directional_torque"});
  visit_case(cases.at(0), ContactChoice{}, true, [&](const auto& model) { b = run_ball(model, c); });
  EXPECT_NEAR(b.x_stop, 0.71356, 5e-3 * 0.71356) << "rolling start stop distance";
}

// A5: normal-load cycling on the wall, θ = 0.2 θ_y sin Ωt with δ = δ0 (1 ± ½ sin 2Ωt), every normal
// law, both phases (the battery's normal_cycling protocol, its per-normal-law records). Physics:
// - a Luding-type pseudo-force spring (ξ̇ = v_r, torque R* n × f_r with f_r = −k ξ, k fixed) is
//   conservative however R* changes with δ: the torque's work is ∮ k ξ·dξ = 0. Well inside its
//   elastic range its closed-cycle work is zero to the trapezoid rule's first-order error, which
//   for a lever arm swinging by ΔR*/R* = δ0/R ≈ 1e-3 over N = 4000 steps per cycle is ≲
//   (ΔR*/R*) π/N ≈ 8e-7 of the throughput: |W|/throughput ≤ 1e-6 (two-sided: it neither creates
//   nor dissipates);
// - a constant torque against the spin (M1–M3, Ai model A, constant twist) dissipates all the
//   work done on it: W/throughput = 1, to the steps where the spin reverses (≤ 1e-6).
TEST(Energy, NormalLoadCyclingPseudoForceSpringsConserveConstantTorquesDissipate) {
  const std::vector<std::string> springs{"luding_spring", "kuhn_bagi_spring", "contact_point_spring", "luding_torsion"};
  const std::vector<std::string> torques{"spin_torque_total_force", "spin_torque_elastic_force", "relative_constant_torque",
                                         "constant_directional_torque", "constant_twist_torque"};
  std::vector<std::string> laws = springs;
  laws.insert(laws.end(), torques.begin(), torques.end());
  const auto rs = battery(laws, {"normal_cycling"});
  auto per_normal_law = [&](const std::string& law) {
    std::vector<const VerdictRecord*> out;
    for (const auto& r : rs)
      if (r.law == law && r.protocol == "normal_cycling" && r.figure.rfind("closed-cycle work/throughput, normal law", 0) == 0)
        out.push_back(&r);
    return out;
  };
  for (const auto& law : springs) {
    const auto recs = per_normal_law(law);
    ASSERT_EQ(recs.size(), 2 * NormalLaws::names().size()) << law;
    for (const auto* r : recs) EXPECT_LE(std::abs(r->value), 1e-6) << "conservative spring: " << describe(*r);
  }
  for (const auto& law : torques) {
    const auto recs = per_normal_law(law);
    ASSERT_EQ(recs.size(), 2 * NormalLaws::names().size()) << law;
    for (const auto* r : recs) {
      EXPECT_GE(r->value, 1.0 - 1e-6) << "purely dissipative: " << describe(*r);
      EXPECT_LE(r->value, 1.0 + 1e-12) << describe(*r);
    }
  }
}

namespace {
// The wall contact of docs/battery.md §A5 driven through θ(t) = θ1 sin 2πt about `axis` (e_y:
// rolling without slip, n = e_z: twisting) with δ(t) = δ0 (1 + ½ phase sin 4πt), 4 cycles of 4000
// steps. Returns the work done on the rolling or twisting law over cycles 2–4 from its torques
// (trapezoidal), and the stiffness-path prediction over the same steps, from k(δ), the law's
// angular stiffness as its definition gives it:
//   incremental spring M += −k Δθ (EPSD, Iwashita–Oda): W = +∮ (θ²/2) dk;
//   total spring M = −k θ (Marshall):                    W = −∮ (θ²/2) dk
// (integrate W = −∮ M dθ by parts; θ and M are periodic because k has twice θ's frequency).
struct StiffnessPathWork {
  double W = 0, predicted = 0;
};
template <class Model, class K>
StiffnessPathWork stiffness_path_work(const Model& model, bool twisting, double theta1, double phase, K&& k_of_delta,
                                      bool incremental) {
  const Reference& r = ref();
  PairConfig cfg;
  cfg.j_is_wall = true;
  PairDriver d(model, cfg);
  const long Nc = 4000;
  const int cycles = 4;
  const double dt = 1.0 / Nc;
  const double R = r.R, d0 = r.delta0();
  auto theta = [&](double t) { return theta1 * std::sin(2 * kPi * t); };
  auto delta = [&](double t) { return d0 * (1 + 0.5 * phase * std::sin(4 * kPi * t)); };
  Body i = make_sphere({0, 0, R - delta(0)}, R, r.rho);
  const Body wall = make_wall();
  auto torque = [&](const PairSample& s) { return twisting ? s.twist_i.z : s.roll_i.y; };
  PairSample s = d.step(i, wall, 0, dt);
  double M_prev = torque(s), th_prev = 0, k_prev = k_of_delta(delta(0));
  StiffnessPathWork out;
  for (long k = 1; k <= Nc * cycles; ++k) {
    const double t = k * dt, th = theta(t), de = delta(t);
    const double w = (th - th_prev) / dt;
    if (twisting) {
      i.w = {0, 0, w};
      i.x = {0, 0, R - de};
      i.v = {0, 0, -(de - delta(t - dt)) / dt};
    } else {
      i.w = {0, w, 0};
      i.x = {i.x.x + (R - de) * (th - th_prev), 0, R - de};
      i.v = {(R - de) * w, 0, -(de - delta(t - dt)) / dt};
    }
    s = d.step(i, wall, t, dt);
    const double kk = k_of_delta(de);
    if (k > Nc) {
      out.W -= 0.5 * (M_prev + torque(s)) * (th - th_prev);
      out.predicted += (incremental ? 0.5 : -0.5) * th * th * (kk - k_prev);
    }
    M_prev = torque(s);
    th_prev = th;
    k_prev = kk;
  }
  return out;
}
HertzMindlin reference_hertz() {
  // (4/3) E* sqrt(R δ0) δ0 = m g with E* = E/(2(1 − ν²)), no dashpot
  const Reference& r = ref();
  HertzMindlin::Params hp;
  const double Es = 3 * r.F_n() / (4 * std::sqrt(r.R * r.delta0()) * r.delta0());
  hp.E = 2 * Es * (1 - 0.09);
  hp.nu = 0.3;
  hp.e = 1.0;
  return HertzMindlin(hp);
}
double hertz_Es() { return 3 * ref().F_n() / (4 * std::sqrt(ref().R * ref().delta0()) * ref().delta0()); }
}  // namespace

// C: the ledger closes for the reference runs within its error model (pair: the slider reset's
// ½k|Δu|², tolerance Δθ/θ_y; ball: first-order convergence under Δt halving), and the true
// dissipation is never negative.
TEST(Energy, LedgerClosesForSpringAndConstantTorqueLaws) {
  const auto rs = battery({"luding_spring", "epsd", "constant_directional_torque"}, {"energy"});
  int n = 0;
  for (const auto& r : rs)
    if (r.protocol == "energy") {
      EXPECT_EQ(r.verdict, "pass") << describe(r);
      ++n;
    }
  EXPECT_EQ(n, 3 * 4);
}

// The two reference integrators agree to 1e-8 relative on the three smooth ODEs (each at
// tolerance 1e-12; their difference is what is left of two different 7th/8th-order pairs).
TEST(ReferenceOde, OdeintAndGslAgree) {
  const Body b = make_sphere({}, ref().R, ref().rho);
  for (int kind = 0; kind < 3; ++kind) {
    StickOde ode;
    ode.m = b.m;
    ode.I = b.I;
    ode.a = ref().a();
    ode.k_t = ref().k_t();
    ode.kind = static_cast<ResistingTorque>(kind);
    ode.M0 = ref().M_ref();
    ode.c_ang = 1e-6;
    ode.k_ang = 2.25e-2;
    const double v0 = kind == 2 ? 3e-3 : 1.0;
    const OdeState y0{0, v0, v0 / ode.a, 0, 0};
    const auto o = integrate_odeint(ode, y0, 0.5, 1e-12);
    const auto g = integrate_gsl(ode, y0, 0.5, 1e-12);
    const double scales[5] = {v0 * 0.5, v0, v0 / ode.a, v0 * 0.5, v0 / ode.a * 0.5};
    for (int i = 0; i < 5; ++i)
      EXPECT_LE(std::abs(o.y[i] - g.y[i]) / std::max(std::abs(o.y[i]), scales[i]), 1e-8)
          << "kind " << kind << " component " << i << ": odeint " << o.y[i] << ", gsl " << g.y[i];
    if (kind == 0) {
      // rigid-rolling closed form x(T) = v0 T − ½ (M0/(m a² + I)) a T²; the soft contact differs by
      // the tangential compliance: 1e-4 relative
      const double acc = ode.M0 * ode.a / (b.I + b.m * ode.a * ode.a);
      const double x = v0 * 0.5 - 0.5 * acc * 0.25;
      EXPECT_NEAR(o.y[0], x, 1e-4 * x) << "closed form " << x;
    }
  }
}

// A2: the five-motion table of rolling-velocity definitions, δ → 0 (δ = 1e-9; tolerance 1e-8).
TEST(Discrimination, RollingVelocityTable) {
  const auto rs = battery({"none"}, {"discrimination"});
  int n = 0;
  for (const auto& r : rs)
    if (r.kind == "kinematics") {
      EXPECT_EQ(r.verdict, "pass") << describe(r);
      ++n;
    }
  EXPECT_EQ(n, 25);
}

// A6: identical torques with the particle order reversed, from the start and mid-run with the
// history mapped by each law's swap rule (round-off, 1e-9 of M_max).
TEST(Swap, EveryLawGivesIdenticalTorques) {
  const auto rs = battery({}, {"swap"});
  for (const auto& r : rs) {
    if (r.protocol == "swap" && std::isfinite(r.value)) {
      EXPECT_LE(r.value, 1e-9) << describe(r);
    }
  }
}

// A harness given a name it does not know says so, listing the valid ones; a protocol that does
// not apply to a law says so naming both, and the rest runs.
TEST(Harness, UnknownNamesAndInapplicableProtocols) {
  try {
    battery({"no_such_law"}, {});
    FAIL() << "no error for an unknown law";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("luding_spring"), std::string::npos) << e.what();
  }
  try {
    battery({}, {"no_such_protocol"});
    FAIL() << "no error for an unknown protocol";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hysteresis"), std::string::npos) << e.what();
  }
  const auto rs = battery({"luding_torsion"}, {"ball_stop", "objectivity"});
  const auto& na = find(rs, "luding_torsion", "ball_stop", "not applicable", "twisting");
  EXPECT_NE(na.note.find("luding_torsion"), std::string::npos);
  EXPECT_NE(na.note.find("ball_stop"), std::string::npos);
  EXPECT_EQ(cell(rs, "luding_torsion", "objectivity", "twisting"), "pass");
}

// A3 dynamic: a moment ramped to 0.8 M_max and back on a sphere free to rotate. A spring law
// rotates elastically and returns, the same at every slow rate (within 4× its inertial lag at
// 100×); a constant-torque law has no elastic state and creeps by many θ_y, by an amount set by
// the rate and Δt (seed 000's finding in a single contact).
TEST(RateIndependence, DynamicRampSpringsReturnConstantTorquesCreep) {
  const auto rs = battery({"luding_spring", "epsd", "constant_directional_torque", "relative_constant_torque"},
                          {"rate_dynamic"});
  for (const std::string law : {"luding_spring", "epsd"}) {
    const auto& r = find(rs, law, "rate_dynamic", "max |θ");
    EXPECT_EQ(r.verdict, "pass") << describe(r);
    EXPECT_LE(r.value, 0.1) << describe(r);
  }
  for (const std::string law : {"constant_directional_torque", "relative_constant_torque"}) {
    const auto& r = find(rs, law, "rate_dynamic", "max |θ");
    EXPECT_EQ(r.verdict, "fail") << describe(r);
    EXPECT_GT(r.value, 10.0) << describe(r);
  }
}

// B incline: below tan β = μ_r a spring–slider law with a dashpot comes to rest at the static
// rotation m g R sin β/k_r (2 %); a constant-torque law cannot hold: its residual spin halves with
// Δt (chatter ∝ Δt, ratio 2 ± 0.3). Above, both roll at (5/7) g (sin β − μ_r cos β) within 1 %.
TEST(BallOnPlane, InclineHoldsSpringsNotConstantTorques) {
  const auto rs = battery({"luding_spring", "epsd", "constant_directional_torque"}, {"incline_hold"});
  for (const std::string law : {"luding_spring", "epsd"}) EXPECT_EQ(cell(rs, law, "incline_hold"), "pass");
  const auto& c = find(rs, "constant_directional_torque", "incline_hold", "hold at");
  EXPECT_EQ(c.verdict, "fail") << describe(c);
  EXPECT_NE(c.note.find("chatters"), std::string::npos) << describe(c);
  for (const std::string law : {"luding_spring", "epsd", "constant_directional_torque"}) {
    const auto& r = find(rs, law, "incline_hold", "roll at");
    EXPECT_LE(r.error, 1e-2) << describe(r);
  }
}

// B convergence: against the Odeint reference of the same soft-contact ODE, the DEM error of
// the laws the ODE describes exactly falls at first order under Δt halving (symplectic Euler
// with the history integrated at the step's start velocities): order 1 ± 0.1.
TEST(BallOnPlane, DemErrorAgainstReferenceIsFirstOrder) {
  const auto rs = battery({"constant_directional_torque", "viscous_torque", "luding_spring", "epsd"}, {"convergence"});
  for (const std::string law : {"constant_directional_torque", "viscous_torque", "luding_spring", "epsd"}) {
    const auto& r = find(rs, law, "convergence", "order of the DEM error");
    EXPECT_NEAR(r.value, 1.0, 0.1) << describe(r);
    const auto& g = find(rs, law, "convergence", "Odeint");
    EXPECT_LE(g.value, 1e-8) << describe(g);
  }
}

// B viscous: ω of a sphere rolling on a wall under the viscous law decays exponentially with
// time constant 7/(5 μ_r g) (μ_r in s/m) within 1 % (lever arm a² against R²: 0.2 %).
TEST(BallOnPlane, ViscousDecayTimeConstant) {
  const auto rs = battery({"viscous_torque"}, {"viscous_decay"});
  const auto& r = find(rs, "viscous_torque", "viscous_decay", "spin decay");
  EXPECT_NEAR(r.reference, 7.0 / (5.0 * 0.1 * 9.81), 1e-12);
  EXPECT_LE(r.error, 1e-2) << describe(r);
  EXPECT_EQ(r.verdict, "pass") << describe(r);
}

// A5, the laws that create energy under normal-load cycling, and by how much: each one's closed-
// cycle work must equal the stiffness-path work of its own definition (stiffness_path_work), a
// figure computed from k(δ) alone, never from the torques:
//   EPSD with Hertz: M += −k_r Δθ, k_r = c k_n μ_r² R*², k_n = 2 E* sqrt(R δ), R* = R − δ;
//   EPSD with the linear law: k_n fixed, but R*² = (R − δ)² still swings (the −0.08 % of README);
//   Iwashita–Oda, linear and Hertz: M += −K_r Δθ, K_r = 2 r N J_n, r = 2R (wall), N = F_n^el(δ);
//   Marshall: M = −k θ_tw, k = ½ k_t a², a² = R* δ.
// θ1 = 0.2 θ_y at the reference load (θ_y of each law: M_m/k_r, α/(2 J_n), (4/3) μ_t F/(k_t a)):
// small enough to stay elastic at the lowest load, so that no slip dissipation hides the creation.
// The phase with the stiffness high while |θ| grows (+ for the incremental laws, − for Marshall)
// returns more energy than it took: W < 0. The measured work (trapezoidal in θ) and the prediction
// (a sum over the same steps) differ at second order, (2π/N)² ≈ 2.5e-6 at N = 4000 steps per
// cycle: tolerance 1e-4 of the prediction. Findings, not tolerances to widen.
TEST(Energy, LoadDependentSpringsCreateTheEnergyTheirStiffnessPathPredicts) {
  const Reference& r = ref();
  const double R = r.R;
  const double Es = hertz_Es();
  auto kn_hertz = [&](double de) { return 2 * Es * std::sqrt(R * de); };
  auto F_hertz = [&](double de) { return 4.0 / 3.0 * Es * std::sqrt(R * de) * de; };
  const auto tang = make_tangential(ContactChoice{});
  const auto linear = make_normal(ContactChoice{});
  auto check = [&](const char* what, const StiffnessPathWork& a, const StiffnessPathWork& b, double created_phase_W) {
    std::printf("%s: W = %.6g J (+ phase), %.6g J (− phase); predictions %.6g, %.6g J\n", what, a.W, b.W, a.predicted,
                b.predicted);
    EXPECT_NEAR(a.W, a.predicted, 1e-4 * std::abs(a.predicted)) << what << " + phase";
    EXPECT_NEAR(b.W, b.predicted, 1e-4 * std::abs(b.predicted)) << what << " − phase";
    EXPECT_LT(created_phase_W, 0.0) << what << ": energy created in the phase with the stiffness high while |θ| grows";
  };
  {
    Epsd::Params ep;
    ep.mu_r = 0.1;
    ep.c = 2.25;
    using M = ContactModel<HertzMindlin, TangentialSpringDashpotSlider, Epsd, NoTwisting>;
    const M model{reference_hertz(), tang, Epsd(ep), NoTwisting{}};
    auto k = [&](double de) { return 2.25 * kn_hertz(de) * 0.01 * (R - de) * (R - de); };
    const double theta1 = 0.2 * (0.1 * R * r.F_n()) / k(r.delta0());
    const auto a = stiffness_path_work(model, false, theta1, 1.0, k, true);
    const auto b = stiffness_path_work(model, false, theta1, -1.0, k, true);
    check("EPSD + Hertz", a, b, a.W);
    using ML = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, Epsd, NoTwisting>;
    const ML lmodel{linear, tang, Epsd(ep), NoTwisting{}};
    auto kl = [&](double de) { return 2.25 * r.k_n * 0.01 * (R - de) * (R - de); };
    const double th1 = 0.2 * (0.1 * R * r.F_n()) / kl(r.delta0());
    const auto c = stiffness_path_work(lmodel, false, th1, 1.0, kl, true);
    const auto d = stiffness_path_work(lmodel, false, th1, -1.0, kl, true);
    // R*² swings the other way to k_n: the + phase loads at the low stiffness here
    check("EPSD + linear (R*² only)", c, d, d.W);
  }
  {
    IwashitaOda::Params ip;
    ip.alpha = 0.05;
    ip.J_n = 0.5;
    const double theta1 = 0.2 * ip.alpha / (2 * ip.J_n);
    using ML = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, IwashitaOda, NoTwisting>;
    const ML lmodel{linear, tang, IwashitaOda(ip), NoTwisting{}};
    auto kl = [&](double de) { return 2 * (2 * R) * (r.k_n * de) * ip.J_n; };
    const auto a = stiffness_path_work(lmodel, false, theta1, 1.0, kl, true);
    const auto b = stiffness_path_work(lmodel, false, theta1, -1.0, kl, true);
    check("Iwashita-Oda + linear", a, b, a.W);
    using MH = ContactModel<HertzMindlin, TangentialSpringDashpotSlider, IwashitaOda, NoTwisting>;
    const MH hmodel{reference_hertz(), tang, IwashitaOda(ip), NoTwisting{}};
    auto kh = [&](double de) { return 2 * (2 * R) * F_hertz(de) * ip.J_n; };
    const auto c = stiffness_path_work(hmodel, false, theta1, 1.0, kh, true);
    const auto d = stiffness_path_work(hmodel, false, theta1, -1.0, kh, true);
    check("Iwashita-Oda + Hertz", c, d, c.W);
  }
  {
    MarshallTwist::Params mp;
    mp.k_t = r.k_t();
    mp.mu_t = r.mu;
    using ML = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, MarshallTwist>;
    const ML lmodel{linear, tang, NoRolling{}, MarshallTwist(mp)};
    auto kl = [&](double de) { return 0.5 * mp.k_t * (R - de) * de; };
    const double d0 = r.delta0();
    const double a0 = std::sqrt((R - d0) * d0);
    const double theta1 = 0.2 * (2.0 / 3.0 * mp.mu_t * a0 * r.F_n()) / kl(d0);
    const auto a = stiffness_path_work(lmodel, true, theta1, 1.0, kl, false);
    const auto b = stiffness_path_work(lmodel, true, theta1, -1.0, kl, false);
    // a total spring creates in the other phase: high stiffness while |θ| shrinks gives back more
    check("Marshall + linear", a, b, b.W);
  }
}
