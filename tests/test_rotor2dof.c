/* The 2-DOF rotor of seed 000: static deflection against the quasi-static solver, the
 * healthy 12000 rpm case is period-1, and the adaptive integrator converges at its design
 * order through defect edges and agrees with an independent high-accuracy reference. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/integrator.h"
#include "spall/nonlinear.h"
#include "spall/quasistatic.h"
#include "spall/rotor2dof.h"
#include "spall/sim.h"

#define RPM(x) ((x) * 2.0 * M_PI / 60.0)

/* seed 000 Table 1 on the catalogue 6002, K as printed in the seed */
static void params(double rpm, double defect_width, spall_rotor2dof_params *p)
{
    spall_bearing b;
    spall_catalogue_find("6002", &b);
    spall_rotor2dof_params_from_bearing(&b, RPM(rpm), 0.0, 7.055e9, p);
    if (defect_width > 0) {
        p->n_defects = 1;
        p->defects[0].race = SPALL_SIDE_OUTER;
        p->defects[0].centre = 0.0;
        spall_defect_geom_init(&p->defects[0].geom, spall_defect_profile_find("rectangular"),
                               SPALL_DROP_SEED000, defect_width, INFINITY, 0.5 * p->d, p->r_outer,
                               SPALL_SIDE_OUTER);
    }
}

/* Integrate from rest to t_end; returns rhs calls. */
static long run(const spall_rotor2dof_params *p, const char *method, double h, double rtol,
                int land, double t_end, double *y)
{
    spall_model m;
    spall_rotor2dof_create(p, &m);
    spall_integrator_opts o = spall_integrator_opts_default();
    o.h = h;
    if (rtol > 0) {
        o.rtol = rtol;
        o.atol = rtol * 1e-5; /* displacements ~1e-5 m */
    }
    o.stop_at_discontinuities = land;
    spall_integrator *w = NULL;
    if (spall_integrator_create(method, 4, &o, &w)) {
        printf("integrator create failed: %s\n", spall_last_error());
        return -1;
    }
    memset(y, 0, 4 * sizeof *y);
    spall_status st = spall_integrate(w, &m.ode, 0.0, y, t_end, 0.0, NULL, NULL);
    if (st) printf("integrate failed: %s\n", spall_last_error());
    long calls = spall_integrator_counters(w).rhs_calls;
    spall_integrator_free(w);
    spall_model_destroy(&m);
    return calls;
}

static double rel_err(const double *a, const double *ref)
{
    /* displacement and velocity errors, each relative to its own scale */
    double ex = fmax(fabs(a[0] - ref[0]), fabs(a[1] - ref[1])) / fmax(fabs(ref[0]), fabs(ref[1]));
    double ev = fmax(fabs(a[2] - ref[2]), fabs(a[3] - ref[3])) / fmax(fabs(ref[2]), fabs(ref[3]));
    return fmax(ex, ev);
}

/* dopri5 as bench W3 runs it (atol: 10 um and 10 mm/s times rtol) from rest to t_end. */
/* The controller switches of the next runs (case keys solver.kink_landing and
 * solver.kink_memory = false). */
static int g_kink_landing_off, g_kink_memory_off;

static long run_w3_rej(spall_model *m, double rtol, double t_end, double *y, long *kinks, long *rej)
{
    spall_integrator_opts o = spall_integrator_opts_default();
    o.kink_landing_off = g_kink_landing_off;
    o.kink_memory_off = g_kink_memory_off;
    double atol[4] = {rtol * 1e-5, rtol * 1e-5, rtol * 1e-2, rtol * 1e-2};
    o.rtol = rtol;
    o.atol_vec = atol;
    spall_integrator *w = NULL;
    if (spall_integrator_create("dopri5", 4, &o, &w)) return -1;
    memset(y, 0, 4 * sizeof *y);
    spall_status st = spall_integrate(w, &m->ode, 0.0, y, t_end, 0.0, NULL, NULL);
    if (st) printf("integrate failed: %s\n", spall_last_error());
    long calls = spall_integrator_counters(w).rhs_calls;
    *kinks = spall_integrator_counters(w).kinks;
    if (rej) *rej = spall_integrator_counters(w).rejected;
    spall_integrator_free(w);
    return calls;
}

