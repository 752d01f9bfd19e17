// rollbench sweep — tests of the sweep layer (ctest label `assemblies`).
//
// What is checked: the rate-dependence index and block averages against closed forms; resume
// never recomputes a finished case and never takes a half-written one as finished; a NaN in a
// case fails that case only; the comparison table has its named columns and one row per
// model; bad input is refused before any work. The resume/failure/table tests drive the sweep
// with a synthetic backend (SyntheticBackend below: analytic curves, no physics) because what
// they test is the sweep's bookkeeping; one test runs the real solver on the `tiny` preset when
// this build has it, and one runs it with a hold phase (a spring law arrests, a sign law creeps).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <cmath>
#include <fstream>
#include <mutex>
#include <set>

#include "rollbench/assemblies/fields.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/sweep/analysis.hpp"
#include "rollbench/sweep/decide.hpp"
#include "rollbench/sweep/io.hpp"
#include "rollbench/sweep/plan.hpp"
#include "rollbench/sweep/report.hpp"
#include "rollbench/sweep/runner.hpp"
#include "rollbench/sweep/solver_backend.hpp"

namespace rs = rollbench::sweep;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rollbench_sweep_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Synthetic curves: τ/P = μ_ss (1 − exp(−γ/γ_0)) (1 + a_model ln(I/I_ref)), ε_v = 0.05 γ. Not
// physics: a stand-in that makes the sweep's files and bookkeeping checkable.
class SyntheticBackend final : public rs::CaseBackend {
 public:
  std::atomic<int> samples{0}, runs{0};
  std::string nan_model;  // this model's cases produce a NaN at row 5
  std::set<std::string> ran;
  std::mutex m;

  std::string name() const override { return "synthetic (test double)"; }
  void prepare_sample(const rs::Preset&, const rs::InitialState& s, const rs::SizeDistribution& d, int,
                      const fs::path& file) override {
    ++samples;
    rs::write_file_atomic(file, "synthetic sample " + s.name + " " + d.name + "\n");
  }
  rs::CaseOutcome run_case(const rs::Preset& p, const rs::CaseSpec& c, const fs::path& sample_file,
                           const fs::path& snapshot, const std::function<void(double)>& progress) override {
    ++runs;
    {
      std::lock_guard lk(m);
      ran.insert(c.id());
    }
    EXPECT_TRUE(fs::exists(sample_file)) << sample_file;
    rs::CaseOutcome o;
    const double a = c.model == "luding_spring" ? 0.0 : 0.05;
    for (int k = 0; k <= p.curve_points; ++k) {
      rs::CurveRow r;
      r.step = k * 100;
      r.gamma = p.strain_max * k / p.curve_points;
      r.tau_over_p = 0.3 * (1 - std::exp(-r.gamma / 0.01)) * (1 + a * std::log(c.inertial_number / p.inertial_numbers[0]));
      r.volumetric_strain = 0.05 * r.gamma;
      r.coordination = 3.5;
      r.normal_stress_ratio = 1.0;  // a servo that holds σ_gg exactly
      if (c.model == nan_model && k == 5) r.tau_over_p = std::nan("");
      o.curve.push_back(r);
      progress(r.gamma);
    }
    rs::write_file_atomic(snapshot, "ITEM: TIMESTEP\n0\n");
    o.steps = 100LL * p.curve_points;
    o.wall_seconds = 0.01;
    o.n_particles = p.n_particles;
    return o;
  }
};

rs::Preset synthetic_plan() {
  rs::Preset p = rs::make_preset("tiny");
  p.models = {"relative_constant_torque", "luding_spring"};
  return p;
}

}  // namespace

