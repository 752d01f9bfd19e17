// rollbench — the biaxial test's solver side (biaxial.hpp; ctest label `assemblies;biaxial`):
// the box sample, the consolidation, the boundary stresses against the Love–Weber average, the
// lateral servo, the energy ledger, thread-count independence, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rollbench/assemblies/biaxial.hpp"

using namespace rollbench;
using namespace rollbench::assemblies;

namespace {

// Seed 001's contacts (k_n = 5e8 N/m, k_t = k_n, σ_3 = 1 MPa: κ = k_n/σ_3 = 500), a small sample.
ModelSpec seed001_model(const std::string& rolling, double alpha, double k_n = 5e8, double mu = 0.6) {
  ModelSpec m;
  m.normal_params = {{"k_n", k_n}, {"e", 0.5}};
  m.tangential_params = {{"k_t", k_n}, {"gamma_t", 0.0}, {"mu_s", mu}, {"mu_d", mu}};
  m.rolling = rolling;
  if (rolling == "iwashita_oda") m.rolling_params = {{"alpha", alpha}, {"J_n", 0.5}};
  return m;
}

const Sample& box_sample() {
  static const Sample s = [] {
    PrepConfig c;
    c.dim = 2;
    c.n = 300;
    c.r_min = 0.3e-3;
    c.r_max = 0.8e-3;
    c.density = 2630;
    c.boundary = Boundary::box;
    c.aspect = {1.0, 2.0, 1.0};
    c.pressure = 1e6;
    c.model = seed001_model("none", 0);
    c.seed = 3;
    return prepare_sample(c);
  }();
  return s;
}

BiaxialConfig test_config(const std::string& rolling = "none", double alpha = 0) {
  BiaxialConfig c;
  c.sigma3 = 1e6;
  c.inertial_number = 2.5e-4;  // the presets' (quasi-static: the servo's error grows as the rate squared)
  c.strain_end = 0.02;
  c.output_interval = 0.001;
  c.dt_factor = 0.05;
  c.model = seed001_model(rolling, alpha);
  c.wall_model = seed001_model(rolling, 0, 5e7, 0.0);  // frictionless, K_w = K_n/10
  return c;
}

}  // namespace

// The box sample: every disk inside the four walls (no overlap beyond the validation tolerance,
// which Sample::validate checks), prepared at the isotropic pressure.
TEST(BiaxialSample, InsideFourWallsAtItsPressure) {
  const Sample& s = box_sample();
  EXPECT_EQ(s.boundary, Boundary::box);
  EXPECT_NO_THROW(s.validate());
  EXPECT_NEAR(s.pressure / 1e6, 1.0, 0.011);  // prep stops within pressure_tolerance = 1 %
  // aspect 1:2 (width x : height y) within the walls' affine compression (every axis servoed
  // to the same pressure moves each wall independently: a few per cent)
  const double W = s.hi.x - s.lo.x, H = s.hi.y - s.lo.y;
  EXPECT_NEAR(H / W, 2.0, 0.2);
  for (std::size_t p = 0; p < s.size(); ++p) {
    ASSERT_GT(s.x[p].x, s.lo.x);
    ASSERT_LT(s.x[p].x, s.hi.x);
    ASSERT_GT(s.x[p].y, s.lo.y);
    ASSERT_LT(s.x[p].y, s.hi.y);
  }
}

// Two independent measures of the same stress: the walls' forces over their lengths (σ_1, σ_3)
// and the Love–Weber average over the particles' contacts (σ_yy, σ_xx), which includes the wall
// contacts with their lever arms. Equal to the kinetic part and the fluctuations of a quasi-static
// sample: within 2 % at every row. The consolidation leaves both walls at σ_3 (1 %, its
// tolerance), the lateral servo holds σ_3 (mean error < 2 %, every row < 5 % at this size and I),
// and a rate-independent ledger (no rolling resistance: the laws' energies are potentials)
// closes to 1e-2.
TEST(BiaxialRun, WallStressesEqualTheLoveWeberAverageAndTheServoHoldsSigma3) {
  const BiaxialConfig c = test_config();
  const BiaxialResult r = run_biaxial(box_sample(), c);
  ASSERT_EQ(r.status, CaseStatus::ok) << r.message;
  ASSERT_GE(r.rows.size(), 20u);
  EXPECT_NEAR(r.rows.front().sigma1 / 1e6, 1.0, 0.011);
  EXPECT_NEAR(r.rows.front().sigma3 / 1e6, 1.0, 0.011);
  double mean_err = 0, max_err = 0, max_lw = 0;
  for (const auto& row : r.rows) {
    max_lw = std::max({max_lw, std::abs(row.sigma_yy / row.sigma1 - 1.0), std::abs(row.sigma_xx / row.sigma3 - 1.0)});
    EXPECT_NEAR(row.sigma_yy / row.sigma1, 1.0, 0.02) << "eps1 " << row.eps1;
    EXPECT_NEAR(row.sigma_xx / row.sigma3, 1.0, 0.02) << "eps1 " << row.eps1;
    const double e = std::abs(row.sigma3 / c.sigma3 - 1.0);
    mean_err += e / static_cast<double>(r.rows.size());
    max_err = std::max(max_err, e);
    EXPECT_NEAR(row.eps_v, row.eps1 + row.eps3, 1e-12);
  }
  std::printf("measured: walls vs Love-Weber max %.4f, sigma3 error mean %.4f max %.4f, ledger %.2e, sin phi at the end %.3f\n",
              max_lw, mean_err, max_err, r.max_ledger_residual, r.rows.back().stress_ratio);
  EXPECT_LT(mean_err, 0.02);
  EXPECT_LT(max_err, 0.05);
  EXPECT_TRUE(r.ledger_closed) << "max |residual| " << r.max_ledger_residual;
  // the platens moved at the asked rate: ε_1 at the end is the strain asked for
  EXPECT_NEAR(r.rows.back().eps1, c.strain_end, 1e-3 * c.strain_end);
  // compression shears a frictional sample: the deviator rises from ~0 to a fraction of σ_3
  EXPECT_LT(std::abs(r.rows.front().stress_ratio), 0.02);
  EXPECT_GT(r.rows.back().stress_ratio, 0.2);
  // frames for the shear band: the start, every 0.01 and the end
  ASSERT_GE(r.frames.size(), 3u);
  EXPECT_EQ(r.frames.front().x.size(), box_sample().size());
}

