/* spall: assembling a sweep folder's tables from its point records, and merging shards.
 *
 * Tables (CSV, and .mat through matio), rows in point-index order:
 *   sweep.*        point, [branch, direction, step,] one column per axis (SI, or the
 *                  list index), motion (code: 0 unresolved, 1 periodic, 2 quasi-periodic,
 *                  3 chaotic, 4 transient, 5 two incommensurate forcings), period,
 *                  [lyapunov_per_s,] n_poincare, f1_hz, a1, ..., rms_<output>, p2p_<output>
 *   bifurcation.*  point, [direction,] axis columns, k, then every output at the k-th
 *                  Poincare point (long form)
 *   summary.json   written last: partial flag, counts, axes, regimes (1-D), per-point
 *                  motion with the classifier's evidence, failures
 * Failed points (a diverged simulation) appear in summary.json only. The tables depend
 * only on the records, so any set of shards or resumed runs gives the same bytes. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cJSON.h>

#include "spall/version.h"
#include "spall/io.h"
#include "spall/json.h"
#include "spall/nonlinear.h"
#include "sweep/sweep_impl.h"

typedef struct manifest {
    cJSON *root;
    size_t n_total, n_axes, n_outputs, n_freqs, axis_n[SPALL_SWEEP_MAX_AXES];
    int continuation, lyapunov;
    const char *axis_key[SPALL_SWEEP_MAX_AXES], *axis_col[SPALL_SWEEP_MAX_AXES];
    const char *axis_unit[SPALL_SWEEP_MAX_AXES], *axis_dunit[SPALL_SWEEP_MAX_AXES];
    double axis_factor[SPALL_SWEEP_MAX_AXES];
    const char **out_name, **out_unit;
    const char *hash;
} manifest;

static void manifest_free(manifest *m)
{
    cJSON_Delete(m->root);
    free(m->out_name);
    free(m->out_unit);
    memset(m, 0, sizeof *m);
}

static const char *jstr(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsString(v) ? v->valuestring : "";
}

static double jnum(const cJSON *o, const char *k, double def)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : def;
}

static spall_status manifest_read(const char *dir, manifest *m)
{
    memset(m, 0, sizeof *m);
    char path[4096];
    snprintf(path, sizeof path, "%s/manifest.json", dir);
    if (access(path, F_OK) != 0)
        return SPALL_ERROR(SPALL_ENOTFOUND, "%s is not a sweep folder: no manifest.json", dir);
    spall_status st = spall_json_read(path, &m->root);
    if (st) return st;
    m->n_total = (size_t)jnum(m->root, "n_total", 0);
    m->continuation = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(m->root, "continuation"));
    m->lyapunov = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(m->root, "lyapunov"));
    m->n_freqs = (size_t)jnum(m->root, "n_freqs", 0);
    m->hash = jstr(m->root, "hash");
    const cJSON *axes = cJSON_GetObjectItemCaseSensitive(m->root, "axes");
    const cJSON *outs = cJSON_GetObjectItemCaseSensitive(m->root, "outputs");
    int na = cJSON_GetArraySize(axes), no = cJSON_GetArraySize(outs);
    if (!cJSON_IsArray(axes) || na < 1 || na > SPALL_SWEEP_MAX_AXES || !cJSON_IsArray(outs) ||
        no < 1 || m->n_total < 1 || m->n_freqs > SPALL_SWEEP_MAX_FREQS) {
        manifest_free(m);
        return SPALL_ERROR(SPALL_EFORMAT, "%s: not a valid sweep manifest", path);
    }
    m->n_axes = (size_t)na;
    for (int a = 0; a < na; a++) {
        const cJSON *e = cJSON_GetArrayItem(axes, a);
        m->axis_key[a] = jstr(e, "key");
        m->axis_col[a] = jstr(e, "column");
        m->axis_unit[a] = jstr(e, "unit");
        m->axis_dunit[a] = jstr(e, "display_unit");
        m->axis_factor[a] = jnum(e, "display_factor", 1.0);
        m->axis_n[a] = (size_t)cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(e, "values"));
        if (!cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(e, "numeric"))) m->axis_factor[a] = 1.0;
        if (!(m->axis_factor[a] > 0)) m->axis_factor[a] = 1.0;
    }
    m->n_outputs = (size_t)no;
    m->out_name = calloc((size_t)no, sizeof *m->out_name);
    m->out_unit = calloc((size_t)no, sizeof *m->out_unit);
    if (!m->out_name || !m->out_unit) {
        manifest_free(m);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    }
    for (int i = 0; i < no; i++) {
        const cJSON *e = cJSON_GetArrayItem(outs, i);
        m->out_name[i] = jstr(e, "name");
        m->out_unit[i] = jstr(e, "unit");
    }
    return SPALL_OK;
}

void spall_sweep_summary_free(spall_sweep_summary *s)
{
    if (!s) return;
    free(s->output_name);
    free(s->output_unit);
    free(s->param0);
    free(s->direction);
    free(s->rms);
    free(s->motion);
    free(s->period);
    free(s->bif_param);
    free(s->bif_value);
    free(s->bif_direction);
    free(s->bif_row);
    free(s->freq);
    free(s->amp);
    free(s->spec_n);
    free(s->spec_df);
    free(s->spec_off);
    free(s->spec);
    memset(s, 0, sizeof *s);
}

static void motion_label(int motion, size_t period, char *buf, size_t n)
{
    if (motion == SPALL_MOTION_PERIODIC)
        snprintf(buf, n, "period-%zu", period);
    else
        snprintf(buf, n, "%s", spall_motion_str((spall_motion)motion));
}

/* Column set of a table, with names kept alive in one buffer. */
typedef struct colset {
    spall_column *c;
    char (*name)[64];
    size_t n, cap;
} colset;

