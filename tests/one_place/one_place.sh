#!/usr/bin/env bash
# The one-place test (tests/one_place/CMakeLists.txt): the probe law, known only to its header
# and its registry entry, goes through the command line's law listing, the battery, the property
# suite, a small sweep and the benchmark listing of a build that registers it, and every figure
# the harness computes for it equals the one it computes for Model 5, whose equations it reuses.
# Usage: one_place.sh ROLLBENCH PROPERTY_TESTS BENCHMARKS WORK_DIR
set -euo pipefail
rb=$1 props=$2 bench=$3 work=$4
probe=one_place_probe
fail() { echo "one_place: FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"

# Model 5, by its label in the generated law table (column 4 is the label)
m5=$("$rb" laws --markdown | awk -F'|' '$4 ~ /^ *M5 *$/ { gsub(/[ `]/, "", $2); print $2 }')
[[ -n $m5 ]] || fail "no law labelled M5 in 'rollbench laws --markdown'"
echo "one_place: probe '$probe' against Model 5 '$m5'"

# 1. the law listing: the probe is listed, with its traits, off the fast path
"$rb" laws --json > "$work/laws.json"
grep -q "\"name\": *\"$probe\"" "$work/laws.json" || fail "'rollbench laws --json' does not list $probe"
"$rb" laws "$probe" > "$work/probe.txt" || fail "'rollbench laws $probe' failed"
grep -qi "elastic_plastic\|elastic-plastic\|parallelogram" "$work/probe.txt" || fail "'rollbench laws $probe' shows no response trait"

# 2. the battery: the probe's records equal Model 5's, cell by cell, but for the law's name
"$rb" verify --law "$probe" --law "$m5" --out "$work/verify" > "$work/verify.log" 2>&1 ||
  { tail -20 "$work/verify.log" >&2; fail "rollbench verify failed"; }
csv=$work/verify/verdicts.csv
n_probe=$(grep -c "^$probe," "$csv" || true)
n_m5=$(grep -c "^$m5," "$csv" || true)
(( n_probe > 0 )) || fail "the battery wrote no record for $probe"
(( n_probe == n_m5 )) || fail "the battery wrote $n_probe records for $probe and $n_m5 for $m5"
grep "^$probe," "$csv" | sed "s/^$probe,/$m5,/" > "$work/probe_records.csv"
grep "^$m5," "$csv" > "$work/m5_records.csv"
diff "$work/m5_records.csv" "$work/probe_records.csv" > "$work/verify.diff" ||
  { head -20 "$work/verify.diff" >&2; fail "the battery's records for $probe differ from $m5's"; }
# its closed forms were found: at least one record compares with a reference value
awk -F, -v p="$probe" '$1 == p && $6 != "" && $6 != "nan" { found = 1 } END { exit !found }' "$csv" ||
  fail "no record of $probe has a reference value (its closed forms were not found)"
echo "one_place: battery: $n_probe records, equal to $m5's"

# 3. the property suite: the probe's typed tests run and pass, as many as Model 5's
"$props" --gtest_filter="*/rolling_$probe.*" > "$work/props.log" 2>&1 || { tail -30 "$work/props.log" >&2; fail "property tests of $probe failed"; }
t_probe=$("$props" --gtest_list_tests --gtest_filter="*/rolling_$probe.*" | grep -c '^  ' || true)
t_m5=$("$props" --gtest_list_tests --gtest_filter="*/rolling_$m5.*" | grep -c '^  ' || true)
(( t_probe > 0 && t_probe == t_m5 )) || fail "property tests: $t_probe for $probe, $t_m5 for $m5"
echo "one_place: property suite: $t_probe tests of $probe passed"

# 4. a small sweep: the probe's curves equal Model 5's, byte for byte
"$rb" sweep --preset tiny --models "$probe,$m5" --out "$work/sweep" --quiet > "$work/sweep.log" 2>&1 ||
  { tail -20 "$work/sweep.log" >&2; fail "rollbench sweep failed"; }
n_cases=0
for d in "$work/sweep/cases/${probe}__"*; do
  [[ -d $d ]] || continue
  twin=$work/sweep/cases/${m5}__${d##*/${probe}__}
  [[ -f $d/curve.csv && -f $twin/curve.csv ]] || fail "missing curve.csv in $d or $twin"
  cmp -s "$d/curve.csv" "$twin/curve.csv" || fail "the sweep's curve of $d differs from $twin"
  n_cases=$((n_cases + 1))
done
(( n_cases > 0 )) || fail "the sweep ran no case of $probe"
echo "one_place: sweep: $n_cases cases of $probe, curves equal to $m5's"

# 5. the benchmark listing: the probe is benchmarked as every registered law is
"$bench" --benchmark_list_tests > "$work/bench.txt"
n_bench=$(grep -c "/$probe\b" "$work/bench.txt" || true)
(( n_bench > 0 )) || fail "the benchmark listing has no entry for $probe"
echo "one_place: benchmark listing: $n_bench entries for $probe"
echo "one_place: ok"
