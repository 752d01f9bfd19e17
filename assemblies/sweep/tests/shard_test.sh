#!/usr/bin/env bash
# ctest sweep_shards (label assemblies): the `tiny` sweep run unsharded and as 2 shards through
# GNU parallel, merged, and compared with the unsharded run.
#
# Byte-identical required: plan.json, samples/*, every case's curve.csv and snapshot.dump, the
# sweep tables curves.csv, steady_state.csv, rate_dependence.csv, units.csv, and the report's
# comparison.csv, seed_000_test.csv and plots/*.gp (and *.png when gnuplot is there).
# Excluded, because they are the measured wall-clock time of a run (machine and load, not plan,
# case and sample): result.json's `wall_seconds`; cases.csv's wall_s, us_per_step and
# ns_per_particle_step and comparison.csv's us_per_step, ns_per_particle_step and ns_ratio_to_M5, computed from
# it; report.md, which prints those costs and the sweep's wall time in its text.
# Also: bad --shard values are refused naming the option, the value and what is allowed;
# --resume works within a shard folder and refuses another selection; an incomplete merge fails
# and names the missing cases; the generated Slurm script runs shard K/N and submits one merge.
#
# usage: shard_test.sh ROLLBENCH WORK_DIR
set -euo pipefail
rb=$1
work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v parallel >/dev/null ||
  fail "GNU parallel is not installed (Debian package 'parallel'; './run.sh test' installs it as root)"
start=$SECONDS
rm -rf "$work"
mkdir -p "$work"
cd "$work"
work=$(pwd -P)  # as the generated script will print it

# --- bad input: refused before any work, with the option, the value and what is allowed
for bad in 0/2 3/2 1/0 x 1/2/3; do
  if msg=$("$rb" sweep --preset tiny --shard "$bad" --out bad 2>&1); then fail "--shard $bad accepted"; fi
  grep -qF -- "--shard '$bad'" <<<"$msg" && grep -qF "allowed: K/N with integers 1 <= K <= N" <<<"$msg" ||
    fail "--shard $bad: unclear message: $msg"
done
if msg=$("$rb" sweep --preset tiny --shard 1/9 --out bad 2>&1); then fail "--shard 1/9 accepted (8 cases)"; fi
grep -qF "N <= 8" <<<"$msg" || fail "--shard 1/9: unclear message: $msg"
[[ ! -e bad ]] || fail "a refused --shard left a folder behind"

