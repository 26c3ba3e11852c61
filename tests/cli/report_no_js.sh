#!/usr/bin/env bash
# --no-js on every command that writes report.html (simulate, analyze, sweep, merge, plot):
# the page has no <script> element at all (no uPlot, no viewer, no embedded plot data, no
# image check), keeps every static figure, and the same run without --no-js does have
# scripts (so the check can fail). The option is in each command's --help, the man page
# and the bash completion (all from the one option table, src/cli/commands.c).
set -u
SPALL=$1
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { if [ "$2" = "1" ]; then echo "PASS $1"; pass=$((pass+1)); else echo "FAIL $1 ${3:-}"; fail=$((fail+1)); fi; }
nscript() { if [ -f "$1" ]; then grep -ci '<script' "$1"; else echo missing; fi; }
nimg() { if [ -f "$1" ]; then grep -c '<img ' "$1"; else echo missing; fi; }
short="--set solver.periods=60 --set solver.transient_periods=30"
check_pair() { # name, folder with --no-js, folder without
  local a b ia ib
  a=$(nscript "$2/report.html"); b=$(nscript "$3/report.html")
  ia=$(nimg "$2/report.html"); ib=$(nimg "$3/report.html")
  ok "$1 --no-js: <script> elements expected 0, got $a" $([ "$a" = "0" ] && echo 1 || echo 0)
  ok "$1 without --no-js: <script> elements expected > 0, got $b" $([ "$b" != "missing" ] && [ "$b" -gt 0 ] && echo 1 || echo 0)
  ok "$1 --no-js: static figures expected $ib (as without --no-js), got $ia" $([ "$ia" = "$ib" ] && [ "$ia" != "missing" ] && [ "$ia" -gt 0 ] && echo 1 || echo 0)
  ok "$1 --no-js: no embedded plot data or uPlot (expected 0 matches, got $(grep -c -e 'application/json' -e 'uPlot' "$2/report.html"))" \
    $(! grep -q -e 'application/json' -e 'uPlot' "$2/report.html" && echo 1 || echo 0)
}
"$SPALL" simulate $short --out "$tmp/s1" --no-js --quiet; r1=$?
"$SPALL" simulate $short --out "$tmp/s0" --quiet; r0=$?
ok "simulate with and without --no-js: exit expected 0 0, got $r1 $r0" $([ $r1 -eq 0 ] && [ $r0 -eq 0 ] && echo 1 || echo 0)
check_pair "simulate" "$tmp/s1" "$tmp/s0"
"$SPALL" simulate $short --out "$tmp/s2" --no-js=1 --quiet > "$tmp/err" 2>&1; rc=$?
ok "simulate --no-js=1 (a switch given a value): exit expected 2, got $rc" $([ $rc -eq 2 ] && echo 1 || echo 0) "$(cat "$tmp/err")"
"$SPALL" analyze "$tmp/s0" --channel ax --out "$tmp/a1" --no-js --quiet; r1=$?
"$SPALL" analyze "$tmp/s0" --channel ax --out "$tmp/a0" --quiet; r0=$?
ok "analyze with and without --no-js: exit expected 0 0, got $r1 $r0" $([ $r1 -eq 0 ] && [ $r0 -eq 0 ] && echo 1 || echo 0)
check_pair "analyze" "$tmp/a1" "$tmp/a0"
sw="--param operating.speed=8000rpm:8200rpm:100rpm --set solver.periods=40 --set solver.transient_periods=20"
"$SPALL" sweep $sw --out "$tmp/w1" --no-js --quiet; r1=$?
"$SPALL" sweep $sw --out "$tmp/w0" --quiet; r0=$?
ok "sweep with and without --no-js: exit expected 0 0, got $r1 $r0" $([ $r1 -eq 0 ] && [ $r0 -eq 0 ] && echo 1 || echo 0)
check_pair "sweep" "$tmp/w1" "$tmp/w0"
ok "sweep --no-js leaves the tables as without it (sweep.csv identical)" $(cmp -s "$tmp/w1/sweep.csv" "$tmp/w0/sweep.csv" && echo 1 || echo 0)
"$SPALL" sweep $sw --shard 0/2 --out "$tmp/h0" --no-plots --quiet
"$SPALL" sweep $sw --shard 1/2 --out "$tmp/h1" --no-plots --quiet
"$SPALL" merge "$tmp/h0" "$tmp/h1" --out "$tmp/m1" --no-js --quiet; rc=$?
n=$(nscript "$tmp/m1/report.html")
ok "merge --no-js (exit $rc): <script> elements expected 0, got $n" $([ $rc -eq 0 ] && [ "$n" = "0" ] && echo 1 || echo 0)
"$SPALL" plot "$tmp/s0" --no-js > /dev/null; rc=$?
n=$(nscript "$tmp/s0/report.html")
ok "plot --no-js (exit $rc): <script> elements expected 0, got $n" $([ $rc -eq 0 ] && [ "$n" = "0" ] && echo 1 || echo 0)
"$SPALL" --man > "$tmp/man" 2>&1
"$SPALL" --bash-completion > "$tmp/comp" 2>&1
for c in simulate analyze sweep merge plot; do
  h=$("$SPALL" "$c" --help 2>&1 | grep -c -- '--no-js')
  ok "spall $c --help lists --no-js (expected >= 1 line, got $h)" $([ "$h" -ge 1 ] && echo 1 || echo 0)
  l=$(grep -E "^ +$c\) opts=" "$tmp/comp")
  ok "bash completion of $c offers --no-js (got: ${l:0:60}...)" $(echo "$l" | grep -q -- ' --no-js ' && echo 1 || echo 0)
  m=$(awk -v c="$c" '/^\.SS /{on=($2==c)} on' "$tmp/man" | grep -c -- '\\-\\-no\\-js')
  ok "man page section $c mentions --no-js (expected >= 1, got $m)" $([ "$m" -ge 1 ] && echo 1 || echo 0)
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
