// rollbench — pieces shared by sample preparation and the sheared case: time step from the
// contact time, servo constants, measurement of one output row.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::assemblies::detail {

// The contact "at the expected overlap" (docs/solver.md §1): the overlap δ* at which the normal
// law's elastic force equals the force a contact carries at pressure P, taken as
// F* = P d̄^(dim−1) (the load on one particle's cross-section; Z and φ factors of order one are
// left out), found by bisection on the law itself between two bodies of the mean radius; k_n =
// its tangent stiffness dF_el/dδ there (for the linear law k_n whatever P). The contact returned
// is that load between two bodies of the smallest radius r_min (R* = r_min/2): the one whose
// rolling and twisting modes are the fastest.
template <class Normal>
ReferenceContact contact_at_pressure(const Normal& normal, int dim, double r_min, double r_mean, double m_mean,
                                     double pressure) {
  const double d = 2 * r_mean;
  const double F_target = pressure * std::pow(d, dim - 1);
  auto eval = [&](double delta) {
    Body bi{{0, 0, 0}, {}, {}, r_mean, m_mean, 0.4 * m_mean * r_mean * r_mean};
    Body bj{{-(2 * r_mean - delta), 0, 0}, {}, {}, r_mean, m_mean, 0.4 * m_mean * r_mean * r_mean};
    const ContactGeometry g = sphere_sphere_geometry(bi, bj);
    const ContactKinematics k = make_kinematics(g, bi, bj, 0.0);
    typename Normal::State s{};
    return normal.evaluate(k, s);
  };
  double a = 0, b = 0.5 * r_mean, delta = b;
  if (!(eval(b).f_elastic < F_target)) {
    for (int it = 0; it < 200; ++it) {
      const double c = 0.5 * (a + b);
      (eval(c).f_elastic < F_target ? a : b) = c;
    }
    delta = 0.5 * (a + b);
  }
  const NormalOutput at = eval(delta);
  ReferenceContact c;
  c.R_i = c.R_j = c.a_i = r_min;
  c.R_star = 0.5 * r_min;
  c.F_n = at.f_elastic;
  c.k_n = at.k_n;
  c.delta = delta;
  c.dimension = dim;
  return c;
}

// Angular stiffness of the model's rolling and twisting laws at contact c (their trait
// `angular_stiffness`, traits.hpp), N·m/rad: the larger.
template <class Model>
double torque_stiffness(const Model& model, const ReferenceContact& c) {
  return std::max(model.rolling.angular_stiffness(c), model.twisting.angular_stiffness(c));
}

// Contact time and stability estimate. t_c = π sqrt(m_min/k_n). Stability of the explicit
// scheme on the stiffest contact mode: a Verlet step is stable below 2/ω; per contact
// ω_n² = k_n/m_eff (m_eff = m_min/2), the tangential spring moves the contact point through
// translation and rotation, ω_t² = k_t (1/m_eff + R²/I_eff), the rolling or twisting spring of
// angular stiffness k_ang (each law's own, at the contact above) ω_r² = k_ang/I_eff; a particle
// touching up to z_max neighbours (kissing number 12 in 3D, 6 in 2D) raises the highest mode by
// up to sqrt(z_max). Hence Δt_stable = 2/(sqrt(z_max) max ω).
template <class Model>
TimeStepInfo time_step_for(const Model& model, int dim, double r_min, double r_mean, double rho_min, double rho_mean,
                           double pressure, double dt_factor) {
  auto mass = [&](double r, double rho) { return dim == 3 ? (4.0 / 3.0) * M_PI * r * r * r * rho : M_PI * r * r * rho; };
  const double m_min = mass(r_min, rho_min);
  const ReferenceContact contact = contact_at_pressure(model.normal, dim, r_min, r_mean, mass(r_mean, rho_mean), pressure);
  const double kn = contact.k_n;
  TimeStepInfo ts;
  ts.k_n = kn;
  ts.t_c = M_PI * std::sqrt(m_min / kn);
  ts.dt_default = dt_factor * ts.t_c;
  const double m_eff = 0.5 * m_min;
  const double I_eff = 0.5 * (dim == 3 ? 0.4 : 0.5) * m_min * r_min * r_min;
  double w2 = kn / m_eff;
  if constexpr (requires { model.tangential.p.k_t; }) {
    double kt = model.tangential.p.k_t;
    if constexpr (requires { model.tangential.p.use_normal_stiffness; })
      if (model.tangential.p.use_normal_stiffness != 0.0) kt = kn;  // Mindlin k_t < k_n; bound it by k_n
    w2 = std::max(w2, kt * (1.0 / m_eff + r_min * r_min / I_eff));
  }
  w2 = std::max(w2, torque_stiffness(model, contact) / I_eff);
  const double z_max = dim == 3 ? 12.0 : 6.0;
  ts.dt_stable = 2.0 / (std::sqrt(z_max) * std::sqrt(w2));
  return ts;
}

