// rollbench — the battery's dispatch (every law × every protocol) and its outputs.
#include "rollbench/verification/battery.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::verification {

const std::vector<std::string>& protocol_names() {
  static const std::vector<std::string> names{
      "objectivity", "discrimination", "rate_kinematic", "rate_dynamic", "hysteresis", "normal_cycling",
      "swap",        "unit_scaling",   "lever_arm",      "ball_stop",    "ball_slide_roll", "viscous_decay",
      "incline_hold", "chatter",       "convergence",    "energy",
      "hysteresis_ss", "energy_ss",    "incline_hold_ss", "chatter_ss", "free_pair_ss"};
  return names;
}

std::vector<std::string> law_names() {
  std::vector<std::string> out = RollingLaws::names();
  for (const auto& n : TwistingLaws::names())
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
enum class Group { pair, cycle, ball, both, ss };
Group group_of(const std::string& p) {
  if (p == "objectivity" || p == "discrimination" || p == "swap" || p == "unit_scaling" || p == "lever_arm")
    return Group::pair;
  if (p == "rate_kinematic" || p == "rate_dynamic" || p == "hysteresis" || p == "normal_cycling") return Group::cycle;
  if (p == "energy") return Group::both;
  if (p.size() > 3 && p.compare(p.size() - 3, 3, "_ss") == 0) return Group::ss;
  return Group::ball;
}
}  // namespace

namespace {
void run_law(const LawCase& lc, const std::vector<std::string>& protocols, const CurveWriter& cw,
             std::vector<VerdictRecord>& out) {
  for (const auto& p : protocols) {
    Recorder rec{&lc, p, &out};
    if (!lc.build_error.empty()) {
      rec.add("law construction", NAN, NAN, NAN, "", "fail", "harness: the table's parameters were rejected: " + lc.build_error,
              true);
      continue;
    }
    try {
      switch (group_of(p)) {
        case Group::pair: run_pair_protocol(p, lc, cw, out); break;
        case Group::cycle: run_cycle_protocol(p, lc, cw, out); break;
        case Group::ball: run_ball_protocol(p, lc, cw, out); break;
        case Group::both:
          run_cycle_protocol(p, lc, cw, out);
          run_ball_protocol(p, lc, cw, out);
          break;
        case Group::ss: run_ss_protocol(p, lc, cw, out); break;
      }
    } catch (const std::exception& e) {
      rec.add("protocol error", NAN, NAN, NAN, "", "fail", std::string("harness: ") + e.what(), true);
    }
  }
}
}  // namespace

UserContact user_contact(const UserCase& u, const LawCase& lc) {
  UserContact c;
  c.ref = user_reference(u);
  {
    const ReferenceScope scope(c.ref);
    c.probe = probe_law(lc);
  }
  if (lc.kind == LawKind::rolling && std::isfinite(c.probe.M_max) && c.probe.M_max > 0) {
    c.ref.mu_r = c.probe.M_max / (c.ref.a() * c.ref.F_n());
    c.mu_r_measured = true;
    const ReferenceScope scope(c.ref);
    c.probe = probe_law(lc);
  }
  return c;
}

std::string describe_user_contact(const UserCase& u) {
  const LawCase lc = build_user_case(u);
  const UserContact c = user_contact(u, lc);
  const Reference& r = c.ref;
  std::ostringstream o;
  const auto f = [](double v) { return format_number(v, 4); };
  o << "user case " << u.source << ": " << u.kind << " law '" << u.law << "'";
  for (const auto& [k, v] : u.params) o << (k == u.params.begin()->first ? " (" : ", ") << k << " = " << f(v);
  o << (u.params.empty() ? " (its defaults)" : ")") << "\n";
  o << "  sphere R = " << f(r.R) << " m, rho = " << f(r.rho) << " kg/m^3, m = " << f(r.mass()) << " kg on a wall; k_n = " << f(r.k_n)
    << " N/m, e = " << f(r.e) << ", k_t = " << f(r.k_t()) << " N/m, mu = " << f(r.mu) << ", g = " << f(r.g) << " m/s^2\n";
  o << "  static overlap m g/k_n = " << f(r.delta0() / r.R) << " R, lever a = R - delta0 = " << f(r.a()) << " m, F_n = " << f(r.F_n())
    << " N, t_c = " << f(r.t_contact()) << " s, ball runs at dt = " << f(r.ball_dt()) << " s = t_c/" << f(r.t_contact() / r.ball_dt())
    << ", v0 = " << f(r.v0) << " m/s\n";
  if (c.mu_r_measured)
    o << "  the law's maximum torque at the wall M_max = " << f(c.probe.M_max) << " N*m: effective mu_r = M_max/(a F_n) = " << f(r.mu_r)
      << " (the closed forms use it)\n";
  else
    o << "  the law has no finite torque limit here: the closed forms that need mu_r use the nominal " << f(r.mu_r) << "\n";
  if (c.probe.k_ang > 0) o << "  initial angular stiffness " << f(c.probe.k_ang) << " N*m/rad\n";
  return o.str();
}

