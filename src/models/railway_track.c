/* spall: track irregularity (German high/low-interference spectra) and wheel flats for the
 * railway model (after Zhai, Vehicle-Track Coupled Dynamics; seed 002 = Ma et al. 2022, section 6 and eqs. 41-43).
 *
 * Synthesis, both reproducible from a seed (GSL mt19937, channel c seeded with seed*4+c):
 *  - cosine sum: z(x) = sum_k sqrt(2 S(W_k) dW) cos(W_k x + phi_k), W_k the N midpoints of
 *    [2 pi/lambda_max, 2 pi/lambda_min]; evaluated on the grid by a rotation recurrence
 *    (re-seeded from cos/sin every 1024 samples to bound rounding growth);
 *  - inverse FFT: N = 2^m points with N dx >= max(length, 4 lambda_max),
 *    X_k = sqrt(S(W_k) dW / 2) e^{i phi_k} inside the band (0 outside, X_0 = X_{N/2} = 0), and
 *    z = FFTW c2r of X (its unnormalised sum is the 1/N-normalised inverse DFT of N X),
 *    so mean(z^2) = sum S dW exactly (Parseval). */
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal/signal_impl.h"
#include "spall/railway.h"

/* German spectra constants (after Zhai, Vehicle-Track Coupled Dynamics; low and high interference). */
static const struct {
    double wc, wr, ws, av, aa, ag, b;
} german[3] = {
    {0, 0, 0, 0, 0, 0, 0.75},
    {0.8246, 0.0206, 0.4380, 4.032e-7, 2.119e-7, 5.32e-8, 0.75},
    {0.8246, 0.0206, 0.4380, 1.080e-6, 6.125e-7, 1.032e-7, 0.75},
};

double spall_track_psd(int level, int channel, double w)
{
    if (level <= SPALL_TRACK_NONE || level > SPALL_TRACK_GERMAN_HIGH) return 0.0;
    const double wc = german[level].wc, wr = german[level].wr, ws = german[level].ws;
    const double w2 = w * w, base = wc * wc / ((w2 + wr * wr) * (w2 + wc * wc));
    switch (channel) {
    case SPALL_TRACK_VERTICAL: return german[level].av * base;
    case SPALL_TRACK_ALIGNMENT: return german[level].aa * base;
    case SPALL_TRACK_CROSSLEVEL:
        return german[level].av / (german[level].b * german[level].b) * base * w2 / (w2 + ws * ws);
    case SPALL_TRACK_GAUGE: return german[level].ag * base * w2 / (w2 + ws * ws);
    default: return 0.0;
    }
}

typedef struct {
    int level, channel;
} psd_arg;

static double psd_gsl(double w, void *p)
{
    const psd_arg *a = (const psd_arg *)p;
    return spall_track_psd(a->level, a->channel, w);
}

/* Band variance by adaptive Gauss-Kronrod quadrature (GSL qag, 61 points). */
spall_status spall_track_band_variance(int level, int channel, double lmin, double lmax, double *var)
{
    if (!var) return SPALL_ERROR(SPALL_EINVAL, "track: NULL output");
    if (!(lmin > 0) || !(lmax > lmin) || !isfinite(lmax))
        return SPALL_ERROR(SPALL_ERANGE, "track: wavelengths [%g, %g] m: need 0 < lambda_min < lambda_max", lmin, lmax);
    if (channel < 0 || channel > 3) return SPALL_ERROR(SPALL_ERANGE, "track: channel %d outside 0..3", channel);
    psd_arg a = {level, channel};
    gsl_function F = {psd_gsl, &a};
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    if (!ws) return SPALL_ERROR(SPALL_ENOMEM, "track: out of memory");
    double err = 0.0;
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int rc = gsl_integration_qag(&F, 2.0 * M_PI / lmax, 2.0 * M_PI / lmin, 0.0, 1e-12, 1000,
                                 GSL_INTEG_GAUSS61, ws, var, &err);
    gsl_set_error_handler(old);
    gsl_integration_workspace_free(ws);
    if (rc) return SPALL_ERROR(SPALL_ENOCONV, "track: band integral did not converge (GSL %d)", rc);
    return SPALL_OK;
}

