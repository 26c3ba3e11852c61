/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: a one-page HTML report (report.html) that opens from disk with no server and no
 * network: one file with its CSS inline, no external scripts or fonts; figures are
 * referenced by relative path (PNG or SVG through <img>).
 *
 * Build a report by adding items in order: sections (headings), paragraphs, key/value
 * rows (consecutive rows form one table), tables, preformatted text, figures with
 * captions, and notes (info, warning, verdict). All text is HTML-escaped. Then write it
 * atomically (a temporary file in the same folder, renamed over the target). A figure
 * can carry its data (spall_report_figure_plot): the page then shows it as an
 * interactive plot drawn by the vendored uPlot library, inlined into the page with its
 * licence. See docs/parts/plot.md, "Report layout" and "Interactive report". */
#ifndef SPALL_REPORT_H
#define SPALL_REPORT_H

#include <stddef.h>

#include "export.h"
#include "kinematics.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct spall_report spall_report;

/* Kinds of note. */
typedef enum spall_report_note_kind {
    SPALL_NOTE_INFO = 0,    /* plain remark                              */
    SPALL_NOTE_WARNING = 1, /* something the reader must not miss        */
    SPALL_NOTE_VERDICT = 2  /* the diagnosis verdict, shown prominently  */
} spall_report_note_kind;

/* New empty report with a page title (copied). *out is owned by the caller (free it with
 * spall_report_free). */
SPALL_API spall_status spall_report_create(const char *title, spall_report **out);

/* Free a report; NULL is a no-op. */
SPALL_API void spall_report_free(spall_report *r);

/* Start a new section with a heading; it also gets an entry in the page's contents. */
SPALL_API spall_status spall_report_section(spall_report *r, const char *heading);

/* A paragraph of text. */
SPALL_API spall_status spall_report_paragraph(spall_report *r, const char *text);

/* One key/value row; consecutive rows form one two-column table. */
SPALL_API spall_status spall_report_kv(spall_report *r, const char *key, const char *value);

