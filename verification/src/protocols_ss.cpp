// rollbench — sphere–sphere variants of the battery's wall protocols (docs/battery.md §A4, A5,
// B incline and chatter, C), for equal radii and radii 1:3.
//
// Why: on a wall R* = a_i, a_j ω_j = 0, and M1, M2, M3 and Ai et al.'s constant directional
// torque are one law, as are the contact-point spring and M5; a wall cannot see what these laws do
// differently. On a pair of spheres (docs/laws.md §1, §3, §4):
//   - M1 brakes each body's own spin with its own radius (μ_r R_i |F_n| on i, μ_r R_j |F_n| on j);
//   - M2, M3 take a friction length μ'_r that does not scale with R*;
//   - the contact-point spring (docs/laws.md §4.6) is driven by v_r^CP = (a_i ω_i − a_j ω_j) × n, which is 2 v_r^L for
//     equal radii and depends on how the relative rotation is split for unequal ones;
//   - M4 (Kuhn–Bagi) differs from M5 (Luding) when a contact of unequal radii slides.
// Protocols (every one for equal spheres R, R and for 1:3, R and 3R, i the smaller):
//   hysteresis_ss    imposed triangle cycle of the relative rotation θ_rel between ±θ_a at a
//                    fixed overlap, split "gears" (centres fixed, no sliding) and "i spins" (j
//                    held, the contact slides): work per cycle against the law's closed form
//                    for that motion (pair_law_form, law_table.cpp).
//   energy_ss        the rolling channel's ledger per cycle (work of both torques = Δ stored +
//                    dissipated) for "gears", "i spins" and "i slides round j" (i orbits j
//                    without spinning: pure sliding), extrapolated to Δθ → 0; passivity of the
//                    closed cycle; normal-load cycling on the pair.
//   incline_hold_ss  i resting on a fixed sphere j with its contact normal at ψ0 to the vertical,
//                    gravity ramped in smoothly: the largest contact angle held against the
//                    closed form tan ψ_h = M_i,max/(a_i N), and the static state below it.
//   chatter_ss       i launched rolling from the apex of a fixed j, with the speed that stops
//                    the reference constant torque at half its hold angle: stop angle, residual
//                    spin, rolling-torque sign changes after the stop.
//   free_pair_ss     a free pair pressed together by a follower load, i spinning, no gravity:
//                    the relative rolling must stop and the pair turn on rigidly with its
//                    angular momentum (L conserved, Ω = L/I_pair).
// Units: SI.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "internal.hpp"
#include "rollbench/singlecontact/two_spheres.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::verification {
namespace {

using namespace singlecontact;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct PairGeom {
  std::string label;  // "equal", "1:3"
  double R_i = 0, R_j = 0;
};
std::vector<PairGeom> geometries() { return {{"equal", ref().R, ref().R}, {"1:3", ref().R, 3 * ref().R}}; }

// The pair at overlap δ with the reference linear normal law (no dashpot): F = k_n δ.
PairPoint point_at(const PairGeom& g, double delta) {
  PairPoint p;
  p.R_i = g.R_i;
  p.R_j = g.R_j;
  p.delta = delta;
  p.k_n = ref().k_n;
  p.F_n = p.F_el = p.F_lim = ref().k_n * delta;
  return p;
}

std::string law_tag(const LawCase& lc, const PairGeom& g) {
  std::string t = g.label == "equal" ? "equal" : "1to3";
  return lc.name + "_" + t;
}

// θ(t)/θ_a of a triangle wave: 0 → 1 in the first quarter period, then ±1 every two quarters.
double triangle(double u) {
  if (u <= 1.0) return u;
  const double v = std::fmod(u - 1.0, 4.0);
  return v <= 2.0 ? 1.0 - v : -3.0 + v;
}

// ---------------------------------------------------------------------------------------------
// Imposed motions of a pair (j at the origin, n = e_x at rest, every spin along e_z).
enum class Move { gears, i_spins, i_slides_round_j };
const char* move_name(Move m) {
  return m == Move::gears ? "gears" : m == Move::i_spins ? "i spins" : "i slides round j";
}

struct MoveRun {
  std::vector<double> theta;          // driving coordinate: θ_rel (rad), or i's orbit angle (sliding)
  std::vector<double> qi, qj;         // rolling-law torques along e_z, N·m
  std::vector<double> wi, wj;         // spins along e_z over the step ending at k, rad/s
  std::vector<double> stored, power;  // rolling channel: stored energy (J), dissipated power (W)
  double dt = 0;
  // work done on the law over steps (k0, k1]: −Σ [½(q_i,k−1 + q_i,k) ω_i,k + ½(q_j,k−1 + q_j,k) ω_j,k] Δt
  double work(long k0, long k1) const {
    double W = 0;
    for (long k = k0 + 1; k <= k1; ++k) W -= step_work(k);
    return W;
  }
  double throughput(long k0, long k1) const {
    double W = 0;
    for (long k = k0 + 1; k <= k1; ++k) W += std::abs(step_work(k));
    return W;
  }
  double dissipated(long k0, long k1) const {
    double D = 0;
    for (long k = k0 + 1; k <= k1; ++k) D += power[k] * dt;
    return D;
  }
  double step_work(long k) const {
    return (0.5 * (qi[k - 1] + qi[k]) * wi[k] + 0.5 * (qj[k - 1] + qj[k]) * wj[k]) * dt;
  }
};

// ω over a step is the secant (θ_k − θ_{k−1})/Δt, so the laws integrate exactly θ(t_k).
template <class Model>
MoveRun run_move(const Model& model, const LawCase& lc, const PairGeom& g, Move mv,
                 const std::function<double(double)>& theta, const std::function<double(double)>& delta, double T,
                 long N) {
  const Reference& r = ref();
  const Vec3 ez{0, 0, 1};
  auto dl = [&](double t) { return delta ? delta(t) : r.delta0(); };
  PairDriver d(model, PairConfig{});
  Body j = make_sphere({0, 0, 0}, g.R_j, r.rho);
  Body i = make_sphere({g.R_i + g.R_j - dl(0.0), 0, 0}, g.R_i, r.rho);
  MoveRun out;
  out.dt = T / N;
  auto push = [&](const PairSample& s, double th) {
    out.theta.push_back(th);
    out.qi.push_back(law_torque_i(lc, s).z);
    out.qj.push_back(law_torque_j(lc, s).z);
    out.wi.push_back(i.w.z);
    out.wj.push_back(j.w.z);
    out.stored.push_back(s.roll_stored);
    out.power.push_back(s.roll_power);
  };
  push(d.step(i, j, 0.0, out.dt), theta(0.0));
  double th_prev = theta(0.0), dist_prev = g.R_i + g.R_j - dl(0.0);
  for (long k = 1; k <= N; ++k) {
    const double t = k * out.dt;
    const double th = theta(t), de = dl(t);
    const double w = (th - th_prev) / out.dt;
    const double dist = g.R_i + g.R_j - de;
    const double ddist = (dist - dist_prev) / out.dt;
    const double ai = g.R_i - 0.5 * de, aj = g.R_j - 0.5 * de;
    switch (mv) {
      case Move::gears:
        // a_i ω_i + a_j ω_j = 0 and ω_i − ω_j = w
        i.w = (aj / (ai + aj)) * w * ez;
        j.w = (-ai / (ai + aj)) * w * ez;
        i.x = {dist, 0, 0};
        i.v = {ddist, 0, 0};
        break;
      case Move::i_spins:
        i.w = w * ez;
        j.w = {};
        i.x = {dist, 0, 0};
        i.v = {ddist, 0, 0};
        break;
      case Move::i_slides_round_j: {
        // θ is i's orbit angle: x_i = |x_i − x_j| (cos θ, sin θ, 0), no spin
        const Vec3 n{std::cos(th), std::sin(th), 0};
        i.w = {};
        j.w = {};
        i.x = dist * n;
        i.v = dist * w * cross(ez, n) + ddist * n;
        break;
      }
    }
    push(d.step(i, j, t, out.dt), th);
    th_prev = th;
    dist_prev = dist;
  }
  return out;
}

double pair_theta_a(const PairLawForm& f) { return 5.0 * f.theta_y0; }

// ---------------------------------------------------------------------------------------------
// (a) cyclic rolling hysteresis on a pair.
void hysteresis_ss(const LawCase& lc, const CurveWriter& cw, Recorder& rec) {
  const double Tq = 10.0;  // quasi-static quarter period, s
  const long Nq = 2000;
  const int cycles = 3;
  bool first = true;
  for (const PairGeom& g : geometries()) {
    const PairPoint p = point_at(g, ref().delta0());
    for (Move mv : {Move::gears, Move::i_spins}) {
      const PairMotion m = mv == Move::gears ? motion_gears(p) : motion_i_spins(p);
      const PairLawForm f = pair_law_form(lc, p, m);
      const double theta_a = pair_theta_a(f);
      MoveRun run;
      visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
        run = run_move(model, lc, g, mv, [&](double t) { return theta_a * triangle(t / Tq); }, nullptr,
                       Tq * (1 + 4 * cycles), Nq * (1 + 4 * cycles));
      });
      // cycle 2 spans steps 5 N_q .. 9 N_q (θ = θ_a → −θ_a → θ_a)
      const long k0 = 5 * Nq, k1 = 9 * Nq;
      const double W = run.work(k0, k1);
      const double cf = f.loop_work(theta_a, theta_a / Tq);
      // the constant-directional-torque rectangle at this pair: the common yardstick of the table
      const double rect = 4.0 * ref().mu_r * p.R_star() * p.F_n * theta_a;
      const std::string what = g.label + " spheres, " + m.name;
      const std::string yard = "W/(4 μ_r R* F_n θ_a) = " + fmt(W / rect, 4) + " (μ_r = " + fmt(ref().mu_r, 2) + ")";
      if (std::isfinite(cf)) {
        const double scale = cf != 0 ? std::abs(cf) : rect;
        const double err = std::abs(W - cf) / scale;
        // error model: the loop's corners are resolved to Δθ = θ_a/N_q: relative error ≲ 2Δθ/(θ_a − θ_y) ≈ 1e-3
        rec.add("loop work per cycle, " + what + " vs " + f.form, W, cf, err, "J", pass_fail(err <= 5e-3),
                "relative error, tol 0.5 %; θ_a = " + fmt(theta_a, 4) + " rad; " + yard +
                    "; s_i = " + fmt(m.s_i, 3) + ", s_j = " + fmt(m.s_j, 3) + ", κ_KB = " + fmt(m.kappa_kb, 3) +
                    ", κ_CP = " + fmt(m.kappa_cp, 3),
                first);
      } else {
        rec.add("loop work per cycle, " + what, W, NAN, NAN, "J", "info",
                "no closed form for this law's response; " + yard, first);
      }
      first = false;
      if (cw.enabled()) {
        std::vector<std::vector<double>> rows;
        for (long k = k0; k <= k1; k += 4) {
          // the torque conjugate to θ_rel: −(power into the law)/θ̇ = (q_i ω_i + q_j ω_j)/(ω_i − ω_j)
          const double wrel = run.wi[k] - run.wj[k];
          const double conj = wrel != 0 ? (run.qi[k] * run.wi[k] + run.qj[k] * run.wj[k]) / wrel : NAN;
          rows.push_back({run.theta[k], conj, run.qi[k], run.qj[k]});
        }
        cw.write("hysteresis_ss_" + law_tag(lc, g) + "_" + (mv == Move::gears ? "gears" : "ispins") + ".csv",
                 "theta_rel_rad,torque_conjugate_Nm,torque_i_Nm,torque_j_Nm", rows);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// (b) energy on a pair.
struct CycleLedger {
  double W = 0, dE = 0, D = 0, thr = 0;
  double defect() const { return W - dE - D; }
};
CycleLedger cycle_ledger(const MoveRun& r, long k0, long k1) {
  CycleLedger c;
  c.W = r.work(k0, k1);
  c.thr = r.throughput(k0, k1);
  c.dE = r.stored[k1] - r.stored[k0];
  c.D = r.dissipated(k0, k1);
  return c;
}

void energy_ss(const LawCase& lc, Recorder& rec) {
  const double Tq = 10.0;
  const int cycles = 3;
  double worst_d0 = 0, worst_pass = INFINITY;
  std::string where_d0;
  for (const PairGeom& g : geometries()) {
    const PairPoint p = point_at(g, ref().delta0());
    for (Move mv : {Move::gears, Move::i_spins, Move::i_slides_round_j}) {
      const PairMotion m = mv == Move::gears ? motion_gears(p) : motion_i_spins(p);
      const PairLawForm f = pair_law_form(lc, p, m);
      // the sliding orbit uses the rotation's amplitude as its orbit angle: a 1:3 Kuhn–Bagi spring
      // then travels ½|a_j − a_i| θ_a ≈ 6.7 times its yield elongation
      const double theta_a = pair_theta_a(f);
      CycleLedger c[2];
      for (int h = 0; h < 2; ++h) {
        const long Nq = 1000L << h;
        MoveRun run;
        visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
          run = run_move(model, lc, g, mv, [&](double t) { return theta_a * triangle(t / Tq); }, nullptr,
                         Tq * (1 + 4 * cycles), Nq * (1 + 4 * cycles));
        });
        c[h] = cycle_ledger(run, 5 * Nq, 9 * Nq);
      }
      // the defect relative to the work the torques did on the law per cycle, or, where they did none
      // (pure sliding), to what the law reports as dissipated and stored
      const double floor = 1e-12 * ref().M_ref() * theta_a;
      auto scale = [&](const CycleLedger& x) {
        return std::abs(x.W) > floor ? std::abs(x.W) : std::max({std::abs(x.D), std::abs(x.dE), floor});
      };
      const double d1 = c[0].defect() / scale(c[0]), d2 = c[1].defect() / scale(c[1]);
      // Richardson: a first-order defect (the slider's ½k|Δu|² per step) extrapolates to 0
      const double d0 = 2.0 * d2 - d1;
      const std::string what = g.label + ", " + move_name(mv);
      rec.add("rolling-channel ledger (W - ΔE - D)/W per cycle, " + what, d2, NAN, NAN, "-", "info",
              "N_q = 2000; at N_q = 1000: " + fmt(d1, 4) + "; extrapolated to Δθ → 0: " + fmt(d0, 4) + "; W = " +
                  fmt(c[1].W, 4) + " J, D = " + fmt(c[1].D, 4) + " J, ΔE = " + fmt(c[1].dE, 3) + " J" +
                  (std::abs(c[1].W) > floor ? "" : " (no work done on the law: relative to D)"));
      if (std::abs(d0) > std::abs(worst_d0)) {
        worst_d0 = d0;
        where_d0 = what;
      }
      worst_pass = std::min(worst_pass, c[1].W / std::max(c[1].thr, floor));
    }
  }
  const double tol = 1e-3;
  rec.add("rolling-channel ledger (W - ΔE - D)/W per cycle, extrapolated to Δθ → 0, worst of the six motions", worst_d0,
          0.0, std::abs(worst_d0), "-", pass_fail(std::abs(worst_d0) <= tol),
          "W = work of both rolling torques, E and D as the law reports them; cycle 2 of 3 at N_q = 1000 and 2000 "
          "steps per quarter, Richardson 2 d(2000) − d(1000); tol 1e-3 (a first-order defect extrapolates to 0, a "
          "defect of the law does not); worst: " + (where_d0.empty() ? std::string("none") : where_d0),
          true);
  rec.add("closed-cycle work on the law/throughput, pair cycles (passivity)", worst_pass, 0.0, worst_pass, "-",
          pass_fail(worst_pass >= -1e-9), "must be ≥ 0 (a passive law); min over the six motions at N_q = 2000");

  // normal-load cycling on the pair: θ = 0.2 θ_y0 sin Ωt split as gears, δ = δ0 (1 ± ½ sin 2Ωt)
  const double T = 1.0;
  const long Nc = 4000;
  const int nc = 4;
  double worst = INFINITY;
  std::string per;
  for (const PairGeom& g : geometries()) {
    const PairPoint p = point_at(g, ref().delta0());
    const double theta1 = 0.2 * pair_law_form(lc, p, motion_gears(p)).theta_y0;
    for (double phase : {1.0, -1.0}) {
      MoveRun run;
      visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
        run = run_move(
            model, lc, g, Move::gears, [&](double t) { return theta1 * std::sin(2 * kPi * t / T); },
            [&](double t) { return ref().delta0() * (1 + 0.5 * phase * std::sin(4 * kPi * t / T)); }, T * nc, Nc * nc);
      });
      const double thr = run.throughput(Nc, Nc * nc);
      const double rel = thr > 0 ? run.work(Nc, Nc * nc) / thr : 0.0;
      worst = std::min(worst, rel);
      per += " " + g.label + (phase > 0 ? " +" : " −") + ": " + fmt(rel, 3) + ";";
    }
  }
  // error model as the wall's: trapezoidal work of a spring whose lever arm changes with δ, ≈ 1e-7
  rec.add("min closed-cycle work/throughput, normal-load cycling on the pair (gears, linear law)", worst, 0.0, worst, "-",
          pass_fail(worst >= -1e-6),
          std::string(worst >= -1e-6 ? "no energy created" : "ENERGY CREATED") +
              "; tol −1e-6; θ = 0.2 θ_y0 sin Ωt, δ = δ0(1 ± 0.5 sin 2Ωt), cycles 2-4;" + per);
}

