#!/usr/bin/env bash
# Seed 003's micro-structure trends against the rolling friction (issue 13 part 2), resumable
# across sessions and machines.
#   results/seed003/run.sh               build, then run (or resume) one sweep per mu_r of
#                                        presets/ (EPSD, Lees-Edwards shear; fabric.csv in every
#                                        case), committing this folder after each finished sweep
#   results/seed003/run.sh --no-commit   the same without git commits
#   ROLLBENCH_JOBS=1 results/seed003/run.sh   one case at a time (default: one per core)
#   ROLLBENCH_BIN=FILE ROLLBENCH_BIN_COMMIT=SHA results/seed003/run.sh   that binary (built from
#                                        commit SHA), no build first
# After each sweep trend.py rewrites trend.csv and trend.md from every finished case. Every
# (re)start and end is logged in RUN.md with the command, commit, date, machine and wall time;
# every case's result.json names the commit of the binary that computed it (rollbench_commit).
# The snapshots (LAMMPS dumps and their .contacts files) are not committed (.gitignore).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
commit_results=1
[[ "${1:-}" == "--no-commit" ]] && commit_results=0
source "$repo/results/lib.sh"
rb_binary
cd "$repo"
# spread over the range first, so that a partial run already shows the trends
for mu in 0 0.2 0.6 1 0.1 0.4 0.05; do
  name="mu_$mu"
  preset="$here/presets/$name.json"
  out="$here/sweeps/$name"
  cmd="rollbench sweep --preset results/seed003/presets/$name.json --out results/seed003/sweeps/$name --resume --jobs $jobs --quiet"
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  echo "- $start: \`$cmd\` at commit $ROLLBENCH_COMMIT on $machine (started)" >>"$here/RUN.md"
  rc=0
  "$bin" sweep --preset "$preset" --out "$out" --resume --jobs "$jobs" --quiet || rc=$?
  echo "- $(date -u +%FT%TZ): $name ended with exit code $rc after $(( $(date +%s) - t0 )) s wall time" >>"$here/RUN.md"
  python3 "$here/trend.py" >/dev/null || true
  rb_commit "results/seed003: $name finished (exit $rc)"
done
