/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: bearing fault diagnosis by envelope analysis and fault-frequency matching.
 *
 * Procedure (Randall & Antoni 2011, MSSP 25:485-520, sec. 4 and fig. 27): optional cepstral
 * pre-whitening; a high-pass below the demodulation bands (Bedrosian); demodulation band chosen by
 * Antoni's fast kurtogram (or fixed); squared- envelope spectrum (SES); then, for each fault
 * hypothesis (cage FTF, outer race BPFO, inner race BPFI with shaft-rate sidebands, rolling element
 * 2 x BSF (and BSF) with cage-rate sidebands), a search for SES lines within a tolerance of each
 * harmonic, their amplitude and SNR over the local median of the SES, a constant-false-alarm
 * threshold, and a score. docs/parts/signal.md states every threshold and why. */
#ifndef SPALL_DIAGNOSIS_H
#define SPALL_DIAGNOSIS_H

#include <stddef.h>

#include "export.h"
#include "kinematics.h"
#include "signal.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_DIAG_MAX_HARM 8 /* most harmonics searched per hypothesis */

/* The fault hypotheses, in the order of spall_diagnosis.hyp. */
typedef enum spall_fault_kind {
    SPALL_FAULT_CAGE = 0,    /* FTF and harmonics                               */
    SPALL_FAULT_OUTER = 1,   /* BPFO and harmonics                              */
    SPALL_FAULT_INNER = 2,   /* BPFI and harmonics, sidebands at +- shaft rate  */
    SPALL_FAULT_ELEMENT = 3, /* 2 BSF and harmonics (and BSF), sidebands +- FTF */
    SPALL_FAULT_COUNT = 4
} spall_fault_kind;

/* How the demodulation band is chosen. */
typedef enum spall_band_mode {
    SPALL_BAND_KURTOGRAM = 0, /* fast kurtogram maximum (default) */
    SPALL_BAND_FIXED = 1,     /* band_lo .. band_hi                */
    SPALL_BAND_FULL = 2       /* whole band 0 .. fs/2              */
} spall_band_mode;

/* Diagnosis options; spall_diag_options_init sets the defaults shown. */
typedef struct spall_diag_options {
    double tol;           /* relative tolerance on fault frequencies      (0.02: covers slip)   */
    int nharm;            /* harmonics searched, 1..SPALL_DIAG_MAX_HARM   (4)                    */
    int min_harmonics;    /* harmonics (incl. the fundamental) to pass    (2)                    */
    double pfa;           /* false-alarm probability of one line search   (0.01)                 */
    int prewhiten;        /* cepstral pre-whitening first, 0/1            (1)                    */
    spall_band_mode band; /* band selection                               (SPALL_BAND_KURTOGRAM) */
    double band_lo;       /* fixed band low edge, Hz                      (0)                    */
    double band_hi;       /* fixed band high edge, Hz                     (0)                    */
    int kurtogram_levels; /* fast-kurtogram depth L; 0: min(7, log2(n/64)) (0)                  */
    double min_bw;      /* narrowest admissible band, Hz; 0: (nharm+1) x max fault frequency (0) */
    double highpass;    /* high-pass the record here first, Hz; 0: (nharm+1) x max fault
                           frequency; < 0: off; not in fixed-band mode (0)                   */
    int filter_order;   /* Butterworth order of the demodulation band   (6, chosen)            */
    const char *window; /* SES window                                   ("hann")               */
} spall_diag_options;

/* One searched spectral line. */
typedef struct spall_line {
    double f_expected;    /* where it was searched (centre), Hz                         */
    double f_lo, f_hi;    /* search window, Hz                                          */
    double f;             /* frequency of the largest bin in the window (interpolated), Hz */
    double amp;           /* SES amplitude there (units of x squared)                   */
    double median;        /* local median of the SES around it                          */
    double snr_db;        /* 20 log10(amp / median), dB                                 */
    double thr_db;        /* detection threshold for this window, dB                    */
    int found;            /* snr_db >= thr_db and not coincident with a shaft harmonic  */
    int shaft_coincident; /* the window holds an integer multiple of the shaft rate    */
} spall_line;

