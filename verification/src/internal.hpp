// rollbench — battery internals: the reference contact, the per-law data table, the generic
// visit of a law into a full ContactModel, record and curve helpers.
// Units: SI.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "rollbench/laws/contact_model.hpp"
#include "rollbench/singlecontact/two_particle.hpp"
#include "rollbench/verification/battery.hpp"
#include "rollbench/util/constants.hpp"
#include "rollbench/util/particle.hpp"

namespace rollbench::verification {

// The reference contact of docs/battery.md §0: a glass-like sphere on a wall.
struct Reference {
  double R = 0.01;        // m
  double rho = 2500;      // kg/m³
  double k_n = 1e4;       // N/m
  double g = 9.81;        // m/s²
  double mu = 0.5;        // sliding friction
  double mu_r = 0.1;      // nominal rolling friction the law table encodes (a user's law: measured, M_max/(a F_n))
  double v0 = 1.0;        // m/s
  double k_t_set = NAN;   // N/m; NaN: 2/7 k_n
  double e = 0.5;         // normal restitution of the dynamic runs (ball on plane, sphere–sphere)
  double dt_ball = NAN;   // s, Δt of the ball-on-plane runs; NaN: t_c/50
  // equal normal and tangential frequencies (sphere) unless set
  double k_t() const { return std::isnan(k_t_set) ? 2.0 / 7.0 * k_n : k_t_set; }
  double mass() const { return particle_mass_inertia(3, R, rho).mass; }
  double delta0() const { return mass() * g / k_n; }
  double a() const { return R - delta0(); }
  double F_n() const { return k_n * delta0(); }
  // EPSD worked example: k_r = c k_n μ_r² R*², M_m = μ_r R* F_n, θ_y = M_m/k_r
  double theta_ref() const { return mu_r * a() * F_n() / (2.25 * k_n * mu_r * mu_r * a() * a()); }
  double M_ref() const { return mu_r * a() * F_n(); }
  double t_contact() const { return kPi * std::sqrt(mass() / k_n); }
  double ball_dt() const { return std::isnan(dt_ball) ? t_contact() / 50.0 : dt_ball; }
};

// The reference contact every protocol reads: docs/battery.md §0's, or a user's contact
// (`rollbench verify --params`) while a ReferenceScope is alive. The battery is single-threaded.
const Reference& ref();
class ReferenceScope {
 public:
  explicit ReferenceScope(const Reference& r);
  ~ReferenceScope();
  ReferenceScope(const ReferenceScope&) = delete;
  ReferenceScope& operator=(const ReferenceScope&) = delete;

