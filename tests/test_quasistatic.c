/* Quasi-static load distribution against independent computations done here:
 *  - seed S0's 2-DOF static deflection under F_r = 6 N (bisection on x, y = 0 by symmetry);
 *  - Stribeck: exact discrete identity at zero clearance, the Z -> infinity constant 4.37, and
 *    Harris's load-distribution integral J_r(eps) with clearance ("about 5");
 *  - Jones/Harris pure axial load on a deep-groove bearing (Harris's closed equation in alpha);
 *  - force balance recomputed from the element loads for angular-contact and tapered bearings. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "spall/contact.h"
#include "spall/quasistatic.h"

#define PI 3.14159265358979323846

static spall_bearing get(const char *name)
{
    spall_bearing b;
    CHECK_INT(name, SPALL_OK, spall_catalogue_find(name, &b));
    return b;
}

/* Radial force of the planar model along x with y = 0: sum K max(x cos phi_j - u, 0)^n cos phi_j.
 */
static double planar_fx(double x, int z, double phi1, double k, double n, double u)
{
    double f = 0.0;
    for (int j = 0; j < z; j++) {
        double c = cos(phi1 + 2 * PI * j / z), d = x * c - u;
        if (d > 0) f += k * pow(d, n) * c;
    }
    return f;
}

