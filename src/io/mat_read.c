/* spall: MATLAB .mat reader via matio, one channel (see include/spall/record.h).
 *
 * Steps: (1) pre-check the file: empty files are refused, and for MAT v5 the top-level
 * element tags are walked (128-byte header, then 8-byte tags type/nbytes) so that a
 * truncated file is refused instead of read as garbage: matio 1.5 returns a variable
 * whose data ran past the end of the file without complaint; (2) open with matio, its
 * log captured (the library never prints); (3) resolve the channel: a top-level name or
 * a dotted path through 1x1 structs; with no channel, the only numeric vector, else the
 * only *_DE_time, else an error listing the candidates; (4) convert the numeric class
 * to double, check it is a real, dense vector of finite values; (5) find fs (a sibling
 * field sr / fs, a top-level fs / sr scalar, or a top-level t vector) and the speed (a
 * unique scalar *RPM, as CWRU stores X105RPM; MFPT's bearing.rate in Hz times 60) and
 * the unit (spall's own units struct). MAT format: MathWorks, "MAT-File Format" (2019). */
#include "io/io_impl.h"

#include <errno.h>
#include <math.h>
#include <matio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#define SPALL_MAT_MAXELEMS ((size_t)1 << 31) /* chosen: 2^31 samples per channel */
#define SPALL_MAT_LIST 1024                  /* bytes of candidate list in messages */

/* MAT v4 (no 128-byte header): a sequence of 20-byte headers (type MOPT, mrows, ncols,
 * imagf, namlen, as little- or big-endian int32) each followed by the name and the data.
 * Every header must be valid and its data must fit (MathWorks, MAT-File Format, ch. 1,
 * "Level 4"). Anything else is not a .mat file. */
