// rollbench — the engine battery's protocols (engines.hpp, docs/battery.md §E): ball on plane
// (stop time and distance, rest after the stop), the cyclic loop of a pair in gears, objectivity
// of a pre-loaded pair turned rigidly, the processor boundary and i↔j swap. Each one writes a
// deck (engines_run.cpp), runs the engine and computes the battery's figure against the same
// closed form: the ball's v0/((5/7) μ_r g), the counterpart law's `loop_form` for the motion
// `motion_gears` (traits.hpp, law_table.cpp), the rest classification `classify_rest`.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "engines_run.hpp"
#include "internal.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::verification {
namespace {

using engines::Atom;
using engines::Col;
using engines::Deck;
using engines::EngineParams;
using engines::Frame;

std::string model_of(const EngineLaw& l) {
  const auto sp = l.keyword.find(' ');
  return sp == std::string::npos ? l.keyword : l.keyword.substr(sp + 1);
}

// The reference contact of the battery (internal.hpp) as the engine's parameters. The rolling
// parameters are those of the counterpart's battery set (law_table.cpp: matched to M_m = μ_r R*
// F_n and the EPSD worked example's stiffness k_r = 2.25 k_n μ_r²), written as the engine's
// keywords; `damped` takes the battery's damped set (rolling dashpot at damping ratio 0.3).
EngineParams engine_params(const EngineLaw& l, bool damped, double restitution) {
  const Reference& r = ref();
  EngineParams p;
  p.k_n = r.k_n;
  // mass-proportional dashpot for the restitution e of a ball on the wall (m_eff = m):
  // ζ = −ln e/sqrt(π² + ln² e), γ_n = 2 ζ sqrt(k_n/m)
  const double le = std::log(restitution);
  const double zeta = restitution >= 1 ? 0.0 : -le / std::sqrt(kPi * kPi + le * le);
  p.gamma_n = 2 * zeta * std::sqrt(r.k_n / r.mass());
  p.k_t = r.k_t();
  p.mu = r.mu;
  p.mu_r = r.mu_r;
  const LawSetup* s = find_setup(l.counterpart, LawKind::rolling);
  if (!s) throw std::runtime_error("no battery set-up for counterpart law '" + l.counterpart + "'");
  auto get = [&](const char* k) {
    if (damped) {
      auto it = s->damped.find(k);
      if (it != s->damped.end()) return it->second;
    }
    auto it = s->params.find(k);
    return it == s->params.end() ? NAN : it->second;
  };
  const std::string m = model_of(l);
  const double k_match = 2.25 * r.k_n * r.mu_r * r.mu_r;  // law_table.cpp's matched k_r
  if (l.keyword == "rolling sds") {
    p.k_roll = get("k_r");
    p.gamma_roll = get("gamma_r");
    p.mu_r = get("mu_r_s");
    p.mapping = "luding_spring k_r=" + fmt(p.k_roll) + " N/m → k_roll, gamma_r=" + fmt(p.gamma_roll) +
                " kg/s → gamma_roll, mu_r_s=" + fmt(p.mu_r) + " → mu_roll (LAMMPS: R* = R_i R_j/(R_i+R_j) of the radii, limit from |F_n| total)";
  } else if (m == "epsd2") {
    p.k_t = k_match;  // epsd2's rolling stiffness is k_t R*²: k_t = c k_n μ_r² gives rollbench's c = 2.25
    p.mapping = "epsd mu_r=" + fmt(p.mu_r) + " → coefficientRollingFriction; k_r = c k_n mu_r² R*² with c=2.25 → kt = " +
                fmt(p.k_t) + " N/m (epsd2 uses kt R*²); eta_r → none (epsd2 has no dashpot)";
  } else if (m == "epsd" || m == "epsd3") {
    p.eta_r = damped ? get("eta_r") : 0.0;
    p.c = get("c");
    p.mapping = "epsd mu_r=" + fmt(p.mu_r) + " → coefficientRollingFriction, eta_r=" + fmt(p.eta_r) +
                " → coefficientRollingViscousDamping, c=" + fmt(p.c) +
                (m == "epsd3" ? " → rollingStiffness" : " (epsd's fixed 2.25)") +
                "; LIGGGHTS I_r = 1.4 m R² on a wall (rollbench I + m a²)";
  } else if (m == "cdt") {
    p.mapping = "constant_directional_torque mu_r=" + fmt(p.mu_r) +
                " → coefficientRollingFriction (LIGGGHTS on a wall: |F_n| = k_n (R − r), the elastic force)";
  }
  // the trait's inverse: for_engine of the engine's inputs must give the counterpart's parameters
  EngineRolling e;
  e.mu_r = p.mu_r;
  e.k_r = l.keyword == "rolling sds" ? p.k_roll : p.k_t;
  e.k_n = p.k_n;
  e.keyword = l.keyword;
  e.eta_r = p.eta_r;
  e.c = p.c;
  const auto back = RollingLaws::params_for_engine(l.counterpart, e);
  std::string diff;
  for (const auto& [k, v] : back) {
    const double own = get(k.c_str());
    if (std::isfinite(own) && std::abs(own - v) > 1e-9 * std::max(1.0, std::abs(own)) && k != "gamma_r")
      diff += " " + k + "=" + fmt(v) + " (battery " + fmt(own) + ")";
  }
  p.mapping += diff.empty() ? "; for_engine gives back the battery's parameters" : "; for_engine differs:" + diff;
  return p;
}

double dt_ref() { return ref().ball_dt(); }  // t_c/50 for the reference contact

// the last frame of step `step`
const Frame& at(const std::vector<Frame>& fr, long step) {
  for (auto it = fr.rbegin(); it != fr.rend(); ++it)
    if (it->step == step) return *it;
  throw std::runtime_error("no dump frame at step " + std::to_string(step));
}

struct Rec {
  const EngineLaw* law;
  const EngineParams* p;
  std::string protocol;
  std::vector<VerdictRecord>* out;
  VerdictRecord& add(const std::string& figure, double value, double reference, double error, const std::string& unit,
                     const std::string& verdict, const std::string& note, bool headline = false) {
    VerdictRecord r;
    r.law = law->counterpart;
    r.kind = "rolling";
    r.protocol = protocol;
    r.figure = figure;
    r.value = value;
    r.reference = reference;
    r.error = error;
    r.unit = unit;
    r.verdict = verdict;
    const LawSetup* s = find_setup(law->counterpart, LawKind::rolling);
    if (s) {
      auto it = s->expected.find(protocol);
      if (it != s->expected.end()) r.expected = it->second;
    }
    r.note = note + " | mapping: " + p->mapping;
    r.headline = headline;
    r.engine = law->engine;
    r.engine_law = law->keyword;
    out->push_back(r);
    return out->back();
  }
};

// ---- ball on plane, rolling start -----------------------------------------------------------
struct BallRun {
  bool stopped = false;
  double t_stop = NAN, x_stop = NAN;
  double rms = NAN, creep = NAN;  // over [t_stop + 0.25, t_stop + 0.5] s
  int sign_changes = 0;           // of the torque about y in that window, step by step
  std::vector<Frame> frames;
};

// sliding start (rolling = false): ω = 0; beta: an incline (gravity (sin β, 0, −cos β)), v0 = 0 then
BallRun ball_run(const EngineLaw& l, const EngineParams& p, const std::string& work, double dt, const std::string& tag,
                 bool rolling = true, double beta = 0, double t_end = NAN) {
  const Reference& r = ref();
  const double t_ref = r.v0 / (5.0 / 7.0 * r.mu_r * r.g);
  if (std::isnan(t_end)) t_end = t_ref + 0.6;
  Deck d;
  d.name = "ball_" + tag + "_" + l.engine + "_" + model_of(l);
  Atom a;
  a.d = 2 * r.R;
  a.rho = r.rho;
  a.z = r.R - r.delta0() * std::cos(beta);
  a.vx = beta == 0 ? r.v0 : 0.0;
  a.wy = rolling && beta == 0 ? r.v0 / r.R : 0.0;  // rolling start: v + ω × (−R e_z) = 0
  d.atoms = {a};
  d.gdir[0] = std::sin(beta);
  d.gdir[2] = -std::cos(beta);
  d.box[0] = -2;
  d.box[1] = 2;
  d.box[2] = d.box[4] = -0.05;
  d.box[3] = d.box[5] = 0.05;
  d.wall = true;
  d.gravity = r.g;
  d.dt = dt;
  const long steps = std::lround(t_end / dt);
  d.body = "run " + std::to_string(steps) + "\n";
  BallRun b;
  b.frames = engines::run_deck(l, p, d, work);
  const auto& f = b.frames;
  double x_unwrapped = 0, x_prev = f[0].atoms[0][Col::X];
  std::vector<double> xs(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {  // unwrap the periodic x
    double x = f[k].atoms[0][Col::X], dx = x - x_prev;
    if (dx > 2) dx -= 4;
    if (dx < -2) dx += 4;
    x_unwrapped += k ? dx : 0.0;
    x_prev = x;
    xs[k] = x_unwrapped;
  }
  for (std::size_t k = 1; k < f.size(); ++k) {
    const double v0 = f[k - 1].atoms[0][Col::VX], v1 = f[k].atoms[0][Col::VX];
    if (v0 > 0 && v1 <= 0) {
      const double w = v0 / (v0 - v1);
      b.stopped = true;
      b.t_stop = (static_cast<double>(f[k - 1].step) + w) * dt;
      b.x_stop = xs[k - 1] + w * (xs[k] - xs[k - 1]);
      break;
    }
  }
  if (!b.stopped) return b;
  const double t0 = b.t_stop + 0.25, t1 = b.t_stop + 0.5, tm = 0.5 * (t0 + t1);
  double s2 = 0, xa = 0, xb = 0, prev_tq = 0;
  long n = 0, na = 0, nb = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double t = static_cast<double>(f[k].step) * dt;
    if (t < t0 || t > t1) continue;
    const double w = f[k].atoms[0][Col::WY], tq = f[k].atoms[0][Col::TY];
    s2 += w * w;
    ++n;
    if (n > 1 && tq * prev_tq < 0) ++b.sign_changes;
    prev_tq = tq;
    if (t < tm) { xa += xs[k]; ++na; } else { xb += xs[k]; ++nb; }
  }
  b.rms = std::sqrt(s2 / std::max(n, 1L));
  b.creep = std::abs(xb / std::max(nb, 1L) - xa / std::max(na, 1L));
  return b;
}

void ball_stop(const EngineLaw& l, const std::string& work, const CurveWriter& cw, std::vector<VerdictRecord>& out) {
  const Reference& r = ref();
  const EngineParams p = engine_params(l, true, ref().e);
  Rec rec{&l, &p, "ball_stop", &out};
  const double t_ref = r.v0 / (5.0 / 7.0 * r.mu_r * r.g), x_ref = r.v0 * r.v0 / (2 * 5.0 / 7.0 * r.mu_r * r.g);
  const BallRun b = ball_run(l, p, work, dt_ref(), "dt");
  if (cw.enabled()) {
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < b.frames.size(); k += 20) {
      const double t = static_cast<double>(b.frames[k].step) * dt_ref();
      rows.push_back({t, b.frames[k].atoms[0][Col::VX], std::max(0.0, r.v0 - 5.0 / 7.0 * r.mu_r * r.g * t),
                      b.frames[k].atoms[0][Col::TY]});
    }
    cw.write("engine_ball_" + l.engine + "_" + model_of(l) + ".csv", "t_s,v_engine,v_closed_form,torque_y_engine", rows);
  }
  if (!b.stopped) {
    rec.add("stop time, sphere, rolling start", NAN, t_ref, NAN, "s", "fail",
            "does not stop within " + fmt(t_ref + 0.6, 3) + " s (v = " + fmt(b.frames.back().atoms[0][Col::VX], 3) +
                " m/s at the end)",
            true);
  } else {
    const double et = std::abs(b.t_stop - t_ref) / t_ref, ex = std::abs(b.x_stop - x_ref) / x_ref;
    rec.add("stop time, sphere, rolling start", b.t_stop, t_ref, et, "s", pass_fail(et <= 1e-2 && ex <= 1e-2),
            "relative error, tol 1 % (the battery's); closed form v0/(5/7 μ_r g); distance " + fmt(b.x_stop, 6) + " m vs " +
                fmt(x_ref, 6) + " m (error " + fmt(ex, 3) + "); Δt = t_c/50",
            true);
    rec.add("stop distance, sphere, rolling start", b.x_stop, x_ref, ex, "m", pass_fail(ex <= 1e-2), "relative error, tol 1 %");
  }
  // rest after the stop (the battery's `chatter`): residual spin at Δt and Δt/2, creep, torque sign changes
  Rec rc{&l, &p, "chatter", &out};
  if (!b.stopped) {
    rc.add("residual RMS spin 0.25-0.5 s after the stop", NAN, 0.0, NAN, "rad/s", "fail", "does not stop", true);
    return;
  }
  const BallRun h = ball_run(l, p, work, dt_ref() / 2, "dt2");
  const double travel = b.rms * r.R * 0.25;
  const Rest rest = classify_rest(b.rms, h.rms, b.creep, travel, 1e-6 * r.v0 / r.R, 1e-6 * r.R);
  rc.add("residual RMS spin 0.25-0.5 s after the stop", b.rms, 0.0, b.rms, "rad/s", pass_fail(rest != Rest::chatter),
         std::string(rest_name(rest)) + "; RMS spin " + fmt(b.rms, 3) + " rad/s at Δt, " + fmt(h.rms, 3) +
             " at Δt/2; window-mean drift (creep) " + fmt(b.creep, 3) + " m; torque sign changes step by step: " +
             std::to_string(b.sign_changes) + " in " + std::to_string(std::lround(0.25 / dt_ref())) + " steps",
         true);
  rc.add("torque sign changes 0.25-0.5 s after the stop", b.sign_changes, 0.0, b.sign_changes, "-", "info",
         "a law with a static state holds the ball with a torque of one sign (or decays to rest); "
         "a torque that flips every step has no static state (chatter)");
}

