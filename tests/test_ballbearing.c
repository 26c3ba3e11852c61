/* The seed-003 dynamic ball-bearing model (include/spall/ballbearing.h) against:
 *  - the quasi-static load distribution (src/bearing/quasistatic.c, an independent Newton
 *    solver on the Jones potential) at low speed, after a perturbed start has settled: 1 %;
 *  - the closed-form radial balance of a ball at alpha = 0: Q_o - Q_i = m r theta'^2
 *    (centrifugal force; seed 003 Fig. 16: outer contact force above the inner);
 *  - pure-rolling cage speed FTF (Harris & Kotzalas 2006 ch. 8) under combined load: within 5 %;
 *  - a defect passage: loss of contact at entry and an impact above the undisturbed load
 *    at the trailing edge, separated by the passage time width / relative speed;
 *  - the case-file binding and error paths. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/ballbearing.h"
#include "spall/case.h"
#include "spall/integrator.h"
#include "spall/quasistatic.h"
#include "spall/setup.h"
#include "spall/sim.h"

#define PI 3.14159265358979323846

static spall_integrator *make_integrator(size_t n, double rtol)
{
    spall_integrator_opts o = spall_integrator_opts_default();
    o.rtol = rtol;
    o.atol = rtol * 1e-3;
    o.max_events = 256;
    spall_integrator *w = NULL;
    CHECK_INT("integrator create", SPALL_OK, spall_integrator_create("dopri5", n, &o, &w));
    return w;
}

/* Low speed (60 rpm: centrifugal force 1e-4 of the loads), F_r = 1000 N, F_a = 3000 N, tilts
 * held (the quasi-static solver's assumption). Start with the inner ring pushed 2 um off its
 * equilibrium in x and z, let the contact damping settle it for 40 ms, then compare every
 * ball's inner and outer load with the quasi-static element load at the same azimuth. */
static void test_low_speed_quasistatic(void)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.omega_s = 60.0 * 2.0 * PI / 60.0;
    p.fr = 1000.0;
    p.fa = 3000.0;
    p.tilt_fixed = 1;
    p.contact_damping = 400.0; /* faster settling; no effect on the steady state */
    spall_model m;
    CHECK_INT("create (low speed)", SPALL_OK, spall_ballbearing_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    y[0] += 2e-6;
    y[2] -= 2e-6;
    spall_integrator *w = make_integrator(m.n_state, 1e-8);
    const double T = 0.04;
    CHECK_INT("integrate 40 ms", SPALL_OK, spall_integrate(w, &m.ode, 0.0, y, T, 0.0, NULL, NULL));
    /* quasi-static at the balls' azimuths (all balls orbit at the same speed to 1e-4 here,
     * so element j of the solver sits at ball j's angle) */
    spall_quasistatic_input in;
    spall_quasistatic_init(&in, &p.bearing);
    in.fr = p.fr;
    in.fa = p.fa;
    in.phi1 = y[spall_ballbearing_ball_index(&m, 0)];
    spall_quasistatic_result qs;
    CHECK_INT("quasi-static solve", SPALL_OK, spall_quasistatic_solve(&p.bearing, &in, &qs));
    double worst = 0.0, worst_angle = 0.0;
    int worst_j = 0;
    for (int j = 0; j < p.bearing.z; j++) {
        spall_bb_ball_state b;
        spall_ballbearing_ball_state(&m, T, y, j, &b);
        double e = fmax(fabs(b.qi - qs.el[j].q), fabs(b.qo - qs.el[j].q)) / qs.q_max;
        if (e > worst) {
            worst = e;
            worst_j = j;
        }
        worst_angle = fmax(worst_angle, fabs(b.alpha_i - qs.el[j].alpha));
    }
    spall_bb_ball_state b0;
    spall_ballbearing_ball_state(&m, T, y, worst_j, &b0);
    printf("  worst ball %d: dynamic Q_i %.4f N, Q_o %.4f N, quasi-static %.4f N\n", worst_j + 1,
           b0.qi, b0.qo, qs.el[worst_j].q);
    CHECK_VALUE("low.worst_q_rel", worst, "");
    CHECK_VALUE("low.worst_angle", worst_angle, "rad");
    CHECK_VALUE("low.x_rel", fabs((y[0] - y[10]) / qs.x - 1.0), "");
    CHECK_VALUE("low.z_rel", fabs(y[2] / qs.z - 1.0), "");
    CHECK_CLOSE_ABS("low speed: worst |Q_dyn - Q_qs| / Q_max (quasi-static, 1 %)", 0.0, worst,
                    0.01);
    CHECK_CLOSE_ABS("low speed: worst contact-angle difference (rad, 1 % of alpha)", 0.0,
                    worst_angle, 0.01 * qs.el[0].alpha);
    CHECK_CLOSE("low speed: inner ring x (relative to pedestal) vs quasi-static", qs.x,
                y[0] - y[10], 0.01);
    CHECK_CLOSE("low speed: inner ring z vs quasi-static", qs.z, y[2], 0.01);
    spall_integrator_free(w);
    free(y);
    spall_model_destroy(&m);
}

