/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the measurement stage of a simulated sensor channel — anti-alias filtering,
 * decimation to the sensor's sample rate, and additive measurement noise at a chosen SNR.
 *
 * The model is integrated at a high internal rate (the solver's output rate fs_in); the
 * sensor channel is low-pass filtered and decimated by the integer factor R = fs_in/fs_out:
 *   - zero-phase: a linear-phase (symmetric) Kaiser-windowed sinc FIR whose delay is
 *     removed, y[m] = sum_k h[k] x[m R + k - (N-1)/2] (non-causal, for offline records;
 *     the record is extended by even reflection at both ends);
 *   - causal: the same FIR, y[m] = sum_k h[k] x[m R - k] (delay (N-1)/2 input samples,
 *     zeros before the start), as a real-time acquisition would give;
 *   - none: plain decimation y[m] = x[m R] (aliases; for comparison only).
 * The FIR passes [0, 0.4 fs_out] within 0.01 dB and stops [0.5 fs_out, fs_in/2] by
 * >= 90 dB (Kaiser beta = 8.96, N = 2 ceil((A - 7.95)/(14.36 dF)/2) + 1 taps for the
 * transition dF = 0.1 fs_out/fs_in; Kaiser 1974, Oppenheim & Schafer eq. 7.63).
 * Noise: white Gaussian (GSL mt19937, seeded) of standard deviation
 * sigma = std(y) / 10^(SNR/20), added after decimation, so SNR is the ratio of the
 * record's AC power to the noise power, in dB; or a fixed floor sigma = noise_rms (the
 * same sensor on a healthy and a damaged bearing: their signals differ by orders of
 * magnitude, the noise does not). */
#ifndef SPALL_SENSOR_H
#define SPALL_SENSOR_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

struct spall_case;

typedef enum spall_antialias {
    SPALL_AA_ZERO_PHASE = 0, /* symmetric FIR, delay removed           */
    SPALL_AA_CAUSAL = 1,     /* the same FIR, causal                   */
    SPALL_AA_NONE = 2        /* plain decimation                       */
} spall_antialias;

typedef struct spall_sensor_opts {
    double fs_out;          /* sensor sample rate, Hz; 0 = the input rate (no decimation) (0) */
    spall_antialias filter; /* anti-alias filter                          (SPALL_AA_ZERO_PHASE) */
    double snr_db;          /* noise SNR, dB; INFINITY = no noise                  (INFINITY) */
    double noise_rms;       /* absolute noise standard deviation in the channel's unit; > 0:
                               a fixed noise floor, used instead of snr_db        (0)        */
    unsigned long seed;     /* noise generator seed                                       (1) */
} spall_sensor_opts;

/* The defaults shown above. */
SPALL_API void spall_sensor_opts_init(spall_sensor_opts *o);

/* The sensor options of a case ([housing] noise_snr or noise_rms, noise_seed,
 * sensor_sample_rate, antialias); setting both noise keys is an error. */
SPALL_API spall_status spall_sensor_opts_from_case(const struct spall_case *c,
                                                   spall_sensor_opts *o);

/* The decimation factor for input rate fs_in: fs_in / fs_out, which must be a whole
 * number (within 1e-9); 1 when fs_out is 0 or equal to fs_in. */
SPALL_API spall_status spall_sensor_factor(const spall_sensor_opts *o, double fs_in,
                                           size_t *factor);

/* Number of FIR taps for decimation factor R (1 when R = 1 or the filter is none). */
SPALL_API size_t spall_sensor_taps(const spall_sensor_opts *o, size_t factor);

/* Apply the channel to x[0..n-1] sampled at fs_in: y gets ceil(n / R) samples (y must
 * hold that many; n_out and fs_out may be NULL). y may not alias x. */
SPALL_API spall_status spall_sensor_apply(const spall_sensor_opts *o, const double *x, size_t n,
                                          double fs_in, double *y, size_t *n_out, double *fs_out);

#ifdef __cplusplus
}
#endif

#endif
