/* spall_sim_run's Poincaré points: every steady-state point is streamed to sink->point as
 * it is taken, and the result keeps only a bounded window (the last points_window) of each
 * section, so that memory does not grow with the duration (issue 7).
 *
 * Model: seed 000's healthy 2-DOF rotor at 12000 rpm (SKF 6002, K = 7.055e9 N/m^1.5),
 * two sections: the ball-pass period T and the shaft period Ts = 60/12000 s. Protocol:
 * RK4 with h = T/200 over (N + 1/2) T with a transient of (M + 1/2) T, so that no section
 * time sits on a boundary. Independent counts: the section times k*P in [t_transient,
 * t_end] number floor(t_end/P) - ceil(t_transient/P) + 1 (k >= 1), and the k-th point is
 * taken at exactly k*P. Reference: the same run with points_window = SIZE_MAX (every
 * point kept, the behaviour before the window); the window and the streaming must not
 * change a single bit of the points, the final state or the counters. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/rotor2dof.h"
#include "spall/sim.h"

#define RPM(x) ((x) * 2.0 * M_PI / 60.0)

/* every streamed point of up to two sections, with its time */
typedef struct collect {
    size_t n[2], cap[2];
    double *t[2], *y[2];
    size_t fail_at; /* return an error at this streamed point (0 = never) */
    size_t seen;
    int order_ok;   /* times increase within a section */
} collect;

static spall_status on_point(void *user, size_t sec, double t, const double *y, size_t n_state)
{
    collect *c = (collect *)user;
    c->seen++;
    if (c->fail_at && c->seen == c->fail_at)
        return SPALL_ERROR(SPALL_EIO, "test: point sink refuses point %zu", c->seen);
    if (sec > 1 || n_state != 4) return SPALL_ERROR(SPALL_EINVAL, "test: section %zu, %zu states", sec, n_state);
    if (c->n[sec] == c->cap[sec]) {
        size_t nc = c->cap[sec] ? 2 * c->cap[sec] : 1024;
        double *tt = realloc(c->t[sec], nc * sizeof *tt);
        if (tt) c->t[sec] = tt;
        double *yy = realloc(c->y[sec], nc * 4 * sizeof *yy);
        if (yy) c->y[sec] = yy;
        if (!tt || !yy) return SPALL_ERROR(SPALL_ENOMEM, "test: out of memory");
        c->cap[sec] = nc;
    }
    if (c->n[sec] && !(t > c->t[sec][c->n[sec] - 1])) c->order_ok = 0;
    c->t[sec][c->n[sec]] = t;
    memcpy(c->y[sec] + 4 * c->n[sec], y, 4 * sizeof *y);
    c->n[sec]++;
    return SPALL_OK;
}

static void collect_free(collect *c)
{
    for (int s = 0; s < 2; s++) {
        free(c->t[s]);
        free(c->y[s]);
    }
}

static void model(spall_model *m)
{
    spall_bearing b;
    spall_catalogue_find("6002", &b);
    spall_rotor2dof_params p;
    spall_rotor2dof_params_from_bearing(&b, RPM(12000.0), 0.0, 7.055e9, &p);
    spall_rotor2dof_create(&p, m);
}

static spall_sim_opts protocol(const spall_model *m, const char *integrator, double n_end,
                               double n_transient, size_t window)
{
    spall_sim_opts o = spall_sim_opts_default();
    const double T = m->period_ballpass;
    o.integrator = integrator;
    o.iopts.h = T / 200.0;
    o.iopts.rtol = 1e-9;
    o.iopts.atol = 1e-15;
    o.t_end = (n_end + 0.5) * T;
    o.t_transient = (n_transient + 0.5) * T;
    o.dt_out = T / 4.0;
    o.n_sections = 2;
    o.section_period[0] = T;
    o.section_period[1] = m->period_shaft;
    snprintf(o.section_name[0], sizeof o.section_name[0], "ballpass");
    snprintf(o.section_name[1], sizeof o.section_name[1], "shaft");
    o.points_window = window;
    return o;
}

