/* spall: spectral kurtosis by Antoni's fast kurtogram.
 *
 * Source: J. Antoni, "Fast computation of the kurtogram for the detection of transient
 * faults", MSSP 21 (2007) 108-124, sec. 3 and his reference MATLAB code Fast_kurtogram.m
 * (functions K_wpQ, DBFB, TBFB, kurt with option 'kurt2'), reproduced here breadth-first:
 *
 * - h  = fir1(16, 0.4) .* exp(i pi n / 4): quasi-analytic low-pass, band [0, fs/4];
 *   g(n) = h(15 - n) (-1)^(n+1), n = 0..15: its high-pass mirror, band [fs/4, fs/2];
 * - h1 = fir1(24, 0.4 * 2/3) .* exp(i pi n / 6), h2 = h1 .* exp(i 2 pi n / 6),
 *   h3 = h1 .* exp(i 2 pi n / 3): the three filters of the 1/3 bank, bands of fs/6;
 * - DBFB: filter by h and g, keep samples 1, 3, 5, ... (decimate by 2), multiply the
 *   high branch by (-1)^m so that its band starts at 0 again;
 * - TBFB: filter by h1, h2, h3, keep samples 2, 5, 8, ... (decimate by 3);
 * - kurtosis of each band output after dropping the first 16 (filter transient) samples:
 *   K = E|y - Ey|^4 / (E|y - Ey|^2)^2 - 2 for complex y, - 3 for the real input (level 0).
 * Rows: level 0 (the record), levels 1..L (2^k bands of fs/2^(k+1)) and between them
 * levels k + log2(3) (k = 0..L-2; 3 2^k bands of fs/(3 2^(k+1))), TBFB of the level-k bands.
 * Cost is O(n L (17 + 25)) complex multiply-adds: every level holds n samples in total. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

#define KG_NH 17   /* length of h  (fir1 order 16) */
#define KG_NG 16   /* length of g                  */
#define KG_N3 25   /* length of h1 (fir1 order 24) */
#define KG_SKIP 16 /* samples dropped: length(h) - 1 */

typedef struct kcplx {
    double re, im;
} kcplx;

/* A bank filter f[j] = C r[j] e^(i w j), j < nf: real taps r, a modulation w = 2 pi q / P
 * (P = 8 or 12) and a constant factor C. tab[t] = e^(i w t), t < P. */
#define KG_PMAX 12
typedef struct kfilter {
    int nf, P;
    double r[KG_N3];
    kcplx C, tab[KG_PMAX];
} kfilter;

struct spall_kurtogram {
    size_t n;
    int nlevel;
    kcplx h[KG_NH], g[KG_NG], h3[3][KG_N3];
    kfilter fh, fg, f3[3];
    kcplx *cur, *nxt, *scratch, *demod; /* [n], [n], [3 (n/3 + 1)], [n] */
    size_t *len_cur, *len_nxt;  /* [2^L] lengths of the nodes of a level */
    spall_kurtogram_map map;
};

/* MATLAB fir1(order, wn) low-pass: Hamming-windowed sinc scaled to unit DC gain. */
static void fir1_lowpass(int order, double wn, double *b)
{
    double s = 0.0;
    for (int i = 0; i <= order; i++) {
        double t = (double)i - 0.5 * (double)order;
        double sinc = (t == 0.0) ? wn : sin(SPALL_PI * wn * t) / (SPALL_PI * t);
        double w = 0.54 - 0.46 * cos(2.0 * SPALL_PI * (double)i / (double)order);
        b[i] = sinc * w;
        s += b[i];
    }
    for (int i = 0; i <= order; i++)
        b[i] /= s;
}

static void kfilter_set(kfilter *f, const double *r, int nf, int q, int P, double cphase)
{
    f->nf = nf;
    f->P = P;
    memcpy(f->r, r, (size_t)nf * sizeof *r);
    f->C.re = cos(cphase);
    f->C.im = sin(cphase);
    for (int t = 0; t < P; t++) {
        double ph = 2.0 * SPALL_PI * (double)(q * t % P) / (double)P;
        f->tab[t].re = cos(ph);
        f->tab[t].im = sin(ph);
    }
}

