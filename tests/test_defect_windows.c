/* The defect windows (src/models/defect_windows.c) against geometry, for every placement
 * (outer race, inner race, rolling element: its outer-race and inner-race contacts) and
 * every depth profile and drop model.
 *
 * A defect of arc length W on a surface of radius R subtends 2 half = W / R; an element
 * crosses it at the relative angular rate |w_c - w_race| (race defects) or its spin w_b
 * (element defects), so it enters at the closed-form time where its relative angle
 * reaches the leading edge and stays W / (R |rate|). Checked: the window edges that
 * spall_dwin_next_edge reports, and the drop of the element just outside, just inside,
 * at the middle and just before the exit (the profile at the arc position (a + half) R,
 * spall_defect_drop). A window of the wrong width moves the exit, and the drop just inside
 * its edges becomes 0. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "models/defect_windows_impl.h"

/* a ball bearing with high-entropy numbers (not a catalogue entry) */
static const int Z = 9;
static const double D = 4.7625e-3, RI = 0.01491, RO = 0.01967;
static const double WI = 1256.637, WO = 0.0, WC = 490.23, WB = 2013.7, PHASE0 = 0.137;
static const double W = 1.37e-3, DEPTH = 2.5e-5;

static double drop_at(const spall_dwin *w, int j, double t)
{
    double in1[SPALL_DWIN_MAX], pos1[SPALL_DWIN_MAX];
    spall_dwin_angles(w, t, t, in1, pos1);
    return spall_dwin_drop(w, j, in1, pos1, 0.0);
}

/* the first time > t_after at which angle a0 + rate t reaches target (mod 2 pi) */
static double first_reach(double a0, double rate, double target, double t_after)
{
    const double per = 2.0 * M_PI / fabs(rate);
    double t = (target - a0) / rate;
    t -= per * floor((t - t_after) / per);
    while (t <= t_after) t += per;
    return t;
}

/* one window crossing of element j: entry t_in, exit t_out; the profile runs from s_in to
 * s_out (0 or L) */
static void check_crossing(const char *what, const spall_dwin *w, const spall_defect_geom *g, int j, double t_in,
                           double t_out, double dwell, double s_in)
{
    char buf[300];
    const double L = g->length, eps = 1e-6 * dwell, del = 1e-3 * dwell;
    snprintf(buf, sizeof buf, "%s: entry edge (next_edge just before it)", what);
    CHECK_CLOSE(buf, t_in, spall_dwin_next_edge(w, t_in - eps, NULL), 1e-9);
    snprintf(buf, sizeof buf, "%s: exit edge (next_edge just before it)", what);
    CHECK_CLOSE(buf, t_out, spall_dwin_next_edge(w, t_out - eps, NULL), 1e-9);
    snprintf(buf, sizeof buf, "%s: dwell t_out - t_in = W / (R |rate|)", what);
    CHECK_CLOSE(buf, dwell, t_out - t_in, 1e-9);
    snprintf(buf, sizeof buf, "%s: no drop just before the entry", what);
    CHECK_CLOSE_ABS(buf, 0.0, drop_at(w, j, t_in - del), 0.0);
    snprintf(buf, sizeof buf, "%s: no drop just after the exit", what);
    CHECK_CLOSE_ABS(buf, 0.0, drop_at(w, j, t_out + del), 0.0);
    const double s1 = s_in == 0.0 ? 1e-3 * L : L - 1e-3 * L, s2 = L - s1;
    const double e1 = spall_defect_drop(g, s1), em = spall_defect_drop(g, 0.5 * L), e2 = spall_defect_drop(g, s2);
    snprintf(buf, sizeof buf, "%s: drop just after the entry = profile at %.4g L", what, s1 / L);
    CHECK_CLOSE(buf, e1, drop_at(w, j, t_in + del), 1e-4);
    snprintf(buf, sizeof buf, "%s: drop at mid-window = profile at L/2 (> 0)", what);
    CHECK_TRUE(buf, em > 0.0 && fabs(drop_at(w, j, 0.5 * (t_in + t_out)) - em) <= 1e-6 * em, NULL);
    snprintf(buf, sizeof buf, "%s: drop just before the exit = profile at %.4g L", what, s2 / L);
    CHECK_CLOSE(buf, e2, drop_at(w, j, t_out - del), 1e-4);
}

