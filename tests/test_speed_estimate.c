/* The shaft speed from the spectrum (spall_shaft_speed_estimate): a synthetic record with
 * five shaft harmonics 1 % off the nominal speed, in white noise and beside a 60 Hz
 * electrical line (the confounder of an induction-motor rig), gives the true rate within
 * 0.1 %; bad arguments are refused. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "spall/signal.h"

#define PI 3.14159265358979323846

/* deterministic normal deviates (LCG + Box-Muller) */
static unsigned long long lcg = 0x2545F4914F6CDD1DULL;
static double unif(void)
{
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((lcg >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
    return sqrt(-2 * log(unif())) * cos(2 * PI * unif());
}

static double *record(size_t n, double fs, double f_true, double noise, double line_amp)
{
    static const double amp[5] = {1.0, 0.62, 0.41, 0.27, 0.18};
    double ph[5];
    for (int k = 0; k < 5; k++)
        ph[k] = 2 * PI * unif();
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, v = noise * gauss() + line_amp * sin(2 * PI * 60.0 * t + 0.3);
        for (int k = 0; k < 5; k++)
            v += amp[k] * sin(2 * PI * (k + 1) * f_true * t + ph[k]);
        x[i] = v;
    }
    return x;
}

int main(void)
{
    const double fs = 12000.0, f0 = 1797.0 / 60.0; /* the CWRU rig's nominal 1797 rpm */
    const size_t n = 121265;                       /* 10.1 s, as CWRU record 105 */
    const double offs[] = {+0.01, -0.01, +0.0237};
    double worst = 0.0; /* largest relative error of the noisy records */
    for (size_t j = 0; j < sizeof offs / sizeof offs[0]; j++) {
        double f_true = f0 * (1 + offs[j]);
        double *x = record(n, fs, f_true, 2.0, 0.8);
        spall_speed_estimate se;
        CHECK_INT("estimate runs", SPALL_OK,
                  spall_shaft_speed_estimate(x, n, fs, f0, 0.03, 5, &se));
        char w[128];
        snprintf(w, sizeof w, "shaft rate %+.2f %% off nominal, within 0.1 %%", 100 * offs[j]);
        CHECK_CLOSE(w, f_true, se.f_hz, 1e-3);
        worst = fmax(worst, fabs(se.f_hz / f_true - 1.0));
        CHECK_CLOSE("rpm = 60 f", 60 * se.f_hz, se.rpm, 1e-15);
        CHECK_TRUE("not at the search edge", !se.at_edge, NULL);
        free(x);
    }
    CHECK_VALUE("noisy.worst_rel_err", worst, "");
    /* a clean record: the refinement is much finer than the 0.1 % bound */
    double *x = record(n, fs, f0 * 1.01, 0.0, 0.0);
    spall_speed_estimate se;
    spall_shaft_speed_estimate(x, n, fs, f0, 0.03, 5, &se);
    CHECK_CLOSE("noise-free, 1 % off: within 0.01 %", f0 * 1.01, se.f_hz, 1e-4);
    CHECK_VALUE("clean.rel_err", fabs(se.f_hz / (f0 * 1.01) - 1.0), "");
    /* errors: a record too short to resolve +-3 %, a search past Nyquist, bad arguments */
    CHECK_TRUE("0.3 s record refused",
               spall_shaft_speed_estimate(x, 4096, fs, f0, 0.03, 5, &se) != SPALL_OK, NULL);
    CHECK_CONTAINS("... saying why", spall_last_error(), "too short");
    CHECK_TRUE("harmonics past Nyquist refused",
               spall_shaft_speed_estimate(x, n, 400.0, f0, 0.03, 8, &se) != SPALL_OK, NULL);
    CHECK_CONTAINS("... saying why", spall_last_error(), "Nyquist");
    CHECK_TRUE("search 0.6 refused",
               spall_shaft_speed_estimate(x, n, fs, f0, 0.6, 5, &se) != SPALL_OK, NULL);
    free(x);
    return check_summary();
}
