#!/usr/bin/env bash
# operating.train_speed with wheel_radius sets the shaft speed of every model that turns with
# a shaft, not only the railway one: the shaft rate is V / (2 pi R). Closed form for
# 200 km/h on R = 0.46 m: 55.556 / 0.46 / (2 pi) = 19.2216 Hz (seed 002 Table 2, ARF).
# Each model's summary.json must give it (frequencies.shaft_hz), and its BPFO must be the
# nominal-speed run's scaled by the ratio of the shaft rates.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
want=$(python3 -c "import math; print('%.4f' % (200/3.6/0.46/(2*math.pi)))")
exact=$(python3 -c "import math; print(repr(200/3.6/0.46/(2*math.pi)))")
for c in seed000_healthy housing_healthy; do
  grep -v '^speed *=' "$SRC/examples/$c.ini" > "$tmp/$c.ini"
  case $c in seed000_healthy) len="--set solver.periods=20 --set solver.transient_periods=10" ;;
             *) len="--set solver.duration=0.2s --set solver.transient=0.05s" ;; esac
  "$SPALL" simulate "$tmp/$c.ini" --no-plots --quiet --set operating.train_speed=200km/h \
    --set operating.wheel_radius=0.46m $len --out "$tmp/$c" >/dev/null 2>"$tmp/err"
  rc=$?
  check "$c with train_speed: exit code" 0 $rc
  [ $rc = 0 ] || cat "$tmp/err"
  check "$c: shaft rate = V / (2 pi R) (Hz)" "$want" "$(field "$tmp/$c/summary.json" "'%.4f' % d['frequencies']['shaft_hz']")"
  # the same case at its own speed: BPFO scales with the shaft rate (kinematics)
  "$SPALL" simulate "$SRC/examples/$c.ini" --no-plots --quiet $len --out "$tmp/$c-nominal" >/dev/null 2>&1
  f=$(field "$tmp/$c-nominal/summary.json" "'%.4f' % (d['frequencies']['bpfo_hz'] * $exact / d['frequencies']['shaft_hz'])")
  [ -n "$f" ] || f="(the nominal run failed)"
  check "$c: BPFO = the nominal run's, scaled by the shaft rate (Hz)" "$f" "$(field "$tmp/$c/summary.json" "'%.4f' % d['frequencies']['bpfo_hz']")"
done
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
