// rollbench — the engine verdict table and files (engines.hpp): rows = engine law, columns =
// protocols, each cell the engine law's headline verdict beside rollbench's own counterpart's.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "internal.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/verification/engines.hpp"

namespace rollbench::verification {
namespace {

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

// worst verdict of a (row, protocol): fail > pass > info
std::string worse(const std::string& a, const std::string& b) {
  auto rank = [](const std::string& v) { return v == "fail" ? 2 : v == "pass" ? 1 : v == "info" ? 0 : -1; };
  return rank(b) > rank(a) ? b : a;
}

struct Table {
  std::vector<std::string> rows;  // "engine keyword"
  std::map<std::string, std::string> counterpart;
  std::map<std::pair<std::string, std::string>, std::string> engine_cell, own_cell;
  std::map<std::string, std::string> mapping;
};

Table make_table(const std::vector<VerdictRecord>& rec, const std::vector<VerdictRecord>& own) {
  Table t;
  for (const auto& r : rec) {
    const std::string row = r.engine + " " + r.engine_law;
    if (!t.counterpart.count(row)) {
      t.rows.push_back(row);
      t.counterpart[row] = r.law;
      const auto m = r.note.find("| mapping: ");
      if (m != std::string::npos) t.mapping[row] = r.note.substr(m + 11);
    }
    auto& c = t.engine_cell[{row, r.protocol}];
    c = worse(c, r.verdict);
  }
  for (const auto& row : t.rows)
    for (const auto& o : own)
      if (o.engine.empty() && o.law == t.counterpart[row]) {
        auto& c = t.own_cell[{row, o.protocol}];
        c = worse(c, o.verdict);
      }
  return t;
}

std::string cell(const Table& t, const std::string& row, const std::string& p) {
  auto e = t.engine_cell.find({row, p});
  auto o = t.own_cell.find({row, p});
  return (e == t.engine_cell.end() ? std::string("-") : e->second) + " / " +
         (o == t.own_cell.end() ? std::string("-") : o->second);
}

}  // namespace

std::string format_engine_table(const std::vector<VerdictRecord>& rec) {
  const Table t = make_table(rec, {});
  std::ostringstream o;
  o << "engine law (rollbench counterpart)";
  for (const auto& p : engine_protocol_names()) o << " | " << p;
  o << "\n";
  for (const auto& row : t.rows) {
    o << row << " (" << t.counterpart.at(row) << ")";
    for (const auto& p : engine_protocol_names()) {
      auto e = t.engine_cell.find({row, p});
      o << " | " << (e == t.engine_cell.end() ? "-" : e->second);
    }
    o << "\n";
  }
  return o.str();
}

std::vector<std::string> write_engine_outputs(const std::vector<VerdictRecord>& rec, const std::vector<VerdictRecord>& own,
                                              const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> written;
  const Table t = make_table(rec, own);
  nlohmann::json j = nlohmann::json::array();
  auto num = [](double v) -> nlohmann::json { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  for (const auto& r : rec)
    j.push_back({{"engine", r.engine}, {"engine_law", r.engine_law}, {"law", r.law}, {"kind", r.kind},
                 {"protocol", r.protocol}, {"figure", r.figure}, {"value", num(r.value)}, {"reference", num(r.reference)},
                 {"error", num(r.error)}, {"unit", r.unit}, {"verdict", r.verdict}, {"expected", r.expected},
                 {"headline", r.headline}, {"note", r.note}});
  write_file_atomic(out_dir + "/verdicts_engines.json", j.dump(1) + "\n");
  written.push_back(out_dir + "/verdicts_engines.json");
  std::ostringstream c;
  c << "engine,engine_law,law,kind,protocol,figure,value,reference,error,unit,verdict,expected,headline,note\n";
  for (const auto& r : rec)
    c << r.engine << "," << csv(r.engine_law) << "," << csv(r.law) << "," << r.kind << "," << r.protocol << ","
      << csv(r.figure) << "," << fmt(r.value, 10) << "," << fmt(r.reference, 10) << "," << fmt(r.error, 10) << ","
      << csv(r.unit) << "," << r.verdict << "," << r.expected << "," << (r.headline ? 1 : 0) << "," << csv(r.note) << "\n";
  write_file_atomic(out_dir + "/verdicts_engines.csv", c.str());
  written.push_back(out_dir + "/verdicts_engines.csv");
  std::ostringstream md;
  md << "# rollbench verify --engine: the battery against the engines' rolling laws\n\n"
        "Rows: engine laws; columns: protocols. A cell is `engine / rollbench`: the engine law's worst verdict, then\n"
        "that of rollbench's own counterpart law (the law whose trait `engine_counterparts` names the engine law),\n"
        "from the battery's run of the same protocol (`-`: not run). Figures and closed forms are the battery's.\n\n";
  md << "| engine law | rollbench counterpart |";
  for (const auto& p : engine_protocol_names()) md << " " << p << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < engine_protocol_names().size(); ++k) md << "---|";
  md << "\n";
  for (const auto& row : t.rows) {
    md << "| " << row << " | " << t.counterpart.at(row) << " |";
    for (const auto& p : engine_protocol_names()) md << " " << cell(t, row, p) << " |";
    md << "\n";
  }
  md << "\n## Parameter mapping (rollbench counterpart → engine keywords)\n\n";
  for (const auto& row : t.rows) md << "- **" << row << "**: " << (t.mapping.count(row) ? t.mapping.at(row) : "-") << "\n";
  md << "\n## Every record\n\n| engine law | protocol | figure | value | reference | error | unit | verdict | note |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rec) {
    std::string note = r.note.substr(0, r.note.find(" | mapping: "));
    for (auto& ch : note)
      if (ch == '|') ch = '/';
    md << "| " << r.engine << " " << r.engine_law << " | " << r.protocol << " | " << r.figure << " | " << fmt(r.value, 6)
       << " | " << fmt(r.reference, 6) << " | " << fmt(r.error, 3) << " | " << r.unit << " | " << r.verdict << " | " << note
       << " |\n";
  }
  write_file_atomic(out_dir + "/verdicts_engines.md", md.str());
  written.push_back(out_dir + "/verdicts_engines.md");
  return written;
}

}  // namespace rollbench::verification
