/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall from MATLAB and Octave: one MEX source, built four times under the names of its
 * functions (the name picks the command, mexFunctionName):
 *
 *   f = spall_freq('6205-2rs-jem', 1797)                 % or spall_freq('bearing', ..., 'rpm', ...)
 *   r = spall_simulate('examples/seed000_outer_2mm.ini', 'set', {'operating.speed', '9000 rpm'})
 *   a = spall_analyze(x, 'fs', 12000, 'rpm', 1797, 'bearing', '6205-2rs-jem')
 *   z = spall_size(x, 'fs', 25000, 'rpm', 1797, 'bearing', '6205-2rs-jem', 'race', 'outer')
 *   s = spall_sweep('case.ini', 'param', 'operating.speed=7000rpm:16000rpm:50rpm')
 *
 * Options are name/value pairs, the CLI's options without the dashes ('fs', 'rpm',
 * 'bearing', 'channel', 'band', 'threads', 'continuation', true, ...); 'set' takes a
 * cell {'key', value, ...}, a struct (s.operating.speed = '9000 rpm') or a string
 * 'key=value'. Results are structs: summary (summary.json), t, outputs, units, poincare,
 * tables (simulate); verdict, diagnosis, spectrum, envelope_spectrum, kurtogram
 * (analyze); points, bifurcation (sweep). Errors are MATLAB errors (spall:input for bad
 * input, spall:run for run-time failures) carrying spall's message.
 *
 * Every call runs the CLI's own code in-process (libspall-cli, include/spall/cli.h) into
 * a private temporary folder that is read and removed, so the numbers are the CLI's.
 *
 * Octave:  mkoctfile --mex -I<spall>/include -I/usr/include/cjson matlab/spall_mex.c \
 *            -L<build> -lspall-cli -lcjson -Wl,-rpath,<build> -o spall_freq.mex   (and the 3 others)
 * MATLAB:  mex -I<spall>/include -I/usr/include/cjson matlab/spall_mex.c -L<build> -lspall-cli \
 *            -lcjson -output spall_freq                                            (and the 3 others)
 * (matlab/build_octave.sh does the four Octave builds.) */
#define _XOPEN_SOURCE 700
#include <ctype.h>
#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cJSON.h>

#include "mex.h"
#include "spall/cli.h"

#define MAX_ARGS 256

typedef struct argv_t {
    int n;
    char *v[MAX_ARGS];
} argv_t;

static char tmpdir[4096];

static void add(argv_t *a, const char *s)
{
    if (a->n >= MAX_ARGS) mexErrMsgIdAndTxt("spall:input", "spall: too many arguments");
    size_t l = strlen(s);
    a->v[a->n] = mxMalloc(l + 1);
    memcpy(a->v[a->n], s, l + 1);
    a->n++;
}

static int rm_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

