/* spall: the 2-DOF ball-bearing rotor (seed 000 eqs. 1-15; seed 004 with support
 * stiffness and damping; Zhao et al. 2019; Rafsanjani et al. 2009; Nan et al. 2016).
 *
 * Hot-loop design: one cos/sin pair per distinct evaluation time (element 1's azimuth;
 * RK stages that share a time share it); the other elements follow from tabulated cos/sin
 * of 2 pi j / Z by the angle-addition formula, in the vectorised element kernel of
 * src/models/ring_kernel.c (SSE2/AVX with a portable fallback, same bits). Contact force
 * K d^1.5 is computed as K d sqrt(d). Defect windows are tested on a wrapped angle
 * computed once per defect; windows of constant drop by a vectorised test; the drops are
 * reused by stages at the same time. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "integrators/controller_impl.h"
#include "models/defect_windows_impl.h"
#include "models/ring_kernel_impl.h"
#include "models/ring_kernel_avx_impl.h"
#include "models/model_util_impl.h"
#include "models/phasor_impl.h"
#include "spall/rotor2dof.h"

enum { IX = 0, IY = 1, IVX = 2, IVY = 3, NSTATE = 4 };

/* Everything an evaluation needs that depends on the time only (not on the state): the
 * azimuth of element 1, the unbalance direction and the defect drops. RK stages that
 * share a time (rk4: t + h/2 twice, t + h twice) share it. */
typedef struct tslot {
    double t, td;                  /* time, and the defect decision time, s           */
    double c, s;                   /* cos, sin of element 1's azimuth                 */
    double cu, su;                 /* cos, sin of the unbalance direction w_i t       */
    double drop[SPALL_RING_MAX];   /* per-element defect drop, m (zeros: no defect)   */
} tslot;

typedef struct rotor2dof {
    spall_rotor2dof_params p;
    double cstep, sstep;           /* cos, sin of 2 pi / Z                           */
    spall_dwin dw;                 /* defect windows (defect_windows_impl.h)         */
    double fx0, fy0;               /* constant forces (load + gravity), N             */
    double bound[NSTATE];
    double Q[SPALL_ROTOR2DOF_MAX_ELEMENTS]; /* element loads of the last evaluation   */
    int nloaded;
    spall_ring ring;               /* tabulated element angles for the kernel         */
    spall_ring_kernel_fn kernel;   /* element loop (src/models/ring_kernel.c)         */
    int const_windows;             /* 1: every defect is a race window of constant drop */
    double cdrop[SPALL_ROTOR2DOF_MAX_DEFECTS]; /* that drop, m                           */
    spall_phasor az;               /* element 1's azimuth phase0 + w_c t               */
    spall_phasor unb;              /* the unbalance direction w_i t                    */
    double inv_mass;               /* 1 / M, 1/kg                                     */
    int plain;                     /* no friction, unbalance nor support: finish() drops
                                      those terms (both paths alike, so the same bits)   */
    double bfin[NSTATE];           /* bound, at most DBL_MAX: |y| <= bfin is finite and
                                      within the bound in one compare                     */
    tslot slot;                    /* the time-dependent data of the last evaluation  */
    int wref_valid;                /* the last full window test (window_ref)          */
    int wref_off;                  /* params.full_window_test: always the full test   */
    double wref_a1[SPALL_ROTOR2DOF_MAX_DEFECTS], wref_margin[SPALL_ROTOR2DOF_MAX_DEFECTS];
    double wref_drop[SPALL_RING_MAX];
    tslot fslot[2];                /* the fused kernel's: half step, step end         */
    int fs_half;                   /* index of the half-step slot in fslot            */
    const tslot *cur;              /* the slot of the last rhs() evaluation           */
    spall_output_info *out;
    size_t n_out;
} rotor2dof;

static const char *const state_names[NSTATE] = {"x", "y", "vx", "vy"};
static const char *const state_units[NSTATE] = {"m", "m", "m/s", "m/s"};

void spall_rotor2dof_params_seed000(spall_rotor2dof_params *p)
{
    memset(p, 0, sizeof *p);
    p->z = 9;            /* seed 000 Table 1 */
    p->K = 7.055e9;      /* N/m^1.5, seed 000 Table 1 */
    p->n = 1.5;
    p->clearance = 20e-6;
    p->mass = 0.6;
    p->damping = 200.0;
    p->fr = 6.0;
    p->d = 4.7625e-3;    /* Zhao et al. 2019 Table 1, derived here: 3/16 in ball */
    p->r_inner = 9.369e-3;
    p->r_outer = 14.131e-3;
}

/* Remember a full window test (decision angles a1 of element 1, and the drops) and, per
 * defect, the distance of the nearest element to an edge of its window, less a margin
 * that covers the rounding of the test (a few ulps of 2 pi; 1e-12 rad, chosen): while
 * element 1 has moved less than that since, no decision can have changed. */
