/* Tests of the plot module (include/spall/plot.h): every plot type is rendered to PNG, SVG
 * and PDF in build/test_plot_out/ and the files are checked (PNG signature and IHDR size,
 * SVG well-formed ends and viewBox, PDF header and trailer); the spectrum's bearing
 * frequency labels must be SVG text at the right place; the bifurcation binning must emit
 * exactly one rectangle per run of occupied cells; errors come back as statuses and
 * nothing is printed on stderr. The output folder is kept so that a person can look. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "plot/plot_impl.h"
#include "spall/plot.h"
#include "test_plot_util.h"

static char outdir[1024];

/* Seed S0 (Zhao et al. 2019) Table 2: SKF 6002 at 12 000 rpm, D = 4.760 mm. */
static spall_freqs s0_freqs(void)
{
    spall_freqs fr;
    memset(&fr, 0, sizeof fr);
    fr.shaft = 200.0;
    fr.ftf = 79.745;
    fr.bpfo = 717.702;
    fr.bpfi = 1082.298;
    fr.bsf = 473.44;
    fr.bsf2 = 946.88;
    return fr;
}

static void base_fig(spall_figure *f, const char *name, int w, int h)
{
    static char path[8][1200];
    static int k = 0;
    char *p = path[k++ % 8];
    snprintf(p, sizeof path[0], "%s/%s", outdir, name);
    spall_figure_init(f);
    f->path_base = p;
    f->formats = SPALL_PLOT_ALL;
    f->width = w;
    f->height = h;
}

static char *check_all(const spall_figure *f, spall_status st, const char *what)
{
    char p[1300];
    CHECK_INT(what, SPALL_OK, st);
    if (st != SPALL_OK) printf("  error: %s\n", spall_last_error());
    snprintf(p, sizeof p, "%s.png", f->path_base);
    tp_check_png(p, f->width, f->height);
    snprintf(p, sizeof p, "%s.pdf", f->path_base);
    tp_check_pdf(p);
    snprintf(p, sizeof p, "%s.svg", f->path_base);
    return tp_check_svg(p, f->width, f->height);
}

/* Independent count of the marks: for each family min(nharm, floor(fmax / f)). */
static void test_marks(void)
{
    spall_freqs fr = s0_freqs();
    spall_plot_mark m[64];
    size_t n = 0;
    double fmax = 3000.0;
    int nharm = 3;
    spall_status st = spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, nharm, fmax, m, 64, &n);
    CHECK_INT("marks: status", SPALL_OK, st);
    const double base[5] = {fr.shaft, fr.ftf, fr.bpfo, fr.bpfi, fr.bsf};
    long expect = 0;
    for (int i = 0; i < 5; i++) {
        long k = (long)floor(fmax / base[i]);
        expect += k < nharm ? k : nharm;
    }
    CHECK_INT("marks: count below 3000 Hz, 3 harmonics (S0 Table 2)", expect, (long)n);
    int sorted = 1;
    for (size_t i = 1; i < n; i++)
        if (m[i].freq < m[i - 1].freq) sorted = 0;
    CHECK_TRUE("marks: sorted by frequency", sorted, NULL);
    double f2bpfo = -1.0, f2bsf = -1.0;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(m[i].label, "2xBPFO") == 0) f2bpfo = m[i].freq;
        if (strcmp(m[i].label, "2xBSF") == 0) f2bsf = m[i].freq;
    }
    CHECK_CLOSE("marks: 2xBPFO = 2 x 717.702 Hz", 1435.404, f2bpfo, 1e-15);
    CHECK_CLOSE("marks: 2xBSF = seed 2 BSF 946.88 Hz", fr.bsf2, f2bsf, 1e-12);
    st = spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, nharm, fmax, m, 3, &n);
    CHECK_INT("marks: cap too small -> SPALL_ERANGE", SPALL_ERANGE, st);
    st = spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, 0, fmax, m, 64, &n);
    CHECK_INT("marks: nharm = 0 -> SPALL_ERANGE", SPALL_ERANGE, st);
}

/* Spectrum: peaks at the BPFO harmonics of seed S0 (outer-race defect) over a noise floor;
 * every marked label must be text in the SVG, and the BPFO label must sit next to its line
 * (x from the viewport constants in plot_impl.h). */
