#!/usr/bin/env bash
# spall simulate streams every steady-state Poincare point to poincare_<section>.csv, also
# beyond the bounded window that the simulator keeps in memory (SPALL_SIM_POINTS_WINDOW =
# 4096, include/spall/sim.h; issue 7: memory does not grow with the duration).
# Run: the default case (seed 000, 6002, 12000 rpm, 1 mm outer defect), 4300 ball-pass
# periods T with 100 discarded. Independent counts: the ball-pass section times k T with
# k = 100..4300 are 4201 points (the first at the transient's end and the last at t_end are
# taken, as in simulate_basic.sh: 60 - 40 + 1 = 21); the shaft times k Ts in [100 T, 4300 T]
# are floor(4300 T / Ts) - ceil(100 T / Ts) + 1, from the periods in summary.json.
# Usage: simulate_poincare_stream.sh SPALL_EXE SOURCE_DIR
set -u
SPALL=$1
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { if [ "$2" = "1" ]; then echo "PASS $1"; pass=$((pass+1)); else echo "FAIL $1 ${3:-}"; fail=$((fail+1)); fi; }
"$SPALL" simulate --out "$tmp/run" --set solver.periods=4300 --set solver.transient_periods=100 \
  --set solver.sample_rate=20kHz --set output.timeseries=false --no-plots --quiet
ok "4300-period run exit code 0" $([ $? -eq 0 ] && echo 1 || echo 0)
python3 - "$tmp/run" <<'PY'
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
bad = 0
def check(what, expected, got):
    global bad
    good = expected == got
    print(("PASS" if good else "FAIL") + " %s: expected %s, got %s" % (what, expected, got))
    bad += 0 if good else 1
T = s["poincare"]["ballpass"]["period_s"]
Ts = s["poincare"]["shaft"]["period_s"]
want = {"ballpass": 4300 - 100 + 1,
        "shaft": math.floor(4300 * T / Ts) - math.ceil(100 * T / Ts) + 1}
for sec in ("ballpass", "shaft"):
    rows = list(csv.reader(open("%s/poincare_%s.csv" % (d, sec))))
    data = [[float(v) for v in r] for r in rows[1:]]
    check("poincare_%s.csv rows = independent count" % sec, want[sec], len(data))
    j = s["poincare"][sec]
    check("summary.json poincare.%s.count = independent count" % sec, want[sec], j["count"])
    check("summary.json poincare.%s.listed = min(count, 200)" % sec, min(want[sec], 200), j["listed"])
    check("summary.json poincare.%s: points listed = listed" % sec, j["listed"], len(j["points"]))
    # the listed points are the last rows of the CSV: the CSV prints %.17g (exact); cJSON
    # prints 15 digits when they read back within DBL_EPSILON, so compare to 1 ulp-ish
    last = data[len(data) - len(j["points"]):]
    worst = max(abs(a - b) / max(abs(a), abs(b), 1e-300)
                for pj, pc in zip(j["points"], last) for a, b in zip(pj, pc))
    check("summary.json poincare.%s points = the last CSV rows (rel diff <= 3e-16, DBL_EPSILON = 2.2e-16)" % sec, True,
          worst <= 3e-16)
    print("     worst relative difference JSON vs CSV: %.3g" % worst)
check("ballpass count exceeds the 4096-point window", True, want["ballpass"] > 4096)
sys.exit(1 if bad else 0)
PY
ok "poincare tables hold every point" $([ $? -eq 0 ] && echo 1 || echo 0)
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
