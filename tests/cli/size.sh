#!/usr/bin/env bash
# spall size on the housing model: a 2 mm outer-race spall (examples/housing_outer.ini:
# 6205 at 1797 rpm, 1 % slip, 20 m/s^2 sensor noise) is sized within 0.3 mm (15 %; the
# validation's 2 mm records at 10 dB SNR are within 0.05 mm, its wide defects within a few
# tenths: docs/validation.md, "Defect sizing"), with v_rel from pure
# rolling, pi f_s (d_m^2 - D^2) / (2 d_m) = 1.761 m/s (Harris & Kotzalas 2006 ch. 8, the
# surface speed of both races relative to the element); the healthy example is refused
# (exit 0, "fault not clear"); bad input exits 2 and writes nothing.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
"$SPALL" simulate "$SRC/examples/housing_outer.ini" --set defect.width=2mm --no-plots --quiet \
  --set output.timeseries=false --out "$tmp/outer"
check "simulate outer exit code" 0 $?
"$SPALL" size "$tmp/outer/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem \
  --race outer --out "$tmp/so"
check "size outer exit code" 0 $?
s="$tmp/so/summary.json"
check "outer outcome" estimate "$(field "$s" "d['size']['outcome']")"
w=$(field "$s" "d['size']['width_mm']")
echo "  width: expected 2.000 mm +- 0.3 mm, got $w mm (+- $(field "$s" "d['size']['width_se_mm']") mm)"
check "outer width within 0.3 mm of 2 mm" yes "$(field "$s" "'yes' if abs(d['size']['width_mm'] - 2.0) <= 0.3 else 'no'")"
v=$(python3 -c "import math; fs=1797/60; dm=39.04; D=7.94; print('%.3f' % (math.pi*fs*(dm*dm-D*D)/(2*dm)/1e3))")
check "v_rel (m/s, 3 digits)" "$v" "$(field "$s" "'%.3f' % d['size']['v_rel_m_per_s']")"
check "averaged_event.csv written" yes "$([ -s "$tmp/so/averaged_event.csv" ] && echo yes || echo no)"
check "figure written" yes "$([ -s "$tmp/so/averaged_event.png" ] && [ -s "$tmp/so/averaged_event.svg" ] && echo yes || echo no)"
check "report.html names the estimate" yes "$(grep -q "Defect size" "$tmp/so/report.html" && grep -q "$(field "$s" "'%.3f mm' % d['size']['width_mm']")" "$tmp/so/report.html" && echo yes || echo no)"
check "report.html shows the figure" yes "$(grep -q 'averaged_event' "$tmp/so/report.html" && echo yes || echo no)"
check "entry before exit" yes "$(field "$s" "'yes' if d['size']['t_entry_ms'] < d['size']['t_exit_ms'] else 'no'")"

"$SPALL" simulate "$SRC/examples/housing_healthy.ini" --no-plots --quiet --set output.timeseries=false --out "$tmp/healthy"
check "simulate healthy exit code" 0 $?
"$SPALL" size "$tmp/healthy/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem \
  --out "$tmp/sh" --quiet
check "size healthy exit code (a refusal is a result)" 0 $?
s="$tmp/sh/summary.json"
check "healthy outcome" "fault not clear" "$(field "$s" "d['size']['outcome']")"
check "healthy estimated" False "$(field "$s" "d['size']['estimated']")"
check "healthy width" None "$(field "$s" "d['size']['width_mm']")"

"$SPALL" size "$tmp/outer/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem \
  --race sideways --out "$tmp/bad1" 2>"$tmp/err1"
check "bad --race exit code" 2 $?
check "bad --race names the flag and the valid values" yes "$(grep -q -- "--race 'sideways': valid: outer, inner" "$tmp/err1" && echo yes || echo no)"
check "bad --race writes nothing" no "$([ -e "$tmp/bad1" ] && echo yes || echo no)"
"$SPALL" size "$tmp/outer/sensor.csv" --channel a_sensor --rpm 1797 --orders bpfo=3.5848,bpfi=5.4152,bsf=2.3567,ftf=0.39828 \
  --out "$tmp/bad2" 2>"$tmp/err2"
check "--orders (no geometry) exit code" 2 $?
check "--orders writes nothing" no "$([ -e "$tmp/bad2" ] && echo yes || echo no)"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