static void make_filters(spall_kurtogram *k)
{
    double lp[KG_N3], rg[KG_NG];
    fir1_lowpass(KG_NH - 1, 0.4, lp);
    /* h = lp e^(i pi j / 4); g(j) = (-1)^(j+1) h(15 - j) = e^(i 19 pi / 4) lp(15 - j) e^(i 3 pi j / 4) */
    kfilter_set(&k->fh, lp, KG_NH, 1, 8, 0.0);
    for (int i = 0; i < KG_NG; i++) rg[i] = lp[KG_NG - 1 - i];
    kfilter_set(&k->fg, rg, KG_NG, 3, 8, 19.0 * SPALL_PI / 4.0);
    for (int i = 0; i < KG_NH; i++) {
        double ph = SPALL_PI * (double)i * 0.25;
        k->h[i].re = lp[i] * cos(ph);
        k->h[i].im = lp[i] * sin(ph);
    }
    for (int i = 0; i < KG_NG; i++) {
        double sg = ((i + 1) % 2) ? -1.0 : 1.0;
        k->g[i].re = sg * k->h[KG_NG - 1 - i].re;
        k->g[i].im = sg * k->h[KG_NG - 1 - i].im;
    }
    fir1_lowpass(KG_N3 - 1, 0.4 * 2.0 / 3.0, lp);
    /* h_b = lp e^(i 2 pi j (1 + 2 b) / 12) */
    for (int b = 0; b < 3; b++) kfilter_set(&k->f3[b], lp, KG_N3, 1 + 2 * b, 12, 0.0);
    for (int i = 0; i < KG_N3; i++) {
        for (int b = 0; b < 3; b++) {
            /* h1: shift 1/12 cycle/sample; h2 adds 1/6, h3 adds 1/3 */
            double ph = 2.0 * SPALL_PI * (double)i * (0.25 / 3.0 + (double)b / 6.0);
            k->h3[b][i].re = lp[i] * cos(ph);
            k->h3[b][i].im = lp[i] * sin(ph);
        }
    }
}

void spall_kurtogram_map_clear(spall_kurtogram_map *m)
{
    if (!m) return;
    free(m->level);
    free(m->bw);
    free(m->nbands);
    free(m->offset);
    free(m->kurt);
    memset(m, 0, sizeof *m);
}

void spall_kurtogram_free(spall_kurtogram *k)
{
    if (!k) return;
    free(k->cur);
    free(k->nxt);
    free(k->scratch);
    free(k->demod);
    free(k->len_cur);
    free(k->len_nxt);
    spall_kurtogram_map_clear(&k->map);
    free(k);
}

static spall_status map_alloc(spall_kurtogram_map *m, int L)
{
    m->nlevel = L;
    m->nrows = 2 * L;
    m->level = calloc((size_t)m->nrows, sizeof *m->level);
    m->bw = calloc((size_t)m->nrows, sizeof *m->bw);
    m->nbands = calloc((size_t)m->nrows, sizeof *m->nbands);
    m->offset = calloc((size_t)m->nrows, sizeof *m->offset);
    if (!m->level || !m->bw || !m->nbands || !m->offset) return SPALL_ENOMEM;
    size_t off = 0;
    for (int r = 0; r < m->nrows; r++) {
        double lev;
        size_t nb;
        if (r == 0) {
            lev = 0.0;
            nb = 1;
        } else if (r % 2 == 1) { /* integer level (r+1)/2 */
            int kk = (r + 1) / 2;
            lev = (double)kk;
            nb = (size_t)1 << kk;
        } else { /* quasi level of depth r/2 - 1 */
            int kk = r / 2 - 1;
            lev = (double)kk + log2(3.0);
            nb = (size_t)3 << kk;
        }
        m->level[r] = lev;
        m->nbands[r] = nb;
        m->offset[r] = off;
        off += nb;
    }
    m->nkurt = off;
    m->kurt = calloc(off, sizeof *m->kurt);
    return m->kurt ? SPALL_OK : SPALL_ENOMEM;
}

/* Largest |C r[j] e^(i w j) - f[j]| of a factored filter against its complex taps. */
static double kfilter_dev(const kfilter *f, const kcplx *taps)
{
    double dev = 0.0;
    for (int j = 0; j < f->nf; j++) {
        kcplx e = f->tab[j % f->P];
        double re = f->r[j] * (f->C.re * e.re - f->C.im * e.im), im = f->r[j] * (f->C.re * e.im + f->C.im * e.re);
        dev = fmax(dev, hypot(re - taps[j].re, im - taps[j].im));
    }
    return dev;
}

