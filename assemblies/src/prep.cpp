// rollbench — sample preparation (docs/solver.md §2): random non-overlapping insertion at low
// density, then isotropic compression with the preparation friction until static at the target
// pressure (or volume fraction).
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <random>

#include "driver.hpp"
#include "step_loop.hpp"
#include "rollbench/util/particle.hpp"

namespace rollbench::assemblies {

namespace {

// Peak RSS slope of `rollbench run` (preparation, then a short shear; dense packings, 1 thread),
// measured between n = 2000 and 8000 (3D) and 4000 and 16000 (2D): 1.24 kB and 0.94 kB per
// particle; the estimate adds 20 % and rounds up.
constexpr double kPrepBytesPerParticle3D = 1500;
constexpr double kPrepBytesPerParticle2D = 1200;

// Uniform in [0, 1) from the top 53 bits of mt19937_64 (whose output sequence the standard fixes),
// so that a seed gives the same sample with any standard library.
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

Sample insert_particles(const PrepConfig& cfg) {
  const int dim = cfg.dim;
  const int G = dim - 1;
  std::mt19937_64 rng(cfg.seed);
  Sample s;
  s.dim = dim;
  s.boundary = cfg.boundary;
  s.seed = cfg.seed;
  s.prep_friction = cfg.prep_friction;
  const std::size_t N = static_cast<std::size_t>(cfg.n);
  std::vector<double> r(N);
  for (auto& q : r) q = cfg.r_min + (cfg.r_max - cfg.r_min) * uniform01(rng);
  double vs = 0;
  for (double q : r) vs += particle_volume(dim, q);
  const double phi = cfg.insertion_volume_fraction > 0 ? cfg.insertion_volume_fraction : (dim == 3 ? 0.25 : 0.40);
  const double vbox = vs / phi;
  double prod = 1;
  for (int a = 0; a < dim; ++a) prod *= cfg.aspect[a];
  const double c = std::pow(vbox / prod, 1.0 / dim);
  double L[3] = {cfg.aspect[0] * c, cfg.aspect[1] * c, dim == 3 ? cfg.aspect[2] * c : 0.0};
  s.lo = {0, 0, 0};
  s.hi = {L[0], L[1], L[2]};
  // largest first, into a hash grid of edge 2 R_max
  std::vector<std::size_t> order(N);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] > r[b]; });
  const double cell = 2 * cfg.r_max;
  int nc[3] = {1, 1, 1};
  for (int a = 0; a < dim; ++a) nc[a] = std::max(1, static_cast<int>(L[a] / cell));
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2]);
  auto cidx = [&](const Vec3& q, int a) {
    const double v = a == 0 ? q.x : (a == 1 ? q.y : q.z);
    return std::clamp(static_cast<int>(v / L[a] * nc[a]), 0, nc[a] - 1);
  };
  s.x.resize(N);
  std::vector<bool> placed(N, false);
  for (std::size_t k = 0; k < N; ++k) {
    const std::size_t p = order[k];
    bool ok = false;
    for (int attempt = 0; attempt < 20000 && !ok; ++attempt) {
      Vec3 q{uniform01(rng) * L[0], uniform01(rng) * L[1], dim == 3 ? uniform01(rng) * L[2] : 0.0};
      if (cfg.boundary != Boundary::lees_edwards) {  // inside the walls
        for (int a : {G, 0}) {
          if (a == 0 && cfg.boundary != Boundary::box) continue;
          const double la = L[a] - 2 * r[p];
          if (la <= 0)
            throw InputError("prep config: the box edge " + format_number(L[a]) + " m along axis " + std::to_string(a) +
                             " is narrower than a particle's diameter " + format_number(2 * r[p]) +
                             " m; raise 'n' or that axis's 'aspect'");
          detail::comp(q, a) = r[p] + uniform01(rng) * la;
        }
      }
      ok = true;
      const int c0 = cidx(q, 0), c1 = cidx(q, 1), c2 = dim == 3 ? cidx(q, 2) : 0;
      for (int d0 = -1; d0 <= 1 && ok; ++d0)
        for (int d1 = -1; d1 <= 1 && ok; ++d1)
          for (int d2 = (dim == 3 ? -1 : 0); d2 <= (dim == 3 ? 1 : 0) && ok; ++d2) {
            if ((nc[0] < 3 && d0) || (nc[1] < 3 && d1) || (nc[2] < 3 && d2)) continue;
            const int a0 = (c0 + d0 + nc[0]) % nc[0], a1 = (c1 + d1 + nc[1]) % nc[1], a2 = (c2 + d2 + nc[2]) % nc[2];
            for (std::size_t o : grid[(static_cast<std::size_t>(a2) * nc[1] + a1) * nc[0] + a0]) {
              Vec3 d = q - s.x[o];
              for (int a = 0; a < dim; ++a) {
                if (cfg.boundary != Boundary::lees_edwards && a == G) continue;
                if (cfg.boundary == Boundary::box && a == 0) continue;
                detail::comp(d, a) -= L[a] * std::nearbyint(detail::comp(d, a) / L[a]);
              }
              if (norm2(d) < (r[p] + r[o]) * (r[p] + r[o])) { ok = false; break; }
            }
          }
      if (ok) {
        s.x[p] = q;
        grid[(static_cast<std::size_t>(c2) * nc[1] + c1) * nc[0] + c0].push_back(p);
      }
    }
    if (!ok)
      throw InputError("prep config: could not insert particle " + std::to_string(k + 1) + " of " + std::to_string(N) +
                       " without overlap at 'insertion_volume_fraction' = " + format_number(phi) +
                       "; lower it or enlarge the box");
  }
  s.radius = r;
  s.density.assign(N, cfg.density);
  s.id.resize(N);
  std::iota(s.id.begin(), s.id.end(), 1);
  s.v.assign(N, {});
  s.w.assign(N, {});
  return s;
}

