// rollbench — Sample: checks, save/load, LAMMPS data files, curve CSV.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/laws/params.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/checksum.hpp"
#include "rollbench/util/particle.hpp"

namespace rollbench::assemblies {

namespace {
std::string num(double v) { return format_number(v); }
}  // namespace

double Sample::mean_diameter() const {
  double s = 0;
  for (double r : radius) s += 2 * r;
  return radius.empty() ? 0 : s / static_cast<double>(radius.size());
}
double Sample::solid_volume() const {
  double s = 0;
  for (double r : radius) s += particle_volume(dim, r);
  return s;
}
double Sample::box_volume() const {
  const Vec3 e = hi - lo;
  return dim == 3 ? e.x * e.y * e.z : e.x * e.y;
}

void Sample::validate(double overlap_tolerance) const {
  const std::size_t N = size();
  if (dim != 2 && dim != 3) throw InputError("sample: 'dim' = " + std::to_string(dim) + " is not allowed; 2 or 3");
  if (N == 0) throw InputError("sample: no particles");
  if (x.size() != N || v.size() != N || w.size() != N || density.size() != N || id.size() != N)
    throw InputError("sample: per-particle arrays differ in length");
  const Vec3 e = hi - lo;
  if (!(e.x > 0 && e.y > 0 && (dim == 2 || e.z > 0)))
    throw InputError("sample: box edges must be positive, got " + num(e.x) + ", " + num(e.y) + ", " + num(e.z));
  double rmin = INFINITY, rmax = 0;
  for (std::size_t p = 0; p < N; ++p) {
    if (!(radius[p] > 0) || !std::isfinite(radius[p]))
      throw InputError("sample: particle id " + std::to_string(id[p]) + " has radius " + num(radius[p]) +
                       "; a radius must be positive and finite");
    if (!(density[p] > 0) || !std::isfinite(density[p]))
      throw InputError("sample: particle id " + std::to_string(id[p]) + " has density " + num(density[p]) +
                       "; allowed (0, inf) kg/m^3");
    if (!is_finite(x[p]) || !is_finite(v[p]) || !is_finite(w[p]))
      throw InputError("sample: particle id " + std::to_string(id[p]) + " has a non-finite position or velocity");
    rmin = std::min(rmin, radius[p]);
    rmax = std::max(rmax, radius[p]);
  }
  {
    std::vector<std::int64_t> ids = id;
    std::sort(ids.begin(), ids.end());
    for (std::size_t k = 1; k < N; ++k)
      if (ids[k] == ids[k - 1]) throw InputError("sample: particle id " + std::to_string(ids[k]) + " appears twice");
  }
  // overlaps beyond tol · R_min (cell hash of edge 2 R_max, minimum image on periodic axes)
  const int G = dim - 1;
  const double cell = 2 * rmax;
  const double Lb[3] = {e.x, e.y, dim == 3 ? e.z : 1.0};
  const double lob[3] = {lo.x, lo.y, dim == 3 ? lo.z : 0.0};
  int nc[3];
  for (int a = 0; a < 3; ++a) nc[a] = a < dim ? std::max(1, static_cast<int>(Lb[a] / cell)) : 1;
  auto coord = [&](const Vec3& q, int a) {
    const double c = a == 0 ? q.x : (a == 1 ? q.y : q.z);
    double u = (c - lob[a]) / Lb[a];
    u -= std::floor(u);
    return std::min(nc[a] - 1, static_cast<int>(u * nc[a]));
  };
  std::unordered_map<long, std::vector<std::size_t>> grid;
  auto key = [&](int a, int b, int c) { return (static_cast<long>(c) * nc[1] + b) * nc[0] + a; };
  for (std::size_t p = 0; p < N; ++p) grid[key(coord(x[p], 0), coord(x[p], 1), coord(x[p], 2))].push_back(p);
  const double tol = overlap_tolerance * rmin;
  for (std::size_t p = 0; p < N; ++p) {
    const int c0 = coord(x[p], 0), c1 = coord(x[p], 1), c2 = coord(x[p], 2);
    for (int d0 = -1; d0 <= 1; ++d0)
      for (int d1 = -1; d1 <= 1; ++d1)
        for (int d2 = (dim == 3 ? -1 : 0); d2 <= (dim == 3 ? 1 : 0); ++d2) {
          const int a = (c0 + d0 + nc[0]) % nc[0], b = (c1 + d1 + nc[1]) % nc[1], c = (c2 + d2 + nc[2]) % nc[2];
          if ((nc[0] < 3 && d0 != 0) || (nc[1] < 3 && d1 != 0) || (nc[2] < 3 && d2 != 0)) continue;
          auto it = grid.find(key(a, b, c));
          if (it == grid.end()) continue;
          for (std::size_t q : it->second) {
            if (q <= p) continue;
            Vec3 d = x[p] - x[q];
            // minimum image on periodic axes (walls: g is not periodic; LE images are checked
            // with zero offset, as the sample is written before any shear)
            if (boundary != Boundary::box) d.x -= Lb[0] * std::nearbyint(d.x / Lb[0]);
            if (dim == 3 || boundary == Boundary::lees_edwards) d.y -= Lb[1] * std::nearbyint(d.y / Lb[1]);
            if (dim == 3 && (boundary == Boundary::lees_edwards || G != 2)) d.z -= Lb[2] * std::nearbyint(d.z / Lb[2]);
            const double ov = radius[p] + radius[q] - norm(d);
            if (ov > tol)
              throw InputError("sample: particles id " + std::to_string(id[p]) + " and " + std::to_string(id[q]) +
                               " overlap by " + num(ov) + " m, more than the tolerance " + num(tol) + " m (" +
                               num(overlap_tolerance) + " R_min)");
          }
        }
  }
  if (boundary != Boundary::lees_edwards) {
    const double glo = G == 1 ? lo.y : lo.z, ghi = G == 1 ? hi.y : hi.z;
    const bool box = boundary == Boundary::box;  // also walls normal to x
    for (std::size_t p = 0; p < N; ++p) {
      const double g = G == 1 ? x[p].y : x[p].z;
      double ov = std::max(radius[p] - (g - glo), radius[p] - (ghi - g));
      if (box) ov = std::max({ov, radius[p] - (x[p].x - lo.x), radius[p] - (hi.x - x[p].x)});
      if (ov > tol)
        throw InputError("sample: particle id " + std::to_string(id[p]) + " overlaps a wall by " + num(ov) +
                         " m, more than the tolerance " + num(tol) + " m");
    }
  }
}

// Format 2 (docs: assemblies/README.md): the version-1 text, then `checksum <16 hex digits>`
// (FNV-1a 64 of every byte before that line, util/checksum.hpp) and `end`. Version 1 files
// (no checksum) are still read, with every count and value checked.
void Sample::save(const std::string& path) const {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "rollbench-sample 2\n";
  o << "dim " << dim << "\nboundary " << to_string(boundary) << "\n";
  o << "lo " << lo.x << " " << lo.y << " " << lo.z << "\nhi " << hi.x << " " << hi.y << " " << hi.z << "\n";
  o << "pressure " << pressure << "\nvolume_fraction " << volume_fraction << "\nprep_friction " << prep_friction
    << "\nseed " << seed << "\n";
  o << "particles " << size() << "\n";
  o << "# id radius density x y z vx vy vz wx wy wz\n";
  for (std::size_t p = 0; p < size(); ++p)
    o << id[p] << " " << radius[p] << " " << density[p] << " " << x[p].x << " " << x[p].y << " " << x[p].z << " "
      << v[p].x << " " << v[p].y << " " << v[p].z << " " << w[p].x << " " << w[p].y << " " << w[p].z << "\n";
  std::string text = o.str();
  text += "checksum " + checksum_hex(fnv1a64(text)) + "\nend\n";
  write_file_atomic(path, text);
}

namespace {
// One `key values...` header line of a sample file: the key must be the one expected and every
// value must parse, with nothing left over.
template <class... T>
void header_line(std::istream& in, const std::string& path, const char* key, const char* allowed, T&... values) {
  std::string line;
  if (!std::getline(in, line))
    throw InputError("sample file '" + path + "' ends before its '" + key + "' line (truncated)");
  std::istringstream ls(line);
  std::string word;
  ls >> word;
  bool ok = word == key;
  ((ok = ok && static_cast<bool>(ls >> values)), ...);
  std::string rest;
  if (!ok || (ls >> rest))
    throw InputError("sample file '" + path + "': line '" + line + "' is not allowed; allowed '" + key + " " + allowed + "'");
}
}  // namespace

Sample Sample::load(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError("sample file '" + path + "' cannot be opened");
  std::ostringstream all;
  all << file.rdbuf();
  const std::string text = all.str();
  std::istringstream in(text);
  Sample s;
  std::string word, b, line;
  int version = 0;
  {
    std::getline(in, line);
    std::istringstream ls(line);
    ls >> word >> version;
    if (word != "rollbench-sample" || (version != 1 && version != 2))
      throw InputError("'" + path + "' is not a rollbench sample file (first line '" + line.substr(0, 60) +
                       "'; allowed 'rollbench-sample 1' or 'rollbench-sample 2')");
  }
  if (version == 2) {
    const auto at = text.rfind("\nchecksum ");
    if (at == std::string::npos)
      throw InputError("sample file '" + path + "' has no 'checksum' line (truncated or corrupt); prepare the sample again");
    // the file ends with exactly "checksum <16 hex digits>\nend\n"
    const std::string tail = text.substr(at + 1);
    const std::string hex = tail.size() == 9 + 16 + 5 ? tail.substr(9, 16) : tail.substr(9, tail.find('\n', 9) - 9);
    const std::string want = checksum_hex(fnv1a64(std::string_view(text).substr(0, at + 1)));
    if (tail != "checksum " + want + "\nend\n")
      throw InputError("sample file '" + path + "' is corrupt: its checksum is '" + hex + "', its contents give '" + want +
                       "' (a changed or truncated file); prepare the sample again");
  }
  std::size_t n = 0;
  header_line(in, path, "dim", "2|3", s.dim);
  header_line(in, path, "boundary", "lees_edwards|walls|box", b);
  s.boundary = boundary_from_string(b);
  header_line(in, path, "lo", "x y z", s.lo.x, s.lo.y, s.lo.z);
  header_line(in, path, "hi", "x y z", s.hi.x, s.hi.y, s.hi.z);
  header_line(in, path, "pressure", "P", s.pressure);
  header_line(in, path, "volume_fraction", "phi", s.volume_fraction);
  header_line(in, path, "prep_friction", "mu", s.prep_friction);
  header_line(in, path, "seed", "a whole number >= 0", s.seed);
  {
    // the count, as a whole number that the file can hold (a particle line is at least 24 bytes)
    std::getline(in, line);
    std::istringstream ls(line);
    std::string count, rest;
    ls >> word >> count;
    const bool digits = !count.empty() && count.find_first_not_of("0123456789") == std::string::npos && count.size() < 19;
    if (word != "particles" || !digits || (ls >> rest))
      throw InputError("sample file '" + path + "': line '" + line + "' is not allowed; allowed 'particles N', N a whole number");
    n = std::stoull(count);
    if (n > text.size() / 24)
      throw InputError("sample file '" + path + "' says 'particles " + count + "', more than its " +
                       std::to_string(text.size()) + " bytes can hold (a particle line is at least 24 bytes)");
  }
  std::getline(in, line);  // column comment
  s.id.resize(n); s.radius.resize(n); s.density.resize(n); s.x.resize(n); s.v.resize(n); s.w.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::getline(in, line) || line == "end" || line.rfind("checksum", 0) == 0)
      throw InputError("sample file '" + path + "' says 'particles " + std::to_string(n) + "' but holds " +
                       std::to_string(p) + " particle lines");
    std::istringstream ls(line);
    std::string rest;
    if (!(ls >> s.id[p] >> s.radius[p] >> s.density[p] >> s.x[p].x >> s.x[p].y >> s.x[p].z >> s.v[p].x >> s.v[p].y >>
          s.v[p].z >> s.w[p].x >> s.w[p].y >> s.w[p].z) || (ls >> rest))
      throw InputError("sample file '" + path + "': particle line " + std::to_string(p + 1) + " '" + line.substr(0, 120) +
                       "' is not allowed; allowed 12 numbers: id radius density x y z vx vy vz wx wy wz");
  }
  std::getline(in, line);
  if (version == 2 && line.rfind("checksum", 0) == 0) std::getline(in, line);
  if (line != "end")
    throw InputError("sample file '" + path + "' says 'particles " + std::to_string(n) + "' but line " +
                     std::to_string(n + 12) + " is '" + line.substr(0, 120) + "', not 'end' (more particle lines than the count, or truncated)");
  try {
    s.validate();
  } catch (const InputError& e) {
    throw InputError("sample file '" + path + "': " + e.what());
  }
  return s;
}

