// `rollbench import --engine lammps|liggghts DIR`: the outputs of a deck written by
// `rollbench export` (cmd_export.cpp), after the engine has run in DIR, read back into
// rollbench's curve CSV (the columns of CurveRow::fields(), as `rollbench run --csv` and the
// sweep's curve.csv; quantities the engine does not output are empty cells, listed in the
// result's `not_measured`) and result JSON (the keys of `rollbench run --json` where the quantity
// exists, with `engine`). Reading is strict: a line that is not what the deck writes is an error
// naming the file, the line and what was expected; a run that did not finish is not imported.
// Units: SI; 2D per unit depth.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "engine_files.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/util/atomic_file.hpp"

namespace rollbench::app {

namespace {
using nlohmann::json;
namespace ra = rollbench::assemblies;
namespace fs = std::filesystem;

struct ImportOptions {
  std::string engine, dir, out_csv, out_json;
};

[[noreturn]] void bad(const fs::path& file, long line, const std::string& what) {
  throw ra::InputError(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

double meta_number(const json& m, const fs::path& file, const char* key, bool positive = true) {
  if (!m.contains(key) || !m.at(key).is_number()) bad(file, 0, std::string("'") + key + "' is missing or not a number");
  const double v = m.at(key).get<double>();
  if (!std::isfinite(v) || (positive && !(v > 0)))
    bad(file, 0, std::string("'") + key + "' = " + m.at(key).dump() + " is not allowed; allowed a finite number" +
                     (positive ? " > 0" : ""));
  return v;
}

// The rows of the fix ave/time file: header "# TimeStep v_rb_time …" and then, per row, the
// step and kEngineColumns.size() finite numbers, the steps increasing.
std::vector<std::vector<double>> read_curve(const fs::path& file) {
  std::ifstream in(file);
  if (!in) bad(file, 0, "cannot be opened (did the engine run in this folder? the deck writes it)");
  std::string expected = "# TimeStep";
  for (auto c : kEngineColumns) expected += " v_" + std::string(c);
  std::vector<std::vector<double>> rows;
  std::string line;
  long n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("#", 0) == 0) {
      if (line.rfind("# TimeStep", 0) == 0) {
        std::istringstream a(line), b(expected);
        std::vector<std::string> got, want;
        for (std::string w; a >> w;) got.push_back(w);
        for (std::string w; b >> w;) want.push_back(w);
        if (got != want) bad(file, n, "header '" + line + "'; expected '" + expected + "' (a deck of another rollbench version?)");
        header = true;
      }
      continue;
    }
    if (!header) bad(file, n, "a data line before the '# TimeStep …' header");
    std::istringstream s(line);
    std::vector<double> v;
    std::string w;
    while (s >> w) {
      char* end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0' || !std::isfinite(x))
        bad(file, n, "'" + w + "' is not a finite number (column " + std::to_string(v.size() + 1) + ")");
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() != kEngineColumns.size() + 1)
      bad(file, n, std::to_string(v.size()) + " numbers; expected " + std::to_string(kEngineColumns.size() + 1) +
                       " (TimeStep and the " + std::to_string(kEngineColumns.size()) + " columns of the header)");
    if (!rows.empty() && !(v[0] > rows.back()[0]))
      bad(file, n, "step " + std::to_string(static_cast<long long>(v[0])) + " does not follow step " +
                       std::to_string(static_cast<long long>(rows.back()[0])));
    rows.push_back(std::move(v));
  }
  if (!header) bad(file, 0, "no '# TimeStep …' header: not the file the deck's fix ave/time writes");
  if (rows.empty()) bad(file, 0, "no data rows");
  return rows;
}

struct LogInfo {
  std::string version;
  double loop_seconds = 0;
  long long procs = 0, steps = 0, atoms = 0, rebuilds = -1;
};

LogInfo read_log(const fs::path& file, const std::string& engine) {
  std::ifstream in(file);
  if (!in) bad(file, 0, "cannot be opened (run the engine with -log " + std::string(kEngineLogFile) + ")");
  const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms)");
  const std::regex builds(R"(Neighbor list builds = (\d+))");
  const std::regex version(engine == "lammps" ? R"(^LAMMPS \((.*)\))" : R"(^LIGGGHTS \((.*)\))");
  LogInfo li;
  int loops = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (li.version.empty() && std::regex_search(line, m, version)) li.version = m[1];
    if (std::regex_search(line, m, loop)) {
      ++loops;
      li.loop_seconds = std::stod(m[1]);
      li.procs = std::stoll(m[2]);
      li.steps = std::stoll(m[3]);
      li.atoms = std::stoll(m[4]);
    }
    if (std::regex_search(line, m, builds)) li.rebuilds = std::stoll(m[1]);
    if (line.rfind("ERROR", 0) == 0) bad(file, 0, "the engine stopped with '" + line + "'");
  }
  if (li.version.empty())
    bad(file, 0, std::string("no '") + (engine == "lammps" ? "LAMMPS (" : "LIGGGHTS (") +
                     "version)' line: not a log of --engine " + engine);
  if (loops != 1) bad(file, 0, "expected one 'Loop time of …' line (the deck's one run), found " + std::to_string(loops) +
                                   (loops == 0 ? ": the run did not finish" : ""));
  return li;
}

