/* Helpers shared by tests/test_housing*.c: run a model into memory, find outputs. */
#ifndef SPALL_HOUSING_TEST_UTIL_H
#define SPALL_HOUSING_TEST_UTIL_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spall/housing.h"
#include "spall/sim.h"

#define RPM(x) ((x)*2.0 * M_PI / 60.0)

typedef struct rec {
    size_t n, cap, nch;
    double *t, *v; /* v[i * nch + k] */
} rec;

static spall_status rec_sample(void *u, double t, const double *out, size_t n)
{
    rec *r = (rec *)u;
    if (r->n == r->cap) return SPALL_OK;
    r->t[r->n] = t;
    memcpy(&r->v[r->n * r->nch], out, (n < r->nch ? n : r->nch) * sizeof *out);
    r->n++;
    return SPALL_OK;
}

static int out_index(const spall_model *m, const char *name)
{
    for (size_t i = 0; i < m->n_outputs; i++)
        if (strcmp(m->outputs[i].name, name) == 0) return (int)i;
    return -1;
}

/* Run m for t_end with outputs every dt into r (allocated here). */
static spall_status run(spall_model *m, double t_end, double dt, const double *y0, rec *r)
{
    r->cap = (size_t)(t_end / dt) + 2;
    r->nch = m->n_outputs;
    r->n = 0;
    r->t = malloc(r->cap * sizeof *r->t);
    r->v = malloc(r->cap * r->nch * sizeof *r->v);
    spall_sim_opts o = spall_sim_opts_default();
    o.integrator = "dopri5";
    o.t_end = t_end;
    o.dt_out = dt;
    o.iopts.rtol = 1e-9;
    o.iopts.atol = 1e-15;
    o.y0 = y0;
    spall_sim_sink s = {rec_sample, r, NULL};
    spall_sim_result res;
    spall_status st = spall_sim_run(m, &o, &s, &res);
    if (st) printf("sim failed: %s\n", spall_last_error());
    spall_sim_result_free(&res);
    return st;
}

static void rec_free(rec *r)
{
    free(r->t);
    free(r->v);
}

static void base_params(const char *bearing, double rpm, double fr, spall_bearing *b,
                        spall_housing_params *p)
{
    spall_catalogue_find(bearing, b);
    spall_housing_params_from_bearing(b, RPM(rpm), 0.0, 0.0, p);
    p->fr = fr;
}

#endif
