// rollbench — the biaxial-test measures and the shear-band finder (biaxial_analysis.hpp) on
// constructed inputs whose answers are known in closed form: a stress–strain curve with a given
// initial slope, Poisson's ratio, peak, residual and dilation rate; displacement fields on a
// jittered lattice of disks with a band of given angle and width (tanh or erf displacement jump),
// a homogeneous pure shear, a rigid rotation, and noise; bad input. Each tolerance is stated
// beside its assertion with the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include "rollbench/assemblies/biaxial_analysis.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::assemblies {
namespace {

constexpr double kDeg = kPi / 180.0;

// ------------------------------------------------------------------------------------------------
// The closed-form curve. Deviator q(ε1) = E ε1 / (1 + a ε1 + b ε1²): initial slope E, peak at
// ε_p = 1/sqrt(b) of height q_p = E ε_p / (2 + a ε_p) (dq/dε = 0 ⇔ 1 − b ε² = 0); then blended by
// a smooth step S (0 before e_s1, 1 after e_s2, C¹) into a residual q_r:
// q = (1 − S) q_h + S q_r ≤ max(q_h, q_r) ≤ q_p, so the peak stays where it was.
// Lateral strain: dε3/dε1 = −ν + (r_d + ν) T(ε1), T = ½(1 + tanh((ε1 − e_c)/w)), with
// r_d = −(1 + sin ψ)/(1 − sin ψ), so that on the plateau (T = 1) −dε_v/d(ε1 − ε3) = sin ψ exactly;
// integrated: ε3 = −ν ε1 + (r_d + ν) ½ [ε1 + w ln(cosh((ε1 − e_c)/w) / cosh(e_c/w))].
struct Curve {
  double sigma3 = 1e5;   // N/m
  double E = 1.5e7;      // N/m: E/σ3 = 150, seed 001's E/K_n ≈ 0.3 with σ3/K_n = 2e-3
  double nu = 0.25;
  double eps_p = 0.04;
  double q_p = 2e5;      // = 2 σ3: sin φ = q_p/(q_p + 2 σ3) = ½, φ = 30°
  double q_r = 1e5;      // = σ3: sin φ_r = 1/3
  double psi_deg = 15;
  double e_c = 0.015, w = 0.002;
  double e_s1 = 0.06, e_s2 = 0.09;
  double b() const { return 1.0 / (eps_p * eps_p); }
  double a() const { return (E * eps_p / q_p - 2.0) / eps_p; }
  double q(double e) const {
    const double qh = E * e / (1.0 + a() * e + b() * e * e);
    double S = 0;
    if (e >= e_s2) S = 1;
    else if (e > e_s1) {
      const double t = (e - e_s1) / (e_s2 - e_s1);
      S = t * t * (3 - 2 * t);
    }
    return (1 - S) * qh + S * q_r;
  }
  double eps3(double e) const {
    const double s = std::sin(psi_deg * kDeg);
    const double rd = -(1 + s) / (1 - s);
    return -nu * e + (rd + nu) * 0.5 * (e + w * std::log(std::cosh((e - e_c) / w) / std::cosh(e_c / w)));
  }
  // rows at ε1 = k / 1e5 (a division: k = 100 is exactly the double nearest 1e-3)
  std::vector<BiaxialPoint> rows(double eps_end = 0.15) const {
    std::vector<BiaxialPoint> c;
    for (int k = 0; k / 1e5 <= eps_end + 1e-12; ++k) {
      const double e = k / 1e5;
      c.push_back({e, eps3(e), sigma3 + q(e), sigma3});
    }
    return c;
  }
};

TEST(BiaxialCurve, ClosedFormCurveGivesModulusPoissonFrictionAndDilation) {
  const Curve cv;
  ASSERT_NEAR(cv.a(), 25.0, 1e-9);  // (E ε_p / q_p − 2)/ε_p = (3 − 2)/0.04
  const auto rows = cv.rows();
  BiaxialAnalysisOptions o;
  o.eps_fit = 2e-4;
  const BiaxialSummary s = summarise_biaxial(rows, o);

  // The least-squares slope over the symmetric grid ε ∈ {0, h, …, L} of q = E(ε − a ε² + a b ε⁴ …)
  // (the ε³ coefficient is a² − b = 0 here) is E (1 − a L) + O(E a b L³): x² on [0, L] has slope L.
  // a b L³ = 1.25e-7, so the relative tolerance 1e-5 tests the fit, and 1 % the modulus itself.
  const double L = 2e-4;
  EXPECT_NEAR(s.young_modulus / (cv.E * (1 - cv.a() * L)), 1.0, 1e-5);
  EXPECT_NEAR(s.young_modulus / cv.E, 1.0, 0.01);
  EXPECT_EQ(s.young_fit.n, 21u);
  // ν: the tanh term's slope at ε1 = 0 is (r_d + ν) ½(1 − tanh 7.5) ≈ −4.4e-7
  EXPECT_NEAR(s.poisson_ratio, cv.nu, 1e-5);

  // peak: q_p at ε_p exactly (σ3 constant, so the ratio peaks with the deviator)
  EXPECT_NEAR(s.peak_deviator / cv.q_p, 1.0, 1e-12);
  EXPECT_NEAR(s.eps1_at_peak, cv.eps_p, 1e-12);
  EXPECT_NEAR(s.peak_friction_deg, 30.0, 1e-9);
  // residual: the last 20 % (ε1 ≥ 0.12) lies after the blend (ε1 ≥ 0.09): sin φ_r = 1/3
  EXPECT_NEAR(s.residual_friction_deg, std::asin(1.0 / 3.0) / kDeg, 1e-9);
  EXPECT_NEAR(s.residual_ratio_sd, 0.0, 1e-12);
  // dilation: on the plateau (ε1 > e_c + 5 w, 1 − T < 1e-4 and falling) the slope is sin ψ; the
  // steepest window lies there, and the window centred on the peak (0.035–0.045) too
  EXPECT_NEAR(s.dilation_deg, cv.psi_deg, 1e-3);
  EXPECT_GT(s.eps1_at_dilation, cv.e_c + 5 * cv.w);
  EXPECT_NEAR(s.dilation_at_peak_deg, cv.psi_deg, 1e-3);
}

TEST(BiaxialCurve, ElasticWindowHasTheBiasItsClosedFormPredicts) {
  // eps_fit = 1e-3: E_fit = E (1 − a L) = E (1 − 0.025), to a b L³ = 1.6e-5
  const Curve cv;
  BiaxialAnalysisOptions o;
  o.eps_fit = 1e-3;
  const BiaxialSummary s = summarise_biaxial(cv.rows(), o);
  EXPECT_EQ(s.young_fit.n, 101u);
  EXPECT_NEAR(s.young_modulus / (cv.E * (1 - cv.a() * 1e-3)), 1.0, 5e-5);
  EXPECT_NEAR(s.poisson_ratio, cv.nu, 1e-5);
}

TEST(BiaxialCurve, ElasticInversionRecoversModuliWhenSigma3Drifts) {
  // A lagging servo: σ3 rises with σ1, dσ3 = κ dσ1. Exact 2D isotropic elasticity in increments
  // (dε1 = (dσ1 − ν dσ3)/E, dε3 = (dσ3 − ν dσ1)/E) along that path: dσ1/dε1 = S = E/(1 − ν κ),
  // dε3/dε1 = S (κ − ν)/E. The inversion gives E and ν back (to rounding); the constant-σ3
  // readings are off by the closed-form amounts: d(σ1 − σ3)/dε1 = S (1 − κ), −dε3/dε1 = S (ν − κ)/E.
  const double E = 1.5e7, nu = 0.25, kappa = 0.08, sigma0 = 1e5;
  const double S = E / (1 - nu * kappa);
  std::vector<BiaxialPoint> rows;
  for (int k = 0; k <= 2000; ++k) {  // to ε1 = 0.02: the dilation measure needs one 0.01 window
    const double e = k / 1e5;
    rows.push_back({e, S * (kappa - nu) / E * e, sigma0 + S * e, sigma0 + kappa * S * e});
  }
  BiaxialAnalysisOptions o;
  o.eps_fit = 2e-3;
  const BiaxialSummary s = summarise_biaxial(rows, o);
  EXPECT_NEAR(s.young_modulus / E, 1.0, 1e-9);  // a linear curve: the fits are exact to rounding
  EXPECT_NEAR(s.poisson_ratio, nu, 1e-9);
  EXPECT_NEAR(s.young_modulus_se / E, 0.0, 1e-9);
  EXPECT_NEAR(s.young_fit.slope / (S * (1 - kappa)), 1.0, 1e-9);     // 6.1 % below E here
  EXPECT_NEAR(s.poisson_fit.slope, S * (nu - kappa) / E, 1e-9);      // 0.171, not 0.25
  EXPECT_NEAR(s.sigma3_fit.slope / (kappa * S), 1.0, 1e-9);
}

TEST(BiaxialCurve, NoisyCurveGivesSlopesWithinTheirStandardErrors) {
  const Curve cv;
  auto rows = cv.rows();
  std::mt19937_64 rng(7);
  const double sd_q = 200.0, sd_e3 = 1e-6;  // 0.1 % of the peak; 1e-6 strain
  std::normal_distribution<double> nq(0.0, sd_q), ne(0.0, sd_e3);
  for (auto& r : rows) {
    r.sigma1 += nq(rng);
    r.eps3 += ne(rng);
  }
  BiaxialAnalysisOptions o;
  o.eps_fit = 1e-3;  // 101 rows
  const BiaxialSummary s = summarise_biaxial(rows, o);
  // the noise-free slope over [0, L]: E (1 − a L) to a b L³ = 1.6e-5 relative
  const double L = 1e-3, E_expected = cv.E * (1 - cv.a() * L);
  // the standard error of an OLS slope: sd / sqrt(Σ (x − x̄)²), 101 points of spacing h:
  // Σ (x − x̄)² = h² m (m + 1)(m + 2)/12, m = 100. The residuals hold the noise and the curve's
  // own departure from a line, E a (x² − best line), of variance (E a)² L⁴/180 (28 N/m here,
  // beside sd_q = 200).
  const double sxx = 1e-10 * 100.0 * 101.0 * 102.0 / 12.0;
  const double misfit = cv.E * cv.a() * L * L / std::sqrt(180.0);
  const double se_E = std::hypot(sd_q, misfit) / std::sqrt(sxx), se_nu = sd_e3 / std::sqrt(sxx);
  // reported standard errors within 20 % of the known ones (99 degrees of freedom: ~7 % scatter)
  EXPECT_NEAR(s.young_modulus_se / se_E, 1.0, 0.2);
  EXPECT_NEAR(s.poisson_ratio_se / se_nu, 1.0, 0.2);
  // estimates within 4 standard errors (plus the model's own 1.6e-5 E) of the known slopes
  EXPECT_NEAR(s.young_modulus, E_expected, 4 * se_E + 1.6e-5 * cv.E);
  EXPECT_NEAR(s.poisson_ratio, cv.nu, 4 * se_nu);
  // the peak secant angle of a noisy curve is the maximum of noisy ratios: biased up by a few
  // sd_q/(q_p + 2σ3) = 5e-4 in sin φ (≈ 0.07°); 0.3° allows 6 of them
  EXPECT_NEAR(s.peak_friction_deg, 30.0, 0.3);
  // dilation: each window's slope has a standard error ~6e-6 (1000 rows); the steepest of ~14000
  // windows is biased up by a few of them; 0.05° is 1.3e-4 in sin ψ
  EXPECT_NEAR(s.dilation_deg, cv.psi_deg, 0.05);
  EXPECT_GT(s.dilation_se_deg, 0.0);
  EXPECT_LT(s.dilation_se_deg, 0.01);
}

TEST(BiaxialCurve, SteepestAndAtPeakDilationDifferWhenTheRateRisesAfterThePeak) {
  // ε3 piecewise linear in ε1 (continuous): −ν up to 0.01, then a dilation rate sin ψ_a = 0.1 up
  // to 0.06, then sin ψ_b = 0.3: dε3/dε1 = r = −(1 + s)/(1 − s) for −dε_v/dγ = s. The peak
  // deviator (0.04) has its 1 % window [0.035, 0.045] inside the first dilating stretch, the
  // steepest windows lie after 0.06: ψ at peak = asin 0.1, steepest = asin 0.3, both exact for
  // straight stretches (tolerance 1e-6 degrees, rounding).
  const Curve cv;
  auto rows = cv.rows();
  const auto r_of = [](double s) { return -(1 + s) / (1 - s); };
  for (auto& row : rows) {
    const double e = row.eps1;
    double e3 = -cv.nu * std::min(e, 0.01);
    if (e > 0.01) e3 += r_of(0.1) * (std::min(e, 0.06) - 0.01);
    if (e > 0.06) e3 += r_of(0.3) * (e - 0.06);
    row.eps3 = e3;
  }
  const BiaxialSummary s = summarise_biaxial(rows);
  EXPECT_NEAR(s.dilation_deg, std::asin(0.3) / kDeg, 1e-6);
  EXPECT_GE(s.eps1_at_dilation, 0.06 + 0.005 - 1e-9);
  EXPECT_NEAR(s.dilation_at_peak_deg, std::asin(0.1) / kDeg, 1e-6);
  EXPECT_NEAR(s.poisson_ratio, cv.nu, 1e-9);
}

TEST(BiaxialCurve, FitLineOfAnExactLineHasZeroStandardError) {
  const LinearFit f = fit_line({0, 1, 2, 3}, {1, 3, 5, 7}, "test");
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_DOUBLE_EQ(f.intercept, 1.0);
  EXPECT_NEAR(f.slope_se, 0.0, 1e-14);
  // y = x² on {0, 1, 2}: slope 2, residuals (1/3, −2/3, 1/3), se = sqrt((2/3)/1 / 2) = sqrt(1/3)
  const LinearFit g = fit_line({0, 1, 2}, {0, 1, 4}, "test");
  EXPECT_NEAR(g.slope, 2.0, 1e-14);
  EXPECT_NEAR(g.slope_se, std::sqrt(1.0 / 3.0), 1e-14);
}

void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& words) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& w : words) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not in: " << msg;
  }
}