static void cleanup(void)
{
    if (tmpdir[0]) nftw(tmpdir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
    tmpdir[0] = '\0';
}

static void fail(const char *id, const char *msg)
{
    cleanup();
    mexErrMsgIdAndTxt(id, "%s", msg);
}

/* A MATLAB value as option text: char as is, a scalar number as %.17g, a vector as
 * comma-separated numbers. */
static char *value_text(const mxArray *v, const char *what)
{
    static char buf[8192];
    if (mxIsChar(v)) {
        char *s = mxArrayToString(v);
        snprintf(buf, sizeof buf, "%s", s ? s : "");
        mxFree(s);
        return buf;
    }
    if (mxIsLogical(v) && mxGetNumberOfElements(v) == 1) {
        snprintf(buf, sizeof buf, "%s", mxIsLogicalScalarTrue(v) ? "true" : "false");
        return buf;
    }
    if (mxIsNumeric(v) && !mxIsComplex(v) && mxGetNumberOfElements(v) >= 1) {
        size_t n = mxGetNumberOfElements(v), k = 0;
        buf[0] = '\0';
        for (size_t i = 0; i < n && k < sizeof buf - 32; i++) {
            double x = mxIsDouble(v) ? mxGetPr(v)[i] : mxGetScalar(v);
            k += (size_t)snprintf(buf + k, sizeof buf - k, "%s%.17g", i ? "," : "", x);
        }
        return buf;
    }
    char msg[256];
    snprintf(msg, sizeof msg, "spall: %s: give a string or a real number", what);
    fail("spall:input", msg);
    return NULL;
}

/* s.operating.speed = '9000 rpm' -> --set operating.speed=9000 rpm */
static void add_set_struct(argv_t *a, const mxArray *s, const char *prefix)
{
    int nf = mxGetNumberOfFields(s);
    for (int f = 0; f < nf; f++) {
        const char *name = mxGetFieldNameByNumber(s, f);
        const mxArray *v = mxGetFieldByNumber(s, 0, f);
        char key[512];
        snprintf(key, sizeof key, "%s%s%s", prefix, prefix[0] ? "." : "", name);
        if (v && mxIsStruct(v)) {
            add_set_struct(a, v, key);
            continue;
        }
        if (!v) continue;
        char as[8704];
        snprintf(as, sizeof as, "%s=%s", key, value_text(v, key));
        add(a, "--set");
        add(a, as);
    }
}

static void add_set(argv_t *a, const mxArray *v)
{
    if (mxIsChar(v)) {
        add(a, "--set");
        add(a, value_text(v, "set"));
    } else if (mxIsStruct(v)) {
        add_set_struct(a, v, "");
    } else if (mxIsCell(v)) {
        size_t n = mxGetNumberOfElements(v);
        /* {'k=v', 'k2=v2'} or {'k', v, 'k2', v2} */
        int pairs = n % 2 == 0 && n > 0;
        for (size_t i = 0; pairs && i < n; i += 2) {
            const mxArray *k = mxGetCell(v, i);
            char *ks = k && mxIsChar(k) ? mxArrayToString(k) : NULL;
            if (!ks || strchr(ks, '=')) pairs = 0;
            if (ks) mxFree(ks);
        }
        for (size_t i = 0; i < n; i += pairs ? 2 : 1) {
            char as[8704];
            const mxArray *k = mxGetCell(v, i);
            if (!k || !mxIsChar(k)) fail("spall:input", "spall: 'set': a cell of 'key', value pairs or 'key=value' strings");
            if (pairs) {
                char *ks = mxArrayToString(k);
                snprintf(as, sizeof as, "%s=%s", ks, value_text(mxGetCell(v, i + 1), ks));
                mxFree(ks);
            } else {
                snprintf(as, sizeof as, "%s", value_text(k, "set"));
            }
            add(a, "--set");
            add(a, as);
        }
    } else {
        fail("spall:input", "spall: 'set': give a cell {'key', value, ...}, a struct or a 'key=value' string");
    }
}

/* name/value pairs from prhs[first..]: 'fs', 12000 -> --fs 12000; 'continuation', true ->
 * --continuation; 'set', ... -> --set ...; 'param' may repeat (a cell of strings). */
static void add_options(argv_t *a, int nrhs, const mxArray *prhs[], int first)
{
    if ((nrhs - first) % 2)
        fail("spall:input", "spall: options come in name/value pairs ('fs', 12000, 'rpm', 1797, ...)");
    for (int i = first; i < nrhs; i += 2) {
        if (!mxIsChar(prhs[i])) fail("spall:input", "spall: an option name must be a string");
        char *name = mxArrayToString(prhs[i]);
        const mxArray *v = prhs[i + 1];
        char flag[128];
        snprintf(flag, sizeof flag, "--%s", name);
        for (char *p = flag + 2; *p; p++)
            if (*p == '_') *p = '-';
        mxFree(name);
        if (!strcmp(flag, "--set")) {
            add_set(a, v);
        } else if (mxIsLogical(v) && mxGetNumberOfElements(v) == 1) {
            if (mxIsLogicalScalarTrue(v)) add(a, flag);
        } else if (mxIsCell(v)) {
            for (size_t k = 0; k < mxGetNumberOfElements(v); k++) {
                add(a, flag);
                add(a, value_text(mxGetCell(v, k), flag));
            }
        } else if (!strcmp(flag, "--band") && mxIsNumeric(v) && mxGetNumberOfElements(v) == 2) {
            char b[96];
            snprintf(b, sizeof b, "%.17g:%.17g", mxGetPr(v)[0], mxGetPr(v)[1]);
            add(a, flag);
            add(a, b);
        } else {
            add(a, flag);
            add(a, value_text(v, flag));
        }
    }
}

/* ------------------------------------------------------------------ JSON -> mxArray */

static void field_name(const char *key, char *out, size_t n)
{
    size_t k = 0;
    if (!isalpha((unsigned char)key[0]) && n > 2) out[k++] = 'x';
    for (const char *p = key; *p && k + 1 < n && k < 62; p++)
        out[k++] = isalnum((unsigned char)*p) ? *p : '_';
    out[k] = '\0';
}

static mxArray *from_json(const cJSON *j);

static int all_numbers(const cJSON *arr)
{
    const cJSON *e;
    cJSON_ArrayForEach(e, arr) if (!cJSON_IsNumber(e) && !cJSON_IsNull(e)) return 0;
    return 1;
}

static mxArray *from_json(const cJSON *j)
{
    if (cJSON_IsNumber(j)) return mxCreateDoubleScalar(j->valuedouble);
    if (cJSON_IsNull(j)) return mxCreateDoubleScalar(NAN);
    if (cJSON_IsBool(j)) return mxCreateLogicalScalar(cJSON_IsTrue(j));
    if (cJSON_IsString(j)) return mxCreateString(j->valuestring);
    if (cJSON_IsArray(j)) {
        int n = cJSON_GetArraySize(j);
        if (n > 0 && all_numbers(j)) {
            /* numbers: a row vector; arrays of equal-length number arrays: a matrix */
            mxArray *m = mxCreateDoubleMatrix(1, (size_t)n, mxREAL);
            double *p = mxGetPr(m);
            int i = 0;
            const cJSON *e;
            cJSON_ArrayForEach(e, j) p[i++] = cJSON_IsNumber(e) ? e->valuedouble : NAN;
            return m;
        }
        if (n > 0 && cJSON_IsArray(cJSON_GetArrayItem(j, 0))) {
            int w = cJSON_GetArraySize(cJSON_GetArrayItem(j, 0)), ok = w > 0;
            const cJSON *e;
            cJSON_ArrayForEach(e, j) if (!cJSON_IsArray(e) || cJSON_GetArraySize(e) != w || !all_numbers(e)) ok = 0;
            if (ok) {
                mxArray *m = mxCreateDoubleMatrix((size_t)n, (size_t)w, mxREAL);
                double *p = mxGetPr(m);
                int r = 0;
                cJSON_ArrayForEach(e, j)
                {
                    int c = 0;
                    const cJSON *x;
                    cJSON_ArrayForEach(x, e) p[r + (size_t)c++ * (size_t)n] = cJSON_IsNumber(x) ? x->valuedouble : NAN;
                    r++;
                }
                return m;
            }
        }
        mxArray *c = mxCreateCellMatrix(1, (size_t)n);
        int i = 0;
        const cJSON *e;
        cJSON_ArrayForEach(e, j) mxSetCell(c, i++, from_json(e));
        return c;
    }
    if (cJSON_IsObject(j)) {
        mxArray *s = mxCreateStructMatrix(1, 1, 0, NULL);
        const cJSON *e;
        cJSON_ArrayForEach(e, j)
        {
            char fn[64];
            field_name(e->string, fn, sizeof fn);
            if (mxGetFieldNumber(s, fn) >= 0) continue;
            int k = mxAddField(s, fn);
            if (k >= 0) mxSetFieldByNumber(s, 0, k, from_json(e));
        }
        return s;
    }
    return mxCreateDoubleMatrix(0, 0, mxREAL);
}

static mxArray *json_text(const char *text, const char *what)
{
    cJSON *j = cJSON_Parse(text);
    if (!j) {
        char msg[512];
        snprintf(msg, sizeof msg, "spall: could not read the JSON of %s", what);
        fail("spall:run", msg);
    }
    mxArray *m = from_json(j);
    cJSON_Delete(j);
    return m;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) b[n] = '\0';
    return b;
}

