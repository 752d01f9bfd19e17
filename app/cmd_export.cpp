// `rollbench export --engine lammps|liggghts --case case.json --out DIR`: one assembly case of
// rollbench (its packing, laws, loading and outputs) as an input deck for an engine that scales
// over MPI; `rollbench import` (cmd_import.cpp) reads the engine's outputs back.
//
// Sources of the engine syntax: LAMMPS 29 Sep 2021 (Debian package 20220106) documentation (pair_style granular: `hooke k_n
// g damping mass_velocity`, `tangential linear_history k_t x_gamma_t mu`, `rolling sds k_roll
// gamma_roll mu_roll`; fix wall/gran `contacts`; fix deform `xy erate R remap v`, tilt rate
// R·L_y; read_data atom_style sphere: mass = density·(4/3)π r³ also in 2D, measured here on lmp
// 20220106; fix nve/sphere `disc`); LIGGGHTS 3.8 documentation (pair gran `model hooke/stiffness
// tangential history rolling_friction epsd2`, fix property/global kn kt gamman gammat
// coefficientFriction coefficientRollingFriction, fix wall/gran `primitive ... shear x V
// store_force yes`; epsd2's rolling stiffness is kt R*²); the same mapping as
// benchmarks/race/race.py. The laws' mapping is their traits (engine_counterparts,
// engine_inputs, for_engine; laws/.../traits.hpp), read through the registry.
//
// Units: SI (LAMMPS/LIGGGHTS `units si`); 2D: disks of unit depth (stresses N/m, areas m²).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "engine_files.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::app {