static spall_status v4_check(FILE *fp, const char *path, long long fsize)
{
    long long off = 0;
    int k = 0, order = -1; /* byte order of the first record: matio reads every record so */
    while (off < fsize) {
        unsigned char h[20];
        k++;
        if (fsize - off < 20 || fseek(fp, (long)off, SEEK_SET) != 0 || fread(h, 1, 20, fp) != 20)
            return SPALL_ERROR(SPALL_EFORMAT,
                               "%s: not a MATLAB .mat file (no MAT v5 header, and %s)", path,
                               k == 1 ? "too short for MAT v4" : "truncated MAT v4 data");
        uint32_t w[5];
        int ok = 0;
        /* a later record in the other byte order is refused: matio would read its name
         * length swapped (a 196-byte file asked for 2 GB and 90 s: fuzz_mat) */
        const int lo = order < 0 ? 0 : order, hi = order < 0 ? 2 : order + 1;
        for (int swap = lo; swap < hi && !ok; swap++) {
            for (int i = 0; i < 5; i++) {
                const unsigned char *p = h + 4 * i;
                w[i] = swap ? (uint32_t)p[3] | (uint32_t)p[2] << 8 | (uint32_t)p[1] << 16 |
                                  (uint32_t)p[0] << 24
                            : (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
                                  (uint32_t)p[3] << 24;
            }
            unsigned mopt = w[0], M = mopt / 1000, O = mopt / 100 % 10, P = mopt / 10 % 10,
                     T = mopt % 10;
            /* M is the byte order of the whole record: 0 little-endian, 1 big-endian; matio
             * reads the header in the order M says, so a header whose order disagrees with
             * its M (VAX/Cray M = 2..4 included) is refused (fuzz_mat in CI: a 67-byte file
             * made Mat_Open malloc 788 MB) */
            ok = mopt < 5000 && M == (unsigned)swap && O == 0 && P <= 5 && T <= 2 && w[3] <= 1 &&
                 w[4] >= 1 && w[4] <= 4096;
            if (ok) order = swap;
        }
        if (!ok)
            return SPALL_ERROR(SPALL_EFORMAT,
                               "%s: not a MATLAB .mat file (neither a MAT v5 header nor a "
                               "valid MAT v4 header at byte %lld)",
                               path, off);
        static const unsigned psize[6] = {8, 4, 4, 2, 2, 1};
        unsigned long long ne = (unsigned long long)w[1] * w[2];
        unsigned long long bytes = ne * psize[w[0] / 10 % 10] * (w[3] ? 2u : 1u);
        long long end = off + 20 + (long long)w[4] + (long long)bytes;
        if (ne > SPALL_MAT_MAXELEMS || end > fsize)
            return SPALL_ERROR(
                SPALL_EFORMAT,
                "%s: truncated: MAT v4 variable %d ends at byte %lld, the file has %lld bytes",
                path, k, end, fsize);
        /* matio sizes arrays from each dimension alone (a sparse record from mrows): an
         * empty record with a dimension larger than the whole file, or a sparse record
         * (T = 2) that is not the N x 3 (or N x 4) triplet table of the format, is corrupt
         * (fuzz_mat in CI: a 44-byte sparse 159514624 x 0 record made matio malloc 638 MB) */
        if ((ne == 0 && (w[1] > (unsigned long long)fsize || w[2] > (unsigned long long)fsize)) ||
            (w[0] % 10 == 2 && w[2] != 3 && w[2] != 4))
            return SPALL_ERROR(SPALL_EFORMAT,
                               "%s: MAT v4 variable %d is corrupt (%u x %u%s): not a valid .mat file",
                               path, k, (unsigned)w[1], (unsigned)w[2],
                               w[0] % 10 == 2 ? ", sparse must be N x 3 or N x 4" : "");
        off = end;
    }
    return SPALL_OK;
}

/* Empty-file and v5 truncation checks. Sets *fsize. */
static spall_status precheck(const char *path, long long *fsize)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    if (S_ISDIR(st.st_mode)) return SPALL_ERROR(SPALL_EIO, "%s is a folder, not a .mat file", path);
    *fsize = (long long)st.st_size;
    FILE *fp = fopen(path, "rb");
    if (!fp) return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    spall_status s = SPALL_OK;
    if (st.st_size == 0) {
        s = SPALL_ERROR(SPALL_EFORMAT, "%s: empty file, not a MATLAB .mat file", path);
        goto done;
    }
    unsigned char h[128];
    if (st.st_size >= 128 && fread(h, 1, 128, fp) == 128 &&
        ((h[126] == 'I' && h[127] == 'M') || (h[126] == 'M' && h[127] == 'I'))) {
        int swap = h[126] == 'M'; /* "IM" read as written by a little-endian writer */
        unsigned ver = swap ? (unsigned)h[124] << 8 | h[125] : (unsigned)h[125] << 8 | h[124];
        if (ver == 0x0200) goto done; /* MAT 7.3 is HDF5: HDF5 checks its own structure */
        if (ver == 0x0100) {
            fclose(fp);
            return spall_mat5_check(path, *fsize, swap);
        }
        /* another version: matio then parses the file as MAT v4, so check it as v4 (a v5
         * header with version 0x0300 made Mat_Open malloc 745 MB: fuzz_mat in CI) */
    }
    s = v4_check(fp, path, *fsize);
done:
    fclose(fp);
    return s;
}

static spall_status open_mat(const char *path, mat_t **mat, long long *fsize)
{
    spall_status s = precheck(path, fsize);
    if (s != SPALL_OK) return s;
    spall_matio_quiet();
    spall_matio_reset();
    *mat = Mat_Open(path, MAT_ACC_RDONLY);
    if (!*mat)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: not a MATLAB .mat file (v4, v5 or v7.3): %s", path,
                           spall_matio_last());
    return SPALL_OK;
}

static int is_numeric_class(enum matio_classes c)
{
    switch (c) {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
        return 1;
    default:
        return 0;
    }
}

static size_t numel(const matvar_t *v)
{
    size_t n = 1;
    for (int i = 0; i < v->rank; i++) {
        if (v->dims[i] && n > SIZE_MAX / v->dims[i]) return SIZE_MAX;
        n *= v->dims[i];
    }
    return v->rank > 0 ? n : 0;
}

/* Struct field access with the checks matio 1.5 omits (a corrupt file can give a struct
 * with NULL data or NULL field names, on which Mat_VarGetStructFieldByName crashes). */
static matvar_t *field_at(matvar_t *v, unsigned i)
{
    if (!v || v->class_type != MAT_C_STRUCT || !v->data || v->data_size != sizeof(matvar_t *))
        return NULL;
    unsigned nf = Mat_VarGetNumberOfFields(v);
    size_t ne = numel(v);
    if (i >= nf || ne < 1 || ne == SIZE_MAX || v->nbytes / sizeof(matvar_t *) < (size_t)nf * ne)
        return NULL;
    return ((matvar_t **)v->data)[i]; /* element 0 */
}

