// rollbench sweep — presets, validation and the case list (plan.hpp).
#include "rollbench/sweep/plan.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "presets_embedded.hpp"  // generated from presets/*.json (CMakeLists.txt)

#include "rollbench/assemblies/fields.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/util/constants.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::sweep {

std::string seed_label(std::string_view entry) {
  const ModelEntry e = parse_model(std::string(entry));
  // the law's trait `label` (traits.hpp)
  const std::string l = RollingLaws::label_of(e.law);
  return l.empty() || !e.elastic_force ? l : l + " (F_el)";
}

std::vector<std::string> comparison_models() { return law_names(ComparisonRollingLaws{}); }

const std::vector<std::string>& reference_models() {
  static const std::vector<std::string> refs{RollingLaws::free_law(), RollingLaws::name_with_label("M5")};
  return refs;
}

std::vector<std::string> preset_names() { return {"quick", "paper", "decisive", "tiny"}; }

namespace {

using json = nlohmann::ordered_json;
namespace ra = rollbench::assemblies;

std::vector<std::string> strings_of(const json& v, const std::string& what, const char* key) {
  if (!v.is_array()) throw std::invalid_argument(what + ": '" + key + "' = " + v.dump() + " is not allowed; allowed registry names (an array of strings)");
  std::vector<std::string> out;
  for (const auto& m : v) {
    if (!m.is_string()) throw std::invalid_argument(what + ": '" + key + "' = " + m.dump() + " is not allowed; allowed registry names (strings)");
    out.push_back(m.get<std::string>());
  }
  return out;
}
template <class E>
std::vector<E> records_of(const json& v, const std::string& what, const char* key) {
  if (!v.is_array()) throw std::invalid_argument(what + ": '" + key + "' = " + v.dump() + " is not allowed; allowed an array of objects");
  std::vector<E> out;
  for (const auto& e : v) out.push_back(ra::fields_from_json<E, json>(e, what + " " + key + "[]"));
  return out;
}
template <class E>
json records_json(const std::vector<E>& v) {
  json out = json::array();
  for (const auto& e : v) out.push_back(ra::fields_to_json<E, json>(e));
  return out;
}

}  // namespace

// The preset's field lists: its JSON keys (presets/*.json, plan.json, in this order), ranges and
// meanings, once. Cross-field rules are Preset::check.
const std::vector<ra::FieldSpec<InitialState>>& InitialState::fields() {
  using S = InitialState;
  static const std::vector<ra::FieldSpec<S>> f{
      ra::required(ra::text_field("name", &S::name, "initial state name (dense, loose)")),
      ra::required(ra::field("prep_friction", &S::prep_friction, "-", 0, kInf, "sliding friction during preparation")),
  };
  return f;
}

const std::vector<ra::FieldSpec<SizeDistribution>>& SizeDistribution::fields() {
  using S = SizeDistribution;
  static const std::vector<ra::FieldSpec<S>> f{
      ra::required(ra::text_field("name", &S::name, "size distribution name (narrow, wide)")),
      ra::required(ra::field("r_min_m", &S::r_min, "m", 0, kInf, "smallest radius", true)),
      ra::required(ra::field("r_max_m", &S::r_max, "m", 0, kInf, "largest radius (radii uniform by number)", true)),
  };
  return f;
}
void SizeDistribution::check(std::string_view what) const {
  if (!(r_max >= r_min))
    throw std::invalid_argument(std::string(what) + ": 'r_max_m' = " + format_number(r_max) +
                                " is not allowed; allowed >= r_min_m = " + format_number(r_min));
}

const std::vector<ra::FieldSpec<DtProbe>>& DtProbe::fields() {
  using S = DtProbe;
  static const std::vector<ra::FieldSpec<S>> f{
      ra::required(ra::field("inertial_number", &S::inertial_number, "-", 0, 1, "I of the probe cases", true, true)),
      ra::required(ra::field("dt_fraction", &S::dt_fraction, "-", 0, 0.2, "their time step / t_c", true)),
      ra::required(ra::custom_field<S>(
          "models",
          {[](const S& d) { return json(d.models); },
           [](S& d, const json& v, const std::string& w) { d.models = strings_of(v, w, "models"); }, "registry names (an array of strings)"},
          "the models probed")),
  };
  return f;
}

