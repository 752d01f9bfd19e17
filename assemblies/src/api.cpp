// rollbench — small parts of the assemblies API: names, model specs, config validation.
#include <cmath>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::assemblies {

namespace {
std::string num(double v) { return format_number(v); }
[[noreturn]] void bad(const std::string& what, const std::string& field, double value, const std::string& allowed) {
  throw InputError(what + ": '" + field + "' = " + num(value) + " is not allowed; " + allowed);
}
}  // namespace

std::string to_string(Boundary b) {
  return b == Boundary::lees_edwards ? "lees_edwards" : (b == Boundary::walls ? "walls" : "box");
}
Boundary boundary_from_string(const std::string& s) {
  if (s == "lees_edwards") return Boundary::lees_edwards;
  if (s == "walls") return Boundary::walls;
  if (s == "box") return Boundary::box;
  throw InputError("boundary '" + s + "' is unknown; valid: lees_edwards, walls, box");
}
std::string to_string(Control c) { return c == Control::stress_servo ? "stress_servo" : "constant_volume"; }
Control control_from_string(const std::string& s) {
  if (s == "stress_servo") return Control::stress_servo;
  if (s == "constant_volume") return Control::constant_volume;
  throw InputError("control '" + s + "' is unknown; valid: stress_servo, constant_volume");
}
std::string to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::ok: return "ok";
    case CaseStatus::failed_nonfinite: return "failed_nonfinite";
    case CaseStatus::interrupted: return "interrupted";
  }
  return "?";
}

ModelChoice ModelSpec::make() const {
  return ModelChoice{NormalLaws::make(normal, normal_params), TangentialLaws::make(tangential, tangential_params),
                     RollingLaws::make(rolling, rolling_params), TwistingLaws::make(twisting, twisting_params)};
}

// ------------------------------------------------------------------------------------------------
// The configs' field lists (fields.hpp): JSON keys, ranges, units and meanings, once.

const std::vector<FieldSpec<PrepConfig>>& PrepConfig::fields() {
  using C = PrepConfig;
  static const std::vector<FieldSpec<C>> f{
      field("dim", &C::dim, "-", 2, 3, "2 (disks) or 3 (spheres)"),
      field("n", &C::n, "-", 2, 1e9, "number of particles"),
      field("r_min", &C::r_min, "m", 0, kInf, "smallest radius (radii uniform in [r_min, r_max])", true),
      field("r_max", &C::r_max, "m", 0, kInf, "largest radius", true),
      field("density", &C::density, "kg/m^3", 0, kInf, "particle density", true),
      text_field("boundary", &C::boundary,
                 "lees_edwards | walls (prepared between the two flat walls) | box (2D: four frictionless walls, biaxial)"),
      field("aspect", &C::aspect, "-", 0, kInf, "box edge ratios x, y, z (2D uses x, y)", true),
      field("insertion_volume_fraction", &C::insertion_volume_fraction, "-", 0, 1,
            "solid fraction of the random insertion; 0: 0.25 (3D) / 0.40 (2D)", false, true),
      field("pressure", &C::pressure, "Pa", 0, kInf, "target isotropic pressure P0 (2D: N/m)", true),
      field("target_volume_fraction", &C::target_volume_fraction, "-", 0, 1,
            "> 0: compress to this solid fraction instead of the pressure, then relax", false, true),
      text_field("model", &C::model, "normal and tangential laws of the run (rolling forced none)"),
      field("prep_friction", &C::prep_friction, "-", 0, kInf, "sliding friction during compression (0: densest)"),
      field("dt_factor", &C::dt_factor, "-", 0, 0.2, "time step / contact time t_c", true),
      field("compression_inertial_number", &C::compression_inertial_number, "-", 0, 0.1,
            "cap on the compression rate, I = strain rate d_mean sqrt(rho/P0)", true),
      field("pressure_tolerance", &C::pressure_tolerance, "-", 0, 1, "stop when |P/P0 - 1| < tol and static", true,
            true),
      field("static_kinetic_ratio", &C::static_kinetic_ratio, "-", 0, kInf,
            "static: E_kin < ratio N P0 d_mean^dim", true),
      field("max_steps", &C::max_steps, "-", 1, kInf, "error if not static by then"),
      field("seed", &C::seed, "-", 0, kInf, "random seed of the insertion"),
      field("threads", &C::threads, "-", 1, kInf, "OpenMP threads"),
  };
  return f;
}