static void test_spectrum(int logy)
{
    enum { N = 4001 };
    static double f[N], a[N];
    spall_freqs fr = s0_freqs();
    for (int i = 0; i < N; i++) {
        f[i] = i * 1.0; /* 0..4000 Hz, 1 Hz bins */
        a[i] = 1e-3 * (1.0 + 0.3 * sin(0.37 * i));
        for (int k = 1; k <= 5; k++) {
            double u = (f[i] - k * fr.bpfo) / 2.0;
            a[i] += (1.0 / k) / (1.0 + u * u);
        }
    }
    spall_plot_mark m[64];
    size_t nm = 0;
    spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, 3, 4000.0, m, 64, &nm);
    spall_figure fig;
    base_fig(&fig, logy ? "spectrum_log" : "spectrum", 1000, 650);
    fig.title = "Envelope spectrum, outer-race defect (seed S0, 12 000 rpm)";
    fig.xlabel = "frequency f (Hz)";
    fig.ylabel = logy ? "amplitude (m/s#u2#d), log scale" : "amplitude (m/s#u2#d)";
    fig.log_y = logy;
    char *svg = check_all(&fig, spall_plot_spectrum(&fig, f, a, N, m, nm), "spectrum: status");
    if (!svg) return;
    tp_decode_char_refs(svg);
    const char *need[] = {"FTF",    "shaft", "BPFO",  "2xBPFO", "3xBPFO",          "BPFI",
                          "2xBPFI", "BSF",   "2xBSF", "3xBSF",  "frequency f (Hz)"};
    for (size_t i = 0; i < sizeof need / sizeof need[0]; i++) {
        char tag[64];
        snprintf(tag, sizeof tag, ">%s</tspan>", need[i]);
        char what[128];
        snprintf(what, sizeof what, "spectrum%s SVG has the text \"%s\"", logy ? " (log)" : "",
                 need[i]);
        CHECK_TRUE(what, strstr(svg, tag) != NULL, tag);
    }
    /* position of the BPFO label: the text element whose tspan is "BPFO" */
    const char *t = strstr(svg, ">BPFO</tspan>");
    if (t) {
        const char *start = t;
        while (start > svg && strncmp(start, "<text", 5) != 0)
            start--;
        const char *tr = strstr(start, "transform=\"matrix(");
        double mm[6] = {0};
        if (tr && tr < t &&
            sscanf(tr, "transform=\"matrix(%lf %lf %lf %lf %lf %lf", &mm[0], &mm[1], &mm[2], &mm[3],
                   &mm[4], &mm[5]) == 6) {
            double xline = (SPALL_PLOT_VP_X0 +
                            (fr.bpfo - 0.0) / 4000.0 * (SPALL_PLOT_VP_X1 - SPALL_PLOT_VP_X0)) *
                           1000.0;
            /* the label is written upwards just left of its line: within 2 % of the width */
            CHECK_CLOSE_ABS("spectrum: BPFO label x (SVG units) next to its line", xline, mm[4],
                            20.0);
            CHECK_TRUE("spectrum: BPFO label is vertical (matrix b = +-1)",
                       fabs(fabs(mm[1]) - 1.0) < 1e-6, NULL);
        } else {
            CHECK_TRUE("spectrum: BPFO label transform found", 0, NULL);
        }
    }
    free(svg);
}

/* Logistic map x -> r x (1 - x), the textbook period-doubling cascade (May 1976): for
 * r < 3 the attractor is the fixed point 1 - 1/r. */
static void logistic(size_t np, size_t nk, double *p, double *v)
{
    for (size_t i = 0; i < np; i++) {
        double r = 2.8 + 1.2 * (double)i / (double)(np - 1), x = 0.3183;
        for (int k = 0; k < 500; k++)
            x = r * x * (1.0 - x);
        for (size_t k = 0; k < nk; k++) {
            x = r * x * (1.0 - x);
            p[i * nk + k] = r;
            v[i * nk + k] = x;
        }
    }
}

