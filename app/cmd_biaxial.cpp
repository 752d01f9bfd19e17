// `rollbench biaxial`: seed 001's biaxial compression (assemblies/biaxial.hpp, docs/biaxial.md).
// A preset (quick, paper) or a file gives the sample preparation and the test; --alpha runs the
// Iwashita–Oda coefficient sweep and --packings the independent samples. Every case writes its
// folder DIR/alpha_<α>/p<k>/ (curve.csv, result.json last, atomically: a case with result.json is
// finished and is not recomputed); the samples are prepared once per packing (DIR/samples/).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "rollbench/assemblies/biaxial.hpp"
#include "rollbench/assemblies/biaxial_analysis.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/sweep/io.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/constants.hpp"
#include "rollbench/util/progress.hpp"

namespace rollbench::app {

namespace {
using nlohmann::json;
namespace ra = rollbench::assemblies;
namespace fs = std::filesystem;

// Seed 001's parameters (Table 1; Mohamed & Gutierrez 2010): linear contacts K_n = 5e8 N/m,
// K_s/K_n = 1, μ = 0.6 (the α table's), density 2630 kg/m³, radii 0.3–0.8 mm (6,556 disks for a
// 12 cm × 6 cm sample at porosity 0.16), σ_3 = 1 MPa (2D: N/m per metre of depth), walls
// frictionless with K_w = 5e7 N/m. Restitution 0.5 stands for PFC's damping (the seed's damping is
// not stated; its runs are quasi-static). The inertial number is this project's choice (the
// seed's rate, 0.05 m/min on 12 cm, is I ≈ 4e-7, out of reach): docs/biaxial.md says how the
// quasi-static regime is checked (the rate halved).
json seed001_model(double alpha) {
  return json{{"normal", "linear_spring_dashpot"},
              {"normal_params", {{"k_n", 5e8}, {"e", 0.5}}},
              {"tangential", "spring_dashpot_slider"},
              {"tangential_params", {{"k_t", 5e8}, {"gamma_t", 0.0}, {"mu_s", 0.6}, {"mu_d", 0.6}}},
              {"rolling", "iwashita_oda"},
              {"rolling_params", {{"alpha", alpha}, {"J_n", 0.5}}}};
}
json seed001_wall_model() {
  return json{{"normal", "linear_spring_dashpot"},
              {"normal_params", {{"k_n", 5e7}, {"e", 0.5}}},
              {"tangential", "spring_dashpot_slider"},
              {"tangential_params", {{"k_t", 5e7}, {"gamma_t", 0.0}, {"mu_s", 0.0}, {"mu_d", 0.0}}},
              {"rolling", "iwashita_oda"},
              {"rolling_params", {{"alpha", 0.0}, {"J_n", 0.5}}}};
}

// Another rolling law at Iwashita–Oda's strength α (`--law`, docs/biaxial.md §8.6). IO's limit is
// α r N with r = 2 R_i R_j/(R_i + R_j) = 2 R* (undeformed radii), so μ_r = 2α gives every contact
// the same maximum torque μ_r R* N in a law matched through its with_strength (traits.hpp). A law
// whose angular stiffness is free gets IO's, 2 r N J_n, at the reference contact: two disks of
// the mean radius R̄ at N = σ3 2R̄ (the sweep's force scale P d̄); a law that defines its own
// stiffness (EPSD: c k_n μ_r² R*²) keeps it. Dashpots off; a viscous law reaches its limit at the
// mean spin ε̇/2.
json matched_rolling_params(const std::string& law, double alpha, double J_n, double mean_radius, double sigma3,
                            double k_n, double density, double axial_rate, double mu, double k_t) {
  StrengthTarget t;
  ReferenceContact& c = t.contact;
  c.R_i = c.R_j = c.a_i = mean_radius;
  c.R_star = 0.5 * mean_radius;
  c.F_n = sigma3 * 2.0 * mean_radius;
  c.k_n = k_n;
  c.delta = c.F_n / k_n;
  const double m = density * kPi * mean_radius * mean_radius;  // a disk of unit depth
  c.I_r = 0.5 * (0.5 + 1.0) * m * mean_radius * mean_radius;  // two equal disks: ½ (I + m R̄²)
  c.dimension = 2;
  t.mu_r = alpha * c.r_io() / c.R_star;  // = 2α
  IwashitaOda::Params io;
  io.alpha = alpha;
  io.J_n = J_n;
  t.k_r = IwashitaOda(io).angular_stiffness(c) / (c.R_star * c.R_star);
  t.zeta = 0.0;
  t.omega_c = 0.5 * axial_rate;
  t.mu = mu;
  t.k_t = k_t;
  json out = json::object();
  for (const auto& [key, value] : RollingLaws::params_for_strength(law, t)) out[key] = value;
  return out;
}

// The presets: quick (about 1,000 disks, a few minutes here) and paper (seed 001's sample).
json preset(const std::string& name) {
  const bool paper = name == "paper";
  json prep{{"dim", 2},
            {"n", paper ? 6556 : 1000},
            {"r_min", 0.3e-3},
            {"r_max", 0.8e-3},
            {"density", 2630.0},
            {"boundary", "box"},
            {"aspect", {1.0, 2.0, 1.0}},
            {"pressure", 1e6},
            {"model", {{"normal", "linear_spring_dashpot"}, {"normal_params", {{"k_n", 5e8}, {"e", 0.5}}},
                       {"tangential", "spring_dashpot_slider"},
                       {"tangential_params", {{"k_t", 5e8}, {"gamma_t", 0.0}}}}},
            {"prep_friction", 0.0},
            {"seed", 1}};
  json test{{"sigma3", 1e6},
            {"inertial_number", 2.5e-4},
            {"strain_end", paper ? 0.15 : 0.08},
            {"output_interval", 0.0002},  // fine enough for the initial slopes (E, ν over ε1 < 1e-3)
            {"dt_factor", 0.05},          // Δt = t_c/20: 2.2x below the stability estimate of these contacts
            {"model", seed001_model(0.1)},
            {"wall_model", seed001_wall_model()},
            {"snapshot_interval", paper ? 0.01 : 0.02},
            {"fabric_curves", 1}};
  json alphas = paper ? json{0.0, 0.001, 0.01, 0.1, 0.2, 0.5, 1.0} : json{0.0, 0.1};
  return json{{"prepare", prep}, {"biaxial", test}, {"alpha", alphas}, {"packings", paper ? 3 : 1}};
}

struct Options {
  std::string preset = "quick", config, out = "biaxial_out", alphas;
  int packings = 0, jobs = 1, threads = 0, packing = -1;
  double sigma3 = 0, mu = 0, inertial_number = 0;
  std::string law;  // another rolling law at IO's strength (empty: iwashita_oda itself)
  bool quiet = false, tables_only = false;
};

std::vector<double> parse_list(const std::string& text, const char* option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x) || x < 0)
      throw ra::InputError(std::string(option) + ": '" + item + "' is not allowed; allowed: a comma-separated list of numbers >= 0");
    v.push_back(x);
  }
  if (v.empty()) throw ra::InputError(std::string(option) + ": empty list; allowed: numbers >= 0, e.g. 0,0.1,1");
  return v;
}

