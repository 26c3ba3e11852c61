/* spall internal: the AVX body of the ring kernel (see ring_kernel_impl.h), as an inline
 * function so that the fused RK4 kernel of rotor2dof can inline it; ring_kernel.c wraps
 * it as the "avx" implementation. Four elements per register, one accumulator holding
 * lanes 0..3 (the summation order of every implementation). */
#ifndef SPALL_RING_KERNEL_AVX_IMPL_H
#define SPALL_RING_KERNEL_AVX_IMPL_H

#include "models/ring_kernel_impl.h"

#if defined(__GNUC__) && defined(__x86_64__) && !defined(SPALL_RING_NO_AVX)
#include <immintrin.h>
#define SPALL_RING_AVX 1

/* The sums of a state's lane accumulators, in the order of every implementation:
 * (lane 0 + lane 2) + (lane 1 + lane 3). */
static inline __attribute__((always_inline, target("avx"))) void
spall_ring_avx_sums(__m256d ax, __m256d ay, int nl, spall_ring_sums *o)
{
    __m128d sx = _mm_add_pd(_mm256_castpd256_pd128(ax), _mm256_extractf128_pd(ax, 1));
    __m128d sy = _mm_add_pd(_mm256_castpd256_pd128(ay), _mm256_extractf128_pd(ay, 1));
    o->qx = _mm_cvtsd_f64(sx) + _mm_cvtsd_f64(_mm_unpackhi_pd(sx, sx));
    o->qy = _mm_cvtsd_f64(sy) + _mm_cvtsd_f64(_mm_unpackhi_pd(sy, sy));
    o->nloaded = nl;
}

static inline __attribute__((always_inline, target("avx,popcnt"))) void
spall_ring_avx_body(const spall_ring *r, double x, double y, double c1, double s1,
                    const double *drop, double *Q, spall_ring_sums *o)
{
    const __m256d vc1 = _mm256_set1_pd(c1), vs1 = _mm256_set1_pd(s1), vx = _mm256_set1_pd(x),
                  vy = _mm256_set1_pd(y), vK = _mm256_set1_pd(r->K), zero = _mm256_setzero_pd();
    __m256d ax = zero, ay = zero;
    int nl = 0;
    for (int j = 0; j < r->zpad; j += SPALL_RING_LANES) {
        __m256d cj = _mm256_loadu_pd(r->cj + j), sj = _mm256_loadu_pd(r->sj + j);
        __m256d c = _mm256_sub_pd(_mm256_mul_pd(vc1, cj), _mm256_mul_pd(vs1, sj));
        __m256d s = _mm256_add_pd(_mm256_mul_pd(vs1, cj), _mm256_mul_pd(vc1, sj));
        __m256d d = _mm256_add_pd(_mm256_mul_pd(vx, c), _mm256_mul_pd(vy, s));
        /* the gap u + drop does not depend on the state: off the critical path */
        d = _mm256_sub_pd(d, _mm256_add_pd(_mm256_loadu_pd(r->off + j), _mm256_loadu_pd(drop + j)));
        int mk = _mm256_movemask_pd(_mm256_cmp_pd(d, zero, _CMP_GT_OQ));
        if (!mk) {
            /* no element of these four is loaded: Q = 0, and adding the zero products
             * would not change the sums (x + 0 = x; +0 + -0 = +0): skip the sqrt */
            _mm256_storeu_pd(Q + j, zero);
            continue;
        }
        nl += __builtin_popcount((unsigned)mk);
        d = _mm256_max_pd(d, zero);
        __m256d q = _mm256_mul_pd(_mm256_mul_pd(vK, d), _mm256_sqrt_pd(d));
        _mm256_storeu_pd(Q + j, q);
        ax = _mm256_add_pd(ax, _mm256_mul_pd(q, c));
        ay = _mm256_add_pd(ay, _mm256_mul_pd(q, s));
    }
    spall_ring_avx_sums(ax, ay, nl, o);
}

