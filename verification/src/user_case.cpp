// rollbench — a user's parameter file for `rollbench verify --params FILE` (docs/battery.md §F):
// reading, validation with errors that name the key, the value and what is allowed, and the
// contact the battery then runs on. Units: SI (the keys' units are in battery.hpp, UserCase).
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::verification {
namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& source, const std::string& key, const std::string& value,
                         const std::string& allowed) {
  throw std::invalid_argument(source + ": '" + key + "' = " + value + " is not allowed; allowed: " + allowed);
}

struct NumberKey {
  const char* name;
  double UserCase::*member;
  const char* unit;  // every key: a finite number > 0
};
constexpr NumberKey kNumbers[] = {
    {"radius", &UserCase::radius, "m"},   {"density", &UserCase::density, "kg/m^3"},
    {"k_n", &UserCase::k_n, "N/m"},       {"k_t", &UserCase::k_t, "N/m"},
    {"mu", &UserCase::mu, "-"},           {"restitution", &UserCase::restitution, "-"},
    {"gravity", &UserCase::gravity, "m/s^2"}, {"v0", &UserCase::v0, "m/s"},
    {"dt", &UserCase::dt, "s"},
};

std::string allowed_keys() {
  std::string s = "law, kind, params";
  for (const auto& k : kNumbers) s += std::string(", ") + k.name;
  return s;
}

double number_of(const json& v, const std::string& source, const std::string& key, const std::string& allowed) {
  if (!v.is_number() || v.is_boolean()) refuse(source, key, v.dump(), allowed);
  const double x = v.get<double>();
  if (!std::isfinite(x)) refuse(source, key, v.dump(), allowed);
  return x;
}

// The contact the file describes, as the battery's reference (its μ_r is set once the law is
// probed, run_battery).
void check_contact(const UserCase& u) {
  const Reference r = user_reference(u);
  const std::string& src = u.source;
  if (u.restitution > 1) refuse(src, "restitution", format_number(u.restitution), "(0, 1]");
  // the closed forms of the battery are those of a sphere resting on the wall with a small overlap
  const double delta0 = r.delta0();
  if (delta0 > 0.05 * u.radius)
    refuse(src, "k_n", format_number(u.k_n),
           "k_n >= " + format_number(20 * r.mass() * u.gravity / u.radius) + " N/m for this sphere (the static overlap m g/k_n = " +
               format_number(delta0) + " m is " + format_number(delta0 / u.radius) + " R; the battery needs <= 0.05 R)");
  // the ball runs integrate the linear spring–dashpot: Δt a tenth of the contact time or less
  if (!std::isnan(u.dt) && u.dt > r.t_contact() / 10)
    refuse(src, "dt", format_number(u.dt),
           "(0, t_c/10] = (0, " + format_number(r.t_contact() / 10) + "] s, t_c = pi sqrt(m/k_n) = " +
               format_number(r.t_contact()) + " s");
}

}  // namespace

Reference user_reference(const UserCase& u) {
  Reference r;
  r.R = u.radius;
  r.rho = u.density;
  r.k_n = u.k_n;
  r.k_t_set = u.k_t;
  r.mu = u.mu;
  r.e = u.restitution;
  r.g = u.gravity;
  r.v0 = u.v0;
  r.dt_ball = u.dt;
  return r;
}

UserCase parse_user_case(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(source + ": not a JSON document: " + e.what());
  }
  if (!doc.is_object()) refuse(source, "(document)", doc.dump(), "an object with keys " + allowed_keys());
  UserCase u;
  u.source = source;
  for (const auto& [key, v] : doc.items()) {
    bool known = key == "law" || key == "kind" || key == "params";
    for (const auto& k : kNumbers) known = known || key == k.name;
    if (!known) refuse(source, key, v.dump(), "the keys " + allowed_keys() + " (unknown key)");
  }
  if (!doc.contains("law")) throw std::invalid_argument(source + ": 'law' is missing; it names the law to check (rollbench laws)");
  const json& law = doc["law"];
  if (!law.is_string()) refuse(source, "law", law.dump(), "a law name (rollbench laws)");
  u.law = law.get<std::string>();
  const bool rolling = RollingLaws::contains(u.law), twisting = TwistingLaws::contains(u.law);
  if (doc.contains("kind")) {
    const json& k = doc["kind"];
    if (!k.is_string() || (k != "rolling" && k != "twisting")) refuse(source, "kind", k.dump(), "\"rolling\" or \"twisting\"");
    u.kind = k.get<std::string>();
  } else if (twisting && !rolling) {
    u.kind = "twisting";
  } else if (twisting && rolling) {
    throw std::invalid_argument(source + ": 'law' = \"" + u.law +
                                "\" is both a rolling and a twisting law; say which with 'kind': \"rolling\" or \"twisting\"");
  }
  if (u.kind == "rolling" ? !rolling : !twisting)
    refuse(source, "law", law.dump(),
           "a " + u.kind + " law: " + (u.kind == "rolling" ? RollingLaws::names_joined() : TwistingLaws::names_joined()));
  for (const auto& k : kNumbers) {
    if (!doc.contains(k.name)) continue;
    const std::string allowed = std::string("a number > 0 (") + k.unit + ")";
    const double x = number_of(doc[k.name], source, k.name, allowed);
    if (x <= 0) refuse(source, k.name, doc[k.name].dump(), allowed);
    u.*(k.member) = x;
  }
  if (doc.contains("params")) {
    const json& p = doc["params"];
    if (!p.is_object()) refuse(source, "params", p.dump(), "an object of the law's parameters by name (rollbench laws " + u.law + ")");
    for (const auto& [name, v] : p.items())
      u.params[name] = number_of(v, source, "params." + name, "a number (rollbench laws " + u.law + " gives its range)");
  }
  check_contact(u);
  // the law's own validation: unknown parameter names, values out of their ranges
  try {
    if (u.kind == "rolling") (void)RollingLaws::make(u.law, u.params);
    else (void)TwistingLaws::make(u.law, u.params);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": 'params': " + e.what());
  }
  return u;
}

UserCase read_user_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--params: cannot open '" + path + "' (a JSON file; see docs/battery.md §F)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::invalid_argument("--params: cannot read '" + path + "'");
  return parse_user_case(s.str(), path);
}

std::string user_case_json(const UserCase& u) {
  json j;
  j["law"] = u.law;
  j["kind"] = u.kind;
  json p = json::object();
  const auto descr = u.kind == "rolling" ? RollingLaws::params_of(u.law) : TwistingLaws::params_of(u.law);
  for (const auto& d : descr) {
    const auto it = u.params.find(d.name);
    p[d.name] = it == u.params.end() ? d.default_value : it->second;
  }
  j["params"] = p;
  const Reference r = user_reference(u);
  for (const auto& k : kNumbers) j[k.name] = u.*(k.member);
  j["k_t"] = r.k_t();
  j["dt"] = r.ball_dt();
  return j.dump(2) + "\n";
}

}  // namespace rollbench::verification
