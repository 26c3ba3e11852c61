#!/usr/bin/env bash
# Any bearing on the command line: `spall freq` with --geometry gives the catalogue entry's
# frequencies (the CWRU 6205 geometry, Bearing Data Center), --orders give orders x shaft
# rate, a user catalogue (--catalogue) names a plant's bearing and a malformed one is refused
# with file:line; --geometry with --bearing or --orders is a usage error (exit 2).
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
num() { sed -n "s/^[[:space:]]*\"$1\":[[:space:]]*\([-0-9.eE+]*\).*/\1/p" "$2" | head -1; }

"$SPALL" freq --bearing 6205 --rpm 1797 --json > "$tmp/cat.json" || bad "freq --bearing 6205"
"$SPALL" freq --geometry z=9,d=7.94mm,D=39.04mm,angle=0deg --rpm 1797 --json > "$tmp/geo.json" || bad "freq --geometry"
for k in ftf_hz bpfo_hz bpfi_hz bsf_hz bsf2_hz; do
  a=$(num $k "$tmp/cat.json"); b=$(num $k "$tmp/geo.json")
  if python3 -c "import sys; a,b=float('$a'),float('$b'); sys.exit(0 if abs(a-b)<=1e-12*abs(a) else 1)"; then
    ok "--geometry $k = catalogue 6205: expected $a, got $b"; else bad "--geometry $k: expected $a, got $b"; fi
done
"$SPALL" freq --orders bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983 --rpm 1797 --json > "$tmp/ord.json" || bad "freq --orders"
for kv in bpfo_hz:3.5848 bpfi_hz:5.4152 bsf_hz:2.357 bsf2_hz:4.714 ftf_hz:0.3983; do
  k=${kv%%:*}; o=${kv#*:}; got=$(num $k "$tmp/ord.json")
  if python3 -c "import sys; e=$o*1797/60; g=float('$got'); sys.exit(0 if abs(e-g)<=1e-12*e else 1)"; then
    ok "--orders $k = $o x 29.95 Hz: got $got"; else bad "--orders $k: expected $o x 29.95, got $got"; fi
done
cat > "$tmp/plant.ini" <<'INI'
# the plant's bearings
[pump-7 DE]
type = deep-groove
elements = 9
element_diameter = 0.3126 in
pitch_diameter = 1.537 in
source = CWRU Bearing Data Center, 6205-2RS JEM SKF
INI
"$SPALL" freq --catalogue "$tmp/plant.ini" --bearing "pump-7 de" --rpm 1797 --json > "$tmp/user.json" 2> "$tmp/err"
if [ $? -eq 0 ] && grep -q '"bearing":[[:space:]]*"pump-7 DE"' "$tmp/user.json"; then ok "user catalogue entry by name"; else bad "user catalogue entry: $(cat "$tmp/err")"; fi
printf '[broken]\ntype = deep-groove\nelements = 9\nelement_diameter = 7.94 mm\npitch_diameter = 39.04 mm\nclearance = 5 cm\nsource = x\n' > "$tmp/broken.ini"
"$SPALL" freq --catalogue "$tmp/broken.ini" --bearing broken --rpm 1797 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'broken.ini:6 \[broken\] bearing.clearance' "$tmp/err" && grep -q 'valid:' "$tmp/err"; then
  ok "malformed user entry: exit 2 naming file:line and the range"; else bad "malformed user entry: exit $rc: $(cat "$tmp/err")"; fi
"$SPALL" freq --geometry z=9,d=7.94mm,D=39.04mm --bearing 6205 --rpm 1797 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'give one of --bearing' "$tmp/err"; then ok "--geometry with --bearing: usage error"; else bad "--geometry with --bearing: exit $rc: $(cat "$tmp/err")"; fi
"$SPALL" freq --geometry z=9,d=7.94mm,D=39.04mm --orders bpfo=3,bpfi=5,bsf=2,ftf=0.4 --rpm 1797 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'give one of --bearing' "$tmp/err"; then ok "--geometry with --orders: usage error"; else bad "--geometry with --orders: exit $rc: $(cat "$tmp/err")"; fi
"$SPALL" freq --geometry z=9,d=7.94mm,D=39.04mm,angle=100deg --rpm 1797 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'angle=100deg (contact angle)' "$tmp/err" && grep -q 'valid: \[0, 90) deg' "$tmp/err"; then
  ok "bad --geometry angle: key and range named"; else bad "bad --geometry angle: exit $rc: $(cat "$tmp/err")"; fi
# analyze with --orders on the CWRU 105 record (when the shared data are present)
rec=${SPALL_SHARED_DIR:-$2/../shared}/data/cwru/CWRU_105_IR007_0HP.mat
if [ -f "$rec" ]; then
  "$SPALL" analyze "$rec" --orders bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983 --fs 12kHz --no-plots --quiet --out "$tmp/a" > /dev/null 2> "$tmp/err"; rc=$?
  if [ $rc -eq 0 ] && grep -q '"fault":[[:space:]]*"bpfi"' "$tmp/a/summary.json" && grep -q '"bearing_source":[[:space:]]*"--orders' "$tmp/a/summary.json"; then
    ok "analyze CWRU 105 with --orders: inner race"; else bad "analyze --orders: exit $rc: $(cat "$tmp/err")"; fi
else
  echo "SKIP analyze --orders: the CWRU records are not in ../shared/data/cwru"
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
