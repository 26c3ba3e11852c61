/* Tests of the signal readers: CSV, WAV (libsndfile), MATLAB .mat (matio) and the
 * dispatcher, on the real CWRU records (lengths and speeds from
 * shared/data/cwru/README.md) and on files made here with known samples, plus every
 * error path the readers promise: truncated, empty, wrong type, missing channel, junk. */
#include "check.h"
#include "io_test_util.h"
#include "spall/record.h"

#include <math.h>
#include <matio.h>
#include <sndfile.h>
#include <stdint.h>

static const char *shared_dir(void)
{
    const char *e = getenv("SPALL_SHARED_DIR");
    static char buf[1024];
    if (e && e[0]) return e;
    snprintf(buf, sizeof buf, "%s/../shared", SPALL_SOURCE_DIR);
    return buf;
}

/* ---------------------------------------------------------------- CWRU */

static void test_cwru(void)
{
    static const struct {
        const char *file, *de, *other;
        long n;
        double rpm;
    } rec[] = {
        /* shared/data/cwru/README.md: lengths and X<nnn>RPM */
        {"CWRU_97_normal_0HP.mat", "X097_DE_time", "X097_FE_time", 243938, 1796},
        {"CWRU_105_IR007_0HP.mat", "X105_DE_time", "X105_BA_time", 121265, 1797},
        {"CWRU_118_B007_0HP.mat", "X118_DE_time", "X118_FE_time", 122571, 1796},
        {"CWRU_130_OR007at6_0HP.mat", "X130_DE_time", "X130_BA_time", 121991, 1796},
    };
    char p[2048];
    snprintf(p, sizeof p, "%s/data/cwru/%s", shared_dir(), rec[1].file);
    if (!io_exists(p)) {
        CHECK_SKIP("CWRU records", "shared/data/cwru not present (set SPALL_SHARED_DIR)");
        return;
    }
    for (size_t k = 0; k < 4; k++) {
        char what[256];
        snprintf(p, sizeof p, "%s/data/cwru/%s", shared_dir(), rec[k].file);
        spall_record *r = NULL;
        spall_status s = spall_record_read(p, NULL, &r);
        snprintf(what, sizeof what, "%s: default channel read", rec[k].file);
        CHECK_INT(what, SPALL_OK, s);
        if (!r) {
            printf("   error: %s\n", spall_last_error());
            continue;
        }
        snprintf(what, sizeof what, "%s: default channel is the drive end", rec[k].file);
        CHECK_CONTAINS(what, r->channel, rec[k].de);
        snprintf(what, sizeof what, "%s: %s length", rec[k].file, rec[k].de);
        CHECK_INT(what, rec[k].n, (long)r->n);
        snprintf(what, sizeof what, "%s: rpm from X%03dRPM", rec[k].file, 0);
        CHECK_CLOSE(what, rec[k].rpm, r->rpm, 0.0);
        snprintf(what, sizeof what, "%s: fs not stored in CWRU files", rec[k].file);
        CHECK_CLOSE_ABS(what, 0.0, r->fs, 0.0);
        /* acceleration in g: a drive-end accelerometer reads well under 100 g */
        double mx = 0;
        for (size_t i = 0; i < r->n; i++)
            mx = fmax(mx, fabs(r->x[i]));
        snprintf(what, sizeof what, "%s: 0 < max |a| < 100 g", rec[k].file);
        CHECK_TRUE(what, mx > 0 && mx < 100, "");
        spall_record_free(r);
        s = spall_mat_read(p, rec[k].other, &r);
        snprintf(what, sizeof what, "%s: %s by name, same length", rec[k].file, rec[k].other);
        CHECK_INT(what, rec[k].n, r ? (long)r->n : -1);
        spall_record_free(r);
    }
    snprintf(p, sizeof p, "%s/data/cwru/%s", shared_dir(), rec[1].file);
    double rpm = 0;
    CHECK_INT("read_scalar X105RPM", SPALL_OK, spall_mat_read_scalar(p, "X105RPM", &rpm));
    CHECK_CLOSE("X105RPM = 1797 (README)", 1797.0, rpm, 0.0);
    CHECK_INT("read_scalar of a vector", SPALL_EFORMAT,
              spall_mat_read_scalar(p, "X105_DE_time", &rpm));
    spall_record *r = NULL;
    spall_status s = spall_mat_read(p, "X105_XX_time", &r);
    CHECK_INT("wrong variable name -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("message lists the candidates", spall_last_error(), "X105_DE_time (121265)");
    CHECK_CONTAINS("message lists the BA channel", spall_last_error(), "X105_BA_time");
    s = spall_mat_read(p, "X105RPM", &r);
    CHECK_INT("a scalar is not a signal", SPALL_EFORMAT, s);
    s = spall_mat_read(p, "X105_DE_time.gs", &r);
    CHECK_INT("field of a non-struct", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("message says not a struct", spall_last_error(), "not a struct");

    /* truncations: at 100000 bytes (inside the first variable) and at 300 bytes */
    size_t len;
    char *whole = io_slurp(p, &len);
    const size_t cuts[3] = {100000, 300, len - 1};
    for (int i = 0; i < 3 && whole; i++) {
        char t[1400], what[128];
        io_path(t, sizeof t, "trunc.mat");
        io_write(t, whole, cuts[i]);
        s = spall_mat_read(t, "X105_DE_time", &r);
        snprintf(what, sizeof what, "truncated to %zu bytes -> EFORMAT", cuts[i]);
        CHECK_INT(what, SPALL_EFORMAT, s);
        CHECK_CONTAINS("message says truncated", spall_last_error(), "truncated");
        spall_record_free(r);
        r = NULL;
        /* the same bytes through the in-memory entry (the fuzzer's path) */
        s = spall_mat_read_buf(whole, cuts[i], "trunc-buf", NULL, &r);
        CHECK_INT("truncated buffer -> EFORMAT", SPALL_EFORMAT, s);
        CHECK_CONTAINS("buffer error named by the caller's name", spall_last_error(),
                       "trunc-buf: truncated");
        spall_record_free(r);
        r = NULL;
    }
    /* in-memory read of the whole file equals the file read */
    if (whole) {
        s = spall_mat_read_buf(whole, len, "cwru-buf", "X105_FE_time", &r);
        CHECK_INT("whole file from memory", 121265, r ? (long)r->n : -1);
        spall_record_free(r);
    }
    free(whole);
}

/* ---------------------------------------------------------------- MAT made here */

static void write_mfpt_like(const char *path)
{
    /* MFPT layout: struct bearing with gs (signal), sr (Hz), rate (shaft Hz), load */
    mat_t *m = Mat_CreateVer(path, NULL, MAT_FT_MAT5);
    size_t d11[2] = {1, 1};
    const char *fields[] = {"gs", "sr", "rate", "load", NULL};
    matvar_t *st = Mat_VarCreateStruct2("bearing", 2, d11, fields);
    static float gs[300];
    for (int i = 0; i < 300; i++)
        gs[i] = (float)(0.25 * i - 13.7);
    size_t dg[2] = {300, 1};
    double sr = 48828, rate = 25, load = 270;
    Mat_VarSetStructFieldByName(st, "gs", 0,
                                Mat_VarCreate(NULL, MAT_C_SINGLE, MAT_T_SINGLE, 2, dg, gs, 0));
    Mat_VarSetStructFieldByName(st, "sr", 0,
                                Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d11, &sr, 0));
    Mat_VarSetStructFieldByName(st, "rate", 0,
                                Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d11, &rate, 0));
    Mat_VarSetStructFieldByName(st, "load", 0,
                                Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d11, &load, 0));
    Mat_VarWrite(m, st, MAT_COMPRESSION_ZLIB);
    Mat_VarFree(st);
    /* an int16 row vector, a matrix, a char array, a complex vector */
    static int16_t iv[50];
    for (int i = 0; i < 50; i++)
        iv[i] = (int16_t)(i * 611 - 15000);
    size_t dr[2] = {1, 50};
    matvar_t *v = Mat_VarCreate("counts", MAT_C_INT16, MAT_T_INT16, 2, dr, iv, 0);
    Mat_VarWrite(m, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    static double mtx[12];
    size_t dm[2] = {4, 3};
    v = Mat_VarCreate("M", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dm, mtx, 0);
    Mat_VarWrite(m, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    size_t dc[2] = {1, 5};
    v = Mat_VarCreate("label", MAT_C_CHAR, MAT_T_UINT8, 2, dc, "hello", 0);
    Mat_VarWrite(m, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    Mat_Close(m);
}

static void test_mat_made(void)
{
    char p[1400];
    io_path(p, sizeof p, "mfpt.mat");
    write_mfpt_like(p);
    spall_record *r = NULL;
    spall_status s = spall_record_read(p, "bearing.gs", &r);
    CHECK_INT("bearing.gs read", SPALL_OK, s);
    if (r) {
        CHECK_INT("bearing.gs length", 300, (long)r->n);
        CHECK_CLOSE("fs from bearing.sr", 48828.0, r->fs, 0.0);
        CHECK_CLOSE("rpm from bearing.rate (25 Hz x 60)", 1500.0, r->rpm, 0.0);
        CHECK_CLOSE("single -> double: gs[123] = 0.25*123 - 13.7 (as float)",
                    (double)(float)(0.25 * 123 - 13.7), r->x[123], 0.0);
    }
    spall_record_free(r);
    s = spall_mat_read(p, NULL, &r);
    CHECK_INT("no channel, two vectors (bearing.gs, counts) -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("candidates include the struct field", spall_last_error(), "bearing.gs (300)");
    CHECK_CONTAINS("candidates include counts", spall_last_error(), "counts (50)");
    s = spall_mat_read(p, "bearing.xx", &r);
    CHECK_INT("missing struct field -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("message lists the fields", spall_last_error(), "gs, sr, rate, load");
    s = spall_mat_read(p, "counts", &r);
    CHECK_INT("int16 row vector", SPALL_OK, s);
    CHECK_CLOSE("int16 -> double: counts[49] = 49*611 - 15000", 49.0 * 611 - 15000,
                r ? r->x[49] : NAN, 0.0);
    spall_record_free(r);
    r = NULL;
    s = spall_mat_read(p, "M", &r);
    CHECK_INT("a 4x3 matrix -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("message gives the size", spall_last_error(), "4x3 matrix");
    s = spall_mat_read(p, "label", &r);
    CHECK_INT("a char array -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("message names the class", spall_last_error(), "char");

    /* wrong type: text, empty, random bytes, a CSV named .mat */
    io_path(p, sizeof p, "text.mat");
    io_write(p, "t,x\n0,1\n", 8);
    s = spall_mat_read(p, NULL, &r);
    CHECK_INT("text file named .mat -> EFORMAT", SPALL_EFORMAT, s);
    io_path(p, sizeof p, "empty.mat");
    io_write(p, "", 0);
    s = spall_record_read(p, NULL, &r);
    CHECK_INT("empty .mat -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("message says empty", spall_last_error(), "empty");
    s = spall_record_read("/nonexistent/x.mat", NULL, &r);
    CHECK_INT("missing file -> EIO", SPALL_EIO, s);
    CHECK_CONTAINS("message has the errno text", spall_last_error(), "No such file");
}

/* ---------------------------------------------------------------- WAV */

static void test_wav(void)
{
    char p[1400];
    io_path(p, sizeof p, "two.wav");
    SF_INFO info = {0};
    info.samplerate = 12000;
    info.channels = 2;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE *sf = sf_open(p, SFM_WRITE, &info);
    enum { NF = 5000 };
    static short frames[2 * NF];
    for (int i = 0; i < NF; i++) {
        frames[2 * i] = (short)((i * 37) % 20001 - 10000);
        frames[2 * i + 1] = (short)(-(i * 53) % 30001 + 15000);
    }
    sf_writef_short(sf, frames, NF);
    sf_close(sf);
    spall_record *r = NULL;
    spall_status s = spall_record_read(p, "2", &r);
    CHECK_INT("wav channel 2", SPALL_OK, s);
    if (r) {
        CHECK_INT("wav frames", NF, (long)r->n);
        CHECK_CLOSE("fs from the file", 12000.0, r->fs, 0.0);
        /* libsndfile normalises 16-bit PCM by 1/32768 */
        CHECK_CLOSE("sample 4321 of channel 2 = int / 32768", frames[2 * 4321 + 1] / 32768.0,
                    r->x[4321], 0.0);
    }
    spall_record_free(r);
    s = spall_wav_read(p, NULL, &r);
    CHECK_INT("stereo, no channel -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("message gives the range", spall_last_error(), "1..2");
    s = spall_wav_read(p, "3", &r);
    CHECK_INT("channel 3 of 2 -> ENOTFOUND", SPALL_ENOTFOUND, s);
    size_t len;
    char *whole = io_slurp(p, &len);
    s = spall_wav_read_buf(whole, len, "two-buf", "1", &r);
    CHECK_INT("from memory", SPALL_OK, s);
    CHECK_CLOSE("memory sample 17 = int / 32768", frames[34] / 32768.0, r ? r->x[17] : NAN, 0.0);
    spall_record_free(r);
    r = NULL;
    /* truncated: half the data chunk gone */
    io_path(p, sizeof p, "trunc.wav");
    io_write(p, whole, len / 2);
    s = spall_wav_read(p, "1", &r);
    CHECK_INT("truncated WAV -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("message says truncated", spall_last_error(), "truncated");
    io_write(p, whole, 30); /* inside the header */
    s = spall_record_read(p, "1", &r);
    CHECK_INT("WAV cut inside the header -> EFORMAT", SPALL_EFORMAT, s);
    free(whole);
    io_path(p, sizeof p, "junk.wav");
    io_write(p, "RIFFjunkjunkjunk", 16);
    s = spall_record_read(p, "1", &r);
    CHECK_INT("junk named .wav -> EFORMAT", SPALL_EFORMAT, s);
}

/* ---------------------------------------------------------------- CSV */

static void test_csv(void)
{
    spall_record *r = NULL;
    spall_status s;
    /* semicolon, decimal comma, comments, header with units, time in ms */
    const char *a = "\xEF\xBB\xBF# exported by a logger\r\n"
                    "time [ms];acc [g];temp [C]\r\n"
                    "% another comment\r\n"
                    "0,000;0,125;21,5\r\n"
                    "0,250;-0,375;21,5\r\n"
                    "\r\n"
                    "0,500;1,625;21,6\r\n";
    s = spall_csv_read_buf(a, strlen(a), "a.csv", "acc", &r);
    CHECK_INT("semicolon + decimal comma", SPALL_OK, s);
    if (r) {
        CHECK_INT("3 rows", 3, (long)r->n);
        CHECK_CLOSE("acc[2] = 1.625", 1.625, r->x[2], 0.0);
        CHECK_CLOSE("fs = 1 / 0.25 ms", 4000.0, r->fs, 1e-12);
        CHECK_CONTAINS("unit from the header", r->unit, "g");
    }
    spall_record_free(r);
    r = NULL;
    /* whitespace-delimited, no header, by 1-based column number */
    const char *b = "  1.5   2.5e-3  7\n 2.5 -3.25e-3 8\n\t3.5\t4.0e-3\t9\n";
    s = spall_csv_read_buf(b, strlen(b), "b.txt", "2", &r);
    CHECK_INT("blank-separated, column 2", SPALL_OK, s);
    CHECK_CLOSE("b col 2 row 2 = -3.25e-3", -3.25e-3, r ? r->x[1] : NAN, 0.0);
    CHECK_CLOSE_ABS("no time column: fs unknown", 0.0, r ? r->fs : NAN, 0.0);
    spall_record_free(r);
    r = NULL;
    /* tab-delimited with a quoted header, case-insensitive name */
    const char *c = "\"t\"\t\"Accel X\"\n0\t1\n0.001\t2\n0.002\t3\n";
    s = spall_csv_read_buf(c, strlen(c), "c.tsv", "accel x", &r);
    CHECK_INT("tab + quoted header, case-insensitive", SPALL_OK, s);
    CHECK_CLOSE("fs = 1 kHz", 1000.0, r ? r->fs : NAN, 1e-12);
    spall_record_free(r);
    r = NULL;
    /* one data column besides t: the default */
    const char *d = "t [s],x [m]\n0,1e-6\n2e-5,2e-6\n4e-5,3e-6\n";
    s = spall_csv_read_buf(d, strlen(d), "d.csv", NULL, &r);
    CHECK_INT("spall header, default channel", SPALL_OK, s);
    CHECK_CONTAINS("default is x", r ? r->channel : "", "x");
    CHECK_CLOSE("fs = 50 kHz", 50000.0, r ? r->fs : NAN, 1e-12);
    spall_record_free(r);
    r = NULL;
    s = spall_csv_read_buf(d, strlen(d), "d.csv", "x [m]", &r);
    CHECK_INT("channel given as the header text \"x [m]\"", SPALL_OK, s);
    spall_record_free(r);
    r = NULL;
    /* trailing delimiter tolerated */
    const char *e = "x,y,\n1,2,\n3,4,\n";
    s = spall_csv_read_buf(e, strlen(e), "e.csv", "y", &r);
    CHECK_INT("trailing comma", SPALL_OK, s);
    CHECK_CLOSE("e y[1] = 4", 4.0, r ? r->x[1] : NAN, 0.0);
    spall_record_free(r);
    r = NULL;

    /* errors, each with file:line */
    const char *j1 = "t,x\n0,1\n1,2\n2,abc\n3,4\n";
    s = spall_csv_read_buf(j1, strlen(j1), "junk.csv", "x", &r);
    CHECK_INT("non-numeric cell -> EPARSE", SPALL_EPARSE, s);
    CHECK_CONTAINS("junk.csv:4 and the cell", spall_last_error(),
                   "junk.csv:4: column 2 (\"x\"): \"abc\"");
    const char *j2 = "a,b,c\n1,2,3\n4,5\n";
    s = spall_csv_read_buf(j2, strlen(j2), "ragged.csv", "b", &r);
    CHECK_INT("ragged row -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("ragged.csv:3", spall_last_error(), "ragged.csv:3: 2 cells");
    s = spall_csv_read_buf(j2, strlen(j2), "miss.csv", "q", &r);
    CHECK_INT("missing column -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("lists the columns", spall_last_error(), "1:\"a\", 2:\"b\", 3:\"c\"");
    s = spall_csv_read_buf(j2, strlen(j2), "miss.csv", "7", &r);
    CHECK_INT("column 7 of 3 -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("gives the range", spall_last_error(), "(1..3)");
    s = spall_csv_read_buf(j2, strlen(j2), "many.csv", NULL, &r);
    CHECK_INT("3 columns, no channel -> ENOTFOUND", SPALL_ENOTFOUND, s);
    s = spall_csv_read_buf("", 0, "empty.csv", NULL, &r);
    CHECK_INT("empty -> EFORMAT", SPALL_EFORMAT, s);
    s = spall_csv_read_buf("# only\n\n", 8, "c.csv", NULL, &r);
    CHECK_INT("comments only -> EFORMAT", SPALL_EFORMAT, s);
    s = spall_csv_read_buf("x\n", 2, "h.csv", NULL, &r);
    CHECK_INT("header only -> EFORMAT", SPALL_EFORMAT, s);
    const char bin[] = "x\n1\n\x7f"
                       "ELF\0\0\x01";
    s = spall_csv_read_buf(bin, sizeof bin, "bin.csv", NULL, &r);
    CHECK_INT("binary junk -> EFORMAT", SPALL_EFORMAT, s);
    CHECK_CONTAINS("bin.csv:3 NUL byte", spall_last_error(), "bin.csv:3: binary data");
    const char *nanv = "x\n1\nnan\n";
    s = spall_csv_read_buf(nanv, strlen(nanv), "nan.csv", NULL, &r);
    CHECK_INT("nan cell -> EPARSE", SPALL_EPARSE, s);
    const char *tb = "t,x\n0,1\n0.001,2\n0.0035,3\n";
    s = spall_csv_read_buf(tb, strlen(tb), "nonuni.csv", "x", &r);
    CHECK_INT("non-uniform time -> EFORMAT", SPALL_EFORMAT, s);
    const char *tu = "t [min],x\n0,1\n1,2\n";
    s = spall_csv_read_buf(tu, strlen(tu), "tu.csv", "x", &r);
    CHECK_INT("time in minutes -> EUNITS", SPALL_EUNITS, s);
    /* a 2 MiB line */
    size_t big = (size_t)2 << 20;
    char *huge = malloc(big);
    memset(huge, '1', big);
    s = spall_csv_read_buf(huge, big, "huge.csv", NULL, &r);
    CHECK_INT("2 MiB line -> EFORMAT", SPALL_EFORMAT, s);
    free(huge);
    /* file path variant and dispatch by content for an unknown extension */
    char p[1400];
    io_path(p, sizeof p, "data.log");
    io_write(p, d, strlen(d));
    s = spall_record_read(p, "x", &r);
    CHECK_INT("unknown extension, text content -> CSV", SPALL_OK, s);
    CHECK_CONTAINS("kind csv", r ? r->kind : "", "csv");
    spall_record_free(r);
    r = NULL;
    io_path(p, sizeof p, "folder");
    mkdir(p, 0777);
    s = spall_record_read(p, "x", &r);
    CHECK_INT("a folder that is not a result folder -> ENOTFOUND", SPALL_ENOTFOUND, s);
    CHECK_CONTAINS("names timeseries.csv", spall_last_error(), "timeseries.csv");
}

/* Robustness: many corrupted variants of valid inputs through every reader. Checks that
 * every call returns (no crash; under ASan, no memory error) with OK or a reported error. */
static void test_mutations(void)
{
    char p[1400];
    io_path(p, sizeof p, "mfpt.mat");
    size_t len;
    char *mat = io_slurp(p, &len);
    io_path(p, sizeof p, "two.wav");
    size_t wlen;
    char *wav = io_slurp(p, &wlen);
    const char *csv = "t [s];x [m];y\n0;1,5;2\n0,1;2;3\n0,2;3;4\n";
    size_t clen = strlen(csv);
    if (!mat || !wav) {
        CHECK_TRUE("mutation inputs present", 0, "mfpt.mat / two.wav missing");
        free(mat);
        free(wav);
        return;
    }
    char *buf = malloc(len > wlen ? len : wlen);
    unsigned long seed = 2385;
    int bad = 0, calls = 0;
    for (int it = 0; it < 300; it++) {
        const char *src = it % 3 == 0 ? mat : it % 3 == 1 ? wav : csv;
        size_t n = it % 3 == 0 ? len : it % 3 == 1 ? wlen : clen;
        memcpy(buf, src, n);
        for (int k = 0; k < 1 + it % 7; k++) {
            seed = seed * 6364136223846793005UL + 1442695040888963407UL;
            buf[(seed >> 33) % n] = (char)(seed >> 13);
        }
        seed = seed * 6364136223846793005UL + 1442695040888963407UL;
        size_t m = (it / 3) % 4 == 0 ? (seed >> 33) % n : n; /* sometimes truncated too */
        spall_record *r = NULL;
        spall_clear_error();
        spall_status s = it % 3 == 0   ? spall_mat_read_buf(buf, m, "mut.mat", "bearing.gs", &r)
                         : it % 3 == 1 ? spall_wav_read_buf(buf, m, "mut.wav", "1", &r)
                                       : spall_csv_read_buf(buf, m, "mut.csv", "x", &r);
        calls++;
        if ((s == SPALL_OK) != (r != NULL) || (s != SPALL_OK && !spall_last_error()[0])) bad++;
        if (r && r->n == 0) bad++;
        spall_record_free(r);
    }
    free(buf);
    free(mat);
    free(wav);
    printf("   %d mutated inputs read\n", calls);
    CHECK_INT("mutated inputs: OK with a record, or an error with a message", 0, bad);
}

/* ctest part: cwru */
int main(int argc, char **argv)
{
    io_scratch("read");
    if (check_part(argc, argv, "cwru")) test_cwru();
    if (check_part(argc, argv, NULL)) {
        test_mat_made();
        test_wav();
        test_csv();
        test_mutations();
    }
    if (!getenv("SPALL_KEEP_SCRATCH")) io_rm_rf(io_scratch_);
    return check_summary();
}
