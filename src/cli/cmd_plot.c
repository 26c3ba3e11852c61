/* spall plot DIR: re-render the figures and report.html of a result folder from its saved
 * results (summary.json, timeseries, Poincaré points, spectra, kurtogram). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/figures.h"
#include "spall/case.h"
#include "spall/record.h"
#include "spall/setup.h"
#include "spall/sweep.h"
#include "sweep/cli_impl.h"

#define PLOT_KEEP ((size_t)20000)

static cJSON *read_json(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    if (len < 0 || len > (1L << 28)) {
        fclose(f);
        return NULL;
    }
    char *buf = malloc((size_t)len + 1);
    size_t got = buf ? fread(buf, 1, (size_t)len, f) : 0;
    fclose(f);
    if (!buf) return NULL;
    buf[got] = '\0';
    cJSON *j = cJSON_Parse(buf);
    free(buf);
    return j;
}

/* One column of a CSV in the folder ("DIR/NAME.csv", column COL), NULL when absent. */
static spall_record *column(const char *dir, const char *name, const char *col)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.csv", dir, name);
    spall_record *r = NULL;
    if (spall_csv_read(path, col, &r) != SPALL_OK) return NULL;
    return r;
}

static double num(const cJSON *o, const char *k)
{
    const cJSON *v = o ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const char *str(const cJSON *o, const char *k)
{
    const cJSON *v = o ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
    return cJSON_IsString(v) ? v->valuestring : NULL;
}

/* The last n samples of a record (pointer into it). */
static const double *tail(const spall_record *r, size_t n)
{
    return r ? r->x + (r->n - n) : NULL;
}

static void simulate_figures(cli_figs *F, const char *dir, const cJSON *s)
{
    const char *echo = str(s, "case");
    spall_case *c = calloc(1, sizeof *c);
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    int have_model = 0;
    if (c && echo && spall_case_parse_string(c, echo, "summary.json case") == SPALL_OK &&
        spall_setup_bearing(c, &b) == SPALL_OK && spall_setup_model(c, &b, &m) == SPALL_OK)
        have_model = 1;
    spall_record *rt = column(dir, "timeseries", "t"), *rx = column(dir, "timeseries", "x"),
                 *ry = column(dir, "timeseries", "y"), *rv = column(dir, "timeseries", "vx");
    spall_record *rq[128] = {0};
    size_t nq = 0;
    if (have_model)
        for (size_t i = 0; i < m.n_outputs && nq < 128; i++)
            if (m.outputs[i].name[0] == 'Q' && m.outputs[i].name[1] >= '0' && m.outputs[i].name[1] <= '9')
                rq[nq++] = column(dir, "timeseries", m.outputs[i].name);
    cli_run_data d;
    memset(&d, 0, sizeof d);
    if (rt) {
        size_t n = rt->n < PLOT_KEEP ? rt->n : PLOT_KEEP;
        d.n = n;
        d.t = tail(rt, n);
        if (rx && rx->n == rt->n) { d.x = tail(rx, n); d.xunit = rx->unit[0] ? rx->unit : "m"; }
        if (ry && ry->n == rt->n) d.y = tail(ry, n);
        if (rv && rv->n == rt->n) { d.vx = tail(rv, n); d.vunit = rv->unit[0] ? rv->unit : "m/s"; }
        const double *qp[128];
        size_t k = 0;
        for (size_t i = 0; i < nq; i++)
            if (rq[i] && rq[i]->n == rt->n) qp[k++] = tail(rq[i], n);
        d.nq = k;
        d.q = k ? qp : NULL;
        double ts = have_model ? 5.0 * (isfinite(m.period_shaft) ? m.period_shaft : m.period_ballpass) : INFINITY;
        d.t_show = ts;
        const cJSON *mo = cJSON_GetObjectItemCaseSensitive(s, "motion");
        const char *sec = str(mo, "section");
        char base[64];
        snprintf(base, sizeof base, "poincare_%s", sec ? sec : "ballpass");
        spall_record *p1 = NULL, *p2 = NULL;
        if (have_model && m.n_state >= 2) {
            p1 = column(dir, base, m.state_names[0]);
            p2 = column(dir, base, m.state_names[1]);
        }
        if (p1 && p2 && p1->n == p2->n) {
            d.np = p1->n;
            d.px = p1->x;
            d.py = p2->x;
            d.pxname = m.state_names[0];
            d.pyname = m.state_names[1];
            d.pxunit = m.state_units[0];
            d.pyunit = m.state_units[1];
            d.section = sec ? sec : "ballpass";
        }
        cli_run_figures(F, &d);
        spall_record_free(p1);
        spall_record_free(p2);
    }
    if (have_model) cli_load_figure(F, c, &b);
    spall_record_free(rt);
    spall_record_free(rx);
    spall_record_free(ry);
    spall_record_free(rv);
    for (size_t i = 0; i < nq; i++) spall_record_free(rq[i]);
    spall_model_destroy(&m);
    free(c);
}

static void analysis_figures(cli_figs *F, const char *dir, const cJSON *s)
{
    const cJSON *an = cJSON_GetObjectItemCaseSensitive(s, "analysis");
    const cJSON *fr = cJSON_GetObjectItemCaseSensitive(s, "frequencies");
    if (!an || !fr) return;
    spall_freqs f;
    memset(&f, 0, sizeof f);
    f.shaft = num(fr, "shaft_hz");
    f.ftf = num(fr, "ftf_hz");
    f.bpfo = num(fr, "bpfo_hz");
    f.bpfi = num(fr, "bpfi_hz");
    f.bsf = num(fr, "bsf_hz");
    f.bsf2 = num(fr, "bsf2_hz");
    const cJSON *band = cJSON_GetObjectItemCaseSensitive(an, "demodulation_band");
    spall_record *sf = column(dir, "spectrum", "f"), *sa = column(dir, "spectrum", "amplitude");
    spall_record *ef = column(dir, "envelope_spectrum", "f"), *ea = column(dir, "envelope_spectrum", "ses");
    spall_record *kl = column(dir, "kurtogram", "level"), *kk = column(dir, "kurtogram", "kurtosis");
    /* kurtogram rows: consecutive entries of one level */
    const double *rows[64];
    size_t nb[64], nr = 0;
    double lev[64];
    if (kl && kk && kl->n == kk->n) {
        for (size_t i = 0; i < kl->n && nr < 64;) {
            size_t j = i;
            while (j < kl->n && kl->x[j] == kl->x[i]) j++;
            rows[nr] = kk->x + i;
            nb[nr] = j - i;
            lev[nr] = kl->x[i];
            nr++;
            i = j;
        }
    }
    const char *ch = str(an, "channel"), *unit = str(an, "unit");
    int okspec = sf && sa && sf->n == sa->n, okenv = ef && ea && ef->n == ea->n;
    /* the band the kurtogram's own method demodulated (analysis.kurtogram_method) */
    spall_plot_band used = {0.0, 0.0, -1.0, num(an, "highpass_hz"), NULL};
    const cJSON *km = cJSON_GetObjectItemCaseSensitive(an, "kurtogram_method");
    const cJSON *ms = cJSON_GetObjectItemCaseSensitive(an, "methods"), *mj;
    if (cJSON_IsString(km) && cJSON_IsArray(ms))
        cJSON_ArrayForEach(mj, ms) {
            const char *mn = str(mj, "method");
            if (mn && strcmp(mn, km->valuestring) == 0) {
                used.lo = num(mj, "band_low_hz");
                used.hi = num(mj, "band_high_hz");
                used.level = num(mj, "kurtogram_level");
                used.method = km->valuestring;
            }
        }
    if (!(used.hp > 0.0)) used.hp = 0.0;
    double tol = num(an, "tolerance");
    if (!(tol > 0.0 && tol < 0.2)) tol = 0.02; /* the diagnosis default */
    cli_analysis_figures(F, ch ? ch : "?", unit ? unit : "1", &f, num(an, "sample_rate_hz"),
                         okspec ? sf->x : NULL, okspec ? sa->x : NULL, okspec ? sf->n : 0,
                         okenv ? ef->x : NULL, okenv ? ea->x : NULL, okenv ? ef->n : 0,
                         num(band, "low_hz"), num(band, "high_hz"), nr ? rows : NULL, nb, lev, nr,
                         &used, tol);
    spall_record_free(sf);
    spall_record_free(sa);
    spall_record_free(ef);
    spall_record_free(ea);
    spall_record_free(kl);
    spall_record_free(kk);
    const cJSON *ot = cJSON_GetObjectItemCaseSensitive(an, "order_tracking");
    if (ot) {
        const cJSON *fo = cJSON_GetObjectItemCaseSensitive(ot, "fault_orders");
        const cJSON *ob = cJSON_GetObjectItemCaseSensitive(ot, "demodulation_band");
        spall_freqs o;
        memset(&o, 0, sizeof o);
        o.shaft = 1.0;
        o.ftf = num(fo, "ftf");
        o.bpfo = num(fo, "bpfo");
        o.bpfi = num(fo, "bpfi");
        o.bsf = num(fo, "bsf");
        o.bsf2 = num(fo, "bsf2");
        spall_record *oo = column(dir, "order_envelope_spectrum", "order"), *os = column(dir, "order_envelope_spectrum", "ses");
        if (oo && os && oo->n == os->n)
            cli_order_figure(F, ch ? ch : "?", unit ? unit : "1", &o, oo->x, os->x, oo->n,
                             (int)num(ot, "samples_per_rev"), num(ob, "low_order"), num(ob, "high_order"), tol);
        spall_record_free(oo);
        spall_record_free(os);
    }
}

int cmd_plot(int argc, char **argv)
{
    const char *dir = NULL;
    unsigned formats = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    int no_js = 0;
    for (int i = 1; i < argc; i++) {
        if (cli_is(argv[i], "--no-js")) {
            no_js = 1;
        } else if (cli_is(argv[i], "--formats")) {
            if (i + 1 >= argc) return cli_usage_error("plot", "--formats needs a list, e.g. png,svg,pdf");
            spall_status st = spall_plot_formats_parse(argv[++i], &formats);
            if (st) return cli_fail("plot", st);
        } else if (argv[i][0] == '-')
            return cli_usage_error("plot", "unknown option '%s'", argv[i]);
        else if (!dir)
            dir = argv[i];
        else
            return cli_usage_error("plot", "one result folder at a time ('%s' and '%s')", dir, argv[i]);
    }
    if (!dir) return cli_usage_error("plot", "give a result folder (written by spall simulate or analyze)");
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    cJSON *s = read_json(path);
    if (!s)
        return cli_fail("plot", SPALL_ERROR(SPALL_EFORMAT, "%s: no readable summary.json: not a spall result folder "
                                                          "(or an unfinished run)", dir));
    const char *kind = str(s, "spall_result");
    if (kind && strcmp(kind, "sweep") == 0) {
        /* a sweep: re-assemble its tables from the point records (deterministic: the same
         * bytes), keeping the recorded run information, then draw its figures */
        const cJSON *run = cJSON_GetObjectItemCaseSensitive(s, "run");
        char *extra = run ? cJSON_PrintUnformatted(run) : NULL;
        spall_sweep_summary sum;
        memset(&sum, 0, sizeof sum);
        spall_status st = spall_sweep_assemble(dir, extra, &sum);
        free(extra);
        if (!st) st = spall_sweep_figures_ex(dir, &sum, dir, !no_js);
        spall_sweep_summary_free(&sum);
        cJSON_Delete(s);
        if (st) return cli_fail("plot", st);
        printf("spall plot: sweep figures and report.html written to %s\n", dir);
        return 0;
    }
    if (!kind || (strcmp(kind, "simulate") && strcmp(kind, "analyze"))) {
        cJSON_Delete(s);
        return cli_fail("plot", SPALL_ERROR(SPALL_EFORMAT, "%s: summary.json of kind '%s'; spall plot re-renders "
                                                          "simulate, analyze and sweep results", path, kind ? kind : "?"));
    }
    cli_figs F;
    memset(&F, 0, sizeof F);
    F.dir = dir;
    F.formats = formats;
    F.no_js = no_js;
    if (strcmp(kind, "simulate") == 0) simulate_figures(&F, dir, s);
    analysis_figures(&F, dir, s);
    spall_status st = cli_report_from_summary(dir, s, &F);
    cJSON_Delete(s);
    if (st) return cli_fail("plot", st);
    printf("spall plot: %zu figure(s)%s and report.html written to %s\n", F.n,
           F.failed ? " (some failed)" : "", dir);
    return F.failed ? 1 : 0;
}