static int col_add(colset *s, const char *name, const char *unit)
{
    if (s->n == s->cap) {
        size_t nc = s->cap ? 2 * s->cap : 32;
        spall_column *c = realloc(s->c, nc * sizeof *c);
        if (!c) return -1;
        s->c = c;
        char(*nm)[64] = realloc(s->name, nc * sizeof *nm);
        if (!nm) return -1;
        s->name = nm;
        s->cap = nc;
    }
    snprintf(s->name[s->n], sizeof s->name[0], "%s", name);
    s->c[s->n].unit = unit;
    s->n++;
    return 0;
}

static void col_fix(colset *s)
{
    for (size_t i = 0; i < s->n; i++)
        s->c[i].name = s->name[i];
}

static void col_free(colset *s)
{
    free(s->c);
    free(s->name);
}

spall_status spall_sweep_assemble(const char *dir, const char *extra_json, spall_sweep_summary *sum)
{
    manifest mf;
    spall_status st = manifest_read(dir, &mf);
    if (st) return st;
    spall_sweep_summary S;
    memset(&S, 0, sizeof S);
    colset cs = {0}, cb = {0};
    spall_table_writer *ws = NULL, *wb = NULL;
    spall_outdir *d = NULL;
    cJSON *root = NULL;
    double *row = NULL;
    char lbl[64];
    size_t no = mf.n_outputs, na = mf.n_axes, nf = mf.n_freqs;
    S.n_total = mf.n_total;
    S.n_axes = na;
    S.n_outputs = no;
    for (size_t a = 0; a < na; a++) {
        snprintf(S.axis_key[a], sizeof S.axis_key[a], "%s", mf.axis_key[a]);
        snprintf(S.axis_unit[a], sizeof S.axis_unit[a], "%s", mf.axis_dunit[a]);
        S.axis_factor[a] = mf.axis_factor[a];
    }
    S.output_name = calloc(no, sizeof *S.output_name);
    S.output_unit = calloc(no, sizeof *S.output_unit);
    S.param0 = calloc(mf.n_total, sizeof *S.param0);
    S.direction = calloc(mf.n_total, sizeof *S.direction);
    S.rms = calloc(mf.n_total * no, sizeof *S.rms);
    S.motion = calloc(mf.n_total, sizeof *S.motion);
    S.period = calloc(mf.n_total, sizeof *S.period);
    S.n_freqs = nf;
    S.freq = calloc(mf.n_total * (nf ? nf : 1), sizeof *S.freq);
    S.amp = calloc(mf.n_total * (nf ? nf : 1), sizeof *S.amp);
    S.spec_n = calloc(mf.n_total, sizeof *S.spec_n);
    S.spec_df = calloc(mf.n_total, sizeof *S.spec_df);
    S.spec_off = calloc(mf.n_total, sizeof *S.spec_off);
    size_t spec_len = 0, spec_cap = 0;
    row = calloc(64 + 2 * nf + 3 * no, sizeof *row);
    if (!S.output_name || !S.output_unit || !S.param0 || !S.direction || !S.rms || !S.motion ||
        !S.period || !S.freq || !S.amp || !S.spec_n || !S.spec_df || !S.spec_off || !row) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    for (size_t i = 0; i < no; i++) {
        snprintf(S.output_name[i], sizeof S.output_name[i], "%s", mf.out_name[i]);
        snprintf(S.output_unit[i], sizeof S.output_unit[i], "%s", mf.out_unit[i]);
    }
    /* columns of sweep.* and bifurcation.* */
    int bad = col_add(&cs, "point", "");
    bad |= col_add(&cb, "point", "");
    if (mf.continuation) {
        bad |= col_add(&cs, "branch", "");
        bad |= col_add(&cs, "direction", "");
        bad |= col_add(&cs, "step", "");
        bad |= col_add(&cb, "direction", "");
    }
    for (size_t a = 0; a < na; a++) {
        bad |= col_add(&cs, mf.axis_col[a], mf.axis_unit[a]);
        bad |= col_add(&cb, mf.axis_col[a], mf.axis_unit[a]);
    }
    bad |= col_add(&cs, "motion", "");
    bad |= col_add(&cs, "period", "");
    if (mf.lyapunov) bad |= col_add(&cs, "lyapunov_per_s", "1/s");
    bad |= col_add(&cs, "n_poincare", "");
    const char *fu = "";
    {
        const char *fo = jstr(mf.root, "freq_output");
        for (size_t i = 0; i < no; i++)
            if (strcmp(mf.out_name[i], fo) == 0) fu = mf.out_unit[i];
        snprintf(S.freq_output, sizeof S.freq_output, "%s", fo ? fo : "");
        snprintf(S.freq_unit, sizeof S.freq_unit, "%s", fu);
    }
    for (size_t k = 0; k < nf; k++) {
        snprintf(lbl, sizeof lbl, "f%zu_hz", k + 1);
        bad |= col_add(&cs, lbl, "Hz");
        snprintf(lbl, sizeof lbl, "a%zu", k + 1);
        bad |= col_add(&cs, lbl, fu);
    }
    for (size_t i = 0; i < no; i++) {
        snprintf(lbl, sizeof lbl, "rms_%s", mf.out_name[i]);
        bad |= col_add(&cs, lbl, mf.out_unit[i]);
        snprintf(lbl, sizeof lbl, "p2p_%s", mf.out_name[i]);
        bad |= col_add(&cs, lbl, mf.out_unit[i]);
    }
    bad |= col_add(&cb, "k", "");
    for (size_t i = 0; i < no; i++)
        bad |= col_add(&cb, mf.out_name[i], mf.out_unit[i]);
    if (bad) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto fail;
    }
    col_fix(&cs);
    col_fix(&cb);

    st = spall_outdir_create(dir, 1, &d);
    if (st) goto fail;
    spall_outdir_set_deferred(d, 1); /* the tables appear with summary.json, at close */
    st = spall_table_writer_create(d, "sweep", SPALL_OUT_CSV | SPALL_OUT_MAT, cs.n, cs.c, &ws);
    if (!st)
        st = spall_table_writer_create(d, "bifurcation", SPALL_OUT_CSV | SPALL_OUT_MAT, cb.n, cb.c,
                                       &wb);
    if (st) goto fail;

    root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "spall_result", "sweep");
    cJSON_AddStringToObject(root, "spall_version", SPALL_VERSION_STRING);
    cJSON_AddNumberToObject(root, "schema", SPALL_SCHEMA_VERSION);
    cJSON_AddStringToObject(root, "hash", mf.hash);
    cJSON_AddStringToObject(root, "model", jstr(mf.root, "model"));
    cJSON_AddStringToObject(root, "case_source", jstr(mf.root, "case_source"));
    cJSON_AddBoolToObject(root, "continuation", mf.continuation);
    {
        /* the solver switches and the element kernel the points were computed with */
        const cJSON *sv = cJSON_GetObjectItemCaseSensitive(mf.root, "solver");
        cJSON *cp = cJSON_IsObject(sv) ? cJSON_Duplicate(sv, 1) : NULL;
        if (cp) cJSON_AddItemToObject(root, "solver", cp);
    }
    cJSON_AddStringToObject(
        root, "section", jstr(mf.root, "section")[0] ? jstr(mf.root, "section") : "(case default)");
    cJSON *jaxes = cJSON_AddArrayToObject(root, "axes");
    for (size_t a = 0; a < na; a++) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddStringToObject(e, "key", mf.axis_key[a]);
        cJSON_AddStringToObject(e, "column", mf.axis_col[a]);
        cJSON_AddStringToObject(e, "unit", mf.axis_unit[a]);
        cJSON_AddNumberToObject(e, "count", (double)mf.axis_n[a]);
        cJSON_AddItemToArray(jaxes, e);
    }
    cJSON *jcodes = cJSON_AddObjectToObject(root, "motion_codes");
    for (int c = 0; c <= SPALL_MOTION_LAST; c++) {
        snprintf(lbl, sizeof lbl, "%d", c);
        cJSON_AddStringToObject(jcodes, lbl, spall_motion_str((spall_motion)c));
    }
    cJSON *jpts = cJSON_CreateArray(), *jfail = cJSON_CreateArray(), *jmiss = cJSON_CreateArray();
    /* regimes along the point order (1-D sweeps; per direction with continuation) */
    cJSON *jreg = cJSON_CreateArray();
    int reg_open = 0, reg_motion = 0, reg_dir = 0;
    size_t reg_period = 0, reg_count = 0;
    double reg_from = 0, reg_to = 0;
    size_t n_missing_listed = 0;

    for (uint64_t i = 0; i < mf.n_total && !st; i++) {
        char path[4200];
        spall_sweep_record_path(dir, i, path, sizeof path);
        spall_sweep_point p;
        spall_status rst = spall_sweep_record_read(path, i, &p);
        if (rst == SPALL_ENOTFOUND || rst == SPALL_EFORMAT) {
            if (n_missing_listed++ < 1000)
                cJSON_AddItemToArray(jmiss, cJSON_CreateNumber((double)i));
            continue;
        }
        if (rst) {
            st = rst;
            break;
        }
        S.n_done++;
        if (p.failed || p.n_outputs != no || p.n_axes != na) {
            S.n_failed++;
            cJSON *e = cJSON_CreateObject();
            cJSON_AddNumberToObject(e, "point", (double)i);
            cJSON_AddStringToObject(e, "error",
                                    p.failed ? p.error : "record does not match the manifest");
            cJSON_AddItemToArray(jfail, e);
            spall_sweep_point_free(&p);
            continue;
        }
        size_t c = 0;
        row[c++] = (double)i;
        if (mf.continuation) {
            row[c++] = p.branch;
            row[c++] = p.direction;
            row[c++] = p.step;
        }
        for (size_t a = 0; a < na; a++)
            row[c++] = p.param[a];
        row[c++] = p.motion;
        row[c++] = (double)p.period;
        if (mf.lyapunov) row[c++] = isfinite(p.lyapunov) ? p.lyapunov : 0.0;
        row[c++] = (double)p.n_poincare;
        for (size_t k = 0; k < nf; k++) {
            row[c++] = k < p.n_freqs ? p.freq[k] : 0.0;
            row[c++] = k < p.n_freqs ? p.amp[k] : 0.0;
        }
        for (size_t q = 0; q < no; q++) {
            row[c++] = p.rms[q];
            row[c++] = p.p2p[q];
        }
        st = spall_table_writer_row(ws, row);
        /* bifurcation rows */
        for (size_t k = 0; k < p.n_poincare && !st; k++) {
            size_t cc = 0;
            row[cc++] = (double)i;
            if (mf.continuation) row[cc++] = p.direction;
            for (size_t a = 0; a < na; a++)
                row[cc++] = p.param[a];
            row[cc++] = (double)k;
            for (size_t q = 0; q < no; q++)
                row[cc++] = p.poincare[k * no + q];
            st = spall_table_writer_row(wb, row);
        }
        /* for the plots */
        double pd = p.param[0] / mf.axis_factor[0];
        size_t r = S.n_rows++;
        S.param0[r] = pd;
        S.direction[r] = p.direction;
        S.motion[r] = p.motion;
        S.period[r] = p.period;
        memcpy(S.rms + r * no, p.rms, no * sizeof *p.rms);
        for (size_t k = 0; k < nf && k < p.n_freqs; k++) {
            S.freq[r * nf + k] = p.freq[k];
            S.amp[r * nf + k] = p.amp[k];
        }
        S.spec_off[r] = spec_len;
        if (p.n_spec && p.spec) {
            if (spec_len + p.n_spec > spec_cap) {
                size_t nc = spec_cap ? 2 * spec_cap : 4 * SPALL_SWEEP_SPECTRUM_BINS;
                while (nc < spec_len + p.n_spec)
                    nc *= 2;
                float *q = realloc(S.spec, nc * sizeof *q);
                if (!q) {
                    st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
                } else {
                    S.spec = q;
                    spec_cap = nc;
                }
            }
            if (!st) {
                memcpy(S.spec + spec_len, p.spec, p.n_spec * sizeof *p.spec);
                S.spec_n[r] = p.n_spec;
                S.spec_df[r] = p.spec_df;
                spec_len += p.n_spec;
            }
        }
        if (p.n_poincare) {
            size_t nb = S.n_bif + p.n_poincare;
            double *bp = realloc(S.bif_param, nb * sizeof *bp);
            if (bp) S.bif_param = bp;
            double *bv = bp ? realloc(S.bif_value, nb * no * sizeof *bv) : NULL;
            if (bv) S.bif_value = bv;
            int *bd = bv ? realloc(S.bif_direction, nb * sizeof *bd) : NULL;
            if (bd) S.bif_direction = bd;
            size_t *br = bd ? realloc(S.bif_row, nb * sizeof *br) : NULL;
            if (br) S.bif_row = br;
            if (!br) {
                st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            } else {
                for (size_t k = 0; k < p.n_poincare; k++) {
                    S.bif_param[S.n_bif + k] = pd;
                    S.bif_direction[S.n_bif + k] = p.direction;
                    S.bif_row[S.n_bif + k] = r;
                }
                memcpy(S.bif_value + S.n_bif * no, p.poincare, p.n_poincare * no * sizeof *bv);
                S.n_bif = nb;
            }
        }
        /* summary entry */
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "point", (double)i);
        if (mf.continuation) {
            cJSON_AddNumberToObject(e, "branch", p.branch);
            cJSON_AddStringToObject(e, "direction", p.direction ? "down" : "up");
        }
        cJSON *pv = cJSON_AddArrayToObject(e, "param");
        for (size_t a = 0; a < na; a++)
            cJSON_AddItemToArray(pv, cJSON_CreateNumber(p.param[a] / mf.axis_factor[a]));
        motion_label(p.motion, p.period, lbl, sizeof lbl);
        cJSON_AddStringToObject(e, "motion", lbl);
        if (isfinite(p.lyapunov)) cJSON_AddNumberToObject(e, "lyapunov_per_s", p.lyapunov);
        if (isfinite(p.roughness))
            cJSON_AddNumberToObject(e, "closed_curve_roughness", p.roughness);
        cJSON_AddStringToObject(e, "reason", p.reason);
        cJSON_AddItemToArray(jpts, e);
        if (na == 1) {
            int same = reg_open && reg_motion == p.motion && reg_period == p.period &&
                       reg_dir == p.direction;
            if (!same) {
                if (reg_open) {
                    cJSON *g = cJSON_CreateObject();
                    motion_label(reg_motion, reg_period, lbl, sizeof lbl);
                    cJSON_AddStringToObject(g, "motion", lbl);
                    if (mf.continuation)
                        cJSON_AddStringToObject(g, "direction", reg_dir ? "down" : "up");
                    cJSON_AddNumberToObject(g, "from", reg_from);
                    cJSON_AddNumberToObject(g, "to", reg_to);
                    cJSON_AddNumberToObject(g, "points", (double)reg_count);
                    cJSON_AddItemToArray(jreg, g);
                }
                reg_open = 1;
                reg_motion = p.motion;
                reg_period = p.period;
                reg_dir = p.direction;
                reg_from = pd;
                reg_count = 0;
            }
            reg_to = pd;
            reg_count++;
        }
        spall_sweep_point_free(&p);
    }
    if (reg_open) {
        cJSON *g = cJSON_CreateObject();
        motion_label(reg_motion, reg_period, lbl, sizeof lbl);
        cJSON_AddStringToObject(g, "motion", lbl);
        if (mf.continuation) cJSON_AddStringToObject(g, "direction", reg_dir ? "down" : "up");
        cJSON_AddNumberToObject(g, "from", reg_from);
        cJSON_AddNumberToObject(g, "to", reg_to);
        cJSON_AddNumberToObject(g, "points", (double)reg_count);
        cJSON_AddItemToArray(jreg, g);
    }
    S.partial = S.n_done < S.n_total;
    if (!st) st = S.partial ? spall_table_writer_commit_partial(ws) : spall_table_writer_commit(ws);
    if (!st) st = S.partial ? spall_table_writer_commit_partial(wb) : spall_table_writer_commit(wb);
    cJSON_AddBoolToObject(root, "partial", S.partial);
    cJSON_AddNumberToObject(root, "n_total", (double)S.n_total);
    cJSON_AddNumberToObject(root, "n_done", (double)S.n_done);
    cJSON_AddNumberToObject(root, "n_failed", (double)S.n_failed);
    cJSON_AddNumberToObject(root, "n_missing", (double)(S.n_total - S.n_done));
    cJSON_AddStringToObject(root, "regime_unit", mf.axis_dunit[0]);
    cJSON_AddItemToObject(root, "regimes", jreg);
    cJSON_AddItemToObject(root, "missing_points", jmiss);
    cJSON_AddItemToObject(root, "failed_points", jfail);
    cJSON_AddItemToObject(root, "points", jpts);
    if (extra_json) {
        cJSON *x = cJSON_Parse(extra_json);
        if (x) cJSON_AddItemToObject(root, "run", x);
    }
    cJSON_AddStringToObject(root, "case", jstr(mf.root, "case"));
    if (!st) st = spall_json_write(d, "summary.json", root);
    if (st) goto fail;
    if (S.partial) spall_outdir_set_partial(d);
    spall_table_writer_free(ws);
    spall_table_writer_free(wb);
    ws = wb = NULL;
    st = spall_outdir_close(d);
    d = NULL;
    if (st) goto fail;
    cJSON_Delete(root);
    col_free(&cs);
    col_free(&cb);
    free(row);
    manifest_free(&mf);
    if (sum)
        *sum = S;
    else
        spall_sweep_summary_free(&S);
    return SPALL_OK;
