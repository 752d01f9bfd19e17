// rollbench — small parts of the assemblies API: names, model specs, config validation.
#include <cmath>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::assemblies {

namespace {
std::string num(double v) { return format_number(v); }
[[noreturn]] void bad(const std::string& what, const std::string& field, double value, const std::string& allowed) {
  throw InputError(what + ": '" + field + "' = " + num(value) + " is not allowed; " + allowed);
}
}  // namespace

std::string to_string(Boundary b) { return b == Boundary::lees_edwards ? "lees_edwards" : "walls"; }
Boundary boundary_from_string(const std::string& s) {
  if (s == "lees_edwards") return Boundary::lees_edwards;
  if (s == "walls") return Boundary::walls;
  throw InputError("boundary '" + s + "' is unknown; valid: lees_edwards, walls");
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

void PrepConfig::validate() const {
  const std::string w = "prep config";
  if (dim != 2 && dim != 3) bad(w, "dim", dim, "allowed: 2 or 3");
  if (n < 2) bad(w, "n", n, "allowed: n >= 2");
  if (!(r_min > 0) || !std::isfinite(r_min)) bad(w, "r_min", r_min, "a radius must be positive and finite");
  if (!(r_max >= r_min) || !std::isfinite(r_max)) bad(w, "r_max", r_max, "allowed: r_max >= r_min = " + num(r_min));
  if (!(density > 0) || !std::isfinite(density)) bad(w, "density", density, "allowed: (0, inf) kg/m^3");
  for (int a = 0; a < 3; ++a)
    if (!(aspect[a] > 0) || !std::isfinite(aspect[a])) bad(w, "aspect[" + std::to_string(a) + "]", aspect[a], "allowed: (0, inf)");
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
  if (!(pressure > 0) || !std::isfinite(pressure)) bad(w, "pressure", pressure, "allowed: (0, inf) Pa");
  if (!(prep_friction >= 0) || !std::isfinite(prep_friction)) bad(w, "prep_friction", prep_friction, "allowed: [0, inf)");
  if (!(dt_factor > 0 && dt_factor <= 0.2)) bad(w, "dt_factor", dt_factor, "allowed: (0, 0.2]");
  if (!(compression_inertial_number > 0 && compression_inertial_number <= 0.1))
    bad(w, "compression_inertial_number", compression_inertial_number, "allowed: (0, 0.1]");
  if (!(pressure_tolerance > 0 && pressure_tolerance < 1)) bad(w, "pressure_tolerance", pressure_tolerance, "allowed: (0, 1)");
  if (!(static_kinetic_ratio > 0)) bad(w, "static_kinetic_ratio", static_kinetic_ratio, "allowed: (0, inf)");
  if (max_steps < 1) bad(w, "max_steps", static_cast<double>(max_steps), "allowed: >= 1");
  if (threads < 1) bad(w, "threads", threads, "allowed: >= 1");
  (void)model.make();  // unknown law or parameter: ParameterError naming it
}

void CaseConfig::validate() const {
  const std::string w = "case config";
  const bool has_rate = shear_rate > 0, has_I = inertial_number > 0;
  if (shear_rate < 0 || !std::isfinite(shear_rate)) bad(w, "shear_rate", shear_rate, "allowed: [0, inf) 1/s");
  if (inertial_number < 0 || !std::isfinite(inertial_number)) bad(w, "inertial_number", inertial_number, "allowed: [0, inf)");
  if (has_rate == has_I)
    throw InputError(w + ": exactly one of 'shear_rate' (= " + num(shear_rate) + ") and 'inertial_number' (= " +
                     num(inertial_number) + ") must be > 0");
  if (pressure < 0 || !std::isfinite(pressure)) bad(w, "pressure", pressure, "allowed: [0, inf) Pa (0: the sample's)");
  if (!(strain_end > 0) || !std::isfinite(strain_end)) bad(w, "strain_end", strain_end, "allowed: (0, inf)");
  if (!(output_interval > 0 && output_interval <= strain_end))
    bad(w, "output_interval", output_interval, "allowed: (0, strain_end = " + num(strain_end) + "]");
  if (!(dt_factor > 0 && dt_factor <= 0.2)) bad(w, "dt_factor", dt_factor, "allowed: (0, 0.2]");
  if (dt < 0 || !std::isfinite(dt)) bad(w, "dt", dt, "allowed: [0, inf) s (0: dt_factor t_c)");
  if (!(skin > 0 && skin <= 2)) bad(w, "skin", skin, "allowed: (0, 2] mean diameters");
  if (servo_time < 0) bad(w, "servo_time", servo_time, "allowed: [0, inf) s (0: default)");
  if (!(hold_time >= 0) || !std::isfinite(hold_time)) bad(w, "hold_time", hold_time, "allowed: [0, inf) s (0: no hold)");
  if (hold_outputs < 1 || hold_outputs > 1000000) bad(w, "hold_outputs", hold_outputs, "allowed: [1, 1e6]");
  if (!(servo_integral >= 0) || !std::isfinite(servo_integral))
    bad(w, "servo_integral", servo_integral, "allowed: [0, inf) in units of servo_time (0: proportional only)");
  if (threads < 1) bad(w, "threads", threads, "allowed: >= 1");
  if (snapshot_interval < 0) bad(w, "snapshot_interval", snapshot_interval, "allowed: [0, inf)");
  if (snapshot_interval > 0 && snapshot_path.empty())
    throw InputError(w + ": 'snapshot_interval' = " + num(snapshot_interval) + " needs a 'snapshot_path'");
  if (checkpoint_interval < 0) bad(w, "checkpoint_interval", checkpoint_interval, "allowed: [0, inf)");
  if ((checkpoint_interval > 0 || stop_after_steps > 0) && checkpoint_path.empty())
    throw InputError(w + ": checkpointing ('checkpoint_interval' or 'stop_after_steps') needs a 'checkpoint_path'");
  if (stop_after_steps < 0) bad(w, "stop_after_steps", static_cast<double>(stop_after_steps), "allowed: >= 0");
  if (!(ledger_tolerance > 0)) bad(w, "ledger_tolerance", ledger_tolerance, "allowed: (0, inf)");
  (void)model.make();
}

}  // namespace rollbench::assemblies
