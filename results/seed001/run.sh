#!/usr/bin/env bash
# Seed 001's alpha table (issue 13 part 1): the paper preset of `rollbench biaxial` (6,556 disks,
# Iwashita-Oda alpha in {0, 0.001, 0.01, 0.1, 0.2, 0.5, 1}, mu = 0.6, sigma3 = 1 MPa, 3 packings),
# then the quasi-static check (alpha = 0 and 1, three packings, at half the inertial number), then the
# same samples through Model 5 (luding_spring) and EPSD at Iwashita-Oda's strength (--law, mu_r =
# 2 alpha, alpha 0.1 and 0.5; docs/biaxial.md 8.6), then packings 3-5 of the alpha table.
# Resumable across sessions and machines: a finished case (its result.json) is never recomputed,
# and this folder is committed after every finished case.
#   results/seed001/run.sh               build, then run (or resume) every case
#   results/seed001/run.sh --no-commit   the same without git commits
#   ROLLBENCH_JOBS=1 results/seed001/run.sh   one case at a time (default: one per core)
#   ROLLBENCH_BIN=FILE ROLLBENCH_BIN_COMMIT=SHA results/seed001/run.sh   that binary, no build
# Each case's command: rollbench biaxial --preset paper --alpha A --packing K --out results/seed001/paper
# (the rate check: --inertial-number 1.25e-4 --out results/seed001/rate_half; the other laws:
# --law L, whose cases go to results/seed001/paper/L). Every start and end
# is logged in RUN.md (command, commit, date, machine, wall time); each result.json names the
# commit of the binary (rollbench_commit). The tables: paper/table.md (rewritten by every case).
# Snapshots (snapshot.dump and .contacts) are not committed (.gitignore).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
commit_results=1
[[ "${1:-}" == "--no-commit" ]] && commit_results=0
source "$repo/results/lib.sh"
rb_binary
export here repo bin machine commit_results
cd "$repo"

one_case() {  # ALPHA PACKING OUT [EXTRA OPTIONS...]
  local a=$1 k=$2 out=$3; shift 3
  local cmd="rollbench biaxial --preset paper --alpha $a --packing $k --out results/seed001/$out $* --quiet"
  # a finished case is skipped here, without a line in RUN.md or a commit (rollbench would reuse it)
  local dir="$here/$out" prev=""
  for x in "$@"; do [[ $prev == --law ]] && dir="$dir/$x"; prev=$x; done
  [[ -f "$dir/alpha_$a/p$k/result.json" ]] && return 0
  local t0; t0=$(date +%s)
  local rc=0
  # another folder (rate_half) starts from the paper preset's sample when it exists: the same file
  # the preparation would write (it is deterministic from the preset's seed), without its cost
  if [[ $out != paper && -f "$here/paper/samples/p$k.sample" && ! -f "$here/$out/samples/p$k.sample" ]]; then
    mkdir -p "$here/$out/samples" && cp "$here/paper/samples/p$k.sample" "$here/$out/samples/"
  fi
  "$bin" biaxial --preset paper --alpha "$a" --packing "$k" --out "$here/$out" "$@" --quiet || rc=$?
  {
    flock 9
    echo "- $(date -u +%FT%TZ): \`$cmd\` at commit $ROLLBENCH_COMMIT on $machine: exit $rc after $(( $(date +%s) - t0 )) s wall time" >>"$here/RUN.md"
    rb_commit "results/seed001: $out alpha $a packing $k${*:+ ($*)} (exit $rc)" || true
  } 9>"$here/.commit.lock"
}
export -f one_case rb_commit
echo "- $(date -u +%FT%TZ): results/seed001/run.sh started ($jobs jobs) at commit $ROLLBENCH_COMMIT on $machine" >>"$here/RUN.md"
# alpha spread over the range first; the packings of one alpha side by side (each packing's
# sample is prepared by the first case that needs it)
{
  for a in 0 1 0.1 0.01 0.2 0.5 0.001; do for k in 0 1 2; do echo "$a $k paper"; done; done
  for a in 0 1; do for k in 0 1 2; do echo "$a $k rate_half --inertial-number 1.25e-4"; done; done
  for a in 0.1 0.5; do for k in 0 1 2; do for law in luding_spring epsd; do echo "$a $k paper --law $law"; done; done; done
  # three more packings of the alpha table (6 in all), for the band figures, which exist only where
  # a packing's band is distinct
  for a in 0 1 0.1 0.01 0.2 0.5 0.001; do for k in 3 4 5; do echo "$a $k paper --packings 6"; done; done
} | xargs -P "$jobs" -L 1 bash -c 'one_case "$@"' _
echo "- $(date -u +%FT%TZ): results/seed001/run.sh ended" >>"$here/RUN.md"
