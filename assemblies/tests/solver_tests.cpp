// rollbench — assembly solver tests (ctest label `assemblies`): bad input, integrator order,
// momentum and energy bookkeeping, Lees–Edwards images, thread-count independence, exact
// restart, and (label `slow`) the quasi-static stress ratio of sheared frictional disks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>

#include "../src/any_law.hpp"
#include "../src/driver.hpp"
#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/util/particle.hpp"

using namespace rollbench;
using namespace rollbench::assemblies;

namespace {

std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rollbench_solver_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Soft-ish grains so that the tests stay short: κ = k_n/(P d^(dim−2)) = 1e3.
ModelSpec test_model(const std::string& rolling = "none", double mu = 0.4) {
  ModelSpec m;
  m.normal_params = {{"k_n", 1e3}, {"e", 0.5}};
  m.tangential_params = {{"k_t", 500.0}, {"mu_s", mu}, {"mu_d", mu}};
  m.rolling = rolling;
  if (rolling == "luding_spring") m.rolling_params = {{"k_r", 250.0}, {"mu_r_s", 0.1}, {"mu_r_d", 0.1}};
  return m;
}

PrepConfig test_prep(int dim, int n, Boundary b) {
  PrepConfig c;
  c.dim = dim;
  c.n = n;
  c.r_min = 0.8e-3;
  c.r_max = 1.2e-3;
  c.density = 2500;
  c.boundary = b;
  c.model = test_model();
  // 2D: P in N/m, κ = k_n/P = 1e3; 3D: P in Pa, κ = k_n/(P d) = 1e3 at d = 2 mm
  c.pressure = dim == 2 ? 1.0 : 500.0;
  c.prep_friction = 0.0;
  c.seed = 7;
  return c;
}

const Sample& sample_2d() {
  static const Sample s = prepare_sample(test_prep(2, 200, Boundary::lees_edwards));
  return s;
}
const Sample& sample_3d() {
  static const Sample s = prepare_sample(test_prep(3, 400, Boundary::lees_edwards));
  return s;
}
const Sample& sample_3d_walls() {
  static const Sample s = [] {
    auto c = test_prep(3, 400, Boundary::walls);
    c.aspect = {1.0, 1.0, 1.5};
    return prepare_sample(c);
  }();
  return s;
}

CaseConfig test_case(Boundary b, const std::string& rolling = "none") {
  CaseConfig c;
  c.boundary = b;
  c.inertial_number = 1e-2;
  c.strain_end = 0.05;
  c.output_interval = 0.01;
  c.model = test_model(rolling);
  return c;
}

bool rows_identical(const std::vector<CurveRow>& a, const std::vector<CurveRow>& b) {
  if (a.size() != b.size()) return false;
  return std::memcmp(a.data(), b.data(), a.size() * sizeof(CurveRow)) == 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Bad input: a clear error before any work, naming the field and value.

TEST(AssembliesBadInput, NonPositiveRadius) {
  auto c = test_prep(2, 50, Boundary::lees_edwards);
  c.r_min = -1e-3;
  try { prepare_sample(c); FAIL() << "no error"; }
  catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("'r_min' = -0.001"), std::string::npos) << e.what(); }
  Sample s = sample_2d();
  s.radius[3] = 0.0;
  try { s.validate(); FAIL() << "no error"; }
  catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("radius 0"), std::string::npos) << e.what(); }
}

TEST(AssembliesBadInput, OverlappingParticles) {
  Sample s = sample_2d();
  s.x[1] = s.x[0] + Vec3{0.5 * s.radius[0], 0, 0};  // deep overlap
  try { s.validate(); FAIL() << "no error"; }
  catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("overlap by"), std::string::npos) << e.what(); }
  EXPECT_THROW(run_case(s, test_case(Boundary::lees_edwards)), InputError);
}

TEST(AssembliesBadInput, UnreachableVolumeFraction) {
  auto c = test_prep(3, 50, Boundary::lees_edwards);
  c.insertion_volume_fraction = 0.5;  // above the 3D RSA limit 0.38
  EXPECT_THROW(prepare_sample(c), InputError);
  c.insertion_volume_fraction = 0.2;
  c.target_volume_fraction = 0.8;  // above the densest packing 0.7405
  try { prepare_sample(c); FAIL() << "no error"; }
  catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("'target_volume_fraction' = 0.8"), std::string::npos) << e.what(); }
}

TEST(AssembliesBadInput, UnknownLawAndParameter) {
  auto c = test_case(Boundary::lees_edwards);
  c.model.rolling = "no_such_law";
  try { run_case(sample_2d(), c); FAIL() << "no error"; }
  catch (const ParameterError& e) { EXPECT_NE(std::string(e.what()).find("no_such_law"), std::string::npos) << e.what(); }
  c = test_case(Boundary::lees_edwards);
  c.model.normal_params["k_nn"] = 1;
  EXPECT_THROW(run_case(sample_2d(), c), ParameterError);
}

TEST(AssembliesBadInput, TimeStepAboveStability) {
  const auto& s = sample_2d();
  auto c = test_case(Boundary::lees_edwards);
  const auto ts = time_step_info(s, c.model.make(), s.pressure, c.dt_factor);
  EXPECT_LT(ts.dt_default, ts.dt_stable);
  c.dt = 1.5 * ts.dt_stable;
  try { run_case(s, c); FAIL() << "no error"; }
  catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("stability estimate"), std::string::npos) << e.what(); }
  c.dt = 0.5 * ts.dt_stable;
  EXPECT_NO_THROW(run_case(s, c));
}

TEST(AssembliesBadInput, BoundaryMismatchAndRates) {
  auto c = test_case(Boundary::walls);
  EXPECT_THROW(run_case(sample_2d(), c), InputError);
  c = test_case(Boundary::lees_edwards);
  c.shear_rate = 1.0;  // and inertial_number > 0: both given
  EXPECT_THROW(run_case(sample_2d(), c), InputError);
}

