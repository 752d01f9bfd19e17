#!/usr/bin/env bash
# ctest `robustness` (app/CMakeLists.txt): a table of bad inputs to the rollbench commands, one
# row per input. Each row gives the command, the exit code it must end with, the words its
# message must hold (the field or file, the value, what is allowed) and the files that must not
# exist afterwards (a finished-looking output of a run that failed). A row is
#   clear   the exit code is the one expected and every word is in the output, no forbidden file;
#   unclear it failed as it should, but the message lacks a word or a forbidden file was left;
#   crash   it ended on a signal (SIGSEGV, SIGABRT: an uncaught exception) or printed a terminate;
#   silent  it exited 0 where an error was due (or, for a row that expects 0, lacked its words).
# Writes that fail by construction use RLIMIT_FSIZE (`ulimit -f 0`, SIGXFSZ ignored so that the
# write returns EFBIG): every write to a regular file fails, as on a full disk.
#
# usage: robustness.sh ROLLBENCH WORK_DIR [--tally]   (--tally: print the counts, always exit 0)
set -u
RB=$1
W=$2
TALLY=${3:-}
rm -rf "$W"
mkdir -p "$W"
cd "$W" || exit 1

declare -A count=([tried]=0 [clear]=0 [unclear]=0 [crash]=0 [silent]=0)
fails=()

# row ID CLASS EXPECT_RC 'word|word' 'forbidden|file' 'shell command'
#   EXPECT_RC: a number, 'cli' (any CLI11 usage error: 100..127) or 'nz' (any error exit, 1..127)
row() {
  local id=$1 cls=$2 want=$3 words=$4 forbid=$5 cmd=$6
  local out rc verdict="clear" why=""
  out=$(bash -c "$cmd" 2>&1)
  rc=$?
  count[tried]=$((count[tried] + 1))
  if ((rc >= 128)) || grep -q "terminate called\|Segmentation fault\|Traceback (most recent" <<<"$out"; then
    verdict=crash
    why="rc $rc"
  elif [[ $want == 0 ]]; then
    [[ $rc == 0 ]] || { verdict=unclear; why="rc $rc, want 0"; }
  elif [[ $rc == 0 ]]; then
    verdict=silent
    why="exit 0"
  elif [[ $want == nz ]]; then
    ((rc > 0 && rc < 128)) || { verdict=unclear; why="rc $rc, want an error exit (1..127)"; }
  elif [[ $want == cli ]]; then
    ((rc >= 100 && rc < 128)) || { verdict=unclear; why="rc $rc, want a CLI usage error (100..127)"; }
  elif [[ $rc != "$want" ]]; then
    verdict=unclear
    why="rc $rc, want $want"
  fi
  if [[ $verdict == clear || ($verdict == unclear && -z $why) ]]; then :; fi
  if [[ $verdict != crash && $verdict != silent ]]; then
    IFS='|' read -ra ws <<<"$words"
    for w in "${ws[@]}"; do
      [[ -z $w ]] && continue
      if ! grep -qF -- "$w" <<<"$out"; then
        if [[ $want == 0 ]]; then verdict=silent; else verdict=unclear; fi
        why="$why; no '$w' in the message"
      fi
    done
    IFS='|' read -ra fs <<<"$forbid"
    for f in "${fs[@]}"; do
      [[ -z $f || $f == - ]] && continue
      if compgen -G "$f" >/dev/null; then
        verdict=unclear
        why="$why; left '$f'"
      fi
    done
  fi
  count[$verdict]=$((count[$verdict] + 1))
  printf '%-8s %-7s %-34s %s\n' "$cls" "$verdict" "$id" "${why#; }"
  if [[ $verdict != clear ]]; then
    fails+=("$id ($verdict): $cmd"$'\n'"    -> $(head -c 600 <<<"$out")")
  fi
}

# ---- fixtures: a small 2D sample and a valid case
MODEL='"model": {"normal": "linear_spring_dashpot", "normal_params": {"k_n": 1000, "e": 0.5}, "tangential": "spring_dashpot_slider", "tangential_params": {"k_t": 500, "mu_s": 0.4, "mu_d": 0.4}}'
PREP='"prepare": {"dim": 2, "n": 64, "r_min": 0.0008, "r_max": 0.0012, "density": 2500, "pressure": 1.0, "seed": 3, '$MODEL'}'
CASE='"case": {"inertial_number": 0.01, "strain_end": 0.01, "output_interval": 0.01, '$MODEL'}'
good() { echo "{\"sample\": {\"file\": \"s.sample\"}, $PREP, $CASE ${1:-}}"; }
good >good.json
if ! "$RB" run --case good.json >setup.log 2>&1 || [[ ! -f s.sample ]]; then
  echo "fixture: rollbench run --case good.json failed:"
  cat setup.log
  exit 1
