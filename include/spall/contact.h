/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: Hertz point contact (ball bearings), Palmgren line contact (rollers), the seed S2
 * tapered-row constant, and the registry of contact laws chosen by name.
 *
 * Reference: Harris & Kotzalas (2006) ch. 6;
 * Hamrock & Brewe (1983); Brewe & Hamrock (1977); Palmgren (1959). All quantities SI:
 * loads N, lengths m, stiffness constants N/m^n with Q = K delta^n. */
#ifndef SPALL_CONTACT_H
#define SPALL_CONTACT_H

#include <stddef.h>

#include "bearing.h"
#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which race a contact is on. */
typedef enum spall_race { SPALL_RACE_INNER = 0, SPALL_RACE_OUTER = 1 } spall_race;

/* How the ellipticity and the elliptic integrals of a point contact are obtained. */
typedef enum spall_ellipticity {
    SPALL_ELLIPTICITY_EXACT = 0, /* kappa from F(rho) by Brent root finding, GSL K(m), E(m) */
    SPALL_ELLIPTICITY_HB83 = 1,  /* Hamrock & Brewe (1983) closed forms                    */
    SPALL_ELLIPTICITY_BH77 = 2   /* Brewe & Hamrock (1977) closed forms                    */
} spall_ellipticity;

/* One ball-race point contact, load independent. */
typedef struct spall_point_contact {
    spall_race race;          /* inner or outer                                       */
    spall_ellipticity method; /* how kappa, K, E were obtained                        */
    double gamma;             /* D cos(alpha)/d_m, -                                  */
    double sum_rho;           /* curvature sum, 1/m                                   */
    double f_rho;             /* curvature difference F(rho), -                       */
    double rx, ry;            /* equivalent radii, rolling / transverse direction, m  */
    double kappa;             /* ellipticity a/b, -                                   */
    double ell_k, ell_e;      /* complete elliptic integrals K(m), E(m), m = 1-1/kappa^2 */
    double delta_star;        /* dimensionless deflection delta*, -                   */
    double a_star, b_star;    /* dimensionless semi-axes a*, b*, -                    */
    double e_star;            /* reduced modulus, 1/E* = sum (1-nu^2)/E, Pa           */
    double k;                 /* load-deflection constant, Q = k delta^1.5, N/m^1.5   */
} spall_point_contact;

/* State of one contact at a given load. */
typedef struct spall_contact_state {
    double q;     /* contact load, N                                                   */
    double a;     /* semi-major axis (point) or half roller length (line), m           */
    double b;     /* semi-minor axis (point) or Hertz half-width (line), m             */
    double p_max; /* maximum contact pressure, Pa                                      */
    double delta; /* elastic approach of this contact, m                               */
} spall_contact_state;

/* Complete elliptic integrals K(m), E(m) of parameter m = k^2 in [0, 1) (GSL, which takes the
 * modulus k). */
SPALL_API spall_status spall_ellint_ke(double m, double *K, double *E);

/* Exact ellipticity kappa >= 1 from the curvature difference F(rho) in [0, 1): solves
 * F = [(kappa^2+1) E(m) - 2 K(m)] / [(kappa^2-1) E(m)] by Brent's method on [1, 1000]. */
SPALL_API spall_status spall_hertz_kappa(double f_rho, double *kappa);

/* Reduced modulus E* with 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2, Pa. */
SPALL_API double spall_reduced_modulus(const spall_material *m1, const spall_material *m2);

/* Point contact of a ball of diameter d (m) on the given race of a bearing of pitch diameter
 * dm (m), contact angle alpha (rad), groove conformity f (> 0.5), materials of ball and race. */
SPALL_API spall_status spall_point_contact_init(double d, double dm, double alpha, double f,
                                                spall_race race, const spall_material *ball,
                                                const spall_material *race_mat,
                                                spall_ellipticity method, spall_point_contact *out);

/* Semi-axes, maximum pressure and approach of a point contact at load q >= 0 (N). */
SPALL_API spall_status spall_point_contact_load(const spall_point_contact *c, double q,
                                                spall_contact_state *out);

/* Combined constant of two contacts in series carrying the same load:
 * K = [(1/K_i)^(1/n) + (1/K_o)^(1/n)]^(-n). */
SPALL_API double spall_contact_combine(double k_i, double k_o, double n);

/* Palmgren's line-contact constant 3.84e-5 (delta in mm, Q in N, l in mm; steel). */
#define SPALL_PALMGREN_C 3.84e-5