// ---------------------------------------------------------------------------------------------
// Integrator order on a two-body case: two spinning spheres (disks) of radii 1 and 1.5 mm that
// start overlapping (δ0 = 0.1 mm) and move and spin obliquely, linear spring without damping.
// The state after 0.4 t_c (before the pair can separate, so the forces stay smooth: no onset or
// release kink) at Δt = t_c/20, /40, /80 against a Δt = t_c/1280 reference; order fitted from
// the first and third errors.
// (a) frictionless: position-dependent forces only, velocity Verlet is second order: [1.8, 2.2];
// (b) sticking tangential spring (μ = 1e6): the spring integrates ξ += v_t Δt with the half-step
//     velocity but the end-of-step normal and lever arms (the standard DEM scheme, as in LAMMPS's
//     fix nve/sphere with pair granular), an O(Δt) error per unit time in ξ: first order,
//     [0.8, 1.3]. This is measured, not assumed: the scheme is second order in translation under
//     elastic normal forces and first order wherever an incremental spring (tangential, rolling)
//     is loaded.
namespace {
template <int DIM, class Model>
std::array<double, 12> two_body_final(const Model& model, double dt, double t_end) {
  rollbench::assemblies::detail::Engine<DIM, Model> e;
  e.model = model;
  e.setup = {DIM, Boundary::lees_edwards, dt, 0.2e-3, 1};
  Sample s;
  s.dim = DIM;
  s.lo = {0, 0, 0};
  s.hi = {0.02, 0.02, DIM == 3 ? 0.02 : 0.0};
  s.id = {1, 2};
  s.radius = {1e-3, 1.5e-3};
  s.density = {2500, 2500};
  // |x2 − x1| = 2.4 mm = R1 + R2 − 0.1 mm
  const Vec3 nn = DIM == 3 ? Vec3{0.9, 0.3, std::sqrt(1 - 0.81 - 0.09)} : Vec3{0.96, 0.28, 0.0};
  s.x = {{0.008, 0.010, DIM == 3 ? 0.010 : 0.0}, Vec3{0.008, 0.010, DIM == 3 ? 0.010 : 0.0} + 2.4e-3 * nn};
  s.v = {{0.05, 0.0, 0.0}, {-0.02, 0.01, 0.0}};
  s.w = {{0, 0, 20.0}, {DIM == 3 ? 5.0 : 0.0, DIM == 3 ? -3.0 : 0.0, -10.0}};
  e.load(s);
  e.start();
  const auto n = static_cast<std::int64_t>(std::llround(t_end / dt));
  for (std::int64_t k = 0; k < n; ++k) e.template step<false>();
  std::array<double, 12> out{};
  for (std::size_t p = 0; p < 2; ++p) {
    const auto q = static_cast<std::size_t>(e.id[p] - 1);
    const Vec3 v = e.v_full(p), w = e.w_full(p);
    out[6 * q + 0] = v.x; out[6 * q + 1] = v.y; out[6 * q + 2] = v.z;
    out[6 * q + 3] = w.x * 1e-3; out[6 * q + 4] = w.y * 1e-3; out[6 * q + 5] = w.z * 1e-3;  // R ω, m/s scale
  }
  return out;
}
double dist(const std::array<double, 12>& a, const std::array<double, 12>& b) {
  double s = 0;
  for (int k = 0; k < 12; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}
}  // namespace

TEST(AssembliesIntegrator, OrderOnTwoBodyContact) {
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
  const double m1 = particle_mass_inertia(3, 1e-3, 2500).mass;
  const double t_c = kPi * std::sqrt(m1 / 1e3);
  const double t_end = 0.4 * t_c;
  const double dt0 = t_c / 20;
  for (double mu : {0.0, 1e6}) {
    const M model{LinearSpringDashpot({1e3, 1.0}), TangentialSpringDashpotSlider({500.0, 0.0, mu, mu, 0.0}), NoRolling{},
                  NoTwisting{}};
    const double lo = mu == 0 ? 1.8 : 0.8, hi = mu == 0 ? 2.2 : 1.3;
    for (int dim : {2, 3}) {
      auto run = [&](double dt) { return dim == 2 ? two_body_final<2>(model, dt, t_end) : two_body_final<3>(model, dt, t_end); };
      const auto ref = run(dt0 / 64);
      const double e1 = dist(run(dt0), ref), e2 = dist(run(dt0 / 2), ref), e3 = dist(run(dt0 / 4), ref);
      const double p = std::log2(e1 / e3) / 2.0;  // e ∝ Δt^p
      std::printf("[integrator %dD mu=%g] error at dt, dt/2, dt/4: %.3e %.3e %.3e; fitted order %.3f (expected [%.1f, %.1f])\n",
                  dim, mu, e1, e2, e3, p, lo, hi);
      EXPECT_GT(e1, 0.0);
      EXPECT_GE(p, lo) << "fitted order " << p;
      EXPECT_LE(p, hi) << "fitted order " << p;
    }
  }
}

// Head-on, frictionless, undamped, equal spheres: velocities are exchanged exactly (closed form);
// the discrete error is O(Δt²) with a constant of order one: at Δt = t_c/50 the relative error of
// the exchanged velocity is below (Δt/t_c)² · 10 = 4e-3.
TEST(AssembliesIntegrator, HeadOnVelocityExchange) {
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
  const M model{LinearSpringDashpot({1e3, 1.0}), TangentialSpringDashpotSlider({500.0, 0.0, 0.0, 0.0, 0.0}), NoRolling{},
                NoTwisting{}};
  rollbench::assemblies::detail::Engine<3, M> e;
  const double m = particle_mass_inertia(3, 1e-3, 2500).mass;
  const double t_c = kPi * std::sqrt(m / 1e3);
  e.model = model;
  e.setup = {3, Boundary::lees_edwards, t_c / 50, 0.2e-3, 1};
  Sample s;
  s.dim = 3;
  s.hi = {0.02, 0.02, 0.02};
  s.id = {1, 2};
  s.radius = {1e-3, 1e-3};
  s.density = {2500, 2500};
  s.x = {{0.008, 0.01, 0.01}, {0.0105, 0.01, 0.01}};
  s.v = {{0.1, 0, 0}, {0, 0, 0}};
  s.w = {{}, {}};
  e.load(s);
  e.start();
  for (int k = 0; k < 2000; ++k) e.step<false>();
  const std::size_t a = e.id[0] == 1 ? 0 : 1, b = 1 - a;
  const double err_a = std::abs(e.v_full(a).x - 0.0) / 0.1, err_b = std::abs(e.v_full(b).x - 0.1) / 0.1;
  std::printf("[head-on] v1' = %.6e (ref 0), v2' = %.6e (ref 0.1); rel. errors %.2e %.2e\n", e.v_full(a).x, e.v_full(b).x, err_a, err_b);
  EXPECT_LT(err_a, 4e-3);
  EXPECT_LT(err_b, 4e-3);
}

// ---------------------------------------------------------------------------------------------
// Momentum: pair forces are equal and opposite, so in a periodic box without imposed shear the
// total momentum is conserved to round-off (relative 1e-12 of Σ m|v| over 2000 steps).
TEST(AssembliesBookkeeping, MomentumConservedInPeriodicBox) {
  const Sample& s0 = sample_2d();
  const ModelChoice mc = test_model("luding_spring").make();
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, LudingSpring, NoTwisting>;
  const M model{std::get<LinearSpringDashpot>(mc.normal), std::get<TangentialSpringDashpotSlider>(mc.tangential),
                std::get<LudingSpring>(mc.rolling), NoTwisting{}};
  {
    rollbench::assemblies::detail::Engine<2, M> e;
    e.model = model;
    const auto ts = time_step_info(s0, mc, s0.pressure, 0.02);
    e.setup = {2, Boundary::lees_edwards, ts.dt_default, 0.1 * s0.mean_diameter(), 1};
    Sample s = s0;
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (auto& v : s.v) v = {0.05 * u(g), 0.05 * u(g), 0};
    for (auto& w : s.w) w = {0, 0, 50 * u(g)};
    e.load(s);
    e.start();
    auto momentum = [&](double& scale) {
      Vec3 p{};
      scale = 0;
      for (std::size_t k = 0; k < e.n(); ++k) { p += e.m[k] * e.v_full(k); scale += e.m[k] * norm(e.v_full(k)); }
      return p;
    };
    double sc0;
    const Vec3 p0 = momentum(sc0);
    for (int k = 0; k < 2000; ++k) e.template step<false>();
    double sc1;
    const Vec3 p1 = momentum(sc1);
    std::printf("[momentum] |P1 − P0| = %.3e, scale Σ m|v| = %.3e, rebuilds %lld\n", norm(p1 - p0), sc0, static_cast<long long>(e.rebuilds));
    EXPECT_LT(norm(p1 - p0), 1e-12 * sc0);
    EXPECT_GT(e.rebuilds, 1);
  }
}

// Energy ledger of docs/battery.md §C over sheared assemblies (2D LE, 3D LE, 3D walls):
// E_kin + E_stored + E_dissipated − E_0 − W_boundary, relative to the largest term.
// (a) Contacts that never reach a Coulomb or rolling limit (μ = μ_r = 10): every channel's
//     accounting is exact but for the time discretisation (boundary work by the rectangle rule
//     on end-of-step forces, dashpots on half-step velocities): measured 1.5e-3 at Δt = t_c/50,
//     1.8e-4 at t_c/200; asserted below 5e-3.
// (b) With sliding (μ = 0.4) the slider of law.hpp books, on every slipping step, the energy of
//     the trial spring ½ k |v Δt|² that no force ever put in (its own header: "first order in
//     Δt"); the residual is then first order in Δt: asserted to fall by more than 2.5× when Δt
//     is divided by 4 (a finding reported to the laws owner, not hidden by a loose tolerance).
TEST(AssembliesBookkeeping, EnergyLedgerClosesWithoutSlip) {
  struct Case { const Sample* s; Boundary b; const char* rolling; };
  for (const Case& k : {Case{&sample_2d(), Boundary::lees_edwards, "luding_spring"}, Case{&sample_3d(), Boundary::lees_edwards, "none"},
                        Case{&sample_3d_walls(), Boundary::walls, "luding_spring"}}) {
    auto c = test_case(k.b, k.rolling);
    c.control = Control::constant_volume;
    c.model.tangential_params["mu_s"] = c.model.tangential_params["mu_d"] = 10.0;
    if (c.model.rolling == "luding_spring") c.model.rolling_params["mu_r_s"] = c.model.rolling_params["mu_r_d"] = 10.0;
    c.strain_end = 0.05;
    const CaseResult r = run_case(*k.s, c);
    ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
    const auto& last = r.rows.back();
    const double D = last.dissipated_normal + last.dissipated_tangential + last.dissipated_rolling + last.dissipated_twisting;
    std::printf("[ledger no-slip %dD %s %s] max |residual| %.3e (tolerance 5e-3); W_ext %.3e J, dissipated %.3e J, Z %.2f\n",
                k.s->dim, to_string(k.b).c_str(), k.rolling, r.max_ledger_residual, last.external_work, D, last.coordination);
    EXPECT_TRUE(r.ledger_closed);
    EXPECT_LT(r.max_ledger_residual, 5e-3);
    EXPECT_GT(D, 0.0);
    EXPECT_GT(last.external_work, 0.0);  // shearing works on the assembly
  }
}

TEST(AssembliesBookkeeping, EnergyLedgerWithSlipConvergesFirstOrder) {
  auto c = test_case(Boundary::lees_edwards, "none");
  c.control = Control::constant_volume;
  c.strain_end = 0.05;
  const CaseResult r1 = run_case(sample_2d(), c);
  c.dt_factor /= 4;
  const CaseResult r4 = run_case(sample_2d(), c);
  std::printf("[ledger slip 2D] max |residual| at t_c/50: %.3e, at t_c/200: %.3e (ratio %.2f, first order: 4)\n",
              r1.max_ledger_residual, r4.max_ledger_residual, r1.max_ledger_residual / r4.max_ledger_residual);
  EXPECT_GT(r1.max_ledger_residual / r4.max_ledger_residual, 2.5);
}

// ---------------------------------------------------------------------------------------------
// The stress servo holds σ_gg of a dense, dilating sample (issue 9; bands as the sweep's,
// report.hpp: block means over the steady window within ±2 %, bin means of 0.02 strain through
// the peak within ±5 %). The sample (frictionless preparation, φ ≈ 0.84) is sheared at I = 0.01
// with μ = 0.4 and rolling resistance — it dilates by ε_v > 1 % — with the default
// proportional–integral servo. The earlier proportional servo (τ_s = 10 t_k, no integral), run on
// the same case, must leave the band: it lags a dilating sample by κ τ_s ψ γ̇.
namespace {
struct ServoBands {
  double steady_dev = 0, peak_dev = 0, ev_end = 0;
};
ServoBands servo_bands(const CaseResult& r, double steady_from) {
  ServoBands b;
  auto mean_over = [&](double a0, double a1) {
    double s = 0;
    int n = 0;
    for (const auto& row : r.rows)
      if (row.gamma > a0 + 1e-12 && row.gamma <= a1 + 1e-12) s += row.normal_stress_g / row.normal_stress_target, ++n;
    return n ? s / n : std::nan("");
  };
  const double end = r.rows.back().gamma;
  for (int k = 0; k < 3; ++k) {
    const double w = (end - steady_from) / 3;
    b.steady_dev = std::max(b.steady_dev, std::abs(mean_over(steady_from + k * w, steady_from + (k + 1) * w) - 1));
  }
  for (double a0 = 0; a0 < steady_from - 1e-12; a0 += 0.02) b.peak_dev = std::max(b.peak_dev, std::abs(mean_over(a0, a0 + 0.02) - 1));
  b.ev_end = r.rows.back().volumetric_strain;
  return b;
}
}  // namespace

TEST(AssembliesServo, HoldsNormalStressOfDenseDilatingSample) {
  auto c = test_case(Boundary::lees_edwards, "luding_spring");
  c.inertial_number = 1e-2;
  c.strain_end = 0.2;
  c.output_interval = 0.002;
  const CaseResult pi = run_case(sample_2d(), c);
  ASSERT_EQ(pi.status, CaseStatus::ok) << pi.message;
  const ServoBands b = servo_bands(pi, 0.1);
  // the earlier servo: proportional only, τ_s = 10 sqrt(m̄/k_n)
  double m_mean = 0;
  for (std::size_t p = 0; p < sample_2d().size(); ++p)
    m_mean += particle_mass_inertia(2, sample_2d().radius[p], sample_2d().density[p]).mass;
  m_mean /= static_cast<double>(sample_2d().size());
  auto cp = c;
  cp.servo_integral = 0;
  cp.servo_time = 10 * std::sqrt(m_mean / 1e3);
  const ServoBands bp = servo_bands(run_case(sample_2d(), cp), 0.1);
  std::printf("[servo] PI: steady %.2f %%, peak %.2f %%, eps_v %.4f | proportional 10 t_k: steady %.2f %%, peak %.2f %%\n",
              100 * b.steady_dev, 100 * b.peak_dev, b.ev_end, 100 * bp.steady_dev, 100 * bp.peak_dev);
  EXPECT_GT(b.ev_end, 0.01) << "the sample must dilate for the test to mean anything";
  EXPECT_LE(b.steady_dev, 0.02);
  EXPECT_LE(b.peak_dev, 0.05);
  EXPECT_GT(std::max(bp.steady_dev / 0.02, bp.peak_dev / 0.05), 1.0) << "the proportional servo should have lagged";
}

// The servo's affine remaps change every overlap at zero relative velocity: the boundary work of
// the elastic normal forces reaches the normal springs, that of the normal dashpots and the
// tangential forces reaches nothing the ledger holds (integrator.hpp stretch_axis). Booked apart
// (remap_work), the ledger of a servo-controlled dense sample closes within the default
// tolerance at both quick rates. Measured: the earlier booking of all of σ_gg dV as external
// work left it open on every servo case; booking the tangential share apart but the dashpots'
// with the springs' left I = 0.01 at 0.0119 (and every dense quick case at I = 0.01 open,
// 0.015–0.027); this booking, with the rows taken before the stretch (run_impl.hpp), 0.0001
// (I = 5e-4) and 0.0013 (I = 0.01).
TEST(AssembliesLedger, ServoRemapWorkThatReachesNoSpringIsBookedApart) {
  for (const double I : {5e-4, 1e-2}) {
    auto c = test_case(Boundary::lees_edwards, "luding_spring");
    c.inertial_number = I;
    c.strain_end = 0.1;
    c.output_interval = 0.002;
    const CaseResult r = run_case(sample_2d(), c);
    ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
    double scale = 1e-300;
    const auto& r0 = r.rows.front();
    const double E0 = r0.kinetic_translational + r0.kinetic_rotational + r0.stored_normal + r0.stored_tangential +
                      r0.stored_rolling + r0.stored_twisting;
    for (const auto& row : r.rows) {
      const double E = row.kinetic_translational + row.kinetic_rotational + row.stored_normal + row.stored_tangential +
                       row.stored_rolling + row.stored_twisting;
      const double D = row.dissipated_normal + row.dissipated_tangential + row.dissipated_rolling + row.dissipated_twisting;
      scale = std::max({scale, std::abs(E0), std::abs(E), D, std::abs(row.external_work)});
    }
    const double remap = r.rows.back().remap_work;
    std::printf("[ledger servo] I = %.0e: max residual %.4f, remap work booked apart %.4f of the scale\n", I,
                r.max_ledger_residual, remap / scale);
    EXPECT_LE(r.max_ledger_residual, 1e-2) << "I = " << I;
    if (I < 1e-3) {
      // the term booked apart is the dominant defect the earlier booking had: > 3× what is left
      EXPECT_GT(std::abs(remap) / scale, 3 * r.max_ledger_residual) << "the remap work must matter for this test to mean anything";
    }
  }
}

// The ledger flag separates a law's defect from the scheme: Iwashita–Oda's spring K_r = 2 r N J_n
// follows the normal force, so its stored energy M²/(2K_r) changes when N does, with no work
// done (the battery's normal-cycling and energy_ss records: energy created). In the same
// servo-controlled dense sample where M5 closes its ledger, Iwashita–Oda's stays open by far
// more than the tolerance. Measured in the quick sweep: Iwashita–Oda 0.09–0.27 in 8 of 8 cases,
// the seven compared laws ≤ 0.0032 in 56 of 56.
TEST(AssembliesLedger, FlagFiresOnALawThatCreatesEnergyNotOnTheScheme) {
  double res_m5 = 0, res_io = 0;
  for (const char* law : {"luding_spring", "iwashita_oda"}) {
    auto c = test_case(Boundary::lees_edwards, law);
    c.inertial_number = 5e-4;
    c.strain_end = 0.1;
    c.output_interval = 0.002;
    const CaseResult r = run_case(sample_2d(), c);
    ASSERT_EQ(r.status, CaseStatus::ok) << law << ": " << r.message;
    std::printf("[ledger flag] %s: max residual %.4f (tolerance %.2g), closed %d\n", law, r.max_ledger_residual,
                c.ledger_tolerance, r.ledger_closed ? 1 : 0);
    (std::string(law) == "luding_spring" ? res_m5 : res_io) = r.max_ledger_residual;
    EXPECT_EQ(r.ledger_closed, std::string(law) == "luding_spring") << law;
  }
  EXPECT_GT(res_io, 3 * 1e-2) << "the defect should stand well clear of the tolerance";
  EXPECT_LT(res_m5, 1e-2);
}

// Net torques on the particles (M1) make the Love–Weber stress asymmetric: the shear stress the
// boundary works against is σ_xg, and W_ext = ∫ γ̇ V (−σ_xg) dt must hold for it, not for σ_gx.
TEST(AssembliesStress, AsymmetricStressOfModel1AndTheComponentTheBoundaryWorksAgainst) {
  auto c = test_case(Boundary::lees_edwards, "spin_torque_total_force");
  c.model.rolling_params = {{"mu_r", 0.3}};
  c.control = Control::constant_volume;
  c.strain_end = 0.05;
  c.output_interval = 0.0005;
  const CaseResult r = run_case(sample_2d(), c);
  ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
  double asym = 0, scale = 0, w_xg = 0, w_gx = 0;
  for (std::size_t k = 1; k < r.rows.size(); ++k) {
    const auto& a = r.rows[k - 1];
    const auto& b = r.rows[k];
    asym = std::max(asym, std::abs(b.shear_stress - b.shear_stress_gx));
    scale = std::max(scale, std::abs(b.shear_stress));
    // the volume is constant; trapezoidal in time of γ̇ V τ
    const double V = sample_2d().solid_volume() / b.solid_fraction;
    w_xg += 0.5 * (a.shear_stress + b.shear_stress) * V * (b.gamma - a.gamma);
    w_gx += 0.5 * (a.shear_stress_gx + b.shear_stress_gx) * V * (b.gamma - a.gamma);
  }
  const double W = r.rows.back().external_work - r.rows.front().external_work;
  std::printf("[stress M1] max |tau_xg - tau_gx| %.3g of max |tau| %.3g; W_ext %.4g J, int tau_xg %.4g, int tau_gx %.4g\n",
              asym, scale, W, w_xg, w_gx);
  EXPECT_GT(asym, 0.05 * scale) << "M1's net torques should make the stress visibly asymmetric";
  EXPECT_NEAR(w_xg, W, 0.03 * std::abs(W));
  EXPECT_GT(std::abs(w_gx - W), 2 * std::abs(w_xg - W));
}

// ---------------------------------------------------------------------------------------------
// Lees–Edwards images: (1) the cell-list neighbour search finds exactly the pairs a brute-force
// minimum-image search with the LE offset finds, for random offsets; (2) a pair touching across
// the g boundary gets the same force as the same pair moved into the interior with j's image
// position and velocity (x + offset, v_x + γ̇ L_g).
TEST(AssembliesLeesEdwards, NeighbourSearchMatchesBruteForce) {
  const Sample& s0 = sample_3d();
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
  for (double frac : {0.0, 0.137, 0.5, 0.871}) {
    rollbench::assemblies::detail::Engine<3, M> e;
    e.setup = {3, Boundary::lees_edwards, 1e-6, 0.1 * s0.mean_diameter(), 1};
    e.load(s0);
    e.lees_offset = frac * e.L[0];
    e.rebuild();
    std::set<std::pair<std::int64_t, std::int64_t>> cell, brute;
    for (std::size_t k = 0; k < e.pi.size(); ++k) cell.insert({e.id[e.pi[k]], e.id[e.pj[k]]});
    for (std::size_t a = 0; a < e.n(); ++a)
      for (std::size_t b = a + 1; b < e.n(); ++b) {
        int sh;
        const Vec3 d = e.separation(e.x[a], e.x[b], sh);
        const double rc = e.R[a] + e.R[b] + e.setup.skin;
        if (norm2(d) < rc * rc) brute.insert({std::min(e.id[a], e.id[b]), std::max(e.id[a], e.id[b])});
      }
    EXPECT_EQ(cell.size(), e.pi.size()) << "duplicate pairs at offset fraction " << frac;
    EXPECT_EQ(cell, brute) << "cell list " << cell.size() << " pairs, brute force " << brute.size() << " at offset fraction " << frac;
  }
}

TEST(AssembliesLeesEdwards, ImageForceEqualsInteriorForce) {
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
  const M model{LinearSpringDashpot({1e3, 0.5}), TangentialSpringDashpotSlider({500.0, 0.0, 0.4, 0.4, 0.0}), NoRolling{}, NoTwisting{}};
  const double L = 0.02, off = 0.0073, gdot = 3.0;
  auto force_on_1 = [&](bool across) {
    rollbench::assemblies::detail::Engine<3, M> e;
    e.model = model;
    e.setup = {3, Boundary::lees_edwards, 1e-5, 0.2e-3, 1};
    Sample s;
    s.dim = 3;
    s.hi = {L, L, L};
    s.id = {1, 2};
    s.radius = {1e-3, 1e-3};
    s.density = {2500, 2500};
    // particle 1 near the top; particle 2 near the bottom, its image above the top at x + off
    const Vec3 x1{0.0100, 0.0100, L - 0.0006};
    const Vec3 x2_img{0.0105, 0.0101, L + 0.0012};
    const Vec3 v1{0.01, 0.0, 0.0}, v2_img{0.01 + gdot * L - 0.02, 0.0, -0.01};
    if (across) {
      s.x = {x1, {x2_img.x - off, x2_img.y, x2_img.z - L}};
      s.v = {v1, {v2_img.x - gdot * L, v2_img.y, v2_img.z}};
    } else {
      const Vec3 shift{0, 0, -0.5 * L};
      s.x = {x1 + shift, x2_img + shift};
      s.v = {v1, v2_img};
    }
    s.w = {{0, 10, 0}, {0, -5, 3}};
    e.load(s);
    e.shear_rate = gdot;
    e.lees_offset = off;
    e.rebuild();
    e.template compute_forces<true>();
    const std::size_t a = e.id[0] == 1 ? 0 : 1;
    return std::pair{e.f[a], e.last.n_contacts};
  };
  const auto [fa, na] = force_on_1(true);
  const auto [fi, ni] = force_on_1(false);
  std::printf("[LE image] across: (%.9e %.9e %.9e), interior: (%.9e %.9e %.9e)\n", fa.x, fa.y, fa.z, fi.x, fi.y, fi.z);
  EXPECT_EQ(na, 1.0);
  EXPECT_EQ(ni, 1.0);
  EXPECT_GT(norm(fi), 0.0);
  // same geometry up to the rounding of the image shift: relative 1e-9
  EXPECT_LT(norm(fa - fi), 1e-9 * norm(fi)) << "force across the LE boundary differs from the interior one";
}

// ---------------------------------------------------------------------------------------------
// The engine's windowed, vectorised contact loop (separations, compaction, the law code over
// chunks, scatter) against a plain loop over the pair list that evaluates each touching pair
// with the same law code and scatters it in pair order. Expected: identical bits for forces,
// torques and histories — the same IEEE operations in the same order (no FMA contraction), so
// any difference means the chunking, a lane, an epilogue or the scatter changed a result. This
// file is compiled with the solver library's flags, so the engine's loop is vectorised here too.
// Sheared Lees–Edwards assembly (LE images with s = ±1 included), several windows of 128 pairs
// and part-filled chunks, 60 steps with rolling and sliding history.
namespace {

template <int DIM, class M>
void expect_windowed_loop_equals_plain_loop(const M& model, const Sample& s0, double dt, const char* label) {
  constexpr int G = DIM - 1;
  rollbench::assemblies::detail::Engine<DIM, M> e;
  e.model = model;
  e.setup = {DIM, Boundary::lees_edwards, dt, 0.1 * s0.mean_diameter(), 1};
  e.load(s0);
  e.shear_rate = 20.0;
  e.start();
  std::size_t compared = 0, touching_seen = 0;
  for (int step = 0; step < 60; ++step) {
    // the state the step's force computation starts from
    bool bad = false;
    e.kick_drift(1.0, true, e.shear_rate * e.setup.dt, bad);
    ASSERT_FALSE(bad) << label;
    e.lees_offset += e.shear_rate * e.L[G] * e.setup.dt;
    e.lees_offset -= e.L[0] * std::floor(e.lees_offset / e.L[0]);
    if (step % 20 == 0) e.rebuild();
    auto hist = e.hist;
    auto touch = e.touch;
    // plain reference loop
    std::vector<Vec3> f(e.n()), t(e.n());
    const double V = e.shear_rate * e.L[G], Lx = e.L[0], Ly = e.L[1], Lg = e.L[G];
    const double iLx = 1.0 / Lx, iLy = 1.0 / Ly;
    for (std::size_t k = 0; k < e.pi.size(); ++k) {
      const std::int32_t i = e.pi[k], j = e.pj[k];
      double d[3] = {e.x[i].x - e.x[j].x, e.x[i].y - e.x[j].y, e.x[i].z - e.x[j].z};
      const double sh = d[G] > 0.5 * Lg ? 1.0 : (d[G] < -0.5 * Lg ? -1.0 : 0.0);
      d[G] -= sh * Lg;
      d[0] -= sh * e.lees_offset;
      d[0] -= Lx * std::nearbyint(d[0] * iLx);
      if (DIM == 3) d[1] -= Ly * std::nearbyint(d[1] * iLy);
      const double sr = e.R[i] + e.R[j];
      if (!(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < sr * sr)) {
        if (touch[k]) { hist[k] = typename M::State{}; touch[k] = 0; }
        continue;
      }
      touch[k] = 1;
      ++touching_seen;
      const Body bi{{d[0], d[1], d[2]}, e.v[i], e.w[i], e.R[i], e.m[i], e.I[i]};
      const Body bj{{0.0, 0.0, 0.0}, {e.v[j].x + sh * V, e.v[j].y, e.v[j].z}, e.w[j], e.R[j], e.m[j], e.I[j]};
      ContactGeometry geo = sphere_sphere_geometry(bi, bj);
      ContactKinematics kin = make_kinematics(geo, bi, bj, e.setup.dt);
      ContactOutput out = model.evaluate(kin, hist[k]);
      f[i] += out.force_i; f[j] -= out.force_i;
      t[i] += out.torque_i; t[j] += out.torque_j;
    }
    e.template compute_forces<false>();
    ASSERT_EQ(std::memcmp(e.f.data(), f.data(), f.size() * sizeof(Vec3)), 0) << label << ": forces differ at step " << step;
    ASSERT_EQ(std::memcmp(e.t.data(), t.data(), t.size() * sizeof(Vec3)), 0) << label << ": torques differ at step " << step;
    ASSERT_EQ(e.touch, touch) << label << ": touch flags differ at step " << step;
    for (std::size_t k = 0; k < hist.size(); ++k)
      ASSERT_EQ(std::memcmp(&e.hist[k], &hist[k], sizeof(typename M::State)), 0)
          << label << ": history of pair " << k << " differs at step " << step;
    compared += e.pi.size();
  }
  std::printf("[contact loop] %s: %zu listed pairs compared over 60 steps, %zu touching evaluations\n", label, compared,
              touching_seen);
  EXPECT_GT(touching_seen, 60u * 150u) << label;  // the assembly is dense: the comparison is not vacuous
}

// Luding's normal law with adhesion and damping, on the test samples' stiffness scale.
LudingAdhesive test_luding_adhesive(double m_mean) {
  return LudingAdhesive({1e3, 5e3, 100.0, 0.05, 0.2 * 2.0 * std::sqrt(0.5 * m_mean * 1e3)});
}
double mean_mass(const Sample& s, int dim) {
  double m = 0;
  for (std::size_t p = 0; p < s.size(); ++p)
    m += particle_mass_inertia(dim, s.radius[p], s.density[p]).mass;
  return m / static_cast<double>(s.size());
}

}  // namespace

TEST(AssembliesContactLoop, WindowedVectorLoopEqualsPlainPairLoop) {
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, Epsd, NoTwisting>;
  const M model{LinearSpringDashpot({1e3, 0.5}), TangentialSpringDashpotSlider({500.0, 0.0, 0.4, 0.4, 0.0}),
                Epsd({0.2, 2.25, 0.0, 0.0, 0.0}), NoTwisting{}};
  expect_windowed_loop_equals_plain_loop<3>(model, sample_3d(), 2e-6, "3D linear + epsd");
}

// The same for the other fast-path laws (any_law.hpp): the constant-torque models, whose
// torque on j is not −torque_i (M1, M2), the other rolling springs, and Luding's normal law.
// 3D for M1 (every spin component), 2D (the sweep's dimension) for the rest.
TEST(AssembliesContactLoop, WindowedVectorLoopEqualsPlainPairLoopFastPathLaws) {
  const TangentialSpringDashpotSlider tang({500.0, 0.0, 0.4, 0.4, 0.0});
  const LinearSpringDashpot linear({1e3, 0.5});
  const LudingAdhesive luding3 = test_luding_adhesive(mean_mass(sample_3d(), 3));
  const LudingAdhesive luding2 = test_luding_adhesive(mean_mass(sample_2d(), 2));
  const double r = 0.5 * sample_2d().mean_diameter();
  const RollingSpringParams spring{250.0, 0.0, 0.1, 0.1};
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, SpinTorqueTotalForce, NoTwisting>;
#ifndef ROLLBENCH_MINIMAL_FAST_PATH  // the sanitizer build keeps one fast loop (registry.hpp)
    static_assert(rollbench::assemblies::detail::is_fast_model<M>);
#endif
    expect_windowed_loop_equals_plain_loop<3>(M{luding3, tang, SpinTorqueTotalForce({0.1}), {}}, sample_3d(), 2e-6,
                                              "3D luding_adhesive + M1");
  }
  const double dt2 = 5e-5;
  {
    using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, SpinTorqueTotalForce, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{linear, tang, SpinTorqueTotalForce({0.1}), {}}, sample_2d(), dt2,
                                              "2D linear + M1");
  }
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, SpinTorqueElasticForce, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{luding2, tang, SpinTorqueElasticForce({0.05 * r}), {}}, sample_2d(), dt2,
                                              "2D luding_adhesive + M2");
  }
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, RelativeConstantTorque, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{luding2, tang, RelativeConstantTorque({0.05 * r, 1.0}), {}}, sample_2d(),
                                              dt2, "2D luding_adhesive + M3 (elastic force)");
  }
  {
    using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, KuhnBagiSpring, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{linear, tang, KuhnBagiSpring(spring), {}}, sample_2d(), dt2,
                                              "2D linear + M4");
  }
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, LudingSpring, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{luding2, tang, LudingSpring(spring), {}}, sample_2d(), dt2,
                                              "2D luding_adhesive + M5");
  }
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, ContactPointSpring, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{luding2, tang, ContactPointSpring(spring), {}}, sample_2d(), dt2,
                                              "2D luding_adhesive + contact_point_spring");
  }
  {
    using M = ContactModel<LudingAdhesive, TangentialSpringDashpotSlider, Epsd, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{luding2, tang, Epsd({0.1, 3.0, 0.3, 0.5, 0.0}), {}}, sample_2d(), dt2,
                                              "2D luding_adhesive + epsd");
  }
  {
    // Iwashita–Oda (the biaxial test's law): J_n = 0.5, α = 0.1 so that the cap is reached
    using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, IwashitaOda, NoTwisting>;
    expect_windowed_loop_equals_plain_loop<2>(M{linear, tang, IwashitaOda({0.1, 0.5}), {}}, sample_2d(), dt2,
                                              "2D linear + iwashita_oda");
  }
}

