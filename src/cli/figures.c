/* spall CLI: figures, the analysis of one channel, and the diagnosis in JSON and HTML. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/figures.h"
#include "spall/io.h"
#include "spall/case.h"
#include "spall/quasistatic.h"
#include "spall/signal.h"

static const char *const ext[3] = {".png", ".svg", ".pdf"};
static const unsigned bit[3] = {SPALL_PLOT_PNG, SPALL_PLOT_SVG, SPALL_PLOT_PDF};

void cli_fig_begin(cli_figs *F, spall_figure *fig, const char *name, const char *title,
                   const char *xlabel, const char *ylabel)
{
    spall_figure_init(fig);
    snprintf(F->base, sizeof F->base, "%s/%s", F->dir, name);
    fig->path_base = F->base;
    fig->formats = F->formats;
    fig->title = title;
    fig->xlabel = xlabel;
    fig->ylabel = ylabel;
    F->begin_st = SPALL_OK;
    for (int k = 0; k < 3; k++) {
        F->af[k] = NULL;
        F->tmpf[k] = NULL;
        if (!(F->formats & bit[k]) || F->begin_st != SPALL_OK) continue;
        char leaf[64], to[4200];
        snprintf(leaf, sizeof leaf, "%s%s", name, ext[k]);
        spall_status st;
        if (F->od) { /* a file of the run: committed, published and aborted with it */
            st = spall_afile_open(F->od, leaf, &F->af[k]);
            if (st == SPALL_OK) st = spall_afile_detach(F->af[k]);
            if (st == SPALL_OK) fig->file[k] = spall_afile_tmp_path(F->af[k]);
        } else {
            snprintf(to, sizeof to, "%s/%s", F->dir, leaf);
            st = spall_temp_create(to, &F->tmpf[k]);
            fig->file[k] = F->tmpf[k];
        }
        if (st != SPALL_OK) {
            F->begin_st = st;
            snprintf(F->begin_msg, sizeof F->begin_msg, "%s", spall_last_error());
        }
    }
    if (F->begin_st != SPALL_OK) fig->formats = 0; /* nothing is drawn: end reports why */
}

void cli_fig_end(cli_figs *F, const char *name, spall_status st, const char *caption)
{
    if (F->begin_st != SPALL_OK) {
        st = SPALL_ERROR(F->begin_st, "%s", F->begin_msg);
        F->begin_st = SPALL_OK;
    }
    for (int k = 0; k < 3; k++) {
        char to[4200];
        snprintf(to, sizeof to, "%s/%s%s", F->dir, name, ext[k]);
        if (F->af[k]) {
            if (st == SPALL_OK)
                st = spall_afile_commit(F->af[k]);
            else
                spall_afile_abort(F->af[k]);
            F->af[k] = NULL;
        } else if (F->tmpf[k]) {
            st = spall_temp_publish(F->tmpf[k], to, st);
            F->tmpf[k] = NULL;
        }
    }
    if (st != SPALL_OK) {
        F->failed++;
        if (!F->fatal && (st == SPALL_ESYS || st == SPALL_ENOMEM)) {
            F->fatal = st;
            snprintf(F->fatal_msg, sizeof F->fatal_msg, "%s", spall_last_error());
        }
        return;
    }
    if (F->n < sizeof F->name / sizeof F->name[0]) {
        snprintf(F->name[F->n], sizeof F->name[0], "%s", name);
        snprintf(F->caption[F->n], sizeof F->caption[0], "%s", caption);
        F->n++;
    }
}

/* Every encoded plot is also listed here until the report releases it, so that a run
 * that fails between its figures and its report exits with the memory still reachable.
 * Per thread: a run's figures and report are made in one thread (a batch runs records in
 * several). */
static _Thread_local char *plots_pending[64];

void cli_fig_plot(cli_figs *F, const char *name, const spall_report_plot *p)
{
    if (F->no_js || F->n == 0 || F->n > sizeof F->plot / sizeof F->plot[0] ||
        strcmp(F->name[F->n - 1], name) != 0 || F->plot[F->n - 1])
        return;
    char *json = NULL;
    if (spall_report_plot_encode(p, &json) != SPALL_OK) return; /* the static figure stays */
    for (size_t k = 0; k < sizeof plots_pending / sizeof plots_pending[0]; k++)
        if (!plots_pending[k]) {
            plots_pending[k] = json;
            F->plot[F->n - 1] = json;
            return;
        }
    free(json);
}

static void figs_release(cli_figs *F)
{
    for (size_t i = 0; i < sizeof F->plot / sizeof F->plot[0]; i++) {
        if (!F->plot[i]) continue;
        for (size_t k = 0; k < sizeof plots_pending / sizeof plots_pending[0]; k++)
            if (plots_pending[k] == F->plot[i]) plots_pending[k] = NULL;
        free(F->plot[i]);
        F->plot[i] = NULL;
    }
}

void cli_figs_report(const cli_figs *F, spall_report *r)
{
    for (size_t i = 0; r && i < F->n; i++) {
        if (spall_report_figure(r, F->name[i], F->formats, F->caption[i]) != SPALL_OK) continue;
        if (i < sizeof F->plot / sizeof F->plot[0] && F->plot[i])
            spall_report_figure_plot_encoded(r, F->plot[i]);
    }
}

/* Every k-th sample so that at most `cap` remain (k = 1 below the cap). */
static size_t keep_stride(size_t n, size_t cap)
{
    return n <= cap ? 1 : (n + cap - 1) / cap;
}

/* Sampled copies (every k-th) of up to 8 columns; *m receives the count. The caller frees
 * out[0] (one block). */
static int stride_copy(const double *const *cols, size_t ncol, size_t n, size_t k, double **out,
                       size_t *m)
{
    size_t mm = (n + k - 1) / k;
    double *blk = malloc((ncol ? ncol : 1) * mm * sizeof *blk);
    if (!blk) return 0;
    for (size_t c = 0; c < ncol; c++) {
        out[c] = blk + c * mm;
        for (size_t i = 0; i < mm; i++)
            out[c][i] = cols[c][i * k];
    }
    *m = mm;
    return 1;
}

