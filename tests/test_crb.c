/* The cylindrical roller bearing model (seed 001): its characteristic frequencies against
 * the independent kinematics code; rollers and cage started at rest reach the pure-rolling
 * speeds through traction alone; energy and momentum of conservative variants; the three
 * stages of a roller-defect passage, their durations against the closed form, and their
 * impulses in contact force and housing acceleration; and the effect of the two switches
 * (finite-size contact search, force direction) on the signature.
 *
 * Geometry (chosen, see docs/parts/crb.md): Z = 14, D = 10 mm, d_m = 65 mm, l = 9.6 mm,
 * clearance 10 um per roller; 2000 rpm, F_r = 1 kN. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/case.h"
#include "spall/crb.h"
#include "spall/setup.h"
#include "spall/integrator.h"
#include "spall/kinematics.h"

#define RPM(x) ((x) * 2.0 * M_PI / 60.0)

static spall_bearing bearing(void)
{
    spall_bearing b;
    memset(&b, 0, sizeof b);
    snprintf(b.name, sizeof b.name, "crb-chosen");
    b.kind = SPALL_BEARING_CYLINDRICAL_ROLLER;
    b.rows = 1;
    b.z = 14;
    b.d = 10e-3;
    b.dm = 65e-3;
    b.length = 9.6e-3;
    b.clearance = 10e-6;
    b.element = spall_material_steel();
    b.ring = b.element;
    return b;
}

static void params(spall_crb_params *p)
{
    spall_bearing b = bearing();
    spall_crb_params_from_bearing(&b, RPM(2000.0), p);
    p->fr = 1000.0;
    p->load_angle = -M_PI / 2;
}

/* recorded outputs */
typedef struct rec {
    spall_model *m;
    size_t n, cap, nout;
    double *t, *o; /* o: n x nout */
    double *tmp;
} rec;

static int sample(double t, const double *y, void *u)
{
    rec *r = (rec *)u;
    if (r->n == r->cap) return 0;
    r->m->type->outputs(r->m, t, y, r->o + r->n * r->nout);
    r->t[r->n++] = t;
    return 0;
}

static int out_index(const spall_model *m, const char *name)
{
    for (size_t i = 0; i < m->n_outputs; i++)
        if (strcmp(m->outputs[i].name, name) == 0) return (int)i;
    return -1;
}

/* Integrate with dopri5 (rtol as given; atol 1e-10 m on the scaled state, 1e-12 below rtol 1e-8) and record every
 * dt seconds. Returns the status. */
static spall_status run(spall_model *m, double *y, double t1, double dt, rec *r, double rtol)
{
    spall_integrator_opts o = spall_integrator_opts_default();
    o.rtol = rtol;
    o.atol = rtol < 1e-8 ? 1e-12 : 1e-10;
    spall_integrator *w = NULL;
    spall_status st = spall_integrator_create("dopri5", m->n_state, &o, &w);
    if (st) return st;
    if (r) {
        r->m = m;
        r->nout = m->n_outputs;
        r->cap = (size_t)(t1 / dt) + 2;
        r->n = 0;
        r->t = malloc(r->cap * sizeof *r->t);
        r->o = malloc(r->cap * r->nout * sizeof *r->o);
    }
    st = spall_integrate(w, &m->ode, 0.0, y, t1, r ? dt : 0.0, r ? sample : NULL, r);
    spall_integrator_free(w);
    return st;
}

static void rec_free(rec *r)
{
    free(r->t);
    free(r->o);
}

/* 1. frequencies: the model's pure-rolling values against kinematics.c (Harris & Kotzalas 2006 ch. 8) */
static void test_frequencies(void)
{
    spall_crb_params p;
    params(&p);
    spall_model m;
    CHECK_INT("create", 0, spall_crb_create(&p, &m));
    spall_bearing b = bearing();
    spall_freqs f;
    spall_kinematics(&b, 2000.0 / 60.0, 0.0, 0.0, &f);
    CHECK_CLOSE("FTF (Hz) vs kinematics.c", f.ftf, m.freqs.ftf, 1e-12);
    CHECK_CLOSE("BSF (Hz) vs kinematics.c", f.bsf, m.freqs.bsf, 1e-12);
    CHECK_CLOSE("BPFO (Hz) vs kinematics.c", f.bpfo, m.freqs.bpfo, 1e-12);
    /* closed form, gamma = 10/65: FTF = (f_s/2)(1 - gamma) = 14.1026 Hz */
    CHECK_CLOSE("FTF closed form 14.102564 Hz", 2000.0 / 120.0 * (1.0 - 10.0 / 65.0), m.freqs.ftf, 1e-12);
    spall_model_destroy(&m);
}

