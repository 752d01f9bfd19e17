// rollbench — micro-structure measures of a contact set (fabric.hpp; derivations docs/fabric.md).
#include "rollbench/assemblies/fabric.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "rollbench/util/constants.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::assemblies {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Sym3 outer_sym(const Vec3& a, const Vec3& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z, 0.5 * (a.x * b.y + a.y * b.x), 0.5 * (a.x * b.z + a.z * b.x),
          0.5 * (a.y * b.z + a.z * b.y)};
}
void add_scaled(Sym3& s, const Sym3& t, double c) {
  for (int k = 0; k < 6; ++k) s[k] += c * t[k];
}
double trace(const Sym3& s, int dim) { return s[0] + s[1] + (dim == 3 ? s[2] : 0.0); }
Sym3 deviator(Sym3 s, int dim) {
  const double m = trace(s, dim) / dim;
  s[0] -= m;
  s[1] -= m;
  if (dim == 3) s[2] -= m;
  return s;
}
// a : n⊗n
double contract(const Sym3& a, const Vec3& n) {
  return a[0] * n.x * n.x + a[1] * n.y * n.y + a[2] * n.z * n.z +
         2.0 * (a[3] * n.x * n.y + a[4] * n.x * n.z + a[5] * n.y * n.z);
}
double double_dot(const Sym3& a) {
  return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + 2.0 * (a[3] * a[3] + a[4] * a[4] + a[5] * a[5]);
}
// 2D sqrt(½ a:a), 3D sqrt(3/2 a:a) (fabric.hpp)
double magnitude(const Sym3& a, int dim) { return std::sqrt((dim == 2 ? 0.5 : 1.5) * double_dot(a)); }
// the major principal direction of the (x, g) block, degrees in (−90, 90]
double direction_deg(const Sym3& a, int g) {
  const double axx = a[0], agg = a[g], axg = g == 1 ? a[3] : a[4];
  double th = 0.5 * std::atan2(2.0 * axg, axx - agg) * 180.0 / kPi;
  if (th <= -90.0) th += 180.0;
  return th;
}
Anisotropy anisotropy(const Sym3& a, int dim, int g) { return {a, magnitude(a, dim), direction_deg(a, g)}; }

double kappa(int dim) { return dim == 2 ? 4.0 : 7.5; }   // a = κ F'
double lambda(int dim) { return dim == 2 ? 4.0 : 5.0; }  // a^t = λ G^t / tr G^n

Anisotropy fabric_of(const std::vector<const ContactRecord*>& cs, int dim, int g) {
  if (cs.empty()) return {};
  Sym3 F{};
  for (const auto* c : cs) add_scaled(F, outer_sym(c->n, c->n), 1.0 / static_cast<double>(cs.size()));
  Sym3 a = deviator(F, dim);
  for (double& v : a) v *= kappa(dim);
  return anisotropy(a, dim, g);
}

// least squares y = c0 + c1 x: returns c1 and r²
void fit_line(const std::vector<double>& x, const std::vector<double>& y, double& slope, double& r2) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k];
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  slope = sxy / sxx;
  r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
}

// A tail bin enters the fits only with this many forces or more: ln of a bin holding one or two
// forces far out in the tail is dominated by counting noise.
constexpr double kMinTailCount = 5;

ForceDistribution force_distribution(const std::vector<double>& f, double mean) {
  ForceDistribution d;
  if (f.empty() || !(mean > 0)) return d;
  const double fmax = *std::max_element(f.begin(), f.end()) / mean;
  const std::size_t nb = static_cast<std::size_t>(std::floor(fmax / d.bin_width)) + 1;
  std::vector<double> count(nb, 0.0);
  for (double v : f) count[std::min(nb - 1, static_cast<std::size_t>(std::floor(v / mean / d.bin_width)))] += 1;
  d.density.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) d.density[b] = count[b] / (static_cast<double>(f.size()) * d.bin_width);
  std::vector<double> x, x2, y;
  for (std::size_t b = 0; b < nb; ++b) {
    const double c = (static_cast<double>(b) + 0.5) * d.bin_width;
    if (c <= 1.0 || count[b] < kMinTailCount) continue;
    x.push_back(c);
    x2.push_back(c * c);
    y.push_back(std::log(d.density[b]));
  }
  if (x.size() < 3) return d;
  double s = 0;
  fit_line(x, y, s, d.exp_r2);
  d.exp_decay = -s;
  fit_line(x2, y, s, d.gauss_r2);
  d.gauss_width = s < 0 ? std::sqrt(-1.0 / (2.0 * s)) : kNaN;
  d.better_tail = d.exp_r2 >= d.gauss_r2 ? "exponential" : "gaussian";
  return d;
}

