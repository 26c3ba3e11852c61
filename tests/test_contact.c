/* Hertz point contact, Palmgren line contact and the seed S2 TRB row constant against the
 * worked examples of Harris & Kotzalas 2006 (bearing 209), Zhao et al. 2019 (6002), Palmgren 1959
 * and Ma et al. 2022 (TRB row), as computed here (4 significant
 * digits unless stated), plus an independent AGM evaluation of the elliptic integrals. */
#include <math.h>

#include "check.h"
#include "spall/contact.h"

#define PI 3.14159265358979323846
/* "to 4 significant digits": the worked examples print 4-6 digits, so 1e-4 relative (about one unit in
 * the 4th digit); values that start with a small leading digit use an absolute unit instead. */
#define R4 1e-4

/* Independent complete elliptic integrals by the arithmetic-geometric mean (Harris & Kotzalas 2006 ch. 6). */
static void agm_ke(double m, double *K, double *E)
{
    double a = 1.0, b = sqrt(1.0 - m), c = sqrt(m), s = 0.5 * c * c, p = 0.5;
    for (int i = 0; i < 60 && fabs(c) > 1e-17; i++) {
        double an = 0.5 * (a + b), bn = sqrt(a * b);
        c = 0.5 * (a - b);
        a = an;
        b = bn;
        p *= 2.0;
        s += p * c * c;
    }
    *K = PI / (2.0 * a);
    *E = *K * (1.0 - s);
}

static spall_bearing harris209(void)
{
    spall_bearing b;
    spall_status s = spall_catalogue_find("harris-209", &b);
    CHECK_INT("catalogue has harris-209", SPALL_OK, s);
    return b;
}

static void test_elliptic(void)
{
    /* Harris's 209 example (Harris & Kotzalas 2006), computed here [V]: kappa = 9.2849 -> K = 3.622313, E = 1.018129;
     * kappa = 7.2951 -> K = 3.384758, E = 1.027151 */
    double K, E;
    double kap[2] = {9.2849, 7.2951}, eK[2] = {3.622313, 3.384758}, eE[2] = {1.018129, 1.027151};
    for (int i = 0; i < 2; i++) {
        spall_ellint_ke(1.0 - 1.0 / (kap[i] * kap[i]), &K, &E);
        CHECK_CLOSE("K(m) vs Harris & Kotzalas 2006 ch. 6", eK[i], K, 2e-6);
        CHECK_CLOSE("E(m) vs Harris & Kotzalas 2006 ch. 6", eE[i], E, 2e-6);
    }
    /* GSL vs our own AGM at several parameters, m in [0, 0.999] */
    double ms[5] = {0.0, 0.1385, 0.5, 0.9, 0.9989};
    for (int i = 0; i < 5; i++) {
        double Ka, Ea;
        agm_ke(ms[i], &Ka, &Ea);
        spall_ellint_ke(ms[i], &K, &E);
        CHECK_CLOSE("GSL K(m) vs AGM", Ka, K, 1e-13);
        CHECK_CLOSE("GSL E(m) vs AGM", Ea, E, 1e-13);
    }
    CHECK_INT("m = 1 rejected", SPALL_ERANGE, spall_ellint_ke(1.0, &K, &E));
    /* kappa from F: round trip with the AGM at kappa = 5.385 */
    double k0 = 5.385, Ka, Ea, kap_got;
    agm_ke(1.0 - 1.0 / (k0 * k0), &Ka, &Ea);
    double F = ((k0 * k0 + 1) * Ea - 2 * Ka) / ((k0 * k0 - 1) * Ea);
    spall_hertz_kappa(F, &kap_got);
    CHECK_CLOSE("kappa(F(5.385)) round trip", k0, kap_got, 1e-11);
}

