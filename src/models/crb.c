/* spall: the cylindrical roller bearing with a roller defect (seed 001; see
 * include/spall/crb.h for the bodies, contacts and the state layout, and docs/models.md).
 *
 * Equations of motion (planar, absolute frame; e_r, e_t the polar unit vectors of roller j):
 *   m (r'' - r W^2)   = F . e_r          m (r W' + 2 r' W) = F . e_t + F_pocket
 *   J w'              = T  (moment of the contact forces about the roller centre)
 *   m_s a_s = F_r(load) - sum_j F_ij - c_s v_s
 *   m_h a_h = - sum_j F_oj - k_h x_h - c_h v_h - k_r (x_h - x_r) - c_r (v_h - v_r)
 *   m_r a_r = k_r (x_h - x_r) + c_r (v_h - v_r)
 *   J_c W_c' = - sum_j r_j F_pocket,j
 * where F_ij, F_oj are the forces of the inner and outer race on roller j (normal +
 * traction, at the contact point X = P + rho):
 *   pen = R_i - |X - S| (inner, convex),  pen = |X - H| - R_o (outer, concave)
 *   Q = max(0, K_l pen^(10/9) + c pen'),  normal along m = (X - C)/|X - C|
 *   v_slip = (v_X - v_race(X)) . (z x m),  s = v_slip / max(rr |w - W|, u_min)
 *   F_t = -scale mu(s) Q (z x m)          (form of Niu et al.; mu odd in s)
 * Nominal contact point rho = +-rr n (line of centres). For the defective roller see
 * contact_point(). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "models/model_util_impl.h"
#include "spall/contact.h"
#include "spall/crb.h"

#define NPR 6 /* state components per roller */
#define NEV 6 /* events: 3 per race (front edge, back edge, centre) */
#define NPO 7 /* outputs per roller with all_rollers */

typedef struct contact_out {
    double q;      /* normal force magnitude, N                        */
    double ft;     /* traction (signed, along z x m), N                */
    double fn_loc; /* race force on the roller along the line of centres, into the roller, N */
    double ft_loc; /* race force on the roller across the line of centres, N          */
    double slip;   /* sliding speed, m/s                               */
} contact_out;

typedef struct crb {
    spall_crb_params p;
    size_t n;
    double rr, Ri, Ro, r0;       /* roller radius, race radii, pitch radius (m)          */
    double J;                    /* roller inertia                                        */
    double wc0, ws0;             /* pure-rolling cage speed and roller spin (absolute)    */
    double alpha;                /* notch half-angle on the roller, rad                   */
    double rate_sign;            /* sign of d(notch angle - line angle)/dt in pure rolling */
    double tau, R;               /* state scales                                          */
    double *scale;               /* phys = y * scale, n                                   */
    double *bound;
    int mode[2];                 /* defect mode per race: 0 out, 1 phi_c > 0, 2 phi_c < 0   */
    contact_out co[SPALL_CRB_MAX_ROLLERS][2];
    double fpocket[SPALL_CRB_MAX_ROLLERS];
    double a_h[2], a_r[2];
    char **names;
    const char **cnames, **cunits;
    spall_output_info *out;
    size_t n_out;
} crb;

static inline double wrap_pi(double a)
{
    a = fmod(a, 2.0 * M_PI);
    if (a > M_PI) a -= 2.0 * M_PI;
    if (a < -M_PI) a += 2.0 * M_PI;
    return a;
}

/* pen^(10/9) as pen * pen^(1/9) (two cube roots instead of pow) */
static inline double pow109(double x)
{
    return x * cbrt(cbrt(x));
}

void spall_crb_pure_rolling(const spall_crb_params *p, double *w_cage, double *w_spin)
{
    /* Harris & Kotzalas 2006 ch. 8 with alpha = 0: W_c = w_s (1 - gamma)/2; outer contact without slip
     * r0 W_c + rr w = 0, so w = -W_c d_m / D. */
    double gamma = p->d / p->dm;
    double wc = 0.5 * p->omega_s * (1.0 - gamma);
    if (w_cage) *w_cage = wc;
    if (w_spin) *w_spin = -wc * p->dm / p->d;
}

/* Line-of-centres angle phi_c of the notch centre at race k (0 inner, 1 outer):
 * the notch centre points along psi + phase; the line of centres from the roller centre
 * towards race k points along n (outer) or -n (inner), n = (P - C)/|P - C|. */
static double notch_angle(const crb *m, const double *ph, int k, const double *P, const double *C)
{
    const double *yr = ph + SPALL_CRB_NFIXED;
    double nx = P[0] - C[0], ny = P[1] - C[1];
    double a_line = atan2(ny, nx) + (k == 0 ? M_PI : 0.0);
    return wrap_pi(yr[SPALL_CRB_PSI] + m->p.defect_phase - a_line);
}

static void race_centres(const double *ph, double S[2], double H[2])
{
    S[0] = ph[SPALL_CRB_XS];
    S[1] = ph[SPALL_CRB_YS];
    H[0] = ph[SPALL_CRB_XH];
    H[1] = ph[SPALL_CRB_YH];
}

static void roller_pos(const double *yr, double P[2])
{
    P[0] = yr[SPALL_CRB_R] * cos(yr[SPALL_CRB_TH]);
    P[1] = yr[SPALL_CRB_R] * sin(yr[SPALL_CRB_TH]);
}

static int mode_of(double phi, double alpha)
{
    if (fabs(phi) >= alpha) return 0;
    return phi >= 0.0 ? 1 : 2;
}

static void set_modes(crb *m, const double *ph)
{
    m->mode[0] = m->mode[1] = 0;
    if (!m->p.defect) return;
    double S[2], H[2], P[2];
    race_centres(ph, S, H);
    roller_pos(ph + SPALL_CRB_NFIXED, P);
    /* at a located event the state sits on the surface (phi - edge = +-0): nudge phi by
     * 1e-9 rad in the direction it moves (spin relative to the orbit) to take the side
     * that the step is entering */
    const double *yr = ph + SPALL_CRB_NFIXED;
    double nudge = (yr[SPALL_CRB_SPIN] - yr[SPALL_CRB_W]) >= 0.0 ? 1e-9 : -1e-9;
    m->mode[0] = mode_of(notch_angle(m, ph, 0, P, S) + nudge, m->alpha);
    m->mode[1] = mode_of(notch_angle(m, ph, 1, P, H) + nudge, m->alpha);
}

