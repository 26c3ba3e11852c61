/* spall: case files (see include/spall/case.h and docs/parts/case.md).
 *
 * Parsing is inih's ini_parse_stream with our own line reader. The reader numbers the
 * lines (the Debian inih is built without INI_HANDLER_LINENO), strips leading blanks (so
 * that inih's multi-line continuation never swallows an indented key), rejects NUL bytes
 * and over-long lines, and sees every [section] header: that is how a repeated [defect]
 * starts a new defect, even an empty one, since inih calls the handler only per key.
 * The handler looks the key up in the descriptor table (descriptors.c), parses the value
 * with its type and dimension, checks the range and records where the key was set.
 * Only the first error (by line) is reported, once, as "file:line: message". */
#include "spall/case.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "case/case_impl.h"
#include "case/units_impl.h"

#define SPALL_CASE_MAX_BYTES (1 << 20) /* chosen: 1 MiB; case files are a few kB */

#define MSG 768

/* ------------------------------------------------------------------ table helpers */

size_t spall_case_key_count(void)
{
    return spall_case_n_keys_;
}

const spall_case_key *spall_case_key_get(size_t i)
{
    return i < spall_case_n_keys_ ? &spall_case_keys_[i] : NULL;
}

static int is_defect_key(const spall_case_key *k)
{
    return strcmp(k->section, "defect") == 0;
}

/* Index of k among the keys of its class (defect keys or the others): its origin slot. */
/* The slot of each key among the keys of its kind (case or defect), and the default
 * case and defect, computed once (pthread_once): spall_case_init and each [defect] header
 * copy them instead of counting and parsing every default again (the case fuzzer ran at
 * 700 inputs/s before, most of it here). */
#define SLOT_CACHE_MAX 1024 /* chosen: more keys than the table will ever have */
static size_t slot_cache[SLOT_CACHE_MAX];
static pthread_once_t case_once = PTHREAD_ONCE_INIT;
static int slots_ready = 0;
static void case_tables_make(void);

static size_t key_slot(const spall_case_key *k)
{
    size_t idx = (size_t)(k - spall_case_keys_);
    if (slots_ready && idx < SLOT_CACHE_MAX) return slot_cache[idx];
    size_t i, slot = 0;
    int dk = is_defect_key(k);
    for (i = 0; i < spall_case_n_keys_ && &spall_case_keys_[i] != k; i++)
        if (is_defect_key(&spall_case_keys_[i]) == dk) slot++;
    return slot;
}

static const spall_case_key *find_in_section(const char *section, const char *key)
{
    size_t i;
    for (i = 0; i < spall_case_n_keys_; i++)
        if (strcmp(spall_case_keys_[i].section, section) == 0 && strcmp(spall_case_keys_[i].key, key) == 0)
            return &spall_case_keys_[i];
    return NULL;
}

static int section_known(const char *s)
{
    size_t i;
    for (i = 0; spall_case_sections_[i]; i++)
        if (strcmp(spall_case_sections_[i], s) == 0) return 1;
    return 0;
}

static void *value_ptr(spall_case *c, const spall_case_key *k, int d)
{
    char *base = is_defect_key(k) ? (char *)&c->defects[d < 0 ? 0 : d] : (char *)c;
    return base + k->offset;
}

static const void *value_cptr(const spall_case *c, const spall_case_key *k, int d)
{
    const char *base = is_defect_key(k) ? (const char *)&c->defects[d < 0 ? 0 : d] : (const char *)c;
    return base + k->offset;
}

static spall_case_origin *origin_ptr(spall_case *c, const spall_case_key *k, int d)
{
    /* d < 0 never comes with a defect key; the clamp keeps the compiler's bounds check quiet */
    return is_defect_key(k) ? &c->defects[d < 0 ? 0 : d].origin[key_slot(k)] : &c->origin[key_slot(k)];
}

static const spall_case_origin *origin_cptr(const spall_case *c, const spall_case_key *k, int d)
{
    /* d < 0 never comes with a defect key; the clamp keeps the compiler's bounds check quiet */
    return is_defect_key(k) ? &c->defects[d < 0 ? 0 : d].origin[key_slot(k)] : &c->origin[key_slot(k)];
}

/* "bearing.pitch_diameter", "defect.width" (defect 1), "defect2.width". */
static void key_name(const spall_case_key *k, int d, char *buf, size_t n)
{
    if (is_defect_key(k) && d > 0)
        snprintf(buf, n, "defect%d.%s", d + 1, k->key);
    else
        snprintf(buf, n, "%s.%s", k->section, k->key);
}

/* Nearest of a list of names by edit distance (NULL when none is close). */
static const char *nearest(const char *word, const char *const *names, size_t count)
{
    size_t i, best = (size_t)-1, len = strlen(word);
    const char *out = NULL;
    for (i = 0; i < count; i++) {
        size_t dist;
        if (!names[i]) break;
        dist = spall_edit_distance(word, names[i]);
        if (len >= 3 && (strstr(names[i], word) || strstr(word, names[i]))) dist = 1; /* angle ~ load_angle */
        if (dist < best) {
            best = dist;
            out = names[i];
        }
    }
    if (out && best > (len / 2 > 2 ? len / 2 : 2)) return NULL;
    return out;
}

/* Nearest key in a section (NULL when none is close). */
static const char *nearest_key(const char *section, const char *key)
{
    const char *names[SPALL_CASE_MAX_KEYS + SPALL_CASE_MAX_DEFECT_KEYS];
    size_t i, n = 0;
    for (i = 0; i < spall_case_n_keys_; i++)
        if (strcmp(spall_case_keys_[i].section, section) == 0) names[n++] = spall_case_keys_[i].key;
    return nearest(key, names, n);
}

/* Append "valid keys in [s]: a, b, c" */
static void list_keys(const char *section, char *buf, size_t n)
{
    size_t i, used = strlen(buf);
    int first = 1;
    used += (size_t)snprintf(buf + used, n > used ? n - used : 0, "valid keys in [%s]:", section);
    for (i = 0; i < spall_case_n_keys_ && used < n; i++) {
        if (strcmp(spall_case_keys_[i].section, section) != 0) continue;
        used += (size_t)snprintf(buf + used, n - used, "%s %s", first ? "" : ",", spall_case_keys_[i].key);
        first = 0;
    }
}

