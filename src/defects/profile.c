/* spall: defect depth profiles, a registry of shapes p(xi) on [0, 1] (Moazen Ahmadi et al. 2015).
 * rectangular: seed 000 eq. (15); triangular, parabolic, half-sine: seed 000 Appendix A
 * and Moazen Ahmadi et al. 2015. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "spall/defect.h"

static double shape_rect(double xi)
{
    return (xi >= 0.0 && xi <= 1.0) ? 1.0 : 0.0;
}

static double shape_tri(double xi)
{
    return (xi >= 0.0 && xi <= 1.0) ? 1.0 - fabs(2.0 * xi - 1.0) : 0.0;
}

static double shape_parab(double xi)
{
    return (xi >= 0.0 && xi <= 1.0) ? 4.0 * xi * (1.0 - xi) : 0.0;
}

static double shape_halfsine(double xi)
{
    return (xi >= 0.0 && xi <= 1.0) ? sin(M_PI * xi) : 0.0;
}

static const spall_defect_profile profiles[] = {
    {"rectangular", "flat bottom of depth H with vertical edges (seed 000 eq. 15)", shape_rect},
    {"triangular", "V-shaped: h = H (1 - |2 xi - 1|)", shape_tri},
    {"parabolic", "h = 4 H xi (1 - xi)", shape_parab},
    {"half-sine", "h = H sin(pi xi)", shape_halfsine},
};

#define N_PROFILES (sizeof profiles / sizeof profiles[0])

size_t spall_defect_profile_count(void)
{
    return N_PROFILES;
}

const spall_defect_profile *spall_defect_profile_get(size_t i)
{
    return i < N_PROFILES ? &profiles[i] : NULL;
}

const spall_defect_profile *spall_defect_profile_find(const char *name)
{
    char list[256] = "";
    for (size_t i = 0; i < N_PROFILES; i++) {
        if (name && strcmp(name, profiles[i].name) == 0) return &profiles[i];
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, profiles[i].name, sizeof list - strlen(list) - 1);
    }
    SPALL_ERROR(SPALL_ENOTFOUND, "unknown defect profile '%s'; valid profiles: %s",
                name ? name : "(null)", list);
    return NULL;
}
