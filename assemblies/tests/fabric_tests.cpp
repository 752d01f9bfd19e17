// rollbench — the micro-structure measures (fabric.hpp) on constructed contact sets whose answers
// are known by hand: a square lattice, an isotropic random set, hand-built anisotropic sets in
// 2D and 3D (directional densities sampled by their inverse distribution), force lists with a
// known Gini coefficient and tail, and particles with 0 or 1 contact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "rollbench/assemblies/fabric.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::assemblies {
namespace {

ContactRecord contact(std::int64_t i, std::int64_t j, Vec3 n, double fn, Vec3 ft = {}, double length = 1.0) {
  ContactRecord c;
  c.id_i = i;
  c.id_j = j;
  c.n = n;
  c.branch = length * n;
  c.f_n = fn;
  c.f_t = ft;
  c.friction_mobilisation = 0.5;
  c.rolling_mobilisation = 0.25;
  return c;
}

Vec3 unit2(double th) { return {std::cos(th), std::sin(th), 0.0}; }

// A square lattice of 10 × 10 disks of unit spacing, periodic: 200 contacts along x and y.
ContactSet square_lattice(double f_x, double f_y) {
  ContactSet s;
  s.dim = 2;
  s.shear_axis_g = 1;
  s.n_particles = 100;
  s.volume = 100.0;
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c) {
      const int id = 10 * r + c;
      s.contacts.push_back(contact(id, 10 * r + (c + 1) % 10, {1, 0, 0}, f_x));
      s.contacts.push_back(contact(id, 10 * ((r + 1) % 10) + c, {0, 1, 0}, f_y));
    }
  return s;
}

