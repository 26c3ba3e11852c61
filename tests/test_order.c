/* Computed order tracking (src/signal/order.c): under a linear speed ramp the shaft angle is
 * theta(t) = f0 t + a t^2 / 2 (closed form), so a tachometer cos(2 pi theta) pulses at
 * theta = k, t_k = (sqrt(f0^2 + 2 a k) - f0) / a, and a sine at a fixed order q,
 * sin(2 pi q theta(t)), is one line at order q in the angle domain. The pulse times, the
 * line's order (to 0.1 %) and its concentration (the smeared time-domain line as the
 * contrast) are checked, with the anti-alias cut-off against its rule and bad input. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "spall/signal.h"

#define PI 3.14159265358979323846

/* Peak of an amplitude spectrum amp[0..nb-1] (bin spacing df) between lo and hi, refined by
 * a parabola through the log amplitudes of the three bins at the maximum. */
static double peak_of(const double *amp, size_t nb, double df, double lo, double hi, size_t *kmax)
{
    size_t k0 = (size_t)(lo / df) + 1, k1 = (size_t)(hi / df);
    if (k1 >= nb - 1) k1 = nb - 2;
    size_t km = k0;
    for (size_t k = k0; k <= k1; k++)
        if (amp[k] > amp[km]) km = k;
    double a = log(amp[km - 1]), b = log(amp[km]), c = log(amp[km + 1]);
    double dp = 0.5 * (a - c) / (a - 2 * b + c);
    if (kmax) *kmax = km;
    return ((double)km + dp) * df;
}

/* share of the spectrum's energy within +-w bins of bin k */
static double share(const double *amp, size_t nb, size_t k, size_t w)
{
    double e = 0, tot = 0;
    for (size_t i = 1; i < nb; i++) {
        tot += amp[i] * amp[i];
        if (i + w >= k && i <= k + w) e += amp[i] * amp[i];
    }
    return e / tot;
}

static double *spectrum_of(const double *x, size_t n, size_t *nb)
{
    size_t m = spall_fft_good_size(n);
    spall_spectrum *sp = NULL;
    if (spall_spectrum_create(m, "hann", &sp)) return NULL;
    *nb = spall_spectrum_bins(sp);
    double *amp = malloc(*nb * sizeof *amp);
    spall_spectrum_amplitude(sp, x, amp);
    spall_spectrum_free(sp);
    return amp;
}