fi
# a case with its own JSON text in place of the valid case
with_case() { echo "{\"sample\": {\"file\": \"s.sample\"}, $PREP, \"case\": {$1, $MODEL}}"; }
mk() { cat >"$1"; }

# ---- class 2: writes that fail (RLIMIT_FSIZE 0: every write to a file fails, as on a full disk)
FULL='trap "" XFSZ; ulimit -f 0;'
row run_json_disk_full 2-write 2 "result.json|cannot write" "full_result.json" \
  "$FULL $RB run --case good.json --json full_result.json"
row run_csv_disk_full 2-write 2 "full_curve.csv|cannot write" "full_curve.csv" \
  "$FULL $RB run --case good.json --csv full_curve.csv"
row run_units_disk_full 2-write 2 "full_units.csv|cannot write" "full_units.csv|full_units.csv*.tmp" \
  "$FULL $RB run --units full_units.csv"
row run_lammps_disk_full 2-write 2 "full.data|cannot write" "full.data|full.data*.tmp" \
  "$FULL $RB run --case good.json --write-lammps-data full.data"
with_case '"inertial_number": 0.01, "strain_end": 0.01, "output_interval": 0.01, "snapshot_interval": 0.005, "snapshot_path": "full_snap.dump"' >snap.json
row run_snapshot_disk_full 2-write 2 "full_snap.dump" "full_res2.json" \
  "$FULL $RB run --case snap.json --json full_res2.json"
row laws_stdout_full 2-write 2 "standard output" "-" "$RB laws --json > /dev/full"
row list_cases_stdout_full 2-write 2 "standard output" "-" "$RB sweep --preset tiny --list-cases > /dev/full"
row sweep_disk_full 2-write 2 "plan.json|cannot write" "full_sweep/plan.json" \
  "$FULL $RB sweep --preset tiny --out full_sweep --quiet"
row report_disk_full 2-write 2 "cannot write|full_rep" "full_rep/report.md" "$FULL $RB report --preset tiny --out full_rep"
row verify_disk_full 2-write 2 "cannot write|verdicts" "full_verify/verdicts.json" \
  "$FULL $RB verify --law luding_spring --protocol hysteresis --out full_verify"

# ---- class 3: numbers narrowed or derived counts overflowing
echo "{\"prepare\": {\"dim\": 2, \"n\": 4294967496}}" >n_big.json
row run_n_beyond_int 3-number 2 "'n' = 4294967496|1e+09" "-" "$RB run --case n_big.json"
echo "{\"prepare\": {\"dim\": 2, \"n\": 2.7}}" >n_frac.json
row run_n_fraction 3-number 2 "'n' = 2.7|whole number" "-" "$RB run --case n_frac.json"
with_case '"inertial_number": 0.01, "seed": -1' >seed.json
row run_seed_negative 3-number 2 "'seed' = -1|[0, inf)" "-" "$RB run --case seed.json"
row run_threads_negative 3-number cli "--threads|-3" "-" "$RB run --case good.json --threads -3"
row run_threads_text 3-number cli "--threads|two" "-" "$RB run --case good.json --threads two"
with_case '"inertial_number": 0.01, "strain_end": 1e300, "output_interval": 0.01' >steps_big.json
row run_strain_end_steps 3-count 2 "strain_end|steps|1e+300" "se.json" "$RB run --case steps_big.json --json se.json"
with_case '"inertial_number": 0.01, "strain_end": 0.01, "output_interval": 0.01, "dt": 1e-300' >dt_tiny.json
row run_dt_steps 3-count 2 "'dt'|steps|1e-300" "dt.json" "$RB run --case dt_tiny.json --json dt.json"
row sweep_jobs_negative 3-number cli "--jobs|-3" "jobs_sweep/plan.json" "$RB sweep --preset tiny --jobs -3 --out jobs_sweep --quiet"
row sweep_emit_slurm_zero 3-number nz "--emit-slurm|0" "-" "$RB sweep --preset tiny --emit-slurm 0 --out slurm_x"
row report_jobs_negative 3-number cli "--jobs|-3" "rj/report.md" "$RB report --preset tiny --jobs -3 --no-battery --out rj"
row bench_pairs_zero 3-number cli "--pairs|0" "-" "$RB bench --pairs 0 --out bench_x"
echo "{\"prepare\": {\"dim\": 3, \"n\": 1000000000, \"r_min\": 0.001, \"r_max\": 0.001, \"density\": 2500, \"pressure\": 1, $MODEL}}" >n_huge.json
# (the address-space limit guards the machine should the estimate fail; AddressSanitizer reserves
# terabytes of address space at start, so the sanitizer build, ROLLBENCH_ASAN=1, runs without it:
# the estimate, 1.2 TB for 1e9 spheres, exceeds this machine's memory either way)
AS_LIMIT='ulimit -v 8000000;'
[[ ${ROLLBENCH_ASAN:-0} == 1 ]] && AS_LIMIT=''
row run_n_memory 3-count 2 "'n' = 1e+09|memory|GB" "-" "$AS_LIMIT $RB run --case n_huge.json"

