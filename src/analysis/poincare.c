/* spall: Poincare sections of uniformly sampled series, period detection, the closed-
 * curve test and the motion classification (include/spall/nonlinear.h).
 * Background: Moon, "Chaotic and Fractal Dynamics" (1992) ch. 2 and 5; Nayfeh &
 * Balachandran, "Applied Nonlinear Dynamics" (1995) ch. 5 (Poincare maps of forced
 * systems; a quasi-periodic orbit gives a closed invariant curve). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/nonlinear.h"

spall_status spall_series_columns(const double *x, size_t n, size_t n_ch, const size_t *cols, size_t n_cols,
                                  double *out)
{
    if (!x || !cols || !out || n_cols == 0) return SPALL_ERROR(SPALL_EINVAL, "series columns: NULL or empty argument");
    for (size_t j = 0; j < n_cols; j++)
        if (cols[j] >= n_ch)
            return SPALL_ERROR(SPALL_ERANGE, "series columns: column %zu: must be < %zu channels", cols[j], n_ch);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n_cols; j++) out[i * n_cols + j] = x[i * n_ch + cols[j]];
    return SPALL_OK;
}

static spall_status check_series(const double *x, size_t n, size_t n_ch, double dt, const char *who)
{
    if (!x) return SPALL_ERROR(SPALL_EINVAL, "%s: series is NULL", who);
    if (n < 2) return SPALL_ERROR(SPALL_EINVAL, "%s: %zu samples: need at least 2", who, n);
    if (n_ch == 0) return SPALL_ERROR(SPALL_EINVAL, "%s: 0 channels", who);
    if (!(dt > 0.0) || !isfinite(dt)) return SPALL_ERROR(SPALL_EINVAL, "%s: dt = %g s: must be > 0", who, dt);
    return SPALL_OK;
}

/* 4-point Lagrange weights at s in [0, 1) for nodes -1, 0, 1, 2. */
static void lagrange4(double s, double w[4])
{
    w[0] = -s * (s - 1.0) * (s - 2.0) / 6.0;
    w[1] = (s + 1.0) * (s - 1.0) * (s - 2.0) / 2.0;
    w[2] = -(s + 1.0) * s * (s - 2.0) / 2.0;
    w[3] = (s + 1.0) * s * (s - 1.0) / 6.0;
}

/* channel c (or every channel when c == SIZE_MAX) at u = (t - t0)/dt in [0, n-1] */
static void interp_at(const double *x, size_t n, size_t n_ch, double u, size_t c, double *out)
{
    if (u < 0.0) u = 0.0;
    if (u > (double)(n - 1)) u = (double)(n - 1);
    size_t i = (size_t)floor(u);
    if (i >= n - 1) i = n - 2;
    double s = u - (double)i;
    size_t c0 = c == SIZE_MAX ? 0 : c, c1 = c == SIZE_MAX ? n_ch : c + 1;
    if (i == 0 || i + 2 >= n) { /* linear at the ends */
        for (size_t k = c0; k < c1; k++)
            out[k - c0] = (1.0 - s) * x[i * n_ch + k] + s * x[(i + 1) * n_ch + k];
        return;
    }
    double w[4];
    lagrange4(s, w);
    for (size_t k = c0; k < c1; k++)
        out[k - c0] = w[0] * x[(i - 1) * n_ch + k] + w[1] * x[i * n_ch + k] + w[2] * x[(i + 1) * n_ch + k] +
                      w[3] * x[(i + 2) * n_ch + k];
}

spall_status spall_series_interp(const double *x, size_t n, size_t n_ch, double t0, double dt, double t,
                                 double *out)
{
    spall_status s = check_series(x, n, n_ch, dt, "series interpolation");
    if (s) return s;
    double tend = t0 + (double)(n - 1) * dt;
    if (!(t >= t0 - 1e-9 * dt && t <= tend + 1e-9 * dt))
        return SPALL_ERROR(SPALL_ERANGE, "series interpolation at t = %.12g s: must be within [%.12g, %.12g] s", t,
                           t0, tend);
    interp_at(x, n, n_ch, (t - t0) / dt, SIZE_MAX, out);
    return SPALL_OK;
}

