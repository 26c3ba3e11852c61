/* spall: the figure engine over PLplot (see include/spall/plot.h, docs/parts/plot.md).
 *
 * One call of render() draws one figure in every requested format. Per format it
 *   1. builds the file name (fig->file[k], or path_base + ".png" / ".svg" / ".pdf") and checks
 *      that the file can be created, so that PLplot's driver never meets an unwritable path
 *      (PLplot would print and exit() there);
 *   2. makes a fresh PLplot stream (plmkstrm), selects the device (pngcairo, svg, pdfcairo),
 *      file and page size, loads spall's palette, plinit;
 *   3. calls the plot type's draw function, which uses the helpers below (frame, legend,
 *      thinned lines, binned point clouds);
 *   4. ends the stream with plend1, which frees it and returns to stream 0.
 * PLplot's abort messages go to a handler that records them (no stderr output); its exit
 * handler, a last resort that valid input never reaches, longjmps back here so that the
 * library never exits. PLplot is not thread-safe: one figure is drawn at a time, under one
 * process-wide mutex (threads of a batch analysis draw their figures in turn). */
#include "plot/plot_impl.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <plplot.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pthread_mutex_t plot_lock = PTHREAD_MUTEX_INITIALIZER;
static jmp_buf plot_jmp;
static volatile int plot_armed = 0;
static char plot_msg[512];
static int plot_aborted = 0;

static int plot_exit_handler(PLCHAR_VECTOR msg)
{
    if (!plot_msg[0]) snprintf(plot_msg, sizeof plot_msg, "%s", msg ? msg : "");
    if (plot_armed) longjmp(plot_jmp, 1);
    return 1;
}

static void plot_abort_handler(PLCHAR_VECTOR msg)
{
    if (!plot_msg[0]) snprintf(plot_msg, sizeof plot_msg, "%s", msg ? msg : "");
    plot_aborted = 1;
}

/* spall's palette for colour map 0 (chosen: white page, black axes, light grid, the ten
 * "tableau" colours for series, one dark blue for point clouds, one colour per marker
 * family). */
static const unsigned char palette[SPALL_PLOT_NCOL0][3] = {
    {255, 255, 255}, /* 0 background */
    {0, 0, 0},       /* 1 axes, text */
    {221, 221, 221}, /* 2 grid */
    {120, 120, 120}, /* 3 mid grey */
    {31, 119, 180},  /* 4 series 0: blue */
    {214, 39, 40},   /* 5 red */
    {44, 160, 44},   /* 6 green */
    {255, 127, 14},  /* 7 orange */
    {148, 103, 189}, /* 8 purple */
    {140, 86, 75},   /* 9 brown */
    {227, 119, 194}, /* 10 pink */
    {23, 190, 207},  /* 11 cyan */
    {188, 189, 34},  /* 12 olive */
    {70, 70, 70},    /* 13 dark grey */
    {20, 45, 110},   /* 14 point clouds: dark blue */
    {85, 85, 85},    /* 15 marks: shaft */
    {148, 103, 189}, /* 16 marks: FTF */
    {214, 39, 40},   /* 17 marks: BPFO */
    {44, 160, 44},   /* 18 marks: BPFI */
    {230, 110, 0},   /* 19 marks: BSF */
    {230, 230, 230}, /* 20 fault bands: reset per band to the family's colour (plscol0a) */
};

int spall_plot_series_color(size_t s)
{
    return SPALL_PLOT_COL_SERIES + (int)(s % 10);
}

static const char *format_ext(unsigned f)
{
    return f == SPALL_PLOT_PNG ? "png" : f == SPALL_PLOT_SVG ? "svg" : "pdf";
}

static const char *format_dev(unsigned f)
{
    return f == SPALL_PLOT_PNG ? "pngcairo" : f == SPALL_PLOT_SVG ? "svg" : "pdfcairo";
}

void spall_figure_init(spall_figure *fig)
{
    if (!fig) return;
    memset(fig, 0, sizeof *fig);
    fig->path_base = NULL;
    fig->formats = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    fig->width = 1000;
    fig->height = 650;
    fig->title = "";
    fig->xlabel = "";
    fig->ylabel = "";
    fig->font_scale = 1.0;
}