static const char *field_name_at(matvar_t *v, unsigned i)
{
    char *const *fn = Mat_VarGetStructFieldnames(v);
    if (!fn || i >= Mat_VarGetNumberOfFields(v)) return NULL;
    return fn[i];
}

static matvar_t *field_named(matvar_t *v, const char *name)
{
    if (!v || v->class_type != MAT_C_STRUCT) return NULL;
    unsigned nf = Mat_VarGetNumberOfFields(v);
    for (unsigned i = 0; i < nf; i++) {
        const char *n = field_name_at(v, i);
        if (n && !strcmp(n, name)) return field_at(v, i);
    }
    return NULL;
}

/* A real, dense numeric array whose dims are all 1 but (at most) one. */
static int is_vector(const matvar_t *v)
{
    if (!v || !is_numeric_class(v->class_type) || v->isComplex || v->rank < 1 || !v->dims) return 0;
    int big = 0;
    for (int i = 0; i < v->rank; i++)
        if (v->dims[i] != 1) big++;
    return big <= 1;
}

static const char *class_name(enum matio_classes c)
{
    static const char *names[] = {"empty",  "cell",   "struct", "object", "char",     "sparse",
                                  "double", "single", "int8",   "uint8",  "int16",    "uint16",
                                  "int32",  "uint32", "int64",  "uint64", "function", "opaque"};
    return (unsigned)c < sizeof names / sizeof names[0] ? names[c] : "unknown";
}

static void dims_str(const matvar_t *v, char *buf, size_t cap)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < v->rank && used + 1 < cap; i++) {
        int w = snprintf(buf + used, cap - used, "%s%zu", i ? "x" : "", v->dims[i]);
        if (w < 0) break;
        used += (size_t)w;
    }
}

/* Candidate list: numeric vectors (>= 2 samples) at top level and in 1x1 structs. */
typedef struct cand {
    char list[SPALL_MAT_LIST];
    size_t used;
    int count;
    char only[256]; /* the single candidate, if count == 1 */
    int de_count;
    char de[256]; /* the single *_DE_time */
    int rpm_count;
    char rpm[64];   /* the single *RPM scalar */
    int cplx_count; /* complex numeric vectors (not readable: spall reads real signals) */
    char cplx[256]; /* the first of them */
} cand;

static void cand_add(cand *c, const char *name, size_t n)
{
    if (c->used + 1 < sizeof c->list) {
        int w = snprintf(c->list + c->used, sizeof c->list - c->used, "%s%s (%zu)",
                         c->count ? ", " : "", name, n);
        if (w > 0) c->used += (size_t)w;
        if (c->used >= sizeof c->list) c->used = sizeof c->list - 1;
    }
    if (c->count == 0) snprintf(c->only, sizeof c->only, "%s", name);
    c->count++;
    size_t L = strlen(name);
    if (L >= 8 && !strcmp(name + L - 8, "_DE_time")) {
        if (c->de_count == 0) snprintf(c->de, sizeof c->de, "%s", name);
        c->de_count++;
    }
}

static void scan_var(cand *c, matvar_t *v, const char *prefix, int depth)
{
    char full[256];
    snprintf(full, sizeof full, "%s%s%s", prefix, prefix[0] ? "." : "", v->name ? v->name : "");
    if (v->isComplex && is_numeric_class(v->class_type) && numel(v) >= 2) {
        if (c->cplx_count++ == 0) snprintf(c->cplx, sizeof c->cplx, "%s", full);
    } else if (is_vector(v) && numel(v) >= 2) {
        cand_add(c, full, numel(v));
    } else if (is_vector(v) && numel(v) == 1 && !prefix[0] && v->name) {
        size_t L = strlen(v->name);
        if (L >= 3 && !strcasecmp(v->name + L - 3, "RPM")) {
            if (c->rpm_count == 0) snprintf(c->rpm, sizeof c->rpm, "%s", v->name);
            c->rpm_count++;
        }
    } else if (v->class_type == MAT_C_STRUCT && numel(v) == 1 && depth < 4) {
        unsigned nf = Mat_VarGetNumberOfFields(v);
        for (unsigned i = 0; i < nf; i++) {
            matvar_t *f = field_at(v, i);
            const char *fname = field_name_at(v, i);
            if (!f || !fname) continue;
            /* field variables carry no name of their own in some matio paths */
            char *saved = f->name;
            f->name = (char *)fname;
            scan_var(c, f, full, depth + 1);
            f->name = saved;
        }
    }
}

