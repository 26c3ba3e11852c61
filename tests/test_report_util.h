/* Shared by test_report.c and test_report_chromium.c: writes a report with every kind of
 * item (the page that `spall simulate` will write: case, bearing frequencies, diagnosis,
 * counters, figures), with real figures rendered by the plot module. */
#ifndef SPALL_TEST_REPORT_UTIL_H
#define SPALL_TEST_REPORT_UTIL_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "spall/plot.h"
#include "spall/report.h"
#include "test_plot_util.h"

/* The figures the report shows (relative to its folder). */
static const char *const tr_figs[3] = {"spectrum", "orbit", "my bifurcation"};

/* Render the three figures into dir and write dir/report.html. Returns the status of the
 * last step; the page has 5 sections, a 7-row frequency table (header + 6) and one
 * figure whose files are missing ("nothere"). */
static inline spall_status tr_build(const char *dir, const char *path)
{
    char base[3][1200];
    for (int i = 0; i < 3; i++)
        snprintf(base[i], sizeof base[i], "%s/%s", dir, tr_figs[i]);
    /* seed S0 outer-race spectrum (Zhao et al. 2019 Table 2): peaks at BPFO = 717.702 Hz harmonics */
    enum { N = 3001 };
    static double f[N], a[N], ox[N], oy[N], bp[200 * 50], bv[200 * 50];
    for (int i = 0; i < N; i++) {
        f[i] = i;
        a[i] = 1e-3;
        for (int k = 1; k <= 4; k++) {
            double u = (f[i] - k * 717.702) / 2.0;
            a[i] += 1.0 / (k * (1.0 + u * u));
        }
        double t = i * 1e-4;
        ox[i] = 1e-5 * cos(2 * 3.14159265358979 * 200 * t);
        oy[i] = 0.6e-5 * sin(2 * 3.14159265358979 * 200 * t);
    }
    for (int i = 0; i < 200; i++) {
        double r = 2.8 + 1.2 * i / 199.0, x = 0.3183;
        for (int k = 0; k < 300; k++)
            x = r * x * (1 - x);
        for (int k = 0; k < 50; k++) {
            x = r * x * (1 - x);
            bp[i * 50 + k] = r;
            bv[i * 50 + k] = x;
        }
    }
    spall_freqs fr;
    memset(&fr, 0, sizeof fr);
    fr.shaft = 200.0, fr.ftf = 79.745, fr.bpfo = 717.702, fr.bpfi = 1082.298, fr.bsf = 473.44,
    fr.bsf2 = 946.88;
    spall_plot_mark m[64];
    size_t nm = 0;
    spall_plot_marks_bearing(&fr, SPALL_MARK_ALL, 2, 3000.0, m, 64, &nm);
    spall_figure fig;
    spall_figure_init(&fig);
    fig.width = 900;
    fig.height = 560;
    fig.path_base = base[0];
    fig.title = "Envelope spectrum";
    fig.xlabel = "frequency f (Hz)";
    fig.ylabel = "amplitude (m/s#u2#d)";
    spall_status st = spall_plot_spectrum(&fig, f, a, N, m, nm);
    if (st != SPALL_OK) return st;
    spall_figure_init(&fig);
    fig.width = fig.height = 600;
    fig.path_base = base[1];
    fig.title = "Shaft-centre orbit";
    fig.xlabel = "x (m)";
    fig.ylabel = "y (m)";
    st = spall_plot_orbit(&fig, ox, oy, N);
    if (st != SPALL_OK) return st;
    spall_figure_init(&fig);
    fig.path_base = base[2];
    fig.formats = SPALL_PLOT_ALL;
    fig.title = "Bifurcation diagram";
    fig.xlabel = "r (-)";
    fig.ylabel = "x (-)";
    st = spall_plot_bifurcation(&fig, bp, bv, 200 * 50);
    if (st != SPALL_OK) return st;

    spall_report *r = NULL;
    st = spall_report_create("Outer race <2 mm> & \"co\"", &r);
    if (st != SPALL_OK) return st;
    spall_report_section(r, "Case");
    spall_report_pre(r, "case file",
                     "[bearing]\nname = 6002\n# defect < 2 mm & outer\n[run]\nspeed = 12000 rpm\n");
    spall_report_section(r, "Bearing frequencies");
    const char *cells[7 * 3] = {"frequency", "Hz",       "order", "shaft", "200",     "1",
                                "FTF",       "79.745",   "0.399", "BPFO",  "717.702", "3.589",
                                "BPFI",      "1082.298", "5.411", "BSF",   "473.44",  "2.367",
                                "2xBSF",     "946.88",   "4.734"};
    spall_report_table(r, "Seed S0 Table 2, 12 000 rpm", 7, 3, cells, 1);
    spall_report_section(r, "Diagnosis");
    spall_report_note(r, SPALL_NOTE_VERDICT, "outer-race defect: BPFO and 3 harmonics stand out");
    spall_report_kv(r, "BPFO peak", "717.7 Hz, 29 dB above the median");
    spall_report_kvf(r, "harmonics found", "%d of %d", 3, 4);
    spall_report_note(r, SPALL_NOTE_WARNING, "synthetic signal <test>");
    spall_report_section(r, "Counters");
    spall_report_kvf(r, "steps", "%ld", 123456L);
    spall_report_kvf(r, "rhs calls", "%ld", 493824L);
    spall_report_kvf(r, "wall time", "%.3f s", 1.234);
    spall_report_section(r, "Figures");
    spall_report_paragraph(r, "Click a figure for the full-size file.");
    spall_report_figure(r, tr_figs[0], SPALL_PLOT_PNG | SPALL_PLOT_SVG,
                        "Envelope spectrum with BPFO marked");
    spall_report_figure(r, tr_figs[1], SPALL_PLOT_PNG | SPALL_PLOT_SVG, "Shaft-centre orbit");
    spall_report_figure(r, tr_figs[2], SPALL_PLOT_ALL,
                        "Bifurcation diagram (file name with a space)");
    spall_report_figure(r, "nothere", SPALL_PLOT_PNG, "A figure that was not rendered");
    spall_report_note(r, SPALL_NOTE_INFO, "end of report");
    st = spall_report_write(r, path);
    spall_report_free(r);
    return st;
}

#endif
