#!/usr/bin/env bash
# The fast set of validation/claims.toml (scripts/validate.sh --fast --check-only): every
# reproduced result of docs/validation.md that runs in seconds, compared with its pinned
# value and tolerance; fails naming the claim that moved. Prints expected vs got per claim.
# The slow set (scripts/validate.sh --all) is not in ctest.
set -u
SPALL=$1
SRC=$2
python3 "$SRC/validation/validate.py" --spall "$SPALL"
