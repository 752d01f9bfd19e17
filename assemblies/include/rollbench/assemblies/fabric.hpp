// rollbench — micro-structure of a granular assembly from its contacts (docs/fabric.md): fabric
// and force anisotropies, the stress–force–fabric estimate of the deviatoric stress ratio, friction
// and rolling mobilisation, strong network, force distribution, Gini coefficient, rattlers.
//
// Sources: the directional distributions and the stress–force–fabric relation of Rothenburg &
// Bathurst 1989 (2D) and Ouadfel & Rothenburg 2001 (3D), in the tensorial form of Guo & Zhao 2013
// (docs/references.md); strong and weak networks of Radjai et al. 1998; the micro-structure
// figures of seed 003 (Wu et al. 2019). The derivations of the coefficients are in docs/fabric.md §1.
//
// Conventions. A contact's unit normal n points from j to i (the solver's d = x_i − x_j), its
// branch vector l is x_i − x_j (a wall contact: a_i n, the lever of i), f_n ≥ 0 the normal force
// on i, f_t the tangential force on i (⊥ n). With the directional densities
//   E(n) = E_0 (1 + a^c:nn),  f̄_n(n) = f_0 (1 + a^n:nn),  f̄_t(n) = f_0 (a^t·n − (n·a^t·n) n),
// a^c, a^n, a^t symmetric and traceless, the estimators are (D = dimension)
//   F = ⟨n⊗n⟩                       a^c = κ_D F'            (κ_2 = 4, κ_3 = 15/2)
//   G^n = ⟨f_n n⊗n / (1 + a^c:nn)⟩   a^n = κ_D G^n'/tr G^n
//   G^t = ⟨sym(f_t⊗n) / (1 + a^c:nn)⟩ a^t = λ_D G^t/tr G^n  (λ_2 = 4, λ_3 = 5)
// (′: deviator) and the stress–force–fabric estimate, to first order in the anisotropies,
//   σ'/p = ½ (a^c + a^n + a^t) (2D),   σ'/p = (2/5)(a^c + a^n + (3/2) a^t) (3D).
// Scalars: 2D a = sqrt(½ a:a) (E = E_0 (1 + a cos 2(θ − θ_a))), 3D a = sqrt(3/2 a:a) (the
// axisymmetric a = diag(−a/3, −a/3, 2a/3) has magnitude a). The deviatoric stress ratio q/p
// the same way: 2D q = sqrt(½ s:s) = (σ_1 − σ_2)/2, p = tr σ/2; 3D q = sqrt(3/2 s:s), p = tr σ/3.
// Directions: the angle of a tensor's major principal direction in the shear plane (x, g) from
// +x, in degrees in (−90, 90], g = y in 2D, z in 3D.
// Units: forces N, lengths m, volume m³ (2D: m² per metre of depth, the solver's convention).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rollbench/laws/vec3.hpp"

