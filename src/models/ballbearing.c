/* spall: dynamic ball-bearing model with ball degrees of freedom (see
 * include/spall/ballbearing.h; seed S3 = Niu et al. 2014;
 * Harris & Kotzalas 2006 ch. 6; Moazen Ahmadi et al. 2015; Sawalhi & Randall 2011).
 *
 * Frames. For ball j at orbital angle theta: r_hat = (cos, sin, 0), t_hat = (-sin, cos, 0),
 * z_hat. Every contact quantity is computed in the ball's (r, z) plane; ring forces are
 * rotated back to x, y once per ball.
 *
 * Groove-curvature centres (Jones 1960; Harris & Kotzalas 2006 ch. 8). With the rings
 * centred and no load, the ball centre at the pitch radius R_p and z = 0, the outer contact
 * normal n_o = (cos a0, sin a0) in (r, z):
 *     inner centre  (R_p + (f_i - 1/2) D cos a0 - u/2,  (f_i - 1/2) D sin a0)
 *     outer centre  (R_p - (f_o - 1/2) D cos a0 + u/2, -(f_o - 1/2) D sin a0)
 * so that their separation is (A cos a0 - u, A sin a0), A = (f_i + f_o - 1) D: exactly the
 * quasi-static solver's c0 and s0 (src/bearing/quasistatic.c), which is what makes the
 * low-speed steady state reproduce its load distribution. The inner centre moves with
 * the inner ring (x, y, z, tilts gx, gy: small rotation p' = p + g x p), the outer centre
 * with the pedestal (xp, yp). Deflections delta_k = |c_ball - c_k| - (f_k - 1/2) D, unit
 * vectors e_k = (c_ball - c_k)/|.| point from the ball centre to its contact point k.
 *
 * Ball equations (polar, m = ball mass, J = m D^2 / 10):
 *     m (r'' - r theta'^2)     = F_r        (centrifugal force m r theta'^2)
 *     m (r theta'' + 2 r' theta') = F_t
 *     m z''                    = F_z
 *     J wR' = M_r,  J wZ' = M_z             (wT = 0; J theta' wR about t_hat = gyroscopic
 *                                            moment, reacted by transverse contact forces)
 * Traction in the rolling direction at contact k: the ball surface speed
 *     v_b = r theta' + (D/2)(wZ e_r - wR e_z),  the race speed v_r = w_race rho_k,
 *     rho_k = r + (D/2) e_r, contact-point speed v_c = theta' rho_k,
 *     s = (v_b - v_r) / max(|v_b + v_r - 2 v_c| / 2, u_min),  force on ball -mu(s) Q t_hat.
 * Defects (Moazen Ahmadi et al. 2015): while ball j is inside the window of a defect on race k the
 * deflection loses the finite-size drop Delta(s_c) (spall_defect_drop) and, while the ball
 * rides an edge (Delta < depth), the contact normal tilts by psi, sin psi = e / r, e the
 * distance from the ball centre to the edge along the race: the force gets a tangential
 * component Q sin psi that pushes the ball forward at entry (loss of contact) and back at
 * the trailing-edge impact. Window membership is a mode switched by state events. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "models/model_util_impl.h"
#include "spall/ballbearing.h"
#include "spall/contact.h"
#include "spall/defect.h"
#include "spall/quasistatic.h"

#define PI 3.14159265358979323846

enum {
    IX = 0,
    IY,
    IZ,
    IGX,
    IGY,
    IVX,
    IVY,
    IVZ,
    IWX,
    IWY, /* inner ring */
    IPX = 10,
    IPY,
    IPVX,
    IPVY /* pedestal   */
};
enum {
    BT = 0,
    BW,
    BR,
    BVR,
    BZ,
    BVZ,
    BOR,
    BOZ,
    NB
}; /* per ball: theta, theta', r, r', z, z', wR, wZ */

typedef struct bb_contact {
    double q, alpha, slip, delta;
} bb_contact;

typedef struct ballbearing {
    spall_ballbearing_params p;
    int z;                         /* balls                                       */
    size_t nb0;                    /* first ball state                            */
    size_t n;                      /* state size                                  */
    double mb, jb, d, rp;          /* ball mass, inertia, diameter, pitch radius  */
    double ki, ko;                 /* contact constants, N/m^1.5                  */
    double gi, go;                 /* (f - 1/2) D                                 */
    double ric0, zic0, roc0, zoc0; /* unloaded groove-curvature centres     */
    double ri_inertia;             /* inner-ring transverse inertia               */
    double mu_peak;                /* peak traction (cap of the gyroscopic reaction) */
    double wc0;                    /* nominal cage speed (kinematics), rad/s     */
    /* defects */
    spall_defect_geom geom[SPALL_BB_MAX_DEFECTS];
    double half[SPALL_BB_MAX_DEFECTS];     /* half-angle of the window, rad     */
    double rrace[SPALL_BB_MAX_DEFECTS];    /* race radius the width is measured on */
    double dir[SPALL_BB_MAX_DEFECTS];      /* +1: balls travel +theta relative to the race */
    double cos_half[SPALL_BB_MAX_DEFECTS]; /* cos(half)                              */
    double g_eps[SPALL_BB_MAX_DEFECTS];    /* |g| below which the event mode decides */
    unsigned char inside[SPALL_BB_MAX_DEFECTS][SPALL_BB_MAX_BALLS];
    /* last evaluation, for outputs */
    bb_contact ci[SPALL_BB_MAX_BALLS], co[SPALL_BB_MAX_BALLS];
    double y0[]; /* initial state [n], then scratch [n] (allocated with the struct) */
} ballbearing;

/* names */
typedef struct bb_names {
    char **names;
    const char **cnames, **cunits;
    spall_output_info *out;
    size_t n_out;
    double *bound;
} bb_names;

typedef struct bb_self {
    ballbearing *m;
    bb_names nm;
} bb_self;

static inline double wrap_pi(double a)
{
    a = fmod(a, 2.0 * PI);
    if (a > PI) a -= 2.0 * PI;
    if (a < -PI) a += 2.0 * PI;
    return a;
}

/* Angle of defect k's centre at time t. */
static inline double defect_angle(const ballbearing *m, size_t k, double t)
{
    const spall_bb_defect *d = &m->p.defects[k];
    return d->race == 0 ? d->centre + m->p.omega_s * t : d->centre;
}

/* Geometry of one ball's two contacts. Outputs the loads along the normals (with contact
 * damping), the unit vectors and the deflections. Returns nothing; q = 0 when open. */
