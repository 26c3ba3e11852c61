/* spall: the driver layer, spall_integrate(): steps from t0 to t1 (each step already
 * stops on time-scheduled discontinuities), locates state events on the dense output and
 * restarts there, resamples on the uniform grid t0 + k dt_out, limits the work and times
 * the run. Layering after GSL ode-initval2 (step / control / evolve / driver). */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "integrators/integrator_impl.h"

#define SPALL_MAX_GRID_STEPS 1e12 /* chosen: more fixed steps than any run can finish */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The guard of long runs (opts.stop_flag, step_budget, max_wall_s), checked between
 * steps: a stop request is SPALL_EINTERRUPTED, a spent budget SPALL_ESTEP naming the
 * time, the last step and the counts, so that a controller that cannot meet its
 * tolerance (a stiff problem, an error estimate that does not shrink with h) ends the run
 * with a message instead of running for ever. The clock is read every 256 checks. */
static spall_status guard(spall_integrator *w, double t, double t1, double wall0, unsigned *tick)
{
    const spall_integrator_opts *o = &w->opts;
    if (o->stop_flag && *o->stop_flag)
        return SPALL_ERROR(SPALL_EINTERRUPTED, "stopped on request (SIGINT/SIGTERM) at t = %.12g s", t);
    if (o->step_budget > 0 || o->step_budget_rate > 0.0) {
        const double used = (double)(w->c.steps + w->c.rejected);
        const double budget = (double)o->step_budget + o->step_budget_rate * (t - w->t_budget0);
        if (used >= budget)
            return SPALL_ERROR(SPALL_ESTEP,
                               "step budget of %.0f steps spent at t = %.12g s, before t1 = %.12g s (%ld accepted, "
                               "%ld rejected, last step %.3g s): the step-size controller cannot meet the "
                               "tolerance here (a stiff problem, or an error estimate that does not shrink "
                               "with h)",
                               budget, t, t1, w->c.steps, w->c.rejected, w->h_last);
    }
    if (o->max_wall_s > 0.0 && ((*tick)++ & 255u) == 0) {
        const double used = w->c.wall_s + (now_s() - wall0);
        if (used > o->max_wall_s)
            return SPALL_ERROR(SPALL_ESTEP,
                               "wall-time budget of %g s spent at t = %.12g s, before t1 = %.12g s (%ld accepted "
                               "steps, %ld rejected, last step %.3g s)",
                               o->max_wall_s, t, t1, w->c.steps, w->c.rejected, w->h_last);
    }
    return SPALL_OK;
}

/* g_k(t) on the dense output of the last step. */
static double event_at(spall_integrator *w, const spall_ode *sys, size_t k, double t)
{
    spall_integrator_dense(w, t, w->yq);
    sys->events(t, w->yq, w->g_tmp, sys->ctx);
    return w->g_tmp[k];
}

static int same_side_as(double g, double ref)
{
    return (ref > 0.0 && g > 0.0) || (ref < 0.0 && g < 0.0);
}

/* Illinois (modified regula falsi; Dowell & Jarratt, BIT 11 (1971) 168-174) on g_k over
 * [a, b] with g_k(a) = ga on the old side and g_k(b) = gb on the new side (or 0).
 * Returns the end of the final bracket on the new side: within tol of the root. */
static double locate(spall_integrator *w, const spall_ode *sys, size_t k, double a, double ga,
                     double b, double gb)
{
    const double g_old = ga;
    int side = 0;
    for (int it = 0; it < 200; it++) {
        double tol = 4.0 * DBL_EPSILON * fmax(fmax(fabs(a), fabs(b)), fabs(w->h_last));
        if (b - a <= tol || gb == 0.0) break;
        double c = (gb - ga) != 0.0 ? (a * gb - b * ga) / (gb - ga) : 0.5 * (a + b);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        double gc = event_at(w, sys, k, c);
        if (same_side_as(gc, g_old)) {
            a = c;
            ga = gc;
            if (side == -1) gb *= 0.5;
            side = -1;
        } else {
            b = c;
            gb = gc;
            if (side == +1) ga *= 0.5;
            side = +1;
        }
    }
    return b;
}

/* Emit the grid samples t0 + k dt_out <= t covered by the last step (dense output, or y
 * itself at t); at the end of the run (final) also a grid point rounded just past t1. */
static spall_status emit_samples(spall_integrator *w, double t0, double dt_out, long *k_out, double t,
                                 int final, double t1, const double *y, spall_sample_fn sample, void *user)
{
    for (;;) {
        double ts = t0 + (double)*k_out * dt_out;
        int last = final && ts <= t1 + 1e-9 * dt_out;
        if (!(ts <= t || last)) break;
        const double *yo = y;
        if (ts < t) {
            spall_integrator_dense(w, ts, w->yq);
            yo = w->yq;
        }
        if (sample(ts, yo, user))
            return SPALL_ERROR(SPALL_EINTERRUPTED, "sample callback stopped the run at t = %.12g s", ts);
        (*k_out)++;
    }
    return SPALL_OK;
}

