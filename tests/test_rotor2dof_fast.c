/* The fast paths of the 2-DOF rotor (issue 7) give the bits of the plain ones:
 *  - the phasor (src/models/phasor_impl.h) against cos/sin of the phase, and its result
 *    independent of the order of the queries;
 *  - the fused RK4 kernel (ode.rk4_fused) against the generic "rk4" stepper
 *    (spall_integrator_opts.fused_off, case key solver.fused = false), bit for bit, with and without defects of every kind, friction,
 *    unbalance and support, through spall_integrate with output sampling and through
 *    spall_sim_run with Poincare sections;
 *  - the fused kernel on the portable path (SPALL_KERNEL=scalar) against the AVX one;
 *  - the reuse of the defect-window decisions against the full test on every evaluation
 *    (spall_rotor2dof_params.full_window_test), bit for bit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "models/phasor_impl.h"
#include "spall/bearing.h"
#include "spall/integrator.h"
#include "spall/rotor2dof.h"
#include "spall/sim.h"

#define RPM(x) ((x) * 2.0 * M_PI / 60.0)

/* The variant of the next runs: the generic stepper (opts.fused_off), the portable
 * element kernel (SPALL_KERNEL=scalar, an environment switch of the same bits), the full
 * window test (params.full_window_test). */
enum { V_DEFAULT, V_GENERIC, V_SCALAR, V_FULL_WINDOW };
static const char *const v_name[] = {"default", "fused_off", "SPALL_KERNEL=scalar",
                                     "full_window_test"};
static int g_variant = V_DEFAULT;

static void set_variant(int v)
{
    g_variant = v;
    if (v == V_SCALAR)
        setenv("SPALL_KERNEL", "scalar", 1);
    else
        unsetenv("SPALL_KERNEL");
}

/* opts with the variant's switch */
static spall_integrator_opts opts_variant(void)
{
    spall_integrator_opts o = spall_integrator_opts_default();
    o.fused_off = g_variant == V_GENERIC;
    return o;
}

enum { CFG_HEALTHY, CFG_OUTER, CFG_INNER2, CFG_FINITE, CFG_ELEMENT, CFG_FRICTION, CFG_N };
static const char *const cfg_name[CFG_N] = {
    "healthy", "outer 1 mm", "two inner 0.5 mm", "outer finite-size", "element", "friction+unbalance+support"};

static void params(int cfg, double rpm, spall_rotor2dof_params *p)
{
    spall_bearing b;
    spall_catalogue_find("6002", &b);
    spall_rotor2dof_params_from_bearing(&b, RPM(rpm), 0.0, 7.055e9, p);
    const spall_defect_profile *rect = spall_defect_profile_find("rectangular");
    switch (cfg) {
    case CFG_OUTER:
        p->n_defects = 1;
        p->defects[0].race = SPALL_SIDE_OUTER;
        spall_defect_geom_init(&p->defects[0].geom, rect, SPALL_DROP_SEED000, 1e-3, INFINITY,
                               0.5 * p->d, p->r_outer, SPALL_SIDE_OUTER);
        break;
    case CFG_INNER2:
        p->n_defects = 2;
        for (int k = 0; k < 2; k++) {
            p->defects[k].race = SPALL_SIDE_INNER;
            p->defects[k].centre = k * M_PI;
            spall_defect_geom_init(&p->defects[k].geom, rect, SPALL_DROP_SEED000, 0.5e-3, INFINITY,
                                   0.5 * p->d, p->r_inner, SPALL_SIDE_INNER);
        }
        break;
    case CFG_FINITE:
        p->n_defects = 1;
        p->defects[0].race = SPALL_SIDE_OUTER;
        spall_defect_geom_init(&p->defects[0].geom, rect, SPALL_DROP_FINITE, 1e-3, 20e-6,
                               0.5 * p->d, p->r_outer, SPALL_SIDE_OUTER);
        break;
    case CFG_ELEMENT:
        p->n_defects = 1;
        p->defects[0].race = SPALL_SIDE_ELEMENT;
        p->defects[0].element = 2;
        spall_defect_geom_init(&p->defects[0].geom, rect, SPALL_DROP_SEED000, 0.5e-3, INFINITY,
                               0.5 * p->d, 0.5 * p->d, SPALL_SIDE_ELEMENT);
        break;
    case CFG_FRICTION:
        p->mu = 0.01;
        p->ecc = 2e-6;
        p->kx = p->ky = 1e6;
        p->cx = p->cy = 50.0;
        break;
    default:
        break;
    }
    p->full_window_test = g_variant == V_FULL_WINDOW;
}