# ---- class 4: readers that trust headers
# 200 disks of diameter 1 mm on a 20 x 10 grid of pitch 1.5 mm (no overlap), headed '150 atoms'
{
  printf 'LAMMPS data file\n\n150 atoms\n1 atom types\n\n0 0.03 xlo xhi\n0 0.015 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n'
  awk 'BEGIN { for (i = 0; i < 200; ++i) printf "%d 1 0.001 2500 %.5f %.5f 0\n", i + 1, (i % 20) * 0.0015 + 0.00075, int(i / 20) * 0.0015 + 0.00075 }'
} >atoms150.data
sed 's/^150 atoms/200 atoms/' atoms150.data >atoms200.data
"$RB" run --read-lammps-data atoms200.data --dim 2 --write-lammps-data back200.data >lammps.log 2>&1 ||
  { echo "fixture: atoms200.data is not read:"; cat lammps.log; exit 1; }
row lammps_count_short 4-reader 2 "atoms150.data|150|atoms" "back150.data" "$RB run --read-lammps-data atoms150.data --dim 2 --write-lammps-data back150.data"
sed 's/^150 atoms/2e2 atoms/' atoms150.data >atoms2e2.data
row lammps_count_exp 4-reader 2 "atoms2e2.data|2e2" "back2e2.data" "$RB run --read-lammps-data atoms2e2.data --dim 2 --write-lammps-data back2e2.data"
sed 's/^150 atoms/250 atoms/' atoms150.data >atoms250.data
row lammps_count_long 4-reader 2 "atoms250.data|250" "back250.data" "$RB run --read-lammps-data atoms250.data --dim 2 --write-lammps-data back250.data"
# the count checks on a format-1 file (no checksum: the committed samples); a format-2 file with
# a count changed fails its checksum first
sed '1s/.*/rollbench-sample 1/; /^checksum /d' s.sample >v1.sample
awk '/^particles/{print "particles 70"; next} {print}' s.sample >count70_v2.sample
row sample_v2_changed 1-checksum 2 "count70_v2.sample|checksum" "-" "echo '{\"sample\": {\"file\": \"count70_v2.sample\"}, $CASE}' > c70v2.json; $RB run --case c70v2.json"
awk '/^particles/{print "particles 70"; next} {print}' v1.sample >count70.sample
row sample_count_more 4-reader 2 "count70.sample|70" "-" "echo '{\"sample\": {\"file\": \"count70.sample\"}, $CASE}' > c70.json; $RB run --case c70.json"
awk '/^particles/{print "particles 60"; next} {print}' v1.sample >count60.sample
row sample_count_fewer 4-reader 2 "count60.sample|60" "-" "echo '{\"sample\": {\"file\": \"count60.sample\"}, $CASE}' > c60.json; $RB run --case c60.json"
awk '/^particles/{print "particles 100000000000000"; next} {print}' v1.sample >counthuge.sample
row sample_count_huge 4-reader 2 "counthuge.sample|100000000000000" "-" "echo '{\"sample\": {\"file\": \"counthuge.sample\"}, $CASE}' > ch.json; $RB run --case ch.json"

