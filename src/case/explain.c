/* spall: writing cases and the descriptor table out: the echo (effective case as INI
 * text, which parses back to the same case), `spall case --explain` text, and the
 * generated docs/case-format.md. All three walk the one table in descriptors.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case/case_impl.h"
#include "case/units_impl.h"
#include "spall/case.h"

static int is_defect(const spall_case_key *k)
{
    return strcmp(k->section, "defect") == 0;
}

static const spall_case_origin *origin_of(const spall_case *c, const spall_case_key *k, int d)
{
    size_t i, slot = 0;
    for (i = 0; i < spall_case_n_keys_ && &spall_case_keys_[i] != k; i++)
        if (is_defect(&spall_case_keys_[i]) == is_defect(k)) slot++;
    return is_defect(k) ? &c->defects[d].origin[slot] : &c->origin[slot];
}

static void type_of(const spall_case_key *k, char *buf, size_t n, const char *sep)
{
    size_t i, used;
    switch (k->type) {
    case SPALL_CASE_DOUBLE: snprintf(buf, n, "%s", spall_dim_name(k->dim)); break;
    case SPALL_CASE_INT: snprintf(buf, n, "integer"); break;
    case SPALL_CASE_BOOL: snprintf(buf, n, "bool"); break;
    case SPALL_CASE_STRING: snprintf(buf, n, "name"); break;
    case SPALL_CASE_ANGLES: snprintf(buf, n, "list of angles"); break;
    case SPALL_CASE_ENUM:
        used = (size_t)snprintf(buf, n, "one of ");
        for (i = 0; k->names[i] && used < n; i++)
            used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? sep : "", k->names[i]);
        break;
    }
}

static const char *default_of(const spall_case_key *k)
{
    if (k->def) return k->def;
    if (k->flags & SPALL_KEY_CATALOGUE) return "(catalogue)";
    if (k->flags & SPALL_KEY_REQUIRED) return "(required)";
    return "(none)";
}

/* ------------------------------------------------------------------ echo */

static void echo_key(const spall_case *c, const spall_case_key *k, int d, FILE *f)
{
    const spall_case_origin *o = origin_of(c, k, d);
    char val[1400], where[300], conv[80] = "";
    spall_case_format_value(c, k, d, val, sizeof val);
    if (o->kind == SPALL_ORIGIN_FILE)
        snprintf(where, sizeof where, "%s:%d", c->source, o->line);
    else
        snprintf(where, sizeof where, "%s", c->override_label);
    if (k->type == SPALL_CASE_DOUBLE && k->unit) {
        double fac, v = *(const double *)((const char *)(is_defect(k) ? (const void *)&c->defects[d] : (const void *)c) + k->offset);
        if (spall_units_factor(k->unit, k->dim, &fac) == SPALL_OK && isfinite(v))
            snprintf(conv, sizeof conv, " (= %.6g %s)", v / fac, k->unit);
    }
    if (o->kind != SPALL_ORIGIN_DEFAULT)
        fprintf(f, "%s = %s ; %s%s\n", k->key, val, where, conv);
    else if ((k->flags & SPALL_KEY_CATALOGUE) || (k->type == SPALL_CASE_ANGLES))
        fprintf(f, "; %s = %s\n", k->key, default_of(k));
    else
        fprintf(f, "; %s = %s ; default%s\n", k->key, val, conv);
}

spall_status spall_case_echo(const spall_case *c, FILE *f)
{
    size_t s, i;
    int d;
    if (!c || !f) return SPALL_ERROR(SPALL_EINVAL, "spall_case_echo: NULL argument");
    fprintf(f, "; spall case, effective values in SI (source: %s)\n", c->source);
    fprintf(f, "; keys set explicitly are active lines; defaults are comments\n");
    for (s = 0; spall_case_sections_[s]; s++) {
        const char *sec = spall_case_sections_[s];
        int is_def = strcmp(sec, "defect") == 0;
        int reps = is_def ? c->defect_count : 1;
        for (d = 0; d < reps; d++) {
            fprintf(f, "\n[%s]\n", sec);
            for (i = 0; i < spall_case_n_keys_; i++) {
                const spall_case_key *k = &spall_case_keys_[i];
                if (strcmp(k->section, sec) != 0) continue;
                echo_key(c, k, is_def ? d : -1, f);
            }
        }
    }
    return ferror(f) ? SPALL_ERROR(SPALL_ESYS, "write error while echoing the case") : SPALL_OK;
}

