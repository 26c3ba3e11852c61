/* spall internal: defect windows shared by the models (see defect_windows_impl.h).
 * Moved out of rotor2dof.c unchanged in arithmetic, so rotor2dof's results are bit-for-bit
 * the same; the per-element offset eps_j (random slip of the housing model) is added to
 * the race-defect angles only (exactly 0.0 in rotor2dof). */
#include <math.h>

#include "models/defect_windows_impl.h"

spall_status spall_dwin_init(spall_dwin *w, const char *who, int z,
                             const spall_rotor2dof_defect *def, size_t n, double d, double r_inner,
                             double r_outer, double omega_i, double omega_o, double omega_c,
                             double omega_b, double phase0)
{
    if (n > SPALL_DWIN_MAX)
        return SPALL_ERROR(SPALL_ERANGE, "%s: %zu defects, at most %d", who, n, SPALL_DWIN_MAX);
    w->def = def;
    w->n = n;
    w->z = z;
    w->phase0 = phase0;
    w->omega_b = omega_b;
    w->step = 2.0 * M_PI / z;
    w->win_lo = w->win_hi = 0.0;
    w->win_valid = 0;
    for (size_t k = 0; k < n; k++) {
        const spall_rotor2dof_defect *dk = &def[k];
        double R = dk->race == SPALL_SIDE_INNER   ? r_inner
                   : dk->race == SPALL_SIDE_OUTER ? r_outer
                                                  : 0.5 * d;
        if (dk->race == SPALL_SIDE_ELEMENT && (dk->element < 0 || dk->element >= z))
            return SPALL_ERROR(SPALL_ERANGE, "%s: defect %zu on element %d, valid 0..%d", who,
                               k + 1, dk->element, z - 1);
        w->rrace[k] = R;
        w->half[k] = dk->geom.length / (2.0 * R); /* arc length W on the race surface */
        if (w->half[k] >= M_PI / 2)
            return SPALL_ERROR(SPALL_EGEOM,
                               "%s: defect %zu is %.4g mm wide, more than half the %s "
                               "circumference (%.4g mm)",
                               who, k + 1, dk->geom.length * 1e3,
                               dk->race == SPALL_SIDE_INNER   ? "inner race"
                               : dk->race == SPALL_SIDE_OUTER ? "outer race"
                                                              : "element",
                               M_PI * R * 1e3);
        w->rate[k] = dk->race == SPALL_SIDE_INNER   ? omega_c - omega_i
                     : dk->race == SPALL_SIDE_OUTER ? omega_c - omega_o
                                                    : omega_b;
    }
    return SPALL_OK;
}

void spall_dwin_set_interval(spall_dwin *w, double lo, double hi)
{
    w->win_lo = lo;
    w->win_hi = hi;
    w->win_valid = 1;
}

void spall_dwin_angles(const spall_dwin *w, double tau, double tau_decide, double *in1,
                       double *pos1)
{
    for (size_t k = 0; k < w->n; k++) {
        pos1[k] = spall_dwin_rel_angle0(w, k, tau);
        in1[k] = tau_decide == tau ? pos1[k] : spall_dwin_rel_angle0(w, k, tau_decide);
        if (w->def[k].race != SPALL_SIDE_ELEMENT) {
            pos1[k] = spall_wrap_pi(pos1[k]);
            in1[k] = spall_wrap_pi(in1[k]);
        }
    }
}

/* Steps: for each defect, the decision angle ad (in or out: |ad| <= half) and the
 * position angle a on the same branch; inside, the arc position from the leading edge
 * s = (a + half) R, clamped to [0, L], gives the drop of the defect's drop model
 * (defect.h; constant for seed000/chord/curvature, the finite-size envelope otherwise). */
double spall_dwin_drop(const spall_dwin *w, int j, const double *in1, const double *pos1,
                       double eps_j)
{
    double drop = 0.0;
    for (size_t k = 0; k < w->n; k++) {
        const spall_rotor2dof_defect *d = &w->def[k];
        double a, ad;
        if (d->race == SPALL_SIDE_ELEMENT) {
            if (j != d->element) continue;
            /* the defect faces the outer race at spin phase 0 and the inner at pi */
            double a_out = spall_wrap_pi(in1[k]), a_in = spall_wrap_pi(in1[k] - M_PI);
            int outer = fabs(a_out) < fabs(a_in);
            ad = outer ? a_out : a_in;
            a = outer ? spall_wrap_pi(pos1[k]) : spall_wrap_pi(pos1[k] - M_PI);
        } else {
            ad = in1[k] + w->step * j + eps_j;
            while (ad > M_PI)
                ad -= 2.0 * M_PI;
            while (ad < -M_PI)
                ad += 2.0 * M_PI;
            a = pos1[k] + w->step * j + eps_j;
            while (a > M_PI)
                a -= 2.0 * M_PI;
            if (a - ad > M_PI) a -= 2.0 * M_PI;
            if (ad - a > M_PI) a += 2.0 * M_PI;
        }
        if (fabs(ad) <= w->half[k]) {
            double sarc = (a + w->half[k]) * w->rrace[k];
            drop += spall_defect_drop(&d->geom, fmin(fmax(sarc, 0.0), d->geom.length));
        }
    }
    return drop;
}

/* The relative angle of element j to defect k grows linearly at rate[k]; its edges are
 * at +-half[k] (mod 2 pi). Element defects: spin phase edges at +-half and pi +- half. */
double spall_dwin_next_edge(const spall_dwin *w, double t, const double *eps)
{
    double best = INFINITY;
    for (size_t k = 0; k < w->n; k++) {
        const int elem = w->def[k].race == SPALL_SIDE_ELEMENT;
        double rate = elem ? w->omega_b : w->rate[k];
        if (rate == 0.0) continue;
        double aw = fabs(rate), a0 = spall_dwin_rel_angle0(w, k, t);
        int nel = elem ? 1 : w->z;
        double offs[4];
        int noff;
        if (elem) {
            offs[0] = -w->half[k];
            offs[1] = w->half[k];
            offs[2] = M_PI - w->half[k];
            offs[3] = M_PI + w->half[k];
            noff = 4;
        } else {
            offs[0] = -w->half[k];
            offs[1] = w->half[k];
            noff = 2;
        }
        for (int j = 0; j < nel; j++) {
            double a = a0 + (elem ? 0.0 : 2.0 * M_PI * j / w->z);
            if (!elem && eps) a += eps[j];
            for (int e = 0; e < noff; e++) {
                /* smallest dt > 0 with a + rate dt = offs[e] (mod 2 pi) */
                double gap = (offs[e] - a) * (rate > 0 ? 1.0 : -1.0);
                gap = fmod(gap, 2.0 * M_PI);
                if (gap < 0.0) gap += 2.0 * M_PI;
                /* an edge closer than 1e-12 of a revolution is the one just reached */
                if (gap <= 1e-12 * 2.0 * M_PI) gap += 2.0 * M_PI;
                double dt = gap / aw;
                if (t + dt > t && t + dt < best) best = t + dt;
            }
        }
    }
    return best;
}