// Closed form 1: fast = (1 + ε) slow  ⇒  R = ε/(1 + ε/2) for any curve shape, exactly (both
// integrals are of the same function); tolerance: round-off, 1e-12 relative.
TEST(RateDependenceIndex, ProportionalCurvesClosedForm) {
  std::vector<double> g, s, f;
  const double eps = 0.1;
  for (int k = 0; k <= 400; ++k) {
    g.push_back(0.3 * k / 400);
    s.push_back(0.3 * (1 - std::exp(-g.back() / 0.02)));
    f.push_back((1 + eps) * s.back());
  }
  const auto r = rs::rate_dependence_index(g, s, g, f, 0.0, 0.3, 0.02, 0.15);
  const double ref = eps / (1 + eps / 2);
  EXPECT_NEAR(r.index, ref, 1e-12 * ref) << "reference " << ref << " error " << r.index - ref;
  EXPECT_NEAR(r.signed_index, ref, 1e-12 * ref);
  // noise floor: the bin means of a noiseless smooth curve lie on a line to within the curve's
  // curvature in the steady window (exp(-7.5) ~ 6e-4 of 0.3): far below the index
  EXPECT_LT(r.noise_floor, 1e-3 * ref + 1e-4);
}

// Closed form 2: fast = slow + c, slow = A (1 − e^{−γ/γ0}) on [0, Γ]:
//   R = c / (A (1 − (γ0/Γ)(1 − e^{−Γ/γ0})) + c/2).
// Numerator exact (bin differences are exactly c); denominator by the trapezoidal rule on
// samples of spacing h: error ≤ Γ h² max|y''|/12 = Γ h² A/(12 γ0²); here h = 7.5e-4, γ0 = 0.02,
// A = 0.3 → ≤ 3.5e-5 on a mean of ~0.28, i.e. ≤ 1.3e-4 relative; tolerance 2e-4 relative.
TEST(RateDependenceIndex, OffsetCurvesClosedForm) {
  const double A = 0.3, g0 = 0.02, G = 0.3, c = 0.03;
  std::vector<double> g, s, f;
  for (int k = 0; k <= 400; ++k) {
    g.push_back(G * k / 400);
    s.push_back(A * (1 - std::exp(-g.back() / g0)));
    f.push_back(s.back() + c);
  }
  const auto r = rs::rate_dependence_index(g, s, g, f, 0.0, G, 0.02, 0.15);
  const double mean_slow = A * (1 - (g0 / G) * (1 - std::exp(-G / g0)));
  const double ref = c / (mean_slow + c / 2);
  EXPECT_NEAR(r.index, ref, 2e-4 * ref) << "reference " << ref << " error " << r.index - ref;
  // the fast curve below the slow one: same |R|, negative signed index
  const auto r2 = rs::rate_dependence_index(g, f, g, s, 0.0, G, 0.02, 0.15);
  EXPECT_NEAR(r2.index, ref, 2e-4 * ref);
  EXPECT_NEAR(r2.signed_index, -ref, 2e-4 * ref);
}

// Curves sampled on different strain grids (as two rates give): linear curves are integrated
// exactly by the trapezoidal rule, so R = c/(mean + c/2) to round-off.
TEST(RateDependenceIndex, DifferentGridsLinearCurves) {
  std::vector<double> gs, s, gf, f;
  for (int k = 0; k <= 37; ++k) gs.push_back(0.3 * k / 37), s.push_back(0.2 + 0.1 * gs.back());
  for (int k = 0; k <= 101; ++k) gf.push_back(0.3 * k / 101), f.push_back(0.25 + 0.1 * gf.back());
  const auto r = rs::rate_dependence_index(gs, s, gf, f, 0.0, 0.3, 0.03, 0.1);
  const double mean = 0.2 + 0.1 * 0.15, ref = 0.05 / (mean + 0.025);
  EXPECT_NEAR(r.index, ref, 1e-12) << "reference " << ref << " error " << r.index - ref;
}