#define PLOT_POINTS_CAP ((size_t)1 << 18) /* chosen: samples of an orbit kept in the page */

/* A line plot of ys[0..ny-1] against t (time history, contact forces); at most 8 series. */
static void line_plot(cli_figs *F, const char *name, const char *xl, const char *yl,
                      const double *t, size_t n, const double *const *ys, size_t ny,
                      const char *const *names)
{
    spall_report_plot p;
    memset(&p, 0, sizeof p);
    char note[160] = "";
    p.kind = SPALL_REPORT_LINES;
    p.xlabel = xl;
    p.ylabel = yl;
    p.n = n;
    p.x = t;
    p.nseries = ny > 8 ? 8 : ny;
    p.y = ys;
    p.names = names;
    if (ny > 8) {
        snprintf(note, sizeof note,
                 "The first 8 of the %zu series are shown here; the figure file has all.", ny);
        p.note = note;
    }
    cli_fig_plot(F, name, &p);
}

/* A point plot of y against x (orbit, phase trajectory: joined; Poincare map: dots). */
static void point_plot(cli_figs *F, const char *name, const char *xl, const char *yl,
                       const double *x, const double *y, size_t n, int path, int equal)
{
    size_t k = keep_stride(n, PLOT_POINTS_CAP), m = 0;
    double *c[2];
    const double *src[2] = {x, y};
    if (!stride_copy(src, 2, n, k, c, &m)) return;
    spall_report_plot p;
    memset(&p, 0, sizeof p);
    char note[160] = "";
    p.kind = SPALL_REPORT_POINTS;
    p.xlabel = xl;
    p.ylabel = yl;
    p.n = m;
    p.x = c[0];
    p.nseries = 1;
    const double *ys[1] = {c[1]};
    p.y = ys;
    p.path = path;
    p.equal = equal;
    if (k > 1) {
        snprintf(note, sizeof note,
                 "Every %zu%s sample of the %zu is shown here; the figure file has all.", k,
                 k == 2   ? "nd"
                 : k == 3 ? "rd"
                          : "th",
                 n);
        p.note = note;
    }
    cli_fig_plot(F, name, &p);
    free(c[0]);
}

static cJSON *line_json(const spall_line *L, int order)
{
    cJSON *l = cJSON_CreateObject();
    if (order > 0) cJSON_AddNumberToObject(l, "order", order);
    cli_json_num(l, "expected_hz", L->f_expected);
    cli_json_num(l, "peak_hz", L->f);
    cli_json_num(l, "amplitude", L->amp);
    cli_json_num(l, "snr_db", L->snr_db);
    cli_json_num(l, "threshold_db", L->thr_db);
    cli_json_num(l, "p_value", L->p);
    cJSON_AddBoolToObject(l, "found", L->found);
    if (L->shaft_coincident) cJSON_AddBoolToObject(l, "shaft_coincident", 1);
    return l;
}

static void methods_json(cJSON *e, const char *key, unsigned mask)
{
    cJSON *arr = cJSON_AddArrayToObject(e, key);
    for (int m = 0; m < SPALL_METHOD_COUNT; m++)
        if (mask & (1u << m)) cJSON_AddItemToArray(arr, cJSON_CreateString(spall_method_name(m)));
}

cJSON *cli_diagnosis_json(const spall_diagnosis *dg, int combined)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "verdict", dg->verdict ? dg->verdict : "no fault detected");
    cJSON_AddStringToObject(o, "fault", dg->fault >= 0 ? dg->hyp[dg->fault].key : "none");
    if (combined) cJSON_AddBoolToObject(o, "confident", dg->confident);
    cJSON_AddStringToObject(o, "evidence", dg->evidence);
    cJSON_AddBoolToObject(o, "cage_line_in_raw_spectrum", dg->cage_direct);
    cJSON *arr = cJSON_AddArrayToObject(o, "ranked");
    for (int i = 0; i < SPALL_FAULT_COUNT; i++) {
        const spall_hypothesis *h = &dg->hyp[dg->rank[i]];
        cJSON *e = cJSON_CreateObject();
        cJSON_AddStringToObject(e, "hypothesis", h->name);
        cJSON_AddStringToObject(e, "line", h->key);
        cJSON_AddStringToObject(e, "level", spall_evidence_name(h->level));
        cli_json_num(e, "p_family", h->p_family);
        cJSON_AddNumberToObject(e, "lines_pooled", h->nlines);
        cli_json_num(e, "modulation_depth", h->depth);
        cli_json_num(e, "kinematic_hz", h->f_kin);
        cli_json_num(e, "score", h->score);
        cJSON_AddBoolToObject(e, "passed", h->passed);
        if (combined) {
            cJSON_AddBoolToObject(e, "confident", h->confident);
            cJSON_AddBoolToObject(e, "periodic", h->periodic);
            methods_json(e, "clear_in", h->methods_clear);
            methods_json(e, "weak_in", h->methods_weak);
        }
        if (h->shallow) cJSON_AddBoolToObject(e, "shallow", 1);
        if (h->kind == SPALL_FAULT_ELEMENT) cJSON_AddBoolToObject(e, "via_ftf_family", h->via_ftf);
        cJSON_AddNumberToObject(e, "harmonics_found", h->harmonics_found);
        cJSON_AddNumberToObject(e, "sidebands_found", h->sidebands_found);
        cli_json_num(e, "sideband_spacing_hz", h->sb_spacing);
        cJSON *hs = cJSON_AddArrayToObject(e, "harmonics");
        for (int k = 0; k < h->nharm; k++) cJSON_AddItemToArray(hs, line_json(&h->harm[k], k + 1));
        if (h->sb_spacing > 0.0) {
            cJSON *sb = cJSON_AddArrayToObject(e, "sidebands");
            for (int k = 0; k < h->nharm; k++) {
                cJSON *pair = cJSON_CreateObject();
                cJSON_AddNumberToObject(pair, "order", k + 1);
                cJSON_AddItemToObject(pair, "lower", line_json(&h->sb_lo[k], 0));
                cJSON_AddItemToObject(pair, "upper", line_json(&h->sb_hi[k], 0));
                cJSON_AddItemToArray(sb, pair);
            }
        }
        if (h->has_extra) cJSON_AddItemToObject(e, "bsf_line", line_json(&h->extra, 0));
        cJSON_AddItemToArray(arr, e);
    }
    return o;
}