TEST(BiaxialCurve, BadInputIsAnInputErrorNamingTheRowAndField) {
  const Curve cv;
  const auto good = cv.rows(0.05);
  expect_input_error([&] { summarise_biaxial(std::vector<BiaxialPoint>(good.begin(), good.begin() + 3)); },
                     {"3 rows", "min_fit_points"});
  auto bad = good;
  bad[7].sigma1 = std::nan("");
  expect_input_error([&] { summarise_biaxial(bad); }, {"row 7", "sigma1", "nan"});
  bad = good;
  bad[5].eps1 = bad[4].eps1;
  expect_input_error([&] { summarise_biaxial(bad); }, {"row 5", "eps1", "strictly increasing"});
  bad = good;
  bad[9].eps3 = INFINITY;
  expect_input_error([&] { summarise_biaxial(bad); }, {"row 9", "eps3", "inf"});
  bad = good;
  bad[2].sigma3 = -1.0;
  expect_input_error([&] { summarise_biaxial(bad); }, {"row 2", "sigma3", "-1"});
  BiaxialAnalysisOptions o;
  o.eps_fit = 3e-5;  // 4 rows in [0, 3e-5]
  expect_input_error([&] { summarise_biaxial(good, o); }, {"eps_fit", "4 rows"});
  o = {};
  o.residual_fraction = 1.5;
  expect_input_error([&] { summarise_biaxial(good, o); }, {"residual_fraction", "1.5"});
  o = {};
  o.dilation_window = 0.2;  // wider than the curve
  expect_input_error([&] { summarise_biaxial(good, o); }, {"dilation_window", "0.2"});
  // a lateral strain shortening three times faster than the axial: −dε_v/dγ = −4/(−2) = 2, no sine
  bad = good;
  for (auto& r : bad) r.eps3 = 3.0 * r.eps1;
  expect_input_error([&] { summarise_biaxial(bad); }, {"dilation slope", "not a sine"});
}

