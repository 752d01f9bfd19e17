// rollbench — what a rolling or twisting law's equations say about it, as typed static data
// that generic code reads: the battery's expected verdicts, the strength matching of the battery
// and of the sweep, the angular stiffness of the time-step estimate, the seed paper's label.
//
// Every rolling and twisting law declares, in its own header (checked by `TorqueLawTraits`
// below, a compile error when one is missing):
//   static constexpr std::string_view label;       // "M1".."M5" (seed 000's Models), or ""
//   static constexpr Expectation expected{...};    // its expected verdicts, as properties
//   static constexpr LimitForce limit_force;       // the normal force its limit is taken from
//   static Params with_strength(const StrengthTarget&);   // parameters for a given strength
//   double angular_stiffness(const ReferenceContact&) const;  // dM/dθ at a contact, N·m/rad
// and every rolling law (`RollingLawTraits`) its response to an imposed relative rotation of a
// pair, from its equations (the closed form the battery's sphere–sphere protocols compare with):
//   LoopForm loop_form(const PairPoint&, const PairMotion&) const;
// and the engine laws it computes (an empty list for most; `for_engine` when not empty):
//   static constexpr std::array<EngineCounterpart, N> engine_counterparts;
//   static Params for_engine(const EngineRolling&);
// and every twisting law (`TwistingLawTraits`) the same two, for_engine taking EngineTwisting;
// so that adding a law is its header and one registry entry: nothing outside them names it.
// Every normal law (`NormalLawTraits`) sets itself up for a reference contact:
//   static Params with_stiffness(const NormalTarget&);      // parameters for a given stiffness
//
// Units: SI (m, kg, s, N, rad).
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace rollbench {

// For which contacts a pair in rigid-body rotation feels no torque (objectivity).
enum class Objectivity {
  always,       // every pair and a wall
  equal_radii,  // only pairs of equal radii (a wall is not one)
  never,        // a rigidly rotating pair is braked
};

// For which contacts the law creates no energy (the work done on it ≥ the energy it stores).
enum class Passivity {
  always,                 // every pair and a wall
  not_for_unequal_pairs,  // a wall and equal radii only: a pair of unequal radii can be fed energy
};

// What closed form the law's cyclic loop and its ball-on-plane motion have.
enum class Response {
  free,             // no torque
  constant_torque,  // a torque of fixed magnitude against the spin: rectangle loop 4 M θ_a
  viscous,          // a torque ∝ spin: loop 4 c θ̇ θ_a at a constant rate
  capped_viscous,   // ∝ spin below a cap, the cap above: loop 4 min(M, c θ̇) θ_a
  elastic_plastic,  // spring and slider: parallelogram 4 M (θ_a − θ_y)
};

// Which normal force a law's torque limit (or viscous coefficient) is proportional to. A law with
// a switch `use_elastic_force` states its default (the total force).
enum class LimitForce {
  none,     // no limit (no torque)
  total,    // |F_n|, elastic and damping
  elastic,  // |F_n^el|
  limit,    // F_n^lim = F_n^el + adhesion (the spring–dashpot–sliders, like Coulomb's)
};
inline const char* to_string(LimitForce f) {
  switch (f) {
    case LimitForce::none: return "-";
    case LimitForce::total: return "total";
    case LimitForce::elastic: return "elastic";
    case LimitForce::limit: return "elastic+cohesion (F_lim)";
  }
  return "";
}

// The law's expected verdicts, stated as the properties the battery's protocols test. Every
// field must be given (no defaults): a law that forgets one does not compile.
struct Expectation {
  Objectivity objective;
  bool static_state;  // holds a body at rest under a load below its limit, without chatter
  Response response;
  Passivity passive;
  constexpr Expectation(Objectivity objective_, bool static_state_, Response response_, Passivity passive_)
      : objective(objective_), static_state(static_state_), response(response_), passive(passive_) {}
};

// The contact at which a law's strength is set, and its angular stiffness read.
struct ReferenceContact {
  double R_i = 0;      // radius of body i, m
  double R_j = INFINITY;  // radius of body j, m (∞: a wall)
  double a_i = 0;      // lever arm of i (centre to contact point), m
  double R_star = 0;   // R* = a_i a_j/(a_i + a_j) (wall: a_i), m
  double F_n = 0;      // normal force, N
  double k_n = 0;      // tangent normal stiffness dF_n/dδ, N/m
  double delta = 0;    // overlap, m
  double I_r = 0;      // rolling inertia [1/(I_i + m_i a_i²) + 1/(I_j + m_j a_j²)]⁻¹, kg·m²
  int dimension = 3;   // 2 (disks) or 3 (spheres)
  // r = 2 R_i R_j/(R_i + R_j) of Iwashita & Oda (1998); a wall: 2 R_i
  double r_io() const { return std::isinf(R_j) ? 2.0 * R_i : 2.0 * R_i * R_j / (R_i + R_j); }
};

// The strength every law is matched to at `contact` (the battery: a ball on a wall; the sweep:
// two disks of the mean radius). A law sets its parameters so that its maximum rolling torque
// there is M_m = mu_r R* F_n (whatever its own lever arm), its angular stiffness is k_r R*² if
// its stiffness is a free parameter (a law whose source defines the stiffness keeps that
// definition, said in its header), and its rolling mode has damping ratio zeta.
struct StrengthTarget {
  double mu_r = 0;     // maximum torque / (R* F_n), −
  double k_r = 0;      // angular stiffness / R*² (the pseudo-force stiffness of a rolling spring), N/m
  double zeta = 0;     // damping ratio of the rolling mode, − (0: dashpots off)
  double omega_c = 0;  // spin at which a viscous law's torque reaches M_m, rad/s
  double mu = 0;       // sliding friction coefficient of the contact (a twist law that uses it), −
  double k_t = 0;      // tangential stiffness of the contact, N/m
  ReferenceContact contact;
  double M_m() const { return mu_r * contact.R_star * contact.F_n; }
  // damping coefficient of a torque spring of angular stiffness k on the rolling inertia
  double dashpot(double k_angular) const { return zeta * 2.0 * std::sqrt(k_angular * contact.I_r); }
};

// A pair of bodies at a fixed overlap (the battery's sphere–sphere protocols).
struct PairPoint {
  double R_i = 0, R_j = 0;  // radii, m
  double delta = 0;         // overlap, m
  double F_n = 0;           // total normal force, N
  double F_el = 0;          // elastic normal force, N
  double F_lim = 0;         // F_n^lim (elastic force + adhesion), N
  double k_n = 0;           // tangent normal stiffness, N/m
  double a_i() const { return R_i - 0.5 * delta; }
  double a_j() const { return R_j - 0.5 * delta; }
  double R_star() const { return a_i() * a_j() / (a_i() + a_j()); }
};

// How a motion splits the relative rotation rate ω_rel (axis ⊥ n) between the bodies, and the
// rolling velocities it gives, in units of Luding's |v_r^L| = R* |ω_rel|.
struct PairMotion {
  std::string name;     // "gears", "i spins", "i rolls round j"
  double s_i = 1;       // |ω_i|/|ω_rel|
  double s_j = 0;       // |ω_j|/|ω_rel| (ω_j opposite to ω_i when both are non-zero)
  double kappa_kb = 1;  // |v_r^KB|/|v_r^L| (v_r^KB parallel to v_r^L)
  double kappa_cp = 1;  // |v_r^CP|/|v_r^L|
};

// A law's response to that motion, from its equations: what the battery compares with.
struct LoopForm {
  std::optional<Response> response;  // empty: no closed form for these parameters
  double M_conj = NAN;    // torque conjugate to θ_rel at the limit, power/|ω_rel|, N·m
  double theta_y = NAN;   // elastic relative rotation from unloaded to the limit, rad
  double theta_y0 = NAN;  // the same for a spring driven by v_r^L (the amplitude basis), rad
  double c_conj = NAN;    // viscous: power/|ω_rel|², N·m·s/rad
  double M_i_cap = NAN;   // the largest |torque on i| (what holds i on a support), N·m
  double k_i = NAN;       // stick stiffness of the torque on i against θ_rel, N·m/rad
  double k_slip = 0;      // stick response of |q_i| to a sliding displacement of the contact, N·m/m
  std::string form;       // the closed form in words
  // Work done on the law per cycle of a triangle wave θ_rel ∈ [−θ_a, θ_a] at |θ̇| = rate.
  double loop_work(double theta_a, double rate) const {
    if (!response) return NAN;
    switch (*response) {
      case Response::free: return 0.0;
      case Response::constant_torque: return 4.0 * M_conj * theta_a;
      case Response::viscous: return 4.0 * c_conj * rate * theta_a;
      case Response::capped_viscous: return 4.0 * (M_conj < c_conj * rate ? M_conj : c_conj * rate) * theta_a;
      case Response::elastic_plastic: return 4.0 * M_conj * (theta_a > theta_y ? theta_a - theta_y : 0.0);
    }
    return NAN;
  }
};

// An established engine's rolling law in the common terms its input gives (the race,
// benchmarks/race/race.py): the limit of its torque and its rolling stiffness.
struct EngineRolling {
  double mu_r = 0;  // the engine's torque limit is mu_r R* |F_n|, −
  double k_r = 0;   // its rolling stiffness as a pseudo-force stiffness (angular stiffness k_r R*²), N/m
  double k_n = 0;   // the contact's normal stiffness, N/m (for a law whose stiffness is a multiple of it)
  std::string_view keyword = {};  // which of the law's engine_counterparts (empty: the first)
  double eta_r = 0;  // the engine's rolling viscous damping ratio (LIGGGHTS coefficientRollingViscousDamping), −
  double c = 2.25;   // the engine's stiffness prefactor k_r = c k_n μ_r² R*² (LIGGGHTS property rollingStiffness), −
  double gamma_r = 0;  // its rolling dashpot as a pseudo-force coefficient (LAMMPS gamma_roll), N·s/m
};
// An established engine's twisting law in the common terms of its input (LAMMPS pair granular
// `twisting sds k_tw γ_tw μ_tw`: M = −k_tw θ_tw − γ_tw ω_rel·n, |M| ≤ μ_tw |F_n|; `twisting
// marshall`: the same built from the tangential model's k_t, γ_t, μ_t and the contact radius).
struct EngineTwisting {
  double k_tw = 0;      // angular twisting stiffness, N·m/rad
  double gamma_tw = 0;  // angular twisting dashpot, N·m·s/rad
  double mu_tw = 0;     // torque limit μ_tw |F_n|, m
  double R_star = 0;    // the contact's reduced radius R_i R_j/(R_i + R_j), m
  double k_t = 0, gamma_t = 0, mu_t = 0;  // the tangential model's stiffness N/m, dashpot kg/s, friction −
  std::string_view keyword = {};  // which of the law's engine_counterparts (empty: the first)
};
// The engines' linear normal law, F_n = k_n δ + g m_eff dδ/dt (LAMMPS `hooke k_n g damping
// mass_velocity`, LIGGGHTS `model hooke/stiffness` kn, gamman): a damping proportional to the pair's
// reduced mass, matched at the reference pair of reduced mass m_eff (`rollbench export`).
struct EngineNormal {
  double k_n = 0;    // N/m
  double g = 0;      // mass-proportional damping, 1/s
  double m_eff = 0;  // reduced mass of the pair the damping is matched at, kg (the context)
};
// The engines' tangential spring–dashpot–Coulomb slider (LAMMPS `tangential linear_history`,
// LIGGGHTS `tangential history`): one friction coefficient.
struct EngineTangential {
  double k_t = 0;      // N/m
  double gamma_t = 0;  // tangential dashpot at the reference pair, kg/s
  double mu = 0;       // Coulomb coefficient, −
};
// Export of a case (`rollbench export`): a law with engine counterparts also states the engine's
// inputs for its parameters, the inverse of for_engine:
//   static Inputs engine_inputs(const Params&, Inputs context);  // context: the contact fields
//   (k_n of EngineRolling, m_eff of EngineNormal) filled in, the law's fields returned;
// the registry checks for_engine(engine_inputs(p)) == p, so a parameter the engine cannot hold is
// an error naming it and the nearest value the engine can express (registry `engine_inputs_for`).
// An engine law that a rollbench law computes (the same torque for the same motion, up to what
// the law's header says differs): the race compares the engine with this law, set up by the
// law's `for_engine`.
struct EngineCounterpart {
  std::string_view engine;   // "lammps" | "liggghts"
  std::string_view keyword;  // the engine input that selects the law, e.g. "rolling sds"
};

// The contact a normal law is set up for (the battery: a ball resting on a wall at the reference
// overlap; the sweep: two particles of the mean radius at the mean contact force). A law sets its
// parameters so that its elastic force at the overlap `delta` is k_n·delta (k_n is the secant
// stiffness there: the loading branch of an elasto-plastic law, (4/3) E* sqrt(R δ) for Hertz),
// and its dashpot gives the normal restitution `restitution` to a pair of effective mass m_eff
// (1: no dashpot). An elasto-plastic law takes its plastic stiffness and depth from the last two
// fields; an elastic law has no plastic branch and ignores them.
struct NormalTarget {
  double k_n = 0;            // secant stiffness at the reference overlap, N/m (2D: N/m per m of depth)
  double delta = 0;          // reference overlap, m
  double R_eff = 0;          // effective radius of curvature R_i R_j/(R_i + R_j) (wall: R_i), m
  double m_eff = 0;          // effective mass m_i m_j/(m_i + m_j) (wall: m_i), kg
  double restitution = 1;    // coefficient of normal restitution, − (1: dashpot off)
  double plastic_ratio = 5;  // unloading/loading stiffness at full plasticity, − (Luding 2008: up to 5)
  double plastic_depth = 0.05;  // plastic flow depth relative to 2 R_eff, −
};

// Every normal law of the registry states how it is set up for a target (a compile error when
// it is missing).
template <class Law>
concept NormalLawTraits = requires(const NormalTarget& t) {
  { Law::with_stiffness(t) } -> std::same_as<typename Law::Params>;
};

// The traits above, required of every rolling and twisting law of the registry.
template <class Law>
concept TorqueLawTraits = requires(const Law& law, const StrengthTarget& t, const ReferenceContact& c) {
  { Law::label } -> std::convertible_to<std::string_view>;
  { Law::expected } -> std::convertible_to<Expectation>;
  { Law::limit_force } -> std::convertible_to<LimitForce>;
  { Law::with_strength(t) } -> std::same_as<typename Law::Params>;
  { law.angular_stiffness(c) } -> std::same_as<double>;
};

template <class Law>
concept RollingLawTraits = TorqueLawTraits<Law> && requires(const Law& law, const PairPoint& p, const PairMotion& m) {
  { law.loop_form(p, m) } -> std::same_as<LoopForm>;
  requires std::same_as<typename std::remove_cvref_t<decltype(Law::engine_counterparts)>::value_type, EngineCounterpart>;
  requires Law::engine_counterparts.size() == 0 || requires(const EngineRolling& e, const typename Law::Params& p) {
    { Law::for_engine(e) } -> std::same_as<typename Law::Params>;
    { Law::engine_inputs(p, e) } -> std::same_as<EngineRolling>;
  };
};

template <class Law>
concept TwistingLawTraits = TorqueLawTraits<Law> && requires {
  requires std::same_as<typename std::remove_cvref_t<decltype(Law::engine_counterparts)>::value_type, EngineCounterpart>;
  requires Law::engine_counterparts.size() == 0 || requires(const EngineTwisting& e) {
    { Law::for_engine(e) } -> std::same_as<typename Law::Params>;
  };
};

}  // namespace rollbench
