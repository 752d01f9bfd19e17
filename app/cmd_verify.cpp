// `rollbench verify [--law NAME] [--protocol NAME] [--out DIR]`: the single-contact verification
// battery (docs/battery.md §A–D). Prints the law × protocol verdict table, writes verdicts.md,
// verdicts.json, verdicts.csv, the curve CSVs and the plots under DIR. Exits non-zero only on a
// harness error; a law's failed verdict is a result.
// `rollbench verify --params FILE`: the same battery for a user's law and parameters on the
// user's contact (docs/battery.md §F); DIR also gets params.json, the file as run (defaults filled).
// `rollbench verify --engine lammps|liggghts`: the battery against the engines' rolling laws
// (docs/battery.md §E); DIR gets verdicts_engines.md/csv/json and the engine runs' folders.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/verification/battery.hpp"
#include "rollbench/verification/engines.hpp"

namespace rollbench::app {

namespace {
// `--engine`: the engine battery, and the battery's own run of the counterpart laws for the table.
void run_engine_verify(const std::string& engine, const std::vector<std::string>& laws,
                       const std::vector<std::string>& protocols, const std::string& out) {
  verification::EngineOptions eo;
  eo.engine = engine;
  eo.laws = laws;
  eo.protocols = protocols;
  eo.work_dir = out + "/engine_runs";
  eo.curve_dir = out + "/curves";
  std::vector<verification::VerdictRecord> records, own;
  try {
    records = verification::run_engine_battery(eo);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("verify", e.what());
  } catch (const std::runtime_error& e) {
    throw CLI::ValidationError("verify", e.what());
  }
  verification::BatteryOptions bo;
  for (const auto& r : records)
    if (std::find(bo.laws.begin(), bo.laws.end(), r.law) == bo.laws.end()) bo.laws.push_back(r.law);
  // the battery's own run of the protocols it has (the engine's defect checks have no own counterpart)
  for (const auto& p : protocols.empty() ? verification::engine_protocol_names() : protocols) {
    const auto& known = verification::protocol_names();
    if (std::find(known.begin(), known.end(), p) != known.end()) bo.protocols.push_back(p);
  }
  // the engine's pair loop (gears, equal radii) is the battery's hysteresis_ss; ball_stop writes the
  // battery's ball curve (sliding start) that the engine's is plotted with
  if (std::find(bo.protocols.begin(), bo.protocols.end(), "hysteresis") != bo.protocols.end()) bo.protocols.push_back("hysteresis_ss");
  if (std::find(bo.protocols.begin(), bo.protocols.end(), "ball_slide_roll") != bo.protocols.end() &&
      std::find(bo.protocols.begin(), bo.protocols.end(), "ball_stop") == bo.protocols.end())
    bo.protocols.push_back("ball_stop");
  bo.curve_dir = out + "/curves_rollbench";
  if (!bo.protocols.empty()) own = verification::run_battery(bo);
  for (const auto& r : records)
    if (r.figure == "engine run failed")
      std::cerr << "rollbench verify --engine: " << r.engine << " " << r.engine_law << ", protocol " << r.protocol << ": "
                << r.note.substr(0, r.note.find(" | mapping: ")) << "\n";
  std::cout << verification::format_engine_table(records);
  const auto files = verification::write_engine_outputs(records, own, out);
  std::cout << "\nengine battery (" << engine << "): " << records.size() << " records; written:\n";
  for (const auto& f : files) std::cout << "  " << f << "\n";
}
}  // namespace

void add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "run the single-contact verification battery for every law");
  static std::vector<std::string> laws, protocols;
  static std::string out = "out/verify";
  static std::string params_file;
  static std::string engine;
  cmd->add_option("--law", laws,
                  "law(s) to run (default: all); e.g. --law " + RollingLaws::name_with_label("M5") +
                      "; with --engine the engine's law, e.g. --law sds, --law epsd2");
  cmd->add_option("--protocol", protocols, "protocol(s) to run (default: all); e.g. --protocol hysteresis");
  cmd->add_option("--out", out, "output folder")->capture_default_str();
  cmd->add_option("--params", params_file,
                  "a JSON file with one law and your parameters (law, kind, params, radius, density, k_n, k_t, mu, "
                  "restitution, gravity, v0, dt): the battery on your contact (docs/battery.md F)")
      ->excludes("--law");
  cmd->add_option("--engine", engine,
                  "run the battery against an engine's rolling laws (lammps | liggghts; docs/battery.md E): "
                  "verdicts_engines.md/csv/json beside rollbench's own counterparts")
      ->excludes("--params");
  cmd->callback([] {
    if (!engine.empty()) {
      run_engine_verify(engine, laws, protocols, out);
      return;
    }
    verification::BatteryOptions opt;
    opt.laws = laws;
    opt.protocols = protocols;
    opt.curve_dir = out + "/curves";
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<verification::VerdictRecord> records;
    try {
      if (!params_file.empty()) {
        opt.user = verification::read_user_case(params_file);
        std::cout << verification::describe_user_contact(*opt.user) << "\n";
      }
      records = verification::run_battery(opt);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("verify", e.what());
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << verification::format_verdict_table(records);
    auto files = verification::write_battery_outputs(records, out);
    if (opt.user) {
      const std::string p = out + "/params.json";
      write_file_atomic(p, verification::user_case_json(*opt.user));
      files.push_back(p);
    }
    std::cout << "\nbattery: " << records.size() << " records in " << secs << " s; written:\n";
    for (const auto& f : files) std::cout << "  " << f << "\n";
  });
}

}  // namespace rollbench::app
