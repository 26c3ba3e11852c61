/* Diagnosis on synthetic records with a known answer: impulse trains at BPFO, BPFI (amplitude-
 * modulated at the shaft rate, the load-zone effect: Randall & Antoni 2011 sec. 2.1) and 2 BSF
 * (modulated at the cage rate) exciting a 3.7 kHz resonance, plus shaft harmonics and Gaussian
 * noise, must be diagnosed as that fault with its line ranked first at the right frequency;
 * white noise must give "no fault detected". Fault frequencies: CWRU 6205 multipliers
 * (shared/data/cwru/README.md; CWRU Bearing Data Center) at 1797 rpm. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/diagnosis.h"

#define PI 3.14159265358979323846

static uint64_t rng_state = 0x853C49E6748FEA9Bull;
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

static spall_freqs cwru_freqs(double rpm)
{
    double fr = rpm / 60.0;
    spall_freqs f = {fr, 0.0, 0.39828 * fr, 3.5848 * fr, 5.4152 * fr, 2.3567 * fr, 4.7135 * fr};
    return f;
}

/* x = sum_j a(t_j) r(t - t_j) + shaft harmonics + noise; r a decaying 3.7 kHz resonance
 * (damping ratio 0.04, chosen), t_j = j T (1 + 1 % random jitter: slip, Randall & Antoni 2011
 * sec. 2.1), a(t) = 1 + m cos(2 pi f_mod t). noise_rel: noise rms / impulse-train rms. */
static void simulate(double *x, size_t n, double fs, double f_fault, double f_mod, double m,
                     double noise_rel, double fr)
{
    double wn = 2.0 * PI * 3700.0, zeta = 0.04, T = 1.0 / f_fault, s2 = 0.0;
    size_t len = (size_t)(8.0 / (zeta * wn) * fs); /* 8 time constants */
    memset(x, 0, n * sizeof *x);
    for (double tj = 0.01; tj < (double)n / fs; tj += T * (1.0 + 0.01 * (2.0 * urand() - 1.0))) {
        double a = 1.0 + m * cos(2.0 * PI * f_mod * tj);
        size_t i0 = (size_t)ceil(tj * fs);
        for (size_t i = i0; i < i0 + len && i < n; i++) {
            double tau = (double)i / fs - tj;
            x[i] += a * exp(-zeta * wn * tau) * sin(wn * sqrt(1.0 - zeta * zeta) * tau);
        }
    }
    for (size_t i = 0; i < n; i++)
        s2 += x[i] * x[i];
    double rms = sqrt(s2 / (double)n);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] += noise_rel * rms * grand() + 3.0 * rms * sin(2.0 * PI * fr * t) +
                1.5 * rms * sin(2.0 * PI * 2.0 * fr * t + 0.4);
    }
}

static void check_case(const char *label, const double *x, size_t n, double fs,
                       const spall_freqs *f, int want, double f_want)
{
    spall_analysis *a = NULL;
    char what[128];
    snprintf(what, sizeof what, "%s: analysis runs", label);
    CHECK_INT(what, SPALL_OK, spall_analysis_run(x, n, fs, f, NULL, &a));
    if (!a) return;
    printf("%s: band %.0f-%.0f Hz (level %.2f, band kurtosis %.2f), verdict \"%s\"\n", label,
           a->band_lo, a->band_hi, a->band_level, a->band_kurtosis, a->diag.verdict);
    for (int r = 0; r < SPALL_FAULT_COUNT; r++) {
        const spall_hypothesis *h = &a->diag.hyp[a->diag.rank[r]];
        printf("  %-16s passed %d score %6.1f harmonics %d sidebands %d  f1 %.2f Hz SNR %.1f dB "
               "(thr %.1f)\n",
               h->name, h->passed, h->score, h->harmonics_found, h->sidebands_found, h->harm[0].f,
               h->harm[0].snr_db, h->harm[0].thr_db);
    }
    snprintf(what, sizeof what, "%s: verdict", label);
    CHECK_INT(what, want, a->diag.fault);
    if (want >= 0) {
        const spall_hypothesis *h = &a->diag.hyp[want];
        snprintf(what, sizeof what, "%s: its hypothesis ranked first", label);
        CHECK_INT(what, want, a->diag.rank[0]);
        snprintf(what, sizeof what,
                 "%s: fundamental found at the simulated rate (Hz, 1 %% slip jitter)", label);
        CHECK_CLOSE(what, f_want, h->harm[0].f, 0.01);
        snprintf(what, sizeof what, "%s: confident", label);
        CHECK_INT(what, 1, a->diag.confident);
        if (want == SPALL_FAULT_INNER || want == SPALL_FAULT_ELEMENT) {
            snprintf(what, sizeof what, "%s: modulation sidebands found", label);
            CHECK_TRUE(what, h->sidebands_found >= 1, NULL);
        }
    }
    spall_analysis_free(a);
}

