/* spall plot internals: the figure engine (src/plot/figure.c) used by the plot types
 * (src/plot/plots.c), and the layout constants that the tests also read. Not installed. */
#ifndef SPALL_PLOT_IMPL_H
#define SPALL_PLOT_IMPL_H

#include <stddef.h>

#include "spall/plot.h"

/* Standard viewport in normalised page coordinates (chosen: room for a title above, tick
 * labels and an axis label below and to the left). */
#define SPALL_PLOT_VP_X0 0.10
#define SPALL_PLOT_VP_X1 0.97
#define SPALL_PLOT_VP_Y0 0.12
#define SPALL_PLOT_VP_Y1 0.90
/* Right edge when a colour bar sits right of the plot (kurtogram). */
#define SPALL_PLOT_VP_X1_BAR 0.84

/* Spectrum marker labels are drawn this fraction of the x range left of their line. */
#define SPALL_PLOT_MARK_GAP 0.002

/* Bifurcation and Poincare binning cell, in pixels (chosen: a 2 x 2 pixel dot is the
 * smallest mark that stays visible in a 1000-pixel PNG). */
#define SPALL_PLOT_CELL_PX 2

/* Colour map 0 indices (palette in figure.c). */
#define SPALL_PLOT_NCOL0 21
/* Tiers of marker labels in a spectrum (chosen: three fit above the tallest line). */
#define SPALL_PLOT_MARK_TIERS 3
#define SPALL_PLOT_COL_BG 0
#define SPALL_PLOT_COL_AXES 1
#define SPALL_PLOT_COL_GRID 2
#define SPALL_PLOT_COL_GREY 3
#define SPALL_PLOT_COL_SERIES 4
#define SPALL_PLOT_COL_CLOUD 14
#define SPALL_PLOT_COL_MARK 15 /* + family bit number */
#define SPALL_PLOT_COL_BAND 20 /* fault bands: set to the family's colour, translucent */
/* Opacity of a shaded fault band (chosen: the spectrum and the marker lines stay readable
 * through it; two overlapping bands read darker). */
#define SPALL_PLOT_BAND_ALPHA 0.18

/* What a draw function knows about the page being drawn. */
typedef struct spall_plot_page {
    unsigned format;   /* SPALL_PLOT_PNG, _SVG or _PDF */
    int width, height; /* px */
    double scale;      /* text scale */
} spall_plot_page;

typedef spall_status (*spall_plot_draw_fn)(const spall_figure *fig, const spall_plot_page *pg,
                                           const void *data);

/* Validate fig and draw it once per requested format (see figure.c). */
spall_status spall_plot_render(const spall_figure *fig, spall_plot_draw_fn draw, const void *data);

/* Colour-map-0 index of series s. */
int spall_plot_series_color(size_t s);

/* Widen [lo, hi] to cover the finite values of v (lo > hi on entry: start empty). */
void spall_plot_auto_range(const double *v, size_t n, double *lo, double *hi);

/* The largest finite y[i] (>= 0) whose x[i] lies in [xlo, xhi]: a spectrum's amplitude axis
 * follows what is plotted, not a peak outside the window; 0 when none. */
double spall_plot_visible_max(const double *x, const double *y, size_t n, double xlo, double xhi);

/* Pad [lo, hi] by pad * width on both sides; an empty range becomes a small one. */
void spall_plot_fix_range(double *lo, double *hi, double pad);

/* Viewport, window, grid, box, title and axis labels. */
void spall_plot_frame(const spall_figure *fig, const spall_plot_page *pg, double xmin, double xmax,
                      double ymin, double ymax, int logy, int equal, double vp_x1);

/* Legend, top right (left = 0) or top left inside the viewport. */
void spall_plot_legend(const spall_plot_page *pg, const char *const *names, size_t n,
                       const int *colors, int symbols, int left);

/* Line through finite points; NaN/inf break it. */
void spall_plot_line_finite(const double *x, const double *y, size_t n);

/* Line with ascending x, min/max-decimated to ncols pixel columns over [xmin, xmax]. */
spall_status spall_plot_line_sorted(const double *x, const double *y, size_t n, double xmin,
                                    double xmax, int ncols);

/* Line along a path, thinned to half-pixel steps (sx, sy: pixels per world unit). */
spall_status spall_plot_line_path(const double *x, const double *y, size_t n, double sx, double sy);

/* Pixel columns of the viewport [vp_x0, vp_x1]. */
int spall_plot_ncols(const spall_plot_page *pg, double vp_x0, double vp_x1);

#endif