static mxArray *json_file(const char *path)
{
    char *b = slurp(path);
    if (!b) fail("spall:run", "spall: the result has no summary.json");
    mxArray *m = json_text(b, path);
    free(b);
    return m;
}

/* ------------------------------------------------------------------ CSV -> struct */

/* A spall CSV table: struct of columns (column vectors; "name [unit]" headers), and its
 * units in *units (struct of strings) when units != NULL. */
static mxArray *read_table(const char *path, mxArray **units)
{
    char *b = slurp(path);
    if (!b) return NULL;
    char *line = b, *nl = strchr(b, '\n');
    if (nl) *nl = '\0';
    char *names[512], *unit[512];
    int nc = 0;
    for (char *p = line; p && nc < 512;) {
        char *c = strchr(p, ',');
        if (c) *c = '\0';
        char *lb = strrchr(p, '[');
        unit[nc] = "";
        if (lb && lb > p && lb[-1] == ' ') {
            lb[-1] = '\0';
            char *rb = strchr(lb, ']');
            if (rb) *rb = '\0';
            unit[nc] = lb + 1;
        }
        names[nc++] = p;
        p = c ? c + 1 : NULL;
    }
    size_t rows = 0;
    for (char *p = nl ? nl + 1 : NULL; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL) rows++;
    mxArray *s = mxCreateStructMatrix(1, 1, 0, NULL), *u = mxCreateStructMatrix(1, 1, 0, NULL);
    double **col = mxMalloc((size_t)nc * sizeof *col);
    for (int c = 0; c < nc; c++) {
        char fn[64];
        field_name(names[c], fn, sizeof fn);
        mxArray *m = mxCreateDoubleMatrix(rows, 1, mxREAL);
        col[c] = mxGetPr(m);
        int k = mxAddField(s, fn);
        mxSetFieldByNumber(s, 0, k, m);
        k = mxAddField(u, fn);
        mxSetFieldByNumber(u, 0, k, mxCreateString(unit[c]));
    }
    size_t r = 0;
    for (char *p = nl ? nl + 1 : NULL; p && *p && r < rows; r++) {
        for (int c = 0; c < nc; c++) {
            char *end = p;
            double v = strtod(p, &end);
            col[c][r] = end == p ? NAN : v;
            p = end;
            while (*p && *p != ',' && *p != '\n') p++;
            if (*p == ',') p++;
        }
        while (*p && *p != '\n') p++;
        if (*p == '\n') p++;
    }
    mxFree(col);
    free(b);
    if (units)
        *units = u;
    else
        mxDestroyArray(u);
    return s;
}

