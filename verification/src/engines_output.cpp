// rollbench — the engine verdict table and files (engines.hpp): rows = engine law, columns =
// protocols, each cell the engine law's headline verdict beside rollbench's own counterpart's.
#include <cmath>
#include <cstdlib>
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
        // the engine's hysteresis is a pair in gears: the battery's sphere–sphere loop
        auto& c = t.own_cell[{row, o.protocol == "hysteresis_ss" ? "hysteresis" : o.protocol}];
        if (o.protocol == "hysteresis") continue;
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
        "from the battery's run of the same protocol (`-`: not run; for `hysteresis`, the battery's sphere–sphere\n"
        "loops `hysteresis_ss`, the engine's being a pair in gears). Figures and closed forms are the battery's.\n\n";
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
  // plots: engine and rollbench curves on the same axes (gnuplot, when installed)
  namespace fs = std::filesystem;
  const std::string cu = out_dir + "/curves", own_cu = out_dir + "/curves_rollbench";
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    written.push_back("(gnuplot not found: engine plots skipped)");
    return written;
  }
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size 1600,900 font ',9' noenhanced\nset key top right\n";
  std::vector<std::string> outs;
  for (const char* kind : {"loop", "slide"}) {
    std::vector<std::pair<std::string, std::string>> panels;  // engine file, rollbench file
    for (const auto& row : t.rows) {
      const auto sp = row.find(' ');
      const std::string engine = row.substr(0, sp), kw = row.substr(sp + 1);
      const std::string model = kw.substr(kw.rfind(' ') + 1);
      const std::string ef = cu + "/engine_" + kind + "_" + engine + "_" + model + ".csv";
      const std::string law = t.counterpart.at(row);
      const std::string of = std::string(kind) == "loop" ? own_cu + "/hysteresis_ss_" + law + "_equal_gears.csv"
                                                         : own_cu + "/ball_" + law + ".csv";
      if (fs::exists(ef)) panels.push_back({ef, fs::exists(of) ? of : ""});
    }
    if (panels.empty()) continue;
    const std::string png = out_dir + "/engines_" + kind + ".png";
    outs.push_back(png);
    gp << "set output '" << png << "'\nset multiplot layout 1," << panels.size() << " title '"
       << (std::string(kind) == "loop" ? "pair in gears: torque conjugate to theta_rel vs theta_rel, cycle 2 (engine, rollbench hysteresis_ss)"
                                       : "ball launched sliding: v vs t (engine, rollbench, closed form)")
       << "'\n";
    for (const auto& [ef, of] : panels) {
      const std::string name = fs::path(ef).stem().string();
      gp << "set title '" << name << "'\n";
      if (std::string(kind) == "loop") {
        gp << "set xlabel 'theta_rel (rad)'\nset ylabel 'M (N m)'\nplot '" << ef << "' using 1:2 with lines lw 2 title 'engine'";
        if (!of.empty()) gp << ", '" << of << "' using 1:2 with lines dt 2 lw 2 lc 'black' title 'rollbench'";
      } else {
        gp << "set xlabel 't (s)'\nset ylabel 'v (m/s)'\nplot '" << ef << "' using 1:2 with lines lw 2 title 'engine'";
        if (!of.empty())
          gp << ", '" << of << "' using 1:2 with lines dt 2 lw 2 lc 'black' title 'rollbench', '' using 1:4 with lines dt 3 lc 'red' title 'closed form'";
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  if (outs.empty()) return written;
  const std::string script = out_dir + "/plots_engines.gnuplot";
  write_file_atomic(script, gp.str());
  const std::string cmd = "gnuplot '" + script + "' >'" + out_dir + "/plots_engines.log' 2>&1";
  if (std::system(cmd.c_str()) == 0) written.insert(written.end(), outs.begin(), outs.end());
  else written.push_back("(gnuplot failed: see " + out_dir + "/plots_engines.log)");
  return written;
}

}  // namespace rollbench::verification
