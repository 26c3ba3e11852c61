/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the railway axle-box bearing of seed 002 (Ma, Liu, Yang, Liao & Wang, Machines 10
 * (2022) 1024) — a double-row tapered roller bearing (back to back) coupled through forces
 * with a high-speed vehicle (1 carbody, 2 bogie frames, 4 wheelsets, 8 axle boxes), driven
 * by German track spectra and wheel flats. See docs/models.md, "Railway axle-box bearing".
 *
 * Pieces, each usable on its own:
 *  - track irregularity: German high/low-interference PSDs (after Zhai, Vehicle-Track Coupled Dynamics), band
 *    variances, reproducible synthesis by a random-phase cosine sum or an inverse FFT
 *    (FFTW) for both rails;
 *  - wheel flats: new (chord) and old (worn, cosine) flats (Ma et al. 2022 eqs. 41-43);
 *  - the TRB row law: per-roller normal approach of both rows, Palmgren line contact via
 *    the S2 row constant, forces by virtual work, static load distribution;
 *  - the model "trb-vehicle": vehicle + one detailed axle-box bearing (the other seven axle
 *    boxes are simple bodies on linear bearing springs); rigid track, or optionally a rail
 *    mass on pad/ballast springs under each wheel.
 *
 * Coordinates: x forward (running direction), y lateral (to the left), z UP (seed 002 writes
 * z down with +m g; the physics is the same). Bearing azimuth theta from the top (+z)
 * towards +x. */
#ifndef SPALL_RAILWAY_H
#define SPALL_RAILWAY_H

#include <stddef.h>

#include "bearing.h"
#include "export.h"
#include "model.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ track irregularity */

typedef enum spall_track_level {
    SPALL_TRACK_NONE = 0,
    SPALL_TRACK_GERMAN_LOW = 1,  /* German low-interference spectrum  */
    SPALL_TRACK_GERMAN_HIGH = 2  /* German high-interference spectrum */
} spall_track_level;

typedef enum spall_track_channel {
    SPALL_TRACK_VERTICAL = 0,   /* vertical profile, m      */
    SPALL_TRACK_ALIGNMENT = 1,  /* alignment, m             */
    SPALL_TRACK_CROSSLEVEL = 2, /* cross-level angle, rad   */
    SPALL_TRACK_GAUGE = 3       /* gauge deviation, m       */
} spall_track_channel;

typedef enum spall_track_method {
    SPALL_TRACK_FFT = 0,   /* inverse real FFT on a periodic grid (FFTW)   */
    SPALL_TRACK_COSINE = 1 /* random-phase cosine sum (midpoint frequencies) */
} spall_track_method;

/* One-sided PSD of a German spectrum at spatial angular frequency omega (rad/m):
 * m^2/(rad/m) (rad^2/(rad/m) for cross-level); 0 for SPALL_TRACK_NONE. */
SPALL_API double spall_track_psd(int level, int channel, double omega);

/* Variance (integral of the PSD) over wavelengths [lambda_min, lambda_max] (m). */
SPALL_API spall_status spall_track_band_variance(int level, int channel, double lambda_min,
                                                 double lambda_max, double *var);

typedef struct spall_track_opts {
    int level;          /* spall_track_level                                  (high)      */
    int method;         /* spall_track_method                                 (fft)       */
    unsigned long seed; /* random phases (GSL mt19937; channel c uses seed*4+c) (1)       */
    double lambda_min;  /* shortest wavelength kept, m                        (1 m)       */
    double lambda_max;  /* longest wavelength kept, m                         (80 m)      */
    double length;      /* track length needed, m (the grid covers at least it) (1000 m)  */
    double dx;          /* grid spacing, m                                    (0.05 m)    */
    size_t n_terms;     /* cosine sum: number of frequencies                  (4000)      */
    double b;           /* half distance of the rolling circles, m            (0.75 m)    */
    unsigned channels;  /* bit c set: synthesise channel c; others stay zero; 0 = all (0)    */
} spall_track_opts;

/* A synthesised track: four channels on x = k dx, k = 0..n-1 (periodic for FFT). */
typedef struct spall_track {
    spall_track_opts opts; /* what it was made with                          */
    size_t n;              /* samples per channel                            */
    double dx;             /* spacing, m                                     */
    double *ch[4];         /* owned: vertical, alignment, cross-level, gauge */
    double target_var[4];  /* sum of S dOmega over the frequencies used      */
} spall_track;

/* Defaults above (German high interference, FFT, 1-80 m). */
SPALL_API spall_track_opts spall_track_opts_default(void);

/* Synthesise (reproducible for a given seed). */
SPALL_API spall_status spall_track_create(const spall_track_opts *o, spall_track **out);

SPALL_API void spall_track_free(spall_track *t); /* NULL is a no-op */

/* Rails at x (m, linear interpolation, as spall_track_eval): z_L,R = z_v +- b theta_c,
 * y_L,R = y_a +- g/2 (after Zhai); out = {z_left, z_right, y_left, y_right}. */
