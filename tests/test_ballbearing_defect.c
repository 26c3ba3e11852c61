/* Race-defect geometry and dynamics of the seed-003 ball-bearing model against closed forms:
 *
 * 1. Edge contact (Moazen Ahmadi et al. 2015: the contact normal passes through the edge point and the
 *    ball centre). A ball whose centre is at height h = r - delta0 above the race surface
 *    (delta0 = its deflection without the defect) and at distance e from the trailing edge
 *    along the race touches the edge with the penetration r - sqrt(e^2 + h^2), and the
 *    force leans back by sin psi = e / sqrt(e^2 + h^2). The drop form delta0 - Delta(e),
 *    Delta = r - sqrt(r^2 - e^2), overstates the penetration by 1/cos psi; at e = 0.8 mm and
 *    delta0 = 0.1 mm the Hertz load differs by 1.6 %, so this check (0.2 %) catches it. The
 *    contact damping must act on the rate of that same penetration, which at an edge is
 *    dominated by the ball's approach to it (v sin psi); checked to 0.2 %.
 *
 * 2. Impact force against defect width (seed 003 section 3.3, Fig. 14: it rises, then
 *    falls; 9000 rpm, pure axial 3000 N, outer-race defect). After the entry the ball flies:
 *    the edge falls away faster than the loads can push the ball after it (the drop
 *    e^2/(2r) at speed v needs v^2/r = 1.3e5 m/s^2; the contact load gives 6.5e4), so the ball
 *    falls under its centrifugal force alone, a = r_p w_c^2 cos(alpha_o) along the outer
 *    normal, while it crosses the defect at v = w_c R_o (R_o = outer race radius; the width is
 *    measured there). Its path is the parabola y = a x^2 / (2 v^2): the same at every speed.
 *    Pressed in by its deflection delta0 = (Q_o / K_o)^(2/3) before the entry, it touches the
 *    bottom (depth H) after falling H - delta0, i.e. after x_H = v sqrt(2 (H - delta0) / a),
 *    and it lands there instead of striking the trailing edge when the edge is still more
 *    than sqrt(2 r H - H^2) away:
 *        W* = v sqrt(2 (H - delta0) / a) + sqrt(2 r H - H^2)                    [D]
 *    Below W* the trailing-edge impact grows with the fall (with the width); above it the
 *    ball lands on the bottom first and the edge impact drops. The width of the largest
 *    impact on a 0.1 mm grid is checked against W* to 10 %: the simulated turnover comes
 *    5-6 % earlier, because the closed form leaves out the elastic release of the inner
 *    contact at entry, which launches the ball outward a little, and its axial motion; the
 *    ratio of the two turnover widths, where that shift largely cancels, to 5 %. For the H7018C at
 * 9000 rpm: W* = 3.2 mm for H = 0.05 mm and 6.8 mm for H = 0.2 mm (seed 003's Fig. 14 bearing and
 * depth are not in the seed; its turnover is near 2 mm). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "spall/ballbearing.h"
#include "spall/contact.h"
#include "spall/integrator.h"

#define PI 3.14159265358979323846

/* 1. The closed form of the edge contact, through spall_ballbearing_ball_state. */
static void test_edge_contact(void)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.omega_s = 60.0 * 2.0 * PI / 60.0;
    p.fa = 3000.0;
    p.contact_damping = 0.0;    /* loads from the deflection alone */
    spall_contact_stiffness ks; /* the constants the model would take (contact.h) */
    CHECK_INT("contact constants", SPALL_OK,
              spall_contact_stiffness_compute(&p.bearing, "hertz", p.bearing.alpha, &ks));
    p.k_i = ks.k_i;
    p.k_o = ks.k_o;
    const double L = 2e-3, e = 0.8e-3;
    spall_model m0, m1;
    CHECK_INT("create (healthy)", SPALL_OK, spall_ballbearing_create(&p, &m0));
    p.n_defects = 1;
    p.defects[0].race = 1;
    p.defects[0].width = L;
    p.defects[0].depth = 0.2e-3;
    p.defects[0].centre = 0.0;
    CHECK_INT("create (outer defect 2 mm x 0.2 mm)", SPALL_OK, spall_ballbearing_create(&p, &m1));
    const spall_bearing *b = &p.bearing;
    const double r = 0.5 * b->d, ro = 0.5 * b->dm + 0.5 * b->d * cos(b->alpha);
    double *y = calloc(m0.n_state, sizeof *y);
    m0.type->initial_state(&m0, y);
    size_t i0 = spall_ballbearing_ball_index(&m0, 0);
    /* ball 1 at e before the trailing edge (balls travel +theta on the fixed outer race),
     * pushed 0.1 mm outward so that it presses on the edge hard */
    y[i0 + 0] = 0.5 * L / ro - e / ro;
    y[i0 + 2] += 0.1e-3;
    spall_bb_ball_state s0, s1;
    CHECK_INT("ball state (healthy)", SPALL_OK, spall_ballbearing_ball_state(&m0, 0.0, y, 0, &s0));
    CHECK_INT("ball state (defect)", SPALL_OK, spall_ballbearing_ball_state(&m1, 0.0, y, 0, &s1));
    const double ko = p.k_o; /* set above */
    double d0 = pow(s0.qo / ko, 2.0 / 3.0);
    double h = r - d0, dn = r - sqrt(e * e + h * h);
    double q_exact = ko * pow(dn, 1.5);
    double q_drop = ko * pow(d0 - (r - sqrt(r * r - e * e)), 1.5);
    printf(
        "  delta0 %.4f mm, K_o %.4g N/m^1.5: edge load exact %.1f N, drop form %.1f N (%+.2f %%)\n",
        d0 * 1e3, ko, q_exact, q_drop, 100.0 * (q_drop / q_exact - 1.0));
    CHECK_VALUE("edge.q_exact", q_exact, "N");
    CHECK_VALUE("edge.q_drop", q_drop, "N");
    CHECK_VALUE("edge.q_model", s1.qo, "N");
    CHECK_VALUE("edge.q_err", fabs(s1.qo / q_exact - 1.0), "");
    CHECK_CLOSE("edge contact load = K_o (r - sqrt(e^2 + (r - delta0)^2))^1.5", q_exact, s1.qo,
                2e-3);
    /* the contact damping acts on the rate of that penetration: with the ball orbiting at
     * w (and no other motion) its distance to the trailing edge shrinks at e' = -w R_o, and
     * d/dt (r - |c - E|) = -e e' / |c - E| = e w R_o / |c - E| (v sin psi, the approach to the
     * edge). Damping force c e w R_o / |c - E|: 2.2 kN at 800 N s/m and w = 300 rad/s. */
    {
        const double c = 800.0, wb = 300.0;
        spall_ballbearing_params pd = p;
        pd.contact_damping = c;
        spall_model m2;
        CHECK_INT("create (defect, contact damping)", SPALL_OK, spall_ballbearing_create(&pd, &m2));
        y[i0 + 1] = wb;
        spall_bb_ball_state sd, sn;
        spall_ballbearing_ball_state(&m1, 0.0, y, 0, &sn);
        spall_ballbearing_ball_state(&m2, 0.0, y, 0, &sd);
        double fd = c * e * wb * ro / sqrt(e * e + h * h);
        CHECK_VALUE("edge.fd_exact", fd, "N");
        CHECK_VALUE("edge.fd_model", sd.qo - sn.qo, "N");
        CHECK_VALUE("edge.fd_err", fabs((sd.qo - sn.qo) / fd - 1.0), "");
        CHECK_CLOSE("edge damping force = c e w R_o / |c - E| (approach rate v sin psi)", fd,
                    sd.qo - sn.qo, 2e-3);
        spall_model_destroy(&m2);
    }
    free(y);
    spall_model_destroy(&m0);
    spall_model_destroy(&m1);
}

