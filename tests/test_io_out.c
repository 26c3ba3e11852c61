/* Tests of safe output: result folder, atomic files, the streaming time-series and table
 * writers (CSV + .mat), the JSON helpers. Expected values are closed forms evaluated here
 * (the samples written), exact round trips (%.17g and binary doubles are lossless), and
 * the folder contents the atomicity contract in include/spall/io.h promises. */
#include "check.h"
#include "io/io_impl.h"
#include "io_test_util.h"
#include "spall/io.h"
#include "spall/json.h"
#include "spall/record.h"

#include <math.h>
#include <stdint.h>
#include <sys/resource.h>

#define FS 50000.0 /* Hz, the lead's simulate rate */
#define PI 3.14159265358979323846

/* The signal written: x = A sin(2 pi f t), v = dx/dt, F = k x with high-entropy constants. */
static void sample(size_t i, double *t, double v[3])
{
    const double A = 2.385e-6, f = 37.3, k = 1.713e7;
    *t = (double)i / FS;
    v[0] = A * sin(2 * PI * f * *t);
    v[1] = 2 * PI * f * A * cos(2 * PI * f * *t);
    v[2] = k * v[0];
}

static const spall_column CH[3] = {{"x", "m"}, {"v", "m/s"}, {"F", "N"}};

