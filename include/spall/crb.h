/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: dynamic model of a cylindrical roller bearing with a roller defect (seed 001,
 * Niu, Cao, Hou, Wu, Lan & Xiong, MSSP c. 2020; only its introduction and conclusions
 * survive, so the model is built from what they state it includes). See docs/models.md,
 * "Cylindrical roller bearing (crb)".
 *
 * Bodies (planar, absolute frame, z out of the plane):
 *   - inner ring + shaft: (x_s, y_s), mass m_s, spins at the prescribed shaft speed w_s;
 *   - housing + outer ring: (x_h, y_h), mass m_h, spring k_h and damper c_h to ground;
 *   - a high-frequency resonator (x_r, y_r), mass m_r, sprung from the housing (the
 *     sensor/structure mode of Sawalhi & Randall 2008);
 *   - the cage: angle theta_c and speed W_c (optional pocket contacts);
 *   - each roller j: orbital angle theta_j and speed W_j, radial position r_j and speed,
 *     spin angle psi_j (absolute) and spin speed w_j.
 * Contacts: Palmgren line contact Q = K_l pen^(10/9) at both races (Palmgren 1959), with a
 * normal damper while in contact; traction -mu(s) Q along the race tangent with s the
 * slide-to-roll ratio of the contact point computed from the bodies' velocities (the
 * four-parameter curve of traction.h, after Niu et al.): slip comes from the dynamics.
 * Roller defect (rectangular notch, width L along the roller surface, depth H) on roller 0:
 * its angle on the roller is psi_0 + phase, so it follows the simulated spin. When the
 * line-of-centres point of a race falls inside the notch, the contact is searched on the
 * roller's surface: the nearer notch edge (off the line of centres) or the notch bottom,
 * whichever penetrates more (finite_size = 1), or only the bottom on the line of centres
 * (finite_size = 0, the point-mass model). The edge force acts at the edge point along the
 * race normal there (force_direction = 1): it has a component tangential to the line of
 * centres and a moment about the roller centre, so it acts on the roller's path and spin;
 * force_direction = 0 keeps it along the line of centres through the roller centre.
 * Entering/leaving the notch and the switch between its edges are state events.
 *
 * The state is scaled so that every component is a length in metres (one scalar atol
 * fits all): velocities are stored as v * tau, angles as theta * R_ref and angular
 * speeds as W * tau * R_ref, with tau = 1/w_s and R_ref = d_m/2 (spall_crb_state_scale). */
#ifndef SPALL_CRB_H
#define SPALL_CRB_H

#include <stddef.h>

#include "bearing.h"
#include "export.h"
#include "model.h"
#include "traction.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_CRB_MAX_ROLLERS 64

/* Fixed part of the state (indices into y). */
enum {
    SPALL_CRB_XS = 0, SPALL_CRB_YS, SPALL_CRB_VXS, SPALL_CRB_VYS, /* shaft             */
    SPALL_CRB_XH, SPALL_CRB_YH, SPALL_CRB_VXH, SPALL_CRB_VYH,     /* housing           */
    SPALL_CRB_XR, SPALL_CRB_YR, SPALL_CRB_VXR, SPALL_CRB_VYR,     /* resonator         */
    SPALL_CRB_THC, SPALL_CRB_WC,                                  /* cage              */
    SPALL_CRB_NFIXED                                              /* first roller      */
};
/* Per roller j the state holds, from SPALL_CRB_NFIXED + 6 j: */
enum { SPALL_CRB_TH = 0, SPALL_CRB_W, SPALL_CRB_R, SPALL_CRB_VR, SPALL_CRB_PSI, SPALL_CRB_SPIN };

