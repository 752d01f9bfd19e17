// rollbench_race — the rollbench side of the race (benchmarks/race/race.py): reads the race's
// LAMMPS data file, runs the wall-driven shear case with the solver's public API (run_case), and
// prints one JSON object on stdout: the solver's own timing of the step loop and the sampled
// physics (coordination number, normal and shear stress).
//
// Parameters are those of race.py's CaseSpec, passed explicitly (the script derives every
// engine's input from one description). The rolling law is the rollbench law that computes the
// engine's (`--counterparts` lists them: each law's trait engine_counterparts, traits.hpp), set up
// from the engine's inputs by the law's trait for_engine (`--engine-mu-r`, `--engine-k-r`), or
// given by its own parameters (`--rolling-param`). Stress: the solver's Love–Weber average over the cell,
// wall contacts included, compressive positive (assemblies.hpp CurveRow); in a steady state it
// equals the wall traction the engines report. Units: SI.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rollbench/assemblies/assemblies.hpp"

namespace asmb = rollbench::assemblies;

int main(int argc, char** argv) {
  CLI::App app{"rollbench_race: the rollbench run of the race (one wall-driven shear case from a LAMMPS data file)"};
  std::string data, law = rollbench::RollingLaws::free_law();
  std::vector<std::string> rolling_param_args;
  int dim = 3, threads = 1;
  long steps = 1000, sample_every = 50;
  double dt = 5e-6, skin = 0.2e-3, gdot = 5.0, pressure = 2500.0;
  double k_n = 500, e = 0.7, k_t = 500.0 * 2 / 7, mu = 0.5;
  auto* data_opt = app.add_option("--data", data, "LAMMPS data file (atom_style sphere, Atoms + Velocities)")->check(CLI::ExistingFile);
  app.add_option("--dim", dim, "2 or 3")->check(CLI::IsMember({2, 3}));
  app.add_option("--law", law, "rolling law (a registry name: " + rollbench::RollingLaws::names_joined() + ")")
      ->check(CLI::IsMember(rollbench::RollingLaws::names()));
  auto* given = app.add_option("--rolling-param", rolling_param_args,
                               "a parameter of the rolling law, NAME=VALUE (repeatable; the law's others keep their defaults)");
  double engine_mu_r = 0, engine_k_r = 0;
  auto* from_engine = app.add_option("--engine-mu-r", engine_mu_r,
                                     "set the rolling law up as the engine law it stands for (its trait for_engine): the "
                                     "engine's torque limit mu_r R* |F_n| ...")
                          ->check(CLI::PositiveNumber);
  app.add_option("--engine-k-r", engine_k_r, "... and its rolling stiffness as k_r R*^2, N/m (with --engine-mu-r)")
      ->check(CLI::PositiveNumber)
      ->needs(from_engine);
  from_engine->needs("--engine-k-r")->excludes(given);
  bool counterparts = false;
  app.add_flag("--counterparts", counterparts,
               "print, as JSON, the rollbench law of each engine law it computes (and the law with no rolling "
               "resistance), then exit");
  app.add_option("--threads", threads, "OpenMP threads")->check(CLI::Range(1, 256));
  app.add_option("--steps", steps, "time steps")->check(CLI::Range(1L, 100000000L));
  app.add_option("--sample-every", sample_every, "steps between samples")->check(CLI::Range(1L, 100000000L));
  app.add_option("--dt", dt, "time step, s")->check(CLI::PositiveNumber);
  app.add_option("--skin", skin, "Verlet skin, m")->check(CLI::PositiveNumber);
  app.add_option("--shear-rate", gdot, "shear rate, 1/s (walls move at -V/2, +V/2, V = rate H)")->check(CLI::PositiveNumber);
  app.add_option("--pressure", pressure, "reference pressure for the time-step information, Pa")->check(CLI::PositiveNumber);
  app.add_option("--k-n", k_n, "normal stiffness, N/m")->check(CLI::PositiveNumber);
  app.add_option("--e", e, "restitution coefficient");
  app.add_option("--k-t", k_t, "tangential stiffness, N/m")->check(CLI::PositiveNumber);
  app.add_option("--mu", mu, "sliding friction");
  CLI11_PARSE(app, argc, argv);
  if (counterparts) {
    nlohmann::json out{{"free_law", rollbench::RollingLaws::free_law()}, {"counterparts", nlohmann::json::array()}};
    for (const auto& c : rollbench::RollingLaws::engine_counterparts())
      out["counterparts"].push_back({{"law", c.law}, {"engine", c.engine}, {"keyword", c.keyword}});
    std::cout << out.dump() << std::endl;
    return 0;
  }
  if (data_opt->count() == 0) {
    std::cerr << "rollbench_race: --data is required (or --counterparts)\n";
    return 2;
  }
  try {
    std::map<std::string, double> rolling_params;
    for (const auto& a : rolling_param_args) {
      const auto eq = a.find('=');
      std::size_t used = 0;
      double v = NAN;
      if (eq != std::string::npos && eq > 0) try {
          v = std::stod(a.substr(eq + 1), &used);
        } catch (const std::exception&) {
          used = 0;
        }
      if (eq == std::string::npos || eq == 0 || used == 0 || used != a.size() - eq - 1)
        throw std::invalid_argument("--rolling-param '" + a + "' is not NAME=NUMBER");
      rolling_params[a.substr(0, eq)] = v;
    }
    asmb::Sample sample = asmb::read_lammps_data(data, dim, asmb::Boundary::walls);
    // run_case starts on the imposed flow: it adds v_x = γ̇ (g − g_mid) to the sample's
    // velocities (run_impl.hpp). The race's data file holds the absolute velocities the engines
    // start from (the flow already imposed), so the flow is taken out here once.
    {
      const int g = dim - 1;
      const double lo = g == 2 ? sample.lo.z : sample.lo.y, hi = g == 2 ? sample.hi.z : sample.hi.y;
      const double mid = 0.5 * (lo + hi);
      for (std::size_t p = 0; p < sample.size(); ++p) sample.v[p].x -= gdot * ((g == 2 ? sample.x[p].z : sample.x[p].y) - mid);
    }
    asmb::CaseConfig cfg;
    cfg.boundary = asmb::Boundary::walls;
    cfg.control = asmb::Control::constant_volume;
    cfg.shear_rate = gdot;
    cfg.pressure = pressure;
    cfg.dt = dt;
    cfg.skin = skin / sample.mean_diameter();
    cfg.threads = threads;
    // strain per step γ̇ Δt; half a step of margin against rounding of the run length
    cfg.strain_end = (static_cast<double>(steps) + 0.5) * gdot * dt;
    cfg.output_interval = static_cast<double>(sample_every) * gdot * dt;
    cfg.model.normal_params = {{"k_n", k_n}, {"e", e}};
    cfg.model.tangential_params = {{"k_t", k_t}, {"gamma_t", 0.0}, {"mu_s", mu}, {"mu_d", mu}};
    cfg.model.rolling = law;
    // validated by name and range when the model is built
    cfg.model.rolling_params = from_engine->count() > 0
                                   ? rollbench::RollingLaws::params_for_engine(law, rollbench::EngineRolling{engine_mu_r, engine_k_r, k_n})
                                   : rolling_params;
    const asmb::CaseResult r = asmb::run_case(sample, cfg);
    nlohmann::json out;
    out["status"] = asmb::to_string(r.status);
    out["message"] = r.message;
    out["atoms"] = sample.size();
    out["dt"] = r.dt;
    out["loop_time"] = r.timing.wall_seconds;
    out["steps"] = r.timing.steps;
    out["particle_steps_per_s"] = r.timing.particle_steps_per_s;
    out["ns_per_contact"] = r.timing.ns_per_contact;
    out["contacts_per_particle"] = r.timing.contacts_per_particle;
    out["pairs_per_particle"] = r.timing.pairs_per_particle;
    out["rebuilds"] = r.timing.rebuilds;
    out["solver_bytes"] = r.timing.solver_bytes;
    const int g = dim == 3 ? 2 : 1;
    for (const auto& row : r.rows)
      out["rows"].push_back({{"step", row.step}, {"coordination", row.coordination}, {"normal", row.stress[g]},
                             {"shear", row.shear_stress}, {"pressure", row.pressure}});
    std::cout << out.dump() << std::endl;
    return r.status == asmb::CaseStatus::ok ? 0 : 3;
  } catch (const std::exception& ex) {
    std::cerr << "rollbench_race: " << ex.what() << "\n";
    return 2;
  }
}