typedef struct ball_geo {
    double eir, eiz, eor, eoz; /* unit vectors ball centre -> contact */
    double di, dop;            /* deflections, m                      */
    double ddi, ddo;           /* deflection rates, m/s               */
} ball_geo;

/* Steps of one evaluation (see the file comment):
 *  1. rings: inner ring (x, y, z, tilts) and pedestal;
 *  2. per ball: curvature centres at the ball's azimuth, deflections, contact angles;
 *     defect drop and edge normal; Hertz loads with contact damping; traction from the
 *     slide-to-roll ratio; transverse reaction of the gyroscopic moment; cage pocket;
 *     ball accelerations; forces and moments on the rings;
 *  3. ring accelerations (inner ring under the applied loads, pedestal on its springs). */
static int rhs(double t, const double *y, double *dy, void *ctx)
{
    ballbearing *m = (ballbearing *)ctx;
    const spall_ballbearing_params *p = &m->p;
    const double D = m->d, hD = 0.5 * D;
    const double xi = y[IX], yi = y[IY], zi = y[IZ], gx = y[IGX], gy = y[IGY];
    const double vxi = y[IVX], vyi = y[IVY], vzi = y[IVZ], wgx = y[IWX], wgy = y[IWY];
    const double xp = y[IPX], yp = y[IPY], vxp = y[IPVX], vyp = y[IPVY];
    double Fx = 0, Fy = 0, Fz = 0, Mx = 0, My = 0; /* on the inner ring from the balls */
    double Px = 0, Py = 0;                         /* on the outer ring from the balls */
    double cage_torque = 0.0;
    const double ws = p->omega_s;
    const int cage = p->cage;
    const double thc = cage ? y[SPALL_BB_NRING] : 0.0, wc = cage ? y[SPALL_BB_NRING + 1] : 0.0;
    for (int j = 0; j < m->z; j++) {
        const double *b = y + m->nb0 + (size_t)NB * j;
        double *db = dy + m->nb0 + (size_t)NB * j;
        const double th = b[BT], w = b[BW], r = b[BR], vr = b[BVR], zb = b[BZ], vz = b[BVZ];
        const double wR = b[BOR], wZ = b[BOZ];
        const double c = cos(th), s = sin(th);
        /* inner groove centre: ring translation + small rotation g x p of (ric0 r_hat + zic0 z_hat)
         */
        const double ui = xi * c + yi * s, ti = -xi * s + yi * c;
        const double tilt_z = m->ric0 * (gx * s - gy * c);
        const double ric = m->ric0 + ui + m->zic0 * (gy * c - gx * s);
        const double zic = m->zic0 + zi + tilt_z;
        const double vric = vxi * c + vyi * s + w * ti + m->zic0 * (wgy * c - wgx * s);
        const double vzic = vzi + m->ric0 * (wgx * s - wgy * c);
        const double up = xp * c + yp * s, tp = -xp * s + yp * c;
        const double roc = m->roc0 + up, zoc = m->zoc0;
        const double vroc = vxp * c + vyp * s + w * tp;
        /* contact vectors and deflections */
        double air = r - ric, aiz = zb - zic, Li = hypot(air, aiz);
        double aor = r - roc, aoz = zb - zoc, Lo = hypot(aor, aoz);
        double eir = air / Li, eiz = aiz / Li, eor = aor / Lo, eoz = aoz / Lo;
        double di = Li - m->gi, dop = Lo - m->go;
        double ddi = eir * (vr - vric) + eiz * (vz - vzic);
        double ddo = eor * (vr - vroc) + eoz * vz;
        /* relative speed across the normal, along tau = (-e_z, e_r): the ball rocking in the groove
         */
        double vti = -eiz * (vr - vric) + eir * (vz - vzic);
        double vto = -eoz * (vr - vroc) + eor * vz;
        /* defects: drop and edge contact. While the ball rides an edge at distance e (along
         * the race) from its centre, the contact is at the edge point E: its normal runs
         * from E through the ball centre, and the penetration along it is exactly
         * r - |c - E| = r - sqrt(e^2 + h^2), with h = r - delta0 the height of the centre
         * above the race surface (delta0 = the deflection without the defect) and
         * sin psi = e / |c - E| (Moazen Ahmadi et al. 2015, contact normal through the edge). The
         * drop form delta0 - Delta(e), Delta = r - sqrt(r^2 - e^2), agrees with it only to
         * first order: it overstates the penetration by 1/cos psi. */
        double sin_i = 0.0, sin_o = 0.0; /* signed sin psi of the force on the ball along t_hat */
        double e_edge[2] = {-1.0, -1.0}, sg_edge[2] = {0.0, 0.0}; /* inner, outer */
        double edot[2] = {0.0, 0.0}; /* rate of the edge distance, m/s */
        for (size_t k = 0; k < p->n_defects; k++) {
            /* inside the window: the mode set by the state events, except farther than
             * 1e-7 rad from an edge, where the geometry decides (so a fixed-step run that
             * does not stop at events still sees the defect) */
            double rel0 = wrap_pi(th - defect_angle(m, k, t));
            double g = cos(rel0) - m->cos_half[k];
            int in = fabs(g) < m->g_eps[k] ? m->inside[k][j] : g > 0.0;
            if (!in) continue;
            double rel = m->dir[k] * rel0;
            double sc = (rel + m->half[k]) * m->rrace[k];
            double L = m->geom[k].length;
            if (sc < 0.0) sc = 0.0;
            if (sc > L) sc = L;
            double drop = spall_defect_drop(&m->geom[k], sc);
            int race = p->defects[k].race == 0 ? 0 : 1;
            if (drop < m->geom[k].depth * (1.0 - 1e-12)) {
                /* riding an edge: leading half, the edge is behind -> pushed forward in the
                 * travel direction; trailing half -> pushed back */
                double edge = fmin(sc, L - sc);
                double scdot = m->dir[k] * (w - (race == 0 ? p->omega_s : 0.0)) * m->rrace[k];
                e_edge[race] = fmin(edge, hD);
                sg_edge[race] = (sc > 0.5 * L ? -1.0 : 1.0) * m->dir[k];
                edot[race] = sc > 0.5 * L ? -scdot : scdot;
            } else {
                /* on the bottom: the deflection loses the full depth */
                if (race == 0)
                    di -= drop;
                else
                    dop -= drop;
            }
        }
        for (int rc = 0; rc < 2; rc++) {
            if (e_edge[rc] < 0.0) continue;
            double *dl = rc == 0 ? &di : &dop, *ddl = rc == 0 ? &ddi : &ddo;
            double e = e_edge[rc], hc = hD - *dl, Lc = hypot(e, hc);
            *dl = hD - Lc;
            /* its rate: d/dt (r - sqrt(e^2 + h^2)) = (h delta0' - e e') / |c - E|; the
             * e e' term is the ball's approach to (or retreat from) the edge, v sin psi */
            *ddl = (hc * *ddl - e * edot[rc]) / Lc;
            if (rc == 0)
                sin_i += sg_edge[rc] * e / Lc;
            else
                sin_o += sg_edge[rc] * e / Lc;
        }
        double qi = 0.0, qo = 0.0;
        if (di > 0.0) {
            qi = m->ki * di * sqrt(di) + p->contact_damping * ddi;
            if (qi < 0.0) qi = 0.0;
        }
        if (dop > 0.0) {
            qo = m->ko * dop * sqrt(dop) + p->contact_damping * ddo;
            if (qo < 0.0) qo = 0.0;
        }
        double cpi = sqrt(fmax(0.0, 1.0 - sin_i * sin_i)),
               cpo = sqrt(fmax(0.0, 1.0 - sin_o * sin_o));
        /* traction (rolling direction) */
        double rhoi = r + hD * eir, rhoo = r + hD * eor;
        double vbi = r * w + hD * (wZ * eir - wR * eiz), vbo = r * w + hD * (wZ * eor - wR * eoz);
        double vri = ws * rhoi, vro = 0.0;
        double uei = 0.5 * fabs(vbi + vri - 2.0 * w * rhoi),
               ueo = 0.5 * fabs(vbo + vro - 2.0 * w * rhoo);
        if (uei < p->u_min) uei = p->u_min;
        if (ueo < p->u_min) ueo = p->u_min;
        double si = (vbi - vri) / uei, so = (vbo - vro) / ueo;
        double fti = qi > 0.0 ? -spall_traction_mu(&p->traction, si) * qi : 0.0;
        double fto = qo > 0.0 ? -spall_traction_mu(&p->traction, so) * qo : 0.0;
        /* gyroscopic moment J theta' wR about t_hat, reacted half at each contact by transverse
         * forces F tau_k, tau_k = (-e_z, e_r): F = -M/D each, capped at mu_peak Q_k */
        double gti = 0.0, gto = 0.0;
        if (p->gyroscopic) {
            double Mg = m->jb * w * wR;
            double f = -Mg / D;
            double capi = m->mu_peak * qi, capo = m->mu_peak * qo;
            gti = f > capi ? capi : (f < -capi ? -capi : f);
            gto = f > capo ? capo : (f < -capo ? -capo : f);
        }
        /* viscous damping of the rocking across the normal, on loaded contacts (chosen: the
         * same coefficient as along the normal; it damps the weak groove-curvature mode) */
        if (qi > 0.0) gti -= p->contact_damping * vti;
        if (qo > 0.0) gto -= p->contact_damping * vto;
        /* forces on the ball in (r, t, z) */
        double Fir = -qi * cpi * eir - gti * eiz, Fiz = -qi * cpi * eiz + gti * eir;
        double For = -qo * cpo * eor - gto * eoz, Foz = -qo * cpo * eoz + gto * eor;
        double Fit = fti + qi * sin_i, Fot = fto + qo * sin_o;
        double fcage = 0.0;
        if (cage) {
            double pocket = thc + 2.0 * PI * j / m->z;
            double arc = m->rp * wrap_pi(th - pocket);
            double pen = fabs(arc) - p->cage_clearance;
            if (pen > 0.0) {
                double sg = arc > 0.0 ? 1.0 : -1.0;
                double f = p->cage_stiffness * pen + p->cage_damping * sg * m->rp * (w - wc);
                if (f < 0.0) f = 0.0;
                fcage = -sg * f;
                cage_torque += sg * f * m->rp;
            }
        }
        double Fr = Fir + For, Ft = Fit + Fot + fcage, Fzb = Fiz + Foz;
        /* moments on the ball: rolling traction at (D/2) e_k: (D/2) f (e_r z_hat - e_z r_hat) */
        double Mr = -hD * (fti * eiz + fto * eoz), Mz = hD * (fti * eir + fto * eor);
        db[BT] = w;
        db[BW] = (Ft / m->mb - 2.0 * vr * w) / r;
        db[BR] = vr;
        db[BVR] = Fr / m->mb + r * w * w;
        db[BZ] = vz;
        db[BVZ] = Fzb / m->mb;
        db[BOR] = Mr / m->jb;
        db[BOZ] = Mz / m->jb;
        /* reactions on the inner ring at its contact point (local r, t, z) */
        double gr = -Fir, gt = -Fit, gz = -Fiz;
        double rho = rhoi, h = zb + hD * eiz - zi;
        double mr = -h * gt, mt = h * gr - rho * gz;
        Fx += gr * c - gt * s;
        Fy += gr * s + gt * c;
        Fz += gz;
        Mx += mr * c - mt * s;
        My += mr * s + mt * c;
        /* on the outer ring */
        double orr = -For, ot = -Fot;
        Px += orr * c - ot * s;
        Py += orr * s + ot * c;
        m->ci[j].q = qi;
        m->co[j].q = qo;
        m->ci[j].alpha = atan2(-eiz, -eir);
        m->co[j].alpha = atan2(eoz, eor);
        m->ci[j].slip = si;
        m->co[j].slip = so;
        m->ci[j].delta = di;
        m->co[j].delta = dop;
    }
    const double fxa = p->fr * cos(p->load_angle), fya = p->fr * sin(p->load_angle);
    dy[IX] = vxi;
    dy[IY] = vyi;
    dy[IZ] = vzi;
    dy[IGX] = wgx;
    dy[IGY] = wgy;
    dy[IVX] = (fxa + Fx) / p->inner_mass;
    dy[IVY] = (fya + Fy) / p->inner_mass;
    dy[IVZ] = (p->fa + Fz) / p->inner_mass;
    dy[IWX] = p->tilt_fixed ? 0.0 : (p->mx + Mx) / m->ri_inertia;
    dy[IWY] = p->tilt_fixed ? 0.0 : (p->my + My) / m->ri_inertia;
    dy[IPX] = vxp;
    dy[IPY] = vyp;
    dy[IPVX] = (Px - p->ped_kx * xp - p->ped_cx * vxp) / p->ped_mass;
    dy[IPVY] = (Py - p->ped_ky * yp - p->ped_cy * vyp) / p->ped_mass;
    if (cage) {
        dy[SPALL_BB_NRING] = wc;
        dy[SPALL_BB_NRING + 1] = cage_torque / (p->cage_mass * m->rp * m->rp);
    }
    return 0;
}

