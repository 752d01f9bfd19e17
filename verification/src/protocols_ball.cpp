// rollbench — ball-on-plane protocols (docs/battery.md §B): stop time and distance, slide-to-roll
// transition, viscous decay, incline hold, chatter after the stop, convergence under Δt halving
// against the Odeint/GSL reference of the same ODE, and the ball part of the energy ledger (C).
#include <algorithm>
#include <cmath>
#include <string>

#include "internal.hpp"
#include "rollbench/singlecontact/ball_on_plane.hpp"
#include "rollbench/singlecontact/reference_ode.hpp"

namespace rollbench::verification {
namespace {

using namespace singlecontact;

// The reference ball: the reference contact's sphere (or the disk of depth 2R) with the
// linear normal law at e = 0.5 and the Coulomb slider, Δt = t_c/50.
BallConfig ball_config(bool disk, double beta = 0) {
  const Reference& r = ref();
  BallConfig c;
  c.R = r.R;
  c.rho = r.rho;
  c.disk = disk;
  c.g = r.g;
  c.beta = beta;
  const Body b = disk ? make_disk({}, r.R, r.rho) : make_sphere({}, r.R, r.rho);
  c.delta0 = b.m * r.g * std::cos(beta) / r.k_n;  // static overlap
  c.dt = r.ball_dt();
  return c;
}
ContactChoice ball_contact() {
  ContactChoice c;
  c.e = ref().e;
  return c;
}
// rolling deceleration factor: 5/7 sphere, 2/3 disk (docs/battery.md §B)
double roll_factor(bool disk) { return disk ? 2.0 / 3.0 : 5.0 / 7.0; }

template <class F>
BallResult run(const LawCase& lc, const BallConfig& c, bool damped, const ContactChoice& cc, F&& tweak) {
  BallResult res;
  BallConfig cfg = c;
  tweak(cfg);
  visit_case(lc, cc, damped, [&](const auto& model) { res = run_ball(model, cfg); });
  return res;
}

void ball_stop(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  bool first = true;
  for (bool disk : {false, true}) {
    const double f = roll_factor(disk);
    // rolling start: deceleration f μ_r g, stop time v0/(f μ_r g), distance v0²/(2 f μ_r g)
    const double t_ref = r.v0 / (f * r.mu_r * r.g), x_ref = r.v0 * r.v0 / (2 * f * r.mu_r * r.g);
    const BallResult b = run(lc, ball_config(disk), true, ball_contact(), [&](BallConfig& c) {
      c.v0 = r.v0;
      c.rolling_start = true;
      c.t_end = 2.5 * t_ref;
      c.stop_at_rest = true;
    });
    const std::string body = disk ? "disk (2D)" : "sphere";
    if (!b.stopped) {
      rec.add("stop time, " + body + ", rolling start", NAN, t_ref, NAN, "s", "fail",
              "does not stop within " + fmt(2.5 * t_ref, 3) + " s (v = " + fmt(b.last.v, 3) + " m/s at the end)", first);
      first = false;
      continue;
    }
    const double et = std::abs(b.t_stop - t_ref) / t_ref, ex = std::abs(b.x_stop - x_ref) / x_ref;
    // error model: soft contact lever arm a = R − δ (δ/R = 1e-3 → 0.2 % on 1/(I + m a²)), stop
    // detection to Δt (5e-5 relative)
    const double tol = 1e-2;
    rec.add("stop time, " + body + ", rolling start", b.t_stop, t_ref, et, "s", pass_fail(et <= tol && ex <= tol),
            "relative error, tol 1 %; closed form v0/(" + std::string(disk ? "2/3" : "5/7") + " μ_r g); distance " +
                fmt(b.x_stop, 6) + " m vs " + fmt(x_ref, 6) + " m (error " + fmt(ex, 3) + "); Δt = t_c/50",
            first);
    first = false;
  }
}

void ball_slide_roll(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  const double mu = r.mu, mr = r.mu_r, g = r.g, v0 = r.v0;
  // docs/battery.md §B: t1 = 2 v0/(g(7μ − 5μ_r)), v1 = 5 v0 (μ − μ_r)/(7μ − 5μ_r)
  const double t1 = 2 * v0 / (g * (7 * mu - 5 * mr));
  const double v1 = 5 * v0 * (mu - mr) / (7 * mu - 5 * mr);
  const double x1 = v0 * t1 - 0.5 * mu * g * t1 * t1;
  const double t_stop = t1 + v1 / (5.0 / 7.0 * mr * g);
  const double x_stop = x1 + v1 * v1 / (2 * 5.0 / 7.0 * mr * g);
  const BallResult b = run(lc, ball_config(false), true, ball_contact(), [&](BallConfig& c) {
    c.v0 = v0;
    c.rolling_start = false;
    c.t_end = 2.5 * t_stop;
    c.stop_at_rest = true;
  });
  const double tol = 1e-2;
  if (!b.stopped) {
    rec.add("stop time, sliding start", NAN, t_stop, NAN, "s", "fail",
            "does not stop within " + fmt(2.5 * t_stop, 3) + " s; slide-to-roll at t = " + fmt(b.t_roll, 5) + " s, v = " +
                fmt(b.v_roll, 5) + " m/s",
            true);
    return;
  }
  auto rel = [](double a, double b2) { return std::abs(a - b2) / std::abs(b2); };
  const double e[5] = {rel(b.t_stop, t_stop), rel(b.x_stop, x_stop), rel(b.t_roll, t1), rel(b.v_roll, v1), rel(b.x_roll, x1)};
  const bool ok = *std::max_element(e, e + 5) <= tol;
  rec.add("stop time, sliding start", b.t_stop, t_stop, e[0], "s", pass_fail(ok),
          "tol 1 % on each of t_stop, x_stop, t1, v1, x1 (worked example: " + fmt(t_stop, 6) + " s, " + fmt(x_stop, 5) +
              " m)",
          true);
  rec.add("stop distance, sliding start", b.x_stop, x_stop, e[1], "m", pass_fail(e[1] <= tol), "relative error");
  rec.add("end of sliding t1", b.t_roll, t1, e[2], "s", pass_fail(e[2] <= tol),
          "relative; the soft tangential spring sticks within ~Δt of the rigid transition");
  rec.add("velocity at end of sliding v1", b.v_roll, v1, e[3], "m/s", pass_fail(e[3] <= tol), "relative");
  rec.add("distance at end of sliding x1", b.x_roll, x1, e[4], "m", pass_fail(e[4] <= tol), "relative");
}

void viscous_decay(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  const double tau_ref = 7.0 / (5.0 * r.mu_r * r.g);
  const BallResult b = run(lc, ball_config(false), true, ball_contact(), [&](BallConfig& c) {
    c.v0 = r.v0;
    c.t_end = 1.0;
    c.record_every = 1;
  });
  auto spin_at = [&](double t) {
    const auto k = static_cast<std::size_t>(std::llround(t / (b.trace[1].t - b.trace[0].t)));
    return b.trace[std::min(k, b.trace.size() - 1)].spin;
  };
  const double s1 = spin_at(0.1), s2 = spin_at(0.5), s3 = spin_at(0.9);
  const double tau_a = s1 > 0 && s2 > 0 ? 0.4 / std::log(s1 / s2) : NAN;
  const double tau_b = s2 > 0 && s3 > 0 ? 0.4 / std::log(s2 / s3) : NAN;
  const bool exponential = std::isfinite(tau_a) && std::isfinite(tau_b) && std::abs(tau_a - tau_b) <= 0.01 * tau_a;
  if (lc.response() == Response::viscous) {
    const double err = std::abs(tau_b - tau_ref) / tau_ref;
    rec.add("spin decay time constant", tau_b, tau_ref, err, "s", pass_fail(exponential && err <= 1e-2),
            "closed form 7/(5 μ_r g) with μ_r in s/m; tol 1 % (lever arm a² vs R²: 0.2 %); τ over [0.1,0.5] s " +
                fmt(tau_a, 5) + ", over [0.5,0.9] s " + fmt(tau_b, 5),
            true);
  } else {
    rec.add("spin decay time constant (exponential fit)", tau_b, tau_ref, NAN, "s", "info",
            std::string(exponential ? "exponential" : "not exponential") + ": τ over [0.1,0.5] s " + fmt(tau_a, 4) +
                ", over [0.5,0.9] s " + fmt(tau_b, 4) + "; the closed form applies to viscous laws only",
            true);
  }
}

// Residual motion of a ball that should be at rest, at Δt and Δt/2 (classify_rest, internal.hpp).
struct Residual {
  double rms[2] = {NAN, NAN};   // RMS spin over the window, rad/s, at Δt and Δt/2
  double creep[2] = {NAN, NAN}; // drift of the window-mean position between the window's halves, m
  double theta_mean = NAN;      // mean rotation angle over the window at Δt, rad
  double window = 0;            // s
  double R = 0;                 // m
  double ratio() const { return rms[1] > 0 ? rms[0] / rms[1] : NAN; }
};
Rest classify(const Residual& r, double rms_tol, double creep_tol) {
  return classify_rest(r.rms[0], r.rms[1], r.creep[0], r.rms[0] * r.R * r.window, rms_tol, creep_tol);
}
// Runs `c` at Δt and Δt/2 and measures the residual motion over [t0, t1].
Residual residual(const LawCase& lc, BallConfig c, double t0, double t1) {
  Residual out;
  out.window = t1 - t0;
  out.R = c.R;
  for (int h = 0; h < 2; ++h) {
    BallConfig ch = c;
    ch.dt = c.dt / (1 << h);
    ch.t_end = t1;
    ch.record_every = 1;
    ch.stop_at_rest = false;
    const BallResult b = run(lc, ch, true, ball_contact(), [](BallConfig&) {});
    double theta = 0, th_sum = 0, s2 = 0, xa = 0, xb = 0;
    long n = 0, na = 0, nb = 0;
    const double tm = 0.5 * (t0 + t1);
    for (const auto& s : b.trace) {
      theta += s.spin * ch.dt;
      if (s.t < t0) continue;
      th_sum += theta;
      s2 += s.spin * s.spin;
      ++n;
      if (s.t < tm) { xa += s.x; ++na; } else { xb += s.x; ++nb; }
    }
    out.rms[h] = std::sqrt(s2 / std::max(n, 1L));
    out.creep[h] = std::abs(xb / std::max(nb, 1L) - xa / std::max(na, 1L));
    if (h == 0) out.theta_mean = th_sum / std::max(n, 1L);
  }
  return out;
}

void incline_hold(const LawCase& lc, const Probe& pr, Recorder& rec) {
  const Reference& r = ref();
  // below: tan β = μ_r/2 (a static state must hold); above: tan β = 2 μ_r (must roll)
  const double beta_lo = std::atan(0.5 * r.mu_r), beta_hi = std::atan(2.0 * r.mu_r);
  const BallConfig c = ball_config(false, beta_lo);
  const Residual res = residual(lc, c, 0.5, 1.0);
  const double rms_tol = 1e-6 * r.v0 / r.R, creep_tol = 1e-6 * r.R;
  const Rest rest = classify(res, rms_tol, creep_tol);
  const bool held = rest != Rest::chatter;
  rec.add("hold at tan β = μ_r/2: RMS spin over 0.5-1 s", res.rms[0], 0.0, res.rms[0], "rad/s", pass_fail(held),
          std::string(rest_name(rest)) + "; RMS spin " + fmt(res.rms[0], 3) + " rad/s at Δt, " + fmt(res.rms[1], 3) +
              " at Δt/2; window-mean drift " + fmt(res.creep[0], 3) + " m (at rest: spin ≤ 1e-4 rad/s, drift ≤ 1e-8 m)",
          true);
  if (lc.response() == Response::elastic_plastic) {
    // closed form: static rotation m g R sin β / k_r (docs/battery.md §B), k_r the measured slope
    const double m = make_sphere({}, r.R, r.rho).m;
    const double theta_ref = m * r.g * r.R * std::sin(beta_lo) / pr.k_ang;
    const double e = std::abs(res.theta_mean - theta_ref) / theta_ref;
    rec.add("static rotation at tan β = μ_r/2", res.theta_mean, theta_ref, e, "rad", pass_fail(e <= 2e-2),
            "closed form m g R sin β/k_r (rigid tangential contact); tol 2 % (lever arm a vs R: 0.1 %; a rolling "
            "velocity that sees the tangential spring's elongation shifts it by that elongation/a)");
  }
  // above: acceleration (5/7) g (sin β − μ_r cos β)
  BallConfig ch = ball_config(false, beta_hi);
  ch.t_end = 0.8;
  ch.record_every = 1;
  const BallResult hi = run(lc, ch, true, ball_contact(), [](BallConfig&) {});
  auto v_at = [&](double t) { return hi.trace[std::min(static_cast<std::size_t>(std::llround(t / ch.dt)), hi.trace.size() - 1)].v; };
  const double acc = (v_at(0.8) - v_at(0.4)) / 0.4;
  const double acc_ref = 5.0 / 7.0 * r.g * (std::sin(beta_hi) - r.mu_r * std::cos(beta_hi));
  const double ea = std::abs(acc - acc_ref) / acc_ref;
  rec.add("roll at tan β = 2 μ_r: acceleration", acc, acc_ref, ea, "m/s^2", pass_fail(ea <= 1e-2),
          "closed form (5/7) g (sin β − μ_r cos β); tol 1 %");
}

void chatter(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  const double t_ref = r.v0 / (5.0 / 7.0 * r.mu_r * r.g);
  BallConfig c = ball_config(false);
  c.v0 = r.v0;
  c.t_end = 2.5 * t_ref;
  c.stop_at_rest = true;
  const BallResult b = run(lc, c, true, ball_contact(), [](BallConfig&) {});
  if (!b.stopped) {
    rec.add("residual spin after the stop", NAN, 0.0, NAN, "rad/s", "fail",
            "does not stop within " + fmt(2.5 * t_ref, 3) + " s (no static state to chatter about)", true);
    return;
  }
  const Residual res = residual(lc, c, b.t_stop + 0.25, b.t_stop + 0.5);
  const Rest rest = classify(res, 1e-6 * r.v0 / r.R, 1e-6 * r.R);
  rec.add("residual RMS spin 0.25-0.5 s after the stop", res.rms[0], 0.0, res.rms[0], "rad/s",
          pass_fail(rest != Rest::chatter),
          std::string(rest_name(rest)) + "; RMS spin " + fmt(res.rms[0], 3) + " rad/s at Δt = " + fmt(c.dt, 3) + " s, " +
              fmt(res.rms[1], 3) + " at Δt/2 (ratio " + fmt(res.ratio(), 3) + ": ≈ 2 for chatter ∝ Δt, ≈ 1 for elastic rocking)",
          true);
}

void convergence(const LawCase& lc, const Probe& pr, Recorder& rec) {
  const Reference& r = ref();
  const Body b = make_sphere({}, r.R, r.rho);
  const double a = r.a();
  StickOde ode;
  ode.m = b.m;
  ode.I = b.I;
  ode.a = a;
  ode.k_t = r.k_t();
  // tangential dashpot at half the critical damping of the tangential mode (m_t = m I/(I + m a²)),
  // in the ODE and the DEM alike, so that the stick oscillation (period ≈ 6 ms) decays and the
  // comparison at T sees the smooth motion, not the phase of an undamped 1 kHz oscillation
  const double m_t = b.m * b.I / (b.I + b.m * a * a);
  ode.gamma_t = 0.5 * 2.0 * std::sqrt(r.k_t() * m_t);
  bool have_ode = true;
  double v0 = r.v0, T = 0.5;
  std::string which;
  switch (lc.response()) {
    case Response::free:
    case Response::constant_torque:
      ode.kind = ResistingTorque::constant;
      ode.M0 = lc.response() == Response::free ? 0.0 : pr.M_max;
      which = "constant torque M_0 = " + fmt(ode.M0, 4) + " N·m until the stop";
      break;
    case Response::viscous:
      ode.kind = ResistingTorque::viscous;
      ode.c_ang = pr.c_ang;
      T = 1.0;
      which = "viscous c = " + fmt(ode.c_ang, 4) + " N·m·s/rad";
      break;
    case Response::elastic_plastic: {
      ode.kind = ResistingTorque::spring;
      ode.k_ang = pr.k_ang;
      const double I_eff = b.I + b.m * a * a;
      v0 = 0.3 * pr.theta_y * std::sqrt(pr.k_ang / I_eff) * a;  // stick phase: |θ| ≤ 0.3 θ_y
      T = 0.2;
      which = "rolling spring in stick k = " + fmt(ode.k_ang, 4) + " N·m/rad, v0 = " + fmt(v0, 3) + " m/s";
      break;
    }
    default: have_ode = false;
  }
  const OdeState y0{0.0, v0, v0 / a, 0.0, 0.0};
  double x_ref = NAN;
  if (have_ode) {
    const OdeSolution so = integrate_odeint(ode, y0, T, 1e-12);
    const OdeSolution sg = integrate_gsl(ode, y0, T, 1e-12);
    double diff = 0;
    const double scales[5] = {v0 * T, v0, v0 / a, v0 * T, v0 / a * T};
    for (int i = 0; i < 5; ++i) diff = std::max(diff, std::abs(so.y[i] - sg.y[i]) / std::max(std::abs(so.y[i]), scales[i]));
    rec.add("Odeint (RKF78) vs GSL (rk8pd) reference, max relative state difference", diff, 0.0, diff, "-",
            pass_fail(diff <= 1e-8), "tol 1e-8; both at tolerance 1e-12; ODE: " + which + ", T = " + fmt(T, 3) + " s");
    x_ref = so.y[0];
  }
  // DEM at Δt = t_c/25 ... t_c/200, quasi-static parameter set (the ODE's), e = 1
  std::vector<double> xs, dts;
  ContactChoice cc;
  cc.e = 1.0;
  cc.gamma_t = ode.gamma_t;
  for (int h = 0; h < 4; ++h) {
    BallConfig c = ball_config(false);
    // a whole number of steps to T, so that the last sample is at T exactly
    c.dt = T / std::ceil(T / (r.t_contact() / (25.0 * (1 << h))));
    c.v0 = v0;
    c.t_end = T;
    const BallResult res = run(lc, c, false, cc, [](BallConfig&) {});
    xs.push_back(res.last.x);
    dts.push_back(c.dt);
  }
  const double scale = v0 * T;
  if (have_ode) {
    std::vector<double> e;
    for (double x : xs) e.push_back(std::abs(x - x_ref) / scale);
    const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]), p3 = std::log2(e[2] / e[3]);
    const bool roundoff = e[0] < 1e-10;
    rec.add("order of the DEM error against the reference ODE under Δt halving", roundoff ? NAN : p3, 1.0, NAN, "-", "info",
            std::string(roundoff ? "error at round-off at every Δt (the DEM reproduces the ODE exactly); " : "") +
                "errors |x(T) − x_ref|/(v0 T) at Δt = t_c/25..t_c/200: " + fmt(e[0], 3) + ", " + fmt(e[1], 3) + ", " +
                fmt(e[2], 3) + ", " + fmt(e[3], 3) + "; orders " + fmt(p1, 3) + ", " + fmt(p2, 3) + ", " + fmt(p3, 3) +
                ". Symplectic Euler with history integrated at the step's start velocities: first order expected; "
                "an error that stops falling is model error (the law is not the ODE's torque)",
            true);
  } else {
    const double p = std::log2(std::abs(xs[1] - xs[2]) / std::abs(xs[2] - xs[3]));
    rec.add("self-convergence order under Δt halving (Richardson)", p, 1.0, NAN, "-", "info",
            "no reference ODE for this law's response; x(T) differences between successive Δt", true);
  }
}

