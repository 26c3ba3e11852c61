/* spall internal: cos and sin of a phase that grows linearly in time, phase0 + w t,
 * without a transcendental call per evaluation (issue 7: "no transcendental call per
 * element per evaluation").
 *
 * The phase axis is cut into N = SPALL_PHASOR_N anchors per revolution, at the phases
 * phase0 + sgn(w) 2 pi k / N, that is at the times t_k = k da, da = 2 pi / (N |w|). Their
 * cos/sin repeat every N anchors, so they are tabulated once (N libm pairs when the
 * phasor is set up, none afterwards). An evaluation takes the nearest anchor and adds the
 * rest theta = w (t - t_k), |theta| <= pi / N = 0.0031 rad, by the angle-addition formula
 * with cos/sin theta from their Taylor series (to theta^6 and theta^5: truncation below
 * 5e-22, far under one rounding). The last anchor is cached, but the result is a pure
 * function of t, so runs are reproducible whatever the order of the queries; it agrees with
 * cos/sin(phase0 + w t) to a few roundings of w t (tests/test_rotor2dof_fast.c). */
#ifndef SPALL_PHASOR_IMPL_H
#define SPALL_PHASOR_IMPL_H

#include <math.h>
#include <stdint.h>

#define SPALL_PHASOR_N 1024 /* chosen: anchors per revolution (a power of two), 16 KB */

typedef struct spall_phasor {
    double w, phase0;              /* rate (rad/s) and phase at t = 0 (rad)             */
    double da, inv_da;             /* anchor spacing in time (s), and its inverse       */
    double k, ta, ca, sa;          /* the last anchor used: index, time, cos, sin (a
                                      cache: the anchor depends on t alone)             */
    double tab[SPALL_PHASOR_N][2]; /* cos, sin of anchor k's phase, k mod N             */
} spall_phasor;

/* Set up for the phase phase0 + w t. */
static inline void spall_phasor_init(spall_phasor *p, double w, double phase0)
{
    const double step = 2.0 * M_PI / SPALL_PHASOR_N;
    p->w = w;
    p->phase0 = phase0;
    p->da = w != 0.0 ? step / fabs(w) : 0.0; /* w = 0: every t on anchor 0 */
    p->inv_da = w != 0.0 ? fabs(w) / step : 0.0;
    /* anchor k mod N (k < 0 included: two's complement) at phase0 + sgn(w) k step */
    const double sg = w < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < SPALL_PHASOR_N; k++) {
        /* k step reduced to (-pi, pi] first: the argument's rounding stays below 4e-16 */
        const int kk = k <= SPALL_PHASOR_N / 2 ? k : k - SPALL_PHASOR_N;
        const double a = phase0 + sg * (kk * step);
        p->tab[k][0] = cos(a);
        p->tab[k][1] = sin(a);
    }
    p->k = 0.0;
    p->ta = 0.0;
    p->ca = p->tab[0][0];
    p->sa = p->tab[0][1];
}

/* The anchor of x = t / da (nearest, ties to even; llrint is one SSE2 conversion with
 * -fno-math-errno, the build's flag): its time and cos/sin, from the cache when it is
 * the last one used (the usual case: a step moves a fraction of an anchor spacing, and
 * the cached time leaves the conversion off the data path), else from the table. */
static inline void spall_phasor_anchor(spall_phasor *p, double x, double *ta, double *ca,
                                       double *sa)
{
    const long long ki = llrint(x);
    const double k = (double)ki;
    if (k != p->k) {
        const double *a = p->tab[(uint64_t)ki & (SPALL_PHASOR_N - 1)];
        p->k = k;
        p->ta = k * p->da;
        p->ca = a[0];
        p->sa = a[1];
    }
    *ta = p->ta;
    *ca = p->ca;
    *sa = p->sa;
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
    double ta, ca, sa;
    spall_phasor_anchor(p, x, &ta, &ca, &sa);
    const double th = p->w * (t - ta), t2 = th * th;
    /* Taylor series of sin (to theta^5) and cos (to theta^6) in Horner form: the first
     * terms left out, theta^7/7! <= 5e-22 and theta^8/8! <= 3e-25 at |theta| <= pi/1024 */
    const double sn = th + th * t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0));
    const double cs = 1.0 + t2 * (-0.5 + t2 * (1.0 / 24.0 + t2 * (-1.0 / 720.0)));
    *c = ca * cs - sa * sn;
    *s = sa * cs + ca * sn;
}

/* Two lanes of doubles (GCC/Clang vector extension: SSE2 on x86-64, scalar elsewhere). */
typedef double spall_phasor_v2d __attribute__((vector_size(16)));

/* cos and sin at two times t1 and t2 (the fused kernels' t + h/2 and t + h): the
 * operations of spall_phasor_eval in two lanes, lane by lane the same IEEE operations,
 * so the same bits. */
static inline void spall_phasor_eval2(spall_phasor *p, double t1, double t2, double *c1,
                                      double *s1, double *c2, double *s2)
{
    const double x1 = t1 * p->inv_da, x2 = t2 * p->inv_da;
    if (!(fabs(x1) < 1e15 && fabs(x2) < 1e15)) {
        spall_phasor_eval(p, t1, c1, s1);
        spall_phasor_eval(p, t2, c2, s2);
        return;
    }
    double ta1, ca1, sa1, ta2, ca2, sa2;
    spall_phasor_anchor(p, x1, &ta1, &ca1, &sa1);
    spall_phasor_anchor(p, x2, &ta2, &ca2, &sa2);
    const spall_phasor_v2d t = {t1, t2}, w = {p->w, p->w}, ta = {ta1, ta2};
    const spall_phasor_v2d ca = {ca1, ca2}, sa = {sa1, sa2};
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
}

#endif
