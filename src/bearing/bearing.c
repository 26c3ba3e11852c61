/* spall: the bearing value type: materials, element mass, kind names and validation.
 * See include/spall/bearing.h and docs/models.md ("Bearing geometry"). */
#include "spall/bearing.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#define PI 3.14159265358979323846
#define MM(x) ((x)*1e3)
#define DEG(x) ((x)*180.0 / PI)

spall_material spall_material_steel(void)
{
    spall_material m = {208e9, 0.3, 7850.0};
    return m;
}

int spall_bearing_is_ball(const spall_bearing *b)
{
    return b->kind == SPALL_BEARING_DEEP_GROOVE_BALL ||
           b->kind == SPALL_BEARING_ANGULAR_CONTACT_BALL;
}

double spall_bearing_gamma(const spall_bearing *b, double alpha)
{
    return b->d * cos(alpha) / b->dm;
}

/* Ball: rho pi D^3 / 6. Roller: rho pi D^2 l / 4 (tapered: D is the mean diameter, so this
 * is the frustum volume to first order in the taper). */
double spall_bearing_element_mass(const spall_bearing *b)
{
    if (b->element_mass > 0.0) return b->element_mass;
    if (spall_bearing_is_ball(b)) return b->element.rho * PI * b->d * b->d * b->d / 6.0;
    return b->element.rho * PI * b->d * b->d * b->length / 4.0;
}

static const struct {
    spall_bearing_kind kind;
    const char *str;   /* human-readable */
    const char *token; /* case-file / CLI token */
} kinds[] = {
    {SPALL_BEARING_DEEP_GROOVE_BALL, "deep-groove ball", "deep-groove-ball"},
    {SPALL_BEARING_ANGULAR_CONTACT_BALL, "angular-contact ball", "angular-contact-ball"},
    {SPALL_BEARING_CYLINDRICAL_ROLLER, "cylindrical roller", "cylindrical-roller"},
    {SPALL_BEARING_TAPERED_ROLLER, "tapered roller", "tapered-roller"},
};
#define NKINDS (sizeof kinds / sizeof kinds[0])

const char *spall_bearing_kind_str(spall_bearing_kind k)
{
    for (size_t i = 0; i < NKINDS; i++)
        if (kinds[i].kind == k) return kinds[i].str;
    return "unknown";
}

spall_status spall_bearing_kind_parse(const char *s, spall_bearing_kind *out)
{
    if (!s || !out) return SPALL_ERROR(SPALL_EINVAL, "bearing kind: NULL argument");
    for (size_t i = 0; i < NKINDS; i++) {
        if (strcasecmp(s, kinds[i].token) == 0 || strcasecmp(s, kinds[i].str) == 0) {
            *out = kinds[i].kind;
            return SPALL_OK;
        }
    }
    return SPALL_ERROR(SPALL_EINVAL,
                       "bearing kind \"%s\" unknown: valid kinds are deep-groove-ball, "
                       "angular-contact-ball, cylindrical-roller, tapered-roller",
                       s);
}

int spall_bearing_describe(const spall_bearing *b, char *buf, size_t len)
{
    return snprintf(buf, len, "%-14s %-21s %dx%-3d D %.4g mm  d_m %.5g mm  alpha %.4g deg  %s",
                    b->name, spall_bearing_kind_str(b->kind), b->rows, b->z, MM(b->d), MM(b->dm),
                    DEG(b->alpha), b->source);
}

static spall_status check_material(const spall_material *m, const char *which)
{
    if (!(m->E > 0.0) || !isfinite(m->E))
        return SPALL_ERROR(SPALL_ERANGE, "bearing %s.E = %g Pa: must be a finite value > 0", which,
                           m->E);
    if (!(m->nu > -1.0 && m->nu < 0.5))
        return SPALL_ERROR(SPALL_ERANGE, "bearing %s.nu = %g: Poisson's ratio must be in (-1, 0.5)",
                           which, m->nu);
    if (!(m->rho > 0.0) || !isfinite(m->rho))
        return SPALL_ERROR(SPALL_ERANGE, "bearing %s.rho = %g kg/m^3: must be a finite value > 0",
                           which, m->rho);
    return SPALL_OK;
}