static long run_w3(spall_model *m, double rtol, double t_end, double *y, long *kinks)
{
    return run_w3_rej(m, rtol, t_end, y, kinks, NULL);
}

/* delta_j of the 6002 model at (t, y), written out independently (cos/sin per element):
 * the first element whose sign differs between two states, or -1. */
static int onset_between(const spall_rotor2dof_params *p, double ta, const double *ya, double tb,
                         const double *yb)
{
    for (int j = 0; j < p->z; j++) {
        double pa = p->phase0 + 2.0 * M_PI * j / p->z + p->omega_c * ta;
        double pb = p->phase0 + 2.0 * M_PI * j / p->z + p->omega_c * tb;
        double da = ya[0] * cos(pa) + ya[1] * sin(pa) - p->clearance;
        double db = yb[0] * cos(pb) + yb[1] * sin(pb) - p->clearance;
        if ((da > 0.0) != (db > 0.0)) return j;
    }
    return -1;
}

/* ode.next_kink (contact onsets and losses) against the onsets found by fine RK4 steps
 * and an independent deflection; and what landing on them does to dopri5: its error
 * follows the tolerance. */
static void test_kinks(void)
{
    spall_rotor2dof_params p;
    params(12000.0, 0.0, &p);
    spall_model m;
    spall_rotor2dof_create(&p, &m);
    const double T = 1.0 / m.freqs.bpfo;
    if (!CHECK_TRUE("rotor2dof offers next_kink (n = 3/2)", m.ode.next_kink != NULL, "")) {
        printf("  the next_kink checks cannot run: the model has no next_kink (the check above failed)\n");
        spall_model_destroy(&m);
        return;
    }
    /* 1. predictions along the steady orbit (after 50 T), horizon T/20: every one that
     * falls inside the horizon against the crossing of fine RK4 steps (T/20000, linear
     * interpolation: error ~1e-9 T) */
    spall_integrator_opts o = spall_integrator_opts_default();
    o.h = T / 20000.0;
    spall_integrator *w = NULL;
    spall_integrator_create("rk4", 4, &o, &w);
    double y[4] = {0}, t = 0.0;
    spall_integrate(w, &m.ode, 0.0, y, 50.0 * T, 0.0, NULL, NULL);
    t = 50.0 * T;
    int npred = 0, nmissing = 0, nstart = 0, badkind = 0;
    double worst = 0.0;
    for (int step = 0; step < 4000; step++) {
        double f[4];
        m.ode.rhs(t, y, f, m.ode.ctx);
        const double H = T / 20.0;
        int kind = -1;
        double tk = m.ode.next_kink(t, y, f, H, &kind, m.ode.ctx);
        double ynext[4];
        memcpy(ynext, y, sizeof ynext);
        double tc = t;
        if (isfinite(tk)) {
            /* march with fine steps to the first sign change, interpolate linearly */
            double yc[4], yp[4], ta = NAN;
            memcpy(yc, y, sizeof yc);
            for (int k = 0; k < 20000 / 20 + 10; k++) {
                memcpy(yp, yc, sizeof yp);
                double tp = tc;
                spall_integrator_reset(w);
                spall_integrate(w, &m.ode, tc, yc, tc + o.h, 0.0, NULL, NULL);
                tc += o.h;
                const int j = onset_between(&p, tp, yp, tc, yc);
                if (j >= 0) {
                    ta = tp + 0.5 * o.h; /* within h/2 = T/40000 */
                    /* kind 0: the deflection was negative before (a contact starts) */
                    const double ph = p.phase0 + 2.0 * M_PI * j / p.z + p.omega_c * tp;
                    const int starts = yp[0] * cos(ph) + yp[1] * sin(ph) - p.clearance <= 0.0;
                    nstart += starts;
                    badkind += kind != (starts ? 0 : 1);
                    break;
                }
            }
            npred++;
            if (isnan(ta)) {
                nmissing++;
            } else {
                worst = fmax(worst, fabs(tk - ta) / (tk - t));
            }
        }
        /* on along the orbit by T/1000 */
        spall_integrator_reset(w);
        spall_integrate(w, &m.ode, t, ynext, t + T / 1000.0, 0.0, NULL, NULL);
        memcpy(y, ynext, sizeof y);
        t += T / 1000.0;
    }
    char det[160];
    snprintf(det, sizeof det, "%d predictions inside T/20, %d without a crossing; worst |t_k - t_a| / "
             "(t_k - t) = %.3g", npred, nmissing, worst);
    printf("  next_kink: %s\n", det);
    /* the second-order prediction's error grows as the lead time cubed: at T/20 a few % */
    CHECK_TRUE("next_kink: predicted onsets within 5 % of their lead time, up to T/20 (and found)",
               npred > 100 && nmissing == 0 && worst < 0.05, det);
    snprintf(det, sizeof det, "%d of %d crossings are contact starts; %d with the wrong kind", nstart,
             npred, badkind);
    CHECK_TRUE("next_kink: the kind of each kink (0: a contact starts, 1: it ends) as the crossing says",
               badkind == 0 && nstart > npred / 4 && nstart < 3 * npred / 4, det);
    spall_integrator_free(w);
    /* 2. dopri5 with and without landing on the onsets: the Poincare point at 100 T from
     * rest (bench W3: scales 10 um and 10 mm/s), against RK4 at T/16000 */
    double ref[4];
    run(&p, "rk4", T / 16000.0, 0, 0, 100.0 * T, ref);
    const double rt[4] = {1e-6, 1e-8, 1e-9, 1e-10};
    double ek[4], en[4];
    long kinks_on = 0, kinks_off = 0;
    for (int k = 0; k < 4; k++) {
        double yk[4], yn[4];
        long nk, nn;
        long ck = run_w3(&m, rt[k], 100.0 * T, yk, &nk);
        g_kink_landing_off = 1; /* solver.kink_landing = false */
        long cn = run_w3(&m, rt[k], 100.0 * T, yn, &nn);
        g_kink_landing_off = 0;
        kinks_on += nk;
        kinks_off += nn;
        ek[k] = hypot(yk[0] - ref[0], yk[1] - ref[1]) / hypot(ref[0], ref[1]);
        en[k] = hypot(yn[0] - ref[0], yn[1] - ref[1]) / hypot(ref[0], ref[1]);
        printf("  dopri5 rtol %.0e: landing on onsets %ld calls, error %.3g (%.1f rtol); without %ld calls, "
               "error %.3g (%.1f rtol)\n", rt[k], ck, ek[k], ek[k] / rt[k], cn, en[k], en[k] / rt[k]);
    }
    /* below 0.1 rtol would mean the tolerance is not what sets the steps */
    int prop = 1;
    for (int k = 0; k < 4; k++) prop &= ek[k] >= 0.1 * rt[k] && ek[k] <= 30.0 * rt[k];
    snprintf(det, sizeof det, "errors %.3g, %.3g, %.3g, %.3g at rtol 1e-6, 1e-8, 1e-9, 1e-10", ek[0],
             ek[1], ek[2], ek[3]);
    CHECK_TRUE("dopri5 landing on contact onsets: error within [0.1, 30] rtol at every tolerance", prop,
               det);
    /* 3. the step memory per kind of kink (spall_kink_memory): the first step after an
     * onset no longer comes out of free flight ten times too long, so most rejections
     * go, and the error stays within the same band */
    {
        long rej_on = 0, rej_off = 0, nk;
        int band = 1;
        for (int k = 1; k < 3; k++) {
            double ym[4], yo[4];
            long r1, r0;
            run_w3_rej(&m, rt[k], 100.0 * T, ym, &nk, &r1);
            g_kink_memory_off = 1; /* solver.kink_memory = false */
            run_w3_rej(&m, rt[k], 100.0 * T, yo, &nk, &r0);
            g_kink_memory_off = 0;
            const double e1 = hypot(ym[0] - ref[0], ym[1] - ref[1]) / hypot(ref[0], ref[1]);
            const double e0 = hypot(yo[0] - ref[0], yo[1] - ref[1]) / hypot(ref[0], ref[1]);
            printf("  dopri5 rtol %.0e: with the kink memory %ld rejections, error %.3g; without %ld, %.3g\n",
                   rt[k], r1, e1, r0, e0);
            rej_on += r1;
            rej_off += r0;
            band &= e1 >= 0.1 * rt[k] && e1 <= 30.0 * rt[k];
        }
        snprintf(det, sizeof det, "rejections at rtol 1e-8 and 1e-9: %ld with the memory, %ld without",
                 rej_on, rej_off);
        CHECK_TRUE("kink memory: under 60 % of the rejections, error within [0.1, 30] rtol",
                   rej_on < 0.6 * rej_off && band, det);
    }
    /* an onset and a loss each ball-pass period on the steady orbit (one element enters
     * the load zone and one leaves it): about 200 a run */
    snprintf(det, sizeof det, "%ld steps ended on onsets over 4 runs of 100 T; with kink_landing off: %ld",
             kinks_on, kinks_off);
    CHECK_TRUE("the landing steps are counted (about 2 a period), none with kink_landing off",
               kinks_on >= 4 * 180 && kinks_on <= 4 * 260 && kinks_off == 0, det);
    spall_model_destroy(&m);
}

