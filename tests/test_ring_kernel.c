/* Tests of the element-loop kernel (src/models/ring_kernel.c):
 *  1. every compiled and available implementation (scalar, sse2, avx) against a slow,
 *     independent reference written as seed 000 eqs. 9-13 read (cos, sin and pow per
 *     element), on random displacements, angles and defect drops;
 *  2. the implementations against each other (one summation order: expected to agree
 *     to the last bit; the check allows rounding, 1e-15 relative);
 *  3. the vectorised constant-drop window test against the per-element window test of
 *     rotor2dof.c (element_drop, wrapped signed difference);
 *  4. a periodic trajectory: the seed 000 healthy rotor at 12000 rpm (period-1, seed 000
 *     Fig., Zhao et al. 2019), RK4 h = T/1000 over 200 periods, run with each kernel
 *     (SPALL_KERNEL): the states agree to rounding. A periodic case does not amplify
 *     rounding as a chaotic one would (issue 7). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "models/ring_kernel_impl.h"
#include "spall/integrator.h"
#include "spall/rotor2dof.h"

static unsigned long long rng = 0x2545F4914F6CDD1Dull;

static double urand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return ((double)(rng >> 11) + 0.5) / 9007199254740992.0;
}

/* Seed 000 eqs. 9-13, literally: angle of each element, its deflection, K delta^1.5. */
static void slow_ref(int z, double K, double u, double x, double y, double phi1, const double *drop,
                     double *qx, double *qy, int *nl)
{
    *qx = *qy = 0.0;
    *nl = 0;
    for (int j = 0; j < z; j++) {
        double phi = phi1 + 2.0 * M_PI * j / z;
        double d = x * cos(phi) + y * sin(phi) - u - drop[j];
        if (d > 0.0) {
            double q = K * pow(d, 1.5);
            *qx += q * cos(phi);
            *qy += q * sin(phi);
            (*nl)++;
        }
    }
}

static void test_kernels_random(void)
{
    const int zs[3] = {9, 8, 13};
    double worst_ref = 0.0, worst_pair = 0.0;
    int nl_bad = 0, q_bad = 0, cases = 0;
    for (int iz = 0; iz < 3; iz++) {
        spall_ring r;
        int z = zs[iz];
        CHECK_INT("ring init status", SPALL_OK, spall_ring_init(&r, z, 7.055e9, 1.5, 20e-6));
        for (int it = 0; it < 300; it++) {
            /* shaft centre up to 35 um from the centre: 0 to 4 balls loaded */
            double rad = 35e-6 * urand(), ang = 2.0 * M_PI * urand();
            double x = rad * cos(ang), y = rad * sin(ang), phi1 = 40.0 * urand();
            double drop[SPALL_RING_MAX] = {0};
            for (int j = 0; j < z; j++)
                drop[j] = urand() < 0.15 ? 52.3e-6 : 0.0;
            double rqx, rqy;
            int rnl;
            slow_ref(z, r.K, 20e-6, x, y, phi1, drop, &rqx, &rqy, &rnl);
            double Q0[SPALL_RING_MAX];
            spall_ring_sums s0 = {0};
            spall_ring_kernel_get(0)->fn(&r, x, y, cos(phi1), sin(phi1), drop, Q0, &s0);
            double scale = fmax(hypot(rqx, rqy), 1e-3);
            worst_ref = fmax(worst_ref, hypot(s0.qx - rqx, s0.qy - rqy) / scale);
            nl_bad += s0.nloaded != rnl;
            for (size_t k = 1; k < spall_ring_kernel_count(); k++) {
                const spall_ring_kernel *kk = spall_ring_kernel_get(k);
                if (!kk->available()) continue;
                double Q[SPALL_RING_MAX];
                spall_ring_sums s = {0};
                kk->fn(&r, x, y, cos(phi1), sin(phi1), drop, Q, &s);
                worst_pair = fmax(worst_pair, hypot(s.qx - s0.qx, s.qy - s0.qy) / scale);
                nl_bad += s.nloaded != s0.nloaded;
                for (int j = 0; j < z; j++)
                    q_bad += fabs(Q[j] - Q0[j]) > 1e-15 * fabs(Q0[j]);
            }
            cases++;
        }
    }
    printf("  %d random cases, %zu kernels compiled\n", cases, spall_ring_kernel_count());
    /* reference: the same formula with a different angle evaluation and pow: rounding only */
    CHECK_CLOSE_ABS("scalar kernel vs slow seed-000 formula, worst |dQ|/|Q|", 0.0, worst_ref,
                    1e-12);
    CHECK_CLOSE_ABS("SIMD kernels vs scalar, worst |dQ|/|Q|", 0.0, worst_pair, 1e-15);
    CHECK_INT("loaded-element counts that differ", 0, nl_bad);
    CHECK_INT("element loads that differ beyond rounding", 0, q_bad);
}

/* The window test of rotor2dof.c's element_drop for a race defect, literally. */
static double window_ref(double in1, int j, int z, double half, double drop)
{
    const double step = 2.0 * M_PI / z;
    double ad = in1 + step * j;
    while (ad > M_PI)
        ad -= 2.0 * M_PI;
    return fabs(ad) <= half ? drop : 0.0;
}