/* The section that holds `key`, other than `not_in` (NULL if none). */
static const char *section_of(const char *key, const char *not_in)
{
    size_t i;
    for (i = 0; i < spall_case_n_keys_; i++)
        if (strcmp(spall_case_keys_[i].key, key) == 0 && (!not_in || strcmp(spall_case_keys_[i].section, not_in) != 0))
            return spall_case_keys_[i].section;
    return NULL;
}

/* Message for an unknown key in a known section. */
static void unknown_key_msg(const char *section, const char *key, char *buf, size_t n)
{
    const char *near = nearest_key(section, key);
    const char *other = section_of(key, section);
    size_t used;
    snprintf(buf, n, "unknown key '%s' in [%s]; ", key, section);
    used = strlen(buf);
    if (other && near)
        snprintf(buf + used, n - used, "did you mean '%s'? ('%s' belongs in [%s])", near, key, other);
    else if (other)
        snprintf(buf + used, n - used, "'%s' belongs in [%s]", key, other);
    else if (near)
        snprintf(buf + used, n - used, "did you mean '%s'?", near);
    else
        list_keys(section, buf, n);
}

static void unknown_section_msg(const char *section, char *buf, size_t n)
{
    size_t count = 0;
    const char *near;
    size_t used;
    while (spall_case_sections_[count]) count++;
    near = nearest(section, spall_case_sections_, count);
    snprintf(buf, n, "unknown section [%s]; ", section);
    used = strlen(buf);
    if (near) {
        snprintf(buf + used, n - used, "did you mean [%s]?", near);
    } else {
        size_t i;
        used += (size_t)snprintf(buf + used, n - used, "valid sections:");
        for (i = 0; spall_case_sections_[i] && used < n; i++)
            used += (size_t)snprintf(buf + used, n - used, "%s [%s]", i ? "," : "", spall_case_sections_[i]);
    }
}

/* ------------------------------------------------------------------ values */

/* Display unit of a key and its factor to SI (the SI unit and 1 when none). */
const char *spall_case_display_unit_(const spall_case_key *k, double *factor)
{
    char msg[128];
    *factor = 1;
    if (k->unit && spall_units_parse_msg("1", k->dim, 0, k->unit, "unit", factor, msg, sizeof msg) == SPALL_OK)
        return k->unit;
    *factor = 1;
    return spall_dim_si_unit(k->dim);
}

static _Thread_local int bound_digits = 6; /* significant digits of range bounds in messages */

static void fmt_bound(double v, char *buf, size_t n)
{
    if (isinf(v))
        snprintf(buf, n, v > 0 ? "inf" : "-inf");
    else
        snprintf(buf, n, "%.*g", bound_digits, v);
}

/* "(0, 10] m" for a key's range, in its display unit. Empty for non-numeric types. */
void spall_case_range_text_(const spall_case_key *k, char *buf, size_t n)
{
    char lo[32], hi[32];
    double f = 1;
    const char *u = "";
    int closed_hi;
    buf[0] = '\0';
    if (k->type != SPALL_CASE_DOUBLE && k->type != SPALL_CASE_INT && k->type != SPALL_CASE_ANGLES) return;
    if (k->type != SPALL_CASE_INT) u = spall_case_display_unit_(k, &f);
    if (k->type == SPALL_CASE_INT) {
        snprintf(lo, sizeof lo, "%.0f", k->min);
        snprintf(hi, sizeof hi, "%.0f", k->max);
    } else {
        fmt_bound(k->min / f, lo, sizeof lo);
        fmt_bound(k->max / f, hi, sizeof hi);
    }
    closed_hi = !(k->flags & SPALL_KEY_MAX_OPEN) && (!isinf(k->max) || (k->flags & SPALL_KEY_ALLOW_INF));
    snprintf(buf, n, "%c%s, %s%c%s%s", (k->flags & SPALL_KEY_MIN_OPEN) ? '(' : '[', lo, hi, closed_hi ? ']' : ')',
             u[0] ? " " : "", u);
}

static int in_range(const spall_case_key *k, double v)
{
    if (isnan(v)) return 0;
    if ((k->flags & SPALL_KEY_MIN_OPEN) ? !(v > k->min) : !(v >= k->min)) return 0;
    if (isinf(v) && v > 0) return (k->flags & SPALL_KEY_ALLOW_INF) != 0;
    if ((k->flags & SPALL_KEY_MAX_OPEN) ? !(v < k->max) : !(v <= k->max)) return 0;
    return 1;
}

static int ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}

static void names_list(const char *const *names, char *buf, size_t n)
{
    size_t i, used = 0;
    buf[0] = '\0';
    for (i = 0; names[i] && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? ", " : "", names[i]);
}