template <class Model>
TimeStepInfo time_step_for_sample(const Model& model, const Sample& s, double pressure, double dt_factor) {
  double rmin = INFINITY, rsum = 0, rhomin = INFINITY, rhosum = 0;
  for (std::size_t p = 0; p < s.size(); ++p) {
    rmin = std::min(rmin, s.radius[p]);
    rsum += s.radius[p];
    rhomin = std::min(rhomin, s.density[p]);
    rhosum += s.density[p];
  }
  const double n = static_cast<double>(s.size());
  return time_step_for(model, s.dim, rmin, rsum / n, rhomin, rhosum / n, pressure, dt_factor);
}

// Servo (documented in assemblies/README.md). Control of the strain rate of axis a from the
// error e = σ_aa − σ_0:
//   ε̇_a = [e + (1/T_i) ∫ e dt] / (M τ_s)          (proportional–integral; T_i = 0: proportional)
// with M = k_n/d̄^(dim−2) an estimate of the packing's affine modulus (N/m² in 3D, N/m in 2D;
// the affine modulus of a disk packing is ≈ (3/4)(Zφ/π) k_n ≈ 0.8 k_n) and τ_s the servo time.
// Why the integral: a sheared dense sample dilates at ε̇ = ψ γ̇ (ψ up to ≈ 0.3), and a
// proportional servo supplies that rate only from a standing error e/σ_0 = κ τ_s ψ γ̇ (κ = k_n/P):
// 3.5 at I = 0.04 and 0.17 at I = 0.002 in the quick sweep (issue 9). On the affine plant
// σ = σ_d(t) − M ε the loop obeys ë + ė/τ_s + e/(τ_s T_i) = σ̈_d: no standing error for a
// constant dilatancy rate, and critical damping at T_i = 4 τ_s (the default); an error
// e ≈ σ̈_d τ_s T_i remains while the dilatancy rate changes (through the peak). The largest
// compaction rate the servo can ask for is σ_0/(M τ_s) = 1/(κ τ_s): it must exceed the
// dilatancy rate ψ γ̇, i.e. τ_s < t_k/(ψ I sqrt κ) (t_k = sqrt(m̄/k_n), κ = k_n/P). Measured on
// dense 256-disk samples (Model 5, κ = 1e3, narrow and wide PSD): with τ_s = 2 t_k the
// block means of σ_gg/σ_0 stay within 0.3–1.2 % (steady) and 0.4–2.1 % (through the peak) up
// to I = 0.01, and leave the ±2 %/±5 % bands at I = 0.02 (peak 6.6 %) and 0.04; τ_s = 5 t_k
// failed the steady band at I = 0.005 (3.7 %), τ_s = 10 t_k (the earlier, proportional-only
// default) gave P/P_0 up to 5 at I = 0.04. Default τ_s = 2 t_k where the box is deformed
// affinely (Lees–Edwards height), and max(10, H/d̄) t_k for the top wall (its push needs
// H/d̄ t_k to cross the sample). Applied every 10 steps (≈ 0.5 t_k) with the stress measured
// at that step; the integral is part of the checkpoint. Preparation (prep.cpp) keeps its
// proportional servo with τ_s = 10 t_k and a rate cap: it only has to end at σ_0.
struct Servo {
  double modulus = 0;   // M
  double tau = 0;       // τ_s, s
  double t_int = 0;     // T_i, s (0: proportional only)
  double target = 0;    // σ_0
  double integral = 0;  // (1/T_i) ∫ e dt, same unit as σ
  double rate(double sigma) const { return (sigma - target) / (modulus * tau); }
  // PI rate after an interval dt with the stress sigma measured at its end
  double rate_pi(double sigma, double dt) {
    const double e = sigma - target;
    if (t_int > 0) integral += e * dt / t_int;
    return (e + integral) / (modulus * tau);
  }
};

// Stress tensor (compressive positive): Love–Weber contact part from the last measured step
// plus the kinetic part about the imposed flow, divided by the particle-region volume.
// out[0..5]: symmetric part (xx, yy, zz, xy, xz, yz); out[6..8]: antisymmetric part (xy, xz,
// yz; parts/ledger.hpp Accum), so that σ_ab = out[sym] + out[anti] and σ_ba = out[sym] − out[anti].
template <int DIM, class Model>
void stress_tensor(const Engine<DIM, Model>& e, double out[9]) {
  double ks[6];
  e.kinetic_stress(ks);
  const double V = e.volume();
  for (int c = 0; c < 9; ++c) out[c] = (e.last.stress[c] + (c < 6 ? ks[c] : 0.0)) / V;
}

inline int stress_index(int a) { return a; }  // diagonal a ∈ {0,1,2} → σ_aa slot

}  // namespace rollbench::assemblies::detail