std::string alpha_name(double a) {
  char b[40];
  std::snprintf(b, sizeof b, "alpha_%g", a);
  return b;
}

// Whether a case folder holds a finished result (result.json parses and says status).
bool finished(const fs::path& dir) {
  std::ifstream in(dir / "result.json");
  if (!in) return false;
  try {
    const json j = json::parse(in);
    return j.contains("status");
  } catch (const json::exception&) {
    return false;
  }
}

std::string utc_now() {
  char b[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

// Seed 001's figures at μ = 0.6 and σ_3 = 1 MPa, read from its text (§3.1–§3.5: "about" values
// of its Figs. 3, 4a, 6a, 9, 10), for the table beside rollbench's; NaN where the text gives none.
struct SeedValue {
  double alpha, friction_deg, dilation_deg, band_acute_deg, thickness_d50;
};
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr SeedValue kSeed001[] = {
    {0.0, 27.0, 14.0, 54.5, 18.0},       // φ_s "about 27°", ψ "about 14°", θ_m "about 54.5°", 18 D50
    {0.1, kNone, kNone, kNone, 12.0},    // thickness 12 D50
    {0.2, kNone, 18.5, kNone, kNone},    // ψ maximum "about 18.5°"
    {0.25, kNone, kNone, 60.0, kNone},   // θ_m maximum "about 60°"
    {1.0, 39.5, 15.5, 58.0, 10.0},       // φ_s "about 39.5°", ψ 15.5°, θ_m 58°, 10 D50
};
constexpr double kSeedYoungOverKn = 0.3;  // E/K_n ≈ 0.3 for K_s/K_n = 1, "very minimal" effect of α (Fig. 3a)
constexpr double kSeedPoisson = 0.25;     // ν ≈ 0.25 for K_s/K_n = 1 (Fig. 3b)

json fit_json(const ra::LinearFit& f) {
  return json{{"slope", f.slope}, {"slope_se", f.slope_se}, {"n", f.n}, {"x_lo", f.x_lo}, {"x_hi", f.x_hi}};
}

json band_json(const ra::ShearBand& b) {
  return json{{"distinct", b.distinct},
              {"refined", b.refined},
              {"localisation_index", b.localisation_index},
              {"orientation_deg", b.orientation_deg},
              {"orientation_acute_deg", b.orientation_acute_deg},
              {"orientation_se_deg", b.orientation_se_deg},
              {"thickness_d50", b.thickness_d50},
              {"thickness_resolved", b.thickness_resolved},
              {"gauss_fwhm_d50", b.gauss_fwhm_d50},
              {"peak_shear", b.peak_shear},
              {"background_shear", b.background_shear},
              {"d50", b.d50},
              {"particles_used", b.n_valid}};
}

// The displacement field between two frames (positions of `from`, displacements to `to`).
ra::DisplacementField field_between(const ra::PositionFrame& from, const ra::PositionFrame& to, const std::vector<double>& radius) {
  ra::DisplacementField f;
  f.x = from.x;
  f.y = from.y;
  f.radius = radius;
  f.ux.resize(from.x.size());
  f.uy.resize(from.x.size());
  for (std::size_t k = 0; k < from.x.size(); ++k) f.ux[k] = to.x[k] - from.x[k], f.uy[k] = to.y[k] - from.y[k];
  return f;
}

// displacement.csv: each particle's position at the start of the shear and its displacement to
// the end (m), for the displacement-field plot.
void write_displacement_csv(const fs::path& file, const ra::DisplacementField& f) {
  std::string t = "x,y,ux,uy,radius\n";
  char b[128];
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    std::snprintf(b, sizeof b, "%.10g,%.10g,%.10g,%.10g,%.10g\n", f.x[k], f.y[k], f.ux[k], f.uy[k], f.radius[k]);
    t += b;
  }
  write_file_atomic(file.string(), t);
}

// fields.png in a case folder, when gnuplot is installed (seed 001's Figs. 7-8 in kind): left, the
// displacement since the start of the shear (displacement.csv), one arrow per particle at its
// start position, coloured by its length; right, the local shear strain of the last 0.02 of ε1
// (strain_field.csv), one dot per interior particle with a strain. Returns a note when nothing
// was drawn (no gnuplot, no field, gnuplot failed); the measures never depend on it.
std::string plot_fields(const fs::path& dir) {
  const bool disp = fs::exists(dir / "displacement.csv"), strain = fs::exists(dir / "strain_field.csv");
  if (!disp && !strain) return "no displacement.csv or strain_field.csv";
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return "gnuplot not found: fields.png skipped";
  const std::string d = dir.string();
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size " << (disp && strain ? 1800 : 900) << ",760 font ',10' noenhanced\n"
     << "set output '" << d << "/fields.png'\nset size ratio -1\nset key off\nset palette rgb 33,13,10\nset autoscale fix\n"
     << "set multiplot layout 1," << (disp && strain ? 2 : 1) << "\nset xlabel 'x (mm)'\nset ylabel 'y (mm)'\n";
  if (disp)
    gp << "set title 'displacement since the start of the shear (arrows to scale; colour |u| in mm)'\n"
       << "plot '" << d << "/displacement.csv' every ::1 using ($1*1e3):($2*1e3):($3*1e3):($4*1e3):(sqrt($3**2+$4**2)*1e3) "
       << "with vectors nohead lw 0.6 lc palette\n";
  if (strain)
    gp << "set title 'local shear strain over the last 0.02 of eps1 (strain_field.csv)'\nset cbrange [0:*]\n"
       << "plot '" << d << "/strain_field.csv' every ::1 using ($1*1e3):($2*1e3):($7 > 0 && $6 > 0 ? $3 : 1/0) "
       << "with points pt 7 ps 0.35 lc palette\n";
  gp << "unset multiplot\n";
  write_file_atomic(d + "/fields.gnuplot", gp.str());
  const std::string cmd = "gnuplot '" + d + "/fields.gnuplot' >'" + d + "/fields.log' 2>&1";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed: see " + d + "/fields.log";
  fs::remove(dir / "fields.log");
  return "";
}

// The measures of the curve alone (summarise_biaxial with its default options): peak and
// residual friction, dilation, E/K_n and ν, the theoretical band orientations. Used by the run
// (result.json) and by the table, which recomputes them from each case's curve.csv so that every
// row of it comes from the same analysis.
json curve_measures(const std::vector<ra::BiaxialPoint>& pts, double k_n) {
  json a = json::object();
  try {
    const ra::BiaxialSummary s = ra::summarise_biaxial(pts);
    a["peak_friction_deg"] = s.peak_friction_deg;
    a["eps1_at_peak_friction"] = s.eps1_at_peak_friction;
    a["peak_deviator"] = s.peak_deviator;
    a["residual_friction_deg"] = s.residual_friction_deg;
    a["dilation_deg"] = s.dilation_deg;
    a["dilation_se_deg"] = s.dilation_se_deg;
    a["eps1_at_dilation"] = s.eps1_at_dilation;
    a["dilation_at_peak_deg"] = s.dilation_at_peak_deg;
    a["young_modulus"] = s.young_modulus;
    a["young_modulus_se"] = s.young_modulus_se;
    a["young_over_kn"] = k_n > 0 ? s.young_modulus / k_n : 0.0;
    a["young_over_kn_se"] = k_n > 0 ? s.young_modulus_se / k_n : 0.0;
    a["poisson_ratio"] = s.poisson_ratio;
    a["poisson_ratio_se"] = s.poisson_ratio_se;
    a["elastic_fit_strain"] = ra::BiaxialAnalysisOptions{}.eps_fit;
    // the constant-σ3 readings over the same window, and σ3's drift there (the servo's lag)
    a["young_fit"] = fit_json(s.young_fit);
    a["poisson_fit"] = fit_json(s.poisson_fit);
    a["sigma3_fit"] = fit_json(s.sigma3_fit);
    const ra::BandOrientations t = ra::theoretical_band_orientations(s.peak_friction_deg, s.dilation_deg);
    a["band_mohr_coulomb_deg"] = t.mohr_coulomb;
    a["band_roscoe_deg"] = t.roscoe;
    a["band_arthur_vardoulakis_deg"] = t.arthur_vardoulakis;
  } catch (const std::exception& e) {
    a["curve_error"] = e.what();
  }
  return a;
}

// The measures of a finished test (biaxial_analysis.hpp): the curve's, and the shear band of the
// total displacement since the start of the shear and of the last `band_window` of axial strain
// (the band active at the end); the strain field of the latter to strain_field.csv.
json analyse(const ra::BiaxialResult& r, const fs::path& dir) {
  json a = json::object();
  std::vector<ra::BiaxialPoint> pts;
  for (const auto& row : r.rows) pts.push_back({row.eps1, row.eps3, row.sigma1, row.sigma3});
  double max_s3_error = 0, max_inertial = 0;
  for (const auto& row : r.rows) {
    max_s3_error = std::max(max_s3_error, std::abs(row.sigma3 / row.sigma3_target - 1.0));
    max_inertial = std::max(max_inertial, row.inertial_number);
  }
  a["max_sigma3_error"] = max_s3_error;  // the lateral servo's worst relative error over the rows
  double mean_err = 0;
  for (const auto& row : r.rows) mean_err += std::abs(row.sigma3 / row.sigma3_target - 1.0);
  a["mean_sigma3_error"] = r.rows.empty() ? 0.0 : mean_err / static_cast<double>(r.rows.size());
  a["max_inertial_number"] = max_inertial;
  a.update(curve_measures(pts, r.k_n));
  if (r.frames.size() >= 2) {
    constexpr double band_window = 0.02;  // axial strain of the incremental field
    const ra::PositionFrame& last = r.frames.back();
    std::size_t k0 = 0;
    for (std::size_t k = 0; k + 1 < r.frames.size(); ++k)
      if (r.frames[k].eps1 <= last.eps1 - band_window + 1e-9) k0 = k;
    const auto band = [&](const ra::PositionFrame& from, const char* key, const char* csv) {
      try {
        const ra::Box2D box{from.x_lo, from.x_hi, from.y_lo, from.y_hi};
        const ra::DisplacementField f = field_between(from, last, r.radius);
        if (!csv) write_displacement_csv(dir / "displacement.csv", f);
        const auto strains = ra::local_strain(f, box);
        const ra::ShearBand b = ra::find_shear_band(f, box);
        json j = band_json(b);
        j["eps1_from"] = from.eps1;
        j["eps1_to"] = last.eps1;
        a[key] = j;
        if (csv) ra::write_strain_field_csv(dir / csv, strains);
      } catch (const std::exception& e) {
        a[key] = json{{"error", e.what()}};
      }
    };
    band(r.frames.front(), "band_total", nullptr);
    band(r.frames[k0], "band_incremental", "strain_field.csv");
  }
  return a;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? kNone : s / static_cast<double>(v.size());
}
double std_error(const std::vector<double>& v) {
  if (v.size() < 2) return kNone;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}
std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The (ε1, ε3, σ1, σ3) rows of a case's curve.csv (write_biaxial_csv's columns).
std::vector<ra::BiaxialPoint> read_curve(const fs::path& file) {
  const rollbench::sweep::CsvTable t = rollbench::sweep::read_csv(file);
  const std::size_t c1 = t.index("eps1"), c3 = t.index("eps3"), s1 = t.index("sigma1_n_per_m"), s3 = t.index("sigma3_n_per_m");
  std::vector<ra::BiaxialPoint> pts;
  pts.reserve(t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    const auto value = [&](std::size_t c) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(r.at(c), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != r.at(c).size())
        throw ra::InputError(file.string() + " row " + std::to_string(i + 1) + ": " + t.columns[c] + " = '" + r.at(c) +
                             "' is not allowed; allowed: a number");
      return v;
    };
    pts.push_back({value(c1), value(c3), value(s1), value(s3)});
  }
  return pts;
}

