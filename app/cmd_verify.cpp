// `rollbench verify [--law NAME] [--protocol NAME] [--out DIR]`: the single-contact verification
// battery (docs/battery.md §A–D). Prints the law × protocol verdict table, writes verdicts.md,
// verdicts.json, verdicts.csv, the curve CSVs and the plots under DIR. Exits non-zero only on a
// harness error; a law's failed verdict is a result.
// `rollbench verify --params FILE`: the same battery for a user's law and parameters on the
// user's contact (docs/battery.md §F); DIR also gets params.json, the file as run (defaults filled).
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

namespace rollbench::app {

void add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "run the single-contact verification battery for every law");
  static std::vector<std::string> laws, protocols;
  static std::string out = "out/verify";
  static std::string params_file;
  cmd->add_option("--law", laws, "law(s) to run (default: all); e.g. --law " + RollingLaws::name_with_label("M5"));
  cmd->add_option("--protocol", protocols, "protocol(s) to run (default: all); e.g. --protocol hysteresis");
  cmd->add_option("--out", out, "output folder")->capture_default_str();
  cmd->add_option("--params", params_file,
                  "a JSON file with one law and your parameters (law, kind, params, radius, density, k_n, k_t, mu, "
                  "restitution, gravity, v0, dt): the battery on your contact (docs/battery.md F)")
      ->excludes("--law");
  cmd->callback([] {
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
