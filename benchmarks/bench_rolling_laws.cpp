// rollbench benchmarks — the cost of each rolling law the shear-rate comparison runs, in the
// solver, per particle-step (issue 9: every compared law within 1.3× of Model 5's cost).
//
// Case: 2D Lees–Edwards simple shear under the stress servo, as the sweep runs it
// (assemblies/sweep, preset `quick`: the narrow size distribution 0.3–0.4 mm, ρ = 2650 kg/m³,
// P = 1e5 N/m, k_n = κ P with κ = 1e3, k_t = 2/7 k_n, μ = 0.5, μ_r = 0.1, Δt = t_c/50, I = 4e-2;
// the rolling parameters from the sweep's own `rolling_params`). One sample of 256 disks is
// prepared by the solver's preparation; the ~2000-disk case is its 3 × 3 periodic tiling (2304
// disks: the same local structure, so size is the only difference). Every law runs the same
// number of steps from the same sample (10,000 steps, shear strain ≈ 0.6).
//
// Normal laws: every normal law of the solver's fast path (registry.hpp FastNormalLaws), set up
// as the sweep sets up its preset's normal law (sweep::model_spec: k_n = κ P, e = 0.5, the
// preset's plastic ratio and depth).
//
// Rolling laws: the sweep's comparison models, named by seed 000's label where the law has one
// (M1..M5), Model 3 with its use_elastic_force = 1 ("M3_elastic"), and the free reference.
//
// Time reported: the step loop's wall time per step (manual time); counters
// ns_per_particle_step (wall), cpu_ns_per_particle_step (the process's CPU time: robust to a
// loaded machine), ns_per_contact, contacts_per_particle and fast_path (1: the model ran on the
// dedicated vectorised contact loop). The bench report (`rollbench bench`) prints the ratio
// of each law to M5 with the same normal law and size, per repetition (run with
// --benchmark_repetitions=R --benchmark_enable_random_interleaving=true so that the laws are
// interleaved in time on a loaded machine) and their median. Benchmarks never assert.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/sweep/plan.hpp"
#include "rollbench/sweep/solver_backend.hpp"