spall_status spall_kurtogram_create(size_t n, int nlevel, spall_kurtogram **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "out is NULL");
    *out = NULL;
    if (nlevel < 1 || nlevel > 20)
        return SPALL_ERROR(SPALL_ERANGE, "kurtogram nlevel = %d: need 1..20", nlevel);
    if (n / ((size_t)1 << nlevel) < 64)
        return SPALL_ERROR(SPALL_ERANGE,
                           "kurtogram of n = %zu samples to level %d: need n >= 64 * 2^%d = %zu", n,
                           nlevel, nlevel, (size_t)64 << nlevel);
    spall_kurtogram *k = calloc(1, sizeof *k);
    if (!k) return SPALL_ERROR(SPALL_ENOMEM, "kurtogram workspace of n = %zu", n);
    k->n = n;
    k->nlevel = nlevel;
    size_t nodes = (size_t)1 << nlevel;
    k->cur = malloc(n * sizeof *k->cur);
    k->nxt = malloc(n * sizeof *k->nxt);
    k->scratch = malloc(3 * (n / 3 + 1) * sizeof *k->scratch);
    k->demod = malloc(n * sizeof *k->demod);
    k->len_cur = calloc(nodes, sizeof *k->len_cur);
    k->len_nxt = calloc(nodes, sizeof *k->len_nxt);
    if (!k->cur || !k->nxt || !k->scratch || !k->demod || !k->len_cur || !k->len_nxt ||
        map_alloc(&k->map, nlevel) != SPALL_OK) {
        spall_kurtogram_free(k);
        return SPALL_ERROR(SPALL_ENOMEM, "kurtogram workspace of n = %zu", n);
    }
    make_filters(k);
    double dev = fmax(kfilter_dev(&k->fh, k->h), kfilter_dev(&k->fg, k->g));
    for (int b = 0; b < 3; b++) dev = fmax(dev, kfilter_dev(&k->f3[b], k->h3[b]));
    if (!(dev < 1e-14)) { /* the factored taps are the bank's taps, to round-off (taps <= 0.4) */
        spall_kurtogram_free(k);
        return SPALL_ERROR(SPALL_EINTERNAL, "kurtogram filters: factored taps differ by %g", dev);
    }
    *out = k;
    return SPALL_OK;
}

const spall_kurtogram_map *spall_kurtogram_get_map(const spall_kurtogram *k)
{
    return k ? &k->map : NULL;
}

/* Antoni's 'kurt2': excess kurtosis of y[skip..n-1] about its mean; 0 for a null signal. */
static double kurt_complex(const kcplx *y, size_t n, size_t skip, double excess)
{
    if (n <= skip + 1) return 0.0;
    size_t m = n - skip;
    double mr = 0.0, mi = 0.0;
    for (size_t i = skip; i < n; i++) {
        mr += y[i].re;
        mi += y[i].im;
    }
    mr /= (double)m;
    mi /= (double)m;
    double e2 = 0.0, e4 = 0.0;
    for (size_t i = skip; i < n; i++) {
        double a = y[i].re - mr, b = y[i].im - mi, p = a * a + b * b;
        e2 += p;
        e4 += p * p;
    }
    e2 /= (double)m;
    e4 /= (double)m;
    if (!(e2 > 2.220446049250313e-16)) return 0.0;
    return e4 / (e2 * e2) - excess;
}

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define KG_AVX 1
/* The tap sums of fir_decimate for outputs m0 .. m1-1 (all with c >= nf - 1), eight at a
 * time: two outputs (re, im, re, im) per 256-bit register, each output's products and sums
 * in the order of the scalar loop (no fused multiply-add), so the results are the same bits.
 * Returns the first output not done. */
