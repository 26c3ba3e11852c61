/* spall internal: the fused RK4 kernel of the rotor2dof batch (a template included by
 * rotor2dof.c with the macros of rotor2dof_fused_impl.h). k trajectories in the scaled
 * time tau (t_i = s_i tau), each stage of every trajectory in turn, so that their
 * independent dependency chains overlap in the out-of-order core: one RK4 step of the
 * batch system with the operations of the generic engine on it (the batch rhs is
 * dy_i = s_i f_i(s_i tau, y_i), component by component), so the same bits as the rk4
 * stepper on the batch model (tests/test_rotor2dof_fast.c). */

R2_ATTR static inline __attribute__((always_inline)) long
R2_NAME(batch_fused_body)(void *ctx, double *tp, double *y, double *k0, double h, double t_target,
                          double t_before, long max_steps, const int nb, const int zpad)
{
    r2batch *b = (r2batch *)ctx;
    enum { KB = SPALL_ROTOR2DOF_BATCH_MAX };
    double t = *tp, Qs[SPALL_RING_MAX], Qs2[SPALL_RING_MAX];
    /* zeroed once per call: the unrolled loops may name entries past nb */
    double Y[KB][NSTATE] = {{0}}, K0[KB][NSTATE] = {{0}}, k1[KB][NSTATE] = {{0}},
           k2[KB][NSTATE] = {{0}}, k3[KB][NSTATE] = {{0}};
    double a1[KB][NSTATE] = {{0}}, a2[KB][NSTATE] = {{0}}, a3[KB][NSTATE] = {{0}},
           yn[KB][NSTATE] = {{0}};
    tslot *sh[KB], *se[KB];
    r2_consts cs[KB];
    double sc[KB], bfv[KB][NSTATE];
    for (int i = 0; i < nb; i++) {
        rotor2dof *m = b->r[i];
        sh[i] = &m->fslot[m->fs_half];
        se[i] = &m->fslot[1 - m->fs_half];
        cs[i] = r2_consts_of(m);
        sc[i] = b->s[i];
        for (int c = 0; c < NSTATE; c++) {
            Y[i][c] = y[NSTATE * i + c];
            K0[i][c] = k0[NSTATE * i + c];
            bfv[i][c] = m->bfin[c];
        }
    }
    long n = 0;
    while (n < max_steps) {
        if (h >= (t_target - t) - 1e-3 * h) break; /* a landing step: the stepper's */
        const double tn = t + h, th = t + 0.5 * h;
        if (!(tn < t_before)) break;
        _Pragma("GCC unroll 4") for (int i = 0; i < nb; i++) {
            const double thi = sc[i] * th, tni = sc[i] * tn;
            slot_fill_pair(b->r[i], sh[i], thi, thi, se[i], tni, tni, 1);
        }
        /* stages 1 and 2 at t + h/2 (positions from the step's start alone) */
        _Pragma("GCC unroll 4") for (int i = 0; i < nb; i++) {
            rotor2dof *m = b->r[i];
            spall_ring_sums r1, r2;
            for (int c = 0; c < NSTATE; c++) a1[i][c] = Y[i][c] + (h * 0.5) * K0[i][c];
            /* k1's position part: s a1's velocity (the batch rhs scales every component) */
            k1[i][IX] = sc[i] * a1[i][IVX];
            k1[i][IY] = sc[i] * a1[i][IVY];
            a2[i][IX] = Y[i][IX] + (h * 0.5) * k1[i][IX];
            a2[i][IY] = Y[i][IY] + (h * 0.5) * k1[i][IY];
            R2_KERNEL2(&m->ring, zpad, a1[i][IX], a1[i][IY], a2[i][IX], a2[i][IY], sh[i]->c,
                       sh[i]->s, sh[i]->drop, Qs, Qs2, &r1, &r2);
            double d[NSTATE];
            R2_NAME(finish)(m, &cs[i], sh[i], a1[i], &r1, d, 1);
            k1[i][IVX] = sc[i] * d[IVX];
            k1[i][IVY] = sc[i] * d[IVY];
            a2[i][IVX] = Y[i][IVX] + (h * 0.5) * k1[i][IVX];
            a2[i][IVY] = Y[i][IVY] + (h * 0.5) * k1[i][IVY];
            R2_NAME(finish)(m, &cs[i], sh[i], a2[i], &r2, d, 1);
            k2[i][IX] = sc[i] * a2[i][IVX];
            k2[i][IY] = sc[i] * a2[i][IVY];
            k2[i][IVX] = sc[i] * d[IVX];
            k2[i][IVY] = sc[i] * d[IVY];
        }
        /* stage 3 and the end state at t + h */
        int ok = 1;
        spall_ring_sums r4[KB] = {{0}};
        _Pragma("GCC unroll 4") for (int i = 0; i < nb; i++) {
            rotor2dof *m = b->r[i];
            spall_ring_sums r3;
            for (int c = 0; c < NSTATE; c++) a3[i][c] = Y[i][c] + (h * 1.0) * k2[i][c];
            k3[i][IX] = sc[i] * a3[i][IVX];
            k3[i][IY] = sc[i] * a3[i][IVY];
            for (int c = IX; c <= IY; c++)
                yn[i][c] = r2_rk4_end(Y[i][c], K0[i][c], k1[i][c], k2[i][c], k3[i][c], h);
            R2_KERNEL2(&m->ring, zpad, a3[i][IX], a3[i][IY], yn[i][IX], yn[i][IY], se[i]->c,
                       se[i]->s, se[i]->drop, Qs, Qs2, &r3, &r4[i]);
            double d[NSTATE];
            R2_NAME(finish)(m, &cs[i], se[i], a3[i], &r3, d, 1);
            k3[i][IVX] = sc[i] * d[IVX];
            k3[i][IVY] = sc[i] * d[IVY];
            for (int c = IVX; c <= IVY; c++)
                yn[i][c] = r2_rk4_end(Y[i][c], K0[i][c], k1[i][c], k2[i][c], k3[i][c], h);
            for (int c = 0; c < NSTATE; c++) ok &= fabs(yn[i][c]) <= bfv[i][c];
        }
        if (!ok) break; /* the stepper redoes this step and reports it */
        _Pragma("GCC unroll 4") for (int i = 0; i < nb; i++) {
            double d[NSTATE];
            R2_NAME(finish)(b->r[i], &cs[i], se[i], yn[i], &r4[i], d, 1);
            K0[i][IX] = sc[i] * yn[i][IVX];
            K0[i][IY] = sc[i] * yn[i][IVY];
            K0[i][IVX] = sc[i] * d[IVX];
            K0[i][IVY] = sc[i] * d[IVY];
            memcpy(Y[i], yn[i], sizeof Y[i]);
            tslot *tmp = sh[i];
            sh[i] = se[i];
            se[i] = tmp;
        }
        t = tn;
        n++;
    }
    for (int i = 0; i < nb; i++) {
        rotor2dof *m = b->r[i];
        m->fs_half = (int)(sh[i] - m->fslot);
        for (int c = 0; c < NSTATE; c++) {
            y[NSTATE * i + c] = Y[i][c];
            k0[NSTATE * i + c] = K0[i][c];
        }
    }
    *tp = t;
    return n;
}

R2_ATTR static long R2_NAME(batch_fused)(void *ctx, double *tp, double *y, double *k0, double h,
                                         double t_target, double t_before, long max_steps)
{
    const r2batch *b = (const r2batch *)ctx;
    const int zpad = b->r[0]->ring.zpad;
    if (b->k == 2 && zpad == 12)
        return R2_NAME(batch_fused_body)(ctx, tp, y, k0, h, t_target, t_before, max_steps, 2, 12);
    return R2_NAME(batch_fused_body)(ctx, tp, y, k0, h, t_target, t_before, max_steps, (int)b->k, zpad);
}
