// rollbench — the assembly solver's particle store: one contiguous array per quantity (structure
// of arrays), in the order the neighbour list sorts them (by cell, at every rebuild). A part of
// the engine (engine.hpp); internal to rollbench_assemblies.
//
// Between steps v, w hold the half-step velocities v(t − ½Δt), ω(t − ½Δt) and f, t the forces
// and torques at t (the engine's leapfrog, docs/solver.md §1.1). Masses and inertias: spheres, or
// disks of unit depth in 2D (util/particle.hpp). Units: SI.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/util/particle.hpp"

namespace rollbench::assemblies::detail {

// component a (0, 1, 2: x, y, z) of v
inline double& comp(Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
inline double comp(const Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

struct ParticleStore {
  std::vector<Vec3> x, v, w, f, t;  // position m, velocity m/s, spin rad/s, force N, torque N·m
  std::vector<double> R, m, inv_m, I, inv_I, rho;  // radius m, mass kg, inertia kg·m², density kg/m³
  std::vector<std::int64_t> id;  // the sample's particle ids (stable under the sort)
  std::vector<Vec3> x0;          // positions at the last rebuild (the skin criterion)

  std::size_t n() const { return R.size(); }

  // The sample's particles, at rest forces; in 2D the out-of-plane components are zeroed.
  void load_particles(const Sample& s, int dim) {
    const std::size_t N = s.size();
    x = s.x; v = s.v; w = s.w;
    f.assign(N, {}); t.assign(N, {});
    R = s.radius; rho = s.density; id = s.id;
    m.resize(N); inv_m.resize(N); I.resize(N); inv_I.resize(N);
    for (std::size_t p = 0; p < N; ++p) {
      const MassInertia mi = particle_mass_inertia(dim, R[p], rho[p]);
      m[p] = mi.mass;
      I[p] = mi.inertia;
      inv_m[p] = 1.0 / m[p];
      inv_I[p] = 1.0 / I[p];
      if (dim == 2) { x[p].z = 0; v[p].z = 0; w[p].x = 0; w[p].y = 0; }
    }
  }

  // a[k] ← a[perm[k]] for an array of the store or of another part (tmp: reused scratch)
  template <class T>
  static void permute(std::vector<T>& a, const std::vector<std::int32_t>& perm, std::vector<T>& tmp) {
    tmp.resize(a.size());
    for (std::size_t k = 0; k < perm.size(); ++k) tmp[k] = a[perm[k]];
    a.swap(tmp);
  }
  // Every per-particle array reordered: new particle k is old particle perm[k] (x0 is set anew
  // at the rebuild, not carried).
  void permute_particles(const std::vector<std::int32_t>& perm) {
    std::vector<Vec3> tv;
    std::vector<double> td;
    std::vector<std::int64_t> ti;
    permute(x, perm, tv); permute(v, perm, tv); permute(w, perm, tv);
    permute(f, perm, tv); permute(t, perm, tv);
    permute(R, perm, td); permute(m, perm, td); permute(inv_m, perm, td);
    permute(I, perm, td); permute(inv_I, perm, td); permute(rho, perm, td);
    permute(id, perm, ti);
  }

  // The part's checkpoint fields in file order, for a writer or a reader archive (S: this part or
  // a class built on it, const when writing).
  template <class A, class S>
  static void fields(A& ar, S& s) {
    ar(s.x, s.v, s.w, s.f, s.t, s.R, s.m, s.inv_m, s.I, s.inv_I, s.rho, s.id, s.x0);
  }

  std::size_t memory_bytes() const {
    std::size_t b = 0;
    for (const auto* a : {&x, &v, &w, &f, &t, &x0}) b += a->capacity() * sizeof(Vec3);
    for (const auto* a : {&R, &m, &inv_m, &I, &inv_I, &rho}) b += a->capacity() * sizeof(double);
    return b + id.capacity() * sizeof(std::int64_t);
  }
};

}  // namespace rollbench::assemblies::detail
