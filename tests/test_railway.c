/* Tests of the railway pieces (seed 002): German track spectra and their synthesis
 * (values computed here after Zhai), wheel flats, the double-row TRB law of Ma et al. 2022
 * against closed forms, an energy (virtual-work) check and the quasi-static solver. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/quasistatic.h"
#include "spall/railway.h"
#include "spall/case.h"
#include "spall/setup.h"

static void test_psd(void)
{
    /* PSD point values computed here (after Zhai) [V] */
    static const struct {
        int level;
        double w, v[4];
    } pts[] = {
        {SPALL_TRACK_GERMAN_HIGH, 0.1, {1.02102e-4, 5.79050e-5, 8.99281e-6, 4.83364e-7}},
        {SPALL_TRACK_GERMAN_HIGH, 1.0, {4.36944e-7, 2.47804e-7, 6.51754e-7, 3.50318e-8}},
        {SPALL_TRACK_GERMAN_LOW, 0.1, {3.81180e-5, 2.00328e-5, 3.35732e-6, 2.49176e-7}},
        {SPALL_TRACK_GERMAN_LOW, 1.0, {1.63126e-7, 8.57301e-8, 2.43322e-7, 1.80590e-8}},
    };
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++)
        for (int c = 0; c < 4; c++) CHECK_CLOSE("PSD point (computed here)", pts[i].v[c], spall_track_psd(pts[i].level, c, pts[i].w), 2e-5);
    /* band RMS computed here (1-80 m) */
    static const struct {
        int level;
        double lmin, lmax, s[4];
    } bands[] = {
        {SPALL_TRACK_GERMAN_LOW, 1, 80, {2.074e-3, 1.504e-3, 1.1725e-3, 0.319e-3}},
        {SPALL_TRACK_GERMAN_HIGH, 1, 80, {3.394e-3, 2.556e-3, 1.9190e-3, 0.445e-3}},
        {SPALL_TRACK_GERMAN_HIGH, 1, 120, {4.206e-3, 3.167e-3, 1.9783e-3, 0.459e-3}},
        {SPALL_TRACK_GERMAN_HIGH, 2, 200, {5.332e-3, 4.015e-3, 2.0167e-3, 0.468e-3}},
    };
    for (size_t i = 0; i < sizeof bands / sizeof bands[0]; i++)
        for (int c = 0; c < 4; c++) {
            double var = 0;
            CHECK_INT("band variance status", SPALL_OK, spall_track_band_variance(bands[i].level, c, bands[i].lmin, bands[i].lmax, &var));
            CHECK_CLOSE("band RMS (computed here)", bands[i].s[c], sqrt(var), 1.5e-3);
        }
}

static double mean_sq(const double *z, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) s += z[i] * z[i];
    return s / (double)n;
}

static void test_synthesis(void)
{
    /* computed here: IFFT, N = 2^18, dx = 0.25 m: mean(z^2) = sum S dOmega = 1.15167e-5 */
    spall_track_opts o = spall_track_opts_default();
    o.dx = 0.25;
    o.length = 65536.0; /* 2^18 points */
    spall_track *t = NULL;
    CHECK_INT("FFT track", SPALL_OK, spall_track_create(&o, &t));
    if (t) {
        CHECK_INT("FFT points 2^18", 262144, (long)t->n);
        CHECK_CLOSE("FFT: mean square = sum S dOmega (Parseval)", t->target_var[0], mean_sq(t->ch[0], t->n), 1e-10);
        CHECK_CLOSE("FFT: sum S dOmega (computed here)", 1.15167e-5, t->target_var[0], 1e-4);
        double var = 0;
        for (int c = 0; c < 4; c++) {
            spall_track_band_variance(o.level, c, 1, 80, &var);
            CHECK_CLOSE("FFT: sample RMS vs spectrum RMS (1 %)", sqrt(var), sqrt(mean_sq(t->ch[c], t->n)), 0.01);
        }
        /* reproducible: same seed, same track */
        spall_track *t2 = NULL;
        spall_track_create(&o, &t2);
        CHECK_TRUE("FFT: same seed, same samples", t2 && t2->ch[0][12345] == t->ch[0][12345] && t2->ch[3][777] == t->ch[3][777], NULL);
        spall_track_free(t2);
        double r[4];
        spall_track_rails(t, 1000.0, r);
        double zc = spall_track_eval(t, SPALL_TRACK_CROSSLEVEL, 1000.0, NULL);
        CHECK_CLOSE_ABS("rails: z_L - z_R = 2 b theta_c", 2 * 0.75 * zc, r[0] - r[1], 1e-15);
    }
    spall_track_free(t);
    /* cosine sum, computed here: N = 4000, 20 km record; sample 1.1554e-5 vs 1.1521e-5 */
    o.method = SPALL_TRACK_COSINE;
    o.length = 20000.0;
    o.channels = 1u << SPALL_TRACK_VERTICAL; /* the test vector is the vertical profile */
    o.n_terms = 4000;
    CHECK_INT("cosine track", SPALL_OK, spall_track_create(&o, &t));
    if (t) {
        CHECK_CLOSE("cosine: target sum S dOmega vs band variance", 1.1521e-5, t->target_var[0], 2e-3);
        CHECK_CLOSE("cosine: sample mean square vs target (1 %)", t->target_var[0], mean_sq(t->ch[0], t->n), 0.01);
        CHECK_CLOSE_ABS("cosine: channels not asked for are zero", 0.0, mean_sq(t->ch[1], t->n), 0.0);
    }
    spall_track_free(t);
    o.dx = -1;
    CHECK_INT("bad dx rejected", SPALL_ERANGE, spall_track_create(&o, &t));
}

