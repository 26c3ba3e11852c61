#!/usr/bin/env bash
# Build the five MEX functions (spall_freq, spall_simulate, spall_analyze, spall_size, spall_sweep) from
# matlab/spall_mex.c with Octave's mkoctfile --mex (Debian: liboctave-dev), against the
# libspall-cli of a build folder.   usage: matlab/build_octave.sh BUILD_DIR [OUT_DIR]
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:?usage: build_octave.sh BUILD_DIR [OUT_DIR]}" && pwd)
OUT=${2:-$BUILD/matlab}
mkdir -p "$OUT"
for fn in spall_freq spall_simulate spall_analyze spall_size spall_sweep; do
  mkoctfile --mex -I"$SRC/include" -I/usr/include/cjson "$SRC/matlab/spall_mex.c" \
    -L"$BUILD" -lspall-cli -lcjson -Wl,-rpath,"$BUILD" -o "$OUT/$fn.mex"
done
rm -f "$OUT"/*.o
echo "built $OUT/spall_{freq,simulate,analyze,size,sweep}.mex"
