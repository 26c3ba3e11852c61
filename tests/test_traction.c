/* Traction curves (the form of Niu et al.): the stated properties of the four-parameter form
 * mu(0) = A + D, slope B - A C, peak at 1/C - A/B, odd symmetry, checked against independent
 * computations (finite differences, a brute-force grid search), and the [V] values of the
 * constructed set (a). */
#include <math.h>

#include "check.h"
#include "spall/traction.h"

static void test_registry(void)
{
    const spall_traction_curve *t = NULL;
    CHECK_INT("find illustrative-a", SPALL_OK, spall_traction_find("illustrative-a", &t));
    CHECK_TRUE("illustrative-a is marked constructed", t && t->constructed, "constructed = 0");
    CHECK_CONTAINS("doc says not Niu's values", t->doc, "not Niu");
    CHECK_INT("find ILLUSTRATIVE-B (case-insensitive)", SPALL_OK,
              spall_traction_find("ILLUSTRATIVE-B", &t));
    CHECK_INT("unknown name", SPALL_ENOTFOUND, spall_traction_find("niu-2014", &t));
    CHECK_TRUE("count >= 3", spall_traction_count() >= 3, "fewer than 3 curves");
    CHECK_TRUE("get(count) is NULL", spall_traction_get(spall_traction_count()) == NULL, "");
    spall_traction_curve c;
    CHECK_INT("custom C < 0 refused", SPALL_ERANGE, spall_traction_custom(0, 1, -2, 0, &c));
    CHECK_INT("custom NaN refused", SPALL_ERANGE, spall_traction_custom(NAN, 1, 2, 0, &c));
    CHECK_INT("none found", SPALL_OK, spall_traction_find("none", &t));
    CHECK_CLOSE_ABS("none: mu(0.1) = 0", 0.0, spall_traction_mu(t, 0.1), 0.0);
}

static void test_set_a_values(void)
{
    /* set (a), constructed here [V]: peak mu = 0.070 at s = 0.030; mu(0.01) = 0.0475,
     * mu(0.1) = 0.0454, mu(0.5) = 0.0400 (printed to 3 significant digits). */
    const spall_traction_curve *t = NULL;
    spall_traction_find("illustrative-a", &t);
    double sp, mp;
    spall_traction_peak(t, &sp, &mp);
    CHECK_CLOSE_ABS("set (a) peak slip", 0.030, sp, 5e-4);
    CHECK_CLOSE_ABS("set (a) peak mu", 0.070, mp, 5e-4);
    CHECK_CLOSE_ABS("set (a) mu(0.01)", 0.0475, spall_traction_mu(t, 0.01), 5e-5);
    CHECK_CLOSE_ABS("set (a) mu(0.1)", 0.0454, spall_traction_mu(t, 0.1), 5e-5);
    CHECK_CLOSE_ABS("set (a) mu(0.5)", 0.0400, spall_traction_mu(t, 0.5), 5e-5);
    spall_traction_find("illustrative-b", &t);
    spall_traction_peak(t, &sp, &mp);
    /* set (b): peak mu = 0.080 at s = 0.050 */
    CHECK_CLOSE_ABS("set (b) peak slip", 0.050, sp, 5e-4);
    CHECK_CLOSE_ABS("set (b) peak mu", 0.080, mp, 5e-4);
}

static void test_properties(void)
{
    /* A curve with A != -D so that mu(0+) = A + D is not zero (high-entropy numbers). */
    spall_traction_curve c;
    CHECK_INT("custom", SPALL_OK, spall_traction_custom(0.0123, 3.187, 27.31, 0.0451, &c));
    /* mu(0+) = A + D */
    CHECK_CLOSE("mu(0+) = A + D", 0.0123 + 0.0451, spall_traction_mu(&c, 1e-13), 1e-10);
    /* slope at 0 = B - A C, against a one-sided central difference on s > 0 */
    double h = 1e-7, s0 = 1.5e-7;
    double fd = (spall_traction_mu(&c, s0 + h) - spall_traction_mu(&c, s0 - h)) / (2 * h);
    CHECK_CLOSE("slope(0) = B - A C (formula)", 3.187 - 0.0123 * 27.31,
                spall_traction_slope(&c, 0.0), 1e-12);
    CHECK_CLOSE("slope near 0 (finite difference)", 3.187 - 0.0123 * 27.31, fd, 2e-5);
    /* slope at s = 0.0734 against a finite difference */
    double s1 = 0.0734;
    h = 1e-6;
    fd = (spall_traction_mu(&c, s1 + h) - spall_traction_mu(&c, s1 - h)) / (2 * h);
    CHECK_CLOSE("slope(0.0734) vs finite difference", fd, spall_traction_slope(&c, s1), 1e-6);
    /* peak s* = 1/C - A/B against a brute-force grid search on (0, 1] */
    double best = 0, best_s = 0;
    for (int i = 1; i <= 1000000; i++) {
        double s = i * 1e-6, m = spall_traction_mu(&c, s);
        if (m > best) {
            best = m;
            best_s = s;
        }
    }
    double sp, mp;
    spall_traction_peak(&c, &sp, &mp);
    CHECK_CLOSE("peak s* = 1/C - A/B", 1.0 / 27.31 - 0.0123 / 3.187, sp, 1e-14);
    CHECK_CLOSE_ABS("peak s* vs grid search", best_s, sp, 2e-6);
    CHECK_CLOSE("peak mu vs grid search", best, mp, 1e-9);
    /* mu(inf) = D */
    CHECK_CLOSE("mu(50) -> D", 0.0451, spall_traction_mu(&c, 50.0), 1e-12);
    /* odd symmetry mu(-s) = -mu(s), slope even */
    const double ss[] = {1e-4, 0.0217, 0.385, 2.9};
    for (int i = 0; i < 4; i++) {
        CHECK_CLOSE("odd: mu(-s) = -mu(s)", -spall_traction_mu(&c, ss[i]),
                    spall_traction_mu(&c, -ss[i]), 0.0);
        CHECK_CLOSE("even: slope(-s) = slope(s)", spall_traction_slope(&c, ss[i]),
                    spall_traction_slope(&c, -ss[i]), 0.0);
    }
}

int main(void)
{
    test_registry();
    test_set_a_values();
    test_properties();
    return check_summary();
}
