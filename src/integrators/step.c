/* spall: one step of any registered stepper (the "step" and "control" layers), and the
 * dense-output query.
 *
 * Shared by every stepper:
 *  - the step never goes past t_stop, nor past the next time-scheduled discontinuity
 *    (adaptive steppers always, fixed-step ones with opts.stop_at_discontinuities). A step
 *    that lands on a discontinuity evaluates its stages at the left limit (the last
 *    double before the edge) and, after landing, the cached derivative is dropped (FSAL
 *    too) and re-evaluated at the right limit (the first double after the edge);
 *  - the three-way rhs status: > 0 retries a smaller step (adaptive: h/4; fixed: h/2,
 *    then a catch-up step restores the grid), < 0 is SPALL_ERHS naming the time;
 *  - every accepted state is checked for NaN/Inf and against sys->bound (SPALL_EDIVERGE
 *    naming the time and the state); a failed step leaves t and y unchanged;
 *  - adaptive steppers: the error norm and the PI step-size controller of Hairer's
 *    DOPRI5 code (Hairer, Norsett & Wanner I, section II.4, eq. 4.11, and IV.2 for the PI
 *    form with beta = 0.04; Gustafsson 1991), the initial step of HNW I section II.4
 *    ("starting step size", Gladwell, Shampine & Brankin 1987). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "integrators/controller_impl.h"
#include "integrators/integrator_impl.h"

#define FIXED_MAX_HALVINGS 30

static double atol_i(const spall_integrator *w, size_t i)
{
    return w->opts.atol_vec ? w->opts.atol_vec[i] : w->opts.atol;
}

/* RMS norm of v scaled by atol + rtol max(|ya|, |yb|) (HNW I, eq. II.4.11), squared: the
 * mean square (the controller's q, controller_impl.h). */
SPALL_ALWAYS_INLINE double wms_n(const spall_integrator *w, const double *v, const double *ya,
                                 const double *yb, const size_t n)
{
    double acc = 0.0;
    for (size_t i = 0; i < n; i++) {
        const double r = spall_ctl_scaled(v[i], ya[i], yb[i], atol_i(w, i), w->opts.rtol);
        acc += r * r;
    }
    return acc / (double)n;
}

/* the RMS norm itself (the initial step's estimates) */
static double wnorm_n(const spall_integrator *w, const double *v, const double *ya,
                      const double *yb, const size_t n)
{
    return sqrt(wms_n(w, v, ya, yb, n));
}

static double wnorm(const spall_integrator *w, const double *v, const double *ya, const double *yb)
{
    return wnorm_n(w, v, ya, yb, w->n);
}

static const char *state_name(const spall_ode *sys, size_t i, char *buf, size_t len)
{
    if (sys->names && sys->names[i]) return sys->names[i];
    snprintf(buf, len, "y[%zu]", i);
    return buf;
}

/* The state as text for divergence messages: "x = 1.2e-05, y = 3e-06, ..." (the first 8
 * components, then "..."). */
static const char *state_text(const spall_ode *sys, const double *y, size_t n, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n && i < 8 && used + 1 < len; i++) {
        char nb[32];
        int w = snprintf(buf + used, len - used, "%s%s = %.6g", i ? ", " : "", state_name(sys, i, nb, sizeof nb), y[i]);
        if (w < 0) break;
        used += (size_t)w;
    }
    if (n > 8 && used + 6 < len) snprintf(buf + used, len - used, ", ...");
    return buf;
}

/* Starting step (HNW I, II.4): h0 = 0.01 |y|/|f|, one explicit Euler probe for the second
 * derivative, h1 = (0.01 / max(|f|, |f'|))^(1/p), h = min(100 h0, h1). */
static spall_status initial_step(spall_integrator *w, const spall_ode *sys, double t,
                                 const double *y, double span, double hmax, double *h_out)
{
    const size_t n = w->n;
    double d0 = wnorm(w, y, y, y), d1 = wnorm(w, w->k[0], y, y);
    double h0 = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * d0 / d1;
    h0 = fmin(fmin(h0, hmax), span);
    for (size_t i = 0; i < n; i++) w->yarg[i] = y[i] + h0 * w->k[0][i];
    double tp = t + h0;
    int rc = spall_erk_eval(w, sys, tp, w->yarg, w->kend);
    if (rc < 0)
        return SPALL_ERROR(SPALL_ERHS, "right-hand side returned %d (fatal) at t = %.17g s", rc, tp);
    double h;
    if (rc > 0) {
        h = 0.1 * h0;
    } else {
        for (size_t i = 0; i < n; i++) w->yerr[i] = w->kend[i] - w->k[0][i];
        double d2 = wnorm(w, w->yerr, y, y) / h0;
        double der12 = fmax(d1, d2);
        double h1 = der12 <= 1e-15 ? fmax(1e-6, h0 * 1e-3)
                                   : pow(0.01 / der12, 1.0 / (double)w->st->err_order);
        h = fmin(100.0 * h0, h1);
    }
    *h_out = fmin(h, hmax);
    return SPALL_OK;
}