static void window_ref(rotor2dof *m, const double *a1, const double *drop)
{
    for (size_t k = 0; k < m->p.n_defects; k++) {
        double dmin = INFINITY;
        for (int j = 0; j < m->p.z; j++)
            dmin = fmin(dmin, fabs(fabs(spall_ring_element_angle(&m->ring, a1[k], j)) - m->dw.half[k]));
        m->wref_a1[k] = a1[k];
        m->wref_margin[k] = dmin - 1e-12;
    }
    memcpy(m->wref_drop, drop, (size_t)m->ring.zpad * sizeof *drop);
    m->wref_valid = 1;
}

/* Fill a time slot for time t with decision time td: one phasor evaluation each for the
 * azimuth and the unbalance (src/models/phasor_impl.h: no libm call), and the drops of
 * the defect windows (constant-drop windows by the vectorised test of ring_kernel.c). */
static void slot_fill(rotor2dof *m, tslot *sl, double t, double td)
{
    const spall_rotor2dof_params *p = &m->p;
    spall_phasor_eval(&m->az, t, &sl->c, &sl->s);
    if (p->ecc != 0.0) spall_phasor_eval(&m->unb, t, &sl->cu, &sl->su);
    if (p->n_defects) {
        double pos1[SPALL_ROTOR2DOF_MAX_DEFECTS], in1[SPALL_ROTOR2DOF_MAX_DEFECTS];
        if (m->const_windows) {
            /* only the decision angles matter (in1 of spall_dwin_angles, same bits) */
            int reuse = m->wref_valid && !m->wref_off;
            for (size_t k = 0; k < p->n_defects; k++) {
                in1[k] = spall_wrap_pi(spall_dwin_rel_angle0(&m->dw, k, td));
                reuse &= fabs(in1[k] - m->wref_a1[k]) < m->wref_margin[k];
            }
            if (reuse) {
                /* no element is nearer an edge than the angle has moved since the last
                 * full test: every decision, so every drop, is the same */
                memcpy(sl->drop, m->wref_drop, (size_t)m->ring.zpad * sizeof *sl->drop);
            } else {
                spall_ring_window_fill(&m->ring, p->n_defects, in1, m->dw.half, m->cdrop, sl->drop);
                window_ref(m, in1, sl->drop);
            }
        } else {
            spall_dwin_angles(&m->dw, t, td, in1, pos1);
            for (int j = 0; j < p->z; j++) sl->drop[j] = spall_dwin_drop(&m->dw, j, in1, pos1, 0.0);
        }
    }
    sl->t = t;
    sl->td = td;
}

/* The end state of a classic RK4 step, one component, in the stepper's order:
 * Y + ((((h b0) k0 + (h b1) k1) + (h b2) k2) + (h b3) k3), b = (1/6, 1/3, 1/3, 1/6). */
static inline __attribute__((always_inline)) double r2_rk4_end(double Y, double k0, double k1,
                                                                double k2, double k3, double h)
{
    double acc = (h * (1.0 / 6.0)) * k0;
    acc = acc + (h * (1.0 / 3.0)) * k1;
    acc = acc + (h * (1.0 / 3.0)) * k2;
    acc = acc + (h * (1.0 / 6.0)) * k3;
    return Y + acc;
}

/* The constants of the force balance, copied into locals of the kernels. */
typedef struct r2_consts {
    double fx0, fy0, damping, inv_mass;
} r2_consts;

static inline r2_consts r2_consts_of(const rotor2dof *m)
{
    r2_consts c = {m->fx0, m->fy0, m->p.damping, m->inv_mass};
    return c;
}

/* slot_fill() for the fused kernels: without defects a slot is two phasor evaluations,
 * inlined (no call per stage time); with defects the window logic of slot_fill(). The
 * same operations, so the same bits. */
static inline __attribute__((always_inline)) void slot_fill_inl(rotor2dof *m, tslot *sl, double t,
                                                                double td, const int plain)
{
    if (m->p.n_defects) {
        slot_fill(m, sl, t, td);
        return;
    }
    spall_phasor_eval(&m->az, t, &sl->c, &sl->s);
    if (!plain && m->p.ecc != 0.0) spall_phasor_eval(&m->unb, t, &sl->cu, &sl->su);
    sl->t = t;
    sl->td = td;
}

/* Both slots of a fused step (t + h/2 and t + h) at once: without defects, the two
 * phasor evaluations in two lanes (spall_phasor_eval2, the same bits). */
