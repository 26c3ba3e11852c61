/* spall: waveform statistics (moments about the mean, population (1/n) normalisation). */
#include <math.h>

#include "signal/signal_impl.h"
#include "spall/signal.h"

/* Two passes: the mean, then central moments m2, m3, m4, min, max and sum x^2. */
spall_status spall_stats_compute(const double *x, size_t n, spall_stats *out)
{
    if (!x || !out)
        return SPALL_ERROR(SPALL_EINVAL, "NULL argument (x %p, out %p)", (const void *)x,
                           (void *)out);
    if (n == 0)
        return SPALL_ERROR(SPALL_EINVAL, "statistics of an empty record (n = 0): need n >= 1");
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += x[i];
    double mean = s / (double)n;
    double m2 = 0.0, m3 = 0.0, m4 = 0.0, sq = 0.0, mn = x[0], mx = x[0], pk = 0.0;
    for (size_t i = 0; i < n; i++) {
        double d = x[i] - mean, d2 = d * d;
        m2 += d2;
        m3 += d2 * d;
        m4 += d2 * d2;
        sq += x[i] * x[i];
        if (x[i] < mn) mn = x[i];
        if (x[i] > mx) mx = x[i];
        if (fabs(x[i]) > pk) pk = fabs(x[i]);
    }
    m2 /= (double)n;
    m3 /= (double)n;
    m4 /= (double)n;
    out->n = n;
    out->mean = mean;
    out->std = sqrt(m2);
    out->rms = sqrt(sq / (double)n);
    out->peak = pk;
    out->peak_to_peak = mx - mn;
    out->crest = out->rms > 0.0 ? pk / out->rms : 0.0;
    out->kurtosis = m2 > 0.0 ? m4 / (m2 * m2) : 0.0;
    out->skewness = m2 > 0.0 ? m3 / pow(m2, 1.5) : 0.0;
    return SPALL_OK;
}

double spall_select_kth(double *v, size_t n, size_t k)
{
    long lo = 0, hi = (long)n - 1, kk = (long)k;
    while (lo < hi) {
        /* median of three as the pivot, then Hoare's partition */
        double a = v[lo], b = v[lo + (hi - lo) / 2], c = v[hi];
        double piv = a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
        long i = lo, j = hi;
        while (i <= j) {
            while (v[i] < piv) i++;
            while (v[j] > piv) j--;
            if (i <= j) {
                double t = v[i];
                v[i++] = v[j];
                v[j--] = t;
            }
        }
        /* v[lo..j] <= piv <= v[i..hi]; v[j+1..i-1] == piv */
        if (kk <= j)
            hi = j;
        else if (kk >= i)
            lo = i;
        else
            return v[kk];
    }
    return v[kk];
}
