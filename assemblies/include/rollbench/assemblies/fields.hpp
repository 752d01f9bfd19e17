// rollbench — one list of fields per config and output type: the assemblies' vocabulary.
//
// The laws describe their parameters once, in `Params::fields()` (laws/.../params.hpp: name,
// member, unit, range, meaning), and everything else is read off that list. This header extends
// the same idea to the assembly layer's configs (PrepConfig, CaseConfig) and output rows (the
// solver's CurveRow, the sweep's curve rows): each type has `static const auto& fields()`, a list
// of FieldSpec, and from that one list come
//   - the JSON keys (reading with unknown keys rejected, writing), with type checks;
//   - the validation: finite, in range, whole numbers where the member is an integer; the error
//     names the config, the field, the value and the allowed range;
//   - the CSV header and cells of an output row, and its rows of `units.csv` (name, unit, meaning).
// A field added to a list appears in all of them; one that is not in the list is in none.
//
// Names of quantities that appear in more than one output are declared once, in `quantity::`
// below (the sweep's committed curve names: gamma, tau_over_p, solid_fraction,
// spin_over_vorticity, …); both curve rows take their names from there.
//
// Units: SI. Column names of output rows carry their unit as a lower-case suffix (`time_s`,
// `pressure_pa`, `kinetic_energy_j`); the unit field says the same in full. In 2D, stresses are
// per unit depth (N/m) and energies J per m of depth (assemblies.hpp).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/laws/params.hpp"