double gini_of(std::vector<double> x) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  double s = 0, w = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    s += x[k];
    w += static_cast<double>(k + 1) * x[k];
  }
  const double n = static_cast<double>(x.size());
  return s > 0 ? 2.0 * w / (n * s) - (n + 1.0) / n : 0.0;
}

void check(const ContactSet& set) {
  if (set.dim != 2 && set.dim != 3)
    throw std::invalid_argument("fabric: dim = " + std::to_string(set.dim) + " is not allowed; allowed 2 or 3");
  if (set.n_particles == 0) throw std::invalid_argument("fabric: no particles (n_particles = 0)");
  if (!(set.volume > 0) || !std::isfinite(set.volume))
    throw std::invalid_argument("fabric: volume = " + format_number(set.volume) + " is not allowed; allowed > 0");
  for (std::size_t k = 0; k < set.contacts.size(); ++k) {
    const ContactRecord& c = set.contacts[k];
    const std::string who = "fabric: contact " + std::to_string(k) + " (" + std::to_string(c.id_i) + ", " + std::to_string(c.id_j) + ")";
    if (std::abs(norm(c.n) - 1.0) > 1e-6) throw std::invalid_argument(who + ": |n| = " + format_number(norm(c.n)) + ", not a unit normal");
    const double vals[] = {c.f_n, c.f_t.x, c.f_t.y, c.f_t.z, c.branch.x, c.branch.y, c.branch.z};
    for (double v : vals)
      if (!std::isfinite(v)) throw std::invalid_argument(who + ": a force or branch component is " + format_number(v));
  }
}

}  // namespace

FabricMeasures measure_fabric(const ContactSet& set) {
  check(set);
  const int dim = set.dim, g = set.shear_axis_g;
  FabricMeasures m;
  m.n_contacts = set.contacts.size();
  // coordination and rattlers
  std::unordered_map<std::int64_t, int> count;
  for (const auto& c : set.contacts) {
    ++count[c.id_i];
    if (c.id_j >= 0) ++count[c.id_j];
  }
  std::size_t held = 0;
  double ends = 0, held_ends = 0;
  for (const auto& [id, k] : count) {
    ends += k;
    if (k >= 2) ++held, held_ends += k;
  }
  const double N = static_cast<double>(set.n_particles);
  m.coordination = ends / N;
  m.rattler_fraction = (N - static_cast<double>(held)) / N;
  m.mechanical_coordination = held > 0 ? held_ends / static_cast<double>(held) : 0.0;
  if (set.contacts.empty()) {
    m.q_over_p = m.q_over_p_sff = m.rolling_mobilisation = m.gini = kNaN;
    return m;
  }
  std::vector<const ContactRecord*> all;
  for (const auto& c : set.contacts) all.push_back(&c);
  m.fabric = fabric_of(all, dim, g);
  // force tensors, each contact weighted by 1/(1 + a^c:nn) (fabric.hpp)
  Sym3 Gn{}, Gt{}, sigma{};
  const double inv_nc = 1.0 / static_cast<double>(set.contacts.size());
  double fsum = 0, mob = 0, rmob = 0;
  std::size_t n_mob = 0, n_rmob = 0, n_slide = 0;
  std::vector<double> compressive;
  for (const auto& c : set.contacts) {
    const double w = 1.0 / (1.0 + contract(m.fabric.tensor, c.n));
    add_scaled(Gn, outer_sym(c.n, c.n), c.f_n * w * inv_nc);
    add_scaled(Gt, outer_sym(c.f_t, c.n), w * inv_nc);
    add_scaled(sigma, outer_sym(c.f_n * c.n + c.f_t, c.branch), 1.0 / set.volume);
    fsum += c.f_n;
    if (c.f_n > 0) {
      compressive.push_back(c.f_n);
      mob += c.friction_mobilisation;
      ++n_mob;
      if (c.sliding) ++n_slide;
    }
    if (std::isfinite(c.rolling_mobilisation)) rmob += c.rolling_mobilisation, ++n_rmob;
  }
  const double trGn = trace(Gn, dim);
  Sym3 an = deviator(Gn, dim), at = Gt;
  for (int k = 0; k < 6; ++k) {
    an[k] *= trGn != 0 ? kappa(dim) / trGn : kNaN;
    at[k] *= trGn != 0 ? lambda(dim) / trGn : kNaN;
  }
  at = deviator(at, dim);  // G^t is traceless in the model; its data trace (f_t ⊥ n) is zero too
  m.normal_force = anisotropy(an, dim, g);
  m.tangential_force = anisotropy(at, dim, g);
  // stress ratios
  const double p = trace(sigma, dim) / dim;
  m.q_over_p = p != 0 ? magnitude(deviator(sigma, dim), dim) / p : kNaN;
  Sym3 s_sff{};
  const double ct = dim == 2 ? 1.0 : 1.5, pre = dim == 2 ? 0.5 : 0.4;
  for (int k = 0; k < 6; ++k) s_sff[k] = pre * (m.fabric.tensor[k] + an[k] + ct * at[k]);
  m.q_over_p_sff = magnitude(s_sff, dim);
  // mobilisation, strong network, distribution
  m.mean_normal_force = fsum * inv_nc;
  m.friction_mobilisation = n_mob ? mob / static_cast<double>(n_mob) : kNaN;
  m.sliding_fraction = n_mob ? static_cast<double>(n_slide) / static_cast<double>(n_mob) : kNaN;
  m.rolling_mobilisation = n_rmob ? rmob / static_cast<double>(n_rmob) : kNaN;
  std::vector<const ContactRecord*> strong;
  for (const auto& c : set.contacts)
    if (c.f_n > m.mean_normal_force) strong.push_back(&c);
  m.strong_fraction = static_cast<double>(strong.size()) * inv_nc;
  m.strong_fabric = fabric_of(strong, dim, g);
  m.gini = gini_of(compressive);
  m.force_pdf = force_distribution(compressive, m.mean_normal_force);
  return m;
}