// ---- ball on plane, sliding start (docs/battery.md §B worked example) -------------------------
void ball_slide_roll(const EngineLaw& l, const std::string& work, const CurveWriter& cw, std::vector<VerdictRecord>& out) {
  const Reference& r = ref();
  const EngineParams p = engine_params(l, true, ref().e);
  Rec rec{&l, &p, "ball_slide_roll", &out};
  const double mu = r.mu, mr = r.mu_r, g = r.g, v0 = r.v0;
  // t1 = 2 v0/(g(7μ − 5μ_r)), v1 = 5 v0 (μ − μ_r)/(7μ − 5μ_r), then rolling at (5/7) μ_r g
  const double t1 = 2 * v0 / (g * (7 * mu - 5 * mr)), v1 = 5 * v0 * (mu - mr) / (7 * mu - 5 * mr);
  const double x1 = v0 * t1 - 0.5 * mu * g * t1 * t1;
  const double t_stop = t1 + v1 / (5.0 / 7.0 * mr * g), x_stop = x1 + v1 * v1 / (2 * 5.0 / 7.0 * mr * g);
  const BallRun b = ball_run(l, p, work, dt_ref(), "slide", false, 0.0, t_stop + 0.3);
  if (cw.enabled()) {  // the battery's ball curve (ball_<law>.csv) has the same run: same axes
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < b.frames.size(); k += 100)
      rows.push_back({static_cast<double>(b.frames[k].step) * dt_ref(), b.frames[k].atoms[0][Col::VX],
                      b.frames[k].atoms[0][Col::WY] * r.R});
    cw.write("engine_slide_" + l.engine + "_" + model_of(l) + ".csv", "t_s,v_engine,spin_times_R_engine", rows);
  }
  if (!b.stopped) {
    rec.add("stop time, sliding start", NAN, t_stop, NAN, "s", "fail", "does not stop", true);
    return;
  }
  const double et = std::abs(b.t_stop - t_stop) / t_stop, ex = std::abs(b.x_stop - x_stop) / x_stop;
  rec.add("stop time, sliding start", b.t_stop, t_stop, et, "s", pass_fail(et <= 1e-2 && ex <= 1e-2),
          "closed form t1 + v1/((5/7) μ_r g), t1 = 2 v0/(g(7μ − 5μ_r)) = " + fmt(t1, 5) + " s, v1 = " + fmt(v1, 5) +
              " m/s; distance " + fmt(b.x_stop, 6) + " m vs " + fmt(x_stop, 6) + " m (error " + fmt(ex, 3) + "); tol 1 %",
          true);
}