static void test_bifurcation(void)
{
    /* 1. the 200 x 100 acceptance case, timed (issue 5: < 2 s, checked by the bench) */
    enum { NP = 200, NK = 100 };
    static double p[NP * NK], v[NP * NK];
    logistic(NP, NK, p, v);
    spall_figure fig;
    base_fig(&fig, "bifurcation", 1000, 650);
    fig.title = "Bifurcation diagram of the logistic map";
    fig.xlabel = "parameter r (-)";
    fig.ylabel = "Poincare points x (-)";
    double t0 = tp_now();
    spall_status st = spall_plot_bifurcation(&fig, p, v, NP * NK);
    double dt = tp_now() - t0;
    printf("TIME bifurcation 200 x 100 points, PNG + SVG + PDF: %.3f s (target < 2 s)\n", dt);
    char *svg = check_all(&fig, st, "bifurcation 200 x 100: status");
    free(svg);

    /* 2. binning: 50 parameters, each with exactly 3 well-separated values repeated 20
     * times, must give 50 x 3 = 150 filled rectangles (one per occupied cell run) */
    enum { NB = 50 * 3 * 20 };
    static double bp[NB], bv[NB];
    size_t k = 0;
    for (int i = 0; i < 50; i++)
        for (int j = 0; j < 3; j++)
            for (int r = 0; r < 20; r++) {
                bp[k] = 1.0 + i;
                bv[k] = 0.1 + 0.4 * j;
                k++;
            }
    base_fig(&fig, "bifurcation_runs", 800, 500);
    fig.formats = SPALL_PLOT_SVG;
    fig.xlabel = "i (-)";
    fig.ylabel = "value (-)";
    st = spall_plot_bifurcation(&fig, bp, bv, NB);
    CHECK_INT("bifurcation runs: status", SPALL_OK, st);
    char path[1300];
    snprintf(path, sizeof path, "%s.svg", fig.path_base);
    char *s = tp_read_file(path, NULL);
    /* PLplot's SVG driver writes plfill as a <polyline> filled with the cloud colour #142D6E */
    CHECK_INT("bifurcation runs: one filled shape per run (50 x 3)", 150,
              s ? tp_count(s, "fill=\"#142D6E\"") : -1);
    free(s);

    /* 3. 10^6 points: 1000 x 1000 logistic points; the SVG must stay far below the
     * ~180 bytes per point that one glyph per point costs (180 MB): < 8 MB */
    enum { NP2 = 1000, NK2 = 1000 };
    double *p2 = malloc(sizeof(double) * NP2 * NK2), *v2 = malloc(sizeof(double) * NP2 * NK2);
    if (p2 && v2) {
        logistic(NP2, NK2, p2, v2);
        base_fig(&fig, "bifurcation_1e6", 1000, 650);
        fig.title = "Bifurcation diagram, 10#u6#d points";
        fig.xlabel = "parameter r (-)";
        fig.ylabel = "x (-)";
        t0 = tp_now();
        st = spall_plot_bifurcation(&fig, p2, v2, (size_t)NP2 * NK2);
        dt = tp_now() - t0;
        printf("TIME bifurcation 1000 x 1000 points, PNG + SVG + PDF: %.3f s\n", dt);
        free(check_all(&fig, st, "bifurcation 10^6: status"));
        snprintf(path, sizeof path, "%s.svg", fig.path_base);
        long sz = tp_file_size(path);
        printf("bifurcation 10^6 points: SVG %ld bytes\n", sz);
        CHECK_TRUE("bifurcation 10^6 points: SVG < 8 MB", sz > 0 && sz < 8L * 1024 * 1024, NULL);
    }
    free(p2);
    free(v2);
}