const std::vector<FieldSpec<CaseConfig>>& CaseConfig::fields() {
  using C = CaseConfig;
  static const std::vector<FieldSpec<C>> f{
      text_field("boundary", &C::boundary, "lees_edwards | walls; must match the sample's"),
      text_field("control", &C::control, "stress_servo | constant_volume"),
      field("shear_rate", &C::shear_rate, "1/s", 0, kInf, "shear rate (walls: V = rate H at the start); or"),
      field("inertial_number", &C::inertial_number, "-", 0, kInf,
            "I = rate d_mean sqrt(rho/P): exactly one of shear_rate, inertial_number > 0"),
      field("pressure", &C::pressure, "Pa", 0, kInf, "target normal stress sigma_gg; 0: the sample's (2D: N/m)"),
      field("strain_end", &C::strain_end, "-", 0, kInf, "total shear strain of the run", true),
      field("output_interval", &C::output_interval, "-", 0, kInf, "strain between curve rows (at most strain_end)",
            true),
      field("hold_time", &C::hold_time, "s", 0, kInf, "hold phase after strain_end (shear stopped); 0: none"),
      field("hold_outputs", &C::hold_outputs, "-", 1, 1e6, "curve rows of the hold phase, equally spaced in time"),
      text_field("model", &C::model, "the run's laws and their parameters"),
      field("dt_factor", &C::dt_factor, "-", 0, 0.2, "time step / contact time t_c", true),
      field("dt", &C::dt, "s", 0, kInf, "> 0: explicit time step (error above the stability estimate); 0: dt_factor t_c"),
      field("skin", &C::skin, "-", 0, 2, "Verlet skin, in mean diameters", true),
      field("servo_time", &C::servo_time, "s", 0, kInf, "servo relaxation time; 0: the documented default"),
      field("servo_integral", &C::servo_integral, "-", 0, kInf,
            "servo integral time in units of servo_time (4: critical damping; 0: proportional only)"),
      field("threads", &C::threads, "-", 1, kInf, "OpenMP threads"),
      field("seed", &C::seed, "-", 0, kInf, "random seed"),
      field("snapshot_interval", &C::snapshot_interval, "-", 0, kInf, "strain between LAMMPS dumps; 0: none"),
      text_field("snapshot_path", &C::snapshot_path, "dump file (all snapshots appended; their contacts in <path>.contacts)"),
      field("fabric_curves", &C::fabric_curves, "-", 0, 1, "1: a micro-structure row (fabric.csv) at every curve row"),
      field("checkpoint_interval", &C::checkpoint_interval, "-", 0, kInf, "strain between checkpoints; 0: none"),
      text_field("checkpoint_path", &C::checkpoint_path, "checkpoint file (written atomically)"),
      field("stop_after_steps", &C::stop_after_steps, "-", 0, kInf, "> 0: write the checkpoint and stop (interrupted)"),
      field("ledger_tolerance", &C::ledger_tolerance, "-", 0, kInf, "|ledger residual| above this flags the run",
            true),
  };
  return f;
}

void PrepConfig::validate() const { validate_fields(*this, "prep config"); }

void PrepConfig::check(std::string_view what_v) const {
  const std::string w(what_v);
  if (!(r_max >= r_min)) bad(w, "r_max", r_max, "allowed: r_max >= r_min = " + num(r_min));
  // random sequential addition jams at φ ≈ 0.547 (2D disks) and ≈ 0.38 (3D spheres)
  // (Feder 1980; Cooper 1988): insertion above it cannot succeed.
  const double rsa = dim == 3 ? 0.38 : 0.547;
  if (insertion_volume_fraction != 0.0 && !(insertion_volume_fraction > 0 && insertion_volume_fraction < rsa))
    bad(w, "insertion_volume_fraction", insertion_volume_fraction,
        "random non-overlapping insertion reaches at most " + num(rsa) + " in " + std::to_string(dim) + "D");
  // no packing exceeds the densest crystal: π/(3√2) ≈ 0.7405 (3D), π/(2√3) ≈ 0.9069 (2D)
  const double dense = dim == 3 ? 0.7405 : 0.9069;
  if (target_volume_fraction != 0.0) {
    const double ins = insertion_volume_fraction > 0 ? insertion_volume_fraction : (dim == 3 ? 0.25 : 0.40);
    if (!(target_volume_fraction > ins && target_volume_fraction < dense))
      bad(w, "target_volume_fraction", target_volume_fraction,
          "reachable range (" + num(ins) + ", " + num(dense) + ") (insertion fraction, densest packing)");
  }
  if (boundary == Boundary::box && dim != 2)
    throw InputError(w + ": 'boundary' = box (the biaxial sample) is 2D only; allowed with 'dim' = 2, here " + std::to_string(dim));
  (void)model.make();  // unknown law or parameter: ParameterError naming it
}

void CaseConfig::validate() const { validate_fields(*this, "case config"); }

void CaseConfig::check(std::string_view what_v) const {
  const std::string w(what_v);
  const bool has_rate = shear_rate > 0, has_I = inertial_number > 0;
  if (boundary == Boundary::box)
    throw InputError(w + ": 'boundary' = box is the biaxial test's sample (rollbench biaxial); a sheared case allows "
                         "lees_edwards or walls");
  if (has_rate == has_I)
    throw InputError(w + ": exactly one of 'shear_rate' (= " + num(shear_rate) + ") and 'inertial_number' (= " +
                     num(inertial_number) + ") must be > 0");
  if (!(output_interval <= strain_end))
    bad(w, "output_interval", output_interval, "allowed: (0, strain_end = " + num(strain_end) + "]");
  if (snapshot_interval > 0 && snapshot_path.empty())
    throw InputError(w + ": 'snapshot_interval' = " + num(snapshot_interval) + " needs a 'snapshot_path'");
  if ((checkpoint_interval > 0 || stop_after_steps > 0) && checkpoint_path.empty())
    throw InputError(w + ": checkpointing ('checkpoint_interval' or 'stop_after_steps') needs a 'checkpoint_path'");
  (void)model.make();
}

}  // namespace rollbench::assemblies
