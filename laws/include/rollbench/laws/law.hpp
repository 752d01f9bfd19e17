// rollbench — what every law returns, and the shared spring–dashpot–slider element.
//
// A law is a small value type (docs/laws.md §5):
//   struct SomeLaw {
//     static constexpr LawInfo info{...};          // name, kind, source, equations, state, notes
//     (rolling and twisting laws: the traits of traits.hpp: label, expected, limit_force,
//      with_strength, angular_stiffness, loop_form)
//     struct Params { ...; static constexpr auto fields(); };  // SI units, validated once
//     struct State  { ... };                       // trivially copyable, zero at first touch
//     Params p;                                    // validated by the constructor
//     Output evaluate(const ContactKinematics&, [const NormalOutput&,] State&) const;
//   };
// The evaluation is `const`; its only side effect is on the State it is handed. Every output
// carries the power dissipated in the step and the energy stored after it, so that callers keep
// an exact energy ledger.
//
// Energy bookkeeping of the discrete slider (used by every spring–dashpot–slider below). The
// integrator (leapfrog: the law at step n+1 sees v_{n+½}, and ξ += v_{n+½} Δt is exactly the
// relative displacement of that step) transfers energy into a contact by the trapezoidal rule,
// ½(f_n + f_{n+1})·Δx (kinetic energy of the half-step velocities telescopes to that sum).
// The slider books its spring accordingly: on slip the dissipated energy is the mean spring
// force times the slip displacement, ½k(ξ_old + ξ_new)·(ξ_trial − ξ_new), with ξ_old the
// history at entry (in the current frame) and ξ_trial = ξ_old + vΔt; so that stored-energy
// change plus dissipation is exactly the trapezoidal work ½k(ξ_old + ξ_new)·vΔt of the spring,
// in stick and in slip (a step that reverses the spring, ξ_old·ξ_trial < 0, books the energy
// the reset removes: ≥ 0). The dashpot books γ|v|². (The earlier booking, the energy removed by
// the reset ½k(|ξ_trial|² − |ξ_new|²), exceeded the work by ½k|vΔt|² per sliding step: first
// order in Δt, 40–60 % of a sliding ball's loss at Δt = t_c/50, and it left every assembly's
// energy ledger open.) Rolling and torsion sliders, EPSD and Iwashita–Oda use the same rule.
//
// Written for vectorising compilers: the laws the solver's hot loop uses take both sides of a
// stick/slip or push/release decision and select (vec3.hpp `select`), instead of branching; and
// an aggregate returned by a function is held in a non-const local — GCC 12 does not scalarise a
// const aggregate initialised through a call's return slot ("store to a read-only decl"), which
// leaves the whole contact in memory and the loop scalar. A law reads and writes its State only
// as members of the State& it is handed (`const Vec3 q = s.q;` ... `s = {...}`), never through a
// reference to a member passed on to a helper (`helper(s.q)` with `const Vec3&`): once the solver
// inlines the contact, a member reached through such a reference becomes an access at "state
// pointer + offset" that GCC cannot relate to the other laws' accesses of the same chunk slot
// (`b.h[c].s.tangential.xi`), and the contact loop is not vectorised ("compilation time
// alias"); a small helper that needs the state takes the whole State& (see
// constant_torque_against_rolling).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "rollbench/laws/kinematics.hpp"
#include "rollbench/laws/params.hpp"
#include "rollbench/laws/traits.hpp"
#include "rollbench/laws/vec3.hpp"