std::vector<VerdictRecord> run_battery(const BatteryOptions& options) {
  const auto all_laws = law_names();
  for (const auto& n : options.laws)
    if (std::find(all_laws.begin(), all_laws.end(), n) == all_laws.end())
      throw std::invalid_argument("unknown law '" + n + "'; valid: " + join(all_laws));
  for (const auto& p : options.protocols)
    if (std::find(protocol_names().begin(), protocol_names().end(), p) == protocol_names().end())
      throw std::invalid_argument("unknown protocol '" + p + "'; valid: " + join(protocol_names()));
  const std::vector<std::string>& protocols = options.protocols.empty() ? protocol_names() : options.protocols;
  const CurveWriter cw(options.curve_dir.empty() ? "" : options.curve_dir);
  std::vector<VerdictRecord> out;
  if (options.user) {
    // the user's law alone, on the user's contact (the A2 kinematics table is law-independent: not rerun)
    if (!options.laws.empty())
      throw std::invalid_argument("a user parameter file names its own law ('" + options.user->law + "'); do not give laws as well");
    const LawCase lc = build_user_case(*options.user);
    const ReferenceScope scope(user_contact(*options.user, lc).ref);
    run_law(lc, protocols, cw, out);
    return out;
  }
  if (std::find(protocols.begin(), protocols.end(), "discrimination") != protocols.end()) run_kinematics_table(cw, out);
  for (const LawCase& lc : build_cases(options.laws)) run_law(lc, protocols, cw, out);
  return out;
}

// ---------------------------------------------------------------------------------------------
namespace {

// The cell of one law × protocol: the headline figure and the worst verdict of its records.
struct Cell {
  const VerdictRecord* head = nullptr;
  std::string verdict;  // fail > pass > info
  std::string expected;
};

using Key = std::pair<std::string, std::string>;  // (kind/law, protocol)

std::string law_key(const VerdictRecord& r) { return r.kind == "twisting" ? r.law + " (twisting)" : r.law; }

std::map<Key, Cell> cells(const std::vector<VerdictRecord>& records, std::vector<std::string>& rows,
                          std::vector<std::string>& cols) {
  std::map<Key, Cell> m;
  for (const auto& r : records) {
    if (r.kind == "kinematics") continue;
    const std::string lk = law_key(r);
    if (std::find(rows.begin(), rows.end(), lk) == rows.end()) rows.push_back(lk);
    if (std::find(cols.begin(), cols.end(), r.protocol) == cols.end()) cols.push_back(r.protocol);
    Cell& c = m[{lk, r.protocol}];
    if (!c.head || r.headline) {
      if (!c.head || !c.head->headline) c.head = &r;
    }
    auto rank = [](const std::string& v) { return v == "fail" ? 2 : v == "pass" ? 1 : 0; };
    if (c.verdict.empty() || rank(r.verdict) > rank(c.verdict)) c.verdict = r.verdict;
    if (c.expected.empty()) c.expected = r.expected;
  }
  return m;
}

std::string cell_text(const Cell& c) {
  std::string s = c.verdict;
  if (c.head && std::isfinite(c.head->value)) s += " " + fmt(c.head->value, 3);
  if (!c.expected.empty() && c.expected != c.verdict && c.verdict != "info") s += " !";
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return o + "\"";
}

double json_number(double v) { return v; }

}  // namespace

