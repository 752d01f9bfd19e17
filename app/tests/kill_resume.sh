#!/usr/bin/env bash
# ctest `cli_kill_resume` (label robustness): a sweep killed with SIGKILL and resumed loses and
# duplicates nothing. The tiny preset run to strain 6 (8 cases, some 15 s) is computed once
# uninterrupted; then, for each kill point, it is started afresh in another folder, killed with
# SIGKILL (no handler runs: a crash, a machine that stops) at that point, and resumed with
# --resume to the end. Every file of the resumed folder must equal the
# uninterrupted one byte for byte — curves, snapshots, samples, plan and tables — except the two
# that hold wall times: each result.json must equal it with `wall_seconds` (and the checksum,
# which covers it) left out, and cases.csv with its wall-time columns left out.
#
# usage: kill_resume.sh ROLLBENCH WORK_DIR
set -u
RB=$1
W=$2
rm -rf "$W"
mkdir -p "$W"
cd "$W" || exit 1

"$RB" sweep --print-preset tiny | sed 's/"strain_max": [0-9.e+-]*/"strain_max": 6/' >slow.json
if ! "$RB" sweep --preset slow.json --out ref --quiet >ref.log 2>&1; then
  echo "the uninterrupted sweep failed:"
  cat ref.log
  exit 1
fi
echo "uninterrupted: $(tail -1 ref.log)"

# result.json without its wall time (and the checksum over it); cases.csv without its wall-time columns
normalise() {
  python3 - "$1" <<'EOF'
import csv, json, os, sys
root = sys.argv[1]
for dirpath, _, files in os.walk(root):
    for f in files:
        p = os.path.join(dirpath, f)
        if f == "result.json":
            j = json.load(open(p))
            for k in ("wall_seconds", "checksum"):
                j.pop(k, None)
            open(p, "w").write(json.dumps(j, sort_keys=True, indent=1))
        elif f == "cases.csv" and dirpath == root:
            rows = list(csv.reader(open(p)))
            drop = {i for i, h in enumerate(rows[0]) if h in ("wall_s", "us_per_step", "ns_per_particle_step")}
            with open(p, "w", newline="") as out:
                csv.writer(out).writerows([[c for i, c in enumerate(r) if i not in drop] for r in rows])
EOF
}
cp -r ref ref_n
normalise ref_n

# Kill points by progress, not by time (the same under any load): a second into the first case,
# and as soon as 2, then 6 of the 8 cases have finished (the next ones are then running).
fails=0
for point in 0 2 6; do
  dir="killed_$point"
  "$RB" sweep --preset slow.json --out "$dir" --quiet >"$dir.log" 2>&1 &
  pid=$!
  if ((point == 0)); then
    sleep 1
  else
    for _ in $(seq 1 6000); do
      (($(find "$dir/cases" -name result.json 2>/dev/null | wc -l) >= point)) && break
      kill -0 $pid 2>/dev/null || break
      sleep 0.05
    done
  fi
  if ! kill -0 $pid 2>/dev/null; then
    echo "kill point $point: the sweep had already ended; the point proves nothing"
    fails=$((fails + 1))
    continue
  fi
  kill -KILL $pid
  wait $pid 2>/dev/null
  done_before=$(find "$dir/cases" -name result.json 2>/dev/null | wc -l)
  if ! "$RB" sweep --preset slow.json --out "$dir" --resume --quiet >>"$dir.log" 2>&1; then
    echo "kill point $point: the resumed sweep failed:"
    cat "$dir.log"
    fails=$((fails + 1))
    continue
  fi
  normalise "$dir"
  if diff -r ref_n "$dir" >"$dir.diff"; then
    echo "killed with $done_before of 8 cases finished: the resumed folder equals the uninterrupted one"
  else
    echo "killed with $done_before of 8 cases finished: the resumed folder DIFFERS:"
    head -20 "$dir.diff"
    fails=$((fails + 1))
  fi
done
((fails == 0))
