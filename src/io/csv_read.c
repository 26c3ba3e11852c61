/* spall: CSV reader for one channel (see include/spall/record.h).
 *
 * Steps: read lines (from a FILE or a memory buffer, each at most 1 MiB); skip blank and
 * comment lines ('#' or '%'); on the first content line detect the delimiter (';' if
 * present, else tab, else ',', else runs of blanks) and whether it is a header (any cell
 * that is not a number); choose the column (by header name, by the name part of
 * "name [unit]", case-insensitively, or by 1-based number) and a time column (t / time);
 * then parse every data row, checking its cell count and that the used cells are finite
 * numbers; finally derive fs from the time column if there is one. With ';' or tab as the
 * delimiter a decimal comma is accepted ("1,25"). */
#include "io/io_impl.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define SPALL_CSV_MAXLINE (1u << 20) /* chosen: longer lines are not a signal table */
#define SPALL_CSV_MAXCOLS 4096       /* chosen */
#define SPALL_CSV_DT_RTOL 0.01       /* chosen: time steps within 1 % of the mean */

typedef struct src {
    FILE *fp;        /* when reading a file */
    const char *buf; /* when reading memory */
    size_t len, pos;
    char *line; /* owned working copy, NUL-terminated */
    size_t cap;
    long lineno;
    const char *name; /* for messages */
} src;

/* Next line into s->line (without '\n' / '\r\n'). 1 = got one, 0 = end, <0 = error reported. */
static int next_line(src *s, size_t *outlen)
{
    size_t n = 0;
    int got = 0;
    for (;;) {
        int c;
        if (s->fp) {
            c = getc(s->fp);
            if (c == EOF) {
                if (ferror(s->fp)) {
                    SPALL_ERROR(SPALL_EIO, "%s:%ld: read error: %s", s->name, s->lineno + 1,
                                strerror(errno));
                    return -1;
                }
                break;
            }
        } else {
            if (s->pos >= s->len) break;
            c = (unsigned char)s->buf[s->pos++];
        }
        got = 1;
        if (c == '\n') break;
        if (c == '\0') {
            SPALL_ERROR(SPALL_EFORMAT, "%s:%ld: binary data (a NUL byte): not a text CSV file",
                        s->name, s->lineno + 1);
            return -1;
        }
        if (n + 2 > s->cap) {
            if (s->cap >= SPALL_CSV_MAXLINE) {
                SPALL_ERROR(SPALL_EFORMAT, "%s:%ld: line longer than %u bytes: not a CSV table",
                            s->name, s->lineno + 1, SPALL_CSV_MAXLINE);
                return -1;
            }
            size_t nc = s->cap ? 2 * s->cap : 256;
            char *nl = realloc(s->line, nc);
            if (!nl) {
                SPALL_ERROR(SPALL_ENOMEM, "%s:%ld: out of memory", s->name, s->lineno + 1);
                return -1;
            }
            s->line = nl;
            s->cap = nc;
        }
        s->line[n++] = (char)c;
    }
    if (!got) return 0;
    if (!s->line) { /* empty last line */
        s->line = malloc(256);
        if (!s->line) {
            SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory", s->name);
            return -1;
        }
        s->cap = 256;
    }
    if (n > 0 && s->line[n - 1] == '\r') n--;
    s->line[n] = '\0';
    s->lineno++;
    *outlen = n;
    return 1;
}

static char *trim(char *p)
{
    while (*p == ' ' || *p == '\t')
        p++;
    size_t n = strlen(p);
    while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\t'))
        p[--n] = '\0';
    return p;
}

typedef struct cells {
    char **c;
    size_t n, cap;
} cells;

static int cells_push(cells *cs, char *p)
{
    if (cs->n == cs->cap) {
        size_t nc = cs->cap ? 2 * cs->cap : 16;
        char **np = realloc(cs->c, nc * sizeof *np);
        if (!np) return -1;
        cs->c = np;
        cs->cap = nc;
    }
    cs->c[cs->n++] = p;
    return 0;
}

