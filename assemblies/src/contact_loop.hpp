// rollbench — the assembly solver's contact loop: the definitions of Engine's force evaluation
// (engine.hpp declares them). compute_forces runs one OpenMP team; each thread evaluates the pairs
// of the particle rows it owns, its ghost pairs (work_partition.hpp) and its particles' walls.
// Internal to rollbench_assemblies. Units: SI.
//
// The hot loop, over windows of kChunk listed pairs, in four passes:
//  1. separations (vectorised): d = x_i − x_j (periodic and LE image) and whether the pair
//     touches, for every listed pair of the window, particles read by index (AVX-512 gathers);
//  2. compaction (scalar, branch-free: whether a listed pair touches is a coin flip for the
//     branch predictor, ~40 % do not): the touching pairs' indices, separations and histories
//     into the chunk; pairs that separated in this step are released;
//  3. evaluate (vectorised): the model's law code on every touching pair of the window. The
//     loop has no control flow (the hot laws are written with selects, law.hpp), reads the
//     particles by index (gathers) and the chunk's arrays: GCC vectorises it, 8 contacts per
//     AVX-512 instruction;
//  4. scatter (scalar, pair order): history back, forces and torques to the particles the
//     thread owns, ledger and stress sums in pair order.
// The vector and scalar forms of a loop give identical bits (IEEE +−×÷√, no FMA contraction),
// so results do not depend on where a pair falls in a vector. Everything read is copied into
// locals first (model included), so that no store to the force or history arrays can alias it
// and loop invariants (e.g. the normal law's log e) are hoisted.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine.hpp"

