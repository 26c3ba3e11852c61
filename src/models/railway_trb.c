/* spall: the double-row tapered roller axle-box bearing of seed 002 (back to back).
 *
 * Per roller j of row r (r = 0: +, r = 1: -), azimuth theta_j = phi1 + 2 pi j / Z from the top:
 *   delta_r  = dx sin(theta_j) + dz cos(theta_j) - c            (c: centred gap per roller)
 *   delta_n  = delta_r cos(alpha_o) +- dy sin(alpha_o) - release_j
 *   Q_o      = k_ne delta_n^(10/9) for delta_n > 0                 (Palmgren line contact,
 *              k_ne the S2 row constant of Ma et al. 2022, with the inner contact projected)
 *   Q_i = c_i Q_o, Q_f = c_f Q_o, c_f = sin(alpha_o - alpha_i)/sin(alpha_i + alpha_f)
 *              (the corrected flange factor; seed 002 prints sin(alpha_o - alpha_f))
 * Force on the inner ring by virtual work, F = -sum Q_o d(delta_n)/d(dx, dy, dz):
 *   F_x = -sum Q cos(a_o) sin(theta), F_z = -sum Q cos(a_o) cos(theta),
 *   F_y = -sum (Q_row0 - Q_row1) sin(a_o)
 * (seed 002 eq. 17 swaps sin and cos relative to its eq. 13; Ma et al. 2022). The centred
 * gap c = h/2 is the same as S2's h_i = (h/2)(1 - cos theta) with dz shifted by h/2. */
#include <math.h>
#include <string.h>

#include "spall/contact.h"
#include "spall/railway.h"

spall_status spall_trb_from_bearing(const spall_bearing *b, spall_trb *t)
{
    if (!b || !t) return SPALL_ERROR(SPALL_EINVAL, "trb: NULL argument");
    if (b->kind != SPALL_BEARING_TAPERED_ROLLER || b->rows != 2)
        return SPALL_ERROR(SPALL_EINVAL,
                           "trb-vehicle needs a double-row tapered roller bearing; '%s' is a %d-row %s",
                           b->name, b->rows, spall_bearing_kind_str(b->kind));
    memset(t, 0, sizeof *t);
    spall_trb_row row;
    spall_status st = spall_trb_row_constant(b->alpha, b->alpha_i, b->alpha_f, b->length, &row);
    if (st) return st;
    t->z = b->z;
    t->d = b->d;
    t->dm = b->dm;
    t->alpha_o = b->alpha;
    t->alpha_i = b->alpha_i;
    t->alpha_f = b->alpha_f;
    t->length = b->length;
    t->clearance = b->clearance;
    t->k_ne = row.k_ne;
    t->c_i = row.c_i;
    t->c_f = row.c_f;
    t->r_in = 0.5 * (b->dm - b->d * cos(b->alpha));  /* derived here: raceway, not bore */
    t->r_out = 0.5 * (b->dm + b->d * cos(b->alpha));
    return SPALL_OK;
}

int spall_trb_forces(const spall_trb *t, double dx, double dy, double dz, double phi1,
                     const double *release, double *q, double f[3])
{
    const double ca = cos(t->alpha_o), sa = sin(t->alpha_o);
    const double step = 2.0 * M_PI / t->z, cs = cos(step), ss = sin(step);
    double c = cos(phi1), s = sin(phi1);
    double fx = 0, fy = 0, fz = 0;
    int nl = 0;
    for (int j = 0; j < t->z; j++) {
        double dr = (dx * s + dz * c - t->clearance) * ca, da = dy * sa;
        for (int r = 0; r < 2; r++) {
            double dn = r == 0 ? dr + da : dr - da;
            if (release) dn -= release[r * t->z + j];
            double Q = 0.0;
            if (dn > 0.0) {
                Q = t->k_ne * dn * pow(dn, 1.0 / 9.0);
                fx -= Q * ca * s;
                fz -= Q * ca * c;
                fy -= (r == 0 ? Q : -Q) * sa;
                nl++;
            }
            if (q) q[r * t->z + j] = Q;
        }
        double cn = c * cs - s * ss;
        s = s * cs + c * ss;
        c = cn;
    }
    f[0] = fx;
    f[1] = fy;
    f[2] = fz;
    return nl;
}

