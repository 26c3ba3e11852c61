/* spall: model "trb-vehicle" — seed 002's high-speed vehicle with one detailed double-row
 * tapered roller axle-box bearing, coupled through forces (seed 002 Fig. 9, eqs. 32-34).
 *
 * Bodies and degrees of freedom (z up, y left, x forward):
 *   carbody          z, y, roll, pitch, yaw         (5)
 *   2 bogie frames   z, y, roll, pitch, yaw         (10)
 *   4 wheelsets      z, y, roll, yaw                (16; spin = V/R imposed)
 *   8 axle boxes     x, y, z                        (24; box = outer ring, seed 002 2.3)
 *   inner ring       x, y, z of the detailed bearing, on the axle journal (eq. 33)
 *   roller set       x, y, z of the detailed bearing (eq. 34)
 *   8 rail masses    z under each wheel, on pad/ballast springs (track.flexible; else
 *                    held at 0: rigid track)
 * Suspensions are linear spring-dampers between attachment points that are linear in the
 * coordinates (small rotations; heights of the attachment points neglected: roll-lateral
 * coupling through heights is not modelled). Static preloads make the zero state the static
 * equilibrium on a smooth track (gravity on every body, preloaded springs).
 *
 * Wheel-rail contact: normal force Hertz, delta = G N^(2/3) (Zhai's G = 4.57e-8 R^-0.149,
 * R the wheel radius), on a rigid track whose rails follow the synthesised irregularity;
 * tangential: Kalker's linear creep for a conical wheelset of equivalent conicity lambda
 * (Wickens' linear wheelset: F_y = -2 f22 (y'/V - psi), M_z = -2 f11 (b^2 psi'/V +
 * b lambda y / R)), spin creep and gravitational stiffness neglected; a linear flange spring
 * beyond the flange gap. Simplifications stated in docs/models.md.
 *
 * Detailed bearing (railway_trb.c): Palmgren row law along the outer normal, forces by
 * virtual work; outer-race, inner-race and roller defects with seed 002's narrow-defect
 * release in centred windows of half-width arcsin(L / D_race) (after Ma et al. 2022). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "models/model_util_impl.h"
#include "spall/case.h"
#include "spall/kinematics.h"
#include "spall/railway.h"

enum {
    IC = 0,           /* carbody z y roll pitch yaw          */
    IB = 5,           /* bogie b: IB + 5 b                    */
    IW = 15,          /* wheelset w: IW + 4 w: z y roll yaw   */
    IA = 31,          /* axle box a: IA + 3 a: x y z          */
    II = 55,          /* inner ring x y z                     */
    IR = 58,          /* roller set x y z                     */
    IT = 61,          /* rail under wheel 2 w + side: z       */
    NP = 69           /* positions; the state is (q, q')      */
};
#define MAXL 160
/* seed 002 Table 1 "outer/inner race diameter": the bearing OD and bore (inferred here),
 * used only by seed 002's ring-sag roller release */
#define S2_OD 0.240
#define RAMP_T 0.1 /* s: fade-in of the track irregularity (chosen) */
#define S2_BORE 0.130
#define MAXR 256

typedef struct {
    int ia[3], ib[3];
    double ca[3], cb[3];
    int na, nb;
    double k, c, f0;
} link;

typedef struct railway {
    spall_railway_params p;
    spall_track *track;
    double mass[NP];
    link links[MAXL];
    int nlinks;
    double x0;            /* track position of the front axle at t = 0, m  */
    double s_axle[4];     /* distance of each axle behind the front one, m */
    double delta0[8];     /* static wheel-rail compression, m              */
    double n0[8];         /* static wheel load, N                          */
    double dz0, dy0;      /* static bearing offset (inner - outer), m      */
    double w_s, w_c, w_r; /* shaft, cage, roller spin (rad/s)              */
    double half[SPALL_RAILWAY_MAX_DEFECTS], rel[SPALL_RAILWAY_MAX_DEFECTS][2];
    double flat_len, circ;
    double win_lo, win_hi;
    int win_valid;
    /* last evaluation */
    double Q[MAXR], release[MAXR], fbrg[3], N[8], drop;
    int nloaded;
    double bound[2 * NP];
    spall_output_info *out;
    size_t n_out;
    const char *names[2 * NP];
    const char *units[2 * NP];
    char namebuf[2 * NP][16];
} railway;

static inline double wrap_pi(double a)
{
    a = fmod(a, 2.0 * M_PI);
    if (a > M_PI) a -= 2.0 * M_PI;
    if (a < -M_PI) a += 2.0 * M_PI;
    return a;
}

/* ---------------------------------------------------------------- parameters */