spall_status spall_plot_formats_parse(const char *text, unsigned *out)
{
    if (!text || !out) return SPALL_ERROR(SPALL_EINVAL, "plot formats: NULL argument");
    unsigned bits = 0;
    const char *p = text;
    while (*p) {
        const char *q = p;
        while (*q && *q != ',')
            q++;
        size_t len = (size_t)(q - p);
        while (len && p[0] == ' ')
            p++, len--;
        while (len && p[len - 1] == ' ')
            len--;
        if (len == 3 && strncmp(p, "png", 3) == 0)
            bits |= SPALL_PLOT_PNG;
        else if (len == 3 && strncmp(p, "svg", 3) == 0)
            bits |= SPALL_PLOT_SVG;
        else if (len == 3 && strncmp(p, "pdf", 3) == 0)
            bits |= SPALL_PLOT_PDF;
        else if (len == 3 && strncmp(p, "all", 3) == 0)
            bits |= SPALL_PLOT_ALL;
        else
            return SPALL_ERROR(
                SPALL_EINVAL,
                "plot formats \"%s\": unknown format \"%.*s\" (valid: png, svg, pdf, all)", text,
                (int)len, p);
        p = *q ? q + 1 : q;
    }
    if (!bits)
        return SPALL_ERROR(SPALL_EINVAL,
                           "plot formats \"%s\": empty list (valid: png, svg, pdf, all)", text);
    *out = bits;
    return SPALL_OK;
}

/* Draw one format. Kept small so that nothing but statics changes between setjmp and a
 * longjmp from plot_exit_handler. */
static spall_status render_one(const spall_figure *fig, unsigned fmt, const char *path,
                               spall_plot_draw_fn draw, const void *data)
{
    static PLINT strm;
    static spall_plot_page page;
    plot_msg[0] = '\0';
    plot_aborted = 0;
    plsexit(plot_exit_handler);
    plsabort(plot_abort_handler);
    if (setjmp(plot_jmp)) {
        plot_armed = 0;
        return SPALL_ERROR(SPALL_EINTERNAL, "figure %s: PLplot stopped: %s", path, plot_msg);
    }
    plot_armed = 1;
    plmkstrm(&strm);
    if (strm < 0) {
        plot_armed = 0;
        return SPALL_ERROR(SPALL_EINTERNAL, "figure %s: PLplot has no free stream", path);
    }
    plsdev(format_dev(fmt));
    plsfnam(path);
    plspage(0.0, 0.0, fig->width, fig->height, 0, 0);
    {
        PLINT r[SPALL_PLOT_NCOL0], g[SPALL_PLOT_NCOL0], b[SPALL_PLOT_NCOL0];
        for (int i = 0; i < SPALL_PLOT_NCOL0; i++) {
            r[i] = palette[i][0];
            g[i] = palette[i][1];
            b[i] = palette[i][2];
        }
        plscmap0n(SPALL_PLOT_NCOL0);
        plscmap0(r, g, b, SPALL_PLOT_NCOL0);
    }
    plinit();
    pladv(0);
    page.format = fmt;
    page.width = fig->width;
    page.height = fig->height;
    page.scale = fig->font_scale > 0.0 ? fig->font_scale : 1.0;
    spall_status st = draw(fig, &page, data);
    plend1();
    plot_armed = 0;
    if (st != SPALL_OK) return st;
    if (plot_aborted)
        return SPALL_ERROR(SPALL_EINTERNAL, "figure %s: PLplot reported: %s", path, plot_msg);
    return SPALL_OK;
}

spall_status spall_plot_render(const spall_figure *fig, spall_plot_draw_fn draw, const void *data)
{
    if (!fig) return SPALL_ERROR(SPALL_EINVAL, "figure: NULL spall_figure");
    if (!fig->path_base || !fig->path_base[0])
        return SPALL_ERROR(
            SPALL_EINVAL,
            "figure \"%s\": path_base is empty (set the output path without extension)",
            fig->title ? fig->title : "");
    if (fig->width < 100 || fig->width > 10000 || fig->height < 100 || fig->height > 10000)
        return SPALL_ERROR(SPALL_ERANGE,
                           "figure %s: size %d x %d px: width and height must be in [100, 10000]",
                           fig->path_base, fig->width, fig->height);
    if (!fig->formats || (fig->formats & ~SPALL_PLOT_ALL))
        return SPALL_ERROR(SPALL_EINVAL,
                           "figure %s: formats = 0x%x: use SPALL_PLOT_PNG, _SVG, _PDF bits",
                           fig->path_base, fig->formats);
    static const unsigned order[3] = {SPALL_PLOT_PNG, SPALL_PLOT_SVG, SPALL_PLOT_PDF};
    for (int i = 0; i < 3; i++) {
        unsigned fmt = order[i];
        if (!(fig->formats & fmt)) continue;
        char path[4096];
        int len = fig->file[i] && fig->file[i][0]
                      ? snprintf(path, sizeof path, "%s", fig->file[i])
                      : snprintf(path, sizeof path, "%s.%s", fig->path_base, format_ext(fmt));
        if (len < 0 || (size_t)len >= sizeof path)
            return SPALL_ERROR(SPALL_EINVAL, "figure %s: path longer than %zu characters",
                               fig->path_base, sizeof path - 5);
        FILE *probe = fopen(path, "wb");
        if (!probe)
        {
            int e = errno;
            return SPALL_ERROR(spall_status_from_errno(e), "figure %s: cannot create the file: %s",
                               path, strerror(e));
        }
        fclose(probe);
        pthread_mutex_lock(&plot_lock);
        spall_status st = render_one(fig, fmt, path, draw, data);
        pthread_mutex_unlock(&plot_lock);
        if (st != SPALL_OK) return st;
    }
    return SPALL_OK;
}