# --- unsharded, then 2 shards through GNU parallel (2 cores: 2 shards of 1 case at a time)
"$rb" sweep --preset tiny --out full --quiet >full.log
parallel --halt now,fail=1 "$rb" sweep --preset tiny --shard {}/2 --out shard{} --jobs 1 --quiet ::: 1 2 >parallel.log
[[ -f shard1/shard.json && -f shard2/shard.json ]] || fail "a shard folder has no shard.json"
[[ ! -e shard1/cases.csv ]] || fail "a shard wrote the sweep's tables (they would describe missing cases)"
mapfile -t ids < <("$rb" sweep --preset tiny --list-cases)
mapfile -t ids2 < <("$rb" sweep --preset tiny --shard 2/2 --list-cases)
((${#ids[@]} == 8 && ${#ids2[@]} == 4)) || fail "--list-cases: ${#ids[@]} cases, shard 2/2 ${#ids2[@]}"
[[ ${ids2[0]} == "${ids[1]}" && ${ids2[3]} == "${ids[7]}" ]] || fail "shard 2/2 is not the odd indices"

# --- resume within a shard folder: only its unfinished case runs, with the same bytes
cp shard2/cases/"${ids2[1]}"/curve.csv before.csv
rm shard2/cases/"${ids2[1]}"/result.json
"$rb" sweep --preset tiny --shard 2/2 --out shard2 --resume --jobs 1 --quiet >resume.log
grep -qF "4 of 8 cases (1 computed, 3 reused, 0 failed)" resume.log || fail "resume in a shard: $(cat resume.log)"
cmp before.csv shard2/cases/"${ids2[1]}"/curve.csv || fail "a resumed case differs from its first run"
if msg=$("$rb" sweep --preset tiny --out shard2 --resume --quiet 2>&1); then fail "a shard folder resumed as the whole sweep"; fi
grep -qF "was started for shard 2/2 and the whole plan was asked" <<<"$msg" || fail "resume without --shard: $msg"

# --- an incomplete merge names what is missing and writes no tables
if msg=$("$rb" merge --preset tiny --out partial shard1 2>&1); then fail "a merge of shard 1 of 2 succeeded"; fi
grep -qF "merge incomplete: 4 of 8 cases" <<<"$msg" && grep -qF "${ids[1]}" <<<"$msg" || fail "incomplete merge: $msg"
[[ ! -e partial/cases.csv ]] || fail "an incomplete merge wrote the tables"

# --- merge, and compare with the unsharded run
"$rb" merge --preset tiny --out merged shard1 shard2 >merge.log
grep -qF "8 cases (8 copied now" merge.log || fail "merge: $(cat merge.log)"

same() { cmp -s "$1" "$2" || fail "$1 and $2 differ"; }
# the file without the named CSV columns; every named column must be there
drop_columns() {
  awk -F, -v names="$2" '
    NR == 1 { n = split(names, d, " "); for (j = 1; j <= n; ++j) want[d[j]] = 1
              for (i = 1; i <= NF; ++i) if ($i in want) { skip[i] = 1; ++found }
              if (found != n) { print "missing column among: " names > "/dev/stderr"; exit 3 } }
    { s = ""; for (i = 1; i <= NF; ++i) if (!(i in skip)) s = s (s == "" ? "" : ",") $i; print s }' "$1"
}
same_without_columns() {
  cmp -s <(drop_columns "$1" "$3") <(drop_columns "$2" "$3") || fail "$1 and $2 differ beyond the columns $3"
}
without_wall_time() {
  [[ $(grep -c '^  "wall_seconds": ' "$1") == 1 ]] || fail "$1 has no wall_seconds line"
  grep -v '^  "wall_seconds": ' "$1"
}

[[ $(cd full && find . -type f | sort) == $(cd merged && find . -type f | sort) ]] ||
  fail "the merged folder's files are not the unsharded folder's: $(diff <(cd full && find . -type f | sort) <(cd merged && find . -type f | sort))"
same full/plan.json merged/plan.json
for s in full/samples/*; do same "$s" "merged/samples/${s##*/}"; done
for id in "${ids[@]}"; do
  same "full/cases/$id/curve.csv" "merged/cases/$id/curve.csv"
  same "full/cases/$id/snapshot.dump" "merged/cases/$id/snapshot.dump"
  cmp -s <(without_wall_time "full/cases/$id/result.json") <(without_wall_time "merged/cases/$id/result.json") ||
    fail "case $id: result.json differs in a field other than wall_seconds"
done
for t in curves.csv steady_state.csv rate_dependence.csv units.csv; do same "full/$t" "merged/$t"; done
same_without_columns full/cases.csv merged/cases.csv "wall_s us_per_step ns_per_particle_step"

# --- the merged folder is the finished sweep for --resume and for the report
"$rb" sweep --preset tiny --out merged --resume --quiet >resume_merged.log
grep -qF "8 cases (0 computed, 8 reused, 0 failed)" resume_merged.log || fail "resume of the merge: $(cat resume_merged.log)"
mkdir -p report_full report_merged
cp -r full report_full/sweep
cp -r merged report_merged/sweep
for r in report_full report_merged; do
  "$rb" report --preset tiny --no-battery --resume --quiet --out "$r" >"$r.log"
  grep -qF "0 computed, 8 reused" "$r.log" || fail "report on $r recomputed cases: $(cat "$r.log")"
done
for t in seed_000_test.csv steady_state.csv rate_dependence.csv curves.csv units.csv; do
  same "report_full/$t" "report_merged/$t"
done
same_without_columns report_full/comparison.csv report_merged/comparison.csv "us_per_step ns_per_particle_step ns_ratio_to_M5"
same_without_columns report_full/cases.csv report_merged/cases.csv "wall_s us_per_step ns_per_particle_step"
for g in report_full/plots/*.gp report_full/plots/*.png; do
  [[ -e $g ]] && same "$g" "report_merged/plots/${g##*/}"
done

# --- the Slurm script: sbatch and rollbench replaced by recorders, tasks run by hand
mkdir fake
printf '#!/bin/sh\nfor a in "$@"; do printf "%%s\\n" "$a"; done >>"%s/sbatch.args"\necho x >>"%s/sbatch.calls"\n' "$work" "$work" >fake/sbatch
printf '#!/bin/sh\necho "$*" >>"%s/rollbench.calls"\n' "$work" >fake/rollbench
chmod +x fake/sbatch fake/rollbench
"$rb" sweep --preset tiny --emit-slurm 2 --out slurm >job.sh
bash -n job.sh || fail "job.sh is not valid bash"
grep -qx '#SBATCH --array=1-2' job.sh || fail "job.sh has no #SBATCH --array=1-2"
for k in 1 2 1; do  # task 1 twice: a requeued task must not submit a second merge
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_JOB_ID=77 SLURM_CPUS_PER_TASK=1 \
    ROLLBENCH="$work/fake/rollbench" PATH="$work/fake:$PATH" bash job.sh
done
[[ $(wc -l <sbatch.calls) == 1 ]] || fail "the merge job was submitted $(wc -l <sbatch.calls) times"
grep -qx -- '--dependency=afterany:77' sbatch.args || fail "merge job without dependency on the array: $(cat sbatch.args)"
bash -c "$(sed -n 's/^--wrap=//p' sbatch.args)"  # what the merge job runs
expected="sweep --preset tiny --shard 1/2 --out $work/slurm/shards/1 --resume --jobs 1
sweep --preset tiny --shard 2/2 --out $work/slurm/shards/2 --resume --jobs 1
sweep --preset tiny --shard 1/2 --out $work/slurm/shards/1 --resume --jobs 1
merge --preset tiny --out $work/slurm/sweep $work/slurm/shards/1 $work/slurm/shards/2"
[[ $(cat rollbench.calls) == "$expected" ]] || fail "job.sh ran: $(cat rollbench.calls)"

echo "sweep_shards: sharded (2 shards, GNU parallel) and merged sweep equals the unsharded one; $((SECONDS - start)) s"
rm -rf "$work"
