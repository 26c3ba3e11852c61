/* Conformance battery: every registered integrator runs the same problems (after GSL's
 * ode-initval2/test.c). References are closed forms:
 *  - damped linear oscillator x'' + 2 zeta w x' + w^2 x = F H(t - ts): exact piecewise
 *    solution (homogeneous solution plus the static part F/w^2 after ts);
 *  - RK4 energy on the undamped oscillator: E_N/E_0 = |R(i w h)|^(2N), R(z) = 1 + z + z^2/2
 *    + z^3/6 + z^4/24 (the stability function; Hairer, Norsett & Wanner I, IV.2);
 *  - y' = y^2, y(0) = 1: y = 1/(1 - t) (blow-up at t = 1);
 *  - x'' = -a sgn(x): parabolic arcs, first zero at sqrt(2 x0 / a), period 4 sqrt(2 x0/a). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include "spall/integrator.h"
#include "integrators/controller_impl.h"

/* ---- the oscillator: "high-entropy" parameters (chosen) */
static const double W = 2.385, ZETA = 0.0737, X0 = 1.137, V0 = -0.4;

typedef struct osc {
    double w, zeta, F, ts; /* forcing F H(t - ts), F = 0: none */
    int fail_mode;         /* 0 none, 1: return -1 for t > t_fail, 2: return +1 once past t_fail */
    double t_fail;
    int failed_once;
} osc;

static int osc_rhs(double t, const double *y, double *dy, void *ctx)
{
    osc *o = ctx;
    if (o->fail_mode == 1 && t > o->t_fail) return -1;
    if (o->fail_mode == 2 && t > o->t_fail && !o->failed_once) {
        o->failed_once = 1;
        return 1;
    }
    double f = (o->F != 0.0 && t >= o->ts) ? o->F : 0.0;
    dy[0] = y[1];
    dy[1] = f - 2.0 * o->zeta * o->w * y[1] - o->w * o->w * y[0];
    return 0;
}

static double osc_next_disc(double t, void *ctx)
{
    osc *o = ctx;
    return (o->F != 0.0 && t < o->ts) ? o->ts : INFINITY;
}

/* homogeneous solution from (x0, v0) after time tau */
static void osc_free(double w, double zeta, double x0, double v0, double tau, double *x, double *v)
{
    double wd = w * sqrt(1.0 - zeta * zeta), s = zeta * w;
    double A = x0, B = (v0 + s * x0) / wd;
    double e = exp(-s * tau), c = cos(wd * tau), sn = sin(wd * tau);
    *x = e * (A * c + B * sn);
    *v = e * (-s * (A * c + B * sn) + (-A * wd * sn + B * wd * c));
}

static void osc_exact(const osc *o, double t, double *x, double *v)
{
    if (o->F == 0.0 || t <= o->ts) {
        osc_free(o->w, o->zeta, X0, V0, t, x, v);
        return;
    }
    double xs, vs;
    osc_free(o->w, o->zeta, X0, V0, o->ts, &xs, &vs);
    double xst = o->F / (o->w * o->w);
    osc_free(o->w, o->zeta, xs - xst, vs, t - o->ts, x, v);
    *x += xst;
}

static spall_ode osc_system(osc *o)
{
    spall_ode s;
    memset(&s, 0, sizeof s);
    s.n = 2;
    s.rhs = osc_rhs;
    s.next_discontinuity = osc_next_disc;
    s.ctx = o;
    return s;
}

static spall_integrator *make(const char *name, double h, double tol, int stop_disc)
{
    spall_integrator_opts op = spall_integrator_opts_default();
    op.h = h;
    op.rtol = tol;
    op.atol = tol;
    op.stop_at_discontinuities = stop_disc;
    spall_integrator *w = NULL;
    spall_status s = spall_integrator_create(name, 2, &op, &w);
    if (s != SPALL_OK) printf("create %s failed: %s\n", name, spall_last_error());
    return w;
}

/* error at t1 (max over x and v/w) of a run; *nfev = rhs calls */
static double run_err(const char *name, osc *o, double h, double tol, int stop_disc, double t1,
                      long *nfev, spall_status *st)
{
    spall_integrator *w = make(name, h, tol, stop_disc);
    if (!w) return INFINITY;
    spall_ode sys = osc_system(o);
    double y[2] = {X0, V0};
    spall_status s = spall_integrate(w, &sys, 0.0, y, t1, 0.0, NULL, NULL);
    if (st) *st = s;
    double x, v;
    osc_exact(o, t1, &x, &v);
    if (nfev) *nfev = spall_integrator_counters(w).rhs_calls;
    spall_integrator_free(w);
    if (s != SPALL_OK) return INFINITY;
    return fmax(fabs(y[0] - x), fabs(y[1] - v) / o->w);
}

