/* spall: the drop of a rolling element's centre over a localized defect.
 * Sources: seed 000 eq. (15); derived here (chord, race-curvature correction,
 * [D]); finite element size after Moazen Ahmadi, Petersen & Howard 2015. */
#include <math.h>
#include <string.h>

#include "spall/defect.h"

static const char *const drop_names[] = {"seed000", "chord", "curvature", "finite-size"};

const char *spall_drop_model_name(spall_drop_model m)
{
    return (m >= 0 && (size_t)m < sizeof drop_names / sizeof drop_names[0]) ? drop_names[m] : "?";
}

spall_status spall_drop_model_parse(const char *s, spall_drop_model *out)
{
    for (size_t i = 0; i < sizeof drop_names / sizeof drop_names[0]; i++)
        if (s && strcmp(s, drop_names[i]) == 0) {
            *out = (spall_drop_model)i;
            return SPALL_OK;
        }
    return SPALL_ERROR(SPALL_ENOTFOUND,
                       "unknown drop model '%s'; valid: seed000, chord, curvature, finite-size",
                       s ? s : "(null)");
}

/* Constant drop of the window models, before the depth limit. Curvature correction
 * (derived here [D]): defect edges on the race circle of radius R at +-beta,
 * beta = L/(2R), r = D/2:
 *   outer (concave): r - sqrt(r^2 - R^2 sin^2 beta) - R (1 - cos beta)
 *   inner (convex):  r - sqrt(r^2 - R^2 sin^2 beta) + R (1 - cos beta) */
static double window_drop(spall_drop_model m, double L, double r, double R, spall_race_side side)
{
    double D = 2.0 * r;
    switch (m) {
    case SPALL_DROP_SEED000:
        return 0.5 * D * (1.0 - cos(L / D));
    case SPALL_DROP_CHORD:
        return r - sqrt(r * r - 0.25 * L * L);
    case SPALL_DROP_CURVATURE: {
        double beta = L / (2.0 * R), sb = R * sin(beta);
        double base = r - sqrt(r * r - sb * sb);
        double sag = R * (1.0 - cos(beta));
        return side == SPALL_SIDE_OUTER ? base - sag : base + sag;
    }
    case SPALL_DROP_FINITE:
        return r - sqrt(r * r - 0.25 * L * L);
    }
    return 0.0;
}

spall_status spall_defect_geom_init(spall_defect_geom *g, const spall_defect_profile *p,
                                    spall_drop_model model, double length, double depth,
                                    double element_radius, double race_radius,
                                    spall_race_side side)
{
    if (!g || !p) return SPALL_ERROR(SPALL_EINVAL, "defect geometry: NULL argument");
    if (!(isfinite(length) && length > 0.0))
        return SPALL_ERROR(SPALL_ERANGE, "defect width %g m: must be finite and > 0", length);
    if (!(depth > 0.0) || isnan(depth))
        return SPALL_ERROR(SPALL_ERANGE, "defect depth %g m: must be > 0 (inf = unlimited)", depth);
    if (!(isfinite(element_radius) && element_radius > 0.0))
        return SPALL_ERROR(SPALL_ERANGE, "element radius %g m: must be > 0", element_radius);
    if (model == SPALL_DROP_CURVATURE && !(isfinite(race_radius) && race_radius > 0.0))
        return SPALL_ERROR(SPALL_ERANGE, "race radius %g m: must be > 0", race_radius);
    if (model != SPALL_DROP_SEED000 && length >= 2.0 * element_radius)
        return SPALL_ERROR(SPALL_EGEOM,
                           "defect width %.6g mm is not smaller than the element diameter %.6g mm: "
                           "the '%s' drop model needs width < D (use drop = seed000, or a "
                           "finite depth with a wide-defect model)",
                           length * 1e3, 2e3 * element_radius, spall_drop_model_name(model));
    if (model == SPALL_DROP_SEED000 && length >= M_PI * element_radius * 2.0)
        return SPALL_ERROR(SPALL_EGEOM, "defect width %.6g mm: seed 000 eq. (15) needs W < pi D",
                           length * 1e3);
    memset(g, 0, sizeof *g);
    g->profile = p;
    g->model = model;
    g->length = length;
    g->depth = depth;
    g->radius = element_radius;
    g->race_radius = race_radius;
    g->side = side;
    g->drop_max = window_drop(model, length, element_radius, race_radius, side);
    return SPALL_OK;
}

/* Objective of the finite-size model at surface point s: height of the element surface
 * point above the local race surface, relative to the centre. */
static double support(const spall_defect_geom *g, double sc, double s)
{
    double u = s - sc, r = g->radius;
    double h = isinf(g->depth) ? (g->profile->shape(s / g->length) > 0.0 ? 2.0 * r : 0.0)
                               : g->depth * g->profile->shape(s / g->length);
    return sqrt(fmax(r * r - u * u, 0.0)) - h;
}

/* Finite-size drop: r - max over |s - sc| <= r of [sqrt(r^2 - (s - sc)^2) - h(s)].
 * Outside [0, L] the race is flat (h = 0), so the support from there is at the edges,
 * sqrt(r^2 - sc^2) and sqrt(r^2 - (L - sc)^2). Inside, the maximum is found on a
 * 256-point grid and refined by golden-section search. */
static double finite_drop(const spall_defect_geom *g, double sc)
{
    double r = g->radius, L = g->length;
    if (sc <= 0.0 || sc >= L) return 0.0;
    double best = -INFINITY;
    double e1 = sc, e2 = L - sc; /* distances to the edges */
    if (e1 < r) best = fmax(best, sqrt(r * r - e1 * e1));
    if (e2 < r) best = fmax(best, sqrt(r * r - e2 * e2));
    if (g->profile->shape == NULL) return 0.0;
    double a = fmax(0.0, sc - r), b = fmin(L, sc + r);
    double inner;
    if (isinf(g->depth)) {
        inner = -INFINITY; /* bottom unreachable */
    } else if (strcmp(g->profile->name, "rectangular") == 0) {
        inner = r - g->depth; /* flat bottom right under the centre */
    } else {
        enum { NG = 256 };
        double hstep = (b - a) / NG, bs = a, bv = -INFINITY;
        for (int k = 0; k <= NG; k++) {
            double s = a + k * hstep, v = support(g, sc, s);
            if (v > bv) {
                bv = v;
                bs = s;
            }
        }
        double lo = fmax(a, bs - hstep), hi = fmin(b, bs + hstep);
        const double phi = 0.6180339887498949;
        double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        double f1 = support(g, sc, x1), f2 = support(g, sc, x2);
        for (int it = 0; it < 80 && hi - lo > 1e-15 * L; it++) {
            if (f1 < f2) {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + phi * (hi - lo);
                f2 = support(g, sc, x2);
            } else {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - phi * (hi - lo);
                f1 = support(g, sc, x1);
            }
        }
        inner = fmax(bv, fmax(f1, f2));
    }
    best = fmax(best, inner);
    double d = r - best;
    return d > 0.0 ? d : 0.0;
}

double spall_defect_drop(const spall_defect_geom *g, double s)
{
    if (s < 0.0 || s > g->length) return 0.0;
    if (g->model == SPALL_DROP_FINITE) return finite_drop(g, s);
    double p = g->profile->shape(s / g->length);
    if (p <= 0.0) return 0.0;
    double lim = isinf(g->depth) ? g->drop_max : fmin(g->drop_max, g->depth * p);
    return lim;
}
