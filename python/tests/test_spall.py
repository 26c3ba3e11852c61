# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python package against the spall CLI on the same cases (bit for bit), plus the
package's own behaviour: errors, GIL release, Ctrl-C, progress.

Environment: SPALL_EXE (the spall executable), SPALL_LIBRARY (libspall-cli.so), SPALL_SOURCE
(the source tree); ctest sets them (tests/python/run_pytest.sh)."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest

import spall

SRC = os.environ.get("SPALL_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("SPALL_EXE", os.path.join(SRC, "build", "spall"))
SHORT = {"solver.periods": 60, "solver.transient_periods": 40}
SHORT_ARGS = ["--set", "solver.periods=60", "--set", "solver.transient_periods=40"]


def cli(*args, check=True):
    r = subprocess.run([EXE] + [str(a) for a in args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"spall {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
    return r


def strip_volatile(d):
    """summary.json without what depends on the clock."""
    if isinstance(d, dict):
        return {k: strip_volatile(v) for k, v in d.items() if k not in ("wall_s",)}
    if isinstance(d, list):
        return [strip_volatile(v) for v in d]
    return d


def test_freq_matches_cli():
    got = spall.freq("6205-2rs-jem", rpm=1797)
    want = json.loads(cli("freq", "--bearing", "6205-2rs-jem", "--rpm", "1797", "--json").stdout)
    print(f"BPFO expected {want['bpfo_hz']!r} (CLI), got {got['bpfo_hz']!r}")
    assert got == want
    # 3.5848 x 29.95 Hz: the CWRU drive-end bearing's BPFO order
    assert abs(got["bpfo_hz"] - 3.58478 * 29.95) < 1e-3


def test_freq_units_and_geometry():
    a = spall.freq("6205-2rs-jem", rpm="29.95 Hz")
    b = spall.freq(geometry={"elements": 9, "element_diameter": "7.94 mm", "pitch_diameter": "39.04 mm"},
                   rpm=1797)
    want = json.loads(cli("freq", "--elements", "9", "--element-diameter", "7.94mm", "--pitch-diameter",
                          "39.04", "--rpm", "1797", "--json").stdout)
    assert b == want
    print(f"user geometry BPFO expected {a['bpfo_hz']!r} (catalogue 6205), got {b['bpfo_hz']!r}")
    assert abs(b["bpfo_hz"] - a["bpfo_hz"]) < 1e-12 * a["bpfo_hz"]  # 7.94 x 1e-3 vs 7.94e-3


def test_bearings_matches_cli():
    got = spall.bearings()
    want = json.loads(cli("bearings", "--json").stdout)
    assert got == want
    assert "6205-2rs-jem" in [b["name"] for b in got]


def test_simulate_matches_cli(tmp_path):
    r = spall.simulate(set=SHORT)
    cli("simulate", *SHORT_ARGS, "--out", tmp_path / "c", "--no-plots", "--quiet")
    want = json.load(open(tmp_path / "c" / "summary.json"))
    assert strip_volatile(r.summary) == strip_volatile(want)
    ts = spall.read_table(tmp_path / "c" / "timeseries.csv")
    for k in r.outputs:
        assert np.array_equal(r.outputs[k], ts[k]), k
        assert r.outputs[k].unit == ts[k].unit
    assert np.array_equal(r.t, ts["t"])
    pc = spall.read_table(tmp_path / "c" / "poincare_ballpass.csv")
    assert np.array_equal(r.poincare["ballpass"], np.column_stack(list(pc.values())))
    # the physics of the default case: seed 000's SKF 6002 at 12000 rpm
    print(f"BPFO expected 717.606 Hz, got {r.summary['frequencies']['bpfo_hz']:.3f}; "
          f"RK4 steps expected 60000 (1000 per period x 60), got {r.summary['counters']['steps']}; "
          f"samples expected 20000 (1000 x 20 periods after the transient), got {len(r.t)}")
    assert abs(r.summary["frequencies"]["bpfo_hz"] - 717.606) < 1e-3
    assert r.summary["counters"]["steps"] == 60000
    assert len(r.t) == 20000 and r.outputs["x"].unit == "m"
    assert r.poincare["ballpass"].shape == (21, 4)


def test_simulate_dict_case_and_set(tmp_path):
    path = os.path.join(SRC, "examples", "seed000_healthy.ini")
    case = {"bearing": {"name": "6002", "contact_stiffness": "7.055e9 N/m^1.5", "clearance": "20 um"},
            "rotor": {"mass": "0.6 kg", "damping": "200 N*s/m"},
            "operating": {"speed": "12000 rpm", "radial_load": "6 N"},
            "solver": {"periods": 60, "transient_periods": 40}}
    r = spall.simulate(case, set={"operating.speed": "9000 rpm"})
    assert r.summary["frequencies"]["shaft_hz"] == 150.0  # 9000 rpm / 60
    cli("simulate", path, *SHORT_ARGS, "--set", "operating.speed=9000rpm", "--out", tmp_path / "c",
        "--no-plots", "--quiet")
    want = json.load(open(tmp_path / "c" / "summary.json"))
    got = spall.simulate(path, set=dict(SHORT, **{"operating.speed": "9000rpm"}))
    assert strip_volatile(got.summary) == strip_volatile(want)


def test_analyze_matches_cli(tmp_path):
    r = spall.simulate(set=SHORT, keep=str(tmp_path / "sim"))
    fs = r.summary["analysis"]["sample_rate_hz"]
    a = spall.analyze(r.outputs["ax"], fs=fs, rpm=12000, bearing="6002", name="ax")
    cli("analyze", tmp_path / "sim" / "timeseries.csv", "--channel", "ax", "--bearing", "6002", "--rpm",
        "12000", "--fs", repr(fs), "--out", tmp_path / "a", "--no-plots", "--quiet")
    want = json.load(open(tmp_path / "a" / "summary.json"))
    assert a.summary["analysis"] == want["analysis"]
    assert a.diagnosis == want["analysis"]["diagnosis"] and a.verdict == want["analysis"]["diagnosis"]["verdict"]
    es = spall.read_table(tmp_path / "a" / "envelope_spectrum.csv")
    assert np.array_equal(a.envelope_spectrum["f"], es["f"]) and np.array_equal(a.envelope_spectrum["ses"], es["ses"])
    assert a.kurtogram_matrix.ndim == 2 and a.kurtogram_matrix.shape[0] >= 2
    print(f"verdict expected {want['analysis']['diagnosis']['verdict']!r} (CLI), got {a.verdict!r}")


def test_analyze_outer_race_fault_line():
    """A synthetic outer-race fault: impulses at BPFO with 1 % random jitter (slip, Randall
    & Antoni 2011) ringing at 3 kHz; the envelope spectrum's largest line in 20-200 Hz is
    BPFO (107.36 Hz for the 6205 at 1797 rpm) and the verdict names the outer race."""
    fs, n = 12000.0, 1 << 15
    bpfo = spall.freq("6205-2rs-jem", rpm=1797)["bpfo_hz"]
    t = np.arange(n) / fs
    x = np.zeros(n)
    rng = np.random.default_rng(1)
    for k in range(int(t[-1] * bpfo)):
        t0 = (k + rng.normal(0, 0.01)) / bpfo
        m = t >= t0
        x[m] += np.exp(-800 * (t[m] - t0)) * np.sin(2 * np.pi * 3000 * (t[m] - t0))
    x += 0.05 * rng.standard_normal(n)
    a = spall.analyze(x, fs=fs, rpm=1797, bearing="6205-2rs-jem")
    f, s = a.envelope_spectrum["f"], a.envelope_spectrum["ses"]
    band = (f > 20) & (f < 200)
    peak = f[band][np.argmax(s[band])]
    print(f"envelope peak expected {bpfo:.2f} Hz (BPFO), got {peak:.2f} Hz; verdict {a.verdict!r}")
    assert abs(peak - bpfo) < 2 * (fs / len(x))
    assert "outer" in a.verdict.lower()


def test_size_matches_cli(tmp_path):
    """spall.size on a housing-model record of a 2 mm outer-race spall (examples/housing_outer.ini,
    20 m/s^2 noise) gives the CLI's summary, a width within 0.3 mm of 2 mm (docs/validation.md,
    "Defect sizing"), and the sensor array passed directly gives the same width; a healthy
    record is refused ("fault not clear"), not raised."""
    case = os.path.join(SRC, "examples", "housing_outer.ini")
    spall.simulate(case, set={"defect.width": "2 mm"}, keep=str(tmp_path / "sim"))
    rec = tmp_path / "sim" / "sensor.csv"
    s = spall.size(str(rec), rpm=1797, bearing="6205-2rs-jem", channel="a_sensor", race="outer")
    cli("size", rec, "--channel", "a_sensor", "--rpm", "1797", "--bearing", "6205-2rs-jem", "--race", "outer",
        "--out", tmp_path / "c", "--no-plots", "--quiet")
    want = json.load(open(tmp_path / "c" / "summary.json"))
    assert s.size == want["size"]
    print(f"width expected 2.000 +- 0.3 mm, got {s.width_mm:.3f} mm (CLI {want['size']['width_mm']:.3f} mm)")
    assert s.estimated and abs(s.width_mm - 2.0) <= 0.3
    assert len(s.averaged_event["t"]) > 100
    x = spall.read_table(rec)["a_sensor"]
    s2 = spall.size(x, fs=25000, rpm=1797, bearing="6205-2rs-jem", race="outer", name="a_sensor", unit="m/s^2")
    print(f"array input: width expected {s.width_mm:.4f} mm, got {s2.width_mm:.4f} mm")
    assert abs(s2.width_mm - s.width_mm) < 1e-3
    spall.simulate(os.path.join(SRC, "examples", "housing_healthy.ini"),
                   keep=str(tmp_path / "h"))
    h = spall.size(str(tmp_path / "h" / "sensor.csv"), rpm=1797, bearing="6205-2rs-jem", channel="a_sensor")
    print(f"healthy: expected refused (fault not clear), got {h.outcome!r}")
    assert not h.estimated and h.outcome == "fault not clear" and h.width_mm is None


def test_sweep_matches_cli(tmp_path):
    p = "operating.speed=11000rpm:12000rpm:500rpm"
    s = spall.sweep(param=p, set=SHORT, threads=1)
    cli("sweep", "--param", p, *SHORT_ARGS, "--threads", "1", "--out", tmp_path / "w", "--no-plots", "--quiet")
    want = spall.read_table(tmp_path / "w" / "sweep.csv")
    for k in want:
        assert np.array_equal(s.points[k], want[k]), k
    b = spall.read_table(tmp_path / "w" / "bifurcation.csv")
    assert all(np.array_equal(s.bifurcation[k], b[k]) for k in b)
    speeds = s.points["operating_speed"] * 60 / (2 * np.pi)
    print(f"sweep speeds expected [11000, 11500, 12000] rpm, got {speeds}")
    assert np.allclose(speeds, [11000, 11500, 12000])


def test_errors_carry_spall_message(tmp_path):
    with pytest.raises(spall.SpallInputError) as e:
        spall.simulate(set={"operating.speed": 9000})
    assert "give the unit" in str(e.value) and e.value.code == 2
    with pytest.raises(spall.SpallInputError) as e:
        spall.simulate(set={"solver.bogus": 1})
    assert "unknown key" in str(e.value)
    bad = tmp_path / "bad.ini"
    bad.write_text("[rotor]\nmass = -1 kg\n")
    with pytest.raises(spall.SpallInputError) as e:
        spall.simulate(str(bad))
    assert "bad.ini:2" in str(e.value), str(e.value)
    with pytest.raises(spall.SpallInputError) as e:
        spall.freq("no-such-bearing", rpm=1000)
    assert "no-such-bearing" in str(e.value)
    with pytest.raises(ValueError):  # SpallInputError is a ValueError
        spall.analyze(np.zeros(10), fs=12000, rpm=1797, bearing="6205-2rs-jem")


def test_gil_released_and_progress():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    seen = []
    th = threading.Thread(target=count)
    th.start()
    t0 = time.time()
    r = spall.simulate(set={"solver.periods": 600, "solver.transient_periods": 500},
                       progress=lambda t, te: seen.append((t, te)))
    dt = time.time() - t0
    stop.set()
    th.join()
    print(f"{len(ticks)} ticks of a Python thread during a {dt:.2f} s run; {len(seen)} progress calls")
    assert len(ticks) > 0.2 * dt / 0.0012  # the thread ran while spall did: the GIL was free
    assert seen and all(b[0] >= a[0] for a, b in zip(seen, seen[1:]))
    assert abs(seen[-1][0] - seen[-1][1]) <= 1e-9 * seen[-1][1] and r.partial is False


def test_ctrl_c_interrupts_cleanly():
    code = (
        "import os, signal, threading, time, spall\n"
        "threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()\n"
        "t = time.time()\n"
        "try:\n"
        "    spall.simulate(set={'solver.periods': 2000000, 'solver.transient_periods': 0})\n"
        "    print('NOT INTERRUPTED')\n"
        "except KeyboardInterrupt as e:\n"
        "    print('INTERRUPTED', round(time.time() - t, 1), e.partial_summary['partial'])\n"
        "try:\n"
        "    time.sleep(0.1); os.kill(os.getpid(), signal.SIGINT); time.sleep(1)\n"
        "except KeyboardInterrupt:\n"
        "    print('PYTHON HANDLER BACK')\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(spall.__file__))))
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    print(r.stdout, r.stderr[-500:])
    assert "INTERRUPTED" in r.stdout and "True" in r.stdout, r.stdout + r.stderr
    assert "PYTHON HANDLER BACK" in r.stdout
    took = float(r.stdout.split("INTERRUPTED")[1].split()[0])
    assert took < 10, took
