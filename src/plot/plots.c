/* spall: the plot types (include/spall/plot.h). Each public function checks its arrays,
 * packs them into a small struct and hands a draw function to spall_plot_render()
 * (src/plot/figure.c), which draws it once per output format. */
#include <float.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot_impl.h"

#define SPALL_PI 3.14159265358979323846

/* ---- the plot-type registry ---- */

static const spall_plot_type plot_types[] = {
    {"time", "time histories: one or several series against a shared time axis"},
    {"phase", "phase trajectory: displacement against velocity"},
    {"orbit", "shaft-centre orbit: x against y, equal scales"},
    {"spectrum", "amplitude or envelope spectrum with bearing frequencies marked"},
    {"poincare", "Poincare map: scatter of section points"},
    {"bifurcation", "bifurcation diagram: dense cloud of Poincare points against a parameter"},
    {"kurtogram", "kurtogram: spectral kurtosis against level and frequency, colour map"},
    {"load", "load distribution: element loads around the bearing (polar)"},
    {"contact-forces", "contact force against time, one series per element"},
    {"marked-lines", "time histories with labelled vertical markers (the entry and exit of a spall)"},
    {"rms-speed", "RMS against speed, one or several series"},
};

size_t spall_plot_type_count(void)
{
    return sizeof plot_types / sizeof plot_types[0];
}

const spall_plot_type *spall_plot_type_get(size_t i)
{
    return i < spall_plot_type_count() ? &plot_types[i] : NULL;
}

/* ---- bearing-frequency markers ---- */

static int mark_cmp(const void *a, const void *b)
{
    const spall_plot_mark *x = a, *y = b;
    if (x->freq < y->freq) return -1;
    if (x->freq > y->freq) return 1;
    return x->family - y->family;
}

/* Steps: for each selected family (shaft, FTF, BPFO, BPFI, BSF) and harmonic k = 1..nharm,
 * keep k * f when it lies in (0, fmax]; label "NAME" for k = 1 and "kxNAME" above; sort by
 * frequency. 2 x BSF (the impact rate of an element defect, Harris & Kotzalas 2006 ch. 8) is the
 * second BSF harmonic. */
spall_status spall_plot_marks_bearing(const spall_freqs *fr, unsigned families, int nharm,
                                      double fmax, spall_plot_mark *out, size_t cap, size_t *n_out)
{
    if (!fr || !n_out || (!out && cap))
        return SPALL_ERROR(SPALL_EINVAL, "plot marks: NULL argument");
    if (nharm < 1 || nharm > 100)
        return SPALL_ERROR(SPALL_ERANGE, "plot marks: nharm = %d: must be in [1, 100]", nharm);
    if (!(fmax > 0.0) || !isfinite(fmax))
        return SPALL_ERROR(SPALL_ERANGE, "plot marks: fmax = %g Hz: must be > 0", fmax);
    const double base[5] = {fr->shaft, fr->ftf, fr->bpfo, fr->bpfi, fr->bsf};
    static const char *const name[5] = {"shaft", "FTF", "BPFO", "BPFI", "BSF"};
    size_t n = 0;
    for (int fam = 0; fam < 5; fam++) {
        if (!(families & (1u << fam))) continue;
        if (!(base[fam] > 0.0) || !isfinite(base[fam])) continue;
        for (int k = 1; k <= nharm; k++) {
            double f = k * base[fam];
            if (f > fmax) break;
            if (n >= cap) {
                *n_out = n;
                return SPALL_ERROR(SPALL_ERANGE,
                                   "plot marks: more than cap = %zu marks below %g Hz", cap, fmax);
            }
            out[n].freq = f;
            out[n].family = fam;
            if (k == 1)
                snprintf(out[n].label, sizeof out[n].label, "%s", name[fam]);
            else
                snprintf(out[n].label, sizeof out[n].label, "%dx%s", k, name[fam]);
            n++;
        }
    }
    if (n) qsort(out, n, sizeof *out, mark_cmp);
    *n_out = n;
    return SPALL_OK;
}

static int band_cmp(const void *a, const void *b)
{
    const spall_plot_fault_band *x = a, *y = b;
    if (x->centre < y->centre) return -1;
    if (x->centre > y->centre) return 1;
    return x->family - y->family;
}

/* Steps: for FTF, BPFO, BPFI, BSF (bit numbers 1..4) and k = 1..nharm, the band of k F and,
 * for BPFI and the even BSF harmonics, the two sidebands at the diagnosis's spacing (shaft,
 * FTF); centres outside (0, fmax] are left out; sorted by centre. */