namespace {
const std::string& normal_law_doc() {
  static const std::string doc = "normal law: " + NormalLaws::names_joined();
  return doc;
}
}  // namespace

const std::vector<ra::FieldSpec<Preset>>& Preset::fields() {
  using P = Preset;
  using ra::field;
  using ra::required;
  static const std::vector<ra::FieldSpec<P>> f{
      required(ra::text_field("preset", &P::name, "preset name")),
      ra::text_field("about", &P::about, "one line: what the preset is for"),
      required(field("dimension", &P::dimension, "-", 2, 2, "2 (the sweep runs 2D disks)")),
      required(field("n_particles", &P::n_particles, "-", 16, 1e8, "particles per packing")),
      required(ra::custom_field<P>(
          "models",
          {[](const P& p) { return json(p.models); },
           [](P& p, const json& v, const std::string& w) { p.models = strings_of(v, w, "models"); }, "registry names (an array of strings)"},
          "rolling models (NAME+elastic_force: the law's use_elastic_force = 1)")),
      required(ra::custom_field<P>(
          "states",
          {[](const P& p) { return records_json(p.states); },
           [](P& p, const json& v, const std::string& w) { p.states = records_of<InitialState>(v, w, "states"); },
           "an array of {name, prep_friction}"},
          "initial states")),
      required(ra::custom_field<P>(
          "psds",
          {[](const P& p) { return records_json(p.psds); },
           [](P& p, const json& v, const std::string& w) { p.psds = records_of<SizeDistribution>(v, w, "psds"); },
           "an array of {name, r_min_m, r_max_m}"},
          "size distributions")),
      field("n_packings", &P::n_packings, "-", 1, 1000, "independent packings per (state, psd)"),
      required(ra::custom_field<P>(
          "inertial_numbers",
          {[](const P& p) { return json(p.inertial_numbers); },
           [](P& p, const json& v, const std::string& w) {
             if (!v.is_array()) throw std::invalid_argument(w + ": 'inertial_numbers' = " + v.dump() + " is not allowed; allowed numbers (an array)");
             p.inertial_numbers.clear();
             for (const auto& x : v) {
               if (!x.is_number()) throw std::invalid_argument(w + ": 'inertial_numbers' = " + x.dump() + " is not allowed; allowed numbers");
               p.inertial_numbers.push_back(x.get<double>());
             }
           },
           "ascending numbers in (0, 1)"},
          "inertial number of each rate")),
      ra::custom_field<P>("dt_probes",
                          {[](const P& p) { return records_json(p.dt_probes); },
                           [](P& p, const json& v, const std::string& w) { p.dt_probes = records_of<DtProbe>(v, w, "dt_probes"); },
                           "an array of {inertial_number, dt_fraction, models}"},
                          "extra cases at another time step (DtProbe)"),
      field("hold_time_tc", &P::hold_time, "t_c", 0, 1e7, "hold phase after the shear, in contact times (0: none)"),
      ra::text_field("normal_law", &P::normal_law, normal_law_doc()),
      field("plastic_ratio", &P::plastic_ratio, "-", 1, kInf, "elasto-plastic normal laws: unloading/loading stiffness"),
      field("plastic_depth", &P::plastic_depth, "-", 0, kInf, "elasto-plastic normal laws: plastic flow depth", true),
      required(field("strain_max", &P::strain_max, "-", 0, kInf, "total shear strain of each case", true)),
      required(field("steady_from", &P::steady_from, "-", 0, kInf, "steady-state averages over [steady_from, strain_max]", true)),
      required(field("n_blocks", &P::n_blocks, "-", 2, 1e6, "blocks of the steady-state average")),
      required(field("rdi_bin", &P::rdi_bin, "-", 0, kInf, "bin width of the rate-dependence index, strain", true)),
      required(field("curve_points", &P::curve_points, "-", 10, 1e8, "output samples per case")),
      required(field("density_kg_m3", &P::density, "kg/m^3", 0, kInf, "particle density", true)),
      required(field("pressure_pa", &P::pressure, "Pa", 0, kInf, "target normal stress (2D: N/m)", true)),
      required(field("stiffness_level", &P::stiffness_level, "-", 10, kInf, "kappa = k_n/P (overlaps below ~10 %)")),
      required(field("kt_over_kn", &P::kt_over_kn, "-", 0, kInf, "tangential / normal stiffness", true)),
      required(field("kr_over_kn", &P::kr_over_kn, "-", 0, kInf, "spring laws' rolling stiffness / normal stiffness", true)),
      required(field("restitution", &P::restitution, "-", 0, 1, "normal restitution coefficient", true)),
      required(field("mu", &P::mu, "-", 0, kInf, "sliding friction during shear")),
      required(field("mu_r", &P::mu_r, "-", 0, kInf, "rolling friction (lever R*, plan.hpp)")),
      required(field("dt_fraction", &P::dt_fraction, "-", 0, 0.2, "time step / contact time t_c", true)),
      required(field("seed", &P::seed, "-", 0, 9007199254740992.0, "preparation seed of packing 0")),
  };
  return f;
}

