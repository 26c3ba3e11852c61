#!/usr/bin/env bash
# Motion labels at the edges of the chaotic bands of the healthy seed 000 sweep
# (examples/sweeps/seed000_fig7a_healthy.ini; Zhao, Yin & Wang 2019, Fig. 7(a)). The truth is
# a long run (5000 periods, the last 50 kept as Poincare points); the short run is the
# paper's protocol (500 periods, points from 450 on). The short-run label must agree with
# the long run's motion type, or be "unresolved": never a wrong label. Speeds, from a
# 50 rpm sweep of that case: 8250 (period-1) / 8300 (chaotic) at the lower edge of the first
# band; 10650 (chaotic-looking at 500 periods, period-10 at 5000) at the upper edge of the
# second band; 11450 (section points within 1 nm in x and y, contracting; period-1 at 5000).
# Also: the simulate and sweep paths give the same label (one classifier).
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
CASE="$SRC/examples/sweeps/seed000_fig7a_healthy.ini"
run() { # speed periods dir
  "$SPALL" simulate "$CASE" --no-plots --quiet --set operating.speed=$1rpm --set solver.periods=$2 \
    --set solver.transient_periods=$(($2 - 50)) --out "$3" >/dev/null
}
for s in 8250 8300 10650 11450; do
  run $s 5000 "$tmp/long_$s"; run $s 500 "$tmp/short_$s"
  lt=$(field "$tmp/long_$s/summary.json" "d['motion']['type']")
  st=$(field "$tmp/short_$s/summary.json" "d['motion']['type']")
  echo "  $s rpm: long $lt ($(field "$tmp/long_$s/summary.json" "d['motion']['reason']"))"
  echo "  $s rpm: short $st, decided by $(field "$tmp/short_$s/summary.json" "d['motion']['decided_by']") ($(field "$tmp/short_$s/summary.json" "d['motion']['reason']"))"
  got=$st; [ "$st" = unresolved ] && got=$lt
  check "$s rpm: 500-period label agrees with the 5000-period one (or is unresolved)" "$lt" "$got"
  if [ "$st" = periodic ] && [ "$lt" = periodic ]; then
    lp=$(field "$tmp/long_$s/summary.json" "d['motion']['period']")
    sp=$(field "$tmp/short_$s/summary.json" "d['motion']['period']")
    check "$s rpm: short-run period $sp is a multiple of the long-run period $lp" 0 $((sp % lp))
  fi
done
# the known chaotic case keeps its label, decided by the Lyapunov estimate over its spread
check "8300 rpm is chaotic" chaotic "$(field "$tmp/long_8300/summary.json" "d['motion']['type']")"
check "8300 rpm: the whole Rosenstein spread is positive" True \
  "$(field "$tmp/long_8300/summary.json" "d['motion']['rosenstein']['min_per_s'] > 0")"
# 11450 rpm (the case of the issue): periodic by contraction, whatever Rosenstein says
check "11450 rpm, 500 periods: decided by" contraction "$(field "$tmp/short_11450/summary.json" "d['motion']['decided_by']")"
s="$tmp/short_11450/summary.json"
check "11450 rpm, 500 periods: the section points lie within 1 nm in x and y" True \
  "$(field "$s" "max(max(p[i] for p in d['poincare']['ballpass']['points']) - min(p[i] for p in d['poincare']['ballpass']['points']) for i in (0, 1)) < 1e-9")"
check "11450 rpm, 500 periods: Rosenstein's central lambda T > 0.05 (alone it would say chaotic)" True \
  "$(field "$s" "d['motion']['rosenstein']['lyapunov_per_s'] * d['poincare']['ballpass']['period_s'] > 0.05")"
# sweep path: same labels
"$SPALL" sweep "$CASE" --param operating.speed=8300,10650,11450rpm --out "$tmp/sw" --no-plots --quiet --threads 1 >/dev/null
check "sweep exit code" 0 $?
i=0
for s in 8300 10650 11450; do
  sm=$(field "$tmp/short_$s/summary.json" "d['motion']['type'] if d['motion']['type'] != 'periodic' else 'period-%d' % d['motion']['period']")
  check "$s rpm: sweep label = simulate label" "$sm" "$(field "$tmp/sw/summary.json" "d['points'][$i]['motion']")"
  i=$((i+1))
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