/* Contact point of roller j on race k (0 inner: centre S, convex; 1 outer: centre H,
 * concave). Returns rho (from the roller centre), and *edge = 1 when it is a notch edge.
 * Steps (defective roller, mode != 0, i.e. the line-of-centres point lies in the notch):
 *   1. bottom candidate: (rr - H) along the line of centres (the notch floor, rectangular);
 *   2. finite_size: the edge nearer to the line of centres, on the intact circle at
 *      angle psi + phase -+ alpha (mode 1: phase - alpha side; mode 2: + alpha side);
 *   3. keep the candidate with the larger penetration (both continuous, so the force
 *      magnitude is continuous; the edge switch at phi_c = 0 is a state event).
 * Without finite_size only the bottom is checked: the point-mass model of seed 001 Fig. 1. */
static void contact_point(const crb *m, int j, int k, const double *yr, const double *P,
                          const double *C, double *rho, int *edge)
{
    double nx = P[0] - C[0], ny = P[1] - C[1], d = hypot(nx, ny);
    double sg = k == 0 ? -1.0 : 1.0; /* from roller centre towards the race */
    nx *= sg / d;
    ny *= sg / d;
    *edge = 0;
    if (j != 0 || !m->p.defect || m->mode[k] == 0) {
        rho[0] = m->rr * nx;
        rho[1] = m->rr * ny;
        return;
    }
    double rb = m->rr - fmin(m->p.defect_depth, m->rr);
    rho[0] = rb * nx;
    rho[1] = rb * ny;
    if (!m->p.finite_size) return;
    double a = yr[SPALL_CRB_PSI] + m->p.defect_phase + (m->mode[k] == 1 ? -m->alpha : m->alpha);
    double ex = m->rr * cos(a), ey = m->rr * sin(a);
    /* penetrations of both candidates */
    double pb, pe;
    {
        double X0 = P[0] + rho[0] - C[0], X1 = P[1] + rho[1] - C[1];
        double dist = hypot(X0, X1);
        pb = k == 0 ? m->Ri - dist : dist - m->Ro;
        X0 = P[0] + ex - C[0];
        X1 = P[1] + ey - C[1];
        dist = hypot(X0, X1);
        pe = k == 0 ? m->Ri - dist : dist - m->Ro;
    }
    if (pe >= pb) {
        rho[0] = ex;
        rho[1] = ey;
        *edge = 1;
    }
}

/* Force of race k on roller j; accumulates the force on the roller (F), its moment
 * about the roller centre (T) and the reaction on the race centre (Fr). */
static void race_contact(crb *m, int j, int k, const double *yr, const double *P, const double *vP,
                         const double *C, const double *vC, double wrace, double *F, double *T,
                         double *Fr)
{
    const spall_crb_params *p = &m->p;
    contact_out *co = &m->co[j][k];
    memset(co, 0, sizeof *co);
    double rho[2];
    int edge;
    contact_point(m, j, k, yr, P, C, rho, &edge);
    double X0 = P[0] + rho[0] - C[0], X1 = P[1] + rho[1] - C[1];
    double dist = hypot(X0, X1);
    double pen = k == 0 ? m->Ri - dist : dist - m->Ro;
    if (pen <= 0.0) return;
    double mx = X0 / dist, my = X1 / dist;
    double w = yr[SPALL_CRB_SPIN];
    /* velocity of the roller's material point at X, and of the race's */
    double vX0 = vP[0] - w * rho[1], vX1 = vP[1] + w * rho[0];
    double vR0 = vC[0] - wrace * X1, vR1 = vC[1] + wrace * X0;
    double dd = mx * (vX0 - vC[0]) + my * (vX1 - vC[1]); /* d|X - C|/dt */
    double pend = k == 0 ? -dd : dd;
    /* the damping grows with the elastic force below c_ramp, as Hunt & Crossley's (1975)
     * c pen^(10/9) pend, so that the force starts from zero at first touch: a viscous
     * c pend would step to c times the approach speed as each roller comes into the load
     * zone, a force jump that rings the housing and sensor at the ball-pass rate of a
     * healthy bearing */
    double cd = p->c_contact;
    if (pen < p->c_ramp) cd *= pow109(pen / p->c_ramp);
    double q = p->k_line * pow109(pen) + cd * pend;
    if (q <= 0.0) return;
    double sgn = k == 0 ? 1.0 : -1.0; /* normal force on roller: +m inner, -m outer */
    double fnx = sgn * q * mx, fny = sgn * q * my;
    double tx = -my, ty = mx;
    double vs = (vX0 - vR0) * tx + (vX1 - vR1) * ty;
    double ft = 0.0;
    if (p->traction_scale != 0.0) {
        double u = fmax(m->rr * fabs(w - yr[SPALL_CRB_W]), p->u_roll_min);
        ft = -p->traction_scale * spall_traction_mu(&p->traction, vs / u) * q;
    }
    double fx, fy, mom;
    if (edge && !p->force_direction) {
        /* point-mass direction: the normal force along the line of centres through the
         * roller centre (no moment); traction still acts at the edge point */
        double lx = P[0] - C[0], ly = P[1] - C[1], ld = hypot(lx, ly);
        double nfx = sgn * q * lx / ld, nfy = sgn * q * ly / ld;
        fx = nfx + ft * tx;
        fy = nfy + ft * ty;
        mom = rho[0] * (ft * ty) - rho[1] * (ft * tx);
    } else {
        fx = fnx + ft * tx;
        fy = fny + ft * ty;
        mom = rho[0] * fy - rho[1] * fx;
    }
    F[0] += fx;
    F[1] += fy;
    *T += mom;
    Fr[0] -= fx;
    Fr[1] -= fy;
    co->q = q;
    co->ft = ft;
    co->slip = vs;
    /* components of the total race force relative to the line of centres: u points from
     * the race contact into the roller (+n for the inner race, -n for the outer), so
     * fn_loc > 0 is a compressive normal force; ft_loc is along z x u */
    double lx = P[0] - C[0], ly = P[1] - C[1], ld = hypot(lx, ly);
    double ux = sgn * lx / ld, uy = sgn * ly / ld;
    co->fn_loc = fx * ux + fy * uy;
    co->ft_loc = -fx * uy + fy * ux;
}