Preset preset_from_json(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + ": not valid JSON (" + e.what() + ")");
  }
  return ra::fields_from_json<Preset, json>(j, where);
}

Preset make_preset(std::string_view name_or_file) {
  const std::string n(name_or_file);
  for (const auto& [name, text] : embedded_presets())
    if (n == name) return preset_from_json(text, "preset '" + n + "'");
  if (n.size() > 5 && n.substr(n.size() - 5) == ".json") {
    std::ifstream in(n);
    if (!in) throw std::invalid_argument("preset file '" + n + "' cannot be read");
    std::stringstream ss;
    ss << in.rdbuf();
    return preset_from_json(ss.str(), "preset file '" + n + "'");
  }
  std::string valid;
  for (const auto& x : preset_names()) valid += (valid.empty() ? "" : ", ") + x;
  throw std::invalid_argument("unknown preset '" + n + "'; valid: " + valid + ", or a preset file NAME.json");
}

ModelEntry parse_model(const std::string& entry) {
  static const std::string suffix = "+elastic_force";
  if (entry.size() > suffix.size() && entry.compare(entry.size() - suffix.size(), suffix.size(), suffix) == 0)
    return {entry.substr(0, entry.size() - suffix.size()), true};
  return {entry, false};
}

namespace {
void require(bool ok, std::string_view what, const std::string& field, double value, const std::string& allowed) {
  if (!ok)
    throw std::invalid_argument(std::string(what) + ": '" + field + "' = " + format_number(value) + " is not allowed; allowed " +
                                allowed);
}
}  // namespace

void validate(const Preset& p) { ra::validate_fields(p, "sweep plan"); }