spall_status spall_case_echo_string(const spall_case *c, char **out)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f;
    spall_status st;
    *out = NULL;
    f = open_memstream(&buf, &len);
    if (!f) return SPALL_ERROR(SPALL_ENOMEM, "cannot open a memory stream for the case echo");
    st = spall_case_echo(c, f);
    if (fclose(f) != 0 && st == SPALL_OK) st = SPALL_ERROR(SPALL_ENOMEM, "case echo: out of memory");
    if (st != SPALL_OK) {
        free(buf);
        return st;
    }
    *out = buf;
    return SPALL_OK;
}

/* ------------------------------------------------------------------ explain */

spall_status spall_case_explain(FILE *f)
{
    size_t s, i;
    if (!f) return SPALL_ERROR(SPALL_EINVAL, "spall_case_explain: NULL stream");
    fprintf(f, "Case-file keys (INI; values take units, stored in SI; a bare number is in the SI unit).\n");
    fprintf(f, "Override any key with --set section.key=value (defect2.key for the second [defect]).\n");
    for (s = 0; spall_case_sections_[s]; s++) {
        const char *sec = spall_case_sections_[s];
        fprintf(f, "\n[%s]%s\n", sec, strcmp(sec, "defect") == 0 ? "  (repeatable, up to 64 sections)" : "");
        for (i = 0; i < spall_case_n_keys_; i++) {
            const spall_case_key *k = &spall_case_keys_[i];
            char type[160], range[96], unit[32] = "";
            double fac;
            if (strcmp(k->section, sec) != 0) continue;
            type_of(k, type, sizeof type, "|");
            spall_case_range_text_(k, range, sizeof range);
            if (k->type == SPALL_CASE_DOUBLE || k->type == SPALL_CASE_ANGLES)
                snprintf(unit, sizeof unit, "%s", spall_case_display_unit_(k, &fac));
            fprintf(f, "  %-24s %-20s default %s", k->key, type, default_of(k));
            if (unit[0]) fprintf(f, "  unit %s", unit);
            if (range[0]) fprintf(f, "  range %s", range);
            fprintf(f, "\n      %s", k->doc);
            if (k->note) fprintf(f, " [%s]", k->note);
            fprintf(f, "\n");
        }
    }
    return ferror(f) ? SPALL_ERROR(SPALL_ESYS, "write error in spall_case_explain") : SPALL_OK;
}

/* ------------------------------------------------------------------ markdown */

static void md_escape(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '|')
            fputs("\\|", f);
        else
            fputc(*s, f);
    }
}

