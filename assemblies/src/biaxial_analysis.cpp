// rollbench — the measures of a 2D biaxial test and the shear-band finder (biaxial_analysis.hpp;
// definitions and reasons: docs/biaxial.md).
#include "rollbench/assemblies/biaxial_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/constants.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::assemblies {
namespace {

constexpr double kDeg = 180.0 / kPi;

std::string num(double v) { return format_number(v); }

[[noreturn]] void fail(const std::string& msg) { throw InputError(msg); }

void require_finite_option(const char* name, double v, bool ok, const char* allowed) {
  if (!std::isfinite(v) || !ok) fail(std::string("option ") + name + " = " + num(v) + " is not allowed; allowed: " + allowed);
}

// ---------------------------------------------------------------------------------------------
// (a) the curve

void validate_options(const BiaxialAnalysisOptions& o) {
  require_finite_option("eps_fit", o.eps_fit, o.eps_fit > 0, "a finite strain > 0");
  require_finite_option("residual_fraction", o.residual_fraction, o.residual_fraction > 0 && o.residual_fraction <= 1,
                        "a fraction in (0, 1]");
  require_finite_option("dilation_window", o.dilation_window, o.dilation_window > 0, "a finite strain > 0");
  if (o.min_fit_points < 3)
    fail("option min_fit_points = " + std::to_string(o.min_fit_points) + " is not allowed; allowed: 3 or more");
}

void validate_curve(const std::vector<BiaxialPoint>& c, const BiaxialAnalysisOptions& o) {
  if (c.size() < o.min_fit_points)
    fail("biaxial curve: " + std::to_string(c.size()) + " rows; at least min_fit_points = " +
         std::to_string(o.min_fit_points) + " are needed");
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto row = [&](const char* f, double v, const char* allowed) {
      fail("biaxial curve row " + std::to_string(i) + ": " + f + " = " + num(v) + " is not allowed; allowed: " + allowed);
    };
    const BiaxialPoint& p = c[i];
    if (!std::isfinite(p.eps1)) row("eps1", p.eps1, "a finite number");
    if (!std::isfinite(p.eps3)) row("eps3", p.eps3, "a finite number");
    if (!std::isfinite(p.sigma1) || p.sigma1 <= 0) row("sigma1", p.sigma1, "a finite compressive stress > 0");
    if (!std::isfinite(p.sigma3) || p.sigma3 <= 0) row("sigma3", p.sigma3, "a finite compressive stress > 0");
    if (i > 0 && !(p.eps1 > c[i - 1].eps1))
      row("eps1", p.eps1, ("a value above the previous row's " + num(c[i - 1].eps1) + " (eps1 strictly increasing)").c_str());
  }
}

double ratio(const BiaxialPoint& p) { return (p.sigma1 - p.sigma3) / (p.sigma1 + p.sigma3); }

// ε_v against γ = ε1 − ε3 over rows [lo, hi)
LinearFit dilation_window_fit(const std::vector<BiaxialPoint>& c, std::size_t lo, std::size_t hi) {
  std::vector<double> g, v;
  for (std::size_t j = lo; j < hi; ++j) {
    g.push_back(c[j].eps1 - c[j].eps3);
    v.push_back(c[j].eps1 + c[j].eps3);
  }
  return fit_line(g, v, "dilation (eps_v against eps1 - eps3)");
}

// sin ψ = −dε_v/dγ; the slope must be a sine
void dilation_angle(const LinearFit& f, const char* which, double& psi_deg, double& se_deg) {
  const double s = -f.slope;
  if (!(std::abs(s) <= 1.0))
    fail(std::string("biaxial curve: the ") + which + " dilation slope -d eps_v/d(eps1 - eps3) = " + num(s) +
         " over eps1-eps3 in [" + num(f.x_lo) + ", " + num(f.x_hi) +
         "] is not a sine; allowed: [-1, 1] (check the sign convention: compression positive)");
  psi_deg = std::asin(s) * kDeg;
  const double cs = std::sqrt(std::max(0.0, 1.0 - s * s));
  se_deg = cs > 0 ? f.slope_se / cs * kDeg : std::numeric_limits<double>::infinity();
}

}  // namespace

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const char* what) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n)
    fail(std::string("fit ") + what + ": " + std::to_string(n) + " points; at least 3 are needed");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0)) fail(std::string("fit ") + what + ": all x equal to " + num(mx) + "; a spread of x is needed");
  LinearFit f;
  f.n = n;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    ssr += r * r;
  }
  // se(b) = sqrt(SSR / (n − 2) / Σ (x − x̄)²)
  f.slope_se = std::sqrt(ssr / static_cast<double>(n - 2) / sxx);
  f.x_lo = *std::min_element(x.begin(), x.end());
  f.x_hi = *std::max_element(x.begin(), x.end());
  return f;
}