/* ---- state events: defect windows. g = cos(rel) - cos(half) > 0 inside. */
static void events(double t, const double *y, double *g, void *ctx)
{
    ballbearing *m = (ballbearing *)ctx;
    size_t e = 0;
    for (size_t k = 0; k < m->p.n_defects; k++) {
        double a = defect_angle(m, k, t), ch = cos(m->half[k]);
        for (int j = 0; j < m->z; j++)
            g[e++] = cos(y[m->nb0 + (size_t)NB * j + BT] - a) - ch;
    }
}

/* At event e (ball j, defect k) the ball enters the window when g is increasing. */
static int on_event(double t, double *y, size_t e, void *ctx)
{
    ballbearing *m = (ballbearing *)ctx;
    size_t k = e / (size_t)m->z;
    int j = (int)(e % (size_t)m->z);
    const double *b = y + m->nb0 + (size_t)NB * j;
    double rate = b[BW] - (m->p.defects[k].race == 0 ? m->p.omega_s : 0.0);
    double rel = b[BT] - defect_angle(m, k, t);
    double g = cos(rel) - cos(m->half[k]);
    double dg = -sin(rel) * rate;
    if (fabs(g) < 1e-9)
        m->inside[k][j] = dg > 0.0;
    else
        m->inside[k][j] = g > 0.0;
    return 0;
}