static void test_roundtrip(void)
{
    char dir[1200], p[1400], ls[2048];
    snprintf(dir, sizeof dir, "%s/a/b/run1", io_scratch_);
    spall_outdir *d;
    CHECK_INT("outdir_create on a new nested folder", SPALL_OK, spall_outdir_create(dir, 0, &d));
    spall_table_writer *w;
    CHECK_INT("ts_writer_create csv+mat", SPALL_OK,
              spall_ts_writer_create(d, "timeseries", SPALL_OUT_CSV | SPALL_OUT_MAT, 3, CH, &w));
    /* while streaming, only hidden temporaries and the lock exist: nothing looks complete */
    int n = io_list(dir, ls, sizeof ls);
    CHECK_TRUE("while streaming, no timeseries.csv/.mat yet (5 temporaries + .spall-lock)",
               n == 6 && !strstr(ls, " timeseries.") && !strncmp(ls, ".spall-lock ", 12), ls);
    const size_t N = 1234;
    for (size_t i = 0; i < N; i++) {
        double t, v[3];
        sample(i, &t, v);
        if (spall_ts_writer_append(w, t, v) != SPALL_OK) break;
    }
    CHECK_INT("rows accepted", (long)N, (long)spall_table_writer_info(w).rows);
    CHECK_INT("commit", SPALL_OK, spall_table_writer_commit(w));
    spall_table_writer_free(w);
    n = io_list(dir, ls, sizeof ls);
    CHECK_TRUE("after commit exactly timeseries.csv and timeseries.mat (and the lock)",
               n == 3 && !strcmp(ls, ".spall-lock timeseries.csv timeseries.mat"), ls);
    CHECK_INT("two files committed", 2, (long)spall_outdir_committed(d));
    CHECK_INT("not partial", 0, spall_outdir_is_partial(d));
    /* a second writer is refused while the folder is locked, naming this process */
    spall_outdir *d2 = NULL;
    CHECK_INT("second outdir_create on a locked folder (force): SPALL_EEXIST", SPALL_EEXIST,
              spall_outdir_create(dir, 1, &d2));
    CHECK_CONTAINS("the refusal says another run writes it", spall_last_error(),
                   "is being written by another spall run");
    CHECK_INT("outdir_close", SPALL_OK, spall_outdir_close(d));
    n = io_list(dir, ls, sizeof ls);
    CHECK_TRUE("after close the lock file is gone",
               n == 2 && !strcmp(ls, "timeseries.csv timeseries.mat"), ls);

    size_t len;
    char *txt = io_slurp(io_path(p, sizeof p, "a/b/run1/timeseries.csv"), &len);
    CHECK_TRUE("CSV header is \"t [s],x [m],v [m/s],F [N]\"",
               txt && !strncmp(txt, "t [s],x [m],v [m/s],F [N]\n", 26), txt ? "" : "no file");
    free(txt);

    /* read back both formats through the public readers; values must be bit-exact */
    const char *fmts[2] = {"timeseries.csv", "timeseries.mat"};
    const char *chans[3] = {"x", "v", "F"};
    for (int f = 0; f < 2; f++) {
        for (int c = 0; c < 3; c++) {
            snprintf(p, sizeof p, "%s/%s", dir, fmts[f]);
            spall_record *r = NULL;
            spall_status s = spall_record_read(p, chans[c], &r);
            char what[128];
            snprintf(what, sizeof what, "%s channel %s: read", fmts[f], chans[c]);
            CHECK_INT(what, SPALL_OK, s);
            if (!r) {
                printf("   error: %s\n", spall_last_error());
                continue;
            }
            snprintf(what, sizeof what, "%s %s: n", fmts[f], chans[c]);
            CHECK_INT(what, (long)N, (long)r->n);
            snprintf(what, sizeof what, "%s %s: fs from t column", fmts[f], chans[c]);
            CHECK_CLOSE(what, FS, r->fs, 1e-9);
            snprintf(what, sizeof what, "%s %s: unit", fmts[f], chans[c]);
            CHECK_CONTAINS(what, r->unit, CH[c].unit);
            size_t bad = 0;
            for (size_t i = 0; i < r->n && i < N; i++) {
                double t, v[3];
                sample(i, &t, v);
                if (r->x[i] != v[c]) bad++;
            }
            snprintf(what, sizeof what, "%s %s: samples bit-exact vs closed form", fmts[f],
                     chans[c]);
            CHECK_INT(what, 0, (long)bad);
            spall_record_free(r);
        }
    }
    /* the folder as a whole is a result-folder input */
    spall_record *r = NULL;
    CHECK_INT("result folder input, channel v", SPALL_OK, spall_record_read(dir, "v", &r));
    if (r) {
        CHECK_CONTAINS("result folder kind", r->kind, "result");
        double t, v[3];
        sample(777, &t, v);
        CHECK_CLOSE("result folder v[777] = 2 pi f A cos(2 pi f t)", v[1], r->x[777], 0.0);
    }
    spall_record_free(r);
    spall_status s = spall_record_read(dir, "z", &r);
    CHECK_INT("result folder, unknown channel", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("message lists the channels", spall_last_error(), "F (1234)");

    /* an existing non-empty folder is refused without force */
    s = spall_outdir_create(dir, 0, &d);
    CHECK_INT("existing non-empty folder without force", SPALL_EEXIST, s);
    CHECK_CONTAINS("message names the folder", spall_last_error(), "run1");
    CHECK_CONTAINS("message says --force", spall_last_error(), "--force");
    /* with force, a stale summary.json goes first */
    snprintf(p, sizeof p, "%s/summary.json", dir);
    io_write(p, "{}", 2);
    CHECK_INT("existing folder with force", SPALL_OK, spall_outdir_create(dir, 1, &d));
    CHECK_TRUE("force removed the stale summary.json", !io_exists(p), p);
    spall_outdir_abort(d); /* committed nothing: the pre-existing folder stays */
    /* a folder holding only the temporaries of a killed run */
    char kdir[1300], tmpf[1400];
    snprintf(kdir, sizeof kdir, "%s/killed", io_scratch_);
    mkdir(kdir, 0777);
    snprintf(tmpf, sizeof tmpf, "%s/.timeseries.csv.tmp-Ab3xQz", kdir);
    io_write(tmpf, "t [s],x", 7);
    s = spall_outdir_create(kdir, 0, &d);
    CHECK_INT("folder with only stale temporaries, no force", SPALL_EEXIST, s);
    CHECK_CONTAINS("message says interrupted run", spall_last_error(),
                   "1 temporary of an interrupted run");
    CHECK_INT("same with force", SPALL_OK, spall_outdir_create(kdir, 1, &d));
    CHECK_TRUE("force removed the stale temporary", !io_exists(tmpf), tmpf);
    spall_outdir_abort(d);
    CHECK_TRUE("abort keeps a folder it did not create", io_exists(dir), dir);
}

static void test_abort_and_partial(void)
{
    char dir[1200], top[1200], p[1400], ls[2048];
    snprintf(top, sizeof top, "%s/new", io_scratch_);
    snprintf(dir, sizeof dir, "%s/new/run", io_scratch_);
    spall_outdir *d;
    spall_table_writer *w;
    spall_outdir_create(dir, 0, &d);
    spall_ts_writer_create(d, "timeseries", SPALL_OUT_CSV | SPALL_OUT_MAT, 3, CH, &w);
    for (size_t i = 0; i < 100; i++) {
        double t, v[3];
        sample(i, &t, v);
        spall_ts_writer_append(w, t, v);
    }
    spall_table_writer_free(w); /* failure path: never committed */
    spall_outdir_abort(d);
    CHECK_TRUE("abort before any commit removes the folders it created", !io_exists(top), top);

    /* a non-finite value stops with EDIVERGE naming channel and time, then partial commit */
    snprintf(dir, sizeof dir, "%s/div", io_scratch_);
    spall_outdir_create(dir, 0, &d);
    spall_ts_writer_create(d, "timeseries", SPALL_OUT_CSV | SPALL_OUT_MAT, 3, CH, &w);
    spall_status s = SPALL_OK;
    size_t i;
    for (i = 0; i < 100 && s == SPALL_OK; i++) {
        double t, v[3];
        sample(i, &t, v);
        if (i == 57) v[1] = NAN;
        s = spall_ts_writer_append(w, t, v);
    }
    CHECK_INT("NaN in v -> SPALL_EDIVERGE", SPALL_EDIVERGE, s);
    CHECK_CONTAINS("message names the channel", spall_last_error(), "channel v [m/s]");
    CHECK_CONTAINS("message names the time 57/50000 s", spall_last_error(), "t = 0.00114 s");
    CHECK_INT("rows before the bad one kept", 57, (long)spall_table_writer_info(w).rows);
    CHECK_INT("commit_partial", SPALL_OK, spall_table_writer_commit_partial(w));
    CHECK_INT("writer marked partial", 1, spall_table_writer_info(w).partial);
    CHECK_INT("outdir marked partial", 1, spall_outdir_is_partial(d));
    spall_table_writer_free(w);
    /* summary.json with the partial hook */
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "samples", 57);
    spall_json_add_run_state(j, d);
    CHECK_INT("summary.json written", SPALL_OK, spall_json_write(d, "summary.json", j));
    cJSON_Delete(j);
    spall_outdir_close(d);
    cJSON *back = NULL;
    snprintf(p, sizeof p, "%s/summary.json", dir);
    CHECK_INT("summary.json read back", SPALL_OK, spall_json_read(p, &back));
    CHECK_TRUE("summary.json partial = true",
               back && cJSON_IsTrue(cJSON_GetObjectItem(back, "partial")), "");
    cJSON_Delete(back);
    spall_record *r = NULL;
    snprintf(p, sizeof p, "%s/timeseries.mat", dir);
    CHECK_INT("partial .mat readable", SPALL_OK, spall_mat_read(p, "x", &r));
    CHECK_INT("partial .mat has the 57 good rows", 57, r ? (long)r->n : -1);
    spall_record_free(r);

    /* abort after commits removes the committed files too */
    snprintf(dir, sizeof dir, "%s/aborted", io_scratch_);
    spall_outdir_create(dir, 0, &d);
    spall_outdir_write_file(d, "a.txt", "abc", 3);
    spall_afile *af;
    spall_afile_open(d, "b.txt", &af);
    fputs("half", spall_afile_fp(af));
    spall_afile_abort(af); /* writers and files first, then the folder */
    spall_outdir_abort(d);
    CHECK_TRUE("abort after a commit removes files and the folder it created", !io_exists(dir),
               dir);

    /* t must increase */
    snprintf(dir, sizeof dir, "%s/tinc", io_scratch_);
    spall_outdir_create(dir, 0, &d);
    spall_ts_writer_create(d, "ts", SPALL_OUT_CSV, 3, CH, &w);
    double v[3] = {1, 2, 3};
    spall_ts_writer_append(w, 0.5, v);
    CHECK_INT("t not increasing -> EINVAL", SPALL_EINVAL, spall_ts_writer_append(w, 0.5, v));
    CHECK_INT("t = Inf -> EDIVERGE", SPALL_EDIVERGE, spall_ts_writer_append(w, INFINITY, v));
    spall_table_writer_free(w);
    spall_outdir_abort(d);
    (void)ls;
}

