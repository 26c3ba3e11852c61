/* spall internal: the adaptive steppers' error norm and PI step-size controller, shared
 * by the generic step (src/integrators/step.c) and the models' fused kernels, so that
 * both take the same steps bit for bit.
 *
 * The controller is Hairer's DOPRI5 one (HNW I, section II.4 and IV.2; Gustafsson 1991):
 * h_new = h SAFE facold^beta / err^expo1, clamped to a factor in [1/FACC1, 1/FACC2], and
 * evaluated as exp(beta ln facold - expo1 ln err) with ln facold kept from the last
 * accepted step. Its operations are ordered for a short path from the error estimate to
 * the decision and to h_new, the critical path of an adaptive step: the reciprocal
 * scales are formed before the error estimate is known, the decision takes the mean
 * square without its root, and h_new is h times a factor (no division). */
#ifndef SPALL_CONTROLLER_IMPL_H
#define SPALL_CONTROLLER_IMPL_H

#include <math.h>

#include "spall/integrator.h"

#define SPALL_CTL_SAFE 0.9  /* safety factor (Hairer's DOPRI5 default)              */
#define SPALL_CTL_FACC1 5.0 /* 1/fac1: step may shrink at most 5x per attempt       */
#define SPALL_CTL_FACC2 0.1 /* 1/fac2: step may grow at most 10x per attempt        */
/* ln 1e-4: the memory facold = max(err, 1e-4) is kept as its log */
#define SPALL_CTL_LOG_FACOLD_MIN (-9.210340371976182)

/* The smallest step allowed at t: opts.h_min, and at least 16 ulps of t (fmax inlined). */
static inline double spall_ctl_hmin(double h_min, double t)
{
    const double u = 16.0 * 2.220446049250313e-16 * fabs(t);
    return h_min > u ? h_min : u;
}

/* One component of the scaled error, e / sc with sc = atol + rtol max(|ya|, |yb|)
 * (HNW I, eq. II.4.11), as e * (1 / sc): the reciprocal depends on the states only, so
 * it is ready before the error estimate e, and the error's path to the step decision is
 * one multiplication instead of a division. sc = 0 gives inf for e != 0 and 0 for e = 0. */
static inline double spall_ctl_scaled(double e, double ya, double yb, double atol, double rtol)
{
    const double a = fabs(ya), b = fabs(yb);
    const double sc = atol + rtol * (b > a ? b : a); /* fmax: both finite */
    return sc > 0.0 ? e * (1.0 / sc) : (e != 0.0 ? INFINITY : 0.0);
}

/* The controller works on the mean square q = err^2 of the scaled error (no square root
 * on the path from the error to the decision): an attempt is accepted when q <= 1, and
 * ln err = ln(q) / 2. */

/* After an accepted attempt: h_new / h = SAFE facold^beta / err^expo1, clamped to
 * [1/FACC1, 1/FACC2] (NaN gives 1/FACC1), and at most 1 right after a rejection;
 * *lerr receives ln err. */
static inline double spall_ctl_grow(double q, double expo1, double beta, double log_facold,
                                    int last_rejected, double *lerr)
{
    const double le = 0.5 * log(q);
    *lerr = le;
    double g = SPALL_CTL_SAFE * exp(beta * log_facold - expo1 * le);
    if (!(g > 1.0 / SPALL_CTL_FACC1)) g = 1.0 / SPALL_CTL_FACC1;
    if (g > 1.0 / SPALL_CTL_FACC2) g = 1.0 / SPALL_CTL_FACC2;
    return last_rejected && g > 1.0 ? 1.0 : g;
}

/* The memory for the next step: ln facold = max(ln err, ln 1e-4) of the accepted one. */
static inline double spall_ctl_log_facold(double lerr)
{
    return lerr > SPALL_CTL_LOG_FACOLD_MIN ? lerr : SPALL_CTL_LOG_FACOLD_MIN;
}

/* After a rejected attempt (mean square q): h_new / h = SAFE / err^expo1, at least
 * 1/FACC1 (NaN gives 1/FACC1). */
static inline double spall_ctl_shrink(double q, double expo1)
{
    const double g = SPALL_CTL_SAFE * exp(-expo1 * (0.5 * log(q)));
    return g > 1.0 / SPALL_CTL_FACC1 ? g : 1.0 / SPALL_CTL_FACC1;
}

/* The step-size memory of kinks (ode.next_kink), after an accepted step. The first step
 * after landing on a kink tries at most the step the controller proposed after the first
 * step past the last kink of the same kind, and that proposal becomes the memory. At a
 * contact onset the step that lands comes out of free flight and is long, while the
 * contact's square-root stiffness needs a short one: without the memory the controller
 * meets it by rejections, each shrinking the step at most FACC1 = 5 times, and accepts
 * the first attempt just inside the tolerance; with it the onset is taken at the size
 * that served last time (tests/test_rotor2dof.c, docs/parts/bench.md). The memory only
 * caps the step, so a wrong one costs a few short steps, never accuracy. *pending is the
 * kind of the kink the step before landed on (-1: none); landed and kind describe this
 * step; *h_next is the controller's proposal, capped here. off (opts.kink_memory_off)
 * leaves everything as it is. */
static inline void spall_kink_memory(int off, int *pending, double *mem, int landed, int kind,
                                     double *h_next)
{
    if (off) return;
    if (*pending >= 0) {
        mem[*pending] = *h_next;
        *pending = -1;
    }
    if (landed && kind >= 0 && kind < SPALL_KINK_KINDS) {
        *pending = kind;
        if (mem[kind] > 0.0 && mem[kind] < *h_next) *h_next = mem[kind];
    }
}

#endif