// A piecewise-constant curve with value v_k in block k: block means are exact, mean = Σv/n,
// error = sd/sqrt(n).
// Two curves that part exponentially, y_b − y_a = ε e^{γ/γ0}, cross a threshold T at the closed
// form γ* = γ0 ln(T/ε); the function returns the first sample of curve a past γ*, on a grid of
// spacing h, so within h of it. Curves that never part give NaN; b on another grid is interpolated.
TEST(DecorrelationStrain, ExponentialDivergenceClosedForm) {
  const double g0 = 0.02, eps = 1e-4, T = 0.05, h = 1e-3;
  std::vector<double> ga, ya, gb, yb;
  for (int k = 0; k <= 300; ++k) {
    const double g = k * h;
    ga.push_back(g);
    ya.push_back(0.3 + 0.01 * std::sin(40 * g));
  }
  for (int k = 0; k <= 700; ++k) {  // a finer grid for b: interpolated
    const double g = k * 0.3 / 700;
    gb.push_back(g);
    yb.push_back(0.3 + 0.01 * std::sin(40 * g) + eps * std::exp(g / g0));
  }
  const double expected = g0 * std::log(T / eps);  // 0.1243
  const double got = rs::decorrelation_strain(ga, ya, gb, yb, T);
  EXPECT_GE(got, expected - 1e-4);  // b's interpolation error (h_b² × curvature) is ~1e-6
  EXPECT_LE(got, expected + h + 1e-4);
  EXPECT_TRUE(std::isnan(rs::decorrelation_strain(ga, ya, ga, ya, T)));
  EXPECT_THROW(rs::decorrelation_strain(ga, ya, gb, yb, 0.0), std::invalid_argument);
}

TEST(BlockAverage, PiecewiseConstantClosedForm) {
  const std::vector<double> v{0.30, 0.34, 0.28, 0.32};
  std::vector<double> g, y;
  for (int k = 0; k < 4; ++k) {
    // samples just inside each block's ends so that interpolation never mixes blocks
    g.push_back(0.1 + 0.05 * k + 1e-12);
    y.push_back(v[k]);
    g.push_back(0.1 + 0.05 * (k + 1) - 1e-12);
    y.push_back(v[k]);
  }
  g.insert(g.begin(), 0.0);
  y.insert(y.begin(), 0.0);
  const auto b = rs::block_average(g, y, 0.1, 4);
  const double mean = (0.30 + 0.34 + 0.28 + 0.32) / 4;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double err = std::sqrt(ss / 3 / 4);
  // the 1e-12 strain slivers between blocks: interpolation error ≤ 0.06 × 2e-12/0.05 per block
  EXPECT_NEAR(b.mean, mean, 1e-9) << "reference " << mean;
  EXPECT_NEAR(b.error, err, 1e-9) << "reference " << err;
}

TEST(SweepPlan, PresetsValidAndSpanTwentyInInertialNumber) {
  for (const auto& name : {"quick", "paper"}) {
    const auto p = rs::make_preset(name);
    EXPECT_GE(p.inertial_numbers.back() / p.inertial_numbers.front(), 20.0 * (1 - 1e-12)) << name;
    EXPECT_EQ(p.models, rs::comparison_models()) << name;
    EXPECT_EQ(p.states.size(), 2u);
    EXPECT_EQ(p.psds.size(), 2u);
  }
  const auto paper = rs::make_preset("paper");
  EXPECT_LE(paper.inertial_numbers.front(), 1e-3);
  EXPECT_LE(paper.inertial_numbers.back(), 1e-2 * (1 + 1e-12));
}

TEST(SweepPlan, EqualMaximumTorqueAcrossModels) {
  // The maximum torque each law itself reports (TorqueOutput::max_torque) at an equal-radius
  // contact of the mean radius, with the sweep's converted parameters, must be μ_r R* F_n
  // (plan.hpp): the law is evaluated, not its lever re-derived here. Every registered rolling law
  // with a finite, non-zero maximum torque (its with_strength trait), not only the preset's.
  const auto p = rs::make_preset("quick");
  const double R = 0.35e-3, k_n = 1e8, delta = 1e-8;
  rollbench::Body bi{{0, 0, 0}, {}, {0, 0, 1.0}, R, 1e-3, 1e-10};
  rollbench::Body bj{{-(2 * R - delta), 0, 0}, {}, {}, R, 1e-3, 1e-10};
  const auto k = rollbench::make_kinematics(rollbench::sphere_sphere_geometry(bi, bj), bi, bj, 1e-7);
  rollbench::NormalOutput fn;
  fn.f = fn.f_elastic = fn.f_limit = k_n * delta;
  fn.k_n = k_n;
  const double ref = p.mu_r * k.R_star * fn.f;
  int checked = 0;
  for (const auto& m : rollbench::RollingLaws::names()) {
    const auto law = rollbench::RollingLaws::make(m, rs::rolling_params(p, m, k_n, R));
    const double mmax = std::visit(
        [&](const auto& l) {
          typename std::decay_t<decltype(l)>::State st{};
          return l.evaluate(k, fn, st).max_torque;
        },
        law);
    if (!std::isfinite(mmax) || mmax == 0.0) continue;  // no maximum (free, viscous)
    ++checked;
    // M1's lever is R_i = R (not a_i): equal to μ_r R* F to O(δ/R)
    EXPECT_NEAR(mmax, ref, 1e-4 * ref) << m << ": reference " << ref;
  }
  EXPECT_GE(checked, 10);  // the seven compared laws, constant_directional, capped_viscous, iwashita_oda
}

