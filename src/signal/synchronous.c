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
    double a = fmod(0.5 * theta / SPALL_PI * m * m, 2.0) * SPALL_PI * s;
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

spall_status spall_synchronous_remove(const double *x, size_t n, double fs, double f0, double *y)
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
    double *w = malloc(n * sizeof *w), *cr = malloc(nt * sizeof *cr), *ci = malloc(nt * sizeof *ci);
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
    for (size_t i = 0; i < n; i++) {
        w[i] = 0.5 - 0.5 * cos(2.0 * SPALL_PI * ((double)i + 0.5) / (double)n);
        wsum += w[i];
    }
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
    free(w);
    free(cr);
    free(ci);
    return st;
}
