// rollbench — the assembly solver's engine: the geometry, the neighbour search, the contact loop
// and the time step, built on its parts (parts/particles.hpp, box.hpp, pair_list.hpp, walls.hpp,
// ledger.hpp; the threads' shares: work_partition.hpp). Internal to rollbench_assemblies (the API
// is assemblies.hpp).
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
#include "parts/pair_list.hpp"
#include "parts/particles.hpp"
#include "parts/walls.hpp"
#include "work_partition.hpp"

namespace rollbench::assemblies::detail {

inline constexpr int kBlock = 1024;  // particles per block of the kinetic-energy sums

inline double& comp(Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
inline double comp(const Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

// Parameters of the engine that do not change within a run.
struct EngineSetup {
  int dim = 3;
  Boundary boundary = Boundary::lees_edwards;
  double dt = 0;
  double skin = 0;  // absolute, m
  int threads = 1;
};

// The engine is built from its parts (parts/*.hpp), each with its own data and checkpoint field
// list: the particles, the box and clock, the pair list with its histories, the wall contacts and
// the ledger. The engine adds the geometry, the neighbour search, the contact loop and the time
// step that use them together.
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
  // Neighbour list

  // Wrap positions into the box (LE: crossing g shifts x by the offset and v_x by γ̇ L_g; the
  // kinetic-energy change is boundary work).
  void wrap_positions() {
    const double V = shear_rate * L[G];
    double dke = 0;
    for (std::size_t p = 0; p < n(); ++p) {
      Vec3& q = x[p];
      if (lees()) {
        double& g = comp(q, G);
        while (g >= lo[G] + L[G]) {
          g -= L[G]; q.x -= lees_offset;
          const double vx_old = v[p].x + 0.5 * setup.dt * f[p].x * inv_m[p];
          const double vx_new = vx_old - V;
          dke += 0.5 * m[p] * (vx_new * vx_new - vx_old * vx_old);
          v[p].x -= V;
        }
        while (g < lo[G]) {
          g += L[G]; q.x += lees_offset;
          const double vx_old = v[p].x + 0.5 * setup.dt * f[p].x * inv_m[p];
          const double vx_new = vx_old + V;
          dke += 0.5 * m[p] * (vx_new * vx_new - vx_old * vx_old);
          v[p].x += V;
        }
      }
      if (periodic(0)) q.x -= L[0] * std::floor((q.x - lo[0]) / L[0]);
      if (DIM == 3) q.y -= L[1] * std::floor((q.y - lo[1]) / L[1]);
    }
    ext_work += dke;
  }

  void rebuild() {
    const std::size_t N = n();
    wrap_positions();
    // cells
    int nc[3] = {1, 1, 1};
    double cs[3] = {1, 1, 1};
    for (int a = 0; a < DIM; ++a) {
      nc[a] = std::max(1, static_cast<int>(std::floor(L[a] / r_cut)));
      if (periodic(a) && nc[a] < 3) nc[a] = 1;
      cs[a] = L[a] / nc[a];
    }
    if (lees() && nc[G] == 1) nc[0] = 1, cs[0] = L[0];
    for (int a = 0; a < DIM; ++a) {
      if (periodic(a) && L[a] < 2 * r_cut)
        throw InputError("box edge " + std::to_string(L[a]) + " m along axis " + std::to_string(a) +
                         " is shorter than twice the neighbour cutoff " + std::to_string(r_cut) +
                         " m: too few particles for a periodic box");
    }
    auto cell_coord = [&](double q, int a) {
      int c = static_cast<int>(std::floor((q - lo[a]) / cs[a]));
      return std::clamp(c, 0, nc[a] - 1);
    };
    const int ncell = nc[0] * nc[1] * nc[2];
    std::vector<std::int32_t> cell_of(N), count(ncell + 1, 0);
    for (std::size_t p = 0; p < N; ++p) {
      const int c = cell_coord(x[p].x, 0) + nc[0] * (cell_coord(x[p].y, 1) + nc[1] * (DIM == 3 ? cell_coord(x[p].z, 2) : 0));
      cell_of[p] = c;
      ++count[c + 1];
    }
    for (int c = 0; c < ncell; ++c) count[c + 1] += count[c];
    std::vector<std::int32_t> perm(N), fill(count.begin(), count.end() - 1);
    for (std::size_t p = 0; p < N; ++p) perm[fill[cell_of[p]]++] = static_cast<std::int32_t>(p);
    // reorder particles (stable counting sort by cell: deterministic)
    permute_particles(perm);
    this->permute_walls(perm, n_walls());
    const std::vector<std::int32_t>& cell_start = count;  // after the sort, cell c = [start[c], start[c+1])

    // pairs, row by row (row = the lower index), rows split among threads, concatenated in order
    const int nt = setup.threads;
    std::vector<std::vector<std::int32_t>> bi(nt), bj(nt);
    const double skin = setup.skin;
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
      const int tid = omp_get_thread_num();
      const std::size_t r0 = N * tid / nt, r1 = N * (tid + 1) / nt;
      auto& oi = bi[tid];
      auto& oj = bj[tid];
      oi.reserve((r1 - r0) * 8); oj.reserve((r1 - r0) * 8);
      for (std::size_t r = r0; r < r1; ++r) {
        const Vec3 xr = x[r];
        const int c1 = cell_coord(xr.y, 1), c2 = DIM == 3 ? cell_coord(xr.z, 2) : 0;
        const int cg = G == 1 ? c1 : c2;
        for (int dg = -1; dg <= 1; ++dg) {
          if (nc[G] == 1 && dg != 0) continue;
          int ng = cg + dg;
          double xs = xr.x;  // where j's x is searched around
          if (ng < 0 || ng >= nc[G]) {
            if (!lees()) continue;
            if (ng >= nc[G]) { ng -= nc[G]; xs = xr.x - lees_offset; } else { ng += nc[G]; xs = xr.x + lees_offset; }
            xs = xs - L[0] * std::floor((xs - lo[0]) / L[0]);
          }
          const int cx = nc[0] == 1 ? 0 : std::clamp(static_cast<int>(std::floor((xs - lo[0]) / cs[0])), 0, nc[0] - 1);
          const int other = DIM == 3 ? 1 : 2;  // the periodic axis besides x (3D: y)
          const int co = DIM == 3 ? c1 : 0;
          const bool px = periodic(0);
          for (int dox = -1; dox <= 1; ++dox) {
            if (nc[0] == 1 && dox != 0) continue;
            if (!px && (cx + dox < 0 || cx + dox >= nc[0])) continue;
            const int ix = (cx + dox + nc[0]) % nc[0];
            for (int doo = -1; doo <= 1; ++doo) {
              if ((DIM == 2 || nc[other] == 1) && doo != 0) continue;
              const int io = DIM == 3 ? (co + doo + nc[other]) % nc[other] : 0;
              const int c = DIM == 3 ? ix + nc[0] * (io + nc[1] * ng) : ix + nc[0] * ng;
              for (int q = cell_start[c]; q < cell_start[c + 1]; ++q) {
                if (static_cast<std::size_t>(q) <= r) continue;
                int s;
                const Vec3 d = separation(xr, x[q], s);
                const double rc = R[r] + R[q] + skin;
                if (norm2(d) < rc * rc) {
                  if (id[r] < id[q]) { oi.push_back(static_cast<std::int32_t>(r)); oj.push_back(q); }
                  else { oi.push_back(q); oj.push_back(static_cast<std::int32_t>(r)); }
                }
              }
            }
          }
        }
      }
    }
    std::size_t P = 0;
    for (int k = 0; k < nt; ++k) P += bi[k].size();
    std::vector<std::int32_t> npi, npj;
    npi.reserve(P); npj.reserve(P);
    for (int k = 0; k < nt; ++k) {
      npi.insert(npi.end(), bi[k].begin(), bi[k].end());
      npj.insert(npj.end(), bj[k].begin(), bj[k].end());
    }
    // the histories carried to the new list, the incidence rebuilt (pair_list.hpp)
    this->replace_pairs(std::move(npi), std::move(npj), perm, N, nt);
    partition_work();
    if (!lees()) {
      wall_near.assign(N, 0);
      wall_near_list.clear();
      for (int wl = 0; wl < n_walls(); ++wl) wall_build[wl] = wall_plane(wl);
      for (std::size_t p = 0; p < N; ++p) {
        const double reach = R[p] + skin;
        bool near = false;
        for (int wl = 0; wl < n_walls(); ++wl) {
          const double q = comp(x[p], wall_axis(wl));
          near = near || (wl % 2 == 0 ? q - wall_build[wl] : wall_build[wl] - q) < reach || wall_touch[wl][p];
        }
        wall_near[p] = near ? 1 : 0;
        if (near) wall_near_list.push_back(static_cast<std::int32_t>(p));
      }
    }
    x0 = x;
  }

  // ---------------------------------------------------------------------------------------------
  // Forces

  // Final evaluation of a separating pair at δ = 0 (see pair_block); energy only.
  void release(const Model& mdl, std::size_t k, std::int32_t i, std::int32_t j, const Vec3& d, double s, double V,
               double dt, Accum& a) {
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
  void release_wall(const Model& mdl, int wl, std::size_t p, const Body& bi, const Body& bw, const Vec3& pw, const Vec3& nw,
                    Accum& a) {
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
  static constexpr int kChunk = 128;
  struct Chunk {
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

  // Pass 1 for the listed pairs (ppi[q], ppj[q]), q < nw. Member loads by index (an aggregate copy
  // of a particle's Vec3 would not vectorise).
  void separations(const std::int32_t* __restrict ppi, const std::int32_t* __restrict ppj, int nw,
                   Chunk& __restrict b) const {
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
  static constexpr int kPad = 8;  // the widest vector of doubles (AVX-512); a multiple of narrower ones
  static_assert(kChunk % kPad == 0);
  template <bool Measure>
  [[gnu::flatten]] void evaluate_chunk(const Model& mdl_in, Chunk& __restrict b, double dt) const {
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
  template <bool Measure>
  void flush_chunk(const Model& mdl, Chunk& b, double V, std::int32_t own_end, Accum& a) {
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
        a.stress[0] += F.x * d.x; a.stress[1] += F.y * d.y; a.stress[2] += F.z * d.z;
        a.stress[3] += 0.5 * (F.x * d.y + F.y * d.x);
        a.stress[4] += 0.5 * (F.x * d.z + F.z * d.x);
        a.stress[5] += 0.5 * (F.y * d.z + F.z * d.y);
        a.stress[6] += 0.5 * (F.x * d.y - F.y * d.x);
        a.stress[7] += 0.5 * (F.x * d.z - F.z * d.x);
        a.stress[8] += 0.5 * (F.y * d.z - F.z * d.y);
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
  void flush_ghost_chunk(const Chunk& b, std::int32_t own_begin) {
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
  template <bool Measure>
  void ghost_block(int tid) {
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
  template <bool Measure>
  void pair_block(std::size_t k0, std::size_t k1, std::int32_t own_end, Accum& acc) {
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

  // Wall contacts of particle p (walls, box): the wall is a Body with R = m = I = ∞, evaluated
  // by its wall model (the pair model unless the case gives the walls their own parameters).
  template <bool Measure>
  [[gnu::flatten]] void wall_contacts(std::size_t p, Accum& acc) {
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
        acc.stress[0] += F.x * d.x; acc.stress[1] += F.y * d.y; acc.stress[2] += F.z * d.z;
        acc.stress[3] += 0.5 * (F.x * d.y + F.y * d.x);
        acc.stress[4] += 0.5 * (F.x * d.z + F.z * d.x);
        acc.stress[5] += 0.5 * (F.y * d.z + F.z * d.y);
        acc.stress[6] += 0.5 * (F.x * d.y - F.y * d.x);
        acc.stress[7] += 0.5 * (F.x * d.z - F.z * d.x);
        acc.stress[8] += 0.5 * (F.y * d.z - F.z * d.y);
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

  // ---------------------------------------------------------------------------------------------
  // The contacts of this instant for the micro-structure measures (fabric.hpp), in pair order
  // then wall order. Every touching pair and wall contact is evaluated once more by the model on
  // a copy of its history, with the present positions and velocities: the state is left as it
  // is (the run is the same with or without this), and the forces are those the next step
  // starts from — within one step's spring increment of the last step's.
  ContactSet contact_set() const {
    ContactSet out;
    out.dim = DIM;
    out.n_particles = n();
    out.volume = volume();
    out.shear_axis_g = G;
    const auto record = [&](const Model& mdl, std::int64_t id_i, std::int64_t id_j, const ContactKinematics& kin,
                            const Vec3& branch, const ContactOutput& o) {
      ContactRecord c;
      c.id_i = id_i;
      c.id_j = id_j;
      c.n = kin.n;
      c.branch = branch;
      c.f_n = o.normal.f;
      c.f_t = o.tangential.f;
      const double limit = mdl.tangential.static_limit(o.normal);
      c.friction_mobilisation = limit > 0 ? norm(o.tangential.f) / limit : 0.0;
      c.sliding = o.tangential.slipping;
      const double mmax = o.rolling.max_torque;
      c.rolling_mobilisation = std::isfinite(mmax) && mmax > 0 ? norm(o.rolling.torque_i) / mmax
                                                               : std::numeric_limits<double>::quiet_NaN();
      out.contacts.push_back(c);
    };
    const double V = shear_rate * L[G];
    for (std::size_t k = 0; k < pi.size(); ++k) {
      if (!touch[k]) continue;
      const std::int32_t i = pi[k], j = pj[k];
      int s = 0;
      const Vec3 d = separation(x[i], x[j], s);
      if (norm2(d) >= (R[i] + R[j]) * (R[i] + R[j])) continue;
      Vec3 vj = v[j];
      vj.x += s * V;
      const Body bi{d, v[i], w[i], R[i], m[i], I[i]};
      const Body bj{Vec3{}, vj, w[j], R[j], m[j], I[j]};
      ContactGeometry geo = sphere_sphere_geometry(bi, bj);
      const ContactKinematics kin = make_kinematics(geo, bi, bj, setup.dt);
      State h = hist[k];
      record(model, id[i], id[j], kin, d, model.evaluate(kin, h));
    }
    if (!lees()) {
      constexpr double inf = std::numeric_limits<double>::infinity();
      for (int wl = 0; wl < n_walls(); ++wl)
        for (const std::int32_t p : wall_near_list) {
          if (wall_gap(wl, p) >= R[p]) continue;
          const auto [pw, nw, vw] = wall_body(wl, p);
          const Body bi{x[p], v[p], w[p], R[p], m[p], I[p]};
          const Body bw{pw, vw, Vec3{}, inf, inf, inf};
          const ContactGeometry geo = sphere_wall_geometry(bi, pw, nw);
          const ContactKinematics kin = make_kinematics(geo, bi, bw, setup.dt);
          State h = wall_hist[wl][p];
          record(wall_model[wl], id[p], -1 - wl, kin, kin.a_i * nw, wall_model[wl].evaluate(kin, h));
        }
    }
    return out;
  }

  std::vector<Accum> pair_acc, wall_acc;  // per row block (work_partition.hpp)

  // Rebuilds the threads' shares from the pair list (after a rebuild or a checkpoint read).
  void partition_work() {
    work.build(pi, pj, n(), setup.threads);
    ghost_hist.resize(work.n_ghosts());
  }

  // Thread tid's part of a force evaluation: its ghost pairs, its rows' pairs, its particles' walls.
  template <bool Measure>
  void thread_forces(int tid) {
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

  template <bool Measure>
  void compute_forces() {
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

  // ---------------------------------------------------------------------------------------------
  // Time step

  struct Failure {
    bool failed = false;
    std::string message;
  };

  // v += kick_factor a Δt (the fused half kicks), then x += v Δt if drift.
  // Returns the largest squared displacement relative to the imposed flow since the rebuild;
  // `bad` is set if any position or spin is not finite (NaN compares false).
  double kick_drift(double kick_factor, bool drift, double dstrain, bool& bad) {
    const double dt = setup.dt;
    const std::size_t N = n();
    const int nt = setup.threads;
    double max_u2 = 0;
    int nbad = 0;
    const double gm = g_mid();
    const double sb = strain_since_build + dstrain;
    Vec3* __restrict px = x.data();
    Vec3* __restrict pv = v.data();
    Vec3* __restrict pw = w.data();
    const Vec3* __restrict pf_ = f.data();
    const Vec3* __restrict pt_ = t.data();
    const Vec3* __restrict px0 = x0.data();
    const double* __restrict pim = inv_m.data();
    const double* __restrict piI = inv_I.data();
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1) reduction(max : max_u2) reduction(+ : nbad)
    for (std::size_t p = 0; p < N; ++p) {
      pv[p] += (kick_factor * dt * pim[p]) * pf_[p];
      pw[p] += (kick_factor * dt * piI[p]) * pt_[p];
      if constexpr (DIM == 2) { pw[p].x = 0; pw[p].y = 0; }
      if (drift) {
        px[p] += dt * pv[p];
        Vec3 u = px[p] - px0[p];
        u.x -= sb * (comp(px0[p], G) - gm);
        const double u2 = norm2(u);
        max_u2 = std::max(max_u2, u2);
        if (!(u2 + norm2(pw[p]) <= 1e300)) ++nbad;
      }
    }
    bad = nbad > 0;
    return max_u2;
  }

  // The first non-finite quantity (particle, name) or none.
  Failure check_finite() const {
    for (std::size_t p = 0; p < n(); ++p) {
      const char* q = nullptr;
      if (!is_finite(f[p])) q = "force";
      else if (!is_finite(t[p])) q = "torque";
      else if (!is_finite(x[p])) q = "position";
      else if (!is_finite(v[p])) q = "velocity";
      else if (!is_finite(w[p])) q = "angular velocity";
      if (q) {
        return {true, std::string(q) + " of particle id " + std::to_string(id[p]) + " is not finite at step " +
                          std::to_string(step_count) + " (time " + format_number(time) + " s)"};
      }
    }
    return {};
  }

  // Full-step velocity for outputs: v(t) = v(t − ½Δt) + ½ a(t) Δt.
  Vec3 v_full(std::size_t p) const { return v[p] + (0.5 * setup.dt * inv_m[p]) * f[p]; }
  Vec3 w_full(std::size_t p) const {
    Vec3 r = w[p] + (0.5 * setup.dt * inv_I[p]) * t[p];
    if (DIM == 2) { r.x = 0; r.y = 0; }
    return r;
  }

  // Kinetic energies (translational, rotational) at full step, block-summed.
  void kinetic(double& ke_t, double& ke_r) const {
    const std::size_t N = n();
    const std::size_t nb = (N + kBlock - 1) / kBlock;
    std::vector<double> bt(nb, 0.0), br(nb, 0.0);
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t p = b * kBlock; p < std::min(N, (b + 1) * kBlock); ++p) {
        bt[b] += 0.5 * m[p] * norm2(v_full(p));
        const Vec3 wf = w_full(p);
        br[b] += 0.5 * I[p] * norm2(wf);
      }
    ke_t = 0; ke_r = 0;
    for (std::size_t b = 0; b < nb; ++b) { ke_t += bt[b]; ke_r += br[b]; }
  }

  // Kinetic stress Σ m v' ⊗ v' with v' the velocity about the imposed flow.
  void kinetic_stress(double s[6]) const {
    for (int c = 0; c < 6; ++c) s[c] = 0;
    for (std::size_t p = 0; p < n(); ++p) {
      Vec3 u = v_full(p);
      u.x -= flow_vx(x[p]);
      s[0] += m[p] * u.x * u.x; s[1] += m[p] * u.y * u.y; s[2] += m[p] * u.z * u.z;
      s[3] += m[p] * u.x * u.y; s[4] += m[p] * u.x * u.z; s[5] += m[p] * u.y * u.z;
    }
  }

  // Affine stretch of axis a by factor sf about lo[a] (servo, compression), with the virial of
  // the last measure step (Accum::stress, stress_elastic_normal). The boundary's work on the
  // contacts is −(sf − 1) Σ F_a d_a, but the remap moves positions at zero relative velocity, so
  // only the elastic normal forces' part, −(sf − 1) Σ F_n^el n_a d_a, reaches anything the ledger
  // holds (the overlaps change, and with them the normal springs' energy or, on a plastic
  // branch, the law's booked dissipation). The rest — the normal dashpots' part and the
  // tangential forces' (their springs, and the rolling and twisting ones, integrate relative
  // velocities) — is received by nothing: it is booked as `remap_work` (J, reported apart: an
  // inconsistency of the affine remap itself, not a loss of any law). The springs' share is
  // booked as external work to second order, + ½ (sf − 1)² Σ k_n d_a⁴/|d|² (the trapezoid of
  // their force over the jump), `remap_k_aa` being that sum (Accum::remap_stiffness).
  void stretch_axis(int a, double sf, double sigma_aa_V, double sigma_el_aa_V, double remap_k_aa) {
    const double l0 = lo[a];
    for (std::size_t p = 0; p < n(); ++p) {
      comp(x[p], a) = l0 + (comp(x[p], a) - l0) * sf;
      comp(x0[p], a) = l0 + (comp(x0[p], a) - l0) * sf;
    }
    L[a] *= sf;
    ext_work += -(sf - 1.0) * sigma_el_aa_V + 0.5 * (sf - 1.0) * (sf - 1.0) * remap_k_aa;
    remap_work += -(sf - 1.0) * (sigma_aa_V - sigma_el_aa_V);
    stretch_since_build += std::abs(sf - 1.0);
  }

  bool needs_rebuild(double max_u2, double dstrain) const {
    const double aff = (std::abs(strain_since_build + dstrain) + stretch_since_build) * r_cut;
    bool rb = 2.0 * std::sqrt(max_u2) + aff >= 0.95 * setup.skin;
    if (!lees()) {
      // a particle not near a wall at the rebuild was ≥ R + skin from it: it can touch only after
      // it and the wall have closed the skin between them (the wall moves with the servo)
      double shift = 0;
      for (int wl = 0; wl < n_walls(); ++wl) shift = std::max(shift, std::abs(wall_plane(wl) - wall_build[wl]));
      rb = rb || std::sqrt(max_u2) + shift >= 0.95 * setup.skin;
    }
    return rb;
  }

  // One step: kick + drift, boundary motion, rebuild if needed, forces. Before the first step
  // call start().
  template <bool Measure>
  bool step() {
    const double dt = setup.dt;
    const double dstrain = shear_rate * dt;
    bool bad = false;
    const double max_u2 = kick_drift(1.0, true, dstrain, bad);
    time += dt;
    ++step_count;
    if (lees()) {
      lees_offset += shear_rate * L[G] * dt;
      lees_offset -= L[0] * std::floor(lees_offset / L[0]);
    } else {
      // the walls move along their axes (bottom/low first: lo moves, L takes the difference)
      for (int wl = 0; wl < n_walls(); wl += 2) {
        const int a = wall_axis(wl);
        const double v_lo = comp(wall_vel[wl], a), v_hi = comp(wall_vel[wl + 1], a);
        if (v_lo != 0.0) lo[a] += v_lo * dt;
        L[a] += (v_hi - v_lo) * dt;
      }
    }
    strain += dstrain;
    if (bad) return false;
    const bool rb = needs_rebuild(max_u2, dstrain);
    strain_since_build += dstrain;
    if (rb) rebuild();
    compute_forces<Measure>();
    const double chk = last.diss[0] + last.diss[1] + last.diss[2] + last.diss[3] + last.ext_power;
    return std::isfinite(chk);
  }

  void start() {
    rebuild();
    compute_forces<true>();
    // between steps v holds v(t − ½Δt): the first step's kick then gives v(½Δt) = v(0) + ½ a(0) Δt
    bool bad = false;
    kick_drift(-0.5, false, 0.0, bad);
  }

  // The engine's arrays, capacity × element size, bytes (Timing::solver_bytes).
  std::size_t memory_bytes() const {
    return ParticleStore::memory_bytes() + Pairs::memory_bytes() + Walls::memory_bytes() + work.memory_bytes() +
           ghost_hist.capacity() * sizeof(State) + (pair_acc.capacity() + wall_acc.capacity()) * sizeof(Accum);
  }

  std::size_t contacts_now() const {
    return static_cast<std::size_t>(last.n_contacts + last.n_wall_contacts);
  }
};

}  // namespace rollbench::assemblies::detail
