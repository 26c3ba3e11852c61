/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: case files. A run is described by an INI file (parsed with inih) with the
 * sections [bearing], [rotor], [operating], [defect] (repeatable), [housing] (the
 * housing model), [solver] and [output]. One descriptor table (spall_case_key_get) drives parsing, validation,
 * --set overrides, `spall case --explain`, the echo written into summary.json, and
 * docs/case-format.md, so they never drift.
 *
 * Values are stored in SI. Every key also records whether it was set explicitly and
 * where (file:line or --set). Geometry keys of [bearing] override the catalogue entry
 * named by bearing.name only when set; resolving name + overrides into a bearing is the
 * caller's job (spall_case_is_set tells which were given).
 *
 * Typical use:
 *     spall_case c;
 *     st = spall_case_parse_file(&c, "run.ini");            // or spall_case_default(&c)
 *     st = spall_case_set_arg(&c, "solver.periods=600", "--set");
 *     st = spall_case_validate(&c);                          // cross-key checks
 * All errors are reported once with the location, the key and the valid range. */
#ifndef SPALL_CASE_H
#define SPALL_CASE_H

#include <stddef.h>
#include <stdio.h>

#include "export.h"
#include "status.h"
#include "units.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SPALL_CASE_MAX_DEFECTS 64     /* [defect] sections per case                 */
#define SPALL_CASE_MAX_ANGLES 64      /* entries of defect.angles (and defect.count) */
#define SPALL_CASE_NAME_LEN 48        /* string values, including the final NUL     */
#define SPALL_CASE_MAX_KEYS 192       /* keys outside [defect] (table size bound)   */
#define SPALL_CASE_MAX_DEFECT_KEYS 16 /* keys of one [defect]                       */

/* Bearing types (bearing.type). */
typedef enum spall_case_bearing_type {
    SPALL_CASE_DEEP_GROOVE = 0,
    SPALL_CASE_ANGULAR_CONTACT = 1,
    SPALL_CASE_CYLINDRICAL_ROLLER = 2,
    SPALL_CASE_TAPERED_ROLLER = 3
} spall_case_bearing_type;

typedef enum spall_case_ring { SPALL_RING_INNER = 0, SPALL_RING_OUTER = 1 } spall_case_ring;

/* Which part carries a defect (defect.race). */
typedef enum spall_case_race {
    SPALL_CASE_RACE_INNER = 0,
    SPALL_CASE_RACE_OUTER = 1,
    SPALL_CASE_RACE_ELEMENT = 2
} spall_case_race;

/* How several defects of one section are placed (defect.spacing). */
typedef enum spall_case_spacing {
    SPALL_SPACING_EXPLICIT = 0,
    SPALL_SPACING_UNIFORM = 1,
    SPALL_SPACING_RANDOM = 2
} spall_case_spacing;

/* Depth profile along the race (defect.profile), Moazen Ahmadi et al. 2015. */
typedef enum spall_case_profile {
    SPALL_PROFILE_RECTANGULAR = 0,
    SPALL_PROFILE_TRIANGULAR = 1,
    SPALL_PROFILE_PARABOLIC = 2,
    SPALL_PROFILE_HALF_SINE = 3
} spall_case_profile;

/* How the element's drop into the defect is computed (defect.drop): Zhao et al. 2019 eq. 15 or after Moazen Ahmadi et al. 2015. */
typedef enum spall_case_drop {
    SPALL_CASE_DROP_SEED000 = 0,    /* (D/2)(1 - cos(W/D)), seed 000 eq. (15)          */
    SPALL_CASE_DROP_CHORD = 1,      /* D/2 - sqrt(D^2/4 - W^2/4), flat race            */
    SPALL_CASE_DROP_CURVATURE = 2,  /* chord corrected for the race curvature (4.1)    */
    SPALL_CASE_DROP_FINITE_SIZE = 3 /* envelope of the profile under the ball (4.2)    */
} spall_case_drop;

