// rollbench sweep — analysis of a sweep folder, the comparison table and report.md (report.hpp).
#include "rollbench/sweep/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rollbench::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> column(const std::vector<CurveRow>& c, double CurveRow::*m) {
  std::vector<double> v;
  v.reserve(c.size());
  for (const auto& r : c) v.push_back(r.*m);
  return v;
}

std::string fixed(double v, int digits = 3) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string sci(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

const CaseData* find_case(const SweepAnalysis& a, const std::string& model, const std::string& state,
                          const std::string& psd, int rate_index) {
  for (const auto& c : a.cases)
    if (c.spec.model == model && c.spec.state == state && c.spec.psd == psd && c.spec.rate_index == rate_index) return &c;
  return nullptr;
}

const SteadyRow* find_steady(const SweepAnalysis& a, const std::string& model, const std::string& state,
                             const std::string& psd, int rate_index) {
  for (const auto& s : a.steady)
    if (s.spec.model == model && s.spec.state == state && s.spec.psd == psd && s.spec.rate_index == rate_index) return &s;
  return nullptr;
}

// The verdict of a law × protocol: the battery's headline record when it marks one; otherwise
// fail if any record fails, else pass if any passes, else info.
std::string worst_verdict(const std::vector<BatteryRecord>& b, const std::string& law, const std::string& protocol) {
  for (const auto& r : b)
    if (r.law == law && r.protocol == protocol && r.headline) return r.verdict;
  bool any = false, pass = false, fail = false;
  for (const auto& r : b) {
    if (r.law != law || r.protocol != protocol) continue;
    any = true;
    if (r.verdict == "fail") fail = true;
    if (r.verdict == "pass") pass = true;
  }
  if (!any) return "n/a";
  return fail ? "fail" : pass ? "pass" : "info";
}

}  // namespace

SweepAnalysis analyse_sweep(const Preset& p, const fs::path& dir) {
  SweepAnalysis a;
  a.plan = p;
  for (const auto& c : enumerate_cases(p)) {
    CaseData d;
    d.spec = c;
    if (!case_finished(dir, c)) {
      d.status = "missing";
    } else {
      const auto j = nlohmann::json::parse(read_file(case_dir(dir, c) / "result.json"));
      d.status = j.at("status").get<std::string>();
      d.message = j.at("message").get<std::string>();
      d.wall_seconds = j.at("wall_seconds").get<double>();
      d.steps = j.at("steps").get<long long>();
      d.n_particles = j.at("n_particles").get<int>();
      if (j.contains("fast_path")) d.fast_path = j.at("fast_path").get<bool>() ? 1 : 0;
      d.curve = curve_rows(read_csv(case_dir(dir, c) / "curve.csv"));
    }
    a.cases.push_back(std::move(d));
  }
  for (const auto& d : a.cases) {
    SteadyRow s;
    s.spec = d.spec;
    s.status = d.status;
    const bool enough = d.curve.size() >= 3 && d.curve.back().gamma > p.steady_from + 0.5 * (p.strain_max - p.steady_from) &&
                        d.curve.front().gamma <= p.steady_from;
    s.usable = d.status != "missing" && d.status != "failed" && enough;
    if (d.steps > 0) {
      s.us_per_step = 1e6 * d.wall_seconds / static_cast<double>(d.steps);
      s.ns_per_particle_step = d.n_particles > 0 ? 1e3 * s.us_per_step / d.n_particles : kNaN;
    }
    if (s.usable) {
      const auto g = column(d.curve, &CurveRow::gamma);
      s.stress_ratio = block_average(g, column(d.curve, &CurveRow::tau_over_p), p.steady_from, p.n_blocks);
      s.volumetric_strain = block_average(g, column(d.curve, &CurveRow::volumetric_strain), p.steady_from, p.n_blocks);
      s.coordination = block_average(g, column(d.curve, &CurveRow::coordination), p.steady_from, p.n_blocks);
      s.sliding = block_average(g, column(d.curve, &CurveRow::sliding_fraction), p.steady_from, p.n_blocks);
      s.rolling_mobilised = block_average(g, column(d.curve, &CurveRow::rolling_mobilised_fraction), p.steady_from, p.n_blocks);
      s.spin = block_average(g, column(d.curve, &CurveRow::spin_over_vorticity), p.steady_from, p.n_blocks);
      s.solid_fraction = block_average(g, column(d.curve, &CurveRow::solid_fraction), p.steady_from, p.n_blocks);
      // peak: largest bin mean of τ/P over bins of rdi_bin strain
      const double lo = g.front(), hi = g.back();
      const int nb = std::max(1, static_cast<int>(std::lround((hi - lo) / p.rdi_bin)));
      const auto tp = column(d.curve, &CurveRow::tau_over_p);
      double peak = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < nb; ++k) {
        const double a0 = lo + k * (hi - lo) / nb, a1 = lo + (k + 1) * (hi - lo) / nb;
        peak = std::max(peak, window_mean(g, tp, a0, a1));
      }
      s.peak_stress_ratio = peak;
      // drift of τ/P across the steady window: last block mean − first block mean
      {
        const double w = (p.strain_max - p.steady_from) / p.n_blocks;
        s.stress_drift = window_mean(g, tp, std::max(g.back() - w, g.front()), g.back()) -
                         window_mean(g, tp, p.steady_from, p.steady_from + w);
      }
      s.max_dilatancy_rate = max_windowed_slope(g, column(d.curve, &CurveRow::volumetric_strain), 5);
      // the servo's bands (report.hpp)
      const auto sg = column(d.curve, &CurveRow::normal_stress_ratio);
      const BlockAverage sb = block_average(g, sg, p.steady_from, p.n_blocks);
      s.servo_mean = sb.mean;
      const double w = (g.back() - p.steady_from) / p.n_blocks;
      s.servo_steady_dev = 0;
      for (int k = 0; k < p.n_blocks; ++k)
        s.servo_steady_dev = std::max(
            s.servo_steady_dev,
            std::abs(window_mean(g, sg, p.steady_from + k * w, k + 1 == p.n_blocks ? g.back() : p.steady_from + (k + 1) * w) - 1.0));
      const int np = std::max(1, static_cast<int>(std::lround((p.steady_from - g.front()) / p.rdi_bin)));
      s.servo_peak_dev = 0;
      for (int k = 0; k < np; ++k) {
        const double a0 = g.front() + k * (p.steady_from - g.front()) / np, a1 = g.front() + (k + 1) * (p.steady_from - g.front()) / np;
        s.servo_peak_dev = std::max(s.servo_peak_dev, std::abs(window_mean(g, sg, a0, a1) - 1.0));
      }
      s.servo_ok = std::isfinite(s.servo_steady_dev) && std::isfinite(s.servo_peak_dev) &&
                   s.servo_steady_dev <= kServoSteadyBand && s.servo_peak_dev <= kServoPeakBand;
      s.inertial_number_measured = window_mean(g, column(d.curve, &CurveRow::inertial_number), p.steady_from, g.back());
    }
    a.steady.push_back(s);
  }
  const int slow = 0, fast = static_cast<int>(p.inertial_numbers.size()) - 1;
  for (const auto& m : p.models)
    for (const auto& st : p.states)
      for (const auto& d : p.psds) {
        RateRow r;
        r.model = m;
        r.state = st.name;
        r.psd = d.name;
        r.I_slow = p.inertial_numbers.front();
        r.I_fast = p.inertial_numbers.back();
        const auto* cs = find_case(a, m, st.name, d.name, slow);
        const auto* cf = find_case(a, m, st.name, d.name, fast);
        const auto* ss = find_steady(a, m, st.name, d.name, slow);
        const auto* sf = find_steady(a, m, st.name, d.name, fast);
        // a case whose servo left its bands is kept out of the verdicts (its stress was not held)
        if (cs && cf && ss && sf && ss->usable && sf->usable && ss->servo_ok && sf->servo_ok) {
          const double hi = std::min({p.strain_max, cs->curve.back().gamma, cf->curve.back().gamma});
          const double lo = std::max(cs->curve.front().gamma, cf->curve.front().gamma);
          r.r = rate_dependence_index(column(cs->curve, &CurveRow::gamma), column(cs->curve, &CurveRow::tau_over_p),
                                      column(cf->curve, &CurveRow::gamma), column(cf->curve, &CurveRow::tau_over_p), lo,
                                      hi, p.rdi_bin, p.steady_from);
          r.inertial_expected = a.rheology.expected_index(r.I_slow, r.I_fast, r.r.mean_stress_ratio);
          r.available = true;
          r.rate_dependent = r.r.index > std::abs(r.inertial_expected) + 2.0 * r.r.noise_floor;
        }
        a.rates.push_back(r);
      }
  return a;
}