# ---- class 5: unknown keys
echo "{\"sample\": {\"file\": \"s.sample\", \"fiel\": \"x\"}, $CASE}" >k_sample.json
row run_unknown_sample_key 5-key 2 "sample|'fiel'|file" "-" "$RB run --case k_sample.json"
echo "{\"sample\": {\"file\": \"s.sample\"}, $CASE, \"output\": {\"curve_cvs\": \"k.csv\"}}" >k_output.json
row run_unknown_output_key 5-key 2 "output|'curve_cvs'|curve_csv" "-" "$RB run --case k_output.json"
echo "{\"lammps_data\": {\"file\": \"atoms150.data\", \"dimm\": 2}, $CASE}" >k_lammps.json
row run_unknown_lammps_key 5-key 2 "lammps_data|'dimm'|dim" "-" "$RB run --case k_lammps.json"
mk p_key.json <<<"$("$RB" sweep --print-preset tiny | sed 's/"seed": 1/"seed": 1, "sede": 2/')"
row sweep_unknown_preset_key 5-key 2 "'sede'|seed" "pk/plan.json" "$RB sweep --preset p_key.json --out pk --quiet"
row report_unknown_preset_key 5-key 2 "'sede'|seed" "rk/report.md" "$RB report --preset p_key.json --no-battery --out rk"

# ---- class 6: messages that name the field or the file
echo "{\"sample\": {\"file\": \"s.sample\"}, $CASE, \"output\": {\"curve_csv\": 5}}" >t_output.json
row run_output_type 6-message 2 "curve_csv|5|string" "-" "$RB run --case t_output.json"
echo "{\"sample\": {\"file\": 7}, $CASE}" >t_sample.json
row run_sample_type 6-message 2 "file|7|string" "-" "$RB run --case t_sample.json"
echo "{\"lammps_data\": {\"file\": \"atoms150.data\", \"dim\": 2.5}, $CASE}" >t_ldim.json
row run_lammps_dim_type 6-message 2 "dim|2.5" "-" "$RB run --case t_ldim.json"
echo "{\"case\": {\"inertial_number\": 0.01" >t_trunc.json
row run_case_not_json 6-message 2 "t_trunc.json|JSON" "-" "$RB run --case t_trunc.json"
row run_case_missing 6-message 2 "nope.json" "-" "$RB run --case nope.json"
printf '{"preset": "tiny"' >p_trunc.json
row sweep_preset_not_json 6-message 2 "p_trunc.json|JSON" "-" "$RB sweep --preset p_trunc.json --out pt --quiet"
row bench_race_threads 6-message cli "--threads|1,x" "bench_t/report.md" "$RB bench --quick --race --threads 1,x --bench-exe /bin/true --out bench_t"
row bench_race_threads_zero 6-message cli "--threads|0" "bench_t0/report.md" "$RB bench --quick --race --threads 0 --bench-exe /bin/true --out bench_t0"
row bench_exe_missing 6-message nz "/no/such/bench" "bench_e/report.md" "$RB bench --quick --bench-exe /no/such/bench --out bench_e"
row verify_unknown_law 6-message cli "no_such_law" "-" "$RB verify --law no_such_law --out vx"
row laws_unknown 6-message nz "no_such_law" "-" "$RB laws no_such_law"