spall_status spall_poincare_stroboscopic(const double *x, size_t n, size_t n_ch, double t0, double dt,
                                         double t_first, double period, double *p, size_t cap, size_t *n_out)
{
    spall_status s = check_series(x, n, n_ch, dt, "stroboscopic section");
    if (s) return s;
    if (!p || !n_out) return SPALL_ERROR(SPALL_EINVAL, "stroboscopic section: NULL output");
    if (!(period > 0.0) || !isfinite(period))
        return SPALL_ERROR(SPALL_EINVAL, "stroboscopic section: period = %g s: must be > 0", period);
    if (period < dt)
        return SPALL_ERROR(SPALL_ERANGE, "stroboscopic section: period %g s is shorter than the sample interval %g s",
                           period, dt);
    if (!isfinite(t_first)) return SPALL_ERROR(SPALL_EINVAL, "stroboscopic section: t_first is not finite");
    double tend = t0 + (double)(n - 1) * dt;
    size_t k = 0;
    if (t_first < t0) t_first += ceil((t0 - t_first) / period) * period;
    for (;; k++) {
        double t = t_first + (double)k * period;
        if (t > tend + 1e-9 * dt || k >= cap) break;
        interp_at(x, n, n_ch, (t - t0) / dt, SIZE_MAX, p + k * n_ch);
    }
    *n_out = k;
    return SPALL_OK;
}

spall_status spall_poincare_crossings(const double *x, size_t n, size_t n_ch, double t0, double dt,
                                      size_t channel, double level, int dir, double *p, double *t_cross,
                                      size_t cap, size_t *n_out)
{
    spall_status s = check_series(x, n, n_ch, dt, "crossing section");
    if (s) return s;
    if (!p || !n_out) return SPALL_ERROR(SPALL_EINVAL, "crossing section: NULL output");
    if (channel >= n_ch)
        return SPALL_ERROR(SPALL_ERANGE, "crossing section: channel %zu: must be < %zu", channel, n_ch);
    if (dir < -1 || dir > 1) return SPALL_ERROR(SPALL_EINVAL, "crossing section: direction %d: must be -1, 0 or +1", dir);
    size_t m = 0;
    for (size_t i = 0; i + 1 < n && m < cap; i++) {
        double a = x[i * n_ch + channel] - level, b = x[(i + 1) * n_ch + channel] - level;
        int up = a < 0.0 && b >= 0.0, down = a > 0.0 && b <= 0.0;
        if (!((up && dir >= 0) || (down && dir <= 0))) continue;
        /* bisection on the cubic interpolant over [i, i+1] (in sample units) */
        double lo = (double)i, hi = (double)(i + 1), glo = a;
        for (int it = 0; it < 60 && hi - lo > 1e-12; it++) {
            double mid = 0.5 * (lo + hi), g;
            interp_at(x, n, n_ch, mid, channel, &g);
            g -= level;
            if ((glo < 0.0) == (g < 0.0) && g != 0.0) {
                lo = mid;
                glo = g;
            } else {
                hi = mid;
            }
        }
        double u = 0.5 * (lo + hi);
        interp_at(x, n, n_ch, u, SIZE_MAX, p + m * n_ch);
        if (t_cross) t_cross[m] = t0 + u * dt;
        m++;
    }
    *n_out = m;
    return SPALL_OK;
}

static double point_scale(const double *p, size_t n, size_t dim)
{
    double maxabs = 0.0, spread = 0.0;
    for (size_t j = 0; j < dim; j++) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t k = 0; k < n; k++) {
            double v = p[k * dim + j];
            lo = fmin(lo, v);
            hi = fmax(hi, v);
            maxabs = fmax(maxabs, fabs(v));
        }
        spread = fmax(spread, hi - lo);
    }
    return fmax(maxabs, spread);
}

/* max_k |p_k - p_{k+np}|_inf over k in [k0, k1) */
static double mismatch(const double *p, size_t dim, size_t np, size_t k0, size_t k1)
{
    double m = 0.0;
    for (size_t k = k0; k < k1; k++)
        for (size_t j = 0; j < dim; j++) m = fmax(m, fabs(p[k * dim + j] - p[(k + np) * dim + j]));
    return m;
}

static spall_status check_points(const double *p, size_t n, size_t dim, const char *who)
{
    if (!p) return SPALL_ERROR(SPALL_EINVAL, "%s: points are NULL", who);
    if (dim == 0) return SPALL_ERROR(SPALL_EINVAL, "%s: dimension 0", who);
    for (size_t i = 0; i < n * dim; i++)
        if (!isfinite(p[i])) return SPALL_ERROR(SPALL_EINVAL, "%s: point %zu is not finite", who, i / dim);
    return SPALL_OK;
}