spall_track_opts spall_track_opts_default(void)
{
    spall_track_opts o;
    memset(&o, 0, sizeof o);
    o.level = SPALL_TRACK_GERMAN_HIGH; /* seed 002 uses the high-interference set */
    o.method = SPALL_TRACK_FFT;
    o.seed = 1;
    o.lambda_min = 1.0;  /* chosen: a 1-80 m band */
    o.lambda_max = 80.0;
    o.length = 1000.0;
    o.dx = 0.05;         /* chosen: lambda_min / 20 */
    o.n_terms = 4000;
    o.b = 0.75;
    return o;
}

void spall_track_free(spall_track *t)
{
    if (!t) return;
    for (int c = 0; c < 4; c++) free(t->ch[c]);
    free(t);
}

static spall_status synth_cosine(const spall_track_opts *o, int c, double *z, size_t n, double *target)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng) return SPALL_ERROR(SPALL_ENOMEM, "track: out of memory");
    gsl_rng_set(rng, o->seed * 4ul + (unsigned long)c);
    const double w1 = 2.0 * M_PI / o->lambda_max, w2 = 2.0 * M_PI / o->lambda_min;
    const double dw = (w2 - w1) / (double)o->n_terms;
    memset(z, 0, n * sizeof *z);
    *target = 0.0;
    for (size_t k = 0; k < o->n_terms; k++) {
        double w = w1 + ((double)k + 0.5) * dw, s = spall_track_psd(o->level, c, w);
        double amp = sqrt(2.0 * s * dw), ph = 2.0 * M_PI * gsl_rng_uniform(rng);
        *target += s * dw;
        double cr = cos(w * o->dx), sr = sin(w * o->dx), cc = 0, ss = 0;
        for (size_t j = 0; j < n; j++) {
            if ((j & 1023u) == 0) {
                double a = w * (double)j * o->dx + ph;
                cc = cos(a);
                ss = sin(a);
            }
            z[j] += amp * cc;
            double cn = cc * cr - ss * sr;
            ss = ss * cr + cc * sr;
            cc = cn;
        }
    }
    gsl_rng_free(rng);
    return SPALL_OK;
}

static spall_status synth_fft(const spall_track_opts *o, int c, double *z, size_t n, double *target)
{
    size_t nc = n / 2 + 1;
    fftw_complex *X = fftw_malloc(nc * sizeof *X);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!X || !rng) {
        fftw_free(X);
        gsl_rng_free(rng);
        return SPALL_ERROR(SPALL_ENOMEM, "track: out of memory (%zu points)", n);
    }
    gsl_rng_set(rng, o->seed * 4ul + (unsigned long)c);
    const double dw = 2.0 * M_PI / ((double)n * o->dx);
    const double w1 = 2.0 * M_PI / o->lambda_max, w2 = 2.0 * M_PI / o->lambda_min;
    *target = 0.0;
    for (size_t k = 0; k < nc; k++) {
        double w = (double)k * dw, ph = 2.0 * M_PI * gsl_rng_uniform(rng), a = 0.0;
        if (k > 0 && k < n / 2 && w >= w1 && w <= w2) {
            double s = spall_track_psd(o->level, c, w);
            a = sqrt(s * dw / 2.0);
            *target += s * dw;
        }
        X[k][0] = a * cos(ph);
        X[k][1] = a * sin(ph);
    }
    fftw_plan p = spall_plan_make_locked(SPALL_PLAN_C2R, n, X, z);
    if (!p) {
        fftw_free(X);
        gsl_rng_free(rng);
        return SPALL_ERROR(SPALL_ENOMEM, "track: FFTW plan of %zu points failed", n);
    }
    fftw_execute(p);
    spall_plan_destroy_locked(p);
    fftw_free(X);
    gsl_rng_free(rng);
    return SPALL_OK;
}

