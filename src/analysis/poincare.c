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
    o.lyapunov_lo = NAN;
    o.lyapunov_hi = NAN;
    o.contract_tol = 1e-2;
    o.contract_ratio = 0.8;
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

/* per component: max(|p|, spread) of that component (1 where the component is 0 throughout) */
static void component_scales(const double *p, size_t n, size_t dim, double *sc)
{
    for (size_t j = 0; j < dim; j++) {
        double lo = INFINITY, hi = -INFINITY, ma = 0.0;
        for (size_t k = 0; k < n; k++) {
            double v = p[k * dim + j];
            lo = fmin(lo, v);
            hi = fmax(hi, v);
            ma = fmax(ma, fabs(v));
        }
        sc[j] = fmax(ma, hi - lo);
        if (!(sc[j] > 0.0)) sc[j] = 1.0;
    }
}

/* Contraction toward a period-np set: d_k = max_j |p_kj - p_(k+np)j| / sc_j for
 * k = 0..n-np-1; the last quarter's maximum <= tol and the geometric mean of the last
 * quarter <= ratio_max times the first quarter's. The first such np (smallest). */
static int contraction(const double *p, size_t n, size_t dim, const double *sc, size_t max_period, double tol,
                       double ratio_max, size_t *np_out, double *ratio_out, double *last_out)
{
    for (size_t np = 1; np <= max_period && n >= np + 8; np++) {
        size_t nd = n - np, q = nd / 4;
        double l1 = 0.0, l4 = 0.0, m4 = 0.0;
        for (size_t k = 0; k < nd; k++) {
            double d = 0.0;
            for (size_t j = 0; j < dim; j++) d = fmax(d, fabs(p[k * dim + j] - p[(k + np) * dim + j]) / sc[j]);
            if (k < q) l1 += log(d > 0.0 ? d : DBL_MIN);
            if (k >= nd - q) {
                l4 += log(d > 0.0 ? d : DBL_MIN);
                m4 = fmax(m4, d);
            }
        }
        double ratio = exp((l4 - l1) / (double)q);
        if (m4 <= tol && ratio <= ratio_max) {
            *np_out = np;
            *ratio_out = ratio;
            *last_out = m4;
            return 1;
        }
    }
    return 0;
}

/* least-squares slope of curve[0..w] against k */
static double window_slope(const double *curve, size_t w)
{
    double sk = 0, sy = 0, skk = 0, sky = 0, m = 0;
    for (size_t k = 0; k <= w; k++) {
        if (!isfinite(curve[k])) continue;
        sk += (double)k;
        sy += curve[k];
        skk += (double)k * (double)k;
        sky += (double)k * curve[k];
        m += 1.0;
    }
    double den = m * skk - sk * sk;
    return m >= 2 && den > 0.0 ? (m * sky - sk * sy) / den : NAN;
}

/* Steps: Rosenstein on the points as a map (one <ln d(k)> curve to k = 8; slopes over
 * the windows k = 0..2, 4, 6, 8 give the spread; the central estimate is the window
 * 0..clamp(n/20, 2, 8)); period-n on all points, then on the second half (repetition);
 * contraction toward a period-n set; two incommensurate forcings; the closed-curve and
 * curve-alignment measures; chaotic when lambda T exceeds the threshold over the whole
 * spread of the deciding estimate (Benettin when given, else Rosenstein) and the section
 * is no closed curve; quasi-periodic when lambda T <= threshold and the section is a
 * closed curve or lies on curves (or the points are 1-D); else unresolved. */
