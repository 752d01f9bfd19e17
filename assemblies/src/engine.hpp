// rollbench — the assembly solver's engine, built from parts a reader can take one at a time:
// - data, each part with its own checkpoint field list: parts/particles.hpp (SoA, permutation),
//   parts/box.hpp (box, Lees–Edwards offset, wall velocities, clock), parts/pair_list.hpp (Verlet
//   list, histories, their transfer at a rebuild), parts/walls.hpp (wall contacts), parts/ledger.hpp
//   (energy ledger, the last step's sums);
// - algorithms: parts/neighbour_search.hpp (cells, sort, pair search), work_partition.hpp (the
//   threads' shares), contact_loop.hpp (forces), integrator.hpp (the time step), measurements.hpp
//   (kinetic energy and stress, the contact set); step_loop.hpp (the loading paths' step loop).
// This file declares the engine, its geometry (minimum image, walls) and the rebuild that joins
// the neighbour search to the pair list. Internal to rollbench_assemblies (the API is
// assemblies.hpp).
//
// Sources and choices (docs/solver.md §1):
// - Integration: velocity Verlet in kick–drift–kick form with the two half kicks of consecutive
//   steps fused (leapfrog): v(t+½Δt) = v(t−½Δt) + a(t) Δt, x(t+Δt) = x(t) + v(t+½Δt) Δt, the same
//   for ω with I. Forces at x(t+Δt) see v(t+½Δt) (as LAMMPS's fix nve/sphere does); the
//   full-step velocity v(t) = v(t−½Δt) + ½ a(t) Δt is formed only for outputs. Second order for
//   velocity-independent forces (ctest assemblies_integrator_order measures it).
// - Neighbours: cell list of edge ≥ 2 R_max + skin, Verlet (half) pair list, rebuilt when the
//   largest displacement relative to the imposed affine flow could close the skin:
//   2 max|u| + (|Δγ| + |ΔS|) r_cut ≥ skin. Particles are sorted by cell at every rebuild.
// - Pairs are oriented by particle id (i = smaller id) so that a contact's history never
//   changes meaning when particles are reordered; history is kept per pair across rebuilds,
//   created (zero) at first touch, erased at separation.
// - Determinism: each particle sums its pairs' forces in ascending pair order, then its walls',
//   with any number of threads (owner computes: a thread owns a range of particles and evaluates
//   its rows' pairs; a pair reaching a later thread's particle is evaluated there too, from the
//   pre-step history; work_partition.hpp). Ledger and stress sums are taken over fixed blocks of
//   rows (kRowBlock particles), in block order. Results are bit-identical for any thread count.
// Units: SI.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/assemblies/fabric.hpp"
#include "rollbench/util/particle.hpp"
#include "parts/box.hpp"
#include "parts/ledger.hpp"
#include "parts/neighbour_search.hpp"
#include "parts/pair_list.hpp"
#include "parts/particles.hpp"
#include "parts/walls.hpp"
#include "work_partition.hpp"

