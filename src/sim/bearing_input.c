/* spall: a bearing from outside the built-in catalogue (see include/spall/setup.h): a
 * user catalogue file, a --geometry list, or the fault orders a maker publishes.
 *
 * Every value goes through the case-file [bearing] key table (spall_case_set): the same
 * units, ranges and messages as a case file; the assembled bearing then through
 * spall_bearing_validate, as the built-in entries are. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/setup.h"
#include "spall/units.h"

#define PI 3.14159265358979323846

/* The [bearing] keys a catalogue entry may set (case-file names, units and ranges). */
static const char *const geometry_keys[] = {
    "type",           "rows",          "elements",         "element_diameter",
    "pitch_diameter", "contact_angle", "inner_conformity", "outer_conformity",
    "roller_length",  "clearance",     "youngs_modulus",   "poisson_ratio",
    "density",        "element_mass",  "preload"};
#define N_GEOMETRY_KEYS (sizeof geometry_keys / sizeof geometry_keys[0])

static int is_set(const spall_case *c, const char *key)
{
    char dotted[64];
    snprintf(dotted, sizeof dotted, "bearing.%s", key);
    return spall_case_is_set(c, dotted);
}

/* The bearing of the [bearing] keys set in c. Required: type, elements, element_diameter,
 * pitch_diameter (and contact_angle for an angular-contact or tapered bearing). Keys not
 * set get the values the built-in entries use when nothing is published, flagged in
 * `inferred` and named in `notes`: rows 1, contact angle 0, f_i = f_o = 0.52, clearance 0,
 * roller length = D, steel (all chosen). `where` prefixes the messages. */
static spall_status bearing_of_case(const spall_case *c, const char *where, const char *name,
                                    spall_bearing *b)
{
    static const char *const required[] = {"type", "elements", "element_diameter",
                                           "pitch_diameter"};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        if (!is_set(c, required[i]))
            return SPALL_ERROR(
                SPALL_EINVAL,
                "%s: '%s' is missing; an entry needs type, elements, element_diameter "
                "and pitch_diameter (units as in case files, e.g. element_diameter = "
                "7.94 mm)",
                where, required[i]);
    const spall_case_bearing *cb = &c->bearing;
    char chosen[256] = "";
    memset(b, 0, sizeof *b);
    snprintf(b->name, sizeof b->name, "%s", name);
    b->kind = (spall_bearing_kind)cb->type;
    b->z = cb->elements;
    b->d = cb->element_diameter;
    b->dm = cb->pitch_diameter;
    b->rows = is_set(c, "rows") ? cb->rows : 1;
    int ball = spall_bearing_is_ball(b);
    if (is_set(c, "contact_angle"))
        b->alpha = cb->contact_angle;
    else if (b->kind == SPALL_BEARING_ANGULAR_CONTACT_BALL ||
             b->kind == SPALL_BEARING_TAPERED_ROLLER)
        return SPALL_ERROR(SPALL_EINVAL,
                           "%s: 'contact_angle' is missing; a %s bearing needs it (e.g. "
                           "contact_angle = 40 deg), in [0, 90) deg",
                           where, spall_bearing_kind_str(b->kind));
    b->alpha_i = b->alpha;
#define OR_CHOSEN(key, field, value, def, bit, text)                                               \
    do {                                                                                           \
        if (is_set(c, key))                                                                        \
            b->field = (value);                                                                    \
        else {                                                                                     \
            b->field = (def);                                                                      \
            b->inferred |= (bit);                                                                  \
            size_t l_ = strlen(chosen);                                                            \
            snprintf(chosen + l_, sizeof chosen - l_, "%s%s", l_ ? "; " : "", text);               \
        }                                                                                          \
    } while (0)
    if (ball) {
        OR_CHOSEN("inner_conformity", fi, cb->inner_conformity, 0.52, SPALL_INFERRED_CONFORMITY,
                  "f_i = 0.52 chosen");
        OR_CHOSEN("outer_conformity", fo, cb->outer_conformity, 0.52, SPALL_INFERRED_CONFORMITY,
                  "f_o = 0.52 chosen");
    } else {
        OR_CHOSEN("roller_length", length, cb->roller_length, b->d, SPALL_INFERRED_LENGTH,
                  "roller length l = D chosen");
    }
    OR_CHOSEN("clearance", clearance, cb->clearance, 0.0, SPALL_INFERRED_CLEARANCE,
              "clearance 0 chosen");
    spall_material steel = spall_material_steel();
    b->element = b->ring = steel;
    if (is_set(c, "youngs_modulus")) b->element.E = b->ring.E = cb->youngs_modulus;
    if (is_set(c, "poisson_ratio")) b->element.nu = b->ring.nu = cb->poisson_ratio;
    if (is_set(c, "density")) b->element.rho = b->ring.rho = cb->density;
    if (!is_set(c, "youngs_modulus") || !is_set(c, "poisson_ratio") || !is_set(c, "density")) {
        b->inferred |= SPALL_INFERRED_MATERIAL;
        size_t l = strlen(chosen);
        snprintf(chosen + l, sizeof chosen - l, "%ssteel chosen where not given", l ? "; " : "");
    }
    if (is_set(c, "element_mass")) b->element_mass = cb->element_mass;
    if (is_set(c, "preload")) b->preload = cb->preload;
#undef OR_CHOSEN
    snprintf(b->notes, sizeof b->notes, "%s%s", chosen, chosen[0] ? "." : "");
    spall_status st = spall_bearing_validate(b);
    if (st) {
        char msg[900];
        snprintf(msg, sizeof msg, "%s", spall_last_error());
        return SPALL_ERROR(st, "%s: %s", where, msg);
    }
    return SPALL_OK;
}