namespace rollbench::assemblies::detail {

// One window of the contact loop: the listed pairs' separations, then the touching pairs'
// indices, separations, histories and the model's outputs, as arrays of one vector width.
template <int DIM, class Model>
struct Engine<DIM, Model>::Chunk {
  int n = 0;  // touching pairs in the chunk
  // pass 1, per listed pair q of the window
  double sep[3][kChunk], image[kChunk], touching[kChunk];  // doubles: one vector width
  // passes 2–4, per touching pair c
  std::int32_t k[kChunk], i[kChunk], j[kChunk];
  double s[kChunk];
  double d[3][kChunk];
  // one cache line per history: the vectoriser handles strided access by powers of two only
  // (a 40-byte State, e.g. slider alone, would leave the loop scalar)
  struct alignas(64) Slot { State s; };
  Slot h[kChunk];
  double F[3][kChunk], Ti[3][kChunk], Tj[3][kChunk];
  double diss[4][kChunk], stored[4][kChunk];
  double slip_t[kChunk], slip_r[kChunk];
  double k_n[kChunk];    // normal tangent stiffness (measure steps: the remap's second-order term)
  double f_el[kChunk];   // elastic normal force F_n^el, N (measure steps: the remap's work)
};

// Final evaluation of a separating pair at δ = 0 (see pair_block); energy only.
template <int DIM, class Model>
inline void Engine<DIM, Model>::release(const Model& mdl, std::size_t k, std::int32_t i, std::int32_t j, const Vec3& d,
                                        double s, double V, double dt, Accum& a) {
  const Body bi{x[i], v[i], w[i], R[i], m[i], I[i]};
  Vec3 vj = v[j];
  vj.x += s * V;
  const double dist = norm(d);
  const Body bj{x[i] - d, vj, w[j], R[j], m[j], I[j]};
  ContactGeometry geo = sphere_sphere_geometry(bi, bj);
  geo.delta = 0.0;
  geo.a_i = R[i];
  geo.a_j = R[j];
  geo.ai_over_dist = R[i] / dist;
  geo.aj_over_dist = R[j] / dist;
  const ContactKinematics kin = make_kinematics(geo, bi, bj, dt);
  const ContactOutput out = mdl.evaluate(kin, hist[k]);
  a.diss[0] += out.normal.power_dissipated;
  a.diss[1] += out.tangential.power_dissipated;
  a.diss[2] += out.rolling.power_dissipated;
  a.diss[3] += out.twisting.power_dissipated;
}

template <int DIM, class Model>
inline void Engine<DIM, Model>::release_wall(const Model& mdl, int wl, std::size_t p, const Body& bi, const Body& bw,
                                             const Vec3& pw, const Vec3& nw, Accum& a) {
  ContactGeometry geo = sphere_wall_geometry(bi, pw, nw);
  geo.delta = 0.0;
  geo.a_i = R[p];
  const ContactKinematics kin = make_kinematics(geo, bi, bw, setup.dt);
  const ContactOutput out = mdl.evaluate(kin, wall_hist[wl][p]);
  a.diss[0] += out.normal.power_dissipated;
  a.diss[1] += out.tangential.power_dissipated;
  a.diss[2] += out.rolling.power_dissipated;
  a.diss[3] += out.twisting.power_dissipated;
}

// Pass 1 for the listed pairs (ppi[q], ppj[q]), q < nw. Member loads by index (an aggregate copy
// of a particle's Vec3 would not vectorise).
template <int DIM, class Model>
inline void Engine<DIM, Model>::separations(const std::int32_t* __restrict ppi, const std::int32_t* __restrict ppj,
                                            int nw, Chunk& __restrict b) const {
  const bool le = lees();
  // a non-periodic x (box) takes no image: iLx = 0 makes the image shift exactly 0
  const double Lx = L[0], Ly = L[1], Lg = L[G], iLx = periodic(0) ? 1.0 / L[0] : 0.0, iLy = 1.0 / L[1], off = lees_offset;
  const Vec3* __restrict px = x.data();
  const double* __restrict pR = R.data();
  for (int q = 0; q < nw; ++q) {
    const std::int32_t i = ppi[q], j = ppj[q];
    double d[3] = {px[i].x - px[j].x, px[i].y - px[j].y, px[i].z - px[j].z};
    // minimum image; LE: j's image across g is shifted by the offset (s = ±1)
    const double dg = d[G];
    const double s = le ? (dg > 0.5 * Lg ? 1.0 : (dg < -0.5 * Lg ? -1.0 : 0.0)) : 0.0;
    d[G] -= s * Lg;
    d[0] -= s * off;
    d[0] -= Lx * std::nearbyint(d[0] * iLx);
    if constexpr (DIM == 3) d[1] -= Ly * std::nearbyint(d[1] * iLy);
    const double sum_r = pR[i] + pR[j];
    b.sep[0][q] = d[0]; b.sep[1][q] = d[1]; b.sep[2][q] = d[2];
    b.image[q] = s;
    b.touching[q] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < sum_r * sum_r ? 1.0 : 0.0;
  }
}

// Pass 3. Body i sits at d, body j at the origin: the geometry sees x_i − x_j = d exactly.
// flatten: inline the whole contact model (GCC would otherwise keep ContactModel::evaluate
// out of line — measured with perf: 54 % of the time in the call, libm log per contact).
//
// The loop runs over a multiple of kPad contacts: the last contact is repeated into the padding
// (its copies evaluated and never scattered), so the vector loop has no remainder. The compiler's
// scalar remainder loop, ~3.5 contacts of each chunk at ~8× the cost of a vector lane, took
// 23 % of this function's samples (perf, race case) before the padding.
template <int DIM, class Model>
template <bool Measure>
[[gnu::flatten]] inline void Engine<DIM, Model>::evaluate_chunk(const Model& mdl_in, Chunk& __restrict b, double dt) const {
  const Model mdl = mdl_in;
  const int n = (b.n + kPad - 1) / kPad * kPad;
  for (int c = b.n; c < n; ++c) {
    const int l = b.n - 1;
    b.i[c] = b.i[l]; b.j[c] = b.j[l]; b.s[c] = b.s[l];
    b.d[0][c] = b.d[0][l]; b.d[1][c] = b.d[1][l]; b.d[2][c] = b.d[2][l];
    b.h[c] = b.h[l];
  }
  const double V = shear_rate * L[G];
  const Vec3* __restrict pv = v.data();
  const Vec3* __restrict pw = w.data();
  const double* __restrict pR = R.data();
  const double* __restrict pm = m.data();
  const double* __restrict pI = I.data();
  for (int c = 0; c < n; ++c) {
    // member loads by index (AVX-512 gathers)
    const std::int32_t i = b.i[c], j = b.j[c];
    const Body bi{{b.d[0][c], b.d[1][c], b.d[2][c]}, {pv[i].x, pv[i].y, pv[i].z}, {pw[i].x, pw[i].y, pw[i].z},
                  pR[i], pm[i], pI[i]};
    const Body bj{{0.0, 0.0, 0.0}, {pv[j].x + b.s[c] * V, pv[j].y, pv[j].z}, {pw[j].x, pw[j].y, pw[j].z},
                  pR[j], pm[j], pI[j]};
    // not const: see law.hpp on const aggregates (they would stay in memory, unvectorised)
    ContactGeometry geo = sphere_sphere_geometry(bi, bj);
    ContactKinematics kin = make_kinematics(geo, bi, bj, dt);
    ContactOutput out = mdl.evaluate(kin, b.h[c].s);
    b.F[0][c] = out.force_i.x; b.F[1][c] = out.force_i.y; b.F[2][c] = out.force_i.z;
    b.Ti[0][c] = out.torque_i.x; b.Ti[1][c] = out.torque_i.y; b.Ti[2][c] = out.torque_i.z;
    b.Tj[0][c] = out.torque_j.x; b.Tj[1][c] = out.torque_j.y; b.Tj[2][c] = out.torque_j.z;
    b.diss[0][c] = out.normal.power_dissipated;
    b.diss[1][c] = out.tangential.power_dissipated;
    b.diss[2][c] = out.rolling.power_dissipated;
    b.diss[3][c] = out.twisting.power_dissipated;
    if constexpr (Measure) {
      b.stored[0][c] = out.normal.stored_energy;
      b.stored[1][c] = out.tangential.stored_energy;
      b.stored[2][c] = out.rolling.stored_energy;
      b.stored[3][c] = out.twisting.stored_energy;
      b.slip_t[c] = out.tangential.slipping ? 1.0 : 0.0;
      b.slip_r[c] = out.rolling.slipping ? 1.0 : 0.0;
      b.k_n[c] = out.normal.k_n;
      b.f_el[c] = out.normal.f_elastic;
    }
  }
}

// Passes 3 and 4 for a filled chunk of the thread's own rows: the particles below own_end
// (and at or above the rows') are the thread's.
template <int DIM, class Model>
template <bool Measure>
inline void Engine<DIM, Model>::flush_chunk(const Model& mdl, Chunk& b, double V, std::int32_t own_end, Accum& a) {
  evaluate_chunk<Measure>(mdl, b, setup.dt);
  State* __restrict ph = hist.data();
  Vec3* __restrict pfo = f.data();
  Vec3* __restrict pto = t.data();
  for (int c = 0; c < b.n; ++c) {
    const std::int32_t k = b.k[c], i = b.i[c], j = b.j[c];
    ph[k] = b.h[c].s;
    const Vec3 F{b.F[0][c], b.F[1][c], b.F[2][c]};
    const Vec3 Ti{b.Ti[0][c], b.Ti[1][c], b.Ti[2][c]};
    const Vec3 Tj{b.Tj[0][c], b.Tj[1][c], b.Tj[2][c]};
    for (int q = 0; q < 4; ++q) a.diss[q] += b.diss[q][c];
    a.ext_power += b.s[c] * V * F.x;  // the LE images move at ±γ̇ L_g
    if constexpr (Measure) {
      for (int q = 0; q < 4; ++q) a.stored[q] += b.stored[q][c];
      const Vec3 d{b.d[0][c], b.d[1][c], b.d[2][c]};
      a.add_virial(F.x, F.y, F.z, d.x, d.y, d.z);
      // F_n^el n_a d_a = F_n^el d_a²/|d| (n = d/|d|)
      const double inv_d2 = 1.0 / norm2(d), fel_d = b.f_el[c] * std::sqrt(inv_d2), kd2 = b.k_n[c] * inv_d2;
      a.stress_elastic_normal[0] += fel_d * d.x * d.x; a.stress_elastic_normal[1] += fel_d * d.y * d.y;
      a.stress_elastic_normal[2] += fel_d * d.z * d.z;
      a.remap_stiffness[0] += kd2 * d.x * d.x * d.x * d.x; a.remap_stiffness[1] += kd2 * d.y * d.y * d.y * d.y;
      a.remap_stiffness[2] += kd2 * d.z * d.z * d.z * d.z;
      a.n_contacts += 1;
      a.n_sliding += b.slip_t[c];
      a.n_rolling += b.slip_r[c];
    }
    // the row particle is the thread's; the other is unless it is a later thread's (a cross pair)
    if (i < own_end) { pfo[i] += F; pto[i] += Ti; }
    if (j < own_end) { pfo[j] -= F; pto[j] += Tj; }
  }
  b.n = 0;
}

// Pass 4 for a chunk of ghost pairs: the forces on the one particle of each the thread owns
// (the one at or above own_begin; the other, the pair's row, is an earlier thread's).
template <int DIM, class Model>
inline void Engine<DIM, Model>::flush_ghost_chunk(const Chunk& b, std::int32_t own_begin) {
  Vec3* __restrict pfo = f.data();
  Vec3* __restrict pto = t.data();
  for (int c = 0; c < b.n; ++c) {
    const std::int32_t i = b.i[c], j = b.j[c];
    const Vec3 F{b.F[0][c], b.F[1][c], b.F[2][c]};
    if (i >= own_begin) {
      pfo[i] += F; pto[i] += Vec3{b.Ti[0][c], b.Ti[1][c], b.Ti[2][c]};
    } else {
      pfo[j] -= F; pto[j] += Vec3{b.Tj[0][c], b.Tj[1][c], b.Tj[2][c]};
    }
  }
}

// Thread tid's ghost pairs (work_partition.hpp), in pair order, from their pre-step histories
// (ghost_hist): the same evaluation as their owner's, forces on the thread's particles only.
template <int DIM, class Model>
template <bool Measure>
inline void Engine<DIM, Model>::ghost_block(int tid) {
  const Model mdl = model;
  const double dt = setup.dt;
  const std::size_t g0 = work.ghost_begin(tid), g1 = work.ghost_begin(tid + 1);
  const auto own_begin = static_cast<std::int32_t>(work.first_particle(tid));
  const std::int32_t* __restrict gi = work.ghost_i();
  const std::int32_t* __restrict gj = work.ghost_j();
  const State* __restrict gh = ghost_hist.data();
  Chunk b;
  for (std::size_t w0 = g0; w0 < g1; w0 += kChunk) {
    const int nw = static_cast<int>(std::min<std::size_t>(kChunk, g1 - w0));
    separations(gi + w0, gj + w0, nw, b);
    int n = 0;
    for (int q = 0; q < nw; ++q) {
      if (b.touching[q] == 0.0) continue;
      const std::size_t g = w0 + q;
      b.i[n] = gi[g]; b.j[n] = gj[g];
      b.s[n] = b.image[q];
      b.d[0][n] = b.sep[0][q]; b.d[1][n] = b.sep[1][q]; b.d[2][n] = b.sep[2][q];
      b.h[n].s = gh[g];
      ++n;
    }
    b.n = n;
    if (n == 0) continue;
    evaluate_chunk<Measure>(mdl, b, dt);
    flush_ghost_chunk(b, own_begin);
  }
}

// The pairs [k0, k1) of the thread's own rows; own_end: see flush_chunk.
template <int DIM, class Model>
template <bool Measure>
inline void Engine<DIM, Model>::pair_block(std::size_t k0, std::size_t k1, std::int32_t own_end, Accum& acc) {
  const Model mdl = model;
  const double dt = setup.dt;
  const double V = shear_rate * L[G];
  const std::int32_t* __restrict ppi = pi.data();
  const std::int32_t* __restrict ppj = pj.data();
  State* __restrict ph = hist.data();
  std::uint8_t* __restrict ptouch = touch.data();
  Chunk b;  // on the stack: no allocation per step
  std::int32_t listed[kChunk], released[kChunk];
  Accum a{};
  for (std::size_t w0 = k0; w0 < k1; w0 += kChunk) {
    const int nw = static_cast<int>(std::min<std::size_t>(kChunk, k1 - w0));
    separations(ppi + w0, ppj + w0, nw, b);
    // pass 2a: compaction, without branches
    int n = 0, nrel = 0;
    for (int q = 0; q < nw; ++q) {
      // the next window's histories (one cache line per pair): fetched while this one works;
      // the stream of touching pairs has gaps the hardware prefetcher does not follow
      __builtin_prefetch(ph + std::min(w0 + kChunk + q, k1 - 1), 1);
      // integer 0/1 arithmetic, not `&&` (GCC compiles that to a branch)
      const int touching = b.touching[q] != 0.0 ? 1 : 0;
      const int was_touching = ptouch[w0 + q];
      listed[n] = q;
      n += touching;
      released[nrel] = q;
      nrel += (1 - touching) & was_touching;
    }
    // Erased at separation (rare). The history still holds spring energy: one last evaluation
    // at zero overlap (zero normal force, so every slider is at its limit and resets) moves it
    // into the laws' own dissipation channels, and no force is applied.
    for (int r = 0; r < nrel; ++r) {
      const int q = released[r];
      const std::size_t k = w0 + q;
      const Vec3 d{b.sep[0][q], b.sep[1][q], b.sep[2][q]};
      release(mdl, k, ppi[k], ppj[k], d, b.image[q], V, dt, a);
      ph[k] = State{};
      ptouch[k] = 0;
    }
    // pass 2b: the touching pairs' indices, separations and histories (created zero at first touch)
    for (int c = 0; c < n; ++c) {
      const int q = listed[c];
      const std::size_t k = w0 + q;
      const std::int32_t i = ppi[k], j = ppj[k];
      ptouch[k] = 1;
      b.k[c] = static_cast<std::int32_t>(k); b.i[c] = i; b.j[c] = j;
      const double s = b.image[q];
      b.s[c] = s;
      b.d[0][c] = b.sep[0][q]; b.d[1][c] = b.sep[1][q]; b.d[2][c] = b.sep[2][q];
      b.h[c].s = ph[k];
    }
    b.n = n;
    if (n > 0) flush_chunk<Measure>(mdl, b, V, own_end, a);
  }
  acc = a;
}

// Wall contacts of particle p (walls, box): the wall is a Body with R = m = I = ∞, evaluated
// by its wall model (the pair model unless the case gives the walls their own parameters).
template <int DIM, class Model>
template <bool Measure>
[[gnu::flatten]] inline void Engine<DIM, Model>::wall_contacts(std::size_t p, Accum& acc) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int wl = 0; wl < n_walls(); ++wl) {
    const double gap = wall_gap(wl, p);
    if (gap >= R[p] && !wall_touch[wl][p]) continue;
    const auto [pw, nw, vw] = wall_body(wl, p);
    Body bi{x[p], v[p], w[p], R[p], m[p], I[p]};
    Body bw{pw, vw, Vec3{}, inf, inf, inf};
    if (gap >= R[p]) {  // erased at separation, its spring energy released (see pair_block)
      release_wall(wall_model[wl], wl, p, bi, bw, pw, nw, acc);
      wall_hist[wl][p] = State{};
      wall_touch[wl][p] = 0;
      continue;
    }
    wall_touch[wl][p] = 1;
    const ContactGeometry geo = sphere_wall_geometry(bi, pw, nw);
    const ContactKinematics kin = make_kinematics(geo, bi, bw, setup.dt);
    const ContactOutput out = wall_model[wl].evaluate(kin, wall_hist[wl][p]);
    const Vec3 F = out.force_i;
    f[p] += F;
    t[p] += out.torque_i;
    acc.diss[0] += out.normal.power_dissipated;
    acc.diss[1] += out.tangential.power_dissipated;
    acc.diss[2] += out.rolling.power_dissipated;
    acc.diss[3] += out.twisting.power_dissipated;
    acc.ext_power += dot(F, vw);  // a moving wall works on the assembly
    acc.wall_force[wl][0] -= F.x; acc.wall_force[wl][1] -= F.y; acc.wall_force[wl][2] -= F.z;
    if constexpr (Measure) {
      acc.stored[0] += out.normal.stored_energy;
      acc.stored[1] += out.tangential.stored_energy;
      acc.stored[2] += out.rolling.stored_energy;
      acc.stored[3] += out.twisting.stored_energy;
      // Love–Weber: −f ⊗ (x_c − x_p) with x_c − x_p = −a_i n
      const double a = kin.a_i;
      const Vec3 d = a * nw;
      acc.add_virial(F.x, F.y, F.z, d.x, d.y, d.z);
      // F_n^el n_a d_a = F_n^el d_a²/|d| (|d| = a_i)
      const double inv_d2 = 1.0 / norm2(d), fel_d = out.normal.f_elastic / a, kd2 = out.normal.k_n * inv_d2;
      acc.stress_elastic_normal[0] += fel_d * d.x * d.x; acc.stress_elastic_normal[1] += fel_d * d.y * d.y;
      acc.stress_elastic_normal[2] += fel_d * d.z * d.z;
      acc.remap_stiffness[0] += kd2 * d.x * d.x * d.x * d.x; acc.remap_stiffness[1] += kd2 * d.y * d.y * d.y * d.y;
      acc.remap_stiffness[2] += kd2 * d.z * d.z * d.z * d.z;
      acc.n_wall_contacts += 1;
      acc.n_sliding += out.tangential.slipping ? 1 : 0;
      acc.n_rolling += out.rolling.slipping ? 1 : 0;
    }
  }
}

