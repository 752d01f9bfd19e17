// rollbench — JSON forms of the assemblies configs.
#include "rollbench/assemblies/json_config.hpp"

#include "rollbench/assemblies/fields.hpp"

#include <set>

namespace rollbench::assemblies {

namespace {
using nlohmann::json;

void check_keys(const json& j, const std::string& what, const std::set<std::string>& valid) {
  if (!j.is_object()) throw InputError(what + ": expected a JSON object, got " + j.dump());
  for (const auto& [k, v] : j.items()) {
    if (!valid.count(k)) {
      std::string list;
      for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
      throw InputError(what + ": unknown key '" + k + "'; valid: " + list);
    }
  }
}
// A law name: a string (which names are valid is checked when the laws are made).
void law_name(const json& j, const std::string& what, const char* key, std::string& out) {
  if (!j.contains(key)) return;
  const json& v = j.at(key);
  if (!v.is_string())
    throw InputError(what + ": '" + key + "' = " + v.dump() + " is not allowed; allowed: a law name (a string; rollbench laws lists them)");
  out = v.get<std::string>();
}
// A law's parameters: an object of names and numbers.
std::map<std::string, double> params(const json& j, const std::string& what, const char* key) {
  std::map<std::string, double> m;
  if (!j.contains(key)) return m;
  const json& p = j.at(key);
  if (!p.is_object())
    throw InputError(what + ": '" + key + "' = " + p.dump() +
                     " is not allowed; allowed: an object of parameter names and numbers, e.g. {\"mu_r\": 0.1}");
  for (const auto& [k, v] : p.items()) {
    if (!v.is_number())
      throw InputError(what + ": '" + key + "." + k + "' = " + v.dump() + " is not allowed; allowed: a number");
    m[k] = v.get<double>();
  }
  return m;
}
}  // namespace

ModelSpec model_spec_from_json(const json& j, const std::string& what) {
  check_keys(j, what, {"normal", "tangential", "rolling", "twisting", "normal_params", "tangential_params",
                       "rolling_params", "twisting_params"});
  ModelSpec m;
  law_name(j, what, "normal", m.normal);
  law_name(j, what, "tangential", m.tangential);
  law_name(j, what, "rolling", m.rolling);
  law_name(j, what, "twisting", m.twisting);
  m.normal_params = params(j, what, "normal_params");
  m.tangential_params = params(j, what, "tangential_params");
  m.rolling_params = params(j, what, "rolling_params");
  m.twisting_params = params(j, what, "twisting_params");
  return m;
}

json to_json(const ModelSpec& m) {
  return json{{"normal", m.normal}, {"tangential", m.tangential}, {"rolling", m.rolling}, {"twisting", m.twisting},
              {"normal_params", m.normal_params}, {"tangential_params", m.tangential_params},
              {"rolling_params", m.rolling_params}, {"twisting_params", m.twisting_params}};
}

PrepConfig prep_config_from_json(const json& j) { return fields_from_json<PrepConfig>(j, "prepare"); }
CaseConfig case_config_from_json(const json& j) { return fields_from_json<CaseConfig>(j, "case"); }
json to_json(const PrepConfig& c) { return fields_to_json(c); }
json to_json(const CaseConfig& c) { return fields_to_json(c); }
json to_json(const CurveRow& r) { return fields_to_json(r); }

json to_json(const Timing& t) {
  return json{{"wall_seconds", t.wall_seconds}, {"steps", t.steps}, {"particle_steps_per_s", t.particle_steps_per_s},
              {"ns_per_contact", t.ns_per_contact}, {"contacts_per_particle", t.contacts_per_particle},
              {"pairs_per_particle", t.pairs_per_particle}, {"rebuilds", t.rebuilds}, {"solver_bytes", t.solver_bytes}};
}

}  // namespace rollbench::assemblies
