/* spall bench: the benchmark suite of issue 7 (not part of ctest).
 *
 *   cmake --build build --target bench        (or scripts/bench.sh, or build/bench/spall_bench)
 *
 * Each workload runs --reps times (default 5); the table prints medians, and every speed
 * figure is a ratio to the straightforward baseline (bench/baseline.c) measured in the
 * same process, so that the load of a shared machine cancels as far as it can.
 *
 *   W1  seed 000 2-DOF model, Table 1 parameters, 1 mm outer-race defect at 0 deg,
 *       12000 rpm, RK4 h = T/1000 (T = 1/BPFO), 500 periods from rest: baseline vs
 *       the library (rotor2dof + spall_integrate).
 *   W2  healthy, 20 speeds 1000..20000 rpm, 300 periods each, one Poincare sample per
 *       shaft revolution: baseline on 1 thread vs spall_sim_run on 1 and 2 threads.
 *   W3  work against precision: Poincare point after 100 periods at 12000 rpm (healthy)
 *       against a tight reference, for rk4 at several steps and dopri5/rkf45 at several
 *       tolerances; plotted (w3_calls, w3_wall) with the plot module.
 *   W4  envelope spectrum and 7-level fast kurtogram of a 2^20-sample record.
 *   W5  seed 000 healthy sweep 7000..16000 rpm, 50 rpm steps, 500 periods per point
 *       (Poincare per period, periods 450-499 kept), 1 and 2 threads (OpenMP loop over
 *       spall_sim_run; results compared bit for bit between thread counts).
 *   MEM peak RSS of `spall simulate` for 6 s and 60 s at 50 kHz (child's getrusage).
 *   PLOT 200 x 100 bifurcation diagram (PNG + SVG).
 *   ANALYZE the whole `spall analyze` process on the CWRU 105 record (121 265 samples at
 *       12 kHz) with --no-plots and with its figures, and `spall analyze --batch` of 50
 *       records (the three 12 kHz CWRU records repeated) on 2 threads: wall and CPU (the
 *       child's getrusage); skipped without the measured data (SPALL_SHARED_DIR or
 *       ../shared beside the source). */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <omp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "baseline.h"
#include "spall/integrator.h"
#include "spall/nonlinear.h"
#include "spall/plot.h"
#include "spall/rotor2dof.h"
#include "spall/signal.h"
#include "spall/sim.h"

#ifndef SPALL_EXE
#define SPALL_EXE "spall"
#endif
#ifndef SPALL_SOURCE_DIR
#define SPALL_SOURCE_DIR "."
#endif

/* Seed 000 Table 1 and section 4 as issue 7 lists them. */
#define RI 9.369e-3    /* inner race radius, m                      */
#define RO 14.131e-3   /* outer race radius, m                      */
#define DBALL 4.762e-3 /* ball diameter, m                          */
#define WDEF 1.0e-3    /* defect width, m                           */

static int g_reps = 5;
static const char *g_out = "bench-out";
static const char *g_spall = SPALL_EXE;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the calling thread: less sensitive than wall time to the other jobs of a
 * shared machine (it still includes their cache and frequency effects). */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void die(spall_status st, const char *what)
{
    fprintf(stderr, "spall_bench: %s failed: %s\n", what, spall_status_str(st));
    exit(1);
}

/* ---------------------------------------------------------------- the model set-up */

static double omega_of(double rpm)
{
    return rpm * 2.0 * M_PI / 60.0;
}

/* BPFO period T = 2 pi / (Z w_c), w_c = w_i R_i / (R_i + R_o) (stationary outer race). */
static double period_of(double rpm)
{
    double wc = omega_of(rpm) * RI / (RI + RO);
    return 2.0 * M_PI / (9.0 * wc);
}

static void base_params(double rpm, int defect, baseline_params *b)
{
    memset(b, 0, sizeof *b);
    b->z = 9;
    b->K = 7.055e9;
    b->c = 200.0;
    b->m = 0.6;
    b->u = 20e-6;
    b->fr = 6.0;
    b->omega_c = omega_of(rpm) * RI / (RI + RO);
    if (defect) {
        b->defect_centre = 0.0;
        b->defect_halfangle = WDEF / RO;                          /* issue 7 literally */
        b->defect_drop = 0.5 * DBALL * (1.0 - cos(WDEF / DBALL)); /* seed 000 eq. 15  */
    }
}

/* The library's model with the same numbers. Its defect window is the arc length L on
 * the race (half-angle L / (2 R_o)); W1 defines the half-angle as W / R_o, so the fast
 * path is given L = 2W and the seed 000 drop of width W. */
static void fast_params(double rpm, int defect, spall_rotor2dof_params *out);

static void fast_model(double rpm, int defect, spall_model *m)
{
    spall_rotor2dof_params p;
    fast_params(rpm, defect, &p);
    spall_status st = spall_rotor2dof_create(&p, m);
    if (st) die(st, "rotor2dof_create");
}

static void fast_params(double rpm, int defect, spall_rotor2dof_params *out)
{
    spall_rotor2dof_params p;
    spall_rotor2dof_params_seed000(&p);
    p.d = DBALL;
    p.r_inner = RI;
    p.r_outer = RO;
    p.omega_i = omega_of(rpm);
    p.omega_o = 0.0;
    p.omega_c = p.omega_i * RI / (RI + RO);
    if (defect) {
        spall_rotor2dof_defect *d = &p.defects[0];
        memset(d, 0, sizeof *d);
        d->race = SPALL_SIDE_OUTER;
        d->centre = 0.0;
        spall_status st = spall_defect_geom_init(&d->geom, spall_defect_profile_find("rectangular"),
                                                 SPALL_DROP_SEED000, 2.0 * WDEF, INFINITY,
                                                 0.5 * DBALL, RO, SPALL_SIDE_OUTER);
        if (st) die(st, "defect geometry");
        d->geom.drop_max = 0.5 * DBALL * (1.0 - cos(WDEF / DBALL));
        p.n_defects = 1;
    }
    *out = p;
}

