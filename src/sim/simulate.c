/* spall: the simulation driver (see include/spall/sim.h).
 *
 * Steps: 1. create the integrator workspace; 2. build the merged list of Poincaré
 * times (each section's multiples of its period) and integrate chunk by chunk between
 * them, so that the Poincaré states are exact; 3. in each chunk the integrator driver
 * samples the outputs on the global grid k*dt_out; samples at or after t_transient go
 * to the sink and into running statistics (Welford); 4. the final state is kept, so
 * that continuation sweeps can start the next point from it; 5. each steady-state
 * Poincaré point goes to the sink's point callback as it is taken (the CLI streams it to
 * poincare_<section>.csv) and into a bounded window of the last points_window points of
 * its section, so memory does not grow with the duration. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/sim.h"

spall_sim_opts spall_sim_opts_default(void)
{
    spall_sim_opts o;
    memset(&o, 0, sizeof o);
    o.integrator = "rk4";
    o.iopts = spall_integrator_opts_default();
    return o;
}

typedef struct run_ctx {
    spall_model *m;
    const spall_sim_opts *o;
    const spall_sim_sink *sink;
    spall_sim_result *r;
    double *out;          /* n_outputs scratch                 */
    double *wmean, *wm2;  /* Welford accumulators              */
    double last_t;        /* last emitted sample time          */
    long next_k;          /* index of the next grid sample     */
    int sampling;         /* a chunk has taken samples         */
    spall_status sink_status;
    char sink_msg[1024]; /* the sink's own message: the driver reports its stop on top */
} run_ctx;

/* Remember why a sample was refused (status and message), and stop the integration. */
static int sink_fail(run_ctx *c, spall_status st)
{
    c->sink_status = st;
    snprintf(c->sink_msg, sizeof c->sink_msg, "%s", spall_last_error());
    return 1;
}

static int on_sample(double t, const double *y, void *user)
{
    run_ctx *c = (run_ctx *)user;
    /* the grid is global: sample k sits at k*dt_out; skip repeats at chunk joints */
    double tk = c->next_k * c->o->dt_out;
    if (t < tk - 0.25 * c->o->dt_out) return 0;
    c->next_k++;
    if (t < c->o->t_transient - 1e-12 * c->o->dt_out) return 0;
    int rc = c->m->type->outputs(c->m, t, y, c->out);
    if (rc) {
        return sink_fail(c, SPALL_ERROR(SPALL_ERHS, "model outputs failed at t = %.9g s", t));
    }
    size_t n = c->m->n_outputs;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(c->out[i])) {
            return sink_fail(c, SPALL_ERROR(SPALL_EDIVERGE,
                                            "output %s is %g at t = %.9g s: the run diverged",
                                            c->m->outputs[i].name, c->out[i], t));
        }
    }
    spall_sim_result *r = c->r;
    r->n_samples++;
    double nn = (double)r->n_samples, inv_nn = 1.0 / nn;
    for (size_t i = 0; i < n; i++) {
        double v = c->out[i];
        spall_sim_stats *s = &r->stats[i];
        if (r->n_samples == 1) {
            s->min = s->max = v;
        } else {
            if (v < s->min) s->min = v;
            if (v > s->max) s->max = v;
        }
        double d = v - c->wmean[i];
        c->wmean[i] += d * inv_nn; /* Welford; one division per sample, not per output */
        c->wm2[i] += d * (v - c->wmean[i]);
    }
    if (c->sink && c->sink->sample) {
        spall_status st = c->sink->sample(c->sink->user, t, c->out, n);
        if (st) return sink_fail(c, st);
    }
    c->last_t = t;
    return 0;
}

/* Keep one Poincaré point in the bounded window of its section: a buffer that grows by
 * doubling (from 256 rows) up to `window` rows, then a ring that overwrites its oldest
 * row (row n_points_total % window). The ring is put back in time order at the end of
 * the run (window_unroll). */