// The fast path holds every law of the shear-rate comparison and Iwashita–Oda with both normal
// laws, and the result says which path a run took.
TEST(AssembliesDispatch, FastPathHoldsTheComparedLaws) {
#ifdef ROLLBENCH_MINIMAL_FAST_PATH
  GTEST_SKIP() << "built with ROLLBENCH_MINIMAL_FAST_PATH (the sanitizer build): the fast path holds one loop";
#endif
  for (const char* normal : {"linear_spring_dashpot", "luding_adhesive"})
    for (const char* rolling : {"none", "spin_torque_total_force", "spin_torque_elastic_force", "relative_constant_torque",
                                "kuhn_bagi_spring", "luding_spring", "contact_point_spring", "epsd", "iwashita_oda"}) {
      ModelSpec m;
      m.normal = normal;
      m.rolling = rolling;
      EXPECT_TRUE(on_fast_path(m)) << normal << " + " << rolling;
    }
  ModelSpec m;
  m.normal = "hertz_mindlin";
  EXPECT_FALSE(on_fast_path(m));
  m = ModelSpec{};
  m.rolling = "viscous_torque";
  EXPECT_FALSE(on_fast_path(m));
  m = ModelSpec{};
  m.twisting = "luding_torsion";
  EXPECT_FALSE(on_fast_path(m));
  auto c = test_case(Boundary::lees_edwards, "luding_spring");
  c.strain_end = 0.002;
  c.output_interval = 0.001;
  const CaseResult fast = run_case(sample_2d(), c);
  EXPECT_TRUE(fast.fast_path);
  c.model.rolling = "viscous_torque";
  c.model.rolling_params = {};
  const CaseResult slow = run_case(sample_2d(), c);
  EXPECT_FALSE(slow.fast_path);
}