/* ---- 1. damped oscillator: error consistent with the order */
/* a value the docs quote, as "NAME.KEY" (tests/check.h CHECK_VALUE) */
static void value(const char *name, const char *key, double v, const char *unit)
{
    char id[96];
    snprintf(id, sizeof id, "%s.%s", name, key);
    CHECK_VALUE(id, v, unit);
}

static void test_order(const spall_integrator_type *ty)
{
    osc o = {W, ZETA, 0.0, 0.0, 0, 0.0, 0};
    const double T = 3.7;
    char what[160];
    if (!ty->adaptive) {
        double e1 = run_err(ty->name, &o, T / 100, 0, 0, T, NULL, NULL);
        double e2 = run_err(ty->name, &o, T / 200, 0, 0, T, NULL, NULL);
        double e3 = run_err(ty->name, &o, T / 400, 0, 0, T, NULL, NULL);
        double p1 = log2(e1 / e2), p2 = log2(e2 / e3);
        printf("%s damped oscillator: err(h=T/100) %.3e, (T/200) %.3e, (T/400) %.3e; observed orders %.3f %.3f\n",
               ty->name, e1, e2, e3, p1, p2);
        value(ty->name, "order.err1", e1, "");
        value(ty->name, "order.err2", e2, "");
        value(ty->name, "order.err3", e3, "");
        value(ty->name, "order.p1", p1, "");
        value(ty->name, "order.p2", p2, "");
        snprintf(what, sizeof what, "%s observed order, halving h (design %d; ratio 2^p)", ty->name, ty->order);
        CHECK_CLOSE(what, (double)ty->order, p2, 0.05);
    } else {
        /* error tracks tolerance: err <= 100 tol (chosen factor; HNW I II.4 proportionality)
         * and the work-precision slope is the design order (nfev ~ tol^(-1/p)) */
        double tols[3] = {1e-6, 1e-8, 1e-10}, err[3];
        long nf[3];
        for (int i = 0; i < 3; i++) {
            err[i] = run_err(ty->name, &o, 0.0, tols[i], 0, T, &nf[i], NULL);
            printf("%s damped oscillator: tol %.0e err %.3e nfev %ld\n", ty->name, tols[i], err[i], nf[i]);
            char key[32];
            snprintf(key, sizeof key, "order.err%d", i + 1);
            value(ty->name, key, err[i], "");
            snprintf(key, sizeof key, "order.nfev%d", i + 1);
            value(ty->name, key, (double)nf[i], "");
            snprintf(what, sizeof what, "%s error <= 100 tol at tol %.0e", ty->name, tols[i]);
            char det[96];
            snprintf(det, sizeof det, "err %.3e, bound %.3e", err[i], 100 * tols[i]);
            CHECK_TRUE(what, err[i] <= 100 * tols[i], det);
        }
        double p = log(err[0] / err[2]) / log((double)nf[2] / (double)nf[0]);
        printf("%s observed work-precision order %.3f\n", ty->name, p);
        value(ty->name, "order.p", p, "");
        snprintf(what, sizeof what, "%s observed order from err vs rhs calls (design %d)", ty->name, ty->order);
        CHECK_CLOSE(what, (double)ty->order, p, 0.2);
    }
}

/* ---- 2. energy drift on the undamped oscillator over 200 periods */
static int energy_sample(double t, const double *y, void *user)
{
    double *emax = user;
    double e = 0.5 * (y[1] * y[1] + W * W * y[0] * y[0]);
    double e0 = 0.5 * (V0 * V0 + W * W * X0 * X0);
    double d = fabs(e / e0 - 1.0);
    if (d > *emax) *emax = d;
    (void)t;
    return 0;
}

