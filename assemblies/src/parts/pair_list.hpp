// rollbench — the assembly solver's pair list and contact histories: the Verlet (half) list of
// pairs within R_i + R_j + skin, each pair's law state, whether it touched at the last step, the
// incidence of each particle's pairs, and the bookkeeping of the skin criterion. A part of the
// engine (engine.hpp builds the list at every rebuild); internal to rollbench_assemblies.
//
// Pairs are oriented by particle id (pi = the smaller id), so a history never changes meaning
// when particles are reordered, and stored row by row (row = the lower particle index, rows
// ascending; work_partition.hpp relies on it). A history is created zero at first touch, kept
// across rebuilds while the pair touches, and erased at separation. Units: SI.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rollbench::assemblies::detail {

template <class State>
struct PairList {
  std::vector<std::int32_t> pi, pj;  // pair k joins particles pi[k], pj[k] (id[pi] < id[pj])
  std::vector<State> hist;           // the contact laws' state of pair k
  std::vector<std::uint8_t> touch;   // 1: pair k touched at the last force evaluation
  std::vector<std::int32_t> inc_start, inc;  // incidence CSR: 2k (as pi) or 2k+1 (as pj), ascending k
  // affine deformation since the last rebuild (the skin criterion), the cutoff 2 R_max + skin (m),
  // and the rebuilds so far
  double strain_since_build = 0, stretch_since_build = 0;
  double r_cut = 0;
  std::int64_t rebuilds = 0;

  // The new list npi, npj (indices after the reorder perm: new particle k is old perm[k]) with
  // each pair's history carried from the old list where it touched, then the incidence rebuilt.
  // threads: OpenMP threads of the lookup (the result does not depend on them).
  void replace_pairs(std::vector<std::int32_t>&& npi, std::vector<std::int32_t>&& npj, const std::vector<std::int32_t>& perm,
               std::size_t N, int threads) {
    const std::size_t P = npi.size();
    std::vector<State> nh(P, State{});
    std::vector<std::uint8_t> ntouch(P, 0);
    if (!pi.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
      for (std::size_t k = 0; k < P; ++k) {
        // look the pair up among the old particle's incident pairs
        const std::int32_t oa = perm[npi[k]], ob = perm[npj[k]];
        for (std::int32_t e = inc_start[oa]; e < inc_start[oa + 1]; ++e) {
          const std::int32_t ok = inc[e] >> 1;
          if (!touch[ok]) continue;
          if ((pi[ok] == oa && pj[ok] == ob) || (pi[ok] == ob && pj[ok] == oa)) {
            nh[k] = hist[ok];
            ntouch[k] = 1;
            break;
          }
        }
      }
    }
    pi.swap(npi); pj.swap(npj); hist.swap(nh); touch.swap(ntouch);
    inc_start.assign(N + 1, 0);
    for (std::size_t k = 0; k < P; ++k) { ++inc_start[pi[k] + 1]; ++inc_start[pj[k] + 1]; }
    for (std::size_t p = 0; p < N; ++p) inc_start[p + 1] += inc_start[p];
    inc.resize(2 * P);
    std::vector<std::int32_t> pos(inc_start.begin(), inc_start.end() - 1);
    for (std::size_t k = 0; k < P; ++k) {
      inc[pos[pi[k]]++] = static_cast<std::int32_t>(2 * k);
      inc[pos[pj[k]]++] = static_cast<std::int32_t>(2 * k + 1);
    }
    strain_since_build = 0;
    stretch_since_build = 0;
    ++rebuilds;
  }

  // The part's checkpoint fields in file order (S: this part or a class built on it, const when
  // writing).
  template <class A, class S>
  static void fields(A& ar, S& s) {
    ar(s.strain_since_build, s.stretch_since_build, s.rebuilds, s.r_cut);
    ar(s.pi, s.pj, s.hist, s.touch, s.inc_start, s.inc);
  }

  std::size_t memory_bytes() const {
    return (pi.capacity() + pj.capacity() + inc_start.capacity() + inc.capacity()) * sizeof(std::int32_t) +
           hist.capacity() * sizeof(State) + touch.capacity();
  }
};

}  // namespace rollbench::assemblies::detail