// ---------------------------------------------------------------------------------------------
// 1 and 2 threads give bit-identical outputs (deterministic reductions).
TEST(AssembliesDeterminism, OneAndTwoThreadsIdentical) {
  struct Case { const Sample* s; Boundary b; const char* rolling; bool luding_normal = false; };
  // the last: Luding's normal law and Model 1 (torque on j ≠ −torque on i) on the fast path
  for (const Case& k : {Case{&sample_3d(), Boundary::lees_edwards, "luding_spring"}, Case{&sample_3d_walls(), Boundary::walls, "epsd"},
                        Case{&sample_2d(), Boundary::lees_edwards, "kuhn_bagi_spring"},
                        Case{&sample_2d(), Boundary::lees_edwards, "spin_torque_total_force", true}}) {
    auto c = test_case(k.b, k.rolling);
    if (k.luding_normal) {
      const LudingAdhesive::Params p = test_luding_adhesive(mean_mass(*k.s, k.s->dim)).p;
      c.model.normal = "luding_adhesive";
      c.model.normal_params = {{"k_1", p.k_1}, {"k_p", p.k_p}, {"k_c", p.k_c}, {"phi_f", p.phi_f}, {"gamma_n", p.gamma_n}};
    }
    c.strain_end = 0.02;
    c.output_interval = 0.005;
    c.threads = 1;
    const CaseResult r1 = run_case(*k.s, c);
    c.threads = 2;
    const CaseResult r2 = run_case(*k.s, c);
    ASSERT_EQ(r1.status, CaseStatus::ok);
    ASSERT_EQ(r2.status, CaseStatus::ok);
    EXPECT_TRUE(rows_identical(r1.rows, r2.rows))
        << k.rolling << ": tau/P 1 thread " << r1.rows.back().tau_over_p << ", 2 threads " << r2.rows.back().tau_over_p;
  }
}

