/* spall: the housing model — shaft, bearing, pedestal and a high-frequency resonator
 * (Sawalhi & Randall 2008; pedestal of seed 003, Niu et al. 2014).
 * Equations: include/spall/housing.h and docs/parts/housing.md.
 *
 * Defect windows, their edges and the once-per-interval in/out decision are the shared
 * module src/models/defect_windows.c (as in rotor2dof). Two additions over rotor2dof:
 *  - speed fluctuation: every kinematic angle is a linear function of the kinematic time
 *    tau(t) = t + (A/W)(1 - cos W t); defect edges are found in tau and mapped back to t
 *    by a safeguarded Newton iteration (tau is strictly increasing for A < 1);
 *  - random slip: element j carries a phase offset eps_j that is redrawn each time the
 *    element's nominal azimuth crosses the line opposite the load (the middle of the
 *    unloaded zone). The offsets are pure functions of (seed, j, passage number), so they
 *    do not depend on step sizes, rejected steps or chunking, and the crossings are
 *    scheduled discontinuities: between two of them the offsets are fixed, and defect
 *    edges are computed with them exactly. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "models/defect_windows_impl.h"
#include "models/model_util_impl.h"
#include "spall/contact.h"
#include "spall/housing.h"
#include "spall/quasistatic.h"

enum { XS = 0, YS = 1, XP = 2, YP = 3, UR = 4, NDOF = 5, NSTATE = 10 };
enum {
    O_XS,
    O_YS,
    O_XP,
    O_YP,
    O_UR,
    O_AXS,
    O_AYS,
    O_AXP,
    O_AYP,
    O_AH,
    O_AS,
    O_FX,
    O_FY,
    O_NL,
    O_FSH,
    O_ANG,
    O_TACH,
    O_N
};

typedef struct housing {
    spall_housing_params p;
    spall_dwin dw;
    double cstep, sstep, step;
    double ex, ey;     /* load / resonator direction                          */
    double cp_x, cp_y; /* pedestal damping, N s/m                              */
    double kr, cr;     /* resonator stiffness and damping                      */
    double fs_x, fs_y; /* constant forces on the shaft, N                      */
    double fp_x, fp_y; /* constant forces on the pedestal, N                   */
    double fr_g;       /* gravity on the resonator, N                          */
    double wfl;        /* 2 pi speed_freq, rad/s                               */
    double reset;      /* slip reset line (space frame), rad                   */
    int slip_on, fluct_on;
    double eps[SPALL_HOUSING_MAX_ELEMENTS]; /* slip offsets of the current interval */
    double eps_tau; /* kinematic time at which eps was computed (NAN: none)  */
    double Q[SPALL_HOUSING_MAX_ELEMENTS];
    int nloaded;
    double y0[NSTATE]; /* static equilibrium: the initial state                */
    double bound[NSTATE];
    spall_output_info *out;
    size_t n_out;
} housing;

static const char *const state_names[NSTATE] = {"xs",  "ys",  "xp",  "yp",  "ur",
                                                "vxs", "vys", "vxp", "vyp", "vr"};
static const char *const state_units[NSTATE] = {"m",   "m",   "m",   "m",   "m",
                                                "m/s", "m/s", "m/s", "m/s", "m/s"};

void spall_housing_params_default(spall_housing_params *p)
{
    memset(p, 0, sizeof *p);
    p->z = 9;       /* seed 000's 6002 until a bearing is given */
    p->K = 7.055e9; /* N/m^1.5, seed 000 Table 1 */
    p->n = 1.5;
    p->clearance = 20e-6;     /* seed 000 Table 1 */
    p->ms = 0.6;              /* seed 000 Table 1, M */
    p->cb = 200.0;            /* seed 000 Table 1, C (here between shaft and housing) */
    p->mp = 0.41;             /* inferred: seed 003 f_el = 593.1 Hz at k_p = 15e6 N/m (docs) */
    p->kp_x = p->kp_y = 15e6; /* seed 003 (Niu et al. 2014) */
    p->zeta_p = 0.05;         /* chosen (placeholder 2-5 %, not Sawalhi & Randall's) */
    p->mr = 0.05;             /* chosen */
    p->f_res = 4624.0;        /* chosen: the dominant line of seed 003's measured spectrum */
    p->zeta_r = 0.05;         /* chosen (placeholder, not Sawalhi & Randall's) */
    p->fr = 6.0;
    p->slip_seed = 1;
    p->d = 4.7625e-3;
    p->r_inner = 9.369e-3;
    p->r_outer = 14.131e-3;
}

