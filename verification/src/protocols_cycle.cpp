// rollbench — relative-rotation protocols on the reference contact (sphere on a wall at its
// static overlap): rate independence, kinematic (A3) and dynamic (A3), cyclic hysteresis (A4),
// normal-load cycling (A5), and the pair part of the energy ledger (C).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "internal.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::verification {
namespace {

using namespace singlecontact;

// θ(t)/θ_a of a triangle wave: 0 → 1 in the first quarter period T_q, then ±1 every 2 T_q.
double triangle(double u) {
  if (u <= 1.0) return u;
  const double v = std::fmod(u - 1.0, 4.0);
  return v <= 2.0 ? 1.0 - v : -3.0 + v;
}

struct RotationRun {
  std::vector<double> t, theta, M;  // relative rotation (rad) and law torque on i about the axis (N·m)
  std::vector<EnergyLedger> snaps;  // ledger after step k·snap_every
  double scale = 0;                 // M_max (finite) or max |M|
  EnergyLedger ledger;
};

// Relative rotation θ(t) of the sphere about e_y (rolling without slip on the wall, n = e_z) or
// about n (twisting), the overlap δ(t) (nullptr: held at the static overlap). ω over a step is
// the secant (θ_k − θ_{k−1})/Δt, so the laws integrate exactly θ(t_k).
template <class Model>
RotationRun run_wall_rotation(const Model& model, const LawCase& lc, const std::function<double(double)>& theta,
                              const std::function<double(double)>& delta, double T, long N, long snap_every = 0) {
  const Reference& r = ref();
  const Vec3 n{0, 0, 1};
  const Vec3 axis = lc.kind == LawKind::rolling ? Vec3{0, 1, 0} : n;
  PairConfig cfg;
  cfg.j_is_wall = true;
  cfg.wall_normal = n;
  PairDriver d(model, cfg);
  auto dl = [&](double t) { return delta ? delta(t) : r.delta0(); };
  Body i = make_sphere({0, 0, r.R - dl(0.0)}, r.R, r.rho);
  const Body wall = make_wall();
  const double dt = T / N;
  RotationRun out;
  PairSample s = d.step(i, wall, 0.0, dt);
  double th_prev = theta(0.0), dl_prev = dl(0.0);
  out.t.push_back(0);
  out.theta.push_back(th_prev);
  out.M.push_back(dot(law_torque_i(lc, s), axis));
  double finite_max = 0;
  bool bounded = true;
  for (long k = 1; k <= N; ++k) {
    const double t = k * dt;
    const double th = theta(t), de = dl(t);
    const double w = (th - th_prev) / dt;
    const double a = r.R - de;
    i.w = w * axis;
    // rolling without slip: v = a ω × n; normal motion −δ̇ n
    i.v = (lc.kind == LawKind::rolling ? a * cross(i.w, n) : Vec3{}) - ((de - dl_prev) / dt) * n;
    i.x += dt * i.v;
    i.x.z = r.R - de;
    s = d.step(i, wall, t, dt);
    out.t.push_back(t);
    out.theta.push_back(th);
    out.M.push_back(dot(law_torque_i(lc, s), axis));
    const double mx = law_max(lc, s);
    if (std::isfinite(mx)) finite_max = std::max(finite_max, mx);
    else bounded = false;
    if (snap_every > 0 && k % snap_every == 0) out.snaps.push_back(d.ledger());
    th_prev = th;
    dl_prev = de;
  }
  out.ledger = d.ledger();
  if (bounded && finite_max > 0) out.scale = finite_max;
  else
    for (double m : out.M) out.scale = std::max(out.scale, std::abs(m));
  if (!(out.scale > 0)) out.scale = r.M_ref();
  return out;
}

// Work done on the law over steps (k0, k1]: −Σ ½(M_{k−1} + M_k)(θ_k − θ_{k−1}).
double loop_work(const RotationRun& r, long k0, long k1) {
  double W = 0;
  for (long k = k0 + 1; k <= k1; ++k) W -= 0.5 * (r.M[k - 1] + r.M[k]) * (r.theta[k] - r.theta[k - 1]);
  return W;
}
double loop_throughput(const RotationRun& r, long k0, long k1) {
  double W = 0;
  for (long k = k0 + 1; k <= k1; ++k) W += std::abs(0.5 * (r.M[k - 1] + r.M[k]) * (r.theta[k] - r.theta[k - 1]));
  return W;
}

struct ClosedForm {
  double area = NAN;
  std::string form;
};
ClosedForm loop_closed_form(const LawCase& lc, const Probe& pr, double theta_a, double Tq, bool sine) {
  switch (lc.response()) {
    case Response::elastic_plastic: return {4 * pr.M_max * (theta_a - pr.theta_y), "4 M_m (θ_a − θ_y)"};
    case Response::constant_torque: return {4 * pr.M_max * theta_a, "4 M_m θ_a"};
    case Response::viscous:
      // sinusoid θ_a sin(Ω t), Ω = π/(2 T_q): π c Ω θ_a²;  triangle |θ̇| = θ_a/T_q: 4 c θ_a²/T_q
      return sine ? ClosedForm{kPi * pr.c_ang * (kPi / (2 * Tq)) * theta_a * theta_a, "π c Ω θ_a²"}
                  : ClosedForm{4 * pr.c_ang * theta_a * theta_a / Tq, "4 c θ_a²/T_q (triangle)"};
    case Response::free: return {0.0, "0 (no resistance)"};
    default: return {};
  }
}

double theta_amplitude(const Probe& pr) {
  return 5.0 * pr.theta_y;  // docs/battery.md §A4: θ_a = 5 θ_y
}

// ---------------------------------------------------------------------------------------------
void hysteresis(const LawCase& lc, const Probe& pr, const CurveWriter& cw, Recorder& rec) {
  const double theta_a = theta_amplitude(pr);
  const double Tq = 10.0;  // quasi-static quarter period, s
  const long Nq = 2000;
  const int cycles = 10;
  const long N = Nq * (1 + 4 * cycles);
  bool first = true;
  for (int sine = 0; sine < 2; ++sine) {
    RotationRun run;
    auto th = [&](double t) { return sine ? theta_a * std::sin(kPi * t / (2 * Tq)) : theta_a * triangle(t / Tq); };
    visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
      run = run_wall_rotation(model, lc, th, nullptr, Tq * (1 + 4 * cycles), N, Nq);
    });
    // cycle c spans steps Nq(1 + 4(c−1)) .. Nq(1 + 4c)
    auto c0 = [&](int c) { return Nq * (1 + 4 * (c - 1)); };
    const double W2 = loop_work(run, c0(2), c0(3));
    const ClosedForm cf = loop_closed_form(lc, pr, theta_a, Tq, sine);
    const std::string shape = sine ? "sinusoid" : "triangle";
    if (std::isfinite(cf.area)) {
      const double err = cf.area != 0 ? std::abs(W2 - cf.area) / cf.area : std::abs(W2) / (pr.torque_scale * theta_a);
      // error model: the corners of the loop are resolved to Δθ = θ_a/N_q: relative error ≲ 2Δθ/(θ_a − θ_y) ≈ 1e-3
      const double tol = 5e-3;
      rec.add("loop area (" + shape + ", cycle 2) vs " + cf.form, W2, cf.area, err, "J", pass_fail(err <= tol),
              "relative error, tol 0.5 %; θ_a = " + fmt(theta_a, 4) + " rad, θ_y = " + fmt(pr.theta_y, 4) +
                  " rad, M_m = " + fmt(pr.M_max, 4) + " N·m",
              first);
    } else {
      rec.add("loop area (" + shape + ", cycle 2)", W2, NAN, NAN, "J", "info",
              "no closed form for this law's response; 4 M_m θ_a = " + fmt(4 * pr.torque_scale * theta_a, 4) + " J", first);
    }
    first = false;
    // ratcheting: loop 10 against loop 2, sample by sample (the same θ at the same index)
    double drift = 0;
    for (long k = 0; k <= 4 * Nq; ++k)
      drift = std::max(drift, std::abs(run.M[c0(10) + k] - run.M[c0(2) + k]) / run.scale);
    rec.add("ratcheting: max |M_cycle10 - M_cycle2|/M_max (" + shape + ")", drift, 0.0, drift, "-",
            pass_fail(drift <= 1e-6), "tol 1e-6 (a shaken-down loop repeats exactly)");
    // energy balance per cycle: work in = Δ stored + dissipated
    double worst = 0;
    for (int c = 2; c <= cycles; ++c) {
      const EnergyLedger& a = run.snaps[static_cast<std::size_t>(1 + 4 * (c - 1)) - 1];
      const EnergyLedger& b = run.snaps[static_cast<std::size_t>(1 + 4 * c) - 1];
      const double W = b.work_external - a.work_external;
      const double dE = b.stored.total() - a.stored.total();
      const double D = b.dissipated.total() - a.dissipated.total();
      const double scale = std::max({std::abs(W), D, pr.torque_scale * theta_a * 1e-6});
      worst = std::max(worst, std::abs(W - dE - D) / scale);
    }
    // the slider reset leaves ½k|Δu|² per slipping step: ½ Δθ/θ_y of the slip work (first order)
    const double tol_e = std::max(1e-6, theta_a / Nq / pr.theta_y);
    rec.add("energy balance per cycle |W - ΔE - D|/W (" + shape + ")", worst, 0.0, worst, "-", pass_fail(worst <= tol_e),
            "tol Δθ/θ_y = " + fmt(tol_e, 3) + ": the slider reset leaves ½k|Δu|² per slipping step (first order in Δθ)");
    if (cw.enabled() && !sine) {
      std::vector<std::vector<double>> rows;
      for (long k = c0(2); k <= c0(3); k += 4) rows.push_back({run.theta[k], run.M[k]});
      cw.write("hysteresis_" + lc.name + "_" + (lc.kind == LawKind::rolling ? "rolling" : "twisting") + ".csv",
               "theta_rad,torque_Nm", rows);
    }
  }
}