namespace {

// E and ν from the slopes s1 = dσ1/dε1, s3 = dσ3/dε1, r = dε3/dε1 (BiaxialSummary), with the
// delta-method standard errors: the three slopes share x, so cov(b_a, b_b) = Σ e_a e_b/(n − 2)/Sxx
// with e the fits' residuals.
struct ElasticInversion {
  double E = 0, nu = 0, E_se = 0, nu_se = 0, denominator = 0;
};
ElasticInversion invert_elastic_slopes(const std::vector<double>& x, const std::array<const LinearFit*, 3>& f,
                                       const std::array<const std::vector<double>*, 3>& y) {
  ElasticInversion out;
  const double b1 = f[0]->slope, b3 = f[1]->slope, r = f[2]->slope;
  const double D = b1 - r * b3, N = b3 - r * b1;
  out.denominator = D;
  if (!(std::abs(D) > 0)) return out;
  out.nu = N / D;
  out.E = b1 - out.nu * b3;
  // ∂ν/∂(b1, b3, r), then ∂E/∂(b1, b3, r) = (1, −ν, 0) − b3 ∂ν/∂(·)
  const std::array<double, 3> gn{(-r * D - N) / (D * D), (D + r * N) / (D * D), (-b1 * D + b3 * N) / (D * D)};
  const std::array<double, 3> gE{1.0 - b3 * gn[0], -out.nu - b3 * gn[1], -b3 * gn[2]};
  const std::size_t n = x.size();
  double mx = 0;
  for (double v : x) mx += v;
  mx /= static_cast<double>(n);
  double sxx = 0;
  for (double v : x) sxx += (v - mx) * (v - mx);
  std::array<std::array<double, 3>, 3> C{};
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> e{};
    for (int a = 0; a < 3; ++a) e[a] = (*y[a])[i] - f[a]->intercept - f[a]->slope * x[i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) C[a][b] += e[a] * e[b];
  }
  double vE = 0, vn = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double c = C[a][b] / static_cast<double>(n - 2) / sxx;
      vE += gE[a] * c * gE[b];
      vn += gn[a] * c * gn[b];
    }
  out.E_se = std::sqrt(std::max(vE, 0.0));
  out.nu_se = std::sqrt(std::max(vn, 0.0));
  return out;
}

}  // namespace