static char *trim(char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    size_t l = strlen(p);
    while (l && (p[l - 1] == ' ' || p[l - 1] == '\t' || p[l - 1] == '\r' || p[l - 1] == '\n'))
        p[--l] = '\0';
    return p;
}

/* One entry being read. */
typedef struct user_entry {
    char name[48];
    char description[96];
    char source[128];
    char notes[240];
    char aliases[256];
    int line;    /* line of its [NAME] header */
    int matches; /* name or an alias is the one asked for */
    spall_case *c;
} user_entry;

static spall_status finish_entry(const char *path, user_entry *e, spall_bearing *out, int *found)
{
    char where[400];
    snprintf(where, sizeof where, "%s:%d [%s]", path, e->line, e->name);
    spall_bearing b;
    spall_status st = bearing_of_case(e->c, where, e->name, &b);
    if (st) return st;
    if (!e->source[0])
        return SPALL_ERROR(SPALL_EINVAL,
                           "%s: 'source' is missing; say where the geometry comes from "
                           "(a maker's drawing, a measurement, a paper)",
                           where);
    snprintf(b.name, sizeof b.name, "%s", e->name);
    snprintf(b.description, sizeof b.description, "%s",
             e->description[0] ? e->description : e->name);
    snprintf(b.source, sizeof b.source, "%s (user catalogue %.100s)", e->source, path);
    if (e->notes[0]) {
        char keep[sizeof b.notes];
        snprintf(keep, sizeof keep, "%s", b.notes);
        snprintf(b.notes, sizeof b.notes, "%s%s%.260s", e->notes, keep[0] ? " " : "", keep);
    }
    if (e->matches && !*found) {
        *out = b;
        *found = 1;
    }
    return SPALL_OK;
}

#define UCAT_MAX_LINE 1024
#define UCAT_MAX_ENTRIES 4096 /* chosen bound on the entries of one file */