// ---------------------------------------------------------------------------------------------
const double kRates[] = {1, 2, 5, 10, 20, 100};

void rate_kinematic(const LawCase& lc, const Probe& pr, const CurveWriter& cw, Recorder& rec) {
  const double theta_a = theta_amplitude(pr);
  const double Tq_base = 10.0;
  const long Nq = 1000;
  bool first = true;
  for (int sine = 0; sine < 2; ++sine) {
    std::vector<RotationRun> runs;
    for (double rate : kRates) {
      const double Tq = Tq_base / rate;
      auto th = [&](double t) { return sine ? theta_a * std::sin(kPi * t / (2 * Tq)) : theta_a * triangle(t / Tq); };
      visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
        runs.push_back(run_wall_rotation(model, lc, th, nullptr, 5 * Tq, 5 * Nq));
      });
    }
    double worst = 0, worst_rate = 1;
    for (std::size_t r = 1; r < runs.size(); ++r)
      for (std::size_t k = 0; k < runs[0].M.size(); ++k) {
        const double e = std::abs(runs[r].M[k] - runs[0].M[k]) / runs[0].scale;
        if (e > worst) {
          worst = e;
          worst_rate = kRates[r];
        }
      }
    const std::string shape = sine ? "sinusoid" : "ramp/triangle";
    // round-off: the same θ increments at every rate, Δθ = ω Δt rounded differently
    rec.add("max |M(θ;rate) - M(θ;base)|/M_max, rates 1-100x (" + shape + ")", worst, 0.0, worst, "-",
            pass_fail(worst <= 1e-9),
            "tol 1e-9 (round-off); worst at " + fmt(worst_rate, 3) + "x; base rate " + fmt(theta_a / Tq_base, 3) +
                " rad/s; dashpots off",
            first);
    first = false;
    if (cw.enabled() && !sine) {
      std::vector<std::vector<double>> rows;
      for (std::size_t k = 0; k < runs[0].M.size(); k += 5) {
        std::vector<double> row{runs[0].theta[k]};
        for (const auto& r : runs) row.push_back(r.M[k]);
        rows.push_back(row);
      }
      cw.write("rate_kinematic_" + lc.name + "_" + (lc.kind == LawKind::rolling ? "rolling" : "twisting") + ".csv",
               "theta_rad,M_1x,M_2x,M_5x,M_10x,M_20x,M_100x", rows);
    }
  }
}