int main(void)
{
    const double fs = 10000.0, T = 8.0, f0 = 10.0, a = 2.5; /* 10 -> 30 rev/s over 8 s */
    const double q = 7.3;                                       /* the order of the sine */
    size_t n = (size_t)(fs * T);
    double *x = malloc(n * sizeof *x), *tach = malloc(n * sizeof *tach);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, th = f0 * t + 0.5 * a * t * t;
        x[i] = sin(2 * PI * q * th);
        tach[i] = cos(2 * PI * th);
    }
    /* pulses: cos(2 pi theta) rises through 0 at theta = k - 1/4 */
    size_t cap = n / 2 + 1, np = 0;
    double *tp = malloc(cap * sizeof *tp), lo, hi;
    spall_status st = spall_tach_pulses(tach, n, fs, 0.0, tp, cap, &np, &lo, &hi);
    CHECK_INT("tach pulses: status", SPALL_OK, st);
    /* theta(T) = 10 * 8 + 1.25 * 64 = 160 rev: pulses at theta = 0.75, 1.75, .., 159.75 */
    CHECK_INT("tach pulses: one per revolution of the 160 (theta = k - 1/4)", 160, (long)np);
    CHECK_CLOSE("tach hysteresis: lower level mid - 0.1 range", -0.2, lo, 1e-6);
    CHECK_CLOSE("tach hysteresis: upper level mid + 0.1 range", 0.2, hi, 1e-6);
    double maxerr = 0;
    for (size_t k = 0; k < np; k++) {
        double th = (double)k + 0.75, t = (sqrt(f0 * f0 + 2 * a * th) - f0) / a;
        if (fabs(tp[k] - t) > maxerr) maxerr = fabs(tp[k] - t);
    }
    CHECK_CLOSE_ABS("tach pulse times vs (sqrt(f0^2 + 2 a theta) - f0)/a, s (linear crossing, "
                    "within 1 % of a sample)", 0.0, maxerr, 0.01 / fs);
    double *kr = malloc(np * sizeof *kr);
    for (size_t k = 0; k < np; k++) kr[k] = (double)k + 0.75;

    spall_order_result r;
    st = spall_order_resample(x, n, fs, 0.0, tp, kr, np, NULL, &r);
    CHECK_INT("resample: status", SPALL_OK, st);
    /* f_min: the first pulse interval, 1 rev over t_1 - t_0 */
    double t0p = (sqrt(f0 * f0 + 2 * a * 0.75) - f0) / a, t1p = (sqrt(f0 * f0 + 2 * a * 1.75) - f0) / a;
    double fmin = 1.0 / (t1p - t0p);
    CHECK_CLOSE("lowest speed: the first pulse interval's mean rate, rev/s", fmin, r.f_min, 1e-4);
    int S = (int)ceil(fs / fmin);
    S += S & 1;
    CHECK_INT("samples per revolution: smallest even >= fs / f_min", S, r.samples_per_rev);
    CHECK_CLOSE("anti-alias cut-off = 0.8 S f_min / 2, Hz", 0.4 * S * r.f_min, r.cutoff_hz, 1e-12);
    CHECK_CLOSE("resampled span: 159 revolutions between the first and last pulse", 159.0,
                r.revolutions, 1.0 / S);

    size_t nb = 0, nbt = 0, km = 0, kmt = 0;
    double *amp = spectrum_of(r.x, r.n, &nb);
    size_t m = spall_fft_good_size(r.n);
    double dord = (double)S / (double)m;
    double got = peak_of(amp, nb, dord, 1.0, 0.45 * S, &km);
    printf("order spectrum: peak at order %.6f (bin spacing %.5f orders)\n", got, dord);
    CHECK_CLOSE("the sine of order 7.3 under a 10 -> 30 rev/s ramp: one line at order 7.3 (0.1 %)", q,
                got, 1e-3);
    double sh = share(amp, nb, km, 3);
    CHECK_TRUE("angle domain: >= 95 % of the energy within +-3 bins of the line", sh >= 0.95,
               sh >= 0.95 ? "yes" : "no");
    printf("angle domain: %.4f of the energy within +-3 bins\n", sh);
    /* contrast: the time-domain spectrum spreads the line over q f(t) = 73 .. 219 Hz */
    double *ampt = spectrum_of(x, n, &nbt);
    double dft = fs / (double)spall_fft_good_size(n);
    peak_of(ampt, nbt, dft, 1.0, 0.45 * fs, &kmt);
    double sht = share(ampt, nbt, kmt, 3);
    printf("time domain: %.4f of the energy within +-3 bins of the largest bin (%.2f Hz)\n", sht, kmt * dft);
    CHECK_TRUE("time domain (no order tracking): < 10 % of the energy within +-3 bins (smeared)", sht < 0.1,
               sht < 0.1 ? "yes" : "no");

    /* bad input */
    spall_order_result bad;
    double t2[2] = {1.0, 0.5}, r2[2] = {0.0, 1.0};
    CHECK_INT("time not increasing: refused", SPALL_EINVAL,
              spall_order_resample(x, n, fs, 0.0, t2, r2, 2, NULL, &bad));
    CHECK_INT("one angle point: refused", SPALL_EINVAL, spall_order_resample(x, n, fs, 0.0, tp, kr, 1, NULL, &bad));
    double flat[16] = {0};
    size_t c1 = 99;
    CHECK_INT("constant tach channel: status", SPALL_OK, spall_tach_pulses(flat, 16, fs, 0.0, tp, cap, &c1, NULL, NULL));
    CHECK_INT("constant tach channel: no pulse", 0, (long)c1);

    spall_order_result_free(&r);
    free(amp);
    free(ampt);
    free(kr);
    free(tp);
    free(x);
    free(tach);
    return check_summary();
}