/* Physical state from the scaled one. */
static inline void unscale(const crb *m, const double *y, double *ph)
{
    for (size_t i = 0; i < m->n; i++) ph[i] = y[i] * m->scale[i];
}

static int rhs_phys(crb *m, const double *ph, double *dph)
{
    const spall_crb_params *p = &m->p;
    double S[2], H[2], vS[2] = {ph[SPALL_CRB_VXS], ph[SPALL_CRB_VYS]},
                       vH[2] = {ph[SPALL_CRB_VXH], ph[SPALL_CRB_VYH]};
    race_centres(ph, S, H);
    double FS[2] = {p->fr * cos(p->load_angle) - p->shaft_damping * vS[0],
                    p->fr * sin(p->load_angle) - p->shaft_damping * vS[1]};
    double FH[2] = {0.0, 0.0};
    double Tcage = 0.0;
    const double thc = ph[SPALL_CRB_THC], wc = ph[SPALL_CRB_WC];
    for (int j = 0; j < p->z; j++) {
        const double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
        double *dr = dph + SPALL_CRB_NFIXED + NPR * j;
        double th = yr[SPALL_CRB_TH], W = yr[SPALL_CRB_W], r = yr[SPALL_CRB_R], vr = yr[SPALL_CRB_VR];
        if (!(r > m->Ri) || !(r < m->Ro + m->rr)) return 1; /* a stage left the annulus */
        double c = cos(th), s = sin(th);
        double P[2] = {r * c, r * s};
        double vP[2] = {vr * c - r * W * s, vr * s + r * W * c};
        double F[2] = {0.0, 0.0}, T = 0.0;
        race_contact(m, j, 0, yr, P, vP, S, vS, p->omega_s, F, &T, FS);
        race_contact(m, j, 1, yr, P, vP, H, vH, 0.0, F, &T, FH);
        double Fr_ = F[0] * c + F[1] * s, Ft_ = -F[0] * s + F[1] * c;
        double fp = 0.0;
        if (p->cage) {
            /* pocket j: arc offset g = r0 (theta_j - theta_c - 2 pi j/Z) from the pocket
             * centre, gap on each side; V = k (|g| - gap)^2 / 2, so the generalised torque
             * on theta_j is -dV/dtheta_j = -k (|g| - gap) sgn(g) r0 (and the opposite on the
             * cage), plus a damper on the arc speed r0 (W_j - W_c). fp is the equivalent
             * tangential force at the roller centre, torque / r. */
            double g = wrap_pi(th - thc - 2.0 * M_PI * j / p->z) * m->r0;
            double over = fabs(g) - p->pocket_clearance;
            if (over > 0.0) {
                double sg = g > 0 ? 1.0 : -1.0;
                double tq = (-p->pocket_k * over * sg - p->pocket_c * m->r0 * (W - wc)) * m->r0;
                if (tq * sg > 0.0) tq = 0.0; /* a pocket only pushes */
                fp = tq / r;
                Tcage -= tq;
            }
        }
        m->fpocket[j] = fp;
        dr[SPALL_CRB_TH] = W;
        dr[SPALL_CRB_W] = (Ft_ + fp - 2.0 * p->roller_mass * vr * W) / (p->roller_mass * r);
        dr[SPALL_CRB_R] = vr;
        dr[SPALL_CRB_VR] = Fr_ / p->roller_mass + r * W * W;
        dr[SPALL_CRB_PSI] = yr[SPALL_CRB_SPIN];
        dr[SPALL_CRB_SPIN] = T / m->J;
    }
    /* housing and resonator */
    double xr = ph[SPALL_CRB_XR], yrr = ph[SPALL_CRB_YR];
    double fkx = p->res_k * (H[0] - xr) + p->res_c * (vH[0] - ph[SPALL_CRB_VXR]);
    double fky = p->res_k * (H[1] - yrr) + p->res_c * (vH[1] - ph[SPALL_CRB_VYR]);
    FH[0] -= p->housing_k * H[0] + p->housing_c * vH[0] + fkx;
    FH[1] -= p->housing_k * H[1] + p->housing_c * vH[1] + fky;
    dph[SPALL_CRB_XS] = vS[0];
    dph[SPALL_CRB_YS] = vS[1];
    dph[SPALL_CRB_VXS] = FS[0] / p->shaft_mass;
    dph[SPALL_CRB_VYS] = FS[1] / p->shaft_mass;
    dph[SPALL_CRB_XH] = vH[0];
    dph[SPALL_CRB_YH] = vH[1];
    dph[SPALL_CRB_VXH] = m->a_h[0] = FH[0] / p->housing_mass;
    dph[SPALL_CRB_VYH] = m->a_h[1] = FH[1] / p->housing_mass;
    dph[SPALL_CRB_XR] = ph[SPALL_CRB_VXR];
    dph[SPALL_CRB_YR] = ph[SPALL_CRB_VYR];
    dph[SPALL_CRB_VXR] = m->a_r[0] = fkx / p->res_mass;
    dph[SPALL_CRB_VYR] = m->a_r[1] = fky / p->res_mass;
    dph[SPALL_CRB_THC] = wc;
    dph[SPALL_CRB_WC] = p->cage ? Tcage / p->cage_inertia : 0.0;
    return 0;
}

static int rhs(double t, const double *y, double *dy, void *ctx)
{
    (void)t;
    crb *m = (crb *)ctx;
    double ph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    double dph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    unscale(m, y, ph);
    int rc = rhs_phys(m, ph, dph);
    if (rc) return rc;
    for (size_t i = 0; i < m->n; i++) dy[i] = dph[i] / m->scale[i];
    return 0;
}

/* Events of the defective roller: for each race, sin(phi_c - alpha) (one edge on the
 * line of centres), sin(phi_c + alpha) (the other) and sin(phi_c) (notch centre on it:
 * the edge switch). sin() keeps them continuous through the wrap at +-pi; the extra
 * zeros at phi_c = pi -+ alpha only cause a harmless restart. */