// A3 dynamic: the sphere's centre fixed on the wall (no sliding friction), free to rotate, loaded
// by an external moment ramping to 0.8 M_max and back.
template <class Model>
std::vector<double> run_moment_ramp(const Model& model, const LawCase& lc, double M_peak, double T, long N) {
  const Reference& r = ref();
  const Vec3 n{0, 0, 1};
  const Vec3 axis = lc.kind == LawKind::rolling ? Vec3{0, 1, 0} : n;
  PairConfig cfg;
  cfg.j_is_wall = true;
  cfg.wall_normal = n;
  PairDriver d(model, cfg);
  Body i = make_sphere({0, 0, r.R - r.delta0()}, r.R, r.rho);
  const Body wall = make_wall();
  const double dt = T / N;
  double w = 0, theta = 0;
  std::vector<double> out;
  out.reserve(N + 1);
  for (long k = 0; k <= N; ++k) {
    const double t = k * dt;
    i.w = w * axis;
    const PairSample s = d.step(i, wall, t, dt);
    out.push_back(theta);
    const double u = t / T;
    const double M_ext = M_peak * (u <= 0.5 ? 2 * u : 2 * (1 - u));
    // symplectic Euler on the spin about the axis
    w += dt * (M_ext + dot(s.torque_i, axis)) / i.I;
    theta += dt * w;
  }
  return out;
}