BiaxialSummary summarise_biaxial(const std::vector<BiaxialPoint>& c, const BiaxialAnalysisOptions& o) {
  validate_options(o);
  validate_curve(c, o);
  BiaxialSummary s;
  const std::size_t n = c.size();
  s.n_points = n;

  // peak deviator and peak secant friction (seed 001 eq. 10: the maximum of the ratio)
  std::size_t k_ratio = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (c[i].sigma1 - c[i].sigma3 > c[s.peak_index].sigma1 - c[s.peak_index].sigma3) s.peak_index = i;
    if (ratio(c[i]) > ratio(c[k_ratio])) k_ratio = i;
  }
  s.peak_deviator = c[s.peak_index].sigma1 - c[s.peak_index].sigma3;
  s.eps1_at_peak = c[s.peak_index].eps1;
  s.peak_friction_deg = std::asin(ratio(c[k_ratio])) * kDeg;
  s.eps1_at_peak_friction = c[k_ratio].eps1;

  const double e0 = c.front().eps1, e_end = c.back().eps1;

  // residual: the last residual_fraction of the ε1 range
  {
    const double from = e_end - o.residual_fraction * (e_end - e0);
    double sum = 0, sum2 = 0;
    std::size_t m = 0;
    for (const auto& p : c)
      if (p.eps1 >= from) {
        sum += ratio(p);
        sum2 += ratio(p) * ratio(p);
        ++m;
      }
    if (m < o.min_fit_points)
      fail("option residual_fraction = " + num(o.residual_fraction) + ": the last part of the curve (eps1 >= " + num(from) +
           ") holds " + std::to_string(m) + " rows; at least min_fit_points = " + std::to_string(o.min_fit_points) +
           " are needed");
    const double mean = sum / static_cast<double>(m);
    s.residual_n = m;
    s.residual_friction_deg = std::asin(mean) * kDeg;
    s.residual_ratio_sd = std::sqrt(std::max(0.0, (sum2 - m * mean * mean) / static_cast<double>(m - 1)));
  }

  // initial slopes over ε1 ∈ [ε1_0, ε1_0 + eps_fit]
  {
    std::vector<double> x, q, minus_e3, s1, s3, e3;
    for (const auto& p : c)
      if (p.eps1 <= e0 + o.eps_fit) {
        x.push_back(p.eps1);
        q.push_back(p.sigma1 - p.sigma3);
        minus_e3.push_back(-p.eps3);
        s1.push_back(p.sigma1);
        s3.push_back(p.sigma3);
        e3.push_back(p.eps3);
      }
    if (x.size() < o.min_fit_points)
      fail("option eps_fit = " + num(o.eps_fit) + ": eps1 in [" + num(e0) + ", " + num(e0 + o.eps_fit) + "] holds " +
           std::to_string(x.size()) + " rows; at least min_fit_points = " + std::to_string(o.min_fit_points) +
           " are needed (a larger eps_fit or a finer curve)");
    // the constant-σ3 readings: E = d(σ1 − σ3)/dε1, ν = −dε3/dε1
    s.young_fit = fit_line(x, q, "Young's modulus (sigma1 - sigma3 against eps1)");
    s.poisson_fit = fit_line(x, minus_e3, "Poisson's ratio (-eps3 against eps1)");
    s.sigma3_fit = fit_line(x, s3, "sigma3 against eps1");
    const LinearFit f1 = fit_line(x, s1, "sigma1 against eps1");
    const LinearFit fe = fit_line(x, e3, "eps3 against eps1");
    const ElasticInversion inv = invert_elastic_slopes(x, {&f1, &s.sigma3_fit, &fe}, {&s1, &s3, &e3});
    if (!(std::abs(inv.denominator) > 0))
      fail("option eps_fit = " + num(o.eps_fit) + ": the slopes dsigma1/deps1 = " + num(f1.slope) + ", dsigma3/deps1 = " +
           num(s.sigma3_fit.slope) + ", deps3/deps1 = " + num(fe.slope) + " give no elastic inversion (s1 - r s3 = 0)");
    s.young_modulus = inv.E;
    s.young_modulus_se = inv.E_se;
    s.poisson_ratio = inv.nu;
    s.poisson_ratio_se = inv.nu_se;
  }

  // dilation: the steepest full window of width dilation_window in ε1. The windows' slopes from
  // prefix sums of the centred γ and ε_v (O(1) each, so long curves stay cheap); the steepest
  // window is then refitted directly (fit_line) for the reported slope and its standard error.
  {
    std::vector<double> g(n), v(n);
    double gm = 0, vm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      g[i] = c[i].eps1 - c[i].eps3;
      v[i] = c[i].eps1 + c[i].eps3;
      gm += g[i];
      vm += v[i];
    }
    gm /= static_cast<double>(n);
    vm /= static_cast<double>(n);
    std::vector<double> S1(n + 1, 0.0), Sv(n + 1, 0.0), S11(n + 1, 0.0), S1v(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = g[i] - gm, b = v[i] - vm;
      S1[i + 1] = S1[i] + a;
      Sv[i + 1] = Sv[i] + b;
      S11[i + 1] = S11[i] + a * a;
      S1v[i + 1] = S1v[i] + a * b;
    }
    bool any = false;
    double best = 0;
    std::size_t best_lo = 0, best_hi = 0, hi = 0;
    for (std::size_t lo = 0; lo < n && c[lo].eps1 + o.dilation_window <= e_end; ++lo) {
      hi = std::max(hi, lo);
      while (hi < n && c[hi].eps1 <= c[lo].eps1 + o.dilation_window) ++hi;
      if (hi - lo < o.min_fit_points) continue;
      const double m = static_cast<double>(hi - lo);
      const double sx = S1[hi] - S1[lo], sv = Sv[hi] - Sv[lo];
      const double sxx = (S11[hi] - S11[lo]) - sx * sx / m, sxv = (S1v[hi] - S1v[lo]) - sx * sv / m;
      if (!(sxx > 0)) continue;
      const double minus_slope = -sxv / sxx;
      if (!any || minus_slope > best) {
        best = minus_slope;
        best_lo = lo;
        best_hi = hi;
        any = true;
      }
    }
    if (!any)
      fail("option dilation_window = " + num(o.dilation_window) + ": no window of that width in eps1 in [" + num(e0) +
           ", " + num(e_end) + "] holds min_fit_points = " + std::to_string(o.min_fit_points) + " rows");
    s.dilation_fit = dilation_window_fit(c, best_lo, best_hi);
    s.eps1_at_dilation = 0.5 * (c[best_lo].eps1 + c[best_hi - 1].eps1);
    dilation_angle(s.dilation_fit, "steepest", s.dilation_deg, s.dilation_se_deg);

    std::size_t lo = 0, hi2 = 0;
    while (lo < n && c[lo].eps1 < s.eps1_at_peak - 0.5 * o.dilation_window) ++lo;
    hi2 = lo;
    while (hi2 < n && c[hi2].eps1 <= s.eps1_at_peak + 0.5 * o.dilation_window) ++hi2;
    if (hi2 - lo < o.min_fit_points)
      fail("option dilation_window = " + num(o.dilation_window) + ": the window centred on the peak (eps1 = " +
           num(s.eps1_at_peak) + ") holds " + std::to_string(hi2 - lo) + " rows; at least min_fit_points = " +
           std::to_string(o.min_fit_points) + " are needed");
    dilation_angle(dilation_window_fit(c, lo, hi2), "at-peak", s.dilation_at_peak_deg, s.dilation_at_peak_se_deg);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// (b) the shear band