static void scan(mat_t *mat, cand *c)
{
    memset(c, 0, sizeof *c);
    Mat_Rewind(mat);
    matvar_t *v;
    int guard = 0;
    while ((v = Mat_VarReadNextInfo(mat)) != NULL && guard++ < 100000) {
        if (v->name) scan_var(c, v, "", 0);
        Mat_VarFree(v);
    }
    Mat_Rewind(mat);
    if (c->count == 0)
        snprintf(
            c->list, sizeof c->list, "%s",
            Mat_GetVersion(mat) == MAT_FT_MAT73
                ? "none (an HDF5-based MAT 7.3 file with nothing readable: damaged or truncated?)"
                : "none");
}

/* Read the top-level variable of a dotted path and walk its struct fields.
 * On success *top is the owned top variable and *leaf points inside it (or == *top);
 * *parent is the struct holding the leaf (NULL at top level). */
static spall_status resolve(mat_t *mat, const char *path, const char *chan, const cand *c,
                            long long fsize, matvar_t **top, matvar_t **leaf, matvar_t **parent)
{
    char buf[256];
    *top = *leaf = *parent = NULL;
    if (strlen(chan) >= sizeof buf)
        return SPALL_ERROR(SPALL_EINVAL, "%s: channel name too long", path);
    strcpy(buf, chan);
    char *dot = strchr(buf, '.');
    if (dot) *dot = '\0';
    spall_matio_reset();
    matvar_t *info = Mat_VarReadInfo(mat, buf);
    if (!info)
        return SPALL_ERROR(SPALL_ENOTFOUND, "%s: no variable \"%s\"; readable channels: %s", path,
                           buf, c->list);
    /* refuse absurd sizes before matio allocates them */
    size_t ne = numel(info);
    size_t esz = Mat_SizeOfClass(info->class_type);
    if (ne == SIZE_MAX || ne > SPALL_MAT_MAXELEMS ||
        (info->compression == MAT_COMPRESSION_NONE && esz && (long long)(ne * esz) > fsize + 1024 &&
         Mat_GetVersion(mat) != MAT_FT_MAT73)) {
        char d[64];
        dims_str(info, d, sizeof d);
        Mat_VarFree(info);
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s: variable \"%s\" claims size %s, more than the file holds", path,
                           buf, d);
    }
    if (!dot && ne > SPALL_RECORD_MAX_SAMPLES && is_vector(info)) {
        Mat_VarFree(info);
        return SPALL_ERROR(SPALL_ERANGE,
                           "%s: variable \"%s\" holds %zu samples, more than the %zu a record "
                           "may hold (its analysis would need about %.1f GB): cut the record "
                           "into parts",
                           path, buf, ne, (size_t)SPALL_RECORD_MAX_SAMPLES, 150e-9 * (double)ne);
    }
    Mat_VarFree(info);
    matvar_t *v = Mat_VarRead(mat, buf);
    if (!v)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: variable \"%s\" cannot be read (corrupt file?): %s",
                           path, buf, spall_matio_last());
    *top = v;
    matvar_t *cur = v, *par = NULL;
    char *part = dot ? dot + 1 : NULL;
    char sofar[256];
    snprintf(sofar, sizeof sofar, "%s", buf);
    while (part) {
        char *next = strchr(part, '.');
        if (next) *next++ = '\0';
        if (cur->class_type != MAT_C_STRUCT)
            return SPALL_ERROR(SPALL_ENOTFOUND,
                               "%s: \"%s\" is a %s, not a struct, so it has no field \"%s\"", path,
                               sofar, class_name(cur->class_type), part);
        if (numel(cur) != 1) {
            char d[64];
            dims_str(cur, d, sizeof d);
            return SPALL_ERROR(
                SPALL_EFORMAT,
                "%s: \"%s\" is a %s struct array; spall reads fields of a 1x1 struct", path, sofar,
                d);
        }
        matvar_t *f = field_named(cur, part);
        if (!f) {
            char fl[512];
            size_t used = 0;
            fl[0] = '\0';
            unsigned nf = Mat_VarGetNumberOfFields(cur);
            for (unsigned i = 0; i < nf && used + 1 < sizeof fl; i++) {
                const char *fname = field_name_at(cur, i);
                int w = snprintf(fl + used, sizeof fl - used, "%s%s", i ? ", " : "",
                                 fname ? fname : "?");
                if (w > 0) used += (size_t)w;
            }
            return SPALL_ERROR(SPALL_ENOTFOUND,
                               "%s: struct \"%s\" has no field \"%s\"; its fields: %s", path, sofar,
                               part, nf ? fl : "none");
        }
        size_t L = strlen(sofar);
        snprintf(sofar + L, sizeof sofar - L, ".%s", part);
        par = cur;
        cur = f;
        part = next;
    }
    *leaf = cur;
    *parent = par;
    return SPALL_OK;
}

