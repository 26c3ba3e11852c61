/* The defect-width estimator (spall_size_estimate) on a synthetic record whose events are
 * known in closed form: per outer-race pass (BPFO of the 6205 at 1797 rpm, each pass
 * jittered by a uniform +-1 % of the period, as slip does), an entry step (the load drops:
 * a raised-cosine ramp of 0.1 ms centred at t_entry, amplitude -A) and at t_exit = t_entry +
 * dt0 the re-loading (the step back up) with an impact (a Gaussian pulse, sigma 0.05 ms,
 * +20 A) and a 4.6 kHz tone burst with a Gaussian envelope (sigma 0.1 ms) centred on t_exit,
 * in white noise. The entry's steepest low-band fall is at t_entry and the burst's envelope
 * (symmetric, zero-phase filters) peaks at t_exit, so the estimate must give dt0 within one
 * sample and W = dt0 v_rel with v_rel = 2 pi R f_pass / Z, R = (d_m + D)/2 (the width
 * definition of src/models/defect_windows.c). Also: pure noise is refused ("fault not
 * clear"), and bad arguments are errors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/kinematics.h"
#include "spall/sizing.h"

#define PI 3.14159265358979323846

static unsigned long long lcg = 0x9E3779B97F4A7C15ULL;
static double unif(void)
{
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((lcg >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
    return sqrt(-2 * log(unif())) * cos(2 * PI * unif());
}

/* smooth step 0 -> 1 over [c - h, c + h] (raised cosine), steepest at c */
static double ramp(double t, double c, double h)
{
    if (t <= c - h) return 0.0;
    if (t >= c + h) return 1.0;
    return 0.5 * (1.0 - cos(PI * (t - c + h) / (2.0 * h)));
}

static double *record(size_t n, double fs, double T, double dt0, double noise, int faulty)
{
    double *x = calloc(n, sizeof *x);
    const double A = 1.0;
    for (size_t i = 0; i < n; i++) x[i] = noise * gauss();
    if (!faulty) return x;
    for (int k = 1; k * T < n / fs + T; k++) {
        double te = (k + 0.01 * (2 * unif() - 1)) * T, tn = te - dt0;
        size_t i0 = (size_t)fmax(0.0, (tn - 0.5e-3) * fs), i1 = (size_t)fmin((double)n, (te + 1e-3) * fs);
        for (size_t i = i0; i < i1; i++) {
            double t = i / fs;
            double u = te - t, g = exp(-0.5 * (u / 0.05e-3) * (u / 0.05e-3));
            x[i] += -A * ramp(t, tn, 0.05e-3) * (1.0 - ramp(t, te, 0.05e-3)) + 20 * A * g;
            x[i] += 30 * A * exp(-0.5 * (u / 0.1e-3) * (u / 0.1e-3)) * sin(2 * PI * 4600 * (t - te));
        }
    }
    return x;
}

int main(void)
{
    spall_bearing b;
    spall_freqs f;
    if (spall_catalogue_find("6205-2rs-jem", &b) || spall_kinematics(&b, 1797 / 60.0, 0, b.alpha, &f)) {
        printf("FAIL bearing 6205-2rs-jem\n");
        return 1;
    }
    const double fs = 25000, dt0 = 1.0e-3;
    const size_t n = 25000;
    double *x = record(n, fs, 1.0 / f.bpfo, dt0, 0.05, 1);
    spall_size_options o;
    spall_size_options_init(&o);
    o.race = SPALL_FAULT_OUTER;
    o.band_lo = 4000;
    o.band_hi = 6500;
    spall_size_result *r = NULL;
    spall_status st = spall_size_estimate(x, n, fs, &b, &f, &o, &r);
    CHECK_INT("estimate status", SPALL_OK, st);
    if (r) {
        CHECK_CONTAINS("outcome", spall_size_outcome_name(r->outcome), "estimate");
        CHECK_CLOSE_ABS("dt (s) within one sample", dt0, r->dt, 1.0 / fs);
        double vref = 2 * PI * 0.5 * (b.dm + b.d) * r->f_fault / b.z;
        CHECK_CLOSE("v_rel = 2 pi R f_fault / Z (m/s)", vref, r->v_rel, 1e-12);
        CHECK_CLOSE("v_rel against pure rolling pi f_s (d_m^2 - D^2)/(2 d_m) (m/s)",
                    PI * (1797 / 60.0) * (b.dm * b.dm - b.d * b.d) / (2 * b.dm), r->v_rel, 5e-3);
        CHECK_CLOSE_ABS("width (m) = v_rel dt0 within one sample's travel", r->v_rel * dt0, r->width,
                        r->v_rel / fs);
        CHECK_CLOSE("fault frequency from the aligned exits (Hz) against BPFO", f.bpfo, r->f_fault, 2e-3);
        CHECK_TRUE("standard error below a sample", r->dt_se < 1.0 / fs, r->reason);
        CHECK_INT("passes (every whole period)", (int)floor((n / fs) * f.bpfo) - 1 <= (int)r->passes,
                  1);
    }
    spall_size_result_free(r);
    free(x);
    /* pure noise: no fault family, refused with the reason */
    x = record(n, fs, 1.0 / f.bpfo, dt0, 1.0, 0);
    o.race = -1;
    r = NULL;
    st = spall_size_estimate(x, n, fs, &b, &f, &o, &r);
    CHECK_INT("noise: status", SPALL_OK, st);
    if (r) {
        CHECK_CONTAINS("noise: outcome", spall_size_outcome_name(r->outcome), "fault not clear");
        CHECK_TRUE("noise: no width", isnan(r->width), r->reason);
    }
    spall_size_result_free(r);
    /* bad arguments */
    r = NULL;
    o.race = 7;
    CHECK_INT("race 7 is out of range", SPALL_ERANGE, spall_size_estimate(x, n, fs, &b, &f, &o, &r));
    CHECK_TRUE("no result on an error", r == NULL, "");
    o.race = -1;
    spall_bearing nb = b;
    nb.dm = 0.5 * nb.d;
    CHECK_INT("d_m < D is refused", SPALL_EGEOM, spall_size_estimate(x, n, fs, &nb, &f, &o, &r));
    free(x);
    return check_summary();
}
