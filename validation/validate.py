#!/usr/bin/env python3
"""Reproduced results of docs/validation.md, run from their answer file and compared.

validation/claims.toml lists
  * [[run]]: one spall command (`args`, relative paths from the repository root, '@PATH'
    a path under $SPALL_SHARED_DIR, default ../shared; `--set` overrides in `set`),
    `slow = true` for runs kept out of the fast set, `requires` a path under the shared
    folder without which the run is skipped (measured data); or one ctest executable
    (`test`, found beside the spall binary, with `args`, e.g. ["--part", "NAME"]) whose
    printed values (tests/check.h CHECK_VALUE) the docs quote;
  * [[claim]]: one reproduced number or label of a run: `run` (the run's id) and `quantity`
    (a path into the run's summary.json, e.g. statistics.x.std or
    analysis.diagnosis.ranked[line=bsf2].harmonics[0].peak_hz; `[k]` indexes a list,
    `[key=value]` picks the list entry whose key has that value) with `scale` (multiplies
    it, e.g. 1e6 for um), or `expr` (a Python expression of the values of other claims,
    `v["id"]`), or `sweep` (a function of the run's sweep.csv, see sweep_spec), or
    `sweep_col` and `point` (a column of the run's sweep.csv at a point index) or `sweep_at`
    ('rpm=7900,direction=0': the row with these values; sweep_col = "motion" gives the
    label, period-N for a periodic point), or `script` and `key` (the entry `key` of
    validation/SCRIPT.py's quantities(out, ref) for the run's folder; `ref`: a run whose
    folder is passed as ref; the run needs `timeseries = true` when the script reads
    timeseries.csv), or `value` (the number a test prints as 'VALUE ID = V', for a run
    with `test`); `unit`; `paper` (the paper's value, as text) and
    `source` (figure/table/section of the seed); `pinned` (spall's value: a number, or the
    exact text of a label); `tol` (absolute) or `rtol` (relative) for numbers; `reason`
    where spall's value differs from the paper's.

    /usr/bin/python3 validation/validate.py [--spall build/spall] [--all] [--write-doc]
                                             [--only ID,...] [--keep DIR] [--update]
                                             [--claims FILE]

Without --all only the runs not marked slow are run (the fast set, the ctest entry
`cli_validate_fast` via tests/cli/validate_fast.sh). Every claim of a run that was run is
compared with its pinned value; a claim beyond its tolerance is named on stderr and the
exit status is 1 (2 when a run fails or the answer file is bad, 77 without tomllib).
--write-doc stores the values got in validation/results.json (keeping
those of claims not run now, e.g. the slow set after a fast run), writes the [[table]]
entries and rewrites the section between '<!-- claims:begin' and '<!-- claims:end -->' of
docs/validation.md from it, so no number in that section is typed by hand. --update prints
the claims.toml lines that would
pin the values got (a moved value is then re-pinned by hand, with its reason).

Hand-written text quotes a pinned value as '[ID = VALUE UNIT]' (README.md, docs/parts/*.md,
examples/*.ini); every run also checks each quote against claims.toml (to the digits
quoted), so a re-pinned value whose quotes were not updated fails too.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DOC = os.path.join(ROOT, "docs", "validation.md")
TABLES = []
RESULTS = os.path.join(HERE, "results.json")  # the values got by the last --write-doc run
BEGIN = "<!-- claims:begin (written by validation/validate.py from validation/claims.toml; do not edit) -->"
END = "<!-- claims:end -->"


def die(msg):
    """A bad answer file or table marker: the message on stderr, exit status 2."""
    print("validate.py: " + msg, file=sys.stderr)
    sys.exit(2)


def load_claims(path):
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        die("%s: %s" % (path, e))
    runs = {r["id"]: r for r in data.get("run", [])}
    claims = data.get("claim", [])
    global TABLES
    TABLES = data.get("table", [])
    ids = set()
    for c in claims:
        where = "%s: claim %s" % (path, c.get("id", "?"))
        for k in ("id", "what", "paper", "source", "pinned"):
            if k not in c:
                die("%s: missing key '%s'" % (where, k))
        if c["id"] in ids:
            die("%s: duplicate id" % where)
        ids.add(c["id"])
        kinds = [k for k in ("quantity", "expr", "sweep", "sweep_col", "script", "value") if k in c]
        if len(kinds) != 1:
            die("%s: give exactly one of quantity, expr, sweep, sweep_col, script, value" % where)
        if "value" in c and "test" not in runs.get(c.get("run"), {}):
            die("%s: a value claim needs a run with test = (a ctest executable)" % where)
        if "script" in c and not os.path.exists(os.path.join(HERE, c["script"] + ".py")):
            die("%s: no script validation/%s.py" % (where, c["script"]))
        if "expr" not in c and c.get("run") not in runs:
            die("%s: run '%s' is not a [[run]] id" % (where, c.get("run")))
        if isinstance(c["pinned"], (int, float)) and "tol" not in c and "rtol" not in c:
            die("%s: a numeric claim needs tol or rtol" % where)
        if "sweep" in c and sweep_spec(c["sweep"]) is None:
            die("%s: sweep quantity '%s' unknown (known: %s, count:LABEL[:LO:HI], "
                     "first:LABEL[:LO:HI], last:LABEL[:LO:HI])"
                     % (where, c["sweep"], ", ".join(sorted(SWEEP_QUANTITIES))))
    return runs, claims


def walk(d, path):
    """summary.json path: a.b[2].c[line=bsf2].d"""
    for part in re.findall(r"[^.\[\]]+|\[[^\]]*\]", path):
        if part.startswith("["):
            sel = part[1:-1]
            if "=" in sel:
                k, v = sel.split("=", 1)
                hit = [e for e in d if isinstance(e, dict) and str(e.get(k)) == v]
                if not hit:
                    raise KeyError("no entry with %s=%s" % (k, v))
                d = hit[0]
            else:
                d = d[int(sel)]
        else:
            d = d[part]
    return d


def sweep_rows(out):
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        return list(csv.DictReader(f))


def _col(rows, *names):
    for n in names:
        if rows and n in rows[0]:
            return n
    raise KeyError("sweep.csv has none of the columns %s (has %s)"
                   % (", ".join(names), ", ".join(rows[0].keys()) if rows else "none"))


def sweep_select(rows, at):
    """The sweep.csv row matching 'key=value,...'; the key rpm matches the speed column
    (rad/s) rounded to the rpm."""
    want = dict(kv.split("=", 1) for kv in at.split(","))
    hit = []
    for r in rows:
        ok = True
        for k, v in want.items():
            if k == "rpm":
                ok &= round(float(r[_col(rows, "operating_speed [rad/s]")]) * 60 / (2 * math.pi)) == int(v)
            else:
                ok &= r[_col(rows, k)] == v
        if ok:
            hit.append(r)
    if len(hit) != 1:
        raise KeyError("%d rows of sweep.csv match %s" % (len(hit), at))
    return hit[0]


def motion_label(out, row):
    """'period-N' for a periodic point, else the motion's name (summary.json motion_codes)."""
    codes = json.load(open(os.path.join(out, "summary.json")))["motion_codes"]
    name = codes[row["motion"]]
    return "period-%s" % row["period"] if name == "periodic" else name


