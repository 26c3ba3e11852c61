#!/usr/bin/env bash
# Computed order tracking of a simulated run-up: the housing model (examples/housing_outer.ini,
# outer-race defect) at 3000 rpm mean with housing.speed_fluctuation A = 0.4 at 0.125 Hz runs
# from 3067 to 4200 rpm over the 2 s kept; its `tach` output pulses once per revolution.
# `spall analyze DIR --tach tach --ppr 1` finds the outer-race fault at the BPFO order
# (3.5848, Harris & Kotzalas kinematics of the 6205) within 0.5 %, while the time-domain
# envelope spectrum at the mean speed smears the line (both printed); the pulse count and the
# lowest / highest speed follow from the closed-form shaft angle theta(t) = f0 (t + A/W (1 -
# cos W t)); a --speed-profile (time, rpm) from the model's f_shaft output gives the same
# order; bad --tach / --ppr / --speed-profile input is refused (exit 2) with no folder written.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
"$SPALL" simulate "$SRC/examples/housing_outer.ini" --set operating.speed=3000rpm \
  --set housing.speed_fluctuation=0.4 --set housing.speed_fluctuation_frequency=0.125Hz \
  --set solver.duration=2.05s --set solver.sample_rate=50kHz --out "$tmp/sim" --quiet --no-plots \
  || bad "simulate the run-up"
"$SPALL" analyze "$tmp/sim" --channel a_sensor --tach tach --ppr 1 --out "$tmp/a" --quiet --no-plots \
  || bad "analyze --tach tach --ppr 1"
python3 - "$tmp/a/summary.json" <<'PY' && ok "order tracking of the run-up (lines above)" || bad "order tracking of the run-up (lines above)"
import json, math, sys
d = json.load(open(sys.argv[1])); an = d['analysis']; ot = an['order_tracking']
f0, A, W, t0, t1 = 50.0, 0.4, 2 * math.pi * 0.125, 0.05, 2.05
theta = lambda t: f0 * (t + A / W * (1 - math.cos(W * t)))
def t_of(k):  # theta(t) = k by bisection (theta increases)
    lo, hi = t0, t1
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if theta(m) < k else (lo, m)
    return 0.5 * (lo + hi)
k0, k1 = math.ceil(theta(t0)), math.floor(theta(t1))
fails = 0
def chk(what, exp, got, rtol):
    global fails
    good = abs(got - exp) <= rtol * abs(exp)
    fails += not good
    print(("PASS" if good else "FAIL"), f"{what}: expected {exp:.6g}, got {got:.6g} (rel err {abs(got-exp)/abs(exp):.2e}, tol {rtol})")
chk("tach pulses: whole revolutions of theta(t) in 0.05 .. 2.05 s", k1 - k0 + 1, ot['pulses'], 0)
chk("lowest speed (first pulse interval, closed form), rpm", 60 / (t_of(k0 + 1) - t_of(k0)), ot['speed_min_rpm'], 5e-3)
chk("highest speed (last pulse interval, closed form), rpm", 60 / (t_of(k1) - t_of(k1 - 1)), ot['speed_max_rpm'], 5e-3)
S = ot['samples_per_rev']
chk("anti-alias cut-off = 0.8 S f_min / 2, Hz", 0.4 * S * ot['speed_min_rpm'] / 60, ot['antialias']['cutoff_hz'], 1e-9)
bpfo = 3.5848  # 6205: Z/2 (1 - d/D) = 4.5 (1 - 7.94/39.04) (Harris & Kotzalas 2006)
chk("fault order BPFO of the 6205", bpfo, ot['fault_orders']['bpfo'], 1e-4)
dg = ot['diagnosis']
h = [x for x in dg['ranked'] if x['line'] == 'bpfo'][0]
got = h['harmonics'][0]['peak_order']
print(f"order domain: verdict '{dg['verdict']}', BPFO line at order {got:.5f} (kinematic {h['kinematic_order']:.5f}), SNR {h['harmonics'][0]['snr_db']:.1f} dB")
chk("order domain: the BPFO line's order (0.5 %)", ot['fault_orders']['bpfo'], got, 5e-3)
fails += dg['verdict'] != 'outer race fault'
print(("PASS" if dg['verdict'] == 'outer race fault' else "FAIL"), f"order-domain verdict: expected 'outer race fault', got '{dg['verdict']}'")
ht = [x for x in an['diagnosis']['ranked'] if x['line'] == 'bpfo'][0]
print(f"time domain (no order tracking, mean {d['input']['rpm']:.1f} rpm): verdict '{an['diagnosis']['verdict']}', "
      f"BPFO line at {ht['harmonics'][0]['peak_hz']:.2f} Hz (kinematic {ht['kinematic_hz']:.2f} Hz, "
      f"{100 * (ht['harmonics'][0]['peak_hz'] / ht['kinematic_hz'] - 1):+.2f} %), SNR {ht['harmonics'][0]['snr_db']:.1f} dB")
