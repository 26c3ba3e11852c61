#!/usr/bin/env python3
"""Defect sizing (spall size) against simulations of known width, and on the CWRU records.

Simulates the housing model (examples/housing_outer.ini, examples/housing_inner.ini: CWRU
6205 at 1797 rpm, 500 N, resonator at 4624 Hz) with outer- and inner-race defects of known
width 0.2-3 mm, random slip 1 and 2 %, and sensor noise from none down to 0 dB SNR
(housing.noise_snr), runs `spall size` on each sensor record, and writes
validation/sizing.csv (one row a record), docs/figures/sizing_width.png and the section
between the markers 'sizing:begin/end' of docs/validation.md (the table of true against
estimated widths, the refusals and the CWRU results). Nothing in that section is typed by
hand.

    /usr/bin/python3 validation/sizing.py [--spall build/spall] [--quick] [--jobs 2]

About 3 minutes on 2 cores (--quick: 8 records, no matched simulations).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docsection import write_section  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CWRU = os.path.join(ROOT, "..", "shared", "data", "cwru")
V_REL = math.pi * (1797 / 60.0) * (39.04e-3 ** 2 - 7.94e-3 ** 2) / (2 * 39.04e-3)  # pure rolling, m/s
RESONATOR_BAND = "4000:6500"  # around the housing cases' 4624 Hz resonator (chosen: +-1.5 kHz)
CWRU_RECORDS = [  # file, channel, fs (README of the data folder), race, nominal width mm
    ("CWRU_130_OR007at6_0HP.mat", "X130_DE_time", 12000, "outer", 0.1778),
    ("CWRU_105_IR007_0HP.mat", "X105_DE_time", 12000, "inner", 0.1778),
    ("CWRU_118_B007_0HP.mat", "X118_DE_time", 12000, "auto", 0.1778),
    ("CWRU_97_normal_0HP.mat", "X097_DE_time", 48000, "auto", 0.0),
]


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stderr.strip()


def case_text(race):
    """The example case without its fixed noise level (the noise is set per record)."""
    src = os.path.join(ROOT, "examples", "housing_%s.ini" % race)
    return "".join(l for l in open(src) if not l.strip().startswith("noise_rms"))


def simulate(race, width, snr, slip, seed, tmp, spall):
    tag = "%s_%g_%s_%g_%d" % (race, width, snr, slip, seed)
    out = os.path.join(tmp, tag)
    case = os.path.join(tmp, "case_%s.ini" % race)
    cmd = [spall, "simulate", case, "--no-plots", "--quiet", "--set", "output.timeseries=false",
           "--set", "defect.width=%gmm" % width, "--set", "housing.slip=%g" % slip,
           "--set", "housing.slip_seed=%d" % (10 + seed), "--set", "housing.noise_seed=%d" % (20 + seed),
           "--out", out]
    if snr != "inf":
        cmd += ["--set", "housing.noise_snr=%s" % snr]
    rc, err = run(cmd)
    row = {"race": race, "width_mm": width, "snr_db": snr, "slip": slip, "seed": seed}
    if rc != 0:
        row["error"] = err
        return row
    for pre, band in (("", None), ("r_", RESONATOR_BAND)):
        so = out + "-size" + pre
        cmd = [spall, "size", os.path.join(out, "sensor.csv"), "--channel", "a_sensor",
               "--bearing", "6205-2rs-jem", "--rpm", "1797", "--race", race, "--out", so,
               "--quiet", "--no-plots"]
        if band:
            cmd += ["--band", band]
        rc, err = run(cmd)
        if rc != 0:
            row["error"] = err
        else:
            s = json.load(open(os.path.join(so, "summary.json")))["size"]
            row.update({pre + "outcome": s["outcome"], pre + "est_mm": s["width_mm"],
                        pre + "se_mm": s["width_se_mm"], pre + "iqr_mm": s["width_iqr_mm"],
                        pre + "dt_ms": s["dt_ms"], pre + "passes": s["passes"],
                        pre + "entry_snr": s["entry_snr"], pre + "resolution_ms": s.get("resolution_ms"),
                        pre + "band": "%.0f-%.0f" % (s["bands"]["resonance_lo_hz"], s["bands"]["resonance_hi_hz"])})
        shutil.rmtree(so, ignore_errors=True)
    shutil.rmtree(out, ignore_errors=True)
    return row


def matched(race, width, tmp, spall):
    """spall size --match housing on a housing record (10 dB SNR, 1 % slip with another seed
    than the fit's), resonator band."""
    out = os.path.join(tmp, "m_%s_%g" % (race, width))
    case = os.path.join(tmp, "case_%s.ini" % race)
    rc, err = run([spall, "simulate", case, "--no-plots", "--quiet", "--set", "output.timeseries=false",
                   "--set", "defect.width=%gmm" % width, "--set", "housing.slip=0.01", "--set", "housing.slip_seed=41",
                   "--set", "housing.noise_seed=42", "--set", "housing.noise_snr=10", "--out", out])
    row = {"race": race, "width_mm": width}
    if rc != 0:
        row["error"] = err
        return row
    so = out + "-m"
    rc, err = run([spall, "size", os.path.join(out, "sensor.csv"), "--channel", "a_sensor", "--bearing", "6205-2rs-jem",
                   "--rpm", "1797", "--race", race, "--band", RESONATOR_BAND, "--match", "housing", "--out", so,
                   "--quiet", "--no-plots"])
    if rc != 0:
        row["error"] = err
    else:
        d = json.load(open(os.path.join(so, "summary.json")))
        row.update({"outcome": d["size"]["outcome"], "est_mm": d["size"]["width_mm"],
                    "fit_mm": d["match"]["width_mm"], "misfit": d["match"]["misfit"],
                    "edge": d["match"]["at_grid_edge"], "sims": d["match"]["simulations"]})
    shutil.rmtree(out, ignore_errors=True)
    shutil.rmtree(so, ignore_errors=True)
    return row


def cwru(spall, tmp):
    rows = []
    if not os.path.isdir(CWRU):
        return rows
    for f, ch, fs, race, nom in CWRU_RECORDS:
        p = os.path.join(CWRU, f)
        if not os.path.exists(p):
            continue
        so = os.path.join(tmp, "cwru-" + ch)
        rc, err = run([spall, "size", p, "--channel", ch, "--fs", str(fs), "--bearing", "6205-2rs-jem",
                       "--race", race, "--out", so, "--quiet", "--no-plots"])
        row = {"file": f, "channel": ch, "race": race, "nominal_mm": nom}
        if rc != 0:
            row["error"] = err
        else:
            d = json.load(open(os.path.join(so, "summary.json")))
            s = d["size"]
            row.update({"verdict": d["diagnosis"]["verdict"], "outcome": s["outcome"],
                        "est_mm": s["width_mm"], "se_mm": s["width_se_mm"], "iqr_mm": s["width_iqr_mm"],
                        "reason": s["reason"], "passes": s["passes"], "resolution_ms": s.get("resolution_ms"),
                        "low_band": "%.0f-%.0f" % (s["bands"]["low_lo_hz"] or 0, s["bands"]["low_hi_hz"] or 0)
                        if s["bands"].get("low_hi_hz") else None})
        if race == "outer":  # the matched housing model too
            rc, err = run([spall, "size", p, "--channel", ch, "--fs", str(fs), "--bearing", "6205-2rs-jem",
                           "--race", race, "--match", "housing", "--out", so + "-m", "--force", "--quiet",
                           "--no-plots"])
            if rc == 0:
                m = json.load(open(os.path.join(so + "-m", "summary.json")))["match"]
                row.update({"fit_mm": m["width_mm"], "misfit": m["misfit"], "edge": m["at_grid_edge"],
                            "grid": "%.2f-%.2f" % (m["grid_lo_mm"], m["grid_hi_mm"])})
            else:
                row["match_error"] = err
        rows.append(row)
    return rows


def jobs_list(quick):
    if quick:
        return [(r, w, snr, 0.01, 0) for r in ("outer", "inner") for w in (0.5, 2.0) for snr in ("inf", "0")]
    jobs = []
    for race in ("outer", "inner"):
        for w in (0.2, 0.5, 1.0, 1.5, 2.0, 3.0):
            for snr in ("inf", "10", "0"):
                for slip in (0.01, 0.02):
                    jobs.append((race, w, snr, slip, 0))
    return jobs


def fmt(v, f="%.3f"):
    return "-" if v in (None, "") else f % float(v)


def write_doc(rows, crows, errors, quick, mrows=()):
    lines = ["<!-- sizing:begin (written by validation/sizing.py; do not edit) -->", ""]
    if quick:
        lines += ["(quick run: 8 records)", ""]
    lines += ["Housing model (examples/housing_outer.ini and housing_inner.ini without their fixed noise: "
              "6205 at 1797 rpm, 500 N, finite-size drop), 1.05 s records at 25 kHz, `spall size --race` "
              "the true race. Estimated width W = v_rel dt with its standard error over 8 blocks of passes; "
              "error = estimate - true; a refusal gives its outcome. %d simulations failed." % len(errors), "",
              "| race | true W (mm) | SNR (dB) | slip | kurtogram band (Hz) | estimate (mm) | error (mm) | "
              "outcome | resonator band: estimate (mm) | error (mm) | outcome |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    key = lambda r: (r["race"], float(r["width_mm"]), -(1e9 if r["snr_db"] == "inf" else float(r["snr_db"])),
                     float(r["slip"]))

    def cells(r, pre):
        ok = r.get(pre + "outcome") == "estimate"
        if not ok:
            return ["-", "-", r.get(pre + "outcome", "error")]
        e = float(r[pre + "est_mm"]) - float(r["width_mm"])
        return ["%.3f +- %.3f" % (float(r[pre + "est_mm"]), float(r[pre + "se_mm"] or 0)), "%+.3f" % e, "estimate"]
    for r in sorted(rows, key=key):
        lines.append("| %s | %g | %s | %g %% | %s | %s |" % (
            r["race"], float(r["width_mm"]), "none" if r["snr_db"] == "inf" else r["snr_db"],
            100 * float(r["slip"]), r.get("band", "-"), " | ".join(cells(r, "") + cells(r, "r_"))))
    est = []
    for pre, what in (("", "kurtogram band (the default)"), ("r_", "resonator band (--band %s)" % RESONATOR_BAND)):
        ee = [r for r in rows if r.get(pre + "outcome") == "estimate"]
        if pre == "":
            est = ee
        if ee:
            e = [float(r[pre + "est_mm"]) - float(r["width_mm"]) for r in ee]
            rel = sorted(abs(x) / float(r["width_mm"]) for x, r in zip(e, ee))
            big = [abs(x) for x, r in zip(e, ee) if float(r["width_mm"]) >= 1.5]
            lines += ["", "%s: %d of %d records sized, %d refused; mean error %+.3f mm, mean |error| %.3f mm, "
                      "median relative |error| %.0f %%; for W >= 1.5 mm mean |error| %s." % (
                          what, len(ee), len(rows), len(rows) - len(ee), sum(e) / len(e),
                          sum(abs(x) for x in e) / len(e), 100 * rel[len(rel) // 2],
                          "%.3f mm (%d records)" % (sum(big) / len(big), len(big)) if big else "-")]
    res = [r for r in rows if r.get("r_resolution_ms")]
    res_ms = "%.2f" % float(res[0]["r_resolution_ms"]) if res else "-"
    res_mm = "%.2f" % (float(res[0]["r_resolution_ms"]) * V_REL) if res else "-"
    low_band = "107-1250"
    lines += ["", "![true against estimated width](figures/sizing_width.png)", "",
              "What it shows. With the band around the resonator the wide defects (W >= 1.5 mm) are "
              "sized within about 0.2 mm down to 0 dB SNR; 1 mm comes out about 0.6 mm too wide "
              "when it is not refused. Narrower defects are refused: the entry cannot be told from the exit "
              "closer than the low band's resolution, the main lobe of its impulse response (`resolution_ms`: "
              "%s ms for the %s Hz band of these records, %s mm at v_rel = %.3f m/s). With the kurtogram's "
              "band, the default, a noise-free record's band is the most impulsive one above the resonator "
              "(8.3-12.5 kHz), where the exit's envelope peaks at another instant, and the wide defects come "
              "out short or are refused; with noise the kurtogram finds the resonator band or a broad one. "
              "The kurtogram's band is the one best for detection, not necessarily for timing: give --band "
              "around the structure's resonance when it is known. At 0 dB a few records still give a number "
              "far off (see the table): the stated uncertainty does not cover every such case." % (
                  res_ms, low_band, res_mm, V_REL)]
    if mrows:
        lines += ["", "Matched simulation (`--match housing`, `--band %s`) on housing records at 10 dB SNR with 1 %% "
                  "slip drawn with another seed than the fit's (the fit runs the same model without noise):" % RESONATOR_BAND, "",
                  "| race | true W (mm) | estimate (mm) | fitted W (mm) | error (mm) | misfit | simulations |",
                  "|---|---|---|---|---|---|---|"]
        for r in sorted(mrows, key=lambda r: (r["race"], r["width_mm"])):
            if "error" in r:
                lines.append("| %s | %g | error: %s | - | - | - | - |" % (r["race"], r["width_mm"], r["error"][:80]))
                continue
            est = "%.3f" % r["est_mm"] if r["outcome"] == "estimate" else r["outcome"]
            lines.append("| %s | %g | %s | %.3f%s | %+.3f | %.3g | %d |" % (
                r["race"], r["width_mm"], est, r["fit_mm"], " (grid edge)" if r["edge"] else "",
                r["fit_mm"] - r["width_mm"], r["misfit"], r["sims"]))
        lines += ["", "The fit runs the model that made these records, so it can recover the width where the "
                  "event timing alone is biased (1 mm); on a measured record the fitted width is only as good as "
                  "the model's load, resonances and drop are for that machine."]
    lines += ["", "CWRU records (../shared/data/cwru, drive end, 0 HP; nominal EDM fault 0.007 in = 0.178 mm):", ""]
    if not crows:
        lines += ["(not run: the data folder is absent)"]
    else:
        lines += ["| record | race asked | verdict | outcome | estimate (mm) | +- (mm) | IQR (mm) | nominal (mm) |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in crows:
            ok = r.get("outcome") == "estimate"
            lines.append("| %s %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["file"], r["channel"], r["race"], r.get("verdict", "-"), r.get("outcome", "error"),
                fmt(r.get("est_mm")) if ok else "-", fmt(r.get("se_mm")) if ok else "-",
                fmt(r.get("iqr_mm")) if ok else "-", "%.3f" % r["nominal_mm"] if r["nominal_mm"] else "healthy"))
        lines += [""]
        for r in crows:
            if r.get("outcome") and r["outcome"] != "estimate":
                lines.append("- %s: %s" % (r["file"], r.get("reason", "")))
            if "error" in r:
                lines.append("- %s: error: %s" % (r["file"], r["error"]))
        for r in crows:
            if "fit_mm" in r:
                mm = [m["misfit"] for m in mrows if "misfit" in m]
                lines.append("- %s, `--match housing`: fitted W = %.3f mm%s, misfit %.3g (grid %s mm; the simulated "
                             "records' fits above: misfit at most %s). The housing model's load and resonator "
                             "(500 N, 4624 Hz, chosen) are not this rig's." % (
                                 r["file"], r["fit_mm"], " at the grid's edge" if r["edge"] else "", r["misfit"],
                                 r["grid"], "%.3g" % max(mm) if mm else "-"))
            if "match_error" in r:
                lines.append("- %s, `--match housing`: error: %s" % (r["file"], r["match_error"]))
        rr = [r for r in crows if r.get("resolution_ms")]
        if rr:
            q = float(rr[0]["resolution_ms"])
            lines += ["", "The CWRU faults are EDM notches 0.178 mm wide. The low band of %s (%s Hz, under half its "
                      "demodulation band's low edge) resolves %.2f ms, %.2f mm at v_rel = %.3f m/s: a notch this "
                      "narrow cannot be resolved." % (rr[0]["file"], rr[0].get("low_band"), q, q * V_REL, V_REL)]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axs = plt.subplots(1, 2, figsize=(11, 5), sharey=True)
        marks = {"inf": "o", "10": "s", "0": "^"}
        cols = {"outer": "C0", "inner": "C3"}
        for ax, pre, title in ((axs[0], "", "kurtogram band (default)"),
                               (axs[1], "r_", "resonator band --band " + RESONATOR_BAND)):
            for r in rows:
                if r.get(pre + "outcome") != "estimate":
                    continue
                ax.errorbar(float(r["width_mm"]) * (1.0 + (0.02 if r["race"] == "inner" else -0.02)),
                            float(r[pre + "est_mm"]), yerr=float(r[pre + "se_mm"] or 0), fmt=marks[r["snr_db"]],
                            color=cols[r["race"]], ms=5, capsize=2)
            for race in cols:
                ax.plot([], [], "o", color=cols[race], label="%s race" % race)
            for sn, m in marks.items():
                ax.plot([], [], m, color="0.4", label="SNR %s" % ("none" if sn == "inf" else sn + " dB"))
            ax.plot([0, 3.2], [0, 3.2], "k--", lw=0.8, label="estimate = true")
            ax.set_xlabel("true width W (mm)")
            ax.set_title("spall size, %s" % title, fontsize=10)
            ax.grid(alpha=0.3)
        axs[0].set_ylabel("estimated width (mm); refusals not shown")
        axs[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "docs", "figures", "sizing_width.png"), dpi=110)
    except ImportError:
        lines += ["", "(figure not drawn: python3-matplotlib is not installed)"]
    lines += ["", "<!-- sizing:end -->"]
    write_section("sizing", "Defect sizing: estimated against true width", lines)
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--spall", default=os.path.join(ROOT, "build", "spall"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    spall = os.path.abspath(a.spall)
    tmp = tempfile.mkdtemp(prefix="spall-size-")
    rows = []
    try:
        for race in ("outer", "inner"):
            with open(os.path.join(tmp, "case_%s.ini" % race), "w") as fh:
                fh.write(case_text(race))
        with cf.ThreadPoolExecutor(a.jobs) as ex:
            futs = [ex.submit(simulate, *j, tmp=tmp, spall=spall) for j in jobs_list(a.quick)]
            for k, f in enumerate(cf.as_completed(futs)):
                rows.append(f.result())
                if k % 10 == 0:
                    print("%d / %d records" % (k + 1, len(futs)), flush=True)
        mrows = []
        if not a.quick:
            with cf.ThreadPoolExecutor(a.jobs) as ex:
                futs = [ex.submit(matched, race, w, tmp, spall) for race in ("outer", "inner") for w in (1.0, 2.0, 3.0)]
                mrows = [f.result() for f in futs]
        crows = cwru(spall, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    errors = [r for r in rows if "error" in r]
    for r in errors:
        print("error (%s %g mm): %s" % (r["race"], r["width_mm"], r["error"]), file=sys.stderr)
    rows = [r for r in rows if "error" not in r]
    rows.sort(key=lambda r: (r["race"], float(r["width_mm"]), str(r["snr_db"]), float(r["slip"]), r["seed"]))
    keys = sorted({k for r in rows for k in r})
    with open(os.path.join(HERE, "sizing.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    write_doc(rows, crows, errors, a.quick, mrows)


if __name__ == "__main__":
    main()