/* Fixed-step (or adaptive) integration of the library model from rest over [0, t1]. */
static void fast_integrate(spall_model *m, const char *method, const spall_integrator_opts *io,
                           double t1, double *y, spall_counters *cnt)
{
    spall_integrator *w = NULL;
    spall_status st = spall_integrator_create(method, 4, io, &w);
    if (st) die(st, "integrator_create");
    memset(y, 0, 4 * sizeof *y);
    st = spall_integrate(w, &m->ode, 0.0, y, t1, 0.0, NULL, NULL);
    if (st) die(st, "spall_integrate");
    if (cnt) *cnt = spall_integrator_counters(w);
    spall_integrator_free(w);
}

/* ---------------------------------------------------------------- the table */

typedef struct row {
    char name[48];
    double value;
    char unit[12];
    char note[96];
} row;

static row g_rows[64];
static int g_nrows = 0;

static void add_row(const char *name, double value, const char *unit, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void add_row(const char *name, double value, const char *unit, const char *fmt, ...)
{
    row *r = &g_rows[g_nrows++];
    snprintf(r->name, sizeof r->name, "%s", name);
    r->value = value;
    snprintf(r->unit, sizeof r->unit, "%s", unit);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->note, sizeof r->note, fmt, ap);
    va_end(ap);
    printf("  %-36s %12.4g %-6s %s\n", r->name, r->value, r->unit, r->note);
    fflush(stdout);
}

/* ---------------------------------------------------------------- W1 */

static void w1(void)
{
    const double rpm = 12000.0, T = period_of(rpm), h = T / 1000.0;
    const long nsteps = 500000;
    baseline_params bp;
    base_params(rpm, 1, &bp);
    spall_model m;
    fast_model(rpm, 1, &m);
    spall_integrator_opts io = spall_integrator_opts_default();
    io.h = h;
    double tb[64], tf[64], cb[64], cf[64], zb[4], zf[4];
    printf("W1: 1 mm outer defect, 12000 rpm, RK4 h = T/1000, 500 periods (%ld steps)\n", nsteps);
    for (int r = 0; r < g_reps; r++) {
        double t0 = now_s(), c0 = cpu_s();
        memset(zb, 0, sizeof zb);
        baseline_rk4(&bp, zb, 0.0, h, nsteps, NULL, NULL);
        tb[r] = now_s() - t0;
        cb[r] = cpu_s() - c0;
        t0 = now_s();
        c0 = cpu_s();
        fast_integrate(&m, "rk4", &io, (double)nsteps * h, zf, NULL);
        tf[r] = now_s() - t0;
        cf[r] = cpu_s() - c0;
    }
    /* the same workload: states after 20 periods (before any chaotic growth) */
    double zb20[4] = {0}, zf20[4];
    baseline_rk4(&bp, zb20, 0.0, h, 20000, NULL, NULL);
    fast_integrate(&m, "rk4", &io, 20000.0 * h, zf20, NULL);
    double dx = hypot(zb20[0] - zf20[0], zb20[1] - zf20[1]) / hypot(zb20[0], zb20[1]);
    double mb = median(tb, g_reps), mf = median(tf, g_reps);
    add_row("W1 baseline", mb, "s", "%.0f ns/step", 1e9 * mb / nsteps);
    add_row("W1 spall rk4", mf, "s", "%.0f ns/step; |dx| vs baseline after 20 T: %.1e rel",
            1e9 * mf / nsteps, dx);
    add_row("W1 speed-up", mb / mf, "x", "target >= 10 (wall-time medians)");
    double mcb = median(cb, g_reps), mcf = median(cf, g_reps);
    add_row("W1 speed-up, CPU time", mcb / mcf, "x",
            "thread CPU time: baseline %.0f, spall %.0f ns/step", 1e9 * mcb / nsteps,
            1e9 * mcf / nsteps);
    spall_model_destroy(&m);
}

/* The kernels side by side (SPALL_KERNEL): healthy 12000 rpm, RK4 h = T/1000, 200 periods,
 * thread CPU time per step; and the final states, which must be the same bits. */
static void kernels(void)
{
    const double rpm = 12000.0, T = period_of(rpm);
    spall_integrator_opts io = spall_integrator_opts_default();
    io.h = T / 1000.0;
    const char *names[3] = {"scalar", "sse2", "avx"};
    double y0[4] = {0};
    printf("KERNEL: element kernels, healthy 12000 rpm, RK4 T/1000, 200 periods\n");
    for (int k = 0; k < 3; k++) {
        setenv("SPALL_KERNEL", names[k], 1);
        spall_model m;
        fast_model(rpm, 0, &m);
        double c[64], y[4];
        for (int r = 0; r < g_reps; r++) {
            double c0 = cpu_s();
            fast_integrate(&m, "rk4", &io, 200.0 * T, y, NULL);
            c[r] = cpu_s() - c0;
        }
        if (k == 0) memcpy(y0, y, sizeof y0);
        char nm[48];
        snprintf(nm, sizeof nm, "KERNEL %s", names[k]);
        add_row(nm, 1e9 * median(c, g_reps) / 200000.0, "ns/st",
                "CPU time per RK4 step; state %s the scalar kernel's",
                memcmp(y, y0, sizeof y) == 0 ? "bit-identical to" : "DIFFERS from");
        spall_model_destroy(&m);
    }
    unsetenv("SPALL_KERNEL");
}

/* ---------------------------------------------------------------- W2 and W5: sweeps */

typedef struct shaft_sampler {
    double Ts;
    long k, n;
    double sum;
} shaft_sampler;

static void shaft_cb(double t, const double *z, void *user)
{
    shaft_sampler *s = (shaft_sampler *)user;
    if (t >= (double)s->k * s->Ts) {
        s->sum += z[0];
        s->n++;
        s->k++;
    }
}

/* One library sweep point: healthy model at rpm, RK4 h = T/1000, `periods` periods,
 * transient `transient` periods, one Poincare section of period `sec` (s). Returns the
 * number of points and copies up to cap*4 values into pts. */
