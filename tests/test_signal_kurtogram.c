/* Tests of the fast kurtogram (Antoni 2007): closed-form kurtosis values (pure tone: real
 * signal K = 3/2 - 3, complex envelope K = 1 - 2; Gaussian noise: K = 0) and the band pick
 * for an impulse train of decaying 3.7 kHz resonances buried in noise. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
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
static double grand(void)
{
    return sqrt(-2.0 * log(urand())) * cos(2.0 * PI * urand());
}

static void test_map_shape(const spall_kurtogram_map *m, int L)
{
    CHECK_INT("rows = 2 L", 2 * L, m->nrows);
    CHECK_CLOSE("row 2 is level log2(3) = 1.585", log2(3.0), m->level[2], 1e-15);
    CHECK_INT("row 2 has 3 bands", 3, (long)m->nbands[2]);
    CHECK_INT("last row (level L) has 2^L bands", 1L << L, (long)m->nbands[2 * L - 1]);
    CHECK_INT("row 2L-2 (level L-1+0.585) has 3 2^(L-2) bands", 3L << (L - 2),
              (long)m->nbands[2 * L - 2]);
}

int main(void)
{
    double fs = 20000.0;
    size_t n = 1 << 16;
    int L = 6;
    double *x = malloc(n * sizeof *x);
    spall_kurtogram *k = NULL;
    spall_kurtogram_pick p;
    CHECK_INT("kurtogram_create", SPALL_OK, spall_kurtogram_create(n, L, &k));
    const spall_kurtogram_map *m = spall_kurtogram_get_map(k);
    test_map_shape(m, L);

    /* 1. pure tone at 3.7 kHz: level 0 (real) K = -1.5; every band passing it K = -1. */
    for (size_t i = 0; i < n; i++)
        x[i] = 2.385 * cos(2.0 * PI * 3700.0 * (double)i / fs);
    spall_kurtogram_compute(k, x, fs, 0.0, &p);
    CHECK_CLOSE("tone: level-0 kurtosis 3/2 - 3", -1.5, m->kurt[0], 1e-3);
    for (int r = 1; r < m->nrows; r++) {
        size_t b = (size_t)(3700.0 / m->bw[r]);
        char what[80];
        snprintf(what, sizeof what, "tone: band containing 3.7 kHz at level %.3f, K = 1 - 2",
                 m->level[r]);
        CHECK_CLOSE_ABS(what, -1.0, m->kurt[m->offset[r] + b], 0.01);
    }

    /* 2. Gaussian white noise: all spectral kurtoses near 0 (sd about 2/sqrt(N_band)). */
    for (size_t i = 0; i < n; i++)
        x[i] = 1.7 * grand();
    spall_kurtogram_compute(k, x, fs, 0.0, &p);
    double kmax = 0.0;
    for (size_t i = 0; i < m->nkurt; i++)
        if (fabs(m->kurt[i]) > kmax) kmax = fabs(m->kurt[i]);
    /* deepest band has n/2^6 = 1024 samples: sd(K) ~ 2/sqrt(1024) = 0.06; 6 sd */
    CHECK_VALUE("noise.kmax", kmax, "");
    CHECK_CLOSE_ABS("white noise: max |K| over the map (Gaussian: 0)", 0.0, kmax, 0.36);

    /* 3. impulse train (period 1/97.3 s) of resonances at 3.7 kHz (damping ratio 0.03, chosen)
     *    plus white noise of 3x the train's rms and a strong 50 Hz hum: the pick must contain
     *    3.7 kHz and be narrower than the whole band. */
    double fr = 3700.0, zeta = 0.03, T = 1.0 / 97.3, wn = 2.0 * PI * fr, s2 = 0.0;
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, tau = fmod(t, T);
        x[i] = exp(-zeta * wn * tau) * sin(wn * sqrt(1.0 - zeta * zeta) * tau);
        s2 += x[i] * x[i];
    }
    double rms = sqrt(s2 / (double)n);
    for (size_t i = 0; i < n; i++)
        x[i] += 3.0 * rms * grand() + 10.0 * rms * sin(2.0 * PI * 50.0 * (double)i / fs);
    CHECK_INT("kurtogram_compute", SPALL_OK, spall_kurtogram_compute(k, x, fs, 0.0, &p));
    printf("impulse train: pick fc = %.1f Hz, bw = %.1f Hz, level %.3f, K = %.3f (level 0: %.3f)\n",
           p.fc, p.bw, p.level, p.kurtosis, m->kurt[0]);
    CHECK_VALUE("train.fc", p.fc, "Hz");
    CHECK_VALUE("train.bw", p.bw, "Hz");
    CHECK_VALUE("train.level", p.level, "");
    CHECK_VALUE("train.k", p.kurtosis, "");
    CHECK_VALUE("train.k_raw", m->kurt[0], "");
    CHECK_TRUE("pick contains the 3.7 kHz resonance", fabs(p.fc - fr) <= 0.5 * p.bw, NULL);
    CHECK_TRUE("pick is a sub-band (level >= 1)", p.level >= 1.0, NULL);
    CHECK_TRUE("picked kurtosis well above the raw signal's", p.kurtosis > m->kurt[0] + 1.0, NULL);
    /* min bandwidth respected */
    spall_kurtogram_compute(k, x, fs, 2000.0, &p);
    CHECK_TRUE("pick with min_bw = 2 kHz has bw >= 2 kHz", p.bw >= 2000.0, NULL);
    CHECK_TRUE("... and still contains 3.7 kHz", fabs(p.fc - fr) <= 0.5 * p.bw, NULL);
    CHECK_INT("min_bw wider than fs/2 refused", SPALL_ERANGE,
              spall_kurtogram_compute(k, x, fs, 20000.0, &p));
    size_t cols = spall_kurtogram_grid_cols(m);
    CHECK_INT("grid columns 3 2^L", 3L << L, (long)cols);
    double *grid = malloc((size_t)m->nrows * cols * sizeof *grid);
    CHECK_INT("grid", SPALL_OK, spall_kurtogram_grid(m, grid));
    /* column c spans (c + 0.5) fs / (2 cols): the picked band's value sits at its frequency */
    size_t cpk = (size_t)(p.fc / (0.5 * fs) * (double)cols);
    CHECK_CLOSE("grid at the pick's row and frequency = picked kurtosis", p.kurtosis,
                grid[(size_t)p.row * cols + cpk], 0.0);
    CHECK_CLOSE("grid row 0 is the level-0 kurtosis everywhere", m->kurt[0], grid[cols - 1], 0.0);
    free(grid);
    spall_kurtogram_map cp;
    CHECK_INT("map copy", SPALL_OK, spall_kurtogram_map_copy(m, &cp));
    CHECK_CLOSE("copy holds the same last value", m->kurt[m->nkurt - 1], cp.kurt[cp.nkurt - 1],
                0.0);
    spall_kurtogram_map_clear(&cp);
    {
        /* the AVX tap loop (where the processor has it) and the scalar one: the same bits */
        spall_kurtogram_compute(k, x, fs, 0.0, NULL);
        double *k1 = malloc(m->nkurt * sizeof *k1);
        memcpy(k1, m->kurt, m->nkurt * sizeof *k1);
        setenv("SPALL_KURTOGRAM_SCALAR", "1", 1);
        spall_kurtogram_compute(k, x, fs, 0.0, NULL);
        unsetenv("SPALL_KURTOGRAM_SCALAR");
        long differ = 0;
        for (size_t i = 0; i < m->nkurt; i++) differ += k1[i] != m->kurt[i];
        CHECK_INT("bands differing between the vector and the scalar tap loop", 0, differ);
        free(k1);
    }
    spall_kurtogram_free(k);
    CHECK_INT("too deep for n refused", SPALL_ERANGE, spall_kurtogram_create(4096, 7, &k));
    free(x);
    return check_summary();
}
