/* The housing model's defect dynamics (housing.h):
 *  1. an outer-race defect with the finite-size drop gives two impulses per passage
 *     (de-stressing at entry, re-stressing at the trailing edge), spaced by
 *     (W - 2 s_1/2) / (w_c R_o), i.e. close to W over the element's surface speed
 *     (pure-rolling dwell identity, derived here); the same drop in rotor2dof;
 *  2. speed fluctuation moves the defect entries to tau^-1 of the constant-speed times;
 *  3. random slip: reproducible, and the spread of the entry intervals is sqrt(2) slip T_bp. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "housing_test_util.h"
#include "spall/housing.h"
#include "spall/quasistatic.h"
#include "spall/rotor2dof.h"
#include "spall/sim.h"

/* Outer-race defect with the finite-size drop: returns the force spacing and checks the
 * acceleration impulses. */
static void test_two_impulses(void)
{
    spall_bearing b;
    spall_housing_params p;
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    const double W = 2e-3;
    p.element_forces = 1;
    p.phase0 = -0.5; /* element 1 reaches the defect (at 0 rad) after 0.5 / w_c = 6.7 ms */
    p.n_defects = 1;
    p.defects[0].race = SPALL_SIDE_OUTER;
    p.defects[0].centre = 0.0;
    spall_defect_geom_init(&p.defects[0].geom, spall_defect_profile_find("rectangular"),
                           SPALL_DROP_FINITE, W, INFINITY, 0.5 * p.d, p.r_outer, SPALL_SIDE_OUTER);
    spall_model m;
    spall_housing_create(&p, &b, &m);
    rec r;
    const double dt = 1e-6;
    run(&m, 0.010, dt, NULL, &r);
    int q1 = out_index(&m, "Q1"), ah = out_index(&m, "a_housing");
    /* element 1's load just before the window opens, Q0, and its static deflection */
    double v = p.omega_c * p.r_outer; /* contact point speed on the fixed outer race */
    double t_in = (0.5 - W / (2 * p.r_outer)) / p.omega_c;
    size_t i_in = (size_t)(t_in / dt) - 5;
    double Q0 = r.v[i_in * r.nch + q1];
    double d0 = pow(Q0 / p.K, 1.0 / p.n);
    double t_down = NAN, t_up = NAN;
    for (size_t i = i_in; i < r.n; i++) {
        double q = r.v[i * r.nch + q1];
        if (isnan(t_down) && q < 0.5 * Q0) t_down = r.t[i];
        if (!isnan(t_down) && isnan(t_up) && r.t[i] > t_down + 0.1e-3 && q > 0.5 * Q0)
            t_up = r.t[i];
    }
    /* quasi-static prediction: Q = Q0/2 when the drop r - sqrt(r^2 - s^2) reaches
     * d0 (1 - 2^(-2/3)), at s_1/2 from each edge */
    double rb = 0.5 * p.d, dh = d0 * (1.0 - pow(2.0, -2.0 / 3.0));
    double s_half = sqrt(rb * rb - (rb - dh) * (rb - dh));
    double pred = (W - 2 * s_half) / v, wv = W / v;
    /* dwell identity (derived here): W / (w_c R_o) = 2 W (D_i + D_e) / (w_i D_i D_e) */
    double Di = 2 * p.r_inner, De = 2 * p.r_outer;
    CHECK_CLOSE("W / (w_c R_o) equals the dwell identity 2W(D_i+D_e)/(w_i D_i D_e)",
                2 * W * (Di + De) / (p.omega_i * Di * De), wv, 1e-12);
    printf("  Q0 = %.1f N, delta0 = %.2f um, s_1/2 = %.3f mm, W/v = %.4f ms, predicted %.4f ms\n",
           Q0, d0 * 1e6, s_half * 1e3, wv * 1e3, pred * 1e3);
    CHECK_VALUE("two.q0", Q0, "N");
    CHECK_VALUE("two.delta0", d0, "m");
    CHECK_VALUE("two.s_half", s_half, "m");
    CHECK_VALUE("two.v", v, "m/s");
    CHECK_VALUE("two.w_over_v", wv, "s");
    CHECK_VALUE("two.predicted", pred, "s");
    CHECK_VALUE("two.spacing", t_up - t_down, "s");
    CHECK_CLOSE("contact force: entry-to-impact spacing vs (W - 2 s_1/2)/v (s)", pred,
                t_up - t_down, 0.10);
    CHECK_CLOSE("contact force: spacing vs W / v, the finite ball size shortening it (s)", wv,
                t_up - t_down, 0.35);
    /* acceleration: the largest housing-acceleration excursion near each event */
    double a_base = 0;
    for (size_t i = i_in - 2000; i < i_in; i++)
        a_base = fmax(a_base, fabs(r.v[i * r.nch + ah]));
    double mid = 0.5 * (t_down + t_up), a1 = 0, a2 = 0, ta1 = 0, ta2 = 0;
    for (size_t i = i_in; i < r.n; i++) {
        double t = r.t[i], a = fabs(r.v[i * r.nch + ah]);
        if (t < mid && a > a1) {
            a1 = a;
            ta1 = t;
        }
        if (t >= mid && t < t_up + 0.5e-3 && a > a2) {
            a2 = a;
            ta2 = t;
        }
    }
    printf("  housing |a|: before %.1f, entry %.1f at %.4f ms, impact %.1f at %.4f ms (m/s^2)\n",
           a_base, a1, ta1 * 1e3, a2, ta2 * 1e3);
    CHECK_VALUE("two.a_entry", a1, "m/s^2");
    CHECK_VALUE("two.t_a_entry", ta1, "s");
    CHECK_VALUE("two.a_impact", a2, "m/s^2");
    CHECK_VALUE("two.t_a_impact", ta2, "s");
    CHECK_TRUE("housing acceleration: entry impulse above the healthy level (x2)", a1 > 2 * a_base,
               NULL);
    CHECK_TRUE("housing acceleration: trailing-edge impact above the entry (re-stressing)", a2 > a1,
               NULL);
    /* the acceleration peaks lag their force events by the structure's response: allow one
     * period of the x pedestal/contact mode (linearised, section 1) */
    spall_housing_modes mo;
    spall_housing_modes_compute(&p, &b, &mo);
    printf("  force events at %.4f and %.4f ms; x contact mode %.0f Hz\n", t_down * 1e3, t_up * 1e3,
           mo.freq[3]);
    CHECK_VALUE("two.t_down", t_down, "s");
    CHECK_VALUE("two.t_up", t_up, "s");
    CHECK_VALUE("two.contact_x_mode", mo.freq[3], "Hz");
    CHECK_CLOSE_ABS("housing acceleration: impulse spacing vs contact-force spacing (s)",
                    t_up - t_down, ta2 - ta1, 1.0 / mo.freq[3]);
    CHECK_TRUE("housing acceleration: each peak follows its force event within one mode period",
               ta1 >= t_down - dt && ta1 - t_down < 1.0 / mo.freq[3] && ta2 >= t_up - dt &&
                   ta2 - t_up < 1.5 / mo.freq[3],
               NULL);
    rec_free(&r);
    spall_model_destroy(&m);
}