static spall_status push_point(spall_sim_result *r, size_t sec, const double *y, size_t *cap,
                               size_t window)
{
    const size_t n = r->n_state;
    if (r->n_points[sec] < window) {
        if (r->n_points[sec] == cap[sec]) {
            size_t nc = cap[sec] ? 2 * cap[sec] : 256;
            if (nc > window || nc < cap[sec]) nc = window;
            double *p = realloc(r->points[sec], nc * n * sizeof *p);
            if (!p) return SPALL_ERROR(SPALL_ENOMEM, "out of memory storing Poincare points");
            r->points[sec] = p;
            cap[sec] = nc;
        }
        memcpy(r->points[sec] + r->n_points[sec] * n, y, n * sizeof *y);
        r->n_points[sec]++;
    } else {
        memcpy(r->points[sec] + (r->n_points_total[sec] % window) * n, y, n * sizeof *y);
    }
    r->n_points_total[sec]++;
    return SPALL_OK;
}

/* Reverse rows [a, b) of a row-major array of width n, in place. */
static void reverse_rows(double *p, size_t a, size_t b, size_t n)
{
    while (b > a + 1) {
        b--;
        for (size_t j = 0; j < n; j++) {
            double t = p[a * n + j];
            p[a * n + j] = p[b * n + j];
            p[b * n + j] = t;
        }
        a++;
    }
}

/* Put a full ring back in time order: its oldest row is row n_points_total % window, so
 * the rows are rotated left by that many, in place by three reversals (no allocation). */
static void window_unroll(spall_sim_result *r, size_t sec, size_t window)
{
    const size_t cnt = r->n_points[sec];
    if (r->n_points_total[sec] <= window || cnt != window) return;
    const size_t k = r->n_points_total[sec] % window;
    if (k == 0) return;
    reverse_rows(r->points[sec], 0, k, r->n_state);
    reverse_rows(r->points[sec], k, cnt, r->n_state);
    reverse_rows(r->points[sec], 0, cnt, r->n_state);
}

/* A run stopped inside a chunk by o->stop_flag (the integrator's guard): the state is
 * the last step's, at its time; the result is partial, not a failure. */
static int stopped(spall_status *st, const spall_sim_opts *o, const spall_integrator *w, double *t,
                   spall_sim_result *r)
{
    if (!(*st == SPALL_EINTERRUPTED && o->stop_flag && *o->stop_flag)) return 0;
    spall_clear_error();
    *st = SPALL_OK;
    *t = spall_integrator_time(w);
    r->partial = 1;
    return 1;
}