spall_status spall_housing_params_from_bearing(const spall_bearing *b, double omega_i,
                                               double omega_o, double K_override,
                                               spall_housing_params *p)
{
    spall_housing_params_default(p);
    spall_rotor2dof_params r;
    spall_status st = spall_rotor2dof_params_from_bearing(b, omega_i, omega_o, K_override, &r);
    if (st) return st;
    p->z = r.z;
    p->d = r.d;
    p->r_inner = r.r_inner;
    p->r_outer = r.r_outer;
    p->clearance = r.clearance;
    p->omega_i = r.omega_i;
    p->omega_o = r.omega_o;
    p->omega_c = r.omega_c;
    p->omega_b = r.omega_b;
    p->K = r.K;
    p->n = r.n;
    return SPALL_OK;
}

double spall_housing_tau(const spall_housing_params *p, double t)
{
    if (p->speed_amp == 0.0 || p->speed_freq <= 0.0) return t;
    double w = 2.0 * M_PI * p->speed_freq;
    return t + p->speed_amp / w * (1.0 - cos(w * t));
}

static double tau_of(const housing *m, double t)
{
    if (!m->fluct_on) return t;
    return t + m->p.speed_amp / m->wfl * (1.0 - cos(m->wfl * t));
}

/* d tau / dt and d^2 tau / dt^2 */
static void tau_rates(const housing *m, double t, double *r1, double *r2)
{
    if (!m->fluct_on) {
        *r1 = 1.0;
        *r2 = 0.0;
        return;
    }
    *r1 = 1.0 + m->p.speed_amp * sin(m->wfl * t);
    *r2 = m->p.speed_amp * m->wfl * cos(m->wfl * t);
}

/* t with tau(t) = tau_target, t > t_from: Newton's method kept inside the bracket
 * [t_from + dtau/(1+A), t_from + dtau/(1-A)] (tau' lies in [1-A, 1+A]). */
static double tau_inverse(const housing *m, double t_from, double tau_target)
{
    if (!m->fluct_on || !isfinite(tau_target)) return tau_target;
    double dtau = tau_target - tau_of(m, t_from), A = m->p.speed_amp;
    double lo = t_from + dtau / (1.0 + A), hi = t_from + dtau / (1.0 - A);
    double x = t_from + dtau;
    for (int it = 0; it < 100; it++) {
        double r1, r2;
        tau_rates(m, x, &r1, &r2);
        double f = tau_of(m, x) - tau_target;
        if (f > 0)
            hi = x;
        else
            lo = x;
        double xn = x - f / r1;
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        double dx = fabs(xn - x);
        x = xn;
        if (dx <= 2e-16 * fabs(x) || hi - lo <= 2e-16 * fabs(x)) break;
    }
    return x;
}

/* splitmix64 (Steele, Lea & Flood 2014): a counter-based generator, so each offset is a
 * pure function of (seed, element, passage). */
static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double spall_housing_slip_offset(const spall_housing_params *p, int j, long k)
{
    if (p->slip <= 0.0) return 0.0;
    uint64_t h = mix64((uint64_t)p->slip_seed);
    h = mix64(h ^ (uint64_t)(uint32_t)j);
    h = mix64(h ^ (uint64_t)k);
    double u = (double)(h >> 11) * (1.0 / 9007199254740992.0); /* [0, 1) */
    /* uniform on +-sqrt(3) sigma has standard deviation sigma = slip * 2 pi / Z */
    return (2.0 * u - 1.0) * sqrt(3.0) * p->slip * 2.0 * M_PI / p->z;
}

/* Nominal azimuth of element j in the space frame at kinematic time tau, relative to
 * the reset line; its floor over 2 pi is the passage number. */
static double reset_angle(const housing *m, int j, double tau)
{
    return m->p.phase0 + m->step * j + m->p.omega_c * tau - m->reset;
}

static void slip_offsets(housing *m, double tau)
{
    if (m->eps_tau == tau) return;
    for (int j = 0; j < m->p.z; j++) {
        long k = (long)floor(reset_angle(m, j, tau) / (2.0 * M_PI));
        m->eps[j] = spall_housing_slip_offset(&m->p, j, k);
    }
    m->eps_tau = tau;
}

/* Next kinematic time after tau at which an element crosses the reset line. */
static double next_reset(const housing *m, double tau)
{
    double w = m->p.omega_c, best = INFINITY;
    if (w == 0.0) return best;
    for (int j = 0; j < m->p.z; j++) {
        double gap = fmod(-reset_angle(m, j, tau) * (w > 0 ? 1.0 : -1.0), 2.0 * M_PI);
        if (gap < 0.0) gap += 2.0 * M_PI;
        if (gap <= 1e-12 * 2.0 * M_PI) gap += 2.0 * M_PI;
        double dt = gap / fabs(w);
        if (tau + dt > tau && tau + dt < best) best = tau + dt;
    }
    return best;
}