namespace {
using nlohmann::json;
namespace ra = rollbench::assemblies;
namespace fs = std::filesystem;

struct ExportOptions {
  std::string engine, case_file, out;
  int threads = 0;
};

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

[[noreturn]] void cannot(const std::string& engine, const std::string& what, const std::string& nearest,
                         const std::string& differs) {
  throw ra::InputError("rollbench export --engine " + engine + ": " + what + "; nearest equivalent: " + nearest +
                       "; what differs: " + differs);
}

// The case's laws as the engine's contact arguments (through each law's traits).
struct MappedLaws {
  EngineNormal normal;
  EngineTangential tangential;
  EngineRolling rolling;
  bool has_rolling = false;
  std::string normal_kw, tangential_kw, rolling_kw, twisting_kw, rolling_law;
  std::vector<std::string> differences;  // what the engine computes otherwise, stated in the README
};

MappedLaws map_laws(const std::string& engine, const ra::ModelSpec& m, double m_eff, double R_star) {
  MappedLaws out;
  out.normal.m_eff = m_eff;
  out.normal_kw = NormalLaws::engine_inputs_for(m.normal, engine, m.normal_params, out.normal);
  out.tangential_kw = TangentialLaws::engine_inputs_for(m.tangential, engine, m.tangential_params, out.tangential);
  if (m.twisting != TwistingLaws::free_law()) {
    EngineTangential tw;
    out.twisting_kw = TwistingLaws::engine_inputs_for(m.twisting, engine, m.twisting_params, tw);
    // LAMMPS twisting marshall takes the tangential model's stiffness, damping and friction
    const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::max(std::abs(a), std::abs(b)); };
    if (differs(tw.k_t, out.tangential.k_t) || differs(tw.gamma_t, out.tangential.gamma_t) || differs(tw.mu, out.tangential.mu))
      cannot(engine,
             "twisting law '" + m.twisting + "' with k_t = " + num(tw.k_t) + ", gamma_t = " + num(tw.gamma_t) + ", mu_t = " +
                 num(tw.mu) + ": " + engine + " `" + out.twisting_kw + "` takes them from the tangential law (k_t = " +
                 num(out.tangential.k_t) + ", gamma_t = " + num(out.tangential.gamma_t) + ", mu = " + num(out.tangential.mu) + ")",
             "the same twisting law with the tangential law's k_t, gamma_t and mu", "the twisting stiffness, damping and limit");
  }
  out.rolling_law = m.rolling;
  if (m.rolling != RollingLaws::free_law()) {
    out.rolling.k_n = out.normal.k_n;
    out.rolling_kw = RollingLaws::engine_inputs_for(m.rolling, engine, m.rolling_params, out.rolling);
    out.has_rolling = true;
  }
  out.differences.push_back("normal dashpot: the engine's g m_eff (g = " + num(out.normal.g) +
                            " 1/s) equals rollbench's gamma_n(m_eff) at the mean pair (m_eff = " + num(m_eff) +
                            " kg) only; other pairs' restitution differs slightly");
  out.differences.push_back("Coulomb and rolling limits: the engine takes |F_n| (elastic + damping), rollbench F_lim "
                            "(elastic); R* from the radii there, from the lever arms R - delta/2 here");
  if (out.tangential.gamma_t > 0)
    out.differences.push_back("tangential dashpot gamma_t = " + num(out.tangential.gamma_t) +
                              " kg/s matched at the mean pair as a multiple of the normal dashpot");
  if (engine == "liggghts" && out.has_rolling && out.rolling_kw == "rolling_friction epsd2" &&
      std::abs(out.rolling.k_r - out.tangential.k_t) > 1e-9 * out.tangential.k_t) {
    // LIGGGHTS epsd2 takes its rolling stiffness from kt R*²; a law that also computes epsd3
    // (rollingStiffness c, coefficientRollingViscousDamping) is written as that instead
    EngineRolling e3;
    e3.k_n = out.normal.k_n;
    e3.keyword = "rolling_friction epsd3";
    try {
      out.rolling_kw = RollingLaws::engine_inputs_for(m.rolling, engine, m.rolling_params, e3);
      out.rolling = e3;
    } catch (const ParameterError&) {
    }
  }
  if (engine == "liggghts" && out.has_rolling && out.rolling_kw == "rolling_friction epsd2") {
    // LIGGGHTS epsd2: its rolling stiffness is kt R*² (the tangential stiffness), no dashpot
    if (std::abs(out.rolling.k_r - out.tangential.k_t) > 1e-9 * out.tangential.k_t)
      cannot(engine,
             "rolling law '" + m.rolling + "' has a rolling stiffness k_r = " + num(out.rolling.k_r) +
                 " N/m (angular k_r R*^2) but LIGGGHTS `rolling_friction epsd2` takes it from kt = " +
                 num(out.tangential.k_t) + " N/m",
             "the same law with k_r = k_t (epsd: c = k_t/(k_n mu_r^2) = " +
                 num(out.tangential.k_t / (out.normal.k_n * out.rolling.mu_r * out.rolling.mu_r)) + ")",
             "the rolling stiffness");
  }
  (void)R_star;
  return out;
}

struct Geometry {
  int dim = 3, g = 2;  // gradient axis index (y in 2D, z in 3D)
  char gc = 'z';
};

// The packing as a LAMMPS data file: atom_style sphere (id type diameter density x y z),
// velocities with rollbench's start on the imposed flow v_x += γ̇ (g − g_mid) (LE) or the walls'
// linear profile (the same). Triclinic (tilt 0) for Lees–Edwards. 2D on LAMMPS: the density is
// ρ·3/(4R) so that (4/3)π R³ ρ' = π R² ρ, rollbench's disk of unit depth.
std::string data_file(const ra::Sample& s, const std::string& engine, double gdot) {
  std::ostringstream o;
  o.precision(17);
  const bool le = s.boundary == ra::Boundary::lees_edwards;
  o << "rollbench export: " << s.dim << "D " << ra::to_string(s.boundary) << " packing of " << s.size() << " particles\n\n";
  o << s.size() << " atoms\n1 atom types\n\n";
  o << s.lo.x << " " << s.hi.x << " xlo xhi\n" << s.lo.y << " " << s.hi.y << " ylo yhi\n";
  if (s.dim == 3) o << s.lo.z << " " << s.hi.z << " zlo zhi\n";
  else o << "-0.5 0.5 zlo zhi\n";
  if (le) o << "0 0 0 xy xz yz\n";
  o << "\nAtoms # sphere\n\n";
  const int g = s.dim - 1;
  const double g_mid = 0.5 * ((g == 1 ? s.lo.y : s.lo.z) + (g == 1 ? s.hi.y : s.hi.z));
  for (std::size_t p = 0; p < s.size(); ++p) {
    double rho = s.density[p];
    if (s.dim == 2 && engine == "lammps") rho *= 3.0 / (4.0 * s.radius[p]);
    o << s.id[p] << " 1 " << 2 * s.radius[p] << " " << rho << " " << s.x[p].x << " " << s.x[p].y << " "
      << (s.dim == 3 ? s.x[p].z : 0.0) << "\n";
  }
  o << "\nVelocities\n\n";
  for (std::size_t p = 0; p < s.size(); ++p) {
    const double gp = g == 1 ? s.x[p].y : s.x[p].z;
    o << s.id[p] << " " << s.v[p].x + gdot * (gp - g_mid) << " " << s.v[p].y << " " << (s.dim == 3 ? s.v[p].z : 0.0)
      << " " << s.w[p].x << " " << s.w[p].y << " " << s.w[p].z << "\n";
  }
  return o.str();
}

