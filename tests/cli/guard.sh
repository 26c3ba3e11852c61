#!/usr/bin/env bash
# The guard of long runs (solver.min_step, solver.max_steps_per_period, solver.max_wall):
# a run whose adaptive controller cannot meet its tolerance ends with exit 1 and a message
# naming the cause, leaving no result folder; SIGTERM stops it inside one long chunk (a
# partial result, exit 1); summary.json records the guard.
# The failing case: seed 001's roller bearing with its traction a million times too stiff
# (crb.traction_scale=1e6): DOPRI5's steps fall to about 1e-11 s, 5e8 steps a period.
#   bash tests/cli/guard.sh SPALL_EXE SOURCE_DIR
set -u
EXE=${1:?usage: guard.sh SPALL_EXE SOURCE_DIR}
SRC=${2:?usage: guard.sh SPALL_EXE SOURCE_DIR}
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-guard.XXXXXX")
trap 'rm -rf "$W"' EXIT
pass=0; fail=0
report() { # report NAME OK EXPECTED GOT
  if [ "$2" = 1 ]; then echo "PASS $1: expected $3, got $4"; pass=$((pass+1))
  else echo "FAIL $1: expected $3, got $4"; fail=$((fail+1)); fi
}
CASE="$SRC/examples/seed001_healthy.ini"
STIFF=(--set crb.traction_scale=1e6 --no-plots --quiet)

# 1. the step budget: 1000 steps a period, 10 periods of start-up: spent after 1e4 steps
t0=$(date +%s)
"$EXE" simulate "$CASE" "${STIFF[@]}" --set solver.max_steps_per_period=1000 --out "$W/a" 2>"$W/a.err"
rc=$?
dt=$(( $(date +%s) - t0 ))
report "step budget: exit code" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
msg=$(cat "$W/a.err")
report "step budget: message" "$(grep -q 'step budget of 10000 steps spent' "$W/a.err" && grep -q 'solver.max_steps_per_period' "$W/a.err" && echo 1)" \
  "'step budget of 10000 steps spent ... solver.max_steps_per_period'" "'$msg'"
report "step budget: no result folder left" "$([ ! -e "$W/a" ] && echo 1)" "no $W/a" "$(ls -A "$W/a" 2>/dev/null | tr '\n' ' ')"
report "step budget: ends in seconds" "$([ $dt -le 30 ] && echo 1)" "<= 30 s" "$dt s"

# 2. the minimum step: 1e-8 periods (5e-11 s) is above the ~1e-11 s steps of this case
"$EXE" simulate "$CASE" "${STIFF[@]}" --set solver.min_step=1e-8 --out "$W/b" 2>"$W/b.err"
rc=$?
report "min step: exit code" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
report "min step: message names h_min" "$(grep -q 'h_min' "$W/b.err" && echo 1)" "'... h_min ...'" "'$(cat "$W/b.err")'"

# 3. the wall budget
"$EXE" simulate "$CASE" "${STIFF[@]}" --set solver.max_wall=0.5s --out "$W/c" 2>"$W/c.err"
rc=$?
report "wall budget: exit code" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
report "wall budget: message" "$(grep -q 'wall-time budget of 0.5 s spent' "$W/c.err" && echo 1)" "'wall-time budget of 0.5 s spent'" "'$(cat "$W/c.err")'"

# 4. SIGTERM inside one chunk (budget lifted): exits within 5 s, partial result
"$EXE" simulate "$CASE" "${STIFF[@]}" --set solver.max_steps_per_period=1e12 --out "$W/d" 2>"$W/d.err" &
pid=$!
for _ in $(seq 1 100); do [ -d "$W/d" ] && break; sleep 0.05; done
sleep 1
kill -s TERM "$pid"
t0=$(date +%s)
for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then
  report "SIGTERM in a long chunk: stops" 0 "exit within 5 s" "still running (killed)"
  kill -s KILL "$pid"
fi
wait "$pid"
rc=$?
report "SIGTERM in a long chunk: exit code" "$([ $rc -eq 1 ] && echo 1)" "1 (partial run)" "$rc"
got=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['partial'], s['run']['t_final_s'] < 0.005)" "$W/d/summary.json" 2>&1)
report "SIGTERM in a long chunk: summary.json partial, inside the first period" "$([ "$got" = "True True" ] && echo 1)" "'True True'" "'$got'"

# 5. summary.json records the guard: step_budget_per_s x min_step_s = 1e5 x 1e-12 (the
#    defaults, both per period), step_budget = 1e5 x 10
"$EXE" simulate "$CASE" --set solver.duration=0.021s --no-plots --quiet --out "$W/e" 2>"$W/e.err"
rc=$?
report "guarded run: exit code" "$([ $rc -eq 0 ] && echo 1)" "0" "$rc"
got=$(python3 -c "
import json,sys
r=json.load(open(sys.argv[1]))['run']
print('%.6g %d %g' % (r['step_budget_per_s']*r['min_step_s'], r['step_budget'], r['max_wall_s']))" "$W/e/summary.json" 2>&1)
report "summary.json guard" "$([ "$got" = "1e-07 1000000 0" ] && echo 1)" "'1e-07 1000000 0'" "'$got'"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