static spall_status write_two(spall_outdir *d, const char *base, const char *n1, const char *u1,
                              const char *n2, const char *u2, size_t n, const double *a,
                              const double *b)
{
    spall_column cols[2] = {{n1, u1}, {n2, u2}};
    const double *data[2] = {a, b};
    return spall_table_write(d, base, SPALL_OUT_CSV, 2, cols, n, data);
}

spall_status cli_analysis(const double *x, size_t n, double fs, const char *channel,
                          const char *unit, const spall_freqs *f, const spall_diag_options *dopt,
                          spall_outdir *d, cli_figs *F, cJSON **json_out, spall_diagnosis *diag_out)
{
    spall_analysis *a = NULL;
    spall_spectrum *sp = NULL;
    double *amp = NULL, *freq = NULL, *xd = NULL, *sesf = NULL;
    cJSON *o = NULL;
    spall_status st = spall_analysis_run(x, n, fs, f, dopt, &a);
    if (st) return st;
    /* amplitude spectrum of the mean-removed record (Hann, amplitude-correct) */
    size_t m = a->n;
    const double *xs = x + (n - m);
    xd = malloc(m * sizeof *xd);
    if (!xd) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < m; i++) xd[i] = xs[i] - a->stats.mean;
    st = spall_spectrum_create(m, "hann", &sp);
    if (st) goto done;
    size_t nb = spall_spectrum_bins(sp);
    amp = malloc(nb * sizeof *amp);
    freq = malloc(nb * sizeof *freq);
    sesf = malloc(a->nbins * sizeof *sesf);
    if (!amp || !freq || !sesf) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto done;
    }
    st = spall_spectrum_amplitude(sp, xd, amp);
    if (st) goto done;
    for (size_t i = 0; i < nb; i++) freq[i] = i * fs / (double)m;
    for (size_t i = 0; i < a->nbins; i++) sesf[i] = i * a->df;
    if (d) {
        char u2[40];
        snprintf(u2, sizeof u2, "(%s)^2", unit);
        st = write_two(d, "spectrum", "f", "Hz", "amplitude", unit, nb, freq, amp);
        if (!st) st = write_two(d, "envelope_spectrum", "f", "Hz", "ses", u2, a->nbins, sesf, a->ses);
        if (st) goto done;
        if (a->kurtogram.nrows > 0) {
            const spall_kurtogram_map *km = &a->kurtogram;
            size_t nk = km->nkurt;
            double *lev = malloc(nk * sizeof *lev), *flo = malloc(nk * sizeof *flo),
                   *fhi = malloc(nk * sizeof *fhi), *kv = malloc(nk * sizeof *kv);
            if (!lev || !flo || !fhi || !kv) {
                free(lev); free(flo); free(fhi); free(kv);
                st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
                goto done;
            }
            size_t q = 0;
            for (int r = 0; r < km->nrows; r++)
                for (size_t i = 0; i < km->nbands[r]; i++, q++) {
                    lev[q] = km->level[r];
                    flo[q] = i * km->bw[r];
                    fhi[q] = (i + 1) * km->bw[r];
                    kv[q] = km->kurt[km->offset[r] + i];
                }
            spall_column cols[4] = {{"level", ""}, {"f_lo", "Hz"}, {"f_hi", "Hz"}, {"kurtosis", ""}};
            const double *data[4] = {lev, flo, fhi, kv};
            st = spall_table_write(d, "kurtogram", SPALL_OUT_CSV, 4, cols, q, data);
            free(lev); free(flo); free(fhi); free(kv);
            if (st) goto done;
        }
    }
    o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "channel", channel);
    cJSON_AddStringToObject(o, "unit", unit);
    cli_json_num(o, "sample_rate_hz", fs);
    cJSON_AddNumberToObject(o, "samples_used", (double)m);
    cJSON *s = cJSON_AddObjectToObject(o, "statistics");
    cli_json_num(s, "mean", a->stats.mean);
    cli_json_num(s, "rms", a->stats.rms);
    cli_json_num(s, "std", a->stats.std);
    cli_json_num(s, "peak", a->stats.peak);
    cli_json_num(s, "peak_to_peak", a->stats.peak_to_peak);
    cli_json_num(s, "crest_factor", a->stats.crest);
    cli_json_num(s, "kurtosis", a->stats.kurtosis);
    cli_json_num(s, "skewness", a->stats.skewness);
    cJSON *band = cJSON_AddObjectToObject(o, "demodulation_band");
    cJSON_AddStringToObject(band, "method", spall_method_name(a->primary));
    cJSON_AddStringToObject(band, "chosen_by", a->band_mode == SPALL_BAND_KURTOGRAM ? "kurtogram"
                                               : a->band_mode == SPALL_BAND_FIXED ? "fixed" : "full");
    cli_json_num(band, "low_hz", a->band_lo);
    cli_json_num(band, "high_hz", a->band_hi);
    cli_json_num(band, "centre_hz", a->band_fc);
    cli_json_num(band, "bandwidth_hz", a->band_bw);
    cli_json_num(band, "kurtogram_level", a->band_level);
    cli_json_num(band, "kurtosis", a->band_kurtosis);
    cli_json_num(o, "tolerance", dopt->tol);
    cJSON_AddBoolToObject(o, "prewhitened", a->prewhitened);
    cli_json_num(o, "highpass_hz", a->highpass);
    cli_json_num(o, "instrument_floor_rms", a->floor_rms);
    cli_json_num(o, "synchronous_energy_fraction", a->synchronous_fraction);
    cli_json_num(o, "discrete_energy_fraction", a->discrete_fraction);
    cli_json_num(o, "residual_over_floor_db", a->residual_over_floor_db);
    if (a->kurtogram_method >= 0)
        cJSON_AddStringToObject(o, "kurtogram_method", a->method[a->kurtogram_method].name);
    cJSON_AddNumberToObject(o, "subharmonic_order", a->subharmonic_order);
    cJSON_AddStringToObject(o, "primary_method", spall_method_name(a->primary));
    cJSON_AddItemToObject(o, "diagnosis", cli_diagnosis_json(&a->diag, 1));
    cJSON *ms = cJSON_AddArrayToObject(o, "methods");
    for (int mi = 0; mi < SPALL_METHOD_COUNT; mi++) {
        const spall_method_result *mr = &a->method[mi];
        if (!mr->ran) continue;
        cJSON *mj = cJSON_CreateObject();
        cJSON_AddStringToObject(mj, "method", mr->name);
        cli_json_num(mj, "band_low_hz", mr->band_lo);
        cli_json_num(mj, "band_high_hz", mr->band_hi);
        cli_json_num(mj, "kurtogram_level", mr->band_level);
        cli_json_num(mj, "band_kurtosis", mr->band_kurtosis);
        cli_json_num(mj, "ses_mean", mr->ses_mean);
        cJSON_AddItemToObject(mj, "diagnosis", cli_diagnosis_json(&mr->diag, 0));
        cJSON_AddItemToArray(ms, mj);
    }
    if (diag_out) *diag_out = a->diag;
    if (F) {
        const spall_kurtogram_map *km = &a->kurtogram;
        const double **rows = km->nrows > 0 ? malloc((size_t)km->nrows * sizeof *rows) : NULL;
        for (int r = 0; rows && r < km->nrows; r++) rows[r] = km->kurt + km->offset[r];
        spall_plot_band used = {0.0, 0.0, -1.0, a->highpass, NULL};
        if (a->kurtogram_method >= 0) {
            const spall_method_result *mr = &a->method[a->kurtogram_method];
            used.lo = mr->band_lo;
            used.hi = mr->band_hi;
            used.level = mr->band_level;
            used.method = mr->name;
        }
        cli_analysis_figures(F, channel, unit, f, fs, freq, amp, nb, sesf, a->ses, a->nbins,
                             a->band_lo, a->band_hi, rows, km->nbands, km->level,
                             rows ? (size_t)km->nrows : 0, &used, dopt->tol);
        free((void *)rows);
    }
    *json_out = o;
    o = NULL;
