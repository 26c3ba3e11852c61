/* Graded evidence and the deterministic/random separation of the diagnosis:
 * - synchronous removal takes a periodic waveform of non-integer period out to 1e-6 and
 *   keeps a random signal (all but the 2K/n of its energy that K harmonics can hold);
 * - spectral editing removes tones and keeps white noise;
 * - a strictly periodic BPFO impulse train (a slip-free simulation, or varying compliance) is
 *   "no fault detected" with the BPFO family reported periodic; the same train with 1 %
 *   random slip (Randall & Antoni 2011 sec. 2.1) is a confident outer-race fault;
 * - a cage-rate (FTF) modulation family without 2xBSF or BSF lines is never "cage fault"
 *   (no cage line in the raw spectrum: Randall & Antoni 2011 sec. 2);
 * - a BPFO family buried in noise is reported weak, with the word "weak";
 * - the false-alarm rate of "clear" on coloured noise is within its stated bound.
 * Fault frequencies: CWRU 6205 multipliers at 1797 rpm (SKF catalogue values as published
 * with the CWRU data). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/diagnosis.h"
#include "spall/signal.h"

#define PI 3.14159265358979323846

static uint64_t rng_state = 0x2545F4914F6CDD1Dull;
static double urand(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return ((double)(rng_state >> 11) + 0.5) / 9007199254740992.0;
}
static double grand(void) { return sqrt(-2.0 * log(urand())) * cos(2.0 * PI * urand()); }

static spall_freqs cwru_freqs(double rpm)
{
    double fr = rpm / 60.0;
    spall_freqs f = {fr, 0.0, 0.39828 * fr, 3.5848 * fr, 5.4152 * fr, 2.3567 * fr, 4.7135 * fr};
    return f;
}

/* Impacts at rate f_fault exciting a 3.7 kHz resonance (damping ratio 0.04, chosen), each
 * interval jittered by +-jitter (uniform), plus white noise of noise_rel x the train's rms. */
static void impulses(double *x, size_t n, double fs, double f_fault, double jitter, double noise_rel)
{
    double wn = 2.0 * PI * 3700.0, zeta = 0.04, T = 1.0 / f_fault, s2 = 0.0;
    size_t len = (size_t)(8.0 / (zeta * wn) * fs);
    memset(x, 0, n * sizeof *x);
    for (double tj = 0.01; tj < (double)n / fs; tj += T * (1.0 + jitter * (2.0 * urand() - 1.0))) {
        size_t i0 = (size_t)ceil(tj * fs);
        for (size_t i = i0; i < i0 + len && i < n; i++) {
            double tau = (double)i / fs - tj;
            x[i] += exp(-zeta * wn * tau) * sin(wn * sqrt(1.0 - zeta * zeta) * tau);
        }
    }
    for (size_t i = 0; i < n; i++) s2 += x[i] * x[i];
    double rms = sqrt(s2 / (double)n);
    for (size_t i = 0; i < n; i++) x[i] += noise_rel * rms * grand();
}

/* White noise through a resonance at fr_hz (damping ratio z): y_i = 2 r cos(th) y_(i-1) -
 * r^2 y_(i-2) + e_i, r = exp(-z w dt), th = w dt sqrt(1 - z^2) (the impulse-invariant pole pair). */
static void resonant_noise(double *y, size_t n, double fs, double fr_hz, double z)
{
    double w = 2.0 * PI * fr_hz, dt = 1.0 / fs, r = exp(-z * w * dt),
           th = w * dt * sqrt(1.0 - z * z), a1 = 2.0 * r * cos(th), a2 = -r * r, y1 = 0.0, y2 = 0.0;
    for (size_t i = 0; i < n; i++) {
        double y0 = a1 * y1 + a2 * y2 + grand();
        y2 = y1;
        y1 = y0;
        y[i] = y0;
    }
}

static void print_analysis(const char *label, const spall_analysis *a)
{
    printf("%s: %s\n", label, a->diag.evidence);
    for (int m = 0; m < SPALL_METHOD_COUNT; m++) {
        const spall_method_result *r = &a->method[m];
        if (!r->ran) continue;
        printf("  %-9s band %.0f-%.0f Hz:", r->name, r->band_lo, r->band_hi);
        for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
            const spall_hypothesis *h = &r->diag.hyp[k];
            printf(" %s %s (p %.1e, depth %.3f)", h->key, spall_evidence_name(h->level), h->p_family,
                   h->depth);
        }
        printf("\n");
    }
    fflush(stdout);
}