/* rk4 from rest over n_steps of T/1000, sampling every `sample` steps (0: none; 7.3 is
 * off the step grid, 1 is every step end, as `spall simulate` samples by default);
 * records the final state, the first 64 sampled x, the counters. */
typedef struct run_rec {
    double y[4];
    double xs[64];
    int nxs;
    long calls, steps, fused;
} run_rec;

static int on_sample(double t, const double *y, void *user)
{
    (void)t;
    run_rec *r = (run_rec *)user;
    if (r->nxs < 64) r->xs[r->nxs] = y[0];
    r->nxs++;
    return 0;
}

/* From rest to t1 with w on m, samples every dt (0: none) into r, the counters; frees w
 * and m. Returns 0 on success. */
static int run_from_rest(spall_integrator *w, spall_model *m, double t1, double dt, run_rec *r)
{
    memset(r, 0, sizeof *r);
    spall_status st = spall_integrate(w, &m->ode, 0.0, r->y, t1, dt, dt > 0 ? on_sample : NULL, r);
    if (st) printf("integrate failed: %s\n", spall_last_error());
    spall_counters c = spall_integrator_counters(w);
    r->calls = c.rhs_calls;
    r->steps = c.steps;
    r->fused = c.fused_steps;
    spall_integrator_free(w);
    spall_model_destroy(m);
    return st != SPALL_OK;
}

static int integrate(int cfg, double rpm, long n_steps, double sample, run_rec *r)
{
    spall_rotor2dof_params p;
    params(cfg, rpm, &p);
    spall_model m;
    if (spall_rotor2dof_create(&p, &m)) {
        printf("create failed: %s\n", spall_last_error());
        return 1;
    }
    const double T = 1.0 / m.freqs.bpfo, h = T / 1000.0;
    spall_integrator_opts o = opts_variant();
    o.h = h;
    spall_integrator *w = NULL;
    if (spall_integrator_create("rk4", 4, &o, &w)) return 1;
    return run_from_rest(w, &m, (double)n_steps * h, sample * h, r);
}

static int same_bits(const double *a, const double *b, size_t n)
{
    return memcmp(a, b, n * sizeof *a) == 0;
}

static void compare_runs(int cfg, double rpm, long n_steps, double sample, int variant,
                         const char *what)
{
    run_rec a, b;
    set_variant(V_DEFAULT);
    int ea = integrate(cfg, rpm, n_steps, sample, &a);
    set_variant(variant);
    int eb = integrate(cfg, rpm, n_steps, sample, &b);
    set_variant(V_DEFAULT);
    char nm[160], det[200];
    char smp[48] = "";
    if (sample > 0) snprintf(smp, sizeof smp, ", sampled every %g steps", sample);
    snprintf(nm, sizeof nm, "%s, %s, %.0f rpm%s: final state", what, cfg_name[cfg], rpm, smp);
    snprintf(det, sizeof det, "x %.17g vs %.17g, y %.17g vs %.17g", a.y[0], b.y[0], a.y[1], b.y[1]);
    CHECK_TRUE(nm, !ea && !eb && same_bits(a.y, b.y, 4), det);
    if (sample > 0) {
        snprintf(nm, sizeof nm, "%s, %s: %d samples", what, cfg_name[cfg], a.nxs);
        snprintf(det, sizeof det, "sample counts %d vs %d", a.nxs, b.nxs);
        CHECK_TRUE(nm, a.nxs == b.nxs && same_bits(a.xs, b.xs, (size_t)(a.nxs < 64 ? a.nxs : 64)), det);
    }
    snprintf(nm, sizeof nm, "%s, %s: rhs calls", what, cfg_name[cfg]);
    CHECK_INT(nm, b.calls, a.calls);
    if (variant == V_GENERIC) {
        /* the comparison means something only if the fused kernel took the steps: all but
         * the first and the last one */
        snprintf(nm, sizeof nm, "%s, %s: fused steps (of %ld) >= 85 %%; generic run: 0", what,
                 cfg_name[cfg], a.steps);
        snprintf(det, sizeof det, "fused %ld of %ld; generic run %ld", a.fused, a.steps, b.fused);
        CHECK_TRUE(nm, a.fused >= 0.85 * (double)a.steps && b.fused == 0, det);
    }
}

