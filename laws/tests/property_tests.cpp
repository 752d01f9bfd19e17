// rollbench — the typed property suite: one typed test over every registered rolling and
// twisting law (the type list is derived from the registry's variants, test_support.hpp).
//
// Tolerances. Every law is a few dozen floating-point operations on inputs of O(1) relative
// condition, except the tangential projections (ω − (ω·n) n) and the R* and lever-arm
// differences, which can amplify the round-off ε ≈ 1.1e-16 by the ratio of the full to the
// projected magnitude. Random inputs keep that ratio below ~1e4, so comparisons of two
// evaluations that are equal in exact arithmetic use 1e-9 relative to the output's scale
// (≫ 1e4 ε, ≪ any physical difference tested). Exact identities (A2 table) use 1e-12.
//
// Expected verdicts (docs/laws.md §6) are encoded, not skipped: a law that fails a property by its
// nature has a test that measures the failure against its closed form.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <cstring>
#include <optional>
#include <utility>

#include "test_support.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::test {
namespace {

constexpr double kRel = 1e-9;

// ---- expected verdicts --------------------------------------------------------------------

// Torques on i and j after one step from a fresh state when the pair moves as a rigid body
// rotating at Ω (docs/laws.md §1: zero relative motion). Objective laws: zero. The four laws that
// are not objective by nature have their closed forms here (docs/laws.md §4, §6).
template <class L>
std::pair<Vec3, Vec3> rigid_rotation_torques(const L&, const ContactKinematics&, const NormalOutput&, const Vec3&) {
  return {{}, {}};
}
// M1: q_i = −μ_r R_i |F_n| Ω̂, q_j = −μ_r R_j |F_n| Ω̂
std::pair<Vec3, Vec3> rigid_rotation_torques(const SpinTorqueTotalForce& l, const ContactKinematics& k,
                                             const NormalOutput& fn, const Vec3& Om) {
  return {-l.p.mu_r * k.R_i * std::abs(fn.f) * unit_or_zero(Om), -l.p.mu_r * k.R_j * std::abs(fn.f) * unit_or_zero(Om)};
}
// M2: q_i = q_j = −μ'_r |F_n^el| Ω̂
std::pair<Vec3, Vec3> rigid_rotation_torques(const SpinTorqueElasticForce& l, const ContactKinematics&,
                                             const NormalOutput& fn, const Vec3& Om) {
  const Vec3 q = -l.p.mu_r_len * std::abs(fn.f_elastic) * unit_or_zero(Om);
  return {q, q};
}
// contact_point_spring: v_r^CP = (a_i − a_j) Ω × n, ξ = v_r Δt, f = −k_r ξ − γ_r v_r (stick),
// q_i = a_i n × f, q_j = −a_j n × f
std::pair<Vec3, Vec3> rigid_rotation_torques(const ContactPointSpring& l, const ContactKinematics& k,
                                             const NormalOutput& fn, const Vec3& Om) {
  const Vec3 v = (k.a_i - k.a_j) * cross(Om, k.n);
  Vec3 f = -l.p.k_r * k.dt * v - l.p.gamma_r * v;
  // slip if |f| > μ_r,s F_lim: f = μ_r,d F_lim f̂
  if (norm(f) > l.p.mu_r_s * fn.f_limit) f = l.p.mu_r_d * fn.f_limit * unit_or_zero(f);
  return {k.a_i * cross(k.n, f), -k.a_j * cross(k.n, f)};
}
// viscous_torque: q_i = −μ_r R* |F_n| (a_i − a_j) Ω_t
std::pair<Vec3, Vec3> rigid_rotation_torques(const ViscousTorque& l, const ContactKinematics& k, const NormalOutput& fn,
                                             const Vec3& Om) {
  const Vec3 q = -l.p.mu_r * k.R_star * std::abs(fn.f) * (k.a_i - k.a_j) * tangential_part(Om, k.n);
  return {q, -q};
}

// the law's traits (traits.hpp): objective and passive for every pair, or not
template <class L>
constexpr bool objective_any_radii() {
  return L::expected.objective == Objectivity::always;
}
template <class L>
constexpr bool passive_any_radii() {
  return L::expected.passive == Passivity::always;
}

// Rate at which a rolling spring's element energy departs from the work its torque does:
// the element is driven by its own v_r, the torque q_i = R* n × f_r works against v_r^L, so
// W − ΔU − D = ∫ f_r·(v_r − v_r^L) dt (+ the O(Δt) slider term). Zero for laws whose
// element velocity is the work-conjugate of their torque.
template <class L>
double conjugacy_defect_rate(const L&, const ContactKinematics& k, const TorqueOutput& out) {
  if constexpr (requires { L::velocity; }) {
    // q_i = lever n × f, f ⊥ n ⇒ f = q_i × n / lever; the torques work against conjugate_velocity
    const Vec3 f_r = cross(out.torque_i, k.n) / L::lever_i(k);
    return dot(f_r, L::velocity(k) - L::conjugate_velocity(k));
  } else {
    return 0.0;
  }
}

// The size of the law's response to a relative spin of magnitude w at this contact, from a
// fresh state (i spins, j at rest; rolling and twisting directions): the scale against which
// a torque that is zero in exact arithmetic is round-off.
template <class L>
double reference_torque(const L& law, const Pair& p, double w, double dt) {
  double ref = 0.0;
  for (const bool twist : {false, true}) {
    Pair q = p;
    q.i.v = q.j.v = q.j.w = {};
    const auto k0 = q.kinematics(dt);
    q.i.w = twist ? w * k0.n : w * any_tangent(k0.n);
    const auto k = q.kinematics(dt);
    typename L::State s{};
    LinearSpringDashpot::State ls{};
    const TorqueOutput out = law.evaluate(k, LinearSpringDashpot{}.evaluate(k, ls), s);
    ref = std::max(ref, norm(out.torque_i) + norm(out.torque_j));
  }
  return ref;
}

// Motion that loads a law of this kind: a rolling spin for rolling laws, a twist for twisting laws.
template <class L>
Vec3 loading_spin(const Vec3& n, double w) {
  return L::info.kind == LawKind::twisting ? w * n : w * any_tangent(n);
}

template <class L>
double torque_scale(const TorqueOutput& a) {
  double s = norm(a.torque_i) + norm(a.torque_j);
  if (std::isfinite(a.max_torque)) s += a.max_torque;
  return s > 0.0 ? s : 1e-300;
}

// a law whose State is used for the energy booking only (the sign laws, law.hpp)
template <class L>
constexpr bool books_only() {
  if constexpr (requires { L::state_books_only; }) {
    return L::state_books_only;
  } else {
    return false;
  }
}

// a law with a history that shapes its torque (not empty, not booking-only)
template <class L>
constexpr bool has_history() {
  return !std::is_empty_v<typename L::State> && !books_only<L>();
}

template <class L>
class TorqueLaw : public ::testing::Test {};
TYPED_TEST_SUITE(TorqueLaw, TorqueLawTypes, LawNames);

// ---- 1. bounded, finite, passive over 10^5 random kinematics --------------------------------
// Random contacts of the four families (equal, 1:3, 1:10 radii, wall), overlaps 1e-12 to 0.5
// of the smaller radius, 10 % zero spins, random Δt in [1e-7, 1e-4] s, with the history carried
// from one random contact to the next (so the projection runs on arbitrary turns of n).
TYPED_TEST(TorqueLaw, BoundedFiniteAndPassiveOnRandomKinematics) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(20261213);
  typename L::State s{};
  NormalPick::State ns{};
  long n_negative_power = 0, n_over = 0, n_nonfinite = 0, n_active = 0, n_state_changed = 0;
  double worst_over = 0.0;
  for (int step = 0; step < 100000; ++step) {
    const Family fam = family_of(step);
    const Pair p = random_pair(rng, fam);
    const double dt = std::pow(10.0, uniform(rng, -7.0, -4.0));
    const auto k = p.kinematics(dt);
    const NormalPick normal(step % 3);
    if (step % 50 == 0) ns = {};
    const NormalOutput fn = normal.evaluate(k, ns);
    // a sign law's State only books (law.hpp): its torque must not depend on it, and its
    // passivity is that of one kick (the trapezoid of arbitrary unrelated kicks is not: a
    // reversal of a falling torque books ½(M − M_prev)|ω| < 0, which the integrator's energy
    // does too), so it is checked from a fresh state
    typename L::State carried = s;
    const TorqueOutput out_carried = law.evaluate(k, fn, carried);
    if constexpr (books_only<L>()) s = {};
    const TorqueOutput out = law.evaluate(k, fn, s);
    if constexpr (books_only<L>()) {
      if (!(out.torque_i == out_carried.torque_i) || !(out.torque_j == out_carried.torque_j))
        if (++n_state_changed < 5) ADD_FAILURE() << "a booking-only state changed the torque at step " << step;
      s = carried;
    }
    const bool finite = is_finite(out.torque_i) && is_finite(out.torque_j) && std::isfinite(out.power_dissipated) &&
                        std::isfinite(out.stored_energy) && !std::isnan(out.max_torque);
    if (!finite) {
      if (++n_nonfinite < 5) ADD_FAILURE() << "non-finite output at step " << step << " family " << int(fam);
      s = {};
      continue;
    }
    // |q_i| ≤ max_torque (relative 1e-12: the cap is applied by one scaling)
    const double over = norm(out.torque_i) - out.max_torque * (1.0 + 1e-12);
    if (over > 0.0) {
      ++n_over;
      worst_over = std::max(worst_over, over / std::max(out.max_torque, 1e-300));
    }
    // power ≥ 0 to round-off on the energies involved
    const double pscale = out.stored_energy / dt + norm(out.torque_i) * norm(k.w_i) + norm(out.torque_j) * norm(k.w_j) +
                          norm(out.torque_i) * norm(k.w_rel) + 1e-300;
    if (out.power_dissipated < -1e-9 * pscale) {
      const bool unequal = fam == Family::ratio3 || fam == Family::ratio10;
      if (!passive_any_radii<L>() && unequal) ++n_active;
      if (passive_any_radii<L>() || !unequal) {
        if (++n_negative_power < 5)
          ADD_FAILURE() << "negative dissipated power " << out.power_dissipated << " (scale " << pscale << ") at step "
                        << step << " family " << int(fam);
      }
    }
  }
  EXPECT_EQ(n_nonfinite, 0);
  EXPECT_EQ(n_state_changed, 0);
  EXPECT_EQ(n_over, 0) << "worst relative excess over max_torque " << worst_over;
  if constexpr (!passive_any_radii<L>()) {
    // expected verdict measured: energy is fed in on a share of the unequal-radii contacts
    std::printf("[passivity] %s: negative dissipated power on %ld of 50000 unequal-radii contacts\n",
                std::string(L::info.name).c_str(), n_active);
    EXPECT_GT(n_active, 1000);
  }
}

