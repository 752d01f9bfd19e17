// `rollbench laws [NAME] [--markdown | --json]`: every law of the registry with its kind and
// source; one law with its parameters (unit, default, range), state, traits and notes; or every
// law as the README's law table (--markdown: the README's table is this output, checked by the
// ctest `readme_law_table`) or as JSON (--json: the same fields, and the parameters).
//
// A name may be qualified by its kind ("rolling:none", "twisting:none"); an unqualified name
// that exists in several kinds ("none") shows every match. An unknown name exits non-zero and
// lists the valid names. Everything shown comes from the laws' headers (LawInfo, Params::fields,
// the traits of traits.hpp) through the registry: nothing here names a law.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "rollbench/laws/registry.hpp"

namespace rollbench::app {
namespace {

std::string_view kind_label(LawKind k) {
  switch (k) {
    case LawKind::normal: return "normal";
    case LawKind::tangential: return "tangential";
    case LawKind::rolling: return "rolling";
    case LawKind::twisting: return "twisting";
  }
  return "";
}

std::string_view to_words(Objectivity o) {
  switch (o) {
    case Objectivity::always: return "objective";
    case Objectivity::equal_radii: return "objective only for equal radii";
    case Objectivity::never: return "not objective";
  }
  return "";
}
std::string_view to_words(Response r) {
  switch (r) {
    case Response::free: return "no loop";
    case Response::constant_torque: return "rectangle loop 4 M θ_a";
    case Response::viscous: return "viscous loop (∝ rate)";
    case Response::capped_viscous: return "rectangle loop with viscous corners";
    case Response::elastic_plastic: return "parallelogram loop 4 M (θ_a − θ_y)";
  }
  return "";
}
std::string_view to_key(Objectivity o) {
  switch (o) {
    case Objectivity::always: return "always";
    case Objectivity::equal_radii: return "equal_radii";
    case Objectivity::never: return "never";
  }
  return "";
}
std::string_view to_key(Response r) {
  switch (r) {
    case Response::free: return "free";
    case Response::constant_torque: return "constant_torque";
    case Response::viscous: return "viscous";
    case Response::capped_viscous: return "capped_viscous";
    case Response::elastic_plastic: return "elastic_plastic";
  }
  return "";
}

std::string expected_words(const Expectation& e) {
  return std::string(to_words(e.objective)) + "; " + (e.static_state ? "static state" : "no static state") + "; " +
         std::string(to_words(e.response)) +
         (e.passive == Passivity::always ? "" : "; not passive for unequal radii");
}

// The traits of a rolling or twisting law (empty for the normal and tangential laws).
template <class Law>
std::optional<LawTraitsView> traits_view() {
  if constexpr (TorqueLawTraits<Law>)
    return traits_view_of<Law>();
  else
    return std::nullopt;
}

// Every law of every kind, in registry order: f(info, traits, params).
template <class F, class... L>
void each_of(std::variant<L...>*, F& f) {
  (f(L::info, traits_view<L>(), describe_params<L>(), on_fast_list<L>), ...);
}
template <class F>
void each_law(F&& f) {
  each_of(static_cast<NormalLaw*>(nullptr), f);
  each_of(static_cast<TangentialLaw*>(nullptr), f);
  each_of(static_cast<RollingLaw*>(nullptr), f);
  each_of(static_cast<TwistingLaw*>(nullptr), f);
}

std::string md_cell(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void print_markdown() {
  std::cout << "| name | kind | label | source (equations) | definition | state | expected verdicts | limit from | "
               "fast path | choices kept visible; **measured** |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
  each_law([](const LawInfo& info, const std::optional<LawTraitsView>& t, const std::vector<ParamDescription>&,
              bool fast) {
    std::cout << "| `" << info.name << "` | " << kind_label(info.kind) << " | " << (t ? t->label : "") << " | "
              << md_cell(info.source) << " | " << md_cell(info.equation) << " | " << md_cell(info.state) << " | "
              << (t ? md_cell(expected_words(t->expected)) : "—") << " | "
              << (t ? md_cell(to_string(t->limit_force)) : "—") << " | " << (fast ? "yes" : "no") << " | "
              << md_cell(info.notes) << " |\n";
  });
}

void print_json() {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  each_law([&](const LawInfo& info, const std::optional<LawTraitsView>& t, const std::vector<ParamDescription>& params,
               bool fast) {
    nlohmann::ordered_json j;
    j["name"] = info.name;
    j["kind"] = kind_label(info.kind);
    j["title"] = info.title;
    j["source"] = info.source;
    j["equation"] = info.equation;
    j["state"] = info.state;
    j["notes"] = info.notes;
    j["fast_path"] = fast;
    if (t) {
      j["label"] = t->label;
      j["expected"] = {{"objective", to_key(t->expected.objective)},
                       {"static_state", t->expected.static_state},
                       {"response", to_key(t->expected.response)},
                       {"passive", t->expected.passive == Passivity::always ? "always" : "not_for_unequal_pairs"}};
      j["limit_force"] = to_string(t->limit_force);
    }
    if (info.kind == LawKind::rolling || info.kind == LawKind::twisting) {
      j["engine_counterparts"] = nlohmann::ordered_json::array();
      const auto add = [&](const auto& list) {
        for (const auto& c : list)
          if (c.law == info.name) j["engine_counterparts"].push_back({{"engine", c.engine}, {"keyword", c.keyword}});
      };
      if (info.kind == LawKind::rolling) add(RollingLaws::engine_counterparts());
      else add(TwistingLaws::engine_counterparts());
    }
    j["params"] = nlohmann::ordered_json::array();
    for (const auto& p : params)
      j["params"].push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.default_value}, {"range", p.range}, {"doc", p.doc}});
    all.push_back(j);
  });
  std::cout << all.dump(2) << "\n";
}