void write_sweep_tables(const SweepAnalysis& a, const fs::path& dir) {
  {
    CsvTable t;
    t.columns = {"model", "label", "state", "psd", "packing", "inertial_number_nominal", "dt_fraction", "status",
                 "n_particles", "steps", "wall_s", "us_per_step", "ns_per_particle_step", "fast_path",
                 "inertial_number_measured", "servo_mean", "servo_steady_dev", "servo_peak_dev", "servo_ok", "message"};
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
      const auto& c = a.cases[i];
      const auto& s = a.steady[i];
      std::string msg = c.message;
      std::replace(msg.begin(), msg.end(), ',', ';');
      std::replace(msg.begin(), msg.end(), '\n', ' ');
      t.add({c.spec.model, seed_label(c.spec.model), c.spec.state, c.spec.psd, std::to_string(c.spec.packing),
             num(c.spec.inertial_number), num(c.spec.dt_fraction > 0 ? c.spec.dt_fraction : a.plan.dt_fraction), c.status,
             std::to_string(c.n_particles), std::to_string(c.steps), num(c.wall_seconds), num(s.us_per_step),
             num(s.ns_per_particle_step), c.fast_path < 0 ? "n/a" : std::to_string(c.fast_path),
             s.usable ? num(s.inertial_number_measured) : "nan",
             s.usable ? num(s.servo_mean) : "nan", s.usable ? num(s.servo_steady_dev) : "nan",
             s.usable ? num(s.servo_peak_dev) : "nan", s.usable ? (s.servo_ok ? "1" : "0") : "n/a", msg});
    }
    write_file_atomic(dir / "cases.csv", t.to_string());
  }
  {
    CsvTable t;
    t.columns = {"model", "label", "state", "psd", "inertial_number", "status", "steady_from", "n_blocks",
                 "stress_ratio", "stress_ratio_err", "stress_ratio_drift", "peak_stress_ratio", "volumetric_strain", "volumetric_strain_err",
                 "max_dilatancy_rate", "solid_fraction", "solid_fraction_err", "coordination", "coordination_err",
                 "sliding_fraction", "sliding_fraction_err", "rolling_mobilised_fraction",
                 "rolling_mobilised_fraction_err", "spin_over_vorticity", "spin_over_vorticity_err"};
    for (const auto& s : a.steady) {
      auto v = [&](const BlockAverage& b, bool err) { return s.usable ? num(err ? b.error : b.mean) : "nan"; };
      t.add({s.spec.model, seed_label(s.spec.model), s.spec.state, s.spec.psd, num(s.spec.inertial_number), s.status,
             num(a.plan.steady_from), std::to_string(a.plan.n_blocks), v(s.stress_ratio, false), v(s.stress_ratio, true),
             s.usable ? num(s.stress_drift) : "nan", s.usable ? num(s.peak_stress_ratio) : "nan", v(s.volumetric_strain, false), v(s.volumetric_strain, true),
             s.usable ? num(s.max_dilatancy_rate) : "nan", v(s.solid_fraction, false), v(s.solid_fraction, true),
             v(s.coordination, false), v(s.coordination, true), v(s.sliding, false), v(s.sliding, true),
             v(s.rolling_mobilised, false), v(s.rolling_mobilised, true), v(s.spin, false), v(s.spin, true)});
    }
    write_file_atomic(dir / "steady_state.csv", t.to_string());
  }
  {
    CsvTable t;
    t.columns = {"model", "label", "state", "psd", "inertial_number_slow", "inertial_number_fast", "available",
                 "rate_dependence_index", "rate_dependence_signed", "noise_floor", "inertial_expected",
                 "mean_stress_ratio", "window_lo", "window_hi", "bin_width", "rate_dependent"};
    for (const auto& r : a.rates)
      t.add({r.model, seed_label(r.model), r.state, r.psd, num(r.I_slow), num(r.I_fast), r.available ? "1" : "0",
             r.available ? num(r.r.index) : "nan", r.available ? num(r.r.signed_index) : "nan",
             r.available ? num(r.r.noise_floor) : "nan", r.available ? num(r.inertial_expected) : "nan",
             r.available ? num(r.r.mean_stress_ratio) : "nan", num(r.r.window_lo), num(r.r.window_hi), num(r.r.bin_width),
             r.available ? (r.rate_dependent ? "yes" : "no") : "n/a"});
    write_file_atomic(dir / "rate_dependence.csv", t.to_string());
  }
  {
    CsvTable t;
    t.columns = {"model", "state", "psd", "packing", "inertial_number_nominal", "dt_fraction"};
    for (const auto& c : curve_columns()) t.columns.push_back(c);
    for (const auto& c : a.cases) {
      const auto ct = curve_table(c.curve);
      for (const auto& row : ct.rows) {
        std::vector<std::string> r{c.spec.model, c.spec.state, c.spec.psd, std::to_string(c.spec.packing),
                                   num(c.spec.inertial_number), num(c.spec.dt_fraction > 0 ? c.spec.dt_fraction : a.plan.dt_fraction)};
        r.insert(r.end(), row.begin(), row.end());
        t.add(std::move(r));
      }
    }
    write_file_atomic(dir / "curves.csv", t.to_string());
  }
  {
    CsvTable t;
    t.columns = {"column", "unit", "meaning"};
    const std::vector<std::vector<std::string>> d = {
        {"model", "-", "rolling law (registry name)"},
        {"label", "-", "seed 000 model number (M1-M5) or empty"},
        {"state", "-", "initial state: dense (frictionless preparation) or loose (preparation friction > 0)"},
        {"psd", "-", "size distribution: narrow (r 0.3-0.4 mm) or wide (r 0.3-0.8 mm)"},
        {"packing", "-", "index of the independent packing (preparation seed = plan seed + packing)"},
        {"inertial_number_nominal", "-", "imposed I = gammadot d_mean sqrt(rho/P0), P0 the servo target"},
        {"dt_fraction", "-", "time step / contact time t_c of the case"},
        {"inertial_number_measured", "-", "gammadot d_mean sqrt(rho/P) with the measured P"},
        {"normal_stress_ratio", "-", "sigma_gg / sigma_0: the normal stress the servo holds, over its target"},
        {"tau_gx_over_p", "-", "-sigma_gx/P; differs from tau_over_p (-sigma_xg/P) when the laws put net torques on the particles (M1, M2)"},
        {"servo_mean", "-", "steady-window mean of sigma_gg/sigma_0"},
        {"servo_steady_dev", "-", "largest |block mean of sigma_gg/sigma_0 - 1| over the steady window (band 0.02)"},
        {"servo_peak_dev", "-", "largest |bin mean of sigma_gg/sigma_0 - 1| over [0, steady_from] (band 0.05)"},
        {"servo_ok", "-", "1: both servo deviations inside their bands; 0: the case is kept out of verdicts"},
        {"step", "-", "time step index"},
        {"time_s", "s", "simulated time since the start of shear"},
        {"gamma", "-", "shear strain"},
        {"tau_over_p", "-", "shear stress ratio -sigma_xg/P (the component the Lees-Edwards boundary works against)"},
        {"volumetric_strain", "-", "ln(V/V0), positive = dilation"},
        {"solid_fraction", "-", "solid area fraction"},
        {"coordination", "-", "Z = 2 contacts / particles"},
        {"sliding_fraction", "-", "fraction of contacts at the Coulomb limit"},
        {"rolling_mobilised_fraction", "-", "fraction of contacts at the rolling-resistance limit (a sign law: torque kept its direction since the last step)"},
        {"spin_over_vorticity", "-", "mean particle spin / (gammadot/2) about the vorticity axis"},
        {"pressure_pa", "N/m (2D)", "mean normal stress tr(sigma)/2"},
        {"kinetic_energy_j", "J", "translational + rotational kinetic energy"},
        {"stored_energy_j", "J", "energy in normal, tangential, rolling, twisting springs"},
        {"dissipated_energy_j", "J", "cumulative dissipation, all channels"},
        {"dissipated_rolling_j", "J", "cumulative dissipation in the rolling law"},
        {"external_work_j", "J", "cumulative work of the boundaries"},
        {"ledger_residual", "-", "(E_kin + E_stored + E_diss - E_0 - W_ext)/scale"},
        {"stress_ratio / _err", "-", "block average of tau/P over [steady_from, strain_max] and its standard error"},
        {"stress_ratio_drift", "-", "tau/P mean of the last minus the first block of the steady window"},
        {"peak_stress_ratio", "-", "largest bin mean of tau/P (bins of rdi_bin strain)"},
        {"max_dilatancy_rate", "-", "largest d(volumetric_strain)/d(gamma), least squares over 5 samples"},
        {"rate_dependence_index", "-", "integral |mu_fast - mu_slow| / integral (mu_fast + mu_slow)/2 over the window"},
        {"rate_dependence_signed", "-", "same with the signed difference (fast - slow)"},
        {"noise_floor", "-", "index expected from the curves' own fluctuations alone"},
        {"inertial_expected", "-", "b (I_fast - I_slow)/mean_stress_ratio from mu(I) = mu_min + b I, b = 1"},
        {"rate_dependent", "-", "yes if index > |inertial_expected| + 2 noise_floor"},
        {"us_per_step", "us", "wall time per time step of one case (one thread)"},
        {"ns_per_particle_step", "ns", "wall time per particle and time step"},
        {"ns_ratio_to_M5", "-", "a model's mean ns_per_particle_step over its cases / luding_spring's over the same cases"},
        {"fast_path", "-", "the solver's vectorised contact loop ran the case (1/0; per model: yes, no, mixed; n/a: not recorded)"},
        {"wall_s", "s", "wall time of the case"}};
    for (const auto& r : d) t.add(r);
    write_file_atomic(dir / "units.csv", t.to_string());
  }
}