static void test_energy(const spall_integrator_type *ty)
{
    osc o = {W, 0.0, 0.0, 0.0, 0, 0.0, 0};
    const double P = 2.0 * M_PI / W, T = 200 * P;
    const int N = 100 * 200;
    spall_integrator *w = make(ty->name, P / 100, 1e-10, 0);
    spall_ode sys = osc_system(&o);
    double y[2] = {X0, V0}, drift = 0.0;
    spall_status s = spall_integrate(w, &sys, 0.0, y, T, P / 10, energy_sample, &drift);
    CHECK_INT("energy run status", SPALL_OK, s);
    double e0 = 0.5 * (V0 * V0 + W * W * X0 * X0), e1 = 0.5 * (y[1] * y[1] + W * W * y[0] * y[0]);
    char what[160];
    if (!ty->adaptive) {
        /* |R(iz)|^2 with z = w h, R = 1 + z + z^2/2 + z^3/6 + z^4/24 */
        double z = W * (T / N);
        double re = 1 - z * z / 2 + z * z * z * z / 24, im = z - z * z * z / 6;
        double ratio = pow(re * re + im * im, N);
        printf("%s energy ratio after 200 periods (h = P/100): expected |R(iwh)|^2N = %.15f\n", ty->name, ratio);
        snprintf(what, sizeof what, "%s E_end/E_0 vs the stability function", ty->name);
        CHECK_CLOSE(what, ratio, e1 / e0, 1e-9);
        value(ty->name, "energy.ratio", e1 / e0, "");
    } else {
        /* bound (chosen): 200 periods x 20 x rtol = 4e-7 */
        printf("%s max |E/E0 - 1| over 200 periods at tol 1e-10: %.3e (bound 4e-7)\n", ty->name, drift);
        value(ty->name, "energy.drift", drift, "");
        snprintf(what, sizeof what, "%s energy drift bounded by 200 periods x 20 tol", ty->name);
        char det[96];
        snprintf(det, sizeof det, "drift %.3e <= 4e-7", drift);
        CHECK_TRUE(what, drift <= 4e-7, det);
    }
    spall_integrator_free(w);
}

/* ---- 3. rhs fails (< 0) at a known time; 4. rhs asks once for a smaller step (> 0) */
static void test_rhs_status(const spall_integrator_type *ty)
{
    const double tf = 1.2345, h = 0.01;
    osc o = {W, ZETA, 0.0, 0.0, 1, tf, 0};
    spall_integrator *w = make(ty->name, h, 1e-9, 0);
    spall_ode sys = osc_system(&o);
    double y[2] = {X0, V0};
    char what[160];
    spall_status s = spall_integrate(w, &sys, 0.0, y, 3.0, 0.0, NULL, NULL);
    snprintf(what, sizeof what, "%s: rhs < 0 at t > %g stops with SPALL_ERHS", ty->name, tf);
    CHECK_INT(what, SPALL_ERHS, s);
    double tl = spall_integrator_time(w);
    const char *msg = spall_last_error();
    const char *p = strstr(msg, "at t = ");
    double tmsg = p ? strtod(p + 7, NULL) : NAN;
    printf("%s: message \"%s\"\n", ty->name, msg);
    snprintf(what, sizeof what, "%s: the message names a time past %g", ty->name, tf);
    CHECK_TRUE(what, tmsg > tf && tmsg <= tl + (ty->adaptive ? 1.0 : h) , msg);
    if (!ty->adaptive) {
        snprintf(what, sizeof what, "%s: last good t = floor(tf/h) h", ty->name);
        CHECK_CLOSE(what, floor(tf / h) * h, tl, 1e-12);
    } else {
        snprintf(what, sizeof what, "%s: last good t just before tf", ty->name);
        char det[96];
        snprintf(det, sizeof det, "t_last = %.15g, tf = %g", tl, tf);
        CHECK_TRUE(what, tl <= tf && tl > tf - 0.5, det);
    }
    double x, v;
    osc_exact(&o, tl, &x, &v);
    snprintf(what, sizeof what, "%s: y left at the last good state (x vs exact)", ty->name);
    CHECK_CLOSE_ABS(what, x, y[0], ty->adaptive ? 1e-7 : 1e-7);
    spall_integrator_free(w);

    /* > 0 once: retried, the run completes with the normal accuracy */
    osc o2 = {W, ZETA, 0.0, 0.0, 2, 0.777, 0};
    long nf;
    spall_status st;
    double err = run_err(ty->name, &o2, h, 1e-9, 0, 3.0, &nf, &st);
    (void)nf;
    snprintf(what, sizeof what, "%s: rhs > 0 once is retried and the run completes", ty->name);
    CHECK_INT(what, SPALL_OK, st);
    snprintf(what, sizeof what, "%s: retried run still accurate (err <= 1e-6)", ty->name);
    CHECK_CLOSE_ABS(what, 0.0, err, 1e-6);
    CHECK_TRUE("retry happened", o2.failed_once == 1, NULL);
    /* the retry is counted as a rejected step */
    osc o3 = {W, ZETA, 0.0, 0.0, 2, 0.777, 0};
    spall_integrator *w3 = make(ty->name, h, 1e-9, 0);
    spall_ode s3 = osc_system(&o3);
    double y3[2] = {X0, V0};
    spall_integrate(w3, &s3, 0.0, y3, 1.0, 0.0, NULL, NULL);
    snprintf(what, sizeof what, "%s: the retry is counted as rejected", ty->name);
    CHECK_TRUE(what, spall_integrator_counters(w3).rejected >= 1, NULL);
    if (!ty->adaptive) {
        /* the catch-up step restores the grid: t = 1.0 reached in 100 + 1 steps */
        CHECK_INT("rk4: one halved step plus one catch-up step", 101, spall_integrator_counters(w3).steps);
    }
    spall_integrator_free(w3);
}

