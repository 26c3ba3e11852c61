/* spall: the built-in bearing catalogue: one const entry per bearing, each with the source
 * of its internal geometry. Fields not taken from a published table are flagged in
 * `inferred` and explained in `notes` ("chosen" = our choice, no source).
 * Maker catalogues print the boundary dimensions but not the internal geometry (element
 * count, diameter, pitch diameter): the ISO-series entries (6206 ... NU208) infer it by
 * stated rules and are flagged SPALL_INFERRED_GEOMETRY; a user catalogue file
 * (spall_catalogue_file_find) holds a plant's own bearings. */
#include "spall/bearing.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#define PI 3.14159265358979323846
#define DEGR(x) ((x)*PI / 180.0)
#define INCH 0.0254
/* steel, E = 208 GPa, nu = 0.3, rho = 7850 kg/m^3 (chosen; same as spall_material_steel) */
#define STEEL                                                                                      \
    {                                                                                              \
        208e9, 0.3, 7850.0                                                                         \
    }

/* Entries of the common ISO series (62, 63, 72 B, NU 2): the boundary dimensions bore d_b,
 * outside diameter D_o and width B are ISO 15 dimension-plan values; the internal geometry
 * is not printed in maker catalogues and is inferred by the rules in SERIES_RULES (chosen). */
#define SERIES_ISO "ISO 15:2017 Rolling bearings, radial bearings, boundary dimensions (dimension series "
#define SERIES_DM                                                                                  \
    "d_m = (d_b + D_o)/2, the bearing mean diameter of the SKF catalogue 'Rolling bearings' "     \
    "(2018, friction model) and Harris & Kotzalas (2006) ch. 1"
#define SERIES_BALL                                                                                \
    "INFERRED (chosen rules, no published source): " SERIES_DM "; ball diameter D = 0.3 (D_o - "   \
    "d_b) rounded to the nearest 1/32 in; "
#define SERIES_END " f_i = f_o = 0.52 chosen; clearance 0 chosen; steel chosen."
#define SERIES(NAME, DESC, SRC, NOTES, KIND, Z, DW, DM, ALPHA_DEG, LEN, INF, ALIASES)              \
    {{.name = NAME,                                                                                \
      .description = DESC,                                                                         \
      .source = SRC,                                                                               \
      .notes = NOTES,                                                                              \
      .kind = KIND,                                                                                \
      .rows = 1,                                                                                   \
      .z = Z,                                                                                      \
      .d = DW,                                                                                     \
      .dm = DM,                                                                                    \
      .alpha = DEGR(ALPHA_DEG),                                                                    \
      .alpha_i = DEGR(ALPHA_DEG),                                                                  \
      .alpha_f = 0.0,                                                                              \
      .fi = (KIND) == SPALL_BEARING_CYLINDRICAL_ROLLER ? 0.0 : 0.52,                               \
      .fo = (KIND) == SPALL_BEARING_CYLINDRICAL_ROLLER ? 0.0 : 0.52,                               \
      .length = LEN,                                                                               \
      .clearance = 0.0,                                                                            \
      .preload = 0.0,                                                                              \
      .element = STEEL,                                                                            \
      .ring = STEEL,                                                                               \
      .element_mass = 0.0,                                                                         \
      .inferred = SPALL_INFERRED_GEOMETRY | SPALL_INFERRED_CLEARANCE | SPALL_INFERRED_MATERIAL |   \
                  (INF)},                                                                          \
     ALIASES}
#define DG(NAME, DS, DB, DO, W, Z, DW)                                                             \
    SERIES(NAME, "deep-groove ball bearing " NAME ", " #DB " x " #DO " x " #W " mm (ISO series)",  \
           SERIES_ISO DS "): d_b = " #DB " mm, D_o = " #DO " mm, B = " #W " mm; Z, D and d_m "    \
           "inferred (notes)",                                                                     \
           SERIES_BALL "Z = 1 + floor(phi / (2 asin(D/d_m))), the Conrad filling count with a "   \
           "filling angle phi = 192 deg (chosen)." SERIES_END,                                     \
           SPALL_BEARING_DEEP_GROOVE_BALL, Z, DW, ((DB) + (DO)) * 0.5e-3, 0.0, 0.0,               \
           SPALL_INFERRED_CONFORMITY, "skf" NAME)
#define AC(NAME, DB, DO, W, Z, DW)                                                                 \
    SERIES(NAME, "angular-contact ball bearing " NAME ", 40 deg, " #DB " x " #DO " x " #W " mm",   \
           SERIES_ISO "02): d_b = " #DB " mm, D_o = " #DO " mm, B = " #W " mm; contact angle 40 "  \
           "deg = the B suffix (SKF catalogue); Z, D and d_m inferred (notes)",                   \
           SERIES_BALL "Z = floor(360 deg / (1.2 x 2 asin(D/d_m))), the pitch circle filled with "\
           "a cage web of 0.2 D between balls (chosen)." SERIES_END,                               \
           SPALL_BEARING_ANGULAR_CONTACT_BALL, Z, DW, ((DB) + (DO)) * 0.5e-3, 40.0, 0.0,          \
           SPALL_INFERRED_CONFORMITY, "skf" NAME)