namespace {

void validate_band_options(const ShearBandOptions& o) {
  require_finite_option("d50", o.d50, o.d50 >= 0, "0 (the median diameter) or a length > 0, m");
  require_finite_option("neighbour_radius_d50", o.neighbour_radius_d50, o.neighbour_radius_d50 >= 1.0,
                        "at least 1 (D50)");
  if (o.min_neighbours < 3)
    fail("option min_neighbours = " + std::to_string(o.min_neighbours) + " is not allowed; allowed: 3 or more");
  require_finite_option("angle_step_deg", o.angle_step_deg, o.angle_step_deg > 0 && o.angle_step_deg <= 10,
                        "a step in (0, 10] degrees");
  require_finite_option("bin_width_d50", o.bin_width_d50, o.bin_width_d50 > 0, "a width > 0 (D50)");
  if (o.min_bin_count < 1)
    fail("option min_bin_count = " + std::to_string(o.min_bin_count) + " is not allowed; allowed: 1 or more");
  require_finite_option("min_localisation_index", o.min_localisation_index,
                        o.min_localisation_index > 0 && o.min_localisation_index < 1, "an index in (0, 1)");
}

constexpr std::size_t kMinParticles = 50;

void validate_field(const DisplacementField& f, const Box2D& b) {
  const std::size_t n = f.x.size();
  const auto size_check = [&](const char* name, std::size_t m) {
    if (m != n)
      fail(std::string("displacement field: ") + name + " has " + std::to_string(m) + " entries, x has " +
           std::to_string(n) + "; allowed: the same length for x, y, ux, uy, radius");
  };
  size_check("y", f.y.size());
  size_check("ux", f.ux.size());
  size_check("uy", f.uy.size());
  size_check("radius", f.radius.size());
  if (n < kMinParticles)
    fail("displacement field: " + std::to_string(n) + " particles; at least " + std::to_string(kMinParticles) +
         " are needed");
  const auto box_check = [&](const char* name, double v) {
    if (!std::isfinite(v)) fail(std::string("box: ") + name + " = " + num(v) + " is not allowed; allowed: a finite length");
  };
  box_check("x_lo", b.x_lo);
  box_check("x_hi", b.x_hi);
  box_check("y_lo", b.y_lo);
  box_check("y_hi", b.y_hi);
  if (!(b.x_hi > b.x_lo) || !(b.y_hi > b.y_lo))
    fail("box: [" + num(b.x_lo) + ", " + num(b.x_hi) + "] x [" + num(b.y_lo) + ", " + num(b.y_hi) +
         "] is empty; allowed: x_hi > x_lo and y_hi > y_lo");
  for (std::size_t i = 0; i < n; ++i) {
    const auto bad = [&](const char* name, double v, const char* allowed) {
      fail("displacement field particle " + std::to_string(i) + ": " + name + " = " + num(v) +
           " is not allowed; allowed: " + allowed);
    };
    if (!std::isfinite(f.x[i]) || f.x[i] < b.x_lo || f.x[i] > b.x_hi) bad("x", f.x[i], "a finite position inside the box's x range");
    if (!std::isfinite(f.y[i]) || f.y[i] < b.y_lo || f.y[i] > b.y_hi) bad("y", f.y[i], "a finite position inside the box's y range");
    if (!std::isfinite(f.ux[i])) bad("ux", f.ux[i], "a finite displacement");
    if (!std::isfinite(f.uy[i])) bad("uy", f.uy[i], "a finite displacement");
    if (!std::isfinite(f.radius[i]) || f.radius[i] <= 0) bad("radius", f.radius[i], "a finite radius > 0");
  }
}

double median(std::vector<double> v) {
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
  const double upper = v[h];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h)));
}

