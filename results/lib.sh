# Shared by the experiments' run scripts (results/*/run.sh); sourced after `set -euo pipefail`
# with `here` (the experiment's folder) and `repo` set.
#   rb_binary            builds the tree (unless ROLLBENCH_BIN names a binary), freezes the binary
#                        in a temporary folder and sets: bin (its path), ROLLBENCH_COMMIT (exported:
#                        the binary's source commit, written into every result.json; ROLLBENCH_BIN_COMMIT
#                        states it for a given binary), machine (CPU, cores, memory), jobs
#                        (ROLLBENCH_JOBS, default one per core)
#   rb_commit MESSAGE    commits the experiment's folder only (other work in the tree is left
#                        alone) unless commit_results=0; retries on a busy index
rb_binary() {
  [[ -n "${ROLLBENCH_BIN:-}" ]] || "$repo/run.sh" build
  bin="$(mktemp -d)/rollbench"  # frozen at the start: a rebuild while it runs changes nothing
  cp "${ROLLBENCH_BIN:-${ROLLBENCH_BUILD_DIR:-$repo/build}/app/rollbench}" "$bin"
  ROLLBENCH_COMMIT="${ROLLBENCH_BIN_COMMIT:-$(git -C "$repo" rev-parse HEAD)$(git -C "$repo" diff --quiet HEAD -- . ':!results' || echo '+uncommitted')}"
  export ROLLBENCH_COMMIT
  machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB"
  jobs="${ROLLBENCH_JOBS:-$(nproc)}"
}

rb_commit() {
  (( ${commit_results:-1} )) || return 0
  local _
  for _ in 1 2 3; do
    git -C "$repo" add -- "$here" 2>/dev/null &&
      git -C "$repo" commit -q -m "$1" -- "$here" 2>/dev/null && return 0
    git -C "$repo" diff --cached --quiet -- "$here" 2>/dev/null && return 0  # nothing new
    sleep 5
  done
}
