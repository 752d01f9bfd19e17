// rollbench sweep — running a plan's cases (runner.hpp).
#include "rollbench/sweep/runner.hpp"

#include "rollbench/assemblies/fields.hpp"
#include "rollbench/util/checksum.hpp"
#include "rollbench/util/progress.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

namespace rollbench::sweep {

const std::vector<assemblies::FieldSpec<CurveRow>>& CurveRow::fields() {
  using R = CurveRow;
  using assemblies::column;
  using assemblies::Quantity;
  namespace q = assemblies::quantity;
  // the sweep's derived columns (the others are shared with the solver's rows, fields.hpp)
  static constexpr Quantity c_normal_stress_ratio{"normal_stress_ratio", "-",
                                                "sigma_gg / sigma_0: the normal stress the servo holds, over its target"};
  static constexpr Quantity c_tau_gx_over_p{
      "tau_gx_over_p", "-",
      "-sigma_gx/P; differs from tau_over_p (-sigma_xg/P) when the laws put net torques on the particles (M1, M2)"};
  static constexpr Quantity c_kinetic_energy{"kinetic_energy_j", "J", "translational + rotational kinetic energy"};
  static constexpr Quantity c_stored_energy{"stored_energy_j", "J", "energy in normal, tangential, rolling, twisting springs"};
  static constexpr Quantity c_dissipated_energy{"dissipated_energy_j", "J", "cumulative dissipation, all channels"};
  static const std::vector<assemblies::FieldSpec<R>> f{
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
      column(c_normal_stress_ratio, &R::normal_stress_ratio),
      column(c_tau_gx_over_p, &R::tau_gx_over_p),
      column(q::inertial_number_measured, &R::inertial_number),
      column(c_kinetic_energy, &R::kinetic_energy),
      column(c_stored_energy, &R::stored_energy),
      column(c_dissipated_energy, &R::dissipated_energy),
      column(q::dissipated_rolling, &R::dissipated_rolling),
      column(q::external_work, &R::external_work),
      column(q::ledger_residual, &R::ledger_residual),
  };
  return f;
}

std::vector<std::string> curve_columns() { return assemblies::field_names<CurveRow>(); }

CsvTable curve_table(const std::vector<CurveRow>& rows) {
  CsvTable t;
  t.columns = curve_columns();
  for (const auto& r : rows) t.add(assemblies::csv_cells(r, [](double v) { return num(v); }));
  return t;
}

std::vector<CurveRow> curve_rows(const CsvTable& t) {
  const auto& fields = CurveRow::fields();
  std::vector<std::vector<double>> cols;
  for (const auto& f : fields) cols.push_back(t.numbers(f.name));
  std::vector<CurveRow> out(t.rows.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < fields.size(); ++k) assemblies::set_number(out[i], fields[k], cols[k][i]);
  return out;
}

fs::path case_dir(const fs::path& out, const CaseSpec& c) { return out / "cases" / c.id(); }

bool case_finished(const fs::path& out, const CaseSpec& c) { return fs::is_regular_file(case_dir(out, c) / "result.json"); }

namespace {

using Clock = std::chrono::steady_clock;

std::string describe(const CaseSpec& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %s %s I=%.3g", c.model.c_str(), c.state.c_str(), c.psd.c_str(), c.inertial_number);
  return buf;
}

// Case i of n, strain reached, time left. The cost of a case is taken ∝ strain/I (the number
// of steps at fixed Δt); the time left is the remaining cost over the rate measured so far.
// On a terminal the status is one line updated in place (twice a second at most); in a log, a
// line every 5 s (util/progress.hpp). Cases started and finished are lines that stay.
class Progress {
 public:
  Progress(const Preset& p, const std::vector<CaseSpec>& todo, std::size_t n_total, std::size_t n_done_before, bool quiet)
      : p_(p), n_total_(n_total), done_(n_done_before), quiet_(quiet), start_(Clock::now()), last_(start_) {
    for (const auto& c : todo) total_cost_ += cost(c);
  }
  double cost(const CaseSpec& c) const { return p_.strain_max / c.inertial_number; }

