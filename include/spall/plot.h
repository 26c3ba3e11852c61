/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: figures drawn with PLplot (cairo PNG/PDF drivers and PLplot's own SVG driver).
 *
 * A figure is described by a spall_figure (output path base, formats, size, title, axis
 * labels with units, legend names); each plot type is one function that takes plain arrays
 * and renders the figure once per requested format: path_base + ".png", ".svg", ".pdf".
 *
 * Threading: PLplot keeps global state and is NOT thread-safe. Call these functions from
 * one thread only (spall plots after a run, never inside a parallel sweep). Each call is
 * self-contained: it makes its own PLplot stream, initialises it, draws, and ends it
 * (plmkstrm/plsstrm/plinit/plend1), so no state leaks from one figure to the next.
 * The calls are quiet: nothing is printed; errors are returned as spall_status with the
 * message in spall_last_error(). See docs/parts/plot.md. */
#ifndef SPALL_PLOT_H
#define SPALL_PLOT_H

#include <stddef.h>

#include "export.h"
#include "kinematics.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Output format bits of spall_figure.formats. */
#define SPALL_PLOT_PNG 0x1u /* raster, PLplot pngcairo driver           */
#define SPALL_PLOT_SVG 0x2u /* vector, PLplot svg driver (real <text>)  */
#define SPALL_PLOT_PDF 0x4u /* vector, PLplot pdfcairo driver           */
#define SPALL_PLOT_ALL (SPALL_PLOT_PNG | SPALL_PLOT_SVG | SPALL_PLOT_PDF)

/* Everything a figure needs besides its data. Strings are borrowed (not copied, not freed). */
typedef struct spall_figure {
    const char *path_base;    /* output path without extension, e.g. "out/spectrum" (required) */
    unsigned formats;         /* SPALL_PLOT_* bits                        (PNG | SVG)          */
    int width, height;        /* size in pixels (SVG/PDF: points)         (1000 x 650)         */
    const char *title;        /* figure title                             ("")                 */
    const char *xlabel;       /* x-axis label with unit, "time t (s)"     ("")                 */
    const char *ylabel;       /* y-axis label with unit                   ("")                 */
    const char *const *names; /* legend entry per series; NULL = no legend (NULL)              */
    int log_y;                /* 1 = logarithmic y axis (spectra)         (0)                  */
    double xmin, xmax;        /* x limits; xmin >= xmax = automatic       (0, 0)               */
    double ymin, ymax;        /* y limits; ymin >= ymax = automatic       (0, 0)               */
    double font_scale;        /* multiplies PLplot's default text height  (1.0)                */
    const char *file[3];      /* the file each format (PNG, SVG, PDF) is drawn into, or NULL:
                                 path_base + extension (NULL). Output folders give their
                                 temporaries here (spall_temp_create, spall_afile_tmp_path) */
} spall_figure;

/* A vertical marker line in a spectrum, e.g. 2 x BPFO. */
typedef struct spall_plot_mark {
    double freq;    /* Hz                                         */
    char label[24]; /* drawn next to the line, e.g. "2xBPFO"      */
    int family;     /* index of the family (SPALL_MARK_* bit number), picks the colour */
} spall_plot_mark;

/* Families of characteristic frequencies for spall_plot_marks_bearing(). */
#define SPALL_MARK_SHAFT 0x01u
#define SPALL_MARK_FTF 0x02u
#define SPALL_MARK_BPFO 0x04u
#define SPALL_MARK_BPFI 0x08u
#define SPALL_MARK_BSF 0x10u /* BSF harmonics; its 2nd harmonic is labelled "2xBSF" */
#define SPALL_MARK_ALL 0x1Fu

/* A shaded fault band of a spectrum (as MATLAB's faultBands draws them): the tolerance
 * window of a fault frequency's harmonic, or of one of its sidebands, in which the diagnosis
 * searches its line. */
typedef struct spall_plot_fault_band {
    double lo, hi;  /* band edges, Hz                                              */
    double centre;  /* k F, or k F -+ s for the lower / upper sideband, Hz          */
    int family;     /* SPALL_MARK_* bit number of F (the colour)                   */
    int harmonic;   /* k                                                          */
    int sideband;   /* 0: the harmonic; -1, +1: its lower, upper sideband          */
} spall_plot_fault_band;

/* Fault bands for the families FTF, BPFO, BPFI and BSF among `families` (the shaft has
 * none), harmonics k = 1..nharm whose centre lies in (0, fmax]: [k F (1 - tol), k F (1 + tol)]
 * (the diagnosis's window of the harmonic, spall_diag_options.tol), and the sidebands the
 * diagnosis searches, k BPFI -+ f_shaft and, for even k, k BSF -+ FTF (k BSF = (k/2) x 2xBSF),
 * each [c - tol s, c + tol s] for spacing s. Sorted by centre; at most cap, *n_out the count. */
SPALL_API spall_status spall_plot_fault_bands(const spall_freqs *fr, unsigned families, int nharm,
                                              double tol, double fmax, spall_plot_fault_band *out,
                                              size_t cap, size_t *n_out);

/* Set every field of a figure to its default (path_base NULL: the caller must set it). */
SPALL_API void spall_figure_init(spall_figure *fig);

/* An axis label as shown: a dimensionless unit written "(1)" or "(1)^2" (an output whose
 * unit is 1, e.g. a slip ratio) is dropped with the space before it; other text is kept.
 * out holds at most cap - 1 characters. */
SPALL_API void spall_axis_label(const char *label, char *out, size_t cap);

/* Parse a comma-separated format list ("png,svg,pdf" or "all") into SPALL_PLOT_* bits. */
SPALL_API spall_status spall_plot_formats_parse(const char *text, unsigned *out);

/* Markers for the bearing's characteristic frequencies and harmonics 1..nharm that lie in
 * (0, fmax]: labels "BPFO", "2xBPFO", ..., "shaft", "2xshaft", "FTF", "BSF", "2xBSF".
 * Writes at most cap marks, sorted by frequency; *n_out gets the count. */
SPALL_API spall_status spall_plot_marks_bearing(const spall_freqs *fr, unsigned families, int nharm,
                                                double fmax, spall_plot_mark *out, size_t cap,
                                                size_t *n_out);

/* Time histories: nseries series y[s][0..n-1] against the shared axis t[0..n-1] (one panel,
 * legend from fig->names). Long series are reduced to min/max per pixel column. */
SPALL_API spall_status spall_plot_time_history(const spall_figure *fig, const double *t, size_t n,
                                               const double *const *y, size_t nseries);

/* Time histories as above, with dashed vertical lines at marks[0..nmarks-1] (same axis as
 * t), each labelled labels[k] (labels may be NULL): e.g. the entry and exit of a spall. */
SPALL_API spall_status spall_plot_marked_lines(const spall_figure *fig, const double *t, size_t n,
                                               const double *const *y, size_t nseries,
                                               const double *marks, const char *const *labels,
                                               size_t nmarks);

/* Phase trajectory: displacement x against velocity v (n points, drawn as a line). */
SPALL_API spall_status spall_plot_phase(const spall_figure *fig, const double *x, const double *v,
                                        size_t n);

/* Shaft-centre orbit: x against y with equal scales on both axes (n points, a line). */
SPALL_API spall_status spall_plot_orbit(const spall_figure *fig, const double *x, const double *y,
                                        size_t n);

/* Amplitude or envelope spectrum amp[0..n-1] at freq[0..n-1] (Hz), with vertical labelled
 * marker lines (marks may be NULL when nmarks = 0). fig->log_y gives a log amplitude axis. */
SPALL_API spall_status spall_plot_spectrum(const spall_figure *fig, const double *freq,
                                           const double *amp, size_t n,
                                           const spall_plot_mark *marks, size_t nmarks);

/* spall_plot_spectrum with the fault bands (bands may be NULL when nbands = 0) shaded under
 * the spectrum in their family's colour, translucent, clipped to the x range. */
SPALL_API spall_status spall_plot_spectrum_bands(const spall_figure *fig, const double *freq,
                                                 const double *amp, size_t n,
                                                 const spall_plot_mark *marks, size_t nmarks,
                                                 const spall_plot_fault_band *bands,
                                                 size_t nbands);

/* Poincare map: n points (x[i], y[i]) as a scatter of small dots. */
SPALL_API spall_status spall_plot_poincare(const spall_figure *fig, const double *x,
                                           const double *y, size_t n);

/* Bifurcation diagram: n points (param[i], value[i]), e.g. 200 speeds x 100 Poincare points.
 * The points are binned onto a grid of 2 x 2 pixel cells and each column's runs of occupied
 * cells are drawn once as filled rectangles (see docs/parts/plot.md), so the file size
 * depends on the picture, not on n (10^6 points are fine in SVG). */
SPALL_API spall_status spall_plot_bifurcation(const spall_figure *fig, const double *param,
                                              const double *value, size_t n);

/* Kurtogram colour map: nlevel rows; row r has nbands[r] equal bands spanning 0..fmax Hz with
 * spectral kurtosis rows[r][0..nbands[r]-1]. levels[r] labels row r (e.g. 0, 1, 1.6, 2, ...;
 * NULL = 0, 1, 2, ...). Level 0 is drawn at the top; a colour bar shows the kurtosis scale. */
SPALL_API spall_status spall_plot_kurtogram(const spall_figure *fig, const double *const *rows,
                                            const size_t *nbands, size_t nlevel,
                                            const double *levels, double fmax);

/* The band an analysis demodulated, marked on its kurtogram: [lo, hi] Hz, outlined on the
 * row of the level nearest `level` (none when level < 0), a dashed line at the high-pass
 * frequency hp (none when hp <= 0), and the subtitle naming it; `method` (may be NULL)
 * names the analysis whose map it is. */
typedef struct spall_plot_band {
    double lo, hi, level, hp;
    const char *method;
} spall_plot_band;

/* spall_plot_kurtogram with the band used marked (used may be NULL: as above). */
SPALL_API spall_status spall_plot_kurtogram_band(const spall_figure *fig, const double *const *rows,
                                                 const size_t *nbands, size_t nlevel,
                                                 const double *levels, double fmax,
                                                 const spall_plot_band *used);

/* Load distribution (polar): element k at angle psi[k] (rad, from the load line, counted
 * counter-clockwise; the load line points down) carries load q[k] (N, >= 0). */
SPALL_API spall_status spall_plot_load_polar(const spall_figure *fig, const double *psi,
                                             const double *q, size_t z);

/* Contact force against time, one series per element: force[k][0..n-1] (N) at t[0..n-1] (s).
 * Without fig->names the legend reads "element 1" ... "element nelem". */
SPALL_API spall_status spall_plot_contact_forces(const spall_figure *fig, const double *t, size_t n,
                                                 const double *const *force, size_t nelem);

/* RMS against speed: nseries series rms[s][0..n-1] at speed[0..n-1] (lines with markers). */
SPALL_API spall_status spall_plot_rms_speed(const spall_figure *fig, const double *speed, size_t n,
                                            const double *const *rms, size_t nseries);

/* One entry of the plot-type registry (for "list available" and docs). */
typedef struct spall_plot_type {
    const char *name;        /* "spectrum", "bifurcation", ...                */
    const char *description; /* one line                                      */
} spall_plot_type;

/* Number of plot types. */
SPALL_API size_t spall_plot_type_count(void);

/* The i-th plot type (NULL when out of range). */
SPALL_API const spall_plot_type *spall_plot_type_get(size_t i);

#ifdef __cplusplus
}
#endif

#endif
