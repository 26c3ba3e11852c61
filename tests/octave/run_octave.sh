#!/usr/bin/env bash
# Build the MEX interface with Octave's mkoctfile --mex and run tests/octave/test_spall.m.
# Exit 77 (SKIP) when Octave or mkoctfile is missing (Debian: octave liboctave-dev).
set -u
SPALL=$1
BUILD=$2
SRC=$3
if ! command -v octave-cli >/dev/null || ! command -v mkoctfile >/dev/null; then
  echo "SKIP: octave-cli or mkoctfile missing (Debian: octave liboctave-dev)"; exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && bash "$SRC/matlab/build_octave.sh" "$BUILD" "$tmp/mex") || { echo "FAIL: building the MEX files"; exit 1; }
cd "$tmp" && SPALL_EXE=$SPALL SPALL_SOURCE=$SRC octave-cli --no-gui --norc --eval "addpath('$tmp/mex'); source('$SRC/tests/octave/test_spall.m')" 2>&1 \
  | grep -v "ignoring const execution_exception"
exit "${PIPESTATUS[0]}"
