#!/usr/bin/env bash
# The fast set of validation/claims.toml (scripts/validate.sh --fast --check-only): every
# reproduced result of docs/validation.md that runs in seconds, compared with its pinned
# value and tolerance; fails naming the claim that moved. Prints expected vs got per claim.
# The slow set (scripts/validate.sh --all) is not in ctest.
# First the runner's own failure path: a claim pinned one period off (seed 000 healthy is
# period-1, pinned 2 here) must give exit 1 and name the claim.
set -u
SPALL=$1
SRC=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 -c 'import tomllib' 2>/dev/null || { echo "SKIP validate_fast: python3 has no tomllib (Python < 3.11)"; exit 77; }
sed '/^id = "s000-healthy-period"$/,/^tol/ s/^pinned = 1$/pinned = 2/' "$SRC/validation/claims.toml" > "$tmp/moved.toml"
python3 "$SRC/validation/validate.py" --spall "$SPALL" --claims "$tmp/moved.toml" --only s000_healthy \
  > "$tmp/moved.out" 2>&1
rc=$?
named=$(grep -c "claim moved beyond its tolerance: s000-healthy-period " "$tmp/moved.out")
if [ $rc -eq 1 ] && [ "$named" = 1 ]; then
  echo "PASS moved claim: expected exit 1 naming s000-healthy-period, got exit $rc, named $named time(s)"
else
  echo "FAIL moved claim: expected exit 1 naming s000-healthy-period, got exit $rc, named $named time(s)"
  cat "$tmp/moved.out"
  exit 1
fi
python3 "$SRC/validation/validate.py" --spall "$SPALL"
