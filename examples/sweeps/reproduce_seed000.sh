#!/usr/bin/env bash
# Reproduce seed 000 Fig. 7(a) (healthy SKF 6002, 7000-16000 rpm) and check the sequence
# the paper reports: period-1 at 8000 rpm; chaos from about 8200 rpm; period-10 and
# period-5 windows; chaos again; period-1 again from about 11350 rpm. Optionally (--all)
# also runs Figs. 7(b) and 8 (2 mm inner and outer defects) and prints their regimes.
# Times the healthy sweep (wall and CPU); with --efficiency also on 1 thread, for the
# parallel efficiency T1 / (2 T2). Not part of ctest (about 35 s of CPU per sweep).
#   examples/sweeps/reproduce_seed000.sh [--all] [--efficiency] [OUTDIR]
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
SPALL=${SPALL:-$HERE/../../build/spall}
ALL=0
EFF=0
OUT=seed000-repro
for a in "$@"; do
  case $a in
    --all) ALL=1 ;;
    --efficiency) EFF=1 ;;
    *) OUT=$a ;;
  esac
done
mkdir -p "$OUT"
RANGE=operating.speed=7000:16000:50rpm

run_timed() { # run_timed LABEL THREADS DIR CASE
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$3.time" "$SPALL" sweep "$4" --param $RANGE --out "$3" --force \
    --threads "$2" --no-plots --quiet
  t1=$(date +%s.%N)
  read -r u s < "$3.time"
  echo "$1: threads $2, wall $(echo "$t1 - $t0" | bc) s, CPU $(echo "$u + $s" | bc) s"
}

run_timed "healthy" 2 "$OUT/healthy" "$HERE/seed000_fig7a_healthy.ini"
"$SPALL" sweep "$HERE/seed000_fig7a_healthy.ini" --param $RANGE --out "$OUT/healthy" --resume --quiet
if [ $EFF = 1 ]; then
  run_timed "healthy" 1 "$OUT/healthy-1thread" "$HERE/seed000_fig7a_healthy.ini"
  cmp -s "$OUT/healthy/sweep.csv" "$OUT/healthy-1thread/sweep.csv" && echo "1 and 2 threads: identical sweep.csv"
fi

python3 - "$OUT/healthy/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
pts = [(round(p["param"][0], 6), p["motion"]) for p in d["points"]]
print("regimes (rpm):")
for g in d["regimes"]:
    print("  %6.0f .. %6.0f  %s" % (g["from"], g["to"], g["motion"]))
m = dict(pts)
def first(pred, lo, hi=1e9):
    for s, k in pts:
        if lo <= s <= hi and pred(k): return s
    return None
ok = True
def verdict(name, cond, got):
    global ok
    print(("MATCH    " if cond else "MISMATCH ") + name + ": " + got)
    ok &= bool(cond)
verdict("period-1 at 8000 rpm", m.get(8000.0) == "period-1", "got %s" % m.get(8000.0))
c1 = first(lambda k: k == "chaotic", 8000)
verdict("chaos from about 8200 rpm (within 150 rpm)", c1 is not None and abs(c1 - 8200) <= 150, "first chaotic point %s rpm" % c1)
p10 = first(lambda k: k == "period-10", 8200, 11350)
p5 = first(lambda k: k == "period-5", 8200, 11350)
verdict("a period-10 window, then a period-5 window", p10 is not None and p5 is not None and p10 < p5,
        "period-10 from %s rpm, period-5 from %s rpm" % (p10, p5))
last_p5 = max([s for s, k in pts if k == "period-5" and s < 11350] or [0])
c2 = first(lambda k: k not in ("period-1", "period-5", "period-10"), last_p5 + 1)
verdict("chaos again after the period-5 window", c2 is not None and m.get(c2) == "chaotic",
        "first point after period-5 (%s rpm): %s" % (c2, m.get(c2)))
if c2 is not None and m.get(c2) != "chaotic":
    print("         (known: spall finds a torus there, born from the period-5 orbit at about "
          "10975 rpm, Lyapunov exponent ~0; docs/validation.md, seed 000 Fig. 7(a))")
# period-1 onset: first speed from which every point up to 16000 rpm is period-1
onset = None
for s, k in reversed(pts):
    if k != "period-1": break
    onset = s
verdict("period-1 again from about 11350 rpm (within 150 rpm) up to 16000 rpm",
        onset is not None and abs(onset - 11350) <= 150, "period-1 from %s rpm" % onset)
between = [(s, k) for s, k in pts if last_p5 < s < (onset or 0)]
if between:
    print("between period-5 and period-1: " + ", ".join("%g %s" % sk for sk in between))
print("overall: " + ("all MATCH" if ok else "see MISMATCH lines"))
PY

if [ $ALL = 1 ]; then
  for f in fig7b_inner_2mm fig8_outer_2mm; do
    run_timed "$f" 2 "$OUT/$f" "$HERE/seed000_$f.ini"
    python3 - "$OUT/$f/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
n = len(d["points"]); per = sum(1 for p in d["points"] if p["motion"].startswith("period"))
print("  periodic points: %d of %d; regimes:" % (per, n))
for g in d["regimes"]:
    print("  %6.0f .. %6.0f  %s" % (g["from"], g["to"], g["motion"]))
PY
  done
fi