spall_status spall_plot_fault_bands(const spall_freqs *fr, unsigned families, int nharm,
                                    double tol, double fmax, spall_plot_fault_band *out,
                                    size_t cap, size_t *n_out)
{
    if (!fr || !n_out || (!out && cap))
        return SPALL_ERROR(SPALL_EINVAL, "fault bands: NULL argument");
    *n_out = 0;
    if (nharm < 1 || nharm > 100)
        return SPALL_ERROR(SPALL_ERANGE, "fault bands: nharm = %d: must be in [1, 100]", nharm);
    if (!(tol > 0.0 && tol < 0.5))
        return SPALL_ERROR(SPALL_ERANGE, "fault bands: tolerance %g: must be in (0, 0.5)", tol);
    if (!(fmax > 0.0) || !isfinite(fmax))
        return SPALL_ERROR(SPALL_ERANGE, "fault bands: fmax = %g Hz: must be > 0", fmax);
    const double base[5] = {fr->shaft, fr->ftf, fr->bpfo, fr->bpfi, fr->bsf};
    size_t n = 0;
    for (int fam = 1; fam < 5; fam++) {
        if (!(families & (1u << fam))) continue;
        if (!(base[fam] > 0.0) || !isfinite(base[fam])) continue;
        for (int k = 1; k <= nharm; k++) {
            double c = k * base[fam];
            if (c > fmax) break;
            double s = fam == 3 ? fr->shaft : (fam == 4 && k % 2 == 0) ? fr->ftf : 0.0;
            int nsb = s > 0.0 && isfinite(s) ? 1 : 0;
            for (int m = -nsb; m <= nsb; m++) {
                double cm = c + m * s, hw = m ? tol * s : tol * c;
                if (!(cm > 0.0) || cm > fmax) continue;
                if (n >= cap) {
                    *n_out = n;
                    return SPALL_ERROR(SPALL_ERANGE, "fault bands: more than cap = %zu bands below %g Hz",
                                       cap, fmax);
                }
                out[n].centre = cm;
                out[n].lo = cm - hw;
                out[n].hi = cm + hw;
                out[n].family = fam;
                out[n].harmonic = k;
                out[n].sideband = m;
                n++;
            }
        }
    }
    if (n) qsort(out, n, sizeof *out, band_cmp);
    *n_out = n;
    return SPALL_OK;
}

/* ---- shared checks ---- */

static spall_status check_arrays(const spall_figure *fig, const char *what, size_t n, size_t nmin)
{
    if (!fig) return SPALL_ERROR(SPALL_EINVAL, "%s plot: NULL spall_figure", what);
    if (n < nmin)
        return SPALL_ERROR(SPALL_EINVAL, "%s plot %s: n = %zu points: need at least %zu", what,
                           fig->path_base ? fig->path_base : "(no path)", n, nmin);
    return SPALL_OK;
}

#define CHECK_PTR(fig, what, p)                                                                    \
    do {                                                                                           \
        if (!(p))                                                                                  \
            return SPALL_ERROR(SPALL_EINVAL, "%s plot %s: array " #p " is NULL", (what),           \
                               (fig)->path_base ? (fig)->path_base : "(no path)");                 \
    } while (0)

static void limits_x(const spall_figure *fig, double *lo, double *hi)
{
    if (fig->xmin < fig->xmax) {
        *lo = fig->xmin;
        *hi = fig->xmax;
    }
}

static void limits_y(const spall_figure *fig, double *lo, double *hi)
{
    if (fig->ymin < fig->ymax) {
        *lo = fig->ymin;
        *hi = fig->ymax;
    }
}

/* ---- line plots: time histories, contact forces, RMS against speed, phase, orbit ---- */

typedef struct lines_data {
    const double *x;
    size_t n;
    const double *const *y;
    size_t ns;
    const char *const *names;
    int sorted;  /* x ascending: min/max decimation */
    int markers; /* draw a dot at each point */
    int equal;   /* equal scales (orbit) */
    const double *vm;          /* vertical marker lines at these x, or NULL */
    const char *const *vml;    /* their labels                              */
    size_t nvm;
} lines_data;

static spall_status draw_lines(const spall_figure *fig, const spall_plot_page *pg, const void *vd)
{
    const lines_data *d = vd;
    double xlo = 1.0, xhi = 0.0, ylo = 1.0, yhi = 0.0;
    spall_plot_auto_range(d->x, d->n, &xlo, &xhi);
    for (size_t s = 0; s < d->ns; s++)
        spall_plot_auto_range(d->y[s], d->n, &ylo, &yhi);
    if (d->equal) {
        /* same span on both axes, centred on the data */
        double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
        double h = 0.5 * fmax(xhi - xlo, yhi - ylo);
        if (!(h > 0.0)) h = fabs(cx) + fabs(cy) > 0.0 ? 0.05 * (fabs(cx) + fabs(cy)) : 1.0;
        h *= 1.08;
        xlo = cx - h;
        xhi = cx + h;
        ylo = cy - h;
        yhi = cy + h;
    } else {
        spall_plot_fix_range(&xlo, &xhi, d->sorted && !d->markers ? 0.0 : 0.04);
        spall_plot_fix_range(&ylo, &yhi, 0.06);
        if (d->names) {
            /* head room for the legend, so that it covers no data: about 0.07 of the height
             * per legend row (8 entries per column), chosen */
            size_t ncol = d->ns > 8 ? (d->ns + 7) / 8 : 1, nrow = (d->ns + ncol - 1) / ncol;
            yhi += (yhi - ylo) * (0.07 * (double)nrow + 0.03);
        }
    }
    limits_x(fig, &xlo, &xhi);
    limits_y(fig, &ylo, &yhi);
    spall_plot_frame(fig, pg, xlo, xhi, ylo, yhi, 0, d->equal, SPALL_PLOT_VP_X1);
    PLFLT vx0, vx1, vy0, vy1;
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    int ncols = spall_plot_ncols(pg, vx0, vx1);
    double sx = (vx1 - vx0) * pg->width / (xhi - xlo), sy = (vy1 - vy0) * pg->height / (yhi - ylo);
    int colors[64];
    plwidth(d->ns > 4 ? 1.2 : 1.6);
    for (size_t s = 0; s < d->ns; s++) {
        int c = spall_plot_series_color(s);
        if (s < 64) colors[s] = c;
        plcol0(c);
        spall_status st = d->sorted ? spall_plot_line_sorted(d->x, d->y[s], d->n, xlo, xhi, ncols)
                                    : spall_plot_line_path(d->x, d->y[s], d->n, sx, sy);
        if (st != SPALL_OK) return st;
        if (d->markers) {
            plschr(0.0, 0.9 * pg->scale);
            for (size_t i = 0; i < d->n; i++)
                if (isfinite(d->x[i]) && isfinite(d->y[s][i]))
                    plstring(1, &d->x[i], &d->y[s][i], "#(840)");
            plschr(0.0, pg->scale);
        }
    }
    plwidth(1.0);
    for (size_t k = 0; k < d->nvm; k++) {
        /* dashed vertical marker, its label at the top */
        if (!isfinite(d->vm[k]) || d->vm[k] < xlo || d->vm[k] > xhi) continue;
        plcol0(1);
        pllsty(2);
        pljoin(d->vm[k], ylo, d->vm[k], yhi);
        pllsty(1);
        if (d->vml && d->vml[k]) {
            plschr(0.0, 0.8 * pg->scale);
            plptex(d->vm[k], ylo + 0.04 * (yhi - ylo), 0.0, 1.0, 1.1, d->vml[k]);
            plschr(0.0, pg->scale);
        }
    }
    if (d->names) {
        /* legend in the top corner where the data stay lowest: compare the highest value in
         * the left and right thirds of the x range */
        double hl = -DBL_MAX, hr = -DBL_MAX, third = (xhi - xlo) / 3.0;
        for (size_t s = 0; s < d->ns; s++)
            for (size_t i = 0; i < d->n; i++) {
                double x = d->x[i], y = d->y[s][i];
                if (!isfinite(x) || !isfinite(y)) continue;
                if (x <= xlo + third && y > hl) hl = y;
                if (x >= xhi - third && y > hr) hr = y;
            }
        spall_plot_legend(pg, d->names, d->ns < 64 ? d->ns : 64, colors, d->markers, hl < hr);
    }
    return SPALL_OK;
}