static size_t sweep_point(double rpm, int periods, int transient, int per_shaft, double *pts,
                          size_t cap)
{
    spall_model m;
    fast_model(rpm, 0, &m);
    const double T = period_of(rpm);
    spall_sim_opts o = spall_sim_opts_default();
    o.integrator = "rk4";
    o.iopts.h = T / 1000.0;
    o.t_end = periods * T;
    o.t_transient = transient * T;
    o.dt_out = T;
    o.n_sections = 1;
    o.section_period[0] = per_shaft ? 60.0 / rpm : T;
    snprintf(o.section_name[0], sizeof o.section_name[0], "%s", per_shaft ? "shaft" : "ballpass");
    spall_sim_result r;
    spall_status st = spall_sim_run(&m, &o, NULL, &r);
    if (st) die(st, "spall_sim_run");
    size_t n = r.n_points[0];
    if (pts) memcpy(pts, r.points[0], (n < cap ? n : cap) * 4 * sizeof *pts);
    spall_sim_result_free(&r);
    spall_model_destroy(&m);
    return n;
}

/* Two healthy sweep points side by side (spall_rotor2dof_batch_create: time in ball-pass
 * periods, h = 1/1000 of one, the same Poincare section for both), `periods` periods.
 * Copies up to cap points of each into pa and pb (4 values a point); returns the count. */
static size_t sweep_pair(double rpm_a, double rpm_b, int periods, int per_shaft, double *pa,
                         double *pb, size_t cap)
{
    spall_rotor2dof_params p[2];
    fast_params(rpm_a, 0, &p[0]);
    fast_params(rpm_b, 0, &p[1]);
    spall_model m;
    spall_status st = spall_rotor2dof_batch_create(p, 2, &m);
    if (st) die(st, "rotor2dof_batch_create");
    spall_sim_opts o = spall_sim_opts_default();
    o.integrator = "rk4";
    o.iopts.h = 1.0 / 1000.0;
    o.t_end = periods;
    o.dt_out = 1.0;
    o.n_sections = 1;
    o.section_period[0] = per_shaft ? m.period_shaft : 1.0;
    snprintf(o.section_name[0], sizeof o.section_name[0], "%s", per_shaft ? "shaft" : "ballpass");
    spall_sim_result r;
    st = spall_sim_run(&m, &o, NULL, &r);
    if (st) die(st, "spall_sim_run (batch)");
    size_t n = r.n_points[0];
    for (size_t k = 0; k < n && k < cap; k++)
        for (int c = 0; c < 4; c++) {
            pa[4 * k + c] = r.points[0][8 * k + c];
            pb[4 * k + c] = r.points[0][8 * k + 4 + c];
        }
    spall_sim_result_free(&r);
    spall_model_destroy(&m);
    return n;
}

static double sweep_run_pairs(int nthreads, const double *rpm, int npts, int periods, int per_shaft,
                              double *pts, size_t cap, size_t *npoints)
{
    double t0 = now_s();
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
    for (int i = 0; i < npts / 2; i++) {
        size_t n = sweep_pair(rpm[2 * i], rpm[2 * i + 1], periods, per_shaft,
                              pts + (size_t)(2 * i) * cap * 4, pts + (size_t)(2 * i + 1) * cap * 4, cap);
        npoints[2 * i] = npoints[2 * i + 1] = n;
    }
    return now_s() - t0;
}

static double sweep_run(int nthreads, const double *rpm, int npts, int periods, int transient,
                        int per_shaft, double *pts, size_t cap, size_t *npoints)
{
    double t0 = now_s();
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
    for (int i = 0; i < npts; i++)
        npoints[i] =
            sweep_point(rpm[i], periods, transient, per_shaft, pts + (size_t)i * cap * 4, cap);
    return now_s() - t0;
}

static void w2(void)
{
    enum { NS = 20, CAP = 128 };
    double rpm[NS];
    for (int i = 0; i < NS; i++)
        rpm[i] = 1000.0 * (i + 1);
    static double pts1[NS * CAP * 4], pts2[NS * CAP * 4], ptp1[NS * CAP * 4], ptp2[NS * CAP * 4];
    size_t np1[NS], np2[NS], npp1[NS], npp2[NS];
    double tb[64], t1[64], t2[64], tp1[64], tp2[64];
    printf("W2: healthy, 20 speeds 1000..20000 rpm, 300 periods each (6e6 steps), Poincare per "
           "shaft rev\n");
    for (int r = 0; r < g_reps; r++) {
        double t0 = now_s();
        for (int i = 0; i < NS; i++) {
            baseline_params bp;
            base_params(rpm[i], 0, &bp);
            shaft_sampler s = {60.0 / rpm[i], 1, 0, 0.0};
            double z[4] = {0};
            double h = period_of(rpm[i]) / 1000.0;
            baseline_rk4(&bp, z, 0.0, h, 300000, shaft_cb, &s);
        }
        tb[r] = now_s() - t0;
        t1[r] = sweep_run(1, rpm, NS, 300, 0, 1, pts1, CAP, np1);
        t2[r] = sweep_run(2, rpm, NS, 300, 0, 1, pts2, CAP, np2);
        tp1[r] = sweep_run_pairs(1, rpm, NS, 300, 1, ptp1, CAP, npp1);
        tp2[r] = sweep_run_pairs(2, rpm, NS, 300, 1, ptp2, CAP, npp2);
    }
    int same = memcmp(pts1, pts2, sizeof pts1) == 0 && memcmp(np1, np2, sizeof np1) == 0;
    int samep = memcmp(ptp1, ptp2, sizeof ptp1) == 0 && memcmp(npp1, npp2, sizeof npp1) == 0;
    /* the pairs against the lone runs, speed by speed: the largest position difference
     * over the Poincare points, relative to the largest position; where the motion is
     * chaotic, rounding-level differences grow (as between any two correct codes) */
    int agree = 0, counts = 1;
    double worst_agree = 0.0;
    char differ[96] = "";
    for (int i = 0; i < NS; i++) {
        counts &= npp1[i] == np1[i];
        double dmax = 0.0, xmax = 0.0;
        for (size_t k = 0; k < np1[i] && k < CAP; k++)
            for (int c = 0; c < 2; c++) {
                size_t j = ((size_t)i * CAP + k) * 4 + c;
                dmax = fmax(dmax, fabs(ptp1[j] - pts1[j]));
                xmax = fmax(xmax, fabs(pts1[j]));
            }
        if (dmax <= 1e-9 * xmax) {
            agree++;
            worst_agree = fmax(worst_agree, dmax / xmax);
        } else {
            size_t u = strlen(differ);
            snprintf(differ + u, sizeof differ - u, "%s%.0f", u ? "," : "", rpm[i] / 1000.0);
        }
    }
    double mb = median(tb, g_reps), m1 = median(t1, g_reps), m2 = median(t2, g_reps);
    double mp1 = median(tp1, g_reps), mp2 = median(tp2, g_reps);
    add_row("W2 baseline, 1 thread", mb, "s", "%.0f ns/step", 1e9 * mb / 6e6);
    add_row("W2 spall, 1 thread", m1, "s", "%.1fx baseline", mb / m1);
    add_row("W2 spall, 2 threads", m2, "s", "Poincare points identical to 1 thread: %s",
            same ? "yes" : "NO");
    add_row("W2 speed-up (2 thr vs baseline 1)", mb / m2, "x", "target >= 20; one point per run");
    add_row("W2 spall pairs, 1 thread", mp1, "s", "%.1fx baseline; rotor2dof batch of 2", mb / mp1);
    add_row("W2 spall pairs, 2 threads", mp2, "s", "identical to 1 thread: %s; %s",
            samep ? "yes" : "NO", counts ? "point counts as lone" : "POINT COUNTS DIFFER");
    add_row("W2 pairs vs lone runs", (double)agree, "speeds", "of 20 agree to 1e-9 rel (worst %.1e); "
            "differ: %s krpm", worst_agree, differ[0] ? differ : "none");
    add_row("W2 speed-up, pairs (2 thr vs 1)", mb / mp2, "x", "target >= 20");
}