spall_status spall_case_markdown(FILE *f)
{
    size_t s, i;
    int dim;
    if (!f) return SPALL_ERROR(SPALL_EINVAL, "spall_case_markdown: NULL stream");
    fputs("<!-- Generated from src/case/descriptors.c by spall_case_markdown(); do not edit.\n"
          "     Regenerate: build/test_case_docs --write (or spall case --markdown > docs/case-format.md). -->\n"
          "# Case-file format\n\n"
          "A run is described by an INI file with the sections `[bearing]`, `[rotor]`, `[operating]`,\n"
          "`[defect]` (repeatable: each section is one more defect), `[housing]` (read by the housing\n"
          "model, `rotor.model = housing`), `[solver]` and `[output]`.\n"
          "Comments start with `;` or `#` at the beginning of a line; after a value only ` ;` (a blank, then\n"
          "a semicolon) starts a comment. Keys may be indented. A key may appear once per section.\n"
          "Unknown sections and keys are errors that name the nearest valid one. Every key not given takes\n"
          "the default below; `(catalogue)` means the value comes from the catalogue entry `bearing.name`,\n"
          "and setting the key overrides it.\n\n"
          "Any key can be overridden on the command line with `--set section.key=value`, after the file.\n"
          "`--set defect.width=2mm` changes the first defect (creating it if there is none), `defect2.width`\n"
          "the second (created when there is exactly one), and so on. An empty value (`--set solver.step=`)\n"
          "restores the default.\n\n"
          "## Values and units\n\n"
          "A quantity is a number and an optional unit: `12 mm`, `12mm`, `1e-3 m`, `20 µm` or `20 um`,\n"
          "`7.055e9 N/m^1.5`, `2.25e9 N/m^(10/9)`, `200 N·s/m`. It is stored in SI. **A bare number is in\n"
          "the SI unit** of the key's dimension (m, rad, rad/s, N, ...): `width = 0.001` is 1 mm and\n"
          "`contact_angle = 15` is 15 rad, so write the unit. Grammar:\n\n"
          "    quantity := number [unit]            (decimal; `inf` only where the key allows it; never nan)\n"
          "    unit     := term { sep term }        sep: `*`, `·`, `⋅` or a blank multiply; `/` divides the next term\n"
          "    term     := symbol [ ^exp | digits | ² | ³ ]      exp: 1.5, -1.5, (10/9), (-3/2)\n\n"
          "So `N/m^1.5`, `N/m1.5` and `N*m^-1.5` are the same unit; `N·s/m`, `N*s/m`, `N s/m` and `Ns/m`\n"
          "too. Symbols: m, mm, cm, um (µm, μm), nm, km, in; rad, mrad, deg (°), rev; s, ms, us, ns, min, h;\n"
          "Hz, kHz, MHz, rpm; N, mN, kN, MN, GN, Ns; kg, g; Pa, kPa, MPa, GPa; 1 (as in 1/s).\n"
          "An angular speed may be given as a frequency, read as revolutions per second (`200 Hz` = 12000 rpm).\n"
          "A wrong dimension is an error that says what was given and what is needed.\n\n"
          "| dimension | SI unit | usual units |\n|---|---|---|\n",
          f);
    for (dim = 0; dim < SPALL_DIM_N; dim++) {
        fprintf(f, "| %s | %s | ", spall_dim_name((spall_dim)dim),
                spall_dim_si_unit((spall_dim)dim)[0] ? spall_dim_si_unit((spall_dim)dim) : "-");
        md_escape(f, spall_dim_units((spall_dim)dim));
        fputs(" |\n", f);
    }
    fputs("\nBooleans: `true`/`false`, `yes`/`no`, `on`/`off`, `1`/`0`. Names (bearing, model, integrator,\n"
          "contact law) use letters, digits and `- _ . + /`. Lists of angles are comma-separated; a unit on\n"
          "the last entry applies to the bare ones (`0, 120, 240 deg`).\n\n"
          "## Errors\n\n"
          "Every error names the place, the key and what is valid, for example:\n\n"
          "    run.ini:7: '12 Hz' is a frequency; bearing.pitch_diameter needs a length (m, mm, um, in)\n"
          "    run.ini:3: unknown key 'pitch_diam' in [bearing]; did you mean 'pitch_diameter'?\n"
          "    --set defect.width=-1mm: defect.width = '-1mm' (= -1 mm) is out of range; valid: (0, 500] mm\n\n"
          "Contradictory settings are errors too: `step` with `steps_per_period`; `duration` with `periods`;\n"
          "`transient` with `transient_periods`; a transient not shorter than the run; `rtol`/`atol` with a\n"
          "fixed-step integrator or `steps_per_period` with an adaptive one; `angles` whose number differs\n"
          "from `count` (spacing = explicit), `angles` or `seed` where the spacing does not use them; a\n"
          "profile other than rectangular without `drop = finite-size`. The run length is given either as\n"
          "`periods`/`transient_periods` or as `duration`/`transient`, never mixed; `--set` cannot remove a\n"
          "key, so a case file that counts in periods keeps doing so. A standing shaft (`operating.speed =\n"
          "0`) has infinite section periods: it runs only from a case that gives `duration`, `transient` and\n"
          "(fixed-step integrators) `step` in seconds, and then has no Poincaré section, no period-based\n"
          "outputs and motion \"unresolved\". Upper range limits that\n"
          "no source gives are sanity bounds (chosen) that catch unit slips: a bare `pitch_diameter = 23.5`\n"
          "is 23.5 m and is rejected by the 20 m bound.\n",
          f);
    for (s = 0; spall_case_sections_[s]; s++) {
        const char *sec = spall_case_sections_[s];
        fprintf(f, "\n## [%s]%s\n\n", sec,
                strcmp(sec, "defect") == 0 ? " (repeatable, up to 64 sections)" : "");
        fputs("| key | type | unit | default | range | description |\n|---|---|---|---|---|---|\n", f);
        for (i = 0; i < spall_case_n_keys_; i++) {
            const spall_case_key *k = &spall_case_keys_[i];
            char type[160], range[96];
            double fac;
            if (strcmp(k->section, sec) != 0) continue;
            type_of(k, type, sizeof type, ", ");
            spall_case_range_text_(k, range, sizeof range);
            fprintf(f, "| `%s` | ", k->key);
            md_escape(f, type);
            fprintf(f, " | %s | ", (k->type == SPALL_CASE_DOUBLE || k->type == SPALL_CASE_ANGLES) &&
                                           spall_case_display_unit_(k, &fac)[0] ? spall_case_display_unit_(k, &fac) : "-");
            md_escape(f, default_of(k));
            fputs(" | ", f);
            md_escape(f, range[0] ? range : "-");
            fputs(" | ", f);
            md_escape(f, k->doc);
            if (k->note) {
                fputs(" *Source: ", f);
                md_escape(f, k->note);
                fputs(".*", f);
            }
            if (k->read_by) {
                fputs(k->read_by[0] ? " *Read by: " : " *Read by no model (refused in a case).*", f);
                if (k->read_by[0]) {
                    md_escape(f, k->read_by);
                    fputs("; set for another model, it is refused.*", f);
                }
            }
            fputs(" |\n", f);
        }
        if (strcmp(sec, "solver") == 0)
            fputs("\nThe switches `kink_landing`, `kink_memory` and `fused` (valid: true, false) are recorded\n"
                  "in summary.json (`solver`) and in a sweep's manifest.json and summary.json; `spall sweep\n"
                  "--resume` under another value is refused, naming the key. `kink_landing` and `kink_memory`\n"
                  "change the steps an adaptive integrator takes (other bits); `fused = false` gives the same\n"
                  "bits, slower. The element-loop kernel of rotor2dof (scalar, sse2, avx: the same bits) is\n"
                  "the fastest the CPU runs, or the one the environment variable `SPALL_KERNEL=scalar|sse2|avx`\n"
                  "names; summary.json records it as `solver.kernel_used` (`pow` for a contact exponent other\n"
                  "than 3/2, null for a model without one).\n",
                  f);
    }
    fputs("\n## The built-in default case\n\n"
          "`spall simulate` with no case file runs this (seed 000, SKF 6002, 12000 rpm, 1 mm outer-race defect):\n\n"
          "```ini\n",
          f);
    fputs(spall_case_default_text_, f);
    fputs("```\n", f);
    return ferror(f) ? SPALL_ERROR(SPALL_ESYS, "write error in spall_case_markdown") : SPALL_OK;
}

