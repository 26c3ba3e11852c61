/* Nonlinear-dynamics analysis against known systems:
 *  - logistic map x -> r x (1 - x): r = 4 has Lyapunov exponent ln 2 (Ulam & von Neumann
 *    1947; the map is conjugate to the tent map); r = 3.2 is period-2 and r = 3.83 is in
 *    the period-3 window (May, Nature 261 (1976) 459);
 *  - Ueda's oscillator x'' + 0.05 x' + x^3 = 7.5 cos t is chaotic (Ueda 1979/1980;
 *    Thompson & Stewart, "Nonlinear Dynamics and Chaos" (1986) ch. 12); with the small
 *    forcing 0.3 cos t it is period-1, and then both Lyapunov exponents of the stable
 *    periodic orbit are -c/2 = -0.025 when its Floquet multipliers are complex (their
 *    product is exp(-c T) by Liouville's formula);
 *  - Lorenz (sigma 10, rho 28, beta 8/3): largest exponent 0.9056 (Sprott, "Chaos and
 *    Time-Series Analysis" (2003), appendix A [R]; Wolf et al., Physica D 16 (1985) 285 give 0.90 [R]);
 *  - a two-tone signal cos t + 0.5 cos(sqrt(2) t + 0.3): quasi-periodic, its section at
 *    2 pi is an ellipse (closed curve) and its spectrum has two lines. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/nonlinear.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- Duffing / Ueda */
typedef struct duff {
    double c, B, w;
} duff;

static int duff_rhs(double t, const double *y, double *dy, void *ctx)
{
    const duff *d = ctx;
    dy[0] = y[1];
    dy[1] = -d->c * y[1] - y[0] * y[0] * y[0] + d->B * cos(d->w * t);
    return 0;
}

typedef struct rec {
    double *x;
    size_t n, cap, nch;
} rec;

static int rec_sample(double t, const double *y, void *user)
{
    rec *r = user;
    (void)t;
    if (r->n < r->cap) {
        memcpy(r->x + r->n * r->nch, y, r->nch * sizeof *y);
        r->n++;
    }
    return 0;
}

static spall_ode duff_sys(duff *d)
{
    spall_ode s;
    memset(&s, 0, sizeof s);
    s.n = 2;
    s.rhs = duff_rhs;
    s.ctx = d;
    return s;
}

/* integrate t in [0, (n_tr + n_keep) T], record the last n_keep periods at T/spp */
static size_t duff_run(duff *d, int n_tr, int n_keep, int spp, double *buf, size_t cap)
{
    const double T = 2.0 * M_PI / d->w;
    spall_integrator_opts op = spall_integrator_opts_default();
    op.rtol = 1e-10;
    op.atol = 1e-12;
    spall_integrator *w = NULL;
    spall_integrator_create("dopri5", 2, &op, &w);
    spall_ode sys = duff_sys(d);
    double y[2] = {0.0, 0.0};
    spall_integrate(w, &sys, 0.0, y, n_tr * T, 0.0, NULL, NULL);
    rec r = {buf, 0, cap, 2};
    spall_integrate(w, &sys, n_tr * T, y, (n_tr + n_keep) * T, T / spp, rec_sample, &r);
    spall_integrator_free(w);
    return r.n;
}