/* Which period "a period" means (solver.period). */
typedef enum spall_case_period {
    SPALL_PERIOD_BALLPASS = 0, /* T_vc = 1/(Z f_c), seed 000 */
    SPALL_PERIOD_SHAFT = 1,
    SPALL_PERIOD_CAGE = 2
} spall_case_period;

/* Poincaré sampling period (output.poincare). */
typedef enum spall_case_poincare {
    SPALL_POINCARE_AUTO = 0, /* = solver.period */
    SPALL_POINCARE_BALLPASS = 1,
    SPALL_POINCARE_SHAFT = 2,
    SPALL_POINCARE_CAGE = 3
} spall_case_poincare;

/* Where a value came from. */
typedef enum spall_case_origin_kind {
    SPALL_ORIGIN_DEFAULT = 0, /* the table's default (not set)          */
    SPALL_ORIGIN_FILE = 1,    /* set in the case file, at `line`        */
    SPALL_ORIGIN_OVERRIDE = 2 /* set by spall_case_set (--set)          */
} spall_case_origin_kind;

typedef struct spall_case_origin {
    int kind; /* spall_case_origin_kind */
    int line; /* file line (FILE), or the 1-based ordinal of the override (OVERRIDE) */
} spall_case_origin;

typedef struct spall_case_bearing {
    char name[SPALL_CASE_NAME_LEN];          /* catalogue name                     "6002" */
    int type;                                /* spall_case_bearing_type       catalogue */
    int rows;                                /* 1 or 2                         catalogue */
    int elements;                            /* elements per row               catalogue */
    double element_diameter;                 /* m                              catalogue */
    double pitch_diameter;                   /* m                              catalogue */
    double contact_angle;                    /* rad                            catalogue */
    double inner_conformity;                 /* r_i/D, -                       catalogue */
    double outer_conformity;                 /* r_o/D, -                       catalogue */
    double roller_length;                    /* m                              catalogue */
    double clearance;                        /* radial gap per element, m      catalogue */
    double youngs_modulus;                   /* Pa                             catalogue */
    double poisson_ratio;                    /* -                              catalogue */
    double density;                          /* kg/m^3                         catalogue */
    double element_mass;                     /* kg                             catalogue */
    char contact_law[SPALL_CASE_NAME_LEN];   /* contact-law name                "hertz" */
    double preload;                          /* axial preload, N               catalogue */
    double contact_stiffness;                /* point contact K, N/m^1.5, 0 = geometry 0 */
    double line_stiffness;                   /* line contact K, N/m^(10/9), 0 = geometry 0 */
    double contact_exponent;                 /* n, 0 = the law's own                   0 */
} spall_case_bearing;

typedef struct spall_case_rotor {
    char model[SPALL_CASE_NAME_LEN]; /* model name                            "rotor2dof" */
    double mass;                     /* kg                                            0.6 */
    double damping;                  /* bearing damping C, N s/m                      200 */
    double stiffness_x, stiffness_y; /* support stiffness, N/m                          0 */
    double damping_x, damping_y;     /* support damping, N s/m                          0 */
    double eccentricity;             /* unbalance eccentricity, m                       0 */
    double gravity;                  /* m/s^2, 0 = none (absorbed in the load)          0 */
    double friction;                 /* Coulomb coefficient mu, -                       0 */
} spall_case_rotor;

/* [ballbearing]: the seed-003 dynamic ball-bearing model (include/spall/ballbearing.h). */
typedef struct spall_case_ballbearing {
    double inner_mass;              /* inner ring (+ shaft share) mass, kg        0.5 */
    double inner_inertia;           /* transverse inertia, kg m^2, 0 = m r^2/2      0 */
    double pedestal_mass;           /* outer ring + pedestal mass, kg             0.6 */
    double pedestal_stiffness_x;    /* N/m                                       15e6 */
    double pedestal_stiffness_y;    /* N/m                                       15e6 */
    double pedestal_damping_x;      /* N s/m                                     1000 */
    double pedestal_damping_y;      /* N s/m                                     1000 */
    double contact_damping;         /* N s/m per loaded contact                   800 */
    char traction[SPALL_CASE_NAME_LEN]; /* traction curve name        "illustrative-a" */
    double entrainment_floor;       /* m/s, floor of the rolling speed in the slip 0.5 */
    int gyroscopic;                 /* bool                                      true */
    double moment_x, moment_y;      /* moments on the inner ring, N m               0 */
    int cage;                       /* bool                                     false */
    double cage_mass;               /* kg                                         0.1 */
    double cage_clearance;          /* m                                       0.1 mm */
    double cage_stiffness;          /* N/m                                        1e7 */
    double cage_damping;            /* N s/m                                       20 */
    int ball_outputs;               /* bool: per-ball channels for every ball   false */
    int tilt_fixed;                 /* bool: hold the inner-ring tilts at 0     false */
} spall_case_ballbearing;