done:
    cJSON_Delete(o);
    spall_analysis_free(a);
    spall_spectrum_free(sp);
    free(amp);
    free(freq);
    free(xd);
    free(sesf);
    return st;
}

/* A spectrum with the bearing's fault-frequency layers and the diagnosis's tolerance band
 * (spall_diag_options.tol); opens on 0..fshow like the static figure. */
static void spectrum_plot(cli_figs *F, const char *name, const char *xl, const char *yl,
                          const double *freq, const double *amp, size_t nb, const spall_freqs *f,
                          double fshow, double tol)
{
    spall_report_plot p;
    memset(&p, 0, sizeof p);
    p.kind = SPALL_REPORT_LINES;
    p.xlabel = xl;
    p.ylabel = yl;
    p.n = nb;
    p.x = freq;
    p.nseries = 1;
    const double *ys[1] = {amp};
    p.y = ys;
    p.logy = 1;
    p.freqs = f;
    p.tol = tol;
    p.view_x0 = 0.0;
    p.view_x1 = fshow;
    cli_fig_plot(F, name, &p);
}

/* A squared-envelope spectrum figure (frequencies or orders x) up to xmax, the fault lines
 * of f marked and their +-tol search bands shaded, with its interactive plot. */
static void ses_figure(cli_figs *F, const char *name, const char *title, const char *xl, const char *yl,
                       const double *x, const double *ses, size_t n, const spall_freqs *f, double xmax,
                       double tol, const char *cap)
{
    spall_figure fig;
    spall_plot_mark marks[256];
    spall_plot_fault_band bands[256];
    size_t nm = 0, nbd = 0;
    cli_fig_begin(F, &fig, name, title, xl, yl);
    fig.xmin = 0;
    fig.xmax = xmax;
    spall_plot_marks_bearing(f, SPALL_MARK_ALL, 3, xmax, marks, 256, &nm);
    if (spall_plot_fault_bands(f, SPALL_MARK_ALL, 3, tol, xmax, bands, 256, &nbd)) nbd = 0;
    cli_fig_end(F, name, spall_plot_spectrum_bands(&fig, x, ses, n, marks, nm, bands, nbd), cap);
    spectrum_plot(F, name, xl, yl, x, ses, n, f, xmax, tol);
}

