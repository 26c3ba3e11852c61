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

/* Graded evidence for one line family (chosen levels; docs/models.md "Diagnosis"). */
typedef enum spall_evidence_level {
    SPALL_EVIDENCE_ABSENT = 0, /* family p-value >= pfa_weak and the line rule not met        */
    SPALL_EVIDENCE_WEAK = 1,   /* p < pfa_weak, or the line rule met without a clear family   */
    SPALL_EVIDENCE_CLEAR = 2   /* p < pfa_clear, line rule met, modulation depth >= depth_min */
} spall_evidence_level;

/* The three diagnosis methods of Smith & Randall's CWRU benchmark (MSSP 64-65, 2015, 100-131). */
typedef enum spall_method_kind {
    SPALL_METHOD_KURTOGRAM = 0, /* envelope analysis of the band of largest spectral kurtosis   */
    SPALL_METHOD_CPW = 1,       /* cepstral pre-whitening, squared-envelope spectrum, whole band */
    SPALL_METHOD_BENCHMARK = 2, /* discrete components removed, kurtogram band, SES             */
    SPALL_METHOD_COUNT = 3
} spall_method_kind;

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
    int min_harmonics;    /* lines (the fundamental, harmonics, sidebands of found harmonics) to pass (2) */
    double pfa;           /* false-alarm probability of one line search   (0.01)                 */
    int prewhiten;        /* run the cepstral pre-whitening method (CPW), 0/1 (1)              */
    unsigned methods;     /* methods to run, bit m for spall_method_kind m; 0: all (0). Without
                             the benchmark method no family can be found periodic           */
    spall_band_mode band; /* band selection                               (SPALL_BAND_KURTOGRAM) */
    double band_lo;       /* fixed band low edge, Hz                      (0)                    */
    double band_hi;       /* fixed band high edge, Hz                     (0)                    */
    int kurtogram_levels; /* fast-kurtogram depth L; 0: min(7, log2(n/64)) (0)                  */
    double min_bw;      /* narrowest admissible band, Hz; 0: (nharm+1) x max fault frequency (0) */
    double highpass;    /* high-pass the record here first, Hz; 0: (nharm+1) x max fault
                           frequency; < 0: off; not in fixed-band mode (0)                   */
    int filter_order;   /* Butterworth order of the demodulation band   (6, chosen)            */
    const char *window; /* SES window                                   ("hann")               */
    double pfa_clear;   /* family p-value below which a family is clear (1e-4, chosen)         */
    double pfa_weak;    /* family p-value below which a family is weak  (1e-2, chosen)         */
    double depth_min;   /* least modulation depth of a clear family     (0.05, chosen)         */
    double discrete_db; /* discrete-component threshold over the local median, dB (10, chosen) */
    double floor_db;    /* instrument floor: white noise this far below the record's std, dB;
                           0: none                                      (70, chosen)           */
    int motion_chaotic; /* the record is the output of a simulated motion that its own
                           analysis found chaotic: a rotor rattling in its clearance impacts
                           at the ball-pass rate without a defect, so no verdict is
                           confident                                     (0)                    */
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
    double p;             /* P(noise alone gives a line this strong in the window); 1 when
                             coincident with a shaft harmonic                           */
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
    int passed;          /* fundamental found, harmonics + sidebands found >= min_harmonics */
    int confident;       /* clear in >= 2 methods, no rival clear (combined diagnosis only) */
    int nlines;          /* lines pooled into p_family                                     */
    double p_family;     /* Fisher's pooled p-value of the family (harmonics, sidebands, BSF) */
    double depth;        /* modulation depth: SES line / mean squared envelope (NaN: unknown) */
    spall_evidence_level level; /* graded evidence (combined: over the methods)             */
    int shallow;         /* significant family whose depth is below depth_min              */
    int periodic;        /* combined: found by a method but absent once the discrete
                            (periodic) components are removed: not fault evidence          */
    int via_ftf;         /* element: carried by the cage-rate (FTF) modulation family       */
    unsigned methods_clear; /* combined: bit m set when clear in method m                   */
    unsigned methods_weak;  /* combined: bit m set when weak in method m                    */
} spall_hypothesis;

/* The verdict and the ranked hypotheses. */
typedef struct spall_diagnosis {
    spall_hypothesis hyp[SPALL_FAULT_COUNT]; /* indexed by spall_fault_kind                */
    int rank[SPALL_FAULT_COUNT]; /* hypothesis indices, best first (passed before failed) */
    int fault;                   /* spall_fault_kind of the verdict, -1: no fault detected */
    const char *verdict;         /* "outer race fault", ..., "no fault detected"          */
    int confident;               /* the verdict's hypothesis is confident (0 when none)   */
    int cage_direct;             /* an FTF line stands in the raw amplitude spectrum        */
    char evidence[768];          /* the evidence in words (terminal, summary.json, report) */
} spall_diagnosis;

/* One method's result. */
typedef struct spall_method_result {
    int ran;                 /* 0 when not run (CPW with prewhiten = 0)                    */
    const char *name;        /* "kurtogram", "cpw", "benchmark"                            */
    double band_lo, band_hi; /* demodulation band, Hz                                      */
    double band_level;       /* kurtogram level of the band (-1 when not from it)          */
    double band_kurtosis;    /* excess kurtosis of the band's analytic signal              */
    double ses_mean;         /* mean squared envelope of the band (the SES's DC)           */
    double *ses;             /* [nbins] squared-envelope spectrum (owned)                  */
    spall_diagnosis diag;    /* this method's evidence (no combination rules)              */
} spall_method_result;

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
    spall_diagnosis diag;          /* combined verdict and evidence                             */
    spall_method_result method[SPALL_METHOD_COUNT]; /* each method's band, SES and evidence */
    int primary;                   /* the method whose band, SES and map are the fields above */
    int kurtogram_method;          /* the method whose map `kurtogram` is (-1: none); the
                                      primary one's when it has a map                          */
    double floor_rms;              /* standard deviation of the instrument floor added        */
    double synchronous_fraction;   /* share of the record's energy periodic at the shaft, cage
                                      or n ball-pass periods (removed for the benchmark method) */
    double discrete_fraction;      /* share of the rest in other discrete lines               */
    int subharmonic_order;         /* n of a period-n part of n ball-pass periods found and
                                      removed (1: none)                                       */
    double residual_over_floor_db; /* energy left for the benchmark method over the
                                      instrument floor's, dB (inf: no floor); below 20 dB its
                                      families count as weak at most                          */
} spall_analysis;

/* Set the defaults listed in spall_diag_options. */
SPALL_API void spall_diag_options_init(spall_diag_options *o);

/* Short name of a method ("kurtogram", "cpw", "benchmark"). */
SPALL_API const char *spall_method_name(spall_method_kind m);

/* "clear", "weak" or "absent". */
SPALL_API const char *spall_evidence_name(spall_evidence_level l);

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