void energy_ball(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  // The ledger with the laws' reported dissipation, at Δt and Δt/2. Error model: the sliders
  // report on each slipping step the trial-spring energy ½k|ξ + Δu|² − ½k|ξ_reset|², which exceeds
  // the work of the capped force by ≈ ½k|Δu|² (law.hpp): first order in Δt, large when one step's
  // trial force k|Δu| exceeds the Coulomb cap. The ledger must close at first order (ratio ≈ 2 per
  // halving) or be below 1e-3; the true dissipation W − ΔK − ΔE must never be negative.
  double imb[2][2], trueD[2][2], thr[2][2];
  for (int h = 0; h < 2; ++h)
    for (int sl = 0; sl < 2; ++sl) {
      const BallResult b = run(lc, ball_config(false), true, ball_contact(), [&](BallConfig& c) {
        c.v0 = r.v0;
        c.rolling_start = sl == 0;
        c.dt /= (1 << h);
        c.t_end = 1.0;
      });
      const auto& L = b.ledger;
      imb[h][sl] = L.relative_imbalance();
      thr[h][sl] = L.throughput;
      trueD[h][sl] = L.work_external - (L.kinetic() - L.kinetic0) - (L.stored.total() - L.stored0.total());
    }
  const double tol = 1e-3;
  bool ok = true;
  std::string note;
  for (int sl = 0; sl < 2; ++sl) {
    const double ratio = imb[1][sl] > 0 ? imb[0][sl] / imb[1][sl] : INFINITY;
    const bool conv = imb[0][sl] <= tol || (ratio >= 1.6 && ratio <= 2.5);
    ok = ok && conv;
    note += std::string(sl ? "; sliding start " : "rolling start ") + fmt(imb[0][sl], 3) + " at Δt, " + fmt(imb[1][sl], 3) +
            " at Δt/2 (ratio " + fmt(ratio, 3) + ")";
  }
  rec.add("ledger |W - ΔK - ΔE - D_reported|/throughput, ball runs (1 s, Δt = t_c/50)", std::max(imb[0][0], imb[0][1]),
          0.0, std::max(imb[0][0], imb[0][1]), "-", pass_fail(ok),
          "pass if ≤ 1e-3 or converging at first order (the sliders' ½k|Δu|² per slipping step); " + note);
  const double minD = std::min({trueD[0][0] / thr[0][0], trueD[0][1] / thr[0][1], trueD[1][0] / thr[1][0],
                                trueD[1][1] / thr[1][1]});
  rec.add("true dissipation (W - ΔK - ΔE)/throughput, ball runs", minD, NAN, NAN, "-", pass_fail(minD >= -1e-6),
          "must be ≥ 0: the contact never gives mechanical energy to the ball (tol 1e-6)");
}

}  // namespace