static void set_modes(ballbearing *m, double t, const double *y)
{
    for (size_t k = 0; k < m->p.n_defects; k++) {
        double a = defect_angle(m, k, t);
        for (int j = 0; j < m->z; j++)
            m->inside[k][j] = cos(y[m->nb0 + (size_t)NB * j + BT] - a) > cos(m->half[k]);
    }
}

/* ---- starting equilibrium.
 * Steps: 1. the quasi-static solver (Jones, no speed effects) gives the inner-ring x, y, z;
 * the pedestal sits at F/k_p; 2. each ball: 2-D Newton for (r, z) on the Hertz + centrifugal
 * balance at its pure-rolling orbital speed with the rings held; 3. Newton on the inner-ring
 * x, y, z (finite-difference Jacobian) so that the ring is in equilibrium too, repeating 2;
 * 4. ball speeds from pure rolling at both contacts with no spin about the outer normal
 * (outer-race control, Jones): theta' = w_s rho_i / (r (1 + cos(a_i - a_o))). */
static void ball_equilibrium(const ballbearing *m, const double ring[3], const double ped[2],
                             double th, double w, double *rb, double *zb)
{
    const double c = cos(th), s = sin(th);
    const double ric = m->ric0 + ring[0] * c + ring[1] * s + m->zic0 * (ring[4] * c - ring[3] * s);
    const double zic = m->zic0 + ring[2] + m->ric0 * (ring[3] * s - ring[4] * c);
    const double roc = m->roc0 + ped[0] * c + ped[1] * s, zoc = m->zoc0;
    double r = *rb, z = *zb;
    for (int it = 0; it < 100; it++) {
        double f[2], J[2][2] = {{0, 0}, {0, 0}};
        f[0] = m->mb * r * w * w;
        f[1] = 0.0;
        J[0][0] = m->mb * w * w;
        const double cr[2] = {ric, roc}, cz[2] = {zic, zoc}, g0[2] = {m->gi, m->go},
                     kk[2] = {m->ki, m->ko};
        for (int q = 0; q < 2; q++) {
            double ar = r - cr[q], az = z - cz[q], L = hypot(ar, az), er = ar / L, ez = az / L;
            double dl = L - g0[q];
            if (dl <= 0.0) continue;
            double Q = kk[q] * dl * sqrt(dl), dQ = 1.5 * kk[q] * sqrt(dl);
            f[0] -= Q * er;
            f[1] -= Q * ez;
            /* d(Q e)/d(r,z) = dQ e e^T + Q (I - e e^T)/L */
            double e2[2] = {er, ez};
            for (int a = 0; a < 2; a++)
                for (int bq = 0; bq < 2; bq++)
                    J[a][bq] -= dQ * e2[a] * e2[bq] + Q * ((a == bq) - e2[a] * e2[bq]) / L;
        }
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        if (!(fabs(det) > 0.0)) {
            /* not in contact with either race: move outward (centrifugal) or centre */
            if (w != 0.0)
                r += 1e-7;
            else
                break;
            continue;
        }
        double dr = -(J[1][1] * f[0] - J[0][1] * f[1]) / det;
        double dz = -(-J[1][0] * f[0] + J[0][0] * f[1]) / det;
        double lim = 2e-6;
        if (fabs(dr) > lim) dr = dr > 0 ? lim : -lim;
        if (fabs(dz) > lim) dz = dz > 0 ? lim : -lim;
        r += dr;
        z += dz;
        if (fabs(dr) < 1e-15 && fabs(dz) < 1e-15) break;
    }
    *rb = r;
    *zb = z;
}

/* Residual of the inner ring (forces x, y, z and moments x, y) with every ball in its own
 * equilibrium; ring = (x, y, z, gx, gy). */
static void ring_residual(ballbearing *m, const double ring[5], const double ped[2], double *rb,
                          double *zb, double res[5])
{
    const spall_ballbearing_params *p = &m->p;
    res[0] = p->fr * cos(p->load_angle);
    res[1] = p->fr * sin(p->load_angle);
    res[2] = p->fa;
    res[3] = p->mx;
    res[4] = p->my;
    for (int j = 0; j < m->z; j++) {
        double th = 2.0 * PI * j / m->z;
        ball_equilibrium(m, ring, ped, th, m->wc0, &rb[j], &zb[j]);
        double c = cos(th), s = sin(th);
        double ric = m->ric0 + ring[0] * c + ring[1] * s + m->zic0 * (ring[4] * c - ring[3] * s);
        double zic = m->zic0 + ring[2] + m->ric0 * (ring[3] * s - ring[4] * c);
        double ar = rb[j] - ric, az = zb[j] - zic, L = hypot(ar, az), dl = L - m->gi;
        if (dl <= 0.0) continue;
        double Q = m->ki * dl * sqrt(dl);
        /* force on the inner ring: + Q e_i at the contact point (as in rhs) */
        double gr = Q * ar / L, gz = Q * az / L;
        double rho = rb[j] + 0.5 * m->d * ar / L, h = zb[j] + 0.5 * m->d * az / L - ring[2];
        double mr = 0.0, mt = h * gr - rho * gz;
        res[0] += gr * c;
        res[1] += gr * s;
        res[2] += gz;
        res[3] += mr * c - mt * s;
        res[4] += mr * s + mt * c;
    }
}

