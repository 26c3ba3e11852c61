/* spall CLI: one simulation run and its result folder.
 *
 *   DIR/timeseries.csv, DIR/timeseries.mat   every model output on the sample grid
 *   DIR/poincare_<section>.csv               Poincaré points (state) of each section: every
 *                                            steady-state point, streamed as it is taken
 *   DIR/sensor.csv, DIR/sensor.mat           housing model: the sensor channel (anti-alias,
 *                                            decimation, noise) that the analysis uses
 *   DIR/summary.json                         case echo, frequencies, counters, statistics,
 *                                            the last Poincaré points, motion type (written last)
 *   DIR/<figure>.png and .svg, report.html   figures and the report (unless --no-plots)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "cli/cli.h"
#include "cli/run_output.h"
#include "cli/figures.h"
#include "spall/version.h"
#include "spall/io.h"
#include "spall/json.h"
#include "spall/quasistatic.h"
#include "spall/sensor.h"
#include "spall/nonlinear.h"
#include "spall/setup.h"
#include "spall/sim.h"

/* On top of the writer, the sink keeps bounded ring buffers: the last `cap` samples of
 * the analysis channel (for spectra and diagnosis) and the last `pcap` samples of every
 * output (for the figures). The Poincaré points stream to one table writer per section
 * (sink_point), and the simulator keeps only its bounded window of them
 * (SPALL_SIM_POINTS_WINDOW). Memory does not grow with the duration. */
#define ANALYSIS_CAP ((size_t)1 << 17) /* 2^17 samples: the analysis pipeline needs ~150 bytes a sample */
#define PLOT_CAP ((size_t)20000)
#define JSON_POINTS ((size_t)200) /* Poincaré points listed in summary.json per section (the last; chosen) */

typedef struct sink_state {
    spall_table_writer *w;
    size_t chan;      /* index of the analysis channel in the outputs */
    double *keep;     /* ring buffer of the analysis channel          */
    size_t cap, n;    /* capacity, samples seen                       */
    size_t nout;      /* outputs per sample                           */
    double *pbuf;     /* ring buffer: pcap rows of (t, outputs)       */
    size_t pcap;
    spall_table_writer *pw[SPALL_SIM_MAX_SECTIONS]; /* poincare_<section>.csv  */
} sink_state;

static spall_status sink_sample(void *user, double t, const double *out, size_t n)
{
    sink_state *s = (sink_state *)user;
    if (s->keep) s->keep[s->n % s->cap] = out[s->chan];
    if (s->pbuf) {
        double *row = s->pbuf + (s->n % s->pcap) * (n + 1);
        row[0] = t;
        memcpy(row + 1, out, n * sizeof *out);
    }
    s->n++;
    return s->w ? spall_ts_writer_append(s->w, t, out) : SPALL_OK;
}

/* One Poincaré point: a row of its section's table (the first min(n_state, 16) states,
 * the columns of poincare_tables_create). */
static spall_status sink_point(void *user, size_t sec, double t, const double *y, size_t n_state)
{
    (void)t;
    (void)n_state;
    sink_state *s = (sink_state *)user;
    return s->pw[sec] ? spall_table_writer_row(s->pw[sec], y) : SPALL_OK;
}

/* The ring buffer in time order: copies the last min(n, cap) entries of a ring of
 * `width` doubles per entry into dst. Returns the count. */
static size_t ring_unroll(const double *ring, size_t cap, size_t n, size_t width, double *dst)
{
    size_t cnt = n < cap ? n : cap, start = n < cap ? 0 : n % cap;
    for (size_t i = 0; i < cnt; i++)
        memcpy(dst + i * width, ring + ((start + i) % cap) * width, width * sizeof *dst);
    return cnt;
}

static cJSON *stats_json(const spall_model *m, const spall_sim_result *r)
{
    cJSON *o = cJSON_CreateObject();
    for (size_t i = 0; i < m->n_outputs; i++) {
        cJSON *e = cJSON_AddObjectToObject(o, m->outputs[i].name);
        cJSON_AddStringToObject(e, "unit", m->outputs[i].unit);
        cli_json_num(e, "mean", r->stats[i].mean);
        cli_json_num(e, "rms", r->stats[i].rms);
        cli_json_num(e, "std", r->stats[i].std);
        cli_json_num(e, "min", r->stats[i].min);
        cli_json_num(e, "max", r->stats[i].max);
        cli_json_num(e, "peak_to_peak", r->stats[i].p2p);
    }
    return o;
}

