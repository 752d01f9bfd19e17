// `rollbench biaxial`: seed 001's biaxial compression (assemblies/biaxial.hpp, docs/biaxial.md).
// A preset (quick, paper) or a file gives the sample preparation and the test; --alpha runs the
// Iwashita–Oda coefficient sweep and --packings the independent samples. Every case writes its
// folder DIR/alpha_<α>/p<k>/ (curve.csv, result.json last, atomically: a case with result.json is
// finished and is not recomputed); the samples are prepared once per packing (DIR/samples/).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "rollbench/assemblies/biaxial.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/util/atomic_file.hpp"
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
            {"inertial_number", paper ? 2.5e-4 : 1e-3},
            {"strain_end", paper ? 0.15 : 0.08},
            {"output_interval", paper ? 0.0005 : 0.001},
            {"model", seed001_model(0.1)},
            {"wall_model", seed001_wall_model()},
            {"snapshot_interval", paper ? 0.01 : 0.02},
            {"fabric_curves", 1}};
  json alphas = paper ? json{0.0, 0.001, 0.01, 0.1, 0.2, 0.5, 1.0} : json{0.0, 0.1};
  return json{{"prepare", prep}, {"biaxial", test}, {"alpha", alphas}, {"packings", paper ? 3 : 1}};
}

struct Options {
  std::string preset = "quick", config, out = "biaxial_out", alphas;
  int packings = 0, jobs = 1, threads = 0;
  double sigma3 = 0, mu = 0, inertial_number = 0;
  bool quiet = false;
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

// Peak and end of the curve (the full analysis: biaxial_analysis.hpp).
json summary(const ra::BiaxialResult& r) {
  json s = json::object();
  if (r.rows.empty()) return s;
  std::size_t k = 0;
  for (std::size_t q = 0; q < r.rows.size(); ++q)
    if (r.rows[q].stress_ratio > r.rows[k].stress_ratio) k = q;
  const auto& p = r.rows[k];
  s["peak_stress_ratio"] = p.stress_ratio;
  s["peak_friction_angle_deg"] = std::asin(std::clamp(p.stress_ratio, -1.0, 1.0)) * 180.0 / M_PI;
  s["eps1_at_peak"] = p.eps1;
  s["deviator_at_peak"] = p.deviator;
  const auto& e = r.rows.back();
  s["end_eps1"] = e.eps1;
  s["end_eps_v"] = e.eps_v;
  s["end_stress_ratio"] = e.stress_ratio;
  double s3 = 0;
  for (const auto& row : r.rows) s3 = std::max(s3, std::abs(row.sigma3 / row.sigma3_target - 1.0));
  s["max_sigma3_error"] = s3;  // the lateral servo's worst relative error over the rows
  double inertial = 0;
  for (const auto& row : r.rows) inertial = std::max(inertial, row.inertial_number);
  s["max_inertial_number"] = inertial;
  return s;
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
  int packings = o.packings > 0 ? o.packings : doc.value("packings", 1);
  if (packings < 1 || packings > 1000)
    throw ra::InputError("biaxial: 'packings' = " + std::to_string(packings) + " is not allowed; allowed 1 to 1000");
  ra::PrepConfig prep = ra::prep_config_from_json(doc["prepare"]);
  if (o.threads > 0) prep.threads = o.threads;
  struct Job {
    double alpha;
    int packing;
    ra::BiaxialConfig cfg;
    fs::path dir;
  };
  std::vector<Job> jobs;
  const fs::path out(o.out);
  for (double a : alphas)
    for (int k = 0; k < packings; ++k) {
      json bj = b;
      if (a >= 0) bj["model"]["rolling_params"]["alpha"] = a;
      const fs::path dir = out / (a >= 0 ? alpha_name(a) : "case") / ("p" + std::to_string(k));
      if (bj.value("snapshot_interval", 0.0) > 0) bj["snapshot_path"] = (dir / "snapshot.dump").string();
      Job j{a, k, ra::fields_from_json<ra::BiaxialConfig>(bj, "biaxial"), dir};
      if (o.threads > 0) j.cfg.threads = o.threads;
      jobs.push_back(std::move(j));
    }
  fs::create_directories(out / "samples");
  write_file_atomic((out / "config.json").string(), doc.dump(2) + "\n");
  // samples first, one per packing (seed + k), reused when present
  std::vector<ra::Sample> samples(packings);
  for (int k = 0; k < packings; ++k) {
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
               {"max_ledger_residual", r.max_ledger_residual}, {"timing", ra::to_json(r.timing)}, {"summary", summary(r)},
               {"config", ra::fields_to_json(cfg)}, {"date", utc_now()}, {"wall_seconds", wall}};
      if (const char* commit = std::getenv("ROLLBENCH_COMMIT")) res["rollbench_commit"] = commit;
      write_file_atomic((j.dir / "result.json").string(), res.dump(2) + "\n");  // last: the case is finished
      std::lock_guard<std::mutex> g(io);
      if (r.status != ra::CaseStatus::ok) ++failures;
      if (!o.quiet)
        std::fprintf(stderr, "rollbench biaxial: %s: %s, peak sin phi %.4f at eps1 %.4f, %.0f s\n", j.dir.string().c_str(),
                     ra::to_string(r.status).c_str(), res["summary"].value("peak_stress_ratio", 0.0),
                     res["summary"].value("eps1_at_peak", 0.0), wall);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, o.jobs); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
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
  cmd->add_option("--jobs", o->jobs, "cases run at the same time")->check(CLI::Range(1, 256));
  cmd->add_option("--threads", o->threads, "OpenMP threads per case")->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace rollbench::app