// Owner computes with several thread ranges (work_partition.hpp): 1100 disks are 5 blocks of 256
// rows, so 3 threads have a middle range whose ghost pairs come from both others' rows and whose
// rows' pairs reach the last one's particles. Walls (each particle's walls after its pairs) and the
// Lees–Edwards images, with the stress servo: a servo that reads the stress sums would tell any
// change of their order.
TEST(AssembliesDeterminism, AnyThreadCountIdentical) {
  for (Boundary b : {Boundary::lees_edwards, Boundary::walls}) {
    const Sample s = prepare_sample(test_prep(2, 1100, b));
    auto c = test_case(b, "luding_spring");
    c.control = Control::stress_servo;
    c.pressure = 1.0;
    c.strain_end = 0.01;
    c.output_interval = 0.0025;
    c.threads = 1;
    const CaseResult r1 = run_case(s, c);
    ASSERT_EQ(r1.status, CaseStatus::ok);
    for (int nt : {2, 3}) {
      c.threads = nt;
      const CaseResult rn = run_case(s, c);
      ASSERT_EQ(rn.status, CaseStatus::ok);
      EXPECT_TRUE(rows_identical(r1.rows, rn.rows)) << to_string(b) << ", " << nt << " threads: tau/P " << rn.rows.back().tau_over_p
                                                   << ", 1 thread " << r1.rows.back().tau_over_p;
    }
  }
}

