/* spall: zero-phase band-pass, analytic signal, envelope, (squared-)envelope spectrum and
 * cepstral pre-whitening, all in the frequency domain with FFTW.
 *
 * Band-pass choice: an FFT-domain zero-phase filter. The record's spectrum is multiplied by
 * the real, non-negative gain G(f) = |H_B(f)|^2, where H_B is an analog Butterworth
 * band-pass of order N (low-pass prototype, s -> (s^2 + w0^2)/(s B)); G is what running H_B
 * forward and backward gives (Oppenheim & Schafer, "filtfilt"), without the transients and
 * the bilinear warping, but circular (the record is treated as periodic). One FFT pair filters
 * a record of any length; band-pass and Hilbert transform share the same forward FFT.
 *
 * Analytic signal: Z_k = G(f_k) X_k (1 for k = 0 and k = n/2, 2 for 0 < k < n/2, 0 for the
 * negative frequencies), z = IFFT(Z) (Marple 1999, IEEE Trans. SP 47:2600-2603). The envelope
 * is |z|; the squared-envelope spectrum (SES) is the amplitude spectrum of |z|^2 - mean
 * (Randall & Antoni 2011, MSSP 25:485-520, sec. 3.1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

double spall_bandpass_gain(double f, double f_lo, double f_hi, int order)
{
    double u;
    f = fabs(f);
    if (order < 1) order = 1;
    if (f_lo <= 0.0 && f_hi <= 0.0) return 1.0;
    if (f_lo <= 0.0) { /* low-pass */
        u = f / f_hi;
    } else if (f_hi <= 0.0) { /* high-pass */
        if (f == 0.0) return 0.0;
        u = f_lo / f;
    } else {
        if (f == 0.0) return 0.0;
        u = fabs(f * f - f_lo * f_hi) / (f * (f_hi - f_lo));
    }
    double u2 = u * u, p = 1.0; /* u^(2N) by squaring: pow() per bin dominated the filter cost */
    for (unsigned e = (unsigned)order; e; e >>= 1) {
        if (e & 1u)
            p *= u2;
        u2 *= u2;
    }
    return 1.0 / (1.0 + p);
}

/* Validate a band for a record at fs and map it to the arguments of spall_bandpass_gain:
 * f_lo = 0 means low-pass, f_hi = fs/2 high-pass, both 0 whole band. */
static spall_status band_check(double fs, double *f_lo, double *f_hi, int order, int allow_none)
{
    if (!(fs > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "fs = %g Hz: must be > 0", fs);
    if (allow_none && *f_lo == 0.0 && *f_hi == 0.0) return SPALL_OK;
    if (!(*f_lo >= 0.0 && *f_hi > *f_lo && *f_hi <= 0.5 * fs))
        return SPALL_ERROR(SPALL_ERANGE, "band [%g, %g] Hz: need 0 <= f_lo < f_hi <= fs/2 = %g Hz",
                           *f_lo, *f_hi, 0.5 * fs);
    if (order < 1 || order > 64)
        return SPALL_ERROR(SPALL_ERANGE, "filter order %d: need 1..64", order);
    if (*f_hi >= 0.5 * fs) *f_hi = 0.0; /* high-pass (or whole band when f_lo = 0) */
    return SPALL_OK;
}

/* ------------------------------------------------------------------ filter */

struct spall_filter {
    size_t n;
    double *buf;
    fftw_complex *X;
    fftw_plan fwd, bwd;
};

void spall_filter_free(spall_filter *f)
{
    if (!f) return;
    spall_plan_destroy_locked(f->fwd);
    spall_plan_destroy_locked(f->bwd);
    fftw_free(f->buf);
    fftw_free(f->X);
    free(f);
}

spall_status spall_filter_create(size_t n, spall_filter **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    if (n < 2 || n > (size_t)0x7fffffff)
        return SPALL_ERROR(SPALL_EINVAL, "filter length n = %zu: need 2 <= n < 2^31", n);
    spall_filter *f = calloc(1, sizeof *f);
    if (!f) return SPALL_ERROR(SPALL_ENOMEM, "filter workspace of n = %zu", n);
    f->n = n;
    f->buf = fftw_malloc(n * sizeof *f->buf);
    f->X = fftw_malloc((n / 2 + 1) * sizeof *f->X);
    if (!f->buf || !f->X) {
        spall_filter_free(f);
        return SPALL_ERROR(SPALL_ENOMEM, "filter workspace of n = %zu", n);
    }
    f->fwd = spall_plan_make_locked(SPALL_PLAN_R2C, n, f->buf, f->X);
    f->bwd = spall_plan_make_locked(SPALL_PLAN_C2R, n, f->X, f->buf);
    if (!f->fwd || !f->bwd) {
        spall_filter_free(f);
        return SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan transforms of n = %zu", n);
    }
    *out = f;
    return SPALL_OK;
}

spall_status spall_filter_bandpass(spall_filter *f, const double *x, double fs, double f_lo,
                                   double f_hi, int order, double *y)
{
    if (!f || !x || !y)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (f %p, x %p, y %p)", (void *)f,
                           (const void *)x, (void *)y);
    spall_status st = band_check(fs, &f_lo, &f_hi, order, 0);
    if (st) return st;
    size_t n = f->n, nb = n / 2 + 1;
    memcpy(f->buf, x, n * sizeof *x);
    fftw_execute(f->fwd);
    for (size_t k = 0; k < nb; k++) {
        double g = spall_bandpass_gain((double)k * fs / (double)n, f_lo, f_hi, order) / (double)n;
        f->X[k][0] *= g;
        f->X[k][1] *= g;
    }
    fftw_execute(f->bwd);
    memcpy(y, f->buf, n * sizeof *y);
    return SPALL_OK;
}