static void set_field(mxArray *s, const char *name, mxArray *v)
{
    int k = mxGetFieldNumber(s, name);
    if (k < 0) k = mxAddField(s, name);
    mxSetFieldByNumber(s, 0, k, v ? v : mxCreateDoubleMatrix(0, 0, mxREAL));
}

static mxArray *get_path(const mxArray *s, const char *a, const char *b)
{
    const mxArray *x = s && mxIsStruct(s) ? mxGetField(s, 0, a) : NULL;
    if (x && b) x = mxIsStruct(x) ? mxGetField(x, 0, b) : NULL;
    return x ? mxDuplicateArray(x) : NULL;
}

/* ------------------------------------------------------------------ run */

static void run_cli(argv_t *a, char **out)
{
    char *o = NULL, *e = NULL;
    int rc = spall_cli_run(a->n, (const char *const *)a->v, &o, &e);
    if (rc != 0) {
        char msg[4096];
        size_t k = 0;
        msg[0] = '\0';
        /* spall's message lines, without the "(see 'spall x --help')" hint */
        for (char *p = e ? e : ""; *p && k < sizeof msg - 2;) {
            char *nl = strchr(p, '\n');
            size_t l = nl ? (size_t)(nl - p) : strlen(p);
            if (l && strncmp(p, "(see 'spall", 11) != 0)
                k += (size_t)snprintf(msg + k, sizeof msg - k, "%s%.*s", k ? "\n" : "", (int)l, p);
            p += l + (nl ? 1 : 0);
        }
        if (!msg[0]) snprintf(msg, sizeof msg, "spall failed (exit code %d)", rc);
        spall_cli_free(o);
        spall_cli_free(e);
        fail(rc == 2 ? "spall:input" : "spall:run", msg);
    }
    spall_cli_free(e);
    if (out)
        *out = o;
    else
        spall_cli_free(o);
}