/* spall_ring_window_fill, portable and AVX (r.avx), with one window and with two
 * (the second at a1 + 2.1 rad, drop 31.7 um), against window_ref per window summed in
 * order from 0.0. */
static void test_window(void)
{
    spall_ring r;
    spall_ring_init(&r, 9, 7.055e9, 1.5, 20e-6);
    const int have_avx = r.avx;
    const double half = 1e-3 / 14.131e-3, drop = 52.3e-6;
    for (int path = 0; path <= have_avx; path++) {
        r.avx = path;
        for (size_t nw = 1; nw <= 2; nw++) {
            int diff = 0, inside = 0;
            for (int it = 0; it < 20000; it++) {
                double a1[2] = {-M_PI + 2.0 * M_PI * urand(), 0.0};
                if (it % 7 == 0) a1[0] = half * (it % 2 ? 1.0 : -1.0); /* exactly on an edge */
                a1[1] = a1[0] + 2.1 > M_PI ? a1[0] + 2.1 - 2.0 * M_PI : a1[0] + 2.1;
                const double hw[2] = {half, half}, dw[2] = {drop, 31.7e-6};
                double out[SPALL_RING_MAX];
                spall_ring_window_fill(&r, nw, a1, hw, dw, out);
                for (int j = 0; j < 9; j++) {
                    double ref = 0.0;
                    for (size_t k = 0; k < nw; k++) ref += window_ref(a1[k], j, 9, hw[k], dw[k]);
                    diff += memcmp(&ref, &out[j], sizeof ref) != 0;
                    inside += ref > 0.0;
                }
            }
            char nm[120];
            printf("  %s, %zu window(s): %d element positions inside\n", path ? "avx" : "portable", nw, inside);
            snprintf(nm, sizeof nm, "window fill (%s, %zu window(s)) sees elements inside",
                     path ? "avx" : "portable", nw);
            CHECK_TRUE(nm, inside > 100, NULL);
            snprintf(nm, sizeof nm, "window fill (%s, %zu window(s)): drops that differ from element_drop's test (bits)",
                     path ? "avx" : "portable", nw);
            CHECK_INT(nm, 0, diff);
        }
    }
    r.avx = have_avx;
}

/* Seed 000 healthy rotor at 12000 rpm, RK4 T/1000, 200 periods from rest. */
static void run_rotor(double *y, double *p199)
{
    spall_rotor2dof_params p;
    spall_rotor2dof_params_seed000(&p);
    p.omega_i = 12000.0 * 2.0 * M_PI / 60.0;
    p.omega_c = p.omega_i * p.r_inner / (p.r_inner + p.r_outer);
    const double T = 2.0 * M_PI / (p.z * p.omega_c);
    spall_model m;
    if (spall_rotor2dof_create(&p, &m) != SPALL_OK) return;
    spall_integrator_opts io = spall_integrator_opts_default();
    io.h = T / 1000.0;
    spall_integrator *w = NULL;
    spall_integrator_create("rk4", 4, &io, &w);
    memset(y, 0, 4 * sizeof *y);
    spall_integrate(w, &m.ode, 0.0, y, 199.0 * T, 0.0, NULL, NULL);
    memcpy(p199, y, 4 * sizeof *y);
    spall_integrate(w, &m.ode, 199.0 * T, y, 200.0 * T, 0.0, NULL, NULL);
    spall_integrator_free(w);
    spall_model_destroy(&m);
}

static void test_periodic(void)
{
    double y0[4], p0[4];
    setenv("SPALL_KERNEL", "scalar", 1);
    run_rotor(y0, p0);
    /* period-1: the Poincare point repeats after one ball-pass period */
    CHECK_CLOSE("period-1 at 12000 rpm: x(200 T) vs x(199 T)", p0[0], y0[0], 1e-9);
    CHECK_CLOSE("period-1 at 12000 rpm: y(200 T) vs y(199 T)", p0[1], y0[1], 1e-7);
    for (size_t k = 1; k < spall_ring_kernel_count(); k++) {
        const spall_ring_kernel *kk = spall_ring_kernel_get(k);
        if (!kk->available()) {
            printf("  kernel %s not available on this CPU\n", kk->name);
            continue;
        }
        setenv("SPALL_KERNEL", kk->name, 1);
        double y[4], p[4];
        run_rotor(y, p);
        char what[96];
        for (int i = 0; i < 4; i++) {
            snprintf(what, sizeof what, "state %d after 200 periods, %s vs scalar kernel", i,
                     kk->name);
            CHECK_CLOSE(what, y0[i], y[i], 1e-12);
        }
    }
    unsetenv("SPALL_KERNEL");
}

int main(void)
{
    spall_ring bad;
    CHECK_INT("ring of 2 elements is refused", SPALL_ERANGE,
              spall_ring_init(&bad, 2, 7e9, 1.5, 0.0));
    CHECK_INT("ring of 129 elements is refused", SPALL_ERANGE,
              spall_ring_init(&bad, 129, 7e9, 1.5, 0.0));
    test_kernels_random();
    test_window();
    test_periodic();
    return check_summary();
}