/* Palmgren constant of one roller-race line contact, Q = K delta^(10/9): K in N/m^(10/9) for
 * an effective roller length l (m). */
SPALL_API double spall_palmgren_k(double length);

/* Palmgren approach of one line contact, m: delta = 3.84e-5 Q^0.9 / l^0.8 (mm, N). */
SPALL_API double spall_palmgren_deflection(double q, double length);

/* Seed S2 tapered-roller row constant (Ma et al. 2022, flange factor corrected after Harris & Kotzalas 2006). */
typedef struct spall_trb_row {
    double c_i;  /* Q_i / Q_o = sin(alpha_o + alpha_f) / sin(alpha_i + alpha_f), -       */
    double c_f;  /* Q_f / Q_o = sin(alpha_o - alpha_i) / sin(alpha_i + alpha_f), -       */
    double k_ne; /* Q_o = k_ne delta_n^(10/9) along the outer normal, N/m^(10/9)          */
} spall_trb_row;

/* Row constant for outer, inner and flange angles (rad) and roller length l (m). */
SPALL_API spall_status spall_trb_row_constant(double alpha_o, double alpha_i, double alpha_f,
                                              double length, spall_trb_row *out);

/* Load-deflection constants of one rolling element of a bearing under a contact law. */
typedef struct spall_contact_stiffness {
    const char *law;           /* name of the law used (static string)                 */
    int line;                  /* 1 for line contact (rollers), 0 for point contact    */
    double n;                  /* exponent: 1.5 point, 10/9 line                       */
    double alpha;              /* contact angle used, rad                              */
    double k_i, k_o;           /* per-race constants, N/m^n                            */
    double k;                  /* combined constant Q = k delta^n, N/m^n               */
    spall_point_contact inner; /* point laws: inner-race contact details               */
    spall_point_contact outer; /* point laws: outer-race contact details               */
    double length;             /* line laws: effective roller length, m                */
    double rx_i, rx_o;         /* line laws: rolling-direction radii, m                */
    double e_star;             /* reduced modulus, Pa                                  */
    double c_i, c_f;           /* trb-row: Q_i/Q_o and Q_f/Q_o (else 1 and 0)          */
    double cos_io;             /* trb-row: cos(alpha_o - alpha_i) (else 1)             */
} spall_contact_stiffness;

/* Contact at a given element load. */
typedef struct spall_contact_load {
    double q;                  /* element load, N (trb-row: outer-race load Q_o)         */
    spall_contact_state inner; /* inner-race contact                                    */
    spall_contact_state outer; /* outer-race contact                                    */
    double delta;              /* total approach (trb-row: along the outer normal), m   */
} spall_contact_load;

/* A contact law: fills a spall_contact_stiffness for a bearing at contact angle alpha. */
typedef struct spall_contact_law {
    const char *name; /* registry name, e.g. "hertz"                                        */
    const char *doc;  /* one line for --help and docs                                        */
    double exponent;  /* n                                                                   */
    int line;         /* 1 = rollers, 0 = balls                                              */
    spall_status (*stiffness)(const spall_bearing *b, double alpha, spall_contact_stiffness *out);
} spall_contact_law;

/* Number of registered contact laws. */
SPALL_API size_t spall_contact_law_count(void);

/* The i-th contact law (NULL when out of range). */
SPALL_API const spall_contact_law *spall_contact_law_get(size_t i);

/* Look a contact law up by name; SPALL_ENOTFOUND lists the valid names. */
SPALL_API spall_status spall_contact_law_find(const char *name, const spall_contact_law **out);

/* Default law name for a bearing: "hertz" (balls), "palmgren" (cylindrical), "trb-row" (tapered).
 */
SPALL_API const char *spall_contact_law_default(const spall_bearing *b);

/* Validate the bearing, then fill out with law `law` (NULL = default) at contact angle alpha
 * (rad; pass b->alpha for the nominal one). */
SPALL_API spall_status spall_contact_stiffness_compute(const spall_bearing *b, const char *law,
                                                       double alpha, spall_contact_stiffness *out);

/* Per-race semi-axes, pressures and approaches, and the total approach, at element load q (N). */
SPALL_API spall_status spall_contact_stiffness_load(const spall_contact_stiffness *s, double q,
                                                    spall_contact_load *out);

#ifdef __cplusplus
}
#endif

#endif