typedef struct spall_case_operating {
    double speed;       /* shaft (rotating-ring) angular speed, rad/s   12000 rpm */
    int rotating_ring;  /* spall_case_ring                                  inner */
    double radial_load; /* N                                                  6 N */
    double load_angle;  /* direction of the radial load, rad (0 = +x)           0 */
    double axial_load;  /* N                                                    0 */
    double train_speed; /* railway: vehicle speed, m/s, 0 = use speed           0 */
    double wheel_radius; /* railway: wheel radius, m                       0.46 m */
} spall_case_operating;

/* [crb]: the cylindrical roller bearing model (crb.h); values marked chosen in the table. */
typedef struct spall_case_crb {
    double shaft_mass;         /* kg                                                  2 */
    double housing_mass;       /* kg                                                  4 */
    double housing_stiffness;  /* N/m                                              15e6 */
    double housing_damping_ratio; /* -                                             0.05 */
    double resonator_mass;     /* kg                                               0.05 */
    double resonator_frequency; /* Hz                                              6 kHz */
    double resonator_damping_ratio; /* -                                           0.05 */
    double contact_damping;    /* N s/m                                             200 */
    double contact_damping_ramp; /* m: damping grows as (pen/ramp)^(10/9) below it  1e-6 */
    char traction[SPALL_CASE_NAME_LEN]; /* traction curve name           "illustrative-a" */
    double traction_scale;     /* multiplies mu                                       1 */
    int cage;                  /* bool                                             true */
    double cage_inertia;       /* kg m^2                                           2e-5 */
    double pocket_clearance;   /* m                                              0.1 mm */
    double pocket_stiffness;   /* N/m                                               1e6 */
    double pocket_damping;     /* N s/m                                              20 */
    int finite_size;           /* bool                                             true */
    int force_direction;       /* bool                                             true */
    int start_rolling;         /* bool                                             true */
} spall_case_crb;

typedef struct spall_case_defect {
    int race;                             /* spall_case_race                  outer */
    double width;                         /* along the race, m          (required) */
    double depth;                         /* m, inf = deeper than reachable    inf */
    double angle;                         /* position of the first defect, rad   0 */
    int count;                            /* defects in this section             1 */
    int spacing;                          /* spall_case_spacing            uniform */
    int n_angles;                         /* entries in angles                   0 */
    double angles[SPALL_CASE_MAX_ANGLES]; /* offsets from angle, rad (explicit)    */
    int seed;                             /* random spacing seed                 1 */
    int profile;                          /* spall_case_profile        rectangular */
    int drop;                             /* spall_case_drop               seed000 */
    int header_line;                      /* line of its [defect] header (0: --set) */
    spall_case_origin origin[SPALL_CASE_MAX_DEFECT_KEYS]; /* per defect key       */
} spall_case_defect;

/* Anti-alias filter of the sensor channel (housing.antialias). */
typedef enum spall_case_antialias {
    SPALL_ANTIALIAS_ZERO_PHASE = 0, /* symmetric FIR, delay removed (offline)   */
    SPALL_ANTIALIAS_CAUSAL = 1,     /* the same FIR, causal (delay kept)        */
    SPALL_ANTIALIAS_NONE = 2        /* plain decimation (aliases)               */
} spall_case_antialias;

