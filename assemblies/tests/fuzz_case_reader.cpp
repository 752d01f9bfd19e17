// rollbench case-reader fuzzer: mutated case files and sweep presets through the JSON readers of
// `rollbench run` and `rollbench sweep` (case_config_from_json, prep_config_from_json,
// model_spec_from_json, preset_from_json).
//
// Start: two valid documents, a case file {"prepare": to_json(PrepConfig{}), "case":
// to_json(CaseConfig{...})} and the decisive preset; iterations alternate between them.
// Each iteration applies 1–3 mutations at random places of the tree (a value replaced by a value
// of another type or an extreme one: ±1e308, 4294967496, 2.7, −1, 1e-300, "", "two", [],
// {}, null, true; a key removed; an unknown key added; a key renamed by one letter; a law name
// replaced), or, in one iteration out of eight, one byte of the serialised text changed and the
// text parsed again. What it asserts (a violation is a finding, and the exit code is 1):
//   - the readers either return or throw an input error (std::invalid_argument: InputError,
//     ParameterError, the preset reader's errors) — never another exception
//     (a raw JSON library error, std::out_of_range, std::bad_alloc), never a crash (the
//     sanitizer build catches undefined behaviour and bad memory accesses);
//   - an error names the key that was changed (quoted, or as a whole word: "case.model: ...",
//     "r_max >= r_min = ..."), or the key of a changed array element, or the new text of a
//     changed string value; not checked for a changed byte;
//   - a document that is accepted validates (`validate()`), and writing it and reading it back
//     gives the same document (the readers keep nothing out of range and lose nothing).
//
// usage: fuzz_case_reader [--iterations N] [--seed S]
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fields.hpp"
#include "rollbench/assemblies/json_config.hpp"
#include "rollbench/sweep/plan.hpp"

