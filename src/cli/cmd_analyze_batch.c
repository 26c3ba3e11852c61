/* spall analyze --batch MANIFEST.csv --out DIR: a whole data set, records in parallel.
 *
 * Steps: read and check the whole manifest first (nothing is written for a bad one; an
 * error names MANIFEST:line); make DIR (refused when not empty unless --force) and write
 * DIR/manifest.json (the manifest's path and FNV-1a hash, the options passed on to the
 * records); run the single-record analysis of each row into DIR/NNN-NAME exactly as
 * `spall analyze` would (the same function, the row's columns as its options, the command
 * line's other options passed on), --threads records at a time (OpenMP, dynamic schedule;
 * the analysis is thread-safe: FFTW planning, record reading and PLplot figures each under
 * one lock); read each record's summary.json back into one table in manifest order,
 * batch.csv and batch.json, with a confusion matrix (label x fault found) when labels are
 * given. A record that fails is a row with its error; the batch then exits 1.
 * SIGINT/SIGTERM start no new record; the records in flight stop (their folders removed),
 * no table is written, exit 1. --resume: DIR/manifest.json must match (same manifest bytes,
 * same options); a record whose folder holds summary.json is done, the others run again
 * (their folder's leftover files removed first), then the table is written as an
 * uninterrupted run writes it. */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "spall/io.h"
#include "spall/json.h"

#define BATCH_MAX_ROWS 100000 /* chosen bound on a manifest */
#define BATCH_LINE 8192

enum {
    COL_FILE,
    COL_CHANNEL,
    COL_FS,
    COL_RPM,
    COL_BEARING,
    COL_GEOMETRY,
    COL_ORDERS,
    COL_LABEL,
    NCOL
};
static const char *const col_names[NCOL] = {"file",    "channel",  "fs",     "rpm",
                                            "bearing", "geometry", "orders", "label"};

typedef struct batch_row {
    char *v[NCOL]; /* owned, "" when empty */
    int line;
} batch_row;

/* Split one CSV line into fields (RFC 4180 quotes: "a,b" and "" for a quote). Returns the
 * field count, or -1 for an unterminated quote. Fields are written into buf in place. */
static int split_csv(char *line, char **fields, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n >= max) return n + 1;
        while (*p == ' ' || *p == '\t')
            p++;
        char *dst = p, *start = p;
        if (*p == '"') {
            p++;
            for (;;) {
                if (!*p) return -1;
                if (*p == '"' && p[1] == '"') {
                    *dst++ = '"';
                    p += 2;
                } else if (*p == '"') {
                    p++;
                    break;
                } else
                    *dst++ = *p++;
            }
            while (*p == ' ' || *p == '\t')
                p++;
            if (*p && *p != ',') return -1;
        } else {
            while (*p && *p != ',')
                *dst++ = *p++;
            while (dst > start && (dst[-1] == ' ' || dst[-1] == '\t'))
                dst--;
        }
        char end = *p;
        *dst = '\0';
        fields[n++] = start;
        if (end != ',') break;
        p++;
    }
    return n;
}

static void rows_free(batch_row *rows, int n)
{
    for (int i = 0; i < n; i++)
        for (int c = 0; c < NCOL; c++)
            free(rows[i].v[c]);
    free(rows);
}