static void test_flats(void)
{
    /* wheel flats (Ma et al. 2022 eqs. 41-43), values computed here, R = 0.46 m, d = 0.1 mm */
    const double R = 0.46, d = 0.1e-3, L0 = spall_flat_new_length(R, d);
    CHECK_CLOSE("new flat chord L0 (exact)", 19.1823e-3, L0, 2e-5);
    CHECK_CLOSE("old flat L1 = pi sqrt(2 R d)", 30.13e-3, spall_flat_old_min_length(R, d), 2e-4);
    CHECK_CLOSE("new flat drop at L0/4", 0.0250e-3, spall_flat_new_drop(R, d, 0.25 * L0), 1e-3);
    CHECK_CLOSE("new flat drop at L0/2 = d", d, spall_flat_new_drop(R, d, 0.5 * L0), 1e-9);
    CHECK_CLOSE_ABS("new flat: no drop outside", 0.0, spall_flat_new_drop(R, d, 1.01 * L0), 0);
    CHECK_CLOSE("old flat at L/4: d/2", 0.05e-3, spall_flat_old_drop(d, 90e-3, 22.5e-3), 1e-12);
    CHECK_CLOSE("old flat centre: d", d, spall_flat_old_drop(d, 90e-3, 0.0), 1e-12);
    CHECK_CLOSE("90 mm flat at 300 km/h lasts 1.08 ms", 1.08e-3, 90e-3 / (300 / 3.6), 1e-3);
}

/* Energy of the rows: U = sum k_ne delta_n^(19/9) / (19/9); force on the inner ring = -grad U */
static double energy(const spall_trb *t, double dx, double dy, double dz, double phi)
{
    double q[64], f[3], U = 0;
    spall_trb_forces(t, dx, dy, dz, phi, NULL, q, f);
    for (int j = 0; j < 2 * t->z; j++)
        if (q[j] > 0) {
            double dn = pow(q[j] / t->k_ne, 0.9);
            U += q[j] * dn * 9.0 / 19.0;
        }
    return U;
}

