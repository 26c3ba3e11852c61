"""Seed 001 multi-impulse signature of one notch passage (the quantities of
examples/seed001_compare.sh), from a run's timeseries.csv.

The first inner-race passage of the notch after t = 50 ms: t1 when stage_i goes 0 -> 1
(front edge crosses the line of centres), t2 when it becomes 2 (the notch spans it), t3 when
it returns to 0 (back edge crosses). With a reference run (the healthy bearing, which has
no stages) the reference's t1 is used, t2 = t1 + 0.15 ms, t3 = t1 + 0.3 ms. Quantities:
Qi_before (mean Qi_d over the 0.3 ms before t1, N), Qi_min1 (minimum in stage 1),
Qi_max2 (maximum in stage 2), Qi_after (maximum in the 0.3 ms after t3), Ft_max (largest
abs(Ft_i_d) from t1 to t3), spin_dev / orbit_dev (largest deviation of w_d / W_d from
their values just before t1, t1 to t3 + 0.3 ms, rad/s), ay_peak (largest abs(ay_r) in the
1 ms after t1, m/s^2), t1_ms / t2_ms / t3_ms.
"""
import csv
import os


def _read(out):
    with open(os.path.join(out, "timeseries.csv"), newline="") as f:
        r = csv.reader(f)
        head = [h.split(" [")[0] for h in next(r)]
        col = {h: i for i, h in enumerate(head)}
        rows = [[float(x) for x in row] for row in r]
    return col, rows


def stage_times(out):
    col, rows = _read(out)
    t, st = col["t"], col["stage_i"]
    k, t1, t2, t3 = 0, None, None, None
    for a, b in zip(rows, rows[1:]):
        if b[t] < 0.05:
            continue
        if k == 0 and b[st] == 1 and a[st] == 0:
            t1, k = b[t], 1
        elif k == 1 and b[st] == 2:
            t2, k = b[t], 2
        elif k == 2 and b[st] == 0:
            t3, k = b[t], 3
            break
    if k != 3:
        raise KeyError("no complete inner-race passage after 50 ms in %s" % out)
    return t1, t2, t3


def quantities(out, ref=None):
    if ref is None:
        t1, t2, t3 = stage_times(out)
    else:
        t1 = stage_times(ref)[0]
        t2, t3 = t1 + 1.5e-4, t1 + 3.0e-4
    col, rows = _read(out)
    T, Q, F, A = col["t"], col["Qi_d"], col["Ft_i_d"], col["ay_r"]
    S, W = col["w_d"], col["W_d"]
    before = [r for r in rows if t1 - 3e-4 < r[T] < t1]
    wb, Wb = before[-1][S], before[-1][W]
    q = {"t1_ms": t1 * 1e3, "t2_ms": t2 * 1e3, "t3_ms": t3 * 1e3,
         "Qi_before": sum(r[Q] for r in before) / len(before),
         "Qi_min1": min(r[Q] for r in rows if t1 <= r[T] < t2),
         "Qi_max2": max(r[Q] for r in rows if t2 <= r[T] < t3),
         "Qi_after": max(r[Q] for r in rows if t3 <= r[T] < t3 + 3e-4),
         "Ft_max": max(abs(r[F]) for r in rows if t1 <= r[T] < t3),
         "ay_peak": max(abs(r[A]) for r in rows if t1 <= r[T] < t1 + 1e-3),
         "spin_dev": max(abs(r[S] - wb) for r in rows if t1 <= r[T] < t3 + 3e-4),
         "orbit_dev": max(abs(r[W] - Wb) for r in rows if t1 <= r[T] < t3 + 3e-4)}
    return q
