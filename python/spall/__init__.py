# SPDX-License-Identifier: GPL-3.0-or-later
"""spall from Python: bearing frequencies, simulations, envelope analysis and sweeps as
numpy arrays and plain dicts.

    import spall
    f = spall.freq("6205-2rs-jem", rpm=1797)            # dict: bpfo_hz, bpfi_hz, ...
    r = spall.simulate("examples/seed000_healthy.ini", set={"operating.speed": "9000 rpm"})
    r.t, r.outputs["x"], r.outputs["x"].unit, r.poincare["ballpass"], r.summary
    a = spall.analyze(x, fs=12000, rpm=1797, bearing="6205-2rs-jem")
    a.verdict, a.hypotheses, a.envelope_spectrum["f"], a.kurtogram
    s = spall.sweep("case.ini", param="operating.speed=7000rpm:16000rpm:50rpm")
    spall.bearings()

Every call runs the same code as the `spall` command (libspall-cli, in-process, the GIL
released), so the numbers are the CLI's bit for bit. Results are read from a private
temporary folder that is removed afterwards (keep=DIR keeps a copy). Errors raise
SpallInputError (bad input: the message names file:line, option or key and the valid
range) or SpallError; Ctrl-C stops a run cleanly and raises KeyboardInterrupt.

License: GPL-3.0-or-later (spall links FFTW and GSL). Tutorial: docs/python.md.
"""
import csv
import json
import os
import shutil
import tempfile

import numpy as np

from ._core import LibraryNotFound, SpallError, SpallInputError, library, run, version

__all__ = ["freq", "simulate", "analyze", "size", "sweep", "bearings", "version", "UnitArray",
           "SimulationResult", "AnalysisResult", "SizeResult", "SweepResult", "SpallError", "SpallInputError",
           "LibraryNotFound", "read_table"]
__version__ = "0.1.0"


class UnitArray(np.ndarray):
    """A numpy array with a .unit string ("m", "m/s^2", "Hz")."""

    def __new__(cls, data, unit=""):
        obj = np.asarray(data).view(cls)
        obj.unit = unit
        return obj

    def __array_finalize__(self, obj):
        self.unit = getattr(obj, "unit", "")


def _split_header(h):
    h = h.strip()
    if h.endswith("]") and " [" in h:
        name, unit = h[:-1].split(" [", 1)
        return name, unit
    return h, ""


def read_table(path):
    """A spall CSV table ("name [unit]" header) as a dict of name -> UnitArray."""
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    cols = [_split_header(h) for h in header]
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=float)
    except ValueError:  # a text column
        with open(path, newline="") as f:
            rows = list(csv.reader(f))[1:]
        out = {}
        for j, (name, unit) in enumerate(cols):
            vals = [r[j] if j < len(r) else "" for r in rows]
            try:
                out[name] = UnitArray(np.array([float(v) for v in vals]), unit)
            except ValueError:
                out[name] = np.array(vals, dtype=object)
        return out
    if data.shape[0] == 0:
        data = np.zeros((0, len(cols)))
    return {name: UnitArray(data[:, j].copy(), unit) for j, (name, unit) in enumerate(cols)}


def _fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return ", ".join(_fmt(x) for x in v)
    return str(v)


def _case_text(case):
    """INI text of a case given as {section: {key: value}}."""
    lines = []
    for section, keys in case.items():
        lines.append(f"[{section}]")
        for k, v in keys.items():
            lines.append(f"{k} = {_fmt(v)}")
        lines.append("")
    return "\n".join(lines)


def _case_args(case, tmp):
    if case is None:
        return []
    if isinstance(case, dict):
        path = os.path.join(tmp, "case.ini")
        with open(path, "w") as f:
            f.write(_case_text(case))
        return [path]
    return [os.fspath(case)]


def _set_args(set):
    args = []
    for k, v in (set or {}).items():
        args += ["--set", f"{k}={_fmt(v)}"]
    return args


class _Folder:
    """A private result folder, removed on exit (or copied to keep)."""

    def __init__(self, keep=None):
        self.keep = keep

    def __enter__(self):
        self.tmp = tempfile.mkdtemp(prefix="spall-py-")
        self.out = os.path.join(self.tmp, "out")
        return self

    def __exit__(self, *exc):
        if self.keep and os.path.isdir(self.out):
            if os.path.exists(self.keep):
                shutil.rmtree(self.keep)
            shutil.copytree(self.out, self.keep)
        shutil.rmtree(self.tmp, ignore_errors=True)
        return False