struct Plan {
  double dt = 0, t_c = 0, gdot = 0, P0 = 0;
  long long shear_steps = 0, out_steps = 0;
  double d_mean = 0, rho_mean = 0, m_eff = 0, solid_volume = 0, volume0 = 0;
};

std::string lammps_contact(const MappedLaws& L) {
  // LAMMPS x_gamma_t: the tangential dashpot as a multiple of the normal one (g m_eff at the mean pair)
  const double x_gamma_t = L.tangential.gamma_t > 0 ? L.tangential.gamma_t / (L.normal.g * L.normal.m_eff) : 0.0;
  std::string a = L.normal_kw + " " + num(L.normal.k_n) + " " + num(L.normal.g) + " " + L.tangential_kw + " " +
                  num(L.tangential.k_t) + " " + num(x_gamma_t) + " " + num(L.tangential.mu);
  if (L.has_rolling) a += " " + L.rolling_kw + " " + num(L.rolling.k_r) + " " + num(L.rolling.gamma_r) + " " + num(L.rolling.mu_r);
  if (!L.twisting_kw.empty()) a += " " + L.twisting_kw;
  return a + " damping mass_velocity limit_damping";
}

// The output block both engines share: one row every out_steps steps of the columns that
// `rollbench import` reads (engine_files.hpp kEngineColumns), written by fix ave/time.
std::string output_block(const Geometry& G, const ra::Sample& s, const Plan& P, bool walls, const std::string& wf_lo,
                         const std::string& wf_hi, const std::string& temp_id, bool fix_print) {
  std::ostringstream o;
  o.precision(17);
  const std::string gc(1, G.gc);
  o << "# outputs (rollbench import reads " << kEngineCurveFile << ")\n";
  o << "compute rb_c all contact/atom\ncompute rb_cs all reduce sum c_rb_c\n";
  o << "compute rb_p all pressure " << temp_id << " virial\n";  // the virial only: no temperature enters
  o << "compute rb_r all property/atom radius\n";
  if (walls) {
    const double lo = G.g == 1 ? s.lo.y : s.lo.z, hi = G.g == 1 ? s.hi.y : s.hi.z;
    // wall contacts (centre closer to a wall than its radius) and the walls' virial a·F (a the
    // centre–wall distance): W_g = Σ_lo a F_g − Σ_hi a F_g, W_x likewise
    o << "variable rb_wc atom (" << gc << "<" << num(lo) << "+c_rb_r)+(" << gc << ">" << num(hi) << "-c_rb_r)\n";
    o << "variable rb_wg atom (" << gc << "-" << num(lo) << ")*" << wf_lo << "[" << 2 + G.g << "]-(" << num(hi) << "-" << gc
      << ")*" << wf_hi << "[" << 2 + G.g << "]\n";
    o << "variable rb_wx atom (" << gc << "-" << num(lo) << ")*" << wf_lo << "[2]-(" << num(hi) << "-" << gc << ")*" << wf_hi
      << "[2]\n";
    o << "compute rb_w all reduce sum v_rb_wc v_rb_wg v_rb_wx\n";
  }
  o << "compute rb_om all property/atom omega" << (G.dim == 3 ? "y" : "z") << "\ncompute rb_oms all reduce ave c_rb_om\n";
  const std::string wc = walls ? "+c_rb_w[1]" : "", wg = walls ? "+c_rb_w[2]/vol" : "", wx = walls ? "+c_rb_w[3]/vol" : "";
  const int ig = G.g == 1 ? 2 : 3, ixg = G.g == 1 ? 4 : 5;  // c_rb_p[]: pxx pyy pzz pxy pxz pyz
  o << "variable rb_time equal step*dt\n";
  o << "variable rb_Z equal (c_rb_cs" << wc << ")/atoms\n";
  o << "variable rb_vol equal vol\n";
  o << "variable rb_sxx equal c_rb_p[1]\nvariable rb_syy equal c_rb_p[2]" << (G.g == 1 ? wg : "") << "\n";
  o << "variable rb_szz equal c_rb_p[3]" << (G.g == 2 ? wg : "") << "\n";
  o << "variable rb_sxy equal c_rb_p[4]" << (G.g == 1 && walls ? "+0.5*c_rb_w[3]/vol" : "") << "\n";
  o << "variable rb_sxz equal c_rb_p[5]" << (G.g == 2 && walls ? "+0.5*c_rb_w[3]/vol" : "") << "\n";
  o << "variable rb_syz equal c_rb_p[6]\n";
  o << "variable rb_tau equal -(c_rb_p[" << ixg << "]" << wx << ")\n";
  o << "variable rb_taugx equal -c_rb_p[" << ixg << "]\n";
  o << "variable rb_sgg equal c_rb_p[" << ig << "]" << wg << "\n";
  // spin about the vorticity axis ĝ × x̂ (−z in 2D, +y in 3D)
  o << "variable rb_spin equal " << (G.dim == 3 ? "" : "-") << "c_rb_oms\n";
  o << "compute rb_kec all ke\nvariable rb_ke equal c_rb_kec\n";
  if (!fix_print) {
    o << "fix rb_out all ave/time 1 1 " << P.out_steps;
    for (auto c : kEngineColumns) o << " v_" << c;
    o << " file " << kEngineCurveFile << " format \" %.17g\"\n";
  } else {
    // LIGGGHTS's fix ave/time has no format keyword (6 digits): fix print, whose variable
    // substitution writes %.15g, with the same header as ave/time's
    o << "variable rb_step equal step\nfix rb_out all print " << P.out_steps << " \"${rb_step}";
    for (auto c : kEngineColumns) o << " ${" << c << "}";
    o << "\" file " << kEngineCurveFile << " screen no title \"# TimeStep";
    for (auto c : kEngineColumns) o << " v_" << c;
    o << "\"\n";
  }
  o << "thermo " << P.out_steps << "\nthermo_style custom step atoms v_rb_Z v_rb_sgg v_rb_tau\nthermo_modify norm no\n";
  return o.str();
}