SPALL_API void spall_track_rails(const spall_track *t, double x, double out[4]);

/* Channel value and slope at x (linear interpolation; FFT tracks wrap around, cosine-sum
 * tracks are clamped at their ends). */
SPALL_API double spall_track_eval(const spall_track *t, int channel, double x, double *slope);

/* ------------------------------------------------------------------------ wheel flats */

typedef enum spall_flat_kind {
    SPALL_FLAT_NONE = 0,
    SPALL_FLAT_NEW = 1, /* fresh chord flat (sharp edges)  */
    SPALL_FLAT_OLD = 2  /* worn flat: cosine dip of length L */
} spall_flat_kind;

/* Chord length of a new flat of depth d on a wheel of radius R: 2 sqrt(2 R d - d^2) (m). */
SPALL_API double spall_flat_new_length(double radius, double depth);

/* Shortest old-flat length for which the wheel stays convex: pi sqrt(2 R d) (m). */
SPALL_API double spall_flat_old_min_length(double radius, double depth);

/* Wheel-centre drop over a new flat, x from the moment the leading edge reaches the rail
 * (0 outside [0, L0]): R - sqrt(R^2 - x^2), then mirrored (derived here). */
SPALL_API double spall_flat_new_drop(double radius, double depth, double x);

/* Radius reduction of an old flat, x from its centre: (d/2)(1 + cos(2 pi x / L)), |x| <= L/2. */
SPALL_API double spall_flat_old_drop(double depth, double length, double x);

/* ------------------------------------------------------------- tapered roller bearing */

/* Roller-defect release (Ma et al. 2022). */
typedef enum spall_roller_release {
    SPALL_RELEASE_DERIVED = 0, /* roller sag +- race sag (our derivation, default)  */
    SPALL_RELEASE_RING = 1     /* seed 002: sag of the ring (D_ring = OD or bore)    */
} spall_roller_release;

/* Geometry and contact law of the double-row TRB (both rows alike, back to back). */
typedef struct spall_trb {
    int z;            /* rollers per row                                   (17)           */
    double d;         /* mean roller diameter, m                           (26.5 mm)      */
    double dm;        /* pitch diameter, m                                 (185 mm)       */
    double alpha_o;   /* outer-race contact angle, rad                     (10 deg)       */
    double alpha_i;   /* inner-race contact angle, rad                     (7.5 deg)      */
    double alpha_f;   /* flange contact angle, rad                         (14 deg)       */
    double length;    /* effective roller length, m                        (45 mm)        */
    double clearance; /* radial gap per roller with rings centred, m       (25 um = h/2)  */
    double k_ne;      /* row constant along the outer normal, N/m^(10/9)   (from the law) */
    double c_i, c_f;  /* Q_i/Q_o, Q_f/Q_o (corrected flange factor)                       */
    double r_in, r_out; /* raceway radii (d_m -+ D cos alpha_o)/2, m                     */
} spall_trb;

/* Fill t from a tapered-roller catalogue entry (s2-trb), with the corrected c_f. */
SPALL_API spall_status spall_trb_from_bearing(const spall_bearing *b, spall_trb *t);

/* Forces of both rows at relative inner-minus-outer displacement (dx, dy, dz) (m), roller 1
 * of each row at azimuth phi1 (rad). release[0..2z-1] (or NULL) is subtracted from each
 * roller's normal approach (defects). q[0..2z-1] (or NULL) gets Q_o per roller (row-major).
 * f = force on the INNER ring (x, y, z), N; the outer ring gets -f. Returns the number of
 * loaded rollers. delta_r = dx sin + dz cos - c; delta_n = delta_r cos a_o +- dy sin a_o;
 * Q_o = k_ne delta_n^(10/9); f by virtual work with the same projection (Ma et al. 2022). */
SPALL_API int spall_trb_forces(const spall_trb *t, double dx, double dy, double dz, double phi1,
                               const double *release, double *q, double f[3]);

/* Static equilibrium: the (dy, dz) at which the bearing carries a radial load fz (N, the
 * inner ring pushed towards theta = 0) and an axial load fy (N) with dx = 0. */
SPALL_API spall_status spall_trb_static(const spall_trb *t, double fz, double fy, double phi1,
                                        double *dy, double *dz);

/* Releases of a roller over a defect of width L (m), after Ma et al. 2022: H_max (roller sag); and
 * the roller-defect release against the inner (ri = 1) or outer (ri = 0) race. */
SPALL_API double spall_trb_hmax(const spall_trb *t, double width);
SPALL_API double spall_trb_roller_release(const spall_trb *t, double width, int inner, int mode,
                                          double ring_diameter);

/* ----------------------------------------------------------------- vehicle and model */

#define SPALL_RAILWAY_MAX_DEFECTS 4