TEST(BiaxialCurve, TheoreticalOrientations) {
  // seed 001 eqs. 12–13 with φ = 30°, ψ = 10°: 60, 50 and their mean 55
  const BandOrientations b = theoretical_band_orientations(30.0, 10.0);
  EXPECT_DOUBLE_EQ(b.mohr_coulomb, 60.0);
  EXPECT_DOUBLE_EQ(b.roscoe, 50.0);
  EXPECT_DOUBLE_EQ(b.arthur_vardoulakis, 55.0);
  expect_input_error([] { theoretical_band_orientations(95.0, 10.0); }, {"phi", "95"});
  expect_input_error([] { theoretical_band_orientations(30.0, std::nan("")); }, {"psi", "nan"});
}

// ------------------------------------------------------------------------------------------------
// Displacement fields on a jittered lattice: 40 × 80 sites of spacing 0.15 in a 6 × 12 box, each
// moved by up to ±0.3 spacing; radii uniform in [0.06, 0.075], so D50 (the median diameter) is
// 0.135 and the box is 44 × 89 D50.
constexpr double kD50 = 0.135;
const Box2D kBox{0.0, 6.0, 0.0, 12.0};

DisplacementField lattice(std::uint64_t seed) {
  DisplacementField f;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jit(-0.3, 0.3), rad(0.06, 0.075);
  const double h = 0.15;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 80; ++j) {
      f.x.push_back((i + 0.5 + jit(rng)) * h);
      f.y.push_back((j + 0.5 + jit(rng)) * h);
      f.radius.push_back(rad(rng));
    }
  f.ux.assign(f.x.size(), 0.0);
  f.uy.assign(f.x.size(), 0.0);
  return f;
}

