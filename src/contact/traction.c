/* spall: lubricant traction curves (the four-parameter form of Niu et al.), a const registry chosen by name. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "spall/traction.h"

/* The registry. The two four-parameter sets are the ones constructed here (docs/models.md)
 * [D, V]: they are NOT Niu's published coefficients (S1 Fig. 12, S3 Fig. 8, not in the seeds).
 *   (a) A = -0.04, B = 5.17833, C = 44.89238, D = 0.04: peak mu = 0.070 at s = 0.030;
 *   (b) A = -0.05, B = 3.45218, C = 28.15602, D = 0.05: peak mu = 0.080 at s = 0.050. */
static const spall_traction_curve curves[] = {
    {"illustrative-a",
     "four-parameter curve, CONSTRUCTED set (a), chosen (not Niu's published values): "
     "peak 0.070 at s = 0.03",
     -0.04, 5.17833, 44.89238, 0.04, 1},
    {"illustrative-b",
     "four-parameter curve, CONSTRUCTED set (b), chosen (not Niu's published values): "
     "peak 0.080 at s = 0.05",
     -0.05, 3.45218, 28.15602, 0.05, 1},
    {"none", "frictionless contact, mu = 0", 0.0, 0.0, 0.0, 0.0, 0},
};

#define N_CURVES (sizeof curves / sizeof curves[0])

size_t spall_traction_count(void)
{
    return N_CURVES;
}

const spall_traction_curve *spall_traction_get(size_t i)
{
    return i < N_CURVES ? &curves[i] : NULL;
}

spall_status spall_traction_find(const char *name, const spall_traction_curve **out)
{
    if (!name || !out) return SPALL_ERROR(SPALL_EINVAL, "traction curve: NULL argument");
    for (size_t i = 0; i < N_CURVES; i++)
        if (strcasecmp(name, curves[i].name) == 0) {
            *out = &curves[i];
            return SPALL_OK;
        }
    char list[256] = "";
    for (size_t i = 0; i < N_CURVES; i++) {
        strncat(list, curves[i].name, sizeof list - strlen(list) - 1);
        if (i + 1 < N_CURVES) strncat(list, ", ", sizeof list - strlen(list) - 1);
    }
    return SPALL_ERROR(SPALL_ENOTFOUND, "traction curve \"%s\" unknown; valid names: %s", name,
                       list);
}

spall_status spall_traction_custom(double a, double b, double c, double d,
                                   spall_traction_curve *out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "traction curve: NULL output");
    if (!isfinite(a) || !isfinite(b) || !isfinite(c) || !isfinite(d))
        return SPALL_ERROR(SPALL_ERANGE, "traction A, B, C, D = %g, %g, %g, %g: must be finite", a,
                           b, c, d);
    if (c < 0.0) return SPALL_ERROR(SPALL_ERANGE, "traction C = %g: must be >= 0 (decay rate)", c);
    out->name = "custom";
    out->doc = "four-parameter curve with user coefficients";
    out->a = a;
    out->b = b;
    out->c = c;
    out->d = d;
    out->constructed = 1;
    return SPALL_OK;
}

/* mu(s) = sign(s) [(A + B|s|) exp(-C|s|) + D]; the odd extension ("apply it
 * with sign(s)|s|") makes the traction oppose sliding in either direction. */
double spall_traction_mu(const spall_traction_curve *t, double s)
{
    if (s == 0.0) return 0.0;
    double as = fabs(s);
    double m = (t->a + t->b * as) * exp(-t->c * as) + t->d;
    return s > 0.0 ? m : -m;
}

/* d/ds of the branch for s > 0: [B - C (A + B s)] exp(-C s); even in s. */
double spall_traction_slope(const spall_traction_curve *t, double s)
{
    double as = fabs(s);
    return (t->b - t->c * (t->a + t->b * as)) * exp(-t->c * as);
}

/* Setting the slope to zero: B = C (A + B s*) -> s* = 1/C - A/B. */
void spall_traction_peak(const spall_traction_curve *t, double *s_peak, double *mu_peak)
{
    double sp = 0.0;
    if (t->b > 0.0 && t->c > 0.0) {
        sp = 1.0 / t->c - t->a / t->b;
        if (sp < 0.0) sp = 0.0;
    }
    if (s_peak) *s_peak = sp;
    if (mu_peak) *mu_peak = sp > 0.0 ? spall_traction_mu(t, sp) : t->a + t->d;
}
