/* spall: removal of the part of a record that is periodic at a known period.
 *
 * The part of x periodic with fundamental f0 is its Fourier series at the harmonics k f0,
 * k = 1 .. K (k f0 < fs/2): the time-synchronous average at period 1/f0, here computed in the
 * frequency domain, so that the period need not be a whole number of samples (Randall &
 * Antoni 2011, sec. 3.1: synchronous averaging removes the discrete components of one
 * period; McFadden 1987 for the comb-filter view). Each coefficient is the Hann-weighted
 * DTFT of x at k f0, c_k = 2 sum w_i x_i e^(-j theta i k) / sum w_i with theta = 2 pi f0 / fs
 * (the window keeps the estimate of one harmonic free of its neighbours' leakage when the
 * record holds a non-integer number of periods), and the synthesis sum_k Re(c_k e^(j theta i k))
 * is subtracted; a second pass takes what the first left. Both the K coefficients and the n
 * samples of the synthesis come from Bluestein's chirp-z transform, i k = (i^2 + k^2 -
 * (k - i)^2) / 2, as circular convolutions of length L >= n + K - 1 by FFT: O(L log L). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

/* e^(j s theta m^2 / 2), the phase reduced exactly: m^2 mod (2 P) for theta = 2 pi / P is not
 * available for non-integer P, so the product is reduced modulo 2 in double precision (error
 * about 1e-16 theta m^2 / 2, 3e-7 rad for m = 1e6 at theta = 0.01). */
static void chirp(double theta, double m, double s, double *re, double *im)
{
    /* t mod 2 as t - 2 floor(t / 2): exact for 0 <= t < 2^53, the value fmod gives */
    double t = 0.5 * theta / SPALL_PI * m * m;
    double a = (t < 9007199254740992.0 ? t - 2.0 * floor(0.5 * t) : fmod(t, 2.0)) * SPALL_PI * s;
    *re = cos(a);
    *im = sin(a);
}

static size_t next_fast(size_t n)
{
    size_t m = 1;
    while (m < n) m <<= 1;
    size_t best = m; /* a 2^a 3^b length may be shorter */
    for (size_t p3 = 1; p3 <= n * 3; p3 *= 3)
        for (size_t p = p3; p < best; p <<= 1)
            if (p >= n) {
                best = p;
                break;
            }
    return best;
}

/* out = IFFT(FFT(in) . B) / L in place (B already transformed). */
static void convolve(fftw_plan fwd, fftw_plan bwd, fftw_complex *A, fftw_complex *B, size_t L)
{
    fftw_execute_dft(fwd, A, A);
    for (size_t q = 0; q < L; q++) {
        double ar = A[q][0], ai = A[q][1];
        A[q][0] = (ar * B[q][0] - ai * B[q][1]) / (double)L;
        A[q][1] = (ar * B[q][1] + ai * B[q][0]) / (double)L;
    }
    fftw_execute_dft(bwd, A, A);
}

static spall_status sync_remove(const double *x, size_t n, double fs, double f0, double *y,
                                const double *hann);

/* The periodic Hann window w_i = 0.5 - 0.5 cos(2 pi (i + 1/2) / n) of the estimates. */
static double *hann_new(size_t n)
{
    double *w = malloc(n * sizeof *w);
    if (w)
        for (size_t i = 0; i < n; i++) w[i] = 0.5 - 0.5 * cos(2.0 * SPALL_PI * ((double)i + 0.5) / (double)n);
    return w;
}

spall_status spall_synchronous_remove(const double *x, size_t n, double fs, double f0, double *y)
{
    return sync_remove(x, n, fs, f0, y, NULL);
}

/* hann: the window of length n when the caller has it (a periodic removal at several
 * fundamentals), else NULL */