/* ---- 5. invalid options rejected with errors naming the range */
static void expect_create(const char *name, spall_integrator_opts op, spall_status want, const char *needle,
                          const char *what)
{
    spall_integrator *w = NULL;
    spall_status s = spall_integrator_create(name, 2, &op, &w);
    char buf[200];
    snprintf(buf, sizeof buf, "%s: %s", name, what);
    CHECK_INT(buf, want, s);
    CHECK_CONTAINS(buf, spall_last_error(), needle);
    CHECK_TRUE("no workspace on error", w == NULL, NULL);
    spall_integrator_free(w);
}

static void test_bad_options(const spall_integrator_type *ty)
{
    spall_integrator_opts op = spall_integrator_opts_default();
    op.h = 0.01;
    spall_integrator_opts b = op;
    if (!ty->adaptive) {
        b.h = 0.0;
        expect_create(ty->name, b, SPALL_EINVAL, "must be > 0", "zero fixed step");
    }
    b = op;
    b.h = -2.385e-3;
    expect_create(ty->name, b, SPALL_EINVAL, "must be", "negative step");
    b = op;
    b.h = NAN;
    expect_create(ty->name, b, SPALL_EINVAL, "not finite", "NaN step");
    b = op;
    b.h = 1e300;
    expect_create(ty->name, b, SPALL_ERANGE, "must be <= 1e+09", "absurd step 1e300 s");
    b = op;
    b.h_min = 1.0;
    b.h_max = 0.5;
    expect_create(ty->name, b, SPALL_EINVAL, "exceeds h_max", "h_min > h_max");
    if (ty->adaptive) {
        b = op;
        b.rtol = 0.0;
        expect_create(ty->name, b, SPALL_ERANGE, "must be in [", "zero rtol");
        b.rtol = -1e-6;
        expect_create(ty->name, b, SPALL_ERANGE, "must be in [", "negative rtol");
        b.rtol = 10.0;
        expect_create(ty->name, b, SPALL_ERANGE, "must be in [", "absurd rtol 10");
        b.rtol = NAN;
        expect_create(ty->name, b, SPALL_ERANGE, "must be in [", "NaN rtol");
        b = op;
        b.atol = -1e-9;
        expect_create(ty->name, b, SPALL_ERANGE, "atol", "negative atol");
    } else {
        /* a tiny fixed step is absurd relative to the interval: rejected at integrate */
        b = op;
        b.h = 1e-300;
        spall_integrator *w = NULL;
        CHECK_INT("create with h = 1e-300 (checked at integrate)", SPALL_OK,
                  spall_integrator_create(ty->name, 2, &b, &w));
        osc o = {W, ZETA, 0.0, 0.0, 0, 0.0, 0};
        spall_ode sys = osc_system(&o);
        double y[2] = {X0, V0};
        CHECK_INT("rk4 h = 1e-300 over [0, 1] rejected", SPALL_ERANGE,
                  spall_integrate(w, &sys, 0.0, y, 1.0, 0.0, NULL, NULL));
        CHECK_CONTAINS("message gives the limit", spall_last_error(), "at most");
        spall_integrator_free(w);
    }
}