gain = h['harmonics'][0]['snr_db'] - ht['harmonics'][0]['snr_db']
good = gain > 6
fails += not good
print(("PASS" if good else "FAIL"), f"the smeared time-domain line: the order-domain BPFO line stands > 6 dB higher, got {gain:.1f} dB")
sys.exit(1 if fails else 0)
PY
# the same from a speed profile: every 50th row of the model's f_shaft output
python3 - "$tmp/sim/timeseries.csv" "$tmp/profile.csv" <<'PY'
import csv, sys
r = csv.reader(open(sys.argv[1])); head = next(r); it, ifs = head.index('t [s]'), head.index('f_shaft [Hz]')
with open(sys.argv[2], 'w') as f:
    f.write("time_s,rpm\n")
    for i, row in enumerate(r):
        if i % 50 == 0: f.write(f"{row[it]},{60 * float(row[ifs])!r}\n")
PY
"$SPALL" analyze "$tmp/sim" --channel a_sensor --speed-profile "$tmp/profile.csv" --out "$tmp/p" --quiet --no-plots \
  || bad "analyze --speed-profile"
got=$(field "$tmp/p/summary.json" "[x for x in d['analysis']['order_tracking']['diagnosis']['ranked'] if x['line']=='bpfo'][0]['harmonics'][0]['peak_order']")
if python3 -c "import sys; sys.exit(0 if abs(float('$got')/3.584784836-1) <= 5e-3 else 1)" 2>/dev/null; then
  ok "--speed-profile: BPFO line at order 3.5848 within 0.5 %, got $got"; else bad "--speed-profile: BPFO order 3.5848, got '$got'"; fi
check "--speed-profile: order-domain verdict" "outer race fault" \
  "$(field "$tmp/p/summary.json" "d['analysis']['order_tracking']['diagnosis']['verdict']")"
check "order_envelope_spectrum.csv header" "order,ses [(m/s^2)^2]" "$(head -1 "$tmp/a/order_envelope_spectrum.csv")"

if python3 -c "import jsonschema" 2>/dev/null; then
  python3 - "$SRC/docs/schema/analyze.schema.json" "$tmp/a/summary.json" <<'PY' && ok "summary.json with order_tracking validates against docs/schema/analyze.schema.json, and not without its antialias" || bad "schema of analysis.order_tracking"
import json, sys, jsonschema
s, d = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
jsonschema.validate(d, s)
d['analysis']['order_tracking'].pop('antialias')
try:
    jsonschema.validate(d, s); sys.exit(1)
except jsonschema.ValidationError:
    pass
PY
fi

# bad input: exit 2, the flag named, nothing written
refuse() { # what needle args...
  local what=$1 needle=$2; shift 2
  "$SPALL" analyze "$@" --out "$tmp/bad" --quiet --no-plots 2> "$tmp/err"; local rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$needle" "$tmp/err" && [ ! -e "$tmp/bad" ]; then ok "$what: exit 2, names $needle: $(head -1 "$tmp/err")"
  else bad "$what: expected exit 2 naming $needle and no folder, got exit $rc: $(head -1 "$tmp/err")"; fi
}
refuse "--tach without --ppr" "--ppr" "$tmp/sim" --channel a_sensor --tach tach
refuse "--ppr 0" "--ppr" "$tmp/sim" --channel a_sensor --tach tach --ppr 0
refuse "--ppr 1.5" "--ppr" "$tmp/sim" --channel a_sensor --tach tach --ppr 1.5
refuse "--ppr without --tach" "--tach" "$tmp/sim" --channel a_sensor --ppr 1
refuse "--tach with --speed-profile" "--speed-profile" "$tmp/sim" --channel a_sensor --tach tach --ppr 1 --speed-profile "$tmp/profile.csv"
refuse "--tach naming no channel" "--tach" "$tmp/sim" --channel a_sensor --tach nosuch --ppr 1
python3 -c "
import math
print('t,x,tach')
for i in range(8192): print(f'{i/10000},{math.sin(i*0.7)},{1 if 4000 <= i < 4100 else 0}')" > "$tmp/onepulse.csv"
refuse "a tach channel with 1 pulse" "pulse" "$tmp/onepulse.csv" --channel x --tach tach --ppr 1 --rpm 600 --bearing 6205
python3 -c "
print('t,x,tach')
for i in range(8192): print(f'{i/10000},{(i % 7) / 7},0.5')" > "$tmp/flat.csv"
refuse "a constant tach channel" "constant" "$tmp/flat.csv" --channel x --tach tach --ppr 1 --rpm 600 --bearing 6205
printf 'time_s,rpm\n0,3000\n0.5,abc\n' > "$tmp/badprof.csv"
refuse "--speed-profile with a malformed row" "badprof.csv:3" "$tmp/sim" --channel a_sensor --speed-profile "$tmp/badprof.csv"
printf 'time_s,rpm\n0,3000\n1,-5\n' > "$tmp/negprof.csv"
refuse "--speed-profile with a negative speed" "negprof.csv:3" "$tmp/sim" --channel a_sensor --speed-profile "$tmp/negprof.csv"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