/* ------------------------------------------------------------------ envelope */

struct spall_envelope {
    size_t n;
    double *buf;     /* real [n]: input copy, then |z| or |z|^2 */
    fftw_complex *X; /* [n/2+1] */
    fftw_complex *z; /* [n] analytic spectrum, then analytic signal (in place) */
    fftw_plan fwd, bwd;
    double *w;   /* [n] envelope-spectrum window */
    double wsum; /* sum w */
    int have_z;  /* z holds the analytic signal of the last call */
};

void spall_envelope_free(spall_envelope *e)
{
    if (!e) return;
    spall_plan_destroy_locked(e->fwd);
    spall_plan_destroy_locked(e->bwd);
    fftw_free(e->buf);
    fftw_free(e->X);
    fftw_free(e->z);
    free(e->w);
    free(e);
}

spall_status spall_envelope_create(size_t n, const char *window, spall_envelope **out)
{
    spall_status st;
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    if (n < 4 || n > (size_t)0x7fffffff)
        return SPALL_ERROR(SPALL_EINVAL, "envelope length n = %zu: need 4 <= n < 2^31", n);
    spall_envelope *e = calloc(1, sizeof *e);
    if (!e) return SPALL_ERROR(SPALL_ENOMEM, "envelope workspace of n = %zu", n);
    e->n = n;
    e->buf = fftw_malloc(n * sizeof *e->buf);
    e->X = fftw_malloc((n / 2 + 1) * sizeof *e->X);
    e->z = fftw_malloc(n * sizeof *e->z);
    if (!e->buf || !e->X || !e->z) {
        spall_envelope_free(e);
        return SPALL_ERROR(SPALL_ENOMEM, "envelope workspace of n = %zu", n);
    }
    e->w = malloc(n * sizeof *e->w);
    if (!e->w) {
        spall_envelope_free(e);
        return SPALL_ERROR(SPALL_ENOMEM, "envelope workspace of n = %zu", n);
    }
    st = spall_window_fill(window, n, e->w);
    if (st) {
        spall_envelope_free(e);
        return st;
    }
    e->wsum = spall_window_sum_impl(e->w, n);
    /* touch the buffers now so that page faults are paid at creation, not in the first call */
    memset(e->buf, 0, n * sizeof *e->buf);
    memset(e->X, 0, (n / 2 + 1) * sizeof *e->X);
    memset(e->z, 0, n * sizeof *e->z);
    e->fwd = spall_plan_make_locked(SPALL_PLAN_R2C, n, e->buf, e->X);
    e->bwd = spall_plan_make_locked(SPALL_PLAN_C2C_BWD, n, e->z, e->z);
    if (!e->fwd || !e->bwd) {
        spall_envelope_free(e);
        return SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan transforms of n = %zu", n);
    }
    *out = e;
    return SPALL_OK;
}