/* Evidence for one fault hypothesis. */
typedef struct spall_hypothesis {
    spall_fault_kind kind;
    const char *name;  /* "outer race", "inner race", "rolling element", "cage"      */
    const char *key;   /* "bpfo", "bpfi", "bsf2", "ftf"                                */
    double f_kin;      /* kinematic fundamental, Hz                                    */
    double sb_spacing; /* sideband spacing, Hz (0: none searched)                      */
    int nharm;         /* harmonics searched                                            */
    spall_line harm[SPALL_DIAG_MAX_HARM];  /* harmonic k+1 of f_kin                       */
    spall_line sb_lo[SPALL_DIAG_MAX_HARM]; /* harmonic k+1 - sb_spacing                   */
    spall_line sb_hi[SPALL_DIAG_MAX_HARM]; /* harmonic k+1 + sb_spacing                   */
    int has_extra;       /* element: the BSF line is searched too                         */
    spall_line extra;    /* BSF line (element hypothesis only)                            */
    int harmonics_found; /* found harmonic lines (+ BSF for the element)                  */
    int sidebands_found; /* found sideband lines                                          */
    double score;        /* sum of (snr - thr) dB of found harmonics + 1/2 of sidebands    */
    int passed;          /* fundamental found and harmonics_found >= min_harmonics        */
    int confident;       /* passed and the fundamental >= 6 dB above its threshold (chosen) */
} spall_hypothesis;

/* The verdict and the ranked hypotheses. */
typedef struct spall_diagnosis {
    spall_hypothesis hyp[SPALL_FAULT_COUNT]; /* indexed by spall_fault_kind                */
    int rank[SPALL_FAULT_COUNT]; /* hypothesis indices, best first (passed before failed) */
    int fault;                   /* spall_fault_kind of the verdict, -1: no fault detected */
    const char *verdict;         /* "outer race fault", ..., "no fault detected"          */
    int confident;               /* the verdict's hypothesis is confident (0 when none)   */
} spall_diagnosis;

/* Everything the pipeline computed (heap object; arrays owned). */
typedef struct spall_analysis {
    double fs;                 /* sampling rate, Hz                                        */
    size_t n_input;            /* samples given                                             */
    size_t n;                  /* samples used: largest 2^a 3^b 5^c 7^d <= n_input          */
    spall_stats stats;         /* statistics of the samples used (before whitening)        */
    int prewhitened;           /* 1 when cepstral pre-whitening was applied                 */
    double highpass;           /* high-pass corner applied before band selection, Hz (0: none) */
    spall_band_mode band_mode; /* how the band was chosen                                */
    double band_lo, band_hi;   /* demodulation band, Hz                                    */
    double band_fc, band_bw;   /* its centre and width, Hz                                 */
    double band_level;         /* kurtogram level of the band (-1 when not from it)         */
    double band_kurtosis;      /* excess kurtosis of the band's analytic signal (-2 base)   */
    size_t nbins;              /* SES bins, n/2 + 1                                         */
    double df;                 /* SES bin spacing fs/n, Hz                                  */
    double *ses;               /* [nbins] squared-envelope spectrum (owned)                 */
    spall_kurtogram_map kurtogram; /* the whole map (owned; nrows = 0 when not computed)  */
    spall_diagnosis diag;          /* verdict and evidence                                      */
} spall_analysis;

/* Set the defaults listed in spall_diag_options. */
SPALL_API void spall_diag_options_init(spall_diag_options *o);

/* Short name of a fault kind ("outer race"). */
SPALL_API const char *spall_fault_name(spall_fault_kind k);

/* Match fault frequencies in a squared-envelope spectrum ses[0..nbins-1] of bin spacing df. */
SPALL_API spall_status spall_diagnose_spectrum(const double *ses, size_t nbins, double df,
                                               const spall_freqs *f, const spall_diag_options *opt,
                                               spall_diagnosis *out);

/* The whole pipeline on x[0..n-1] at fs: statistics, pre-whitening, band, SES, diagnosis.
 * opt NULL: defaults. *out is a new analysis; free with spall_analysis_free. */
SPALL_API spall_status spall_analysis_run(const double *x, size_t n, double fs,
                                          const spall_freqs *f, const spall_diag_options *opt,
                                          spall_analysis **out);

/* Free an analysis and its arrays (NULL is a no-op). */
SPALL_API void spall_analysis_free(spall_analysis *a);

#ifdef __cplusplus
}
#endif

#endif