// ---- incline: hold at tan β = μ_r/2, roll at tan β = 2 μ_r (docs/battery.md §B) ----------------
void incline_hold(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const Reference& r = ref();
  const EngineParams p = engine_params(l, true, ref().e);
  Rec rec{&l, &p, "incline_hold", &out};
  const double lo = std::atan(0.5 * r.mu_r), hi = std::atan(2.0 * r.mu_r);
  double rms[2], creep[2];
  int flips = 0;
  for (int h = 0; h < 2; ++h) {
    const double dt = dt_ref() / (1 << h);
    const BallRun b = ball_run(l, p, work, dt, h ? "hold_dt2" : "hold_dt", false, lo, 1.0);
    double s2 = 0, xa = 0, xb = 0, prev = 0;
    long n = 0, na = 0, nb = 0;
    for (const Frame& fm : b.frames) {
      const double t = static_cast<double>(fm.step) * dt;
      if (t < 0.5) continue;
      const double w = fm.atoms[0][Col::WY], tq = fm.atoms[0][Col::TY];
      s2 += w * w;
      ++n;
      if (h == 0 && n > 1 && tq * prev < 0) ++flips;
      prev = tq;
      if (t < 0.75) { xa += fm.atoms[0][Col::X]; ++na; } else { xb += fm.atoms[0][Col::X]; ++nb; }
    }
    rms[h] = std::sqrt(s2 / std::max(n, 1L));
    creep[h] = std::abs(xb / std::max(nb, 1L) - xa / std::max(na, 1L));
  }
  const Rest rest = classify_rest(rms[0], rms[1], creep[0], rms[0] * r.R * 0.5, 1e-6 * r.v0 / r.R, 1e-6 * r.R);
  rec.add("hold at tan β = μ_r/2: RMS spin over 0.5-1 s", rms[0], 0.0, rms[0], "rad/s", pass_fail(rest != Rest::chatter),
          std::string(rest_name(rest)) + "; RMS spin " + fmt(rms[0], 3) + " rad/s at Δt, " + fmt(rms[1], 3) +
              " at Δt/2; window-mean drift " + fmt(creep[0], 3) + " m at Δt, " + fmt(creep[1], 3) +
              " m at Δt/2; torque sign changes " + std::to_string(flips) + " (at rest: spin ≤ 1e-4 rad/s, drift ≤ 1e-8 m)",
          true);
  const BallRun a = ball_run(l, p, work, dt_ref(), "roll", false, hi, 0.8);
  auto v_at = [&](double t) { return at(a.frames, std::lround(t / dt_ref())).atoms[0][Col::VX]; };
  const double acc = (v_at(0.8) - v_at(0.4)) / 0.4, acc_ref = 5.0 / 7.0 * r.g * (std::sin(hi) - r.mu_r * std::cos(hi));
  const double ea = std::abs(acc - acc_ref) / acc_ref;
  rec.add("roll at tan β = 2 μ_r: acceleration", acc, acc_ref, ea, "m/s^2", pass_fail(ea <= 1e-2),
          "closed form (5/7) g (sin β − μ_r cos β); tol 1 %");
}

