/* A bearing from outside the built-in catalogue: --geometry equals the catalogue entry of the
 * same geometry (to 1e-12), --orders give orders x shaft rate, a user catalogue file entry
 * works and a malformed one is refused with file:line, bad values name the key and range.
 * The ISO-series entries are checked against their stated inference rules, recomputed here
 * from the ISO 15 boundary dimensions (docs/parts/physics.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spall/kinematics.h"
#include "spall/setup.h"

#define PI 3.14159265358979323846

static void same_freqs(const char *what, const spall_bearing *a, const spall_bearing *b, double fs)
{
    spall_freqs fa, fb;
    CHECK_INT(what, SPALL_OK, spall_kinematics(a, fs, 0.0, a->alpha, &fa));
    CHECK_INT(what, SPALL_OK, spall_kinematics(b, fs, 0.0, b->alpha, &fb));
    char w[160];
#define SAME(field)                                                                                \
    snprintf(w, sizeof w, "%s: " #field, what);                                                    \
    CHECK_CLOSE(w, fa.field, fb.field, 1e-12)
    SAME(ftf);
    SAME(bpfo);
    SAME(bpfi);
    SAME(bsf);
    SAME(bsf2);
#undef SAME
}

static void test_geometry(void)
{
    spall_bearing cat, g;
    CHECK_INT("6205 from the catalogue", SPALL_OK, spall_catalogue_find("6205", &cat));
    CHECK_INT("--geometry of the CWRU 6205", SPALL_OK,
              spall_bearing_from_geometry("z=9,d=7.94mm,D=39.04mm,angle=0deg", &g));
    same_freqs("CWRU 6205 geometry = catalogue 6205-2rs-jem at 29.95 Hz", &cat, &g, 29.95);
    /* the CWRU published multipliers (Bearing Data Center): BPFI 5.4152, BPFO 3.5848 */
    spall_freqs f;
    spall_kinematics(&g, 1.0, 0.0, g.alpha, &f);
    CHECK_CLOSE("geometry BPFI order vs CWRU 5.4152", 5.4152, f.bpfi, 5e-5);
    CHECK_CLOSE("geometry BPFO order vs CWRU 3.5848", 3.5848, f.bpfo, 5e-5);
    /* inches and another order of keys give the same bearing */
    CHECK_INT("--geometry in inches", SPALL_OK,
              spall_bearing_from_geometry("D=1.537in,z=9,d=0.3126in", &g));
    CHECK_CLOSE("0.3126 in = 7.94 mm (CWRU rounds)", 7.94e-3, g.d, 1e-3);
    /* every catalogue ball bearing, rebuilt from its own Z, D, d_m, alpha */
    for (size_t i = 0; i < spall_catalogue_count(); i++) {
        const spall_bearing *b = spall_catalogue_get(i);
        if (!spall_bearing_is_ball(b) || b->rows != 1) continue;
        char spec[200];
        snprintf(spec, sizeof spec, "z=%d,d=%.17gm,D=%.17gm,angle=%.17grad", b->z, b->d, b->dm,
                 b->alpha);
        CHECK_INT(spec, SPALL_OK, spall_bearing_from_geometry(spec, &g));
        char w[96];
        snprintf(w, sizeof w, "--geometry = catalogue %s", b->name);
        same_freqs(w, b, &g, 24.385);
    }
}

static void bad_geometry(const char *spec, const char *needle1, const char *needle2)
{
    spall_bearing g;
    spall_status st = spall_bearing_from_geometry(spec, &g);
    CHECK_TRUE(spec, st != SPALL_OK && spall_status_is_input_error(st),
               "refused as an input error");
    CHECK_CONTAINS(spec, spall_last_error(), needle1);
    CHECK_CONTAINS(spec, spall_last_error(), needle2);
}

