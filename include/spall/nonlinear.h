/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: nonlinear-dynamics analysis of simulated or measured series: Poincare sections
 * (stroboscopic and plane crossing), period detection, the largest Lyapunov exponent
 * (Benettin from any spall_ode, Rosenstein from a series), the line structure of a
 * spectrum, and the motion type (period-n, quasi-periodic, chaotic, ...).
 *
 * Series layout: a multichannel series sampled uniformly at dt, starting at t0, is
 * row-major: x[i*n_ch + c] is channel c at time t0 + i dt (what the integrator driver
 * produces sample by sample). Poincare points are stored the same way, p[k*dim + j].
 * Phase trajectories and shaft-centre orbits are columns of the state: see
 * spall_series_columns(). */
#ifndef SPALL_NONLINEAR_H
#define SPALL_NONLINEAR_H

#include <stddef.h>

#include "export.h"
#include "integrator.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Copy channels cols[0..n_cols-1] of a row-major series into out (row-major, n x n_cols):
 * a phase trajectory (x, x') or a shaft-centre orbit (x, y). */
SPALL_API spall_status spall_series_columns(const double *x, size_t n, size_t n_ch, const size_t *cols,
                                            size_t n_cols, double *out);

/* Value of every channel at time t by 4-point Lagrange (cubic) interpolation of the
 * series (linear within the first/last interval); out has n_ch values. */
SPALL_API spall_status spall_series_interp(const double *x, size_t n, size_t n_ch, double t0, double dt,
                                           double t, double *out);

/* Stroboscopic Poincare section: the state at t_first + k*period, k = 0, 1, ... while
 * inside the series, by cubic interpolation; at most cap points into p (n_ch each). */
SPALL_API spall_status spall_poincare_stroboscopic(const double *x, size_t n, size_t n_ch, double t0,
                                                   double dt, double t_first, double period, double *p,
                                                   size_t cap, size_t *n_out);

/* Plane-crossing section: the times where channel `channel` crosses `level` in the
 * direction dir (+1 upwards, -1 downwards, 0 both), located on the cubic interpolant
 * (bisection to 1e-12 dt), and the full state there. t_cross may be NULL. */
SPALL_API spall_status spall_poincare_crossings(const double *x, size_t n, size_t n_ch, double t0,
                                                double dt, size_t channel, double level, int dir,
                                                double *p, double *t_cross, size_t cap, size_t *n_out);

/* Smallest period n_p in [1, max_period] (in sampling periods) such that every point
 * p_k (k over the points) satisfies |p_k - p_{k+n_p}|_inf <= rtol * scale, scale =
 * max(|p|_inf, spread); needs n >= 2 n_p + 1 points. *period = 0 when none. */
SPALL_API spall_status spall_period_detect(const double *p, size_t n, size_t dim, size_t max_period,
                                           double rtol, size_t *period);

/* Options of the Benettin estimate. */
typedef struct spall_lyapunov_opts {
    const char *integrator;   /* stepper name                              default "dopri5" */
    spall_integrator_opts iopts; /* stepper options           default: defaults, rtol 1e-10 */
    double d0;                /* separation kept after each renormalisation default 1e-8 */
    double t_renorm;          /* time between renormalisations, s           default 1     */
    size_t n_renorm;          /* number of renormalisations                 default 1000  */
    double t_transient;       /* time integrated before measuring, s        default 0     */
    const double *scale;      /* per-component scale of the norm, or NULL (borrowed)      */
    double *log_growth;       /* optional output, n_renorm entries: ln(d/d0) of each
                                 renormalisation (their block means give the spread), or NULL */
} spall_lyapunov_opts;

SPALL_API spall_lyapunov_opts spall_lyapunov_opts_default(void);

/* Largest Lyapunov exponent (1/s) of sys from (t0, y0): a reference and a perturbed
 * trajectory, the separation renormalised to d0 every t_renorm (Benettin, Galgani,
 * Giorgilli & Strelcyn, Meccanica 15 (1980) 9-20). */
SPALL_API spall_status spall_lyapunov_benettin(const spall_ode *sys, double t0, const double *y0,
                                               const spall_lyapunov_opts *o, double *lambda);

/* Largest Lyapunov exponent from a series (Rosenstein, Collins & De Luca, Physica D 65
 * (1993) 117-134): delay embedding (m, tau) of the dim-component series, the nearest
 * neighbour of each point outside a Theiler window, the mean log divergence <ln d(k)>
 * for k = 0..k_hi, and its least-squares slope over [k_lo, k_hi] divided by dt.
 * curve (may be NULL) receives <ln d(k)>, k_hi + 1 values. */
SPALL_API spall_status spall_lyapunov_rosenstein(const double *x, size_t n, size_t dim, size_t m,
                                                 size_t tau, double dt, size_t theiler, size_t k_lo,
                                                 size_t k_hi, double *lambda, double *curve);

/* Fraction of the power of x (Hann window, mean removed) that lies within +-3 bins of
 * its n_lines strongest spectral peaks: near 1 for a line spectrum (periodic or
 * quasi-periodic), small for a broadband (chaotic) one. */
SPALL_API spall_status spall_spectrum_line_fraction(const double *x, size_t n, size_t n_lines,
                                                    double *fraction);

/* Closed-curve test of a 2-D Poincare set (components 0 and 1 of dim): the points sorted
 * by angle about their centroid; roughness = RMS difference of the radius between
 * neighbours / mean radius. Small (< 0.05) for points on a smooth closed curve
 * (quasi-periodic), of order 0.1-1 for a strange-attractor section. */
SPALL_API spall_status spall_poincare_closed_curve(const double *p, size_t n, size_t dim, double *roughness);

/* One-dimensionality of a 2-D Poincare set (components 0 and 1 of dim, each scaled by
 * its RMS): for every point the two nearest neighbours, and the cosine of the angle
 * between the vectors to them; *median_cos is the median over the points. Near -1 when
 * the points lie on curves (neighbours on either side along the curve: a torus section,
 * also one of k loops visited in turn), near 0 for a cloud. O(n^2); needs n >= 8
 * distinct points. */
SPALL_API spall_status spall_poincare_curve_alignment(const double *p, size_t n, size_t dim,
                                                      double *median_cos);

/* X(name, text). Codes are stored in sweep records: SPALL_MOTION_TRANSIENT keeps its code
 * 4, but spall_motion_classify labels a converging section periodic (decided by contraction). */
#define SPALL_MOTION_LIST(X)                                                                       \
    X(SPALL_MOTION_UNRESOLVED, "unresolved")                                                       \
    X(SPALL_MOTION_PERIODIC, "periodic")                                                           \
    X(SPALL_MOTION_QUASIPERIODIC, "quasi-periodic")                                                \
    X(SPALL_MOTION_CHAOTIC, "chaotic")                                                             \
    X(SPALL_MOTION_TRANSIENT, "transient")                                                         \
    X(SPALL_MOTION_TWO_FORCINGS, "two incommensurate forcings")                                    \
    X(SPALL_MOTION_RANDOM, "irregular (random forcing)")

/* The last motion code (sweep records store the codes). */
#define SPALL_MOTION_LAST SPALL_MOTION_RANDOM

typedef enum spall_motion {
#define SPALL_X_MOTION(name, text) name,
    SPALL_MOTION_LIST(SPALL_X_MOTION)
#undef SPALL_X_MOTION
} spall_motion;

/* "periodic", "chaotic", ... */
SPALL_API const char *spall_motion_str(spall_motion m);

/* Inputs of the classification besides the Poincare points. */
typedef struct spall_motion_opts {
    double period_rtol;     /* period detection tolerance                  default 1e-4  */
    size_t max_period;      /* largest period-n looked for                 default 64    */
    double sample_period;   /* Poincare sampling period, s (for lambda T)  default 1     */
    double lyapunov;        /* largest Lyapunov exponent, 1/s, from the ODE (Benettin); NAN =
                               decide on the Rosenstein estimate of the points  default NAN */
    double lyapunov_lo, lyapunov_hi; /* spread of that estimate, 1/s (e.g. over blocks of
                               renormalisations); NAN = none               default NAN   */
    double contract_tol;    /* contraction: the last quarter's period-n mismatch, relative to
                               each component's scale, is <= this      default 1e-2 (chosen) */
    double contract_ratio;  /* ... and its geometric mean is <= this times the first
                               quarter's                               default 0.8 (chosen)  */
    double chaos_threshold; /* chaotic when lambda * sample_period > this  default 0.05 (chosen) */
    double curve_threshold; /* closed curve when roughness < this          default 0.05 (chosen) */
    double align_threshold; /* points on curves when the median nearest-neighbour cosine
                               (spall_poincare_curve_alignment) < this    default -0.9 (chosen) */
    double f_forcing1, f_forcing2; /* forcing frequencies, Hz; both > 0 = two forcings
                               that are tested for commensurability        default 0, 0  */
    size_t max_ratio_q;     /* p/q with q <= this counts as commensurate  default 64    */
    int random_forcing;     /* a random forcing acts (the model's random_forcing): a section
                               that is not periodic is irregular by construction, and is
                               labelled SPALL_MOTION_RANDOM, not chaotic, quasi-periodic or
                               unresolved                               default 0     */
} spall_motion_opts;

SPALL_API spall_motion_opts spall_motion_opts_default(void);

/* What was found, and why. */
typedef struct spall_motion_info {
    spall_motion type;
    size_t period;          /* n for period-n, else 0                                   */
    double lyapunov;        /* exponent the chaos test used, 1/s (NAN when none)        */
    double lyapunov_lo, lyapunov_hi; /* its spread, 1/s (NAN when none)                  */
    double rosenstein;      /* Rosenstein on the points as a map, 1/s (NAN when it fails) */
    double rosenstein_lo, rosenstein_hi; /* over the fit windows k = 0..2, 4, 6, 8        */
    double benettin;        /* the given ODE exponent (opts.lyapunov), 1/s, or NAN       */
    double benettin_lo, benettin_hi; /* its given spread, or NAN                          */
    double mismatch_ratio;  /* contraction: last/first quarter mismatch (NAN when none)  */
    char decided_by[32];    /* the test that decided: "repetition", "contraction", "two
                               forcings", "Lyapunov (Benettin)", "Lyapunov (Rosenstein)",
                               "closed curve", "curve alignment", "none"              */
    double roughness;       /* closed-curve roughness (NAN when not computed)           */
    double alignment;       /* median nearest-neighbour cosine (NAN when not computed)  */
    char reason[200];       /* one line: the evidence                                   */
} spall_motion_info;

/* Classify the motion from n Poincare points (dim components each), the section
 * first: periodic when the points repeat with some period n (all of them, or the second
 * half) or contract toward a period-n set (the mismatch of the last quarter within
 * contract_tol and shrinking), whatever a Lyapunov estimate says; then two
 * incommensurate forcings (reported as such); chaotic only when the Lyapunov estimate
 * (Benettin when given, else Rosenstein) is above the threshold over its whole spread and
 * the section is no closed curve; quasi-periodic when lambda T <= threshold and the
 * section is a closed curve or lies on curves (a torus whose section is k loops); else
 * unresolved (also when the estimates straddle the threshold, or a positive exponent
 * meets a closed-curve section). decided_by names the deciding test. */
SPALL_API spall_status spall_motion_classify(const double *p, size_t n, size_t dim,
                                             const spall_motion_opts *o, spall_motion_info *out);

#ifdef __cplusplus
}
#endif

#endif