static void test_duffing(void)
{
    enum { SPP = 64, KEEP = 300 };
    static double buf[(SPP * KEEP + 1) * 2], pts[(KEEP + 1) * 2];
    size_t np;

    /* period-1: x'' + 0.05 x' + x^3 = 0.3 cos t */
    duff d1 = {0.05, 0.3, 1.0};
    size_t n = duff_run(&d1, 400, 100, SPP, buf, SPP * KEEP + 1);
    const double T = 2.0 * M_PI;
    spall_poincare_stroboscopic(buf, n, 2, 400 * T, T / SPP, 400 * T, T, pts, KEEP + 1, &np);
    CHECK_INT("period-1 Duffing: stroboscopic points in 100 periods", 101, (long)np);
    spall_motion_opts mo = spall_motion_opts_default();
    mo.sample_period = T;
    spall_lyapunov_opts lo = spall_lyapunov_opts_default();
    lo.t_renorm = T;
    lo.n_renorm = 100;
    lo.t_transient = 400 * T;
    double y0[2] = {0.0, 0.0}, lam1 = NAN;
    spall_ode s1 = duff_sys(&d1);
    CHECK_INT("Benettin on the period-1 Duffing", SPALL_OK, spall_lyapunov_benettin(&s1, 0.0, y0, &lo, &lam1));
    /* -c/2 for complex Floquet multipliers; 0.003 allows the finite averaging time */
    CHECK_VALUE("duffing.lambda", lam1, "1/s");
    CHECK_CLOSE_ABS("period-1 Duffing: largest Lyapunov exponent = -c/2", -0.025, lam1, 0.003);
    mo.lyapunov = lam1;
    spall_motion_info mi;
    CHECK_INT("classify period-1 Duffing", SPALL_OK, spall_motion_classify(pts, np, 2, &mo, &mi));
    printf("period-1 Duffing: %s, period %zu: %s\n", spall_motion_str(mi.type), mi.period, mi.reason);
    CHECK_INT("period-1 Duffing is periodic", SPALL_MOTION_PERIODIC, mi.type);
    CHECK_INT("period-1 Duffing: period 1", 1, (long)mi.period);

    /* Ueda chaos: x'' + 0.05 x' + x^3 = 7.5 cos t */
    duff d2 = {0.05, 7.5, 1.0};
    n = duff_run(&d2, 50, KEEP, SPP, buf, SPP * KEEP + 1);
    spall_poincare_stroboscopic(buf, n, 2, 50 * T, T / SPP, 50 * T, T, pts, KEEP + 1, &np);
    CHECK_INT("Ueda: stroboscopic points", KEEP + 1, (long)np);
    spall_ode s2 = duff_sys(&d2);
    lo.n_renorm = 300;
    lo.t_transient = 50 * T;
    double lam2 = NAN;
    CHECK_INT("Benettin on Ueda", SPALL_OK, spall_lyapunov_benettin(&s2, 0.0, y0, &lo, &lam2));
    printf("Ueda largest Lyapunov exponent: %.5f 1/s (%.4f per forcing period)\n", lam2, lam2 * T);
    CHECK_VALUE("ueda.lambda", lam2, "1/s");
    /* literature [R, not verified here]: about 0.1 1/s; the test asks only for a clearly
     * positive value, 0.05 < lambda < 0.2 */
    CHECK_TRUE("Ueda: positive largest Lyapunov exponent (0.05 .. 0.2)", lam2 > 0.05 && lam2 < 0.2, NULL);
    mo.lyapunov = lam2;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("Ueda: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("Ueda is chaotic", SPALL_MOTION_CHAOTIC, mi.type);
    CHECK_TRUE("Ueda: decided by the Benettin exponent", strcmp(mi.decided_by, "Lyapunov (Benettin)") == 0,
               mi.decided_by);
    /* the same exponent with a spread that reaches below the threshold (0.05 per period):
     * no chaotic label, unresolved */
    mo.lyapunov_lo = 0.01 / T;
    mo.lyapunov_hi = lam2;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("Ueda, spread down to 0.01 per period: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("a Benettin spread straddling the threshold gives unresolved", SPALL_MOTION_UNRESOLVED, mi.type);
    mo.lyapunov_lo = mo.lyapunov_hi = NAN;
    /* the section of a strange attractor is no closed curve */
    double rough = 0.0;
    spall_poincare_closed_curve(pts, np, 2, &rough);
    printf("Ueda section roughness %.3f\n", rough);
    CHECK_VALUE("ueda.roughness", rough, "");
    CHECK_TRUE("Ueda section is not a closed curve (roughness > 0.05)", rough > 0.05, NULL);
    /* without a given exponent: Rosenstein on the section itself */
    mo.lyapunov = NAN;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("Ueda (Rosenstein on the section): %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_VALUE("ueda.rosenstein_section", mi.lyapunov, "");
    CHECK_INT("Ueda is chaotic from the section alone", SPALL_MOTION_CHAOTIC, mi.type);
    /* the spectrum of x is broadband: fewer of its power in 8 lines than the two-tone */
    double lf = 0.0;
    double *xs = malloc(n * sizeof *xs);
    size_t col = 0;
    spall_series_columns(buf, n, 2, &col, 1, xs);
    spall_spectrum_line_fraction(xs, n, 8, &lf);
    printf("Ueda x(t) power in its 8 strongest lines: %.3f\n", lf);
    CHECK_VALUE("ueda.line_fraction8", lf, "");
    CHECK_TRUE("Ueda spectrum is broadband (< 0.9 of the power in 8 lines)", lf < 0.9, NULL);
    free(xs);
}

/* ---- logistic map */
static void logistic(double r, double x0, size_t n_tr, size_t n, double *out)
{
    double x = x0;
    for (size_t i = 0; i < n_tr; i++) x = r * x * (1.0 - x);
    for (size_t i = 0; i < n; i++) {
        out[i] = x;
        x = r * x * (1.0 - x);
    }
}

static void test_logistic(void)
{
    static double x[4000];
    logistic(4.0, 0.2385, 100, 4000, x);
    double lam = 0.0, curve[7];
    CHECK_INT("Rosenstein on the logistic map", SPALL_OK,
              spall_lyapunov_rosenstein(x, 4000, 1, 1, 1, 1.0, 0, 0, 6, &lam, curve));
    printf("logistic r = 4: <ln d(k)> =");
    for (int k = 0; k <= 6; k++) printf(" %.3f", curve[k]);
    printf("\n");
    CHECK_VALUE("logistic.lambda", lam, "");
    CHECK_CLOSE("logistic r = 4: Lyapunov exponent ln 2 (Rosenstein)", log(2.0), lam, 0.05);

    spall_motion_opts mo = spall_motion_opts_default();
    spall_motion_info mi;
    logistic(3.2, 0.2385, 2000, 200, x);
    spall_motion_classify(x, 200, 1, &mo, &mi);
    printf("logistic r = 3.2: %s %zu: %s\n", spall_motion_str(mi.type), mi.period, mi.reason);
    CHECK_INT("logistic r = 3.2 is periodic", SPALL_MOTION_PERIODIC, mi.type);
    CHECK_INT("logistic r = 3.2 is period-2", 2, (long)mi.period);
    logistic(3.83, 0.2385, 2000, 200, x);
    spall_motion_classify(x, 200, 1, &mo, &mi);
    printf("logistic r = 3.83: %s %zu: %s\n", spall_motion_str(mi.type), mi.period, mi.reason);
    CHECK_INT("logistic r = 3.83 is period-3", 3, (long)mi.period);
    logistic(4.0, 0.2385, 2000, 400, x);
    spall_motion_classify(x, 400, 1, &mo, &mi);
    printf("logistic r = 4: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("logistic r = 4 is chaotic", SPALL_MOTION_CHAOTIC, mi.type);
    CHECK_CLOSE("classify's Rosenstein exponent = ln 2", log(2.0), mi.lyapunov, 0.1);
    /* the same section from a randomly forced model: irregular, not chaotic; a periodic
     * section stays periodic */
    mo.random_forcing = 1;
    spall_motion_classify(x, 400, 1, &mo, &mi);
    printf("logistic r = 4, random forcing: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("random forcing: a non-repeating section is irregular (random forcing)",
              SPALL_MOTION_RANDOM, mi.type);
    logistic(3.2, 0.2385, 2000, 200, x);
    spall_motion_classify(x, 200, 1, &mo, &mi);
    CHECK_INT("random forcing: a repeating section is still periodic", SPALL_MOTION_PERIODIC, mi.type);
    mo.random_forcing = 0;
}

/* ---- two-tone quasi-periodic signal */
static void test_two_tone(void)
{
    enum { SPP = 64, NP = 400 };
    static double xv[(SPP * NP + 1) * 2], pts[(NP + 1) * 2], xs[SPP * NP];
    const double T = 2.0 * M_PI, dt = T / SPP, r2 = sqrt(2.0);
    size_t n = SPP * NP + 1;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i * dt;
        xv[2 * i] = cos(t) + 0.5 * cos(r2 * t + 0.3);
        xv[2 * i + 1] = -sin(t) - 0.5 * r2 * sin(r2 * t + 0.3);
    }
    size_t np;
    spall_poincare_stroboscopic(xv, n, 2, 0.0, dt, 0.0, T, pts, NP + 1, &np);
    double rough;
    spall_poincare_closed_curve(pts, np, 2, &rough);
    printf("two-tone section roughness %.4f\n", rough);
    CHECK_VALUE("two_tone.roughness", rough, "");
    CHECK_TRUE("two-tone section is a closed curve (roughness < 0.05)", rough < 0.05, NULL);
    spall_motion_opts mo = spall_motion_opts_default();
    mo.sample_period = T;
    spall_motion_info mi;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("two-tone: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("two-tone signal is quasi-periodic", SPALL_MOTION_QUASIPERIODIC, mi.type);
    /* a positive exponent given for a section that closes as a curve: no chaotic label */
    mo.lyapunov = 1.0 / T;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("two-tone with lambda T = 1 given: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("a closed-curve section with a positive exponent is unresolved, not chaotic", SPALL_MOTION_UNRESOLVED,
              mi.type);
    mo.lyapunov = NAN;
    mo.f_forcing1 = 1.0 / T;
    mo.f_forcing2 = r2 / T;
    spall_motion_classify(pts, np, 2, &mo, &mi);
    printf("two-tone with both forcings given: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("two incommensurate forcings are reported as such", SPALL_MOTION_TWO_FORCINGS, mi.type);
    mo.f_forcing2 = 1.5 / T; /* commensurate 3/2: not reported as two forcings */
    spall_motion_classify(pts, np, 2, &mo, &mi);
    CHECK_TRUE("commensurate forcings 3:2 are not 'two forcings'", mi.type != SPALL_MOTION_TWO_FORCINGS, NULL);
    size_t col = 0;
    spall_series_columns(xv, SPP * NP, 2, &col, 1, xs);
    double lf;
    spall_spectrum_line_fraction(xs, SPP * NP, 2, &lf);
    printf("two-tone power in 2 lines: %.5f\n", lf);
    CHECK_VALUE("two_tone.line_fraction2", lf, "");
    CHECK_TRUE("two-tone spectrum: > 0.99 of the power in 2 lines", lf > 0.99, NULL);
}

/* ---- Lorenz */
static int lorenz_rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)t;
    (void)ctx;
    dy[0] = 10.0 * (y[1] - y[0]);
    dy[1] = y[0] * (28.0 - y[2]) - y[1];
    dy[2] = y[0] * y[1] - 8.0 / 3.0 * y[2];
    return 0;
}

static void test_lorenz(void)
{
    spall_ode s;
    memset(&s, 0, sizeof s);
    s.n = 3;
    s.rhs = lorenz_rhs;
    spall_lyapunov_opts lo = spall_lyapunov_opts_default();
    lo.t_renorm = 0.5;
    lo.n_renorm = 2000;
    lo.t_transient = 20.0;
    lo.iopts.rtol = 1e-9;
    double y0[3] = {1.0, 1.0, 20.0}, lam = NAN;
    CHECK_INT("Benettin on Lorenz", SPALL_OK, spall_lyapunov_benettin(&s, 0.0, y0, &lo, &lam));
    /* 0.9056 (Sprott 2003); 0.03 absolute covers the finite averaging time T = 1000 */
    CHECK_VALUE("lorenz.lambda", lam, "1/s");
    CHECK_CLOSE_ABS("Lorenz largest Lyapunov exponent", 0.9056, lam, 0.03);
}

/* ---- sections, interpolation, period detection and errors */
static void test_sections(void)
{
    enum { N = 2000 };
    static double x[N * 2], p[200 * 2], tc[200];
    const double w = 1.3, dt = 0.05;
    for (size_t i = 0; i < N; i++) {
        double t = 0.25 + (double)i * dt;
        x[2 * i] = cos(w * t);
        x[2 * i + 1] = -w * sin(w * t);
    }
    size_t np;
    spall_poincare_stroboscopic(x, N, 2, 0.25, dt, 0.3, 0.777, p, 200, &np);
    double maxerr = 0.0;
    for (size_t k = 0; k < np; k++) maxerr = fmax(maxerr, fabs(p[2 * k] - cos(w * (0.3 + 0.777 * (double)k))));
    /* Lagrange remainder: w^4 dt^4 max|s(s^2-1)(s-2)| / 24 = w^4 dt^4 (9/16)/24 = 4.2e-7 */
    CHECK_CLOSE_ABS("stroboscopic points by cubic interpolation vs cos", 0.0, maxerr, 4.2e-7);
    CHECK_INT("stroboscopic count", (long)floor((0.25 + (N - 1) * dt - 0.3) / 0.777) + 1, (long)np);
    /* upward crossings of x' = -w sin(w t) through 0: t = (pi + 2 pi k)/w, x = -1 */
    spall_poincare_crossings(x, N, 2, 0.25, dt, 1, 0.0, +1, p, tc, 200, &np);
    double terr = 0.0, xerr = 0.0;
    for (size_t k = 0; k < np; k++) {
        double kk = round((tc[k] * w - M_PI) / (2.0 * M_PI));
        terr = fmax(terr, fabs(tc[k] - (M_PI + 2.0 * M_PI * kk) / w));
        xerr = fmax(xerr, fabs(p[2 * k] + 1.0));
    }
    CHECK_INT("upward crossings in the record", (long)floor((0.25 + (N - 1) * dt) * w / (2 * M_PI) - 0.5) + 1 -
                  (long)floor(0.25 * w / (2 * M_PI) - 0.5) - 1, (long)np);
    CHECK_CLOSE_ABS("crossing times (cubic interpolation, 1e-6 s)", 0.0, terr, 1e-6);
    CHECK_CLOSE_ABS("state at the crossings x = -1", 0.0, xerr, 1e-6);
    size_t nd;
    spall_poincare_crossings(x, N, 2, 0.25, dt, 1, 0.0, 0, p, NULL, 200, &nd);
    CHECK_TRUE("both directions give about twice as many", nd >= 2 * np - 1 && nd <= 2 * np + 1, NULL);

    /* period-5 sequence with 1e-7 jitter */
    double q[300];
    const double base[5] = {0.31, -1.7, 2.385, 0.9, -0.44};
    for (int k = 0; k < 300; k++) q[k] = base[k % 5] + 1e-7 * sin(7.1 * k);
    size_t per;
    spall_period_detect(q, 300, 1, 64, 1e-4, &per);
    CHECK_INT("period-5 sequence found at rtol 1e-4", 5, (long)per);
    spall_period_detect(q, 300, 1, 64, 1e-9, &per);
    CHECK_INT("period-5 sequence not found at rtol 1e-9 (jitter 1e-7)", 0, (long)per);
    /* transient: a period-2 orbit approached geometrically */
    double tr[200];
    for (int k = 0; k < 200; k++) tr[k] = ((k % 2) ? 1.0 : -1.0) * (1.0 + 0.5 * exp(-0.02 * k));
    double tr2[400];
    for (int k = 0; k < 200; k++) {
        tr2[2 * k] = tr[k];
        tr2[2 * k + 1] = 0.5 * tr[k];
    }
    spall_motion_opts mo = spall_motion_opts_default();
    spall_motion_info mi;
    spall_motion_classify(tr2, 200, 2, &mo, &mi);
    printf("converging period-2: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    /* the period-2 mismatch shrinks as exp(-0.02 k): contraction toward a period-2 set
     * within contract_tol decides periodic, whatever the Lyapunov estimate says */
    CHECK_INT("slowly converging orbit is periodic", SPALL_MOTION_PERIODIC, mi.type);
    CHECK_INT("slowly converging orbit: period 2", 2, (long)mi.period);
    CHECK_TRUE("slowly converging orbit: decided by contraction", strcmp(mi.decided_by, "contraction") == 0,
               mi.decided_by);
    /* last/first quarter geometric-mean mismatch of exp(-0.02 k) over 198 differences:
     * quarters of 49 (k = 0..48 and 149..197), centres 149 apart -> exp(-0.02 x 149) = 0.0508 */
    CHECK_CLOSE("contraction ratio = exp(-0.02 x 149)", exp(-0.02 * 149.0), mi.mismatch_ratio, 0.05);

    /* errors */
    CHECK_INT("zero period rejected", SPALL_EINVAL,
              spall_poincare_stroboscopic(x, N, 2, 0.0, dt, 0.0, 0.0, p, 200, &np));
    CHECK_CONTAINS("message gives the range", spall_last_error(), "must be > 0");
    CHECK_INT("channel out of range", SPALL_ERANGE, spall_poincare_crossings(x, N, 2, 0.0, dt, 2, 0.0, 1, p, NULL, 200, &np));
    CHECK_INT("rtol out of range", SPALL_ERANGE, spall_period_detect(q, 300, 1, 64, 0.0, &per));
    double bad[20] = {0};
    bad[7] = NAN;
    CHECK_INT("NaN point rejected", SPALL_EINVAL, spall_motion_classify(bad, 20, 1, &mo, &mi));
    CHECK_INT("interp outside the record", SPALL_ERANGE, spall_series_interp(x, N, 2, 0.25, dt, 0.1, p));
    spall_lyapunov_opts lo = spall_lyapunov_opts_default();
    lo.d0 = 0.0;
    spall_ode s0;
    memset(&s0, 0, sizeof s0);
    double lam;
    CHECK_INT("Benettin d0 out of range", SPALL_ERANGE, spall_lyapunov_benettin(&s0, 0.0, x, &lo, &lam));
}

/* ---- Benettin through time-scheduled discontinuities: a damped linear oscillator with
 * a force that switches on at t = 0.3737 and off at 2.385; both exponents equal the real
 * part of the eigenvalues, -zeta w (underdamped), whatever the forcing */
typedef struct lin {
    double w, zeta;
} lin;

static int lin_rhs(double t, const double *y, double *dy, void *ctx)
{
    const lin *l = ctx;
    double f = (t >= 0.3737 && t < 2.385) ? 4.1 : 0.0;
    dy[0] = y[1];
    dy[1] = f - 2.0 * l->zeta * l->w * y[1] - l->w * l->w * y[0];
    return 0;
}

static double lin_next(double t, void *ctx)
{
    (void)ctx;
    return t < 0.3737 ? 0.3737 : (t < 2.385 ? 2.385 : INFINITY);
}

static void test_benettin_linear(void)
{
    lin l = {2.385, 0.0737};
    spall_ode s;
    memset(&s, 0, sizeof s);
    s.n = 2;
    s.rhs = lin_rhs;
    s.next_discontinuity = lin_next;
    s.ctx = &l;
    spall_lyapunov_opts lo = spall_lyapunov_opts_default();
    lo.t_renorm = 0.25;
    lo.n_renorm = 400;
    double y0[2] = {0.3, -0.2}, lam = NAN;
    CHECK_INT("Benettin through discontinuities", SPALL_OK, spall_lyapunov_benettin(&s, 0.0, y0, &lo, &lam));
    /* the finite-time average of ln|Phi v| is biased by at most ln(cond V)/T, V the
     * eigenvectors: in the plain norm ln(w)/T = 0.0087 (T = 100) */
    printf("linear oscillator, plain norm: lambda %.6f (exact %.6f)\n", lam, -l.zeta * l.w);
    CHECK_VALUE("linear.lambda_plain", lam, "1/s");
    CHECK_CLOSE_ABS("damped linear oscillator: lambda = -zeta w (plain norm)", -l.zeta * l.w, lam, 0.0087);
    /* in the norm (x, v/w) the rotation is nearly circular: bias O(zeta)/T */
    const double sc[2] = {1.0, l.w};
    lo.scale = sc;
    CHECK_INT("Benettin with a scaled norm", SPALL_OK, spall_lyapunov_benettin(&s, 0.0, y0, &lo, &lam));
    printf("linear oscillator, scaled norm: lambda %.6f\n", lam);
    CHECK_VALUE("linear.lambda_scaled", lam, "1/s");
    CHECK_CLOSE_ABS("damped linear oscillator: lambda = -zeta w (scaled norm)", -l.zeta * l.w, lam, 0.002);
}

/* A torus whose section is five loops visited in turn (the period-5 orbit of seed 000
 * after its Neimark-Sacker bifurcation near 10975 rpm): loop j = n mod 5 centred at
 * angle 2 pi j / 5 on the unit circle, radius 0.2, the phase on each loop advancing by the
 * golden rotation number per visit (irrational: the points fill the loops). It is no
 * single closed curve about the centroid (the roughness test fails), but the points lie
 * on curves: the nearest-neighbour cosine is near -1 and the motion is quasi-periodic.
 * A uniform cloud with the same (zero) Lyapunov exponent is not. */
static void test_k_loop_torus(void)
{
    enum { NP = 200 };
    static double pts[NP * 2], cloud[NP * 2];
    const double rho = 0.5 * (sqrt(5.0) - 1.0);
    unsigned long long st = 88172645463325252ull;
    for (int n = 0; n < NP; n++) {
        const int j = n % 5, v = n / 5;
        const double a = 2.0 * M_PI * j / 5.0, th = 2.0 * M_PI * rho * v;
        pts[2 * n] = cos(a) + 0.2 * cos(th);
        pts[2 * n + 1] = sin(a) + 0.2 * sin(th);
        for (int k = 0; k < 2; k++) {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            cloud[2 * n + k] = (double)(st >> 11) / 9007199254740992.0;
        }
    }
    double rough, al, alc;
    spall_poincare_closed_curve(pts, NP, 2, &rough);
    spall_poincare_curve_alignment(pts, NP, 2, &al);
    spall_poincare_curve_alignment(cloud, NP, 2, &alc);
    printf("5-loop torus: roughness %.3f, nearest-neighbour cos %.3f; cloud: %.3f\n", rough, al, alc);
    CHECK_VALUE("torus.roughness", rough, "");
    CHECK_VALUE("torus.alignment", al, "");
    CHECK_VALUE("torus.cloud_alignment", alc, "");
    CHECK_TRUE("5-loop torus is no single closed curve (roughness >= 0.05)", rough >= 0.05, NULL);
    CHECK_TRUE("5-loop torus lies on curves (median nearest-neighbour cos < -0.95)", al < -0.95, NULL);
    CHECK_TRUE("uniform cloud does not (median cos > -0.5)", alc > -0.5, NULL);
    spall_motion_opts mo = spall_motion_opts_default();
    mo.lyapunov = 0.0; /* a torus: zero exponent */
    spall_motion_info mi;
    spall_motion_classify(pts, NP, 2, &mo, &mi);
    printf("5-loop torus: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("5-loop torus is quasi-periodic", SPALL_MOTION_QUASIPERIODIC, mi.type);
    spall_motion_classify(cloud, NP, 2, &mo, &mi);
    printf("cloud: %s: %s\n", spall_motion_str(mi.type), mi.reason);
    CHECK_INT("a cloud with lambda = 0 stays unresolved", SPALL_MOTION_UNRESOLVED, mi.type);
    double dummy;
    CHECK_TRUE("curve alignment: 7 points are refused",
               spall_poincare_curve_alignment(pts, 7, 2, &dummy) != SPALL_OK, NULL);
}

int main(void)
{
    test_benettin_linear();
    test_sections();
    test_logistic();
    test_two_tone();
    test_k_loop_torus();
    test_duffing();
    test_lorenz();
    return check_summary();
}
