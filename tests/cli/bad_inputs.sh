#!/usr/bin/env bash
# Catalogue of bad inputs (issue 8, item 1): case files and command-line flags that must
# be refused with exit code 2, a message that names the location (file:line, the flag or
# the key) and, where there is one, the valid range; that leave no output files behind
# (the --out folder does not exist or is empty afterwards, the working folder stays
# empty); and that never crash (exit code >= 128, or a sanitizer report, is a failure).
# The data files are tests/data/bad/*.ini; the huge file and some binary junk are made
# here and deleted. Readers of measured files (.mat, WAV, CSV) are covered through
# `spall analyze` when it exists, else by tests/test_bad_records.c.
#
#   bash tests/cli/bad_inputs.sh SPALL_EXE SOURCE_DIR          (CTest runs it so)
#
# One line per case: expected vs got. Exit status: 0 when every case passes.
set -u
EXE=${1:?usage: bad_inputs.sh SPALL_EXE SOURCE_DIR}
SRC=${2:?usage: bad_inputs.sh SPALL_EXE SOURCE_DIR}
case "$EXE" in /*) ;; *) EXE="$PWD/$EXE" ;; esac
case "$SRC" in /*) ;; *) SRC="$PWD/$SRC" ;; esac
BAD="$SRC/tests/data/bad"
REC="$BAD/records"
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-bad.XXXXXX")
trap 'chmod -R u+rwx "$W" 2>/dev/null; rm -rf "$W"' EXIT
# a short run for the cases that get past the input checks
SHORT=(--set solver.periods=12 --set solver.transient_periods=6 --no-plots --quiet)

n=0
failed=0
has_analyze=0
"$EXE" analyze --help >/dev/null 2>&1 && has_analyze=1

# check NAME EXPECTED_RC LOC_REGEX RANGE_REGEX -- ARGS...
#   ARGS may contain @OUT@ (a fresh output folder that must not exist afterwards or be
#   empty) and @W@ (the scratch folder). RANGE_REGEX "-" when the error has no range.
check() {
  local name=$1 want=$2 loc=$3 range=$4
  shift 5
  n=$((n + 1))
  local dir="$W/c$n"
  mkdir -p "$dir/cwd"
  local out="$dir/out" args=() a
  [ -n "${PRE_MKDIR_OUT:-}" ] && mkdir -p "$out"
  for a in "$@"; do
    a=${a//@OUT@/$out}
    a=${a//@W@/$W}
    args+=("$a")
  done
  (cd "$dir/cwd" && timeout 120 "$EXE" "${args[@]}" >"$dir/stdout" 2>"$dir/stderr")
  local rc=$? why=""
  local msg
  msg=$(grep -av '^(see ' "$dir/stderr" | head -c 600 | tr '\n' ' ' | LC_ALL=C tr -c '[:print:]' '?')
  [ "$rc" -ge 128 ] && why+=" crashed (signal $((rc - 128)))"
  [ "$rc" -eq 124 ] && why+=" timed out"
  grep -aqE 'AddressSanitizer|LeakSanitizer|runtime error:|UndefinedBehaviorSanitizer' "$dir/stderr" &&
    why+=" sanitizer report"
  [ "$rc" -ne "$want" ] && why+=" exit $rc"
  grep -aqE -- "$loc" "$dir/stderr" || why+=" message lacks the location /$loc/"
  if [ "$range" != "-" ]; then grep -aqE -- "$range" "$dir/stderr" || why+=" message lacks the range /$range/"; fi
  if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then why+=" left files in --out: $(ls -A "$out" | head -3 | tr '\n' ' ')"; fi
  [ -n "$(ls -A "$dir/cwd")" ] && why+=" left files in the working folder: $(ls -A "$dir/cwd" | head -3 | tr '\n' ' ')"
  if [ -z "$why" ]; then
    printf 'PASS %2d %-34s expected exit %d + location, got exit %d: %s\n' "$n" "$name" "$want" "$rc" "${msg:0:220}"
  else
    printf 'FAIL %2d %-34s expected exit %d + /%s/ + /%s/, got exit %d:%s\n     stderr: %s\n' \
      "$n" "$name" "$want" "$loc" "$range" "$rc" "$why" "${msg:0:400}"
    failed=$((failed + 1))
  fi
}

sim() { # sim NAME LOC RANGE FILE [extra args]: simulate a case file from tests/data/bad
  local name=$1 loc=$2 range=$3 file=$4
  shift 4
  local short=("${SHORT[@]}")
  grep -q '^\[solver\]' "$BAD/$file" && short=(--no-plots --quiet) # its own solver keys
  check "$name" 2 "$loc" "$range" -- simulate "$BAD/$file" "${short[@]}" --out @OUT@ "$@"
}

echo "== case files: syntax, unknown keys and sections"
sim syntax_bracket 'syntax_bracket.ini:1: syntax error' - syntax_bracket.ini
sim syntax_no_equals 'syntax_no_equals.ini:2: syntax error' - syntax_no_equals.ini
sim key_before_section 'key_before_section.ini:1:.*before any \[section\]' 'belongs in \[rotor\]' syntax_key_before_section.ini
sim unknown_key 'unknown_key.ini:3: unknown key .pitch_diametre. in \[bearing\]' 'did you mean .pitch_diameter.' unknown_key.ini
sim unknown_section 'unknown_section.ini:1: unknown section \[bearings\]' 'did you mean \[bearing\]' unknown_section.ini
sim duplicate_key 'duplicate_key.ini:3: duplicate key .mass.' 'first set at line 2' duplicate_key.ini
sim line_too_long 'line_too_long.ini:2: line too long' 'at most [0-9]+ characters' line_too_long.ini
sim too_many_defects 'too_many_defects.ini:[0-9]+: too many \[defect\]' 'at most 64' too_many_defects.ini

echo "== case files: units, ranges, non-finite values"
sim wrong_unit_dimension 'wrong_unit_dimension.ini:2:.*is a mass.*pitch_diameter needs a length' '\(m, mm, um, in\)' wrong_unit_dimension.ini
sim unknown_unit 'unknown_unit.ini:2: unknown unit .furlongs.' 'rotor.mass needs a mass \(kg, g\)' unknown_unit.ini
sim zero_mass 'out_of_range_zero_mass.ini:2: rotor.mass' 'valid: \(0, 1e\+09\] kg' out_of_range_zero_mass.ini
sim negative_load 'out_of_range_negative_load.ini:2: operating.radial_load' 'valid: \[0, 1e\+09\] N' out_of_range_negative_load.ini
sim nan_value 'nan_value.ini:2: rotor.mass = .nan.: not a finite number' 'mass \(kg, g\)' nan_value.ini
sim inf_value 'inf_value.ini:2: rotor.damping = .inf.' 'finite damping' inf_value.ini
sim overflow_value 'overflow_value.ini:2: rotor.mass' 'beyond the range of a double' overflow_value.ini
sim not_integer 'not_integer.ini:2: bearing.elements' 'not a whole number' not_integer.ini
sim bad_bool 'bad_bool.ini:2: output.csv' 'true or false' bad_bool.ini
sim bad_enum 'bad_enum.ini:2: defect.race' 'valid: inner, outer, element' bad_enum.ini
sim conformity_half 'conformity_half.ini:2: bearing.inner_conformity' 'valid: \(0.5, 1\]' conformity_half.ini

echo "== case files: geometry that cannot be built, defects outside the race"
sim elements_do_not_fit 'bearing.elements at .*elements_do_not_fit.ini:3' 'at most Z = 15 fit' elements_do_not_fit.ini
sim element_too_big 'bearing.element_diameter at .*element_too_big.ini:2' 'must be < d_m' element_too_big.ini
sim defect_wider_than_race 'defect1.width at .*defect_wider_than_race.ini:3' 'circumference 88.79 mm' defect_wider_than_race.ini
sim defects_do_not_fit 'defect1.count at .*defects_do_not_fit.ini:3' 'circumference' defects_do_not_fit.ini
sim defect_angle_outside 'defect_angle_outside.ini:3: defect.angle' 'valid: \[-360, 360\] deg' defect_angle_outside.ini
sim defect_zero_depth 'defect_zero_depth.ini:3: defect.depth' 'valid: \(0, inf\] mm' defect_zero_depth.ini
sim defect_no_width 'defect_no_width.ini:1: \[defect\].*no width' 'defect.width is required' defect_no_width.ini
sim defect_angles_count 'defect_angles_count.ini:1: defect: spacing = explicit' 'count = 2 but angles has 3' defect_angles_count.ini
sim eccentricity_too_large 'rotor.eccentricity at .*eccentricity_too_large.ini:2' 'outside \[0, 0.01\]' eccentricity_too_large.ini

echo "== case files: contradictory or unknown solver and model settings"
sim rtol_with_fixed_step 'solver.rtol \(.*solver_rtol_fixed_step.ini:3\) and solver.integrator' 'fixed-step integrator has no tolerance' solver_rtol_fixed_step.ini
sim steps_with_adaptive 'solver.steps_per_period \(.*solver_steps_adaptive.ini:3\)' 'adaptive integrator chooses its steps' solver_steps_adaptive.ini
sim transient_too_long 'solver.transient_periods \(.*solver_transient_too_long.ini:3\)' 'must be < periods = 10' solver_transient_too_long.ini
sim duration_and_periods 'solver.duration \(.*solver_duration_and_periods.ini:2\)' 'not both' solver_duration_and_periods.ini
sim sample_rate_too_low 'solver.sample_rate at .*solver_sample_rate_too_low.ini:2' 'leaves no sample' solver_sample_rate_too_low.ini
sim unknown_integrator 'solver.integrator at .*unknown_integrator.ini:2' 'available: rk4, dopri5' unknown_integrator.ini
sim speed_and_train_speed 'operating.train_speed \(.*speed_and_train_speed.ini:3\)' 'not both' speed_and_train_speed.ini
sim two_stiffnesses 'bearing.contact_stiffness \(.*two_stiffnesses.ini:2\)' 'not both' two_stiffnesses.ini
sim unknown_model 'rotor.model at .*unknown_model.ini:2' 'valid models: rotor2dof' unknown_model.ini
sim unknown_bearing 'bearing.name at .*unknown_bearing.ini:2' 'did you mean "6002"' unknown_bearing.ini

echo "== case files: empty, huge, binary junk, unreadable paths"
sim empty_file 'empty.ini:1: no \[section\] found: the case file is empty' - empty.ini
sim comments_only 'comments_only.ini:.*no \[section\]' - comments_only.ini
sim binary_junk 'binary_junk.ini:[0-9]+: binary data' 'not a text case file' binary_junk.ini
head -c 4096 /dev/urandom >"$W/random.ini"
check random_bytes 2 'random.ini:[0-9]+: ' - -- simulate "$W/random.ini" "${SHORT[@]}" --out @OUT@
# 50 MB of comment lines: valid INI, refused by size before it is read
python3 - "$W/huge.ini" <<'EOF' 2>/dev/null || { printf '[solver]\n' >"$W/huge.ini"; yes '; junk junk junk junk junk junk junk junk junk junk junk junk junk' | head -c 50000000 >>"$W/huge.ini"; }
import sys
with open(sys.argv[1], "w") as f:
    f.write("[solver]\n")
    line = "; " + "junk " * 199 + "\n"
    for _ in range(50_000_000 // len(line)):
        f.write(line)
EOF
check huge_file_50MB 2 'huge.ini: [0-9]+ bytes is too large for a case file' 'at most 1048576 bytes' -- simulate "$W/huge.ini" "${SHORT[@]}" --out @OUT@
rm -f "$W/huge.ini"
check nonexistent_case 2 'nope/none.ini: cannot open case file: No such file' - -- simulate "$W/nope/none.ini" --out @OUT@
mkdir -p "$W/a_folder.ini"
check case_is_a_folder 2 'a_folder.ini: cannot read the case file: Is a directory' - -- simulate "$W/a_folder.ini" --out @OUT@
if [ "$(id -u)" -ne 0 ]; then
  cp "$BAD/comments_only.ini" "$W/locked.ini"
  chmod 000 "$W/locked.ini"
  check unreadable_case 2 'locked.ini: cannot open case file: Permission denied' - -- simulate "$W/locked.ini" --out @OUT@
else
  echo "     (running as root: chmod 000 does not stop reads; the folder and nonexistent paths above stand in for an unreadable file)"
fi
check case_check_nonexistent 2 'none.ini: cannot open case file' - -- case --check "$W/nope/none.ini"
check case_check_syntax 2 'syntax_bracket.ini:1: syntax error' - -- case --check "$BAD/syntax_bracket.ini"

echo "== --set overrides and flags of simulate"
check set_not_a_number 2 '--set solver.periods=abc: solver.periods' 'count' -- simulate --set solver.periods=abc --out @OUT@
check set_unknown_key 2 '--set solver.bogus=1: unknown key .bogus. in \[solver\]' 'valid keys' -- simulate --set solver.bogus=1 --out @OUT@
check set_no_section 2 '--set nodot=1: .nodot. is not section.key' - -- simulate --set nodot=1 --out @OUT@
check set_negative_step 2 '--set solver.step=-1us: solver.step' 'valid: \[0, 1e\+06\] us' -- simulate --set solver.step=-1us --out @OUT@
check set_defect_number 2 '--set defect99.width=1mm: .defect99.' 'must be 1 to 64' -- simulate --set defect99.width=1mm --out @OUT@
check set_nan 2 '--set rotor.mass=nan: rotor.mass' 'not a finite number' -- simulate --set rotor.mass=nan --out @OUT@
check set_without_value 2 "option '--set' needs a value" - -- simulate --out @OUT@ --set
check unknown_option 2 "unknown option '--bogus'" - -- simulate --bogus --out @OUT@
check two_case_files 2 "more than one case file" - -- simulate "$BAD/empty.ini" "$BAD/comments_only.ini" --out @OUT@

echo "== unwritable or occupied output folders"
: >"$W/regular_file"
check out_under_a_file 2 'output folder .*regular_file/sub' 'not a folder' -- simulate "${SHORT[@]}" --out "$W/regular_file/sub"
check out_in_proc 2 'cannot create output folder /proc/spall-bad-test' - -- simulate "${SHORT[@]}" --out /proc/spall-bad-test
mkdir -p "$W/occupied" && echo "keep me" >"$W/occupied/notes.txt"
check out_exists_no_force 2 'output folder .*occupied exists and is not empty' 'pass --force' -- simulate "${SHORT[@]}" --out "$W/occupied"
n=$((n + 1))
if [ "$(cat "$W/occupied/notes.txt")" = "keep me" ] && [ "$(ls -A "$W/occupied")" = "notes.txt" ]; then
  printf 'PASS %2d %-34s expected the occupied folder untouched, got: %s\n' "$n" "occupied_untouched" "$(ls -A "$W/occupied")"
else
  printf 'FAIL %2d %-34s expected the occupied folder untouched, got: %s\n' "$n" "occupied_untouched" "$(ls -A "$W/occupied" | tr '\n' ' ')"
  failed=$((failed + 1))
fi

echo "== flags of the other subcommands"
check freq_rpm_text 2 '--rpm: .abc. is not a number' 'in \[0, 1e\+06\] rpm' -- freq --rpm abc
check freq_rpm_negative 2 '--rpm: -5 is outside' '\[0, 1e\+06\] rpm' -- freq --rpm -5
check freq_rpm_inf 2 '--rpm: inf is outside' '\[0, 1e\+06\] rpm' -- freq --rpm inf
check freq_no_rpm 2 '--rpm is required' - -- freq
check freq_unknown_bearing 2 'bearing "nosuch" is not in the catalogue' 'catalogue: 6002' -- freq --bearing nosuch --rpm 100
check stiffness_load_nan 2 '--load: nan is outside' '\[1e-09, 1e\+09\] N' -- stiffness --load nan
check static_radial_huge 2 '--radial: 1e\+300 is outside' '\[0, 1e\+09\] N' -- static --radial 1e300
check static_no_load 2 'give a load: --radial N' - -- static
check case_unknown_option 2 "unknown option '--bogus'" - -- case --bogus
check bearings_unknown_option 2 "unknown option '--bogus'" - -- bearings --bogus
check unknown_command 2 "unknown command 'nosuchcmd'" - -- nosuchcmd

if [ "$has_analyze" = 1 ]; then
  echo "== measured files through spall analyze"
  ana() { # ana NAME LOC RANGE FILE [args]
    local name=$1 loc=$2 range=$3 file=$4
    shift 4
    check "$name" 2 "$loc" "$range" -- analyze "$REC/$file" --bearing 6205-2rs-jem --rpm 1797 --no-plots --out @OUT@ "$@"
  }
  ana wav_truncated 'truncated.wav: truncated: the data chunk ends at byte 300, the file has 150 bytes' - truncated.wav --channel 1
  ana wav_empty 'empty.wav: empty file' - empty.wav
  ana wav_wrong_type 'text.wav: not a readable sound file' - text.wav
  ana wav_missing_channel 'stereo.wav: channel "3"' 'channel number 1..2' stereo.wav --channel 3
  ana wav_no_channel 'stereo.wav: 2 channels' 'channel number 1..2' stereo.wav
  ana mat_truncated 'truncated.mat: truncated: variable 1 ends at byte 417, the file has 400 bytes' - truncated.mat
  ana mat_empty 'empty.mat: empty file' - empty.mat
  ana mat_wrong_type 'text.mat: .*not a MATLAB .mat file' - text.mat
  ana mat_missing_channel 'cwru_like.mat: no variable "X999_DE_time"' 'readable channels: X105_DE_time' cwru_like.mat --channel X999_DE_time
  ana csv_empty 'empty.csv: empty' - empty.csv
  ana csv_truncated 'truncated.csv:4: 1 cell, but line 1 has 2' - truncated.csv
  ana csv_junk 'junk.csv:1: binary data' - junk.csv
  ana csv_nan 'nan.csv:3: column 2 \("x"\)' 'not a finite number' nan.csv
  ana csv_missing_channel 'ok.csv: no column "z"' 'columns: 1:"t", 2:"x", 3:"y"' ok.csv --channel z
  ana csv_header_only 'header_only.csv: no data rows' - header_only.csv
  ana too_few_samples 'ok.csv, channel y: 3 samples' 'needs at least 4096' ok.csv --channel y
  check analyze_nonexistent 2 'nope/none.csv' - -- analyze "$W/nope/none.csv" --bearing 6002 --rpm 1797 --out @OUT@
  check analyze_no_bearing 2 '--bearing NAME is required' - -- analyze "$REC/ok.csv" --channel y --rpm 1797 --out @OUT@
  check analyze_no_input 2 'give the INPUT file' - -- analyze --bearing 6002 --out @OUT@
  check analyze_rpm_text 2 "--rpm: 'abc' is not a number" '\[0.001, 1e\+06\] rpm' -- analyze "$REC/ok.csv" --channel y --bearing 6002 --rpm abc --out @OUT@
  check analyze_fs_zero 2 '--fs: 0 is outside' '\[1, 1e\+09\] Hz' -- analyze "$REC/ok.csv" --channel y --bearing 6002 --rpm 1797 --fs 0 --out @OUT@
  check analyze_band_inverted 2 '--band 5000:100' 'high edge must exceed the low edge' -- analyze "$REC/ok.csv" --channel y --bearing 6002 --rpm 1797 --band 5000:100 --out @OUT@
  check analyze_tolerance 2 '--tolerance: -1 is outside' '\[0.01, 20\] %' -- analyze "$REC/ok.csv" --channel y --bearing 6002 --rpm 1797 --tolerance -1 --out @OUT@
  check analyze_unknown_bearing 2 'bearing "nosuch" is not in the catalogue' 'catalogue: 6002' -- analyze "$REC/ok.csv" --channel y --bearing nosuch --rpm 1797 --out @OUT@
  awk 'BEGIN { print "t [s],x [m/s^2]"; for (i = 0; i < 4096; i++) printf "%.8g,%.8g\n", i / 12000, sin(i * 0.7) + 0.1 * sin(i * 0.013) }' >"$W/good.csv"
  check analyze_out_under_file 2 'regular_file/sub' 'not a folder' -- analyze "$W/good.csv" --bearing 6205-2rs-jem --rpm 1797 --no-plots --out "$W/regular_file/sub"
  check analyze_out_in_proc 2 '/proc/spall-bad-test' - -- analyze "$W/good.csv" --bearing 6205-2rs-jem --rpm 1797 --no-plots --out /proc/spall-bad-test
  check analyze_out_exists 2 'occupied exists and is not empty' 'pass --force' -- analyze "$W/good.csv" --bearing 6205-2rs-jem --rpm 1797 --no-plots --out "$W/occupied"
else
  echo "     (spall analyze does not exist yet: the .mat/WAV/CSV cases run in tests/test_bad_records.c)"
fi
if "$EXE" plot --help >/dev/null 2>&1; then
  echo "== spall plot on folders that are not results"
  check plot_nonexistent 2 'nope/res: no readable summary.json' 'not a spall result folder' -- plot "$W/nope/res"
  PRE_MKDIR_OUT=1 check plot_empty_folder 2 'no readable summary.json' 'not a spall result folder' -- plot @OUT@
  check plot_bad_formats 2 'jpg' 'png, svg, pdf' -- plot "$W/occupied" --formats jpg
fi

if "$EXE" sweep --help >/dev/null 2>&1; then
  echo "== spall sweep and spall merge"
  SW="$SRC/examples/sweeps/seed000_fig7a_healthy.ini"
  [ -f "$SW" ] || SW="$BAD/comments_only.ini"
  sw() { # sw NAME LOC RANGE ARGS...
    local name=$1 loc=$2 range=$3
    shift 3
    check "$name" 2 "$loc" "$range" -- sweep "$SW" --no-plots --quiet --out @OUT@ "$@"
  }
  sw sweep_step_away '--param operating.speed=8000:7000:500rpm: STEP goes away from STOP' 'sign of STOP - START' --param operating.speed=8000:7000:500rpm
  sw sweep_two_parts '--param operating.speed=8000:13500: a range is START:STOP:STEP' 'three parts' --param operating.speed=8000:13500
  sw sweep_unknown_key "--param bogus.key=1,2: unknown case key 'bogus.key'" 'spall case --explain' --param bogus.key=1,2
  sw sweep_zero_step '--param operating.speed=8000:13500:0rpm: STEP must be non-zero' - --param operating.speed=8000:13500:0rpm
  sw sweep_wrong_unit "--param operating.speed=1,2kg \(entry [12]\)" 'needs an angular speed' --param operating.speed=1,2kg
  sw sweep_threads_zero '--threads 0' '\[1, 1024\]' --param operating.speed=1000,2000rpm --threads 0
  sw sweep_bad_shard '--shard 3/2' '0 <= I < N' --param operating.speed=1000,2000rpm --shard 3/2
  sw sweep_no_param 'give at least one --param' - 
  sw sweep_bad_section '--section bogus' 'sections ballpass, shaft' --param operating.speed=1000,2000rpm --section bogus
  check sweep_no_out 2 'give --out DIR' - -- sweep "$SW" --param operating.speed=1000,2000rpm
  check sweep_bad_case 2 'syntax_bracket.ini:1: syntax error' - -- sweep "$BAD/syntax_bracket.ini" --param operating.speed=1000,2000rpm --out @OUT@
  check merge_not_sweeps 2 'nope/a is not a sweep folder: no manifest.json' - -- merge "$W/nope/a" "$W/nope/b" --out @OUT@
  check merge_no_out 2 'give the shard folders and --out DIR' - -- merge "$W/nope/a" "$W/nope/b"
fi

echo "bad_inputs: $((n - failed)) of $n cases passed"
[ "$failed" -eq 0 ]