static void events(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    crb *m = (crb *)ctx;
    double ph[SPALL_CRB_NFIXED + NPR];
    for (size_t i = 0; i < SPALL_CRB_NFIXED + NPR; i++) ph[i] = y[i] * m->scale[i];
    double S[2], H[2], P[2];
    race_centres(ph, S, H);
    roller_pos(ph + SPALL_CRB_NFIXED, P);
    for (int k = 0; k < 2; k++) {
        double phi = notch_angle(m, ph, k, P, k == 0 ? S : H);
        g[3 * k + 0] = sin(phi - m->alpha);
        g[3 * k + 1] = sin(phi + m->alpha);
        g[3 * k + 2] = sin(phi);
    }
}

static int on_event(double t, double *y, size_t k, void *ctx)
{
    (void)t;
    (void)k;
    crb *m = (crb *)ctx;
    double ph[SPALL_CRB_NFIXED + NPR];
    for (size_t i = 0; i < SPALL_CRB_NFIXED + NPR; i++) ph[i] = y[i] * m->scale[i];
    set_modes(m, ph);
    return 0;
}

void spall_crb_sync(spall_model *mm, const double *y)
{
    crb *m = (crb *)mm->self;
    double ph[SPALL_CRB_NFIXED + NPR];
    for (size_t i = 0; i < SPALL_CRB_NFIXED + NPR; i++) ph[i] = y[i] * m->scale[i];
    set_modes(m, ph);
}

int spall_crb_stage(const spall_model *mm, int race)
{
    const crb *m = (const crb *)mm->self;
    if (!m->p.defect || race < 0 || race > 1) return -1;
    int md = m->mode[race];
    if (md == 0) return 0;
    /* mode 1 (phi_c > 0) is the first in-notch stage when phi_c decreases */
    int first = m->rate_sign < 0 ? 1 : 2;
    return md == first ? 1 : 2;
}

void spall_crb_state_scale(const spall_model *mm, double *scale)
{
    const crb *m = (const crb *)mm->self;
    memcpy(scale, m->scale, m->n * sizeof *scale);
}

/* Initial state: shaft and housing centred, resonator at rest, rollers on the pitch
 * circle + half the clearance at their pocket angles, spinning at the pure-rolling speeds
 * (start_rolling) or at rest. */
static void init_phys(const crb *m, double *ph)
{
    const spall_crb_params *p = &m->p;
    memset(ph, 0, m->n * sizeof *ph);
    double wc = p->start_rolling ? m->wc0 : 0.0, ws = p->start_rolling ? m->ws0 : 0.0;
    ph[SPALL_CRB_WC] = wc;
    /* near the static position, to shorten the transient: the housing on its ground spring
     * (F_r / k_h), the shaft further by the clearance plus two Palmgren approaches at the
     * Stribeck load Q_max = 4.08 F_r / Z (Harris; an estimate, not an equilibrium) */
    double cl = cos(p->load_angle), sl = sin(p->load_angle);
    double uh = p->housing_k > 0.0 ? p->fr / p->housing_k : 0.0;
    double qmax = 4.08 * p->fr / p->z;
    double us = uh + (p->fr > 0.0 ? p->clearance + 2.0 * pow(qmax / p->k_line, 0.9) : 0.0);
    ph[SPALL_CRB_XH] = ph[SPALL_CRB_XR] = uh * cl;
    ph[SPALL_CRB_YH] = ph[SPALL_CRB_YR] = uh * sl;
    ph[SPALL_CRB_XS] = us * cl;
    ph[SPALL_CRB_YS] = us * sl;
    double mx = 0.5 * (ph[SPALL_CRB_XS] + ph[SPALL_CRB_XH]), my = 0.5 * (ph[SPALL_CRB_YS] + ph[SPALL_CRB_YH]);
    for (int j = 0; j < p->z; j++) {
        double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
        double th = 2.0 * M_PI * j / p->z;
        yr[SPALL_CRB_TH] = th;
        yr[SPALL_CRB_W] = wc;
        yr[SPALL_CRB_R] = m->r0 + 0.5 * p->clearance + mx * cos(th) + my * sin(th);
        yr[SPALL_CRB_SPIN] = ws;
    }
}

/* The initial state; also resets the defect modes to match it (self is the model's own
 * mutable context, so a second run from the initial state starts consistently). */
static void init_state(const spall_model *mm, double *y)
{
    crb *m = (crb *)mm->self;
    init_phys(m, y);
    set_modes(m, y);
    for (size_t i = 0; i < m->n; i++) y[i] /= m->scale[i];
}

/* Penetration of race k at the current contact point of roller j (for the energy). */
static double contact_pen(const crb *m, int j, int k, const double *ph)
{
    double S[2], H[2], P[2], rho[2];
    int edge;
    race_centres(ph, S, H);
    const double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
    roller_pos(yr, P);
    const double *C = k == 0 ? S : H;
    contact_point(m, j, k, yr, P, C, rho, &edge);
    double dist = hypot(P[0] + rho[0] - C[0], P[1] + rho[1] - C[1]);
    return k == 0 ? m->Ri - dist : dist - m->Ro;
}