spall_status spall_period_detect(const double *p, size_t n, size_t dim, size_t max_period, double rtol,
                                 size_t *period)
{
    spall_status s = check_points(p, n, dim, "period detection");
    if (s) return s;
    if (!period) return SPALL_ERROR(SPALL_EINVAL, "period detection: period is NULL");
    if (!(rtol > 0.0 && rtol < 1.0))
        return SPALL_ERROR(SPALL_ERANGE, "period detection: rtol = %g: must be in (0, 1)", rtol);
    if (max_period == 0) return SPALL_ERROR(SPALL_EINVAL, "period detection: max_period = 0: must be >= 1");
    *period = 0;
    if (n < 3) return SPALL_ERROR(SPALL_EINVAL, "period detection: %zu points: need at least 3", n);
    double tol = rtol * point_scale(p, n, dim);
    for (size_t np = 1; np <= max_period && 2 * np + 1 <= n; np++)
        if (mismatch(p, dim, np, 0, n - np) <= tol) {
            *period = np;
            break;
        }
    return SPALL_OK;
}

typedef struct ang_r {
    double a, r;
} ang_r;

static int cmp_ang(const void *x, const void *y)
{
    double a = ((const ang_r *)x)->a, b = ((const ang_r *)y)->a;
    return (a > b) - (a < b);
}

/* Centroid and RMS spread of components 0 and 1; 0 when either spread is zero (the points
 * lie on a line or coincide: no 2-D shape). */
static int centre_scale(const double *p, size_t n, size_t dim, double *cx, double *cy, double *sx,
                        double *sy)
{
    double mx = 0.0, my = 0.0, vx = 0.0, vy = 0.0;
    for (size_t k = 0; k < n; k++) {
        mx += p[k * dim];
        my += p[k * dim + 1];
    }
    mx /= (double)n;
    my /= (double)n;
    for (size_t k = 0; k < n; k++) {
        vx += (p[k * dim] - mx) * (p[k * dim] - mx);
        vy += (p[k * dim + 1] - my) * (p[k * dim + 1] - my);
    }
    *cx = mx;
    *cy = my;
    *sx = sqrt(vx / (double)n);
    *sy = sqrt(vy / (double)n);
    return *sx > 0.0 && *sy > 0.0;
}

spall_status spall_poincare_closed_curve(const double *p, size_t n, size_t dim, double *roughness)
{
    spall_status s = check_points(p, n, dim, "closed-curve test");
    if (s) return s;
    if (dim < 2) return SPALL_ERROR(SPALL_EINVAL, "closed-curve test: dimension %zu: need 2 or more", dim);
    if (n < 8) return SPALL_ERROR(SPALL_EINVAL, "closed-curve test: %zu points: need at least 8", n);
    if (!roughness) return SPALL_ERROR(SPALL_EINVAL, "closed-curve test: roughness is NULL");
    double cx, cy, sx, sy;
    if (!centre_scale(p, n, dim, &cx, &cy, &sx, &sy)) {
        *roughness = INFINITY;
        return SPALL_OK;
    }
    ang_r *v = malloc(n * sizeof *v);
    if (!v) return SPALL_ERROR(SPALL_ENOMEM, "closed-curve test: %zu points", n);
    double rmean = 0.0;
    for (size_t k = 0; k < n; k++) {
        /* normalise each axis by its RMS so that an ellipse is treated like a circle */
        double dx = (p[k * dim] - cx) / sx, dy = (p[k * dim + 1] - cy) / sy;
        v[k].a = atan2(dy, dx);
        v[k].r = hypot(dx, dy);
        rmean += v[k].r;
    }
    rmean /= (double)n;
    qsort(v, n, sizeof *v, cmp_ang);
    double acc = 0.0;
    for (size_t k = 0; k < n; k++) {
        double d = v[(k + 1) % n].r - v[k].r;
        acc += d * d;
    }
    free(v);
    *roughness = sqrt(acc / (double)n) / rmean;
    return SPALL_OK;
}

