/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: parameter sweeps and bifurcation diagrams (seeds 000 and 004).
 *
 * A sweep runs one case at every point of a grid of case-key values: each axis is a
 * case key with a range START:STOP:STEP (units allowed on every part, or on the last one
 * only: "7000:16000:50 rpm") or an explicit list "a,b,c"; several axes make a grid (the
 * first axis varies slowest). For every point it simulates with the case's protocol
 * (N_t periods, the first N_q discarded, or durations), and keeps the Poincare points of
 * one section (the state and every model output at those instants), RMS and peak-to-peak
 * of every output, the amplitude spectrum of one output (a bounded number of bins,
 * SPALL_SWEEP_SPECTRUM_BINS) and its strongest lines, the motion type
 * (period-n, quasi-periodic, chaotic) and, on request, the largest Lyapunov exponent
 * (Benettin, on the model's own ODE).
 *
 * Results folder DIR:
 *   manifest.json            what is swept (case echo, axes, options) and its hash
 *   points/pNNNNNNNN.bin     one small record per finished point, committed atomically
 *   sweep.csv, sweep.mat     one row per point (wide form)
 *   bifurcation.csv, .mat    one row per Poincare point (long form)
 *   summary.json             per-point motion with the evidence, regimes, partial flag
 * The tables are assembled from the point records in index order, so a sweep killed at
 * any moment (SIGKILL included) resumes by computing only the missing records, and
 * shards (--shard I/N, MPI ranks) merge into the same tables as one run. Each point is
 * computed by its own model instance with no shared mutable state: the result of a
 * point does not depend on the thread, the order or the process that computed it.
 *
 * Continuation (opts.continuation): each line of the grid along the last axis is one
 * branch, swept up and then down, every point starting from the previous point's final
 * state. A branch is sequential; branches run in parallel. */
#ifndef SPALL_SWEEP_H
#define SPALL_SWEEP_H

#include <stddef.h>
#include <stdint.h>

#include "case.h"
#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_SWEEP_MAX_AXES 4          /* --param flags per sweep                 */
#define SPALL_SWEEP_MAX_FREQS 8         /* spectral lines kept per point           */
#define SPALL_SWEEP_MAX_POINTS 10000000 /* grid points per sweep (sanity bound) */
/* The amplitude spectrum kept per point (of the --freq-output output, the spectrum its
 * lines come from): from 0 Hz up to SPALL_SWEEP_SPECTRUM_ORDERS times the frequency of
 * the Poincare section (capped at the Nyquist frequency), in at most
 * SPALL_SWEEP_SPECTRUM_BINS bins; a longer range keeps the largest of each run of
 * adjacent bins (peaks keep their height; the bin spacing grows by the run length). */
#define SPALL_SWEEP_SPECTRUM_BINS 2048
#define SPALL_SWEEP_SPECTRUM_ORDERS 32

/* One axis of the grid: a case key and its values. */
typedef struct spall_sweep_axis {
    char key[64];          /* case key as given, "operating.speed"                      */
    char column[64];       /* MATLAB identifier for tables, "operating_speed"           */
    char unit[24];         /* SI unit of value[] ("rad/s"), "" for counts and names      */
    char display_unit[24]; /* unit of the descriptor for plots ("rpm"), else = unit   */
    double display_factor; /* SI per display unit (rpm: 2 pi/60)                      */
    int numeric;           /* 1: value[] is the quantity; 0: the index into the list    */
    size_t n;              /* number of values                                         */
    double *value;         /* owned, n: SI value (or list index)                        */
    char **text;           /* owned, n: the value as given to spall_case_set            */
} spall_sweep_axis;

/* Parse "KEY=START:STOP:STEP" or "KEY=a,b,c" against the descriptor table; every value
 * is checked with spall_case_set on a copy of base. Errors (SPALL_EINVAL, SPALL_EPARSE,
 * SPALL_EUNITS, SPALL_ERANGE, SPALL_ENOTFOUND) name the flag text and the valid form. */
SPALL_API spall_status spall_sweep_axis_parse(const spall_case *base, const char *arg,
                                              spall_sweep_axis *ax);

/* Free an axis' arrays (safe on a zeroed axis). */
SPALL_API void spall_sweep_axis_free(spall_sweep_axis *ax);

/* Options of a sweep. */
typedef struct spall_sweep_opts {
    size_t n_axes;                   /* 1..SPALL_SWEEP_MAX_AXES                              */
    const spall_sweep_axis *axes;    /* borrowed, n_axes                                     */
    int continuation;                /* 1 = up-then-down branches along the last axis    0  */
    int lyapunov;                    /* 1 = Benettin exponent per point                  0  */
    size_t lyapunov_periods;         /* renormalisations (one per section period)      200  */
    char section[16];                /* Poincare section name, "" = the case's first     "" */
    char freq_output[32];            /* output whose spectrum gives the lines,        "x"  */
    size_t n_freqs;                  /* spectral lines kept (<= SPALL_SWEEP_MAX_FREQS)   3  */
    int threads;                     /* OpenMP threads, 0 = OpenMP's default             0  */
    size_t shard_index, shard_count; /* compute only points i with i % count == index 0, 1 */
    volatile int *stop_flag;         /* optional: non-zero = start no new point            */
    /* optional: called (from one thread at a time) after each point; done counts the
     * points of this shard finished so far, including those found on resume */
    void (*progress)(size_t done, size_t total, size_t computed, void *user);
    void *progress_user;
    unsigned phases; /* SPALL_SWEEP_PHASE_* bits, 0 = all                 0  */
} spall_sweep_opts;

/* Phases of spall_sweep_run (opts.phases; 0 = all three). An MPI driver prepares on one
 * rank, computes on every rank (each its shard), and assembles on one rank. */
#define SPALL_SWEEP_PHASE_PREPARE 0x1u  /* check input, prepare DIR, write manifest.json  */
#define SPALL_SWEEP_PHASE_COMPUTE 0x2u  /* compute this shard's missing records          */
#define SPALL_SWEEP_PHASE_ASSEMBLE 0x4u /* tables and summary.json from the records      */

/* Defaults (see the field comments). */
SPALL_API spall_sweep_opts spall_sweep_opts_default(void);

/* Number of points of the sweep: the grid size, twice it with continuation. */
SPALL_API size_t spall_sweep_count(const spall_sweep_opts *o);

/* The result of one point (what a point record holds). */
typedef struct spall_sweep_point {
    uint64_t index;  /* point index                                            */
    int failed;      /* 1 when the simulation failed (message in error)         */
    char error[240]; /* the failure, or ""                                      */
    size_t n_axes;
    double param[SPALL_SWEEP_MAX_AXES]; /* axis values (SI, or list index)               */
    int branch, direction, step;        /* continuation: branch, 0 up / 1 down, step in branch  */
    size_t n_state, n_outputs;
    double *rms, *p2p, *mean; /* owned, n_outputs each                                  */
    int motion;               /* spall_motion                                           */
    size_t period;            /* n of period-n, else 0                                  */
    double lyapunov;          /* 1/s: Benettin (opts.lyapunov) or the classifier's; NAN  */
    double roughness;         /* closed-curve roughness, NAN when not computed           */
    char reason[200];         /* the classifier's evidence                               */
    size_t n_freqs;
    double freq[SPALL_SWEEP_MAX_FREQS], amp[SPALL_SWEEP_MAX_FREQS]; /* Hz, output unit   */
    size_t n_poincare;     /* Poincare points kept                                   */
    double *poincare;      /* owned, n_poincare x n_outputs: outputs at the points   */
    double *y_final;       /* owned, n_state: state at t_final (continuation)        */
    double t_final;        /* s                                                      */
    long steps, rhs_calls; /* integrator work                                        */
    size_t n_spec;         /* bins of the kept amplitude spectrum (0 = none)           */
    double spec_df;        /* Hz: its bin spacing (bin k at k spec_df)                 */
    float *spec;           /* owned, n_spec: amplitude, unit of --freq-output          */
} spall_sweep_point;

/* Free a point's arrays (safe on a zeroed point). */
SPALL_API void spall_sweep_point_free(spall_sweep_point *p);

/* Compute point `index` of the sweep from base: apply the axis values, build bearing,
 * model and protocol, simulate from y0 (NULL = the model's initial state), analyse.
 * A failed simulation is a result (p->failed = 1), not an error; errors are bad input
 * or out of memory. */
SPALL_API spall_status spall_sweep_point_run(const spall_case *base, const spall_sweep_opts *o,
                                             uint64_t index, const double *y0,
                                             spall_sweep_point *p);

/* Check every point's case (values, cross-key checks, bearing, model, protocol) without
 * simulating: the sweep refuses bad input before it writes anything. */
SPALL_API spall_status spall_sweep_check(const spall_case *base, const spall_sweep_opts *o);

/* Hash (FNV-1a 64) of what determines the results: the case echo, the axes and the
 * options that change a point (continuation, lyapunov, section, spectral output). */
SPALL_API uint64_t spall_sweep_hash(const spall_case *base, const spall_sweep_opts *o);

/* Run (or, with resume, continue) the sweep into dir: write manifest.json (or check it
 * against this sweep's hash when resuming), compute the missing point records of this
 * shard, then assemble the tables and summary.json (marked partial when points are
 * missing: stopped, another shard's, or failed to commit). *n_computed (may be NULL)
 * gets the number of points computed by this call. Without resume, a non-empty dir is
 * SPALL_EEXIST unless force (which removes the old records first). */
SPALL_API spall_status spall_sweep_run(const spall_case *base, const spall_sweep_opts *o,
                                       const char *dir, int resume, int force, size_t *n_computed);

/* What the assembled tables hold, for plots and reports (owned arrays). */
typedef struct spall_sweep_summary {
    size_t n_total;  /* points of the sweep                                       */
    size_t n_done;   /* points with a record                                      */
    size_t n_failed; /* of those, failed simulations                              */
    int partial;     /* n_done < n_total                                          */
    size_t n_axes;
    char axis_key[SPALL_SWEEP_MAX_AXES][64];
    char axis_unit[SPALL_SWEEP_MAX_AXES][24]; /* display unit                      */
    double axis_factor[SPALL_SWEEP_MAX_AXES]; /* SI per display unit                */
    size_t n_outputs;
    char (*output_name)[32]; /* owned, n_outputs                                       */
    char (*output_unit)[16]; /* owned, n_outputs                                       */
    size_t n_rows;           /* finished, successful points                            */
    double *param0;          /* owned, n_rows: first axis value (display unit)          */
    int *direction;          /* owned, n_rows: 0 up / 1 down                           */
    double *rms;             /* owned, n_rows x n_outputs                              */
    int *motion;             /* owned, n_rows                                          */
    size_t *period;          /* owned, n_rows                                          */
    size_t n_bif;            /* Poincare points in all                                  */
    double *bif_param;       /* owned, n_bif: first axis value (display unit)           */
    double *bif_value;       /* owned, n_bif x n_outputs                                */
    int *bif_direction;      /* owned, n_bif                                           */
    size_t *bif_row;         /* owned, n_bif: the row (0..n_rows-1) of each point       */
    size_t n_freqs;          /* strongest spectral lines kept per point                 */
    char freq_output[32];    /* the output they are of                                  */
    char freq_unit[16];      /* its unit                                                */
    double *freq, *amp;      /* owned, n_rows x n_freqs: Hz and amplitude (0 = none)    */
    size_t *spec_n;          /* owned, n_rows: bins of each row's kept spectrum (0 none) */
    double *spec_df;         /* owned, n_rows: their spacing, Hz                         */
    size_t *spec_off;        /* owned, n_rows: where row r's bins start in spec          */
    float *spec;             /* owned: every row's bins, one after the other             */
} spall_sweep_summary;

/* Assemble dir's tables (sweep.*, bifurcation.*, summary.json) from its manifest and
 * point records; sum (may be NULL) receives the data for plots. extra_json (may be NULL)
 * is a JSON object text merged into summary.json under "run". */
SPALL_API spall_status spall_sweep_assemble(const char *dir, const char *extra_json,
                                            spall_sweep_summary *sum);

/* Free a summary's arrays. */
SPALL_API void spall_sweep_summary_free(spall_sweep_summary *s);

/* Merge shard folders into out: their manifests must carry the same hash; the point
 * records are copied (a point found in several shards must be identical) and the tables
 * assembled as for one run. */
SPALL_API spall_status spall_sweep_merge(const char *const *dirs, size_t n_dirs, const char *out,
                                         int force, spall_sweep_summary *sum);

#ifdef __cplusplus
}
#endif

#endif