/* Validation, in this order (the first failure is reported):
 *  1. kind is one of the four; rows is 1 or 2; Z >= 3 (fewer cannot centre a ring).
 *  2. sizes: D > 0, d_m > 0, finite; rollers need l > 0.
 *  3. contact angles: alpha in [0, 90) deg; cylindrical rollers need alpha = 0; tapered
 *     rollers need 0 <= alpha_i < alpha_o < 90 deg and 0 < alpha_f < 90 deg (the flange force
 *     factor c_f = sin(alpha_o - alpha_i)/sin(alpha_i + alpha_f) must be >= 0, Harris & Kotzalas 2006).
 *  4. fit between the races: gamma = D cos(alpha)/d_m < 1 (the inner raceway diameter
 *     d_m - D cos(alpha) must stay positive; for alpha = 0 this is D < d_m).
 *  5. fit around the pitch circle: Z elements of diameter D on a circle of diameter d_m
 *     touch when D/d_m = sin(pi/Z), so D/d_m < sin(pi/Z) (H7018C, inferred from Niu et al. 2014).
 *  6. ball bearings: groove conformities f_i, f_o > 0.5 (a groove radius no larger than the
 *     ball radius cannot seat the ball), and A = (f_i + f_o - 1) D > 0 follows.
 *  7. clearance finite with |clearance| < D; preload >= 0; element_mass >= 0; materials. */
