#!/usr/bin/env bash
# spall analyze --batch MANIFEST.csv --out DIR: every record's row of batch.csv / batch.json
# equals the single `spall analyze` run of that record (fault, confident, verdict, evidence,
# rpm), a confusion matrix counts labels x faults found, a failing record is a row with its
# error (exit 1), and a bad manifest is refused with MANIFEST:line before anything is written.
set -u
SPALL=$1
SRC=$2
. "$SRC/tests/cli/common.bash"
ORD=bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983
# two synthetic records: shaft harmonics in noise, one with 3.5848-order impacts (an outer race)
python3 - "$tmp" <<'PY'
import sys, math, random
d = sys.argv[1]; random.seed(11)
fs, n, f = 10000, 60000, 25.0
for name, imp in (("healthy", 0.0), ("outer", 4.0)):
    x = [0.0] * n
    T = fs / (3.5848 * f)
    k = 0
    while k * T < n - 200:
        i0 = int(k * T)
        for j in range(200):
            x[i0 + j] += imp * math.exp(-j / 25.0) * math.sin(2 * math.pi * 3000 * j / fs)
        k += 1
    with open("%s/%s.csv" % (d, name), "w") as o:
        o.write("t,acc\n")
        for i in range(n):
            v = x[i] + 0.5 * math.sin(2 * math.pi * f * i / fs) + random.gauss(0, 0.5)
            o.write("%.6f,%.6f\n" % (i / fs, v))
PY
printf 'file,channel,rpm,orders,label\nhealthy.csv,acc,1500,"%s",none\nouter.csv,acc,1500,"%s",bpfo\n' "$ORD" "$ORD" > "$tmp/man.csv"
DATA=${SPALL_SHARED_DIR:-$SRC/../shared}/data/cwru
if [ -d "$DATA" ]; then
  DATA=$(cd "$DATA" && pwd)
  printf 'file,channel,rpm,orders,label,fs,bearing\nhealthy.csv,acc,1500,"%s",none,,\nouter.csv,acc,1500,"%s",bpfo,,\n%s/CWRU_105_IR007_0HP.mat,,,,bpfi,12kHz,6205\n' "$ORD" "$ORD" "$DATA" > "$tmp/man.csv"
else
  echo "SKIP the CWRU row: no measured data at $DATA"
fi
"$SPALL" analyze --batch "$tmp/man.csv" --out "$tmp/b" --no-plots > "$tmp/out" 2> "$tmp/err"; rc=$?
if [ $rc -eq 0 ] && [ -f "$tmp/b/batch.csv" ] && [ -f "$tmp/b/batch.json" ] && [ -f "$tmp/b/confusion.csv" ]; then
  ok "batch ran: batch.csv, batch.json, confusion.csv"; else bad "batch: exit $rc: $(cat "$tmp/err")"; fi
# each row against the single run of the same record
python3 - "$tmp" "$SPALL" <<'PY' && ok "every batch row equals its single run" || bad "batch rows differ from the single runs"
import sys, json, subprocess, csv, os
tmp, spall = sys.argv[1], sys.argv[2]
b = json.load(open(tmp + "/b/batch.json"))
rows = list(csv.DictReader(open(tmp + "/man.csv")))
okay = len(rows) == len(b["table"])
for i, (r, t) in enumerate(zip(rows, b["table"])):
    path = r["file"] if r["file"].startswith("/") else os.path.join(tmp, r["file"])
    args = [spall, "analyze", path, "--out", "%s/single%d" % (tmp, i), "--no-plots", "--quiet"]
    for c, fl in (("channel", "--channel"), ("rpm", "--rpm"), ("orders", "--orders"), ("fs", "--fs"), ("bearing", "--bearing")):
        if r.get(c): args += [fl, r[c]]
    subprocess.run(args, check=True, stderr=subprocess.DEVNULL)
    s = json.load(open("%s/single%d/summary.json" % (tmp, i)))
    dg = s["analysis"]["diagnosis"]
    for key, want in (("fault", dg["fault"]), ("confident", dg.get("confident", False)), ("verdict", dg["verdict"]),
                      ("evidence", dg["evidence"]), ("rpm", s["input"]["rpm"]), ("bearing", s["bearing"])):
        got = t.get(key)
        same = got == want
        print("%s row %d %s: single %r, batch %r" % ("ok" if same else "DIFFERENT", i + 1, key, want, got))
        okay &= same
    c = list(csv.DictReader(open(tmp + "/b/batch.csv")))[i]
    okay &= c["fault"] == dg["fault"] and c["evidence"] == dg["evidence"]
sys.exit(0 if okay else 1)
PY
if grep -q '^bpfo,' "$tmp/b/confusion.csv" && grep -q '^none,' "$tmp/b/confusion.csv"; then
  ok "confusion matrix rows for the labels: $(tr '\n' ';' < "$tmp/b/confusion.csv")"; else bad "confusion: $(cat "$tmp/b/confusion.csv")"; fi
# a failing record: a row with its error, exit 1
printf 'file,channel,rpm,orders\nhealthy.csv,acc,1500,"%s"\nmissing.csv,acc,1500,"%s"\n' "$ORD" "$ORD" > "$tmp/man2.csv"
"$SPALL" analyze --batch "$tmp/man2.csv" --out "$tmp/b2" --no-plots --quiet > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 1 ] && grep -q '"status":[[:space:]]*"error"' "$tmp/b2/batch.json" && grep -q '"status":[[:space:]]*"ok"' "$tmp/b2/batch.json"; then
  ok "a missing record: its row has the error, the others run, exit 1"; else bad "missing record: exit $rc: $(cat "$tmp/err")"; fi
# bad manifests: MANIFEST:line, exit 2, nothing written
check_bad() { # name expected manifest-text
  printf '%b' "$3" > "$tmp/$1.csv"
  "$SPALL" analyze --batch "$tmp/$1.csv" --out "$tmp/o_$1" > /dev/null 2> "$tmp/err"; rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$2" "$tmp/err" && [ ! -e "$tmp/o_$1" ]; then ok "bad manifest $1: exit 2, '$2', nothing written";
  else bad "bad manifest $1: exit $rc: $(cat "$tmp/err")"; fi
}
check_bad column "column.csv:1: unknown column 'rmp'" 'file,rmp\na.csv,1500\n'
check_bad fs "fs.csv:3: fs: -5 is outside the valid range" 'file,fs\na.csv,12000\nb.csv,-5\n'
check_bad both "both.csv:2: give one of bearing, geometry and orders" 'file,bearing,geometry\na.csv,6205,"z=9,d=8mm,D=39mm"\n'
check_bad quote "quote.csv:2: an unterminated quote" 'file,geometry\na.csv,"z=9,d=8mm\n'
check_bad fields "fields.csv:2: 3 fields; the header has 2" 'file,rpm\na.csv,1500,3\n'
check_bad empty "no records" 'file,rpm\n'
"$SPALL" analyze "$tmp/healthy.csv" --batch "$tmp/man.csv" --out "$tmp/o_x" > /dev/null 2> "$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q 'give no INPUT' "$tmp/err"; then ok "--batch with an INPUT: usage error"; else bad "--batch + INPUT: exit $rc"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