/* ---- 6. discontinuous force at ts = 0.3737: landing vs blind */
static void test_discontinuity(const spall_integrator_type *ty)
{
    osc o = {W, ZETA, 3.19, 0.3737, 0, 0.0, 0};
    const double T = 2.1;
    char what[200];
    if (!ty->adaptive) {
        double eb[3], el[3];
        int N[3] = {100, 200, 400};
        for (int i = 0; i < 3; i++) {
            eb[i] = run_err(ty->name, &o, T / N[i], 0, 0, T, NULL, NULL);
            el[i] = run_err(ty->name, &o, T / N[i], 0, 1, T, NULL, NULL);
        }
        double pb = log2(eb[0] / eb[2]) / 2.0, pl = log2(el[0] / el[2]) / 2.0;
        printf("%s force step at t = 0.3737: blind err %.3e %.3e %.3e (order %.2f); landing err %.3e %.3e %.3e "
               "(order %.2f)\n", ty->name, eb[0], eb[1], eb[2], pb, el[0], el[1], el[2], pl);
        for (int i = 0; i < 3; i++) {
            char key[32];
            snprintf(key, sizeof key, "step.blind%d", i + 1);
            value(ty->name, key, eb[i], "");
            snprintf(key, sizeof key, "step.land%d", i + 1);
            value(ty->name, key, el[i], "");
        }
        value(ty->name, "step.p_blind", pb, "");
        value(ty->name, "step.p_land", pl, "");
        /* landing keeps the grid t0 + k h: the step containing ts is split in two */
        spall_integrator *w = make(ty->name, T / 100, 0, 1);
        spall_ode sys = osc_system(&o);
        double y[2] = {X0, V0};
        spall_integrate(w, &sys, 0.0, y, T, 0.0, NULL, NULL);
        CHECK_INT("rk4 landing: 100 grid steps + 1 split at the edge", 101, spall_integrator_counters(w).steps);
        CHECK_INT("rk4 landing: one discontinuity", 1, spall_integrator_counters(w).discontinuities);
        spall_integrator_free(w);
        snprintf(what, sizeof what, "%s blindly across the edge loses order (observed %.2f < 2.5)", ty->name, pb);
        CHECK_TRUE(what, pb < 2.5, NULL);
        snprintf(what, sizeof what, "%s stepping onto the edge keeps order %d", ty->name, ty->order);
        CHECK_CLOSE(what, (double)ty->order, pl, 0.08);
    } else {
        double tols[3] = {1e-6, 1e-8, 1e-10}, err[3];
        long nf[3];
        for (int i = 0; i < 3; i++) err[i] = run_err(ty->name, &o, 0.0, tols[i], 0, T, &nf[i], NULL);
        double p = log(err[0] / err[2]) / log((double)nf[2] / (double)nf[0]);
        printf("%s force step at t = 0.3737: err %.3e %.3e %.3e, nfev %ld %ld %ld, order %.2f\n", ty->name, err[0],
               err[1], err[2], nf[0], nf[1], nf[2], p);
        for (int i = 0; i < 3; i++) {
            char key[32];
            snprintf(key, sizeof key, "step.err%d", i + 1);
            value(ty->name, key, err[i], "");
            snprintf(key, sizeof key, "step.nfev%d", i + 1);
            value(ty->name, key, (double)nf[i], "");
        }
        value(ty->name, "step.p", p, "");
        snprintf(what, sizeof what, "%s through the edge converges at design order %d", ty->name, ty->order);
        CHECK_CLOSE(what, (double)ty->order, p, 0.2);
        CHECK_TRUE("error <= 100 tol at tol 1e-10 through the edge", err[2] <= 1e-8, NULL);
        /* the edge is hit exactly and counted once */
        spall_integrator *w = make(ty->name, 0.0, 1e-8, 0);
        spall_ode sys = osc_system(&o);
        double y[2] = {X0, V0};
        spall_integrate(w, &sys, 0.0, y, 0.3737, 0.0, NULL, NULL);
        CHECK_CLOSE("run to the edge ends exactly on it", 0.3737, spall_integrator_time(w), 0.0);
        spall_integrate(w, &sys, 0.3737, y, T, 0.0, NULL, NULL);
        CHECK_INT("discontinuities counted", 1, spall_integrator_counters(w).discontinuities);
        spall_integrator_free(w);
    }
}

/* ---- 7. state events: x'' = -a sgn(x) with the mode switched at x = 0 */
typedef struct vpot {
    double a, sgn;
    double t_events[16];
    int n_ev;
} vpot;

static int vpot_rhs(double t, const double *y, double *dy, void *ctx)
{
    vpot *p = ctx;
    (void)t;
    dy[0] = y[1];
    dy[1] = -p->a * p->sgn;
    return 0;
}

static void vpot_events(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    (void)ctx;
    g[0] = y[0];
}

static int vpot_action(double t, double *y, size_t k, void *ctx)
{
    vpot *p = ctx;
    (void)y;
    (void)k;
    if (p->n_ev < 16) p->t_events[p->n_ev++] = t;
    p->sgn = -p->sgn;
    return 0;
}