void run_ball_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                       std::vector<VerdictRecord>& out) {
  Recorder rec{&lc, protocol, &out};
  if (lc.kind != LawKind::rolling) {
    if (protocol != "energy")
      rec.not_applicable("the ball-on-plane protocols test rolling resistance; a ball rolling on a plane does not twist");
    return;
  }
  const Probe pr = probe_law(lc);
  if (protocol == "ball_stop") ball_stop(lc, rec);
  else if (protocol == "ball_slide_roll") ball_slide_roll(lc, rec);
  else if (protocol == "viscous_decay") viscous_decay(lc, rec);
  else if (protocol == "incline_hold") incline_hold(lc, pr, rec);
  else if (protocol == "chatter") chatter(lc, rec);
  else if (protocol == "convergence") convergence(lc, pr, rec);
  else if (protocol == "energy") energy_ball(lc, rec);
  if (cw.enabled() && protocol == "ball_stop") {
    // v and spin against time with the closed form, for the plot
    const BallResult b = run(lc, ball_config(false), true, ball_contact(), [&](BallConfig& c) {
      c.v0 = ref().v0;
      c.rolling_start = false;
      c.t_end = 1.6;
      c.record_every = 100;
    });
    const double mu = ref().mu, mr = ref().mu_r, g = ref().g, v0 = ref().v0, R = ref().R;
    const double t1 = 2 * v0 / (g * (7 * mu - 5 * mr)), v1 = 5 * v0 * (mu - mr) / (7 * mu - 5 * mr);
    std::vector<std::vector<double>> rows;
    for (const auto& s : b.trace) {
      // closed form: sliding v = v0 − μ g t, R s = (5/2)(μ − μ_r) g t; then rolling v = R s = v1 − (5/7) μ_r g (t − t1)
      double v_cf, w_cf;
      if (s.t <= t1) {
        v_cf = v0 - mu * g * s.t;
        w_cf = 2.5 * (mu - mr) * g * s.t / R;
      } else {
        v_cf = std::max(0.0, v1 - 5.0 / 7.0 * mr * g * (s.t - t1));
        w_cf = v_cf / R;
      }
      rows.push_back({s.t, s.v, s.spin * R, v_cf, w_cf * R});
    }
    cw.write("ball_" + lc.name + ".csv", "t_s,v,spin_times_R,v_closed_form,spin_times_R_closed_form", rows);
  }
}

}  // namespace rollbench::verification
