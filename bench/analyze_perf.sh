#!/bin/sh
# Times the whole `spall analyze` process on the CWRU 105 record (121 265 samples at
# 12 kHz) without and with figures, and `spall analyze --batch` of 50 records (the three
# 12 kHz CWRU records repeated) on 2 threads: wall and CPU (user + system) of each.
# usage: bench/analyze_perf.sh [OUTDIR]   (needs build/spall, /usr/bin/time and the data
#        in ../shared/data/cwru or $SPALL_SHARED_DIR/data/cwru; exit 77 without it)
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
SPALL=${SPALL:-$HERE/../build/spall}
OUT=${1:-analyze-perf}
DATA=${SPALL_SHARED_DIR:-$HERE/../../shared}/data/cwru
if [ ! -f "$DATA/CWRU_105_IR007_0HP.mat" ]; then echo "no measured data at $DATA"; exit 77; fi
mkdir -p "$OUT"
t() { /usr/bin/time -f "%e s wall, %U + %S s CPU" "$@" 2>&1 >/dev/null | tail -1; }
echo "analyze CWRU 105, --no-plots: $(t "$SPALL" analyze "$DATA/CWRU_105_IR007_0HP.mat" --bearing 6205 --fs 12000 --rpm 1797 --out "$OUT/one" --force --no-plots --quiet)"
echo "analyze CWRU 105, figures:    $(t "$SPALL" analyze "$DATA/CWRU_105_IR007_0HP.mat" --bearing 6205 --fs 12000 --rpm 1797 --out "$OUT/one" --force --quiet)"
{
  echo "file,fs,bearing"
  i=0
  while [ $i -lt 50 ]; do
    case $((i % 3)) in 0) r=CWRU_105_IR007_0HP ;; 1) r=CWRU_118_B007_0HP ;; *) r=CWRU_130_OR007at6_0HP ;; esac
    echo "$DATA/$r.mat,12000,6205"
    i=$((i + 1))
  done
} > "$OUT/batch50.csv"
echo "analyze --batch, 50 records, --threads 2: $(t "$SPALL" analyze --batch "$OUT/batch50.csv" --out "$OUT/batch" --force --threads 2 --no-plots --quiet)"