static inline __attribute__((always_inline)) void slot_fill_pair(rotor2dof *m, tslot *sh, double th,
                                                                 double tdh, tslot *se, double tn,
                                                                 double tdn, const int plain)
{
    const int new_h = th != sh->t || tdh != sh->td, new_n = tn != se->t || tdn != se->td;
    if (m->p.n_defects || !new_h || !new_n) {
        if (new_h) slot_fill_inl(m, sh, th, tdh, plain);
        if (new_n) slot_fill_inl(m, se, tn, tdn, plain);
        return;
    }
    spall_phasor_eval2(&m->az, th, tn, &sh->c, &sh->s, &se->c, &se->s);
    if (!plain && m->p.ecc != 0.0) spall_phasor_eval2(&m->unb, th, tn, &sh->cu, &sh->su, &se->cu, &se->su);
    sh->t = th;
    sh->td = tdh;
    se->t = tn;
    se->td = tdn;
}

/* The batch of k rotor2dof models in one scaled time tau (spall_rotor2dof_batch_create):
 * trajectory i lives in t_i = s_i tau. */
typedef struct r2batch {
    size_t k;
    spall_model sub[SPALL_ROTOR2DOF_BATCH_MAX]; /* owned                                  */
    rotor2dof *r[SPALL_ROTOR2DOF_BATCH_MAX];    /* their selves                            */
    double s[SPALL_ROTOR2DOF_BATCH_MAX];        /* time scales, s                          */
    double bound[NSTATE * SPALL_ROTOR2DOF_BATCH_MAX];
    char names[NSTATE * SPALL_ROTOR2DOF_BATCH_MAX][8];
    const char *name_ptr[NSTATE * SPALL_ROTOR2DOF_BATCH_MAX];
    const char *unit_ptr[NSTATE * SPALL_ROTOR2DOF_BATCH_MAX];
    spall_output_info out[NSTATE * SPALL_ROTOR2DOF_BATCH_MAX];
} r2batch;

/* ode.next_kink: the first time in (t + 0.01 horizon, t + horizon] at which an
 * element's deflection delta_j crosses zero (a contact starts or ends), predicted from
 * the state and its derivative at t by the second-order Taylor polynomial of
 * delta_j(t) = x cos phi_j + y sin phi_j - u - drop_j with phi_j' = w_c:
 *   delta'  = vx c + vy s + w_c (-x s + y c),
 *   delta'' = ax c + ay s + 2 w_c (-vx s + vy c) - w_c^2 (x c + y s).
 * Its error, O(tau^3), leaves the onset a few parts in 10^4 of a step from the step's
 * end. The drops of the last evaluated slot are used when it is at t (defect edges are
 * discontinuities of their own, landed on by next_discontinuity). Roots nearer than 1 %
 * of the horizon are skipped: such an onset straddles the next step by that little. */
static inline __attribute__((always_inline)) double
next_kink_cs(rotor2dof *m, double t, double c1, double s1, const double *y, const double *f,
             double horizon, int *kind)
{
    const double w = m->p.omega_c, x = y[IX], yy = y[IY], vx = y[IVX], vy = y[IVY];
    const double ax = f[IVX], ay = f[IVY];
    const double *drop = (m->cur && m->cur->t == t) ? m->cur->drop : NULL;
    const double tmin = 0.01 * horizon;
    /* bounds on |d1| and |d2| for every element (|c x + s y| <= |x| + |y|): elements
     * whose deflection cannot reach zero within the horizon are skipped after d0 alone */
    const double aw = fabs(w), r1 = fabs(x) + fabs(yy), v1 = fabs(vx) + fabs(vy);
    const double D1 = v1 + aw * r1, D2 = fabs(ax) + fabs(ay) + 2.0 * aw * v1 + aw * aw * r1;
    const double reach = 1.001 * horizon * (D1 + 0.5 * horizon * D2);
    /* every element's d0, two at a time (GCC vector extension: SSE2 on x86-64, the same
     * IEEE operations in any width), and whether it is within reach; padding elements
     * have off = +inf */
    typedef double v2d __attribute__((vector_size(16)));
    typedef long long v2l __attribute__((vector_size(16)));
    const double *cjv = m->ring.cj, *sjv = m->ring.sj, *offv = m->ring.off;
    const int zp = m->ring.zpad;
    const v2d vc = {c1, c1}, vs = {s1, s1}, vx2 = {x, x}, vy2 = {yy, yy}, vr = {reach, reach};
    const v2l sgn = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
    double d0v[SPALL_RING_MAX];
    long long near[SPALL_RING_MAX];
    for (int j = 0; j < zp; j += 2) {
        v2d cj, sj, off;
        memcpy(&cj, cjv + j, sizeof cj);
        memcpy(&sj, sjv + j, sizeof sj);
        memcpy(&off, offv + j, sizeof off);
        v2d d0 = vx2 * (vc * cj - vs * sj) + vy2 * (vs * cj + vc * sj) - off;
        if (drop) {
            v2d dr;
            memcpy(&dr, drop + j, sizeof dr);
            d0 = d0 - dr;
        }
        const v2d ad = (v2d)((v2l)d0 & sgn); /* fabs, lane by lane */
        const v2l nr = ~(ad > vr);           /* NaN counts as near, as before */
        memcpy(d0v + j, &d0, sizeof d0);
        memcpy(near + j, &nr, sizeof nr);
    }
    double best = INFINITY;
    for (int j = 0; j < m->p.z; j++) {
        if (!near[j]) continue;
        const double d0 = d0v[j];
        const double cj = c1 * cjv[j] - s1 * sjv[j];
        const double sj = s1 * cjv[j] + c1 * sjv[j];
        const double p = x * cj + yy * sj;
        const double q = -x * sj + yy * cj;
        const double d1 = vx * cj + vy * sj + w * q;
        const double d2 = ax * cj + ay * sj + 2.0 * w * (-vx * sj + vy * cj) - w * w * p;
        /* out of reach within the horizon: skip the root */
        if (fabs(d0) > horizon * (fabs(d1) + 0.5 * horizon * fabs(d2))) continue;
        /* d0 + d1 tau + d2 tau^2 / 2 = 0: the smallest root in (tmin, horizon] */
        double r[2];
        int nr = 0;
        if (fabs(d2) * horizon < 1e-12 * fabs(d1)) {
            if (d1 != 0.0) r[nr++] = -d0 / d1;
        } else {
            const double disc = d1 * d1 - 2.0 * d2 * d0;
            if (disc < 0.0) continue;
            const double sq = sqrt(disc);
            /* the cancellation-free pair: q = -(d1 + sign(d1) sq), roots q/d2 and 2 d0/q */
            const double qq = -(d1 + (d1 >= 0.0 ? sq : -sq));
            r[nr++] = qq / d2;
            if (qq != 0.0) r[nr++] = 2.0 * d0 / qq;
        }
        for (int k = 0; k < nr; k++)
            if (r[k] > tmin && r[k] <= horizon && r[k] < best) {
                best = r[k];
                /* the deflection grows through zero there: a contact starts (kind 0) */
                *kind = d1 + d2 * r[k] > 0.0 ? 0 : 1;
            }
    }
    return isfinite(best) ? t + best : INFINITY;
}

