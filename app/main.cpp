// rollbench — verification and benchmark harness for rolling-resistance contact laws in DEM.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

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
  rollbench::app::add_fabric_command(app);
  rollbench::app::add_export_command(app);
  rollbench::app::add_import_command(app);
  rollbench::app::add_biaxial_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::bad_alloc&) {
    // every size a command reads is checked before it allocates (particles against memory, file
    // counts against file sizes); this is the fallback for what is not
    std::cerr << "rollbench: out of memory: the request does not fit the memory this process may use "
                 "(see the command's size inputs: n, particles, the preset's n_particles)\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    // a JSON read that no field check caught: the JSON library's own message
    std::cerr << "rollbench: unexpected JSON content (" << e.what() << ")\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // a file-system operation no command-level check caught: the path and the system's reason
    std::cerr << "rollbench: cannot use '" << e.path1().string() << "'"
              << (e.path2().empty() ? std::string() : " (and '" + e.path2().string() + "')") << ": "
              << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rollbench: " << e.what() << "\n";
    return 2;
  }
  // what the command printed (tables, JSON, scripts) reached its destination, or the run fails:
  // a full disk under `rollbench laws --json > laws.json` is an error, not a short file and exit 0
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "rollbench: cannot write to standard output (disk full, or a closed pipe?): what was printed is "
                 "incomplete\n";
    return 2;
  }
  return 0;
}