// ---- 2. zero torque at zero relative motion, and the non-objective laws' closed forms ----------
TYPED_TEST(TorqueLaw, RigidBodyMotionOfThePair) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(7);
  for (int c = 0; c < 400; ++c) {
    const Family fam = family_of(c);
    Pair p = random_pair(rng, fam);
    // moderate overlap and Δt = 1e-8 s: the springs stick in this step, so a round-off torque
    // is compared with the unsaturated response, not with a tiny Coulomb cap
    set_overlap(p, 1e-3);
    // common translation, no spin: the pair does not move relative to itself
    const Vec3 V = random_vec(rng, 1.0);
    p.i.v = V;
    p.i.w = {};
    p.j.v = p.wall ? Vec3{} : V;
    p.j.w = {};
    if (p.wall) p.i.v = {};  // against a wall, zero relative motion is rest
    const double dt = 1e-8;
    LinearSpringDashpot::State ls{};
    typename L::State s{};
    const NormalOutput fn = LinearSpringDashpot{}.evaluate(p.kinematics(dt), ls);
    const TorqueOutput rest = law.evaluate(p.kinematics(dt), fn, s);
    EXPECT_EQ(norm(rest.torque_i), 0.0) << "torque at rest, family " << int(fam);
    EXPECT_EQ(norm(rest.torque_j), 0.0);
    if (p.wall) continue;  // a wall cannot rotate with the ball
    // superpose a rigid rotation Ω (small enough that the springs stick in one step)
    const Vec3 Om = (c % 3 == 0 ? 0.3 : 1.0) * random_vec(rng, 1.0);
    const Pair q = p.with_rigid_rotation(c % 5 == 0 ? dot(Om, Vec3{1, 1, 1}) * sphere_sphere_geometry(p.i, p.j).n : Om);
    const auto k = q.kinematics(dt);
    const Vec3 Omega = q.i.w;
    typename L::State s2{};
    ls = {};
    const NormalOutput fn2 = LinearSpringDashpot{}.evaluate(k, ls);
    const TorqueOutput out = law.evaluate(k, fn2, s2);
    const auto [qi, qj] = rigid_rotation_torques(law, k, fn2, Omega);
    const double scale = torque_scale<L>(out) + norm(qi) + norm(qj) + reference_torque(law, q, norm(Omega), dt);
    EXPECT_LE(rel_diff(out.torque_i, qi, scale), kRel)
        << "torque on i under rigid rotation: got (" << out.torque_i.x << ", " << out.torque_i.y << ", "
        << out.torque_i.z << "), closed form (" << qi.x << ", " << qi.y << ", " << qi.z << "), family " << int(fam);
    EXPECT_LE(rel_diff(out.torque_j, qj, scale), kRel) << "torque on j under rigid rotation, family " << int(fam);
    // expected verdict measured: the non-objective laws do brake a rigid rotation of unequal
    // (M1, M2: any) radii
    if constexpr (!objective_any_radii<L>()) {
      const bool must_brake = L::expected.objective == Objectivity::never ||
                              (fam != Family::equal && norm(tangential_part(Omega, k.n)) > 1e-6 * norm(Omega));
      if (must_brake) {
        EXPECT_GT(norm(qi), 0.0) << "closed form predicts a torque";
      }
    }
  }
}