std::string lammps_deck(const ra::Sample& s, const ra::CaseConfig& c, const Geometry& G, const Plan& P,
                        const MappedLaws& L, double skin) {
  std::ostringstream o;
  o.precision(17);
  const bool le = c.boundary == ra::Boundary::lees_edwards;
  o << "# rollbench export: " << G.dim << "D " << ra::to_string(c.boundary) << ", " << ra::to_string(c.control)
    << " (README.md in this folder)\n";
  o << "units si\ndimension " << G.dim << "\natom_style sphere\n";
  o << "boundary " << (le ? (G.dim == 3 ? "p p p" : "p p p") : (G.dim == 3 ? "p p f" : "p f p")) << "\n";
  o << "newton off\ncomm_modify vel yes\nread_data " << kEngineDataFile << "\n";
  o << "neighbor " << num(skin) << " bin\nneigh_modify delay 0 every 1 check yes\n";
  o << "timestep " << num(P.dt) << "\n";
  const std::string args = lammps_contact(L);
  o << "pair_style granular\npair_coeff * * " << args << "\n";
  if (!le) {
    const double lo = G.g == 1 ? s.lo.y : s.lo.z, hi = G.g == 1 ? s.hi.y : s.hi.z;
    const double V = P.gdot * (hi - lo);
    const std::string plane = G.dim == 3 ? "zplane" : "yplane";
    o << "fix rb_wlo all wall/gran granular " << args << " " << plane << " " << num(lo) << " NULL shear x " << num(-V / 2)
      << " contacts\n";
    o << "fix rb_whi all wall/gran granular " << args << " " << plane << " NULL " << num(hi) << " shear x " << num(V / 2)
      << " contacts\n";
  }
  o << (G.dim == 3 ? "fix rb_nve all nve/sphere\n" : "fix rb_nve all nve/sphere disc\nfix rb_2d all enforce2d\n");
  if (le)  // simple shear of the periodic cell: tilt rate γ̇ L_g, velocities remapped across g (Lees–Edwards)
    o << "fix rb_shear all deform 1 " << (G.dim == 3 ? "xz" : "xy") << " erate " << num(P.gdot) << " remap v\n";
  o << output_block(G, s, P, !le, "f_rb_wlo", "f_rb_whi", "NULL", false);
  o << "run " << P.shear_steps << "\n";
  return o.str();
}