// ---------------------------------------------------------------------------------------------
// Dynamics: i on a fixed sphere j under gravity, or a free pair.
ContactChoice dyn_contact() {
  ContactChoice c;
  c.e = ref().e;
  return c;
}
// A fixed support of radius R: a body of infinite mass and inertia that never moves (kinematics.hpp).
Body support(double R) { return Body{{0, 0, 0}, {}, {}, R, kInf, kInf}; }
double dt_for(double m_eff) { return kPi * std::sqrt(m_eff / ref().k_n) / 50.0; }

// Statistics of a window of a run of i on a support: ψ is the angle of i's contact normal to the
// vertical (x_i = |x_i| (sin ψ, cos ψ, 0)), s = −ω_i·e_z the forward spin (rolls towards +ψ).
struct Window {
  double t0 = 0, t1 = 0;
  double s_sum = 0, s2 = 0, psi_sum = 0, theta_sum = 0, psi_a = 0, psi_b = 0;
  long n = 0, na = 0, nb = 0, sign_changes = 0;
  int last_sign = 0;
  void add(double t, double psi, double theta, double spin, double torque) {
    if (t < t0 || t > t1) return;
    s_sum += spin;
    s2 += spin * spin;
    psi_sum += psi;
    theta_sum += theta;
    ++n;
    if (t < 0.5 * (t0 + t1)) {
      psi_a += psi;
      ++na;
    } else {
      psi_b += psi;
      ++nb;
    }
    const int sg = torque > 0 ? 1 : torque < 0 ? -1 : 0;
    if (sg != 0) {
      if (last_sign != 0 && sg != last_sign) ++sign_changes;
      last_sign = sg;
    }
  }
  double rms() const { return n ? std::sqrt(s2 / n) : NAN; }
  double mean_spin() const { return n ? s_sum / n : NAN; }
  double psi() const { return n ? psi_sum / n : NAN; }
  double theta() const { return n ? theta_sum / n : NAN; }
  double drift() const { return na && nb ? std::abs(psi_b / nb - psi_a / na) : NAN; }
  double sign_rate() const { return t1 > t0 ? sign_changes / (t1 - t0) : NAN; }
};