typedef struct pass {
    spall_model *m;
    double t0, t1, qmax; /* impact window and the largest outer load of ball 1 in it */
    double out[128];
} pass;

static int sample(double t, const double *y, void *u)
{
    pass *ps = (pass *)u;
    if (t < ps->t0 || t > ps->t1) return 0;
    ps->m->type->outputs(ps->m, t, y, ps->out);
    if (ps->out[11] > ps->qmax) ps->qmax = ps->out[11]; /* Qo1 */
    return 0;
}

/* Impact force of ball 1 crossing an outer defect of width W, depth H centred at 20 deg:
 * the largest outer load from the window's middle to 0.3 ms after its exit. */
static double q_before_; /* the crossing ball's outer load before the defect (last impact()) */

static double impact(double W, double H, double *wstar)
{
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.omega_s = 9000.0 * 2.0 * PI / 60.0;
    p.fa = 3000.0;
    p.cage = 1;
    p.n_defects = 1;
    p.defects[0].race = 1;
    p.defects[0].width = W;
    p.defects[0].depth = H;
    p.defects[0].centre = 20.0 * PI / 180.0;
    spall_model m;
    if (spall_ballbearing_create(&p, &m)) return NAN;
    const spall_bearing *b = &p.bearing;
    double *y = calloc(m.n_state, sizeof *y);
    m.type->initial_state(&m, y);
    size_t i0 = spall_ballbearing_ball_index(&m, 0);
    double wc = y[i0 + 1], rp = y[i0 + 2];
    spall_bb_ball_state s;
    spall_ballbearing_ball_state(&m, 0.0, y, 0, &s);
    double ro = 0.5 * b->dm + 0.5 * b->d * cos(b->alpha), r = 0.5 * b->d;
    spall_contact_stiffness ks;
    spall_contact_stiffness_compute(b, "hertz", b->alpha, &ks);
    double d0 = pow(s.qo / ks.k_o, 2.0 / 3.0); /* outer deflection before the entry */
    q_before_ = s.qo;
    double v = wc * ro, a = rp * wc * wc * cos(s.alpha_o);
    *wstar = v * sqrt(2.0 * (H - d0) / a) + sqrt(2.0 * r * H - H * H);
    double half = W / (2.0 * ro), th = p.defects[0].centre;
    pass ps = {&m, th / wc, (th + half) / wc + 3e-4, 0.0, {0}};
    spall_integrator_opts o = spall_integrator_opts_default();
    o.rtol = 1e-7;
    o.atol = 1e-10;
    o.max_events = 256;
    spall_integrator *w = NULL;
    spall_integrator_create("dopri5", m.n_state, &o, &w);
    spall_status st = spall_integrate(w, &m.ode, 0.0, y, ps.t1, 1e-6, sample, &ps);
    spall_integrator_free(w);
    free(y);
    spall_model_destroy(&m);
    return st ? NAN : ps.qmax;
}