/* Solve the dim x dim system A x = b by Gaussian elimination with partial pivoting. */
static int solve_dense(int dim, double A[5][5], double b[5], double x[5])
{
    for (int c = 0; c < dim; c++) {
        int piv = c;
        for (int i = c + 1; i < dim; i++)
            if (fabs(A[i][c]) > fabs(A[piv][c])) piv = i;
        if (!(fabs(A[piv][c]) > 0.0)) return -1;
        for (int j = 0; j < dim; j++) {
            double t = A[c][j];
            A[c][j] = A[piv][j];
            A[piv][j] = t;
        }
        double t = b[c];
        b[c] = b[piv];
        b[piv] = t;
        for (int i = c + 1; i < dim; i++) {
            double f = A[i][c] / A[c][c];
            for (int j = c; j < dim; j++)
                A[i][j] -= f * A[c][j];
            b[i] -= f * b[c];
        }
    }
    for (int i = dim - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < dim; j++)
            s -= A[i][j] * x[j];
        x[i] = s / A[i][i];
    }
    return 0;
}

static spall_status start_state(ballbearing *m, double *y)
{
    const spall_ballbearing_params *p = &m->p;
    memset(y, 0, m->n * sizeof *y);
    spall_quasistatic_input in;
    spall_quasistatic_init(&in, &p->bearing);
    in.fr = p->fr;
    in.fr_angle = p->load_angle;
    in.fa = p->fa;
    in.k = spall_contact_combine(m->ki, m->ko, 1.5);
    in.n = 1.5;
    spall_quasistatic_result qs;
    double ring[5] = {0, 0, 0, 0, 0};
    if (p->fr > 0.0 || p->fa != 0.0) {
        spall_status st = spall_quasistatic_solve(&p->bearing, &in, &qs);
        if (st) return st;
        ring[0] = qs.x;
        ring[1] = qs.y;
        ring[2] = qs.z;
    }
    double ped[2] = {p->fr * cos(p->load_angle) / p->ped_kx,
                     p->fr * sin(p->load_angle) / p->ped_ky};
    ring[0] += ped[0];
    ring[1] += ped[1];
    double rb[SPALL_BB_MAX_BALLS], zb[SPALL_BB_MAX_BALLS];
    for (int j = 0; j < m->z; j++) {
        rb[j] = m->rp;
        zb[j] = 0.0;
    }
    const int dim = p->tilt_fixed ? 3 : 5;
    double res[5];
    double scale = fmax(1.0, fabs(p->fr) + fabs(p->fa));
    for (int it = 0; it < 40; it++) {
        ring_residual(m, ring, ped, rb, zb, res);
        double rn = 0.0;
        for (int a = 0; a < dim; a++)
            rn += fabs(res[a]) / (a < 3 ? 1.0 : m->rp);
        if (rn < 1e-9 * scale) break;
        double J[5][5];
        for (int a = 0; a < dim; a++) {
            double rr[5], r2[5];
            memcpy(rr, ring, sizeof rr);
            double h = a < 3 ? 1e-9 : 1e-9 / m->rp;
            rr[a] += h;
            double rb2[SPALL_BB_MAX_BALLS], zb2[SPALL_BB_MAX_BALLS];
            memcpy(rb2, rb, sizeof rb2);
            memcpy(zb2, zb, sizeof zb2);
            ring_residual(m, rr, ped, rb2, zb2, r2);
            for (int bq = 0; bq < dim; bq++)
                J[bq][a] = (r2[bq] - res[bq]) / h;
        }
        /* a tiny Levenberg term keeps a direction without stiffness (an unloaded tilt) solvable */
        double tr = 0.0;
        for (int a = 0; a < dim; a++)
            tr += fabs(J[a][a]);
        for (int a = 0; a < dim; a++)
            J[a][a] -= 1e-10 * tr / dim;
        double rhsv[5], d[5];
        for (int a = 0; a < dim; a++)
            rhsv[a] = -res[a];
        if (solve_dense(dim, J, rhsv, d)) break;
        for (int a = 0; a < dim; a++) {
            double lim = a < 3 ? 5e-6 : 5e-6 / m->rp;
            if (fabs(d[a]) > lim) d[a] = d[a] > 0 ? lim : -lim;
            ring[a] += d[a];
        }
    }
    y[IGX] = ring[3];
    y[IGY] = ring[4];
    y[IX] = ring[0];
    y[IY] = ring[1];
    y[IZ] = ring[2];
    y[IPX] = ped[0];
    y[IPY] = ped[1];
    for (int j = 0; j < m->z; j++) {
        double th = 2.0 * PI * j / m->z, c = cos(th), s = sin(th);
        double *b = y + m->nb0 + (size_t)NB * j;
        double ric = m->ric0 + ring[0] * c + ring[1] * s + m->zic0 * (ring[4] * c - ring[3] * s);
        double zic = m->zic0 + ring[2] + m->ric0 * (ring[3] * s - ring[4] * c);
        double roc = m->roc0 + ped[0] * c + ped[1] * s;
        double ar = rb[j] - ric, az = zb[j] - zic, Li = hypot(ar, az);
        double br = rb[j] - roc, bz = zb[j] - m->zoc0, Lo = hypot(br, bz);
        double ai = atan2(-az / Li, -ar / Li), ao = atan2(bz / Lo, br / Lo);
        double rhoi = rb[j] + 0.5 * m->d * ar / Li;
        double w = p->omega_s * rhoi / (rb[j] * (1.0 + cos(ai - ao)));
        double wspin = -2.0 * rb[j] * w / m->d;
        b[BT] = th;
        b[BW] = w;
        b[BR] = rb[j];
        b[BZ] = zb[j];
        b[BOR] = -wspin * sin(ao);
        b[BOZ] = wspin * cos(ao);
    }
    if (p->cage) {
        double ws = 0;
        for (int j = 0; j < m->z; j++)
            ws += y[m->nb0 + (size_t)NB * j + BW];
        y[SPALL_BB_NRING] = 0.0;
        y[SPALL_BB_NRING + 1] = ws / m->z;
    }
    return SPALL_OK;
}

/* ---- outputs */
enum { O_AX = 0, O_AY, O_PX, O_PY, O_XI, O_YI, O_ZI, O_CAGE, O_QMAX, O_NL, O_NFIX };
#define O_PERBALL 7 /* Qi, Qo, alpha_i, alpha_o, w_orb, s_i, s_o */

