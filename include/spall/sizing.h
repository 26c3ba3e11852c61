/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the width of a localized race defect (spall) from a vibration record.
 *
 * An element crossing a spall of width W gives two events per pass: the entry (the element
 * unloads as it drops in: a step, seen in a low band) and the exit (it strikes the trailing
 * edge: an impulse that rings the structure's resonances, seen in the resonance band). Their
 * separation dt is the time the element centre takes to cross the defect, so W = v_rel dt
 * with v_rel the speed of the element centre's projection on the defective race relative to
 * that race (Sawalhi & Randall 2011, MSSP 25:846-870, sec. 2-3; Epps 1991, PhD thesis,
 * University of Canterbury). Procedure: the fault family from spall_analysis_run; the fault
 * period from the measured SES lines; synchronous averaging over the passes, each re-aligned
 * on its exit (cross-correlation of the resonance-band squared envelope within +-10 % of a
 * period), resampled to a whole number of samples per period; the exit at the peak of the
 * averaged squared envelope, the entry at the extremum of the derivative of the averaged
 * low-band signal (the exit's own low-band pulse removed) of the sign opposite to that
 * pulse; dt's spread over blocks of passes.
 * docs/parts/sizing.md gives the equations and every chosen threshold. */
#ifndef SPALL_SIZING_H
#define SPALL_SIZING_H

#include <stddef.h>

#include "bearing.h"
#include "diagnosis.h"
#include "export.h"
#include "kinematics.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the estimator concluded. Anything but SPALL_SIZE_OK is a refusal with a reason. */
typedef enum spall_size_outcome {
    SPALL_SIZE_OK = 0,          /* a width estimate                                        */
    SPALL_SIZE_NOT_CLEAR = 1,   /* the race's fault family is not clear in the diagnosis   */
    SPALL_SIZE_NO_ENTRY = 2,    /* no double event: the entry does not stand above the noise */
    SPALL_SIZE_OUT_OF_RANGE = 3,/* dt under the low band's resolution (or 2 samples), or the
                                   entry at the edge of the half-period search               */
    SPALL_SIZE_FEW_PASSES = 4,  /* fewer passes than the averaging needs                   */
    SPALL_SIZE_UNSUPPORTED = 5  /* a rolling-element or cage fault: not sized              */
} spall_size_outcome;

/* Options; spall_size_options_init sets the defaults shown. */
typedef struct spall_size_options {
    int race;              /* SPALL_FAULT_OUTER or SPALL_FAULT_INNER; -1: the verdict's (-1) */
    double band_lo;        /* resonance band, Hz; band_hi <= band_lo: the diagnosis' band (0) */
    double band_hi;        /*                                                           (0)  */
    double low_hi;         /* upper edge of the low band, Hz; 0: min(fs/20, band_lo/2)   (0)  */
    double align;          /* re-alignment search, fraction of the period   (0.10, chosen)     */
    double entry_snr;      /* least |entry| / standard error of the average (3, chosen)        */
    int blocks;            /* blocks of passes for the spread                (8, chosen)        */
    int min_passes;        /* fewest passes averaged                         (16, chosen)       */
    double max_rel_se;     /* largest standard error of dt over the blocks, fraction of dt
                              (0.5, chosen): beyond it the blocks disagree: no double event   */
    const spall_diag_options *diag; /* diagnosis options (NULL: defaults)                      */
} spall_size_options;

/* The estimate (heap object; arrays owned). Times are relative to the averaged exit grid
 * point 0 (the exit aligned there), seconds. Widths in m. */
typedef struct spall_size_result {
    spall_size_outcome outcome;
    char reason[512];        /* a refusal's reason, or a one-line summary of the estimate   */
    int race;                /* SPALL_FAULT_OUTER / SPALL_FAULT_INNER (-1: none)             */
    spall_analysis *analysis;/* the diagnosis run on the record (owned)                     */
    double f_kin;            /* kinematic fault frequency (BPFO or BPFI), Hz                 */
    double f_ses;            /* from the measured SES lines (NaN: none found), Hz            */
    double f_fault;          /* fault frequency of the averaging, from the aligned exits, Hz */
    double band_lo, band_hi; /* resonance band, Hz                                          */
    double low_lo, low_hi;   /* low band, Hz                                                */
    double race_radius;      /* R: (d_m + D)/2 outer, (d_m - D)/2 inner, m                  */
    double v_rel;            /* R 2 pi f_fault / Z, m/s                                     */
    size_t passes;           /* passes averaged                                             */
    int nblocks;             /* blocks of the spread                                        */
    double dt;               /* exit - entry of the whole average, s                        */
    double dt_se;            /* std of the block dt / sqrt(blocks), s                       */
    double dt_iqr;           /* interquartile range of the block dt, s                      */
    double block_dt[32];     /* each block's dt, s (NaN: not located)                       */
    double width, width_se, width_iqr; /* v_rel x the above, m                              */
    double t_entry, t_exit;  /* located events, s                                           */
    double entry_snr;        /* |entry derivative| / median standard error of the average   */
    double resolution;       /* least dt resolved: the main-lobe width of the low band's
                                impulse response (twice its first zero), s                 */
    double align_rms;        /* rms of the exits' scatter about a uniform train, s          */
    size_t navg;             /* samples of the averaged pass                                */
    double avg_dt;           /* their spacing, s (1 / (f_fault navg))                       */
    double avg_t0;           /* time of sample 0, s (about -T/2)                            */
    double *avg_env;         /* [navg] averaged squared envelope of the resonance band     */
    double *avg_low;         /* [navg] averaged low-band signal                            */
    double *avg_dlow;        /* [navg] its derivative (units per s)                        */
} spall_size_result;

/* Set the defaults listed in spall_size_options. */
SPALL_API void spall_size_options_init(spall_size_options *o);

/* "estimate", "fault not clear", "no double event", "out of range", "too few passes",
 * "not supported". */
SPALL_API const char *spall_size_outcome_name(spall_size_outcome o);

/* Estimate the defect width from x[0..n-1] at fs Hz; b gives the geometry (Z, D, d_m), f the
 * kinematic frequencies at the record's speed. A refusal is SPALL_OK with outcome != OK;
 * bad arguments are errors. Free *out with spall_size_result_free. */
SPALL_API spall_status spall_size_estimate(const double *x, size_t n, double fs,
                                           const spall_bearing *b, const spall_freqs *f,
                                           const spall_size_options *o, spall_size_result **out);

/* Free a result (NULL is a no-op). */
SPALL_API void spall_size_result_free(spall_size_result *r);

#ifdef __cplusplus
}
#endif

#endif
