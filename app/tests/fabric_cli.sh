#!/usr/bin/env bash
# ctest `cli_fabric` (app/CMakeLists.txt): the micro-structure outputs of a small 2D shear run.
#  1. `rollbench run --fabric-csv` writes one micro-structure row per curve row, at the same
#     steps, and its coordination — counted by the fabric code from the contacts it evaluates —
#     equals the solver's own count of the same step (two independent counts; tolerance 1e-9);
#  2. the snapshot's contact file holds one frame per snapshot (the end of the shear included),
#     and `rollbench fabric` on the dump measures the first and the last frame exactly as the
#     run's fabric.csv rows of the same steps;
#  3. the measures are those of a sheared packing: coordination between 2 and 6 for disks,
#     rattlers below one half, friction mobilisation in (0, 1], q/p in (0, 1).
# usage: fabric_cli.sh ROLLBENCH WORK_DIR
set -euo pipefail
RB=$1
W=$2
rm -rf "$W"
mkdir -p "$W"
cd "$W"
model='"model": {"normal": "linear_spring_dashpot", "normal_params": {"k_n": 1000, "e": 0.5},
  "tangential": "spring_dashpot_slider", "tangential_params": {"k_t": 500, "mu_s": 0.4, "mu_d": 0.4},
  "rolling": "epsd", "rolling_params": {"mu_r": 0.1, "c": 3}}'
cat >case.json <<JSON
{"prepare": {"dim": 2, "n": 300, "r_min": 0.0008, "r_max": 0.0012, "density": 2500, "pressure": 1.0, "seed": 5, $model},
 "case": {"inertial_number": 0.01, "strain_end": 0.2, "output_interval": 0.02, "snapshot_interval": 0.1,
          "snapshot_path": "snap.dump", $model}}
JSON
"$RB" run --case case.json --csv curve.csv --fabric-csv fabric.csv >run.log 2>&1 || { cat run.log; exit 1; }

# column index (1-based) of a name in a CSV header
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
fail() { echo "cli_fabric: $*" >&2; exit 1; }

nc=$(($(wc -l <curve.csv) - 1))
nf=$(($(wc -l <fabric.csv) - 1))
((nc >= 10)) || fail "curve.csv has $nc rows"
((nf == nc)) || fail "fabric.csv has $nf rows for $nc curve rows"
paste -d, <(cut -d, -f"$(col curve.csv step),$(col curve.csv coordination)" curve.csv) \
          <(cut -d, -f"$(col fabric.csv step),$(col fabric.csv coordination)" fabric.csv) |
  awk -F, 'NR > 1 { if ($1 != $3) { print "row " NR-1 ": step " $1 " vs " $3; bad = 1 }
                    d = $2 - $4; if (d < 0) d = -d; if (d > 1e-9) { print "row " NR-1 ": Z " $2 " (solver) vs " $4 " (fabric)"; bad = 1 } }
           END { exit bad }' || fail "fabric.csv does not follow the solver's rows"

[[ -s snap.dump.contacts ]] || fail "no snap.dump.contacts beside the snapshot"
frames=$(grep -c '^ITEM: TIMESTEP' snap.dump.contacts)
dumps=$(grep -c '^ITEM: TIMESTEP' snap.dump)
# strain 0, 0.1 and the end of the shear (0.2; the interval need not divide the steps)
((frames == dumps && frames == 3)) || fail "$frames contact frames for $dumps snapshots (want 3: strain 0, 0.1, 0.2)"
"$RB" fabric snap.dump --frame all --csv frames.csv --pdf pdf.csv >fabric.log 2>&1 || { cat fabric.log; exit 1; }
[[ $(($(wc -l <frames.csv) - 1)) == 3 ]] || fail "rollbench fabric --frame all wrote $(($(wc -l <frames.csv) - 1)) rows"
# a frame taken at a row's step (the first and the last) measures exactly what the run's row does
for which in "head -2" "tail -1"; do
  snap=$($which frames.csv | tail -1 | cut -d, -f2-)
  run=$($which fabric.csv | tail -1 | cut -d, -f1,3-)
  [[ $snap == "$run" ]] || fail "a snapshot frame and the run's row of the same step differ:
  frame $snap
  row   $run"
done
[[ $(head -1 pdf.csv) == "f_over_mean,density" && $(wc -l <pdf.csv) -gt 5 ]] || fail "pdf.csv is not a force distribution"

v() { tail -1 fabric.csv | cut -d, -f"$(col fabric.csv "$1")"; }
awk -v z="$(v coordination)" -v r="$(v rattler_fraction)" -v m="$(v friction_mobilisation)" -v q="$(v q_over_p_contacts)" \
    -v s="$(v q_over_p_sff)" 'BEGIN {
  ok = z > 2 && z < 6 && r >= 0 && r < 0.5 && m > 0 && m <= 1 && q > 0 && q < 1 && s > 0 && s < 1
  printf "last row: Z %s, rattlers %s, friction mobilisation %s, q/p contacts %s, stress-force-fabric %s\n", z, r, m, q, s
  exit !ok }' || fail "the measures are not those of a sheared disk packing"
echo "cli_fabric: $nc rows, Z and steps equal to the solver's; 3 contact frames, the first and last equal to the run's rows"