# ---- classes 3, 5 and 6 over the fields of a case file: every section, one bad value each
prep_with() { echo "{\"prepare\": {\"dim\": 2, $1}}"; }
prep_with '"dim": 4' | sed 's/"dim": 2, //' >f_dim.json
row run_prep_dim 3-number 2 "'dim' = 4|[2, 3]" "-" "$RB run --case f_dim.json"
prep_with '"n": -5' >f_nneg.json
row run_prep_n_negative 3-number 2 "'n' = -5|whole number" "-" "$RB run --case f_nneg.json"
prep_with '"r_min": 0.002, "r_max": 0.001' >f_rmax.json
row run_prep_r_max_below_r_min 6-message 2 "'r_max' = 0.001|r_min = 0.002" "-" "$RB run --case f_rmax.json"
prep_with '"density": 0' >f_rho.json
row run_prep_density_zero 6-message 2 "'density' = 0|(0, inf)" "-" "$RB run --case f_rho.json"
prep_with '"pressure": "nan"' >f_ptext.json
row run_prep_pressure_text 6-message 2 "'pressure'|\"nan\"" "-" "$RB run --case f_ptext.json"
prep_with '"boundary": "periodic"' >f_bnd.json
row run_prep_boundary_unknown 6-message 2 "'periodic'|lees_edwards, walls" "-" "$RB run --case f_bnd.json"
prep_with '"aspect": [1, 2, 3, 4]' >f_aspect.json
row run_prep_aspect_four 6-message 2 "'aspect'|1 to 3 numbers" "-" "$RB run --case f_aspect.json"
echo '{"prepare": {"dim": 3, "insertion_volume_fraction": 0.5}}' >f_ivf.json
row run_prep_insertion_too_dense 6-message 2 "'insertion_volume_fraction' = 0.5|0.38" "-" "$RB run --case f_ivf.json"
prep_with '"model": {"normal": "hertz"}' >f_normal.json
row run_prep_normal_law_unknown 6-message 2 "'hertz'|linear_spring_dashpot" "-" "$RB run --case f_normal.json"
case_with() { echo "{\"sample\": {\"file\": \"s.sample\"}, $PREP, \"case\": {\"inertial_number\": 0.01, \"strain_end\": 0.01, \"output_interval\": 0.01, $1}}"; }
case_with '"model": {"rolling": "no_such"}' >f_roll.json
row run_rolling_law_unknown 6-message 2 "'no_such'|luding_spring" "-" "$RB run --case f_roll.json"
case_with '"model": {"rolling": "epsd", "rolling_params": {"mu_q": 1}}' >f_rpk.json
row run_rolling_param_unknown 5-key 2 "'mu_q'|mu_r" "-" "$RB run --case f_rpk.json"
case_with '"model": {"rolling": "epsd", "rolling_params": {"mu_r": -0.1}}' >f_rpn.json
row run_rolling_param_negative 6-message 2 "'mu_r' = -0.1|[0, inf)" "-" "$RB run --case f_rpn.json"
case_with '"model": {"rolling_params": {"c": 2}}' >f_rpnone.json
row run_rolling_param_of_none 5-key 2 "rolling law 'none'|'c'" "-" "$RB run --case f_rpnone.json"
case_with '"model": {"rolling": 5}' >f_rtype.json
row run_rolling_law_type 6-message 2 "'rolling' = 5|law name" "-" "$RB run --case f_rtype.json"
case_with '"model": {"rolling_params": 2.7}' >f_rptype.json
row run_rolling_params_type 6-message 2 "'rolling_params' = 2.7|object" "-" "$RB run --case f_rptype.json"
case_with '"model": {"tangential_params": {"mu_s": 0.2, "mu_d": 0.5}}' >f_mud.json
row run_mu_d_above_mu_s 6-message 2 "'mu_d' = 0.5|mu_s = 0.2" "-" "$RB run --case f_mud.json"
case_with '"control": "servo"' >f_ctl.json
row run_control_unknown 6-message 2 "'servo'|stress_servo" "-" "$RB run --case f_ctl.json"
case_with '"shear_rate": 5' >f_rates.json
row run_two_rates 6-message 2 "'shear_rate' (= 5)|'inertial_number'" "-" "$RB run --case f_rates.json"
case_with '"inertial_number": 0' | sed 's/"inertial_number": 0.01, //' >f_norate.json
row run_no_rate 6-message 2 "'shear_rate' (= 0)|'inertial_number' (= 0)" "-" "$RB run --case f_norate.json"
case_with '"output_interval": 0.1' | sed 's/"output_interval": 0.01, //' >f_oi.json
row run_output_interval_above_strain_end 6-message 2 "'output_interval' = 0.1|strain_end = 0.01" "-" "$RB run --case f_oi.json"
case_with "\"dt\": 1, $MODEL" >f_dt.json
row run_dt_above_stability 6-message 2 "'dt' = 1|stability" "dtu.json" "$RB run --case f_dt.json --json dtu.json"
case_with '"skin": 5' >f_skin.json
row run_skin_range 3-number 2 "'skin' = 5|(0, 2]" "-" "$RB run --case f_skin.json"
case_with '"threads": 0' >f_thr.json
row run_case_threads_zero 3-number 2 "'threads' = 0|[1, inf)" "-" "$RB run --case f_thr.json"
case_with '"hold_outputs": 0' >f_ho.json
row run_hold_outputs_zero 3-number 2 "'hold_outputs' = 0|[1, 1e+06]" "-" "$RB run --case f_ho.json"
case_with '"ledger_tolerance": -1' >f_lt.json
row run_ledger_tolerance_negative 6-message 2 "'ledger_tolerance' = -1|(0, inf)" "-" "$RB run --case f_lt.json"
case_with "\"checkpoint_interval\": 0.005, \"checkpoint_path\": \"no/such/dir/c.ckpt\", $MODEL" >f_ck.json
row run_checkpoint_folder_missing 2-write 2 "no/such/dir/c.ckpt|checkpoint_path" "ck.json" "$RB run --case f_ck.json --json ck.json"
case_with "\"boundary\": \"walls\", $MODEL" >f_bmm.json
row run_boundary_mismatch 6-message 2 "'boundary' = walls|lees_edwards" "-" "$RB run --case f_bmm.json"
echo '{"sample": {"file": "nope.sample"}, "case": {"inertial_number": 0.01}}' >f_nosample.json
row run_sample_file_missing 6-message 2 "nope.sample|does not exist" "-" "$RB run --case f_nosample.json"
row run_nothing_to_run 6-message 2 "--case|--read-lammps-data" "-" "$RB run"
echo '[1, 2]' >f_array.json
row run_case_not_object 6-message 2 "f_array.json|JSON object" "-" "$RB run --case f_array.json"

