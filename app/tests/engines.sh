#!/usr/bin/env bash
# ctest `engines_verify` (label engines): `rollbench verify --engine lammps|liggghts` on a small
# subset, asserting physics from verdicts_engines.csv with stated tolerances:
#   LAMMPS rolling sds, ball on plane (rolling start): stop time within 1 % of v0/((5/7) μ_r g);
#   LAMMPS rolling sds, gears loop: area within 1 % of 4 μ_r R* F_n (θ_a − θ_y) (the counterpart's loop_form);
#   LAMMPS rolling sds, one rank and swapped atom order: the frozen torques stay within 1e-6;
#   LIGGGHTS epsd2 and cdt, gears loop: area within 1 % of their closed forms;
#   LIGGGHTS cdt, ball on plane: stop time within 1 %.
# Exits 77 (ctest SKIP) naming the missing binary when lmp, liggghts or mpirun is not on PATH.
set -u
rb="$1"; work="$2"
for b in lmp liggghts mpirun; do
  if ! command -v "$b" >/dev/null 2>&1; then
    echo "SKIP: '$b' is not on PATH (Debian packages lammps, liggghts, openmpi-bin; ./run.sh installs them)"
    exit 77
  fi
done
rm -rf "$work"; mkdir -p "$work"
"$rb" verify --engine lammps --law sds --protocol ball_stop hysteresis swap --out "$work/lammps" > "$work/lammps.log" 2>&1 \
  || { echo "FAIL: rollbench verify --engine lammps exited non-zero"; cat "$work/lammps.log"; exit 1; }
"$rb" verify --engine liggghts --law epsd2 cdt --protocol ball_stop hysteresis --out "$work/liggghts" > "$work/liggghts.log" 2>&1 \
  || { echo "FAIL: rollbench verify --engine liggghts exited non-zero"; cat "$work/liggghts.log"; exit 1; }
python3 - "$work" <<'PY'
import csv, math, sys
work = sys.argv[1]
def rows(engine):
    with open(f"{work}/{engine}/verdicts_engines.csv", newline="") as f:
        return list(csv.DictReader(f))
def figure(rs, law, start):
    hits = [r for r in rs if r["engine_law"] == law and r["figure"].startswith(start)]
    if not hits:
        print(f"FAIL: no record '{start}' for {law}"); sys.exit(1)
    return hits[0]
fails = 0
def check(r, tol, what):
    global fails
    e = float(r["error"]) if r["error"] not in ("", "-") else math.nan
    ok = math.isfinite(e) and e <= tol
    print(f"{'ok  ' if ok else 'FAIL'} {r['engine']} {r['engine_law']}: {what}: value {r['value']} reference {r['reference']} error {r['error']} (tol {tol})")
    fails += 0 if ok else 1
L, G = rows("lammps"), rows("liggghts")
check(figure(L, "rolling sds", "stop time, sphere, rolling start"), 1e-2, "stop time vs v0/((5/7) mu_r g)")
check(figure(L, "rolling sds", "loop area, cycle 2"), 1e-2, "loop area vs 4 mu_r R* F_n (theta_a - theta_y)")
check(figure(L, "rolling sds", "frozen torque while carried, one rank:"), 1e-6, "frozen torque, one rank")
check(figure(L, "rolling sds", "frozen torque while carried, one rank, atom order swapped"), 1e-6, "frozen torque, atom order swapped")
np2 = figure(L, "rolling sds", "frozen torque while carried, mpirun -np 2")
print(f"info lammps rolling sds: processor boundary (mpirun -np 2) deviation {np2['value']} ({np2['verdict']}; a finding, not asserted)")
check(figure(G, "rolling_friction epsd2", "loop area, cycle 2"), 1e-2, "loop area vs 4 mu_r R* F_n (theta_a - theta_y)")
check(figure(G, "rolling_friction cdt", "loop area, cycle 2"), 1e-2, "loop area vs 4 mu_r R* F_n theta_a")
check(figure(G, "rolling_friction cdt", "stop time, sphere, rolling start"), 1e-2, "stop time vs v0/((5/7) mu_r g)")
print(f"{8 - fails if fails <= 8 else 0} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
