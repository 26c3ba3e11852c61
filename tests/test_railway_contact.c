/* The railway model's wheelset force balance and Kalker creep, and the FFT track synthesis
 * bin by bin, against closed forms.
 *
 * 1. Wheelset 3 (no detailed box; its axle boxes are the simple linear bearings k_brg,
 *    c_brg at +-b_prim) displaced from the static equilibrium (the zero state) in one
 *    coordinate at a time: the right-hand side gives the accelerations of Wickens' linear
 *    wheelset (the model's header; Wickens, Fundamentals of Rail Vehicle Dynamics, 2003,
 *    ch. 2) with the bearing springs and dampers:
 *      yaw psi:        y''   = 2 f22 psi / m_w            (lateral creep F_y = -2 f22 (y'/V - psi))
 *                      psi'' = -2 k_brg b_prim^2 psi / I_wz
 *      lateral y:      psi'' = -2 f11 b lambda y / (R I_wz) (longitudinal creep M_z)
 *                      y''   = -2 k_brg y / m_w
 *      beyond the flange gap: y'' = -(2 k_brg y + k_flange (y - gap)) / m_w
 *      lateral rate:   y''   = -(2 f22 / V + 2 c_brg) y' / m_w
 *      yaw rate:       psi'' = -(2 f11 b^2 / V + 2 c_brg b_prim^2) psi' / I_wz
 *    and no vertical or roll acceleration; at two speeds (creep forces scale as 1/V).
 * 2. The FFT track (railway_track.c): its DFT at bin k is N X_k with |X_k| =
 *    sqrt(S(W_k) dW / 2), W_k = k dW, dW = 2 pi / (N dx), inside the band and 0 outside. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/model.h"
#include "spall/railway.h"

#define IW 15 /* first wheelset coordinate (src/models/railway.c): IW + 4 w: z y roll yaw */

static void accel(spall_model *m, int coord, int velocity, double value, double *dy)
{
    double y[256];
    const size_t np = m->n_state / 2;
    m->type->initial_state(m, y);
    y[(velocity ? np : 0) + (size_t)coord] = value;
    m->ode.rhs(1.0, y, dy, m->ode.ctx);
}

static void test_creep(double speed)
{
    spall_bearing b;
    if (!CHECK_INT("catalogue s2-trb", SPALL_OK, spall_catalogue_find("s2-trb", &b))) return;
    spall_railway_params p;
    spall_railway_params_default(&b, &p);
    p.speed = speed;
    p.detailed_box = 0; /* wheelset 1 holds the detailed box; wheelset 3 is tested */
    spall_model m;
    memset(&m, 0, sizeof m);
    if (!CHECK_INT("railway model", SPALL_OK, spall_railway_create(&p, &m))) return;
    const int w = IW + 4 * 2;
    const size_t np = m.n_state / 2;
    double dy[256];
    char what[200];
    const double V = p.speed, bp2 = p.b_prim * p.b_prim;

    const double psi = 1.37e-4;
    accel(&m, w + 3, 0, psi, dy);
    snprintf(what, sizeof what, "V = %.4g m/s, yaw %.3g rad: y'' = 2 f22 psi / m_w (lateral creep)", V, psi);
    CHECK_CLOSE(what, 2.0 * p.f22 * psi / p.m_w, dy[np + w + 1], 1e-9);
    snprintf(what, sizeof what, "V = %.4g m/s, yaw %.3g rad: psi'' = -2 k_brg b_prim^2 psi / I_wz", V, psi);
    CHECK_CLOSE(what, -2.0 * p.k_brg * bp2 * psi / p.i_wz, dy[np + w + 3], 1e-9);
    CHECK_CLOSE_ABS("  no roll acceleration", 0.0, dy[np + w + 2], 1e-9);
    CHECK_CLOSE_ABS("  no vertical acceleration (static balance kept)", 0.0, dy[np + w], 1e-6);

    const double yl = 1.13e-3;
    accel(&m, w + 1, 0, yl, dy);
    snprintf(what, sizeof what, "V = %.4g m/s, lateral %.3g m: psi'' = -2 f11 b lambda y / (R I_wz)", V, yl);
    CHECK_CLOSE(what, -2.0 * p.f11 * p.b_contact * p.conicity * yl / (p.wheel_radius * p.i_wz), dy[np + w + 3],
                1e-9);
    snprintf(what, sizeof what, "V = %.4g m/s, lateral %.3g m: y'' = -2 k_brg y / m_w", V, yl);
    CHECK_CLOSE(what, -2.0 * p.k_brg * yl / p.m_w, dy[np + w + 1], 1e-9);

    const double yf = p.flange_gap + 1.3e-3;
    accel(&m, w + 1, 0, yf, dy);
    snprintf(what, sizeof what, "V = %.4g m/s, lateral %.4g m (flange gap %.3g m): the flange spring adds", V, yf,
             p.flange_gap);
    CHECK_CLOSE(what, -(2.0 * p.k_brg * yf + p.k_flange * (yf - p.flange_gap)) / p.m_w, dy[np + w + 1], 1e-9);

    const double vy = 0.0137;
    accel(&m, w + 1, 1, vy, dy);
    snprintf(what, sizeof what, "V = %.4g m/s, lateral rate %.3g m/s: y'' = -(2 f22/V + 2 c_brg) y' / m_w", V, vy);
    CHECK_CLOSE(what, -(2.0 * p.f22 / V + 2.0 * p.c_brg) * vy / p.m_w, dy[np + w + 1], 1e-9);

    const double vpsi = 0.0113;
    accel(&m, w + 3, 1, vpsi, dy);
    snprintf(what, sizeof what, "V = %.4g m/s, yaw rate %.3g rad/s: psi'' = -(2 f11 b^2/V + 2 c_brg b_prim^2) psi' / I_wz",
             V, vpsi);
    CHECK_CLOSE(what, -(2.0 * p.f11 * p.b_contact * p.b_contact / V + 2.0 * p.c_brg * bp2) * vpsi / p.i_wz,
                dy[np + w + 3], 1e-9);
    spall_model_destroy(&m);
}