spall_status spall_railway_params_default(const spall_bearing *b, spall_railway_params *p)
{
    if (!b || !p) return SPALL_ERROR(SPALL_EINVAL, "trb-vehicle: NULL argument");
    memset(p, 0, sizeof *p);
    spall_status st = spall_trb_from_bearing(b, &p->trb);
    if (st) return st;
    p->speed = 200.0 / 3.6;
    p->wheel_radius = 0.46; /* derived here: R = 0.46 m reproduces S2 Table 2 */
    p->gravity = 9.81;
    /* CRH6 intercity EMU, Adv. Civ. Eng. 2020 art. 4515319 Table 1 (t -> kg, t m^2 -> kg m^2) */
    p->m_c = 37200;
    p->i_cx = 1.076e5;
    p->i_cy = 1.4268e6;
    p->i_cz = 1.4027e6;
    p->m_b = 2700;
    p->i_bx = 2190;
    p->i_by = 1480;
    p->i_bz = 2700;
    p->m_w = 1935;
    p->i_wx = 950;
    p->i_wz = 950;
    p->a_bogie = 8.75;     /* bogie centre distance 17.5 m */
    p->a_axle = 1.25;      /* wheelbase 2.5 m */
    p->b_contact = 0.7465; /* rolling-circle span 1493 mm */
    p->b_prim = 1.05;      /* primary lateral span 2.10 m (read as the full span) */
    p->b_sec = 1.01;       /* air-spring lateral span 2.02 m */
    /* chosen (no published set found for these; plausible ranges in docs/models.md) */
    p->m_box = 70.0;
    p->m_in = 10.0;
    double vr = M_PI / 4.0 * b->d * b->d * b->length;
    p->m_roll = 2.0 * b->z * vr * b->element.rho;
    p->k_pz = 0.9e6;
    p->c_pz = 1.0e4;
    p->k_px = 1.2e7;
    p->k_py = 5.0e6;
    p->c_py = 0.0;
    p->k_sz = 2.0e5;
    p->c_sz = 2.0e4;
    p->k_sy = 1.5e5;
    p->c_sy = 3.0e4;
    p->k_sx = 1.5e5;
    p->c_yaw = 2.5e5;
    p->k_roll = 2.5e6;
    p->hertz_g = 4.57e-8 * pow(p->wheel_radius, -0.149);
    p->f11 = 1.0e7;
    p->f22 = 1.0e7;
    p->conicity = 0.1;
    p->flange_gap = 8e-3;
    p->k_flange = 3e7;
    p->k_brg = 2e9;
    p->c_brg = 3e4;
    p->c_ring = 3e4;
    p->k_in = 5e9;
    p->c_in = 2e4;
    p->k_r = 1e8;
    p->c_r = 1e3;
    p->flexible_track = 0;
    p->m_rail = 200.0;
    p->k_track = 1.5e8;
    p->c_track = 1.2e5;
    p->detailed_box = 0;
    p->release_mode = SPALL_RELEASE_DERIVED;
    p->track = spall_track_opts_default();
    p->track.level = SPALL_TRACK_NONE;
    p->flat = SPALL_FLAT_NONE;
    p->flat_depth = 0.1e-3;
    p->flat_length = 90e-3;
    p->flat_pos = 0.5;
    return SPALL_OK;
}

/* ---------------------------------------------------------------- links */

typedef struct {
    int idx[3];
    double c[3];
    int n;
} lin;

static lin L1(int i, double c)
{
    lin l = {{i, 0, 0}, {c, 0, 0}, 1};
    return l;
}

static lin L2(int i, double c, int j, double d)
{
    lin l = {{i, j, 0}, {c, d, 0}, 2};
    return l;
}

static lin L3(int i, double c, int j, double d, int k, double e)
{
    lin l = {{i, j, k}, {c, d, e}, 3};
    return l;
}

static int add_link(railway *m, lin a, lin b, double k, double c, double f0)
{
    if (m->nlinks >= MAXL) return -1;
    link *l = &m->links[m->nlinks++];
    memcpy(l->ia, a.idx, sizeof l->ia);
    memcpy(l->ca, a.c, sizeof l->ca);
    l->na = a.n;
    memcpy(l->ib, b.idx, sizeof l->ib);
    memcpy(l->cb, b.c, sizeof l->cb);
    l->nb = b.n;
    l->k = k;
    l->c = c;
    l->f0 = f0;
    return 0;
}

/* Body points: z at (X, Y), y at X, x at Y (small rotations). */
static lin car_z(double X, double Y) { return L3(IC + 0, 1.0, IC + 2, Y, IC + 3, -X); }
static lin car_y(double X) { return L2(IC + 1, 1.0, IC + 4, X); }
static lin car_x(double Y) { return L1(IC + 4, -Y); }
static lin bog_z(int b, double X, double Y) { return L3(IB + 5 * b, 1.0, IB + 5 * b + 2, Y, IB + 5 * b + 3, -X); }
static lin bog_y(int b, double X) { return L2(IB + 5 * b + 1, 1.0, IB + 5 * b + 4, X); }
static lin bog_x(int b, double Y) { return L1(IB + 5 * b + 4, -Y); }
static lin ws_z(int w, double Y) { return L2(IW + 4 * w, 1.0, IW + 4 * w + 2, Y); }
static lin ws_y(int w) { return L1(IW + 4 * w + 1, 1.0); }
static lin ws_x(int w, double Y) { return L1(IW + 4 * w + 3, -Y); }

static double lin_eval(const int *idx, const double *c, int n, const double *q)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += c[i] * q[idx[i]];
    return s;
}

/* ---------------------------------------------------------------- defects */