// A run stopped and resumed from its checkpoint reproduces the uninterrupted run exactly.
TEST(AssembliesCheckpoint, RestartIsExact) {
  for (Boundary b : {Boundary::lees_edwards, Boundary::walls}) {
    const Sample& s = b == Boundary::walls ? sample_3d_walls() : sample_3d();
    auto c = test_case(b, "luding_spring");
    const CaseResult full = run_case(s, c);
    c.checkpoint_path = tmp_path("ckpt_" + to_string(b));
    std::filesystem::remove(c.checkpoint_path);
    c.stop_after_steps = full.timing.steps / 3 + 7;
    const CaseResult part = run_case(s, c);
    EXPECT_EQ(part.status, CaseStatus::interrupted);
    c.stop_after_steps = 0;
    const CaseResult resumed = run_case(s, c);
    std::filesystem::remove(c.checkpoint_path);
    ASSERT_EQ(resumed.status, CaseStatus::ok);
    EXPECT_LT(part.rows.size(), full.rows.size());
    EXPECT_TRUE(rows_identical(full.rows, resumed.rows))
        << to_string(b) << ": final tau/P " << full.rows.back().tau_over_p << " vs resumed " << resumed.rows.back().tau_over_p;
  }
}

// A Lees–Edwards snapshot is a LAMMPS triclinic dump: the box's tilt (xy in 2D, xz in 3D: the
// shear direction x against the gradient direction) is the LE offset of the image above the
// top, γ̇ Δt L_g per step, taken modulo L_x into [−L_x/2, L_x/2]; the bounds line is the
// triclinic box's bounding box as LAMMPS writes it (xlo_bound = xlo + min(0, xy, xz, xy + xz),
// xhi_bound = xhi + max(0, xy, xz, xy + xz), y and z as the box when yz = 0), and every particle
// lies in the sheared cell at its height. Constant volume, so L_g is fixed and the offset is
// the step count × γ̇ Δt L_g; strain 0.7 of a near-square box wraps the tilt once.
TEST(AssembliesFiles, LeesEdwardsSnapshotIsATriclinicDumpWithTheOffsetAsTilt) {
  for (const int dim : {2, 3}) {
    const Sample& s = dim == 2 ? sample_2d() : sample_3d();
    auto c = test_case(Boundary::lees_edwards);
    c.control = Control::constant_volume;
    c.inertial_number = 0.1;
    c.strain_end = 0.7;
    c.output_interval = 0.1;
    c.snapshot_interval = 0.35;
    c.snapshot_path = tmp_path("le_" + std::to_string(dim) + "d.dump");
    std::filesystem::remove(c.snapshot_path);
    const CaseResult r = run_case(s, c);
    ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
    std::ifstream in(c.snapshot_path);
    ASSERT_TRUE(in) << c.snapshot_path;
    // the last frame
    std::string line, last_frame;
    std::ostringstream frame;
    while (std::getline(in, line)) {
      if (line == "ITEM: TIMESTEP" && frame.tellp() > 0) {
        last_frame = frame.str();
        frame.str("");
      }
      frame << line << "\n";
    }
    last_frame = frame.str();
    std::filesystem::remove(c.snapshot_path);
    std::istringstream f(last_frame);
    std::string item;
    long long step = 0;
    std::size_t n = 0;
    std::getline(f, item);
    f >> step;
    f.ignore();
    std::getline(f, item);
    f >> n;
    f.ignore();
    std::getline(f, item);
    ASSERT_EQ(item, "ITEM: BOX BOUNDS xy xz yz pp pp pp") << dim << "D";
    double b[3][3];
    for (auto& row : b) f >> row[0] >> row[1] >> row[2];
    const double xy = b[0][2], xz = b[1][2], yz = b[2][2];
    EXPECT_EQ(yz, 0.0);
    EXPECT_EQ(dim == 2 ? xz : xy, 0.0);
    const double tilt = dim == 2 ? xy : xz;
    const double xlo = b[0][0] - std::min({0.0, xy, xz, xy + xz}), xhi = b[0][1] - std::max({0.0, xy, xz, xy + xz});
    const double Lx = s.hi.x - s.lo.x;
    const double tol = 1e-8 * Lx;  // 9 printed digits
    EXPECT_NEAR(xlo, s.lo.x, tol) << dim << "D";
    EXPECT_NEAR(xhi, s.hi.x, tol) << dim << "D";
    EXPECT_NEAR(b[1][0], s.lo.y, tol);
    EXPECT_NEAR(b[1][1], s.hi.y, tol);
    const double glo = dim == 2 ? b[1][0] : b[2][0], Lg = dim == 2 ? b[1][1] - b[1][0] : b[2][1] - b[2][0];
    EXPECT_NEAR(Lg, dim == 2 ? s.hi.y - s.lo.y : s.hi.z - s.lo.z, tol) << "constant volume: L_g fixed";
    const double offset = static_cast<double>(step) * r.shear_rate * r.dt * Lg;
    const double expected = offset - Lx * std::floor(offset / Lx + 0.5);
    EXPECT_NEAR(tilt, expected, tol) << dim << "D: step " << step << ", offset " << offset << ", L_x " << Lx;
    EXPECT_LE(std::abs(tilt), 0.5 * Lx + tol);
    EXPECT_GT(offset, 0.5 * Lx) << "the run must shear far enough to wrap the tilt";
    ASSERT_EQ(n, s.size());
    std::getline(f >> std::ws, item);
    ASSERT_EQ(item.rfind("ITEM: ATOMS id type radius x y z", 0), 0u) << item;
    std::size_t inside = 0;
    for (std::size_t k = 0; k < n; ++k) {
      double id, type, rad, x, y, z, rest;
      f >> id >> type >> rad >> x >> y >> z;
      for (int q = 0; q < 9; ++q) f >> rest;
      const double g = dim == 2 ? y : z;
      const double u = x - tilt * (g - glo) / Lg;  // x in the cell's own frame
      inside += u >= xlo - tol && u < xhi + tol;
    }
    EXPECT_EQ(inside, n) << dim << "D: particles outside the sheared cell";
  }
}