static void test_errors(void)
{
    char dir[1200];
    spall_outdir *d;
    spall_status s = spall_outdir_create("/proc/spall-no/such", 0, &d);
    CHECK_INT("uncreatable folder -> EIO", SPALL_EIO, s);
    CHECK_CONTAINS("message names the path", spall_last_error(), "/proc/spall-no/such");
    CHECK_CONTAINS("message has the errno text", spall_last_error(), "No such file or directory");
    s = spall_outdir_create("/dev/null/out", 0, &d);
    CHECK_INT("a file in the path -> EIO", SPALL_EIO, s);
    CHECK_CONTAINS("message says not a folder", spall_last_error(), "not a folder");

    snprintf(dir, sizeof dir, "%s/names", io_scratch_);
    spall_outdir_create(dir, 0, &d);
    spall_table_writer *w;
    spall_column bad1[2] = {{"x", "m"}, {"2x", "m"}};
    CHECK_INT("column name not a MATLAB identifier", SPALL_EINVAL,
              spall_ts_writer_create(d, "ts", SPALL_OUT_CSV, 2, bad1, &w));
    CHECK_CONTAINS("message quotes it", spall_last_error(), "\"2x\"");
    spall_column bad2[2] = {{"x", "m"}, {"x", "N"}};
    CHECK_INT("duplicate name", SPALL_EINVAL,
              spall_ts_writer_create(d, "ts", SPALL_OUT_CSV, 2, bad2, &w));
    spall_column bad3[1] = {{"t", "s"}};
    CHECK_INT("channel named t", SPALL_EINVAL,
              spall_ts_writer_create(d, "ts", SPALL_OUT_CSV, 1, bad3, &w));
    spall_column bad4[1] = {{"x", "m,s"}};
    CHECK_INT("unit with a comma", SPALL_EINVAL,
              spall_ts_writer_create(d, "ts", SPALL_OUT_CSV, 1, bad4, &w));
    CHECK_INT("no format", SPALL_EINVAL, spall_ts_writer_create(d, "ts", 0, 1, CH, &w));
    CHECK_INT("file name with a slash", SPALL_EINVAL, spall_outdir_write_file(d, "a/b", "x", 1));

    /* JSON refuses NaN and names the key */
    cJSON *j = cJSON_CreateObject();
    cJSON *rms = cJSON_AddObjectToObject(j, "rms");
    cJSON_AddNumberToObject(rms, "x", 1.25e-6);
    cJSON_AddNumberToObject(rms, "y", NAN);
    s = spall_json_write(d, "summary.json", j);
    CHECK_INT("JSON with NaN -> ERANGE", SPALL_ERANGE, s);
    CHECK_CONTAINS("message names the key path", spall_last_error(), "\"rms.y\"");
    cJSON_Delete(j);
    char p[1400];
    snprintf(p, sizeof p, "%s/summary.json", dir);
    CHECK_TRUE("no summary.json written", !io_exists(p), p);
    j = cJSON_CreateObject();
    cJSON *arr = cJSON_AddArrayToObject(j, "poincare");
    cJSON_AddItemToArray(arr, cJSON_CreateNumber(0.1));
    cJSON_AddItemToArray(arr, cJSON_CreateNumber(-INFINITY));
    s = spall_json_check_finite(j, "summary");
    CHECK_CONTAINS("array index in the key path", spall_last_error(), "\"poincare[1]\"");
    cJSON_Delete(j);
    /* a value that must round-trip exactly */
    j = cJSON_CreateObject();
    cJSON *b = cJSON_AddObjectToObject(j, "bearing");
    const double bpfo = 107.36571234567891;
    cJSON_AddNumberToObject(b, "BPFO", bpfo);
    CHECK_INT("JSON write", SPALL_OK, spall_json_write(d, "summary.json", j));
    cJSON_Delete(j);
    cJSON *back;
    double got = 0;
    spall_json_read(p, &back);
    CHECK_INT("get_number bearing.BPFO", SPALL_OK,
              spall_json_get_number(back, "bearing.BPFO", &got));
    CHECK_CLOSE("BPFO round trip (cJSON prints 17 digits when 15 do not round-trip)", bpfo, got,
                0.0);
    CHECK_INT("missing key", SPALL_ENOTFOUND, spall_json_get_number(back, "bearing.BPFI", &got));
    cJSON_Delete(back);
    CHECK_INT("invalid JSON", SPALL_EPARSE,
              spall_json_read_buf("{\n \"a\": 1,\n \"b\": }", 18, "s.json", &back));
    CHECK_CONTAINS("line:column of the error", spall_last_error(), "s.json:3:");
    spall_outdir_abort(d);
}