static spall_status lines_check(const spall_figure *fig, const char *what, const double *x,
                                size_t n, const double *const *y, size_t ns)
{
    spall_status st = check_arrays(fig, what, n, 2);
    if (st != SPALL_OK) return st;
    CHECK_PTR(fig, what, x);
    CHECK_PTR(fig, what, y);
    if (ns < 1 || ns > 64)
        return SPALL_ERROR(SPALL_ERANGE, "%s plot %s: %zu series: must be 1 to 64", what,
                           fig->path_base ? fig->path_base : "(no path)", ns);
    for (size_t s = 0; s < ns; s++)
        if (!y[s])
            return SPALL_ERROR(SPALL_EINVAL, "%s plot %s: series %zu is NULL", what,
                               fig->path_base ? fig->path_base : "(no path)", s);
    return SPALL_OK;
}

spall_status spall_plot_time_history(const spall_figure *fig, const double *t, size_t n,
                                     const double *const *y, size_t nseries)
{
    spall_status st = lines_check(fig, "time-history", t, n, y, nseries);
    if (st != SPALL_OK) return st;
    lines_data d = {t, n, y, nseries, fig->names, 1, 0, 0, NULL, NULL, 0};
    return spall_plot_render(fig, draw_lines, &d);
}

spall_status spall_plot_marked_lines(const spall_figure *fig, const double *t, size_t n,
                                     const double *const *y, size_t nseries, const double *marks,
                                     const char *const *labels, size_t nmarks)
{
    spall_status st = lines_check(fig, "marked-lines", t, n, y, nseries);
    if (st != SPALL_OK) return st;
    if (nmarks > 0 && !marks)
        return SPALL_ERROR(SPALL_EINVAL, "marked-lines plot %s: %zu marks and no positions",
                           fig->path_base ? fig->path_base : "(no path)", nmarks);
    lines_data d = {t, n, y, nseries, fig->names, 1, 0, 0, marks, labels, nmarks};
    return spall_plot_render(fig, draw_lines, &d);
}

spall_status spall_plot_contact_forces(const spall_figure *fig, const double *t, size_t n,
                                       const double *const *force, size_t nelem)
{
    spall_status st = lines_check(fig, "contact-force", t, n, force, nelem);
    if (st != SPALL_OK) return st;
    char(*buf)[32] = NULL;
    const char **names = NULL;
    lines_data d = {t, n, force, nelem, fig->names, 1, 0, 0, NULL, NULL, 0};
    if (!fig->names) {
        buf = malloc(nelem * sizeof *buf);
        names = malloc(nelem * sizeof *names);
        if (!buf || !names) {
            free(buf);
            free(names);
            return SPALL_ERROR(SPALL_ENOMEM, "contact-force plot: %zu legend names", nelem);
        }
        for (size_t k = 0; k < nelem; k++) {
            snprintf(buf[k], sizeof buf[k], "element %zu", k + 1);
            names[k] = buf[k];
        }
        d.names = names;
    }
    st = spall_plot_render(fig, draw_lines, &d);
    free(buf);
    free(names);
    return st;
}

spall_status spall_plot_rms_speed(const spall_figure *fig, const double *speed, size_t n,
                                  const double *const *rms, size_t nseries)
{
    spall_status st = lines_check(fig, "rms-speed", speed, n, rms, nseries);
    if (st != SPALL_OK) return st;
    for (size_t i = 1; i < n; i++)
        if (!(speed[i] > speed[i - 1]))
            return SPALL_ERROR(
                SPALL_EINVAL,
                "rms-speed plot %s: speed[%zu] = %g <= speed[%zu] = %g: speeds must ascend",
                fig->path_base ? fig->path_base : "(no path)", i, speed[i], i - 1, speed[i - 1]);
    lines_data d = {speed, n, rms, nseries, fig->names, 1, 1, 0, NULL, NULL, 0};
    return spall_plot_render(fig, draw_lines, &d);
}