static spall_status motion_classify(const double *p, size_t n, size_t dim, const spall_motion_opts *opts,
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
    out->lyapunov = out->lyapunov_lo = out->lyapunov_hi = NAN;
    out->rosenstein = out->rosenstein_lo = out->rosenstein_hi = NAN;
    out->benettin = o.lyapunov;
    out->benettin_lo = isnan(o.lyapunov) ? NAN : o.lyapunov_lo;
    out->benettin_hi = isnan(o.lyapunov) ? NAN : o.lyapunov_hi;
    out->mismatch_ratio = NAN;
    out->roughness = NAN;
    out->alignment = NAN;
    snprintf(out->decided_by, sizeof out->decided_by, "none");
    const double T = o.sample_period;

    /* Rosenstein estimates (reported whatever decides) */
    {
        double curve[9], lam_all = NAN;
        if (spall_lyapunov_rosenstein(p, n, dim, 1, 1, T, 1, 0, 8, &lam_all, curve) == SPALL_OK) {
            size_t wc = n / 20;
            if (wc < 2) wc = 2;
            if (wc > 8) wc = 8;
            out->rosenstein = window_slope(curve, wc) / T;
            out->rosenstein_lo = INFINITY;
            out->rosenstein_hi = -INFINITY;
            for (size_t w = 2; w <= 8; w += 2) {
                double v = window_slope(curve, w) / T;
                if (!isfinite(v)) continue;
                out->rosenstein_lo = fmin(out->rosenstein_lo, v);
                out->rosenstein_hi = fmax(out->rosenstein_hi, v);
            }
            if (!isfinite(out->rosenstein) || !isfinite(out->rosenstein_lo))
                out->rosenstein = out->rosenstein_lo = out->rosenstein_hi = NAN;
        }
    }

    size_t np = 0;
    s = spall_period_detect(p, n, dim, o.max_period, o.period_rtol, &np);
    if (s) return s;
    if (np) {
        out->type = SPALL_MOTION_PERIODIC;
        out->period = np;
        snprintf(out->decided_by, sizeof out->decided_by, "repetition");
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
        snprintf(out->decided_by, sizeof out->decided_by, "repetition");
        snprintf(out->reason, sizeof out->reason, "period-%zu in the last %zu of %zu points (settled)", np, n - h, n);
        return SPALL_OK;
    }
    double *sc = malloc(dim * sizeof *sc);
    if (!sc) return SPALL_ERROR(SPALL_ENOMEM, "motion classification: %zu components", dim);
    component_scales(p, n, dim, sc);
    double ratio = NAN, last = NAN;
    int con = contraction(p, n, dim, sc, o.max_period, o.contract_tol, o.contract_ratio, &np, &ratio, &last);
    free(sc);
    if (con) {
        out->type = SPALL_MOTION_PERIODIC;
        out->period = np;
        out->mismatch_ratio = ratio;
        snprintf(out->decided_by, sizeof out->decided_by, "contraction");
        snprintf(out->reason, sizeof out->reason,
                 "converging to period-%zu: mismatch %.2g of the scale in the last quarter (<= %g), %.2g x the "
                 "first quarter's", np, last, o.contract_tol, ratio);
        return SPALL_OK;
    }
    if (o.f_forcing1 > 0.0 && o.f_forcing2 > 0.0) {
        size_t pp, qq;
        if (!commensurate(o.f_forcing1, o.f_forcing2, o.max_ratio_q, &pp, &qq)) {
            out->type = SPALL_MOTION_TWO_FORCINGS;
            snprintf(out->decided_by, sizeof out->decided_by, "two forcings");
            snprintf(out->reason, sizeof out->reason,
                     "two forcings %.9g Hz and %.9g Hz are incommensurate (no p/q with q <= %zu): a "
                     "stroboscopic section at one of them cannot close", o.f_forcing1, o.f_forcing2, o.max_ratio_q);
            return SPALL_OK;
        }
    }
    /* the deciding exponent and its spread */
    const char *lsrc;
    double lam, lo, hi;
    if (!isnan(o.lyapunov)) {
        lsrc = "Benettin";
        lam = o.lyapunov;
        lo = isnan(o.lyapunov_lo) ? lam : fmin(lam, o.lyapunov_lo);
        hi = isnan(o.lyapunov_hi) ? lam : fmax(lam, o.lyapunov_hi);
    } else {
        lsrc = "Rosenstein";
        lam = out->rosenstein;
        lo = out->rosenstein_lo;
        hi = out->rosenstein_hi;
    }
    out->lyapunov = lam;
    out->lyapunov_lo = lo;
    out->lyapunov_hi = hi;
    if (dim >= 2) {
        s = spall_poincare_closed_curve(p, n, dim, &out->roughness);
        if (s) return s;
        s = spall_poincare_curve_alignment(p, n, dim, &out->alignment);
        if (s) return s;
    }
    const int closed = dim >= 2 && out->roughness < o.curve_threshold;
    const int aligned = dim >= 2 && out->alignment < o.align_threshold;
    if (isnan(lam)) {
        out->type = SPALL_MOTION_UNRESOLVED;
        snprintf(out->reason, sizeof out->reason, "not periodic and no Lyapunov estimate (Rosenstein failed)");
        return SPALL_OK;
    }
    if (lam * T > o.chaos_threshold) {
        if (!(lo * T > o.chaos_threshold)) {
            out->type = SPALL_MOTION_UNRESOLVED;
            snprintf(out->reason, sizeof out->reason,
                     "not periodic; Lyapunov (%s) %.4g 1/s but its spread %.3g..%.3g 1/s straddles the "
                     "threshold %g per period: integrate longer", lsrc, lam, lo, hi, o.chaos_threshold);
            return SPALL_OK;
        }
        if (closed) {
            out->type = SPALL_MOTION_UNRESOLVED;
            snprintf(out->reason, sizeof out->reason,
                     "Lyapunov (%s) %.4g 1/s > 0 but the section closes as a curve (roughness %.3g)", lsrc, lam,
                     out->roughness);
            return SPALL_OK;
        }
        out->type = SPALL_MOTION_CHAOTIC;
        snprintf(out->decided_by, sizeof out->decided_by, "Lyapunov (%s)", lsrc);
        snprintf(out->reason, sizeof out->reason,
                 "largest Lyapunov exponent %.4g 1/s (%s, spread %.3g..%.3g): %.3g per period > %g; the section "
                 "neither repeats nor closes", lam, lsrc, lo, hi, lam * T, o.chaos_threshold);
        return SPALL_OK;
    }
    const double lt = lam * T;
    if (dim >= 2) {
        if (closed) {
            out->type = SPALL_MOTION_QUASIPERIODIC;
            snprintf(out->decided_by, sizeof out->decided_by, "closed curve");
            snprintf(out->reason, sizeof out->reason,
                     "Lyapunov %.3g per period (%s) <= %g and the section is a closed curve (roughness %.3g)", lt, lsrc,
                     o.chaos_threshold, out->roughness);
            return SPALL_OK;
        }
        /* a torus whose section is k loops visited in turn is no single closed curve
         * about the centroid, but its points still lie on curves */
        if (aligned) {
            out->type = SPALL_MOTION_QUASIPERIODIC;
            snprintf(out->decided_by, sizeof out->decided_by, "curve alignment");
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
    snprintf(out->decided_by, sizeof out->decided_by, "Lyapunov (%s)", lsrc);
    snprintf(out->reason, sizeof out->reason, "not periodic and Lyapunov %.3g per period (%s) <= %g", lt, lsrc,
             o.chaos_threshold);
    return SPALL_OK;
}

spall_status spall_motion_classify(const double *p, size_t n, size_t dim, const spall_motion_opts *opts,
                                   spall_motion_info *out)
{
    spall_status s = motion_classify(p, n, dim, opts, out);
    if (s || !opts || !opts->random_forcing) return s;
    /* a randomly forced system has no deterministic motion type: a section that does not
     * repeat is irregular by construction (its Lyapunov estimate measures the forcing) */
    if (out->type == SPALL_MOTION_CHAOTIC || out->type == SPALL_MOTION_QUASIPERIODIC ||
        out->type == SPALL_MOTION_UNRESOLVED) {
        const char *what = spall_motion_str(out->type);
        out->type = SPALL_MOTION_RANDOM;
        out->period = 0;
        snprintf(out->decided_by, sizeof out->decided_by, "random forcing");
        snprintf(out->reason, sizeof out->reason,
                 "the model's forcing is random: a section that does not repeat is irregular by "
                 "construction, no deterministic type applies (section tests alone: %s)", what);
    }
    return SPALL_OK;
}
