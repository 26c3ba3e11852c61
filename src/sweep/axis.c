/* spall: sweep axes — "KEY=START:STOP:STEP" ranges and "KEY=a,b,c" lists of case-key
 * values (see include/spall/sweep.h). Every value is checked with spall_case_set on a
 * copy of the base case, so a bad range fails before anything is simulated or written. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/sweep.h"
#include "spall/units.h"

#define FLAG "--param"

void spall_sweep_axis_free(spall_sweep_axis *ax)
{
    if (!ax) return;
    if (ax->text)
        for (size_t i = 0; i < ax->n; i++)
            free(ax->text[i]);
    free(ax->text);
    free(ax->value);
    ax->text = NULL;
    ax->value = NULL;
    ax->n = 0;
}

static char *dup_range(const char *a, size_t n)
{
    char *s = malloc(n + 1);
    if (!s) return NULL;
    memcpy(s, a, n);
    s[n] = '\0';
    /* trim blanks */
    size_t l = n;
    while (l && isspace((unsigned char)s[l - 1]))
        s[--l] = '\0';
    size_t b = 0;
    while (s[b] && isspace((unsigned char)s[b]))
        b++;
    if (b) memmove(s, s + b, l - b + 1);
    return s;
}

/* 1 when text is a bare number (no unit): strtod consumes all of it. */
static int is_bare_number(const char *text)
{
    char *end;
    (void)strtod(text, &end);
    if (end == text) return 0;
    while (isspace((unsigned char)*end))
        end++;
    return *end == '\0';
}

/* The unit suffix of a quantity ("50rpm" -> "rpm", "50 rpm" -> "rpm"); "" when bare. */
static const char *unit_suffix(const char *text)
{
    char *end;
    (void)strtod(text, &end);
    if (end == text) return "";
    while (isspace((unsigned char)*end))
        end++;
    return end;
}

/* A bare number for this key would be read in SI, but its natural unit is another one
 * (rpm, mm, deg): the sweep asks for the unit, as --set does (spall_case_set_arg). */
static int needs_unit(const spall_case_key *k, const char *text)
{
    if (k->type != SPALL_CASE_DOUBLE || !k->unit || !strcmp(k->unit, spall_dim_si_unit(k->dim))) return 0;
    return is_bare_number(text) && strtod(text, NULL) != 0.0;
}

static spall_status unit_needed(const spall_case_key *k, const char *arg, const char *text)
{
    return SPALL_ERROR(SPALL_EUNITS,
                       FLAG " %s: give the unit; a bare %s would be read in SI (%s), not in %s: e.g. "
                            "%s.%s=7000%s:16000%s:50%s (units: %s)",
                       arg, text, spall_dim_si_unit(k->dim), k->unit, k->section, k->key, k->unit, k->unit,
                       k->unit, spall_dim_units(k->dim));
}

static spall_status add_value(spall_sweep_axis *ax, size_t cap, double v, const char *text)
{
    if (ax->n >= cap) return SPALL_ERROR(SPALL_EINTERNAL, "sweep axis: capacity exceeded");
    ax->value[ax->n] = v;
    ax->text[ax->n] = malloc(strlen(text) + 1);
    if (!ax->text[ax->n]) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    strcpy(ax->text[ax->n], text);
    ax->n++;
    return SPALL_OK;
}

static spall_status alloc_axis(spall_sweep_axis *ax, size_t cap)
{
    ax->value = calloc(cap ? cap : 1, sizeof *ax->value);
    ax->text = calloc(cap ? cap : 1, sizeof *ax->text);
    if (!ax->value || !ax->text) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    return SPALL_OK;
}

/* Parse a range START:STOP:STEP. Steps: split into three parts; a unit written only on
 * the last part applies to bare START/STOP; parse each in SI against the key's
 * dimension; count n = floor((stop-start)/step + 1e-9) + 1 and form start + i*step
 * (by index, not by accumulation), snapping the last value onto STOP when it is within
 * 1e-9 step of it. */
