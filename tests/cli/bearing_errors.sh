#!/usr/bin/env bash
# Impossible geometry through the CLI (issue 2 acceptance): each validation error of a bearing
# built from a case file gives exit code 2 and a message that names the problem, the numbers,
# and the case line that caused it. Unknown bearings suggest the nearest names.
set -u
SPALL=$1
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { # name expected-text case-body
  printf '%b\n' "$3" > "$tmp/$1.ini"
  "$SPALL" case --check "$tmp/$1.ini" > /dev/null 2> "$tmp/err"; rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$2" "$tmp/err"; then echo "PASS $1: exit 2, message contains '$2'"; pass=$((pass+1));
  else echo "FAIL $1: expected exit 2 and '$2', got exit $rc: $(cat "$tmp/err")"; fail=$((fail+1)); fi
}
check too_many_elements "do not fit around the pitch circle" '[bearing]\nelements = 30'
check too_many_elements_line "bearing.elements at .*too_many_elements_line.ini:2" '[bearing]\nelements = 30'
check ball_too_big "do not fit between the races" '[bearing]\nelement_diameter = 30 mm'
check conformity_half "valid: (0.5, 1]" '[bearing]\ninner_conformity = 0.5'
check conformity_outer "outer_conformity" '[bearing]\nouter_conformity = 0.49'
check contact_angle "valid: \[0, 90) deg" '[bearing]\ncontact_angle = 95 deg'
check zero_diameter "element_diameter" '[bearing]\nelement_diameter = 0 mm'
check negative_pitch "pitch_diameter" '[bearing]\npitch_diameter = -23 mm'
check poisson "poisson_ratio" '[bearing]\npoisson_ratio = 0.6'
check rows "rows" '[bearing]\nrows = 3'
check cylindrical_angle "cylindrical roller bearing has alpha = 0" '[bearing]\ntype = cylindrical-roller\nroller_length = 10 mm\ncontact_angle = 10 deg'
check clearance_huge "clearance" '[bearing]\nclearance = 10 mm'
check model_section "read by the trb-vehicle model only" '[track]\nirregularity = german-high'
check model_section_housing "read by the housing model only" '[housing]\nnoise_snr = 10'
check model_section_crb "read by the crb model only" '[crb]\nshaft_mass = 3 kg'
# keys of the shared sections that only some models read (the key table's read_by column)
check read_by_crb "rotor.friction (.*read_by_crb.ini:5) is not read by model crb (it is read by rotor2dof,housing)" '[bearing]\nname = harris-209\n[rotor]\nmodel = crb\nfriction = 0.1'
check read_by_none "bearing.preload (.*read_by_none.ini:2) is read by no model" '[bearing]\npreload = 100 N'
check read_by_railway "rotor.mass (.*read_by_railway.ini:5) is not read by model trb-vehicle" '[bearing]\nname = s2-trb\n[rotor]\nmodel = trb-vehicle\nmass = 3 kg\n[operating]\ntrain_speed = 200 km/h\nwheel_radius = 0.46 m'
check read_by_ballbearing "bearing.contact_exponent (.*read_by_ballbearing.ini:3) is not read by model ballbearing" '[bearing]\nname = h7018c\ncontact_exponent = 1.5\n[rotor]\nmodel = ballbearing\n[operating]\nspeed = 6000 rpm\nradial_load = 11 kN\naxial_load = 2 kN'
"$SPALL" freq --bearing 6003 --rpm 1000 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'did you mean "6002"' "$tmp/err"; then echo "PASS unknown bearing: exit 2 with a suggestion"; pass=$((pass+1));
else echo "FAIL unknown bearing: exit $rc: $(cat "$tmp/err")"; fail=$((fail+1)); fi
"$SPALL" freq --bearing 6002 --rpm -5 > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q -- '--rpm' "$tmp/err" && grep -q 'range' "$tmp/err"; then echo "PASS negative rpm: exit 2 naming the flag and range"; pass=$((pass+1));
else echo "FAIL negative rpm: exit $rc: $(cat "$tmp/err")"; fail=$((fail+1)); fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
