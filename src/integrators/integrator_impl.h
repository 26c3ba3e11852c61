/* spall: internals of the integrator layer (never installed).
 *
 * A stepper is an explicit Runge-Kutta tableau (optionally embedded, optionally FSAL)
 * plus a dense-output rule. The generic engine (erk.c) does the stages; step.c does the
 * step-size control, the discontinuity landing and the checks shared by all steppers;
 * driver.c samples, locates state events and times the run. */
#ifndef SPALL_INTEGRATOR_IMPL_H
#define SPALL_INTEGRATOR_IMPL_H

#include <string.h>

#include "spall/integrator.h"

#define SPALL_ERK_MAX_STAGES 7
#define SPALL_DENSE_MAX 5

typedef struct spall_integrator spall_integrator;

/* Butcher tableau of an explicit RK method. a is row-major, a[i*SPALL_ERK_MAX_STAGES+j]. */
typedef struct spall_erk_tableau {
    int s;                                   /* stages                                     */
    double c[SPALL_ERK_MAX_STAGES];          /* nodes                                      */
    double a[SPALL_ERK_MAX_STAGES * SPALL_ERK_MAX_STAGES];
    double b[SPALL_ERK_MAX_STAGES];          /* weights of the propagated solution         */
    double e[SPALL_ERK_MAX_STAGES];          /* error weights b - b_hat (all 0: no estimate) */
    int fsal;                                /* last stage is f(t+h, y_new) (c = 1, a = b) */
} spall_erk_tableau;

/* A stepper: the public type, its tableau and its dense-output rule. */
typedef struct spall_stepper {
    spall_integrator_type type;              /* public part (first member)                 */
    const spall_erk_tableau *tab;
    int err_order;                           /* q+1 for the controller exponent 1/(q+1)    */
    double pi_beta;                          /* PI controller beta (0 = plain I control)   */
    int n_dense;                             /* dense vectors used                         */
    /* Fill w->dens from the last step (y0 -> y1 over h, f0 = w->k[0], f1 = fend). */
    void (*dense_prepare)(spall_integrator *w, const double *y0, const double *y1,
                          const double *fend, double h);
    /* y(t_prev + theta h) from w->dens. */
    void (*dense_eval)(const spall_integrator *w, double theta, double *out);
    /* Optional hand-specialised spall_erk_attempt for this tableau (NULL = the generic
     * engine); it must give the same bits: same operations in the same order. */
    int (*attempt)(spall_integrator *w, const spall_ode *sys, double t, const double *y, double h,
                   double t_clamp, double *t_fail);
} spall_stepper;

struct spall_integrator {
    const spall_stepper *st;                 /* borrowed (static table)                    */
    size_t n;                                /* state size                                 */
    spall_integrator_opts opts;              /* validated copy (atol_vec borrowed)         */
    double *mem;                             /* owned: one block for all vectors below     */
    double *k[SPALL_ERK_MAX_STAGES];         /* stage derivatives; k[0] = f(t_cur, y_cur)  */
    double *kend;                            /* f at the step end for non-FSAL tableaux    */
    double *yarg, *ynew, *yerr, *ycur, *yq;  /* scratch, candidate, error, copy of state   */
    double *dens[SPALL_DENSE_MAX];           /* dense-output coefficients                  */
    double *g_prev, *g_new, *g_tmp;          /* event values (driver)                      */
    double *g_mem;                           /* owned block behind g_prev/g_new/g_tmp (the
                                                driver swaps g_prev and g_new)             */
    int f_valid;                             /* k[0] holds f(t_cur, ycur)                  */
    int after_edge;                          /* next k[0] is evaluated just after t_cur    */
    int have_step;                           /* dense output holds a step                  */
    double t_cur, t_prev, h_last;            /* last accepted step [t_prev, t_cur]         */
    double h_next;                           /* proposed next step (adaptive), 0 = none    */
    double log_facold;                       /* PI controller memory: ln max(err, 1e-4)    */
    int last_rejected;                       /* the previous attempt was rejected          */
    double fixed_pending;                    /* fixed step: rest of a step cut by rhs > 0  */
    int landed_disc;                         /* the last step landed on a discontinuity    */
    int fused_off;                           /* opts.fused_off: never use a fused kernel    */
    int kink_off;                            /* opts.kink_landing_off: never land on
                                                ode.next_kink                            */
    int kink_mem_off;                        /* opts.kink_memory_off: no step memory of
                                                kinks                                    */
    int kink_pending;                        /* kind of the kink the last step landed on
                                                (-1: none), see spall_kink_memory       */
    double kink_h[SPALL_KINK_KINDS];         /* per kind: the step proposed after the first
                                                step past the last such kink, 0 = none  */
    spall_counters c;
    double t_budget0;                        /* where the step budget's rate part starts: t0 of
                                                the first spall_integrate since the counters
                                                were reset (NAN before)                   */
};

#if defined(__GNUC__)
#define SPALL_ALWAYS_INLINE static inline __attribute__((always_inline))
#define SPALL_UNROLL _Pragma("GCC unroll 8")
#else
#define SPALL_ALWAYS_INLINE static inline
#define SPALL_UNROLL
#endif

