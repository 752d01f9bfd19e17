// rollbench — the measures of a 2D biaxial compression test (docs/biaxial.md): peak and residual
// secant friction angles, dilation angle, Young's modulus and Poisson's ratio from the initial
// slopes, and the shear band (orientation, thickness, localisation index) found in a particle
// displacement field. Pure analysis: no dependency on the solver's engine.
//
// Sources: seed 001 (Mohamed & Gutierrez 2010, docs/references.md) §2.3 (the test), eq. 10
// (sin φ_s = max (σ1 − σ3)/(σ1 + σ3)), eq. 11 (dilation angle), eqs. 12–13 (the Mohr–Coulomb,
// Roscoe and Arthur–Vardoulakis band orientations), §3.4–3.5 (orientation from the σ3 axis,
// thickness in D50); Bolton 1986 (the plane-strain dilatancy angle sin ψ = −dε_v/d(ε1 − ε3),
// compression positive); the least-squares affine deformation of a particle neighbourhood,
// H = (Σ Δu ΔXᵀ)(Σ ΔX ΔXᵀ)⁻¹, of Falk & Langer 1998 (their D²_min fit). The references in full,
// the forms used and the reasons: docs/biaxial.md §2–§6.
//
// Conventions: soil mechanics signs, compression positive (strains and stresses). Index 1 is the
// axial (vertical, y) direction of the platens, 3 the lateral (horizontal, x) direction of the
// servo walls. ε_v = ε1 + ε3 (> 0 contraction). 2D: disks of unit depth, stresses in N/m (force
// per unit length of platen), moduli in N/m; strains dimensionless; lengths m; angles degrees.
// Band orientation: the angle of the band's direction from the +x axis (the σ3 axis,
// horizontal), counter-clockwise, in [0, 180); θ_m is its acute angle to the σ3 axis (seed 001's
// θ_m, ~55–60°).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"  // InputError

