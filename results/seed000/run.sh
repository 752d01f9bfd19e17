#!/usr/bin/env bash
# The decisive run of seed 000's question (issue 9), resumable across sessions and machines.
#   results/seed000/run.sh            build, then run (or resume) the `decisive` preset in this
#                                     folder, committing every finished case as it finishes
#   results/seed000/run.sh --no-commit   the same without git commits
#   ROLLBENCH_JOBS=1 results/seed000/run.sh   one case at a time (default: one per core)
# The sweep folder is results/seed000/sweep (plan.json, samples/, cases/, tables); the decision
# (verdict.csv, verdict.md, did_packings.csv, seed_000_claims.csv, plots/) is copied up into
# results/seed000/. A fresh clone resumes from the committed cases (`--resume` recomputes only
# unfinished ones). Every
# (re)start is logged in RUN.md with the command, commit, date, machine and wall time; every
# case's result.json names the commit of the binary that computed it (rollbench_commit).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
commit_results=1
[[ "${1:-}" == "--no-commit" ]] && commit_results=0
"$repo/run.sh" build
# the run's binary is frozen at its start: a rebuild of the tree while it runs changes nothing
bin="$(mktemp -d)/rollbench"
cp "${ROLLBENCH_BUILD_DIR:-$repo/build}/app/rollbench" "$bin"
jobs="${ROLLBENCH_JOBS:-$(nproc)}"   # cases run concurrently (default: one per core)
export ROLLBENCH_COMMIT="$(git -C "$repo" rev-parse HEAD)$(git -C "$repo" diff --quiet HEAD -- . ':!results' || echo '+uncommitted')"
cmd="rollbench sweep --preset decisive --out results/seed000/sweep --resume --jobs $jobs --quiet"
sweep="$here/sweep"
publish() {  # the decision of the cases finished so far, copied up next to RUN.md
  "$bin" sweep --preset decisive --out "$sweep" --tables-only >/dev/null 2>&1 || return 0
  for f in verdict.csv verdict.md did_packings.csv seed_000_claims.csv hold_creep.csv decorrelation.csv; do if [[ -f "$sweep/$f" ]]; then cp "$sweep/$f" "$here/$f"; fi; done
  rm -rf "$here/plots"; cp -r "$sweep/plots" "$here/plots"
}
start=$(date -u +%FT%TZ); t0=$(date +%s)
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB"
commit_now() {  # commit only this folder (other work in the tree is left alone); retry on a busy index
  (( commit_results )) || return 0
  local n; n=$(ls "$sweep"/cases/*/result.json 2>/dev/null | wc -l)
  for _ in 1 2 3; do
    git -C "$repo" add -- "$here" 2>/dev/null &&
      git -C "$repo" commit -q -m "results/seed000: $n of $(<"$here/.n_cases") decisive cases finished ($1)" -- "$here" 2>/dev/null && return 0
    git -C "$repo" diff --cached --quiet -- "$here" 2>/dev/null && return 0  # nothing new
    sleep 5
  done
}
"$bin" sweep --preset decisive --list-cases | wc -l > "$here/.n_cases"
{
  echo "- $start: \`$cmd\` at commit $ROLLBENCH_COMMIT on $machine (started)"
} >> "$here/RUN.md"
cd "$repo"
"$bin" sweep --preset decisive --out "$sweep" --resume --jobs "$jobs" --quiet &
pid=$!
trap 'kill $pid 2>/dev/null' INT TERM
while kill -0 $pid 2>/dev/null; do
  sleep 600
  publish
  commit_now "running since $start"
done
wait $pid && rc=0 || rc=$?
publish
echo "- $(date -u +%FT%TZ): the run started $start ended with exit code $rc after $(( $(date +%s) - t0 )) s wall time" >> "$here/RUN.md"
commit_now "run of $start ended, exit $rc"
exit $rc