# ---- the other commands: unknown names, malformed options, output paths that are files
touch afile
"$RB" sweep --print-preset tiny | sed 's/"luding_spring"/"no_such_law"/' >p_law.json
row sweep_preset_unknown 6-message 2 "'no_such'|quick" "-" "$RB sweep --preset no_such --out pu --quiet"
row sweep_preset_law_unknown 6-message 2 "p_law.json|'no_such_law'" "pl/plan.json" "$RB sweep --preset p_law.json --out pl --quiet"
"$RB" sweep --print-preset tiny | python3 -c "import json, sys; p = json.load(sys.stdin); p['psds'] = []; print(json.dumps(p))" >p_nopsd.json
row sweep_preset_no_psds 6-message 2 "p_nopsd.json|'psds' = []" "pn/plan.json" "$RB sweep --preset p_nopsd.json --out pn --quiet"
row sweep_shard_zero 3-number 2 "--shard '0/2'|1 <= K <= N" "-" "$RB sweep --preset tiny --shard 0/2 --out s0 --quiet"
row sweep_shard_text 3-number 2 "--shard 'a/b'|whole number" "-" "$RB sweep --preset tiny --shard a/b --out s0 --quiet"
row sweep_cases_file_missing 6-message 2 "no_such.txt" "-" "$RB sweep --preset tiny --cases no_such.txt --out s1 --quiet"
row sweep_out_is_a_file 2-write 2 "afile" "-" "$RB sweep --preset tiny --out afile --quiet"
row merge_shard_folder_missing 6-message 2 "no_such_dir" "m1/plan.json" "$RB merge --preset tiny --out m1 no_such_dir"
row merge_no_shards 6-message cli "shards" "-" "$RB merge --preset tiny --out m2"
row report_out_is_a_file 2-write 2 "--out 'afile'|folder" "-" "$RB report --preset tiny --no-battery --out afile"
row verify_unknown_protocol 6-message cli "no_such|hysteresis" "-" "$RB verify --law luding_spring --protocol no_such --out v1"
row verify_out_is_a_file 2-write 2 "afile" "-" "$RB verify --law luding_spring --protocol hysteresis --out afile"
# verify --params: a user's parameter file (docs/battery.md §F)
printf '%s\n' '{"law": "epsd", "params": {"mu_r": 0.05, "eta_r": 0.3}, "radius": 0.002, "density": 2650, "k_n": 5e4}' >up_good.json
printf '%s\n' '{"law": "epsd", "mu": -0.2}' >up_mu.json
printf '%s\n' '{"law": "epsd", "params": {"mu_r": -1}}' >up_mur.json
printf '%s\n' '{"law": "epsd", "radius": 0.002, "density": 2650, "k_n": 5e4, "dt": 1e-4}' >up_dt.json
printf '%s\n' '{"law": "epsd", "densty": 2650}' >up_key.json
printf '%s\n' '{"law": "epsd"' >up_trunc.json
row verify_params_runs 6-message 0 "effective mu_r = M_max/(a F_n) = 0.05|params.json" "-" "$RB verify --params up_good.json --protocol ball_stop --out vp_good && test -s vp_good/params.json"
row verify_params_mu 3-number cli "up_mu.json|'mu' = -0.2|> 0" "vp_mu/verdicts.json" "$RB verify --params up_mu.json --out vp_mu"
row verify_params_law_range 3-number cli "up_mur.json|mu_r|-1|[0, inf)" "vp_mur/verdicts.json" "$RB verify --params up_mur.json --out vp_mur"
row verify_params_dt 3-number cli "'dt' = 0.0001|t_c/10" "vp_dt/verdicts.json" "$RB verify --params up_dt.json --out vp_dt"
row verify_params_unknown_key 5-key cli "'densty'|unknown key|density" "vp_key/verdicts.json" "$RB verify --params up_key.json --out vp_key"
row verify_params_truncated 4-reader cli "up_trunc.json|not a JSON document" "vp_tr/verdicts.json" "$RB verify --params up_trunc.json --out vp_tr"
row verify_params_missing 6-message cli "no_such.json|cannot open" "-" "$RB verify --params no_such.json --out vp_no"
row verify_params_with_law 6-message cli "--params|--law" "-" "$RB verify --params up_good.json --law epsd --out vp_both"
# fabric: a snapshot's contact file (docs/fabric.md §2)
printf '%s\n' 'ITEM: TIMESTEP' 5 'ITEM: ROLLBENCH CONTACTS dim particles volume shear_axis' '2 2 1 1' \
  'ITEM: NUMBER OF ENTRIES' 1 \
  'ITEM: ENTRIES id_i id_j nx ny nz lx ly lz fn ftx fty ftz mobilisation sliding rolling_mobilisation' \
  '0 1 1 0 0 1 0 0 1 0 0 0 0 0 nan' >good.contacts