#define NU(NAME, DB, DO, W, Z, DW)                                                                 \
    SERIES(NAME, "cylindrical roller bearing " NAME ", " #DB " x " #DO " x " #W " mm (ISO series)",\
           SERIES_ISO "02): d_b = " #DB " mm, D_o = " #DO " mm, B = " #W " mm; Z, D, l and d_m "  \
           "inferred (notes)",                                                                     \
           "INFERRED (chosen rules, no published source): " SERIES_DM "; roller diameter D = "    \
           "0.25 (D_o - d_b) rounded to the nearest 0.5 mm; Z = floor(360 deg / (1.15 x 2 "        \
           "asin(D/d_m))) (cage web 0.15 D); roller length l = D. Clearance 0 chosen; steel "     \
           "chosen.",                                                                              \
           SPALL_BEARING_CYLINDRICAL_ROLLER, Z, DW, ((DB) + (DO)) * 0.5e-3, 0.0, DW,              \
           SPALL_INFERRED_LENGTH, "skf" NAME)

typedef struct entry {
    spall_bearing b;
    const char *aliases; /* comma-separated, matched case-insensitively */
} entry;

static const entry catalogue[] = {
    {{.name = "6002",
      .description = "SKF 6002 deep-groove ball bearing (seed S0)",
      .source = "Zhao, Yin, Wang, J. Mech. Sci. Technol. 33(6) (2019) 2511, Table 1 (S0): Z = 9, "
                "groove radii 9.369/14.131 mm read as d_m = 23.5 mm, D = 4.7625 mm (3/16 in), "
                "u = 20 um",
      .notes = "D and d_m inferred: S0 prints 'race diameters' 9.369 and 14.131 mm, which are "
               "groove-bottom radii (sum = d_m, difference = D). f_i = f_o = 0.52 chosen (f = "
               "0.5213 reproduces the seed's K = 7.055e9 N/m^1.5). Steel chosen.",
      .kind = SPALL_BEARING_DEEP_GROOVE_BALL,
      .rows = 1,
      .z = 9,
      .d = 4.7625e-3,
      .dm = 23.5e-3,
      .alpha = 0.0,
      .alpha_i = 0.0,
      .alpha_f = 0.0,
      .fi = 0.52,
      .fo = 0.52,
      .length = 0.0,
      .clearance = 20e-6,
      .preload = 0.0,
      .element = STEEL,
      .ring = STEEL,
      .element_mass = 0.0,
      .inferred = SPALL_INFERRED_GEOMETRY | SPALL_INFERRED_CONFORMITY | SPALL_INFERRED_MATERIAL},
     "skf6002,skf-6002,6002-skf"},
    {{.name = "6205-2rs-jem",
      .description = "SKF 6205-2RS JEM deep-groove ball bearing (CWRU drive end)",
      .source = "Case Western Reserve University Bearing Data Center, bearing specifications "
                "(6205-2RS JEM SKF): Z = 9, D = 0.3126 in (7.94 mm), d_m = 1.537 in (39.04 mm)",
      .notes = "f_i = f_o = 0.52 chosen (not published); clearance 0 chosen (not published); steel "
               "chosen.",
      .kind = SPALL_BEARING_DEEP_GROOVE_BALL,
      .rows = 1,
      .z = 9,
      .d = 7.94e-3,
      .dm = 39.04e-3,
      .alpha = 0.0,
      .alpha_i = 0.0,
      .alpha_f = 0.0,
      .fi = 0.52,
      .fo = 0.52,
      .length = 0.0,
      .clearance = 0.0,
      .preload = 0.0,
      .element = STEEL,
      .ring = STEEL,
      .element_mass = 0.0,
      .inferred = SPALL_INFERRED_CONFORMITY | SPALL_INFERRED_CLEARANCE | SPALL_INFERRED_MATERIAL},
     "6205,6205-2rs,skf6205,cwru,cwru-6205"},
    {{.name = "mfpt",
      .description = "MFPT Society fault data set test bearing",
      .source = "MFPT Society condition-based maintenance fault data set, bearing description: "
                "8 elements, element diameter 0.235 in, pitch diameter 1.245 in, contact angle 0 "
                "(as widely quoted; the MFPT document itself was not re-read for this entry)",
      .notes = "Kind taken as deep-groove ball (the data set calls the elements 'rollers' but "
               "gives no length); f_i = f_o = 0.52 chosen; clearance 0 chosen; steel chosen. "
               "The geometry was not verified against the original MFPT description.",
      .kind = SPALL_BEARING_DEEP_GROOVE_BALL,
      .rows = 1,
      .z = 8,
      .d = 0.235 * INCH,
      .dm = 1.245 * INCH,
      .alpha = 0.0,
      .alpha_i = 0.0,
      .alpha_f = 0.0,
      .fi = 0.52,
      .fo = 0.52,
      .length = 0.0,
      .clearance = 0.0,
      .preload = 0.0,
      .element = STEEL,
      .ring = STEEL,
      .element_mass = 0.0,
      .inferred = SPALL_INFERRED_CONFORMITY | SPALL_INFERRED_CLEARANCE | SPALL_INFERRED_MATERIAL},
     "mfpt-bearing,nice"},
    {{.name = "h7018c",
      .description = "H7018C high-speed angular-contact ball bearing (seed S3), geometry inferred",
      .source = "Niu, Cao, He, Li, J. Manuf. Sci. Eng. 136 (2014) 041015 (S3): BPFI 1473.9 Hz at "
                "6000 rpm, alpha = 15 deg; Z, D, d_m inferred from that BPFI (docs/models.md)",
      .notes =
          "INFERRED: Z = 27, D = 11.1125 mm (7/16 in), d_m = 116.96 mm reverse-engineered from "
          "the seed's BPFI (Z <= 26 cannot fit on the pitch circle). f_i = f_o = 0.52 chosen; "
          "no clearance or preload (chosen); steel chosen.",
      .kind = SPALL_BEARING_ANGULAR_CONTACT_BALL,
      .rows = 1,
      .z = 27,
      .d = 11.1125e-3,
      .dm = 116.96e-3,
      .alpha = DEGR(15.0),
      .alpha_i = DEGR(15.0),
      .alpha_f = 0.0,
      .fi = 0.52,
      .fo = 0.52,
      .length = 0.0,
      .clearance = 0.0,
      .preload = 0.0,
      .element = STEEL,
      .ring = STEEL,
      .element_mass = 0.0,
      .inferred = SPALL_INFERRED_GEOMETRY | SPALL_INFERRED_CONFORMITY | SPALL_INFERRED_CLEARANCE |
                  SPALL_INFERRED_MATERIAL},
     "7018,h7018,s3"},
    {{.name = "s2-trb",
      .description = "double-row tapered roller axle-box bearing of seed S2 (high-speed train)",
      .source =
          "Ma, Liu, Yang, Liao, Wang, Machines 10 (2022) 1024 (S2): Z = 17 per row, D = 26.5 "
          "mm, D_m = 185 mm, alpha_o = 10, alpha_i = 7.5, alpha_f = 14 deg, l = 45 mm, radial "
          "clearance h = 50 um, E = 2.06e5 N/mm^2",
      .notes = "clearance: S2's h = 50 um is the total radial play (h_i = (h/2)(1 - cos theta) is "
               "the gap around a ring resting at theta = 0), so the centred gap per roller stored "
               "here is h/2 = 25 um. Density 7850 kg/m^3 chosen.",
      .kind = SPALL_BEARING_TAPERED_ROLLER,
      .rows = 2,
      .z = 17,
      .d = 26.5e-3,
      .dm = 185e-3,
      .alpha = DEGR(10.0),
      .alpha_i = DEGR(7.5),
      .alpha_f = DEGR(14.0),
      .fi = 0.0,
      .fo = 0.0,
      .length = 45e-3,
      .clearance = 25e-6,
      .preload = 0.0,
      .element = {206e9, 0.3, 7850.0},
      .ring = {206e9, 0.3, 7850.0},
      .element_mass = 0.0,
      .inferred = 0},
     "trb,seed2-trb,s2,axlebox"},
    {{.name = "harris-209",
      .description = "Harris's 209 deep-groove ball bearing (textbook example)",
      .source = "T.A. Harris, Rolling Bearing Analysis (4th ed. 2001; Harris & Kotzalas 5th ed. "
                "2006), worked example: D = 12.7 mm, d_m = 65 mm, f = 0.52, Z = 9, E = 207.5 GPa "
                "(as recalled; its printed curvature sums match)",
      .notes = "Geometry as recalled from the textbook, checked against its printed curvature sums "
               "(0.2018/0.9399/0.1378/0.9120). Clearance 0 chosen; density 7850 kg/m^3 chosen.",
      .kind = SPALL_BEARING_DEEP_GROOVE_BALL,
      .rows = 1,
      .z = 9,
      .d = 12.7e-3,
      .dm = 65e-3,
      .alpha = 0.0,
      .alpha_i = 0.0,
      .alpha_f = 0.0,
      .fi = 0.52,
      .fo = 0.52,
      .length = 0.0,
      .clearance = 0.0,
      .preload = 0.0,
      .element = {207.5e9, 0.3, 7850.0},
      .ring = {207.5e9, 0.3, 7850.0},
      .element_mass = 0.0,
      .inferred = SPALL_INFERRED_CLEARANCE},
     "209,harris209,h209"},
    DG("6206", "02", 30, 62, 16, 9, 12 * INCH / 32),
    DG("6208", "02", 40, 80, 18, 9, 15 * INCH / 32),
    DG("6305", "03", 25, 62, 17, 7, 14 * INCH / 32),
    DG("6308", "03", 40, 90, 23, 8, 19 * INCH / 32),
    AC("7205B", 25, 52, 15, 12, 10 * INCH / 32),
    AC("7208B", 40, 80, 18, 13, 15 * INCH / 32),
    NU("NU205", 25, 52, 15, 14, 7.0e-3),
    NU("NU208", 40, 80, 18, 16, 10.0e-3),
};
#define NCAT (sizeof catalogue / sizeof catalogue[0])

