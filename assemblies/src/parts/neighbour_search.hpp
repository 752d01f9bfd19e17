// rollbench — the assembly solver's neighbour search: a cell list of edge ≥ r_cut = 2 R_max +
// skin over the box, the particles sorted by cell (a stable counting sort: deterministic, and
// neighbours in space are neighbours in memory), then every pair within R_i + R_j + skin found
// row by row in the 3^dim cells around each particle. Periodic axes wrap; across the Lees–Edwards
// boundary the cells are searched around x ∓ the images' offset. A part of the engine
// (Engine::rebuild); its cell arrays are kept from one rebuild to the next. Internal to
// rollbench_assemblies. Units: SI.
//
// The box is read through `geo`, an object with lo[], L[] (m), lees_offset (m), lees(),
// periodic(axis) and separation(x_i, x_j, s) (the minimum-image x_i − x_j; Engine provides them).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/util/particle.hpp"

namespace rollbench::assemblies::detail {

template <int DIM>
class CellSearch {
 public:
  static constexpr int G = DIM - 1;  // gradient axis (Lees–Edwards): y in 2D, z in 3D

  // The cells over geo's box and the order of the particles at x sorted by cell: the sorted
  // particle k is particle perm[k] of x (valid until the next call).
  template <class Geo>
  const std::vector<std::int32_t>& sort(const Geo& geo, const std::vector<Vec3>& x, double r_cut) {
    const std::size_t N = x.size();
    for (int a = 0; a < 3; ++a) nc_[a] = 1, cs_[a] = 1;
    for (int a = 0; a < DIM; ++a) {
      nc_[a] = std::max(1, static_cast<int>(std::floor(geo.L[a] / r_cut)));
      if (geo.periodic(a) && nc_[a] < 3) nc_[a] = 1;
      cs_[a] = geo.L[a] / nc_[a];
    }
    if (geo.lees() && nc_[G] == 1) nc_[0] = 1, cs_[0] = geo.L[0];
    for (int a = 0; a < DIM; ++a) {
      if (geo.periodic(a) && geo.L[a] < 2 * r_cut)
        throw InputError("box edge " + std::to_string(geo.L[a]) + " m along axis " + std::to_string(a) +
                         " is shorter than twice the neighbour cutoff " + std::to_string(r_cut) +
                         " m: too few particles for a periodic box");
    }
    for (int a = 0; a < 3; ++a) lo_[a] = geo.lo[a];
    const int ncell = nc_[0] * nc_[1] * nc_[2];
    cell_of_.resize(N);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t p = 0; p < N; ++p) {
      const int c = cell_coord(x[p].x, 0) + nc_[0] * (cell_coord(x[p].y, 1) + nc_[1] * (DIM == 3 ? cell_coord(x[p].z, 2) : 0));
      cell_of_[p] = c;
      ++cell_start_[c + 1];
    }
    for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    perm_.resize(N);
    for (std::size_t p = 0; p < N; ++p) perm_[fill_[cell_of_[p]]++] = static_cast<std::int32_t>(p);
    return perm_;  // after the sort, cell c holds the particles [cell_start_[c], cell_start_[c+1])
  }

  // The pairs of the sorted particles (x, R, id: after the permutation sort() returned) within
  // R_i + R_j + skin, oriented by id (npi = the smaller id), row by row (row = the lower index,
  // rows ascending), into npi, npj. The rows are split among `threads` OpenMP threads and the
  // pieces joined in row order: the list does not depend on the thread count.
  template <class Geo>
  void find_pairs(const Geo& geo, const Vec3* x, const double* R, const std::int64_t* id, std::size_t N, double skin,
                  int threads, std::vector<std::int32_t>& npi, std::vector<std::int32_t>& npj) {
    const int nt = threads;
    // per thread: its rows' pairs (allocated here: kept, they would hold a second pair list)
    std::vector<std::vector<std::int32_t>> bi(nt), bj(nt);
    const std::int32_t* cell_start = cell_start_.data();
    const double Lx = geo.L[0], off = geo.lees_offset;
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
          if (nc_[G] == 1 && dg != 0) continue;
          int ng = cg + dg;
          double xs = xr.x;  // where j's x is searched around
          if (ng < 0 || ng >= nc_[G]) {
            if (!geo.lees()) continue;
            if (ng >= nc_[G]) { ng -= nc_[G]; xs = xr.x - off; } else { ng += nc_[G]; xs = xr.x + off; }
            xs = xs - Lx * std::floor((xs - lo_[0]) / Lx);
          }
          const int cx = nc_[0] == 1 ? 0 : std::clamp(static_cast<int>(std::floor((xs - lo_[0]) / cs_[0])), 0, nc_[0] - 1);
          const int other = DIM == 3 ? 1 : 2;  // the periodic axis besides x (3D: y)
          const int co = DIM == 3 ? c1 : 0;
          const bool px = geo.periodic(0);
          for (int dox = -1; dox <= 1; ++dox) {
            if (nc_[0] == 1 && dox != 0) continue;
            if (!px && (cx + dox < 0 || cx + dox >= nc_[0])) continue;
            const int ix = (cx + dox + nc_[0]) % nc_[0];
            for (int doo = -1; doo <= 1; ++doo) {
              if ((DIM == 2 || nc_[other] == 1) && doo != 0) continue;
              const int io = DIM == 3 ? (co + doo + nc_[other]) % nc_[other] : 0;
              const int c = DIM == 3 ? ix + nc_[0] * (io + nc_[1] * ng) : ix + nc_[0] * ng;
              for (int q = cell_start[c]; q < cell_start[c + 1]; ++q) {
                if (static_cast<std::size_t>(q) <= r) continue;
                int s;
                const Vec3 d = geo.separation(xr, x[q], s);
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
    npi.clear(); npj.clear();
    npi.reserve(P); npj.reserve(P);
    for (int k = 0; k < nt; ++k) {
      npi.insert(npi.end(), bi[k].begin(), bi[k].end());
      npj.insert(npj.end(), bj[k].begin(), bj[k].end());
    }
  }

  // the buffers' capacity × element size, bytes
  std::size_t memory_bytes() const {
    return (cell_of_.capacity() + cell_start_.capacity() + fill_.capacity() + perm_.capacity()) * sizeof(std::int32_t);
  }

 private:
  int cell_coord(double q, int a) const {
    const int c = static_cast<int>(std::floor((q - lo_[a]) / cs_[a]));
    return std::clamp(c, 0, nc_[a] - 1);
  }

  int nc_[3]{1, 1, 1};      // cells per axis
  double cs_[3]{1, 1, 1};   // cell edge per axis, m
  double lo_[3]{};          // the box's lower corner at the sort, m
  std::vector<std::int32_t> cell_of_, cell_start_, fill_, perm_;
};

}  // namespace rollbench::assemblies::detail