/* The housing model (rotor.model = housing) and its sensor channel. */
typedef struct spall_case_housing {
    double pedestal_mass;         /* kg                                         0.41 kg */
    double pedestal_stiffness_x;  /* N/m                                        15e6    */
    double pedestal_stiffness_y;  /* N/m                                        15e6    */
    double pedestal_damping_ratio;/* -                                          0.05    */
    double sensor_frequency;      /* resonator frequency, Hz                    4624 Hz */
    double sensor_mass;           /* kg                                         0.05 kg */
    double sensor_damping_ratio;  /* -                                          0.05    */
    double slip;                  /* fraction of the element spacing             0      */
    int slip_seed;                /* seed of the slip offsets                    1      */
    double speed_fluctuation;     /* amplitude, fraction of the mean speed       0      */
    double speed_fluctuation_frequency; /* Hz                                    0      */
    double noise_snr;             /* dB, inf = no noise                          inf    */
    double noise_rms;             /* noise std, channel unit, 0 = use noise_snr  0      */
    int noise_seed;               /* seed of the noise generator                 1      */
    double sensor_sample_rate;    /* Hz, 0 = the solver's output rate            0      */
    int antialias;                /* spall_case_antialias                  zero-phase   */
} spall_case_housing;

typedef struct spall_case_solver {
    char integrator[SPALL_CASE_NAME_LEN]; /* integrator name                    "rk4" */
    int steps_per_period;                 /* fixed steps per period              1000 */
    double step;                          /* s, 0 = use steps_per_period            0 */
    double rtol;                          /* adaptive relative tolerance         1e-8 */
    double atol;                          /* adaptive absolute tolerance, m     1e-12 */
    int periods;                          /* periods integrated (N_t)             500 */
    int transient_periods;                /* periods discarded (N_q)              450 */
    double duration;                      /* s, 0 = use periods                     0 */
    double transient;                     /* s, 0 = use transient_periods           0 */
    double sample_rate;                   /* Hz, 0 = one sample per step            0 */
    int period;                           /* spall_case_period               ballpass */
    int max_steps;                        /* 0 = no limit                           0 */
    int stop_at_discontinuities;          /* bool                                   0 */
    double min_step;                      /* adaptive: smallest step / period    1e-12 */
    double max_steps_per_period;          /* adaptive: step budget per period      1e6 */
    double max_wall;                      /* s, wall-time budget, 0 = none          0 */
    int kink_landing;                     /* bool: adaptive steps end on contact onsets 1 */
    int kink_memory;                      /* bool: step memory per kind of kink      1 */
    int fused;                            /* bool: a model's fused kernel when offered 1 */
} spall_case_solver;

typedef struct spall_case_output {
    int timeseries;     /* bool 1 */
    int contact_forces; /* bool 0 */
    int mat;            /* bool 1 */
    int csv;            /* bool 1 */
    int plots;          /* bool 0 */
    int poincare;       /* spall_case_poincare auto */
} spall_case_output;

/* [vehicle]: model trb-vehicle (seed 002). */
typedef struct spall_case_vehicle {
    int detailed_box;   /* axle box with the detailed bearing, 1..8 (1 = front left)       1 */
    int roller_release; /* roller-defect release: derived | ring (seed 002)           derived */
} spall_case_vehicle;

/* [track]: track irregularity of model trb-vehicle (Zhai, Vehicle-Track Coupled Dynamics). */
typedef struct spall_case_track {
    int irregularity;   /* none | german-low | german-high                              none */
    int method;         /* fft | cosine                                                  fft */
    int seed;           /* random phases                                                   1 */
    double lambda_min;  /* m                                                             1 m */
    double lambda_max;  /* m                                                            80 m */
    double dx;          /* grid spacing, m                                           0.05 m */
    int flexible;       /* bool: rail mass on pad/ballast springs under each wheel     false */
} spall_case_track;

