#!/usr/bin/env bash
# Every result kind's summary.json (simulate, analyze, size, sweep) carries spall_version and
# schema and validates against its JSON Schema in docs/schema/ (python3-jsonschema); a
# summary with a required key removed or mistyped is rejected (the check can fail).
# Exit 77 (SKIP) when no python3 with jsonschema is installed.
set -u
SPALL=$1
SRC=$2
PY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import jsonschema" 2>/dev/null; then PY=$p; break; fi
done
if [ -z "$PY" ]; then echo "SKIP: no python3 with the jsonschema module (Debian: python3-jsonschema)"; exit 77; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
SHORT=(--set solver.periods=60 --set solver.transient_periods=40 --no-plots --quiet)
"$SPALL" simulate "${SHORT[@]}" --out "$tmp/sim" || { echo "FAIL simulate"; exit 1; }
"$SPALL" simulate "$SRC/examples/housing_outer.ini" --set solver.duration=0.25s --set solver.transient=0.05s --no-plots --quiet --out "$tmp/housing" \
  || { echo "FAIL simulate housing_outer"; exit 1; }
"$SPALL" analyze "$tmp/sim/timeseries.csv" --channel x --bearing 6002 --rpm 12000 --no-plots --quiet --out "$tmp/ana" \
  || { echo "FAIL analyze"; exit 1; }
"$SPALL" size "$tmp/housing/sensor.csv" --channel a_sensor --bearing 6205-2rs-jem --rpm 1797 --no-plots --quiet --out "$tmp/size" \
  || { echo "FAIL size"; exit 1; }
"$SPALL" sweep --param operating.speed=11000rpm:12000rpm:1000rpm "${SHORT[@]}" --threads 1 --out "$tmp/sw" \
  || { echo "FAIL sweep"; exit 1; }
"$PY" - "$SRC/docs/schema" "$tmp" "$($SPALL --version)" <<'PY'
import copy, json, sys
import jsonschema
sdir, tmp, version = sys.argv[1], sys.argv[2], sys.argv[3].split()[-1]
fail = 0
cases = [("simulate", "sim"), ("simulate", "housing"), ("analyze", "ana"), ("size", "size"), ("sweep", "sw")]
for kind, folder in cases:
    schema = json.load(open(f"{sdir}/{kind}.schema.json"))
    jsonschema.Draft7Validator.check_schema(schema)
    v = jsonschema.Draft7Validator(schema)
    doc = json.load(open(f"{tmp}/{folder}/summary.json"))
    errs = [e.message for e in v.iter_errors(doc)]
    ok = not errs and doc.get("spall_version") == version and doc.get("schema") == 1
    print(("PASS" if ok else "FAIL"), f"{folder}/summary.json valid against {kind}.schema.json,"
          f" spall_version expected {version} got {doc.get('spall_version')}, schema expected 1 got {doc.get('schema')}",
          "; ".join(errs[:3]))
    fail += not ok
    # mutations that must be rejected
    for what, mutate in [("without 'schema'", lambda d: d.pop("schema")),
                         ("with spall_result of another kind", lambda d: d.__setitem__("spall_result", "other")),
                         ("with 'partial' a string", lambda d: d.__setitem__("partial", "no"))]:
        bad = copy.deepcopy(doc)
        mutate(bad)
        rejected = not v.is_valid(bad)
        print(("PASS" if rejected else "FAIL"), f"{folder}/summary.json {what} is rejected")
        fail += not rejected
sys.exit(1 if fail else 0)
PY