// table.csv and table.md of every finished case under `out` (all its alpha_* folders, whichever
// run computed them): per α, mean ± standard error over the packings, seed 001's values beside.
void write_table(const fs::path& out) {
  std::vector<double> alphas;
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("alpha_", 0) != 0) continue;
    try {
      std::size_t used = 0;
      const double a = std::stod(name.substr(6), &used);
      if (used == name.size() - 6 && alpha_name(a) == name) alphas.push_back(a);
    } catch (const std::exception&) {
    }
  }
  std::sort(alphas.begin(), alphas.end());
  std::set<std::string> rolling_laws;
  std::string csv = "alpha,packings,peak_friction_deg,peak_friction_se,seed_friction_deg,dilation_deg,dilation_se,seed_dilation_deg,"
                    "dilation_at_peak_deg,dilation_at_peak_se,"
                    "young_over_kn,young_over_kn_se,seed_young_over_kn,poisson_ratio,poisson_se,seed_poisson,distinct_bands,"
                    "band_acute_deg,band_acute_se,seed_band_acute_deg,band_arthur_vardoulakis_deg,thickness_d50,thickness_se,"
                    "seed_thickness_d50,max_sigma3_error,max_inertial_number\n";
  std::string md =
      "Curve measures (φ_s, ψ, E/K_n, ν) recomputed from each case's curve.csv by the binary that wrote this table (E and ν: "
      "the 2D elastic inversion over ε1 ≤ " + num(ra::BiaxialAnalysisOptions{}.eps_fit) + ", docs/biaxial.md §2.3); bands and servo "
      "figures from its result.json. Mean ± standard error over n packings.\n\n"
      "| α | n | φ_s peak (°) | seed | ψ steepest (°) | ψ at peak (°) | seed | E/K_n | seed | ν | seed | distinct bands | θ_m (°) | seed | θ_AV (°) | "
      "thickness (D50) | seed | max σ3 error | max I |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (double a : alphas) {
    std::vector<double> phi, psi, psi_peak, E, nu, theta, av, thick, s3err, inertial;
    int n = 0, distinct = 0;
    if (!fs::is_directory(out / alpha_name(a))) continue;
    for (const auto& entry : fs::directory_iterator(out / alpha_name(a))) {
      const fs::path f = entry.path() / "result.json";
      if (!fs::exists(f)) continue;
      std::ifstream in(f);
      const json j = json::parse(in);
      if (j.value("status", std::string()) != "ok" || !j.contains("analysis")) continue;
      // the curve's measures recomputed by this binary (curve_measures), the bands and the servo's
      // figures as the run wrote them
      json x = j["analysis"];
      if (fs::exists(entry.path() / "curve.csv")) x.update(curve_measures(read_curve(entry.path() / "curve.csv"), j.value("k_n", 0.0)));
      if (!x.contains("peak_friction_deg") || x.contains("curve_error")) continue;
      if (j.contains("config") && j["config"].contains("model"))
        rolling_laws.insert(j["config"]["model"].value("rolling", std::string()));
      ++n;
      phi.push_back(x["peak_friction_deg"]);
      psi.push_back(x["dilation_deg"]);
      psi_peak.push_back(x["dilation_at_peak_deg"]);
      E.push_back(x["young_over_kn"]);
      nu.push_back(x["poisson_ratio"]);
      av.push_back(x["band_arthur_vardoulakis_deg"]);
      s3err.push_back(x["max_sigma3_error"]);
      inertial.push_back(x["max_inertial_number"]);
      // the band of the total displacement since the start of the shear (seed 001 Fig. 8), when distinct and refined
      if (x.contains("band_total") && x["band_total"].value("distinct", false) && x["band_total"].value("refined", false)) {
        ++distinct;
        theta.push_back(x["band_total"]["orientation_acute_deg"]);
        if (x["band_total"].value("thickness_resolved", false)) thick.push_back(x["band_total"]["thickness_d50"]);
      }
    }
    if (n == 0) continue;
    SeedValue sv{a, kNone, kNone, kNone, kNone};
    for (const auto& q : kSeed001)
      if (q.alpha == a) sv = q;
    const double s3max = s3err.empty() ? kNone : *std::max_element(s3err.begin(), s3err.end());
    const double imax = inertial.empty() ? kNone : *std::max_element(inertial.begin(), inertial.end());
    csv += num(a, 6) + "," + std::to_string(n) + "," + num(mean(phi)) + "," + num(std_error(phi)) + "," + num(sv.friction_deg) + "," +
           num(mean(psi)) + "," + num(std_error(psi)) + "," + num(sv.dilation_deg) + "," + num(mean(psi_peak)) + "," +
           num(std_error(psi_peak)) + "," + num(mean(E)) + "," + num(std_error(E)) +
           "," + num(kSeedYoungOverKn) + "," + num(mean(nu)) + "," + num(std_error(nu)) + "," + num(kSeedPoisson) + "," +
           std::to_string(distinct) + "," + num(mean(theta)) + "," + num(std_error(theta)) + "," + num(sv.band_acute_deg) + "," +
           num(mean(av)) + "," + num(mean(thick)) + "," + num(std_error(thick)) + "," + num(sv.thickness_d50) + "," + num(s3max) +
           "," + num(imax) + "\n";
    const auto pm = [](const std::vector<double>& v) { return num(mean(v)) + " ± " + num(std_error(v), 2); };
    md += "| " + num(a, 6) + " | " + std::to_string(n) + " | " + pm(phi) + " | " + num(sv.friction_deg) + " | " + pm(psi) + " | " + pm(psi_peak) + " | " +
          num(sv.dilation_deg) + " | " + pm(E) + " | " + num(kSeedYoungOverKn) + " | " + pm(nu) + " | " + num(kSeedPoisson) + " | " +
          std::to_string(distinct) + "/" + std::to_string(n) + " | " + pm(theta) + " | " + num(sv.band_acute_deg) + " | " + pm(av) +
          " | " + pm(thick) + " | " + num(sv.thickness_d50) + " | " + num(s3max, 2) + " | " + num(imax, 2) + " |\n";
  }
  std::string laws;
  for (const auto& l : rolling_laws) laws += (laws.empty() ? "" : ", ") + l;
  if (!(rolling_laws.size() == 1 && *rolling_laws.begin() == "iwashita_oda"))
    md = "Rolling law: " + laws + ", at Iwashita–Oda's strength α (μ_r = 2α, docs/biaxial.md §8.6); seed 001's values are "
         "Iwashita–Oda's.\n\n" + md;
  write_file_atomic((out / "table.csv").string(), csv);
  write_file_atomic((out / "table.md").string(), md);
}