/* Table writer (spectrum) and MAT 7.3, read back. */
static void test_table(void)
{
    char dir[1200], p[1400];
    snprintf(dir, sizeof dir, "%s/table", io_scratch_);
    spall_outdir *d;
    spall_outdir_create(dir, 0, &d);
    enum { NR = 513 };
    static double f[NR], A[NR];
    for (int i = 0; i < NR; i++) {
        f[i] = i * 48000.0 / 1024.0;
        A[i] = 1.0 / (1.0 + f[i] * 0.0137);
    }
    spall_column cols[2] = {{"f", "Hz"}, {"A", "g"}};
    const double *data[2] = {f, A};
    CHECK_INT("table_write spectrum", SPALL_OK,
              spall_table_write(d, "spectrum", SPALL_OUT_CSV | SPALL_OUT_MAT73, 2, cols, NR, data));
    spall_record *r = NULL;
    snprintf(p, sizeof p, "%s/spectrum.csv", dir);
    CHECK_INT("spectrum.csv read A", SPALL_OK, spall_csv_read(p, "A", &r));
    CHECK_CLOSE("spectrum.csv A[300] = 1/(1 + 0.0137 f)", A[300], r ? r->x[300] : NAN, 0.0);
    spall_record_free(r);
    snprintf(p, sizeof p, "%s/spectrum.mat", dir);
    CHECK_INT("spectrum.mat (v7.3) read A", SPALL_OK, spall_mat_read(p, "A", &r));
    if (!r) printf("   error: %s\n", spall_last_error());
    CHECK_CLOSE("spectrum.mat A[511]", A[511], r ? r->x[511] : NAN, 0.0);
    CHECK_CONTAINS("spectrum.mat unit of A", r ? r->unit : "", "g");
    spall_record_free(r);
    A[100] = NAN;
    spall_status s = spall_table_write(d, "bad", SPALL_OUT_CSV, 2, cols, NR, data);
    CHECK_INT("NaN in a table -> ERANGE", SPALL_ERANGE, s);
    CHECK_CONTAINS("message names column and row", spall_last_error(), "column A = nan at row 101");
    snprintf(p, sizeof p, "%s/bad.csv", dir);
    CHECK_TRUE("no bad.csv left", !io_exists(p), p);
    spall_outdir_close(d);
}

