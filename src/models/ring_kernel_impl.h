/* spall: the element-loop kernel of ring models (internal, never installed).
 *
 * One evaluation of the contact forces of Z rolling elements on a ring whose centre is
 * displaced by (x, y) (seed 000 = Zhao et al. 2019, eqs. 9-13; Rafsanjani et al. 2009):
 *
 *   cos phi_j = c1 cj[j] - s1 sj[j],  sin phi_j = s1 cj[j] + c1 sj[j]
 *   delta_j   = (x cos phi_j + y sin phi_j) - (off[j] + drop[j])
 *   Q_j       = (K max(delta_j, 0)) sqrt(max(delta_j, 0))         (n = 1.5)
 *   Q_x = sum_j Q_j cos phi_j,  Q_y = sum_j Q_j sin phi_j,  n_loaded = #{delta_j > 0}
 *
 * (c1, s1) = (cos, sin) of element 1's azimuth: the only transcendental calls of an
 * evaluation, made by the caller. cj, sj are cos, sin of 2 pi j / Z, tabulated once, so
 * the angles are exact to rounding (no recurrence that accumulates error). The element
 * arrays are padded to a multiple of SPALL_RING_LANES with cj = sj = 0 and
 * off = +INFINITY, so a padding element has delta = -inf and Q = 0 whatever the sign of
 * the clearance.
 *
 * Summation order, the same in every implementation (so that all of them give the same
 * bits): lane l = j mod 4 accumulates its elements in order of j; the result is
 * (lane0 + lane2) + (lane1 + lane3). The portable scalar kernel, the SSE2 kernel (two
 * 2-wide accumulators) and the AVX kernel (one 4-wide accumulator) all follow it; with
 * -ffp-contract=off and IEEE sqrt they agree bit for bit (tests/test_ring_kernel.c
 * checks agreement to rounding on a periodic trajectory and on random inputs).
 *
 * Implementations are a const table chosen by name ("scalar", "sse2", "avx"); the best
 * one the CPU runs is the default, and the environment variable SPALL_KERNEL=<name>
 * forces one (benchmarks; the test suite on the portable path). A non-1.5 exponent uses the
 * "scalar" kernel with pow(). */
#ifndef SPALL_RING_KERNEL_IMPL_H
#define SPALL_RING_KERNEL_IMPL_H

#include <math.h>
#include <stddef.h>

#include "spall/status.h"

#define SPALL_RING_LANES 4
#define SPALL_RING_MAX 128 /* multiple of SPALL_RING_LANES */

/* Tabulated geometry of one ring of elements. Plain value, no heap. */
typedef struct spall_ring {
    int z;                        /* number of elements                       */
    int zpad;                     /* z rounded up to a multiple of 4          */
    double K;                     /* contact stiffness, N/m^n                 */
    double n;                     /* load-deflection exponent                 */
    double cj[SPALL_RING_MAX];    /* cos(2 pi j / Z), 0 for padding           */
    double sj[SPALL_RING_MAX];    /* sin(2 pi j / Z), 0 for padding           */
    double off[SPALL_RING_MAX];   /* clearance u, +INFINITY for padding, m    */
    double stepj[SPALL_RING_MAX]; /* (2 pi / Z) j, the element offsets, rad   */
    int avx;                      /* 1: the AVX helpers run on this CPU       */
} spall_ring;

/* Sums of one evaluation. */
typedef struct spall_ring_sums {
    double qx, qy; /* total contact force components, N */
    int nloaded;   /* elements in contact                */
} spall_ring_sums;

/* drop[0..zpad-1]: extra clearance of each element (defects), m (zeros when none).
 * Q[0..zpad-1] receives the element loads. */
typedef void (*spall_ring_kernel_fn)(const spall_ring *r, double x, double y, double c1, double s1,
                                     const double *drop, double *Q, spall_ring_sums *out);

/* One implementation. */
typedef struct spall_ring_kernel {
    const char *name;        /* "scalar", "sse2", "avx"                        */
    const char *doc;         /* one line                                       */
    spall_ring_kernel_fn fn; /* n = 1.5 kernel                                 */
    int (*available)(void);  /* 1 when this CPU and build can run it           */
} spall_ring_kernel;

/* Fill r for z elements (3..SPALL_RING_MAX), stiffness K, exponent n, clearance u. */
spall_status spall_ring_init(spall_ring *r, int z, double K, double n, double u);

/* Number of implementations compiled in, and the i-th (NULL past the end). */
size_t spall_ring_kernel_count(void);
const spall_ring_kernel *spall_ring_kernel_get(size_t i);
/* By name; NULL (no report) when unknown or not available on this CPU. */
const spall_ring_kernel *spall_ring_kernel_find(const char *name);
/* The kernel to use for r: the fastest available one for n = 1.5 (or the one SPALL_KERNEL
 * names), else the scalar pow kernel; spall_ring_kernel_chosen gives its name ("scalar",
 * "sse2", "avx", "pow": a static string), the model records it (spall_model.kernel). */
spall_ring_kernel_fn spall_ring_kernel_choose(const spall_ring *r);
const char *spall_ring_kernel_chosen(const spall_ring *r);

/* Angle of element j relative to a window when element 1's is a1 (wrapped to
 * [-pi, pi]): a1 + stepj[j], wrapped once each way, the arithmetic of every window test. */
static inline double spall_ring_element_angle(const spall_ring *r, double a1, int j)
{
    double a = a1 + r->stepj[j];
    a = a > M_PI ? a - 2.0 * M_PI : a;
    return a < -M_PI ? a + 2.0 * M_PI : a;
}

/* Defect windows with a constant drop (rectangular profile, a window drop model): all n
 * windows at once into out[0..zpad-1] (overwritten): out[j] is the sum, in the order of
 * the windows, of drop[k] over the windows k with |spall_ring_element_angle(a1[k], j)| <=
 * half[k] (a1, half, drop: per window; a1 is element 1's wrapped relative angle). The
 * arithmetic of the per-element window test, so the result is bit-identical to it;
 * branch-free and vectorised (AVX where the CPU has it). */
void spall_ring_window_fill(const spall_ring *r, size_t n, const double *a1, const double *half,
                            const double *drop, double *out);

/* The generic kernel (any exponent, pow()), same summation order. */
void spall_ring_kernel_pow(const spall_ring *r, double x, double y, double c1, double s1,
                           const double *drop, double *Q, spall_ring_sums *out);

#endif
