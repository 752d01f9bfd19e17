// rollbench benchmarks — one assembly step of the solver (assemblies/), dense sheared 2D and 3D
// assemblies at N ≈ 10³ … 10⁶, 1 and 2 threads: particle-steps per second and ns
// per contact, the time per step reported as the benchmark time (the bench report fits the
// scaling exponent of cost against N from these rows).
//
// Samples: one dense frictionless packing of 1000 particles per dimension, prepared by the
// solver's own preparation (docs/solver.md §2) at its default pressure, then tiled periodically
// (2×2×2, 5×5×4, 10×10×10 in 3D; 3×3, 10×10, 32×31 in 2D). Tiling a periodic packing reproduces its
// contacts exactly across the seams, so every size has the same local structure and the cost
// differences are the solver's, not the packing's. Shear: Lees–Edwards at inertial number
// 1e-3, constant volume, rolling Model 5 (the law labelled M5) with the registry's defaults.
// The run length gives every size at least ~5e6 particle-steps (N = 10⁶: 20 steps), so
// neighbour rebuilds are included at the solver's own rate (steps_per_rebuild says how often).
//
// Counters: particle_steps_per_s, ns_per_contact, contacts_per_particle, pairs_per_particle,
// steps_per_rebuild, solver_bytes_per_particle (the solver's arrays at the run's end: Timing::
// solver_bytes / N), bytes_per_contact_est (streamed bytes per contact-step, the model in
// benchmarks/README.md: pair list + history read/write + the neighbour's particle data once per
// contact). Benchmarks never assert.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"

namespace rollbench::bench {
namespace {

namespace asmb = rollbench::assemblies;

asmb::ModelSpec bench_model() {
  asmb::ModelSpec m;
  m.rolling = RollingLaws::name_with_label("M5");
  return m;
}

const asmb::Sample& base_sample(int dim) {
  static std::map<int, std::unique_ptr<asmb::Sample>> cache;
  auto& s = cache[dim];
  if (!s) {
    asmb::PrepConfig p;
    p.dim = dim;
    p.n = 1000;
    p.model = bench_model();
    p.seed = 7;
    // 2D stresses are per unit depth (N/m): the 3D default of 1e4 would press disks of k_n = 1e5 N/m
    // to overlaps of ~20 % of R; 100 N/m gives ~0.2 %, like 1e4 Pa in 3D
    if (dim == 2) p.pressure = 100.0;
    s = std::make_unique<asmb::Sample>(asmb::prepare_sample(p));
  }
  return *s;
}

// Periodic copies of s, nx × ny × nz (nz = 1 in 2D).
asmb::Sample tile(const asmb::Sample& s, int nx, int ny, int nz) {
  asmb::Sample t = s;
  const Vec3 L = s.hi - s.lo;
  t.id.clear(); t.x.clear(); t.v.clear(); t.w.clear(); t.radius.clear(); t.density.clear();
  std::int64_t next = 1;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c)
        for (std::size_t p = 0; p < s.size(); ++p) {
          t.id.push_back(next++);
          t.x.push_back(s.x[p] + Vec3{a * L.x, b * L.y, c * L.z});
          t.v.push_back(s.v[p]);
          t.w.push_back(s.w[p]);
          t.radius.push_back(s.radius[p]);
          t.density.push_back(s.density[p]);
        }
  t.hi = s.lo + Vec3{nx * L.x, ny * L.y, nz * L.z};
  return t;
}

void assembly_step(benchmark::State& st, int dim, int nx, int ny, int nz, int threads) try {
  const asmb::Sample sample = tile(base_sample(dim), nx, ny, nz);
  const double n = static_cast<double>(sample.size());
  asmb::CaseConfig cfg;
  cfg.boundary = asmb::Boundary::lees_edwards;
  cfg.control = asmb::Control::constant_volume;
  // γ̇ from I = γ̇ d̄ sqrt(ρ/P) = 1e-3 (2D: P per unit depth, as the solver reports it)
  cfg.shear_rate = 1e-3 / (sample.mean_diameter() * std::sqrt(sample.density[0] / sample.pressure));
  cfg.model = bench_model();
  cfg.threads = threads;
  // run length: enough particle-steps for a stable figure, at least 20 steps
  const double steps = std::max(20.0, std::round(5e6 / n));
  const asmb::TimeStepInfo ts = asmb::time_step_info(sample, cfg.model.make(), sample.pressure, cfg.dt_factor);
  const double gdot = cfg.shear_rate;
  cfg.strain_end = steps * gdot * ts.dt_default;
  cfg.output_interval = cfg.strain_end;
  asmb::CaseResult r;
  for (auto _ : st) {
    r = asmb::run_case(sample, cfg);
    st.SetIterationTime(r.timing.wall_seconds / std::max<std::int64_t>(1, r.timing.steps));
  }
  const auto& t = r.timing;
  st.counters["N"] = n;
  st.counters["steps"] = static_cast<double>(t.steps);
  st.counters["particle_steps_per_s"] = t.particle_steps_per_s;
  st.counters["ns_per_contact"] = t.ns_per_contact;
  st.counters["solver_bytes_per_particle"] = t.solver_bytes / n;
  st.counters["contacts_per_particle"] = t.contacts_per_particle;
  st.counters["pairs_per_particle"] = t.pairs_per_particle;
  st.counters["steps_per_rebuild"] = t.rebuilds > 0 ? static_cast<double>(t.steps) / t.rebuilds : static_cast<double>(t.steps);
  st.counters["status_ok"] = r.status == asmb::CaseStatus::ok ? 1.0 : 0.0;
  // Streamed bytes per contact-step (README model): per pair-list entry 8 B (two int32) and the
  // history State read and written; per contact the neighbour's x, v, ω (72 B) and R, 1/m, 1/I
  // (24 B). Threads add no per-pair traffic (owner computes; the cross pairs evaluated twice are
  // a few per cent of the pairs, not counted).
  // Pair entries per contact = pairs_per_particle / contacts_per_particle (the skin's extra pairs).
  const double state = static_cast<double>(sizeof(typename ContactModel<LinearSpringDashpot, TangentialSpringDashpotSlider,
                                                                         LudingSpring, NoTwisting>::State));
  const double pairs_per_contact = t.contacts_per_particle > 0 ? t.pairs_per_particle / t.contacts_per_particle : 1.0;
  st.counters["bytes_per_contact_est"] =
      pairs_per_contact * (8.0 + 2.0 * state) + 96.0;
} catch (const std::exception& ex) {
  // a benchmark never asserts; an input the solver refuses is reported, the others still run
  st.SkipWithError(ex.what());
}

struct Size {
  int dim, nx, ny, nz;
};

const bool registered = [] {
  const Size sizes[] = {{3, 1, 1, 1}, {3, 2, 2, 2}, {3, 5, 5, 4}, {3, 10, 10, 10}, {2, 1, 1, 1}, {2, 3, 3, 1}, {2, 10, 10, 1}, {2, 32, 31, 1}};
  for (int threads : {1, 2}) {
    for (const Size& s : sizes) {
      const long n = 1000L * s.nx * s.ny * s.nz;
      const std::string name = "assembly/" + std::to_string(s.dim) + "d_lees_edwards/N:" + std::to_string(n) +
                               "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(),
                                   [s, threads](benchmark::State& st) { assembly_step(st, s.dim, s.nx, s.ny, s.nz, threads); })
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace
}  // namespace rollbench::bench
