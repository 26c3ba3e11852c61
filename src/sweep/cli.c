/* spall: the command line of a sweep (shared by `spall sweep` and the MPI driver) and the
 * figures + report of a sweep folder. See src/sweep/cli_impl.h. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/io.h"
#include "spall/nonlinear.h"
#include "spall/plot.h"
#include "spall/report.h"
#include "sweep/cli_impl.h"
#include "sweep/sweep_impl.h"

const char spall_sweep_usage[] =
    "usage: spall sweep [CASE.ini] --param KEY=START:STOP:STEP | KEY=a,b,c [--param ...]\n"
    "                   --out DIR [--set section.key=value ...] [--continuation] [--lyapunov]\n"
    "                   [--lyapunov-periods N] [--section NAME] [--freq-output NAME] [--freqs N]\n"
    "                   [--threads N] [--shard I/N] [--resume] [--force] [--no-plots] [--no-js]\n"
    "                   [--quiet]\n\n"
    "Runs the case (default: the built-in seed 000 case) at every point of the grid of --param\n"
    "values: KEY is any case key (spall case --explain), START:STOP:STEP a range with units on\n"
    "each part or on the last one only (operating.speed=7000rpm:16000rpm:50rpm, or\n"
    "bearing.clearance=0:0.4:0.01 mm), a,b,c an explicit list (a unit on the last entry\n"
    "applies to bare ones: 7000,8000,9000 rpm); several --param make a grid\n"
    "(the first varies slowest). Each point simulates with the case's protocol (solver.periods,\n"
    "solver.transient_periods discarded, or durations) and records the Poincare points of the\n"
    "section (--section, default the case's first: solver.period / output.poincare) with every\n"
    "output at those instants, RMS and peak-to-peak of every output, the --freqs strongest\n"
    "spectral lines of --freq-output (default x), the motion type and, with --lyapunov, the\n"
    "largest Lyapunov exponent (Benettin, --lyapunov-periods renormalisations, default 200).\n\n"
    "--continuation  each point starts from the previous one's final state; every line of the\n"
    "                grid along the last --param is swept up, then down (jumps, hysteresis).\n"
    "--threads N     OpenMP threads across points (default: OMP_NUM_THREADS or all cores);\n"
    "                results are bit-for-bit the same for any N. Continuation branches are\n"
    "                sequential; threads run different branches.\n"
    "--shard I/N     compute only points with index % N == I (continuation: branches);\n"
    "                combine the shard folders with `spall merge`.\n"
    "--resume        continue a killed or stopped sweep in DIR: only missing points are run.\n\n"
    "DIR: manifest.json, points/ (one record per point), sweep.csv/.mat (one row per point),\n"
    "bifurcation.csv/.mat (one row per Poincare point), summary.json (written last; \"partial\"\n"
    "marks missing points), bifurcation*.png/svg (x, y, vx, vy), rms.png/svg and report.html (unless\n"
    "--no-plots; its bifurcation diagram is interactive: a click on a point shows that point's\n"
    "motion, Poincare section and amplitude spectrum; --no-js: static figures, no script). Ctrl-C/SIGTERM: no new point starts, the points in flight finish, the\n"
    "result is assembled and marked partial (exit 1); --resume completes it. Bad input is\n"
    "reported before any file is written (exit 2).\n";

static int is(const char *a, const char *name)
{
    return strcmp(a, name) == 0;
}

static spall_status parse_count(const char *flag, const char *text, size_t lo, size_t hi,
                                size_t *out)
{
    char *end;
    if (!text || !*text) return SPALL_ERROR(SPALL_EINVAL, "%s needs a value", flag);
    long long v = strtoll(text, &end, 10);
    if (*end || v < (long long)lo || v > (long long)hi)
        return SPALL_ERROR(SPALL_ERANGE, "%s %s: give a whole number in [%zu, %zu]", flag, text, lo,
                           hi);
    *out = (size_t)v;
    return SPALL_OK;
}

void spall_sweep_cli_free(spall_sweep_cli *a)
{
    for (size_t i = 0; i < SPALL_SWEEP_MAX_AXES; i++)
        spall_sweep_axis_free(&a->axes[i]);
    free(a->c);
    a->c = NULL;
}

/* Steps: collect flags (values after the flag or after '='); parse the case and every
 * --set, validate; then parse each --param against that case (so units and ranges are
 * the case's); then cross-checks (spall_sweep_check runs later, in spall_sweep_run). */