/* Motion type from the primary Poincaré section (the first one: solver.period or
 * output.poincare), with the model's forcings for the two-forcing test. */
static cJSON *motion_json(const spall_model *m, const spall_sim_result *r, spall_motion_info *mi)
{
    cJSON *o = cJSON_CreateObject();
    memset(mi, 0, sizeof *mi);
    mi->type = SPALL_MOTION_UNRESOLVED;
    mi->rosenstein = NAN;
    snprintf(mi->decided_by, sizeof mi->decided_by, "none");
    if (r->n_sections == 0 || r->n_points[0] < 4) {
        if (r->n_sections == 0)
            snprintf(mi->reason, sizeof mi->reason,
                     "no Poincare section: every section period is infinite (operating.speed 0?)");
        else
            snprintf(mi->reason, sizeof mi->reason, "fewer than 4 steady-state Poincare points");
        cJSON_AddStringToObject(o, "type", "unresolved");
        cJSON_AddStringToObject(o, "decided_by", "none");
        cJSON_AddStringToObject(o, "reason", mi->reason);
        return o;
    }
    spall_motion_opts mo = spall_motion_opts_default();
    mo.sample_period = r->section_period[0];
    mo.random_forcing = m->random_forcing;
    if (m->n_forcings >= 2) {
        mo.f_forcing1 = 1.0 / m->forcing_periods[0];
        mo.f_forcing2 = 1.0 / m->forcing_periods[1];
    }
    spall_status st = spall_motion_classify(r->points[0], r->n_points[0], r->n_state, &mo, mi);
    if (st) {
        mi->rosenstein = NAN;
        snprintf(mi->decided_by, sizeof mi->decided_by, "none");
        snprintf(mi->reason, sizeof mi->reason, "%s", spall_last_error());
        cJSON_AddStringToObject(o, "type", "unresolved");
        cJSON_AddStringToObject(o, "decided_by", "none");
        cJSON_AddStringToObject(o, "reason", spall_last_error());
        return o;
    }
    cJSON_AddStringToObject(o, "type", spall_motion_str(mi->type));
    cJSON_AddNumberToObject(o, "period", (double)mi->period);
    cJSON_AddStringToObject(o, "section", r->section_name[0]);
    cJSON_AddStringToObject(o, "decided_by", mi->decided_by);
    cli_json_num(o, "lyapunov_per_s", mi->lyapunov);
    /* Rosenstein on the section: central estimate and its spread over the fit windows */
    cJSON *ro = cJSON_AddObjectToObject(o, "rosenstein");
    cli_json_num(ro, "lyapunov_per_s", mi->rosenstein);
    cli_json_num(ro, "min_per_s", mi->rosenstein_lo);
    cli_json_num(ro, "max_per_s", mi->rosenstein_hi);
    cli_json_num(o, "closed_curve_roughness", mi->roughness);
    cli_json_num(o, "mismatch_ratio", mi->mismatch_ratio);
    cJSON_AddStringToObject(o, "reason", mi->reason);
    return o;
}

static cJSON *counters_json(const spall_counters *k)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "steps", (double)k->steps);
    cJSON_AddNumberToObject(o, "rejected_steps", (double)k->rejected);
    cJSON_AddNumberToObject(o, "rhs_calls", (double)k->rhs_calls);
    cJSON_AddNumberToObject(o, "discontinuities", (double)k->discontinuities);
    cJSON_AddNumberToObject(o, "fused_steps", (double)k->fused_steps);
    cJSON_AddNumberToObject(o, "kinks", (double)k->kinks);
    cli_json_num(o, "wall_s", k->wall_s);
    return o;
}

/* One streaming table per Poincaré section, DIR/poincare_<section>.csv: a column per
 * state (at most 16), a row per steady-state point (sink_point). */