/* Right-hand side. Steps: kinematic time; decision time of the edge-free interval;
 * defect angles and slip offsets there; element loads (Hertz, clearance, drops); the
 * five equations of motion (housing.h). */
static int rhs(double t, const double *y, double *dy, void *ctx)
{
    housing *m = (housing *)ctx;
    const spall_housing_params *p = &m->p;
    const double tau = tau_of(m, t);
    const double rx = y[XS] - y[XP], ry = y[YS] - y[YP];
    double in1[SPALL_HOUSING_MAX_DEFECTS], pos1[SPALL_HOUSING_MAX_DEFECTS];
    const int has_def = p->n_defects > 0;
    if (has_def || m->slip_on) {
        double td = spall_dwin_decision_time(&m->dw, t);
        double taud = td == t ? tau : tau_of(m, td);
        if (has_def) spall_dwin_angles(&m->dw, tau, taud, in1, pos1);
        if (m->slip_on) slip_offsets(m, taud);
    }
    double phi1 = p->phase0 + p->omega_c * tau;
    double c = cos(phi1), s = sin(phi1);
    double qx = 0.0, qy = 0.0;
    int nl = 0;
    for (int j = 0; j < p->z; j++) {
        double eps = m->slip_on ? m->eps[j] : 0.0;
        double cj = c, sj = s;
        if (m->slip_on) {
            cj = cos(phi1 + m->step * j + eps);
            sj = sin(phi1 + m->step * j + eps);
        }
        double delta = rx * cj + ry * sj - p->clearance;
        if (has_def) delta -= spall_dwin_drop(&m->dw, j, in1, pos1, eps);
        double q = 0.0;
        if (delta > 0.0) {
            q = (p->n == 1.5) ? p->K * delta * sqrt(delta) : p->K * pow(delta, p->n);
            qx += q * cj;
            qy += q * sj;
            nl++;
        }
        m->Q[j] = q;
        double cn = c * m->cstep - s * m->sstep;
        s = s * m->cstep + c * m->sstep;
        c = cn;
    }
    m->nloaded = nl;
    /* bearing damping acts on the relative velocity */
    double fbx = qx + p->cb * (y[NDOF + XS] - y[NDOF + XP]);
    double fby = qy + p->cb * (y[NDOF + YS] - y[NDOF + YP]);
    double fsx = m->fs_x - fbx - p->ks_x * y[XS] - p->cs_x * y[NDOF + XS];
    double fsy = m->fs_y - fby - p->ks_y * y[YS] - p->cs_y * y[NDOF + YS];
    if (p->ecc != 0.0) {
        /* unbalance at shaft angle theta = w_i tau: m e (theta'^2 cos + theta'' sin, ...) */
        double r1, r2;
        tau_rates(m, t, &r1, &r2);
        double th = p->omega_i * tau, w1 = p->omega_i * r1, w2 = p->omega_i * r2;
        double ct = cos(th), st = sin(th), me = p->ms * p->ecc;
        fsx += me * (w1 * w1 * ct + w2 * st);
        fsy += me * (w1 * w1 * st - w2 * ct);
    }
    double up = m->ex * y[XP] + m->ey * y[YP], vp = m->ex * y[NDOF + XP] + m->ey * y[NDOF + YP];
    double fres = m->kr * (y[UR] - up) + m->cr * (y[NDOF + UR] - vp);
    double fpx = m->fp_x + fbx - p->kp_x * y[XP] - m->cp_x * y[NDOF + XP] + m->ex * fres;
    double fpy = m->fp_y + fby - p->kp_y * y[YP] - m->cp_y * y[NDOF + YP] + m->ey * fres;
    for (int i = 0; i < NDOF; i++)
        dy[i] = y[NDOF + i];
    dy[NDOF + XS] = fsx / p->ms;
    dy[NDOF + YS] = fsy / p->ms;
    dy[NDOF + XP] = fpx / p->mp;
    dy[NDOF + YP] = fpy / p->mp;
    dy[NDOF + UR] = (m->fr_g - fres) / p->mr;
    return 0;
}

/* First discontinuity after t: a defect-window edge or a slip reset, found in kinematic
 * time and mapped back to t. The slip offsets of the interval are taken at its start
 * side (they are constant until the next reset). */