__attribute__((target("avx"))) static size_t taps_avx(const kcplx *u, const double *r, int nf, int D,
                                                        size_t m0, size_t m1, kcplx *y)
{
    size_t m = m0;
    const ptrdiff_t step = 2 * D; /* doubles between consecutive outputs' windows */
    for (; m + 8 <= m1; m += 8) {
        const double *p = (const double *)(u + (D * m + (size_t)D - 1));
        __m256d a0 = _mm256_setzero_pd(), a1 = _mm256_setzero_pd(), a2 = _mm256_setzero_pd(),
                a3 = _mm256_setzero_pd();
        for (int j = 0; j < nf; j++) {
            const double *q = p - 2 * j;
            __m256d rj = _mm256_broadcast_sd(r + j);
            __m256d v0 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(q)), _mm_loadu_pd(q + step), 1);
            __m256d v1 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(q + 2 * step)),
                                              _mm_loadu_pd(q + 3 * step), 1);
            __m256d v2 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(q + 4 * step)),
                                              _mm_loadu_pd(q + 5 * step), 1);
            __m256d v3 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(q + 6 * step)),
                                              _mm_loadu_pd(q + 7 * step), 1);
            a0 = _mm256_add_pd(a0, _mm256_mul_pd(rj, v0));
            a1 = _mm256_add_pd(a1, _mm256_mul_pd(rj, v1));
            a2 = _mm256_add_pd(a2, _mm256_mul_pd(rj, v2));
            a3 = _mm256_add_pd(a3, _mm256_mul_pd(rj, v3));
        }
        _mm256_storeu_pd((double *)(y + m), a0);
        _mm256_storeu_pd((double *)(y + m + 2), a1);
        _mm256_storeu_pd((double *)(y + m + 4), a2);
        _mm256_storeu_pd((double *)(y + m + 6), a3);
    }
    return m;
}

/* SPALL_KURTOGRAM_SCALAR set: the scalar loop (tests compare the two paths) */
static int kg_have_avx(void)
{
    static int have = -1; /* benign race: every thread computes the same value */
    if (have < 0) have = __builtin_cpu_supports("avx") ? 1 : 0;
    return have && !getenv("SPALL_KURTOGRAM_SCALAR");
}
#endif

/* y[m] = sum_j f[j] x[D m + D - 1 - j], m = 0 .. nout-1 (MATLAB filter + keep D:D:N), only
 * the kept outputs computed. With f[j] = C r[j] e^(i w j) and c = D m + D - 1:
 * y[m] = C e^(i w c) sum_j r[j] u[c - j], u[t] = e^(-i w t) x[t] (u in the scratch u[N]):
 * real taps on the demodulated record, 2 multiply-adds a tap instead of 4. */
static void fir_decimate(const kcplx *x, size_t N, const kfilter *f, int D, kcplx *y, size_t nout,
                         kcplx *u)
{
    const int P = f->P, nf = f->nf;
    size_t nu = (size_t)D * nout < N ? (size_t)D * nout : N; /* c <= D nout - 1 */
    for (size_t t = 0, ph = 0; t < nu; t++) {
        kcplx e = f->tab[ph];
        u[t].re = x[t].re * e.re + x[t].im * e.im;
        u[t].im = x[t].im * e.re - x[t].re * e.im;
        if (++ph == (size_t)P) ph = 0;
    }
    const double *r = f->r;
    size_t m = 0;
    for (; m < nout; m++) { /* the start: fewer than nf samples before c */
        size_t c = D * m + (size_t)D - 1;
        if (c + 1 >= (size_t)nf) break;
        double re = 0.0, im = 0.0;
        for (size_t j = 0; j <= c; j++) {
            re += r[j] * u[c - j].re;
            im += r[j] * u[c - j].im;
        }
        y[m].re = re;
        y[m].im = im;
    }
#ifdef KG_AVX
    if (kg_have_avx()) m = taps_avx(u, r, nf, D, m, nout, y);
#endif
    for (; m < nout; m++) {
        const kcplx *uc = u + (D * m + (size_t)D - 1);
        double re = 0.0, im = 0.0;
        for (int j = 0; j < nf; j++) {
            re += r[j] * uc[-j].re;
            im += r[j] * uc[-j].im;
        }
        y[m].re = re;
        y[m].im = im;
    }
    /* y[m] *= C e^(i w c), c = D m + D - 1 (its residue mod P stepped, not divided) */
    size_t ph = (size_t)(D - 1) % (size_t)P; /* D <= P: one subtraction wraps it */
    for (m = 0; m < nout; m++) {
        kcplx e = f->tab[ph], g;
        ph += (size_t)D;
        if (ph >= (size_t)P) ph -= (size_t)P;
        g.re = f->C.re * e.re - f->C.im * e.im;
        g.im = f->C.re * e.im + f->C.im * e.re;
        double re = y[m].re, im = y[m].im;
        y[m].re = re * g.re - im * g.im;
        y[m].im = re * g.im + im * g.re;
    }
}

