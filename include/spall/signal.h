/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: signal analysis — windows, amplitude spectrum, Welch PSD, zero-phase band-pass,
 * analytic signal / envelope / squared-envelope spectrum, cepstral pre-whitening,
 * Antoni's fast kurtogram and waveform statistics.
 *
 * All transforms use FFTW3 (FFTW_ESTIMATE plans). Every transform lives in a workspace
 * object made once for a record length n (plans and scratch inside) and reused: no
 * allocation happens in the compute calls. Workspace creation (FFTW planning) is
 * serialised by one internal mutex, so workspaces may be created from several threads;
 * one workspace must not be used by two threads at the same time.
 *
 * Scaling conventions (docs/parts/signal.md):
 * - amplitude spectrum: single-sided, coherent-gain corrected, so a bin-centred tone
 *   A cos(2 pi f t + phi) reads A at its bin under every window; DC reads the mean;
 * - Welch PSD: one-sided, units^2/Hz, P = 2 |X|^2 / (fs sum w^2) (ENBW scaling), so
 *   sum(P) df equals the variance of the (mean-removed) signal;
 * - squared-envelope spectrum: amplitude spectrum (above) of |a(t)|^2 minus its mean,
 *   where a is the analytic signal of the band-passed record.
 * Bin k of an n-point spectrum is at k fs / n Hz, k = 0 .. n/2. */
#ifndef SPALL_SIGNAL_H
#define SPALL_SIGNAL_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- windows */

/* Value of window sample i of n (periodic / DFT-even form). */
typedef double (*spall_window_fn)(size_t i, size_t n);

/* One entry of the window registry. */
typedef struct spall_window_type {
    const char *name;     /* "hann", "flattop", "rect"                         */
    const char *doc;      /* one line: definition and source                   */
    spall_window_fn eval; /* sample i of n                                      */
    int ncoef;            /* cosine-sum windows: number of coefficients (0: none) */
    const double *coef;   /* a_0 .. a_{ncoef-1} of sum (-1)^k a_k cos(2 pi k i/n) */
} spall_window_type;

/* Number of windows in the registry. */
SPALL_API size_t spall_window_count(void);

/* Registry entry i (0 <= i < spall_window_count()), NULL when out of range. */
SPALL_API const spall_window_type *spall_window_at(size_t i);

/* Look a window up by name; SPALL_ENOTFOUND (message lists the names) when unknown. */
SPALL_API spall_status spall_window_find(const char *name, const spall_window_type **out);

/* Fill w[0..n-1] with the named window. */
SPALL_API spall_status spall_window_fill(const char *name, size_t n, double *w);

/* ---------------------------------------------------------------- amplitude spectrum */

/* Workspace for single-sided amplitude spectra of n-sample records. */
typedef struct spall_spectrum spall_spectrum;

