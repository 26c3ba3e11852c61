/* spall: streaming table and time-series writers, CSV and MATLAB .mat (see io.h).
 *
 * CSV streams row by row through a 1 MiB stdio buffer. MAT v5 stores each variable as
 * one contiguous element whose byte count precedes the data, so a variable cannot be
 * appended to after it is written. Rather than use matio's Mat_VarWriteAppend (MAT 7.3
 * only, i.e. HDF5 files that scipy.io.loadmat cannot read), every column spools to a
 * hidden binary temporary while streaming; at commit the .mat is written one variable
 * at a time, so the peak memory is one column (24 MB for 3e6 samples), whatever the
 * number of channels. The same path writes MAT 7.3 when asked. Columns too long for one
 * block are written as MAT 7.3 straight through HDF5 (write_mat73_columns). */
#include "io/io_impl.h"

#include <errno.h>
#include <math.h>
#include <hdf5.h>
#include <matio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define SPALL_CSV_BUF (1u << 20)   /* chosen: stdio buffer of the CSV stream */
#define SPALL_SPOOL_BUF (1u << 16) /* chosen: stdio buffer of each spool */
#define SPALL_MAT5_MAX_ROWS                                                                        \
    ((size_t)1 << 28) /* 2^28 doubles = 2 GiB, under v5's 2^32-byte element limit */

struct spall_table_writer {
    spall_outdir *d;  /* borrowed */
    char *base;       /* owned */
    unsigned formats; /* SPALL_OUT_* bits */
    size_t ncols;
    char **names;     /* owned, ncols */
    char **units;     /* owned, ncols ("" for none) */
    int is_ts;        /* first column is t [s]: increasing, non-finite -> EDIVERGE */
    spall_afile *csv; /* owned, NULL when no CSV */
    char *csvbuf;     /* owned stdio buffer */
    FILE **spool;     /* owned, ncols (NULL when no .mat) */
    size_t *slot;     /* spool slots in d */
    char *spoolbuf;   /* owned: ncols * SPALL_SPOOL_BUF */
    double *rowbuf;   /* owned: ncols, for spall_ts_writer_append (no allocation per sample) */
    size_t rows;
    double last_key;
    int partial, committed, failed;
};