/* Split line in place. delim 0 = runs of blanks. Double quotes group a cell ("" = "). */
static int split(char *line, char delim, cells *cs)
{
    cs->n = 0;
    char *p = line;
    if (delim == 0) {
        for (;;) {
            while (*p == ' ' || *p == '\t')
                p++;
            if (!*p) break;
            char *start = p;
            while (*p && *p != ' ' && *p != '\t')
                p++;
            if (*p) *p++ = '\0';
            if (cells_push(cs, start)) return -1;
        }
        return 0;
    }
    for (;;) {
        while (*p == ' ' || *p == '\t')
            p++;
        char *start = p;
        if (*p == '"') {
            char *w = p;
            p++;
            for (;;) {
                if (!*p) break;
                if (*p == '"') {
                    if (p[1] == '"') {
                        *w++ = '"';
                        p += 2;
                        continue;
                    }
                    p++;
                    break;
                }
                *w++ = *p++;
            }
            char *end = w;
            while (*p && *p != delim)
                p++; /* ignore anything between the quote and delim */
            int more = *p == delim;
            *end = '\0';
            if (more) p++;
            if (cells_push(cs, start)) return -1;
            if (!more) break;
            continue;
        }
        while (*p && *p != delim)
            p++;
        int more = *p == delim;
        if (more) *p++ = '\0';
        if (cells_push(cs, trim(start))) return -1;
        if (!more) break;
    }
    /* a trailing delimiter ("1,2,") leaves one empty last cell: drop it */
    if (cs->n > 1 && cs->c[cs->n - 1][0] == '\0') cs->n--;
    return 0;
}

/* Parse a whole cell as a number; decimal comma allowed when comma_ok. 0 = ok. */
static int parse_num(char *cell, int comma_ok, double *v)
{
    if (!*cell) return -1;
    if (comma_ok) {
        char *c = strchr(cell, ',');
        if (c && !strchr(c + 1, ',')) *c = '.';
    }
    char *end;
    errno = 0;
    *v = strtod(cell, &end);
    if (end == cell) return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    if (*end) return -1;
    return 0;
}

static int is_blank_or_comment(const char *l)
{
    while (*l == ' ' || *l == '\t')
        l++;
    return *l == '\0' || *l == '#' || *l == '%';
}

/* "x [m]" -> name "x", unit "m"; "x" -> "x", "". Writes into caller buffers. */
static void name_unit(const char *cell, char *name, size_t ncap, char *unit, size_t ucap)
{
    const char *lb = strrchr(cell, '[');
    size_t nl = strlen(cell);
    unit[0] = '\0';
    if (lb && nl > 0 && cell[nl - 1] == ']') {
        size_t ul = (size_t)(cell + nl - 1 - (lb + 1));
        if (ul >= ucap) ul = ucap - 1;
        memcpy(unit, lb + 1, ul);
        unit[ul] = '\0';
        nl = (size_t)(lb - cell);
        while (nl > 0 && (cell[nl - 1] == ' ' || cell[nl - 1] == '\t'))
            nl--;
        /* also "x (m)" is not parsed: brackets are the convention */
    }
    if (nl >= ncap) nl = ncap - 1;
    memcpy(name, cell, nl);
    name[nl] = '\0';
}

typedef struct colinfo {
    char **name; /* owned strings */
    char **unit;
    size_t n;
} colinfo;

static void colinfo_free(colinfo *ci)
{
    for (size_t j = 0; j < ci->n; j++) {
        free(ci->name[j]);
        free(ci->unit[j]);
    }
    free(ci->name);
    free(ci->unit);
}

static char *sdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p) memcpy(p, s, n);
    return p;
}

static double time_scale(const char *unit)
{
    if (!unit[0] || !strcmp(unit, "s")) return 1.0;
    if (!strcmp(unit, "ms")) return 1e-3;
    if (!strcmp(unit, "us") || !strcmp(unit, "\xc2\xb5s")) return 1e-6;
    return 0.0;
}

static void list_columns(const colinfo *ci, char *buf, size_t cap)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t j = 0; j < ci->n && used + 1 < cap; j++) {
        int w = snprintf(buf + used, cap - used, "%s%zu:\"%s\"", j ? ", " : "", j + 1, ci->name[j]);
        if (w < 0) break;
        used += (size_t)w;
    }
}

