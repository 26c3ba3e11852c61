#!/usr/bin/env bash
# spall size --match housing on a record the housing model itself made (a 1.5 mm outer-race
# spall, examples/housing_outer.ini: 6205 at 1797 rpm, 500 N, 1 % slip with the same seed,
# 20 m/s^2 sensor noise; 0.4 s): the fit must come back to the true width within 0.1 mm
# (the grid step is 0.05 x the estimate, about 0.07 mm; Brent refines inside it), not at the
# grid's edge; a healthy record (no race fault to simulate) is an error (exit 2) that names
# --match; --match with --geometry (no catalogue bearing to simulate) exits 2.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
"$SPALL" simulate "$SRC/examples/housing_outer.ini" --set defect.width=1.5mm --set solver.duration=0.45s \
  --no-plots --quiet --set output.timeseries=false --out "$tmp/outer"
check "simulate exit code" 0 $?
"$SPALL" size "$tmp/outer/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem \
  --race outer --match housing --out "$tmp/m" --quiet
check "size --match exit code" 0 $?
s="$tmp/m/summary.json"
echo "  estimate $(field "$s" "d['size']['width_mm']") mm; fitted $(field "$s" "d['match']['width_mm']") mm, misfit $(field "$s" "d['match']['misfit']"), $(field "$s" "d['match']['simulations']") simulations"
check "fitted width within 0.1 mm of 1.5 mm" yes "$(field "$s" "'yes' if abs(d['match']['width_mm'] - 1.5) <= 0.1 else 'no'")"
check "fit not at the grid's edge" False "$(field "$s" "d['match']['at_grid_edge']")"
check "match_event.csv written" yes "$([ -s "$tmp/m/match_event.csv" ] && echo yes || echo no)"
check "match figure written" yes "$([ -s "$tmp/m/match_event.png" ] && echo yes || echo no)"
check "report.html: the matched simulation, its residual and the overlay" yes \
  "$(grep -q 'Matched simulation' "$tmp/m/report.html" && grep -q 'misfit' "$tmp/m/report.html" && grep -q 'match_event' "$tmp/m/report.html" && echo yes || echo no)"
"$SPALL" simulate "$SRC/examples/housing_healthy.ini" --set solver.duration=0.45s --no-plots --quiet \
  --set output.timeseries=false --out "$tmp/healthy"
"$SPALL" size "$tmp/healthy/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem \
  --match housing --out "$tmp/h" 2>"$tmp/err"
check "healthy --match exit code" 2 $?
check "healthy --match names --match" yes "$(grep -q -- "--match housing" "$tmp/err" && echo yes || echo no)"
check "healthy --match writes nothing" no "$([ -e "$tmp/h" ] && echo yes || echo no)"
"$SPALL" size "$tmp/outer/sensor.csv" --channel a_sensor --rpm 1797 --geometry z=9,d=7.94mm,D=39.04mm \
  --match housing --out "$tmp/g" 2>/dev/null
check "--match with --geometry exit code" 2 $?
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
