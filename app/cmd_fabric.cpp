// `rollbench fabric FILE [--frame K|last|all] [--csv OUT] [--pdf OUT]`: the micro-structure of a
// saved assembly state (docs/fabric.md). FILE is the contact file a snapshot writes beside its
// dump (`<snapshot_path>.contacts`, every snapshot of `rollbench run` and every sweep case), or
// the dump itself (its contact file is then read). Prints every measure with its unit for the
// frames asked for; --csv writes one row per frame (step, then the fabric.csv columns), --pdf
// the normal-force distribution of the last frame asked for.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "rollbench/assemblies/fabric.hpp"
#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::app {
namespace {

namespace ra = rollbench::assemblies;

struct FabricOptions {
  std::string file, frame = "last", csv, pdf;
};

std::string contact_file_of(const std::string& file) {
  namespace fs = std::filesystem;
  if (file.size() > 9 && file.compare(file.size() - 9, 9, ".contacts") == 0) return file;
  if (fs::exists(file + ".contacts")) return file + ".contacts";
  if (fs::exists(file))
    throw std::invalid_argument("fabric: '" + file + "' has no contact file beside it ('" + file +
                                ".contacts'); snapshots written by this rollbench carry one (rerun the case)");
  throw std::invalid_argument("fabric: FILE = '" + file + "' does not exist; allowed: a snapshot's .contacts file or its dump");
}

void run(const FabricOptions& o) {
  const std::string path = contact_file_of(o.file);
  const auto frames = ra::read_contact_frames(path);
  std::size_t first = frames.size() - 1, last = frames.size() - 1;
  if (o.frame == "all") {
    first = 0;
  } else if (o.frame != "last") {
    std::size_t used = 0;
    long long k = -1;
    try {
      k = std::stoll(o.frame, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != o.frame.size() || k < 0 || static_cast<std::size_t>(k) >= frames.size())
      throw std::invalid_argument("fabric: --frame '" + o.frame + "' is not allowed; allowed: last, all, or a frame index 0.." +
                                  std::to_string(frames.size() - 1) + " (" + path + " holds " + std::to_string(frames.size()) +
                                  " frames)");
    first = last = static_cast<std::size_t>(k);
  }
  std::ostringstream csv;
  csv << "frame,step";
  for (const auto& c : ra::fabric_columns()) csv << "," << c.name;
  csv << "\n";
  ra::FabricMeasures m;
  for (std::size_t f = first; f <= last; ++f) {
    m = ra::measure_fabric(frames[f].set);
    const auto row = ra::fabric_row(m);
    csv << f << "," << frames[f].step;
    for (double v : row) csv << "," << format_number(v, 12);
    csv << "\n";
    std::cout << "frame " << f << " (step " << frames[f].step << ", " << frames[f].set.dim << "D, " << frames[f].set.n_particles
              << " particles) of " << path << "\n";
    const auto& cols = ra::fabric_columns();
    for (std::size_t c = 0; c < cols.size(); ++c)
      std::printf("  %-24s %14s %-4s %s\n", cols[c].name, format_number(row[c], 6).c_str(), cols[c].unit, cols[c].doc);
    std::printf("  %-24s %14s      %s\n", "tail", m.force_pdf.better_tail.empty() ? "-" : m.force_pdf.better_tail.c_str(),
                "the tail fit with the larger r^2");
  }
  if (!o.csv.empty()) {
    write_file_atomic(o.csv, csv.str());
    std::cout << "wrote " << o.csv << "\n";
  }
  if (!o.pdf.empty()) {
    std::ostringstream p;
    p << "f_over_mean,density\n";
    for (std::size_t b = 0; b < m.force_pdf.density.size(); ++b)
      p << format_number((static_cast<double>(b) + 0.5) * m.force_pdf.bin_width, 6) << "," << format_number(m.force_pdf.density[b], 8)
        << "\n";
    write_file_atomic(o.pdf, p.str());
    std::cout << "wrote " << o.pdf << "\n";
  }
}

}  // namespace

void add_fabric_command(CLI::App& app) {
  auto opts = std::make_shared<FabricOptions>();
  auto* cmd = app.add_subcommand("fabric", "micro-structure of a saved assembly state: fabric and force anisotropies, "
                                           "stress-force-fabric q/p, mobilisation, strong network, Gini, rattlers");
  cmd->add_option("FILE", opts->file, "a snapshot's contact file (<snapshot_path>.contacts) or the snapshot dump")->required();
  cmd->add_option("--frame", opts->frame, "last | all | a frame index")->capture_default_str();
  cmd->add_option("--csv", opts->csv, "write one row per frame (step, then the fabric.csv columns)");
  cmd->add_option("--pdf", opts->pdf, "write the normal-force distribution (f/<f>, density) of the last frame");
  cmd->callback([opts] {
    try {
      run(*opts);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("fabric", e.what());
    }
  });
}

}  // namespace rollbench::app