namespace {

namespace ra = rollbench::assemblies;
using json = nlohmann::json;
using Rng = std::mt19937_64;

std::size_t pick(Rng& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

json odd_value(Rng& rng) {
  static const std::vector<json> values = {1e308, -1e308, 4294967496.0, 4294967496, 2.7, -1, 0, -0.0, 1e-300,
                                           9007199254740993ULL, -9223372036854775807LL, "", "two", "1e3", "nan",
                                           json::array(), json::array({1, 2}), json::object(), nullptr, true, false};
  return values[pick(rng, values.size())];
}

// Every place in the tree that holds a value: the JSON pointer of each key of every object and
// element of every array.
void places(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      out.push_back(at / k);
      places(v, at / k, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      out.push_back(at / i);
      places(j[i], at / i, out);
    }
  }
}

// The names an error about the place `p` may give: the key itself, and for an array element
// (an index) the key of the array.
std::vector<std::string> names_for(const json::json_pointer& p) {
  std::vector<std::string> names{p.back()};
  const bool index = !p.back().empty() && p.back().find_first_not_of("0123456789") == std::string::npos;
  if (index && !p.parent_pointer().empty()) names.push_back(p.parent_pointer().back());
  return names;
}

struct Mutation {
  std::vector<std::string> names;  // what an error must name (one of them); empty: not checked
  std::string what;
};

Mutation mutate(Rng& rng, json& doc) {
  std::vector<json::json_pointer> at;
  places(doc, json::json_pointer{}, at);
  const json::json_pointer p = at[pick(rng, at.size())];
  const std::string key = p.back();
  const json::json_pointer parent = p.parent_pointer();
  Mutation m{names_for(p), ""};
  const std::size_t kind = pick(rng, 10);
  if (kind < 5) {
    doc[p] = odd_value(rng);
    if (doc[p].is_string()) m.names.push_back(doc[p].get<std::string>());  // e.g. "unknown law 'two'"
    m.what = "value of " + p.to_string() + " = " + doc[p].dump();
  } else if (kind == 5 && doc[parent].is_object()) {
    doc[parent].erase(key);
    m.what = "removed " + p.to_string();
  } else if (kind == 6 && doc[parent].is_object()) {
    const std::string unknown = key + "_x";
    doc[parent][unknown] = 1;
    m.names = {unknown};
    m.what = "added " + (parent / unknown).to_string();
  } else if (kind == 7 && doc[parent].is_object()) {
    std::string renamed = key;
    renamed[pick(rng, renamed.size())] = 'q';
    if (renamed != key) {
      doc[parent][renamed] = doc[p];
      doc[parent].erase(key);
      m.names = {renamed, key};
      m.what = "renamed " + p.to_string() + " to " + renamed;
    }
  } else if (kind == 8 && doc[p].is_string()) {
    doc[p] = doc[p].get<std::string>() + "_nope";
    m.names.push_back(doc[p].get<std::string>());
    m.what = "string " + p.to_string() + " = " + doc[p].dump();
  } else {
    doc[p] = odd_value(rng);
    if (doc[p].is_string()) m.names.push_back(doc[p].get<std::string>());
    m.what = "value of " + p.to_string() + " = " + doc[p].dump();
  }
  return m;
}

struct Tally {
  long accepted = 0, refused = 0, parse_errors = 0, findings = 0;
};

void finding(Tally& t, std::uint64_t seed, long it, const std::string& what, const std::string& detail) {
  ++t.findings;
  if (t.findings <= 20)
    std::printf("FINDING (seed %llu, iteration %ld): %s\n  mutations: %s\n", static_cast<unsigned long long>(seed), it,
                detail.c_str(), what.c_str());
}

// `word` occurs in `msg` as a whole word (not inside a longer name: "r_min" is not in "r_min_x").
bool names_word(const std::string& msg, const std::string& word) {
  if (word.empty()) return false;
  const auto ident = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (std::size_t at = msg.find(word); at != std::string::npos; at = msg.find(word, at + 1)) {
    const bool left = at == 0 || !ident(msg[at - 1]);
    const bool right = at + word.size() == msg.size() || !ident(msg[at + word.size()]);
    if (left && right) return true;
  }
  return false;
}

// An error names a change: one name of one mutation is in the message (true when no mutation
// says what to name: a changed byte).
bool names_a_change(const std::vector<Mutation>& ms, const std::string& msg) {
  bool checked = false;
  for (const auto& m : ms) {
    checked = checked || !m.names.empty();
    for (const auto& n : m.names)
      if (msg.find("'" + n + "'") != std::string::npos || names_word(msg, n)) return true;
  }
  return !checked;
}

// A kind of document and its reader: `read` returns the document as the reader understood it
// (written back by the code's own to_json), or throws.
struct DocumentKind {
  const char* name;
  json base;
  json (*read)(const json& doc);
};

// A case file as `rollbench run` reads it (its prepare and case sections; the other sections
// are files, tested by robustness.sh); an accepted one also validates.
json read_case_file(const json& doc) {
  if (!doc.is_object()) throw ra::InputError("case file: not a JSON object");
  for (const auto& [k, v] : doc.items())
    if (k != "prepare" && k != "case") throw ra::InputError("case file: unknown key '" + k + "'");
  ra::PrepConfig prep;
  ra::CaseConfig cs;
  if (doc.contains("prepare")) prep = ra::prep_config_from_json(doc.at("prepare"));
  if (doc.contains("case")) cs = ra::case_config_from_json(doc.at("case"));
  prep.validate();
  cs.validate();
  return json{{"prepare", ra::to_json(prep)}, {"case", ra::to_json(cs)}};
}

// A sweep preset as `rollbench sweep --preset FILE.json` reads it.
json read_preset(const json& doc) {
  const rollbench::sweep::Preset p = rollbench::sweep::preset_from_json(doc.dump(), "preset file 'fuzz.json'");
  return ra::fields_to_json<rollbench::sweep::Preset, json>(p);
}

// Read the document, and check what comes back: an accepted document reads back to itself; a
// refused one is refused with an input error (std::invalid_argument: InputError, ParameterError
// and the preset reader's errors) that names a change.
void read_and_check(const DocumentKind& kind, const json& doc, const std::vector<Mutation>& ms, std::uint64_t seed,
                    long it, Tally& t) {
  std::string what = std::string(kind.name) + ": ";
  for (const auto& m : ms) what += (what.back() == ' ' ? "" : "; ") + m.what;
  try {
    const json again = kind.read(doc);
    ++t.accepted;
    if (kind.read(again) != again) finding(t, seed, it, what, "an accepted document does not read back to itself");
  } catch (const std::invalid_argument& e) {
    ++t.refused;
    const std::string msg = e.what();
    if (!names_a_change(ms, msg)) finding(t, seed, it, what, "error names none of the changed keys: " + msg);
  } catch (const std::exception& e) {
    finding(t, seed, it, what, std::string("an exception that is not an input error: ") + e.what());
  }
}

long parse_long(const char* flag, const char* text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) {
    std::fprintf(stderr, "fuzz_case_reader: %s = '%s' is not allowed; allowed: a whole number in [%ld, %ld]\n", flag,
                 text, lo, hi);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  long iterations = 5000;
  std::uint64_t seed = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--iterations" || arg == "--seed") && a + 1 < argc) {
      const long v = parse_long(argv[a], argv[a + 1], arg == "--seed" ? 0 : 1, 2'000'000'000L);
      if (arg == "--iterations") iterations = v;
      else seed = static_cast<std::uint64_t>(v);
      ++a;
    } else {
      std::fprintf(stderr, "fuzz_case_reader: unknown argument '%s'; usage: fuzz_case_reader [--iterations N] [--seed S]\n",
                   argv[a]);
      return 2;
    }
  }
  ra::CaseConfig base_case;
  base_case.inertial_number = 0.01;  // the default case sets no rate (exactly one of two is required)
  base_case.model.rolling = "epsd";  // a law with parameters, so that law parameters are mutated too
  base_case.model.rolling_params = {{"mu_r", 0.1}, {"c", 2.25}};
  const DocumentKind kinds[] = {
      {"case file", json{{"prepare", ra::to_json(ra::PrepConfig{})}, {"case", ra::to_json(base_case)}}, &read_case_file},
      {"preset", ra::fields_to_json<rollbench::sweep::Preset, json>(rollbench::sweep::make_preset("decisive")),
       &read_preset}};
  Tally t;
  for (const auto& kind : kinds) {
    read_and_check(kind, kind.base, {}, seed, -1, t);  // the start must be accepted
    if (t.findings > 0 || t.refused > 0) {
      std::printf("fuzz_case_reader: the valid starting %s was refused\n", kind.name);
      return 1;
    }
  }
  for (long it = 0; it < iterations; ++it) {
    Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(it));
    const DocumentKind& kind = kinds[static_cast<std::size_t>(it) % std::size(kinds)];
    json doc = kind.base;
    std::vector<Mutation> ms;
    if (pick(rng, 8) == 0) {
      // one byte of the text changed: the parser refuses it, or it is a document the readers check
      std::string text = doc.dump();
      const std::size_t at = pick(rng, text.size());
      const char was = text[at];
      text[at] = static_cast<char>(pick(rng, 95) + 32);
      try {
        doc = json::parse(text);
      } catch (const json::exception&) {
        // a syntax error or a number out of range (1e999): the readers' callers report either as
        // "... is not valid JSON (...)" naming the file (cmd_run.cpp, plan.cpp, io.cpp)
        ++t.parse_errors;
        continue;
      }
      const std::size_t from = at < 40 ? 0 : at - 40;
      ms.push_back(Mutation{{}, std::string("byte ") + std::to_string(at) + " '" + was + "' -> '" + text[at] +
                                    "' near: " + text.substr(from, 80)});
      // which key a changed byte belongs to is not tracked: the naming is not checked for it
    } else {
      const std::size_t n = 1 + pick(rng, 3);
      for (std::size_t k = 0; k < n; ++k) ms.push_back(mutate(rng, doc));
    }
    read_and_check(kind, doc, ms, seed, it, t);
  }
  std::printf("fuzz_case_reader: seed %llu, %ld iterations: %ld accepted, %ld refused with an input error, "
              "%ld refused by the JSON parser, %ld findings\n",
              static_cast<unsigned long long>(seed), iterations, t.accepted - 2, t.refused, t.parse_errors, t.findings);
  return t.findings == 0 ? 0 : 1;
}
