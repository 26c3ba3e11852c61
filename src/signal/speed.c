/* spall: the actual shaft speed from a record's spectrum near a nominal speed (harmonic sum).
 *
 * Test rigs run 1-2 % off their nameplate speed (an induction motor's slip), which moves
 * every fault line by as much. Steps:
 *  0. the band below (K + 1) f0 (1 + s) only: the FFT of the m = spall_fft_good_size(n)
 *     samples zeroed above it and transformed back at about 2.5 times that rate (exact
 *     band limit: the bins keep their frequencies k fs/m);
 *  1. Hann window over those samples, zero-padded 4 times (chosen: a
 *     quarter-bin grid, so that linear interpolation of the amplitude is close to the
 *     continuous spectrum), single-sided amplitude A(f);
 *  2. for each candidate f in [f0 (1 - s), f0 (1 + s)] on a grid of a twentieth of the
 *     padded bin divided by K: S(f) = sum_{k=1..K} A(k f) / max A over harmonic k's window
 *     [k f0 (1 - s), k f0 (1 + s)] - each harmonic counts at most 1, so one strong line (an
 *     electrical 2 x line frequency near 2 x shaft) cannot decide alone;
 *  3. f_est = the maximum of S, refined by a parabola through it and its two neighbours;
 *  4. lines = the harmonics whose amplitude at k f_est is 20 dB above the median of their
 *     window: with fewer than 2 the estimate rests on no shaft line and callers ignore it.
 * A harmonic-sum ("harmonic product/sum spectrum") pitch estimate: Schroeder, J. Acoust. Soc.
 * Am. 43 (1968) 829; Noll, Proc. Symp. Computer Processing in Communications (1969). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

#define SPEED_PAD 4   /* zero padding factor (chosen) */
#define SPEED_GRID 20 /* candidates per padded bin per harmonic (chosen) */

#define SPEED_LINE_RATIO                                                                           \
    10.0 /* a harmonic "stands out" 20 dB above its window's median (chosen)                       \
          */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double amp_at(const double *a, size_t nb, double df, double f)
{
    double u = f / df;
    if (u < 0) return 0.0;
    size_t i = (size_t)u;
    if (i + 1 >= nb) return 0.0;
    double t = u - (double)i;
    return a[i] * (1.0 - t) + a[i + 1] * t;
}