/* Evaluate sys->rhs at (t, y) into dydt, counting the call. */
SPALL_ALWAYS_INLINE int spall_erk_eval(spall_integrator *w, const spall_ode *sys, double t,
                                       const double *y, double *dydt)
{
    w->c.rhs_calls++;
    return sys->rhs(t, y, dydt, sys->ctx);
}

/* Stages 2..s of one attempt of size h from (t, y) with w->k[0] = f(t, y) (stage times
 * at or past t_clamp are replaced by t_clamp). Fills w->ynew, and w->yerr when the
 * tableau has error weights; for FSAL tableaux w->k[s-1] = f(t+h, ynew). Returns the rhs
 * status; *t_fail is the time of a failing evaluation. */
int spall_erk_attempt(spall_integrator *w, const spall_ode *sys, double t, const double *y,
                      double h, double t_clamp, double *t_fail);

/* spall_erk_hermite_prepare for a state of size n (n a constant where it is inlined, so
 * that the loop unrolls; the operations are the same). */
SPALL_ALWAYS_INLINE void spall_erk_hermite_set_n(spall_integrator *w, const double *y0,
                                                 const double *y1, const double *f0,
                                                 const double *fend, double h, const size_t n)
{
    for (size_t m = 0; m < n; m++) {
        w->dens[0][m] = y0[m];
        w->dens[1][m] = y1[m] - y0[m];
        w->dens[2][m] = h * f0[m];
        w->dens[3][m] = h * fend[m];
    }
}

SPALL_ALWAYS_INLINE void spall_erk_hermite_prepare_n(spall_integrator *w, const double *y0,
                                                     const double *y1, const double *fend, double h,
                                                     const size_t n)
{
    spall_erk_hermite_set_n(w, y0, y1, w->k[0], fend, h, n);
}

/* out[m] = base[m] + sum_j (h coef_j) k_j[m] (no base term when base is NULL), the sum
 * from its first non-zero term in the order of j. (Four components at a time in GCC
 * vectors gave the same bits and no measurable gain: 2 % fewer instructions for dopri5,
 * 1.5 % more for rk4.) */
SPALL_ALWAYS_INLINE void spall_erk_combine(double *out, const double *base, double *const *k,
                                           const double *coef, const int nj, const double h,
                                           const size_t n)
{
    SPALL_UNROLL
    for (size_t m = 0; m < n; m++) {
        double acc = 0.0;
        int first = 1;
        SPALL_UNROLL
        for (int j = 0; j < nj; j++)
            if (coef[j] != 0.0) {
                const double term = (h * coef[j]) * k[j][m];
                acc = first ? term : acc + term;
                first = 0;
            }
        out[m] = base ? base[m] + acc : acc;
    }
}

/* The generic engine's attempt (see spall_erk_attempt). A stepper passes its own static
 * const tableau and n = 4 to get a copy in which the compiler folds the coefficients and
 * unrolls the loops: the same operations in the same order, so the same bits.
 * Steps: for i = 1..s-1, Y_i = y + sum_j (h a_ij) k_j, k_i = f(t + c_i h, Y_i) (time
 * clamped to t_clamp, the left limit of a discontinuity the step lands on); y_new = the
 * last stage argument for FSAL tableaux, else y + sum (h b_i) k_i; err = sum (h e_i) k_i.
 * Each sum starts from its first non-zero term and runs in the order of j; the step
 * h a_ij is folded into each coefficient, so that a stage argument is one multiply and
 * one add away from its derivative (the latency of a stage chain). */
SPALL_ALWAYS_INLINE int spall_erk_attempt_body(spall_integrator *w, const spall_ode *sys, double t,
                                               const double *y, double h, double t_clamp,
                                               double *t_fail, const spall_erk_tableau *tb,
                                               const size_t n, const int adaptive)
{
    const int s = tb->s;
    SPALL_UNROLL
    for (int i = 1; i < s; i++) {
        double *arg = (tb->fsal && i == s - 1) ? w->ynew : w->yarg;
        spall_erk_combine(arg, y, w->k, tb->a + i * SPALL_ERK_MAX_STAGES, i, h, n);
        double ti = t + tb->c[i] * h;
        if (ti >= t_clamp) ti = t_clamp;
        int rc = spall_erk_eval(w, sys, ti, arg, w->k[i]);
        if (rc != 0) {
            *t_fail = ti;
            return rc;
        }
    }
    if (!tb->fsal) spall_erk_combine(w->ynew, y, w->k, tb->b, s, h, n);
    if (adaptive) spall_erk_combine(w->yerr, NULL, w->k, tb->e, s, h, n);
    return 0;
}

/* Cubic Hermite dense output (3rd order) from y0, y1, f0, f1. */
void spall_erk_hermite_prepare(spall_integrator *w, const double *y0, const double *y1,
                               const double *fend, double h);
void spall_erk_hermite_eval(const spall_integrator *w, double theta, double *out);

extern const spall_stepper spall_stepper_rk4;
extern const spall_stepper spall_stepper_dopri5;
extern const spall_stepper spall_stepper_rkf45;

#endif