namespace rollbench::assemblies {

// A name with its unit and meaning, shared by every output that carries the quantity.
struct Quantity {
  std::string_view name;
  std::string_view unit;
  std::string_view doc;
};

// One element of a fixed-size array member (the stress components of a curve row).
template <class T, std::size_t N>
struct Element {
  double (T::*array)[N];
  std::size_t index;
};

// A member with its own JSON form (a list of nested records, e.g. a preset's size distributions):
// write gives its JSON, read sets it from JSON (and checks it, naming `what`); `allowed` says
// what the JSON must be, for error messages.
template <class T>
struct Custom {
  nlohmann::ordered_json (*write)(const T&);
  void (*read)(T&, const nlohmann::ordered_json&, const std::string& what);
  std::string_view allowed;
};

// The members a field may point at. std::int64_t is `long` and std::uint64_t `unsigned long`
// on the LP64 targets this builds for.
template <class T>
using MemberRef = std::variant<double T::*, int T::*, long T::*, long long T::*, unsigned long T::*, std::string T::*,
                               Boundary T::*, Control T::*, ModelSpec T::*, std::array<double, 3> T::*,
                               Element<T, 6>, Custom<T>>;

// One field: name (JSON key, CSV column), unit, meaning, member, and for numbers the allowed
// range [lo, hi] (each bound exclusive if *_open). Integer members accept whole numbers only.
template <class T>
struct FieldSpec {
  std::string_view name;
  std::string_view unit;
  std::string_view doc;
  MemberRef<T> member;
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  bool required = false;  // JSON: the key must be present (else it keeps the type's default)
};

// Shorthands, as params.hpp's for the laws.
template <class T, class M>
FieldSpec<T> field(std::string_view n, M T::*m, std::string_view unit, double lo, double hi, std::string_view doc,
                   bool lo_open = false, bool hi_open = false) {
  return {n, unit, doc, MemberRef<T>(m), lo, hi, lo_open, hi_open};
}
template <class T, class M>
FieldSpec<T> text_field(std::string_view n, M T::*m, std::string_view doc) {
  return {n, "-", doc, MemberRef<T>(m)};
}
template <class T>
FieldSpec<T> custom_field(std::string_view n, Custom<T> c, std::string_view doc) {
  return {n, "-", doc, MemberRef<T>(c)};
}
// The same field, its JSON key required.
template <class T>
FieldSpec<T> required(FieldSpec<T> f) {
  f.required = true;
  return f;
}
// An output column named by a shared quantity.
template <class T, class M>
FieldSpec<T> column(const Quantity& q, M T::*m) {
  return {q.name, q.unit, q.doc, MemberRef<T>(m)};
}
template <class T>
FieldSpec<T> column(const Quantity& q, double (T::*a)[6], std::size_t i) {
  return {q.name, q.unit, q.doc, MemberRef<T>(Element<T, 6>{a, i})};
}

namespace detail {
template <class M>
inline constexpr bool is_integer_v = std::is_integral_v<M>;
template <class M>
inline constexpr bool is_number_v = std::is_arithmetic_v<M>;
inline std::string quoted_list(const std::vector<std::string_view>& names) {
  std::string s;
  for (auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}
}  // namespace detail

template <class T>
std::string describe_range(const FieldSpec<T>& f) {
  if (const auto* c = std::get_if<Custom<T>>(&f.member)) return std::string(c->allowed);
  const auto b = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : format_number(v); };
  std::string s = (f.lo_open || std::isinf(f.lo) ? "(" : "[") + b(f.lo) + ", " + b(f.hi) +
                  (f.hi_open || std::isinf(f.hi) ? ")" : "]");
  const bool integer = std::visit(
      [](auto m) {
        using P = decltype(m);
        if constexpr (std::is_member_object_pointer_v<P>) {
          using M = std::remove_cvref_t<decltype(std::declval<T&>().*m)>;
          return detail::is_integer_v<M>;
        } else {
          return false;
        }
      },
      f.member);
  if (integer) s += ", a whole number";
  if (f.unit != "-" && !f.unit.empty()) s += " " + std::string(f.unit);
  return s;
}

// The InputError for a field's value: "<what>: '<field>' = <value> is not allowed; allowed <range>".
template <class T>
[[noreturn]] void reject(std::string_view what, const FieldSpec<T>& f, const std::string& value) {
  throw InputError(std::string(what) + ": '" + std::string(f.name) + "' = " + value + " is not allowed; allowed " +
                   describe_range(f));
}

// A number against its field's range (NaN and ±Inf are never allowed).
template <class T>
bool in_range(const FieldSpec<T>& f, double v) {
  bool ok = std::isfinite(v);
  ok = ok && (f.lo_open ? v > f.lo : v >= f.lo);
  ok = ok && (f.hi_open ? v < f.hi : v <= f.hi);
  return ok;
}
template <class T>
void check_number(std::string_view what, const FieldSpec<T>& f, double v) {
  if (!in_range(f, v)) reject(what, f, format_number(v));
}

// Every numeric field of c in its range; then the type's cross-field rules
// (`void check(std::string_view what) const`) if it has any.
template <class T>
void validate_fields(const T& c, std::string_view what) {
  for (const auto& f : T::fields()) {
    std::visit(
        [&](auto m) {
          using P = decltype(m);
          if constexpr (std::is_member_object_pointer_v<P>) {
            using M = std::remove_cvref_t<decltype(c.*m)>;
            if constexpr (detail::is_number_v<M>) check_number(what, f, static_cast<double>(c.*m));
            if constexpr (std::is_same_v<M, std::array<double, 3>>)
              for (double x : c.*m) check_number(what, f, x);
          }
        },
        f.member);
  }
  if constexpr (requires { c.check(what); }) c.check(what);
}

// The names of a type's fields, in list order (the CSV header of an output row).
template <class T>
std::vector<std::string> field_names() {
  std::vector<std::string> out;
  for (const auto& f : T::fields()) out.emplace_back(f.name);
  return out;
}

// name, unit, meaning of every field: the rows of units.csv for the type.
template <class T>
std::vector<std::vector<std::string>> units_rows() {
  std::vector<std::vector<std::string>> out;
  for (const auto& f : T::fields()) out.push_back({std::string(f.name), std::string(f.unit), std::string(f.doc)});
  return out;
}

// A numeric field's value as a double (output rows: every field is numeric).
template <class T>
double number_of(const T& r, const FieldSpec<T>& f) {
  return std::visit(
      [&](auto m) -> double {
        using P = decltype(m);
        if constexpr (std::is_same_v<P, Element<T, 6>>) {
          return (r.*(m.array))[m.index];
        } else if constexpr (std::is_same_v<P, Custom<T>>) {
          throw std::logic_error("field '" + std::string(f.name) + "' is not a number");
        } else {
          using M = std::remove_cvref_t<decltype(r.*m)>;
          if constexpr (detail::is_number_v<M>) return static_cast<double>(r.*m);
          else throw std::logic_error("field '" + std::string(f.name) + "' is not a number");
        }
      },
      f.member);
}
template <class T>
void set_number(T& r, const FieldSpec<T>& f, double v) {
  std::visit(
      [&](auto m) {
        using P = decltype(m);
        if constexpr (std::is_same_v<P, Element<T, 6>>) {
          (r.*(m.array))[m.index] = v;
        } else if constexpr (std::is_same_v<P, Custom<T>>) {
          throw std::logic_error("field '" + std::string(f.name) + "' is not a number");
        } else {
          using M = std::remove_cvref_t<decltype(r.*m)>;
          if constexpr (detail::is_number_v<M>) r.*m = static_cast<M>(v);
          else throw std::logic_error("field '" + std::string(f.name) + "' is not a number");
        }
      },
      f.member);
}

// The CSV cells of an output row, in list order: integers in full, other numbers by `fmt`.
template <class T, class Format>
std::vector<std::string> csv_cells(const T& r, Format fmt) {
  std::vector<std::string> out;
  for (const auto& f : T::fields()) {
    std::visit(
        [&](auto m) {
          using P = decltype(m);
          if constexpr (std::is_same_v<P, Element<T, 6>>) {
            out.push_back(fmt((r.*(m.array))[m.index]));
          } else if constexpr (std::is_same_v<P, Custom<T>>) {
            throw std::logic_error("field '" + std::string(f.name) + "' has no CSV form");
          } else {
            using M = std::remove_cvref_t<decltype(r.*m)>;
            if constexpr (detail::is_integer_v<M>) out.push_back(std::to_string(r.*m));
            else if constexpr (std::is_floating_point_v<M>) out.push_back(fmt(r.*m));
            else throw std::logic_error("field '" + std::string(f.name) + "' has no CSV form");
          }
        },
        f.member);
  }
  return out;
}

// Rows as CSV text: the header field_names<T>(), then one line of csv_cells per row, numbers
// with 10 significant digits.
template <class T>
std::string csv_table(const std::vector<T>& rows) {
  const auto fmt = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  std::string o;
  const auto line = [&o](const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k) o += ',';
      o += cells[k];
    }
    o += '\n';
  };
  line(field_names<T>());
  for (const auto& r : rows) line(csv_cells(r, fmt));
  return o;
}

