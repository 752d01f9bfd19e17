// rollbench — the assembly solver's box and clock: the cell, its boundary motion (Lees–Edwards
// offset, shear rate, wall velocities) and the time, strain and step count. A part of the engine
// (engine.hpp holds the geometry built on it: minimum image, wall planes, volume); internal to
// rollbench_assemblies. Units: SI.
#pragma once

#include <cstdint>

#include "rollbench/assemblies/assemblies.hpp"

namespace rollbench::assemblies::detail {

struct BoxState {
  // the cell [lo, lo + L) per axis, m. Walls (boundaries walls, box): wall wl lies at lo (wl even)
  // or lo + L (wl odd) of its axis; every other axis is periodic.
  double lo[3]{}, L[3]{};
  double lees_offset = 0;  // x shift of the image above the top (LE), m, in [0, L_x)
  double shear_rate = 0;   // γ̇ of the imposed flow, 1/s
  Vec3 wall_vel[4]{};      // wall velocities, m/s (the normal component moves the wall)
  double time = 0, strain = 0;  // s, and the imposed shear strain
  std::int64_t step_count = 0;

  // The sample's cell (2D: unit depth along z).
  void load_box(const Sample& s, int dim) {
    lo[0] = s.lo.x; lo[1] = s.lo.y; lo[2] = s.lo.z;
    L[0] = s.hi.x - s.lo.x; L[1] = s.hi.y - s.lo.y; L[2] = s.hi.z - s.lo.z;
    if (dim == 2) { lo[2] = 0; L[2] = 1; }
  }

  // The clock starts here (step 0, time 0; the strain is kept).
  void reset_clock() {
    step_count = 0;
    time = 0;
  }

  // The part's checkpoint fields in file order (S: this part or a class built on it, const when
  // writing).
  template <class A, class S>
  static void fields(A& ar, S& s) {
    ar(s.step_count, s.time, s.strain, s.lees_offset, s.shear_rate, s.wall_vel, s.lo, s.L);
  }
};

}  // namespace rollbench::assemblies::detail