static void test_lines(void)
{
    enum { N = 20000 };
    static double t[N], y1[N], y2[N], vel[N];
    /* damped oscillator response x = e^{-z w t} cos(wd t): x' by the closed form */
    double wn = 2 * 3.14159265358979 * 50.0, z = 0.02, wd = wn * sqrt(1 - z * z);
    for (int i = 0; i < N; i++) {
        t[i] = i * 1e-4;
        double e = exp(-z * wn * t[i]);
        y1[i] = 1e-5 * e * cos(wd * t[i]);
        y2[i] = 0.7e-5 * e * sin(wd * t[i]);
        vel[i] = 1e-5 * e * (-z * wn * cos(wd * t[i]) - wd * sin(wd * t[i]));
    }
    const double *ys[2] = {y1, y2};
    const char *names[2] = {"x (horizontal)", "y (vertical)"};
    spall_figure fig;
    base_fig(&fig, "time", 1000, 650);
    fig.title = "Shaft-centre displacement";
    fig.xlabel = "time t (s)";
    fig.ylabel = "displacement (m)";
    fig.names = names;
    free(check_all(&fig, spall_plot_time_history(&fig, t, N, ys, 2), "time history: status"));

    base_fig(&fig, "phase", 800, 700);
    fig.title = "Phase trajectory";
    fig.xlabel = "displacement x (m)";
    fig.ylabel = "velocity x' (m/s)";
    char *psvg = check_all(&fig, spall_plot_phase(&fig, y1, vel, N), "phase: status");
    if (psvg) {
        /* engineering exponents folded into the axis labels: max |x| = 1e-5 m -> 10^-6;
         * max |x'| ~ w_d 1e-5 = 3.1e-3 m/s -> 10^-3 (3 floor(log10(max)/3)) */
        tp_decode_char_refs(psvg);
        CHECK_TRUE("phase: x label reads \"displacement x (10^-6 m)\"",
                   strstr(psvg, ">displacement x (10<tspan") && strstr(psvg, ">-6<tspan") &&
                       strstr(psvg, "> m)</tspan>"),
                   NULL);
        CHECK_TRUE("phase: y label reads \"velocity x' (10^-3 m/s)\"",
                   strstr(psvg, ">velocity x&#39; (10<tspan") ||
                       strstr(psvg, ">velocity x' (10<tspan"),
                   NULL);
        CHECK_TRUE("phase: y exponent -3", strstr(psvg, ">-3<tspan") != NULL, NULL);
    }
    free(psvg);

    base_fig(&fig, "orbit", 700, 700);
    fig.title = "Shaft-centre orbit";
    fig.xlabel = "x (m)";
    fig.ylabel = "y (m)";
    free(check_all(&fig, spall_plot_orbit(&fig, y1, y2, N), "orbit: status"));

    /* contact forces of 9 balls (seed S0 Z = 9): Hertz Q = Qmax cos^1.5 over the load zone
     * (Stribeck), the cage turning at FTF = 79.745 Hz */
    enum { NT = 2000, Z = 9 };
    static double tt[NT], q[Z][NT];
    const double *qs[Z];
    for (int j = 0; j < Z; j++) {
        for (int i = 0; i < NT; i++) {
            tt[i] = i * 1e-5;
            double psi = 2 * 3.14159265358979 * (j / (double)Z + 79.745 * tt[i]);
            double c = cos(psi);
            q[j][i] = c > 0 ? 400.0 * pow(c, 1.5) : 0.0;
        }
        qs[j] = q[j];
    }
    base_fig(&fig, "contact_forces", 1000, 650);
    fig.title = "Contact force per ball";
    fig.xlabel = "time t (s)";
    fig.ylabel = "contact force Q (N)";
    free(check_all(&fig, spall_plot_contact_forces(&fig, tt, NT, qs, Z), "contact forces: status"));

    /* RMS against speed */
    double sp[12], r1[12], r2[12];
    for (int i = 0; i < 12; i++) {
        sp[i] = 1000.0 + 1000.0 * i;
        r1[i] = 0.1 * pow(sp[i] / 1000.0, 1.5);
        r2[i] = 0.25 * pow(sp[i] / 1000.0, 1.7);
    }
    const double *rs[2] = {r1, r2};
    const char *rn[2] = {"healthy", "outer-race defect"};
    base_fig(&fig, "rms_speed", 900, 600);
    fig.title = "RMS acceleration against speed";
    fig.xlabel = "shaft speed (rpm)";
    fig.ylabel = "RMS acceleration (m/s#u2#d)";
    fig.names = rn;
    free(check_all(&fig, spall_plot_rms_speed(&fig, sp, 12, rs, 2), "rms-speed: status"));

    /* Poincare map of the Henon map (Henon 1976, a = 1.4, b = 0.3): a strange attractor */
    enum { NH = 20000 };
    static double hx[NH], hy[NH];
    double x = 0.1, y = 0.1;
    for (int i = 0; i < NH + 100; i++) {
        double xn = 1.0 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = xn;
        if (i >= 100) hx[i - 100] = x, hy[i - 100] = y;
    }
    base_fig(&fig, "poincare", 937, 611);
    fig.title = "Poincare map (Henon attractor)";
    fig.xlabel = "x (-)";
    fig.ylabel = "y (-)";
    free(check_all(&fig, spall_plot_poincare(&fig, hx, hy, NH), "poincare: status"));
}

/* min/max decimation: 10^6 samples of a 1 kHz tone plus a decaying 3.1 kHz burst at
 * fs = 100 kHz; one <polyline> of at most 2 points per pixel column, so the SVG stays
 * small (< 1 MB against ~25 MB undecimated) and the envelope peak (|x| max = 1.7 at t = 0)
 * is still drawn: the y axis must reach it (checked through the tick label "1.5"). */