// ---- 3. superposed rigid rotation changes nothing for an objective law (with history) -------
TYPED_TEST(TorqueLaw, ObjectivityUnderSuperposedRotation) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(11);
  int n_differ = 0, n_cases = 0;
  for (int c = 0; c < 300; ++c) {
    const Family fam = static_cast<Family>(c % 3);  // sphere pairs: equal, 1:3, 1:10
    typename L::State s{};
    NormalPick::State ns{};
    const Pair p = random_pair(rng, fam, 0.0);
    const double dt = 1e-5;
    // load the history with a few steps of the unperturbed motion
    for (int step = 0; step < 5; ++step) {
      const auto k = p.kinematics(dt);
      law.evaluate(k, NormalPick(0).evaluate(k, ns), s);
    }
    typename L::State s_a = s, s_b = s;
    NormalPick::State na = ns, nb = ns;
    const auto ka = p.kinematics(dt);
    const Vec3 Om = random_vec(rng, 1e3);
    const auto kb = p.with_rigid_rotation(Om).kinematics(dt);
    // During the step the superposed rotation turns the pair by Ω Δt. Its part about n turns the
    // contact frame, so an objective law must respond as if its stored history had been turned
    // about n by φ = (Ω·n) Δt and nothing else had changed; the part perpendicular to n acts
    // through the tilt of n, i.e. through the next step's projection, which an evaluation at
    // fixed positions does not see. (A history-free law: rotate_state is the identity.)
    s_a = rotate_state(s_a, axis_angle(ka.n, dot(Om, ka.n) * dt));
    const TorqueOutput a = law.evaluate(ka, NormalPick(0).evaluate(ka, na), s_a);
    const TorqueOutput b = law.evaluate(kb, NormalPick(0).evaluate(kb, nb), s_b);
    const double scale = torque_scale<L>(a) + torque_scale<L>(b) + reference_torque(law, p, 1e3 * std::sqrt(3.0), dt);
    const double d = std::max(rel_diff(a.torque_i, b.torque_i, scale), rel_diff(a.torque_j, b.torque_j, scale));
    ++n_cases;
    if constexpr (objective_any_radii<L>()) {
      EXPECT_LE(d, kRel) << "objective law changed under a superposed rigid rotation, family " << int(fam);
    } else {
      if (d > 1e-3) ++n_differ;
      if (fam == Family::equal && L::expected.objective == Objectivity::equal_radii) {
        EXPECT_LE(d, kRel) << "objective for equal radii";
      }
    }
  }
  if constexpr (!objective_any_radii<L>()) {
    // expected verdict (docs/laws.md §6): measurably not objective on the unequal-radii cases
    EXPECT_GE(n_differ, n_cases / 3) << "a non-objective law should differ on unequal radii";
  }
}

