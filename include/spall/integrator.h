/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: ODE systems, one-step integrators chosen by name, and the driver.
 *
 * Layers (after GSL ode-initval2): a system (spall_ode: right-hand side and its
 * discontinuities) -> a stepper (one step, from a registry of const tables) -> the
 * driver spall_integrate() (integrate to t_end, stop exactly on discontinuities,
 * resample to a fixed output rate through dense output, count work, detect divergence).
 *
 * Right-hand-side contract (CVODE): return 0 = ok, > 0 = recoverable (the integrator
 * retries with a smaller step), < 0 = fatal (the run stops with SPALL_ERHS). A failed
 * step leaves t and y exactly as they were. */
#ifndef SPALL_INTEGRATOR_H
#define SPALL_INTEGRATOR_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* dy/dt = f(t, y). */
typedef int (*spall_rhs_fn)(double t, const double *y, double *dydt, void *ctx);

/* Time-scheduled discontinuities: the first time strictly greater than t at which the
 * right-hand side is discontinuous (for example a ball reaching a defect edge), or
 * +INFINITY when there is none. Must be cheap and depend only on t (and ctx). */
typedef double (*spall_next_discontinuity_fn)(double t, void *ctx);

/* State events: fills g[0..n_events-1]; a sign change of g[k] across a step marks a
 * discontinuity that the adaptive driver locates (to tolerance) and restarts at. */
typedef void (*spall_event_fn)(double t, const double *y, double *g, void *ctx);

/* Called by the driver at a located state event k (time t, state y on the new side of
 * the surface) before it restarts: the model may switch its mode in ctx (so that each
 * step sees one smooth branch of the right-hand side) or change y (an impact law).
 * Return 0 to go on, non-zero to stop the run (SPALL_EINTERRUPTED). */
typedef int (*spall_event_action_fn)(double t, double *y, size_t k, void *ctx);

/* Optional fused fixed-step kernel: classic RK4 steps of size h with the right-hand side
 * inlined (a model's hot loop; rotor2dof has one). On entry (*t, y) is the state and
 * k0 = f(*t, y); it takes plain steps t -> t + h (the same t + h rounding as the
 * stepper) while the step is not a landing step, h < (t_target - t) - 1e-3 h, and its
 * end t + h < t_before, at most max_steps of them; it stops before a step whose new
 * state would be non-finite or beyond ode.bound (the stepper then takes that step and
 * reports it). On return *t, y and k0 = f(*t, y) are the last state. Returns the number
 * of steps taken (0: none, or the model declines for its current configuration). The
 * bits must be those of the "rk4" stepper: the same operations in the same order. */
typedef long (*spall_rk4_fused_fn)(void *ctx, double *t, double *y, double *k0, double h,
                                   double t_target, double t_before, long max_steps);

/* Optional: the first time in (t, t + horizon] at which the solution is predicted to lose
 * smoothness although the right-hand side stays continuous (a Hertz contact starting or
 * ending: the force K delta^1.5 has a continuous first and an infinite second
 * derivative there), from the state y and its derivative f at t; +INFINITY when none.
 * Adaptive steppers end the step there (no derivative is dropped, unlike a
 * discontinuity), so that no step straddles the onset. *kind receives the kind of that
 * kink, 0 to SPALL_KINK_KINDS - 1 (rotor2dof: 0 a contact starts, 1 a contact ends): the
 * steppers keep one step-size memory per kind (the first step after a kink tries at
 * most the step proposed after the last kink of its kind). */
#define SPALL_KINK_KINDS 2
typedef double (*spall_next_kink_fn)(double t, const double *y, const double *f, double horizon,
                                     int *kind, void *ctx);

/* The controller state of an adaptive run, handed to a model's fused DOPRI5 kernel
 * (spall_dopri5_fused_fn) and taken back; the counters are added to by the kernel. */
typedef struct spall_adaptive_ctl {
    double h_next;         /* the next step to try, s (> 0)                   */
    double log_facold;     /* ln max(err of the last accepted step, 1e-4)     */
    int last_rejected;     /* the last attempt was rejected                    */
    double rtol, atol;     /* tolerances (atol when atol_vec is NULL)          */
    const double *atol_vec;
    double h_max;          /* INFINITY: none                                   */
    double h_min;          /* opts.h_min                                       */
    int kink_off;          /* opts.kink_landing_off: no landing on next_kink   */
    int kink_mem_off;      /* opts.kink_memory_off: no step memory of kinks    */
    int kink_pending;      /* kind of the kink the last step landed on, or -1 */
    double kink_h[SPALL_KINK_KINDS]; /* step memory per kink kind, s (0: none) */
    long steps, rejected, rhs_calls, kinks;
} spall_adaptive_ctl;

