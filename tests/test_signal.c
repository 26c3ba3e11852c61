/* Tests of the signal library against closed forms and slow references:
 * bin-centred tones under every window (Harris 1978), Parseval, a naive O(n^2) DFT for odd and
 * prime n, the Welch PSD of white noise (2 s^2/fs), the zero-phase band-pass gain (Butterworth
 * |H|^2 closed form), the envelope and squared-envelope spectrum of an AM carrier (closed form
 * derived in docs/parts/signal.md), pre-whitening, statistics of known sequences, error paths. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "spall/signal.h"

#define PI 3.14159265358979323846

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return ((double)(rng_state >> 11) + 0.5) / 9007199254740992.0;
}
static double grand(void)
{
    return sqrt(-2.0 * log(urand())) * cos(2.0 * PI * urand());
}

/* A tone of amplitude A at bin m reads A under every registered window (coherent gain). */
static void test_tone_all_windows(void)
{
    const size_t ns[2] = {4096, 1001};
    for (int t = 0; t < 2; t++) {
        size_t n = ns[t], m = 173;
        double A = 2.385, ph = 0.7, dc = 0.31;
        double *x = malloc(n * sizeof *x), *amp = malloc((n / 2 + 1) * sizeof *amp);
        for (size_t i = 0; i < n; i++)
            x[i] = dc + A * cos(2.0 * PI * (double)m * (double)i / (double)n + ph);
        for (size_t w = 0; w < spall_window_count(); w++) {
            spall_spectrum *s = NULL;
            char what[96];
            CHECK_INT("spectrum_create", SPALL_OK,
                      spall_spectrum_create(n, spall_window_at(w)->name, &s));
            spall_spectrum_amplitude(s, x, amp);
            snprintf(what, sizeof what, "tone amplitude, %s window, n = %zu",
                     spall_window_at(w)->name, n);
            CHECK_CLOSE(what, A, amp[m], 1e-12);
            snprintf(what, sizeof what, "DC reads the mean, %s window, n = %zu",
                     spall_window_at(w)->name, n);
            CHECK_CLOSE(what, dc, amp[0], 1e-11);
            spall_spectrum_free(s);
        }
        free(x);
        free(amp);
    }
}

/* Parseval (rect window): mean(x^2) = A0^2 + sum_{0<k<n/2} A_k^2 / 2 + A_{n/2}^2. */
static void test_parseval(void)
{
    size_t n = 2048;
    double *x = malloc(n * sizeof *x), *amp = malloc((n / 2 + 1) * sizeof *amp), e = 0.0, s = 0.0;
    for (size_t i = 0; i < n; i++) {
        x[i] = 0.37 + 1.9 * grand();
        e += x[i] * x[i];
    }
    e /= (double)n;
    spall_spectrum *sp = NULL;
    spall_spectrum_create(n, "rect", &sp);
    spall_spectrum_amplitude(sp, x, amp);
    s = amp[0] * amp[0] + amp[n / 2] * amp[n / 2];
    for (size_t k = 1; k < n / 2; k++)
        s += 0.5 * amp[k] * amp[k];
    CHECK_CLOSE("Parseval: mean square from the amplitude spectrum", e, s, 1e-12);
    spall_spectrum_free(sp);

    /* Welch with one rect segment of the whole record: sum(P) df = variance exactly. */
    spall_welch *w = NULL;
    double *psd = malloc((n / 2 + 1) * sizeof *psd), var = 0.0, mean = 0.0, sp2 = 0.0, fs = 2.385e3;
    for (size_t i = 0; i < n; i++)
        mean += x[i] / (double)n;
    for (size_t i = 0; i < n; i++)
        var += (x[i] - mean) * (x[i] - mean) / (double)n;
    spall_welch_create(n, 0.0, "rect", &w);
    size_t K = 0;
    spall_welch_psd(w, x, n, fs, psd, &K);
    for (size_t k = 0; k <= n / 2; k++)
        sp2 += psd[k] * fs / (double)n;
    CHECK_INT("Welch: one segment", 1, (long)K);
    CHECK_CLOSE("Parseval: Welch sum(P) df = variance", var, sp2, 1e-12);
    spall_welch_free(w);
    free(psd);
    free(x);
    free(amp);
}