// The rules between fields and the lists' contents (the ranges are Preset::fields()).
void Preset::check(std::string_view what) const {
  const Preset& p = *this;
  const std::string w(what);
  if (p.models.empty()) throw std::invalid_argument(w + ": 'models' = [] is not allowed; allowed: one rolling law or more");
  auto check_model = [&w](const std::string& m) {
    const ModelEntry e = parse_model(m);
    if (!RollingLaws::contains(e.law))
      throw std::invalid_argument(w + ": unknown model '" + m + "'; valid rolling laws: " + RollingLaws::names_joined() +
                                  " (a law with the switch use_elastic_force may be given as NAME+elastic_force)");
    if (e.elastic_force) {
      bool has = false;
      for (const auto& f : RollingLaws::params_of(e.law)) has = has || f.name == "use_elastic_force";
      if (!has)
        throw std::invalid_argument(w + ": model '" + m + "': law '" + e.law +
                                    "' has no switch use_elastic_force, so '+elastic_force' is not allowed");
    }
  };
  for (const auto& m : p.models) check_model(m);
  for (std::size_t k = 0; k < p.dt_probes.size(); ++k) {
    const DtProbe& d = p.dt_probes[k];
    const std::string f = w + " dt_probes[" + std::to_string(k) + "]";
    ra::validate_fields(d, f);
    if (d.models.empty()) throw std::invalid_argument(f + ": 'models' = [] is not allowed; allowed: one rolling law or more");
    for (const auto& m : d.models) check_model(m);
  }
  if (!NormalLaws::contains(p.normal_law))
    throw std::invalid_argument(w + ": 'normal_law' = '" + p.normal_law + "' is not allowed; allowed " +
                                NormalLaws::names_joined());
  if (p.states.empty()) throw std::invalid_argument(w + ": 'states' = [] is not allowed; allowed: one initial state or more");
  for (const auto& s : p.states) ra::validate_fields(s, w + " state " + s.name);
  if (p.psds.empty()) throw std::invalid_argument(w + ": 'psds' = [] is not allowed; allowed: one size distribution or more");
  for (const auto& d : p.psds) ra::validate_fields(d, w + " psd " + d.name);
  require(p.inertial_numbers.size() >= 2, w, "inertial_numbers (count)", static_cast<double>(p.inertial_numbers.size()), ">= 2");
  for (std::size_t i = 0; i < p.inertial_numbers.size(); ++i) {
    require(p.inertial_numbers[i] > 0 && p.inertial_numbers[i] < 1, w, "inertial_numbers[" + std::to_string(i) + "]", p.inertial_numbers[i], "(0, 1)");
    if (i) require(p.inertial_numbers[i] > p.inertial_numbers[i - 1], w, "inertial_numbers[" + std::to_string(i) + "]", p.inertial_numbers[i], "ascending");
  }
  require(p.steady_from < p.strain_max, w, "steady_from", p.steady_from, "(0, strain_max)");
  require(p.rdi_bin <= p.strain_max, w, "rdi_bin", p.rdi_bin, "(0, strain_max]");
  require(p.jobs >= 1 && p.jobs <= 64, w, "jobs", p.jobs, "[1, 64]");
}

std::string CaseSpec::id() const {
  std::string s = model + "__" + state + "__" + psd + "__I" + format_number(inertial_number, 4);
  if (multi_packing) s += "__p" + std::to_string(packing);
  if (dt_fraction > 0) s += "__dt" + format_number(dt_fraction, 4);
  return s;
}

std::string CaseSpec::sample_id() const {
  return state + "_" + psd + (multi_packing ? "_p" + std::to_string(packing) : "");
}

std::vector<CaseSpec> enumerate_cases(const Preset& p) {
  std::vector<CaseSpec> out;
  const bool multi = p.n_packings > 1;
  const int fast = static_cast<int>(p.inertial_numbers.size()) - 1;
  for (const auto& m : p.models)
    for (const auto& s : p.states)
      for (const auto& d : p.psds)
        for (std::size_t r = 0; r < p.inertial_numbers.size(); ++r)
          for (int k = 0; k < p.n_packings; ++k) {
            CaseSpec c{m, s.name, d.name, p.inertial_numbers[r], static_cast<int>(r), k, 0.0, multi, false};
            c.hold = p.hold_time > 0 && c.rate_index == fast;
            out.push_back(c);
          }
  for (const auto& pr : p.dt_probes)
    for (const auto& m : pr.models)
      for (const auto& s : p.states)
        for (const auto& d : p.psds)
          for (int k = 0; k < p.n_packings; ++k)
            out.push_back({m, s.name, d.name, pr.inertial_number, -1, k, pr.dt_fraction, multi, p.hold_time > 0});
  return out;
}