int spall_column_name_valid(const char *name)
{
    if (!name) return 0;
    size_t n = strlen(name);
    if (n == 0 || n > 63) return 0;
    if (!((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z'))) return 0;
    for (size_t i = 1; i < n; i++) {
        char c = name[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
              c == '_'))
            return 0;
    }
    return 1;
}

static int unit_valid(const char *u)
{
    for (; *u; u++)
        if (*u < 0x20 || *u > 0x7e || *u == ',' || *u == '[' || *u == ']' || *u == '"' || *u == ';')
            return 0;
    return 1;
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

static void release(spall_table_writer *w)
{
    if (w->csv) spall_afile_abort(w->csv);
    w->csv = NULL;
    if (w->spool) {
        for (size_t j = 0; j < w->ncols; j++) {
            if (w->spool[j]) {
                fclose(w->spool[j]);
                spall_outdir_spool_remove(w->d, w->slot[j]);
                w->spool[j] = NULL;
            }
        }
    }
}

void spall_table_writer_free(spall_table_writer *w)
{
    if (!w) return;
    release(w);
    for (size_t j = 0; j < w->ncols; j++) {
        if (w->names) free(w->names[j]);
        if (w->units) free(w->units[j]);
    }
    free(w->names);
    free(w->units);
    free(w->rowbuf);
    free(w->spool);
    free(w->slot);
    free(w->spoolbuf);
    free(w->csvbuf);
    free(w->base);
    free(w);
}

static spall_status write_header(spall_table_writer *w)
{
    FILE *fp = spall_afile_fp(w->csv);
    for (size_t j = 0; j < w->ncols; j++) {
        int r = w->units[j][0] ? fprintf(fp, "%s%s [%s]", j ? "," : "", w->names[j], w->units[j])
                               : fprintf(fp, "%s%s", j ? "," : "", w->names[j]);
        if (r < 0) goto bad;
    }
    if (fputc('\n', fp) == EOF) goto bad;
    return SPALL_OK;
bad:
    return SPALL_ERROR(SPALL_ESYS, "writing %s/%s.csv failed: %s", spall_outdir_path(w->d), w->base,
                       strerror(errno));
}

/* Steps: validate names (MATLAB identifiers, unique, not "units") and units; copy them;
 * open DIR/BASE.csv as an atomic file and write the header; open one spool per column
 * when a .mat is asked for. */
static spall_status writer_create(spall_outdir *d, const char *base, unsigned formats, size_t ncols,
                                  const spall_column *cols, int is_ts, spall_table_writer **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "table writer: out is NULL");
    *out = NULL;
    if (!d) return SPALL_ERROR(SPALL_EINVAL, "table writer: no output folder");
    if (!base || !base[0] || strchr(base, '/'))
        return SPALL_ERROR(SPALL_EINVAL, "table writer: base name \"%s\" must be a plain name",
                           base ? base : "(null)");
    if (!(formats & (SPALL_OUT_CSV | SPALL_OUT_MAT | SPALL_OUT_MAT73)) ||
        (formats & ~(unsigned)(SPALL_OUT_CSV | SPALL_OUT_MAT | SPALL_OUT_MAT73)))
        return SPALL_ERROR(SPALL_EINVAL,
                           "%s: formats = %u: give SPALL_OUT_CSV and/or SPALL_OUT_MAT[73]", base,
                           formats);
    if (ncols == 0 || !cols) return SPALL_ERROR(SPALL_EINVAL, "%s: no columns", base);
    for (size_t j = 0; j < ncols; j++) {
        const char *nm = cols[j].name, *u = cols[j].unit ? cols[j].unit : "";
        if (!spall_column_name_valid(nm))
            return SPALL_ERROR(SPALL_EINVAL,
                               "%s: column %zu name \"%s\": must be a MATLAB identifier (a letter, "
                               "then letters, digits or '_', at most 63)",
                               base, j + 1, nm ? nm : "(null)");
        if (!strcmp(nm, "units"))
            return SPALL_ERROR(SPALL_EINVAL,
                               "%s: column name \"units\" is reserved for the units struct", base);
        if (is_ts && j > 0 && !strcmp(nm, "t"))
            return SPALL_ERROR(SPALL_EINVAL, "%s: channel name \"t\" is reserved for time", base);
        for (size_t k = 0; k < j; k++)
            if (!strcmp(nm, cols[k].name))
                return SPALL_ERROR(SPALL_EINVAL,
                                   "%s: column name \"%s\" appears twice (%zu and %zu)", base, nm,
                                   k + 1, j + 1);
        if (!unit_valid(u))
            return SPALL_ERROR(SPALL_EINVAL,
                               "%s: unit \"%s\" of %s: printable ASCII without , ; [ ] or quotes",
                               base, u, nm);
    }
    spall_table_writer *w = calloc(1, sizeof *w);
    if (!w) return SPALL_ERROR(SPALL_ENOMEM, "out of memory creating writer %s", base);
    w->d = d;
    w->formats = formats;
    w->is_ts = is_ts;
    w->last_key = NAN;
    w->base = dup_str(base);
    w->names = calloc(ncols, sizeof *w->names);
    w->units = calloc(ncols, sizeof *w->units);
    w->rowbuf = malloc(ncols * sizeof *w->rowbuf);
    if (!w->base || !w->names || !w->units || !w->rowbuf) goto nomem;
    w->ncols = ncols;
    for (size_t j = 0; j < ncols; j++) {
        w->names[j] = dup_str(cols[j].name);
        w->units[j] = dup_str(cols[j].unit ? cols[j].unit : "");
        if (!w->names[j] || !w->units[j]) goto nomem;
    }
    spall_status s;
    char fname[300];
    if (formats & SPALL_OUT_CSV) {
        snprintf(fname, sizeof fname, "%s.csv", base);
        s = spall_afile_open(d, fname, &w->csv);
        if (s != SPALL_OK) goto fail;
        w->csvbuf = malloc(SPALL_CSV_BUF);
        if (w->csvbuf) setvbuf(spall_afile_fp(w->csv), w->csvbuf, _IOFBF, SPALL_CSV_BUF);
        s = write_header(w);
        if (s != SPALL_OK) goto fail;
    }
    if (formats & (SPALL_OUT_MAT | SPALL_OUT_MAT73)) {
        w->spool = calloc(ncols, sizeof *w->spool);
        w->slot = calloc(ncols, sizeof *w->slot);
        w->spoolbuf = malloc(ncols * SPALL_SPOOL_BUF);
        if (!w->spool || !w->slot || !w->spoolbuf) goto nomem;
        for (size_t j = 0; j < ncols; j++) {
            snprintf(fname, sizeof fname, "%s.%s.spool", base, w->names[j]);
            s = spall_outdir_spool_open(d, fname, &w->spool[j], &w->slot[j]);
            if (s != SPALL_OK) goto fail;
            setvbuf(w->spool[j], w->spoolbuf + j * SPALL_SPOOL_BUF, _IOFBF, SPALL_SPOOL_BUF);
        }
    }
    *out = w;
    return SPALL_OK;
nomem:
    s = SPALL_ERROR(SPALL_ENOMEM, "out of memory creating writer %s", base);
fail:
    spall_table_writer_free(w);
    return s;
}

spall_status spall_table_writer_create(spall_outdir *d, const char *base, unsigned formats,
                                       size_t ncols, const spall_column *cols,
                                       spall_table_writer **out)
{
    return writer_create(d, base, formats, ncols, cols, 0, out);
}

spall_status spall_ts_writer_create(spall_outdir *d, const char *base, unsigned formats, size_t nch,
                                    const spall_column *channels, spall_table_writer **out)
{
    if (out) *out = NULL;
    if (nch > 0 && !channels)
        return SPALL_ERROR(SPALL_EINVAL, "%s: channels is NULL", base ? base : "");
    spall_column *cols = malloc((nch + 1) * sizeof *cols);
    if (!cols) return SPALL_ERROR(SPALL_ENOMEM, "out of memory creating writer");
    cols[0].name = "t";
    cols[0].unit = "s";
    for (size_t j = 0; j < nch; j++)
        cols[j + 1] = channels[j];
    spall_status s = writer_create(d, base, formats, nch + 1, cols, 1, out);
    free(cols);
    return s;
}

static spall_status check_usable(const spall_table_writer *w)
{
    if (!w) return SPALL_ERROR(SPALL_EINVAL, "table writer is NULL");
    if (w->committed) return SPALL_ERROR(SPALL_EINVAL, "%s: writer already committed", w->base);
    if (w->failed)
        return SPALL_ERROR(SPALL_ESYS, "%s: an earlier write failed; abort the run", w->base);
    return SPALL_OK;
}

/* Steps: reject the row if any value is non-finite (or, for a time series, t does not
 * increase) before writing anything; then append to the CSV and to each spool. */
spall_status spall_table_writer_row(spall_table_writer *w, const double *row)
{
    spall_status s = check_usable(w);
    if (s != SPALL_OK) return s;
    if (!row) return SPALL_ERROR(SPALL_EINVAL, "%s: row is NULL", w->base);
    for (size_t j = 0; j < w->ncols; j++) {
        if (isfinite(row[j])) continue;
        if (w->is_ts && j == 0)
            return SPALL_ERROR(SPALL_EDIVERGE,
                               "%s: time t = %g s after %zu samples (last t = %.9g s): "
                               "refusing to write a non-finite time",
                               w->base, row[0], w->rows, w->last_key);
        if (w->is_ts)
            return SPALL_ERROR(SPALL_EDIVERGE,
                               "%s: channel %s%s%s%s = %g at t = %.9g s (sample %zu): refusing "
                               "to write a non-finite value",
                               w->base, w->names[j], w->units[j][0] ? " [" : "", w->units[j],
                               w->units[j][0] ? "]" : "", row[j], row[0], w->rows + 1);
        return SPALL_ERROR(SPALL_ERANGE,
                           "%s: column %s = %g at row %zu (%s = %.9g): refusing to write a "
                           "non-finite value",
                           w->base, w->names[j], row[j], w->rows + 1, w->names[0], row[0]);
    }
    if (w->is_ts && w->rows > 0 && !(row[0] > w->last_key))
        return SPALL_ERROR(SPALL_EINVAL,
                           "%s: t = %.17g s at sample %zu is not after the previous t = %.17g s",
                           w->base, row[0], w->rows + 1, w->last_key);
    if (w->csv) {
        /* the shortest text that reads back as the value (15 to 17 digits), a row at a time
         * into the stream's 1 MiB buffer */
        FILE *fp = spall_afile_fp(w->csv);
        char line[256], *lp = line;
        for (size_t j = 0; j < w->ncols; j++) {
            if ((size_t)(lp - line) + SPALL_FMT_DOUBLE_MAX + 2 > sizeof line) {
                if (fwrite(line, 1, (size_t)(lp - line), fp) != (size_t)(lp - line)) goto ioerr;
                lp = line;
            }
            if (j) *lp++ = ',';
            lp += spall_fmt_double(lp, row[j]);
        }
        *lp++ = '\n';
        if (fwrite(line, 1, (size_t)(lp - line), fp) != (size_t)(lp - line)) goto ioerr;
    }
    if (w->spool) {
        for (size_t j = 0; j < w->ncols; j++)
            if (fwrite(&row[j], sizeof(double), 1, w->spool[j]) != 1) goto spoolerr;
    }
    w->rows++;
    w->last_key = row[0];
    return SPALL_OK;
ioerr:
    w->failed = 1;
    return SPALL_ERROR(SPALL_ESYS, "writing %s/%s.csv failed: %s", spall_outdir_path(w->d), w->base,
                       strerror(errno));
spoolerr:
    w->failed = 1;
    return SPALL_ERROR(SPALL_ESYS, "writing the .mat spool of %s in %s failed: %s", w->base,
                       spall_outdir_path(w->d), strerror(errno));
}

spall_status spall_ts_writer_append(spall_table_writer *w, double t, const double *values)
{
    spall_status s = check_usable(w);
    if (s != SPALL_OK) return s;
    if (!w->is_ts) return SPALL_ERROR(SPALL_EINVAL, "%s: not a time-series writer", w->base);
    if (w->ncols > 1 && !values) return SPALL_ERROR(SPALL_EINVAL, "%s: values is NULL", w->base);
    double *row = w->rowbuf;
    row[0] = t;
    for (size_t j = 1; j < w->ncols; j++)
        row[j] = values[j - 1];
    s = spall_table_writer_row(w, row);
    return s;
}

spall_writer_info spall_table_writer_info(const spall_table_writer *w)
{
    spall_writer_info i = {0, NAN, 0, 0};
    if (w) {
        i.rows = w->rows;
        i.last_key = w->last_key;
        i.partial = w->partial;
        i.committed = w->committed;
    }
    return i;
}

static matvar_t *char_var(const char *name, const char *s)
{
    size_t n = strlen(s);
    size_t dims[2] = {1, n};
    if (n == 0) dims[0] = 0;
    return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, n ? (void *)s : NULL, 0);
}

/* Steps: create the .mat under its temporary name with matio; for each column read its
 * spool back into one reused buffer and write it as a column vector; write a struct
 * "units" with one char field per column; close; the caller commits the afile. */
/* Columns longer than this are written as MAT 7.3 in blocks of this many rows, so that
 * the memory of the commit does not grow with the record: MAT v5 needs each variable
 * whole in memory. Chosen: 2^20 rows = 8 MB per block. */
#define SPALL_MAT_BLOCK_ROWS ((size_t)1 << 20)

/* The MAT 7.3 header in the file's 512-byte HDF5 user block (MATLAB's layout, as matio
 * writes it): 116 bytes of text, 8 bytes of subsystem offset, version 0x0200 and the
 * endian indicator "IM", both written as native 16-bit integers. */
static int write_mat73_header(const char *path)
{
    unsigned char hdr[128];
    memset(hdr, ' ', 116);
    const char *text = "MATLAB 7.3 MAT-file, written by spall, HDF5 schema 1.00 .";
    memcpy(hdr, text, strlen(text));
    memset(hdr + 116, 0, 8);
    const uint16_t version = 0x0200, endian = ('M' << 8) | 'I';
    memcpy(hdr + 124, &version, 2);
    memcpy(hdr + 126, &endian, 2);
    FILE *f = fopen(path, "r+b");
    if (!f) return -1;
    int ok = fwrite(hdr, 1, sizeof hdr, f) == sizeof hdr;
    ok &= fclose(f) == 0;
    return ok ? 0 : -1;
}

/* The long columns of a MAT 7.3 file straight through HDF5, each a contiguous double
 * dataset of HDF5 shape [1][rows] (MATLAB's rows x 1, column-major) with the attribute
 * MATLAB_class = "double", filled block by block from its spool through buf (cap rows).
 * Contiguous storage has no chunk index, so HDF5's memory stays the same whatever the
 * length (matio's appends write 4096-row chunks, whose index grew with the record).
 * matio then opens the file to add the small variables. */
static spall_status write_mat73_columns(spall_table_writer *w, const char *tmp, double *buf,
                                        size_t cap)
{
    H5E_auto2_t efunc;
    void *edata;
    H5Eget_auto2(H5E_DEFAULT, &efunc, &edata);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are reported as spall statuses */
    spall_status s = SPALL_OK;
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE), fid = -1, strt = -1, ascal = -1;
    if (fcpl >= 0 && H5Pset_userblock(fcpl, 512) >= 0)
        fid = H5Fcreate(tmp, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    if (fid < 0) {
        s = SPALL_ERROR(SPALL_ESYS, "cannot create %s/%s.mat (HDF5)", spall_outdir_path(w->d), w->base);
        goto done;
    }
    strt = H5Tcopy(H5T_C_S1);
    ascal = H5Screate(H5S_SCALAR);
    if (strt < 0 || ascal < 0 || H5Tset_size(strt, 6) < 0) {
        s = SPALL_ERROR(SPALL_ESYS, "%s.mat: HDF5 type set-up failed", w->base);
        goto done;
    }
    for (size_t j = 0; j < w->ncols && s == SPALL_OK; j++) {
        FILE *sp = w->spool[j];
        if (fflush(sp) != 0 || fseek(sp, 0, SEEK_SET) != 0) {
            s = SPALL_ERROR(SPALL_ESYS, "reading back the spool of %s.%s failed: %s", w->base,
                            w->names[j], strerror(errno));
            break;
        }
        const hsize_t dims[2] = {1, (hsize_t)w->rows};
        hid_t fsp = H5Screate_simple(2, dims, NULL), dset = -1, attr = -1;
        if (fsp >= 0)
            dset = H5Dcreate2(fid, w->names[j], H5T_IEEE_F64LE, fsp, H5P_DEFAULT, H5P_DEFAULT,
                              H5P_DEFAULT);
        if (dset >= 0) attr = H5Acreate2(dset, "MATLAB_class", strt, ascal, H5P_DEFAULT, H5P_DEFAULT);
        if (attr < 0 || H5Awrite(attr, strt, "double") < 0)
            s = SPALL_ERROR(SPALL_ESYS, "creating variable %s of %s/%s.mat failed (HDF5)",
                            w->names[j], spall_outdir_path(w->d), w->base);
        for (size_t done_rows = 0; done_rows < w->rows && s == SPALL_OK;) {
            size_t k = w->rows - done_rows < cap ? w->rows - done_rows : cap;
            if (fread(buf, sizeof(double), k, sp) != k) {
                s = SPALL_ERROR(SPALL_ESYS, "reading back the spool of %s.%s failed: %s", w->base,
                                w->names[j], strerror(errno));
                break;
            }
            const hsize_t start[2] = {0, (hsize_t)done_rows}, count[2] = {1, (hsize_t)k};
            hid_t msp = H5Screate_simple(2, count, NULL);
            if (msp < 0 || H5Sselect_hyperslab(fsp, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
                H5Dwrite(dset, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, buf) < 0)
                s = SPALL_ERROR(SPALL_ESYS, "writing variable %s of %s/%s.mat failed (HDF5; disk full?)",
                                w->names[j], spall_outdir_path(w->d), w->base);
            if (msp >= 0) H5Sclose(msp);
            done_rows += k;
        }
        if (attr >= 0) H5Aclose(attr);
        if (dset >= 0) H5Dclose(dset);
        if (fsp >= 0) H5Sclose(fsp);
    }
done:
    if (strt >= 0) H5Tclose(strt);
    if (ascal >= 0) H5Sclose(ascal);
    if (fid >= 0 && H5Fclose(fid) < 0 && s == SPALL_OK)
        s = SPALL_ERROR(SPALL_ESYS, "closing %s/%s.mat failed (HDF5)", spall_outdir_path(w->d), w->base);
    if (fcpl >= 0) H5Pclose(fcpl);
    H5Eset_auto2(H5E_DEFAULT, efunc, edata);
    if (s == SPALL_OK && write_mat73_header(tmp) != 0)
        s = SPALL_ERROR(SPALL_ESYS, "writing the MAT 7.3 header of %s/%s.mat failed: %s",
                        spall_outdir_path(w->d), w->base, strerror(errno));
    return s;
}

static spall_status write_mat(spall_table_writer *w, spall_afile *af)
{
    const char *tmp = spall_afile_tmp_path(af);
    int blocks = w->rows > SPALL_MAT_BLOCK_ROWS;
    int v73 = (w->formats & SPALL_OUT_MAT73) != 0 || blocks;
    if (!v73 && w->rows > SPALL_MAT5_MAX_ROWS)
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s.mat: %zu rows exceed the MAT v5 limit of %zu per variable; "
                           "write MAT 7.3 instead",
                           w->base, w->rows, SPALL_MAT5_MAX_ROWS);
    spall_matio_quiet();
    spall_matio_reset();
    size_t cap = blocks ? SPALL_MAT_BLOCK_ROWS : (w->rows ? w->rows : 1);
    double *buf = malloc(cap * sizeof *buf);
    if (!buf) return SPALL_ERROR(SPALL_ENOMEM, "out of memory: %zu rows of %s.mat", w->rows, w->base);
    spall_status s = SPALL_OK;
    mat_t *mat = NULL;
    if (blocks) {
        /* the long columns through HDF5, then matio opens the file for the rest */
        s = write_mat73_columns(w, tmp, buf, cap);
        if (s != SPALL_OK) {
            free(buf);
            return s;
        }
        mat = Mat_Open(tmp, MAT_ACC_RDWR);
    } else {
        mat = Mat_CreateVer(tmp, "MATLAB 5.0 MAT-file, written by spall",
                            v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
    }
    if (!mat) {
        free(buf);
        return SPALL_ERROR(SPALL_ESYS, "cannot %s %s/%s.mat%s: %s", blocks ? "reopen" : "create",
                           spall_outdir_path(w->d), w->base,
                           v73 ? " (MAT 7.3 needs matio built with HDF5)" : "", spall_matio_last());
    }
    for (size_t j = 0; j < w->ncols && s == SPALL_OK && !blocks; j++) {
        FILE *sp = w->spool[j];
        if (fflush(sp) != 0 || fseek(sp, 0, SEEK_SET) != 0 ||
            fread(buf, sizeof(double), w->rows, sp) != w->rows) {
            s = SPALL_ERROR(SPALL_ESYS, "reading back the spool of %s.%s failed: %s", w->base,
                            w->names[j], strerror(errno));
            break;
        }
        size_t dims[2] = {w->rows, 1};
        matvar_t *v = Mat_VarCreate(w->names[j], MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, buf,
                                    MAT_F_DONT_COPY_DATA);
        if (!v || Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) != 0)
            s = SPALL_ERROR(SPALL_ESYS, "writing variable %s to %s/%s.mat failed: %s", w->names[j],
                            spall_outdir_path(w->d), w->base, spall_matio_last());
        Mat_VarFree(v);
    }
    free(buf);
    if (s == SPALL_OK) {
        const char **fields = calloc(w->ncols + 1, sizeof *fields);
        matvar_t *st = NULL;
        size_t dims[2] = {1, 1};
        if (fields) {
            for (size_t j = 0; j < w->ncols; j++)
                fields[j] = w->names[j];
            st = Mat_VarCreateStruct2("units", 2, dims, fields);
        }
        free(fields);
        if (!st) {
            s = SPALL_ERROR(SPALL_ENOMEM, "cannot build the units struct of %s.mat", w->base);
        } else {
            for (size_t j = 0; j < w->ncols && s == SPALL_OK; j++) {
                matvar_t *c = char_var(NULL, w->units[j]);
                if (!c) {
                    s = SPALL_ERROR(SPALL_ENOMEM, "cannot build units.%s of %s.mat", w->names[j],
                                    w->base);
                    break;
                }
                Mat_VarSetStructFieldByName(st, w->names[j], 0, c);
            }
            if (s == SPALL_OK && Mat_VarWrite(mat, st, MAT_COMPRESSION_NONE) != 0)
                s = SPALL_ERROR(SPALL_ESYS, "writing units to %s/%s.mat failed: %s",
                                spall_outdir_path(w->d), w->base, spall_matio_last());
            Mat_VarFree(st);
        }
    }
    if (Mat_Close(mat) != 0 && s == SPALL_OK)
        s = SPALL_ERROR(SPALL_ESYS, "closing %s/%s.mat failed: %s", spall_outdir_path(w->d), w->base,
                        spall_matio_last());
    return s;
}

static spall_status commit(spall_table_writer *w)
{
    spall_status s = check_usable(w);
    if (s != SPALL_OK) return s;
    if (w->csv) {
        spall_afile *f = w->csv;
        w->csv = NULL;
        s = spall_afile_commit(f);
        if (s != SPALL_OK) {
            w->failed = 1;
            return s;
        }
    }
    if (w->spool) {
        char fname[300];
        snprintf(fname, sizeof fname, "%s.mat", w->base);
        spall_afile *af;
        s = spall_afile_open(w->d, fname, &af);
        if (s == SPALL_OK) s = spall_afile_detach(af);
        if (s == SPALL_OK) s = write_mat(w, af);
        if (s == SPALL_OK) {
            s = spall_afile_commit(af);
        } else {
            spall_afile_abort(af);
        }
        if (s != SPALL_OK) {
            w->failed = 1;
            return s;
        }
        release(w); /* spools are no longer needed */
    }
    w->committed = 1;
    return SPALL_OK;
}

spall_status spall_table_writer_commit(spall_table_writer *w)
{
    return commit(w);
}

spall_status spall_table_writer_commit_partial(spall_table_writer *w)
{
    spall_status s = commit(w);
    if (s == SPALL_OK) {
        w->partial = 1;
        spall_outdir_set_partial(w->d);
    }
    return s;
}

spall_status spall_table_write(spall_outdir *d, const char *base, unsigned formats, size_t ncols,
                               const spall_column *cols, size_t nrows,
                               const double *const *cols_data)
{
    if (nrows > 0 && !cols_data) return SPALL_ERROR(SPALL_EINVAL, "%s: no data", base ? base : "");
    for (size_t j = 0; j < ncols && nrows > 0; j++)
        if (!cols_data[j])
            return SPALL_ERROR(SPALL_EINVAL, "%s: column %zu data is NULL", base ? base : "",
                               j + 1);
    spall_table_writer *w;
    spall_status s = writer_create(d, base, formats, ncols, cols, 0, &w);
    if (s != SPALL_OK) return s;
    double *row = w->rowbuf;
    for (size_t i = 0; i < nrows && s == SPALL_OK; i++) {
        for (size_t j = 0; j < ncols; j++)
            row[j] = cols_data[j][i];
        s = spall_table_writer_row(w, row);
    }
    if (s == SPALL_OK) s = spall_table_writer_commit(w);
    spall_table_writer_free(w);
    return s;
}
