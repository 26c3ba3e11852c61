/* spall size --match housing: the housing model run with the record's bearing, speed and the
 * estimated width, the width then refined (GSL Brent minimiser, after a coarse grid) so that
 * the simulated averaged pass (resonance-band squared envelope and low band, both normalised)
 * best matches the record's. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "cli/size_match.h"
#include "spall/case.h"
#include "spall/model.h"
#include "spall/sensor.h"
#include "spall/setup.h"
#include "spall/sim.h"

/* chosen: the housing example cases' load, slip and solver (examples/housing_outer.ini);
 * the internal rate 4 x the record's, at least 80 kHz (>= 17 x the 4624 Hz resonator) */
#define MATCH_LOAD_N 500.0
#define MATCH_SLIP 0.01
#define MATCH_MAX_DURATION 1.0
#define MATCH_TRANSIENT 0.05
#define MATCH_GRID 37
#define MATCH_ITER 8

typedef struct sink_buf {
    double *x;
    size_t n, cap, chan;
} sink_buf;

static spall_status sink_sample(void *user, double t, const double *out, size_t n)
{
    (void)t;
    (void)n;
    sink_buf *s = user;
    if (s->n < s->cap) s->x[s->n++] = out[s->chan];
    return SPALL_OK;
}

typedef struct match_ctx {
    const char *bearing;
    double rpm, fs, duration;
    int race;
    const spall_size_result *rec; /* the record's estimate (the target average) */
    const spall_bearing *b;
    const spall_freqs *f;
    int evals;
    spall_status err;
    spall_size_result *last; /* the latest simulated estimate (owned) */
    double *sim_x;           /* its sensor record (owned) */
    size_t sim_n;
} match_ctx;

/* Simulate the housing model with defect width w (m); the sensor channel at ctx->fs. */
static spall_status simulate(match_ctx *c, double w, double **x, size_t *n)
{
    size_t R = 4;
    while (R * c->fs < 80e3) R++;
    char text[2048];
    snprintf(text, sizeof text,
             "[bearing]\nname = %s\n[rotor]\nmodel = housing\nmass = 0.6 kg\ndamping = 200 N*s/m\n"
             "[operating]\nspeed = %.9g rpm\nradial_load = %g N\n"
             "[defect]\nrace = %s\nwidth = %.9g mm\nangle = 0 deg\ndrop = finite-size\n"
             "[housing]\nslip = %g\nslip_seed = 3\nsensor_sample_rate = %.9g Hz\nantialias = zero-phase\n"
             "[solver]\nintegrator = dopri5\nrtol = 1e-7\natol = 1e-13\nduration = %.9g s\ntransient = %g s\n"
             "sample_rate = %.9g Hz\n",
             c->bearing, c->rpm, MATCH_LOAD_N, c->race == SPALL_FAULT_OUTER ? "outer" : "inner", w * 1e3,
             MATCH_SLIP, c->fs, c->duration + MATCH_TRANSIENT, MATCH_TRANSIENT, (double)R * c->fs);
    spall_case cs;
    spall_case_init(&cs);
    spall_status st = spall_case_parse_string(&cs, text, "--match housing");
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    spall_sim_opts so;
    spall_sim_result r;
    memset(&r, 0, sizeof r);
    if (!st) st = spall_case_validate(&cs);
    if (!st) st = spall_setup_bearing(&cs, &b);
    if (!st) st = spall_setup_model(&cs, &b, &m);
    if (!st) st = spall_setup_sim(&cs, &m, &so);
    if (st) {
        spall_model_destroy(&m); /* a model made before spall_setup_sim failed */
        return st;
    }
    sink_buf sb = {NULL, 0, 0, m.analysis_output < m.n_outputs ? m.analysis_output : 0};
    for (size_t i = 0; i < m.n_outputs; i++)
        if (strcmp(m.outputs[i].name, "a_sensor") == 0) sb.chan = i;
    sb.cap = (size_t)((so.t_end - so.t_transient) / so.dt_out) + 4;
    sb.x = malloc(sb.cap * sizeof *sb.x);
    if (!sb.x) st = SPALL_ERROR(SPALL_ENOMEM, "--match: out of memory");
    spall_sim_sink sink = {sink_sample, &sb, NULL};
    if (!st) st = spall_sim_run(&m, &so, &sink, &r);
    spall_sim_result_free(&r);
    spall_model_destroy(&m);
    spall_sensor_opts sop;
    double *y = NULL;
    size_t ny = 0;
    if (!st) st = spall_sensor_opts_from_case(&cs, &sop);
    if (!st) {
        y = malloc((sb.n / R + 2) * sizeof *y);
        if (!y) st = SPALL_ERROR(SPALL_ENOMEM, "--match: out of memory");
    }
    if (!st) st = spall_sensor_apply(&sop, sb.x, sb.n, 1.0 / so.dt_out, y, &ny, NULL);
    free(sb.x);
    if (st) {
        free(y);
        return st;
    }
    *x = y;
    *n = ny;
    return SPALL_OK;
}

/* The averaged series a (n_a samples at spacing da from a0) at time t (linear, 0 outside). */
static double at(const double *a, size_t na, double a0, double da, double t)
{
    double u = (t - a0) / da;
    if (!(u >= 0.0) || u > (double)(na - 1)) return 0.0;
    size_t i = (size_t)u;
    if (i >= na - 1) return a[na - 1];
    return a[i] + (u - i) * (a[i + 1] - a[i]);
}