/* A column longer than one block (2^20 rows) goes to MAT 7.3 straight through HDF5
 * (contiguous datasets, matio adds the units): read back whole by spall's reader (matio),
 * values bit for bit, length and unit. */
static void test_long_mat73(void)
{
    char dir[1200], p[1400];
    snprintf(dir, sizeof dir, "%s/long", io_scratch_);
    spall_outdir *d;
    spall_outdir_create(dir, 0, &d);
    enum { NR = (1 << 20) + 12345 };
    double *t = malloc(NR * sizeof *t), *x = malloc(NR * sizeof *x);
    if (!t || !x) {
        CHECK_TRUE("long MAT 7.3: memory", 0, "");
        free(t);
        free(x);
        spall_outdir_abort(d);
        return;
    }
    for (size_t i = 0; i < NR; i++) {
        t[i] = (double)i / 50000.0;
        x[i] = sin(0.001 * (double)i) * 1e-5 + (double)i * 1e-12;
    }
    spall_column cols[2] = {{"t", "s"}, {"x", "m"}};
    const double *data[2] = {t, x};
    CHECK_INT("table_write, 2^20 + 12345 rows (v5 asked: written as 7.3)", SPALL_OK,
              spall_table_write(d, "long", SPALL_OUT_MAT, 2, cols, NR, data));
    spall_record *r = NULL;
    snprintf(p, sizeof p, "%s/long.mat", dir);
    CHECK_INT("long.mat read x", SPALL_OK, spall_mat_read(p, "x", &r));
    if (!r) printf("   error: %s\n", spall_last_error());
    CHECK_INT("long.mat: rows", NR, r ? (long)r->n : -1);
    int same = r && r->n == NR;
    for (size_t i = 0; same && i < NR; i++) same = r->x[i] == x[i];
    CHECK_TRUE("long.mat: every sample read back bit for bit", same, "");
    CHECK_CONTAINS("long.mat: unit of x", r ? r->unit : "", "m");
    spall_record_free(r);
    FILE *f = fopen(p, "rb");
    char hdr[20] = {0};
    if (f) {
        if (fread(hdr, 1, 19, f) != 19) hdr[0] = 0;
        fclose(f);
    }
    CHECK_CONTAINS("long.mat: MAT 7.3 header text", hdr, "MATLAB 7.3 MAT-file");
    free(t);
    free(x);
    spall_outdir_close(d);
}