def _summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def _tables(out, skip=()):
    t = {}
    for name in sorted(os.listdir(out)):
        if name.endswith(".csv") and name[:-4] not in skip:
            t[name[:-4]] = read_table(os.path.join(out, name))
    return t


def _interrupted(out, rc, err, what):
    """After a run that stopped on SIGINT/SIGTERM: KeyboardInterrupt, with the partial
    result's summary as .partial_summary."""
    s = None
    try:
        s = _summary(out)
    except OSError:
        pass
    if rc == 1 and ((s is not None and s.get("partial")) or "interrupt" in err.lower()):
        e = KeyboardInterrupt(f"spall {what} interrupted (partial result)")
        e.partial_summary = s
        raise e


def _run_folder(cmd, args, folder, progress=None):
    rc, o, e = run([cmd] + args + ["--out", folder.out, "--no-plots", "--quiet"], progress=progress,
                   check=False)
    if rc != 0:
        _interrupted(folder.out, rc, e, cmd)
        from ._core import raise_for
        raise_for(rc, e)
    return o, e


# ------------------------------------------------------------------ the calls

def bearings():
    """The bearing catalogue: a list of dicts (name, kind, geometry, source, notes)."""
    return json.loads(run(["bearings", "--json"])[1])


def freq(bearing=None, rpm=None, *, outer_rpm=None, contact_angle=None, geometry=None,
         train_speed=None, wheel_radius=None):
    """Characteristic frequencies (dict, Hz): shaft_hz, ftf_hz, bpfo_hz, bpfi_hz, bsf_hz,
    bsf2_hz and orders. bearing: a catalogue name; or geometry={"elements": 9,
    "element_diameter": "7.94 mm", "pitch_diameter": "39.04 mm", "contact_angle": 0}.
    rpm etc. take numbers (rpm, deg, km/h, m) or strings with units ("30 Hz")."""
    args = ["freq", "--json"]
    if bearing is not None:
        args += ["--bearing", bearing]
    if geometry is not None:
        g = dict(geometry)
        for key, flag in [("elements", "--elements"), ("element_diameter", "--element-diameter"),
                          ("pitch_diameter", "--pitch-diameter")]:
            if key not in g:
                raise SpallInputError(f"geometry needs '{key}' (elements, element_diameter, pitch_diameter)")
            args += [flag, _fmt(g.pop(key))]
        if "contact_angle" in g:
            args += ["--contact-angle", _fmt(g.pop("contact_angle"))]
        if g:
            raise SpallInputError(f"geometry: unknown key(s) {sorted(g)}; valid: elements, "
                                  "element_diameter, pitch_diameter, contact_angle")
    for v, flag in [(rpm, "--rpm"), (outer_rpm, "--outer-rpm"), (contact_angle, "--contact-angle"),
                    (train_speed, "--train-speed"), (wheel_radius, "--wheel-radius")]:
        if v is not None:
            args += [flag, _fmt(v)]
    return json.loads(run(args)[1])


class SimulationResult:
    """A simulation: .t (s), .outputs (name -> UnitArray), .units, .poincare (section ->
    array, one row per point, columns .poincare_columns), .summary (summary.json as a
    dict), .tables (spectrum, envelope_spectrum, kurtogram, sensor, ...), .partial."""

    def __init__(self, out):
        self.summary = _summary(out)
        ts = read_table(os.path.join(out, "timeseries.csv"))
        self.t = ts.pop("t")
        self.outputs = ts
        self.units = {k: v.unit for k, v in ts.items()}
        self.poincare, self.poincare_columns = {}, {}
        for name in sorted(os.listdir(out)):
            if name.startswith("poincare_") and name.endswith(".csv"):
                tab = read_table(os.path.join(out, name))
                sec = name[len("poincare_"):-4]
                self.poincare_columns[sec] = [(k, v.unit) for k, v in tab.items()]
                self.poincare[sec] = (np.column_stack(list(tab.values())) if tab else np.zeros((0, 0)))
        self.tables = _tables(out, skip=("timeseries",) + tuple("poincare_" + s for s in self.poincare))
        self.partial = bool(self.summary.get("partial"))

    @property
    def analysis(self):
        return self.summary.get("analysis", {})

    def __repr__(self):
        return (f"<spall.SimulationResult {self.summary.get('model')} {self.summary.get('bearing')}: "
                f"{len(self.t)} samples, outputs {list(self.outputs)}>")