/* [wheel]: wheel of model trb-vehicle (Ma et al. 2022 eqs. 41-43). */
typedef struct spall_case_wheel {
    int flat;           /* none | new | old                                             none */
    double flat_depth;  /* m                                                          0.1 mm */
    double flat_length; /* old flat length, m                                          90 mm */
    double conicity;    /* equivalent conicity                                           0.1 */
} spall_case_wheel;

typedef struct spall_case {
    spall_case_bearing bearing;
    spall_case_rotor rotor;
    spall_case_operating operating;
    spall_case_ballbearing ballbearing;                /* [ballbearing] section   */
    int defect_count;                                /* 0..SPALL_CASE_MAX_DEFECTS  */
    spall_case_defect defects[SPALL_CASE_MAX_DEFECTS];
    spall_case_housing housing;
    spall_case_solver solver;
    spall_case_output output;
    spall_case_crb crb;
    spall_case_vehicle vehicle;                      /* [vehicle] (trb-vehicle)    */
    spall_case_track track;                          /* [track] (trb-vehicle)      */
    spall_case_wheel wheel;                          /* [wheel] (trb-vehicle)      */
    char source[256];                                /* file or string name        */
    char override_label[32];                         /* e.g. "--set"               */
    int n_overrides;                                 /* spall_case_set calls       */
    spall_case_origin origin[SPALL_CASE_MAX_KEYS];   /* per non-defect key         */
} spall_case;

/* Value types of the descriptor table. */
typedef enum spall_case_type {
    SPALL_CASE_DOUBLE = 0, /* double with a dimension            */
    SPALL_CASE_INT = 1,    /* int                                */
    SPALL_CASE_BOOL = 2,   /* int 0/1: true/false, yes/no, on/off */
    SPALL_CASE_ENUM = 3,   /* int index into names               */
    SPALL_CASE_STRING = 4, /* char[SPALL_CASE_NAME_LEN]          */
    SPALL_CASE_ANGLES = 5  /* list of angles                     */
} spall_case_type;

/* Flags of a descriptor. */
#define SPALL_KEY_ALLOW_INF 0x1u   /* "inf" is a valid value                     */
#define SPALL_KEY_CATALOGUE 0x2u   /* unset = from the bearing catalogue entry   */
#define SPALL_KEY_MIN_OPEN 0x4u    /* value > min (else >= min)                  */
#define SPALL_KEY_MAX_OPEN 0x8u    /* value < max (else <= max)                  */
#define SPALL_KEY_REQUIRED 0x10u   /* must be set (in [defect])                  */

/* One descriptor: a key of the case file. */
typedef struct spall_case_key {
    const char *section;      /* "bearing", ..., "defect" (repeatable)                 */
    const char *key;          /* "pitch_diameter"                                      */
    spall_case_type type;     /* value type                                            */
    spall_dim dim;            /* dimension (DOUBLE, ANGLES; COUNT for INT)             */
    size_t offset;            /* into spall_case, or into spall_case_defect            */
    const char *def;          /* default as text ("20 um"); NULL = catalogue / unset   */
    double min, max;          /* valid range in SI (DOUBLE, INT, and ANGLES items)     */
    unsigned flags;           /* SPALL_KEY_*                                           */
    const char *const *names; /* ENUM: NULL-terminated list of names                   */
    const char *unit;         /* display unit for docs and messages ("mm"; NULL = SI)  */
    const char *doc;          /* one-line description                                  */
    const char *note;         /* source or "chosen" note, or NULL                      */
    const char *read_by;      /* the models that read the key, comma-separated ("" none);
                                 NULL: every model. A key set for a model not listed is an
                                 error (spall_setup_model)                              */
} spall_case_key;

/* Number of descriptors and the i-th one (NULL past the end). */
SPALL_API size_t spall_case_key_count(void);
SPALL_API const spall_case_key *spall_case_key_get(size_t i);

/* Descriptor of "section.key" ("defect2.width" finds defect.width; *defect_index gets
 * the 0-based defect, or -1 outside [defect]; defect_index may be NULL). NULL if none. */
SPALL_API const spall_case_key *spall_case_key_find(const char *dotted, int *defect_index);