/* Convert a numeric variable's data (in its class type, as matio returns it) to double. */
static int to_double(const matvar_t *v, size_t n, double *out)
{
    const void *d = v->data;
    if (!d) return -1;
    switch (v->class_type) {
#define SPALL_CONV(cls, T)                                                                         \
    case cls:                                                                                      \
        for (size_t i = 0; i < n; i++)                                                             \
            out[i] = (double)((const T *)d)[i];                                                    \
        return 0;
        SPALL_CONV(MAT_C_DOUBLE, double)
        SPALL_CONV(MAT_C_SINGLE, float)
        SPALL_CONV(MAT_C_INT8, int8_t)
        SPALL_CONV(MAT_C_UINT8, uint8_t)
        SPALL_CONV(MAT_C_INT16, int16_t)
        SPALL_CONV(MAT_C_UINT16, uint16_t)
        SPALL_CONV(MAT_C_INT32, int32_t)
        SPALL_CONV(MAT_C_UINT32, uint32_t)
        SPALL_CONV(MAT_C_INT64, int64_t)
        SPALL_CONV(MAT_C_UINT64, uint64_t)
#undef SPALL_CONV
    default:
        return -1;
    }
}

static int scalar_of(const matvar_t *v, double *x)
{
    if (!is_vector(v) || numel(v) != 1 || !v->data) return 0;
    return to_double(v, 1, x) == 0 && isfinite(*x);
}

static spall_status check_vector(const char *path, const char *chan, const matvar_t *v,
                                 int allow_scalar)
{
    char d[64];
    dims_str(v, d, sizeof d);
    if (v->class_type == MAT_C_SPARSE)
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s: \"%s\" is a sparse %s matrix; spall reads dense vectors", path,
                           chan, d);
    if (!is_numeric_class(v->class_type))
        return SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" is a %s %s, not a numeric vector", path, chan,
                           d, class_name(v->class_type));
    if (v->isComplex)
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s: complex data is not supported: \"%s\" is complex and spall reads "
                           "real signals; save the real part (real(x)) or the magnitude (abs(x)) "
                           "as a variable of its own",
                           path, chan);
    if (!is_vector(v))
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s: \"%s\" is a %s matrix; spall reads vectors (one dimension > 1)",
                           path, chan, d);
    if (numel(v) == 0) return SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" is empty", path, chan);
    if (!allow_scalar && numel(v) < 2)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" is a scalar, not a signal", path, chan);
    if (!v->data)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" has no data (corrupt file?)", path, chan);
    return SPALL_OK;
}

/* fs from a top-level uniformly spaced vector t of n samples (spall's own .mat). */
static double fs_from_t(mat_t *mat, size_t n, double *t0)
{
    matvar_t *info = Mat_VarReadInfo(mat, "t");
    if (!info) return 0.0;
    int ok = is_vector(info) && numel(info) == n && n >= 2 && numel(info) <= SPALL_MAT_MAXELEMS;
    Mat_VarFree(info);
    if (!ok) return 0.0;
    matvar_t *t = Mat_VarRead(mat, "t");
    double fs = 0.0;
    double *tv = t ? malloc(n * sizeof *tv) : NULL;
    if (tv && to_double(t, n, tv) == 0) {
        double dt = (tv[n - 1] - tv[0]) / (double)(n - 1);
        int uniform = dt > 0 && isfinite(dt);
        for (size_t i = 1; i < n && uniform; i++)
            if (fabs(tv[i] - tv[i - 1] - dt) > 0.01 * dt) uniform = 0;
        if (uniform) {
            fs = 1.0 / dt;
            *t0 = tv[0];
        }
    }
    free(tv);
    Mat_VarFree(t);
    return fs;
}

