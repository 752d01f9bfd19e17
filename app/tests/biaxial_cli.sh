#!/usr/bin/env bash
# ctest `cli_biaxial` (app/CMakeLists.txt): `rollbench biaxial` on a small sample (200 disks).
#  1. an alpha sweep (0 and 0.5, one packing) writes every case's curve.csv (BiaxialRow columns),
#     result.json with the analysis, fabric.csv with one row per curve row, and table.md/csv with
#     one line per alpha;
#  2. the physics the seed reports and the solver must show: the consolidated sample starts at
#     sigma1 = sigma3 = the target within 1 %, and alpha = 0.5 reaches a higher peak friction angle
#     than alpha = 0 (seed 001 Fig. 4a; margin 3 degrees);
#  3. a second run reuses the finished cases (nothing recomputed: the curves are unchanged,
#     byte for byte);
#  4. --tables-only rewrites table.md from the finished cases as the run wrote it, and draws
#     fields.png (when gnuplot is installed);
#  5. --law luding_spring runs the alpha list at Iwashita-Oda's strength (mu_r = 2 alpha in the
#     case's config) and, at alpha = 0.5, also raises the peak friction angle over alpha = 0;
#  6. bad input is refused naming the option or key and the value.
# usage: biaxial_cli.sh ROLLBENCH WORK_DIR
set -euo pipefail
RB=$1
W=$2
rm -rf "$W"
mkdir -p "$W"
cd "$W"
fail() { echo "cli_biaxial: $*" >&2; exit 1; }
laws() {  # normal + tangential + Iwashita-Oda with the given k_n, mu and alpha
  echo "\"normal\": \"linear_spring_dashpot\", \"normal_params\": {\"k_n\": $1, \"e\": 0.5},
    \"tangential\": \"spring_dashpot_slider\", \"tangential_params\": {\"k_t\": $1, \"mu_s\": $2, \"mu_d\": $2},
    \"rolling\": \"iwashita_oda\", \"rolling_params\": {\"alpha\": $3, \"J_n\": 0.5}"
}
cat >cfg.json <<JSON
{"prepare": {"dim": 2, "n": 200, "r_min": 0.0003, "r_max": 0.0008, "density": 2630, "boundary": "box",
             "aspect": [1, 2, 1], "pressure": 1e6, "seed": 2,
             "model": {"normal": "linear_spring_dashpot", "normal_params": {"k_n": 5e8, "e": 0.5},
                       "tangential": "spring_dashpot_slider", "tangential_params": {"k_t": 5e8}}},
 "biaxial": {"sigma3": 1e6, "inertial_number": 5e-4, "strain_end": 0.04, "output_interval": 0.0002, "dt_factor": 0.05,
             "fabric_curves": 1, "model": {$(laws 5e8 0.6 0)}, "wall_model": {$(laws 5e7 0 0)}},
 "alpha": [0, 0.5], "packings": 1}
JSON
"$RB" biaxial --config cfg.json --out out --jobs 2 --quiet >run.log 2>&1 || { cat run.log; fail "the sweep failed"; }
for a in 0 0.5; do
  d=out/alpha_$a/p0
  for f in curve.csv result.json fabric.csv strain_field.csv displacement.csv; do [[ -s $d/$f ]] || fail "$d/$f missing"; done
  head -1 $d/curve.csv | grep -q '^step,time_s,eps1,eps3,eps_v,sigma1_n_per_m,sigma3_n_per_m' || fail "$d/curve.csv header: $(head -1 $d/curve.csv)"
  rows=$(($(wc -l <$d/curve.csv) - 1)); frows=$(($(wc -l <$d/fabric.csv) - 1))
  (( rows >= 190 && rows == frows )) || fail "$d: $rows curve rows, $frows fabric rows"
done
[[ $(grep -c '^| 0' out/table.md) == 2 ]] || { cat out/table.md; fail "table.md: not one line per alpha"; }
python3 - <<'PY' || fail "physics (see above)"
import json, csv
res = {a: json.load(open(f"out/alpha_{a}/p0/result.json")) for a in ("0", "0.5")}
for a, r in res.items():
    assert r["status"] == "ok", (a, r["status"], r["message"])
    first = next(csv.DictReader(open(f"out/alpha_{a}/p0/curve.csv")))
    s1, s3 = float(first["sigma1_n_per_m"]), float(first["sigma3_n_per_m"])
    assert abs(s1 / 1e6 - 1) < 0.011 and abs(s3 / 1e6 - 1) < 0.011, (a, s1, s3)
    for k in ("peak_friction_deg", "dilation_deg", "young_over_kn", "poisson_ratio", "band_total", "band_incremental"):
        assert k in r["analysis"], (a, k, sorted(r["analysis"]))