/* 2. pure rolling: rollers and cage start at rest; traction from the slip of each contact
 * accelerates them. The loaded rollers then roll with a slide-to-roll ratio that shrinks as
 * the traction grows (towards "infinite" traction) and the cage reaches (1 - gamma) w_s / 2
 * (Harris & Kotzalas 2006 ch. 8), up to its small oscillation on the pockets. Returns the largest
 * the time at which the cage speed is first within 5 % of pure rolling. */
static double pure_rolling(double scale)
{
    spall_crb_params p;
    params(&p);
    p.start_rolling = 0;
    p.load_angle = 2.2; /* roller 1 is in the load zone from ~18 ms on */
    p.traction_scale = scale;
    spall_model m;
    CHECK_INT("create", 0, spall_crb_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    rec r;
    CHECK_INT("integrate 40 ms from rest", 0, run(&m, y, 0.04, 20e-6, &r, 1e-6));
    double wc0, ws0;
    spall_crb_pure_rolling(&p, &wc0, &ws0);
    int iwc = out_index(&m, "W_cage"), iq = out_index(&m, "Qi_d"), isl = out_index(&m, "slip_d");
    int ivs = out_index(&m, "vs_i_d"), iw = out_index(&m, "w_d"), iW = out_index(&m, "W_d");
    double mean = 0.0, slip_max = 0.0, srr_max = 0.0, slip0 = r.o[isl], t_up = INFINITY;
    size_t cnt = 0, nload = 0;
    int ics = out_index(&m, "cage_slip");
    for (size_t i = 0; i < r.n; i++) {
        const double *o = r.o + i * r.nout;
        if (!isfinite(t_up) && fabs(o[ics]) < 0.05) t_up = r.t[i];
        if (r.t[i] < 0.02) continue;
        mean += o[iwc];
        cnt++;
        if (o[iq] > 100.0) { /* roller 1 loaded */
            slip_max = fmax(slip_max, fabs(o[isl]));
            srr_max = fmax(srr_max, fabs(o[ivs] / (0.5 * p.d * fabs(o[iw] - o[iW]))));
            nload++;
        }
    }
    mean /= (double)cnt;
    printf("  traction x %g: mean cage speed %.4f rad/s (pure rolling %.4f); loaded roller: max abs(spin slip "
           "ratio) %.3g, max abs(slide-to-roll ratio) %.3g over %zu samples; cage within 5 %% after %.3f ms\n",
           scale, mean, wc0, slip_max, srr_max, nload, t_up * 1e3);
    {
        char id[64];
        snprintf(id, sizeof id, "rolling_x%g.cage_speed", scale);
        CHECK_VALUE(id, mean, "rad/s");
        snprintf(id, sizeof id, "rolling_x%g.slip_max", scale);
        CHECK_VALUE(id, slip_max, "");
        snprintf(id, sizeof id, "rolling_x%g.srr_max", scale);
        CHECK_VALUE(id, srr_max, "");
        snprintf(id, sizeof id, "rolling_x%g.t_up", scale);
        CHECK_VALUE(id, t_up * 1e3, "ms");
    }
    CHECK_CLOSE("initial spin slip ratio (at rest) = 1", 1.0, slip0, 1e-12);
    CHECK_CLOSE("mean cage speed 20-40 ms vs pure rolling 88.609 rad/s (1 %)", wc0, mean, 0.01);
    CHECK_TRUE("roller 1 passed through the load zone", nload > 10, "see the values printed above");
    CHECK_TRUE("loaded roller spins at the pure-rolling rate: abs(slip ratio) < 3e-3", slip_max < 3e-3,
               "see the values printed above");
    rec_free(&r);
    free(y);
    spall_model_destroy(&m);
    return t_up;
}

static void test_pure_rolling(void)
{
    double t1 = pure_rolling(1.0), t5 = pure_rolling(5.0);
    /* the spin-up is driven by the traction force k_mu mu(s) Q at large slip: more traction,
     * faster approach to pure rolling (the steady state, without lubricant drag, is pure
     * rolling for any traction; the residual slide-to-roll ratio of a loaded roller is ~1e-4
     * from the dynamics, printed above) */
    CHECK_TRUE("x5 traction reaches pure rolling (cage within 5 %) sooner", t5 < t1, "see the values printed above");
}

/* 3. conservative variant: no damping anywhere, no traction; with the roller notch
 * (finite-size search, race-normal edge force, so the forces derive from a potential) the
 * total energy of spall_crb_energy is constant. */
static void test_energy(void)
{
    spall_crb_params p;
    params(&p);
    p.c_contact = 0.0;
    p.traction_scale = 0.0;
    p.housing_c = 0.0;
    p.res_c = 0.0;
    p.pocket_c = 0.0;
    p.shaft_damping = 0.0;
    p.defect = 1;
    p.defect_width = 1e-3;
    p.defect_depth = 50e-6;
    p.defect_phase = 0.3;
    p.load_angle = 0.05; /* the notch meets the outer race at ~0.3 ms, in the load zone */
    spall_model m;
    CHECK_INT("create", 0, spall_crb_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    spall_crb_sync(&m, y);
    double e0 = spall_crb_energy(&m, 0.0, y);
    /* energy that moves between kinetic and potential: F_r times the static approach */
    rec r;
    CHECK_INT("integrate 6 ms", 0, run(&m, y, 0.006, 1e-6, &r, 1e-10));
    double e1 = spall_crb_energy(&m, 0.006, y);
    int iq = out_index(&m, "Qo_d"), ist = out_index(&m, "stage_o");
    double qmax = 0.0;
    int staged = 0;
    for (size_t i = 0; i < r.n; i++) {
        if (r.o[i * r.nout + ist] > 0) staged = 1;
        qmax = fmax(qmax, r.o[i * r.nout + iq]);
    }
    CHECK_TRUE("the notch crossed the outer race during the run", staged, "see the values printed above");
    double scale = p.fr * p.clearance; /* 0.01 J */
    printf("  E0 = %.12g J, E(6 ms) = %.12g J, drift %.3g J (scale F_r c = %.3g J)\n", e0, e1, e1 - e0, scale);
    CHECK_CLOSE_ABS("energy drift / (F_r c) (conservative, with notch)", 0.0, (e1 - e0) / scale, 1e-5);
    CHECK_VALUE("energy.e0", e0, "J");
    CHECK_VALUE("energy.drift", e1 - e0, "J");
    rec_free(&r);
    free(y);
    spall_model_destroy(&m);
}

/* 4. momentum: no ground springs or dampers, no load, no cage, no traction, no damping;
 * the shaft is thrown at the rollers. Linear momentum and angular momentum about the
 * origin are invariants (all contact forces are internal and central through the ring
 * centres). */
static void test_momentum(void)
{
    spall_crb_params p;
    params(&p);
    p.fr = 0.0;
    p.c_contact = 0.0;
    p.traction_scale = 0.0;
    p.housing_k = p.housing_c = 0.0;
    p.res_c = 0.0;
    p.cage = 0;
    p.defect = 1;
    p.defect_width = 1e-3;
    p.defect_depth = 50e-6;
    p.defect_phase = 0.3;
    spall_model m;
    CHECK_INT("create", 0, spall_crb_create(&p, &m));
    double *y = calloc(m.n_state, sizeof *y), *sc = calloc(m.n_state, sizeof *sc);
    m.type->initial_state(&m, y);
    spall_crb_state_scale(&m, sc);
    y[SPALL_CRB_VXS] = 0.021 / sc[SPALL_CRB_VXS]; /* 21 mm/s */
    y[SPALL_CRB_VYS] = -0.013 / sc[SPALL_CRB_VYS];
    spall_crb_sync(&m, y);
    double p0[2], l0, p1[2], l1;
    spall_crb_momentum(&m, y, p0, &l0);
    CHECK_INT("integrate 5 ms", 0, run(&m, y, 0.005, 0.0, NULL, 1e-9));
    spall_crb_momentum(&m, y, p1, &l1);
    double pref = p.shaft_mass * 0.021;
    CHECK_CLOSE_ABS("p_x conserved (relative to m_s v_0)", 0.0, (p1[0] - p0[0]) / pref, 1e-7);
    CHECK_CLOSE_ABS("p_y conserved (relative to m_s v_0)", 0.0, (p1[1] - p0[1]) / pref, 1e-7);
    CHECK_CLOSE("L about the origin conserved", l0, l1, 1e-9);
    CHECK_VALUE("momentum.p_rel", hypot(p1[0] - p0[0], p1[1] - p0[1]) / pref, "");
    CHECK_VALUE("momentum.l_rel", fabs(l1 - l0) / fabs(l0), "");
    /* the shaft really hit the rollers: its velocity changed */
    CHECK_TRUE("shaft velocity changed by the impacts", fabs(y[SPALL_CRB_VXS] * sc[SPALL_CRB_VXS] - 0.021) > 1e-3, "see the values printed above");
    free(y);
    free(sc);
    spall_model_destroy(&m);
}

/* One passage of the notch over the inner race in the load zone. Returns in t_st[0..2]
 * the times at which stages 1, 2 and 0 began, and in the peaks the extreme values. */
typedef struct passage {
    double t_st[3];
    double q_before;   /* mean Qi over the 0.3 ms before stage 1, N       */
    double q_min1;     /* min Qi in stage 1                                */
    double q_max2;     /* max Qi in stage 2 (back-edge impact)             */
    double q_max3;     /* max Qi in the 0.3 ms after stage 2              */
    double ft_max;     /* max |Ft_i| (across the line of centres) in the notch */
    double a_peak;     /* max |ay_r| within 1 ms after stage 1             */
    double a_quiet;    /* rms ay_r in the 1 ms before stage 1              */
    double w_change;   /* spin speed change over the passage, rad/s       */
    double w_dev;      /* max |w - w(before)| up to 0.3 ms after, rad/s   */
    double W_dev;      /* max |W - W(before)| (orbital path), rad/s       */
    int n_pass;        /* inner-race passages seen                         */
} passage;

static void defect_case(spall_crb_params *p, int finite, int direction)
{
    params(p);
    p->defect = 1;
    p->defect_width = 1e-3;
    p->defect_depth = 50e-6;
    p->defect_phase = 0.3;
    p->load_angle = 2.95; /* load-zone centre where roller 1 is at the 4th inner passage */
    p->finite_size = finite;
    p->force_direction = direction;
}

/* window: analyse the healthy run over the stage times of that (defective) passage */
static void analyse(const rec *r, const spall_model *m, double t_from, passage *ps, const passage *window)
{
    int ist = out_index(m, "stage_i"), iq = out_index(m, "Qi_d"), ia = out_index(m, "ay_r");
    int ift = out_index(m, "Ft_i_d"), iw = out_index(m, "w_d"), iW = out_index(m, "W_d");
    memset(ps, 0, sizeof *ps);
    int prev = 0, k = -1;
    for (size_t i = 0; i < r->n; i++) {
        int st = (int)r->o[i * r->nout + ist];
        if (st == 1 && prev == 0) ps->n_pass++;
        if (r->t[i] >= t_from && k < 2 && st != prev) {
            if (k == -1 && st == 1) k = 0, ps->t_st[0] = r->t[i];
            else if (k == 0 && st == 2) k = 1, ps->t_st[1] = r->t[i];
            else if (k == 1 && st == 0) k = 2, ps->t_st[2] = r->t[i];
        }
        prev = st;
    }
    if (window) memcpy(ps->t_st, window->t_st, sizeof ps->t_st);
    double t1 = ps->t_st[0], t2 = ps->t_st[1], t3 = ps->t_st[2];
    double sb = 0, sa = 0;
    size_t nb = 0, na = 0;
    ps->q_min1 = INFINITY;
    double w_before = 0, w_after = 0, W_before = 0;
    for (size_t i = 0; i < r->n; i++) {
        double t = r->t[i], q = r->o[i * r->nout + iq], a = r->o[i * r->nout + ia];
        if (t > t1 - 3e-4 && t < t1) sb += q, nb++;
        if (t > t1 - 1e-3 && t < t1) sa += a * a, na++;
        if (t >= t1 && t < t2) ps->q_min1 = fmin(ps->q_min1, q);
        if (t >= t2 && t < t3) ps->q_max2 = fmax(ps->q_max2, q);
        if (t >= t3 && t < t3 + 3e-4) ps->q_max3 = fmax(ps->q_max3, q);
        if (t >= t1 && t < t3) ps->ft_max = fmax(ps->ft_max, fabs(r->o[i * r->nout + ift]));
        if (t >= t1 && t < t1 + 1e-3) ps->a_peak = fmax(ps->a_peak, fabs(a));
        if (t < t1) w_before = r->o[i * r->nout + iw], W_before = r->o[i * r->nout + iW];
        if (t >= t1 && t < t3 + 3e-4) {
            ps->w_dev = fmax(ps->w_dev, fabs(r->o[i * r->nout + iw] - w_before));
            ps->W_dev = fmax(ps->W_dev, fabs(r->o[i * r->nout + iW] - W_before));
        }
        if (t < t3 + 5e-5) w_after = r->o[i * r->nout + iw];
    }
    ps->q_before = nb ? sb / (double)nb : 0.0;
    ps->a_quiet = na ? sqrt(sa / (double)na) : 0.0;
    ps->w_change = w_after - w_before;
}

static void print_passage(const char *what, const char *key, const passage *ps)
{
    printf("  %s: stages at %.4f/%.4f/%.4f ms; Qi before %.1f N, min in stage 1 %.1f N, max in stage 2 "
           "%.1f N, max after %.1f N; max |Ft| %.2f N; ay_r peak %.1f vs quiet rms %.1f m/s^2; "
           "spin change %.3f, max spin dev %.3f, max orbit dev %.4f rad/s\n",
           what, ps->t_st[0] * 1e3, ps->t_st[1] * 1e3, ps->t_st[2] * 1e3, ps->q_before, ps->q_min1,
           ps->q_max2, ps->q_max3, ps->ft_max, ps->a_peak, ps->a_quiet, ps->w_change, ps->w_dev, ps->W_dev);
    static const char *const nm[] = {"q_before", "q_min1", "q_max2", "q_max3", "ft_max", "a_peak",
                                     "a_quiet", "w_dev", "W_dev"};
    const double v[] = {ps->q_before, ps->q_min1, ps->q_max2, ps->q_max3, ps->ft_max, ps->a_peak,
                        ps->a_quiet, ps->w_dev, ps->W_dev};
    static const char *const un[] = {"N", "N", "N", "N", "N", "m/s^2", "m/s^2", "rad/s", "rad/s"};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        char id[64];
        snprintf(id, sizeof id, "%s.%s", key, nm[i]);
        CHECK_VALUE(id, v[i], un[i]);
    }
}

static int run_defect(int finite, int direction, passage *ps, const passage *window)
{
    spall_crb_params p;
    defect_case(&p, finite, direction);
    if (window) p.defect = 0;
    spall_model m;
    if (spall_crb_create(&p, &m)) return 1;
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    rec r;
    spall_status st = run(&m, y, 0.0345, 2e-6, &r, 1e-6);
    if (!st) analyse(&r, &m, 0.030, ps, window);
    rec_free(&r);
    free(y);
    spall_model_destroy(&m);
    return st != 0;
}

/* 5. three stages and their impulses (seed 001 conclusions): front edge crosses the line of
 * centres (stage 1), notch spans it and the contact moves to the back edge (stage 2), back
 * edge crosses (end). Each half lasts alpha / |w - W| = (L/D) / (2 pi BSF) in pure rolling. */
static void test_stages(passage *ps)
{
    passage h;
    CHECK_INT("defect run", 0, run_defect(1, 1, ps, NULL));
    CHECK_INT("healthy run", 0, run_defect(1, 1, &h, ps));
    print_passage("finite size + direction", "passage", ps);
    print_passage("healthy, same window   ", "healthy", &h);
    spall_crb_params p;
    defect_case(&p, 1, 1);
    double wc0, ws0;
    spall_crb_pure_rolling(&p, &wc0, &ws0);
    double half = (p.defect_width / p.d) / fabs(ws0 - wc0); /* 150.5 us */
    CHECK_CLOSE("stage 1 duration vs alpha/|w - W| (pure rolling), 3 %", half, ps->t_st[1] - ps->t_st[0], 0.03);
    CHECK_VALUE("passage.stage1", (ps->t_st[1] - ps->t_st[0]) * 1e6, "us");
    CHECK_VALUE("passage.stage2", (ps->t_st[2] - ps->t_st[1]) * 1e6, "us");
    CHECK_VALUE("passage.t1", ps->t_st[0] * 1e3, "ms");
    CHECK_CLOSE("stage 2 duration vs alpha/|w - W| (pure rolling), 3 %", half, ps->t_st[2] - ps->t_st[1], 0.03);
    /* passages: one per roller revolution relative to the cage, 1/BSF = 9.455 ms apart; the
     * first inner passage is at (pi - 0.3 - alpha)/|w - W| */
    CHECK_INT("inner-race passages in 34.5 ms (1/BSF apart)", 4, ps->n_pass);
    CHECK_TRUE("a loaded passage (Qi > 200 N before it)", ps->q_before > 200.0, "see the values printed above");
    /* impulse 1: the roller loses support as the front edge leaves the line of centres */
    CHECK_TRUE("stage 1: contact force falls below 10 % of its value before", ps->q_min1 < 0.1 * ps->q_before, "see the values printed above");
    /* impulse 2: the back edge strikes the race */
    CHECK_TRUE("stage 2: back-edge impact exceeds the force before", ps->q_max2 > ps->q_before, "see the values printed above");
    /* the housing/sensor rings: peak well above the quiet level */
    CHECK_TRUE("sensor acceleration peak > 2 x the healthy peak in the same window", ps->a_peak > 2.0 * h.a_peak,
               "see the values printed above");
    /* the edge force has a component across the line of centres */
    CHECK_TRUE("edge force has a tangential component (> 1 N)", ps->ft_max > 1.0, "see the values printed above");
}

/* 6. switches: the point-mass search (no edges) and the line-of-centres force direction
 * each change the signature visibly (seed 001's argument). */
static void test_switches(const passage *ref)
{
    passage pm, nd;
    CHECK_INT("defect run, point-mass search", 0, run_defect(0, 1, &pm, NULL));
    CHECK_INT("defect run, no direction change", 0, run_defect(1, 0, &nd, NULL));
    print_passage("point-mass search     ", "point_mass", &pm);
    print_passage("no direction change   ", "no_direction", &nd);
    /* point mass: no edge catches the roller, so it drops to the notch floor (H = 50 um)
     * and is struck hard when the back edge passes the line of centres and the full
     * penetration returns at once */
    CHECK_TRUE("point mass: impact after the notch > 3 x the finite-size one", pm.q_max3 > 3.0 * ref->q_max3,
               "see the values printed above");
    /* direction: with the edge force through the roller centre it has no moment and no
     * tangential part, so the spin and the orbital speed respond less during the passage */
    CHECK_TRUE("no direction change: spin deviation < 1/1.5 of the reference", nd.w_dev * 1.5 < ref->w_dev,
               "see the values printed above");
    /* (the orbital-speed deviation also drops, 0.39 -> 0.13 rad/s here, but by less on
     * other passages: 0.24 -> 0.18 in examples/seed001_compare.sh; printed, not checked) */
    CHECK_TRUE("no direction change: force across the line of centres < 1/2", nd.ft_max < 0.5 * ref->ft_max,
               "see the values printed above");
}

/* 7. the case binding: the example case builds the model; wrong inputs are refused */
static void test_case(void)
{
    spall_case c;
    spall_bearing b;
    spall_model m;
    const char *path = SPALL_SOURCE_DIR "/examples/seed001_roller_defect.ini";
    CHECK_INT("parse examples/seed001_roller_defect.ini", 0, spall_case_parse_file(&c, path));
    CHECK_INT("bearing from the case", 0, spall_setup_bearing(&c, &b));
    CHECK_INT("model from the case", 0, spall_setup_model(&c, &b, &m));
    CHECK_INT("state size 14 + 6 Z", 14 + 6 * 14, (int)m.n_state);
    CHECK_INT("notch events on", 6, (int)m.ode.n_events);
    CHECK_CLOSE("2 BSF (Hz) from the case", 211.538461538, m.freqs.bsf2, 1e-9);
    spall_model_destroy(&m);
    CHECK_INT("an outer-race defect is refused", SPALL_EINVAL,
              (spall_case_set(&c, "defect.race", "outer", "--set"), spall_setup_model(&c, &b, &m)));
    spall_case_parse_file(&c, path);
    spall_case_set(&c, "bearing.type", "deep-groove", "--set");
    spall_setup_bearing(&c, &b);
    CHECK_INT("a ball bearing is refused", SPALL_EINVAL, spall_setup_model(&c, &b, &m));
    spall_clear_error();
}

int main(void)
{
    test_case();
    passage ref;
    test_frequencies();
    test_pure_rolling();
    test_energy();
    test_momentum();
    test_stages(&ref);
    test_switches(&ref);
    return check_summary();
}