def hysteresis(out, lo, hi):
    """(speed in rpm, RMS of x up, RMS of x down) at the speed in [lo, hi] rpm where the up
    (direction 0) and down (direction 1) branches of a continuation sweep differ most in the
    RMS of x."""
    rows = sweep_rows(out)
    sp = _col(rows, "operating_speed [rad/s]")
    up, down = {}, {}
    for r in rows:
        rpm = round(float(r[sp]) * 60 / (2 * math.pi))
        (up if r[_col(rows, "direction")] == "0" else down)[rpm] = float(r[_col(rows, "rms_x [m]")])
    both = [s for s in sorted(set(up) & set(down)) if lo <= s <= hi]
    if not both:
        raise KeyError("no speed in %g-%g rpm on both branches" % (lo, hi))
    s = max(both, key=lambda s: abs(up[s] - down[s]))
    return s, up[s], down[s]


SWEEP_QUANTITIES = {
    "hysteresis_speed_3000_6000rpm": lambda out: hysteresis(out, 3000, 6000)[0],
    "hysteresis_rms_up_3000_6000rpm_um": lambda out: hysteresis(out, 3000, 6000)[1] * 1e6,
    "hysteresis_rms_down_3000_6000rpm_um": lambda out: hysteresis(out, 3000, 6000)[2] * 1e6,
}


