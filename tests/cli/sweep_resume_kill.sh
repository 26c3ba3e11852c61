#!/usr/bin/env bash
# spall sweep: a sweep killed with SIGKILL in mid-run resumes with --resume and ends with
# tables byte-identical to an uninterrupted run; thread count 2 vs 1 gives identical
# tables; a stopped (SIGTERM) sweep leaves a valid partial result marked partial.
# Usage: sweep_resume_kill.sh SPALL_EXE SOURCE_DIR
set -u
SPALL=$1
SRC=$2
T=$(mktemp -d "${TMPDIR:-/tmp}/spall_sweep_kill.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS $1"; else echo "FAIL $1"; fail=1; fi; }
CASE="$SRC/examples/sweeps/seed000_fig7a_healthy.ini"
# 12 points of 150 periods each (100 discarded): about 0.05 s of CPU per point
ARGS=(--param operating.speed=8000:13500:500rpm --set solver.periods=150 --set solver.transient_periods=100 --no-plots --quiet)

"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/ref" --threads 2
check "uninterrupted sweep (2 threads) exits 0" "[ $? -eq 0 ]"

# start on 1 thread, kill -9 once 3 records exist (or after 20 s)
"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/killed" --threads 1 &
pid=$!
for _ in $(seq 1 400); do
  n=$(ls "$T/killed/points" 2>/dev/null | grep -c '^p.*\.bin$')
  [ "${n:-0}" -ge 3 ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
n=$(ls "$T/killed/points" 2>/dev/null | grep -c '^p.*\.bin$')
echo "records when killed: $n of 12"
check "the kill happened mid-run (1..11 records)" "[ $n -ge 1 ] && [ $n -lt 12 ]"
check "a killed sweep leaves no summary.json" "[ ! -e $T/killed/summary.json ]"
touch "$T/killed/points/.p00000011.bin.tmp-Ab12Cd"  # as a kill during a commit leaves it
touch "$T/killed/.bifurcation.png.tmp-Xy34Zw"       # ... and a kill while plotting

"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/killed" --threads 2 --resume
check "--resume exits 0" "[ $? -eq 0 ]"
for f in sweep.csv bifurcation.csv; do
  check "$f after kill -9 + --resume is byte-identical to the uninterrupted run" "cmp -s $T/ref/$f $T/killed/$f"
done
check "--resume removed the stale record temporary" "[ ! -e $T/killed/points/.p00000011.bin.tmp-Ab12Cd ]"
check "--resume removed the stale figure temporary" "[ ! -e $T/killed/.bifurcation.png.tmp-Xy34Zw ]"
check "summary.json after resume says partial: false" "grep -q '\"partial\":[[:space:]]*false' $T/killed/summary.json"

# resume with another --set is refused (manifest hash), exit 2, nothing changed
"$SPALL" sweep "$CASE" "${ARGS[@]}" --set rotor.damping=210 --out "$T/killed" --resume 2>"$T/err"
rc=$?
check "--resume of a different sweep: exit 2 (got $rc)" "[ $rc -eq 2 ]"
check "  ... the message says 'different sweep'" "grep -q 'different sweep' $T/err"

# SIGTERM: stops after the points in flight, partial result, exit 1; --resume completes it
"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/term" --threads 1 &
pid=$!
for _ in $(seq 1 400); do
  n=$(ls "$T/term/points" 2>/dev/null | grep -c '^p.*\.bin$')
  [ "${n:-0}" -ge 2 ] && break
  sleep 0.05
done
kill -TERM $pid
wait $pid
rc=$?
n=$(ls "$T/term/points" | grep -c '^p.*\.bin$')
echo "records after SIGTERM: $n of 12 (exit $rc)"
if [ "$n" -lt 12 ]; then
  check "SIGTERM: exit 1" "[ $rc -eq 1 ]"
  check "SIGTERM: summary.json marks the result partial" "grep -q '\"partial\":[[:space:]]*true' $T/term/summary.json"
  check "SIGTERM: the partial sweep.csv has one row per record" "[ \$((\$(wc -l < $T/term/sweep.csv) - 1)) -eq $n ]"
else
  echo "SKIP SIGTERM checks: the sweep finished before the signal arrived"
fi
"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/term" --resume
check "after SIGTERM, --resume completes: sweep.csv identical" "cmp -s $T/ref/sweep.csv $T/term/sweep.csv"

# shards through the CLI, then spall merge: the same bytes as one run
"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/s0" --shard 0/2 --threads 1
rc0=$?
"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/s1" --shard 1/2 --threads 1
rc1=$?
check "each shard alone is partial: exit 1 and 1 (got $rc0 $rc1)" "[ $rc0 -eq 1 ] && [ $rc1 -eq 1 ]"
"$SPALL" merge "$T/s0" "$T/s1" --out "$T/merged" --no-plots --quiet
check "spall merge exits 0" "[ $? -eq 0 ]"
check "merged shards: sweep.csv identical to one run" "cmp -s $T/ref/sweep.csv $T/merged/sweep.csv"
check "merged shards: bifurcation.csv identical to one run" "cmp -s $T/ref/bifurcation.csv $T/merged/bifurcation.csv"
"$SPALL" sweep "$CASE" "${ARGS[@]}" --set rotor.damping=210 --out "$T/other" --shard 0/2 --quiet
"$SPALL" merge "$T/s0" "$T/other" --out "$T/bad" --quiet 2>"$T/err"
rc=$?
check "merging shards of different sweeps: exit 2 (got $rc)" "[ $rc -eq 2 ] && grep -q 'different sweeps' $T/err"
exit $fail