typedef struct spall_railway_defect {
    int race;      /* 0 inner, 1 outer, 2 roller (spall_case_race numbering) */
    double width;  /* L, m                                                  */
    double depth;  /* H, m                                                  */
    double angle;  /* outer: azimuth; inner: azimuth at t = 0; roller: spin phase at t = 0, rad */
    int row;       /* 0 or 1                                                */
    int roller;    /* roller defects: index in the row                      */
} spall_railway_defect;

typedef struct spall_railway_params {
    /* operation */
    double speed;        /* train speed V, m/s                                  (200 km/h)   */
    double wheel_radius; /* R, m                                                (0.46, S2)   */
    double gravity;      /* m/s^2                                               (9.81)       */
    /* vehicle: masses (kg) and inertias (kg m^2); CRH6 data set (docs/models.md) */
    double m_c, i_cx, i_cy, i_cz; /* carbody                  (37200; 1.076e5, 1.4268e6, 1.4027e6) */
    double m_b, i_bx, i_by, i_bz; /* bogie frame              (2700; 2190, 1480, 2700)            */
    double m_w, i_wx, i_wz;       /* wheelset                 (1935; 950, 950)                    */
    double m_box;                 /* axle box + outer ring, chosen (70)                           */
    double m_in;                  /* inner ring (detailed bearing), chosen (10)                   */
    double m_roll;                /* all rollers of the detailed bearing (from density)           */
    /* geometry, m */
    double a_bogie;   /* half distance between bogie centres   (8.75)   */
    double a_axle;    /* half wheelbase                         (1.25)   */
    double b_contact; /* half distance of the rolling circles   (0.7465) */
    double b_prim;    /* half lateral span, primary suspension  (1.05)   */
    double b_sec;     /* half lateral span, air springs         (1.01)   */
    /* primary suspension per axle box (chosen): spring, damper, positioning node */
    double k_pz, c_pz, k_px, k_py, c_py;
    /* secondary suspension per side (chosen) */
    double k_sz, c_sz, k_sy, c_sy, k_sx, c_yaw, k_roll;
    /* wheel-rail contact */
    double hertz_g;   /* Hertz: delta = G N^(2/3), m/N^(2/3)      (4.57e-8 R^-0.149, Zhai) */
    double f11, f22;  /* Kalker linear creep coefficients, N      (1e7, chosen)           */
    double conicity;  /* equivalent conicity lambda                (0.1, chosen)           */
    double flange_gap, k_flange; /* lateral flange contact        (8 mm, 3e7 N/m, chosen) */
    /* bearings */
    double k_brg, c_brg;   /* simple axle boxes: linear bearing, N/m, N s/m  (2e9, 3e4 chosen) */
    double c_ring;         /* detailed: damping between the rings, N s/m     (3e4 chosen)      */
    double k_in, c_in;     /* detailed: inner ring on the journal            (5e9, 2e4 chosen) */
    double k_r, c_r;       /* detailed: roller set on the inner ring (cage)  (1e8, 1e3 chosen) */
    int detailed_box;      /* which axle box is detailed: 2*wheelset + side (0 = front left)  */
    int flexible_track;    /* 1: a rail mass on pad/ballast springs under each wheel   (0)     */
    double m_rail, k_track, c_track; /* per wheel, chosen               (200 kg, 1.5e8, 1.2e5) */
    spall_trb trb;         /* the detailed bearing                                              */
    int release_mode;      /* spall_roller_release                                 (derived)   */
    size_t n_defects;
    spall_railway_defect defects[SPALL_RAILWAY_MAX_DEFECTS];
    /* excitations */
    spall_track_opts track; /* level NONE = smooth track                                        */
    int flat;               /* spall_flat_kind                                       (none)     */
    double flat_depth;      /* m                                                     (0.1 mm)   */
    double flat_length;     /* old flat length, m (new: from the chord)              (90 mm)    */
    int flat_wheel;         /* wheel carrying the flat: 2*wheelset + side            (0)        */
    double flat_pos;        /* arc position of the flat start on the wheel at t = 0, m (0.5 m)   */
    int roller_forces;      /* output every roller's Q_o                             (0)        */
} spall_railway_params;

/* Defaults (documented in the field comments) for bearing b (s2-trb), 200 km/h, no defect,
 * smooth track, no flat. */
SPALL_API spall_status spall_railway_params_default(const spall_bearing *b, spall_railway_params *p);

/* Create the model from parameters. */
SPALL_API spall_status spall_railway_create(const spall_railway_params *p, spall_model *m);

/* The registry's create: [vehicle], [track], [wheel] sections and the [defect] list. */
SPALL_API spall_status spall_railway_create_from_case(const struct spall_case *c,
                                                      const spall_bearing *b, spall_model *m);

/* Model type "trb-vehicle" for the registry. */
SPALL_API const spall_model_type *spall_railway_type(void);

#ifdef __cplusplus
}
#endif

#endif
