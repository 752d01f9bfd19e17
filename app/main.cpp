// rollbench — verification and benchmark harness for rolling-resistance contact laws in DEM.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rollbench: verification and benchmark harness for DEM rolling-resistance laws"};
  app.require_subcommand(1);
  rollbench::app::add_laws_command(app);
  rollbench::app::add_verify_command(app);
  rollbench::app::add_run_command(app);
  rollbench::app::add_sweep_command(app);
  rollbench::app::add_merge_command(app);
  rollbench::app::add_report_command(app);
  rollbench::app::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "rollbench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