static double peak(const double *a, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
    return m > 0 ? m : 1.0;
}

/* The misfit: mean squared difference of the normalised averaged squared envelope and
 * low band, record against simulation, on the record's grid (exits aligned at 0). */
double cli_size_misfit(const spall_size_result *rec, const spall_size_result *sim)
{
    if (!rec->navg || !sim->navg) return INFINITY;
    double er = peak(rec->avg_env, rec->navg), es = peak(sim->avg_env, sim->navg);
    double lr = peak(rec->avg_low, rec->navg), ls = peak(sim->avg_low, sim->navg);
    double s = 0;
    for (size_t m = 0; m < rec->navg; m++) {
        double t = rec->avg_t0 + m * rec->avg_dt;
        double de = rec->avg_env[m] / er - at(sim->avg_env, sim->navg, sim->avg_t0, sim->avg_dt, t) / es;
        double dl = rec->avg_low[m] / lr - at(sim->avg_low, sim->navg, sim->avg_t0, sim->avg_dt, t) / ls;
        s += de * de + dl * dl;
    }
    return s / (2.0 * rec->navg);
}

static double objective(double w, void *p)
{
    match_ctx *c = p;
    if (c->err) return INFINITY;
    double *x = NULL;
    size_t n = 0;
    spall_status st = simulate(c, w, &x, &n);
    spall_size_result *r = NULL;
    spall_size_options o;
    spall_size_options_init(&o);
    o.race = c->race;
    o.band_lo = c->rec->band_lo;
    o.band_hi = c->rec->band_hi;
    o.low_hi = c->rec->low_hi;
    if (!st) st = spall_size_estimate(x, n, c->fs, c->b, c->f, &o, &r);
    c->evals++;
    if (st) {
        free(x);
        c->err = st;
        return INFINITY;
    }
    double v = cli_size_misfit(c->rec, r);
    spall_size_result_free(c->last);
    free(c->sim_x);
    c->last = r;
    c->sim_x = x;
    c->sim_n = n;
    return v;
}

spall_status cli_size_match(const char *bearing, const spall_bearing *b, const spall_freqs *f,
                            double rpm, double fs, double record_s, const spall_size_result *rec,
                            cli_size_match_result *out)
{
    memset(out, 0, sizeof *out);
    if (rec->race != SPALL_FAULT_OUTER && rec->race != SPALL_FAULT_INNER)
        return SPALL_ERROR(SPALL_EINVAL, "--match housing: the record names no race fault to simulate (%s)",
                           rec->reason);
    if (!rec->navg)
        return SPALL_ERROR(SPALL_EINVAL, "--match housing: the record has no averaged pass to match (%s)",
                           rec->reason);
    match_ctx c;
    memset(&c, 0, sizeof c);
    c.bearing = bearing;
    c.rpm = rpm;
    c.fs = fs;
    c.duration = fmin(record_s, MATCH_MAX_DURATION);
    c.race = rec->race;
    c.rec = rec;
    c.b = b;
    c.f = f;
    double w0 = rec->outcome == SPALL_SIZE_OK && rec->width > 0 ? rec->width : 1e-3;
    out->initial_width = w0;
    /* a grid 0.4 w0 .. 2.2 w0 in steps of 0.05 w0 (chosen: the misfit has narrow minima, the
     * low band's ringing shifting phase with the width), then Brent in the bracket around its best */
    double gw[MATCH_GRID], gf[MATCH_GRID];
    int best = 0;
    for (int k = 0; k < MATCH_GRID; k++) {
        gw[k] = w0 * (0.4 + 1.8 * k / (MATCH_GRID - 1));
        gf[k] = objective(gw[k], &c);
        if (c.err) break;
        if (gf[k] < gf[best]) best = k;
    }
    double wb = gw[best], fb = gf[best];
    if (!c.err && best > 0 && best < MATCH_GRID - 1) {
        gsl_set_error_handler_off();
        gsl_min_fminimizer *mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_function F = {objective, &c};
        if (mz && gsl_min_fminimizer_set_with_values(mz, &F, wb, fb, gw[best - 1], gf[best - 1], gw[best + 1],
                                                     gf[best + 1]) == GSL_SUCCESS) {
            for (int it = 0; it < MATCH_ITER && !c.err; it++) {
                if (gsl_min_fminimizer_iterate(mz) != GSL_SUCCESS) break;
                double lo = gsl_min_fminimizer_x_lower(mz), hi = gsl_min_fminimizer_x_upper(mz);
                if (gsl_min_test_interval(lo, hi, 0.01e-3, 0.0) == GSL_SUCCESS) break;
            }
            wb = gsl_min_fminimizer_x_minimum(mz);
            fb = gsl_min_fminimizer_f_minimum(mz);
        }
        gsl_min_fminimizer_free(mz);
    }
    if (!c.err) {
        /* the simulation at the fitted width, for the overlay */
        double v = objective(wb, &c);
        if (!c.err) fb = v;
    }
    if (c.err) {
        spall_size_result_free(c.last);
        free(c.sim_x);
        return c.err;
    }
    out->width = wb;
    out->misfit = fb;
    out->evaluations = c.evals;
    out->sim = c.last;
    free(c.sim_x);
    out->grid_lo = gw[0];
    out->grid_hi = gw[MATCH_GRID - 1];
    out->at_grid_edge = best == 0 || best == MATCH_GRID - 1;
    return SPALL_OK;
}
