/* spall: the integrator registry (one list, chosen by name), option defaults and
 * validation, and the workspace life cycle. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "integrators/controller_impl.h"
#include "integrators/integrator_impl.h"

/* The one list of steppers: feeds lookup, --help and "list available". */
static const spall_stepper *const registry[] = {
    &spall_stepper_rk4,
    &spall_stepper_dopri5,
    &spall_stepper_rkf45,
};
#define N_REGISTRY (sizeof registry / sizeof registry[0])

/* Ranges used by validation (chosen: wide enough for any physical run in seconds or in
 * dimensionless time, narrow enough to catch unit mistakes and typing errors). */
#define SPALL_H_MAX_ABSURD 1e9      /* a step longer than ~30 years                   */
#define SPALL_RTOL_MIN (10.0 * DBL_EPSILON)
#define SPALL_RTOL_MAX 0.1
#define SPALL_N_MAX 100000000UL

spall_integrator_opts spall_integrator_opts_default(void)
{
    spall_integrator_opts o;
    memset(&o, 0, sizeof o);
    o.h = 0.0;
    o.rtol = 1e-8;
    o.atol = 1e-12;
    o.atol_vec = NULL;
    o.h_min = 0.0;
    o.h_max = 0.0;
    o.max_steps = 0;
    o.stop_at_discontinuities = 0;
    o.max_events = 32;
    o.step_budget = 0;
    o.step_budget_rate = 0.0;
    o.max_wall_s = 0.0;
    o.stop_flag = NULL;
    o.kink_landing_off = 0;
    o.kink_memory_off = 0;
    o.fused_off = 0;
    return o;
}

size_t spall_integrator_count(void)
{
    return N_REGISTRY;
}

const spall_integrator_type *spall_integrator_get(size_t i)
{
    return i < N_REGISTRY ? &registry[i]->type : NULL;
}

static const spall_stepper *find_stepper(const char *name)
{
    if (!name) return NULL;
    for (size_t i = 0; i < N_REGISTRY; i++)
        if (strcmp(registry[i]->type.name, name) == 0) return registry[i];
    return NULL;
}

static void list_names(char *buf, size_t len)
{
    buf[0] = '\0';
    for (size_t i = 0; i < N_REGISTRY; i++) {
        size_t used = strlen(buf);
        if (used + 1 >= len) break;
        strncat(buf, i ? ", " : "", len - used - 1);
        used = strlen(buf);
        strncat(buf, registry[i]->type.name, len - used - 1);
    }
}

const spall_integrator_type *spall_integrator_find(const char *name)
{
    const spall_stepper *st = find_stepper(name);
    if (!st) {
        char names[256];
        list_names(names, sizeof names);
        SPALL_ERROR(SPALL_ENOTFOUND, "integrator \"%s\" is unknown; available: %s",
                    name ? name : "(null)", names);
        return NULL;
    }
    return &st->type;
}

