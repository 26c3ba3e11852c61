/* spall: largest Lyapunov exponent (Benettin from an ODE, Rosenstein from a series) and
 * the line fraction of a spectrum (include/spall/nonlinear.h). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "spall/nonlinear.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

spall_lyapunov_opts spall_lyapunov_opts_default(void)
{
    spall_lyapunov_opts o;
    memset(&o, 0, sizeof o);
    o.integrator = "dopri5";
    o.iopts = spall_integrator_opts_default();
    o.iopts.rtol = 1e-10;
    o.iopts.atol = 1e-12;
    o.d0 = 1e-8;
    o.t_renorm = 1.0;
    o.n_renorm = 1000;
    o.t_transient = 0.0;
    o.scale = NULL;
    return o;
}

static double sep_norm(const double *a, const double *b, const double *scale, size_t n)
{
    double acc = 0.0;
    for (size_t i = 0; i < n; i++) {
        double d = (b[i] - a[i]) / (scale ? scale[i] : 1.0);
        acc += d * d;
    }
    return sqrt(acc);
}

/* The reference and the perturbed trajectory as one system of size 2n, so that both
 * share every step (the step sequence then cannot add noise to their separation). */
typedef struct pair_ctx {
    const spall_ode *sys;
} pair_ctx;

static int pair_rhs(double t, const double *y, double *dy, void *ctx)
{
    const spall_ode *s = ((const pair_ctx *)ctx)->sys;
    int a = s->rhs(t, y, dy, s->ctx);
    if (a < 0) return a;
    int b = s->rhs(t, y + s->n, dy + s->n, s->ctx);
    if (b < 0) return b;
    return a > b ? a : b;
}

static double pair_next(double t, void *ctx)
{
    const spall_ode *s = ((const pair_ctx *)ctx)->sys;
    return s->next_discontinuity(t, s->ctx);
}

/* Steps (Benettin et al. 1980, section 3): integrate the reference through the
 * transient; perturb it by d0 along (1, ..., 1)/sqrt(n) in the scaled norm; repeat
 * n_renorm times: integrate the pair over t_renorm (one workspace of size 2n; it stops
 * on the system's time-scheduled discontinuities; state events are not used), add
 * ln(d/d0) (also to log_growth[k] when given), pull the perturbed state back to distance d0 along the current separation;
 * lambda = sum / (n_renorm t_renorm). */
spall_status spall_lyapunov_benettin(const spall_ode *sys, double t0, const double *y0,
                                     const spall_lyapunov_opts *opts, double *lambda)
{
    if (!sys || !y0 || !lambda) return SPALL_ERROR(SPALL_EINVAL, "Benettin: NULL argument");
    spall_lyapunov_opts o = opts ? *opts : spall_lyapunov_opts_default();
    if (!(o.d0 > 0.0 && o.d0 < 1.0))
        return SPALL_ERROR(SPALL_ERANGE, "Benettin: d0 = %g: must be in (0, 1)", o.d0);
    if (!(o.t_renorm > 0.0) || !isfinite(o.t_renorm))
        return SPALL_ERROR(SPALL_EINVAL, "Benettin: t_renorm = %g s: must be > 0", o.t_renorm);
    if (o.n_renorm == 0) return SPALL_ERROR(SPALL_EINVAL, "Benettin: n_renorm = 0: must be >= 1");
    if (!(o.t_transient >= 0.0) || !isfinite(o.t_transient))
        return SPALL_ERROR(SPALL_EINVAL, "Benettin: t_transient = %g s: must be >= 0", o.t_transient);
    if (!sys->rhs || sys->n == 0) return SPALL_ERROR(SPALL_EINVAL, "Benettin: system without rhs or state");
    const size_t n = sys->n;
    if (o.scale)
        for (size_t i = 0; i < n; i++)
            if (!(o.scale[i] > 0.0))
                return SPALL_ERROR(SPALL_EINVAL, "Benettin: scale[%zu] = %g: must be > 0", i, o.scale[i]);
    spall_integrator *w1 = NULL, *w2 = NULL;
    double *y = malloc(2 * n * sizeof *y);
    if (!y) return SPALL_ERROR(SPALL_ENOMEM, "Benettin: state vectors");
    double *yp = y + n;
    pair_ctx pc = {sys};
    spall_ode pair;
    memset(&pair, 0, sizeof pair);
    pair.n = 2 * n;
    pair.rhs = pair_rhs;
    pair.next_discontinuity = sys->next_discontinuity ? pair_next : NULL;
    pair.ctx = &pc;
    spall_ode single = *sys;
    single.n_events = 0;
    single.events = NULL;
    single.on_event = NULL;
    spall_status s = spall_integrator_create(o.integrator, n, &o.iopts, &w1);
    if (s == SPALL_OK) s = spall_integrator_create(o.integrator, 2 * n, &o.iopts, &w2);
    if (s != SPALL_OK) goto out;
    memcpy(y, y0, n * sizeof *y);
    double t = t0;
    if (o.t_transient > 0.0) {
        s = spall_integrate(w1, &single, t, y, t + o.t_transient, 0.0, NULL, NULL);
        if (s != SPALL_OK) goto out;
        t += o.t_transient;
    }
    for (size_t i = 0; i < n; i++) yp[i] = y[i] + o.d0 * (o.scale ? o.scale[i] : 1.0) / sqrt((double)n);
    double sum = 0.0;
    for (size_t k = 0; k < o.n_renorm; k++) {
        double t1 = t0 + o.t_transient + (double)(k + 1) * o.t_renorm;
        s = spall_integrate(w2, &pair, t, y, t1, 0.0, NULL, NULL);
        if (s != SPALL_OK) goto out;
        double d = sep_norm(y, yp, o.scale, n);
        if (!(d > 0.0) || !isfinite(d)) {
            s = SPALL_ERROR(SPALL_ENOCONV, "Benettin: separation %g at t = %g s (d0 = %g): choose another d0", d, t1,
                            o.d0);
            goto out;
        }
        sum += log(d / o.d0);
        if (o.log_growth) o.log_growth[k] = log(d / o.d0);
        for (size_t i = 0; i < n; i++) yp[i] = y[i] + (o.d0 / d) * (yp[i] - y[i]);
        t = t1;
    }
    *lambda = sum / ((double)o.n_renorm * o.t_renorm);
out:
    spall_integrator_free(w1);
    spall_integrator_free(w2);
    free(y);
    return s;
}