sed 's/^1$/2/' good.contacts >short.contacts
sed 's/^0 1 1 0 0 1 0 0 1 /0 1 1 0 0 1 0 0 x /' good.contacts >badnum.contacts
sed 's/^2 2 1 1$/2 2 -1 1/' good.contacts >badvol.contacts
row fabric_runs 6-message 0 "coordination|rattler_fraction" "-" "$RB fabric good.contacts"
row fabric_missing 6-message cli "no_such.dump|does not exist" "-" "$RB fabric no_such.dump"
row fabric_no_contacts_file 6-message cli "afile|.contacts" "-" "$RB fabric afile"
row fabric_frame 3-number cli "--frame '3'|0..0" "-" "$RB fabric good.contacts --frame 3"
row fabric_count 4-reader cli "short.contacts|line 9|truncated" "-" "$RB fabric short.contacts"
row fabric_number 4-reader cli "badnum.contacts|line 8|15 numbers" "-" "$RB fabric badnum.contacts"
row fabric_volume 3-number cli "volume = -1|> 0" "-" "$RB fabric badvol.contacts"
row fabric_csv_disk_full 2-write 2 "fab.csv|cannot write" "fab.csv" "$FULL $RB fabric good.contacts --csv fab.csv"
row bench_pairs_text 3-number cli "--pairs|x" "-" "$RB bench --pairs x --out b1"
row laws_unknown_kind 6-message cli "no_kind:epsd|rolling:epsd" "-" "$RB laws no_kind:epsd"

# ---- class 8: a folder in use. A slow sweep (the tiny preset to strain 6, some 15 s) holds
# its folder; a second sweep and a merge into it are refused; then it is killed (SIGKILL: the
# kernel drops its lock, as it does for any process that ends) and the folder is free again.
"$RB" sweep --print-preset tiny | sed 's/"strain_max": [0-9.e+-]*/"strain_max": 6/' >slow.json
"$RB" sweep --preset slow.json --out busy --quiet >busy.log 2>&1 &
first=$!
for _ in $(seq 1 300); do [[ -f busy/plan.json ]] && break; sleep 0.1; done
mkdir -p m_src && cp busy/plan.json m_src/
row sweep_folder_in_use 8-lock 2 "busy|in use" "-" "$RB sweep --preset slow.json --out busy --quiet --resume"
row merge_into_folder_in_use 8-lock 2 "busy|in use" "-" "$RB merge --preset slow.json --out busy m_src"
if ! kill -0 $first 2>/dev/null; then
  echo "fixture: the slow sweep into busy/ ended before the in-use rows ran (they prove nothing):"
  cat busy.log
  [[ $TALLY == --tally ]] || exit 1
else
  kill -KILL $first
  wait $first 2>/dev/null
fi

# two runs appending to one snapshot file: the second is refused while the first runs
with_case '"inertial_number": 0.01, "strain_end": 20, "output_interval": 1, "snapshot_interval": 1, "snapshot_path": "busy_snap.dump"' >busy_run.json
"$RB" run --case busy_run.json >busy_run.log 2>&1 &
first=$!
for _ in $(seq 1 300); do [[ -f busy_snap.dump.lock ]] && break; sleep 0.1; done
row run_snapshot_in_use 8-lock 2 "busy_snap.dump|in use|snapshot_path" "-" "$RB run --case busy_run.json"
if ! kill -0 $first 2>/dev/null; then
  echo "fixture: the long run into busy_snap.dump ended before the in-use row ran (it proves nothing):"
  cat busy_run.log
  [[ $TALLY == --tally ]] || exit 1