static void test_harris209(void)
{
    spall_bearing b = harris209();
    spall_contact_stiffness s;
    CHECK_INT("hertz on harris-209", SPALL_OK,
              spall_contact_stiffness_compute(&b, "hertz", 0.0, &s));
    /* Harris's 209 example, Harris & Kotzalas 2006 */
    CHECK_CLOSE("gamma", 0.19538, s.inner.gamma, R4);
    CHECK_CLOSE("Sum_rho_i (1/m)", 201.778, s.inner.sum_rho, 1e-5);
    CHECK_CLOSE("F_i", 0.939964, s.inner.f_rho, 1e-5);
    CHECK_CLOSE("Sum_rho_o (1/m)", 137.797, s.outer.sum_rho, 1e-5);
    CHECK_CLOSE("F_o", 0.912089, s.outer.f_rho, 1e-5);
    CHECK_CLOSE("R_x inner (mm)", 5.1093, s.inner.rx * 1e3, R4);
    CHECK_CLOSE("R_x outer (mm)", 7.5907, s.outer.rx * 1e3, R4);
    CHECK_CLOSE("R_y (mm)", 165.10, s.inner.ry * 1e3, R4);
    CHECK_CLOSE("1/R_x + 1/R_y = Sum_rho (inner)", s.inner.sum_rho, 1 / s.inner.rx + 1 / s.inner.ry,
                1e-12);
    CHECK_CLOSE("kappa_i", 9.2849, s.inner.kappa, R4);
    CHECK_CLOSE("kappa_o", 7.2951, s.outer.kappa, R4);
    CHECK_CLOSE("K(m)_i", 3.62232, s.inner.ell_k, R4);
    CHECK_CLOSE("E(m)_i", 1.01813, s.inner.ell_e, R4);
    CHECK_CLOSE("K(m)_o", 3.38476, s.outer.ell_k, R4);
    CHECK_CLOSE("E(m)_o", 1.02715, s.outer.ell_e, R4);
    CHECK_CLOSE("delta*_i", 0.60319, s.inner.delta_star, R4);
    CHECK_CLOSE("a*_i", 3.8231, s.inner.a_star, R4);
    CHECK_CLOSE("b*_i", 0.4118, s.inner.b_star, 2e-4);
    CHECK_CLOSE("delta*_o", 0.66001, s.outer.delta_star, R4);
    CHECK_CLOSE("a*_o", 3.2648, s.outer.a_star, R4);
    CHECK_CLOSE("b*_o", 0.4475, s.outer.b_star, 2e-4);
    CHECK_CLOSE("E* (Pa)", 1.14011e11, s.e_star, R4);
    CHECK_CLOSE("K_i (N/m^1.5)", 3.23061e10, s.k_i, R4);
    CHECK_CLOSE("K_o (N/m^1.5)", 3.41552e10, s.k_o, R4);
    CHECK_CLOSE("K (N/m^1.5)", 1.17412e10, s.k, R4);
    CHECK_VALUE("h209.k", s.k, "N/m^1.5");
    CHECK_CLOSE("K (N/mm^1.5)", 3.7128e5, s.k / pow(1000.0, 1.5), R4);
    CHECK_CLOSE("n", 1.5, s.n, 0.0);

    spall_contact_load L;
    CHECK_INT("load 1000 N", SPALL_OK, spall_contact_stiffness_load(&s, 1000.0, &L));
    CHECK_VALUE("h209.a_i", L.inner.a * 1e3, "mm");
    CHECK_VALUE("h209.pmax_i", L.inner.p_max * 1e-9, "GPa");
    CHECK_VALUE("h209.delta_i", L.inner.delta * 1e6, "um");
    CHECK_VALUE("h209.delta", L.delta * 1e6, "um");
    CHECK_CLOSE("a_i at 1000 N (mm)", 1.5388, L.inner.a * 1e3, R4);
    CHECK_CLOSE("b_i at 1000 N (mm)", 0.1657, L.inner.b * 1e3, 2e-4);
    CHECK_CLOSE("p_max,i at 1000 N (GPa)", 1.872, L.inner.p_max * 1e-9, 3e-4);
    CHECK_CLOSE("delta_i at 1000 N (um)", 9.859, L.inner.delta * 1e6, R4);
    CHECK_CLOSE("a_o at 1000 N (mm)", 1.4922, L.outer.a * 1e3, R4);
    CHECK_CLOSE_ABS("b_o at 1000 N (mm)", 0.2045, L.outer.b * 1e3, 1e-4);
    CHECK_CLOSE("p_max,o at 1000 N (GPa)", 1.564, L.outer.p_max * 1e-9, 3e-4);
    CHECK_CLOSE("delta_o at 1000 N (um)", 9.499, L.outer.delta * 1e6, R4);
    CHECK_CLOSE("total approach at 1000 N (um)", 19.358, L.delta * 1e6, R4);
    /* consistency: the same load from the power law, Q = K_i delta_i^1.5 (exact identity) */
    CHECK_CLOSE("K_i delta_i^1.5 = Q", 1000.0, s.k_i * pow(L.inner.delta, 1.5), 1e-12);
    CHECK_CLOSE("K delta^1.5 = Q", 1000.0, s.k * pow(L.delta, 1.5), 1e-12);

    /* Brewe & Hamrock 1977; Hamrock & Brewe 1983: closed forms; kappa values and combined K +1.1 % / +0.5 % */
    spall_contact_stiffness h83, b77;
    spall_contact_stiffness_compute(&b, "hamrock-brewe-1983", 0.0, &h83);
    spall_contact_stiffness_compute(&b, "brewe-hamrock-1977", 0.0, &b77);
    CHECK_CLOSE("kappa_i BH77", 9.4286, b77.inner.kappa, R4);
    CHECK_CLOSE("kappa_o BH77", 7.3300, b77.outer.kappa, R4);
    CHECK_CLOSE("kappa_i HB83", 9.1391, h83.inner.kappa, R4);
    CHECK_CLOSE("kappa_o HB83", 7.1033, h83.outer.kappa, R4);
    CHECK_VALUE("h209.bh77_dk", 100.0 * (b77.k / s.k - 1.0), "%");
    CHECK_VALUE("h209.hb83_dk", 100.0 * (h83.k / s.k - 1.0), "%");
    CHECK_CLOSE("BH77 K / exact K - 1 (about +1.1 %)", 0.011, b77.k / s.k - 1.0, 0.1);
    CHECK_CLOSE("HB83 K / exact K - 1 (about +0.5 %)", 0.005, h83.k / s.k - 1.0, 0.2);
}