TEST(SweepBadInput, UnknownPresetModelAndFieldsBeforeAnyWork) {
  try {
    rs::make_preset("fast");
    FAIL() << "unknown preset accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'fast'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("quick"), std::string::npos) << e.what();
  }
  SyntheticBackend b;
  auto p = synthetic_plan();
  p.models.push_back("no_such_law");
  const auto dir = fresh_dir("bad");
  try {
    rs::run_sweep(p, {dir, false, true}, b);
    FAIL() << "unknown model accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_law'"), std::string::npos) << e.what();
  }
  p = synthetic_plan();
  p.inertial_numbers = {1e-2, 5e-3};
  EXPECT_THROW(rs::run_sweep(p, {dir, false, true}, b), std::invalid_argument);
  p = synthetic_plan();
  p.steady_from = 2 * p.strain_max;
  try {
    rs::run_sweep(p, {dir, false, true}, b);
    FAIL() << "steady_from beyond strain_max accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("steady_from"), std::string::npos) << e.what();
  }
  EXPECT_EQ(b.samples.load() + b.runs.load(), 0) << "work was done before the input was refused";
  EXPECT_FALSE(fs::exists(dir / "cases"));
  fs::remove_all(dir);
}

TEST(SweepResume, NeverRecomputesFinishedAndIgnoresHalfWritten) {
  const auto dir = fresh_dir("resume");
  const auto p = synthetic_plan();
  const auto cases = rs::enumerate_cases(p);
  {
    SyntheticBackend b;
    const auto s = rs::run_sweep(p, {dir, false, true}, b);
    EXPECT_EQ(b.runs.load(), static_cast<int>(cases.size()));
    EXPECT_EQ(b.samples.load(), 2);  // one per (state, psd), reused by every model and rate
    EXPECT_EQ(s.computed, static_cast<int>(cases.size()));
  }
  // simulate an interruption: case 0 lost its result.json (killed before the rename), case 1
  // has a half-written curve and a stray temporary file
  fs::remove(rs::case_dir(dir, cases[0]) / "result.json");
  fs::remove(rs::case_dir(dir, cases[1]) / "result.json");
  { std::ofstream(rs::case_dir(dir, cases[1]) / "curve.csv") << "step,time_s,gam"; }
  { std::ofstream(rs::case_dir(dir, cases[1]) / "result.json.123.4.tmp") << "{"; }
  const auto before = rs::read_file(rs::case_dir(dir, cases[2]) / "result.json");
  {
    SyntheticBackend b;
    const auto s = rs::run_sweep(p, {dir, true, true}, b);
    EXPECT_EQ(b.runs.load(), 2) << "only the two unfinished cases may run";
    EXPECT_EQ(b.samples.load(), 0) << "samples are reused on resume";
    EXPECT_TRUE(b.ran.count(cases[0].id()) && b.ran.count(cases[1].id()));
    EXPECT_EQ(s.reused, static_cast<int>(cases.size()) - 2);
  }
  EXPECT_EQ(rs::read_file(rs::case_dir(dir, cases[2]) / "result.json"), before);
  EXPECT_FALSE(fs::exists(rs::case_dir(dir, cases[1]) / "result.json.123.4.tmp"));
  EXPECT_EQ(rs::read_csv(rs::case_dir(dir, cases[1]) / "curve.csv").rows.size(), static_cast<std::size_t>(p.curve_points + 1));
  {
    SyntheticBackend b;
    rs::run_sweep(p, {dir, true, true}, b);
    EXPECT_EQ(b.runs.load(), 0) << "a finished sweep recomputes nothing";
  }
  // resuming with another plan is refused before any work
  auto q = p;
  q.strain_max *= 2;
  q.steady_from *= 2;
  SyntheticBackend b;
  EXPECT_THROW(rs::run_sweep(q, {dir, true, true}, b), std::invalid_argument);
  EXPECT_EQ(b.runs.load(), 0);
  fs::remove_all(dir);
}

