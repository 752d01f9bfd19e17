// rollbench — the battery's per-law data, read from each law's traits (traits.hpp): the
// parameters matched to the reference contact (`with_strength`) and the expectation of each
// protocol derived from the law's stated properties (`expected`). No law is named here.
//
// Matching (reference contact of docs/battery.md: R = 0.01 m, a sphere on a wall, F_n = m g,
// μ_r = 0.1): every law is given the same maximum torque M_m = μ_r R* F_n (R* = a, the lever of
// the sphere on the wall), whatever its own lever arm; every law whose stiffness is a free
// parameter the angular stiffness of the EPSD worked example, k_r R*² = 2.25 k_n μ_r² R*²; a
// law whose source fixes its stiffness (EPSD, Iwashita–Oda, Marshall) keeps it (its header says
// so), and the battery measures θ_y. Viscous laws reach M_m at the ball's initial spin
// ω_c = v0/R. The ball-on-plane runs add a rolling dashpot of damping ratio 0.3 (laws with one).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "internal.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::verification {

namespace {
const Reference kBatteryReference{};
const Reference* active_reference = &kBatteryReference;
}  // namespace

const Reference& ref() { return *active_reference; }
ReferenceScope::ReferenceScope(const Reference& r) : r_(r), previous_(active_reference) { active_reference = &r_; }
ReferenceScope::~ReferenceScope() { active_reference = previous_; }

namespace {

// Rolling pseudo-force stiffness whose angular stiffness k_r R*² is the EPSD worked example's.
// k_r R*² = 2.25 k_n μ_r² R*²  ⇒  k_r = 2.25 k_n μ_r²
double matched_k_r() { return 2.25 * ref().k_n * ref().mu_r * ref().mu_r; }

// The reference contact as a strength target (traits.hpp).
StrengthTarget battery_target(double zeta) {
  const Reference& r = ref();
  StrengthTarget t;
  t.mu_r = r.mu_r;
  t.k_r = matched_k_r();
  t.zeta = zeta;
  t.omega_c = r.v0 / r.R;
  t.mu = r.mu;
  t.k_t = r.k_t();
  ReferenceContact& c = t.contact;
  c.R_i = r.R;
  c.R_j = INFINITY;
  c.a_i = c.R_star = r.a();
  c.F_n = r.F_n();
  c.k_n = r.k_n;
  c.delta = r.delta0();
  // sphere on a wall: I_r = I_i + m a² (kinematics.hpp)
  c.I_r = 0.4 * r.mass() * r.R * r.R + r.mass() * r.a() * r.a();
  c.dimension = 3;
  return t;
}

using Exp = std::map<std::string, std::string>;

// The protocols' expectations from a law's stated properties (docs/laws.md, expected verdicts):
// objective → objectivity (a pair turning rigidly, on a wall: only `always` passes); rate
// independent (dashpots off) → rate_kinematic (a constant torque gives the same rectangle, a
// viscous one does not; a capped viscous one depends on the rate against ω_c: not stated) and
// rate_dynamic (without a static state the response depends on rate and Δt); static state →
// incline_hold, chatter and their sphere–sphere variants; every loop has its closed form
// (hysteresis, hysteresis_ss); a free pair must end turning rigidly at rest relative to itself
// (free_pair_ss: objective and a static state); a constant torque stops a ball at the closed-
// form time and distance (ball_stop, ball_slide_roll), a viscous one never (viscous_decay
// instead). Every law: no energy created on a wall (normal_cycling, energy) and, if passive for
// every pair, in the sphere–sphere ledger (energy_ss, equal and 1:3 radii); identical torques on
// an i↔j swap and exact unit scaling (a law not passive for unequal pairs: energy_ss unstated). Sphere–sphere and ball protocols
// are rolling protocols.
Exp derive_expectations(const Expectation& e, LawKind kind) {
  Exp x{{"swap", "pass"}, {"unit_scaling", "pass"}, {"normal_cycling", "pass"}, {"energy", "pass"}};
  // on a wall every law is passive; the sphere–sphere ledger runs a 1:3 pair too, where a law
  // that is not passive for unequal pairs may or may not be fed energy by that motion: unstated
  if (e.passive == Passivity::always) x["energy_ss"] = "pass";
  if (e.response == Response::free) return x;
  x["objectivity"] = pass_fail(e.objective == Objectivity::always);
  if (e.response != Response::capped_viscous) x["rate_kinematic"] = pass_fail(e.response != Response::viscous);
  x["rate_dynamic"] = pass_fail(e.static_state);
  x["hysteresis"] = "pass";
  if (kind != LawKind::rolling) return x;
  for (const char* p : {"incline_hold", "chatter", "incline_hold_ss", "chatter_ss"}) x[p] = pass_fail(e.static_state);
  x["hysteresis_ss"] = "pass";
  x["free_pair_ss"] = pass_fail(e.objective == Objectivity::always && e.static_state);
  if (e.response == Response::constant_torque) {
    x["ball_stop"] = "pass";
    x["ball_slide_roll"] = "pass";
  }
  if (e.response == Response::viscous) {
    x["ball_stop"] = "fail";
    x["viscous_decay"] = "pass";
  }
  return x;
}

template <class Law>
LawSetup setup_of() {
  LawSetup s;
  s.law = Law::info.name;
  s.kind = Law::info.kind;
  s.response = Law::expected.response;
  s.params = params_to_map(Law::with_strength(battery_target(0.0)));
  const auto damped = params_to_map(Law::with_strength(battery_target(0.3)));
  for (const auto& [k, v] : damped)
    if (s.params.at(k) != v) s.damped[k] = v;
  s.expected = derive_expectations(Law::expected, Law::info.kind);
  return s;
}

template <class... L>
void add_setups(std::vector<LawSetup>& out, std::variant<L...>*) {
  (out.push_back(setup_of<L>()), ...);
}

std::vector<LawSetup> make_table() {
  std::vector<LawSetup> out;
  add_setups(out, static_cast<RollingLaw*>(nullptr));
  add_setups(out, static_cast<TwistingLaw*>(nullptr));
  return out;
}

}  // namespace