/* Account for n steps taken by a fused kernel: work, counters (4 rhs calls each), and no
 * discontinuity landed on. */
static void count_fused(spall_integrator *w, long n, long *work)
{
    *work += n;
    w->c.steps += n;
    w->c.fused_steps += n;
    w->c.rhs_calls += 4 * n;
    if (n > 0) w->landed_disc = 0;
}

/* The plain steps of a fused run (spall_rk4_fused_fn): as many as fit before the step
 * that holds the next output sample, then that step alone with its dense output (cubic
 * Hermite from y0, y1, f0, f1: the rk4 stepper's), and its samples; again, until the
 * kernel stops (a landing step, a non-finite or out-of-bound state, the work limit). The
 * stepper's bookkeeping is kept as its own steps leave it (t_prev, h_last, the derivative
 * at the end), so the next stepper step and dense queries see no difference. */
static spall_status fused_steps(spall_integrator *w, const spall_ode *sys, double *t, double *y,
                                double t0, double t1, double dt_out, long *k_out, long *work,
                                spall_sample_fn sample, void *user)
{
    const size_t n = w->n;
    const double h = w->opts.h;
    const long work0 = *work;
    for (;;) {
        long room = w->opts.max_steps > 0 ? w->opts.max_steps - *work : LONG_MAX;
        /* back to the guard after SPALL_GUARD_CHUNK steps */
        if (room > SPALL_GUARD_CHUNK - (*work - work0)) room = SPALL_GUARD_CHUNK - (*work - work0);
        if (room <= 0) break;
        double t_before = dt_out > 0.0 ? t0 + (double)*k_out * dt_out : INFINITY;
        long nf = sys->rk4_fused(sys->ctx, t, y, w->k[0], h, t1, t_before, room);
        count_fused(w, nf, work);
        if (nf > 0) w->have_step = 0; /* the dense output of these steps is not kept */
        room -= nf;
        if (dt_out <= 0.0 || room <= 0) break;
        /* the step that holds the sample, with its dense output */
        const double ta = *t;
        memcpy(w->yerr, y, n * sizeof *y);       /* y0 (yerr is free: rk4 has no estimate) */
        memcpy(w->kend, w->k[0], n * sizeof *y); /* f0 */
        long n1 = sys->rk4_fused(sys->ctx, t, y, w->k[0], h, t1, INFINITY, 1);
        if (n1 != 1) break;
        count_fused(w, 1, work);
        spall_erk_hermite_set_n(w, w->yerr, y, w->kend, w->k[0], h, n);
        w->t_prev = ta;
        w->h_last = *t - ta;
        w->have_step = 1;
        w->t_cur = *t;
        memcpy(w->ycur, y, n * sizeof *y);
        spall_status s = emit_samples(w, t0, dt_out, k_out, *t, 0, t1, y, sample, user);
        if (s != SPALL_OK) return s;
    }
    w->t_cur = *t;
    memcpy(w->ycur, y, n * sizeof *y);
    return SPALL_OK;
}

/* The plain steps of a dopri5 run through the model's fused kernel (spall_dopri5_fused_fn):
 * the controller state goes in and comes back; the steps that hold an output sample, land
 * on t1 or would fail are the stepper's. The dense output of the fused steps is not kept. */
static void dopri5_fused_steps(spall_integrator *w, const spall_ode *sys, double *t, double *y,
                               double t1, double t_before, long *work)
{
    long room = w->opts.max_steps > 0 ? w->opts.max_steps - *work : LONG_MAX;
    if (room <= 0) return;
    if (room > SPALL_GUARD_CHUNK) room = SPALL_GUARD_CHUNK; /* back to the guard */
    spall_adaptive_ctl ctl;
    memset(&ctl, 0, sizeof ctl);
    ctl.h_next = w->h_next;
    ctl.log_facold = w->log_facold;
    ctl.last_rejected = w->last_rejected;
    ctl.rtol = w->opts.rtol;
    ctl.atol = w->opts.atol;
    ctl.atol_vec = w->opts.atol_vec;
    ctl.h_max = w->opts.h_max > 0.0 ? w->opts.h_max : INFINITY;
    ctl.h_min = w->opts.h_min;
    ctl.kink_off = w->kink_off;
    ctl.kink_mem_off = w->kink_mem_off;
    ctl.kink_pending = w->kink_pending;
    memcpy(ctl.kink_h, w->kink_h, sizeof ctl.kink_h);
    long nf = sys->dopri5_fused(sys->ctx, &ctl, t, y, w->k[0], t1, t_before, room);
    w->c.steps += ctl.steps;
    w->c.rejected += ctl.rejected;
    w->c.rhs_calls += ctl.rhs_calls;
    w->c.kinks += ctl.kinks;
    w->c.fused_steps += nf;
    *work += ctl.steps + ctl.rejected;
    if (nf > 0) {
        w->h_next = ctl.h_next;
        w->log_facold = ctl.log_facold;
        w->last_rejected = ctl.last_rejected;
        w->kink_pending = ctl.kink_pending;
        memcpy(w->kink_h, ctl.kink_h, sizeof w->kink_h);
        w->have_step = 0;
        w->landed_disc = 0;
        w->after_edge = 0;
        w->f_valid = 1;
        w->t_cur = *t;
        memcpy(w->ycur, y, w->n * sizeof *y);
    }
}