static void make_tmp(char *outdir, size_t n)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/spall-mex-XXXXXX", base && *base ? base : "/tmp");
    if (!mkdtemp(tmpdir)) {
        tmpdir[0] = '\0';
        mexErrMsgIdAndTxt("spall:run", "spall: cannot create a temporary folder");
    }
    snprintf(outdir, n, "%s/out", tmpdir);
}

/* The case argument: a file name, or [] / nothing for the built-in default. */
static int add_case(argv_t *a, int nrhs, const mxArray *prhs[])
{
    if (nrhs >= 1 && mxIsChar(prhs[0]) && nrhs % 2 == 1) {
        add(a, value_text(prhs[0], "case"));
        return 1;
    }
    if (nrhs >= 1 && !mxIsChar(prhs[0])) {
        if (mxGetNumberOfElements(prhs[0]) != 0) fail("spall:input", "spall: the case is a file name (or [] for the built-in default)");
        return 1;
    }
    return 0;
}

static mxArray *tables_of(const char *dir, const char *const *names, size_t n)
{
    mxArray *t = mxCreateStructMatrix(1, 1, 0, NULL);
    char path[4400];
    for (size_t i = 0; i < n; i++) {
        snprintf(path, sizeof path, "%s/%s.csv", dir, names[i]);
        mxArray *m = read_table(path, NULL);
        if (m) set_field(t, names[i], m);
    }
    return t;
}

static void do_freq(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    argv_t a = {0};
    add(&a, "freq");
    add(&a, "--json");
    int first = 0;
    /* spall_freq('6205-2rs-jem', 1797, ...) */
    if (nrhs >= 1 && mxIsChar(prhs[0]) && (nrhs == 1 || !mxIsChar(prhs[1]))) {
        add(&a, "--bearing");
        add(&a, value_text(prhs[0], "bearing"));
        first = 1;
        if (nrhs >= 2) {
            add(&a, "--rpm");
            add(&a, value_text(prhs[1], "rpm"));
            first = 2;
        }
    }
    add_options(&a, nrhs, prhs, first);
    char *o = NULL;
    run_cli(&a, &o);
    plhs[0] = json_text(o, "spall freq");
    spall_cli_free(o);
    (void)nlhs;
}

/* Run `spall CMD CASE [options] --out TMP --no-plots --quiet` (simulate, sweep) into a fresh
 * temporary folder out[cap]; the result struct with its summary field. */
static mxArray *run_case_command(const char *cmd, int nrhs, const mxArray *prhs[], char *out,
                                 size_t cap)
{
    char path[4400];
    argv_t a = {0};
    make_tmp(out, cap);
    add(&a, cmd);
    int first = add_case(&a, nrhs, prhs);
    add_options(&a, nrhs, prhs, first);
    add(&a, "--out");
    add(&a, out);
    add(&a, "--no-plots");
    add(&a, "--quiet");
    run_cli(&a, NULL);
    mxArray *r = mxCreateStructMatrix(1, 1, 0, NULL);
    snprintf(path, sizeof path, "%s/summary.json", out);
    set_field(r, "summary", json_file(path));
    return r;
}

