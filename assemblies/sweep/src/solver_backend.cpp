// rollbench sweep — the solver backend (solver_backend.hpp).
#include "rollbench/laws/registry.hpp"
#include "rollbench/sweep/solver_backend.hpp"

#include <cmath>
#include <stdexcept>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/util/constants.hpp"

namespace rollbench::sweep {

namespace as = rollbench::assemblies;

// The contact model of a case. Normal law: the preset's, set up by its trait (traits.hpp
// with_stiffness) for two particles of the mean radius: secant stiffness k_n = κ P at the overlap
// δ = d̄/κ (where the linear law carries the mean contact force P d̄), restitution e for the
// pair's m̄_eff = ½ m̄ (unit depth in 2D), the preset's plastic ratio and depth (elasto-plastic
// laws). The tangential law is the kind's default.
as::ModelSpec model_spec(const Preset& p, const std::string& rolling, double mean_radius, double friction) {
  as::ModelSpec m;
  // 2D: the contact force scale is P d̄ (P in N/m per unit depth), so δ/d̄ ~ P/k_n: k_n = κ P
  const double k_n = p.stiffness_level * p.pressure;
  // m̄ is particle_mass_inertia()'s mass (util/particle.hpp) with its factors in another order,
  // kept so that γ_n, and with it every committed curve (results/seed000), stays the same double
  const double m_mean = p.dimension == 2 ? p.density * kPi * mean_radius * mean_radius
                                         : p.density * 4.0 / 3.0 * kPi * mean_radius * mean_radius * mean_radius;
  NormalTarget t;
  t.k_n = k_n;
  t.delta = 2.0 * mean_radius / p.stiffness_level;
  t.R_eff = 0.5 * mean_radius;
  t.m_eff = 0.5 * m_mean;
  t.restitution = p.restitution;
  t.plastic_ratio = p.plastic_ratio;
  t.plastic_depth = p.plastic_depth;
  m.normal = p.normal_law;
  m.normal_params = NormalLaws::params_for_stiffness(p.normal_law, t);
  m.tangential = TangentialLaws::default_name();
  m.tangential_params = {{"k_t", p.kt_over_kn * k_n}, {"mu_s", friction}, {"mu_d", friction}};
  m.rolling = parse_model(rolling).law;
  m.rolling_params = rolling_params(p, rolling, k_n, mean_radius);
  m.twisting = TwistingLaws::free_law();
  return m;
}

namespace {

class SolverBackend final : public CaseBackend {
 public:
  std::string name() const override { return "rollbench::assemblies"; }

  void prepare_sample(const Preset& p, const InitialState& s, const SizeDistribution& d, int packing,
                      const fs::path& file) override {
    as::PrepConfig cfg;
    cfg.dim = p.dimension;
    cfg.n = p.n_particles;
    cfg.r_min = d.r_min;
    cfg.r_max = d.r_max;
    cfg.density = p.density;
    cfg.boundary = as::Boundary::lees_edwards;
    cfg.pressure = p.pressure;
    cfg.model = model_spec(p, RollingLaws::free_law(), 0.5 * d.mean_diameter(), s.prep_friction);
    cfg.prep_friction = s.prep_friction;
    cfg.dt_factor = p.dt_fraction;
    cfg.seed = p.seed + static_cast<std::uint64_t>(packing);
    cfg.threads = 1;
    const as::Sample sample = as::prepare_sample(cfg);
    sample.save(file.string());
  }

