// rollbench — the engine battery's protocols for the engines' twisting laws (LAMMPS pair granular
// `twisting sds`, `twisting marshall`; docs/battery.md §E): a pair of equal spheres along x
// (n = x) twisted by imposed opposite spins about n. The cyclic twist loop (loop area against
// the closed form 4 M_m (θ_a − θ_y) of the rollbench counterpart at the engine's contact, and
// against the counterpart's own run of the same motion), objectivity of a pre-loaded twist
// spring under a rigid 90° turn (about the two tangents and n), and the i↔j swap / processor
// boundary (one rank, swapped ids, mpirun -np 2) with a frozen twist spring.
// The counterpart law and its parameters come from the twisting law's trait
// engine_counterparts / for_engine(EngineTwisting) (traits.hpp). Source of the engine's
// equations: LAMMPS 2022-01 src/GRANULAR/pair_granular.cpp (read, not copied).
// Units: SI (m, kg, s, N, rad).
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engines_run.hpp"
#include "internal.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::verification::engines {
namespace {

std::string model_of(const EngineLaw& l) { return l.keyword.substr(l.keyword.find(' ') + 1); }

// The pair: equal spheres of the reference contact, centres at ±a, static overlap δ0 of the
// reference, F_n = k_n δ0; the engine's R* = R_i R_j/(R_i + R_j) = R/2 (of the radii).
struct TwistPair {
  double delta = 0, a = 0, F_n = 0, R_star = 0;
};
TwistPair twist_pair() {
  TwistPair q;
  q.delta = ref().delta0();
  q.a = ref().R - 0.5 * q.delta;
  q.F_n = ref().k_n * q.delta;
  q.R_star = 0.5 * ref().R;
  return q;
}

// The counterpart's battery set (law_table.cpp) written as the engine's keywords, and the
// trait's inverse for_engine checked against it.
EngineParams twist_params(const EngineLaw& l) {
  const Reference& r = ref();
  const TwistPair q = twist_pair();
  EngineParams p;
  p.k_n = r.k_n;
  p.gamma_n = 0;
  p.k_t = r.k_t();
  p.mu = r.mu;
  const LawSetup* s = find_setup(l.counterpart, LawKind::twisting);
  if (!s) throw std::runtime_error("no battery set-up for twisting counterpart law '" + l.counterpart + "'");
  const std::map<std::string, double>& set = l.params.empty() ? s->params : l.params;  // the user's (--params) or the battery's
  auto get = [&](const char* k) {
    auto it = set.find(k);
    if (it == set.end())
      throw std::runtime_error("battery set-up of '" + l.counterpart + "' has no parameter '" + k + "'");
    return it->second;
  };
  EngineTwisting e;
  e.R_star = q.R_star;
  e.keyword = l.keyword;
  if (l.keyword == "twisting sds") {
    // k_tw = k_o R*², γ_tw = γ_o R*², μ_tw = μ_o R* (R* of the radii)
    p.k_tw = get("k_o") * q.R_star * q.R_star;
    p.gamma_tw = get("gamma_o") * q.R_star * q.R_star;
    p.mu_tw = get("mu_o_s") * q.R_star;
    e.k_tw = p.k_tw, e.gamma_tw = p.gamma_tw, e.mu_tw = p.mu_tw;
    p.mapping = "luding_torsion k_o=" + fmt(get("k_o")) + " N/m → k_twist = k_o R*² = " + fmt(p.k_tw) +
                " N·m/rad, gamma_o=" + fmt(get("gamma_o")) + " kg/s → damp_twist = gamma_o R*², mu_o_s=" +
                fmt(get("mu_o_s")) + " → mu_twist = mu_o R* = " + fmt(p.mu_tw) +
                " m (R* = R_i R_j/(R_i+R_j) of the radii; limit from |F_n| total)";
  } else if (l.keyword == "twisting marshall") {
    // no coefficients of its own: the tangential model's k_t, damping, μ_t and a = sqrt(R* δ)
    p.k_t = get("k_t");
    p.mu = get("mu_t");
    e.k_t = p.k_t, e.gamma_t = 0, e.mu_t = p.mu;
    p.mapping = "marshall_twist k_t=" + fmt(p.k_t) + " N/m → tangential linear_history k_t, mu_t=" + fmt(p.mu) +
                " → its mu, gamma_t=0 → x_gammat 0 (LAMMPS: k_tw = ½ k_t a², mu_tw = ⅔ mu_t a, a = sqrt(R* δ) of the radii)";
  } else {
    throw std::invalid_argument("lammps twisting law '" + l.keyword + "' has no deck writer; allowed: twisting sds, twisting marshall");
  }
  const auto back = TwistingLaws::params_for_engine(l.counterpart, e);
  std::string diff;
  for (const auto& [k, v] : back) {
    auto it = set.find(k);
    if (it != set.end() && std::abs(it->second - v) > 1e-9 * std::max(1.0, std::abs(it->second)))
      diff += " " + k + "=" + fmt(v) + " (" + std::string(l.params.empty() ? "battery " : "user ") + fmt(it->second) + ")";
  }
  p.mapping += diff.empty() ? std::string("; for_engine gives back the ") + (l.params.empty() ? "battery's" : "user's") + " parameters" : "; for_engine differs:" + diff;
  return p;
}

// The rollbench counterpart at the engine's contact: its limit M_m, its angular stiffness, and
// the work it takes over the same imposed motion (θ_rel steps of `dtheta`, n fixed).
struct Own {
  double M_m = NAN, k_ang = NAN;
  TwistingLaw law;
};
Own own_law(const EngineLaw& l, const EngineParams& p) {
  const TwistPair q = twist_pair();
  EngineTwisting e;
  e.R_star = q.R_star;
  e.keyword = l.keyword;
  e.k_tw = p.k_tw, e.gamma_tw = p.gamma_tw, e.mu_tw = p.mu_tw;
  e.k_t = p.k_t, e.gamma_t = 0, e.mu_t = p.mu;
  Own o{NAN, NAN, TwistingLaws::make(l.counterpart, TwistingLaws::params_for_engine(l.counterpart, e))};
  ReferenceContact c;
  c.R_i = c.R_j = ref().R;
  c.a_i = q.a;
  c.R_star = q.R_star;
  c.F_n = q.F_n;
  c.k_n = ref().k_n;
  c.delta = q.delta;
  o.k_ang = std::visit([&](const auto& m) { return m.angular_stiffness(c); }, o.law);
  return o;
}
ContactKinematics own_kin(double w_rel_n, double dt) {
  const TwistPair q = twist_pair();
  ContactKinematics k;
  k.n = Vec3{1, 0, 0};
  k.delta = q.delta;
  k.dist = 2 * q.a;
  k.a_i = k.a_j = q.a;
  k.R_i = k.R_j = ref().R;
  k.R_star = q.R_star;
  k.w_rel = Vec3{w_rel_n, 0, 0};
  k.w_rel_n = w_rel_n;
  k.dt = dt;
  return k;
}
NormalOutput own_fn() {
  NormalOutput f;
  f.f = f.f_elastic = f.f_limit = twist_pair().F_n;
  f.k_n = ref().k_n;
  return f;
}

Deck twist_deck(const std::string& name, double dt, double shift = 0) {
  const Reference& r = ref();
  const TwistPair q = twist_pair();
  Deck d;
  d.name = name;
  Atom a1, a2;
  a1.id = 1, a2.id = 2;
  a1.d = a2.d = 2 * r.R;
  a1.rho = a2.rho = r.rho;
  a1.x = shift - q.a;
  a2.x = shift + q.a;
  d.atoms = {a1, a2};
  d.integrate = false;
  d.dt = dt;
  d.body = "group a1 id 1\ngroup a2 id 2\n";
  return d;
}
// opposite spins about n = x for `steps`: the left atom (group gl, centre xl) +s w, the right one −s w
std::string twist(double w, int s, long steps, double xl, double xr, const std::string& gl = "a1", const std::string& gr = "a2") {
  const double P = 2 * kPi / w;
  const std::string axl = s > 0 ? "1 0 0" : "-1 0 0", axr = s > 0 ? "-1 0 0" : "1 0 0";
  return "fix sl " + gl + " move rotate " + fmt(xl, 12) + " 0 0 " + axl + " " + fmt(P, 12) + "\nfix sr " + gr + " move rotate " +
         fmt(xr, 12) + " 0 0 " + axr + " " + fmt(P, 12) + "\nrun " + std::to_string(steps) + "\nunfix sl\nunfix sr\n";
}

struct TRec {
  const EngineLaw* law;
  const EngineParams* p;
  std::string protocol;
  std::vector<VerdictRecord>* out;
  void add(const std::string& figure, double value, double reference, double error, const std::string& unit,
           const std::string& verdict, const std::string& note, bool headline = false) {
    VerdictRecord r;
    r.law = law->counterpart;
    r.kind = "twisting";
    r.protocol = protocol;
    r.figure = figure;
    r.value = value;
    r.reference = reference;
    r.error = error;
    r.unit = unit;
    r.verdict = verdict;
    if (const LawSetup* s = find_setup(law->counterpart, LawKind::twisting)) {
      auto it = s->expected.find(protocol);
      if (it != s->expected.end()) r.expected = it->second;
    }
    r.note = note + " | mapping: " + p->mapping;
    r.headline = headline;
    r.engine = law->engine;
    r.engine_law = law->keyword;
    out->push_back(r);
  }
};

// ---- the cyclic twist loop: triangle θ_rel(t) = ±5 θ_y, 400 steps a quarter ------------------
void twist_hysteresis(const EngineLaw& l, const std::string& work, const CurveWriter& cw, std::vector<VerdictRecord>& out) {
  const EngineParams p = twist_params(l);
  TRec rec{&l, &p, "hysteresis", &out};
  Own o = own_law(l, p);
  const double dt = ref().ball_dt();
  const long Nq = 400;
  // the counterpart's limit at this contact: its max_torque for a step of zero spin
  std::visit([&](const auto& m) {
    typename std::decay_t<decltype(m)>::State st{};
    o.M_m = m.evaluate(own_kin(0.0, dt), own_fn(), st).max_torque;
  }, o.law);
  const double theta_y = o.M_m / o.k_ang, theta_a = 5 * theta_y;
  const double w_rel = theta_a / (Nq * dt), w = 0.5 * w_rel;
  const TwistPair q = twist_pair();
  Deck d = twist_deck("twist_hysteresis_" + l.engine + "_" + model_of(l), dt);
  d.body += twist(w, +1, Nq, -q.a, q.a);
  for (int c = 0; c < 2; ++c) d.body += twist(w, -1, 2 * Nq, -q.a, q.a) + twist(w, +1, 2 * Nq, -q.a, q.a);
  const std::vector<Frame> fr = run_deck(l, p, d, work);
  double W2 = 0, theta = 0, M_peak = 0;
  std::vector<std::vector<double>> rows;
  for (const Frame& fm : fr) {
    if (fm.step == 0) continue;
    const auto &a1 = fm.atoms[0], &a2 = fm.atoms[1];
    const double P = a1[Col::TX] * a1[Col::WX] + a2[Col::TX] * a2[Col::WX];
    theta += (a1[Col::WX] - a2[Col::WX]) * dt;
    if (fm.step > 5 * Nq && fm.step <= 9 * Nq) {
      W2 += -P * dt;
      if (fm.step % 4 == 0) rows.push_back({theta, a1[Col::TX]});
    }
    M_peak = std::max(M_peak, std::abs(a1[Col::TX]));
  }
  if (cw.enabled()) cw.write("engine_twist_loop_" + l.engine + "_" + model_of(l) + ".csv", "theta_rel_rad,torque_1_n_Nm", rows);
  // the counterpart's own run of the same motion (steps of ±w_rel Δt)
  double W_own = 0;
  std::visit([&](const auto& m) {
    typename std::decay_t<decltype(m)>::State st{};
    const NormalOutput fn = own_fn();
    for (long k = 1; k <= 9 * Nq; ++k) {
      const long ph = (k - 1) < Nq ? 0 : ((k - 1 - Nq) / (2 * Nq)) + 1;  // 0: up; odd: down; even: up
      const double wr = (ph == 0 || ph % 2 == 0) ? w_rel : -w_rel;
      const TorqueOutput t = m.evaluate(own_kin(wr, dt), fn, st);
      if (k > 5 * Nq) W_own += -(t.torque_i.x * wr) * dt;  // q_i·ω_i + q_j·ω_j = q_i·n (ω_i − ω_j)·n
    }
  }, o.law);
  const double W_ref = 4 * o.M_m * (theta_a - theta_y);
  const double e = std::abs(W2 - W_ref) / std::abs(W_ref);
  const double e_own = std::abs(W_own - W_ref) / std::abs(W_ref);
  rec.add("twist loop area, cycle 2 (opposite spins about n, triangle ±5 θ_y)", W2, W_ref, e, "J", pass_fail(e <= 1e-2),
          "closed form 4 M_m (θ_a − θ_y) of the counterpart " + l.counterpart + " at the engine's contact: M_m = " +
              fmt(o.M_m, 5) + " N·m, θ_y = M_m/k = " + fmt(theta_y, 5) + " rad, = " + fmt(W_ref, 5) +
              " J; tol 1 % (corners Δθ = θ_a/400); the counterpart's own run of the same motion: " + fmt(W_own, 6) +
              " J (error " + fmt(e_own, 3) + "); engine/own = " + fmt(W2 / W_own, 6) + "; peak |M|/M_m = " + fmt(M_peak / o.M_m, 6),
          true);
  rec.add("peak |twist torque| / M_m", M_peak / o.M_m, 1.0, std::abs(M_peak / o.M_m - 1), "-",
          pass_fail(M_peak <= o.M_m * (1 + 1e-6)), "the limit must never be exceeded (tol 1e-6)");
}

// ---- objectivity: twist pre-loaded to θ_y/2, then a rigid 90° turn about z, y (tangents) and x (n)
void twist_objectivity(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const EngineParams p = twist_params(l);
  TRec rec{&l, &p, "objectivity", &out};
  Own o = own_law(l, p);
  const double dt = ref().ball_dt();
  {
    std::visit([&](const auto& m) {
      typename std::decay_t<decltype(m)>::State st{};
      o.M_m = m.evaluate(own_kin(0.0, dt), own_fn(), st).max_torque;
    }, o.law);
  }
  const long Nq = 200, Nr = 2000;
  const double w_rel = 0.5 * (o.M_m / o.k_ang) / (Nq * dt);
  const TwistPair q = twist_pair();
  double worst = 0;
  std::string note;
  // axis 3: the turn about y again with LAMMPS's spatial sorting of the atoms off (a diagnostic:
  // the sort, every 1000 steps, swaps the pair's local order i, j when the turn swaps their heights)
  for (int axis : {2, 1, 0, 3}) {
    const bool nosort = axis == 3;
    if (nosort) axis = 1;
    const char* ax = axis == 2 ? "0 0 1" : axis == 1 ? "0 1 0" : "1 0 0";
    Deck d = twist_deck(std::string("twist_objectivity_") + "xyz"[axis] + (nosort ? "_nosort_" : "_") + l.engine + "_" + model_of(l), dt);
    d.no_sort = nosort;
    const double P = 2 * kPi * Nr * dt / (0.5 * kPi);
    d.body += twist(0.5 * w_rel, +1, Nq, -q.a, q.a) + "fix rr all move rotate 0 0 0 " + ax + " " + fmt(P, 12) + "\nrun " +
              std::to_string(Nr) + "\nunfix rr\n";
    const std::vector<Frame> fr = run_deck(l, p, d, work);
    auto tw = [](const Frame& fm) {  // the antisymmetric part (q_1 − q_2)/2: the twisting torque
      return std::array<double, 3>{0.5 * (fm.atoms[0][Col::TX] - fm.atoms[1][Col::TX]), 0.5 * (fm.atoms[0][Col::TY] - fm.atoms[1][Col::TY]),
                                   0.5 * (fm.atoms[0][Col::TZ] - fm.atoms[1][Col::TZ])};
    };
    Frame f0;
    for (const Frame& fm : fr)
      if (fm.step == Nq) f0 = fm;
    if (f0.atoms.empty()) throw std::runtime_error("no dump frame at step " + std::to_string(Nq));
    const auto q0 = tw(f0), q1 = tw(fr.back());
    const double M0 = std::hypot(q0[0], q0[1], q0[2]);
    // q0 turned by +90°: about z (x,y,z) → (−y,x,z); about y → (z,y,−x); about x → (x,−z,y)
    const double ex = axis == 2 ? -q0[1] : axis == 1 ? q0[2] : q0[0];
    const double ey = axis == 2 ? q0[0] : axis == 1 ? q0[1] : -q0[2];
    const double ez = axis == 2 ? q0[2] : axis == 1 ? -q0[0] : q0[1];
    const double dev = std::hypot(q1[0] - ex, q1[1] - ey, q1[2] - ez) / M0;
    const double mag = std::hypot(q1[0], q1[1], q1[2]) / M0 - 1;
    if (nosort) {
      rec.add("diagnostic: the turn about the tangent y with atom sorting off (atom_modify sort 0 0): |q − R q0|/|q0|", dev, 0.0, dev,
              "-", "info",
              "the same deck as the turn about y but the atoms keep their local order (the pair's i, j never swap); 0 here and 2 "
              "with sorting on: the twist history is carried over a swap of i, j with a sign (a scalar along n that the swap "
              "leaves unchanged)");
      note += "about y with sorting off " + fmt(dev, 3) + "; ";
      continue;
    }
    worst = std::max(worst, dev);
    const std::string which = axis == 0 ? "about n" : axis == 1 ? "about the tangent y" : "about the tangent z";
    rec.add("pre-loaded twist torque after a rigid 90° turn " + which + ": |q − R q0|/|q0|", dev, 0.0, dev, "-", pass_fail(dev <= 1e-2),
            "twisting part (q_1 − q_2)/2, q0 along n = x (|q0| = " + fmt(M0, 4) + " N·m, M_m/2 expected); objective: it turns with "
            "the pair (0); a torque fixed in space: sqrt 2; magnitude change " + fmt(mag, 3) + "; turn in " + std::to_string(Nr) +
                " steps; tol 1e-2");
    note += which + " " + fmt(dev, 3) + "; ";
  }
  rec.add("worst |q − R q0|/|q0| of the three rigid turns (twist)", worst, 0.0, worst, "-", pass_fail(worst <= 1e-2), note, true);
}

// ---- i↔j swap and processor boundary: twist loaded to θ_y/2, the pair carried across x = 0 ----
void twist_swap(const EngineLaw& l, const std::string& work, std::vector<VerdictRecord>& out) {
  const EngineParams p = twist_params(l);
  TRec rec{&l, &p, "swap", &out};
  Own o = own_law(l, p);
  const double dt = ref().ball_dt();
  std::visit([&](const auto& m) {
    typename std::decay_t<decltype(m)>::State st{};
    o.M_m = m.evaluate(own_kin(0.0, dt), own_fn(), st).max_torque;
  }, o.law);
  const long Nq = 200;
  const double w_rel = 0.5 * (o.M_m / o.k_ang) / (Nq * dt);
  const double L = 1000, v = 0.5, travel = 0.08;
  const long Nm = std::lround(travel / v / dt);
  const bool have_mpi = !engine_binary("mpirun").empty();
  const TwistPair q = twist_pair();
  double worst = 0;
  std::string note;
  for (int ranks : {1, 2}) {
    if (ranks == 2 && !have_mpi) {
      note += "mpirun not found: processor boundary not run; ";
      continue;
    }
    for (int swapped = 0; swapped < 2; ++swapped) {
      if (ranks == 2 && swapped) continue;
      Deck d = twist_deck("twist_swap_np" + std::to_string(ranks) + (swapped ? "_ij" : "") + "_" + l.engine + "_" + model_of(l), dt, -0.04);
      d.mpi_ranks = ranks;
      if (swapped) std::swap(d.atoms[0].id, d.atoms[1].id), std::swap(d.atoms[0], d.atoms[1]);  // id 1 on the right
      d.body += twist(0.5 * w_rel, +1, Nq, -0.04 - q.a, -0.04 + q.a, swapped ? "a2" : "a1", swapped ? "a1" : "a2");
      d.body += "fix carry all move rotate 0 " + fmt(L, 12) + " 0 0 0 1 " + fmt(2 * kPi * L / v, 12) + "\nrun " + std::to_string(Nm) +
                "\nunfix carry\n";
      const std::vector<Frame> fr = run_deck(l, p, d, work);
      const int left = swapped ? 1 : 0, right = 1 - left;
      double q0 = NAN;
      for (const Frame& fm : fr)
        if (fm.step == Nq) q0 = fm.atoms[left][Col::TX];
      if (!std::isfinite(q0) || q0 == 0) throw std::runtime_error("no loaded twist torque at step " + std::to_string(Nq));
      double dev = 0, ratio_min = INFINITY;
      long flipped = 0;
      for (const Frame& fm : fr) {
        if (fm.step < Nq) continue;
        const double a = fm.atoms[left][Col::TX], b = fm.atoms[right][Col::TX];
        dev = std::max({dev, std::abs(a + b) / std::abs(q0), std::abs(a - q0) / std::abs(q0)});
        ratio_min = std::min(ratio_min, b / -q0);
        if (b / -q0 < 0) ++flipped;
      }
      const double end = fr.back().atoms[right][Col::TX] / -q0;
      worst = std::max(worst, dev);
      const std::string which = ranks == 2 ? "mpirun -np 2, across the processor boundary" : (swapped ? "one rank, atom order swapped" : "one rank");
      rec.add("frozen twist torque while carried, " + which + ": max |q_L + q_R|, |q_L − q_L0| over |q_L0|", dev, 0.0, dev, "-",
              pass_fail(dev <= 1e-6),
              "the left atom's twist torque q_L·n must stay q_L0 = " + fmt(q0, 4) + " N·m and the right one's −q_L0; at the end q_R/(−q_L0) = " +
                  fmt(end, 4) + ", smallest q_R/(−q_L0) " + fmt(ratio_min, 4) + ", steps with q_R of the wrong sign: " +
                  std::to_string(flipped) + " of " + std::to_string(Nm) + " (−1: the history taken across the swap with a sign); tol 1e-6");
      note += which + ": " + fmt(dev, 3) + ", smallest q_R/(−q_L0) " + fmt(ratio_min, 3) + " (" + std::to_string(flipped) + " steps flipped); ";
    }
  }
  rec.add("worst deviation of the frozen twist torques (one rank, swapped order, two ranks)", worst, 0.0, worst, "-",
          pass_fail(worst <= 1e-6), note, true);
}

}  // namespace

bool run_twisting_protocol(const EngineLaw& l, const std::string& protocol, const std::string& work, const CurveWriter& cw,
                           std::vector<VerdictRecord>& out) {
  if (protocol == "hysteresis") twist_hysteresis(l, work, cw, out);
  else if (protocol == "objectivity") twist_objectivity(l, work, out);
  else if (protocol == "swap") twist_swap(l, work, out);
  else return false;
  return true;
}

}  // namespace rollbench::verification::engines
