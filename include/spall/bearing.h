/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the bearing value type, the built-in catalogue and geometric validation.
 *
 * All quantities are SI (m, rad, Pa, kg). A spall_bearing is a plain value: copy it
 * freely. Catalogue entries carry the source of their internal geometry; fields that
 * were inferred or chosen rather than published are flagged in `inferred` and
 * explained in `notes`. */
#ifndef SPALL_BEARING_H
#define SPALL_BEARING_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum spall_bearing_kind {
    SPALL_BEARING_DEEP_GROOVE_BALL = 0,
    SPALL_BEARING_ANGULAR_CONTACT_BALL = 1,
    SPALL_BEARING_CYLINDRICAL_ROLLER = 2,
    SPALL_BEARING_TAPERED_ROLLER = 3
} spall_bearing_kind;

/* Isotropic elastic material. */
typedef struct spall_material {
    double E;   /* Young's modulus, Pa                      (steel 208e9) */
    double nu;  /* Poisson's ratio, -                        (steel 0.3)   */
    double rho; /* density, kg/m^3                           (steel 7850)  */
} spall_material;

/* Bits of spall_bearing.inferred: which fields are not from a published table. */
#define SPALL_INFERRED_GEOMETRY 0x1u   /* D, d_m or Z reverse-engineered */
#define SPALL_INFERRED_CONFORMITY 0x2u /* f_i, f_o chosen                */
#define SPALL_INFERRED_ANGLE 0x4u      /* contact angle chosen           */
#define SPALL_INFERRED_CLEARANCE 0x8u  /* clearance chosen               */
#define SPALL_INFERRED_MATERIAL 0x10u  /* material chosen (steel)        */
#define SPALL_INFERRED_LENGTH 0x20u    /* roller length chosen           */

typedef struct spall_bearing {
    char name[48];           /* catalogue name, e.g. "6002"                          */
    char description[96];    /* one line, e.g. "SKF 6002 deep-groove ball bearing"   */
    char source[256];        /* citation of the internal geometry                    */
    char notes[512];         /* what was inferred or chosen, and why                 */
    spall_bearing_kind kind; /* deep-groove, angular-contact, cylindrical, tapered   */
    int rows;                /* 1 or 2                                               */
    int z;                   /* rolling elements per row                             */
    double d;                /* element diameter D, m (tapered: mean roller diameter)*/
    double dm;               /* pitch diameter d_m, m                                */
    double alpha;            /* nominal contact angle, rad (tapered: outer race)     */
    double alpha_i;          /* tapered: inner-race contact angle, rad (else = alpha) */
    double alpha_f;          /* tapered: inner-flange contact angle, rad (else 0)    */
    double fi, fo;           /* groove conformities r/D, ball bearings only (> 0.5)  */
    double length;           /* roller effective length l, m (rollers only)          */
    double clearance;        /* radial gap per element with rings centred, m
                                (half the diametral clearance; seed 000's u)         */
    double preload;          /* axial preload, N (angular-contact), 0 = none         */
    spall_material element;  /* rolling-element material                             */
    spall_material ring;     /* ring material                                        */
    double element_mass;     /* kg; 0 = computed from diameter and density           */
    unsigned inferred;       /* SPALL_INFERRED_* bits                                */
} spall_bearing;

/* Steel, E = 208 GPa, nu = 0.3, rho = 7850 kg/m^3 (common bearing-steel values; see
 * docs/models.md). */
SPALL_API spall_material spall_material_steel(void);

/* Number of built-in catalogue entries. */
SPALL_API size_t spall_catalogue_count(void);

/* The i-th catalogue entry (NULL when i is out of range). */
SPALL_API const spall_bearing *spall_catalogue_get(size_t i);

/* Look a bearing up by name (case-insensitive; aliases such as "skf6002" accepted).
 * On failure reports SPALL_ENOTFOUND with the nearest names. */
SPALL_API spall_status spall_catalogue_find(const char *name, spall_bearing *out);

/* Aliases accepted by spall_catalogue_find for the i-th entry, comma-separated
 * ("" when none, NULL when i is out of range). */
SPALL_API const char *spall_catalogue_aliases(size_t i);

/* The key bearing names are compared by (the built-in and user catalogues, --bearing): the
 * name in lower case without the separators '-', '_' and ' ', truncated to n - 1 bytes. */
SPALL_API void spall_bearing_name_key(const char *name, char *out, size_t n);

/* One listing line for `spall bearings`: name, kind, rows, Z, D (mm), d_m (mm), alpha (deg)
 * and source, e.g. "6002  deep-groove ball  1x9  D 4.7625 mm  d_m 23.5 mm  alpha 0 deg  ...".
 * Writes at most len bytes (always NUL-terminated); returns the length snprintf would write. */
SPALL_API int spall_bearing_describe(const spall_bearing *b, char *buf, size_t len);

/* gamma = D cos(alpha) / d_m for the given contact angle (rad). */
SPALL_API double spall_bearing_gamma(const spall_bearing *b, double alpha);

/* 1 for the ball kinds (deep-groove, angular-contact), 0 for rollers. */
SPALL_API int spall_bearing_is_ball(const spall_bearing *b);

/* Check that the geometry can be built. Reports, with the numbers, elements that do not
 * fit between the races or around the pitch circle, conformity <= 0.5, a contact angle
 * out of range, non-positive sizes. Returns SPALL_EGEOM (or SPALL_ERANGE) on failure. */
SPALL_API spall_status spall_bearing_validate(const spall_bearing *b);

/* Mass of one rolling element, kg (element_mass if set, else from D, length and density). */
SPALL_API double spall_bearing_element_mass(const spall_bearing *b);

/* Human-readable kind, e.g. "deep-groove ball". */
SPALL_API const char *spall_bearing_kind_str(spall_bearing_kind k);

/* Parse a kind name ("deep-groove-ball", "angular-contact-ball", "cylindrical-roller",
 * "tapered-roller"). */
SPALL_API spall_status spall_bearing_kind_parse(const char *s, spall_bearing_kind *out);

#ifdef __cplusplus
}
#endif

#endif