/* Newton on (dy, dz) with a finite-difference Jacobian and step halving; the start is
 * the clearance plus the single-roller deflection under the whole load. */
spall_status spall_trb_static(const spall_trb *t, double fz, double fy, double phi1, double *dy,
                              double *dz)
{
    if (!t || !dy || !dz) return SPALL_ERROR(SPALL_EINVAL, "trb: NULL argument");
    if (!isfinite(fz) || !isfinite(fy) || fz < 0)
        return SPALL_ERROR(SPALL_ERANGE, "trb: static loads fz = %g N, fy = %g N: need finite, fz >= 0", fz, fy);
    double y = 0.0, zz = t->clearance + pow(fmax(fz, 1.0) / t->k_ne, 0.9);
    double scale = fmax(fabs(fz) + fabs(fy), 1.0);
    for (int it = 0; it < 200; it++) {
        double f[3], r0, r1;
        spall_trb_forces(t, 0, y, zz, phi1, NULL, NULL, f);
        r0 = f[1] + fy; /* bearing force on the inner ring balances the applied load */
        r1 = f[2] + fz;
        if (fabs(r0) + fabs(r1) < 1e-11 * scale) {
            *dy = y;
            *dz = zz;
            return SPALL_OK;
        }
        double h = 1e-9, fa[3], fb[3];
        spall_trb_forces(t, 0, y + h, zz, phi1, NULL, NULL, fa);
        spall_trb_forces(t, 0, y, zz + h, phi1, NULL, NULL, fb);
        double j00 = (fa[1] - f[1]) / h, j01 = (fb[1] - f[1]) / h;
        double j10 = (fa[2] - f[2]) / h, j11 = (fb[2] - f[2]) / h;
        double det = j00 * j11 - j01 * j10;
        if (!(fabs(det) > 0)) {
            zz += t->clearance * 0.1 + 1e-7; /* no roller loaded yet: close the gap */
            continue;
        }
        double sy = -(j11 * r0 - j01 * r1) / det, sz = -(-j10 * r0 + j00 * r1) / det;
        double lam = 1.0, best = fabs(r0) + fabs(r1);
        for (int k = 0; k < 30; k++) {
            spall_trb_forces(t, 0, y + lam * sy, zz + lam * sz, phi1, NULL, NULL, fa);
            if (fabs(fa[1] + fy) + fabs(fa[2] + fz) < best) break;
            lam *= 0.5;
        }
        y += lam * sy;
        zz += lam * sz;
    }
    return SPALL_ERROR(SPALL_ENOCONV, "trb: static equilibrium for fz = %g N, fy = %g N not found", fz, fy);
}

double spall_trb_hmax(const spall_trb *t, double w)
{
    double r = 0.5 * t->d;
    return w < 2.0 * r ? r - sqrt(r * r - 0.25 * w * w) : r;
}

static double sag(double r, double w)
{
    return w < 2.0 * r ? r - sqrt(r * r - 0.25 * w * w) : r;
}

/* Roller defect (Ma et al. 2022; release derived here): seed 002 releases the sag of the ring (ring_diameter =
 * its OD 240 mm / bore 130 mm); the derivation [D] gives roller sag + inner-race sag on the
 * convex inner race and roller sag - outer-race sag on the concave outer race. */
double spall_trb_roller_release(const spall_trb *t, double w, int inner, int mode, double dring)
{
    if (mode == SPALL_RELEASE_RING) return sag(0.5 * dring, w);
    double sr = sag(0.5 * t->d, w);
    return inner ? sr + sag(t->r_in, w) : sr - sag(t->r_out, w);
}