void cli_analysis_figures(cli_figs *F, const char *channel, const char *unit, const spall_freqs *f,
                          double fs, const double *freq, const double *amp, size_t nb,
                          const double *sesf, const double *ses, size_t nses, double band_lo,
                          double band_hi, const double *const *rows, const size_t *nbands,
                          const double *levels, size_t nrows, const spall_plot_band *used, double tol)
{
    spall_figure fig;
    spall_plot_mark marks[256];
    size_t nm = 0;
    double fmx = fmin(fs / 2, 6.0 * fmax(f->bpfi, fmax(f->bpfo, f->bsf2)));
    char yl[96], title[200];
    if (freq && amp && nb > 1) {
        snprintf(yl, sizeof yl, "amplitude (%s)", unit);
        snprintf(title, sizeof title, "Amplitude spectrum of %s (Hann window)", channel);
        cli_fig_begin(F, &fig, "spectrum", title, "frequency f (Hz)", yl);
        fig.xmin = 0;
        fig.xmax = fmx;
        spall_plot_marks_bearing(f, SPALL_MARK_ALL, 3, fmx, marks, 256, &nm);
        cli_fig_end(F, "spectrum", spall_plot_spectrum(&fig, freq, amp, nb, marks, nm),
                    "Amplitude spectrum of the record, with the bearing's characteristic frequencies and harmonics");
        spectrum_plot(F, "spectrum", "frequency f (Hz)", yl, freq, amp, nb, f, fmx, tol);
    }
    if (sesf && ses && nses > 1) {
        double emax = fmin(fs / 2, 4.0 * fmax(f->bpfi, fmax(f->bpfo, f->bsf2)));
        snprintf(yl, sizeof yl, "squared envelope (%s)^2", unit);
        snprintf(title, sizeof title, "Squared-envelope spectrum of %s, band %.0f-%.0f Hz", channel,
                 band_lo, band_hi);
        char cap[200];
        snprintf(cap, sizeof cap, "Squared-envelope spectrum in the demodulation band, with the fault frequencies "
                 "marked and their +-%g %% search bands (harmonics, sidebands) shaded", 100 * tol);
        ses_figure(F, "envelope_spectrum", title, "frequency f (Hz)", yl, sesf, ses, nses, f, emax, tol, cap);
    }
    if (rows && nrows > 0) {
        cli_fig_begin(F, &fig, "kurtogram", "Fast kurtogram (Antoni 2007)", "frequency f (Hz)", "level k");
        cli_fig_end(F, "kurtogram", spall_plot_kurtogram_band(&fig, rows, nbands, nrows, levels, fs / 2, used),
                    "Fast kurtogram: spectral kurtosis per band and level; the band of largest kurtosis is demodulated");
        spall_report_plot p;
        memset(&p, 0, sizeof p);
        p.kind = SPALL_REPORT_BANDS;
        p.xlabel = "frequency f (Hz)";
        p.ylabel = "level k";
        p.vlabel = "spectral kurtosis";
        p.nrows = nrows;
        p.nbands = nbands;
        p.rows = rows;
        p.levels = levels;
        p.fmax = fs / 2;
        cli_fig_plot(F, "kurtogram", &p);
    }
}

void cli_order_figure(cli_figs *F, const char *channel, const char *unit, const spall_freqs *orders,
                      const double *ord, const double *ses, size_t nses, int samples_per_rev, double band_lo,
                      double band_hi, double tol)
{
    if (!ord || !ses || nses < 2) return;
    double omax = fmin(0.5 * samples_per_rev, 4.0 * fmax(orders->bpfi, fmax(orders->bpfo, orders->bsf2)));
    char yl[96], title[200], cap[200];
    snprintf(yl, sizeof yl, "squared envelope (%s)^2", unit);
    snprintf(title, sizeof title, "Order-domain SES of %s, band %.0f-%.0f orders", channel, band_lo, band_hi);
    snprintf(cap, sizeof cap, "Squared-envelope spectrum of the record resampled to constant angle steps (computed "
             "order tracking), with the fault orders and their +-%g %% bands", 100 * tol);
    ses_figure(F, "order_envelope_spectrum", title, "order (multiples of the shaft speed)", yl, ord, ses, nses,
               orders, omax, tol, cap);
}

void cli_run_figures(cli_figs *F, const cli_run_data *d)
{
    spall_figure fig;
    char xl[96], yl[96];
    if (d->n < 2) return;
    size_t first = 0;
    while (first + 1 < d->n && d->t[d->n - 1] - d->t[first] > d->t_show) first++;
    if (d->x && d->y) {
        const double *ys[2] = {d->x + first, d->y + first};
        static const char *const names[2] = {"x", "y"};
        snprintf(yl, sizeof yl, "shaft displacement (%s)", d->xunit);
        cli_fig_begin(F, &fig, "time_history", "Shaft-centre displacement (steady state)", "time t (s)", yl);
        fig.names = names;
        cli_fig_end(F, "time_history", spall_plot_time_history(&fig, d->t + first, d->n - first, ys, 2),
                    "Shaft-centre displacement x and y over the last revolutions of the steady state");
        line_plot(F, "time_history", "time t (s)", yl, d->t + first, d->n - first, ys, 2, names);
        snprintf(xl, sizeof xl, "displacement x (%s)", d->xunit);
        snprintf(yl, sizeof yl, "displacement y (%s)", d->xunit);
        cli_fig_begin(F, &fig, "orbit", "Shaft-centre orbit", xl, yl);
        cli_fig_end(F, "orbit", spall_plot_orbit(&fig, d->x, d->y, d->n),
                    "Shaft-centre orbit (x against y, equal scales) over the kept record");
        point_plot(F, "orbit", xl, yl, d->x, d->y, d->n, 1, 1);
    }
    if (d->x && d->vx) {
        snprintf(xl, sizeof xl, "displacement x (%s)", d->xunit);
        snprintf(yl, sizeof yl, "velocity vx (%s)", d->vunit);
        cli_fig_begin(F, &fig, "phase", "Phase trajectory", xl, yl);
        cli_fig_end(F, "phase", spall_plot_phase(&fig, d->x, d->vx, d->n), "Phase trajectory (x against its velocity)");
        point_plot(F, "phase", xl, yl, d->x, d->vx, d->n, 1, 0);
    }
    if (d->np > 0 && d->px && d->py) {
        char title[96];
        snprintf(title, sizeof title, "Poincare map (%s period, %zu points)", d->section, d->np);
        snprintf(xl, sizeof xl, "%s (%s)", d->pxname, d->pxunit);
        snprintf(yl, sizeof yl, "%s (%s)", d->pyname, d->pyunit);
        cli_fig_begin(F, &fig, "poincare", title, xl, yl);
        cli_fig_end(F, "poincare", spall_plot_poincare(&fig, d->px, d->py, d->np),
                    "Poincare map: the state sampled once per period of the primary section");
        if (d->np >= 2) point_plot(F, "poincare", xl, yl, d->px, d->py, d->np, 0, 0);
    }
    if (d->nq > 0 && d->q) {
        const double **qs = malloc(d->nq * sizeof *qs);
        if (qs) {
            for (size_t e = 0; e < d->nq; e++) qs[e] = d->q[e] + first;
            cli_fig_begin(F, &fig, "contact_forces", "Contact force per element", "time t (s)", "contact force Q (N)");
            cli_fig_end(F, "contact_forces", spall_plot_contact_forces(&fig, d->t + first, d->n - first, qs, d->nq),
                        "Contact force of every rolling element against time");
            char qn[8][8];
            const char *qnames[8];
            for (size_t e = 0; e < 8; e++) {
                snprintf(qn[e], sizeof qn[e], "Q%zu", e + 1);
                qnames[e] = qn[e];
            }
            line_plot(F, "contact_forces", "time t (s)", "contact force Q (N)", d->t + first,
                      d->n - first, qs, d->nq, qnames);
            free((void *)qs);
        }
    }
}