/* Fill c with the table's defaults: no defects, nothing marked as set. */
SPALL_API void spall_case_init(spall_case *c);

/* Initialise c and parse a case file. Errors at file:line (SPALL_EPARSE, SPALL_EUNITS,
 * SPALL_ERANGE, SPALL_ENOTFOUND for unknown keys/sections, SPALL_EIO unreadable). */
SPALL_API spall_status spall_case_parse_file(spall_case *c, const char *path);

/* Initialise c and parse INI text; name is used in messages ("<default>:12"). */
SPALL_API spall_status spall_case_parse_string(spall_case *c, const char *text, const char *name);

/* The built-in default case: seed 000 SKF 6002, 12000 rpm, 1 mm outer-race defect. */
SPALL_API const char *spall_case_default_text(void);

/* Initialise c from the built-in default case. */
SPALL_API spall_status spall_case_default(spall_case *c);

/* Override one key: key "solver.periods", "defect.width" (defect 1, created if there is
 * none), "defect2.width" (defect 2, created if there is exactly one). An empty value
 * restores the default and marks the key unset. origin names the flag in messages
 * ("--set"). The same per-value checks as the file parser. */
SPALL_API spall_status spall_case_set(spall_case *c, const char *key, const char *value,
                                      const char *origin);

/* Override from "section.key=value" (the text after --set). */
SPALL_API spall_status spall_case_set_arg(spall_case *c, const char *assignment,
                                          const char *origin);

/* Cross-key checks (contradictory settings, required keys, counts). Call after the file
 * and every --set. Geometry-dependent checks belong to the bearing and model code. */
SPALL_API spall_status spall_case_validate(const spall_case *c);

/* Checks that need the integrator's kind: rtol/atol set with a fixed-step integrator
 * (adaptive = 0) is an error; step and steps_per_period with an adaptive one are too. */
SPALL_API spall_status spall_case_validate_integrator(const spall_case *c, int adaptive);

/* Shaft angular speed in rad/s: operating.train_speed / operating.wheel_radius when the
 * train speed is set (Harris & Kotzalas 2006 ch. 8, railway form), else operating.speed. */
SPALL_API double spall_case_shaft_speed(const spall_case *c);

/* 1 if "section.key" (or "defectN.key") was set explicitly, else 0 (also for unknown keys). */
SPALL_API int spall_case_is_set(const spall_case *c, const char *dotted);

/* Where "section.key" got its value: "run.ini:12", "--set" or "default". */
SPALL_API spall_status spall_case_where(const spall_case *c, const char *dotted, char *buf,
                                        size_t n);

/* The value of key k (defect index d, or -1) as text in SI with its unit, e.g.
 * "0.001 m", "inf m", "outer", "true", "0, 2.0943951023931957 rad". */
SPALL_API spall_status spall_case_format_value(const spall_case *c, const spall_case_key *k,
                                               int d, char *buf, size_t n);

/* Write the effective case as INI text: keys set explicitly as `key = value unit`,
 * the others commented out with their default; parsing it back gives the same case. */
SPALL_API spall_status spall_case_echo(const spall_case *c, FILE *f);

/* As spall_case_echo, into a malloc'd string (*out, free() it). */
SPALL_API spall_status spall_case_echo_string(const spall_case *c, char **out);

/* The effective case as a JSON object (malloc'd text in *out; free() it), for
 * summary.json: {"source": ..., "bearing": {"clearance": {"value": 2e-05, "unit": "m",
 * "origin": "run.ini:7"}, ...}, "defects": [{...}], "solver": {...}, "output": {...}}.
 * Unset catalogue keys have "value": null and "origin": "catalogue"; inf is the string "inf". */
SPALL_API spall_status spall_case_echo_json(const spall_case *c, char **out);

/* Print the descriptor table as text (key, type, unit, default, range, doc). */
SPALL_API spall_status spall_case_explain(FILE *f);

/* Write docs/case-format.md (generated from the table). */
SPALL_API spall_status spall_case_markdown(FILE *f);

#ifdef __cplusplus
}
#endif

#endif