// Show `name` if this catalogue has it and `kind` is empty or matches.
bool show_one(const std::string& kind, const std::string& name) {
  bool shown = false;
  each_law([&](const LawInfo& info, const std::optional<LawTraitsView>& t, const std::vector<ParamDescription>& params,
               bool fast) {
    if (info.name != name || (!kind.empty() && kind_label(info.kind) != kind)) return;
    shown = true;
    std::cout << info.name << " (" << kind_label(info.kind) << "): " << info.title << "\n"
              << "  source:    " << info.source << "\n"
              << "  equation:  " << info.equation << "\n"
              << "  state:     " << info.state << "\n";
    if (t) {
      if (!t->label.empty()) std::cout << "  label:     " << t->label << " (seed 000)\n";
      std::cout << "  expected:  " << expected_words(t->expected) << "\n"
                << "  limit:     " << to_string(t->limit_force) << " normal force\n";
    }
    std::cout << "  fast path: " << (fast ? "yes" : "no") << "\n";
    if (!info.notes.empty()) std::cout << "  notes:     " << info.notes << "\n";
    std::cout << "  parameters:" << (params.empty() ? " none" : "") << "\n";
    for (const auto& p : params)
      std::cout << "    " << std::left << std::setw(22) << p.name << std::setw(10) << p.unit << " default "
                << std::setw(10) << format_number(p.default_value) << " range " << std::setw(14) << p.range << " "
                << p.doc << "\n";
  });
  return shown;
}

std::string qualified_names() {
  std::string s;
  each_law([&](const LawInfo& info, const auto&, const auto&, bool) {
    s += (s.empty() ? "" : ", ") + std::string(kind_label(info.kind)) + ":" + std::string(info.name);
  });
  return s;
}

}  // namespace

void add_laws_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("laws", "list every contact law, or show one with its parameters, state and traits");
  static std::string name;
  static bool markdown = false, json = false;
  cmd->add_option("name", name, "law to show, e.g. " + RollingLaws::name_with_label("M5") + ", or kind:name (rolling:none, twisting:none)");
  auto* md = cmd->add_flag("--markdown", markdown, "every law as the README's law table (Markdown)");
  cmd->add_flag("--json", json, "every law with its parameters and traits as JSON")->excludes(md);
  cmd->callback([] {
    if (markdown || json) {
      if (!name.empty()) throw CLI::ValidationError("name", "--markdown and --json list every law; give no name");
      markdown ? print_markdown() : print_json();
      return;
    }
    if (name.empty()) {
      std::cout << "rollbench laws (rollbench laws NAME for parameters, state and traits):\n"
                << "  " << std::left << std::setw(12) << "kind" << std::setw(30) << "name" << "source\n";
      each_law([](const LawInfo& info, const auto&, const auto&, bool) {
        std::cout << "  " << std::left << std::setw(12) << kind_label(info.kind) << std::setw(30) << info.name
                  << info.source << "\n";
      });
      return;
    }
    std::string kind, law = name;
    if (const auto colon = name.find(':'); colon != std::string::npos) {
      kind = name.substr(0, colon);
      law = name.substr(colon + 1);
    }
    int found = 0;
    for (const char* k : {"normal", "tangential", "rolling", "twisting"})
      if (kind.empty() || kind == k) found += show_one(k, law) ? 1 : 0;
    if (found > 1)
      std::cout << "('" << law << "' exists in " << found << " kinds; qualify it as kind:" << law << ")\n";
    if (found == 0) throw CLI::ValidationError("law", "unknown law '" + name + "'; valid: " + qualified_names());
  });
}

}  // namespace rollbench::app