spall_status spall_sweep_cli_parse(int argc, char **argv, spall_sweep_cli *a)
{
    memset(a, 0, sizeof *a);
    a->o = spall_sweep_opts_default();
    a->plots = 1;
    a->c = malloc(sizeof *a->c);
    if (!a->c) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    const char **sets = calloc((size_t)argc + 1, sizeof *sets),
               **params = calloc((size_t)argc + 1, sizeof *params);
    int nsets = 0, nparams = 0;
    spall_status st = SPALL_OK;
    if (!sets || !params) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto done;
    }
    for (int i = 1; i < argc && !st; i++) {
        const char *f = argv[i], *v = NULL;
        char flag[48];
        const char *eq = strchr(f, '=');
        if (f[0] == '-' && f[1] == '-' && eq && (size_t)(eq - f) < sizeof flag) {
            memcpy(flag, f, (size_t)(eq - f));
            flag[eq - f] = '\0';
            v = eq + 1;
        } else {
            snprintf(flag, sizeof flag, "%s", f);
        }
        static const char *const with_value[] = {
            "--param",       "--set",   "--out",     "-o",      "--section",
            "--freq-output", "--freqs", "--threads", "--shard", "--lyapunov-periods"};
        int needs = 0;
        for (size_t k = 0; k < sizeof with_value / sizeof with_value[0]; k++)
            if (is(flag, with_value[k])) needs = 1;
        if (needs && !v) {
            if (i + 1 >= argc) {
                st = SPALL_ERROR(SPALL_EINVAL, "option '%s' needs a value", flag);
                break;
            }
            v = argv[++i];
        }
        if (is(flag, "--help") || is(flag, "-h"))
            a->help = 1;
        else if (is(flag, "--param"))
            params[nparams++] = v;
        else if (is(flag, "--set"))
            sets[nsets++] = v;
        else if (is(flag, "--out") || is(flag, "-o"))
            a->out = v;
        else if (is(flag, "--section")) {
            if (strlen(v) >= sizeof a->o.section)
                st = SPALL_ERROR(SPALL_EINVAL, "--section %s: name too long", v);
            else
                snprintf(a->o.section, sizeof a->o.section, "%s", v);
        } else if (is(flag, "--freq-output")) {
            if (strlen(v) >= sizeof a->o.freq_output)
                st = SPALL_ERROR(SPALL_EINVAL, "--freq-output %s: name too long", v);
            else
                snprintf(a->o.freq_output, sizeof a->o.freq_output, "%s", v);
        } else if (is(flag, "--freqs"))
            st = parse_count("--freqs", v, 0, SPALL_SWEEP_MAX_FREQS, &a->o.n_freqs);
        else if (is(flag, "--lyapunov-periods"))
            st = parse_count("--lyapunov-periods", v, 10, 1000000, &a->o.lyapunov_periods);
        else if (is(flag, "--threads")) {
            size_t t = 0;
            st = parse_count("--threads", v, 1, 1024, &t);
            a->o.threads = (int)t;
        } else if (is(flag, "--shard")) {
            const char *sl = strchr(v, '/');
            char *e1 = NULL, *e2 = NULL;
            long long si = sl ? strtoll(v, &e1, 10) : -1, sn = sl ? strtoll(sl + 1, &e2, 10) : -1;
            if (!sl || e1 != sl || !e2 || *e2 || sn < 1 || si < 0 || si >= sn || sn > 1000000)
                st = SPALL_ERROR(SPALL_EINVAL,
                                 "--shard %s: give I/N with 0 <= I < N (e.g. --shard 0/4)", v);
            else {
                a->o.shard_index = (size_t)si;
                a->o.shard_count = (size_t)sn;
            }
        } else if (is(flag, "--continuation"))
            a->o.continuation = 1;
        else if (is(flag, "--lyapunov"))
            a->o.lyapunov = 1;
        else if (is(flag, "--resume"))
            a->resume = 1;
        else if (is(flag, "--force"))
            a->force = 1;
        else if (is(flag, "--no-plots"))
            a->plots = 0;
        else if (is(flag, "--no-js"))
            a->no_js = 1;
        else if (is(flag, "--quiet") || is(flag, "-q"))
            a->quiet = 1;
        else if (f[0] == '-' && f[1])
            st = SPALL_ERROR(SPALL_EINVAL, "unknown option '%s'", f);
        else if (!a->case_path)
            a->case_path = f;
        else
            st = SPALL_ERROR(SPALL_EINVAL, "more than one case file ('%s' and '%s')", a->case_path,
                             f);
    }
    if (st || a->help) goto done;
    if (nparams == 0) {
        st =
            SPALL_ERROR(SPALL_EINVAL, "give at least one --param KEY=START:STOP:STEP or KEY=a,b,c");
        goto done;
    }
    if (nparams > SPALL_SWEEP_MAX_AXES) {
        st = SPALL_ERROR(SPALL_EINVAL, "%d --param flags: at most %d", nparams,
                         SPALL_SWEEP_MAX_AXES);
        goto done;
    }
    if (!a->out) {
        st = SPALL_ERROR(SPALL_EINVAL, "give --out DIR (the sweep's result folder)");
        goto done;
    }
    if (a->resume && a->force) {
        st = SPALL_ERROR(SPALL_EINVAL,
                         "--resume and --force contradict each other: --resume keeps the "
                         "records in DIR, --force removes them");
        goto done;
    }
    st = a->case_path ? spall_case_parse_file(a->c, a->case_path) : spall_case_default(a->c);
    for (int k = 0; !st && k < nsets; k++)
        st = spall_case_set_arg(a->c, sets[k], "--set");
    if (!st) st = spall_case_validate(a->c);
    for (int k = 0; !st && k < nparams; k++)
        st = spall_sweep_axis_parse(a->c, params[k], &a->axes[k]);
    a->o.n_axes = (size_t)nparams;
    a->o.axes = a->axes;