static void test_width_turnover(double H, double w0, double w1, double *wb, double *ws)
{
    double best = -1.0, wbest = NAN, wstar = NAN;
    printf("  depth %.2f mm: width (mm) -> impact force (N):", H * 1e3);
    double qs[64], wg[64];
    int nq = 0;
    for (double W = w0; W <= w1 + 1e-9; W += 0.1e-3) {
        double q = impact(W, H, &wstar);
        printf(" %.1f:%.0f", W * 1e3, q);
        if (nq < 64) {
            qs[nq] = q;
            wg[nq++] = W;
        }
        if (q > best) {
            best = q;
            wbest = W;
        }
    }
    printf("\n");
    char key[40];
    for (int k = 0; k < nq; k++) {
        snprintf(key, sizeof key, "h%03d.w%02d", (int)lround(H * 1e5), (int)lround(wg[k] * 1e4));
        CHECK_VALUE(key, qs[k], "N");
    }
    snprintf(key, sizeof key, "h%03d.q_before", (int)lround(H * 1e5));
    CHECK_VALUE(key, q_before_, "N");
    snprintf(key, sizeof key, "h%03d.w_best", (int)lround(H * 1e5));
    CHECK_VALUE(key, wbest, "m");
    snprintf(key, sizeof key, "h%03d.w_star", (int)lround(H * 1e5));
    CHECK_VALUE(key, wstar, "m");
    char what[96];
    snprintf(what, sizeof what,
             "width of the largest impact, depth %.2f mm, vs free-flight W* (mm)", H * 1e3);
    CHECK_CLOSE(what, wstar * 1e3, wbest * 1e3, 0.10);
    *wb = wbest;
    *ws = wstar;
    double q_lo = impact(w0, H, &wstar), q_hi = impact(w1, H, &wstar);
    CHECK_TRUE("impact rises up to the largest one and falls after it (seed 003 Fig. 14)",
               best > 1.1 * q_lo && best > 1.1 * q_hi, "no turnover");
}

int main(void)
{
    test_edge_contact();
    double wb1, ws1, wb2, ws2;
    test_width_turnover(0.05e-3, 2.5e-3, 4.0e-3, &wb1, &ws1);
    test_width_turnover(0.2e-3, 5.0e-3, 7.4e-3, &wb2, &ws2);
    /* the turnover moves with the depth as the free flight says (the launch at entry,
     * left out of W*, shifts both alike) */
    CHECK_CLOSE("turnover width ratio, depth 0.2 mm / 0.05 mm, vs W* ratio", ws2 / ws1, wb2 / wb1,
                0.05);
    return check_summary();
}