std::vector<ModelRow> comparison_table(const SweepAnalysis& a, const std::vector<BatteryRecord>& battery) {
  std::vector<ModelRow> out;
  const auto& p = a.plan;
  for (const auto& m : p.models) {
    ModelRow row;
    row.model = m;
    row.label = seed_label(m);
    row.objectivity = worst_verdict(battery, m, "objectivity");
    row.hysteresis = worst_verdict(battery, m, "hysteresis");
    for (const std::string psd : {"narrow", "wide"}) {
      double s = 0, ie = 0, nf = 0;
      int n = 0, yes = 0;
      for (const auto& r : a.rates)
        if (r.model == m && r.psd == psd && r.available) {
          s += r.r.index;
          ie += r.inertial_expected;
          nf += r.r.noise_floor;
          ++n;
          yes += r.rate_dependent ? 1 : 0;
        }
      const double mean = n ? s / n : kNaN;
      const std::string verdict = n == 0 ? "n/a" : yes == n ? "yes" : yes == 0 ? "no" : "mixed";
      if (psd == "narrow") {
        row.rate_dependence_narrow = mean;
        row.inertial_expected_narrow = n ? ie / n : kNaN;
        row.noise_narrow = n ? nf / n : kNaN;
        row.rate_dependent_narrow = verdict;
      } else {
        row.rate_dependence_wide = mean;
        row.inertial_expected_wide = n ? ie / n : kNaN;
        row.noise_wide = n ? nf / n : kNaN;
        row.rate_dependent_wide = verdict;
      }
    }
    const auto* h = find_steady(a, m, p.states.front().name, p.psds.front().name, 0);
    if (h && h->usable) {
      row.peak_stress_ratio = h->peak_stress_ratio;
      row.steady_stress_ratio = h->stress_ratio.mean;
      row.steady_stress_ratio_err = h->stress_ratio.error;
      row.steady_volumetric_strain = h->volumetric_strain.mean;
      row.max_dilatancy_rate = h->max_dilatancy_rate;
    } else {
      row.peak_stress_ratio = row.steady_stress_ratio = row.steady_stress_ratio_err = kNaN;
      row.steady_volumetric_strain = row.max_dilatancy_rate = kNaN;
    }
    double us = 0, ns = 0;
    int n = 0, n_fast = 0, n_stated = 0;
    for (std::size_t i = 0; i < a.steady.size(); ++i) {
      const auto& s = a.steady[i];
      if (s.spec.model != m || s.status == "missing") continue;
      if (s.us_per_step > 0) us += s.us_per_step, ns += s.ns_per_particle_step, ++n;
      if (a.cases[i].fast_path >= 0) ++n_stated, n_fast += a.cases[i].fast_path;
    }
    row.us_per_step = n ? us / n : kNaN;
    row.ns_per_particle_step = n ? ns / n : kNaN;
    row.fast_path = n_stated == 0 ? "n/a" : (n_fast == n_stated ? "yes" : (n_fast == 0 ? "no" : "mixed"));
    out.push_back(row);
  }
  // cost relative to M5 over the same cases: each model runs the same plan, so the means compare
  const auto m5 = std::find_if(out.begin(), out.end(), [](const ModelRow& r) { return r.model == "luding_spring"; });
  for (auto& r : out)
    r.ns_ratio_to_m5 = m5 != out.end() && m5->ns_per_particle_step > 0 ? r.ns_per_particle_step / m5->ns_per_particle_step : kNaN;
  return out;
}