std::string liggghts_deck(const ra::Sample& s, const ra::CaseConfig& c, const Geometry& G, const Plan& P,
                          const MappedLaws& L, double skin) {
  std::ostringstream o;
  o.precision(17);
  const double lo = G.g == 1 ? s.lo.y : s.lo.z, hi = G.g == 1 ? s.hi.y : s.hi.z;
  const double V = P.gdot * (hi - lo);
  const std::string plane = G.dim == 3 ? "zplane" : "yplane";
  o << "# rollbench export: " << G.dim << "D " << ra::to_string(c.boundary) << ", " << ra::to_string(c.control)
    << " (README.md in this folder)\n";
  o << "units si\ndimension " << G.dim << "\natom_style sphere\natom_modify map array\n";
  o << "boundary " << (G.dim == 3 ? "p p f" : "p f p") << "\nnewton off\ncommunicate single vel yes\n";
  o << "read_data " << kEngineDataFile << "\n";
  o << "neighbor " << num(skin) << " bin\nneigh_modify delay 0 every 1 check yes\n";
  o << "timestep " << num(P.dt) << "\n";
  o << "fix m1 all property/global kn peratomtypepair 1 " << num(L.normal.k_n) << "\n";
  o << "fix m2 all property/global kt peratomtypepair 1 " << num(L.tangential.k_t) << "\n";
  o << "fix m3 all property/global gamman peratomtypepair 1 " << num(L.normal.g) << "\n";
  o << "fix m4 all property/global gammat peratomtypepair 1 " << num(L.tangential.gamma_t / L.normal.m_eff) << "\n";
  o << "fix m5 all property/global coefficientFriction peratomtypepair 1 " << num(L.tangential.mu) << "\n";
  if (L.has_rolling) o << "fix m6 all property/global coefficientRollingFriction peratomtypepair 1 " << num(L.rolling.mu_r) << "\n";
  if (L.rolling_kw == "rolling_friction epsd" || L.rolling_kw == "rolling_friction epsd3")
    o << "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 1 " << num(L.rolling.eta_r) << "\n";
  if (L.rolling_kw == "rolling_friction epsd3") o << "fix m8 all property/global rollingStiffness scalar " << num(L.rolling.c) << "\n";
  const std::string model = "model " + L.normal_kw.substr(L.normal_kw.find(' ') + 1) + " " + L.tangential_kw +
                            (L.has_rolling ? " " + L.rolling_kw : "");
  o << "pair_style gran " << model << " tangential_damping " << (L.tangential.gamma_t > 0 ? "on" : "off") << " limitForce on\n";
  o << "pair_coeff * *\n";
  o << "fix rb_wlo all wall/gran " << model << " primitive type 1 " << plane << " " << num(lo) << " shear x " << num(-V / 2)
    << " store_force yes\n";
  o << "fix rb_whi all wall/gran " << model << " primitive type 1 " << plane << " " << num(hi) << " shear x " << num(V / 2)
    << " store_force yes\n";
  o << (G.dim == 3 ? "fix rb_nve all nve/sphere\n" : "fix rb_nve all nve/sphere\nfix rb_2d all enforce2d\n");
  std::string out = output_block(G, s, P, true, "f_force_rb_wlo", "f_force_rb_whi", "thermo_temp", true);
  // LIGGGHTS's store_force array is fx fy fz (columns 1–3), LAMMPS's contacts array has the
  // wall's id first (fx at column 2)
  for (const std::string f : {"f_force_rb_wlo", "f_force_rb_whi"})
    for (int k = 2; k <= 4; ++k) {
      const std::string from = f + "[" + std::to_string(k) + "]", to = f + "[" + std::to_string(k - 1) + "]";
      for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size()))
        out.replace(at, from.size(), to);
    }
  o << out << "run " << P.shear_steps << "\n";
  return o.str();
}