static void test_placement(spall_race_side side, const spall_defect_profile *prof, spall_drop_model model)
{
    const double R = side == SPALL_SIDE_INNER ? RI : side == SPALL_SIDE_OUTER ? RO : 0.5 * D;
    spall_rotor2dof_defect def;
    memset(&def, 0, sizeof def);
    def.race = side;
    def.centre = 0.7311;
    def.element = 2;
    spall_status s = spall_defect_geom_init(&def.geom, prof, model, W, DEPTH, 0.5 * D,
                                            side == SPALL_SIDE_ELEMENT ? RO : R, side);
    char what[200];
    const char *pname = side == SPALL_SIDE_INNER ? "inner" : side == SPALL_SIDE_OUTER ? "outer" : "element";
    snprintf(what, sizeof what, "%s %s %s: geometry", pname, prof->name, spall_drop_model_name(model));
    if (!CHECK_INT(what, SPALL_OK, s)) return;
    spall_dwin w;
    s = spall_dwin_init(&w, "test", Z, &def, 1, D, RI, RO, WI, WO, WC, WB, PHASE0);
    if (!CHECK_INT(what, SPALL_OK, s)) return;
    const double half = W / (2.0 * R);
    snprintf(what, sizeof what, "%s: window half-angle = W / (2 R)", pname);
    CHECK_CLOSE(what, half, w.half[0], 1e-15);
    if (side != SPALL_SIDE_ELEMENT) {
        /* element 0 at angle PHASE0 + rate t - centre; leading edge -half (rate > 0) or
         * +half (rate < 0), where the arc position is 0 or L */
        const double rate = side == SPALL_SIDE_INNER ? WC - WI : WC - WO;
        const double a0 = PHASE0 - def.centre, dwell = W / (R * fabs(rate));
        const double t_in = first_reach(a0, rate, rate > 0 ? -half : half, 1e-4);
        snprintf(what, sizeof what, "%s %s %s, element 1", pname, prof->name, spall_drop_model_name(model));
        check_crossing(what, &w, &def.geom, 0, t_in, t_in + dwell, dwell, rate > 0 ? 0.0 : W);
        /* element 4 crosses the same window 3 steps of 2 pi / Z later in angle */
        const double t4 = first_reach(a0 + 2.0 * M_PI * 3 / Z, rate, rate > 0 ? -half : half, 1e-4);
        snprintf(what, sizeof what, "%s %s %s, element 4", pname, prof->name, spall_drop_model_name(model));
        check_crossing(what, &w, &def.geom, 3, t4, t4 + dwell, dwell, rate > 0 ? 0.0 : W);
    } else {
        /* spin phase centre + w_b t: faces the outer race on [-half, half], the inner on
         * pi + [-half, half]; the arc position runs from 0 */
        const double dwell = W / (0.5 * D * WB);
        const double t_o = first_reach(def.centre, WB, -half, 1e-4);
        const double t_i = first_reach(def.centre, WB, M_PI - half, 1e-4);
        snprintf(what, sizeof what, "element %s %s, outer-race contact", prof->name, spall_drop_model_name(model));
        check_crossing(what, &w, &def.geom, 2, t_o, t_o + dwell, dwell, 0.0);
        snprintf(what, sizeof what, "element %s %s, inner-race contact", prof->name, spall_drop_model_name(model));
        check_crossing(what, &w, &def.geom, 2, t_i, t_i + dwell, dwell, 0.0);
        snprintf(what, sizeof what, "element %s %s: another element never drops", prof->name,
                 spall_drop_model_name(model));
        CHECK_CLOSE_ABS(what, 0.0, drop_at(&w, 1, 0.5 * (2.0 * t_o + dwell)), 0.0);
    }
}

int main(void)
{
    const spall_race_side sides[3] = {SPALL_SIDE_OUTER, SPALL_SIDE_INNER, SPALL_SIDE_ELEMENT};
    const spall_drop_model models[4] = {SPALL_DROP_SEED000, SPALL_DROP_CHORD, SPALL_DROP_CURVATURE,
                                        SPALL_DROP_FINITE};
    for (int k = 0; k < 3; k++)
        for (size_t p = 0; p < spall_defect_profile_count(); p++)
            for (int m = 0; m < 4; m++) test_placement(sides[k], spall_defect_profile_get(p), models[m]);
    return check_summary();
}
