#!/usr/bin/env bash
# ctest `engines_params` (label engines): one user parameter file (docs/battery.md §F) through
# `rollbench verify --params F` and `rollbench verify --engine lammps --params F` (issue 12: one
# file checks a parameter set in rollbench and in the engine side by side). The user's law is
# luding_spring, whose trait maps it onto LAMMPS `rolling sds`, on the user's contact (radius,
# density, k_n, mu, v0 differ from the battery's §0). Asserted, from verdicts.csv and
# verdicts_engines.csv:
#   both runs' closed form is the user's numbers' v0/((5/7) mu_r g) (to 1e-9);
#   rollbench's and LAMMPS's stop times, rolling start, each within 1 % of it;
#   the two stop times within 1 % of each other;
#   a user law without a LAMMPS counterpart (kuhn_bagi_spring) is refused, the message naming
#   the law and the laws that have one (luding_spring).
# Exits 77 (ctest SKIP) when lmp is not on PATH.
set -u
rb="$1"; work="$2"
if ! command -v lmp >/dev/null 2>&1; then
  echo "SKIP: 'lmp' is not on PATH (Debian package lammps; ./run.sh installs it)"
  exit 77
fi
rm -rf "$work"; mkdir -p "$work"
cat > "$work/user.json" <<'J'
{"law": "luding_spring", "kind": "rolling",
 "params": {"k_r": 400, "gamma_r": 0, "mu_r_s": 0.06, "mu_r_d": 0.06},
 "radius": 0.005, "density": 2000, "k_n": 20000, "mu": 0.4, "restitution": 0.5, "gravity": 9.81, "v0": 0.5}
J
"$rb" verify --params "$work/user.json" --protocol ball_stop --out "$work/own" > "$work/own.log" 2>&1 \
  || { echo "FAIL: rollbench verify --params exited non-zero"; cat "$work/own.log"; exit 1; }
"$rb" verify --engine lammps --params "$work/user.json" --protocol ball_stop --out "$work/eng" > "$work/eng.log" 2>&1 \
  || { echo "FAIL: rollbench verify --engine lammps --params exited non-zero"; cat "$work/eng.log"; exit 1; }
cat > "$work/bad.json" <<'J'
{"law": "kuhn_bagi_spring", "kind": "rolling"}
J
if "$rb" verify --engine lammps --params "$work/bad.json" --protocol ball_stop --out "$work/bad" > "$work/bad.log" 2>&1; then
  echo "FAIL: a law without a LAMMPS counterpart was accepted"; cat "$work/bad.log"; exit 1
fi
grep -q "kuhn_bagi_spring" "$work/bad.log" && grep -q "has no counterpart in lammps" "$work/bad.log" && grep -q "luding_spring" "$work/bad.log" \
  || { echo "FAIL: the refusal does not name the law and the laws that have a counterpart:"; cat "$work/bad.log"; exit 1; }
echo "ok   kuhn_bagi_spring refused: $(grep -m1 'no counterpart' "$work/bad.log")"
python3 - "$work" <<'PY'
import csv, math, sys
work = sys.argv[1]
def pick(path, **kw):
    with open(path, newline="") as f:
        hits = [r for r in csv.DictReader(f) if all(r.get(k) == v for k, v in kw.items())]
    if not hits:
        print(f"FAIL: no record {kw} in {path}"); sys.exit(1)
    return hits[0]
t_user = 0.5 / (5.0 / 7.0 * 0.06 * 9.81)  # the user's numbers' closed form
own = pick(f"{work}/own/verdicts.csv", law="luding_spring", figure="stop time, sphere, rolling start")
eng = pick(f"{work}/eng/verdicts_engines.csv", engine_law="rolling sds", figure="stop time, sphere, rolling start")
fails = 0
def check(ok, what):
    global fails
    print(("ok   " if ok else "FAIL ") + what)
    fails += 0 if ok else 1
for name, r in (("rollbench luding_spring", own), ("LAMMPS rolling sds", eng)):
    ref, val = float(r["reference"]), float(r["value"])
    check(abs(ref - t_user) <= 1e-9 * t_user, f"{name}: closed form {ref:.9g} s = the user's v0/((5/7) mu_r g) = {t_user:.9g} s")
    check(math.isfinite(val) and abs(val - t_user) <= 1e-2 * t_user, f"{name}: stop time {val:.6g} s within 1 % of {t_user:.6g} s")
to, te = float(own["value"]), float(eng["value"])
check(abs(to - te) <= 1e-2 * t_user, f"rollbench {to:.6g} s vs LAMMPS {te:.6g} s: within 1 % of each other ({abs(to - te) / t_user:.3g})")
sys.exit(1 if fails else 0)
PY