/* FFT amplitude spectrum vs a naive DFT (long double sums) for odd and prime n. */
static void test_naive_dft(void)
{
    const size_t ns[3] = {1009, 999, 97};
    for (int t = 0; t < 3; t++) {
        size_t n = ns[t];
        double *x = malloc(n * sizeof *x), *w = malloc(n * sizeof *w),
               *amp = malloc((n / 2 + 1) * sizeof *amp);
        for (size_t i = 0; i < n; i++)
            x[i] = grand() + 0.5 * sin(0.1 * (double)i);
        spall_window_fill("hann", n, w);
        long double ws = 0.0L;
        for (size_t i = 0; i < n; i++)
            ws += w[i];
        spall_spectrum *s = NULL;
        spall_spectrum_create(n, "hann", &s);
        spall_spectrum_amplitude(s, x, amp);
        double maxerr = 0.0, maxamp = 0.0;
        for (size_t k = 0; k <= n / 2; k++) {
            long double re = 0.0L, im = 0.0L;
            for (size_t i = 0; i < n; i++) {
                long double ang = -2.0L * 3.141592653589793238462643383279L *
                                  (long double)((k * i) % n) / (long double)n;
                re += (long double)(x[i] * w[i]) * cosl(ang);
                im += (long double)(x[i] * w[i]) * sinl(ang);
            }
            double ref = (double)((k == 0 ? 1.0L : 2.0L) * sqrtl(re * re + im * im) / ws);
            if (fabs(ref - amp[k]) > maxerr) maxerr = fabs(ref - amp[k]);
            if (ref > maxamp) maxamp = ref;
        }
        char what[64];
        snprintf(what, sizeof what, "FFT vs naive DFT, n = %zu: max |err| / max amp", n);
        CHECK_CLOSE_ABS(what, 0.0, maxerr / maxamp, 1e-12);
        spall_spectrum_free(s);
        free(x);
        free(w);
        free(amp);
    }
}

/* White noise of standard deviation s: one-sided PSD = 2 s^2 / fs at every bin. */
static void test_welch_white(void)
{
    size_t n = 1 << 18, nseg = 1024;
    double fs = 5120.0, sd = 2.385;
    double *x = malloc(n * sizeof *x), *psd = malloc((nseg / 2 + 1) * sizeof *psd);
    for (size_t i = 0; i < n; i++)
        x[i] = sd * grand();
    const char *wins[2] = {"hann", "flattop"};
    for (int t = 0; t < 2; t++) {
        spall_welch *w = NULL;
        size_t K = 0;
        spall_welch_create(nseg, 0.5, wins[t], &w);
        spall_welch_psd(w, x, n, fs, psd, &K);
        double m = 0.0;
        for (size_t k = 1; k < nseg / 2; k++)
            m += psd[k] / (double)(nseg / 2 - 1);
        char what[80];
        snprintf(what, sizeof what, "Welch PSD of white noise (%s, %zu segments), V^2/Hz", wins[t],
                 K);
        /* statistical error of the mean over ~5e5 bin-segment values with ~50 % correlation: < 1 %
         */
        CHECK_CLOSE(what, 2.0 * sd * sd / fs, m, 0.02);
        CHECK_INT("Welch segment count (n - nseg)/hop + 1", (long)((n - nseg) / (nseg / 2) + 1),
                  (long)K);
        spall_welch_free(w);
    }
    free(x);
    free(psd);
}

/* Zero-phase band-pass: a bin-centred tone comes out as G(f) times itself, sample by sample
 * (zero phase), with G = 1/(1 + u^(2N)), u = |f^2 - fl fh| / (f (fh - fl)); G(fl) = 1/2. */
