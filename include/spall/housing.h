/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: shaft, bearing, housing (pedestal) and a high-frequency resonator, in the style
 * of Sawalhi & Randall (2008, MSSP 22:1924-1951), with the pedestal of
 * seed 003 (k_p = 15e6 N/m, f_el about 593 Hz; Niu et al. 2014). See docs/models.md,
 * "Housing model" (docs/parts/housing.md).
 *
 * Degrees of freedom: shaft + inner ring (x_s, y_s), pedestal + outer ring (x_p, y_p), and
 * a single-DOF resonator u_r (a sensor or structure mode in the kHz range) sprung from the
 * pedestal along the load direction e = (cos a_L, sin a_L):
 *
 *   m_s x_s'' + c_s x_s' + k_s x_s = F_s,x - Q_x - c_b (x_s' - x_p')
 *   m_p x_p'' + c_p x_p' + k_p x_p = Q_x + c_b (x_s' - x_p') + e_x f_r + F_p,x   (same in y)
 *   m_r u_r'' = -f_r + m_r g,     f_r = k_r (u_r - u_p) + c_r (u_r' - u_p'),  u_p = e . x_p
 *   delta_j = (x_s - x_p) cos phi_j + (y_s - y_p) sin phi_j - u - Delta_j(t)
 *   Q_j = K max(delta_j, 0)^n,   [Q_x, Q_y] = sum_j Q_j [cos phi_j, sin phi_j]
 *   phi_j = phi_0 + 2 pi (j - 1)/Z + w_c tau(t) + eps_j          (eps_j: random slip)
 *   tau(t) = t + (A / W)(1 - cos W t)                              (speed fluctuation)
 *
 * F_s = (F_r + m_s g) e + unbalance, F_p = m_p g e. The state is
 * (x_s, y_s, x_p, y_p, u_r, and their velocities). */
#ifndef SPALL_HOUSING_H
#define SPALL_HOUSING_H

#include <stddef.h>

#include "bearing.h"
#include "defect.h"
#include "export.h"
#include "model.h"
#include "rotor2dof.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_HOUSING_MAX_DEFECTS SPALL_ROTOR2DOF_MAX_DEFECTS
#define SPALL_HOUSING_MAX_ELEMENTS SPALL_ROTOR2DOF_MAX_ELEMENTS
#define SPALL_HOUSING_NDOF 5 /* x_s, y_s, x_p, y_p, u_r */

/* The output `tach` is 1 while the shaft angle's fractional revolution is below this
 * (chosen: a quarter-revolution pulse, rising at every whole revolution), else 0. */
#define SPALL_HOUSING_TACH_DUTY 0.25

/* Parameters. Defaults (spall_housing_params_default) in parentheses; "chosen" = no
 * published value (Sawalhi & Randall's 2008 table was not retrieved). */
typedef struct spall_housing_params {
    int z;             /* number of rolling elements                         (bearing)     */
    double K;          /* contact stiffness, N/m^n                           (bearing)     */
    double n;          /* load-deflection exponent                           (1.5)         */
    double clearance;  /* radial gap per element, rings centred, m           (bearing)     */
    double ms;         /* shaft + inner ring mass, kg                        (0.6, seed 000) */
    double cb;         /* bearing damping between shaft and housing, N s/m   (200, seed 000's C) */
    double ks_x, ks_y; /* shaft support stiffness to ground, N/m             (0)           */
    double cs_x, cs_y; /* shaft support damping to ground, N s/m             (0)           */
    double mp;         /* pedestal + outer ring mass, kg                     (0.41, inferred) */
    double kp_x, kp_y; /* pedestal stiffness to ground, N/m                  (15e6, seed 003) */
    double zeta_p;     /* pedestal damping ratio, c_p = 2 zeta sqrt(k_p m_p) (0.05, chosen) */
    double mr;         /* resonator mass, kg                                 (0.05, chosen) */
    double f_res;      /* resonator frequency on a rigid base, Hz            (4624, chosen from
                                                                              seed 003's record) */
    double zeta_r;     /* resonator damping ratio                            (0.05, chosen) */
    double fr;         /* radial load on the shaft, N                        (6)           */
    double load_angle; /* direction of load, gravity and resonator, rad      (0 = +x)      */
    double gravity;    /* m/s^2 along the load direction, 0 = none           (0)           */
    double ecc;        /* unbalance eccentricity, m                          (0)           */
    double omega_i;    /* inner ring (shaft) mean speed, rad/s                             */
    double omega_o;    /* outer ring mean speed, rad/s                       (0)           */
    double omega_c;    /* cage speed, rad/s (pure rolling)                                 */
    double omega_b;    /* element spin relative to the cage, rad/s                        */
    double phase0;     /* azimuth of element 1 at t = 0, rad                 (0)           */
    double d;          /* element diameter, m                                              */
    double r_inner;    /* inner race (groove-bottom) radius, m                             */
    double r_outer;    /* outer race (groove-bottom) radius, m                             */
    double slip;       /* random slip: std of each element's arrival, as a fraction of the
                          element spacing 2 pi / Z (Sawalhi & Randall: 0.01-0.02)  (0)     */
    unsigned long slip_seed; /* seed of the slip offsets                        (1)         */
    double speed_amp;        /* speed fluctuation amplitude A, fraction of the mean (0), <= 0.5  */
    double speed_freq;       /* speed fluctuation frequency, Hz                     (0)          */
    int element_forces;      /* 1: output Q_1..Q_Z                                  (0)          */
    size_t n_defects;
    spall_rotor2dof_defect defects[SPALL_HOUSING_MAX_DEFECTS];
} spall_housing_params;