// ---- a pair in gears: atoms 1 (x < 0) and 2 (x > 0) along x, spins ±w about y -------------------
struct Pair {
  double delta = 0, a = 0, F_n = 0;
};
Pair pair_point() {
  Pair q;
  q.delta = ref().delta0();
  q.a = ref().R - 0.5 * q.delta;
  q.F_n = ref().k_n * q.delta;
  return q;
}
Deck pair_deck(const std::string& name, double dt) {
  const Reference& r = ref();
  const Pair q = pair_point();
  Deck d;
  d.name = name;
  Atom a1, a2;
  a1.id = 1;
  a2.id = 2;
  a1.d = a2.d = 2 * r.R;
  a1.rho = a2.rho = r.rho;
  a1.x = -q.a;
  a2.x = q.a;
  d.atoms = {a1, a2};
  d.integrate = false;
  d.dt = dt;
  d.body = "group a1 id 1\ngroup a2 id 2\n";
  return d;
}
// gears at relative rate ω_rel = 2w (sign s = ±1: the left atom spins +s w about y, the right
// one −s w) for `steps`; x_left, x_right: the centres, left_id: the id of the left atom
std::string gears(double w, int s, long steps, double x_left = NAN, double x_right = NAN, int left_id = 1) {
  const Pair q = pair_point();
  if (std::isnan(x_left)) x_left = -q.a, x_right = q.a;
  const double P = 2 * kPi / w;
  const std::string axl = s > 0 ? "0 1 0" : "0 -1 0", axr = s > 0 ? "0 -1 0" : "0 1 0";
  const std::string gl = left_id == 1 ? "a1" : "a2", gr = left_id == 1 ? "a2" : "a1";
  return "fix sl " + gl + " move rotate " + fmt(x_left, 12) + " 0 0 " + axl + " " + fmt(P, 12) + "\n" + "fix sr " + gr +
         " move rotate " + fmt(x_right, 12) + " 0 0 " + axr + " " + fmt(P, 12) + "\nrun " + std::to_string(steps) +
         "\nunfix sl\nunfix sr\n";
}
// rigid rotation of the pair about the axis `axis` through the origin by `angle` in `steps`
std::string rigid(const std::string& axis, double angle, long steps, double dt) {
  const double P = 2 * kPi * steps * dt / angle;
  return "fix rr all move rotate 0 0 0 " + axis + " " + fmt(P, 12) + "\nrun " + std::to_string(steps) + "\nunfix rr\n";
}

LoopForm counterpart_form(const EngineLaw& l, const EngineParams& p) {
  EngineRolling e;
  e.mu_r = p.mu_r;
  e.k_r = l.keyword == "rolling sds" ? p.k_roll : p.k_t;
  e.k_n = p.k_n;
  e.keyword = l.keyword;
  e.eta_r = p.eta_r;
  e.c = p.c;
  const RollingLaw law = RollingLaws::make(l.counterpart, RollingLaws::params_for_engine(l.counterpart, e));
  const Pair q = pair_point();
  PairPoint pp;
  pp.R_i = pp.R_j = ref().R;
  pp.delta = q.delta;
  pp.F_n = pp.F_el = pp.F_lim = q.F_n;
  pp.k_n = ref().k_n;
  return std::visit([&](const auto& m) { return m.loop_form(pp, motion_gears(pp)); }, law);
}

void hysteresis(const EngineLaw& l, const std::string& work, const CurveWriter& cw, std::vector<VerdictRecord>& out) {
  const EngineParams p = engine_params(l, false, 1.0);
  Rec rec{&l, &p, "hysteresis", &out};
  const LoopForm f = counterpart_form(l, p);
  // amplitude basis as the battery's hysteresis_ss: the law's θ_y, or θ_y0 of the matched springs (pair_law_form)
  double theta_y = f.theta_y;
  if (!std::isfinite(theta_y)) {
    const auto cases = build_cases({l.counterpart});
    PairPoint pp;
    pp.R_i = pp.R_j = ref().R;
    pp.delta = pair_point().delta;
    pp.F_n = pp.F_el = pp.F_lim = pair_point().F_n;
    pp.k_n = ref().k_n;
    theta_y = cases.empty() ? NAN : pair_law_form(cases[0], pp, motion_gears(pp)).theta_y0;
    if (!std::isfinite(theta_y)) theta_y = ref().theta_ref();
  }
  const double theta_a = 5 * theta_y, dt = dt_ref();
  const long Nq = 400;  // steps per quarter cycle: Δθ = θ_a/400
  const double w_rel = theta_a / (Nq * dt), w = 0.5 * w_rel;
  Deck d = pair_deck("hysteresis_" + l.engine + "_" + model_of(l), dt);
  d.body += gears(w, +1, Nq);
  for (int c = 0; c < 2; ++c) d.body += gears(w, -1, 2 * Nq) + gears(w, +1, 2 * Nq);
  const std::vector<Frame> fr = engines::run_deck(l, p, d, work);
  // work done on the contact by the imposed spins, per step: −(q_1·ω_1 + q_2·ω_2) Δt; θ_rel = Σ ω_rel Δt
  double W2 = 0, theta = 0, M_peak = 0;
  std::vector<std::vector<double>> rows;
  const double M_lim = p.mu_r * 0.5 * ref().R * pair_point().F_n;  // engine's μ_r R* |F_n| with R* of the radii
  for (const Frame& fm : fr) {
    if (fm.step == 0) continue;
    const auto &a1 = fm.atoms[0], &a2 = fm.atoms[1];
    const double P = a1[Col::TY] * a1[Col::WY] + a2[Col::TY] * a2[Col::WY];
    theta += (a1[Col::WY] - a2[Col::WY]) * dt;
    if (fm.step > 5 * Nq && fm.step <= 9 * Nq) W2 += -P * dt;
    M_peak = std::max(M_peak, std::abs(a1[Col::TY]));
    // the torque conjugate to θ_rel, (q_1·ω_1 + q_2·ω_2)/(ω_1 − ω_2) (as the battery's hysteresis_ss curves)
    if (fm.step > 5 * Nq && fm.step <= 9 * Nq && fm.step % 4 == 0) rows.push_back({theta, P / (a1[Col::WY] - a2[Col::WY])});
  }
  if (cw.enabled()) cw.write("engine_loop_" + l.engine + "_" + model_of(l) + ".csv", "theta_rel_rad,torque_conjugate_Nm", rows);
  const double W_ref = f.loop_work(theta_a, w_rel);
  const double e = std::abs(W2 - W_ref) / std::abs(W_ref);
  rec.add("loop area, cycle 2 (gears, triangle ±5 θ_y)", W2, W_ref, e, "J", pass_fail(e <= 1e-2),
          "closed form of the counterpart's loop_form: " + f.form + " = " + fmt(W_ref, 5) +
              " J; tol 1 % (corners Δθ = θ_a/400 and R* of the radii vs the lever arms: 0.05 %); peak |M|/(μ_r R* F_n) = " +
              fmt(M_peak / M_lim, 5),
          true);
  rec.add("peak |torque| / (μ_r R* |F_n|)", M_peak / M_lim, 1.0, std::abs(M_peak / M_lim - 1), "-",
          pass_fail(M_peak <= M_lim * (1 + 1e-6)), "the limit must never be exceeded (tol 1e-6)");
}