static spall_status parse_range(const spall_case_key *k, const char *arg, const char *spec,
                                spall_sweep_axis *ax)
{
    const char *c1 = strchr(spec, ':');
    const char *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2 || strchr(c2 + 1, ':'))
        return SPALL_ERROR(SPALL_EPARSE,
                           FLAG " %s: a range is START:STOP:STEP with three parts "
                                "(e.g. operating.speed=7000rpm:16000rpm:50rpm)",
                           arg);
    char *part[3] = {dup_range(spec, (size_t)(c1 - spec)), dup_range(c1 + 1, (size_t)(c2 - c1 - 1)),
                     dup_range(c2 + 1, strlen(c2 + 1))};
    spall_status st = SPALL_OK;
    double v[3] = {0, 0, 0};
    static const char *const pname[3] = {"START", "STOP", "STEP"};
    if (!part[0] || !part[1] || !part[2]) {
        st = SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        goto done;
    }
    for (int i = 0; i < 3; i++)
        if (!part[i][0]) {
            st = SPALL_ERROR(SPALL_EPARSE, FLAG " %s: %s is empty; a range is START:STOP:STEP", arg,
                             pname[i]);
            goto done;
        }
    if (k->type == SPALL_CASE_INT) {
        for (int i = 0; i < 3; i++) {
            char *end;
            double x = strtod(part[i], &end);
            while (isspace((unsigned char)*end))
                end++;
            if (*end || !isfinite(x) || x != floor(x)) {
                st = SPALL_ERROR(SPALL_EPARSE,
                                 FLAG " %s: %s = '%s' must be a whole number for "
                                      "%s.%s",
                                 arg, pname[i], part[i], k->section, k->key);
                goto done;
            }
            v[i] = x;
        }
    } else {
        const char *u = unit_suffix(part[2]);
        for (int i = 0; i < 3 && !*u; i++)
            if (needs_unit(k, part[i])) {
                st = unit_needed(k, arg, part[i]);
                goto done;
            }
        for (int i = 0; i < 3; i++) {
            char buf[160];
            const char *text = part[i];
            if (i < 2 && *u && is_bare_number(part[i])) {
                snprintf(buf, sizeof buf, "%s %s", part[i], u);
                text = buf;
            }
            char what[96];
            snprintf(what, sizeof what, FLAG " %s (%s)", arg, pname[i]);
            st = spall_units_parse(text, k->dim, 0, NULL, what, &v[i]);
            if (st) goto done;
        }
    }
    if (!(v[2] != 0.0) || !isfinite(v[2])) {
        st = SPALL_ERROR(SPALL_ERANGE, FLAG " %s: STEP must be non-zero", arg);
        goto done;
    }
    if ((v[1] - v[0]) * v[2] < 0) {
        st = SPALL_ERROR(SPALL_ERANGE,
                         FLAG " %s: STEP goes away from STOP (START %g, STOP %g, STEP %g "
                              "in SI): give a STEP of the sign of STOP - START",
                         arg, v[0], v[1], v[2]);
        goto done;
    }
    double span = (v[1] - v[0]) / v[2];
    if (!(span < (double)SPALL_SWEEP_MAX_POINTS)) {
        st = SPALL_ERROR(SPALL_ERANGE, FLAG " %s: %.3g values, at most %d per sweep", arg, span + 1,
                         SPALL_SWEEP_MAX_POINTS);
        goto done;
    }
    size_t n = (size_t)floor(span + 1e-9) + 1;
    st = alloc_axis(ax, n);
    if (st) goto done;
    const char *si = k->type == SPALL_CASE_INT ? "" : spall_dim_si_unit(k->dim);
    for (size_t i = 0; i < n && !st; i++) {
        double x = v[0] + (double)i * v[2];
        if (i == n - 1 && fabs(x - v[1]) <= 1e-9 * fabs(v[2])) x = v[1];
        char num[48], text[96];
        if (k->type == SPALL_CASE_INT) {
            snprintf(text, sizeof text, "%.0f", x);
        } else {
            spall_units_format_double(x, num, sizeof num);
            snprintf(text, sizeof text, "%s%s%s", num, si[0] ? " " : "", si);
        }
        st = add_value(ax, n, x, text);
    }
done:
    for (int i = 0; i < 3; i++)
        free(part[i]);
    return st;
}

/* Parse an explicit list a,b,c: each item as written (units allowed); the numeric value
 * of a DOUBLE or INT item is its SI value, of an enum/bool/string item its list index. */
static spall_status parse_list(const spall_case_key *k, const char *arg, const char *spec,
                               spall_sweep_axis *ax)
{
    size_t cap = 1;
    for (const char *p = spec; *p; p++)
        cap += *p == ',';
    spall_status st = alloc_axis(ax, cap);
    if (st) return st;
    /* a unit written only on the last entry applies to the bare ones (as for ranges) */
    char last_unit[64] = "";
    if (k->type == SPALL_CASE_DOUBLE) {
        const char *lc = strrchr(spec, ',');
        char *lastv = dup_range(lc ? lc + 1 : spec, strlen(lc ? lc + 1 : spec));
        if (!lastv) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        snprintf(last_unit, sizeof last_unit, "%s", unit_suffix(lastv));
        free(lastv);
    }
    const char *p = spec;
    for (size_t i = 0; i < cap && !st; i++) {
        const char *e = strchr(p, ',');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        char *item = dup_range(p, l);
        if (!item) return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
        if (!item[0]) {
            free(item);
            return SPALL_ERROR(SPALL_EPARSE, FLAG " %s: list entry %zu is empty; a list is a,b,c",
                               arg, i + 1);
        }
        double v = (double)i;
        if (!last_unit[0] && needs_unit(k, item)) {
            st = unit_needed(k, arg, item);
            free(item);
            return st;
        }
        if (k->type == SPALL_CASE_DOUBLE && last_unit[0] && is_bare_number(item)) {
            char *u = malloc(strlen(item) + strlen(last_unit) + 2);
            if (!u) {
                free(item);
                return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
            }
            sprintf(u, "%s %s", item, last_unit);
            free(item);
            item = u;
        }
        if (k->type == SPALL_CASE_DOUBLE) {
            char what[96];
            snprintf(what, sizeof what, FLAG " %s (entry %zu)", arg, i + 1);
            st = spall_units_parse(item, k->dim,
                                   (k->flags & SPALL_KEY_ALLOW_INF) ? SPALL_UNITS_ALLOW_INF : 0,
                                   NULL, what, &v);
            if (!st && !isfinite(v)) v = (double)i; /* "inf" depth: keep the index */
        } else if (k->type == SPALL_CASE_INT) {
            char *end;
            v = strtod(item, &end);
            while (isspace((unsigned char)*end))
                end++;
            if (*end || v != floor(v))
                st = SPALL_ERROR(SPALL_EPARSE, FLAG " %s: entry %zu = '%s' must be a whole number",
                                 arg, i + 1, item);
        }
        if (!st) st = add_value(ax, cap, v, item);
        free(item);
        p = e ? e + 1 : p + l;
    }
    return st;
}