static void test_long_series(void)
{
    size_t n = 1000000;
    double *t = malloc(n * sizeof *t), *x = malloc(n * sizeof *x);
    if (!t || !x) {
        free(t);
        free(x);
        CHECK_TRUE("long series: memory", 0, NULL);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        t[i] = (double)i / 1e5;
        x[i] = cos(2 * 3.14159265358979 * 1000.0 * t[i]) +
               0.7 * exp(-t[i] / 0.5) * cos(2 * 3.14159265358979 * 3100.0 * t[i]);
    }
    const double *ys[1] = {x};
    spall_figure fig;
    base_fig(&fig, "time_1e6", 1000, 650);
    fig.formats = SPALL_PLOT_SVG | SPALL_PLOT_PNG;
    fig.title = "10^6 samples";
    fig.xlabel = "time t (s)";
    fig.ylabel = "acceleration (m/s#u2#d)";
    double t0 = tp_now();
    spall_status st = spall_plot_time_history(&fig, t, n, ys, 1);
    printf("TIME time history 10^6 samples, PNG + SVG: %.3f s\n", tp_now() - t0);
    CHECK_INT("long series: status", SPALL_OK, st);
    char path[1300];
    snprintf(path, sizeof path, "%s.svg", fig.path_base);
    long sz = tp_file_size(path);
    printf("time history 10^6 samples: SVG %ld bytes\n", sz);
    CHECK_TRUE("long series: SVG < 1 MB after min/max decimation", sz > 0 && sz < 1024L * 1024L,
               NULL);
    /* the highest drawn point must be the series maximum, mapped by hand: auto range
     * [min - 6 %, max + 6 %] onto the viewport [0.12, 0.90] of 650 px (y up in PLplot's
     * SVG group) */
    double xmx = -1e300, xmn = 1e300;
    for (size_t i = 0; i < n; i++) {
        if (x[i] > xmx) xmx = x[i];
        if (x[i] < xmn) xmn = x[i];
    }
    double lo = xmn - 0.06 * (xmx - xmn), hi = xmx + 0.06 * (xmx - xmn);
    double expect_py =
        (SPALL_PLOT_VP_Y0 + (xmx - lo) / (hi - lo) * (SPALL_PLOT_VP_Y1 - SPALL_PLOT_VP_Y0)) * 650.0;
    char *svg = tp_read_file(path, NULL);
    double top = -1.0;
    for (const char *p = svg; p && (p = strstr(p, "stroke=\"#1F77B4\"")) != NULL; p++) {
        const char *q = strstr(p, "points=\"");
        if (!q) break;
        q += 8;
        double px, py;
        int used;
        while (sscanf(q, "%lf,%lf%n", &px, &py, &used) == 2) {
            if (py > top) top = py;
            q += used;
        }
    }
    CHECK_CLOSE_ABS("long series: highest drawn point = series max 1.7 (SVG y)", expect_py, top,
                    1.0);
    free(svg);
    free(t);
    free(x);
}

static void test_kurtogram_and_load(void)
{
    /* fast-kurtogram layout (Antoni 2007): levels 0, 1, 1.6, 2, 2.6, 3 with 1, 2, 3, 4, 6, 8 bands
     */
    static const double levels[6] = {0, 1, 1.6, 2, 2.6, 3};
    static const size_t nb[6] = {1, 2, 3, 4, 6, 8};
    double buf[6][8];
    const double *rows[6];
    for (int r = 0; r < 6; r++) {
        for (size_t j = 0; j < nb[r]; j++) {
            double fc = (j + 0.5) / nb[r] * 10000.0;
            buf[r][j] = 0.5 + r * 0.4 * exp(-pow((fc - 3100.0) / 1500.0, 2));
        }
        rows[r] = buf[r];
    }
    spall_figure fig;
    base_fig(&fig, "kurtogram", 1000, 600);
    fig.title = "Kurtogram";
    char *svg = check_all(&fig, spall_plot_kurtogram(&fig, rows, nb, 6, levels, 10000.0),
                          "kurtogram: status");
    if (svg) {
        tp_decode_char_refs(svg);
        CHECK_TRUE("kurtogram SVG has the colour-bar label",
                   strstr(svg, ">spectral kurtosis</tspan>") != NULL, NULL);
        CHECK_TRUE("kurtogram SVG has the level label 2.6", strstr(svg, ">2.6</tspan>") != NULL,
                   NULL);
        /* the maximum by hand: level 3 (row 5, 8 bands of 1250 Hz), band 2 centred at 3125 Hz,
         * SK = 0.5 + 2.0 exp(-(25/1500)^2) = 2.4994 -> "2.5" */
        const char *mx = ">max SK = 2.5 at level 3: centre 3125 Hz, bandwidth 1250 Hz</tspan>";
        CHECK_TRUE("kurtogram SVG names the maximum cell", strstr(svg, mx) != NULL, mx);
    }
    free(svg);
    /* the band an analysis used, marked: its subtitle names it in place of the maximum */
    spall_plot_band used = {2500.0, 3750.0, 3.0, 500.0, "benchmark"};
    base_fig(&fig, "kurtogram_used", 1000, 600);
    svg = check_all(&fig, spall_plot_kurtogram_band(&fig, rows, nb, 6, levels, 10000.0, &used),
                    "kurtogram with the band used: status");
    if (svg) {
        tp_decode_char_refs(svg);
        const char *ub = ">benchmark: 2500-3750 Hz at level 3 (outlined), high-pass 500 Hz (dashed)</tspan>";
        CHECK_TRUE("kurtogram SVG names the band used and the high-pass", strstr(svg, ub) != NULL, ub);
    }
    free(svg);

    /* Stribeck load distribution, Z = 9, Q = Qmax cos^1.5 psi within +-90 deg (Harris) */
    double psi[9], q[9];
    for (int k = 0; k < 9; k++) {
        psi[k] = 2 * 3.14159265358979 * k / 9.0;
        double c = cos(psi[k]);
        q[k] = c > 0 ? 437.0 * pow(c, 1.5) : 0.0;
    }
    base_fig(&fig, "load", 700, 700);
    fig.title = "Load distribution, 9 balls";
    svg = check_all(&fig, spall_plot_load_polar(&fig, psi, q, 9), "load polar: status");
    if (svg) {
        tp_decode_char_refs(svg);
        CHECK_TRUE("load SVG labels the max load 437 N", strstr(svg, "max 437 N") != NULL, NULL);
    }
    free(svg);
}