static void w5(void)
{
    enum { NS = 181, CAP = 64 };
    static double rpm[NS];
    for (int i = 0; i < NS; i++)
        rpm[i] = 7000.0 + 50.0 * i;
    static double pts1[NS * CAP * 4], pts2[NS * CAP * 4];
    static size_t np1[NS], np2[NS];
    double t1[64], t2[64];
    const int reps = g_reps < 3 ? g_reps : 3; /* the longest workload: at most 3 runs */
    printf("W5: seed 000 healthy sweep 7000..16000 rpm / 50 rpm (181 points), 500 periods each "
           "(9.05e7 steps)\n");
    for (int r = 0; r < reps; r++) {
        t1[r] = sweep_run(1, rpm, NS, 500, 450, 0, pts1, CAP, np1);
        t2[r] = sweep_run(2, rpm, NS, 500, 450, 0, pts2, CAP, np2);
    }
    int same = memcmp(pts1, pts2, sizeof pts1) == 0 && memcmp(np1, np2, sizeof np1) == 0;
    /* the motion at two reference speeds (seed 000: period-1 at 8000 and 12000 rpm) */
    size_t per[2];
    const int idx[2] = {20, 100};
    for (int k = 0; k < 2; k++)
        if (spall_period_detect(pts1 + (size_t)idx[k] * CAP * 4, np1[idx[k]], 4, 20, 1e-6, &per[k]))
            per[k] = 0;
    double m1 = median(t1, reps), m2 = median(t2, reps);
    add_row("W5 sweep, 1 thread", m1, "s", "%.0f ns/step; period at 8000/12000 rpm: %zu/%zu",
            1e9 * m1 / 9.05e7, per[0], per[1]);
    add_row("W5 sweep, 2 threads", m2, "s", "target < 10 s; identical to 1 thread: %s",
            same ? "yes" : "NO");
    add_row("W5 parallel efficiency", 100.0 * m1 / (2.0 * m2), "%", "target >= 85 %%");
}

/* `spall sweep` of examples/sweeps/seed000_fig7a_healthy.ini over 7000:16000:50 rpm on
 * `threads` threads (the user's command, with its classification and records); wall s. */
static double cli_sweep(int threads)
{
    char dir[600], thr[16], cas[700], cmd[700];
    snprintf(dir, sizeof dir, "%s/w5_sweep_%d", g_out, threads);
    snprintf(thr, sizeof thr, "%d", threads);
    snprintf(cas, sizeof cas, "%s/examples/sweeps/seed000_fig7a_healthy.ini", SPALL_SOURCE_DIR);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) return NAN;
    double t0 = now_s();
    pid_t pid = fork();
    if (pid < 0) return NAN;
    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) dup2(fd, 1);
        execl(g_spall, g_spall, "sweep", cas, "--param", "operating.speed=7000:16000:50rpm",
              "--threads", thr, "--out", dir, "--force", "--no-plots", "--quiet", (char *)NULL);
        _exit(127);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return NAN;
    double w = now_s() - t0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "spall_bench: spall sweep --threads %d exited with status %d\n", threads,
                WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return NAN;
    }
    return w;
}

static void w5_cli(void)
{
    const int reps = g_reps < 3 ? g_reps : 3;
    double t1[64], t2[64];
    printf("W5 (CLI): spall sweep examples/sweeps/seed000_fig7a_healthy.ini, 181 speeds, 1 and 2 "
           "threads\n");
    for (int r = 0; r < reps; r++) {
        t1[r] = cli_sweep(1);
        t2[r] = cli_sweep(2);
    }
    double m1 = median(t1, reps), m2 = median(t2, reps);
    add_row("W5 spall sweep CLI, 1 thread", m1, "s", "whole command: records, classification");
    add_row("W5 spall sweep CLI, 2 threads", m2, "s", "target < 10 s; efficiency %.0f %%",
            100.0 * m1 / (2.0 * m2));
}

/* ---------------------------------------------------------------- W3 */

typedef struct w3_pt {
    const char *method;
    double knob; /* rk4: steps per period; adaptive: rtol */
    double err, calls, wall, cpu;
} w3_pt;

static double w3_error(const double *y, const double *ref)
{
    return hypot(y[0] - ref[0], y[1] - ref[1]) / hypot(ref[0], ref[1]);
}

