#!/usr/bin/env python3
"""Monte Carlo study of spall's fault diagnosis: false alarms and detection against SNR.

Runs the spall CLI (no library binding needed) on
  * coloured-noise records (resonances at random frequencies and damping, shaft harmonics,
    1/f-like low-frequency drift) analysed as a 6205 at a random speed;
  * healthy simulations of every model family (housing with 1-2 % random slip and speed
    fluctuation, rotor2dof, crb, trb-vehicle) at random speeds;
  * faulty housing simulations (outer race, inner race, rolling element; 1 % slip) at sensor
    noise levels from 20 to 640 m/s^2 and random seeds;
and writes validation/diagnosis_mc.csv (one row a record), docs/figures/diagnosis_roc.png
and the section between the markers 'diagnosis-mc:begin/end' of docs/validation.md (tables
of the false-alarm and detection rates, the ROC of p_family). Nothing in that section is
typed by hand.

    /usr/bin/python3 validation/diagnosis_mc.py [--spall build/spall] [--quick] [--jobs 2]

About 15 minutes on 2 cores (--quick: a tenth of the records, for a try).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docsection import write_section  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BPFO_M, BPFI_M, BSF2_M, FTF_M = 3.5848, 5.4152, 4.7135, 0.39828  # 6205 multipliers


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stderr.strip()


def summary_row(path, source, truth, extra):
    d = json.load(open(path))
    an = d["analysis"]
    dg = an["diagnosis"]
    ranked = {h["line"]: h for h in dg["ranked"]}
    row = {"source": source, "truth": truth, "verdict": dg["verdict"], "fault": dg["fault"],
           "confident": int(dg.get("confident", False)),
           "clear": int(dg["fault"] != "none"),
           "weak": int(any(h["level"] == "weak" for h in dg["ranked"])),
           "p_min": min(h["p_family"] for h in dg["ranked"]),
           "p_truth": ranked[truth]["p_family"] if truth in ranked else "",
           "level_truth": ranked[truth]["level"] if truth in ranked else ""}
    # the decision's own statistic: in the benchmark method (whose level decides), a family
    # is eligible when it passes the line rule, is deep enough and the residual stands over the
    # floor; the verdict at a clear threshold t is the eligible family of smallest p below t
    bm = [m for m in an.get("methods", []) if m["method"] == "benchmark"]
    floor_ok = not (an.get("residual_over_floor_db") is not None and an["residual_over_floor_db"] < 20.0)
    elig = {}
    if bm and floor_ok:
        for h in bm[0]["diagnosis"]["ranked"]:
            if h["passed"] and not h.get("shallow", False) and h["modulation_depth"] >= 0.05:
                elig[h["line"]] = h["p_family"]
    if "bsf2" not in elig and bm and floor_ok:  # the element family carried by the FTF family
        for h in bm[0]["diagnosis"]["ranked"]:
            if h["line"] == "ftf" and h["passed"] and not h.get("shallow", False) and h["modulation_depth"] >= 0.05:
                elig["bsf2"] = h["p_family"]
    elig.pop("ftf", None)
    row["s_any"] = min(elig.values()) if elig else 1.0
    row["s_truth"] = elig.get(truth, 1.0) if truth != "none" else ""
    others = [v for k, v in elig.items() if k != truth]
    row["s_other"] = min(others) if others else 1.0
    row.update(extra)
    return row


def coloured_noise(i, tmp, spall):
    import numpy as np
    rng = np.random.default_rng(1000 + i)
    fs, n = 12000.0, 65536
    rpm = rng.uniform(900, 3600)
    x = np.zeros(n)
    for _ in range(rng.integers(1, 4)):  # resonances driven by white noise
        f0, z = rng.uniform(300, 5500), rng.uniform(0.01, 0.1)
        w, dt = 2 * math.pi * f0, 1 / fs
        r, th = math.exp(-z * w * dt), w * dt * math.sqrt(1 - z * z)
        a1, a2 = 2 * r * math.cos(th), -r * r
        e = rng.standard_normal(n)
        y = np.zeros(n)
        for k in range(2, n):
            y[k] = a1 * y[k - 1] + a2 * y[k - 2] + e[k]
        x += y / y.std() * rng.uniform(0.3, 1.0)
    t = np.arange(n) / fs
    fr = rpm / 60
    for k in range(1, 6):
        x += rng.uniform(0, 2) / k * np.sin(2 * math.pi * k * fr * t + rng.uniform(0, 6.3))
    x += np.cumsum(rng.standard_normal(n)) * 0.01  # low-frequency drift
    x += 0.2 * rng.standard_normal(n)
    f = os.path.join(tmp, "cn%d.csv" % i)
    np.savetxt(f, x, header="x", comments="", fmt="%.9g")
    out = os.path.join(tmp, "cn%d" % i)
    rc, err = run([spall, "analyze", f, "--bearing", "6205-2rs-jem", "--rpm", "%.3f" % rpm,
                   "--fs", "12000", "--out", out, "--quiet", "--no-plots"])
    if rc != 0:
        return {"source": "coloured noise", "error": err}
    row = summary_row(os.path.join(out, "summary.json"), "coloured noise", "none", {"rpm": rpm})
    shutil.rmtree(out, ignore_errors=True)
    os.remove(f)
    return row


def simulate(case, sets, tag, source, truth, extra, tmp, spall):
    out = os.path.join(tmp, tag)
    cmd = [spall, "simulate", os.path.join(ROOT, "examples", case), "--no-plots", "--quiet",
           "--set", "output.timeseries=false", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    rc, err = run(cmd)
    if rc != 0:
        return {"source": source, "error": err}
    row = summary_row(os.path.join(out, "summary.json"), source, truth, extra)
    if "noise_rms" in extra:  # SNR of the sensor channel: (variance - noise variance) / noise variance
        std = json.load(open(os.path.join(out, "summary.json")))["analysis"]["statistics"]["std"]
        nv = float(extra["noise_rms"]) ** 2
        row["snr_db"] = 10 * math.log10(max(std * std - nv, 1e-30) / nv)
    shutil.rmtree(out, ignore_errors=True)
    return row


def jobs_list(quick):
    q = 10 if quick else 1
    rnd = random.Random(7)
    jobs = []
    for i in range(300 // q):
        jobs.append(("cn", i))
    for i in range(120 // q):  # healthy housing: speed, slip, speed fluctuation, noise
        rpm = rnd.uniform(1200, 3000)
        slip = rnd.uniform(0.01, 0.02)
        sf = rnd.choice([0.0, 0.005, 0.01, 0.02])
        noise = rnd.choice([5, 10, 20, 40])
        sets = ["operating.speed=%.2frpm" % rpm, "housing.slip=%.4f" % slip,
                "housing.slip_seed=%d" % (100 + i), "housing.noise_seed=%d" % (200 + i),
                "housing.noise_rms=%gm/s^2" % noise, "housing.speed_fluctuation=%g" % sf,
                "housing.speed_fluctuation_frequency=%gHz" % (rnd.uniform(1, 5) if sf else 0)]
        jobs.append(("sim", ("housing_healthy.ini", sets, "hh%d" % i, "healthy housing", "none",
                             {"rpm": rpm, "slip": slip, "speed_fluctuation": sf, "noise_rms": noise})))
    for i in range(60 // q):  # healthy rotor2dof
        rpm = rnd.uniform(3000, 15000)
        jobs.append(("sim", ("seed000_healthy.ini", ["operating.speed=%.1frpm" % rpm], "r%d" % i,
                             "healthy rotor2dof", "none", {"rpm": rpm})))
    for i in range(20 // q):  # healthy crb
        rpm = rnd.uniform(1500, 3000)
        jobs.append(("sim", ("seed001_healthy.ini", ["operating.speed=%.1frpm" % rpm], "c%d" % i,
                             "healthy crb", "none", {"rpm": rpm})))
    for i in range(12 // q):  # healthy railway
        v = rnd.uniform(150, 250)
        jobs.append(("sim", ("seed002_normal_200kmh.ini", ["operating.train_speed=%.1fkm/h" % v],
                             "t%d" % i, "healthy trb-vehicle", "none", {"speed_kmh": v})))
    for case, truth in (("housing_outer.ini", "bpfo"), ("housing_inner.ini", "bpfi"),
                        ("housing_ball.ini", "bsf2")):
        for noise in (20, 40, 80, 160, 320, 640):
            for s in range(6 // (2 if quick else 1)):
                width = rnd.uniform(0.5, 2.0)
                load = rnd.uniform(300, 1000)
                slip = rnd.uniform(0.01, 0.02)
                sf = rnd.choice([0.0, 0.01, 0.02])
                sets = ["housing.noise_rms=%gm/s^2" % noise, "housing.noise_seed=%d" % (300 + s),
                        "housing.slip_seed=%d" % (400 + s), "housing.slip=%.4f" % slip,
                        "defect.width=%.3fmm" % width, "operating.radial_load=%.1fN" % load,
                        "housing.speed_fluctuation=%g" % sf,
                        "housing.speed_fluctuation_frequency=%gHz" % (rnd.uniform(1, 5) if sf else 0)]
                jobs.append(("sim", (case, sets, "f%s%d_%d" % (truth, noise, s), "faulty housing",
                                     truth, {"noise_rms": noise, "width_mm": width, "load_n": load,
                                             "slip": slip, "speed_fluctuation": sf})))
    for case, truth in (("seed000_outer_2mm.ini", "bpfo"), ("seed000_inner_2mm.ini", "bpfi")):
        for i in range(6 // (3 if quick else 1)):  # slip-free rotor2dof defects: periodic by design
            rpm = rnd.uniform(6000, 15000)
            jobs.append(("sim", (case, ["operating.speed=%.1frpm" % rpm], "rd%s%d" % (truth, i),
                                 "slip-free rotor2dof defect", truth, {"rpm": rpm})))
    return jobs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--spall", default=os.path.join(ROOT, "build", "spall"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--from-csv", action="store_true",
                    help="only rewrite the doc section and figure from validation/diagnosis_mc.csv")
    a = ap.parse_args()
    if a.from_csv:
        rows = []
        for r in csv.DictReader(open(os.path.join(HERE, "diagnosis_mc.csv"))):
            for k in ("clear", "confident", "weak"):
                r[k] = int(r[k])
            for k in ("p_min", "p_truth", "snr_db", "s_any", "s_truth", "s_other"):
                if r.get(k) not in (None, ""):
                    r[k] = float(r[k])
            rows.append(r)
        write_doc(rows, [], a.quick)
        return
    spall = os.path.abspath(a.spall)
    tmp = tempfile.mkdtemp(prefix="spall-mc-")
    rows = []
    try:
        with cf.ThreadPoolExecutor(a.jobs) as ex:
            futs = []
            for kind, arg in jobs_list(a.quick):
                if kind == "cn":
                    futs.append(ex.submit(coloured_noise, arg, tmp, spall))
                else:
                    futs.append(ex.submit(simulate, *arg, tmp=tmp, spall=spall))
            for k, f in enumerate(cf.as_completed(futs)):
                rows.append(f.result())
                if k % 50 == 0:
                    print("%d / %d records" % (k + 1, len(futs)), flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    errors = [r for r in rows if "error" in r]
    for r in errors:
        print("error (%s): %s" % (r["source"], r["error"]), file=sys.stderr)
    rows = [r for r in rows if "error" not in r]
    keys = sorted({k for r in rows for k in r})
    with open(os.path.join(HERE, "diagnosis_mc.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    write_doc(rows, errors, a.quick)


def write_doc(rows, errors, quick):
    lines = ["<!-- diagnosis-mc:begin (written by validation/diagnosis_mc.py; do not edit) -->", ""]
    if quick:
        lines += ["(quick run: a tenth of the records)", ""]
    healthy = [r for r in rows if r["truth"] == "none"]
    lines += ["False alarms (records with no fault, %d in all; %d runs failed):" % (len(healthy), len(errors)), "",
              "| source | records | clear (a fault verdict) | of them confident | some family weak |",
              "|---|---|---|---|---|"]
    by = {}
    for r in healthy:
        by.setdefault(r["source"], []).append(r)
    tot = [0, 0, 0, 0]
    for src in sorted(by):
        rs = by[src]
        c = sum(r["clear"] for r in rs)
        cc = sum(r["confident"] for r in rs)
        wk = sum(r["weak"] for r in rs)
        tot = [tot[0] + len(rs), tot[1] + c, tot[2] + cc, tot[3] + wk]
        lines.append("| %s | %d | %d (%.1f %%) | %d | %d (%.0f %%) |" % (src, len(rs), c, 100.0 * c / len(rs), cc,
                                                                    wk, 100.0 * wk / len(rs)))
    if tot[0]:
        lines.append("| **all** | %d | %d (%.1f %%) | %d | %d (%.0f %%) |" % (tot[0], tot[1], 100.0 * tot[1] / tot[0],
                                                                         tot[2], tot[3], 100.0 * tot[3] / tot[0]))
    lines += ["", "Detection (faulty housing simulations: defect width 0.5-2 mm, radial load 300-1000 N, "
              "slip 1-2 %, speed fluctuation 0-2 %, random seeds; the verdict's class):", "",
              "| fault | sensor noise (m/s^2) | SNR (dB) | records | right class, clear | of them confident | weak | wrong class |",
              "|---|---|---|---|---|---|---|---|"]
    faulty = [r for r in rows if r["truth"] != "none"]
    groups = {}
    for r in faulty:
        if r["source"] == "faulty housing":
            groups.setdefault((r["truth"], float(r["noise_rms"])), []).append(r)
    for (truth, noise) in sorted(groups):
        rs = groups[(truth, noise)]
        right = sum(1 for r in rs if r["fault"] == truth)
        conf = sum(1 for r in rs if r["fault"] == truth and r["confident"])
        weak = sum(1 for r in rs if r["fault"] == "none" and r["level_truth"] == "weak")
        wrong = sum(1 for r in rs if r["fault"] not in ("none", truth))
        snr = [r.get("snr_db") for r in rs if r.get("snr_db") not in (None, "")]
        lines.append("| %s | %g | %s | %d | %d | %d | %d | %d |" % (
            truth, noise, "%.1f" % (sum(snr) / len(snr)) if snr else "-", len(rs), right, conf, weak, wrong))
    rd = [r for r in faulty if r["source"] == "slip-free rotor2dof defect"]
    if rd:
        right = sum(1 for r in rd if r["fault"] == r["truth"])
        lines += ["", "Slip-free rotor2dof defects (seed 000 outer and inner 2 mm, 6000-15000 rpm): %d records, "
                  "%d given their class. Without slip a defect's impacts are periodic, which the benchmark "
                  "method removes with the discrete components (docs/models.md, \"What it cannot tell apart\")."
                  % (len(rd), right)]
    faulty = [r for r in faulty if r["source"] == "faulty housing"]
    why = {"healthy rotor2dof": "the rotor rattles chaotically in its clearance, and its contacts "
                                "impact at the ball-pass rate at irregular times",
           "healthy crb": "its rollers impact as they enter the load zone"}
    alarmed = sorted(src for src in by if sum(r["clear"] for r in by[src]))
    left = ""
    if alarmed:
        left = (" The false alarms left are %s (docs/models.md, \"What it cannot tell apart\")."
                % "; ".join("the %s records: %s" % (src, why.get(src, "see validation/diagnosis_mc.csv"))
                            for src in alarmed))
    # ROC of p_family: healthy records by their smallest family p, faulty by the true family's p
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ph = sorted(r["p_min"] for r in healthy)
        pf = sorted(r["p_truth"] for r in faulty if r["p_truth"] != "")
        ts = sorted(set([1e-300] + ph + pf + [1.0]))
        fa = [sum(1 for p in ph if p <= t) / max(1, len(ph)) for t in ts]
        dt = [sum(1 for p in pf if p <= t) / max(1, len(pf)) for t in ts]
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        ax.plot(fa, dt, "-", color="C0", label="p_family alone")
        # the whole decision with its clear threshold t in place of pfa_clear: a healthy
        # record alarms when an eligible family has p < t; a faulty one is found when its
        # true family is eligible, has p < t and the smallest p of the eligible ones
        sh = [r["s_any"] for r in healthy if r.get("s_any") not in (None, "")]
        sf = [(r["s_truth"], r["s_other"]) for r in faulty if r.get("s_truth") not in (None, "")]
        ts2 = sorted(set([1e-300, 1e-4, 1.0] + sh + [a for a, b in sf]))
        fa2 = [sum(1 for p in sh if p < t) / max(1, len(sh)) for t in ts2]
        dt2 = [sum(1 for a, b in sf if a < t and a <= b and a < 1.0) / max(1, len(sf)) for t in ts2]
        ax.plot(fa2, dt2, "-", color="C2", label="the decision (line rule, depth, floor; threshold t)")
        x = sum(1 for p in sh if p < 1e-4) / max(1, len(sh))
        y = sum(1 for a, b in sf if a < 1e-4 and a <= b) / max(1, len(sf))
        ax.plot([x], [y], "D", color="C2", label="decision at t = pfa_clear 1e-4: FA %.3f, det. %.2f" % (x, y))
        for thr, mk, lab in ((1e-4, "o", "p alone at 1e-4"), (1e-2, "s", "p alone at 1e-2")):
            x = sum(1 for p in ph if p <= thr) / max(1, len(ph))
            y = sum(1 for p in pf if p <= thr) / max(1, len(pf))
            ax.plot([x], [y], mk, color="C3", label="%s: FA %.3f, detection %.2f" % (lab, x, y))
        ax.set_xscale("symlog", linthresh=1e-3)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("false-alarm rate (healthy records)")
        ax.set_ylabel("detection rate (faulty housing records)")
        ax.set_title("spall diagnosis: ROC")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
        os.makedirs(os.path.join(ROOT, "docs", "figures"), exist_ok=True)
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "docs", "figures", "diagnosis_roc.png"), dpi=110)
        lines += ["", "![ROC of the family p-value and of the decision](figures/diagnosis_roc.png)", "",
                  "Two ROC curves. *p_family alone* thresholds the benchmark method's family p-value "
                  "(healthy records by their smallest p over the four families, faulty ones by the "
                  "true family's p): on noise-free healthy simulations (rotor2dof, crb, trb-vehicle) "
                  "every family is significant at any p, since there is no noise to be confused with, "
                  "so it cannot reach a low false-alarm rate. *The decision* applies the rest of the "
                  "verdict's rules — in the benchmark method, whose level decides, a family counts when "
                  "it meets the line rule and the modulation depth and the residual stands 20 dB over "
                  "the instrument floor — and thresholds its p at t in place of pfa_clear; a faulty "
                  "record counts when its true family is the one of smallest p (ranking by p alone: the "
                  "verdict also ranks by the number of methods, so this is close to, not exactly, the "
                  "tables). Its point at t = 1e-4 is the verdict's operating point." + left]
    except ImportError:
        lines += ["", "(ROC figure not drawn: python3-matplotlib is not installed)"]
    lines += ["", "<!-- diagnosis-mc:end -->"]
    write_section("diagnosis-mc", "Diagnosis: false alarms and detection (Monte Carlo)", lines)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