TEST(SweepFailure, NanFailsThatCaseOnlyAndKeepsPartialCurves) {
  const auto dir = fresh_dir("nan");
  const auto p = synthetic_plan();
  SyntheticBackend b;
  b.nan_model = "relative_constant_torque";
  const auto s = rs::run_sweep(p, {dir, false, true}, b);
  int failed = 0;
  for (const auto& c : s.cases) {
    const bool bad = c.spec.model == b.nan_model;
    EXPECT_EQ(c.status, bad ? rs::CaseStatus::failed : rs::CaseStatus::ok) << c.spec.id();
    failed += bad;
    const auto rows = rs::read_csv(rs::case_dir(dir, c.spec) / "curve.csv").rows.size();
    EXPECT_EQ(rows, bad ? 5u : static_cast<std::size_t>(p.curve_points + 1)) << c.spec.id();
  }
  EXPECT_EQ(s.failed, failed);
  EXPECT_GT(failed, 0);
  fs::remove_all(dir);
}

TEST(SweepReport, ComparisonCsvHasNamedColumnsAndOneRowPerModel) {
  const auto dir = fresh_dir("report");
  const auto p = synthetic_plan();
  SyntheticBackend b;
  const auto s = rs::run_sweep(p, {dir / "sweep", false, true}, b);
  const auto a = rs::analyse_sweep(p, dir / "sweep");
  std::vector<rs::BatteryRecord> battery{{"luding_spring", "objectivity", "max_torque_ratio", 1e-15, 0, 1e-15, "pass"},
                                         {"relative_constant_torque", "objectivity", "max_torque_ratio", 0, 0, 0, "pass"},
                                         {"luding_spring", "hysteresis", "loop_area", 1, 1, 1e-4, "pass"}};
  rs::ReportInputs in{dir, dir / "sweep", battery, "synthetic test", s.wall_seconds, 0, s.computed, s.reused};
  rs::write_report(a, in);
  const auto t = rs::read_csv(dir / "comparison.csv");
  for (const char* col : {"model", "rate_dependence_narrow", "rate_dependence_wide", "steady_stress_ratio"})
    EXPECT_NO_THROW(t.index(col)) << col;
  ASSERT_EQ(t.rows.size(), p.models.size());
  EXPECT_EQ(t.text("model"), p.models);
  EXPECT_EQ(t.text("objectivity")[1], "pass");
  EXPECT_EQ(t.text("hysteresis")[0], "n/a");
  // synthetic curves: luding_spring has no rate term (R = 0); relative_constant_torque's fast
  // curve is (1 + 0.05 ln 20) times the slow one: R = ε/(1 + ε/2)
  const double eps = 0.05 * std::log(p.inertial_numbers[1] / p.inertial_numbers[0]), ref = eps / (1 + eps / 2);
  EXPECT_NEAR(t.numbers("rate_dependence_narrow")[0], ref, 1e-6 * ref) << "reference " << ref;
  EXPECT_NEAR(t.numbers("rate_dependence_narrow")[1], 0.0, 1e-12);
  EXPECT_TRUE(fs::exists(dir / "report.md"));
  EXPECT_TRUE(fs::exists(dir / "curves.csv"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "tau_over_p.gp"));
  fs::remove_all(dir);
}