/* Memory stays bounded: 12 channels x 400k samples to .mat would hold 38 MB if buffered;
 * the spooled writer's peak is one column (3.2 MB) plus stdio buffers. */
static void test_bounded_memory(void)
{
    char dir[1200];
    snprintf(dir, sizeof dir, "%s/big", io_scratch_);
    spall_outdir *d;
    spall_outdir_create(dir, 0, &d);
    spall_column ch[12];
    char names[12][8];
    for (int j = 0; j < 12; j++) {
        snprintf(names[j], sizeof names[j], "c%d", j);
        ch[j].name = names[j];
        ch[j].unit = "m";
    }
    struct rusage ru0, ru1;
    getrusage(RUSAGE_SELF, &ru0);
    spall_table_writer *w;
    spall_ts_writer_create(d, "timeseries", SPALL_OUT_MAT, 12, ch, &w);
    const size_t N = 400000;
    double v[12];
    for (size_t i = 0; i < N; i++) {
        for (int j = 0; j < 12; j++)
            v[j] = (double)(i + 1) * (j + 1.5);
        if (spall_ts_writer_append(w, (double)i / FS, v) != SPALL_OK) break;
    }
    CHECK_INT("commit 12 x 400k", SPALL_OK, spall_table_writer_commit(w));
    spall_table_writer_free(w);
    getrusage(RUSAGE_SELF, &ru1);
    double grow_mb = (ru1.ru_maxrss - ru0.ru_maxrss) / 1024.0;
    printf("   peak RSS growth %.1f MB (all channels in RAM would be %.1f MB)\n", grow_mb,
           12.0 * N * 8 / 1e6);
    CHECK_TRUE("peak RSS growth under 1/3 of holding every channel",
               grow_mb < 12.0 * N * 8 / 1e6 / 1.048576 / 3, "");
    spall_record *r = NULL;
    char p[1400];
    snprintf(p, sizeof p, "%s/timeseries.mat", dir);
    spall_mat_read(p, "c7", &r);
    CHECK_CLOSE("c7[399999] = 400000 * 8.5", 400000 * 8.5, r ? r->x[N - 1] : NAN, 0.0);
    spall_record_free(r);
    spall_outdir_close(d);
}

