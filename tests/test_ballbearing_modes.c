/* Resonances of the seed-003 ball-bearing model (spall_ballbearing_resonances) against seed
 * S3 (Niu et al. 2014) Tables 2 and 3, F_r = 1000 N:
 *   Table 3 (F_a = 5000 N): f_el = 380.4, 593.1, 1038 Hz; f_eh = 5619, 5636, 5698 Hz for
 *           k_p = 5e6, 15e6, 5e7 N/m;
 *   Table 2 (k_p = 15e6 N/m): f_el = 594.5, 593.7, 593.1 Hz; f_eh = 5328, 5488, 5636 Hz for
 *           F_a = 3000, 4000, 5000 N.
 * The pedestal mass (0.605 kg) and damping (1750 N s/m) are not in the seed: they were
 * FITTED to Table 3's f_el at 5e6 and 5e7 N/m (inner ring 0.5 kg chosen, H7018C geometry
 * standing in for the missing Table 1 bearing, 9000 rpm chosen). Those two points are
 * therefore checked to 1 % (the fit); f_el at 15e6 N/m and the whole of Table 2 are
 * predictions, checked to 5 % (the unknown Table 1 bearing and speed, and the resolution of
 * the seed's spectra). f_eh is 50 % above the seed's because our H7018C contacts are
 * stiffer than those of the unknown Table 1 bearing; only its trends are checked: it rises
 * with the axial load (contacts stiffen) and barely with k_p (seed: +1.4 % from 5e6 to
 * 5e7 N/m). Closed form: for the pedestal mode, which is nearly one degree of freedom, the
 * acceleration peak sits at omega_n / sqrt(1 - 2 zeta^2) and the damped natural frequency
 * at omega_n sqrt(1 - zeta^2). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "spall/ballbearing.h"

#define PI 3.14159265358979323846

static spall_bb_resonances run(double kp, double fa)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.omega_s = 9000.0 * 2.0 * PI / 60.0; /* chosen: examples/seed003_fel.ini */
    p.fr = 1000.0;
    p.fa = fa;
    p.ped_kx = p.ped_ky = kp;
    p.cage = 1;
    spall_bb_resonances r = {NAN, NAN, NAN, NAN, NAN};
    CHECK_INT("resonances", SPALL_OK, spall_ballbearing_resonances(&p, &r));
    printf("k_p %.3g N/m, F_a %.0f N: f_el %.2f Hz (modal %.2f Hz, zeta %.3f), f_eh %.1f Hz "
           "(modal %.1f Hz)\n",
           kp, fa, r.f_el, r.f_el_modal, r.zeta_el, r.f_eh, r.f_eh_modal);
    char key[48];
    snprintf(key, sizeof key, "fa%.0f.kp%.0f.f_el", fa, kp / 1e6);
    CHECK_VALUE(key, r.f_el, "Hz");
    snprintf(key, sizeof key, "fa%.0f.kp%.0f.f_el_modal", fa, kp / 1e6);
    CHECK_VALUE(key, r.f_el_modal, "Hz");
    snprintf(key, sizeof key, "fa%.0f.kp%.0f.zeta_el", fa, kp / 1e6);
    CHECK_VALUE(key, r.zeta_el, "");
    snprintf(key, sizeof key, "fa%.0f.kp%.0f.f_eh", fa, kp / 1e6);
    CHECK_VALUE(key, r.f_eh, "Hz");
    snprintf(key, sizeof key, "fa%.0f.kp%.0f.f_eh_modal", fa, kp / 1e6);
    CHECK_VALUE(key, r.f_eh_modal, "Hz");
    return r;
}

int main(void)
{
    /* Table 3 */
    const double kp[3] = {5e6, 15e6, 5e7}, sel3[3] = {380.4, 593.1, 1038.0},
                 seh3[3] = {5619.0, 5636.0, 5698.0};
    spall_bb_resonances r3[3];
    for (int k = 0; k < 3; k++) {
        r3[k] = run(kp[k], 5000.0);
        char what[96];
        snprintf(what, sizeof what, "Table 3 f_el at k_p = %.3g N/m (%s)", kp[k],
                 k == 1 ? "prediction" : "fitted point");
        CHECK_CLOSE(what, sel3[k], r3[k].f_el, k == 1 ? 0.05 : 0.01);
        printf("info: Table 3 f_eh at k_p = %.3g N/m: seed %.0f Hz, ours %.0f Hz (%+.0f %%)\n",
               kp[k], seh3[k], r3[k].f_eh, 100.0 * (r3[k].f_eh / seh3[k] - 1.0));
        /* the closed-form SDOF relation between the FRF peak and the damped frequency */
        double z = r3[k].zeta_el;
        double pred = r3[k].f_el_modal / (sqrt(1.0 - z * z) * sqrt(1.0 - 2.0 * z * z));
        snprintf(what, sizeof what, "f_el peak = f_modal / (sqrt(1-z^2) sqrt(1-2z^2)), k_p %.3g",
                 kp[k]);
        CHECK_CLOSE(what, pred, r3[k].f_el, 0.03);
    }
    /* seed: f_el ratios 1.559 and 1.750, well below sqrt(3) and sqrt(10/3) */
    CHECK_CLOSE("Table 3 f_el(15e6)/f_el(5e6)", 593.1 / 380.4, r3[1].f_el / r3[0].f_el, 0.05);
    CHECK_CLOSE("Table 3 f_el(5e7)/f_el(15e6)", 1038.0 / 593.1, r3[2].f_el / r3[1].f_el, 0.05);
    CHECK_TRUE("Table 3 f_eh barely moves with k_p (seed +1.4 % from 5e6 to 5e7; < 5 %)",
               fabs(r3[2].f_eh / r3[0].f_eh - 1.0) < 0.05, NULL);
    /* Table 2 */
    const double fa[3] = {3000.0, 4000.0, 5000.0}, sel2[3] = {594.5, 593.7, 593.1},
                 seh2[3] = {5328.0, 5488.0, 5636.0};
    spall_bb_resonances r2[3];
    for (int k = 0; k < 3; k++) {
        r2[k] = k == 2 ? r3[1] : run(15e6, fa[k]);
        char what[96];
        snprintf(what, sizeof what, "Table 2 f_el at F_a = %.0f N (prediction)", fa[k]);
        CHECK_CLOSE(what, sel2[k], r2[k].f_el, 0.05);
        printf("info: Table 2 f_eh at F_a = %.0f N: seed %.0f Hz, ours %.0f Hz (%+.0f %%)\n", fa[k],
               seh2[k], r2[k].f_eh, 100.0 * (r2[k].f_eh / seh2[k] - 1.0));
    }
    CHECK_TRUE("Table 2 f_eh rises with F_a (contacts stiffen; seed +5.8 % from 3 to 5 kN)",
               r2[0].f_eh < r2[1].f_eh && r2[1].f_eh < r2[2].f_eh, NULL);
    printf("info: Table 2 f_eh rise 3 -> 5 kN: seed %+.1f %%, ours %+.1f %%\n",
           100.0 * (5636.0 / 5328.0 - 1.0), 100.0 * (r2[2].f_eh / r2[0].f_eh - 1.0));
    spall_bb_resonances dummy;
    CHECK_INT("NULL parameters refused", SPALL_EINVAL, spall_ballbearing_resonances(NULL, &dummy));
    return check_summary();
}