/* Range and consistency checks of the options, each with the valid range. */
static spall_status validate(const spall_stepper *st, size_t n, const spall_integrator_opts *o)
{
    if (n == 0 || n > SPALL_N_MAX)
        return SPALL_ERROR(SPALL_EINVAL, "state size n = %zu: must be in [1, %lu]", n, SPALL_N_MAX);
    if (!isfinite(o->h))
        return SPALL_ERROR(SPALL_EINVAL, "integrator %s: step h = %g s is not finite", st->type.name, o->h);
    if (!st->type.adaptive) {
        if (!(o->h > 0.0))
            return SPALL_ERROR(SPALL_EINVAL,
                               "integrator %s: fixed step h = %g s: must be > 0 (and <= %g s)",
                               st->type.name, o->h, SPALL_H_MAX_ABSURD);
    } else if (o->h < 0.0) {
        return SPALL_ERROR(SPALL_EINVAL,
                           "integrator %s: initial step h = %g s: must be >= 0 (0 = automatic)",
                           st->type.name, o->h);
    }
    if (o->h > SPALL_H_MAX_ABSURD)
        return SPALL_ERROR(SPALL_ERANGE, "integrator %s: step h = %g s is absurd: must be <= %g s",
                           st->type.name, o->h, SPALL_H_MAX_ABSURD);
    if (!isfinite(o->h_min) || o->h_min < 0.0 || o->h_min > SPALL_H_MAX_ABSURD)
        return SPALL_ERROR(SPALL_EINVAL, "h_min = %g s: must be in [0, %g] (0 = automatic)", o->h_min,
                           SPALL_H_MAX_ABSURD);
    if (!isfinite(o->h_max) || o->h_max < 0.0 || o->h_max > SPALL_H_MAX_ABSURD)
        return SPALL_ERROR(SPALL_EINVAL, "h_max = %g s: must be in [0, %g] (0 = none)", o->h_max,
                           SPALL_H_MAX_ABSURD);
    if (o->step_budget < 0)
        return SPALL_ERROR(SPALL_EINVAL, "step_budget = %ld steps: must be >= 0 (0 = none)", o->step_budget);
    if (!isfinite(o->step_budget_rate) || o->step_budget_rate < 0.0)
        return SPALL_ERROR(SPALL_EINVAL, "step_budget_rate = %g steps/s: must be finite and >= 0 (0 = none)",
                           o->step_budget_rate);
    if (!isfinite(o->max_wall_s) || o->max_wall_s < 0.0)
        return SPALL_ERROR(SPALL_EINVAL, "max_wall_s = %g s: must be finite and >= 0 (0 = none)", o->max_wall_s);
    if (o->h_max > 0.0 && o->h_min > o->h_max)
        return SPALL_ERROR(SPALL_EINVAL, "h_min = %g s exceeds h_max = %g s", o->h_min, o->h_max);
    if (st->type.adaptive && o->h > 0.0) {
        if (o->h_max > 0.0 && o->h > o->h_max)
            return SPALL_ERROR(SPALL_EINVAL, "initial step h = %g s exceeds h_max = %g s", o->h, o->h_max);
        if (o->h < o->h_min)
            return SPALL_ERROR(SPALL_EINVAL, "initial step h = %g s is below h_min = %g s", o->h, o->h_min);
    }
    if (st->type.adaptive) {
        if (!isfinite(o->rtol) || o->rtol < SPALL_RTOL_MIN || o->rtol > SPALL_RTOL_MAX)
            return SPALL_ERROR(SPALL_ERANGE, "integrator %s: rtol = %g: must be in [%g, %g]",
                               st->type.name, o->rtol, SPALL_RTOL_MIN, SPALL_RTOL_MAX);
        if (!o->atol_vec) {
            if (!isfinite(o->atol) || o->atol < 0.0 || o->atol > 1e100)
                return SPALL_ERROR(SPALL_ERANGE, "integrator %s: atol = %g: must be in [0, 1e100]",
                                   st->type.name, o->atol);
        } else {
            for (size_t i = 0; i < n; i++)
                if (!isfinite(o->atol_vec[i]) || o->atol_vec[i] < 0.0 || o->atol_vec[i] > 1e100)
                    return SPALL_ERROR(SPALL_ERANGE,
                                       "integrator %s: atol_vec[%zu] = %g: must be in [0, 1e100]",
                                       st->type.name, i, o->atol_vec[i]);
        }
    }
    if (o->max_events > 100000)
        return SPALL_ERROR(SPALL_EINVAL, "max_events = %zu: must be <= 100000", o->max_events);
    if (o->max_steps < 0)
        return SPALL_ERROR(SPALL_EINVAL, "max_steps = %ld: must be >= 0 (0 = no limit)", o->max_steps);
    if (o->stop_at_discontinuities != 0 && o->stop_at_discontinuities != 1)
        return SPALL_ERROR(SPALL_EINVAL, "stop_at_discontinuities = %d: must be 0 or 1",
                           o->stop_at_discontinuities);
    return SPALL_OK;
}