static void test_events(const spall_integrator_type *ty)
{
    const double a = 3.71, x0 = 0.4137;
    const double tq = sqrt(2.0 * x0 / a); /* quarter period */
    vpot p = {a, 1.0, {0}, 0};
    spall_ode sys;
    memset(&sys, 0, sizeof sys);
    sys.n = 2;
    sys.rhs = vpot_rhs;
    sys.n_events = 1;
    sys.events = vpot_events;
    sys.on_event = vpot_action;
    sys.ctx = &p;
    spall_integrator *w = make(ty->name, tq / 37.3, 1e-10, 1);
    double y[2] = {x0, 0.0};
    const double T = 4.0 * tq * 2.5; /* 2.5 periods: ends at x = -x0 */
    spall_status s = spall_integrate(w, &sys, 0.0, y, T, 0.0, NULL, NULL);
    char what[160];
    CHECK_INT("event run status", SPALL_OK, s);
    snprintf(what, sizeof what, "%s: number of zero crossings in 2.5 periods", ty->name);
    CHECK_INT(what, 5, p.n_ev);
    snprintf(what, sizeof what, "%s: first event at sqrt(2 x0/a)", ty->name);
    CHECK_CLOSE(what, tq, p.t_events[0], 1e-12);
    snprintf(what, sizeof what, "%s: fifth event at 9 sqrt(2 x0/a)", ty->name);
    CHECK_CLOSE(what, 9.0 * tq, p.t_events[4], 1e-11);
    snprintf(what, sizeof what, "%s: x(2.5 periods) = -x0", ty->name);
    CHECK_CLOSE(what, -x0, y[0], 1e-10);
    spall_integrator_free(w);
}

/* ---- 8. divergence: y' = y^2 past its blow-up, and a NaN right-hand side */
static int blowup_rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = y[0] * y[0];
    return 0;
}

static int nan_rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)ctx;
    dy[0] = t > 0.5 ? sqrt(-1.0 - y[0] * y[0]) : 1.0;
    return 0;
}

static void test_divergence(const spall_integrator_type *ty)
{
    static const double bound[1] = {1e6};
    static const char *const names[1] = {"shaft_x"};
    spall_ode sys;
    memset(&sys, 0, sizeof sys);
    sys.n = 1;
    sys.rhs = blowup_rhs;
    sys.bound = bound;
    sys.names = names;
    spall_integrator_opts op = spall_integrator_opts_default();
    op.h = 1e-3;
    op.rtol = 1e-9;
    spall_integrator *w = NULL;
    spall_integrator_create(ty->name, 1, &op, &w);
    double y[1] = {1.0};
    spall_status s = spall_integrate(w, &sys, 0.0, y, 2.0, 0.0, NULL, NULL);
    char what[160];
    snprintf(what, sizeof what, "%s: y' = y^2 past the bound is SPALL_EDIVERGE", ty->name);
    CHECK_INT(what, SPALL_EDIVERGE, s);
    CHECK_CONTAINS("message names the state", spall_last_error(), "shaft_x");
    CHECK_CONTAINS("message names the bound", spall_last_error(), "exceeds its bound 1e+06");
    CHECK_CONTAINS("message names the time", spall_last_error(), "diverged at t = ");
    double tl = spall_integrator_time(w);
    /* adaptive: the last good state lies before the exact crossing of the bound at
     * t = 1 - 1e-6; fixed h = 1e-3 RK4 lags the blow-up (its y(1) is finite), so only
     * t > 0.99 and y within the bound are required there */
    snprintf(what, sizeof what, "%s: last good state within the bound, near the blow-up", ty->name);
    char det[96];
    snprintf(det, sizeof det, "t = %.12g, y = %.6g", tl, y[0]);
    CHECK_TRUE(what, (!ty->adaptive || tl < 1.0 - 1e-6) && tl > 0.99 && y[0] <= 1e6, det);
    /* near the pole a time shift dt of the numerical solution gives a relative error
     * dt/(1-t) ~ 1e-10/1e-6: 1e-3 allowed */
    if (ty->adaptive) CHECK_CLOSE("last good y = 1/(1 - t)", 1.0 / (1.0 - tl), y[0], 1e-3);
    spall_integrator_free(w);

    sys.rhs = nan_rhs;
    sys.bound = NULL;
    sys.names = NULL;
    spall_integrator_create(ty->name, 1, &op, &w);
    y[0] = 0.0;
    s = spall_integrate(w, &sys, 0.0, y, 2.0, 0.0, NULL, NULL);
    CHECK_INT("NaN right-hand side is SPALL_EDIVERGE", SPALL_EDIVERGE, s);
    CHECK_CONTAINS("message says NaN and names y[0]", spall_last_error(), "state y[0] is NaN");
    CHECK_TRUE("last good time <= 0.5", spall_integrator_time(w) <= 0.5, NULL);
    spall_integrator_free(w);
}

/* ---- 9. dense output on the output grid vs the exact solution; callback stop */
typedef struct dense_acc {
    double maxerr;
    long n;
    long stop_after;
} dense_acc;

static int dense_sample(double t, const double *y, void *user)
{
    dense_acc *d = user;
    double x, v;
    osc o = {W, ZETA, 0.0, 0.0, 0, 0.0, 0};
    osc_exact(&o, t, &x, &v);
    double e = fabs(y[0] - x);
    if (e > d->maxerr) d->maxerr = e;
    d->n++;
    return d->stop_after > 0 && d->n >= d->stop_after;
}