double spall_crb_energy(spall_model *mm, double t, const double *y)
{
    (void)t;
    crb *m = (crb *)mm->self;
    const spall_crb_params *p = &m->p;
    double ph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    unscale(m, y, ph);
    double e = 0.5 * p->shaft_mass * (ph[SPALL_CRB_VXS] * ph[SPALL_CRB_VXS] + ph[SPALL_CRB_VYS] * ph[SPALL_CRB_VYS]);
    e += 0.5 * p->housing_mass * (ph[SPALL_CRB_VXH] * ph[SPALL_CRB_VXH] + ph[SPALL_CRB_VYH] * ph[SPALL_CRB_VYH]);
    e += 0.5 * p->res_mass * (ph[SPALL_CRB_VXR] * ph[SPALL_CRB_VXR] + ph[SPALL_CRB_VYR] * ph[SPALL_CRB_VYR]);
    e += 0.5 * p->housing_k * (ph[SPALL_CRB_XH] * ph[SPALL_CRB_XH] + ph[SPALL_CRB_YH] * ph[SPALL_CRB_YH]);
    double dx = ph[SPALL_CRB_XH] - ph[SPALL_CRB_XR], dyy = ph[SPALL_CRB_YH] - ph[SPALL_CRB_YR];
    e += 0.5 * p->res_k * (dx * dx + dyy * dyy);
    e -= p->fr * (cos(p->load_angle) * ph[SPALL_CRB_XS] + sin(p->load_angle) * ph[SPALL_CRB_YS]);
    if (p->cage) e += 0.5 * p->cage_inertia * ph[SPALL_CRB_WC] * ph[SPALL_CRB_WC];
    for (int j = 0; j < p->z; j++) {
        const double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
        double r = yr[SPALL_CRB_R], W = yr[SPALL_CRB_W], vr = yr[SPALL_CRB_VR];
        e += 0.5 * p->roller_mass * (vr * vr + r * r * W * W) + 0.5 * m->J * yr[SPALL_CRB_SPIN] * yr[SPALL_CRB_SPIN];
        for (int k = 0; k < 2; k++) {
            double pen = contact_pen(m, j, k, ph);
            if (pen > 0.0) e += p->k_line * pen * pow109(pen) / (1.0 + 10.0 / 9.0);
        }
        if (p->cage) {
            double g = wrap_pi(yr[SPALL_CRB_TH] - ph[SPALL_CRB_THC] - 2.0 * M_PI * j / p->z) * m->r0;
            double over = fabs(g) - p->pocket_clearance;
            if (over > 0.0) e += 0.5 * p->pocket_k * over * over;
        }
    }
    return e;
}

void spall_crb_momentum(const spall_model *mm, const double *y, double pm[2], double *L)
{
    const crb *m = (const crb *)mm->self;
    const spall_crb_params *p = &m->p;
    double ph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    unscale(m, y, ph);
    static const int body[3][2] = {{SPALL_CRB_XS, SPALL_CRB_VXS}, {SPALL_CRB_XH, SPALL_CRB_VXH},
                                   {SPALL_CRB_XR, SPALL_CRB_VXR}};
    const double mass[3] = {p->shaft_mass, p->housing_mass, p->res_mass};
    double px = 0, py = 0, l = 0;
    for (int b = 0; b < 3; b++) {
        double x = ph[body[b][0]], yy = ph[body[b][0] + 1], vx = ph[body[b][1]], vy = ph[body[b][1] + 1];
        px += mass[b] * vx;
        py += mass[b] * vy;
        l += mass[b] * (x * vy - yy * vx);
    }
    for (int j = 0; j < p->z; j++) {
        const double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
        double th = yr[SPALL_CRB_TH], r = yr[SPALL_CRB_R], W = yr[SPALL_CRB_W], vr = yr[SPALL_CRB_VR];
        double c = cos(th), s = sin(th);
        px += p->roller_mass * (vr * c - r * W * s);
        py += p->roller_mass * (vr * s + r * W * c);
        l += p->roller_mass * r * r * W + m->J * yr[SPALL_CRB_SPIN];
    }
    if (p->cage) l += p->cage_inertia * ph[SPALL_CRB_WC];
    pm[0] = px;
    pm[1] = py;
    *L = l;
}

/* ---- outputs */
enum {
    O_XS, O_YS, O_XH, O_YH, O_AXH, O_AYH, O_AXR, O_AYR, O_WC, O_CSLIP,
    O_XD, O_YD, O_RD, O_WD, O_SPIND, O_SLIPD, O_QI, O_QO, O_FTI, O_FTO,
    O_FNI_LOC, O_FTI_LOC, O_FNO_LOC, O_FTO_LOC, O_VSI, O_VSO, O_STI, O_STO, O_FPD, O_NFIX
};

static int outputs(spall_model *mm, double t, const double *y, double *out)
{
    crb *m = (crb *)mm->self;
    const spall_crb_params *p = &m->p;
    double dy[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    int rc = rhs(t, y, dy, m);
    if (rc) return rc;
    double ph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
    unscale(m, y, ph);
    out[O_XS] = ph[SPALL_CRB_XS];
    out[O_YS] = ph[SPALL_CRB_YS];
    out[O_XH] = ph[SPALL_CRB_XH];
    out[O_YH] = ph[SPALL_CRB_YH];
    out[O_AXH] = m->a_h[0];
    out[O_AYH] = m->a_h[1];
    out[O_AXR] = m->a_r[0];
    out[O_AYR] = m->a_r[1];
    out[O_WC] = ph[SPALL_CRB_WC];
    out[O_CSLIP] = 1.0 - ph[SPALL_CRB_WC] / m->wc0;
    const double *y0 = ph + SPALL_CRB_NFIXED;
    double wrel0 = m->ws0 - m->wc0;
    out[O_XD] = y0[SPALL_CRB_R] * cos(y0[SPALL_CRB_TH]);
    out[O_YD] = y0[SPALL_CRB_R] * sin(y0[SPALL_CRB_TH]);
    out[O_RD] = y0[SPALL_CRB_R] - m->r0;
    out[O_WD] = y0[SPALL_CRB_W];
    out[O_SPIND] = y0[SPALL_CRB_SPIN];
    out[O_SLIPD] = 1.0 - (y0[SPALL_CRB_SPIN] - y0[SPALL_CRB_W]) / wrel0;
    out[O_QI] = m->co[0][0].q;
    out[O_QO] = m->co[0][1].q;
    out[O_FTI] = m->co[0][0].ft;
    out[O_FTO] = m->co[0][1].ft;
    out[O_FNI_LOC] = m->co[0][0].fn_loc;
    out[O_FTI_LOC] = m->co[0][0].ft_loc;
    out[O_FNO_LOC] = m->co[0][1].fn_loc;
    out[O_FTO_LOC] = m->co[0][1].ft_loc;
    out[O_VSI] = m->co[0][0].slip;
    out[O_VSO] = m->co[0][1].slip;
    out[O_STI] = spall_crb_stage(mm, 0);
    out[O_STO] = spall_crb_stage(mm, 1);
    out[O_FPD] = m->fpocket[0];
    if (p->all_rollers) {
        double *o = out + O_NFIX;
        for (int j = 0; j < p->z; j++) {
            const double *yr = ph + SPALL_CRB_NFIXED + NPR * j;
            o[NPO * j + 0] = m->co[j][0].q;
            o[NPO * j + 1] = m->co[j][1].q;
            o[NPO * j + 2] = m->co[j][0].ft;
            o[NPO * j + 3] = m->co[j][1].ft;
            o[NPO * j + 4] = m->fpocket[j];
            o[NPO * j + 5] = yr[SPALL_CRB_SPIN];
            o[NPO * j + 6] = 1.0 - (yr[SPALL_CRB_SPIN] - yr[SPALL_CRB_W]) / wrel0;
        }
    }
    return 0;
}

static void destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    crb *m = (crb *)mm->self;
    if (m->names)
        for (size_t i = 0; i < m->n; i++) free(m->names[i]);
    free(m->names);
    free(m->cnames);
    free(m->cunits);
    free(m->scale);
    free(m->bound);
    free(m->out);
    free(m);
    mm->self = NULL;
}