/* 10000 rpm, pure radial 1000 N, alpha = 0 (seed 003 section 3.4: the H7018C-sized bearing
 * with alpha = 0): every loaded ball has Q_o - Q_i = m r theta'^2 - m r'' (radial balance, the
 * normals radial to first order); after 5 ms the ball accelerations are small. */
static void test_high_speed_centrifugal(void)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.bearing.alpha = 0.0;
    p.bearing.kind = SPALL_BEARING_DEEP_GROOVE_BALL;
    p.omega_s = 10000.0 * 2.0 * PI / 60.0;
    p.fr = 1000.0;
    spall_model m;
    CHECK_INT("create (high speed, alpha 0)", SPALL_OK, spall_ballbearing_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    spall_integrator *w = make_integrator(m.n_state, 1e-7);
    const double T = 0.005;
    CHECK_INT("integrate 5 ms", SPALL_OK, spall_integrate(w, &m.ode, 0.0, y, T, 0.0, NULL, NULL));
    double mb = spall_bearing_element_mass(&p.bearing);
    int n_outer_above = 0, n_loaded = 0;
    double worst = 0.0, fc_max = 0.0;
    for (int j = 0; j < p.bearing.z; j++) {
        spall_bb_ball_state b;
        spall_ballbearing_ball_state(&m, T, y, j, &b);
        size_t bi = spall_ballbearing_ball_index(&m, j);
        double r = y[bi + 2], wo = y[bi + 1];
        double fc = mb * r * wo * wo;
        if (b.qo > b.qi) n_outer_above++;
        if (b.qi > 100.0) {
            n_loaded++;
            /* Q_o cos a_o - Q_i cos a_i = m r w^2 to the ball's radial acceleration */
            double got = b.qo * cos(b.alpha_o) - b.qi * cos(b.alpha_i);
            worst = fmax(worst, fabs(got - fc) / fc);
            fc_max = fmax(fc_max, fc);
        }
    }
    CHECK_VALUE("high.worst_rel", worst, "");
    CHECK_VALUE("high.fc", fc_max, "N");
    CHECK_INT("high speed: outer contact force above inner for every ball (seed 003 Fig. 16)",
              p.bearing.z, n_outer_above);
    CHECK_TRUE("high speed: some balls loaded at the inner race", n_loaded >= 5, "n_loaded < 5");
    /* the residual is the ball's radial acceleration m r'' (contact vibration): 5 % */
    CHECK_CLOSE_ABS("high speed: worst |(Q_o - Q_i) - m r w^2| / m r w^2", 0.0, worst, 0.05);
    spall_integrator_free(w);
    free(y);
    spall_model_destroy(&m);
}

/* H7018C test load (seed 003 section 4: 6000 rpm, 11 kN radial, 2 kN axial), with the cage:
 * the orbital speed of every ball stays within 5 % of the pure-rolling FTF and varies
 * through the load zone (seed 003 Fig. 22). */
/* Pure axial load 3000 N on the H7018C: as the speed rises, centrifugal force pushes the balls
 * outward, so the outer contact angle falls below the inner one (Harris & Kotzalas 2006,
 * ch. 3; Jones 1960), and at rest they are equal (the rigid-ball line of centres). */