/* The one temporary-file convention (src/io/outdir.c): the temporary of DIR/NAME is the
 * hidden DIR/.NAME.tmp-XXXXXX (13 + strlen(NAME) characters), recognised by
 * spall_temp_is/spall_temp_exists; spall_temp_publish renames it onto NAME (contents
 * kept) or, after a failed write, removes it; nothing else is left in DIR. */
static void test_temporaries(void)
{
    char dir[1300], fin[1400], buf[1500];
    snprintf(dir, sizeof dir, "%s/temps", io_scratch_);
    mkdir(dir, 0777);
    snprintf(fin, sizeof fin, "%s/fig.png", dir);
    char *tmp = NULL;
    CHECK_INT("spall_temp_create", SPALL_OK, spall_temp_create(fin, &tmp));
    const char *leaf = tmp ? strrchr(tmp, '/') + 1 : "";
    snprintf(buf, sizeof buf, "%s (in %s)", leaf, dir);
    CHECK_TRUE("the temporary is .fig.png.tmp-XXXXXX in the same folder",
               tmp && !strncmp(tmp, dir, strlen(dir)) && tmp[strlen(dir)] == '/' &&
                   !strncmp(leaf, ".fig.png.tmp-", 13) && strlen(leaf) == 19,
               buf);
    CHECK_TRUE("spall_temp_is recognises it", spall_temp_is(leaf), leaf);
    CHECK_TRUE("spall_temp_exists(dir, fig.png)", spall_temp_exists(dir, "fig.png"), dir);
    CHECK_TRUE("no temporary of fig.svg", !spall_temp_exists(dir, "fig.svg"), dir);
    CHECK_TRUE("spall_temp_is: a plain name is not one", !spall_temp_is("fig.png"), "fig.png");
    CHECK_TRUE("spall_temp_is: the lock file is not one", !spall_temp_is(".spall-lock"),
               ".spall-lock");
    io_write(tmp, "PNG", 3); /* written by name, as PLplot does */
    CHECK_INT("spall_temp_publish (ok)", SPALL_OK, spall_temp_publish(tmp, fin, SPALL_OK));
    size_t len = 0;
    char *got = io_slurp(fin, &len);
    CHECK_TRUE("published under its name with its contents", got && len == 3 && !memcmp(got, "PNG", 3),
               fin);
    free(got);
    /* a failed drawing: the temporary goes, the old file stays */
    CHECK_INT("spall_temp_create (second)", SPALL_OK, spall_temp_create(fin, &tmp));
    CHECK_INT("spall_temp_publish after a failure returns the failure", SPALL_ESYS,
              spall_temp_publish(tmp, fin, SPALL_ESYS));
    /* an atomic buffer write */
    snprintf(fin, sizeof fin, "%s/report.html", dir);
    CHECK_INT("spall_file_write_atomic", SPALL_OK, spall_file_write_atomic(fin, "<html>", 6));
    int n = io_list(dir, buf, sizeof buf);
    CHECK_TRUE("the folder holds fig.png and report.html, no temporary",
               n == 2 && !strcmp(buf, "fig.png report.html"), buf);
    /* --force's removal: results and temporaries go, other files stay */
    snprintf(fin, sizeof fin, "%s/notes.txt", dir);
    io_write(fin, "x", 1);
    snprintf(fin, sizeof fin, "%s/.bifurcation_xp.svg.tmp-Ab12Cd", dir);
    io_write(fin, "x", 1);
    spall_dir_remove_results(dir);
    n = io_list(dir, buf, sizeof buf);
    CHECK_TRUE("spall_dir_remove_results leaves only notes.txt", n == 1 && !strcmp(buf, "notes.txt"),
               buf);
}