/* Steps: look the stepper up, validate the options, allocate every vector in one block
 * (stages, scratch, dense output); nothing is allocated later. */
spall_status spall_integrator_create(const char *name, size_t n, const spall_integrator_opts *opts,
                                     spall_integrator **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    const spall_stepper *st = find_stepper(name);
    if (!st) {
        spall_integrator_find(name); /* reports the error with the list of names */
        return SPALL_ENOTFOUND;
    }
    spall_integrator_opts o = opts ? *opts : spall_integrator_opts_default();
    spall_status s = validate(st, n, &o);
    if (s != SPALL_OK) return s;

    spall_integrator *w = calloc(1, sizeof *w);
    if (!w) return SPALL_ERROR(SPALL_ENOMEM, "integrator workspace");
    /* k[7] + kend + yarg, ynew, yerr, ycur, yq + dens[5] = 18 vectors */
    size_t nvec = SPALL_ERK_MAX_STAGES + 1 + 5 + SPALL_DENSE_MAX;
    w->mem = calloc(nvec * n, sizeof(double));
    if (!w->mem) {
        free(w);
        return SPALL_ERROR(SPALL_ENOMEM, "integrator vectors (%zu doubles)", nvec * n);
    }
    double *p = w->mem;
    for (int i = 0; i < SPALL_ERK_MAX_STAGES; i++, p += n) w->k[i] = p;
    w->kend = p; p += n;
    w->yarg = p; p += n;
    w->ynew = p; p += n;
    w->yerr = p; p += n;
    w->ycur = p; p += n;
    w->yq = p; p += n;
    for (int i = 0; i < SPALL_DENSE_MAX; i++, p += n) w->dens[i] = p;
    if (o.max_events > 0) {
        w->g_prev = calloc(3 * o.max_events, sizeof(double));
        if (!w->g_prev) {
            free(w->mem);
            free(w);
            return SPALL_ERROR(SPALL_ENOMEM, "event vectors (%zu events)", o.max_events);
        }
        w->g_mem = w->g_prev;
        w->g_new = w->g_prev + o.max_events;
        w->g_tmp = w->g_new + o.max_events;
    }
    w->st = st;
    w->n = n;
    w->opts = o;
    /* the switches of the options (solver.fused, solver.kink_landing, solver.kink_memory) */
    w->fused_off = o.fused_off != 0;
    w->kink_off = o.kink_landing_off != 0;
    w->kink_mem_off = o.kink_memory_off != 0;
    spall_integrator_reset(w);
    w->t_budget0 = NAN;
    *out = w;
    return SPALL_OK;
}

void spall_integrator_free(spall_integrator *w)
{
    if (!w) return;
    free(w->g_mem); /* not g_prev: the driver swaps it with g_new */
    free(w->mem);
    free(w);
}

const spall_integrator_type *spall_integrator_type_of(const spall_integrator *w)
{
    return w ? &w->st->type : NULL;
}

void spall_integrator_reset(spall_integrator *w)
{
    if (!w) return;
    w->f_valid = 0;
    w->after_edge = 0;
    w->have_step = 0;
    w->h_next = w->st->type.adaptive ? w->opts.h : 0.0;
    w->log_facold = SPALL_CTL_LOG_FACOLD_MIN; /* facold = 1e-4 (Hairer's DOPRI5) */
    w->last_rejected = 0;
    w->fixed_pending = 0.0;
    w->landed_disc = 0;
    w->kink_pending = -1;
    for (int k = 0; k < SPALL_KINK_KINDS; k++) w->kink_h[k] = 0.0;
}

spall_counters spall_integrator_counters(const spall_integrator *w)
{
    spall_counters z = {0, 0, 0, 0, 0.0, 0, 0};
    return w ? w->c : z;
}

void spall_integrator_reset_counters(spall_integrator *w)
{
    if (!w) return;
    memset(&w->c, 0, sizeof w->c);
    w->t_budget0 = NAN;
}

double spall_integrator_time(const spall_integrator *w)
{
    return w ? w->t_cur : NAN;
}