/* Entry times of element j into the outer defect window from the recorded Q_j (seed000
 * drop: the element unloads at the edge). */
static size_t entries(const rec *r, int chq, double *t, size_t cap)
{
    size_t n = 0;
    for (size_t i = 1; i < r->n && n < cap; i++)
        if (r->v[(i - 1) * r->nch + chq] > 1.0 && r->v[i * r->nch + chq] == 0.0) t[n++] = r->t[i];
    return n;
}

static void defect_params(spall_bearing *b, spall_housing_params *p)
{
    base_params("6205-2rs-jem", 1797.0, 500.0, b, p);
    p->element_forces = 1;
    p->phase0 = -0.3;
    p->n_defects = 1;
    p->defects[0].race = SPALL_SIDE_OUTER;
    spall_defect_geom_init(&p->defects[0].geom, spall_defect_profile_find("rectangular"),
                           SPALL_DROP_SEED000, 1e-3, INFINITY, 0.5 * p->d, p->r_outer,
                           SPALL_SIDE_OUTER);
}

static void test_speed_fluctuation(void)
{
    spall_bearing b;
    spall_housing_params p;
    defect_params(&b, &p);
    p.speed_amp = 0.08;
    p.speed_freq = 7.3;
    spall_model m;
    spall_housing_create(&p, &b, &m);
    rec r;
    const double dt = 1e-6;
    run(&m, 0.1, dt, NULL, &r);
    int q1 = out_index(&m, "Q1");
    double te[16];
    size_t ne = entries(&r, q1, te, 16);
    CHECK_TRUE("element 1 passes the defect at least once in 0.1 s", ne >= 1, NULL);
    /* element 1 enters when phase0 + w_c tau = -half (mod 2 pi): tau_k, then t = tau^-1 */
    double half = 1e-3 / (2 * p.r_outer), err = 0;
    for (size_t k = 0; k < ne; k++) {
        double tau = (-half - p.phase0 + 2 * M_PI * k) / p.omega_c;
        /* invert tau(t) = t + (A/W)(1 - cos W t) by bisection (independent of the model's Newton)
         */
        double lo = 0, hi = 1;
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi);
            if (spall_housing_tau(&p, mid) < tau)
                lo = mid;
            else
                hi = mid;
        }
        err = fmax(err, fabs(te[k] - lo));
        printf("  entry %zu: predicted %.6f s, simulated %.6f s\n", k + 1, lo, te[k]);
    }
    CHECK_VALUE("fluct.entry_err", err, "s");
    CHECK_CLOSE_ABS("speed fluctuation: entries at tau^-1 of the constant-speed times (s)", 0.0,
                    err, 1.5 * dt);
    int fsh = out_index(&m, "f_shaft");
    size_t i = 12345;
    CHECK_CLOSE("instantaneous shaft speed f (1 + A sin W t) (Hz)",
                1797.0 / 60 * (1 + 0.08 * sin(2 * M_PI * 7.3 * r.t[i])), r.v[i * r.nch + fsh],
                1e-12);
    rec_free(&r);
    spall_model_destroy(&m);
}