CsvTable comparison_csv(const std::vector<ModelRow>& rows) {
  CsvTable t;
  t.columns = {"model", "label", "objectivity", "hysteresis", "rate_dependence_narrow", "rate_dependence_wide",
               "inertial_expected_narrow", "inertial_expected_wide", "noise_floor_narrow", "noise_floor_wide",
               "rate_dependent_narrow", "rate_dependent_wide", "peak_stress_ratio", "steady_stress_ratio",
               "steady_stress_ratio_err", "steady_volumetric_strain", "max_dilatancy_rate", "us_per_step",
               "ns_per_particle_step", "ns_ratio_to_M5", "fast_path"};
  for (const auto& r : rows)
    t.add({r.model, r.label, r.objectivity, r.hysteresis, num(r.rate_dependence_narrow), num(r.rate_dependence_wide),
           num(r.inertial_expected_narrow), num(r.inertial_expected_wide), num(r.noise_narrow), num(r.noise_wide),
           r.rate_dependent_narrow, r.rate_dependent_wide, num(r.peak_stress_ratio), num(r.steady_stress_ratio),
           num(r.steady_stress_ratio_err), num(r.steady_volumetric_strain), num(r.max_dilatancy_rate), num(r.us_per_step),
           num(r.ns_per_particle_step), num(r.ns_ratio_to_m5), r.fast_path});
  return t;
}

