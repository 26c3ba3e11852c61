/* spall: line contact of rollers: Palmgren's law and the seed S2 tapered-row constant
 * (Palmgren 1959; Harris & Kotzalas 2006 ch. 6; Ma et al. 2022). */
#include <math.h>

#include "spall/contact.h"

#define PI 3.14159265358979323846

/* Q = K delta^(10/9) with delta_mm = C Q^0.9 / l_mm^0.8 inverted:
 * K = C^(-10/9) l_mm^(8/9) N/mm^(10/9), times 1000^(10/9) for N/m^(10/9) (Palmgren 1959). */
double spall_palmgren_k(double length)
{
    return pow(SPALL_PALMGREN_C, -10.0 / 9.0) * pow(1e3 * length, 8.0 / 9.0) * pow(1e3, 10.0 / 9.0);
}

double spall_palmgren_deflection(double q, double length)
{
    return 1e-3 * SPALL_PALMGREN_C * pow(q, 0.9) / pow(1e3 * length, 0.8);
}

/* Roller force balance (Harris & Kotzalas 2006; Ma et al. 2022): outer-race force Q_o at alpha_o, inner
 * Q_i at alpha_i, flange Q_f at alpha_f:
 *   c_i = sin(alpha_o + alpha_f)/sin(alpha_i + alpha_f),
 *   c_f = sin(alpha_o - alpha_i)/sin(alpha_i + alpha_f)   (seed S2 prints alpha_o - alpha_f:
 *         a misprint that makes the flange force negative; corrected here),
 *   delta_n = delta_o + delta_i cos(alpha_o - alpha_i)
 *           = C [1 + c_i^0.9 cos(alpha_o - alpha_i)] Q_o^0.9 / l^0.8,
 *   K_ne = {C [1 + c_i^0.9 cos(alpha_o - alpha_i)] / l^0.8}^(-10/9) (mm, N), then to SI. */
spall_status spall_trb_row_constant(double alpha_o, double alpha_i, double alpha_f, double length,
                                    spall_trb_row *out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "trb row: NULL output");
    if (!(length > 0.0) || !isfinite(length))
        return SPALL_ERROR(SPALL_ERANGE, "trb row: roller length l = %g mm: must be > 0",
                           length * 1e3);
    if (!(alpha_o > 0.0 && alpha_o < PI / 2) || !(alpha_i >= 0.0 && alpha_i < alpha_o) ||
        !(alpha_f > 0.0 && alpha_f < PI / 2))
        return SPALL_ERROR(SPALL_EGEOM,
                           "trb row: angles alpha_o = %g, alpha_i = %g, alpha_f = %g deg: need "
                           "0 <= alpha_i < alpha_o < 90 and 0 < alpha_f < 90 deg",
                           alpha_o * 180 / PI, alpha_i * 180 / PI, alpha_f * 180 / PI);
    double s = sin(alpha_i + alpha_f);
    out->c_i = sin(alpha_o + alpha_f) / s;
    out->c_f = sin(alpha_o - alpha_i) / s;
    double c = SPALL_PALMGREN_C * (1.0 + pow(out->c_i, 0.9) * cos(alpha_o - alpha_i)) /
               pow(1e3 * length, 0.8);
    out->k_ne = pow(c, -10.0 / 9.0) * pow(1e3, 10.0 / 9.0);
    return SPALL_OK;
}
