/* spall: sweep point records and the manifest.
 *
 * A point record (DIR/points/pNNNNNNNN.bin) is a small binary file: the magic
 * "SPALLSW2", the point's integers and doubles in native byte order, its kept spectrum
 * as float32 (at most SPALL_SWEEP_SPECTRUM_BINS values) (records are read
 * back by the machine family that wrote them; the tables are the portable result), and
 * an FNV-1a 64 checksum of everything before it. It is written under a temporary name
 * and renamed, so a killed sweep leaves either a complete record or none; a record that
 * is damaged anyway (a crash of the machine after the rename) fails its checksum and is
 * recomputed on --resume. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cJSON.h>

#include "spall/io.h"
#include "spall/setup.h"
#include "sweep/sweep_impl.h"

/* "SPALLSW2" records carry the kept spectrum (after the Poincare points); "SPALLSW1"
 * records (spall before the spectrum was kept) are still read, with no spectrum. */
static const char magic[8] = {'S', 'P', 'A', 'L', 'L', 'S', 'W', '2'};
static const char magic_v1[8] = {'S', 'P', 'A', 'L', 'L', 'S', 'W', '1'};

uint64_t spall_sweep_fnv(uint64_t h, const void *data, size_t len)
{
    const unsigned char *p = (const unsigned char *)data;
    for (size_t i = 0; i < len; i++) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

size_t spall_sweep_grid_size(const spall_sweep_opts *o)
{
    size_t n = 1;
    for (size_t a = 0; a < o->n_axes; a++)
        n *= o->axes[a].n;
    return o->n_axes ? n : 0;
}

size_t spall_sweep_count(const spall_sweep_opts *o)
{
    return spall_sweep_grid_size(o) * (o->continuation ? 2 : 1);
}

/* Without continuation the point index is the grid index. With continuation, branch b
 * (a line of the grid along the last axis, n values) holds points 2nb .. 2nb + 2n - 1:
 * step s < n goes up (value j = s), step s >= n comes down (j = 2n - 1 - s). */
void spall_sweep_locate(const spall_sweep_opts *o, uint64_t index, size_t *grid, int *branch,
                        int *direction, int *step)
{
    if (!o->continuation) {
        *grid = (size_t)index;
        *branch = 0;
        *direction = 0;
        *step = (int)index;
        return;
    }
    size_t n = o->axes[o->n_axes - 1].n;
    size_t b = (size_t)index / (2 * n), s = (size_t)index % (2 * n);
    size_t j = s < n ? s : 2 * n - 1 - s;
    *grid = b * n + j;
    *branch = (int)b;
    *direction = s < n ? 0 : 1;
    *step = (int)s;
}

spall_status spall_sweep_write_atomic(const char *dir, const char *name, const void *data,
                                      size_t len)
{
    char fin[4096];
    int n = snprintf(fin, sizeof fin, "%s/%s", dir, name);
    if (n < 0 || (size_t)n >= sizeof fin)
        return SPALL_ERROR(SPALL_EINVAL, "path %s/%s is too long", dir, name);
    return spall_file_write_atomic(fin, data, len);
}

void spall_sweep_record_path(const char *dir, uint64_t index, char *buf, size_t n)
{
    snprintf(buf, n, "%s/points/p%08llu.bin", dir, (unsigned long long)index);
}

/* ---------------------------------------------------------------- encoding */

typedef struct wbuf {
    unsigned char *p;
    size_t n, cap;
    int oom;
} wbuf;

static void put(wbuf *b, const void *d, size_t len)
{
    if (b->oom) return;
    if (b->n + len > b->cap) {
        size_t nc = b->cap ? b->cap : 1024;
        while (nc < b->n + len)
            nc *= 2;
        unsigned char *q = realloc(b->p, nc);
        if (!q) {
            b->oom = 1;
            return;
        }
        b->p = q;
        b->cap = nc;
    }
    memcpy(b->p + b->n, d, len);
    b->n += len;
}

static void put_u64(wbuf *b, uint64_t v)
{
    put(b, &v, sizeof v);
}

static void put_f64(wbuf *b, const double *v, size_t n)
{
    if (n) put(b, v, n * sizeof *v);
}

spall_status spall_sweep_record_encode(const spall_sweep_point *p, unsigned char **out, size_t *len)
{
    wbuf b = {0};
    put(&b, magic, sizeof magic);
    put_u64(&b, p->index);
    put_u64(&b, (uint64_t)p->failed);
    put_u64(&b, p->n_axes);
    put_u64(&b, p->n_state);
    put_u64(&b, p->n_outputs);
    put_u64(&b, (uint64_t)(int64_t)p->motion);
    put_u64(&b, p->period);
    put_u64(&b, p->n_freqs);
    put_u64(&b, p->n_poincare);
    put_u64(&b, (uint64_t)(int64_t)p->branch);
    put_u64(&b, (uint64_t)(int64_t)p->direction);
    put_u64(&b, (uint64_t)(int64_t)p->step);
    put_u64(&b, (uint64_t)(int64_t)p->steps);
    put_u64(&b, (uint64_t)(int64_t)p->rhs_calls);
    put_f64(&b, p->param, p->n_axes);
    put_f64(&b, &p->lyapunov, 1);
    put_f64(&b, &p->roughness, 1);
    put_f64(&b, &p->t_final, 1);
    put(&b, p->error, sizeof p->error);
    put(&b, p->reason, sizeof p->reason);
    if (!p->failed) {
        put_f64(&b, p->rms, p->n_outputs);
        put_f64(&b, p->p2p, p->n_outputs);
        put_f64(&b, p->mean, p->n_outputs);
        put_f64(&b, p->freq, p->n_freqs);
        put_f64(&b, p->amp, p->n_freqs);
        put_f64(&b, p->poincare, p->n_poincare * p->n_outputs);
        size_t ns = p->spec ? p->n_spec : 0;
        put_u64(&b, ns);
        put_f64(&b, &p->spec_df, 1);
        if (ns) put(&b, p->spec, ns * sizeof *p->spec);
    }
    put_f64(&b, p->y_final, p->y_final ? p->n_state : 0);
    uint64_t h = spall_sweep_fnv(SPALL_FNV_INIT, b.p, b.n);
    put_u64(&b, h);
    if (b.oom) {
        free(b.p);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory encoding sweep point %llu",
                           (unsigned long long)p->index);
    }
    *out = b.p;
    *len = b.n;
    return SPALL_OK;
}