static void test_bad_geometry(void)
{
    bad_geometry("z=9,d=-7.94mm,D=39.04mm", "d=-7.94mm", "valid: (0, 1000] mm");
    bad_geometry("z=0,d=7.94mm,D=39.04mm", "z=0", "valid: [1, 1000]");
    bad_geometry("z=9.5,d=7.94mm,D=39.04mm", "z=9.5", "number of rolling elements");
    bad_geometry("z=9,d=7.94mm,D=39.04mm,angle=95deg", "angle=95deg", "valid: [0, 90) deg");
    bad_geometry("z=9,d=7.94mm,D=25km", "D=25km", "valid: (0, 20000] mm");
    bad_geometry("z=9,d=7.94mm", "'D' (pitch diameter) is missing", "z, d and D");
    bad_geometry("z=9,d=7.94mm,D=39.04mm,x=1", "unknown key 'x'", "d = element diameter");
    bad_geometry("z=9,d=7.94mm,D=39.04mm,z=8", "'z' given twice", "--geometry");
    bad_geometry("z=9,d=40mm,D=39.04mm", "do not fit between the races", "d_m = 39.04 mm");
    bad_geometry("z=20,d=8mm,D=39.04mm", "do not fit around the pitch circle", "at most Z = 15");
    bad_geometry("z=9,d=7.94furlong,D=39.04mm", "d=7.94furlong", "mm");
}

static void test_orders(void)
{
    spall_orders o;
    CHECK_INT("--orders CWRU", SPALL_OK,
              spall_orders_parse("bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983", &o));
    spall_freqs f;
    double fs = 1797.0 / 60.0;
    spall_orders_freqs(&o, fs, &f);
    CHECK_CLOSE("BPFO = 3.5848 f_s", 3.5848 * fs, f.bpfo, 1e-15);
    CHECK_CLOSE("BPFI = 5.4152 f_s", 5.4152 * fs, f.bpfi, 1e-15);
    CHECK_CLOSE("BSF = 2.357 f_s", 2.357 * fs, f.bsf, 1e-15);
    CHECK_CLOSE("2xBSF = 2 x 2.357 f_s", 2 * 2.357 * fs, f.bsf2, 1e-15);
    CHECK_CLOSE("FTF = 0.3983 f_s", 0.3983 * fs, f.ftf, 1e-15);
    CHECK_CLOSE("shaft", fs, f.shaft, 1e-15);
    spall_status st = spall_orders_parse("bpfo=3.5848,bpfi=5.4152,bsf=2.357", &o);
    CHECK_TRUE("missing ftf refused", st != SPALL_OK, NULL);
    CHECK_CONTAINS("missing ftf named", spall_last_error(), "'ftf' is missing");
    st = spall_orders_parse("bpfo=-3,bpfi=5.4152,bsf=2.357,ftf=0.4", &o);
    CHECK_CONTAINS("negative bpfo: key and range", spall_last_error(),
                   "bpfo=-3: outside the valid range (0, 1000)");
    st = spall_orders_parse("bpfo=3,bpfi=5.4152,bsf=2.357,ftf=0.6", &o);
    CHECK_CONTAINS("ftf above 1/2: key and range", spall_last_error(),
                   "ftf=0.6: outside the valid range (0, 0.5)");
    st = spall_orders_parse("bpfo=3,bpfi=5,bsf=2,ftf=0.4,bpf=1", &o);
    CHECK_CONTAINS("unknown key", spall_last_error(), "unknown key 'bpf'");
}

