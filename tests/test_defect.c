/* Defect profiles and drop models against test vectors computed here for Zhao et al. 2019 eq. 15
 * and the envelope of Moazen Ahmadi et al. 2015. */
#include <math.h>

#include "check.h"
#include "spall/defect.h"

int main(void)
{
    /* Zhao et al. 2019 eq. 15 and its corrections, computed here: D = 4.76 mm, R_i = 9.369 mm, R_o = 14.131 mm (Delta in mm) */
    const double D = 4.76e-3, Ri = 9.369e-3, Ro = 14.131e-3;
    const double W[3] = {0.5e-3, 1.0e-3, 2.0e-3};
    const double seed[3] = {0.01312, 0.05233, 0.20701}, chord[3] = {0.01317, 0.05311, 0.22028};
    const double outer[3] = {0.01095, 0.04425, 0.18452}, inner[3] = {0.01650, 0.06640, 0.27272};
    const spall_defect_profile *rect = spall_defect_profile_find("rectangular");
    CHECK_TRUE("rectangular profile registered", rect != NULL, NULL);
    for (int k = 0; k < 3; k++) {
        spall_defect_geom g;
        char what[96];
        spall_defect_geom_init(&g, rect, SPALL_DROP_SEED000, W[k], INFINITY, D / 2, Ro, SPALL_SIDE_OUTER);
        snprintf(what, sizeof what, "seed000 drop W=%.1f mm (mm)", W[k] * 1e3);
        CHECK_CLOSE(what, seed[k], spall_defect_drop(&g, W[k] / 2) * 1e3, 5e-4);
        spall_defect_geom_init(&g, rect, SPALL_DROP_CHORD, W[k], INFINITY, D / 2, Ro, SPALL_SIDE_OUTER);
        snprintf(what, sizeof what, "chord drop W=%.1f mm (mm)", W[k] * 1e3);
        CHECK_CLOSE(what, chord[k], spall_defect_drop(&g, W[k] / 2) * 1e3, 5e-4);
        spall_defect_geom_init(&g, rect, SPALL_DROP_CURVATURE, W[k], INFINITY, D / 2, Ro, SPALL_SIDE_OUTER);
        snprintf(what, sizeof what, "outer curvature drop W=%.1f mm (mm)", W[k] * 1e3);
        CHECK_CLOSE(what, outer[k], spall_defect_drop(&g, W[k] / 2) * 1e3, 5e-4);
        spall_defect_geom_init(&g, rect, SPALL_DROP_CURVATURE, W[k], INFINITY, D / 2, Ri, SPALL_SIDE_INNER);
        snprintf(what, sizeof what, "inner curvature drop W=%.1f mm (mm)", W[k] * 1e3);
        CHECK_CLOSE(what, inner[k], spall_defect_drop(&g, W[k] / 2) * 1e3, 5e-4);
    }
    /* depth limit: an element cannot drop deeper than the defect */
    {
        spall_defect_geom g;
        spall_defect_geom_init(&g, rect, SPALL_DROP_SEED000, 2e-3, 0.05e-3, D / 2, Ro, SPALL_SIDE_OUTER);
        CHECK_CLOSE("seed000 drop limited by depth 0.05 mm (mm)", 0.05, spall_defect_drop(&g, 1e-3) * 1e3, 1e-12);
        CHECK_CLOSE_ABS("no drop outside the window", 0.0, spall_defect_drop(&g, 2.1e-3), 0.0);
    }
    /* envelope after Moazen Ahmadi et al. 2015, computed here: r = 2.38 mm, L = 1 mm, values in um */
    const double sc[7] = {0, 0.1e-3, 0.25e-3, 0.5e-3, 0.75e-3, 0.9e-3, 1.0e-3};
    struct { const char *profile; double H; double v[7]; } rows[] = {
        {"rectangular", 0.10e-3, {0, 2.102, 13.167, 53.114, 13.167, 2.102, 0}},
        {"triangular", 0.10e-3, {0, 2.102, 13.167, 52.867, 13.167, 2.102, 0}},
        {"rectangular", 0.02e-3, {0, 2.102, 13.167, 20.000, 13.167, 2.102, 0}},
        {"triangular", 0.02e-3, {0, 2.097, 8.097, 18.097, 8.097, 2.097, 0}},
        {"parabolic", 0.02e-3, {0, 2.102, 11.930, 20.000, 11.930, 2.102, 0}},
        {"half-sine", 0.02e-3, {0, 2.102, 10.896, 20.000, 10.896, 2.102, 0}},
    };
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        spall_defect_geom g;
        const spall_defect_profile *p = spall_defect_profile_find(rows[r].profile);
        spall_status st = spall_defect_geom_init(&g, p, SPALL_DROP_FINITE, 1e-3, rows[r].H, 2.38e-3, Ro, SPALL_SIDE_OUTER);
        CHECK_INT("finite-size init", SPALL_OK, st);
        for (int k = 0; k < 7; k++) {
            char what[128];
            snprintf(what, sizeof what, "finite-size %s H=%.2f mm at s=%.2f mm (um)", rows[r].profile,
                     rows[r].H * 1e3, sc[k] * 1e3);
            CHECK_CLOSE_ABS(what, rows[r].v[k], spall_defect_drop(&g, sc[k]) * 1e6, 1.5e-3);
        }
    }
    /* errors */
    {
        spall_defect_geom g;
        CHECK_INT("negative width rejected", SPALL_ERANGE,
                  spall_defect_geom_init(&g, rect, SPALL_DROP_SEED000, -1e-3, INFINITY, D / 2, Ro, SPALL_SIDE_OUTER));
        CHECK_CONTAINS("message names the width", spall_last_error(), "width");
        CHECK_INT("finite-size defect wider than the ball rejected", SPALL_EGEOM,
                  spall_defect_geom_init(&g, rect, SPALL_DROP_FINITE, 5e-3, INFINITY, D / 2, Ro, SPALL_SIDE_OUTER));
        CHECK_TRUE("unknown profile rejected", spall_defect_profile_find("square") == NULL, spall_last_error());
        CHECK_CONTAINS("message lists valid profiles", spall_last_error(), "half-sine");
    }
    return check_summary();
}
