// rollbench — the assembly solver's work partition among threads (owner computes). Internal to
// rollbench_assemblies; used by the engine (engine.hpp), rebuilt with the pair list.
//
// The pair list is stored row by row: the row of pair k is the lower of its two particle indices,
// rows ascending (parts/neighbour_search.hpp). Rows are grouped in blocks of kRowBlock consecutive
// particles; a block is the unit of the ledger's sums (one Accum per block, added in block order)
// and of the thread split, so both are the same whatever the number of threads.
//
// Thread t owns a contiguous range of blocks, hence of particles [first_particle(t),
// end_particle(t)), balanced by pair count. It evaluates every pair of its own rows (writes their
// histories, books their ledger) and applies the forces to the particles it owns. A pair whose
// other particle belongs to a later thread (a cross pair) is also evaluated by that thread, from a
// copy of the history taken before the step (a ghost pair: forces on its own particle only). Both
// evaluations see the same inputs, so they give the same bits; each particle receives its pairs in
// ascending pair order — its ghost pairs come from earlier rows than any of its own — as in a
// serial scatter. The forces are therefore bit-identical for any number of threads, without
// per-pair force slots or a gather.
//
// Source: the owner-computes decomposition of parallel MD codes (e.g. LAMMPS's `newton off`
// across processor boundaries, where pairs spanning two domains are computed by both). Units: none.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rollbench::assemblies::detail {

inline constexpr std::size_t kRowBlock = 256;  // particles (rows) per ledger block and thread-split unit

class WorkPartition {
 public:
  // From a pair list pi, pj over N particles (rows ascending), for `threads` threads.
  // Throws std::invalid_argument if a pair's row is below the previous pair's.
  void build(std::span<const std::int32_t> pi, std::span<const std::int32_t> pj, std::size_t N, int threads) {
    const std::size_t P = pi.size();
    const int T = std::max(1, threads);
    n_ = N;
    // row_start_[r] = first pair of row r (CSR)
    row_start_.assign(N + 1, 0);
    std::int32_t prev = 0;
    for (std::size_t k = 0; k < P; ++k) {
      const std::int32_t r = std::min(pi[k], pj[k]);
      if (r < prev)
        throw std::invalid_argument("pair " + std::to_string(k) + " has row " + std::to_string(r) +
                                    ", below the previous pair's row " + std::to_string(prev) +
                                    " (the pair list must be stored row by row, rows ascending)");
      prev = r;
      ++row_start_[static_cast<std::size_t>(r) + 1];
    }
    for (std::size_t r = 0; r < N; ++r) row_start_[r + 1] += row_start_[r];
    // thread t starts at the first block whose pairs begin at or after t P / T
    const std::size_t nb = blocks();
    thread_block_.assign(static_cast<std::size_t>(T) + 1, nb);
    thread_block_[0] = 0;
    for (int t = 1; t < T; ++t) {
      const std::size_t want = P * static_cast<std::size_t>(t) / static_cast<std::size_t>(T);
      std::size_t b = thread_block_[static_cast<std::size_t>(t) - 1];
      while (b < nb && static_cast<std::size_t>(row_start_[particle_of_block(b)]) < want) ++b;
      thread_block_[static_cast<std::size_t>(t)] = b;
    }
    // ghost pairs: a pair whose other particle belongs to a later thread than its row, listed for
    // the other particle's thread, ascending pair index
    std::vector<int> owner(N);
    for (int t = 0; t < T; ++t)
      for (std::size_t p = first_particle(t); p < end_particle(t); ++p) owner[p] = t;
    ghost_start_.assign(static_cast<std::size_t>(T) + 1, 0);
    for (std::size_t k = 0; k < P; ++k) {
      const std::int32_t r = std::min(pi[k], pj[k]), o = std::max(pi[k], pj[k]);
      if (owner[o] != owner[r]) ++ghost_start_[static_cast<std::size_t>(owner[o]) + 1];
    }
    for (int t = 0; t < T; ++t) ghost_start_[static_cast<std::size_t>(t) + 1] += ghost_start_[static_cast<std::size_t>(t)];
    ghost_k_.resize(ghost_start_.back());
    ghost_i_.resize(ghost_start_.back());
    ghost_j_.resize(ghost_start_.back());
    std::vector<std::size_t> fill(ghost_start_.begin(), ghost_start_.end() - 1);
    for (std::size_t k = 0; k < P; ++k) {
      const std::int32_t r = std::min(pi[k], pj[k]), o = std::max(pi[k], pj[k]);
      if (owner[o] == owner[r]) continue;
      const std::size_t g = fill[static_cast<std::size_t>(owner[o])]++;
      ghost_k_[g] = static_cast<std::int32_t>(k);
      ghost_i_[g] = pi[k];
      ghost_j_[g] = pj[k];
    }
  }

  int threads() const { return static_cast<int>(thread_block_.size()) - 1; }
  std::size_t blocks() const { return (n_ + kRowBlock - 1) / kRowBlock; }
  std::size_t particle_of_block(std::size_t b) const { return std::min(n_, b * kRowBlock); }
  // pairs of block b: [pair_begin(b), pair_begin(b + 1))
  std::size_t pair_begin(std::size_t b) const { return static_cast<std::size_t>(row_start_[particle_of_block(b)]); }

  std::size_t first_block(int t) const { return thread_block_[static_cast<std::size_t>(t)]; }
  std::size_t end_block(int t) const { return thread_block_[static_cast<std::size_t>(t) + 1]; }
  std::size_t first_particle(int t) const { return particle_of_block(first_block(t)); }
  std::size_t end_particle(int t) const { return particle_of_block(end_block(t)); }

  // thread t's ghost pairs: entries [ghost_begin(t), ghost_begin(t + 1)) of the ghost arrays
  std::size_t ghost_begin(int t) const { return ghost_start_[static_cast<std::size_t>(t)]; }
  std::size_t n_ghosts() const { return ghost_k_.size(); }
  const std::int32_t* ghost_pair() const { return ghost_k_.data(); }  // the pair index
  const std::int32_t* ghost_i() const { return ghost_i_.data(); }     // its pi
  const std::int32_t* ghost_j() const { return ghost_j_.data(); }     // its pj

  // the partition's arrays, capacity × element size, bytes
  std::size_t memory_bytes() const {
    return row_start_.capacity() * sizeof(std::int32_t) + (thread_block_.capacity() + ghost_start_.capacity()) * sizeof(std::size_t) +
           (ghost_k_.capacity() + ghost_i_.capacity() + ghost_j_.capacity()) * sizeof(std::int32_t);
  }

 private:
  std::size_t n_ = 0;
  std::vector<std::int32_t> row_start_;
  std::vector<std::size_t> thread_block_{0, 0};
  std::vector<std::size_t> ghost_start_{0, 0};
  std::vector<std::int32_t> ghost_k_, ghost_i_, ghost_j_;
};

}  // namespace rollbench::assemblies::detail