static spall_status poincare_tables_create(spall_outdir *d, const spall_model *m,
                                           const spall_sim_opts *so, sink_state *ss)
{
    spall_column cols[16];
    size_t nc = m->n_state < 16 ? m->n_state : 16;
    for (size_t i = 0; i < nc; i++) {
        cols[i].name = m->state_names[i];
        cols[i].unit = m->state_units[i];
    }
    for (size_t k = 0; k < so->n_sections; k++) {
        char base[48];
        snprintf(base, sizeof base, "poincare_%s", so->section_name[k]);
        spall_status st = spall_table_writer_create(d, base, SPALL_OUT_CSV, nc, cols, &ss->pw[k]);
        if (st) return st;
    }
    return SPALL_OK;
}

/* Commit the Poincaré tables; a section with no steady-state point writes no file (its
 * writer is freed, which removes its temporary). */
static spall_status poincare_tables_commit(const spall_sim_result *r, sink_state *ss)
{
    for (size_t k = 0; k < SPALL_SIM_MAX_SECTIONS; k++) {
        if (!ss->pw[k]) continue;
        spall_status st = k < r->n_sections && r->n_points_total[k] ? spall_table_writer_commit(ss->pw[k])
                                                                    : SPALL_OK;
        spall_table_writer_free(ss->pw[k]);
        ss->pw[k] = NULL;
        if (st) return st;
    }
    return SPALL_OK;
}

static long find_output(const spall_model *m, const char *name)
{
    for (size_t i = 0; i < m->n_outputs; i++)
        if (strcmp(m->outputs[i].name, name) == 0) return (long)i;
    return -1;
}

/* The figures of the run from the ring buffers. */
static void run_figures(cli_figs *F, const spall_model *m, const spall_sim_result *r,
                        const sink_state *ss, const spall_case *c, const spall_bearing *b)
{
    size_t nout = m->n_outputs, cnt = ss->n < ss->pcap ? ss->n : ss->pcap;
    double *rows = malloc(cnt * (nout + 1) * sizeof *rows);
    double *cols = malloc(cnt * (nout + 1) * sizeof *cols);
    double *px = NULL, *py = NULL;
    const double **q = malloc((nout + 1) * sizeof *q);
    if (!rows || !cols || !q || cnt < 2) goto out;
    ring_unroll(ss->pbuf, ss->pcap, ss->n, nout + 1, rows);
    for (size_t j = 0; j <= nout; j++)
        for (size_t i = 0; i < cnt; i++) cols[j * cnt + i] = rows[i * (nout + 1) + j];
    cli_run_data d;
    memset(&d, 0, sizeof d);
    d.n = cnt;
    d.t = cols;
    long ix = find_output(m, "x"), iy = find_output(m, "y"), ivx = find_output(m, "vx");
    if (ix >= 0) { d.x = cols + (ix + 1) * cnt; d.xunit = m->outputs[ix].unit; }
    if (iy >= 0) d.y = cols + (iy + 1) * cnt;
    if (ivx >= 0) { d.vx = cols + (ivx + 1) * cnt; d.vunit = m->outputs[ivx].unit; }
    long iq = find_output(m, "Q1");
    if (iq >= 0) {
        while ((size_t)iq + d.nq < nout && m->outputs[iq + d.nq].name[0] == 'Q') {
            q[d.nq] = cols + (iq + d.nq + 1) * cnt;
            d.nq++;
        }
        d.q = q;
    }
    d.t_show = 5.0 * (isfinite(m->period_shaft) ? m->period_shaft : m->period_ballpass);
    if (r->n_sections > 0 && r->n_points[0] > 0 && m->n_state >= 2) {
        size_t np = r->n_points[0];
        px = malloc(np * sizeof *px);
        py = malloc(np * sizeof *py);
        if (px && py) {
            for (size_t i = 0; i < np; i++) {
                px[i] = r->points[0][i * r->n_state];
                py[i] = r->points[0][i * r->n_state + 1];
            }
            d.np = np;
            d.px = px;
            d.py = py;
            d.pxname = m->state_names[0];
            d.pyname = m->state_names[1];
            d.pxunit = m->state_units[0];
            d.pyunit = m->state_units[1];
            d.section = r->section_name[0];
        }
    }
    cli_run_figures(F, &d);
    cli_load_figure(F, c, b);
out:
    free(rows);
    free(cols);
    free(px);
    free(py);
    free((void *)q);
}