/* Defect windows (after Ma et al. 2022, fixed here): centred, half-width arcsin(L/D_race). td decides
 * in/out (the middle of the current edge-free interval), so every stage of a step sees the
 * same branch. Fills m->release. */
static void defect_release(railway *m, double td)
{
    const spall_railway_params *p = &m->p;
    const int z = p->trb.z;
    memset(m->release, 0, sizeof(double) * 2 * (size_t)z);
    const double step = 2.0 * M_PI / z, phi1 = m->w_c * td;
    for (size_t k = 0; k < p->n_defects; k++) {
        const spall_railway_defect *d = &p->defects[k];
        if (d->race == 2) {
            double ps = d->angle + m->w_r * td;
            if (fabs(wrap_pi(ps - 0.5 * M_PI)) < m->half[k]) m->release[d->row * z + d->roller] += m->rel[k][0];
            if (fabs(wrap_pi(ps - 1.5 * M_PI)) < m->half[k]) m->release[d->row * z + d->roller] += m->rel[k][1];
            continue;
        }
        double th_d = d->race == 1 ? d->angle : d->angle + m->w_s * td;
        for (int j = 0; j < z; j++)
            if (fabs(wrap_pi(phi1 + step * j - th_d)) < m->half[k]) m->release[d->row * z + j] += m->rel[k][0];
    }
}

/* First time > t at which a + w (t' - t) = e (mod P). */
static double next_cross(double t, double a, double w, double e, double P)
{
    if (w == 0.0) return INFINITY;
    double gap = fmod((e - a) * (w > 0 ? 1.0 : -1.0), P);
    if (gap < 0.0) gap += P;
    if (gap <= 1e-12 * P) gap += P;
    return t + gap / fabs(w);
}

static double next_edge(double t, void *ctx)
{
    railway *m = (railway *)ctx;
    const spall_railway_params *p = &m->p;
    double best = INFINITY;
    const int z = p->trb.z;
    for (size_t k = 0; k < p->n_defects; k++) {
        const spall_railway_defect *d = &p->defects[k];
        double h = m->half[k];
        if (d->race == 2) {
            double ps = d->angle + m->w_r * t;
            double e[4] = {0.5 * M_PI - h, 0.5 * M_PI + h, 1.5 * M_PI - h, 1.5 * M_PI + h};
            for (int i = 0; i < 4; i++) best = fmin(best, next_cross(t, ps, m->w_r, e[i], 2 * M_PI));
            continue;
        }
        double rate = d->race == 1 ? m->w_c : m->w_c - m->w_s;
        double th_d = d->race == 1 ? d->angle : d->angle + m->w_s * t;
        for (int j = 0; j < z; j++) {
            double a = m->w_c * t + 2.0 * M_PI * j / z - th_d;
            best = fmin(best, next_cross(t, a, rate, -h, 2 * M_PI));
            best = fmin(best, next_cross(t, a, rate, h, 2 * M_PI));
        }
    }
    if (p->flat != SPALL_FLAT_NONE) {
        double u = p->speed * t - p->flat_pos;
        double e[3] = {0.0, 0.5 * m->flat_len, m->flat_len};
        for (int i = 0; i < 3; i++) best = fmin(best, next_cross(t, u, p->speed, e[i], m->circ));
    }
    m->win_lo = t;
    m->win_hi = best;
    m->win_valid = 1;
    return best;
}

/* ---------------------------------------------------------------- right-hand side */