// Save/load and the LAMMPS data file keep every particle bit for bit (%.17g).
TEST(AssembliesFiles, SampleAndLammpsDataRoundTrip) {
  const Sample& s = sample_3d_walls();
  const std::string p1 = tmp_path("sample.txt"), p2 = tmp_path("sample.data");
  s.save(p1);
  const Sample a = Sample::load(p1);
  write_lammps_data(s, p2);
  const Sample b = read_lammps_data(p2, 3, Boundary::walls);
  std::filesystem::remove(p1);
  std::filesystem::remove(p2);
  ASSERT_EQ(a.size(), s.size());
  ASSERT_EQ(b.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(a.x[k], s.x[k]);
    EXPECT_EQ(a.radius[k], s.radius[k]);
    EXPECT_EQ(b.x[k], s.x[k]);
    EXPECT_EQ(b.v[k], s.v[k]);
    EXPECT_EQ(b.w[k], s.w[k]);
    EXPECT_DOUBLE_EQ(b.radius[k], s.radius[k]);  // diameter/2 may round once
  }
}

// NaN during a run stops the case with the step, particle and quantity named; the partial curve
// is kept.
TEST(AssembliesFailure, NonFiniteStopsWithParticleNamed) {
  Sample s = sample_2d();
  s.v[5].x = std::numeric_limits<double>::quiet_NaN();
  // Sample::validate rejects non-finite input before any work ...
  EXPECT_THROW(run_case(s, test_case(Boundary::lees_edwards)), InputError);
  // ... and a NaN that appears during the run (here: a NaN friction law cannot be configured, so
  // a particle is given a NaN spin through the engine directly) is caught at that step.
  const ModelChoice mc = test_model().make();
  using M = ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
  const M model{std::get<LinearSpringDashpot>(mc.normal), std::get<TangentialSpringDashpotSlider>(mc.tangential), NoRolling{},
                NoTwisting{}};
  {
    rollbench::assemblies::detail::Engine<2, M> e;
    e.model = model;
    e.setup = {2, Boundary::lees_edwards, 1e-5, 0.1 * sample_2d().mean_diameter(), 1};
    e.load(sample_2d());
    e.start();
    for (int k = 0; k < 10; ++k) EXPECT_TRUE(e.template step<false>());
    e.w[17].z = std::numeric_limits<double>::quiet_NaN();
    const bool ok = e.template step<false>();
    EXPECT_FALSE(ok);
    const auto f = e.check_finite();
    EXPECT_TRUE(f.failed);
    std::printf("[nan] %s\n", f.message.c_str());
    EXPECT_NE(f.message.find("angular velocity of particle id " + std::to_string(e.id[17])), std::string::npos) << f.message;
    EXPECT_NE(f.message.find("step 11"), std::string::npos) << f.message;
  }
}

// ---------------------------------------------------------------------------------------------
// (label `slow`) Quasi-static stress ratio of sheared frictional disks, no rolling resistance.
// Reference: da Cruz, Emam, Prochnow, Roux & Chevoir (2005) Phys. Rev. E 72:021309, 2D disks,
// μ = 0.4, plane shear at controlled pressure: μ*(I) = μ*_min + b I with μ*(I → 0) ≈ 0.25–0.3
// (the figure given in the task brief; this session could not check it against the paper's
// text, so the accepted band is kept wide: [0.20, 0.35] at I = 2e-3, where b I ≈ 2e-3 is
// negligible). Error model: the steady value is a time average over γ ∈ [0.5, 1.5] of a 400-disk
// assembly whose τ/P fluctuates by ≈ 0.05 per output; the standard error of the mean of ~100
// correlated rows is ≈ 0.01–0.02, well inside the band.
TEST(AssembliesSlow, QuasiStaticStressRatio2DFrictionalDisks) {
  auto pc = test_prep(2, 400, Boundary::lees_edwards);
  pc.seed = 11;
  const Sample s = prepare_sample(pc);
  auto c = test_case(Boundary::lees_edwards, "none");
  c.inertial_number = 2e-3;
  c.strain_end = 1.5;
  c.output_interval = 0.01;
  c.threads = 2;
  const CaseResult r = run_case(s, c);
  ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
  double mu = 0, I = 0;
  int n = 0;
  for (const auto& row : r.rows)
    if (row.gamma >= 0.5) { mu += row.tau_over_p; I += row.inertial_number; ++n; }
  mu /= n;
  I /= n;
  std::printf("[mu(I) 2D] steady tau/P = %.4f over %d rows at I = %.2e (reference da Cruz et al. 2005: 0.25-0.3)\n", mu, n, I);
  EXPECT_GE(mu, 0.20);
  EXPECT_LE(mu, 0.35);
}

