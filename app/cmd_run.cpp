// `rollbench run`: one assembly case from a JSON file (schema: assemblies/README.md), or just
// a LAMMPS data conversion. Prints throughput (particle-steps/s, ns/contact), mean Z and stress.
// --csv writes the curve rows with the columns of CurveRow::fields() (the sweep's curve names:
// gamma, tau_over_p, solid_fraction, spin_over_vorticity, …), --units their units.csv.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/progress.hpp"

namespace rollbench::app {

namespace {
using nlohmann::json;
namespace ra = rollbench::assemblies;

struct RunOptions {
  std::string case_file, write_lammps, read_lammps, out_csv, out_json, out_units, out_fabric, boundary = "lees_edwards";
  int dim = 3, threads = 0;
};

// A small section of the case file (sample, lammps_data, output): an object whose keys are the
// listed ones, each a string, or for "dim" the whole number 2 or 3; else an InputError naming
// the section, the key, the value and what is allowed.
void check_section(const json& j, const std::string& name, const std::vector<std::string>& keys) {
  std::string list;
  for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
  if (!j.is_object()) throw ra::InputError("case file: '" + name + "' = " + j.dump() + " is not allowed; allowed an object with keys " + list);
  for (const auto& [k, v] : j.items()) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw ra::InputError("case file: " + name + ": unknown key '" + k + "'; valid: " + list);
    if (k == "dim") {
      if (!v.is_number_integer() || (v.get<long long>() != 2 && v.get<long long>() != 3))
        throw ra::InputError("case file: " + name + ": 'dim' = " + v.dump() + " is not allowed; allowed 2 or 3");
    } else if (!v.is_string()) {
      throw ra::InputError("case file: " + name + ": '" + k + "' = " + v.dump() + " is not allowed; allowed a string (a path or a name)");
    }
  }
}

// One `rollbench run` at a time per snapshot or checkpoint file (two runs appending to one dump
// interleave their frames): an flock(2) on "<path>.lock", held for the run, the file removed at
// the end. The kernel drops the lock when the process ends, even killed, so a lock file left by
// a killed run does not block the next one.
class RunFileLock {
 public:
  RunFileLock(const std::string& path, const char* field) : lock_(path + ".lock") {
    fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw std::runtime_error("cannot create lock file '" + lock_ + "' for case '" + field + "' = '" + path + "': " +
                               std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
      throw ra::InputError("case '" + std::string(field) + "' = '" + path + "' is in use by another rollbench run (lock '" +
                           lock_ + "'); wait until it ends, or give this run another " + field);
    }
  }
  ~RunFileLock() {
    if (fd_ >= 0) {
      ::unlink(lock_.c_str());
      ::close(fd_);
    }
  }
  RunFileLock(const RunFileLock&) = delete;
  RunFileLock& operator=(const RunFileLock&) = delete;

 private:
  std::string lock_;
  int fd_ = -1;
};

ra::Sample obtain_sample(const json& j, const RunOptions& o) {
  if (!o.read_lammps.empty()) return ra::read_lammps_data(o.read_lammps, o.dim, ra::boundary_from_string(o.boundary));
  if (j.contains("lammps_data")) {
    const auto& l = j.at("lammps_data");
    if (!l.contains("file")) throw ra::InputError("case file: lammps_data: 'file' is missing; allowed the path of a LAMMPS data file");
    return ra::read_lammps_data(l.at("file").get<std::string>(), l.value("dim", 3),
                                ra::boundary_from_string(l.value("boundary", std::string("lees_edwards"))));
  }
  const std::string file = j.contains("sample") ? j.at("sample").value("file", std::string()) : std::string();
  if (!file.empty() && std::filesystem::exists(file)) {
    std::cerr << "rollbench run: sample " << file << " (reused)\n";
    return ra::Sample::load(file);
  }
  if (!j.contains("prepare")) {
    if (o.case_file.empty())
      throw ra::InputError("rollbench run: nothing to run; give --case FILE (a case file) or --read-lammps-data FILE "
                           "(or --units FILE)");
    if (!file.empty())
      throw ra::InputError("case file '" + o.case_file + "': sample 'file' = '" + file +
                           "' does not exist, and there is no 'prepare' to make it; allowed: an existing sample "
                           "file, or a 'prepare' section (the sample is then prepared and saved there)");
    throw ra::InputError("case file '" + o.case_file +
                         "': no particles; allowed: a 'sample' file, a 'prepare' section or a 'lammps_data' file");
  }
  ra::PrepConfig pc = ra::prep_config_from_json(j.at("prepare"));
  if (o.threads > 0) pc.threads = o.threads;
  std::cerr << "rollbench run: preparing " << pc.n << " particles (" << pc.dim << "D, " << ra::to_string(pc.boundary) << ")\n";
  ra::Sample s = [&] {
    StatusLine line;  // in place on a terminal, a line per report in a log
    return ra::prepare_sample(pc, [&](const ra::PrepProgress& p) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  prep step %lld  P = %.4g  phi = %.4f  E_kin ratio %.2e  %.0f s",
                    static_cast<long long>(p.step), p.pressure, p.volume_fraction, p.kinetic_ratio, p.wall_seconds);
      line.update(buf);
    });
  }();
  std::fprintf(stderr, "rollbench run: prepared: P = %.4g, phi = %.4f\n", s.pressure, s.volume_fraction);
  if (!file.empty()) s.save(file);
  return s;
}