static int cmp_dbl(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* Steps: scale both axes by their RMS about the centroid; for each point the two nearest
 * others (brute force); the cosine between the two neighbour vectors; the median. */
spall_status spall_poincare_curve_alignment(const double *p, size_t n, size_t dim, double *median_cos)
{
    spall_status s = check_points(p, n, dim, "curve alignment test");
    if (s) return s;
    if (dim < 2) return SPALL_ERROR(SPALL_EINVAL, "curve alignment test: dimension %zu: need 2 or more", dim);
    if (n < 8) return SPALL_ERROR(SPALL_EINVAL, "curve alignment test: %zu points: need at least 8", n);
    if (!median_cos) return SPALL_ERROR(SPALL_EINVAL, "curve alignment test: median_cos is NULL");
    double cx, cy, sx, sy;
    if (!centre_scale(p, n, dim, &cx, &cy, &sx, &sy)) {
        *median_cos = NAN; /* the points lie on a line or coincide: no 2-D shape */
        return SPALL_OK;
    }
    double *cs = malloc(n * sizeof *cs);
    if (!cs) return SPALL_ERROR(SPALL_ENOMEM, "curve alignment test: %zu points", n);
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        const double xi = (p[i * dim] - cx) / sx, yi = (p[i * dim + 1] - cy) / sy;
        double d1 = INFINITY, d2 = INFINITY;
        double v1x = 0, v1y = 0, v2x = 0, v2y = 0;
        for (size_t j = 0; j < n; j++) {
            if (j == i) continue;
            const double dx = (p[j * dim] - cx) / sx - xi, dy = (p[j * dim + 1] - cy) / sy - yi;
            const double d = dx * dx + dy * dy;
            if (!(d > 0.0)) continue; /* a repeated point */
            if (d < d1) {
                d2 = d1;
                v2x = v1x;
                v2y = v1y;
                d1 = d;
                v1x = dx;
                v1y = dy;
            } else if (d < d2) {
                d2 = d;
                v2x = dx;
                v2y = dy;
            }
        }
        if (isfinite(d2)) cs[m++] = (v1x * v2x + v1y * v2y) / sqrt(d1 * d2);
    }
    if (m < 8) {
        free(cs);
        *median_cos = NAN;
        return SPALL_OK;
    }
    qsort(cs, m, sizeof *cs, cmp_dbl);
    *median_cos = m % 2 ? cs[m / 2] : 0.5 * (cs[m / 2 - 1] + cs[m / 2]);
    free(cs);
    return SPALL_OK;
}

const char *spall_motion_str(spall_motion m)
{
    switch (m) {
#define SPALL_X_MSTR(name, text)                                                                   \
    case name:                                                                                     \
        return text;
        SPALL_MOTION_LIST(SPALL_X_MSTR)
#undef SPALL_X_MSTR
    }
    return "unknown";
}

spall_motion_opts spall_motion_opts_default(void)
{
    spall_motion_opts o;
    memset(&o, 0, sizeof o);
    o.period_rtol = 1e-4;
    o.max_period = 64;
    o.sample_period = 1.0;
    o.lyapunov = NAN;
    o.chaos_threshold = 0.05;
    o.curve_threshold = 0.05;
    o.align_threshold = -0.9;
    o.f_forcing1 = 0.0;
    o.f_forcing2 = 0.0;
    o.max_ratio_q = 64;
    return o;
}

/* f2/f1 = p/q with q <= qmax (to 1e-9 relative)? */
static int commensurate(double f1, double f2, size_t qmax, size_t *p_out, size_t *q_out)
{
    double r = f2 / f1;
    for (size_t q = 1; q <= qmax; q++) {
        double pr = round(r * (double)q);
        if (pr >= 1.0 && fabs(r * (double)q - pr) <= 1e-9 * r * (double)q) {
            *p_out = (size_t)pr;
            *q_out = q;
            return 1;
        }
    }
    return 0;
}

/* Steps: period-n on all points; period-n on the second half (settled); a mismatch that
 * still shrinks (transient); two incommensurate forcings; lambda (given, or Rosenstein
 * on the points as a map); chaotic when lambda T > threshold; quasi-periodic when
 * lambda T <= threshold and the set is a closed curve (or 1-D points); else unresolved. */