  void finish() {
    std::lock_guard lk(m_);
    line_.finish();
  }
  void started(std::size_t slot, const CaseSpec& c) {
    std::lock_guard lk(m_);
    running_[slot] = {c, 0.0};
    if (!quiet_)
      line_.print("[sweep] case " + std::to_string(done_before_plus_started()) + " of " + std::to_string(n_total_) +
                  ": " + describe(c));
  }
  void strain(std::size_t slot, double g) {
    std::lock_guard lk(m_);
    running_[slot].second = g;
    const auto now = Clock::now();
    if (quiet_ || std::chrono::duration<double>(now - last_).count() < (line_.in_place() ? 0.5 : 5.0)) return;
    last_ = now;
    print_status_locked();
  }
  void finished(std::size_t slot, const CaseSpec& c, const std::string& status, double wall) {
    std::lock_guard lk(m_);
    running_.erase(slot);
    finished_cost_ += cost(c);
    ++done_;
    if (!quiet_)
      line_.print("[sweep] finished " + std::to_string(done_) + " of " + std::to_string(n_total_) + ": " + describe(c) +
                  ": " + status + " in " + format_duration(wall) + " | time left ~" + format_duration(eta_locked()));
  }

 private:
  std::size_t done_before_plus_started() const { return done_ + running_.size(); }
  double eta_locked() const {
    double now_cost = finished_cost_;
    for (const auto& [slot, cs] : running_) now_cost += cost(cs.first) * std::min(1.0, cs.second / p_.strain_max);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (now_cost <= 0 || elapsed <= 0) return std::nan("");
    return (total_cost_ - now_cost) * elapsed / now_cost;
  }
  void print_status_locked() {
    std::string s = "[sweep] " + std::to_string(done_) + " of " + std::to_string(n_total_) + " done;";
    for (const auto& [slot, cs] : running_) {
      char buf[200];
      std::snprintf(buf, sizeof buf, " [%s: gamma %.3f of %.3f]", describe(cs.first).c_str(), cs.second, p_.strain_max);
      s += buf;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    s += " elapsed " + format_duration(elapsed) + ", time left ~" + format_duration(eta_locked());
    line_.update(s);
  }

  const Preset& p_;
  std::size_t n_total_, done_;
  bool quiet_;
  double total_cost_ = 0, finished_cost_ = 0;
  Clock::time_point start_, last_;
  std::map<std::size_t, std::pair<CaseSpec, double>> running_;
  std::mutex m_;
  StatusLine line_;
};

// Run `n` jobs on `threads` workers; job i gets worker slot s. Exceptions are rethrown after
// all workers stop (the first one).
template <class F>
void parallel_for(std::size_t n, int threads, F&& f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex em;
  auto worker = [&](std::size_t slot) {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        f(i, slot);
      } catch (...) {
        std::lock_guard lk(em);
        if (!error) error = std::current_exception();
        next = n;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(n, 1));
  for (std::size_t s = 0; s < t; ++s) pool.emplace_back(worker, s);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

bool all_finite(const CurveRow& r) {
  const double v[] = {r.time, r.gamma, r.tau_over_p, r.volumetric_strain, r.solid_fraction, r.coordination,
                      r.sliding_fraction, r.rolling_mobilised_fraction, r.spin_over_vorticity, r.pressure,
                      r.kinetic_energy, r.stored_energy, r.dissipated_energy, r.external_work};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void prepare_folder(const Preset& p, const SweepOptions& o, const std::vector<CaseSpec>& selected) {
  const fs::path plan_file = o.out / "plan.json";
  const std::string plan = plan_json(p);
  if (fs::exists(plan_file)) {
    if (o.resume) {
      if (read_file(plan_file) != plan)
        throw std::invalid_argument("cannot resume: the sweep in '" + o.out.string() +
                                    "' was started with a different plan (see its plan.json, preset '" + p.name +
                                    "' asked now); resume with the same options or choose another --out");
      check_selection_record(o.out, o.selection, selected);
      return;
    }
    // a fresh run over an earlier sweep of ours: clear its results first
    for (const char* sub : {"cases", "samples"}) fs::remove_all(o.out / sub);
  } else if (fs::exists(o.out) && !fs::is_empty(o.out)) {
    bool ours = true;
    for (const auto& e : fs::directory_iterator(o.out)) {
      const auto n = e.path().filename().string();
      if (n != "cases" && n != "samples" && n != kSelectionRecord) ours = false;
    }
    if (!ours)
      throw std::invalid_argument("sweep output '" + o.out.string() +
                                  "' is a non-empty folder that holds no sweep (no plan.json); choose another --out");
  }
  write_selection_record(o.out, o.selection, selected);  // before plan.json: a folder with a plan has its record
  write_file_atomic(plan_file, plan);
}

}  // namespace

SweepSummary run_sweep(const Preset& p, const SweepOptions& o, CaseBackend& backend) {
  validate(p);
  if (o.out.empty()) throw std::invalid_argument("sweep: no output folder given");
  if (o.retry_failed && !o.resume) throw std::invalid_argument("sweep: --retry-failed needs --resume");
  const auto cases = select_cases(enumerate_cases(p), o.selection);
  if (fs::exists(o.out) && !fs::is_directory(o.out))
    throw std::invalid_argument("sweep output '" + o.out.string() + "' exists and is not a folder");
  const FolderLock lock(o.out);  // one process per sweep folder, before anything in it is touched
  prepare_folder(p, o, cases);
  const auto t0 = Clock::now();

  std::vector<CaseSpec> todo;
  std::set<std::string> samples_needed;
  std::vector<std::string> kept_failed;
  for (const auto& c : cases) {
    if (case_finished(o.out, c)) {
      // a finished case is read now: a truncated or corrupt result.json is an error before any work
      const fs::path f = case_dir(o.out, c) / "result.json";
      const auto j = read_result_json(f);
      if (parse_word<CaseStatus>(j.at("status").get<std::string>(), f.string()) != CaseStatus::failed) continue;
      if (!o.retry_failed) {
        kept_failed.push_back(c.id() + " (" + j.at("message").get<std::string>() + ")");
        continue;
      }
    }
    todo.push_back(c);
    samples_needed.insert(c.sample_id());
  }
  if (!kept_failed.empty()) {
    std::fprintf(stderr,
                 "[sweep] %zu case(s) failed in an earlier run and stay failed under --resume (their result.json is "
                 "kept), first: %s; to compute them again, run with --resume --retry-failed\n",
                 kept_failed.size(), kept_failed.front().c_str());
  }
  if (!o.quiet)
    std::fprintf(stderr, "[sweep] preset '%s'%s: %zu cases (%zu finished earlier, %zu to run), %d at a time, backend %s\n",
                 p.name.c_str(), o.selection.all() ? "" : (", " + o.selection.describe()).c_str(), cases.size(),
                 cases.size() - todo.size(), todo.size(), p.jobs, backend.name().c_str());

  // Samples: one per (state, psd), prepared once, written atomically, reused.
  // One sample per (state, psd, packing); packing k is prepared with seed + k.
  struct PrepJob {
    const InitialState* state;
    const SizeDistribution* psd;
    int packing;
    std::string id;
  };
  std::vector<PrepJob> prep;
  for (const auto& s : p.states)
    for (const auto& d : p.psds)
      for (int k = 0; k < p.n_packings; ++k) {
        CaseSpec probe{"", s.name, d.name, 0.0, 0, k, 0.0, p.n_packings > 1, false};
        const std::string id = probe.sample_id();
        if (samples_needed.count(id) && !fs::is_regular_file(o.out / "samples" / (id + ".sample")))
          prep.push_back({&s, &d, k, id});
      }
  parallel_for(prep.size(), p.jobs, [&](std::size_t i, std::size_t) {
    const PrepJob& job = prep[i];
    const fs::path file = o.out / "samples" / (job.id + ".sample");
    fs::create_directories(file.parent_path());
    const auto ts = Clock::now();
    if (!o.quiet) std::fprintf(stderr, "[sweep] preparing sample %s\n", job.id.c_str());
    backend.prepare_sample(p, *job.state, *job.psd, job.packing, file);  // written atomically
    if (!o.quiet)
      std::fprintf(stderr, "[sweep] sample %s ready in %s\n", job.id.c_str(),
                   format_duration(std::chrono::duration<double>(Clock::now() - ts).count()).c_str());
  });

  Progress progress(p, todo, cases.size(), cases.size() - todo.size(), o.quiet);
  std::vector<CaseRecord> computed(todo.size());
  parallel_for(todo.size(), p.jobs, [&](std::size_t i, std::size_t slot) {
    const CaseSpec& c = todo[i];
    const fs::path dir = case_dir(o.out, c);
    fs::remove_all(dir);  // whatever an interrupted run left: never finished, never read
    fs::create_directories(dir);
    progress.started(slot, c);
    const auto tc = Clock::now();
    CaseOutcome out;
    try {
      out = backend.run_case(p, c, o.out / "samples" / (c.sample_id() + ".sample"), dir / "snapshot.dump",
                             [&](double g) { progress.strain(slot, g); });
    } catch (const std::exception& e) {
      out.status = CaseStatus::failed;
      out.message = std::string("solver error: ") + e.what();
    }
    if (out.wall_seconds <= 0) out.wall_seconds = std::chrono::duration<double>(Clock::now() - tc).count();
    const std::size_t curve_rows_before = out.curve.size();
    // A NaN/Inf anywhere marks the case failed; the rows before it are kept.
    for (std::size_t k = 0; k < out.curve.size(); ++k)
      if (!all_finite(out.curve[k])) {
        if (out.status != CaseStatus::failed) {
          out.status = CaseStatus::failed;
          out.message = "non-finite value in curve row " + std::to_string(k) + " (gamma " + num(out.curve[k].gamma) + ")";
        }
        out.curve.resize(k);
        break;
      }
    // the micro-structure rows of the rows kept (curve, then hold): a curve cut above keeps the
    // fabric rows of its kept rows only
    if (out.curve.size() < curve_rows_before) out.fabric.resize(std::min(out.fabric.size(), out.curve.size()));
    const std::string fabric_text = out.fabric.empty() ? std::string() : assemblies::fabric_csv(out.fabric);
    const std::string curve_text = curve_table(out.curve).to_string();
    const std::string hold_text = out.hold.empty() ? std::string() : curve_table(out.hold).to_string();
    write_file_atomic(dir / "curve.csv", curve_text);
    if (!out.hold.empty()) write_file_atomic(dir / "hold.csv", hold_text);
    if (!fabric_text.empty()) write_file_atomic(dir / "fabric.csv", fabric_text);
    nlohmann::ordered_json j;
    j["case"] = c.id();
    j["model"] = c.model;
    j["state"] = c.state;
    j["psd"] = c.psd;
    j["inertial_number"] = c.inertial_number;
    j["rate_index"] = c.rate_index;
    j["status"] = to_string(out.status);
    j["message"] = out.message;
    j["backend"] = backend.name();
    // the source commit of the binary, when the caller states it (results/seed000/run.sh does)
    if (const char* commit = std::getenv("ROLLBENCH_COMMIT")) j["rollbench_commit"] = commit;
    j["n_particles"] = out.n_particles;
    j["steps"] = out.steps;
    j["wall_seconds"] = out.wall_seconds;
    if (out.fast_path >= 0) j["fast_path"] = out.fast_path == 1;
    j["dt_s"] = out.dt;
    j["shear_rate_per_s"] = out.shear_rate;
    j["solid_fraction_initial"] = out.solid_fraction_initial;
    j["strain_reached"] = out.curve.empty() ? 0.0 : out.curve.back().gamma;
    j["curve"] = "curve.csv";
    j["hold"] = out.hold.empty() ? "" : "hold.csv";
    if (!fabric_text.empty()) j["fabric"] = "fabric.csv";
    j["packing"] = c.packing;
    j["dt_fraction"] = c.dt_fraction > 0 ? c.dt_fraction : p.dt_fraction;
    j["snapshot"] = fs::exists(dir / "snapshot.dump") ? "snapshot.dump" : "";
    // the checksums: of the curve files, then of result.json itself (io.hpp result_checksum)
    j["curve_checksum"] = checksum_hex(fnv1a64(curve_text));
    if (!out.hold.empty()) j["hold_checksum"] = checksum_hex(fnv1a64(hold_text));
    if (!fabric_text.empty()) j["fabric_checksum"] = checksum_hex(fnv1a64(fabric_text));
    j["checksum"] = result_checksum(nlohmann::json::parse(j.dump()));
    // result.json last: from here on the case is finished
    write_file_atomic(dir / "result.json", j.dump(2) + "\n");
    progress.finished(slot, c, to_string(out.status), out.wall_seconds);
    computed[i] = {c, out.status, out.wall_seconds, out.steps, out.n_particles};
  });
  progress.finish();

  SweepSummary sum;
  std::size_t k = 0;
  for (const auto& c : cases) {
    if (k < todo.size() && todo[k].id() == c.id()) {
      sum.cases.push_back(computed[k++]);
      ++sum.computed;
    } else {
      const fs::path f = case_dir(o.out, c) / "result.json";
      const auto j = read_result_json(f);
      sum.cases.push_back({c, parse_word<CaseStatus>(j.at("status").get<std::string>(), f.string()), j.at("wall_seconds").get<double>(),
                           j.at("steps").get<long long>(), j.at("n_particles").get<int>()});
      ++sum.reused;
    }
    if (sum.cases.back().status == CaseStatus::failed) ++sum.failed;
  }
  sum.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!o.quiet)
    std::fprintf(stderr, "[sweep] done: %d computed, %d reused, %d failed, %s\n", sum.computed, sum.reused, sum.failed,
                 format_duration(sum.wall_seconds).c_str());
  return sum;
}

}  // namespace rollbench::sweep
