/* Tests of the interactive plot data of report.html (spall_report_figure_plot and
 * spall_report_plot_encode): the arrays written as float32 base64 are decoded here by an
 * independent base64 decoder (RFC 4648 section 4) and must equal the inputs rounded to
 * float, bit for bit; a uniform abscissa is written as x0/dx that round-trip as doubles
 * (so a spectrum's bin frequencies stay exact); text can never close the <script> holding
 * it; bad plots are refused with a message naming the field; the page embeds uPlot with its
 * licence and the viewer only when a figure has a plot. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/plot.h"
#include "spall/report.h"
#include "test_plot_util.h"

/* Decode base64 text (up to the closing quote) into float32 values; returns the count. */
static size_t b64_floats(const char *p, float *out, size_t cap)
{
    unsigned char bytes[4];
    size_t nb = 0, nf = 0;
    unsigned acc = 0;
    int bits = 0;
    for (; *p && *p != '"'; p++) {
        int v;
        char c = *p;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+')
            v = 62;
        else if (c == '/')
            v = 63;
        else
            continue; /* '=' padding */
        acc = (acc << 6) | (unsigned)v;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes[nb++] = (unsigned char)(acc >> bits);
            acc &= (1u << bits) - 1u;
            if (nb == 4) {
                uint32_t u = (uint32_t)bytes[0] | (uint32_t)bytes[1] << 8 |
                             (uint32_t)bytes[2] << 16 | (uint32_t)bytes[3] << 24;
                if (nf < cap) memcpy(&out[nf], &u, 4);
                nf++;
                nb = 0;
            }
        }
    }
    return nf;
}

/* The text after "key": in json (NULL if absent). */
static const char *after(const char *json, const char *key)
{
    char k[64];
    snprintf(k, sizeof k, "\"%s\":", key);
    const char *p = strstr(json, k);
    return p ? p + strlen(k) : NULL;
}

/* Count of values in float array i of "key":["...","..."] equal bit for bit to (float)v. */
static size_t same_floats(const char *json, const char *key, size_t idx, const double *v, size_t n)
{
    const char *p = after(json, key);
    if (!p) return 0;
    /* the opening quote of item idx: the (2 idx + 1)-th quote (base64 has none inside) */
    p = strchr(p, '"');
    for (size_t i = 0; i < 2 * idx && p; i++)
        p = strchr(p + 1, '"');
    if (!p) return 0;
    float *f = malloc((n + 4) * sizeof *f);
    size_t m = b64_floats(p + 1, f, n + 4), same = 0;
    if (m == n)
        for (size_t i = 0; i < n; i++) {
            float e = (float)v[i];
            if (memcmp(&e, &f[i], 4) == 0) same++;
        }
    free(f);
    return same;
}