// LIGGGHTS epsd/epsd3 with the dashpot on: while the spring builds up, is spring + dashpot capped?
void viscous_cap(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  EngineParams p = engine_params(l, true, 1.0);
  Rec rec{&l, &p, "viscous_cap", &out};
  if (model_of(l) == "cdt" || model_of(l) == "epsd2") {
    rec.add("not applicable", NAN, NAN, NAN, "", "info", "the engine law has no rolling dashpot", true);
    return;
  }
  const LoopForm f = counterpart_form(l, engine_params(l, false, 1.0));
  const double theta_a = 5 * f.theta_y, dt = dt_ref();
  const long Nq = 400;
  const double w_rel = theta_a / (Nq * dt);
  Deck d = pair_deck("viscous_cap_" + l.engine + "_" + model_of(l), dt);
  d.body += gears(0.5 * w_rel, +1, Nq) + gears(0.5 * w_rel, -1, 2 * Nq);
  const std::vector<Frame> fr = engines::run_deck(l, p, d, work);
  const double M_lim = p.mu_r * 0.5 * ref().R * pair_point().F_n;
  double peak = 0;
  for (const Frame& fm : fr) peak = std::max(peak, std::abs(fm.atoms[0][Col::TY]));
  rec.add("defect check: peak |spring + dashpot| / (μ_r R* |F_n|), dashpot on (" +
              (l.keyword == "rolling sds" ? "gamma_roll = " + fmt(p.gamma_roll) + " kg/s" : "η_r = " + fmt(p.eta_r)) + ")",
          peak / M_lim,
          1.0, peak / M_lim - 1, "-", pass_fail(peak <= M_lim * (1 + 1e-6)),
          "suspected defect 'epsd's viscous part is not capped while the spring builds up': confirmed when > 1. Gears at "
          "ω_rel = " + fmt(w_rel, 4) + " rad/s; dashpot alone at that rate = " +
              fmt((l.keyword == "rolling sds" ? p.gamma_roll * 0.25 * ref().R * ref().R * w_rel
                                              : p.eta_r * 2 * std::sqrt(0.7 * ref().mass() * ref().R * ref().R * f.k_i) * w_rel) /
                      M_lim,
                  4) +
              " × the limit (LIGGGHTS I_r = 1.4 m_i R_i² m_j R_j²/(m_i R_i² + m_j R_j²); LAMMPS sds: γ_roll R* ω_rel)",
          true);
}

// ---- sphere–wall against sphere–huge-sphere (R, m → ∞) ---------------------------------------
// The ball rolling at v0 = 0.5 m/s on the wall and on a fixed sphere of radius 1e5 R (same law,
// same parameters): its static overlap and its deceleration over [0.05, 0.35] s must agree (the
// wall is the pair law's limit). Closed form of the deceleration (5/7) μ_r g; the huge sphere's
// curvature adds g s/R_big ≤ 2e-4 relative. For LAMMPS also with `hertz/material` (E = 1e7 Pa,
// ν = 0.3): the pair's E* = E/(2(1 − ν²)) for two equal materials (LAMMPS issue 4141: the wall's).
struct WallRun {
  double overlap = NAN, decel = NAN;
};
WallRun wall_or_sphere(const EngineLaw& l, const EngineParams& p, const std::string& work, bool sphere, const std::string& tag) {
  const Reference& r = ref();
  const double Rb = 1e5 * r.R, v0 = 0.5, dt = dt_ref();
  Deck d;
  d.name = "wall_vs_sphere_" + tag + (sphere ? "_sphere_" : "_wall_") + l.engine + "_" + model_of(l);
  Atom a;
  a.d = 2 * r.R;
  a.rho = r.rho;
  a.z = r.R - r.delta0();
  a.vx = v0;
  a.wy = v0 / r.R;
  d.atoms = {a};
  d.gravity = r.g;
  d.dt = dt;
  if (sphere) {
    Atom b;
    b.id = 2;
    b.d = 2 * Rb;
    b.z = -Rb;
    d.atoms.push_back(b);
    d.periodic = false;
    d.integrate_ids = "1";
    d.box[0] = d.box[2] = -1;
    d.box[1] = d.box[3] = 1;
    d.box[4] = -Rb - 1;
    d.box[5] = 1;
  } else {
    d.wall = true;
    d.box[0] = d.box[2] = d.box[4] = -1;
    d.box[1] = d.box[3] = d.box[5] = 1;
  }
  d.body = "run " + std::to_string(std::lround(0.4 / dt)) + "\n";
  const std::vector<Frame> fr = engines::run_deck(l, p, d, work, 10);
  WallRun w;
  double ov = 0, v1 = NAN, v2 = NAN;
  long n = 0;
  for (const Frame& fm : fr) {
    const double t = static_cast<double>(fm.step) * dt;
    const auto& b = fm.atoms[0];
    if (t >= 0.05 && std::isnan(v1)) v1 = b[Col::VX];
    if (t >= 0.35 && std::isnan(v2)) v2 = b[Col::VX];
    if (t < 0.05 || t > 0.35) continue;
    ov += sphere ? r.R + Rb - std::hypot(b[Col::X], b[Col::Y], b[Col::Z] + Rb) : r.R - b[Col::Z];
    ++n;
  }
  w.overlap = ov / std::max(n, 1L);
  w.decel = (v1 - v2) / 0.3;
  return w;
}