namespace rollbench::assemblies {

// ------------------------------------------------------------------------------------------------
// (a) The stress–strain curve (docs/biaxial.md §2)

// One row of a biaxial test, measured from the start of shearing (after consolidation).
struct BiaxialPoint {
  double eps1 = 0;    // axial strain, compression positive (platens), −
  double eps3 = 0;    // lateral strain, compression positive (servo walls; < 0 when bulging), −
  double sigma1 = 0;  // axial stress on the platens, compression positive, N/m (2D)
  double sigma3 = 0;  // lateral stress on the side walls, compression positive, N/m (2D)
};

struct BiaxialAnalysisOptions {
  // E and ν: least squares over ε1 ∈ [ε1_0, ε1_0 + eps_fit] (ε1_0 the first row). 3e-3 (0.3 %):
  // measured on the paper preset (docs/biaxial.md §2.3), the platens' start rings with a period
  // of ≈ 8e-4 in ε1 and a 1e-3 window holds 5–6 of its rows (se(E)/K_n ≈ 0.26); 3e-3 spans about
  // four periods. There is no linear part: the slopes depend on the window (stated there).
  double eps_fit = 3e-3;
  // Residual friction: the mean of (σ1 − σ3)/(σ1 + σ3) over the last residual_fraction of the
  // ε1 range.
  double residual_fraction = 0.2;
  // Dilation: least-squares slope of ε_v against γ = ε1 − ε3 over sliding windows of this width
  // in ε1 (1 % axial strain: wide enough to average DEM fluctuations, narrow against a curve
  // run to 10–15 %).
  double dilation_window = 0.01;
  std::size_t min_fit_points = 5;  // fewest rows in any least-squares window
};

struct LinearFit {
  double slope = 0, intercept = 0;
  double slope_se = 0;  // standard error of the slope from the residuals (n − 2 degrees of freedom)
  std::size_t n = 0;
  double x_lo = 0, x_hi = 0;  // the window's span of x
};

struct BiaxialSummary {
  std::size_t n_points = 0;
  double peak_deviator = 0;       // max (σ1 − σ3), N/m
  double eps1_at_peak = 0;        // ε1 at that row
  std::size_t peak_index = 0;
  double peak_friction_deg = 0;   // φ_s: sin φ_s = max (σ1 − σ3)/(σ1 + σ3) (seed 001 eq. 10)
  double eps1_at_peak_friction = 0;
  double residual_friction_deg = 0;  // asin of the mean ratio over the last residual_fraction
  double residual_ratio_sd = 0;      // standard deviation of the ratio over that window
  std::size_t residual_n = 0;
  // Dilation angle, sin ψ = −dε_v/dγ, γ = ε1 − ε3: the steepest dilating window (seed 001 eq. 11
  // takes the maximum; the rate that goes with the peak in stress–dilatancy theory); its
  // standard error from the slope's (δψ = δs / cos ψ).
  double dilation_deg = 0;
  double dilation_se_deg = 0;
  LinearFit dilation_fit;             // ε_v against γ over the steepest window (x = γ)
  double eps1_at_dilation = 0;        // centre of that window in ε1
  double dilation_at_peak_deg = 0;    // the same slope over the window centred on the peak deviator
  double dilation_at_peak_se_deg = 0;
  // Initial moduli. 2D isotropic elasticity in increments, dε1 = (dσ1 − ν dσ3)/E and
  // dε3 = (dσ3 − ν dσ1)/E, inverted with the least-squares slopes s1 = dσ1/dε1, s3 = dσ3/dε1 and
  // r = dε3/dε1 over the window: ν = (s3 − r s1)/(s1 − r s3), E = s1 − ν s3. With σ3 held
  // (s3 = 0) these are E = d(σ1 − σ3)/dε1 and ν = −dε3/dε1; a servo that lets σ3 drift (it lags
  // at the start of the shear) biases those two, not the inversion. Standard errors by the delta
  // method from the three slopes' covariance (their residuals are correlated).
  double young_modulus = 0;  // N/m (2D)
  double young_modulus_se = 0;
  double poisson_ratio = 0;
  double poisson_ratio_se = 0;
  // the constant-σ3 readings over the same window: x = ε1; y = σ1 − σ3, resp. −ε3; and σ3's own
  // slope (0 for a perfect servo)
  LinearFit young_fit, poisson_fit, sigma3_fit;
};

// InputError (naming the row, the field and the value) on fewer rows than the fits need,
// non-finite values, σ1 or σ3 ≤ 0, ε1 not strictly increasing, options out of range, or a
// dilation slope outside [−1, 1].
BiaxialSummary summarise_biaxial(const std::vector<BiaxialPoint>& curve, const BiaxialAnalysisOptions& options = {});

// Ordinary least squares of y on x with the slope's standard error (InputError if n < 3 or the x
// are all equal; `what` names the fit in the message).
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const char* what);

// ------------------------------------------------------------------------------------------------
// (b) The shear band from a displacement field (docs/biaxial.md §3–§4)

struct Box2D {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // m
};

// Particles at the reference state and their displacement (total from the start of shearing,
// or an increment between two snapshots) — the same length for every vector.
struct DisplacementField {
  std::vector<double> x, y;    // reference positions, m
  std::vector<double> ux, uy;  // displacements, m
  std::vector<double> radius;  // m
};

struct ShearBandOptions {
  double d50 = 0;                     // > 0: the length unit D50, m; 0: the median particle diameter
  double neighbour_radius_d50 = 3.0;  // neighbourhood of the local least-squares strain, in D50
  std::size_t min_neighbours = 6;     // fewer: the particle has no strain (excluded)
  double angle_step_deg = 0.5;        // coarse scan over [0, 180)
  double bin_width_d50 = 1.0;         // width of the strain-profile bins across the band
  std::size_t min_bin_count = 10;     // bins with fewer particles (or < ¼ of the fullest) are ignored
  // "distinct band" when localisation_index ≥ this; 1/3 is a peak twice the background.
  double min_localisation_index = 1.0 / 3.0;
};

struct ParticleStrain {
  double x = 0, y = 0;     // reference position, m
  double shear = 0;        // max shear strain ε_d = sqrt(((ε_xx − ε_yy)/2)² + ε_xy²), −
  double volumetric = 0;   // ε_xx + ε_yy of the displacement gradient (extension positive here: ∇·u), −
  std::size_t neighbours = 0;
  bool valid = false;      // false: fewer than min_neighbours or collinear neighbours
  // the neighbourhood disk lies inside the box: its gradient is not one-sided. Only valid
  // interior particles enter the band analysis (a rim of one neighbourhood radius is left out:
  // the one-sided fits there are several times noisier and would make a spurious band along
  // the walls).
  bool interior = false;
};