/* spall_sim_run (chunks at Poincare times off the grid, outputs every period) fused vs
 * generic: the Poincare points and the statistics, bit for bit. */
static void compare_sim(int cfg, double rpm, double out_per_step)
{
    spall_sim_result r[2];
    for (int pass = 0; pass < 2; pass++) {
        set_variant(pass ? V_GENERIC : V_DEFAULT);
        spall_rotor2dof_params p;
        params(cfg, rpm, &p);
        spall_model m;
        spall_rotor2dof_create(&p, &m);
        const double T = 1.0 / m.freqs.bpfo;
        spall_sim_opts o = spall_sim_opts_default();
        o.integrator = "rk4";
        o.iopts.fused_off = g_variant == V_GENERIC;
        o.iopts.h = T / 1000.0;
        o.t_end = 60 * T;
        o.t_transient = 20 * T;
        o.dt_out = out_per_step * o.iopts.h;
        o.n_sections = 1;
        o.section_period[0] = m.period_shaft;
        snprintf(o.section_name[0], sizeof o.section_name[0], "shaft");
        if (spall_sim_run(&m, &o, NULL, &r[pass])) printf("sim failed: %s\n", spall_last_error());
        spall_model_destroy(&m);
        set_variant(V_DEFAULT);
    }
    char nm[160], det[160];
    snprintf(nm, sizeof nm, "spall_sim_run, %s: Poincare points (%zu)", cfg_name[cfg], r[0].n_points[0]);
    snprintf(det, sizeof det, "%zu vs %zu points", r[0].n_points[0], r[1].n_points[0]);
    CHECK_TRUE(nm, r[0].n_points[0] == r[1].n_points[0] && r[0].n_points[0] > 0 &&
                       same_bits(r[0].points[0], r[1].points[0], 4 * r[0].n_points[0]), det);
    snprintf(nm, sizeof nm, "spall_sim_run, %s: RMS of x", cfg_name[cfg]);
    snprintf(det, sizeof det, "%.17g vs %.17g", r[0].stats[0].rms, r[1].stats[0].rms);
    CHECK_TRUE(nm, r[0].stats[0].rms == r[1].stats[0].rms, det);
    snprintf(nm, sizeof nm, "spall_sim_run, %s, output every %.3g steps: fused steps >= 80 %%", cfg_name[cfg],
             out_per_step);
    snprintf(det, sizeof det, "fused %ld of %ld steps; generic run %ld", r[0].counters.fused_steps,
             r[0].counters.steps, r[1].counters.fused_steps);
    CHECK_TRUE(nm, r[0].counters.fused_steps >= 0.8 * (double)r[0].counters.steps &&
                       r[1].counters.fused_steps == 0, det);
    spall_sim_result_free(&r[0]);
    spall_sim_result_free(&r[1]);
}

/* dopri5 from rest over n_periods at rpm (rtol, W3's scales), sampled every dt_out
 * periods (0: none) into the first 64 x samples; final state and counters. */
static int integrate_dopri5(int cfg, double rpm, double rtol, double n_periods, double dt_out,
                            run_rec *r)
{
    spall_rotor2dof_params p;
    params(cfg, rpm, &p);
    spall_model m;
    if (spall_rotor2dof_create(&p, &m)) return 1;
    const double T = 1.0 / m.freqs.bpfo;
    spall_integrator_opts o = opts_variant();
    double atol[4] = {rtol * 1e-5, rtol * 1e-5, rtol * 1e-2, rtol * 1e-2};
    o.rtol = rtol;
    o.atol_vec = atol;
    spall_integrator *w = NULL;
    if (spall_integrator_create("dopri5", 4, &o, &w)) return 1;
    return run_from_rest(w, &m, n_periods * T, dt_out * T, r);
}

/* The fused DOPRI5 kernel against the dopri5 stepper (opts.fused_off) and the portable
 * kernel against AVX: final states, samples and counters bit for bit; it took the steps. */
