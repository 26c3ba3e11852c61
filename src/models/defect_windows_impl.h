/* spall internal: defect windows shared by the models (rotor2dof, housing).
 *
 * A localized defect on the outer race, the inner race or one rolling element occupies a
 * window of relative angle |a| <= half around its centre (half = W / (2 R): arc length W
 * on the race surface of radius R). Element j (0-based) is inside the window of a race
 * defect k when the wrapped relative angle
 *     a_jk = phase0 + 2 pi j / Z + eps_j + rate_k tau - centre_k
 * lies within +-half_k (derived here: a wrapped signed difference, never the printed
 * zeta^1 <= phi <= zeta^2 inequality). rate_k = w_c - w_o (outer) or w_c - w_i (inner);
 * element defects use the spin phase centre_k + w_b tau, facing the outer race at 0 and
 * the inner race at pi. tau is the kinematic time: the model's time t at constant speed,
 * or the integral of the speed ratio when the speed fluctuates (housing). eps_j is an
 * optional per-element phase offset (random slip), constant between discontinuities.
 *
 * The in/out decision of each element is taken once per edge-free interval, at its
 * midpoint, for every stage of a step (so a stage one ulp before an edge is never put on
 * the far side of it by rounding of the angle); the position inside the window (for the
 * finite-size drop) is taken at the stage's own time. */
#ifndef SPALL_DEFECT_WINDOWS_IMPL_H
#define SPALL_DEFECT_WINDOWS_IMPL_H

#include <math.h>
#include <stddef.h>

#include "spall/rotor2dof.h"

#define SPALL_DWIN_MAX SPALL_ROTOR2DOF_MAX_DEFECTS

typedef struct spall_dwin {
    const spall_rotor2dof_defect *def; /* borrowed: the model's defect list            */
    size_t n;                          /* number of defects                            */
    int z;                             /* number of elements                           */
    double phase0;                     /* azimuth of element 1 at tau = 0, rad         */
    double omega_b;                    /* element spin relative to the cage, rad/s     */
    double step;                       /* 2 pi / Z                                     */
    double half[SPALL_DWIN_MAX];       /* half-angle of each window, rad               */
    double rrace[SPALL_DWIN_MAX];      /* radius on which the window is measured, m    */
    double rate[SPALL_DWIN_MAX];       /* d(relative angle)/d tau, rad/s               */
    double win_lo, win_hi;             /* last edge-free interval, model time, s       */
    int win_valid;
} spall_dwin;

/* Validate the defects and precompute windows and rates. `who` names the model in
 * messages. Errors: element index out of range, a window wider than half the race. */
spall_status spall_dwin_init(spall_dwin *w, const char *who, int z,
                             const spall_rotor2dof_defect *def, size_t n, double d, double r_inner,
                             double r_outer, double omega_i, double omega_o, double omega_c,
                             double omega_b, double phase0);


/* a - 2 pi n with n the nearest integer to a / 2 pi, then one correction each way:
 * [-pi, pi] up to rounding of a itself (an integer conversion instead of fmod, which
 * costs a libm call per evaluation; |a| beyond 1e15 rad keeps fmod). */
static inline double spall_wrap_pi(double a)
{
    const double x = a * (1.0 / (2.0 * M_PI));
    if (fabs(x) < 1e15)
        a -= 2.0 * M_PI * (double)(long long)(x >= 0.0 ? x + 0.5 : x - 0.5);
    else
        a = fmod(a, 2.0 * M_PI);
    if (a > M_PI) a -= 2.0 * M_PI;
    if (a < -M_PI) a += 2.0 * M_PI;
    return a;
}

/* Angle of element 1 relative to defect k at kinematic time tau:
 *   outer:   phi_0 + (w_c - w_o) tau - c_k
 *   inner:   phi_0 + (w_c - w_i) tau - c_k
 *   element: spin phase c_k + w_b tau (defect facing the outer race at 0, the inner at pi) */
static inline double spall_dwin_rel_angle0(const spall_dwin *w, size_t k, double tau)
{
    const spall_rotor2dof_defect *d = &w->def[k];
    if (d->race == SPALL_SIDE_ELEMENT) return d->centre + w->omega_b * tau;
    return w->phase0 + w->rate[k] * tau - d->centre;
}

/* The time at which stages at model time t take their in/out decision: the midpoint of
 * the last edge-free interval when t lies in it, else t. */
static inline double spall_dwin_decision_time(const spall_dwin *w, double t)
{
    if (w->win_valid && t >= w->win_lo && t <= w->win_hi && isfinite(w->win_hi))
        return 0.5 * (w->win_lo + w->win_hi);
    return t;
}

/* Record the edge-free interval [lo, hi] (model time) found by a next-discontinuity call. */
void spall_dwin_set_interval(spall_dwin *w, double lo, double hi);

/* Relative angles of element 1 to every defect: in1 at kinematic time tau_decide (the
 * decision), pos1 at tau (the position). Race defects are wrapped to [-pi, pi]. */
void spall_dwin_angles(const spall_dwin *w, double tau, double tau_decide, double *in1,
                       double *pos1);

/* Drop of element j (m): the sum over the defects whose window holds it. eps_j is its
 * phase offset (0 without slip). */
double spall_dwin_drop(const spall_dwin *w, int j, const double *in1, const double *pos1,
                       double eps_j);

/* First window edge strictly after kinematic time tau (INFINITY when none). eps: the
 * per-element offsets (NULL = none). */
double spall_dwin_next_edge(const spall_dwin *w, double tau, const double *eps);

struct spall_case;

/* Expand the case's [defect] sections (count, explicit/uniform/random spacing with a
 * reproducible GSL generator, profile, drop model) into defs[0..*n_defs-1] (capacity
 * SPALL_DWIN_MAX) for elements of diameter d_el on races of radii r_inner, r_outer.
 * Errors: defects that do not fit or overlap, bad geometry (spall_defect_geom_init). */
spall_status spall_dwin_case_defects(const struct spall_case *c, double d_el, double r_inner,
                                     double r_outer, spall_rotor2dof_defect *defs, size_t *n_defs);

#endif