typedef struct spall_crb_params {
    /* geometry */
    int z;                 /* number of rollers                                      (14)  */
    double d;              /* roller diameter D, m                                          */
    double dm;             /* pitch diameter d_m, m                                         */
    double length;         /* effective roller length l, m                                  */
    double clearance;      /* radial gap per roller with rings centred, m                   */
    double roller_mass;    /* m, kg                                                         */
    double roller_inertia; /* J about the roller axis, kg m^2 (0 = m D^2/8, solid cylinder) */
    /* contact */
    double k_line;         /* Palmgren K_l, N/m^(10/9) (0 = spall_palmgren_k(length))       */
    double c_contact;      /* normal contact damping, N s/m (chosen)                  (200) */
    double c_ramp;         /* penetration below which the damping is c_contact
                              (pen / c_ramp)^(10/9) (Hunt & Crossley 1975), m; 0: viscous
                              from first touch (chosen)                            (1e-6) */
    spall_traction_curve traction; /* mu(s), s = slide-to-roll ratio                        */
    double traction_scale; /* multiplies mu (large = "infinite" traction)             (1)   */
    double u_roll_min;     /* floor of the rolling speed in s = v_slip/u, m/s (chosen) (0.05) */
    /* bodies */
    double shaft_mass;     /* m_s, kg (chosen)                                         (2)  */
    double shaft_damping;  /* c_s to ground, N s/m (chosen)                            (0)  */
    double housing_mass;   /* m_h, kg (chosen)                                         (4)  */
    double housing_k;      /* k_h to ground, N/m (seed 003 pedestal: 15e6)           (15e6) */
    double housing_c;      /* c_h to ground, N s/m (chosen, ~5 % of critical)        (775)  */
    double res_mass;       /* m_r, kg (chosen)                                       (0.05) */
    double res_k;          /* k_r, N/m (chosen: f_r = 6 kHz)                                */
    double res_c;          /* c_r, N s/m (chosen: 5 % of critical)                          */
    /* cage */
    int cage;              /* 1 = cage with pocket contacts                            (1)  */
    double cage_inertia;   /* J_c, kg m^2 (chosen)                                  (2e-5) */
    double pocket_clearance; /* circumferential gap per pocket side, m (chosen)     (0.1e-3) */
    double pocket_k;       /* pocket contact stiffness, N/m (chosen)                 (1e6)  */
    double pocket_c;       /* pocket contact damping, N s/m (chosen)                 (20)   */
    /* operation */
    double omega_s;        /* shaft (inner ring) speed, rad/s, > 0                          */
    double fr;             /* radial load on the shaft, N                                   */
    double load_angle;     /* its direction from +x, rad                                    */
    int start_rolling;     /* 1: start at the pure-rolling speeds; 0: rollers and cage at rest (1) */
    /* roller defect (on roller 0) */
    int defect;            /* 1 = roller 0 carries the notch                            (0) */
    double defect_width;   /* L, arc length on the roller surface, m                        */
    double defect_depth;   /* H, m (INFINITY = deeper than reachable)                       */
    double defect_phase;   /* angle of the notch centre on the roller at t = 0, rad, measured
                              from the direction of the roller's radial line outwards     */
    int finite_size;       /* 1 = contact searched on the roller surface (edges)       (1)  */
    int force_direction;   /* 1 = edge force along the race normal at the edge          (1) */
    int all_rollers;       /* 1 = output Qi, Qo, tractions, pocket force, spin, slip of every roller (0) */
} spall_crb_params;

/* Defaults (all "chosen" values above) with the geometry of bearing b and shaft speed
 * omega_s (rad/s): z, d, d_m, l, clearance, roller mass from b; k_line from Palmgren. */
SPALL_API spall_status spall_crb_params_from_bearing(const spall_bearing *b, double omega_s,
                                                     spall_crb_params *p);

/* Create an instance from parameters. */
SPALL_API spall_status spall_crb_create(const spall_crb_params *p, spall_model *m);

/* Build the model from a case ([crb] section, [defect] race = element) and its bearing. */
SPALL_API spall_status spall_crb_create_from_case(const struct spall_case *c, const spall_bearing *b,
                                                  spall_model *m);

/* The model type, for the registry. */
SPALL_API const spall_model_type *spall_crb_type(void);

/* Physical value of state component i = y[i] * scale[i] (fills n_state scales). */
SPALL_API void spall_crb_state_scale(const spall_model *m, double *scale);

/* Pure-rolling speeds (rad/s, absolute): cage/orbit W_c and roller spin w (negative for a
 * positive shaft speed); Harris & Kotzalas 2006 ch. 8 with gamma = D/d_m. */
SPALL_API void spall_crb_pure_rolling(const spall_crb_params *p, double *w_cage, double *w_spin);

/* Re-derive the defect contact modes from a state (call after setting y by hand; the
 * driver's events keep them up to date during a run). */
SPALL_API void spall_crb_sync(spall_model *m, const double *y);

/* Total mechanical energy, J: kinetic + contact, spring and pocket potentials - F_r . x_s. */
SPALL_API double spall_crb_energy(spall_model *m, double t, const double *y);

/* Linear momentum p[2] (kg m/s) and angular momentum about the origin L (kg m^2/s) of the
 * rollers, shaft (translation), housing, resonator and cage. */
SPALL_API void spall_crb_momentum(const spall_model *m, const double *y, double p[2], double *L);

/* Defect contact stage at a race (0 inner, 1 outer) in the current modes: 0 = the line of
 * centres on intact surface, 1 = front edge has crossed it (contact at the front edge),
 * 2 = notch centre has crossed it (contact at the back edge), -1 = no defect. */
SPALL_API int spall_crb_stage(const spall_model *m, int race);

#ifdef __cplusplus
}
#endif

#endif