/* Two states at two times (element 1's azimuth c1a, s1a and c1b, s1b; drops dropa,
 * dropb), or at one (the same azimuth twice: the compiler computes the element angles
 * once): for each, the operations of spall_ring_avx_body in its order, so the same bits
 * as two calls; the two dependency chains interleaved for the out-of-order core. A state
 * with no loaded element in a block where the other has one adds zero products: its sums
 * keep their bits (x + 0 = x, +0 + -0 = +0), as the skip of the one-state body. No
 * element loads are stored. */
static inline __attribute__((always_inline, target("avx,popcnt"))) void
spall_ring_avx_body2t(const spall_ring *r, const int zpad, double xa, double ya, double c1a,
                      double s1a, const double *dropa, double xb, double yb, double c1b,
                      double s1b, const double *dropb, spall_ring_sums *oa, spall_ring_sums *ob)
{
    const __m256d vca = _mm256_set1_pd(c1a), vsa = _mm256_set1_pd(s1a), vcb = _mm256_set1_pd(c1b),
                  vsb = _mm256_set1_pd(s1b), vxa = _mm256_set1_pd(xa), vya = _mm256_set1_pd(ya),
                  vxb = _mm256_set1_pd(xb), vyb = _mm256_set1_pd(yb), vK = _mm256_set1_pd(r->K),
                  zero = _mm256_setzero_pd();
    __m256d axa = zero, aya = zero, axb = zero, ayb = zero;
    int nla = 0, nlb = 0;
    for (int j = 0; j < zpad; j += SPALL_RING_LANES) {
        __m256d cj = _mm256_loadu_pd(r->cj + j), sj = _mm256_loadu_pd(r->sj + j);
        __m256d off = _mm256_loadu_pd(r->off + j);
        __m256d ca = _mm256_sub_pd(_mm256_mul_pd(vca, cj), _mm256_mul_pd(vsa, sj));
        __m256d sa = _mm256_add_pd(_mm256_mul_pd(vsa, cj), _mm256_mul_pd(vca, sj));
        __m256d cb = _mm256_sub_pd(_mm256_mul_pd(vcb, cj), _mm256_mul_pd(vsb, sj));
        __m256d sb = _mm256_add_pd(_mm256_mul_pd(vsb, cj), _mm256_mul_pd(vcb, sj));
        __m256d da = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(vxa, ca), _mm256_mul_pd(vya, sa)),
                                   _mm256_add_pd(off, _mm256_loadu_pd(dropa + j)));
        __m256d db = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(vxb, cb), _mm256_mul_pd(vyb, sb)),
                                   _mm256_add_pd(off, _mm256_loadu_pd(dropb + j)));
        int mka = _mm256_movemask_pd(_mm256_cmp_pd(da, zero, _CMP_GT_OQ));
        int mkb = _mm256_movemask_pd(_mm256_cmp_pd(db, zero, _CMP_GT_OQ));
        if (!(mka | mkb)) continue;
        nla += __builtin_popcount((unsigned)mka);
        nlb += __builtin_popcount((unsigned)mkb);
        da = _mm256_max_pd(da, zero);
        db = _mm256_max_pd(db, zero);
        __m256d qa = _mm256_mul_pd(_mm256_mul_pd(vK, da), _mm256_sqrt_pd(da));
        __m256d qb = _mm256_mul_pd(_mm256_mul_pd(vK, db), _mm256_sqrt_pd(db));
        axa = _mm256_add_pd(axa, _mm256_mul_pd(qa, ca));
        aya = _mm256_add_pd(aya, _mm256_mul_pd(qa, sa));
        axb = _mm256_add_pd(axb, _mm256_mul_pd(qb, cb));
        ayb = _mm256_add_pd(ayb, _mm256_mul_pd(qb, sb));
    }
    spall_ring_avx_sums(axa, aya, nla, oa);
    spall_ring_avx_sums(axb, ayb, nlb, ob);
}

#endif
#endif