const SizeDistribution& psd_of(const Preset& p, const std::string& name) {
  for (const auto& d : p.psds)
    if (d.name == name) return d;
  throw std::invalid_argument("sweep plan: no size distribution named '" + name + "'");
}

const InitialState& state_of(const Preset& p, const std::string& name) {
  for (const auto& s : p.states)
    if (s.name == name) return s;
  throw std::invalid_argument("sweep plan: no initial state named '" + name + "'");
}

double shear_rate(const Preset& p, const SizeDistribution& d, double inertial_number) {
  // I = γ̇ d̄ sqrt(ρ/P)  ⇒  γ̇ = I sqrt(P/ρ)/d̄
  return inertial_number * std::sqrt(p.pressure / p.density) / d.mean_diameter();
}

double estimated_steps(const Preset& p, const CaseSpec& c) {
  const SizeDistribution& d = psd_of(p, c.psd);
  const double k_n = p.stiffness_level * p.pressure;
  // t_c = π sqrt(m_min/k_n), m_min = ρ π r_min² (unit depth)
  const double t_c = kPi * std::sqrt(p.density * kPi * d.r_min * d.r_min / k_n);
  const double f = c.dt_fraction > 0 ? c.dt_fraction : p.dt_fraction;
  return p.strain_max / (shear_rate(p, d, c.inertial_number) * f * t_c) + (c.hold ? p.hold_time / f : 0.0);
}

// The strength target of the comparison (traits.hpp): two particles of the mean radius R̄ in
// contact (R* = R̄/2, levers a = R̄, the force scale P d̄^(dim−1) of the solver's stiffness
// estimate), maximum rolling torque μ_r R* F_n, angular stiffness kr_over_kn k_n R*² for the laws
// whose stiffness is free, rolling dashpots off (the comparison is of the elastic–plastic part),
// and for viscous laws the torque M_m reached at half the slowest shear rate of the preset (the
// mean spin of a particle in simple shear is γ̇/2). Every law converts that to its own
// parameters (its header's with_strength): the sweep names no law.
std::map<std::string, double> rolling_params(const Preset& p, const std::string& entry, double k_n, double mean_radius) {
  const ModelEntry e = parse_model(entry);
  StrengthTarget t;
  t.mu_r = p.mu_r;
  t.k_r = p.kr_over_kn * k_n;
  t.zeta = 0.0;
  t.mu = p.mu;
  t.k_t = p.kt_over_kn * k_n;
  const double d = 2.0 * mean_radius;
  const double I_min = p.inertial_numbers.empty() ? 0.0 : p.inertial_numbers.front();
  t.omega_c = 0.5 * I_min * std::sqrt(p.pressure / p.density) / d;
  ReferenceContact& c = t.contact;
  c.R_i = c.R_j = c.a_i = mean_radius;
  c.R_star = 0.5 * mean_radius;
  c.F_n = p.pressure * std::pow(d, p.dimension - 1);
  c.k_n = k_n;
  c.delta = c.F_n / k_n;
  // two equal bodies: I_r = ½ (I + m R̄²), I = ½ m R̄² (disk, unit depth) or ⅖ m R̄² (sphere)
  const double m = p.dimension == 2 ? p.density * M_PI * mean_radius * mean_radius
                                    : p.density * 4.0 / 3.0 * M_PI * mean_radius * mean_radius * mean_radius;
  c.I_r = 0.5 * ((p.dimension == 2 ? 0.5 : 0.4) + 1.0) * m * mean_radius * mean_radius;
  c.dimension = p.dimension;
  std::map<std::string, double> out = RollingLaws::params_for_strength(e.law, t);
  if (e.elastic_force) out.at("use_elastic_force") = 1.0;
  return out;
}

std::string plan_json(const Preset& p) { return ra::fields_to_json<Preset, json>(p).dump(2) + "\n"; }

}  // namespace rollbench::sweep