/* Make a workspace for records of n >= 2 samples with the named window. */
SPALL_API spall_status spall_spectrum_create(size_t n, const char *window, spall_spectrum **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_spectrum_free(spall_spectrum *s);

/* Number of output bins, n/2 + 1. */
SPALL_API size_t spall_spectrum_bins(const spall_spectrum *s);

/* Single-sided amplitude spectrum of x[0..n-1] into amp[0..n/2] (units of x). */
SPALL_API spall_status spall_spectrum_amplitude(spall_spectrum *s, const double *x, double *amp);

/* ---------------------------------------------------------------- Welch PSD */

/* Workspace for Welch PSDs with segments of nseg samples. */
typedef struct spall_welch spall_welch;

/* Segments of nseg >= 2 samples, overlap fraction in [0, 1), named window. */
SPALL_API spall_status spall_welch_create(size_t nseg, double overlap, const char *window,
                                          spall_welch **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_welch_free(spall_welch *w);

/* Number of output bins, nseg/2 + 1. */
SPALL_API size_t spall_welch_bins(const spall_welch *w);

/* One-sided PSD (units^2/Hz) of x[0..n-1] (n >= nseg) sampled at fs into psd[0..nseg/2];
 * each segment has its mean removed. *nsegments (may be NULL) receives the count used. */
SPALL_API spall_status spall_welch_psd(spall_welch *w, const double *x, size_t n, double fs,
                                       double *psd, size_t *nsegments);

/* ---------------------------------------------------------------- zero-phase band-pass */

/* Gain of the zero-phase band-pass at f Hz: the squared magnitude of an analog Butterworth
 * band-pass of the given order (|H|^2, i.e. the filter run forward and backward).
 * f_lo <= 0 gives a low-pass at f_hi, f_hi <= 0 a high-pass at f_lo. */
SPALL_API double spall_bandpass_gain(double f, double f_lo, double f_hi, int order);

/* Workspace for FFT-domain zero-phase filtering of n-sample records. */
typedef struct spall_filter spall_filter;

/* Make a workspace for records of n >= 2 samples. */
SPALL_API spall_status spall_filter_create(size_t n, spall_filter **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_filter_free(spall_filter *f);

/* y = x filtered (zero phase, circular) with gain spall_bandpass_gain(f, f_lo, f_hi, order).
 * y may equal x. Needs 0 <= f_lo < f_hi <= fs/2 (f_lo = 0: low-pass; f_hi = fs/2: high-pass). */
SPALL_API spall_status spall_filter_bandpass(spall_filter *f, const double *x, double fs,
                                             double f_lo, double f_hi, int order, double *y);

/* ---------------------------------------------------------------- analytic signal, envelope */

/* Workspace for analytic signals, envelopes and (squared-)envelope spectra of n samples. */
typedef struct spall_envelope spall_envelope;

/* Make a workspace for n >= 4 samples; window names the envelope-spectrum window. */
SPALL_API spall_status spall_envelope_create(size_t n, const char *window, spall_envelope **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_envelope_free(spall_envelope *e);

/* Analytic signal of x (Hilbert transform via FFT: X(f) doubled for 0 < f < fs/2, zeroed for
 * f < 0) into z[0..2n-1] as interleaved re, im. When f_hi > f_lo >= 0 the spectrum is first
 * multiplied by spall_bandpass_gain(f, f_lo, f_hi, order); f_lo = f_hi = 0: whole band. */
SPALL_API spall_status spall_envelope_analytic(spall_envelope *e, const double *x, double fs,
                                               double f_lo, double f_hi, int order, double *z);

/* Envelope |a(t)| of the (optionally band-passed, as above) record into env[0..n-1]. */
SPALL_API spall_status spall_envelope_compute(spall_envelope *e, const double *x, double fs,
                                              double f_lo, double f_hi, int order, double *env);

/* Amplitude spectrum of the envelope (squared = 0) or the squared envelope (squared = 1),
 * mean removed, windowed, into spec[0..n/2] (units of x, or x^2 when squared). */
SPALL_API spall_status spall_envelope_spectrum(spall_envelope *e, const double *x, double fs,
                                               double f_lo, double f_hi, int order, int squared,
                                               double *spec);

/* The envelope |a(t)| of the analytic signal the last _analytic, _compute or _spectrum call
 * of e computed, into env[0..n-1]: what _compute of the same record and band gives, without
 * its two transforms. SPALL_EINVAL when e has computed none. */
SPALL_API spall_status spall_envelope_last(const spall_envelope *e, double *env);

/* ---------------------------------------------------------------- cepstral pre-whitening */

/* Workspace for cepstral pre-whitening of n-sample records. */
typedef struct spall_whitener spall_whitener;

/* Make a workspace for n >= 2 samples. */
SPALL_API spall_status spall_whitener_create(size_t n, spall_whitener **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_whitener_free(spall_whitener *w);

/* y = IFFT(X / |X|): real-cepstrum pre-whitening (Randall & Antoni 2011 sec. 2.4; Sawalhi,
 * Randall & Endo 2007). Bins with |X| = 0 are set to 0. y may equal x. */
SPALL_API spall_status spall_whiten(spall_whitener *w, const double *x, double *y);

/* Discrete-component removal by spectral editing (the deterministic/random separation step
 * of Randall & Antoni 2011 fig. 27, done on the whole record's spectrum): every bin of the
 * record's FFT whose magnitude exceeds thr_db over the local median of the magnitudes (a
 * window of 2 floor(n / 800) + 1 bins, at least 65; chosen) is scaled down to that median,
 * its phase kept. Periodic components of any period (shaft harmonics, gear mesh, varying
 * compliance, a slip-free simulation's ball passes) are lines and go; the random and
 * cyclostationary part (bearing-fault impacts with slip) is spread and stays. *removed, when
 * not NULL, is the share of the record's energy (mean removed) taken out. y may equal x. */
SPALL_API spall_status spall_discrete_remove(spall_whitener *w, const double *x, double thr_db,
                                             double *y, double *removed);

/* y = x less its part periodic at fundamental f0 (all harmonics below fs/2): the
 * time-synchronous average at period 1/f0 removed, for any real period (no whole number of
 * samples needed), by Hann-weighted harmonic estimates through Bluestein's chirp-z transform,
 * two passes. The record must hold >= 2 periods. y may equal x. */
SPALL_API spall_status spall_synchronous_remove(const double *x, size_t n, double fs, double f0,
                                                double *y);

/* Twice the most fundamentals, and twice the largest sub-harmonic order, that
 * spall_periodic_remove takes. */
#define SPALL_PERIODIC_MAX 32

/* Sub-harmonic lines pass the screen when the spectrum at their bins holds this many times
 * its level at the midpoints between them (chosen) ... */
#define SPALL_SUBHARMONIC_RATIO 4.0

/* ... and are removed when that takes this many times the share of white noise (chosen). */
#define SPALL_SUBHARMONIC_GAIN 2.0

/* y = x with its parts periodic at each of the nf fundamentals f0[q] removed, one
 * spall_synchronous_remove each. With sub_max >= 2, also the part periodic at sub_f, or at
 * m / sub_f for each order m = 2 .. sub_max whose sub-harmonic lines (k sub_f / m, k not a
 * multiple of m) the Hann-windowed spectrum holds at SPALL_SUBHARMONIC_RATIO times the level
 * midway between them (a period-m motion driven at sub_f); an m dividing a larger one taken
 * is left out. The removals go in the order of the energy the spectrum holds at their
 * harmonics, largest first; a fundamental with fewer than two periods in the record is
 * skipped. *removed (may be NULL): the share of the energy taken; *sub_order (may be NULL):
 * the largest m taken, 1 if none. y may equal x. */
SPALL_API spall_status spall_periodic_remove(const double *x, size_t n, double fs, const double *f0,
                                             int nf, double sub_f, int sub_max, double *y,
                                             double *removed, int *sub_order);

/* ---------------------------------------------------------------- fast kurtogram */

/* The whole kurtogram: rows of levels 0, 1, 1.6, 2, 2.6, ..., L (Antoni 2007 fig. 4). */
typedef struct spall_kurtogram_map {
    int nlevel;     /* L, the deepest integer level                            */
    int nrows;      /* 2 L                                                     */
    double *level;  /* [nrows] level k or k + log2(3) - 1 (owned)               */
    double *bw;     /* [nrows] bandwidth of the row's bands, Hz (owned)         */
    size_t *nbands; /* [nrows] bands in the row: 2^k or 3 2^(k-1) (owned)       */
    size_t *offset; /* [nrows] start of the row's bands in kurt (owned)         */
    double *kurt;   /* [sum nbands] spectral kurtosis, band i of row r at
                       kurt[offset[r] + i], band i spans [i bw, (i+1) bw] (owned) */
    size_t nkurt;   /* total number of bands                                   */
} spall_kurtogram_map;

/* The band the kurtogram picks. */
typedef struct spall_kurtogram_pick {
    double fc;       /* centre frequency, Hz                                     */
    double bw;       /* bandwidth, Hz                                            */
    double level;    /* level of the row                                         */
    double kurtosis; /* excess kurtosis of the band's complex envelope            */
    int row;         /* row in the map                                           */
    size_t band;     /* band index in the row                                    */
} spall_kurtogram_pick;

/* Workspace for fast kurtograms of n-sample records down to level nlevel. */
typedef struct spall_kurtogram spall_kurtogram;

/* Make a workspace: n samples, 1 <= nlevel and n / 2^nlevel >= 64. */
SPALL_API spall_status spall_kurtogram_create(size_t n, int nlevel, spall_kurtogram **out);

/* Free a workspace (NULL is a no-op). */
SPALL_API void spall_kurtogram_free(spall_kurtogram *k);

/* The map computed by the last spall_kurtogram_compute (owned by the workspace). */
SPALL_API const spall_kurtogram_map *spall_kurtogram_get_map(const spall_kurtogram *k);

/* Fast kurtogram of x sampled at fs (Antoni 2007, 1/3-binary tree of quasi-analytic FIR
 * filters). Picks the band of largest kurtosis among bands of bandwidth >= min_bw Hz
 * (0: any). pick may be NULL. */
SPALL_API spall_status spall_kurtogram_compute(spall_kurtogram *k, const double *x, double fs,
                                               double min_bw, spall_kurtogram_pick *pick);

/* Deep copy of a map into dst (dst's arrays are allocated; free with spall_kurtogram_map_clear). */
SPALL_API spall_status spall_kurtogram_map_copy(const spall_kurtogram_map *src,
                                                spall_kurtogram_map *dst);

/* Number of columns of the plotting grid of a map: 3 2^L (every row's band count divides it). */
SPALL_API size_t spall_kurtogram_grid_cols(const spall_kurtogram_map *m);

/* Antoni's plotting matrix: grid[r * cols + c] = kurtosis of the band of row r that covers
 * column c (frequency (c + 0.5) fs / (2 cols)); grid holds nrows * cols values. */
SPALL_API spall_status spall_kurtogram_grid(const spall_kurtogram_map *m, double *grid);

/* Free the arrays of a map made by spall_kurtogram_map_copy and zero it. */
SPALL_API void spall_kurtogram_map_clear(spall_kurtogram_map *m);

/* ---------------------------------------------------------------- statistics */

/* Waveform statistics of one record. */
typedef struct spall_stats {
    size_t n;            /* samples                                                */
    double mean;         /* arithmetic mean                                        */
    double std;          /* standard deviation about the mean (1/n)                */
    double rms;          /* sqrt(mean(x^2)) (includes the mean)                    */
    double peak;         /* max |x|                                                */
    double peak_to_peak; /* max x - min x                                        */
    double crest;        /* peak / rms (0 when rms = 0)                            */
    double kurtosis;     /* m4 / m2^2 about the mean (3 for a Gaussian; 0 if m2 = 0) */
    double skewness;     /* m3 / m2^1.5 about the mean (0 if m2 = 0)               */
} spall_stats;

/* Statistics of x[0..n-1], n >= 1. */
SPALL_API spall_status spall_stats_compute(const double *x, size_t n, spall_stats *out);

/* ---------------------------------------------------------------- shaft speed */

/* The shaft speed estimated from a record's spectrum near a nominal speed. */
typedef struct spall_speed_estimate {
    double f_hz;   /* estimated shaft rate, Hz                                  */
    double rpm;    /* the same, rev/min                                         */
    double score;  /* harmonic sum at the estimate / harmonics, in (0, 1]       */
    int harmonics; /* harmonics summed (the shaft line and its first harmonics) */
    double search; /* the relative half-width searched, e.g. 0.03               */
    int at_edge;   /* 1 when the estimate sits at the edge of the search        */
    int lines;     /* harmonics 20 dB above their window's median at the estimate
                      (fewer than 2: no shaft line stands out; ignore the estimate) */
} spall_speed_estimate;

/* Harmonic-sum estimate of the shaft rate within f0 (1 -+ search) from x[0..n-1] at fs:
 * a Hann-windowed, 4x zero-padded amplitude spectrum, each harmonic k = 1..harmonics
 * normalised to its largest value within k f0 (1 -+ search), the sum maximised over the
 * candidates and refined by a parabola (src/signal/speed.c). */
SPALL_API spall_status spall_shaft_speed_estimate(const double *x, size_t n, double fs, double f0,
                                                  double search, int harmonics,
                                                  spall_speed_estimate *out);

/* ---------------------------------------------------------------- order tracking */

/* Tachometer threshold hysteresis, as a fraction of the channel's range max - min (chosen:
 * noise below 10 % of the pulse height gives one pulse per edge). */
#define SPALL_TACH_HYSTERESIS 0.1

/* Anti-alias cut-off, as a fraction of the Nyquist frequency of the angular sampling at the
 * lowest shaft speed, S f_min / 2 (chosen: 0.8), and the Butterworth order of its |H|^2
 * (chosen: 10; 1/(1 + 1.25^20) = -39 dB at that Nyquist frequency). */
#define SPALL_ORDER_CUTOFF_FRACTION 0.8
#define SPALL_ORDER_FILTER_ORDER 10

/* Most samples of an angle-domain record (chosen: 2^25). */
#define SPALL_ORDER_MAX_SAMPLES ((size_t)1 << 25)

/* Pulse times of a tachometer channel x[0..n-1] sampled at fs, first sample at t0 s: with
 * mid = (max + min)/2 and h = SPALL_TACH_HYSTERESIS (max - min), a pulse is a rise above
 * mid + h after the channel was below mid - h, timed at its last upward crossing of mid
 * before that, interpolated linearly between the two samples. Up to cap times go into
 * times[]; *count receives the number of pulses found (a constant channel has none).
 * level_lo, level_hi (may be NULL): mid - h and mid + h. */
SPALL_API spall_status spall_tach_pulses(const double *x, size_t n, double fs, double t0,
                                         double *times, size_t cap, size_t *count,
                                         double *level_lo, double *level_hi);

/* Options of spall_order_resample; spall_order_options_init sets the defaults shown. */
typedef struct spall_order_options {
    int samples_per_rev;    /* S; 0: the smallest even S >= fs / f_min (0)              */
    double cutoff_fraction; /* anti-alias cut-off / (S f_min / 2), (0, 1]
                               (SPALL_ORDER_CUTOFF_FRACTION)                            */
    int filter_order;       /* Butterworth order of the low-pass |H|^2 (SPALL_ORDER_FILTER_ORDER) */
} spall_order_options;

SPALL_API void spall_order_options_init(spall_order_options *o);

/* An angle-domain record: sample j at shaft angle rev0 + j / samples_per_rev rev. */
typedef struct spall_order_result {
    double *x;           /* [n] resampled record (owned; spall_order_result_free)     */
    size_t n;            /* samples                                                  */
    int samples_per_rev; /* S                                                        */
    double rev0;         /* angle of sample 0, rev                                   */
    double revolutions;  /* (n - 1) / S                                              */
    double f_min, f_max; /* lowest and highest mean shaft rate between angle points, rev/s */
    double f_mean;       /* revolutions between the first and last point / their time, rev/s */
    double cutoff_hz;    /* anti-alias cut-off, Hz (0: not filtered: it would be >= fs/2) */
    double cutoff_order; /* the same in orders at the lowest speed, cutoff_hz / f_min  */
    int filter_order;    /* Butterworth order used (0: not filtered)                  */
} spall_order_result;

/* Computed order tracking of x[0..n-1] (fs, first sample at t0 s) given the shaft angle at
 * nk >= 2 points: time kt[k] s at angle krev[k] rev, both strictly increasing (a tachometer
 * with N pulses per revolution: kt = pulse times, krev = k / N). The record is low-passed
 * (zero phase, FFT domain, gain spall_bandpass_gain(f, 0, fc, order)) at
 * fc = cutoff_fraction S f_min / 2, f_min the lowest rate between points (skipped when
 * fc >= fs/2); the time of each angle rev0 + j/S comes from the monotone cubic
 * (Fritsch-Carlson, as pchip) of time against angle through the points, and the low-passed
 * record is read there by Keys' cubic convolution. Only angles whose time lies inside both
 * the points and the record are kept. *out holds the angle-domain record. */
SPALL_API spall_status spall_order_resample(const double *x, size_t n, double fs, double t0,
                                            const double *kt, const double *krev, size_t nk,
                                            const spall_order_options *opt,
                                            spall_order_result *out);

/* Free the record of a result and zero it (NULL is a no-op). */
SPALL_API void spall_order_result_free(spall_order_result *r);

/* ---------------------------------------------------------------- helpers */

/* Largest n' <= n whose prime factors are all <= 7 (fast FFT length); 0 for n = 0. */
SPALL_API size_t spall_fft_good_size(size_t n);

#ifdef __cplusplus
}
#endif

#endif