/* The hook: element 1's azimuth at t from the phasor, then next_kink_cs (the fused
 * DOPRI5 kernel passes the cos/sin it already has for t: the same values). */
static double next_kink(double t, const double *y, const double *f, double horizon, int *kind,
                        void *ctx)
{
    rotor2dof *m = (rotor2dof *)ctx;
    if (!(horizon > 0.0)) return INFINITY;
    double c1, s1;
    spall_phasor_eval(&m->az, t, &c1, &s1);
    return next_kink_cs(m, t, c1, s1, y, f, horizon, kind);
}


/* rhs() and rk4_fused(): src/models/rotor2dof_fused_impl.h, once with the kernel
 * through its pointer (every CPU), once compiled for AVX with the AVX kernel inlined */
#define R2_NAME(x) x##_generic
#define R2_ATTR
#define R2_KERNEL2(r, zpad, xa, ya, xb, yb, c, s, drop, Qa, Qb, ra, rb)                            \
    do {                                                                                           \
        (void)(zpad);                                                                              \
        m->kernel(r, xa, ya, c, s, drop, Qa, ra);                                                  \
        m->kernel(r, xb, yb, c, s, drop, Qb, rb);                                                  \
    } while (0)
#define R2_KERNEL1(r, x, y, c, s, drop, Q, rs) m->kernel(r, x, y, c, s, drop, Q, rs)
#define R2_KERNEL2T(r, zpad, xa, ya, ca, sa, xb, yb, cb, sb, drop, ra, rb)                        \
    do {                                                                                           \
        double Qt_[SPALL_RING_MAX];                                                                \
        (void)(zpad);                                                                              \
        m->kernel(r, xa, ya, ca, sa, drop, Qt_, ra);                                               \
        m->kernel(r, xb, yb, cb, sb, drop, Qt_, rb);                                               \
    } while (0)
#include "models/rotor2dof_fused_impl.h"
#include "models/rotor2dof_batch_impl.h"
#include "models/rotor2dof_dopri5_impl.h"
#undef R2_NAME
#undef R2_ATTR
#undef R2_KERNEL2
#undef R2_KERNEL1
#undef R2_KERNEL2T
#ifdef SPALL_RING_AVX
#define R2_NAME(x) x##_avx
#define R2_ATTR __attribute__((target("avx,popcnt")))
/* the fused kernel does not keep the element loads: no Q stores */
#define R2_KERNEL2(r, zpad, xa, ya, xb, yb, c, s, drop, Qa, Qb, ra, rb)                            \
    do {                                                                                           \
        (void)(Qa);                                                                                \
        (void)(Qb);                                                                                \
        spall_ring_avx_body2t(r, zpad, xa, ya, c, s, drop, xb, yb, c, s, drop, ra, rb);            \
    } while (0)