static double next_disc(double t, void *ctx)
{
    housing *m = (housing *)ctx;
    double tau = tau_of(m, t), best = INFINITY;
    const double *eps = NULL;
    if (m->slip_on) {
        best = next_reset(m, tau);
        slip_offsets(m, isfinite(best) ? 0.5 * (tau + best) : tau);
        eps = m->eps;
    }
    if (m->p.n_defects) {
        double e = spall_dwin_next_edge(&m->dw, tau, eps);
        if (e < best) best = e;
    }
    double bt = tau_inverse(m, t, best);
    if (!(bt > t)) bt = nextafter(t, INFINITY);
    spall_dwin_set_interval(&m->dw, t, bt);
    return bt;
}

static void init_state(const spall_model *mm, double *y)
{
    const housing *m = (const housing *)mm->self;
    memcpy(y, m->y0, sizeof m->y0);
}

static int outputs(spall_model *mm, double t, const double *y, double *out)
{
    housing *m = (housing *)mm->self;
    double dy[NSTATE];
    int rc = rhs(t, y, dy, m);
    if (rc) return rc;
    for (int i = 0; i < NDOF; i++)
        out[O_XS + i] = y[i];
    out[O_AXS] = dy[NDOF + XS];
    out[O_AYS] = dy[NDOF + YS];
    out[O_AXP] = dy[NDOF + XP];
    out[O_AYP] = dy[NDOF + YP];
    out[O_AH] = m->ex * dy[NDOF + XP] + m->ey * dy[NDOF + YP];
    out[O_AS] = dy[NDOF + UR];
    /* total contact force of the bearing on the shaft (the housing gets the opposite) */
    double tau = tau_of(m, t), phi1 = m->p.phase0 + m->p.omega_c * tau, qx = 0, qy = 0;
    for (int j = 0; j < m->p.z; j++) {
        double a = phi1 + m->step * j + (m->slip_on ? m->eps[j] : 0.0);
        qx += m->Q[j] * cos(a);
        qy += m->Q[j] * sin(a);
    }
    out[O_FX] = qx;
    out[O_FY] = qy;
    out[O_NL] = (double)m->nloaded;
    double r1, r2;
    tau_rates(m, t, &r1, &r2);
    out[O_FSH] = m->p.omega_i * r1 / (2.0 * M_PI);
    /* the shaft angle omega_i tau(t), in revolutions, and a once-per-revolution tachometer:
     * 1 over the first quarter of each revolution (chosen duty), else 0 */
    double rev = m->p.omega_i * tau / (2.0 * M_PI);
    out[O_ANG] = rev;
    out[O_TACH] = rev - floor(rev) < SPALL_HOUSING_TACH_DUTY ? 1.0 : 0.0;
    if (m->p.element_forces)
        for (int j = 0; j < m->p.z; j++)
            out[O_N + j] = m->Q[j];
    return 0;
}

static void destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    housing *m = (housing *)mm->self;
    free(m->out);
    free(m);
    mm->self = NULL;
}

