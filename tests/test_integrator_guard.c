/* The adaptive steppers' error estimate and the guard of long runs.
 *
 * 1. The embedded error estimate of every adaptive stepper shrinks as h^(q+1) (q + 1 =
 *    err_order, 5 for DOPRI5 5(4) and RKF 4(5)) on a smooth problem with a known solution,
 *    and so does the true local error of the lower-order solution y - yerr; the solution's
 *    own local error shrinks as h^(p+1) or faster, and the dense output's at mid-step as
 *    h^5 (DOPRI5's 4th-order continuous extension, HNW I section II.6) or h^4 (the cubic
 *    Hermite of RKF45). A wrong coefficient in the error weights (their sum is no longer
 *    0) makes the estimate O(h): the controller then takes far too short steps and a run
 *    may never end, which is what section 2 turns into an error.
 * 2. The guard (spall_integrator_opts step_budget, step_budget_rate, max_wall_s,
 *    stop_flag, h_min): each one ends spall_integrate with its status at the time the
 *    closed form gives, the state left at the last step taken. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "integrators/integrator_impl.h"
#include "spall/integrator.h"

/* y0' = y0 cos t (y0 = e^(sin t - sin t0)), y1' = -y1^2 (y1 = 1 / (t - t0 + 1)) */
static const double T0 = 0.3;
static int smooth_rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)ctx;
    dy[0] = y[0] * cos(t);
    dy[1] = -y[1] * y[1];
    return 0;
}
static void smooth_exact(double t, double *y)
{
    y[0] = exp(sin(t) - sin(T0));
    y[1] = 1.0 / (t - T0 + 1.0);
}

static double max_abs_diff(const double *a, const double *b)
{
    return fmax(fabs(a[0] - b[0]), fabs(a[1] - b[1]));
}

/* One attempt of size h from the exact state at T0: the error estimate, the local error of
 * the solution, of the lower-order solution y - yerr, and of the dense output at h/2. */
static void one_attempt(const char *name, double h, double *est, double *err_hi, double *err_lo,
                        double *err_dense)
{
    spall_integrator_opts op = spall_integrator_opts_default();
    spall_integrator *w = NULL;
    spall_integrator_create(name, 2, &op, &w);
    spall_ode sys;
    memset(&sys, 0, sizeof sys);
    sys.n = 2;
    sys.rhs = smooth_rhs;
    double y0[2], ye[2], ylo[2], ym[2], yd[2];
    smooth_exact(T0, y0);
    smooth_exact(T0 + h, ye);
    smooth_exact(T0 + 0.5 * h, ym);
    spall_erk_eval(w, &sys, T0, y0, w->k[0]);
    double t_fail = T0;
    spall_erk_attempt(w, &sys, T0, y0, h, INFINITY, &t_fail);
    for (int i = 0; i < 2; i++) ylo[i] = w->ynew[i] - w->yerr[i];
    *est = fmax(fabs(w->yerr[0]), fabs(w->yerr[1]));
    *err_hi = max_abs_diff(w->ynew, ye);
    *err_lo = max_abs_diff(ylo, ye);
    /* the dense output of this attempt, as the stepper commits it */
    double *fend = w->st->tab->fsal ? w->k[w->st->tab->s - 1] : w->kend;
    if (!w->st->tab->fsal) smooth_rhs(T0 + h, w->ynew, w->kend, NULL);
    w->st->dense_prepare(w, y0, w->ynew, fend, h);
    w->st->dense_eval(w, 0.5, yd);
    *err_dense = max_abs_diff(yd, ym);
    spall_integrator_free(w);
}