static spall_status sync_remove(const double *x, size_t n, double fs, double f0, double *y,
                                const double *hann)
{
    if (!x || !y) return SPALL_ERROR(SPALL_EINVAL, "NULL argument (x %p, y %p)", (const void *)x, (void *)y);
    if (n < 16) return SPALL_ERROR(SPALL_EINVAL, "synchronous removal of %zu samples: need >= 16", n);
    if (!(fs > 0.0) || !(f0 > 0.0) || !isfinite(f0) || !isfinite(fs))
        return SPALL_ERROR(SPALL_ERANGE, "synchronous removal at f0 = %g Hz, fs = %g Hz: need both > 0",
                           f0, fs);
    if (f0 * (double)n / fs < 2.0)
        return SPALL_ERROR(SPALL_ERANGE,
                           "synchronous removal at f0 = %g Hz: the record (%g s) must hold >= 2 periods",
                           f0, (double)n / fs);
    if (x != y) memmove(y, x, n * sizeof *y);
    size_t K = (size_t)floor(0.5 * fs / f0);
    if (K > 0 && (double)K * f0 >= 0.5 * fs) K--;
    if (K == 0) return SPALL_OK;
    double theta = 2.0 * SPALL_PI * f0 / fs;
    size_t L = next_fast(n + K);
    fftw_complex *A = fftw_malloc(L * sizeof *A), *Ba = fftw_malloc(L * sizeof *Ba),
                 *Bs = fftw_malloc(L * sizeof *Bs);
    size_t nt = n > K + 1 ? n : K + 1; /* chirp table e^(j theta m^2 / 2), m < nt */
    double *wown = hann ? NULL : hann_new(n), *cr = malloc(nt * sizeof *cr), *ci = malloc(nt * sizeof *ci);
    const double *w = hann ? hann : wown;
    fftw_plan fwd = NULL, bwd = NULL;
    spall_status st = SPALL_OK;
    if (!A || !Ba || !Bs || !w || !cr || !ci) {
        st = SPALL_ERROR(SPALL_ENOMEM,
                         "synchronous removal of %zu samples: out of memory (%zu bytes asked)", n,
                         3 * L * sizeof *A + (n + 2 * nt) * sizeof *w);
        goto done;
    }
    fwd = spall_plan_make_locked(SPALL_PLAN_C2C_FWD, L, A, A);
    bwd = spall_plan_make_locked(SPALL_PLAN_C2C_BWD, L, A, A);
    if (!fwd || !bwd) {
        st = SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan transforms of length %zu", L);
        goto done;
    }
    double wsum = 0.0;
    for (size_t i = 0; i < n; i++) wsum += w[i];
    /* kernels, placed circularly and transformed once: analysis b_m = e^(+j theta m^2/2) for
     * m = -(n-1) .. K; synthesis conj(b_m) for m = -K .. n-1 */
    for (size_t m = 0; m < nt; m++) chirp(theta, (double)m, 1.0, &cr[m], &ci[m]);
    memset(Ba, 0, L * sizeof *Ba);
    memset(Bs, 0, L * sizeof *Bs);
    for (size_t m = 0; m < n || m <= K; m++) {
        double re = cr[m], im = ci[m];
        if (m <= K) {
            Ba[m][0] = re;
            Ba[m][1] = im;
        }
        if (m > 0 && m < n) {
            Ba[L - m][0] = re;
            Ba[L - m][1] = im;
        }
        if (m < n) {
            Bs[m][0] = re;
            Bs[m][1] = -im;
        }
        if (m > 0 && m <= K) {
            Bs[L - m][0] = re;
            Bs[L - m][1] = -im;
        }
    }
    fftw_execute_dft(fwd, Ba, Ba);
    fftw_execute_dft(fwd, Bs, Bs);
    for (int pass = 0; pass < 2; pass++) {
        /* analysis: X_k = e^(-j theta k^2/2) sum_i (w_i y_i e^(-j theta i^2/2)) b_(k-i) */
        memset(A, 0, L * sizeof *A);
        for (size_t i = 0; i < n; i++) { /* e^(-j theta i^2/2) = conj of the table */
            A[i][0] = w[i] * y[i] * cr[i];
            A[i][1] = -w[i] * y[i] * ci[i];
        }
        convolve(fwd, bwd, A, Ba, L);
        /* c_k = 2 X_k / sum w (k >= 1); the synthesis input a'_k = c_k e^(+j theta k^2/2):
         * the two chirps cancel, a'_k = 2 C_k / sum w */
        double g = 2.0 / wsum;
        A[0][0] = A[0][1] = 0.0;
        for (size_t k = 1; k <= K; k++) {
            A[k][0] *= g;
            A[k][1] *= g;
        }
        memset(A + K + 1, 0, (L - K - 1) * sizeof *A);
        /* synthesis: s_i = Re e^(j theta i^2/2) sum_k a'_k conj(b)_(i-k) */
        convolve(fwd, bwd, A, Bs, L);
        for (size_t i = 0; i < n; i++) y[i] -= A[i][0] * cr[i] - A[i][1] * ci[i];
    }
done:
    spall_plan_destroy_locked(fwd);
    spall_plan_destroy_locked(bwd);
    fftw_free(A);
    fftw_free(Ba);
    fftw_free(Bs);
    free(wown);
    free(cr);
    free(ci);
    return st;
}