/* CSV numbers: the shortest of %.15g, %.16g, %.17g that reads back (spall_fmt_double)
 * equals printf's text byte for byte, on chosen values and 10^6 random doubles (random
 * bit patterns and log-uniform magnitudes, so that some 10^4 of them take the exact
 * near-tie rounding), and every text reads back exactly. */
static void test_number_text(void)
{
    static const struct {
        double v;
        const char *text;
    } known[] = {{0.1, "0.1"},
                 {1.0 / 3.0, "0.3333333333333333"},
                 {0.3, "0.3"},
                 {1e-5, "1e-05"},
                 {-0.0, "-0"},
                 {0.0, "0"},
                 {100.0, "100"},
                 {1e16, "1e+16"},
                 {123456789012345.0, "123456789012345"},
                 {1234567890123456.0, "1234567890123456"},
                 {1234567890123455.0, "1234567890123455"}, /* a decimal tie at 15 digits */
                 {9.31322574615478515625e-10, "9.313225746154785e-10"}, /* 2^-30 */
                 {0.1 + 0.2, "0.30000000000000004"},
                 {12000.0 / 120960.0, "0.0992063492063492"},
                 {5e-324, "4.94065645841247e-324"},
                 {1.7976931348623157e308, "1.7976931348623157e+308"}};
    char buf[SPALL_FMT_DOUBLE_MAX];
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++) {
        spall_fmt_double(buf, known[i].v);
        char what[96];
        snprintf(what, sizeof what, "text of %.17g is \"%s\"", known[i].v, known[i].text);
        CHECK_TRUE(what, strcmp(buf, known[i].text) == 0, buf);
    }
    uint64_t s = 0x9e3779b97f4a7c15ull;
    long differ = 0, unread = 0, n = 0;
    char ref[SPALL_FMT_DOUBLE_MAX], first[160] = "";
    for (int i = 0; i < 1000000; i++) {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        double v;
        if (i % 2) {
            memcpy(&v, &s, sizeof v);
            if (!isfinite(v)) continue;
        } else { /* magnitudes 1e-30 .. 1e50, 53 random bits */
            double u = (double)(s >> 11) / 9007199254740992.0;
            v = pow(10.0, -30.0 + 80.0 * u) * (1.0 + (double)((s * 2654435761u) >> 12) / 4503599627370496.0);
            if (s & 1) v = -v;
        }
        n++;
        spall_fmt_double(buf, v);
        spall_fmt_double_printf(ref, v);
        if (strcmp(buf, ref) != 0 && differ++ == 0)
            snprintf(first, sizeof first, "first: %.17g as \"%s\", printf \"%s\"", v, buf, ref);
        if (strtod(buf, NULL) != v) unread++;
    }
    printf("   %ld random doubles\n", n);
    CHECK_TRUE("random doubles: text equals printf's shortest round-trip text", differ == 0, first);
    CHECK_INT("random doubles: texts that do not read back", 0, unread);
}

int main(void)
{
    io_scratch("out");
    test_roundtrip();
    test_abort_and_partial();
    test_errors();
    test_table();
    test_long_mat73();
    test_bounded_memory();
    test_temporaries();
    test_number_text();
    io_rm_rf(io_scratch_);
    return check_summary();
}