// units.csv of the curve rows: column, unit, meaning (the sweep's units.csv has the same header).
void write_units(const std::string& path) {
  std::string t = "column,unit,meaning\n";
  for (const auto& r : ra::units_rows<ra::CurveRow>()) {
    std::string meaning = r[2];
    std::replace(meaning.begin(), meaning.end(), ',', ';');
    t += r[0] + "," + r[1] + "," + meaning + "\n";
  }
  write_file_atomic(path, t);
}

// The case file read and checked (top-level keys, small sections, the case validated), before
// any work.
json read_case_file(const RunOptions& o, std::optional<ra::CaseConfig>& cfg) {
  json j = json::object();
  if (!o.case_file.empty()) {
    std::ifstream in(o.case_file);
    if (!in) throw ra::InputError("case file '" + o.case_file + "' cannot be opened");
    try {
      j = json::parse(in);
    } catch (const json::exception& e) {
      throw ra::InputError("case file '" + o.case_file + "' is not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object()) throw ra::InputError("case file '" + o.case_file + "' is not a JSON object; allowed {\"case\": ..., ...}");
  }
  for (const auto& [k, v] : j.items())
    if (k != "sample" && k != "prepare" && k != "lammps_data" && k != "case" && k != "output")
      throw ra::InputError("case file: unknown key '" + k + "'; valid: sample, prepare, lammps_data, case, output");
  if (j.contains("sample")) check_section(j.at("sample"), "sample", {"file"});
  if (j.contains("lammps_data")) check_section(j.at("lammps_data"), "lammps_data", {"file", "dim", "boundary"});
  if (j.contains("output")) check_section(j.at("output"), "output", {"curve_csv", "result_json", "fabric_csv"});
  // the case is read (and validated) before any work
  if (j.contains("case")) cfg = ra::case_config_from_json(j.at("case"));
  return j;
}

void run(const RunOptions& o) {
  if (!o.out_units.empty()) write_units(o.out_units);
  if (o.case_file.empty() && o.read_lammps.empty() && !o.out_units.empty()) return;
  std::optional<ra::CaseConfig> cfg;
  const json j = read_case_file(o, cfg);
  const ra::Sample s = obtain_sample(j, o);
  if (!o.write_lammps.empty()) {
    ra::write_lammps_data(s, o.write_lammps);
    std::cerr << "rollbench run: wrote " << o.write_lammps << "\n";
  }
  if (!cfg) {
    if (o.write_lammps.empty()) throw ra::InputError("case file: no 'case' to run (and no --write-lammps-data)");
    return;
  }
  if (o.threads > 0) cfg->threads = o.threads;
  const json out = j.value("output", json::object());
  const std::string fabric_csv = !o.out_fabric.empty() ? o.out_fabric : out.value("fabric_csv", std::string());
  if (!fabric_csv.empty()) cfg->fabric_curves = 1;
  std::optional<RunFileLock> snapshot_lock, checkpoint_lock;
  if (cfg->snapshot_interval > 0) snapshot_lock.emplace(cfg->snapshot_path, "snapshot_path");
  if (!cfg->checkpoint_path.empty()) checkpoint_lock.emplace(cfg->checkpoint_path, "checkpoint_path");
  ra::CaseObserver obs;
  StatusLine line;  // in place on a terminal, a line per report in a log
  obs.progress = [&](const ra::CaseProgress& p) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  strain %.4f / %.4f  (%s, about %s left)", p.strain, p.strain_end,
                  format_duration(p.wall_seconds).c_str(), format_duration(p.eta_seconds).c_str());
    line.update(buf);
  };
  const ra::CaseResult r = ra::run_case(s, *cfg, obs);
  line.finish();
  // steady means over the second half of the rows
  double Z = 0, mu = 0, P = 0;
  std::size_t n = 0;
  for (std::size_t k = r.rows.size() / 2; k < r.rows.size(); ++k, ++n) {
    Z += r.rows[k].coordination;
    mu += r.rows[k].tau_over_p;
    P += r.rows[k].pressure;
  }
  if (n) { Z /= n; mu /= n; P /= n; }
  std::printf("status %s%s%s\n", ra::to_string(r.status).c_str(), r.message.empty() ? "" : ": ", r.message.c_str());
  std::printf("particles %zu  steps %lld  dt %.4g s  (t_c %.4g s)  shear rate %.4g 1/s\n", s.size(),
              static_cast<long long>(r.timing.steps), r.dt, r.t_c, r.shear_rate);
  std::printf("throughput %.4g particle-steps/s  %.2f ns/contact  contacts/particle %.3f  pairs/particle %.3f  rebuilds %lld  wall %.2f s\n",
              r.timing.particle_steps_per_s, r.timing.ns_per_contact, r.timing.contacts_per_particle, r.timing.pairs_per_particle,
              static_cast<long long>(r.timing.rebuilds), r.timing.wall_seconds);
  std::printf("contact loop: %s\n", r.fast_path ? "fast path (compiled for these laws, vectorised)" : "not on the fast path (laws outside it through AnyLaw)");
  std::printf("second half means: Z %.4f  tau/P %.4f  P %.5g Pa  ledger %s (max |residual| %.3e)\n", Z, mu, P,
              r.ledger_closed ? "closed" : "NOT CLOSED", r.max_ledger_residual);
  if (!fabric_csv.empty()) write_file_atomic(fabric_csv, ra::fabric_csv(r.fabric));
  const std::string csv = !o.out_csv.empty() ? o.out_csv : out.value("curve_csv", std::string());
  if (!csv.empty()) ra::write_curve_csv(r.rows, csv);
  const std::string js = !o.out_json.empty() ? o.out_json : out.value("result_json", std::string());
  if (!js.empty()) {
    json res{{"status", ra::to_string(r.status)}, {"message", r.message}, {"ledger_closed", r.ledger_closed},
             {"max_ledger_residual", r.max_ledger_residual}, {"dt", r.dt}, {"t_c", r.t_c}, {"shear_rate", r.shear_rate},
             {"fast_path", r.fast_path}, {"particles", s.size()}, {"threads", cfg->threads}, {"timing", ra::to_json(r.timing)},
             {"mean_coordination", Z}, {"mean_tau_over_p", mu}, {"mean_pressure", P}};
    write_file_atomic(js, res.dump(2) + "\n");
  }
  if (r.status == ra::CaseStatus::failed_nonfinite) throw std::runtime_error("case failed: " + r.message);
}
}  // namespace