void wall_vs_sphere(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const Reference& r = ref();
  const EngineParams p = engine_params(l, true, ref().e);
  Rec rec{&l, &p, "wall_vs_sphere", &out};
  const WallRun w = wall_or_sphere(l, p, work, false, "linear"), s = wall_or_sphere(l, p, work, true, "linear");
  const double a_ref = 5.0 / 7.0 * r.mu_r * r.g;
  const double eo = std::abs(w.overlap / s.overlap - 1), ed = std::abs(w.decel / s.decel - 1);
  rec.add("wall / huge sphere (R_big = 1e5 R): deceleration ratio − 1, linear spring", w.decel / s.decel - 1, 0.0, ed, "-",
          pass_fail(ed <= 1e-2 && eo <= 1e-2),
          "rolling ball v0 = 0.5 m/s; deceleration wall " + fmt(w.decel, 5) + ", sphere " + fmt(s.decel, 5) +
              " m/s² (closed form (5/7) μ_r g = " + fmt(a_ref, 5) + "); static overlap wall " + fmt(w.overlap, 5) +
              " m, sphere " + fmt(s.overlap, 5) + " m (ratio − 1 = " + fmt(w.overlap / s.overlap - 1, 3) + "); tol 1 %",
          true);
  if (l.engine != "lammps") return;
  EngineParams ph = p;
  const double E = 1e7, nu = 0.3;
  ph.lammps_normal = "hertz/material " + fmt(E, 12) + " " + fmt(p.gamma_n, 12) + " " + fmt(nu, 12);
  const WallRun wh = wall_or_sphere(l, ph, work, false, "hertz"), sh = wall_or_sphere(l, ph, work, true, "hertz");
  // Hertz: F = (4/3) E* sqrt(R_eff) δ^{3/2} ⇒ δ = (3 F/(4 E* sqrt R_eff))^{2/3}; pair of equal materials E* = E/(2(1 − ν²))
  const double Fg = r.mass() * r.g, Es = E / (2 * (1 - nu * nu));
  const double d_pair = std::pow(3 * Fg / (4 * Es * std::sqrt(r.R)), 2.0 / 3.0);
  const double ratio = wh.overlap / sh.overlap;
  rec.add("wall / huge sphere static overlap, hertz/material (defect check, LAMMPS issue 4141)", ratio, 1.0,
          std::abs(ratio - 1), "-", pass_fail(std::abs(ratio - 1) <= 1e-2),
          "overlap wall " + fmt(wh.overlap, 5) + " m, sphere " + fmt(sh.overlap, 5) + " m; Hertz closed form for the pair's E* = E/(2(1−ν²)): " +
              fmt(d_pair, 5) + " m (a wall with E* = E/(1−ν²) gives the ratio 2^{-2/3} = 0.63); E = 1e7 Pa, ν = 0.3; tol 1 %");
}

// ---- normal-load cycling with a loaded rolling spring (docs/battery.md §A5) --------------------
// Gears load the spring to θ_y/2; the spins are stopped (a rotation about the own centre with a
// period of 1e12 s); atom 2 then wiggles along n with an amplitude of 0.9 δ0 for two periods (F_n
// down to 0.1 F_n0: the limit falls below the stored torque); then gears unload by the same
// rotation. Passive: the work done on the rolling channel W = −Σ(q_1·ω_1 + q_2·ω_2)Δt is at least the
// energy left in the spring, |q_end|²/(2 k), with k the measured loading slope.
void normal_cycling(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const EngineParams p = engine_params(l, false, 1.0);
  Rec rec{&l, &p, "normal_cycling", &out};
  const LoopForm f = counterpart_form(l, p);
  const double theta_y = std::isfinite(f.theta_y) ? f.theta_y : ref().theta_ref();
  const double dt = dt_ref();
  const long Nq = 200, Nw = 1000;
  const double w_rel = 0.5 * theta_y / (Nq * dt);
  const Pair q = pair_point();
  Deck d = pair_deck("normal_cycling_" + l.engine + "_" + model_of(l), dt);
  const std::string stop = "fix z1 a1 move rotate " + fmt(-q.a, 12) + " 0 0 0 1 0 1e12\nfix z2 a2 move rotate " + fmt(q.a, 12) +
                           " 0 0 0 1 0 1e12\nrun 1\nunfix z1\nunfix z2\n";
  d.body += gears(0.5 * w_rel, +1, Nq) + stop + "fix wig a2 move wiggle " + fmt(0.9 * q.delta, 12) + " 0 0 " +
            fmt(0.5 * Nw * dt, 12) + "\nrun " + std::to_string(Nw) + "\nunfix wig\n" + gears(0.5 * w_rel, -1, Nq);
  const std::vector<Frame> fr = engines::run_deck(l, p, d, work);
  double W = 0, theta = 0, M_load = 0, Fmin_ratio = 1;
  for (const Frame& fm : fr) {
    if (fm.step == 0) continue;
    const auto &a1 = fm.atoms[0], &a2 = fm.atoms[1];
    W += -(a1[Col::TY] * a1[Col::WY] + a2[Col::TY] * a2[Col::WY]) * dt;
    theta += (a1[Col::WY] - a2[Col::WY]) * dt;
    if (fm.step == Nq) M_load = 0.5 * std::abs(a1[Col::TY] - a2[Col::TY]);
    const double gap = 2 * ref().R - (a2[Col::X] - a1[Col::X]);
    Fmin_ratio = std::min(Fmin_ratio, gap / q.delta);
  }
  const double theta_load = 0.5 * theta_y;
  const double k = M_load / theta_load;
  const Frame& last = fr.back();
  const double M_end = 0.5 * std::abs(last.atoms[0][Col::TY] - last.atoms[1][Col::TY]);
  // a law without a spring (cdt) stores nothing: the energy left is 0, the scale M θ_load
  const bool spring = f.response == Response::elastic_plastic;
  const double E_end = spring && k > 0 ? M_end * M_end / (2 * k) : 0.0;
  const double E_load = spring ? 0.5 * M_load * theta_load : M_load * theta_load;
  const double created = (E_end - W) / std::max(E_load, 1e-300);
  rec.add("energy created over the cycle (E_end − W)/E_load", created, 0.0, created, "-", pass_fail(created <= 1e-6),
          "W = " + fmt(W, 4) + " J on the rolling channel, spring energy left " + fmt(E_end, 4) + " J (|q_end| = " +
              fmt(M_end, 4) + " N·m, " + (spring ? "k = " + fmt(k, 4) + " N·m/rad measured" : std::string("no spring")) +
              "), load scale " + fmt(E_load, 4) +
              " J; F_n down to " + fmt(Fmin_ratio, 3) + " F_n0 by the wiggle; ≤ 1e-6: no energy created",
          true);
}