spall_status spall_sim_run(spall_model *m, const spall_sim_opts *o, const spall_sim_sink *sink,
                           spall_sim_result *r)
{
    spall_status st = SPALL_OK;
    memset(r, 0, sizeof *r);
    if (!m || !o || !m->type) return SPALL_ERROR(SPALL_EINVAL, "sim: NULL model or options");
    if (!(isfinite(o->t_end) && o->t_end > 0))
        return SPALL_ERROR(SPALL_ERANGE, "sim: duration %g s must be > 0", o->t_end);
    if (!(isfinite(o->dt_out) && o->dt_out > 0 && o->dt_out <= o->t_end))
        return SPALL_ERROR(SPALL_ERANGE, "sim: output interval %g s must be in (0, %g]", o->dt_out, o->t_end);
    if (!(o->t_transient >= 0 && o->t_transient < o->t_end))
        return SPALL_ERROR(SPALL_ERANGE, "sim: transient %g s must be in [0, duration %g s)",
                           o->t_transient, o->t_end);
    if (o->n_sections > SPALL_SIM_MAX_SECTIONS)
        return SPALL_ERROR(SPALL_ERANGE, "sim: %zu Poincare sections, at most %d", o->n_sections,
                           SPALL_SIM_MAX_SECTIONS);
    for (size_t k = 0; k < o->n_sections; k++)
        if (!(isfinite(o->section_period[k]) && o->section_period[k] > 0))
            return SPALL_ERROR(SPALL_ERANGE, "sim: Poincare period %g s of section '%s' must be > 0",
                               o->section_period[k], o->section_name[k]);
    size_t n = m->n_state;
    r->n_state = n;
    r->n_outputs = m->n_outputs;
    r->n_sections = o->n_sections;
    r->stats = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *r->stats);
    r->y_final = calloc(n, sizeof *r->y_final);
    double *y = calloc(n, sizeof *y);
    run_ctx c;
    memset(&c, 0, sizeof c);
    c.out = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *c.out);
    c.wmean = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *c.wmean);
    c.wm2 = calloc(m->n_outputs ? m->n_outputs : 1, sizeof *c.wm2);
    if (!r->stats || !r->y_final || !y || !c.out || !c.wmean || !c.wm2) {
        st = SPALL_ERROR(SPALL_ENOMEM, "sim: out of memory");
        goto done;
    }
    for (size_t k = 0; k < o->n_sections; k++) {
        memcpy(r->section_name[k], o->section_name[k], sizeof r->section_name[k]);
        r->section_period[k] = o->section_period[k];
    }
    if (o->y0)
        memcpy(y, o->y0, n * sizeof *y);
    else
        m->type->initial_state(m, y);

    spall_integrator *w = NULL;
    /* room for the model's state events (ballbearing: one per ball and defect) */
    spall_integrator_opts iopts = o->iopts;
    if (m->ode.n_events > iopts.max_events) iopts.max_events = m->ode.n_events;
    /* a stop request is honoured between any two steps, not only between chunks */
    if (!iopts.stop_flag) iopts.stop_flag = o->stop_flag;
    st = spall_integrator_create(o->integrator, n, &iopts, &w);
    if (st) goto done;
    c.m = m;
    c.o = o;
    c.sink = sink;
    c.r = r;
    c.last_t = -INFINITY;
    c.next_k = 0;
    size_t cap[SPALL_SIM_MAX_SECTIONS] = {0};
    const size_t window = o->points_window ? o->points_window : SPALL_SIM_POINTS_WINDOW;
    long kidx[SPALL_SIM_MAX_SECTIONS];
    for (size_t k = 0; k < o->n_sections; k++) kidx[k] = 1;
    double t = 0.0;
    /* Fixed-step runs keep their step grid k*h (the seeds' protocol): a Poincaré time that
     * is not on it is taken from the dense output of the step that contains it, instead of
     * splitting that step. Adaptive runs (and fixed-step runs that stop at discontinuities)
     * stop exactly on the Poincaré times. */
    const spall_integrator_type *itype = spall_integrator_type_of(w);
    double hgrid = (!itype->adaptive && !o->iopts.stop_at_discontinuities) ? o->iopts.h : 0.0;
    double *yp = calloc(n, sizeof *yp);
    /* Poincaré states taken early: a fixed step that holds a Poincaré time can be split by
     * the output-grid alignment below, and the step after the split no longer holds it */
    double *ypend = calloc(n * SPALL_SIM_MAX_SECTIONS, sizeof *ypend);
    int pend[SPALL_SIM_MAX_SECTIONS] = {0};
    if (!yp || !ypend) {
        free(yp);
        free(ypend);
        st = SPALL_ERROR(SPALL_ENOMEM, "sim: out of memory");
        spall_integrator_free(w);
        goto done;
    }
    /* a fixed-step run ends on its grid point nearest t_end (rounding) */
    const double t_stop = hgrid > 0 ? o->t_end - 1e-3 * hgrid : o->t_end;
    while (t < t_stop) {
        /* next chunk end: the earliest pending Poincaré time (or the grid point just after
         * it), or t_end */
        double t1 = o->t_end;
        /* section times closer than ttol count as the same instant (rounding) */
        const double ttol = hgrid > 0 ? 1e-3 * hgrid : 1e-12 * fmax(1.0, t);
        for (size_t k = 0; k < o->n_sections; k++) {
            double tp = kidx[k] * o->section_period[k];
            if (hgrid > 0) tp = ceil(tp / hgrid - 1e-9) * hgrid;
            if (tp <= t + ttol) tp = t; /* already reached: taken below without a step */
            if (tp < t1) t1 = tp;
        }
        /* a chunk starts on the global output grid so that samples stay on k*dt_out */
        double tg = ceil(t / o->dt_out - 1e-9) * o->dt_out;
        if (tg > t + 1e-6 * o->dt_out && tg < t1) {
            st = spall_integrate(w, &m->ode, t, y, tg, 0.0, NULL, NULL);
            if (stopped(&st, o, w, &t, r)) break;
            if (st) break;
            for (size_t k = 0; k < o->n_sections && hgrid > 0; k++) {
                double tp = kidx[k] * o->section_period[k];
                if (pend[k] || !(tp > t && tp < tg - ttol)) continue;
                st = spall_integrator_dense(w, tp, ypend + k * n);
                if (st) break;
                pend[k] = 1;
            }
            if (st) break;
            t = tg;
        }
        double kk = floor(t / o->dt_out + 0.5);
        int on_grid = fabs(t - kk * o->dt_out) <= 1e-6 * o->dt_out;
        /* chunks that end before the transient does take no samples (on_sample would drop
         * them all), so that the integrator's fast paths run undisturbed; the sample count
         * starts at the first chunk that reaches the kept window */
        if (on_grid && t1 < o->t_transient - 1e-12 * fmax(1.0, t1)) {
            on_grid = 0;
        } else if (on_grid && !c.sampling) {
            c.sampling = 1;
            c.next_k = (long)kk;
        }
        if (t1 > t) {
            st = spall_integrate(w, &m->ode, t, y, t1, on_grid ? o->dt_out : 0.0,
                                 on_grid ? on_sample : NULL, &c);
            if (st == SPALL_EINTERRUPTED && c.sink_status)
                st = SPALL_ERROR(c.sink_status, "%s", c.sink_msg);
            if (stopped(&st, o, w, &t, r)) break;
            if (st) break;
            t = t1;
        }
        for (size_t k = 0; k < o->n_sections; k++) {
            double tp = kidx[k] * o->section_period[k];
            double te = hgrid > 0 ? ceil(tp / hgrid - 1e-9) * hgrid : tp;
            if (fabs(te - t) > ttol) continue;
            kidx[k]++;
            const int early = pend[k];
            pend[k] = 0;
            if (tp < o->t_transient - 1e-12 * fmax(1.0, t)) continue;
            const double *pt = early ? ypend + k * n : y;
            if (!early && fabs(tp - t) > ttol) {
                st = spall_integrator_dense(w, tp, yp);
                if (st) break;
                pt = yp;
            }
            if (sink && sink->point) {
                st = sink->point(sink->user, k, tp, pt, n);
                if (st) break;
            }
            st = push_point(r, k, pt, cap, window);
            if (st) break;
        }
        if (st) break;
        if (o->progress) o->progress(t, o->t_end, o->progress_user);
        if (o->stop_flag && *o->stop_flag) {
            r->partial = 1;
            break;
        }
    }
    free(yp);
    free(ypend);
    for (size_t k = 0; k < o->n_sections; k++) window_unroll(r, k, window);
    r->counters = spall_integrator_counters(w);
    spall_integrator_free(w);
    r->t_final = t;
    memcpy(r->y_final, y, n * sizeof *y);
    for (size_t i = 0; i < m->n_outputs; i++) {
        spall_sim_stats *s = &r->stats[i];
        if (r->n_samples) {
            double var = r->n_samples > 1 ? c.wm2[i] / (double)r->n_samples : 0.0;
            s->mean = c.wmean[i];
            s->std = sqrt(var);
            s->rms = sqrt(var + s->mean * s->mean);
            s->p2p = s->max - s->min;
        }
    }
done:
    free(y);
    free(c.out);
    free(c.wmean);
    free(c.wm2);
    return st;
}

void spall_sim_result_free(spall_sim_result *r)
{
    if (!r) return;
    free(r->stats);
    free(r->y_final);
    for (size_t k = 0; k < SPALL_SIM_MAX_SECTIONS; k++) free(r->points[k]);
    memset(r, 0, sizeof *r);
}