/* number of k >= 1 with k*P in [t0, t1] (closed form, no rounding near the ends here) */
static size_t count_times(double P, double t0, double t1)
{
    double k0 = ceil(t0 / P), k1 = floor(t1 / P);
    if (k0 < 1) k0 = 1;
    return k1 >= k0 ? (size_t)(k1 - k0 + 1) : 0;
}

/* 1 when the n rows of a equal the n rows of b bit for bit */
static int same_rows(const double *a, const double *b, size_t n)
{
    return n == 0 || (a && b && memcmp(a, b, n * 4 * sizeof *a) == 0);
}

int main(void)
{
    spall_model m;
    model(&m);
    const double T = m.period_ballpass, Ts = m.period_shaft;
    /* 4300 ball-pass periods: more points than the default window (4096) */
    const double NE = 4300, NT = 20;
    char msg[200];

    /* A: reference, every point kept; B: the default window; C: a window of 37 (not a
     * divisor of the count, so the ring is rotated at the end) */
    collect ca, cb;
    memset(&ca, 0, sizeof ca);
    memset(&cb, 0, sizeof cb);
    ca.order_ok = cb.order_ok = 1;
    spall_sim_sink sa = {NULL, &ca, on_point}, sb = {NULL, &cb, on_point};
    spall_sim_opts oa = protocol(&m, "rk4", NE, NT, SIZE_MAX);
    spall_sim_opts ob = protocol(&m, "rk4", NE, NT, 0);
    spall_sim_opts oc = protocol(&m, "rk4", NE, NT, 37);
    spall_sim_result ra, rb, rc;
    CHECK_INT("run A (every point kept)", SPALL_OK, spall_sim_run(&m, &oa, &sa, &ra));
    CHECK_INT("run B (default window)", SPALL_OK, spall_sim_run(&m, &ob, &sb, &rb));
    CHECK_INT("run C (window 37, no point sink)", SPALL_OK, spall_sim_run(&m, &oc, NULL, &rc));

    const double P[2] = {T, Ts};
    for (size_t s = 0; s < 2; s++) {
        const char *nm = s ? "shaft" : "ballpass";
        const size_t want = count_times(P[s], oa.t_transient, oa.t_end);
        snprintf(msg, sizeof msg, "%s: points taken = #{k P in [t_tr, t_end]} (closed form)", nm);
        CHECK_INT(msg, (long)want, (long)ra.n_points_total[s]);
        snprintf(msg, sizeof msg, "%s: points streamed = closed-form count", nm);
        CHECK_INT(msg, (long)want, (long)ca.n[s]);
        snprintf(msg, sizeof msg, "%s: window run takes as many points", nm);
        CHECK_INT(msg, (long)want, (long)rb.n_points_total[s]);
        snprintf(msg, sizeof msg, "%s: window-37 run takes as many points", nm);
        CHECK_INT(msg, (long)want, (long)rc.n_points_total[s]);
        /* times: the i-th streamed point at exactly (k0 + i) P */
        const double k0 = ceil(oa.t_transient / P[s]);
        size_t bad = 0;
        for (size_t i = 0; i < ca.n[s]; i++)
            if (ca.t[s][i] != (k0 + (double)i) * P[s]) bad++;
        snprintf(msg, sizeof msg, "%s: streamed times equal (k0 + i) P exactly (mismatches)", nm);
        CHECK_INT(msg, 0, (long)bad);
        /* the reference keeps every point: they are the streamed points */
        snprintf(msg, sizeof msg, "%s: SIZE_MAX window keeps every point", nm);
        CHECK_INT(msg, (long)want, (long)ra.n_points[s]);
        snprintf(msg, sizeof msg, "%s: kept points of A = streamed points, bit for bit", nm);
        CHECK_TRUE(msg, ra.n_points[s] == ca.n[s] && same_rows(ra.points[s], ca.y[s], ca.n[s]), NULL);
        /* streaming is independent of the window */
        snprintf(msg, sizeof msg, "%s: streamed points of B = streamed points of A, bit for bit", nm);
        CHECK_TRUE(msg, cb.n[s] == ca.n[s] && same_rows(cb.y[s], ca.y[s], ca.n[s]), NULL);
        /* the bounded windows: the last min(count, window) streamed points, in order */
        const size_t wb = want < SPALL_SIM_POINTS_WINDOW ? want : SPALL_SIM_POINTS_WINDOW;
        snprintf(msg, sizeof msg, "%s: default window keeps min(count, %zu)", nm, SPALL_SIM_POINTS_WINDOW);
        CHECK_INT(msg, (long)wb, (long)rb.n_points[s]);
        snprintf(msg, sizeof msg, "%s: default window = the last %zu streamed points, bit for bit", nm, wb);
        CHECK_TRUE(msg, rb.n_points[s] == wb && same_rows(rb.points[s], ca.y[s] + 4 * (want - wb), wb), NULL);
        snprintf(msg, sizeof msg, "%s: window 37 keeps 37", nm);
        CHECK_INT(msg, 37, (long)rc.n_points[s]);
        snprintf(msg, sizeof msg, "%s: window 37 = the last 37 streamed points, bit for bit", nm);
        CHECK_TRUE(msg, rc.n_points[s] == 37 && want >= 37 && same_rows(rc.points[s], ca.y[s] + 4 * (want - 37), 37),
                   NULL);
    }
    CHECK_TRUE("ballpass count exceeds the default window", ra.n_points_total[0] > SPALL_SIM_POINTS_WINDOW, NULL);
    CHECK_TRUE("streamed times increase within each section", ca.order_ok && cb.order_ok, NULL);
    CHECK_INT("RK4 steps: window run = reference", ra.counters.steps, rb.counters.steps);
    CHECK_INT("steady samples: window run = reference", (long)ra.n_samples, (long)rb.n_samples);
    CHECK_TRUE("final state: windows 4096 and 37 = reference, bit for bit",
               memcmp(ra.y_final, rb.y_final, 4 * sizeof(double)) == 0 &&
                   memcmp(ra.y_final, rc.y_final, 4 * sizeof(double)) == 0,
               NULL);
    spall_sim_result_free(&ra);
    spall_sim_result_free(&rb);
    spall_sim_result_free(&rc);
    collect_free(&ca);
    collect_free(&cb);

    /* D: adaptive (dopri5 stops on the section times), 300 periods, window 50 */
    {
        collect cd;
        memset(&cd, 0, sizeof cd);
        cd.order_ok = 1;
        spall_sim_sink sd = {NULL, &cd, on_point};
        spall_sim_opts od = protocol(&m, "dopri5", 300, 10, 50);
        spall_sim_result rd;
        CHECK_INT("run D (dopri5, window 50)", SPALL_OK, spall_sim_run(&m, &od, &sd, &rd));
        const size_t want = count_times(T, od.t_transient, od.t_end);
        CHECK_INT("dopri5 ballpass: points taken = closed-form count", (long)want, (long)rd.n_points_total[0]);
        CHECK_INT("dopri5 ballpass: points streamed = closed-form count", (long)want, (long)cd.n[0]);
        CHECK_INT("dopri5 ballpass: window keeps 50", 50, (long)rd.n_points[0]);
        CHECK_TRUE("dopri5 ballpass: window = the last 50 streamed, bit for bit",
                   want >= 50 && same_rows(rd.points[0], cd.y[0] + 4 * (want - 50), 50), NULL);
        spall_sim_result_free(&rd);
        collect_free(&cd);
    }
    /* E: an error of the point sink stops the run with its status */
    {
        collect ce;
        memset(&ce, 0, sizeof ce);
        ce.fail_at = 10;
        spall_sim_sink se = {NULL, &ce, on_point};
        spall_sim_opts oe = protocol(&m, "rk4", 200, 10, 0);
        spall_sim_result re;
        spall_status st = spall_sim_run(&m, &oe, &se, &re);
        CHECK_INT("point sink error: the run returns its status (SPALL_EIO)", SPALL_EIO, st);
        CHECK_TRUE("point sink error: the run stopped before t_end", re.t_final < oe.t_end, NULL);
        spall_sim_result_free(&re);
        collect_free(&ce);
    }
    spall_model_destroy(&m);
    return check_summary();
}