// ---- objectivity: pre-load to θ_y/2, then turn the pair rigidly by 90° about a tangent or n ------
void objectivity(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const EngineParams p = engine_params(l, false, 1.0);
  Rec rec{&l, &p, "objectivity", &out};
  if (model_of(l) == "cdt") {
    rec.add("not applicable", NAN, NAN, NAN, "", "info",
            "cdt stores nothing: a rigidly turning pair has ω_rel = 0 and no torque (checked by the battery's own run)", true);
    return;
  }
  const LoopForm f = counterpart_form(l, p);
  const double dt = dt_ref();
  const long Nq = 200, Nr = 2000;
  const double w_rel = 0.5 * f.theta_y / (Nq * dt);
  double worst = 0;
  std::string note;
  // n = x, the pre-loaded rolling torque along y: turns about z (a tangent ⊥ q0), y (the tangent
  // along q0) and x (= n)
  for (int axis : {2, 1, 0}) {
    const char* ax = axis == 2 ? "0 0 1" : axis == 1 ? "0 1 0" : "1 0 0";
    Deck d = pair_deck(std::string("objectivity_") + "xyz"[axis] + "_" + l.engine + "_" + model_of(l), dt);
    d.body += gears(0.5 * w_rel, +1, Nq) + rigid(ax, 0.5 * kPi, Nr, dt);
    const std::vector<Frame> fr = engines::run_deck(l, p, d, work);
    // the rolling part of the torques: antisymmetric for equal radii, q_roll = (q_1 − q_2)/2 (a
    // tangential force gives both atoms the same torque, n × F_t R: it is removed so)
    auto roll = [](const Frame& fm) {
      std::vector<double> q(engines::NCOL, 0.0);
      for (int c : {Col::TX, Col::TY, Col::TZ}) q[c] = 0.5 * (fm.atoms[0][c] - fm.atoms[1][c]);
      return q;
    };
    const auto q0 = roll(at(fr, Nq));  // end of the loading
    const auto q1 = roll(fr.back());
    const double M0 = std::hypot(q0[Col::TX], q0[Col::TY], q0[Col::TZ]);
    // q0 turned with the pair by +90°: about z (x, y, z) → (−y, x, z), about y (x, y, z) → (z, y, −x),
    // about x (x, y, z) → (x, −z, y); the new normal (from x): y, −z, x
    const double qx = q0[Col::TX], qy = q0[Col::TY], qz = q0[Col::TZ];
    const double ex = axis == 2 ? -qy : axis == 1 ? qz : qx;
    const double ey = axis == 2 ? qx : axis == 1 ? qy : -qz;
    const double ez = axis == 2 ? qz : axis == 1 ? -qx : qy;
    const double dev = std::hypot(q1[Col::TX] - ex, q1[Col::TY] - ey, q1[Col::TZ] - ez) / M0;
    const double n_comp = std::abs(axis == 2 ? q1[Col::TY] : axis == 1 ? q1[Col::TZ] : q1[Col::TX]) / M0;
    const double mag = std::hypot(q1[Col::TX], q1[Col::TY], q1[Col::TZ]) / M0 - 1;
    worst = std::max(worst, dev);
    const std::string which = axis == 0 ? "about n" : axis == 1 ? "about the tangent along q0" : "about the tangent ⊥ q0";
    rec.add("pre-loaded torque after a rigid 90° turn " + which + ": |q − R q0|/|q0|", dev, 0.0, dev, "-",
            pass_fail(dev <= 1e-2),
            "rolling part (q_1 − q_2)/2; objective: it turns with the pair (0); a torque fixed in space: sqrt 2. Normal component |q·n|/|q0| = " +
                fmt(n_comp, 4) + ", magnitude change " + fmt(mag, 3) + "; pre-load θ_y/2, turn in " + std::to_string(Nr) +
                " steps; tol 1e-2 (first order in the turn per step)");
    note += which + " " + fmt(dev, 3) + "; normal component " + fmt(n_comp, 3) + "; ";
  }
  rec.add("worst |q − R q0|/|q0| of the three rigid turns", worst, 0.0, worst, "-", pass_fail(worst <= 1e-2), note, true);
}

// ---- processor boundary and i↔j swap ---------------------------------------------------------
// The pair, loaded to θ_y/2 by gears, then carried rigidly (a turn about an axis 1000 m away:
// ω_rel = 0, a drift of 0.5 m/s along x) across x = 0; with `mpirun -np 2` (processors 2 1 1)
// the two atoms are owned by different ranks while they straddle it. The torques on 1 and 2
// must stay equal and opposite and constant (equal radii, frozen spring).
void swap(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const EngineParams p = engine_params(l, false, 1.0);
  Rec rec{&l, &p, "swap", &out};
  if (model_of(l) == "cdt") {
    rec.add("not applicable", NAN, NAN, NAN, "", "info", "cdt has no contact history to transfer", true);
    return;
  }
  const LoopForm f = counterpart_form(l, p);
  const double dt = dt_ref();
  const long Nq = 200;
  const double w_rel = 0.5 * f.theta_y / (Nq * dt);
  const double L = 1000, v = 0.5, travel = 0.08;
  const long Nm = std::lround(travel / v / dt);
  const bool have_mpi = !engine_binary("mpirun").empty();
  double worst = 0;
  std::string note;
  for (int ranks : {1, 2}) {
    if (ranks == 2 && !have_mpi) {
      note += "mpirun not found: processor boundary not run; ";
      continue;
    }
    for (int swapped = 0; swapped < 2; ++swapped) {
      if (ranks == 2 && swapped) continue;
      Deck d = pair_deck("swap_np" + std::to_string(ranks) + (swapped ? "_ij" : "") + "_" + l.engine + "_" + model_of(l), dt);
      d.mpi_ranks = ranks;
      for (Atom& a : d.atoms) a.x -= 0.04;
      if (swapped) std::swap(d.atoms[0].id, d.atoms[1].id), std::swap(d.atoms[0], d.atoms[1]);  // id 1 on the right
      const Pair q = pair_point();
      d.body += gears(0.5 * w_rel, +1, Nq, -0.04 - q.a, -0.04 + q.a, swapped ? 2 : 1);
      d.body += "fix carry all move rotate 0 " + fmt(L, 12) + " 0 0 0 1 " + fmt(2 * kPi * L / v, 12) + "\nrun " +
                std::to_string(Nm) + "\nunfix carry\n";
      const std::vector<Frame> fr = engines::run_deck(l, p, d, work);
      const int left = swapped ? 1 : 0, right = 1 - left;  // index of the atom that starts on the left
      const double q0 = at(fr, Nq).atoms[left][Col::TY];
      double dev = 0, flip = 0, ratio_min = INFINITY;
      long flipped = 0;
      for (const Frame& fm : fr) {
        if (fm.step < Nq) continue;
        const double a = fm.atoms[left][Col::TY], b = fm.atoms[right][Col::TY];
        dev = std::max({dev, std::abs(a + b) / std::abs(q0), std::abs(a - q0) / std::abs(q0)});
        ratio_min = std::min(ratio_min, b / -q0);
        if (b / -q0 < 0) ++flipped;
      }
      flip = fr.back().atoms[right][Col::TY] / -q0;
      worst = std::max(worst, dev);
      const std::string which = ranks == 2 ? "mpirun -np 2, across the processor boundary"
                                           : (swapped ? "one rank, atom order swapped" : "one rank");
      rec.add("frozen torque while carried, " + which + ": max |q_L + q_R|, |q_L − q_L0| over |q_L0|", dev, 0.0, dev, "-",
              pass_fail(dev <= 1e-6),
              "the left atom's torque q_L must stay q_L0 = " + fmt(q0, 4) + " N·m and the right one's −q_L0; at the end q_R/(−q_L0) = " +
                  fmt(flip, 4) + ", smallest q_R/(−q_L0) " + fmt(ratio_min, 4) + ", steps with q_R of the wrong sign: " +
                  std::to_string(flipped) + " of " + std::to_string(Nm) +
                  " (−1: the right atom's torque flipped sign: its history taken with a sign); tol 1e-6");
      note += which + ": " + fmt(dev, 3) + ", smallest q_R/(−q_L0) " + fmt(ratio_min, 3) + " (" + std::to_string(flipped) +
              " steps flipped); ";
    }
  }
  rec.add("worst deviation of the frozen torques (one rank, swapped order, two ranks)", worst, 0.0, worst, "-",
          pass_fail(worst <= 1e-6), note, true);
}

}  // namespace