/* Optional fused DOPRI5 kernel: the steps of the "dopri5" stepper (spall_integrator_step)
 * with the right-hand side, the error norm and the PI controller inlined. On entry
 * (*t, y) is the state, k0 = f(*t, y) and ctl the controller. It takes the steps the
 * stepper would take, landing on ode.next_kink and keeping ctl's kink memory as the
 * stepper does (src/integrators/controller_impl.h), while a step would
 * not land on t_target and its end is before t_before, at most max_steps of them; it
 * stops before a step that would fail (h below h_min, a non-finite or out-of-bound
 * state) or land, which the stepper then takes. Returns the accepted steps (0: none, or
 * the model declines for its configuration). The bits must be the stepper's. */
typedef long (*spall_dopri5_fused_fn)(void *ctx, spall_adaptive_ctl *ctl, double *t, double *y,
                                      double *k0, double t_target, double t_before, long max_steps);

typedef struct spall_ode {
    size_t n;                                     /* state size                          */
    spall_rhs_fn rhs;                             /* required                            */
    spall_next_discontinuity_fn next_discontinuity; /* optional (NULL)                   */
    size_t n_events;                              /* number of event functions (0)       */
    spall_event_fn events;                        /* optional (NULL when n_events == 0)  */
    const double *bound;                          /* optional: |y[i]| > bound[i] means
                                                     divergence (a physical bound); NULL
                                                     = only NaN/Inf are checked          */
    const char *const *names;                     /* optional state names, for errors    */
    void *ctx;                                    /* passed to every callback (borrowed) */
    spall_event_action_fn on_event;               /* optional (NULL): action at an event */
    spall_next_kink_fn next_kink;                 /* optional (NULL): adaptive steppers
                                                     land on predicted contact onsets;
                                                     opts.kink_landing_off turns it off  */
    spall_dopri5_fused_fn dopri5_fused;           /* optional (NULL): used by the driver
                                                     for dopri5 runs without events or
                                                     discontinuities (opts.fused_off: off) */
    spall_rk4_fused_fn rk4_fused;                 /* optional (NULL): used by the driver
                                                     for rk4 runs that neither stop at
                                                     discontinuities nor have events;
                                                     opts.fused_off turns it off         */
} spall_ode;

/* Work counters of a run. */
typedef struct spall_counters {
    long steps;          /* accepted steps                         */
    long rejected;       /* rejected steps (error or rhs retry)    */
    long rhs_calls;      /* right-hand-side evaluations            */
    long discontinuities;/* discontinuities stepped onto exactly   */
    double wall_s;       /* wall time of spall_integrate, s        */
    long fused_steps;    /* of the accepted steps, those taken by the model's fused kernel
                            (ode.rk4_fused)                         */
    long kinks;          /* accepted steps that ended on a predicted contact onset or loss
                            (ode.next_kink)                         */
} spall_counters;

/* Options; start from spall_integrator_opts_default(). */
typedef struct spall_integrator_opts {
    double h;          /* fixed step for fixed-step methods, s; initial step for adaptive
                          ones (0 = automatic)                          default 0  */
    double rtol;       /* relative tolerance (adaptive)                 default 1e-8  */
    double atol;       /* absolute tolerance (adaptive), scalar          default 1e-12 */
    const double *atol_vec; /* per-component absolute tolerance, or NULL (borrowed) */
    double h_min;      /* smallest step allowed (adaptive), s           default 0 = auto */
    double h_max;      /* largest step allowed, s                       default 0 = none */
    long max_steps;    /* limit on accepted+rejected steps per integrate call,
                          0 = none                                      default 0  */
    int stop_at_discontinuities; /* 1: fixed-step methods also step onto discontinuity
                          times (shortened step); 0: they integrate blindly across them,
                          as the seeds do. Adaptive methods always stop.  default 0 */
    size_t max_events; /* capacity for state events (sys->n_events must not exceed it;
                          the workspace is sized at create)             default 32 */
    /* The guard of long runs (spall_integrate checks it between steps, and at least every
     * SPALL_GUARD_CHUNK steps of a model's fused kernel): */
    long step_budget;  /* limit on accepted+rejected steps over the workspace's counters
                          (since create or spall_integrator_reset_counters), all
                          integrate calls together; reached: SPALL_ESTEP.  0 = none  default 0 */
    double step_budget_rate; /* more steps allowed per second of simulated time: at time t the
                          limit is step_budget + step_budget_rate (t - t_s), t_s the start of
                          the first integrate call since the counters were reset.
                          0 = none                                      default 0 */
    double max_wall_s; /* limit on the wall time of spall_integrate over the workspace's
                          counters (counters.wall_s), s; reached: SPALL_ESTEP.
                          0 = none                                      default 0 */
    volatile int *stop_flag; /* borrowed, or NULL: once *stop_flag is non-zero (a SIGINT/
                          SIGTERM handler sets it) spall_integrate returns
                          SPALL_EINTERRUPTED, t and y at the last step taken  default NULL */
    /* Switches of the adaptive controller and of the fast path (case keys solver.kink_landing,
     * solver.kink_memory, solver.fused; recorded in summary.json and the sweep manifest): */
    int kink_landing_off; /* 1: adaptive steppers ignore ode.next_kink (no step ends on a
                          predicted contact onset); changes the steps taken   default 0 */
    int kink_memory_off; /* 1: no step-size memory per kind of kink (spall_kink_memory);
                          changes the steps taken                          default 0 */
    int fused_off;     /* 1: the generic stepper even where the model offers a fused kernel
                          (ode.rk4_fused, ode.dopri5_fused): the same bits, slower;
                          for comparisons                                 default 0 */
} spall_integrator_opts;