SHARED = os.environ.get("SPALL_SHARED_DIR", os.path.join(ROOT, "..", "shared"))


def sweep_spec(spec):
    """The function of sweep.csv a `sweep` string names: one of SWEEP_QUANTITIES, or
    count:LABEL[:LO:HI] (points with that motion label, speeds LO-HI rpm), first:LABEL[:LO:HI]
    / last:LABEL[:LO:HI] (the lowest / highest such speed, rpm); LABEL is a motion name
    (chaotic, quasi-periodic, ...), periodic (any period) or period-N; direction 0 only
    (the up sweep of a continuation)."""
    if spec in SWEEP_QUANTITIES:
        return SWEEP_QUANTITIES[spec]
    part = spec.split(":")
    if part[0] not in ("count", "first", "last") or len(part) not in (2, 4):
        return None
    lo, hi = (float(part[2]), float(part[3])) if len(part) == 4 else (-1e300, 1e300)

    def f(out):
        rows = sweep_rows(out)
        sp = _col(rows, "operating_speed [rad/s]")
        hit = []
        for r in rows:
            if r.get("direction", "0") != "0":
                continue
            rpm = round(float(r[sp]) * 60 / (2 * math.pi))
            lab = motion_label(out, r)
            if lo <= rpm <= hi and (lab == part[1] or (part[1] == "periodic" and lab.startswith("period-"))):
                hit.append(rpm)
        if part[0] == "count":
            return float(len(hit))
        if not hit:
            raise KeyError("no point labelled %s" % part[1])
        return float(min(hit) if part[0] == "first" else max(hit))
    return f


def run_test(spall, run, out):
    """A [[run]] with test = NAME: the test executable NAME beside the spall binary (the build
    folder), with args; its stdout kept as out/test.out for the claims with value = ID (its
    'VALUE ID = V' lines, tests/check.h CHECK_VALUE). A test that fails its own checks fails
    the run."""
    exe = os.path.join(os.path.dirname(os.path.abspath(spall)), run["test"])
    if not os.access(exe, os.X_OK):
        return None, 0.0, "no test executable %s (build it: cmake --build build)" % exe
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    p = subprocess.run([exe] + list(run.get("args", [])), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, cwd=out)
    dt = time.time() - t0
    with open(os.path.join(out, "test.out"), "w") as f:
        f.write(p.stdout)
    if p.returncode != 0:
        fails = [l for l in p.stdout.splitlines() if l.startswith("FAIL")]
        return None, dt, "exit %d: %s" % (p.returncode, "; ".join(fails[:3]) or p.stderr.strip()[-400:])
    return out, dt, None


def test_values(out):
    vals = {}
    for line in open(os.path.join(out, "test.out")):
        m = re.match(r"VALUE (\S+) = (\S+)", line)
        if m:
            vals[m.group(1)] = float(m.group(2))
    return vals


def run_one(spall, run, tmp):
    out = os.path.join(tmp, run["id"])
    if "test" in run:
        return run_test(spall, run, out)
    args = list(run["args"])
    cmd = [spall, args[0]]
    for a in args[1:]:
        if a.startswith("@"):  # measured data: $SPALL_SHARED_DIR (default ../shared)/...
            a = os.path.join(SHARED, a[1:])
        cmd.append(os.path.join(ROOT, a) if a.startswith(("examples/", "validation/")) else a)
    for s in run.get("set", []):
        cmd += ["--set", s]
    cmd += ["--out", out, "--force", "--no-plots", "--quiet"]
    if args[0] == "simulate" and not run.get("timeseries", False):
        cmd += ["--set", "output.timeseries=false"]
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    dt = time.time() - t0
    if p.returncode != 0:
        return None, dt, "exit %d: %s" % (p.returncode, p.stderr.strip()[-400:])
    return out, dt, None