static void test_slip(void)
{
    spall_bearing b;
    spall_housing_params p;
    defect_params(&b, &p);
    p.slip = 0.02;
    p.slip_seed = 11;
    /* offsets: uniform, standard deviation slip * 2 pi / Z (10^5 draws: +-0.5 %) */
    double s2 = 0;
    for (long k = 0; k < 100000; k++) {
        double e = spall_housing_slip_offset(&p, (int)(k % 9), k / 9);
        s2 += e * e;
    }
    CHECK_VALUE("slip.offset_std", sqrt(s2 / 1e5), "rad");
    CHECK_CLOSE("slip offsets: standard deviation slip 2 pi / Z (rad)", 0.02 * 2 * M_PI / 9,
                sqrt(s2 / 1e5), 0.01);
    spall_model m;
    spall_housing_create(&p, &b, &m);
    rec r;
    const double dt = 2e-6;
    run(&m, 0.6, dt, NULL, &r);
    /* all entries, any element, in time order */
    double *te = malloc(4096 * sizeof *te);
    size_t ne = 0;
    int q1 = out_index(&m, "Q1");
    for (size_t i = 1; i < r.n && ne < 4096; i++)
        for (int j = 0; j < p.z; j++)
            if (r.v[(i - 1) * r.nch + q1 + j] > 1.0 && r.v[i * r.nch + q1 + j] == 0.0)
                te[ne++] = r.t[i];
    double tbp = 1.0 / m.freqs.bpfo, mean = 0, var = 0;
    size_t ni = ne - 1;
    for (size_t k = 0; k < ni; k++)
        mean += (te[k + 1] - te[k]) / ni;
    for (size_t k = 0; k < ni; k++)
        var += pow(te[k + 1] - te[k] - mean, 2) / (ni - 1);
    printf("  %zu intervals: mean %.4f ms (T_bp %.4f ms), std/T_bp %.4f\n", ni, mean * 1e3,
           tbp * 1e3, sqrt(var) / tbp);
    CHECK_VALUE("slip.intervals", (double)ni, "");
    CHECK_VALUE("slip.mean_interval", mean, "s");
    CHECK_VALUE("slip.t_bp", tbp, "s");
    CHECK_VALUE("slip.std_rel", sqrt(var) / tbp, "");
    CHECK_CLOSE("slip: mean entry interval is the ball-pass period (s)", tbp, mean, 0.01);
    /* independent arrivals of std slip T_bp: intervals have std sqrt(2) slip T_bp; ~60
     * intervals (adjacent ones correlated) estimate it to about +-25 % */
    CHECK_CLOSE("slip: std of entry intervals / T_bp", sqrt(2.0) * 0.02, sqrt(var) / tbp, 0.3);
    /* reproducible: the same seed gives the same record */
    spall_model m2;
    spall_housing_create(&p, &b, &m2);
    rec r2;
    run(&m2, 0.6, dt, NULL, &r2);
    CHECK_TRUE("slip: the same seed gives the same record",
               r2.n == r.n && memcmp(r2.v, r.v, r2.n * r2.nch * sizeof *r.v) == 0, NULL);
    spall_model_destroy(&m2);
    rec_free(&r2);
    p.slip_seed = 12;
    spall_housing_create(&p, &b, &m2);
    run(&m2, 0.6, dt, NULL, &r2);
    CHECK_TRUE("slip: another seed gives another record",
               r2.n == r.n && memcmp(r2.v, r.v, r2.n * r2.nch * sizeof *r.v) != 0, NULL);
    free(te);
    rec_free(&r);
    rec_free(&r2);
    spall_model_destroy(&m);
    spall_model_destroy(&m2);
}