/* One key/value row with a printf-style value. */
SPALL_API spall_status spall_report_kvf(spall_report *r, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* A table of nrows x ncols cells given row-major (cells[i * ncols + j]; NULL = empty);
 * header != 0 makes row 0 the header row. caption may be NULL. */
SPALL_API spall_status spall_report_table(spall_report *r, const char *caption, size_t nrows,
                                          size_t ncols, const char *const *cells, int header);

/* Preformatted text (e.g. the case file), with an optional caption (NULL = none). */
SPALL_API spall_status spall_report_pre(spall_report *r, const char *caption, const char *text);

/* A figure: base is the figure's path relative to the report's folder without extension
 * (as given to spall_figure.path_base, minus the folder), formats the SPALL_PLOT_* bits
 * that were written. The page shows the PNG (or else the SVG) and links every format. */
SPALL_API spall_status spall_report_figure(spall_report *r, const char *base, unsigned formats,
                                           const char *caption);

/* Kinds of interactive plot (spall_report_plot.kind). */
typedef enum spall_report_plot_kind {
    SPALL_REPORT_LINES = 0,  /* series y_k(x) over one ascending x: spectra, time histories   */
    SPALL_REPORT_POINTS = 1, /* (x_i, y_i) pairs: orbits, Poincare maps, bifurcation diagrams */
    SPALL_REPORT_BANDS = 2   /* rows of adjacent frequency bands coloured by value: kurtogram */
} spall_report_plot_kind;

/* The data of an interactive plot (zoom, pan, cursor readout, marker layers; see
 * docs/parts/plot.md, "Interactive report"). Arrays are borrowed for the call only: the
 * values are copied into the page as float32 (little-endian, base64). Unused fields are 0
 * or NULL (memset the struct to 0, then fill what the kind needs). */
typedef struct spall_report_plot {
    spall_report_plot_kind kind;
    const char *xlabel, *ylabel; /* axis labels with units                                   */
    const char *vlabel;          /* BANDS: the colour quantity                               */
    /* LINES and POINTS */
    size_t n;                 /* samples per series                                          */
    const double *x;          /* [n] abscissa; NULL: x0 + i dx (stored exactly, in double)   */
    double x0, dx;            /* the uniform abscissa when x is NULL                         */
    size_t nseries;           /* 1..8                                                        */
    const double *const *y;   /* [nseries][n]; POINTS: series k plots y[k] against x         */
    const char *const *names; /* [nseries] series names, or NULL                             */
    int logy;                 /* LINES: open with a logarithmic amplitude axis               */
    int path;                 /* POINTS: join consecutive points (orbit, phase trajectory)   */
    int equal;                /* POINTS: equal scales on both axes (orbit)                   */
    const spall_freqs *freqs; /* LINES over frequency (Hz): fault-frequency layers, or NULL  */
    double tol;               /* relative half-width of the tolerance band of each marker    */
    const char *note;         /* shown under the plot (e.g. what was left out), or NULL      */
    double view_x0, view_x1;  /* the x range shown first and on reset (equal: all the data)  */
    /* POINTS of a sweep: group[i] is the sweep point of sample i (0..ngroups-1); a click
     * on a sample shows its group's label, its samples (y[0] against y[1]) and its
     * strongest spectral lines (nlines per group, frequency line_f in Hz, amplitude line_a) */
    const size_t *group;            /* [n] or NULL                                     */
    size_t ngroups;                 /* sweep points (groups)                            */
    const char *const *group_label; /* [ngroups]                                       */
    size_t nlines;                  /* lines per group (0 = none)                      */
    const double *line_f, *line_a;  /* [ngroups * nlines]; line_f 0 = no line          */
    const char *line_label;         /* the amplitude's label with unit                 */
    /* and each group's amplitude spectrum, drawn on a click as an interactive lines plot
     * (zoom, readout, log toggle): spec_n[g] bins from 0 Hz at spacing spec_df[g] Hz in
     * spec + spec_off[g] (spec_n[g] = 0: none). The page keeps at most
     * SPALL_REPORT_SPECTRUM_BUDGET values of all groups together: above that, a long
     * spectrum is reduced to the minimum and maximum of each run of adjacent bins (one
     * per column of the page's budget share, at least 64 columns). */
    const size_t *spec_n;   /* [ngroups] or NULL                                */
    const double *spec_df;  /* [ngroups]                                        */
    const size_t *spec_off; /* [ngroups]                                        */
    const float *spec;      /* the bins of every group                          */
    const char *spec_label; /* the amplitude's label with unit                  */
    /* BANDS: row r holds nbands[r] bands of width fmax / nbands[r], at level levels[r] */
    size_t nrows;
    const size_t *nbands;
    const double *const *rows;
    const double *levels;
    double fmax; /* Hz */
} spall_report_plot;

/* Values of the sweep spectra a page embeds at most (spall_report_plot.spec_n): float32 in
 * base64, about 5.3 bytes each, so about 2.8 MB of page. */
#define SPALL_REPORT_SPECTRUM_BUDGET ((size_t)1 << 19)

/* Make the figure added last interactive: the page draws p with the vendored uPlot
 * library (embedded into the page, no network) and keeps the figure's PNG/SVG for print
 * and for browsers without JavaScript. At most one plot per figure. */
SPALL_API spall_status spall_report_figure_plot(spall_report *r, const spall_report_plot *p);

/* The page's encoding of p (the JSON that viewer.js reads; its layout belongs to this
 * version of spall), for a caller that draws a figure before it builds the report: *json
 * is owned by the caller (free()). */
SPALL_API spall_status spall_report_plot_encode(const spall_report_plot *p, char **json);

/* spall_report_figure_plot with p already encoded by spall_report_plot_encode (copied). */
SPALL_API spall_status spall_report_figure_plot_encoded(spall_report *r, const char *json);

/* on = 0: the page gets no <script> at all (`--no-js`): the figures are the static
 * pictures, plots given with spall_report_figure_plot are left out, and <body> carries no
 * image-load check. Default on. */
SPALL_API void spall_report_set_scripts(spall_report *r, int on);

/* A note of the given kind. */
SPALL_API spall_status spall_report_note(spall_report *r, spall_report_note_kind kind,
                                         const char *text);

/* The standard table of bearing frequencies: one row each for shaft, FTF, BPFO, BPFI, BSF
 * and 2xBSF with the value in Hz and the order (multiple of the shaft frequency). */
SPALL_API spall_status spall_report_freqs_table(spall_report *r, const char *caption,
                                                const spall_freqs *fr);

/* Write the page to path atomically (temporary file + rename). Figures whose files are
 * missing next to path are flagged on the page. */
SPALL_API spall_status spall_report_write(const spall_report *r, const char *path);

#ifdef __cplusplus
}
#endif

#endif