enum class Jump { tanh_profile, erf_profile };

// A band of direction θ (from +x), centre line X·n = c (n = (−sin θ, cos θ)), displacement
// jump Δ along t = (cos θ, sin θ) with profile width w, on a uniform simple shear e along the
// band: u = t [e p + (Δ/2) J((p − c)/w)], J = tanh, or erf with w = sqrt(2) σ. Then
// H = t ⊗ n (e + (Δ/2w) J'), and the max shear strain (Mohr radius of sym H, half of |t⊗n|'s 1) is
//   ε_d(p) = e/2 + (Δ/4w) J'((p − c)/w),  J' = sech² (tanh) or (2/sqrt π) exp(−z²) (erf).
void add_band(DisplacementField& f, double theta_deg, double c, double delta, double w, double e, Jump jump) {
  const double th = theta_deg * kDeg, tx = std::cos(th), ty = std::sin(th), nx = -ty, ny = tx;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const double p = f.x[i] * nx + f.y[i] * ny;
    const double z = (p - c) / w;
    const double s = e * p + 0.5 * delta * (jump == Jump::tanh_profile ? std::tanh(z) : std::erf(z));
    f.ux[i] += s * tx;
    f.uy[i] += s * ty;
  }
}

// The profile the finder measures: the least-squares gradient over a disk of radius R of a field
// varying along n only is, in the continuum limit, ∫ f'(p + s) K(s) ds with
// K(s) = 8/(3π R⁴) (R² − s²)^{3/2} (integrate ∫ f(p + s) s · 2 sqrt(R² − s²) ds / (π R⁴/4) by parts;
// K integrates to 1, variance R²/6). The full width at half maximum of (J' ∗ K) by quadrature
// and bisection, in units of w. The finder's 1-D50 bins and its (¼, ½, ¼) smoothing add a
// variance 7 b²/12 ≈ 0.6 D50² to the profile's (~20–40 D50² here): ≲ 1 % of the width, inside
// the tolerances below, and not modelled.
double expected_fwhm(double w, double R, Jump jump) {
  const auto Jp = [&](double z) {
    return jump == Jump::tanh_profile ? 1.0 / (std::cosh(z) * std::cosh(z)) : 2.0 / std::sqrt(kPi) * std::exp(-z * z);
  };
  const auto smoothed = [&](double p) {
    const int n = 2000;  // Simpson on [−R, R]
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
      const double s = -R + 2 * R * k / n;
      const double K = std::pow(std::max(0.0, R * R - s * s), 1.5);
      const double wk = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      sum += wk * K * Jp((p + s) / w);
    }
    return sum * (2 * R / n) / 3 * 8 / (3 * kPi * std::pow(R, 4));
  };
  const double half = 0.5 * smoothed(0.0);
  double lo = 0, hi = 10 * w + R;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (smoothed(mid) > half ? lo : hi) = mid;
  }
  return 2 * lo;
}

