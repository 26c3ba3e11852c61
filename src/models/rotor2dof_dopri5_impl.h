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

/* Dormand-Prince 5(4): the coefficients as src/integrators/dopri5.c writes them */
#ifndef R2_DP5_CONSTS
#define R2_DP5_CONSTS
#define DP_A10 0.2
#define DP_A20 (3.0 / 40.0)
#define DP_A21 (9.0 / 40.0)
#define DP_A30 (44.0 / 45.0)
#define DP_A31 (-56.0 / 15.0)
#define DP_A32 (32.0 / 9.0)
#define DP_A40 (19372.0 / 6561.0)
#define DP_A41 (-25360.0 / 2187.0)
#define DP_A42 (64448.0 / 6561.0)
#define DP_A43 (-212.0 / 729.0)
#define DP_A50 (9017.0 / 3168.0)
#define DP_A51 (-355.0 / 33.0)
#define DP_A52 (46732.0 / 5247.0)
#define DP_A53 (49.0 / 176.0)
#define DP_A54 (-5103.0 / 18656.0)
#define DP_A60 (35.0 / 384.0)
#define DP_A62 (500.0 / 1113.0)
#define DP_A63 (125.0 / 192.0)
#define DP_A64 (-2187.0 / 6784.0)
#define DP_A65 (11.0 / 84.0)
#define DP_E0 (71.0 / 57600.0)
#define DP_E2 (-71.0 / 16695.0)
#define DP_E3 (71.0 / 1920.0)
#define DP_E4 (-17253.0 / 339200.0)
#define DP_E5 (22.0 / 525.0)
#define DP_E6 (-1.0 / 40.0)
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
    const double safe = 0.9, facc1 = 5.0, facc2 = 0.1, beta = 0.04;
    const double expo1 = 1.0 / 5.0 - 0.75 * beta;
    const double lfmin = log(1e-4);
    double t = *tp, Y[NSTATE], K[7][NSTATE];
    memcpy(Y, y, sizeof Y);
    memcpy(K[0], k0, sizeof K[0]);
    long n = 0;
    while (n < max_steps) {
        const double t0 = t;
        double h = ctl->h_next;
        if (!(h < ctl->h_max)) h = ctl->h_max; /* fmin(h, hmax) */
        double tt = t_target;
        int kink = 0;
        if (!ctl->kink_off) {
            const double a = 1.01 * h, b = tt - t0;
            const double tk = next_kink(t0, Y, K[0], b < a ? b : a, m);
            if (tk > t0 && tk < tt) {
                tt = tk;
                kink = 1;
            }
        }
        const double hmin = fmax(ctl->h_min, 16.0 * DBL_EPSILON * fabs(t0));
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
            /* stages 1 and 2: positions from the start */
            for (int c = 0; c < NSTATE; c++) Ys[1][c] = Y[c] + (h * DP_A10) * K[0][c];
            K[1][IX] = Ys[1][IVX];
            K[1][IY] = Ys[1][IVY];
            for (int c = IX; c <= IY; c++)
                Ys[2][c] = Y[c] + ((h * DP_A20) * K[0][c] + (h * DP_A21) * K[1][c]);
            double c1, s1, c2, s2;
            spall_phasor_eval2(&m->az, t0 + 0.2 * h, t0 + 0.3 * h, &c1, &s1, &c2, &s2);
            R2_KERNEL2T(&m->ring, zpad, Ys[1][IX], Ys[1][IY], c1, s1, Ys[2][IX], Ys[2][IY], c2, s2,
                        drop, &ra, &rb);
            R2_NAME(finish)(m, &cs, &m->slot, Ys[1], &ra, d, 1);
            K[1][IVX] = d[IVX];
            K[1][IVY] = d[IVY];
            for (int c = IVX; c <= IVY; c++)
                Ys[2][c] = Y[c] + ((h * DP_A20) * K[0][c] + (h * DP_A21) * K[1][c]);
            R2_NAME(finish)(m, &cs, &m->slot, Ys[2], &rb, d, 1);
            K[2][IX] = Ys[2][IVX];
            K[2][IY] = Ys[2][IVY];
            K[2][IVX] = d[IVX];
            K[2][IVY] = d[IVY];
            /* stages 3 and 4 */
            for (int c = 0; c < NSTATE; c++)
                Ys[3][c] = Y[c] + (((h * DP_A30) * K[0][c] + (h * DP_A31) * K[1][c]) + (h * DP_A32) * K[2][c]);
            K[3][IX] = Ys[3][IVX];
            K[3][IY] = Ys[3][IVY];
            for (int c = IX; c <= IY; c++)
                Ys[4][c] = Y[c] + ((((h * DP_A40) * K[0][c] + (h * DP_A41) * K[1][c]) + (h * DP_A42) * K[2][c]) +
                                   (h * DP_A43) * K[3][c]);
            spall_phasor_eval2(&m->az, t0 + 0.8 * h, t0 + (8.0 / 9.0) * h, &c1, &s1, &c2, &s2);
            R2_KERNEL2T(&m->ring, zpad, Ys[3][IX], Ys[3][IY], c1, s1, Ys[4][IX], Ys[4][IY], c2, s2,
                        drop, &ra, &rb);
            R2_NAME(finish)(m, &cs, &m->slot, Ys[3], &ra, d, 1);
            K[3][IVX] = d[IVX];
            K[3][IVY] = d[IVY];
            for (int c = IVX; c <= IVY; c++)
                Ys[4][c] = Y[c] + ((((h * DP_A40) * K[0][c] + (h * DP_A41) * K[1][c]) + (h * DP_A42) * K[2][c]) +
                                   (h * DP_A43) * K[3][c]);
            R2_NAME(finish)(m, &cs, &m->slot, Ys[4], &rb, d, 1);
            K[4][IX] = Ys[4][IVX];
            K[4][IY] = Ys[4][IVY];
            K[4][IVX] = d[IVX];
            K[4][IVY] = d[IVY];
            /* stage 5 and the end state (stage 6, FSAL), both at t + h */
            for (int c = 0; c < NSTATE; c++)
                Ys[5][c] = Y[c] + (((((h * DP_A50) * K[0][c] + (h * DP_A51) * K[1][c]) + (h * DP_A52) * K[2][c]) +
                                    (h * DP_A53) * K[3][c]) + (h * DP_A54) * K[4][c]);
            K[5][IX] = Ys[5][IVX];
            K[5][IY] = Ys[5][IVY];
            for (int c = IX; c <= IY; c++)
                Yn[c] = Y[c] + (((((h * DP_A60) * K[0][c] + (h * DP_A62) * K[2][c]) + (h * DP_A63) * K[3][c]) +
                                 (h * DP_A64) * K[4][c]) + (h * DP_A65) * K[5][c]);
            spall_phasor_eval(&m->az, t0 + 1.0 * h, &c1, &s1);
            R2_KERNEL2T(&m->ring, zpad, Ys[5][IX], Ys[5][IY], c1, s1, Yn[IX], Yn[IY], c1, s1, drop,
                        &ra, &rb);
            R2_NAME(finish)(m, &cs, &m->slot, Ys[5], &ra, d, 1);
            K[5][IVX] = d[IVX];
            K[5][IVY] = d[IVY];
            for (int c = IVX; c <= IVY; c++)
                Yn[c] = Y[c] + (((((h * DP_A60) * K[0][c] + (h * DP_A62) * K[2][c]) + (h * DP_A63) * K[3][c]) +
                                 (h * DP_A64) * K[4][c]) + (h * DP_A65) * K[5][c]);
            int finite = 1;
            for (int c = 0; c < NSTATE; c++) finite &= isfinite(Yn[c]);
            if (!finite) goto out; /* the stepper reports it */
            R2_NAME(finish)(m, &cs, &m->slot, Yn, &rb, d, 1);
            K[6][IX] = Yn[IVX];
            K[6][IY] = Yn[IVY];
            K[6][IVX] = d[IVX];
            K[6][IVY] = d[IVY];
            /* the error estimate and its norm (HNW I eq. II.4.11) */
            double acc = 0.0;
            for (int c = 0; c < NSTATE; c++) {
                const double e = (((((h * DP_E0) * K[0][c] + (h * DP_E2) * K[2][c]) + (h * DP_E3) * K[3][c]) +
                                   (h * DP_E4) * K[4][c]) + (h * DP_E5) * K[5][c]) + (h * DP_E6) * K[6][c];
                const double a = fabs(Y[c]), b = fabs(Yn[c]);
                const double at = ctl->atol_vec ? ctl->atol_vec[c] : ctl->atol;
                const double sc = at + ctl->rtol * (b > a ? b : a);
                const double r = sc > 0.0 ? e / sc : (e != 0.0 ? INFINITY : 0.0);
                acc += r * r;
            }
            const double err = sqrt(acc / (double)NSTATE);
            lerr = log(err);
            double fac = exp(expo1 * lerr - beta * ctl->log_facold) / safe;
            fac = !(fac < facc1) ? facc1 : (fac > facc2 ? fac : facc2);
            if (err <= 1.0) {
                hnew = h / fac;
                if (last_rej && hnew > h) hnew = h;
                done = 1;
                break;
            }
            const double f11 = exp(expo1 * lerr) / safe;
            hnew = h / (f11 < facc1 ? f11 : facc1);
            rej++;
            last_rej = 1;
            h = hnew;
            if (h < hmin) goto out; /* the stepper reports it */
        }
        if (!done) goto out;
        for (int c = 0; c < NSTATE; c++)
            if (fabs(Yn[c]) > m->bound[c]) goto out; /* the stepper reports it */
        const double t_new = landing ? tt : t0 + h;
        if (!(t_new < t_before)) goto out; /* it holds an output sample: the stepper's */
        /* commit */
        t = t_new;
        memcpy(Y, Yn, sizeof Y);
        memcpy(K[0], K[6], sizeof K[0]);
        ctl->log_facold = lerr > lfmin ? lerr : lfmin;
        ctl->last_rejected = 0;
        ctl->h_next = hnew;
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