/* Steps: validate; find the target (t_stop or the next discontinuity); make sure k[0] =
 * f(t, y) (evaluated just after an edge when the last step landed on one); attempt,
 * control and retry; evaluate the end derivative (non-FSAL); check; commit. */
SPALL_ALWAYS_INLINE spall_status step_body(spall_integrator *w, const spall_ode *sys, double *t,
                                           double *y, double t_stop, const size_t n)
{
    if (!w || !sys || !t || !y) return SPALL_ERROR(SPALL_EINVAL, "integrator step: NULL argument");
    if (!sys->rhs) return SPALL_ERROR(SPALL_EINVAL, "ODE system has no right-hand side (rhs is NULL)");
    if (sys->n != w->n)
        return SPALL_ERROR(SPALL_EINVAL, "ODE system size %zu differs from the workspace size %zu",
                           sys->n, w->n);
    const double t0 = *t;
    if (!isfinite(t0) || !isfinite(t_stop))
        return SPALL_ERROR(SPALL_EINVAL, "integrator step: t = %g, t_stop = %g: must be finite", t0, t_stop);
    if (t_stop < t0)
        return SPALL_ERROR(SPALL_EINVAL, "integrator step: t_stop = %.17g is before t = %.17g (forward only)",
                           t_stop, t0);
    if (t_stop == t0) return SPALL_OK;

    const spall_stepper *st = w->st;
    const int adaptive = st->type.adaptive;

    /* the target: t_stop or the next discontinuity, whichever comes first */
    double t_target = t_stop;
    int target_is_disc = 0;
    if (sys->next_discontinuity && (adaptive || w->opts.stop_at_discontinuities)) {
        double td = sys->next_discontinuity(t0, sys->ctx);
        /* an edge within a few ulps of t is the one just landed on (rounding in ctx) */
        for (int g = 0; g < 8 && td <= t0 + 4.0 * DBL_EPSILON * fabs(t0); g++)
            td = sys->next_discontinuity(fmax(td, t0) + 4.0 * DBL_EPSILON * fabs(t0), sys->ctx);
        if (!(td > t0))
            return SPALL_ERROR(SPALL_EINVAL,
                               "next_discontinuity(t = %.17g) returned %.17g: must be > t (or +INFINITY)",
                               t0, td);
        if (td <= t_stop) {
            t_target = td;
            target_is_disc = 1;
        }
    }

    /* the derivative at the start point */
    if (w->f_valid && (t0 != w->t_cur || memcmp(y, w->ycur, n * sizeof *y) != 0)) w->f_valid = 0;
    if (!w->f_valid) {
        double tk = (w->after_edge && t0 == w->t_cur) ? nextafter(t0, INFINITY) : t0;
        int rc = spall_erk_eval(w, sys, tk, y, w->k[0]);
        if (rc != 0)
            return SPALL_ERROR(SPALL_ERHS, "right-hand side returned %d at the start point t = %.17g s%s", rc,
                               tk, rc > 0 ? " (a smaller step cannot help there)" : " (fatal)");
        memcpy(w->ycur, y, n * sizeof *y);
        w->t_cur = t0;
        w->f_valid = 1;
    }

    const double hmax = w->opts.h_max > 0.0 ? w->opts.h_max : INFINITY;
    const double fixed_intended = w->fixed_pending > 0.0 ? w->fixed_pending : w->opts.h;
    double h;
    if (adaptive) {
        h = w->h_next;
        if (!(h > 0.0)) {
            spall_status s = initial_step(w, sys, t0, y, t_target - t0, hmax, &h);
            if (s != SPALL_OK) return s;
            if (w->opts.h_min > 0.0 && h < w->opts.h_min) h = fmin(w->opts.h_min, hmax); /* a guess */
        }
        h = fmin(h, hmax);
    } else {
        h = fixed_intended;
    }
    /* a predicted loss of smoothness inside the step: end the step on it */
    int target_is_kink = 0, kink_kind = 0;
    if (adaptive && sys->next_kink && !w->kink_off) {
        const double reach = fmin(1.01 * h, t_target - t0);
        const double tk = sys->next_kink(t0, y, w->k[0], reach, &kink_kind, sys->ctx);
        if (tk > t0 && tk < t_target) {
            t_target = tk;
            target_is_disc = 0;
            target_is_kink = 1;
        }
    }
    const double hmin = spall_ctl_hmin(w->opts.h_min, t0);
    const double expo1 = 1.0 / (double)(st->err_order > 0 ? st->err_order : 1) - 0.75 * st->pi_beta;

    int halvings = 0;
    double lerr_last = SPALL_CTL_LOG_FACOLD_MIN; /* ln err of the accepted attempt (adaptive) */
    for (;;) {
        const double span = t_target - t0;
        int landing = 0;
        double h_unshortened = h;
        if (adaptive ? (t0 + 1.01 * h >= t_target) : (h >= span - 1e-3 * h)) {
            h = span;
            landing = 1;
        }
        /* stages are clamped to the left limit of a discontinuity or t_stop; a kink is no
         * discontinuity, and the end derivative is kept (FSAL) */
        const double t_clamp = landing && !target_is_kink ? nextafter(t_target, -INFINITY) : INFINITY;
        double t_fail = t0;
        int rc = spall_erk_attempt(w, sys, t0, y, h, t_clamp, &t_fail);
        double err = 0.0, hnew = h;
        int accept = 1;
        if (rc == 0) {
            for (size_t i = 0; i < n; i++)
                if (!isfinite(w->ynew[i])) {
                    char nb[32], sb[512];
                    return SPALL_ERROR(SPALL_EDIVERGE,
                                       "diverged at t = %.12g s: state %s is %s (last good state at t = %.12g s: %s)",
                                       landing ? t_target : t0 + h, state_name(sys, i, nb, sizeof nb),
                                       isnan(w->ynew[i]) ? "NaN" : "infinite", t0, state_text(sys, y, n, sb, sizeof sb));
                }
            if (adaptive) {
                /* the mean square q = err^2 decides; h_new = h times the controller's
                 * factor (controller_impl.h) */
                const double q = wms_n(w, w->yerr, y, w->ynew, n);
                if (q <= 1.0) {
                    hnew = h * spall_ctl_grow(q, expo1, st->pi_beta, w->log_facold, w->last_rejected,
                                              &lerr_last);
                } else {
                    accept = 0;
                    err = sqrt(q);
                    hnew = h * spall_ctl_shrink(q, expo1);
                }
            }
            if (accept && !st->tab->fsal) {
                t_fail = landing ? t_clamp : t0 + h;
                rc = spall_erk_eval(w, sys, t_fail, w->ynew, w->kend);
            }
        }
        if (rc < 0)
            return SPALL_ERROR(SPALL_ERHS,
                               "right-hand side returned %d (fatal) at t = %.17g s; state left at t = %.17g s",
                               rc, t_fail, t0);
        if (rc > 0) {
            accept = 0;
            hnew = adaptive ? 0.25 * h : 0.5 * h;
            if (!adaptive && ++halvings > FIXED_MAX_HALVINGS)
                return SPALL_ERROR(SPALL_ESTEP,
                                   "right-hand side asked for a smaller step %d times at t = %.17g s (h = %g s)",
                                   FIXED_MAX_HALVINGS, t0, h);
        }
        if (!accept) {
            w->c.rejected++;
            w->last_rejected = 1;
            h = hnew;
            if (adaptive && h < hmin)
                return SPALL_ERROR(SPALL_ESTEP,
                                   "step size %g s fell below h_min = %g s at t = %.17g s (error norm %g); "
                                   "the problem may be stiff or discontinuous without its events declared",
                                   h, hmin, t0, err);
            continue;
        }
        /* an accepted step of the controller's choice below h_min: the controller is
         * held there (by stability, not accuracy) and would crawl; a landing step may be
         * as short as its target is near */
        if (adaptive && !landing && h < hmin)
            return SPALL_ERROR(SPALL_ESTEP,
                               "step size %g s is below h_min = %g s at t = %.17g s (accepted): the problem "
                               "is too stiff for an explicit integrator at this tolerance",
                               h, hmin, t0);

        /* physical bounds */
        if (sys->bound) {
            for (size_t i = 0; i < n; i++)
                if (fabs(w->ynew[i]) > sys->bound[i]) {
                    char nb[32], sb[512];
                    return SPALL_ERROR(SPALL_EDIVERGE,
                                       "diverged at t = %.12g s: state %s = %.6g exceeds its bound %.6g "
                                       "(last good state at t = %.12g s: %s)",
                                       landing ? t_target : t0 + h, state_name(sys, i, nb, sizeof nb),
                                       w->ynew[i], sys->bound[i], t0, state_text(sys, y, n, sb, sizeof sb));
                }
        }

        /* commit */
        double *fend = st->tab->fsal ? w->k[st->tab->s - 1] : w->kend;
        if (st->dense_prepare == spall_erk_hermite_prepare)
            spall_erk_hermite_prepare_n(w, y, w->ynew, fend, h, n);
        else
            st->dense_prepare(w, y, w->ynew, fend, h);
        double *tmp = w->k[0];
        w->k[0] = fend;
        if (st->tab->fsal)
            w->k[st->tab->s - 1] = tmp;
        else
            w->kend = tmp;
        const double t_new = landing ? t_target : t0 + h;
        w->t_prev = t0;
        w->h_last = t_new - t0;
        memcpy(y, w->ynew, n * sizeof *y);
        memcpy(w->ycur, w->ynew, n * sizeof *y);
        *t = t_new;
        w->t_cur = t_new;
        w->have_step = 1;
        w->c.steps++;
        if (adaptive) {
            w->log_facold = spall_ctl_log_facold(lerr_last);
            w->last_rejected = 0;
            w->h_next = hnew;
        } else {
            /* the rest of a step cut short (by rhs > 0, or by landing on an edge or on
             * t_stop) is taken next, so the steps stay on the grid t0 + k h */
            double rest = fixed_intended - h;
            w->fixed_pending = rest > 1e-3 * w->opts.h ? rest : 0.0; /* as the landing snap */
        }
        if (adaptive)
            spall_kink_memory(w->kink_mem_off, &w->kink_pending, w->kink_h, landing && target_is_kink, kink_kind,
                              &w->h_next);
        if (landing && target_is_kink) w->c.kinks++;
        if (landing && target_is_disc) {
            w->f_valid = 0;
            w->after_edge = 1;
            w->landed_disc = 1;
            w->c.discontinuities++;
            if (adaptive) w->h_next = fmin(fmax(hnew, h_unshortened), hmax);
        } else {
            w->f_valid = 1;
            w->after_edge = 0;
            w->landed_disc = 0;
        }
        return SPALL_OK;
    }
}

