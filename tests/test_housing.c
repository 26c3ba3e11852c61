/* The housing model (housing.h): modes, pedestal trend, case binding (defect dynamics:
 * test_housing_impulses.c).
 *  1. the undamped modes of the linearised model (quasi-static equilibrium, M C K, GSL
 *     gensymmv) match the peaks of the simulated healthy impulse response;
 *     and, at 1797 rpm, the humps of the healthy acceleration PSD;
 *  2. the pedestal mode against seed 003 Table 3 (380.4 / 593.1 / 1038 Hz at k_p = 5e6 /
 *     15e6 / 5e7 N/m; Niu et al. 2014);
 *  3. parameter checks and the [housing] case binding. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/case.h"
#include "spall/housing.h"
#include "spall/sensor.h"
#include "spall/setup.h"
#include "spall/signal.h"
#include "spall/sim.h"

#include "housing_test_util.h"

/* the x (load-direction) pedestal mode: the lower of the two lowest modes with most of its
 * shape in x */
static double pedestal_x(const spall_housing_modes *o)
{
    for (int k = 0; k < 2; k++)
        if (fabs(o->shape[k][0]) + fabs(o->shape[k][2]) >
            fabs(o->shape[k][1]) + fabs(o->shape[k][3]))
            return o->freq[k];
    return NAN;
}

/* Peak of |FFT| of channel ch in [f_lo, f_hi], refined by a parabola through log amplitudes. */
static double spectral_peak(const rec *r, int ch, double dt, double f_lo, double f_hi)
{
    size_t n = spall_fft_good_size(r->n);
    while (n > r->n)
        n = spall_fft_good_size(n - 1);
    double *x = malloc(n * sizeof *x), mean = 0;
    for (size_t i = 0; i < n; i++)
        mean += r->v[i * r->nch + ch] / (double)n;
    for (size_t i = 0; i < n; i++)
        x[i] = r->v[i * r->nch + ch] - mean;
    spall_spectrum *s = NULL;
    spall_spectrum_create(n, "hann", &s);
    size_t nb = spall_spectrum_bins(s);
    double *a = malloc(nb * sizeof *a);
    spall_spectrum_amplitude(s, x, a);
    double df = 1.0 / (n * dt), best = -1;
    size_t kb = 0;
    for (size_t k = 1; k + 1 < nb; k++) {
        double f = k * df;
        if (f < f_lo || f > f_hi) continue;
        if (a[k] > best) {
            best = a[k];
            kb = k;
        }
    }
    double fpk = kb * df;
    if (kb > 0 && a[kb - 1] > 0 && a[kb + 1] > 0) {
        double l = log(a[kb - 1]), c = log(a[kb]), rr = log(a[kb + 1]);
        fpk = (kb + 0.5 * (l - rr) / (l - 2 * c + rr)) * df;
    }
    free(a);
    free(x);
    spall_spectrum_free(s);
    return fpk;
}

static void test_modes(void)
{
    /* 6205 (CWRU), 500 N, shaft at rest: a velocity kick about the static equilibrium; the
     * free decay's spectrum in each channel peaks at the linearised modes */
    spall_bearing b;
    spall_housing_params p;
    base_params("6205-2rs-jem", 0.0, 500.0, &b, &p);
    spall_housing_modes mo;
    CHECK_INT("modes computed", SPALL_OK, spall_housing_modes_compute(&p, &b, &mo));
    printf("  modes (Hz): %.1f %.1f %.1f %.1f %.1f; loaded elements %d\n", mo.freq[0], mo.freq[1],
           mo.freq[2], mo.freq[3], mo.freq[4], mo.n_loaded);
    spall_model m;
    CHECK_INT("model created", SPALL_OK, spall_housing_create(&p, &b, &m));
    double y0[10];
    m.type->initial_state(&m, y0);
    /* the initial state is the static equilibrium: the pedestal carries F_r on k_p */
    CHECK_CLOSE("static pedestal deflection F_r / k_p (m)", 500.0 / 15e6, y0[2], 1e-9);
    /* velocity kick: small against the static deflection (~1e-5 m at ~3 kHz) */
    const double kick[5] = {0.004, 0.003, -0.002, -0.0025, 0.006};
    for (int i = 0; i < 5; i++)
        y0[5 + i] += kick[i];
    rec r;
    const double dt = 1.0 / 200000.0;
    run(&m, 0.4, dt, y0, &r);
    int ch_x = out_index(&m, "axs"), ch_y = out_index(&m, "ays"), ch_s = out_index(&m, "a_sensor");
    int ch_px = out_index(&m, "axp"), ch_py = out_index(&m, "ayp");
    for (int k = 0; k < 5; k++) {
        double f = mo.freq[k];
        int xdir = fabs(mo.shape[k][0]) + fabs(mo.shape[k][2]) + fabs(mo.shape[k][4]) >
                   fabs(mo.shape[k][1]) + fabs(mo.shape[k][3]);
        int dom = mo.dominant[k];
        int ch = dom == 4 ? ch_s : xdir ? (dom == 0 ? ch_x : ch_px) : (dom == 1 ? ch_y : ch_py);
        /* search +-8 %: the x and y families are decoupled (k_c,xy = 0), so the nearest
         * other peak in the same channel is further away */
        double fp = spectral_peak(&r, ch, dt, 0.92 * f, 1.08 * f);
        char what[96];
        snprintf(what, sizeof what, "mode %d (%s, %s): simulated peak vs linearised (Hz)", k + 1,
                 xdir ? "x" : "y",
                 dom == 4  ? "sensor"
                 : dom < 2 ? "shaft"
                           : "pedestal");
        /* resolution 2.5 Hz (0.4 s) refined by the parabola; damping 5 % moves a peak of
         * the acceleration response by < 0.3 % */
        CHECK_CLOSE(what, f, fp, 0.01);
        char key[32];
        snprintf(key, sizeof key, "modes.lin%d", k + 1);
        CHECK_VALUE(key, f, "Hz");
        snprintf(key, sizeof key, "modes.sim%d", k + 1);
        CHECK_VALUE(key, fp, "Hz");
    }
    rec_free(&r);
    spall_model_destroy(&m);
}