/* The finite-size drop in the 2-DOF model (seed 000 set, 6002 at 12000 rpm, 6 N): the
 * element's deflection is so small (delta_0 < 1 um) that the entry and impact are spaced by
 * almost the full W / (w_c R_o). */
static void test_rotor2dof_finite(void)
{
    spall_bearing b;
    spall_catalogue_find("6002", &b);
    spall_rotor2dof_params p;
    spall_rotor2dof_params_from_bearing(&b, RPM(12000.0), 0.0, 7.055e9, &p);
    const double W = 1e-3;
    p.element_forces = 1;
    p.phase0 = -0.3;
    p.n_defects = 1;
    p.defects[0].race = SPALL_SIDE_OUTER;
    spall_defect_geom_init(&p.defects[0].geom, spall_defect_profile_find("rectangular"),
                           SPALL_DROP_FINITE, W, INFINITY, 0.5 * p.d, p.r_outer, SPALL_SIDE_OUTER);
    spall_model m;
    spall_rotor2dof_create(&p, &m);
    /* start at the static equilibrium (quasi-static x under 6 N) */
    double y0[4] = {0, 0, 0, 0};
    {
        spall_quasistatic_input in;
        spall_quasistatic_result *qs = malloc(sizeof *qs);
        spall_quasistatic_init(&in, &b);
        in.fr = p.fr;
        in.k = p.K;
        in.n = p.n;
        in.clearance = p.clearance;
        in.phi1 = p.phase0;
        spall_quasistatic_solve(&b, &in, qs);
        y0[0] = qs->x;
        y0[1] = qs->y;
        free(qs);
    }
    rec r;
    const double dt = 2e-7;
    run(&m, 0.0022, dt, y0, &r);
    int q1 = out_index(&m, "Q1");
    double t_in = (0.3 - W / (2 * p.r_outer)) / p.omega_c;
    size_t i_in = (size_t)(t_in / dt) - 5;
    double Q0 = r.v[i_in * r.nch + q1], t_down = NAN, t_up = NAN;
    for (size_t i = i_in; i < r.n; i++) {
        double q = r.v[i * r.nch + q1];
        if (isnan(t_down) && q < 0.5 * Q0) t_down = r.t[i];
        if (!isnan(t_down) && isnan(t_up) && r.t[i] > t_down + 0.02e-3 && q > 0.5 * Q0)
            t_up = r.t[i];
    }
    double d0 = pow(Q0 / p.K, 1.0 / p.n), rb = 0.5 * p.d, dh = d0 * (1.0 - pow(2.0, -2.0 / 3.0));
    double s_half = sqrt(rb * rb - (rb - dh) * (rb - dh)), v = p.omega_c * p.r_outer;
    printf("  rotor2dof: Q0 = %.3f N, delta0 = %.3f um, W/v = %.5f ms, (W - 2 s_1/2)/v = %.5f ms, "
           "simulated %.5f ms\n",
           Q0, d0 * 1e6, W / v * 1e3, (W - 2 * s_half) / v * 1e3, (t_up - t_down) * 1e3);
    CHECK_VALUE("r2dof.q0", Q0, "N");
    CHECK_VALUE("r2dof.delta0", d0, "m");
    CHECK_VALUE("r2dof.w_over_v", W / v, "s");
    CHECK_VALUE("r2dof.predicted", (W - 2 * s_half) / v, "s");
    CHECK_VALUE("r2dof.spacing", t_up - t_down, "s");
    CHECK_CLOSE("rotor2dof finite-size: entry-to-impact spacing vs (W - 2 s_1/2)/v (s)",
                (W - 2 * s_half) / v, t_up - t_down, 0.05);
    rec_free(&r);
    spall_model_destroy(&m);
}