static int outputs(spall_model *mm, double t, const double *y, double *out)
{
    bb_self *self = (bb_self *)mm->self;
    ballbearing *m = self->m;
    double *dy = m->y0 + m->n; /* scratch */
    int rc = rhs(t, y, dy, m);
    if (rc) return rc;
    out[O_AX] = dy[IPVX];
    out[O_AY] = dy[IPVY];
    out[O_PX] = y[IPX];
    out[O_PY] = y[IPY];
    out[O_XI] = y[IX];
    out[O_YI] = y[IY];
    out[O_ZI] = y[IZ];
    double ws = 0.0, qmax = 0.0;
    int nl = 0;
    for (int j = 0; j < m->z; j++) {
        ws += y[m->nb0 + (size_t)NB * j + BW];
        double q = fmax(m->ci[j].q, m->co[j].q);
        if (m->ci[j].q > 0.0) nl++;
        if (q > qmax) qmax = q;
    }
    out[O_CAGE] = m->p.cage ? y[SPALL_BB_NRING + 1] : ws / m->z;
    out[O_QMAX] = qmax;
    out[O_NL] = nl;
    int nball = m->p.ball_outputs ? m->z : 1;
    for (int j = 0; j < nball; j++) {
        double *o = out + O_NFIX + (size_t)O_PERBALL * j;
        o[0] = m->ci[j].q;
        o[1] = m->co[j].q;
        o[2] = m->ci[j].alpha;
        o[3] = m->co[j].alpha;
        o[4] = y[m->nb0 + (size_t)NB * j + BW];
        o[5] = m->ci[j].slip;
        o[6] = m->co[j].slip;
    }
    return 0;
}

static void init_state(const spall_model *mm, double *y)
{
    const bb_self *self = (const bb_self *)mm->self;
    memcpy(y, self->m->y0, self->m->n * sizeof *y);
    set_modes(self->m, 0.0, y);
}

static void free_names(bb_names *nm, size_t n)
{
    if (nm->names)
        for (size_t i = 0; i < n; i++)
            free(nm->names[i]);
    free(nm->names);
    free(nm->cnames);
    free(nm->cunits);
    free(nm->out);
    free(nm->bound);
}

static void destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    bb_self *self = (bb_self *)mm->self;
    free_names(&self->nm, self->m ? self->m->n : 0);
    free(self->m);
    free(self);
    mm->self = NULL;
}

void spall_ballbearing_params_default(spall_ballbearing_params *p)
{
    memset(p, 0, sizeof *p);
    spall_catalogue_find("h7018c", &p->bearing);
    p->omega_s = 6000.0 * 2.0 * PI / 60.0;
    p->inner_mass = 0.5; /* chosen (S3 Table 1 not in the seed) */
    p->inner_inertia = 0.0;
    /* pedestal (outer ring included) mass and damping: not in S3; fitted to S3 Table 3 f_el at
     * k_p = 5e6 and 5e7 N/m (380.4, 1038 Hz), f_el = peak of the pedestal-acceleration
     * response (spall_ballbearing_resonances), with inner_mass = 0.5 kg and the H7018C */
    p->ped_mass = 0.605;            /* fitted (see above) */
    p->ped_kx = p->ped_ky = 15e6;   /* seed S3 */
    p->ped_cx = p->ped_cy = 1750.0; /* fitted (see above) */
    p->contact_damping =
        800.0; /* chosen: ~5e-6 s x the contact stiffness at the H7018C test load */
    const spall_traction_curve *tc = NULL;
    spall_traction_find("illustrative-a", &tc);
    p->traction = *tc;
    p->u_min = 0.5; /* chosen */
    p->gyroscopic = 1;
    p->cage = 0;
    p->cage_mass = 0.1;         /* chosen */
    p->cage_clearance = 0.1e-3; /* chosen */
    p->cage_stiffness = 1e7;    /* chosen */
    p->cage_damping = 20.0;     /* chosen */
}

static spall_status check(const char *what, double v, double lo, double hi)
{
    if (!isfinite(v) || v < lo || v > hi)
        return SPALL_ERROR(SPALL_ERANGE, "ballbearing: %s = %g is outside [%g, %g]", what, v, lo,
                           hi);
    return SPALL_OK;
}

size_t spall_ballbearing_ball_index(const spall_model *mm, int j)
{
    const bb_self *self = (const bb_self *)mm->self;
    return self->m->nb0 + (size_t)NB * (size_t)j;
}

spall_status spall_ballbearing_ball_state(spall_model *mm, double t, const double *y, int j,
                                          spall_bb_ball_state *out)
{
    bb_self *self = (bb_self *)mm->self;
    ballbearing *m = self->m;
    if (j < 0 || j >= m->z)
        return SPALL_ERROR(SPALL_ERANGE, "ballbearing: ball %d outside 0..%d", j, m->z - 1);
    rhs(t, y, m->y0 + m->n, m);
    out->qi = m->ci[j].q;
    out->qo = m->co[j].q;
    out->alpha_i = m->ci[j].alpha;
    out->alpha_o = m->co[j].alpha;
    out->si = m->ci[j].slip;
    out->so = m->co[j].slip;
    out->orbit_speed = y[m->nb0 + (size_t)NB * j + BW];
    return SPALL_OK;
}

static char *dupf(const char *fmt, int j)
{
    char buf[32];
    snprintf(buf, sizeof buf, fmt, j);
    size_t l = strlen(buf) + 1;
    char *s = malloc(l);
    if (s) memcpy(s, buf, l);
    return s;
}

/* Steps: validate; contact constants (contact.h, nominal angle, as quasistatic.c);
 * curvature centres; defect windows; the starting equilibrium; names and outputs. */