static double top_scalar(mat_t *mat, const char *name)
{
    matvar_t *info = Mat_VarReadInfo(mat, name);
    if (!info) return 0.0;
    int ok = is_vector(info) && numel(info) == 1;
    Mat_VarFree(info);
    if (!ok) return 0.0;
    matvar_t *v = Mat_VarRead(mat, name);
    double x = 0.0;
    if (!v || !scalar_of(v, &x)) x = 0.0;
    Mat_VarFree(v);
    return x;
}

spall_status spall_mat_read(const char *path, const char *channel, spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_mat_read: out is NULL");
    *out = NULL;
    if (!path) return SPALL_ERROR(SPALL_EINVAL, "spall_mat_read: path is NULL");
    mat_t *mat = NULL;
    long long fsize = 0;
    spall_status s = open_mat(path, &mat, &fsize);
    if (s != SPALL_OK) return s;
    cand c;
    scan(mat, &c);
    const char *chan = channel;
    if (!chan || !chan[0]) {
        if (c.count == 1)
            chan = c.only;
        else if (c.de_count == 1)
            chan = c.de;
        else if (c.count == 0 && c.cplx_count)
            s = SPALL_ERROR(SPALL_EFORMAT,
                            "%s: complex data is not supported: \"%s\"%s %s complex and spall "
                            "reads real signals; save the real part (real(x)) or the magnitude "
                            "(abs(x)) as a variable of its own",
                            path, c.cplx, c.cplx_count > 1 ? " and the others" : "",
                            c.cplx_count > 1 ? "are" : "is");
        else
            s = SPALL_ERROR(SPALL_ENOTFOUND, "%s: %d candidate channels; choose one: %s", path,
                            c.count, c.list);
        if (s != SPALL_OK) {
            Mat_Close(mat);
            return s;
        }
    }
    matvar_t *top, *leaf, *parent;
    spall_record *r = NULL;
    s = resolve(mat, path, chan, &c, fsize, &top, &leaf, &parent);
    if (s == SPALL_OK) s = check_vector(path, chan, leaf, 0);
    if (s == SPALL_OK) {
        size_t n = numel(leaf);
        r = spall_record_alloc("mat", chan, "");
        if (!r || !(r->x = malloc(n * sizeof(double)))) {
            s = SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory for %zu samples of %s", path, n, chan);
        } else if (to_double(leaf, n, r->x) != 0) {
            s = SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\": unsupported class %s", path, chan,
                            class_name(leaf->class_type));
        } else {
            r->n = n;
            for (size_t i = 0; i < n; i++) {
                if (!isfinite(r->x[i])) {
                    s = SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" sample %zu is %g: not finite", path,
                                    chan, i + 1, r->x[i]);
                    break;
                }
            }
        }
    }
    if (s == SPALL_OK) {
        double x;
        if (parent) {
            /* MFPT layout: bearing.gs with bearing.sr (Hz) and bearing.rate (shaft, Hz) */
            static const char *fsnames[] = {"sr", "fs", "Fs", "SampleRate"};
            for (size_t i = 0; i < 4 && r->fs == 0.0; i++) {
                matvar_t *f = field_named(parent, fsnames[i]);
                if (f && scalar_of(f, &x) && x > 0) r->fs = x;
            }
            matvar_t *f = field_named(parent, "rpm");
            if (f && scalar_of(f, &x) && x > 0) r->rpm = x;
            f = field_named(parent, "rate");
            if (r->rpm == 0.0 && f && scalar_of(f, &x) && x > 0) r->rpm = 60.0 * x;
        } else {
            static const char *fsnames[] = {"fs", "Fs", "sr", "SampleRate"};
            for (size_t i = 0; i < 4 && r->fs == 0.0; i++) {
                x = top_scalar(mat, fsnames[i]);
                if (x > 0) r->fs = x;
            }
            if (r->fs == 0.0 && strcmp(chan, "t")) r->fs = fs_from_t(mat, r->n, &r->t0);
            /* spall's own units struct */
            matvar_t *u = Mat_VarRead(mat, "units");
            if (u && u->class_type == MAT_C_STRUCT && numel(u) == 1) {
                matvar_t *f = field_named(u, chan);
                size_t nu = f ? numel(f) : 0;
                if (f && f->class_type == MAT_C_CHAR && f->data && nu < sizeof r->unit) {
                    /* v5 stores chars as 8-bit, v7.3 as 16-bit code units (ASCII here) */
                    size_t k = 0;
                    for (size_t i = 0; i < nu; i++) {
                        unsigned ch = 0;
                        if (f->data_type == MAT_T_UINT16 || f->data_type == MAT_T_UTF16)
                            ch = ((const uint16_t *)f->data)[i];
                        else if (f->data_type == MAT_T_UINT8 || f->data_type == MAT_T_INT8 ||
                                 f->data_type == MAT_T_UTF8)
                            ch = ((const unsigned char *)f->data)[i];
                        if (ch >= 0x20 && ch < 0x7f) r->unit[k++] = (char)ch;
                    }
                    r->unit[k] = '\0';
                }
            }
            Mat_VarFree(u);
        }
        if (r->rpm == 0.0 && c.rpm_count == 1) {
            x = top_scalar(mat, c.rpm);
            if (x > 0) r->rpm = x;
        }
    }
    Mat_VarFree(top);
    Mat_Close(mat);
    if (s != SPALL_OK) {
        spall_record_free(r);
        return s;
    }
    *out = r;
    return SPALL_OK;
}

