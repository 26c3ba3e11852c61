/* The catalogue (every entry valid, sourced, found by name and alias) and every validation
 * error provoked on purpose, with its status and the numbers in its message. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "spall/bearing.h"

#define PI 3.14159265358979323846

static spall_bearing get(const char *name)
{
    spall_bearing b;
    memset(&b, 0, sizeof b);
    CHECK_INT(name, SPALL_OK, spall_catalogue_find(name, &b));
    return b;
}

static void test_catalogue(void)
{
    CHECK_INT("fourteen catalogue entries (six with sources, eight ISO-series inferred)", 14,
              (long)spall_catalogue_count());
    for (size_t i = 0; i < spall_catalogue_count(); i++) {
        const spall_bearing *b = spall_catalogue_get(i);
        CHECK_INT(b->name, SPALL_OK, spall_bearing_validate(b));
        CHECK_TRUE("entry names its source", strlen(b->source) > 20, b->source);
        char line[512];
        spall_bearing_describe(b, line, sizeof line);
        CHECK_CONTAINS("listing line has the name", line, b->name);
        CHECK_CONTAINS("listing line has the kind", line, spall_bearing_kind_str(b->kind));
    }
    CHECK_TRUE("get out of range is NULL", spall_catalogue_get(99) == NULL, NULL);
    /* the geometry each entry must carry (issue 2; Harris's 209 example in Harris & Kotzalas 2006, the 6002 of Zhao et al. 2019 Table 1,
     * the H7018C inferred from Niu et al. 2014) */
    spall_bearing b = get("SKF6002");
    CHECK_INT("6002 Z", 9, b.z);
    CHECK_CLOSE("6002 D (3/16 in)", 4.7625e-3, b.d, 1e-12);
    CHECK_CLOSE("6002 d_m", 23.5e-3, b.dm, 1e-12);
    CHECK_CLOSE("6002 u (S0 Table 1)", 20e-6, b.clearance, 1e-12);
    CHECK_TRUE("6002 conformity marked chosen", (b.inferred & SPALL_INFERRED_CONFORMITY) != 0,
               b.notes);
    b = get("cwru");
    CHECK_CLOSE("6205 D", 7.94e-3, b.d, 1e-12);
    CHECK_CLOSE("6205 d_m", 39.04e-3, b.dm, 1e-12);
    b = get("MFPT");
    CHECK_INT("MFPT Z", 8, b.z);
    CHECK_CLOSE("MFPT D = 0.235 in", 0.235 * 0.0254, b.d, 1e-12);
    CHECK_CLOSE("MFPT d_m = 1.245 in", 1.245 * 0.0254, b.dm, 1e-12);
    b = get("h7018c");
    CHECK_INT("H7018C Z (inferred)", 27, b.z);
    CHECK_TRUE("H7018C geometry marked inferred", (b.inferred & SPALL_INFERRED_GEOMETRY) != 0,
               b.notes);
    CHECK_CLOSE("H7018C alpha", 15.0, b.alpha * 180 / PI, 1e-12);
    b = get("s2_trb");
    CHECK_INT("TRB rows", 2, b.rows);
    CHECK_INT("TRB Z per row", 17, b.z);
    CHECK_CLOSE("TRB alpha_o", 10.0, b.alpha * 180 / PI, 1e-12);
    CHECK_CLOSE("TRB alpha_i", 7.5, b.alpha_i * 180 / PI, 1e-12);
    CHECK_CLOSE("TRB alpha_f", 14.0, b.alpha_f * 180 / PI, 1e-12);
    CHECK_CLOSE("TRB l", 45e-3, b.length, 1e-12);
    CHECK_CLOSE("TRB centred gap = h/2 of S2's h = 50 um", 25e-6, b.clearance, 1e-12);
    b = get("Harris 209");
    CHECK_CLOSE("209 E", 207.5e9, b.element.E, 0.0);
    /* element mass of a ball: rho pi D^3 / 6 */
    CHECK_CLOSE("209 ball mass (kg)", 7850.0 * PI * pow(12.7e-3, 3) / 6.0,
                spall_bearing_element_mass(&b), 1e-14);
    b.element_mass = 0.0123;
    CHECK_CLOSE("explicit element mass wins", 0.0123, spall_bearing_element_mass(&b), 0.0);
    b = get("s2-trb");
    CHECK_CLOSE("TRB roller mass rho pi D^2 l / 4", 7850.0 * PI * 26.5e-3 * 26.5e-3 * 45e-3 / 4.0,
                spall_bearing_element_mass(&b), 1e-14);

    CHECK_INT("unknown bearing", SPALL_ENOTFOUND, spall_catalogue_find("6003", &b));
    CHECK_CONTAINS("suggests the nearest name", spall_last_error(), "did you mean \"6002\"");
    CHECK_CONTAINS("lists the catalogue", spall_last_error(), "harris-209");

    spall_bearing_kind k;
    CHECK_INT("kind parse", SPALL_OK, spall_bearing_kind_parse("tapered-roller", &k));
    CHECK_INT("kind parsed", SPALL_BEARING_TAPERED_ROLLER, k);
    CHECK_INT("bad kind", SPALL_EINVAL, spall_bearing_kind_parse("needle", &k));
    CHECK_CONTAINS("bad kind lists kinds", spall_last_error(), "cylindrical-roller");
}