spall_status spall_sweep_record_commit(const char *dir, const spall_sweep_point *p)
{
    unsigned char *buf = NULL;
    size_t len = 0;
    spall_status st = spall_sweep_record_encode(p, &buf, &len);
    if (st) return st;
    char pdir[4096], name[32];
    snprintf(pdir, sizeof pdir, "%s/points", dir);
    snprintf(name, sizeof name, "p%08llu.bin", (unsigned long long)p->index);
    st = spall_sweep_write_atomic(pdir, name, buf, len);
    free(buf);
    return st;
}

typedef struct rbuf {
    const unsigned char *p;
    size_t n, at;
    int bad;
} rbuf;

static void get(rbuf *b, void *d, size_t len)
{
    if (b->bad || b->at + len > b->n) {
        b->bad = 1;
        memset(d, 0, len);
        return;
    }
    memcpy(d, b->p + b->at, len);
    b->at += len;
}

static uint64_t get_u64(rbuf *b)
{
    uint64_t v;
    get(b, &v, sizeof v);
    return v;
}

static double *get_f64(rbuf *b, size_t n)
{
    if (b->bad) return NULL;
    if (n > (b->n - b->at) / sizeof(double)) {
        b->bad = 1;
        return NULL;
    }
    double *v = malloc((n ? n : 1) * sizeof *v);
    if (!v) {
        b->bad = 1;
        return NULL;
    }
    get(b, v, n * sizeof *v);
    return v;
}