/* Read the manifest; relative file paths are taken from the manifest's folder. */
static int read_manifest(const char *path, batch_row **out, int *nrows, int *has_label)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return cli_fail("analyze", SPALL_ERROR(SPALL_EIO, "--batch %s: cannot open: %s", path,
                                               strerror(errno)));
    char dir[4096] = ".";
    const char *sl = strrchr(path, '/');
    if (sl) snprintf(dir, sizeof dir, "%.*s", (int)(sl - path), path);
    char line[BATCH_LINE + 2];
    int colmap[32], ncols = 0, lineno = 0, n = 0, cap = 0, rc = 0;
    batch_row *rows = NULL;
    *has_label = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n' && !feof(f)) {
            rc = cli_usage_error("analyze", "%s:%d: line longer than %d characters", path, lineno,
                                 BATCH_LINE);
            goto fail;
        }
        while (len && (line[len - 1] == '\n' || line[len - 1] == '\r'))
            line[--len] = '\0';
        char *p = line;
        if (lineno == 1 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB &&
            (unsigned char)p[2] == 0xBF)
            p += 3;
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '#') continue;
        char *fields[32];
        int nf = split_csv(p, fields, 32);
        if (nf < 0 || nf > 32) {
            rc = cli_usage_error("analyze", "%s:%d: %s", path, lineno,
                                 nf < 0 ? "an unterminated quote (quote a value with commas: "
                                          "\"z=9,d=7.94mm,D=39.04mm\")"
                                        : "more than 32 columns");
            goto fail;
        }
        if (!ncols) { /* the header */
            int seen[NCOL] = {0};
            for (int i = 0; i < nf; i++) {
                colmap[i] = -1;
                for (int c = 0; c < NCOL; c++)
                    if (strcmp(fields[i], col_names[c]) == 0) colmap[i] = c;
                if (colmap[i] < 0) {
                    rc = cli_usage_error(
                        "analyze",
                        "%s:%d: unknown column '%s' (columns: file, channel, fs, rpm, "
                        "bearing, geometry, orders, label)",
                        path, lineno, fields[i]);
                    goto fail;
                }
                if (seen[colmap[i]]++) {
                    rc = cli_usage_error("analyze", "%s:%d: column '%s' twice", path, lineno,
                                         fields[i]);
                    goto fail;
                }
            }
            if (!seen[COL_FILE]) {
                rc = cli_usage_error("analyze", "%s:%d: the header has no 'file' column", path,
                                     lineno);
                goto fail;
            }
            *has_label = seen[COL_LABEL] > 0;
            ncols = nf;
            continue;
        }
        if (nf != ncols) {
            rc = cli_usage_error("analyze", "%s:%d: %d fields; the header has %d", path, lineno, nf,
                                 ncols);
            goto fail;
        }
        if (n >= BATCH_MAX_ROWS) {
            rc = cli_usage_error("analyze", "%s:%d: more than %d records", path, lineno,
                                 BATCH_MAX_ROWS);
            goto fail;
        }
        if (n == cap) {
            cap = cap ? 2 * cap : 16;
            batch_row *nr = realloc(rows, (size_t)cap * sizeof *nr);
            if (!nr) {
                rc = cli_fail("analyze", SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory", path));
                goto fail;
            }
            rows = nr;
        }
        batch_row *r = &rows[n++];
        memset(r, 0, sizeof *r);
        r->line = lineno;
        for (int i = 0; i < nf; i++) {
            const char *v = fields[i];
            char tmp[4200];
            if (colmap[i] == COL_FILE && v[0] && v[0] != '/') {
                snprintf(tmp, sizeof tmp, "%s/%s", dir, v);
                v = tmp;
            }
            r->v[colmap[i]] = strdup(v);
        }
        for (int c = 0; c < NCOL; c++)
            if (!r->v[c]) r->v[c] = strdup("");
        for (int c = 0; c < NCOL; c++)
            if (!r->v[c]) {
                rc = cli_fail("analyze", SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory", path));
                goto fail;
            }
        if (!r->v[COL_FILE][0]) {
            rc = cli_usage_error("analyze", "%s:%d: the 'file' field is empty", path, lineno);
            goto fail;
        }
        int nb =
            (r->v[COL_BEARING][0] != 0) + (r->v[COL_GEOMETRY][0] != 0) + (r->v[COL_ORDERS][0] != 0);
        if (nb > 1) {
            rc = cli_usage_error("analyze", "%s:%d: give one of bearing, geometry and orders", path,
                                 lineno);
            goto fail;
        }
        /* numbers are checked now, with the single run's ranges, so no record runs from a bad
         * manifest */
        double x;
        spall_status st;
        if (r->v[COL_FS][0] && (st = cli_parse_double("fs", r->v[COL_FS], 1.0, 1e9, "Hz", &x))) {
            char m[600];
            snprintf(m, sizeof m, "%s", spall_last_error());
            rc = cli_fail("analyze", SPALL_ERROR(st, "%s:%d: %s", path, lineno, m));
            goto fail;
        }
        if (r->v[COL_RPM][0] && strcmp(r->v[COL_RPM], "estimate") != 0 &&
            (st = cli_parse_double("rpm", r->v[COL_RPM], 1e-3, 1e6, "rpm", &x))) {
            char m[600];
            snprintf(m, sizeof m, "%s", spall_last_error());
            rc = cli_fail("analyze", SPALL_ERROR(st, "%s:%d: %s", path, lineno, m));
            goto fail;
        }
    }
    if (ferror(f)) {
        rc = cli_fail("analyze",
                      SPALL_ERROR(SPALL_EIO, "%s: read error: %s", path, strerror(errno)));
        goto fail;
    }
    fclose(f);
    if (!n) {
        rows_free(rows, n);
        return cli_usage_error("analyze",
                               "%s: no records (a header line with a 'file' column, then one line "
                               "per record)",
                               path);
    }
    *out = rows;
    *nrows = n;
    return 0;
fail:
    fclose(f);
    rows_free(rows, n);
    return rc;
}