spall_status spall_plot_phase(const spall_figure *fig, const double *x, const double *v, size_t n)
{
    const double *y[1] = {v};
    spall_status st = lines_check(fig, "phase", x, n, y, 1);
    if (st != SPALL_OK) return st;
    lines_data d = {x, n, y, 1, fig->names, 0, 0, 0, NULL, NULL, 0};
    return spall_plot_render(fig, draw_lines, &d);
}

spall_status spall_plot_orbit(const spall_figure *fig, const double *x, const double *y, size_t n)
{
    const double *yy[1] = {y};
    spall_status st = lines_check(fig, "orbit", x, n, yy, 1);
    if (st != SPALL_OK) return st;
    lines_data d = {x, n, yy, 1, fig->names, 0, 0, 1, NULL, NULL, 0};
    return spall_plot_render(fig, draw_lines, &d);
}

/* ---- spectra ---- */

typedef struct spectrum_data {
    const double *f, *a;
    size_t n;
    const spall_plot_mark *marks;
    size_t nmarks;
    double *work; /* n values: log10 amplitudes when log_y */
    const spall_plot_fault_band *bands;
    size_t nbands;
} spectrum_data;

/* Steps: x range from the frequencies, y from the amplitudes with head room for the marker
 * labels (linear: 0 .. 1.3 max, chosen; log: 6 decades below the peak, chosen, plus 0.6
 * decade); dashed marker lines first, the spectrum over them, the labels last, written
 * upwards just left of their line, alternating between two heights when two labels would
 * touch. */
double spall_plot_visible_max(const double *x, const double *y, size_t n, double xlo, double xhi)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(x[i]) && x[i] >= xlo && x[i] <= xhi && isfinite(y[i]) && y[i] > m) m = y[i];
    return m;
}

static spall_status draw_spectrum(const spall_figure *fig, const spall_plot_page *pg,
                                  const void *vd)
{
    const spectrum_data *d = vd;
    double xlo = 1.0, xhi = 0.0, ylo, yhi;
    spall_plot_auto_range(d->f, d->n, &xlo, &xhi);
    spall_plot_fix_range(&xlo, &xhi, 0.0);
    limits_x(fig, &xlo, &xhi);
    const double *ya = d->a;
    double amax = spall_plot_visible_max(d->f, d->a, d->n, xlo, xhi);
    if (fig->log_y) {
        if (!(amax > 0.0)) amax = 1.0;
        double floor_ = amax * 1e-6;
        for (size_t i = 0; i < d->n; i++) {
            double v = d->a[i];
            d->work[i] = isfinite(v) ? log10(v > floor_ ? v : floor_) : v;
        }
        ya = d->work;
        ylo = log10(floor_);
        yhi = log10(amax) + 0.6;
        if (fig->ymin < fig->ymax && fig->ymin > 0.0) {
            ylo = log10(fig->ymin);
            yhi = log10(fig->ymax);
        }
    } else {
        ylo = 0.0;
        yhi = amax > 0.0 ? 1.3 * amax : 1.0;
        limits_y(fig, &ylo, &yhi);
    }
    spall_plot_frame(fig, pg, xlo, xhi, ylo, yhi, fig->log_y, 0, SPALL_PLOT_VP_X1);
    /* the fault bands first, under everything: full height, the family's colour at
     * SPALL_PLOT_BAND_ALPHA, clipped to the x range */
    for (size_t b = 0; b < d->nbands; b++) {
        double lo = fmax(d->bands[b].lo, xlo), hi = fmin(d->bands[b].hi, xhi);
        if (!(hi > lo)) continue;
        int fam = d->bands[b].family;
        PLINT r, g, bl;
        plgcol0(fam >= 0 && fam < 5 ? SPALL_PLOT_COL_MARK + fam : SPALL_PLOT_COL_GREY, &r, &g, &bl);
        plscol0a(SPALL_PLOT_COL_BAND, r, g, bl, SPALL_PLOT_BAND_ALPHA);
        plcol0(SPALL_PLOT_COL_BAND);
        PLFLT bx[4] = {lo, hi, hi, lo}, by[4] = {ylo, ylo, yhi, yhi};
        plfill(4, bx, by);
    }
    pllsty(2);
    plwidth(1.0);
    for (size_t m = 0; m < d->nmarks; m++) {
        double f = d->marks[m].freq;
        if (!(f >= xlo && f <= xhi)) continue;
        int fam = d->marks[m].family;
        plcol0(fam >= 0 && fam < 5 ? SPALL_PLOT_COL_MARK + fam : SPALL_PLOT_COL_GREY);
        pljoin(f, ylo, f, yhi);
    }
    pllsty(1);
    plcol0(SPALL_PLOT_COL_SERIES);
    plwidth(1.4);
    PLFLT vx0, vx1, vy0, vy1;
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    spall_status st =
        spall_plot_line_sorted(d->f, ya, d->n, xlo, xhi, spall_plot_ncols(pg, vx0, vx1));
    if (st != SPALL_OK) return st;
    plwidth(1.0);
    plschr(0.0, 0.8 * pg->scale);
    /* one text height in x units, from PLplot's current character size (mm) and the
     * viewport width (mm) */
    PLFLT chdef, chht;
    plgchr(&chdef, &chht);
    PLFLT px0, px1, py0, py1;
    plgspa(&px0, &px1, &py0, &py1);
    double vp_mm = (vx1 - vx0) * (px1 - px0);
    double ch_x = vp_mm > 0.0 ? 1.2 * chht / vp_mm * (xhi - xlo) : 0.0;
    /* labels in up to SPALL_PLOT_MARK_TIERS tiers: each goes to the highest tier whose last
     * label is at least one text height to its left; with none free it is left out (its
     * line stays, coloured by family), so no two labels overlap. Marks come sorted by
     * frequency (spall_plot_marks_bearing). */
    double last_x[SPALL_PLOT_MARK_TIERS];
    for (int k = 0; k < SPALL_PLOT_MARK_TIERS; k++) last_x[k] = -DBL_MAX;
    for (size_t m = 0; m < d->nmarks; m++) {
        double f = d->marks[m].freq;
        if (!(f >= xlo && f <= xhi)) continue;
        int fam = d->marks[m].family, tier = -1;
        for (int k = 0; k < SPALL_PLOT_MARK_TIERS && tier < 0; k++)
            if (f - last_x[k] >= ch_x) tier = k;
        if (tier < 0) continue;
        last_x[tier] = f;
        double y = yhi - (0.015 + 0.2 * tier) * (yhi - ylo);
        plcol0(fam >= 0 && fam < 5 ? SPALL_PLOT_COL_MARK + fam : SPALL_PLOT_COL_GREY);
        plptex(f - SPALL_PLOT_MARK_GAP * (xhi - xlo), y, 0.0, 1.0, 1.0, d->marks[m].label);
    }
    plschr(0.0, pg->scale);
    if (fig->names) {
        int c = SPALL_PLOT_COL_SERIES;
        spall_plot_legend(pg, fig->names, 1, &c, 0, 0);
    }
    return SPALL_OK;
}

