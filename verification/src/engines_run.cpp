// rollbench — writing an engine deck, running it, reading its dump back (engines_run.hpp).
#include "engines_run.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rollbench/util/atomic_file.hpp"

namespace rollbench::verification::engines {
namespace fs = std::filesystem;
namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

std::string data_file(const Deck& d) {
  std::ostringstream o;
  o << "rollbench engine deck " << d.name << "\n\n" << d.atoms.size() << " atoms\n1 atom types\n";
  o << num(d.box[0]) << " " << num(d.box[1]) << " xlo xhi\n" << num(d.box[2]) << " " << num(d.box[3]) << " ylo yhi\n"
    << num(d.box[4]) << " " << num(d.box[5]) << " zlo zhi\n\nAtoms\n\n";
  for (const Atom& a : d.atoms)
    o << a.id << " 1 " << num(a.d) << " " << num(a.rho) << " " << num(a.x) << " " << num(a.y) << " " << num(a.z) << "\n";
  o << "\nVelocities\n\n";
  for (const Atom& a : d.atoms)
    o << a.id << " " << num(a.vx) << " " << num(a.vy) << " " << num(a.vz) << " " << num(a.wx) << " " << num(a.wy) << " "
      << num(a.wz) << "\n";
  return o.str();
}

std::string keyword_model(const std::string& keyword) {  // "rolling_friction epsd2" → "epsd2"
  const auto sp = keyword.find(' ');
  return sp == std::string::npos ? keyword : keyword.substr(sp + 1);
}

std::string deck_text(const EngineLaw& law, const EngineParams& p, const Deck& d, int dump_every) {
  std::ostringstream o;
  const bool lmp = law.engine == "lammps";
  o << "# rollbench engine battery: " << d.name << " (" << law.engine << " " << law.keyword << ")\n";
  o << "# parameter mapping: " << p.mapping << "\n";
  o << "units si\natom_style sphere\ndimension 3\nboundary "
    << (!d.periodic ? "f f f" : d.wall ? "p p f" : "p p p") << "\nnewton off\n";
  if (!lmp) o << "atom_modify map array\n";
  o << (lmp ? "comm_modify vel yes\n" : "communicate single vel yes\n");
  if (d.mpi_ranks > 1) o << "processors " << d.mpi_ranks << " 1 1\n";
  o << "read_data data.txt\nneighbor 0.002 nsq\nneigh_modify delay 0 every 1 check yes\n";
  o << contact_setup(law, p, d.wall);
  if (d.gravity != 0)
    o << "fix grav all gravity " << num(d.gravity) << " vector " << num(d.gdir[0]) << " " << num(d.gdir[1]) << " "
      << num(d.gdir[2]) << "\n";
  if (d.integrate && d.integrate_ids.empty()) o << "fix integ all nve/sphere\n";
  if (d.integrate && !d.integrate_ids.empty()) o << "group mobile id " << d.integrate_ids << "\nfix integ mobile nve/sphere\n";
  o << "timestep " << num(d.dt) << "\n";
  o << "dump d all custom " << dump_every << " traj.dump id x y z vx vy vz omegax omegay omegaz tqx tqy tqz\n";
  o << (lmp ? "dump_modify d sort id format float %.17g\n"
            : "dump_modify d sort id format \"%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n");
  o << "thermo 100000\n" << d.body;
  return o.str();
}

std::string first_error(const fs::path& dir) {
  for (const char* f : {"out.txt", "err.txt", "log.txt"}) {
    std::ifstream in(dir / f);
    std::string line;
    while (std::getline(in, line))
      if (line.find("ERROR") != std::string::npos) return line;
  }
  return "(no ERROR line in out.txt, err.txt, log.txt)";
}

}  // namespace