spall_status spall_ballbearing_create(const spall_ballbearing_params *p, spall_model *mm)
{
    spall_status st;
    if (!p || !mm) return SPALL_ERROR(SPALL_EINVAL, "ballbearing: NULL argument");
    memset(mm, 0, sizeof *mm);
    const spall_bearing *b = &p->bearing;
    if ((st = spall_bearing_validate(b))) return st;
    if (!spall_bearing_is_ball(b) || b->rows != 1)
        return SPALL_ERROR(SPALL_EINVAL,
                           "ballbearing: bearing %s is a %d-row %s bearing; the model is for "
                           "single-row ball bearings",
                           b->name, b->rows, spall_bearing_kind_str(b->kind));
    if (b->z > SPALL_BB_MAX_BALLS)
        return SPALL_ERROR(SPALL_ERANGE, "ballbearing: %d balls, at most %d", b->z,
                           SPALL_BB_MAX_BALLS);
    if ((st = check("shaft speed (rad/s)", p->omega_s, -1e5, 1e5))) return st;
    if ((st = check("radial load (N)", p->fr, 0.0, 1e7))) return st;
    if ((st = check("axial load (N)", p->fa, -1e7, 1e7))) return st;
    if ((st = check("moment m_x (N m)", p->mx, -1e6, 1e6))) return st;
    if ((st = check("moment m_y (N m)", p->my, -1e6, 1e6))) return st;
    if ((st = check("load angle (rad)", p->load_angle, -10.0, 10.0))) return st;
    if ((st = check("inner ring mass (kg)", p->inner_mass, 1e-6, 1e4))) return st;
    if ((st = check("inner ring inertia (kg m^2)", p->inner_inertia, 0.0, 1e3))) return st;
    if ((st = check("pedestal mass (kg)", p->ped_mass, 1e-6, 1e4))) return st;
    if ((st = check("pedestal stiffness x (N/m)", p->ped_kx, 1.0, 1e13))) return st;
    if ((st = check("pedestal stiffness y (N/m)", p->ped_ky, 1.0, 1e13))) return st;
    if ((st = check("pedestal damping x (N s/m)", p->ped_cx, 0.0, 1e9))) return st;
    if ((st = check("pedestal damping y (N s/m)", p->ped_cy, 0.0, 1e9))) return st;
    if ((st = check("contact damping (N s/m)", p->contact_damping, 0.0, 1e7))) return st;
    if ((st = check("entrainment floor u_min (m/s)", p->u_min, 1e-6, 1e3))) return st;
    if (p->cage) {
        if ((st = check("cage mass (kg)", p->cage_mass, 1e-6, 1e3))) return st;
        if ((st = check("cage clearance (m)", p->cage_clearance, 0.0, 1e-2))) return st;
        if ((st = check("cage stiffness (N/m)", p->cage_stiffness, 0.0, 1e12))) return st;
        if ((st = check("cage damping (N s/m)", p->cage_damping, 0.0, 1e6))) return st;
    }
    if (p->n_defects > SPALL_BB_MAX_DEFECTS)
        return SPALL_ERROR(SPALL_ERANGE, "ballbearing: %zu defects, at most %d", p->n_defects,
                           SPALL_BB_MAX_DEFECTS);
    int z = b->z;
    size_t nb0 = SPALL_BB_NRING + (p->cage ? 2 : 0);
    size_t n = nb0 + (size_t)NB * z;
    ballbearing *m = calloc(1, sizeof *m + 2 * n * sizeof(double));
    bb_self *self = calloc(1, sizeof *self);
    if (!m || !self) {
        free(m);
        free(self);
        return SPALL_ERROR(SPALL_ENOMEM, "ballbearing: out of memory");
    }
    self->m = m;
    m->p = *p;
    m->z = z;
    m->nb0 = nb0;
    m->n = n;
    m->d = b->d;
    m->rp = 0.5 * b->dm;
    m->mb = spall_bearing_element_mass(b);
    m->jb = m->mb * b->d * b->d / 10.0;
    if (p->k_i > 0 && p->k_o > 0) {
        m->ki = p->k_i;
        m->ko = p->k_o;
    } else {
        spall_contact_stiffness ks;
        if ((st = spall_contact_stiffness_compute(b, "hertz", b->alpha, &ks))) goto fail;
        m->ki = ks.k_i;
        m->ko = ks.k_o;
    }
    m->gi = (b->fi - 0.5) * b->d;
    m->go = (b->fo - 0.5) * b->d;
    double ca = cos(b->alpha), sa = sin(b->alpha);
    m->ric0 = m->rp + m->gi * ca - 0.5 * b->clearance;
    m->zic0 = m->gi * sa;
    m->roc0 = m->rp - m->go * ca + 0.5 * b->clearance;
    m->zoc0 = -m->go * sa;
    m->ri_inertia = p->inner_inertia > 0
                        ? p->inner_inertia
                        : 0.5 * p->inner_mass * (m->rp - 0.5 * b->d) * (m->rp - 0.5 * b->d);
    spall_traction_peak(&p->traction, NULL, &m->mu_peak);
    double gam = b->d * ca / b->dm;
    m->wc0 = 0.5 * p->omega_s * (1.0 - gam);
    for (size_t k = 0; k < p->n_defects; k++) {
        const spall_bb_defect *d = &p->defects[k];
        if (d->race != 0 && d->race != 1) {
            st = SPALL_ERROR(SPALL_EINVAL, "ballbearing: defect %zu race %d: 0 = inner, 1 = outer",
                             k + 1, d->race);
            goto fail;
        }
        m->rrace[k] = d->race == 0 ? m->rp - 0.5 * b->d * ca : m->rp + 0.5 * b->d * ca;
        st = spall_defect_geom_init(&m->geom[k], spall_defect_profile_find("rectangular"),
                                    SPALL_DROP_FINITE, d->width, d->depth, 0.5 * b->d, m->rrace[k],
                                    d->race == 0 ? SPALL_SIDE_INNER : SPALL_SIDE_OUTER);
        if (st) goto fail;
        m->half[k] = d->width / (2.0 * m->rrace[k]);
        m->cos_half[k] = cos(m->half[k]);
        m->g_eps[k] = sin(m->half[k]) * 1e-7;
        double wrel = m->wc0 - (d->race == 0 ? p->omega_s : 0.0);
        m->dir[k] = wrel >= 0.0 ? 1.0 : -1.0;
    }
    if ((st = start_state(m, m->y0))) goto fail;
    /* names */
    bb_names *nm = &self->nm;
    size_t nball = p->ball_outputs ? (size_t)z : 1;
    nm->n_out = O_NFIX + O_PERBALL * nball;
    nm->names = calloc(n, sizeof *nm->names);
    nm->cnames = calloc(n, sizeof *nm->cnames);
    nm->cunits = calloc(n, sizeof *nm->cunits);
    nm->out = calloc(nm->n_out, sizeof *nm->out);
    nm->bound = calloc(n, sizeof *nm->bound);
    if (!nm->names || !nm->cnames || !nm->cunits || !nm->out || !nm->bound) {
        st = SPALL_ERROR(SPALL_ENOMEM, "ballbearing: out of memory");
        goto fail;
    }
    static const char *const ring_names[SPALL_BB_NRING] = {
        "x", "y", "z", "gx", "gy", "vx", "vy", "vz", "wgx", "wgy", "xp", "yp", "vxp", "vyp"};
    static const char *const ring_units[SPALL_BB_NRING] = {
        "m", "m", "m", "rad", "rad", "m/s", "m/s", "m/s", "rad/s", "rad/s", "m", "m", "m/s", "m/s"};
    static const char *const ball_fmt[NB] = {"theta%d", "dtheta%d", "r%d",  "dr%d",
                                             "zb%d",    "dzb%d",    "wR%d", "wZ%d"};
    static const char *const ball_units[NB] = {"rad", "rad/s", "m",     "m/s",
                                               "m",   "m/s",   "rad/s", "rad/s"};
    for (size_t i = 0; i < SPALL_BB_NRING; i++) {
        nm->names[i] = dupf(ring_names[i], 0);
        nm->cunits[i] = ring_units[i];
    }
    if (p->cage) {
        nm->names[SPALL_BB_NRING] = dupf("theta_cage", 0);
        nm->cunits[SPALL_BB_NRING] = "rad";
        nm->names[SPALL_BB_NRING + 1] = dupf("w_cage", 0);
        nm->cunits[SPALL_BB_NRING + 1] = "rad/s";
    }
    for (int j = 0; j < z; j++)
        for (int q = 0; q < NB; q++) {
            nm->names[nb0 + (size_t)NB * j + q] = dupf(ball_fmt[q], j + 1);
            nm->cunits[nb0 + (size_t)NB * j + q] = ball_units[q];
        }
    for (size_t i = 0; i < n; i++) {
        if (!nm->names[i]) {
            st = SPALL_ERROR(SPALL_ENOMEM, "ballbearing: out of memory");
            goto fail;
        }
        nm->cnames[i] = nm->names[i];
        nm->bound[i] = INFINITY;
    }
    /* physical bounds (chosen): rings within one ball diameter */
    for (int i = 0; i < 3; i++)
        nm->bound[i] = b->d;
    nm->bound[IPX] = nm->bound[IPY] = b->d;
    spall_model_set_output(&nm->out[O_AX], "ax", "m/s^2",
            "pedestal acceleration along x (radial load direction 0)");
    spall_model_set_output(&nm->out[O_AY], "ay", "m/s^2", "pedestal acceleration along y");
    spall_model_set_output(&nm->out[O_PX], "xp", "m", "pedestal displacement x");
    spall_model_set_output(&nm->out[O_PY], "yp", "m", "pedestal displacement y");
    spall_model_set_output(&nm->out[O_XI], "x", "m", "inner ring displacement x");
    spall_model_set_output(&nm->out[O_YI], "y", "m", "inner ring displacement y");
    spall_model_set_output(&nm->out[O_ZI], "z", "m", "inner ring displacement z (axial)");
    spall_model_set_output(&nm->out[O_CAGE], "w_cage", "rad/s",
            "cage speed (mean ball orbital speed without a cage)");
    spall_model_set_output(&nm->out[O_QMAX], "Q_max", "N", "largest contact load of all balls");
    spall_model_set_output(&nm->out[O_NL], "n_loaded", "1", "balls loaded at the inner race");
    for (size_t j = 0; j < nball; j++) {
        spall_output_info *o = nm->out + O_NFIX + O_PERBALL * j;
        char nmb[32];
        int jj = (int)j + 1;
        snprintf(nmb, sizeof nmb, "Qi%d", jj);
        spall_model_set_output(&o[0], nmb, "N", "inner contact load of ball");
        snprintf(nmb, sizeof nmb, "Qo%d", jj);
        spall_model_set_output(&o[1], nmb, "N", "outer contact load of ball");
        snprintf(nmb, sizeof nmb, "alpha_i%d", jj);
        spall_model_set_output(&o[2], nmb, "rad", "inner contact angle of ball");
        snprintf(nmb, sizeof nmb, "alpha_o%d", jj);
        spall_model_set_output(&o[3], nmb, "rad", "outer contact angle of ball");
        snprintf(nmb, sizeof nmb, "w_orb%d", jj);
        spall_model_set_output(&o[4], nmb, "rad/s", "orbital speed of ball");
        snprintf(nmb, sizeof nmb, "slip_i%d", jj);
        spall_model_set_output(&o[5], nmb, "1", "slide-to-roll ratio, inner contact");
        snprintf(nmb, sizeof nmb, "slip_o%d", jj);
        spall_model_set_output(&o[6], nmb, "1", "slide-to-roll ratio, outer contact");
    }
    mm->type = spall_ballbearing_type();
    mm->self = self;
    mm->n_state = n;
    mm->state_names = nm->cnames;
    mm->state_units = nm->cunits;
    mm->ode.n = n;
    mm->ode.rhs = rhs;
    mm->ode.next_discontinuity = NULL;
    mm->ode.n_events = p->n_defects * (size_t)z;
    mm->ode.events = p->n_defects ? events : NULL;
    mm->ode.on_event = p->n_defects ? on_event : NULL;
    mm->ode.bound = nm->bound;
    mm->ode.names = nm->cnames;
    mm->ode.ctx = m;
    mm->n_outputs = nm->n_out;
    mm->outputs = nm->out;
    set_modes(m, 0.0, m->y0);
    spall_kinematics(b, p->omega_s / (2 * PI), 0.0, b->alpha, &mm->freqs);
    mm->period_shaft = p->omega_s != 0 ? 2 * PI / fabs(p->omega_s) : INFINITY;
    mm->period_ballpass = mm->freqs.bpfo > 0 ? 1.0 / mm->freqs.bpfo : INFINITY;
    mm->period_cage = mm->freqs.ftf > 0 ? 1.0 / mm->freqs.ftf : INFINITY;
    mm->n_forcings = 0;
    if (isfinite(mm->period_ballpass)) mm->forcing_periods[mm->n_forcings++] = mm->period_ballpass;
    int inner_def = 0;
    for (size_t k = 0; k < p->n_defects; k++)
        inner_def |= p->defects[k].race == 0;
    if (inner_def && isfinite(mm->period_shaft))
        mm->forcing_periods[mm->n_forcings++] = mm->period_shaft;
    return SPALL_OK;
fail:
    free_names(&self->nm, n);
    free(m);
    free(self);
    memset(mm, 0, sizeof *mm);
    return st;
}

/* Binding to the case file: src/models/ballbearing_case.c. */
spall_status spall_ballbearing_create_from_case(const struct spall_case *c, const spall_bearing *b,
                                                spall_model *m);

static const spall_model_type ballbearing_type = {
    "ballbearing",
    "high-speed ball bearing with ball DOF, centrifugal/gyroscopic, traction, pedestal, defects "
    "(seed 003)",
    spall_ballbearing_create_from_case,
    destroy,
    init_state,
    outputs};

const spall_model_type *spall_ballbearing_type(void)
{
    return &ballbearing_type;
}
