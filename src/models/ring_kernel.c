/* spall: the element-loop kernel of ring models: portable scalar, SSE2 and AVX
 * implementations with one summation order (see src/models/ring_kernel_impl.h).
 * Sources: seed 000 eqs. 9-13 (contact deflection and Hertz force), delta^1.5
 * computed as delta sqrt(delta), and the force sums of Zhao et al. 2019 / Rafsanjani et al. 2009. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "models/ring_kernel_impl.h"
#include "models/ring_kernel_avx_impl.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#define SPALL_RING_SSE2 1
#endif
#if defined(__GNUC__) && defined(__x86_64__) && !defined(SPALL_RING_NO_AVX)
#include <immintrin.h>
#define SPALL_RING_AVX 1
#endif

#ifdef SPALL_RING_AVX
static int have_avx(void);
#endif

spall_status spall_ring_init(spall_ring *r, int z, double K, double n, double u)
{
    if (!r) return SPALL_ERROR(SPALL_EINVAL, "ring kernel: NULL ring");
    if (z < 3 || z > SPALL_RING_MAX)
        return SPALL_ERROR(SPALL_ERANGE, "ring kernel: %d elements, valid 3..%d", z,
                           SPALL_RING_MAX);
    memset(r, 0, sizeof *r);
    r->z = z;
    r->zpad = (z + SPALL_RING_LANES - 1) / SPALL_RING_LANES * SPALL_RING_LANES;
    r->K = K;
    r->n = n;
#ifdef SPALL_RING_AVX
    /* the AVX helpers (window fill) follow the kernel choice: SPALL_KERNEL=scalar|sse2
     * forces the portable ones too */
    const char *forced = getenv("SPALL_KERNEL");
    r->avx = have_avx() && (!forced || strcmp(forced, "avx") == 0 ||
                            !spall_ring_kernel_find(forced));
#endif
    for (int j = 0; j < r->zpad; j++) {
        if (j < z) {
            double a = 2.0 * M_PI * j / z;
            r->cj[j] = cos(a);
            r->sj[j] = sin(a);
            r->off[j] = u;
            r->stepj[j] = (2.0 * M_PI / z) * j;
        } else {
            r->cj[j] = r->sj[j] = 0.0;
            r->off[j] = INFINITY; /* delta = -inf: a padding element is never loaded */
        }
    }
    return SPALL_OK;
}

/* All the constant-drop windows at once: out[j] = sum_k (|wrap(a1[k] + stepj[j])| <=
 * half[k] ? drop[k] : 0), the sum started from 0.0 and taken in the order of k (the
 * per-element window test of spall_dwin_drop, bit for bit). Portable loop, and an AVX one
 * chosen at run time whose masked corrections (a - 0 = a, acc + 0 = acc) give the same
 * bits. */
static void window_fill_c(const spall_ring *r, size_t n, const double *a1, const double *half,
                          const double *drop, double *out)
{
    for (int j = 0; j < r->zpad; j++) {
        double acc = 0.0;
        for (size_t k = 0; k < n; k++)
            acc += fabs(spall_ring_element_angle(r, a1[k], j)) <= half[k] ? drop[k] : 0.0;
        out[j] = acc;
    }
}

#ifdef SPALL_RING_AVX
__attribute__((target("avx"))) static void window_fill_avx(const spall_ring *r, size_t n,
                                                           const double *a1, const double *half,
                                                           const double *drop, double *out)
{
    const __m256d pi = _mm256_set1_pd(M_PI), mpi = _mm256_set1_pd(-M_PI),
                  twopi = _mm256_set1_pd(2.0 * M_PI),
                  absmask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    for (int j = 0; j < r->zpad; j += 4) {
        const __m256d sj = _mm256_loadu_pd(r->stepj + j);
        __m256d acc = _mm256_setzero_pd();
        for (size_t k = 0; k < n; k++) {
            __m256d a = _mm256_add_pd(_mm256_set1_pd(a1[k]), sj);
            a = _mm256_sub_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, pi, _CMP_GT_OQ), twopi));
            a = _mm256_add_pd(a, _mm256_and_pd(_mm256_cmp_pd(a, mpi, _CMP_LT_OQ), twopi));
            __m256d in = _mm256_cmp_pd(_mm256_and_pd(a, absmask), _mm256_set1_pd(half[k]), _CMP_LE_OQ);
            acc = _mm256_add_pd(acc, _mm256_and_pd(in, _mm256_set1_pd(drop[k])));
        }
        _mm256_storeu_pd(out + j, acc);
    }
}
#endif