def fmt(x):
    if isinstance(x, str):
        return x
    if x == 0:
        return "0"
    a = abs(x)
    if float(x).is_integer() and a < 1e9:
        return "%d" % x
    if a >= 1e7 or a < 1e-3:
        return "%.4g" % x
    return "%.5g" % x if a < 1000 else "%.1f" % x


def compare(c, got):
    p = c["pinned"]
    if isinstance(p, str):
        return got == p, "exact"
    tol = c["tol"] if "tol" in c else c["rtol"] * abs(p)
    ok = isinstance(got, (int, float)) and math.isfinite(got) and abs(got - p) <= tol
    return ok, ("±%s" % fmt(c["tol"]) if "tol" in c else "±%g %%" % (100 * c["rtol"]))


def tol_text(c):
    if isinstance(c["pinned"], str):
        return "exact"
    return "±%s" % fmt(c["tol"]) if "tol" in c else "±%g %%" % (100 * c["rtol"])


QUOTE = re.compile(r"\[([a-z][a-z0-9.]*-[a-z0-9.-]*[a-z0-9]) = (-?\d+(?:\.\d+)?(?:e-?\d+)?)")


def check_quotes(claims):
    """Hand-written text quotes a claim as '[ID = VALUE ...]' (docs/parts/*.md, examples/*.ini,
    README.md): each quote must name a claim and agree with its pinned value to the digits
    quoted (half a unit of the last digit, or the claim's tolerance if larger). Returns the
    list of disagreements."""
    byid = {c["id"]: c for c in claims}
    files = [os.path.join(ROOT, "README.md")]
    for d, ext in (("docs/parts", ".md"), ("examples", ".ini")):
        files += sorted(os.path.join(ROOT, d, n) for n in os.listdir(os.path.join(ROOT, d))
                        if n.endswith(ext))
    bad, n = [], 0
    for f in files:
        for ln, line in enumerate(open(f, encoding="utf-8"), 1):
            for m in QUOTE.finditer(line):
                cid, txt = m.group(1), m.group(2)
                where = "%s:%d" % (os.path.relpath(f, ROOT), ln)
                n += 1
                if cid not in byid:
                    bad.append("%s: quotes '%s', which is not a claim of claims.toml" % (where, cid))
                    continue
                c = byid[cid]
                p = c["pinned"]
                if isinstance(p, str):
                    continue
                mant = txt.split("e")[0]
                dec = len(mant.split(".")[1]) if "." in mant else 0
                exp = int(txt.split("e")[1]) if "e" in txt else 0
                half = 0.5 * 10.0 ** (exp - dec)
                tol = c["tol"] if "tol" in c else c["rtol"] * abs(p)
                if abs(float(txt) - p) > max(half, tol):
                    bad.append("%s: quotes %s = %s, the pinned value is %s" % (where, cid, txt, fmt(p)))
    return n, bad


def write_tables(tables, claims, got):
    """[[table]] of claims.toml: a table in a hand-written file (docs/parts/*.md), between
    '<!-- claims-table ID begin ... -->' and '<!-- claims-table ID end -->'; a cell that
    is a claim id becomes the claim's value (t["digits"] significant digits, default 3),
    other cells are kept."""
    byid = {c["id"]: c for c in claims}
    for t in tables:
        path = os.path.join(ROOT, t["file"])
        text = open(path, encoding="utf-8").read()
        b = "<!-- claims-table %s begin (written by validation/validate.py; do not edit) -->" % t["id"]
        e = "<!-- claims-table %s end -->" % t["id"]
        if b not in text or e not in text:
            die("%s: no markers for table %s (%s ... %s)" % (t["file"], t["id"], b, e))
        g = "%%.%dg" % t.get("digits", 3)
        cell = lambda x: ((g % got[x]) if x in got else byid[x]["pinned"] if not isinstance(
            byid[x]["pinned"], float) else g % byid[x]["pinned"]) if x in byid else x
        lines = [b, "| " + " | ".join(t["header"]) + " |", "|" + "---|" * len(t["header"])]
        for r in t["rows"]:
            lines.append("| " + " | ".join(str(cell(x)) for x in r) + " |")
        lines.append(e)
        pre, rest = text.split(b, 1)
        text = pre + "\n".join(lines) + rest.split(e, 1)[1]
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        print("wrote table %s in %s" % (t["id"], t["file"]))