/* ------------------------------------------------------------------ JSON echo */

#include <cjson/cJSON.h>

/* One key as {"value": ..., "unit": ..., "origin": ...}. Returns NULL on allocation failure. */
static cJSON *json_key(const spall_case *c, const spall_case_key *k, int d)
{
    const spall_case_origin *o = origin_of(c, k, d);
    const char *base = is_defect(k) ? (const char *)&c->defects[d] : (const char *)c;
    const void *p = base + k->offset;
    cJSON *obj = cJSON_CreateObject(), *v = NULL;
    char where[300];
    if (!obj) return NULL;
    if (o->kind == SPALL_ORIGIN_DEFAULT && (k->flags & SPALL_KEY_CATALOGUE)) {
        v = cJSON_CreateNull();
        snprintf(where, sizeof where, "catalogue");
    } else {
        switch (k->type) {
        case SPALL_CASE_DOUBLE: {
            double x = *(const double *)p;
            v = isfinite(x) ? cJSON_CreateNumber(x) : cJSON_CreateString(x > 0 ? "inf" : "-inf");
            break;
        }
        case SPALL_CASE_INT: v = cJSON_CreateNumber(*(const int *)p); break;
        case SPALL_CASE_BOOL: v = cJSON_CreateBool(*(const int *)p); break;
        case SPALL_CASE_STRING: v = cJSON_CreateString((const char *)p); break;
        case SPALL_CASE_ENUM: {
            char txt[64];
            spall_case_format_value(c, k, d, txt, sizeof txt);
            v = cJSON_CreateString(txt);
            break;
        }
        case SPALL_CASE_ANGLES: v = cJSON_CreateDoubleArray(c->defects[d].angles, c->defects[d].n_angles); break;
        }
        if (o->kind == SPALL_ORIGIN_FILE)
            snprintf(where, sizeof where, "%s:%d", c->source, o->line);
        else if (o->kind == SPALL_ORIGIN_OVERRIDE)
            snprintf(where, sizeof where, "%s", c->override_label);
        else
            snprintf(where, sizeof where, "default");
    }
    if (!v) {
        cJSON_Delete(obj);
        return NULL;
    }
    cJSON_AddItemToObject(obj, "value", v);
    if (k->type == SPALL_CASE_DOUBLE || k->type == SPALL_CASE_ANGLES) {
        const char *u = spall_dim_si_unit(k->dim);
        if (u[0] && !cJSON_AddStringToObject(obj, "unit", u)) goto fail;
    }
    if (!cJSON_AddStringToObject(obj, "origin", where)) goto fail;
    return obj;
fail:
    cJSON_Delete(obj);
    return NULL;
}