def simulate(case=None, set=None, *, progress=None, keep=None):
    """Simulate a case: a path to a case file, a dict {section: {key: value}}, or None for
    the built-in default (seed 000's SKF 6002 at 12000 rpm, 1 mm outer-race defect).
    set={"operating.speed": "9000 rpm"} overrides keys as --set does (a quantity whose
    unit is not SI needs the unit). progress(t, t_end) is called as the run advances.
    keep=DIR keeps the result folder (as `spall simulate --out DIR --no-plots`)."""
    with _Folder(keep) as d:
        _run_folder("simulate", _case_args(case, d.tmp) + _set_args(set), d, progress)
        return SimulationResult(d.out)


class AnalysisResult:
    """An analysis: .summary (summary.json), .diagnosis (its diagnosis dict, as spall
    writes it), .verdict, .hypotheses (the ranked hypotheses), .frequencies,
    .spectrum / .envelope_spectrum ({"f": Hz, "amplitude"/"ses": ...}), .kurtogram
    (dict of columns: level, f_lo, f_hi, kurtosis) and .kurtogram_matrix (levels x bands)."""

    def __init__(self, out, summary_key="analysis"):
        self.summary = _summary(out)
        self.analysis = self.summary.get(summary_key, {}) or {}
        self.diagnosis = self.analysis.get("diagnosis", {}) or {}
        self.verdict = self.diagnosis.get("verdict")
        self.hypotheses = self.diagnosis.get("ranked", [])
        self.frequencies = self.summary.get("frequencies", {})
        t = _tables(out)
        self.spectrum = t.get("spectrum", {})
        self.envelope_spectrum = t.get("envelope_spectrum", {})
        self.kurtogram = t.get("kurtogram", {})
        self.kurtogram_matrix = _kurtogram_matrix(self.kurtogram)

    def __repr__(self):
        return f"<spall.AnalysisResult verdict {self.verdict!r}>"


def _kurtogram_matrix(k):
    if not k or "level" not in k or len(k["level"]) == 0:
        return np.zeros((0, 0))
    levels = np.unique(k["level"])
    width = max(int(np.sum(k["level"] == lv)) for lv in levels)
    m = np.full((len(levels), width), np.nan)
    for i, lv in enumerate(levels):
        row = k["kurtosis"][k["level"] == lv]
        m[i, :len(row)] = row
    return m


def _record_source(cmd, x, d, name, unit, channel):
    """The input path of `spall CMD` for x (a path, or a 1-D array written as a one-column
    CSV record named `name` with `unit` into the run's temporary folder) and its channel."""
    if isinstance(x, (str, os.PathLike)):
        return os.fspath(x), channel
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise SpallInputError(f"{cmd}: x must be one-dimensional (got shape {a.shape})")
    src = os.path.join(d.tmp, "record.csv")
    if unit is None:
        unit = getattr(x, "unit", "") or ""
    if not name or any(c in name for c in ',"[]\n'):
        raise SpallInputError(f"{cmd}: name {name!r}: give a plain column name")
    # the header's trailing comma makes ',' the delimiter of a one-column file
    np.savetxt(src, a, fmt="%.17g", header=(f"{name} [{unit}]" if unit else name) + ",", comments="")
    return src, channel if channel is not None else name


def analyze(x, fs=None, rpm=None, bearing=None, *, channel=None, band=None, tolerance=None,
            prewhiten=True, name="x", unit=None, keep=None):
    """Envelope analysis and fault diagnosis of a record: x is a 1-D array (then fs, in Hz,
    is needed) or a path to a CSV, WAV or .mat record or a spall result folder. rpm is the
    shaft speed (rpm, or a string with a unit); bearing a catalogue name; band=(lo, hi) Hz
    fixes the demodulation band; tolerance in %. An array is named `name` with `unit` (by
    default its .unit when it is a UnitArray) in the result."""
    with _Folder(keep) as d:
        src, channel = _record_source("analyze", x, d, name, unit, channel)
        args = [src]
        for v, flag in [(fs, "--fs"), (rpm, "--rpm"), (bearing, "--bearing"), (channel, "--channel"),
                        (tolerance, "--tolerance")]:
            if v is not None:
                args += [flag, _fmt(v)]
        if band is not None:
            args += ["--band", f"{_fmt(band[0])}:{_fmt(band[1])}"]
        if not prewhiten:
            args.append("--no-prewhiten")
        _run_folder("analyze", args, d)
        return AnalysisResult(d.out)