const std::vector<FabricColumn>& fabric_columns() {
  static const std::vector<FabricColumn> cols{
      {"n_contacts", "-", "contacts, wall contacts included"},
      {"coordination", "-", "Z = (2 N_pp + N_pw)/N"},
      {"mechanical_coordination", "-", "Z over the particles with >= 2 contacts"},
      {"rattler_fraction", "-", "particles with 0 or 1 contact / N"},
      {"a_c", "-", "fabric anisotropy"},
      {"theta_c", "deg", "major fabric direction in the shear plane, from +x"},
      {"a_n", "-", "normal-force anisotropy"},
      {"theta_n", "deg", "its direction"},
      {"a_t", "-", "tangential-force anisotropy"},
      {"theta_t", "deg", "its direction"},
      {"q_over_p_contacts", "-", "q/p of the contacts' Love-Weber stress"},
      {"q_over_p_sff", "-", "stress-force-fabric estimate of q/p (first order)"},
      {"mean_normal_force", "N", "mean f_n over the contacts"},
      {"friction_mobilisation", "-", "mean |f_t|/(mu F_n^lim)"},
      {"sliding_fraction", "-", "contacts at the Coulomb limit"},
      {"rolling_mobilisation", "-", "mean |M_r|/M_r,max (NaN: no limit)"},
      {"strong_fraction", "-", "contacts with f_n > mean"},
      {"a_c_strong", "-", "fabric anisotropy of the strong contacts"},
      {"theta_c_strong", "deg", "its direction"},
      {"gini", "-", "Gini coefficient of the normal forces"},
      {"tail_exp_decay", "-", "beta of P ~ exp(-beta f/<f>) for f > <f>"},
      {"tail_exp_r2", "-", "r^2 of the exponential tail fit"},
      {"tail_gauss_r2", "-", "r^2 of the Gaussian tail fit"},
  };
  if (cols.size() != kFabricColumns) throw std::logic_error("fabric_columns: the list and kFabricColumns differ");
  return cols;
}

std::string fabric_csv(const std::vector<FabricCurveRow>& rows) {
  std::ostringstream o;
  o << "step,gamma";
  for (const auto& c : fabric_columns()) o << "," << c.name;
  o << "\n";
  for (const auto& r : rows) {
    o << r.step << "," << format_number(r.gamma, 12);
    for (double v : r.values) o << "," << format_number(v, 12);
    o << "\n";
  }
  return o.str();
}

std::array<double, kFabricColumns> fabric_row(const FabricMeasures& m) {
  return {static_cast<double>(m.n_contacts), m.coordination, m.mechanical_coordination, m.rattler_fraction,
          m.fabric.magnitude, m.fabric.direction_deg, m.normal_force.magnitude, m.normal_force.direction_deg,
          m.tangential_force.magnitude, m.tangential_force.direction_deg, m.q_over_p, m.q_over_p_sff,
          m.mean_normal_force, m.friction_mobilisation, m.sliding_fraction, m.rolling_mobilisation,
          m.strong_fraction, m.strong_fabric.magnitude, m.strong_fabric.direction_deg, m.gini,
          m.force_pdf.exp_decay, m.force_pdf.exp_r2, m.force_pdf.gauss_r2};
}

// ---------------------------------------------------------------------------------------------
// The contact file