 private:
  Reference r_;
  const Reference* previous_;
};

// One row of the per-law data table (law_table.cpp).
struct LawSetup {
  std::string_view law;
  LawKind kind = LawKind::rolling;
  Response response = Response::free;  // the law's trait (traits.hpp)
  std::map<std::string, double> params;  // quasi-static set: dashpots off, matched to the reference contact
  std::map<std::string, double> damped;  // added for the ball-on-plane runs (rolling dashpot on)
  // docs/laws.md §6 expectations, per protocol ("pass"/"fail"; missing: none stated)
  std::map<std::string, std::string> expected;
};

const LawSetup* find_setup(std::string_view law, LawKind kind);

// A law the battery runs: its registry variant built with the table's parameters.
struct LawCase {
  std::string name;
  LawKind kind = LawKind::rolling;
  const LawSetup* setup = nullptr;  // the law's data, from its traits (never null once built)
  RollingLaw rolling;
  TwistingLaw twisting;
  RollingLaw rolling_damped;
  TwistingLaw twisting_damped;
  std::string build_error;  // non-empty: the table's parameters were rejected by the law
  Response response() const { return setup->response; }
  std::string expected(const std::string& protocol) const {
    if (!setup) return "";
    auto it = setup->expected.find(protocol);
    return it == setup->expected.end() ? "" : it->second;
  }
  // the parameters the law was built with (the table's, or a user's)
  std::map<std::string, double> param_values;
  const std::map<std::string, double>& params() const { return param_values; }
};

std::vector<LawCase> build_cases(const std::vector<std::string>& names);
// The user's law of `verify --params` with the user's parameters (quasi-static and ball runs
// alike: the user's damping is the user's); its expectations are the law's traits' (find_setup).
LawCase build_user_case(const UserCase& user);

// The reference normal and tangential laws (linear spring–dashpot, Coulomb slider).
struct ContactChoice {
  double k_n = ref().k_n;
  double e = 1.0;   // restitution (1: no normal dashpot)
  double k_t = ref().k_t();
  double mu = ref().mu;
  double gamma_t = 0.0;  // tangential dashpot, kg/s
};

inline LinearSpringDashpot make_normal(const ContactChoice& c) {
  LinearSpringDashpot::Params p;
  p.k_n = c.k_n;
  p.e = c.e;
  return LinearSpringDashpot(p);
}
inline TangentialSpringDashpotSlider make_tangential(const ContactChoice& c) {
  TangentialSpringDashpotSlider::Params p;
  p.k_t = c.k_t;
  p.gamma_t = c.gamma_t;
  p.mu_s = c.mu;
  p.mu_d = c.mu;
  return TangentialSpringDashpotSlider(p);
}

// The law of `lc` as a full ContactModel with the reference normal and tangential laws, and
// "none" in the other torque channel; f(model) is called once with the concrete type. One
// std::visit over the registry variant: every registered law of the kind takes part.
template <class N, class F>
void visit_case_with(const LawCase& lc, const N& normal, const ContactChoice& c, bool damped, F&& f) {
  const auto tang = make_tangential(c);
  if (lc.kind == LawKind::rolling) {
    std::visit(
        [&](const auto& r) {
          using M = ContactModel<N, TangentialSpringDashpotSlider, std::decay_t<decltype(r)>, NoTwisting>;
          f(M{normal, tang, r, NoTwisting{}});
        },
        damped ? lc.rolling_damped : lc.rolling);
  } else {
    std::visit(
        [&](const auto& w) {
          using M = ContactModel<N, TangentialSpringDashpotSlider, NoRolling, std::decay_t<decltype(w)>>;
          f(M{normal, tang, NoRolling{}, w});
        },
        damped ? lc.twisting_damped : lc.twisting);
  }
}
template <class F>
void visit_case(const LawCase& lc, const ContactChoice& c, bool damped, F&& f) {
  visit_case_with(lc, make_normal(c), c, damped, std::forward<F>(f));
}

// Where a law's torque is read: the rolling or the twisting channel of a sample.
inline Vec3 law_torque_i(const LawCase& lc, const singlecontact::PairSample& s) {
  return lc.kind == LawKind::rolling ? s.roll_i : s.twist_i;
}
inline Vec3 law_torque_j(const LawCase& lc, const singlecontact::PairSample& s) {
  return lc.kind == LawKind::rolling ? s.roll_j : s.twist_j;
}
inline double law_max(const LawCase& lc, const singlecontact::PairSample& s) {
  return lc.kind == LawKind::rolling ? s.max_roll : s.max_twist;
}

// What the probe measures of a law at the reference contact (sphere on the wall, static
// overlap, relative rotation about an axis ⊥ n for rolling laws, about n for twisting laws).
struct Probe {
  double M_max = 0;   // TorqueOutput.max_torque, N·m (∞ if unbounded)
  double k_ang = 0;   // initial slope |ΔM|/Δθ of a slow first increment, N·m/rad
  double c_ang = 0;   // |M|/ω of the same increment, N·m·s/rad
  double theta_y = 0; // M_max/k_ang for elastic–plastic laws, else the reference θ_y
  double torque_scale = 0;  // M_max if finite, else the reference M_m
};
Probe probe_law(const LawCase& lc);

// The contact of a user's file (user_case.cpp) as the battery's reference; its μ_r is the
// nominal 0.1 until the law has been probed (user_contact).
Reference user_reference(const UserCase& u);
// The user's contact with μ_r = the law's measured maximum torque at the wall / (a F_n) (a
// rolling law with a finite limit; otherwise the nominal μ_r, which then only sets the
// amplitude basis of the loops), and that probe.
struct UserContact {
  Reference ref;
  Probe probe;
  bool mu_r_measured = false;
};
UserContact user_contact(const UserCase& u, const LawCase& lc);

// Residual motion of a body that should be at rest, measured at Δt and Δt/2 (docs/battery.md §B):
// chatter of a law without a static state scales with Δt (RMS ratio ≈ 2); an elastic law without
// a dashpot rocks about its static state with an amplitude independent of Δt (ratio ≈ 1) and
// the window-mean position does not travel (a body rolling steadily drifts by ½ of its RMS speed
// × the window, rocking by far less); a damped one comes to rest.
enum class Rest { at_rest, elastic_rocking, chatter };
// rms0, rms1: RMS spin at Δt and Δt/2 (rad/s); creep: drift of the window-mean position between
// the window's halves at Δt (m); travel: RMS spin × lever × window, what a steady roll would drift (m).
inline Rest classify_rest(double rms0, double rms1, double creep, double travel, double rms_tol, double creep_tol) {
  if (rms0 <= rms_tol && creep <= creep_tol) return Rest::at_rest;
  const double q = rms1 > 0 ? rms0 / rms1 : NAN;
  if (std::isfinite(q) && std::abs(q - 1.0) <= 0.1 && creep <= 0.1 * travel) return Rest::elastic_rocking;
  return Rest::chatter;
}
inline const char* rest_name(Rest r) {
  return r == Rest::at_rest           ? "comes to rest"
         : r == Rest::elastic_rocking ? "rocks elastically about a static state (no dashpot; amplitude independent of Δt)"
                                      : "chatters or creeps (Δt-dependent)";
}

// ---------------------------------------------------------------------------------------------
// Sphere–sphere closed forms (protocols_ss.cpp). A pair of spheres at a fixed overlap, and a
// relative rolling rotation θ_rel about an axis ⊥ n imposed with a given split between the two
// spins. What a law does then follows from its equations (docs/laws.md §4, the law's header) and
// from how the motion splits θ_rel; the battery derives it here, by hand, from the law's
// parameters, and the protocols compare the measurement with it.
// PairPoint (a pair at a fixed overlap) and PairMotion (how a motion splits ω_rel) are
// traits.hpp's: each rolling law's `loop_form` reads them.
// gears: centres fixed, the contact does not slide (a_i ω_i + a_j ω_j = 0)
PairMotion motion_gears(const PairPoint& p);
// i spins about its centre, j held, centres fixed: the contact slides, v_t = −a_i ω_i × n
PairMotion motion_i_spins(const PairPoint& p);
// i rolls without sliding round a fixed j (j neither moves nor spins)
PairMotion motion_i_rolls_round_j(const PairPoint& p);

// The law's own closed form for the motion (its trait `loop_form`), with the amplitude basis
// θ_y0 of the matched springs where the law has no yield rotation of its own.
using PairLawForm = LoopForm;
PairLawForm pair_law_form(const LawCase& lc, const PairPoint& p, const PairMotion& m);

// A protocol's collected records; `add` fills the common fields.
struct Recorder {
  const LawCase* lc = nullptr;
  std::string protocol;
  std::vector<VerdictRecord>* out = nullptr;
  VerdictRecord& add(const std::string& figure, double value, double reference, double error, const std::string& unit,
                     const std::string& verdict, const std::string& note, bool headline = false) {
    VerdictRecord r;
    r.law = lc ? lc->name : "(kinematics)";
    r.kind = lc ? (lc->kind == LawKind::rolling ? "rolling" : "twisting") : "kinematics";
    r.protocol = protocol;
    r.figure = figure;
    r.value = value;
    r.reference = reference;
    r.error = error;
    r.unit = unit;
    r.verdict = verdict;
    r.expected = lc ? lc->expected(protocol) : "";
    r.note = note;
    r.headline = headline;
    out->push_back(r);
    return out->back();
  }
  void not_applicable(const std::string& why) {
    add("not applicable", NAN, NAN, NAN, "", "info",
        "law '" + (lc ? lc->name : std::string()) + "', protocol '" + protocol + "': " + why, true);
  }
};

inline const char* pass_fail(bool ok) { return ok ? "pass" : "fail"; }
std::string fmt(double v, int digits = 4);

// Curve CSV output (for plots): header line then rows; written to curve_dir/name via a temp file.
class CurveWriter {
 public:
  explicit CurveWriter(std::string dir) : dir_(std::move(dir)) {}
  bool enabled() const { return !dir_.empty(); }
  void write(const std::string& name, const std::string& header, const std::vector<std::vector<double>>& rows) const;

 private:
  std::string dir_;
};

// Scale a law's parameter map by lengths ×λ, masses ×λ³ (time unchanged), from each field's unit.
// Returns false (and names the field) when a unit cannot be parsed.
bool scaled_params(const LawCase& lc, double lambda, std::map<std::string, double>& out, std::string& why);

// Protocol entry points (one translation unit each group).
void run_pair_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                       std::vector<VerdictRecord>& out);  // objectivity, discrimination, swap, unit_scaling, lever_arm
void run_cycle_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                        std::vector<VerdictRecord>& out);  // rate_kinematic, rate_dynamic, hysteresis, normal_cycling, energy
void run_ball_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                       std::vector<VerdictRecord>& out);  // ball_stop, ball_slide_roll, viscous_decay, incline_hold, chatter, convergence
void run_kinematics_table(const CurveWriter& cw, std::vector<VerdictRecord>& out);  // A2 reference table
void run_ss_protocol(const std::string& protocol, const LawCase& lc, const CurveWriter& cw,
                     std::vector<VerdictRecord>& out);  // hysteresis_ss, energy_ss, incline_hold_ss, chatter_ss, free_pair_ss

}  // namespace rollbench::verification