class SizeResult:
    """A defect-width estimate (`spall size`): .summary (summary.json), .size (its size
    dict), .estimated (False: refused, see .outcome and .reason), .width_mm, .width_se_mm,
    .dt_ms, .race, .averaged_event (averaged_event.csv: t, squared_envelope, low_band,
    low_band_derivative) and, after match="housing", .match (the fit) and .match_event."""

    def __init__(self, out):
        self.summary = _summary(out)
        self.size = self.summary.get("size", {}) or {}
        self.estimated = bool(self.size.get("estimated"))
        self.outcome = self.size.get("outcome")
        self.reason = self.size.get("reason")
        self.race = self.size.get("race")
        self.width_mm = self.size.get("width_mm")
        self.width_se_mm = self.size.get("width_se_mm")
        self.dt_ms = self.size.get("dt_ms")
        self.match = self.summary.get("match")
        t = _tables(out)
        self.averaged_event = t.get("averaged_event", {})
        self.match_event = t.get("match_event", {})

    def __repr__(self):
        if self.estimated:
            return f"<spall.SizeResult {self.race} race, width {self.width_mm:.3f} mm>"
        return f"<spall.SizeResult refused: {self.outcome}>"


def size(x, fs=None, rpm=None, bearing=None, *, channel=None, race=None, band=None, match=None,
         name="x", unit=None, keep=None):
    """The width of an outer- or inner-race spall (`spall size`): x is a 1-D array (then fs,
    in Hz, is needed) or a path to a CSV, WAV or .mat record; rpm the shaft speed; bearing a
    catalogue name; race "outer", "inner" or None (the diagnosis' verdict); band=(lo, hi) Hz
    the resonance band; match="housing" fits the housing model's defect width too. A refusal
    is a result (.estimated False, .outcome, .reason), not an exception."""
    with _Folder(keep) as d:
        src, channel = _record_source("size", x, d, name, unit, channel)
        args = [src]
        for v, flag in [(fs, "--fs"), (rpm, "--rpm"), (bearing, "--bearing"), (channel, "--channel"),
                        (race, "--race"), (match, "--match")]:
            if v is not None:
                args += [flag, _fmt(v)]
        if band is not None:
            args += ["--band", f"{_fmt(band[0])}:{_fmt(band[1])}"]
        _run_folder("size", args, d)
        return SizeResult(d.out)


class SweepResult:
    """A sweep: .summary (summary.json), .points (sweep.csv: a row per parameter point,
    dict of columns: parameter, motion code, period, RMS, ...), .bifurcation
    (bifurcation.csv: every Poincare point of every parameter point), .motion_codes."""

    def __init__(self, out):
        self.summary = _summary(out)
        self.points = read_table(os.path.join(out, "sweep.csv"))
        self.bifurcation = read_table(os.path.join(out, "bifurcation.csv"))
        self.motion_codes = {int(k): v for k, v in self.summary.get("motion_codes", {}).items()}
        self.partial = bool(self.summary.get("partial"))

    def __repr__(self):
        return f"<spall.SweepResult {self.summary.get('n_done')}/{self.summary.get('n_total')} points>"


def sweep(case=None, param=None, set=None, *, threads=None, continuation=False, section=None,
          lyapunov=False, keep=None):
    """A parameter sweep: param is "key=start:stop:step" (or "key=a,b,c") or a list of them
    (at most the CLI's number of axes); the rest as `spall sweep`."""
    if param is None:
        raise SpallInputError("sweep: give param, e.g. param='operating.speed=7000rpm:16000rpm:50rpm'")
    params = [param] if isinstance(param, str) else list(param)
    with _Folder(keep) as d:
        args = _case_args(case, d.tmp) + _set_args(set)
        for p in params:
            args += ["--param", p]
        if threads is not None:
            args += ["--threads", str(threads)]
        if continuation:
            args.append("--continuation")
        if lyapunov:
            args.append("--lyapunov")
        if section is not None:
            args += ["--section", section]
        _run_folder("sweep", args, d)
        return SweepResult(d.out)
