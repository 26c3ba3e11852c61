/* spall internal: a template (GSL's "templates_on" habit) included by rotor2dof.c once
 * per kernel: R2_NAME(x) names the copy, R2_ATTR its function attribute (the AVX copy is
 * compiled for AVX), R2_KERNEL2 the ring-kernel call for two states (twice the kernel
 * through its function pointer, or the inline two-state AVX body). The copies give the same bits: the same operations in the same order. */

/* The derivative from a filled slot and the contact sums rs of the state y (ring
 * kernel): friction, unbalance, support, damping; seed 000 eq. 14. */
R2_ATTR static inline __attribute__((always_inline)) void
R2_NAME(finish)(const rotor2dof *m, const r2_consts *cs, const tslot *sl, const double *y,
                const spall_ring_sums *rs, double *dy, const int plain)
{
    const spall_rotor2dof_params *p = &m->p;
    const double x = y[IX], yy = y[IY];
    const double qx = rs->qx, qy = rs->qy;
    double fx = cs->fx0 - qx, fy = cs->fy0 - qy;
    if (plain) {
        /* m->plain: no friction, unbalance nor support (a constant when inlined) */
        fx -= cs->damping * y[IVX];
        fy -= cs->damping * y[IVY];
        dy[IX] = y[IVX];
        dy[IY] = y[IVY];
        dy[IVX] = fx * cs->inv_mass;
        dy[IVY] = fy * cs->inv_mass;
        return;
    }
    if (p->mu != 0.0) {
        /* tangential friction: fx_t = sum_j Q_j (-sin phi_j), fy_t = sum_j Q_j cos phi_j */
        const double ft = -p->mu * ((p->omega_i - p->omega_c) >= 0.0 ? 1.0 : -1.0);
        fx += ft * -qy;
        fy += ft * qx;
    }
    if (p->ecc != 0.0) {
        const double w = p->omega_i, a = p->mass * p->ecc * w * w;
        fx += a * sl->cu;
        fy += a * sl->su;
    }
    fx -= (p->damping + p->cx) * y[IVX] + p->kx * x;
    fy -= (p->damping + p->cy) * y[IVY] + p->ky * yy;
    dy[IX] = y[IVX];
    dy[IY] = y[IVY];
    /* times 1/M: a division sits on the critical path of every RK stage (1 ulp more
     * rounding, far below any integrator error) */
    dy[IVX] = fx * cs->inv_mass;
    dy[IVY] = fy * cs->inv_mass;
}

/* The fused RK4 kernel (spall_rk4_fused_fn, include/spall/integrator.h): classic RK4 with
 * the operations of the generic engine in its order (spall_erk_attempt_body on the rk4
 * tableau: Y_i = y + (h a_i) k, y_new = y + ((((h b0) k0 + (h b1) k1) + (h b2) k2) +
 * (h b3) k3)), the end derivative at t + h as the next step's k0, and one slot
 * fill per new time (t + h/2 and t + h). tests/test_rotor2dof.c checks it against the
 * generic stepper bit for bit. It applies to every configuration: the slot data are pure
 * functions of (t, td), and td = t when the steps do not stop at discontinuities (the
 * only case in which the driver calls it). */