/* Parse `text` for key k (full name `name`) into dst. Returns a status with msg. */
static spall_status parse_value(const spall_case_key *k, const char *name, const char *text, void *dst,
                                int *n_angles, char *msg, size_t n)
{
    char range[96];
    spall_case_range_text_(k, range, sizeof range);
    switch (k->type) {
    case SPALL_CASE_DOUBLE: {
        double v, f;
        unsigned fl = (k->flags & SPALL_KEY_ALLOW_INF) ? SPALL_UNITS_ALLOW_INF : 0;
        spall_status st = spall_units_parse_msg(text, k->dim, fl, NULL, name, &v, msg, n);
        const char *u;
        if (st != SPALL_OK) return st;
        if (!in_range(k, v)) {
            char got[40];
            u = spall_case_display_unit_(k, &f);
            spall_units_format_double(v / f, got, sizeof got);
            /* enough digits that a value just past a bound never shows as the bound itself
             * (954930 rpm against the 1e5 rad/s = 954929.66 rpm limit) */
            for (int p = 6; p <= 17; p++) {
                char lo[40], hi[40];
                bound_digits = p;
                fmt_bound(k->min / f, lo, sizeof lo);
                fmt_bound(k->max / f, hi, sizeof hi);
                /* a bound shown rounded onto the value itself needs more digits */
                int lo_bad = !strcmp(got, lo) && strtod(lo, NULL) != k->min / f;
                int hi_bad = !strcmp(got, hi) && strtod(hi, NULL) != k->max / f;
                if (!lo_bad && !hi_bad) break;
            }
            spall_case_range_text_(k, range, sizeof range);
            bound_digits = 6;
            snprintf(msg, n, "%s = '%s' (= %s%s%s) is out of range; valid: %s", name, text, got,
                     u[0] ? " " : "", u, range);
            return SPALL_ERANGE;
        }
        *(double *)dst = v;
        return SPALL_OK;
    }
    case SPALL_CASE_INT: {
        double v;
        spall_status st = spall_units_parse_msg(text, SPALL_DIM_COUNT, 0, NULL, name, &v, msg, n);
        if (st != SPALL_OK) return st;
        if (!in_range(k, v)) {
            snprintf(msg, n, "%s = %s is out of range; valid: %s", name, text, range);
            return SPALL_ERANGE;
        }
        *(int *)dst = (int)v;
        return SPALL_OK;
    }
    case SPALL_CASE_BOOL: {
        static const char *const t[] = {"true", "yes", "on", "1"}, *const f[] = {"false", "no", "off", "0"};
        size_t i;
        for (i = 0; i < 4; i++) {
            if (ieq(text, t[i])) {
                *(int *)dst = 1;
                return SPALL_OK;
            }
            if (ieq(text, f[i])) {
                *(int *)dst = 0;
                return SPALL_OK;
            }
        }
        snprintf(msg, n, "%s = '%s' is not a boolean; use true or false (also yes/no, on/off, 1/0)", name, text);
        return SPALL_EPARSE;
    }
    case SPALL_CASE_ENUM: {
        size_t i, count = 0;
        char list[256];
        const char *near;
        for (i = 0; k->names[i]; i++) {
            if (ieq(text, k->names[i])) {
                *(int *)dst = (int)i;
                return SPALL_OK;
            }
            count++;
        }
        names_list(k->names, list, sizeof list);
        near = nearest(text, k->names, count);
        if (near)
            snprintf(msg, n, "%s = '%s' is not valid; did you mean '%s'? valid: %s", name, text, near, list);
        else
            snprintf(msg, n, "%s = '%s' is not valid; valid: %s", name, text, list);
        return SPALL_EINVAL;
    }
    case SPALL_CASE_STRING: {
        size_t i, len = strlen(text);
        if (len == 0 || len >= SPALL_CASE_NAME_LEN) {
            snprintf(msg, n, "%s = '%s': a name of 1 to %d characters is needed", name, text, SPALL_CASE_NAME_LEN - 1);
            return SPALL_EINVAL;
        }
        for (i = 0; i < len; i++) {
            unsigned char ch = (unsigned char)text[i];
            if (!(isalnum(ch) || ch == '-' || ch == '_' || ch == '.' || ch == '+' || ch == '/')) {
                snprintf(msg, n, "%s = '%s': character '%c' not allowed in a name (use letters, digits, - _ . + /)",
                         name, text, isprint(ch) ? ch : '?');
                return SPALL_EINVAL;
            }
        }
        memcpy(dst, text, len + 1);
        return SPALL_OK;
    }
    case SPALL_CASE_ANGLES: {
        /* Comma-separated angles; a unit on the last entry applies to the bare ones. */
        double tmp[SPALL_CASE_MAX_ANGLES];
        char items[SPALL_CASE_MAX_ANGLES][64];
        const char *p = text, *last_unit = NULL;
        int cnt = 0, i;
        for (;;) {
            const char *q = strchr(p, ',');
            size_t len = q ? (size_t)(q - p) : strlen(p);
            if (cnt == SPALL_CASE_MAX_ANGLES) {
                snprintf(msg, n, "%s: more than %d angles", name, SPALL_CASE_MAX_ANGLES);
                return SPALL_ERANGE;
            }
            while (len && isspace((unsigned char)*p)) {
                p++;
                len--;
            }
            while (len && isspace((unsigned char)p[len - 1])) len--;
            if (len == 0 || len >= sizeof items[0]) {
                snprintf(msg, n, "%s = '%s': entry %d is %s; give comma-separated angles like '0, 120, 240 deg'",
                         name, text, cnt + 1, len ? "too long" : "empty");
                return SPALL_EPARSE;
            }
            memcpy(items[cnt], p, len);
            items[cnt][len] = '\0';
            cnt++;
            if (!q) break;
            p = q + 1;
        }
        {
            /* the unit of the last entry, if it has one */
            const char *s = items[cnt - 1];
            if (*s == '+' || *s == '-') s++;
            while (*s && (isdigit((unsigned char)*s) || *s == '.' || *s == 'e' || *s == 'E' ||
                          ((*s == '+' || *s == '-') && (s[-1] == 'e' || s[-1] == 'E'))))
                s++;
            while (*s == ' ') s++;
            if (*s) last_unit = s;
        }
        for (i = 0; i < cnt; i++) {
            char item_name[96];
            spall_status st;
            snprintf(item_name, sizeof item_name, "%s entry %d", name, i + 1);
            st = spall_units_parse_msg(items[i], SPALL_DIM_ANGLE, 0, last_unit, item_name, &tmp[i], msg, n);
            if (st != SPALL_OK) return st;
            if (!in_range(k, tmp[i])) {
                snprintf(msg, n, "%s entry %d = '%s' is out of range; valid: %s", name, i + 1, items[i], range);
                return SPALL_ERANGE;
            }
        }
        memcpy(dst, tmp, (size_t)cnt * sizeof tmp[0]);
        *n_angles = cnt;
        return SPALL_OK;
    }
    }
    snprintf(msg, n, "%s: internal error, unknown type", name);
    return SPALL_EINTERNAL;
}