static void test_dopri5_fused(void)
{
    const double rt[3] = {1e-6, 1e-9, 1e-11};
    const double samp[3] = {0.0, 0.37, 0.0};
    const double rpm[3] = {12000.0, 12000.0, 7000.0};
    const int var[2] = {V_GENERIC, V_SCALAR};
    for (int k = 0; k < 3; k++)
        for (int e = 0; e < 2; e++) {
            run_rec a, b;
            set_variant(V_DEFAULT);
            int ea = integrate_dopri5(CFG_HEALTHY, rpm[k], rt[k], 30.0, samp[k], &a);
            set_variant(var[e]);
            int eb = integrate_dopri5(CFG_HEALTHY, rpm[k], rt[k], 30.0, samp[k], &b);
            set_variant(V_DEFAULT);
            char nm[160], det[220];
            snprintf(nm, sizeof nm, "fused dopri5, %.0f rpm, rtol %.0e%s, %s: states, samples, calls",
                     rpm[k], rt[k], samp[k] > 0 ? ", sampled every 0.37 T" : "", v_name[var[e]]);
            snprintf(det, sizeof det, "x %.17g vs %.17g; calls %ld vs %ld; fused %ld of %ld steps, other %ld",
                     a.y[0], b.y[0], a.calls, b.calls, a.fused, a.steps, b.fused);
            int same = !ea && !eb && same_bits(a.y, b.y, 4) && a.calls == b.calls && a.steps == b.steps &&
                       a.nxs == b.nxs && same_bits(a.xs, b.xs, (size_t)(a.nxs < 64 ? a.nxs : 64));
            /* samples every 0.37 T against ~70 steps a period: most steps still fused */
            int took = a.fused >= (samp[k] > 0 ? 0.5 : 0.95) * (double)a.steps && (e == 1 || b.fused == 0);
            CHECK_TRUE(nm, same && took, det);
        }
    /* models the kernel declines: a defect (discontinuities) and friction */
    run_rec d;
    integrate_dopri5(CFG_OUTER, 12000.0, 1e-8, 5.0, 0.0, &d);
    CHECK_INT("fused dopri5 declines a defect model (no fused steps)", 0, d.fused);
    integrate_dopri5(CFG_FRICTION, 12000.0, 1e-8, 5.0, 0.0, &d);
    CHECK_INT("fused dopri5 declines friction, unbalance, support", 0, d.fused);
}

/* The batch (spall_rotor2dof_batch_create): k models from rest over n_steps of 1/1000
 * ball-pass period in the scaled time; final states (4k) and counters. */
static int integrate_batch(const double *rpm, size_t k, long n_steps, double *y, long *steps,
                           long *fused)
{
    spall_rotor2dof_params p[SPALL_ROTOR2DOF_BATCH_MAX];
    for (size_t i = 0; i < k; i++) params(CFG_HEALTHY, rpm[i], &p[i]);
    spall_model m;
    if (spall_rotor2dof_batch_create(p, k, &m)) {
        printf("batch create failed: %s\n", spall_last_error());
        return 1;
    }
    spall_integrator_opts o = opts_variant();
    o.h = 1.0 / 1000.0;
    spall_integrator *w = NULL;
    if (spall_integrator_create("rk4", 4 * k, &o, &w)) return 1;
    memset(y, 0, 4 * k * sizeof *y);
    spall_status st = spall_integrate(w, &m.ode, 0.0, y, (double)n_steps * o.h, 0.0, NULL, NULL);
    if (st) printf("integrate failed: %s\n", spall_last_error());
    spall_counters c = spall_integrator_counters(w);
    *steps = c.steps;
    *fused = c.fused_steps;
    spall_integrator_free(w);
    spall_model_destroy(&m);
    return st != SPALL_OK;
}

