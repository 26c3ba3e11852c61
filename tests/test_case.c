/* Case files: the built-in default case has the seed 000 values (Zhao et al. 2019,
 * Table 1 and solver protocol), every error type reports its file:line (or --set),
 * the key and the valid range or nearest name, repeated [defect] sections make new
 * defects, --set works on each type, and echo -> parse gives back the same case. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/case.h"

#define PI 3.14159265358979323846

static spall_case C; /* large: keep off the stack */
static spall_case C2;

/* Parse text, expect failure with status and message fragments. */
static void bad(const char *label, const char *text, spall_status code, const char *n1, const char *n2)
{
    spall_status st;
    char what[200];
    spall_clear_error();
    st = spall_case_parse_string(&C, text, "t.ini");
    if (st == SPALL_OK) st = spall_case_validate(&C);
    snprintf(what, sizeof what, "%s: status", label);
    CHECK_INT(what, (long)code, (long)st);
    snprintf(what, sizeof what, "%s: exit code (bad input)", label);
    CHECK_INT(what, 2, spall_status_exit_code(st));
    snprintf(what, sizeof what, "%s: message", label);
    CHECK_CONTAINS(what, spall_last_error(), n1);
    if (n2) CHECK_CONTAINS(what, spall_last_error(), n2);
}

static void bad_set(const char *label, const char *base, const char *assign, spall_status code, const char *n1,
                    const char *n2)
{
    spall_status st;
    char what[200];
    if (base)
        spall_case_parse_string(&C, base, "t.ini");
    else
        spall_case_default(&C);
    spall_clear_error();
    st = spall_case_set_arg(&C, assign, "--set");
    if (st == SPALL_OK) st = spall_case_validate(&C);
    snprintf(what, sizeof what, "%s: status", label);
    CHECK_INT(what, (long)code, (long)st);
    snprintf(what, sizeof what, "%s: exit code (bad input)", label);
    CHECK_INT(what, 2, spall_status_exit_code(st));
    snprintf(what, sizeof what, "%s: message", label);
    CHECK_CONTAINS(what, spall_last_error(), n1);
    if (n2) CHECK_CONTAINS(what, spall_last_error(), n2);
}

static void write_file(const char *path, const char *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) return;
    fwrite(data, 1, n, f);
    fclose(f);
}

/* Compare every key's value and set/unset state of two cases; returns mismatches. */
static int compare_cases(const spall_case *a, const spall_case *b)
{
    size_t i;
    int bad_n = 0, d;
    char va[1400], vb[1400];
    if (a->defect_count != b->defect_count) return 1000;
    for (i = 0; i < spall_case_key_count(); i++) {
        const spall_case_key *k = spall_case_key_get(i);
        int nd = strcmp(k->section, "defect") == 0 ? a->defect_count : 1;
        for (d = 0; d < nd; d++) {
            int dd = strcmp(k->section, "defect") == 0 ? d : -1;
            char dotted[96];
            spall_case_format_value(a, k, dd, va, sizeof va);
            spall_case_format_value(b, k, dd, vb, sizeof vb);
            if (dd > 0)
                snprintf(dotted, sizeof dotted, "defect%d.%s", dd + 1, k->key);
            else
                snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->key);
            if (strcmp(va, vb) != 0 || spall_case_is_set(a, dotted) != spall_case_is_set(b, dotted)) {
                printf("  mismatch %s: '%s' (set %d) vs '%s' (set %d)\n", dotted, va, spall_case_is_set(a, dotted), vb,
                       spall_case_is_set(b, dotted));
                bad_n++;
            }
        }
    }
    /* the doubles bit for bit (format_value prints the shortest exact text, but be sure) */
    if (memcmp(&a->bearing, &b->bearing, sizeof a->bearing) != 0) bad_n++;
    if (memcmp(&a->rotor, &b->rotor, sizeof a->rotor) != 0) bad_n++;
    if (memcmp(&a->operating, &b->operating, sizeof a->operating) != 0) bad_n++;
    if (memcmp(&a->solver, &b->solver, sizeof a->solver) != 0) bad_n++;
    if (memcmp(&a->output, &b->output, sizeof a->output) != 0) bad_n++;
    for (d = 0; d < a->defect_count; d++) {
        if (a->defects[d].width != b->defects[d].width || a->defects[d].angle != b->defects[d].angle ||
            a->defects[d].n_angles != b->defects[d].n_angles ||
            memcmp(a->defects[d].angles, b->defects[d].angles, (size_t)a->defects[d].n_angles * sizeof(double)) != 0)
            bad_n++;
    }
    return bad_n;
}