static void test_error_estimate(const spall_stepper *st, int dense_order)
{
    const char *name = st->type.name;
    const double h1 = 0.04, h2 = 0.02; /* small enough for the asymptotic regime (checked) */
    double e1, s1, l1, d1, e2, s2, l2, d2;
    one_attempt(name, h1, &e1, &s1, &l1, &d1);
    one_attempt(name, h2, &e2, &s2, &l2, &d2);
    char what[200];
    printf("%s: h = %g, %g: estimate %.4e, %.4e; local error %.4e, %.4e; lower order %.4e, %.4e; "
           "dense %.4e, %.4e\n",
           name, h1, h2, e1, e2, s1, s2, l1, l2, d1, d2);
    {
        /* the docs quote these as NAME.est_order etc. (tests/check.h CHECK_VALUE) */
        const char *key[4] = {"est_order", "local_order", "lower_order", "dense_order"};
        double v[4] = {log2(e1 / e2), log2(s1 / s2), log2(l1 / l2), log2(d1 / d2)};
        for (int i = 0; i < 4; i++) {
            char id[64];
            snprintf(id, sizeof id, "%s.%s", name, key[i]);
            CHECK_VALUE(id, v[i], "");
        }
    }
    snprintf(what, sizeof what, "%s: error estimate ~ h^%d (log2 of its ratio for h, h/2)", name, st->err_order);
    CHECK_CLOSE_ABS(what, (double)st->err_order, log2(e1 / e2), 0.15);
    snprintf(what, sizeof what, "%s: lower-order solution y - yerr: local error ~ h^%d", name, st->err_order);
    CHECK_CLOSE_ABS(what, (double)st->err_order, log2(l1 / l2), 0.15);
    /* the solution's local error: at least order p + 1 (DOPRI5 comes out faster here) */
    snprintf(what, sizeof what, "%s: local error of the solution ~ h^%d or faster: log2 ratio %.4f >= %.1f", name,
             st->type.order + 1, log2(s1 / s2), st->type.order + 0.8);
    CHECK_TRUE(what, log2(s1 / s2) >= st->type.order + 0.8, NULL);
    snprintf(what, sizeof what, "%s: dense output at mid-step ~ h^%d", name, dense_order + 1);
    CHECK_CLOSE_ABS(what, (double)(dense_order + 1), log2(d1 / d2), 0.3);
}

/* ---- 2. the guard */
typedef struct {
    double lambda; /* y' = -lambda y */
} decay;
static int decay_rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)t;
    dy[0] = -((const decay *)ctx)->lambda * y[0];
    return 0;
}
static spall_ode decay_system(decay *d)
{
    spall_ode s;
    memset(&s, 0, sizeof s);
    s.n = 1;
    s.rhs = decay_rhs;
    s.ctx = d;
    return s;
}

typedef struct {
    volatile int *flag;
    double t_set;
} stopper;
static int stop_sample(double t, const double *y, void *user)
{
    (void)y;
    stopper *s = (stopper *)user;
    if (t >= s->t_set) *s->flag = 1;
    return 0;
}