size_t spall_catalogue_count(void)
{
    return NCAT;
}

const spall_bearing *spall_catalogue_get(size_t i)
{
    return i < NCAT ? &catalogue[i].b : NULL;
}

const char *spall_catalogue_aliases(size_t i)
{
    return i < NCAT ? catalogue[i].aliases : NULL;
}

void spall_bearing_name_key(const char *s, char *out, size_t n)
{
    if (!out || n == 0) return;
    if (!s) s = "";
    size_t k = 0;
    for (; *s && k + 1 < n; s++) {
        if (*s == '-' || *s == '_' || *s == ' ') continue;
        out[k++] = (char)tolower((unsigned char)*s);
    }
    out[k] = '\0';
}

/* Levenshtein distance of two short strings (truncated at 63 characters). */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 63) la = 63;
    if (lb > 63) lb = 63;
    int prev[64], cur[64];
    for (int j = 0; j <= lb; j++)
        prev[j] = j;
    for (int i = 1; i <= la; i++) {
        cur[0] = i;
        for (int j = 1; j <= lb; j++) {
            int c = prev[j - 1] + (a[i - 1] != b[j - 1]);
            if (prev[j] + 1 < c) c = prev[j] + 1;
            if (cur[j - 1] + 1 < c) c = cur[j - 1] + 1;
            cur[j] = c;
        }
        memcpy(prev, cur, sizeof(int) * (size_t)(lb + 1));
    }
    return prev[lb];
}