static spall_status validate(const spall_housing_params *p)
{
    spall_status st;
    if (p->z < 3 || p->z > SPALL_HOUSING_MAX_ELEMENTS)
        return SPALL_ERROR(SPALL_ERANGE, "housing: element count %d is outside [3, %d]", p->z,
                           SPALL_HOUSING_MAX_ELEMENTS);
    if ((st = spall_model_check_param("housing", "contact stiffness K (N/m^n)", p->K, 0.0, 1, 1e16))) return st;
    if ((st = spall_model_check_param("housing", "contact exponent n", p->n, 1.0, 0, 3.0))) return st;
    if ((st = spall_model_check_param("housing", "clearance u (m)", p->clearance, -1e-3, 0, 1e-2))) return st;
    if ((st = spall_model_check_param("housing", "shaft mass m_s (kg)", p->ms, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("housing", "bearing damping c_b (N s/m)", p->cb, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("housing", "shaft support stiffness k_s,x (N/m)", p->ks_x, 0.0, 0, 1e13))) return st;
    if ((st = spall_model_check_param("housing", "shaft support stiffness k_s,y (N/m)", p->ks_y, 0.0, 0, 1e13))) return st;
    if ((st = spall_model_check_param("housing", "shaft support damping c_s,x (N s/m)", p->cs_x, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("housing", "shaft support damping c_s,y (N s/m)", p->cs_y, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("housing", "pedestal mass m_p (kg)", p->mp, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("housing", "pedestal stiffness k_p,x (N/m)", p->kp_x, 0.0, 1, 1e13))) return st;
    if ((st = spall_model_check_param("housing", "pedestal stiffness k_p,y (N/m)", p->kp_y, 0.0, 1, 1e13))) return st;
    if ((st = spall_model_check_param("housing", "pedestal damping ratio", p->zeta_p, 0.0, 0, 10.0))) return st;
    if ((st = spall_model_check_param("housing", "resonator mass m_r (kg)", p->mr, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("housing", "resonator frequency (Hz)", p->f_res, 0.0, 1, 1e7))) return st;
    if ((st = spall_model_check_param("housing", "resonator damping ratio", p->zeta_r, 0.0, 0, 10.0))) return st;
    if ((st = spall_model_check_param("housing", "radial load F_r (N)", p->fr, -1e8, 0, 1e8))) return st;
    if ((st = spall_model_check_param("housing", "eccentricity e (m)", p->ecc, 0.0, 0, 1e-2))) return st;
    if ((st = spall_model_check_param("housing", "element diameter D (m)", p->d, 0.0, 1, 1.0))) return st;
    if ((st = spall_model_check_param("housing", "inner race radius (m)", p->r_inner, 0.0, 1, 10.0))) return st;
    if ((st = spall_model_check_param("housing", "outer race radius (m)", p->r_outer, p->r_inner, 1, 10.0))) return st;
    if ((st = spall_model_check_param("housing", "slip (fraction of the element spacing)", p->slip, 0.0, 0, 0.2)))
        return st;
    if ((st = spall_model_check_param("housing", "speed fluctuation amplitude", p->speed_amp, 0.0, 0, 0.5))) return st;
    if ((st = spall_model_check_param("housing", "speed fluctuation frequency (Hz)", p->speed_freq, 0.0, 0, 1e5)))
        return st;
    if (!isfinite(p->omega_i) || !isfinite(p->omega_o) || !isfinite(p->omega_c) ||
        !isfinite(p->phase0) || !isfinite(p->load_angle) || !isfinite(p->gravity))
        return SPALL_ERROR(SPALL_ERANGE, "housing: speeds, angles and gravity must be finite");
    if (p->n_defects > SPALL_HOUSING_MAX_DEFECTS)
        return SPALL_ERROR(SPALL_ERANGE, "housing: %zu defects, at most %d", p->n_defects,
                           SPALL_HOUSING_MAX_DEFECTS);
    return SPALL_OK;
}

/* Static equilibrium. Steps: (1) the bearing carries the shaft load F_s (minus what a
 * shaft support k_s takes: fixed-point iteration when k_s > 0); (2) the quasi-static
 * solver (quasistatic.h) gives the shaft's displacement in the housing for that load with
 * the model's own K, n, u and element positions at t = 0 (the bearing copied with
 * alpha = 0 and no preload, so that its contact law is the model's radial one,
 * delta_j = r . e_j - u); (3) the pedestal takes the bearing force plus the weights of
 * pedestal and resonator on k_p; (4) the resonator hangs m_r g / k_r off the pedestal. */
static spall_status static_state(const spall_housing_params *p, const spall_bearing *b, double *y,
                                 spall_quasistatic_result *qs_out)
{
    spall_bearing bb = *b;
    bb.alpha = bb.alpha_i = 0.0;
    bb.alpha_f = 0.0;
    bb.preload = 0.0;
    if (bb.kind == SPALL_BEARING_ANGULAR_CONTACT_BALL) bb.kind = SPALL_BEARING_DEEP_GROOVE_BALL;
    bb.rows = 1;
    bb.z = p->z;
    double ex = cos(p->load_angle), ey = sin(p->load_angle);
    double g = p->gravity, kr = p->mr * pow(2.0 * M_PI * p->f_res, 2.0);
    double fsx = (p->fr + p->ms * g) * ex, fsy = (p->fr + p->ms * g) * ey;
    double fpx = (p->mp + p->mr) * g * ex, fpy = (p->mp + p->mr) * g * ey;
    double fbx = fsx, fby = fsy, xs = 0, ys = 0, xp = 0, yp = 0;
    spall_quasistatic_result *qs = qs_out;
    for (int it = 0; it < 200; it++) {
        spall_quasistatic_input in;
        spall_quasistatic_init(&in, &bb);
        double fb = hypot(fbx, fby);
        in.fr = fb;
        in.fr_angle = fb > 0 ? atan2(fby, fbx) : 0.0;
        in.clearance = p->clearance;
        in.k = p->K;
        in.n = p->n;
        in.phi1 = p->phase0;
        spall_status st = SPALL_OK;
        if (fb > 0) {
            st = spall_quasistatic_solve(&bb, &in, qs);
            if (st) return st;
        } else {
            memset(qs, 0, sizeof *qs);
            qs->count = p->z;
            for (int j = 0; j < p->z; j++) {
                qs->el[j].phi = p->phase0 + 2.0 * M_PI * j / p->z;
                qs->el[j].delta = -p->clearance;
            }
        }
        xp = (fbx + fpx) / p->kp_x;
        yp = (fby + fpy) / p->kp_y;
        xs = xp + qs->x;
        ys = yp + qs->y;
        if (p->ks_x == 0.0 && p->ks_y == 0.0) break;
        double nbx = fsx - p->ks_x * xs, nby = fsy - p->ks_y * ys;
        double ch = hypot(nbx - fbx, nby - fby);
        fbx = nbx;
        fby = nby;
        if (ch <= 1e-12 * (hypot(fsx, fsy) + 1e-300)) break;
        if (it == 199)
            return SPALL_ERROR(SPALL_ENOCONV,
                               "housing: static equilibrium with shaft support k_s does not "
                               "converge (k_s too stiff against the bearing?)");
    }
    memset(y, 0, NSTATE * sizeof *y);
    y[XS] = xs;
    y[YS] = ys;
    y[XP] = xp;
    y[YP] = yp;
    y[UR] = ex * xp + ey * yp + p->mr * g / kr;
    return SPALL_OK;
}

spall_status spall_housing_modes_compute(const spall_housing_params *p, const spall_bearing *b,
                                         spall_housing_modes *o)
{
    if (!p || !b || !o) return SPALL_ERROR(SPALL_EINVAL, "housing modes: NULL argument");
    spall_status st = validate(p);
    if (st) return st;
    memset(o, 0, sizeof *o);
    spall_quasistatic_result *qs = malloc(sizeof *qs);
    if (!qs) return SPALL_ERROR(SPALL_ENOMEM, "housing modes: out of memory");
    st = static_state(p, b, o->y_static, qs);
    if (st) {
        free(qs);
        return st;
    }
    /* linearised contact: dQ_j/d delta = n K delta^(n-1) along e_j (loaded elements) */
    for (int j = 0; j < qs->count; j++) {
        double dl = qs->el[j].delta;
        if (dl <= 0.0) continue;
        double kj = p->n * p->K * pow(dl, p->n - 1.0), c = cos(qs->el[j].phi),
               s = sin(qs->el[j].phi);
        o->kc[0][0] += kj * c * c;
        o->kc[0][1] += kj * c * s;
        o->kc[1][1] += kj * s * s;
        o->n_loaded++;
    }
    o->kc[1][0] = o->kc[0][1];
    free(qs);
    double e[2] = {cos(p->load_angle), sin(p->load_angle)};
    double kr = p->mr * pow(2.0 * M_PI * p->f_res, 2.0), cr = 2.0 * p->zeta_r * sqrt(kr * p->mr);
    double kp[2] = {p->kp_x, p->kp_y}, ks[2] = {p->ks_x, p->ks_y}, cs[2] = {p->cs_x, p->cs_y};
    double cp[2] = {2.0 * p->zeta_p * sqrt(p->kp_x * p->mp),
                    2.0 * p->zeta_p * sqrt(p->kp_y * p->mp)};
    for (int a = 0; a < 2; a++) {
        o->M[a][a] = p->ms;
        o->M[2 + a][2 + a] = p->mp;
        for (int bi = 0; bi < 2; bi++) {
            double kc = o->kc[a][bi], cb = a == bi ? p->cb : 0.0;
            o->Kmat[a][bi] = kc + (a == bi ? ks[a] : 0.0);
            o->Kmat[a][2 + bi] = o->Kmat[2 + bi][a] = -kc;
            o->Kmat[2 + a][2 + bi] = kc + (a == bi ? kp[a] : 0.0) + kr * e[a] * e[bi];
            o->C[a][bi] = cb + (a == bi ? cs[a] : 0.0);
            o->C[a][2 + bi] = o->C[2 + bi][a] = -cb;
            o->C[2 + a][2 + bi] = cb + (a == bi ? cp[a] : 0.0) + cr * e[a] * e[bi];
        }
        o->Kmat[2 + a][UR] = o->Kmat[UR][2 + a] = -kr * e[a];
        o->C[2 + a][UR] = o->C[UR][2 + a] = -cr * e[a];
    }
    o->M[UR][UR] = p->mr;
    o->Kmat[UR][UR] = kr;
    o->C[UR][UR] = cr;
    /* K v = lambda M v (symmetric-definite): GSL gensymmv */
    gsl_matrix *A = gsl_matrix_alloc(NDOF, NDOF), *B = gsl_matrix_alloc(NDOF, NDOF);
    gsl_matrix *V = gsl_matrix_alloc(NDOF, NDOF);
    gsl_vector *ev = gsl_vector_alloc(NDOF);
    gsl_eigen_gensymmv_workspace *ws = gsl_eigen_gensymmv_alloc(NDOF);
    if (!A || !B || !V || !ev || !ws) {
        st = SPALL_ERROR(SPALL_ENOMEM, "housing modes: out of memory");
    } else {
        for (int i = 0; i < NDOF; i++)
            for (int k = 0; k < NDOF; k++) {
                gsl_matrix_set(A, i, k, o->Kmat[i][k]);
                gsl_matrix_set(B, i, k, o->M[i][k]);
            }
        if (gsl_eigen_gensymmv(A, B, ev, V, ws)) {
            st = SPALL_ERROR(SPALL_ENOCONV, "housing modes: eigensolver failed");
        } else {
            gsl_eigen_gensymmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
            for (int k = 0; k < NDOF; k++) {
                double lam = gsl_vector_get(ev, k);
                o->freq[k] = lam > 0 ? sqrt(lam) / (2.0 * M_PI) : 0.0;
                double big = 0, ebig = -1;
                for (int i = 0; i < NDOF; i++) {
                    double v = gsl_matrix_get(V, i, k);
                    if (fabs(v) > fabs(big)) big = v;
                    double en = o->M[i][i] * v * v;
                    if (en > ebig) {
                        ebig = en;
                        o->dominant[k] = i;
                    }
                }
                for (int i = 0; i < NDOF; i++)
                    o->shape[k][i] = big != 0 ? gsl_matrix_get(V, i, k) / big : 0.0;
            }
        }
    }
    gsl_eigen_gensymmv_free(ws);
    gsl_vector_free(ev);
    gsl_matrix_free(V);
    gsl_matrix_free(B);
    gsl_matrix_free(A);
    return st;
}

spall_status spall_housing_create(const spall_housing_params *p, const spall_bearing *b,
                                  spall_model *mm)
{
    if (!p || !b || !mm) return SPALL_ERROR(SPALL_EINVAL, "housing: NULL argument");
    memset(mm, 0, sizeof *mm);
    spall_status st = validate(p);
    if (st) return st;
    housing *m = calloc(1, sizeof *m);
    spall_quasistatic_result *qs = malloc(sizeof *qs);
    if (!m || !qs) {
        free(m);
        free(qs);
        return SPALL_ERROR(SPALL_ENOMEM, "housing: out of memory");
    }
    m->p = *p;
    st = spall_dwin_init(&m->dw, "housing", p->z, m->p.defects, p->n_defects, p->d, p->r_inner,
                         p->r_outer, p->omega_i, p->omega_o, p->omega_c, p->omega_b, p->phase0);
    if (!st) st = static_state(p, b, m->y0, qs);
    free(qs);
    if (st) {
        free(m);
        return st;
    }
    m->step = 2.0 * M_PI / p->z;
    m->cstep = cos(m->step);
    m->sstep = sin(m->step);
    m->ex = cos(p->load_angle);
    m->ey = sin(p->load_angle);
    m->cp_x = 2.0 * p->zeta_p * sqrt(p->kp_x * p->mp);
    m->cp_y = 2.0 * p->zeta_p * sqrt(p->kp_y * p->mp);
    m->kr = p->mr * pow(2.0 * M_PI * p->f_res, 2.0);
    m->cr = 2.0 * p->zeta_r * sqrt(m->kr * p->mr);
    m->fs_x = (p->fr + p->ms * p->gravity) * m->ex;
    m->fs_y = (p->fr + p->ms * p->gravity) * m->ey;
    m->fp_x = p->mp * p->gravity * m->ex;
    m->fp_y = p->mp * p->gravity * m->ey;
    m->fr_g = p->mr * p->gravity;
    m->fluct_on = p->speed_amp != 0.0 && p->speed_freq > 0.0;
    m->wfl = 2.0 * M_PI * p->speed_freq;
    m->slip_on = p->slip > 0.0;
    m->reset = p->load_angle + M_PI; /* the middle of the unloaded zone */
    m->eps_tau = NAN;
    /* Physical bound (chosen): no displacement beyond one element diameter. */
    for (int i = 0; i < NDOF; i++) {
        m->bound[i] = p->d;
        m->bound[NDOF + i] = INFINITY;
    }
    m->n_out = O_N + (p->element_forces ? (size_t)p->z : 0);
    m->out = calloc(m->n_out, sizeof *m->out);
    if (!m->out) {
        free(m);
        return SPALL_ERROR(SPALL_ENOMEM, "housing: out of memory");
    }
    spall_model_set_output(&m->out[O_XS], "xs", "m", "shaft centre displacement along x");
    spall_model_set_output(&m->out[O_YS], "ys", "m", "shaft centre displacement along y");
    spall_model_set_output(&m->out[O_XP], "xp", "m", "housing (pedestal) displacement along x");
    spall_model_set_output(&m->out[O_YP], "yp", "m", "housing (pedestal) displacement along y");
    spall_model_set_output(&m->out[O_UR], "ur", "m", "resonator displacement along the load direction");
    spall_model_set_output(&m->out[O_AXS], "axs", "m/s^2", "shaft acceleration along x");
    spall_model_set_output(&m->out[O_AYS], "ays", "m/s^2", "shaft acceleration along y");
    spall_model_set_output(&m->out[O_AXP], "axp", "m/s^2", "housing acceleration along x");
    spall_model_set_output(&m->out[O_AYP], "ayp", "m/s^2", "housing acceleration along y");
    spall_model_set_output(&m->out[O_AH], "a_housing", "m/s^2", "housing acceleration along the load direction");
    spall_model_set_output(&m->out[O_AS], "a_sensor", "m/s^2", "resonator (sensor) acceleration");
    spall_model_set_output(&m->out[O_FX], "Fx", "N", "total bearing contact force on the shaft, x");
    spall_model_set_output(&m->out[O_FY], "Fy", "N", "total bearing contact force on the shaft, y");
    spall_model_set_output(&m->out[O_NL], "n_loaded", "1", "number of loaded elements");
    spall_model_set_output(&m->out[O_FSH], "f_shaft", "Hz", "instantaneous shaft speed");
    spall_model_set_output(&m->out[O_ANG], "shaft_angle", "rev", "shaft angle omega_i tau(t) / (2 pi)");
    spall_model_set_output(&m->out[O_TACH], "tach", "1",
                           "once-per-revolution tachometer: 1 over the first quarter of each revolution");
    for (int j = 0; p->element_forces && j < p->z; j++) {
        char nm[16];
        snprintf(nm, sizeof nm, "Q%d", j + 1);
        spall_model_set_output(&m->out[O_N + j], nm, "N", "contact force of element");
    }
    mm->type = spall_housing_type();
    mm->self = m;
    mm->n_state = NSTATE;
    mm->state_names = state_names;
    mm->state_units = state_units;
    mm->ode.n = NSTATE;
    mm->ode.rhs = rhs;
    mm->ode.next_discontinuity = (p->n_defects || m->slip_on) ? next_disc : NULL;
    mm->ode.bound = m->bound;
    mm->ode.names = state_names;
    mm->ode.ctx = m;
    mm->n_outputs = m->n_out;
    mm->outputs = m->out;
    mm->analysis_output = O_AS; /* the sensor acceleration: what an accelerometer records */
    double fi = p->omega_i / (2 * M_PI), fo = p->omega_o / (2 * M_PI), fc = p->omega_c / (2 * M_PI);
    mm->freqs.shaft = fi;
    mm->freqs.outer = fo;
    mm->freqs.ftf = fc;
    mm->freqs.bpfo = p->z * fabs(fc - fo);
    mm->freqs.bpfi = p->z * fabs(fi - fc);
    mm->freqs.bsf = fabs(p->omega_b) / (2 * M_PI);
    mm->freqs.bsf2 = 2 * mm->freqs.bsf;
    mm->period_shaft = fi != 0 ? 1.0 / fabs(fi) : INFINITY;
    mm->period_ballpass = mm->freqs.bpfo > 0 ? 1.0 / mm->freqs.bpfo : INFINITY;
    mm->period_cage = fc != 0 ? 1.0 / fabs(fc) : INFINITY;
    mm->random_forcing = m->slip_on;
    mm->n_forcings = 0;
    if (isfinite(mm->period_ballpass)) mm->forcing_periods[mm->n_forcings++] = mm->period_ballpass;
    int shaft_forced = p->ecc != 0.0, cage_forced = 0;
    for (size_t k = 0; k < p->n_defects; k++) {
        if (p->defects[k].race == SPALL_SIDE_INNER) shaft_forced = 1;
        if (p->defects[k].race == SPALL_SIDE_ELEMENT) cage_forced = 1;
    }
    if (shaft_forced && isfinite(mm->period_shaft))
        mm->forcing_periods[mm->n_forcings++] = mm->period_shaft;
    if (cage_forced && isfinite(mm->period_cage))
        mm->forcing_periods[mm->n_forcings++] = mm->period_cage;
    if (m->fluct_on) mm->forcing_periods[mm->n_forcings++] = 1.0 / p->speed_freq;
    return SPALL_OK;
}

static const spall_model_type housing_type = {
    "housing",
    "shaft, bearing, pedestal and a kHz resonator; housing/sensor acceleration (Sawalhi & Randall "
    "2008, seed 003)",
    spall_housing_create_from_case,
    destroy,
    init_state,
    outputs};

const spall_model_type *spall_housing_type(void)
{
    return &housing_type;
}
