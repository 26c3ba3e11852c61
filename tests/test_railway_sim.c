/* Simulation checks of model trb-vehicle against seed 002's reported results:
 * impact rates of outer, inner and roller defects at 200 km/h (seed 002 section 3, Table 2,
 * Ma et al. 2022: 0.0071 s, 0.0054 s with 19.2 Hz sidebands, 0.0152 s / 2 BSF with 8.3 Hz cage
 * sidebands), and the irregularity trend of seed 002 Table 4 (300 km/h). Lines are measured
 * by a direct DFT (independent of the library's FFT) of the rectified acceleration. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"
#include "spall/railway.h"
#include "spall/sim.h"

typedef struct {
    double *x;
    size_t n, cap, chan;
} rec;

static spall_status sink_fn(void *u, double t, const double *out, size_t n)
{
    (void)t;
    (void)n;
    rec *r = (rec *)u;
    if (r->n < r->cap) r->x[r->n++] = out[r->chan];
    return SPALL_OK;
}

static double fs_out = 20000.0;

/* Run p for t_end (transient t_tr) and record output chan. */
static int run(spall_railway_params *p, double t_end, double t_tr, size_t chan, rec *r)
{
    spall_model m;
    if (spall_railway_create(p, &m)) return -1;
    spall_sim_opts o = spall_sim_opts_default();
    o.integrator = "rk4";
    o.iopts.h = 1e-5;
    o.t_end = t_end;
    o.t_transient = t_tr;
    o.dt_out = 1.0 / fs_out;
    r->cap = (size_t)((t_end - t_tr) * fs_out) + 4;
    r->x = calloc(r->cap, sizeof(double));
    r->n = 0;
    r->chan = chan;
    spall_sim_sink s = {sink_fn, r, NULL};
    spall_sim_result res;
    memset(&res, 0, sizeof res);
    spall_status st = spall_sim_run(&m, &o, &s, &res);
    spall_sim_result_free(&res);
    spall_model_destroy(&m);
    return st ? -1 : 0;
}

/* Amplitude of the line at f of |x| - mean|x| (direct DFT, Hann window). */
static double line(const rec *r, double f)
{
    double re = 0, im = 0, mean = 0, wsum = 0;
    for (size_t i = 0; i < r->n; i++) mean += fabs(r->x[i]);
    mean /= (double)r->n;
    for (size_t i = 0; i < r->n; i++) {
        double w = 0.5 - 0.5 * cos(2 * M_PI * (double)i / (double)(r->n - 1)), a = (fabs(r->x[i]) - mean) * w;
        re += a * cos(2 * M_PI * f * (double)i / fs_out);
        im -= a * sin(2 * M_PI * f * (double)i / fs_out);
        wsum += w;
    }
    return 2.0 * hypot(re, im) / wsum;
}

/* Largest line in [f1, f2] at 0.25 Hz spacing: returns its frequency. */
static double peak(const rec *r, double f1, double f2, double *amp)
{
    double best = 0, fb = f1;
    for (double f = f1; f <= f2; f += 0.25) {
        double a = line(r, f);
        if (a > best) {
            best = a;
            fb = f;
        }
    }
    if (amp) *amp = best;
    return fb;
}

static double peak_abs(const rec *r)
{
    double m = 0;
    for (size_t i = 0; i < r->n; i++) m = fmax(m, fabs(r->x[i]));
    return m;
}

static spall_bearing brg;

static void base(spall_railway_params *p, double kmh)
{
    spall_railway_params_default(&brg, p);
    p->speed = kmh / 3.6;
}

static void add_defect(spall_railway_params *p, int race)
{
    spall_railway_defect *d = &p->defects[p->n_defects++];
    memset(d, 0, sizeof *d);
    d->race = race;
    d->width = 1e-3; /* seed 002: 1 mm wide, 1 mm deep through groove */
    d->depth = 1e-3;
}