/* Linearised modes about the static equilibrium (spall_housing_modes_compute). */
typedef struct spall_housing_modes {
    double freq[SPALL_HOUSING_NDOF]; /* undamped natural frequencies, Hz, ascending        */
    double shape[SPALL_HOUSING_NDOF][SPALL_HOUSING_NDOF]; /* shape[mode][dof], max |.| = 1 */
    int dominant[SPALL_HOUSING_NDOF]; /* DOF with the largest kinetic energy share          */
    double M[SPALL_HOUSING_NDOF][SPALL_HOUSING_NDOF];    /* mass matrix, kg                  */
    double C[SPALL_HOUSING_NDOF][SPALL_HOUSING_NDOF];    /* damping matrix, N s/m            */
    double Kmat[SPALL_HOUSING_NDOF][SPALL_HOUSING_NDOF]; /* stiffness matrix, N/m         */
    double kc[2][2]; /* linearised bearing stiffness, N/m                  */
    double y_static[2 * SPALL_HOUSING_NDOF]; /* the static equilibrium state            */
    int n_loaded; /* loaded elements at equilibrium                     */
} spall_housing_modes;

/* The defaults marked above with the geometric fields of seed 000's 6002 and no speed. */
SPALL_API void spall_housing_params_default(spall_housing_params *p);

/* Fill the geometric and kinematic fields from a bearing and the mean shaft/outer speeds
 * (rad/s): z, d, r_inner, r_outer, speeds, clearance and, unless K_override > 0, K and n
 * from the bearing's contact law. Other fields keep their defaults. */
SPALL_API spall_status spall_housing_params_from_bearing(const spall_bearing *b, double omega_i,
                                                         double omega_o, double K_override,
                                                         spall_housing_params *p);

/* Create an instance from parameters; b (borrowed during the call) gives the static
 * equilibrium through the quasi-static solver, used as the initial state. */
SPALL_API spall_status spall_housing_create(const spall_housing_params *p, const spall_bearing *b,
                                            spall_model *m);

/* Build the model from a case (the registry's create). */
SPALL_API spall_status spall_housing_create_from_case(const struct spall_case *c,
                                                      const spall_bearing *b, spall_model *m);

/* Static equilibrium (quasi-static solver, same K, n, u, element positions at t = 0) and
 * the linearised M, C, K matrices and undamped modes (GSL gensymm eigensolver). */
SPALL_API spall_status spall_housing_modes_compute(const spall_housing_params *p,
                                                   const spall_bearing *b,
                                                   spall_housing_modes *out);

/* Phase offset (rad) of element j (0-based) on its passage number k: uniform with the
 * standard deviation slip * 2 pi / Z, a pure function of (seed, j, k). */
SPALL_API double spall_housing_slip_offset(const spall_housing_params *p, int j, long k);

/* Kinematic time tau(t) = t + (A/W)(1 - cos W t), W = 2 pi f: the shaft angle is
 * omega_i tau(t) (speed omega_i (1 + A sin W t)). */
SPALL_API double spall_housing_tau(const spall_housing_params *p, double t);

/* The model type, for the registry. */
SPALL_API const spall_model_type *spall_housing_type(void);

#ifdef __cplusplus
}
#endif

#endif