double d50_of(const DisplacementField& f, const ShearBandOptions& o) {
  if (o.d50 > 0) return o.d50;
  std::vector<double> d(f.radius.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = 2.0 * f.radius[i];
  return median(std::move(d));
}

struct Point {
  double x, y, e;
};

// The binned profile across a band of direction θ (radians) and what is read off it.
struct Profile {
  std::vector<ProfileBin> bins;
  std::vector<double> smooth;   // 3-bin (¼, ½, ¼) smoothed means; NaN-free, only eligible bins used
  std::vector<bool> eligible;
  std::size_t k_peak = 0;
  double peak = 0, background = 0;
  bool background_outside = false;  // settle_background found bins outside the band
  bool any = false;
};

Profile make_profile(const std::vector<Point>& pts, double theta, double bin, std::size_t min_count) {
  Profile pr;
  const double nx = -std::sin(theta), ny = std::cos(theta);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& q : pts) {
    const double p = q.x * nx + q.y * ny;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  const std::size_t nb = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - lo) / bin + 1e-12)));
  pr.bins.assign(nb, ProfileBin{});
  std::vector<double> sum(nb, 0.0);
  for (const auto& q : pts) {
    const double p = q.x * nx + q.y * ny;
    const std::size_t k = std::min(nb - 1, static_cast<std::size_t>((p - lo) / bin));
    sum[k] += q.e;
    ++pr.bins[k].count;
  }
  std::size_t max_count = 0;
  for (const auto& b : pr.bins) max_count = std::max(max_count, b.count);
  const std::size_t need = std::max(min_count, (max_count + 3) / 4);
  pr.eligible.assign(nb, false);
  for (std::size_t k = 0; k < nb; ++k) {
    pr.bins[k].p = lo + (static_cast<double>(k) + 0.5) * bin;
    pr.bins[k].mean_shear = pr.bins[k].count ? sum[k] / static_cast<double>(pr.bins[k].count) : 0.0;
    pr.eligible[k] = pr.bins[k].count >= need;
  }
  pr.smooth.assign(nb, 0.0);
  std::vector<double> ok_values;
  for (std::size_t k = 0; k < nb; ++k) {
    if (!pr.eligible[k]) continue;
    double w = 0.5, v = 0.5 * pr.bins[k].mean_shear;
    if (k > 0 && pr.eligible[k - 1]) {
      w += 0.25;
      v += 0.25 * pr.bins[k - 1].mean_shear;
    }
    if (k + 1 < nb && pr.eligible[k + 1]) {
      w += 0.25;
      v += 0.25 * pr.bins[k + 1].mean_shear;
    }
    pr.smooth[k] = v / w;
    ok_values.push_back(pr.smooth[k]);
    if (!pr.any || pr.smooth[k] > pr.peak) {
      pr.peak = pr.smooth[k];
      pr.k_peak = k;
      pr.any = true;
    }
  }
  if (pr.any) pr.background = median(ok_values);
  return pr;
}

// Half-maximum crossings of the smoothed profile around its peak (m, on the normal);
// resolved false when one side reaches the end of the profile first (its end is returned).
void half_crossings(const Profile& pr, double bin, double& left, double& right, bool& resolved) {
  const double h = pr.background + 0.5 * (pr.peak - pr.background);
  resolved = true;
  const auto cross = [&](int dir) {
    long k = static_cast<long>(pr.k_peak);
    const long nb = static_cast<long>(pr.bins.size());
    while (true) {
      const long next = k + dir;
      if (next < 0 || next >= nb || !pr.eligible[static_cast<std::size_t>(next)]) {
        resolved = false;
        return pr.bins[static_cast<std::size_t>(k)].p;
      }
      const double sk = pr.smooth[static_cast<std::size_t>(k)], sn = pr.smooth[static_cast<std::size_t>(next)];
      if (sn < h) {
        // linear interpolation between the two bin centres
        const double t = (sk - h) / (sk - sn);
        return pr.bins[static_cast<std::size_t>(k)].p + dir * t * bin;
      }
      k = next;
    }
  };
  left = cross(-1);
  right = cross(+1);
}

double half_width(const Profile& pr, double bin, bool& resolved) {
  double left = 0, right = 0;
  half_crossings(pr, bin, left, right, resolved);
  return right - left;
}

// The background: the median of the bins more than one half-maximum width beyond either
// crossing (1.5 widths from the centre of a symmetric band), started from the median of every
// bin and iterated, since the crossings depend on it. A band's tails would otherwise lift the
// median of all bins whenever the band covers a good part of the sample (docs/biaxial.md §3.3).
// Fewer than 3 such bins: the median of all bins is kept and outside is false.
void settle_background(Profile& pr, double bin) {
  pr.background_outside = false;
  for (int it = 0; it < 20; ++it) {
    double left = 0, right = 0;
    bool resolved = false;
    half_crossings(pr, bin, left, right, resolved);
    const double W = right - left;
    std::vector<double> outside;
    for (std::size_t k = 0; k < pr.bins.size(); ++k)
      if (pr.eligible[k] && (pr.bins[k].p < left - W || pr.bins[k].p > right + W)) outside.push_back(pr.smooth[k]);
    if (outside.size() < 3) return;
    const double b = median(std::move(outside));
    pr.background_outside = true;
    if (b == pr.background) return;
    pr.background = b;
  }
}

// Least-squares fit of ε = b + A exp(−(p − c)²/(2 s²)), p = X·n(θ), by Levenberg–Marquardt.
struct GaussFit {
  double theta = 0, c = 0, A = 0, s = 0, b = 0;
  double theta_se = 0;
  bool ok = false;
};