#define R2_KERNEL1 spall_ring_avx_body
#define R2_KERNEL2T(r, zpad, xa, ya, ca, sa, xb, yb, cb, sb, drop, ra, rb)                        \
    spall_ring_avx_body2t(r, zpad, xa, ya, ca, sa, drop, xb, yb, cb, sb, drop, ra, rb)
#include "models/rotor2dof_fused_impl.h"
#include "models/rotor2dof_batch_impl.h"
#include "models/rotor2dof_dopri5_impl.h"
#undef R2_NAME
#undef R2_ATTR
#undef R2_KERNEL2
#undef R2_KERNEL1
#undef R2_KERNEL2T
#endif

/* First defect-window edge strictly after t, over all elements and defects; the interval
 * up to it is edge-free, and the in/out decisions of its stages are taken at its middle. */
static double next_edge(double t, void *ctx)
{
    rotor2dof *m = (rotor2dof *)ctx;
    double best = spall_dwin_next_edge(&m->dw, t, NULL);
    spall_dwin_set_interval(&m->dw, t, best);
    return best;
}

static void init_state(const spall_model *mm, double *y)
{
    (void)mm;
    for (int i = 0; i < NSTATE; i++) y[i] = 0.0; /* seed 000: z1 = z2 = z3 = z4 = 0 */
}

static int outputs(spall_model *mm, double t, const double *y, double *out)
{
    rotor2dof *m = (rotor2dof *)mm->self;
    double dy[NSTATE];
    int rc = mm->ode.rhs(t, y, dy, m);
    if (rc) return rc;
    out[0] = y[IX];
    out[1] = y[IY];
    out[2] = y[IVX];
    out[3] = y[IVY];
    out[4] = dy[IVX];
    out[5] = dy[IVY];
    /* total bearing force on the shaft, from the element loads */
    /* element 1's azimuth from the slot that rhs() just filled for t (no libm call) */
    double c = m->cur->c, s = m->cur->s, qx = 0, qy = 0;
    for (int j = 0; j < m->p.z; j++) {
        qx += m->Q[j] * c;
        qy += m->Q[j] * s;
        double cn = c * m->cstep - s * m->sstep;
        s = s * m->cstep + c * m->sstep;
        c = cn;
    }
    out[6] = qx;
    out[7] = qy;
    out[8] = (double)m->nloaded;
    if (m->p.element_forces)
        for (int j = 0; j < m->p.z; j++) out[9 + j] = m->Q[j];
    return 0;
}

static void destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    rotor2dof *m = (rotor2dof *)mm->self;
    free(m->out);
    free(m);
    mm->self = NULL;
}