static cJSON *read_summary(const char *dir)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t k = fread(buf + len, 1, cap - len - 1, f);
        len += k;
        if (len + 1 < cap) break;
        char *nb = realloc(buf, cap *= 2);
        if (!nb) {
            free(buf);
            buf = NULL;
        } else
            buf = nb;
    }
    fclose(f);
    if (!buf) return NULL;
    buf[len] = '\0';
    cJSON *j = cJSON_Parse(buf);
    free(buf);
    return j;
}

static const char *jget_str(const cJSON *o, const char *k)
{
    const cJSON *v = o ? cJSON_GetObjectItemCaseSensitive(o, k) : NULL;
    return cJSON_IsString(v) ? v->valuestring : "";
}

/* CSV field: quoted when it holds a comma, quote or newline. */
static void csv_field(FILE *f, const char *s, int last)
{
    if (strpbrk(s, ",\"\n")) {
        fputc('"', f);
        for (; *s; s++) {
            if (*s == '"') fputc('"', f);
            fputc(*s == '\n' ? ' ' : *s, f);
        }
        fputc('"', f);
    } else
        fputs(s, f);
    fputc(last ? '\n' : ',', f);
}

/* FNV-1a 64 of a file's bytes; 0 when unreadable. */
static uint64_t file_hash(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    uint64_t h = 1469598103934665603ull;
    unsigned char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0)
        for (size_t i = 0; i < k; i++) h = (h ^ buf[i]) * 1099511628211ull;
    fclose(f);
    return h;
}

/* DIR/manifest.json: what determines the batch's results. */
static cJSON *batch_manifest_json(const char *manifest, uint64_t hash, int nrec, char **pass, int npass)
{
    cJSON *j = cJSON_CreateObject();
    char hx[24];
    snprintf(hx, sizeof hx, "%016llx", (unsigned long long)hash);
    cJSON_AddStringToObject(j, "spall_batch_manifest", "1");
    cJSON_AddStringToObject(j, "manifest", manifest);
    cJSON_AddStringToObject(j, "manifest_fnv1a64", hx);
    cJSON_AddNumberToObject(j, "records", nrec);
    cJSON *o = cJSON_AddArrayToObject(j, "options");
    for (int i = 0; i < npass; i++) cJSON_AddItemToArray(o, cJSON_CreateString(pass[i]));
    return j;
}

/* --resume: DIR/manifest.json against this batch; 0 when they match, else the exit code
 * (the message names what differs). */