void spall_ring_window_fill(const spall_ring *r, size_t n, const double *a1, const double *half,
                            const double *drop, double *out)
{
#ifdef SPALL_RING_AVX
    if (r->avx) {
        window_fill_avx(r, n, a1, half, drop, out);
        return;
    }
#endif
    window_fill_c(r, n, a1, half, drop, out);
}

/* Portable kernel: four lane accumulators (lane = j mod 4), combined as
 * (l0 + l2) + (l1 + l3). `d > 0 ? d : 0` is what MAXPD(d, 0) computes, NaN included. */
static void kernel_scalar(const spall_ring *r, double x, double y, double c1, double s1,
                          const double *drop, double *Q, spall_ring_sums *o)
{
    double ax[SPALL_RING_LANES] = {0.0, 0.0, 0.0, 0.0}, ay[SPALL_RING_LANES] = {0.0, 0.0, 0.0, 0.0};
    int nl = 0;
    const double K = r->K;
    for (int j0 = 0; j0 < r->zpad; j0 += SPALL_RING_LANES) {
        for (int l = 0; l < SPALL_RING_LANES; l++) {
            const int j = j0 + l;
            const double c = c1 * r->cj[j] - s1 * r->sj[j];
            const double s = s1 * r->cj[j] + c1 * r->sj[j];
            double d = (x * c + y * s) - (r->off[j] + drop[j]);
            nl += d > 0.0;
            d = d > 0.0 ? d : 0.0;
            const double q = K * d * sqrt(d);
            Q[j] = q;
            ax[l] += q * c;
            ay[l] += q * s;
        }
    }
    o->qx = (ax[0] + ax[2]) + (ax[1] + ax[3]);
    o->qy = (ay[0] + ay[2]) + (ay[1] + ay[3]);
    o->nloaded = nl;
}

/* Any exponent: K pow(max(delta, 0), n), same order as kernel_scalar. */
void spall_ring_kernel_pow(const spall_ring *r, double x, double y, double c1, double s1,
                           const double *drop, double *Q, spall_ring_sums *o)
{
    double ax[SPALL_RING_LANES] = {0.0, 0.0, 0.0, 0.0}, ay[SPALL_RING_LANES] = {0.0, 0.0, 0.0, 0.0};
    int nl = 0;
    for (int j0 = 0; j0 < r->zpad; j0 += SPALL_RING_LANES) {
        for (int l = 0; l < SPALL_RING_LANES; l++) {
            const int j = j0 + l;
            const double c = c1 * r->cj[j] - s1 * r->sj[j];
            const double s = s1 * r->cj[j] + c1 * r->sj[j];
            double d = (x * c + y * s) - (r->off[j] + drop[j]);
            double q = 0.0;
            if (d > 0.0) {
                nl++;
                q = r->K * pow(d, r->n);
            }
            Q[j] = q;
            ax[l] += q * c;
            ay[l] += q * s;
        }
    }
    o->qx = (ax[0] + ax[2]) + (ax[1] + ax[3]);
    o->qy = (ay[0] + ay[2]) + (ay[1] + ay[3]);
    o->nloaded = nl;
}

static int always(void)
{
    return 1;
}

#ifdef SPALL_RING_SSE2
/* Two elements per register; accumulator A holds lanes (0, 1), B lanes (2, 3). */
#define SSE2_BODY(J, ACX, ACY)                                                                     \
    do {                                                                                           \
        __m128d cj = _mm_loadu_pd(r->cj + (J)), sj = _mm_loadu_pd(r->sj + (J));                    \
        __m128d c = _mm_sub_pd(_mm_mul_pd(vc1, cj), _mm_mul_pd(vs1, sj));                          \
        __m128d s = _mm_add_pd(_mm_mul_pd(vs1, cj), _mm_mul_pd(vc1, sj));                          \
        __m128d d = _mm_add_pd(_mm_mul_pd(vx, c), _mm_mul_pd(vy, s));                              \
        d = _mm_sub_pd(d, _mm_add_pd(_mm_loadu_pd(r->off + (J)), _mm_loadu_pd(drop + (J))));     \
        int mk = _mm_movemask_pd(_mm_cmpgt_pd(d, zero));                                           \
        nl += (mk & 1) + (mk >> 1);                                                                \
        d = _mm_max_pd(d, zero);                                                                   \
        __m128d q = _mm_mul_pd(_mm_mul_pd(vK, d), _mm_sqrt_pd(d));                                 \
        _mm_storeu_pd(Q + (J), q);                                                                 \
        ACX = _mm_add_pd(ACX, _mm_mul_pd(q, c));                                                   \
        ACY = _mm_add_pd(ACY, _mm_mul_pd(q, s));                                                   \
    } while (0)