namespace rollbench {

enum class LawKind { normal, tangential, rolling, twisting };

struct LawInfo {
  std::string_view name;      // registry name, snake_case
  LawKind kind;
  std::string_view title;     // one line
  std::string_view source;    // literature identity with equation numbers
  std::string_view equation;  // the law in one line of plain text
  std::string_view state;     // history variables and units ("none" if history-free)
  std::string_view notes;     // the choices this implementation makes, and what the battery measured of it
                              // (the expected verdicts are the law's trait `expected`, traits.hpp)
};

// Normal law result, force on i along +n.
struct NormalOutput {
  double f = 0;          // total normal force F_n (elastic + damping), N; ≥ 0 unless adhesive
  double f_elastic = 0;  // elastic part F_n^el, N
  double f_limit = 0;    // F_n^lim = elastic force + k_c δ (adhesion), N: the Coulomb and rolling limits use it
  double k_n = 0;        // current tangent normal stiffness dF_el/dδ, N/m (EPSD's k_r uses it)
  double k_t = 0;        // the tangential stiffness the normal law implies (Mindlin), N/m; 0 if none
  double power_dissipated = 0;  // W
  double stored_energy = 0;     // J
};

// Tangential (sliding) law result.
struct TangentialOutput {
  Vec3 f;                       // force on i, N (on j: −f)
  double power_dissipated = 0;  // W
  double stored_energy = 0;     // J
  bool slipping = false;
};

// Rolling or twisting law result.
struct TorqueOutput {
  Vec3 torque_i;                // N·m
  Vec3 torque_j;                // N·m (−torque_i for pair laws; Models 1–2 act per particle)
  double power_dissipated = 0;  // W
  double stored_energy = 0;     // J
  double max_torque = 0;        // the law's stated maximum |torque_i| at this contact, N·m (∞ if unbounded)
  bool slipping = false;        // the law is at its limit (fully mobilised)
};

// Energy bookkeeping of the sign laws (Models 1–3, Ai model A). Their torque has no history,
// but the work it does in the leapfrog is that of the kick it is applied in: torque q_n moves
// ω from ω_{n−½} to ω_{n+½}, and the rotational kinetic energy changes by q_n·½(ω_{n−½} +
// ω_{n+½})Δt. Summed over steps that is Σ ½(q_{n−1} + q_n)·ω_{n−½}Δt: the law at step n,
// which sees ω_{n−½}, books the mean of the previous and the present torque times its
// rotation, −½(q_prev + q)·ωΔt. The State holds q_prev and nothing else: it never changes the
// torque (`state_books_only`). While a spin chatters (ω flips each step, q_prev = −q) the
// booking is zero — the kick returns what the previous kick took; the earlier booking M|ω|Δt
// counted every flip as dissipated. A step that reverses a torque of falling magnitude books a
// negative power ½(M − M_prev)|ω|: energy the discrete scheme puts back, booked as it happens.
// A contact's first step books half its kick (q_prev = 0) and its last half kick is never
// booked: one O(M|ω|Δt) term per contact event.
// "At its limit" (`slipping`, the mobilised fraction) for a sign law: its torque kept its
// direction from the previous step (q_prev·q > 0) — the particle is rolling against the torque,
// not chattering about rest.
inline double sign_law_booked_power(const Vec3& q_prev, const Vec3& q, const Vec3& w) {
  return -0.5 * dot(q_prev + q, w);
}

// A torque of constant magnitude M against the relative rolling spin: q_i = −M ω̂_rel,t,
// q_j = −q_i (Model 3 and Ai et al. model A differ only in M); `q_prev` is q_i of the previous
// step (the booking above; its power on the pair is q_i·(ω_i − ω_j)). At zero spin the torque is
// zero (no static state). Takes the law's whole State (member `q_prev`), not a reference to
// q_prev: see "Written for vectorising compilers" at the top.
template <class State>
TorqueOutput constant_torque_against_rolling(double M, const ContactKinematics& k, State& s) {
  const Vec3 q_prev = s.q_prev;
  TorqueOutput out;
  // q_i = −M ω̂_rel,t
  out.torque_i = -M * unit_or_zero(k.w_rel_t);
  out.torque_j = -out.torque_i;
  out.power_dissipated = sign_law_booked_power(q_prev, out.torque_i, k.w_rel);
  out.max_torque = M;
  out.slipping = dot(q_prev, out.torque_i) > 0.0;
  s.q_prev = out.torque_i;
  return out;
}

// One spring–dashpot–slider step on a history vector that the caller has already put into
// the current frame (projected into the tangent plane, or onto n for torsion):
//   ξ += v Δt;  f0 = −k ξ − γ v;  if |f0| > f_static: f = f_dynamic f̂0, ξ = −(f + γ v)/k.
// Dissipated power: γ|v|² + ½k(ξ_old + ξ)·(ξ_trial − ξ)/Δt (the booking at the top).
// Luding (2008) §2.2 eqs. 7–10 for the tangential force; the same element is used in rolling
// and torsion with pseudo-forces. Returns f, and the step's dissipated power and stored energy.
struct SliderStep {
  Vec3 f;
  double power_dissipated = 0;
  double stored_energy = 0;
  bool slipping = false;
};

inline SliderStep spring_dashpot_slider(Vec3& xi, const Vec3& v, double k, double gamma, double f_static,
                                        double f_dynamic, double dt) {
  // Both branches (stick, slip) are evaluated and selected, without control flow, so that a
  // loop over many contacts vectorises; the results are those of the branched form.
  SliderStep out;
  const Vec3 xi_old = xi;
  xi += dt * v;
  const Vec3 xi_trial = xi;
  const Vec3 f0 = -k * xi - gamma * v;
  const double f0_len = norm(f0);
  const bool slip = f0_len > f_static;
  // slip: f = f_dynamic f̂0; stick: f = f0 (scale 1 is exact)
  const double scale = slip ? f_dynamic / f0_len : 1.0;
  out.f = scale * f0;
  // ξ = −(f + γ v)/k keeps the spring consistent with the force at the limit. A spring of zero
  // stiffness (Mindlin k_t = 8 G* sqrt(R* δ) at δ → 0) carries no force: its elongation is
  // reset to zero instead of dividing by k = 0.
  const Vec3 xi_reset = select(k > 0.0, (-1.0 / k) * (out.f + gamma * v), Vec3{});
  xi = select(slip, xi_reset, xi);
  const double e_after = 0.5 * k * norm2(xi);
  // mean spring force × slip displacement (the comment at the top); exactly 0 in stick. A step
  // whose increment reverses the spring (ξ_old·ξ_trial < 0: larger than the spring itself, an
  // unresolved jump) books the energy the reset removes instead, ½k(|ξ_trial|² − |ξ|²) ≥ 0: the
  // trapezoid would be negative there
  const double slip_trap = 0.5 * k * dot(xi_old + xi, xi_trial - xi);
  const double slip_reset = 0.5 * k * (norm2(xi_trial) - norm2(xi));
  const double slip_energy = dot(xi_old, xi_trial) >= 0.0 ? slip_trap : slip_reset;
  out.slipping = slip;
  out.stored_energy = e_after;
  out.power_dissipated = gamma * norm2(v) + (dt > 0.0 ? slip_energy / dt : 0.0);
  return out;
}

// One step of a capped rotational spring, for the elastic-plastic rolling laws (EPSD, epsd.hpp;
// Iwashita–Oda, iwashita_oda.hpp): on a moment M_old that the caller has already carried into the
// current frame (history_to_current_frame),
//   M_trial = M_old − k ω Δt;  M = M_trial min(1, M_max/|M_trial|)   (|M| ≤ M_max, on the limit in slip)
// The scale is written as min(1, M_max/|M|) (the same number on both sides; 0/0 gives 1, a zero
// moment stays zero) because GCC turns `slip ? a : 1.0` times M into two conditional stores, which
// stop the vectorisation of the solver's contact loop; for the same reason the law passes and
// stores values, never a reference into its State. Energy: stored |M|²/(2k); slip energy the mean
// spring torque times the slip rotation, (M_old + M)·(M_trial − M)/(2k), the trapezoidal booking
// of the slider above (exactly 0 below the limit, where M = M_trial); a step that reverses the
// spring (M_old·M_trial < 0) books the energy the cap removes, (|M_trial|² − |M|²)/(2k). A spring
// of zero stiffness stores and dissipates nothing.
struct CappedSpringStep {
  Vec3 M;
  double stored_energy = 0;
  double slip_energy = 0;  // J, over the step
  bool slipping = false;
};

inline CappedSpringStep capped_rotational_spring(const Vec3& M_old, const Vec3& w, double k, double M_max,
                                                 double dt) {
  CappedSpringStep out;
  const Vec3 M_trial = M_old + (-k * dt) * w;
  const double m2 = norm2(M_trial);
  out.slipping = m2 > M_max * M_max;
  const double scale = std::min(1.0, M_max / std::sqrt(m2));
  out.M = scale * M_trial;
  const double w_slip = dot(M_old, M_trial) >= 0.0 ? dot(M_old + out.M, M_trial - out.M)
                                                  : norm2(M_trial) - norm2(out.M);
  out.slip_energy = k > 0.0 ? w_slip / (2.0 * k) : 0.0;
  out.stored_energy = k > 0.0 ? norm2(out.M) / (2.0 * k) : 0.0;
  return out;
}

// The state that describes the same contact when the order of the bodies is exchanged (i ↔ j,
// n → −n): a law with history says how its state maps (`static State swapped(const State&)`,
// derived in its header); a law without state needs nothing. Used by the i↔j swap checks
// (docs/battery.md §A6) and by any caller that reorders a pair.
template <class Law>
typename Law::State swapped_state(const typename Law::State& s) {
  if constexpr (requires { Law::swapped(s); }) {
    return Law::swapped(s);
  } else {
    static_assert(std::is_empty_v<typename Law::State>, "a law with history must define static State swapped(const State&)");
    return s;
  }
}

}  // namespace rollbench