static int rhs(double t, const double *y, double *dy, void *ctx)
{
    railway *m = (railway *)ctx;
    const spall_railway_params *p = &m->p;
    const double *q = y, *v = y + NP;
    double F[NP];
    memset(F, 0, sizeof F);
    /* gravity on every translating body (z up) */
    const double g = p->gravity;
    F[IC] -= p->m_c * g;
    for (int b = 0; b < 2; b++) F[IB + 5 * b] -= p->m_b * g;
    for (int w = 0; w < 4; w++) F[IW + 4 * w] -= p->m_w * g;
    for (int a = 0; a < 8; a++) F[IA + 3 * a + 2] -= p->m_box * g;
    F[II + 2] -= p->m_in * g;
    F[IR + 2] -= p->m_roll * g;
    /* suspensions and linear bearings */
    for (int i = 0; i < m->nlinks; i++) {
        const link *l = &m->links[i];
        double d = lin_eval(l->ia, l->ca, l->na, q) - lin_eval(l->ib, l->cb, l->nb, q);
        double dv = lin_eval(l->ia, l->ca, l->na, v) - lin_eval(l->ib, l->cb, l->nb, v);
        double f = l->f0 + l->k * d + l->c * dv;
        for (int j = 0; j < l->na; j++) F[l->ia[j]] -= l->ca[j] * f;
        for (int j = 0; j < l->nb; j++) F[l->ib[j]] += l->cb[j] * f;
    }
    /* detailed bearing: defects, rows, virtual-work forces (inner ring +f, outer ring -f) */
    const int box = IA + 3 * p->detailed_box;
    double td = t;
    if (m->win_valid && t >= m->win_lo && t <= m->win_hi && isfinite(m->win_hi))
        td = 0.5 * (m->win_lo + m->win_hi);
    const double *rel = NULL;
    if (p->n_defects) {
        defect_release(m, td);
        rel = m->release;
    }
    double ddx = q[II] - q[box], ddy = q[II + 1] - q[box + 1] + m->dy0, ddz = q[II + 2] - q[box + 2] + m->dz0;
    double fb[3];
    m->nloaded = spall_trb_forces(&p->trb, ddx, ddy, ddz, m->w_c * t, rel, m->Q, fb);
    for (int i = 0; i < 3; i++) {
        double fd = fb[i] - p->c_ring * (v[II + i] - v[box + i]);
        F[II + i] += fd;
        F[box + i] -= fd;
        m->fbrg[i] = fd;
    }
    /* roller set (eq. 34): net contact force -F_o + F_i + F_f of every roller, which the
     * corrected flange factor makes vanish (roller equilibrium); computed, not assumed */
    {
        const spall_trb *tr = &p->trb;
        const double cao = cos(tr->alpha_o), sao = sin(tr->alpha_o), cai = cos(tr->alpha_i),
                     sai = sin(tr->alpha_i), caf = cos(tr->alpha_f), saf = sin(tr->alpha_f);
        const double kr = -cao + tr->c_i * cai - tr->c_f * caf, ka = -sao + tr->c_i * sai + tr->c_f * saf;
        double rx = 0, ry = 0, rz = 0;
        for (int j = 0; j < tr->z; j++) {
            double th = m->w_c * t + 2.0 * M_PI * j / tr->z, qs = m->Q[j] + m->Q[tr->z + j];
            rx += kr * qs * sin(th);
            rz += kr * qs * cos(th);
            ry += ka * (m->Q[j] - m->Q[tr->z + j]);
        }
        F[IR] += rx;
        F[IR + 1] += ry;
        F[IR + 2] += rz;
    }
    /* wheel-rail contact */
    const double V = p->speed;
    m->drop = 0.0;
    for (int w = 0; w < 4; w++) {
        double xw = m->x0 + V * t - m->s_axle[w], rails[4] = {0, 0, 0, 0}, ya = 0.0, yas = 0.0;
        if (m->track) {
            spall_track_rails(m->track, xw, rails);
            ya = spall_track_eval(m->track, SPALL_TRACK_ALIGNMENT, xw, &yas);
            /* the irregularity fades in over RAMP_T (a cosine taper, chosen) so that the
             * vehicle, which starts in its smooth-track equilibrium, is not struck by a step */
            if (t < RAMP_T) {
                double rr = 0.5 * (1.0 - cos(M_PI * t / RAMP_T));
                for (int i = 0; i < 4; i++) rails[i] *= rr;
                ya *= rr;
                yas *= rr;
            }
        }
        const int iz = IW + 4 * w;
        for (int s = 0; s < 2; s++) {
            double sg = s == 0 ? 1.0 : -1.0;
            double zc = q[iz] + sg * p->b_contact * q[iz + 2];
            const int ir = IT + 2 * w + s;
            double dlt = m->delta0[2 * w + s] + rails[s] + q[ir] - zc;
            if (p->flat != SPALL_FLAT_NONE && p->flat_wheel == 2 * w + s) {
                double u = fmod(V * t - p->flat_pos, m->circ);
                if (u < 0) u += m->circ;
                double dr = p->flat == SPALL_FLAT_NEW ? spall_flat_new_drop(p->wheel_radius, p->flat_depth, u)
                                                      : spall_flat_old_drop(p->flat_depth, p->flat_length, u - 0.5 * p->flat_length);
                dlt -= dr;
                m->drop = dr;
            }
            double N = dlt > 0 ? pow(dlt / p->hertz_g, 1.5) : 0.0;
            m->N[2 * w + s] = N;
            if (p->flexible_track) /* preloaded track spring: static rail position 0 */
                F[ir] += m->n0[2 * w + s] - N - p->k_track * q[ir] - p->c_track * v[ir];
            F[iz] += N;
            F[iz + 2] += sg * p->b_contact * N;
        }
        double yr = q[iz + 1] - ya, vyr = v[iz + 1] - V * yas, psi = q[iz + 3], vpsi = v[iz + 3];
        double fy = -2.0 * p->f22 * (vyr / V - psi);
        double mz = -2.0 * p->f11 * (p->b_contact * p->b_contact * vpsi / V +
                                     p->b_contact * p->conicity * yr / p->wheel_radius);
        if (yr > p->flange_gap) fy -= p->k_flange * (yr - p->flange_gap);
        if (yr < -p->flange_gap) fy -= p->k_flange * (yr + p->flange_gap);
        F[iz + 1] += fy;
        F[iz + 3] += mz;
    }
    for (int i = 0; i < NP; i++) {
        dy[i] = v[i];
        dy[NP + i] = F[i] / m->mass[i];
    }
    if (!p->flexible_track)
        for (int i = IT; i < IT + 8; i++) dy[i] = dy[NP + i] = 0.0;
    return 0;
}

/* ---------------------------------------------------------------- instance */

static void init_state(const spall_model *mm, double *y)
{
    (void)mm;
    memset(y, 0, 2 * NP * sizeof *y); /* the static equilibrium (preloaded springs) */
}

