/* Seed 002 section 7: an old wheel flat (0.1 mm deep, 90 mm long) with an outer-race defect.
 * The paper: at high speed the flat (axle frequency f_s and harmonics) dominates the
 * low-frequency band (0-600 Hz) of the inner-ring vertical acceleration; the bearing's fault
 * line FCFO stays visible laterally and dominates at lower speed. Lines by a direct DFT
 * (raw signal, Hann window). Also: a new flat and seed 002's ring-sag roller release run. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/railway.h"
#include "spall/sim.h"

typedef struct {
    double *x, *y;
    size_t n, cap, chan;
} rec;

static spall_status sink_fn(void *u, double t, const double *out, size_t n)
{
    (void)t;
    (void)n;
    rec *r = (rec *)u;
    if (r->n < r->cap) {
        r->x[r->n] = out[r->chan];
        r->y[r->n++] = out[r->chan + 1];
    }
    return SPALL_OK;
}

static double fs_out = 20000.0;

/* Run p for t_end (transient t_tr) and record output chan. */
static int run(spall_railway_params *p, double t_end, double t_tr, size_t chan, rec *r)
{
    spall_model m;
    if (spall_railway_create(p, &m)) return -1;
    spall_sim_opts o = spall_sim_opts_default();
    o.integrator = "rk4";
    o.iopts.h = 1e-5;
    o.t_end = t_end;
    o.t_transient = t_tr;
    o.dt_out = 1.0 / fs_out;
    r->cap = (size_t)((t_end - t_tr) * fs_out) + 4;
    r->x = calloc(r->cap, sizeof(double));
    r->y = calloc(r->cap, sizeof(double));
    r->n = 0;
    r->chan = chan;
    spall_sim_sink s = {sink_fn, r, NULL};
    spall_sim_result res;
    memset(&res, 0, sizeof res);
    spall_status st = spall_sim_run(&m, &o, &s, &res);
    spall_sim_result_free(&res);
    spall_model_destroy(&m);
    return st ? -1 : 0;
}

/* Amplitude of the line at f of x (direct DFT, Hann window). */
static double line(const double *x, size_t n, double f)
{
    double re = 0, im = 0, mean = 0, wsum = 0;
    for (size_t i = 0; i < n; i++) mean += x[i];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++) {
        double w = 0.5 - 0.5 * cos(2 * M_PI * (double)i / (double)(n - 1)), a = (x[i] - mean) * w;
        re += a * cos(2 * M_PI * f * (double)i / fs_out);
        im -= a * sin(2 * M_PI * f * (double)i / fs_out);
        wsum += w;
    }
    return 2.0 * hypot(re, im) / wsum;
}

static spall_bearing brg;

/* Old flat + outer defect at kmh; lines of az_inner and ay_inner at k f_s and k FCFO. */
static int flat_case(double kmh, double fl[5], double fo[2], double ly[3], double *flmax)
{
    spall_railway_params p;
    spall_railway_params_default(&brg, &p);
    p.speed = kmh / 3.6;
    p.flat = SPALL_FLAT_OLD;
    p.flat_depth = 0.1e-3;
    p.flat_length = 90e-3;
    p.flat_pos = 0.1;
    spall_railway_defect *d = &p.defects[p.n_defects++];
    memset(d, 0, sizeof *d);
    d->race = 1;
    d->width = 1e-3;
    d->depth = 1e-3;
    rec r;
    if (run(&p, 0.7, 0.2, 3, &r)) return -1; /* channels 3, 4: az_inner, ay_inner */
    double fs = p.speed / (2 * M_PI * p.wheel_radius);
    double gam = brg.d * cos(brg.alpha) / brg.dm, fcfo = 0.5 * brg.z * fs * (1 - gam);
    for (int k = 0; k < 5; k++) fl[k] = line(r.x, r.n, (k + 1) * fs);
    /* strongest flat harmonic of the 0-600 Hz band (seed 002's low-frequency section) */
    *flmax = 0;
    for (int k = 1; k * fs < 600.0; k++) *flmax = fmax(*flmax, line(r.x, r.n, k * fs));
    for (int k = 0; k < 2; k++) fo[k] = line(r.x, r.n, (k + 1) * fcfo);
    ly[0] = line(r.y, r.n, fcfo);
    ly[1] = line(r.y, r.n, 2 * fcfo);
    ly[2] = line(r.y, r.n, 1.5 * fcfo);
    free(r.x);
    free(r.y);
    return 0;
}

