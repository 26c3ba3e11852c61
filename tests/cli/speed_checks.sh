#!/usr/bin/env bash
# spall analyze checks the speed and rate it is given against the file: a --fs that
# contradicts a CSV time column or an audio header warns (stderr, saying which is used), a
# --rpm more than 1 % off the speed a CWRU .mat stores warns naming both; the shaft speed
# estimated from the spectrum (harmonic sum within +-3 %) lands in summary.json as
# analysis.shaft_speed_estimate_rpm, is said on the terminal when > 0.5 % off, and is used
# for the fault frequencies only with --rpm estimate.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
num() { sed -n "s/^[[:space:]]*\"$1\":[[:space:]]*\([-0-9.eE+]*\).*/\1/p" "$2" | head -1; }
ORD=bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983
# a record with shaft harmonics at 1 % above 1500 rpm (25.25 Hz), 8 s at 10 kHz, in noise
python3 - "$tmp" <<'PY'
import sys, math, random, wave, struct
d = sys.argv[1]; random.seed(7)
fs, n, f = 10000, 80000, 25.0 * 1.01
amp = [1.0, 0.6, 0.4, 0.3, 0.2]
x = [sum(a * math.sin(2 * math.pi * (k + 1) * f * i / fs + k) for k, a in enumerate(amp)) + random.gauss(0, 1.5)
     for i in range(n)]
with open(d + "/rec.csv", "w") as o:
    o.write("t,acc\n")
    for i, v in enumerate(x): o.write("%.6f,%.6f\n" % (i / fs, v))
m = max(abs(v) for v in x)
w = wave.open(d + "/rec.wav", "wb"); w.setnchannels(1); w.setsampwidth(2); w.setframerate(fs)
w.writeframes(b"".join(struct.pack("<h", int(30000 * v / m)) for v in x)); w.close()
PY
"$SPALL" analyze "$tmp/rec.csv" --channel acc --orders $ORD --rpm 1500 --fs 12000 --no-plots --out "$tmp/a1" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ $rc -eq 0 ] && grep -q 'warning: --fs 12000 Hz contradicts the CSV time column (10000 Hz' "$tmp/err" && grep -q 'using --fs as given' "$tmp/err"; then
  ok "--fs against a CSV time column warns: $(grep warning "$tmp/err")"; else bad "--fs vs CSV: exit $rc: $(cat "$tmp/err")"; fi
"$SPALL" analyze "$tmp/rec.wav" --orders $ORD --rpm 1500 --fs 8kHz --no-plots --out "$tmp/a2" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ $rc -eq 0 ] && grep -q "warning: --fs 8000 Hz contradicts the audio file's header (10000 Hz" "$tmp/err"; then
  ok "--fs against a WAV header warns"; else bad "--fs vs WAV: exit $rc: $(cat "$tmp/err")"; fi
"$SPALL" analyze "$tmp/rec.wav" --orders $ORD --rpm 1500 --fs 10kHz --no-plots --out "$tmp/a3" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ $rc -eq 0 ] && ! grep -q 'warning' "$tmp/err"; then ok "agreeing --fs: no warning"; else bad "agreeing --fs: exit $rc: $(cat "$tmp/err")"; fi
# the estimate: 1515 rpm within 0.1 %, said on the terminal, not used without --rpm estimate
est=$(num shaft_speed_estimate_rpm "$tmp/a3/summary.json"); used=$(num rpm "$tmp/a3/summary.json")
if python3 -c "import sys; sys.exit(0 if abs(float('$est')-1515)<=1.515 else 1)"; then ok "estimate $est rpm vs true 1515 (within 0.1 %)"; else bad "estimate $est rpm vs 1515"; fi
if grep -q 'note: the spectrum puts the shaft at 151[45]\.[0-9] rpm' "$tmp/err" && [ "$used" = "1500" ]; then
  ok "terminal note for a 1 % difference; the fault frequencies keep --rpm 1500"; else bad "note/use: rpm $used: $(cat "$tmp/err")"; fi
"$SPALL" analyze "$tmp/rec.wav" --orders $ORD --rpm estimate --no-plots --out "$tmp/a4" > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q -- '--rpm estimate searches near the speed stored in the file' "$tmp/err"; then
  ok "--rpm estimate without a stored speed: usage error"; else bad "--rpm estimate, no stored speed: exit $rc: $(cat "$tmp/err")"; fi
DATA=${SPALL_SHARED_DIR:-$SRC/../shared}/data/cwru
rec=$DATA/CWRU_105_IR007_0HP.mat
if [ -f "$rec" ]; then
  "$SPALL" analyze "$rec" --bearing 6205 --fs 12kHz --rpm 1750 --no-plots --quiet --out "$tmp/c1" > /dev/null 2> "$tmp/err"; rc=$?
  if [ $rc -eq 0 ] && [ "$(grep -c warning "$tmp/err")" -eq 1 ] && grep -q 'warning: --rpm 1750 differs from the speed stored in .*(1797 rpm) by -2.62 %; using --rpm' "$tmp/err"; then
    ok "--rpm 1750 against X105RPM = 1797 warns, one line naming both"; else bad "--rpm vs file: exit $rc: $(cat "$tmp/err")"; fi
  "$SPALL" analyze "$rec" --bearing 6205 --fs 12kHz --rpm 1790 --no-plots --quiet --out "$tmp/c2" > /dev/null 2> "$tmp/err"
  if ! grep -q warning "$tmp/err"; then ok "--rpm 1790 within 1 % of 1797: no warning"; else bad "--rpm 1790 warned: $(cat "$tmp/err")"; fi
  "$SPALL" analyze "$rec" --bearing 6205 --fs 12kHz --no-plots --out "$tmp/c3" > /dev/null 2> "$tmp/err"
  est=$(num shaft_speed_estimate_rpm "$tmp/c3/summary.json")
  echo "CWRU 105: shaft speed estimate $est rpm; the file and the data README give 1797 rpm"
  if python3 -c "import sys; sys.exit(0 if abs(float('$est')-1797)<=0.005*1797 else 1)"; then
    ok "CWRU 105 estimate $est rpm within 0.5 % of the stored 1797 rpm"; else bad "CWRU 105 estimate $est"; fi
  "$SPALL" analyze "$rec" --bearing 6205 --fs 12kHz --rpm estimate --no-plots --quiet --out "$tmp/c4" > /dev/null 2> "$tmp/err"
  used=$(num rpm "$tmp/c4/summary.json")
  if [ "$used" = "$est" ] && grep -q '"rpm_source":[[:space:]]*"estimate"' "$tmp/c4/summary.json"; then
    ok "--rpm estimate: the fault frequencies use $used rpm"; else bad "--rpm estimate used $used (estimate $est)"; fi
else
  echo "SKIP CWRU checks: no measured data at $DATA"
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