done:
    free(sets);
    free(params);
    return st;
}

/* ---------------------------------------------------------------- figures, report */

static void motion_label(int motion, size_t period, char *buf, size_t n)
{
    if (motion == SPALL_MOTION_PERIODIC)
        snprintf(buf, n, "period-%zu", period);
    else
        snprintf(buf, n, "%s", spall_motion_str((spall_motion)motion));
}

#define SWEEP_PLOT_CAP ((size_t)1 << 20) /* chosen: Poincare points kept in the page */

/* The interactive bifurcation diagram of report.html: every Poincare point of the first
 * four outputs against the first axis (one output shown at a time), each tagged with its
 * sweep point, whose label (axis value, motion type, direction), section (output 1
 * against output 2), strongest spectral lines and kept amplitude spectrum the page shows
 * on a click. A failure leaves the static figure alone. */
static void bifurcation_plot(spall_report *rep, const spall_sweep_summary *s, const char *xl)
{
    if (!s->bif_row || s->n_bif < 2 || s->n_rows < 1) return;
    size_t ns = s->n_outputs < 4 ? s->n_outputs : 4;
    size_t k = s->n_bif <= SWEEP_PLOT_CAP ? 1 : (s->n_bif + SWEEP_PLOT_CAP - 1) / SWEEP_PLOT_CAP;
    size_t m = (s->n_bif + k - 1) / k;
    double *blk = malloc((ns + 1) * m * sizeof *blk);
    size_t *grp = malloc(m * sizeof *grp);
    char(*lab)[256] = malloc(s->n_rows * sizeof *lab);
    const char **labp = malloc(s->n_rows * sizeof *labp);
    char(*names)[64] = malloc(ns * sizeof *names);
    const char *namep[4];
    const double *ys[4];
    if (!blk || !grp || !lab || !labp || !names) goto done;
    for (size_t i = 0; i < m; i++) {
        blk[i] = s->bif_param[i * k];
        grp[i] = s->bif_row[i * k];
        for (size_t q = 0; q < ns; q++)
            blk[(q + 1) * m + i] = s->bif_value[i * k * s->n_outputs + q];
    }
    for (size_t q = 0; q < ns; q++) {
        snprintf(names[q], sizeof names[q], "%s (%s)", s->output_name[q], s->output_unit[q]);
        namep[q] = names[q];
        ys[q] = blk + (q + 1) * m;
    }
    for (size_t r = 0; r < s->n_rows; r++) {
        char mo[64];
        motion_label(s->motion[r], s->period[r], mo, sizeof mo);
        snprintf(lab[r], sizeof lab[r], "%s = %.6g %s: %s%s", s->axis_key[0], s->param0[r],
                 s->axis_unit[0], mo, s->direction[r] ? " (sweep down)" : "");
        labp[r] = lab[r];
    }
    char note[200] = "", ll[80];
    if (k > 1) {
        snprintf(note, sizeof note,
                 "Every %zu-th of the %zu Poincare points is shown here; bifurcation.csv has all.",
                 k, s->n_bif);
    }
    snprintf(ll, sizeof ll, "amplitude of %s (%s)", s->freq_output, s->freq_unit);
    spall_report_plot p;
    memset(&p, 0, sizeof p);
    p.kind = SPALL_REPORT_POINTS;
    p.xlabel = xl;
    p.ylabel = names[0];
    p.n = m;
    p.x = blk;
    p.nseries = ns;
    p.y = ys;
    p.names = namep;
    p.note = note[0] ? note : NULL;
    p.group = grp;
    p.ngroups = s->n_rows;
    p.group_label = labp;
    p.nlines = s->freq && s->amp ? s->n_freqs : 0;
    p.line_f = s->freq;
    p.line_a = s->amp;
    p.line_label = ll;
    if (s->spec_n && s->spec) {
        p.spec_n = s->spec_n;
        p.spec_df = s->spec_df;
        p.spec_off = s->spec_off;
        p.spec = s->spec;
        p.spec_label = ll;
    }
    spall_report_figure_plot(rep, &p);
done:
    free(blk);
    free(grp);
    free(lab);
    free(labp);
    free(names);
}