/* ---- drawing helpers ---- */

void spall_plot_auto_range(const double *v, size_t n, double *lo, double *hi)
{
    double a = DBL_MAX, b = -DBL_MAX;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i])) continue;
        if (v[i] < a) a = v[i];
        if (v[i] > b) b = v[i];
    }
    if (a > b) a = b = 0.0;
    if (a < *lo || *lo > *hi) *lo = a;
    if (b > *hi) *hi = b;
}

void spall_plot_fix_range(double *lo, double *hi, double pad)
{
    if (!(*hi > *lo)) {
        double d = fabs(*lo) > 0.0 ? 0.05 * fabs(*lo) : 1.0;
        *lo -= d;
        *hi += d;
        return;
    }
    double d = (*hi - *lo) * pad;
    *lo -= d;
    *hi += d;
}

/* Axis scaling. PLplot writes small or huge tick values as "0.5 ... (x10^-5)" with the
 * exponent in a corner. spall instead folds an engineering exponent (a multiple of 3) into
 * the axis label, "displacement (10^-6 m)", and labels the ticks 5, 10, ... through a
 * PLplot label function. Used when the largest |value| on the axis is below 0.1 or at
 * least 1e6 (chosen: speeds in rpm and frequencies in Hz keep plain numbers; PLplot would
 * add its own exponent below 0.1). */
static double axis_factor[2]; /* 10^-e for x and y; drawing is single-threaded */

static void scaled_label(PLINT axis, PLFLT value, PLCHAR_NC_VECTOR label, PLINT length,
                         PLPointer data)
{
    (void)data;
    double v = value * axis_factor[axis == PL_X_AXIS ? 0 : 1];
    if (fabs(v) < 1e-9) v = 0.0; /* the tick at zero, and no "-0" */
    snprintf(label, (size_t)length, "%.4g", v);
}

static int axis_exponent(double lo, double hi)
{
    double m = fmax(fabs(lo), fabs(hi));
    if (!(m > 0.0) || !isfinite(m) || (m >= 0.1 && m < 1e6)) return 0;
    return 3 * (int)floor(log10(m) / 3.0);
}

/* "name (unit)" -> "name (10^e unit)"; "name (-)" -> "name (10^e)"; else append " (10^e)". */
void spall_axis_label(const char *label, char *out, size_t cap)
{
    if (!out || cap == 0) return;
    size_t k = 0;
    for (const char *p = label ? label : ""; *p && k + 1 < cap;) {
        size_t skip = strncmp(p, " (1)^2", 6) == 0 ? 6 : strncmp(p, " (1)", 4) == 0 ? 4 :
                      strncmp(p, "(1)^2", 5) == 0 ? 5 : strncmp(p, "(1)", 3) == 0 ? 3 : 0;
        if (skip) {
            p += skip;
            continue;
        }
        out[k++] = *p++;
    }
    out[k] = '\0';
}

static void scaled_axis_label(char *out, size_t cap, const char *label, int e)
{
    const char *open = strrchr(label, '(');
    size_t n = strlen(label);
    if (open && n > 0 && label[n - 1] == ')') {
        int dimless = strcmp(open, "(-)") == 0;
        snprintf(out, cap, "%.*s(10#u%d#d%s%s", (int)(open - label), label, e, dimless ? ")" : " ",
                 dimless ? "" : open + 1);
    } else {
        snprintf(out, cap, "%s%s(10#u%d#d)", label, n ? " " : "", e);
    }
}

/* Frame of a standard figure: viewport (square when equal != 0), window, light grid, box
 * with ticks and numbers (scaled as above), the title above and the axis labels. */