/* Does the normalised key match the entry's name or one of its aliases? Returns the smallest
 * edit distance over name and aliases in *dist. */
static int entry_matches(const entry *e, const char *key, int *dist)
{
    char buf[64], tok[64];
    spall_bearing_name_key(e->b.name, buf, sizeof buf);
    int best = edit_distance(key, buf);
    const char *p = e->aliases;
    while (p && *p) {
        const char *c = strchr(p, ',');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        if (len >= sizeof tok) len = sizeof tok - 1;
        memcpy(tok, p, len);
        tok[len] = '\0';
        spall_bearing_name_key(tok, buf, sizeof buf);
        int d = edit_distance(key, buf);
        if (d < best) best = d;
        p = c ? c + 1 : NULL;
    }
    *dist = best;
    return best == 0;
}

/* Steps: normalise the query; return the first entry whose name or alias matches exactly;
 * otherwise report SPALL_ENOTFOUND naming the closest entries (edit distance) and the list. */
spall_status spall_catalogue_find(const char *name, spall_bearing *out)
{
    if (!name || !out) return SPALL_ERROR(SPALL_EINVAL, "catalogue lookup: NULL argument");
    char key[64];
    spall_bearing_name_key(name, key, sizeof key);
    int dist[NCAT];
    for (size_t i = 0; i < NCAT; i++) {
        if (entry_matches(&catalogue[i], key, &dist[i])) {
            *out = catalogue[i].b;
            return SPALL_OK;
        }
    }
    int best = 1 << 20;
    for (size_t i = 0; i < NCAT; i++)
        if (dist[i] < best) best = dist[i];
    char near[1024] = "", all[1024] = "";
    for (size_t i = 0; i < NCAT; i++) {
        size_t l = strlen(all);
        snprintf(all + l, sizeof all - l, "%s%.47s", i ? ", " : "", catalogue[i].b.name);
        if (dist[i] == best) {
            l = strlen(near);
            snprintf(near + l, sizeof near - l, "%s\"%.47s\"", l ? " or " : "",
                     catalogue[i].b.name);
        }
    }
    return SPALL_ERROR(SPALL_ENOTFOUND,
                       "bearing \"%s\" is not in the catalogue: did you mean %s? (catalogue: %s; "
                       "`spall bearings` lists them)",
                       name, near, all);
}