/* At the operating speed (1797 rpm, 1 % slip, healthy): the Welch PSD (4096-sample Hann
 * segments, 48.8 Hz bins: they average over the slip-smeared BPFO lines) of the housing and
 * sensor accelerations along the load peaks at the three load-direction modes. The y
 * family is barely excited (the load is along x) and shows only the BPFO lines. */
static void test_modes_at_speed(void)
{
    spall_bearing b;
    spall_housing_params p;
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    p.slip = 0.01;
    spall_housing_modes mo;
    spall_housing_modes_compute(&p, &b, &mo);
    spall_model m;
    spall_housing_create(&p, &b, &m);
    rec r;
    const double fs = 200000.0;
    run(&m, 1.0, 1.0 / fs, NULL, &r);
    const size_t nseg = 4096;
    spall_welch *w = NULL;
    spall_welch_create(nseg, 0.5, "hann", &w);
    size_t nb = spall_welch_bins(w), ns = 0;
    double *psd = malloc(nb * sizeof *psd), *x = malloc(r.n * sizeof *x);
    const char *chans[2] = {"axp", "a_sensor"};
    for (int c = 0; c < 2; c++) {
        int ch = out_index(&m, chans[c]);
        for (size_t i = 0; i < r.n; i++)
            x[i] = r.v[i * r.nch + ch];
        spall_welch_psd(w, x, r.n, fs, psd, &ns);
        for (int k = 0; k < 5; k++) {
            int xdir = fabs(mo.shape[k][0]) + fabs(mo.shape[k][2]) + fabs(mo.shape[k][4]) >
                       fabs(mo.shape[k][1]) + fabs(mo.shape[k][3]);
            if (!xdir) continue;
            double f = mo.freq[k], best = 0, fb = 0;
            for (size_t i = 1; i < nb; i++) {
                double fi = i * fs / nseg;
                if (fi < 0.85 * f || fi > 1.15 * f) continue;
                if (psd[i] > best) {
                    best = psd[i];
                    fb = fi;
                }
            }
            char what[128];
            snprintf(what, sizeof what, "1797 rpm, %s: PSD peak near x mode %d vs linearised (Hz)",
                     chans[c], k + 1);
            /* 2 %: the bin is 48.8 Hz, and the varying compliance moves the modes by ~1 % */
            CHECK_CLOSE(what, f, fb, 0.02);
            char key[48];
            snprintf(key, sizeof key, "speed.%s.mode%d", chans[c], k + 1);
            CHECK_VALUE(key, fb, "Hz");
        }
    }
    free(psd);
    free(x);
    spall_welch_free(w);
    rec_free(&r);
    spall_model_destroy(&m);
}