static void w3_run(spall_model *m, const char *method, double knob, double t1, const double *ref,
                   w3_pt *pt)
{
    spall_integrator_opts io = spall_integrator_opts_default();
    static double atol[4];
    if (strcmp(method, "rk4") == 0 || strcmp(method, "rk4-generic") == 0) {
        io.h = period_of(12000.0) / knob;
    } else {
        /* chosen scales: 10 um for displacements, 10 mm/s for velocities */
        atol[0] = atol[1] = knob * 1e-5;
        atol[2] = atol[3] = knob * 1e-2;
        io.rtol = knob;
        io.atol_vec = atol;
    }
    double wall[64], cpu[64], y[4];
    spall_counters c;
    /* "rk4-generic", "dopri5-generic": the stepper without the model's fused kernel
     * (opts.fused_off, case key solver.fused = false): the integrators compared on one
     * right-hand side */
    const int generic = strstr(method, "-generic") != NULL;
    const char *stepper = strcmp(method, "rk4-generic") == 0 ? "rk4"
                          : strcmp(method, "dopri5-generic") == 0 ? "dopri5" : method;
    io.fused_off = generic;
    /* short runs (ms) are repeated inside one timing, at least 0.05 s of work */
    double c0 = cpu_s();
    fast_integrate(m, stepper, &io, t1, y, &c);
    double once = cpu_s() - c0;
    int inner = once > 0.05 ? 1 : (int)ceil(0.05 / fmax(once, 1e-4));
    for (int r = 0; r < g_reps; r++) {
        double t0 = now_s();
        c0 = cpu_s();
        for (int k = 0; k < inner; k++)
            fast_integrate(m, stepper, &io, t1, y, &c);
        wall[r] = (now_s() - t0) / inner;
        cpu[r] = (cpu_s() - c0) / inner;
    }
    pt->method = method;
    pt->knob = knob;
    pt->err = ref ? w3_error(y, ref) : 0.0;
    pt->calls = (double)c.rhs_calls;
    pt->wall = median(wall, g_reps);
    pt->cpu = median(cpu, g_reps);
}

static void w3_plot(const w3_pt *pts, int n, int use_wall, const char *base)
{
    /* one x axis for all methods: the union of log10(x), NaN where a method has no point */
    static double x[256], ys[5][256];
    static const char *const names[5] = {"rk4", "rk4-generic", "dopri5", "dopri5-generic", "rkf45"};
    int idx[256], all = n;
    n = 0;
    for (int i = 0; i < all; i++)
        /* the generic runs have the fused runs' calls and errors: only on the wall-time plot */
        if (use_wall || strstr(pts[i].method, "-generic") == NULL) idx[n++] = i;
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0; j--) {
            double a = use_wall ? pts[idx[j - 1]].wall : pts[idx[j - 1]].calls;
            double b = use_wall ? pts[idx[j]].wall : pts[idx[j]].calls;
            if (a > b) {
                int t = idx[j];
                idx[j] = idx[j - 1];
                idx[j - 1] = t;
            }
        }
    for (int i = 0; i < n; i++) {
        const w3_pt *p = &pts[idx[i]];
        x[i] = log10(use_wall ? p->wall : p->calls);
        for (int s = 0; s < 5; s++)
            ys[s][i] = strcmp(p->method, names[s]) == 0 ? log10(p->err) : NAN;
    }
    const double *yy[5] = {ys[0], ys[1], ys[2], ys[3], ys[4]};
    spall_figure fig;
    spall_figure_init(&fig);
    char path[512];
    snprintf(path, sizeof path, "%s/%s", g_out, base);
    fig.path_base = path;
    fig.title = use_wall ? "W3: Poincare-point error against wall time (12000 rpm, healthy)"
                         : "W3: Poincare-point error against right-hand-side calls";
    fig.xlabel = use_wall ? "log10(wall time / s)" : "log10(rhs calls)";
    fig.ylabel = "log10(relative error of (x, y) at t = 100 T)";
    fig.names = names;
    spall_status st = spall_plot_rms_speed(&fig, x, (size_t)n, yy, 5);
    if (st) fprintf(stderr, "spall_bench: W3 plot failed: %s\n", spall_status_str(st));
}

