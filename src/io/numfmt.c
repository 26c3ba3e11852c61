/* spall: the shortest round-trip text of a double, as CSV files carry numbers.
 *
 * The text is what printf("%.*g", p, v) writes for the smallest p of 15, 16, 17 whose text
 * reads back (strtod) as v exactly: 15 significant digits where they suffice (DBL_DIG: every
 * decimal of 15 digits survives a trip through a double, so a value that is such a decimal
 * prints as it, trailing zeros dropped), 17 where needed (17 digits identify every IEEE
 * double). printf itself is slow at this (glibc converts exactly, in multi-precision
 * arithmetic), so the digits come from the x87 extended-precision (64-bit mantissa) product
 * |v| 10^k in [1e16, 1e17) with 10^k exact (|k| <= 27; k <= 54 in two factors): its error is
 * at most 2^-8 of a unit in the 17th digit (2^-7.5 + 2^-8 with two factors), so rounding it
 * gives the correctly rounded digits unless the product lies within 2^-6 units of a rounding
 * tie, where an exact rounding in 128-bit integers decides (a = m 2^E times 5^K, K <= 27),
 * and where that does not fit (and outside the exponent range, 1e-38 <= |v| < 1e43, and
 * where long double is not the x87 format) printf decides. Whether p digits read back
 * is decided exactly: by Clinger's fast path (a digit string below 2^53 times an exact
 * power of ten, 10^|e| <= 10^22, is one correctly rounded IEEE operation; Clinger, "How to
 * read floating point numbers accurately", PLDI 1990), else by the extended-precision value
 * of the digits against the interval of reals that round to v where it is far from both
 * ends, else by strtod. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/io_impl.h"

#define TIE_MARGIN (1.0L / 64.0L) /* chosen: above the product's error bound (2^-7.5 + 2^-8 units) */

/* The reference: printf with 15, 16, then 17 digits, the first that reads back. */
int spall_fmt_double_printf(char *buf, double v)
{
    int len = 0;
    for (int p = 15; p <= 17; p++) {
        len = snprintf(buf, SPALL_FMT_DOUBLE_MAX, "%.*g", p, v);
        if (p == 17 || !isfinite(v) || strtod(buf, NULL) == v) break;
    }
    return len;
}