// The seed-000 verdict follows the numbers: a clear ordering agrees, the reverse contradicts, a
// gap within 2σ (σ = noise floors combined / sqrt(states)) is inconclusive.
TEST(SeedFinding, VerdictFollowsTheNumbers) {
  auto rows_with = [](double r13, double r45, double noise) {
    std::vector<rs::ModelRow> rows;
    for (int i = 1; i <= 5; ++i) {
      rs::ModelRow m;
      m.label = "M" + std::to_string(i);
      m.rate_dependence_narrow = i <= 3 ? r13 : r45;
      m.rate_dependence_wide = i <= 4 ? r13 : r45;
      m.noise_narrow = m.noise_wide = noise;
      rows.push_back(m);
    }
    return rows;
  };
  auto t = rs::test_seed_000(rows_with(0.3, 0.05, 0.02), 2);
  EXPECT_EQ(t.narrow, "agrees") << t.text;
  EXPECT_EQ(t.wide, "agrees") << t.text;
  t = rs::test_seed_000(rows_with(0.05, 0.3, 0.02), 2);
  EXPECT_EQ(t.narrow, "contradicts") << t.text;
  // gap 0.02, σ = sqrt(2) 0.02/sqrt(2) = 0.02 < gap/2 fails: inconclusive
  t = rs::test_seed_000(rows_with(0.12, 0.10, 0.02), 2);
  EXPECT_EQ(t.narrow, "inconclusive") << t.text;
  auto rows = rows_with(0.3, 0.05, 0.02);
  rows.pop_back();
  EXPECT_FALSE(rs::test_seed_000(rows, 2).evaluated);
}

// The real solver on the tiny preset: finished cases, a snapshot each, and the same curves
// with 1 and 2 concurrent cases.
TEST(SweepSolver, TinySweepRunsAndDoesNotDependOnConcurrency) {
  auto p = rs::make_preset("tiny");
  const auto d1 = fresh_dir("solver1"), d2 = fresh_dir("solver2");
  auto backend = rs::make_solver_backend();
  p.jobs = 1;
  const auto s1 = rs::run_sweep(p, {d1, false, true}, *backend);
  p.jobs = 2;
  rs::run_sweep(p, {d2, false, true}, *backend);
  for (const auto& c : s1.cases) {
    EXPECT_NE(c.status, rs::CaseStatus::failed) << c.spec.id();
    EXPECT_TRUE(fs::exists(rs::case_dir(d1, c.spec) / "snapshot.dump")) << c.spec.id();
    EXPECT_EQ(rs::read_file(rs::case_dir(d1, c.spec) / "curve.csv"), rs::read_file(rs::case_dir(d2, c.spec) / "curve.csv"))
        << c.spec.id() << ": results depend on the number of concurrent cases";
  }
  const auto a = rs::analyse_sweep(p, d1);
  const auto rows = rs::comparison_table(a, {});
  EXPECT_EQ(rows.size(), p.models.size());
  fs::remove_all(d1);
  fs::remove_all(d2);
}

