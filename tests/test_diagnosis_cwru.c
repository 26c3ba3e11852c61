/* Diagnosis of measured CWRU records (shared/data/cwru/README.md): 130 (outer race 0.007 in)
 * must be an outer-race fault with BPFO ranked first, 105 (inner race) an inner-race fault with
 * BPFI first, 97 (healthy, 48 kHz) "no fault detected", and 118 (ball 0.007 in, whose fault line
 * the record does not show) no confident race fault. The same verdicts are required of the
 * fan-end and base accelerometers of the same runs (independent sensors, not used to set any
 * threshold), and of four disjoint quarters of each drive-end record; the whole drive-end
 * records of 130 and 105 must be confident, 118 must get no confident wrong class. Fault frequencies from the
 * CWRU multipliers of shaft speed (README; CWRU Bearing Data Center) and the record's own X<nnn>RPM.
 * Reads the .mat files with matio directly. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <matio.h>

#include "check.h"
#include "spall/diagnosis.h"

static char datadir[1024];

/* Read a double vector variable; NULL when the file or variable is missing. */
static double *read_var(const char *file, const char *var, size_t *n)
{
    mat_t *m = Mat_Open(file, MAT_ACC_RDONLY);
    if (!m) return NULL;
    matvar_t *v = Mat_VarRead(m, var);
    double *x = NULL;
    if (v && v->class_type == MAT_C_DOUBLE && v->data_type == MAT_T_DOUBLE && v->rank == 2) {
        *n = v->dims[0] * v->dims[1];
        x = malloc(*n * sizeof *x);
        if (x) memcpy(x, v->data, *n * sizeof *x);
    }
    Mat_VarFree(v);
    Mat_Close(m);
    return x;
}

typedef struct rec {
    const char *file;
    int id;
    double fs;
    int want;      /* expected fault kind; -1 healthy; -2: no confident race/element fault */
    double f_meas; /* README's measured fault line, Hz (0: none) */
} rec;