/* The body above, specialised for 4-state systems (the 2-DOF rotor): the same code with
 * n a constant, so its loops unroll and memcpy/memcmp inline. */
spall_status spall_integrator_step(spall_integrator *w, const spall_ode *sys, double *t, double *y,
                                   double t_stop)
{
    if (w && w->n == 4) return step_body(w, sys, t, y, t_stop, 4);
    return step_body(w, sys, t, y, t_stop, w ? w->n : 0);
}

spall_status spall_integrator_dense(const spall_integrator *w, double t_query, double *y_out)
{
    if (!w || !y_out) return SPALL_ERROR(SPALL_EINVAL, "dense output: NULL argument");
    if (!w->have_step) return SPALL_ERROR(SPALL_EINVAL, "dense output: no step has been taken yet");
    const double a = w->t_prev, b = w->t_prev + w->h_last;
    /* the ends of a step are known to rounding of t, and a fixed step that lands on a
     * target snaps onto it within 1e-3 h (spall_integrator_step), so a grid time computed
     * outside (k * h) may lie that far outside the step: accept it (theta is clamped) */
    const double slack = fmax(8.0 * DBL_EPSILON * fmax(fabs(a), fabs(b)), 1e-3 * w->h_last);
    if (!(t_query >= a - slack && t_query <= b + slack))
        return SPALL_ERROR(SPALL_ERANGE, "dense output at t = %.17g s: must be within the last step [%.17g, %.17g] s",
                           t_query, a, b);
    double theta = w->h_last > 0.0 ? (t_query - a) / w->h_last : 1.0;
    theta = fmin(1.0, fmax(0.0, theta));
    w->st->dense_eval(w, theta, y_out);
    return SPALL_OK;
}