CaseInput read_case(const std::string& case_file, int threads) {
  RunOptions o;
  o.case_file = case_file;
  o.threads = threads;
  CaseInput in;
  std::optional<ra::CaseConfig> cfg;
  in.file = read_case_file(o, cfg);
  if (!cfg) throw ra::InputError("case file '" + case_file + "': no 'case' section; allowed {\"case\": {...}, ...}");
  in.config = *cfg;
  in.sample = obtain_sample(in.file, o);
  return in;
}

void add_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "run one assembly case (JSON schema: assemblies/README.md)");
  cmd->add_option("--case", opts->case_file, "case file (JSON)");
  cmd->add_option("--threads", opts->threads, "OpenMP threads (overrides the file)")->check(CLI::Range(1, 4096));
  cmd->add_option("--write-lammps-data", opts->write_lammps, "write the sample as a LAMMPS data file (atom_style sphere)");
  cmd->add_option("--read-lammps-data", opts->read_lammps, "read the sample from a LAMMPS data file");
  cmd->add_option("--dim", opts->dim, "dimension of --read-lammps-data (2 or 3)")->check(CLI::Range(2, 3));
  cmd->add_option("--boundary", opts->boundary, "boundary of --read-lammps-data: lees_edwards | walls")
      ->check(CLI::IsMember({"lees_edwards", "walls"}));
  cmd->add_option("--csv", opts->out_csv, "write the curve rows as CSV");
  cmd->add_option("--json", opts->out_json, "write the result summary as JSON");
  cmd->add_option("--fabric-csv", opts->out_fabric,
                  "write the micro-structure at every curve row as CSV (fabric, force anisotropies, q/p, mobilisation, "
                  "Gini, rattlers: docs/fabric.md)");
  cmd->add_option("--units", opts->out_units, "write units.csv of the curve columns (column, unit, meaning); alone: only that");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace rollbench::app