void rate_dynamic(const LawCase& lc, const Probe& pr, const CurveWriter& cw, Recorder& rec) {
  const Reference& r = ref();
  const double I = particle_mass_inertia(3, r.R, r.rho).inertia;
  const double k = lc.response() == Response::elastic_plastic && pr.k_ang > 0 ? pr.k_ang : pr.torque_scale / pr.theta_y;
  const double period = 2 * kPi * std::sqrt(I / k);
  const double T_base = 1000 * period;  // quasi-static: the ramp lasts 1000 natural periods
  const long N = 50000;                 // Δt = period/50 at the base rate
  const double M_peak = 0.8 * pr.torque_scale;
  ContactChoice c;
  c.mu = 0.0;  // no sliding friction: only the law resists the rotation
  std::vector<std::vector<double>> runs;
  for (double rate : kRates)
    visit_case(lc, c, false, [&](const auto& model) { runs.push_back(run_moment_ramp(model, lc, M_peak, T_base / rate, N)); });
  double worst = 0, worst_rate = 1;
  for (std::size_t q = 1; q < runs.size(); ++q)
    for (std::size_t kk = 0; kk < runs[0].size(); ++kk) {
      const double e = std::abs(runs[q][kk] - runs[0][kk]) / pr.theta_y;
      if (e > worst) {
        worst = e;
        worst_rate = kRates[q];
      }
    }
  // error model: an undamped spring of the stiffness it shows in this motion, k_eff = M_peak/θ_peak
  // at the base rate, follows a ramp of rate r = 2 M_peak/T with an oscillation of amplitude
  // r/(k_eff ω_eff) started at each corner (up to 3× that where the rate reverses); tolerance 4×
  // at the fastest rate
  double theta_peak = 0;
  for (double th : runs[0]) theta_peak = std::max(theta_peak, std::abs(th));
  const double k_eff = theta_peak > 0 ? M_peak / theta_peak : 0.0;
  const double ramp_rate = 2 * M_peak / (T_base / kRates[5]);
  // capped at θ_y/2: a curve that moves by more than half the yield rotation is not the same curve
  const double tol = k_eff > 0 ? std::min(0.5, 4 * ramp_rate / (k_eff * std::sqrt(k_eff / I)) / pr.theta_y) : 0.0;
  rec.add("max |θ(M;rate) - θ(M;base)|/θ_y, moment ramp to 0.8 M_max, rates 1-100x", worst, 0.0, worst, "-",
          pass_fail(worst <= tol),
          "tol " + fmt(tol, 3) + " θ_y (4× the inertial lag of a spring of the measured k_eff = " + fmt(k_eff, 3) +
              " N·m/rad at 100x, at most 0.5); worst at " + fmt(worst_rate, 3) + "x; base ramp " + fmt(T_base, 3) + " s, Δt " +
              fmt(T_base / N, 3) + " s at 1x",
          true);
  if (cw.enabled()) {
    std::vector<std::vector<double>> rows;
    for (std::size_t kk = 0; kk < runs[0].size(); kk += 250) {
      const double u = static_cast<double>(kk) / N;
      std::vector<double> row{0.8 * (u <= 0.5 ? 2 * u : 2 * (1 - u))};
      for (const auto& run : runs) row.push_back(run[kk] / pr.theta_y);
      rows.push_back(row);
    }
    cw.write("rate_dynamic_" + lc.name + "_" + (lc.kind == LawKind::rolling ? "rolling" : "twisting") + ".csv",
             "M_over_Mmax,theta_1x,theta_2x,theta_5x,theta_10x,theta_20x,theta_100x", rows);
  }
}

