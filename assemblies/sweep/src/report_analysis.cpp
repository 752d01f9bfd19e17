// rollbench sweep — the analysis of a sweep folder (report.hpp analyse_sweep): every finished
// case read back from its files, its steady-window values, the servo's bands, and the
// rate-dependence rows between the slowest and the fastest rate.
#include "rollbench/sweep/report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report_detail.hpp"

namespace rollbench::sweep {

using namespace report_detail;

SweepAnalysis analyse_sweep(const Preset& p, const fs::path& dir) {
  SweepAnalysis a;
  a.plan = p;
  for (const auto& c : enumerate_cases(p)) {
    CaseData d;
    d.spec = c;
    if (!case_finished(dir, c)) {
      d.status = CaseStatus::missing;
    } else {
      const fs::path f = case_dir(dir, c) / "result.json";
      const auto j = read_result_json(f);
      d.status = parse_word<CaseStatus>(j.at("status").get<std::string>(), f.string());
      d.message = j.at("message").get<std::string>();
      d.wall_seconds = j.at("wall_seconds").get<double>();
      d.steps = j.at("steps").get<long long>();
      d.n_particles = j.at("n_particles").get<int>();
      if (j.contains("fast_path")) d.fast_path = j.at("fast_path").get<bool>() ? 1 : 0;
      const fs::path cf = case_dir(dir, c) / "curve.csv";
      d.curve = curve_rows(parse_csv(read_checked_curve(cf, j, "curve_checksum", f), cf.string()));
    }
    a.cases.push_back(std::move(d));
  }
  for (const auto& d : a.cases) {
    SteadyRow s;
    s.spec = d.spec;
    s.status = d.status;
    const bool enough = d.curve.size() >= 3 && d.curve.back().gamma > p.steady_from + 0.5 * (p.strain_max - p.steady_from) &&
                        d.curve.front().gamma <= p.steady_from;
    s.usable = d.status != CaseStatus::missing && d.status != CaseStatus::failed && enough;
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

}  // namespace rollbench::sweep
