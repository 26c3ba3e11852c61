#!/usr/bin/env bash
# spall analyze --batch in threads and resumed: the table (batch.csv, batch.json) with
# --threads 2 equals --threads 1 byte for byte (figures drawn too: PLplot under its lock);
# a batch stopped after 2 records (the SIGTERM path, by its test hook) or killed (SIGKILL)
# and then resumed gives the same bytes as the uninterrupted run; --resume refuses a changed
# manifest, changed options, a folder without manifest.json, and --force with it.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
ORD=bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983
# three synthetic records: shaft harmonics in noise, with 3.5848-order (outer race) or
# 5.4152-order (inner race) impacts
python3 - "$tmp" <<'PY'
import sys, math, random
d = sys.argv[1]; random.seed(5)
fs, n, f = 10000, 40000, 25.0
for name, order, imp in (("healthy", 3.5848, 0.0), ("outer", 3.5848, 4.0), ("inner", 5.4152, 4.0)):
    x = [0.0] * n
    T = fs / (order * f)
    k = 0
    while k * T < n - 200:
        i0 = int(k * T)
        for j in range(200):
            x[i0 + j] += imp * math.exp(-j / 25.0) * math.sin(2 * math.pi * 3000 * j / fs)
        k += 1
    with open("%s/%s.csv" % (d, name), "w") as o:
        o.write("t,acc\n")
        for i in range(n):
            v = x[i] + 0.5 * math.sin(2 * math.pi * f * i / fs) + random.gauss(0, 0.5)
            o.write("%.6f,%.6f\n" % (i / fs, v))
PY
{
  echo 'file,channel,rpm,orders,label'
  for r in 1 2; do for k in healthy:none outer:bpfo inner:bpfi; do
    printf '%s.csv,acc,1500,"%s",%s\n' "${k%%:*}" "$ORD" "${k##*:}"
  done; done
} > "$tmp/man.csv"
run() { "$SPALL" analyze --batch "$tmp/man.csv" --quiet "$@"; }
same() { # what dirA dirB: batch.csv and batch.json byte for byte
  if cmp -s "$2/batch.csv" "$3/batch.csv" && cmp -s "$2/batch.json" "$3/batch.json"; then ok "$1";
  else bad "$1"; diff "$2/batch.csv" "$3/batch.csv" | head -5; fi
}
run --out "$tmp/t1" --threads 1 --no-plots; check "threads 1: exit code" 0 $?
check "threads 1: 6 rows" 7 "$(wc -l < "$tmp/t1/batch.csv")"
check "threads 1: the outer-race record found" bpfo "$(field "$tmp/t1/batch.json" "d['table'][1]['fault']")"
check "threads 1: the inner-race record found" bpfi "$(field "$tmp/t1/batch.json" "d['table'][2]['fault']")"
run --out "$tmp/t2" --threads 2 --no-plots; check "threads 2: exit code" 0 $?
same "threads 2: the table equals threads 1 (manifest order)" "$tmp/t1" "$tmp/t2"
# figures drawn by two threads at once (4 records)
head -5 "$tmp/man.csv" > "$tmp/man4.csv"
"$SPALL" analyze --batch "$tmp/man4.csv" --quiet --out "$tmp/f1" --threads 1; check "figures, threads 1: exit code" 0 $?
"$SPALL" analyze --batch "$tmp/man4.csv" --quiet --out "$tmp/f2" --threads 2; check "figures, threads 2: exit code" 0 $?
same "figures, threads 2: the table equals threads 1" "$tmp/f1" "$tmp/f2"
check "figures, threads 2: every record's figures" 4 "$(ls "$tmp"/f2/*/envelope_spectrum.png 2>/dev/null | wc -l)"

# stopped after 2 records (what SIGTERM does), then resumed
SPALL_TEST_BATCH_STOP_AFTER=2 run --out "$tmp/s" --threads 2 --no-plots 2> "$tmp/s.err"
check "stopped: exit code" 1 $?
check "stopped: no table written" no "$([ -e "$tmp/s/batch.csv" ] && echo yes || echo no)"
grep -q -- "--resume" "$tmp/s.err" && ok "stopped: the message says --resume continues" || bad "stopped: message: $(cat "$tmp/s.err")"
ndone=$(ls "$tmp"/s/*/summary.json 2>/dev/null | wc -l)
[ "$ndone" -ge 2 ] && [ "$ndone" -lt 6 ] && ok "stopped: $ndone of 6 records analysed (2..5)" || bad "stopped: $ndone records analysed"
run --out "$tmp/s" --threads 2 --no-plots --resume; check "resumed: exit code" 0 $?
same "resumed: the table equals the uninterrupted run" "$tmp/t1" "$tmp/s"

# killed (SIGKILL) once the first record is done, then resumed
"$SPALL" analyze --batch "$tmp/man.csv" --quiet --out "$tmp/k" --threads 2 --no-plots &
pid=$! # spall itself (not a subshell), so that SIGKILL reaches it
for i in $(seq 1 600); do
  [ "$(ls "$tmp"/k/*/summary.json 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
run --out "$tmp/k" --threads 2 --no-plots --resume; check "killed, resumed: exit code" 0 $?
same "killed, resumed: the table equals the uninterrupted run" "$tmp/t1" "$tmp/k"

# what --resume refuses
sed 's/^inner.csv,acc,1500/inner.csv,acc,1510/' "$tmp/man.csv" > "$tmp/man2.csv"
"$SPALL" analyze --batch "$tmp/man2.csv" --quiet --out "$tmp/s" --no-plots --resume 2> "$tmp/r1.err"
check "changed manifest: exit code" 2 $?
grep -q "the manifest differs" "$tmp/r1.err" && ok "changed manifest: named" || bad "changed manifest: $(cat "$tmp/r1.err")"
run --out "$tmp/s" --resume --method kurtogram 2> "$tmp/r2.err"; check "changed options: exit code" 2 $?
grep -q "the options differ" "$tmp/r2.err" && ok "changed options: named" || bad "changed options: $(cat "$tmp/r2.err")"
same "refused resumes leave the table as it was" "$tmp/t1" "$tmp/s"
run --out "$tmp/none" --resume 2> "$tmp/r3.err"; check "no manifest.json: exit code" 2 $?
grep -q "no manifest.json" "$tmp/r3.err" && ok "no manifest.json: named" || bad "no manifest.json: $(cat "$tmp/r3.err")"
run --out "$tmp/s" --resume --force 2> /dev/null; check "--resume --force: exit code" 2 $?
"$SPALL" analyze "$tmp/outer.csv" --channel acc --rpm 1500 --orders "$ORD" --threads 2 --out "$tmp/one" 2> /dev/null
check "--threads without --batch: exit code" 2 $?
run --out "$tmp/z" --threads 0 2> /dev/null; check "--threads 0: exit code" 2 $?
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