std::string format_verdict_table(const std::vector<VerdictRecord>& records) {
  std::vector<std::string> rows, cols;
  const auto m = cells(records, rows, cols);
  std::size_t w0 = 4;
  for (const auto& r : rows) w0 = std::max(w0, r.size());
  std::ostringstream o;
  // one block per group of columns, so the table stays readable in a terminal
  const std::size_t per_block = 6;
  for (std::size_t b = 0; b < cols.size(); b += per_block) {
    std::vector<std::string> cs(cols.begin() + static_cast<long>(b),
                                cols.begin() + static_cast<long>(std::min(cols.size(), b + per_block)));
    std::vector<std::size_t> w;
    for (const auto& c : cs) {
      std::size_t wc = c.size();
      for (const auto& r : rows)
        if (auto it = m.find({r, c}); it != m.end()) wc = std::max(wc, cell_text(it->second).size());
      w.push_back(wc);
    }
    auto pad = [](std::string s, std::size_t n) { return s + std::string(n > s.size() ? n - s.size() : 0, ' '); };
    o << pad("law", w0);
    for (std::size_t k = 0; k < cs.size(); ++k) o << " | " << pad(cs[k], w[k]);
    o << "\n" << std::string(w0, '-');
    for (std::size_t k = 0; k < cs.size(); ++k) o << "-+-" << std::string(w[k], '-');
    o << "\n";
    for (const auto& r : rows) {
      o << pad(r, w0);
      for (std::size_t k = 0; k < cs.size(); ++k) {
        auto it = m.find({r, cs[k]});
        o << " | " << pad(it == m.end() ? "" : cell_text(it->second), w[k]);
      }
      o << "\n";
    }
    o << "\n";
  }
  o << "cell: verdict (worst of the protocol's records) and its headline figure; '!' marks a verdict that\n"
       "differs from docs/laws.md §6 / docs/battery.md §0 (a finding). Details: verdicts.md, verdicts.json.\n";
  return o.str();
}