  CaseOutcome run_case(const Preset& p, const CaseSpec& c, const fs::path& sample_file, const fs::path& snapshot,
                       const std::function<void(double)>& progress) override {
    const as::Sample sample = as::Sample::load(sample_file.string());
    as::CaseConfig cfg;
    cfg.boundary = as::Boundary::lees_edwards;
    cfg.control = as::Control::stress_servo;
    cfg.inertial_number = c.inertial_number;
    cfg.pressure = p.pressure;
    cfg.strain_end = p.strain_max;
    cfg.output_interval = p.strain_max / p.curve_points;
    cfg.model = model_spec(p, c.model, 0.5 * sample.mean_diameter(), p.mu);
    cfg.dt_factor = c.dt_fraction > 0 ? c.dt_fraction : p.dt_fraction;
    cfg.threads = 1;
    cfg.seed = p.seed;
    cfg.snapshot_interval = p.strain_max;
    cfg.snapshot_path = snapshot.string();
    cfg.fabric_curves = 1;  // fabric.csv beside curve.csv: the micro-structure along the run
    as::CaseObserver obs;
    obs.progress = [&](const as::CaseProgress& pr) { progress(pr.strain); };
    as::CaseResult res;
    CaseOutcome out;
    out.n_particles = static_cast<int>(sample.size());
    out.solid_fraction_initial = sample.volume_fraction;
    if (c.hold) {
      // hold_time_tc contact times of the loading stiffness, t_c = π sqrt(m_min/k_n)
      const double k_n = p.stiffness_level * p.pressure;
      double r_min = INFINITY;
      for (double r : sample.radius) r_min = std::min(r_min, r);
      // particle_mass_inertia()'s mass in another order of factors, kept bit for bit (as m̄ above)
      const double m_min = p.dimension == 2 ? p.density * kPi * r_min * r_min : p.density * 4.0 / 3.0 * kPi * std::pow(r_min, 3);
      cfg.hold_time = p.hold_time * kPi * std::sqrt(m_min / k_n);
      cfg.hold_outputs = 100;
    }
    res = as::run_case(sample, cfg, obs);
    for (std::size_t ri = 0; ri < res.rows.size(); ++ri) {
      const auto& r = res.rows[ri];
      CurveRow o;
      o.step = r.step;
      o.time = r.time;
      o.gamma = r.gamma;
      o.tau_over_p = r.tau_over_p;
      o.volumetric_strain = r.volumetric_strain;
      o.solid_fraction = r.solid_fraction;
      o.coordination = r.coordination;
      o.sliding_fraction = r.sliding_fraction;
      o.rolling_mobilised_fraction = r.rolling_mobilised_fraction;
      o.spin_over_vorticity = r.spin_over_vorticity;
      o.pressure = r.pressure;
      o.normal_stress_ratio = r.normal_stress_target > 0 ? r.normal_stress_g / r.normal_stress_target : std::nan("");
      o.tau_gx_over_p = r.pressure != 0 ? r.shear_stress_gx / r.pressure : 0.0;
      o.inertial_number = r.inertial_number;
      o.kinetic_energy = r.kinetic_translational + r.kinetic_rotational;
      o.stored_energy = r.stored_normal + r.stored_tangential + r.stored_rolling + r.stored_twisting;
      o.dissipated_energy = r.dissipated_normal + r.dissipated_tangential + r.dissipated_rolling + r.dissipated_twisting;
      o.dissipated_rolling = r.dissipated_rolling;
      o.external_work = r.external_work;
      o.ledger_residual = r.ledger_residual;
      (ri < res.hold_from ? out.curve : out.hold).push_back(o);
    }
    out.fabric = res.fabric;
    switch (res.status) {
      case as::CaseStatus::ok: out.status = res.ledger_closed ? CaseStatus::ok : CaseStatus::ledger_open; break;
      case as::CaseStatus::failed_nonfinite: out.status = CaseStatus::failed; break;
      case as::CaseStatus::interrupted: out.status = CaseStatus::failed; break;
    }
    out.message = res.message;
    if (!res.ledger_closed && out.message.empty())
      out.message = "energy ledger open: max residual " + num(res.max_ledger_residual);
    out.steps = res.timing.steps;
    out.wall_seconds = res.timing.wall_seconds;
    out.fast_path = res.fast_path ? 1 : 0;
    out.dt = res.dt;
    out.shear_rate = res.shear_rate;
    return out;
  }
};

}  // namespace

std::unique_ptr<CaseBackend> make_solver_backend() { return std::make_unique<SolverBackend>(); }

}  // namespace rollbench::sweep