bool solve5(std::array<std::array<double, 5>, 5> M, std::array<double, 5> r, std::array<double, 5>& x) {
  for (int col = 0; col < 5; ++col) {
    int piv = col;
    for (int row = col + 1; row < 5; ++row)
      if (std::abs(M[row][col]) > std::abs(M[piv][col])) piv = row;
    if (!(std::abs(M[piv][col]) > 0)) return false;
    std::swap(M[piv], M[col]);
    std::swap(r[piv], r[col]);
    for (int row = col + 1; row < 5; ++row) {
      const double f = M[row][col] / M[col][col];
      for (int k = col; k < 5; ++k) M[row][k] -= f * M[col][k];
      r[row] -= f * r[col];
    }
  }
  for (int row = 4; row >= 0; --row) {
    double v = r[row];
    for (int k = row + 1; k < 5; ++k) v -= M[row][k] * x[k];
    x[row] = v / M[row][row];
  }
  return true;
}

GaussFit fit_gaussian_band(const std::vector<Point>& pts, GaussFit g) {
  // parameters: θ, c, A, s, b
  const auto model = [](const Point& q, const GaussFit& m, std::array<double, 5>* jac) {
    const double sn = std::sin(m.theta), cs = std::cos(m.theta);
    const double p = -q.x * sn + q.y * cs;
    const double z = (p - m.c) / m.s;
    const double e = std::exp(-0.5 * z * z);
    if (jac) {
      const double dp_dtheta = -q.x * cs - q.y * sn;
      (*jac)[0] = -m.A * e * z / m.s * dp_dtheta;
      (*jac)[1] = m.A * e * z / m.s;
      (*jac)[2] = e;
      (*jac)[3] = m.A * e * z * z / m.s;
      (*jac)[4] = 1.0;
    }
    return m.b + m.A * e;
  };
  const auto ssr_of = [&](const GaussFit& m) {
    double s = 0;
    for (const auto& q : pts) {
      const double r = q.e - model(q, m, nullptr);
      s += r * r;
    }
    return s;
  };
  double ssr = ssr_of(g), lambda = 1e-3;
  std::array<std::array<double, 5>, 5> JtJ{};
  for (int it = 0; it < 200; ++it) {
    JtJ = {};
    std::array<double, 5> Jtr{};
    std::array<double, 5> j{};
    for (const auto& q : pts) {
      const double r = q.e - model(q, g, &j);
      for (int a = 0; a < 5; ++a) {
        Jtr[a] += j[a] * r;
        for (int b = 0; b < 5; ++b) JtJ[a][b] += j[a] * j[b];
      }
    }
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      auto M = JtJ;
      for (int a = 0; a < 5; ++a) M[a][a] *= 1.0 + lambda;
      std::array<double, 5> d{};
      if (!solve5(M, Jtr, d)) return g;
      GaussFit t = g;
      t.theta += d[0];
      t.c += d[1];
      t.A += d[2];
      t.s += d[3];
      t.b += d[4];
      if (!(t.s > 0) || !std::isfinite(t.theta)) {
        lambda *= 4;
        continue;
      }
      const double ssr_t = ssr_of(t);
      if (ssr_t < ssr) {
        const double rel = (ssr - ssr_t) / std::max(ssr, 1e-300);
        g = t;
        ssr = ssr_t;
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
        if (rel < 1e-12) it = 1000;  // converged
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;  // no step lowers the residual: a minimum
  }
  // formal standard error of θ: σ² (JᵀJ)⁻¹, σ² = SSR/(n − 5)
  std::array<double, 5> unit{1, 0, 0, 0, 0}, col{};
  if (pts.size() > 5 && solve5(JtJ, unit, col) && col[0] > 0)
    g.theta_se = std::sqrt(ssr / static_cast<double>(pts.size() - 5) * col[0]);
  g.ok = g.A > 0 && g.s > 0 && std::isfinite(g.theta);
  return g;
}

double wrap180(double deg) {
  double t = std::fmod(deg, 180.0);
  if (t < 0) t += 180.0;
  if (t >= 180.0) t -= 180.0;
  return t;
}

}  // namespace