int main(void)
{
    /* 1. Static deflection with the shaft at rest, 6 N along +x: the dynamic model settles
     *    on the quasi-static equilibrium (Jones/Harris solver with the same K and u). */
    {
        spall_rotor2dof_params p;
        params(0.0, 0.0, &p);
        double y[4];
        run(&p, "dopri5", 0.0, 1e-12, 0, 0.4, y); /* damping decays as exp(-C t / 2M) */
        spall_bearing b;
        spall_catalogue_find("6002", &b);
        spall_quasistatic_input in;
        spall_quasistatic_init(&in, &b);
        in.fr = 6.0;
        in.k = 7.055e9;
        in.n = 1.5;
        in.clearance = 20e-6;
        spall_quasistatic_result q;
        CHECK_INT("quasi-static solve", SPALL_OK, spall_quasistatic_solve(&b, &in, &q));
        CHECK_CLOSE("static x, dynamic model at rest vs quasi-static solver (m)", q.x, y[0], 1e-6);
        CHECK_CLOSE_ABS("static y (m)", 0.0, y[1], 1e-12);
        /* closed form for one loaded ball at 0 deg: x = u + (F/K)^(2/3) */
        CHECK_CLOSE("static x vs closed form u + (F/K)^(2/3) (m)", 20e-6 + pow(6.0 / 7.055e9, 2.0 / 3.0), y[0], 1e-6);
    }
    /* 2. Healthy, 12000 rpm, seed 000 protocol (RK4, h = T_vc/1000, 500 periods, keep
     *    from 450): period-1 (seed 000 section 5.1 / Fig. 7: periodic at 12000 rpm). */
    {
        spall_rotor2dof_params p;
        params(12000.0, 0.0, &p);
        spall_model m;
        spall_rotor2dof_create(&p, &m);
        spall_sim_opts o = spall_sim_opts_default();
        double T = m.period_ballpass;
        o.iopts.h = T / 1000;
        o.t_end = 500 * T;
        o.t_transient = 450 * T;
        o.dt_out = T / 10;
        o.n_sections = 1;
        o.section_period[0] = T;
        snprintf(o.section_name[0], sizeof o.section_name[0], "ballpass");
        spall_sim_result r;
        CHECK_INT("simulate healthy 12000 rpm", SPALL_OK, spall_sim_run(&m, &o, NULL, &r));
        spall_motion_opts mo = spall_motion_opts_default();
        mo.sample_period = T;
        spall_motion_info mi;
        spall_motion_classify(r.points[0], r.n_points[0], 4, &mo, &mi);
        CHECK_TRUE("healthy 12000 rpm is periodic", mi.type == SPALL_MOTION_PERIODIC, mi.reason);
        CHECK_INT("healthy 12000 rpm period", 1, (long)mi.period);
        CHECK_CLOSE("BPFO of the model at 12000 rpm (Hz), seed 000 Table 2 (717.71, D = 4.76)", 717.71,
                    m.freqs.bpfo, 2e-4);
        spall_sim_result_free(&r);
        spall_model_destroy(&m);
    }
    /* 3. Through defect edges (1 mm outer-race defect, 8000 rpm: a period-1 case), from rest
     *    over 40 ball-pass periods. Reference: classic RK4 that lands exactly on every defect
     *    edge (opts.stop_at_discontinuities), at h = T/4000 and T/8000, Richardson-extrapolated
     *    (16 y_{h/2} - y_h)/15 — a different method from dopri5 with its own error estimate. */
    {
        spall_rotor2dof_params p;
        params(8000.0, 1e-3, &p);
        spall_model m;
        spall_rotor2dof_create(&p, &m);
        double T = m.period_ballpass, t_end = 40 * T;
        spall_model_destroy(&m);
        double y1[4], y2[4], ref[4];
        run(&p, "rk4", T / 4000, 0, 1, t_end, y1);
        run(&p, "rk4", T / 8000, 0, 1, t_end, y2);
        for (int i = 0; i < 4; i++) ref[i] = (16 * y2[i] - y1[i]) / 15;
        double ref_err = rel_err(y2, ref) / 15.0 * 16.0 / 15.0;
        printf("reference: edge-landing RK4 T/4000 vs T/8000 differ by %.3g (relative); "
               "extrapolated reference error estimate %.3g\n", rel_err(y1, y2), ref_err);
        CHECK_TRUE("reference accurate to better than 1e-10", ref_err < 1e-10, NULL);
        CHECK_VALUE("edges.ref_err", ref_err, "");
        double tol[6] = {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11}, err[6], calls[6];
        for (int k = 0; k < 6; k++) {
            double y[4];
            calls[k] = (double)run(&p, "dopri5", 0.0, tol[k], 0, t_end, y);
            err[k] = rel_err(y, ref);
            printf("dopri5 rtol %.0e: %8.0f rhs calls, error %.3e\n", tol[k], calls[k], err[k]);
        }
        /* least-squares slope of log(err) against log(calls) */
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int k = 0; k < 5; k++) {
            double lx = log(calls[k]), ly = log(err[k]);
            sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
        }
        double slope = (5 * sxy - sx * sy) / (5 * sxx - sx * sx);
        printf("dopri5 through defect edges: error ~ calls^%.3f (design order 5)\n", slope);
        CHECK_VALUE("edges.dopri5_slope", slope, "");
        CHECK_VALUE("edges.dopri5_err_1e-11", err[5], "");
        CHECK_TRUE("dopri5 converges at its design order through defect edges (slope in [-6, -4])",
                   slope <= -4.0 && slope >= -6.0, NULL);
        CHECK_TRUE("dopri5 at rtol 1e-11 agrees with the reference to 1e-8", err[5] < 1e-8, NULL);
        /* the seeds' way: fixed-step RK4 blindly across the edges loses its order */
        double hs[4] = {T / 500, T / 1000, T / 2000, T / 4000}, eb[4];
        for (int k = 0; k < 4; k++) {
            double y[4];
            run(&p, "rk4", hs[k], 0, 0, t_end, y);
            eb[k] = rel_err(y, ref);
            printf("rk4 blind h = T/%.0f: error %.3e\n", T / hs[k], eb[k]);
        }
        double order_blind = log(eb[0] / eb[3]) / log(8.0);
        printf("rk4 blind across defect edges: observed order %.3f (4 for smooth problems)\n", order_blind);
        CHECK_VALUE("edges.rk4_blind_order", order_blind, "");
        CHECK_VALUE("edges.rk4_blind_err_500", eb[0], "");
        CHECK_VALUE("edges.rk4_blind_err_4000", eb[3], "");
        CHECK_TRUE("blind RK4 loses its order at defect edges (observed < 2.5)", order_blind < 2.5, NULL);
    }
    test_kinks();
    return check_summary();
}