static void test_6002(void)
{
    /* Zhao et al. 2019 Table 1, derived here: f = 0.52, E = 208 GPa: K = 7.206e9 (K_i = 1.9806e10, K_o = 2.0985e10,
     * kappa_i = 9.336, kappa_o = 7.268); f = 0.5213 gives the seed's 7.055e9 */
    spall_bearing b;
    CHECK_INT("catalogue has 6002", SPALL_OK, spall_catalogue_find("6002", &b));
    spall_contact_stiffness s;
    spall_contact_stiffness_compute(&b, NULL, 0.0, &s);
    CHECK_CONTAINS("default law for a ball bearing", s.law, "hertz");
    CHECK_CLOSE("6002 K (f = 0.52)", 7.206e9, s.k, 1e-4);
    CHECK_VALUE("s6002.k", s.k, "N/m^1.5");
    CHECK_CLOSE("6002 K_i", 1.9806e10, s.k_i, R4);
    CHECK_CLOSE("6002 K_o", 2.0985e10, s.k_o, R4);
    CHECK_CLOSE("6002 kappa_i", 9.336, s.inner.kappa, 1e-4);
    CHECK_CLOSE("6002 kappa_o", 7.268, s.outer.kappa, 1e-4);
    CHECK_CLOSE("6002 delta*_i", 0.6019, s.inner.delta_star, 1e-4);
    CHECK_CLOSE("6002 delta*_o", 0.6609, s.outer.delta_star, 1e-4);
    /* f = 0.5213 is rounded to 4 digits and dK/df is about -9.2e10 per unit f, so K(0.5213) is
     * 7.055e9 only to about 7e-4; the sharper check solves K(f) = 7.055e9 for f (bisection) and
     * asks that f round to 0.5213. */
    b.fi = b.fo = 0.5213;
    spall_contact_stiffness_compute(&b, "hertz", 0.0, &s);
    CHECK_CLOSE("6002 K (f = 0.5213) = seed S0 Table 1", 7.055e9, s.k, 1e-3);
    CHECK_VALUE("s6002.k_5213", s.k, "N/m^1.5");
    double flo = 0.52, fhi = 0.523;
    for (int it = 0; it < 60; it++) {
        b.fi = b.fo = 0.5 * (flo + fhi);
        spall_contact_stiffness_compute(&b, "hertz", 0.0, &s);
        if (s.k > 7.055e9)
            flo = b.fi;
        else
            fhi = b.fi;
    }
    CHECK_VALUE("s6002.f_seed", 0.5 * (flo + fhi), "");
    CHECK_CLOSE_ABS("conformity giving K = 7.055e9 rounds to 0.5213", 0.5213, 0.5 * (flo + fhi),
                    5e-5);
    /* contact size at the seed load 6 N, f = 0.52 (Zhao et al. 2019 Table 1, derived here) */
    b.fi = b.fo = 0.52;
    spall_contact_stiffness_compute(&b, "hertz", 0.0, &s);
    spall_contact_load L;
    spall_contact_stiffness_load(&s, 6.0, &L);
    CHECK_CLOSE("6002 a_i at 6 N (mm)", 0.2016, L.inner.a * 1e3, 3e-4);
    CHECK_CLOSE("6002 b_i at 6 N (mm)", 0.0216, L.inner.b * 1e3, 3e-3);
    CHECK_CLOSE("6002 p_max,i at 6 N (GPa)", 0.658, L.inner.p_max * 1e-9, 1e-3);
    CHECK_CLOSE("6002 p_max,o at 6 N (GPa)", 0.546, L.outer.p_max * 1e-9, 1e-3);
}