/* The most steps a model's fused kernel takes between two checks of the guard. */
#define SPALL_GUARD_CHUNK 4096

SPALL_API spall_integrator_opts spall_integrator_opts_default(void);

/* A stepper type: a const table, listed once in the registry. */
typedef struct spall_integrator_type {
    const char *name;   /* "rk4", "dopri5", ...        */
    const char *doc;    /* one line for --help / list  */
    int order;          /* classical order             */
    int adaptive;       /* 1 = embedded error control  */
} spall_integrator_type;

/* Number of registered integrators and the i-th one (NULL past the end). */
SPALL_API size_t spall_integrator_count(void);
SPALL_API const spall_integrator_type *spall_integrator_get(size_t i);
/* Look up by name; reports SPALL_ENOTFOUND listing the valid names. */
SPALL_API const spall_integrator_type *spall_integrator_find(const char *name);

typedef struct spall_integrator spall_integrator; /* opaque workspace */

/* Create a workspace for systems of size n. Validates the options (zero, negative,
 * non-finite or absurd steps and tolerances are SPALL_EINVAL/ERANGE errors). */
SPALL_API spall_status spall_integrator_create(const char *name, size_t n,
                                               const spall_integrator_opts *opts,
                                               spall_integrator **out);
SPALL_API void spall_integrator_free(spall_integrator *w); /* NULL is a no-op */
SPALL_API const spall_integrator_type *spall_integrator_type_of(const spall_integrator *w);

/* Forget step-size history and cached derivatives (call after changing y or t by hand). */
SPALL_API void spall_integrator_reset(spall_integrator *w);

/* One step from (*t, y) towards t_stop (never past it, nor past sys->next_discontinuity
 * for adaptive methods or with opts.stop_at_discontinuities; state events are handled
 * by spall_integrate only). On success *t and y are
 * advanced; on failure they are unchanged. The step taken is the fixed h (shortened to
 * hit t_stop) or the adaptive controller's choice. */
SPALL_API spall_status spall_integrator_step(spall_integrator *w, const spall_ode *sys, double *t,
                                             double *y, double t_stop);

/* Dense output within the last accepted step [t_prev, t]: y(t_query) into y_out. */
SPALL_API spall_status spall_integrator_dense(const spall_integrator *w, double t_query,
                                              double *y_out);

/* Counters since create (or since spall_integrator_reset_counters). */
SPALL_API spall_counters spall_integrator_counters(const spall_integrator *w);
SPALL_API void spall_integrator_reset_counters(spall_integrator *w);

/* Time of the workspace's current state: the end of the last accepted step (after a
 * failed spall_integrate, the time of the last good state left in y). */
SPALL_API double spall_integrator_time(const spall_integrator *w);

/* Sample callback of the driver: called at t0 + k*dt_out (k = 0, 1, ...) with the
 * interpolated state. Return 0 to go on, non-zero to stop (the driver then returns
 * SPALL_EINTERRUPTED). */
typedef int (*spall_sample_fn)(double t, const double *y, void *user);

/* Integrate sys from t0 (state y, updated in place) to t1. If dt_out > 0 and sample is
 * not NULL, sample is called on the uniform grid t0 + k dt_out <= t1 (dense output for
 * adaptive methods, cubic Hermite for fixed-step ones, exact when the grid hits a step).
 * Stops exactly on every discontinuity (adaptive methods; fixed-step methods when
 * opts.stop_at_discontinuities). Checks every accepted state for NaN/Inf and sys->bound;
 * divergence is SPALL_EDIVERGE with a message naming the time and the state. */
SPALL_API spall_status spall_integrate(spall_integrator *w, const spall_ode *sys, double t0,
                                       double *y, double t1, double dt_out, spall_sample_fn sample,
                                       void *user);

#ifdef __cplusplus
}
#endif

#endif