/* Restore key k (defect d) to its default, unset. */
static void set_default(spall_case *c, const spall_case_key *k, int d)
{
    void *dst = value_ptr(c, k, d);
    spall_case_origin *o = origin_ptr(c, k, d);
    char msg[MSG];
    int na = 0;
    o->kind = SPALL_ORIGIN_DEFAULT;
    o->line = 0;
    switch (k->type) {
    case SPALL_CASE_DOUBLE: *(double *)dst = 0; break;
    case SPALL_CASE_STRING: ((char *)dst)[0] = '\0'; break;
    case SPALL_CASE_ANGLES: c->defects[d].n_angles = 0; break;
    default: *(int *)dst = 0; break;
    }
    if (k->def) {
        char name[96];
        key_name(k, d, name, sizeof name);
        (void)parse_value(k, name, k->def, dst, &na, msg, sizeof msg); /* defaults are tested */
    }
}

static spall_case case_proto; /* the default case, no defect; and defects[0] = the default defect */

static void case_tables_make(void)
{
    size_t i, nc = 0, nd = 0;
    for (i = 0; i < spall_case_n_keys_ && i < SLOT_CACHE_MAX; i++)
        slot_cache[i] = is_defect_key(&spall_case_keys_[i]) ? nd++ : nc++;
    slots_ready = spall_case_n_keys_ <= SLOT_CACHE_MAX;
    spall_case *c = &case_proto;
    memset(c, 0, sizeof *c);
    for (i = 0; i < spall_case_n_keys_; i++)
        if (!is_defect_key(&spall_case_keys_[i])) set_default(c, &spall_case_keys_[i], -1);
    snprintf(c->override_label, sizeof c->override_label, "--set");
    for (i = 0; i < spall_case_n_keys_; i++)
        if (is_defect_key(&spall_case_keys_[i])) set_default(c, &spall_case_keys_[i], 0);
}

static void defect_init(spall_case *c, int d)
{
    pthread_once(&case_once, case_tables_make);
    c->defects[d] = case_proto.defects[0];
}

void spall_case_init(spall_case *c)
{
    pthread_once(&case_once, case_tables_make);
    *c = case_proto;
    memset(c->defects, 0, sizeof c->defects);
}

/* "run.ini:12", "--set" or "default". */
static void where_text(const spall_case *c, const spall_case_origin *o, char *buf, size_t n)
{
    if (o->kind == SPALL_ORIGIN_FILE)
        snprintf(buf, n, "%s:%d", c->source, o->line);
    else if (o->kind == SPALL_ORIGIN_OVERRIDE)
        snprintf(buf, n, "%s", c->override_label);
    else
        snprintf(buf, n, "default");
}

/* ------------------------------------------------------------------ the INI reader */

typedef struct parse_state {
    spall_case *c;
    FILE *f;          /* file source, or NULL */
    const char *text; /* string source        */
    size_t pos;
    size_t nread;       /* bytes read so far (bounded by SPALL_CASE_MAX_BYTES)   */
    int over;           /* the source went past SPALL_CASE_MAX_BYTES             */
    int line;
    int cur_defect;     /* index of the current [defect], -1 elsewhere */
    int section_ok;     /* the current section is known               */
    int saw_section;    /* at least one header seen                   */
    int err_line;       /* first error of ours (0 = none)             */
    spall_status err;
    char msg[MSG];
    char line_text[256]; /* text of the current line, for messages    */
} parse_state;

static void state_error(parse_state *s, spall_status st, const char *fmt, const char *detail)
{
    if (s->err_line) return; /* keep the first */
    s->err_line = s->line;
    s->err = st;
    snprintf(s->msg, sizeof s->msg, fmt, detail);
}

/* Read one physical line (any length) into buf; returns its length, or -1 at EOF.
 * A line ends at LF, CR LF or a lone CR (classic Mac OS line ends). *nul is set when the
 * line contained a NUL byte (binary data). At most SPALL_CASE_MAX_BYTES are read from a
 * source in all (s->over then set): a stream such as /dev/zero or a pipe without end is
 * bounded like a regular file. */
static long read_line(parse_state *s, char *buf, size_t n, int *nul, int *too_long)
{
    size_t len = 0;
    int ch, any = 0;
    *nul = 0;
    *too_long = 0;
    for (;;) {
        if (s->over) break;
        if (s->f) {
            ch = getc(s->f);
            if (ch == EOF) break;
        } else {
            ch = (unsigned char)s->text[s->pos];
            if (ch == 0) break;
            s->pos++;
        }
        if (++s->nread > SPALL_CASE_MAX_BYTES) {
            s->over = 1;
            break;
        }
        any = 1;
        if (ch == '\n') break;
        if (ch == '\r') { /* CR LF or a lone CR */
            if (s->f) {
                int nx = getc(s->f);
                if (nx == '\n')
                    s->nread++;
                else if (nx != EOF)
                    ungetc(nx, s->f);
            } else if (s->text[s->pos] == '\n') {
                s->pos++;
                s->nread++;
            }
            break;
        }
        if (ch == 0) *nul = 1;
        if (len + 1 < n)
            buf[len++] = (char)ch;
        else
            *too_long = 1;
    }
    buf[len] = '\0';
    return any ? (long)len : -1;
}

static char *trim(char *p)
{
    size_t len;
    while (isspace((unsigned char)*p)) p++;
    len = strlen(p);
    while (len && isspace((unsigned char)p[len - 1])) p[--len] = '\0';
    return p;
}

static void begin_section(parse_state *s, char *name)
{
    spall_case *c = s->c;
    s->saw_section = 1;
    s->cur_defect = -1;
    s->section_ok = section_known(name);
    if (!s->section_ok) {
        char m[MSG];
        unknown_section_msg(name, m, sizeof m);
        state_error(s, SPALL_ENOTFOUND, "%s", m);
        return;
    }
    if (strcmp(name, "defect") == 0) {
        if (c->defect_count >= SPALL_CASE_MAX_DEFECTS) {
            char m[64];
            snprintf(m, sizeof m, "%d", SPALL_CASE_MAX_DEFECTS);
            state_error(s, SPALL_ERANGE, "too many [defect] sections (at most %s)", m);
            s->section_ok = 0;
            return;
        }
        defect_init(c, c->defect_count);
        c->defects[c->defect_count].header_line = s->line;
        s->cur_defect = c->defect_count++;
    }
}

