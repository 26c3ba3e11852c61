/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: physical quantities with units, parsed into SI.
 *
 * A quantity is a number followed by an optional unit expression: "12 mm", "12mm",
 * "1e-3 m", "20 µm", "7.055e9 N/m^1.5", "2.25e9 N/m^(10/9)", "200 N·s/m", "300 km/h".
 * The unit expression is a product of unit symbols with optional exponents, each
 * separated by '*', '·', a space or '/' (which divides the next symbol only). Every
 * expression reduces to a dimension (exponents of kg, m, s, rad in steps of 1/18, so
 * that m^1.5 and m^(10/9) are exact) and a factor to SI, and is checked against the
 * dimension the caller expects. A bare number means the SI unit of that dimension
 * (m, rad, rad/s, N, ...), unless the caller names another bare unit.
 * The grammar and the symbol list are in docs/case-format.md and docs/parts/case.md. */
#ifndef SPALL_UNITS_H
#define SPALL_UNITS_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The dimensions a quantity can be asked for. */
typedef enum spall_dim {
    SPALL_DIM_DIMENSIONLESS = 0, /* pure number (ratio, coefficient)        SI: 1        */
    SPALL_DIM_COUNT,             /* whole number, no unit                    SI: 1        */
    SPALL_DIM_LENGTH,            /* m                                                     */
    SPALL_DIM_ANGLE,             /* rad                                                   */
    SPALL_DIM_ANGULAR_SPEED,     /* rad/s (a frequency is read as rev/s: "200 Hz")        */
    SPALL_DIM_FORCE,             /* N                                                     */
    SPALL_DIM_MASS,              /* kg                                                    */
    SPALL_DIM_STIFFNESS,         /* N/m                                                   */
    SPALL_DIM_HERTZ_STIFFNESS,   /* N/m^1.5 (point contact, n = 3/2)                      */
    SPALL_DIM_LINE_STIFFNESS,    /* N/m^(10/9) (line contact, n = 10/9)                   */
    SPALL_DIM_DAMPING,           /* N s/m                                                 */
    SPALL_DIM_SPEED,             /* m/s                                                   */
    SPALL_DIM_TIME,              /* s                                                     */
    SPALL_DIM_FREQUENCY,         /* Hz                                                    */
    SPALL_DIM_PRESSURE,          /* Pa                                                    */
    SPALL_DIM_DENSITY,           /* kg/m^3                                                */
    SPALL_DIM_ACCELERATION,      /* m/s^2                                                 */
    SPALL_DIM_N                  /* number of dimensions (not a dimension)                */
} spall_dim;

/* Flags of spall_units_parse(). */
#define SPALL_UNITS_ALLOW_INF 0x1u /* accept "inf" (and +/-infinity) as a value */

/* Name of a dimension ("length"); "?" when out of range. */
SPALL_API const char *spall_dim_name(spall_dim dim);

/* SI unit symbol of a dimension ("m", "N/m^1.5"; "" for dimensionless and count). */
SPALL_API const char *spall_dim_si_unit(spall_dim dim);

/* Comma-separated list of the usual units of a dimension, for messages and docs
 * ("m, mm, um, in"). */
SPALL_API const char *spall_dim_units(spall_dim dim);

/* Parse a quantity `text` that must have dimension `dim` into SI (*out).
 * bare_unit: the unit of a bare number (NULL = the SI unit). what: the name used in
 * messages ("bearing.pitch_diameter"; NULL = "value"). Errors (reported once):
 * SPALL_EPARSE junk or no number, SPALL_EUNITS unknown unit (nearest suggested) or
 * wrong dimension, SPALL_ERANGE nan, inf (unless SPALL_UNITS_ALLOW_INF) or overflow.
 * *out is written only on success. */
SPALL_API spall_status spall_units_parse(const char *text, spall_dim dim, unsigned flags,
                                         const char *bare_unit, const char *what, double *out);

/* Factor that converts a value in `unit` to SI for dimension dim ("mm" -> 1e-3).
 * Same errors as spall_units_parse. */
SPALL_API spall_status spall_units_factor(const char *unit, spall_dim dim, double *factor);

/* Shortest "%.Ng" text (N = 15..17) that reads back to exactly x. buf >= 32 bytes. */
SPALL_API void spall_units_format_double(double x, char *buf, size_t n);

/* Levenshtein edit distance between two strings (used for "did you mean"). */
SPALL_API size_t spall_edit_distance(const char *a, const char *b);

#ifdef __cplusplus
}
#endif

#endif