// Thread tid's part of a force evaluation: its ghost pairs, its rows' pairs, its particles' walls.
template <int DIM, class Model>
template <bool Measure>
inline void Engine<DIM, Model>::thread_forces(int tid) {
  const std::size_t p0 = work.first_particle(tid), p1 = work.end_particle(tid);
  // the ghost pairs' histories before any owner writes them this step
  for (std::size_t g = work.ghost_begin(tid); g < work.ghost_begin(tid + 1); ++g) ghost_hist[g] = hist[work.ghost_pair()[g]];
  std::fill(f.begin() + p0, f.begin() + p1, Vec3{});
  std::fill(t.begin() + p0, t.begin() + p1, Vec3{});
#pragma omp barrier
  ghost_block<Measure>(tid);
  const auto own_end = static_cast<std::int32_t>(p1);
  for (std::size_t b = work.first_block(tid); b < work.end_block(tid); ++b)
    pair_block<Measure>(work.pair_begin(b), work.pair_begin(b + 1), own_end, pair_acc[b]);
  if (!lees()) {
    // the thread's particles near a wall, ascending, each into its block's sums
    const auto first = std::lower_bound(wall_near_list.begin(), wall_near_list.end(), static_cast<std::int32_t>(p0));
    for (auto it = first; it != wall_near_list.end() && static_cast<std::size_t>(*it) < p1; ++it)
      wall_contacts<Measure>(*it, wall_acc[static_cast<std::size_t>(*it) / kRowBlock]);
  }
}

template <int DIM, class Model>
template <bool Measure>
inline void Engine<DIM, Model>::compute_forces() {
  const std::size_t P = pi.size();
  const int nt = work.threads();
  const std::size_t nb = work.blocks();
  pair_acc.assign(nb, Accum{});
  wall_acc.assign(nb, Accum{});
#pragma omp parallel num_threads(nt) if (nt > 1)
  thread_forces<Measure>(nt > 1 ? omp_get_thread_num() : 0);
  Accum total;
  for (const auto& a : pair_acc) total.add(a);
  for (const auto& a : wall_acc) total.add(a);
  last = total;
  const double dt = setup.dt;
  for (int c = 0; c < 4; ++c) diss_total[c] += total.diss[c] * dt;
  ext_work += total.ext_power * dt;
  pair_steps += static_cast<double>(P);
}

}  // namespace rollbench::assemblies::detail