const LawSetup* find_setup(std::string_view law, LawKind kind) {
  // the table is the battery's reference contact's, whichever contact is active when it is first read
  static const std::vector<LawSetup> table = [] {
    const ReferenceScope battery{Reference{}};
    return make_table();
  }();
  for (const auto& s : table)
    if (s.law == law && s.kind == kind) return &s;
  return nullptr;
}

std::vector<LawCase> build_cases(const std::vector<std::string>& names) {
  std::vector<LawCase> out;
  auto add = [&](const std::string& n, LawKind kind) {
    LawCase lc;
    lc.name = n;
    lc.kind = kind;
    lc.setup = find_setup(n, kind);
    std::map<std::string, double> p = lc.setup ? lc.setup->params : std::map<std::string, double>{};
    lc.param_values = p;
    std::map<std::string, double> pd = p;
    if (lc.setup)
      for (const auto& [k, v] : lc.setup->damped) pd[k] = v;
    try {
      if (kind == LawKind::rolling) {
        lc.rolling = RollingLaws::make(n, p);
        lc.rolling_damped = RollingLaws::make(n, pd);
      } else {
        lc.twisting = TwistingLaws::make(n, p);
        lc.twisting_damped = TwistingLaws::make(n, pd);
      }
    } catch (const std::exception& e) {
      lc.build_error = e.what();
    }
    out.push_back(std::move(lc));
  };
  for (const auto& n : RollingLaws::names())
    if (names.empty() || std::find(names.begin(), names.end(), n) != names.end()) add(n, LawKind::rolling);
  for (const auto& n : TwistingLaws::names())
    if (names.empty() || std::find(names.begin(), names.end(), n) != names.end()) add(n, LawKind::twisting);
  return out;
}