const std::vector<std::string>& engine_protocol_names() {
  static const std::vector<std::string> p{"ball_stop",   "chatter",        "ball_slide_roll", "incline_hold", "hysteresis",
                                          "viscous_cap", "normal_cycling", "objectivity",     "swap",         "wall_vs_sphere"};
  return p;
}

std::vector<EngineLaw> engine_laws(const std::string& engine) {
  std::vector<EngineLaw> out;
  for (const auto& c : RollingLaws::engine_counterparts())
    if (engine.empty() || c.engine == engine) out.push_back({c.engine, c.keyword, c.law});
  return out;
}

std::string engine_binary(const std::string& engine) {
  const std::string bin = engine == "lammps" ? "lmp" : engine == "liggghts" ? "liggghts" : engine;
  const char* path = std::getenv("PATH");
  std::string s = path ? path : "";
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find(':', i), s.size());
    const std::filesystem::path cand = std::filesystem::path(s.substr(i, j - i)) / bin;
    std::error_code ec;
    if (j > i && std::filesystem::is_regular_file(cand, ec) && access(cand.c_str(), X_OK) == 0) return cand.string();
    i = j + 1;
  }
  return "";
}

std::vector<VerdictRecord> run_engine_battery(const EngineOptions& o) {
  if (o.engine != "lammps" && o.engine != "liggghts")
    throw std::invalid_argument("--engine '" + o.engine + "' is not known; allowed: lammps, liggghts");
  for (const auto& p : o.protocols)
    if (std::find(engine_protocol_names().begin(), engine_protocol_names().end(), p) == engine_protocol_names().end()) {
      std::string all;
      for (const auto& q : engine_protocol_names()) all += (all.empty() ? "" : ", ") + q;
      throw std::invalid_argument("--protocol '" + p + "' is not an engine protocol; allowed with --engine: " + all);
    }
  if (engine_binary(o.engine).empty())
    throw std::runtime_error("--engine " + o.engine + ": the binary '" + (o.engine == "lammps" ? "lmp" : "liggghts") +
                             "' is not on PATH (Debian package '" + o.engine + "'; ./run.sh installs it)");
  std::vector<EngineLaw> laws;
  for (const EngineLaw& l : engine_laws(o.engine))
    if (o.laws.empty() || std::find(o.laws.begin(), o.laws.end(), l.keyword) != o.laws.end() ||
        std::find(o.laws.begin(), o.laws.end(), model_of(l)) != o.laws.end())
      laws.push_back(l);
  for (const auto& name : o.laws) {
    bool known = false;
    std::string all;
    for (const EngineLaw& l : engine_laws(o.engine)) {
      known = known || name == l.keyword || name == model_of(l);
      all += (all.empty() ? "" : ", ") + model_of(l);
    }
    if (!known) throw std::invalid_argument("--law '" + name + "' is not a " + o.engine + " law; allowed with --engine " + o.engine + ": " + all);
  }
  const CurveWriter cw(o.curve_dir);
  std::vector<VerdictRecord> out;
  for (const EngineLaw& l : laws) {
    for (const auto& proto : engine_protocol_names()) {
      auto wanted = [&](const char* q) {
        return o.protocols.empty() || std::find(o.protocols.begin(), o.protocols.end(), q) != o.protocols.end();
      };
      if (proto == "chatter") continue;  // measured on ball_stop's runs
      if (!wanted(proto.c_str()) && !(proto == "ball_stop" && wanted("chatter"))) continue;
      try {
        if (proto == "ball_stop") ball_stop(l, o.work_dir, cw, out);
        else if (proto == "ball_slide_roll") ball_slide_roll(l, o.work_dir, cw, out);
        else if (proto == "incline_hold") incline_hold(l, o.work_dir, out);
        else if (proto == "hysteresis") hysteresis(l, o.work_dir, cw, out);
        else if (proto == "viscous_cap") viscous_cap(l, o.work_dir, out);
        else if (proto == "normal_cycling") normal_cycling(l, o.work_dir, out);
        else if (proto == "wall_vs_sphere") wall_vs_sphere(l, o.work_dir, out);
        else if (proto == "objectivity") objectivity(l, o.work_dir, out);
        else if (proto == "swap") swap(l, o.work_dir, out);
      } catch (const std::exception& e) {
        const EngineParams none;
        Rec rec{&l, &none, proto, &out};
        rec.add("engine run failed", NAN, NAN, NAN, "", "fail", e.what(), true);
      }
    }
  }
  return out;
}

}  // namespace rollbench::verification
