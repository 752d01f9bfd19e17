// `rollbench verify [--law NAME] [--protocol NAME] [--out DIR]`: the single-contact verification
// battery (docs/battery.md §A–D). Prints the law × protocol verdict table, writes verdicts.md,
// verdicts.json, verdicts.csv, the curve CSVs and the plots under DIR. Exits non-zero only on a
// harness error; a law's failed verdict is a result.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rollbench/laws/registry.hpp"
#include "rollbench/verification/battery.hpp"

namespace rollbench::app {

void add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "run the single-contact verification battery for every law");
  static std::vector<std::string> laws, protocols;
  static std::string out = "out/verify";
  cmd->add_option("--law", laws, "law(s) to run (default: all); e.g. --law " + RollingLaws::name_with_label("M5"));
  cmd->add_option("--protocol", protocols, "protocol(s) to run (default: all); e.g. --protocol hysteresis");
  cmd->add_option("--out", out, "output folder")->capture_default_str();
  cmd->callback([] {
    verification::BatteryOptions opt;
    opt.laws = laws;
    opt.protocols = protocols;
    opt.curve_dir = out + "/curves";
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<verification::VerdictRecord> records;
    try {
      records = verification::run_battery(opt);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("verify", e.what());
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << verification::format_verdict_table(records);
    const auto files = verification::write_battery_outputs(records, out);
    std::cout << "\nbattery: " << records.size() << " records in " << secs << " s; written:\n";
    for (const auto& f : files) std::cout << "  " << f << "\n";
  });
}

}  // namespace rollbench::app