void run(const Options& o) {
  json doc;
  if (!o.config.empty()) {
    std::ifstream in(o.config);
    if (!in) throw ra::InputError("biaxial: --config '" + o.config + "' cannot be opened");
    try {
      doc = json::parse(in);
    } catch (const json::exception& e) {
      throw ra::InputError("biaxial: --config '" + o.config + "' is not valid JSON (" + e.what() + ")");
    }
    if (!doc.is_object()) throw ra::InputError("biaxial: --config '" + o.config + "' is not a JSON object");
  } else {
    if (o.preset != "quick" && o.preset != "paper")
      throw ra::InputError("biaxial: --preset '" + o.preset + "' is unknown; valid: quick, paper");
    doc = preset(o.preset);
  }
  for (const auto& [k, v] : doc.items())
    if (k != "prepare" && k != "biaxial" && k != "alpha" && k != "packings")
      throw ra::InputError("biaxial config: unknown key '" + k + "'; valid: prepare, biaxial, alpha, packings");
  if (!doc.contains("prepare") || !doc.contains("biaxial"))
    throw ra::InputError("biaxial config: 'prepare' and 'biaxial' sections are both required");
  // the command line's overrides, then everything validated before any work
  json& b = doc["biaxial"];
  if (o.sigma3 > 0) b["sigma3"] = o.sigma3, doc["prepare"]["pressure"] = o.sigma3;
  if (o.inertial_number > 0) b["inertial_number"] = o.inertial_number, b.erase("axial_strain_rate");
  if (o.mu > 0) {
    for (const char* key : {"mu_s", "mu_d"}) b["model"]["tangential_params"][key] = o.mu;
  }
  std::vector<double> alphas;
  if (!o.alphas.empty()) {
    alphas = parse_list(o.alphas, "--alpha");
  } else if (doc.contains("alpha")) {
    if (!doc["alpha"].is_array() || doc["alpha"].empty())
      throw ra::InputError("biaxial config: 'alpha' = " + doc["alpha"].dump() + " is not allowed; allowed: a list of numbers >= 0");
    for (const auto& a : doc["alpha"]) {
      if (!a.is_number() || a.get<double>() < 0)
        throw ra::InputError("biaxial config: 'alpha' entry " + a.dump() + " is not allowed; allowed: a number >= 0");
      alphas.push_back(a.get<double>());
    }
  }
  const bool sweep_alpha = !alphas.empty();
  if (!sweep_alpha) alphas = {-1.0};  // the file's own rolling law, as it is
  if (sweep_alpha && b["model"].value("rolling", std::string()) != "iwashita_oda")
    throw ra::InputError("biaxial: an alpha sweep needs the rolling law 'iwashita_oda' (model.rolling = '" +
                         b["model"].value("rolling", std::string()) + "')");
  const bool matched = !o.law.empty() && o.law != "iwashita_oda";
  if (!o.law.empty() && !sweep_alpha)
    throw ra::InputError("biaxial: --law '" + o.law + "' is not allowed without an alpha list (the law is set at IO's strength alpha)");
  if (matched) {
    const auto names = RollingLaws::names();
    if (std::find(names.begin(), names.end(), o.law) == names.end())
      throw ra::InputError("biaxial: --law '" + o.law + "' is not allowed; allowed: a rolling law of the registry (" +
                           RollingLaws::names_joined() + ")");
  }
  int packings = o.packings > 0 ? o.packings : doc.value("packings", 1);
  if (packings < 1 || packings > 1000)
    throw ra::InputError("biaxial: 'packings' = " + std::to_string(packings) + " is not allowed; allowed 1 to 1000");
  ra::PrepConfig prep = ra::prep_config_from_json(doc["prepare"]);
  if (o.threads > 0) prep.threads = o.threads;
  // the reference contact of a matched law (matched_rolling_params): radii uniform in [r_min, r_max]
  const double mean_radius = 0.5 * (prep.r_min + prep.r_max), density = prep.density;
  const double sigma3 = b.value("sigma3", 0.0);
  // ε̇ = I sqrt(σ3/ρ)/d̄ (biaxial.hpp), or the file's own rate
  const double axial_rate = b.contains("axial_strain_rate")
                                ? b.value("axial_strain_rate", 0.0)
                                : b.value("inertial_number", 0.0) * std::sqrt(sigma3 / density) / (2.0 * mean_radius);
  struct Job {
    double alpha;
    int packing;
    ra::BiaxialConfig cfg;
    fs::path dir;
  };
  std::vector<Job> jobs;
  const fs::path out(o.out);
  // the cases' folder: OUT, or OUT/LAW for another law at IO's strength (the samples stay in OUT)
  const fs::path cases = matched ? out / o.law : out;
  if (o.packing >= packings)
    throw ra::InputError("biaxial: --packing " + std::to_string(o.packing) + " is not allowed; allowed 0 to packings - 1 = " +
                         std::to_string(packings - 1));
  for (double a : alphas)
    for (int k = 0; k < packings; ++k) {
      if (o.packing >= 0 && k != o.packing) continue;
      json bj = b;
      if (a >= 0 && matched) {
        const double J_n = b["model"]["rolling_params"].value("J_n", IwashitaOda::Params{}.J_n);
        const auto params = [&](double alpha, const json& model) {
          return matched_rolling_params(o.law, alpha, J_n, mean_radius, sigma3, model["normal_params"].value("k_n", 0.0),
                                        density, axial_rate, model["tangential_params"].value("mu_s", 0.0),
                                        model["tangential_params"].value("k_t", 0.0));
        };
        bj["model"]["rolling"] = o.law;
        bj["model"]["rolling_params"] = params(a, b["model"]);
        // the walls keep no rolling strength (the seed's α = 0 there), in the same law
        bj["wall_model"]["rolling"] = o.law;
        bj["wall_model"]["rolling_params"] = params(0.0, b["wall_model"]);
      } else if (a >= 0) {
        bj["model"]["rolling_params"]["alpha"] = a;
      }
      const fs::path dir = cases / (a >= 0 ? alpha_name(a) : "case") / ("p" + std::to_string(k));
      if (bj.value("snapshot_interval", 0.0) > 0) bj["snapshot_path"] = (dir / "snapshot.dump").string();
      Job j{a, k, ra::fields_from_json<ra::BiaxialConfig>(bj, "biaxial"), dir};
      if (o.threads > 0) j.cfg.threads = o.threads;
      jobs.push_back(std::move(j));
    }
  if (o.tables_only) {
    if (!sweep_alpha) throw ra::InputError("biaxial: --tables-only is not allowed without an alpha list (the table is per alpha)");
    if (!fs::is_directory(cases))
      throw ra::InputError("biaxial: --out '" + out.string() + "' is not a folder; --tables-only needs a finished sweep's folder");
    for (double a : alphas)
      for (int k = 0; k < packings; ++k)
        if (const fs::path dir = cases / alpha_name(a) / ("p" + std::to_string(k)); finished(dir) && !fs::exists(dir / "fields.png"))
          if (const std::string note = plot_fields(dir); !note.empty() && !o.quiet)
            std::cerr << "rollbench biaxial: " << dir.string() << ": " << note << "\n";
    write_table(cases);
    if (!o.quiet) std::cerr << "rollbench biaxial: table in " << (cases / "table.md").string() << "\n";
    return;
  }
  fs::create_directories(out / "samples");
  fs::create_directories(cases);
  json written = doc;
  if (matched) written["law"] = o.law;  // the cases' law, at IO's strength (their result.json has its parameters)
  write_file_atomic((cases / "config.json").string(), written.dump(2) + "\n");
  // samples first, one per packing (seed + k), reused when present
  std::vector<ra::Sample> samples(packings);
  for (int k = 0; k < packings; ++k) {
    if (o.packing >= 0 && k != o.packing) continue;
    const fs::path sp = out / "samples" / ("p" + std::to_string(k) + ".sample");
    if (fs::exists(sp)) {
      samples[k] = ra::Sample::load(sp.string());
      continue;
    }
    ra::PrepConfig pk = prep;
    pk.seed = prep.seed + static_cast<std::uint64_t>(k);
    if (!o.quiet) std::cerr << "rollbench biaxial: preparing packing " << k << " (" << pk.n << " disks)\n";
    StatusLine line;
    samples[k] = ra::prepare_sample(pk, [&](const ra::PrepProgress& p) {
      if (o.quiet) return;
      char buf[160];
      std::snprintf(buf, sizeof buf, "  prep step %lld  P = %.4g  phi = %.4f  %.0f s", static_cast<long long>(p.step), p.pressure,
                    p.volume_fraction, p.wall_seconds);
      line.update(buf);
    });
    line.finish();
    samples[k].save(sp.string());
  }
  std::mutex io;
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0};
  const auto worker = [&] {
    for (std::size_t q = next++; q < jobs.size(); q = next++) {
      const Job& j = jobs[q];
      if (finished(j.dir)) {
        std::lock_guard<std::mutex> g(io);
        if (!o.quiet) std::cerr << "rollbench biaxial: " << j.dir.string() << " finished before (reused)\n";
        continue;
      }
      fs::create_directories(j.dir);
      const ra::BiaxialConfig& cfg = j.cfg;
      const auto t0 = std::chrono::steady_clock::now();
      ra::BiaxialResult r;
      try {
        r = ra::run_biaxial(samples[j.packing], cfg);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(io);
        std::cerr << "rollbench biaxial: " << j.dir.string() << " failed: " << e.what() << "\n";
        ++failures;
        continue;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ra::write_biaxial_csv(r.rows, (j.dir / "curve.csv").string());
      if (cfg.fabric_curves) write_file_atomic((j.dir / "fabric.csv").string(), ra::fabric_csv(r.fabric));
      json res{{"status", ra::to_string(r.status)}, {"message", r.message}, {"alpha", j.alpha >= 0 ? json(j.alpha) : json()},
               {"packing", j.packing}, {"particles", samples[j.packing].size()},
               {"sample_solid_fraction", samples[j.packing].volume_fraction}, {"dt", r.dt}, {"t_c", r.t_c},
               {"axial_strain_rate", r.axial_strain_rate}, {"height0", r.height0}, {"width0", r.width0},
               {"consolidation_steps", r.consolidation_steps}, {"consolidated_solid_fraction", r.consolidated_solid_fraction},
               {"mean_diameter", r.mean_diameter}, {"fast_path", r.fast_path}, {"ledger_closed", r.ledger_closed},
               {"max_ledger_residual", r.max_ledger_residual}, {"timing", ra::to_json(r.timing)},
               {"analysis", analyse(r, j.dir)}, {"k_n", r.k_n}, {"config", ra::fields_to_json(cfg)}, {"date", utc_now()}, {"wall_seconds", wall}};
      if (const char* commit = std::getenv("ROLLBENCH_COMMIT")) res["rollbench_commit"] = commit;
      plot_fields(j.dir);  // before result.json: a finished case has its picture (when gnuplot is there)
      write_file_atomic((j.dir / "result.json").string(), res.dump(2) + "\n");  // last: the case is finished
      std::lock_guard<std::mutex> g(io);
      if (r.status != ra::CaseStatus::ok) ++failures;
      if (!o.quiet)
        std::fprintf(stderr, "rollbench biaxial: %s: %s, peak friction angle %.2f deg, dilation %.2f deg, %.0f s\n",
                     j.dir.string().c_str(), ra::to_string(r.status).c_str(), res["analysis"].value("peak_friction_deg", 0.0),
                     res["analysis"].value("dilation_deg", 0.0), wall);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, o.jobs); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (sweep_alpha) {
    write_table(cases);
    if (!o.quiet) std::cerr << "rollbench biaxial: table in " << (cases / "table.md").string() << "\n";
  }
  if (failures > 0) throw std::runtime_error(std::to_string(failures.load()) + " biaxial case(s) failed (see above)");
}
}  // namespace