spall_status spall_catalogue_file_find(const char *path, const char *name, spall_bearing *out,
                                       int *found)
{
    if (!path || !out || !found)
        return SPALL_ERROR(SPALL_EINVAL, "catalogue file lookup: NULL argument");
    *found = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return SPALL_ERROR(SPALL_EIO, "--catalogue %s: cannot open: %s", path, strerror(errno));
    char key[64] = "";
    if (name) spall_bearing_name_key(name, key, sizeof key);
    user_entry e;
    memset(&e, 0, sizeof e);
    e.c = malloc(sizeof *e.c);
    /* the normalised names of the entries read so far, with their lines (duplicates) */
    char(*names)[64] = calloc(UCAT_MAX_ENTRIES, sizeof *names);
    int *lines = calloc(UCAT_MAX_ENTRIES, sizeof *lines);
    spall_status st = SPALL_OK;
    if (!e.c || !names || !lines) {
        st = SPALL_ERROR(SPALL_ENOMEM, "%s: out of memory", path);
        goto done;
    }
    int n_entries = 0, lineno = 0, in_entry = 0;
    char seen[N_GEOMETRY_KEYS + 5] = {0};
    char buf[UCAT_MAX_LINE + 2];
    while (fgets(buf, sizeof buf, f)) {
        lineno++;
        size_t len = strlen(buf);
        if (len == sizeof buf - 1 && buf[len - 1] != '\n' && !feof(f)) {
            st = SPALL_ERROR(SPALL_EPARSE, "%s:%d: line too long (at most %d characters)", path,
                             lineno, UCAT_MAX_LINE);
            goto done;
        }
        char *p = buf;
        if (lineno == 1 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB &&
            (unsigned char)p[2] == 0xBF)
            p += 3;
        p = trim(p);
        if (!*p || *p == ';' || *p == '#') continue;
        /* an inline comment: ';' or '#' after a blank */
        for (char *q = p + 1; *q; q++)
            if ((*q == ';' || *q == '#') && (q[-1] == ' ' || q[-1] == '\t')) {
                *q = '\0';
                p = trim(p);
                break;
            }
        if (*p == '[') {
            char *end = strchr(p, ']');
            if (!end || end[1] != '\0') {
                st = SPALL_ERROR(SPALL_EPARSE,
                                 "%s:%d: '%s': a section header is [NAME] alone on its line", path,
                                 lineno, p);
                goto done;
            }
            *end = '\0';
            char *nm = trim(p + 1);
            if (!*nm || strlen(nm) >= sizeof e.name) {
                st = SPALL_ERROR(SPALL_EPARSE, "%s:%d: [%s]: a bearing name of 1 to %zu characters",
                                 path, lineno, nm, sizeof e.name - 1);
                goto done;
            }
            if (in_entry && (st = finish_entry(path, &e, out, found))) goto done;
            char nn[64];
            spall_bearing_name_key(nm, nn, sizeof nn);
            for (int i = 0; i < n_entries; i++)
                if (strcmp(names[i], nn) == 0) {
                    st = SPALL_ERROR(SPALL_EPARSE, "%s:%d: [%s] is listed twice (first at line %d)",
                                     path, lineno, nm, lines[i]);
                    goto done;
                }
            if (n_entries >= UCAT_MAX_ENTRIES) {
                st = SPALL_ERROR(SPALL_ERANGE, "%s:%d: more than %d entries", path, lineno,
                                 UCAT_MAX_ENTRIES);
                goto done;
            }
            snprintf(names[n_entries], sizeof names[0], "%s", nn);
            lines[n_entries++] = lineno;
            spall_case *c = e.c;
            memset(&e, 0, sizeof e);
            e.c = c;
            spall_case_init(e.c);
            snprintf(e.name, sizeof e.name, "%s", nm);
            e.line = lineno;
            e.matches = name && strcmp(nn, key) == 0;
            memset(seen, 0, sizeof seen);
            in_entry = 1;
            continue;
        }
        char *eq = strchr(p, '=');
        if (!eq) {
            st = SPALL_ERROR(SPALL_EPARSE, "%s:%d: '%s': expected 'key = value' or a [NAME] header",
                             path, lineno, p);
            goto done;
        }
        *eq = '\0';
        char *k = trim(p), *v = trim(eq + 1);
        if (!in_entry) {
            st = SPALL_ERROR(SPALL_EPARSE, "%s:%d: key '%s' comes before any [NAME] header", path,
                             lineno, k);
            goto done;
        }
        static const char *const text_keys[] = {"description", "source", "notes", "aliases"};
        char *text_dst[] = {e.description, e.source, e.notes, e.aliases};
        size_t text_n[] = {sizeof e.description, sizeof e.source, sizeof e.notes, sizeof e.aliases};
        int slot = -1;
        for (int i = 0; i < 4; i++)
            if (strcmp(k, text_keys[i]) == 0) slot = (int)N_GEOMETRY_KEYS + i;
        for (size_t i = 0; i < N_GEOMETRY_KEYS && slot < 0; i++)
            if (strcmp(k, geometry_keys[i]) == 0) slot = (int)i;
        if (slot < 0) {
            char list[400] = "";
            for (size_t i = 0; i < N_GEOMETRY_KEYS; i++) {
                size_t l = strlen(list);
                snprintf(list + l, sizeof list - l, "%s%s", i ? ", " : "", geometry_keys[i]);
            }
            st = SPALL_ERROR(
                SPALL_ENOTFOUND,
                "%s:%d [%s]: unknown key '%s' (keys: %s; description, source, notes, aliases)",
                path, lineno, e.name, k, list);
            goto done;
        }
        if (seen[slot]) {
            st = SPALL_ERROR(SPALL_EPARSE, "%s:%d [%s]: key '%s' given twice", path, lineno, e.name,
                             k);
            goto done;
        }
        seen[slot] = 1;
        if (slot >= (int)N_GEOMETRY_KEYS) {
            int t = slot - (int)N_GEOMETRY_KEYS;
            if (strlen(v) >= text_n[t]) {
                st = SPALL_ERROR(SPALL_EPARSE, "%s:%d [%s]: %s is longer than %zu characters", path,
                                 lineno, e.name, k, text_n[t] - 1);
                goto done;
            }
            snprintf(text_dst[t], text_n[t], "%s", v);
            if (t == 3 && name) { /* aliases: comma-separated */
                char tmp[256];
                snprintf(tmp, sizeof tmp, "%s", v);
                for (char *a = strtok(tmp, ","); a; a = strtok(NULL, ",")) {
                    char na[64];
                    spall_bearing_name_key(trim(a), na, sizeof na);
                    if (strcmp(na, key) == 0) e.matches = 1;
                }
            }
            continue;
        }
        char dotted[64], origin[320];
        snprintf(dotted, sizeof dotted, "bearing.%s", k);
        snprintf(origin, sizeof origin, "%.240s:%d [%s]", path, lineno, e.name);
        if ((st = spall_case_set(e.c, dotted, v, origin))) goto done;
    }
    if (ferror(f)) {
        st = SPALL_ERROR(SPALL_EIO, "%s: read error: %s", path, strerror(errno));
        goto done;
    }
    if (in_entry && (st = finish_entry(path, &e, out, found))) goto done;
    if (!n_entries)
        st = SPALL_ERROR(SPALL_EPARSE,
                         "%s: no [NAME] entry; a catalogue file lists bearings as [NAME] "
                         "sections with the case-file [bearing] keys",
                         path);
done:
    fclose(f);
    free(e.c);
    free(names);
    free(lines);
    return st;
}