ModelSpec model_spec_from_json(const nlohmann::json& j, const std::string& what);
nlohmann::json to_json(const ModelSpec& m);

// The JSON object of c: one key per field (J = nlohmann::ordered_json keeps the list's order).
template <class T, class J = nlohmann::json>
J fields_to_json(const T& c) {
  J j = J::object();
  for (const auto& f : T::fields()) {
    const std::string key(f.name);
    std::visit(
        [&](auto m) {
          using P = decltype(m);
          if constexpr (std::is_same_v<P, Element<T, 6>>) {
            j[key] = (c.*(m.array))[m.index];
          } else if constexpr (std::is_same_v<P, Custom<T>>) {
            if constexpr (std::is_same_v<J, nlohmann::ordered_json>) j[key] = m.write(c);
            else j[key] = J::parse(m.write(c).dump());
          } else {
            using M = std::remove_cvref_t<decltype(c.*m)>;
            if constexpr (std::is_same_v<M, Boundary> || std::is_same_v<M, Control>) j[key] = to_string(c.*m);
            else if constexpr (std::is_same_v<M, ModelSpec>) j[key] = to_json(c.*m);
            else j[key] = c.*m;
          }
        },
        f.member);
  }
  return j;
}

// c with the keys of j set (absent keys keep base's values), then validated. Unknown keys,
// wrong JSON types, non-whole numbers for integer fields and values out of range are
// InputErrors naming `what`, the field, the value and what is allowed.
template <class T, class J = nlohmann::json>
T fields_from_json(const J& j, std::string_view what, T c = T{}) {
  using json = J;
  const auto& list = T::fields();
  if (!j.is_object()) throw InputError(std::string(what) + ": expected a JSON object, got " + j.dump());
  for (const auto& [k, v] : j.items()) {
    bool known = false;
    for (const auto& f : list) known = known || f.name == k;
    if (!known) {
      std::vector<std::string_view> names;
      for (const auto& f : list) names.push_back(f.name);
      throw InputError(std::string(what) + ": unknown key '" + k + "'; valid: " + detail::quoted_list(names));
    }
  }
  for (const auto& f : list) {
    const std::string key(f.name);
    if (!j.contains(key)) {
      if (f.required) throw InputError(std::string(what) + ": '" + key + "' is missing; allowed " + describe_range(f));
      continue;
    }
    const json& v = j.at(key);
    std::visit(
        [&](auto m) {
          using P = decltype(m);
          if constexpr (std::is_same_v<P, Element<T, 6>>) {
            if (!v.is_number()) reject(what, f, v.dump());
            (c.*(m.array))[m.index] = v.template get<double>();
          } else if constexpr (std::is_same_v<P, Custom<T>>) {
            if constexpr (std::is_same_v<J, nlohmann::ordered_json>) m.read(c, v, std::string(what));
            else m.read(c, nlohmann::ordered_json::parse(v.dump()), std::string(what));
          } else {
            using M = std::remove_cvref_t<decltype(c.*m)>;
            if constexpr (std::is_same_v<M, std::string>) {
              if (!v.is_string()) throw InputError(std::string(what) + ": '" + key + "' = " + v.dump() + " is not allowed; allowed: a string");
              c.*m = v.template get<std::string>();
            } else if constexpr (std::is_same_v<M, Boundary>) {
              if (!v.is_string()) throw InputError(std::string(what) + ": '" + key + "' = " + v.dump() + " is not allowed; allowed: lees_edwards, walls");
              c.*m = boundary_from_string(v.template get<std::string>());
            } else if constexpr (std::is_same_v<M, Control>) {
              if (!v.is_string()) throw InputError(std::string(what) + ": '" + key + "' = " + v.dump() + " is not allowed; allowed: stress_servo, constant_volume");
              c.*m = control_from_string(v.template get<std::string>());
            } else if constexpr (std::is_same_v<M, ModelSpec>) {
              c.*m = model_spec_from_json(v, std::string(what) + ".model");
            } else if constexpr (std::is_same_v<M, std::array<double, 3>>) {
              if (!v.is_array() || v.size() < 1 || v.size() > 3)
                throw InputError(std::string(what) + ": '" + key + "' = " + v.dump() + " is not allowed; allowed: 1 to 3 numbers " + describe_range(f));
              for (std::size_t i = 0; i < v.size(); ++i) {
                if (!v[i].is_number()) reject(what, f, v.dump());
                check_number(what, f, v[i].template get<double>());
                (c.*m)[i] = v[i].template get<double>();
              }
            } else if constexpr (detail::is_integer_v<M>) {
              if (!v.is_number()) reject(what, f, v.dump());
              const double d = v.template get<double>();
              if (v.is_number_float() && d != std::floor(d)) reject(what, f, v.dump());
              // the value as written in the file (4294967496, not 4.29497e+09)
              if (v.is_number_unsigned() ? !in_range(f, static_cast<double>(v.template get<std::uint64_t>()))
                  : v.is_number_integer() ? !in_range(f, static_cast<double>(v.template get<std::int64_t>()))
                                          : !in_range(f, d))
                reject(what, f, v.dump());
              if (d < static_cast<double>(std::numeric_limits<M>::lowest()) || d > static_cast<double>(std::numeric_limits<M>::max()))
                reject(what, f, v.dump());
              if (v.is_number_float()) c.*m = static_cast<M>(d);
              else c.*m = v.template get<M>();
            } else {
              if (!v.is_number()) reject(what, f, v.dump());
              c.*m = v.template get<M>();
            }
          }
        },
        f.member);
  }
  validate_fields(c, what);
  return c;
}