// The static state in an assembly (decide.hpp hold_rows) on the real solver: after the shear
// stops (servo on), M5's spring arrests the packing, M3's sign law (no static state) lets it keep
// compacting. Tiny preset, one PSD, two packings, a hold of 2000 contact times after the faster
// rate. Measured when written, over the hold's second half: Δε_v 3e-9 (M5) and −2.0e-6 (M3),
// Δ(τ/P) −7.5e-7 (M5) and −0.0044 (M3) (the decisive run's 512 disks: ~1e-7 and 2e-4 … 1e-3).
TEST(SweepSolver, HoldPhaseSpringArrestsSignLawCreeps) {
  auto p = rs::make_preset("tiny");
  p.psds.resize(1);
  p.inertial_numbers = {0.0025, 0.005};
  p.hold_time = 2000;
  p.n_packings = 2;
  p.jobs = 2;
  rs::validate(p);
  const auto d = fresh_dir("hold");
  auto backend = rs::make_solver_backend();
  rs::run_sweep(p, {d, false, true}, *backend);
  const auto holds = rs::hold_rows(rs::analyse_sweep(p, d), d);
  double creep_m5 = std::nan(""), creep_m3 = std::nan(""), relax_m5 = std::nan(""), relax_m3 = std::nan("");
  for (const auto& h : holds) {
    std::printf("[hold] %s: n %d, d eps_v %.3g +- %.2g, d tau/P %.3g, KE end/start %.3g\n", h.model.c_str(),
                h.creep_ev.n(), h.creep_ev.mean, h.creep_ev.se, h.relax_tau.mean, h.ke_end.mean);
    EXPECT_EQ(h.creep_ev.n(), 2) << h.model;
    if (h.model == "luding_spring") creep_m5 = h.creep_ev.mean, relax_m5 = h.relax_tau.mean;
    if (h.model == "relative_constant_torque") creep_m3 = h.creep_ev.mean, relax_m3 = h.relax_tau.mean;
  }
  ASSERT_TRUE(std::isfinite(creep_m5) && std::isfinite(creep_m3)) << "both models must have hold rows";
  // a spring law with a static state arrests: its volume and stress stay put ...
  EXPECT_LT(std::abs(creep_m5), 1e-7);
  EXPECT_LT(std::abs(relax_m5), 1e-4);
  // ... a sign law keeps compacting and relaxing, by more than 10× those bounds
  EXPECT_GT(std::abs(creep_m3), 1e-6);
  EXPECT_GT(std::abs(relax_m3), 1e-3);
  fs::remove_all(d);
}

// One vocabulary: curve.csv's header, the curve block of units.csv and curve_columns() are the
// one list CurveRow::fields(); the solver's curve rows (`rollbench run --csv`) name every
// quantity the two share with the same name, unit and meaning; the committed decisive cases
// (results/seed000) are read with that list; a status word is parsed in one place and an
// unknown one is refused naming it.
TEST(SweepVocabulary, CurveHeaderUnitsAndSolverRowsAreOneList) {
  const auto dir = fresh_dir("vocabulary");
  const auto p = synthetic_plan();
  SyntheticBackend b;
  rs::run_sweep(p, {dir, false, true}, b);
  const auto cols = rs::curve_columns();
  const auto first = rs::enumerate_cases(p).front();
  EXPECT_EQ(rs::read_csv(rs::case_dir(dir, first) / "curve.csv").columns, cols);
  const auto a = rs::analyse_sweep(p, dir);
  rs::write_sweep_tables(a, dir);
  const rs::CsvTable units = rs::read_csv(dir / "units.csv");
  EXPECT_EQ(units.columns, (std::vector<std::string>{"column", "unit", "meaning"}));
  const auto names = units.text("column");
  const auto at = std::find(names.begin(), names.end(), cols.front());
  ASSERT_NE(at, names.end());
  std::vector<std::string> block(at, at + std::min<std::ptrdiff_t>(names.end() - at, cols.size()));
  EXPECT_EQ(block, cols) << "units.csv lists the curve columns in curve.csv's order";
  std::set<std::string> seen;
  for (const auto& n : names) EXPECT_TRUE(seen.insert(n).second) << "units.csv lists " << n << " twice";

  // the same quantity under the same name, unit and meaning in the solver's rows
  std::map<std::string, std::pair<std::string, std::string>> solver;
  for (const auto& r : rollbench::assemblies::units_rows<rollbench::assemblies::CurveRow>()) solver[r[0]] = {r[1], r[2]};
  int shared = 0;
  for (const auto& r : rollbench::assemblies::units_rows<rs::CurveRow>()) {
    const auto it = solver.find(r[0]);
    if (it == solver.end()) continue;
    ++shared;
    EXPECT_EQ(it->second, std::make_pair(r[1], r[2])) << r[0];
  }
  EXPECT_EQ(shared, 15) << "the columns both rows carry (all but the sweep's five derived ones)";
  for (const char* q : {"gamma", "tau_over_p", "solid_fraction", "spin_over_vorticity"}) EXPECT_TRUE(solver.count(q)) << q;

  // the committed decisive results: every case's curve.csv has exactly these columns
#ifdef ROLLBENCH_SOURCE_DIR
  const fs::path committed = fs::path(ROLLBENCH_SOURCE_DIR) / "results/seed000/sweep/cases";
  if (fs::exists(committed)) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(committed)) {
      if (!fs::exists(e.path() / "curve.csv") || n >= 20) continue;
      const auto t = rs::read_csv(e.path() / "curve.csv");
      EXPECT_EQ(t.columns, cols) << e.path();
      const auto rows = rs::curve_rows(t);
      ASSERT_EQ(rows.size(), t.rows.size());
      EXPECT_EQ(rs::num(rows.back().gamma), t.rows.back()[t.index("gamma")]) << e.path();
      ++n;
    }
    EXPECT_EQ(n, 20);
  }
