// rollbench — compile-only probe of the fast path's contact loop (check_fast_path_vectorised.sh).
//
// Built with -DPROBE_LIST: a program that prints one line per fast-path combination, "index
// normal rolling twisting" (the lists of any_law.hpp, nothing listed here). Built with
// -DPROBE_INDEX=k -DPROBE_DIM=d -DPROBE_MEASURE=b: the engine's evaluate_chunk<b> for the k-th
// combination in dimension d, explicitly instantiated, so that GCC's -fopt-info reports on that
// one loop.
#include <cstddef>
#include <cstdio>

#include "../src/any_law.hpp"
#include "../src/engine.hpp"

namespace probe {
using namespace rollbench;
using namespace rollbench::assemblies::detail;

template <class List>
struct Size;
template <class... L>
struct Size<LawList<L...>> {
  static constexpr std::size_t value = sizeof...(L);
};
template <std::size_t I, class List>
struct At;
template <std::size_t I, class L0, class... L>
struct At<I, LawList<L0, L...>> : At<I - 1, LawList<L...>> {};
template <class L0, class... L>
struct At<0, LawList<L0, L...>> {
  using type = L0;
};

constexpr std::size_t nN = Size<FastNormalLaws>::value, nR = Size<FastRollingLaws>::value, nW = Size<FastTwistingLaws>::value;

template <std::size_t K>
using Model = ContactModel<typename At<K / (nR * nW), FastNormalLaws>::type, TangentialSpringDashpotSlider,
                           typename At<(K / nW) % nR, FastRollingLaws>::type, typename At<K % nW, FastTwistingLaws>::type>;
}  // namespace probe

#ifdef PROBE_LIST
template <std::size_t... K>
void print(std::index_sequence<K...>) {
  ((std::printf("%zu %s %s %s\n", K, probe::Model<K>::Normal::info.name.data(), probe::Model<K>::Rolling::info.name.data(),
                probe::Model<K>::Twisting::info.name.data())),
   ...);
}
int main() { print(std::make_index_sequence<probe::nN * probe::nR * probe::nW>{}); }
#else
using M = probe::Model<PROBE_INDEX>;
template void rollbench::assemblies::detail::Engine<PROBE_DIM, M>::evaluate_chunk<PROBE_MEASURE>(
    const M&, rollbench::assemblies::detail::Engine<PROBE_DIM, M>::Chunk&, double) const;
#endif