// the acute angle between two directions (degrees)
double angle_diff(double a, double b) {
  double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

struct BandCase {
  double theta_deg, fwhm_d50;
  Jump jump;
  double offset;  // the centre line's distance from the box centre along n, m
};

void check_band(const BandCase& bc, double noise_u, double thickness_tol, std::uint64_t seed) {
  auto f = lattice(seed);
  // the profile width w from the raw FWHM: sech²: 2 w acosh(sqrt 2); exp(−z²): 2 w sqrt(ln 2)
  const double fwhm = bc.fwhm_d50 * kD50;
  const double w = bc.jump == Jump::tanh_profile ? fwhm / (2 * std::acosh(std::sqrt(2.0))) : fwhm / (2 * std::sqrt(std::log(2.0)));
  const double th = bc.theta_deg * kDeg;
  const double c = (-3.0 * std::sin(th) + 6.0 * std::cos(th)) + bc.offset;  // through the centre, shifted
  // peak strain of the band 4× the background: (Δ/4w) J'(0) = 0.02, e/2 = 0.005
  const double jp0 = bc.jump == Jump::tanh_profile ? 1.0 : 2.0 / std::sqrt(kPi);
  const double delta = 0.02 * 4 * w / jp0;
  add_band(f, bc.theta_deg, c, delta, w, 0.01, bc.jump);
  if (noise_u > 0) {
    std::mt19937_64 rng(seed + 100);
    std::normal_distribution<double> nd(0.0, noise_u);
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      f.ux[i] += nd(rng);
      f.uy[i] += nd(rng);
    }
  }
  const ShearBandOptions o;  // R = 3 D50, 1-D50 bins
  const ShearBand sb = find_shear_band(f, kBox, o);
  const double expected = expected_fwhm(w, 3 * sb.d50, bc.jump) / kD50;
  SCOPED_TRACE("band " + std::to_string(bc.theta_deg) + " deg, raw FWHM " + std::to_string(bc.fwhm_d50) +
               " D50, expected measured " + std::to_string(expected) + " D50, noise " + std::to_string(noise_u));
  std::printf("  band %.1f deg (%s, raw FWHM %.1f D50, noise %.4g m): found %.3f deg (coarse %.1f, se %.3f), "
              "thickness %.2f D50 (expected %.2f), Gaussian FWHM %.2f, index %.3f\n",
              bc.theta_deg, bc.jump == Jump::tanh_profile ? "tanh" : "erf", bc.fwhm_d50, noise_u, sb.orientation_deg,
              sb.orientation_coarse_deg, sb.orientation_se_deg, sb.thickness_d50, expected, sb.gauss_fwhm_d50,
              sb.localisation_index);
  // D50 is the median diameter of ~3200 radii uniform in [0.06, 0.075]: 0.135 to ~0.5 %
  EXPECT_NEAR(sb.d50 / kD50, 1.0, 0.01);
  EXPECT_TRUE(sb.distinct);
  EXPECT_TRUE(sb.refined);
  EXPECT_TRUE(sb.thickness_resolved);
  // orientation within 1° (the brief's requirement)
  EXPECT_LT(angle_diff(sb.orientation_deg, bc.theta_deg), 1.0) << "found " << sb.orientation_deg;
  const double acute = bc.theta_deg <= 90 ? bc.theta_deg : 180 - bc.theta_deg;
  EXPECT_NEAR(sb.orientation_acute_deg, acute, 1.0);
  // thickness within the stated relative tolerance of the analytically smoothed profile's FWHM
  EXPECT_NEAR(sb.thickness_d50 / expected, 1.0, thickness_tol) << "thickness " << sb.thickness_d50;
  // the centre line (midway between the half-maximum crossings) within 0.2 D50 of the constructed
  // one, 1 D50 with noise (30 samples: at most 0.07 D50 clean, 0.56 D50 with this noise)
  EXPECT_NEAR(sb.centre, c, (noise_u > 0 ? 1.0 : 0.2) * kD50);
  // background e/2 = 0.005 and peak 0.005 + 0.02 · (J' ∗ K)(0)/J'(0) (≤ 0.025): the index is
  // near (0.02)/(0.03) = 0.67; above 0.5 in every case here
  EXPECT_NEAR(sb.background_shear, 0.005, noise_u > 0 ? 0.003 : 5e-4);
  EXPECT_GT(sb.localisation_index, 0.5);
}