int main(void)
{
    double fs = 12000.0;
    size_t n = 120000; /* 10 s */
    spall_freqs f = cwru_freqs(1797.0);
    double *x = malloc(n * sizeof *x);

    /* outer race: unmodulated (fixed outer ring, fixed load) */
    simulate(x, n, fs, f.bpfo * 1.004, 0.0, 0.0, 2.0, f.shaft);
    check_case("synthetic outer race", x, n, fs, &f, SPALL_FAULT_OUTER, f.bpfo * 1.004);

    /* inner race: modulated at the shaft rate, 0.3 % below kinematic (slip) */
    simulate(x, n, fs, f.bpfi * 0.997, f.shaft, 0.8, 2.0, f.shaft);
    check_case("synthetic inner race", x, n, fs, &f, SPALL_FAULT_INNER, f.bpfi * 0.997);

    /* rolling element: 2 BSF, modulated at the cage rate */
    simulate(x, n, fs, f.bsf2, f.ftf, 0.8, 1.0, f.shaft);
    check_case("synthetic rolling element", x, n, fs, &f, SPALL_FAULT_ELEMENT, f.bsf2);

    /* healthy varying compliance: pure tones at k BPFO (k = 1..4, the VC frequency of a fixed
     * outer ring, Harris & Kotzalas 2006 ch. 8) and the shaft rate, no impacts, weak noise. Pre-whitening
     * removes discrete lines, so no fault may be claimed. */
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = 0.05 * grand() + 1.0 * sin(2.0 * PI * f.shaft * t);
        for (int k = 1; k <= 4; k++)
            x[i] += (0.8 / k) * sin(2.0 * PI * k * f.bpfo * t + 0.3 * k);
    }
    check_case("healthy varying compliance (tones at k BPFO)", x, n, fs, &f, -1, 0.0);

    /* white noise (and white noise with shaft harmonics): nothing */
    for (int trial = 0; trial < 4; trial++) {
        char label[64];
        for (size_t i = 0; i < n; i++)
            x[i] =
                0.7 * grand() + (trial % 2 ? 2.0 * sin(2.0 * PI * f.shaft * (double)i / fs) : 0.0);
        snprintf(label, sizeof label, "white noise %d%s", trial, trial % 2 ? " + shaft tone" : "");
        check_case(label, x, n, fs, &f, -1, 0.0);
    }

    /* error paths */
    spall_analysis *a = NULL;
    spall_diag_options o;
    spall_diag_options_init(&o);
    o.tol = 0.5;
    CHECK_INT("tolerance 50 % refused", SPALL_ERANGE, spall_analysis_run(x, n, fs, &f, &o, &a));
    CHECK_CONTAINS("message gives the range", spall_last_error(), "0 < tol < 0.2");
    spall_diag_options_init(&o);
    o.band = SPALL_BAND_FIXED;
    o.band_lo = 5000.0;
    o.band_hi = 7000.0;
    CHECK_INT("fixed band above fs/2 refused", SPALL_ERANGE,
              spall_analysis_run(x, n, fs, &f, &o, &a));
    CHECK_INT("short record refused", SPALL_EINVAL, spall_analysis_run(x, 1000, fs, &f, NULL, &a));
    CHECK_TRUE("no analysis after failures", a == NULL, NULL);
    spall_freqs bad = f;
    bad.shaft = 0.0;
    CHECK_INT("zero shaft rate refused", SPALL_EINVAL,
              spall_analysis_run(x, n, fs, &bad, NULL, &a));
    spall_analysis_free(NULL);
    free(x);
    return check_summary();
}