static void test_batch(void)
{
    /* 1. the batch's fused kernel against the rk4 stepper on the batch system, and the
     * portable kernel against the AVX one: bit for bit (two and three models) */
    const double rpm[3] = {5000.0, 12000.0, 7300.0};
    for (size_t k = 2; k <= 3; k++) {
        double ya[12], yb[12];
        long sa, fa, sb, fb;
        const int var[2] = {V_GENERIC, V_SCALAR};
        for (int e = 0; e < 2; e++) {
            set_variant(V_DEFAULT);
            int ea = integrate_batch(rpm, k, 20000, ya, &sa, &fa);
            set_variant(var[e]);
            int eb = integrate_batch(rpm, k, 20000, yb, &sb, &fb);
            set_variant(V_DEFAULT);
            char nm[120], det[160];
            snprintf(nm, sizeof nm, "batch of %zu, %s: the same final state bits", k, v_name[var[e]]);
            snprintf(det, sizeof det, "x1 %.17g vs %.17g; fused %ld of %ld steps, other run %ld", ya[0],
                     yb[0], fa, sa, fb);
            CHECK_TRUE(nm, !ea && !eb && same_bits(ya, yb, 4 * k) && fa >= 0.85 * (double)sa &&
                               (e == 1 || fb == 0), det);
        }
    }
    /* 2. each model of a batch against the model alone: the same RK4 (h_i = T_i h), so
     * the same states to rounding (periodic speeds: 5000 and 12000 rpm, period-1) */
    {
        double yb[8];
        long sb, fb;
        int eb = integrate_batch(rpm, 2, 20000, yb, &sb, &fb);
        for (int i = 0; i < 2; i++) {
            run_rec a;
            set_variant(V_DEFAULT);
            int ea = integrate(CFG_HEALTHY, rpm[i], 20000, 0, &a);
            double d = hypot(yb[4 * i] - a.y[0], yb[4 * i + 1] - a.y[1]) / hypot(a.y[0], a.y[1]);
            char nm[120], det[160];
            snprintf(nm, sizeof nm, "batch model %d (%.0f rpm) = the model alone to 1e-10 after 20 periods",
                     i + 1, rpm[i]);
            snprintf(det, sizeof det, "relative position difference %.3g", d);
            CHECK_TRUE(nm, !ea && !eb && d <= 1e-10, det);
        }
    }
    /* 3. what the batch refuses */
    {
        spall_rotor2dof_params p[2];
        params(CFG_HEALTHY, 5000.0, &p[0]);
        params(CFG_OUTER, 5000.0, &p[1]);
        spall_model m;
        CHECK_INT("batch with a defect model: EINVAL", SPALL_EINVAL, spall_rotor2dof_batch_create(p, 2, &m));
        CHECK_CONTAINS("its message names the model", spall_last_error(), "model 2 has defects");
        CHECK_INT("batch of 0 models: ERANGE", SPALL_ERANGE, spall_rotor2dof_batch_create(p, 0, &m));
        CHECK_INT("batch of 5 models: ERANGE", SPALL_ERANGE, spall_rotor2dof_batch_create(p, 5, &m));
    }
}