TEST(ShearBand, TanhBandAt55DegreesThroughTheCentre) {
  check_band({55.0, 10.0, Jump::tanh_profile, 0.0}, 0.0, 0.10, 1);
}

TEST(ShearBand, ErfBandAt62DegreesFallingToTheRightAndOffCentre) {
  // direction 118° from +x: acute angle 62° to the σ3 axis, the conjugate of a 62° band
  check_band({118.0, 14.0, Jump::erf_profile, 0.8}, 0.0, 0.10, 2);
}

TEST(ShearBand, TanhBandAt62DegreesWide) {
  check_band({62.0, 18.0, Jump::tanh_profile, -0.5}, 0.0, 0.10, 3);
}

TEST(ShearBand, NoisyBandIsStillFound) {
  // displacement noise of sd 0.003 m = 0.022 D50 per component: strain noise of the order of the
  // background strain; thickness within 15 %
  check_band({55.0, 12.0, Jump::tanh_profile, 0.3}, 0.003, 0.15, 4);
}

TEST(ShearBand, OfTwoConjugateBandsTheStrongerIsFound) {
  // 55° (peak strain 0.02 above the background 0.005) crossed at the centre by a 125° band of
  // 0.7 of its strength (no background of its own), both 10 D50 wide. The crossing is not
  // symmetric about the first band's normal (they meet at 70°) and pulls the fit: over 20
  // samples the error was 0.47–0.50°, hence the 1° tolerance is the requirement, not slack.
  auto f = lattice(10);
  const double w = 10 * kD50 / (2 * std::acosh(std::sqrt(2.0)));
  const auto through_centre = [](double deg) { return -3.0 * std::sin(deg * kDeg) + 6.0 * std::cos(deg * kDeg); };
  add_band(f, 55, through_centre(55), 0.02 * 4 * w, w, 0.01, Jump::tanh_profile);
  add_band(f, 125, through_centre(125), 0.7 * 0.02 * 4 * w, w, 0.0, Jump::tanh_profile);
  const ShearBand sb = find_shear_band(f, kBox);
  EXPECT_TRUE(sb.distinct);
  EXPECT_LT(angle_diff(sb.orientation_deg, 55.0), 1.0) << "found " << sb.orientation_deg;
  EXPECT_NEAR(sb.thickness_d50 / (expected_fwhm(w, 3 * kD50, Jump::tanh_profile) / kD50), 1.0, 0.10);
}