std::vector<ParticleStrain> local_strain(const DisplacementField& f, const Box2D& box, const ShearBandOptions& o) {
  validate_band_options(o);
  validate_field(f, box);
  const std::size_t n = f.x.size();
  const double d50 = d50_of(f, o);
  const double R = o.neighbour_radius_d50 * d50;
  // cell list of cell size R over the box
  const auto ncell = [&](double len) { return std::max<long>(1, static_cast<long>(std::floor(len / R))); };
  const long cx = ncell(box.x_hi - box.x_lo), cy = ncell(box.y_hi - box.y_lo);
  const double wx = (box.x_hi - box.x_lo) / static_cast<double>(cx), wy = (box.y_hi - box.y_lo) / static_cast<double>(cy);
  const auto cell_of = [&](double v, double lo, double w, long nc) {
    return std::clamp(static_cast<long>((v - lo) / w), 0L, nc - 1);  // a centre on the box's upper edge joins the last cell
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(cx * cy));
  for (std::size_t i = 0; i < n; ++i)
    cells[static_cast<std::size_t>(cell_of(f.y[i], box.y_lo, wy, cy) * cx + cell_of(f.x[i], box.x_lo, wx, cx))].push_back(i);

  std::vector<ParticleStrain> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    ParticleStrain& ps = out[i];
    ps.x = f.x[i];
    ps.y = f.y[i];
    ps.interior = f.x[i] - R >= box.x_lo && f.x[i] + R <= box.x_hi && f.y[i] - R >= box.y_lo && f.y[i] + R <= box.y_hi;
    // A = Σ ΔX ΔXᵀ, B = Σ Δu ΔXᵀ, H = B A⁻¹ (the least-squares displacement gradient)
    double a_xx = 0, a_xy = 0, a_yy = 0, b_xx = 0, b_xy = 0, b_yx = 0, b_yy = 0;
    const long ix = cell_of(f.x[i], box.x_lo, wx, cx), iy = cell_of(f.y[i], box.y_lo, wy, cy);
    for (long jy = std::max(0L, iy - 1); jy <= std::min(cy - 1, iy + 1); ++jy)
      for (long jx = std::max(0L, ix - 1); jx <= std::min(cx - 1, ix + 1); ++jx)
        for (std::size_t j : cells[static_cast<std::size_t>(jy * cx + jx)]) {
          if (j == i) continue;
          const double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i];
          if (dx * dx + dy * dy > R * R) continue;
          const double dux = f.ux[j] - f.ux[i], duy = f.uy[j] - f.uy[i];
          a_xx += dx * dx;
          a_xy += dx * dy;
          a_yy += dy * dy;
          b_xx += dux * dx;
          b_xy += dux * dy;
          b_yx += duy * dx;
          b_yy += duy * dy;
          ++ps.neighbours;
        }
    const double det = a_xx * a_yy - a_xy * a_xy, tr = a_xx + a_yy;
    // collinear (or too few) neighbours: no gradient
    if (ps.neighbours < o.min_neighbours || !(det > 1e-6 * tr * tr)) continue;
    const double i_xx = a_yy / det, i_xy = -a_xy / det, i_yy = a_xx / det;
    const double h_xx = b_xx * i_xx + b_xy * i_xy, h_xy = b_xx * i_xy + b_xy * i_yy;
    const double h_yx = b_yx * i_xx + b_yy * i_xy, h_yy = b_yx * i_xy + b_yy * i_yy;
    const double e_xy = 0.5 * (h_xy + h_yx);
    // ε_d = sqrt(((ε_xx − ε_yy)/2)² + ε_xy²), the radius of Mohr's circle of ε = sym H
    ps.shear = std::hypot(0.5 * (h_xx - h_yy), e_xy);
    ps.volumetric = h_xx + h_yy;
    ps.valid = true;
  }
  return out;
}

ShearBand find_shear_band(const DisplacementField& f, const Box2D& box, const ShearBandOptions& o) {
  const auto strains = local_strain(f, box, o);
  return find_shear_band(strains, d50_of(f, o), o);
}