// Rolling resistance strengthens the sample (seed 001 Fig. 4a): the stress ratio reached at
// ε_1 = 0.02 with α = 0.5 exceeds the one without (a finding of the seed, tested here with a
// margin that its Fig. 4a exceeds several times: +0.05 on sin φ).
TEST(BiaxialRun, RollingResistanceRaisesTheMobilisedFriction) {
  const BiaxialResult free = run_biaxial(box_sample(), test_config("iwashita_oda", 0.0));
  const BiaxialResult resisted = run_biaxial(box_sample(), test_config("iwashita_oda", 0.5));
  ASSERT_EQ(free.status, CaseStatus::ok);
  ASSERT_EQ(resisted.status, CaseStatus::ok);
  double peak_free = 0, peak_res = 0;
  for (const auto& row : free.rows) peak_free = std::max(peak_free, row.stress_ratio);
  for (const auto& row : resisted.rows) peak_res = std::max(peak_res, row.stress_ratio);
  EXPECT_GT(peak_res, peak_free + 0.05) << "sin phi free " << peak_free << ", alpha 0.5 " << peak_res;
}

TEST(BiaxialRun, OneAndTwoThreadsIdentical) {
  BiaxialConfig c = test_config("iwashita_oda", 0.1);
  c.strain_end = 0.005;
  c.threads = 1;
  const BiaxialResult r1 = run_biaxial(box_sample(), c);
  c.threads = 2;
  const BiaxialResult r2 = run_biaxial(box_sample(), c);
  ASSERT_EQ(r1.rows.size(), r2.rows.size());
  for (std::size_t k = 0; k < r1.rows.size(); ++k) {
    EXPECT_EQ(r1.rows[k].sigma1, r2.rows[k].sigma1) << "row " << k;
    EXPECT_EQ(r1.rows[k].sigma3, r2.rows[k].sigma3) << "row " << k;
    EXPECT_EQ(r1.rows[k].eps3, r2.rows[k].eps3) << "row " << k;
  }
}

TEST(BiaxialInput, RefusedNamingTheField) {
  const auto message = [](const auto& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // a shear case cannot run on the box; the biaxial test needs the box
  CaseConfig shear;
  shear.boundary = Boundary::box;
  shear.inertial_number = 1e-3;
  EXPECT_NE(message([&] { shear.validate(); }).find("'boundary' = box"), std::string::npos);
  Sample le = box_sample();
  le.boundary = Boundary::walls;
  EXPECT_NE(message([&] { run_biaxial(le, test_config()); }).find("'boundary' = box"), std::string::npos);
  // the walls take the particles' laws
  BiaxialConfig c = test_config();
  c.wall_model.normal = "hertz_mindlin";
  c.wall_model.normal_params.clear();
  EXPECT_NE(message([&] { c.validate(); }).find("'wall_model.normal' = 'hertz_mindlin'"), std::string::npos);
  c = test_config();
  c.axial_strain_rate = 1.0;  // and an inertial number
  EXPECT_NE(message([&] { c.validate(); }).find("exactly one of 'axial_strain_rate'"), std::string::npos);
  c = test_config();
  c.strain_end = 0.6;
  EXPECT_NE(message([&] { c.validate(); }).find("'strain_end'"), std::string::npos);
  PrepConfig p;
  p.dim = 3;
  p.boundary = Boundary::box;
  EXPECT_NE(message([&] { p.validate(); }).find("2D only"), std::string::npos);
}