static void test_dense(const spall_integrator_type *ty)
{
    osc o = {W, ZETA, 0.0, 0.0, 0, 0.0, 0};
    spall_ode sys = osc_system(&o);
    const double h = 0.02, dt = 0.00731, T = 3.7;
    /* the error at the step points themselves (samples exactly on the steps: no
     * interpolation; rk4 only, its steps are the grid h) */
    double e_steps = 0.0;
    if (!ty->adaptive) {
        spall_integrator *w0 = make(ty->name, h, 1e-10, 0);
        double y0[2] = {X0, V0};
        dense_acc d0 = {0.0, 0, 0};
        spall_integrate(w0, &sys, 0.0, y0, T, h, dense_sample, &d0);
        e_steps = d0.maxerr;
        spall_integrator_free(w0);
    }
    spall_integrator *w = make(ty->name, h, 1e-10, 0);
    double y[2] = {X0, V0};
    dense_acc d = {0.0, 0, 0};
    spall_status s = spall_integrate(w, &sys, 0.0, y, T, dt, dense_sample, &d);
    CHECK_INT("dense run status", SPALL_OK, s);
    CHECK_INT("samples on t0 + k dt <= t1", (long)floor(T / dt) + 1, d.n);
    /* bound: rk4: the error at the steps plus the cubic Hermite interpolation error
     * h^4 max|x''''| / 384 <= w^4 h^4 X0 / 384 (x 1.2 for the damped envelope margin);
     * adaptive: 100 tol (chosen, as above) */
    double bound = ty->adaptive ? 1e-8 : e_steps + pow(W * h, 4) * X0 * 1.2 / 384.0;
    printf("%s dense output max error on the grid: %.3e (bound %.3e; at the steps %.3e)\n", ty->name, d.maxerr,
           bound, e_steps);
    value(ty->name, "dense.maxerr", d.maxerr, "");
    value(ty->name, "dense.e_steps", e_steps, "");
    char what[160];
    snprintf(what, sizeof what, "%s dense output accuracy", ty->name);
    CHECK_CLOSE_ABS(what, 0.0, d.maxerr, bound);
    if (!ty->adaptive) {
        spall_counters c = spall_integrator_counters(w);
        CHECK_INT("rk4 rhs calls = 4 per step + 1 at the start", 4 * c.steps + 1, c.rhs_calls);
    }
    spall_integrator_free(w);

    w = make(ty->name, h, 1e-10, 0);
    double y2[2] = {X0, V0};
    dense_acc d2 = {0.0, 0, 7};
    s = spall_integrate(w, &sys, 0.0, y2, T, dt, dense_sample, &d2);
    CHECK_INT("sample callback returning non-zero stops: SPALL_EINTERRUPTED", SPALL_EINTERRUPTED, s);
    CHECK_INT("stopped after 7 samples", 7, d2.n);
    spall_integrator_free(w);

    spall_integrator_opts op = spall_integrator_opts_default();
    op.h = h;
    op.max_steps = 10;
    spall_integrator_create(ty->name, 2, &op, &w);
    double y3[2] = {X0, V0};
    CHECK_INT("max_steps = 10 reached: SPALL_ESTEP", SPALL_ESTEP,
              spall_integrate(w, &sys, 0.0, y3, 100.0, 0.0, NULL, NULL));
    spall_integrator_free(w);
}

/* ---- 10. a state changed by hand between two calls is seen (no stale derivative):
 * run A continues after y is modified, run B starts fresh from the modified y; bitwise
 * equal for fixed-step rk4 (same grid), within tolerance for adaptive ones */
static void test_restart(const spall_integrator_type *ty)
{
    osc o = {W, ZETA, 0.0, 0.0, 0, 0.0, 0};
    spall_ode sys = osc_system(&o);
    spall_integrator *a = make(ty->name, 0.01, 1e-10, 0), *b = make(ty->name, 0.01, 1e-10, 0);
    double ya[2] = {X0, V0};
    spall_integrate(a, &sys, 0.0, ya, 1.0, 0.0, NULL, NULL);
    ya[0] += 0.25;
    double yb[2] = {ya[0], ya[1]};
    spall_integrate(a, &sys, 1.0, ya, 2.0, 0.0, NULL, NULL);
    spall_integrate(b, &sys, 1.0, yb, 2.0, 0.0, NULL, NULL);
    char what[160];
    snprintf(what, sizeof what, "%s: continuing after y was changed by hand = a fresh start", ty->name);
    if (!ty->adaptive)
        CHECK_CLOSE(what, yb[0], ya[0], 0.0);
    else
        CHECK_CLOSE_ABS(what, yb[0], ya[0], 1e-8);
    spall_integrator_free(a);
    spall_integrator_free(b);
}

