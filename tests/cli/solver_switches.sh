#!/usr/bin/env bash
# The solver switches are case keys, recorded where the result is:
#  - solver.kink_landing = false: no step ends on a contact onset (counters.kinks 0, the
#    default run lands on about 2 a ball-pass period) and the statistics change;
#  - solver.kink_memory = false: more rejected steps (test_rotor2dof: about 3x);
#  - solver.fused = false: no fused step, and timeseries.csv byte-identical to the fused run;
#  - SPALL_KERNEL=scalar (an environment choice of the same bits): summary.json
#    solver.kernel_used = "scalar", timeseries.csv byte-identical to the default kernel's;
#  - summary.json "solver" holds the three switches and kernel_used; a bad value is exit 2
#    naming the key and the valid values;
#  - a sweep records them in manifest.json and summary.json, and --resume under another
#    switch value is refused (exit 2) naming the key; under another kernel it resumes.
# Case: seed 000's rotor (SKF 6002, 12000 rpm, 6 N) with dopri5 at rtol 1e-8.
#   bash tests/cli/solver_switches.sh SPALL_EXE SOURCE_DIR
set -u
EXE=${1:?usage: solver_switches.sh SPALL_EXE SOURCE_DIR}
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-switch.XXXXXX")
trap 'rm -rf "$W"' EXIT
failed=0
report() { # report NAME OK EXPECTED GOT
  if [ "$2" = 1 ]; then printf 'PASS %s: expected %s, got %s\n' "$1" "$3" "$4"
  else printf 'FAIL %s: expected %s, got %s\n' "$1" "$3" "$4"; failed=$((failed + 1)); fi
}
cat >"$W/d5.ini" <<'EOF'
[bearing]
name = 6002
clearance = 20 um
contact_stiffness = 7.055e9
[rotor]
mass = 0.6 kg
damping = 200
[operating]
speed = 12000 rpm
radial_load = 6 N
[solver]
integrator = dopri5
rtol = 1e-8
periods = 40
transient_periods = 20
EOF
get() { # get DIR EXPR: a value of summary.json (python expression on s)
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1]+'/summary.json')); print($2)" "$1"
}
sim() { # sim NAME ARGS...
  local n=$1; shift
  "$EXE" simulate "$W/d5.ini" "$@" --no-plots --quiet --out "$W/$n" 2>"$W/err"
  report "simulate $n" "$([ $? -eq 0 ] && echo 1)" "exit 0" "$(head -c 200 "$W/err")"
}
sim def
sim nokink --set solver.kink_landing=false
sim nomem --set solver.kink_memory=false
sim generic --set solver.fused=false
SPALL_KERNEL=scalar sim scalar

got=$(get "$W/def" "s['solver']['kink_landing'], s['solver']['kink_memory'], s['solver']['fused'], s['solver']['kernel_used'] in ('scalar', 'sse2', 'avx')")
report "summary.json solver: the defaults and the kernel used" \
  "$([ "$got" = "True True True True" ] && echo 1)" "True True True True" "$got"
k_def=$(get "$W/def" "s['counters']['kinks']")
k_off=$(get "$W/nokink" "s['counters']['kinks']")
flag=$(get "$W/nokink" "s['solver']['kink_landing']")
report "solver.kink_landing=false: no step on an onset (default: 2 a period over 40 periods, +-50 %)" \
  "$([ "$k_off" = 0 ] && [ "$flag" = False ] && [ "$k_def" -ge 40 ] && [ "$k_def" -le 120 ] && echo 1)" \
  "0 (default 40..120), recorded false" "$k_off (default $k_def), recorded $flag"
r_def=$(get "$W/def" "repr(s['statistics']['x']['rms'])")
r_off=$(get "$W/nokink" "repr(s['statistics']['x']['rms'])")
report "solver.kink_landing=false changes the result bits (RMS of x)" \
  "$([ "$r_def" != "$r_off" ] && echo 1)" "not $r_def" "$r_off"
