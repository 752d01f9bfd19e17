// rollbench — JSON forms of the assemblies configs.
#include "rollbench/assemblies/json_config.hpp"

#include <set>

namespace rollbench::assemblies {

namespace {
using nlohmann::json;

void check_keys(const json& j, const std::string& what, const std::set<std::string>& valid) {
  if (!j.is_object()) throw InputError(what + ": expected a JSON object");
  for (const auto& [k, v] : j.items()) {
    if (!valid.count(k)) {
      std::string list;
      for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
      throw InputError(what + ": unknown key '" + k + "'; valid: " + list);
    }
  }
}
template <class T>
void opt(const json& j, const char* key, T& out) {
  if (j.contains(key)) out = j.at(key).get<T>();
}
std::map<std::string, double> params(const json& j, const char* key) {
  std::map<std::string, double> m;
  if (j.contains(key))
    for (const auto& [k, v] : j.at(key).items()) m[k] = v.get<double>();
  return m;
}
}  // namespace

ModelSpec model_spec_from_json(const json& j) {
  check_keys(j, "model", {"normal", "tangential", "rolling", "twisting", "normal_params", "tangential_params",
                          "rolling_params", "twisting_params"});
  ModelSpec m;
  opt(j, "normal", m.normal);
  opt(j, "tangential", m.tangential);
  opt(j, "rolling", m.rolling);
  opt(j, "twisting", m.twisting);
  m.normal_params = params(j, "normal_params");
  m.tangential_params = params(j, "tangential_params");
  m.rolling_params = params(j, "rolling_params");
  m.twisting_params = params(j, "twisting_params");
  return m;
}

json to_json(const ModelSpec& m) {
  return json{{"normal", m.normal}, {"tangential", m.tangential}, {"rolling", m.rolling}, {"twisting", m.twisting},
              {"normal_params", m.normal_params}, {"tangential_params", m.tangential_params},
              {"rolling_params", m.rolling_params}, {"twisting_params", m.twisting_params}};
}

PrepConfig prep_config_from_json(const json& j) {
  check_keys(j, "prepare", {"dim", "n", "r_min", "r_max", "density", "boundary", "aspect", "insertion_volume_fraction",
                            "pressure", "target_volume_fraction", "model", "prep_friction", "dt_factor",
                            "compression_inertial_number", "pressure_tolerance", "static_kinetic_ratio", "max_steps",
                            "seed", "threads"});
  PrepConfig c;
  opt(j, "dim", c.dim);
  opt(j, "n", c.n);
  opt(j, "r_min", c.r_min);
  opt(j, "r_max", c.r_max);
  opt(j, "density", c.density);
  if (j.contains("boundary")) c.boundary = boundary_from_string(j.at("boundary").get<std::string>());
  if (j.contains("aspect")) {
    const auto a = j.at("aspect").get<std::vector<double>>();
    for (std::size_t k = 0; k < 3 && k < a.size(); ++k) c.aspect[k] = a[k];
  }
  opt(j, "insertion_volume_fraction", c.insertion_volume_fraction);
  opt(j, "pressure", c.pressure);
  opt(j, "target_volume_fraction", c.target_volume_fraction);
  if (j.contains("model")) c.model = model_spec_from_json(j.at("model"));
  opt(j, "prep_friction", c.prep_friction);
  opt(j, "dt_factor", c.dt_factor);
  opt(j, "compression_inertial_number", c.compression_inertial_number);
  opt(j, "pressure_tolerance", c.pressure_tolerance);
  opt(j, "static_kinetic_ratio", c.static_kinetic_ratio);
  opt(j, "max_steps", c.max_steps);
  opt(j, "seed", c.seed);
  opt(j, "threads", c.threads);
  c.validate();
  return c;
}

CaseConfig case_config_from_json(const json& j) {
  check_keys(j, "case", {"boundary", "control", "shear_rate", "inertial_number", "pressure", "strain_end",
                         "output_interval", "model", "dt_factor", "dt", "skin", "servo_time", "servo_integral", "hold_time", "hold_outputs", "threads", "seed",
                         "snapshot_interval", "snapshot_path", "checkpoint_interval", "checkpoint_path",
                         "stop_after_steps", "ledger_tolerance"});
  CaseConfig c;
  if (j.contains("boundary")) c.boundary = boundary_from_string(j.at("boundary").get<std::string>());
  if (j.contains("control")) c.control = control_from_string(j.at("control").get<std::string>());
  opt(j, "shear_rate", c.shear_rate);
  opt(j, "inertial_number", c.inertial_number);
  opt(j, "pressure", c.pressure);
  opt(j, "strain_end", c.strain_end);
  opt(j, "output_interval", c.output_interval);
  if (j.contains("model")) c.model = model_spec_from_json(j.at("model"));
  opt(j, "dt_factor", c.dt_factor);
  opt(j, "dt", c.dt);
  opt(j, "skin", c.skin);
  opt(j, "servo_time", c.servo_time);
  opt(j, "servo_integral", c.servo_integral);
  opt(j, "hold_time", c.hold_time);
  opt(j, "hold_outputs", c.hold_outputs);
  opt(j, "threads", c.threads);
  opt(j, "seed", c.seed);
  opt(j, "snapshot_interval", c.snapshot_interval);
  opt(j, "snapshot_path", c.snapshot_path);
  opt(j, "checkpoint_interval", c.checkpoint_interval);
  opt(j, "checkpoint_path", c.checkpoint_path);
  opt(j, "stop_after_steps", c.stop_after_steps);
  opt(j, "ledger_tolerance", c.ledger_tolerance);
  c.validate();
  return c;
}

json to_json(const CurveRow& r) {
  return json{{"step", r.step}, {"time", r.time}, {"strain", r.strain}, {"stress_ratio", r.stress_ratio},
              {"volumetric_strain", r.volumetric_strain}, {"volume_fraction", r.volume_fraction},
              {"coordination", r.coordination}, {"sliding_fraction", r.sliding_fraction},
              {"rolling_mobilised_fraction", r.rolling_mobilised_fraction}, {"spin_ratio", r.spin_ratio},
              {"pressure", r.pressure}, {"shear_stress", r.shear_stress}, {"shear_stress_gx", r.shear_stress_gx},
              {"normal_stress_g", r.normal_stress_g}, {"normal_stress_target", r.normal_stress_target},
              {"inertial_number", r.inertial_number},
              {"remap_work", r.remap_work}, {"ledger_residual", r.ledger_residual}};
}

json to_json(const Timing& t) {
  return json{{"wall_seconds", t.wall_seconds}, {"steps", t.steps}, {"particle_steps_per_s", t.particle_steps_per_s},
              {"ns_per_contact", t.ns_per_contact}, {"contacts_per_particle", t.contacts_per_particle},
              {"pairs_per_particle", t.pairs_per_particle}, {"rebuilds", t.rebuilds}};
}

}  // namespace rollbench::assemblies