void write_lammps_data(const Sample& s, const std::string& path) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "LAMMPS data file written by rollbench (" << s.dim << "D, " << to_string(s.boundary)
    << "; atom_style sphere: id type diameter density x y z)\n\n";
  o << s.size() << " atoms\n1 atom types\n\n";
  o << s.lo.x << " " << s.hi.x << " xlo xhi\n" << s.lo.y << " " << s.hi.y << " ylo yhi\n";
  if (s.dim == 3) o << s.lo.z << " " << s.hi.z << " zlo zhi\n";
  else o << "-0.5 0.5 zlo zhi\n";  // LAMMPS 2D: z = 0 inside a unit slab
  o << "\nAtoms # sphere\n\n";
  for (std::size_t p = 0; p < s.size(); ++p)
    o << s.id[p] << " 1 " << 2 * s.radius[p] << " " << s.density[p] << " " << s.x[p].x << " " << s.x[p].y << " "
      << (s.dim == 3 ? s.x[p].z : 0.0) << "\n";
  o << "\nVelocities\n\n";
  for (std::size_t p = 0; p < s.size(); ++p)
    o << s.id[p] << " " << s.v[p].x << " " << s.v[p].y << " " << s.v[p].z << " " << s.w[p].x << " " << s.w[p].y << " "
      << s.w[p].z << "\n";
  write_file_atomic(path, o.str());
}