spall_status spall_crb_params_from_bearing(const spall_bearing *b, double omega_s, spall_crb_params *p)
{
    if (!b || !p) return SPALL_ERROR(SPALL_EINVAL, "crb: NULL argument");
    memset(p, 0, sizeof *p);
    if (b->kind != SPALL_BEARING_CYLINDRICAL_ROLLER)
        return SPALL_ERROR(SPALL_EINVAL, "crb models a cylindrical roller bearing; '%s' is a %s (set "
                           "bearing.type = cylindrical-roller and its roller geometry)",
                           b->name, spall_bearing_kind_str(b->kind));
    p->z = b->z;
    p->d = b->d;
    p->dm = b->dm;
    p->length = b->length;
    p->clearance = b->clearance;
    p->roller_mass = spall_bearing_element_mass(b);
    p->k_line = b->length > 0 ? spall_palmgren_k(b->length) : 0.0;
    p->c_contact = 200.0;     /* chosen: ~7 % of critical for a 6 g roller at 3.6e8 N/m */
    p->c_ramp = 1e-6;         /* chosen: about a loaded roller's deflection (1.0 um at 290 N
                                 on a 9.6 mm roller, Palmgren's line-contact law) */
    const spall_traction_curve *tc = NULL;
    spall_status st = spall_traction_find("illustrative-a", &tc);
    if (st) return st;
    p->traction = *tc;
    p->traction_scale = 1.0;
    p->u_roll_min = 0.05;     /* chosen */
    p->shaft_mass = 2.0;      /* chosen */
    p->housing_mass = 4.0;    /* chosen */
    p->housing_k = 15e6;      /* seed 003 pedestal k_py = k_pz (Niu et al. 2014) */
    p->housing_c = 2.0 * 0.05 * sqrt(p->housing_k * p->housing_mass); /* chosen 5 % */
    p->res_mass = 0.05;       /* chosen */
    double wr = 2.0 * M_PI * 6000.0; /* chosen resonance 6 kHz (Sawalhi & Randall 2008: kHz range) */
    p->res_k = p->res_mass * wr * wr;
    p->res_c = 2.0 * 0.05 * sqrt(p->res_k * p->res_mass); /* chosen 5 % */
    p->cage = 1;
    p->cage_inertia = 2e-5;   /* chosen (a ~40 g brass cage at r = 32 mm: 4e-5; lighter polymer) */
    p->pocket_clearance = 0.1e-3; /* chosen */
    p->pocket_k = 1e6;        /* chosen */
    p->pocket_c = 20.0;       /* chosen */
    p->omega_s = omega_s;
    p->start_rolling = 1;
    p->finite_size = 1;
    p->force_direction = 1;
    p->defect_depth = INFINITY;
    return SPALL_OK;
}

