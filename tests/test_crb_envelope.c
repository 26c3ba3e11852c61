/* The crb model's roller-defect signature in the frequency domain:
 * the sensor acceleration of a bearing with one notched roller, run through the diagnosis
 * pipeline (diagnosis.h: pre-whitening, kurtogram band, squared-envelope spectrum), must
 * be diagnosed as a rolling-element fault with the 2 x BSF line found within the
 * pipeline's tolerance of the pure-rolling value, and with the sidebands at +- FTF (the
 * cage-rate modulation of the load zone) above the local median; the healthy bearing must
 * give "no fault detected". Expected lines from the kinematics (Harris & Kotzalas 2006 ch. 8): at 2000 rpm,
 * Z = 14, D = 10 mm, d_m = 65 mm: BSF = 105.769 Hz, 2 BSF = 211.538 Hz, FTF = 14.103 Hz. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/crb.h"
#include "spall/diagnosis.h"
#include "spall/integrator.h"

#define FS 25000.0      /* sensor sample rate, Hz (chosen: > 2 x the 6 kHz resonance)   */
#define T_SKIP 0.02     /* transient, s                                                 */
#define T_REC 0.40      /* record, s: 5.6 cage periods, 2.5 Hz resolution               */

typedef struct rec {
    spall_model *m;
    int ia;
    double *out, *x;
    size_t n, cap;
} rec;

static int sample(double t, const double *y, void *u)
{
    rec *r = (rec *)u;
    if (t < T_SKIP - 0.5 / FS || r->n >= r->cap) return 0;
    r->m->type->outputs(r->m, t, y, r->out);
    r->x[r->n++] = r->out[r->ia];
    return 0;
}

/* simulate and return the sensor record ay_r (malloc'd, *n samples) */
static double *record(int defect, size_t *n, spall_freqs *f)
{
    spall_bearing b;
    memset(&b, 0, sizeof b);
    snprintf(b.name, sizeof b.name, "crb-chosen");
    b.kind = SPALL_BEARING_CYLINDRICAL_ROLLER;
    b.rows = 1;
    b.z = 14;
    b.d = 10e-3;
    b.dm = 65e-3;
    b.length = 9.6e-3;
    b.clearance = 10e-6;
    b.element = spall_material_steel();
    b.ring = b.element;
    spall_crb_params p;
    spall_crb_params_from_bearing(&b, 2000.0 * 2.0 * M_PI / 60.0, &p);
    p.fr = 1000.0;
    p.load_angle = -M_PI / 2;
    p.defect = defect;
    p.defect_width = 1e-3;
    p.defect_depth = 50e-6;
    p.defect_phase = 0.3;
    spall_model m;
    if (spall_crb_create(&p, &m)) return NULL;
    *f = m.freqs;
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    rec r = {&m, -1, calloc(m.n_outputs, sizeof(double)), NULL, 0, (size_t)(T_REC * FS)};
    r.x = calloc(r.cap, sizeof(double));
    for (size_t i = 0; i < m.n_outputs; i++)
        if (strcmp(m.outputs[i].name, "ay_r") == 0) r.ia = (int)i;
    spall_integrator_opts o = spall_integrator_opts_default();
    o.rtol = 1e-6;
    o.atol = 1e-10;
    spall_integrator *w = NULL;
    spall_status st = spall_integrator_create("dopri5", m.n_state, &o, &w);
    if (!st) st = spall_integrate(w, &m.ode, 0.0, y, T_SKIP + T_REC, 1.0 / FS, sample, &r);
    spall_integrator_free(w);
    spall_model_destroy(&m);
    free(y);
    free(r.out);
    *n = r.n;
    if (st) {
        free(r.x);
        return NULL;
    }
    return r.x;
}

static void print_line(const char *what, const spall_line *l)
{
    printf("  %-10s expected %8.3f Hz  found at %8.3f Hz  SNR %6.1f dB (threshold %5.1f)  %s\n", what,
           l->f_expected, l->f, l->snr_db, l->thr_db, l->found ? "found" : "-");
}