/* Provoke one validation error: status and message fragments. */
static void expect(const char *what, const spall_bearing *b, spall_status st, const char *frag1,
                   const char *frag2)
{
    spall_clear_error();
    CHECK_INT(what, st, spall_bearing_validate(b));
    CHECK_CONTAINS(what, spall_last_error(), frag1);
    if (frag2) CHECK_CONTAINS(what, spall_last_error(), frag2);
}

static void test_validation(void)
{
    spall_bearing b0 = get("6002"), b;
    b = b0;
    b.rows = 3;
    expect("rows = 3", &b, SPALL_ERANGE, "rows = 3", "must be 1 or 2");
    b = b0;
    b.z = 2;
    expect("z = 2", &b, SPALL_ERANGE, "z = 2", ">= 3");
    b = b0;
    b.d = 0.0;
    expect("D = 0", &b, SPALL_ERANGE, "D = 0 mm", "> 0");
    b = b0;
    b.dm = -23.5e-3;
    expect("d_m < 0", &b, SPALL_ERANGE, "d_m = -23.5 mm", "> 0");
    b = b0;
    b.d = 30e-3;
    expect("D > d_m", &b, SPALL_EGEOM, "do not fit between the races", "D cos(alpha) = 30 mm");
    /* 9 balls of 9 mm on a 23.5 mm pitch circle: D/d_m = 0.38298 > sin(pi/9) = 0.34202; sin(pi/8) =
     * 0.38268 is still too small, so 7 fit */
    b = b0;
    b.d = 9e-3;
    expect("9 balls do not fit around the pitch circle", &b, SPALL_EGEOM, "sin(pi/Z) = 0.34202",
           "D/d_m = 0.38298");
    CHECK_CONTAINS("says how many fit", spall_last_error(), "at most Z = 7 fit");
    /* H7018C with Z = 26 and 5/8 in balls at d_m = 115 mm (derived here): cannot fit */
    b = get("h7018c");
    b.z = 26;
    b.d = 15.875e-3;
    b.dm = 115e-3;
    expect("H7018C Z = 26 alternative", &b, SPALL_EGEOM, "26 elements", "sin(pi/Z) = 0.12054");
    b = b0;
    b.fi = 0.5;
    expect("f_i = 0.5", &b, SPALL_EGEOM, "f_i = 0.5", "must be > 0.5");
    b = b0;
    b.fo = 0.45;
    expect("f_o = 0.45", &b, SPALL_EGEOM, "f_o = 0.45", "ball radius D/2 = 2.38125 mm");
    b = b0;
    b.alpha = PI / 2;
    expect("alpha = 90 deg", &b, SPALL_ERANGE, "alpha = 90 deg", "[0, 90) deg");
    b = b0;
    b.alpha = -0.1;
    expect("alpha < 0", &b, SPALL_ERANGE, "alpha = -5.7", "[0, 90) deg");
    b = get("s2-trb");
    b.alpha_i = 12 * PI / 180;
    expect("TRB alpha_i > alpha_o", &b, SPALL_EGEOM, "alpha_i = 12 deg", "[0, alpha = 10) deg");
    b = get("s2-trb");
    b.alpha_f = 0.0;
    expect("TRB alpha_f = 0", &b, SPALL_EGEOM, "alpha_f = 0 deg", "(0, 90) deg");
    b = get("s2-trb");
    b.length = 0.0;
    expect("roller length 0", &b, SPALL_ERANGE, "roller length l = 0 mm", "> 0");
    b = get("s2-trb");
    b.kind = SPALL_BEARING_CYLINDRICAL_ROLLER;
    expect("cylindrical roller with alpha 10 deg", &b, SPALL_EGEOM, "alpha = 10 deg",
           "has alpha = 0 deg");
    b = b0;
    b.clearance = 5e-3;
    expect("clearance 5 mm", &b, SPALL_ERANGE, "clearance = 5000 um", "< D = 4762.5 um");
    b = b0;
    b.preload = -1.0;
    expect("negative preload", &b, SPALL_ERANGE, "preload = -1 N", ">= 0");
    b = b0;
    b.element.nu = 0.5;
    expect("nu = 0.5", &b, SPALL_ERANGE, "element.nu = 0.5", "(-1, 0.5)");
    b = b0;
    b.ring.E = 0.0;
    expect("E = 0", &b, SPALL_ERANGE, "ring.E = 0 Pa", "> 0");
    b = b0;
    b.element_mass = -1e-3;
    expect("negative element mass", &b, SPALL_ERANGE, "element_mass = -0.001 kg", ">= 0");
    b = b0;
    b.d = NAN;
    expect("D = NaN", &b, SPALL_ERANGE, "element diameter D", "finite");
    b = b0;
    b.kind = (spall_bearing_kind)7;
    expect("kind 7", &b, SPALL_ERANGE, "kind = 7", "0..3");
    CHECK_INT("validate(NULL)", SPALL_EINVAL, spall_bearing_validate(NULL));
    CHECK_INT("EGEOM is an input error (exit 2)", 2, spall_status_exit_code(SPALL_EGEOM));
    CHECK_INT("ERANGE is an input error (exit 2)", 2, spall_status_exit_code(SPALL_ERANGE));
}

int main(void)
{
    test_catalogue();
    test_validation();
    return check_summary();
}