void cli_load_figure(cli_figs *F, const spall_case *c, const spall_bearing *b)
{
    if (!(c->operating.radial_load > 0) || b->rows != 1) return;
    spall_quasistatic_input in;
    spall_quasistatic_init(&in, b);
    in.fr = c->operating.radial_load + c->rotor.mass * c->rotor.gravity;
    in.fr_angle = c->operating.load_angle;
    if (c->bearing.contact_stiffness > 0) in.k = c->bearing.contact_stiffness;
    if (c->bearing.contact_exponent > 0) in.n = c->bearing.contact_exponent;
    spall_quasistatic_result *q = malloc(sizeof *q);
    if (!q) return;
    if (spall_quasistatic_solve(b, &in, q) == SPALL_OK) {
        double psi[SPALL_QS_MAX_ELEMENTS], load[SPALL_QS_MAX_ELEMENTS];
        for (int j = 0; j < q->count; j++) {
            psi[j] = q->el[j].phi - in.fr_angle;
            load[j] = q->el[j].q;
        }
        char title[128];
        snprintf(title, sizeof title, "Quasi-static load distribution, F_r = %g N", in.fr);
        spall_figure fig;
        cli_fig_begin(F, &fig, "load_distribution", title, "", "element load Q (N)");
        cli_fig_end(F, "load_distribution", spall_plot_load_polar(&fig, psi, load, (size_t)q->count),
                    "Quasi-static element loads around the bearing (load line down), from the Jones/Harris solver");
    }
    free(q);
}

/* ---------------------------------------------------------------- report from JSON */

static const cJSON *jget(const cJSON *o, const char *k)
{
    return o ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
}

