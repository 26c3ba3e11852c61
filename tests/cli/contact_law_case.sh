#!/usr/bin/env bash
# bearing.contact_law in a case sets the contact stiffness the lumped models use: a run with
# contact_law = L gives the bits of the same run with contact_stiffness = the k of
# `spall stiffness --law L` (the combined inner-outer constant, Harris & Kotzalas 2006
# ch. 6), for rotor2dof and housing; and it differs from the default law's run.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
law=hamrock-brewe-1983
k=$("$SPALL" stiffness --bearing 6002 --law $law --json | python3 -c "import json,sys; print(repr(json.load(sys.stdin)['k']))")
printf '[bearing]\nname = 6002\n[rotor]\nmodel = rotor2dof\n[operating]\nspeed = 12000 rpm\nradial_load = 6 N\n[solver]\nperiods = 60\ntransient_periods = 50\n' > "$tmp/r.ini"
printf '[bearing]\nname = 6002\n[rotor]\nmodel = housing\n[operating]\nspeed = 1800 rpm\nradial_load = 200 N\n[solver]\nintegrator = dopri5\nduration = 0.06 s\ntransient = 0.01 s\nsample_rate = 50 kHz\n' > "$tmp/h.ini"
for m in r h; do
  "$SPALL" simulate "$tmp/$m.ini" --no-plots --quiet --set bearing.contact_law=$law --out "$tmp/$m-law" >/dev/null
  check "$m: contact_law run exit code" 0 $?
  "$SPALL" simulate "$tmp/$m.ini" --no-plots --quiet --set "bearing.contact_stiffness=${k}N/m^1.5" --out "$tmp/$m-k" >/dev/null
  "$SPALL" simulate "$tmp/$m.ini" --no-plots --quiet --out "$tmp/$m-default" >/dev/null
  check "$m: contact_law = $law gives the bits of contact_stiffness = its k ($k)" same \
    "$(cmp -s "$tmp/$m-law/timeseries.csv" "$tmp/$m-k/timeseries.csv" && echo same || echo differ)"
  check "$m: and differs from the default law's run" differ \
    "$(cmp -s "$tmp/$m-law/timeseries.csv" "$tmp/$m-default/timeseries.csv" && echo same || echo differ)"
done
"$SPALL" simulate "$tmp/r.ini" --no-plots --quiet --set bearing.contact_law=nosuchlaw --out "$tmp/bad" 2>"$tmp/err" >/dev/null
check "unknown contact_law: exit code" 2 $?
check "unknown contact_law: message names the key" yes "$(grep -q 'bearing.contact_law' "$tmp/err" && echo yes || echo no)"
cat "$tmp/err"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