static void test_bandpass(void)
{
    size_t n = 8192;
    double fs = 8192.0, fl = 500.0, fh = 1500.0;
    int order = 4;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    spall_filter *f = NULL;
    CHECK_INT("filter_create", SPALL_OK, spall_filter_create(n, &f));
    const double tones[4] = {900.0, 500.0, 3000.0, 100.0};
    for (int t = 0; t < 4; t++) {
        double ft = tones[t];
        for (size_t i = 0; i < n; i++)
            x[i] = 1.3 * cos(2.0 * PI * ft * (double)i / fs + 0.4);
        spall_filter_bandpass(f, x, fs, fl, fh, order, y);
        double u = fabs(ft * ft - fl * fh) / (ft * (fh - fl));
        double G = 1.0 / (1.0 + pow(u, 2.0 * order)), err = 0.0;
        for (size_t i = 0; i < n; i++)
            if (fabs(y[i] - G * x[i]) > err) err = fabs(y[i] - G * x[i]);
        char what[96];
        snprintf(what, sizeof what, "band-pass gain at %g Hz (closed form)", ft);
        CHECK_CLOSE(what, G, spall_bandpass_gain(ft, fl, fh, order), 1e-14);
        snprintf(what, sizeof what, "zero-phase output = G x at %g Hz, max |y - G x|", ft);
        CHECK_CLOSE_ABS(what, 0.0, err, 1e-11); /* FFT round-off, n = 8192 */
    }
    CHECK_CLOSE("gain at the band edge is 1/2 (-6 dB, forward-backward)", 0.5,
                spall_bandpass_gain(fl, fl, fh, order), 1e-15);
    CHECK_CLOSE("gain at the geometric centre is 1", 1.0,
                spall_bandpass_gain(sqrt(fl * fh), fl, fh, order), 1e-15);
    CHECK_TRUE("out of band (3000 Hz) rejected below -60 dB",
               spall_bandpass_gain(3000.0, fl, fh, order) < 1e-3, NULL);
    CHECK_INT("band above fs/2 is refused", SPALL_ERANGE,
              spall_filter_bandpass(f, x, fs, fl, 5000.0, order, y));
    spall_filter_free(f);
    free(x);
    free(y);
}

/* AM carrier x = A (1 + m cos(2 pi fm t)) cos(2 pi fc t): envelope A (1 + m cos), so the
 * envelope spectrum reads m A at fm, and the squared envelope A^2 (1 + m^2/2 + 2 m cos + m^2/2 cos
 * 2) reads 2 m A^2 at fm and m^2 A^2 / 2 at 2 fm. Through a band-pass of gains G0 (fc), G+- (fc +-
 * fm): SES(fm) = A^2 m G0 (G+ + G-), SES(2 fm) = A^2 m^2 G+ G- / 2. */