/* The housing model's sensor channel ([housing] noise_snr/noise_rms, sensor_sample_rate,
 * antialias; sensor.h) applied to the analysed samples x[0..*n-1] in place (the record
 * that the analysis and DIR/sensor.csv/.mat then see). t_last: time of the last sample. */
static spall_status sensor_stage(const spall_case *c, spall_outdir *d, unsigned formats,
                                 const spall_output_info *oi, double t_last, double *x, size_t *n,
                                 double *fs, cJSON *root)
{
    spall_sensor_opts so;
    spall_status st = spall_sensor_opts_from_case(c, &so);
    if (st) return st;
    size_t R = 1;
    st = spall_sensor_factor(&so, *fs, &R);
    if (st) return st;
    double *y = malloc(*n * sizeof *y), fs_out = *fs;
    size_t ny = 0;
    if (!y) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    st = spall_sensor_apply(&so, x, *n, *fs, y, &ny, &fs_out);
    if (st) {
        free(y);
        return st;
    }
    double *t = malloc(ny * sizeof *t);
    if (!t) {
        free(y);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    }
    double t0 = t_last - (double)(*n - 1) / *fs;
    for (size_t i = 0; i < ny; i++) t[i] = t0 + (double)(i * R) / *fs;
    if (formats) {
        spall_column cols[2] = {{"t", "s"}, {oi->name, oi->unit}};
        const double *data[2] = {t, y};
        st = spall_table_write(d, "sensor", formats, 2, cols, ny, data);
    }
    memcpy(x, y, ny * sizeof *y);
    free(t);
    free(y);
    if (st) return st;
    cJSON *sj = cJSON_AddObjectToObject(root, "sensor");
    cJSON_AddStringToObject(sj, "channel", oi->name);
    cli_json_num(sj, "sample_rate_hz", fs_out);
    cJSON_AddNumberToObject(sj, "decimation", (double)R);
    cJSON_AddNumberToObject(sj, "fir_taps", (double)spall_sensor_taps(&so, R));
    cJSON_AddStringToObject(sj, "antialias", so.filter == SPALL_AA_ZERO_PHASE ? "zero-phase"
                                             : so.filter == SPALL_AA_CAUSAL   ? "causal"
                                                                              : "none");
    if (so.noise_rms > 0) cli_json_num(sj, "noise_rms", so.noise_rms);
    else if (isfinite(so.snr_db)) cli_json_num(sj, "noise_snr_db", so.snr_db);
    *n = ny;
    *fs = fs_out;
    return SPALL_OK;
}