int main(void)
{
    size_t n = 0;
    spall_freqs f;
    double *x = record(1, &n, &f);
    CHECK_TRUE("simulated the notched roller", x != NULL, spall_last_error());
    if (!x) return check_summary();
    CHECK_INT("samples in the record", (int)(T_REC * FS), (int)n);
    CHECK_CLOSE("2 BSF of the model (Hz), closed form (d_m/D)(1 - gamma^2) f_s", 211.538461538,
                f.bsf2, 1e-9);
    spall_analysis *a = NULL;
    spall_diag_options opt;
    spall_diag_options_init(&opt);
    /* the default analysis, as `spall simulate` runs it (the kurtogram picks the band). In a
     * fixed band at the 6 kHz sensor resonance (4-9 kHz) the benchmark method's removal of
     * discrete lines takes the 2 BSF lines of this deterministic model (a roller defect
     * without random slip responds in discrete lines) and the family is reported periodic
     * there: docs/parts/crb.md. */
    CHECK_INT("analysis", 0, spall_analysis_run(x, n, FS, &f, &opt, &a));
    if (a) {
        const spall_hypothesis *h = &a->diag.hyp[SPALL_FAULT_ELEMENT];
        printf("  verdict: %s; band %.0f-%.0f Hz; element score %.1f\n  evidence: %s\n", a->diag.verdict,
               a->band_lo, a->band_hi, h->score, a->diag.evidence);
        printf("  benchmark pre-processing: %.3f of the energy periodic (shaft, cage, ball-pass), %.3f "
               "of the rest in other discrete lines\n", a->synchronous_fraction, a->discrete_fraction);
        for (int m = 0; m < SPALL_METHOD_COUNT; m++)
            if (a->method[m].ran)
                printf("  %-9s element level %d, p %.2e, depth %.3f\n", a->method[m].name,
                       (int)a->method[m].diag.hyp[SPALL_FAULT_ELEMENT].level,
                       a->method[m].diag.hyp[SPALL_FAULT_ELEMENT].p_family,
                       a->method[m].diag.hyp[SPALL_FAULT_ELEMENT].depth);
        for (int k = 0; k < h->nharm; k++) {
            char nm[32]; /* room for any int: -Wformat-truncation in the ASan build */
            snprintf(nm, sizeof nm, "%d x 2BSF", k + 1);
            print_line(nm, &h->harm[k]);
            print_line("  - FTF", &h->sb_lo[k]);
            print_line("  + FTF", &h->sb_hi[k]);
        }
        CHECK_VALUE("roller.band_lo", a->band_lo, "Hz");
        CHECK_VALUE("roller.band_hi", a->band_hi, "Hz");
        CHECK_VALUE("roller.bsf2_hz", h->harm[0].f, "Hz");
        CHECK_VALUE("roller.bsf2_db", h->harm[0].snr_db, "dB");
        CHECK_VALUE("roller.harmonics", h->harmonics_found, "");
        CHECK_VALUE("roller.sidebands", h->sidebands_found, "");
        CHECK_VALUE("roller.depth", h->depth, "");
        CHECK_INT("verdict: rolling-element fault", SPALL_FAULT_ELEMENT, a->diag.fault);
        CHECK_TRUE("2 BSF line found", h->harm[0].found, "see the lines above");
        CHECK_CLOSE("2 BSF line position (Hz) vs kinematics, within 2 % (slip)", f.bsf2, h->harm[0].f, 0.02);
        CHECK_TRUE("FTF sidebands found around the 2 BSF harmonics", h->sidebands_found >= 2,
                   "see the lines above");
    }
    spall_analysis_free(a);
    free(x);

    /* healthy bearing: no rolling-element fault */
    x = record(0, &n, &f);
    CHECK_TRUE("simulated the healthy bearing", x != NULL, spall_last_error());
    if (x) {
        CHECK_INT("analysis (healthy)", 0, spall_analysis_run(x, n, FS, &f, &opt, &a));
        if (a) {
            printf("  healthy verdict: %s\n", a->diag.evidence);
            CHECK_VALUE("healthy.bpfo_depth", a->diag.hyp[SPALL_FAULT_OUTER].depth, "");
            CHECK_INT("healthy: no fault detected (fault index -1)", -1, (int)a->diag.fault);
            CHECK_TRUE("healthy: no family clear", a->diag.fault < 0 && !a->diag.confident, a->diag.verdict);
        }
        spall_analysis_free(a);
        free(x);
    }
    return check_summary();
}