static void do_simulate(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char out[4200], path[4400];
    mxArray *r = run_case_command("simulate", nrhs, prhs, out, sizeof out);
    mxArray *units = NULL;
    snprintf(path, sizeof path, "%s/timeseries.csv", out);
    mxArray *ts = read_table(path, &units);
    if (!ts) fail("spall:run", "spall: the result has no timeseries.csv");
    set_field(r, "t", mxDuplicateArray(mxGetField(ts, 0, "t")));
    mxRemoveField(ts, mxGetFieldNumber(ts, "t"));
    mxRemoveField(units, mxGetFieldNumber(units, "t"));
    set_field(r, "outputs", ts);
    set_field(r, "units", units);
    /* Poincare sections: matrices, one row per point */
    mxArray *pc = mxCreateStructMatrix(1, 1, 0, NULL);
    const mxArray *ps = mxGetField(mxGetField(r, 0, "summary"), 0, "poincare");
    for (int f = 0; ps && mxIsStruct(ps) && f < mxGetNumberOfFields(ps); f++) {
        const char *sec = mxGetFieldNameByNumber(ps, f);
        snprintf(path, sizeof path, "%s/poincare_%s.csv", out, sec);
        mxArray *tab = read_table(path, NULL);
        if (!tab) continue;
        int nf = mxGetNumberOfFields(tab);
        size_t rows = nf ? mxGetM(mxGetFieldByNumber(tab, 0, 0)) : 0;
        mxArray *m = mxCreateDoubleMatrix(rows, (size_t)nf, mxREAL);
        for (int c = 0; c < nf; c++) memcpy(mxGetPr(m) + (size_t)c * rows, mxGetPr(mxGetFieldByNumber(tab, 0, c)), rows * sizeof(double));
        mxDestroyArray(tab);
        set_field(pc, sec, m);
    }
    set_field(r, "poincare", pc);
    static const char *const names[] = {"spectrum", "envelope_spectrum", "kurtogram", "sensor"};
    set_field(r, "tables", tables_of(out, names, 4));
    cleanup();
    plhs[0] = r;
    (void)nlhs;
}

/* Run `spall CMD x-or-file [options] --out TMP --no-plots --quiet` for spall_analyze and
 * spall_size (a vector x goes to a one-column CSV record); returns summary.json as a
 * struct and the output folder in out. */
static mxArray *run_record_command(const char *cmd, char *out, size_t cap, int nrhs, const mxArray *prhs[])
{
    char path[4400];
    argv_t a = {0};
    if (nrhs < 1) {
        char msg[160];
        snprintf(msg, sizeof msg, "spall_%s(x, 'fs', HZ, 'rpm', N, 'bearing', NAME): give the record", cmd);
        mexErrMsgIdAndTxt("spall:input", "%s", msg);
    }
    make_tmp(out, cap);
    add(&a, cmd);
    if (mxIsChar(prhs[0])) {
        add(&a, value_text(prhs[0], "input"));
    } else {
        char msg[160];
        if (!mxIsDouble(prhs[0]) || mxIsComplex(prhs[0]) || (mxGetM(prhs[0]) != 1 && mxGetN(prhs[0]) != 1)) {
            snprintf(msg, sizeof msg, "spall_%s: x must be a real double vector (or a file name)", cmd);
            fail("spall:input", msg);
        }
        snprintf(msg, sizeof msg, "spall_%s: cannot write the temporary record", cmd);
        snprintf(path, sizeof path, "%s/record.csv", tmpdir);
        FILE *f = fopen(path, "w");
        if (!f) fail("spall:run", msg);
        fputs("x,\n", f); /* the trailing comma makes ',' the delimiter of a one-column file */
        const double *x = mxGetPr(prhs[0]);
        for (size_t i = 0; i < mxGetNumberOfElements(prhs[0]); i++) fprintf(f, "%.17g\n", x[i]);
        if (fclose(f)) fail("spall:run", msg);
        add(&a, path);
        add(&a, "--channel");
        add(&a, "x");
    }
    add_options(&a, nrhs, prhs, 1);
    add(&a, "--out");
    add(&a, out);
    add(&a, "--no-plots");
    add(&a, "--quiet");
    run_cli(&a, NULL);
    snprintf(path, sizeof path, "%s/summary.json", out);
    return json_file(path);
}