spall_status spall_bearing_validate(const spall_bearing *b)
{
    if (!b) return SPALL_ERROR(SPALL_EINVAL, "bearing: NULL pointer");
    const char *nm = b->name[0] ? b->name : "(unnamed)";
    if ((int)b->kind < 0 || (int)b->kind > 3)
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: kind = %d: must be 0..3 (deep-groove-ball, "
                           "angular-contact-ball, cylindrical-roller, tapered-roller)",
                           nm, (int)b->kind);
    if (b->rows != 1 && b->rows != 2)
        return SPALL_ERROR(SPALL_ERANGE, "bearing %s: rows = %d: must be 1 or 2", nm, b->rows);
    if (b->z < 3)
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: z = %d rolling elements per row: must be >= 3 "
                           "(fewer cannot centre the ring)",
                           nm, b->z);
    if (!(b->d > 0.0) || !isfinite(b->d))
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: element diameter D = %g mm: must be a finite value > 0", nm,
                           MM(b->d));
    if (!(b->dm > 0.0) || !isfinite(b->dm))
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: pitch diameter d_m = %g mm: must be a finite value > 0", nm,
                           MM(b->dm));
    int ball = spall_bearing_is_ball(b);
    if (!ball && (!(b->length > 0.0) || !isfinite(b->length)))
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: roller length l = %g mm: must be a finite value > 0 for a "
                           "%s bearing",
                           nm, MM(b->length), spall_bearing_kind_str(b->kind));
    if (!(b->alpha >= 0.0 && b->alpha < PI / 2))
        return SPALL_ERROR(SPALL_ERANGE,
                           "bearing %s: contact angle alpha = %g deg: must be in [0, 90) deg", nm,
                           DEG(b->alpha));
    if (b->kind == SPALL_BEARING_CYLINDRICAL_ROLLER && b->alpha != 0.0)
        return SPALL_ERROR(SPALL_EGEOM,
                           "bearing %s: contact angle alpha = %g deg: a cylindrical roller bearing "
                           "has alpha = 0 deg",
                           nm, DEG(b->alpha));
    if (b->kind == SPALL_BEARING_TAPERED_ROLLER) {
        if (!(b->alpha > 0.0))
            return SPALL_ERROR(SPALL_EGEOM,
                               "bearing %s: outer-race angle alpha = %g deg: a tapered roller "
                               "bearing needs alpha in (0, 90) deg",
                               nm, DEG(b->alpha));
        if (!(b->alpha_i >= 0.0 && b->alpha_i < b->alpha))
            return SPALL_ERROR(
                SPALL_EGEOM,
                "bearing %s: inner-race angle alpha_i = %g deg: must be in [0, alpha "
                "= %g) deg (cone angle below cup angle)",
                nm, DEG(b->alpha_i), DEG(b->alpha));
        if (!(b->alpha_f > 0.0 && b->alpha_f < PI / 2))
            return SPALL_ERROR(SPALL_EGEOM,
                               "bearing %s: flange angle alpha_f = %g deg: must be in (0, 90) deg",
                               nm, DEG(b->alpha_f));
    }
    double gamma = spall_bearing_gamma(b, b->alpha);
    if (!(gamma < 1.0))
        return SPALL_ERROR(
            SPALL_EGEOM,
            "bearing %s: elements do not fit between the races: D cos(alpha) = %g mm "
            "must be < d_m = %g mm (inner raceway diameter d_m - D cos(alpha) = %g "
            "mm must be > 0)",
            nm, MM(b->d * cos(b->alpha)), MM(b->dm), MM(b->dm - b->d * cos(b->alpha)));
    double lim = sin(PI / b->z);
    if (!(b->d / b->dm < lim)) {
        int zmax = (int)floor(PI / asin(fmin(b->d / b->dm, 1.0)));
        if (zmax >= 2 && sin(PI / zmax) <= b->d / b->dm) zmax--;
        return SPALL_ERROR(
            SPALL_EGEOM,
            "bearing %s: %d elements of D = %g mm do not fit around the pitch circle "
            "d_m = %g mm: need D/d_m < sin(pi/Z) = %.5f, got D/d_m = %.5f (at most "
            "Z = %d fit)",
            nm, b->z, MM(b->d), MM(b->dm), lim, b->d / b->dm, zmax);
    }
    if (ball) {
        if (!(b->fi > 0.5) || !isfinite(b->fi))
            return SPALL_ERROR(
                SPALL_EGEOM,
                "bearing %s: inner groove conformity f_i = %g: must be > 0.5 (groove "
                "radius f_i D = %g mm must exceed the ball radius D/2 = %g mm; "
                "typical 0.515-0.53)",
                nm, b->fi, MM(b->fi * b->d), MM(b->d / 2));
        if (!(b->fo > 0.5) || !isfinite(b->fo))
            return SPALL_ERROR(
                SPALL_EGEOM,
                "bearing %s: outer groove conformity f_o = %g: must be > 0.5 (groove "
                "radius f_o D = %g mm must exceed the ball radius D/2 = %g mm; "
                "typical 0.515-0.53)",
                nm, b->fo, MM(b->fo * b->d), MM(b->d / 2));
    }
    if (!isfinite(b->clearance) || !(fabs(b->clearance) < b->d))
        return SPALL_ERROR(
            SPALL_ERANGE,
            "bearing %s: clearance = %g um: must be finite with |clearance| < D = %g "
            "um (negative = radial interference)",
            nm, b->clearance * 1e6, b->d * 1e6);
    if (!(b->preload >= 0.0) || !isfinite(b->preload))
        return SPALL_ERROR(SPALL_ERANGE, "bearing %s: preload = %g N: must be a finite value >= 0",
                           nm, b->preload);
    if (!(b->element_mass >= 0.0) || !isfinite(b->element_mass))
        return SPALL_ERROR(
            SPALL_ERANGE, "bearing %s: element_mass = %g kg: must be >= 0 (0 = from D and density)",
            nm, b->element_mass);
    spall_status s = check_material(&b->element, "element");
    if (s) return s;
    return check_material(&b->ring, "ring");
}