void import_dir(const ImportOptions& o) {
  if (o.engine != "lammps" && o.engine != "liggghts")
    throw ra::InputError("rollbench import: '--engine' = '" + o.engine + "' is not allowed; allowed: lammps, liggghts");
  const fs::path dir(o.dir);
  const fs::path meta_file = dir / kExportMetaFile;
  std::ifstream mi(meta_file);
  if (!mi) bad(meta_file, 0, "cannot be opened: not a folder written by rollbench export (or the export did not finish)");
  json meta;
  try {
    meta = json::parse(mi);
  } catch (const json::exception& e) {
    bad(meta_file, 0, std::string("is not valid JSON (") + e.what() + ")");
  }
  if (!meta.is_object() || meta.value("format", 0) != kExportFormat)
    bad(meta_file, 0, "'format' is not " + std::to_string(kExportFormat) + " (a folder of another rollbench version)");
  if (meta.value("engine", std::string()) != o.engine)
    bad(meta_file, 0, "exported for engine '" + meta.value("engine", std::string()) + "', imported as --engine " + o.engine);
  const int dim = meta.value("dim", 0);
  if (dim != 2 && dim != 3) bad(meta_file, 0, "'dim' = " + meta.value("dim", json()).dump() + "; allowed 2 or 3");
  const double dt = meta_number(meta, meta_file, "dt"), gdot = meta_number(meta, meta_file, "shear_rate");
  const double d_mean = meta_number(meta, meta_file, "mean_diameter"), rho = meta_number(meta, meta_file, "mean_density");
  const double v_solid = meta_number(meta, meta_file, "solid_volume"), V0 = meta_number(meta, meta_file, "volume0");
  const double target = meta_number(meta, meta_file, "pressure_target", false);
  const long long n_particles = meta.value("particles", 0LL), shear_steps = meta.value("shear_steps", 0LL);

  const LogInfo li = read_log(dir / kEngineLogFile, o.engine);
  if (li.atoms != n_particles)
    bad(dir / kEngineLogFile, 0, "the run ended with " + std::to_string(li.atoms) + " atoms; the export has " +
                                     std::to_string(n_particles) + " (particles were lost)");
  if (li.steps != shear_steps)
    bad(dir / kEngineLogFile, 0, "the run has " + std::to_string(li.steps) + " steps; the deck's is " + std::to_string(shear_steps));
  const fs::path curve_file = dir / kEngineCurveFile;
  const auto raw = read_curve(curve_file);
  // fix ave/time writes at the multiples of its period: the last row is the last multiple in the run
  const long long out_steps = meta.value("output_steps", 0LL);
  if (out_steps <= 0) bad(meta_file, 0, "'output_steps' is missing or not > 0");
  const long long last = shear_steps / out_steps * out_steps;
  if (static_cast<long long>(raw.back()[0]) != last)
    bad(curve_file, 0, "the last row is step " + std::to_string(static_cast<long long>(raw.back()[0])) + "; expected step " +
                           std::to_string(last) + " (the last multiple of " + std::to_string(out_steps) + " in the run's " +
                           std::to_string(shear_steps) + " steps): an unfinished run?");
  // every multiple once, from step 0 (fix ave/time) or the first period (LIGGGHTS's fix print)
  const long long first = static_cast<long long>(raw.front()[0]);
  if (first != 0 && first != out_steps)
    bad(curve_file, 0, "the first row is step " + std::to_string(first) + "; expected 0 or " + std::to_string(out_steps));
  for (std::size_t k = 1; k < raw.size(); ++k)
    if (static_cast<long long>(raw[k][0]) != static_cast<long long>(raw[k - 1][0]) + out_steps)
      bad(curve_file, 0, "row " + std::to_string(k + 1) + " is step " + std::to_string(static_cast<long long>(raw[k][0])) +
                             "; expected " + std::to_string(static_cast<long long>(raw[k - 1][0]) + out_steps) +
                             " (one row every " + std::to_string(out_steps) + " steps)");

  std::vector<ra::CurveRow> rows;
  for (const auto& v : raw) {
    ra::CurveRow r;
    const auto at = [&](std::string_view name) {
      for (std::size_t k = 0; k < kEngineColumns.size(); ++k)
        if (kEngineColumns[k] == name) return v[k + 1];
      throw std::logic_error("no engine column " + std::string(name));
    };
    r.step = static_cast<std::int64_t>(v[0]);
    r.time = at("rb_time");
    r.gamma = gdot * r.time;
    const double vol = at("rb_vol");
    if (!(vol > 0)) bad(curve_file, 0, "cell volume " + std::to_string(vol) + " at step " + std::to_string(r.step) + " is not > 0");
    r.stress[0] = at("rb_sxx"); r.stress[1] = at("rb_syy"); r.stress[2] = at("rb_szz");
    r.stress[3] = at("rb_sxy"); r.stress[4] = at("rb_sxz"); r.stress[5] = at("rb_syz");
    r.pressure = (r.stress[0] + r.stress[1] + (dim == 3 ? r.stress[2] : 0.0)) / dim;
    r.shear_stress = at("rb_tau");
    r.shear_stress_gx = at("rb_taugx");
    r.normal_stress_g = at("rb_sgg");
    r.normal_stress_target = target;
    r.tau_over_p = r.pressure != 0 ? r.shear_stress / r.pressure : NAN;
    r.volumetric_strain = std::log(vol / V0);
    r.solid_fraction = v_solid / vol;
    r.coordination = at("rb_Z");
    r.spin_over_vorticity = at("rb_spin") / (0.5 * gdot);
    r.inertial_number = r.pressure > 0 ? gdot * d_mean * std::sqrt(rho / r.pressure) : NAN;
    r.kinetic_translational = at("rb_ke");
    // not in the engine's output: the contact states and the ledger (empty cells)
    r.sliding_fraction = r.rolling_mobilised_fraction = NAN;
    r.kinetic_rotational = NAN;
    r.stored_normal = r.stored_tangential = r.stored_rolling = r.stored_twisting = NAN;
    r.dissipated_normal = r.dissipated_tangential = r.dissipated_rolling = r.dissipated_twisting = NAN;
    r.external_work = r.remap_work = r.ledger_residual = NAN;
    rows.push_back(r);
  }
  std::set<std::string> not_measured;
  for (const auto& f : ra::CurveRow::fields())
    for (const auto& r : rows)
      if (std::isnan(ra::number_of(r, f))) not_measured.insert(std::string(f.name));
  // curve CSV: CurveRow::fields() columns, 10 significant digits as write_curve_csv, NaN empty
  const auto fmt = [](double x) {
    if (std::isnan(x)) return std::string();
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", x);
    return std::string(b);
  };
  std::string csv;
  const auto line = [&csv](const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) csv += (k ? "," : "") + cells[k];
    csv += '\n';
  };
  line(ra::field_names<ra::CurveRow>());
  for (const auto& r : rows) line(ra::csv_cells(r, fmt));
  const fs::path out_csv = o.out_csv.empty() ? dir / "curve.csv" : fs::path(o.out_csv);
  const fs::path out_json = o.out_json.empty() ? dir / "result.json" : fs::path(o.out_json);
  // second-half means, as rollbench run prints and writes them
  double Z = 0, mu = 0, P = 0;
  std::size_t n = 0;
  for (std::size_t k = rows.size() / 2; k < rows.size(); ++k, ++n) {
    Z += rows[k].coordination;
    mu += rows[k].tau_over_p;
    P += rows[k].pressure;
  }
  if (n) { Z /= n; mu /= n; P /= n; }
  ra::Timing t;
  t.wall_seconds = li.loop_seconds;
  t.steps = li.steps;
  t.particle_steps_per_s = li.loop_seconds > 0 ? static_cast<double>(li.atoms) * li.steps / li.loop_seconds : 0.0;
  t.rebuilds = li.rebuilds;
  double contacts = 0;
  for (const auto& r : rows) contacts += 0.5 * r.coordination;
  t.contacts_per_particle = contacts / rows.size();
  t.ns_per_contact = t.contacts_per_particle > 0 && li.steps > 0
                         ? li.loop_seconds / (li.steps * t.contacts_per_particle * li.atoms) * 1e9 : 0.0;
  json nm = json::array();
  for (const auto& c : not_measured) nm.push_back(c);
  json timing = ra::to_json(t);
  timing.erase("pairs_per_particle");  // the engine's log gives no neighbour-pair count per step
  const json res{{"status", "ok"}, {"message", ""}, {"engine", o.engine}, {"engine_version", li.version},
                 {"mpi_ranks", li.procs}, {"threads", li.procs}, {"dt", dt}, {"t_c", meta.value("t_c", 0.0)},
                 {"shear_rate", gdot}, {"particles", n_particles}, {"timing", timing},
                 {"mean_coordination", Z}, {"mean_tau_over_p", mu}, {"mean_pressure", P},
                 {"laws", meta.value("laws", json::object())}, {"differences", meta.value("differences", json::array())},
                 {"not_measured", nm}};
  write_file_atomic(out_csv, csv);
  write_file_atomic(out_json, res.dump(2) + "\n");
  std::printf("rollbench import: %s %s, %zu rows -> %s, %s\n", o.engine.c_str(), li.version.c_str(), rows.size(),
              out_csv.string().c_str(), out_json.string().c_str());
  std::printf("%lld ranks  %lld steps  loop %.2f s  %.4g particle-steps/s\n", li.procs, li.steps, li.loop_seconds,
              t.particle_steps_per_s);
  std::printf("second half means: Z %.4f  tau/P %.4f  P %.5g Pa\n", Z, mu, P);
}
}  // namespace

void add_import_command(CLI::App& app) {
  auto opts = std::make_shared<ImportOptions>();
  auto* cmd = app.add_subcommand("import", "read an exported case's engine outputs back into rollbench's curve CSV and result JSON");
  cmd->add_option("--engine", opts->engine, "lammps | liggghts")->required();
  cmd->add_option("dir", opts->dir, "the folder rollbench export wrote and the engine ran in")->required();
  cmd->add_option("--csv", opts->out_csv, "curve CSV (default DIR/curve.csv)");
  cmd->add_option("--json", opts->out_json, "result JSON (default DIR/result.json)");
  cmd->callback([opts] { import_dir(*opts); });
}

}  // namespace rollbench::app