spall_status spall_sweep_record_read(const char *path, uint64_t index, spall_sweep_point *p)
{
    memset(p, 0, sizeof *p);
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (errno == ENOENT) return SPALL_ENOTFOUND; /* absent: not an error to report */
        return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    }
    unsigned char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n == cap) {
            size_t nc = cap ? 2 * cap : 8192;
            unsigned char *q = realloc(buf, nc);
            if (!q) {
                free(buf);
                fclose(f);
                return SPALL_ERROR(SPALL_ENOMEM, "out of memory reading %s", path);
            }
            buf = q;
            cap = nc;
        }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (r == 0) break;
    }
    fclose(f);
    spall_status st = SPALL_OK;
    uint64_t h = 0;
    int v1 = n >= sizeof magic + 8 && memcmp(buf, magic_v1, sizeof magic_v1) == 0;
    if (n < sizeof magic + 8 || (!v1 && memcmp(buf, magic, sizeof magic) != 0)) {
        st = SPALL_EFORMAT;
        goto done;
    }
    memcpy(&h, buf + n - 8, 8);
    if (spall_sweep_fnv(SPALL_FNV_INIT, buf, n - 8) != h) {
        st = SPALL_EFORMAT;
        goto done;
    }
    rbuf b = {buf, n - 8, sizeof magic, 0};
    p->index = get_u64(&b);
    p->failed = (int)get_u64(&b);
    p->n_axes = get_u64(&b);
    p->n_state = get_u64(&b);
    p->n_outputs = get_u64(&b);
    p->motion = (int)(int64_t)get_u64(&b);
    p->period = get_u64(&b);
    p->n_freqs = get_u64(&b);
    p->n_poincare = get_u64(&b);
    p->branch = (int)(int64_t)get_u64(&b);
    p->direction = (int)(int64_t)get_u64(&b);
    p->step = (int)(int64_t)get_u64(&b);
    p->steps = (long)(int64_t)get_u64(&b);
    p->rhs_calls = (long)(int64_t)get_u64(&b);
    if (b.bad || p->index != index || p->n_axes > SPALL_SWEEP_MAX_AXES ||
        p->n_freqs > SPALL_SWEEP_MAX_FREQS || p->n_outputs > 4096 || p->n_state > 4096) {
        st = SPALL_EFORMAT;
        goto done;
    }
    get(&b, p->param, p->n_axes * sizeof(double));
    get(&b, &p->lyapunov, sizeof(double));
    get(&b, &p->roughness, sizeof(double));
    get(&b, &p->t_final, sizeof(double));
    get(&b, p->error, sizeof p->error);
    get(&b, p->reason, sizeof p->reason);
    p->error[sizeof p->error - 1] = '\0';
    p->reason[sizeof p->reason - 1] = '\0';
    if (!p->failed) {
        p->rms = get_f64(&b, p->n_outputs);
        p->p2p = get_f64(&b, p->n_outputs);
        p->mean = get_f64(&b, p->n_outputs);
        double *fr = get_f64(&b, p->n_freqs), *am = get_f64(&b, p->n_freqs);
        if (fr && am) {
            memcpy(p->freq, fr, p->n_freqs * sizeof *fr);
            memcpy(p->amp, am, p->n_freqs * sizeof *am);
        }
        free(fr);
        free(am);
        if (p->n_outputs && p->n_poincare > (b.n - b.at) / sizeof(double) / p->n_outputs)
            b.bad = 1;
        else
            p->poincare = get_f64(&b, p->n_poincare * p->n_outputs);
        if (!v1) {
            uint64_t ns = get_u64(&b);
            get(&b, &p->spec_df, sizeof p->spec_df);
            if (ns > SPALL_SWEEP_SPECTRUM_BINS || ns * sizeof(float) > b.n - b.at)
                b.bad = 1;
            else if (ns) {
                p->spec = malloc((size_t)ns * sizeof *p->spec);
                if (!p->spec)
                    b.bad = 1;
                else {
                    get(&b, p->spec, (size_t)ns * sizeof *p->spec);
                    p->n_spec = (size_t)ns;
                }
            }
        }
    }
    if (b.at < b.n) p->y_final = get_f64(&b, p->n_state);
    if (b.bad || b.at != b.n) st = SPALL_EFORMAT;