// ---- 4. frame indifference: rotate every input vector and the state ------------------------
// The law's inputs (every vector of ContactKinematics) and its state are turned by a random
// rotation (Eigen); torques and the history turn the same way, energies and powers do not
// change. This holds for every law, M1 and M2 included (it is covariance, not objectivity:
// objectivity is test 3).
TYPED_TEST(TorqueLaw, FrameIndifference) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(13);
  double worst = 0.0;
  for (int c = 0; c < 400; ++c) {
    const Family fam = family_of(c);
    const Rotation Q = random_rotation(rng);
    typename L::State sa{}, sb{};
    NormalPick::State na{}, nb{};
    const NormalPick normal(c % 3);
    for (int step = 0; step < 10; ++step) {
      const Pair p = random_pair(rng, fam);
      const double dt = 1e-5;
      const auto ka = p.kinematics(dt);
      const auto kb = rotate_kinematics(ka, Q);
      const TorqueOutput a = law.evaluate(ka, normal.evaluate(ka, na), sa);
      const TorqueOutput b = law.evaluate(kb, normal.evaluate(kb, nb), sb);
      const double scale = torque_scale<L>(a) + reference_torque(law, p, norm(p.i.w) + norm(p.j.w), dt);
      const double d = std::max(rel_diff(Q(a.torque_i), b.torque_i, scale), rel_diff(Q(a.torque_j), b.torque_j, scale));
      worst = std::max(worst, d);
      ASSERT_LE(d, kRel) << "torques do not rotate with the frame, family " << int(fam) << " step " << step;
      const double es = std::abs(a.stored_energy) + std::abs(a.power_dissipated) * dt + 1e-300;
      ASSERT_LE(std::abs(a.stored_energy - b.stored_energy) / es, kRel);
      ASSERT_LE(std::abs(a.power_dissipated - b.power_dissipated) * dt / es, kRel);
      if (const Vec3* h = history_vector(sa)) {
        const Vec3* hb = history_vector(sb);
        ASSERT_LE(norm(Q(*h) - *hb), kRel * (norm(*h) + 1e-300)) << "state does not rotate with the frame";
      }
    }
  }
  std::printf("[frame indifference] %s: worst relative difference %.3g (tolerance %.1g)\n",
              std::string(L::info.name).c_str(), worst, kRel);
}

// ---- 5. i ↔ j swap: same physics, torques exchanged (from scratch and mid-run) --------------
TYPED_TEST(TorqueLaw, SwapSymmetry) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(17);
  for (int c = 0; c < 300; ++c) {
    const Family fam = static_cast<Family>(c % 3);
    typename L::State sa{}, sb{}, sc{};
    NormalPick::State na{}, nb{}, nc{};
    const NormalPick normal(c % 3);
    for (int step = 0; step < 10; ++step) {
      const Pair p = random_pair(rng, fam);
      const double dt = 1e-5;
      const auto ka = p.kinematics(dt);
      const auto kb = p.swapped().kinematics(dt);
      if (step == 5) sc = swapped_state<L>(sa), nc = na;  // mid-run swap with history carried over
      const TorqueOutput a = law.evaluate(ka, normal.evaluate(ka, na), sa);
      const TorqueOutput b = law.evaluate(kb, normal.evaluate(kb, nb), sb);
      const double scale =
          torque_scale<L>(a) + torque_scale<L>(b) + reference_torque(law, p, norm(p.i.w) + norm(p.j.w), dt);
      ASSERT_LE(rel_diff(a.torque_i, b.torque_j, scale), kRel) << "torque on i ≠ swapped torque on j, step " << step;
      ASSERT_LE(rel_diff(a.torque_j, b.torque_i, scale), kRel) << "torque on j ≠ swapped torque on i, step " << step;
      const double es = std::abs(a.stored_energy) + std::abs(a.power_dissipated) * dt + 1e-300;
      ASSERT_LE(std::abs(a.stored_energy - b.stored_energy) / es, kRel);
      ASSERT_LE(std::abs(a.power_dissipated - b.power_dissipated) * dt / es, kRel);
      if (step >= 5) {
        const TorqueOutput cc = law.evaluate(kb, normal.evaluate(kb, nc), sc);
        ASSERT_LE(rel_diff(a.torque_i, cc.torque_j, scale), kRel) << "mid-run swap with swapped_state, step " << step;
      }
    }
  }
}

// ---- 6. history kept in the tangent plane with its length ----------------------------------
TYPED_TEST(TorqueLaw, HistoryProjectionKeepsLength) {
  using L = TypeParam;
  const L law{};
  std::mt19937_64 rng(19);
  for (int c = 0; c < 60; ++c) {
    Pair p = random_pair(rng, family_of(c), 0.0);
    // a moderate overlap δ = 1e-3 R_min, so that recomputing δ after the turn (round-off
    // ε R/δ) cannot move the Coulomb limit enough to make a spring at 30 % of it slip
    set_overlap(p, 1e-3);
    const Vec3 n0 = p.kinematics(1e-5).n;
    // preload: spin slowly (rolling or twist) until the torque reaches 30 % of its maximum
    p.i.v = {};
    p.j.v = {};
    p.j.w = {};
    p.i.w = loading_spin<L>(n0, 0.1);
    typename L::State s{};
    LinearSpringDashpot::State ls{};
    const double dt = 1e-5;
    for (int step = 0; step < 200000; ++step) {
      const auto k = p.kinematics(dt);
      const TorqueOutput out = law.evaluate(k, LinearSpringDashpot{}.evaluate(k, ls), s);
      if constexpr (!has_history<L>()) break;  // nothing to preload
      ASSERT_FALSE(out.slipping) << "the preload must stay below the limit";
      if (norm(out.torque_i) >= 0.3 * out.max_torque) break;
    }
    // turn the pair by up to 60° about a random axis through j and hold it at rest
    const Rotation Q = axis_angle(random_unit(rng), uniform(rng, -1.0, 1.0));
    Pair r = p;
    r.i.w = {};
    if (p.wall) {
      r.wall_n = Q(p.wall_n);
      r.i.x = p.wall_point + Q(p.i.x - p.wall_point);
    } else {
      r.i.x = p.j.x + Q(p.i.x - p.j.x);
    }
    const Vec3* h0 = history_vector(s);
    const typename L::State before = s;
    const auto k = r.kinematics(dt);
    law.evaluate(k, LinearSpringDashpot{}.evaluate(k, ls), s);
    if (h0 != nullptr) {
      const double L0 = norm(*history_vector(before));
      const Vec3 h = *history_vector(s);
      EXPECT_LE(std::abs(dot(h, k.n)), 1e-12 * L0) << "history left the tangent plane";
      EXPECT_LE(std::abs(norm(h) - L0), 1e-12 * L0) << "history changed length: " << norm(h) << " vs " << L0;
      if (L::info.kind == LawKind::rolling && L0 == 0.0 && has_history<L>())
        ADD_FAILURE() << "the preload did not load the rolling history";
    } else if constexpr (has_history<L>()) {
      // a scalar history along n (twisting laws): unchanged when the pair turns at rest
      EXPECT_EQ(std::memcmp(&before, &s, sizeof s), 0) << "scalar history changed by a turn at rest";
    }
  }
}