// ---------------------------------------------------------------------------------------------
// Every normal law set up for the reference contact (traits.hpp with_stiffness): the ball's weight
// m g at the reference overlap δ0 against a wall, dashpot off (e = 1), the default plastic branch.
std::map<std::string, double> normal_params(const std::string& name) {
  const Reference& r = ref();
  NormalTarget t;
  t.k_n = r.k_n;
  t.delta = r.delta0();
  t.R_eff = r.R;
  t.m_eff = r.mass();
  t.restitution = 1.0;
  return NormalLaws::params_for_stiffness(name, t);
}

void normal_cycling(const LawCase& lc, const Probe& pr, Recorder& rec) {
  const Reference& r = ref();
  // small enough to stay elastic at the lowest load of every normal law (Hertz: F ∝ δ^1.5), so that
  // slip dissipation cannot hide a load-dependent stiffness
  const double theta1 = 0.2 * pr.theta_y;
  const double T = 1.0;
  const int cycles = 4;
  const long Nc = 4000;
  double worst_rel = INFINITY;  // most negative closed-cycle work / throughput
  std::string worst_where;
  std::string per_law;
  for (const auto& nname : NormalLaws::names()) {
    NormalLaw nl;
    try {
      nl = NormalLaws::make(nname, normal_params(nname));
    } catch (const std::exception& e) {
      rec.add("closed-cycle work, normal law " + nname, NAN, NAN, NAN, "J", "fail", std::string("harness: ") + e.what());
      continue;
    }
    double law_worst = INFINITY;
    for (double phase : {1.0, -1.0}) {
      RotationRun run;
      auto th = [&](double t) { return theta1 * std::sin(2 * kPi * t / T); };
      // the overlap at twice the rotation frequency, so that the spring is loaded at one stiffness
      // and unloaded at another (∮ θ²/2 dk ≠ 0 for a load-dependent stiffness)
      auto de = [&](double t) { return r.delta0() * (1 + 0.5 * phase * std::sin(4 * kPi * t / T)); };
      std::visit(
          [&](const auto& normal) {
            visit_case_with(lc, normal, ContactChoice{}, false, [&](const auto& model) {
              run = run_wall_rotation(model, lc, th, de, T * cycles, Nc * cycles);
            });
          },
          nl);
      // closed cycles 2..4 (the first may shake down): work done on the rolling/twisting law
      const double W = loop_work(run, Nc, Nc * cycles) / (cycles - 1);
      const double thr = loop_throughput(run, Nc, Nc * cycles) / (cycles - 1);
      const double rel = thr > 0 ? W / thr : 0.0;
      rec.add("closed-cycle work/throughput, normal law " + nname + (phase > 0 ? ", + phase" : ", − phase"), rel, NAN,
              NAN, "-", "info",
              "work on the law per cycle " + fmt(W, 4) + " J over throughput " + fmt(thr, 4) +
                  " J (cycles 2-4); 0 for a conservative spring, 1 for a purely dissipative torque, < 0: energy created");
      if (rel < law_worst) law_worst = rel;
      if (rel < worst_rel) {
        worst_rel = rel;
        worst_where = nname + (phase > 0 ? " (+ phase)" : " (− phase)");
      }
    }
    per_law += " " + nname + ": " + fmt(law_worst, 3) + ";";
  }
  // error model: trapezoidal work of a spring whose lever arm changes with δ: ≈ (ΔR*/R*)·2π/N ≈ 1e-7
  const double tol = 1e-6;
  rec.add("min closed-cycle work/throughput under normal-load cycling (all normal laws, both phases)", worst_rel, 0.0,
          worst_rel, "-", pass_fail(worst_rel >= -tol),
          (worst_rel >= -tol ? std::string("no energy created") : "ENERGY CREATED (" + worst_where + ")") +
              "; tol -1e-6; θ = 0.2 θ_y sin(Ωt), δ = δ0(1 ± 0.5 sin(2Ωt));" + per_law,
          true);
}