static int resume_check(const char *out, const cJSON *now)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/manifest.json", out);
    cJSON *old = NULL;
    if (access(path, F_OK) != 0)
        return cli_usage_error("analyze", "--resume: %s has no manifest.json: nothing to resume (start the "
                               "batch without --resume)", out);
    spall_status st = spall_json_read(path, &old);
    if (st) return cli_fail("analyze", st);
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(old, "spall_batch_manifest");
    int rc = 0;
    if (!cJSON_IsString(kind)) {
        rc = cli_usage_error("analyze", "--resume: %s is not a batch's manifest.json (a sweep's?)", path);
    } else {
        const char *oh = jget_str(old, "manifest_fnv1a64"), *nh = jget_str(now, "manifest_fnv1a64");
        char *oo = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(old, "options"));
        char *no = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(now, "options"));
        if (strcmp(oh, nh) != 0)
            rc = cli_usage_error("analyze", "--resume: the manifest differs from the one %s was started with "
                                 "(%s: FNV-1a %s, then %s %s): resume with the same manifest, or use another "
                                 "--out", out, jget_str(now, "manifest"), nh, jget_str(old, "manifest"), oh);
        else if (!oo || !no || strcmp(oo, no) != 0)
            rc = cli_usage_error("analyze", "--resume: the options differ from those %s was started with (%s "
                                 "then, %s now): resume with the same options, or use another --out", out,
                                 oo ? oo : "?", no ? no : "?");
        free(oo);
        free(no);
    }
    cJSON_Delete(old);
    return rc;
}

/* A record's folder is done when its summary.json reads as a complete analysis. */
static int record_done(const char *sub)
{
    cJSON *j = read_summary(sub);
    if (!j) return 0;
    const cJSON *p = cJSON_GetObjectItemCaseSensitive(j, "partial");
    int ok = cJSON_IsFalse(p) && cJSON_GetObjectItemCaseSensitive(j, "analysis") != NULL;
    cJSON_Delete(j);
    return ok;
}

/* The regular files a killed run left in a record's folder (its hidden temporaries, the
 * files published before summary.json). */
static void clear_record_dir(const char *sub)
{
    DIR *dp = opendir(sub);
    if (!dp) return;
    struct dirent *e;
    while ((e = readdir(dp))) {
        char f[4600];
        struct stat st;
        snprintf(f, sizeof f, "%s/%s", sub, e->d_name);
        if (lstat(f, &st) == 0 && S_ISREG(st.st_mode)) unlink(f);
    }
    closedir(dp);
}

typedef struct batch_job {
    char name[96], sub[4300];
    char *av[100];
    int ac;
    int rc;   /* the record's exit code */
    int done; /* already analysed (--resume) */
    int ran;  /* analysed in this run (not left out by a stop) */
} batch_job;