namespace {
constexpr const char* kEntries =
    "ITEM: ENTRIES id_i id_j nx ny nz lx ly lz fn ftx fty ftz mobilisation sliding rolling_mobilisation";
}

void append_contact_frame(const std::string& path, std::int64_t step, const ContactSet& set) {
  std::ofstream o(path, std::ios::app);
  if (!o) throw std::runtime_error("cannot write '" + path + "': cannot open the contact file to append");
  o.precision(17);
  o << "ITEM: TIMESTEP\n" << step << "\n";
  o << "ITEM: ROLLBENCH CONTACTS dim particles volume shear_axis\n"
    << set.dim << " " << set.n_particles << " " << set.volume << " " << set.shear_axis_g << "\n";
  o << "ITEM: NUMBER OF ENTRIES\n" << set.contacts.size() << "\n" << kEntries << "\n";
  for (const auto& c : set.contacts)
    o << c.id_i << " " << c.id_j << " " << c.n.x << " " << c.n.y << " " << c.n.z << " " << c.branch.x << " " << c.branch.y
      << " " << c.branch.z << " " << c.f_n << " " << c.f_t.x << " " << c.f_t.y << " " << c.f_t.z << " "
      << c.friction_mobilisation << " " << (c.sliding ? 1 : 0) << " " << c.rolling_mobilisation << "\n";
  o.close();
  if (o.fail()) throw std::runtime_error("cannot write '" + path + "': appending a contact frame failed (disk full?)");
}

std::vector<ContactFrame> read_contact_frames(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open the contact file '" + path + "'");
  std::vector<ContactFrame> frames;
  std::string line;
  long lineno = 0;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(path + ": line " + std::to_string(lineno) + ": " + what);
  };
  const auto next = [&](const char* what) {
    ++lineno;
    if (!std::getline(in, line)) fail(std::string("the file ends where ") + what + " was expected (truncated?)");
  };
  const auto expect = [&](const std::string& header) {
    next(header.c_str());
    if (line != header) fail("'" + line + "' where '" + header + "' was expected");
  };
  while (true) {
    if (!std::getline(in, line)) break;
    ++lineno;
    if (line != "ITEM: TIMESTEP") fail("'" + line + "' where 'ITEM: TIMESTEP' was expected");
    ContactFrame fr;
    next("the step");
    {
      std::istringstream s(line);
      if (!(s >> fr.step) || !(s >> std::ws).eof()) fail("'" + line + "' is not a step number");
    }
    expect("ITEM: ROLLBENCH CONTACTS dim particles volume shear_axis");
    next("dim particles volume shear_axis");
    {
      std::istringstream s(line);
      long long np = 0;
      if (!(s >> fr.set.dim >> np >> fr.set.volume >> fr.set.shear_axis_g) || !(s >> std::ws).eof() || np <= 0)
        fail("'" + line + "' is not 'dim particles volume shear_axis'");
      fr.set.n_particles = static_cast<std::size_t>(np);
    }
    expect("ITEM: NUMBER OF ENTRIES");
    next("the number of entries");
    long long ne = -1;
    {
      std::istringstream s(line);
      if (!(s >> ne) || !(s >> std::ws).eof() || ne < 0) fail("'" + line + "' is not a count of entries");
    }
    expect(kEntries);
    fr.set.contacts.resize(static_cast<std::size_t>(ne));
    for (auto& c : fr.set.contacts) {
      next("a contact entry");
      std::istringstream s(line);
      if (!(s >> c.id_i >> c.id_j >> c.n.x >> c.n.y >> c.n.z >> c.branch.x >> c.branch.y >> c.branch.z >> c.f_n >> c.f_t.x >>
            c.f_t.y >> c.f_t.z >> c.friction_mobilisation))
        fail("a contact entry needs 15 numbers: '" + line + "'");
      int sliding = -1;
      if (!(s >> sliding) || (sliding != 0 && sliding != 1)) fail("the sliding flag must be 0 or 1: '" + line + "'");
      c.sliding = sliding == 1;
      std::string r;
      s >> r;
      if (r == "nan" || r == "-nan") c.rolling_mobilisation = kNaN;
      else {
        std::size_t used = 0;
        try {
          c.rolling_mobilisation = std::stod(r, &used);
        } catch (const std::logic_error&) {
          used = 0;
        }
        if (r.empty() || used != r.size()) fail("a contact entry needs 15 numbers: '" + line + "'");
      }
      if (!(s >> std::ws).eof()) fail("more than 15 numbers in a contact entry: '" + line + "'");
    }
    frames.push_back(std::move(fr));
  }
  if (frames.empty()) throw std::invalid_argument(path + ": no frame (an empty contact file)");
  return frames;
}

}  // namespace rollbench::assemblies
