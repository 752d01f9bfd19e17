// rollbench — the biaxial test's step loop (biaxial.hpp), compiled per model in biaxial_fast.cpp
// and biaxial_other.cpp. The engine is the sheared case's (engine.hpp) with the box boundary:
// walls 0, 1 the bottom and top platens (axis y), 2, 3 the low and high lateral walls (axis x).
#pragma once

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <numeric>

#include "any_law.hpp"
#include "rollbench/assemblies/biaxial.hpp"
#include "run_impl.hpp"

namespace rollbench::assemblies::detail {

template <class X>
struct IsAnyLaw : std::false_type {};
template <class V>
struct IsAnyLaw<AnyLaw<V>> : std::true_type {};

// The law of type X (the run's dispatched type: a law itself or AnyLaw) from the variant v
// holding the same law with other parameters (BiaxialConfig::check: same law names).
template <class X, class Variant>
X law_like(const Variant& v) {
  if constexpr (IsAnyLaw<X>::value) return X{v};
  else return std::get<X>(v);
}
template <class M>
M model_like(const ModelChoice& c) {
  return M{law_like<typename M::Normal>(c.normal), law_like<typename M::Tangential>(c.tangential),
           law_like<typename M::Rolling>(c.rolling), law_like<typename M::Twisting>(c.twisting)};
}

// Boundary stresses from the walls' forces (Accum::wall_force: the particles' force on each wall).
struct WallStresses {
  double sigma1 = 0, sigma3 = 0;
};
template <class Model>
WallStresses wall_stresses(const Engine<2, Model>& e) {
  const auto& f = e.last.wall_force;
  WallStresses s;
  s.sigma1 = 0.5 * (-f[0][1] + f[1][1]) / e.L[0];  // bottom pushed down (−y), top up
  s.sigma3 = 0.5 * (-f[2][0] + f[3][0]) / e.L[1];  // left pushed to −x, right to +x
  return s;
}

template <class Model>
BiaxialRow biaxial_row(const Engine<2, Model>& e, double H0, double W0, double rate, double d_mean, double rho_mean,
                       double v_solid, double target, double E0) {
  BiaxialRow r;
  r.step = e.step_count;
  r.time = e.time;
  r.eps1 = (H0 - e.L[1]) / H0;
  r.eps3 = (W0 - e.L[0]) / W0;
  r.eps_v = r.eps1 + r.eps3;
  const WallStresses ws = wall_stresses(e);
  r.sigma1 = ws.sigma1;
  r.sigma3 = ws.sigma3;
  r.sigma3_target = target;
  r.deviator = ws.sigma1 - ws.sigma3;
  r.stress_ratio = ws.sigma1 + ws.sigma3 != 0 ? r.deviator / (ws.sigma1 + ws.sigma3) : 0.0;
  double sig[9];
  stress_tensor(e, sig);
  r.sigma_xx = sig[0];
  r.sigma_yy = sig[1];
  r.solid_fraction = v_solid / e.volume();
  const ContactCounts cc = contact_counts(e);
  r.coordination = cc.coordination;
  r.sliding_fraction = cc.sliding_fraction;
  r.rolling_mobilised_fraction = cc.rolling_mobilised_fraction;
  double spin = 0;
  for (std::size_t p = 0; p < e.n(); ++p) spin += std::abs(e.w_full(p).z);
  r.mean_abs_spin = spin / static_cast<double>(e.n());
  const double p = 0.5 * (ws.sigma1 + ws.sigma3);
  r.inertial_number = p > 0 ? rate * d_mean * std::sqrt(rho_mean / p) : 0.0;
  double ke_t, ke_r;
  e.kinetic(ke_t, ke_r);
  r.kinetic_energy = ke_t + ke_r;
  r.stored = e.last.stored[0] + e.last.stored[1] + e.last.stored[2] + e.last.stored[3];
  r.dissipated = e.diss_total[0] + e.diss_total[1] + e.diss_total[2] + e.diss_total[3];
  r.external_work = e.ext_work;
  const double E = r.kinetic_energy + r.stored;
  r.ledger_residual = ledger_residual(E, r.dissipated, E0, r.external_work);
  return r;
}

template <class Model>
BiaxialResult biaxial_impl(const Model& model, const Model& wall_model, const Sample& s, const BiaxialConfig& cfg,
                           const CaseObserver& obs, const TimeStepInfo& ts, double dt, double rate, double S3) {
  BiaxialResult res;
  res.dt = dt;
  res.t_c = ts.t_c;
  res.axial_strain_rate = rate;
  res.fast_path = is_fast_model<Model>;
  const double d_mean = s.mean_diameter();
  res.mean_diameter = d_mean;
  res.k_n = ts.k_n;
  double rho_mean = 0;
  for (double r : s.density) rho_mean += r;
  rho_mean /= static_cast<double>(s.size());
  const double v_solid = s.solid_volume();

  Engine<2, Model> e;
  e.model = model;
  e.setup = {2, Boundary::box, dt, cfg.skin * d_mean, cfg.threads};
  e.load(s);
  for (auto& wm : e.wall_model) wm = wall_model;
  // the lateral servo: Ẇ/W = [e + (1/T_i)∫e dt]/(M τ_s), e = σ_3 − σ_3,target (driver.hpp Servo);
  // a wall's push needs t_wave = (W/d̄) t_k to cross the sample, as the shear cell's top wall
  Servo servo;
  {
    double m_mean = 0;
    for (std::size_t p = 0; p < e.n(); ++p) m_mean += e.m[p];
    m_mean /= static_cast<double>(e.n());
    servo.modulus = ts.k_n;  // 2D: k_n / d̄^0
    const double t_k = std::sqrt(m_mean / ts.k_n);
    servo.tau = cfg.servo_time > 0 ? cfg.servo_time : std::max(10.0, e.L[0] / d_mean) * t_k;
    servo.t_int = cfg.servo_integral * servo.tau;
    servo.target = S3;
  }
  constexpr int servo_every = 10;
  e.start();
  // Isotropic consolidation with the test's walls and laws (seed 001: "first loaded
  // isotropically"): all four walls servo-controlled to σ_3 (proportional, the rate capped at
  // the test's own), until both boundary stresses are within consolidation_tolerance of σ_3 and
  // E_kin < static_kinetic_ratio · N σ_3 d̄². The sample's packing was compressed against walls
  // of the preparation's stiffness; the test's walls (K_w) take it from here.
  {
    Servo cons = servo;
    cons.t_int = 0;
    const double ke_static = cfg.static_kinetic_ratio * static_cast<double>(e.n()) * S3 * d_mean * d_mean;
    // the consolidation's control policy (step_loop.hpp): every servo_every steps, stop when
    // consolidated, else set the four walls' velocities
    const auto after_step = [&](std::int64_t, bool measured) {
      if (!measured) return true;
      const WallStresses ws = wall_stresses(e);
      double ke_t, ke_r;
      e.kinetic(ke_t, ke_r);
      if (std::abs(ws.sigma1 / S3 - 1) < cfg.consolidation_tolerance && std::abs(ws.sigma3 / S3 - 1) < cfg.consolidation_tolerance &&
          ke_t + ke_r < ke_static)
        return false;
      const double r3 = std::clamp(cons.rate(ws.sigma3), -rate, rate), r1 = std::clamp(cons.rate(ws.sigma1), -rate, rate);
      e.wall_vel[2].x = -0.5 * r3 * e.L[0];
      e.wall_vel[3].x = 0.5 * r3 * e.L[0];
      e.wall_vel[0].y = -0.5 * r1 * e.L[1];
      e.wall_vel[1].y = 0.5 * r1 * e.L[1];
      return true;
    };
    const LoopResult loop = step_loop(e, cfg.consolidation_max_steps,
                                      control_policy([&](std::int64_t next) { return next % servo_every == 0; }, after_step));
    if (loop.end == LoopEnd::nonfinite) throw std::runtime_error("biaxial consolidation failed: " + loop.message);
    if (loop.end == LoopEnd::reached) {
      const WallStresses ws = wall_stresses(e);
      double ke_t, ke_r;
      e.kinetic(ke_t, ke_r);
      throw std::runtime_error("biaxial: the isotropic consolidation did not reach sigma3 = " + format_number(S3) +
                               " N/m within 'consolidation_max_steps' = " + std::to_string(cfg.consolidation_max_steps) +
                               " (sigma1 = " + format_number(ws.sigma1) + ", sigma3 = " + format_number(ws.sigma3) +
                               " N/m, E_kin / E_static = " + format_number((ke_t + ke_r) / ke_static) + ")");
    }
    res.consolidation_steps = e.step_count;
    for (auto& wv : e.wall_vel) wv = Vec3{};
    e.reset_clock();
  }
  const double H0 = e.L[1], W0 = e.L[0];
  res.height0 = H0;
  res.width0 = W0;
  res.consolidated_solid_fraction = v_solid / e.volume();
  // the platens: constant velocity ½ ε̇_1 H_0 each, toward each other
  e.wall_vel[0].y = 0.5 * rate * H0;
  e.wall_vel[1].y = -0.5 * rate * H0;
  constexpr double kMaxSteps = 1e12;
  const double n_steps = cfg.strain_end / (rate * dt);
  if (!(n_steps <= kMaxSteps))
    throw InputError("biaxial: 'strain_end' = " + format_number(cfg.strain_end) + " at axial strain rate " +
                     format_number(rate) + " 1/s with dt = " + format_number(dt) + " s needs " + format_number(n_steps) +
                     " time steps; allowed at most " + format_number(kMaxSteps));
  const auto interval_steps = [&](double strain) {
    return std::max<std::int64_t>(1, std::llround(std::min(strain / (rate * dt), 4 * kMaxSteps)));
  };
  const std::int64_t total_steps = std::max<std::int64_t>(1, std::llround(n_steps));
  const std::int64_t out_steps = interval_steps(cfg.output_interval);
  const std::int64_t snap_steps = cfg.snapshot_interval > 0 ? interval_steps(cfg.snapshot_interval) : 0;
  const std::int64_t frame_steps = interval_steps(cfg.frame_interval);
  // positions in ascending id order, for the displacement field
  std::vector<std::size_t> slot_of_id(e.n());
  const auto sort_by_id = [&] {
    std::iota(slot_of_id.begin(), slot_of_id.end(), std::size_t{0});
    std::sort(slot_of_id.begin(), slot_of_id.end(), [&](std::size_t a, std::size_t b) { return e.id[a] < e.id[b]; });
  };
  const auto add_frame = [&] {
    sort_by_id();
    PositionFrame f;
    f.eps1 = (H0 - e.L[1]) / H0;
    f.x_lo = e.lo[0], f.x_hi = e.lo[0] + e.L[0], f.y_lo = e.lo[1], f.y_hi = e.lo[1] + e.L[1];
    f.x.resize(e.n());
    f.y.resize(e.n());
    for (std::size_t k = 0; k < e.n(); ++k) f.x[k] = e.x[slot_of_id[k]].x, f.y[k] = e.x[slot_of_id[k]].y;
    res.frames.push_back(std::move(f));
  };
  add_frame();
  res.radius.resize(e.n());
  for (std::size_t k = 0; k < e.n(); ++k) res.radius[k] = e.R[slot_of_id[k]];

  e.reset_ledger();  // as the sheared case: the first evaluation is not work of the run
  double E0 = 0;
  {
    double ke_t, ke_r;
    e.kinetic(ke_t, ke_r);
    E0 = ke_t + ke_r + e.last.stored[0] + e.last.stored[1] + e.last.stored[2] + e.last.stored[3];
  }
  const auto add_row = [&] {
    e.strain = (H0 - e.L[1]) / H0;  // the fabric rows' and snapshots' strain column: ε_1
    res.rows.push_back(biaxial_row(e, H0, W0, rate, d_mean, rho_mean, v_solid, S3, E0));
    if (cfg.fabric_curves) res.fabric.push_back(fabric_curve_row(e));
    if (obs.row) {
      // the observer's row type is the sheared case's: the shared columns only
      CurveRow c;
      c.step = res.rows.back().step;
      c.time = res.rows.back().time;
      c.gamma = res.rows.back().eps1;
      obs.row(c);
    }
  };
  add_row();
  if (snap_steps) {
    std::filesystem::remove(cfg.snapshot_path);
    std::filesystem::remove(contacts_path(cfg.snapshot_path));
    append_snapshot(e, cfg.snapshot_path);
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double contact_sum = 0;
  std::int64_t contact_samples = 0;
  const auto is_out = [&](std::int64_t next) { return next % out_steps == 0 || next == total_steps; };
  const auto is_servo = [&](std::int64_t next) { return next % servo_every == 0; };
  // the compression's control policy (step_loop.hpp): the platens move at constant velocity; the
  // lateral servo, rows, snapshots and position frames
  const auto after_step = [&](std::int64_t next, bool measured) {
    const bool out = is_out(next), servo_step = is_servo(next);
    if (!(e.L[0] > 4 * d_mean && e.L[1] > 4 * d_mean)) {
      res.status = CaseStatus::failed_nonfinite;
      res.message = "the sample collapsed at step " + std::to_string(e.step_count) + ": width " + format_number(e.L[0]) +
                    " m, height " + format_number(e.L[1]) + " m (fewer than 4 mean diameters)";
      return false;
    }
    if (measured) {
      contact_sum += e.last.n_contacts + e.last.n_wall_contacts;
      ++contact_samples;
    }
    if (servo_step) {
      const double wrate = servo.rate_pi(wall_stresses(e).sigma3, servo_every * dt);
      e.wall_vel[2].x = -0.5 * wrate * e.L[0];
      e.wall_vel[3].x = 0.5 * wrate * e.L[0];
    }
    if (out) {
      add_row();
      if (obs.progress) {
        CaseProgress pg;
        pg.strain = res.rows.back().eps1;
        pg.strain_end = cfg.strain_end;
        pg.step = e.step_count;
        pg.wall_seconds = elapsed();
        const double done = static_cast<double>(e.step_count) / static_cast<double>(total_steps);
        pg.eta_seconds = done > 0 ? pg.wall_seconds * (1 - done) / done : 0.0;
        obs.progress(pg);
      }
    }
    if (snap_steps && (next % snap_steps == 0 || next == total_steps)) append_snapshot(e, cfg.snapshot_path);
    if (next % frame_steps == 0 || next == total_steps) add_frame();
    return true;
  };
  const LoopResult loop = step_loop(e, total_steps, control_policy([&](std::int64_t next) { return is_out(next) || is_servo(next); }, after_step));
  if (loop.end == LoopEnd::nonfinite) {
    res.status = CaseStatus::failed_nonfinite;
    res.message = loop.message;
  }
  const double wall = elapsed();
  for (const auto& r : res.rows) res.max_ledger_residual = std::max(res.max_ledger_residual, std::abs(r.ledger_residual));
  res.ledger_closed = res.max_ledger_residual <= cfg.ledger_tolerance;
  Timing& tm = res.timing;
  tm.wall_seconds = wall;
  tm.steps = e.step_count;
  const double N = static_cast<double>(e.n());
  tm.particle_steps_per_s = wall > 0 ? N * static_cast<double>(tm.steps) / wall : 0.0;
  const double mean_contacts = contact_samples ? contact_sum / static_cast<double>(contact_samples) : e.contacts_now();
  tm.contacts_per_particle = mean_contacts / N;
  tm.ns_per_contact = (tm.steps > 0 && mean_contacts > 0) ? 1e9 * wall / (static_cast<double>(tm.steps) * mean_contacts) : 0.0;
  tm.pairs_per_particle = tm.steps > 0 ? e.pair_steps / static_cast<double>(tm.steps) / N : 0.0;
  tm.rebuilds = e.rebuilds;
  tm.solver_bytes = static_cast<double>(e.memory_bytes());
  return res;
}

}  // namespace rollbench::assemblies::detail

namespace rollbench::assemblies {
// The loops of the fast path's models (biaxial_fast.cpp) or the others' (biaxial_other.cpp).
template <bool FastPath>
BiaxialResult run_biaxial_dispatch(const ModelChoice& model, const ModelChoice& wall_model, const Sample& s,
                                   const BiaxialConfig& cfg, const CaseObserver& obs, const TimeStepInfo& ts, double dt,
                                   double rate, double S3);
}  // namespace rollbench::assemblies
