// rollbench — Hertz–Mindlin normal law with Tsuji/Antypov viscoelastic damping.
//
// Source: Hertz (1882); Mindlin (1949) for the tangential stiffness; damping in the form of
// Tsuji et al. (1992) Powder Technol. 71:239 as written by Antypov & Elliott (2011) EPL
// 94:50004 and used by LIGGGHTS `model hertz` (the law Wu et al. 2019, seed 003, run
// with); docs/laws.md §2.2.
//   S_n = 2 E* sqrt(R δ)                         (tangent normal stiffness dF_el/dδ)
//   F_el = (4/3) E* sqrt(R δ) δ
//   β = ln e / sqrt(ln² e + π²),  γ_n = −2 sqrt(5/6) β sqrt(S_n m_eff)      (≥ 0, ∝ δ^(1/4))
//   F_n = max(0, F_el + γ_n dδ/dt)                (no tension)
//   k_t = 8 G* sqrt(R δ)                          (Mindlin; returned in NormalOutput.k_t)
// Damping form (a choice kept visible, docs/laws.md §2.2): Tsuji/Antypov, as in LIGGGHTS, not
// the linear-oscillator form. With it the restitution coefficient is independent of the impact
// velocity (the ODE scales out v_0) but is not exactly the requested e; the property tests
// measure the difference.
// Radius: Hertz's R is the undeformed radius of curvature, R = R_i R_j/(R_i + R_j) (wall:
// R_i), as LIGGGHTS and LAMMPS use — not the corrected lever-arm R* of docs/laws.md §1, which changes
// with δ and would make F_el non-conservative.
// Material: both bodies (walls included) are of the same material, E* = E/(2(1 − ν²)),
// G* = E/(4(2 − ν)(1 + ν)).
// Parameters: E (Pa), nu (−), e (−). State: none.
// Energy: stored (8/15) E* sqrt(R) δ^(5/2) = (2/5) F_el δ; dissipated γ_n δ̇² while F_n > 0, and
// the elastic power −F_el δ̇ the no-tension cut removes when F_n = 0 (as linear_spring_dashpot).
#pragma once

#include <algorithm>
#include <cmath>

#include "rollbench/laws/law.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench {

struct HertzMindlin {
  static constexpr LawInfo info{
      "hertz_mindlin", LawKind::normal, "Hertz normal force, Mindlin tangential stiffness, Tsuji/Antypov damping",
      "Hertz 1882; Mindlin 1949; Tsuji et al. 1992; Antypov & Elliott 2011 (LIGGGHTS model hertz), as in Wu et al. 2019 (seed 003); docs/laws.md §2.2",
      "F_n = max(0, (4/3)E* sqrt(Rδ)δ + γ_n dδ/dt), γ_n = −2 sqrt(5/6) β sqrt(2E* sqrt(Rδ) m_eff), k_t = 8G* sqrt(Rδ)",
      "none",
      "**damping form: Tsuji/Antypov (LIGGGHTS)**; R = R_iR_j/(R_i+R_j) undeformed; same "
      "material both bodies; **measured** e independent of impact speed; e = 0.9/0.5/0.2 gives "
      "0.902/0.550/0.325 — the same (to < 1e-6) as the linear law's rebound with the same "
      "no-tension cut, so the excess over e is the cut's"};

  struct Params {
    double E = 7e7;   // Young's modulus of both bodies, Pa
    double nu = 0.3;  // Poisson's ratio, −
    double e = 0.9;   // coefficient of normal restitution (damping parameter), −
    static constexpr auto fields() {
      return std::array{positive("E", &Params::E, "Pa", "Young's modulus (both bodies)"),
                        Field<Params>{"nu", &Params::nu, "-", -1.0, 0.5, true, "Poisson's ratio (both bodies)"},
                        Field<Params>{"e", &Params::e, "-", 0.0, 1.0, true, "coefficient of normal restitution"}};
    }
  };
  struct State {};
  // traits.hpp: the secant stiffness (4/3) E* sqrt(R δ) = k_n at the target's overlap and radius,
  // E* = E/(2(1 − ν²)) with ν kept at its default; e is the target's restitution
  static Params with_stiffness(const NormalTarget& t) {
    Params q;
    const double Es = 3.0 * t.k_n / (4.0 * std::sqrt(t.R_eff * t.delta));
    q.E = 2.0 * Es * (1.0 - q.nu * q.nu);
    q.e = t.restitution;
    return q;
  }

  Params p;
  HertzMindlin() = default;
  explicit HertzMindlin(const Params& params) : p(params) { validate_params(info.name, p); }

  double E_star() const { return p.E / (2.0 * (1.0 - p.nu * p.nu)); }
  double G_star() const { return p.E / (4.0 * (2.0 - p.nu) * (1.0 + p.nu)); }
  // β = ln e / sqrt(ln² e + π²) ≤ 0
  double beta() const {
    const double l = std::log(p.e);
    return l / std::sqrt(l * l + kPi * kPi);
  }

  NormalOutput evaluate(const ContactKinematics& k, State& /*s*/) const {
    NormalOutput out;
    const double delta = std::max(k.delta, 0.0);
    // Hertz radius of the undeformed surfaces, R_i R_j/(R_i + R_j) (wall: R_i)
    const double R = detail::harmonic_product(k.R_i, k.R_j);
    const double sqrt_Rd = std::sqrt(R * delta);
    const double Es = E_star();
    // S_n = 2 E* sqrt(R δ)
    const double S_n = 2.0 * Es * sqrt_Rd;
    // F_el = (4/3) E* sqrt(R δ) δ
    const double f_el = (4.0 / 3.0) * Es * sqrt_Rd * delta;
    // γ_n = −2 sqrt(5/6) β sqrt(S_n m_eff)
    const double gamma = -2.0 * std::sqrt(5.0 / 6.0) * beta() * std::sqrt(S_n * k.m_eff);
    const double f_total = f_el + gamma * k.delta_dot;
    out.f_elastic = f_el;
    out.f_limit = f_el;
    out.k_n = S_n;
    // k_t = 8 G* sqrt(R δ)
    out.k_t = 8.0 * G_star() * sqrt_Rd;
    // U = (2/5) F_el δ = (8/15) E* sqrt(R) δ^(5/2)
    out.stored_energy = 0.4 * f_el * delta;
    if (f_total > 0.0) {
      out.f = f_total;
      out.power_dissipated = gamma * k.delta_dot * k.delta_dot;
    } else {
      out.f = 0.0;
      out.power_dissipated = -f_el * k.delta_dot;
    }
    return out;
  }
};

}  // namespace rollbench
