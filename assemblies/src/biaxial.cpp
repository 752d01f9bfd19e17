// rollbench — the biaxial test (biaxial.hpp): its config and row field lists, validation, set-up
// and the dispatch to the step loop of the run's model (biaxial_impl.hpp).
#include "rollbench/assemblies/biaxial.hpp"

#include <cmath>

#include "any_law.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/util/atomic_file.hpp"

namespace rollbench::assemblies {

template <bool FastPath>
BiaxialResult run_biaxial_dispatch(const ModelChoice& model, const ModelChoice& wall_model, const Sample& s,
                                   const BiaxialConfig& cfg, const CaseObserver& obs, const TimeStepInfo& ts, double dt,
                                   double rate, double S3);

const std::vector<FieldSpec<BiaxialConfig>>& BiaxialConfig::fields() {
  using C = BiaxialConfig;
  static const std::vector<FieldSpec<C>> f{
      field("sigma3", &C::sigma3, "N/m", 0, kInf, "confining stress of the lateral walls (2D); 0: the sample's pressure"),
      field("axial_strain_rate", &C::axial_strain_rate, "1/s", 0, kInf, "axial strain rate of the platens; or"),
      field("inertial_number", &C::inertial_number, "-", 0, kInf,
            "I = rate d_mean sqrt(rho/sigma3): exactly one of axial_strain_rate, inertial_number > 0"),
      field("strain_end", &C::strain_end, "-", 0, 0.5, "axial strain at the end", true),
      field("output_interval", &C::output_interval, "-", 0, kInf, "axial strain between curve rows (at most strain_end)", true),
      text_field("model", &C::model, "the particles' laws and their parameters"),
      text_field("wall_model", &C::wall_model,
                 "the walls' laws: the model's laws with the walls' own parameters (seed 001: frictionless, k_w = k_n/10)"),
      field("dt_factor", &C::dt_factor, "-", 0, 0.2, "time step / contact time t_c", true),
      field("dt", &C::dt, "s", 0, kInf, "> 0: explicit time step (error above the stability estimate); 0: dt_factor t_c"),
      field("skin", &C::skin, "-", 0, 2, "Verlet skin, in mean diameters", true),
      field("servo_time", &C::servo_time, "s", 0, kInf, "lateral servo relaxation time; 0: max(10, W/d_mean) sqrt(m/k_n)"),
      field("servo_integral", &C::servo_integral, "-", 0, kInf,
            "servo integral time in units of servo_time (0: proportional only; docs/biaxial.md 8.3)"),
      field("threads", &C::threads, "-", 1, kInf, "OpenMP threads"),
      field("snapshot_interval", &C::snapshot_interval, "-", 0, kInf, "axial strain between LAMMPS dumps; 0: none"),
      text_field("snapshot_path", &C::snapshot_path, "dump file (all snapshots appended; their contacts in <path>.contacts)"),
      field("fabric_curves", &C::fabric_curves, "-", 0, 1, "1: a micro-structure row (fabric.csv) at every curve row"),
      field("frame_interval", &C::frame_interval, "-", 0, kInf, "axial strain between the position frames of the shear-band analysis", true),
      field("ledger_tolerance", &C::ledger_tolerance, "-", 0, kInf, "|ledger residual| above this flags the run", true),
      field("consolidation_tolerance", &C::consolidation_tolerance, "-", 0, 1,
            "consolidation ends when |sigma/sigma3 - 1| < tol on both axes (and static)", true, true),
      field("static_kinetic_ratio", &C::static_kinetic_ratio, "-", 0, kInf,
            "consolidation's static state: E_kin < ratio N sigma3 d_mean^2", true),
      field("consolidation_max_steps", &C::consolidation_max_steps, "-", 1, kInf, "error if not consolidated by then"),
  };
  return f;
}

void BiaxialConfig::validate() const { validate_fields(*this, "biaxial config"); }

void BiaxialConfig::check(std::string_view what_v) const {
  const std::string w(what_v);
  const bool has_rate = axial_strain_rate > 0, has_I = inertial_number > 0;
  if (has_rate == has_I)
    throw InputError(w + ": exactly one of 'axial_strain_rate' (= " + format_number(axial_strain_rate) +
                     ") and 'inertial_number' (= " + format_number(inertial_number) + ") must be > 0");
  if (!(output_interval <= strain_end))
    throw InputError(w + ": 'output_interval' = " + format_number(output_interval) + " is not allowed; allowed: (0, strain_end = " +
                     format_number(strain_end) + "]");
  if (snapshot_interval > 0 && snapshot_path.empty())
    throw InputError(w + ": 'snapshot_interval' = " + format_number(snapshot_interval) + " needs a 'snapshot_path'");
  const auto same = [&](const char* kind, const std::string& a, const std::string& b) {
    if (a != b)
      throw InputError(w + ": 'wall_model." + kind + "' = '" + b + "' is not allowed; allowed: the model's own " + kind +
                       " law '" + a + "' (the walls take the particles' laws with their own parameters)");
  };
  same("normal", model.normal, wall_model.normal);
  same("tangential", model.tangential, wall_model.tangential);
  same("rolling", model.rolling, wall_model.rolling);
  same("twisting", model.twisting, wall_model.twisting);
  (void)model.make();
  (void)wall_model.make();
}

const std::vector<FieldSpec<BiaxialRow>>& BiaxialRow::fields() {
  using R = BiaxialRow;
  namespace q = quantity;
  static constexpr Quantity eps1{"eps1", "-", "axial strain (H0 - H)/H0, compression positive"};
  static constexpr Quantity eps3{"eps3", "-", "lateral strain (W0 - W)/W0, compression positive"};
  static constexpr Quantity eps_v{"eps_v", "-", "volumetric strain eps1 + eps3, compression positive (negative: dilation)"};
  static constexpr Quantity s1{"sigma1_n_per_m", "N/m", "platen stress: mean platen force / width"};
  static constexpr Quantity s3{"sigma3_n_per_m", "N/m", "lateral stress: mean lateral-wall force / height"};
  static constexpr Quantity s3t{"sigma3_target_n_per_m", "N/m", "the lateral servo's target"};
  static constexpr Quantity dev{"deviator_n_per_m", "N/m", "sigma1 - sigma3"};
  static constexpr Quantity ratio{"stress_ratio", "-", "(sigma1 - sigma3)/(sigma1 + sigma3) = sin of the mobilised friction angle"};
  static constexpr Quantity sxx{"sigma_xx_n_per_m", "N/m", "Love-Weber average stress xx of the sample (compression positive)"};
  static constexpr Quantity syy{"sigma_yy_n_per_m", "N/m", "Love-Weber average stress yy"};
  static constexpr Quantity spin{"mean_abs_spin", "rad/s", "mean |omega| of the particles"};
  static constexpr Quantity inertial{"inertial_number_measured", "-", "axial strain rate d_mean sqrt(rho/p), p = (sigma1 + sigma3)/2"};
  static constexpr Quantity ke{"kinetic_energy_j", "J", "kinetic energy (per metre of depth)"};
  static constexpr Quantity diss{"dissipated_j", "J", "cumulative dissipation of the contact laws"};
  static constexpr Quantity stored{"stored_j", "J", "energy stored in the contact springs"};
  static const std::vector<FieldSpec<R>> f{
      column(q::step, &R::step), column(q::time, &R::time), column(eps1, &R::eps1), column(eps3, &R::eps3),
      column(eps_v, &R::eps_v), column(s1, &R::sigma1), column(s3, &R::sigma3), column(s3t, &R::sigma3_target),
      column(dev, &R::deviator), column(ratio, &R::stress_ratio), column(sxx, &R::sigma_xx), column(syy, &R::sigma_yy),
      column(q::solid_fraction, &R::solid_fraction), column(q::coordination, &R::coordination),
      column(q::sliding_fraction, &R::sliding_fraction), column(q::rolling_mobilised_fraction, &R::rolling_mobilised_fraction),
      column(spin, &R::mean_abs_spin), column(inertial, &R::inertial_number), column(ke, &R::kinetic_energy),
      column(q::external_work, &R::external_work), column(diss, &R::dissipated), column(stored, &R::stored),
      column(q::ledger_residual, &R::ledger_residual),
  };
  return f;
}

BiaxialResult run_biaxial(const Sample& sample, const BiaxialConfig& cfg, const CaseObserver& observer) {
  cfg.validate();
  sample.validate();
  if (sample.boundary != Boundary::box || sample.dim != 2)
    throw InputError("biaxial: the sample is " + std::to_string(sample.dim) + "D with boundary " + to_string(sample.boundary) +
                     "; the biaxial test needs a 2D sample prepared with 'boundary' = box");
  const ModelChoice model = cfg.model.make(), wall_model = cfg.wall_model.make();
  const double S3 = cfg.sigma3 > 0 ? cfg.sigma3 : sample.pressure;
  if (!(S3 > 0)) throw InputError("biaxial config: 'sigma3' = 0 and the sample carries no pressure; give a confining stress > 0");
  // the stiffer of the particles' and the walls' contacts sets the step
  TimeStepInfo ts = time_step_info(sample, model, S3, cfg.dt_factor);
  const TimeStepInfo tw = time_step_info(sample, wall_model, S3, cfg.dt_factor);
  if (tw.dt_default < ts.dt_default) ts.t_c = tw.t_c, ts.dt_default = tw.dt_default;  // k_n stays the particles'
  ts.dt_stable = std::min(ts.dt_stable, tw.dt_stable);
  double dt = ts.dt_default;
  if (cfg.dt > 0) {
    if (cfg.dt > ts.dt_stable)
      throw InputError("biaxial config: 'dt' = " + format_number(cfg.dt) + " s exceeds the stability estimate " +
                       format_number(ts.dt_stable) + " s (t_c = " + format_number(ts.t_c) + " s)");
    dt = cfg.dt;
  }
  double rho_mean = 0;
  for (double r : sample.density) rho_mean += r;
  rho_mean /= static_cast<double>(sample.size());
  const double rate =
      cfg.axial_strain_rate > 0 ? cfg.axial_strain_rate : cfg.inertial_number * std::sqrt(S3 / rho_mean) / sample.mean_diameter();
  if (!std::holds_alternative<NoTwisting>(model.twisting))
    throw InputError("biaxial config: twisting law '" + std::string(TwistingLaws::info_of(model.twisting).name) +
                     "' in 2D: the twisting part vanishes for disks in the plane; use 'none'");
  return detail::on_fast_path(model) ? run_biaxial_dispatch<true>(model, wall_model, sample, cfg, observer, ts, dt, rate, S3)
                                     : run_biaxial_dispatch<false>(model, wall_model, sample, cfg, observer, ts, dt, rate, S3);
}

void write_biaxial_csv(const std::vector<BiaxialRow>& rows, const std::string& path) {
  write_file_atomic(path, csv_table(rows));
}

}  // namespace rollbench::assemblies