static void test_contact_angles_with_speed(void)
{
    double da[2];
    const double rpm[2] = {60.0, 15000.0};
    for (int k = 0; k < 2; k++) {
        spall_ballbearing_params p;
        spall_ballbearing_params_default(&p);
        p.omega_s = rpm[k] * 2.0 * PI / 60.0;
        p.fa = 3000.0;
        spall_model m;
        CHECK_INT("create (pure axial)", SPALL_OK, spall_ballbearing_create(&p, &m));
        double *y = calloc(m.n_state, sizeof *y);
        m.type->initial_state(&m, y);
        spall_bb_ball_state b;
        spall_ballbearing_ball_state(&m, 0.0, y, 0, &b);
        da[k] = b.alpha_i - b.alpha_o;
        printf("  %g rpm: alpha_i %.4f deg, alpha_o %.4f deg\n", rpm[k], b.alpha_i * 180 / PI,
               b.alpha_o * 180 / PI);
        CHECK_VALUE(k ? "axial.alpha_i_15000" : "axial.alpha_i_60", b.alpha_i * 180 / PI, "deg");
        CHECK_VALUE(k ? "axial.alpha_o_15000" : "axial.alpha_o_60", b.alpha_o * 180 / PI, "deg");
        free(y);
        spall_model_destroy(&m);
    }
    CHECK_CLOSE_ABS("60 rpm: alpha_i = alpha_o (rad)", 0.0, da[0], 1e-4);
    CHECK_TRUE("15000 rpm: alpha_i - alpha_o > 2 deg", da[1] > 2.0 * PI / 180.0,
               "angles not split");
}

static void test_orbit_speed(void)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.fr = 11000.0;
    p.fa = 2000.0;
    p.cage = 1;
    spall_model m;
    CHECK_INT("create (H7018C test load, cage)", SPALL_OK, spall_ballbearing_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    spall_integrator *w = make_integrator(m.n_state, 1e-6);
    const double T = 0.01;
    CHECK_INT("integrate one revolution", SPALL_OK,
              spall_integrate(w, &m.ode, 0.0, y, T, 0.0, NULL, NULL));
    double ftf = 2.0 * PI * m.freqs.ftf, lo = INFINITY, hi = -INFINITY;
    for (int j = 0; j < p.bearing.z; j++) {
        double wo = y[spall_ballbearing_ball_index(&m, j) + 1];
        lo = fmin(lo, wo);
        hi = fmax(hi, wo);
    }
    printf("  orbital speeds %.3f .. %.3f rad/s, FTF %.3f rad/s\n", lo, hi, ftf);
    CHECK_VALUE("orbit.lo", lo, "rad/s");
    CHECK_VALUE("orbit.hi", hi, "rad/s");
    CHECK_VALUE("orbit.ftf", ftf, "rad/s");
    CHECK_CLOSE("slowest ball vs pure-rolling FTF (5 %)", ftf, lo, 0.05);
    CHECK_CLOSE("fastest ball vs pure-rolling FTF (5 %)", ftf, hi, 0.05);
    CHECK_TRUE("orbital speed varies through the load zone (> 0.2 %)", (hi - lo) / ftf > 0.002,
               "spread <= 0.2 %");
    spall_integrator_free(w);
    free(y);
    spall_model_destroy(&m);
}

typedef struct trace {
    spall_model *m;
    double t[4096], q[4096], ax[4096];
    size_t n;
} trace;

static int sample_q(double t, const double *y, void *u)
{
    trace *tr = (trace *)u;
    spall_bb_ball_state b;
    spall_ballbearing_ball_state(tr->m, t, y, 0, &b);
    if (tr->n < 4096) {
        tr->t[tr->n] = t;
        tr->q[tr->n] = b.qo;
        double out[64];
        tr->m->type->outputs(tr->m, t, y, out);
        tr->ax[tr->n] = out[0]; /* pedestal acceleration along x */
        tr->n++;
    }
    return 0;
}

/* Outer-race defect 2 mm wide, 0.1 mm deep at 10 deg (load zone), 6000 rpm, F_r = 11 kN,
 * F_a = 2 kN. Ball 1 starts at 0 deg and crosses it after ~0.6 ms. Sampled every 1 us:
 * (1) the outer load falls below half its value before entry (loss of contact: the drop of
 * the envelope after Moazen Ahmadi et al. 2015 is 0.18 mm... limited to 0.1 mm here, far above the 20 um deflection);
 * (2) the largest load after the minimum exceeds the undisturbed load (trailing-edge
 * impact); (3) entry and impact are about one passage time apart (seed 003: two impulses
 * 180 deg apart), W / (r_o theta') = 2 mm / (63.9 mm x 285 rad/s) = 0.11 ms. */