/* Seed 003 (Niu et al. 2014): the impact force is a non-linear function of the defect width
 * (it rises, then falls; 1.0 and 3.0 mm give about the same force). Here: the peak element
 * load after the defect centre, and the largest |a_housing| then, for W = 0.25 to 3 mm
 * (6205, 1797 rpm, 500 N). */
static double impact_force(double W, double *amax)
{
    spall_bearing b;
    spall_housing_params p;
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    p.element_forces = 1;
    p.phase0 = -0.5;
    p.n_defects = 1;
    p.defects[0].race = SPALL_SIDE_OUTER;
    spall_defect_geom_init(&p.defects[0].geom, spall_defect_profile_find("rectangular"), SPALL_DROP_FINITE, W,
                           INFINITY, 0.5 * p.d, p.r_outer, SPALL_SIDE_OUTER);
    spall_model m;
    spall_housing_create(&p, &b, &m);
    rec r;
    double tc = 0.5 / p.omega_c; /* element 1 at the defect centre */
    run(&m, tc + W / (p.omega_c * p.r_outer) + 1e-3, 1e-6, NULL, &r);
    int q1 = out_index(&m, "Q1"), ah = out_index(&m, "a_housing");
    double qmax = 0;
    *amax = 0;
    for (size_t i = 0; i < r.n; i++)
        if (r.t[i] > tc) {
            qmax = fmax(qmax, r.v[i * r.nch + q1]);
            *amax = fmax(*amax, fabs(r.v[i * r.nch + ah]));
        }
    rec_free(&r);
    spall_model_destroy(&m);
    return qmax;
}

static void test_impact_vs_width(void)
{
    double q[12], a[12];
    for (int k = 0; k < 12; k++) {
        double w_mm = 0.25 * (k + 1);
        q[k] = impact_force(w_mm * 1e-3, &a[k]);
        printf("  impact force: W = %.2f mm %.1f N, max |a_housing| %.1f m/s^2\n", w_mm, q[k], a[k]);
        char key[32];
        snprintf(key, sizeof key, "width.q%03d", (int)lround(100 * w_mm));
        CHECK_VALUE(key, q[k], "N");
        snprintf(key, sizeof key, "width.a%03d", (int)lround(100 * w_mm));
        CHECK_VALUE(key, a[k], "m/s^2");
    }
    /* W = 0.75, 1.0, 1.5 mm are entries 2, 3, 5 */
    CHECK_TRUE("impact force is not monotonic in the defect width (seed 003 Fig. 14): F(0.75) > F(1.0) < F(1.5)",
               q[2] > q[3] && q[3] < q[5], NULL);
}

int main(void)
{
    test_impact_vs_width();
    test_two_impulses();
    test_rotor2dof_finite();
    test_speed_fluctuation();
    test_slip();
    return check_summary();
}