#endif

  EXPECT_EQ(rs::parse_word<rs::CaseStatus>("ledger_open", "test"), rs::CaseStatus::ledger_open);
  for (auto s : {rs::CaseStatus::ok, rs::CaseStatus::ledger_open, rs::CaseStatus::failed, rs::CaseStatus::missing})
    EXPECT_EQ(rs::parse_word<rs::CaseStatus>(rs::to_string(s), "test"), s);
  for (auto v : {rs::Verdict::rate_dependent, rs::Verdict::rate_independent, rs::Verdict::undecided})
    EXPECT_EQ(rs::parse_word<rs::Verdict>(rs::to_string(v), "test"), v);
  try {
    rs::parse_word<rs::CaseStatus>("done", "result.json of x");
    ADD_FAILURE() << "unknown status accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("result.json of x: case status 'done' is unknown; valid: ok, ledger_open, failed, missing"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// A preset's JSON keys, ranges and order are Preset::fields(): every built-in preset survives
// preset → plan.json → preset unchanged, the decisive preset's plan.json is still byte for byte
// the committed one (results/seed000/sweep/plan.json, compared on --resume), and a wrong-typed,
// non-whole, out-of-range or missing field is refused naming field, value and allowed range.
TEST(SweepVocabulary, PresetFieldsRoundTripAndRefuseBadFields) {
  for (const auto& name : rs::preset_names()) {
    const auto p = rs::make_preset(name);
    const std::string j = rs::plan_json(p);
    EXPECT_EQ(rs::plan_json(rs::preset_from_json(j, "round trip of " + name)), j) << name;
  }
#ifdef ROLLBENCH_SOURCE_DIR
  const fs::path committed = fs::path(ROLLBENCH_SOURCE_DIR) / "results/seed000/sweep/plan.json";
  if (fs::exists(committed)) {
    EXPECT_EQ(rs::plan_json(rs::make_preset("decisive")), rs::read_file(committed));
  }
#endif
  const auto base = nlohmann::ordered_json::parse(rs::plan_json(rs::make_preset("tiny")));
  auto refused = [&](const std::string& key, const nlohmann::ordered_json& v) -> std::string {
    auto j = base;
    if (v.is_discarded()) j.erase(key);
    else j[key] = v;
    try {
      rs::preset_from_json(j.dump(), "preset file 'x.json'");
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  auto has = [](const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; };
  std::string m = refused("n_blocks", 2.5);
  EXPECT_TRUE(has(m, "preset file 'x.json': 'n_blocks' = 2.5 is not allowed; allowed [2, 1e+06], a whole number")) << m;
  m = refused("restitution", 1.5);
  EXPECT_TRUE(has(m, "'restitution' = 1.5 is not allowed; allowed (0, 1]")) << m;
  m = refused("mu", "half");
  EXPECT_TRUE(has(m, "'mu' = \"half\" is not allowed; allowed [0, inf)")) << m;
  m = refused("strain_max", nlohmann::ordered_json(nlohmann::ordered_json::value_t::discarded));
  EXPECT_TRUE(has(m, "'strain_max' is missing")) << m;
  m = refused("psds", nlohmann::ordered_json::array({{{"name", "narrow"}, {"r_min_m", -1e-4}, {"r_max_m", 4e-4}}}));
  EXPECT_TRUE(has(m, "psds[]: 'r_min_m' = -0.0001 is not allowed; allowed (0, inf) m")) << m;
  m = refused("mu_rr", 0.1);
  EXPECT_TRUE(has(m, "unknown key 'mu_rr'") && has(m, "mu_r")) << m;
}
