#!/usr/bin/env bash
# Every healthy bearing in examples/ must be diagnosed "no fault detected": the varying-
# compliance vibration of a healthy bearing sits at BPFO and is periodic, and the diagnosis must
# tell it from impacts (docs/models.md, "Diagnosis"). Exit code 0 and a summary.json for
# each. The rotor rattling in its 0.1 mm clearance (seed004_2300rpm, chaotic) is not listed: it
# impacts at the ball-pass rate, which envelope analysis cannot tell from an outer-race spall
# (docs/models.md, same section).
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
for ex in housing_healthy seed000_healthy seed001_healthy seed002_normal_200kmh \
          seed002_normal_300kmh_none seed002_normal_300kmh_german-high; do
  "$SPALL" simulate "$SRC/examples/$ex.ini" --no-plots --quiet --set output.timeseries=false --out "$tmp/$ex"
  check "$ex exit code" 0 $?
  s="$tmp/$ex/summary.json"
  check "$ex summary.json written" yes "$([ -s "$s" ] && echo yes || echo no)"
  check "$ex verdict" "no fault detected" "$(field "$s" "d['analysis']['diagnosis']['verdict']")"
  echo "  evidence: $(field "$s" "d['analysis']['diagnosis']['evidence']")"
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