int main(void)
{
    enum { N = 4096 };
    static double f[N], a[N], xq[N], y2[N];
    const double fs = 12000.0, df = fs / N;
    for (int i = 0; i < N; i++) {
        f[i] = i * fs / N;
        a[i] = 2.385e-3 * (1.0 + sin(0.37 * i)) + (i == 245 ? 0.731 : 0.0);
        xq[i] = 1e-6 * i * i + 0.5;
        y2[i] = -3.17e-5 * cos(0.011 * i);
    }
    spall_freqs fr;
    memset(&fr, 0, sizeof fr);
    fr.shaft = 200.0, fr.ftf = 79.7340425531915, fr.bpfo = 717.6063829787233;
    fr.bpfi = 1082.3936170212767, fr.bsf = 473.17236276316527, fr.bsf2 = 946.3447255263305;

    /* 1. a spectrum: uniform bins -> x0, dx; amplitudes as float32 */
    const double *ys[2] = {a, y2};
    const char *names[2] = {"amp </script><b>", "y2"};
    spall_report_plot p;
    memset(&p, 0, sizeof p);
    p.kind = SPALL_REPORT_LINES;
    p.xlabel = "frequency f (Hz)";
    p.ylabel = "amplitude (m/s^2) & <more>";
    p.n = N;
    p.x = f;
    p.nseries = 2;
    p.y = ys;
    p.names = names;
    p.logy = 1;
    p.freqs = &fr;
    p.tol = 0.02;
    p.view_x0 = 0.0;
    p.view_x1 = 4329.57;
    char *js = NULL;
    spall_status st = spall_report_plot_encode(&p, &js);
    CHECK_INT("encode a spectrum", SPALL_OK, st);
    if (!js) return check_summary();
    const char *q = after(js, "dx");
    double dx = q ? strtod(q, NULL) : NAN;
    printf("dx: expected %.17g, got %.17g\n", df, dx);
    CHECK_TRUE("uniform bins written as dx = fs / N exactly", dx == df, NULL);
    q = after(js, "x0");
    CHECK_TRUE("x0 = 0", q && strtod(q, NULL) == 0.0, NULL);
    CHECK_TRUE("no float32 x array for uniform bins", after(js, "x") == NULL, NULL);
    size_t same = same_floats(js, "y", 0, a, N);
    printf("series 1: %zu of %d values equal (float)a[i] bit for bit\n", same, N);
    CHECK_INT("series 1 decodes to the float32 of every amplitude", N, (long)same);
    CHECK_INT("series 2 decodes to the float32 of every value", N,
              (long)same_floats(js, "y", 1, y2, N));
    q = after(js, "bpfo");
    printf("bpfo: expected %.17g, got %.17g\n", fr.bpfo, q ? strtod(q, NULL) : NAN);
    CHECK_TRUE("BPFO round-trips as a double", q && strtod(q, NULL) == fr.bpfo, NULL);
    q = after(js, "bsf2");
    CHECK_TRUE("2xBSF round-trips as a double", q && strtod(q, NULL) == fr.bsf2, NULL);
    q = after(js, "tol");
    CHECK_TRUE("tolerance 0.02", q && strtod(q, NULL) == 0.02, NULL);
    q = after(js, "view");
    CHECK_TRUE("first view 0..4329.57", q && strncmp(q, "[0,4329.5699999999997]", 22) == 0, q);
    CHECK_TRUE("text cannot close the script: no \"</\"", strstr(js, "</") == NULL, NULL);
    CHECK_TRUE("'<' written as \\u003c",
               strstr(js, "amp \\u003c/script\\u003e\\u003cb\\u003e") != NULL, NULL);
    CHECK_TRUE("'&' written as \\u0026", strstr(js, "(m/s^2) \\u0026 \\u003cmore\\u003e") != NULL,
               NULL);
    /* base64 length: 4 characters per 3 bytes, padded */
    q = after(js, "y");
    const char *e = q ? strchr(q + 2, '"') : NULL;
    CHECK_INT("base64 length of 4096 float32 = 4 ceil(16384 / 3)", 4 * ((4 * N + 2) / 3),
              q && e ? (long)(e - (q + 2)) : -1);
    free(js);

    /* 2. a non-uniform abscissa is written as float32 */
    p.x = xq;
    p.nseries = 1;
    p.freqs = NULL;
    st = spall_report_plot_encode(&p, &js);
    CHECK_INT("encode a non-uniform abscissa", SPALL_OK, st);
    CHECK_TRUE("no dx for x = 1e-6 i^2 + 0.5", js && after(js, "dx") == NULL, NULL);
    CHECK_INT("x decodes to the float32 of every abscissa", N,
              js ? (long)same_floats(js, "x", 0, xq, N) : 0);
    CHECK_TRUE("no freqs when none given", js && after(js, "freqs") == NULL, NULL);
    free(js);

    /* 3. points of a sweep: groups, labels, spectral lines */
    enum { M = 7 };
    double bx[M] = {7000, 7000, 7050, 7050, 7050, 7100, 7100};
    double by[M] = {1.1e-5, 1.3e-5, 2.2e-5, 2.4e-5, 2.9e-5, 3.3e-5, 3.7e-5};
    size_t grp[M] = {0, 0, 1, 1, 1, 2, 2};
    double gd[M] = {0, 0, 1, 1, 1, 2, 2};
    const char *labels[3] = {"7000 rpm: period-1", "7050 rpm: period-3", "7100 rpm: chaotic"};
    double lf[6] = {116.7, 233.3, 117.5, 39.2, 118.3, 236.7},
           la[6] = {1e-6, 2e-7, 9e-7, 3e-7, 8e-7, 4e-7};
    const double *bys[1] = {by};
    spall_report_plot b;
    memset(&b, 0, sizeof b);
    b.kind = SPALL_REPORT_POINTS;
    b.xlabel = "operating.speed (rpm)";
    b.ylabel = "x (m)";
    b.n = M;
    b.x = bx;
    b.nseries = 1;
    b.y = bys;
    b.group = grp;
    b.ngroups = 3;
    b.group_label = labels;
    b.nlines = 2;
    b.line_f = lf;
    b.line_a = la;
    b.line_label = "amplitude of x (m)";
    st = spall_report_plot_encode(&b, &js);
    CHECK_INT("encode sweep points", SPALL_OK, st);
    if (js) {
        CHECK_INT("points: x decodes", M, (long)same_floats(js, "x", 0, bx, M));
        CHECK_INT("points: groups decode to their indices", M,
                  (long)same_floats(js, "group", 0, gd, M));
        CHECK_INT("points: line frequencies decode", 6, (long)same_floats(js, "line_f", 0, lf, 6));
        CHECK_TRUE("points: labels",
                   strstr(js, "\"labels\":[\"7000 rpm: period-1\",\"7050 rpm: period-3\",\"7100 "
                              "rpm: chaotic\"]") != NULL,
                   NULL);
        CHECK_TRUE("points: nlines 2", strstr(js, "\"nlines\":2") != NULL, NULL);
    }
    free(js);

    /* 3b. the same with each group's kept spectrum: within the page's budget every bin as
     * given; a sweep beyond it (300 groups x 2048 bins > 2^19 values) gets min/max pairs of
     * runs of w bins, w = ceil(2048 / (2^19 / 600)) = 3, whose largest value is still the
     * group's peak */
    {
        size_t sn[3] = {4, 0, 3}, so[3] = {0, 4, 4};
        double sdf[3] = {2.5, 0, 2.75}, sd[7] = {1e-6, 3e-6, 2e-6, 5e-7, 4e-6, 1e-6, 2e-7};
        float sf[7];
        for (int i = 0; i < 7; i++)
            sf[i] = (float)sd[i];
        b.spec_n = sn;
        b.spec_df = sdf;
        b.spec_off = so;
        b.spec = sf;
        b.spec_label = "amplitude of x (m)";
        st = spall_report_plot_encode(&b, &js);
        CHECK_INT("encode sweep points with spectra", SPALL_OK, st);
        if (js) {
            CHECK_TRUE("spectra: bins per group [4,0,3], spacing [2.5,0,2.75] Hz, w [1,1,1]",
                       strstr(js, "\"spec_n\":[4,0,3]") && strstr(js, "\"spec_df\":[2.5,0,2.75]") &&
                           strstr(js, "\"spec_w\":[1,1,1]"),
                       NULL);
            CHECK_INT("spectra: the 7 bins decode bit for bit", 7,
                      (long)same_floats(js, "spec", 0, sd, 7));
        }
        free(js);
        enum { G = 300, NB = 2048 };
        size_t *gn = malloc(G * sizeof *gn), *go = malloc(G * sizeof *go);
        double *gf = malloc(G * sizeof *gf);
        size_t *g1 = malloc(G * sizeof *g1);
        const char **gl = malloc(G * sizeof *gl);
        float *big = malloc((size_t)G * NB * sizeof *big);
        double px[G], py[G];
        const double *pys[1] = {py};
        for (size_t g = 0; g < G; g++) {
            gn[g] = NB;
            go[g] = g * NB;
            gf[g] = 1.0;
            g1[g] = g;
            gl[g] = "p";
            px[g] = (double)g;
            py[g] = 0;
            for (size_t k = 0; k < NB; k++)
                big[g * NB + k] = (float)(1e-3 * (1 + (k % 7)) + (k == 1000 + g ? 1.0 : 0.0));
        }
        spall_report_plot sq;
        memset(&sq, 0, sizeof sq);
        sq.kind = SPALL_REPORT_POINTS;
        sq.n = G;
        sq.x = px;
        sq.nseries = 1;
        sq.y = pys;
        sq.group = g1;
        sq.ngroups = G;
        sq.group_label = gl;
        sq.spec_n = gn;
        sq.spec_df = gf;
        sq.spec_off = go;
        sq.spec = big;
        st = spall_report_plot_encode(&sq, &js);
        CHECK_INT("encode 300 groups x 2048 bins", SPALL_OK, st);
        if (js) {
            const char *w = after(js, "spec_w"), *sp = after(js, "spec");
            CHECK_TRUE("beyond the budget: every group in runs of w = 3 bins",
                       w && strncmp(w, "[3,3,3,", 7) == 0, NULL);
            size_t per = 2 * ((NB + 2) / 3), cap = (size_t)G * per + 8;
            float *dec = malloc(cap * sizeof *dec);
            size_t m = sp && dec ? b64_floats(sp + 1, dec, cap) : 0;
            CHECK_INT("beyond the budget: 300 x 2 x ceil(2048 / 3) values (<= 2^19)",
                      (long)(G * per), (long)m);
            int peaks = 0;
            for (size_t g = 0; dec && m == G * per && g < G; g++) {
                float mx = 0;
                size_t at = 0;
                for (size_t k = 0; k < per; k++)
                    if (dec[g * per + k] > mx) {
                        mx = dec[g * per + k];
                        at = k;
                    }
                /* pair c covers bins 3c .. 3c + 2: the peak at bin 1000 + g is in pair
                 * (1000 + g) / 3 */
                if (mx == big[g * NB + 1000 + g] && at / 2 == (1000 + g) / 3) peaks++;
            }
            CHECK_INT("beyond the budget: every group keeps its peak, in its run", G, peaks);
            free(dec);
        }
        free(js);
        free(gn);
        free(go);
        free(gf);
        free(g1);
        free(gl);
        free(big);
        b.spec_n = NULL;
    }

    /* 4. kurtogram bands */
    double r0[1] = {4.75}, r1[3] = {0.31, 2.7, 1.2};
    const double *rows[2] = {r0, r1};
    size_t nbands[2] = {1, 3};
    double levels[2] = {0, 1.585};
    spall_report_plot k;
    memset(&k, 0, sizeof k);
    k.kind = SPALL_REPORT_BANDS;
    k.nrows = 2;
    k.rows = rows;
    k.nbands = nbands;
    k.levels = levels;
    k.fmax = 6000.0;
    st = spall_report_plot_encode(&k, &js);
    CHECK_INT("encode kurtogram bands", SPALL_OK, st);
    if (js) {
        CHECK_INT("bands: row 2 decodes", 3, (long)same_floats(js, "rows", 1, r1, 3));
        CHECK_TRUE("bands: levels and fmax",
                   strstr(js, "\"fmax\":6000,\"levels\":[0,1.585]") != NULL, js);
    }
    free(js);

    /* 5. bad plots are refused, naming the field */
    spall_report_plot bad = b;
    bad.nseries = 0;
    CHECK_INT("nseries = 0 refused", SPALL_EINVAL, spall_report_plot_encode(&bad, &js));
    CHECK_CONTAINS("  message names nseries", spall_last_error(), "nseries = 0");
    CHECK_TRUE("  no output on error", js == NULL, NULL);
    bad = b;
    size_t g2[M] = {0, 0, 1, 7, 1, 2, 2};
    bad.group = g2;
    CHECK_INT("group index out of range refused", SPALL_EINVAL,
              spall_report_plot_encode(&bad, &js));
    CHECK_CONTAINS("  message names the sample and the range", spall_last_error(),
                   "group[3] = 7: valid 0..2");
    bad = b;
    bad.x = NULL;
    CHECK_INT("no x and dx = 0 refused", SPALL_EINVAL, spall_report_plot_encode(&bad, &js));
    CHECK_CONTAINS("  message names dx", spall_last_error(), "dx = 0");
    bad = b;
    bad.kind = (spall_report_plot_kind)7;
    CHECK_INT("kind 7 refused", SPALL_EINVAL, spall_report_plot_encode(&bad, &js));
    k.fmax = 0.0;
    CHECK_INT("bands with fmax = 0 refused", SPALL_EINVAL, spall_report_plot_encode(&k, &js));

    /* 6. the page: uPlot, its licence and the viewer only with a plot */
    char dir[1024], path[1200], png[1200];
    snprintf(dir, sizeof dir, "%s/test_report_plot_out", SPALL_BINARY_DIR);
    snprintf(path, sizeof path, "%s/report.html", dir);
    snprintf(png, sizeof png, "%s/spectrum.png", dir);
    if (!tp_fresh_dir(dir)) {
        printf("FAIL cannot create %s\n", dir);
        return 1;
    }
    FILE *fp = fopen(png, "wb");
    if (fp) {
        fputs("not really a png", fp);
        fclose(fp);
    }
    spall_report *r = NULL;
    spall_report_create("plots", &r);
    CHECK_INT("a plot before any figure refused", SPALL_EINVAL, spall_report_figure_plot(r, &p));
    spall_report_section(r, "Figures");
    spall_report_figure(r, "spectrum", SPALL_PLOT_PNG, "a spectrum");
    p.x = f;
    p.freqs = &fr;
    CHECK_INT("attach the spectrum", SPALL_OK, spall_report_figure_plot(r, &p));
    CHECK_INT("a second plot on the same figure refused", SPALL_EINVAL,
              spall_report_figure_plot(r, &p));
    spall_report_figure(r, "orbit", SPALL_PLOT_PNG, "an orbit");
    CHECK_INT("an encoded plot with \"</\" refused", SPALL_EINVAL,
              spall_report_figure_plot_encoded(r, "{\"kind\":\"</script>\"}"));
    st = spall_report_write(r, path);
    spall_report_free(r);
    CHECK_INT("page written", SPALL_OK, st);
    size_t n = 0;
    char *h = tp_read_file(path, &n);
    if (h) {
        CHECK_TRUE("page: one plot expected",
                   strstr(h, "data-plots=\"pending\" data-plots-expected=\"1\"") != NULL, NULL);
        CHECK_INT("page: one JSON script", 1, tp_count(h, "<script type=\"application/json\""));
        CHECK_TRUE("page: the plot's host",
                   strstr(h, "<div class=\"iplot\" data-plot=\"0\"></div>") != NULL, NULL);
        CHECK_TRUE("page: uPlot 1.6.32 embedded",
                   strstr(h, "var uPlot=function()") != NULL && strstr(h, "uPlot 1.6.32") != NULL,
                   NULL);
        CHECK_TRUE("page: uPlot's MIT licence",
                   strstr(h, "Copyright (c) 2022 Leon Sorokin") != NULL &&
                       strstr(h, "Permission is hereby granted, free of charge") != NULL,
                   NULL);
        CHECK_TRUE("page: the viewer", strstr(h, "window.spallPlots = plots") != NULL, NULL);
        CHECK_TRUE(
            "page: the static picture stays",
            strstr(h, "<div class=\"static\"><a href=\"spectrum.png\"><img src=\"spectrum.png\"") !=
                NULL,
            NULL);
        CHECK_TRUE("page: no src/href to the network",
                   strstr(h, "src=\"http") == NULL && strstr(h, "href=\"http") == NULL, NULL);
        CHECK_TRUE("page: no <script src", strstr(h, "<script src") == NULL, NULL);
    }
    free(h);
    r = NULL;
    spall_report_create("no plots", &r);
    spall_report_figure(r, "spectrum", SPALL_PLOT_PNG, "a spectrum");
    spall_report_write(r, path);
    spall_report_free(r);
    h = tp_read_file(path, &n);
    CHECK_TRUE("page without plots: no uPlot, no viewer",
               h && strstr(h, "uPlot") == NULL && strstr(h, "spallPlots") == NULL, NULL);
    printf("page without plots: %zu bytes\n", n);
    CHECK_TRUE("page without plots stays small (< 16 kB)", h && n < 16384, NULL);
    free(h);
    return check_summary();
}