#if LDBL_MANT_DIG == 64
static const long double P10L[28] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
static const double P10D[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
static const uint64_t P10U[18] = {1ull,
                                  10ull,
                                  100ull,
                                  1000ull,
                                  10000ull,
                                  100000ull,
                                  1000000ull,
                                  10000000ull,
                                  100000000ull,
                                  1000000000ull,
                                  10000000000ull,
                                  100000000000ull,
                                  1000000000000ull,
                                  10000000000000ull,
                                  100000000000000ull,
                                  1000000000000000ull,
                                  10000000000000000ull,
                                  100000000000000000ull};

/* The digits c (p of them) and decimal exponent x (of the first digit) as %.{p}g writes
 * them; returns the length. */
static int emit(char *buf, int neg, uint64_t c, int p, int x)
{
    char dg[20];
    for (int i = p - 1; i >= 0; i--) {
        dg[i] = (char)('0' + (int)(c % 10));
        c /= 10;
    }
    int nd = p;
    while (nd > 1 && dg[nd - 1] == '0') nd--;
    char *s = buf;
    if (neg) *s++ = '-';
    if (x < -4 || x >= p) {
        *s++ = dg[0];
        if (nd > 1) {
            *s++ = '.';
            memcpy(s, dg + 1, (size_t)nd - 1);
            s += nd - 1;
        }
        *s++ = 'e';
        *s++ = x < 0 ? '-' : '+';
        int ax = x < 0 ? -x : x;
        if (ax >= 100) *s++ = (char)('0' + ax / 100);
        *s++ = (char)('0' + (ax / 10) % 10);
        *s++ = (char)('0' + ax % 10);
    } else if (x >= 0) {
        for (int i = 0; i <= x; i++) *s++ = i < nd ? dg[i] : '0';
        if (nd > x + 1) {
            *s++ = '.';
            memcpy(s, dg + x + 1, (size_t)(nd - x - 1));
            s += nd - x - 1;
        }
    } else {
        *s++ = '0';
        *s++ = '.';
        for (int i = 0; i < -x - 1; i++) *s++ = '0';
        memcpy(s, dg, (size_t)nd);
        s += nd;
    }
    *s = '\0';
    return (int)(s - buf);
}

/* Does c 10^e read back as a (> 0, normal)? Exact: Clinger's fast path; else c 10^e in
 * extended precision (at most two roundings, relative error < 2^-62) against the interval
 * of reals that round to a, decided when it lies farther than 2^-61 of itself from both
 * ends; else strtod of the text. */
static int reads_back(double a, uint64_t c, int e, char *tmp, int p, int x)
{
    if (c < ((uint64_t)1 << 53) && e >= -22 && e <= 22) {
        double d = e >= 0 ? (double)c * P10D[e] : (double)c / P10D[-e];
        return d == a;
    }
    if (e >= -54 && e <= 54) {
        long double L = (long double)c;
        if (e > 27)
            L = L * P10L[27] * P10L[e - 27];
        else if (e >= 0)
            L *= P10L[e];
        else if (e >= -27)
            L /= P10L[-e];
        else
            L = L / P10L[27] / P10L[-e - 27];
        int e2;
        double f = frexp(a, &e2);
        long double u = ldexpl(1.0L, e2 - 53), lo = (long double)a - (f == 0.5 ? 0.25L : 0.5L) * u,
                    hi = (long double)a + 0.5L * u, mg = L * 0x1p-61L;
        if (L > lo + mg && L < hi - mg) return 1;
        if (L < lo - mg || L > hi + mg) return 0;
    }
    emit(tmp, 0, c, p, x);
    return strtod(tmp, NULL) == a;
}

__extension__ typedef unsigned __int128 u128;

static const uint64_t P5U[28] = {1ull,
                                 5ull,
                                 25ull,
                                 125ull,
                                 625ull,
                                 3125ull,
                                 15625ull,
                                 78125ull,
                                 390625ull,
                                 1953125ull,
                                 9765625ull,
                                 48828125ull,
                                 244140625ull,
                                 1220703125ull,
                                 6103515625ull,
                                 30517578125ull,
                                 152587890625ull,
                                 762939453125ull,
                                 3814697265625ull,
                                 19073486328125ull,
                                 95367431640625ull,
                                 476837158203125ull,
                                 2384185791015625ull,
                                 11920928955078125ull,
                                 59604644775390625ull,
                                 298023223876953125ull,
                                 1490116119384765625ull,
                                 7450580596923828125ull};

/* a 10^K rounded to an integer exactly (to nearest, ties to even, as printf rounds), in
 * 128-bit integers: a = m 2^E with m < 2^53, |K| <= 27. 0 where the operands do not fit. */
static int round_exact(double a, int K, uint64_t *c)
{
    if (K > 27 || K < -27) return 0;
    int e2;
    double f = frexp(a, &e2);
    uint64_t m = (uint64_t)ldexp(f, 53);
    int E = e2 - 53;
    u128 q, rem, den;
    if (K >= 0) { /* m 5^K 2^(E+K) */
        u128 N = (u128)m * P5U[K];
        int sh = -(E + K);
        if (sh <= 0) {
            if (-sh > 10) return 0;
            *c = (uint64_t)(N << -sh);
            return 1;
        }
        if (sh > 120) return 0;
        q = N >> sh;
        rem = N & ((((u128)1) << sh) - 1);
        den = ((u128)1) << sh;
    } else { /* m 2^(E-|K|) / 5^|K| */
        int t = E + K;
        u128 num = m;
        den = P5U[-K];
        if (t >= 0) {
            if (t > 74) return 0;
            num <<= t;
        } else {
            if (-t > 64) return 0;
            den <<= -t;
        }
        q = num / den;
        rem = num % den;
    }
    u128 twice = rem << 1;
    if (twice > den || (twice == den && (q & 1))) q++;
    *c = (uint64_t)q;
    return 1;
}
#endif

int spall_fmt_double(char *buf, double v)
{
#if LDBL_MANT_DIG == 64
    if (v == 0.0) {
        if (signbit(v)) return (int)(memcpy(buf, "-0", 3), 2);
        return (int)(memcpy(buf, "0", 2), 1);
    }
    double a = fabs(v);
    if (!(a >= 1e-38 && a < 1e43)) return spall_fmt_double_printf(buf, v);
    int e2;
    frexp(a, &e2);
    int x = (int)floor((double)(e2 - 1) * 0.30102999566398120); /* log10 2: within 1 of the exponent */
    long double R = 0.0L;
    int k = 0;
    for (int tries = 0; tries < 3; tries++) {
        k = 16 - x;
        if (k > 54 || k < -27) return spall_fmt_double_printf(buf, v);
        R = k > 27 ? (long double)a * P10L[27] * P10L[k - 27]
                   : k >= 0 ? (long double)a * P10L[k] : (long double)a / P10L[-k];
        if (R >= 1e17L)
            x++;
        else if (R < 1e16L)
            x--;
        else
            break;
    }
    if (!(R >= 1e16L && R < 1e17L)) return spall_fmt_double_printf(buf, v);
    char tmp[SPALL_FMT_DOUBLE_MAX];
    for (int p = 15; p <= 17; p++) {
        long double q = R / (long double)P10U[17 - p]; /* p digits before the point */
        long double fl = floorl(q), fr = q - fl;
        uint64_t c = (uint64_t)fl + (fr > 0.5L);
        /* near a tie the product cannot decide: the exact integer rounding does */
        if (fabsl(fr - 0.5L) < TIE_MARGIN && !round_exact(a, k - (17 - p), &c))
            return spall_fmt_double_printf(buf, v);
        int xp = x;
        if (c == P10U[p]) { /* rounded up to the next power of ten */
            c = P10U[p - 1];
            xp++;
        }
        if (p == 17 || reads_back(a, c, xp - p + 1, tmp, p, xp)) return emit(buf, v < 0.0, c, p, xp);
    }
    return spall_fmt_double_printf(buf, v); /* not reached */
#else
    return spall_fmt_double_printf(buf, v);
#endif
}