TEST(Fabric, SquareLatticeIsIsotropicWithFourContactsAndNoRattlers) {
  const FabricMeasures m = measure_fabric(square_lattice(1.0, 1.0));
  EXPECT_EQ(m.n_contacts, 200u);
  EXPECT_DOUBLE_EQ(m.coordination, 4.0);
  EXPECT_DOUBLE_EQ(m.mechanical_coordination, 4.0);
  EXPECT_DOUBLE_EQ(m.rattler_fraction, 0.0);
  EXPECT_NEAR(m.fabric.magnitude, 0.0, 1e-14);
  EXPECT_NEAR(m.normal_force.magnitude, 0.0, 1e-14);
  EXPECT_NEAR(m.q_over_p, 0.0, 1e-14);
  EXPECT_NEAR(m.gini, 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(m.strong_fraction, 0.0);  // no force above the mean
  EXPECT_DOUBLE_EQ(m.friction_mobilisation, 0.5);
  EXPECT_DOUBLE_EQ(m.rolling_mobilisation, 0.25);
}

// Forces 2 along x, 1 along y on the isotropic lattice: a_c = 0; G^n = diag(1, 1/2), so
// a^n = 4 G^n'/tr G^n = diag(2/3, −2/3), a_n = 2/3 along x; the Love stress is diag(2, 1)/V,
// q/p = (2 − 1)/(2 + 1) = 1/3 = ½ a_n: the stress–force–fabric relation is exact here.
TEST(Fabric, SquareLatticeWithAnisotropicForces) {
  const FabricMeasures m = measure_fabric(square_lattice(2.0, 1.0));
  EXPECT_NEAR(m.fabric.magnitude, 0.0, 1e-14);
  EXPECT_NEAR(m.normal_force.magnitude, 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(m.normal_force.direction_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.q_over_p, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(m.q_over_p_sff, 1.0 / 3.0, 1e-14);
  EXPECT_DOUBLE_EQ(m.strong_fraction, 0.5);
  EXPECT_NEAR(m.strong_fabric.magnitude, 2.0, 1e-14);  // strong contacts all along x: F' = diag(½, −½)
  // Gini of {2 × 100, 1 × 100}: Σ|x_i − x_j| / (2 n² x̄) = (2 · 100 · 100 · 1)/(2 · 200² · 1.5) = 1/6
  EXPECT_NEAR(m.gini, 1.0 / 6.0, 1e-14);
}

// Isotropic random normals (uniform on the sphere, 200,000 contacts, equal forces): every
// anisotropy is zero up to sampling noise, of order 1/sqrt(N_c) = 0.002 per component: bound 0.02.
TEST(Fabric, IsotropicRandomSetHasNoAnisotropy) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> gauss;
  ContactSet s;
  s.dim = 3;
  s.n_particles = 50000;
  s.volume = 1.0;
  for (int k = 0; k < 200000; ++k) {
    Vec3 n{gauss(rng), gauss(rng), gauss(rng)};
    n = (1.0 / norm(n)) * n;
    s.contacts.push_back(contact(k % 50000, (k * 7 + 1) % 50000, n, 1.0));
  }
  const FabricMeasures m = measure_fabric(s);
  EXPECT_LT(m.fabric.magnitude, 0.02);
  EXPECT_LT(m.normal_force.magnitude, 0.02);
  EXPECT_LT(m.q_over_p, 0.02);
  EXPECT_DOUBLE_EQ(m.coordination, 8.0);
}

// 2D hand-built set: contact directions with density E(θ) = (1/2π)(1 + a_c cos 2(θ − θ_c)),
// normal forces f_0 (1 + a_n cos 2(θ − θ_n)), tangential (along t = (−sin θ, cos θ))
// −f_0 a_t sin 2(θ − θ_t) (Rothenburg & Bathurst 1989). θ sampled at the quantiles of E
// (inverse distribution, 100,000 contacts): the estimators return the three anisotropies and
// directions, and the first-order estimate ½(a_c + a_n + a_t) of q/p (the three coaxial here) is
// the contacts' q/p up to second-order terms.
TEST(Fabric, HandBuilt2DSetReturnsItsAnisotropies) {
  const double ac = 0.3, an = 0.2, at = 0.1, thc = 30.0 * kPi / 180.0;
  ContactSet s;
  s.dim = 2;
  s.shear_axis_g = 1;
  s.n_particles = 20000;
  s.volume = 50.0;
  const int nc = 100000;
  for (int k = 0; k < nc; ++k) {
    // the CDF of E, C(θ) = (θ + (a/2) sin 2(θ − θ_c) + (a/2) sin 2θ_c)/(2π) on [0, 2π), inverted by Newton
    const double u = (k + 0.5) / nc * 2.0 * kPi;
    double th = u;
    for (int it = 0; it < 50; ++it)
      th -= (th + 0.5 * ac * (std::sin(2 * (th - thc)) + std::sin(2 * thc)) - u) / (1 + ac * std::cos(2 * (th - thc)));
    const Vec3 n = unit2(th), t{-std::sin(th), std::cos(th), 0.0};
    const double fn = 1.0 + an * std::cos(2 * (th - thc));
    const double ft = -at * std::sin(2 * (th - thc));
    s.contacts.push_back(contact(k % 20000, (k + 1) % 20000, n, fn, ft * t));
  }
  const FabricMeasures m = measure_fabric(s);
  EXPECT_NEAR(m.fabric.magnitude, ac, 1e-6);
  EXPECT_NEAR(m.fabric.direction_deg, 30.0, 1e-4);
  EXPECT_NEAR(m.normal_force.magnitude, an, 1e-6);
  EXPECT_NEAR(m.normal_force.direction_deg, 30.0, 1e-4);
  EXPECT_NEAR(m.tangential_force.magnitude, at, 1e-6);
  EXPECT_NEAR(m.tangential_force.direction_deg, 30.0, 1e-4);
  EXPECT_NEAR(m.q_over_p_sff, 0.5 * (ac + an + at), 1e-6);
  // exact Love–Weber q/p of these densities: ½(a_c + a_n + a_t) + ½ a_c a_n ... / (1 + ½ a_c a_n):
  // second order in the anisotropies, 0.03 here at most
  EXPECT_NEAR(m.q_over_p, m.q_over_p_sff, 0.03);
}

// 3D axisymmetric set about z: E(n) = (1/4π)(1 + a_c P₂-like term) with a^c = a_c diag(−⅓, −⅓, ⅔),
// i.e. density ∝ 1 + a_c (cos² φ − ⅓) in the polar angle φ from z; sampled at quantiles of
// cos φ and a golden-angle azimuth. a_c and the direction (z, i.e. 90° from x in the x–z plane)
// come back.
TEST(Fabric, HandBuilt3DAxisymmetricSet) {
  const double ac = 0.4;
  ContactSet s;
  s.dim = 3;
  s.n_particles = 10000;
  s.volume = 1.0;
  const int nc = 200000;
  for (int k = 0; k < nc; ++k) {
    // density of c = cos φ on [−1, 1]: ½ (1 + a_c (c² − ⅓)); CDF ½[(c + 1)(1 − a_c/3) + a_c (c³ + 1)/3]
    const double u = (k + 0.5) / nc;
    double c = 2 * u - 1;
    for (int it = 0; it < 60; ++it) {
      const double F = 0.5 * ((c + 1) * (1 - ac / 3) + ac * (c * c * c + 1) / 3) - u;
      c -= F / (0.5 * (1 + ac * (c * c - 1.0 / 3.0)));
    }
    const double phi = k * kPi * (3.0 - std::sqrt(5.0)), sn = std::sqrt(std::max(0.0, 1 - c * c));
    s.contacts.push_back(contact(k % 10000, (k + 3) % 10000, {sn * std::cos(phi), sn * std::sin(phi), c}, 1.0));
  }
  const FabricMeasures m = measure_fabric(s);
  EXPECT_NEAR(m.fabric.magnitude, ac, 2e-3);
  EXPECT_NEAR(std::abs(m.fabric.direction_deg), 90.0, 0.5);
  EXPECT_NEAR(m.fabric.tensor[2], 2.0 / 3.0 * ac, 2e-3);
  // equal forces: q/p of the Love stress = (2/5) a_c to first order (Ouadfel & Rothenburg 2001)
  EXPECT_NEAR(m.q_over_p_sff, 0.4 * ac, 1e-3);
  EXPECT_NEAR(m.q_over_p, 0.4 * ac, 0.02);
}

TEST(Fabric, RattlersAndGini) {
  ContactSet s;
  s.dim = 2;
  s.shear_axis_g = 1;
  s.n_particles = 6;  // 0–3 in a ring, 4 touches 0 only, 5 touches nothing
  s.volume = 10.0;
  s.contacts = {contact(0, 1, {1, 0, 0}, 0.0), contact(1, 2, {0, 1, 0}, 0.0), contact(2, 3, {-1, 0, 0}, 0.0),
                contact(3, 0, {0, -1, 0}, 4.0), contact(4, 0, {0, 1, 0}, 0.0)};
  const FabricMeasures m = measure_fabric(s);
  EXPECT_DOUBLE_EQ(m.rattler_fraction, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.coordination, 10.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.mechanical_coordination, 9.0 / 4.0);  // 0 has 3 contacts, 1–3 have 2
  // Gini of the compressive forces only ({4}): 0; of {0, 0, 0, 1}-like sets (below): (n − 1)/n
  EXPECT_DOUBLE_EQ(m.gini, 0.0);
  ContactSet t = s;
  for (auto& c : t.contacts) c.f_n = 1e-300;
  t.contacts[3].f_n = 1.0;
  EXPECT_NEAR(measure_fabric(t).gini, 4.0 / 5.0, 1e-12);
}

// Exponentially distributed normal forces (quantiles of P(f) = e^{−f}, mean 1) have an
// exponential tail with decay 1; half-Gaussian ones a Gaussian tail.
TEST(Fabric, ForceDistributionTails) {
  ContactSet s;
  s.dim = 2;
  s.shear_axis_g = 1;
  s.n_particles = 1000;
  s.volume = 1.0;
  const int nc = 100000;
  for (int k = 0; k < nc; ++k) s.contacts.push_back(contact(k % 1000, (k + 1) % 1000, unit2(k), -std::log(1.0 - (k + 0.5) / nc)));
  const FabricMeasures e = measure_fabric(s);
  EXPECT_EQ(e.force_pdf.better_tail, "exponential");
  EXPECT_NEAR(e.force_pdf.exp_decay, 1.0, 0.05);
  EXPECT_GT(e.force_pdf.exp_r2, 0.99);
  // half-normal: f = sqrt(2) erfinv(u), inverted by bisection
  for (int k = 0; k < nc; ++k) {
    const double u = (k + 0.5) / nc;
    double lo = 0, hi = 10;
    for (int it = 0; it < 80; ++it) (std::erf((lo + hi) / 2 / std::sqrt(2.0)) < u ? lo : hi) = (lo + hi) / 2;
    s.contacts[k].f_n = lo;
  }
  EXPECT_EQ(measure_fabric(s).force_pdf.better_tail, "gaussian");
}

// fabric.csv: one column per measure, named, in the order of fabric_row.
TEST(Fabric, CsvColumnsMatchTheRow) {
  const FabricMeasures m = measure_fabric(square_lattice(2.0, 1.0));
  const auto row = fabric_row(m);
  ASSERT_EQ(fabric_columns().size(), row.size());
  EXPECT_EQ(std::string(fabric_columns()[1].name), "coordination");
  EXPECT_EQ(row[1], m.coordination);
  EXPECT_EQ(std::string(fabric_columns()[6].name), "a_n");
  EXPECT_EQ(row[6], m.normal_force.magnitude);
  EXPECT_EQ(std::string(fabric_columns()[19].name), "gini");
  EXPECT_EQ(row[19], m.gini);
  const std::string csv = fabric_csv({FabricCurveRow{7, 0.25, row}});
  EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("step,gamma,n_contacts,coordination,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n7,0.25,200,4,"), std::string::npos) << csv;
}

TEST(Fabric, RefusesWhatItCannotMeasure) {
  ContactSet s = square_lattice(1, 1);
  s.contacts[7].n = {2, 0, 0};
  EXPECT_THROW(measure_fabric(s), std::invalid_argument);
  s = square_lattice(1, 1);
  s.contacts[3].f_n = NAN;
  EXPECT_THROW(measure_fabric(s), std::invalid_argument);
  s = square_lattice(1, 1);
  s.volume = 0;
  EXPECT_THROW(measure_fabric(s), std::invalid_argument);
  s.dim = 4;
  EXPECT_THROW(measure_fabric(s), std::invalid_argument);
}

// The contact file: what is written is read back to the last bit; a truncated or altered file
// is refused naming the line.
TEST(Fabric, ContactFileRoundTripAndStrictReading) {
  const auto path = (std::filesystem::temp_directory_path() / "rollbench_fabric_test.contacts").string();
  std::filesystem::remove(path);
  ContactSet s = square_lattice(2.0, 1.0);
  s.contacts[5].rolling_mobilisation = NAN;
  append_contact_frame(path, 10, s);
  append_contact_frame(path, 20, square_lattice(1.0, 1.0));
  const auto frames = read_contact_frames(path);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].step, 10);
  EXPECT_EQ(frames[1].step, 20);
  EXPECT_EQ(frames[0].set.contacts.size(), s.contacts.size());
  EXPECT_EQ(frames[0].set.contacts[17].f_n, s.contacts[17].f_n);
  EXPECT_TRUE(std::isnan(frames[0].set.contacts[5].rolling_mobilisation));
  EXPECT_EQ(measure_fabric(frames[0].set).q_over_p, measure_fabric(s).q_over_p);
  // truncated: the last line cut
  std::ifstream in(path);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path, std::ios::trunc) << all.substr(0, all.size() - 30);
  try {
    read_contact_frames(path);
    ADD_FAILURE() << "a truncated file was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace rollbench::assemblies
