/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: computed order tracking (Fyfe & Munck 1997, MSSP 11(2):187-205; Randall & Antoni
 * 2011 sec. 3.1). Tachometer pulse times by a hysteresis threshold with linearly
 * interpolated crossings; the shaft angle as a monotone cubic (Fritsch & Carlson 1980, SIAM
 * J. Numer. Anal. 17:238-246, the slopes of MATLAB's pchip) of time against angle through
 * the pulses; an anti-alias low-pass whose cut-off follows the lowest shaft speed; the
 * low-passed record read at the times of equal angle increments by cubic convolution (Keys
 * 1981, IEEE TASSP 29:1153-1160, a = -1/2). Equations: docs/parts/signal.md. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spall/signal.h"

void spall_order_options_init(spall_order_options *o)
{
    memset(o, 0, sizeof *o);
    o->samples_per_rev = 0;
    o->cutoff_fraction = SPALL_ORDER_CUTOFF_FRACTION;
    o->filter_order = SPALL_ORDER_FILTER_ORDER;
}

spall_status spall_tach_pulses(const double *x, size_t n, double fs, double t0, double *times,
                               size_t cap, size_t *count, double *level_lo, double *level_hi)
{
    if (!x || !count || (!times && cap))
        return SPALL_ERROR(SPALL_EINVAL, "spall_tach_pulses: NULL argument");
    *count = 0;
    if (!(fs > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "tachometer: fs = %g Hz: must be > 0", fs);
    if (n < 2) return SPALL_ERROR(SPALL_EINVAL, "tachometer: %zu samples: need >= 2", n);
    double lo = x[0], hi = x[0];
    for (size_t i = 1; i < n; i++) {
        if (!isfinite(x[i]))
            return SPALL_ERROR(SPALL_EINVAL, "tachometer sample %zu is %g: must be finite", i + 1, x[i]);
        if (x[i] < lo) lo = x[i];
        if (x[i] > hi) hi = x[i];
    }
    double mid = 0.5 * (lo + hi), h = SPALL_TACH_HYSTERESIS * (hi - lo);
    double arm = mid - h, fire = mid + h;
    if (level_lo) *level_lo = arm;
    if (level_hi) *level_hi = fire;
    if (!(hi > lo)) return SPALL_OK; /* a constant channel: no pulse */
    /* armed once the signal is below mid - h; a pulse when it then rises above mid + h,
     * timed at its last upward crossing of mid (linear interpolation) */
    int armed = 0;
    size_t last_up = 0; /* index i with x[i-1] < mid <= x[i], 0 = none since arming */
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (x[i] <= arm) {
            armed = 1;
            last_up = 0;
            continue;
        }
        if (!armed) continue;
        if (i > 0 && x[i - 1] < mid && x[i] >= mid) last_up = i;
        if (x[i] >= fire && last_up > 0) {
            size_t k = last_up;
            double frac = (mid - x[k - 1]) / (x[k] - x[k - 1]);
            if (m < cap) times[m] = t0 + ((double)(k - 1) + frac) / fs;
            m++;
            armed = 0;
            last_up = 0;
        }
    }
    *count = m;
    return SPALL_OK;
}

/* Fritsch-Carlson slopes d[k] of the monotone cubic through (u[k], v[k]), u and v strictly
 * increasing (the three-point end formula and the harmonic-mean interior slopes of pchip). */
static void pchip_slopes(const double *u, const double *v, size_t n, double *d)
{
    if (n == 2) {
        d[0] = d[1] = (v[1] - v[0]) / (u[1] - u[0]);
        return;
    }
    for (size_t k = 1; k + 1 < n; k++) {
        double h0 = u[k] - u[k - 1], h1 = u[k + 1] - u[k];
        double s0 = (v[k] - v[k - 1]) / h0, s1 = (v[k + 1] - v[k]) / h1;
        double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
        d[k] = (s0 > 0 && s1 > 0) ? (w1 + w2) / (w1 / s0 + w2 / s1) : 0.0;
    }
    for (int e = 0; e < 2; e++) {
        /* the end interval h0 (slope s0) and its neighbour h1 (slope s1) */
        size_t a = e ? n - 2 : 0, b = e ? n - 3 : 1;
        double h0 = u[a + 1] - u[a], h1 = u[b + 1] - u[b];
        double s0 = (v[a + 1] - v[a]) / h0, s1 = (v[b + 1] - v[b]) / h1;
        double dk = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
        if (dk * s0 <= 0)
            dk = 0;
        else if (s0 * s1 <= 0 && fabs(dk) > fabs(3 * s0))
            dk = 3 * s0;
        d[e ? n - 1 : 0] = dk;
    }
}

/* Keys' cubic convolution (a = -1/2) of y[0..n-1] at the fractional index u, clamped ends. */
static double keys_cubic(const double *y, size_t n, double u)
{
    if (u <= 0) return y[0];
    if (u >= (double)(n - 1)) return y[n - 1];
    size_t i = (size_t)u;
    double s = u - (double)i;
    double p0 = y[i > 0 ? i - 1 : 0], p1 = y[i], p2 = y[i + 1], p3 = y[i + 2 < n ? i + 2 : n - 1];
    return p1 + 0.5 * s * (p2 - p0 + s * (2 * p0 - 5 * p1 + 4 * p2 - p3 + s * (3 * (p1 - p2) + p3 - p0)));
}

void spall_order_result_free(spall_order_result *r)
{
    if (!r) return;
    free(r->x);
    memset(r, 0, sizeof *r);
}

spall_status spall_order_resample(const double *x, size_t n, double fs, double t0, const double *kt,
                                  const double *krev, size_t nk, const spall_order_options *opt,
                                  spall_order_result *out)
{
    if (!x || !kt || !krev || !out) return SPALL_ERROR(SPALL_EINVAL, "spall_order_resample: NULL argument");
    memset(out, 0, sizeof *out);
    spall_order_options def;
    if (!opt) {
        spall_order_options_init(&def);
        opt = &def;
    }
    if (!(fs > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "order tracking: fs = %g Hz: must be > 0", fs);
    if (n < 4) return SPALL_ERROR(SPALL_EINVAL, "order tracking: %zu samples: need >= 4", n);
    if (nk < 2)
        return SPALL_ERROR(SPALL_EINVAL, "order tracking: %zu angle points (pulses): need >= 2", nk);
    if (!(opt->cutoff_fraction > 0.0 && opt->cutoff_fraction <= 1.0))
        return SPALL_ERROR(SPALL_ERANGE, "order tracking: anti-alias cut-off fraction %g: need (0, 1]",
                           opt->cutoff_fraction);
    if (opt->filter_order < 1 || opt->filter_order > 64)
        return SPALL_ERROR(SPALL_ERANGE, "order tracking: filter order %d: need 1..64", opt->filter_order);
    double fmin = INFINITY, fmax = 0.0;
    for (size_t k = 0; k + 1 < nk; k++) {
        double dt = kt[k + 1] - kt[k], dr = krev[k + 1] - krev[k];
        if (!(dt > 0.0) || !(dr > 0.0) || !isfinite(dt) || !isfinite(dr))
            return SPALL_ERROR(SPALL_EINVAL,
                               "order tracking: angle point %zu (t = %.9g s, %.9g rev) does not follow "
                               "point %zu (t = %.9g s, %.9g rev): time and angle must both increase",
                               k + 2, kt[k + 1], krev[k + 1], k + 1, kt[k], krev[k]);
        double f = dr / dt;
        if (f < fmin) fmin = f;
        if (f > fmax) fmax = f;
    }
    /* the part of the record the angle covers */
    double tend = t0 + (double)(n - 1) / fs;
    if (kt[0] > tend || kt[nk - 1] < t0)
        return SPALL_ERROR(SPALL_EINVAL,
                           "order tracking: the pulses (%.6g .. %.6g s) lie outside the record (%.6g .. %.6g s)",
                           kt[0], kt[nk - 1], t0, tend);
    int S = opt->samples_per_rev;
    if (S <= 0) {
        double s = ceil(fs / fmin);
        if (s > 1e7) return SPALL_ERROR(SPALL_ERANGE, "order tracking: the lowest speed %g rev/s at %g Hz "
                                                      "needs %g samples per revolution (at most 1e7)", fmin, fs, s);
        S = (int)s;
        S += S & 1;
    }
    if (S < 8) S = 8;
    /* angle span inside both the pulses and the record */
    double r_first = krev[0], r_last = krev[nk - 1];
    double revs = r_last - r_first;
    double nout_d = floor(revs * S) + 1.0;
    if (nout_d > (double)SPALL_ORDER_MAX_SAMPLES)
        return SPALL_ERROR(SPALL_ERANGE,
                           "order tracking: %.0f revolutions at %d samples per revolution is %.0f samples "
                           "(at most %zu)", revs, S, nout_d, (size_t)SPALL_ORDER_MAX_SAMPLES);
    size_t nout = (size_t)nout_d;
    double fc = opt->cutoff_fraction * 0.5 * S * fmin;
    int filtered = fc < 0.5 * fs;
    double *y = malloc(n * sizeof *y), *d = malloc(nk * sizeof *d), *xo = malloc(nout * sizeof *xo);
    if (!y || !d || !xo) {
        free(y);
        free(d);
        free(xo);
        return SPALL_ERROR(SPALL_ENOMEM, "order tracking of %zu samples: out of memory", n);
    }
    spall_status st = SPALL_OK;
    if (filtered) {
        /* the mean goes first, so that the circular filter does not ring at the record's ends */
        double mean = 0;
        for (size_t i = 0; i < n; i++) mean += x[i];
        mean /= (double)n;
        for (size_t i = 0; i < n; i++) y[i] = x[i] - mean;
        spall_filter *flt = NULL;
        st = spall_filter_create(n, &flt);
        if (!st) st = spall_filter_bandpass(flt, y, fs, 0.0, fc, opt->filter_order, y);
        spall_filter_free(flt);
        for (size_t i = 0; i < n; i++) y[i] += mean;
    } else {
        memcpy(y, x, n * sizeof *y);
    }
    if (st) {
        free(y);
        free(d);
        free(xo);
        return st;
    }
    pchip_slopes(krev, kt, nk, d);
    size_t seg = 0, kept = 0, first = 0;
    int started = 0;
    for (size_t j = 0; j < nout; j++) {
        double r = r_first + (double)j / S;
        if (r > r_last) r = r_last;
        while (seg + 2 < nk && r > krev[seg + 1]) seg++;
        double h = krev[seg + 1] - krev[seg], s = (r - krev[seg]) / h;
        double s2 = s * s, s3 = s2 * s;
        double t = (2 * s3 - 3 * s2 + 1) * kt[seg] + (s3 - 2 * s2 + s) * h * d[seg] +
                   (-2 * s3 + 3 * s2) * kt[seg + 1] + (s3 - s2) * h * d[seg + 1];
        if (t < t0 || t > tend) {
            if (started) break; /* past the record's end */
            first = j + 1;      /* before the record's start */
            continue;
        }
        started = 1;
        xo[kept++] = keys_cubic(y, n, (t - t0) * fs);
    }
    free(y);
    free(d);
    if (kept < 4) {
        free(xo);
        return SPALL_ERROR(SPALL_EINVAL, "order tracking: the pulses and the record overlap in %zu angle "
                                         "samples (need >= 4)", kept);
    }
    out->x = xo;
    out->n = kept;
    out->samples_per_rev = S;
    out->rev0 = r_first + (double)first / S;
    out->revolutions = (double)(kept - 1) / S;
    out->f_min = fmin;
    out->f_max = fmax;
    out->f_mean = revs / (kt[nk - 1] - kt[0]);
    out->cutoff_hz = filtered ? fc : 0.0;
    out->filter_order = filtered ? opt->filter_order : 0;
    out->cutoff_order = filtered ? fc / fmin : 0.0;
    return SPALL_OK;
}