static spall_status csv_parse(src *s, const char *channel, spall_record **out)
{
    cells cs = {0};
    colinfo ci = {0};
    spall_dvec xs = {0}, ts = {0};
    spall_record *r = NULL;
    spall_status st = SPALL_OK;
    size_t len;
    int rc;
    char delim = 0;
    int header = 0;
    long first_line = 0;
    size_t col = 0;
    long tcol = -1;
    double tscale = 1.0;
    char listing[512];

    /* first content line */
    for (;;) {
        rc = next_line(s, &len);
        if (rc < 0) {
            st = spall_last_status();
            goto done;
        }
        if (rc == 0) {
            st = SPALL_ERROR(SPALL_EFORMAT, "%s: empty: no data rows (only blank or comment lines)",
                             s->name);
            goto done;
        }
        char *l = s->line;
        if (s->lineno == 1 && len >= 3 && (unsigned char)l[0] == 0xEF &&
            (unsigned char)l[1] == 0xBB && (unsigned char)l[2] == 0xBF)
            memmove(l, l + 3, len - 2);
        if (!is_blank_or_comment(l)) break;
    }
    first_line = s->lineno;
    if (strchr(s->line, ';'))
        delim = ';';
    else if (strchr(s->line, '\t'))
        delim = '\t';
    else if (strchr(s->line, ','))
        delim = ',';
    else
        delim = 0;
    int comma_ok = delim == ';' || delim == '\t';
    if (split(s->line, delim, &cs)) goto nomem;
    if (cs.n > SPALL_CSV_MAXCOLS) {
        st = SPALL_ERROR(SPALL_EFORMAT, "%s:%ld: %zu columns (at most %u)", s->name, s->lineno,
                         cs.n, SPALL_CSV_MAXCOLS);
        goto done;
    }
    ci.n = cs.n;
    ci.name = calloc(cs.n, sizeof *ci.name);
    ci.unit = calloc(cs.n, sizeof *ci.unit);
    if (!ci.name || !ci.unit) goto nomem;
    for (size_t j = 0; j < cs.n; j++) {
        double v;
        char tmp[256];
        snprintf(tmp, sizeof tmp, "%s", cs.c[j]);
        if (parse_num(tmp, comma_ok, &v) != 0) header = 1;
    }
    for (size_t j = 0; j < cs.n; j++) {
        char nm[128], un[32];
        if (header) {
            name_unit(cs.c[j], nm, sizeof nm, un, sizeof un);
        } else {
            snprintf(nm, sizeof nm, "%zu", j + 1);
            un[0] = '\0';
        }
        ci.name[j] = sdup(nm);
        ci.unit[j] = sdup(un);
        if (!ci.name[j] || !ci.unit[j]) goto nomem;
    }
    /* time column */
    if (header) {
        for (size_t j = 0; j < ci.n; j++) {
            if (!strcasecmp(ci.name[j], "t") || !strcasecmp(ci.name[j], "time")) {
                tscale = time_scale(ci.unit[j]);
                if (tscale == 0.0) {
                    st = SPALL_ERROR(SPALL_EUNITS,
                                     "%s:%ld: time column \"%s\" has unit \"%s\": use s, ms or us",
                                     s->name, first_line, ci.name[j], ci.unit[j]);
                    goto done;
                }
                tcol = (long)j;
                break;
            }
        }
    }
    /* channel */
    list_columns(&ci, listing, sizeof listing);
    if (!channel || !channel[0]) {
        size_t ndata = ci.n - (tcol >= 0 ? 1 : 0);
        if (ndata != 1) {
            st = SPALL_ERROR(SPALL_ENOTFOUND,
                             "%s: %zu data columns; choose one with a channel (name or "
                             "1-based number): %s",
                             s->name, ndata, listing);
            goto done;
        }
        col = (tcol == 0 && ci.n > 1) ? 1 : 0;
    } else {
        long found = -1;
        for (size_t j = 0; j < ci.n && found < 0 && header; j++)
            if (!strcmp(ci.name[j], channel)) found = (long)j;
        for (size_t j = 0; j < ci.n && found < 0 && header; j++)
            if (!strcasecmp(ci.name[j], channel)) found = (long)j;
        if (found < 0 && header) { /* the full header text, "x [m]" */
            char nm[128], un[32];
            name_unit(channel, nm, sizeof nm, un, sizeof un);
            for (size_t j = 0; j < ci.n && found < 0; j++)
                if (!strcmp(ci.name[j], nm) && (!un[0] || !strcmp(ci.unit[j], un))) found = (long)j;
        }
        if (found < 0) {
            char *end;
            long k = strtol(channel, &end, 10);
            if (*channel && !*end) {
                if (k < 1 || (size_t)k > ci.n) {
                    st = SPALL_ERROR(SPALL_ENOTFOUND,
                                     "%s: column %ld does not exist: the file has %zu column%s "
                                     "(1..%zu): %s",
                                     s->name, k, ci.n, ci.n == 1 ? "" : "s", ci.n, listing);
                    goto done;
                }
                found = k - 1;
            }
        }
        if (found < 0) {
            st = SPALL_ERROR(SPALL_ENOTFOUND, "%s: no column \"%s\"%s; columns: %s", s->name,
                             channel, header ? "" : " (the file has no header line)", listing);
            goto done;
        }
        col = (size_t)found;
    }
    /* data rows */
    int have_row = !header; /* a headerless first line is data */
    for (;;) {
        if (!have_row) {
            rc = next_line(s, &len);
            if (rc < 0) {
                st = spall_last_status();
                goto done;
            }
            if (rc == 0) break;
            if (is_blank_or_comment(s->line)) continue;
            if (split(s->line, delim, &cs)) goto nomem;
        }
        have_row = 0;
        if (cs.n != ci.n) {
            st = SPALL_ERROR(SPALL_EFORMAT, "%s:%ld: %zu cell%s, but line %ld has %zu (ragged row)",
                             s->name, s->lineno, cs.n, cs.n == 1 ? "" : "s", first_line, ci.n);
            goto done;
        }
        double v;
        if (parse_num(cs.c[col], comma_ok, &v) != 0 || !isfinite(v)) {
            st = SPALL_ERROR(SPALL_EPARSE,
                             "%s:%ld: column %zu (\"%s\"): \"%s\" is not a finite number", s->name,
                             s->lineno, col + 1, ci.name[col], cs.c[col]);
            goto done;
        }
        if (xs.n == SPALL_RECORD_MAX_SAMPLES) {
            st = SPALL_ERROR(SPALL_ERANGE,
                             "%s:%ld: more than the %zu samples a record may hold (its analysis "
                             "would need about %.1f GB): cut the record into parts",
                             s->name, s->lineno, (size_t)SPALL_RECORD_MAX_SAMPLES,
                             150e-9 * (double)SPALL_RECORD_MAX_SAMPLES);
            goto done;
        }
        if (spall_dvec_push(&xs, v)) {
            st = SPALL_ENOMEM;
            goto done;
        }
        if (tcol >= 0) {
            double t;
            if (parse_num(cs.c[tcol], comma_ok, &t) != 0 || !isfinite(t)) {
                st = SPALL_ERROR(SPALL_EPARSE,
                                 "%s:%ld: time column %ld (\"%s\"): \"%s\" is not a finite number",
                                 s->name, s->lineno, tcol + 1, ci.name[tcol], cs.c[tcol]);
                goto done;
            }
            t *= tscale;
            if (ts.n > 0 && !(t > ts.v[ts.n - 1])) {
                st = SPALL_ERROR(SPALL_EFORMAT,
                                 "%s:%ld: time %.17g s is not after the previous %.17g s", s->name,
                                 s->lineno, t, ts.v[ts.n - 1]);
                goto done;
            }
            if (spall_dvec_push(&ts, t)) {
                st = SPALL_ENOMEM;
                goto done;
            }
        }
    }
    if (xs.n == 0) {
        st = SPALL_ERROR(SPALL_EFORMAT, "%s: no data rows after the header (line %ld)", s->name,
                         first_line);
        goto done;
    }
    r = spall_record_alloc("csv", ci.name[col], ci.unit[col]);
    if (!r) {
        st = SPALL_ENOMEM;
        goto done;
    }
    if (tcol >= 0 && ts.n >= 2) {
        double dt = (ts.v[ts.n - 1] - ts.v[0]) / (double)(ts.n - 1);
        for (size_t i = 1; i < ts.n; i++) {
            double d = ts.v[i] - ts.v[i - 1];
            if (fabs(d - dt) > SPALL_CSV_DT_RTOL * dt) {
                st = SPALL_ERROR(SPALL_EFORMAT,
                                 "%s: time column \"%s\" is not uniformly sampled: step %.9g s at "
                                 "data row %zu, mean step %.9g s (tolerance 1 %%)",
                                 s->name, ci.name[tcol], d, i + 1, dt);
                goto done;
            }
        }
        r->fs = 1.0 / dt;
        r->t0 = ts.v[0];
    } else if (tcol >= 0) {
        r->t0 = ts.v[0];
    }
    r->x = xs.v;
    r->n = xs.n;
    xs.v = NULL;
    *out = r;
    r = NULL;
    goto done;
nomem:
    st = SPALL_ERROR(SPALL_ENOMEM, "%s:%ld: out of memory", s->name, s->lineno);
done:
    spall_record_free(r);
    free(cs.c);
    colinfo_free(&ci);
    spall_dvec_free(&xs);
    spall_dvec_free(&ts);
    free(s->line);
    s->line = NULL;
    return st;
}

spall_status spall_csv_read_buf(const char *buf, size_t len, const char *name, const char *channel,
                                spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_csv_read_buf: out is NULL");
    *out = NULL;
    if (!buf && len) return SPALL_ERROR(SPALL_EINVAL, "spall_csv_read_buf: buf is NULL");
    src s = {0};
    s.buf = buf ? buf : "";
    s.len = len;
    s.name = name ? name : "(buffer)";
    return csv_parse(&s, channel, out);
}

spall_status spall_csv_read(const char *path, const char *channel, spall_record **out)
{
    if (!out) return SPALL_ERROR(SPALL_EINVAL, "spall_csv_read: out is NULL");
    *out = NULL;
    if (!path) return SPALL_ERROR(SPALL_EINVAL, "spall_csv_read: path is NULL");
    FILE *fp = fopen(path, "rb");
    if (!fp) return SPALL_ERROR(SPALL_EIO, "cannot open %s: %s", path, strerror(errno));
    src s = {0};
    s.fp = fp;
    s.name = path;
    spall_status st = csv_parse(&s, channel, out);
    fclose(fp);
    return st;
}