TEST(ShearBand, HomogeneousPureShearHasNoBand) {
  for (const double noise : {0.0, 0.003}) {
    auto f = lattice(5);
    std::mt19937_64 rng(55);
    std::normal_distribution<double> nd(0.0, noise > 0 ? noise : 1.0);
    // pure shear: ε_yy = 0.01 shortening, ε_xx = 0.01 extension (extension positive in u):
    // ε_d = 0.01 everywhere
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      f.ux[i] = 0.01 * (f.x[i] - 3.0) + (noise > 0 ? nd(rng) : 0.0);
      f.uy[i] = -0.01 * (f.y[i] - 6.0) + (noise > 0 ? nd(rng) : 0.0);
    }
    const ShearBand sb = find_shear_band(f, kBox);
    SCOPED_TRACE("noise " + std::to_string(noise));
    // no noise: every strain is 0.01 to rounding, the profile flat: index ~1e-12; with noise the
    // binned means scatter by ~10 % around their median, so the largest of ~20000 bins
    // (360 angles) sits below 1.5× the background: index below 0.2
    EXPECT_LT(sb.localisation_index, noise > 0 ? 0.2 : 1e-9);
    EXPECT_FALSE(sb.distinct);
    EXPECT_FALSE(sb.refined);
    EXPECT_NEAR(sb.background_shear, 0.01, noise > 0 ? 0.004 : 1e-12);
  }
}

TEST(ShearBand, RandomDisplacementsHaveNoBand) {
  // displacement noise alone (sd 0.003 m per component, no mean deformation): the strain field is
  // noise, no direction is preferred. Over 30 seeds of this lattice the largest index measured
  // was 0.28; the assertion is the default "distinct" level, a peak twice the background.
  auto f = lattice(9);
  std::mt19937_64 rng(99);
  std::normal_distribution<double> nd(0.0, 0.003);
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    f.ux[i] = nd(rng);
    f.uy[i] = nd(rng);
  }
  const ShearBand sb = find_shear_band(f, kBox);
  EXPECT_LT(sb.localisation_index, 1.0 / 3.0);
  EXPECT_FALSE(sb.distinct);
  // the rim of one neighbourhood radius (3 D50 = 0.405 m) is left out: ~(5.19 × 11.19)/72 of 3200
  EXPECT_NEAR(static_cast<double>(sb.n_valid) / 3200.0, 5.19 * 11.19 / 72.0, 0.03);
}