std::vector<std::string> write_battery_outputs(const std::vector<VerdictRecord>& records, const std::string& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  std::vector<std::string> written;
  // JSON: a list of records
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : records) {
    auto num = [](double v) -> nlohmann::json { return std::isfinite(v) ? nlohmann::json(json_number(v)) : nlohmann::json(); };
    j.push_back({{"law", r.law}, {"kind", r.kind}, {"protocol", r.protocol}, {"figure", r.figure}, {"value", num(r.value)},
                 {"reference", num(r.reference)}, {"error", num(r.error)}, {"unit", r.unit}, {"verdict", r.verdict},
                 {"expected", r.expected}, {"headline", r.headline}, {"note", r.note}});
  }
  write_file_atomic(out_dir + "/verdicts.json", j.dump(1) + "\n");
  written.push_back(out_dir + "/verdicts.json");
  // CSV
  std::ostringstream c;
  c << "law,kind,protocol,figure,value,reference,error,unit,verdict,expected,headline,note\n";
  for (const auto& r : records)
    c << csv_field(r.law) << "," << r.kind << "," << r.protocol << "," << csv_field(r.figure) << "," << fmt(r.value, 10)
      << "," << fmt(r.reference, 10) << "," << fmt(r.error, 10) << "," << csv_field(r.unit) << "," << r.verdict << ","
      << r.expected << "," << (r.headline ? 1 : 0) << "," << csv_field(r.note) << "\n";
  write_file_atomic(out_dir + "/verdicts.csv", c.str());
  written.push_back(out_dir + "/verdicts.csv");
  // Markdown: the table, the findings, then every record
  std::ostringstream md;
  md << "# rollbench verify: single-contact verification battery\n\n";
  md << "Verdicts per law and protocol (docs/battery.md §A-C). A cell is the worst verdict of the protocol's\n"
        "records and its headline figure; `!` marks a verdict that differs from docs/laws.md §6 (a finding).\n\n```\n"
     << format_verdict_table(records) << "```\n\n## Findings (verdict differs from the expectation)\n\n";
  bool any = false;
  {
    std::vector<std::string> rows, cols;
    const auto m = cells(records, rows, cols);
    for (const auto& row : rows)
      for (const auto& col : cols) {
        auto it = m.find({row, col});
        if (it == m.end()) continue;
        const Cell& cell = it->second;
        if (cell.expected.empty() || cell.verdict == "info" || cell.verdict == cell.expected) continue;
        md << "- **" << row << " / " << col << "**: measured " << cell.verdict << ", expected " << cell.expected << ".";
        for (const auto& r : records)
          if (law_key(r) == row && r.protocol == col && r.verdict == cell.verdict && (cell.verdict == "fail" || r.headline))
            md << " " << r.figure << " = " << fmt(r.value, 4) << " (" << r.note << ").";
        md << "\n";
        any = true;
      }
  }
  if (!any) md << "none\n";
  md << "\n## All records\n\n| law | protocol | figure | value | reference | error | unit | verdict | expected | note |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  auto esc = [](std::string s) {
    for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
    return s;
  };
  for (const auto& r : records)
    md << "| " << law_key(r) << " | " << r.protocol << " | " << esc(r.figure) << " | " << fmt(r.value, 6) << " | "
       << fmt(r.reference, 6) << " | " << fmt(r.error, 3) << " | " << r.unit << " | " << r.verdict << " | " << r.expected
       << " | " << esc(r.note) << " |\n";
  write_file_atomic(out_dir + "/verdicts.md", md.str());
  written.push_back(out_dir + "/verdicts.md");

  // Plots from the curve CSVs, when gnuplot is installed.
  const std::string curves = out_dir + "/curves";
  if (!fs::exists(curves)) return written;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    written.push_back("(gnuplot not found: plots skipped, CSVs in " + curves + ")");
    return written;
  }
  std::vector<std::string> hyst, rate, ball, hyst_ss, chatter_ss;
  for (const auto& e : fs::directory_iterator(curves)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("hysteresis_ss_", 0) == 0) hyst_ss.push_back(f);
    else if (f.rfind("chatter_ss_", 0) == 0) chatter_ss.push_back(f);
    else if (f.rfind("hysteresis_", 0) == 0) hyst.push_back(f);
    else if (f.rfind("rate_kinematic_", 0) == 0 || f.rfind("rate_dynamic_", 0) == 0) rate.push_back(f);
    else if (f.rfind("ball_", 0) == 0) ball.push_back(f);
  }
  std::sort(hyst.begin(), hyst.end());
  std::sort(rate.begin(), rate.end());
  std::sort(ball.begin(), ball.end());
  std::sort(hyst_ss.begin(), hyst_ss.end());
  std::sort(chatter_ss.begin(), chatter_ss.end());
  auto title = [](std::string f) {
    f = f.substr(0, f.size() - 4);
    for (auto& ch : f)
      if (ch == '_') ch = ' ';
    return f;
  };
  auto grid = [](std::size_t n) {
    std::size_t cols = 1;
    while (cols * cols < n) ++cols;
    return std::pair<std::size_t, std::size_t>{(n + cols - 1) / std::max<std::size_t>(cols, 1), cols};
  };
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size 1600,1200 font ',9' noenhanced\nset key off\nset key autotitle columnheader\n";
  if (!hyst.empty()) {
    const auto [r, cc] = grid(hyst.size());
    gp << "set output '" << out_dir << "/hysteresis_loops.png'\nset multiplot layout " << r << "," << cc
       << " title 'cyclic rolling hysteresis: torque on i vs relative rotation (cycle 2)'\n";
    for (const auto& f : hyst)
      gp << "set title '" << title(f) << "'\nset xlabel 'theta (rad)'\nset ylabel 'M (N m)'\nplot '" << curves << "/" << f
         << "' using 1:2 with lines lw 2\n";
    gp << "unset multiplot\n";
  }
  if (!hyst_ss.empty()) {
    const auto [r, cc] = grid(hyst_ss.size());
    gp << "set output '" << out_dir << "/hysteresis_ss_loops.png'\nset multiplot layout " << r << "," << cc
       << " title 'sphere-sphere rolling hysteresis: torque conjugate to theta_rel, (q_i w_i + q_j w_j)/(w_i - w_j), vs "
          "theta_rel (cycle 2)'\n";
    for (const auto& f : hyst_ss)
      gp << "set title '" << title(f) << "'\nset xlabel 'theta_rel (rad)'\nset ylabel 'M (N m)'\nplot '" << curves << "/"
         << f << "' using 1:2 with lines lw 2\n";
    gp << "unset multiplot\n";
  }
  if (!chatter_ss.empty()) {
    const auto [r, cc] = grid(chatter_ss.size());
    gp << "set output '" << out_dir << "/chatter_ss.png'\nset multiplot layout " << r << "," << cc
       << " title 'sphere launched rolling from the apex of a fixed sphere: contact angle psi vs t'\n";
    for (const auto& f : chatter_ss)
      gp << "set title '" << title(f) << "'\nset xlabel 't (s)'\nset ylabel 'psi (rad)'\nplot '" << curves << "/" << f
         << "' using 1:2 with lines lw 2\n";
    gp << "unset multiplot\n";
  }
  if (!ball.empty()) {
    const auto [r, cc] = grid(ball.size());
    gp << "set output '" << out_dir << "/ball_on_plane.png'\nset key on top right\nset multiplot layout " << r << "," << cc
       << " title 'ball launched sliding: v and R*spin vs t (lines), closed form (dashed)'\n";
    for (const auto& f : ball)
      gp << "set title '" << title(f) << "'\nset xlabel 't (s)'\nset ylabel 'm/s'\nplot '" << curves << "/" << f
         << "' using 1:2 with lines lw 2 title 'v', '' using 1:3 with lines lw 2 title 'R s', "
            "'' using 1:4 with lines dt 2 lc 'black' title 'v closed', '' using 1:5 with lines dt 3 lc 'black' "
            "title 'R s closed'\n";
    gp << "unset multiplot\nset key off\n";
  }
  for (const std::string kind : {"rate_kinematic", "rate_dynamic"}) {
    std::vector<std::string> files;
    for (const auto& f : rate)
      if (f.rfind(kind + "_", 0) == 0) files.push_back(f);
    if (files.empty()) continue;
    const auto [r, cc] = grid(files.size());
    const bool kin = kind == "rate_kinematic";
    gp << "set output '" << out_dir << "/" << kind << ".png'\nset key off\nset multiplot layout " << r << "," << cc
       << " title '" << (kin ? "rate independence (kinematic): M vs imposed theta at 1, 2, 5, 10, 20, 100x the base rate"
                             : "rate independence (dynamic): theta/theta_y vs external moment M/M_max at 1-100x")
       << "'\nset xlabel '" << (kin ? "theta (rad)" : "M_ext/M_max") << "'\nset ylabel '"
       << (kin ? "M (N m)" : "theta/theta_y") << "'\n";
    for (const auto& f : files)
      gp << "set title '" << title(f) << "'\nplot for [k=2:7] '" << curves << "/" << f << "' using 1:k with lines\n";
    gp << "unset multiplot\n";
  }
  const std::string script = out_dir + "/plots.gnuplot";
  write_file_atomic(script, gp.str());
  const std::string cmd = "gnuplot '" + script + "' >'" + out_dir + "/plots.log' 2>&1";
  if (std::system(cmd.c_str()) == 0) {
    if (!hyst.empty()) written.push_back(out_dir + "/hysteresis_loops.png");
    if (!ball.empty()) written.push_back(out_dir + "/ball_on_plane.png");
    if (!hyst_ss.empty()) written.push_back(out_dir + "/hysteresis_ss_loops.png");
    if (!chatter_ss.empty()) written.push_back(out_dir + "/chatter_ss.png");
    for (const std::string kind : {"rate_kinematic", "rate_dynamic"})
      if (std::any_of(rate.begin(), rate.end(), [&](const std::string& f) { return f.rfind(kind + "_", 0) == 0; }))
        written.push_back(out_dir + "/" + kind + ".png");
  } else {
    written.push_back("(gnuplot failed: see " + out_dir + "/plots.log; tables written)");
  }
  return written;
}

}  // namespace rollbench::verification