int main(void)
{
    /* the controller (controller_impl.h) against the textbook form of HNW I (II.4.13 with
     * the PI memory of IV.2): fac = err^expo1 / facold^beta / SAFE clamped to
     * [FACC2, FACC1], h_new / h = 1 / fac; and for a rejection min(err^expo1 / SAFE, FACC1) */
    {
        const double expo1 = 0.2 - 0.75 * 0.04, beta = 0.04;
        double worst = 0.0;
        for (int i = 0; i <= 400; i++) {
            const double err = pow(10.0, -8.0 + 8.0 * i / 400.0); /* accepted: err <= 1 */
            for (int k = 0; k < 3; k++) {
                const double facold = k == 0 ? 1e-4 : (k == 1 ? 0.01 : 0.9);
                double fac = pow(err, expo1) / pow(facold, beta) / SPALL_CTL_SAFE;
                fac = fmax(SPALL_CTL_FACC2, fmin(SPALL_CTL_FACC1, fac));
                double lerr;
                const double g = spall_ctl_grow(err * err, expo1, beta, log(facold), 0, &lerr);
                worst = fmax(worst, fabs(g * fac - 1.0));
                worst = fmax(worst, fabs(lerr - log(err)) / fmax(1.0, fabs(log(err))));
            }
            const double er = pow(10.0, 8.0 * i / 400.0) * 1.0000001; /* rejected: err > 1 */
            const double fr = fmin(pow(er, expo1) / SPALL_CTL_SAFE, SPALL_CTL_FACC1);
            worst = fmax(worst, fabs(spall_ctl_shrink(er * er, expo1) * fr - 1.0));
        }
        char d[80];
        snprintf(d, sizeof d, "worst relative difference %.2g (bound 1e-13)", worst);
        CHECK_TRUE("controller = HNW's formula over err in [1e-8, 1e8]", worst < 1e-13, d);
        double le;
        CHECK_CLOSE("controller: err = 0 grows the step 1/FACC2 = 10x", 10.0,
                    spall_ctl_grow(0.0, expo1, beta, log(1e-4), 0, &le), 0.0);
        CHECK_CLOSE("controller: err = NaN shrinks it 1/FACC1 = 0.2x", 0.2,
                    spall_ctl_grow(NAN, expo1, beta, log(1e-4), 0, &le), 0.0);
        CHECK_CLOSE("controller: right after a rejection the step does not grow", 1.0,
                    spall_ctl_grow(1e-6, expo1, beta, log(1e-4), 1, &le), 0.0);
        CHECK_CLOSE("controller: ln facold is kept at ln 1e-4 at least", log(1e-4),
                    spall_ctl_log_facold(log(1e-9)), 1e-15);
        CHECK_CLOSE("controller: a rejection with err = NaN shrinks it 0.2x", 0.2,
                    spall_ctl_shrink(NAN, expo1), 0.0);
        CHECK_CLOSE("scaled error e / (atol + rtol max|y|)", 2.0 / (1e-6 + 1e-3 * 4.0),
                    spall_ctl_scaled(2.0, -3.0, 4.0, 1e-6, 1e-3), 1e-15);
        CHECK_TRUE("scaled error with a zero scale: inf for e != 0, 0 for e = 0",
                   spall_ctl_scaled(1e-9, 0.0, 0.0, 0.0, 1e-3) == INFINITY &&
                       spall_ctl_scaled(0.0, 0.0, 0.0, 0.0, 1e-3) == 0.0, NULL);
    }
    CHECK_TRUE("at least rk4 and dopri5 registered", spall_integrator_count() >= 2, NULL);
    CHECK_TRUE("unknown name is NULL", spall_integrator_find("euler9") == NULL, NULL);
    CHECK_CONTAINS("unknown name lists the valid ones", spall_last_error(), "rk4, dopri5");
    for (size_t i = 0; i < spall_integrator_count(); i++) {
        const spall_integrator_type *ty = spall_integrator_get(i);
        printf("==== %s (order %d, %s): %s\n", ty->name, ty->order, ty->adaptive ? "adaptive" : "fixed", ty->doc);
        CHECK_TRUE("find by name", spall_integrator_find(ty->name) == ty, ty->name);
        test_order(ty);
        test_energy(ty);
        test_rhs_status(ty);
        test_bad_options(ty);
        test_discontinuity(ty);
        test_events(ty);
        test_divergence(ty);
        test_dense(ty);
        test_restart(ty);
    }
    return check_summary();
}