SeedFindingTest test_seed_000(const std::vector<ModelRow>& rows, int n_states) {
  SeedFindingTest t;
  auto get = [&](const std::string& label) -> const ModelRow* {
    for (const auto& r : rows)
      if (r.label == label) return &r;
    return nullptr;
  };
  const ModelRow* m[6] = {nullptr, get("M1"), get("M2"), get("M3"), get("M4"), get("M5")};
  for (int i = 1; i <= 5; ++i)
    if (!m[i] || !std::isfinite(m[i]->rate_dependence_narrow) || !std::isfinite(m[i]->rate_dependence_wide)) {
      t.text = "Seed 000's finding could not be tested: model M" + std::to_string(i) +
               " has no rate-dependence index for both size distributions in this sweep.";
      return t;
    }
  t.evaluated = true;
  const double root_n = std::sqrt(static_cast<double>(std::max(1, n_states)));
  // gap = R(side that should be larger) − R(side that should be smaller), σ from the two noise floors
  auto judge = [&](double gap, double sa, double sb) {
    const double sigma = std::sqrt(sa * sa + sb * sb) / root_n;
    return gap > 2 * sigma ? std::string("agrees") : gap < -2 * sigma ? std::string("contradicts") : std::string("inconclusive");
  };
  int lo_n = 1, hi_n = 4, lo_w = 1;
  for (int i = 1; i <= 3; ++i)
    if (m[i]->rate_dependence_narrow < m[lo_n]->rate_dependence_narrow) lo_n = i;
  if (m[5]->rate_dependence_narrow > m[4]->rate_dependence_narrow) hi_n = 5;
  for (int i = 1; i <= 4; ++i)
    if (m[i]->rate_dependence_wide < m[lo_w]->rate_dependence_wide) lo_w = i;
  const double gap_n = m[lo_n]->rate_dependence_narrow - m[hi_n]->rate_dependence_narrow;
  const double gap_w = m[lo_w]->rate_dependence_wide - m[5]->rate_dependence_wide;
  t.narrow = judge(gap_n, m[lo_n]->noise_narrow, m[hi_n]->noise_narrow);
  t.wide = judge(gap_w, m[lo_w]->noise_wide, m[5]->noise_wide);
  const double sig_n = std::sqrt(m[lo_n]->noise_narrow * m[lo_n]->noise_narrow + m[hi_n]->noise_narrow * m[hi_n]->noise_narrow) / root_n;
  const double sig_w = std::sqrt(m[lo_w]->noise_wide * m[lo_w]->noise_wide + m[5]->noise_wide * m[5]->noise_wide) / root_n;
  auto phrase = [](const std::string& v) {
    return v == "agrees" ? std::string("AGREES with seed 000") : v == "contradicts" ? std::string("CONTRADICTS seed 000")
                                                                                   : std::string("is INCONCLUSIVE");
  };
  std::ostringstream s;
  s << "Seed 000 reports that with a narrow size distribution the curves of Models 1-3 separate with shear rate "
       "while those of Models 4 and 5 do not, and that with a wide distribution only Model 5 stays rate independent. "
       "Measured here (rate-dependence index R, mean over the initial states): narrow PSD, the least rate-dependent of "
       "M1-M3 is M" << lo_n << " with R = " << fixed(m[lo_n]->rate_dependence_narrow) << " and the more rate-dependent of "
       "M4-M5 is M" << hi_n << " with R = " << fixed(m[hi_n]->rate_dependence_narrow) << ": gap " << fixed(gap_n)
    << " against an uncertainty of " << fixed(sig_n) << ", so the narrow-PSD ordering " << phrase(t.narrow)
    << ". Wide PSD: M5 has R = " << fixed(m[5]->rate_dependence_wide) << ", the least rate-dependent of "
       "M1-M4 is M" << lo_w << " with R = " << fixed(m[lo_w]->rate_dependence_wide) << ": gap " << fixed(gap_w)
    << " against " << fixed(sig_w) << ", so the wide-PSD ordering " << phrase(t.wide) << ". ";
  std::string dep_n, dep_w;
  auto append = [](std::string& list, const std::string& l) { list += list.empty() ? l : ", " + l; };
  for (int i = 1; i <= 5; ++i) {
    const std::string l = "M" + std::to_string(i);
    if (m[i]->rate_dependent_narrow == "yes") append(dep_n, l);
    if (m[i]->rate_dependent_wide == "yes") append(dep_w, l);
  }
  s << "Against the rate effect expected from inertia alone (mu(I), b = 1) plus twice the noise floor, the models whose "
       "curves separate beyond it in every initial state are: narrow PSD {"
    << dep_n << "}, wide PSD {" << dep_w << "}; seed 000's finding would give {M1, M2, M3} and {M1, M2, M3, M4}.";
  if (t.narrow == "inconclusive" || t.wide == "inconclusive")
    s << " An inconclusive ordering means this sweep's fluctuations (assembly size, strain window) are larger than the "
         "differences between the models: it neither confirms nor refutes seed 000; the `paper` preset is sized for that.";
  t.text = s.str();
  return t;
}

