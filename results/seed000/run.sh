#!/usr/bin/env bash
# The decisive run of seed 000's question (issue 9), resumable across sessions and machines.
#   results/seed000/run.sh            build, then run (or resume) the `decisive` preset in this
#                                     folder, committing every finished case as it finishes
#   results/seed000/run.sh --no-commit   the same without git commits
#   ROLLBENCH_JOBS=1 results/seed000/run.sh   one case at a time (default: one per core)
#   ROLLBENCH_BIN=FILE ROLLBENCH_BIN_COMMIT=SHA results/seed000/run.sh   that binary, no build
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
source "$repo/results/lib.sh"
rb_binary
cmd="rollbench sweep --preset decisive --out results/seed000/sweep --resume --jobs $jobs --quiet"
sweep="$here/sweep"
publish() {  # the decision of the cases finished so far, copied up next to RUN.md
  "$bin" sweep --preset decisive --out "$sweep" --tables-only >/dev/null 2>&1 || return 0
  for f in verdict.csv verdict.md did_packings.csv seed_000_claims.csv hold_creep.csv decorrelation.csv; do if [[ -f "$sweep/$f" ]]; then cp "$sweep/$f" "$here/$f"; fi; done
  rm -rf "$here/plots"; cp -r "$sweep/plots" "$here/plots"
}
start=$(date -u +%FT%TZ); t0=$(date +%s)
commit_now() {
  local n; n=$(ls "$sweep"/cases/*/result.json 2>/dev/null | wc -l)
  rb_commit "results/seed000: $n of $(<"$here/.n_cases") decisive cases finished ($1)"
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