// wall_model: the walls' contacts (box: frictionless, the biaxial test's walls; otherwise the pair model)
template <int DIM, class Model>
Sample compress(const Model& model, const Model& wall_model, Sample s, const PrepConfig& cfg,
                const std::function<void(const PrepProgress&)>& progress) {
  using namespace detail;
  const TimeStepInfo ts = time_step_for(model, DIM, cfg.r_min, 0.5 * (cfg.r_min + cfg.r_max), cfg.density, cfg.density,
                                        cfg.pressure, cfg.dt_factor);
  const double d_mean = s.mean_diameter();
  Engine<DIM, Model> e;
  e.model = model;
  e.setup = {DIM, cfg.boundary, ts.dt_default, 0.1 * d_mean, cfg.threads};
  e.load(s);
  for (auto& wm : e.wall_model) wm = wall_model;
  double m_mean = 0;
  for (double q : e.m) m_mean += q;
  m_mean /= static_cast<double>(e.n());
  Servo servo;
  servo.modulus = ts.k_n / std::pow(d_mean, DIM - 2);
  servo.tau = 10.0 * std::sqrt(m_mean / ts.k_n);  // affine: every contact responds at once
  servo.target = cfg.pressure;
  // cap: I = ε̇ d̄ sqrt(ρ/P0)
  const double rate_max = cfg.compression_inertial_number * std::sqrt(cfg.pressure / cfg.density) / d_mean;
  const double v_solid = s.solid_volume();
  const double ke_static = cfg.static_kinetic_ratio * static_cast<double>(e.n()) * cfg.pressure * std::pow(d_mean, DIM);
  constexpr int every = 10;
  const double dt = e.setup.dt;
  e.start();
  const auto t0 = std::chrono::steady_clock::now();
  double P = 0;
  // The compression's control policy (step_loop.hpp): every `every` steps, the stress and kinetic
  // energy; stop when static at the target, else stretch every axis by the servo's rate.
  const auto after_step = [&](std::int64_t step, bool measured) {
    if (!measured) return true;
    double sig[9];
    stress_tensor(e, sig);
    P = 0;
    for (int a = 0; a < DIM; ++a) P += sig[a] / DIM;
    const double phi = v_solid / e.volume();
    double ke_t, ke_r;
    e.kinetic(ke_t, ke_r);
    const bool is_static = ke_t + ke_r < ke_static;
    const bool phi_mode = cfg.target_volume_fraction > 0;
    if (progress && step % (every * 500) == 0) {
      PrepProgress pg;
      pg.step = step;
      pg.pressure = P;
      pg.volume_fraction = phi;
      pg.kinetic_ratio = (ke_t + ke_r) / (static_cast<double>(e.n()) * cfg.pressure * std::pow(d_mean, DIM));
      pg.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress(pg);
    }
    if (phi_mode) {
      if (phi >= cfg.target_volume_fraction) return !is_static;  // hold the volume until static
    } else if (std::abs(P / cfg.pressure - 1.0) < cfg.pressure_tolerance && is_static) {
      return false;
    }
    for (int a = 0; a < DIM; ++a) {
      double rate = phi_mode ? -rate_max : std::clamp(servo.rate(sig[a]), -rate_max, rate_max);
      if (phi_mode) rate = std::max(rate, std::log(phi / cfg.target_volume_fraction) / (DIM * every * dt));
      e.stretch_axis(a, std::exp(rate * every * dt));
    }
    if (step + every > cfg.max_steps)
      throw std::runtime_error("sample preparation did not reach a static state at the target within 'max_steps' = " +
                               std::to_string(cfg.max_steps) + " (P = " + format_number(P) + " Pa, φ = " +
                               format_number(phi) + ", E_kin/E_static = " + format_number((ke_t + ke_r) / ke_static) + ")");
    return true;
  };
  const LoopResult loop = step_loop(e, cfg.max_steps, control_policy([&](std::int64_t step) { return step % every == 0; }, after_step));
  if (loop.end == LoopEnd::nonfinite) throw std::runtime_error("sample preparation failed: " + loop.message);
  e.wrap_positions();
  Sample out = s;
  out.lo = {e.lo[0], e.lo[1], DIM == 3 ? e.lo[2] : 0.0};
  out.hi = {e.lo[0] + e.L[0], e.lo[1] + e.L[1], DIM == 3 ? e.lo[2] + e.L[2] : 0.0};
  // back to id order
  std::vector<std::size_t> at(e.n());
  for (std::size_t p = 0; p < e.n(); ++p) at[static_cast<std::size_t>(e.id[p] - 1)] = p;
  for (std::size_t k = 0; k < e.n(); ++k) {
    const std::size_t p = at[k];
    out.id[k] = e.id[p];
    out.x[k] = e.x[p];
    out.v[k] = e.v_full(p);
    out.w[k] = e.w_full(p);
    out.radius[k] = e.R[p];
    out.density[k] = e.rho[p];
  }
  out.pressure = P;
  out.volume_fraction = v_solid / e.volume();
  return out;
}

}  // namespace