int cli_analyze_batch(const char *manifest, const char *out, int force, int quiet, int threads, int resume,
                      char **pass, int npass)
{
    batch_row *rows = NULL;
    int n = 0, has_label = 0;
    cli_analyze_stop_install();
    int rc = read_manifest(manifest, &rows, &n, &has_label);
    if (rc) return rc;
    cJSON *mj = batch_manifest_json(manifest, file_hash(manifest), n, pass, npass);
    if (resume && (rc = resume_check(out, mj))) {
        cJSON_Delete(mj);
        rows_free(rows, n);
        return rc;
    }
    spall_outdir *d = NULL;
    spall_status st = spall_outdir_create(out, force || resume, &d);
    char *mtext = st ? NULL : cJSON_Print(mj);
    cJSON_Delete(mj);
    if (!st) st = mtext ? spall_outdir_write_file(d, "manifest.json", mtext, strlen(mtext))
                        : SPALL_ERROR(SPALL_ENOMEM, "manifest.json: out of memory");
    free(mtext);
    batch_job *jobs = st ? NULL : calloc((size_t)n, sizeof *jobs);
    if (!st && !jobs) st = SPALL_ERROR(SPALL_ENOMEM, "batch of %d records: out of memory", n);
    if (st) {
        free(jobs);
        if (d) spall_outdir_abort(d);
        rows_free(rows, n);
        return cli_fail("analyze", st);
    }
    for (int i = 0; i < n; i++) {
        batch_row *r = &rows[i];
        batch_job *J = &jobs[i];
        /* the record's folder: NNN-basename (without extension, unsafe characters as '_') */
        const char *base = strrchr(r->v[COL_FILE], '/');
        base = base ? base + 1 : r->v[COL_FILE];
        int k = snprintf(J->name, sizeof J->name, "%03d-", i + 1);
        for (const char *c = base; *c && *c != '.' && k < (int)sizeof J->name - 1; c++)
            J->name[k++] = (isalnum((unsigned char)*c) || *c == '-' || *c == '_') ? *c : '_';
        J->name[k] = '\0';
        snprintf(J->sub, sizeof J->sub, "%s/%s", out, J->name);
        /* argv of the single run: the row's columns, then the command line's other options
         * (those the row does not set) */
        char **av = J->av;
        int ac = 0;
        av[ac++] = "analyze";
        av[ac++] = r->v[COL_FILE];
        av[ac++] = "--out";
        av[ac++] = J->sub;
        av[ac++] = "--quiet";
        static const char *const flag[NCOL] = {NULL,        "--channel",  "--fs",     "--rpm",
                                               "--bearing", "--geometry", "--orders", NULL};
        int row_bearing = r->v[COL_BEARING][0] || r->v[COL_GEOMETRY][0] || r->v[COL_ORDERS][0];
        for (int c = 0; c < NCOL; c++)
            if (flag[c] && r->v[c][0]) {
                av[ac++] = (char *)flag[c];
                av[ac++] = r->v[c];
            }
        if (force) av[ac++] = "--force";
        for (int j = 0; j < npass && ac < 90;) {
            const char *o = pass[j];
            int takes =
                !(cli_is(o, "--no-plots") || cli_is(o, "--no-js") || cli_is(o, "--no-prewhiten")) &&
                j + 1 < npass;
            int skip = 0;
            for (int c = 0; c < NCOL; c++)
                if (flag[c] && cli_is(o, flag[c]) && r->v[c][0]) skip = 1;
            if (row_bearing &&
                (cli_is(o, "--bearing") || cli_is(o, "--geometry") || cli_is(o, "--orders")))
                skip = 1;
            if (!skip) {
                av[ac++] = (char *)o;
                if (takes) av[ac++] = pass[j + 1];
            }
            j += 1 + takes;
        }
        av[ac] = NULL;
        J->ac = ac;
        if (resume) {
            J->done = record_done(J->sub);
            if (!J->done) clear_record_dir(J->sub);
        }
    }
    /* test hook (chosen name): stop as SIGTERM would once this many records are analysed */
    const char *hook = getenv("SPALL_TEST_BATCH_STOP_AFTER");
    int stop_after = hook ? atoi(hook) : 0, finished = 0;
    int nt = threads > 0 ? threads : omp_get_max_threads();
    if (nt > n) nt = n;
    omp_lock_t lock;
    omp_init_lock(&lock);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
    for (int i = 0; i < n; i++) {
        batch_job *J = &jobs[i];
        if (J->done || cli_analyze_stop_requested()) continue;
        if (!quiet) {
            fprintf(stdout, "[%d/%d] %s\n", i + 1, n, rows[i].v[COL_FILE]);
            fflush(stdout);
        }
        J->rc = cmd_analyze(J->ac, J->av);
        omp_set_lock(&lock);
        J->ran = !cli_analyze_stop_requested() || J->rc == 0;
        if (J->ran && ++finished == stop_after) cli_analyze_stop_request();
        omp_unset_lock(&lock);
    }
    omp_destroy_lock(&lock);
    int left = 0;
    for (int i = 0; i < n; i++) left += !jobs[i].done && !jobs[i].ran;
    if (left) {
        st = spall_outdir_close(d);
        free(jobs);
        rows_free(rows, n);
        if (st) return cli_fail("analyze", st);
        fprintf(stderr, "spall analyze --batch: stopped by a signal with %d of %d records analysed (no "
                "table written); continue with the same command and --resume\n", n - left, n);
        return 1;
    }
    cJSON *table = cJSON_CreateArray();
    int failed = 0;
    for (int i = 0; i < n; i++) {
        batch_row *r = &rows[i];
        batch_job *J = &jobs[i];
        const char *name = J->name;
        int src = J->done ? 0 : J->rc;
        cJSON *row = cJSON_CreateObject();
        cJSON_AddNumberToObject(row, "index", i + 1);
        cJSON_AddStringToObject(row, "file", r->v[COL_FILE]);
        cJSON_AddStringToObject(row, "folder", name);
        cJSON_AddStringToObject(row, "label", r->v[COL_LABEL]);
        cJSON *sj = src == 0 ? read_summary(J->sub) : NULL;
        if (!sj) {
            failed++;
            cJSON_AddStringToObject(row, "status", "error");
            char m[64];
            snprintf(m, sizeof m, "exit %d (the message is on stderr)", src);
            cJSON_AddStringToObject(row, "error", m);
        } else {
            const cJSON *in = cJSON_GetObjectItemCaseSensitive(sj, "input");
            const cJSON *an = cJSON_GetObjectItemCaseSensitive(sj, "analysis");
            const cJSON *dg = an ? cJSON_GetObjectItemCaseSensitive(an, "diagnosis") : NULL;
            cJSON_AddStringToObject(row, "status", "ok");
            cJSON_AddStringToObject(row, "channel", jget_str(in, "channel"));
            const cJSON *v;
            if ((v = cJSON_GetObjectItemCaseSensitive(in, "sample_rate_hz")) && cJSON_IsNumber(v))
                cli_json_num(row, "sample_rate_hz", v->valuedouble);
            if ((v = cJSON_GetObjectItemCaseSensitive(in, "rpm")) && cJSON_IsNumber(v))
                cli_json_num(row, "rpm", v->valuedouble);
            if (an && (v = cJSON_GetObjectItemCaseSensitive(an, "shaft_speed_estimate_rpm")) &&
                cJSON_IsNumber(v))
                cli_json_num(row, "shaft_speed_estimate_rpm", v->valuedouble);
            cJSON_AddStringToObject(row, "bearing", jget_str(sj, "bearing"));
            cJSON_AddStringToObject(row, "verdict", jget_str(dg, "verdict"));
            cJSON_AddStringToObject(row, "fault", jget_str(dg, "fault"));
            v = dg ? cJSON_GetObjectItemCaseSensitive(dg, "confident") : NULL;
            cJSON_AddBoolToObject(row, "confident", cJSON_IsTrue(v));
            cJSON_AddStringToObject(row, "evidence", jget_str(dg, "evidence"));
            cJSON_Delete(sj);
        }
        cJSON_AddItemToArray(table, row);
    }
    /* the table: CSV and JSON; the confusion matrix (labels x faults found) */
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "spall_result", "analyze-batch");
    cJSON_AddStringToObject(root, "manifest", manifest);
    cJSON_AddNumberToObject(root, "records", n);
    cJSON_AddNumberToObject(root, "failed", failed);
    cJSON_AddItemToObject(root, "table", table);
    char *csv = NULL;
    size_t csv_len = 0;
    FILE *mf = open_memstream(&csv, &csv_len);
    st = mf ? SPALL_OK : SPALL_ERROR(SPALL_ENOMEM, "batch table: out of memory");
    if (mf) {
        static const char *const cols[] = {"index",          "file",    "folder",
                                           "label",          "status",  "channel",
                                           "sample_rate_hz", "rpm",     "shaft_speed_estimate_rpm",
                                           "bearing",        "fault",   "confident",
                                           "verdict",        "evidence"};
        size_t nc = sizeof cols / sizeof cols[0];
        for (size_t c = 0; c < nc; c++)
            csv_field(mf, cols[c], c + 1 == nc);
        const cJSON *row;
        cJSON_ArrayForEach(row, table)
        {
            for (size_t c = 0; c < nc; c++) {
                const cJSON *v = cJSON_GetObjectItemCaseSensitive(row, cols[c]);
                char b[64] = "";
                const char *s = b;
                if (cJSON_IsString(v))
                    s = v->valuestring;
                else if (cJSON_IsBool(v))
                    s = cJSON_IsTrue(v) ? "true" : "false";
                else if (cJSON_IsNumber(v))
                    spall_units_format_double(v->valuedouble, b, sizeof b);
                else if (strcmp(cols[c], "status") == 0)
                    s = "error";
                csv_field(mf, s, c + 1 == nc);
            }
        }
        fclose(mf);
    }
    if (!st && has_label) {
        /* rows: labels in order of appearance; columns: faults found in order of appearance */
        const char *lab[256], *flt[256];
        int nl = 0, nfl = 0;
        static int cnt[256][256];
        memset(cnt, 0, sizeof cnt);
        const cJSON *row;
        cJSON_ArrayForEach(row, table)
        {
            const char *l = jget_str(row, "label"), *fv = jget_str(row, "fault");
            if (!fv[0]) fv = "error";
            int li = -1, fi = -1;
            for (int q = 0; q < nl; q++)
                if (strcmp(lab[q], l) == 0) li = q;
            for (int q = 0; q < nfl; q++)
                if (strcmp(flt[q], fv) == 0) fi = q;
            if (li < 0 && nl < 256) lab[li = nl++] = l;
            if (fi < 0 && nfl < 256) flt[fi = nfl++] = fv;
            if (li >= 0 && fi >= 0) cnt[li][fi]++;
        }
        cJSON *cm = cJSON_AddObjectToObject(root, "confusion");
        cJSON *ja = cJSON_AddArrayToObject(cm, "labels"),
              *jf = cJSON_AddArrayToObject(cm, "faults");
        cJSON *jc = cJSON_AddArrayToObject(cm, "counts");
        for (int q = 0; q < nl; q++)
            cJSON_AddItemToArray(ja, cJSON_CreateString(lab[q]));
        for (int q = 0; q < nfl; q++)
            cJSON_AddItemToArray(jf, cJSON_CreateString(flt[q]));
        char *ctext = NULL;
        size_t clen = 0;
        FILE *cf = open_memstream(&ctext, &clen);
        if (cf) {
            fputs("label \\ fault", cf);
            for (int q = 0; q < nfl; q++)
                fprintf(cf, ",%s", flt[q]);
            fputc('\n', cf);
        }
        for (int a = 0; a < nl; a++) {
            cJSON *r2 = cJSON_CreateArray();
            if (cf) csv_field(cf, lab[a], nfl == 0);
            for (int q = 0; q < nfl; q++) {
                cJSON_AddItemToArray(r2, cJSON_CreateNumber(cnt[a][q]));
                if (cf) fprintf(cf, "%d%s", cnt[a][q], q + 1 == nfl ? "\n" : ",");
            }
            cJSON_AddItemToArray(jc, r2);
        }
        if (cf) {
            fclose(cf);
            st = spall_outdir_write_file(d, "confusion.csv", ctext, clen);
            free(ctext);
        }
    }
    if (!st) st = spall_outdir_write_file(d, "batch.csv", csv, csv_len);
    char *text = st ? NULL : cJSON_Print(root);
    if (!st && !text) st = SPALL_ERROR(SPALL_ENOMEM, "batch.json: out of memory");
    if (!st) st = spall_outdir_write_file(d, "batch.json", text, strlen(text));
    free(text);
    free(csv);
    cJSON_Delete(root);
    if (!st)
        st = spall_outdir_close(d);
    else
        spall_outdir_abort(d);
    rows_free(rows, n);
    free(jobs);
    if (st) return cli_fail("analyze", st);
    if (!quiet)
        printf("spall analyze --batch: %d records, %d failed -> %s (batch.csv, batch.json%s)\n", n,
               failed, out, has_label ? ", confusion.csv" : "");
    return failed ? 1 : 0;
}