ShearBand find_shear_band(const std::vector<ParticleStrain>& strains, double d50, const ShearBandOptions& o) {
  validate_band_options(o);
  if (!std::isfinite(d50) || d50 <= 0) fail("d50 = " + num(d50) + " is not allowed; allowed: a length > 0, m");
  ShearBand sb;
  sb.d50 = d50;
  std::vector<Point> pts;
  double x0 = 0, y0 = 0;
  for (std::size_t i = 0; i < strains.size(); ++i) {
    const auto& s = strains[i];
    if (!s.valid || !s.interior) {
      ++sb.n_excluded;
      continue;
    }
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.shear) || s.shear < 0)
      fail("strain field particle " + std::to_string(i) + ": (x, y, shear) = (" + num(s.x) + ", " + num(s.y) + ", " +
           num(s.shear) + ") is not allowed; allowed: finite values, shear >= 0");
    pts.push_back({s.x, s.y, s.shear});
    x0 += s.x;
    y0 += s.y;
  }
  sb.n_valid = pts.size();
  if (pts.size() < kMinParticles)
    fail("strain field: " + std::to_string(pts.size()) + " of " + std::to_string(strains.size()) +
         " particles have a local strain and lie a neighbourhood radius inside the box; at least " + std::to_string(kMinParticles) + " are needed");
  // centred coordinates: the fit's θ derivative is then well conditioned
  x0 /= static_cast<double>(pts.size());
  y0 /= static_cast<double>(pts.size());
  for (auto& q : pts) {
    q.x -= x0;
    q.y -= y0;
  }
  const double bin = o.bin_width_d50 * d50;

  // coarse scan: the angle whose binned mean strain has the largest peak
  const int n_angles = static_cast<int>(std::ceil(180.0 / o.angle_step_deg - 1e-9));
  double best_deg = 0, best_peak = -1;
  for (int k = 0; k < n_angles; ++k) {
    const double deg = k * o.angle_step_deg;
    const Profile pr = make_profile(pts, deg / kDeg, bin, o.min_bin_count);
    if (pr.any && pr.peak > best_peak) {
      best_peak = pr.peak;
      best_deg = deg;
    }
  }
  sb.orientation_coarse_deg = best_deg;
  Profile pr = make_profile(pts, best_deg / kDeg, bin, o.min_bin_count);
  settle_background(pr, bin);
  const auto index_of = [](const Profile& p) {
    return p.peak + p.background > 0 ? (p.peak - p.background) / (p.peak + p.background) : 0.0;
  };
  double theta_deg = best_deg;
  if (index_of(pr) >= o.min_localisation_index) {
    // refinement: the Gaussian band fitted to the particles within 2.5 half-widths of the coarse band
    bool res = false;
    const double w0 = std::max(half_width(pr, bin, res), 2.0 * d50);
    GaussFit g;
    g.theta = best_deg / kDeg;
    g.c = pr.bins[pr.k_peak].p;
    g.A = pr.peak - pr.background;
    g.s = w0 / 2.3548;
    g.b = pr.background;
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<Point> near;
      const double nx = -std::sin(g.theta), ny = std::cos(g.theta);
      for (const auto& q : pts)
        if (std::abs(q.x * nx + q.y * ny - g.c) <= std::max(2.5 * w0, 3.0 * 2.3548 * g.s)) near.push_back(q);
      if (near.size() < 10) break;
      g = fit_gaussian_band(near, g);
      if (!g.ok) break;
    }
    const double fit_deg = g.theta * kDeg;
    // accepted when it stays near the scan's angle (the scan's peak is flat within a few degrees)
    double diff = std::fmod(std::abs(fit_deg - best_deg), 180.0);
    diff = std::min(diff, 180.0 - diff);
    if (g.ok && diff <= 5.0) {
      sb.refined = true;
      theta_deg = wrap180(fit_deg);
      sb.orientation_se_deg = g.theta_se * kDeg;
      sb.gauss_fwhm_d50 = 2.0 * std::sqrt(2.0 * std::log(2.0)) * g.s / d50;
      pr = make_profile(pts, theta_deg / kDeg, bin, o.min_bin_count);
      settle_background(pr, bin);
    }
  }
  sb.orientation_deg = theta_deg;
  sb.orientation_acute_deg = theta_deg <= 90.0 ? theta_deg : 180.0 - theta_deg;
  sb.peak_shear = pr.peak;
  sb.background_shear = pr.background;
  sb.background_outside = pr.background_outside;
  sb.localisation_index = index_of(pr);
  sb.distinct = sb.localisation_index >= o.min_localisation_index;
  double left = 0, right = 0;
  half_crossings(pr, bin, left, right, sb.thickness_resolved);
  sb.thickness_d50 = (right - left) / d50;
  // the centre line (midway between the half-maximum crossings; the peak bin if one is missing)
  // and the profile in the caller's (uncentred) coordinates: p_abs = p + X0·n
  const double shift = -x0 * std::sin(theta_deg / kDeg) + y0 * std::cos(theta_deg / kDeg);
  sb.centre = (sb.thickness_resolved ? 0.5 * (left + right) : pr.bins[pr.k_peak].p) + shift;
  sb.profile = pr.bins;
  for (auto& b : sb.profile) b.p += shift;
  return sb;
}

void write_strain_field_csv(const std::filesystem::path& path, const std::vector<ParticleStrain>& strains) {
  write_file_atomic(path, [&](std::ostream& out) {
    out << "x,y,shear_strain,volumetric_strain,neighbours,valid,interior\n";
    for (const auto& s : strains)
      out << format_number(s.x, kTableDigits) << ',' << format_number(s.y, kTableDigits) << ','
          << format_number(s.shear, kTableDigits) << ',' << format_number(s.volumetric, kTableDigits) << ','
          << s.neighbours << ',' << (s.valid ? 1 : 0) << ',' << (s.interior ? 1 : 0) << '\n';
  });
}

BandOrientations theoretical_band_orientations(double phi_deg, double psi_deg) {
  if (!std::isfinite(phi_deg) || phi_deg < 0 || phi_deg >= 90)
    fail("phi = " + num(phi_deg) + " deg is not allowed; allowed: a friction angle in [0, 90) deg");
  if (!std::isfinite(psi_deg) || psi_deg <= -90 || psi_deg >= 90)
    fail("psi = " + num(psi_deg) + " deg is not allowed; allowed: a dilation angle in (-90, 90) deg");
  // seed 001 eqs. 12–13
  return {45.0 + 0.5 * phi_deg, 45.0 + 0.5 * psi_deg, 45.0 + 0.25 * (phi_deg + psi_deg)};
}

}  // namespace rollbench::assemblies