/* Steps: validate; sample t0; loop { one step; events: earliest sign change of any g_k
 * in the step, located on the dense output, the state moved back there and the cached
 * derivative dropped; emit the grid samples that the step covers } ; time the run. */
spall_status spall_integrate(spall_integrator *w, const spall_ode *sys, double t0, double *y,
                             double t1, double dt_out, spall_sample_fn sample, void *user)
{
    if (!w || !sys || !y) return SPALL_ERROR(SPALL_EINVAL, "spall_integrate: NULL argument");
    if (!sys->rhs) return SPALL_ERROR(SPALL_EINVAL, "ODE system has no right-hand side (rhs is NULL)");
    if (sys->n != w->n)
        return SPALL_ERROR(SPALL_EINVAL, "ODE system size %zu differs from the workspace size %zu",
                           sys->n, w->n);
    if (sys->n_events > 0 && !sys->events)
        return SPALL_ERROR(SPALL_EINVAL, "ODE system declares %zu events but no event function",
                           sys->n_events);
    if (sys->n_events > w->opts.max_events)
        return SPALL_ERROR(SPALL_EINVAL, "ODE system has %zu events: the workspace holds opts.max_events = %zu",
                           sys->n_events, w->opts.max_events);
    if (!isfinite(t0) || !isfinite(t1) || t1 < t0)
        return SPALL_ERROR(SPALL_EINVAL, "integration interval [%g, %g] s: must be finite with t1 >= t0", t0, t1);
    if (!isfinite(dt_out) || dt_out < 0.0)
        return SPALL_ERROR(SPALL_EINVAL, "output interval dt_out = %g s: must be >= 0 (0 = no sampling)", dt_out);
    if (!w->st->type.adaptive && t1 > t0) {
        double h = w->opts.h, tmax = fmax(fabs(t0), fabs(t1));
        if ((t1 - t0) / h > SPALL_MAX_GRID_STEPS)
            return SPALL_ERROR(SPALL_ERANGE, "fixed step h = %g s over [%g, %g] s needs %g steps: at most %g",
                               h, t0, t1, (t1 - t0) / h, SPALL_MAX_GRID_STEPS);
        if (h < 64.0 * DBL_EPSILON * tmax)
            return SPALL_ERROR(SPALL_ERANGE, "fixed step h = %g s is below the time resolution at t = %g s "
                               "(must be >= %g s)", h, tmax, 64.0 * DBL_EPSILON * tmax);
    }
    if (dt_out > 0.0 && t1 > t0 && (t1 - t0) / dt_out > SPALL_MAX_GRID_STEPS)
        return SPALL_ERROR(SPALL_ERANGE, "dt_out = %g s over [%g, %g] s gives %g samples: at most %g", dt_out,
                           t0, t1, (t1 - t0) / dt_out, SPALL_MAX_GRID_STEPS);

    const double wall0 = now_s();
    if (isnan(w->t_budget0)) w->t_budget0 = t0;
    spall_status s = SPALL_OK;
    const int sampling = sample && dt_out > 0.0;
    const int do_events = sys->n_events > 0 && (w->st->type.adaptive || w->opts.stop_at_discontinuities);
    const size_t ne = sys->n_events;
    long k_out = 0, work = 0;
    unsigned tick = 0;
    double t = t0;
    /* a cached derivative is kept only for the same (t, y): the step compares y with its
     * copy, so a state changed by hand between calls is seen */
    if (t0 != w->t_cur || !w->f_valid) {
        if (t0 != w->t_cur) w->fixed_pending = 0.0; /* a new run: a new step grid */
        w->f_valid = 0;
        w->t_cur = t0;
        memcpy(w->ycur, y, w->n * sizeof *y);
    }

    if (sampling) {
        if (sample(t0, y, user)) {
            s = SPALL_ERROR(SPALL_EINTERRUPTED, "sample callback stopped the run at t = %.12g s", t0);
            goto done;
        }
        k_out = 1;
    }
    if (do_events) sys->events(t0, y, w->g_prev, sys->ctx);

    /* a model's fused RK4 kernel (spall_rk4_fused_fn) takes the plain steps: same bits */
    const int fusable = sys->rk4_fused && w->st == &spall_stepper_rk4 && !w->fused_off &&
                        !w->opts.stop_at_discontinuities && !do_events;
    const int fusable5 = sys->dopri5_fused && w->st == &spall_stepper_dopri5 && !w->fused_off &&
                         !do_events && !sys->next_discontinuity;
    while (t < t1) {
        s = guard(w, t, t1, wall0, &tick);
        if (s != SPALL_OK) goto done;
        if (fusable5 && w->f_valid && !w->after_edge && w->h_next > 0.0 && t == w->t_cur &&
            memcmp(y, w->ycur, w->n * sizeof *y) == 0) {
            dopri5_fused_steps(w, sys, &t, y, t1, sampling ? t0 + (double)k_out * dt_out : INFINITY,
                               &work);
            if (!(t < t1)) break;
        }
        if (fusable && w->f_valid && !w->after_edge && w->fixed_pending == 0.0 && t == w->t_cur &&
            memcmp(y, w->ycur, w->n * sizeof *y) == 0) {
            s = fused_steps(w, sys, &t, y, t0, t1, sampling ? dt_out : 0.0, &k_out, &work, sample, user);
            if (s != SPALL_OK) goto done;
            if (!(t < t1)) break;
        }
        if (w->opts.max_steps > 0 && work >= w->opts.max_steps) {
            s = SPALL_ERROR(SPALL_ESTEP, "max_steps = %ld steps reached at t = %.12g s before t1 = %.12g s",
                            w->opts.max_steps, t, t1);
            goto done;
        }
        long before = w->c.steps + w->c.rejected;
        s = spall_integrator_step(w, sys, &t, y, t1);
        work += w->c.steps + w->c.rejected - before;
        if (s != SPALL_OK) goto done;

        if (do_events) {
            sys->events(t, y, w->g_new, sys->ctx);
            double t_ev = INFINITY, g_ev_old = 0.0;
            size_t k_ev = 0;
            for (size_t k = 0; k < ne; k++) {
                double ga = w->g_prev[k], gb = w->g_new[k];
                if (ga == 0.0 || same_side_as(gb, ga)) continue;
                double tk = locate(w, sys, k, w->t_prev, ga, t, gb);
                if (tk < t_ev) {
                    t_ev = tk;
                    k_ev = k;
                    g_ev_old = ga;
                }
            }
            if (t_ev <= t) {
                /* restart at the event: state from the dense output, derivative dropped */
                if (t_ev < t) {
                    spall_integrator_dense(w, t_ev, y);
                    t = t_ev;
                }
                /* samples up to the event come from this step's dense output */
                if (sampling) {
                    s = emit_samples(w, t0, dt_out, &k_out, t, 0, t1, y, sample, user);
                    if (s != SPALL_OK) goto done;
                }
                if (sys->on_event && sys->on_event(t, y, k_ev, sys->ctx)) {
                    w->t_cur = t;
                    s = SPALL_ERROR(SPALL_EINTERRUPTED, "event action stopped the run at event %zu, t = %.12g s",
                                    k_ev, t);
                    goto done;
                }
                w->t_cur = t;
                memcpy(w->ycur, y, w->n * sizeof *y);
                w->f_valid = 0;
                w->after_edge = 0;
                /* fixed step: finish the cut step, back onto the grid */
                double rest = (w->t_prev + w->h_last) - t;
                w->fixed_pending = (!w->st->type.adaptive && rest > 1e-9 * w->opts.h) ? rest : 0.0;
                w->c.discontinuities++;
                sys->events(t, y, w->g_new, sys->ctx);
                /* a root hit exactly counts as crossed: the next crossing starts there */
                if (w->g_new[k_ev] == 0.0) w->g_new[k_ev] = g_ev_old > 0.0 ? -DBL_MIN : DBL_MIN;
            }
            double *tmp = w->g_prev;
            w->g_prev = w->g_new;
            w->g_new = tmp;
        }

        if (sampling) {
            s = emit_samples(w, t0, dt_out, &k_out, t, t >= t1, t1, y, sample, user);
            if (s != SPALL_OK) goto done;
        }
    }
done:
    w->c.wall_s += now_s() - wall0;
    return s;
}
