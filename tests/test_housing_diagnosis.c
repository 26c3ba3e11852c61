/* The example cases examples/housing_*.ini through the diagnosis (diagnosis.h, Randall &
 * Antoni 2011): an outer-race, an inner-race and a rolling-element defect (finite-size drop,
 * 1 % random slip, 10 dB measurement noise, anti-aliased and decimated to 25 kHz) are each
 * diagnosed as that fault with its line ranked first, and a healthy record gives no fault.
 * 6205 (CWRU geometry) at 1797 rpm under 500 N: BPFO 107.4, BPFI 162.1, 2 BSF 141.2 Hz. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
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

/* Run one example case file end to end as `spall simulate` would set it up (setup.h),
 * pass a_sensor through the case's sensor channel and diagnose; expect: spall_fault_kind
 * or -1. */
static void one(const char *file, const char *key, int expect)
{
    char path[512];
    snprintf(path, sizeof path, "%s/examples/%s", SPALL_SOURCE_DIR, file);
    spall_case *cs = calloc(1, sizeof *cs);
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    spall_sim_opts o;
    spall_status st = spall_case_parse_file(cs, path);
    if (!st) st = spall_case_validate(cs);
    if (!st) st = spall_setup_bearing(cs, &b);
    if (!st) st = spall_setup_model(cs, &b, &m);
    if (!st) st = spall_setup_sim(cs, &m, &o);
    if (st) printf("setup of %s: %s\n", file, spall_last_error());
    CHECK_INT(file, SPALL_OK, st);
    if (st) {
        free(cs);
        return;
    }
    const double fs_sim = 1.0 / o.dt_out;
    chan c = {0, (size_t)(o.t_end * fs_sim) + 2, -1, NULL};
    for (size_t i = 0; i < m.n_outputs; i++)
        if (strcmp(m.outputs[i].name, "a_sensor") == 0) c.ch = (int)i;
    c.x = malloc(c.cap * sizeof *c.x);
    spall_sim_sink s = {sample, &c, NULL};
    spall_sim_result r;
    st = spall_sim_run(&m, &o, &s, &r);
    printf("  %s: %zu samples at %.0f Hz, %ld steps\n", file, c.n, fs_sim, r.counters.steps);
    spall_sim_result_free(&r);
    CHECK_INT("simulation runs", SPALL_OK, st);
    spall_sensor_opts so;
    spall_sensor_opts_from_case(cs, &so);
    double *y = malloc(c.n * sizeof *y), fs = 0;
    size_t ny = 0;
    st = spall_sensor_apply(&so, c.x, c.n, fs_sim, y, &ny, &fs);
    CHECK_INT("sensor channel", SPALL_OK, st);
    CHECK_CLOSE("sensor sample rate from the case (Hz)", 25000.0, fs, 1e-12);
    spall_analysis *a = NULL;
    st = spall_analysis_run(y, ny, fs, &m.freqs, NULL, &a);
    CHECK_INT("diagnosis runs", SPALL_OK, st);
    if (!st) {
        char what[160];
        snprintf(what, sizeof what, "%s: verdict (%s, band %.0f-%.0f Hz)", file, a->diag.verdict,
                 a->band_lo, a->band_hi);
        CHECK_INT(what, expect, a->diag.fault);
        for (int k = 0; k < SPALL_FAULT_COUNT; k++) {
            const spall_hypothesis *h = &a->diag.hyp[a->diag.rank[k]];
            printf("  rank %d: %-16s passed %d harmonics %d sidebands %d score %.1f\n", k + 1,
                   h->name, h->passed, h->harmonics_found, h->sidebands_found, h->score);
            if (k < 2) {
                char id[64];
                snprintf(id, sizeof id, "%s.rank%d.harmonics", key, k + 1);
                CHECK_VALUE(id, h->harmonics_found, "");
                snprintf(id, sizeof id, "%s.rank%d.sidebands", key, k + 1);
                CHECK_VALUE(id, h->sidebands_found, "");
                snprintf(id, sizeof id, "%s.rank%d.score", key, k + 1);
                CHECK_VALUE(id, h->score, "");
                snprintf(id, sizeof id, "%s.rank%d.passed", key, k + 1);
                CHECK_VALUE(id, h->passed, "");
            }
        }
        if (expect >= 0) {
            snprintf(what, sizeof what, "%s: its line ranked first", file);
            CHECK_INT(what, expect, a->diag.rank[0]);
            const spall_hypothesis *h = &a->diag.hyp[expect];
            if (expect == SPALL_FAULT_INNER || expect == SPALL_FAULT_ELEMENT) {
                snprintf(what, sizeof what, "%s: sidebands found (%s)", file,
                         expect == SPALL_FAULT_INNER ? "+-f_s" : "+-FTF");
                CHECK_TRUE(what, h->sidebands_found >= 1, NULL);
            }
        }
    }
    spall_analysis_free(a);
    free(y);
    free(c.x);
    spall_model_destroy(&m);
    free(cs);
}

int main(void)
{
    one("housing_healthy.ini", "healthy", -1);
    one("housing_outer.ini", "outer", SPALL_FAULT_OUTER);
    one("housing_inner.ini", "inner", SPALL_FAULT_INNER);
    one("housing_ball.ini", "ball", SPALL_FAULT_ELEMENT);
    return check_summary();
}