int main(void)
{
    /* 1. phasor against cos/sin(phase0 + w t): the direct evaluation rounds its argument
     * to about eps |w t|, the phasor its anchor's likewise; allow 8 eps (1 + |w t|) */
    {
        const double w = 1234.5678, ph0 = 0.3;
        spall_phasor a, b;
        spall_phasor_init(&a, w, ph0);
        spall_phasor_init(&b, w, ph0);
        double worst = 0.0;
        int order_same = 1;
        unsigned s = 12345u;
        for (int i = 0; i < 200000; i++) {
            /* times in [0, 100] s, queried in a scrambled order by b and in sequence by a */
            double t = 100.0 * i / 200000.0;
            s = s * 1103515245u + 12345u;
            double tr = 100.0 * (double)(s >> 8) / 16777216.0;
            double ca, sa, cb, sb, c2, s2;
            spall_phasor_eval(&a, t, &ca, &sa);
            double tol = 1.0 + fabs(w * t);
            worst = fmax(worst, fmax(fabs(ca - cos(ph0 + w * t)), fabs(sa - sin(ph0 + w * t))) / tol);
            spall_phasor_eval(&b, tr, &cb, &sb);
            spall_phasor_eval(&a, tr, &c2, &s2);
            order_same &= cb == c2 && sb == s2;
        }
        CHECK_TRUE("phasor: |error| / (1 + |w t|) <= 8 eps over 2e5 times in [0, 100] s",
                   worst <= 8.0 * 2.220446049250313e-16, "");
        printf("  phasor worst scaled error: %.3g eps (bound 8)\n", worst / 2.220446049250313e-16);
        CHECK_TRUE("phasor: the value at a time does not depend on the queries before it", order_same, "");
        /* the two-lane evaluation (fused kernels: t + h/2 and t + h) against two single
         * ones, bit for bit, over steps that cross anchors (pairs on either side of one) */
        spall_phasor p1;
        spall_phasor_init(&p1, w, ph0);
        int pair_same = 1, straddle = 0;
        const double hstep = 0.0007 / w; /* 7e-4 rad a step: an anchor every ~9 steps */
        for (int i = 0; i < 20000; i++) {
            double t0 = 1.0 + i * hstep, th = t0 + 0.5 * hstep, tn = t0 + hstep;
            double c1, s1, c2, s2, d1, e1, d2, e2;
            spall_phasor_eval2(&p1, th, tn, &c1, &s1, &c2, &s2);
            straddle += llrint(th * p1.inv_da) != llrint(tn * p1.inv_da);
            spall_phasor_eval(&p1, th, &d1, &e1);
            spall_phasor_eval(&p1, tn, &d2, &e2);
            pair_same &= c1 == d1 && s1 == e1 && c2 == d2 && s2 == e2;
        }
        char pdet[96];
        snprintf(pdet, sizeof pdet, "%d of 20000 pairs straddle an anchor", straddle);
        CHECK_TRUE("phasor: two-lane evaluation = two single ones, bit for bit", pair_same && straddle > 1000, pdet);
        /* negative rate: the anchors run backwards through the table */
        {
            spall_phasor q;
            spall_phasor_init(&q, -w, ph0);
            double wq = 0.0;
            for (int i = 0; i < 20000; i++) {
                double t = 7.0 * i / 20000.0 - 2.0, cq, sq; /* t < 0 too */
                spall_phasor_eval(&q, t, &cq, &sq);
                wq = fmax(wq, fmax(fabs(cq - cos(ph0 - w * t)), fabs(sq - sin(ph0 - w * t))) /
                                  (1.0 + fabs(w * t)));
            }
            char qd[64];
            snprintf(qd, sizeof qd, "worst %.3g eps", wq / 2.220446049250313e-16);
            CHECK_TRUE("phasor, w < 0 and t < 0: |error| / (1 + |w t|) <= 8 eps", wq <= 8.0 * 2.220446049250313e-16, qd);
        }
        spall_phasor z;
        spall_phasor_init(&z, 0.0, 0.7);
        double cz, sz;
        spall_phasor_eval(&z, 3.0, &cz, &sz);
        CHECK_CLOSE("phasor, w = 0: cos(phase0)", cos(0.7), cz, 1e-15);
        spall_phasor_eval(&z, NAN, &cz, &sz);
        CHECK_TRUE("phasor, t = NaN: NaN out, no crash", isnan(cz), "");
    }
    /* 2. fused RK4 = generic rk4, every configuration; 12000 rpm, 30 periods; one
     * sampled run; one at a low speed */
    for (int cfg = 0; cfg < CFG_N; cfg++)
        compare_runs(cfg, 12000.0, 30000, 0, V_GENERIC, "fused vs generic rk4");
    compare_runs(CFG_OUTER, 12000.0, 20000, 7.3, V_GENERIC, "fused vs generic rk4");
    compare_runs(CFG_INNER2, 3000.0, 20000, 7.3, V_GENERIC, "fused vs generic rk4");
    compare_runs(CFG_OUTER, 12000.0, 20000, 1.0, V_GENERIC, "fused vs generic rk4");
    compare_runs(CFG_FINITE, 12000.0, 20000, 2.0, V_GENERIC, "fused vs generic rk4");
    /* the fused kernel on the portable path (scalar ring kernel, C window fill) against the
     * default (AVX where the CPU has it): the same bits, on a periodic case (healthy
     * 12000 rpm, period-1) and with a defect */
    compare_runs(CFG_HEALTHY, 12000.0, 30000, 0, V_SCALAR, "portable vs default kernel");
    compare_runs(CFG_OUTER, 12000.0, 30000, 7.3, V_SCALAR, "portable vs default kernel");
    compare_sim(CFG_HEALTHY, 12000.0, 1000.0 / 37.0);
    compare_sim(CFG_OUTER, 9000.0, 1000.0 / 37.0);
    compare_sim(CFG_OUTER, 12000.0, 1.0); /* spall simulate's default: a sample every step */
    /* 3. window-decision reuse = full test on every evaluation */
    compare_runs(CFG_OUTER, 12000.0, 30000, 7.3, V_FULL_WINDOW, "window reuse vs full test");
    compare_runs(CFG_INNER2, 7000.0, 30000, 0, V_FULL_WINDOW, "window reuse vs full test");
    /* 4. the batch of models side by side */
    test_batch();
    /* 5. the fused DOPRI5 kernel */
    test_dopri5_fused();
    return check_summary();
}