static double vmax(const double *v, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = fmax(m, v[i]);
    return m;
}

int main(void)
{
    if (spall_catalogue_find("s2-trb", &brg)) return 1;
    double fl[5], fo[2], ly[3], flmax = 0, share300 = NAN;
    if (flat_case(300, fl, fo, ly, &flmax) == 0) {
        printf("300 km/h: az_inner f_s..5f_s %.3g %.3g %.3g %.3g %.3g, FCFO %.3g 2FCFO %.3g; ay_inner FCFO %.3g 2FCFO %.3g bg %.3g\n",
               fl[0], fl[1], fl[2], fl[3], fl[4], fo[0], fo[1], ly[0], ly[1], ly[2]);
        printf("300 km/h: strongest flat harmonic below 600 Hz %.3g\n", flmax);
        CHECK_VALUE("v300.flat_max", flmax, "m/s^2");
        CHECK_VALUE("v300.fcfo", fo[0], "m/s^2");
        CHECK_VALUE("v300.fcfo2", fo[1], "m/s^2");
        CHECK_VALUE("v300.lat_fcfo", vmax(ly, 2), "m/s^2");
        CHECK_VALUE("v300.lat_background", ly[2], "m/s^2");
        CHECK_TRUE("300 km/h: a flat line (k f_s < 600 Hz) dominates FCFO in az_inner", flmax > 2 * vmax(fo, 2), NULL);
        CHECK_TRUE("300 km/h: FCFO stays visible laterally (10x background)", vmax(ly, 2) > 10 * ly[2], NULL);
        share300 = vmax(fo, 2) / flmax;
    } else {
        CHECK_TRUE("300 km/h flat run", 0, NULL);
    }
    if (flat_case(100, fl, fo, ly, &flmax) == 0) {
        printf("100 km/h: az_inner f_s..5f_s %.3g %.3g %.3g %.3g %.3g, FCFO %.3g 2FCFO %.3g; ay_inner FCFO %.3g 2FCFO %.3g bg %.3g\n",
               fl[0], fl[1], fl[2], fl[3], fl[4], fo[0], fo[1], ly[0], ly[1], ly[2]);
        printf("100 km/h: strongest flat harmonic below 600 Hz %.3g\n", flmax);
        double share100 = vmax(fo, 2) / flmax;
        printf("FCFO / strongest flat line, vertical: %.3g at 300 km/h, %.3g at 100 km/h\n", share300, share100);
        CHECK_VALUE("share300", share300, "");
        CHECK_VALUE("share100", share100, "");
        CHECK_TRUE("the bearing's share of the vertical spectrum grows as the speed falls (x2)", share100 > 2 * share300, NULL);
        CHECK_TRUE("100 km/h: FCFO visible laterally (10x background)", vmax(ly, 2) > 10 * ly[2], NULL);
    } else {
        CHECK_TRUE("100 km/h flat run", 0, NULL);
    }
    /* a new flat: the wheel-rail force drops and the wheel strikes the rail once per turn */
    spall_railway_params p;
    spall_railway_params_default(&brg, &p);
    p.speed = 100 / 3.6;
    p.flat = SPALL_FLAT_NEW;
    p.flat_pos = 0.1;
    p.release_mode = SPALL_RELEASE_RING;
    spall_railway_defect *d = &p.defects[p.n_defects++];
    memset(d, 0, sizeof *d);
    d->race = 2;
    d->width = 1e-3;
    d->depth = 1e-3;
    rec r;
    if (run(&p, 0.25, 0.0, 16, &r) == 0) { /* channel 16: n_wheel */
        double nmin = 1e30, nmax = 0;
        for (size_t i = 0; i < r.n; i++) {
            nmin = fmin(nmin, r.x[i]);
            nmax = fmax(nmax, r.x[i]);
        }
        printf("new flat, 100 km/h: wheel force %.4g .. %.4g N\n", nmin, nmax);
        CHECK_VALUE("new_flat.n_min", nmin, "N");
        CHECK_VALUE("new_flat.n_max", nmax, "N");
        CHECK_TRUE("new flat: the wheel unloads below half the static force", nmin < 0.5 * 63e3, NULL);
        CHECK_TRUE("new flat: the impact exceeds 1.2x the static force", nmax > 1.2 * 63e3, NULL);
        free(r.x);
        free(r.y);
    } else {
        CHECK_TRUE("new flat run (ring-sag roller release)", 0, NULL);
    }
    return check_summary();
}