spall_status spall_sweep_axis_parse(const spall_case *base, const char *arg, spall_sweep_axis *ax)
{
    memset(ax, 0, sizeof *ax);
    if (!arg) return SPALL_ERROR(SPALL_EINVAL, FLAG ": missing KEY=START:STOP:STEP or KEY=a,b,c");
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg)
        return SPALL_ERROR(SPALL_EPARSE,
                           FLAG " '%s': give KEY=START:STOP:STEP or KEY=a,b,c "
                                "(e.g. operating.speed=7000rpm:16000rpm:50rpm)",
                           arg);
    size_t kl = (size_t)(eq - arg);
    if (kl >= sizeof ax->key) return SPALL_ERROR(SPALL_EPARSE, FLAG " '%s': key too long", arg);
    memcpy(ax->key, arg, kl);
    ax->key[kl] = '\0';
    int di = -1;
    const spall_case_key *k = spall_case_key_find(ax->key, &di);
    if (!k)
        return SPALL_ERROR(SPALL_ENOTFOUND,
                           FLAG " %s: unknown case key '%s' (spall case --explain "
                                "lists the keys)",
                           arg, ax->key);
    if (k->type == SPALL_CASE_ANGLES)
        return SPALL_ERROR(SPALL_EINVAL,
                           FLAG " %s: %s.%s is a list of angles and cannot be swept; "
                                "sweep defect.angle instead",
                           arg, k->section, k->key);
    const char *spec = eq + 1;
    while (isspace((unsigned char)*spec))
        spec++;
    if (!*spec)
        return SPALL_ERROR(SPALL_EPARSE, FLAG " %s: no values; give START:STOP:STEP or a,b,c", arg);
    spall_status st;
    if (strchr(spec, ':')) {
        if (k->type != SPALL_CASE_DOUBLE && k->type != SPALL_CASE_INT)
            return SPALL_ERROR(SPALL_EINVAL, FLAG " %s: %s.%s is not a number: give a list a,b,c",
                               arg, k->section, k->key);
        st = parse_range(k, arg, spec, ax);
    } else {
        st = parse_list(k, arg, spec, ax);
    }
    if (st) {
        spall_sweep_axis_free(ax);
        return st;
    }
    /* table column name: the key with '.' -> '_' (a MATLAB identifier) */
    size_t j = 0;
    for (const char *p = ax->key; *p && j + 1 < sizeof ax->column; p++)
        ax->column[j++] = isalnum((unsigned char)*p) ? *p : '_';
    ax->column[j] = '\0';
    ax->numeric = k->type == SPALL_CASE_DOUBLE || k->type == SPALL_CASE_INT;
    const char *si = k->type == SPALL_CASE_DOUBLE ? spall_dim_si_unit(k->dim) : "";
    snprintf(ax->unit, sizeof ax->unit, "%s", si);
    snprintf(ax->display_unit, sizeof ax->display_unit, "%s", si);
    ax->display_factor = 1.0;
    if (k->type == SPALL_CASE_DOUBLE && k->unit) {
        double f;
        if (spall_units_factor(k->unit, k->dim, &f) == SPALL_OK && f > 0) {
            ax->display_factor = f;
            snprintf(ax->display_unit, sizeof ax->display_unit, "%s", k->unit);
        }
    }
    /* every value must be accepted by the case itself */
    spall_case *c = malloc(sizeof *c);
    if (!c) {
        spall_sweep_axis_free(ax);
        return SPALL_ERROR(SPALL_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < ax->n && !st; i++) {
        memcpy(c, base, sizeof *c);
        st = spall_case_set(c, ax->key, ax->text[i], FLAG);
    }
    free(c);
    if (st) spall_sweep_axis_free(ax);
    return st;
}