static void test_errors(void)
{
    double x[3] = {1, 2, 3};
    const double *ys[1] = {x};
    spall_figure fig;
    base_fig(&fig, "no_such_dir/fig", 500, 400);
    spall_status st = spall_plot_time_history(&fig, x, 3, ys, 1);
    CHECK_INT("error: unwritable path -> SPALL_EIO", SPALL_EIO, st);
    CHECK_CONTAINS("error: message names the file", spall_last_error(), "no_such_dir/fig.png");
    base_fig(&fig, "err", 50, 400);
    CHECK_INT("error: width 50 px -> SPALL_ERANGE", SPALL_ERANGE,
              spall_plot_time_history(&fig, x, 3, ys, 1));
    base_fig(&fig, "err", 500, 400);
    CHECK_INT("error: n = 1 -> SPALL_EINVAL", SPALL_EINVAL,
              spall_plot_time_history(&fig, x, 1, ys, 1));
    fig.path_base = NULL;
    CHECK_INT("error: no path -> SPALL_EINVAL", SPALL_EINVAL, spall_plot_phase(&fig, x, x, 3));
    base_fig(&fig, "err", 500, 400);
    double qneg[3] = {1, -2, 3};
    CHECK_INT("error: negative load -> SPALL_ERANGE", SPALL_ERANGE,
              spall_plot_load_polar(&fig, x, qneg, 3));
    double sp_bad[3] = {1, 3, 2};
    CHECK_INT("error: speeds not ascending -> SPALL_EINVAL", SPALL_EINVAL,
              spall_plot_rms_speed(&fig, sp_bad, 3, ys, 1));
    unsigned bits = 0;
    CHECK_INT("formats \"png, pdf\": status", SPALL_OK,
              spall_plot_formats_parse("png, pdf", &bits));
    CHECK_INT("formats \"png, pdf\": bits", SPALL_PLOT_PNG | SPALL_PLOT_PDF, bits);
    CHECK_INT("formats \"jpg\" -> SPALL_EINVAL", SPALL_EINVAL,
              spall_plot_formats_parse("jpg", &bits));
    CHECK_CONTAINS("formats: message lists the valid ones", spall_last_error(), "png, svg, pdf");
}

/* Marker labels never overlap: six marks 2 Hz apart in a 0-4000 Hz window (a text height is
 * about 40 Hz there) get one label per tier, three, and the other three are left out. */
static void test_mark_labels(void)
{
    double f[400], a[400];
    for (int i = 0; i < 400; i++) {
        f[i] = 10.0 * i;
        a[i] = 1.0 + 0.1 * sin(0.3 * i);
    }
    spall_plot_mark mk[6];
    const char *lab[6] = {"MA", "MB", "MC", "MD", "ME", "MF"};
    for (int k = 0; k < 6; k++) {
        mk[k].freq = 10.0 + 2.0 * k;
        mk[k].family = 0;
        snprintf(mk[k].label, sizeof mk[k].label, "%s", lab[k]);
    }
    spall_figure fig;
    base_fig(&fig, "spectrum_close_marks", 1000, 650);
    char *svg = check_all(&fig, spall_plot_spectrum(&fig, f, a, 400, mk, 6), "close marks: status");
    if (svg) {
        tp_decode_char_refs(svg);
        long drawn = 0;
        for (int k = 0; k < 6; k++) {
            char tag[32];
            snprintf(tag, sizeof tag, ">%s</tspan>", lab[k]);
            drawn += strstr(svg, tag) != NULL;
        }
        CHECK_INT("close marks: one label per tier (3 tiers), the rest left out", 3, drawn);
        CHECK_TRUE("close marks: the first three are the ones labelled",
                   strstr(svg, ">MA</tspan>") && strstr(svg, ">MB</tspan>") && strstr(svg, ">MC</tspan>"), NULL);
    }
    free(svg);
}