LawCase build_user_case(const UserCase& user) {
  LawCase lc;
  lc.name = user.law;
  lc.kind = user.kind == "twisting" ? LawKind::twisting : LawKind::rolling;
  lc.setup = find_setup(lc.name, lc.kind);
  if (!lc.setup) throw std::invalid_argument(user.source + ": unknown " + user.kind + " law '" + user.law + "'");
  lc.param_values = user.params;
  // the user's parameters were validated when the file was read (read_user_case)
  if (lc.kind == LawKind::rolling) lc.rolling = lc.rolling_damped = RollingLaws::make(lc.name, lc.param_values);
  else lc.twisting = lc.twisting_damped = TwistingLaws::make(lc.name, lc.param_values);
  return lc;
}

Probe probe_law(const LawCase& lc) {
  using namespace singlecontact;
  Probe pr;
  const Reference& r = ref();
  const double dtheta = 1e-3 * r.theta_ref();
  const double dt = 1.0;
  const Vec3 n{0, 0, 1};
  const Vec3 axis = lc.kind == LawKind::rolling ? Vec3{0, 1, 0} : n;
  visit_case(lc, ContactChoice{}, false, [&](const auto& model) {
    PairConfig cfg;
    cfg.j_is_wall = true;
    cfg.wall_normal = n;
    PairDriver d(model, cfg);
    Body i = make_sphere({0, 0, r.R - r.delta0()}, r.R, r.rho);
    Body wall = make_wall();
    d.step(i, wall, 0.0, dt);
    const double w = dtheta / dt;
    i.w = w * axis;
    // rolling without slip: v = a ω × n (zero for a twist about n)
    i.v = r.a() * cross(i.w, n);
    i.x += dt * i.v;
    const PairSample s = d.step(i, wall, dt, dt);
    const double M = norm(law_torque_i(lc, s));
    pr.M_max = law_max(lc, s);
    pr.k_ang = M / dtheta;
    pr.c_ang = M / w;
  });
  pr.torque_scale = std::isfinite(pr.M_max) && pr.M_max > 0 ? pr.M_max : r.M_ref();
  if (lc.response() == Response::elastic_plastic && pr.k_ang > 0 && std::isfinite(pr.M_max))
    pr.theta_y = pr.M_max / pr.k_ang;
  else
    pr.theta_y = r.theta_ref();
  return pr;
}

// ---------------------------------------------------------------------------------------------
// Sphere–sphere closed forms. Kinematics of the three motions (docs/laws.md §1, §3), with ω_rel = w e
// (e ⊥ n), centres fixed unless stated, ṅ = 0:
//   gears: ω_i = a_j/(a_i + a_j) w e, ω_j = −a_i/(a_i + a_j) w e (v_t = 0);
//     v_r^L = R* w e×n; v_r^KB = ½(a_i ω_i − a_j ω_j)×n = v_r^L; v_r^CP = (a_i ω_i − a_j ω_j)×n = 2 v_r^L.
//   i spins, j held: ω_i = w e, ω_j = 0 (v_t = −a_i w e×n);
//     v_r^KB = ½ a_i w e×n = a_i/(2R*) v_r^L = (a_i + a_j)/(2 a_j) v_r^L; v_r^CP = a_i/R* v_r^L.
//   i rolls round a fixed j: ω_i = w e, i's centre on the circle of radius a_i + a_j, v_t = 0;
//     ṅ = a_i w/(a_i + a_j) e×n, v_r^KB = ½[a_i w − (a_i − a_j) a_i w/(a_i + a_j)] e×n = v_r^L;
//     v_r^CP = a_i w e×n = (a_i + a_j)/a_j v_r^L.
PairMotion motion_gears(const PairPoint& p) {
  const double ai = p.a_i(), aj = p.a_j();
  return {"gears", aj / (ai + aj), ai / (ai + aj), 1.0, 2.0};
}
PairMotion motion_i_spins(const PairPoint& p) {
  const double ai = p.a_i(), aj = p.a_j();
  return {"i spins", 1.0, 0.0, (ai + aj) / (2.0 * aj), (ai + aj) / aj};
}
PairMotion motion_i_rolls_round_j(const PairPoint& p) {
  const double ai = p.a_i(), aj = p.a_j();
  return {"i rolls round j", 1.0, 0.0, 1.0, (ai + aj) / aj};
}