std::vector<std::string> write_plots(const SweepAnalysis& a, const fs::path& plot_dir, const fs::path& sweep_dir) {
  fs::create_directories(plot_dir);
  struct Q {
    const char* column;
    const char* label;
  };
  const std::vector<Q> qs = {{"tau_over_p", "shear stress ratio tau/P"},
                             {"volumetric_strain", "volumetric strain ln(V/V_0)"},
                             {"coordination", "coordination number Z"},
                             {"sliding_fraction", "fraction of sliding contacts"},
                             {"rolling_mobilised_fraction", "fraction of fully mobilised rolling contacts"},
                             {"spin_over_vorticity", "mean spin / (shear rate / 2)"}};
  const auto cols = curve_columns();
  auto col_index = [&](const std::string& c) {
    return static_cast<int>(std::find(cols.begin(), cols.end(), c) - cols.begin()) + 1;
  };
  const std::vector<const char*> colours = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"};
  const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  std::vector<std::string> pngs;
  const auto& p = a.plan;
  for (const auto& q : qs) {
    std::ostringstream g;
    g << "# " << q.label << " against shear strain: a panel per initial state and size distribution,\n"
      << "# a line per model (colour) and rate (solid: slowest, dashed: fastest). Data: the sweep's case curves.\n";
    g << "set terminal pngcairo size 1400,1000 font ',10'\nset output '" << q.column << ".png'\n";
    g << "set termoption noenhanced\nset datafile separator ','\nset key outside right top font ',8'\nset grid\n";
    g << "set multiplot layout " << p.states.size() << "," << p.psds.size() << " title '" << q.label << "'\n";
    for (const auto& st : p.states)
      for (const auto& d : p.psds) {
        g << "set title '" << st.name << ", " << d.name << " PSD'\nset xlabel 'shear strain'\nset ylabel '" << q.label << "'\n";
        std::vector<std::string> lines;
        for (std::size_t mi = 0; mi < p.models.size(); ++mi)
          for (std::size_t ri = 0; ri < p.inertial_numbers.size(); ++ri) {
            const CaseSpec c{p.models[mi], st.name, d.name, p.inertial_numbers[ri], static_cast<int>(ri)};
            const fs::path f = case_dir(sweep_dir, c) / "curve.csv";
            if (!fs::exists(f)) continue;
            const std::string rel = fs::relative(f, plot_dir).string();
            char buf[600];
            const std::string lab = (seed_label(c.model).empty() ? c.model : seed_label(c.model) + " " + c.model);
            std::snprintf(buf, sizeof buf, "'%s' every ::1 using %d:%d with lines lw 1.5 dt %d lc rgb '%s' title '%s I=%.3g'",
                          rel.c_str(), col_index("gamma"), col_index(q.column),
                          ri == 0 ? 1 : (ri + 1 == p.inertial_numbers.size() ? 2 : 3), colours[mi % colours.size()],
                          lab.c_str(), c.inertial_number);
            lines.emplace_back(buf);
          }
        if (lines.empty()) {
          g << "set label 1 'no finished case' at graph 0.4,0.5\nplot NaN notitle\nunset label 1\n";
          continue;
        }
        g << "plot ";
        for (std::size_t i = 0; i < lines.size(); ++i) g << (i ? ", \\\n     " : "") << lines[i];
        g << "\n";
      }
    g << "unset multiplot\n";
    const fs::path script = plot_dir / (std::string(q.column) + ".gp");
    write_file_atomic(script, g.str());
    if (have_gnuplot) {
      const std::string cmd = "cd '" + plot_dir.string() + "' && gnuplot '" + script.filename().string() + "' 2>/dev/null";
      if (std::system(cmd.c_str()) == 0 && fs::exists(plot_dir / (std::string(q.column) + ".png")))
        pngs.push_back(std::string(q.column) + ".png");
    }
  }
  return pngs;
}