/* The ini_reader: one physical line per call. */
static char *reader(char *str, int num, void *stream)
{
    parse_state *s = stream;
    char buf[4096], *p;
    int nul, too_long;
    long len;
    if (s->err_line) return NULL; /* stop at our first error */
    len = read_line(s, buf, sizeof buf, &nul, &too_long);
    if (s->over) {
        char m[32];
        snprintf(m, sizeof m, "%d", SPALL_CASE_MAX_BYTES);
        s->line++;
        state_error(s, SPALL_EFORMAT,
                    "more than %s bytes read: too large for a case file (is it a data file or "
                    "an endless stream such as /dev/zero?)",
                    m);
        return NULL;
    }
    if (len < 0) return NULL;
    s->line++;
    p = buf;
    if (s->line == 1 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF)
        p += 3; /* UTF-8 byte-order mark (inih would strip it too; we must see the header) */
    while (*p == ' ' || *p == '\t' || *p == '\r') p++;
    {
        size_t l = strlen(p);
        while (l && (p[l - 1] == '\r' || p[l - 1] == ' ' || p[l - 1] == '\t')) p[--l] = '\0';
    }
    snprintf(s->line_text, sizeof s->line_text, "%s", p);
    if (nul) {
        state_error(s, SPALL_EFORMAT, "%s", "binary data (a NUL byte): not a text case file");
        return NULL;
    }
    if (too_long || strlen(p) + 1 >= (size_t)num) {
        if (*p != ';' && *p != '#') {
            char m[32];
            snprintf(m, sizeof m, "%d", num - 2);
            state_error(s, SPALL_EPARSE, "line too long (at most %s characters)", m);
            str[0] = '\0';
            return str;
        }
        p[num - 2] = '\0'; /* a long comment: harmless */
    }
    if (*p == '[') {
        char *end = strchr(p, ']');
        if (end) {
            char name[256];
            size_t l = (size_t)(end - p - 1);
            if (l >= sizeof name) l = sizeof name - 1;
            memcpy(name, p + 1, l);
            name[l] = '\0';
            begin_section(s, trim(name));
            const char *rest = end + 1;
            while (*rest == ' ' || *rest == '\t') rest++;
            if (*rest && *rest != ';' && *rest != '#') {
                /* "[operating] speed = 5 rpm": inih would drop the text after ']' */
                state_error(s, SPALL_EPARSE,
                            "text after the section header: '%s'; put each 'key = value' on "
                            "a line of its own",
                            rest);
                return NULL;
            }
        } else {
            s->section_ok = 0; /* inih reports the syntax error */
        }
    }
    snprintf(str, (size_t)num, "%s", p);
    return str;
}

static int handler(void *user, const char *section_raw, const char *name, const char *value)
{
    parse_state *s = user;
    spall_case *c = s->c;
    const spall_case_key *k;
    char section[64], full[96], m[MSG];
    spall_case_origin *o;
    int d, na = 0;
    spall_status st;
    if (s->err_line) return 1;
    snprintf(section, sizeof section, "%s", section_raw);
    {
        char *t = trim(section);
        memmove(section, t, strlen(t) + 1);
    }
    if (section[0] == '\0') {
        const char *where = section_of(name, NULL);
        char h[MSG];
        if (where)
            snprintf(h, sizeof h, "key '%s' comes before any [section]; it belongs in [%s]", name, where);
        else
            snprintf(h, sizeof h, "key '%s' comes before any [section]", name);
        state_error(s, SPALL_EPARSE, "%s", h);
        return 1;
    }
    if (!s->section_ok) return 1;
    k = find_in_section(section, name);
    if (!k) {
        unknown_key_msg(section, name, m, sizeof m);
        state_error(s, SPALL_ENOTFOUND, "%s", m);
        return 1;
    }
    d = is_defect_key(k) ? s->cur_defect : -1;
    if (is_defect_key(k) && d < 0) return 1;
    key_name(k, d, full, sizeof full);
    o = origin_ptr(c, k, d);
    if (o->kind == SPALL_ORIGIN_FILE) {
        snprintf(m, sizeof m, "duplicate key '%s' in [%s] (%s, first set at line %d)", name, section, full, o->line);
        state_error(s, SPALL_EPARSE, "%s", m);
        return 1;
    }
    st = parse_value(k, full, value, value_ptr(c, k, d), d >= 0 ? &c->defects[d].n_angles : &na, m, sizeof m);
    if (st != SPALL_OK) {
        state_error(s, st, "%s", m);
        return 1;
    }
    o->kind = SPALL_ORIGIN_FILE;
    o->line = s->line;
    return 1;
}

/* Text of line `line` of the source (for syntax-error messages). */
static void fetch_line(parse_state *s, const char *path, int line, char *buf, size_t n)
{
    char tmp[4096];
    int nul, tl, i;
    buf[0] = '\0';
    s->pos = 0;
    if (path) {
        s->f = fopen(path, "rb");
        if (!s->f) return;
    }
    for (i = 1; i <= line; i++)
        if (read_line(s, tmp, sizeof tmp, &nul, &tl) < 0) break;
    if (i > line) snprintf(buf, n, "%.80s", trim(tmp));
    if (path) fclose(s->f);
    s->f = NULL;
}

static spall_status parse_common(spall_case *c, parse_state *s, const char *path)
{
    int rc = ini_parse_stream(reader, s, handler, s);
    char where[300];
    if (rc == -2) return SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory while parsing", c->source);
    if (s->f && ferror(s->f))
        return SPALL_ERROR(SPALL_EIO, "%s: cannot read the case file: %s", c->source, strerror(errno));
    if (rc > 0 && (!s->err_line || rc < s->err_line)) {
        char text[96];
        if (s->f) fclose(s->f);
        s->f = NULL;
        fetch_line(s, path, rc, text, sizeof text);
        return SPALL_ERROR(SPALL_EPARSE,
                           "%s:%d: syntax error in '%s': expected 'key = value', '[section]' or a comment (; or #)",
                           c->source, rc, text);
    }
    if (s->err_line) {
        snprintf(where, sizeof where, "%s:%d", c->source, s->err_line);
        return SPALL_ERROR(s->err, "%s: %s", where, s->msg);
    }
    if (!s->saw_section) {
        return SPALL_ERROR(SPALL_EFORMAT,
                           "%s:%d: no [section] found: the case file is empty; it needs sections such as [bearing], [operating], [defect], [solver]",
                           c->source, s->line > 0 ? s->line : 1);
    }
    return SPALL_OK;
}