/* The part of the last message after "ORIGIN KEY=VALUE: " (the reason and the range). */
static const char *reason(const char *msg)
{
    const char *c = strstr(msg, ": ");
    return c ? c + 2 : msg;
}

spall_status spall_bearing_from_geometry(const char *spec, spall_bearing *out)
{
    static const struct {
        const char *key, *case_key, *what;
    } keys[] = {{"z", "elements", "number of rolling elements"},
                {"d", "element_diameter", "element diameter"},
                {"D", "pitch_diameter", "pitch diameter"},
                {"angle", "contact_angle", "contact angle"}};
    if (!spec || !out) return SPALL_ERROR(SPALL_EINVAL, "--geometry: NULL argument");
    spall_case *c = malloc(sizeof *c);
    if (!c) return SPALL_ERROR(SPALL_ENOMEM, "--geometry: out of memory");
    spall_case_init(c);
    int seen[4] = {0};
    char buf[512];
    spall_status st = SPALL_OK;
    if (strlen(spec) >= sizeof buf) {
        st = SPALL_ERROR(SPALL_EPARSE, "--geometry: longer than %zu characters", sizeof buf - 1);
        goto done;
    }
    snprintf(buf, sizeof buf, "%s", spec);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) {
            st = SPALL_ERROR(SPALL_EPARSE,
                             "--geometry '%s': expected key=value (e.g. --geometry "
                             "z=9,d=7.94mm,D=39.04mm,angle=0deg)",
                             tok);
            goto done;
        }
        *eq = '\0';
        char *k = trim(tok), *v = trim(eq + 1);
        int slot = -1;
        for (int i = 0; i < 4; i++)
            if (strcmp(k, keys[i].key) == 0) slot = i; /* d and D differ: case counts */
        if (slot < 0) {
            st = SPALL_ERROR(
                SPALL_ENOTFOUND,
                "--geometry: unknown key '%s' (z = number of rolling "
                "elements, d = element diameter, D = pitch diameter, angle = contact angle)",
                k);
            goto done;
        }
        if (seen[slot]) {
            st = SPALL_ERROR(SPALL_EPARSE, "--geometry: key '%s' given twice", k);
            goto done;
        }
        seen[slot] = 1;
        char dotted[64];
        snprintf(dotted, sizeof dotted, "bearing.%s", keys[slot].case_key);
        if ((st = spall_case_set(c, dotted, v, "--geometry"))) {
            char msg[800];
            snprintf(msg, sizeof msg, "%s", reason(spall_last_error()));
            st = SPALL_ERROR(st, "--geometry %s=%s (%s): %s", keys[slot].key, v, keys[slot].what,
                             msg);
            goto done;
        }
    }
    for (int i = 0; i < 3; i++)
        if (!seen[i]) {
            st =
                SPALL_ERROR(SPALL_EINVAL,
                            "--geometry: '%s' (%s) is missing; give z, d and D (angle "
                            "defaults to 0 deg), e.g. --geometry z=9,d=7.94mm,D=39.04mm,angle=0deg",
                            keys[i].key, keys[i].what);
            goto done;
        }
    /* the kind follows the angle: only the kinematics read it */
    int ac = seen[3] && c->bearing.contact_angle != 0.0;
    char set[32];
    snprintf(set, sizeof set, "%s", ac ? "angular-contact" : "deep-groove");
    if ((st = spall_case_set(c, "bearing.type", set, "--geometry"))) goto done;
    if ((st = bearing_of_case(c, "--geometry", "custom", out))) goto done;
    snprintf(out->name, sizeof out->name, "custom");
    snprintf(out->description, sizeof out->description,
             "user geometry: Z = %d, D = %.6g mm, d_m = %.6g mm, "
             "alpha = %.6g deg",
             out->z, out->d * 1e3, out->dm * 1e3, out->alpha * 180.0 / PI);
    snprintf(out->source, sizeof out->source, "--geometry %.200s", spec);