/* Energy of the Hann-windowed spectrum P at the bins nearest the harmonics k f0 (k >= 1,
 * below fs / 2): the share of x that a removal at f0 would take, for ordering. */
static double comb_energy(const double *P, size_t nb, size_t n, double fs, double f0)
{
    double e = 0.0, d = f0 * (double)n / fs; /* harmonic spacing in bins */
    for (double b = d; b < (double)(nb - 1); b += d) {
        size_t k = (size_t)(b + 0.5);
        e += P[k];
    }
    return e;
}

static int gcd(int a, int b)
{
    while (b) {
        int t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* Sub-harmonic lines of f1 at order m: the Hann spectrum P summed at the bins of k f1 / m
 * for k prime to m (the lines of a motion of period m / f1 that no shorter period holds),
 * over its sum at the midpoints (k + 1/2) f1 / m. Near 1 without such lines; 0 when they are
 * closer than two bins. A screen only: a few strong lines of other origin near the grid
 * can pass it. */
static double subharmonic_ratio(const double *P, size_t nb, size_t n, double fs, double f1, int m)
{
    double d = f1 / (double)m * (double)n / fs, on = 0.0, off = 0.0;
    if (d < 2.0) return 0.0;
    int k = 1;
    for (double b = d; b + 0.5 * d < (double)(nb - 1); b += d, k++) {
        if (gcd(k, m) != 1) continue;
        on += P[(size_t)(b + 0.5)];
        off += P[(size_t)(b + 0.5 * d + 0.5)];
    }
    return off > 0.0 ? on / off : 0.0;
}

static double energy(const double *y, size_t n)
{
    double e = 0.0;
    for (size_t i = 0; i < n; i++) e += y[i] * y[i];
    return e;
}

spall_status spall_periodic_remove(const double *x, size_t n, double fs, const double *f0, int nf,
                                   double sub_f, int sub_max, double *y, double *removed,
                                   int *sub_order)
{
    if (sub_order) *sub_order = 1;
    if (!x || !y || (nf > 0 && !f0))
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (x %p, f0 %p, y %p)", (const void *)x,
                           (const void *)f0, (void *)y);
    if (nf < 0 || nf > SPALL_PERIODIC_MAX / 2 || sub_max < 0 || sub_max > SPALL_PERIODIC_MAX / 2)
        return SPALL_ERROR(SPALL_ERANGE,
                           "periodic removal at %d periods and sub-harmonics up to %d: need 0 .. %d each",
                           nf, sub_max, SPALL_PERIODIC_MAX / 2);
    if (n < 16) return SPALL_ERROR(SPALL_EINVAL, "periodic removal of %zu samples: need >= 16", n);
    for (int q = 0; q < nf; q++)
        if (!(f0[q] > 0.0) || !isfinite(f0[q]))
            return SPALL_ERROR(SPALL_ERANGE, "periodic removal: fundamental %d is %g Hz, need > 0", q,
                               f0[q]);
    if (sub_max > 0 && (!(sub_f > 0.0) || !isfinite(sub_f)))
        return SPALL_ERROR(SPALL_ERANGE, "periodic removal: sub-harmonic base %g Hz, need > 0", sub_f);
    if (x != y) memmove(y, x, n * sizeof *y);
    double e0 = 0.0;
    for (size_t i = 0; i < n; i++) e0 += y[i] * y[i];
    size_t nb = n / 2 + 1;
    double *buf = fftw_malloc(n * sizeof *buf), *P = malloc(nb * sizeof *P);
    fftw_complex *X = fftw_malloc(nb * sizeof *X);
    fftw_plan p = NULL;
    double *t = NULL, *hw = NULL; /* hw: the Hann window, shared by every removal below */
    spall_status st = SPALL_OK;
    if (!buf || !P || !X) {
        st = SPALL_ERROR(SPALL_ENOMEM, "periodic removal of %zu samples: out of memory", n);
        goto done;
    }
    if (!(p = spall_plan_make_locked(SPALL_PLAN_R2C, n, buf, X))) {
        st = SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan a transform of length %zu", n);
        goto done;
    }
    if (!(hw = hann_new(n))) {
        st = SPALL_ERROR(SPALL_ENOMEM, "periodic removal of %zu samples: out of memory", n);
        goto done;
    }
    for (size_t i = 0; i < n; i++) buf[i] = y[i] * hw[i];
    fftw_execute(p);
    for (size_t k = 0; k < nb; k++) P[k] = X[k][0] * X[k][0] + X[k][1] * X[k][1];
    /* period-m parts of sub_f: an order m whose sub-harmonic lines the spectrum shows
     * (screen), taken when removing the part periodic at m / sub_f from the record with the
     * parts periodic at 1 / sub_f and at every order already taken gone takes more than
     * SPALL_SUBHARMONIC_GAIN times what it takes of white noise, 1.5 / N of the energy for N
     * periods of m / sub_f in the record (a Hann-weighted estimate of each of the fs / (2 f)
     * harmonics takes 3 sigma^2 / n of n sigma^2): what m adds beyond its divisors. Smallest
     * m first; in the end only the orders no larger taken order is a multiple of. */
    int taken[SPALL_PERIODIC_MAX / 2 + 1] = {0}, top = 1;
    for (int m = 2; m <= sub_max; m++) {
        double fm = sub_f / (double)m, periods = fm * (double)n / fs;
        if (periods < 2.0 || subharmonic_ratio(P, nb, n, fs, sub_f, m) < SPALL_SUBHARMONIC_RATIO)
            continue;
        if (!t) {
            if (!(t = malloc(2 * n * sizeof *t))) {
                st = SPALL_ERROR(SPALL_ENOMEM, "periodic removal of %zu samples: out of memory", n);
                goto done;
            }
            if ((st = sync_remove(y, n, fs, sub_f, t, hw))) goto done;
        }
        double *t1 = t + n;
        if ((st = sync_remove(t, n, fs, fm, t1, hw))) goto done;
        double e1 = energy(t, n), e2 = energy(t1, n);
        if (!(e1 > 0.0 && (e1 - e2) / e1 > SPALL_SUBHARMONIC_GAIN * 1.5 / periods)) continue;
        memcpy(t, t1, n * sizeof *t);
        taken[m] = 1;
        top = m;
    }
    for (int m = 2; m <= sub_max; m++)
        for (int u = m + 1; u <= sub_max && taken[m]; u++)
            if (taken[u] && u % m == 0) taken[m] = 0;
    if (sub_order) *sub_order = top;
    double fl[SPALL_PERIODIC_MAX];
    int nl = 0;
    for (int q = 0; q < nf; q++) fl[nl++] = f0[q];
    for (int m = sub_max; m >= 2; m--)
        if (taken[m]) fl[nl++] = sub_f / (double)m;
    if (sub_max > 0 && top == 1) fl[nl++] = sub_f;
    /* order: the fundamental whose harmonics hold the most energy first, so that a weak set
     * is not estimated through the leakage of a strong one it does not contain */
    int order[SPALL_PERIODIC_MAX];
    double ce[SPALL_PERIODIC_MAX];
    for (int q = 0; q < nl; q++) {
        order[q] = q;
        ce[q] = comb_energy(P, nb, n, fs, fl[q]);
    }
    for (int i = 1; i < nl; i++) /* insertion sort, descending comb energy */
        for (int j = i; j > 0 && ce[order[j]] > ce[order[j - 1]]; j--) {
            int o = order[j];
            order[j] = order[j - 1];
            order[j - 1] = o;
        }
    for (int i = 0; i < nl; i++) {
        double fq = fl[order[i]];
        if (fq * (double)n / fs < 2.0) continue; /* fewer than two periods: nothing to average */
        if ((st = sync_remove(y, n, fs, fq, y, hw))) goto done;
    }
    if (removed) {
        double e1 = 0.0;
        for (size_t i = 0; i < n; i++) e1 += y[i] * y[i];
        *removed = e0 > 0.0 ? 1.0 - e1 / e0 : 0.0;
    }
done:
    free(t);
    free(hw);
    spall_plan_destroy_locked(p);
    fftw_free(buf);
    fftw_free(X);
    free(P);
    return st;
}