/* All keys of section sec (defect d, or -1) into a new object. */
static cJSON *json_section(const spall_case *c, const char *sec, int d)
{
    cJSON *obj = cJSON_CreateObject();
    size_t i;
    if (!obj) return NULL;
    for (i = 0; i < spall_case_n_keys_; i++) {
        const spall_case_key *k = &spall_case_keys_[i];
        cJSON *item;
        if (strcmp(k->section, sec) != 0) continue;
        item = json_key(c, k, d);
        if (!item) {
            cJSON_Delete(obj);
            return NULL;
        }
        cJSON_AddItemToObject(obj, k->key, item);
    }
    return obj;
}

spall_status spall_case_echo_json(const spall_case *c, char **out)
{
    /* Steps: one object per section in file order, "defects" as an array of [defect]
     * objects, then print (cJSON prints doubles so that they read back exactly). */
    cJSON *root;
    size_t s;
    int d;
    if (!c || !out) return SPALL_ERROR(SPALL_EINVAL, "spall_case_echo_json: NULL argument");
    *out = NULL;
    root = cJSON_CreateObject();
    if (!root || !cJSON_AddStringToObject(root, "source", c->source)) goto nomem;
    for (s = 0; spall_case_sections_[s]; s++) {
        const char *sec = spall_case_sections_[s];
        if (strcmp(sec, "defect") == 0) {
            cJSON *arr = cJSON_AddArrayToObject(root, "defects");
            if (!arr) goto nomem;
            for (d = 0; d < c->defect_count; d++) {
                cJSON *obj = json_section(c, sec, d);
                if (!obj) goto nomem;
                cJSON_AddItemToArray(arr, obj);
            }
        } else {
            cJSON *obj = json_section(c, sec, -1);
            if (!obj) goto nomem;
            cJSON_AddItemToObject(root, sec, obj);
        }
    }
    *out = cJSON_Print(root);
    cJSON_Delete(root);
    if (!*out) return SPALL_ERROR(SPALL_ENOMEM, "case echo as JSON: out of memory");
    return SPALL_OK;
nomem:
    cJSON_Delete(root);
    return SPALL_ERROR(SPALL_ENOMEM, "case echo as JSON: out of memory");
}