static spall_status sweep_figures(const char *dir, const spall_sweep_summary *s, const char *title,
                                  int interactive);

spall_status spall_sweep_figures(const char *dir, const spall_sweep_summary *s, const char *title)
{
    return spall_sweep_figures_ex(dir, s, title, 1);
}

spall_status spall_sweep_figures_ex(const char *dir, const spall_sweep_summary *s,
                                    const char *title, int interactive)
{
    spall_status st = sweep_figures(dir, s, title, interactive);
    if (st == SPALL_ESYS || st == SPALL_ENOMEM) spall_sweep_remove_results(dir);
    return st;
}

static const struct {
    unsigned bit;
    const char *ext;
} fig_fmt[3] = {{SPALL_PLOT_PNG, "png"}, {SPALL_PLOT_SVG, "svg"}, {SPALL_PLOT_PDF, "pdf"}};

/* A figure is drawn into the io module's temporaries of DIR/NAME.EXT (spall_temp_create:
 * hidden, in DIR) and renamed onto DIR/NAME.EXT when complete: a kill while plotting
 * leaves no half-drawn figure under a visible name. fig_prepare reserves them (fig->file),
 * fig_publish renames them, or removes them when st (the drawing) failed. */
static spall_status fig_prepare(const char *dir, const char *name, unsigned fmts,
                                spall_figure *fig, char *tmp[3])
{
    spall_status st = SPALL_OK;
    for (int k = 0; k < 3; k++) {
        tmp[k] = NULL;
        if (!(fmts & fig_fmt[k].bit) || st != SPALL_OK) continue;
        char to[4300];
        snprintf(to, sizeof to, "%s/%s.%s", dir, name, fig_fmt[k].ext);
        st = spall_temp_create(to, &tmp[k]);
        fig->file[k] = tmp[k];
    }
    if (st != SPALL_OK)
        for (int k = 0; k < 3; k++) {
            (void)spall_temp_publish(tmp[k], "", st);
            tmp[k] = NULL;
        }
    return st;
}