static void test_track_bins(void)
{
    spall_track_opts o = spall_track_opts_default();
    o.length = 300.0;
    spall_track *t = NULL;
    if (!CHECK_INT("FFT track", SPALL_OK, spall_track_create(&o, &t))) return;
    const size_t n = t->n;
    const double dW = 2.0 * M_PI / ((double)n * t->dx);
    const double wlo = 2.0 * M_PI / o.lambda_max, whi = 2.0 * M_PI / o.lambda_min;
    /* bins inside the band (near both ends and inside) and two outside */
    const size_t k_in[4] = {(size_t)ceil(wlo / dW) + 1, (size_t)(0.3 / dW), (size_t)(2.1 / dW),
                            (size_t)floor(whi / dW) - 1};
    const size_t k_out[2] = {(size_t)floor(wlo / dW) - 1, (size_t)ceil(whi / dW) + 3};
    for (int c = 0; c < 4; c++) {
        for (int i = 0; i < 6; i++) {
            const size_t k = i < 4 ? k_in[i] : k_out[i - 4];
            double re = 0.0, im = 0.0;
            for (size_t j = 0; j < n; j++) {
                const double a = -2.0 * M_PI * (double)((j * k) % n) / (double)n;
                re += t->ch[c][j] * cos(a);
                im += t->ch[c][j] * sin(a);
            }
            const double got = hypot(re, im) / (double)n;
            char what[160];
            if (i < 4) {
                const double exp = sqrt(spall_track_psd(o.level, c, (double)k * dW) * dW / 2.0);
                snprintf(what, sizeof what, "track channel %d, bin %zu (W = %.4f rad/m): |DFT| / N = sqrt(S dW / 2)",
                         c, k, (double)k * dW);
                CHECK_CLOSE(what, exp, got, 1e-8);
            } else {
                const double ref = sqrt(spall_track_psd(o.level, c, (double)k_in[1] * dW) * dW / 2.0);
                snprintf(what, sizeof what, "track channel %d, bin %zu outside the band: 0", c, k);
                CHECK_CLOSE_ABS(what, 0.0, got, 1e-12 * ref);
            }
        }
    }
    spall_track_free(t);
}

int main(void)
{
    test_creep(200.0 / 3.6);
    test_creep(300.0 / 3.6);
    test_track_bins();
    return check_summary();
}