void spall_plot_frame(const spall_figure *fig, const spall_plot_page *pg, double xmin, double xmax,
                      double ymin, double ymax, int logy, int equal, double vp_x1)
{
    double x0 = SPALL_PLOT_VP_X0, x1 = vp_x1, y0 = SPALL_PLOT_VP_Y0, y1 = SPALL_PLOT_VP_Y1;
    if (equal) {
        /* square viewport in pixels, centred in the standard one */
        double wpx = (x1 - x0) * pg->width, hpx = (y1 - y0) * pg->height;
        double side = wpx < hpx ? wpx : hpx;
        double cx = 0.5 * (x0 + x1);
        x0 = cx - 0.5 * side / pg->width;
        x1 = cx + 0.5 * side / pg->width;
        y0 = y1 - side / pg->height;
    }
    int ex = axis_exponent(xmin, xmax), ey = logy ? 0 : axis_exponent(ymin, ymax);
    axis_factor[0] = pow(10.0, -ex);
    axis_factor[1] = pow(10.0, -ey);
    plschr(0.0, pg->scale);
    plvpor(x0, x1, y0, y1);
    plwind(xmin, xmax, ymin, ymax);
    plsxax(6, 0); /* up to 6 digits before PLplot switches to an "x10^n" axis exponent */
    plsyax(6, 0);
    plcol0(SPALL_PLOT_COL_GRID);
    plwidth(1.0);
    plbox("g", 0.0, 0, logy ? "gl" : "g", 0.0, 0);
    plcol0(SPALL_PLOT_COL_AXES);
    if (ex || ey) plslabelfunc(scaled_label, NULL);
    plbox(ex ? "bcnsto" : "bcnst", 0.0, 0, logy ? "bcnstl" : ey ? "bcnsto" : "bcnst", 0.0, 0);
    if (ex || ey) plslabelfunc(NULL, NULL);
    char lab[512], xlb[512], ylb[512];
    spall_axis_label(fig->xlabel, xlb, sizeof xlb);
    spall_axis_label(fig->ylabel, ylb, sizeof ylb);
    const char *xl = xlb, *yl = ylb;
    if (ex) {
        scaled_axis_label(lab, sizeof lab, xl, ex);
        plmtex("b", 2.8, 0.5, 0.5, lab);
    } else if (xl[0]) {
        plmtex("b", 2.8, 0.5, 0.5, xl);
    }
    if (ey) {
        scaled_axis_label(lab, sizeof lab, yl, ey);
        plmtex("l", 3.6, 0.5, 0.5, lab);
    } else if (yl[0]) {
        plmtex("l", 3.6, 0.5, 0.5, yl);
    }
    if (fig->title && fig->title[0]) {
        plschr(0.0, 1.25 * pg->scale);
        plmtex("t", 1.2, 0.5, 0.5, fig->title);
        plschr(0.0, pg->scale);
    }
}

/* Legend in the top-right (left = 0) or top-left corner inside the viewport, one line
 * entry per series. */
void spall_plot_legend(const spall_plot_page *pg, const char *const *names, size_t n,
                       const int *colors, int symbols, int left)
{
    if (!names || n == 0) return;
    enum { MAXL = 64 };
    if (n > MAXL) n = MAXL;
    PLINT opt[MAXL], tcol[MAXL], lcol[MAXL], lsty[MAXL], scol[MAXL], snum[MAXL], bcol[MAXL],
        bpat[MAXL];
    PLFLT lwid[MAXL], sscale[MAXL], bscale[MAXL], bwid[MAXL];
    const char *text[MAXL], *sym[MAXL];
    for (size_t i = 0; i < n; i++) {
        opt[i] = PL_LEGEND_LINE | (symbols ? PL_LEGEND_SYMBOL : 0);
        tcol[i] = SPALL_PLOT_COL_AXES;
        lcol[i] = scol[i] = colors[i];
        lsty[i] = 1;
        lwid[i] = 2.0;
        sscale[i] = 1.0;
        snum[i] = 1;
        sym[i] = "#(840)"; /* Hershey filled circle */
        bcol[i] = 0;
        bpat[i] = 0;
        bscale[i] = 0.0;
        bwid[i] = 0.0;
        text[i] = names[i] ? names[i] : "";
    }
    PLINT ncol = n > 8 ? (PLINT)((n + 7) / 8) : 1;
    PLINT nrow = (PLINT)((n + (size_t)ncol - 1) / (size_t)ncol);
    PLFLT w, h;
    plschr(0.0, 0.9 * pg->scale);
    pllegend(&w, &h,
             PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | (ncol > 1 ? PL_LEGEND_ROW_MAJOR : 0),
             PL_POSITION_TOP | (left ? PL_POSITION_LEFT : PL_POSITION_RIGHT) | PL_POSITION_INSIDE |
                 PL_POSITION_VIEWPORT,
             0.01, 0.01, 0.06, SPALL_PLOT_COL_BG, SPALL_PLOT_COL_AXES, 1, nrow, ncol, (PLINT)n, opt,
             0.8, 1.0, 1.6, 0.0, tcol, text, bcol, bpat, bscale, bwid, lcol, lsty, lwid, scol,
             sscale, snum, sym);
    plschr(0.0, pg->scale);
}

