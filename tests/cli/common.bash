# Shared by the shell tests of tests/cli/*.sh (sourced, not a test itself: ctest registers
# *.sh only). Sets pass/fail counters and a temporary folder removed at exit, and defines
#   check WHAT EXPECTED GOT   one PASS/FAIL line with both values
#   field FILE EXPR           a value of a JSON file (d = the parsed file), empty on error
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { # what expected got
  if [ "$2" = "$3" ]; then echo "PASS $1: expected $2, got $3"; pass=$((pass+1));
  else echo "FAIL $1: expected $2, got $3"; fail=$((fail+1)); fi
}
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2" 2>/dev/null; }
#   ok WHAT / bad WHAT        one PASS / FAIL line (the caller has compared)
ok() { echo "PASS $1"; pass=$((pass+1)); }
bad() { echo "FAIL $1"; fail=$((fail+1)); }