int main(void)
{
    if (spall_catalogue_find("s2-trb", &brg)) return 1;
    spall_railway_params p;
    rec r;
    double a;
    /* outer defect, 200 km/h: FCFO = 140.34 Hz, T = 0.0071 s */
    base(&p, 200);
    add_defect(&p, 1);
    if (run(&p, 0.6, 0.1, 0, &r) == 0) {
        double f = peak(&r, 100, 300, &a);
        printf("outer: peak %.2f Hz amp %.3g, abs peak %.4g m/s^2\n", f, a, peak_abs(&r));
        CHECK_VALUE("outer.peak_hz", f, "Hz");
        CHECK_VALUE("outer.period", 1.0 / f, "s");
        CHECK_CLOSE("outer defect: impact period (seed 002: 0.0071 s)", 0.0071, 1.0 / f, 0.02);
    }
    free(r.x);
    /* inner defect: FCFI = 186.43 Hz with 19.22 Hz shaft sidebands */
    base(&p, 200);
    add_defect(&p, 0);
    if (run(&p, 0.6, 0.1, 0, &r) == 0) {
        double f = peak(&r, 150, 300, &a), l0 = line(&r, 186.43);
        double sb1 = line(&r, 186.43 - 19.22), sb2 = line(&r, 186.43 + 19.22), bg = line(&r, 186.43 - 9.6);
        printf("inner: peak %.2f Hz amp %.3g, FCFI line %.3g, sidebands %.3g %.3g, bg %.3g\n", f, a, l0, sb1, sb2, bg);
        CHECK_VALUE("inner.peak_hz", f, "Hz");
        CHECK_VALUE("inner.fcfi_line", l0, "m/s^2");
        CHECK_VALUE("inner.sb_lo", sb1, "m/s^2");
        CHECK_VALUE("inner.sb_hi", sb2, "m/s^2");
        CHECK_VALUE("inner.background", bg, "m/s^2");
        /* the strongest line of 150-300 Hz belongs to the family FCFI + k f_s, |k| <= 2 */
        double k = (f - 186.43) / 19.22;
        CHECK_CLOSE_ABS("inner defect: strongest line is FCFI + k ARF (k integer)", round(k), k, 0.05);
        CHECK_CLOSE("inner defect: impact period 1/FCFI (seed 002: 0.0054 s)", 0.0054, 1.0 / peak(&r, 180, 193, NULL), 0.02);
        CHECK_TRUE("inner defect: FCFI line 10x above the background", l0 > 10 * bg, NULL);
        CHECK_TRUE("inner defect: shaft sidebands at FCFI -+ 19.22 Hz above the background", sb1 > 2 * bg && sb2 > 2 * bg, NULL);
    }
    free(r.x);
    /* roller defect: 2 BSF = 131.52 Hz (T = 1/65.76 per race), cage sidebands 8.26 Hz */
    base(&p, 200);
    add_defect(&p, 2);
    if (run(&p, 0.6, 0.1, 0, &r) == 0) {
        double f = peak(&r, 120, 137, &a), l2 = line(&r, 131.52), l1 = line(&r, 65.76), vc = line(&r, 140.34);
        double sb1 = line(&r, 131.52 - 8.255), sb2 = line(&r, 131.52 + 8.255), bg = line(&r, 131.52 - 4.1);
        printf("roller: peak %.2f Hz amp %.3g, 2BSF %.3g, BSF %.3g, VC %.3g, sidebands %.3g %.3g, bg %.3g\n", f, a, l2, l1, vc, sb1, sb2, bg);
        CHECK_VALUE("roller.peak_hz", f, "Hz");
        CHECK_VALUE("roller.bsf_line", l1, "m/s^2");
        CHECK_VALUE("roller.sb_lo", sb1, "m/s^2");
        CHECK_VALUE("roller.sb_hi", sb2, "m/s^2");
        CHECK_VALUE("roller.background", bg, "m/s^2");
        CHECK_CLOSE("roller defect: impact rate 2 BSF (seed 002 Table 3: 131.52 Hz)", 131.52, f, 0.01);
        CHECK_TRUE("roller defect: 2 BSF line 5x above the background", l2 > 5 * bg, NULL);
        CHECK_TRUE("roller defect: FCFR = BSF 65.76 Hz line (T = 0.0152 s) 3x above the background", l1 > 3 * bg, NULL);
        CHECK_TRUE("roller defect: cage sidebands at -+ 8.26 Hz above the background", sb1 > 2 * bg && sb2 > 2 * bg, NULL);
    }
    free(r.x);
    /* seed 002 Table 4 trend at 300 km/h: irregularity raises the healthy peak a lot, the
     * defective one a little */
    double pk[2][2];
    for (int def = 0; def < 2; def++)
        for (int irr = 0; irr < 2; irr++) {
            base(&p, 300);
            if (def) add_defect(&p, 1);
            if (irr) p.track.level = SPALL_TRACK_GERMAN_HIGH;
            p.track.length = 200;
            pk[def][irr] = run(&p, 0.5, 0.2, 0, &r) == 0 ? peak_abs(&r) : NAN;
            free(r.x);
        }
    printf("Table 4 trend: healthy %.4g -> %.4g, outer defect %.4g -> %.4g m/s^2\n", pk[0][0], pk[0][1], pk[1][0], pk[1][1]);
    CHECK_VALUE("t4.healthy_none", pk[0][0], "m/s^2");
    CHECK_VALUE("t4.healthy_german_high", pk[0][1], "m/s^2");
    CHECK_VALUE("t4.outer_none", pk[1][0], "m/s^2");
    CHECK_VALUE("t4.outer_german_high", pk[1][1], "m/s^2");
    /* seed 002: +2056 % healthy, +11.4 % outer defect; we check the trend, not the numbers */
    CHECK_TRUE("irregularity raises the healthy peak by > 10x", pk[0][1] > 10 * pk[0][0], NULL);
    CHECK_TRUE("irregularity raises the defective peak by < 2x", pk[1][1] < 2 * pk[1][0], NULL);
    CHECK_TRUE("healthy gain > 5x the defective gain", pk[0][1] / pk[0][0] > 5 * pk[1][1] / pk[1][0], NULL);
    CHECK_TRUE("defect peak >> healthy peak (smooth track)", pk[1][0] > 10 * pk[0][0], NULL);
    return check_summary();
}
