/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: dynamic model of a high-speed angular-contact (or deep-groove) ball bearing with
 * ball degrees of freedom (seed S3, Niu, Cao, He, Li, J. Manuf. Sci. Eng. 136 (2014)
 * 041015; Harris & Kotzalas 2006 ch. 6; Moazen Ahmadi et al. 2015; Sawalhi & Randall 2011). Registry name "ballbearing".
 *
 * Degrees of freedom (coordinates: x, y radial, the radial load along load_angle from x;
 * z axial; the inner ring turns at omega_s about +z; the outer ring sits in a pedestal):
 *   inner ring   x, y, z, tilts gx (about x), gy (about y)                 5 DOF
 *   pedestal     xp, yp (outer ring + pedestal mass on springs/dampers)     2 DOF
 *   cage         angle theta_c (optional)                                   1 DOF
 *   ball j       orbital angle theta_j, radial position r_j, axial z_j,
 *                angular velocity Omega_j = wR r_hat + wZ z_hat             5 DOF
 * Ball angular velocity: the component along the orbital direction t_hat is held at zero
 * (race control: the gyroscopic moment J theta' wR about t_hat is reacted by transverse
 * traction at the two contacts, Harris & Kotzalas 2006 ch. 8, up to the peak traction).
 * Each evaluation: groove-curvature centres of both races at the ball's azimuth from the
 * ring displacements and tilts; contact deflections and angles from the ball centre to
 * each curvature centre (Jones 1960; Harris ch. 8); Hertz Q = K delta^1.5 per race
 * (K_i, K_o from contact.h at the nominal angle, as the quasi-static solver);
 * centrifugal force through the polar equations of motion (m r theta'^2); traction at
 * each contact mu(s) Q with s the slide-to-roll ratio through a traction.h curve;
 * optional cage pockets; race defects with the finite ball size (edge contact with a
 * tilted normal: a tangential force component), edges as state events.
 * Start: the quasi-static solution (quasistatic.h) for the rings, refined with each
 * ball's own equilibrium including centrifugal force, balls at pure-rolling speeds. */
#ifndef SPALL_BALLBEARING_H
#define SPALL_BALLBEARING_H

#include <stddef.h>

#include "bearing.h"
#include "export.h"
#include "model.h"
#include "status.h"
#include "traction.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_BB_MAX_BALLS 64
#define SPALL_BB_MAX_DEFECTS 4

/* One localized race defect: rectangular, finite ball size (Moazen Ahmadi et al. 2015). */
typedef struct spall_bb_defect {
    int race;      /* 0 = inner race (turns with the shaft), 1 = outer race (fixed)      */
    double centre; /* angular position of the defect centre at t = 0, rad                */
    double width;  /* arc length along the race surface, m                               */
    double depth;  /* m (INFINITY = deeper than the ball reaches)                        */
} spall_bb_defect;

/* Model parameters. Start from spall_ballbearing_params_default(). */
typedef struct spall_ballbearing_params {
    spall_bearing bearing;         /* geometry and materials (ball kinds only)        (h7018c) */
    double omega_s;                /* shaft (inner-ring) speed, rad/s                (6000 rpm) */
    double fr;                     /* radial load on the inner ring, N                      (0) */
    double load_angle;             /* direction of the radial load from x, rad              (0) */
    double fa;                     /* axial load on the inner ring along +z, N              (0) */
    double mx, my;                 /* moments on the inner ring about x, y, N m             (0) */
    int tilt_fixed;                /* 1 = hold the inner-ring tilts at 0 (a shaft on two
                                      bearings; the quasi-static solver's assumption)        (0) */
    double inner_mass;             /* inner ring (+ shaft share) mass, kg        (0.5, chosen) */
    double inner_inertia;          /* inner ring transverse moment of inertia, kg m^2
                                      0 = m r^2 / 2 with r = inner groove radius     (0)      */
    double ped_mass;               /* outer ring + pedestal mass, kg (0.605, fitted to S3 Table 3) */
    double ped_kx, ped_ky;         /* pedestal stiffness, N/m             (15e6: seed S3)       */
    double ped_cx, ped_cy;         /* pedestal damping, N s/m (1750, fitted to S3 Table 3)      */
    double contact_damping;        /* viscous damping along each loaded contact, N s/m
                                                                                 (800, chosen)  */
    spall_traction_curve traction; /* traction curve ("illustrative-a", constructed)       */
    double u_min;                  /* floor on the entrainment speed in s, m/s    (0.5, chosen)  */
    int gyroscopic;                /* 1 = react the ball gyroscopic moment at the contacts  (1) */
    int cage;                      /* 1 = cage DOF with pockets                             (0) */
    double cage_mass;              /* kg                                          (0.1, chosen) */
    double cage_clearance;         /* pocket clearance along the pitch circle, m (0.1 mm, chosen)*/
    double cage_stiffness;         /* ball-pocket contact stiffness, N/m          (1e7, chosen) */
    double cage_damping;           /* ball-pocket damping, N s/m                  (20, chosen)  */
    double k_i, k_o;               /* contact constants, N/m^1.5; 0 = from contact.h        (0) */
    size_t n_defects;              /* 0..SPALL_BB_MAX_DEFECTS                               (0) */
    spall_bb_defect defects[SPALL_BB_MAX_DEFECTS];
    int ball_outputs; /* 1 = per-ball output channels for every ball; 0 = ball 1 */
} spall_ballbearing_params;

/* Defaults: H7018C (seed S3, geometry inferred), 6000 rpm, no load, pedestal 15e6 N/m,
 * traction "illustrative-a", gyroscopic on, no cage, no defects. */
SPALL_API void spall_ballbearing_params_default(spall_ballbearing_params *p);

/* Build a model instance from parameters (validates, solves the starting equilibrium). */
SPALL_API spall_status spall_ballbearing_create(const spall_ballbearing_params *p, spall_model *m);

/* Registry entry "ballbearing". */
SPALL_API const spall_model_type *spall_ballbearing_type(void);

/* State index helpers: first state of ball j (0-based) and of the rings. */
#define SPALL_BB_NRING 14 /* inner ring 10 + pedestal 4 */
SPALL_API size_t spall_ballbearing_ball_index(const spall_model *m, int j);

/* Per-ball contact state at (t, y), for tests and examples: loads (N), contact angles
 * (rad), slide-to-roll ratios, for ball j (0-based). */
typedef struct spall_bb_ball_state {
    double qi, qo;           /* inner, outer contact load, N                    */
    double alpha_i, alpha_o; /* contact angles, rad                           */
    double si, so;           /* slide-to-roll ratios, -                          */
    double orbit_speed;      /* theta', rad/s                                    */
} spall_bb_ball_state;
SPALL_API spall_status spall_ballbearing_ball_state(spall_model *m, double t, const double *y,
                                                    int j, spall_bb_ball_state *out);

/* Resonances of the linearised healthy bearing at its operating point (seed S3 section 3.5,
 * Tables 2 and 3: f_el dominated by the pedestal, f_eh by the contacts). f_el and f_eh are
 * the peaks of the pedestal-acceleration response to a force on the pedestal, as a
 * spectrum of the simulated acceleration shows them; the modal values are Im(lambda)/2 pi. */
typedef struct spall_bb_resonances {
    double f_el;       /* peak of the pedestal-acceleration FRF on [20, 3000] Hz, Hz      */
    double f_eh;       /* peak of the same FRF on [2000, 30000] Hz, Hz                     */
    double f_el_modal; /* damped natural frequency of the pedestal-dominated mode, Hz      */
    double f_eh_modal; /* damped natural frequency of the contact-dominated mode, Hz       */
    double zeta_el;    /* damping ratio of the pedestal-dominated mode, -                  */
} spall_bb_resonances;

/* f_el and f_eh of the bearing described by p (its defects are ignored); about 0.3 s for 27 balls. */
SPALL_API spall_status spall_ballbearing_resonances(const spall_ballbearing_params *p,
                                                    spall_bb_resonances *out);

#ifdef __cplusplus
}
#endif

#endif