static void test_am_envelope(void)
{
    double fs = 12000.0, fc = 3000.0, fm = 97.0, m = 0.45, A = 1.7;
    size_t n = 120000; /* df = 0.1 Hz: fc, fm bin-centred */
    size_t kfm = (size_t)(fm * (double)n / fs + 0.5);
    double *x = malloc(n * sizeof *x), *spec = malloc((n / 2 + 1) * sizeof *spec);
    double *env = malloc(n * sizeof *env);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = A * (1.0 + m * cos(2.0 * PI * fm * t)) * cos(2.0 * PI * fc * t + 0.3);
    }
    spall_envelope *e = NULL;
    CHECK_INT("envelope_create", SPALL_OK, spall_envelope_create(n, "hann", &e));
    CHECK_INT("envelope_last before any analytic signal refused", SPALL_EINVAL, spall_envelope_last(e, env));
    spall_envelope_compute(e, x, fs, 0.0, 0.0, 0, env);
    double err = 0.0;
    for (size_t i = 0; i < n; i++) {
        double ref = A * (1.0 + m * cos(2.0 * PI * fm * (double)i / fs));
        if (fabs(env[i] - ref) > err) err = fabs(env[i] - ref);
    }
    CHECK_CLOSE_ABS("envelope = A (1 + m cos): max error", 0.0, err, 1e-10);
    spall_envelope_spectrum(e, x, fs, 0.0, 0.0, 0, 0, spec);
    size_t kmax = 1;
    for (size_t k = 1; k <= n / 2; k++)
        if (spec[k] > spec[kmax]) kmax = k;
    CHECK_CLOSE("envelope spectrum peaks at fm (Hz)", fm, (double)kmax * fs / (double)n, 1e-12);
    CHECK_CLOSE("envelope spectrum at fm = m A", m * A, spec[kfm], 1e-9);
    spall_envelope_spectrum(e, x, fs, 0.0, 0.0, 0, 1, spec);
    CHECK_CLOSE("squared-envelope spectrum at fm = 2 m A^2", 2.0 * m * A * A, spec[kfm], 1e-9);
    CHECK_CLOSE("squared-envelope spectrum at 2 fm = m^2 A^2 / 2", 0.5 * m * m * A * A,
                spec[2 * kfm], 1e-9);
    /* narrow band-pass around the carrier: gains enter as derived above */
    double fl = 2950.0, fh = 3150.0;
    int order = 2;
    double G0 = spall_bandpass_gain(fc, fl, fh, order),
           Gp = spall_bandpass_gain(fc + fm, fl, fh, order),
           Gm = spall_bandpass_gain(fc - fm, fl, fh, order);
    spall_envelope_spectrum(e, x, fs, fl, fh, order, 1, spec);
    CHECK_CLOSE("band-passed SES at fm = A^2 m G0 (G+ + G-)", A * A * m * G0 * (Gp + Gm), spec[kfm],
                1e-9);
    CHECK_CLOSE("band-passed SES at 2 fm = A^2 m^2 G+ G- / 2", 0.5 * A * A * m * m * Gp * Gm,
                spec[2 * kfm], 1e-9);
    {
        /* the envelope left by the SES call is the band's envelope, bit for bit */
        double *env2 = malloc(n * sizeof *env2);
        long differ = -1;
        if (env2 && spall_envelope_last(e, env2) == SPALL_OK &&
            spall_envelope_compute(e, x, fs, fl, fh, order, env) == SPALL_OK) {
            differ = 0;
            for (size_t i = 0; i < n; i++) differ += env[i] != env2[i];
        }
        CHECK_INT("envelope_last after the band-passed SES = envelope_compute (samples differing)", 0, differ);
        free(env2);
    }
    CHECK_INT("envelope band beyond fs/2 refused", SPALL_ERANGE,
              spall_envelope_spectrum(e, x, fs, 5000.0, 7000.0, 4, 1, spec));
    spall_envelope_free(e);
    free(x);
    free(spec);
    free(env);
}

/* Pre-whitening: |FFT(y)| = 1 at every bin, and a unit impulse is its own whitened signal. */
static void test_whiten(void)
{
    size_t n = 1500;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y),
           *amp = malloc((n / 2 + 1) * sizeof *amp);
    for (size_t i = 0; i < n; i++)
        x[i] = 3.0 * sin(0.05 * (double)i) + grand();
    spall_whitener *w = NULL;
    spall_whitener_create(n, &w);
    spall_whiten(w, x, y);
    spall_spectrum *s = NULL;
    spall_spectrum_create(n, "rect", &s);
    spall_spectrum_amplitude(s, y, amp);
    double maxdev = 0.0;
    for (size_t k = 1; k < n / 2; k++)
        if (fabs(amp[k] - 2.0 / (double)n) > maxdev) maxdev = fabs(amp[k] - 2.0 / (double)n);
    CHECK_CLOSE_ABS("whitened spectrum is flat: max |A_k - 2/n| * n", 0.0, maxdev * (double)n,
                    1e-10);
    for (size_t i = 0; i < n; i++)
        x[i] = (i == 377) ? 1.0 : 0.0;
    spall_whiten(w, x, y);
    double err = 0.0;
    for (size_t i = 0; i < n; i++)
        if (fabs(y[i] - x[i]) > err) err = fabs(y[i] - x[i]);
    CHECK_CLOSE_ABS("whitened unit impulse = itself", 0.0, err, 1e-13);
    spall_spectrum_free(s);
    spall_whitener_free(w);
    free(x);
    free(y);
    free(amp);
}