static const char *write_file(const char *name, const char *text)
{
    static char path[4][256];
    static int k = 0;
    char *p = path[k++ % 4];
    const char *dir = getenv("TMPDIR");
    snprintf(p, 256, "%s/spall_test_bearing_input_%s.ini", dir && *dir ? dir : "/tmp", name);
    FILE *f = fopen(p, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return p;
}

static void test_user_catalogue(void)
{
    const char *good = write_file("good", "# a plant's bearings\n"
                                          "[fan-DE]\n"
                                          "type = deep-groove\n"
                                          "elements = 9\n"
                                          "element_diameter = 0.3126 in\n"
                                          "pitch_diameter = 1.537 in   ; CWRU specification\n"
                                          "source = CWRU Bearing Data Center, 6205-2RS JEM SKF\n"
                                          "aliases = pump 7, P7\n"
                                          "\n"
                                          "[gearbox in]\n"
                                          "type = angular-contact\n"
                                          "elements = 12\n"
                                          "element_diameter = 7.9375 mm\n"
                                          "pitch_diameter = 38.5 mm\n"
                                          "contact_angle = 40 deg\n"
                                          "source = the 7205B rules of the built-in catalogue\n");
    spall_bearing b, g;
    int found = 0;
    CHECK_INT("user catalogue read", SPALL_OK, spall_catalogue_file_find(good, "P7", &b, &found));
    CHECK_INT("alias P7 found", 1, found);
    CHECK_TRUE("name kept", strcmp(b.name, "fan-DE") == 0, b.name);
    CHECK_INT("--geometry in inches", SPALL_OK,
              spall_bearing_from_geometry("z=9,d=0.3126in,D=1.537in", &g));
    same_freqs("user entry = --geometry of the same values", &b, &g, 29.95);
    CHECK_TRUE("conformity marked chosen", (b.inferred & SPALL_INFERRED_CONFORMITY) != 0, b.notes);
    CHECK_CONTAINS("notes say what was chosen", b.notes, "f_i = 0.52 chosen");
    CHECK_INT("entry 2 by name", SPALL_OK,
              spall_catalogue_file_find(good, "Gearbox_In", &b, &found));
    CHECK_INT("entry 2 found", 1, found);
    spall_bearing cat;
    spall_catalogue_find("7205B", &cat);
    same_freqs("user 40 deg entry = built-in 7205B", &cat, &b, 31.7);
    CHECK_INT("a name not in the file", SPALL_OK,
              spall_catalogue_file_find(good, "6308", &b, &found));
    CHECK_INT("... not found", 0, found);

    static const struct {
        const char *name, *text, *needle1, *needle2;
    } bad[] = {
        {"big_ball",
         "[a]\ntype = deep-groove\nelements = 9\nelement_diameter = 7.94 mm\npitch_diameter = "
         "39.04 mm\n"
         "source = x\n\n[b]\ntype = deep-groove\nelements = 9\nelement_diameter = 70 mm\n"
         "pitch_diameter = 39.04 mm\nsource = x\n",
         "_big_ball.ini:8 [b]", "do not fit between the races"},
        {"zero", "[x]\ntype = deep-groove\nelements = 0\n", "_zero.ini:3 [x]", "valid: [1, 1000]"},
        {"unknown", "[x]\nelement_diamter = 3 mm\n",
         "_unknown.ini:2 [x]: unknown key 'element_diamter'", "element_diameter"},
        {"nosource",
         "[x]\ntype = deep-groove\nelements = 9\nelement_diameter = 7.94 mm\npitch_diameter = "
         "39.04 mm\n",
         "_nosource.ini:1 [x]", "'source' is missing"},
        {"missing", "[x]\ntype = deep-groove\nelements = 9\nsource = y\n", "_missing.ini:1 [x]",
         "'element_diameter' is missing"},
        {"twice",
         "[x]\ntype = deep-groove\nelements = 9\nelement_diameter = 7.94 mm\npitch_diameter = "
         "39.04 mm\n"
         "source = y\n[X]\n",
         "_twice.ini:7: [X] is listed twice (first at line 1)", ""},
        {"before", "elements = 9\n", "_before.ini:1: key 'elements' comes before any [NAME] header",
         ""},
        {"syntax", "[x]\nelements 9\n", "_syntax.ini:2: 'elements 9': expected 'key = value'", ""},
        {"empty", "# nothing\n", "_empty.ini: no [NAME] entry", ""},
        {"ac_angle",
         "[x]\ntype = angular-contact\nelements = 12\nelement_diameter = 8 mm\npitch_diameter = "
         "38.5 mm\nsource = y\n",
         "_ac_angle.ini:1 [x]", "'contact_angle' is missing"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        const char *p = write_file(bad[i].name, bad[i].text);
        spall_status st = spall_catalogue_file_find(p, "a", &b, &found);
        CHECK_TRUE(bad[i].name, st != SPALL_OK && spall_status_is_input_error(st),
                   "refused as an input error");
        CHECK_CONTAINS(bad[i].name, spall_last_error(), bad[i].needle1);
        CHECK_CONTAINS(bad[i].name, spall_last_error(), bad[i].needle2);
        remove(p);
    }
    remove(good);
}

/* The ISO-series entries follow the rules their notes state, recomputed from the ISO 15
 * boundary dimensions (bore, outside diameter). */
static void test_series_rules(void)
{
    static const struct {
        const char *name;
        double bore, od;
        char kind; /* g deep groove, a angular contact, n cylindrical roller */
    } s[] = {{"6206", 30, 62, 'g'},  {"6208", 40, 80, 'g'},  {"6305", 25, 62, 'g'},
             {"6308", 40, 90, 'g'},  {"7205B", 25, 52, 'a'}, {"7208B", 40, 80, 'a'},
             {"NU205", 25, 52, 'n'}, {"NU208", 40, 80, 'n'}};
    for (size_t i = 0; i < sizeof s / sizeof s[0]; i++) {
        spall_bearing b;
        CHECK_INT(s[i].name, SPALL_OK, spall_catalogue_find(s[i].name, &b));
        double dm = (s[i].bore + s[i].od) / 2, D;
        int z;
        if (s[i].kind == 'n')
            D = floor(0.25 * (s[i].od - s[i].bore) * 2 + 0.5) / 2;
        else
            D = floor(0.3 * (s[i].od - s[i].bore) / (25.4 / 32) + 0.5) * (25.4 / 32);
        double a = 2 * asin(D / dm) * 180 / PI;
        if (s[i].kind == 'g')
            z = 1 + (int)floor(192.0 / a);
        else if (s[i].kind == 'a')
            z = (int)floor(360.0 / (1.2 * a));
        else
            z = (int)floor(360.0 / (1.15 * a));
        char w[96];
        snprintf(w, sizeof w, "%s d_m = (bore + OD)/2", s[i].name);
        CHECK_CLOSE(w, dm * 1e-3, b.dm, 1e-12);
        snprintf(w, sizeof w, "%s element diameter (rule)", s[i].name);
        CHECK_CLOSE(w, D * 1e-3, b.d, 1e-12);
        snprintf(w, sizeof w, "%s element count (rule)", s[i].name);
        CHECK_INT(w, z, b.z);
        snprintf(w, sizeof w, "%s contact angle", s[i].name);
        CHECK_CLOSE_ABS(w, s[i].kind == 'a' ? 40.0 : 0.0, b.alpha * 180 / PI, 1e-12);
        CHECK_TRUE("geometry flagged inferred", (b.inferred & SPALL_INFERRED_GEOMETRY) != 0,
                   b.notes);
        CHECK_CONTAINS("notes say INFERRED", b.notes, "INFERRED");
        CHECK_CONTAINS("source names ISO 15", b.source, "ISO 15");
    }
    /* the deep-groove rules reproduce the two published geometries of the same style */
    double D = floor(0.3 * (52 - 25) / (25.4 / 32) + 0.5) * (25.4 / 32);
    CHECK_CLOSE("rule for 6205: D = 10/32 in vs CWRU 7.94 mm", 7.94, D, 1e-3);
    CHECK_INT("rule for 6205: Z vs CWRU 9", 9,
              1 + (int)floor(192.0 / (2 * asin(D / 38.5) * 180 / PI)));
    D = floor(0.3 * (32 - 15) / (25.4 / 32) + 0.5) * (25.4 / 32);
    CHECK_CLOSE("rule for 6002: D vs Zhao et al. 2019 4.7625 mm", 4.7625, D, 1e-12);
}

int main(void)
{
    test_geometry();
    test_bad_geometry();
    test_orders();
    test_user_catalogue();
    test_series_rules();
    return check_summary();
}