namespace rollbench::bench {
namespace {

namespace asmb = rollbench::assemblies;

constexpr double kInertialNumber = 4e-2;
constexpr int kSteps = 10000;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const sweep::Preset& preset() {
  static const sweep::Preset p = sweep::make_preset("quick");
  return p;
}
const sweep::SizeDistribution& psd() { return sweep::psd_of(preset(), "narrow"); }

// The sweep's contact model (sweep::model_spec) with the normal law `normal`.
asmb::ModelSpec model_spec(const std::string& normal, const std::string& rolling_entry, double mean_radius, double mu) {
  sweep::Preset p = preset();
  p.normal_law = normal;
  return sweep::model_spec(p, rolling_entry, mean_radius, mu);
}

// The sweep's sample preparation (its solver backend: frictionless, rolling none), 256 disks.
const asmb::Sample& base_sample() {
  static std::unique_ptr<asmb::Sample> s;
  if (!s) {
    const sweep::Preset& p = preset();
    asmb::PrepConfig c;
    c.dim = 2;
    c.n = p.n_particles;
    c.r_min = psd().r_min;
    c.r_max = psd().r_max;
    c.density = p.density;
    c.boundary = asmb::Boundary::lees_edwards;
    c.pressure = p.pressure;
    c.model = model_spec(NormalLaws::default_name(), RollingLaws::free_law(), 0.5 * psd().mean_diameter(), 0.0);
    c.dt_factor = p.dt_fraction;
    c.seed = p.seed;
    s = std::make_unique<asmb::Sample>(asmb::prepare_sample(c));
  }
  return *s;
}

// Periodic copies of s, nx × ny (2D).
asmb::Sample tile(const asmb::Sample& s, int nx, int ny) {
  asmb::Sample t = s;
  const Vec3 L = s.hi - s.lo;
  t.id.clear(); t.x.clear(); t.v.clear(); t.w.clear(); t.radius.clear(); t.density.clear();
  std::int64_t next = 1;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (std::size_t q = 0; q < s.size(); ++q) {
        t.id.push_back(next++);
        t.x.push_back(s.x[q] + Vec3{a * L.x, b * L.y, 0.0});
        t.v.push_back(s.v[q]);
        t.w.push_back(s.w[q]);
        t.radius.push_back(s.radius[q]);
        t.density.push_back(s.density[q]);
      }
  t.hi = s.lo + Vec3{nx * L.x, ny * L.y, L.z};
  return t;
}

const asmb::Sample& sample(int tiles) {
  static std::map<int, std::unique_ptr<asmb::Sample>> cache;
  auto& s = cache[tiles];
  if (!s) s = std::make_unique<asmb::Sample>(tile(base_sample(), tiles, tiles));
  return *s;
}

// `order`: the model's place in benched_models(), the report's row order (counter model_order).
void rolling_law_step(benchmark::State& st, int tiles, const std::string& normal, const std::string& rolling,
                      std::size_t order) try {
  const asmb::Sample& smp = sample(tiles);
  const sweep::Preset& p = preset();
  asmb::CaseConfig cfg;
  cfg.boundary = asmb::Boundary::lees_edwards;
  cfg.control = asmb::Control::stress_servo;
  cfg.inertial_number = kInertialNumber;
  cfg.pressure = p.pressure;
  cfg.model = model_spec(normal, rolling, 0.5 * smp.mean_diameter(), p.mu);
  cfg.dt_factor = p.dt_fraction;
  const asmb::TimeStepInfo ts = asmb::time_step_info(smp, cfg.model.make(), p.pressure, cfg.dt_factor);
  const double gdot = kInertialNumber * std::sqrt(p.pressure / smp.density[0]) / smp.mean_diameter();
  cfg.strain_end = kSteps * gdot * ts.dt_default;
  cfg.output_interval = cfg.strain_end / 10;
  asmb::CaseResult r;
  double cpu_seconds = 0;
  for (auto _ : st) {
    const double c0 = process_cpu_seconds();
    r = asmb::run_case(smp, cfg);
    cpu_seconds = process_cpu_seconds() - c0;
    st.SetIterationTime(r.timing.wall_seconds / std::max<std::int64_t>(1, r.timing.steps));
  }
  const auto& t = r.timing;
  st.counters["N"] = static_cast<double>(smp.size());
  st.counters["steps"] = static_cast<double>(t.steps);
  st.counters["ns_per_particle_step"] = t.particle_steps_per_s > 0 ? 1e9 / t.particle_steps_per_s : NAN;
  // CPU time of the whole case (its set-up included: one neighbour build and force evaluation,
  // below 1 % of the run) per particle-step: on a shared, loaded machine the wall time also
  // counts the time the process waited for a core, its CPU time does not
  st.counters["cpu_ns_per_particle_step"] = 1e9 * cpu_seconds / (static_cast<double>(smp.size()) * static_cast<double>(t.steps));
  st.counters["ns_per_contact"] = t.ns_per_contact;
  st.counters["contacts_per_particle"] = t.contacts_per_particle;
  st.counters["fast_path"] = r.fast_path ? 1.0 : 0.0;
  st.counters["status_ok"] = r.status == asmb::CaseStatus::ok ? 1.0 : 0.0;
  st.counters["model_order"] = static_cast<double>(order);
} catch (const std::exception& ex) {
  st.SkipWithError(ex.what());
}

// The sweep's comparison models (the fast-path rolling laws), Model 3 with the elastic force,
// and the free reference, named by seed 000's label where the law has one.
std::vector<std::pair<std::string, std::string>> benched_models() {
  std::vector<std::pair<std::string, std::string>> out;  // (label, model entry)
  for (const auto& m : sweep::comparison_models()) {
    const std::string label = sweep::seed_label(m);
    out.emplace_back(label.empty() ? m : label, m);
    if (label == "M3") out.emplace_back("M3_elastic", m + "+elastic_force");
  }
  out.emplace_back(RollingLaws::free_law(), RollingLaws::free_law());
  return out;
}

const bool registered = [] {
  for (int tiles : {1, 3}) {
    for (const std::string& normal : law_names(FastNormalLaws{})) {
      const auto models = benched_models();
      for (std::size_t k = 0; k < models.size(); ++k) {
        const auto& [label, r] = models[k];
        const std::string name = "rolling_laws/2d_lees_edwards/N:" + std::to_string(256 * tiles * tiles) + "/normal:" +
                                 normal + "/rolling:" + label;
        const std::string nm = normal, rl = r;
        benchmark::RegisterBenchmark(name.c_str(),
                                     [tiles, nm, rl, k](benchmark::State& st) { rolling_law_step(st, tiles, nm, rl, k); })
            ->UseManualTime()
            ->Iterations(1)
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }
  return true;
}();

}  // namespace
}  // namespace rollbench::bench