spall_status spall_case_parse_string(spall_case *c, const char *text, const char *name)
{
    parse_state s;
    spall_case_init(c);
    snprintf(c->source, sizeof c->source, "%s", name ? name : "<string>");
    memset(&s, 0, sizeof s);
    s.c = c;
    s.text = text ? text : "";
    s.cur_defect = -1;
    return parse_common(c, &s, NULL);
}

spall_status spall_case_parse_file(spall_case *c, const char *path)
{
    parse_state s;
    spall_status st;
    spall_case_init(c);
    snprintf(c->source, sizeof c->source, "%s", path ? path : "(null)");
    if (!path) return SPALL_ERROR(SPALL_EINVAL, "case file path is NULL");
    memset(&s, 0, sizeof s);
    s.c = c;
    s.cur_defect = -1;
    s.f = fopen(path, "rb");
    if (!s.f) return SPALL_ERROR(SPALL_EIO, "%s: cannot open case file: %s", path, strerror(errno));
    /* a case file is a few kB: refuse a huge one before reading it (a wrong path, a data
     * file) instead of parsing megabytes of comments */
    struct stat sb;
    if (fstat(fileno(s.f), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size > SPALL_CASE_MAX_BYTES) {
        fclose(s.f);
        return SPALL_ERROR(SPALL_EFORMAT, "%s: %lld bytes is too large for a case file (at most %d bytes)",
                           path, (long long)sb.st_size, SPALL_CASE_MAX_BYTES);
    }
    st = parse_common(c, &s, path);
    if (s.f) fclose(s.f);
    return st;
}

const char *spall_case_default_text(void)
{
    return spall_case_default_text_;
}

spall_status spall_case_default(spall_case *c)
{
    return spall_case_parse_string(c, spall_case_default_text_, "<default case>");
}

/* ------------------------------------------------------------------ --set */

/* Split "defect2.width" into the key and defect index. Returns NULL with msg on failure. */
static const spall_case_key *lookup_dotted(const char *dotted, int *d, char *msg, size_t n)
{
    char section[64];
    const char *dot = dotted ? strchr(dotted, '.') : NULL;
    const char *key;
    const spall_case_key *k;
    size_t sl;
    *d = -1;
    if (!dot) {
        snprintf(msg, n, "'%s' is not section.key (e.g. solver.periods, defect2.width)", dotted ? dotted : "");
        return NULL;
    }
    sl = (size_t)(dot - dotted);
    if (sl >= sizeof section) sl = sizeof section - 1;
    memcpy(section, dotted, sl);
    section[sl] = '\0';
    key = dot + 1;
    if (strncmp(section, "defect", 6) == 0 && section[6]) {
        char *end;
        long v = strtol(section + 6, &end, 10);
        if (*end || v < 1 || v > SPALL_CASE_MAX_DEFECTS) {
            snprintf(msg, n, "'%s': defect number must be 1 to %d (defect.key is defect 1)", section, SPALL_CASE_MAX_DEFECTS);
            return NULL;
        }
        *d = (int)v - 1;
        section[6] = '\0';
    } else if (strcmp(section, "defect") == 0) {
        *d = 0;
    }
    if (!section_known(section)) {
        unknown_section_msg(section, msg, n);
        return NULL;
    }
    k = find_in_section(section, key);
    if (!k) {
        unknown_key_msg(section, key, msg, n);
        return NULL;
    }
    if (!is_defect_key(k)) *d = -1;
    return k;
}

const spall_case_key *spall_case_key_find(const char *dotted, int *defect_index)
{
    char msg[MSG];
    int d;
    const spall_case_key *k = lookup_dotted(dotted, &d, msg, sizeof msg);
    if (defect_index) *defect_index = d;
    return k;
}

spall_status spall_case_set(spall_case *c, const char *key, const char *value, const char *origin)
{
    char msg[MSG], full[96];
    int d, na = 0, created = 0;
    const spall_case_key *k;
    spall_status st;
    if (!origin) origin = "--set";
    if (!value) value = "";
    k = lookup_dotted(key, &d, msg, sizeof msg);
    if (!k) return SPALL_ERROR(SPALL_ENOTFOUND, "%s %s=%s: %s", origin, key ? key : "", value, msg);
    if (d >= 0) {
        if (d > c->defect_count) {
            return SPALL_ERROR(SPALL_ERANGE, "%s %s=%s: the case has %d defect(s); set defect%d first", origin, key,
                               value, c->defect_count, c->defect_count + 1);
        }
        if (d == c->defect_count) {
            /* a new defect: built beyond defect_count, counted only once the value is good */
            if (c->defect_count >= SPALL_CASE_MAX_DEFECTS)
                return SPALL_ERROR(SPALL_ERANGE, "%s %s=%s: at most %d defects", origin, key, value, SPALL_CASE_MAX_DEFECTS);
            defect_init(c, d);
            created = 1;
        }
    }
    while (isspace((unsigned char)*value)) value++;
    if (*value == '\0') {
        set_default(c, k, d);
        if (created) c->defect_count++;
        return SPALL_OK;
    }
    {
        /* inih would strip trailing blanks; do the same */
        char v[512];
        size_t l = strlen(value);
        if (l >= sizeof v) return SPALL_ERROR(SPALL_EPARSE, "%s %s=...: value too long", origin, key);
        memcpy(v, value, l + 1);
        while (l && isspace((unsigned char)v[l - 1])) v[--l] = '\0';
        key_name(k, d, full, sizeof full);
        st = parse_value(k, full, v, value_ptr(c, k, d), d >= 0 ? &c->defects[d].n_angles : &na, msg, sizeof msg);
        if (st != SPALL_OK) return SPALL_ERROR(st, "%s %s=%s: %s", origin, key, v, msg);
    }
    {
        spall_case_origin *o = origin_ptr(c, k, d);
        o->kind = SPALL_ORIGIN_OVERRIDE;
        o->line = ++c->n_overrides;
        if (created) c->defect_count++;
        snprintf(c->override_label, sizeof c->override_label, "%s", origin);
    }
    return SPALL_OK;
}

spall_status spall_case_set_arg(spall_case *c, const char *assignment, const char *origin)
{
    char key[128];
    const char *eq = assignment ? strchr(assignment, '=') : NULL;
    size_t l;
    if (!origin) origin = "--set";
    if (!eq)
        return SPALL_ERROR(SPALL_EPARSE, "%s '%s': expected section.key=value (e.g. %s solver.periods=600)", origin,
                           assignment ? assignment : "", origin);
    l = (size_t)(eq - assignment);
    while (l && isspace((unsigned char)assignment[l - 1])) l--;
    if (l >= sizeof key) return SPALL_ERROR(SPALL_EPARSE, "%s: key too long", origin);
    memcpy(key, assignment, l);
    key[l] = '\0';
    /* A bare number on the command line would be read in SI (9000 -> 9000 rad/s for a
     * speed) where the key's natural unit is another one (rpm): require the unit there.
     * Zero is the same in every unit of these dimensions and stays allowed. */
    const spall_case_key *k = spall_case_key_find(key, NULL);
    if (k && (k->type == SPALL_CASE_DOUBLE || k->type == SPALL_CASE_ANGLES) && k->unit &&
        strcmp(k->unit, spall_dim_si_unit(k->dim)) != 0) {
        const char *v = eq + 1;
        int letters = 0;
        for (const char *p = v; *p; p++)
            if (isalpha((unsigned char)*p) && *p != 'e' && *p != 'E') letters = 1;
        char *end = NULL;
        double x = strtod(v, &end);
        while (end && isspace((unsigned char)*end)) end++;
        int zero = end && end != v && *end == '\0' && x == 0.0;
        while (isspace((unsigned char)*v)) v++;
        if (!letters && *v && !zero && !strchr(v, '%'))
            return SPALL_ERROR(SPALL_EUNITS,
                               "%s %s: give the unit; a bare number would be read in SI (%s %s), "
                               "not in %s: e.g. %s=%s%s (units: %s)",
                               origin, assignment, v, spall_dim_si_unit(k->dim), k->unit, key, v, k->unit,
                               spall_dim_units(k->dim));
    }
    return spall_case_set(c, key, eq + 1, origin);
}

/* ------------------------------------------------------------------ queries */

int spall_case_is_set(const spall_case *c, const char *dotted)
{
    int d;
    const spall_case_key *k = spall_case_key_find(dotted, &d);
    if (!k) return 0;
    if (d >= c->defect_count) return 0;
    return origin_cptr(c, k, d)->kind != SPALL_ORIGIN_DEFAULT;
}

spall_status spall_case_where(const spall_case *c, const char *dotted, char *buf, size_t n)
{
    int d;
    const spall_case_key *k = spall_case_key_find(dotted, &d);
    if (!k) return SPALL_ERROR(SPALL_ENOTFOUND, "unknown case key '%s'", dotted ? dotted : "");
    if (d >= c->defect_count) return SPALL_ERROR(SPALL_ERANGE, "'%s': the case has %d defect(s)", dotted, c->defect_count);
    where_text(c, origin_cptr(c, k, d), buf, n);
    return SPALL_OK;
}

spall_status spall_case_format_value(const spall_case *c, const spall_case_key *k, int d, char *buf, size_t n)
{
    const void *p;
    if (!k) return SPALL_ERROR(SPALL_EINVAL, "key is NULL");
    if (is_defect_key(k) && (d < 0 || d >= c->defect_count))
        return SPALL_ERROR(SPALL_ERANGE, "defect index %d: the case has %d defect(s)", d, c->defect_count);
    p = value_cptr(c, k, d);
    switch (k->type) {
    case SPALL_CASE_DOUBLE: {
        char num[40];
        const char *u = spall_dim_si_unit(k->dim);
        spall_units_format_double(*(const double *)p, num, sizeof num);
        snprintf(buf, n, "%s%s%s", num, u[0] ? " " : "", u);
        break;
    }
    case SPALL_CASE_INT: snprintf(buf, n, "%d", *(const int *)p); break;
    case SPALL_CASE_BOOL: snprintf(buf, n, "%s", *(const int *)p ? "true" : "false"); break;
    case SPALL_CASE_ENUM: {
        int v = *(const int *)p, cnt = 0;
        while (k->names[cnt]) cnt++;
        snprintf(buf, n, "%s", v >= 0 && v < cnt ? k->names[v] : "?");
        break;
    }
    case SPALL_CASE_STRING: snprintf(buf, n, "%s", (const char *)p); break;
    case SPALL_CASE_ANGLES: {
        const spall_case_defect *df = &c->defects[d];
        size_t used = 0;
        int i;
        buf[0] = '\0';
        for (i = 0; i < df->n_angles && used < n; i++) {
            char num[40];
            spall_units_format_double(df->angles[i], num, sizeof num);
            used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? ", " : "", num);
        }
        if (df->n_angles && used < n) snprintf(buf + used, n - used, " rad");
        break;
    }
    }
    return SPALL_OK;
}