/* TBFB, the three bands at once: y_b[m] = sum_j h_b[j] x[c - j], c = 3 m + 2, with
 * h_b[j] = lp[j] e^(i w0 j) e^(i pi b j / 3), w0 = pi / 6. Splitting j = 6 q + s (the band
 * modulation e^(i pi b s / 3) depends on s only):
 * y_b[m] = e^(i w0 c) sum_s W^(b s) A_s, W = e^(i pi / 3), A_s = sum_q lp[6q+s] u[c-6q-s],
 * u[t] = e^(-i w0 t) x[t]: the 25 taps once for the three bands (six partial sums), then a
 * six-term sum per band (W^3 = -1). */
/* The three bands of one output from its six partial sums, times e = e^(i w0 c):
 * b = 0: sum A_s; b = 1: (A0 - A3) + W (A1 - A4) + W^2 (A2 - A5);
 * b = 2: (A0 + A3) + W^2 (A1 + A4) + W^4 (A2 + A5); W = 1/2 + i h, W^2 = -1/2 + i h,
 * W^4 = -1/2 - i h */
static inline void tbfb_bands(const double *ar, const double *ai, kcplx e, kcplx *y0, kcplx *y1, kcplx *y2)
{
    const double h = 0.86602540378443864676; /* sqrt(3) / 2 */
    double d1r = ar[1] - ar[4], d1i = ai[1] - ai[4], d2r = ar[2] - ar[5], d2i = ai[2] - ai[5];
    double s1r = ar[1] + ar[4], s1i = ai[1] + ai[4], s2r = ar[2] + ar[5], s2i = ai[2] + ai[5];
    double b0r = ar[0] + ar[3] + s1r + s2r, b0i = ai[0] + ai[3] + s1i + s2i;
    double b1r = (ar[0] - ar[3]) + (0.5 * d1r - h * d1i) + (-0.5 * d2r - h * d2i);
    double b1i = (ai[0] - ai[3]) + (0.5 * d1i + h * d1r) + (-0.5 * d2i + h * d2r);
    double b2r = (ar[0] + ar[3]) + (-0.5 * s1r - h * s1i) + (-0.5 * s2r + h * s2i);
    double b2i = (ai[0] + ai[3]) + (-0.5 * s1i + h * s1r) + (-0.5 * s2i - h * s2r);
    y0->re = b0r * e.re - b0i * e.im;
    y0->im = b0r * e.im + b0i * e.re;
    y1->re = b1r * e.re - b1i * e.im;
    y1->im = b1r * e.im + b1i * e.re;
    y2->re = b2r * e.re - b2i * e.im;
    y2->im = b2r * e.im + b2i * e.re;
}

#ifdef KG_AVX
/* The six partial sums of the outputs at c and c + 3 (both with c >= nf - 1), the two to a
 * 256-bit register, each in the scalar order (the same bits). */
__attribute__((target("avx"))) static void tbfb_taps_avx(const kcplx *u, const double *r, int nf, size_t c,
                                                           double ar[2][6], double ai[2][6])
{
    const double *p = (const double *)(u + c);
#define KG_V(j) _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p - 2 * (j))), _mm_loadu_pd(p - 2 * (j) + 6), 1)
#define KG_T(acc, j) acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_broadcast_sd(r + (j)), KG_V(j)))
    __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0;
    int j = 0;
    for (; j + 5 < nf; j += 6) {
        KG_T(a0, j);
        KG_T(a1, j + 1);
        KG_T(a2, j + 2);
        KG_T(a3, j + 3);
        KG_T(a4, j + 4);
        KG_T(a5, j + 5);
    }
    if (j < nf) KG_T(a0, j);
    if (j + 1 < nf) KG_T(a1, j + 1);
    if (j + 2 < nf) KG_T(a2, j + 2);
    if (j + 3 < nf) KG_T(a3, j + 3);
    if (j + 4 < nf) KG_T(a4, j + 4);
#undef KG_T
#undef KG_V
    __m256d a[6] = {a0, a1, a2, a3, a4, a5};
    for (int q = 0; q < 6; q++) {
        double t[4];
        _mm256_storeu_pd(t, a[q]);
        ar[0][q] = t[0];
        ai[0][q] = t[1];
        ar[1][q] = t[2];
        ai[1][q] = t[3];
    }
}
#endif

