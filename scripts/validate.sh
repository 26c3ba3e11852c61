#!/usr/bin/env bash
# Reproduced results of docs/validation.md against their answer file validation/claims.toml.
#   scripts/validate.sh [--fast|--all] [--check-only] [--spall PATH] [validate.py options]
#   --fast        (default) the runs not marked slow: about 30 s on one core; the same set
#                 runs in ctest as cli_validate_fast
#   --all         every run, also the slow ones (the seed 004 speed sweep: a few minutes);
#                 run before a release
#   --check-only  compare only; without it the values got are stored in
#                 validation/results.json and the generated section of docs/validation.md
#                 ('claims:begin/end') is rewritten from them
# Exit status: 0 every claim within its tolerance, 1 a claim moved (named on stderr),
# 2 a run failed or the answer file is bad (named with its claim), 77 python3 lacks tomllib
# (Python < 3.11).
set -euo pipefail
cd "$(dirname "$0")/.."
args=()
write=--write-doc
spall=build/spall
while [ $# -gt 0 ]; do
  case "$1" in
    --fast) ;;
    --all) args+=(--all) ;;
    --check-only) write= ;;
    --spall) spall=$2; shift ;;
    *) args+=("$1") ;;
  esac
  shift
done
[ -x "$spall" ] || { echo "validate.sh: $spall not built (cmake --build build), or give --spall PATH" >&2; exit 2; }
exec /usr/bin/env python3 validation/validate.py --spall "$spall" ${write:+"$write"} "${args[@]+"${args[@]}"}"
