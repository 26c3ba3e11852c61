/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the 2-DOF ball-bearing rotor of seed 000 (Zhao, Yin & Wang 2019, after
 * Rafsanjani et al. 2009), which with support stiffness and damping is also seed 004's
 * model (Nan et al. 2016). See docs/models.md, "2-DOF rotor".
 *
 *   M x'' + (C + c_x) x' + k_x x + Q_x + F_fx = F_r cos(a_r) + M e w_i^2 cos(w_i t) + M g cos(a_r)
 *   M y'' + (C + c_y) y' + k_y y + Q_y + F_fy = F_r sin(a_r) + M e w_i^2 sin(w_i t) + M g sin(a_r)
 *   phi_j = phi_0 + 2 pi (j - 1)/Z + w_c t
 *   delta_j = x cos(phi_j) + y sin(phi_j) - u - Delta_j(t)      (Delta_j: defect drop)
 *   Q_j = K max(delta_j, 0)^n,   [Q_x, Q_y] = sum_j Q_j [cos phi_j, sin phi_j]
 *   friction: F_f = -mu sum_j Q_j sgn(w_i - w_c) [-sin phi_j, cos phi_j]   (seed 000 5.5)
 *
 * The state is (x, y, x', y'). */
#ifndef SPALL_ROTOR2DOF_H
#define SPALL_ROTOR2DOF_H

#include <stddef.h>

#include "defect.h"
#include "export.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_ROTOR2DOF_MAX_DEFECTS 64
#define SPALL_ROTOR2DOF_MAX_ELEMENTS 128

/* One localized defect. */
typedef struct spall_rotor2dof_defect {
    spall_race_side race;   /* inner (rotates with the shaft), outer, or element          */
    double centre;          /* azimuth of the defect centre at t = 0, rad (inner: in the
                               shaft frame; element: spin phase of the defect, 0 = facing
                               the outer race)                                            */
    int element;            /* element defect: index of the defective element (0-based)    */
    spall_defect_geom geom; /* profile, drop model, width, depth (see defect.h)            */
} spall_rotor2dof_defect;

typedef struct spall_rotor2dof_params {
    int z;              /* number of rolling elements                            (9)       */
    double K;           /* contact stiffness, N/m^n                              (7.055e9) */
    double n;           /* load-deflection exponent                              (1.5)     */
    double clearance;   /* u: radial gap per element, rings centred, m           (20e-6)   */
    double mass;        /* M: shaft + inner ring, kg                             (0.6)     */
    double damping;     /* C: N s/m                                              (200)     */
    double kx, ky;      /* support stiffness (seed 004), N/m                     (0)       */
    double cx, cy;      /* support damping (seed 004), N s/m                     (0)       */
    double fr;          /* radial load, N                                        (6)       */
    double load_angle;  /* direction of the radial load (and gravity), rad       (0 = +x)  */
    double gravity;     /* m/s^2 along the load direction, 0 = absorbed in F_r   (0)       */
    double ecc;         /* unbalance eccentricity e, m                           (0)       */
    double omega_i;     /* inner ring (shaft) speed, rad/s                                 */
    double omega_o;     /* outer ring speed, rad/s                               (0)       */
    double omega_c;     /* cage speed, rad/s (pure rolling, from the geometry)             */
    double omega_b;     /* element spin relative to the cage, rad/s (element defects)      */
    double phase0;      /* azimuth of element 1 at t = 0, rad                    (0)       */
    double mu;          /* friction coefficient (seed 000 5.5)                   (0)       */
    double d;           /* element diameter, m (for bounds and element defects)            */
    double r_inner;     /* inner race (groove-bottom) radius, m                            */
    double r_outer;     /* outer race (groove-bottom) radius, m                            */
    int element_forces; /* 1: output Q_1..Q_Z                                    (0)       */
    int full_window_test; /* 1: test every defect window at every evaluation instead of
                           reusing the last step's decisions: the same bits, slower (for
                           comparisons)                                       (0)       */
    size_t n_defects;
    spall_rotor2dof_defect defects[SPALL_ROTOR2DOF_MAX_DEFECTS];
} spall_rotor2dof_params;

/* Fill the geometric and kinematic fields of p from a bearing and shaft/outer speeds
 * (rad/s): z, d, r_inner, r_outer, omega_i, omega_o, omega_c, omega_b, clearance and,
 * unless K_override > 0, K and n from the bearing's Hertz contact. Other fields keep the
 * seed 000 defaults. */
SPALL_API spall_status spall_rotor2dof_params_from_bearing(const spall_bearing *b, double omega_i,
                                                           double omega_o, double K_override,
                                                           spall_rotor2dof_params *p);

/* The seed 000 Table 1 defaults (Z = 9, K = 7.055e9, C = 200, M = 0.6, u = 20 um,
 * F_r = 6 N) with no speed set. */
SPALL_API void spall_rotor2dof_params_seed000(spall_rotor2dof_params *p);

/* Create an instance directly from parameters (the registry's create calls this). */
SPALL_API spall_status spall_rotor2dof_create(const spall_rotor2dof_params *p, spall_model *m);

/* Build the model from a case and its resolved bearing (the registry's create). */
SPALL_API spall_status spall_rotor2dof_create_from_case(const struct spall_case *c,
                                                        const spall_bearing *b, spall_model *m);

/* At most this many models in a batch. */
#define SPALL_ROTOR2DOF_BATCH_MAX 4

/* A batch of k healthy rotors (p[0..k-1]: no defects, friction, unbalance nor support;
 * the same element count) integrated side by side, for speed sweeps: one model whose
 * state is the k states (x_i, y_i, vx_i, vy_i) and whose time is tau, the time in
 * ball-pass periods: model i lives at t_i = T_i tau with T_i = 1/BPFO_i, and
 * dy_i/dtau = T_i f_i(T_i tau, y_i). Fixed-step RK4 with the same h in tau is h_i = T_i h
 * for each, and its fused kernel takes the k trajectories' stages in turn, so that
 * their independent dependency chains overlap (about 1.5x the throughput of one
 * trajectory). A shaft revolution is the same number of ball-pass periods for every
 * speed, Z R_i / (R_i + R_o), so Poincare sections in tau serve all k. Each result
 * equals the lone model's to rounding (not bit for bit: t_i = T_i tau rounds unlike
 * t + h). Outputs: the states. The batch's period_ballpass is 1, its period_shaft the
 * shaft period in ball-pass periods. */
SPALL_API spall_status spall_rotor2dof_batch_create(const spall_rotor2dof_params *p, size_t k,
                                                    spall_model *m);

/* The model type, for the registry. */
SPALL_API const spall_model_type *spall_rotor2dof_type(void);

#ifdef __cplusplus
}
#endif

#endif