/* Bisection for planar_fx(x) = fr on [max(u,0), hi]. */
static double bisect_x(double fr, int z, double k, double n, double u)
{
    double lo = fmax(u, 0.0), hi = lo + 1e-6;
    while (planar_fx(hi, z, 0.0, k, n, u) < fr)
        hi = lo + 2 * (hi - lo);
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (planar_fx(mid, z, 0.0, k, n, u) < fr)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void test_seed0_static(void)
{
    /* Zhao et al. 2019; Rafsanjani et al. 2009: K = 7.055e9 N/m^1.5, u = 20 um, Z = 9, F_r = 6 N along +x, ball 1 at 0 */
    spall_bearing b = get("6002");
    spall_quasistatic_input in;
    spall_quasistatic_init(&in, &b);
    in.fr = 6.0;
    in.k = 7.055e9;
    in.n = 1.5;
    in.clearance = 20e-6;
    in.phi1 = 0.0;
    spall_quasistatic_result r;
    CHECK_INT("S0 static solve", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    double x = bisect_x(6.0, 9, 7.055e9, 1.5, 20e-6);
    CHECK_VALUE("s0.x_um", r.x * 1e6, "um");
    CHECK_CLOSE("S0 static x vs independent bisection (m)", x, r.x, 1e-9);
    CHECK_CLOSE_ABS("S0 static y = 0 by symmetry (m)", 0.0, r.y, 1e-9 * x);
    CHECK_CLOSE_ABS("S0 static z = 0 (no axial load)", 0.0, r.z, 1e-15);
    CHECK_INT("one ball loaded at 6 N", 1, r.n_loaded);
    /* with one ball loaded the solution is closed form: x = u + (F_r/K)^(2/3) */
    CHECK_CLOSE("S0 static x = u + (F_r/K)^(2/3)", 20e-6 + pow(6.0 / 7.055e9, 2.0 / 3.0), r.x,
                1e-12);
    CHECK_CLOSE("it carries the whole load", 6.0, r.q_max, 1e-9);
    CHECK_CLOSE("load-zone half-angle acos(u/x)", acos(20e-6 / x), r.zone_half_angle, 1e-9);
    /* linearised stiffness n K delta^(n-1) = 1.00e7 N/m (derived here for the Zhao et al. 2019 set) */
    double d1 = r.el[0].delta;
    CHECK_VALUE("s0.k_one_ball", 1.5 * 7.055e9 * sqrt(d1), "N/m");
    CHECK_CLOSE("static contact stiffness, ball at 0 deg (N/m)", 1.00e7, 1.5 * 7.055e9 * sqrt(d1),
                5e-3);
    /* two balls at +-20 deg: 1.43e7 N/m */
    in.phi1 = 20.0 * PI / 180.0;
    spall_quasistatic_solve(&b, &in, &r);
    double kk = 0;
    for (int j = 0; j < r.count; j++)
        if (r.el[j].delta > 0) kk += 1.5 * 7.055e9 * sqrt(r.el[j].delta) * pow(cos(r.el[j].phi), 2);
    CHECK_VALUE("s0.k_pair", kk, "N/m");
    CHECK_CLOSE("static stiffness, balls at +-20 deg (N/m)", 1.43e7, kk, 5e-3);
    CHECK_CLOSE_ABS("symmetric pair: y = 0", 0.0, r.y, 1e-15);
    /* an arbitrary azimuth and load direction: check the force balance directly */
    in.phi1 = 0.2385;
    in.fr_angle = 0.731;
    CHECK_INT("skewed solve", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    double fx = 0, fy = 0;
    for (int j = 0; j < 9; j++) {
        double phi = 0.2385 + 2 * PI * j / 9, d = r.x * cos(phi) + r.y * sin(phi) - 20e-6;
        if (d > 0) fx += 7.055e9 * pow(d, 1.5) * cos(phi), fy += 7.055e9 * pow(d, 1.5) * sin(phi);
    }
    CHECK_CLOSE("skewed: F_x balance", 6.0 * cos(0.731), fx, 1e-9);
    CHECK_CLOSE("skewed: F_y balance", 6.0 * sin(0.731), fy, 1e-9);
}

/* Harris's J_r(eps) = (1/2pi) int_{-psi}^{psi} [1 - (1 - cos phi)/(2 eps)]^n cos phi dphi,
 * psi = acos(1 - 2 eps), by composite Simpson with 20000 panels. */
static double harris_jr(double eps, double n)
{
    double psi = eps >= 1.0 ? PI : acos(1 - 2 * eps);
    int N = 20000;
    double h = 2 * psi / N, s = 0;
    for (int i = 0; i <= N; i++) {
        double phi = -psi + i * h, v = 1 - (1 - cos(phi)) / (2 * eps);
        double f = v > 0 ? pow(v, n) * cos(phi) : 0.0;
        s += f * (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2));
    }
    return s * h / 3 / (2 * PI);
}

static void test_stribeck(void)
{
    /* (a) zero clearance, any Z with an element at 0 deg: delta_j = x cos phi_j, so
     * Q_j = Q_max cos^1.5 phi_j and F_r = Q_max sum_{cos > 0} cos^2.5 phi_j exactly. */
    spall_bearing b = get("6002");
    spall_quasistatic_input in;
    spall_quasistatic_result r;
    spall_quasistatic_init(&in, &b);
    in.clearance = 0.0;
    in.fr = 385.0;
    CHECK_INT("6002 zero clearance, hertz K", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    double s = 0;
    for (int j = 0; j < 9; j++) {
        double c = cos(2 * PI * j / 9);
        if (c > 0) s += pow(c, 2.5);
    }
    CHECK_CLOSE("Q_max = F_r / sum cos^2.5 (Z = 9, u = 0)", 385.0 / s, r.q_max, 1e-10);
    CHECK_CLOSE("load zone 90 deg at zero clearance", PI / 2, r.zone_half_angle, 1e-12);

    /* (b) many balls: Z Q_max / F_r -> 2 pi / int cos^2.5 = 2 sqrt(pi) Gamma(9/4)/Gamma(7/4)
     * = 4.3701 (Stribeck's 4.37). D = 1 mm on d_m = 65 mm lets Z = 180 fit; K override
     * (the ratio does not depend on K). Tolerance 1e-5: the sum over 180 balls approximates
     * the integral with an error of order h^3.5 ~ 1e-5, h = 2 pi/180 (observed 1e-7). */
    spall_bearing m = get("harris-209");
    m.d = 1e-3;
    m.z = 180;
    spall_quasistatic_init(&in, &m);
    in.clearance = 0.0;
    in.fr = 2385.0;
    in.k = 1.0e10;
    CHECK_INT("Z = 180 solve", SPALL_OK, spall_quasistatic_solve(&m, &in, &r));
    double stribeck = 2 * sqrt(PI) * tgamma(2.25) / tgamma(1.75);
    CHECK_CLOSE("closed form 4.3701", 4.3701, stribeck, 2e-5);
    CHECK_VALUE("stribeck.ratio_u0", m.z * r.q_max / in.fr, "");
    CHECK_CLOSE("Z Q_max / F_r -> 4.37 (Stribeck, u = 0)", stribeck, m.z * r.q_max / in.fr, 1e-5);

    /* (c) with clearance: Harris's eps = (1 - u/x)/2 and Z Q_max / F_r -> 1/J_r(eps), about 5
     * for the usual clearance (load zone about +-60-80 deg). Tolerance 2e-4: discretisation of a
     * load that vanishes like (.)^1.5 at the zone edge, error of order h^2.5 ~ 2e-4 (observed
     * 2e-6). */
    in.clearance = 1.5e-6;
    in.fr = 2385.0;
    CHECK_INT("Z = 180 with clearance", SPALL_OK, spall_quasistatic_solve(&m, &in, &r));
    double eps = 0.5 * (1 - in.clearance / r.x);
    double ratio = m.z * r.q_max / in.fr;
    CHECK_VALUE("stribeck.eps", eps, "");
    CHECK_VALUE("stribeck.zone_deg", r.zone_half_angle * 180 / PI, "deg");
    CHECK_VALUE("stribeck.ratio", ratio, "");
    CHECK_VALUE("stribeck.harris_jr", 1.0 / harris_jr(eps, 1.5), "");
    CHECK_CLOSE("Z Q_max / F_r = 1/J_r(eps) (Harris)", 1.0 / harris_jr(eps, 1.5), ratio, 2e-4);
    CHECK_TRUE("Stribeck 'about 5' with clearance: ratio in [4.37, 5.5]",
               ratio > 4.37 && ratio < 5.5, NULL);
    CHECK_CLOSE("load zone = acos(1 - 2 eps)", acos(1 - 2 * eps), r.zone_half_angle, 1e-12);
    printf("     (Z = 180, u = 1.5 um: eps = %.4f, zone +-%.1f deg, Z Q_max/F_r = %.4f)\n", eps,
           r.zone_half_angle * 180 / PI, ratio);

    /* (d) Harris 209 (Z = 9, exact Hertz K) with clearance vs the independent bisection */
    spall_bearing h = get("harris-209");
    spall_contact_stiffness cs;
    spall_contact_stiffness_compute(&h, "hertz", 0.0, &cs);
    spall_quasistatic_init(&in, &h);
    in.clearance = 10e-6;
    in.fr = 5000.0;
    spall_quasistatic_solve(&h, &in, &r);
    double x = bisect_x(5000.0, 9, cs.k, 1.5, 10e-6);
    CHECK_CLOSE("209 x vs bisection", x, r.x, 1e-9);
    CHECK_CLOSE("209 Q_max = K (x - u)^1.5", cs.k * pow(x - 10e-6, 1.5), r.q_max, 1e-9);
    ratio = 9 * r.q_max / 5000.0;
    CHECK_VALUE("h209.ratio", ratio, "");
    CHECK_TRUE("209, u = 10 um, 5 kN: Z Q_max / F_r in [4.37, 5.5]", ratio > 4.37 && ratio < 5.5,
               NULL);
    printf("     (209, u = 10 um, F_r = 5 kN: Z Q_max/F_r = %.4f, %d balls loaded)\n", ratio,
           r.n_loaded);

    /* (e) cylindrical rollers, zero clearance: Q_max = F_r / sum cos^(1 + 10/9) */
    spall_bearing c = get("s2-trb");
    c.kind = SPALL_BEARING_CYLINDRICAL_ROLLER;
    c.rows = 1;
    c.alpha = c.alpha_i = c.alpha_f = 0.0;
    c.z = 14;
    c.d = 10e-3;
    c.dm = 60e-3;
    c.length = 10e-3;
    spall_quasistatic_init(&in, &c);
    in.clearance = 0.0;
    in.fr = 7385.0;
    CHECK_INT("cylindrical solve", SPALL_OK, spall_quasistatic_solve(&c, &in, &r));
    s = 0;
    for (int j = 0; j < 14; j++) {
        double cc = cos(2 * PI * j / 14);
        if (cc > 0) s += pow(cc, 1.0 + 10.0 / 9.0);
    }
    CHECK_CLOSE("rollers: Q_max = F_r / sum cos^(19/9)", 7385.0 / s, r.q_max, 1e-10);
    CHECK_CLOSE("rollers: exponent 10/9", 10.0 / 9.0, r.n, 1e-15);
    CHECK_CLOSE("rollers: K = Palmgren series",
                3.7310e4 * pow(10.0, 8.0 / 9.0) * pow(1e3, 10.0 / 9.0), r.k, 1e-4);
    in.fa = 10.0;
    CHECK_INT("axial load on a cylindrical bearing refused", SPALL_EINVAL,
              spall_quasistatic_solve(&c, &in, &r));
    CHECK_CONTAINS("message", spall_last_error(), "F_a must be 0");
}

static void test_jones_axial(void)
{
    /* Pure axial load on the deep-groove 6002 with u = 20 um (Harris & Kotzalas 2006, eq. 7.x):
     * A = (f_i + f_o - 1) D, cos alpha0 = 1 - u/A, and
     *   F_a / (Z K A^1.5) = sin(alpha) (cos(alpha0)/cos(alpha) - 1)^1.5,
     * solved here by bisection on alpha; then Q = F_a / (Z sin alpha). */
    spall_bearing b = get("6002");
    spall_contact_stiffness cs;
    spall_contact_stiffness_compute(&b, NULL, 0.0, &cs);
    double A = (b.fi + b.fo - 1) * b.d, u = 20e-6, fa = 238.5;
    double ca0 = 1 - u / A, lo = acos(ca0), hi = PI / 2 - 1e-9;
    for (int i = 0; i < 200; i++) {
        double al = 0.5 * (lo + hi);
        double f = sin(al) * pow(ca0 / cos(al) - 1, 1.5) - fa / (9 * cs.k * pow(A, 1.5));
        if (f < 0)
            lo = al;
        else
            hi = al;
    }
    double alpha = 0.5 * (lo + hi);
    spall_quasistatic_input in;
    spall_quasistatic_result r;
    spall_quasistatic_init(&in, &b);
    in.fa = fa;
    CHECK_INT("pure axial solve", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    CHECK_VALUE("jones.alpha0_deg", acos(ca0) * 180 / PI, "deg");
    CHECK_VALUE("jones.alpha_deg", r.el[4].alpha * 180 / PI, "deg");
    CHECK_CLOSE("free contact angle acos(1 - u/A) (deg)", 26.50, acos(ca0) * 180 / PI, 2e-3);
    CHECK_CLOSE("loaded contact angle vs Harris's equation", alpha, r.el[4].alpha, 1e-9);
    CHECK_CLOSE("element load F_a / (Z sin alpha)", fa / (9 * sin(alpha)), r.el[4].q, 1e-9);
    CHECK_CLOSE("all balls equal", r.el[0].q, r.el[7].q, 1e-12);
    CHECK_CLOSE("axial displacement A cos(alpha0) tan(alpha)", A * ca0 * tan(alpha), r.z, 1e-9);
    CHECK_CLOSE_ABS("no radial displacement", 0.0, hypot(r.x, r.y), 1e-15);
    CHECK_CLOSE("load zone all round", PI, r.zone_half_angle, 0.0);
    printf("     (6002, F_a = 238.5 N: alpha = %.4f deg, Q = %.4f N)\n", alpha * 180 / PI,
           r.el[0].q);
    /* reversing the load: the other shoulder, same magnitudes */
    in.fa = -fa;
    spall_quasistatic_solve(&b, &in, &r);
    CHECK_CLOSE("reversed: alpha = -alpha", -alpha, r.el[4].alpha, 1e-9);
}

/* Recompute the force balance from the reported element loads and angles. */
static void check_balance(const char *what, const spall_quasistatic_result *r, double fx, double fy,
                          double fa, int tapered, double alpha_o)
{
    double sx = 0, sy = 0, sz = 0;
    for (int j = 0; j < r->count; j++) {
        const spall_quasistatic_element *e = &r->el[j];
        double ca = tapered ? cos(alpha_o) : cos(e->alpha);
        double sa = tapered ? (e->row ? -1 : 1) * sin(alpha_o) : sin(e->alpha);
        sx += e->q * ca * cos(e->phi);
        sy += e->q * ca * sin(e->phi);
        sz += e->q * sa;
    }
    double scale = hypot(hypot(fx, fy), fa);
    char buf[128];
    snprintf(buf, sizeof buf, "%s: F_x balance", what);
    CHECK_CLOSE_ABS(buf, fx, sx, 1e-9 * scale);
    snprintf(buf, sizeof buf, "%s: F_y balance", what);
    CHECK_CLOSE_ABS(buf, fy, sy, 1e-9 * scale);
    snprintf(buf, sizeof buf, "%s: F_a balance", what);
    CHECK_CLOSE_ABS(buf, fa, sz, 1e-9 * scale);
}

static void test_combined(void)
{
    /* H7018C (inferred geometry) under F_r = 2 kN at 30 deg and F_a = 1.5 kN */
    spall_bearing b = get("h7018c");
    spall_quasistatic_input in;
    spall_quasistatic_result r;
    spall_quasistatic_init(&in, &b);
    in.fr = 2000.0;
    in.fr_angle = PI / 6;
    in.fa = 1500.0;
    CHECK_INT("H7018C combined load", SPALL_OK, spall_quasistatic_solve(&b, &in, &r));
    check_balance("H7018C", &r, 2000 * cos(PI / 6), 2000 * sin(PI / 6), 1500, 0, 0);
    CHECK_TRUE("contact angle rises above 15 deg under axial load", r.el[r.i_max].alpha > b.alpha,
               NULL);
    in.fa = 0.0;
    CHECK_INT("single-row ACB needs F_a > 0", SPALL_EINVAL, spall_quasistatic_solve(&b, &in, &r));

    /* S2 double-row TRB: F_r = 50 kN, F_a = 5 kN */
    spall_bearing t = get("s2-trb");
    spall_quasistatic_init(&in, &t);
    in.fr = 50e3;
    in.fa = 5e3;
    CHECK_INT("TRB combined load", SPALL_OK, spall_quasistatic_solve(&t, &in, &r));
    check_balance("TRB", &r, 50e3, 0, 5e3, 1, t.alpha);
    CHECK_TRUE("row 1 carries more than row 2", r.zone_row[0] > r.zone_row[1], NULL);
    in.fa = 0.0;
    spall_quasistatic_solve(&t, &in, &r);
    CHECK_CLOSE_ABS("TRB radial only: z = 0", 0.0, r.z, 1e-15);
    CHECK_CLOSE("TRB radial only: rows equal", r.el[0].q, r.el[17].q, 1e-12);
    check_balance("TRB radial only", &r, 50e3, 0, 0, 1, t.alpha);

    /* errors */
    in.fr = -1.0;
    CHECK_INT("negative F_r", SPALL_ERANGE, spall_quasistatic_solve(&t, &in, &r));
    CHECK_CONTAINS("message", spall_last_error(), "F_r = -1 N");
    in.fr = 50e3;
    in.max_iter = 1;
    CHECK_INT("one Newton iteration cannot converge", SPALL_ENOCONV,
              spall_quasistatic_solve(&t, &in, &r));
    CHECK_CONTAINS("ENOCONV message", spall_last_error(), "no equilibrium found");
    CHECK_INT("ENOCONV is a run-time failure (exit 1)", 1, spall_status_exit_code(SPALL_ENOCONV));
}

int main(void)
{
    test_seed0_static();
    test_stribeck();
    test_jones_axial();
    test_combined();
    return check_summary();
}