/* Fill e->z with the analytic signal of the band-passed x (see the file comment). */
static spall_status analytic_into(spall_envelope *e, const double *x, double fs, double f_lo,
                                  double f_hi, int order)
{
    if (!e || !x)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (e %p, x %p)", (void *)e, (const void *)x);
    spall_status st = band_check(fs, &f_lo, &f_hi, order, 1);
    if (st) return st;
    size_t n = e->n, nb = n / 2 + 1;
    int whole = (f_lo == 0.0 && f_hi == 0.0);
    memcpy(e->buf, x, n * sizeof *x);
    fftw_execute(e->fwd);
    for (size_t k = 0; k < n; k++) {
        double c;
        if (k >= nb) {
            e->z[k][0] = e->z[k][1] = 0.0;
            continue;
        }
        c = (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0;
        if (!whole) c *= spall_bandpass_gain((double)k * fs / (double)n, f_lo, f_hi, order);
        c /= (double)n;
        e->z[k][0] = c * e->X[k][0];
        e->z[k][1] = c * e->X[k][1];
    }
    fftw_execute(e->bwd);
    e->have_z = 1;
    return SPALL_OK;
}

spall_status spall_envelope_analytic(spall_envelope *e, const double *x, double fs, double f_lo,
                                     double f_hi, int order, double *z)
{
    if (!z) return SPALL_ERROR(SPALL_EINVAL, "z is NULL");
    spall_status st = analytic_into(e, x, fs, f_lo, f_hi, order);
    if (st) return st;
    memcpy(z, e->z, e->n * sizeof *e->z);
    return SPALL_OK;
}

spall_status spall_envelope_last(const spall_envelope *e, double *env)
{
    if (!e || !env)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (e %p, env %p)", (const void *)e, (void *)env);
    if (!e->have_z)
        return SPALL_ERROR(SPALL_EINVAL, "envelope workspace of n = %zu: no analytic signal computed yet", e->n);
    for (size_t i = 0; i < e->n; i++)
        env[i] = hypot(e->z[i][0], e->z[i][1]);
    return SPALL_OK;
}

spall_status spall_envelope_compute(spall_envelope *e, const double *x, double fs, double f_lo,
                                    double f_hi, int order, double *env)
{
    if (!env) return SPALL_ERROR(SPALL_EINVAL, "env is NULL");
    spall_status st = analytic_into(e, x, fs, f_lo, f_hi, order);
    if (st) return st;
    for (size_t i = 0; i < e->n; i++)
        env[i] = hypot(e->z[i][0], e->z[i][1]);
    return SPALL_OK;
}

spall_status spall_envelope_spectrum(spall_envelope *e, const double *x, double fs, double f_lo,
                                     double f_hi, int order, int squared, double *spec)
{
    if (!spec) return SPALL_ERROR(SPALL_EINVAL, "spec is NULL");
    spall_status st = analytic_into(e, x, fs, f_lo, f_hi, order);
    if (st) return st;
    size_t n = e->n;
    double mean = 0.0;
    for (size_t i = 0; i < n; i++) {
        double p = e->z[i][0] * e->z[i][0] + e->z[i][1] * e->z[i][1];
        e->buf[i] = squared ? p : sqrt(p);
        mean += e->buf[i];
    }
    mean /= (double)n;
    /* amplitude spectrum as in spectrum.c, reusing the r2c plan buf -> X */
    for (size_t i = 0; i < n; i++)
        e->buf[i] = (e->buf[i] - mean) * e->w[i];
    fftw_execute(e->fwd);
    double g = 1.0 / e->wsum;
    for (size_t k = 0; k <= n / 2; k++) {
        double c = (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0;
        spec[k] = c * g * hypot(e->X[k][0], e->X[k][1]);
    }
    return SPALL_OK;
}

/* ------------------------------------------------------------------ pre-whitening */

struct spall_whitener {
    size_t n;
    double *buf;
    fftw_complex *X;
    fftw_plan fwd, bwd;
};

void spall_whitener_free(spall_whitener *w)
{
    if (!w) return;
    spall_plan_destroy_locked(w->fwd);
    spall_plan_destroy_locked(w->bwd);
    fftw_free(w->buf);
    fftw_free(w->X);
    free(w);
}

spall_status spall_whitener_create(size_t n, spall_whitener **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    if (n < 2 || n > (size_t)0x7fffffff)
        return SPALL_ERROR(SPALL_EINVAL, "whitener length n = %zu: need 2 <= n < 2^31", n);
    spall_whitener *w = calloc(1, sizeof *w);
    /* bytes asked for: the real buffer and the half spectrum */
    const double need = (double)n * sizeof(double) + (double)(n / 2 + 1) * 2 * sizeof(double);
    if (!w)
        return SPALL_ERROR(SPALL_ENOMEM,
                           "out of memory: the cepstral whitener of a %zu-sample record asked "
                           "for %.3g MB",
                           n, need / 1e6);
    w->n = n;
    w->buf = fftw_malloc(n * sizeof *w->buf);
    w->X = fftw_malloc((n / 2 + 1) * sizeof *w->X);
    if (!w->buf || !w->X) {
        spall_whitener_free(w);
        return SPALL_ERROR(SPALL_ENOMEM,
                           "out of memory: the cepstral whitener of a %zu-sample record asked "
                           "for %.3g MB",
                           n, need / 1e6);
    }
    w->fwd = spall_plan_make_locked(SPALL_PLAN_R2C, n, w->buf, w->X);
    w->bwd = spall_plan_make_locked(SPALL_PLAN_C2R, n, w->X, w->buf);
    if (!w->fwd || !w->bwd) {
        spall_whitener_free(w);
        return SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan transforms of n = %zu", n);
    }
    *out = w;
    return SPALL_OK;
}

/* Cepstral pre-whitening: setting the real cepstrum to zero except at quefrency 0 is the same
 * as keeping only the phase, X/|X| (Sawalhi, Randall & Endo 2007, MSSP 21:2616-2633;
 * Randall & Antoni 2011 eq. 9). Output scaled by 1/n (FFTW's c2r is unnormalised). */
spall_status spall_whiten(spall_whitener *w, const double *x, double *y)
{
    if (!w || !x || !y)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (w %p, x %p, y %p)", (void *)w,
                           (const void *)x, (void *)y);
    size_t n = w->n, nb = n / 2 + 1;
    memcpy(w->buf, x, n * sizeof *x);
    fftw_execute(w->fwd);
    for (size_t k = 0; k < nb; k++) {
        double m = hypot(w->X[k][0], w->X[k][1]);
        if (m > 0.0) {
            w->X[k][0] /= m * (double)n;
            w->X[k][1] /= m * (double)n;
        } else {
            w->X[k][0] = w->X[k][1] = 0.0;
        }
    }
    fftw_execute(w->bwd);
    memcpy(y, w->buf, n * sizeof *y);
    return SPALL_OK;
}

/* ------------------------------------------------------------------ discrete components */

spall_status spall_discrete_remove(spall_whitener *w, const double *x, double thr_db, double *y,
                                   double *removed)
{
    if (!w || !x || !y)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (w %p, x %p, y %p)", (void *)w,
                           (const void *)x, (void *)y);
    if (!(thr_db > 0.0 && thr_db < 100.0))
        return SPALL_ERROR(SPALL_ERANGE, "discrete-component threshold %g dB: need 0 < thr < 100",
                           thr_db);
    size_t n = w->n, nb = n / 2 + 1;
    size_t half = n / 800;
    if (half < 32) half = 32;
    size_t win = 2 * half + 1;
    if (win > nb) win = nb | 1;
    /* the local median is evaluated every `step` bins and interpolated linearly between */
    size_t step = win / 8 + 1, ng = (nb + step - 1) / step + 1;
    double mean = 0.0;
    for (size_t i = 0; i < n; i++) mean += x[i];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++) w->buf[i] = x[i] - mean;
    fftw_execute(w->fwd);
    double *mag = malloc(nb * sizeof *mag), *grid = malloc(ng * sizeof *grid),
           *tmp = malloc(win * sizeof *tmp);
    if (!mag || !grid || !tmp) {
        free(mag);
        free(grid);
        free(tmp);
        return SPALL_ERROR(SPALL_ENOMEM, "discrete-component removal of %zu samples: out of memory "
                           "(%zu bytes asked)", n, (nb + ng + win) * sizeof(double));
    }
    for (size_t k = 0; k < nb; k++) mag[k] = hypot(w->X[k][0], w->X[k][1]);
    for (size_t g = 0; g < ng; g++) {
        size_t c = g * step < nb ? g * step : nb - 1;
        size_t lo = c > half ? c - half : 0, hi = lo + win;
        if (hi > nb) {
            hi = nb;
            lo = nb > win ? nb - win : 0;
        }
        memcpy(tmp, mag + lo, (hi - lo) * sizeof *tmp);
        grid[g] = spall_select_kth(tmp, hi - lo, (hi - lo) / 2);
    }
    double r = pow(10.0, thr_db / 20.0), e_all = 0.0, e_cut = 0.0;
    for (size_t k = 1; k < nb; k++) {
        size_t g = k / step;
        double u = (double)(k - g * step) / (double)step;
        double med = g + 1 < ng ? (1.0 - u) * grid[g] + u * grid[g + 1] : grid[ng - 1];
        double wk = (n % 2 == 0 && k == nb - 1) ? 1.0 : 2.0; /* one-sided energy weight */
        e_all += wk * mag[k] * mag[k];
        if (mag[k] > r * med) {
            double s = med / mag[k];
            e_cut += wk * (mag[k] * mag[k] - med * med);
            w->X[k][0] *= s;
            w->X[k][1] *= s;
        }
    }
    w->X[0][0] = w->X[0][1] = 0.0;
    free(mag);
    free(grid);
    free(tmp);
    fftw_execute(w->bwd);
    for (size_t i = 0; i < n; i++) y[i] = w->buf[i] / (double)n;
    if (removed) *removed = e_all > 0.0 ? e_cut / e_all : 0.0;
    return SPALL_OK;
}
