#!/usr/bin/env bash
# spall analyze on the four measured CWRU records (../shared/data/cwru): 130 is an outer-race
# fault and 105 an inner-race fault, each with its line ranked first; 97 is healthy; 118 (ball
# fault, known to be invisible in these records) must not be called an outer or inner fault.
# Skips, saying so, when the data is absent.
set -u
SPALL=$1
SRC=$2
DATA=${SPALL_SHARED_DIR:-$SRC/../shared}/data/cwru
if [ ! -d "$DATA" ]; then
  echo "SKIP analyze_cwru: no measured data at $DATA"
  echo "0 passed, 0 failed, 1 skipped"
  exit 77
fi
. "$SRC/tests/cli/common.bash"
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2"; }
run() { # file fs
  "$SPALL" analyze "$DATA/$1" --bearing 6205-2rs-jem --fs "$2" --out "$tmp/$1" --quiet --no-plots
}
run CWRU_130_OR007at6_0HP.mat 12000; check "130 exit code" 0 $?
check "130 verdict" bpfo "$(field "$tmp/CWRU_130_OR007at6_0HP.mat/summary.json" "d['analysis']['diagnosis']['fault']")"
check "130 ranked first" bpfo "$(field "$tmp/CWRU_130_OR007at6_0HP.mat/summary.json" "d['analysis']['diagnosis']['ranked'][0]['line']")"
run CWRU_105_IR007_0HP.mat 12000; check "105 exit code" 0 $?
check "105 verdict" bpfi "$(field "$tmp/CWRU_105_IR007_0HP.mat/summary.json" "d['analysis']['diagnosis']['fault']")"
check "105 ranked first" bpfi "$(field "$tmp/CWRU_105_IR007_0HP.mat/summary.json" "d['analysis']['diagnosis']['ranked'][0]['line']")"
check "105 shaft sidebands found" True "$(field "$tmp/CWRU_105_IR007_0HP.mat/summary.json" "d['analysis']['diagnosis']['ranked'][0]['sidebands_found'] > 0")"
run CWRU_97_normal_0HP.mat 48000; check "97 exit code" 0 $?
check "97 verdict (healthy)" none "$(field "$tmp/CWRU_97_normal_0HP.mat/summary.json" "d['analysis']['diagnosis']['fault']")"
run CWRU_118_B007_0HP.mat 12000; check "118 exit code" 0 $?
check "118 not called a race fault" True "$(field "$tmp/CWRU_118_B007_0HP.mat/summary.json" "d['analysis']['diagnosis']['fault'] not in ('bpfo','bpfi')")"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
