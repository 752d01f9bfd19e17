#!/bin/sh
# rollbench — does GCC vectorise the contact loop (contact_loop.hpp evaluate_chunk) for every fast-path
# combination of any_law.hpp? Compiles fast_path_probe.cpp once per combination, dimension and
# measure flag with the solver's flags (read from BUILD's flags.make) and -fopt-info, and counts
# the loops GCC distributed evaluate_chunk's loop into and those vectorised with the CPU's widest
# vectors (64 bytes with AVX-512, 32 with AVX2).
# Not a ctest (≈ 20 s of compile per line): run it after editing a fast-path law.
#   assemblies/tools/check_fast_path_vectorised.sh [BUILD_DIR] [DIMS] [MEASURE] [ROLLING]
#   e.g. assemblies/tools/check_fast_path_vectorised.sh build "2 3" "false true"
#   ROLLING: only the combinations whose rolling law's name matches this grep pattern (the law just edited)
# Prints "dim measure index normal rolling twisting: loops L, vectorised V" and exits 1 if V < L
# anywhere.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=${1:-$src/build}
dims=${2:-2 3}
measures=${3:-false true}
rolling_only=${4:-}
# the widest vectors of this CPU (-march=native): 64 bytes with AVX-512, else 32 (AVX2)
width=32
grep -q avx512f /proc/cpuinfo 2>/dev/null && width=64
flags_file="$build/assemblies/CMakeFiles/rollbench_assemblies.dir/flags.make"
[ -f "$flags_file" ] || { echo "no $flags_file: configure the build first" >&2; exit 2; }
cxx_flags=$(sed -n 's/^CXX_FLAGS = //p' "$flags_file")
cxx_includes=$(sed -n 's/^CXX_INCLUDES = //p' "$flags_file")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the first loop over the chunk's contacts inside evaluate_chunk
start=$(grep -n "::evaluate_chunk(" "$src/assemblies/src/contact_loop.hpp" | head -1 | cut -d: -f1)
line=$(awk -v s="$start" 'NR > s && /for \(int c = 0; c < n; \+\+c\)/ { print NR; exit }' "$src/assemblies/src/contact_loop.hpp")
g++ $cxx_flags $cxx_includes -DPROBE_LIST "$here/fast_path_probe.cpp" -o "$tmp/list"
status=0
for dim in $dims; do
  for measure in $measures; do
    "$tmp/list" | while read -r k normal rolling twisting; do
      if [ -n "$rolling_only" ] && ! echo "$rolling" | grep -q -- "$rolling_only"; then continue; fi
      out=$(g++ $cxx_flags $cxx_includes -DPROBE_INDEX="$k" -DPROBE_DIM="$dim" -DPROBE_MEASURE="$measure" -c \
              "$here/fast_path_probe.cpp" -o /dev/null -fopt-info-vec-optimized -fopt-info-loop-optimized 2>&1 |
            grep "contact_loop.hpp:$line:" || true)
      loops=$(echo "$out" | sed -n 's/.*split to \([0-9]*\) loops.*/\1/p' | head -1)
      loops=${loops:-1}
      vec=$(echo "$out" | grep -c "loop vectorized using $width byte vectors" || true)
      echo "${dim}D measure=$measure $k $normal $rolling $twisting: loops $loops, vectorised $vec"
      [ "$vec" -ge "$loops" ] || echo "NOT VECTORISED" >> "$tmp/fail"
    done
  done
done
[ -f "$tmp/fail" ] && status=1
exit $status