static void test_synchronous(void)
{
    size_t n = 60000;
    double fs = 12000.0, f0 = 11.93 * 1.0003; /* 5029.5.. samples a period: not whole */
    double *p = malloc(n * sizeof *p), *r = malloc(n * sizeof *r), *y = malloc(n * sizeof *y);
    double ep = 0.0, e = 0.0, er = 0.0, ey = 0.0;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        p[i] = 0.0;
        for (int k = 1; k <= 40; k++) p[i] += sin(2.0 * PI * k * f0 * t + 0.7 * k) / k;
        ep += p[i] * p[i];
    }
    CHECK_INT("synchronous removal runs", SPALL_OK, spall_synchronous_remove(p, n, fs, f0, y));
    for (size_t i = 0; i < n; i++) e += y[i] * y[i];
    printf("periodic part left: rms ratio %.3g\n", sqrt(e / ep));
    CHECK_TRUE("a periodic waveform of period 1/11.9336 Hz (not a whole number of samples) is "
               "removed to 1e-6 rms", sqrt(e / ep) < 1e-6, NULL);
    for (size_t i = 0; i < n; i++) {
        r[i] = grand();
        er += r[i] * r[i];
    }
    spall_synchronous_remove(r, n, fs, f0, y);
    for (size_t i = 0; i < n; i++) ey += y[i] * y[i];
    size_t K = (size_t)floor(0.5 * fs / f0);
    /* a Hann-weighted projection on K harmonics takes about 2 K x 1.5 (the window's noise
     * bandwidth) of n degrees of freedom, twice (two passes): expected share ~ 6 K / n */
    double lost = 1.0 - ey / er, bound = 6.0 * (double)K / (double)n;
    printf("white noise: share of energy removed %.4f (K = %zu harmonics, bound 2 x %.4f)\n", lost,
           K, bound);
    CHECK_TRUE("white noise is kept: removed share below twice 6 K / n", lost < 2.0 * bound, NULL);
    CHECK_INT("a record shorter than two periods is refused", SPALL_ERANGE,
              spall_synchronous_remove(r, 1000, fs, f0, y));
    free(p);
    free(r);
    free(y);
}

/* Period-n motion: a waveform of period 4 / f1 (the lines k f1 / 4) plus white noise at 1e-3
 * of its rms is found at order 4 and removed to the noise; white noise alone, and impacts at f1
 * with 1 % slip, give no order (closed forms: the synthesis, and 1.5 / N of white noise). */