/* ------------------------------------------------------------------ validation */

#define SET(k, d) (origin_cptr(c, (k), (d))->kind != SPALL_ORIGIN_DEFAULT)

static const spall_case_key *K(const char *section, const char *key)
{
    return find_in_section(section, key);
}

/* Error naming two keys and where each was set. */
static spall_status conflict(const spall_case *c, const spall_case_key *a, int da, const spall_case_key *b, int db,
                             const char *why)
{
    char na[96], nb[96], wa[300], wb[300];
    key_name(a, da, na, sizeof na);
    key_name(b, db, nb, sizeof nb);
    where_text(c, origin_cptr(c, a, da), wa, sizeof wa);
    where_text(c, origin_cptr(c, b, db), wb, sizeof wb);
    return SPALL_ERROR(SPALL_EINVAL, "%s: %s (%s) and %s (%s): %s", c->source, na, wa, nb, wb, why);
}

spall_status spall_case_validate(const spall_case *c)
{
    /* Steps: (1) solver length: periods/transient_periods or duration/transient, never
     * both kinds, transient shorter than the run; (2) step vs steps_per_period; (3) each
     * defect: width given, explicit angles match count, seed/angles only where they
     * apply, profile only with the finite-size drop. */
    const spall_case_key *kp = K("solver", "periods"), *ktp = K("solver", "transient_periods");
    const spall_case_key *kd = K("solver", "duration"), *kt = K("solver", "transient");
    const spall_case_key *ks = K("solver", "step"), *ksp = K("solver", "steps_per_period");
    int d;
    if (SET(ks, -1) && SET(ksp, -1))
        return conflict(c, ks, -1, ksp, -1, "give the fixed step either in seconds or per period, not both");
    if (SET(kd, -1) && SET(kp, -1))
        return conflict(c, kd, -1, kp, -1, "give the run length either as a duration or in periods, not both");
    if (SET(kt, -1) && SET(ktp, -1))
        return conflict(c, kt, -1, ktp, -1, "give the transient either as a time or in periods, not both");
    if (SET(kd, -1) && SET(ktp, -1))
        return conflict(c, kd, -1, ktp, -1, "with a duration, give the transient as a time (solver.transient)");
    if (SET(kt, -1) && !SET(kd, -1))
        return conflict(c, kt, -1, kp, -1,
                        "a transient time needs solver.duration; with periods use solver.transient_periods");
    if (SET(kd, -1)) {
        if (!(c->solver.duration > 0))
            return SPALL_ERROR(SPALL_ERANGE, "%s: solver.duration = 0 s: must be > 0", c->source);
        if (c->solver.transient >= c->solver.duration)
            return conflict(c, kt, -1, kd, -1, "the transient must be shorter than the duration");
    } else if (c->solver.transient_periods >= c->solver.periods) {
        char msg[200];
        snprintf(msg, sizeof msg, "transient_periods = %d must be < periods = %d (seed 000: 450 of 500)",
                 c->solver.transient_periods, c->solver.periods);
        return conflict(c, ktp, -1, kp, -1, msg);
    }
    if (SET(K("bearing", "contact_stiffness"), -1) && SET(K("bearing", "line_stiffness"), -1))
        return conflict(c, K("bearing", "contact_stiffness"), -1, K("bearing", "line_stiffness"), -1,
                        "give the point-contact (n = 3/2) or the line-contact (n = 10/9) constant, not both");
    if (SET(K("operating", "train_speed"), -1) && SET(K("operating", "speed"), -1))
        return conflict(c, K("operating", "train_speed"), -1, K("operating", "speed"), -1,
                        "give the shaft speed or the train speed, not both");
    if (SET(K("operating", "wheel_radius"), -1) && !SET(K("operating", "train_speed"), -1))
        return conflict(c, K("operating", "wheel_radius"), -1, K("operating", "train_speed"), -1,
                        "wheel_radius is used only with train_speed");
    for (d = 0; d < c->defect_count; d++) {
        const spall_case_defect *df = &c->defects[d];
        char where[300], name[32];
        if (d == 0)
            snprintf(name, sizeof name, "defect");
        else
            snprintf(name, sizeof name, "defect%d", d + 1);
        if (df->header_line > 0)
            snprintf(where, sizeof where, "%s:%d", c->source, df->header_line);
        else
            snprintf(where, sizeof where, "%s", c->override_label);
        if (!SET(K("defect", "width"), d))
            return SPALL_ERROR(SPALL_EINVAL, "%s: [defect] %s has no width; %s.width is required (e.g. width = 1 mm)",
                               where, name, name);
        if (df->spacing == SPALL_SPACING_EXPLICIT) {
            if (df->n_angles != df->count)
                return SPALL_ERROR(SPALL_EINVAL,
                                   "%s: %s: spacing = explicit needs one angle per defect: count = %d but angles has %d entr%s",
                                   where, name, df->count, df->n_angles, df->n_angles == 1 ? "y" : "ies");
        } else if (SET(K("defect", "angles"), d)) {
            return conflict(c, K("defect", "angles"), d, K("defect", "spacing"), d,
                            "angles apply only to spacing = explicit");
        }
        if (SET(K("defect", "seed"), d) && df->spacing != SPALL_SPACING_RANDOM)
            return conflict(c, K("defect", "seed"), d, K("defect", "spacing"), d, "seed applies only to spacing = random");
        if (df->profile != SPALL_PROFILE_RECTANGULAR && df->drop != SPALL_CASE_DROP_FINITE_SIZE)
            return conflict(c, K("defect", "profile"), d, K("defect", "drop"), d,
                            "a depth profile matters only with drop = finite-size (Moazen Ahmadi et al. 2015)");
    }
    return SPALL_OK;
}

double spall_case_shaft_speed(const spall_case *c)
{
    if (SET(K("operating", "train_speed"), -1) && c->operating.wheel_radius > 0)
        return c->operating.train_speed / c->operating.wheel_radius;
    return c->operating.speed;
}

spall_status spall_case_validate_integrator(const spall_case *c, int adaptive)
{
    const spall_case_key *ki = K("solver", "integrator");
    if (!adaptive) {
        if (SET(K("solver", "rtol"), -1))
            return conflict(c, K("solver", "rtol"), -1, ki, -1, "a fixed-step integrator has no tolerance");
        if (SET(K("solver", "atol"), -1))
            return conflict(c, K("solver", "atol"), -1, ki, -1, "a fixed-step integrator has no tolerance");
    } else if (SET(K("solver", "steps_per_period"), -1)) {
        return conflict(c, K("solver", "steps_per_period"), -1, ki, -1,
                        "an adaptive integrator chooses its steps; use rtol/atol (and step for the first step)");
    }
    return SPALL_OK;
}