spall_status spall_shaft_speed_estimate(const double *x, size_t n, double fs, double f0,
                                        double search, int harmonics, spall_speed_estimate *out)
{
    if (!x || !out) return SPALL_ERROR(SPALL_EINVAL, "shaft speed estimate: NULL argument");
    if (!(fs > 0) || !(f0 > 0) || !(search > 0 && search < 0.5) || harmonics < 1 || harmonics > 64)
        return SPALL_ERROR(
            SPALL_EINVAL,
            "shaft speed estimate: fs = %g Hz, f0 = %g Hz, search = %g, harmonics = %d: "
            "need fs > 0, f0 > 0, 0 < search < 0.5, 1 <= harmonics <= 64",
            fs, f0, search, harmonics);
    if (harmonics * f0 * (1 + search) >= fs / 2)
        return SPALL_ERROR(SPALL_ERANGE,
                           "shaft speed estimate: harmonic %d of %g Hz is above the Nyquist "
                           "frequency %g Hz",
                           harmonics, f0, fs / 2);
    size_t m = spall_fft_good_size(n);
    if (m < 16)
        return SPALL_ERROR(SPALL_EINVAL, "shaft speed estimate: %zu samples; need at least 16", n);
    size_t N, nb;
    double df;
    /* the record must resolve the shaft line from its neighbours at +-search */
    if (fs / (double)m > search * f0)
        return SPALL_ERROR(SPALL_ERANGE,
                           "shaft speed estimate: %zu samples at %g Hz resolve %g Hz, "
                           "wider than the +-%g %% search around %g Hz: the record is too short",
                           m, fs, fs / (double)m, 100 * search, f0);
    /* step 0: the band below (K + 1) f0 (1 + s) only, resampled to about 2.5 times that
     * rate by zeroing the FFT above it (an exact band limit, no aliasing) */
    double *xb = NULL;
    {
        double fmax = (harmonics + 1) * f0 * (1 + search);
        size_t D = (size_t)floor(fs / (2.5 * fmax));
        size_t m2 = D >= 2 ? spall_fft_good_size(m / D) : m;
        xb = fftw_malloc(m * sizeof *xb);
        fftw_complex *Xf = fftw_malloc((m / 2 + 1) * sizeof *Xf);
        fftw_plan p1 = NULL, p2 = NULL;
        if (xb && Xf) p1 = spall_plan_make_locked(SPALL_PLAN_R2C, m, xb, Xf);
        if (p1 && m2 != m) p2 = spall_plan_make_locked(SPALL_PLAN_C2R, m2, Xf, xb);
        if (!xb || !Xf || !p1 || (m2 != m && !p2)) {
            if (p1) spall_plan_destroy_locked(p1);
            if (p2) spall_plan_destroy_locked(p2);
            fftw_free(Xf);
            fftw_free(xb);
            return SPALL_ERROR(SPALL_ENOMEM, "shaft speed estimate: transforms of %zu points", m);
        }
        double mean = 0.0;
        for (size_t i = 0; i < m; i++)
            mean += x[i];
        mean /= (double)m;
        for (size_t i = 0; i < m; i++)
            xb[i] = x[i] - mean;
        if (m2 != m) {
            fftw_execute(p1);
            size_t B = (size_t)floor(fmax * (double)m / fs);
            for (size_t k = 0; k <= m2 / 2; k++) {
                double g = (k > 0 && k <= B) ? 1.0 / (double)m : 0.0;
                Xf[k][0] *= g;
                Xf[k][1] *= g;
            }
            fftw_execute(p2); /* xb[0..m2-1]: the same signal at fs m2/m */
            fs = fs * (double)m2 / (double)m;
            m = m2;
        }
        spall_plan_destroy_locked(p1);
        if (p2) spall_plan_destroy_locked(p2);
        fftw_free(Xf);
    }
    x = xb;
    N = SPEED_PAD * m;
    nb = N / 2 + 1;
    df = fs / (double)N;
    double *w = malloc(m * sizeof *w), *a = malloc(nb * sizeof *a);
    double *in = fftw_malloc(N * sizeof *in);
    fftw_complex *X = fftw_malloc(nb * sizeof *X);
    spall_status st = SPALL_OK;
    fftw_plan plan = NULL;
    if (!w || !a || !in || !X) {
        st = SPALL_ERROR(SPALL_ENOMEM, "shaft speed estimate: spectrum of %zu points", N);
        goto done;
    }
    if ((st = spall_window_fill("hann", m, w))) goto done;
    memset(in, 0, N * sizeof *in);
    plan = spall_plan_make_locked(SPALL_PLAN_R2C, N, in, X);
    if (!plan) {
        st = SPALL_ERROR(SPALL_EINTERNAL, "FFTW could not plan an r2c transform of n = %zu", N);
        goto done;
    }
    /* the plan may have written into in: fill after planning (x is mean-free) */
    for (size_t i = 0; i < N; i++)
        in[i] = i < m ? x[i] * w[i] : 0.0;
    fftw_execute(plan);
    for (size_t k = 0; k < nb; k++)
        a[k] = hypot(X[k][0], X[k][1]);
    /* step 2: each harmonic's largest amplitude in its window, then the sum on the grid */
    double norm[64];
    for (int k = 1; k <= harmonics; k++) {
        size_t lo = (size_t)floor(k * f0 * (1 - search) / df),
               hi = (size_t)ceil(k * f0 * (1 + search) / df);
        double mx = 0.0;
        for (size_t i = lo; i <= hi && i < nb; i++)
            if (a[i] > mx) mx = a[i];
        norm[k - 1] = mx > 0 ? 1.0 / mx : 0.0;
    }
    double step = df / (SPEED_GRID * harmonics);
    size_t ng = (size_t)ceil(2 * search * f0 / step) + 1;
    double *S = malloc(ng * sizeof *S);
    if (!S) {
        st = SPALL_ERROR(SPALL_ENOMEM, "shaft speed estimate: %zu candidates", ng);
        goto done;
    }
    size_t gb = 0;
    for (size_t g = 0; g < ng; g++) {
        double f = f0 * (1 - search) + (double)g * step, sum = 0.0;
        for (int k = 1; k <= harmonics; k++)
            sum += amp_at(a, nb, df, k * f) * norm[k - 1];
        S[g] = sum;
        if (sum > S[gb]) gb = g;
    }
    /* step 3: parabola through the maximum and its neighbours */
    double shift = 0.0;
    if (gb > 0 && gb + 1 < ng) {
        double den = S[gb - 1] - 2 * S[gb] + S[gb + 1];
        if (den < 0) shift = 0.5 * (S[gb - 1] - S[gb + 1]) / den;
    }
    double best = S[gb], fb = f0 * (1 - search) + (double)gb * step;
    free(S);
    out->f_hz = fb + shift * step;
    /* step 4: which harmonics stand out - the amplitude at k f_est against the median of
     * harmonic k's window (SPEED_LINE_RATIO, chosen: 20 dB) */
    out->lines = 0;
    for (int k = 1; k <= harmonics; k++) {
        size_t lo = (size_t)floor(k * f0 * (1 - search) / df),
               hi = (size_t)ceil(k * f0 * (1 + search) / df);
        if (hi >= nb) hi = nb - 1;
        size_t cnt = hi >= lo ? hi - lo + 1 : 0;
        if (cnt < 3) continue;
        double *tmp = malloc(cnt * sizeof *tmp);
        if (!tmp) continue;
        memcpy(tmp, a + lo, cnt * sizeof *tmp);
        qsort(tmp, cnt, sizeof *tmp, cmp_double);
        double med = tmp[cnt / 2];
        free(tmp);
        if (amp_at(a, nb, df, k * out->f_hz) > SPEED_LINE_RATIO * med) out->lines++;
    }
    out->rpm = 60.0 * out->f_hz;
    out->score = best / harmonics;
    out->harmonics = harmonics;
    out->search = search;
    out->at_edge = fabs(out->f_hz - f0) > 0.98 * search * f0;
done:
    if (plan) spall_plan_destroy_locked(plan);
    free(w);
    free(a);
    fftw_free(in);
    fftw_free(X);
    fftw_free(xb);
    return st;
}