j_def=$(get "$W/def" "s['counters']['rejected_steps']")
j_off=$(get "$W/nomem" "s['counters']['rejected_steps']")
flag=$(get "$W/nomem" "s['solver']['kink_memory']")
report "solver.kink_memory=false: more rejected steps, recorded false" \
  "$([ "$j_off" -gt "$j_def" ] && [ "$flag" = False ] && echo 1)" "> $j_def, False" "$j_off, $flag"
f_def=$(get "$W/def" "s['counters']['fused_steps']")
f_off=$(get "$W/generic" "s['counters']['fused_steps']")
flag=$(get "$W/generic" "s['solver']['fused']")
report "solver.fused=false: no fused step (default run: some), recorded false" \
  "$([ "$f_off" = 0 ] && [ "$f_def" -gt 0 ] && [ "$flag" = False ] && echo 1)" "0 (default > 0), False" \
  "$f_off (default $f_def), $flag"
same() { cmp -s "$1" "$2" && echo identical || echo differs; }
got=$(same "$W/def/timeseries.csv" "$W/generic/timeseries.csv")
report "solver.fused=false: timeseries.csv byte-identical to the fused run" \
  "$([ "$got" = identical ] && echo 1)" "identical" "$got"
kn=$(get "$W/scalar" "s['solver']['kernel_used']")
report "SPALL_KERNEL=scalar: recorded as solver.kernel_used" "$([ "$kn" = scalar ] && echo 1)" "scalar" "$kn"
got=$(same "$W/def/timeseries.csv" "$W/scalar/timeseries.csv")
report "SPALL_KERNEL=scalar: timeseries.csv byte-identical to the default kernel's" \
  "$([ "$got" = identical ] && echo 1)" "identical" "$got"

"$EXE" simulate "$W/d5.ini" --set solver.kink_landing=maybe --no-plots --quiet --out "$W/bad" 2>"$W/err"
rc=$?
msg=$(head -c 300 "$W/err")
report "solver.kink_landing=maybe: exit 2 naming the key and true/false, nothing written" \
  "$([ $rc -eq 2 ] && [ ! -e "$W/bad" ] && case "$msg" in *solver.kink_landing*true*false*) echo 1 ;; esac)" \
  "exit 2, solver.kink_landing ... true or false" "$rc: $msg"

# sweeps: recorded in the manifest and the summary; --resume under another switch refused
SW=(--param operating.speed=8000,9000rpm --set solver.periods=30 --set solver.transient_periods=10
    --no-plots --quiet --threads 1)
"$EXE" sweep "${SW[@]}" --set solver.kink_memory=false --out "$W/sw" 2>"$W/err"
report "sweep with solver.kink_memory=false" "$([ $? -eq 0 ] && echo 1)" "exit 0" "$(head -c 200 "$W/err")"
got=$(/usr/bin/python3 -c "
import json, sys
m = json.load(open(sys.argv[1] + '/manifest.json'))['solver']
s = json.load(open(sys.argv[1] + '/summary.json'))['solver']
print(m['kink_landing'], m['kink_memory'], m['fused'], s['kink_memory'], s['kernel_used'] in ('scalar', 'sse2', 'avx'))" "$W/sw")
report "sweep: manifest.json and summary.json record the switches and the kernel" \
  "$([ "$got" = "True False True False True" ] && echo 1)" "True False True False True" "$got"
"$EXE" sweep "${SW[@]}" --resume --out "$W/sw" 2>"$W/err"
rc=$?
msg=$(head -c 400 "$W/err")
report "sweep --resume without solver.kink_memory=false: exit 2 naming solver.kink_memory" \
  "$([ $rc -eq 2 ] && case "$msg" in *solver.kink_memory*) echo 1 ;; esac)" \
  "exit 2, solver.kink_memory" "$rc: $msg"
SPALL_KERNEL=scalar "$EXE" sweep "${SW[@]}" --set solver.kink_memory=false --resume --out "$W/sw" 2>"$W/err"
report "sweep --resume under another kernel (same bits) resumes" "$([ $? -eq 0 ] && echo 1)" "exit 0" \
  "$(head -c 200 "$W/err")"

[ $failed -eq 0 ] || { echo "$failed check(s) failed"; exit 1; }
echo "all solver switch checks passed"