PairLawForm pair_law_form(const LawCase& lc, const PairPoint& p, const PairMotion& m) {
  PairLawForm f;
  if (lc.kind == LawKind::rolling) f = std::visit([&](const auto& law) { return law.loop_form(p, m); }, lc.rolling);
  // the matched springs' yield rotation at this pair: the amplitude basis of laws without one
  if (std::isnan(f.theta_y0)) f.theta_y0 = p.F_lim / (2.25 * p.k_n * ref().mu_r * p.R_star());
  return f;
}

std::string fmt(double v, int digits) { return std::isnan(v) ? "-" : format_number(v, digits); }

void CurveWriter::write(const std::string& name, const std::string& header,
                        const std::vector<std::vector<double>>& rows) const {
  if (!enabled()) return;
  write_file_atomic(dir_ + "/" + name, [&](std::ostream& f) {
    f << header << "\n";
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < row.size(); ++c) f << (c ? "," : "") << format_number(row[c], kTableDigits);
      f << "\n";
    }
  });
}

namespace {
// Mass and length exponents of a unit string such as "N/m", "kg/s", "N*m*s/rad", "s/m", "Pa", "-".
bool unit_dims(const std::string& unit, int& M, int& L) {
  M = 0;
  L = 0;
  std::string u;  // the unit with "·" written as "*"
  for (std::size_t c = 0; c < unit.size(); ++c) {
    if (unit.compare(c, 2, "\xC2\xB7") == 0) {
      u += '*';
      ++c;
    } else {
      u += unit[c];
    }
  }
  if (u.empty() || u == "-") return true;
  int sign = 1;
  std::size_t pos = 0;
  while (pos < u.size()) {
    std::size_t end = u.find_first_of("*/", pos);
    std::string tok = u.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    int power = 1;
    if (auto c = tok.find('^'); c != std::string::npos) {
      power = std::stoi(tok.substr(c + 1));
      tok = tok.substr(0, c);
    } else if (tok.size() > 2 && tok.substr(tok.size() - 2) == "\xC2\xB2") {
      power = 2;
      tok.resize(tok.size() - 2);
    } else if (tok.size() > 2 && tok.substr(tok.size() - 2) == "\xC2\xB3") {
      power = 3;
      tok.resize(tok.size() - 2);
    }
    int m = 0, l = 0;
    if (tok == "kg") m = 1;
    else if (tok == "m") l = 1;
    else if (tok == "s" || tok == "rad" || tok == "1") {
    } else if (tok == "N") { m = 1; l = 1; }
    else if (tok == "Pa") { m = 1; l = -1; }
    else if (tok == "J" || tok == "W") { m = 1; l = 2; }
    else return false;
    M += sign * power * m;
    L += sign * power * l;
    if (end == std::string::npos) break;
    sign = u[end] == '/' ? -1 : sign;  // everything after the first '/' is in the denominator
    pos = end + 1;
  }
  return true;
}

template <class Cat>
bool scale_with(const LawCase& lc, double lambda, std::map<std::string, double>& out, std::string& why) {
  const auto descr = Cat::params_of(lc.name);
  out.clear();
  for (const auto& d : descr) {
    double v = d.default_value;
    if (auto it = lc.params().find(d.name); it != lc.params().end()) v = it->second;
    int M = 0, L = 0;
    if (!unit_dims(d.unit, M, L)) {
      why = "cannot read the unit '" + d.unit + "' of parameter '" + d.name + "'";
      return false;
    }
    if (d.range == "0 or 1") {
      out[d.name] = v;  // a switch
      continue;
    }
    out[d.name] = v * std::pow(lambda, 3 * M + L);
  }
  return true;
}
}  // namespace

bool scaled_params(const LawCase& lc, double lambda, std::map<std::string, double>& out, std::string& why) {
  return lc.kind == LawKind::rolling ? scale_with<RollingLaws>(lc, lambda, out, why)
                                     : scale_with<TwistingLaws>(lc, lambda, out, why);
}

}  // namespace rollbench::verification