static void test_defect_passage(void)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.fr = 11000.0;
    p.fa = 2000.0;
    p.n_defects = 1;
    p.defects[0].race = 1;
    p.defects[0].width = 2e-3;
    p.defects[0].depth = 0.1e-3;
    p.defects[0].centre = 10.0 * PI / 180.0;
    spall_model m;
    CHECK_INT("create (outer defect)", SPALL_OK, spall_ballbearing_create(&p, &m));
    CHECK_INT("one state event per ball and defect", p.bearing.z, (int)m.ode.n_events);
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    spall_integrator *w = make_integrator(m.n_state, 1e-7);
    static trace tr;
    tr.m = &m;
    tr.n = 0;
    const double T = 0.0009;
    CHECK_INT("integrate through the passage", SPALL_OK,
              spall_integrate(w, &m.ode, 0.0, y, T, 1e-6, sample_q, &tr));
    spall_counters cn = spall_integrator_counters(w);
    CHECK_TRUE("defect edges located as state events (>= 2)", cn.discontinuities >= 2,
               "fewer than two events");
    double q0 = tr.q[200]; /* at 0.2 ms, before entry */
    size_t imin = 0;
    for (size_t i = 0; i < tr.n; i++)
        if (tr.q[i] < tr.q[imin]) imin = i;
    size_t imax = imin;
    for (size_t i = imin; i < tr.n; i++)
        if (tr.q[i] > tr.q[imax]) imax = i;
    printf("  Q_o before %.1f N, min %.1f N at %.4f ms, impact max %.1f N at %.4f ms\n", q0,
           tr.q[imin], tr.t[imin] * 1e3, tr.q[imax], tr.t[imax] * 1e3);
    CHECK_VALUE("defect.q0", q0, "N");
    CHECK_VALUE("defect.q_min", tr.q[imin], "N");
    CHECK_VALUE("defect.q_max", tr.q[imax], "N");
    CHECK_VALUE("defect.t_max", tr.t[imax], "s");
    CHECK_TRUE("loss of contact at entry: Q_min < Q_before / 2", tr.q[imin] < 0.5 * q0, "no loss");
    CHECK_TRUE("trailing-edge impact: Q_max > Q_before", tr.q[imax] > q0, "no impact");
    /* seed 003 (Figs. 12-13): the two impulses are 180 deg apart in phase — the pedestal
     * acceleration swings one way at entry (de-stressing) and the other way at the impact */
    double a_entry = 0.0, a_impact = 0.0;
    for (size_t i = 0; i <= imin; i++)
        if (fabs(tr.ax[i]) > fabs(a_entry)) a_entry = tr.ax[i];
    for (size_t i = imin; i <= imax; i++)
        if (fabs(tr.ax[i]) > fabs(a_impact)) a_impact = tr.ax[i];
    printf("  pedestal a_x: entry extreme %.1f m/s^2, impact extreme %.1f m/s^2\n", a_entry,
           a_impact);
    CHECK_VALUE("defect.a_entry", a_entry, "m/s^2");
    CHECK_VALUE("defect.a_impact", a_impact, "m/s^2");
    CHECK_TRUE("entry and impact impulses of opposite sign (180 deg apart)",
               a_entry * a_impact < 0.0, "same sign");
    CHECK_TRUE("both impulses well above the healthy level (> 300 m/s^2)",
               fabs(a_entry) > 300.0 && fabs(a_impact) > 300.0, "too small");
    /* passage time: W over the ball's speed on the outer race, rp theta' (r_o/r_p ~ 1.09) */
    double wo = 2.0 * PI * m.freqs.ftf,
           ro = 0.5 * p.bearing.dm + 0.5 * p.bearing.d * cos(p.bearing.alpha);
    double t_pass = p.defects[0].width / (ro * wo);
    double t_entry = 10.0 * PI / 180.0 / wo - 0.5 * t_pass;
    CHECK_VALUE("defect.t_expected", t_entry + t_pass, "s");
    CHECK_CLOSE_ABS("impact about one passage time after entry (ms)", t_entry * 1e3 + t_pass * 1e3,
                    tr.t[imax] * 1e3, 0.6 * t_pass * 1e3);
    spall_integrator_free(w);
    free(y);
    spall_model_destroy(&m);
}

/* The simulation driver on a case with two inner defects: 2 x 27 = 54 state events, more than
 * the integrator's default capacity (32); spall_sim_run must size the workspace for them
 * (src/sim/simulate.c) and run through several passages. */
