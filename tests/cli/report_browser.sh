#!/usr/bin/env bash
# The interactive report in a real browser (issue 25): the report.html of the default run
# and of a small speed sweep, opened from disk in headless Chromium with the network off and
# driven through the DevTools protocol by report_browser.py (mouse drags, wheel,
# double-click, readout, harmonic cursor, log toggle, a click on a bifurcation point, pan
# timings of 2^20 points). The page must stay self-contained and small.
# Exit 77 (ctest SKIP) when Chromium or python3 is missing.
set -u
SPALL=$1
SRC=$2
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ] || ! command -v python3 > /dev/null; then
  echo "SKIP interactive report in headless Chromium: chromium or python3 not installed (scripts/install-deps.sh installs both)"
  exit 77
fi
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { if [ "$2" = "1" ]; then echo "PASS $1"; pass=$((pass+1)); else echo "FAIL $1 ${3:-}"; fail=$((fail+1)); fi; }
"$SPALL" simulate --out "$tmp/r" --quiet; rc=$?
ok "default run (exit $rc)" $([ $rc -eq 0 ] && echo 1 || echo 0)
size=$(stat -c %s "$tmp/r/report.html" 2>/dev/null || echo 0)
# chosen bound: "a few MB" for the default run (7 interactive plots, float32 base64)
ok "report.html of the default run: $size bytes < 4000000" $([ "$size" -gt 0 ] && [ "$size" -lt 4000000 ] && echo 1 || echo 0)
ok "no src= or href= to http(s) in the page" $(grep -qiE '(src|href)="?https?:' "$tmp/r/report.html" && echo 0 || echo 1)
ok "the page carries uPlot's MIT licence" $(grep -q 'Copyright (c) 2022 Leon Sorokin' "$tmp/r/report.html" && echo 1 || echo 0)
ok "the static figures stay (<img> per figure)" $([ "$(grep -c '<img ' "$tmp/r/report.html")" -ge 8 ] && echo 1 || echo 0)
python3 "$SRC/tests/cli/report_browser.py" "$CHROMIUM" "$tmp/r/report.html" "$tmp/r/summary.json" --perf; rc=$?
ok "browser checks of the default run's report (exit $rc)" $([ $rc -eq 0 ] && echo 1 || echo 0)
"$SPALL" sweep --param operating.speed=8000rpm:9000rpm:100rpm --set solver.periods=60 \
  --set solver.transient_periods=30 --out "$tmp/sw" --quiet; rc=$?
ok "small speed sweep (exit $rc)" $([ $rc -eq 0 ] && echo 1 || echo 0)
python3 "$SRC/tests/cli/report_browser.py" "$CHROMIUM" "$tmp/sw/report.html" "$tmp/sw/summary.json" --sweep; rc=$?
ok "browser checks of the sweep's report (exit $rc)" $([ $rc -eq 0 ] && echo 1 || echo 0)
# --no-js: the same folder re-rendered with static figures only
"$SPALL" plot "$tmp/r" --no-js > /dev/null; rc=$?
nsize=$(stat -c %s "$tmp/r/report.html" 2>/dev/null || echo 0)
ok "spall plot --no-js (exit $rc): no uPlot, no plot data, $nsize bytes < 100000" $([ $rc -eq 0 ] && \
  ! grep -q -e 'uPlot' -e 'application/json' "$tmp/r/report.html" && [ "$nsize" -lt 100000 ] && echo 1 || echo 0)
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