static void tbfb(const kcplx *x, size_t N, const kfilter *f, kcplx *y0, kcplx *y1, kcplx *y2,
                 size_t nout, kcplx *u)
{
    const int nf = f->nf;
    size_t nu = 3 * nout < N ? 3 * nout : N;
    for (size_t t = 0, ph = 0; t < nu; t++) {
        kcplx e = f->tab[ph];
        u[t].re = x[t].re * e.re + x[t].im * e.im;
        u[t].im = x[t].im * e.re - x[t].re * e.im;
        if (++ph == (size_t)f->P) ph = 0;
    }
    const double *r = f->r;
    size_t ph = 2; /* c mod 12 */
    size_t m = 0;
#ifdef KG_AVX
    int avx = kg_have_avx();
#endif
    while (m < nout) {
        size_t c = 3 * m + 2;
        double ar[2][6] = {{0.0}}, ai[2][6] = {{0.0}};
        int nm = 1;
#ifdef KG_AVX
        if (avx && c + 1 >= (size_t)nf && m + 1 < nout) {
            tbfb_taps_avx(u, r, nf, c, ar, ai);
            nm = 2;
        } else
#endif
        if (c + 1 >= (size_t)nf) {
            const kcplx *uc = u + c;
            int j = 0;
            for (; j + 5 < nf; j += 6)
                for (int q = 0; q < 6; q++) {
                    ar[0][q] += r[j + q] * uc[-j - q].re;
                    ai[0][q] += r[j + q] * uc[-j - q].im;
                }
            for (int q = 0; j + q < nf; q++) {
                ar[0][q] += r[j + q] * uc[-j - q].re;
                ai[0][q] += r[j + q] * uc[-j - q].im;
            }
        } else {
            for (size_t j = 0; j <= c; j++) {
                ar[0][j % 6] += r[j] * u[c - j].re;
                ai[0][j % 6] += r[j] * u[c - j].im;
            }
        }
        for (int k = 0; k < nm; k++, m++) {
            tbfb_bands(ar[k], ai[k], f->tab[ph], y0 + m, y1 + m, y2 + m);
            ph += 3;
            if (ph >= 12) ph -= 12;
        }
    }
}

/* Steps: copy x into the complex buffer (level 0, kurtosis - 3); for depth 0..L-1 and every
 * node of the depth: TBFB (depth <= L-2) into the quasi row, DBFB into the next depth's
 * nodes and their row; swap buffers. Then pick the maximum over admissible bands. */