// Quantities that more than one output carries, named once. The sweep's committed curve files
// (results/seed000) use these names.
namespace quantity {
inline constexpr Quantity step{"step", "-", "time step index"};
inline constexpr Quantity time{"time_s", "s", "simulated time since the start of shear"};
inline constexpr Quantity gamma{"gamma", "-", "shear strain"};
inline constexpr Quantity tau_over_p{"tau_over_p", "-",
                                     "shear stress ratio -sigma_xg/P (the component the boundary works against)"};
inline constexpr Quantity volumetric_strain{"volumetric_strain", "-", "ln(V/V0), positive = dilation"};
inline constexpr Quantity solid_fraction{"solid_fraction", "-", "solid volume fraction (2D: area fraction)"};
inline constexpr Quantity coordination{"coordination", "-", "Z = 2 contacts / particles"};
inline constexpr Quantity sliding_fraction{"sliding_fraction", "-", "fraction of contacts at the Coulomb limit"};
inline constexpr Quantity rolling_mobilised_fraction{
    "rolling_mobilised_fraction", "-",
    "fraction of contacts at the rolling-resistance limit (a sign law: torque kept its direction since the last step)"};
inline constexpr Quantity spin_over_vorticity{"spin_over_vorticity", "-",
                                              "mean particle spin / (gammadot/2) about the vorticity axis"};
inline constexpr Quantity pressure{"pressure_pa", "Pa", "mean normal stress tr(sigma)/dim (2D: N/m)"};
inline constexpr Quantity inertial_number_measured{"inertial_number_measured", "-",
                                                   "gammadot d_mean sqrt(rho/P) with the measured P"};
inline constexpr Quantity external_work{"external_work_j", "J", "cumulative work of the boundaries"};
inline constexpr Quantity dissipated_rolling{"dissipated_rolling_j", "J", "cumulative dissipation in the rolling law"};
inline constexpr Quantity ledger_residual{"ledger_residual", "-", "(E_kin + E_stored + E_diss - E_0 - W_ext)/scale"};
}  // namespace quantity

}  // namespace rollbench::assemblies