void export_case(const ExportOptions& opt) {
  if (opt.engine != "lammps" && opt.engine != "liggghts")
    throw ra::InputError("rollbench export: '--engine' = '" + opt.engine + "' is not allowed; allowed: lammps, liggghts");
  const CaseInput in = read_case(opt.case_file, opt.threads);
  const ra::Sample& s = in.sample;
  const ra::CaseConfig& c = in.config;
  s.validate();
  if (s.boundary != c.boundary)
    throw ra::InputError("case config: 'boundary' = " + ra::to_string(c.boundary) + " but the sample was prepared for " +
                         ra::to_string(s.boundary));
  const std::string& E = opt.engine;
  // loading the engine cannot express: an error naming it, the nearest equivalent and what differs
  if (c.control == ra::Control::stress_servo)
    cannot(E, "case 'control' = 'stress_servo': the engine has no proportional-integral servo of sigma_gg on the " +
                  std::string(c.boundary == ra::Boundary::walls ? "top wall" : "box height under a shearing deformation"),
           "'control' = 'constant_volume' (the cell held at the sample's volume)",
           "sigma_gg is measured, not held at the target; the volume does not dilate");
  if (c.boundary == ra::Boundary::lees_edwards && E == "liggghts")
    cannot(E, "case 'boundary' = 'lees_edwards': LIGGGHTS cannot shear a periodic triclinic cell (issue 5)",
           "'boundary' = 'walls' (a sample prepared between walls; or --engine lammps, which has fix deform remap v)",
           "flat rigid walls bound the gradient axis instead of the periodic images");
  if (c.hold_time > 0)
    cannot(E, "case 'hold_time' = " + num(c.hold_time) + " s: the hold phase is not exported", "'hold_time' = 0",
           "no hold rows after the shear");
  if (c.snapshot_interval > 0 || c.checkpoint_interval > 0 || c.stop_after_steps > 0)
    std::cerr << "rollbench export: snapshot and checkpoint settings are rollbench's; the deck writes neither (the "
                 "engine's own dump/restart commands can be added)\n";
  const ModelChoice model = c.model.make();
  Plan P;
  P.P0 = c.pressure > 0 ? c.pressure : s.pressure;
  if (!(P.P0 > 0)) throw ra::InputError("case config: 'pressure' = 0 and the sample carries no pressure; give a target pressure > 0");
  const ra::TimeStepInfo ts = ra::time_step_info(s, model, P.P0, c.dt_factor);
  P.t_c = ts.t_c;
  P.dt = c.dt > 0 ? c.dt : ts.dt_default;
  if (c.dt > ts.dt_stable)
    throw ra::InputError("case config: 'dt' = " + num(c.dt) + " s exceeds the stability estimate " + num(ts.dt_stable) + " s");
  for (double r : s.density) P.rho_mean += r;
  P.rho_mean /= static_cast<double>(s.size());
  P.d_mean = s.mean_diameter();
  P.gdot = c.shear_rate > 0 ? c.shear_rate : c.inertial_number * std::sqrt(P.P0 / P.rho_mean) / P.d_mean;
  P.shear_steps = std::max<long long>(1, std::llround(c.strain_end / (P.gdot * P.dt)));
  P.out_steps = std::max<long long>(1, std::llround(c.output_interval / (P.gdot * P.dt)));
  P.solid_volume = s.solid_volume();
  P.volume0 = s.box_volume();
  // the mean pair's reduced mass (the engines' mass-proportional damping is matched there)
  const double R = 0.5 * P.d_mean;
  const double m_mean = s.dim == 3 ? P.rho_mean * 4.0 / 3.0 * kPi * R * R * R : P.rho_mean * kPi * R * R;
  P.m_eff = 0.5 * m_mean;
  MappedLaws L;
  try {
    L = map_laws(E, c.model, P.m_eff, 0.5 * R);
  } catch (const ParameterError& e) {
    throw ra::InputError(std::string("rollbench export --engine ") + E + ": " + e.what());
  }
  if (E == "liggghts" && s.dim == 2)
    L.differences.push_back("2D: LIGGGHTS's nve/sphere has no disc option, a disk's moment of inertia is (2/5) m R^2 "
                            "there, (1/2) m R^2 in rollbench");
  if (E == "lammps" && s.dim == 2)
    L.differences.push_back("2D: density written as rho 3/(4R) so that LAMMPS's (4/3) pi R^3 rho' is rollbench's disk "
                            "mass pi R^2 rho per unit depth; fix nve/sphere disc gives (1/2) m R^2");
  L.differences.push_back("stress: the pair (and wall) virial only; rollbench adds the kinetic part m v'v' "
                          "(order I^2 of the total in slow flow); tau from the engine's xy (xz) virial F_g d_x, "
                          "rollbench's from F_x d_g (equal on average when spins do not accelerate)");
  Geometry G;
  G.dim = s.dim;
  G.g = s.dim - 1;
  G.gc = s.dim == 3 ? 'z' : 'y';
  const double skin = c.skin * P.d_mean;
  fs::create_directories(opt.out);
  const fs::path dir(opt.out);
  // a folder exported before: its meta first (an export is finished only when it is written again,
  // last), then the outputs of an earlier engine run, which are not this deck's
  for (const char* f : {kExportMetaFile, kEngineCurveFile, kEngineLogFile, "curve.csv", "result.json"}) fs::remove(dir / f);
  write_file_atomic(dir / kEngineDataFile, data_file(s, E, P.gdot));
  const std::string deck = E == "lammps" ? lammps_deck(s, c, G, P, L, skin) : liggghts_deck(s, c, G, P, L, skin);
  write_file_atomic(dir / kEngineDeckFile, deck);
  const std::string exe = E == "lammps" ? "lmp" : "liggghts";
  json diffs = json::array();
  for (const auto& d : L.differences) diffs.push_back(d);
  const json meta{{"format", kExportFormat},
                  {"engine", E},
                  {"case_file", fs::absolute(opt.case_file).string()},
                  {"dim", s.dim},
                  {"boundary", ra::to_string(c.boundary)},
                  {"control", ra::to_string(c.control)},
                  {"particles", s.size()},
                  {"dt", P.dt},
                  {"t_c", P.t_c},
                  {"shear_rate", P.gdot},
                  {"shear_steps", P.shear_steps},
                  {"output_steps", P.out_steps},
                  {"mean_diameter", P.d_mean},
                  {"mean_density", P.rho_mean},
                  {"solid_volume", P.solid_volume},
                  {"volume0", P.volume0},
                  {"pressure_target", c.control == ra::Control::stress_servo ? P.P0 : 0.0},
                  {"laws",
                   {{"normal", c.model.normal + " -> " + L.normal_kw},
                    {"tangential", c.model.tangential + " -> " + L.tangential_kw},
                    {"rolling", L.has_rolling ? c.model.rolling + " -> " + L.rolling_kw : c.model.rolling + " -> (none)"},
                    {"twisting", L.twisting_kw.empty() ? c.model.twisting + " -> (none)" : c.model.twisting + " -> " + L.twisting_kw}}},
                  {"model", ra::to_json(c.model)},
                  {"differences", diffs}};
  std::ostringstream readme;
  readme << "# rollbench export: " << s.size() << " particles, " << s.dim << "D, " << ra::to_string(c.boundary) << ", "
         << ra::to_string(c.control) << ", for " << E << "\n\n"
         << "Written by `rollbench export --engine " << E << " --case " << opt.case_file << "`.\n\n"
         << "Run (N MPI ranks), from this folder, then read the outputs back:\n\n```sh\ncd " << fs::absolute(dir).string()
         << "\nmpirun -np N " << exe << " -in " << kEngineDeckFile << " -log " << kEngineLogFile << "\nrollbench import --engine "
         << E << " " << fs::absolute(dir).string() << "    # curve.csv, result.json\n```\n\n"
         << "Files: `" << kEngineDataFile << "` (the packing, atom_style sphere), `" << kEngineDeckFile << "` (the deck), `"
         << kExportMetaFile << "` (what import needs), after the run `" << kEngineCurveFile << "` (fix ave/time, one row every "
         << P.out_steps << " steps) and `" << kEngineLogFile << "`.\n\n"
         << "Case: dt = " << num(P.dt) << " s (t_c = " << num(P.t_c) << " s), shear rate " << num(P.gdot) << " 1/s, "
         << P.shear_steps << " steps (strain " << num(c.strain_end) << ").\n\n"
         << "Laws (each law's traits engine_counterparts / engine_inputs, laws/include/rollbench/laws/):\n\n"
         << "- normal `" << c.model.normal << "` -> `" << L.normal_kw << "` k_n = " << num(L.normal.k_n) << " N/m, g = "
         << num(L.normal.g) << " 1/s\n- tangential `" << c.model.tangential << "` -> `" << L.tangential_kw << "` k_t = "
         << num(L.tangential.k_t) << " N/m, mu = " << num(L.tangential.mu) << "\n- rolling `" << c.model.rolling << "` -> "
         << (L.has_rolling ? "`" + L.rolling_kw + "` k_r = " + num(L.rolling.k_r) + " N/m, gamma_r = " +
                                 num(L.rolling.gamma_r) + ", mu_r = " + num(L.rolling.mu_r)
                           : std::string("no rolling resistance"))
         << "\n- twisting `" << c.model.twisting << "` -> "
         << (L.twisting_kw.empty() ? std::string("no twisting resistance") : "`" + L.twisting_kw + "` (the tangential law's k_t, damping, mu)")
         << "\n\nWhat differs from rollbench's run of the same case:\n\n";
  for (const auto& d : L.differences) readme << "- " << d << "\n";
  write_file_atomic(dir / "README.md", readme.str());
  write_file_atomic(dir / kExportMetaFile, meta.dump(2) + "\n");  // written last: the export is complete
  std::cout << "rollbench export: " << E << " deck in " << dir.string() << " (" << s.size() << " particles, "
            << P.shear_steps << " steps)\nrun: cd " << dir.string() << " && mpirun -np N " << exe << " -in "
            << kEngineDeckFile << " -log " << kEngineLogFile << "\n";
}
}  // namespace

void add_export_command(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "write an assembly case as a LAMMPS or LIGGGHTS deck (runs beyond one machine)");
  cmd->add_option("--engine", opts->engine, "lammps | liggghts")->required();
  cmd->add_option("--case", opts->case_file, "case file (JSON, as rollbench run)")->required();
  cmd->add_option("--out", opts->out, "folder for the deck, the data file and the README")->required();
  cmd->add_option("--threads", opts->threads, "threads of a preparation the case needs")->check(CLI::Range(1, 4096));
  cmd->callback([opts] { export_case(*opts); });
}

}  // namespace rollbench::app