else
  kill -KILL $first
  wait $first 2>/dev/null
fi

# ---- classes 6 and 9 on a finished tiny sweep
if ! "$RB" sweep --preset tiny --out sw --quiet >sweep.log 2>&1; then
  echo "fixture: the tiny sweep into sw failed:"
  cat sweep.log
  exit 1
fi
row merge_unknown_preset_key 5-key 2 "'sede'|seed" "mk/plan.json" "$RB merge --preset p_key.json --out mk sw"
row merge_preset_not_json 6-message 2 "p_trunc.json|JSON" "mt/plan.json" "$RB merge --preset p_trunc.json --out mt sw"
row merge_disk_full 2-write 2 "cannot write|full_merge" "full_merge/cases/*/result.json" "$FULL $RB merge --preset tiny --out full_merge sw"
row report_unknown_preset 6-message nz "no_such_preset" "rep/report.md" "$RB report --preset no_such_preset --out rep"
printf 'no_such_case\n' >cases.txt
row sweep_cases_unknown 6-message nz "no_such_case|cases.txt" "-" "$RB sweep --preset tiny --cases cases.txt --out sc --quiet"
row sweep_shard_bad 6-message nz "--shard|9/2" "-" "$RB sweep --preset tiny --shard 9/2 --out sh --quiet"
case0=$(ls -d sw/cases/*/ | head -1)
cp -r sw sw_trunc
res0="sw_trunc/cases/$(basename "$case0")/result.json"
head -c 40 "$res0" >"$res0.cut" && mv "$res0.cut" "$res0"
row sweep_resume_truncated 6-message 2 "$(basename "$case0")/result.json" "-" "$RB sweep --preset tiny --out sw_trunc --resume --quiet"
# class 1: a result.json or a curve.csv changed after the run (the checksums say so)
cp -r sw sw_changed
resc="sw_changed/cases/$(basename "$case0")/result.json"
sed -i 's/"steps": \([0-9]\)/"steps": 9\1/' "$resc"
row sweep_result_changed 1-checksum 2 "$resc|corrupt" "-" "$RB sweep --preset tiny --out sw_changed --resume --quiet"
cp -r sw sw_curve
curvec="sw_curve/cases/$(basename "$case0")/curve.csv"
sed -i '3s/$/1/' "$curvec"
row sweep_curve_changed 1-checksum 2 "$curvec|corrupt" "-" "$RB sweep --preset tiny --out sw_curve --tables-only"

# class 9: a case that failed (its sample file was corrupt), then its cause removed: under
# --resume it stays failed and the sweep says so; --retry-failed computes it again
cp -r sw sw_failed
resf="sw_failed/cases/$(basename "$case0")/result.json"
mkdir -p keep && cp sw_failed/samples/*.sample keep/
for f in sw_failed/samples/*.sample; do sed -i '14s/$/1/' "$f"; done
rm "$resf"
"$RB" sweep --preset tiny --out sw_failed --resume --quiet >failed_run.log 2>&1
if ! grep -q '"status": "failed"' "$resf"; then
  echo "fixture: a case with a corrupt sample file did not fail:"
  cat failed_run.log "$resf"
  [[ $TALLY == --tally ]] || exit 1
fi
cp keep/*.sample sw_failed/samples/
row sweep_resume_failed_stays 9-failed 0 "stay failed|--retry-failed|corrupt" "-" "$RB sweep --preset tiny --out sw_failed --resume"
row sweep_retry_failed 9-failed 0 "1 computed|now not failed" "-" "$RB sweep --preset tiny --out sw_failed --resume --retry-failed && ! grep -q '\"status\": \"failed\"' $resf && echo 'now not failed'"

echo
printf 'tried %d  clear %d  unclear %d  crash %d  silent %d\n' "${count[tried]}" "${count[clear]}" "${count[unclear]}" \
  "${count[crash]}" "${count[silent]}"
if ((${#fails[@]})); then
  echo
  echo "rows not clear:"
  printf '  %s\n' "${fails[@]}"
fi
[[ $TALLY == --tally ]] && exit 0
((${#fails[@]} == 0))