static void test_pedestal_trend(void)
{
    /* seed 003: H7018C, F_r = 1000 N; the model is radial only (no F_a = 5000 N) */
    static const double kp[3] = {5e6, 15e6, 5e7}, fel[3] = {380.4, 593.1, 1038.0};
    /* tolerances: by construction at 15e6 (m_p was fitted there); the model's trend is a
     * 2-mass chain, which the seed's table follows to about 3 % at most (Niu et al. 2014);
     * the deviations got are claims hs-test-pedestal-f*-dev (validation/claims.toml) */
    static const double tol[3] = {0.12, 0.005, 0.05};
    double f[3];
    for (int i = 0; i < 3; i++) {
        spall_bearing b;
        spall_housing_params p;
        base_params("h7018c", 6000.0, 1000.0, &b, &p);
        p.kp_x = p.kp_y = kp[i];
        spall_housing_modes mo;
        spall_housing_modes_compute(&p, &b, &mo);
        f[i] = pedestal_x(&mo);
        char what[96];
        snprintf(what, sizeof what, "pedestal mode at k_p = %g N/m vs seed 003 Table 3 (Hz)",
                 kp[i]);
        CHECK_CLOSE(what, fel[i], f[i], tol[i]);
        char key[32];
        snprintf(key, sizeof key, "pedestal.f%d", i + 1);
        CHECK_VALUE(key, f[i], "Hz");
        if (i == 1) {
            CHECK_VALUE("pedestal.contact1", mo.freq[2], "Hz");
            CHECK_VALUE("pedestal.contact2", mo.freq[3], "Hz");
            CHECK_VALUE("pedestal.contact3", mo.freq[4], "Hz");
        }
        if (i == 1)
            printf("  contact-dominated modes at 15e6: %.0f %.0f %.0f Hz (seed 003 f_eh 5636 Hz "
                   "with F_a = 5000 N)\n",
                   mo.freq[2], mo.freq[3], mo.freq[4]);
    }
    CHECK_TRUE("pedestal mode rises with k_p (seed 003 Table 3 trend)", f[0] < f[1] && f[1] < f[2],
               NULL);
    /* slower than sqrt(k_p) at the stiff end, as in the seed (1038/593.1 = 1.750 < sqrt(10/3)
     * = 1.826) */
    CHECK_TRUE("f(5e7)/f(15e6) below the pure-spring sqrt(10/3)", f[2] / f[1] < sqrt(50.0 / 15.0),
               NULL);
}

static void test_errors(void)
{
    spall_bearing b;
    spall_housing_params p;
    spall_model m;
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    p.speed_amp = 0.6;
    CHECK_INT("speed fluctuation amplitude 0.6 is out of range", SPALL_ERANGE,
              spall_housing_create(&p, &b, &m));
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    p.mp = 0;
    CHECK_INT("pedestal mass 0 is out of range", SPALL_ERANGE, spall_housing_create(&p, &b, &m));
    base_params("6205-2rs-jem", 1797.0, 500.0, &b, &p);
    p.slip = -0.01;
    CHECK_INT("negative slip is out of range", SPALL_ERANGE, spall_housing_create(&p, &b, &m));
}

/* [housing] keys reach the model (static state: x_p = F_r / k_p,x) and bad combinations are
 * reported. */
static void test_case_binding(void)
{
    static const char text[] =
        "[bearing]\nname = 6205-2rs-jem\n[rotor]\nmodel = housing\nmass = 0.7 kg\n"
        "[operating]\nspeed = 1797 rpm\nradial_load = 700 N\n"
        "[housing]\npedestal_stiffness_x = 2.385e7 N/m\nsensor_frequency = 6.1 kHz\n"
        "[solver]\nintegrator = dopri5\nduration = 0.1 s\ntransient = 0.01 s\n";
    spall_case *c = calloc(1, sizeof *c);
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    spall_status st = spall_case_parse_string(c, text, "<housing test>");
    if (!st) st = spall_case_validate(c);
    if (!st) st = spall_setup_bearing(c, &b);
    if (!st) st = spall_setup_model(c, &b, &m);
    if (st) printf("  %s\n", spall_last_error());
    CHECK_INT("case with [housing] builds the housing model", SPALL_OK, st);
    if (!st) {
        double y[10];
        m.type->initial_state(&m, y);
        CHECK_CLOSE("static pedestal deflection from the case: F_r / k_p,x (m)", 700.0 / 2.385e7,
                    y[2], 1e-9);
        CHECK_INT("analysis output is the sensor acceleration", 10, (long)m.analysis_output);
        CHECK_CONTAINS("analysis output name", m.outputs[m.analysis_output].name, "a_sensor");
    }
    spall_model_destroy(&m);
    st = spall_case_set(c, "rotor.friction", "0.01", "--set");
    if (!st) st = spall_setup_model(c, &b, &m);
    CHECK_INT("rotor.friction with the housing model is an error", SPALL_EINVAL, st);
    spall_case_set(c, "rotor.friction", "", "--set");
    spall_case_set(c, "housing.noise_snr", "10", "--set");
    spall_case_set(c, "housing.noise_rms", "3 m/s^2", "--set");
    spall_sensor_opts so;
    CHECK_INT("noise_snr and noise_rms together are an error", SPALL_EINVAL,
              spall_sensor_opts_from_case(c, &so));
    spall_case_set(c, "housing.noise_rms", "", "--set");
    spall_case_set(c, "rotor.model", "rotor2dof", "--set");
    st = spall_setup_model(c, &b, &m);
    CHECK_INT("[housing] keys with rotor2dof are an error", SPALL_EINVAL, st);
    CHECK_CONTAINS("the message names the key", spall_last_error(), "housing.pedestal_stiffness_x");
    spall_model_destroy(&m);
    free(c);
}

int main(void)
{
    test_case_binding();
    test_modes();
    test_modes_at_speed();
    test_pedestal_trend();
    test_errors();
    return check_summary();
}