Sample read_lammps_data(const std::string& path, int dim, Boundary boundary) {
  std::ifstream in(path);
  if (!in) throw InputError("LAMMPS data file '" + path + "' cannot be opened");
  if (dim != 2 && dim != 3) throw InputError("read_lammps_data: 'dim' = " + std::to_string(dim) + "; 2 or 3");
  Sample s;
  s.dim = dim;
  s.boundary = boundary;
  std::string line;
  std::getline(in, line);  // title
  std::size_t natoms = 0;
  bool have_atoms = false, have_count = false;
  std::error_code size_ec;
  const auto file_bytes = static_cast<std::size_t>(std::filesystem::file_size(path, size_ec));
  std::unordered_map<std::int64_t, std::size_t> index;
  auto strip = [](std::string l) {
    const auto h = l.find('#');
    if (h != std::string::npos) l = l.substr(0, h);
    return l;
  };
  while (std::getline(in, line)) {
    const std::string l = strip(line);
    std::istringstream ls(l);
    std::string a, b, c;
    double v1, v2;
    if (l.find("atoms") != std::string::npos && !(l.find("Atoms") != std::string::npos)) {
      // `N atoms`: N a whole number, nothing else on the line (`2e2 atoms` is not 200)
      std::string count, word, rest;
      ls >> count >> word;
      if (word != "atoms" || (ls >> rest) || count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 18)
        throw InputError("LAMMPS data file '" + path + "': header line '" + line + "' is not allowed; allowed 'N atoms', N a whole number");
      natoms = std::stoull(count);
      if (natoms == 0) throw InputError("LAMMPS data file '" + path + "': header line '" + line + "': 0 atoms; allowed at least 1");
      if (natoms > file_bytes / 14)
        throw InputError("LAMMPS data file '" + path + "': header line '" + line + "' says " + count + " atoms, more than its " +
                         std::to_string(file_bytes) + " bytes can hold (an Atoms line is at least 14 bytes)");
      have_count = true;
    } else if (l.find("xlo xhi") != std::string::npos) {
      if (!(ls >> v1 >> v2)) throw InputError("LAMMPS data file '" + path + "': box line '" + line + "' is not allowed; allowed 'lo hi xlo xhi' (two numbers)");
      s.lo.x = v1; s.hi.x = v2;
    } else if (l.find("ylo yhi") != std::string::npos) {
      if (!(ls >> v1 >> v2)) throw InputError("LAMMPS data file '" + path + "': box line '" + line + "' is not allowed; allowed 'lo hi xlo xhi' (two numbers)");
      s.lo.y = v1; s.hi.y = v2;
    } else if (l.find("zlo zhi") != std::string::npos) {
      if (!(ls >> v1 >> v2)) throw InputError("LAMMPS data file '" + path + "': box line '" + line + "' is not allowed; allowed 'lo hi xlo xhi' (two numbers)");
      if (dim == 3) { s.lo.z = v1; s.hi.z = v2; }
    } else if (l.find("xy xz yz") != std::string::npos) {
      double xy, xz, yz;
      ls >> xy >> xz >> yz;
      if (xy != 0 || xz != 0 || yz != 0)
        throw InputError("LAMMPS data file '" + path + "': a tilted (triclinic) box is not supported");
    } else if (line.rfind("Atoms", 0) == 0) {
      if (line.find("sphere") == std::string::npos && line.find('#') != std::string::npos)
        throw InputError("LAMMPS data file '" + path + "': Atoms section is not atom_style sphere: '" + line + "'");
      if (!have_count) throw InputError("LAMMPS data file '" + path + "': no 'N atoms' header line before the Atoms section");
      std::getline(in, line);  // blank
      s.id.resize(natoms); s.radius.resize(natoms); s.density.resize(natoms);
      s.x.assign(natoms, {}); s.v.assign(natoms, {}); s.w.assign(natoms, {});
      for (std::size_t p = 0; p < natoms; ++p) {
        if (!std::getline(in, line) || strip(line).find_first_not_of(" \t\r") == std::string::npos)
          throw InputError("LAMMPS data file '" + path + "': the Atoms section ends after " + std::to_string(p) +
                           " lines; the header says " + std::to_string(natoms) + " atoms");
        std::istringstream as(line);
        int type;
        double diam, dens, px, py, pz;
        if (!(as >> s.id[p] >> type >> diam >> dens >> px >> py >> pz))
          throw InputError("LAMMPS data file '" + path + "': bad Atoms line '" + line + "' (want id type diameter density x y z)");
        s.radius[p] = 0.5 * diam;
        s.density[p] = dens;
        s.x[p] = {px, py, dim == 3 ? pz : 0.0};
        index[s.id[p]] = p;
      }
      // the section must end here: another atom line means the header's count is too small
      if (std::getline(in, line)) {
        std::istringstream as(line);
        std::int64_t aid;
        int type;
        double diam;
        if (strip(line).find_first_not_of(" \t\r") != std::string::npos && (as >> aid >> type >> diam))
          throw InputError("LAMMPS data file '" + path + "': the Atoms section holds more than the " + std::to_string(natoms) +
                           " atoms of its header ('" + std::to_string(natoms) + " atoms'); line '" + line.substr(0, 80) + "' follows");
        if (line.rfind("Velocities", 0) == 0) throw InputError("LAMMPS data file '" + path + "': no blank line before Velocities");
      }
      have_atoms = true;
    } else if (line.rfind("Velocities", 0) == 0) {
      if (!have_atoms) throw InputError("LAMMPS data file '" + path + "': Velocities before Atoms");
      std::getline(in, line);
      for (std::size_t p = 0; p < natoms; ++p) {
        if (!std::getline(in, line))
          throw InputError("LAMMPS data file '" + path + "': the Velocities section ends after " + std::to_string(p) +
                           " lines; the header says " + std::to_string(natoms) + " atoms");
        std::istringstream vs(line);
        std::int64_t aid;
        double a1, a2, a3, b1, b2, b3;
        if (!(vs >> aid >> a1 >> a2 >> a3 >> b1 >> b2 >> b3))
          throw InputError("LAMMPS data file '" + path + "': bad Velocities line '" + line + "' (want id vx vy vz wx wy wz)");
        const auto it = index.find(aid);
        if (it == index.end()) throw InputError("LAMMPS data file '" + path + "': velocity for unknown atom id " + std::to_string(aid));
        s.v[it->second] = {a1, a2, dim == 3 ? a3 : 0.0};
        s.w[it->second] = {dim == 3 ? b1 : 0.0, dim == 3 ? b2 : 0.0, b3};
      }
    }
  }
  if (!have_atoms) throw InputError("LAMMPS data file '" + path + "' has no Atoms section");
  if (dim == 2) { s.lo.z = 0; s.hi.z = 0; }
  s.volume_fraction = s.solid_volume() / s.box_volume();
  s.validate();
  return s;
}