void add_biaxial_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("biaxial", "2D biaxial compression of seed 001 (docs/biaxial.md)");
  auto* preset_opt =
      cmd->add_option("--preset", o->preset, "quick (about 1,000 disks, minutes) or paper (seed 001's sample and alpha table)");
  cmd->add_option("--config", o->config, "a file {prepare, biaxial, alpha, packings} instead of a preset")->excludes(preset_opt);
  cmd->add_option("--out", o->out, "output folder (default biaxial_out)");
  cmd->add_option("--alpha", o->alphas, "Iwashita-Oda coefficients, comma-separated (overrides the preset's list)");
  cmd->add_option("--packings", o->packings, "independent samples per alpha")->check(CLI::Range(1, 1000));
  cmd->add_option("--sigma3", o->sigma3, "confining stress (N/m), also the preparation pressure")->check(CLI::PositiveNumber);
  cmd->add_option("--mu", o->mu, "interparticle friction coefficient")->check(CLI::PositiveNumber);
  cmd->add_option("--inertial-number", o->inertial_number, "axial inertial number of the test")->check(CLI::PositiveNumber);
  cmd->add_option("--packing", o->packing, "run only this packing (0 to packings - 1; the table still gathers every finished one)")
      ->check(CLI::Range(0, 999));
  cmd->add_option("--jobs", o->jobs, "cases run at the same time")->check(CLI::Range(1, 256));
  cmd->add_option("--threads", o->threads, "OpenMP threads per case")->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->add_option("--law", o->law,
                  "run the alpha list with this rolling law at Iwashita-Oda's strength (mu_r = 2 alpha; docs/biaxial.md 8.6)");
  cmd->add_flag("--tables-only", o->tables_only,
                "run nothing: rewrite table.md/csv of --out from its finished cases (their curves re-analysed) and draw the "
                "missing fields.png");
  cmd->callback([o] { run(*o); });
}

}  // namespace rollbench::app