namespace rollbench::assemblies::detail {

inline constexpr int kBlock = 1024;  // particles per block of the kinetic-energy sums

// Parameters of the engine that do not change within a run.
struct EngineSetup {
  int dim = 3;
  Boundary boundary = Boundary::lees_edwards;
  double dt = 0;
  double skin = 0;  // absolute, m
  int threads = 1;
};

// The engine inherits its data parts (their fields are the callers' e.x, e.L, e.last, ...) and
// adds the algorithms that use them together.
template <int DIM, class Model>
class Engine : public ParticleStore,
               public BoxState,
               public PairList<typename Model::State>,
               public WallContacts<Model>,
               public Ledger {
 public:
  static constexpr int G = DIM - 1;  // gradient axis: y in 2D, z in 3D
  using State = typename Model::State;
  using Pairs = PairList<State>;
  using Walls = WallContacts<Model>;
  // the template parts' members, named here (a dependent base's are not found otherwise)
  using Pairs::pi, Pairs::pj, Pairs::hist, Pairs::touch, Pairs::inc_start, Pairs::inc;
  using Pairs::strain_since_build, Pairs::stretch_since_build, Pairs::r_cut, Pairs::rebuilds;
  using Walls::wall_model, Walls::wall_hist, Walls::wall_touch, Walls::wall_near, Walls::wall_near_list, Walls::wall_build;

  Model model;
  EngineSetup setup;

  // the threads' shares of the pairs and particles (derived from the pair list: not checkpointed),
  // and the pre-step histories of the ghost pairs (work_partition.hpp)
  WorkPartition work;
  std::vector<State> ghost_hist;
  CellSearch<DIM> search;  // the neighbour search's cells (not checkpointed: rebuilt at each rebuild)

  std::size_t n() const { return R.size(); }
  bool lees() const { return setup.boundary == Boundary::lees_edwards; }
  int n_walls() const { return setup.boundary == Boundary::lees_edwards ? 0 : (setup.boundary == Boundary::walls ? 2 : 4); }
  static constexpr int wall_axis(int wl) { return wl < 2 ? G : 0; }
  double wall_plane(int wl) const { const int a = wall_axis(wl); return wl % 2 == 0 ? lo[a] : lo[a] + L[a]; }
  // whether axis a is periodic (LE: every axis, g through the Lees–Edwards images)
  bool periodic(int a) const {
    if (lees()) return true;
    return a != G && !(setup.boundary == Boundary::box && a == 0);
  }
  double volume() const {
    double V = 1;
    for (int a = 0; a < DIM; ++a) V *= L[a];
    return V;
  }
  double g_mid() const { return lo[G] + 0.5 * L[G]; }
  // imposed flow v_x = γ̇ (g − g_mid)
  double flow_vx(const Vec3& p) const { return shear_rate * (comp(p, G) - g_mid()); }

  void load(const Sample& s) {
    load_particles(s, DIM);
    load_box(s, DIM);
    this->reset_walls(s.size(), n_walls(), model);
    r_cut = 2 * *std::max_element(R.begin(), R.end()) + setup.skin;
  }

  // ---------------------------------------------------------------------------------------------
  // Geometry

  // Minimum-image separation d = x_i − x_j (LE: j's image across g shifted by the offset) and
  // the image index s (j's image at g_j + s L_g).
  inline Vec3 separation(const Vec3& xi, const Vec3& xj, int& s) const {
    Vec3 d = xi - xj;
    s = 0;
    if (lees()) {
      const double dg = comp(d, G);
      if (dg > 0.5 * L[G]) s = 1; else if (dg < -0.5 * L[G]) s = -1;
      comp(d, G) -= s * L[G];
      d.x -= s * lees_offset;
    }
    if (periodic(0)) d.x -= L[0] * std::nearbyint(d.x / L[0]);
    if (DIM == 3) d.y -= L[1] * std::nearbyint(d.y / L[1]);
    return d;
  }

  // ---------------------------------------------------------------------------------------------
  // Neighbour list: particles sorted by cell and the pairs listed (parts/neighbour_search.hpp),
  // histories carried (parts/pair_list.hpp), the threads' shares, the near-wall list.

  void rebuild() {
    const std::size_t N = n();
    wrap_positions();
    const std::vector<std::int32_t>& perm = search.sort(*this, x, r_cut);
    permute_particles(perm);
    this->permute_walls(perm, n_walls());
    const int nt = setup.threads;
    const double skin = setup.skin;
    std::vector<std::int32_t> npi, npj;
    search.find_pairs(*this, x.data(), R.data(), id.data(), N, skin, nt, npi, npj);
    this->replace_pairs(std::move(npi), std::move(npj), perm, N, nt);
    partition_work();
    if (!lees()) {
      int axis[4];
      double plane[4];
      for (int wl = 0; wl < n_walls(); ++wl) axis[wl] = wall_axis(wl), plane[wl] = wall_plane(wl);
      this->find_near_walls(x, R, skin, n_walls(), axis, plane);
    }
    x0 = x;
  }
  // Rebuilds the threads' shares from the pair list (after a rebuild or a checkpoint read).
  void partition_work() {
    work.build(pi, pj, n(), setup.threads);
    ghost_hist.resize(work.n_ghosts());
  }

  // ---------------------------------------------------------------------------------------------
  // The contact loop (contact_loop.hpp): every listed pair and wall contact evaluated by the
  // model, forces and torques summed per particle, the ledger's powers and (Measure) the stress,
  // stored energy and contact counts summed into `last`.

  template <bool Measure>
  void compute_forces();

  std::vector<Accum> pair_acc, wall_acc;  // per row block (work_partition.hpp)

  static constexpr int kChunk = 128;  // listed pairs per window of the contact loop
  static constexpr int kPad = 8;      // the widest vector of doubles (AVX-512); a multiple of narrower ones
  static_assert(kChunk % kPad == 0);
  struct Chunk;
  template <bool Measure>
  void thread_forces(int tid);
  template <bool Measure>
  void ghost_block(int tid);
  template <bool Measure>
  void pair_block(std::size_t k0, std::size_t k1, std::int32_t own_end, Accum& acc);
  void separations(const std::int32_t* __restrict ppi, const std::int32_t* __restrict ppj, int nw, Chunk& __restrict b) const;
  template <bool Measure>
  [[gnu::flatten]] void evaluate_chunk(const Model& mdl_in, Chunk& __restrict b, double dt) const;
  template <bool Measure>
  void flush_chunk(const Model& mdl, Chunk& b, double V, std::int32_t own_end, Accum& a);
  void flush_ghost_chunk(const Chunk& b, std::int32_t own_begin);
  void release(const Model& mdl, std::size_t k, std::int32_t i, std::int32_t j, const Vec3& d, double s, double V, double dt,
               Accum& a);
  template <bool Measure>
  [[gnu::flatten]] void wall_contacts(std::size_t p, Accum& acc);
  void release_wall(const Model& mdl, int wl, std::size_t p, const Body& bi, const Body& bw, const Vec3& pw, const Vec3& nw,
                    Accum& a);

  // The wall wl as a body for particle p: its plane point below p, its inward normal, its velocity.
  struct WallBody { Vec3 pw, nw, vw; };
  WallBody wall_body(int wl, std::size_t p) const {
    const int a = wall_axis(wl);
    WallBody b{x[p], Vec3{}, wall_vel[wl]};
    comp(b.nw, a) = wl % 2 == 0 ? 1.0 : -1.0;
    comp(b.pw, a) = wall_plane(wl);
    return b;
  }
  // gap between particle p's centre and wall wl (≥ R: not touching)
  double wall_gap(int wl, std::size_t p) const {
    const double q = comp(x[p], wall_axis(wl));
    return wl % 2 == 0 ? q - wall_plane(wl) : wall_plane(wl) - q;
  }

  // ---------------------------------------------------------------------------------------------
  // The time step (integrator.hpp): leapfrog kick–drift, the boundary's motion, the rebuild test,
  // the forces; the affine stretch of the servos; the check for non-finite quantities.

  void start();  // before the first step
  template <bool Measure>
  bool step();   // false: a position, spin, force or power is not finite (check_finite says which)
  void stretch_axis(int a, double sf);  // after a measure step: its sums book the stretch's work
  void wrap_positions();
  double kick_drift(double kick_factor, bool drift, double dstrain, bool& bad);
  bool needs_rebuild(double max_u2, double dstrain) const;
  struct Failure {
    bool failed = false;
    std::string message;
  };
  Failure check_finite() const;

  // ---------------------------------------------------------------------------------------------
  // Measurements (measurements.hpp): full-step velocities, kinetic energy and stress, the
  // contacts of this instant.

  // Full-step velocity for outputs: v(t) = v(t − ½Δt) + ½ a(t) Δt.
  Vec3 v_full(std::size_t p) const { return v[p] + (0.5 * setup.dt * inv_m[p]) * f[p]; }
  Vec3 w_full(std::size_t p) const {
    Vec3 r = w[p] + (0.5 * setup.dt * inv_I[p]) * t[p];
    if (DIM == 2) { r.x = 0; r.y = 0; }
    return r;
  }
  void kinetic(double& ke_t, double& ke_r) const;
  void kinetic_stress(double s[6]) const;
  ContactSet contact_set() const;

  // The engine's arrays, capacity × element size, bytes (Timing::solver_bytes).
  std::size_t memory_bytes() const {
    return ParticleStore::memory_bytes() + Pairs::memory_bytes() + Walls::memory_bytes() + work.memory_bytes() + search.memory_bytes() +
           ghost_hist.capacity() * sizeof(State) + (pair_acc.capacity() + wall_acc.capacity()) * sizeof(Accum);
  }

  std::size_t contacts_now() const {
    return static_cast<std::size_t>(last.n_contacts + last.n_wall_contacts);
  }
};

}  // namespace rollbench::assemblies::detail

#include "contact_loop.hpp"
#include "integrator.hpp"
#include "measurements.hpp"