static void test_trb(void)
{
    spall_bearing b;
    if (spall_catalogue_find("s2-trb", &b)) {
        CHECK_TRUE("catalogue s2-trb", 0, NULL);
        return;
    }
    spall_trb t;
    CHECK_INT("trb from s2-trb", SPALL_OK, spall_trb_from_bearing(&b, &t));
    CHECK_CLOSE("c_i (Ma et al. 2022 angles, computed here)", 1.10978, t.c_i, 1e-5);
    CHECK_CLOSE("c_f corrected, positive (after Harris & Kotzalas 2006)", 0.119, t.c_f, 5e-3);
    CHECK_CLOSE("K_ne (Ma et al. 2022 angles, computed here)", 2.24785e9, t.k_ne, 1e-5);
    /* roller equilibrium in the axial plane (seed 002 eq. 34 with the corrected c_f): the
     * outer, inner and flange forces sum to zero; seed 002's printed c_f leaves a residual */
    double ao = t.alpha_o, ai = t.alpha_i, af = t.alpha_f;
    CHECK_CLOSE_ABS("roller radial balance, corrected c_f", 0.0, -cos(ao) + t.c_i * cos(ai) - t.c_f * cos(af), 1e-15);
    CHECK_CLOSE_ABS("roller axial balance, corrected c_f", 0.0, -sin(ao) + t.c_i * sin(ai) + t.c_f * sin(af), 1e-15);
    double cf_print = sin(ao - af) / sin(ai + af);
    CHECK_CLOSE("seed 002's printed c_f (-0.190)", -0.190, cf_print, 5e-3);
    CHECK_TRUE("printed c_f breaks the roller balance", fabs(-cos(ao) + t.c_i * cos(ai) - cf_print * cos(af)) > 0.1, NULL);
    CHECK_CLOSE("H_max roller sag, L = 1 mm (computed here)", 9.437e-6, spall_trb_hmax(&t, 1e-3), 1e-3);
    CHECK_CLOSE("derived roller release, inner race (computed here)", 11.011e-6, spall_trb_roller_release(&t, 1e-3, 1, SPALL_RELEASE_DERIVED, 0), 1e-3);
    CHECK_CLOSE("derived roller release, outer race (computed here)", 8.253e-6, spall_trb_roller_release(&t, 1e-3, 0, SPALL_RELEASE_DERIVED, 0), 1e-3);
    CHECK_CLOSE("seed 002 ring sag, 130 mm (computed here)", 1.923e-6, spall_trb_roller_release(&t, 1e-3, 1, SPALL_RELEASE_RING, 0.130), 1e-3);
    CHECK_CLOSE("seed 002 ring sag, 240 mm (computed here)", 1.042e-6, spall_trb_roller_release(&t, 1e-3, 0, SPALL_RELEASE_RING, 0.240), 1e-3);
    CHECK_CLOSE("raceway radius inner (d_m - D cos a)/2", 79.45e-3, t.r_in, 2e-4);
    CHECK_CLOSE("raceway radius outer", 105.55e-3, t.r_out, 2e-4);
    /* single roller: Q_o = 10 kN needs delta_n = 15.25 um (Ma et al. 2022, corrected) */
    double dn = 15.25e-6, f[3], q[34];
    spall_trb_forces(&t, 0, 0, dn / cos(t.alpha_o) + t.clearance, 0.0, NULL, q, f);
    CHECK_CLOSE("Q_o at delta_n = 15.25 um (Ma et al. 2022, corrected)", 10e3, q[0], 2e-3);
    /* virtual work: f = -grad U (finite differences, an independent computation) */
    double x = 3.1e-6, y = 4.7e-6, z = 61.3e-6, h = 1e-10, phi = 0.1234;
    spall_trb_forces(&t, x, y, z, phi, NULL, NULL, f);
    double gx = (energy(&t, x + h, y, z, phi) - energy(&t, x - h, y, z, phi)) / (2 * h);
    double gy = (energy(&t, x, y + h, z, phi) - energy(&t, x, y - h, z, phi)) / (2 * h);
    double gz = (energy(&t, x, y, z + h, phi) - energy(&t, x, y, z - h, phi)) / (2 * h);
    CHECK_CLOSE("virtual work F_x = -dU/dx", -gx, f[0], 1e-5);
    CHECK_CLOSE("virtual work F_y = -dU/dy", -gy, f[1], 1e-5);
    CHECK_CLOSE("virtual work F_z = -dU/dz", -gz, f[2], 1e-5);
    /* static distribution against the quasi-static solver (Ma et al. 2022 row law) */
    double sy = 0, sz = 0;
    const double fr = 48.7e3, fa = 6.3e3;
    CHECK_INT("trb static", SPALL_OK, spall_trb_static(&t, fr, fa, 0.0, &sy, &sz));
    spall_quasistatic_input in;
    spall_quasistatic_result r;
    spall_quasistatic_init(&in, &b);
    in.fr = fr;
    in.fa = fa;
    CHECK_INT("quasistatic s2-trb", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    double qs[34];
    spall_trb_forces(&t, 0, sy, sz, 0.0, NULL, qs, f);
    double qmax = 0;
    for (int j = 0; j < 34; j++) qmax = fmax(qmax, qs[j]);
    CHECK_CLOSE("radial displacement vs quasistatic", hypot(r.x, r.y), sz, 1e-6);
    CHECK_CLOSE("axial displacement vs quasistatic", fabs(r.z), fabs(sy), 1e-6);
    CHECK_CLOSE("largest roller load vs quasistatic", r.q_max, qmax, 1e-6);
    CHECK_CLOSE("radial balance", fr, -f[2], 1e-9);
    CHECK_CLOSE("axial balance", fa, -f[1], 1e-9);
    int rows_differ = 0;
    for (int j = 0; j < 17; j++) rows_differ |= qs[j] > 1.01 * qs[17 + j];
    CHECK_TRUE("axial load: row 1 carries more than row 2", rows_differ, NULL);
}

static void test_case(void)
{
    static const char text[] = "[bearing]\nname = s2-trb\n[rotor]\nmodel = trb-vehicle\n"
                               "[operating]\ntrain_speed = 200 km/h\nwheel_radius = 0.46 m\n"
                               "[defect]\nrace = inner\nwidth = 1 mm\ndepth = 1 mm\nangle = 90 deg\n"
                               "[solver]\nstep = 10 us\nduration = 0.1 s\ntransient = 0 s\n";
    spall_case c;
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    CHECK_INT("parse trb-vehicle case", SPALL_OK, spall_case_parse_string(&c, text, "<test>"));
    CHECK_INT("bearing", SPALL_OK, spall_setup_bearing(&c, &b));
    CHECK_INT("model from case", SPALL_OK, spall_setup_model(&c, &b, &m));
    if (m.type) {
        /* seed 002 Table 2 through the model (R = 0.46 m, derived here) */
        CHECK_CLOSE("model ARF 19.2216 Hz", 19.2216, m.freqs.shaft, 5e-6);
        CHECK_CLOSE("model FCFO 140.336 Hz", 140.336, m.freqs.bpfo, 5e-6);
        CHECK_CLOSE("model FCFI 186.432 Hz", 186.432, m.freqs.bpfi, 5e-6);
        CHECK_CLOSE("model CRF 8.255 Hz", 8.255, m.freqs.ftf, 1e-4);
        CHECK_CLOSE("model 2 BSF 131.518 Hz", 131.518, m.freqs.bsf2, 5e-6);
        CHECK_INT("state size 138", 138, (long)m.n_state);
        double y[138], out[64];
        m.type->initial_state(&m, y);
        CHECK_INT("outputs at t = 0", 0, m.type->outputs(&m, 0.0, y, out));
        /* the zero state is the static equilibrium: wheel load (m_c/8 + m_b/4 + m_box + m_w/2) g
         * plus the inner ring and rollers (m_in + m_roll) g shared by the roll-moment balance
         * (journal at 1.05 m, wheel at 0.7465 m) */
        double extra = (10 + 2 * 17 * M_PI / 4 * 26.5e-3 * 26.5e-3 * 45e-3 * 7850) * 9.81;
        double n0 = (37200 / 8.0 + 2700 / 4.0 + 70 + 1935 / 2.0) * 9.81 + 0.5 * extra * (1.0 + 1.05 / 0.7465);
        CHECK_CLOSE("static wheel load at the zero state", n0, out[16], 1e-9);
        CHECK_CLOSE("bearing carries the box load", (37200 / 8.0 + 2700 / 4.0 + 70) * 9.81, -out[9], 1e-6);
    }
    spall_model_destroy(&m);
    /* the zero state is the static equilibrium: every acceleration vanishes (rigid and
     * flexible track; gravity against the preloaded springs, the bearing at its static offset) */
    for (int flex = 0; flex < 2; flex++) {
        CHECK_INT("track.flexible", SPALL_OK, spall_case_set(&c, "track.flexible", flex ? "true" : "false", "--set"));
        memset(&m, 0, sizeof m);
        if (spall_setup_model(&c, &b, &m)) {
            CHECK_TRUE("model (flexible track)", 0, NULL);
            continue;
        }
        double y[138], dy[138], amax = 0;
        m.type->initial_state(&m, y);
        m.ode.rhs(0.0, y, dy, m.ode.ctx);
        for (size_t i = m.n_state / 2; i < m.n_state; i++) amax = fmax(amax, fabs(dy[i]));
        CHECK_CLOSE_ABS(flex ? "static equilibrium, flexible track: max |q''|" : "static equilibrium, rigid track: max |q''|", 0.0, amax, 1e-6);
        spall_model_destroy(&m);
    }
    CHECK_INT("rotor.mass rejected", SPALL_OK, spall_case_set(&c, "rotor.mass", "3 kg", "--set"));
    CHECK_INT("unused key is an error", SPALL_EINVAL, spall_setup_model(&c, &b, &m));
    spall_model_destroy(&m);
}

int main(void)
{
    test_case();
    test_psd();
    test_synthesis();
    test_flats();
    test_trb();
    return check_summary();
}