/* plline over runs of finite points (a NaN or inf breaks the line). */
void spall_plot_line_finite(const double *x, const double *y, size_t n)
{
    size_t i = 0;
    while (i < n) {
        while (i < n && !(isfinite(x[i]) && isfinite(y[i])))
            i++;
        size_t j = i;
        while (j < n && isfinite(x[j]) && isfinite(y[j]))
            j++;
        if (j - i >= 2) plline((PLINT)(j - i), x + i, y + i);
        i = j;
    }
}

/* A line through (x, y) with x ascending (time, frequency). When there are more than four
 * points per pixel column, each column is reduced to its minimum and maximum in the order
 * they occur (the usual min/max decimation: the drawn envelope is the same). work holds
 * 2 * (ncols + 1) pairs. */
spall_status spall_plot_line_sorted(const double *x, const double *y, size_t n, double xmin,
                                    double xmax, int ncols)
{
    if (n <= 4u * (size_t)ncols || !(xmax > xmin)) {
        spall_plot_line_finite(x, y, n);
        return SPALL_OK;
    }
    size_t cap = 2u * ((size_t)ncols + 2u);
    double *bx = malloc(cap * sizeof *bx), *by = malloc(cap * sizeof *by);
    if (!bx || !by) {
        free(bx);
        free(by);
        return SPALL_ERROR(SPALL_ENOMEM, "plot line: %zu points", cap);
    }
    size_t m = 0;
    long col = -2;
    size_t imin = 0, imax = 0;
    int have = 0;
    for (size_t i = 0; i <= n; i++) {
        long c = -1;
        int ok = 0;
        if (i < n && isfinite(x[i]) && isfinite(y[i]) && x[i] >= xmin && x[i] <= xmax) {
            ok = 1;
            c = (long)((x[i] - xmin) / (xmax - xmin) * ncols);
            if (c >= ncols) c = ncols - 1;
        }
        if (have && (i == n || !ok || c != col)) {
            size_t a = imin < imax ? imin : imax, b = imin < imax ? imax : imin;
            if (m + 2 <= cap) {
                bx[m] = x[a];
                by[m] = y[a];
                m++;
                if (b != a) {
                    bx[m] = x[b];
                    by[m] = y[b];
                    m++;
                }
            }
            have = 0;
            if (!ok && m >= 2) { /* a gap in the data breaks the line */
                plline((PLINT)m, bx, by);
                m = 0;
            } else if (!ok) {
                m = 0;
            }
        }
        if (ok && !have) {
            have = 1;
            col = c;
            imin = imax = i;
        } else if (ok) {
            if (y[i] < y[imin]) imin = i;
            if (y[i] > y[imax]) imax = i;
        }
    }
    if (m >= 2) plline((PLINT)m, bx, by);
    free(bx);
    free(by);
    return SPALL_OK;
}

/* A path (orbit, phase trajectory) thinned to points at least half a pixel apart: the
 * drawn line is the same to the eye and the SVG stays small. */
spall_status spall_plot_line_path(const double *x, const double *y, size_t n, double sx, double sy)
{
    double *bx = malloc(n * sizeof *bx), *by = malloc(n * sizeof *by);
    if (!bx || !by) {
        free(bx);
        free(by);
        return SPALL_ERROR(SPALL_ENOMEM, "plot path: %zu points", n);
    }
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        int ok = isfinite(x[i]) && isfinite(y[i]);
        if (!ok) {
            if (m >= 2) plline((PLINT)m, bx, by);
            m = 0;
            continue;
        }
        if (m > 0 && i + 1 < n && fabs(x[i] - bx[m - 1]) * sx < 0.5 &&
            fabs(y[i] - by[m - 1]) * sy < 0.5)
            continue;
        bx[m] = x[i];
        by[m] = y[i];
        m++;
    }
    if (m >= 2) plline((PLINT)m, bx, by);
    free(bx);
    free(by);
    return SPALL_OK;
}

int spall_plot_ncols(const spall_plot_page *pg, double vp_x0, double vp_x1)
{
    int c = (int)((vp_x1 - vp_x0) * pg->width);
    return c < 10 ? 10 : c;
}
