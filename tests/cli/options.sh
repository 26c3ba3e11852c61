#!/usr/bin/env bash
# The option conventions of every subcommand (src/cli/args.c): --opt=value is --opt value,
# values carry units, unknown options, missing values, options given twice, and the rule
# that a bare number in --set needs its unit where the key's unit is not SI.
set -u
SPALL=$1
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$SPALL" case --default >"$tmp/def.ini"
ok() { if [ "$2" = "1" ]; then echo "PASS $1"; pass=$((pass+1)); else echo "FAIL $1 ${3:-}"; fail=$((fail+1)); fi; }
# expect CODE PATTERN -- ARGS...: exit code and a stderr line
expect() {
  local name=$1 code=$2 pat=$3; shift 4
  (cd "$tmp" && "$SPALL" "$@") >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ $rc -eq "$code" ] && grep -q -- "$pat" "$tmp/err"; then ok "$name" 1
  else ok "$name" 0 "(expected exit $code and /$pat/; got $rc: $(head -c 300 "$tmp/err"))"; fi
}
"$SPALL" freq --bearing 6205-2rs-jem --rpm 1797 --json >"$tmp/a.json"
"$SPALL" freq --bearing=6205-2rs-jem --rpm=1797 --json >"$tmp/b.json"
"$SPALL" freq --bearing 6205-2rs-jem --rpm 1797rpm --json >"$tmp/c.json"
"$SPALL" freq --bearing 6205-2rs-jem --rpm '29.95 Hz' --json >"$tmp/d.json"
grep -q '"bpfo_hz":	107.364305840163' "$tmp/a.json"; ok "freq 6205 at 1797 rpm: BPFO 107.3643 Hz (3.58478 x 29.95 Hz)" $([ $? -eq 0 ] && echo 1 || echo 0)
cmp -s "$tmp/a.json" "$tmp/b.json"; ok "--rpm=1797 gives the same bytes as --rpm 1797" $([ $? -eq 0 ] && echo 1 || echo 0)
cmp -s "$tmp/a.json" "$tmp/c.json"; ok "--rpm 1797rpm gives the same bytes as --rpm 1797" $([ $? -eq 0 ] && echo 1 || echo 0)
cmp -s "$tmp/a.json" "$tmp/d.json"; ok "--rpm '29.95 Hz' (rev/s) gives the same bytes as --rpm 1797" $([ $? -eq 0 ] && echo 1 || echo 0)
"$SPALL" freq --bearing 6002 --train-speed 36km/h --wheel-radius 460mm --json >"$tmp/e.json"
"$SPALL" freq --bearing 6002 --train-speed 10m/s --wheel-radius 0.46 --json >"$tmp/f.json"
cmp -s "$tmp/e.json" "$tmp/f.json"; ok "--train-speed 10m/s = 36km/h, --wheel-radius 460mm = 0.46 (m)" $([ $? -eq 0 ] && echo 1 || echo 0) "$(diff "$tmp/e.json" "$tmp/f.json" | head -4)"
# --fs with a unit, on a record of 8192 samples (a 1 kHz tone at 12 kHz)
python3 -c "
import math
print('x')
for i in range(8192): print(repr(math.sin(2*math.pi*1000*i/12000)))" >"$tmp/tone.csv"
"$SPALL" analyze "$tmp/tone.csv" --bearing 6205-2rs-jem --rpm 1797 --fs 12000 --no-plots --quiet --out "$tmp/an1"
"$SPALL" analyze "$tmp/tone.csv" --bearing 6205-2rs-jem --rpm 1797 --fs=12kHz --no-plots --quiet --out="$tmp/an2"
cmp -s "$tmp/an1/envelope_spectrum.csv" "$tmp/an2/envelope_spectrum.csv" && grep -q '"sample_rate_hz":	12000' "$tmp/an2/summary.json"
ok "analyze --fs=12kHz --out=DIR: fs 12000 Hz, same envelope spectrum as --fs 12000" $([ $? -eq 0 ] && echo 1 || echo 0)
expect "unknown option says so, with the nearest name" 2 "unknown option '--rmp' (did you mean '--rpm'?)" -- freq --rmp 100
expect "unknown option with =value says unknown option" 2 "unknown option '--speed'" -- freq --speed=100
expect "missing value at the end" 2 "option '--rpm' needs a value" -- freq --rpm
expect "--out --force: --force is not taken as the folder" 2 "option '--out' needs a value (got the option '--force')" -- simulate --out --force
ok "no folder named --force was created" $([ ! -e "$tmp/--force" ] && echo 1 || echo 0)
expect "--out given twice" 2 "option '--out' given twice ('a' and 'b')" -- simulate --out a --out=b
expect "-o and --out are one option" 2 "option '--out' given twice" -- analyze x.csv -o a --out b --bearing 6002
expect "a switch takes no value" 2 "option '--json' takes no value" -- freq --rpm 100 --json=yes
expect "--rpm with a unit of another dimension" 2 "'mm' is not a unit of angular speed" -- freq --rpm 3mm
expect "--set bare speed needs rpm" 2 "operating.speed=9000: give the unit; a bare number would be read in SI (9000 rad/s), not in rpm" -- simulate --set operating.speed=9000 --out r1
ok "refused --set left no folder" $([ ! -e "$tmp/r1" ] && echo 1 || echo 0)
expect "--set bare width needs mm" 2 "defect.width=2: give the unit" -- case --check "$tmp/def.ini" --set defect.width=2
"$SPALL" case --echo "$tmp/def.ini" --set operating.speed=9000rpm --set solver.periods=400 >"$tmp/echo" 2>&1
grep -q "^speed = 942.477796076938 rad/s" "$tmp/echo"; ok "--set operating.speed=9000rpm = 942.4778 rad/s; --set solver.periods=400 (a count) bare" $([ $? -eq 0 ] && echo 1 || echo 0) "$(grep speed "$tmp/echo" | head -2)"
"$SPALL" case --echo "$tmp/def.ini" --set=defect1.angle=0 --set defect1.width=1mm >/dev/null 2>"$tmp/err"
ok "--set= form and a bare 0 angle are accepted" $([ $? -eq 0 ] && echo 1 || echo 0) "$(cat "$tmp/err")"
expect "--param bare speed range needs rpm" 2 "operating.speed=7000:8000:500: give the unit; a bare 7000 would be read in SI (rad/s), not in rpm" -- sweep --param operating.speed=7000:8000:500 --out sw1
expect "--param bare speed list needs rpm" 2 "give the unit; a bare 7000 would be read in SI" -- sweep --param operating.speed=7000,8000 --out sw2
ok "refused sweeps left no folder" $([ ! -e "$tmp/sw1" ] && [ ! -e "$tmp/sw2" ] && echo 1 || echo 0)
echo "options: $pass passed, $fail failed"
[ $fail -eq 0 ]