static void test_line(void)
{
    /* Palmgren 1959: l = 10 mm, Q = 1000 N -> 3.050 um; K_l = 8.0593e4 l^(8/9) N/mm^(10/9);
     * two contacts in series 3.7310e4 l^(8/9) */
    CHECK_VALUE("line.palmgren_delta", spall_palmgren_deflection(1000.0, 10e-3) * 1e6, "um");
    CHECK_CLOSE("Palmgren delta (um)", 3.050, spall_palmgren_deflection(1000.0, 10e-3) * 1e6, 2e-4);
    double kl = spall_palmgren_k(10e-3) / pow(1000.0, 10.0 / 9.0);
    CHECK_CLOSE("Palmgren K_l / l^(8/9) (N/mm^(10/9))", 8.0593e4, kl / pow(10.0, 8.0 / 9.0), R4);
    CHECK_CLOSE("K_l delta^(10/9) = Q", 1000.0,
                spall_palmgren_k(10e-3) * pow(spall_palmgren_deflection(1000.0, 10e-3), 10.0 / 9.0),
                1e-12);
    CHECK_CLOSE_ABS("mm -> m factor 1000^(10/9)", 2154.43, pow(1000.0, 10.0 / 9.0), 0.005);

    /* Ma et al. 2022, flange factor after Harris & Kotzalas 2006: S2 TRB row */
    spall_trb_row row;
    spall_trb_row_constant(10.0 * PI / 180, 7.5 * PI / 180, 14.0 * PI / 180, 45e-3, &row);
    CHECK_CLOSE("TRB c_i", 1.10978, row.c_i, R4);
    CHECK_CLOSE("TRB c_f (corrected, +0.119)", 0.119, row.c_f, 5e-3);
    CHECK_CLOSE("TRB K_ne (N/mm^(10/9))", 1.04336e6, row.k_ne / pow(1000.0, 10.0 / 9.0), R4);
    CHECK_CLOSE("TRB K_ne (N/m^(10/9))", 2.24785e9, row.k_ne, R4);
    CHECK_VALUE("line.trb_kne", row.k_ne, "N/m^(10/9)");

    spall_bearing b;
    CHECK_INT("catalogue has s2-trb", SPALL_OK, spall_catalogue_find("s2-trb", &b));
    spall_contact_stiffness s;
    CHECK_INT("trb-row on s2-trb", SPALL_OK,
              spall_contact_stiffness_compute(&b, NULL, b.alpha, &s));
    CHECK_CONTAINS("default law for a TRB", s.law, "trb-row");
    CHECK_CLOSE("bearing K_ne (N/m^(10/9))", 2.24785e9, s.k, R4);
    spall_contact_load L;
    spall_contact_stiffness_load(&s, 10e3, &L);
    CHECK_VALUE("line.trb_delta_10kn", L.delta * 1e6, "um");
    CHECK_CLOSE_ABS("TRB delta_n at Q_o = 10 kN (um)", 15.25, L.delta * 1e6, 0.005);
    CHECK_CLOSE("TRB K_ne delta_n^(10/9) = Q_o", 10e3, s.k * pow(L.delta, 10.0 / 9.0), 1e-12);
    /* Palmgren law on the TRB: two identical contacts, K = K_l 2^(-10/9) */
    spall_contact_stiffness p;
    spall_contact_stiffness_compute(&b, "palmgren", b.alpha, &p);
    CHECK_CLOSE("palmgren series K = 3.7310e4 l^(8/9) N/mm^(10/9)", 3.7310e4 * pow(45.0, 8.0 / 9.0),
                p.k / pow(1000.0, 10.0 / 9.0), R4);
}

static void test_registry(void)
{
    const spall_contact_law *l = NULL;
    CHECK_INT("five laws registered", 5, (long)spall_contact_law_count());
    const char *names[5] = {"hertz", "hamrock-brewe-1983", "brewe-hamrock-1977", "palmgren",
                            "trb-row"};
    for (int i = 0; i < 5; i++) {
        CHECK_INT(names[i], SPALL_OK, spall_contact_law_find(names[i], &l));
        CHECK_CONTAINS("law name", l->name, names[i]);
    }
    CHECK_INT("unknown law", SPALL_ENOTFOUND, spall_contact_law_find("hertzz", &l));
    CHECK_CONTAINS("unknown law lists the valid names", spall_last_error(),
                   "hertz, hamrock-brewe-1983");
    spall_bearing b = harris209();
    spall_contact_stiffness s;
    CHECK_INT("palmgren on a ball bearing refused", SPALL_EINVAL,
              spall_contact_stiffness_compute(&b, "palmgren", 0.0, &s));
    CHECK_CONTAINS("message says why", spall_last_error(), "for roller bearings");
    spall_bearing t;
    spall_catalogue_find("s2-trb", &t);
    CHECK_INT("hertz on a roller bearing refused", SPALL_EINVAL,
              spall_contact_stiffness_compute(&t, "hertz", t.alpha, &s));
}

int main(void)
{
    test_elliptic();
    test_harris209();
    test_6002();
    test_line();
    test_registry();
    return check_summary();
}