spall_status spall_kurtogram_compute(spall_kurtogram *k, const double *x, double fs, double min_bw,
                                     spall_kurtogram_pick *pick)
{
    if (!k || !x)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (k %p, x %p)", (void *)k, (const void *)x);
    if (!(fs > 0.0)) return SPALL_ERROR(SPALL_EINVAL, "fs = %g Hz: must be > 0", fs);
    spall_kurtogram_map *m = &k->map;
    int L = k->nlevel;
    size_t n = k->n;
    for (size_t i = 0; i < n; i++) {
        k->cur[i].re = x[i];
        k->cur[i].im = 0.0;
    }
    for (int r = 0; r < m->nrows; r++)
        m->bw[r] = fs / pow(2.0, m->level[r] + 1.0);
    m->kurt[0] = kurt_complex(k->cur, n, 0, 3.0);
    k->len_cur[0] = n;
    for (int depth = 0; depth < L; depth++) {
        size_t nodes = (size_t)1 << depth, off = 0, offn = 0;
        int row_int = 2 * (depth + 1) - 1, row_q = 2 * (depth + 1);
        for (size_t j = 0; j < nodes; j++) {
            const kcplx *xn = k->cur + off;
            size_t N = k->len_cur[j];
            if (depth <= L - 2) {
                size_t n3 = N / 3;
                kcplx *y3 = k->scratch;
                tbfb(xn, N, &k->f3[0], y3, y3 + n3, y3 + 2 * n3, n3, k->demod);
                for (int b = 0; b < 3; b++)
                    m->kurt[m->offset[row_q] + 3 * j + (size_t)b] =
                        kurt_complex(y3 + (size_t)b * n3, n3, KG_SKIP, 2.0);
            }
            size_t n2 = N / 2;
            kcplx *a = k->nxt + offn, *d = a + n2;
            fir_decimate(xn, N, &k->fh, 2, a, n2, k->demod);
            fir_decimate(xn, N, &k->fg, 2, d, n2, k->demod);
            for (size_t i = 0; i < n2; i += 2) { /* (-1)^(i+1): negate even i */
                d[i].re = -d[i].re;
                d[i].im = -d[i].im;
            }
            m->kurt[m->offset[row_int] + 2 * j] = kurt_complex(a, n2, KG_SKIP, 2.0);
            m->kurt[m->offset[row_int] + 2 * j + 1] = kurt_complex(d, n2, KG_SKIP - 1, 2.0);
            k->len_nxt[2 * j] = n2;
            k->len_nxt[2 * j + 1] = n2;
            off += N;
            offn += 2 * n2;
        }
        kcplx *t = k->cur;
        k->cur = k->nxt;
        k->nxt = t;
        size_t *tl = k->len_cur;
        k->len_cur = k->len_nxt;
        k->len_nxt = tl;
    }
    if (pick) {
        int best_r = -1;
        size_t best_b = 0;
        double best = -INFINITY;
        for (int r = 0; r < m->nrows; r++) {
            if (m->bw[r] < min_bw) continue;
            for (size_t b = 0; b < m->nbands[r]; b++) {
                double v = m->kurt[m->offset[r] + b];
                if (v > best) {
                    best = v;
                    best_r = r;
                    best_b = b;
                }
            }
        }
        if (best_r < 0)
            return SPALL_ERROR(SPALL_ERANGE,
                               "kurtogram: no band as wide as min_bw = %g Hz (widest %g Hz)",
                               min_bw, m->bw[0]);
        pick->row = best_r;
        pick->band = best_b;
        pick->level = m->level[best_r];
        pick->bw = m->bw[best_r];
        pick->fc = ((double)best_b + 0.5) * pick->bw;
        pick->kurtosis = best;
    }
    return SPALL_OK;
}

spall_status spall_kurtogram_map_copy(const spall_kurtogram_map *src, spall_kurtogram_map *dst)
{
    if (!src || !dst)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (src %p, dst %p)", (const void *)src,
                           (void *)dst);
    memset(dst, 0, sizeof *dst);
    if (map_alloc(dst, src->nlevel) != SPALL_OK) {
        spall_kurtogram_map_clear(dst);
        return SPALL_ERROR(SPALL_ENOMEM, "kurtogram map copy (%zu bands)", src->nkurt);
    }
    memcpy(dst->level, src->level, (size_t)src->nrows * sizeof *dst->level);
    memcpy(dst->bw, src->bw, (size_t)src->nrows * sizeof *dst->bw);
    memcpy(dst->kurt, src->kurt, src->nkurt * sizeof *dst->kurt);
    return SPALL_OK;
}

size_t spall_kurtogram_grid_cols(const spall_kurtogram_map *m)
{
    return (m && m->nlevel > 0) ? (size_t)3 << m->nlevel : 0;
}

spall_status spall_kurtogram_grid(const spall_kurtogram_map *m, double *grid)
{
    if (!m || !grid || m->nrows <= 0 || !m->kurt)
        return SPALL_ERROR(SPALL_EINVAL, "kurtogram grid: empty map or NULL grid (map %p, grid %p)",
                           (const void *)m, (void *)grid);
    size_t cols = spall_kurtogram_grid_cols(m);
    for (int r = 0; r < m->nrows; r++) {
        size_t per = cols / m->nbands[r];
        for (size_t c = 0; c < cols; c++)
            grid[(size_t)r * cols + c] = m->kurt[m->offset[r] + c / per];
    }
    return SPALL_OK;
}