spall_status spall_crb_create(const spall_crb_params *p, spall_model *mm)
{
    spall_status st;
    if (!p || !mm) return SPALL_ERROR(SPALL_EINVAL, "crb: NULL argument");
    memset(mm, 0, sizeof *mm);
    if (p->z < 3 || p->z > SPALL_CRB_MAX_ROLLERS)
        return SPALL_ERROR(SPALL_ERANGE, "crb: roller count %d is outside [3, %d]", p->z, SPALL_CRB_MAX_ROLLERS);
    if ((st = spall_model_check_param("crb", "roller diameter D (m)", p->d, 0.0, 1, 1.0))) return st;
    if ((st = spall_model_check_param("crb", "pitch diameter d_m (m)", p->dm, p->d, 1, 20.0))) return st;
    if ((st = spall_model_check_param("crb", "roller length l (m)", p->length, 0.0, 1, 1.0))) return st;
    if ((st = spall_model_check_param("crb", "clearance (m)", p->clearance, 0.0, 0, 0.1 * p->d))) return st;
    if ((st = spall_model_check_param("crb", "roller mass (kg)", p->roller_mass, 0.0, 1, 1e3))) return st;
    if ((st = spall_model_check_param("crb", "roller inertia (kg m^2)", p->roller_inertia, 0.0, 0, 1e3))) return st;
    if ((st = spall_model_check_param("crb", "line stiffness K_l (N/m^(10/9))", p->k_line, 0.0, 1, 1e16))) return st;
    if ((st = spall_model_check_param("crb", "contact damping (N s/m)", p->c_contact, 0.0, 0, 1e8))) return st;
    if ((st = spall_model_check_param("crb", "contact damping ramp (m)", p->c_ramp, 0.0, 0, 1e-3))) return st;
    if ((st = spall_model_check_param("crb", "traction scale", p->traction_scale, 0.0, 0, 1e6))) return st;
    if ((st = spall_model_check_param("crb", "minimum rolling speed (m/s)", p->u_roll_min, 0.0, 1, 1e3))) return st;
    if ((st = spall_model_check_param("crb", "shaft mass (kg)", p->shaft_mass, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("crb", "shaft damping (N s/m)", p->shaft_damping, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("crb", "housing mass (kg)", p->housing_mass, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("crb", "housing stiffness (N/m)", p->housing_k, 0.0, 0, 1e13))) return st;
    if ((st = spall_model_check_param("crb", "housing damping (N s/m)", p->housing_c, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("crb", "resonator mass (kg)", p->res_mass, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("crb", "resonator stiffness (N/m)", p->res_k, 0.0, 0, 1e14))) return st;
    if ((st = spall_model_check_param("crb", "resonator damping (N s/m)", p->res_c, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("crb", "shaft speed (rad/s)", p->omega_s, 0.0, 1, 1e5))) return st;
    if ((st = spall_model_check_param("crb", "radial load (N)", p->fr, 0.0, 0, 1e8))) return st;
    if (!isfinite(p->load_angle)) return SPALL_ERROR(SPALL_ERANGE, "crb: load angle must be finite");
    if (p->cage) {
        if ((st = spall_model_check_param("crb", "cage inertia (kg m^2)", p->cage_inertia, 0.0, 1, 1e3))) return st;
        if ((st = spall_model_check_param("crb", "pocket clearance (m)", p->pocket_clearance, 0.0, 0, p->dm))) return st;
        if ((st = spall_model_check_param("crb", "pocket stiffness (N/m)", p->pocket_k, 0.0, 0, 1e12))) return st;
        if ((st = spall_model_check_param("crb", "pocket damping (N s/m)", p->pocket_c, 0.0, 0, 1e8))) return st;
    }
    if (p->defect) {
        if ((st = spall_model_check_param("crb", "defect width L (m)", p->defect_width, 0.0, 1, 0.5 * M_PI * p->d))) return st;
        if (!(p->defect_depth > 0.0))
            return SPALL_ERROR(SPALL_ERANGE, "crb: defect depth %g m must be > 0 (inf = deeper than reachable)",
                               p->defect_depth);
        if (!isfinite(p->defect_phase)) return SPALL_ERROR(SPALL_ERANGE, "crb: defect phase must be finite");
    }
    crb *m = calloc(1, sizeof *m);
    if (!m) return SPALL_ERROR(SPALL_ENOMEM, "crb: out of memory");
    m->p = *p;
    m->n = SPALL_CRB_NFIXED + (size_t)NPR * (size_t)p->z;
    m->rr = 0.5 * p->d;
    m->r0 = 0.5 * p->dm;
    m->Ri = m->r0 - m->rr;
    m->Ro = m->r0 + m->rr + p->clearance;
    m->J = p->roller_inertia > 0 ? p->roller_inertia : p->roller_mass * p->d * p->d / 8.0;
    spall_crb_pure_rolling(p, &m->wc0, &m->ws0);
    m->rate_sign = (m->ws0 - m->wc0) < 0 ? -1.0 : 1.0;
    m->alpha = p->defect ? p->defect_width / p->d : 0.0; /* half the arc L over the radius */
    m->tau = 1.0 / p->omega_s;
    m->R = m->r0;
    m->scale = calloc(m->n, sizeof *m->scale);
    m->bound = calloc(m->n, sizeof *m->bound);
    m->names = calloc(m->n, sizeof *m->names);
    m->cnames = calloc(m->n, sizeof *m->cnames);
    m->cunits = calloc(m->n, sizeof *m->cunits);
    m->n_out = O_NFIX + (p->all_rollers ? (size_t)NPO * (size_t)p->z : 0u);
    m->out = calloc(m->n_out, sizeof *m->out);
    if (!m->scale || !m->bound || !m->names || !m->cnames || !m->cunits || !m->out) goto nomem;
    static const char *const fixed[SPALL_CRB_NFIXED] = {"x_s", "y_s", "vx_s", "vy_s", "x_h", "y_h", "vx_h",
                                                         "vy_h", "x_r", "y_r", "vx_r", "vy_r", "th_c", "W_c"};
    static const char *const per[NPR] = {"th", "W", "r", "vr", "psi", "w"};
    /* kinds: 0 length, 1 velocity, 2 angle, 3 angular speed */
    static const int kf[SPALL_CRB_NFIXED] = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 2, 3};
    static const int kp[NPR] = {2, 3, 0, 1, 2, 3};
    static const char *const kunit[4] = {"m", "m (v*tau)", "m (angle*R)", "m (speed*tau*R)"};
    for (size_t i = 0; i < m->n; i++) {
        int kind;
        char nm[32];
        if (i < SPALL_CRB_NFIXED) {
            kind = kf[i];
            snprintf(nm, sizeof nm, "%s", fixed[i]);
        } else {
            size_t j = (i - SPALL_CRB_NFIXED) / NPR, c = (i - SPALL_CRB_NFIXED) % NPR;
            kind = kp[c];
            snprintf(nm, sizeof nm, "%s%zu", per[c], j + 1);
        }
        m->names[i] = malloc(strlen(nm) + 1);
        if (!m->names[i]) goto nomem;
        memcpy(m->names[i], nm, strlen(nm) + 1);
        m->cnames[i] = m->names[i];
        m->cunits[i] = kunit[kind];
        /* phys = y * scale */
        m->scale[i] = kind == 0 ? 1.0 : kind == 1 ? 1.0 / m->tau : kind == 2 ? 1.0 / m->R : 1.0 / (m->tau * m->R);
        /* bounds (chosen): displacements within one roller diameter, speeds within 100 x shaft */
        m->bound[i] = kind == 0 ? (i >= SPALL_CRB_NFIXED ? 2.0 * p->dm : p->d) : kind == 1 ? 10.0 * p->d : INFINITY;
        if (kind == 3) m->bound[i] = 100.0 * p->dm * p->dm / p->d;
    }
    spall_model_set_output(&m->out[O_XS], "x_s", "m", "shaft (inner ring) centre, x");
    spall_model_set_output(&m->out[O_YS], "y_s", "m", "shaft (inner ring) centre, y");
    spall_model_set_output(&m->out[O_XH], "x_h", "m", "housing (outer ring) centre, x");
    spall_model_set_output(&m->out[O_YH], "y_h", "m", "housing (outer ring) centre, y");
    spall_model_set_output(&m->out[O_AXH], "ax_h", "m/s^2", "housing acceleration, x");
    spall_model_set_output(&m->out[O_AYH], "ay_h", "m/s^2", "housing acceleration, y");
    spall_model_set_output(&m->out[O_AXR], "ax_r", "m/s^2", "resonator (sensor) acceleration, x");
    spall_model_set_output(&m->out[O_AYR], "ay_r", "m/s^2", "resonator (sensor) acceleration, y");
    spall_model_set_output(&m->out[O_WC], "W_cage", "rad/s", "cage speed");
    spall_model_set_output(&m->out[O_CSLIP], "cage_slip", "1", "cage slip ratio 1 - W_c / W_c,pure-rolling");
    spall_model_set_output(&m->out[O_XD], "x_d", "m", "centre of roller 1 (the defective one), x");
    spall_model_set_output(&m->out[O_YD], "y_d", "m", "centre of roller 1, y");
    spall_model_set_output(&m->out[O_RD], "r_d", "m", "radial position of roller 1 minus d_m/2");
    spall_model_set_output(&m->out[O_WD], "W_d", "rad/s", "orbital speed of roller 1");
    spall_model_set_output(&m->out[O_SPIND], "w_d", "rad/s", "spin speed of roller 1 (absolute)");
    spall_model_set_output(&m->out[O_SLIPD], "slip_d", "1", "spin slip ratio of roller 1, 1 - (w - W)/(w - W)_pure");
    spall_model_set_output(&m->out[O_QI], "Qi_d", "N", "inner-race normal contact force on roller 1");
    spall_model_set_output(&m->out[O_QO], "Qo_d", "N", "outer-race normal contact force on roller 1");
    spall_model_set_output(&m->out[O_FTI], "Ti_d", "N", "inner-race traction on roller 1");
    spall_model_set_output(&m->out[O_FTO], "To_d", "N", "outer-race traction on roller 1");
    spall_model_set_output(&m->out[O_FNI_LOC], "Fn_i_d", "N", "inner-race force on roller 1 along the line of centres");
    spall_model_set_output(&m->out[O_FTI_LOC], "Ft_i_d", "N", "inner-race force on roller 1 across the line of centres");
    spall_model_set_output(&m->out[O_FNO_LOC], "Fn_o_d", "N", "outer-race force on roller 1 along the line of centres");
    spall_model_set_output(&m->out[O_FTO_LOC], "Ft_o_d", "N", "outer-race force on roller 1 across the line of centres");
    spall_model_set_output(&m->out[O_VSI], "vs_i_d", "m/s", "sliding speed at the inner contact of roller 1");
    spall_model_set_output(&m->out[O_VSO], "vs_o_d", "m/s", "sliding speed at the outer contact of roller 1");
    spall_model_set_output(&m->out[O_STI], "stage_i", "1", "defect stage at the inner race (0 none, 1 front edge, 2 back edge)");
    spall_model_set_output(&m->out[O_STO], "stage_o", "1", "defect stage at the outer race (0 none, 1 front edge, 2 back edge)");
    spall_model_set_output(&m->out[O_FPD], "Fp_d", "N", "cage pocket force on roller 1 (tangential)");
    for (int j = 0; p->all_rollers && j < p->z; j++) {
        static const char *const nm6[NPO] = {"Qi", "Qo", "Ti", "To", "Fp", "w", "slip"};
        static const char *const un6[NPO] = {"N", "N", "N", "N", "N", "rad/s", "1"};
        static const char *const doc6[NPO] = {"inner-race normal force on roller", "outer-race normal force on roller",
                                              "inner-race traction on roller", "outer-race traction on roller",
                                              "cage pocket force on roller (tangential)", "spin speed of roller",
                                              "spin slip ratio of roller"};
        for (int c = 0; c < NPO; c++) {
            char nm[32];
            snprintf(nm, sizeof nm, "%s%d", nm6[c], j + 1);
            spall_model_set_output(&m->out[O_NFIX + NPO * (size_t)j + (size_t)c], nm, un6[c], doc6[c]);
        }
    }
    mm->type = spall_crb_type();
    mm->self = m;
    mm->n_state = m->n;
    mm->state_names = m->cnames;
    mm->state_units = m->cunits;
    mm->ode.n = m->n;
    mm->ode.rhs = rhs;
    mm->ode.next_discontinuity = NULL;
    mm->ode.n_events = p->defect ? NEV : 0;
    mm->ode.events = p->defect ? events : NULL;
    mm->ode.on_event = p->defect ? on_event : NULL;
    mm->ode.bound = m->bound;
    mm->ode.names = m->cnames;
    mm->ode.ctx = m;
    mm->n_outputs = m->n_out;
    mm->outputs = m->out;
    {
        double ph[SPALL_CRB_NFIXED + NPR * SPALL_CRB_MAX_ROLLERS];
        init_phys(m, ph);
        set_modes(m, ph);
    }
    double fs = p->omega_s / (2.0 * M_PI), fc = m->wc0 / (2.0 * M_PI);
    mm->freqs.shaft = fs;
    mm->freqs.outer = 0.0;
    mm->freqs.ftf = fc;
    mm->freqs.bpfo = p->z * fc;
    mm->freqs.bpfi = p->z * (fs - fc);
    mm->freqs.bsf = fabs(m->ws0 - m->wc0) / (2.0 * M_PI);
    mm->freqs.bsf2 = 2.0 * mm->freqs.bsf;
    mm->period_shaft = 1.0 / fs;
    mm->period_ballpass = 1.0 / mm->freqs.bpfo;
    mm->period_cage = 1.0 / fc;
    mm->analysis_output = O_AYR; /* the sensor acceleration carries the impacts (Sawalhi & Randall 2008) */
    mm->n_forcings = 0;
    mm->forcing_periods[mm->n_forcings++] = mm->period_ballpass;
    if (p->defect) mm->forcing_periods[mm->n_forcings++] = mm->period_cage;
    return SPALL_OK;
nomem:
    mm->self = m;
    destroy(mm);
    memset(mm, 0, sizeof *mm);
    return SPALL_ERROR(SPALL_ENOMEM, "crb: out of memory");
}

static const spall_model_type crb_type = {
    "crb",
    "cylindrical roller bearing: roller orbit/spin/radial DOF, traction with slip, cage, housing + "
    "resonator, roller defect with finite-size contact (seed 001)",
    spall_crb_create_from_case, destroy, init_state, outputs};

const spall_model_type *spall_crb_type(void)
{
    return &crb_type;
}
