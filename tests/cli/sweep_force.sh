#!/usr/bin/env bash
# spall sweep --force over the folder of another model's sweep: no file of the first run
# stays that the second does not write. The figures are named after the model's outputs
# (rotor2dof: bifurcation_y/vx/vy, housing: bifurcation_ys/xp/yp), so the folder after
# --force must list exactly what the same sweep writes into a new folder: top level and
# points/ (the second sweep has fewer points). Both orders, rotor2dof -> housing and
# housing -> rotor2dof. And a sweep stopped by SIGTERM leaves no temporary
# (DIR/.NAME.tmp-XXXXXX) in DIR or DIR/points.
#   bash tests/cli/sweep_force.sh SPALL_EXE SOURCE_DIR
set -u
EXE=${1:?usage: sweep_force.sh SPALL_EXE SOURCE_DIR}
SRC=${2:?usage: sweep_force.sh SPALL_EXE SOURCE_DIR}
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-swforce.XXXXXX")
trap 'rm -rf "$W"' EXIT
failed=0
report() { # report NAME OK EXPECTED GOT
  if [ "$2" = 1 ]; then printf 'PASS %s: expected %s, got %s\n' "$1" "$3" "$4"
  else printf 'FAIL %s: expected %s, got %s\n' "$1" "$3" "$4"; failed=$((failed + 1)); fi
}
# short runs: three rotor2dof points of 30 periods, two housing points of 0.05 s
ROTOR=(--param operating.speed=8000,9000,10000rpm --set solver.periods=30
       --set solver.transient_periods=10 --quiet)
HOUSING=("$SRC/examples/housing_outer.ini" --param operating.speed=1000,1200rpm
         --set solver.duration=0.05s --set solver.transient=0.02s --freq-output xs --quiet)
ROTOR2=(--param operating.speed=8000,9000rpm --set solver.periods=30
        --set solver.transient_periods=10 --quiet)
listing() { (cd "$1" && find . -mindepth 1 | LC_ALL=C sort | tr '\n' ' '); }

run_pair() { # run_pair NAME FIRST_ARGS... -- SECOND_ARGS...
  local name=$1; shift
  local first=() second=()
  while [ "$1" != "--" ]; do first+=("$1"); shift; done
  shift
  second=("$@")
  "$EXE" sweep "${first[@]}" --out "$W/$name" 2>"$W/err"
  report "$name: first sweep" "$([ $? -eq 0 ] && echo 1)" "exit 0" "$(head -c 200 "$W/err")"
  local before
  before=$(listing "$W/$name")
  "$EXE" sweep "${second[@]}" --force --out "$W/$name" 2>"$W/err"
  report "$name: second sweep with --force" "$([ $? -eq 0 ] && echo 1)" "exit 0" "$(head -c 200 "$W/err")"
  "$EXE" sweep "${second[@]}" --out "$W/$name.fresh" 2>"$W/err"
  local got want stale=""
  got=$(listing "$W/$name")
  want=$(listing "$W/$name.fresh")
  for f in $before; do
    case " $want " in *" $f "*) ;; *) case " $got " in *" $f "*) stale+="$f " ;; esac ;; esac
  done
  report "$name: no file of the first run that the second does not write" \
    "$([ -z "$stale" ] && echo 1)" "none" "${stale:-none}"
  report "$name: the folder lists what the sweep writes into a new folder" \
    "$([ "$got" = "$want" ] && echo 1)" "$want" "$got"
}

run_pair rotor_then_housing "${ROTOR[@]}" -- "${HOUSING[@]}"
run_pair housing_then_rotor "${HOUSING[@]}" -- "${ROTOR2[@]}"

# a sweep stopped by SIGTERM (points in flight are committed, the partial result is
# assembled): no temporary left anywhere in the folder
"$EXE" sweep --param operating.speed=8000:13500:100rpm --set solver.periods=150 \
  --set solver.transient_periods=100 --threads 1 --quiet --out "$W/stop" 2>"$W/err" &
pid=$!
for _ in $(seq 1 400); do
  n=$(ls "$W/stop/points" 2>/dev/null | grep -c '^p.*\.bin$')
  [ "${n:-0}" -ge 2 ] && break
  sleep 0.05
done
kill -s TERM $pid
wait $pid
rc=$?
n=$(ls "$W/stop/points" 2>/dev/null | grep -c '^p.*\.bin$')
report "SIGTERM: the sweep stopped in mid-run" "$([ "$n" -ge 2 ] && [ "$n" -lt 56 ] && echo 1)" \
  "2..55 of 56 records" "$n (exit $rc)"
tmp=$(cd "$W/stop" && find . -name '.*.tmp-*' | tr '\n' ' ')
report "SIGTERM: no temporary left in DIR or DIR/points" "$([ -z "$tmp" ] && echo 1)" "none" \
  "${tmp:-none}"

[ $failed -eq 0 ] || { echo "$failed check(s) failed"; exit 1; }
echo "all sweep --force checks passed"
