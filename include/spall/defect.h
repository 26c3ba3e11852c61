/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: localized defects — depth profiles (a registry chosen by name) and the drop of
 * a rolling element's centre as it passes over a defect (Zhao et al. 2019 eq. 15; after Moazen Ahmadi et al. 2015).
 *
 * A defect occupies the arc [0, L] of a race (arc coordinate s along the race surface).
 * Its depth profile is h(s) = H p(s/L) with p one of the registered shapes. The drop
 * Delta(s_c) of an element whose centre is at arc position s_c is given by a drop model:
 *
 *   seed000     Delta = min(H p, (D/2)(1 - cos(L/D)))          seed 000 eq. (15)
 *   chord       Delta = min(H p, D/2 - sqrt(D^2/4 - L^2/4))    flat-race chord
 *   curvature   the chord corrected for the race curvature (convex inner, concave outer)
 *   finite-size Delta(s_c) = r - max_{|s - s_c| <= r} [sqrt(r^2 - (s - s_c)^2) - h(s)]
 *               the element of radius r rides on the defect's edges and bottom: a smooth
 *               entry, full drop in the middle, and a re-stressing at the trailing edge.
 *
 * The first three are constant drops applied while the element is inside the window
 * (limited by the local depth H p(s/L), so an element cannot drop deeper than the defect);
 * the fourth is a continuous function of s_c. */
#ifndef SPALL_DEFECT_H
#define SPALL_DEFECT_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A depth shape p(xi) on xi in [0, 1], with max p = 1. */
typedef struct spall_defect_profile {
    const char *name; /* "rectangular", "triangular", "parabolic", "half-sine" */
    const char *doc;  /* one line                                               */
    double (*shape)(double xi); /* p(xi), 0 outside [0, 1]                       */
} spall_defect_profile;

SPALL_API size_t spall_defect_profile_count(void);
SPALL_API const spall_defect_profile *spall_defect_profile_get(size_t i);
/* Look a profile up by name; reports SPALL_ENOTFOUND listing the valid names. */
SPALL_API const spall_defect_profile *spall_defect_profile_find(const char *name);

typedef enum spall_drop_model {
    SPALL_DROP_SEED000 = 0,   /* (D/2)(1 - cos(L/D)), seed 000 eq. (15)  */
    SPALL_DROP_CHORD = 1,     /* D/2 - sqrt(D^2/4 - L^2/4)               */
    SPALL_DROP_CURVATURE = 2, /* chord with race-curvature correction    */
    SPALL_DROP_FINITE = 3     /* finite element size, smooth entry/exit  */
} spall_drop_model;

/* Name <-> enum ("seed000", "chord", "curvature", "finite-size"). */
SPALL_API const char *spall_drop_model_name(spall_drop_model m);
SPALL_API spall_status spall_drop_model_parse(const char *s, spall_drop_model *out);

/* Which surface the race is, for the curvature correction. */
typedef enum spall_race_side {
    SPALL_SIDE_INNER = 0, /* convex  */
    SPALL_SIDE_OUTER = 1, /* concave */
    SPALL_SIDE_ELEMENT = 2
} spall_race_side;

/* The geometry of one defect as seen by one kind of element. Fill with
 * spall_defect_geom_init, then evaluate spall_defect_drop. Plain value, no heap. */
typedef struct spall_defect_geom {
    const spall_defect_profile *profile; /* borrowed (registry entry)                 */
    spall_drop_model model;
    double length;       /* L, arc length along the race, m                          */
    double depth;        /* H, m; INFINITY = deeper than the element can reach        */
    double radius;       /* r = D/2 of the element, m                                 */
    double race_radius;  /* radius of the race surface at the contact, m (curvature)  */
    spall_race_side side;
    double drop_max;     /* the constant drop of seed000/chord/curvature (before the
                            depth limit), m — computed by init                       */
} spall_defect_geom;

/* Validate and precompute. Errors: L <= 0, L >= 2r (element falls through) for
 * finite-size/chord, depth <= 0, non-finite values. */
SPALL_API spall_status spall_defect_geom_init(spall_defect_geom *g, const spall_defect_profile *p,
                                              spall_drop_model model, double length, double depth,
                                              double element_radius, double race_radius,
                                              spall_race_side side);

/* Drop of the element centre (m, >= 0) when the centre is at arc position s (m) from
 * the leading edge; 0 outside the window (the window is [0, L] for the constant models
 * and [0, L] as well for finite-size, since a ball outside rests on the flat race). */
SPALL_API double spall_defect_drop(const spall_defect_geom *g, double s);

#ifdef __cplusplus
}
#endif

#endif