spall_status spall_track_create(const spall_track_opts *o, spall_track **out)
{
    if (!o || !out) return SPALL_ERROR(SPALL_EINVAL, "track: NULL argument");
    *out = NULL;
    if (o->level < 0 || o->level > SPALL_TRACK_GERMAN_HIGH)
        return SPALL_ERROR(SPALL_ERANGE, "track: level %d: valid none (0), low (1), high (2)", o->level);
    if (!(o->dx > 0) || !(o->lambda_min >= 2.0 * o->dx) || !(o->lambda_max > o->lambda_min) ||
        !(o->length > 0) || o->length > 1e7)
        return SPALL_ERROR(SPALL_ERANGE,
                           "track: dx = %g m, lambda = [%g, %g] m, length = %g m: need dx > 0, "
                           "lambda_min >= 2 dx, lambda_max > lambda_min, 0 < length <= 1e7 m",
                           o->dx, o->lambda_min, o->lambda_max, o->length);
    if (o->method == SPALL_TRACK_COSINE && (o->n_terms < 1 || o->n_terms > 1000000))
        return SPALL_ERROR(SPALL_ERANGE, "track: n_terms = %zu outside [1, 1e6]", o->n_terms);
    spall_track *t = calloc(1, sizeof *t);
    if (!t) return SPALL_ERROR(SPALL_ENOMEM, "track: out of memory");
    t->opts = *o;
    t->dx = o->dx;
    double need = fmax(o->length, 4.0 * o->lambda_max) / o->dx;
    if (o->method == SPALL_TRACK_FFT) {
        size_t n = 2;
        while ((double)n < need) n *= 2;
        t->n = n;
    } else {
        t->n = (size_t)ceil(o->length / o->dx) + 2;
    }
    spall_status st = SPALL_OK;
    for (int c = 0; c < 4 && !st; c++) {
        t->ch[c] = fftw_malloc(t->n * sizeof(double));
        if (!t->ch[c]) {
            st = SPALL_ERROR(SPALL_ENOMEM, "track: out of memory (%zu points)", t->n);
            break;
        }
        if (o->level == SPALL_TRACK_NONE || (o->channels && !(o->channels & (1u << c)))) {
            memset(t->ch[c], 0, t->n * sizeof(double));
            continue;
        }
        st = o->method == SPALL_TRACK_FFT ? synth_fft(o, c, t->ch[c], t->n, &t->target_var[c])
                                          : synth_cosine(o, c, t->ch[c], t->n, &t->target_var[c]);
    }
    if (st) {
        spall_track_free(t);
        return st;
    }
    *out = t;
    return SPALL_OK;
}

/* FFT tracks are periodic (x wraps around n dx); cosine-sum tracks are clamped at their ends. */
double spall_track_eval(const spall_track *t, int c, double x, double *slope)
{
    const double *z = t->ch[c];
    double u = x / t->dx;
    size_t i, i1;
    if (t->opts.method == SPALL_TRACK_FFT) {
        u = fmod(u, (double)t->n);
        if (u < 0) u += (double)t->n;
        i = (size_t)u;
        if (i >= t->n) i = t->n - 1;
        i1 = i + 1 < t->n ? i + 1 : 0;
    } else {
        if (u < 0) u = 0;
        i = (size_t)u;
        if (i >= t->n - 1) i = t->n - 2;
        i1 = i + 1;
    }
    double f = u - (double)i;
    if (f > 1.0) f = 1.0;
    if (slope) *slope = (z[i1] - z[i]) / t->dx;
    return z[i] + f * (z[i1] - z[i]);
}

void spall_track_rails(const spall_track *t, double x, double out[4])
{
    double zv = spall_track_eval(t, SPALL_TRACK_VERTICAL, x, NULL);
    double ya = spall_track_eval(t, SPALL_TRACK_ALIGNMENT, x, NULL);
    double tc = spall_track_eval(t, SPALL_TRACK_CROSSLEVEL, x, NULL);
    double g = spall_track_eval(t, SPALL_TRACK_GAUGE, x, NULL);
    out[0] = zv + t->opts.b * tc;
    out[1] = zv - t->opts.b * tc;
    out[2] = ya + 0.5 * g;
    out[3] = ya - 0.5 * g;
}

/* ---- wheel flats (seed 002 = Ma et al. 2022, eqs. 41-43 with the exact chord) */

double spall_flat_new_length(double r, double d)
{
    double v = 2.0 * r * d - d * d;
    return v > 0 ? 2.0 * sqrt(v) : 0.0;
}

double spall_flat_old_min_length(double r, double d)
{
    return M_PI * sqrt(2.0 * r * d);
}

double spall_flat_new_drop(double r, double d, double x)
{
    double l0 = spall_flat_new_length(r, d);
    if (!(x > 0.0) || !(x < l0)) return 0.0;
    double u = x <= 0.5 * l0 ? x : l0 - x;
    return r - sqrt(r * r - u * u);
}

double spall_flat_old_drop(double d, double l, double x)
{
    if (!(fabs(x) <= 0.5 * l)) return 0.0;
    return 0.5 * d * (1.0 + cos(2.0 * M_PI * x / l));
}