spall_status spall_mat_read_scalar(const char *path, const char *name, double *value)
{
    if (!path || !name || !value)
        return SPALL_ERROR(SPALL_EINVAL, "spall_mat_read_scalar: NULL argument");
    mat_t *mat = NULL;
    long long fsize = 0;
    spall_status s = open_mat(path, &mat, &fsize);
    if (s != SPALL_OK) return s;
    cand c;
    scan(mat, &c);
    matvar_t *top, *leaf, *parent;
    s = resolve(mat, path, name, &c, fsize, &top, &leaf, &parent);
    if (s == SPALL_OK) s = check_vector(path, name, leaf, 1);
    if (s == SPALL_OK && numel(leaf) != 1) {
        char d[64];
        dims_str(leaf, d, sizeof d);
        s = SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" is %s, not a scalar", path, name, d);
    }
    if (s == SPALL_OK && !scalar_of(leaf, value))
        s = SPALL_ERROR(SPALL_EFORMAT, "%s: \"%s\" is not a finite number", path, name);
    Mat_VarFree(top);
    Mat_Close(mat);
    return s;
}

spall_status spall_mat_list(const char *path, char *buf, size_t cap)
{
    if (!path || !buf || cap == 0)
        return SPALL_ERROR(SPALL_EINVAL, "spall_mat_list: NULL argument");
    mat_t *mat = NULL;
    long long fsize = 0;
    spall_status s = open_mat(path, &mat, &fsize);
    if (s != SPALL_OK) return s;
    cand c;
    scan(mat, &c);
    snprintf(buf, cap, "%s", c.list);
    Mat_Close(mat);
    return SPALL_OK;
}

spall_status spall_mat_read_buf(const void *buf, size_t len, const char *name, const char *channel,
                                spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_mat_read_buf: out is NULL");
    *out = NULL;
    if (!name) name = "(buffer)";
    if (!buf || len == 0)
        return SPALL_ERROR(SPALL_EFORMAT, "%s: empty, not a MATLAB .mat file", name);
    char *tmp;
    spall_status s = spall_tmpfile_from_buf(buf, len, "mat", &tmp);
    if (s != SPALL_OK) return s;
    s = spall_mat_read(tmp, channel, out);
    if (s != SPALL_OK) {
        /* report under the caller's name, not the temporary's */
        char msg[2048];
        const char *e = spall_last_error();
        size_t tl = strlen(tmp), used = 0;
        while (*e && used + 1 < sizeof msg) {
            if (!strncmp(e, tmp, tl)) {
                int w = snprintf(msg + used, sizeof msg - used, "%s", name);
                used += w > 0 ? (size_t)w : 0;
                if (used >= sizeof msg) used = sizeof msg - 1;
                e += tl;
            } else {
                msg[used++] = *e++;
            }
        }
        msg[used] = '\0';
        spall_error_report(s, __FILE__, __LINE__, __func__, "%s", msg);
    }
    remove(tmp);
    free(tmp);
    return s;
}