static void w3(void)
{
    const double rpm = 12000.0, T = period_of(rpm), t1 = 100.0 * T, target = 1e-8;
    spall_model m;
    fast_model(rpm, 0, &m);
    printf("W3: Poincare point at t = 100 T, 12000 rpm healthy, against dopri5 rtol 1e-13\n");
    /* the reference, cross-checked against rk4 with T/32000 */
    w3_pt ref, chk;
    double yref[4], ychk[4];
    {
        int keep = g_reps;
        g_reps = 1;
        spall_integrator_opts io = spall_integrator_opts_default();
        static double atol[4] = {1e-18, 1e-18, 1e-15, 1e-15};
        io.rtol = 1e-13;
        io.atol_vec = atol;
        fast_integrate(&m, "dopri5", &io, t1, yref, NULL);
        io = spall_integrator_opts_default();
        io.h = T / 32000.0;
        fast_integrate(&m, "rk4", &io, t1, ychk, NULL);
        g_reps = keep;
        (void)ref;
        (void)chk;
    }
    add_row("W3 reference check", w3_error(ychk, yref), "rel", "dopri5 1e-13 vs rk4 T/32000");
    static w3_pt pts[160];
    int n = 0;
    const double rk_steps[] = {250,  354,  500,  707,  1000,  1414, 2000,
                               2828, 4000, 5657, 8000, 11314, 16000};
    const int nrk = (int)(sizeof rk_steps / sizeof rk_steps[0]);
    for (int i = 0; i < nrk; i++)
        w3_run(&m, "rk4", rk_steps[i], t1, yref, &pts[n++]);
    const int g0 = n; /* the same steps through the generic stepper (same errors, same bits) */
    for (int i = 0; i < nrk; i++)
        w3_run(&m, "rk4-generic", rk_steps[i], t1, yref, &pts[n++]);
    enum { NA = 3 };
    /* dopri5 takes the model's fused kernel (ode.dopri5_fused), dopri5-generic the stepper
     * (the same steps and bits), rkf45 has no fused kernel */
    const char *adapt[NA] = {"dopri5", "dopri5-generic", "rkf45"};
    int a0[NA];
    for (int a = 0; a < NA; a++) {
        a0[a] = n;
        for (int k = 10; k <= 24; k++)
            w3_run(&m, adapt[a], pow(10.0, -0.5 * k), t1, yref, &pts[n++]);
    }
    FILE *f = NULL;
    char path[512];
    snprintf(path, sizeof path, "%s/w3.csv", g_out);
    f = fopen(path, "w");
    if (f) {
        fprintf(f, "method,steps_per_period_or_rtol,rel_error,rhs_calls,wall_s,cpu_s\n");
        for (int i = 0; i < n; i++)
            fprintf(f, "%s,%.6g,%.6e,%.0f,%.6e,%.6e\n", pts[i].method, pts[i].knob, pts[i].err,
                    pts[i].calls, pts[i].wall, pts[i].cpu);
        fclose(f);
    }
    /* the coarsest setting at which it and every finer one reach the target */
    int best_rk = -1;
    for (int i = nrk - 1; i >= 0 && pts[i].err <= target; i--)
        best_rk = i;
    int best_a[NA] = {-1, -1, -1};
    for (int a = 0; a < NA; a++)
        for (int i = a0[a] + 14; i >= a0[a] && pts[i].err <= target; i--)
            best_a[a] = i;
    if (best_rk >= 0) {
        add_row("W3 rk4 at 1e-8", pts[best_rk].wall, "s", "h = T/%.0f, %.0f rhs calls, err %.1e",
                pts[best_rk].knob, pts[best_rk].calls, pts[best_rk].err);
        add_row("W3 rk4-generic at 1e-8", pts[g0 + best_rk].wall, "s",
                "the same steps without the fused kernel; err %.1e", pts[g0 + best_rk].err);
    }
    else
        add_row("W3 rk4 at 1e-8", NAN, "s", "not reached with h >= T/16000");
    for (int a = 0; a < NA; a++) {
        char nm[48];
        snprintf(nm, sizeof nm, "W3 %s at 1e-8", adapt[a]);
        int b = best_a[a];
        if (b < 0) {
            add_row(nm, NAN, "s", "not reached with rtol >= 1e-12");
            continue;
        }
        add_row(nm, pts[b].wall, "s", "rtol %.1e, %.0f rhs calls, err %.1e", pts[b].knob,
                pts[b].calls, pts[b].err);
        if (best_rk >= 0) {
            /* fused against fused, generic against generic (rkf45 has one path: both) */
            const w3_pt *rf = &pts[best_rk], *rg = &pts[g0 + best_rk];
            const int gen = strstr(adapt[a], "-generic") != NULL;
            if (!gen) {
                snprintf(nm, sizeof nm, "W3 %s / rk4 wall time", adapt[a]);
                add_row(nm, pts[b].wall / rf->wall, "ratio",
                        "target <= 0.2; vs the fused rk4; CPU %.3f, rhs calls %.3f",
                        pts[b].cpu / rf->cpu, pts[b].calls / rf->calls);
            }
            if (gen || strcmp(adapt[a], "rkf45") == 0) {
                snprintf(nm, sizeof nm, "W3 %s / rk4-generic wall", adapt[a]);
                add_row(nm, pts[b].wall / rg->wall, "ratio",
                        "both without fused kernels; CPU-time ratio %.3f", pts[b].cpu / rg->cpu);
            }
        }
    }
    w3_plot(pts, n, 0, "w3_calls");
    w3_plot(pts, n, 1, "w3_wall");
    spall_model_destroy(&m);
}

/* ---------------------------------------------------------------- W4 and the plot */

/* Deterministic test record: impacts at 107.3 Hz ringing a 4.7 kHz resonance (decay
 * 600 1/s), plus Gaussian noise (xorshift64 + Box-Muller). */
static void make_record(double *x, size_t n, double fs)
{
    unsigned long long s = 0x9E3779B97F4A7C15ull;
    const double fi = 107.3, fr = 4700.0, a = 600.0;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        double tau = fmod(t, 1.0 / fi);
        x[i] = exp(-a * tau) * sin(2.0 * M_PI * fr * tau);
    }
    for (size_t i = 0; i + 1 < n; i += 2) {
        double u[2];
        for (int k = 0; k < 2; k++) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            u[k] = ((double)(s >> 11) + 0.5) / 9007199254740992.0;
        }
        double rr = sqrt(-2.0 * log(u[0]));
        x[i] += 0.5 * rr * cos(2.0 * M_PI * u[1]);
        x[i + 1] += 0.5 * rr * sin(2.0 * M_PI * u[1]);
    }
}

static void w4(void)
{
    const size_t n = (size_t)1 << 20;
    const double fs = 50000.0;
    double *x = malloc(n * sizeof *x), *spec = malloc((n / 2 + 1) * sizeof *spec);
    if (!x || !spec) {
        fprintf(stderr, "spall_bench: out of memory\n");
        exit(1);
    }
    make_record(x, n, fs);
    printf("W4: envelope spectrum and 7-level fast kurtogram of 2^20 samples at 50 kHz\n");
    spall_envelope *e = NULL;
    double t0 = now_s();
    spall_status st = spall_envelope_create(n, "hann", &e);
    if (st) die(st, "envelope_create");
    double tplan = now_s() - t0;
    double te[64], tk[64];
    for (int r = 0; r < g_reps; r++) {
        t0 = now_s();
        st = spall_envelope_spectrum(e, x, fs, 3000.0, 6500.0, 4, 1, spec);
        if (st) die(st, "envelope_spectrum");
        te[r] = now_s() - t0;
    }
    /* the envelope spectrum's peak should sit at the impact rate */
    size_t ipk = 1;
    for (size_t i = 2; i < n / 2; i++)
        if ((double)i * fs / n < 500.0 && spec[i] > spec[ipk]) ipk = i;
    spall_kurtogram *k = NULL;
    t0 = now_s();
    st = spall_kurtogram_create(n, 7, &k);
    if (st) die(st, "kurtogram_create");
    double tkplan = now_s() - t0;
    spall_kurtogram_pick pick;
    for (int r = 0; r < g_reps; r++) {
        t0 = now_s();
        st = spall_kurtogram_compute(k, x, fs, 0.0, &pick);
        if (st) die(st, "kurtogram_compute");
        tk[r] = now_s() - t0;
    }
    add_row("W4 envelope spectrum 2^20", median(te, g_reps), "s",
            "target < 0.2 s; plan %.3f s; peak %.2f Hz (107.3)", tplan, (double)ipk * fs / n);
    add_row("W4 kurtogram 7 levels 2^20", median(tk, g_reps), "s",
            "target < 2 s; create %.3f s; pick %.0f Hz / %.0f Hz bw", tkplan, pick.fc, pick.bw);
    spall_kurtogram_free(k);
    spall_envelope_free(e);
    free(x);
    free(spec);
}