struct ProfileBin {
  double p = 0;          // centre of the bin on the band normal, m (X·n with n = (−sin θ, cos θ))
  double mean_shear = 0; // mean ε_d of its particles
  std::size_t count = 0;
};

struct ShearBand {
  double d50 = 0;                   // m
  std::size_t n_valid = 0, n_excluded = 0;  // particles used / left out (no strain, or in the rim)
  // Orientation: direction of the band from the σ3 (x) axis, [0, 180); θ_m its acute angle
  // to that axis. Coarse: the scan's best angle (largest peak of the binned mean strain);
  // the reported value is refined by a least-squares fit of a Gaussian band to the
  // particles' strains (docs/biaxial.md §3.2) when the band is distinct.
  double orientation_deg = 0;
  double orientation_acute_deg = 0;
  double orientation_coarse_deg = 0;
  double orientation_se_deg = 0;    // the fit's formal standard error (a lower bound: neighbouring strains are correlated); 0 if not refined
  bool refined = false;             // the Gaussian fit converged and was used
  double centre = 0;                // the band's centre line X·n = centre (midway between the half-maximum crossings), m
  // Thickness: width of the binned profile (3-bin smoothed) where it exceeds half its peak
  // above the background, in D50. thickness_resolved false: the half level is not crossed on
  // one side within the sample (the value is then a lower bound).
  double thickness_d50 = 0;
  bool thickness_resolved = false;
  double gauss_fwhm_d50 = 0;        // 2 sqrt(2 ln 2) s of the fitted Gaussian (0 if not refined)
  double peak_shear = 0;            // smoothed profile's peak, −
  // Background: median of the profile's bins beyond 1.5 half-maximum widths from the band's
  // centre (background_outside); false: fewer than 3 such bins, the median of all bins is used.
  double background_shear = 0;      // −
  bool background_outside = false;
  // (peak − background)/(peak + background) ∈ [0, 1]: 0 uniform, 1/3 a peak twice the background
  double localisation_index = 0;
  bool distinct = false;            // localisation_index ≥ min_localisation_index
  std::vector<ProfileBin> profile;  // at the reported orientation
};

// The local strain of every particle: the displacement gradient H minimising
// Σ_j |Δu_j − H ΔX_j|² over the neighbours j within neighbour_radius_d50 · D50 of i
// (ΔX = X_j − X_i, Δu = u_j − u_i), ε = sym H. InputError on bad input (see find_shear_band).
std::vector<ParticleStrain> local_strain(const DisplacementField& field, const Box2D& box,
                                         const ShearBandOptions& options = {});

// The shear band of a field. InputError (naming the field, the index and the value) on vectors of
// different lengths, fewer than 50 particles, non-finite values, radius ≤ 0, a position outside
// the box, an empty box, or options out of range.
ShearBand find_shear_band(const DisplacementField& field, const Box2D& box, const ShearBandOptions& options = {});
// The same from strains already computed (local_strain), with the D50 they were computed with.
ShearBand find_shear_band(const std::vector<ParticleStrain>& strains, double d50, const ShearBandOptions& options = {});

// The per-particle strain field as CSV (x, y, shear_strain, volumetric_strain, neighbours, valid,
// interior),
// written atomically (util/atomic_file.hpp).
void write_strain_field_csv(const std::filesystem::path& path, const std::vector<ParticleStrain>& strains);

// ------------------------------------------------------------------------------------------------
// (c) Theoretical band orientations from the σ3 axis (seed 001 eqs. 12–13), degrees.

struct BandOrientations {
  double mohr_coulomb = 0;         // 45 + φ/2
  double roscoe = 0;               // 45 + ψ/2
  double arthur_vardoulakis = 0;   // 45 + (φ + ψ)/4
};
// InputError unless φ ∈ [0, 90) and ψ ∈ (−90, 90), both finite.
BandOrientations theoretical_band_orientations(double phi_deg, double psi_deg);

}  // namespace rollbench::assemblies
