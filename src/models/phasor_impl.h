/* spall internal: cos and sin of a phase that grows linearly in time, phase0 + w t,
 * without a transcendental call per evaluation (issue 7: "no transcendental call per
 * element per evaluation").
 *
 * The time axis is cut into anchors t_k = k da, da = SPALL_PHASOR_STEP / |w|; the exact
 * cos/sin of the anchor phase phase0 + w t_k is computed once per anchor (and kept while
 * evaluations stay near it), and the rest theta = w (t - t_k), |theta| <= 0.005 rad, is
 * added by the angle-addition formula with cos/sin theta from their Taylor series to
 * theta^6 (truncation below 2e-20, far under one rounding). The result is a pure
 * function of t (the anchor depends on t only, never on the order of the calls), so runs
 * are reproducible whatever the history of the queries, and it agrees with
 * cos/sin(phase0 + w t) to a few roundings (tests/test_phasor.c). */
#ifndef SPALL_PHASOR_IMPL_H
#define SPALL_PHASOR_IMPL_H

#include <math.h>

#define SPALL_PHASOR_STEP 0.01 /* chosen: anchor spacing in phase, rad (|theta| <= 0.005) */

typedef struct spall_phasor {
    double w, phase0;          /* rate (rad/s) and phase at t = 0 (rad)           */
    double da, inv_da;         /* anchor spacing in time (s), and its inverse     */
    double k;                  /* current anchor index (NAN: none yet)            */
    double ta, ca, sa;         /* its time, and cos/sin of its phase              */
} spall_phasor;

/* Set up for the phase phase0 + w t. */
static inline void spall_phasor_init(spall_phasor *p, double w, double phase0)
{
    p->w = w;
    p->phase0 = phase0;
    p->da = w != 0.0 ? SPALL_PHASOR_STEP / fabs(w) : INFINITY;
    p->inv_da = w != 0.0 ? fabs(w) / SPALL_PHASOR_STEP : 0.0;
    p->k = NAN;
    p->ta = 0.0;
    p->ca = cos(phase0);
    p->sa = sin(phase0);
}

/* cos and sin of phase0 + w t. */
static inline void spall_phasor_eval(spall_phasor *p, double t, double *c, double *s)
{
    const double x = t * p->inv_da;
    if (!(fabs(x) < 1e15)) { /* NaN, or beyond the anchor grid: the direct evaluation */
        *c = cos(p->phase0 + p->w * t);
        *s = sin(p->phase0 + p->w * t);
        return;
    }
    /* the nearest anchor (ties to even): llrint is one SSE2 conversion with
     * -fno-math-errno (the build's flag), no libm call */
    const double k = (double)llrint(x);
    if (k != p->k) {
        p->k = k;
        p->ta = k != 0.0 ? k * p->da : 0.0;
        const double a = p->phase0 + p->w * p->ta;
        p->ca = cos(a);
        p->sa = sin(a);
    }
    const double th = p->w * (t - p->ta), t2 = th * th;
    /* Taylor series of sin (to theta^5) and cos (to theta^6) in Horner form: the first
     * terms left out, theta^7/7! <= 1.6e-20 and theta^8/8! <= 1e-23 at |theta| <= 0.005,
     * lie 7000 times below half a rounding of 1 */
    const double sn = th + th * t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0));
    const double cs = 1.0 + t2 * (-0.5 + t2 * (1.0 / 24.0 + t2 * (-1.0 / 720.0)));
    *c = p->ca * cs - p->sa * sn;
    *s = p->sa * cs + p->ca * sn;
}

/* Two lanes of doubles (GCC/Clang vector extension: SSE2 on x86-64, scalar elsewhere). */
typedef double spall_phasor_v2d __attribute__((vector_size(16)));

/* cos and sin at two times t1 and t2 (the fused kernels' t + h/2 and t + h). When both
 * round to the current anchor: one two-lane evaluation of the operations of
 * spall_phasor_eval, lane by lane the same IEEE operations, so the same bits; otherwise
 * two calls of it. */
static inline void spall_phasor_eval2(spall_phasor *p, double t1, double t2, double *c1, double *s1,
                                      double *c2, double *s2)
{
    const double x1 = t1 * p->inv_da, x2 = t2 * p->inv_da;
    if (fabs(x1) < 1e15 && fabs(x2) < 1e15 && (double)llrint(x1) == p->k &&
        (double)llrint(x2) == p->k) {
        const spall_phasor_v2d t = {t1, t2}, w = {p->w, p->w}, ta = {p->ta, p->ta};
        const spall_phasor_v2d ca = {p->ca, p->ca}, sa = {p->sa, p->sa};
        const spall_phasor_v2d one = {1.0, 1.0}, m6 = {-1.0 / 6.0, -1.0 / 6.0},
                               i120 = {1.0 / 120.0, 1.0 / 120.0}, mh = {-0.5, -0.5},
                               i24 = {1.0 / 24.0, 1.0 / 24.0}, m720 = {-1.0 / 720.0, -1.0 / 720.0};
        const spall_phasor_v2d th = w * (t - ta), tt = th * th;
        const spall_phasor_v2d sn = th + th * tt * (m6 + tt * i120);
        const spall_phasor_v2d cs = one + tt * (mh + tt * (i24 + tt * m720));
        const spall_phasor_v2d c = ca * cs - sa * sn, s = sa * cs + ca * sn;
        *c1 = c[0];
        *s1 = s[0];
        *c2 = c[1];
        *s2 = s[1];
        return;
    }
    spall_phasor_eval(p, t1, c1, s1);
    spall_phasor_eval(p, t2, c2, s2);
}

#endif
