/* spall: pure-rolling characteristic frequencies (Harris & Kotzalas
 * 2006, ch. 8). */
#include "spall/kinematics.h"

#include <math.h>

#define PI 3.14159265358979323846

/* Steps (both rings may rotate; pure rolling, no slip):
 *   gamma = D cos(alpha) / d_m
 *   FTF   = [f_i (1 - gamma) + f_o (1 + gamma)] / 2
 *   BPFO  = Z |FTF - f_o|,  BPFI = Z |f_i - FTF|
 *   BSF   = (d_m / 2D)(1 - gamma^2) |f_i - f_o|,  2 BSF
 * For a fixed outer ring these reduce to the textbook forms (Harris & Kotzalas 2006 ch. 8). Z is per row. */
spall_status spall_kinematics(const spall_bearing *b, double f_inner, double f_outer, double alpha,
                              spall_freqs *out)
{
    if (!b || !out) return SPALL_ERROR(SPALL_EINVAL, "kinematics: NULL argument");
    if (!(b->d > 0.0) || !(b->dm > 0.0) || b->z < 1)
        return SPALL_ERROR(SPALL_ERANGE,
                           "kinematics: bearing %s has D = %g m, d_m = %g m, Z = %d: need D > 0, "
                           "d_m > 0, Z >= 1",
                           b->name, b->d, b->dm, b->z);
    if (!isfinite(f_inner) || !isfinite(f_outer))
        return SPALL_ERROR(SPALL_ERANGE,
                           "kinematics: ring speeds f_i = %g Hz, f_o = %g Hz must be finite",
                           f_inner, f_outer);
    if (!(alpha >= 0.0 && alpha < PI / 2))
        return SPALL_ERROR(SPALL_ERANGE, "kinematics: contact angle %g deg: must be in [0, 90) deg",
                           alpha * 180.0 / PI);
    double g = b->d * cos(alpha) / b->dm;
    if (!(g < 1.0))
        return SPALL_ERROR(SPALL_EGEOM, "kinematics: D cos(alpha)/d_m = %g: must be < 1", g);
    double ftf = 0.5 * (f_inner * (1.0 - g) + f_outer * (1.0 + g));
    out->shaft = f_inner;
    out->outer = f_outer;
    out->ftf = ftf;
    out->bpfo = b->z * fabs(ftf - f_outer);
    out->bpfi = b->z * fabs(f_inner - ftf);
    out->bsf = b->dm / (2.0 * b->d) * (1.0 - g * g) * fabs(f_inner - f_outer);
    out->bsf2 = 2.0 * out->bsf;
    return SPALL_OK;
}

/* Railway form: f_s = v / (2 pi r); inner ring turns with the axle, outer ring (axle box)
 * fixed; nominal contact angle b->alpha (for a tapered roller bearing the outer-race angle,
 * which reproduces seed S2 (Ma et al. 2022) Table 2). */
spall_status spall_kinematics_railway(const spall_bearing *b, double v, double r, spall_freqs *out)
{
    if (!(r > 0.0) || !isfinite(r))
        return SPALL_ERROR(SPALL_ERANGE, "railway kinematics: wheel radius r = %g m: must be > 0",
                           r);
    if (!isfinite(v))
        return SPALL_ERROR(SPALL_ERANGE,
                           "railway kinematics: train speed v = %g m/s: must be finite", v);
    if (!b) return SPALL_ERROR(SPALL_EINVAL, "railway kinematics: NULL bearing");
    return spall_kinematics(b, fabs(v) / (2.0 * PI * r), 0.0, b->alpha, out);
}
