/* spall internal: the fused DOPRI5 kernel of rotor2dof (spall_dopri5_fused_fn), a
 * template included by rotor2dof.c with the macros of rotor2dof_fused_impl.h and
 * R2_KERNEL2T (two states at two times). The plain healthy model only (no defects: no
 * discontinuities; no friction, unbalance nor support).
 *
 * It repeats spall_integrator_step on the dopri5 tableau operation by operation: the
 * landing on ode.next_kink, the stage sums of the engine (y + sum_j (h a_ij) k_j from the
 * first non-zero term, stage times t + c_i h), the error norm, the PI controller in its
 * log/exp form, the acceptance and the step-size update; so the same bits
 * (tests/test_rotor2dof_fast.c). The contact sums go to the kernel in pairs, as in the
 * RK4 kernel: a stage's position needs only the velocity of the stage before, so stages
 * 1 and 2 depend on the step's start alone, stages 3 and 4 on stages 1 and 2, and
 * stage 5 and the end state (the FSAL stage) on stages 3 and 4: three kernel pairs on
 * the critical path of a step instead of six kernels. */

/* Dormand-Prince 5(4): the coefficients as src/integrators/dopri5.c writes them (row i
 * of a holds a_i0 .. a_i,i-1; e = b - b^), and the engine's weighted sum over them. */