static double emb_dist(const double *x, size_t dim, size_t m, size_t tau, size_t a, size_t b)
{
    double acc = 0.0;
    for (size_t l = 0; l < m; l++)
        for (size_t c = 0; c < dim; c++) {
            double d = x[(a + l * tau) * dim + c] - x[(b + l * tau) * dim + c];
            acc += d * d;
        }
    return sqrt(acc);
}

/* Steps (Rosenstein et al. 1993, section 3): embed; for each point j that can be
 * followed k_hi steps, its nearest neighbour j' with |j - j'| > theiler that can also
 * be followed; <ln d_j(k)> over the pairs with d_j(k) > 0; least-squares slope over
 * k_lo..k_hi, divided by dt. O(M^2) neighbour search (chosen: exact and simple; the
 * series of the tests have a few thousand points). */
spall_status spall_lyapunov_rosenstein(const double *x, size_t n, size_t dim, size_t m, size_t tau, double dt,
                                       size_t theiler, size_t k_lo, size_t k_hi, double *lambda, double *curve)
{
    if (!x || !lambda) return SPALL_ERROR(SPALL_EINVAL, "Rosenstein: NULL argument");
    if (dim == 0 || m == 0 || tau == 0)
        return SPALL_ERROR(SPALL_EINVAL, "Rosenstein: dim = %zu, m = %zu, tau = %zu: must be >= 1", dim, m, tau);
    if (!(dt > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "Rosenstein: dt = %g: must be > 0", dt);
    if (k_hi <= k_lo) return SPALL_ERROR(SPALL_EINVAL, "Rosenstein: fit range [%zu, %zu]: need k_lo < k_hi", k_lo, k_hi);
    if (n < (m - 1) * tau + k_hi + theiler + 10)
        return SPALL_ERROR(SPALL_EINVAL, "Rosenstein: %zu samples are too few for m = %zu, tau = %zu, k_hi = %zu", n, m,
                           tau, k_hi);
    const size_t M = n - (m - 1) * tau; /* embedded points */
    const size_t J = M - k_hi;          /* points that can be followed k_hi steps */
    double *sum = calloc(2 * (k_hi + 1), sizeof *sum);
    if (!sum) return SPALL_ERROR(SPALL_ENOMEM, "Rosenstein: accumulators");
    double *cnt = sum + k_hi + 1;
    for (size_t j = 0; j < J; j++) {
        double best = INFINITY;
        size_t jb = SIZE_MAX;
        for (size_t i = 0; i < J; i++) {
            if ((i > j ? i - j : j - i) <= theiler) continue;
            double d = emb_dist(x, dim, m, tau, i, j);
            if (d > 0.0 && d < best) {
                best = d;
                jb = i;
            }
        }
        if (jb == SIZE_MAX) continue;
        for (size_t k = 0; k <= k_hi; k++) {
            double d = emb_dist(x, dim, m, tau, j + k, jb + k);
            if (d > 0.0) {
                sum[k] += log(d);
                cnt[k] += 1.0;
            }
        }
    }
    spall_status s = SPALL_OK;
    double sk = 0, sy = 0, skk = 0, sky = 0, np = 0;
    for (size_t k = 0; k <= k_hi; k++) {
        double v = cnt[k] > 0 ? sum[k] / cnt[k] : NAN;
        if (curve) curve[k] = v;
        if (k >= k_lo && cnt[k] > 0) {
            sk += (double)k;
            sy += v;
            skk += (double)k * (double)k;
            sky += (double)k * v;
            np += 1.0;
        }
    }
    double den = np * skk - sk * sk;
    if (np < 2 || den <= 0.0)
        s = SPALL_ERROR(SPALL_ENOCONV, "Rosenstein: no neighbour pairs to fit (all points coincide?)");
    else
        *lambda = (np * sky - sk * sy) / den / dt;
    free(sum);
    return s;
}

typedef struct peak {
    double p;
    size_t k;
} peak;

static int cmp_peak_desc(const void *a, const void *b)
{
    double x = ((const peak *)a)->p, y = ((const peak *)b)->p;
    return (x < y) - (x > y);
}

/* Steps: remove the mean, Hann window, |FFT|^2 (FFTW r2c), local maxima sorted by power,
 * the n_lines strongest with +-3 bins each (main lobe of the Hann window is +-2 bins),
 * fraction of the total power (bins 1..n/2). */
spall_status spall_spectrum_line_fraction(const double *x, size_t n, size_t n_lines, double *fraction)
{
    if (!x || !fraction) return SPALL_ERROR(SPALL_EINVAL, "line fraction: NULL argument");
    if (n < 64) return SPALL_ERROR(SPALL_EINVAL, "line fraction: %zu samples: need at least 64", n);
    if (n_lines == 0) return SPALL_ERROR(SPALL_EINVAL, "line fraction: n_lines = 0: must be >= 1");
    size_t nb = n / 2 + 1;
    double *in = fftw_malloc(n * sizeof *in);
    fftw_complex *outc = fftw_malloc(nb * sizeof *outc);
    double *pw = malloc(nb * sizeof *pw);
    peak *pk = malloc(nb * sizeof *pk);
    unsigned char *used = calloc(nb, 1);
    spall_status s = SPALL_OK;
    if (!in || !outc || !pw || !pk || !used) {
        s = SPALL_ERROR(SPALL_ENOMEM, "line fraction: %zu samples", n);
        goto out;
    }
    double mean = 0.0;
    for (size_t i = 0; i < n; i++) mean += x[i];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++) in[i] = (x[i] - mean) * (0.5 - 0.5 * cos(2.0 * M_PI * (double)i / (double)n));
    fftw_plan plan = fftw_plan_dft_r2c_1d((int)n, in, outc, FFTW_ESTIMATE);
    if (!plan) {
        s = SPALL_ERROR(SPALL_EINTERNAL, "line fraction: FFTW plan failed");
        goto out;
    }
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    double total = 0.0;
    pw[0] = 0.0;
    for (size_t k = 1; k < nb; k++) {
        pw[k] = outc[k][0] * outc[k][0] + outc[k][1] * outc[k][1];
        total += pw[k];
    }
    size_t npk = 0;
    for (size_t k = 1; k + 1 < nb; k++)
        if (pw[k] > pw[k - 1] && pw[k] >= pw[k + 1]) pk[npk++] = (peak){pw[k], k};
    qsort(pk, npk, sizeof *pk, cmp_peak_desc);
    double in_lines = 0.0;
    for (size_t i = 0; i < npk && i < n_lines; i++) {
        size_t lo = pk[i].k > 3 ? pk[i].k - 3 : 1, hi = pk[i].k + 3 < nb ? pk[i].k + 3 : nb - 1;
        for (size_t k = lo; k <= hi; k++)
            if (!used[k]) {
                used[k] = 1;
                in_lines += pw[k];
            }
    }
    *fraction = total > 0.0 ? in_lines / total : 0.0;
out:
    fftw_free(in);
    fftw_free(outc);
    free(pw);
    free(pk);
    free(used);
    return s;
}