spall_status spall_rotor2dof_create(const spall_rotor2dof_params *p, spall_model *mm)
{
    spall_status st;
    if (!p || !mm) return SPALL_ERROR(SPALL_EINVAL, "rotor2dof: NULL argument");
    memset(mm, 0, sizeof *mm);
    if (p->z < 3 || p->z > SPALL_ROTOR2DOF_MAX_ELEMENTS)
        return SPALL_ERROR(SPALL_ERANGE, "rotor2dof: element count %d is outside [3, %d]", p->z,
                           SPALL_ROTOR2DOF_MAX_ELEMENTS);
    if ((st = spall_model_check_param("rotor2dof", "contact stiffness K (N/m^n)", p->K, 0.0, 1, 1e16))) return st;
    if ((st = spall_model_check_param("rotor2dof", "contact exponent n", p->n, 1.0, 0, 3.0))) return st;
    if ((st = spall_model_check_param("rotor2dof", "clearance u (m)", p->clearance, -1e-3, 0, 1e-2))) return st;
    if ((st = spall_model_check_param("rotor2dof", "mass M (kg)", p->mass, 0.0, 1, 1e6))) return st;
    if ((st = spall_model_check_param("rotor2dof", "damping C (N s/m)", p->damping, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("rotor2dof", "support stiffness k_x (N/m)", p->kx, 0.0, 0, 1e13))) return st;
    if ((st = spall_model_check_param("rotor2dof", "support stiffness k_y (N/m)", p->ky, 0.0, 0, 1e13))) return st;
    if ((st = spall_model_check_param("rotor2dof", "support damping c_x (N s/m)", p->cx, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("rotor2dof", "support damping c_y (N s/m)", p->cy, 0.0, 0, 1e9))) return st;
    if ((st = spall_model_check_param("rotor2dof", "radial load F_r (N)", p->fr, -1e8, 0, 1e8))) return st;
    if ((st = spall_model_check_param("rotor2dof", "eccentricity e (m)", p->ecc, 0.0, 0, 1e-2))) return st;
    if ((st = spall_model_check_param("rotor2dof", "friction coefficient mu", p->mu, 0.0, 0, 1.0))) return st;
    if ((st = spall_model_check_param("rotor2dof", "element diameter D (m)", p->d, 0.0, 1, 1.0))) return st;
    if ((st = spall_model_check_param("rotor2dof", "inner race radius (m)", p->r_inner, 0.0, 1, 10.0))) return st;
    if ((st = spall_model_check_param("rotor2dof", "outer race radius (m)", p->r_outer, p->r_inner, 1, 10.0))) return st;
    if (!isfinite(p->omega_i) || !isfinite(p->omega_o) || !isfinite(p->omega_c) ||
        !isfinite(p->phase0) || !isfinite(p->load_angle) || !isfinite(p->gravity))
        return SPALL_ERROR(SPALL_ERANGE, "rotor2dof: speeds, angles and gravity must be finite");
    if (p->n_defects > SPALL_ROTOR2DOF_MAX_DEFECTS)
        return SPALL_ERROR(SPALL_ERANGE, "rotor2dof: %zu defects, at most %d", p->n_defects,
                           SPALL_ROTOR2DOF_MAX_DEFECTS);
    rotor2dof *m = calloc(1, sizeof *m);
    if (!m) return SPALL_ERROR(SPALL_ENOMEM, "rotor2dof: out of memory");
    m->p = *p;
    m->cstep = cos(2.0 * M_PI / p->z);
    m->sstep = sin(2.0 * M_PI / p->z);
    st = spall_dwin_init(&m->dw, "rotor2dof", p->z, m->p.defects, p->n_defects, p->d, p->r_inner,
                         p->r_outer, p->omega_i, p->omega_o, p->omega_c, p->omega_b, p->phase0);
    if (st) {
        free(m);
        return st;
    }
    if ((st = spall_ring_init(&m->ring, p->z, p->K, p->n, p->clearance))) {
        free(m);
        return st;
    }
    m->kernel = spall_ring_kernel_choose(&m->ring);
    m->slot.t = m->slot.td = NAN;
    m->cur = &m->slot;
    m->wref_off = p->full_window_test != 0; /* tests compare the two, bit for bit */
    m->fslot[0].t = m->fslot[0].td = m->fslot[1].t = m->fslot[1].td = NAN;
    spall_phasor_init(&m->az, p->omega_c, p->phase0);
    spall_phasor_init(&m->unb, p->omega_i, 0.0);
    m->inv_mass = 1.0 / p->mass;
    /* windows of constant drop take the vectorised test (ring_kernel.c): race defects with
     * a rectangular profile and a window drop model (drop = spall_defect_drop anywhere in
     * [0, L], evaluated once) */
    m->const_windows = 1;
    for (size_t k = 0; k < p->n_defects; k++) {
        const spall_rotor2dof_defect *d = &p->defects[k];
        if (d->race == SPALL_SIDE_ELEMENT || d->geom.model == SPALL_DROP_FINITE ||
            !d->geom.profile || strcmp(d->geom.profile->name, "rectangular") != 0)
            m->const_windows = 0;
        else
            m->cdrop[k] = spall_defect_drop(&d->geom, 0.5 * d->geom.length);
    }
    double fl = p->fr + p->mass * p->gravity;
    m->fx0 = fl * cos(p->load_angle);
    m->fy0 = fl * sin(p->load_angle);
    /* Physical bound (chosen): the shaft centre cannot move more than one element diameter;
     * beyond it the model is meaningless and the run is declared diverged. */
    m->bound[IX] = m->bound[IY] = p->d;
    m->bound[IVX] = m->bound[IVY] = INFINITY;
    for (int i = 0; i < NSTATE; i++) m->bfin[i] = fmin(m->bound[i], DBL_MAX);
    m->plain = p->mu == 0.0 && p->ecc == 0.0 && p->kx == 0.0 && p->ky == 0.0 && p->cx == 0.0 &&
               p->cy == 0.0;
    m->n_out = 9 + (p->element_forces ? (size_t)p->z : 0);
    m->out = calloc(m->n_out, sizeof *m->out);
    if (!m->out) {
        free(m);
        return SPALL_ERROR(SPALL_ENOMEM, "rotor2dof: out of memory");
    }
    spall_model_set_output(&m->out[0], "x", "m", "shaft centre displacement along x (load direction 0 deg)");
    spall_model_set_output(&m->out[1], "y", "m", "shaft centre displacement along y");
    spall_model_set_output(&m->out[2], "vx", "m/s", "shaft centre velocity along x");
    spall_model_set_output(&m->out[3], "vy", "m/s", "shaft centre velocity along y");
    spall_model_set_output(&m->out[4], "ax", "m/s^2", "shaft centre acceleration along x");
    spall_model_set_output(&m->out[5], "ay", "m/s^2", "shaft centre acceleration along y");
    spall_model_set_output(&m->out[6], "Fx", "N", "total bearing contact force on the shaft, x");
    spall_model_set_output(&m->out[7], "Fy", "N", "total bearing contact force on the shaft, y");
    spall_model_set_output(&m->out[8], "n_loaded", "1", "number of loaded elements");
    for (int j = 0; p->element_forces && j < p->z; j++) {
        char nm[16];
        snprintf(nm, sizeof nm, "Q%d", j + 1);
        spall_model_set_output(&m->out[9 + j], nm, "N", "contact force of element");
    }
    mm->type = spall_rotor2dof_type();
    mm->self = m;
    mm->kernel = spall_ring_kernel_chosen(&m->ring);
    mm->n_state = NSTATE;
    mm->state_names = state_names;
    mm->state_units = state_units;
    mm->ode.n = NSTATE;
    mm->ode.rhs = rhs_generic;
    mm->ode.next_discontinuity = p->n_defects ? next_edge : NULL;
    mm->ode.bound = m->bound;
    mm->ode.names = state_names;
    mm->ode.ctx = m;
    mm->ode.rk4_fused = rk4_fused_generic;
    mm->ode.next_kink = p->n == 1.5 ? next_kink : NULL; /* Hertz point contact onsets */
    /* the fused dopri5 kernel: the plain healthy model with its kink prediction */
    const int dp5 = m->plain && !p->n_defects && p->n == 1.5;
    mm->ode.dopri5_fused = dp5 ? dopri5_fused_generic : NULL;
#ifdef SPALL_RING_AVX
    /* the AVX copy exactly when the chosen kernel is the AVX one (same bits either way) */
    const spall_ring_kernel *kavx = spall_ring_kernel_find("avx");
    if (kavx && m->kernel == kavx->fn) {
        mm->ode.rk4_fused = rk4_fused_avx;
        mm->ode.rhs = rhs_avx;
        if (dp5) mm->ode.dopri5_fused = dopri5_fused_avx;
    }
#endif
    mm->n_outputs = m->n_out;
    mm->outputs = m->out;
    /* frequencies from the kinematic speeds */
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
    /* the external forcings acting: varying compliance always; the shaft rate when an
     * unbalance or an inner-race defect forces the system; the cage/spin for element defects */
    mm->analysis_output = 4; /* ax: the shaft acceleration carries the defect impulses */
    mm->n_forcings = 0;
    if (isfinite(mm->period_ballpass)) mm->forcing_periods[mm->n_forcings++] = mm->period_ballpass;
    int shaft_forced = p->ecc != 0.0;
    int cage_forced = 0;
    for (size_t k = 0; k < p->n_defects; k++) {
        if (p->defects[k].race == SPALL_SIDE_INNER) shaft_forced = 1;
        if (p->defects[k].race == SPALL_SIDE_ELEMENT) cage_forced = 1;
    }
    if (shaft_forced && isfinite(mm->period_shaft)) mm->forcing_periods[mm->n_forcings++] = mm->period_shaft;
    if (cage_forced && isfinite(mm->period_cage)) mm->forcing_periods[mm->n_forcings++] = mm->period_cage;
    return SPALL_OK;
}

/* Binding to the case file: src/models/rotor2dof_case.c. */
spall_status spall_rotor2dof_create_from_case(const struct spall_case *c, const spall_bearing *b,
                                              spall_model *m);

static const spall_model_type rotor2dof_type = {
    "rotor2dof",
    "2-DOF rigid rotor on a ball bearing with clearance, defects, friction, unbalance (seeds 000, 004)",
    spall_rotor2dof_create_from_case, destroy, init_state, outputs};

const spall_model_type *spall_rotor2dof_type(void)
{
    return &rotor2dof_type;
}

/* ---------------------------------------------------------------- the batch */

/* dy_i = s_i f_i(s_i tau, y_i), each trajectory through its own model's rhs. */
static int batch_rhs(double tau, const double *y, double *dy, void *ctx)
{
    r2batch *b = (r2batch *)ctx;
    for (size_t i = 0; i < b->k; i++) {
        const double s = b->s[i];
        int rc = b->sub[i].ode.rhs(s * tau, y + NSTATE * i, dy + NSTATE * i, b->sub[i].ode.ctx);
        if (rc) return rc;
        for (int c = 0; c < NSTATE; c++) dy[NSTATE * i + c] = s * dy[NSTATE * i + c];
    }
    return 0;
}

static void batch_init_state(const spall_model *mm, double *y)
{
    for (size_t i = 0; i < mm->n_state; i++) y[i] = 0.0; /* each from rest, as rotor2dof */
}

static int batch_outputs(spall_model *mm, double t, const double *y, double *out)
{
    (void)t;
    memcpy(out, y, mm->n_state * sizeof *y); /* the states themselves */
    return 0;
}

static void batch_destroy(spall_model *mm)
{
    if (!mm || !mm->self) return;
    r2batch *b = (r2batch *)mm->self;
    for (size_t i = 0; i < b->k; i++) spall_model_destroy(&b->sub[i]);
    free(b);
    mm->self = NULL;
}

static const spall_model_type rotor2dof_batch_type = {
    "rotor2dof-batch",
    "k healthy 2-DOF rotors side by side in ball-pass periods (sweeps: spall_rotor2dof_batch_create)",
    NULL, batch_destroy, batch_init_state, batch_outputs};

spall_status spall_rotor2dof_batch_create(const spall_rotor2dof_params *p, size_t k, spall_model *mm)
{
    if (!p || !mm) return SPALL_ERROR(SPALL_EINVAL, "rotor2dof batch: NULL argument");
    memset(mm, 0, sizeof *mm);
    if (k < 1 || k > SPALL_ROTOR2DOF_BATCH_MAX)
        return SPALL_ERROR(SPALL_ERANGE, "rotor2dof batch: %zu models, must be 1 to %d", k,
                           SPALL_ROTOR2DOF_BATCH_MAX);
    r2batch *b = calloc(1, sizeof *b);
    if (!b) return SPALL_ERROR(SPALL_ENOMEM, "rotor2dof batch: out of memory");
    spall_status st = SPALL_OK;
    for (size_t i = 0; i < k && st == SPALL_OK; i++) {
        const spall_rotor2dof_params *q = &p[i];
        if (q->n_defects || q->mu != 0.0 || q->ecc != 0.0 || q->kx != 0.0 || q->ky != 0.0 ||
            q->cx != 0.0 || q->cy != 0.0) {
            st = SPALL_ERROR(SPALL_EINVAL,
                             "rotor2dof batch: model %zu has defects, friction, unbalance or support; "
                             "the batch takes healthy plain rotors only (run it alone)", i + 1);
            break;
        }
        st = spall_rotor2dof_create(q, &b->sub[i]);
        if (st != SPALL_OK) break;
        b->k = i + 1;
        b->r[i] = (rotor2dof *)b->sub[i].self;
        b->s[i] = b->sub[i].period_ballpass;
        if (!isfinite(b->s[i]) || !(b->s[i] > 0.0))
            st = SPALL_ERROR(SPALL_ERANGE, "rotor2dof batch: model %zu has no ball-pass period (shaft at rest?)",
                             i + 1);
        else if (b->r[i]->ring.zpad != b->r[0]->ring.zpad || b->sub[i].ode.rhs != b->sub[0].ode.rhs)
            st = SPALL_ERROR(SPALL_EINVAL, "rotor2dof batch: model %zu has another element count or kernel",
                             i + 1);
    }
    if (st != SPALL_OK) {
        for (size_t i = 0; i < b->k; i++) spall_model_destroy(&b->sub[i]);
        free(b);
        return st;
    }
    for (size_t i = 0; i < k; i++)
        for (int c = 0; c < NSTATE; c++) {
            size_t j = NSTATE * i + c;
            snprintf(b->names[j], sizeof b->names[j], "%s%zu", state_names[c], i + 1);
            b->name_ptr[j] = b->names[j];
            b->unit_ptr[j] = state_units[c];
            b->bound[j] = b->r[i]->bound[c];
            spall_model_set_output(&b->out[j], b->names[j], state_units[c], "state of the batch's model");
        }
    mm->type = &rotor2dof_batch_type;
    mm->self = b;
    mm->kernel = b->sub[0].kernel;
    mm->n_state = NSTATE * k;
    mm->state_names = b->name_ptr;
    mm->state_units = b->unit_ptr;
    mm->ode.n = NSTATE * k;
    mm->ode.rhs = batch_rhs;
    mm->ode.bound = b->bound;
    mm->ode.names = b->name_ptr;
    mm->ode.ctx = b;
    mm->ode.rk4_fused = batch_fused_generic;
#ifdef SPALL_RING_AVX
    if (b->sub[0].ode.rhs == rhs_avx) mm->ode.rk4_fused = batch_fused_avx;
#endif
    mm->n_outputs = NSTATE * k;
    mm->outputs = b->out;
    /* in units of tau: one ball-pass period, and the shaft period in ball-pass periods */
    mm->freqs = b->sub[0].freqs;
    mm->period_ballpass = 1.0;
    mm->period_shaft = b->sub[0].period_shaft / b->s[0];
    mm->period_cage = b->sub[0].period_cage / b->s[0];
    mm->forcing_periods[0] = 1.0;
    mm->n_forcings = 1;
    return SPALL_OK;
}