static void round_trip(const char *label, const spall_case *a)
{
    char *text = NULL, what[160];
    spall_status st = spall_case_echo_string(a, &text);
    snprintf(what, sizeof what, "%s: echo", label);
    CHECK_INT(what, SPALL_OK, st);
    if (!text) return;
    st = spall_case_parse_string(&C2, text, "echo");
    snprintf(what, sizeof what, "%s: echo parses back", label);
    CHECK_TRUE(what, st == SPALL_OK, spall_last_error());
    snprintf(what, sizeof what, "%s: echo -> parse mismatches", label);
    if (!CHECK_INT(what, 0, compare_cases(a, &C2))) printf("%s\n", text);
    snprintf(what, sizeof what, "%s: echo of echo validates", label);
    CHECK_INT(what, (long)spall_case_validate(a), (long)spall_case_validate(&C2));
    free(text);
}

int main(void)
{
    spall_status st;
    char buf[512];
    size_t i;

    /* ---- 1. the built-in default case: seed 000 Table 1 and its solver protocol */
    st = spall_case_default(&C);
    CHECK_TRUE("default case parses", st == SPALL_OK, spall_last_error());
    CHECK_INT("default case validates", SPALL_OK, spall_case_validate(&C));
    CHECK_CONTAINS("bearing SKF 6002", C.bearing.name, "6002");
    CHECK_CLOSE("u = 20 um (Table 1)", 20e-6, C.bearing.clearance, 1e-15);
    CHECK_CLOSE("K = 7.055e9 N/m^1.5 (Table 1)", 7.055e9, C.bearing.contact_stiffness, 0);
    CHECK_CLOSE("M = 0.6 kg (Table 1)", 0.6, C.rotor.mass, 0);
    CHECK_CLOSE("C = 200 N s/m (Table 1)", 200, C.rotor.damping, 0);
    CHECK_CLOSE("12000 rpm = 400 pi rad/s", 400 * PI, C.operating.speed, 1e-15);
    CHECK_CLOSE("F_r = 6 N (Table 1)", 6, C.operating.radial_load, 0);
    CHECK_INT("inner ring rotates", SPALL_RING_INNER, C.operating.rotating_ring);
    CHECK_INT("one defect", 1, C.defect_count);
    CHECK_INT("on the outer race", SPALL_CASE_RACE_OUTER, C.defects[0].race);
    CHECK_CLOSE("W = 1 mm", 1e-3, C.defects[0].width, 1e-15);
    CHECK_TRUE("depth = inf (seed 000 assumption)", isinf(C.defects[0].depth), NULL);
    CHECK_CLOSE_ABS("at 0 deg", 0, C.defects[0].angle, 0);
    CHECK_INT("drop = seed000", SPALL_CASE_DROP_SEED000, C.defects[0].drop);
    CHECK_CONTAINS("rk4", C.solver.integrator, "rk4");
    CHECK_INT("h = T_vc/1000", 1000, C.solver.steps_per_period);
    CHECK_INT("N_t = 500", 500, C.solver.periods);
    CHECK_INT("keep from 100 (chosen for the diagnosis; seed 000 keeps from 450)", 100, C.solver.transient_periods);
    CHECK_INT("period = ballpass (T_vc)", SPALL_PERIOD_BALLPASS, C.solver.period);
    CHECK_INT("clearance set explicitly", 1, spall_case_is_set(&C, "bearing.clearance"));
    CHECK_INT("pitch diameter from the catalogue", 0, spall_case_is_set(&C, "bearing.pitch_diameter"));
    spall_case_where(&C, "bearing.clearance", buf, sizeof buf);
    CHECK_CONTAINS("where clearance was set", buf, "<default case>:7");
    spall_case_where(&C, "rotor.friction", buf, sizeof buf);
    CHECK_CONTAINS("friction is a default", buf, "default");
    round_trip("default case", &C);

    /* every default in the table is accepted by its own parser */
    spall_case_init(&C);
    for (i = 0; i < spall_case_key_count(); i++) {
        const spall_case_key *k = spall_case_key_get(i);
        char dotted[96], what[160];
        if (!k->def) continue;
        snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->key);
        snprintf(what, sizeof what, "default of %s ('%s') parses", dotted, k->def);
        CHECK_TRUE(what, spall_case_set(&C, dotted, k->def, "--set") == SPALL_OK, spall_last_error());
    }
    CHECK_INT("table has under SPALL_CASE_MAX_KEYS keys", 1, spall_case_key_count() < SPALL_CASE_MAX_KEYS + SPALL_CASE_MAX_DEFECT_KEYS);

    /* ---- 2. a full file with units, comments, indentation, repeated defects */
    {
        const char *text = "; a test case\n"
                           "[bearing]\n"
                           "name = 6205-2RS\n"
                           "  element_diameter = 7.94 mm   ; indented, inline comment\n"
                           "pitch_diameter = 39.04mm\n"
                           "contact_angle = 15 deg\n"
                           "elements = 9\n"
                           "type = deep-groove\n"
                           "youngs_modulus = 208 GPa\n"
                           "density = 7850 kg/m^3\n"
                           "[rotor]\n"
                           "damping = 200 N\xC2\xB7s/m\n"
                           "gravity = 9.81 m/s^2\n"
                           "[operating]\n"
                           "speed = 1797 rpm\n"
                           "[ defect ]\n"
                           "race = inner\n"
                           "width = 0.5 mm\n"
                           "[defect]\n"
                           "width = 2 mm\n"
                           "count = 3\n"
                           "spacing = explicit\n"
                           "angles = 0, 120, 240 deg\n"
                           "[defect]\n"
                           "width = 1 mm\n"
                           "count = 2\n"
                           "spacing = random\n"
                           "seed = 42\n"
                           "profile = half-sine\n"
                           "drop = finite-size\n"
                           "depth = 20 um\n"
                           "[solver]\n"
                           "integrator = dopri5\n"
                           "rtol = 1e-10\n"
                           "duration = 0.5 s\n"
                           "transient = 100 ms\n"
                           "sample_rate = 50 kHz\n"
                           "[output]\n"
                           "plots = yes\n"
                           "poincare = shaft\n";
        st = spall_case_parse_string(&C, text, "full.ini");
        CHECK_TRUE("full file parses", st == SPALL_OK, spall_last_error());
        CHECK_INT("full file validates", SPALL_OK, spall_case_validate(&C));
        CHECK_INT("full file: adaptive integrator accepts rtol", SPALL_OK, spall_case_validate_integrator(&C, 1));
        CHECK_CLOSE("indented key read (7.94 mm)", 7.94e-3, C.bearing.element_diameter, 1e-15);
        CHECK_CLOSE("39.04mm", 39.04e-3, C.bearing.pitch_diameter, 1e-15);
        CHECK_CLOSE("15 deg", 15 * PI / 180, C.bearing.contact_angle, 1e-15);
        CHECK_CLOSE("1797 rpm", 1797 * 2 * PI / 60, C.operating.speed, 1e-15);
        CHECK_CLOSE("208 GPa", 208e9, C.bearing.youngs_modulus, 0);
        CHECK_INT("three [defect] sections", 3, C.defect_count);
        CHECK_INT("defect 1 header line ('[ defect ]')", 16, C.defects[0].header_line);
        CHECK_INT("defect 2 header line", 19, C.defects[1].header_line);
        CHECK_INT("defect 1 inner", SPALL_CASE_RACE_INNER, C.defects[0].race);
        CHECK_CLOSE("defect 1 width", 0.5e-3, C.defects[0].width, 1e-15);
        CHECK_INT("defect 2 is outer (default)", SPALL_CASE_RACE_OUTER, C.defects[1].race);
        CHECK_INT("defect 2 three angles", 3, C.defects[1].n_angles);
        CHECK_CLOSE("defect 2 angle 3 = 240 deg", 4 * PI / 3, C.defects[1].angles[2], 1e-15);
        CHECK_INT("defect 3 seed", 42, C.defects[2].seed);
        CHECK_INT("defect 3 profile", SPALL_PROFILE_HALF_SINE, C.defects[2].profile);
        CHECK_CLOSE("defect 3 depth 20 um", 20e-6, C.defects[2].depth, 1e-15);
        CHECK_INT("plots = yes", 1, C.output.plots);
        CHECK_INT("width of defect 3 set", 1, spall_case_is_set(&C, "defect3.width"));
        CHECK_INT("count of defect 1 not set", 0, spall_case_is_set(&C, "defect.count"));
        spall_case_where(&C, "defect2.angles", buf, sizeof buf);
        CHECK_CONTAINS("where defect2.angles was set", buf, "full.ini:23");
        round_trip("full file", &C);
    }

    /* railway form: omega = v / R (seed 002: 300 km/h on a 0.46 m wheel = 181.16 rad/s) */
    st = spall_case_parse_string(&C, "[operating]\ntrain_speed = 300 km/h\n", "rail.ini");
    CHECK_INT("train speed parses", SPALL_OK, st);
    CHECK_INT("train speed validates", SPALL_OK, spall_case_validate(&C));
    CHECK_CLOSE("shaft speed = v/R", (300 / 3.6) / 0.46, spall_case_shaft_speed(&C), 1e-15);
    st = spall_case_parse_string(&C, "[bearing]\nline_stiffness = 1 N/mm^(10/9)\n", "trb.ini");
    CHECK_INT("line stiffness parses", SPALL_OK, st);
    CHECK_CLOSE("1 N/mm^(10/9) = 10^(10/3) N/m^(10/9)", pow(10, 10.0 / 3), C.bearing.line_stiffness, 4e-16);
    CHECK_CLOSE("default case: shaft speed = speed", 400 * 3.14159265358979323846,
                (spall_case_default(&C2), spall_case_shaft_speed(&C2)), 1e-15);
    {
        size_t nd = 0, ng = 0;
        for (i = 0; i < spall_case_key_count(); i++) {
            if (strcmp(spall_case_key_get(i)->section, "defect") == 0)
                nd++;
            else
                ng++;
        }
        CHECK_TRUE("keys outside [defect] fit SPALL_CASE_MAX_KEYS", ng <= SPALL_CASE_MAX_KEYS, NULL);
        CHECK_TRUE("[defect] keys fit SPALL_CASE_MAX_DEFECT_KEYS", nd <= SPALL_CASE_MAX_DEFECT_KEYS, NULL);
    }

    /* ---- 3. syntax and name errors, at file:line */
    bad("syntax error", "[bearing]\nname = 6002\npitch_diameter 23.5 mm\n", SPALL_EPARSE,
        "t.ini:3: syntax error in 'pitch_diameter 23.5 mm'", "expected 'key = value'");
    bad("unterminated header", "[bearing]\n[rotor\nmass = 1\n", SPALL_EPARSE, "t.ini:2: syntax error in '[rotor'", NULL);
    bad("unknown section", "[bearing]\nname = 6002\n[bearng]\nname = x\n", SPALL_ENOTFOUND,
        "t.ini:3: unknown section [bearng]; did you mean [bearing]?", NULL);
    bad("unknown section, nothing close", "[wibblewobble]\n", SPALL_ENOTFOUND, "t.ini:1: unknown section [wibblewobble]",
        "valid sections: [bearing], [rotor]");
    bad("unknown key", "[bearing]\n\npitch_diam = 23.5 mm\n", SPALL_ENOTFOUND,
        "t.ini:3: unknown key 'pitch_diam' in [bearing]; did you mean 'pitch_diameter'?", NULL);
    bad("key in the wrong section", "[rotor]\nspeed = 100 rpm\n", SPALL_ENOTFOUND,
        "t.ini:2: unknown key 'speed' in [rotor]; 'speed' belongs in [operating]", NULL);
    bad("key of another section, with a near one here", "[operating]\nangle = 10 deg\n", SPALL_ENOTFOUND,
        "t.ini:2: unknown key 'angle' in [operating]; did you mean 'load_angle'? ('angle' belongs in [defect])", NULL);
    st = spall_case_parse_string(&C, "\xEF\xBB\xBF[rotor]\nmass = 2 kg\n", "bom.ini");
    CHECK_INT("UTF-8 BOM before the first header", SPALL_OK, st);
    CHECK_CLOSE("key after a BOM header is read", 2.0, C.rotor.mass, 0);
    bad("unknown key, nothing close", "[output]\nxyzzyplugh = 1\n", SPALL_ENOTFOUND,
        "valid keys in [output]: timeseries, contact_forces", NULL);
    bad("key before any section", "mass = 1 kg\n[rotor]\n", SPALL_EPARSE,
        "t.ini:1: key 'mass' comes before any [section]; it belongs in [rotor]", NULL);
    bad("duplicate key", "[rotor]\nmass = 1 kg\n; c\nmass = 2 kg\n", SPALL_EPARSE,
        "t.ini:4: duplicate key 'mass' in [rotor] (rotor.mass, first set at line 2)", NULL);
    bad("duplicate key in one defect", "[defect]\nwidth = 1 mm\nwidth = 2 mm\n", SPALL_EPARSE,
        "t.ini:3: duplicate key 'width' in [defect]", NULL);
    bad("empty file", "", SPALL_EFORMAT, "t.ini:1: no [section] found", NULL);
    bad("comments only", "; nothing\n# here\n\n", SPALL_EFORMAT, "t.ini:3: no [section] found", NULL);
    {
        char longline[400];
        memset(longline, 'x', sizeof longline);
        memcpy(longline, "[rotor]\nmodel = ", 16);
        longline[sizeof longline - 1] = '\0';
        bad("line too long", longline, SPALL_EPARSE, "t.ini:2: line too long", NULL);
    }
    /* first error wins: a bad value on line 2 before a syntax error on line 3 */
    bad("first error by line", "[rotor]\nmass = -1 kg\njunk line\n", SPALL_ERANGE, "t.ini:2: rotor.mass", NULL);
    bad("syntax error before a bad value", "[rotor]\njunk line\nmass = -1 kg\n", SPALL_EPARSE, "t.ini:2: syntax error",
        NULL);

    /* ---- 4. bad values: units, ranges, names, non-finite */
    bad("wrong dimension", "[bearing]\n\npitch_diameter = 12 Hz\n", SPALL_EUNITS,
        "t.ini:3: '12 Hz' is a frequency; bearing.pitch_diameter needs a length (m, mm, um, in)", NULL);
    bad("unknown unit", "[operating]\nradial_load = 6 Nn\n", SPALL_EUNITS,
        "t.ini:2: unknown unit 'Nn' in '6 Nn'; did you mean 'N'?", "needs a force (N, kN)");
    bad("out of range, open bound", "[bearing]\npoisson_ratio = 0.5\n", SPALL_ERANGE,
        "t.ini:2: bearing.poisson_ratio = '0.5' (= 0.5) is out of range; valid: [0, 0.5)", NULL);
    bad("negative width", "[defect]\nwidth = -1 mm\n", SPALL_ERANGE,
        "t.ini:2: defect.width = '-1 mm' (= -1 mm) is out of range; valid: (0, 500] mm", NULL);
    bad("negative width, second defect", "[defect]\nwidth = 1 mm\n[defect]\nwidth = -0.5mm\n", SPALL_ERANGE,
        "t.ini:4: defect2.width = '-0.5mm'", NULL);
    bad("zero count", "[defect]\nwidth = 1 mm\ncount = 0\n", SPALL_ERANGE, "t.ini:3: defect.count = 0 is out of range; valid: [1, 64]",
        NULL);
    bad("bare number is SI: 23.5 (meant as mm) is 23.5 m", "[bearing]\npitch_diameter = 23.5\n", SPALL_ERANGE,
        "t.ini:2: bearing.pitch_diameter = '23.5' (= 23500 mm) is out of range; valid: (0, 20000] mm", NULL);
    bad("conformity <= 0.5", "[bearing]\ninner_conformity = 0.5\n", SPALL_ERANGE, "valid: (0.5, 1]", NULL);
    bad("nan", "[rotor]\nmass = nan\n", SPALL_ERANGE, "t.ini:2: rotor.mass = 'nan': not a finite number", NULL);
    bad("inf where not allowed", "[rotor]\nmass = inf kg\n", SPALL_ERANGE, "t.ini:2: rotor.mass = 'inf kg': infinite values are not allowed", NULL);
    bad("non-number", "[solver]\nperiods = lots\n", SPALL_EPARSE, "t.ini:2: solver.periods = 'lots': not a number", NULL);
    bad("fractional count", "[bearing]\nelements = 8.5\n", SPALL_EPARSE, "t.ini:2: bearing.elements = '8.5': not a whole number",
        NULL);
    bad("unknown enum name", "[defect]\nwidth = 1 mm\nprofile = triangle\n", SPALL_EINVAL,
        "t.ini:3: defect.profile = 'triangle' is not valid; did you mean 'triangular'?",
        "valid: rectangular, triangular, parabolic, half-sine");
    bad("bad bool", "[output]\nmat = maybe\n", SPALL_EPARSE, "t.ini:2: output.mat = 'maybe' is not a boolean", NULL);
    bad("bad name", "[solver]\nintegrator = rk4;x\n", SPALL_EINVAL, "t.ini:2: solver.integrator = 'rk4;x': character ';' not allowed",
        NULL);
    bad("bad angle list", "[defect]\nwidth = 1 mm\nangles = 0, , 240 deg\n", SPALL_EPARSE, "t.ini:3: defect.angles = '0, , 240 deg': entry 2 is empty",
        NULL);
    bad("angle list entry out of range", "[defect]\nwidth = 1 mm\nangles = 0, 400 deg\n", SPALL_ERANGE,
        "defect.angles entry 2 = '400 deg' is out of range; valid: [-360, 360] deg", NULL);
    bad("angle list wrong unit", "[defect]\nwidth = 1 mm\nangles = 0 deg, 3 mm\n", SPALL_EUNITS,
        "'3 mm' is a length; defect.angles entry 2 needs an angle", NULL);

    /* ---- 5. contradictions (spall_case_validate) */
    bad("step and steps_per_period", "[solver]\nstep = 1 us\nsteps_per_period = 1000\n", SPALL_EINVAL,
        "solver.step (t.ini:2) and solver.steps_per_period (t.ini:3)", "not both");
    bad("duration and periods", "[solver]\nperiods = 100\nduration = 1 s\n", SPALL_EINVAL,
        "solver.duration (t.ini:3) and solver.periods (t.ini:2)", NULL);
    bad("transient and transient_periods", "[solver]\nduration = 1 s\ntransient = 0.1 s\ntransient_periods = 10\n",
        SPALL_EINVAL, "solver.transient (t.ini:3) and solver.transient_periods (t.ini:4)", NULL);
    bad("transient >= duration", "[solver]\nduration = 100 ms\ntransient = 0.1 s\n", SPALL_EINVAL,
        "solver.transient (t.ini:3) and solver.duration (t.ini:2): the transient must be shorter than the duration", NULL);
    bad("transient_periods >= periods", "[solver]\nperiods = 450\n", SPALL_EINVAL,
        "solver.transient_periods (default) and solver.periods (t.ini:2): transient_periods = 450 must be < periods = 450", NULL);
    bad("transient time without duration", "[solver]\ntransient = 1 s\n", SPALL_EINVAL, "a transient time needs solver.duration",
        NULL);
    bad("point and line contact constants", "[bearing]\ncontact_stiffness = 7e9 N/m^1.5\nline_stiffness = 2.25e9 N/m^(10/9)\n",
        SPALL_EINVAL, "bearing.contact_stiffness (t.ini:2) and bearing.line_stiffness (t.ini:3)", NULL);
    bad("line constant in the point-contact key", "[bearing]\ncontact_stiffness = 2.25e9 N/m^(10/9)\n", SPALL_EUNITS,
        "is a line-contact stiffness (n = 10/9); bearing.contact_stiffness needs a Hertz stiffness (n = 3/2)", NULL);
    bad("speed and train speed", "[operating]\nspeed = 100 rpm\ntrain_speed = 300 km/h\n", SPALL_EINVAL,
        "operating.train_speed (t.ini:3) and operating.speed (t.ini:2)", NULL);
    bad("wheel radius without train speed", "[operating]\nwheel_radius = 0.43 m\n", SPALL_EINVAL,
        "wheel_radius is used only with train_speed", NULL);
    bad("count != number of angles", "[defect]\nwidth = 1 mm\ncount = 3\nspacing = explicit\nangles = 0, 90 deg\n",
        SPALL_EINVAL, "t.ini:1: defect: spacing = explicit needs one angle per defect: count = 3 but angles has 2 entries", NULL);
    bad("angles with uniform spacing", "[defect]\nwidth = 1 mm\ncount = 2\nangles = 0, 90 deg\n", SPALL_EINVAL,
        "defect.angles (t.ini:4) and defect.spacing (default): angles apply only to spacing = explicit", NULL);
    bad("seed without random spacing", "[defect]\nwidth = 1 mm\nseed = 3\n", SPALL_EINVAL,
        "defect.seed (t.ini:3) and defect.spacing (default)", NULL);
    bad("profile without finite-size drop", "[defect]\nwidth = 1 mm\nprofile = parabolic\n", SPALL_EINVAL,
        "defect.profile (t.ini:3) and defect.drop (default)", "finite-size");
    bad("defect without width", "[rotor]\nmass = 1 kg\n\n[defect]\nrace = inner\n", SPALL_EINVAL,
        "t.ini:4: [defect] defect has no width; defect.width is required", NULL);
    bad("empty second defect section", "[defect]\nwidth = 1 mm\n[defect]\n", SPALL_EINVAL,
        "t.ini:3: [defect] defect2 has no width", NULL);
    st = spall_case_parse_string(&C, "[solver]\nrtol = 1e-9\n", "t.ini");
    CHECK_INT("rtol parses", SPALL_OK, st);
    CHECK_INT("rtol with a fixed-step integrator", SPALL_EINVAL, spall_case_validate_integrator(&C, 0));
    CHECK_CONTAINS("rtol/fixed-step message", spall_last_error(),
                   "solver.rtol (t.ini:2) and solver.integrator (default): a fixed-step integrator has no tolerance");
    CHECK_INT("rtol with an adaptive integrator", SPALL_OK, spall_case_validate_integrator(&C, 1));
    spall_case_parse_string(&C, "[solver]\nsteps_per_period = 200\n", "t.ini");
    CHECK_INT("steps_per_period with an adaptive integrator", SPALL_EINVAL, spall_case_validate_integrator(&C, 1));
    CHECK_CONTAINS("steps_per_period/adaptive message", spall_last_error(), "an adaptive integrator chooses its steps");

    /* ---- 6. files: missing, binary */
    {
        char path[1024];
        snprintf(path, sizeof path, "%s/test_case_missing_dir/none.ini", SPALL_BINARY_DIR);
        CHECK_INT("missing file", SPALL_EIO, spall_case_parse_file(&C, path));
        CHECK_CONTAINS("missing file message", spall_last_error(), "none.ini: cannot open case file");
        CHECK_INT("a directory as case file", SPALL_EIO, spall_case_parse_file(&C, SPALL_BINARY_DIR));
        CHECK_CONTAINS("directory message", spall_last_error(), "cannot read the case file: Is a directory");
        snprintf(path, sizeof path, "%s/test_case_binary.ini", SPALL_BINARY_DIR);
        write_file(path, "[rotor]\nmass\0\x01\x02 = 1\n", 19);
        CHECK_INT("binary file", SPALL_EFORMAT, spall_case_parse_file(&C, path));
        CHECK_CONTAINS("binary file message", spall_last_error(), "test_case_binary.ini:2: binary data (a NUL byte)");
        snprintf(path, sizeof path, "%s/test_case_ok.ini", SPALL_BINARY_DIR);
        write_file(path, spall_case_default_text(), strlen(spall_case_default_text()));
        CHECK_INT("default case from a file", SPALL_OK, spall_case_parse_file(&C, path));
        CHECK_CLOSE("file: K", 7.055e9, C.bearing.contact_stiffness, 0);
        spall_case_where(&C, "defect.width", buf, sizeof buf);
        CHECK_CONTAINS("file: where defect.width", buf, "test_case_ok.ini:20");
        snprintf(path, sizeof path, "%s/test_case_junk.ini", SPALL_BINARY_DIR);
        write_file(path, "\x7f" "ELF\x02\x01\x01\nrandom junk\n", 17);
        CHECK_INT("junk file", SPALL_EPARSE, spall_case_parse_file(&C, path));
        CHECK_CONTAINS("junk file message", spall_last_error(), "test_case_junk.ini:1: syntax error");
    }

    /* ---- 7. --set on each type */
    spall_case_default(&C);
    CHECK_INT("--set int", SPALL_OK, spall_case_set_arg(&C, "solver.periods=600", "--set"));
    CHECK_INT("periods = 600", 600, C.solver.periods);
    CHECK_INT("--set double with unit", SPALL_OK, spall_case_set_arg(&C, "operating.speed = 8000 rpm", "--set"));
    CHECK_CLOSE("8000 rpm", 8000 * 2 * PI / 60, C.operating.speed, 1e-15);
    CHECK_INT("--set bool", SPALL_OK, spall_case_set(&C, "output.contact_forces", "on", "--set"));
    CHECK_INT("contact_forces on", 1, C.output.contact_forces);
    CHECK_INT("--set enum", SPALL_OK, spall_case_set(&C, "defect.race", "Inner", "--set"));
    CHECK_INT("race inner (case-insensitive)", SPALL_CASE_RACE_INNER, C.defects[0].race);
    CHECK_INT("--set string", SPALL_OK, spall_case_set(&C, "solver.integrator", "dopri5", "--set"));
    CHECK_CONTAINS("integrator dopri5", C.solver.integrator, "dopri5");
    CHECK_INT("--set inf depth", SPALL_OK, spall_case_set(&C, "defect.depth", "inf", "--set"));
    CHECK_INT("--set creates defect 2", SPALL_OK, spall_case_set(&C, "defect2.width", "2 mm", "--set"));
    CHECK_INT("two defects", 2, C.defect_count);
    CHECK_INT("--set angles", SPALL_OK, spall_case_set(&C, "defect2.angles", "0, 1.5708 rad", "--set"));
    CHECK_INT("--set count", SPALL_OK, spall_case_set(&C, "defect2.count", "2", "--set"));
    CHECK_INT("--set spacing", SPALL_OK, spall_case_set(&C, "defect2.spacing", "explicit", "--set"));
    CHECK_CLOSE("defect2 angle 2", 1.5708, C.defects[1].angles[1], 0);
    CHECK_INT("set case validates", SPALL_OK, spall_case_validate(&C));
    spall_case_where(&C, "solver.periods", buf, sizeof buf);
    CHECK_CONTAINS("where periods came from", buf, "--set");
    round_trip("after --set", &C);
    CHECK_INT("empty value restores the default", SPALL_OK, spall_case_set(&C, "solver.periods", "", "--set"));
    CHECK_INT("periods back to 500", 500, C.solver.periods);
    CHECK_INT("periods unset", 0, spall_case_is_set(&C, "solver.periods"));
    spall_case_parse_string(&C, "[rotor]\nmass = 1 kg\n", "t.ini");
    CHECK_INT("--set defect.width creates defect 1", SPALL_OK, spall_case_set(&C, "defect.width", "0.5 mm", "--set"));
    CHECK_INT("one defect made by --set", 1, C.defect_count);
    CHECK_INT("it validates", SPALL_OK, spall_case_validate(&C));
    round_trip("defect made by --set", &C);

    bad_set("--set bad number", NULL, "solver.periods=abc", SPALL_EPARSE,
            "--set solver.periods=abc: solver.periods = 'abc': not a number", NULL);
    bad_set("--set unknown key", NULL, "solver.perods=600", SPALL_ENOTFOUND,
            "--set solver.perods=600: unknown key 'perods' in [solver]; did you mean 'periods'?", NULL);
    bad_set("--set unknown section", NULL, "slover.periods=600", SPALL_ENOTFOUND,
            "--set slover.periods=600: unknown section [slover]; did you mean [solver]?", NULL);
    bad_set("--set no equals sign", NULL, "solver.periods", SPALL_EPARSE, "--set 'solver.periods': expected section.key=value",
            NULL);
    bad_set("--set no dot", NULL, "periods=6", SPALL_ENOTFOUND, "'periods' is not section.key", NULL);
    bad_set("--set skips a defect", NULL, "defect3.width=1mm", SPALL_ERANGE,
            "--set defect3.width=1mm: the case has 1 defect(s); set defect2 first", NULL);
    spall_case_default(&C);
    CHECK_INT("--set bad value for a new defect fails", SPALL_ERANGE, spall_case_set(&C, "defect2.width", "-2 mm", "--set"));
    CHECK_INT("and creates no defect", 1, C.defect_count);
    bad_set("--set wrong dimension", NULL, "defect.width=3 deg", SPALL_EUNITS,
            "--set defect.width=3 deg: '3 deg' is an angle; defect.width needs a length", NULL);
    bad_set("--set out of range", NULL, "rotor.friction=1.5", SPALL_ERANGE,
            "--set rotor.friction=1.5: rotor.friction = '1.5' (= 1.5) is out of range; valid: [0, 1]", NULL);
    bad_set("--set contradiction", NULL, "solver.step=2us", SPALL_EINVAL,
            "solver.step (--set) and solver.steps_per_period (<default case>:25)", NULL);
    bad_set("--set transient_periods >= periods", NULL, "solver.periods=50", SPALL_EINVAL,
            "solver.transient_periods (<default case>:27) and solver.periods (--set): transient_periods = 100 must be < periods = 50",
            NULL);

    /* ---- 8. JSON echo (for summary.json): values in SI, units and origins */
    {
        char *json = NULL;
        spall_case_default(&C);
        CHECK_INT("JSON echo", SPALL_OK, spall_case_echo_json(&C, &json));
        if (json) {
            CHECK_TRUE("JSON: K from the default case", strstr(json, "\"value\":\t7055000000") != NULL, "\"value\":\t7055000000");
            CHECK_TRUE("JSON: clearance origin", strstr(json, "\"origin\":\t\"<default case>:7\"") != NULL, "\"origin\":\t\"<default case>:7\"");
            CHECK_TRUE("JSON: inf depth as text", strstr(json, "\"value\":\t\"inf\"") != NULL, "\"value\":\t\"inf\"");
            CHECK_TRUE("JSON: catalogue keys null", strstr(json, "\"value\":\tnull") != NULL, "\"value\":\tnull");
            CHECK_TRUE("JSON: units", strstr(json, "\"unit\":\t\"N/m^1.5\"") != NULL, "\"unit\":\t\"N/m^1.5\"");
            CHECK_TRUE("JSON: defects array", strstr(json, "\"defects\":\t[{") != NULL, "\"defects\":\t[{");
            free(json);
        }
    }

    /* ---- 9. explain lists every key */
    {
        char *text = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&text, &len);
        if (f) {
            spall_case_explain(f);
            fclose(f);
            for (i = 0; i < spall_case_key_count(); i++) {
                char what[96];
                snprintf(what, sizeof what, "explain lists %s.%s", spall_case_key_get(i)->section, spall_case_key_get(i)->key);
                CHECK_TRUE(what, strstr(text, spall_case_key_get(i)->key) != NULL, NULL);
            }
            CHECK_TRUE("explain: pitch diameter range in mm", strstr(text, "range (0, 20000] mm") != NULL, NULL);
            CHECK_TRUE("explain: depth allows inf", strstr(text, "range (0, inf] mm") != NULL, NULL);
            free(text);
        }
    }
    return check_summary();
}