static void test_guard(void)
{
    decay d = {0.7};
    spall_ode sys = decay_system(&d);
    const double h = 1e-3;

    /* step budget, fixed part: 250 rk4 steps of 1 ms stop at t = 0.25 s */
    spall_integrator_opts op = spall_integrator_opts_default();
    op.h = h;
    op.step_budget = 250;
    spall_integrator *w = NULL;
    spall_integrator_create("rk4", 1, &op, &w);
    double y[1] = {1.0};
    spall_status s = spall_integrate(w, &sys, 0.0, y, 10.0, 0.0, NULL, NULL);
    CHECK_INT("step_budget = 250: SPALL_ESTEP", SPALL_ESTEP, s);
    CHECK_CONTAINS("step budget message", spall_last_error(), "step budget of 250 steps spent");
    CHECK_CLOSE("stopped at t = 250 h", 0.25, spall_integrator_time(w), 1e-12);
    CHECK_CLOSE("state left at the last step: exp(-0.7 t)", exp(-0.7 * spall_integrator_time(w)), y[0], 1e-10);
    spall_integrator_free(w);

    /* budget with a rate: 100 + 500 t steps allowed, 1000 t used: spent at t = 0.2 s */
    op.step_budget = 100;
    op.step_budget_rate = 500.0;
    spall_integrator_create("rk4", 1, &op, &w);
    y[0] = 1.0;
    s = spall_integrate(w, &sys, 0.0, y, 10.0, 0.0, NULL, NULL);
    CHECK_INT("step_budget = 100 + 500/s: SPALL_ESTEP", SPALL_ESTEP, s);
    CHECK_VALUE("guard.rate_stop_t", spall_integrator_time(w), "s");
    CHECK_CLOSE_ABS("spent where 1000 t = 100 + 500 t: t = 0.2 s", 0.2, spall_integrator_time(w), 1.5 * h);
    spall_integrator_free(w);

    /* the budget counts over calls (all the workspace's counters): two calls of 0.15 s */
    op.step_budget = 250;
    op.step_budget_rate = 0.0;
    spall_integrator_create("rk4", 1, &op, &w);
    y[0] = 1.0;
    s = spall_integrate(w, &sys, 0.0, y, 0.15, 0.0, NULL, NULL);
    CHECK_INT("first call of 150 steps: within the budget", SPALL_OK, s);
    s = spall_integrate(w, &sys, 0.15, y, 0.30, 0.0, NULL, NULL);
    CHECK_INT("second call: budget of 250 spent", SPALL_ESTEP, s);
    CHECK_CLOSE("stopped at t = 250 h over both calls", 0.25, spall_integrator_time(w), 1e-12);
    spall_integrator_reset_counters(w);
    s = spall_integrate(w, &sys, spall_integrator_time(w), y, 0.30, 0.0, NULL, NULL);
    CHECK_INT("after spall_integrator_reset_counters the budget is fresh", SPALL_OK, s);
    spall_integrator_free(w);

    /* stop flag set by the sample callback at t >= 0.3 s: EINTERRUPTED at the next step */
    volatile int flag = 0;
    op = spall_integrator_opts_default();
    op.h = h;
    op.stop_flag = &flag;
    spall_integrator_create("rk4", 1, &op, &w);
    y[0] = 1.0;
    stopper sp = {&flag, 0.3};
    s = spall_integrate(w, &sys, 0.0, y, 10.0, 0.01, stop_sample, &sp);
    CHECK_INT("stop_flag set: SPALL_EINTERRUPTED", SPALL_EINTERRUPTED, s);
    CHECK_CLOSE_ABS("stopped at the step after the flag (t = 0.3 s)", 0.3, spall_integrator_time(w), 1.5 * h);
    CHECK_CLOSE("state left at the last step", exp(-0.7 * spall_integrator_time(w)), y[0], 1e-10);
    spall_integrator_free(w);

    /* wall-time budget: a budget of 1 ns is spent at the first clock reading */
    op = spall_integrator_opts_default();
    op.h = h;
    op.max_wall_s = 1e-9;
    spall_integrator_create("rk4", 1, &op, &w);
    y[0] = 1.0;
    s = spall_integrate(w, &sys, 0.0, y, 1e6, 0.0, NULL, NULL);
    CHECK_INT("max_wall_s = 1 ns: SPALL_ESTEP", SPALL_ESTEP, s);
    CHECK_CONTAINS("wall budget message", spall_last_error(), "wall-time budget");
    CHECK_TRUE("stopped within 257 steps of the start", spall_integrator_counters(w).steps <= 257, NULL);
    spall_integrator_free(w);

    /* h_min: y' = -1e6 y from y = 1e-9 (below atol: no accuracy limit) is stability-
     * limited, DOPRI5's steps hover at about 3.3 / lambda = 3.3 us (the real extent of its
     * stability region, HNW II section IV.2); h_min = 10 us is above them: the run ends
     * within a few steps, not after 1e5 of them */
    d.lambda = 1e6;
    op = spall_integrator_opts_default();
    op.rtol = 1e-3;
    op.atol = 1e-6;
    op.h_min = 1e-5;
    spall_integrator_create("dopri5", 1, &op, &w);
    y[0] = 1e-9;
    s = spall_integrate(w, &sys, 0.0, y, 1.0, 0.0, NULL, NULL);
    CHECK_INT("stiff decay with h_min above its stable step: SPALL_ESTEP", SPALL_ESTEP, s);
    spall_counters c = spall_integrator_counters(w);
    printf("stiff decay: %ld accepted, %ld rejected steps before the stop; %s\n", c.steps, c.rejected,
           spall_last_error());
    CHECK_VALUE("guard.stiff_hmin_steps", (double)(c.steps + c.rejected), "");
    CHECK_TRUE("stopped within 100 steps", c.steps + c.rejected < 100, NULL);
    spall_integrator_free(w);
    /* the same with h_min below the stable step runs to the end */
    op.h_min = 1e-7;
    spall_integrator_create("dopri5", 1, &op, &w);
    y[0] = 1.0;
    s = spall_integrate(w, &sys, 0.0, y, 0.01, 0.0, NULL, NULL);
    CHECK_INT("stiff decay with h_min = 0.1 us: runs to the end", SPALL_OK, s);
    c = spall_integrator_counters(w);
    CHECK_VALUE("guard.stiff_steps", (double)c.steps, "");
    CHECK_CLOSE("its steps: about t lambda / 3.3 (stability-limited)", 0.01 * 1e6 / 3.3, (double)c.steps, 0.1);
    spall_integrator_free(w);

    /* bad guard options */
    op = spall_integrator_opts_default();
    op.step_budget = -1;
    CHECK_INT("step_budget < 0: SPALL_EINVAL", SPALL_EINVAL, spall_integrator_create("dopri5", 1, &op, &w));
    op = spall_integrator_opts_default();
    op.step_budget_rate = NAN;
    CHECK_INT("step_budget_rate NaN: SPALL_EINVAL", SPALL_EINVAL, spall_integrator_create("dopri5", 1, &op, &w));
    op = spall_integrator_opts_default();
    op.max_wall_s = -1.0;
    CHECK_INT("max_wall_s < 0: SPALL_EINVAL", SPALL_EINVAL, spall_integrator_create("dopri5", 1, &op, &w));
}

int main(void)
{
    test_error_estimate(&spall_stepper_dopri5, 4);
    test_error_estimate(&spall_stepper_rkf45, 3);
    test_guard();
    return check_summary();
}
