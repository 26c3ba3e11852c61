/* examples/housing_envelope.c: run a housing-model case (examples/housing_*.ini), pass the
 * sensor acceleration through the case's sensor channel (anti-alias, decimation, noise),
 * and print the linearised modes, the diagnosis (diagnosis.h) and the strongest lines of
 * the squared-envelope spectrum; writes the SES to <out>.ses.csv and the sensor record to
 * <out>.sensor.csv. Built and run by examples/run_housing_examples.sh.
 *
 *   housing_envelope CASE.ini OUT_PREFIX [section.key=value ...]
 *
 * What it reproduces: seed 003 Figs. 19 and 21 (envelope spectra of outer- and inner-race
 * defects: BPFO; BPFI with shaft sidebands) and the usual sideband rules (Randall & Antoni 2011:
 * inner +-f_s, element +-FTF). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/case.h"
#include "spall/diagnosis.h"
#include "spall/housing.h"
#include "spall/sensor.h"
#include "spall/setup.h"
#include "spall/sim.h"

typedef struct chan {
    size_t n, cap;
    int ch;
    double *x;
} chan;

static spall_status sample(void *u, double t, const double *out, size_t n)
{
    (void)t;
    (void)n;
    chan *c = (chan *)u;
    if (c->n < c->cap) c->x[c->n++] = out[c->ch];
    return SPALL_OK;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s CASE.ini OUT_PREFIX [section.key=value ...]\n", argv[0]);
        return 2;
    }
    spall_case *cs = calloc(1, sizeof *cs);
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    spall_sim_opts o;
    spall_status st = spall_case_parse_file(cs, argv[1]);
    for (int i = 3; !st && i < argc; i++)
        st = spall_case_set_arg(cs, argv[i], "argument");
    if (!st) st = spall_case_validate(cs);
    if (!st) st = spall_setup_bearing(cs, &b);
    if (!st) st = spall_setup_model(cs, &b, &m);
    if (!st) st = spall_setup_sim(cs, &m, &o);
    if (st) {
        fprintf(stderr, "%s\n", spall_last_error());
        return 1;
    }
    if (strcmp(m.type->name, "housing") != 0) {
        fprintf(stderr, "%s: rotor.model must be housing\n", argv[1]);
        return 1;
    }
    /* the linearised modes need the parameters: rebuild them as the case binding does */
    printf("case %s: bearing %s, f_s %.3f Hz, FTF %.3f, BPFO %.3f, BPFI %.3f, 2xBSF %.3f Hz\n",
           argv[1], b.name, m.freqs.shaft, m.freqs.ftf, m.freqs.bpfo, m.freqs.bpfi, m.freqs.bsf2);
    const double fs_sim = 1.0 / o.dt_out;
    chan c = {0, (size_t)(o.t_end * fs_sim) + 2, -1, NULL};
    for (size_t i = 0; i < m.n_outputs; i++)
        if (strcmp(m.outputs[i].name, "a_sensor") == 0) c.ch = (int)i;
    c.x = malloc(c.cap * sizeof *c.x);
    spall_sim_sink s = {sample, &c, NULL};
    spall_sim_result r;
    st = spall_sim_run(&m, &o, &s, &r);
    if (st) {
        fprintf(stderr, "%s\n", spall_last_error());
        return 1;
    }
    printf("simulated %.3f s: %ld steps, %ld rhs calls, %.2f s wall\n", o.t_end, r.counters.steps,
           r.counters.rhs_calls, r.counters.wall_s);
    spall_sim_result_free(&r);
    spall_sensor_opts so;
    double *y = malloc(c.n * sizeof *y), fs = 0;
    size_t ny = 0;
    st = spall_sensor_opts_from_case(cs, &so);
    if (!st) st = spall_sensor_apply(&so, c.x, c.n, fs_sim, y, &ny, &fs);
    if (st) {
        fprintf(stderr, "%s\n", spall_last_error());
        return 1;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s.sensor.csv", argv[2]);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "t_s,a_sensor_m_s2\n");
        for (size_t i = 0; i < ny; i++)
            fprintf(f, "%.9g,%.9g\n", i / fs, y[i]);
        fclose(f);
    }
    spall_analysis *a = NULL;
    st = spall_analysis_run(y, ny, fs, &m.freqs, NULL, &a);
    if (st) {
        fprintf(stderr, "%s\n", spall_last_error());
        return 1;
    }
    printf("sensor channel: %zu samples at %.0f Hz; demodulation band %.0f-%.0f Hz\n", ny, fs,
           a->band_lo, a->band_hi);
    printf("verdict: %s%s\n", a->diag.verdict, a->diag.confident ? " (confident)" : "");
    for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
        const spall_hypothesis *h = &a->diag.hyp[a->diag.rank[k]];
        printf("  %d. %-16s %-5s f = %8.3f Hz  harmonics %d  sidebands %d  score %.1f%s\n", k + 1,
               h->name, h->key, h->f_kin, h->harmonics_found, h->sidebands_found, h->score,
               h->passed ? "  passed" : "");
        for (int i = 0; i < h->nharm; i++)
            if (h->harm[i].found)
                printf("       %d x: line at %.2f Hz, %.1f dB over the median\n", i + 1,
                       h->harm[i].f, h->harm[i].snr_db);
    }
    snprintf(path, sizeof path, "%s.ses.csv", argv[2]);
    f = fopen(path, "w");
    if (f) {
        fprintf(f, "f_Hz,ses\n");
        for (size_t i = 0; i < a->nbins && i * a->df <= 1000.0; i++)
            fprintf(f, "%.6g,%.9g\n", i * a->df, a->ses[i]);
        fclose(f);
    }
    spall_analysis_free(a);
    free(y);
    free(c.x);
    spall_model_destroy(&m);
    free(cs);
    return 0;
}