static int outputs(spall_model *mm, double t, const double *y, double *out)
{
    railway *m = (railway *)mm->self;
    double dy[2 * NP];
    int rc = rhs(t, y, dy, m);
    if (rc) return rc;
    const int box = IA + 3 * m->p.detailed_box, z = m->p.trb.z;
    const int w = m->p.detailed_box / 2, side = m->p.detailed_box % 2;
    double qm[2] = {0, 0};
    for (int r = 0; r < 2; r++)
        for (int j = 0; j < z; j++) qm[r] = fmax(qm[r], m->Q[r * z + j]);
    double sg = side == 0 ? 1.0 : -1.0;
    size_t k = 0;
    out[k++] = dy[NP + box + 2];
    out[k++] = dy[NP + box + 1];
    out[k++] = dy[NP + box];
    out[k++] = dy[NP + II + 2];
    out[k++] = dy[NP + II + 1];
    out[k++] = dy[NP + II];
    out[k++] = y[II] - y[box];
    out[k++] = y[II + 1] - y[box + 1];
    out[k++] = y[II + 2] - y[box + 2];
    out[k++] = m->fbrg[2];
    out[k++] = m->fbrg[1];
    out[k++] = qm[0];
    out[k++] = qm[1];
    out[k++] = (double)m->nloaded;
    out[k++] = m->p.trb.c_i * fmax(qm[0], qm[1]);
    out[k++] = m->p.trb.c_f * fmax(qm[0], qm[1]);
    out[k++] = m->N[m->p.detailed_box];
    out[k++] = dy[NP + IW + 4 * w] + sg * m->p.b_prim * dy[NP + IW + 4 * w + 2];
    out[k++] = dy[NP + IB + 5 * (w / 2)];
    out[k++] = dy[NP + IC];
    out[k++] = y[IW + 4 * w + 1];
    out[k++] = m->drop;
    if (m->p.roller_forces)
        for (int j = 0; j < 2 * z; j++) out[k++] = m->Q[j];
    return 0;
}

static void destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    railway *m = (railway *)mm->self;
    spall_track_free(m->track);
    free(m->out);
    free(m);
    mm->self = NULL;
}

static spall_status chk(const char *name, double v, double lo, double hi)
{
    if (!isfinite(v) || v < lo || v > hi)
        return SPALL_ERROR(SPALL_ERANGE, "trb-vehicle: %s = %g is outside [%g, %g]", name, v, lo, hi);
    return SPALL_OK;
}

static const char *const out_spec[][3] = {
    {"az_outer", "m/s^2", "outer ring / axle box vertical acceleration (detailed box)"},
    {"ay_outer", "m/s^2", "outer ring / axle box lateral acceleration"},
    {"ax_outer", "m/s^2", "outer ring / axle box longitudinal acceleration"},
    {"az_inner", "m/s^2", "inner ring vertical acceleration"},
    {"ay_inner", "m/s^2", "inner ring lateral acceleration"},
    {"ax_inner", "m/s^2", "inner ring longitudinal acceleration"},
    {"x_rel", "m", "axis trajectory: inner minus outer ring, longitudinal"},
    {"y_rel", "m", "axis trajectory: inner minus outer ring, lateral"},
    {"z_rel", "m", "axis trajectory: inner minus outer ring, vertical (from static)"},
    {"fz_bearing", "N", "bearing force on the inner ring, vertical"},
    {"fy_bearing", "N", "bearing force on the inner ring, lateral"},
    {"qo_max1", "N", "largest roller-outer race force Q_o, row 1"},
    {"qo_max2", "N", "largest roller-outer race force Q_o, row 2"},
    {"n_loaded", "1", "number of loaded rollers (both rows)"},
    {"qi_max", "N", "largest roller-inner race force Q_i = c_i Q_o"},
    {"qf_max", "N", "largest roller-flange force Q_f = c_f Q_o"},
    {"n_wheel", "N", "wheel-rail normal force under the detailed box's wheel"},
    {"az_journal", "m/s^2", "axle journal vertical acceleration (detailed side)"},
    {"az_bogie", "m/s^2", "bogie frame vertical acceleration (centre)"},
    {"az_carbody", "m/s^2", "carbody vertical acceleration (centre)"},
    {"y_wheelset", "m", "lateral displacement of the detailed box's wheelset"},
    {"flat_drop", "m", "wheel-flat radius reduction under the flat wheel"},
};
#define N_BASE_OUT (sizeof out_spec / sizeof out_spec[0])

