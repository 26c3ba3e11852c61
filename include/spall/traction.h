/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: lubricant traction curves mu(s) chosen by name.
 *
 * The four-parameter (Kragelskii-type) curve of seeds S1 and S3 (Niu et al.):
 *     mu(s) = (A + B |s|) exp(-C |s|) + D,   applied with the sign of s (odd in s),
 * s = slide-to-roll ratio (sliding speed over mean rolling speed, dimensionless).
 * Properties: mu(0) = A + D, mu(inf) = D, slope at 0 = B - A C, peak at s* = 1/C - A/B.
 *
 * The published Niu coefficients (S1 Fig. 12, S3 Fig. 8) are NOT in the seeds. The named
 * sets "illustrative-a" and "illustrative-b" are the two sets CONSTRUCTED here (docs/models.md)
 * (peak 0.070 at s = 0.03, and 0.080 at s = 0.05); they are not Niu's values. "none" is a
 * frictionless contact (mu = 0). spall_traction_custom builds a curve from any A, B, C, D. */
#ifndef SPALL_TRACTION_H
#define SPALL_TRACTION_H

#include <stddef.h>

#include "export.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One traction curve mu(s) = sign(s) [(A + B|s|) exp(-C|s|) + D]. */
typedef struct spall_traction_curve {
    const char *name; /* registry name, or "custom"                                  */
    const char *doc;  /* one line: what it is and where the numbers come from         */
    double a;         /* A, -   (mu(0) = A + D; A = -D gives mu(0) = 0)               */
    double b;         /* B, -   (slope term)                                          */
    double c;         /* C, -   (decay rate in 1/s units; > 0, or 0 with B = 0)       */
    double d;         /* D, -   (mu at large slip)                                    */
    int constructed;  /* 1 = coefficients chosen/constructed, not a published fit     */
} spall_traction_curve;

/* Number of registered traction curves. */
SPALL_API size_t spall_traction_count(void);

/* The i-th registered curve (NULL when out of range). */
SPALL_API const spall_traction_curve *spall_traction_get(size_t i);

/* Look a curve up by name (case-insensitive); SPALL_ENOTFOUND lists the valid names. */
SPALL_API spall_status spall_traction_find(const char *name, const spall_traction_curve **out);

/* Fill a "custom" curve from A, B, C, D; SPALL_ERANGE when C < 0 or a value is not finite. */
SPALL_API spall_status spall_traction_custom(double a, double b, double c, double d,
                                             spall_traction_curve *out);

/* Traction coefficient at slide-to-roll ratio s (odd in s; mu(0) = 0 by odd extension). */
SPALL_API double spall_traction_mu(const spall_traction_curve *t, double s);

/* Slope dmu/ds at s (even in s; at s = 0 it is B - A C). */
SPALL_API double spall_traction_slope(const spall_traction_curve *t, double s);

/* Slip s* > 0 and value of the peak of mu on s > 0: s* = 1/C - A/B when B > 0 and s* > 0;
 * otherwise s* = 0 and the peak value is mu(0+) = A + D. */
SPALL_API void spall_traction_peak(const spall_traction_curve *t, double *s_peak, double *mu_peak);

#ifdef __cplusplus
}
#endif

#endif
