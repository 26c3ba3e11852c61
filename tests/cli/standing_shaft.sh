#!/usr/bin/env bash
# operating.speed = 0 (a standing shaft): every section period is infinite, so the run is
# given in seconds (solver.duration, solver.step); it runs, with no Poincare section and no
# period-based outputs. The case kept in periods is refused with a message that says how.
# Physics check: the standing rotor2dof settles on its bearing under the radial load (+x):
# its mean x is positive.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
grep -v '^steps_per_period\|^periods\|^transient_periods' "$SRC/examples/seed000_healthy.ini" > "$tmp/standing.ini"
"$SPALL" simulate "$tmp/standing.ini" --no-plots --quiet --set operating.speed=0 --set solver.duration=0.1s \
  --set solver.step=1e-5s --out "$tmp/z" >/dev/null
check "speed 0 in seconds: exit code" 0 $?
s="$tmp/z/summary.json"
check "speed 0: motion" unresolved "$(field "$s" "d['motion']['type']")"
check "speed 0: the reason names the infinite section period" True \
  "$(field "$s" "'section period is infinite' in d['motion']['reason']")"
check "speed 0: no Poincare section" 0 "$(field "$s" "len(d['poincare'])")"
check "speed 0: the rotor settles in the load direction (mean x > 0)" True "$(field "$s" "d['statistics']['x']['mean'] > 0")"
check "speed 0: 10000 samples of 1e-5 s over 0.1 s" True "$(field "$s" "d['run']['samples'] >= 10000")"
# the same case kept in periods: refused (exit 2), the message says to remove the per-period keys
"$SPALL" simulate "$SRC/examples/seed000_healthy.ini" --no-plots --quiet --set operating.speed=0 \
  --out "$tmp/p" 2>"$tmp/err" >/dev/null
check "speed 0 in periods: exit code" 2 $?
check "speed 0 in periods: message says how" yes \
  "$(grep -q 'removed from the case file' "$tmp/err" && echo yes || echo no)"
check "speed 0 in periods: nothing written" no "$([ -e "$tmp/p/summary.json" ] && echo yes || echo no)"
cat "$tmp/err"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
