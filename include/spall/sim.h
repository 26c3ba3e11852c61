/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the simulation driver — a model, an integrator, a protocol.
 *
 * spall_sim_run integrates a model from its initial state (or a given state) over
 * [0, t_end], discards the transient [0, t_transient), streams the model's outputs on a
 * uniform grid to a sink (so memory does not grow with the duration), accumulates
 * steady-state statistics of every output, and records stroboscopic Poincaré points at
 * each requested period. The integration is chunked at the Poincaré times, so the
 * points are exact states, not interpolations. Every steady-state Poincaré point goes to
 * the sink's point callback as it is taken; the result keeps only the last
 * points_window of each section (a bounded window), so memory does not grow with the
 * duration either. */
#ifndef SPALL_SIM_H
#define SPALL_SIM_H

#include <stddef.h>

#include "export.h"
#include "integrator.h"
#include "model.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_SIM_MAX_SECTIONS 4

/* Default number of Poincaré points kept per section in the result (the last ones).
 * Chosen: 4096 = 64 x the largest period-n that spall_motion_classify looks for by
 * default (max_period 64), i.e. 64 repetitions of the longest period for period
 * detection, its "settled second half" and "transient quarters" tests, and enough
 * neighbours for its Rosenstein estimate, whose O(n^2) search it also bounds. At 4
 * states this is 128 kB a section. */
#define SPALL_SIM_POINTS_WINDOW ((size_t)4096)

typedef struct spall_sim_opts {
    const char *integrator;        /* registry name ("rk4", "dopri5")               */
    spall_integrator_opts iopts;   /* step / tolerances                             */
    double t_end;                  /* duration, s (> 0)                             */
    double t_transient;            /* outputs before this time are discarded, s     */
    double dt_out;                 /* output sample interval, s (> 0)               */
    size_t n_sections;             /* number of Poincaré sections (0..4)            */
    double section_period[SPALL_SIM_MAX_SECTIONS]; /* stroboscopic periods, s       */
    char section_name[SPALL_SIM_MAX_SECTIONS][16]; /* "ballpass", "shaft", ...      */
    const double *y0;              /* initial state, or NULL for the model's own    */
    size_t points_window;          /* Poincaré points kept per section in the result
                                      (the last ones): 0 = SPALL_SIM_POINTS_WINDOW,
                                      SIZE_MAX = every point (grows with the duration) */
    volatile int *stop_flag;       /* optional: set non-zero (e.g. by SIGINT) to stop
                                      cleanly; the result is then marked partial    */
    void (*progress)(double t, double t_end, void *user); /* optional, called per chunk */
    void *progress_user;
} spall_sim_opts;

/* A consumer of the sampled outputs (e.g. the streaming CSV/.mat writer). */
typedef struct spall_sim_sink {
    /* called once per steady-state sample with the n outputs; non-zero = error
     * (the sink reports it through SPALL_ERROR and the run stops with that status) */
    spall_status (*sample)(void *user, double t, const double *out, size_t n);
    void *user;
    /* optional (may be NULL): called once per steady-state Poincaré point, in time order
     * within a section, with the section index, its time k*T (s) and the n_state state
     * values; non-zero = error, as for sample. Every point is streamed, also those that
     * the result's bounded window no longer holds. */
    spall_status (*point)(void *user, size_t section, double t, const double *y, size_t n_state);
} spall_sim_sink;

/* Steady-state statistics of one output. */
typedef struct spall_sim_stats {
    double mean, rms, std, min, max, p2p;
} spall_sim_stats;

typedef struct spall_sim_result {
    spall_counters counters;       /* integrator work                               */
    size_t n_samples;              /* steady-state samples streamed                 */
    size_t n_outputs;
    spall_sim_stats *stats;        /* owned, n_outputs                              */
    size_t n_state;
    size_t n_sections;
    char section_name[SPALL_SIM_MAX_SECTIONS][16];
    double section_period[SPALL_SIM_MAX_SECTIONS];
    size_t n_points[SPALL_SIM_MAX_SECTIONS];   /* Poincaré points kept: the last
                                                  min(n_points_total, points_window)  */
    size_t n_points_total[SPALL_SIM_MAX_SECTIONS]; /* steady-state Poincaré points taken
                                                  (and streamed to sink->point); the
                                                  first kept one is point number
                                                  n_points_total - n_points (from 0)  */
    double *points[SPALL_SIM_MAX_SECTIONS];    /* owned, n_points x n_state, row-major,
                                                  in time order                       */
    double t_final;                /* time reached                                  */
    double *y_final;               /* owned, n_state: state at t_final              */
    int partial;                   /* 1 when stopped early (stop_flag)              */
} spall_sim_result;

/* Defaults: rk4, t_end 0 (must be set), no transient, no sections. */
SPALL_API spall_sim_opts spall_sim_opts_default(void);

/* Run. On error the result holds what was computed up to the failure (counters,
 * t_final) and must still be freed. */
SPALL_API spall_status spall_sim_run(spall_model *m, const spall_sim_opts *o,
                                     const spall_sim_sink *sink, spall_sim_result *r);

SPALL_API void spall_sim_result_free(spall_sim_result *r);

#ifdef __cplusplus
}
#endif

#endif