/* Analyse channel chan of record r, or its quarter q (0..3; -1: the whole record). */
static void run_record(const rec *r, const char *chan, int q)
{
    char path[1200], var[64], what[160];
    size_t n = 0, nr = 0;
    snprintf(path, sizeof path, "%s/%s", datadir, r->file);
    snprintf(var, sizeof var, "X%03d_%s_time", r->id, chan);
    double *x = read_var(path, var, &n);
    snprintf(var, sizeof var, "X%03dRPM", r->id);
    double *rpm = read_var(path, var, &nr);
    char tag[32];
    if (q >= 0) {
        snprintf(tag, sizeof tag, "%s quarter %d", chan, q + 1);
        chan = tag;
    }
    snprintf(what, sizeof what, "CWRU %d %s read", r->id, chan);
    if (!CHECK_TRUE(what, x != NULL && rpm != NULL && nr == 1, path)) {
        free(x);
        free(rpm);
        return;
    }
    double fr = rpm[0] / 60.0;
    spall_freqs f = {fr, 0.0, 0.39828 * fr, 3.5848 * fr, 5.4152 * fr, 2.3567 * fr, 4.7135 * fr};
    spall_analysis *a = NULL;
    snprintf(what, sizeof what, "CWRU %d %s: analysis runs", r->id, chan);
    size_t off = 0, len = n;
    if (q >= 0) {
        len = n / 4;
        off = (size_t)q * len;
    }
    CHECK_INT(what, SPALL_OK, spall_analysis_run(x + off, len, r->fs, &f, NULL, &a));
    if (a) {
        printf("CWRU %d %s (%.0f rpm, fs %.0f): high-pass %.0f Hz, band %.0f-%.0f Hz (level %.2f, "
               "K %.2f), verdict \"%s\"%s\n",
               r->id, chan, rpm[0], r->fs, a->highpass, a->band_lo, a->band_hi, a->band_level,
               a->band_kurtosis, a->diag.verdict, a->diag.confident ? " (confident)" : "");
        printf("  evidence: %s\n", a->diag.evidence);
        for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
            const spall_hypothesis *h = &a->diag.hyp[a->diag.rank[k]];
            printf("  %-16s %-4s %7.2f Hz: passed %d score %6.1f harmonics %d sidebands %d; f1 "
                   "%.2f Hz "
                   "amp %.3g SNR %.1f dB (thr %.1f)\n",
                   h->name, h->key, h->f_kin, h->passed, h->score, h->harmonics_found,
                   h->sidebands_found, h->harm[0].f, h->harm[0].amp, h->harm[0].snr_db,
                   h->harm[0].thr_db);
        }
        if (r->want >= 0) {
            snprintf(what, sizeof what, "CWRU %d %s: verdict is %s", r->id, chan,
                     spall_fault_name((spall_fault_kind)r->want));
            CHECK_INT(what, r->want, a->diag.fault);
            snprintf(what, sizeof what, "CWRU %d %s: its line ranked first", r->id, chan);
            CHECK_INT(what, r->want, a->diag.rank[0]);
            snprintf(what, sizeof what, "CWRU %d %s: line at the README's measured frequency (Hz)",
                     r->id, chan);
            /* 0.3 %: about 1 bin of the whole record; 0.6 % for a quarter (4x coarser bins) */
            CHECK_CLOSE(what, r->f_meas, a->diag.hyp[r->want].harm[0].f, q >= 0 ? 0.006 : 0.003);
        } else if (r->want == -1) {
            snprintf(what, sizeof what, "CWRU %d %s: no fault detected", r->id, chan);
            CHECK_INT(what, -1, a->diag.fault);
        } else {
            /* a ball fault: a rolling-element verdict is right; any other class must not be
             * confident (Smith & Randall 2015 grade record 118 not diagnosable) */
            int ok = a->diag.fault == -1 || a->diag.fault == SPALL_FAULT_ELEMENT || !a->diag.confident;
            snprintf(what, sizeof what, "CWRU %d %s: no confident wrong class", r->id, chan);
            CHECK_TRUE(what, ok, a->diag.evidence);
        }
        if (r->want >= 0 && q < 0 && strcmp(chan, "DE") == 0) {
            snprintf(what, sizeof what, "CWRU %d DE: the verdict is confident (clear in >= 2 methods)", r->id);
            CHECK_INT(what, 1, a->diag.confident);
        }
        spall_analysis_free(a);
    }
    free(x);
    free(rpm);
}

int main(void)
{
    const char *sh = getenv("SPALL_SHARED_DIR");
    snprintf(datadir, sizeof datadir, "%s/data/cwru", sh ? sh : SPALL_SOURCE_DIR "/../shared");
    char probe[1200];
    snprintf(probe, sizeof probe, "%s/CWRU_130_OR007at6_0HP.mat", datadir);
    FILE *fp = fopen(probe, "rb");
    if (!fp) {
        CHECK_SKIP("CWRU diagnosis", "data absent (no shared/data/cwru: set SPALL_SHARED_DIR)");
        return check_summary();
    }
    fclose(fp);
    const rec recs[4] = {
        {"CWRU_130_OR007at6_0HP.mat", 130, 12000.0, SPALL_FAULT_OUTER, 107.6},
        {"CWRU_105_IR007_0HP.mat", 105, 12000.0, SPALL_FAULT_INNER, 161.7},
        {"CWRU_97_normal_0HP.mat", 97, 48000.0, -1, 0.0},
        {"CWRU_118_B007_0HP.mat", 118, 12000.0, -2, 0.0},
    };
    for (int i = 0; i < 4; i++) {
        run_record(&recs[i], "DE", -1);
        run_record(&recs[i], "FE", -1);
        if (recs[i].id != 97) run_record(&recs[i], "BA", -1);
        /* four disjoint quarters of the drive-end record (2.5 s at 12 kHz, 1.3 s at 48 kHz):
         * independent stretches of data, none used to choose a threshold */
        for (int q = 0; q < 4; q++)
            run_record(&recs[i], "DE", q);
    }
    return check_summary();
}