fail:
    spall_table_writer_free(ws);
    spall_table_writer_free(wb);
    spall_outdir_abort(d);
    cJSON_Delete(root);
    col_free(&cs);
    col_free(&cb);
    free(row);
    manifest_free(&mf);
    spall_sweep_summary_free(&S);
    return st;
}

/* ---------------------------------------------------------------- merge */

static spall_status read_file(const char *path, unsigned char **buf, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    unsigned char *b = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n == cap) {
            size_t nc = cap ? 2 * cap : 8192;
            unsigned char *q = realloc(b, nc);
            if (!q) {
                free(b);
                fclose(f);
                return SPALL_ERROR(SPALL_ENOMEM, "out of memory reading %s", path);
            }
            b = q;
            cap = nc;
        }
        size_t r = fread(b + n, 1, cap - n, f);
        n += r;
        if (r == 0) break;
    }
    fclose(f);
    *buf = b;
    *len = n;
    return SPALL_OK;
}

/* Steps: read each shard's manifest and require one hash; create out (refusing a
 * non-empty one unless force) with that manifest; copy every valid record, checking that
 * a point present in two shards is byte-identical; assemble. */
spall_status spall_sweep_merge(const char *const *dirs, size_t n_dirs, const char *out, int force,
                               spall_sweep_summary *sum)
{
    if (!dirs || n_dirs < 1 || !out)
        return SPALL_ERROR(SPALL_EINVAL, "merge: give at least one shard folder and --out");
    manifest first;
    spall_status st = manifest_read(dirs[0], &first);
    if (st) return st;
    for (size_t k = 1; k < n_dirs && !st; k++) {
        manifest m;
        st = manifest_read(dirs[k], &m);
        if (!st && strcmp(m.hash, first.hash) != 0)
            st = SPALL_ERROR(SPALL_EINVAL,
                             "merge: %s (hash %s) and %s (hash %s) are different sweeps", dirs[0],
                             first.hash, dirs[k], m.hash);
        manifest_free(&m);
    }
    if (st) {
        manifest_free(&first);
        return st;
    }
    struct stat sb;
    if (stat(out, &sb) == 0) {
        /* merge never writes into one of its own inputs (--force would delete its records) */
        for (size_t k = 0; k < n_dirs; k++) {
            struct stat si;
            if (stat(dirs[k], &si) == 0 && si.st_dev == sb.st_dev && si.st_ino == sb.st_ino) {
                manifest_free(&first);
                return SPALL_ERROR(SPALL_EINVAL,
                                   "merge: --out %s is the shard folder %s itself: merge into a "
                                   "new folder",
                                   out, dirs[k]);
            }
        }
        DIR *dd = opendir(out);
        int ne = 0;
        if (dd) {
            struct dirent *e;
            while ((e = readdir(dd)))
                if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) ne = 1;
            closedir(dd);
        }
        if (ne && !force) {
            manifest_free(&first);
            return SPALL_ERROR(SPALL_EEXIST,
                               "merge: output folder %s exists and is not empty: choose "
                               "another folder or pass --force",
                               out);
        }
    }
    char pdir[4096];
    snprintf(pdir, sizeof pdir, "%s/points", out);
    if ((mkdir(out, 0755) != 0 && errno != EEXIST) || (mkdir(pdir, 0755) != 0 && errno != EEXIST)) {
        int e = errno;
        manifest_free(&first);
        return SPALL_ERROR(spall_status_from_errno(e), "merge: cannot create %s: %s", pdir,
                           strerror(e));
    }
    char *text = cJSON_Print(first.root);
    size_t total = first.n_total;
    manifest_free(&first);
    if (!text) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    /* remove records of an earlier merge into out (force) */
    for (uint64_t i = 0; i < total; i++) {
        char path[4200];
        spall_sweep_record_path(out, i, path, sizeof path);
        unlink(path);
    }
    st = spall_sweep_write_atomic(out, "manifest.json", text, strlen(text));
    free(text);
    for (uint64_t i = 0; i < total && !st; i++) {
        unsigned char *have = NULL;
        size_t have_len = 0;
        for (size_t k = 0; k < n_dirs && !st; k++) {
            char path[4200];
            spall_sweep_record_path(dirs[k], i, path, sizeof path);
            spall_sweep_point p;
            if (spall_sweep_record_read(path, i, &p) != SPALL_OK) continue;
            spall_sweep_point_free(&p);
            unsigned char *b = NULL;
            size_t len = 0;
            st = read_file(path, &b, &len);
            if (st) break;
            if (have && (have_len != len || memcmp(have, b, len) != 0))
                st = SPALL_ERROR(SPALL_EINVAL,
                                 "merge: point %llu differs between shards (%s): the shards "
                                 "were not computed by the same build",
                                 (unsigned long long)i, path);
            if (!have) {
                have = b;
                have_len = len;
                char name[32];
                snprintf(name, sizeof name, "p%08llu.bin", (unsigned long long)i);
                if (!st) st = spall_sweep_write_atomic(pdir, name, b, len);
            } else {
                free(b);
            }
        }
        free(have);
    }
    if (st) return st;
    char extra[128];
    snprintf(extra, sizeof extra, "{\"merged_from\": %zu}", n_dirs);
    return spall_sweep_assemble(out, extra, sum);
}