std::vector<ModelRow> write_report(const SweepAnalysis& a, const ReportInputs& in) {
  const auto rows = comparison_table(a, in.battery);
  write_sweep_tables(a, in.out);
  write_file_atomic(in.out / "comparison.csv", comparison_csv(rows).to_string());
  const auto pngs = write_plots(a, in.out / "plots", in.sweep_dir);
  const auto seed = test_seed_000(rows, static_cast<int>(a.plan.states.size()));
  const auto& p = a.plan;
  {
    CsvTable t;
    t.columns = {"claim", "verdict"};
    t.add({"narrow PSD: M1-M3 more rate dependent than M4 and M5", seed.narrow});
    t.add({"wide PSD: M5 less rate dependent than M1-M4", seed.wide});
    write_file_atomic(in.out / "seed_000_test.csv", t.to_string());
  }

  std::ostringstream r;
  r << "# rollbench report: rolling-resistance models in sheared 2D assemblies\n\n";
  r << "Preset `" << p.name << "`: " << p.n_particles << " disks, Lees–Edwards simple shear at constant normal stress "
    << "P = " << sci(p.pressure) << " N/m, to shear strain " << p.strain_max << "; inertial numbers";
  for (double I : p.inertial_numbers) r << " " << sci(I);
  r << " (span " << fixed(p.inertial_numbers.back() / p.inertial_numbers.front(), 0) << "x); initial states";
  for (const auto& s : p.states) r << " " << s.name << " (preparation friction " << s.prep_friction << ")";
  r << "; size distributions";
  for (const auto& d : p.psds) r << " " << d.name << " (radius " << d.r_min * 1e3 << "–" << d.r_max * 1e3 << " mm)";
  r << ". Sliding friction " << p.mu << ", rolling friction mu_r = " << p.mu_r
    << " (lever R*, converted per model to the same maximum torque at equal radii; plan.json), stiffness level k_n/P = "
    << p.stiffness_level << ", restitution " << p.restitution << ", dt = t_c x " << p.dt_fraction << ".\n\n";
  r << "Sweep: " << a.cases.size() << " cases (" << in.sweep_computed << " computed now, " << in.sweep_reused
    << " reused from an earlier run), wall time " << fixed(in.sweep_wall_seconds, 0) << " s on " << p.jobs
    << " concurrent cases; battery " << fixed(in.battery_wall_seconds, 0) << " s. " << in.battery_note << "\n\n";

  r << "## Model comparison\n\n";
  r << "Peak and steady stress ratio and dilatancy: " << p.states.front().name << " state, " << p.psds.front().name
    << " PSD, slowest rate; steady values are block averages over strain [" << p.steady_from << ", " << p.strain_max
    << "] (" << p.n_blocks << " blocks, ± standard error). R: rate-dependence index between I = " << sci(p.inertial_numbers.front())
    << " and " << sci(p.inertial_numbers.back()) << " (mean over the initial states), with in brackets the part expected from "
    << "inertia alone, " << InertialRheology::citation << ". Cost: wall time per time step of one case on one core.\n\n";
  r << "| model | objectivity | hysteresis | R narrow (inertia) | R wide (inertia) | rate dependent narrow / wide | peak tau/P | steady tau/P | steady eps_v | max d eps_v/d gamma | us/step | ns/particle-step (÷ M5) | fast path |\n";
  r << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : rows)
    r << "| " << (m.label.empty() ? "" : m.label + " ") << "`" << m.model << "` | " << m.objectivity << " | " << m.hysteresis
      << " | " << fixed(m.rate_dependence_narrow) << " (" << fixed(m.inertial_expected_narrow) << ") | "
      << fixed(m.rate_dependence_wide) << " (" << fixed(m.inertial_expected_wide) << ") | " << m.rate_dependent_narrow
      << " / " << m.rate_dependent_wide << " | " << fixed(m.peak_stress_ratio) << " | " << fixed(m.steady_stress_ratio)
      << " ± " << fixed(m.steady_stress_ratio_err) << " | " << fixed(m.steady_volumetric_strain, 4) << " | "
      << fixed(m.max_dilatancy_rate) << " | " << fixed(m.us_per_step, 1) << " | " << fixed(m.ns_per_particle_step, 0) << " (" << fixed(m.ns_ratio_to_m5)
      << ") | " << m.fast_path << " |\n";
  r << "\n\"Rate dependent\": R exceeds the inertial part plus twice the noise floor (the R two curves would show from "
       "their own fluctuations; rate_dependence.csv) in every initial state (\"mixed\": in some).\n\n";
  {
    int drifting = 0, usable = 0;
    for (const auto& s : a.steady)
      if (s.usable) {
        ++usable;
        // a steady state should not drift by more than two block standard deviations
        if (std::abs(s.stress_drift) > 2.0 * s.stress_ratio.error * std::sqrt(static_cast<double>(p.n_blocks))) ++drifting;
      }
    r << "Steady state check: in " << drifting << " of " << usable << " cases tau/P drifts across the steady window "
      << "by more than two block standard deviations (stress_ratio_drift in steady_state.csv); there the \"steady\" "
      << "value is a window average of a still-evolving curve.\n\n";
  }
  {
    int in_band = 0, usable = 0;
    double worst_steady = 0, worst_peak = 0;
    for (const auto& s : a.steady)
      if (s.usable) {
        ++usable;
        in_band += s.servo_ok;
        worst_steady = std::max(worst_steady, s.servo_steady_dev);
        worst_peak = std::max(worst_peak, s.servo_peak_dev);
      }
    r << "Normal stress: the servo (proportional-integral, assemblies/src/driver.hpp) held σ_gg/σ_0 within ±"
      << fixed(100 * kServoSteadyBand, 0) << " % (block means, steady window) and ±" << fixed(100 * kServoPeakBand, 0)
      << " % (bin means through the peak) in " << in_band << " of " << usable << " cases; the largest deviations were "
      << fixed(100 * worst_steady, 2) << " % and " << fixed(100 * worst_peak, 2)
      << " % (cases.csv servo_*). Cases outside the bands are kept out of the rate verdicts.\n\n";
  }
  r << "## Seed 000's finding\n\n" << seed.text << "\n\n";

  int failed = 0, missing = 0;
  for (const auto& c : a.cases) failed += c.status == "failed", missing += c.status == "missing";
  if (failed || missing) {
    r << "## Cases not used\n\n";
    for (const auto& c : a.cases)
      if (c.status == "failed" || c.status == "missing")
        r << "- `" << c.spec.id() << "`: " << c.status << (c.message.empty() ? "" : " — " + c.message) << "\n";
    r << "\n";
  }
  bool ledger_note = false;
  for (const auto& c : a.cases)
    if (c.status == "ledger_open") ledger_note = true;
  if (ledger_note) {
    r << "Cases with status `ledger_open` finished but their energy ledger did not close within the solver's "
         "tolerance (cases.csv); their numbers are in the tables and flagged there.\n\n";
  }

  // Cost of the paper preset from this run's measured cost per particle-step.
  {
    double ns = 0, err = 0;
    int n = 0, ne = 0;
    for (const auto& s : a.steady) {
      if (s.ns_per_particle_step > 0 && std::isfinite(s.ns_per_particle_step)) ns += s.ns_per_particle_step, ++n;
      if (s.usable && s.spec.rate_index == 0) err += s.stress_ratio.error, ++ne;
    }
    const Preset paper = make_preset("paper");
    double psteps = 0;
    for (const auto& c : enumerate_cases(paper)) psteps += estimated_steps(paper, c) * paper.n_particles;
    r << "## Cost of the `paper` preset (estimated, not run)\n\n";
    r << "`paper`: " << paper.n_particles << " disks, strain " << paper.strain_max << ", I =";
    for (double I : paper.inertial_numbers) r << " " << sci(I);
    r << ", " << enumerate_cases(paper).size() << " cases, " << sci(psteps)
      << " particle-steps in all (steps = strain/(shear rate x dt), dt = t_c/50).";
    if (n) {
      const double mean_ns = ns / n;
      r << " At this run's measured " << fixed(mean_ns, 0) << " ns per particle-step (one case per core) that is "
        << fixed(psteps * mean_ns * 1e-9 / 3600, 1) << " core-hours, about " << fixed(psteps * mean_ns * 1e-9 / 3600 / 2, 1)
        << " hours on 2 cores.";
    }
    if (ne) {
      // block-average error ∝ 1/sqrt(N × steady strain window) (independent blocks)
      const double scale = std::sqrt((static_cast<double>(p.n_particles) * (p.strain_max - p.steady_from)) /
                                     (static_cast<double>(paper.n_particles) * (paper.strain_max - paper.steady_from)));
      r << " The steady stress ratio's error bar here averages " << fixed(err / ne) << "; scaled by 1/sqrt(N x window) "
        << "it becomes about " << fixed(err / ne * scale) << " with `paper`.";
    }
    r << "\n\n";
  }

  r << "## Figures\n\n";
  if (pngs.empty())
    r << "gnuplot was not found (or failed): the scripts are in `plots/*.gp`; the tables below hold every number.\n\n";
  for (const auto& png : pngs) r << "![" << png << "](plots/" << png << ")\n\n";
  r << "## Files\n\n"
       "- `comparison.csv`: the table above, one row per model\n"
       "- `seed_000_test.csv`: the two ordering claims of seed 000 and their verdicts\n"
       "- `rate_dependence.csv`: R, its signed form, noise floor and inertial part per model, state and PSD\n"
       "- `steady_state.csv`: steady-state values with block-averaged error bars per case\n"
       "- `curves.csv`: every curve of every case (tidy: one row per case and output strain)\n"
       "- `cases.csv`: status, steps, wall time and cost per case\n"
       "- `units.csv`: unit and meaning of every column\n"
       "- `battery/`: the single-contact verification battery's outputs\n"
       "- `sweep/`: the sweep folder (plan.json, samples, per-case curve.csv, result.json, snapshot.dump: LAMMPS text "
       "dump for OVITO/ParaView)\n";
  write_file_atomic(in.out / "report.md", r.str());
  return rows;
}

}  // namespace rollbench::sweep