spall_status spall_motion_classify(const double *p, size_t n, size_t dim, const spall_motion_opts *opts,
                                   spall_motion_info *out)
{
    spall_status s = check_points(p, n, dim, "motion classification");
    if (s) return s;
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "motion classification: out is NULL");
    spall_motion_opts o = opts ? *opts : spall_motion_opts_default();
    if (!(o.sample_period > 0.0))
        return SPALL_ERROR(SPALL_EINVAL, "motion classification: sample_period = %g s: must be > 0", o.sample_period);
    if (n < 16)
        return SPALL_ERROR(SPALL_EINVAL, "motion classification: %zu Poincare points: need at least 16", n);
    memset(out, 0, sizeof *out);
    out->lyapunov = NAN;
    out->roughness = NAN;
    out->alignment = NAN;

    size_t np = 0;
    s = spall_period_detect(p, n, dim, o.max_period, o.period_rtol, &np);
    if (s) return s;
    if (np) {
        out->type = SPALL_MOTION_PERIODIC;
        out->period = np;
        snprintf(out->reason, sizeof out->reason, "period-%zu: %zu points repeat every %zu to rtol %g", np, n, np,
                 o.period_rtol);
        return SPALL_OK;
    }
    size_t h = n / 2;
    s = spall_period_detect(p + h * dim, n - h, dim, o.max_period, o.period_rtol, &np);
    if (s) return s;
    if (np) {
        out->type = SPALL_MOTION_PERIODIC;
        out->period = np;
        snprintf(out->reason, sizeof out->reason, "period-%zu in the last %zu of %zu points (settled)", np, n - h, n);
        return SPALL_OK;
    }
    /* transient: for some n_p the mismatch of the last quarter is 10x below the first
     * quarter's and within 100x the tolerance: still converging to a period-n_p orbit */
    double scale = point_scale(p, n, dim);
    size_t q = n / 4;
    for (size_t k = 1; k <= o.max_period && q > k; k++) {
        double m1 = mismatch(p, dim, k, 0, q - k), m4 = mismatch(p, dim, k, n - q, n - k);
        if (m4 < 100.0 * o.period_rtol * scale && m4 < 0.1 * m1) {
            out->type = SPALL_MOTION_TRANSIENT;
            out->period = k;
            snprintf(out->reason, sizeof out->reason,
                     "still converging to period-%zu: mismatch %.3g in the first quarter, %.3g in the last "
                     "(tolerance %.3g): integrate longer", k, m1, m4, o.period_rtol * scale);
            return SPALL_OK;
        }
    }
    if (o.f_forcing1 > 0.0 && o.f_forcing2 > 0.0) {
        size_t pp, qq;
        if (!commensurate(o.f_forcing1, o.f_forcing2, o.max_ratio_q, &pp, &qq)) {
            out->type = SPALL_MOTION_TWO_FORCINGS;
            snprintf(out->reason, sizeof out->reason,
                     "two forcings %.9g Hz and %.9g Hz are incommensurate (no p/q with q <= %zu): a "
                     "stroboscopic section at one of them cannot close", o.f_forcing1, o.f_forcing2, o.max_ratio_q);
            return SPALL_OK;
        }
    }
    double lam = o.lyapunov;
    const char *lsrc = "given";
    if (isnan(lam)) {
        size_t khi = n / 20 < 8 ? n / 20 : 8;
        if (khi < 2) khi = 2;
        s = spall_lyapunov_rosenstein(p, n, dim, 1, 1, o.sample_period, 1, 0, khi, &lam, NULL);
        if (s) return s;
        lsrc = "Rosenstein on the section";
    }
    out->lyapunov = lam;
    double lt = lam * o.sample_period;
    if (lt > o.chaos_threshold) {
        out->type = SPALL_MOTION_CHAOTIC;
        snprintf(out->reason, sizeof out->reason, "largest Lyapunov exponent %.4g 1/s (%s): %.3g per period > %g", lam,
                 lsrc, lt, o.chaos_threshold);
        return SPALL_OK;
    }
    if (dim >= 2) {
        s = spall_poincare_closed_curve(p, n, dim, &out->roughness);
        if (s) return s;
        if (out->roughness < o.curve_threshold) {
            out->type = SPALL_MOTION_QUASIPERIODIC;
            snprintf(out->reason, sizeof out->reason,
                     "Lyapunov %.3g per period (%s) <= %g and the section is a closed curve (roughness %.3g)", lt, lsrc,
                     o.chaos_threshold, out->roughness);
            return SPALL_OK;
        }
        /* a torus whose section is k loops visited in turn is no single closed curve
         * about the centroid, but its points still lie on curves */
        s = spall_poincare_curve_alignment(p, n, dim, &out->alignment);
        if (s) return s;
        if (out->alignment < o.align_threshold) {
            out->type = SPALL_MOTION_QUASIPERIODIC;
            snprintf(out->reason, sizeof out->reason,
                     "Lyapunov %.3g per period (%s) <= %g and the section lies on curves (nearest neighbours "
                     "opposite: median cos %.3f)", lt, lsrc, o.chaos_threshold, out->alignment);
            return SPALL_OK;
        }
        out->type = SPALL_MOTION_UNRESOLVED;
        snprintf(out->reason, sizeof out->reason,
                 "not periodic, Lyapunov %.3g per period (%s) <= %g, but the section is no closed curve "
                 "(roughness %.3g, nearest-neighbour cos %.2f)", lt, lsrc, o.chaos_threshold, out->roughness,
                 out->alignment);
        return SPALL_OK;
    }
    out->type = SPALL_MOTION_QUASIPERIODIC;
    snprintf(out->reason, sizeof out->reason, "not periodic and Lyapunov %.3g per period (%s) <= %g", lt, lsrc,
             o.chaos_threshold);
    return SPALL_OK;
}