R2_ATTR static inline __attribute__((always_inline)) long
R2_NAME(rk4_fused_body)(void *ctx, double *tp, double *y, double *k0, double h, double t_target,
                        double t_before, long max_steps, const int plain, const int zpad)
{
    rotor2dof *m = (rotor2dof *)ctx;
    double t = *tp, Y[NSTATE], K0[NSTATE], k1[NSTATE], k2[NSTATE], k3[NSTATE], ke[NSTATE];
    double yn[NSTATE], Qs[SPALL_RING_MAX], Qs2[SPALL_RING_MAX];
    tslot *sh = &m->fslot[m->fs_half], *se = &m->fslot[1 - m->fs_half];
    /* the constants in locals: the slot stores could alias m, so that every use would
     * reload them from m */
    const r2_consts cs = r2_consts_of(m);
    const double bf0 = m->bfin[0], bf1 = m->bfin[1], bf2 = m->bfin[2], bf3 = m->bfin[3];
    const double bfv[NSTATE] = {bf0, bf1, bf2, bf3};
    memcpy(Y, y, sizeof Y);
    memcpy(K0, k0, sizeof K0);
    long n = 0;
    while (n < max_steps) {
        if (h >= (t_target - t) - 1e-3 * h) break; /* a landing step: the stepper's */
        const double tn = t + h, th = t + 0.5 * h;
        if (!(tn < t_before)) break;
        const double tdh = m->p.n_defects ? spall_dwin_decision_time(&m->dw, th) : th;
        const double tdn = m->p.n_defects ? spall_dwin_decision_time(&m->dw, tn) : tn;
        slot_fill_pair(m, sh, th, tdh, se, tn, tdn, plain);
        /* The stages' positions need only the velocities of the stage before, so the
         * contact sums of stages 1 and 2 (both at t + h/2) depend on the step's start
         * alone, and those of stage 3 and of the end (both at t + h) on stages 1 and 2:
         * each pair goes to the kernel together (R2_KERNEL2: two independent chains
         * for the out-of-order core). Every value is computed by the operations of the
         * stage-by-stage order (the position of stage i + 1 is y + (h c) k_i with
         * k_i's position part the stage's velocity, exactly as rhs() copies it). */
        double a1[NSTATE], a2[NSTATE], a3[NSTATE];
        spall_ring_sums r1, r2, r3, r4;
        for (int i = 0; i < NSTATE; i++) a1[i] = Y[i] + (h * 0.5) * K0[i];
        a2[IX] = Y[IX] + (h * 0.5) * a1[IVX]; /* k1[IX] = a1[IVX] */
        a2[IY] = Y[IY] + (h * 0.5) * a1[IVY];
        R2_KERNEL2(&m->ring, zpad, a1[IX], a1[IY], a2[IX], a2[IY], sh->c, sh->s, sh->drop, Qs, Qs2, &r1, &r2);
        R2_NAME(finish)(m, &cs, sh, a1, &r1, k1, plain);
        a2[IVX] = Y[IVX] + (h * 0.5) * k1[IVX];
        a2[IVY] = Y[IVY] + (h * 0.5) * k1[IVY];
        R2_NAME(finish)(m, &cs, sh, a2, &r2, k2, plain);
        for (int i = 0; i < NSTATE; i++) a3[i] = Y[i] + (h * 1.0) * k2[i];
        /* the end state's position (k3's position part is a3's velocity) */
        for (int i = IX; i <= IY; i++) yn[i] = r2_rk4_end(Y[i], K0[i], k1[i], k2[i], a3[i + 2], h);
        R2_KERNEL2(&m->ring, zpad, a3[IX], a3[IY], yn[IX], yn[IY], se->c, se->s, se->drop, Qs, Qs2, &r3, &r4);
        R2_NAME(finish)(m, &cs, se, a3, &r3, k3, plain);
        int ok = 1;
        for (int i = 0; i < NSTATE; i++) {
            if (i >= IVX) yn[i] = r2_rk4_end(Y[i], K0[i], k1[i], k2[i], k3[i], h);
            ok &= fabs(yn[i]) <= bfv[i]; /* finite and within the bound */
        }
        if (!ok) break; /* the stepper redoes this step and reports it */
        R2_NAME(finish)(m, &cs, se, yn, &r4, ke, plain);
        memcpy(Y, yn, sizeof Y);
        memcpy(K0, ke, sizeof K0);
        t = tn;
        /* the end slot becomes the next step's start; the next half slot is new */
        tslot *tmp = sh;
        sh = se;
        se = tmp;
        n++;
    }
    /* the slots stay valid (pure functions of the time): keep them for the next call */
    m->fs_half = (int)(sh - m->fslot); /* which slot is the next half step's */
    *tp = t;
    memcpy(y, Y, sizeof Y);
    memcpy(k0, K0, sizeof K0);
    return n;
}


/* The kernel, in copies: the plain model (m->plain) with 9-12 elements, the plain model,
 * and every other. */
R2_ATTR static long R2_NAME(rk4_fused)(void *ctx, double *tp, double *y, double *k0, double h,
                                       double t_target, double t_before, long max_steps)
{
    const rotor2dof *m = (const rotor2dof *)ctx;
    const int zpad = m->ring.zpad;
    if (m->plain && zpad == 12) /* 9 to 12 elements (seed 000: 9), the loop unrolled */
        return R2_NAME(rk4_fused_body)(ctx, tp, y, k0, h, t_target, t_before, max_steps, 1, 12);
    if (m->plain)
        return R2_NAME(rk4_fused_body)(ctx, tp, y, k0, h, t_target, t_before, max_steps, 1, zpad);
    return R2_NAME(rk4_fused_body)(ctx, tp, y, k0, h, t_target, t_before, max_steps, 0, zpad);
}

/* Right-hand side: contact, defects, friction, unbalance, support. The in/out decision of
 * each element is taken once per edge-free interval (decision time td); the slot is
 * refilled when (t, td) changes, and the fused kernel's slots (the last step's times: an
 * output sample at a step end finds its data there) are looked up first. The contact
 * sums by R2_KERNEL1 (the chosen ring kernel through its pointer, or the AVX body
 * inlined: the same bits), then finish(); m->Q receives the element loads. */
R2_ATTR static int R2_NAME(rhs)(double t, const double *y, double *dy, void *ctx)
{
    rotor2dof *m = (rotor2dof *)ctx;
    const double td = m->p.n_defects ? spall_dwin_decision_time(&m->dw, t) : t;
    const tslot *sl = m->cur;
    if (t != sl->t || td != sl->td) {
        sl = NULL;
        for (int k = 0; k < 2 && !sl; k++)
            if (t == m->fslot[k].t && td == m->fslot[k].td) sl = &m->fslot[k];
        if (!sl) {
            slot_fill_inl(m, &m->slot, t, td, 0);
            sl = &m->slot;
        }
        m->cur = sl;
    }
    spall_ring_sums rs;
    R2_KERNEL1(&m->ring, y[IX], y[IY], sl->c, sl->s, sl->drop, m->Q, &rs);
    m->nloaded = rs.nloaded;
    const r2_consts cs = r2_consts_of(m);
    if (m->plain)
        R2_NAME(finish)(m, &cs, sl, y, &rs, dy, 1);
    else
        R2_NAME(finish)(m, &cs, sl, y, &rs, dy, 0);
    return 0;
}