namespace {
// The memory a run on n particles needs, refused up front when this machine cannot hold it
// (physical memory, or RLIMIT_AS if lower), at the bytes per particle above.
void check_memory(const PrepConfig& cfg) {
  const double per_particle = cfg.dim == 3 ? kPrepBytesPerParticle3D : kPrepBytesPerParticle2D;
  const double need = per_particle * static_cast<double>(cfg.n);
  double have = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) have = std::min(have, static_cast<double>(lim.rlim_cur));
  if (have > 0 && need > 0.8 * have)
    throw InputError("prepare: 'n' = " + format_number(static_cast<double>(cfg.n)) + " particles need about " +
                     format_number(std::ceil(need / 1e9 * 10) / 10) + " GB of memory (" + format_number(per_particle) +
                     " bytes per particle in " + std::to_string(cfg.dim) + "D), more than 80 % of the " +
                     format_number(std::floor(have / 1e9 * 10) / 10) + " GB this machine allows; allowed n up to " +
                     format_number(std::floor(0.8 * have / per_particle)));
}
}  // namespace

Sample prepare_sample(const PrepConfig& cfg, const std::function<void(const PrepProgress&)>& progress) {
  cfg.validate();
  check_memory(cfg);
  ModelSpec spec = cfg.model;
  spec.tangential_params["mu_s"] = cfg.prep_friction;
  spec.tangential_params["mu_d"] = cfg.prep_friction;
  const ModelChoice mc = spec.make();
  Sample s = insert_particles(cfg);
  // only the normal law varies: the preparation model is normal + Coulomb slider, no rolling or twisting
  const auto& tang = std::get<TangentialSpringDashpotSlider>(mc.tangential);
  // the biaxial box's walls are frictionless (seed 001); the shear cell's walls have the preparation friction
  ModelSpec wall_spec = spec;
  if (cfg.boundary == Boundary::box) wall_spec.tangential_params["mu_s"] = wall_spec.tangential_params["mu_d"] = 0.0;
  const ModelChoice wall_mc = wall_spec.make();
  const auto& wall_tang = std::get<TangentialSpringDashpotSlider>(wall_mc.tangential);
  return std::visit(
      [&](const auto& normal) {
        using N = std::decay_t<decltype(normal)>;
        using M = ContactModel<N, TangentialSpringDashpotSlider, NoRolling, NoTwisting>;
        const M m{normal, tang, NoRolling{}, NoTwisting{}};
        const M mw{normal, wall_tang, NoRolling{}, NoTwisting{}};
        return cfg.dim == 2 ? compress<2>(m, mw, s, cfg, progress) : compress<3>(m, mw, s, cfg, progress);
      },
      mc.normal);
}

}  // namespace rollbench::assemblies