// ---- 7. energy ledger: ΔU + dissipation = work, step by step, to the O(Δt) slider term ------
// Protocol: a 1:3 pair at fixed overlap (linear normal law, constant k_n: every stiffness is
// constant), i spins sinusoidally, ω_i = 2π sin(2π t) (rad/s, 2 periods, θ_a = 1 rad: far beyond
// every law's yield rotation with default parameters), rolling or twisting by the law's kind;
// j fixed. Two variants: i rolls without sliding (v_t = 0) and i spins in place (sliding).
// Work on the contact per step: for a law with history the trapezoidal rule of the leapfrog
// integrator, W = −½(q_prev + q)·ω Δt (law.hpp's booking); for a history-free law its own
// end-of-step torque, W = −(q_i·ω_i + q_j·ω_j) Δt. Mismatch M = Σ (W − ΔU − P Δt). For a
// work-conjugate spring M is round-off where the torque is the spring's alone, and otherwise
// of first order (a dashpot's end-of-step velocity, a normal-force-dependent limit), so M → 0
// at first order or better; a law whose element velocity is not the conjugate of its torque (KB under sliding of
// unequal radii) leaves the defect I = ∫ f_r·(v_r − v_r^L) dt, and then
// M − I → 0 at first order while I itself stays finite: that failure is measured.
struct Ledger {
  double mismatch = 0, defect = 0, work_abs = 0;
};
template <class L>
Ledger run_ledger(const L& law, double dt, bool sliding) {
  Pair p;
  p.j = sphere({0, 0, 0}, 3e-3);
  const Vec3 n = unit_or_zero(Vec3{1, 2, 2});
  const double delta = 1e-5;
  p.i = sphere((1e-3 + 3e-3 - delta) * n, 1e-3);
  typename L::State s{};
  const LinearSpringDashpot normal{};
  LinearSpringDashpot::State ls{};
  Ledger led;
  double U = 0.0;
  Vec3 qi_prev{}, qj_prev{};
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int step = 1; step <= steps; ++step) {
    const double t = step * dt;
    p.i.w = loading_spin<L>(n, 2.0 * kPi * std::sin(2.0 * kPi * t));
    const auto k0 = p.kinematics(dt);
    // rolling without sliding: v_i = (a_i ω_i) × n makes v_t = 0
    p.i.v = sliding ? Vec3{} : cross(k0.aw_i, n);
    const auto k = p.kinematics(dt);
    const TorqueOutput out = law.evaluate(k, normal.evaluate(k, ls), s);
    const double W = std::is_empty_v<typename L::State>
                         ? -(dot(out.torque_i, k.w_i) + dot(out.torque_j, k.w_j)) * dt
                         : -0.5 * (dot(qi_prev + out.torque_i, k.w_i) + dot(qj_prev + out.torque_j, k.w_j)) * dt;
    qi_prev = out.torque_i;
    qj_prev = out.torque_j;
    led.mismatch += W - (out.stored_energy - U) - out.power_dissipated * dt;
    led.defect += conjugacy_defect_rate(law, k, out) * dt;
    led.work_abs += std::abs(W);
    U = out.stored_energy;
  }
  return led;
}