/* Statistics: A cos(2 pi 7 i / 1400) + c over whole periods: mean c, rms sqrt(c^2 + A^2/2),
 * peak A + c, peak-to-peak 2 A, kurtosis 3/2, skewness 0. Bernoulli {0,0,0,1}: skewness
 * (1 - 2p)/sqrt(p q) = 2/sqrt(3), kurtosis (1 - 3 p q)/(p q) = 7/3. */
static void test_stats(void)
{
    size_t n = 1400;
    double A = 2.385, c = 0.42, *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        x[i] = c + A * cos(2.0 * PI * 7.0 * (double)i / (double)n);
    spall_stats st;
    CHECK_INT("stats_compute", SPALL_OK, spall_stats_compute(x, n, &st));
    CHECK_CLOSE("mean", c, st.mean, 1e-13);
    CHECK_CLOSE("rms", sqrt(c * c + A * A / 2.0), st.rms, 1e-13);
    CHECK_CLOSE("std", A / sqrt(2.0), st.std, 1e-13);
    CHECK_CLOSE("peak", A + c, st.peak, 1e-14);
    CHECK_CLOSE("peak-to-peak", 2.0 * A, st.peak_to_peak, 1e-14);
    CHECK_CLOSE("crest", (A + c) / sqrt(c * c + A * A / 2.0), st.crest, 1e-13);
    CHECK_CLOSE("kurtosis of a sine", 1.5, st.kurtosis, 1e-12);
    CHECK_CLOSE_ABS("skewness of a sine", 0.0, st.skewness, 1e-12);
    const double b[4] = {0.0, 0.0, 0.0, 1.0};
    spall_stats_compute(b, 4, &st);
    CHECK_CLOSE("Bernoulli(1/4) skewness", 2.0 / sqrt(3.0), st.skewness, 1e-14);
    CHECK_CLOSE("Bernoulli(1/4) kurtosis", 7.0 / 3.0, st.kurtosis, 1e-14);
    CHECK_INT("empty record refused", SPALL_EINVAL, spall_stats_compute(x, 0, &st));
    free(x);
}

static void test_errors(void)
{
    spall_spectrum *s = NULL;
    const spall_window_type *t = NULL;
    CHECK_INT("unknown window", SPALL_ENOTFOUND, spall_spectrum_create(64, "hamming-ish", &s));
    CHECK_CONTAINS("message names the valid windows", spall_last_error(), "hann, flattop or rect");
    CHECK_TRUE("no workspace after a failure", s == NULL, NULL);
    CHECK_INT("n = 1 refused", SPALL_EINVAL, spall_spectrum_create(1, "hann", &s));
    CHECK_INT("window_find flattop", SPALL_OK, spall_window_find("flattop", &t));
    spall_welch *w = NULL;
    CHECK_INT("overlap 1 refused", SPALL_ERANGE, spall_welch_create(64, 1.0, "hann", &w));
    spall_welch_create(64, 0.5, "hann", &w);
    double x[32] = {0}, psd[33];
    CHECK_INT("record shorter than a segment refused", SPALL_EINVAL,
              spall_welch_psd(w, x, 32, 1.0, psd, NULL));
    spall_welch_free(w);
    spall_spectrum_free(NULL);
    spall_envelope_free(NULL);
    spall_filter_free(NULL);
    spall_whitener_free(NULL);
    spall_kurtogram_free(NULL);
    CHECK_INT("good FFT size below 121265", 120960, (long)spall_fft_good_size(121265));
}

int main(void)
{
    test_tone_all_windows();
    test_parseval();
    test_naive_dft();
    test_welch_white();
    test_bandpass();
    test_am_envelope();
    test_whiten();
    test_stats();
    test_errors();
    return check_summary();
}