#ifndef R2_DP5_CONSTS
#define R2_DP5_CONSTS
static const double r2_dp_a[7][6] = {
    {0.0},
    {0.2},
    {3.0 / 40.0, 9.0 / 40.0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
static const double r2_dp_e[7] = {71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0,
                                  -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

/* sum_j (h w_j) K[j][c] over the non-zero w_j in the order of j, from the first term
 * (spall_erk_combine's order) */
static inline __attribute__((always_inline)) double r2_dp_sum(const double *wt, const int nj,
                                                               double K[][NSTATE], const int c,
                                                               const double h)
{
    double acc = 0.0;
    int first = 1;
    _Pragma("GCC unroll 7") for (int j = 0; j < nj; j++)
        if (wt[j] != 0.0) {
            const double term = (h * wt[j]) * K[j][c];
            acc = first ? term : acc + term;
            first = 0;
        }
    return acc;
}

/* components c0..c1 of stage i's argument, Y + sum_j (h a_ij) K[j] */
static inline __attribute__((always_inline)) void r2_dp_stage(double *out, const double *Y,
                                                              double K[][NSTATE], const int i,
                                                              const int c0, const int c1,
                                                              const double h)
{
    _Pragma("GCC unroll 4") for (int c = c0; c <= c1; c++) out[c] = Y[c] + r2_dp_sum(r2_dp_a[i], i, K, c, h);
}
#endif

R2_ATTR static long R2_NAME(dopri5_fused)(void *ctx, spall_adaptive_ctl *ctl, double *tp, double *y,
                                          double *k0, double t_target, double t_before,
                                          long max_steps)
{
    rotor2dof *m = (rotor2dof *)ctx;
    if (m->p.n_defects || !m->plain) return 0;
    const int zpad = m->ring.zpad;
    const r2_consts cs = r2_consts_of(m);
    const double *drop = m->slot.drop; /* zeros: no defects */
    const double beta = 0.04;
    const double expo1 = 1.0 / 5.0 - 0.75 * beta;
    const double lfmin = SPALL_CTL_LOG_FACOLD_MIN;
    double t = *tp, Y[NSTATE], K[7][NSTATE];
    memcpy(Y, y, sizeof Y);
    memcpy(K[0], k0, sizeof K[0]);
    long n = 0;
    double te = NAN, ce = 0.0, se = 0.0; /* the last end stage's time, cos and sin */
    double c1 = 0.0, s1 = 0.0, c2, s2;
    while (n < max_steps) {
        const double t0 = t;
        double h = ctl->h_next;
        if (!(h < ctl->h_max)) h = ctl->h_max; /* fmin(h, hmax) */
        double tt = t_target;
        int kink = 0, kind = 0;
        if (!ctl->kink_off) {
            const double a = 1.01 * h, b = tt - t0, hor = b < a ? b : a;
            /* element 1's azimuth at t0: the last stage's when the step ended there */
            double kc = ce, ks = se;
            if (t0 != te) spall_phasor_eval(&m->az, t0, &kc, &ks);
            const double tk = hor > 0.0 ? next_kink_cs(m, t0, kc, ks, Y, K[0], hor, &kind) : INFINITY;
            if (tk > t0 && tk < tt) {
                tt = tk;
                kink = 1;
            }
        }
        const double hmin = spall_ctl_hmin(ctl->h_min, t0);
        int last_rej = ctl->last_rejected;
        long rej = 0;
        double hnew = h, lerr = lfmin, Yn[NSTATE];
        int landing = 0, done = 0;
        for (;;) {
            landing = 0;
            if (t0 + 1.01 * h >= tt) {
                if (!kink) goto out; /* a landing on t_target: the stepper's */
                h = tt - t0;
                landing = 1;
            }
            double Ys[7][NSTATE];
            spall_ring_sums ra, rb;
            double d[NSTATE];
            /* the pairs (i, i + 1) = (1, 2), (3, 4), (5, 6): stage i's whole argument and
             * stage i + 1's position (k_i's position part is stage i's velocity), the two
             * contact sums, then stage i's acceleration, stage i + 1's velocity and its
             * acceleration; Ys[6] is the end state (FSAL) */
            static const double ct[7] = {0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0};
            _Pragma("GCC unroll 3") for (int i = 1; i <= 5; i += 2) {
                r2_dp_stage(Ys[i], Y, K, i, IX, IVY, h);
                K[i][IX] = Ys[i][IVX];
                K[i][IY] = Ys[i][IVY];
                r2_dp_stage(Ys[i + 1], Y, K, i + 1, IX, IY, h);
                if (i < 5)
                    spall_phasor_eval2(&m->az, t0 + ct[i] * h, t0 + ct[i + 1] * h, &c1, &s1, &c2, &s2);
                else {
                    spall_phasor_eval(&m->az, t0 + 1.0 * h, &c1, &s1); /* both at t + h */
                    c2 = c1;
                    s2 = s1;
                }
                R2_KERNEL2T(&m->ring, zpad, Ys[i][IX], Ys[i][IY], c1, s1, Ys[i + 1][IX],
                            Ys[i + 1][IY], c2, s2, drop, &ra, &rb);
                R2_NAME(finish)(m, &cs, &m->slot, Ys[i], &ra, d, 1);
                K[i][IVX] = d[IVX];
                K[i][IVY] = d[IVY];
                r2_dp_stage(Ys[i + 1], Y, K, i + 1, IVX, IVY, h);
                if (i + 1 == 6) {
                    int finite = 1;
                    for (int c = 0; c < NSTATE; c++) finite &= isfinite(Ys[6][c]);
                    if (!finite) goto out; /* the stepper reports it */
                }
                R2_NAME(finish)(m, &cs, &m->slot, Ys[i + 1], &rb, d, 1);
                K[i + 1][IX] = Ys[i + 1][IVX];
                K[i + 1][IY] = Ys[i + 1][IVY];
                K[i + 1][IVX] = d[IVX];
                K[i + 1][IVY] = d[IVY];
            }
            memcpy(Yn, Ys[6], sizeof Yn);
            /* the error estimate, its mean square and the controller (controller_impl.h,
             * as spall_integrator_step) */
            double acc = 0.0;
            for (int c = 0; c < NSTATE; c++) {
                const double e = r2_dp_sum(r2_dp_e, 7, K, c, h);
                const double at = ctl->atol_vec ? ctl->atol_vec[c] : ctl->atol;
                const double r = spall_ctl_scaled(e, Y[c], Yn[c], at, ctl->rtol);
                acc += r * r;
            }
            const double q = acc / (double)NSTATE;
            if (q <= 1.0) {
                hnew = h * spall_ctl_grow(q, expo1, beta, ctl->log_facold, last_rej, &lerr);
                done = 1;
                break;
            }
            hnew = h * spall_ctl_shrink(q, expo1);
            rej++;
            last_rej = 1;
            h = hnew;
            if (h < hmin) goto out; /* the stepper reports it */
        }
        if (!done) goto out;
        if (!landing && h < hmin) goto out; /* the stepper reports it */
        for (int c = 0; c < NSTATE; c++)
            if (fabs(Yn[c]) > m->bound[c]) goto out; /* the stepper reports it */
        const double t_new = landing ? tt : t0 + h;
        if (!(t_new < t_before)) goto out; /* it holds an output sample: the stepper's */
        /* commit; the end stage's azimuth (c1, s1 of the last pair, at t0 + 1.0 h) */
        te = t0 + 1.0 * h;
        ce = c1;
        se = s1;
        t = t_new;
        memcpy(Y, Yn, sizeof Y);
        memcpy(K[0], K[6], sizeof K[0]);
        ctl->log_facold = spall_ctl_log_facold(lerr);
        ctl->last_rejected = 0;
        ctl->h_next = hnew;
        spall_kink_memory(ctl->kink_mem_off, &ctl->kink_pending, ctl->kink_h, landing && kink, kind,
                          &ctl->h_next);
        ctl->steps++;
        ctl->rejected += rej;
        ctl->rhs_calls += 6 * (rej + 1);
        if (landing && kink) ctl->kinks++;
        n++;
    }
out:
    *tp = t;
    memcpy(y, Y, sizeof Y);
    memcpy(k0, K[0], sizeof K[0]);
    return n;
}