done:
    free(c);
    return st;
}

spall_status spall_orders_parse(const char *spec, spall_orders *o)
{
    static const char *const keys[] = {"bpfo", "bpfi", "bsf", "ftf"};
    if (!spec || !o) return SPALL_ERROR(SPALL_EINVAL, "--orders: NULL argument");
    double v[4] = {0};
    int seen[4] = {0};
    char buf[512];
    if (strlen(spec) >= sizeof buf)
        return SPALL_ERROR(SPALL_EPARSE, "--orders: longer than %zu characters", sizeof buf - 1);
    snprintf(buf, sizeof buf, "%s", spec);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq)
            return SPALL_ERROR(SPALL_EPARSE,
                               "--orders '%s': expected key=value (e.g. --orders "
                               "bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983)",
                               tok);
        *eq = '\0';
        char *k = trim(tok), *val = trim(eq + 1);
        int slot = -1;
        for (int i = 0; i < 4; i++)
            if (strcmp(k, keys[i]) == 0) slot = i;
        if (slot < 0)
            return SPALL_ERROR(SPALL_ENOTFOUND,
                               "--orders: unknown key '%s' (bpfo, bpfi, bsf, ftf: "
                               "multiples of the shaft speed; 2xBSF is 2 bsf)",
                               k);
        if (seen[slot]) return SPALL_ERROR(SPALL_EPARSE, "--orders: key '%s' given twice", k);
        seen[slot] = 1;
        char what[32];
        snprintf(what, sizeof what, "--orders %s", k);
        spall_status st = spall_units_parse(val, SPALL_DIM_DIMENSIONLESS, 0, NULL, what, &v[slot]);
        if (st) return st;
        /* FTF < 1/2 for an inner ring turning in a fixed outer ring; the others a few to a few
         * tens (BPFO + BPFI = Z <= 1000, the case-file element limit) */
        double hi = slot == 3 ? 0.5 : 1000.0;
        if (!(v[slot] > 0.0) || !(v[slot] < hi) || !isfinite(v[slot]))
            return SPALL_ERROR(SPALL_ERANGE,
                               "--orders %s=%s: outside the valid range (0, %g) (a multiple of the "
                               "shaft speed)",
                               k, val, hi);
    }
    for (int i = 0; i < 4; i++)
        if (!seen[i])
            return SPALL_ERROR(SPALL_EINVAL,
                               "--orders: '%s' is missing; give bpfo, bpfi, bsf and ftf (e.g. "
                               "--orders bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983)",
                               keys[i]);
    o->bpfo = v[0];
    o->bpfi = v[1];
    o->bsf = v[2];
    o->ftf = v[3];
    return SPALL_OK;
}

void spall_orders_freqs(const spall_orders *o, double f_shaft, spall_freqs *out)
{
    out->shaft = f_shaft;
    out->outer = 0.0;
    out->ftf = o->ftf * f_shaft;
    out->bpfo = o->bpfo * f_shaft;
    out->bpfi = o->bpfi * f_shaft;
    out->bsf = o->bsf * f_shaft;
    out->bsf2 = 2.0 * o->bsf * f_shaft;
}