p0, p5 = res["0"]["analysis"]["peak_friction_deg"], res["0.5"]["analysis"]["peak_friction_deg"]
print(f"peak friction angle: alpha 0: {p0:.2f} deg, alpha 0.5: {p5:.2f} deg")
assert p5 > p0 + 3, (p0, p5)
PY
cp out/alpha_0/p0/curve.csv before.csv
"$RB" biaxial --config cfg.json --out out --quiet >rerun.log 2>&1 || { cat rerun.log; fail "the second run failed"; }
cmp -s before.csv out/alpha_0/p0/curve.csv || fail "a finished case was recomputed"
"$RB" biaxial --config cfg.json --out out >rerun2.log 2>&1
grep -q "finished before (reused)" rerun2.log || { cat rerun2.log; fail "the second run does not say it reused the cases"; }

cp out/table.md table_run.md
rm out/table.md out/alpha_0/p0/fields.png 2>/dev/null || true  # a missing picture is drawn again
"$RB" biaxial --config cfg.json --out out --tables-only --quiet >tables.log 2>&1 || { cat tables.log; fail "--tables-only failed"; }
cmp -s table_run.md out/table.md || { diff table_run.md out/table.md; fail "--tables-only wrote another table than the run"; }
if command -v gnuplot >/dev/null; then [[ -s out/alpha_0/p0/fields.png ]] || fail "fields.png not drawn"; fi

"$RB" biaxial --config cfg.json --law luding_spring --alpha 0.5 --out out --quiet >m5.log 2>&1 || { cat m5.log; fail "--law luding_spring failed"; }
python3 - <<'PY' || fail "--law (see above)"
import json
r = json.load(open("out/luding_spring/alpha_0.5/p0/result.json"))
m, w = r["config"]["model"], r["config"]["wall_model"]
assert m["rolling"] == "luding_spring" and w["rolling"] == "luding_spring", (m["rolling"], w["rolling"])
assert abs(m["rolling_params"]["mu_r_s"] - 1.0) < 1e-12 and w["rolling_params"]["mu_r_s"] == 0, (m["rolling_params"], w["rolling_params"])
p0 = json.load(open("out/alpha_0/p0/result.json"))["analysis"]["peak_friction_deg"]
p5 = r["analysis"]["peak_friction_deg"]
print(f"peak friction angle: alpha 0: {p0:.2f} deg, luding_spring at alpha 0.5: {p5:.2f} deg")
assert p5 > p0 + 3, (p0, p5)
PY
grep -q "Rolling law: luding_spring" out/luding_spring/table.md || { cat out/luding_spring/table.md; fail "out/luding_spring/table.md does not name its law"; }

# bad input: exit code 2 (main.cpp) or CLI11's 105-109, a message naming what is wrong
refused() {  # refused PATTERN ARGS...
  local pat=$1; shift
  local rc=0
  "$RB" biaxial "$@" >bad.log 2>&1 || rc=$?
  (( rc != 0 )) || fail "accepted: $*"
  grep -q -- "$pat" bad.log || { cat bad.log; fail "message for '$*' does not name '$pat'"; }
}
refused "'nope' is unknown; valid: quick, paper" --preset nope --out bad1
refused "'0.1x' is not allowed" --config cfg.json --alpha 0,0.1x --out bad2
refused "excludes" --config cfg.json --preset quick --out bad3
sed 's/"alpha": \[0, 0.5\]/"alpha": [0], "colour": 1/' cfg.json >bad_key.json
refused "unknown key 'colour'" --config bad_key.json --out bad4
sed 's/"strain_end": 0.04/"strain_end": -1/' cfg.json >bad_strain.json
refused "'strain_end'" --config bad_strain.json --out bad5
refused "--packing 3 is not allowed" --config cfg.json --packing 3 --out bad6
refused "--law 'nope' is not allowed; allowed: a rolling law" --config cfg.json --law nope --out bad7
echo "cli_biaxial: all checks passed"