int run_output_simulate(const spall_case *c, const run_output_opts *o)
{
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    spall_sim_opts so;
    spall_sim_result r;
    memset(&r, 0, sizeof r);
    spall_outdir *d = NULL;
    sink_state ss;
    memset(&ss, 0, sizeof ss);
    cJSON *root = NULL;
    int rc = 0;
    spall_status st = spall_setup_bearing(c, &b);
    if (!st) st = spall_setup_model(c, &b, &m);
    if (!st) st = spall_setup_sim(c, &m, &so);
    if (st) {
        rc = cli_fail("simulate", st);
        goto done;
    }
    if (!st && strcmp(m.type->name, "housing") == 0) {
        spall_sensor_opts sop;
        size_t R;
        st = spall_sensor_opts_from_case(c, &sop);
        if (!st) st = spall_sensor_factor(&sop, 1.0 / so.dt_out, &R);
        if (st) {
            rc = cli_fail("simulate", st);
            goto done;
        }
    }
    so.stop_flag = o->stop_flag;
    so.progress = o->progress;
    so.progress_user = o->progress_user;
    /* all input is valid: now, and only now, create the folder */
    st = spall_outdir_create(o->out_dir, o->force, &d);
    if (st) {
        rc = cli_fail("simulate", st);
        goto done;
    }
    spall_outdir_set_deferred(d, 1); /* nothing visible before the run is complete */
    unsigned formats = (c->output.csv ? SPALL_OUT_CSV : 0) | (c->output.mat ? SPALL_OUT_MAT : 0);
    if (c->output.timeseries && formats) {
        spall_column *cols = calloc(m.n_outputs, sizeof *cols);
        if (!cols) {
            st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            goto fail;
        }
        for (size_t i = 0; i < m.n_outputs; i++) {
            cols[i].name = m.outputs[i].name;
            cols[i].unit = m.outputs[i].unit;
        }
        st = spall_ts_writer_create(d, "timeseries", formats, m.n_outputs, cols, &ss.w);
        free(cols);
        if (st) goto fail;
    }
    ss.chan = m.analysis_output < m.n_outputs ? m.analysis_output : 0;
    ss.nout = m.n_outputs;
    double expect = (so.t_end - so.t_transient) / so.dt_out + 2.0;
    ss.cap = expect < (double)ANALYSIS_CAP ? (size_t)expect : ANALYSIS_CAP;
    ss.pcap = expect < (double)PLOT_CAP ? (size_t)expect : PLOT_CAP;
    ss.keep = malloc(ss.cap * sizeof *ss.keep);
    ss.pbuf = o->plots ? malloc(ss.pcap * (m.n_outputs + 1) * sizeof *ss.pbuf) : NULL;
    if (!ss.keep || (o->plots && !ss.pbuf)) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    st = poincare_tables_create(d, &m, &so, &ss);
    if (st) goto fail;
    spall_sim_sink sink = {sink_sample, &ss, sink_point};
    st = spall_sim_run(&m, &so, &sink, &r);
    if (st == SPALL_ESTEP) { /* the guard of long runs: name its case keys */
        char why[1024];
        snprintf(why, sizeof why, "%s", spall_last_error());
        st = SPALL_ERROR(SPALL_ESTEP, "%s [guard: solver.min_step, solver.max_steps_per_period, solver.max_wall]",
                         why);
    }
    if (st) goto fail;
    if (ss.w) {
        st = r.partial ? spall_table_writer_commit_partial(ss.w) : spall_table_writer_commit(ss.w);
        if (st) goto fail;
    }
    st = poincare_tables_commit(&r, &ss);
    if (st) goto fail;
#if defined(__GLIBC__)
    /* The MAT 7.3 commit (records over 2^20 rows, io.h) frees HDF5's per-chunk metadata,
     * which grows with the record (matio writes 4096-row chunks), in many small blocks
     * that glibc keeps: give them back before the analysis allocates, so that its peak
     * does not sit on top of them (measured: 120 s at 50 kHz, docs/parts). */
    malloc_trim(0);
#endif

    root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "spall_result", "simulate");
    cJSON_AddStringToObject(root, "spall_version", SPALL_VERSION_STRING);
    cJSON_AddNumberToObject(root, "schema", SPALL_SCHEMA_VERSION);
    cJSON_AddBoolToObject(root, "partial", r.partial);
    cJSON_AddStringToObject(root, "case_source", o->case_label);
    char *echo = NULL;
    if (spall_case_echo_string(c, &echo) == SPALL_OK && echo) {
        cJSON_AddStringToObject(root, "case", echo);
        free(echo);
    }
    cJSON_AddStringToObject(root, "model", m.type->name);
    cJSON_AddStringToObject(root, "bearing", b.name);
    cJSON_AddItemToObject(root, "frequencies", cli_freqs_json(&m.freqs));
    cJSON *run = cJSON_AddObjectToObject(root, "run");
    cJSON_AddStringToObject(run, "integrator", so.integrator);
    cli_json_num(run, "step_s", so.iopts.h);
    cli_json_num(run, "duration_s", so.t_end);
    cli_json_num(run, "transient_s", so.t_transient);
    cli_json_num(run, "sample_interval_s", so.dt_out);
    cli_json_num(run, "t_final_s", r.t_final);
    cli_json_num(run, "min_step_s", so.iopts.h_min);
    cli_json_num(run, "step_budget", (double)so.iopts.step_budget);
    cli_json_num(run, "step_budget_per_s", so.iopts.step_budget_rate);
    cli_json_num(run, "max_wall_s", so.iopts.max_wall_s);
    cJSON_AddNumberToObject(run, "samples", (double)r.n_samples);
    /* the solver switches of the case and the element kernel the model used (an
     * environment choice, SPALL_KERNEL, of the same bits) */
    cJSON *sv = cJSON_AddObjectToObject(root, "solver");
    cJSON_AddBoolToObject(sv, "kink_landing", !so.iopts.kink_landing_off);
    cJSON_AddBoolToObject(sv, "kink_memory", !so.iopts.kink_memory_off);
    cJSON_AddBoolToObject(sv, "fused", !so.iopts.fused_off);
    if (m.kernel)
        cJSON_AddStringToObject(sv, "kernel_used", m.kernel);
    else
        cJSON_AddNullToObject(sv, "kernel_used");
    cJSON_AddItemToObject(root, "counters", counters_json(&r.counters));
    cJSON_AddItemToObject(root, "statistics", stats_json(&m, &r));
    spall_motion_info mi;
    cJSON_AddItemToObject(root, "motion", motion_json(&m, &r, &mi));
    cJSON *pc = cJSON_AddObjectToObject(root, "poincare");
    for (size_t k = 0; k < r.n_sections; k++) {
        cJSON *sec = cJSON_AddObjectToObject(pc, r.section_name[k]);
        cli_json_num(sec, "period_s", r.section_period[k]);
        /* count: every steady-state point (all in poincare_<section>.csv); points: the
         * last `listed` of them (at most JSON_POINTS) */
        cJSON_AddNumberToObject(sec, "count", (double)r.n_points_total[k]);
        size_t first = r.n_points[k] > JSON_POINTS ? r.n_points[k] - JSON_POINTS : 0;
        cJSON_AddNumberToObject(sec, "listed", (double)(r.n_points[k] - first));
        cJSON *pts = cJSON_AddArrayToObject(sec, "points");
        for (size_t p = first; p < r.n_points[k]; p++) {
            cJSON *row = cJSON_CreateDoubleArray(r.points[k] + p * r.n_state, (int)r.n_state);
            cJSON_AddItemToArray(pts, row);
        }
    }
    /* analysis of the default channel, figures and the report */
    cli_figs F;
    memset(&F, 0, sizeof F);
    F.dir = o->out_dir;
    F.od = d;
    F.no_js = o->no_js;
    F.formats = SPALL_PLOT_PNG | SPALL_PLOT_SVG;
    if (o->plots) run_figures(&F, &m, &r, &ss, c, &b);
    if (F.fatal) {
        st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
        goto fail;
    }
    size_t na = ss.n < ss.cap ? ss.n : ss.cap;
    if (na >= 1024) {
        double *xa = malloc(na * sizeof *xa);
        if (!xa) {
            st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            goto fail;
        }
        ring_unroll(ss.keep, ss.cap, ss.n, 1, xa);
        double fs_a = 1.0 / so.dt_out;
        if (strcmp(m.type->name, "housing") == 0) {
            unsigned fm = (c->output.csv ? SPALL_OUT_CSV : 0) | (c->output.mat ? SPALL_OUT_MAT : 0);
            st = sensor_stage(c, d, fm, &m.outputs[ss.chan], r.t_final, xa, &na, &fs_a, root);
            if (st) {
                free(xa);
                goto fail;
            }
        }
        cJSON *aj = NULL;
        spall_diag_options dopt;
        spall_diag_options_init(&dopt);
        dopt.motion_chaotic = mi.type == SPALL_MOTION_CHAOTIC;
        spall_status ast = cli_analysis(xa, na, fs_a, m.outputs[ss.chan].name,
                                        m.outputs[ss.chan].unit, &m.freqs, &dopt, d,
                                        o->plots ? &F : NULL, &aj, NULL);
        free(xa);
        if (ast == SPALL_OK) {
            cJSON_AddItemToObject(root, "analysis", aj);
        } else if (ast == SPALL_ENOMEM || ast == SPALL_EIO || ast == SPALL_ESYS ||
                   ast == SPALL_EINTERRUPTED) {
            st = ast;
            goto fail;
        } else {
            cJSON *ae = cJSON_AddObjectToObject(root, "analysis");
            cJSON_AddStringToObject(ae, "error", spall_last_error());
        }
    }
    if (!st && F.fatal) st = SPALL_ERROR(F.fatal, "%s", F.fatal_msg);
    if (st) goto fail;
    if (o->plots && (st = cli_report_from_summary(o->out_dir, root, &F))) goto fail;
    /* every number checked finite before it is written (cli_json_num already writes null
     * for values that are undefined, such as a Lyapunov exponent that was not computed) */
    st = spall_json_check_finite(root, "summary.json");
    if (st) goto fail;
    char *text = cJSON_Print(root);
    if (!text) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    st = spall_outdir_write_file(d, "summary.json", text, strlen(text));
    if (!st && o->json) puts(text);
    free(text);
    if (st) goto fail;
    if (r.partial) spall_outdir_set_partial(d);
    st = spall_outdir_close(d);
    d = NULL;
    if (st) goto fail;
    if (!o->quiet && r.n_samples > ((size_t)1 << 20))
        fprintf(stderr,
                "spall simulate: note: %zu samples (> 2^20 rows): %s/timeseries.mat is MATLAB v7.3 (HDF5).\n"
                "  MATLAB and Octave load it; in Python read it with h5py (scipy.io.loadmat reads only v4-v7),\n"
                "  or use timeseries.csv.\n",
                r.n_samples, o->out_dir);
    if (!o->quiet && !o->json) {
        printf("spall simulate: %s%s -> %s\n", o->case_label, r.partial ? " (PARTIAL: interrupted)" : "",
               o->out_dir);
        printf("  model %s, bearing %s, integrator %s: %ld steps, %ld rhs calls, %.3f s\n",
               m.type->name, b.name, so.integrator, r.counters.steps, r.counters.rhs_calls,
               r.counters.wall_s);
        if (mi.type == SPALL_MOTION_PERIODIC)
            printf("  motion: period-%zu (%s section), decided by %s — %s\n", mi.period, r.section_name[0],
                   mi.decided_by, mi.reason);
        else
            printf("  motion: %s, decided by %s — %s\n", spall_motion_str(mi.type), mi.decided_by, mi.reason);
        if (isfinite(mi.rosenstein))
            printf("  Lyapunov (Rosenstein on the section): %.4g 1/s, %.4g..%.4g over the fit windows%s\n",
                   mi.rosenstein, mi.rosenstein_lo, mi.rosenstein_hi,
                   mi.type == SPALL_MOTION_PERIODIC ? " (not used: the section decided)" : "");
        const cJSON *an = cJSON_GetObjectItemCaseSensitive(root, "analysis");
        const cJSON *dg = an ? cJSON_GetObjectItemCaseSensitive(an, "diagnosis") : NULL;
        const cJSON *vd = dg ? cJSON_GetObjectItemCaseSensitive(dg, "evidence") : NULL;
        if (cJSON_IsString(vd))
            printf("  diagnosis (envelope analysis of %s): %s\n", m.outputs[ss.chan].name, vd->valuestring);
        if (o->plots) printf("  report: %s/report.html\n", o->out_dir);
    }
    rc = r.partial ? 1 : 0;
    goto done;
fail:
    rc = cli_fail("simulate", st);
    if (ss.w) spall_table_writer_free(ss.w);
    ss.w = NULL;
    for (size_t k = 0; k < SPALL_SIM_MAX_SECTIONS; k++) {
        spall_table_writer_free(ss.pw[k]);
        ss.pw[k] = NULL;
    }
    spall_outdir_abort(d);
    d = NULL;
done:
    if (ss.w) spall_table_writer_free(ss.w);
    free(ss.keep);
    free(ss.pbuf);
    cJSON_Delete(root);
    spall_sim_result_free(&r);
    spall_model_destroy(&m);
    return rc;
}