std::string contact_setup(const EngineLaw& law, const EngineParams& p, bool wall) {
  std::ostringstream o;
  if (law.engine == "lammps") {
    const std::string normal = p.lammps_normal.empty() ? "hooke " + num(p.k_n) + " " + num(p.gamma_n) : p.lammps_normal;
    std::string args = normal + " tangential linear_history " + num(p.k_t) + " 0 " + num(p.mu);
    if (law.keyword == "rolling sds")
      args += " rolling sds " + num(p.k_roll) + " " + num(p.gamma_roll) + " " + num(p.mu_r);
    else
      throw std::invalid_argument("lammps law '" + law.keyword + "' has no deck writer; allowed: rolling sds");
    args += " damping mass_velocity";
    o << "pair_style granular\npair_coeff * * " << args << "\n";
    if (wall) o << "fix wall all wall/gran granular " << args << " zplane 0 NULL\n";
    return o.str();
  }
  const std::string m = keyword_model(law.keyword);
  if (m != "cdt" && m != "epsd" && m != "epsd2" && m != "epsd3")
    throw std::invalid_argument("liggghts law '" + law.keyword + "' has no deck writer; allowed: rolling_friction cdt, epsd, epsd2, epsd3");
  o << "fix m1 all property/global kn peratomtypepair 1 " << num(p.k_n) << "\n"
    << "fix m2 all property/global kt peratomtypepair 1 " << num(p.k_t) << "\n"
    << "fix m3 all property/global gamman peratomtypepair 1 " << num(p.gamma_n) << "\n"
    << "fix m4 all property/global gammat peratomtypepair 1 0\n"
    << "fix m5 all property/global coefficientFriction peratomtypepair 1 " << num(p.mu) << "\n"
    << "fix m6 all property/global coefficientRollingFriction peratomtypepair 1 " << num(p.mu_r) << "\n";
  if (m == "epsd" || m == "epsd3")
    o << "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 1 " << num(p.eta_r) << "\n";
  if (m == "epsd3") o << "fix m8 all property/global rollingStiffness scalar " << num(p.c) << "\n";
  const std::string model = "model hooke/stiffness tangential history rolling_friction " + m;
  o << "pair_style gran " << model << " tangential_damping off\npair_coeff * *\n";
  if (wall) o << "fix wall all wall/gran " << model << " primitive type 1 zplane 0.0\n";
  return o.str();
}

std::vector<Frame> run_deck(const EngineLaw& law, const EngineParams& p, const Deck& deck, const std::string& work_dir,
                            int dump_every) {
  const std::string bin = engine_binary(law.engine);
  if (bin.empty()) throw std::runtime_error("engine '" + law.engine + "': binary not found on PATH");
  const fs::path dir = fs::path(work_dir) / deck.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomic(dir / "data.txt", data_file(deck));
  write_file_atomic(dir / "in.deck", deck_text(law, p, deck, dump_every));
  std::string cmd = "cd '" + dir.string() + "' && ";
  if (deck.mpi_ranks > 1) cmd += "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(deck.mpi_ranks) + " ";
  cmd += bin + " -in in.deck -log log.txt > out.txt 2> err.txt < /dev/null";
  const int st = std::system(cmd.c_str());
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (code != 0)
    throw std::runtime_error(law.engine + " failed on deck " + (dir / "in.deck").string() + " (exit status " +
                             std::to_string(code) + "): " + first_error(dir));
  std::ifstream in(dir / "traj.dump");
  if (!in) throw std::runtime_error(law.engine + " wrote no dump for deck " + (dir / "in.deck").string());
  std::vector<Frame> frames;
  std::string line;
  const std::size_t n = deck.atoms.size();
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      Frame f;
      in >> f.step;
      f.atoms.assign(n, std::vector<double>(NCOL, 0.0));
      // a run's first step repeats the previous run's last one: keep one frame per step (the last)
      if (!frames.empty() && frames.back().step == f.step) frames.pop_back();
      frames.push_back(std::move(f));
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 && !frames.empty()) {
      for (std::size_t k = 0; k < n; ++k) {
        int id = 0;
        in >> id;
        std::vector<double> row(NCOL);
        for (double& v : row) in >> v;
        if (!in || id < 1 || id > static_cast<int>(n))
          throw std::runtime_error("unreadable dump " + (dir / "traj.dump").string() + " at step " +
                                   std::to_string(frames.back().step));
        frames.back().atoms[id - 1] = row;
      }
    }
  }
  if (frames.empty()) throw std::runtime_error("empty dump " + (dir / "traj.dump").string());
  return frames;
}

}  // namespace rollbench::verification::engines