TEST(ShearBand, LocalStrainOfAffineFieldsIsExact) {
  auto f = lattice(6);
  // u = H X with H = [[0.02, 0.03], [−0.01, −0.04]]: ε = sym H, ε_d = sqrt(0.03² + 0.01²)
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    f.ux[i] = 0.02 * f.x[i] + 0.03 * f.y[i];
    f.uy[i] = -0.01 * f.x[i] - 0.04 * f.y[i];
  }
  auto st = local_strain(f, kBox);
  std::size_t valid = 0;
  for (const auto& s : st) {
    if (!s.valid) continue;
    ++valid;
    ASSERT_NEAR(s.shear, std::hypot(0.03, 0.01), 1e-12);
    ASSERT_NEAR(s.volumetric, -0.02, 1e-12);
  }
  // interior particles have ~23 neighbours within 3 D50, corner ones ~6: all are valid
  EXPECT_EQ(valid, f.x.size());
  // a rigid rotation by 10°: sym(R − I) = (cos ω − 1) I, no shear, volumetric 2(cos ω − 1)
  const double om = 10 * kDeg;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    f.ux[i] = (std::cos(om) - 1) * f.x[i] - std::sin(om) * f.y[i];
    f.uy[i] = std::sin(om) * f.x[i] + (std::cos(om) - 1) * f.y[i];
  }
  st = local_strain(f, kBox);
  for (const auto& s : st) {
    ASSERT_TRUE(s.valid);
    ASSERT_NEAR(s.shear, 0.0, 1e-12);
    ASSERT_NEAR(s.volumetric, 2 * (std::cos(om) - 1), 1e-12);
  }
}

TEST(ShearBand, StrainFieldCsvHasOneRowPerParticle) {
  auto f = lattice(7);
  add_band(f, 55, 0, 0.1, 0.5, 0.01, Jump::tanh_profile);
  const auto st = local_strain(f, kBox);
  const auto dir = std::filesystem::temp_directory_path() / ("rollbench_biaxial_" + std::to_string(::getpid()));
  const auto path = dir / "strain.csv";
  write_strain_field_csv(path, st);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,shear_strain,volumetric_strain,neighbours,valid,interior");
  std::size_t rows = 0;
  double x = 0, y = 0, sh = 0;
  while (std::getline(in, line)) {
    if (rows == 10) {
      std::stringstream ss(line);
      char comma;
      ss >> x >> comma >> y >> comma >> sh;
    }
    ++rows;
  }
  EXPECT_EQ(rows, st.size());
  EXPECT_NEAR(x, st[10].x, 1e-9 * 6);
  EXPECT_NEAR(y, st[10].y, 1e-9 * 12);
  EXPECT_NEAR(sh, st[10].shear, 1e-9 * std::max(1e-3, st[10].shear));
  std::filesystem::remove_all(dir);
}

TEST(ShearBand, BadInputIsAnInputErrorNamingTheField) {
  const auto good = lattice(8);
  auto f = good;
  f.radius.pop_back();
  expect_input_error([&] { find_shear_band(f, kBox); }, {"radius", "3199", "3200"});
  f = good;
  f.ux[3] = std::nan("");
  expect_input_error([&] { find_shear_band(f, kBox); }, {"particle 3", "ux", "nan"});
  f = good;
  f.x[11] = 6.5;
  expect_input_error([&] { find_shear_band(f, kBox); }, {"particle 11", "x", "6.5", "inside the box"});
  f = good;
  f.radius[12] = 0;
  expect_input_error([&] { find_shear_band(f, kBox); }, {"particle 12", "radius"});
  expect_input_error([&] { find_shear_band(good, Box2D{0, 6, 12, 12}); }, {"box", "empty"});
  DisplacementField small;
  small.x = small.y = small.ux = small.uy = {1.0, 2.0};
  small.radius = {0.1, 0.1};
  expect_input_error([&] { find_shear_band(small, kBox); }, {"2 particles", "50"});
  ShearBandOptions o;
  o.angle_step_deg = 0;
  expect_input_error([&] { find_shear_band(good, kBox, o); }, {"angle_step_deg", "0"});
  o = {};
  o.neighbour_radius_d50 = 0.5;
  expect_input_error([&] { local_strain(good, kBox, o); }, {"neighbour_radius_d50", "0.5"});
  o = {};
  o.min_localisation_index = 1.5;
  expect_input_error([&] { find_shear_band(good, kBox, o); }, {"min_localisation_index", "1.5"});
  expect_input_error([&] { find_shear_band(local_strain(good, kBox), -1.0); }, {"d50", "-1"});
}

}  // namespace
}  // namespace rollbench::assemblies