done:
    free(buf);
    if (st) spall_sweep_point_free(p);
    return st;
}

void spall_sweep_point_free(spall_sweep_point *p)
{
    if (!p) return;
    free(p->rms);
    free(p->p2p);
    free(p->mean);
    free(p->poincare);
    free(p->y_final);
    free(p->spec);
    p->rms = p->p2p = p->mean = p->poincare = p->y_final = NULL;
    p->spec = NULL;
    p->n_spec = 0;
}

/* ---------------------------------------------------------------- manifest */

/* The manifest: everything that determines the results, as JSON, plus what the
 * assembly needs without the case file (axis values and texts, output names and units,
 * state names). The hash covers the case echo, the axis texts and the options that
 * change a point; shard numbers and thread counts are not part of it. */
const spall_sweep_switch spall_sweep_switches[SPALL_SWEEP_N_SWITCHES] = {
    {"kink_landing", offsetof(spall_case_solver, kink_landing)},
    {"kink_memory", offsetof(spall_case_solver, kink_memory)},
    {"fused", offsetof(spall_case_solver, fused)},
};

int spall_sweep_switch_value(const spall_case *c, size_t k)
{
    return *(const int *)((const char *)&c->solver + spall_sweep_switches[k].offset) != 0;
}

cJSON *spall_sweep_solver_json(const spall_case *base, const char *kernel)
{
    cJSON *sv = cJSON_CreateObject();
    if (!sv) return NULL;
    for (size_t k = 0; k < SPALL_SWEEP_N_SWITCHES; k++)
        cJSON_AddBoolToObject(sv, spall_sweep_switches[k].key, spall_sweep_switch_value(base, k));
    if (kernel)
        cJSON_AddStringToObject(sv, "kernel_used", kernel);
    else
        cJSON_AddNullToObject(sv, "kernel_used");
    return sv;
}