static double jnum(const cJSON *o, const char *k)
{
    const cJSON *v = jget(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const char *jstr(const cJSON *o, const char *k)
{
    const cJSON *v = jget(o, k);
    return cJSON_IsString(v) && v->valuestring ? v->valuestring : NULL;
}

static const char *jstro(const cJSON *o, const char *k, const char *def)
{
    const char *v = jstr(o, k);
    return v ? v : def;
}

static void join_strings(const cJSON *arr, char *buf, size_t cap)
{
    buf[0] = '\0';
    const cJSON *e;
    size_t len = 0;
    cJSON_ArrayForEach(e, arr) {
        if (!cJSON_IsString(e)) continue;
        int w = snprintf(buf + len, cap - len, "%s%s", len ? ", " : "", e->valuestring);
        if (w < 0 || (size_t)w >= cap - len) break;
        len += (size_t)w;
    }
    if (!len) snprintf(buf, cap, "-");
}

/* The verdict in the same words as the terminal and summary.json, the hypotheses with their
 * graded evidence, and each method's own result. */
static void report_diagnosis_json(spall_report *r, const cJSON *dg, const cJSON *methods)
{
    const char *ev = jstr(dg, "evidence");
    spall_report_note(r, SPALL_NOTE_VERDICT, ev ? ev : jstro(dg, "verdict", "?"));
    const cJSON *ranked = jget(dg, "ranked");
    int n = cJSON_GetArraySize(ranked);
    if (n > 0) {
        if (n > 8) n = 8;
        enum { NC = 8 };
        static const char *const head[NC] = {"hypothesis", "level", "p (family)", "modulation depth",
                                             "clear in", "weak in", "harmonics / sidebands",
                                             "line (Hz), SNR (dB)"};
        const char *cells[9 * NC];
        char store[8][NC][96];
        for (int j = 0; j < NC; j++) cells[j] = head[j];
        for (int i = 0; i < n; i++) {
            const cJSON *h = cJSON_GetArrayItem(ranked, i);
            const cJSON *h0 = cJSON_GetArrayItem(jget(h, "harmonics"), 0);
            snprintf(store[i][0], 96, "%s (%s)%s", jstro(h, "hypothesis", "?"), jstro(h, "line", "?"),
                     cJSON_IsTrue(jget(h, "periodic")) ? ", periodic" : "");
            snprintf(store[i][1], 96, "%s", jstro(h, "level", "?"));
            snprintf(store[i][2], 96, "%.2g", jnum(h, "p_family"));
            snprintf(store[i][3], 96, "%.3g", jnum(h, "modulation_depth"));
            join_strings(jget(h, "clear_in"), store[i][4], 96);
            join_strings(jget(h, "weak_in"), store[i][5], 96);
            snprintf(store[i][6], 96, "%d / %d", (int)jnum(h, "harmonics_found"), (int)jnum(h, "sidebands_found"));
            snprintf(store[i][7], 96, "%.2f (kin. %.2f), %.1f", jnum(h0, "peak_hz"), jnum(h, "kinematic_hz"),
                     jnum(h0, "snr_db"));
            for (int j = 0; j < NC; j++) cells[(i + 1) * NC + j] = store[i][j];
        }
        spall_report_table(r, "Fault hypotheses, best first: graded evidence of the benchmark method, "
                           "the methods where each family is clear or weak", (size_t)n + 1, NC, cells, 1);
    }
    int nm = cJSON_GetArraySize(methods);
    if (nm > 0) {
        if (nm > 3) nm = 3;
        enum { MC = 5 };
        static const char *const head[MC] = {"method", "band (Hz)", "band kurtosis", "verdict of the method",
                                             "families (level)"};
        const char *cells[4 * MC];
        char store[3][MC][160];
        for (int j = 0; j < MC; j++) cells[j] = head[j];
        for (int i = 0; i < nm; i++) {
            const cJSON *m = cJSON_GetArrayItem(methods, i), *md = jget(m, "diagnosis");
            snprintf(store[i][0], 160, "%s", jstro(m, "method", "?"));
            snprintf(store[i][1], 160, "%.6g - %.6g", jnum(m, "band_low_hz"), jnum(m, "band_high_hz"));
            snprintf(store[i][2], 160, "%.3g", jnum(m, "band_kurtosis"));
            snprintf(store[i][3], 160, "%s", jstro(md, "verdict", "?"));
            size_t len = 0;
            store[i][4][0] = '\0';
            const cJSON *h;
            cJSON_ArrayForEach(h, jget(md, "ranked")) {
                int w = snprintf(store[i][4] + len, 160 - len, "%s%s %s", len ? ", " : "",
                                 jstro(h, "line", "?"), jstro(h, "level", "?"));
                if (w < 0 || (size_t)w >= 160 - len) break;
                len += (size_t)w;
            }
            for (int j = 0; j < MC; j++) cells[(i + 1) * MC + j] = store[i][j];
        }
        spall_report_table(r, "The three methods of Smith & Randall's benchmark (MSSP 64-65, 2015): "
                           "kurtogram band; cepstral pre-whitening; discrete components removed, kurtogram band",
                           (size_t)nm + 1, MC, cells, 1);
    }
}

/* The defect-size sections of a `spall size` summary: the estimate (or why there is none)
 * and the matched simulation. */
static void report_size_json(spall_report *r, const cJSON *sz, const cJSON *mj)
{
    spall_report_section(r, "Defect size");
    char msg[512];
    if (cJSON_IsTrue(jget(sz, "estimated"))) {
        snprintf(msg, sizeof msg, "%s race spall: width %.3f mm +- %.3f mm (standard error over the blocks of "
                 "passes; block IQR %.3f mm)", jstro(sz, "race", "?"), jnum(sz, "width_mm"), jnum(sz, "width_se_mm"),
                 jnum(sz, "width_iqr_mm"));
        spall_report_note(r, SPALL_NOTE_VERDICT, msg);
        spall_report_kvf(r, "entry to exit", "%.4f ms +- %.4f ms", jnum(sz, "dt_ms"), jnum(sz, "dt_se_ms"));
        spall_report_kvf(r, "element speed relative to the race", "%.4g m/s (race radius %.4g mm)",
                         jnum(sz, "v_rel_m_per_s"), jnum(sz, "race_radius_mm"));
    } else {
        snprintf(msg, sizeof msg, "No estimate (%s): %s", jstro(sz, "outcome", "?"), jstro(sz, "reason", ""));
        spall_report_note(r, SPALL_NOTE_WARNING, msg);
    }
    spall_report_kvf(r, "passes averaged", "%.0f in %.0f blocks; fault frequency %.6g Hz (kinematic %.6g Hz)",
                     jnum(sz, "passes"), jnum(sz, "blocks"), jnum(sz, "f_fault_hz"), jnum(sz, "f_kinematic_hz"));
    const cJSON *bj = jget(sz, "bands");
    spall_report_kvf(r, "bands", "exit: resonance band %.6g - %.6g Hz; entry: low band %.6g - %.6g Hz",
                     jnum(bj, "resonance_lo_hz"), jnum(bj, "resonance_hi_hz"), jnum(bj, "low_lo_hz"),
                     jnum(bj, "low_hi_hz"));
    if (mj) {
        spall_report_section(r, "Matched simulation");
        spall_report_kv(r, "model", jstro(mj, "model", "?"));
        spall_report_kv(r, "fitted", jstro(mj, "fitted", "?"));
        spall_report_kvf(r, "width", "%.4g mm (from %.4g mm; grid %.4g - %.4g mm%s)", jnum(mj, "width_mm"),
                         jnum(mj, "initial_width_mm"), jnum(mj, "grid_lo_mm"), jnum(mj, "grid_hi_mm"),
                         cJSON_IsTrue(jget(mj, "at_grid_edge")) ? ", at its edge: not a fit" : "");
        spall_report_kvf(r, "misfit (residual)", "%.4g, over %.0f simulations", jnum(mj, "misfit"),
                         jnum(mj, "simulations"));
    }
}

spall_status cli_report_from_summary(const char *dir, const cJSON *s, cli_figs *F)
{
    const char *kind = jstr(s, "spall_result");
    char title[320];
    const cJSON *in = jget(s, "input");
    if (kind && (strcmp(kind, "analyze") == 0 || strcmp(kind, "size") == 0))
        snprintf(title, sizeof title, "spall %s: %s (%s)", kind, jstro(in, "path", "?"),
                 jstro(in, "channel", "?"));
    else
        snprintf(title, sizeof title, "spall %s: %s, model %s", kind ? kind : "result",
                 jstro(s, "bearing", "?"), jstro(s, "model", "?"));
    spall_report *r = NULL;
    spall_status st = spall_report_create(title, &r);
    if (st) {
        figs_release(F);
        return st;
    }
    if (F->no_js) spall_report_set_scripts(r, 0);
    if (cJSON_IsTrue(jget(s, "partial")))
        spall_report_note(r, SPALL_NOTE_WARNING, "PARTIAL RESULT: the run was interrupted before its end.");
    if (in) {
        spall_report_section(r, "Input");
        spall_report_kv(r, "file", jstro(in, "path", "?"));
        spall_report_kv(r, "channel", jstro(in, "channel", "?"));
        spall_report_kvf(r, "samples", "%.0f at %.6g Hz (%.4g s)", jnum(in, "samples"), jnum(in, "sample_rate_hz"),
                         jnum(in, "samples") / jnum(in, "sample_rate_hz"));
        spall_report_kvf(r, "shaft speed", "%.6g rpm", jnum(in, "rpm"));
        spall_report_kv(r, "bearing", jstro(s, "bearing", "?"));
    }
    if (jstr(s, "case")) {
        spall_report_section(r, "Case");
        spall_report_kv(r, "case", jstro(s, "case_source", "?"));
        spall_report_kv(r, "model", jstro(s, "model", "?"));
        spall_report_pre(r, "effective case (keys set are active lines; SI units)", jstr(s, "case"));
    }
    const cJSON *fr = jget(s, "frequencies");
    if (fr) {
        spall_freqs f;
        memset(&f, 0, sizeof f);
        f.shaft = jnum(fr, "shaft_hz");
        f.ftf = jnum(fr, "ftf_hz");
        f.bpfo = jnum(fr, "bpfo_hz");
        f.bpfi = jnum(fr, "bpfi_hz");
        f.bsf = jnum(fr, "bsf_hz");
        f.bsf2 = jnum(fr, "bsf2_hz");
        spall_report_section(r, "Bearing frequencies");
        char cap[160];
        snprintf(cap, sizeof cap, "%s at %.6g rpm (pure rolling)", jstro(s, "bearing", "?"),
                 f.shaft * 60.0);
        spall_report_freqs_table(r, cap, &f);
    }
    const cJSON *an = jget(s, "analysis"), *sz = jget(s, "size");
    spall_report_section(r, "Diagnosis");
    if (sz) {
        spall_report_note(r, SPALL_NOTE_VERDICT, jstro(jget(s, "diagnosis"), "evidence", "?"));
        report_size_json(r, sz, jget(s, "match"));
    } else if (jget(an, "diagnosis")) {
        const cJSON *band = jget(an, "demodulation_band");
        spall_report_kvf(r, "analysed channel", "%s (%s), %.0f samples at %.6g Hz",
                         jstro(an, "channel", "?"), jstro(an, "unit", "?"),
                         jnum(an, "samples_used"), jnum(an, "sample_rate_hz"));
        spall_report_kvf(r, "demodulation band", "%.6g - %.6g Hz (%s)", jnum(band, "low_hz"), jnum(band, "high_hz"),
                         jstro(band, "chosen_by", "?"));
        report_diagnosis_json(r, jget(an, "diagnosis"), jget(an, "methods"));
        const cJSON *ot = jget(an, "order_tracking");
        if (ot) {
            const cJSON *aa = jget(ot, "antialias");
            spall_report_kvf(r, "order tracking", "from %s: %.6g - %.6g rpm, %.0f samples per revolution over %.6g "
                             "revolutions; anti-alias low-pass at %.6g Hz (Butterworth order %.0f, zero phase)",
                             jstro(ot, "speed_from", "?"), jnum(ot, "speed_min_rpm"), jnum(ot, "speed_max_rpm"),
                             jnum(ot, "samples_per_rev"), jnum(ot, "revolutions"), jnum(aa, "cutoff_hz"),
                             jnum(aa, "order"));
            spall_report_note(r, SPALL_NOTE_VERDICT,
                              jstro(jget(ot, "diagnosis"), "evidence", "?"));
        }
    } else {
        spall_report_paragraph(r, jstr(an, "error") ? jstr(an, "error")
                                                    : "No envelope analysis (too few steady-state samples).");
    }
    const cJSON *mo = jget(s, "motion");
    if (mo) {
        spall_report_section(r, "Motion");
        spall_report_kv(r, "type", jstro(mo, "type", "?"));
        if (jstr(mo, "type") && strcmp(jstr(mo, "type"), "periodic") == 0)
            spall_report_kvf(r, "period", "%.0f (of the %s section)", jnum(mo, "period"),
                             jstro(mo, "section", "?"));
        spall_report_kv(r, "evidence", jstro(mo, "reason", ""));
    }
    const cJSON *co = jget(s, "counters"), *run = jget(s, "run");
    if (co) {
        spall_report_section(r, "Counters");
        spall_report_kv(r, "integrator", jstro(run, "integrator", "?"));
        spall_report_kvf(r, "steps", "%.0f (%.0f rejected)", jnum(co, "steps"), jnum(co, "rejected_steps"));
        spall_report_kvf(r, "right-hand-side calls", "%.0f", jnum(co, "rhs_calls"));
        spall_report_kvf(r, "discontinuities stepped onto", "%.0f", jnum(co, "discontinuities"));
        spall_report_kvf(r, "wall time", "%.3f s", jnum(co, "wall_s"));
        spall_report_kvf(r, "simulated", "%.6g s (transient %.6g s discarded), %.0f samples every %.6g s",
                         jnum(run, "duration_s"), jnum(run, "transient_s"), jnum(run, "samples"),
                         jnum(run, "sample_interval_s"));
    }
    spall_report_section(r, "Figures");
    cli_figs_report(F, r);
    if (F->failed) spall_report_note(r, SPALL_NOTE_WARNING, "Some figures could not be drawn.");
    if (F->od) {
        /* in a run, the report is one of its files, published with the rest */
        spall_afile *af = NULL;
        st = spall_afile_open(F->od, "report.html", &af);
        if (st == SPALL_OK) st = spall_afile_detach(af);
        if (st == SPALL_OK) st = spall_report_write(r, spall_afile_tmp_path(af));
        if (st == SPALL_OK)
            st = spall_afile_commit(af);
        else
            spall_afile_abort(af);
    } else {
        char path[4200];
        snprintf(path, sizeof path, "%s/report.html", dir);
        st = spall_report_write(r, path);
    }
    spall_report_free(r);
    figs_release(F);
    return st;
}