/* Fault bands (spall_plot_fault_bands): seed S0's frequencies, 3 harmonics, tol 2 %, below
 * 2500 Hz. Expected, counted by hand from the rule: FTF 79.745 x 1..3 (3 bands), BPFO
 * 717.702 x 1..3 (3), BPFI 1082.298 x 1..2 with -+200 Hz sidebands (2 x 3 = 6), BSF 473.44 x
 * 1..3 with -+FTF sidebands on 2xBSF (1 + 3 + 1 = 5): 17. Edges k F (1 -+ tol) and
 * c -+ tol s. The drawn SVG holds one translucent polygon per band in the window, each as
 * wide as its band (pixel widths in the ratio of the Hz widths, centres on a line). */
static void test_fault_bands(void)
{
    spall_freqs fr = s0_freqs();
    spall_plot_fault_band b[64];
    size_t nb = 0;
    const double tol = 0.02;
    CHECK_INT("fault bands: status", SPALL_OK, spall_plot_fault_bands(&fr, SPALL_MARK_ALL, 3, tol, 2500.0, b, 64, &nb));
    CHECK_INT("fault bands: 3 FTF + 3 BPFO + 6 BPFI (with -+shaft) + 5 BSF (-+FTF on 2xBSF) below 2500 Hz", 17,
              (long)nb);
    int sorted = 1, found_bpfo2 = 0, found_sb = 0, found_bsf2sb = 0, shaft = 0;
    for (size_t i = 0; i < nb; i++) {
        if (i && b[i].centre < b[i - 1].centre) sorted = 0;
        if (b[i].family == 0) shaft = 1;
        if (b[i].family == 2 && b[i].harmonic == 2) {
            found_bpfo2 = 1;
            CHECK_CLOSE("2xBPFO band low edge = 2 BPFO (1 - tol)", 2 * 717.702 * (1 - tol), b[i].lo, 1e-12);
            CHECK_CLOSE("2xBPFO band high edge = 2 BPFO (1 + tol)", 2 * 717.702 * (1 + tol), b[i].hi, 1e-12);
        }
        if (b[i].family == 3 && b[i].harmonic == 1 && b[i].sideband == 1) {
            found_sb = 1;
            CHECK_CLOSE("BPFI + shaft sideband: centre", 1082.298 + 200.0, b[i].centre, 1e-12);
            CHECK_CLOSE("BPFI + shaft sideband: low edge c - tol f_shaft", 1282.298 - 4.0, b[i].lo, 1e-12);
            CHECK_CLOSE("BPFI + shaft sideband: high edge c + tol f_shaft", 1282.298 + 4.0, b[i].hi, 1e-12);
        }
        if (b[i].family == 4 && b[i].harmonic == 2 && b[i].sideband == -1) {
            found_bsf2sb = 1;
            CHECK_CLOSE("2xBSF - FTF sideband: low edge", 946.88 - 79.745 - tol * 79.745, b[i].lo, 1e-12);
        }
    }
    CHECK_TRUE("fault bands sorted by centre", sorted, NULL);
    CHECK_TRUE("the 2xBPFO, BPFI+shaft and 2xBSF-FTF bands are there", found_bpfo2 && found_sb && found_bsf2sb, NULL);
    CHECK_TRUE("no band for the shaft family", !shaft, NULL);
    size_t nsmall = 99;
    CHECK_INT("fault bands: cap too small refused", SPALL_ERANGE,
              spall_plot_fault_bands(&fr, SPALL_MARK_ALL, 3, tol, 2500.0, b, 4, &nsmall));
    CHECK_INT("fault bands: tolerance 0 refused", SPALL_ERANGE,
              spall_plot_fault_bands(&fr, SPALL_MARK_ALL, 3, 0.0, 2500.0, b, 64, &nsmall));

    enum { N = 2501 };
    static double f[N], a[N];
    for (int i = 0; i < N; i++) {
        f[i] = (double)i;
        a[i] = 1.0 + 0.2 * sin(0.11 * i);
    }
    spall_plot_mark m[64];
    size_t nm = 0;
    spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, 3, 2500.0, m, 64, &nm);
    spall_figure fig;
    base_fig(&fig, "spectrum_fault_bands", 1000, 650);
    fig.title = "Fault bands, seed S0";
    fig.xlabel = "frequency f (Hz)";
    fig.xmin = 0.0;
    fig.xmax = 2500.0;
    char *svg = check_all(&fig, spall_plot_spectrum_bands(&fig, f, a, N, m, nm, b, nb), "fault bands figure: status");
    if (!svg) return;
    /* the translucent polygons, in drawing order (= the bands' order) */
    double x0[64], x1[64];
    size_t np = 0;
    for (const char *q = svg; (q = strstr(q, "fill-opacity=\"0.18")) && np < 64; q++) {
        const char *pts = strstr(q, "points=\"");
        double xa, ya, xb, yb;
        if (pts && sscanf(pts, "points=\"%lf,%lf %lf,%lf", &xa, &ya, &xb, &yb) == 4) {
            x0[np] = xa;
            x1[np] = xb;
            np++;
        }
    }
    CHECK_INT("SVG: one translucent polygon per fault band", (long)nb, (long)np);
    if (np == nb && nb >= 2) {
        /* pixels per Hz from the first and last band centres; every band's pixel width is
         * its Hz width times that (2 decimals in the SVG: 0.02 px) */
        double s = (0.5 * (x0[nb - 1] + x1[nb - 1]) - 0.5 * (x0[0] + x1[0])) / (b[nb - 1].centre - b[0].centre);
        double worst = 0;
        for (size_t i = 0; i < nb; i++) {
            double e = fabs((x1[i] - x0[i]) - s * (b[i].hi - b[i].lo));
            if (e > worst) worst = e;
        }
        CHECK_CLOSE_ABS("SVG: band widths = (hi - lo) x pixels per Hz, largest error (px)", 0.0, worst, 0.03);
    }
    free(svg);
}