// ψ of i and its orbit rate about the support centre (at the origin).
double psi_of(const Body& i) { return std::atan2(i.x.x, i.x.y); }
double psi_rate(const Body& i) {
  const double r2 = i.x.x * i.x.x + i.x.y * i.x.y;
  return (i.x.y * i.v.x - i.x.x * i.v.y) / r2;
}

// Smooth ramp 0 → 1 over T_r with zero rate and acceleration at both ends, u³(10 − 15u + 6u²),
// u = t/T_r: an undamped mode of period T keeps a residual of relative size ~ (T/T_r)³ of it.
double ramp(double t, double Tr) {
  if (t >= Tr) return 1.0;
  const double u = t / Tr;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

struct HoldRun {
  bool held = false;
  Window w;  // ψ here: the contact normal's angle to the vertical of the tilted gravity
};
// i at rest on the apex of j at its static overlap under gravity m g; the gravity is then tilted
// smoothly by β(t) = β0 ramp(t, T_r), g = g (sin β, −cos β, 0) (the pair tilted on a table), and
// held at β0 to T_r + T_h. The angle between i's contact normal and the vertical is ψ = φ + β, φ
// i's position angle on j (x_i = |x_i| (sin φ, cos φ, 0)). The load magnitude never changes, so a
// stiffness that scales with N (Iwashita–Oda) is the same at every instant of the tilt.
// Held: ψ never exceeds β0 + 0.1 rad (no elastic rotation of any law reaches that) and i is not
// rolling away at the end (mean forward spin over the window below 0.02 rad/s: a runaway from
// an excess ε of tan ψ over the limit grows as ε cosh(λt), λ = sqrt(g/(1.4 (a_i + a_j))) ≥ 13/s
// here, and spins faster than that within T_h for ε ≳ 1e-6; a law without a static state chatters
// about a mean spin of its creep, ~1e-3 rad/s).
template <class Model>
HoldRun run_hold(const Model& model, const PairGeom& g, double beta0, double dt, double Tr, double Th, double w0,
                 double w1) {
  Body j = support(g.R_j);
  Body i = make_sphere({}, g.R_i, ref().rho);
  i.x = {0, g.R_i + g.R_j - i.m * ref().g / ref().k_n, 0};
  TwoSphereConfig c;
  c.dt = dt;
  auto beta = [&](double t) { return beta0 * ramp(t, Tr); };
  c.gravity = [&](double t) { return ref().g * Vec3{std::sin(beta(t)), -std::cos(beta(t)), 0}; };
  HoldRun h;
  h.w.t0 = w0;
  h.w.t1 = w1;
  bool off = false;
  double theta = 0;
  run_two_spheres(model, i, j, c, static_cast<long>(std::llround((Tr + Th) / dt)), [&](const TwoSphereSample& s) {
    const double psi = psi_of(*s.i) + beta(s.t);
    if (psi > beta0 + 0.1 || !s.touching) off = true;
    const double spin = -s.i->w.z;
    h.w.add(s.t, psi, theta, spin, s.out.rolling.torque_i.z);
    theta += spin * dt;
  });
  h.held = !off && std::abs(h.w.mean_spin()) <= 0.02;
  return h;
}

// What the law's equations say about i held on j at contact angle ψ with N = m g cos ψ: the
// static moment on i is a_i m g sin ψ, so i holds while tan ψ ≤ M_i,max/(a_i N). A law whose
// torque vanishes with the spin (viscous, capped viscous below its cap, none) opposes nothing
// to a body at rest: tan ψ_h = 0. A constant torque opposes its full M to any spin, however
// small: it holds up to its M on average (chattering).
struct HoldForm {
  double tan_h = NAN;
  PairLawForm f;
  PairPoint p;
};
HoldForm hold_form(const LawCase& lc, const PairGeom& g, double psi) {
  HoldForm h;
  const double m = make_sphere({}, g.R_i, ref().rho).m;
  const double N = m * ref().g * std::cos(psi);
  h.p = point_at(g, N / ref().k_n);
  h.f = pair_law_form(lc, h.p, motion_i_rolls_round_j(h.p));
  const std::optional<Response> rs = h.f.response;
  if (rs == Response::free || rs == Response::viscous || rs == Response::capped_viscous) h.tan_h = 0.0;
  else h.tan_h = h.f.M_i_cap / (h.p.a_i() * N);
  return h;
}

void incline_hold_ss(const LawCase& lc, Recorder& rec) {
  const Reference& r = ref();
  const double Tr = 2.0, Th = 0.5;
  bool first = true;
  for (const PairGeom& g : geometries()) {
    const double m = make_sphere({}, g.R_i, r.rho).m;
    const double dt = dt_for(m);
    // closed form at its own angle (one fixed-point step: a_i depends on N = m g cos ψ)
    HoldForm hf = hold_form(lc, g, 0.0);
    if (std::isfinite(hf.tan_h)) hf = hold_form(lc, g, std::atan(hf.tan_h));
    // (1) the largest contact angle held: bisection on the tilt β0, tan β0 ∈ [0.02, 2] μ_r
    double lo = 0.02 * r.mu_r, hi = 2.0 * r.mu_r;
    HoldRun best;
    bool any = false;
    visit_case(lc, dyn_contact(), true, [&](const auto& model) {
      auto try_at = [&](double tan0) { return run_hold(model, g, std::atan(tan0), dt, Tr, Th, Tr + Th - 0.1, Tr + Th); };
      HoldRun a = try_at(lo);
      if (!a.held) return;
      any = true;
      best = a;
      if (HoldRun top = try_at(hi); top.held) {
        best = top;
        lo = hi;
        return;
      }
      for (int it = 0; it < 12; ++it) {
        const double mid = 0.5 * (lo + hi);
        HoldRun h = try_at(mid);
        if (h.held) {
          lo = mid;
          best = h;
        } else {
          hi = mid;
        }
      }
    });
    const std::string what = g.label + " spheres (i on a fixed j, R_j/R_i = " + fmt(g.R_j / g.R_i, 2) + ")";
    if (!any) {
      // nothing held even at tan β0 = 0.02 μ_r: no static rolling resistance
      rec.add("hold limit tan ψ_h, " + what, 0.0, hf.tan_h, NAN, "-", pass_fail(hf.tan_h == 0.0),
              "rolls off at every tilt down to tan β0 = " + fmt(lo, 3) + "; closed form " + fmt(hf.tan_h, 4) +
                  (hf.tan_h == 0.0 ? " (the torque vanishes with the spin: nothing opposes a body at rest)" : ""),
              first);
    } else {
      const double tan_meas = std::tan(best.w.psi());
      const double err = std::isfinite(hf.tan_h) && hf.tan_h > 0 ? std::abs(tan_meas - hf.tan_h) / hf.tan_h : NAN;
      // error model: bisection to 1e-3 of the bracket; the tilt's residual dynamics, the chatter of a law
      // without a static state, the soft contact (δ/R ~ 1e-3): 1 %
      rec.add("hold limit tan ψ_h, " + what, tan_meas, hf.tan_h, err, "-",
              std::isfinite(err) ? pass_fail(err <= 1e-2) : "info",
              "largest angle between i's contact normal and the vertical at which i stays on j (the pair tilted "
              "over " + fmt(Tr, 2) + " s, held " + fmt(Th, 2) + " s; the angle at rest); closed form tan ψ_h = "
              "M_i,max/(a_i N) = " + fmt(hf.tan_h, 4) + " = μ_r × " + fmt(hf.tan_h / r.mu_r, 4) + " (wall: μ_r); tol 1 %",
              first);
    }
    first = false;
    // (2) static state at half the limit: tilted so that at rest tan ψ = ½ tan ψ_h
    const double tan_t = 0.5 * (hf.tan_h > 0 ? hf.tan_h : r.mu_r * g.R_j / (g.R_i + g.R_j));
    const double psi_t = std::atan(tan_t);
    const HoldForm ht = hold_form(lc, g, psi_t);
    // static rotation: |q_i| = a_i m g sin ψ = k_i θ_s + k_slip ξ_t, ξ_t = m g sin ψ/k_t the tangential
    // spring's elongation; i has rolled round j by φ = (a_i θ_s + ξ_t)/(a_i + a_j), so β0 = ψ − φ
    const double Fg = m * r.g;
    const bool elastic = ht.f.response == Response::elastic_plastic && std::isfinite(ht.f.k_i);
    const double xi_t = Fg * std::sin(psi_t) / r.k_t();
    const double theta_s = elastic ? (ht.p.a_i() * Fg * std::sin(psi_t) - ht.f.k_slip * xi_t) / ht.f.k_i : 0.0;
    const double beta0 = psi_t - (ht.p.a_i() * theta_s + xi_t) / (ht.p.a_i() + ht.p.a_j());
    double rms[2] = {NAN, NAN}, drift = NAN, th_mean = NAN, psi_mean = NAN, sign_rate = NAN;
    bool held = true;
    for (int h = 0; h < 2; ++h)
      visit_case(lc, dyn_contact(), true, [&](const auto& model) {
        const HoldRun run = run_hold(model, g, beta0, dt / (1 << h), Tr, 1.0, Tr + 0.5, Tr + 1.0);
        held = held && run.held;
        rms[h] = run.w.rms();
        if (h == 0) {
          drift = run.w.drift();
          th_mean = run.w.theta();
          psi_mean = run.w.psi();
          sign_rate = run.w.sign_rate();
        }
      });
    const double d = ht.p.a_i() + ht.p.a_j();
    const Rest rest = held ? classify_rest(rms[0], rms[1], drift * d, rms[0] * g.R_i * 0.5, 1e-4, 1e-8) : Rest::chatter;
    rec.add("static state at tan ψ = ½ tan ψ_h, " + g.label + ": RMS spin 0.5-1 s after the tilt", rms[0], 0.0, rms[0],
            "rad/s", pass_fail(held && rest != Rest::chatter),
            std::string(held ? rest_name(rest) : "rolls off") + "; RMS spin " + fmt(rms[0], 3) + " rad/s at Δt, " +
                fmt(rms[1], 3) + " at Δt/2; contact angle drift " + fmt(drift, 3) + " rad; rolling-torque sign changes " +
                fmt(sign_rate, 3) + " /s; tan ψ at rest " + fmt(std::tan(psi_mean), 4) + " (target " + fmt(tan_t, 4) +
                "); at rest: spin ≤ 1e-4 rad/s, drift ≤ 1e-8 m");
    rec.add("RMS spin ratio Δt : Δt/2, static state at ½ tan ψ_h, " + g.label, rms[0] / rms[1], NAN, NAN, "-", "info",
            "≈ 2: chatter proportional to Δt (no static state); ≈ 1: elastic rocking or rest, independent of Δt");
    if (elastic && held) {
      const double e = std::abs(th_mean - theta_s) / theta_s;
      rec.add("static rotation at tan ψ = ½ tan ψ_h, " + g.label, th_mean, theta_s, e, "rad", pass_fail(e <= 5e-3),
              "closed form (a_i m g sin ψ − k_slip ξ_t)/k_i, k_i = " + fmt(ht.f.k_i, 4) +
                  " N·m/rad (the law's stick stiffness of the torque on i when i rolls round j), k_slip = " +
                  fmt(ht.f.k_slip, 4) + " N (its response to the tangential spring's elongation ξ_t = m g sin ψ/k_t = " +
                  fmt(xi_t, 3) + " m); tol 0.5 % (soft contact, δ/R ~ 1e-3)");
    }
  }
}

// (d) i launched rolling from the apex of a fixed j. Rigid-contact closed form for a torque on i
// of constant lever, |q_i| = κ a_i N, N = m g cos φ − m d φ̇²: with E = ½ J d² φ̇², J = m + I/a_i²,
//   dE/dφ = m g d (sin φ − κ cos φ) + β E,  β = 2 m κ/J,
// so E(φ) = e^{βφ}[E0 + m g d G(φ)], G(φ) = ∫0^φ e^{−βs}(sin s − κ cos s) ds, and i stops where
// E0 + m g d G(φ_s) = 0.
struct StopOde {
  double m = 0, I = 0, a = 0, d = 0, kappa = 0;
  double J() const { return m + I / (a * a); }
  double beta() const { return 2 * m * kappa / J(); }
  double G(double phi) const {
    const double b = beta(), e = std::exp(-b * phi), q = 1 + b * b;
    return (1 - e * (b * std::sin(phi) + std::cos(phi))) / q - kappa * (e * (std::sin(phi) - b * std::cos(phi)) + b) / q;
  }
  // E0 that stops i at φ_s
  double E0_for(double phi_s) const { return -m * ref().g * d * G(phi_s); }
  // stop angle for E0 (NaN: does not stop before the hold angle)
  double stop_angle(double E0) const {
    const double phi_h = std::atan(kappa);
    double lo = 0, hi = phi_h;
    if (E0 + m * ref().g * d * G(hi) > 0) return NAN;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (E0 + m * ref().g * d * G(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

struct StopRun {
  bool stopped = false, rolled_off = false;
  double t_stop = NAN, psi_stop = NAN;
  Window w;
};
template <class Model>
StopRun run_stop(const Model& model, const PairGeom& g, double v0, double dt, double t_max, double w_after,
                 double w_len) {
  const Reference& r = ref();
  Body j = support(g.R_j);
  Body i = make_sphere({}, g.R_i, r.rho);
  const double delta = i.m * r.g / r.k_n;
  const double a_i = g.R_i - 0.5 * delta;
  i.x = {0, g.R_i + g.R_j - delta, 0};
  i.v = {v0, 0, 0};
  // rolling without sliding on j: v_i = a_i ω_i × n, n = e_y  ⇒  ω_i = −(v0/a_i) e_z
  i.w = {0, 0, -v0 / a_i};
  TwoSphereConfig c;
  c.dt = dt;
  c.gravity = [&](double) { return Vec3{0, -r.g, 0}; };
  StopRun out;
  double prev_rate = NAN, prev_psi = 0, prev_t = 0, theta = 0;
  // the window opens w_after past the stop: until then it is closed (t0 = ∞)
  out.w.t0 = kInf;
  out.w.t1 = kInf;
  bool done = false;
  run_two_spheres(model, i, j, c, static_cast<long>(std::llround(t_max / dt)), [&](const TwoSphereSample& s) {
    if (done) return;
    const double psi = psi_of(*s.i), rate = psi_rate(*s.i);
    if (psi > 0.3 || !s.touching) {
      out.rolled_off = true;
      done = true;
      return;
    }
    if (!out.stopped && std::isfinite(prev_rate) && prev_rate > 0 && rate <= 0) {
      out.stopped = true;
      const double u = prev_rate / (prev_rate - rate);
      out.t_stop = prev_t + u * (s.t - prev_t);
      out.psi_stop = prev_psi + u * (psi - prev_psi);
      out.w.t0 = out.t_stop + w_after;
      out.w.t1 = out.w.t0 + w_len;
    }
    const double spin = -s.i->w.z;
    out.w.add(s.t, psi, theta, spin, s.out.rolling.torque_i.z);
    theta += spin * dt;
    if (out.stopped && s.t > out.w.t1) done = true;
    prev_rate = rate;
    prev_psi = psi;
    prev_t = s.t;
  });
  return out;
}

void chatter_ss(const LawCase& lc, const CurveWriter& cw, Recorder& rec) {
  const Reference& r = ref();
  bool first = true;
  for (const PairGeom& g : geometries()) {
    const Body b = make_sphere({}, g.R_i, r.rho);
    const double dt = dt_for(b.m);
    const double delta = b.m * r.g / r.k_n;
    const PairPoint p = point_at(g, delta);
    StopOde ode;
    ode.m = b.m;
    ode.I = b.I;
    ode.a = p.a_i();
    ode.d = p.a_i() + p.a_j();
    // the launch: the reference constant torque μ_r R* |F_n| stops at half its hold angle
    ode.kappa = r.mu_r * p.R_star() / p.a_i();
    const double E0 = ode.E0_for(0.5 * std::atan(ode.kappa));
    const double v0 = std::sqrt(2 * E0 / ode.J());
    // this law's own lever, when its torque on i is a constant lever times N
    const PairLawForm f = pair_law_form(lc, p, motion_i_rolls_round_j(p));
    StopOde own = ode;
    own.kappa = f.M_i_cap / (p.a_i() * p.F_n);
    const double phi_cf = f.response == Response::constant_torque ? own.stop_angle(E0) : NAN;
    const double t_est = v0 / (0.5 * r.mu_r * r.g);  // generous bound on the stop time
    StopRun run[2];
    for (int h = 0; h < 2; ++h)
      visit_case(lc, dyn_contact(), true, [&](const auto& model) {
        run[h] = run_stop(model, g, v0, dt / (1 << h), 4 * t_est + 1.6, 1.0, 0.5);
      });
    const std::string what = g.label + " spheres, launched at " + fmt(v0, 3) + " m/s from the apex";
    if (!run[0].stopped) {
      rec.add("stop angle, " + what, NAN, phi_cf, NAN, "rad", "fail",
              run[0].rolled_off ? "rolls off the support without stopping" : "does not stop", first);
      first = false;
      continue;
    }
    if (std::isfinite(phi_cf)) {
      const double e = std::abs(run[0].psi_stop - phi_cf) / phi_cf;
      // error model: soft contact (a_i, d at the static overlap; δ/R ~ 1e-3) and the tangential
      // compliance, stop detection to Δt: 1 %
      rec.add("stop angle, " + what, run[0].psi_stop, phi_cf, e, "rad", pass_fail(e <= 1e-2),
              "rigid-contact closed form for |q_i| = κ a_i N, κ = " + fmt(own.kappa, 4) +
                  " (E0 + m g d G(φ_s) = 0); reference launch stops μ_r R* |F_n| at φ = " +
                  fmt(0.5 * std::atan(ode.kappa), 4) + " rad; tol 1 %",
              first);
    } else {
      rec.add("stop angle, " + what, run[0].psi_stop, 0.5 * std::atan(ode.kappa), NAN, "rad", "info",
              "reference: the constant torque μ_r R* |F_n| stops at this angle; this law's own lever κ = " +
                  fmt(own.kappa, 4) + " (a spring law first loads elastically)",
              first);
    }
    first = false;
    if (run[0].rolled_off || run[1].rolled_off || !run[1].stopped) {
      rec.add("residual spin after the stop, " + g.label, NAN, 0.0, NAN, "rad/s", "fail",
              "rolls off the support after stopping (at Δt or Δt/2)");
      continue;
    }
    const Window& w = run[0].w;
    const double d = ode.d;
    const Rest rest = classify_rest(w.rms(), run[1].w.rms(), w.drift() * d, w.rms() * g.R_i * (w.t1 - w.t0), 1e-4, 1e-8);
    rec.add("residual RMS spin 1-1.5 s after the stop, " + g.label, w.rms(), 0.0, w.rms(), "rad/s",
            pass_fail(rest != Rest::chatter),
            std::string(rest_name(rest)) + "; RMS spin " + fmt(w.rms(), 3) + " rad/s at Δt = " + fmt(dt, 3) + " s, " +
                fmt(run[1].w.rms(), 3) + " at Δt/2; rolling-torque sign changes " + fmt(w.sign_rate(), 3) +
                " /s (at Δt/2: " + fmt(run[1].w.sign_rate(), 3) + " /s); contact-angle drift between the window's "
                "halves " + fmt(w.drift(), 3) + " rad (at Δt/2: " + fmt(run[1].w.drift(), 3) + " rad); rests at tan ψ = " +
                fmt(std::tan(w.psi()), 4));
    rec.add("RMS spin ratio Δt : Δt/2 after the stop, " + g.label, w.rms() / run[1].w.rms(), NAN, NAN, "-", "info",
            "≈ 2: chatter proportional to Δt (no static state); ≈ 1: elastic rocking or rest, independent of Δt");
    rec.add("rolling-torque sign changes per second after the stop, " + g.label, w.sign_rate(), 0.0, w.sign_rate(), "1/s",
            pass_fail(w.sign_changes == 0),
            "a static state holds the torque at one sign (i rests off the apex); chatter flips it step by step");
    if (cw.enabled()) {
      // the trace of the Δt run, for the plot: ψ and spin against time
      std::vector<std::vector<double>> rows;
      visit_case(lc, dyn_contact(), true, [&](const auto& model) {
        Body j = support(g.R_j);
        Body i = make_sphere({}, g.R_i, r.rho);
        i.x = {0, g.R_i + g.R_j - delta, 0};
        i.v = {v0, 0, 0};
        i.w = {0, 0, -v0 / p.a_i()};
        TwoSphereConfig c;
        c.dt = dt;
        c.gravity = [&](double) { return Vec3{0, -r.g, 0}; };
        long k = 0;
        run_two_spheres(model, i, j, c, static_cast<long>(std::llround((run[0].t_stop + 1.5) / dt)),
                        [&](const TwoSphereSample& s) {
                          if (k++ % 20 == 0)
                            rows.push_back({s.t, psi_of(*s.i), -s.i->w.z, s.out.rolling.torque_i.z});
                        });
      });
      cw.write("chatter_ss_" + law_tag(lc, g) + ".csv", "t_s,psi_rad,spin_rad_s,roll_torque_i_Nm", rows);
    }
  }
}

// (d') a free pair: no gravity, pressed together by a follower load P = m g (of the reference
// sphere) along the current normal, i spinning at ω0 about e_z, j at rest. Contact forces and a
// pair law's torques (q_j = −q_i) have no net moment about any point (d = a_i + a_j), and P acts
// along the line of centres: the angular momentum L0 = I_i ω0 stays. When the relative rolling
// and sliding have stopped, the pair turns rigidly at Ω = L0/(I_i + I_j + μ d²), μ = m_i m_j/(m_i + m_j).
void free_pair_ss(const LawCase& lc, const CurveWriter& cw, Recorder& rec) {
  const Reference& r = ref();
  const double P = r.mass() * r.g;
  const double omega0 = 10.0, T = 0.6, w0 = 0.4;
  bool first = true;
  for (const PairGeom& g : geometries()) {
    const Body bi = make_sphere({}, g.R_i, r.rho), bj = make_sphere({}, g.R_j, r.rho);
    const double mu_m = bi.m * bj.m / (bi.m + bj.m);
    const double dt = dt_for(mu_m);
    const double delta = P / r.k_n;
    double rms[2] = {NAN, NAN}, L_err = 0, Om = NAN, Om_cf = NAN, sign_rate = NAN, creep = NAN;
    std::vector<std::vector<double>> rows;
    for (int h = 0; h < 2; ++h)
      visit_case(lc, dyn_contact(), true, [&](const auto& model) {
        Body i = bi, j = bj;
        i.x = {g.R_i + g.R_j - delta, 0, 0};
        i.w = {0, 0, omega0};
        TwoSphereConfig c;
        c.j_fixed = false;
        c.dt = dt / (1 << h);
        c.press = [&](double) { return P; };
        const double L0 = i.I * omega0;
        double s2 = 0, om_sum = 0, d_sum = 0, Lmax = 0, th_rel = 0, th_a = 0, th_b = 0;
        long n = 0, k = 0, changes = 0, na = 0, nb = 0;
        int last = 0;
        run_two_spheres(model, i, j, c, static_cast<long>(std::llround(T / c.dt)), [&](const TwoSphereSample& s) {
          Lmax = std::max(Lmax, std::abs(s.L.z - L0) / L0);
          const Vec3 dx = s.i->x - s.j->x;
          const double dist = norm(dx);
          const Vec3 dv = s.i->v - s.j->v;
          const double orbit = (dx.x * dv.y - dx.y * dv.x) / (dist * dist);
          const double wrel = s.i->w.z - s.j->w.z;
          if (h == 0 && cw.enabled() && k % 20 == 0)
            rows.push_back({s.t, s.i->w.z, s.j->w.z, orbit, s.out.rolling.torque_i.z, (s.L.z - L0) / L0});
          ++k;
          th_rel += wrel * c.dt;
          if (s.t < w0) return;
          if (s.t < 0.5 * (w0 + T)) {
            th_a += th_rel;
            ++na;
          } else {
            th_b += th_rel;
            ++nb;
          }
          s2 += wrel * wrel;
          om_sum += orbit;
          d_sum += dist;
          ++n;
          const double q = s.out.rolling.torque_i.z;
          const int sg = q > 0 ? 1 : q < 0 ? -1 : 0;
          if (sg != 0) {
            if (last != 0 && sg != last) ++changes;
            last = sg;
          }
        });
        rms[h] = std::sqrt(s2 / std::max(n, 1L));
        if (h == 0) {
          creep = std::abs(th_b / std::max(nb, 1L) - th_a / std::max(na, 1L));
          L_err = Lmax;
          Om = om_sum / std::max(n, 1L);
          const double d = d_sum / std::max(n, 1L);
          Om_cf = L0 / (bi.I + bj.I + mu_m * d * d);
          sign_rate = changes / (T - w0);
        }
      });
    // relative rest: the relative rotation angle θ_rel = ∫(ω_i − ω_j) dt must not travel: a pair that keeps
    // rolling on itself drifts by ½ RMS × window between the window's halves, an elastic rocking by far less
    const Rest rest = classify_rest(rms[0], rms[1], creep, rms[0] * (T - w0), 1e-4, 1e-6);
    const bool rest_ok = rest != Rest::chatter;
    const double e_om = std::abs(Om - Om_cf) / Om_cf;
    const bool L_ok = L_err <= 1e-9;
    const std::string what = g.label + " spheres";
    rec.add("relative rolling spin RMS " + fmt(w0, 2) + "-" + fmt(T, 2) + " s, free pair, " + what, rms[0], 0.0, rms[0],
            "rad/s", pass_fail(rest_ok),
            std::string(rest == Rest::chatter ? "keeps rolling on itself, chatters or creeps" : rest_name(rest)) +
                " (relative rolling ω_i − ω_j); RMS " + fmt(rms[0], 3) + " rad/s at Δt = " + fmt(dt, 3) + " s, " +
                fmt(rms[1], 3) + " at Δt/2; relative rotation travel between the window's halves " + fmt(creep, 3) +
                " rad; rolling-torque sign changes " + fmt(sign_rate, 3) + " /s; i launched at ω0 = " + fmt(omega0, 3) +
                " rad/s, follower load " + fmt(P, 4) + " N",
            first);
    first = false;
    rec.add("relative spin RMS ratio Δt : Δt/2, free pair, " + what, rms[0] / rms[1], NAN, NAN, "-", "info",
            "≈ 2: chatter proportional to Δt (no static state); ≈ 1: rocking, rest or steady rolling, independent of Δt");
    rec.add("angular momentum max |L - L0|/L0, free pair, " + what, L_err, 0.0, L_err, "-", pass_fail(L_ok),
            "tol 1e-9 (round-off over " + fmt(T / dt, 3) + " steps; symplectic Euler conserves L exactly when the "
            "contact's moments balance)");
    // the rigid rotation is defined once the relative motion has stopped
    if (rest == Rest::at_rest)
      rec.add("final rigid rotation Ω, free pair, " + what, Om, Om_cf, e_om, "rad/s", pass_fail(e_om <= 1e-2),
              "closed form L0/(I_i + I_j + μ d²); measured as the mean orbit rate over " + fmt(w0, 2) + "-" + fmt(T, 2) +
                  " s; tol 1 %");
    else
      rec.add("final rotation (mean orbit rate), free pair, " + what, Om, Om_cf, e_om, "rad/s", "info",
              "the pair is not at relative rest, so it does not turn rigidly; the rigid rotation with the initial L "
              "would be L0/(I_i + I_j + μ d²)");
    if (cw.enabled())
      cw.write("free_pair_ss_" + law_tag(lc, g) + ".csv", "t_s,omega_i,omega_j,orbit_rate,roll_torque_i_Nm,dL_over_L0",
               rows);
  }
}

}  // namespace

void run_ss_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                     std::vector<VerdictRecord>& out) {
  Recorder rec{&lc, protocol, &out};
  if (lc.kind != LawKind::rolling) {
    rec.not_applicable("the sphere–sphere protocols test rolling resistance (relative rotation about an axis ⊥ n)");
    return;
  }
  if (protocol == "hysteresis_ss") hysteresis_ss(lc, cw, rec);
  else if (protocol == "energy_ss") energy_ss(lc, rec);
  else if (protocol == "incline_hold_ss") incline_hold_ss(lc, rec);
  else if (protocol == "chatter_ss") chatter_ss(lc, cw, rec);
  else if (protocol == "free_pair_ss") free_pair_ss(lc, cw, rec);
}

}  // namespace rollbench::verification
