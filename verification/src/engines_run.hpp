// rollbench — engine battery internals: the deck writer's common parts for LAMMPS and LIGGGHTS,
// running a deck in its own folder, and reading the per-step dump back.
// Sources: LAMMPS 2022-01 manual (read_data, pair_style granular, fix wall/gran, fix move, dump
// custom), LIGGGHTS 3.8 manual (pair_style gran, fix wall/gran primitive, fix property/global).
// Units: SI.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "rollbench/verification/engines.hpp"

namespace rollbench::verification::engines {

// One atom of a data file (atom_style sphere): id, position, velocity, spin.
struct Atom {
  int id = 1;
  double d = 0.02, rho = 2500;
  double x = 0, y = 0, z = 0;
  double vx = 0, vy = 0, vz = 0;
  double wx = 0, wy = 0, wz = 0;
};

// The engine's parameters of one law at the reference contact, with the mapping in words.
struct EngineParams {
  double k_n = 0, gamma_n = 0;  // normal stiffness N/m, mass-proportional dashpot 1/s
  double k_t = 0, mu = 0;       // tangential stiffness N/m, sliding friction −
  double mu_r = 0;              // rolling friction −
  double k_roll = 0;            // LAMMPS sds: rolling pseudo-force stiffness N/m
  double gamma_roll = 0;        // LAMMPS sds: rolling dashpot kg/s
  double eta_r = 0;             // LIGGGHTS epsd/epsd3: coefficientRollingViscousDamping −
  double c = 2.25;              // LIGGGHTS epsd3: coefficientRollingStiffness −
  std::string mapping;          // the counterpart's parameters → the engine's keywords
  std::string lammps_normal;    // LAMMPS: a normal model replacing "hooke k_n gamma_n" (e.g. hertz/material)
};

// The deck's body after the header and the data file: what the protocol does.
struct Deck {
  std::string name;              // e.g. "ball_stop_rolling_sds" (folder and file name)
  std::vector<Atom> atoms;
  double box[6] = {-0.1, 0.1, -0.1, 0.1, -0.1, 0.1};
  bool wall = false;             // a wall at z = 0 with the same contact law
  double gravity = 0;            // m/s², along gdir
  double gdir[3] = {0, 0, -1};   // direction of gravity (an incline: (sin β, 0, −cos β))
  bool integrate = true;         // fix nve/sphere (false: atoms move only by fix move)
  std::string integrate_ids;     // non-empty: only these atom ids are integrated (e.g. "1"), the others stay fixed
  bool periodic = true;          // boundary p p p (or p p f with a wall); false: f f f
  double dt = 0;
  std::string body;              // commands after the set-up (fix move, run …), written by the protocol
  int mpi_ranks = 1;             // >1: mpirun -np N and `processors N 1 1`
};

// One dump frame: step and, per atom id (1-based, sorted), the columns of dump_columns().
struct Frame {
  long step = 0;
  std::vector<std::vector<double>> atoms;  // atoms[id-1] = {x y z vx vy vz wx wy wz tx ty tz}
};
enum Col { X, Y, Z, VX, VY, VZ, WX, WY, WZ, TX, TY, TZ, NCOL };

// The engine's contact arguments for a law (pair and wall), and its property fixes (LIGGGHTS).
std::string contact_setup(const EngineLaw& law, const EngineParams& p, bool wall);

// Writes the deck and data file into work_dir/deck.name, runs the engine, checks its exit status
// and reads the dump (every `dump_every` steps). Throws std::runtime_error naming the deck, the
// exit status and the engine's ERROR line.
std::vector<Frame> run_deck(const EngineLaw& law, const EngineParams& p, const Deck& deck, const std::string& work_dir,
                            int dump_every = 1);

}  // namespace rollbench::verification::engines