TYPED_TEST(TorqueLaw, EnergyLedgerStepByStep) {
  using L = TypeParam;
  const L law{};
  for (const bool sliding : {false, true}) {
    const Ledger a = run_ledger(law, 2e-5, sliding);
    const Ledger b = run_ledger(law, 1e-5, sliding);
    const double ea = a.mismatch - a.defect, eb = b.mismatch - b.defect;
    std::printf("[ledger] %-28s %-8s |W| %.4g J  mismatch %.4g / %.4g J (dt, dt/2)  defect %.4g J\n",
                std::string(L::info.name).c_str(), sliding ? "sliding" : "rolling", a.work_abs, a.mismatch, b.mismatch,
                a.defect);
    if constexpr (!has_history<L>()) {
      // no stored energy: every joule of work is dissipated, exactly, in each step (a sign law
      // books the trapezoid of its kicks, which is what W above counts for it)
      EXPECT_LE(std::abs(a.mismatch), 1e-12 * (a.work_abs + 1e-300)) << "history-free ledger must close exactly";
    } else {
      // first-order convergence of the residual (ratio 1/2 when halving Δt; ±0.1 for the
      // slip-onset jitter of one step per transition)
      const double ratio = eb / ea;
      if (std::abs(ea) > 1e-12 * a.work_abs) {
        EXPECT_NEAR(ratio, 0.5, 0.1) << "ledger residual is not O(Δt): " << ea << " then " << eb;
      }
      EXPECT_LE(std::abs(ea), 0.05 * a.work_abs) << "ledger residual too large at Δt = 2e-5 s";
    }
    // the expected verdicts on the ledger
    // a law whose element a sliding displacement of the contact loads (its closed form's
    // k_slip ≠ 0 at the ledger's 1:3 pair) is expected to leave a defect under sliding
    bool nonconjugate = false;
    if constexpr (RollingLawTraits<L>) {
      PairPoint pp;
      pp.R_i = 1e-3;
      pp.R_j = 3e-3;
      pp.delta = 1e-5;
      pp.k_n = LinearSpringDashpot{}.p.k_n;
      pp.F_n = pp.F_el = pp.F_lim = pp.k_n * pp.delta;
      nonconjugate = sliding && law.loop_form(pp, PairMotion{}).k_slip != 0.0;
    }
    if (nonconjugate) {
      EXPECT_GT(std::abs(a.defect), 1e-2 * a.work_abs) << "expected a measurable ledger defect";
      EXPECT_NEAR(b.defect / a.defect, 1.0, 0.05) << "the defect must not vanish with Δt";
    } else {
      EXPECT_LE(std::abs(a.defect), 1e-12 * (a.work_abs + 1e-300));
    }
  }
}

// ---- closed forms on a wall (R_j = ∞ enters only through finite limits) --------------------
// docs/battery.md §0 worked example: R = 0.01 m, m = 1.047e-2 kg, k_n = 1e4 N/m, μ_r = 0.1,
// wall, EPSD c = 2.25: k_r = 2.25e-2 N·m/rad, M_m = 1.027e-4 N·m. The spec's figures take
// R* = R; here R* = R − δ with δ = m g/k_n = 1.03e-5 m, so they agree to δ/R ≈ 1e-3 (k_r: 2δ/R).
// The other history laws: first step from rest at spin ω, j = wall, torque = −(angular
// stiffness) ω Δt, each stiffness from its header.
TEST(WallClosedForms, FirstStepTorquesAndWorkedExample) {
  const double R = 0.01, m = 1.047e-2, g = 9.81, k_n = 1e4, w = 0.5, dt = 1e-6;
  Body b = sphere({0, 0, R - m * g / k_n}, R);
  b.m = m;
  b.I = 0.4 * m * R * R;
  const Vec3 n{0, 0, 1};
  b.w = {w, 0, 0};
  const auto k = make_kinematics(sphere_wall_geometry(b, {0, 0, 0}, n), b, wall_body(), dt);
  LinearSpringDashpot::State ls{};
  const NormalOutput fn = LinearSpringDashpot{{k_n, 0.9}}.evaluate(k, ls);
  ASSERT_NEAR(fn.f, m * g, 1e-9);
  const double Rs = k.R_star;
  ASSERT_DOUBLE_EQ(Rs, R - k.delta);
  {
    const Epsd law{};
    Epsd::State s{};
    const TorqueOutput out = law.evaluate(k, fn, s);
    const double k_r = 2.25 * k_n * 0.01 * Rs * Rs;
    EXPECT_NEAR(k_r, 2.25e-2, 2.5e-3 * 2.25e-2) << "worked example k_r";
    EXPECT_NEAR(out.max_torque, 1.027e-4, 1.5e-3 * 1.027e-4) << "worked example M_m";
    EXPECT_NEAR(out.torque_i.x, -k_r * w * dt, 1e-12 * k_r * w * dt);
    EXPECT_NEAR(norm(out.torque_j), k_r * w * dt, 1e-12 * k_r * w * dt);  // −q_i; the contact model gives a wall none
  }
  {
    const IwashitaOda law{};
    IwashitaOda::State s{};
    const TorqueOutput out = law.evaluate(k, fn, s);
    // wall: r = 2 R_i, K_r = 2 r N J_n
    const double K_r = 2 * (2 * R) * fn.f_elastic * 0.5;
    EXPECT_NEAR(out.torque_i.x, -K_r * w * dt, 1e-12 * K_r * w * dt);
    EXPECT_NEAR(out.max_torque, 0.1 * 2 * R * fn.f_elastic, 1e-15);
  }
  {
    const LudingSpring law{};
    LudingSpring::State s{};
    const TorqueOutput out = law.evaluate(k, fn, s);
    // angular stiffness k_r R*²
    EXPECT_NEAR(out.torque_i.x, -4e4 * Rs * Rs * w * dt, 1e-12 * 4e4 * Rs * Rs * w * dt);
  }
  Body t = b;
  t.w = w * n;
  const auto kt = make_kinematics(sphere_wall_geometry(t, {0, 0, 0}, n), t, wall_body(), dt);
  {
    const LudingTorsion law{};
    LudingTorsion::State s{};
    const TorqueOutput out = law.evaluate(kt, fn, s);
    EXPECT_NEAR(out.torque_i.z, -4e4 * Rs * Rs * w * dt, 1e-12 * 4e4 * Rs * Rs * w * dt);
  }
  {
    const MarshallTwist law{};
    MarshallTwist::State s{};
    const TorqueOutput out = law.evaluate(kt, fn, s);
    // k_tw = ½ k_t a², a² = R* δ
    const double k_tw = 0.5 * 4e4 * Rs * kt.delta;
    EXPECT_NEAR(out.torque_i.z, -k_tw * w * dt, 1e-12 * k_tw * w * dt);
    EXPECT_NEAR(out.max_torque, 2.0 / 3.0 * 0.5 * std::sqrt(Rs * kt.delta) * fn.f_limit, 1e-15);
  }
}