def claim_set(c, runs, byid):
    """'slow' when the claim's run (or a run behind its expression) is slow, else 'fast'."""
    if "expr" in c:
        deps = re.findall(r'v\["([^"]+)"\]', c["expr"])
        return "slow" if any(claim_set(byid[d], runs, byid) == "slow" for d in deps) else "fast"
    return "slow" if runs[c["run"]].get("slow", False) else "fast"


def write_doc(claims, runs, got, status):
    lines = [BEGIN, "",
             "Each row: `scripts/validate.sh --all` ran the case of validation/claims.toml and "
             "read the quantity; *pinned* is the value the file expects, *tolerance* how far "
             "it may move before the check fails; *set* fast: also run by ctest "
             "(`cli_validate_fast`), slow: by `scripts/validate.sh --all` only. Reasons for differences from the paper are in "
             "the file and below the table.", "",
             "| claim | paper (source) | spall | pinned | tolerance | set | status |",
             "|---|---|---|---|---|---|---|"]
    byid = {c["id"]: c for c in claims}
    notes = []
    for c in claims:
        u = (" " + c["unit"]) if c.get("unit") else ""
        g = got.get(c["id"])
        gtxt = (fmt(g) + u) if g is not None else "—"
        lines.append("| `%s`: %s | %s (%s) | %s | %s | %s | %s | %s |" % (
            c["id"], c["what"], c["paper"], c["source"], gtxt, fmt(c["pinned"]) + u,
            tol_text(c), claim_set(c, runs, byid), status.get(c["id"], "not run")))
        if c.get("reason"):
            notes.append("- `%s`: %s" % (c["id"], c["reason"]))
    if notes:
        lines += ["", "Where spall and the paper differ:", ""] + notes
    lines += ["", END]
    text = open(DOC, encoding="utf-8").read()
    block = "\n".join(lines)
    if BEGIN in text:
        pre, rest = text.split(BEGIN, 1)
        post = rest.split(END, 1)[1]
        text = pre + block + post
    else:
        text = text.rstrip("\n") + "\n\n## Reproduced results (generated)\n\n" + block + "\n"
    with open(DOC, "w", encoding="utf-8") as f:
        f.write(text)
    print("wrote", DOC)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--spall", default=os.path.join(ROOT, "build", "spall"))
    ap.add_argument("--claims", default=os.path.join(HERE, "claims.toml"))
    ap.add_argument("--all", action="store_true", help="also the slow runs")
    ap.add_argument("--only", help="comma-separated run ids")
    ap.add_argument("--write-doc", action="store_true")
    ap.add_argument("--update", action="store_true", help="print pinned = lines for the values got")
    ap.add_argument("--keep", help="keep the run folders in this directory")
    a = ap.parse_args()
    if tomllib is None:
        print("validate.py: needs Python >= 3.11 (tomllib)", file=sys.stderr)
        return 77
    if not os.access(a.spall, os.X_OK):
        print("validate.py: %s is not an executable (--spall)" % a.spall, file=sys.stderr)
        return 2
    runs, claims = load_claims(a.claims)
    only = set(a.only.split(",")) if a.only else None
    todo = [r for r in runs.values()
            if (a.all or not r.get("slow", False)) and (only is None or r["id"] in only)]
    tmp = a.keep or tempfile.mkdtemp(prefix="spall-validate-")
    os.makedirs(tmp, exist_ok=True)
    outs, failed = {}, []
    for r in todo:
        if "requires" in r and not os.path.exists(os.path.join(SHARED, r["requires"])):
            print("run %-28s skipped: no %s" % (r["id"], os.path.join(SHARED, r["requires"])))
            continue
        out, dt, err = run_one(a.spall, r, tmp)
        print("run %-28s %6.1f s%s" % (r["id"], dt, "" if err is None else "  FAILED " + err))
        if err:
            failed.append(r["id"])
        else:
            outs[r["id"]] = out
    got, status, moved = {}, {}, []
    summaries, scripted = {}, {}
    for c in claims:
        try:
            if "expr" in c:
                deps = re.findall(r'v\["([^"]+)"\]', c["expr"])
                if not all(d in got for d in deps):
                    continue
                val = eval(c["expr"], {"__builtins__": {}, "abs": abs, "max": max, "min": min},
                           {"v": got})
            else:
                if c["run"] not in outs:
                    continue
                out = outs[c["run"]]
                if "value" in c:
                    if out not in scripted:
                        scripted[out] = test_values(out)
                    val = scripted[out][c["value"]] * c.get("scale", 1.0)
                elif "script" in c:
                    key = (c["run"], c["script"], c.get("ref"))
                    if key not in scripted:
                        sys.path.insert(0, HERE)
                        mod = __import__(c["script"])
                        scripted[key] = mod.quantities(out, outs[c["ref"]] if "ref" in c else None)
                    val = float(scripted[key][c["key"]]) * c.get("scale", 1.0)
                elif "sweep" in c:
                    val = sweep_spec(c["sweep"])(out)
                elif "sweep_col" in c:
                    rows = sweep_rows(out)
                    row = sweep_select(rows, c["sweep_at"]) if "sweep_at" in c else rows[c["point"]]
                    if c["sweep_col"] == "motion":
                        val = motion_label(out, row)
                    else:
                        val = float(row[_col(rows, c["sweep_col"])]) * c.get("scale", 1.0)
                else:
                    if out not in summaries:
                        summaries[out] = json.load(open(os.path.join(out, "summary.json")))
                    val = walk(summaries[out], c["quantity"])
                    if not isinstance(val, str):
                        val = float(val) * c.get("scale", 1.0)
        except (KeyError, IndexError, ValueError, TypeError, ZeroDivisionError) as e:
            moved.append("%s: quantity not found (%s: %s)" % (c["id"], type(e).__name__, e))
            status[c["id"]] = "**error**"
            continue
        got[c["id"]] = val
        ok, tol = compare(c, val)
        status[c["id"]] = "pass" if ok else "**moved**"
        print("%s %s: expected %s (%s), got %s" % ("PASS" if ok else "FAIL", c["id"],
                                                fmt(c["pinned"]), tol, fmt(val)))
        if a.update:
            print('%s: pinned = %s' % (c["id"], json.dumps(val if isinstance(val, str) else float("%.6g" % val))))
        if not ok:
            moved.append("%s (%s): got %s, pinned %s, tolerance %s" % (
                c["id"], c["what"], fmt(val), fmt(c["pinned"]), tol))
    checked = sum(1 for s in status.values() if s == "pass")
    print("%d claims checked, %d pass, %d moved or missing, %d runs failed"
          % (len(status), checked, len(moved), len(failed)))
    for m in moved:
        print("validate: claim moved beyond its tolerance: " + m, file=sys.stderr)
    for f in failed:
        print("validate: run %s failed" % f, file=sys.stderr)
    nq, badq = check_quotes(claims)
    print("%d quotes of claims in README.md, docs/parts/*.md, examples/*.ini; %d disagree"
          % (nq, len(badq)))
    for b in badq:
        print("validate: " + b, file=sys.stderr)
    if a.write_doc:
        # results of earlier runs (e.g. the slow set) are kept for the claims not run now
        res = {}
        if os.path.exists(RESULTS):
            res = json.load(open(RESULTS))
        for cid in status:
            res[cid] = {"got": got.get(cid), "status": status[cid]}
        known = {c["id"] for c in claims}
        res = {k: v for k, v in sorted(res.items()) if k in known}
        with open(RESULTS, "w") as f:
            json.dump(res, f, indent=1, sort_keys=True)
            f.write("\n")
        allgot = {k: v["got"] for k, v in res.items() if v["got"] is not None}
        write_tables(TABLES, claims, allgot)
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "merge-doc-parts.py")],
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        write_doc(claims, runs, allgot, {k: v["status"] for k, v in res.items()})
    if not a.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    if failed:
        return 2
    return 1 if moved or badq else 0


if __name__ == "__main__":
    sys.exit(main())