spall_status spall_plot_spectrum(const spall_figure *fig, const double *freq, const double *amp,
                                 size_t n, const spall_plot_mark *marks, size_t nmarks)
{
    return spall_plot_spectrum_bands(fig, freq, amp, n, marks, nmarks, NULL, 0);
}

spall_status spall_plot_spectrum_bands(const spall_figure *fig, const double *freq, const double *amp,
                                       size_t n, const spall_plot_mark *marks, size_t nmarks,
                                       const spall_plot_fault_band *bands, size_t nbands)
{
    spall_status st = check_arrays(fig, "spectrum", n, 2);
    if (st != SPALL_OK) return st;
    CHECK_PTR(fig, "spectrum", freq);
    CHECK_PTR(fig, "spectrum", amp);
    if (nmarks) CHECK_PTR(fig, "spectrum", marks);
    if (nbands) CHECK_PTR(fig, "spectrum", bands);
    spectrum_data d = {freq, amp, n, marks, nmarks, NULL, bands, nbands};
    if (fig->log_y) {
        d.work = malloc(n * sizeof *d.work);
        if (!d.work)
            return SPALL_ERROR(SPALL_ENOMEM, "spectrum plot %s: %zu points", fig->path_base, n);
    }
    st = spall_plot_render(fig, draw_spectrum, &d);
    free(d.work);
    return st;
}

/* ---- point clouds: Poincare maps and bifurcation diagrams ---- */

typedef struct cloud_data {
    const double *x, *y;
    size_t n;
    int bifurcation; /* 1: runs of cells as rectangles; 0: one dot per cell */
} cloud_data;

/* Steps (docs/parts/plot.md, "Bifurcation diagrams"): the viewport is cut into cells of
 * SPALL_PLOT_CELL_PX pixels; every point marks its cell in a bitmap (O(n)); then each
 * column's vertical runs of marked cells are filled once as one rectangle (bifurcation), or
 * each marked cell is drawn as one square dot (Poincare). The output holds at
 * most one shape per cell whatever n is, and in a chaotic column usually a handful. */
static spall_status draw_cloud(const spall_figure *fig, const spall_plot_page *pg, const void *vd)
{
    const cloud_data *d = vd;
    double xlo = 1.0, xhi = 0.0, ylo = 1.0, yhi = 0.0;
    spall_plot_auto_range(d->x, d->n, &xlo, &xhi);
    spall_plot_auto_range(d->y, d->n, &ylo, &yhi);
    spall_plot_fix_range(&xlo, &xhi, d->bifurcation ? 0.02 : 0.05);
    spall_plot_fix_range(&ylo, &yhi, 0.05);
    limits_x(fig, &xlo, &xhi);
    limits_y(fig, &ylo, &yhi);
    spall_plot_frame(fig, pg, xlo, xhi, ylo, yhi, 0, 0, SPALL_PLOT_VP_X1);
    PLFLT vx0, vx1, vy0, vy1;
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    int ncx = (int)((vx1 - vx0) * pg->width / SPALL_PLOT_CELL_PX);
    int ncy = (int)((vy1 - vy0) * pg->height / SPALL_PLOT_CELL_PX);
    if (ncx < 1) ncx = 1;
    if (ncy < 1) ncy = 1;
    unsigned char *grid = calloc((size_t)ncx * (size_t)ncy, 1);
    if (!grid)
        return SPALL_ERROR(SPALL_ENOMEM, "point-cloud plot %s: %d x %d cells", fig->path_base, ncx,
                           ncy);
    double kx = ncx / (xhi - xlo), ky = ncy / (yhi - ylo);
    for (size_t i = 0; i < d->n; i++) {
        double fx = (d->x[i] - xlo) * kx, fy = (d->y[i] - ylo) * ky;
        if (!(fx >= 0.0 && fx < ncx && fy >= 0.0 && fy < ncy)) continue; /* also drops NaN */
        grid[(size_t)(int)fx * (size_t)ncy + (size_t)(int)fy] = 1;
    }
    double dx = (xhi - xlo) / ncx, dy = (yhi - ylo) / ncy;
    /* Poincare dots: 3 px across (1.5 cells), or 8 px when fewer than 64 cells are occupied
     * (a periodic orbit's few points must stand out); both chosen */
    size_t occupied = 0;
    if (!d->bifurcation)
        for (size_t i = 0; i < (size_t)ncx * (size_t)ncy; i++)
            occupied += grid[i];
    double half = occupied < 64 ? 2.0 : 0.75;
    plcol0(SPALL_PLOT_COL_CLOUD);
    for (int cx = 0; cx < ncx; cx++) {
        const unsigned char *col = grid + (size_t)cx * (size_t)ncy;
        double x0 = xlo + cx * dx, x1 = x0 + dx;
        int cy = 0;
        while (cy < ncy) {
            if (!col[cy]) {
                cy++;
                continue;
            }
            int c0 = cy;
            if (d->bifurcation)
                while (cy < ncy && col[cy])
                    cy++;
            else
                cy++;
            PLFLT px[4], py[4];
            double y0 = ylo + c0 * dy, y1 = ylo + cy * dy;
            if (d->bifurcation) {
                px[0] = x0, px[1] = x1, px[2] = x1, px[3] = x0;
                py[0] = y0, py[1] = y0, py[2] = y1, py[3] = y1;
            } else {
                double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
                double hx = half * dx, hy = half * dy;
                px[0] = xm - hx, px[1] = xm + hx, px[2] = xm + hx, px[3] = xm - hx;
                py[0] = ym - hy, py[1] = ym - hy, py[2] = ym + hy, py[3] = ym + hy;
            }
            plfill(4, px, py);
        }
    }
    free(grid);
    return SPALL_OK;
}