// ---- expected verdict: viscous_torque is not passive for unequal radii ----------------------
// ω_i = ω t̂, ω_j = 2ω t̂ (tangential), centres fixed, radii 1:10 (a_i = 10 a_j): the torque
// −c (a_i − 2 a_j) ω t̂ on i works against ω_rel = −ω t̂ with power −(q_i·ω_rel) =
// −c (a_i − 2 a_j) ω² < 0, c = μ_r R* |F_n|: energy is fed into the pair. Equal radii: ≥ 0.
TEST(ViscousTorqueVerdict, FeedsEnergyIntoAPairOfUnequalRadii) {
  const ViscousTorque law{};
  for (const double ratio : {10.0, 1.0}) {
    Pair p;
    p.j = sphere({0, 0, 0}, 1e-3);
    p.i = sphere({(1e-3 * ratio + 1e-3 - 1e-6), 0, 0}, 1e-3 * ratio);
    const double w = 100.0;
    p.i.w = {0, w, 0};
    p.j.w = {0, 2 * w, 0};
    const auto k = p.kinematics(1e-6);
    LinearSpringDashpot::State ls{};
    const NormalOutput fn = LinearSpringDashpot{}.evaluate(k, ls);
    ViscousTorque::State s{};
    const TorqueOutput out = law.evaluate(k, fn, s);
    const double c = law.p.mu_r * k.R_star * std::abs(fn.f);
    const double expected = -c * (k.a_i - 2 * k.a_j) * w * w;
    EXPECT_NEAR(out.power_dissipated, expected, 1e-12 * std::abs(expected))
        << "ratio " << ratio << ": closed form " << expected << ", got " << out.power_dissipated;
    if (ratio > 2) {
      EXPECT_LT(out.power_dissipated, 0.0) << "expected verdict: energy created";
    } else {
      EXPECT_GE(out.power_dissipated, 0.0);
    }
    // the bodies' own bookkeeping agrees: power delivered to them = q_i·ω_i + q_j·ω_j
    EXPECT_NEAR(-(dot(out.torque_i, k.w_i) + dot(out.torque_j, k.w_j)), out.power_dissipated,
                1e-12 * std::abs(expected));
  }
}

// The same ledger with the dashpots on (dashpot ≈ 10 % of the limit, below the regime γ|v| > μ F_lim of the slider finding,
// normal_tangential_tests.cpp): with the trapezoidal booking the residual is only the dashpot's
// end-of-step velocity pairing, measured 3e-10 (luding_spring, second order: ratio 0.25 when
// halving Δt) and 1e-8 (epsd, first order) of the work; asserted: below 1e-6 of the work and
// converging at least at first order (the reset booking left 1e-2 here).
TEST(EnergyLedgerDamped, SpringLawsWithDashpotsCloseToFirstOrder) {
  auto check = [](const auto& law, const char* name) {
    const Ledger a = run_ledger(law, 2e-5, false), b = run_ledger(law, 1e-5, false);
    std::printf("[ledger damped] %-14s |W| %.4g J  residual %.4g / %.4g J (dt, dt/2)\n", name, a.work_abs,
                a.mismatch - a.defect, b.mismatch - b.defect);
    EXPECT_LE(std::abs(b.mismatch - b.defect), 0.6 * std::abs(a.mismatch - a.defect)) << name;
    EXPECT_LE(std::abs(a.mismatch - a.defect), 1e-6 * a.work_abs) << name;
  };
  check(LudingSpring{{4e4, 2.0, 0.1, 0.1}}, "luding_spring");
  check(Epsd{{0.1, 2.25, 0.3, 0.5, 0}}, "epsd");
  check(LudingTorsion{{4e4, 2.0, 0.1, 0.1}}, "luding_torsion");
  check(MarshallTwist{{4e4, 100.0, 0.5, 0}}, "marshall_twist");
}

// ---- 8. parameter validation over every field of every law --------------------------------
template <class L>
class AnyLaw : public ::testing::Test {};
TYPED_TEST_SUITE(AnyLaw, AllLawTypes, LawNames);

TYPED_TEST(AnyLaw, InvalidParametersThrowTheDocumentedMessage) {
  using L = TypeParam;
  using P = typename L::Params;
  EXPECT_NO_THROW(L{P{}}) << "defaults must be valid";
  for (const auto& f : P::fields()) {
    std::vector<double> bad = {std::nan(""), kInf, -kInf};
    if (f.flag) {
      bad.push_back(0.5);
      bad.push_back(2.0);
    } else {
      if (std::isfinite(f.lo)) bad.push_back(f.lo_open ? f.lo : f.lo - 1.0 - std::abs(f.lo));  // e.g. zero stiffness, negative
      if (std::isfinite(f.hi)) bad.push_back(f.hi + 1.0 + std::abs(f.hi));
    }
    for (const double v : bad) {
      P p{};
      p.*(f.member) = v;
      const std::string expected = "law '" + std::string(L::info.name) + "': parameter '" + std::string(f.name) +
                                   "' = " + format_number(v) + " is not allowed; allowed range " + describe_range(f) +
                                   " (" + std::string(f.unit) + ")";
      try {
        L law{p};
        (void)law;
        ADD_FAILURE() << "no error for " << f.name << " = " << v;
      } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()), expected);
      }
    }
  }
}