static void test_subharmonic(void)
{
    uint64_t rng_saved = rng_state; /* the later scenarios keep their own noise */
    size_t n = 50000;
    double fs = 50000.0, f1 = 213.0; /* 213 periods of 1/f1, 53.25 of 4/f1 */
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), fr[2] = {59.4, 23.8};
    double ex = 0.0, ey = 0.0, en = 0.0, removed = 0.0;
    int order = 0;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, v = 0.0;
        for (int k = 1; k <= 200; k++) /* lines at k f1 / 4 up to 10.65 kHz */
            v += sin(2.0 * PI * k * 0.25 * f1 * t + 0.3 * k * k) / (1.0 + 0.05 * k);
        x[i] = v;
        ex += v * v;
    }
    double rms = sqrt(ex / (double)n);
    for (size_t i = 0; i < n; i++) {
        double e = 1e-3 * rms * grand();
        x[i] += e;
        en += e * e;
    }
    CHECK_INT("period-4 waveform: periodic removal runs", SPALL_OK,
              spall_periodic_remove(x, n, fs, fr, 2, f1, 12, y, &removed, &order));
    for (size_t i = 0; i < n; i++) ey += y[i] * y[i];
    printf("period-4 waveform: order %d, share removed %.6f, left / noise energy %.3f\n", order,
           removed, ey / en);
    CHECK_INT("period-4 waveform: sub-harmonic order found", 4, order);
    CHECK_TRUE("period-4 waveform: what is left is the noise (energy < 1.5 x the noise's)",
               ey < 1.5 * en, NULL);
    for (size_t i = 0; i < n; i++) x[i] = grand();
    ex = 0.0;
    for (size_t i = 0; i < n; i++) ex += x[i] * x[i];
    CHECK_INT("white noise: periodic removal runs", SPALL_OK,
              spall_periodic_remove(x, n, fs, fr, 2, f1, 12, y, &removed, &order));
    /* expected share: 1.5 / N summed over the three periods, twice (two passes) at most */
    double Tr = (double)n / fs, bound = 2.0 * 1.5 * (1.0 / (fr[0] * Tr) + 1.0 / (fr[1] * Tr) + 1.0 / (f1 * Tr));
    printf("white noise: order %d, share removed %.4f (bound %.4f)\n", order, removed, bound);
    CHECK_INT("white noise: no sub-harmonic order", 1, order);
    CHECK_TRUE("white noise: removed share within twice 1.5 / N per period", removed < bound, NULL);
    impulses(x, n, fs, f1, 0.01, 0.5);
    CHECK_INT("impacts with slip: periodic removal runs", SPALL_OK,
              spall_periodic_remove(x, n, fs, fr, 2, f1, 12, y, &removed, &order));
    printf("impacts at f1 with 1 %% slip: order %d, share removed %.4f\n", order, removed);
    CHECK_INT("impacts with slip: no sub-harmonic order", 1, order);
    CHECK_INT("sub-harmonic orders above the limit are refused", SPALL_ERANGE,
              spall_periodic_remove(x, n, fs, fr, 2, f1, SPALL_PERIODIC_MAX, y, NULL, NULL));
    free(x);
    free(y);
    rng_state = rng_saved;
}

static void test_discrete(void)
{
    size_t n = 65536;
    double fs = 12000.0, e_noise = 0.0, e_y = 0.0, removed = 0.0;
    double *x = malloc(n * sizeof *x), *noise = malloc(n * sizeof *noise), *y = malloc(n * sizeof *y);
    spall_whitener *w = NULL;
    CHECK_INT("whitener workspace", SPALL_OK, spall_whitener_create(n, &w));
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        noise[i] = 0.1 * grand();
        x[i] = noise[i] + sin(2.0 * PI * 50.0 * t) + 0.5 * sin(2.0 * PI * 1234.567 * t + 1.0) +
               0.3 * sin(2.0 * PI * 3333.3 * t);
        e_noise += noise[i] * noise[i];
    }
    CHECK_INT("discrete removal runs", SPALL_OK, spall_discrete_remove(w, x, 10.0, y, &removed));
    for (size_t i = 0; i < n; i++) e_y += y[i] * y[i];
    /* the tones hold 0.5 + 0.125 + 0.045 of the 0.68 total power: 98.5 % */
    printf("discrete removal: share removed %.4f; left / noise energy %.4f\n", removed, e_y / e_noise);
    CHECK_CLOSE("share of energy removed = the tones' share 0.67 / 0.68", 0.67 / 0.68, removed, 0.01);
    /* left: the noise, and the tones' leakage skirts below the threshold (a whole-record FFT,
     * tones off the bin grid) */
    CHECK_TRUE("the noise is kept: at least 90 % of its energy is left", e_y / e_noise > 0.9, NULL);
    CHECK_TRUE("the tones are gone but for their leakage: less than 50 % extra energy left",
               e_y / e_noise < 1.5, NULL);
    spall_whitener_free(w);
    free(x);
    free(noise);
    free(y);
}

static spall_analysis *analyse(const char *label, const double *x, size_t n, double fs,
                               const spall_freqs *f)
{
    spall_analysis *a = NULL;
    char what[160];
    snprintf(what, sizeof what, "%s: analysis runs", label);
    CHECK_INT(what, SPALL_OK, spall_analysis_run(x, n, fs, f, NULL, &a));
    if (a) print_analysis(label, a);
    return a;
}

