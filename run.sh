#!/usr/bin/env bash
# rollbench quick start. One script, two commands (README):
#   ./run.sh report   set up, build, run the main job (the model-comparison report)
#   ./run.sh test     set up, build, run the test suite through ctest
# Other commands: ./run.sh build | ./run.sh <any rollbench subcommand and its options>.
# Set-up installs missing Debian packages when run as root; otherwise it prints the exact
# apt-get line and stops. It is idempotent and quiet when everything is already there.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${ROLLBENCH_BUILD_DIR:-$here/build}"

packages=(cmake g++ make pkg-config libeigen3-dev libboost-dev libgsl-dev libgtest-dev libbenchmark-dev
          libcli11-dev nlohmann-json3-dev gnuplot-nox parallel
          lammps liggghts openmpi-bin python3)

setup() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    if [[ $(id -u) -eq 0 ]]; then
      echo "rollbench: installing ${missing[*]}"
      export DEBIAN_FRONTEND=noninteractive
      apt-get update -qq >/dev/null
      apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
    else
      echo "rollbench: missing Debian packages. Install them with:" >&2
      echo "  sudo apt-get install -y ${missing[*]}" >&2
      exit 1
    fi
  fi
  if [[ ! -f "$build/CMakeCache.txt" ]]; then
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build" -j "$(nproc)" -- --no-print-directory >"$build/build.log" 2>&1 ||
    { tail -n 60 "$build/build.log" >&2; echo "rollbench: build failed (full log: $build/build.log)" >&2; exit 1; }
}

cmd="${1:-report}"
[[ $# -gt 0 ]] && shift
case "$cmd" in
  build) setup ;;
  test)
    setup
    cd "$build"
    ctest --output-on-failure -j "$(nproc)" "$@"
    ;;
  *)
    setup
    exec "$build/app/rollbench" "$cmd" "$@"
    ;;
esac