namespace rollbench::assemblies {

// One contact at one instant. id_j < 0 is a wall (−1 bottom, −2 top; the biaxial box: −3 the low-x
// and −4 the high-x lateral wall).
struct ContactRecord {
  std::int64_t id_i = 0, id_j = 0;
  Vec3 n;       // unit normal, j → i
  Vec3 branch;  // x_i − x_j (periodic image), or a_i n at a wall, m
  double f_n = 0;  // normal force on i (elastic + damping), N
  Vec3 f_t;        // tangential force on i, N
  double friction_mobilisation = 0;  // |f_t| / (μ_s F_n^lim) of the Coulomb slider (0 if the limit is 0)
  bool sliding = false;              // the slider is at its limit (dynamic friction)
  double rolling_mobilisation = 0;   // |M_r| / M_r,max of the rolling law; NaN if the law has no limit
};

struct ContactSet {
  int dim = 3;
  std::size_t n_particles = 0;
  double volume = 0;  // of the cell the stress is averaged over, m³ (2D: m²)
  int shear_axis_g = 2;  // the gradient axis of the shear plane (1 in 2D, 2 in 3D)
  std::vector<ContactRecord> contacts;
};

using Sym3 = std::array<double, 6>;  // xx, yy, zz, xy, xz, yz

struct Anisotropy {
  Sym3 tensor{};     // a (traceless)
  double magnitude = 0;
  double direction_deg = 0;  // major principal direction in the shear plane, from +x
};

// The normal-force distribution: the histogram of f_n/⟨f_n⟩ and the tail (f_n > ⟨f_n⟩) fitted
// by an exponential P ∝ exp(−β f/⟨f⟩) and by a Gaussian P ∝ exp(−(f/⟨f⟩)²/(2 s²)), each by
// least squares on ln P of the tail bins holding 5 forces or more; r2 = the fit's coefficient
// of determination.
struct ForceDistribution {
  double bin_width = 0.1;        // in f/⟨f⟩
  std::vector<double> density;   // probability density per bin from 0
  double exp_decay = 0, exp_r2 = 0;
  double gauss_width = 0, gauss_r2 = 0;
  std::string better_tail;       // "exponential" or "gaussian" (the larger r2), "" if < 3 tail bins
};

struct FabricMeasures {
  std::size_t n_contacts = 0;  // wall contacts included
  double coordination = 0;     // 2 N_pp + N_pw over N (a wall contact counts once, for its particle)
  double mechanical_coordination = 0;  // the same over the particles with ≥ 2 contacts
  double rattler_fraction = 0;         // particles with 0 or 1 contact / N
  Anisotropy fabric, normal_force, tangential_force;
  double q_over_p = 0;      // from the contacts' Love–Weber stress (1/V) Σ f ⊗ l
  double q_over_p_sff = 0;  // the stress–force–fabric estimate (first order)
  double mean_normal_force = 0;
  double friction_mobilisation = 0;  // mean over contacts with f_n > 0
  double sliding_fraction = 0;       // contacts with f_n > 0 whose slider is at its limit
  double rolling_mobilisation = 0;   // mean over contacts with a rolling limit (NaN if none)
  double strong_fraction = 0;        // contacts with f_n > ⟨f_n⟩
  Anisotropy strong_fabric;          // the fabric anisotropy of the strong contacts alone
  double gini = 0;                   // of the normal forces
  ForceDistribution force_pdf;
};

// Every measure of a contact set. Throws std::invalid_argument for a set it cannot measure
// (dimension not 2 or 3, no particles, volume ≤ 0, a normal that is not a unit vector, a
// negative or non-finite force), naming the contact.
FabricMeasures measure_fabric(const ContactSet& set);

// The measures a run's curve rows carry (fabric.csv), in column order, with units.
struct FabricColumn {
  const char* name;
  const char* unit;
  const char* doc;
};
inline constexpr std::size_t kFabricColumns = 23;
const std::vector<FabricColumn>& fabric_columns();  // kFabricColumns of them
std::array<double, kFabricColumns> fabric_row(const FabricMeasures& m);

// One micro-structure row of a run, at one of its curve rows (fabric.csv: step, gamma, then the
// fabric_columns()). Trivially copyable: the checkpoint holds them.
struct FabricCurveRow {
  std::int64_t step = 0;
  double gamma = 0;
  std::array<double, kFabricColumns> values{};
};
// The fabric.csv text of a run's rows (header: step, gamma, the columns).
std::string fabric_csv(const std::vector<FabricCurveRow>& rows);

// The contact file of a snapshot (`<snapshot>.contacts`, docs/fabric.md §2): one frame per
// snapshot, appended. write: the frame; read: every frame, strictly (a wrong count, a short line
// or a bad number is an error naming the file and the line).
struct ContactFrame {
  std::int64_t step = 0;
  ContactSet set;
};
void append_contact_frame(const std::string& path, std::int64_t step, const ContactSet& set);
std::vector<ContactFrame> read_contact_frames(const std::string& path);

}  // namespace rollbench::assemblies