/* The amplitude axis of a spectrum follows the plotted window: a peak of 0.27 outside it
 * (the CWRU 130 case: the axis ran to 0.27 for a visible maximum of 0.020) does not count. */
static void test_visible_max(void)
{
    double f[6] = {0.0, 100.0, 200.0, 300.0, 400.0, 500.0}, a[6] = {0.27, 0.01, 0.020, 0.005, NAN, 0.3};
    CHECK_CLOSE("visible maximum in [50, 450] Hz", 0.020, spall_plot_visible_max(f, a, 6, 50.0, 450.0), 0.0);
    CHECK_CLOSE("visible maximum over the whole range", 0.3, spall_plot_visible_max(f, a, 6, 0.0, 500.0), 0.0);
    CHECK_CLOSE("nothing visible: 0", 0.0, spall_plot_visible_max(f, a, 6, 600.0, 700.0), 0.0);
    char out[64];
    spall_axis_label("cage_slip (1)", out, sizeof out);
    CHECK_CONTAINS("a unit of 1 is not shown", out, "cage_slip");
    CHECK_INT("... and nothing is left of it", (long)strlen("cage_slip"), (long)strlen(out));
    spall_axis_label("squared envelope (1)^2", out, sizeof out);
    CHECK_INT("a unit of 1 squared is not shown", 0, strcmp(out, "squared envelope"));
    spall_axis_label("amplitude (m/s^2)", out, sizeof out);
    CHECK_INT("other units are kept", 0, strcmp(out, "amplitude (m/s^2)"));
    spall_axis_label("x (10)", out, sizeof out);
    CHECK_INT("(10) is not (1)", 0, strcmp(out, "x (10)"));
}

int main(void)
{
    test_visible_max();
    snprintf(outdir, sizeof outdir, "%s/test_plot_out", SPALL_BINARY_DIR);
    if (!tp_fresh_dir(outdir)) {
        printf("FAIL cannot create %s\n", outdir);
        return 1;
    }
    /* everything PLplot might print would go to stderr: capture it, it must stay empty */
    char errpath[1200];
    snprintf(errpath, sizeof errpath, "%s/stderr.txt", outdir);
    fflush(stderr);
    if (!freopen(errpath, "w", stderr)) printf("note: stderr not captured\n");
    test_marks();
    test_mark_labels();
    test_fault_bands();
    test_spectrum(0);
    test_spectrum(1);
    test_lines();
    test_kurtogram_and_load();
    test_long_series();
    test_bifurcation();
    test_errors();
    fflush(stderr);
    long esz = tp_file_size(errpath);
    CHECK_INT("plotting printed nothing on stderr (bytes)", 0, esz);
    printf("figures are in %s\n", outdir);
    return check_summary();
}