// ------------------------------------------------------------------------------------------------
// One vocabulary (fields.hpp): the configs' JSON, validation and the curve columns come from one
// field list per type.

namespace {
std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

// A config with every field away from its default survives config → JSON → config unchanged:
// the JSON of the read-back config is the same document, and the members compare equal.
TEST(ConfigFields, CaseAndPrepRoundTripThroughJson) {
  CaseConfig c;
  c.boundary = Boundary::walls;
  c.control = Control::constant_volume;
  c.shear_rate = 12.5;
  c.pressure = 321.0;
  c.strain_end = 0.7;
  c.output_interval = 0.035;
  c.hold_time = 0.25;
  c.hold_outputs = 17;
  c.model = test_model("luding_spring");
  c.dt_factor = 0.013;
  c.dt = 1.5e-7;
  c.skin = 0.3;
  c.servo_time = 2e-3;
  c.servo_integral = 0;
  c.threads = 3;
  c.seed = 12345678901ULL;
  c.snapshot_interval = 0.1;
  c.snapshot_path = "snap.dump";
  c.checkpoint_interval = 0.2;
  c.checkpoint_path = "ck.bin";
  c.stop_after_steps = 9000000000LL;
  c.ledger_tolerance = 0.05;
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.size(), CaseConfig::fields().size());
  const CaseConfig b = case_config_from_json(j);
  EXPECT_EQ(to_json(b), j);
  EXPECT_EQ(b.boundary, c.boundary);
  EXPECT_EQ(b.control, c.control);
  EXPECT_EQ(b.shear_rate, c.shear_rate);
  EXPECT_EQ(b.hold_outputs, c.hold_outputs);
  EXPECT_EQ(b.seed, c.seed);
  EXPECT_EQ(b.stop_after_steps, c.stop_after_steps);
  EXPECT_EQ(b.dt, c.dt);
  EXPECT_EQ(b.model.rolling, "luding_spring");
  EXPECT_EQ(b.model.rolling_params, c.model.rolling_params);
  EXPECT_EQ(b.checkpoint_path, c.checkpoint_path);

  PrepConfig p = test_prep(3, 321, Boundary::walls);
  p.aspect = {1.0, 1.25, 1.5};
  p.insertion_volume_fraction = 0.2;
  p.target_volume_fraction = 0.6;
  p.prep_friction = 0.3;
  p.compression_inertial_number = 3e-3;
  p.pressure_tolerance = 0.02;
  p.static_kinetic_ratio = 2e-6;
  p.max_steps = 123456;
  p.threads = 2;
  const nlohmann::json jp = to_json(p);
  EXPECT_EQ(jp.size(), PrepConfig::fields().size());
  const PrepConfig q = prep_config_from_json(jp);
  EXPECT_EQ(to_json(q), jp);
  EXPECT_EQ(q.aspect, p.aspect);
  EXPECT_EQ(q.n, 321);
  EXPECT_EQ(q.max_steps, 123456);
  EXPECT_EQ(q.target_volume_fraction, 0.6);
}

// A wrong-typed, out-of-range or non-whole value is refused, and the message names the config,
// the field, the value and the allowed range.
TEST(ConfigFields, BadFieldNamesFieldValueAndRange) {
  auto case_json = [](const char* key, const nlohmann::json& v) {
    nlohmann::json j = {{"inertial_number", 1e-2}};
    j[key] = v;
    return j;
  };
  std::string m = input_error_of([&] { case_config_from_json(case_json("dt_factor", 0.5)); });
  EXPECT_TRUE(has(m, "case: 'dt_factor' = 0.5 is not allowed; allowed (0, 0.2]")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("hold_outputs", 2.5)); });
  EXPECT_TRUE(has(m, "'hold_outputs' = 2.5") && has(m, "[1, 1e+06], a whole number")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("threads", "two")); });
  EXPECT_TRUE(has(m, "'threads' = \"two\"") && has(m, "[1, inf), a whole number")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("seed", -1)); });
  EXPECT_TRUE(has(m, "'seed' = -1") && has(m, "[0, inf)")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("skin", nlohmann::json::array({0.1}))); });
  EXPECT_TRUE(has(m, "'skin' = [0.1]") && has(m, "(0, 2]")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("control", 3)); });
  EXPECT_TRUE(has(m, "'control' = 3") && has(m, "stress_servo, constant_volume")) << m;
  m = input_error_of([&] { case_config_from_json(case_json("strain_ends", 1.0)); });
  EXPECT_TRUE(has(m, "unknown key 'strain_ends'") && has(m, "strain_end")) << m;
  m = input_error_of([&] { prep_config_from_json({{"dim", 4}}); });
  EXPECT_TRUE(has(m, "prepare: 'dim' = 4 is not allowed; allowed [2, 3], a whole number")) << m;
  m = input_error_of([&] { prep_config_from_json({{"n", 1e10}}); });
  EXPECT_TRUE(has(m, "'n' = 1") && has(m, "a whole number")) << m;
  m = input_error_of([&] { prep_config_from_json({{"aspect", {1.0, -2.0}}}); });
  EXPECT_TRUE(has(m, "'aspect' = -2") && has(m, "(0, inf)")) << m;
  // a value set in code is checked by the same list
  CaseConfig c = test_case(Boundary::lees_edwards);
  c.ledger_tolerance = 0;
  m = input_error_of([&] { c.validate(); });
  EXPECT_TRUE(has(m, "case config: 'ledger_tolerance' = 0 is not allowed; allowed (0, inf)")) << m;
  c.ledger_tolerance = std::nan("");
  m = input_error_of([&] { c.validate(); });
  EXPECT_TRUE(has(m, "'ledger_tolerance' = nan")) << m;
}

// The curve CSV's header is CurveRow::fields() (its units rows name the same columns in the same
// order), and it names the quantities the sweep's curves carry as the sweep does.
TEST(ConfigFields, CurveCsvHeaderIsTheFieldList) {
  const auto names = field_names<CurveRow>();
  const auto units = units_rows<CurveRow>();
  ASSERT_EQ(units.size(), names.size());
  std::set<std::string> unique;
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(units[k][0], names[k]);
    EXPECT_FALSE(units[k][1].empty()) << names[k];
    EXPECT_FALSE(units[k][2].empty()) << names[k];
    EXPECT_TRUE(unique.insert(names[k]).second) << "column " << names[k] << " twice";
  }
  for (const char* q : {"gamma", "tau_over_p", "solid_fraction", "spin_over_vorticity", "pressure_pa", "time_s",
                        "inertial_number_measured", "ledger_residual"})
    EXPECT_TRUE(unique.count(q)) << q;
  for (const char* old : {"strain", "stress_ratio", "volume_fraction", "spin_ratio"}) EXPECT_FALSE(unique.count(old)) << old;

  CurveRow r;
  r.step = 42;
  r.gamma = 0.125;
  r.tau_over_p = 0.3;
  r.stress[5] = -7.5;
  r.ledger_residual = 1e-3;
  const std::string path = tmp_path("curve.csv");
  write_curve_csv({r}, path);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::string expect;
  for (const auto& n : names) expect += (expect.empty() ? "" : ",") + n;
  EXPECT_EQ(header, expect);
  // cells in list order: step, time_s, gamma, tau_over_p, …; sigma_yz_pa; …; ledger_residual last
  EXPECT_EQ(row.substr(0, 13), "42,0,0.125,0.");
  EXPECT_NE(row.find(",-7.5,"), std::string::npos) << row;
  EXPECT_EQ(row.substr(row.size() - 6), ",0.001");
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.size(), names.size());
  EXPECT_EQ(j.at("gamma").get<double>(), 0.125);
  EXPECT_EQ(j.at("sigma_yz_pa").get<double>(), -7.5);
  std::filesystem::remove(path);
}