static void kernel_sse2(const spall_ring *r, double x, double y, double c1, double s1,
                        const double *drop, double *Q, spall_ring_sums *o)
{
    const __m128d vc1 = _mm_set1_pd(c1), vs1 = _mm_set1_pd(s1), vx = _mm_set1_pd(x),
                  vy = _mm_set1_pd(y), vK = _mm_set1_pd(r->K), zero = _mm_setzero_pd();
    __m128d axa = zero, axb = zero, aya = zero, ayb = zero;
    int nl = 0;
    for (int j = 0; j < r->zpad; j += SPALL_RING_LANES) {
        SSE2_BODY(j, axa, aya);
        SSE2_BODY(j + 2, axb, ayb);
    }
    /* (l0 + l2, l1 + l3), then the two halves */
    __m128d sx = _mm_add_pd(axa, axb), sy = _mm_add_pd(aya, ayb);
    o->qx = _mm_cvtsd_f64(sx) + _mm_cvtsd_f64(_mm_unpackhi_pd(sx, sx));
    o->qy = _mm_cvtsd_f64(sy) + _mm_cvtsd_f64(_mm_unpackhi_pd(sy, sy));
    o->nloaded = nl;
}
#undef SSE2_BODY
#endif

#ifdef SPALL_RING_AVX
/* Four elements per register (src/models/ring_kernel_avx_impl.h, also inlined into the
 * fused RK4 kernel of rotor2dof). Chosen at run time only when the CPU (and OS) support
 * AVX. */
__attribute__((target("avx,popcnt"))) static void kernel_avx(const spall_ring *r, double x,
                                                             double y, double c1, double s1,
                                                             const double *drop, double *Q,
                                                             spall_ring_sums *o)
{
    spall_ring_avx_body(r, x, y, c1, s1, drop, Q, o);
}

static int have_avx(void)
{
    return __builtin_cpu_supports("avx") && __builtin_cpu_supports("popcnt") ? 1 : 0;
}
#endif

/* The registry, fastest last. */
static const spall_ring_kernel kernels[] = {
    {"scalar", "portable C, four lane accumulators", kernel_scalar, always},
#ifdef SPALL_RING_SSE2
    {"sse2", "SSE2 intrinsics, 2 elements per instruction", kernel_sse2, always},
#endif
#ifdef SPALL_RING_AVX
    {"avx", "AVX intrinsics (run-time dispatch), 4 elements per instruction", kernel_avx, have_avx},
#endif
};

size_t spall_ring_kernel_count(void)
{
    return sizeof kernels / sizeof kernels[0];
}

const spall_ring_kernel *spall_ring_kernel_get(size_t i)
{
    return i < spall_ring_kernel_count() ? &kernels[i] : NULL;
}

const spall_ring_kernel *spall_ring_kernel_find(const char *name)
{
    for (size_t i = 0; name && i < spall_ring_kernel_count(); i++)
        if (strcmp(kernels[i].name, name) == 0) return kernels[i].available() ? &kernels[i] : NULL;
    return NULL;
}

const char *spall_ring_kernel_chosen(const spall_ring *r)
{
    if (r->n != 1.5) return "pow";
    /* SPALL_KERNEL=scalar|sse2|avx forces one implementation (benchmarks, and running the
     * test suite on the portable path; they give the same bits, test_ring_kernel and
     * test_rotor2dof_fast check it): an environment switch, recorded in summary.json as
     * solver.kernel_used. An unknown or unavailable name is ignored. */
    const spall_ring_kernel *forced = spall_ring_kernel_find(getenv("SPALL_KERNEL"));
    if (forced) return forced->name;
    for (size_t i = spall_ring_kernel_count(); i-- > 0;)
        if (kernels[i].available()) return kernels[i].name;
    return "scalar";
}

spall_ring_kernel_fn spall_ring_kernel_choose(const spall_ring *r)
{
    const char *name = spall_ring_kernel_chosen(r);
    if (!strcmp(name, "pow")) return spall_ring_kernel_pow;
    const spall_ring_kernel *k = spall_ring_kernel_find(name);
    return k ? k->fn : kernel_scalar;
}
