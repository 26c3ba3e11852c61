/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: quasi-static load distribution of a rolling-element bearing under radial and axial
 * load (no speed effects): ring displacement, and each element's deflection, load and contact
 * angle; load-zone extent and the largest element load.
 *
 * Models (docs/models.md, "Quasi-static load distribution"):
 *  - ball bearings: Jones/Harris rigid-ring equilibrium on the groove-curvature centres,
 *    A = (f_i + f_o - 1) D, contact angle changing with the load (Harris & Kotzalas 2006,
 *    ch. 7); for alpha = 0 and no axial load it reduces exactly to seed S0's
 *    delta_j = x cos(phi_j) + y sin(phi_j) - u;
 *  - cylindrical rollers: line contact, delta_j = x cos(phi_j) + y sin(phi_j) - u, n = 10/9;
 *  - tapered rollers: seed S2's row law along the outer-race normal (Ma et al. 2022).
 * Coordinates: x, y radial (the radial load acts at fr_angle from x), z axial; the inner ring
 * moves, the outer ring is fixed. Element j (1-based) sits at phi_j = phi1 + 2 pi (j-1)/Z. */
#ifndef SPALL_QUASISTATIC_H
#define SPALL_QUASISTATIC_H

#include "bearing.h"
#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most elements (all rows) the solver handles. */
#define SPALL_QS_MAX_ELEMENTS 256

typedef struct spall_quasistatic_input {
    double fr;        /* radial load on the inner ring, N                            (0)      */
    double fr_angle;  /* direction of the radial load from the x axis, rad           (0)      */
    double fa;        /* axial load on the inner ring along +z, N                     (0)      */
    double clearance; /* radial gap per element with the rings centred, m  (bearing's value)  */
    double k;         /* contact constant override, N/m^n; 0 = from the contact law   (0)      */
    double n;         /* exponent override; 0 = the law's (1.5 balls, 10/9 rollers)   (0)      */
    const char *law;  /* contact law name when k = 0; NULL = default for the kind     (NULL)   */
    double phi1;      /* azimuth of element 1, rad                                    (0)      */
    double tol;       /* force residual tolerance, relative to the load               (1e-13)  */
    int max_iter;     /* Newton iterations                                            (200)    */
} spall_quasistatic_input;

typedef struct spall_quasistatic_element {
    int row;      /* 0 or 1                                                         */
    double phi;   /* azimuth, rad                                                   */
    double delta; /* elastic contact deflection (both races), m; <= 0 = unloaded    */
    double q;     /* element load, N (tapered: the outer-race load Q_o)             */
    double alpha; /* contact angle under load, rad (signed: < 0 = other shoulder)   */
} spall_quasistatic_element;

typedef struct spall_quasistatic_result {
    double x, y, z;   /* inner-ring displacement, m                                */
    double k, n;      /* contact constant (N/m^n) and exponent used                */
    double clearance; /* clearance used, m                                         */
    int count;        /* number of elements, rows * Z                              */
    spall_quasistatic_element el[SPALL_QS_MAX_ELEMENTS]; /* per element, row-major        */
    double q_max;           /* largest element load, N                                   */
    int i_max;              /* index of that element in el[] (0-based)                   */
    int n_loaded;           /* elements with delta > 0                                   */
    double zone_half_angle; /* load-zone half-angle, rad: 0 none, pi all (max over rows) */
    double zone_row[2];     /* the same per row, rad                                     */
    int iterations;         /* Newton iterations used                                    */
    double residual;        /* |applied - contact force| at the solution, N              */
} spall_quasistatic_result;

/* Defaults: no load, the bearing's clearance, K and n from the default contact law,
 * element 1 at azimuth 0. */
SPALL_API void spall_quasistatic_init(spall_quasistatic_input *in, const spall_bearing *b);

/* Solve for the equilibrium. SPALL_EINVAL/ERANGE/EGEOM for bad input (e.g. axial load on a
 * cylindrical roller bearing), SPALL_ENOCONV when Newton does not converge. */
SPALL_API spall_status spall_quasistatic_solve(const spall_bearing *b,
                                               const spall_quasistatic_input *in,
                                               spall_quasistatic_result *out);

#ifdef __cplusplus
}
#endif

#endif