static void plot_bif(void)
{
    enum { NP = 200, NQ = 100 };
    static double par[NP * NQ], val[NP * NQ];
    /* logistic map x -> a x (1 - x), a in [2.8, 4): a bifurcation picture of the same size */
    for (int i = 0; i < NP; i++) {
        double a = 2.8 + 1.2 * i / NP, xx = 0.3;
        for (int k = 0; k < 500; k++)
            xx = a * xx * (1.0 - xx);
        for (int k = 0; k < NQ; k++) {
            xx = a * xx * (1.0 - xx);
            par[i * NQ + k] = a;
            val[i * NQ + k] = xx;
        }
    }
    spall_figure fig;
    spall_figure_init(&fig);
    char path[512];
    snprintf(path, sizeof path, "%s/bifurcation", g_out);
    fig.path_base = path;
    fig.title = "bench: 200 x 100 bifurcation diagram";
    fig.xlabel = "parameter";
    fig.ylabel = "value";
    double t[64];
    for (int r = 0; r < g_reps; r++) {
        double t0 = now_s();
        spall_status st = spall_plot_bifurcation(&fig, par, val, (size_t)NP * NQ);
        if (st) die(st, "plot_bifurcation");
        t[r] = now_s() - t0;
    }
    add_row("PLOT bifurcation 200x100 png+svg", median(t, g_reps), "s", "target < 2 s");
}

/* ---------------------------------------------------------------- memory */

/* VmRSS of a process in kB (0 when unreadable). */
static long rss_kb(pid_t pid)
{
    char path[64], line[256];
    snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
    FILE *f = fopen(path, "r");
    long v = 0;
    if (!f) return 0;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmRSS:", 6) == 0) v = atol(line + 6);
    fclose(f);
    return v;
}

/* Runs `spall simulate` (the built-in default case: 12000 rpm, 1 mm outer defect) for
 * `duration` s at 50 kHz with the .mat time series and no plots. Returns the peak RSS of
 * the whole run (the child's getrusage); *stream_mb gets the largest RSS polled (every
 * 20 ms, profile in mem_profile_<d>s.csv) before timeseries.mat appears: integration,
 * streaming and the MAT commit, without the end-of-run analysis. */
static double child_rss_mb(double duration, double *wall, double *stream_mb)
{
    char dur[64], dir[600], mat[700];
    snprintf(dur, sizeof dur, "solver.duration=%g", duration);
    snprintf(dir, sizeof dir, "%s/mem_%gs", g_out, duration);
    snprintf(mat, sizeof mat, "%s/timeseries.mat", dir);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "spall_bench: could not remove %s\n", dir);
    double t0 = now_s();
    pid_t pid = fork();
    if (pid < 0) return NAN;
    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) dup2(fd, 1);
        execl(g_spall, g_spall, "simulate", "--set", "solver.periods=", "--set",
              "solver.transient_periods=", "--set", dur, "--set", "solver.transient=0.1", "--set",
              "solver.sample_rate=50kHz", "--set", "output.csv=false", "--out", dir, "--force",
              "--no-plots", "--quiet", (char *)NULL);
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    enum { NPROF = 20000 };
    static double pt[NPROF];
    static long pv[NPROF];
    int np = 0, n_before_mat = -1;
    for (;;) {
        pid_t got = wait4(pid, &status, WNOHANG, &ru);
        if (got == pid) break;
        if (got < 0) return NAN;
        if (np < NPROF) {
            pt[np] = now_s() - t0;
            pv[np++] = rss_kb(pid);
            struct stat sb;
            if (n_before_mat < 0 && stat(mat, &sb) == 0) n_before_mat = np - 1;
        }
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    /* the RSS profile; "streaming" = the largest RSS before timeseries.mat appears (the
     * writer renames it into place when its commit ends; the analysis follows) */
    long peak_stream = 0;
    char prof[700];
    snprintf(prof, sizeof prof, "%s/mem_profile_%gs.csv", g_out, duration);
    FILE *pf = fopen(prof, "w");
    if (pf) fprintf(pf, "wall_s,rss_kB\n");
    for (int i = 0; i < np; i++) {
        if (i < n_before_mat && pv[i] > peak_stream) peak_stream = pv[i];
        if (pf) fprintf(pf, "%.3f,%ld\n", pt[i], pv[i]);
    }
    if (pf) fclose(pf);
    if (n_before_mat < 0) n_before_mat = np;
    *wall = now_s() - t0;
    *stream_mb = (double)peak_stream / 1024.0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "spall_bench: %s simulate (%g s) exited with status %d\n", g_spall,
                duration, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return NAN;
    }
    /* the output is large (the .mat of 3e6 samples x 9 channels); drop it */
    if (system(cmd) != 0) fprintf(stderr, "spall_bench: could not remove %s\n", dir);
    return (double)ru.ru_maxrss / 1024.0;
}

static void mem(void)
{
    printf(
        "MEM: spall simulate (default case: 12000 rpm, 1 mm outer defect), 50 kHz, .mat output\n");
    double w6 = 0, w60 = 0, s6 = 0, s60 = 0;
    double r6 = child_rss_mb(6.0, &w6, &s6);
    double r60 = child_rss_mb(60.0, &w60, &s60);
    add_row("MEM RSS until the .mat is written, 6 s", s6, "MB",
            "integration + streaming + MAT commit (polled)");
    add_row("MEM RSS until the .mat is written, 60 s", s60, "MB", "target < 50 MB and flat");
    add_row("MEM peak RSS, 6 s record", r6, "MB", "whole run incl. end analysis; wall %.1f s", w6);
    add_row("MEM peak RSS, 60 s record", r60, "MB", "target < 50 MB; wall %.1f s", w60);
}

/* ---------------------------------------------------------------- ANALYZE */

/* Runs argv (g_spall first) as a child with stdout to /dev/null; wall s, *cpu = the
 * child's user + system s; NAN when it fails. */