static cJSON *manifest_json(const spall_case *base, const spall_sweep_opts *o, uint64_t *hash_out)
{
    cJSON *root = cJSON_CreateObject();
    if (!root) return NULL;
    char *echo = NULL;
    if (spall_case_echo_string(base, &echo) != SPALL_OK || !echo) {
        cJSON_Delete(root);
        return NULL;
    }
    /* hash the values only: the echo without its comments (which name the file and the
     * lines of each key), so the same case from another path or with other comments is
     * the same sweep */
    uint64_t h = SPALL_FNV_INIT;
    for (const char *q = echo; *q;) {
        const char *e = strchr(q, '\n');
        size_t l = e ? (size_t)(e - q) : strlen(q);
        const char *sc = memchr(q, ';', l);
        size_t k = sc ? (size_t)(sc - q) : l;
        while (k && (q[k - 1] == ' ' || q[k - 1] == '\t' || q[k - 1] == '\r'))
            k--;
        if (k) {
            h = spall_sweep_fnv(h, q, k);
            h = spall_sweep_fnv(h, "\n", 1);
        }
        q += l + (e ? 1 : 0);
    }
    cJSON_AddStringToObject(root, "spall_sweep_manifest", "1");
    cJSON_AddNumberToObject(root, "n_total", (double)spall_sweep_count(o));
    cJSON_AddNumberToObject(root, "n_grid", (double)spall_sweep_grid_size(o));
    cJSON_AddBoolToObject(root, "continuation", o->continuation);
    cJSON_AddBoolToObject(root, "lyapunov", o->lyapunov);
    cJSON_AddNumberToObject(root, "lyapunov_periods", (double)o->lyapunov_periods);
    cJSON_AddStringToObject(root, "section", o->section);
    cJSON_AddStringToObject(root, "freq_output", o->freq_output);
    cJSON_AddNumberToObject(root, "n_freqs", (double)o->n_freqs);
    char opt[256];
    snprintf(opt, sizeof opt, "cont=%d lyap=%d/%zu sec=%s fout=%s nf=%zu", o->continuation,
             o->lyapunov, o->lyapunov_periods, o->section, o->freq_output, o->n_freqs);
    h = spall_sweep_fnv(h, opt, strlen(opt));
    cJSON *axes = cJSON_AddArrayToObject(root, "axes");
    for (size_t a = 0; a < o->n_axes; a++) {
        const spall_sweep_axis *ax = &o->axes[a];
        cJSON *e = cJSON_CreateObject();
        cJSON_AddItemToArray(axes, e);
        cJSON_AddStringToObject(e, "key", ax->key);
        cJSON_AddStringToObject(e, "column", ax->column);
        cJSON_AddStringToObject(e, "unit", ax->unit);
        cJSON_AddStringToObject(e, "display_unit", ax->display_unit);
        cJSON_AddNumberToObject(e, "display_factor", ax->display_factor);
        cJSON_AddBoolToObject(e, "numeric", ax->numeric);
        cJSON_AddItemToObject(e, "values", cJSON_CreateDoubleArray(ax->value, (int)ax->n));
        cJSON *tx = cJSON_AddArrayToObject(e, "texts");
        h = spall_sweep_fnv(h, ax->key, strlen(ax->key) + 1);
        for (size_t i = 0; i < ax->n; i++) {
            cJSON_AddItemToArray(tx, cJSON_CreateString(ax->text[i]));
            h = spall_sweep_fnv(h, ax->text[i], strlen(ax->text[i]) + 1);
        }
    }
    /* output and state names of the model of the base case */
    spall_bearing b;
    spall_model m;
    memset(&m, 0, sizeof m);
    if (spall_setup_bearing(base, &b) == SPALL_OK && spall_setup_model(base, &b, &m) == SPALL_OK) {
        cJSON *outs = cJSON_AddArrayToObject(root, "outputs");
        for (size_t i = 0; i < m.n_outputs; i++) {
            cJSON *e = cJSON_CreateObject();
            cJSON_AddStringToObject(e, "name", m.outputs[i].name);
            cJSON_AddStringToObject(e, "unit", m.outputs[i].unit);
            cJSON_AddItemToArray(outs, e);
        }
        cJSON *sn = cJSON_AddArrayToObject(root, "state");
        for (size_t i = 0; i < m.n_state; i++)
            cJSON_AddItemToArray(sn, cJSON_CreateString(m.state_names[i]));
        cJSON_AddStringToObject(root, "model", m.type->name);
        cJSON *sv = spall_sweep_solver_json(base, m.kernel);
        if (sv) cJSON_AddItemToObject(root, "solver", sv);
        spall_model_destroy(&m);
    }
    cJSON_AddStringToObject(root, "case", echo);
    cJSON_AddStringToObject(root, "case_source", base->source);
    free(echo);
    char hx[24];
    snprintf(hx, sizeof hx, "%016llx", (unsigned long long)h);
    cJSON_AddStringToObject(root, "hash", hx);
    if (hash_out) *hash_out = h;
    return root;
}

uint64_t spall_sweep_hash(const spall_case *base, const spall_sweep_opts *o)
{
    uint64_t h = 0;
    cJSON *j = manifest_json(base, o, &h);
    cJSON_Delete(j);
    return h;
}

spall_status spall_sweep_manifest_text(const spall_case *base, const spall_sweep_opts *o,
                                       char **out)
{
    cJSON *j = manifest_json(base, o, NULL);
    if (!j) return SPALL_ERROR(SPALL_ENOMEM, "sweep: cannot build the manifest");
    *out = cJSON_Print(j);
    cJSON_Delete(j);
    if (!*out) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    return SPALL_OK;
}