// C, pair part: the ledger of a hysteresis run and of a normal-cycling run with the linear law.
void energy_pair(const LawCase& lc, const Probe& pr, Recorder& rec) {
  const Reference& r = ref();
  const double theta_a = theta_amplitude(pr);
  const double Tq = 10.0;
  const long Nq = 2000;
  RotationRun h, c;
  visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
    h = run_wall_rotation(model, lc, [&](double t) { return theta_a * triangle(t / Tq); }, nullptr, 13 * Tq, 13 * Nq);
    c = run_wall_rotation(
        model, lc, [&](double t) { return 0.5 * pr.theta_y * std::sin(2 * kPi * t); },
        [&](double t) { return r.delta0() * (1 + 0.5 * std::cos(2 * kPi * t)); }, 4.0, 16000);
  });
  const double eh = h.ledger.relative_imbalance(), ec = c.ledger.relative_imbalance();
  // error model: the slider reset leaves ½k|Δu|² per slipping step, relative to the slip work
  // M_m Δθ: ½ Δθ/θ_y with Δθ = θ_a/N_q; tolerance Δθ/θ_y (or 1e-6 for runs that never slip)
  const double tol = std::max(1e-6, theta_a / Nq / pr.theta_y);
  rec.add("ledger |W - ΔE - D|/throughput, pair runs (3 hysteresis cycles; normal-load cycling)", std::max(eh, ec), 0.0,
          std::max(eh, ec), "-", pass_fail(std::max(eh, ec) <= tol),
          "tol Δθ/θ_y = " + fmt(tol, 3) + "; hysteresis " + fmt(eh, 3) + ", normal cycling " + fmt(ec, 3) +
              " (imbalance " + fmt(c.ledger.imbalance(), 3) + " J)",
          true);
  const double W_loop = loop_work(h, Nq * 5, Nq * 9);
  rec.add("closed-cycle work on the law, hysteresis cycle 2", W_loop, 0.0, W_loop, "J",
          pass_fail(W_loop >= -1e-9 * pr.torque_scale * theta_a), "must be ≥ 0 (a passive law)");
}

}  // namespace

void run_cycle_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                        std::vector<VerdictRecord>& out) {
  Recorder rec{&lc, protocol, &out};
  const Probe pr = probe_law(lc);
  if (protocol == "hysteresis") hysteresis(lc, pr, cw, rec);
  else if (protocol == "rate_kinematic") rate_kinematic(lc, pr, cw, rec);
  else if (protocol == "rate_dynamic") rate_dynamic(lc, pr, cw, rec);
  else if (protocol == "normal_cycling") normal_cycling(lc, pr, rec);
  else if (protocol == "energy") energy_pair(lc, pr, rec);
}

}  // namespace rollbench::verification
