#!/usr/bin/env bash
# Every example case:
#  1. parses, validates and builds its model (spall case --check, exit code 0);
#  2. runs, shortened (8 periods, or 5 ms of simulated time for the cases given in
#     seconds): exit code 0, a summary.json that parses, not partial, t_final_s =
#     duration_s, samples > 0 and every statistic finite;
#  3. three run in full and their key numbers are compared with the committed answers in
#     tests/data/examples_answers.txt: the healthy seed 000 case is period-1 at 12000 rpm
#     (seed 000 section 5.1), the 2 mm inner- and outer-race cases keep their recorded
#     motion and statistics.
# The diagnosis verdicts are not checked here (tests/test_diagnosis*.c do that).
set -u
SPALL=$1
SRC=$2
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { echo "PASS $1"; pass=$((pass+1)); }
ko() { echo "FAIL $1"; fail=$((fail+1)); }
# summary.json checks of a run: prints "ok" or what is wrong
summary_ok() {
  python3 - "$1/summary.json" <<'PY'
import json, math, sys
try:
    s = json.load(open(sys.argv[1]))
except Exception as e:
    print("summary.json unreadable: %s" % e); sys.exit()
r = s.get("run", {})
bad = []
if s.get("partial") is not False: bad.append("partial = %r" % s.get("partial"))
if not abs(r.get("t_final_s", -1) - r.get("duration_s", -2)) <= 1e-9 * abs(r.get("duration_s", 1)):
    bad.append("t_final_s %r != duration_s %r" % (r.get("t_final_s"), r.get("duration_s")))
if not r.get("samples", 0) > 0: bad.append("samples = %r" % r.get("samples"))
for name, st in s.get("statistics", {}).items():
    for k, v in st.items():
        if k != "unit" and not (isinstance(v, (int, float)) and math.isfinite(v)):
            bad.append("statistics.%s.%s = %r" % (name, k, v))
if not s.get("statistics"): bad.append("no statistics")
print("ok" if not bad else "; ".join(bad[:4]))
PY
}

for f in "$SRC"/examples/*.ini "$SRC"/examples/*/*.ini; do
  [ -e "$f" ] || continue
  b=$(basename "$f" .ini)
  if out=$("$SPALL" case --check "$f" 2>&1); then ok "$b: case --check: $out"; else ko "$b: case --check (exit $?): $out"; fi
  # shortened run: a case given in seconds keeps its mode
  if grep -qE '^[[:space:]]*duration[[:space:]]*=' "$f"; then
    SHORT=(--set solver.duration=5ms --set solver.transient=1ms)
  else
    SHORT=(--set solver.periods=8 --set solver.transient_periods=2)
  fi
  "$SPALL" simulate "$f" "${SHORT[@]}" --no-plots --quiet --out "$tmp/s_$b" >/dev/null 2>"$tmp/s_$b.err"
  rc=$?
  if [ $rc -ne 0 ]; then ko "$b: short run: expected exit 0, got $rc: $(head -c 300 "$tmp/s_$b.err")"; continue; fi
  got=$(summary_ok "$tmp/s_$b")
  if [ "$got" = ok ]; then ok "$b: short run: exit 0, summary.json complete"; else ko "$b: short run: $got"; fi
done

ANSWERS="$SRC/tests/data/examples_answers.txt"
for b in $(grep -v '^#' "$ANSWERS" | awk 'NF {print $1}' | sort -u); do
  "$SPALL" simulate "$SRC/examples/$b.ini" --out "$tmp/$b" --quiet --no-plots 2>"$tmp/$b.err"
  rc=$?
  if [ $rc -ne 0 ]; then ko "$b: full run: expected exit 0, got $rc: $(head -c 300 "$tmp/$b.err")"; continue; fi
  ok "$b: full run: exit 0"
  got=$(summary_ok "$tmp/$b")
  if [ "$got" = ok ]; then ok "$b: summary.json complete"; else ko "$b: $got"; fi
  # every answer line of this example: key expected tol (expected may hold spaces)
  while IFS= read -r line; do
    res=$(python3 - "$tmp/$b/summary.json" "$line" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = sys.argv[2].split()
key, tol, exp = f[1], f[-1], " ".join(f[2:-1])
v = s
try:
    for k in key.split("."): v = v[k]
except (KeyError, TypeError):
    print("FAIL %s: expected %s, got no such key" % (key, exp)); sys.exit()
if tol == "=":
    good = str(v) == exp
    print("%s %s: expected %s, got %s" % ("PASS" if good else "FAIL", key, exp, v))
else:
    e, t = float(exp), float(tol)
    good = isinstance(v, (int, float)) and abs(v - e) <= t * abs(e)
    print("%s %s: expected %.17g, got %r (rel tol %g)" % ("PASS" if good else "FAIL", key, e, v, t))
PY
)
    case "$res" in PASS*) ok "$b ${res#PASS }" ;; *) ko "$b ${res#FAIL }" ;; esac
  done < <(grep -v '^#' "$ANSWERS" | awk -v b="$b" '$1 == b')
done
# the closed form behind the frequency answers: BPFO + BPFI = Z f_shaft (seed 000: 9 x 200 Hz)
got=$(python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['frequencies']; print('%.9f' % (f['bpfo_hz'] + f['bpfi_hz']))" "$tmp/seed000_healthy/summary.json" 2>&1)
if [ "$got" = "1800.000000000" ]; then ok "BPFO + BPFI = Z f_shaft: expected 1800.000000000 Hz, got $got"
else ko "BPFO + BPFI = Z f_shaft: expected 1800.000000000 Hz, got $got"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ] && [ $pass -gt 0 ]