static spall_status cloud(const spall_figure *fig, const char *what, const double *x,
                          const double *y, size_t n, int bif)
{
    spall_status st = check_arrays(fig, what, n, 1);
    if (st != SPALL_OK) return st;
    CHECK_PTR(fig, what, x);
    CHECK_PTR(fig, what, y);
    cloud_data d = {x, y, n, bif};
    return spall_plot_render(fig, draw_cloud, &d);
}

spall_status spall_plot_poincare(const spall_figure *fig, const double *x, const double *y,
                                 size_t n)
{
    return cloud(fig, "poincare", x, y, n, 0);
}

spall_status spall_plot_bifurcation(const spall_figure *fig, const double *param,
                                    const double *value, size_t n)
{
    return cloud(fig, "bifurcation", param, value, n, 1);
}

/* ---- kurtogram ---- */

typedef struct kurt_data {
    const double *const *rows;
    const size_t *nb;
    size_t nl;
    const double *levels;
    double fmax;
    const spall_plot_band *used;
} kurt_data;

/* Colour map 1: the five viridis anchor colours (matplotlib's perceptually uniform map,
 * van der Walt & Smith 2015), interpolated in RGB by PLplot. */
static void set_viridis(void)
{
    PLFLT pos[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
    PLFLT r[5] = {68 / 255.0, 59 / 255.0, 33 / 255.0, 94 / 255.0, 253 / 255.0};
    PLFLT g[5] = {1 / 255.0, 82 / 255.0, 145 / 255.0, 201 / 255.0, 231 / 255.0};
    PLFLT b[5] = {84 / 255.0, 139 / 255.0, 140 / 255.0, 98 / 255.0, 37 / 255.0};
    plscmap1n(256);
    plscmap1l(1, 5, pos, r, g, b, NULL);
}

/* Steps: row r (level levels[r]) fills y in [nl-1-r, nl-r] so that level 0 is on top; its
 * nb[r] bands split 0..fmax evenly and each is filled with the colour of its kurtosis;
 * the levels label the rows; a colour bar on the right gives the scale; the subtitle
 * names the maximum (level, centre frequency, bandwidth), the band an envelope analysis
 * would pick (Antoni 2007, fast kurtogram). */
static spall_status draw_kurtogram(const spall_figure *fig, const spall_plot_page *pg,
                                   const void *vd)
{
    const kurt_data *d = vd;
    double kmin = DBL_MAX, kmax = -DBL_MAX;
    size_t rmax = 0, jmax = 0;
    for (size_t r = 0; r < d->nl; r++)
        for (size_t j = 0; j < d->nb[r]; j++) {
            double v = d->rows[r][j];
            if (!isfinite(v)) continue;
            if (v < kmin) kmin = v;
            if (v > kmax) {
                kmax = v;
                rmax = r;
                jmax = j;
            }
        }
    if (kmin > kmax) kmin = kmax = 0.0;
    if (!(kmax > kmin)) kmax = kmin + 1.0;
    set_viridis();
    plschr(0.0, pg->scale);
    plvpor(SPALL_PLOT_VP_X0, SPALL_PLOT_VP_X1_BAR, SPALL_PLOT_VP_Y0, SPALL_PLOT_VP_Y1 - 0.03);
    plwind(0.0, d->fmax, 0.0, (double)d->nl);
    plsxax(6, 0);
    for (size_t r = 0; r < d->nl; r++) {
        double y0 = (double)(d->nl - 1 - r), y1 = y0 + 1.0, bw = d->fmax / (double)d->nb[r];
        for (size_t j = 0; j < d->nb[r]; j++) {
            double v = d->rows[r][j];
            if (!isfinite(v)) continue;
            plcol1((v - kmin) / (kmax - kmin));
            PLFLT px[4] = {j * bw, (j + 1) * bw, (j + 1) * bw, j * bw};
            PLFLT py[4] = {y0, y0, y1, y1};
            plfill(4, px, py);
        }
    }
    plcol0(SPALL_PLOT_COL_AXES);
    plbox("bcnst", 0.0, 0, "bc", 0.0, 0);
    size_t step = d->nl > 24 ? (d->nl + 23) / 24 : 1;
    for (size_t r = 0; r < d->nl; r += step) {
        char lab[32];
        double lv = d->levels ? d->levels[r] : (double)r;
        snprintf(lab, sizeof lab, "%.3g", lv);
        plmtex("lv", 0.7, (d->nl - 1 - r + 0.5) / (double)d->nl, 1.0, lab);
    }
    plmtex("b", 2.8, 0.5, 0.5, fig->xlabel && fig->xlabel[0] ? fig->xlabel : "frequency f (Hz)");
    plmtex("l", 4.6, 0.5, 0.5, fig->ylabel && fig->ylabel[0] ? fig->ylabel : "level k");
    char sub[240];
    double bwm = d->fmax / (double)d->nb[rmax];
    const spall_plot_band *u = d->used;
    if (u && u->hi > u->lo) {
        /* the band used: outlined on the row of the nearest level, in white and black */
        if (u->level >= 0.0) {
            size_t ru = 0;
            for (size_t r = 1; r < d->nl; r++) {
                double lr = d->levels ? d->levels[r] : (double)r, lb = d->levels ? d->levels[ru] : (double)ru;
                if (fabs(lr - u->level) < fabs(lb - u->level)) ru = r;
            }
            double y0 = (double)(d->nl - 1 - ru), y1 = y0 + 1.0;
            PLFLT px[5] = {u->lo, u->hi, u->hi, u->lo, u->lo}, py[5] = {y0, y0, y1, y1, y0};
            plcol0(SPALL_PLOT_COL_BG);
            plwidth(4.0);
            plline(5, px, py);
            plcol0(SPALL_PLOT_COL_AXES);
            plwidth(1.5);
            plline(5, px, py);
            plwidth(1.0);
        }
        if (u->hp > 0.0 && u->hp < d->fmax) {
            PLFLT hx[2] = {u->hp, u->hp}, hy[2] = {0.0, (double)d->nl};
            pllsty(2);
            plcol0(SPALL_PLOT_COL_BG);
            plwidth(2.0);
            plline(2, hx, hy);
            pllsty(1);
            plwidth(1.0);
        }
        plcol0(SPALL_PLOT_COL_AXES);
        char hp[48] = "";
        if (u->hp > 0.0) snprintf(hp, sizeof hp, ", high-pass %.0f Hz (dashed)", u->hp);
        snprintf(sub, sizeof sub, "%s%s%.0f-%.0f Hz at level %.3g (outlined)%s", u->method ? u->method : "",
                 u->method ? ": " : "", u->lo, u->hi, u->level, hp);
    } else {
        snprintf(sub, sizeof sub, "max SK = %.3g at level %.3g: centre %.4g Hz, bandwidth %.4g Hz",
                 kmax, d->levels ? d->levels[rmax] : (double)rmax, (jmax + 0.5) * bwm, bwm);
    }
    plschr(0.0, 0.9 * pg->scale);
    plmtex("t", 1.0, 0.5, 0.5, sub);
    if (fig->title && fig->title[0]) {
        plschr(0.0, 1.25 * pg->scale);
        plmtex("t", 2.3, 0.5, 0.5, fig->title);
    }
    plschr(0.0, 0.9 * pg->scale);
    PLFLT cw, ch;
    PLINT label_opts[1] = {PL_COLORBAR_LABEL_RIGHT};
    const char *labels[1] = {"spectral kurtosis"};
    const char *axis_opts[1] = {"bcvtm"};
    PLFLT ticks[1] = {0.0};
    PLINT sub_ticks[1] = {0};
    PLINT n_values[1] = {2};
    PLFLT vals[2] = {kmin, kmax};
    PLFLT *values[1] = {vals};
    plcolorbar(&cw, &ch, PL_COLORBAR_GRADIENT,
               PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.015, 0.0, 0.03,
               1.0, SPALL_PLOT_COL_BG, SPALL_PLOT_COL_AXES, 1, 0.0, 0.0, 0, 0.0, 1, label_opts,
               labels, 1, axis_opts, ticks, sub_ticks, n_values, (PLFLT_MATRIX)values);
    plschr(0.0, pg->scale);
    return SPALL_OK;
}

spall_status spall_plot_kurtogram(const spall_figure *fig, const double *const *rows,
                                  const size_t *nbands, size_t nlevel, const double *levels,
                                  double fmax)
{
    return spall_plot_kurtogram_band(fig, rows, nbands, nlevel, levels, fmax, NULL);
}

spall_status spall_plot_kurtogram_band(const spall_figure *fig, const double *const *rows,
                                       const size_t *nbands, size_t nlevel, const double *levels,
                                       double fmax, const spall_plot_band *used)
{
    spall_status st = check_arrays(fig, "kurtogram", nlevel, 1);
    if (st != SPALL_OK) return st;
    CHECK_PTR(fig, "kurtogram", rows);
    CHECK_PTR(fig, "kurtogram", nbands);
    if (!(fmax > 0.0) || !isfinite(fmax))
        return SPALL_ERROR(SPALL_ERANGE, "kurtogram plot %s: fmax = %g Hz: must be > 0",
                           fig->path_base, fmax);
    for (size_t r = 0; r < nlevel; r++)
        if (!rows[r] || nbands[r] < 1)
            return SPALL_ERROR(SPALL_EINVAL, "kurtogram plot %s: level row %zu is empty",
                               fig->path_base, r);
    kurt_data d = {rows, nbands, nlevel, levels, fmax, used};
    return spall_plot_render(fig, draw_kurtogram, &d);
}

/* ---- load distribution (polar) ---- */

typedef struct load_data {
    const double *psi, *q;
    size_t z;
} load_data;

/* A 1-2-5 step giving about four grid circles up to qmax. */
static double nice_step(double qmax)
{
    double raw = qmax / 4.0, p = pow(10.0, floor(log10(raw))), m = raw / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

/* Steps: polar frame with equal scales; grid circles at a 1-2-5 step labelled in N and
 * spokes every 30 deg; the rolling elements as grey squares on a ring outside the grid;
 * each element's load as a red spoke of length q from the centre. psi = 0 points down,
 * along the radial load (x = q sin psi, y = -q cos psi). */
static spall_status draw_load(const spall_figure *fig, const spall_plot_page *pg, const void *vd)
{
    const load_data *d = vd;
    double qmax = 0.0;
    for (size_t k = 0; k < d->z; k++)
        if (isfinite(d->q[k]) && d->q[k] > qmax) qmax = d->q[k];
    if (!(qmax > 0.0)) qmax = 1.0;
    double step = nice_step(qmax);
    double rgrid = ceil(qmax / step - 1e-9) * step;
    double rring = 1.12 * rgrid, R = 1.3 * rgrid;
    double x0 = SPALL_PLOT_VP_X0, x1 = SPALL_PLOT_VP_X1, y0 = SPALL_PLOT_VP_Y0,
           y1 = SPALL_PLOT_VP_Y1;
    double wpx = (x1 - x0) * pg->width, hpx = (y1 - y0) * pg->height, side = wpx < hpx ? wpx : hpx;
    double cx = 0.5 * (x0 + x1);
    plschr(0.0, pg->scale);
    plvpor(cx - 0.5 * side / pg->width, cx + 0.5 * side / pg->width, y1 - side / pg->height, y1);
    plwind(-R, R, -R, R);
    plcol0(SPALL_PLOT_COL_GRID);
    for (double r = step; r <= rgrid * (1.0 + 1e-9); r += step)
        plarc(0.0, 0.0, r, r, 0.0, 360.0, 0.0, 0);
    for (int a = 0; a < 360; a += 30) {
        double t = a * SPALL_PI / 180.0;
        pljoin(0.0, 0.0, rgrid * cos(t), rgrid * sin(t));
    }
    plcol0(SPALL_PLOT_COL_GREY);
    plschr(0.0, 0.8 * pg->scale);
    for (double r = step; r <= rgrid * (1.0 + 1e-9); r += step) {
        char lab[32];
        snprintf(lab, sizeof lab, "%g N", r);
        plptex(r * cos(SPALL_PI / 4.0), r * sin(SPALL_PI / 4.0), 1.0, 0.0, 0.0, lab);
    }
    plschr(0.0, pg->scale);
    plcol0(SPALL_PLOT_COL_AXES);
    plptex(0.0, -R * 0.97, 1.0, 0.0, 0.5, "#gq = 0: load line");
    pljoin(0.0, -rgrid * 1.02, 0.0, -R * 0.9);
    double e = 0.025 * R;
    for (size_t k = 0; k < d->z; k++) {
        double s = sin(d->psi[k]), c = -cos(d->psi[k]);
        double ex = rring * s, ey = rring * c;
        PLFLT px[4] = {ex - e, ex + e, ex + e, ex - e}, py[4] = {ey - e, ey - e, ey + e, ey + e};
        plcol0(SPALL_PLOT_COL_GREY);
        plfill(4, px, py);
        if (!(isfinite(d->q[k]) && d->q[k] > 0.0)) continue;
        plcol0(SPALL_PLOT_COL_SERIES + 1);
        plwidth(3.0);
        pljoin(0.0, 0.0, d->q[k] * s, d->q[k] * c);
        plwidth(1.0);
        double tx = d->q[k] * s, ty = d->q[k] * c, e2 = 0.6 * e;
        PLFLT qx[4] = {tx - e2, tx + e2, tx + e2, tx - e2},
              qy[4] = {ty - e2, ty - e2, ty + e2, ty + e2};
        plfill(4, qx, qy);
    }
    plcol0(SPALL_PLOT_COL_AXES);
    if (fig->title && fig->title[0]) {
        plschr(0.0, 1.25 * pg->scale);
        plmtex("t", 1.2, 0.5, 0.5, fig->title);
        plschr(0.0, pg->scale);
    }
    char lab[96];
    snprintf(lab, sizeof lab, "element load (N), max %.4g N", qmax);
    plmtex("b", 1.0, 0.5, 0.5, fig->xlabel && fig->xlabel[0] ? fig->xlabel : lab);
    return SPALL_OK;
}

spall_status spall_plot_load_polar(const spall_figure *fig, const double *psi, const double *q,
                                   size_t z)
{
    spall_status st = check_arrays(fig, "load", z, 1);
    if (st != SPALL_OK) return st;
    CHECK_PTR(fig, "load", psi);
    CHECK_PTR(fig, "load", q);
    for (size_t k = 0; k < z; k++)
        if (q[k] < 0.0)
            return SPALL_ERROR(SPALL_ERANGE, "load plot %s: q[%zu] = %g N: loads must be >= 0",
                               fig->path_base, k, q[k]);
    load_data d = {psi, q, z};
    return spall_plot_render(fig, draw_load, &d);
}