spall_status spall_railway_create(const spall_railway_params *pp, spall_model *mm)
{
    spall_status st;
    if (!pp || !mm) return SPALL_ERROR(SPALL_EINVAL, "trb-vehicle: NULL argument");
    memset(mm, 0, sizeof *mm);
    const spall_railway_params *p = pp;
    if ((st = chk("train speed (m/s)", p->speed, 0.1, 200))) return st;
    if ((st = chk("wheel radius (m)", p->wheel_radius, 0.2, 1.0))) return st;
    if ((st = chk("detailed axle box", p->detailed_box, 0, 7))) return st;
    if ((st = chk("flat wheel", p->flat_wheel, 0, 7))) return st;
    if (p->flexible_track) {
        if ((st = chk("rail mass (kg)", p->m_rail, 1.0, 1e5))) return st;
        if ((st = chk("track stiffness (N/m)", p->k_track, 1e5, 1e12))) return st;
        if ((st = chk("track damping (N s/m)", p->c_track, 0.0, 1e9))) return st;
    }
    if (p->trb.z < 3 || 2 * p->trb.z > MAXR) return SPALL_ERROR(SPALL_ERANGE, "trb-vehicle: %d rollers per row outside [3, %d]", p->trb.z, MAXR / 2);
    double masses[] = {p->m_c, p->i_cx, p->i_cy, p->i_cz, p->m_b, p->i_bx, p->i_by, p->i_bz, p->m_w, p->i_wx, p->i_wz, p->m_box, p->m_in, p->m_roll};
    for (size_t i = 0; i < sizeof masses / sizeof masses[0]; i++)
        if ((st = chk("mass or inertia", masses[i], 1e-3, 1e8))) return st;
    if (p->flat != SPALL_FLAT_NONE) {
        if ((st = chk("flat depth (m)", p->flat_depth, 1e-7, 0.01))) return st;
        if (p->flat == SPALL_FLAT_OLD && p->flat_length < spall_flat_old_min_length(p->wheel_radius, p->flat_depth))
            return SPALL_ERROR(SPALL_EGEOM,
                               "wheel.flat_length = %.4g mm: an old flat of depth %.4g mm on R = %.4g m must be at "
                               "least pi sqrt(2 R d) = %.4g mm long for the wheel to stay convex (derived in docs/models.md)",
                               p->flat_length * 1e3, p->flat_depth * 1e3, p->wheel_radius,
                               spall_flat_old_min_length(p->wheel_radius, p->flat_depth) * 1e3);
    }
    if (p->n_defects > SPALL_RAILWAY_MAX_DEFECTS)
        return SPALL_ERROR(SPALL_ERANGE, "trb-vehicle: %zu defects, at most %d", p->n_defects, SPALL_RAILWAY_MAX_DEFECTS);
    railway *m = calloc(1, sizeof *m);
    if (!m) return SPALL_ERROR(SPALL_ENOMEM, "trb-vehicle: out of memory");
    m->p = *p;
    const spall_trb *tr = &m->p.trb;
    /* kinematics (Harris & Kotzalas 2006 ch. 8): shaft V/R, cage, roller spin */
    double gam = tr->d * cos(tr->alpha_o) / tr->dm;
    m->w_s = p->speed / p->wheel_radius;
    m->w_c = 0.5 * m->w_s * (1.0 - gam);
    m->w_r = tr->dm / (2.0 * tr->d) * (1.0 - gam * gam) * m->w_s;
    for (size_t k = 0; k < p->n_defects; k++) {
        const spall_railway_defect *d = &p->defects[k];
        double L = d->width;
        if (d->race < 0 || d->race > 2 || d->row < 0 || d->row > 1 || d->roller < 0 || d->roller >= tr->z ||
            !(L > 0) || !(L < tr->d) || !(d->depth > 0)) {
            double dd = p->trb.d;
            free(m);
            return SPALL_ERROR(SPALL_EGEOM,
                               "trb-vehicle: defect %zu (race %d, row %d, roller %d, width %.4g mm, depth %.4g mm): "
                               "seed 002's model needs 0 < width < D = %.4g mm and depth > 0",
                               k + 1, d->race, d->row, d->roller, L * 1e3, d->depth * 1e3, dd * 1e3);
        }
        double hmax = spall_trb_hmax(tr, L);
        if (d->race == 2) {
            m->half[k] = asin(L / tr->d);
            /* [0]: against the outer race, [1]: against the inner race */
            double ro = spall_trb_roller_release(tr, L, 0, p->release_mode, S2_OD);
            double ri = spall_trb_roller_release(tr, L, 1, p->release_mode, S2_BORE);
            m->rel[k][0] = fmin(d->depth, ro);
            m->rel[k][1] = fmin(d->depth, ri);
        } else {
            double rr = d->race == 1 ? tr->r_out : tr->r_in;
            m->half[k] = asin(L / (2.0 * rr));
            m->rel[k][0] = fmin(d->depth, hmax); /* H_0 = H_max if H >= H_max, else H */
        }
    }
    m->circ = 2.0 * M_PI * p->wheel_radius;
    m->flat_len = p->flat == SPALL_FLAT_NEW ? spall_flat_new_length(p->wheel_radius, p->flat_depth) : p->flat_length;
    /* masses */
    m->mass[IC] = p->m_c;
    m->mass[IC + 1] = p->m_c;
    m->mass[IC + 2] = p->i_cx;
    m->mass[IC + 3] = p->i_cy;
    m->mass[IC + 4] = p->i_cz;
    for (int b = 0; b < 2; b++) {
        m->mass[IB + 5 * b] = m->mass[IB + 5 * b + 1] = p->m_b;
        m->mass[IB + 5 * b + 2] = p->i_bx;
        m->mass[IB + 5 * b + 3] = p->i_by;
        m->mass[IB + 5 * b + 4] = p->i_bz;
    }
    for (int w = 0; w < 4; w++) {
        m->mass[IW + 4 * w] = m->mass[IW + 4 * w + 1] = p->m_w;
        m->mass[IW + 4 * w + 2] = p->i_wx;
        m->mass[IW + 4 * w + 3] = p->i_wz;
    }
    for (int a = 0; a < 8; a++) m->mass[IA + 3 * a] = m->mass[IA + 3 * a + 1] = m->mass[IA + 3 * a + 2] = p->m_box;
    for (int i = 0; i < 3; i++) {
        m->mass[II + i] = p->m_in;
        m->mass[IR + i] = p->m_roll;
    }
    for (int i = IT; i < IT + 8; i++) m->mass[i] = p->flexible_track ? p->m_rail : 1.0;
    /* static loads (z up: a preload f0 = -load on a link whose end a is the upper body) */
    const double g = p->gravity;
    const double l_air = p->m_c * g / 4.0, l_prim = (p->m_c / 8.0 + p->m_b / 4.0) * g;
    const double l_box = l_prim + p->m_box * g;
    int bad = 0;
    for (int b = 0; b < 2; b++) {
        double Xb = b == 0 ? p->a_bogie : -p->a_bogie;
        for (int s = 0; s < 2; s++) {
            double Y = (s == 0 ? 1.0 : -1.0) * p->b_sec;
            bad |= add_link(m, car_z(Xb, Y), bog_z(b, 0, Y), p->k_sz, p->c_sz, -l_air);
            bad |= add_link(m, car_y(Xb), bog_y(b, 0), p->k_sy, p->c_sy, 0);
            bad |= add_link(m, car_x(Y), bog_x(b, Y), p->k_sx, p->c_yaw, 0);
        }
        bad |= add_link(m, L1(IC + 2, 1.0), L1(IB + 5 * b + 2, 1.0), p->k_roll, 0, 0);
    }
    for (int w = 0; w < 4; w++) {
        int b = w / 2;
        double Xa = (w % 2 == 0) ? p->a_axle : -p->a_axle;
        for (int s = 0; s < 2; s++) {
            int a = 2 * w + s, ia = IA + 3 * a;
            double sg = s == 0 ? 1.0 : -1.0, Y = sg * p->b_prim;
            bad |= add_link(m, bog_z(b, Xa, Y), L1(ia + 2, 1.0), p->k_pz, p->c_pz, -l_prim);
            bad |= add_link(m, bog_y(b, Xa), L1(ia + 1, 1.0), p->k_py, p->c_py, 0);
            bad |= add_link(m, bog_x(b, Y), L1(ia, 1.0), p->k_px, 0, 0);
            if (a != p->detailed_box) {
                bad |= add_link(m, L1(ia + 2, 1.0), ws_z(w, Y), p->k_brg, p->c_brg, -l_box);
                bad |= add_link(m, L1(ia + 1, 1.0), ws_y(w), p->k_brg, p->c_brg, 0);
                bad |= add_link(m, L1(ia, 1.0), ws_x(w, Y), p->k_brg, p->c_brg, 0);
            } else {
                double l_in = l_box + (p->m_in + p->m_roll) * g;
                bad |= add_link(m, L1(II + 2, 1.0), ws_z(w, Y), p->k_in, p->c_in, -l_in);
                bad |= add_link(m, L1(II + 1, 1.0), ws_y(w), p->k_in, p->c_in, 0);
                bad |= add_link(m, L1(II, 1.0), ws_x(w, Y), p->k_in, p->c_in, 0);
                for (int i = 0; i < 3; i++)
                    bad |= add_link(m, L1(IR + i, 1.0), L1(II + i, 1.0), p->k_r, p->c_r, i == 2 ? -p->m_roll * g : 0);
            }
        }
        /* static wheel loads from the wheelset's force and roll-moment balance: journal loads
         * J at +-b_prim (the detailed side also carries the inner ring and rollers), wheels at
         * +-b_contact */
        double J[2];
        for (int s = 0; s < 2; s++) J[s] = l_box + (2 * w + s == p->detailed_box ? (p->m_in + p->m_roll) * g : 0.0);
        for (int s = 0; s < 2; s++) {
            double sg = s == 0 ? 1.0 : -1.0;
            double n0 = 0.5 * (J[0] + J[1] + p->m_w * g) + sg * 0.5 * (p->b_prim / p->b_contact) * (J[0] - J[1]);
            m->delta0[2 * w + s] = p->hertz_g * pow(n0, 2.0 / 3.0);
            m->n0[2 * w + s] = n0;
        }
    }
    if (bad) {
        free(m);
        return SPALL_ERROR(SPALL_ENOMEM, "trb-vehicle: link table full");
    }
    st = spall_trb_static(tr, l_box, 0.0, 0.0, &m->dy0, &m->dz0);
    if (st) {
        free(m);
        return st;
    }
    m->s_axle[0] = 0;
    m->s_axle[1] = 2 * p->a_axle;
    m->s_axle[2] = 2 * p->a_bogie;
    m->s_axle[3] = 2 * p->a_bogie + 2 * p->a_axle;
    m->x0 = m->s_axle[3] + 5.0;
    if (p->track.level != SPALL_TRACK_NONE) {
        spall_track_opts to = p->track;
        to.b = 0.75;
        if (to.length < m->x0 + 10.0) to.length = m->x0 + 10.0;
        st = spall_track_create(&to, &m->track);
        if (st) {
            free(m);
            return st;
        }
    }
    /* physical bounds (chosen): bodies within 0.5 m / 1 rad, bearing rings within 1 mm */
    for (int i = 0; i < 2 * NP; i++) m->bound[i] = i < NP ? 0.5 : INFINITY;
    m->bound[II] = m->bound[II + 1] = m->bound[II + 2] = 0.5;
    m->n_out = N_BASE_OUT + (p->roller_forces ? 2 * (size_t)tr->z : 0);
    m->out = calloc(m->n_out, sizeof *m->out);
    if (!m->out) {
        spall_track_free(m->track);
        free(m);
        return SPALL_ERROR(SPALL_ENOMEM, "trb-vehicle: out of memory");
    }
    for (size_t k = 0; k < N_BASE_OUT; k++) spall_model_set_output(&m->out[k], out_spec[k][0], out_spec[k][1], out_spec[k][2]);
    for (int j = 0; p->roller_forces && j < 2 * tr->z; j++) {
        char nm[32], doc[80];
        snprintf(nm, sizeof nm, "Q%d_%d", j / tr->z + 1, j % tr->z + 1);
        snprintf(doc, sizeof doc, "roller-outer race force, row %d roller %d", j / tr->z + 1, j % tr->z + 1);
        spall_model_set_output(&m->out[N_BASE_OUT + (size_t)j], nm, "N", doc);
    }
    static const char *const body[] = {"car_z", "car_y", "car_roll", "car_pitch", "car_yaw"};
    for (int i = 0; i < NP; i++) {
        const char *u = "m";
        if (i < 5) {
            snprintf(m->namebuf[i], 16, "%s", body[i]);
            if (i >= 2) u = "rad";
        } else if (i < IW) {
            int b = (i - IB) / 5, c = (i - IB) % 5;
            snprintf(m->namebuf[i], 16, "bog%d_%s", b + 1, body[c] + 4);
            if (c >= 2) u = "rad";
        } else if (i < IA) {
            static const char *const wn[] = {"z", "y", "roll", "yaw"};
            int w = (i - IW) / 4, c = (i - IW) % 4;
            snprintf(m->namebuf[i], 16, "ws%d_%s", w + 1, wn[c]);
            if (c >= 2) u = "rad";
        } else if (i < II) {
            int a = (i - IA) / 3, c = (i - IA) % 3;
            snprintf(m->namebuf[i], 16, "box%d_%c", a + 1, "xyz"[c]);
        } else if (i < IR) {
            snprintf(m->namebuf[i], 16, "inner_%c", "xyz"[i - II]);
        } else if (i < IT) {
            snprintf(m->namebuf[i], 16, "roll_%c", "xyz"[i - IR]);
        } else {
            snprintf(m->namebuf[i], 16, "rail%d_z", i - IT + 1);
        }
        snprintf(m->namebuf[NP + i], 16, "v_%.13s", m->namebuf[i]);
        m->names[i] = m->namebuf[i];
        m->names[NP + i] = m->namebuf[NP + i];
        m->units[i] = u;
        m->units[NP + i] = strcmp(u, "m") == 0 ? "m/s" : "rad/s";
    }
    mm->type = spall_railway_type();
    mm->self = m;
    mm->n_state = 2 * NP;
    mm->state_names = m->names;
    mm->state_units = m->units;
    mm->ode.n = 2 * NP;
    mm->ode.rhs = rhs;
    mm->ode.next_discontinuity = (p->n_defects || p->flat != SPALL_FLAT_NONE) ? next_edge : NULL;
    mm->ode.bound = m->bound;
    mm->ode.names = m->names;
    mm->ode.ctx = m;
    mm->n_outputs = m->n_out;
    mm->outputs = m->out;
    double fs = m->w_s / (2.0 * M_PI);
    mm->freqs.shaft = fs;
    mm->freqs.ftf = m->w_c / (2.0 * M_PI);
    mm->freqs.bpfo = tr->z * mm->freqs.ftf;
    mm->freqs.bpfi = tr->z * (fs - mm->freqs.ftf);
    mm->freqs.bsf = m->w_r / (2.0 * M_PI);
    mm->freqs.bsf2 = 2.0 * mm->freqs.bsf;
    mm->period_shaft = 1.0 / fs;
    mm->period_ballpass = 1.0 / mm->freqs.bpfo;
    mm->period_cage = 1.0 / mm->freqs.ftf;
    mm->n_forcings = 1;
    mm->forcing_periods[0] = 1.0 / fs; /* wheel revolution (flats) */
    mm->analysis_output = 0;
    return SPALL_OK;
}

static const spall_model_type railway_type = {
    "trb-vehicle",
    "seed 002: high-speed vehicle (carbody, 2 bogies, 4 wheelsets, 8 axle boxes) with one detailed "
    "double-row TRB axle box; German track spectra, wheel flats",
    spall_railway_create_from_case, destroy, init_state, outputs};

const spall_model_type *spall_railway_type(void)
{
    return &railway_type;
}