static void test_sim_driver(void)
{
    const char *text = "[bearing]\nname = h7018c\n[rotor]\nmodel = ballbearing\n"
                       "[operating]\nspeed = 6000 rpm\nradial_load = 11 kN\naxial_load = 2 kN\n"
                       "[defect]\nrace = inner\nwidth = 1 mm\ndepth = 0.1 mm\ncount = 2\n"
                       "[solver]\nintegrator = dopri5\nrtol = 1e-6\natol = 1e-9\nduration = 3 ms\n"
                       "transient = 0.1 ms\nsample_rate = 100 kHz\n";
    spall_case c;
    CHECK_INT("parse two-defect case", SPALL_OK, spall_case_parse_string(&c, text, "sim"));
    spall_bearing b;
    spall_model m;
    CHECK_INT("bearing", SPALL_OK, spall_setup_bearing(&c, &b));
    CHECK_INT("model", SPALL_OK, spall_setup_model(&c, &b, &m));
    CHECK_INT("54 state events", 54, (int)m.ode.n_events);
    spall_sim_opts o;
    CHECK_INT("sim options", SPALL_OK, spall_setup_sim(&c, &m, &o));
    spall_sim_result r;
    memset(&r, 0, sizeof r);
    CHECK_INT("sim run with 54 events", SPALL_OK, spall_sim_run(&m, &o, NULL, &r));
    /* relative speed inner race - balls: 2 pi (100 - 45.4) Hz; 27 balls and 2 defects give
     * 2 x 27 x 54.6 Hz x 3 ms = 8.8 passages, each 2 edges: about 17 events */
    CHECK_TRUE("defect edges located (>= 12 in 3 ms)", r.counters.discontinuities >= 12,
               "too few events");
    printf("  sim: %ld steps, %ld events, %zu samples\n", r.counters.steps,
           r.counters.discontinuities, r.n_samples);
    CHECK_VALUE("sim.events", (double)r.counters.discontinuities, "");
    spall_sim_result_free(&r);
    spall_model_destroy(&m);
}

static void test_case_binding(void)
{
    const char *text = "[bearing]\nname = h7018c\n[rotor]\nmodel = ballbearing\n"
                       "[operating]\nspeed = 6000 rpm\nradial_load = 11 kN\naxial_load = 2 kN\n"
                       "[ballbearing]\ncage = true\npedestal_stiffness_x = 5e6 N/m\n"
                       "[defect]\nrace = inner\nwidth = 1 mm\ndepth = 0.1 mm\n";
    spall_case c;
    CHECK_INT("parse case", SPALL_OK, spall_case_parse_string(&c, text, "test"));
    spall_bearing b;
    CHECK_INT("bearing", SPALL_OK, spall_setup_bearing(&c, &b));
    spall_model m;
    CHECK_INT("model from case", SPALL_OK, spall_setup_model(&c, &b, &m));
    /* 14 ring states + 2 cage + 8 per ball */
    CHECK_INT("state size 14 + 2 + 8 Z", 14 + 2 + 8 * 27, (int)m.n_state);
    CHECK_CLOSE("kinematic BPFI (H7018C inferred from Niu et al. 2014: 1473.89 Hz)", 1473.89, m.freqs.bpfi, 1e-5);
    CHECK_VALUE("binding.bpfi", m.freqs.bpfi, "Hz");
    spall_model_destroy(&m);
    const char *bad = "[bearing]\nname = s2-trb\n[rotor]\nmodel = ballbearing\n";
    if (spall_case_parse_string(&c, bad, "bad") == SPALL_OK &&
        spall_setup_bearing(&c, &b) == SPALL_OK)
        CHECK_INT("tapered roller bearing refused", SPALL_EINVAL, spall_setup_model(&c, &b, &m));
    const char *edef = "[bearing]\nname = h7018c\n[rotor]\nmodel = ballbearing\n"
                       "[defect]\nrace = element\nwidth = 1 mm\n";
    CHECK_INT("parse element-defect case", SPALL_OK, spall_case_parse_string(&c, edef, "edef"));
    spall_setup_bearing(&c, &b);
    CHECK_INT("element defect refused", SPALL_EINVAL, spall_setup_model(&c, &b, &m));
    const char *lump = "[bearing]\nname = h7018c\n[rotor]\nmodel = ballbearing\nmass = 2 kg\n";
    CHECK_INT("parse case with rotor.mass", SPALL_OK, spall_case_parse_string(&c, lump, "lump"));
    spall_setup_bearing(&c, &b);
    CHECK_INT("rotor.mass refused (meaningless for ballbearing)", SPALL_EINVAL,
              spall_setup_model(&c, &b, &m));
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.ped_kx = -1.0;
    CHECK_INT("negative pedestal stiffness refused", SPALL_ERANGE,
              spall_ballbearing_create(&p, &m));
}

int main(void)
{
    test_low_speed_quasistatic();
    test_high_speed_centrifugal();
    test_contact_angles_with_speed();
    test_orbit_speed();
    test_defect_passage();
    test_case_binding();
    test_sim_driver();
    return check_summary();
}