static double child_run(char *const *argv, double *cpu)
{
    double t0 = now_s();
    pid_t pid = fork();
    if (pid < 0) return NAN;
    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) dup2(fd, 1);
        execv(g_spall, argv);
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    if (wait4(pid, &status, 0, &ru) != pid) return NAN;
    double w = now_s() - t0;
    *cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "spall_bench: %s %s exited with status %d\n", g_spall, argv[1],
                WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return NAN;
    }
    return w;
}

static void analyze(void)
{
    char data[800], rec[900], dir[700], man[700];
    const char *shared = getenv("SPALL_SHARED_DIR");
    snprintf(data, sizeof data, "%s/data/cwru", shared ? shared : SPALL_SOURCE_DIR "/../shared");
    snprintf(rec, sizeof rec, "%s/CWRU_105_IR007_0HP.mat", data);
    if (access(rec, R_OK) != 0) {
        printf("ANALYZE: skipped (no measured data at %s)\n", data);
        return;
    }
    printf("ANALYZE: spall analyze CWRU 105 (121 265 samples at 12 kHz), without and with figures; "
           "--batch of 50 records on 2 threads\n");
    snprintf(dir, sizeof dir, "%s/analyze", g_out);
    char *a1[] = {(char *)g_spall, "analyze", rec, "--bearing", "6205", "--fs", "12000", "--rpm", "1797",
                  "--out", dir, "--force", "--no-plots", "--quiet", NULL};
    char *a2[] = {(char *)g_spall, "analyze", rec, "--bearing", "6205", "--fs", "12000", "--rpm", "1797",
                  "--out", dir, "--force", "--quiet", NULL};
    double w1[64], c1[64], w2[64], c2[64];
    for (int r = 0; r < g_reps; r++) {
        w1[r] = child_run(a1, &c1[r]);
        w2[r] = child_run(a2, &c2[r]);
    }
    double mc1 = median(c1, g_reps), mc2 = median(c2, g_reps);
    add_row("ANALYZE no plots, wall", median(w1, g_reps), "s", "target <= 0.05 s (whole process)");
    add_row("ANALYZE no plots, CPU", mc1, "s", "user + system of the process");
    add_row("ANALYZE with figures, wall", median(w2, g_reps), "s", "4 figures x PNG + SVG, report.html");
    add_row("ANALYZE with figures, CPU", mc2, "s", "figures and report: %.3f s", mc2 - mc1);
    /* the batch: 50 rows over the three 12 kHz records */
    snprintf(man, sizeof man, "%s/analyze_batch50.csv", g_out);
    FILE *f = fopen(man, "w");
    if (!f) return;
    static const char *const recs[3] = {"CWRU_105_IR007_0HP.mat", "CWRU_118_B007_0HP.mat",
                                        "CWRU_130_OR007at6_0HP.mat"};
    fprintf(f, "file,fs,bearing\n");
    for (int i = 0; i < 50; i++) fprintf(f, "%s/%s,12000,6205\n", data, recs[i % 3]);
    fclose(f);
    snprintf(dir, sizeof dir, "%s/analyze_batch50", g_out);
    char *a3[] = {(char *)g_spall, "analyze", "--batch", man, "--out", dir, "--force", "--threads", "2",
                  "--no-plots", "--quiet", NULL};
    const int reps = g_reps < 3 ? g_reps : 3;
    double w3[64], c3[64];
    for (int r = 0; r < reps; r++) w3[r] = child_run(a3, &c3[r]);
    add_row("ANALYZE batch of 50, 2 threads, wall", median(w3, reps), "s", "target < 3 s on 2 cores");
    add_row("ANALYZE batch of 50, CPU", median(c3, reps), "s", "%.3f s a record",
            median(c3, reps) / 50.0);
}

/* ---------------------------------------------------------------- main */

static int wanted(const char *only, const char *name)
{
    if (!only) return 1;
    char buf[256];
    snprintf(buf, sizeof buf, ",%s,", only);
    char key[32];
    snprintf(key, sizeof key, ",%s,", name);
    return strstr(buf, key) != NULL;
}

int main(int argc, char **argv)
{
    const char *only = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
            g_reps = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            g_out = argv[++i];
        } else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            only = argv[++i];
        } else if (strcmp(argv[i], "--spall") == 0 && i + 1 < argc) {
            g_spall = argv[++i];
        } else {
            printf("usage: spall_bench [--reps N (5)] [--out DIR (bench-out)] [--only "
                   "W1,W2,W3,W4,W5,W5CLI,MEM,PLOT,ANALYZE]\n"
                   "                   [--spall PATH-TO-spall]\n");
            return strcmp(argv[i], "--help") == 0 ? 0 : 2;
        }
    }
    if (g_reps < 1 || g_reps > 64) g_reps = 5;
    if (mkdir(g_out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "spall_bench: cannot create %s\n", g_out);
        return 1;
    }
    printf("spall bench: %d repetitions per workload, medians; ratios measured in this run\n",
           g_reps);
    if (wanted(only, "W1")) w1();
    if (wanted(only, "KERNEL")) kernels();
    if (wanted(only, "W2")) w2();
    if (wanted(only, "W3")) w3();
    if (wanted(only, "W4")) w4();
    if (wanted(only, "PLOT")) plot_bif();
    if (wanted(only, "W5")) w5();
    if (wanted(only, "W5CLI")) w5_cli();
    if (wanted(only, "MEM")) mem();
    if (wanted(only, "ANALYZE")) analyze();
    printf("\n%-38s %12s %-6s %s\n", "workload", "median", "unit", "note");
    for (int i = 0; i < g_nrows; i++)
        printf("%-38s %12.4g %-6s %s\n", g_rows[i].name, g_rows[i].value, g_rows[i].unit,
               g_rows[i].note);
    char path[600];
    snprintf(path, sizeof path, "%s/bench.csv", g_out);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "workload,median,unit,note\n");
        for (int i = 0; i < g_nrows; i++)
            fprintf(f, "\"%s\",%.6g,%s,\"%s\"\n", g_rows[i].name, g_rows[i].value, g_rows[i].unit,
                    g_rows[i].note);
        fclose(f);
    }
    return 0;
}