static void do_analyze(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char out[4200];
    mxArray *s = run_record_command("analyze", out, sizeof out, nrhs, prhs);
    mxArray *r = mxCreateStructMatrix(1, 1, 0, NULL);
    set_field(r, "summary", s);
    set_field(r, "diagnosis", get_path(s, "analysis", "diagnosis"));
    mxArray *d = get_path(s, "analysis", "diagnosis");
    set_field(r, "verdict", d ? get_path(d, "verdict", NULL) : NULL);
    set_field(r, "hypotheses", d ? get_path(d, "ranked", NULL) : NULL);
    if (d) mxDestroyArray(d);
    static const char *const names[] = {"spectrum", "envelope_spectrum", "kurtogram"};
    mxArray *t = tables_of(out, names, 3);
    for (int k = 0; k < 3; k++) set_field(r, names[k], get_path(t, names[k], NULL));
    mxDestroyArray(t);
    cleanup();
    plhs[0] = r;
    (void)nlhs;
}

static void do_size(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char out[4200];
    mxArray *s = run_record_command("size", out, sizeof out, nrhs, prhs);
    mxArray *r = mxCreateStructMatrix(1, 1, 0, NULL);
    set_field(r, "summary", s);
    mxArray *z = get_path(s, "size", NULL);
    set_field(r, "size", z);
    static const char *const keys[] = {"estimated", "outcome", "reason", "race", "width_mm", "width_se_mm", "dt_ms"};
    for (int k = 0; k < 7; k++) set_field(r, keys[k], z ? get_path(z, keys[k], NULL) : NULL);
    set_field(r, "match", get_path(s, "match", NULL));
    static const char *const names[] = {"averaged_event", "match_event"};
    mxArray *t = tables_of(out, names, 2);
    for (int k = 0; k < 2; k++) set_field(r, names[k], get_path(t, names[k], NULL));
    mxDestroyArray(t);
    cleanup();
    plhs[0] = r;
    (void)nlhs;
}

static void do_sweep(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char out[4200];
    mxArray *r = run_case_command("sweep", nrhs, prhs, out, sizeof out);
    static const char *const names[] = {"sweep", "bifurcation"};
    mxArray *t = tables_of(out, names, 2);
    set_field(r, "points", get_path(t, "sweep", NULL));
    set_field(r, "bifurcation", get_path(t, "bifurcation", NULL));
    mxDestroyArray(t);
    cleanup();
    plhs[0] = r;
    (void)nlhs;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = mexFunctionName();
    const char *u = strrchr(fn, '_');
    const char *cmd = u ? u + 1 : fn;
    if (!strcmp(cmd, "freq"))
        do_freq(nlhs, plhs, nrhs, prhs);
    else if (!strcmp(cmd, "simulate"))
        do_simulate(nlhs, plhs, nrhs, prhs);
    else if (!strcmp(cmd, "analyze"))
        do_analyze(nlhs, plhs, nrhs, prhs);
    else if (!strcmp(cmd, "size"))
        do_size(nlhs, plhs, nrhs, prhs);
    else if (!strcmp(cmd, "sweep"))
        do_sweep(nlhs, plhs, nrhs, prhs);
    else
        mexErrMsgIdAndTxt("spall:input", "spall MEX: built as '%s'; build it as spall_freq, spall_simulate, "
                                         "spall_analyze, spall_size or spall_sweep",
                          fn);
}