static spall_status fig_publish(const char *dir, const char *name, char *tmp[3], spall_status st)
{
    for (int k = 0; k < 3; k++) {
        char to[4300];
        snprintf(to, sizeof to, "%s/%s.%s", dir, name, fig_fmt[k].ext);
        st = spall_temp_publish(tmp[k], to, st);
        tmp[k] = NULL;
    }
    return st;
}

static spall_status sweep_figures(const char *dir, const spall_sweep_summary *s, const char *title,
                                  int interactive)
{
    char base[4200], leaf[160], xl[160], yl[160], tl[256];
    spall_status st = SPALL_OK;
    unsigned fmts = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    int have_bif = 0, have_rms = 0;
    snprintf(xl, sizeof xl, "%s%s%s%s", s->axis_key[0], s->axis_unit[0][0] ? " (" : "",
             s->axis_unit[0], s->axis_unit[0][0] ? ")" : "");
    /* bifurcation.* of the first output (x), and bifurcation_<name>.* of the next three
     * (rotor2dof: y, vx, vy: the four panels of seed 000 Fig. 7) */
    size_t n_bif_fig = s->n_outputs < 4 ? s->n_outputs : 4;
    for (size_t q = 0; s->n_bif > 0 && q < n_bif_fig; q++) {
        double *v = malloc(s->n_bif * sizeof *v);
        if (!v) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        for (size_t i = 0; i < s->n_bif; i++)
            v[i] = s->bif_value[i * s->n_outputs + q];
        spall_figure fig;
        spall_figure_init(&fig);
        if (q == 0)
            snprintf(leaf, sizeof leaf, "bifurcation");
        else
            snprintf(leaf, sizeof leaf, "bifurcation_%s", s->output_name[q]);
        snprintf(base, sizeof base, "%s/%s", dir, leaf);
        snprintf(yl, sizeof yl, "%s at the Poincare points (%s)", s->output_name[q],
                 s->output_unit[q]);
        snprintf(tl, sizeof tl, "Bifurcation diagram%s%s", title ? ": " : "", title ? title : "");
        fig.path_base = base;
        fig.formats = fmts;
        fig.title = tl;
        fig.xlabel = xl;
        fig.ylabel = yl;
        char *tmp[3];
        st = fig_prepare(dir, leaf, fmts, &fig, tmp);
        if (!st) st = fig_publish(dir, leaf, tmp, spall_plot_bifurcation(&fig, s->bif_param, v, s->n_bif));
        free(v);
        if (st) return st;
        have_bif = (int)q + 1;
    }
    /* RMS against the first axis (1-D sweeps; with continuation, up and down series) */
    if (s->n_axes == 1 && s->n_rows >= 2) {
        size_t nu = 0, nd = 0;
        for (size_t r = 0; r < s->n_rows; r++) {
            if (s->direction[r])
                nd++;
            else
                nu++;
        }
        size_t n = nu;
        double *x = malloc(n * sizeof *x), *yu = malloc(n * sizeof *yu),
               *yd = malloc(n * sizeof *yd);
        if (!x || !yu || !yd) {
            free(x);
            free(yu);
            free(yd);
            return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        }
        size_t iu = 0;
        for (size_t r = 0; r < s->n_rows; r++)
            if (!s->direction[r]) {
                x[iu] = s->param0[r];
                yu[iu++] = s->rms[r * s->n_outputs];
            }
        int both = nd == nu && nd > 0;
        if (both)
            for (size_t r = 0, k = 0; r < s->n_rows; r++)
                if (s->direction[r]) yd[nu - 1 - k++] = s->rms[r * s->n_outputs];
        int asc = 1;
        for (size_t i = 1; i < n; i++)
            if (!(x[i] > x[i - 1])) asc = 0;
        if (asc && n >= 2) {
            const double *ys[2] = {yu, yd};
            static const char *const nm_cont[] = {"sweep up", "sweep down", NULL};
            spall_figure fig;
            spall_figure_init(&fig);
            snprintf(base, sizeof base, "%s/rms", dir);
            snprintf(yl, sizeof yl, "RMS of %s (%s)", s->output_name[0], s->output_unit[0]);
            snprintf(tl, sizeof tl, "RMS against %s", s->axis_key[0]);
            fig.path_base = base;
            fig.formats = fmts;
            fig.title = tl;
            fig.xlabel = xl;
            fig.ylabel = yl;
            if (both) fig.names = nm_cont;
            char *tmp[3];
            st = fig_prepare(dir, "rms", fmts, &fig, tmp);
            if (!st) st = fig_publish(dir, "rms", tmp, spall_plot_rms_speed(&fig, x, n, ys, both ? 2 : 1));
            if (!st) have_rms = 1;
        }
        free(x);
        free(yu);
        free(yd);
        if (st) return st;
    }
    /* report.html */
    spall_report *rep = NULL;
    snprintf(tl, sizeof tl, "spall sweep%s%s", title ? ": " : "", title ? title : "");
    st = spall_report_create(tl, &rep);
    if (st) return st;
    if (!interactive) spall_report_set_scripts(rep, 0);
    spall_report_section(rep, "Sweep");
    for (size_t a = 0; a < s->n_axes; a++) {
        char k[32];
        snprintf(k, sizeof k, "axis %zu", a + 1);
        spall_report_kvf(rep, k, "%s (%s)", s->axis_key[a],
                         s->axis_unit[a][0] ? s->axis_unit[a] : "-");
    }
    spall_report_kvf(rep, "points", "%zu of %zu done, %zu failed", s->n_done, s->n_total,
                     s->n_failed);
    if (s->partial)
        spall_report_note(rep, SPALL_NOTE_WARNING,
                          "Partial result: some points are missing (stopped, or another shard's). "
                          "Run the sweep again with --resume, or merge the shards.");
    for (int q = 0; q < have_bif; q++) {
        char fb[64], cap[128];
        if (q == 0)
            snprintf(fb, sizeof fb, "bifurcation");
        else
            snprintf(fb, sizeof fb, "bifurcation_%s", s->output_name[q]);
        snprintf(cap, sizeof cap, "Poincare points of %s against the first axis",
                 s->output_name[q]);
        spall_report_figure(rep, fb, fmts, cap);
        if (q == 0 && interactive) bifurcation_plot(rep, s, xl);
    }
    if (have_rms) spall_report_figure(rep, "rms", fmts, "RMS of the first output");
    /* regimes of a 1-D sweep: runs of the same motion */
    if (s->n_axes == 1 && s->n_rows > 0) {
        size_t cap = 3 * (s->n_rows + 1) + 3;
        char **cells = calloc(cap, sizeof *cells);
        size_t nr = 1;
        if (cells) {
            cells[0] = strdup("from");
            cells[1] = strdup("to");
            cells[2] = strdup("motion");
            size_t r0 = 0;
            for (size_t r = 1; r <= s->n_rows; r++) {
                if (r < s->n_rows && s->motion[r] == s->motion[r0] &&
                    s->period[r] == s->period[r0] && s->direction[r] == s->direction[r0])
                    continue;
                char a[64], b[64], m[96];
                snprintf(a, sizeof a, "%.6g", s->param0[r0]);
                snprintf(b, sizeof b, "%.6g", s->param0[r - 1]);
                motion_label(s->motion[r0], s->period[r0], m, sizeof m);
                if (s->direction[r0]) strncat(m, " (down)", sizeof m - strlen(m) - 1);
                cells[3 * nr] = strdup(a);
                cells[3 * nr + 1] = strdup(b);
                cells[3 * nr + 2] = strdup(m);
                nr++;
                r0 = r;
            }
            spall_report_section(rep, "Regimes");
            spall_report_table(
                rep, "Runs of points with the same motion type (first axis, display unit)", nr, 3,
                (const char *const *)cells, 1);
            for (size_t i = 0; i < 3 * nr; i++)
                free(cells[i]);
            free(cells);
        }
    }
    spall_report_paragraph(rep,
                           "Tables: sweep.csv / sweep.mat (one row per point), bifurcation.csv / "
                           "bifurcation.mat (one row per Poincare point); summary.json has the "
                           "classifier's evidence for every point.");
    char path[4200];
    snprintf(path, sizeof path, "%s/report.html", dir);
    st = spall_report_write(rep, path);
    spall_report_free(rep);
    return st;
}