const std::vector<FieldSpec<CurveRow>>& CurveRow::fields() {
  using R = CurveRow;
  namespace q = quantity;
  // the solver's own columns (the shared ones are named in fields.hpp quantity::)
  static constexpr Quantity c_shear_stress{"shear_stress_pa", "Pa", "tau = -sigma_xg: the stress the imposed shear works against"};
  static constexpr Quantity c_shear_stress_gx{"shear_stress_gx_pa", "Pa",
                                            "-sigma_gx; differs from tau when the laws put net torques on the particles (M1, M2)"};
  static constexpr Quantity c_normal_stress_g{"normal_stress_g_pa", "Pa", "sigma_gg, the normal stress the servo holds"};
  static constexpr Quantity c_normal_stress_target{"normal_stress_target_pa", "Pa", "sigma_0 of the servo (0 at constant volume)"};
  static constexpr Quantity sxx{"sigma_xx_pa", "Pa", "stress xx (compressive positive)"};
  static constexpr Quantity syy{"sigma_yy_pa", "Pa", "stress yy"};
  static constexpr Quantity szz{"sigma_zz_pa", "Pa", "stress zz"};
  static constexpr Quantity sxy{"sigma_xy_pa", "Pa", "stress xy (symmetric part)"};
  static constexpr Quantity sxz{"sigma_xz_pa", "Pa", "stress xz (symmetric part)"};
  static constexpr Quantity syz{"sigma_yz_pa", "Pa", "stress yz (symmetric part)"};
  static constexpr Quantity kin_t{"kinetic_translational_j", "J", "translational kinetic energy"};
  static constexpr Quantity kin_r{"kinetic_rotational_j", "J", "rotational kinetic energy"};
  static constexpr Quantity st_n{"stored_normal_j", "J", "energy in the normal springs"};
  static constexpr Quantity st_t{"stored_tangential_j", "J", "energy in the tangential springs"};
  static constexpr Quantity st_r{"stored_rolling_j", "J", "energy in the rolling springs"};
  static constexpr Quantity st_w{"stored_twisting_j", "J", "energy in the twisting springs"};
  static constexpr Quantity di_n{"dissipated_normal_j", "J", "cumulative dissipation in the normal law"};
  static constexpr Quantity di_t{"dissipated_tangential_j", "J", "cumulative dissipation in the tangential law"};
  static constexpr Quantity di_w{"dissipated_twisting_j", "J", "cumulative dissipation in the twisting law"};
  static constexpr Quantity remap{"remap_work_j", "J",
                                  "the tangential forces' share of the servo's affine remaps (not in the ledger)"};
  static const std::vector<FieldSpec<R>> f{
      column(q::step, &R::step),
      column(q::time, &R::time),
      column(q::gamma, &R::gamma),
      column(q::tau_over_p, &R::tau_over_p),
      column(q::volumetric_strain, &R::volumetric_strain),
      column(q::solid_fraction, &R::solid_fraction),
      column(q::coordination, &R::coordination),
      column(q::sliding_fraction, &R::sliding_fraction),
      column(q::rolling_mobilised_fraction, &R::rolling_mobilised_fraction),
      column(q::spin_over_vorticity, &R::spin_over_vorticity),
      column(q::pressure, &R::pressure),
      column(c_shear_stress, &R::shear_stress),
      column(c_shear_stress_gx, &R::shear_stress_gx),
      column(c_normal_stress_g, &R::normal_stress_g),
      column(c_normal_stress_target, &R::normal_stress_target),
      column(q::inertial_number_measured, &R::inertial_number),
      column(sxx, &R::stress, 0),
      column(syy, &R::stress, 1),
      column(szz, &R::stress, 2),
      column(sxy, &R::stress, 3),
      column(sxz, &R::stress, 4),
      column(syz, &R::stress, 5),
      column(kin_t, &R::kinetic_translational),
      column(kin_r, &R::kinetic_rotational),
      column(st_n, &R::stored_normal),
      column(st_t, &R::stored_tangential),
      column(st_r, &R::stored_rolling),
      column(st_w, &R::stored_twisting),
      column(di_n, &R::dissipated_normal),
      column(di_t, &R::dissipated_tangential),
      column(q::dissipated_rolling, &R::dissipated_rolling),
      column(di_w, &R::dissipated_twisting),
      column(q::external_work, &R::external_work),
      column(remap, &R::remap_work),
      column(q::ledger_residual, &R::ledger_residual),
  };
  return f;
}

void write_curve_csv(const std::vector<CurveRow>& rows, const std::string& path) { write_file_atomic(path, csv_table(rows)); }

}  // namespace rollbench::assemblies