int main(void)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
    test_synchronous();
    test_subharmonic();
    test_discrete();

    double fs = 12000.0;
    size_t n = 120000;
    spall_freqs f = cwru_freqs(1797.0);
    double *x = malloc(n * sizeof *x);
    spall_analysis *a;

    /* periodic vs impulsive */
    impulses(x, n, fs, f.bpfo, 0.0, 1.0);
    a = analyse("strictly periodic BPFO impacts (no slip)", x, n, fs, &f);
    if (a) {
        CHECK_INT("periodic impacts: no fault detected", -1, a->diag.fault);
        CHECK_INT("periodic impacts: the BPFO family is reported periodic", 1,
                  a->diag.hyp[SPALL_FAULT_OUTER].periodic);
        CHECK_CONTAINS("periodic impacts: the words say so", a->diag.evidence,
                           "periodic, not fault evidence: BPFO family");
        CHECK_INT("periodic impacts: the kurtogram method alone finds BPFO clear", SPALL_EVIDENCE_CLEAR,
                  a->method[SPALL_METHOD_KURTOGRAM].diag.hyp[SPALL_FAULT_OUTER].level);
    }
    spall_analysis_free(a);
    {
        /* impacts every ball pass whose strength repeats every 4 passes (a period-4 rattle),
         * noise-free: periodic, so not a fault, and the order is found. Each impact a 3.7 kHz
         * burst under a Gaussian of 0.3 ms: its spectrum is 80 dB down at fs / 2, so nothing
         * aliases (a sampled sharp onset would fold lines off the k BPFO / 4 grid) */
        double T = 1.0 / f.bpfo, sg = 3e-4, amp[4] = {1.0, 0.3, 0.7, 0.45};
        memset(x, 0, n * sizeof *x);
        int j = 0;
        for (double tj = 0.01; tj < (double)n / fs + 0.01; tj += T, j++) {
            size_t i0 = tj > 6.0 * sg ? (size_t)((tj - 6.0 * sg) * fs) : 0;
            for (size_t i = i0; i < n && (double)i / fs < tj + 6.0 * sg; i++) {
                double tau = (double)i / fs - tj;
                x[i] += amp[j % 4] * exp(-0.5 * tau * tau / (sg * sg)) * sin(2.0 * PI * 3700.0 * tau);
            }
        }
        a = analyse("period-4 impacts at BPFO (noise-free)", x, n, fs, &f);
        if (a) {
            CHECK_INT("period-4 impacts: sub-harmonic order 4", 4, a->subharmonic_order);
            CHECK_INT("period-4 impacts: no fault detected", -1, a->diag.fault);
        }
        spall_analysis_free(a);
        /* a ball-pass waveform whose amplitude drifts by 1 % over the record (a simulation
         * still settling), noise-free: the removal leaves its drift, near the floor */
        for (size_t i = 0; i < n; i++) {
            double t = (double)i / fs, v = 0.0;
            for (int k = 1; k <= 30; k++) v += sin(2.0 * PI * k * f.bpfo * t + 0.4 * k) / k;
            x[i] = (1.0 + 0.01 * t / ((double)n / fs)) * v;
        }
        a = analyse("drifting ball-pass waveform (noise-free)", x, n, fs, &f);
        if (a) {
            printf("drifting waveform: residual %.1f dB over the floor\n", a->residual_over_floor_db);
            CHECK_TRUE("drifting waveform: residual within 20 dB of the floor",
                       a->residual_over_floor_db < 20.0, NULL);
            CHECK_INT("drifting waveform: no fault detected", -1, a->diag.fault);
        }
        spall_analysis_free(a);
    }
    impulses(x, n, fs, f.bpfo, 0.01, 1.0);
    a = analyse("BPFO impacts with 1 % random slip", x, n, fs, &f);
    if (a) {
        CHECK_INT("impacts with slip: outer race fault", SPALL_FAULT_OUTER, a->diag.fault);
        CHECK_INT("impacts with slip: confident (clear in >= 2 methods, no rival)", 1, a->diag.confident);
        CHECK_INT("impacts with slip: clear in all three methods", 7,
                  a->diag.hyp[SPALL_FAULT_OUTER].methods_clear);
        CHECK_TRUE("impacts with slip: depth of an impact train, > 0.5",
                   a->diag.hyp[SPALL_FAULT_OUTER].depth > 0.5, NULL);
    }
    spall_analysis_free(a);
    {
        /* the same record said to come from a chaotic simulated motion: the same verdict,
         * never confident, and the words say why */
        spall_diag_options o;
        spall_diag_options_init(&o);
        o.motion_chaotic = 1;
        a = NULL;
        CHECK_INT("chaotic motion: analysis runs", SPALL_OK, spall_analysis_run(x, n, fs, &f, &o, &a));
        if (a) {
            CHECK_INT("chaotic motion: still an outer race fault", SPALL_FAULT_OUTER, a->diag.fault);
            CHECK_INT("chaotic motion: not confident", 0, a->diag.confident);
            CHECK_CONTAINS("chaotic motion: the words say why", a->diag.evidence,
                           "not confident: the simulated motion is chaotic");
        }
    }
    spall_analysis_free(a);

    /* cage-rate family without element lines: random 3.7 kHz carrier modulated at FTF */
    {
        double *c = malloc(n * sizeof *c);
        resonant_noise(c, n, fs, 3700.0, 0.04);
        double s2 = 0.0;
        for (size_t i = 0; i < n; i++) s2 += c[i] * c[i];
        double rms = sqrt(s2 / (double)n);
        for (size_t i = 0; i < n; i++) {
            double t = (double)i / fs, g = 1.0 + 0.9 * cos(2.0 * PI * f.ftf * 1.002 * t);
            x[i] = g * g * c[i] + 0.2 * rms * grand();
        }
        free(c);
        a = analyse("cage-rate modulation, no 2xBSF line", x, n, fs, &f);
        if (a) {
            CHECK_TRUE("cage-rate family alone: not called a cage fault",
                       a->diag.fault != SPALL_FAULT_CAGE, a->diag.verdict);
            CHECK_TRUE("cage-rate family alone: not confident", !a->diag.confident, a->diag.verdict);
            if (a->diag.fault == SPALL_FAULT_ELEMENT)
                CHECK_CONTAINS("cage-rate family alone: the evidence names the FTF family",
                                   a->diag.evidence, "cage-rate (FTF) modulation family clear");
            CHECK_INT("cage-rate family alone: element hypothesis carried by the FTF family", 1,
                      a->diag.hyp[SPALL_FAULT_ELEMENT].via_ftf);
        }
        spall_analysis_free(a);
    }

    /* a weak BPFO family: slipping impacts deep in noise */
    impulses(x, n, fs, f.bpfo, 0.01, 9.0);
    a = analyse("BPFO impacts with slip, noise 9 x their rms", x, n, fs, &f);
    if (a) {
        CHECK_INT("buried impacts: no clear fault", -1, a->diag.fault);
        CHECK_INT("buried impacts: the BPFO family is weak", SPALL_EVIDENCE_WEAK,
                  a->diag.hyp[SPALL_FAULT_OUTER].level);
        CHECK_CONTAINS("buried impacts: reported with the word weak", a->diag.evidence,
                           "weak: BPFO family");
    }
    spall_analysis_free(a);

    /* false alarms of "clear" on coloured noise: AR(2) resonances at random frequencies plus
     * shaft harmonics; the stated bound is 1 % of records */
    {
        size_t m = 16384, nrec = 200, clear = 0, failed = 0;
        for (size_t r = 0; r < nrec; r++) {
            double *c = x + m; /* scratch after the record */
            resonant_noise(c, m, fs, 500.0 + 5000.0 * urand(), 0.02 + 0.1 * urand());
            for (size_t i = 0; i < m; i++)
                x[i] = c[i] + 0.3 * grand() + 2.0 * sin(2.0 * PI * f.shaft * (double)i / fs);
            spall_analysis *b = NULL;
            if (spall_analysis_run(x, m, fs, &f, NULL, &b) != SPALL_OK) {
                failed++;
                printf("  record %zu: %s\n", r, spall_last_error());
            } else if (b->diag.fault >= 0) {
                clear++;
                printf("  false alarm in record %zu: %s\n", r, b->diag.evidence);
            }
            spall_analysis_free(b);
        }
        printf("coloured noise: %zu of %zu records with a clear family\n", clear, nrec);
        CHECK_INT("coloured noise: every record analysed", 0, (long)failed);
        /* binomial(200, 0.01): P(X >= 6) = 1.6 %; a rate of 1 % passes 98 % of the time */
        CHECK_TRUE("coloured noise: at most 5 of 200 records (rate <= 1 %) with a clear family",
                   clear <= 5, NULL);
    }
    free(x);
    return check_summary();
}