// ---- traits (traits.hpp) against the law's own evaluation ------------------------------------
// At a contact of two equal spheres (R = 1 mm, overlap 1e-6 m, linear k_n = 1e4 N/m), each law is
// built with its with_strength for μ_r = 0.1, k_r = 250 N/m, dashpots off, and one step of a slow
// spin of i alone (j at rest; a rolling spin for rolling laws, a twist about n for twisting laws)
// is evaluated from a fresh state. Asserted, from the law's TorqueOutput, not from its formula:
//  - a rolling law with a finite limit reports max_torque = μ_r R* F_n, the strength asked for
//    (1e-12 relative: every lever here is exact at this contact);
//  - a law of elastic–plastic response loads in stick at the angular stiffness it declares,
//    |q_i| = angular_stiffness × Δθ (1e-9 relative; the first step of a spring is exact);
//  - the parameters with_strength returns pass the law's validation (the constructor throws
//    otherwise).
TYPED_TEST(TorqueLaw, TraitsMatchTheLawsOwnEvaluation) {
  using L = TypeParam;
  const double R = 1e-3, delta = 1e-6, k_n = 1e4, dt = 1e-6, w = 1e-3;
  const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  Pair p;
  p.i = Body{{0, 0, 0}, {}, {}, R, m, 0.4 * m * R * R};
  p.j = Body{{-(2 * R - delta), 0, 0}, {}, {}, R, m, 0.4 * m * R * R};
  const LinearSpringDashpot normal{{k_n, 1.0}};
  LinearSpringDashpot::State ns{};
  const ContactKinematics k0 = p.kinematics(dt);
  const NormalOutput fn0 = normal.evaluate(k0, ns);
  StrengthTarget t;
  t.mu_r = 0.1;
  t.k_r = 250.0;
  t.omega_c = 1.0;
  t.mu = 0.5;
  t.k_t = 0.4 * k_n;
  ReferenceContact& c = t.contact;
  c.R_i = c.R_j = R;
  c.a_i = k0.a_i;
  c.R_star = k0.R_star;
  c.F_n = fn0.f;
  c.k_n = fn0.k_n;
  c.delta = k0.delta;
  c.I_r = k0.I_r;
  c.dimension = 3;
  const L law(L::with_strength(t));
  p.i.w = loading_spin<L>(k0.n, w);
  const ContactKinematics k = p.kinematics(dt);
  ns = {};
  const NormalOutput fn = normal.evaluate(k, ns);
  typename L::State s{};
  const TorqueOutput out = law.evaluate(k, fn, s);
  const double M_m = t.mu_r * k.R_star * fn.f;
  if (L::info.kind == LawKind::rolling && std::isfinite(out.max_torque) && out.max_torque > 0.0) {
    EXPECT_NEAR(out.max_torque, M_m, 1e-12 * M_m) << L::info.name;
  }
  if (L::expected.response == Response::elastic_plastic) {
    const double k_ang = law.angular_stiffness(c);
    ASSERT_GT(k_ang, 0.0) << L::info.name;
    ASSERT_LT(norm(out.torque_i), 0.5 * out.max_torque) << L::info.name << ": not in stick";
    EXPECT_NEAR(norm(out.torque_i), k_ang * w * dt, 1e-9 * k_ang * w * dt) << L::info.name;
  }
}

// ---- engine counterparts (traits.hpp EngineCounterpart, for_engine) --------------------------
// A law that states an engine counterpart is set up by for_engine from the engine's inputs (μ_r =
// 0.1, k_r = 250 N/m). What the race relies on, asserted from the law's TorqueOutput at the
// contact of TraitsMatchTheLawsOwnEvaluation: the engine's maximum torque μ_r R* F_n (1e-12
// relative) and its angular stiffness k_r R*² in stick (1e-9 relative, the first step of a spring).
TYPED_TEST(TorqueLaw, EngineCounterpartHasTheEnginesLimitAndStiffness) {
  using L = TypeParam;
  if constexpr (!requires { L::engine_counterparts; }) {
    GTEST_SKIP() << "twisting laws state no engine counterpart";
  } else if constexpr (L::engine_counterparts.size() == 0) {
    GTEST_SKIP() << L::info.name << " computes no engine's law";
  } else if constexpr (!requires(const EngineRolling& r) { L::for_engine(r); }) {
    GTEST_SKIP() << L::info.name << ": its engine law is a twisting law on the slider's inputs (no rolling limit to check)";
  } else {
    const double R = 1e-3, delta = 1e-6, k_n = 1e4, dt = 1e-6, w = 1e-3;
    const double m = 2500 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
    Pair p;
    p.i = Body{{0, 0, 0}, {}, {}, R, m, 0.4 * m * R * R};
    p.j = Body{{-(2 * R - delta), 0, 0}, {}, {}, R, m, 0.4 * m * R * R};
    const LinearSpringDashpot normal{{k_n, 1.0}};
    LinearSpringDashpot::State ns{};
    const ContactKinematics k0 = p.kinematics(dt);
    const NormalOutput fn0 = normal.evaluate(k0, ns);
    const EngineRolling e{0.1, 250.0, fn0.k_n};
    const L law(L::for_engine(e));
    p.i.w = loading_spin<L>(k0.n, w);
    const ContactKinematics k = p.kinematics(dt);
    ns = {};
    const NormalOutput fn = normal.evaluate(k, ns);
    typename L::State s{};
    const TorqueOutput out = law.evaluate(k, fn, s);
    const double M_m = e.mu_r * k.R_star * fn.f;
    EXPECT_NEAR(out.max_torque, M_m, 1e-12 * M_m) << L::info.name;
    if (L::expected.response != Response::elastic_plastic) return;  // no spring (LIGGGHTS cdt): no stiffness to check
    const double k_ang = e.k_r * k.R_star * k.R_star;
    ASSERT_LT(norm(out.torque_i), 0.5 * out.max_torque) << L::info.name << ": not in stick";
    EXPECT_NEAR(norm(out.torque_i), k_ang * w * dt, 1e-9 * k_ang * w * dt) << L::info.name;
  }
}

}  // namespace
}  // namespace rollbench::test
