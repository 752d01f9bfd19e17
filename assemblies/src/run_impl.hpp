// rollbench — the sheared case's step loop and outputs, compiled per model in run_case_2d.cpp
// and run_case_3d.cpp (split so that the two build in parallel).
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "any_law.hpp"
#include "driver.hpp"
#include "step_loop.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/checksum.hpp"

#include <cstring>

namespace rollbench::assemblies {

namespace detail {


// ---- binary checkpoint archives (raw bytes of trivially copyable data)
//
// A checkpoint's state is listed once, in checkpoint_fields() below; writing and reading walk
// the same list with one of these two archives, so a field written is always a field read.
struct CheckpointWriter {
  std::ostream& o;
  template <class T>
  void one(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void one(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    one(static_cast<std::uint64_t>(v.size()));
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  template <class... T>
  void operator()(const T&... v) { (one(v), ...); }
};

struct CheckpointReader {
  std::istream& in;
  template <class T>
  void one(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
  }
  template <class T>
  void one(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = 0;
    one(n);
    if (!in || n > (1ull << 34)) throw std::runtime_error("a section length is unreadable or beyond 2^34");
    // a length the file cannot hold is corruption, not an allocation to attempt
    const auto here = in.tellg();
    in.seekg(0, std::ios::end);
    const auto left = static_cast<std::uint64_t>(in.tellg() - here);
    in.seekg(here);
    if (n * sizeof(T) > left) throw std::runtime_error("a section says " + std::to_string(n) + " elements, more than the file holds");
    v.resize(n);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  }
  template <class... T>
  void operator()(T&... v) { (one(v), ...); }
};

inline void put_str(std::ostream& o, const std::string& s) {
  CheckpointWriter{o}(static_cast<std::uint64_t>(s.size()));
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
inline std::string get_str(std::istream& in) {
  std::uint64_t n = 0;
  CheckpointReader{in}(n);
  if (!in || n > (1u << 20)) throw std::runtime_error("the case key's length is unreadable or beyond 2^20");
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

// What makes a checkpoint belong to a case: everything that changes the trajectory.
inline std::string case_key(const Sample& s, const CaseConfig& c, double dt, double gdot) {
  std::ostringstream o;
  o.precision(17);
  o << "N=" << s.size() << " dim=" << s.dim << " b=" << to_string(c.boundary) << " ctl=" << to_string(c.control)
    << " gdot=" << gdot << " dt=" << dt << " P=" << c.pressure << " skin=" << c.skin << " servo=" << c.servo_time
    << "," << c.servo_integral << " hold=" << c.hold_time << "," << c.hold_outputs
    << " fabric=" << c.fabric_curves << " model=" << c.model.normal << "," << c.model.tangential << "," << c.model.rolling << "," << c.model.twisting;
  for (const auto* m : {&c.model.normal_params, &c.model.tangential_params, &c.model.rolling_params, &c.model.twisting_params})
    for (const auto& [k, v] : *m) o << " " << k << "=" << v;
  return o.str();
}

struct RunState {
  double E0 = 0, V0 = 0;
  double servo_integral = 0;  // the servo's (1/T_i) ∫ e dt (driver.hpp Servo)
  double contact_sum = 0;
  std::int64_t contact_samples = 0;
  std::vector<CurveRow> rows;
  std::vector<FabricCurveRow> fabric;  // one per row when the case asks for them (fabric_curves)
};

// Everything a checkpoint holds, in file order: each engine part's own field list (parts/*.hpp:
// the box and clock, the ledger, the particles, the pair list with its histories, the wall
// contacts), then the run's own state. E and RS are Engine<DIM, Model> and RunState, const when
// writing. The order is format 09's: changing it changes the format.
template <class Archive, class E, class RS>
void checkpoint_fields(Archive& ar, E& e, RS& rs) {
  using Engine = std::remove_const_t<E>;
  BoxState::fields(ar, e);
  Ledger::fields(ar, e);
  ParticleStore::fields(ar, e);
  Engine::Pairs::fields(ar, e);
  Engine::Walls::fields(ar, e);
  ar(rs.E0, rs.V0, rs.servo_integral, rs.contact_sum, rs.contact_samples, rs.rows, rs.fabric);
}

// Checkpoint format 09: "RBCKPT09", the case key, the state (checkpoint_fields above), "END", then
// the FNV-1a 64 checksum (util/checksum.hpp) of every byte before it. A checkpoint is read only
// when its checksum matches and its contents are consistent with the case's sample (lengths N,
// pair indices < N, finite positions, velocities and ledger); otherwise it is an InputError
// naming the file and what is wrong, never a different result.
template <int DIM, class Model>
void write_checkpoint(const Engine<DIM, Model>& e, const RunState& rs, const std::string& key, const std::string& path) {
  std::ostringstream o(std::ios::binary);
  o.write("RBCKPT09", 8);
  put_str(o, key);
  CheckpointWriter ar{o};
  checkpoint_fields(ar, e, rs);
  o.write("END", 3);
  std::string bytes = o.str();
  const std::uint64_t sum = fnv1a64(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  write_file_atomic(path, bytes);
}

// What is wrong with a checkpoint's state, or "" (see write_checkpoint).
template <int DIM, class Model>
std::string checkpoint_inconsistency(const Engine<DIM, Model>& e, const RunState& rs, std::size_t N) {
  const auto len = [&](const char* what, std::size_t got, std::size_t want) {
    return got == want ? std::string() : std::string(what) + " has length " + std::to_string(got) + ", not " + std::to_string(want);
  };
  for (const auto& [what, got] : {std::pair<const char*, std::size_t>{"x", e.x.size()}, {"v", e.v.size()}, {"w", e.w.size()},
                                  {"f", e.f.size()}, {"t", e.t.size()}, {"R", e.R.size()}, {"m", e.m.size()},
                                  {"inv_m", e.inv_m.size()}, {"I", e.I.size()}, {"inv_I", e.inv_I.size()},
                                  {"rho", e.rho.size()}, {"id", e.id.size()}, {"x0", e.x0.size()}})
    if (auto m = len(what, got, N); !m.empty()) return m + " (the sample has N = " + std::to_string(N) + " particles)";
  const std::size_t P = e.pi.size();
  for (const auto& [what, got] : {std::pair<const char*, std::size_t>{"pj", e.pj.size()}, {"hist", e.hist.size()},
                                  {"touch", e.touch.size()}})
    if (auto m = len(what, got, P); !m.empty()) return m + " (the pair list has " + std::to_string(P) + " pairs)";
  if (e.inc.size() != 2 * P) return len("inc", e.inc.size(), 2 * P);
  if (!e.inc_start.empty() || P > 0)
    if (auto m = len("inc_start", e.inc_start.size(), N + 1); !m.empty()) return m;
  for (std::size_t k = 0; k < P; ++k)
    if (e.pi[k] < 0 || e.pj[k] < 0 || static_cast<std::size_t>(e.pi[k]) >= N || static_cast<std::size_t>(e.pj[k]) >= N ||
        e.pi[k] == e.pj[k])
      return "pair " + std::to_string(k) + " joins particles " + std::to_string(e.pi[k]) + " and " + std::to_string(e.pj[k]) +
             "; allowed two different indices below N = " + std::to_string(N);
  for (std::size_t k = 1; k < P; ++k)
    if (std::min(e.pi[k], e.pj[k]) < std::min(e.pi[k - 1], e.pj[k - 1]))
      return "pair " + std::to_string(k) + " lies in an earlier row than pair " + std::to_string(k - 1) +
             " (the pairs are stored row by row, rows ascending)";
  for (std::size_t k = 0; k + 1 < e.inc_start.size(); ++k)
    if (e.inc_start[k] < 0 || e.inc_start[k] > e.inc_start[k + 1] || static_cast<std::size_t>(e.inc_start[k + 1]) > e.inc.size())
      return "the incidence offsets are not ascending within [0, " + std::to_string(e.inc.size()) + "] at particle " + std::to_string(k);
  for (const auto q : e.inc)
    if (q < 0 || static_cast<std::size_t>(q) >= 2 * P) return "an incidence entry " + std::to_string(q) + " is not below 2 P = " + std::to_string(2 * P);
  for (int w = 0; w < 4; ++w) {
    const std::size_t want = w < e.n_walls() ? N : 0;
    if (e.wall_hist[w].size() != want || e.wall_touch[w].size() != want)
      return "the contact arrays of wall " + std::to_string(w) + " have lengths " + std::to_string(e.wall_hist[w].size()) +
             " and " + std::to_string(e.wall_touch[w].size()) + ", not " + std::to_string(want);
  }
  for (const auto q : e.wall_near_list)
    if (q < 0 || static_cast<std::size_t>(q) >= N) return "a wall-neighbour index " + std::to_string(q) + " is not below N";
  for (std::size_t p = 0; p < N; ++p)
    if (!is_finite(e.x[p]) || !is_finite(e.v[p]) || !is_finite(e.w[p]) || !is_finite(e.x0[p]) || !(e.R[p] > 0) ||
        !(e.m[p] > 0) || !(e.I[p] > 0) || !std::isfinite(e.R[p] + e.m[p] + e.I[p] + e.inv_m[p] + e.inv_I[p]))
      return "particle index " + std::to_string(p) + " has a non-finite or non-positive position, velocity, radius, mass or inertia";
  bool walls_finite = true;
  for (const Vec3& wv : e.wall_vel) walls_finite = walls_finite && is_finite(wv);
  if (!walls_finite) return "a wall velocity is not finite";
  const double scalars[] = {e.time, e.strain, e.lees_offset, e.shear_rate,
                            e.lo[0], e.lo[1], e.lo[2], e.L[0], e.L[1], e.strain_since_build, e.stretch_since_build, e.r_cut,
                            e.diss_total[0], e.diss_total[1], e.diss_total[2], e.diss_total[3], e.ext_work, e.remap_work,
                            rs.E0, rs.V0, rs.servo_integral, rs.contact_sum};
  for (const double v : scalars)
    if (!std::isfinite(v)) return "a box, time, strain or ledger value is not finite";
  if (e.step_count < 0 || e.rebuilds < 0 || rs.contact_samples < 0) return "a step or rebuild count is negative";
  if (e.L[0] <= 0 || e.L[1] <= 0 || (DIM == 3 && e.L[2] <= 0)) return "a box edge is not positive";
  if (rs.rows.empty()) return "it holds no curve row";
  if (!rs.fabric.empty() && rs.fabric.size() != rs.rows.size())
    return "it holds " + std::to_string(rs.fabric.size()) + " micro-structure rows for " + std::to_string(rs.rows.size()) + " curve rows";
  return "";
}

template <int DIM, class Model>
bool read_checkpoint(Engine<DIM, Model>& e, RunState& rs, const std::string& key, const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream all;
  all << file.rdbuf();
  std::string bytes = all.str();
  if (bytes.size() < 8 || bytes.compare(0, 6, "RBCKPT") != 0) throw InputError("'" + path + "' is not a rollbench checkpoint");
  if (bytes.compare(0, 8, "RBCKPT09") != 0)
    throw InputError("checkpoint '" + path + "' has format " + bytes.substr(6, 2) +
                     "; this rollbench reads format 09 only: delete the file to run the case from its start");
  std::uint64_t stored = 0;
  if (bytes.size() < 8 + 8 + 3 + sizeof stored) throw InputError("checkpoint '" + path + "' is truncated (" + std::to_string(bytes.size()) + " bytes)");
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  bytes.resize(bytes.size() - sizeof stored);
  if (fnv1a64(bytes) != stored)
    throw InputError("checkpoint '" + path + "' is corrupt: its checksum does not match its contents (a changed or truncated "
                     "file); delete it to run the case from its start");
  const std::size_t N = e.n();  // the case's sample, loaded before
  std::istringstream in(bytes, std::ios::binary);
  in.seekg(8);
  const auto corrupt = [&](const std::string& what) {
    return InputError("checkpoint '" + path + "' is corrupt: " + what + "; delete it to run the case from its start");
  };
  try {
    const std::string k = get_str(in);
    if (k != key)
      throw InputError("checkpoint '" + path + "' belongs to another case (" + k + "), not to this one (" + key + ")");
    CheckpointReader ar{in};
    checkpoint_fields(ar, e, rs);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& x) {
    throw corrupt(x.what());
  }
  char end[3];
  in.read(end, 3);
  if (!in || std::string(end, 3) != "END" || in.peek() != std::char_traits<char>::eof()) throw corrupt("its sections do not end where the file does");
  if (const std::string why = checkpoint_inconsistency(e, rs, N); !why.empty()) throw corrupt(why);
  e.partition_work();
  return true;
}

// The contact file of a snapshot file: "<snapshot>.contacts".
inline std::string contacts_path(const std::string& snapshot_path) { return snapshot_path + ".contacts"; }

// LAMMPS text dump (OVITO and ParaView read it): radius, velocity, spin, force; the contacts of
// the same instant appended to its contact file (fabric.hpp).
//
// Lees–Edwards: the periodic image above the top of the box (gradient axis g = y in 2D, z in
// 3D) is shifted by the offset s along x, so the periodic cell is not the orthogonal box but the
// parallelepiped with edge (s, L_y, 0) (2D) or (s, 0, L_z) (3D). The dump declares that cell as a
// LAMMPS triclinic box, tilt xy = s (2D) or xz = s (3D), taken modulo L_x into [−L_x/2, L_x/2)
// (the same lattice: the box is periodic along x). LAMMPS writes a triclinic box as its
// orthogonal bounding box and the tilts (Howto_triclinic):
//   ITEM: BOX BOUNDS xy xz yz pp pp pp
//   xlo + min(0, xy, xz, xy + xz)  xhi + max(0, xy, xz, xy + xz)  xy
//   ylo + min(0, yz)               yhi + max(0, yz)               xz
//   zlo                            zhi                            yz
// and each particle's x is wrapped into the cell at its height (x − s (g − g_lo)/L_g in
// [x_lo, x_hi)), so that OVITO draws the sheared cell with every particle inside it and its
// periodic images where the solver has them. Walls: the orthogonal box, fixed along g.
template <int DIM, class Model>
void append_snapshot(const Engine<DIM, Model>& e, const std::string& path) {
  constexpr int G = DIM - 1;
  std::ofstream o(path, std::ios::app);
  if (!o) throw std::runtime_error("cannot write '" + path + "': cannot open the snapshot file to append");
  o.precision(9);
  const bool lees = e.lees();
  const double tilt = lees ? e.lees_offset - e.L[0] * std::floor(e.lees_offset / e.L[0] + 0.5) : 0.0;
  o << "ITEM: TIMESTEP\n" << e.step_count << "\nITEM: NUMBER OF ATOMS\n" << e.n() << "\n";
  if (lees) {
    const double xy = DIM == 2 ? tilt : 0.0, xz = DIM == 3 ? tilt : 0.0;
    o << "ITEM: BOX BOUNDS xy xz yz pp pp pp\n";
    o << e.lo[0] + std::min({0.0, xy, xz, xy + xz}) << " " << e.lo[0] + e.L[0] + std::max({0.0, xy, xz, xy + xz}) << " "
      << xy << "\n";
    o << e.lo[1] << " " << e.lo[1] + e.L[1] << " " << xz << "\n";
    if (DIM == 2) o << "-0.5 0.5 0\n";
    else o << e.lo[2] << " " << e.lo[2] + e.L[2] << " 0\n";
  } else {
    if (DIM == 3) o << "ITEM: BOX BOUNDS pp pp ff\n";
    else if (e.setup.boundary == Boundary::box) o << "ITEM: BOX BOUNDS ff ff pp\n";  // the biaxial box
    else o << "ITEM: BOX BOUNDS pp ff pp\n";
    for (int a = 0; a < 3; ++a) {
      if (DIM == 2 && a == 2) o << "-0.5 0.5\n";
      else o << e.lo[a] << " " << e.lo[a] + e.L[a] << "\n";
    }
  }
  o << "ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz fx fy fz\n";
  for (std::size_t p = 0; p < e.n(); ++p) {
    const Vec3 vf = e.v_full(p), wf = e.w_full(p);
    double x = e.x[p].x;
    if (lees) {
      const double g = G == 1 ? e.x[p].y : e.x[p].z;
      const double shift = tilt * (g - e.lo[G]) / e.L[G];
      x -= e.L[0] * std::floor((x - e.lo[0] - shift) / e.L[0]);
    }
    o << e.id[p] << " 1 " << e.R[p] << " " << x << " " << e.x[p].y << " " << e.x[p].z << " " << vf.x << " "
      << vf.y << " " << vf.z << " " << wf.x << " " << wf.y << " " << wf.z << " " << e.f[p].x << " " << e.f[p].y << " "
      << e.f[p].z << "\n";
  }
  o.close();
  if (o.fail()) throw std::runtime_error("cannot write '" + path + "': appending a snapshot failed (disk full?)");
  // the contacts of the same instant (fabric.hpp; `rollbench fabric` reads them)
  append_contact_frame(contacts_path(path), e.step_count, e.contact_set());
}

// The micro-structure row of the present instant (fabric.csv).
template <int DIM, class Model>
FabricCurveRow fabric_curve_row(const Engine<DIM, Model>& e) {
  FabricCurveRow r;
  r.step = e.step_count;
  r.gamma = e.strain;
  r.values = fabric_row(measure_fabric(e.contact_set()));
  return r;
}

// Per-step contact counts of a curve row (sweep and biaxial alike): coordination 2 N_c/N with a
// wall contact counted once, and the fractions of contacts (pairs and walls) sliding and at the
// rolling limit.
struct ContactCounts {
  double coordination = 0, sliding_fraction = 0, rolling_mobilised_fraction = 0;
};
template <int DIM, class Model>
ContactCounts contact_counts(const Engine<DIM, Model>& e) {
  ContactCounts c;
  const double nc = e.last.n_contacts + e.last.n_wall_contacts;
  c.coordination = (2 * e.last.n_contacts + e.last.n_wall_contacts) / static_cast<double>(e.n());
  c.sliding_fraction = nc > 0 ? e.last.n_sliding / nc : 0.0;
  c.rolling_mobilised_fraction = nc > 0 ? e.last.n_rolling / nc : 0.0;
  return c;
}

// The energy ledger's residual (E + D − E_0 − W)/scale, scale the largest of |E_0|, |E|, D, |W|:
// E the kinetic and stored energy now, D the dissipated energy and W the external work since E_0.
inline double ledger_residual(double E, double D, double E0, double W) {
  const double scale = std::max({std::abs(E0), std::abs(E), D, std::abs(W), 1e-300});
  return (E + D - E0 - W) / scale;
}

template <int DIM, class Model>
CurveRow make_row(const Engine<DIM, Model>& e, const RunState& rs, double d_mean, double rho_mean, double v_solid,
                  double target) {
  constexpr int G = DIM - 1;
  CurveRow r;
  r.step = e.step_count;
  r.time = e.time;
  r.gamma = e.strain;
  double sig[9];
  stress_tensor(e, sig);
  for (int c = 0; c < 6; ++c) r.stress[c] = sig[c];
  r.pressure = (sig[0] + sig[1] + (DIM == 3 ? sig[2] : 0.0)) / DIM;
  r.normal_stress_g = sig[G];
  r.normal_stress_target = target;
  // σ_xg (compressive positive) is negative for v_x = γ̇ g: τ = −σ_xg resists the imposed shear.
  // The LE images (and the walls) work against Σ F_x d_g (contact_loop.hpp: ext power = γ̇ L_g Σ F_x
  // over the image pairs), i.e. σ_xg = sym + anti; σ_gx = sym − anti differs from it when the
  // laws put a net torque on the particles (M1, M2).
  const int sym = G == 1 ? 3 : 4, anti = G == 1 ? 6 : 7;
  r.shear_stress = -(sig[sym] + sig[anti]);
  r.shear_stress_gx = -(sig[sym] - sig[anti]);
  r.tau_over_p = r.pressure != 0 ? r.shear_stress / r.pressure : 0.0;
  const double V = e.volume();
  r.volumetric_strain = std::log(V / rs.V0);
  r.solid_fraction = v_solid / V;
  const ContactCounts cc = contact_counts(e);
  r.coordination = cc.coordination;
  r.sliding_fraction = cc.sliding_fraction;
  r.rolling_mobilised_fraction = cc.rolling_mobilised_fraction;
  const double N = static_cast<double>(e.n());
  // vorticity axis ĝ × x̂: −z (2D), +y (3D)
  double spin = 0;
  for (std::size_t p = 0; p < e.n(); ++p) {
    const Vec3 wf = e.w_full(p);
    spin += DIM == 2 ? -wf.z : wf.y;
  }
  spin /= N;
  r.spin_over_vorticity = e.shear_rate != 0 ? spin / (0.5 * e.shear_rate) : 0.0;
  r.inertial_number = r.pressure > 0 ? e.shear_rate * d_mean * std::sqrt(rho_mean / r.pressure) : 0.0;
  double ke_t, ke_r;
  e.kinetic(ke_t, ke_r);
  r.kinetic_translational = ke_t;
  r.kinetic_rotational = ke_r;
  r.stored_normal = e.last.stored[0];
  r.stored_tangential = e.last.stored[1];
  r.stored_rolling = e.last.stored[2];
  r.stored_twisting = e.last.stored[3];
  r.dissipated_normal = e.diss_total[0];
  r.dissipated_tangential = e.diss_total[1];
  r.dissipated_rolling = e.diss_total[2];
  r.dissipated_twisting = e.diss_total[3];
  r.external_work = e.ext_work;
  r.remap_work = e.remap_work;
  const double E = ke_t + ke_r + r.stored_normal + r.stored_tangential + r.stored_rolling + r.stored_twisting;
  const double D = r.dissipated_normal + r.dissipated_tangential + r.dissipated_rolling + r.dissipated_twisting;
  r.ledger_residual = ledger_residual(E, D, rs.E0, r.external_work);
  return r;
}

template <int DIM, class Model>
CaseResult run_impl(const Model& model, const Sample& s, const CaseConfig& cfg, const CaseObserver& obs,
                    const TimeStepInfo& ts, double dt, double gdot, double P0) {
  constexpr int G = DIM - 1;
  CaseResult res;
  res.dt = dt;
  res.t_c = ts.t_c;
  res.shear_rate = gdot;
  res.fast_path = is_fast_model<Model>;
  const double d_mean = s.mean_diameter();
  double rho_mean = 0;
  for (double r : s.density) rho_mean += r;
  rho_mean /= static_cast<double>(s.size());
  const double v_solid = s.solid_volume();

  Engine<DIM, Model> e;
  e.model = model;
  e.setup = {DIM, cfg.boundary, dt, cfg.skin * d_mean, cfg.threads};
  e.load(s);
  const bool servo_on = cfg.control == Control::stress_servo;
  Servo servo;
  {
    double m_mean = 0;
    for (std::size_t p = 0; p < e.n(); ++p) m_mean += e.m[p];
    m_mean /= static_cast<double>(e.n());
    servo.modulus = ts.k_n / std::pow(d_mean, DIM - 2);
    // LE: the box height changes by an affine map, every contact responds at once; walls: the
    // top wall's push needs t_wave = (H/d̄) sqrt(m̄/k_n) to cross the sample
    const double t_k = std::sqrt(m_mean / ts.k_n);
    servo.tau = cfg.servo_time > 0 ? cfg.servo_time : (e.lees() ? 2.0 * t_k : std::max(10.0, e.L[G] / d_mean) * t_k);
    servo.t_int = cfg.servo_integral * servo.tau;
    servo.target = P0;
  }
  // The step counts, checked before the run: a count beyond kMaxSteps cannot finish (and one
  // beyond 2^63 would overflow llround, undefined); the error names the inputs it comes from.
  // Intervals longer than the run never fire and are capped, not refused.
  constexpr double kMaxSteps = 1e12;
  const auto dt_source = cfg.dt > 0 ? std::string("'dt' = ") + format_number(dt) + " s"
                                    : std::string("dt = ") + format_number(dt) + " s ('dt_factor' = " + format_number(cfg.dt_factor) +
                                          " x t_c = " + format_number(ts.t_c) + " s)";
  const double n_shear = cfg.strain_end / (gdot * dt), n_hold = cfg.hold_time / dt;
  if (!(n_shear + n_hold <= kMaxSteps))
    throw InputError("case: 'strain_end' = " + format_number(cfg.strain_end) + " at shear rate " + format_number(gdot) +
                     " 1/s" + (cfg.hold_time > 0 ? " and 'hold_time' = " + format_number(cfg.hold_time) + " s" : std::string()) +
                     " with " + dt_source + " needs " + format_number(n_shear + n_hold) + " time steps; allowed at most " +
                     format_number(kMaxSteps) + " steps (lower strain_end or hold_time, or raise the time step)");
  const auto interval_steps = [&](double strain) {
    return std::max<std::int64_t>(1, std::llround(std::min(strain / (gdot * dt), 4 * kMaxSteps)));
  };
  const std::int64_t shear_steps = std::max<std::int64_t>(1, std::llround(n_shear));
  const std::int64_t hold_steps = cfg.hold_time > 0 ? std::max<std::int64_t>(1, std::llround(n_hold)) : 0;
  const std::int64_t hold_out_steps = hold_steps ? std::max<std::int64_t>(1, hold_steps / cfg.hold_outputs) : 1;
  const std::int64_t total_steps = shear_steps + hold_steps;
  const std::int64_t out_steps = interval_steps(cfg.output_interval);
  const std::int64_t snap_steps = cfg.snapshot_interval > 0 ? interval_steps(cfg.snapshot_interval) : 0;
  const std::int64_t ckpt_steps = cfg.checkpoint_interval > 0 ? interval_steps(cfg.checkpoint_interval) : 0;
  constexpr int servo_every = 10;
  const std::string key = case_key(s, cfg, dt, gdot);

  RunState rs;
  bool resumed = false;
  if (!cfg.checkpoint_path.empty() && std::filesystem::exists(cfg.checkpoint_path))
    resumed = read_checkpoint(e, rs, key, cfg.checkpoint_path);
  if (!resumed) {
    // start on the imposed flow v_x = γ̇ (g − g_mid); walls at ∓V/2, ±V/2 with V = γ̇ H
    e.shear_rate = gdot;
    for (std::size_t p = 0; p < e.n(); ++p) e.v[p].x += e.flow_vx(e.x[p]);
    if (!e.lees()) {
      e.wall_vel[0].x = -0.5 * gdot * e.L[G];
      e.wall_vel[1].x = 0.5 * gdot * e.L[G];
    }
    e.start();
    // The ledger starts from the state after the first force evaluation: what that evaluation
    // books is not work of the run. (A sample carries no contact history, so a history law
    // meets its contacts fresh: Luding's elasto-plastic law puts every overlap on its virgin
    // loading curve and books the plastic work of the whole existing overlap there — measured
    // 0.19 of the ledger scale at row 0 before this reset.)
    e.reset_ledger();
    rs.V0 = e.volume();
    double ke_t, ke_r;
    e.kinetic(ke_t, ke_r);
    rs.E0 = ke_t + ke_r + e.last.stored[0] + e.last.stored[1] + e.last.stored[2] + e.last.stored[3];
    rs.rows.push_back(make_row(e, rs, d_mean, rho_mean, v_solid, servo_on ? P0 : 0.0));
    if (cfg.fabric_curves) rs.fabric.push_back(fabric_curve_row(e));
    if (obs.row) obs.row(rs.rows.back());
    if (snap_steps) {
      std::filesystem::remove(cfg.snapshot_path);
      std::filesystem::remove(contacts_path(cfg.snapshot_path));
      append_snapshot(e, cfg.snapshot_path);
    }
  }
  servo.integral = rs.servo_integral;
  const std::int64_t step0 = e.step_count;
  const double pair_steps0 = e.pair_steps;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double contact_sum_run = 0;
  std::int64_t contact_samples_run = 0;
  // the hold phase: the shear stops (walls and LE images at rest), the servo goes on
  auto stop_shear = [&] {
    e.shear_rate = 0;
    e.wall_vel[0].x = e.wall_vel[1].x = 0;
  };
  if (e.step_count >= shear_steps && hold_steps) stop_shear();  // resumed inside the hold
  // output rows: every out_steps of the shear and at its end; then hold_outputs over the hold
  const auto is_out = [&](std::int64_t next) {
    return next > shear_steps ? ((next - shear_steps) % hold_out_steps == 0 || next == total_steps)
                              : (next % out_steps == 0 || next == shear_steps);
  };
  const auto is_servo = [&](std::int64_t next) { return servo_on && next % servo_every == 0; };
  // The shear cell's control policy (step_loop.hpp): the stress servo, rows, snapshots, the
  // hold, checkpoints and the asked stop.
  const auto after_step = [&](std::int64_t next, bool measured) {
    const bool out = is_out(next), servo_step = is_servo(next);
    if (measured) {
      contact_sum_run += e.last.n_contacts + e.last.n_wall_contacts;
      ++contact_samples_run;
    }
    if (servo_step && !e.lees()) {
      const double A = DIM == 3 ? e.L[0] * e.L[1] : e.L[0];
      comp(e.wall_vel[1], G) = e.L[G] * servo.rate_pi(comp(Vec3{e.last.wall_force[1][0], e.last.wall_force[1][1], e.last.wall_force[1][2]}, G) / A,
                                             servo_every * dt);
      rs.servo_integral = servo.integral;
    }
    if (!e.lees()) e.shear_rate = (e.wall_vel[1].x - e.wall_vel[0].x) / e.L[G];
    if (out) {
      rs.rows.push_back(make_row(e, rs, d_mean, rho_mean, v_solid, servo_on ? P0 : 0.0));
      if (cfg.fabric_curves) rs.fabric.push_back(fabric_curve_row(e));
      if (obs.row) obs.row(rs.rows.back());
      if (obs.progress) {
        CaseProgress pg;
        pg.strain = e.strain;
        pg.strain_end = cfg.strain_end;
        pg.step = e.step_count;
        pg.wall_seconds = elapsed();
        const double done = static_cast<double>(e.step_count - step0) / static_cast<double>(total_steps - step0);
        pg.eta_seconds = done > 0 ? pg.wall_seconds * (1 - done) / done : 0.0;
        obs.progress(pg);
      }
    }
    // Snapshots at every snap_steps and at the end of the shear (strain_end: the interval need not
    // divide the run's steps), before the servo's stretch: a dump's positions are those its forces
    // (and its contact file's) were computed at, as for a row.
    if (snap_steps && (next % snap_steps == 0 || next == shear_steps)) append_snapshot(e, cfg.snapshot_path);
    // The LE servo's affine stretch comes after the row: a row describes the configuration its
    // forces and energies were computed in. (Taken before the row, a stretch on an output step
    // put the stretch's work into the row's W_ext but not its stored energy: a spike of 0.01 of
    // the ledger scale every fifth row of the quick sweep's dense cases at I = 0.01.)
    if (servo_step && e.lees()) {
      double sig[9];
      stress_tensor(e, sig);
      const double rate = servo.rate_pi(sig[G], servo_every * dt);
      e.stretch_axis(G, std::exp(rate * servo_every * dt));
      rs.servo_integral = servo.integral;
    }
    if (next == shear_steps && hold_steps) stop_shear();  // after the last shear row
    if (ckpt_steps && next % ckpt_steps == 0) write_checkpoint(e, rs, key, cfg.checkpoint_path);
    if (cfg.stop_after_steps > 0 && next == cfg.stop_after_steps) {
      write_checkpoint(e, rs, key, cfg.checkpoint_path);
      res.status = CaseStatus::interrupted;
      res.message = "stopped after step " + std::to_string(next) + " as asked; checkpoint in " + cfg.checkpoint_path;
      return false;
    }
    return true;
  };
  const LoopResult loop = step_loop(e, total_steps, control_policy([&](std::int64_t next) { return is_out(next) || is_servo(next); }, after_step));
  if (loop.end == LoopEnd::nonfinite) {
    res.status = CaseStatus::failed_nonfinite;
    res.message = loop.message;
  }
  const double wall = elapsed();
  res.rows = rs.rows;
  res.fabric = rs.fabric;
  res.hold_from = res.rows.size();
  for (std::size_t k = 0; k < res.rows.size(); ++k)
    if (res.rows[k].step > shear_steps) { res.hold_from = k; break; }
  for (const auto& r : res.rows) res.max_ledger_residual = std::max(res.max_ledger_residual, std::abs(r.ledger_residual));
  res.ledger_closed = res.max_ledger_residual <= cfg.ledger_tolerance;
  Timing& tm = res.timing;
  tm.wall_seconds = wall;
  tm.steps = e.step_count - step0;
  const double N = static_cast<double>(e.n());
  tm.particle_steps_per_s = wall > 0 ? N * static_cast<double>(tm.steps) / wall : 0.0;
  const double mean_contacts = contact_samples_run ? contact_sum_run / static_cast<double>(contact_samples_run) : e.contacts_now();
  tm.contacts_per_particle = mean_contacts / N;
  tm.ns_per_contact = (tm.steps > 0 && mean_contacts > 0) ? 1e9 * wall / (static_cast<double>(tm.steps) * mean_contacts) : 0.0;
  tm.pairs_per_particle = tm.steps > 0 ? (e.pair_steps - pair_steps0) / static_cast<double>(tm.steps) / N : 0.0;
  tm.rebuilds = e.rebuilds;
  tm.solver_bytes = static_cast<double>(e.memory_bytes());
  return res;
}

}  // namespace detail

// The step loops of one dimension: the fast path's (FastPath, run_case_{2d,3d}_fast.cpp) or the
// other combinations' (run_case_{2d,3d}.cpp).
template <int DIM, bool FastPath>
CaseResult run_dim(const ModelChoice& model, const Sample& sample, const CaseConfig& cfg, const CaseObserver& observer,
                   const TimeStepInfo& ts, double dt, double gdot, double P0);

}  // namespace rollbench::assemblies
