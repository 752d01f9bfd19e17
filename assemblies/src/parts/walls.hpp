// rollbench — the assembly solver's wall contacts: per wall its contact model, each particle's
// history against it and whether it touched, and which particles can reach a wall before the next
// rebuild. A part of the engine (engine.hpp); internal to rollbench_assemblies.
//
// A wall is a body of infinite radius, mass and inertia evaluated by the same law code as a pair
// (kinematics.hpp); wall wl lies on axis Engine::wall_axis(wl). The lists are filled only for
// boundaries with walls (walls: 2, box: 4). Units: SI.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "particles.hpp"

namespace rollbench::assemblies::detail {

template <class Model>
struct WallContacts {
  using State = typename Model::State;
  // the walls' contact model: the pair model unless the case gives the walls their own parameters
  Model wall_model[4]{};
  std::vector<State> wall_hist[4];           // per wall, per particle
  std::vector<std::uint8_t> wall_touch[4];   // per wall, per particle: touched at the last evaluation
  // particles within R + skin of a wall at the last rebuild (the only ones that can touch one
  // before the next; Engine::needs_rebuild), as flags and ascending, and the walls' planes then
  std::vector<std::uint8_t> wall_near;
  std::vector<std::int32_t> wall_near_list;
  double wall_build[4]{};

  // N particles, none touching; the first n_walls walls in use, each with the model
  void reset_walls(std::size_t N, int n_walls, const Model& model) {
    for (int wl = 0; wl < 4; ++wl) {
      wall_hist[wl].assign(wl < n_walls ? N : 0, State{});
      wall_touch[wl].assign(wl < n_walls ? N : 0, 0);
      wall_model[wl] = model;
    }
  }
  // the particles' reorder (new k = old perm[k]) applied to the per-particle wall state
  void permute_walls(const std::vector<std::int32_t>& perm, int n_walls) {
    std::vector<State> ts;
    std::vector<std::uint8_t> tb;
    for (int wl = 0; wl < n_walls; ++wl) {
      ParticleStore::permute(wall_hist[wl], perm, ts);
      ParticleStore::permute(wall_touch[wl], perm, tb);
    }
  }

  // The near-wall list of the particles at x (radii R) against the first n_walls walls, wall wl
  // on axis[wl] at plane[wl] (even wl: the lower wall): within R + skin of a wall, or touching one.
  void find_near_walls(const std::vector<Vec3>& x, const std::vector<double>& R, double skin, int n_walls, const int axis[4],
                       const double plane[4]) {
    const std::size_t N = x.size();
    for (int wl = 0; wl < n_walls; ++wl) wall_build[wl] = plane[wl];
    wall_near.assign(N, 0);
    wall_near_list.clear();
    for (std::size_t p = 0; p < N; ++p) {
      const double reach = R[p] + skin;
      bool near = false;
      for (int wl = 0; wl < n_walls; ++wl) {
        const double q = comp(x[p], axis[wl]);
        near = near || (wl % 2 == 0 ? q - wall_build[wl] : wall_build[wl] - q) < reach || wall_touch[wl][p];
      }
      wall_near[p] = near ? 1 : 0;
      if (near) wall_near_list.push_back(static_cast<std::int32_t>(p));
    }
  }

  // The part's checkpoint fields in file order (S: this part or a class built on it, const when
  // writing). The wall models are the case's, not state.
  template <class A, class S>
  static void fields(A& ar, S& s) {
    for (int w = 0; w < 4; ++w) ar(s.wall_hist[w], s.wall_touch[w]);
    ar(s.wall_near, s.wall_near_list, s.wall_build);
  }

  std::size_t memory_bytes() const {
    std::size_t b = wall_near.capacity() + wall_near_list.capacity() * sizeof(std::int32_t);
    for (int wl = 0; wl < 4; ++wl) b += wall_hist[wl].capacity() * sizeof(State) + wall_touch[wl].capacity();
    return b;
  }
};

}  // namespace rollbench::assemblies::detail
