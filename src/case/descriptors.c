/* spall: the case-file descriptor table, the one list of every key. It drives the
 * parser, --set, validation, `spall case --explain`, the echo and docs/case-format.md.
 * Defaults are written as text with their unit and parsed by the same code as the file.
 * Upper bounds that no source gives are sanity bounds (chosen) that catch unit slips: a
 * bare 23.5 for a pitch diameter is 23.5 m and is rejected by the 20 m bound.
 * Values from seed 000 (Zhao et al. 2019, Table 1 = Rafsanjani et al. 2009) are marked
 * with their source; values with no published source are marked "chosen". */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "case/case_impl.h"

static const char *const type_names[] = {"deep-groove", "angular-contact", "cylindrical-roller",
                                         "tapered-roller", NULL};
static const char *const ring_names[] = {"inner", "outer", NULL};
static const char *const race_names[] = {"inner", "outer", "element", NULL};
static const char *const spacing_names[] = {"explicit", "uniform", "random", NULL};
static const char *const profile_names[] = {"rectangular", "triangular", "parabolic", "half-sine",
                                            NULL};
static const char *const drop_names[] = {"seed000", "chord", "curvature", "finite-size", NULL};
static const char *const period_names[] = {"ballpass", "shaft", "cage", NULL};
static const char *const poincare_names[] = {"auto", "ballpass", "shaft", "cage", NULL};

static const char *const antialias_names[] = {"zero-phase", "causal", "none", NULL};

const char *const spall_case_sections_[] = {"bearing", "rotor",  "operating", "defect",
                                            "housing", "solver", "output", "crb", "ballbearing",
                                            "vehicle", "track", "wheel", NULL};
static const char *const release_names[] = {"derived", "ring", NULL};
static const char *const irregularity_names[] = {"none", "german-low", "german-high", NULL};
static const char *const track_method_names[] = {"fft", "cosine", NULL};
static const char *const flat_names[] = {"none", "new", "old", NULL};

#define INF INFINITY
#define PI 3.14159265358979323846
#define OFF(f) offsetof(spall_case, f)
#define DOFF(f) offsetof(spall_case_defect, f)
#define D SPALL_CASE_DOUBLE
#define I SPALL_CASE_INT
#define B SPALL_CASE_BOOL
#define E SPALL_CASE_ENUM
#define S SPALL_CASE_STRING
#define A SPALL_CASE_ANGLES
#define CAT SPALL_KEY_CATALOGUE
#define MINO SPALL_KEY_MIN_OPEN
#define MAXO SPALL_KEY_MAX_OPEN
#define NODIM SPALL_DIM_DIMENSIONLESS
#define CNT SPALL_DIM_COUNT

/* section, key, type, dim, offset, default, min, max, flags, names, display unit, doc, note */
const spall_case_key spall_case_keys_[] = {
    /* ---- [bearing] */
    {"bearing", "name", S, NODIM, OFF(bearing.name), "6002", 0, 0, 0, NULL, NULL,
     "catalogue name of the bearing (`spall bearings` lists them); the geometry keys below override its entries",
     "SKF 6002 is the bearing of seed 000", NULL},
    {"bearing", "type", E, NODIM, OFF(bearing.type), NULL, 0, 0, CAT, type_names, NULL,
     "bearing type", NULL, NULL},
    {"bearing", "rows", I, CNT, OFF(bearing.rows), NULL, 1, 2, CAT, NULL, NULL,
     "number of rows", NULL, NULL},
    {"bearing", "elements", I, CNT, OFF(bearing.elements), NULL, 1, 1000, CAT, NULL, NULL,
     "rolling elements per row (Z)", NULL, NULL},
    {"bearing", "element_diameter", D, SPALL_DIM_LENGTH, OFF(bearing.element_diameter), NULL, 0, 1,
     CAT | MINO, NULL, "mm", "ball or (mean) roller diameter D", NULL, NULL},
    {"bearing", "pitch_diameter", D, SPALL_DIM_LENGTH, OFF(bearing.pitch_diameter), NULL, 0, 20,
     CAT | MINO, NULL, "mm", "pitch diameter d_m", NULL, NULL},
    {"bearing", "contact_angle", D, SPALL_DIM_ANGLE, OFF(bearing.contact_angle), NULL, 0, PI / 2,
     CAT | MAXO, NULL, "deg", "nominal contact angle alpha", NULL, NULL},
    {"bearing", "inner_conformity", D, NODIM, OFF(bearing.inner_conformity), NULL, 0.5, 1, CAT | MINO,
     NULL, NULL, "inner groove conformity f_i = r_i/D (ball bearings)", NULL, NULL},
    {"bearing", "outer_conformity", D, NODIM, OFF(bearing.outer_conformity), NULL, 0.5, 1, CAT | MINO,
     NULL, NULL, "outer groove conformity f_o = r_o/D (ball bearings)", NULL, NULL},
    {"bearing", "roller_length", D, SPALL_DIM_LENGTH, OFF(bearing.roller_length), NULL, 0, 1,
     CAT | MINO, NULL, "mm", "effective roller length l (roller bearings)", NULL, NULL},
    {"bearing", "clearance", D, SPALL_DIM_LENGTH, OFF(bearing.clearance), NULL, -0.01, 0.01, CAT, NULL,
     "um", "radial gap per element with the rings centred (seed 000's u); negative = interference",
     "seed 000 Table 1: u = 20 um for the 6002", NULL},
    {"bearing", "youngs_modulus", D, SPALL_DIM_PRESSURE, OFF(bearing.youngs_modulus), NULL, 0, 1e13,
     CAT | MINO, NULL, "GPa", "Young's modulus E of elements and rings", NULL, NULL},
    {"bearing", "poisson_ratio", D, NODIM, OFF(bearing.poisson_ratio), NULL, 0, 0.5, CAT | MAXO, NULL,
     NULL, "Poisson's ratio nu", NULL, NULL},
    {"bearing", "density", D, SPALL_DIM_DENSITY, OFF(bearing.density), NULL, 0, 1e5, CAT | MINO, NULL,
     NULL, "density of the elements", NULL, NULL},
    {"bearing", "element_mass", D, SPALL_DIM_MASS, OFF(bearing.element_mass), NULL, 0, 1e4, CAT | MINO,
     NULL, "g", "mass of one rolling element", NULL, NULL},
    {"bearing", "preload", D, SPALL_DIM_FORCE, OFF(bearing.preload), NULL, 0, 1e9, CAT, NULL, NULL,
     "axial preload (angular-contact bearings); 0 = none", NULL, ""},
    {"bearing", "contact_law", S, NODIM, OFF(bearing.contact_law), "hertz", 0, 0, 0, NULL, NULL,
     "contact law by name (from the contact-law registry) for the model's contact stiffness; unset: the bearing type's (hertz for balls, palmgren for rollers); contact_stiffness overrides it", NULL, "rotor2dof,housing"},
    {"bearing", "contact_stiffness", D, SPALL_DIM_HERTZ_STIFFNESS, OFF(bearing.contact_stiffness), "0",
     0, 1e20, 0, NULL, NULL,
     "combined point-contact load-deflection constant K (Q = K delta^1.5); 0 = computed from the geometry",
     "seed 000 Table 1: K = 7.055e9 N/m^1.5", "rotor2dof,housing,ballbearing"},
    {"bearing", "line_stiffness", D, SPALL_DIM_LINE_STIFFNESS, OFF(bearing.line_stiffness), "0", 0, 1e20, 0,
     NULL, NULL,
     "line-contact load-deflection constant K (Q = K delta^(10/9), rollers); 0 = computed from the geometry; "
     "not together with contact_stiffness",
     NULL, "crb"},
    {"bearing", "contact_exponent", D, NODIM, OFF(bearing.contact_exponent), "0", 0, 10, 0, NULL, NULL,
     "load-deflection exponent n; 0 = the law's own (3/2 Hertz point, 10/9 Palmgren line)", NULL, "rotor2dof,housing,crb"},

    /* ---- [rotor] */
    {"rotor", "model", S, NODIM, OFF(rotor.model), "rotor2dof", 0, 0, 0, NULL, NULL,
     "dynamic model by name (from the model registry)", "the 2-DOF model of seeds 000 and 004", NULL},
    {"rotor", "mass", D, SPALL_DIM_MASS, OFF(rotor.mass), "0.6 kg", 0, 1e9, MINO, NULL, NULL,
     "mass M of the rotor carried by the bearing", "seed 000 Table 1", "rotor2dof,housing"},
    {"rotor", "damping", D, SPALL_DIM_DAMPING, OFF(rotor.damping), "200 N*s/m", 0, 1e12, 0, NULL,
     NULL, "bearing damping C (both directions)", "seed 000 Table 1", "rotor2dof,housing"},
    {"rotor", "stiffness_x", D, SPALL_DIM_STIFFNESS, OFF(rotor.stiffness_x), "0", 0, 1e15, 0, NULL,
     NULL, "support stiffness k_x (seed 004); 0 = none", NULL, "rotor2dof,housing"},
    {"rotor", "stiffness_y", D, SPALL_DIM_STIFFNESS, OFF(rotor.stiffness_y), "0", 0, 1e15, 0, NULL,
     NULL, "support stiffness k_y (seed 004); 0 = none", NULL, "rotor2dof,housing"},
    {"rotor", "damping_x", D, SPALL_DIM_DAMPING, OFF(rotor.damping_x), "0", 0, 1e12, 0, NULL, NULL,
     "support damping c_x (seed 004), added to C; 0 = none", NULL, "rotor2dof,housing"},
    {"rotor", "damping_y", D, SPALL_DIM_DAMPING, OFF(rotor.damping_y), "0", 0, 1e12, 0, NULL, NULL,
     "support damping c_y (seed 004), added to C; 0 = none", NULL, "rotor2dof,housing"},
    {"rotor", "eccentricity", D, SPALL_DIM_LENGTH, OFF(rotor.eccentricity), "0", 0, 0.1, 0, NULL, "um",
     "unbalance eccentricity e (force M e omega^2)", "seed 000 uses 0, 1, 3 and 5 um", "rotor2dof,housing"},
    {"rotor", "gravity", D, SPALL_DIM_ACCELERATION, OFF(rotor.gravity), "0", 0, 1000, 0, NULL, NULL,
     "gravitational acceleration along +x; 0 = none (seed 000 absorbs gravity in the radial load)",
     NULL, "rotor2dof,housing"},
    {"rotor", "friction", D, NODIM, OFF(rotor.friction), "0", 0, 1, 0, NULL, NULL,
     "Coulomb friction coefficient mu at each contact (seed 000 section 5.5)",
     "seed 000 uses 0, 0.007 and 0.07", "rotor2dof,housing"},

    /* ---- [operating] */
    {"operating", "speed", D, SPALL_DIM_ANGULAR_SPEED, OFF(operating.speed), "12000 rpm", 0, 1e5, 0,
     NULL, "rpm", "angular speed of the rotating ring; 0 = at rest", "seed 000's main case", "rotor2dof,housing,ballbearing,crb"},
    {"operating", "rotating_ring", E, NODIM, OFF(operating.rotating_ring), "inner", 0, 0, 0, ring_names,
     NULL, "which ring rotates (the other is fixed)", "seed 000: inner", "rotor2dof,housing,ballbearing,crb"},
    {"operating", "radial_load", D, SPALL_DIM_FORCE, OFF(operating.radial_load), "6 N", 0, 1e9, 0, NULL,
     NULL, "radial load F_r", "seed 000 Table 1", "rotor2dof,housing,ballbearing,crb"},
    {"operating", "load_angle", D, SPALL_DIM_ANGLE, OFF(operating.load_angle), "0 deg", -2 * PI, 2 * PI,
     0, NULL, "deg", "direction of the radial load from +x", "seed 000: along +x", "rotor2dof,housing,ballbearing,crb"},
    {"operating", "axial_load", D, SPALL_DIM_FORCE, OFF(operating.axial_load), "0", 0, 1e9, 0, NULL,
     NULL, "axial load F_a", NULL, NULL},
    {"operating", "train_speed", D, SPALL_DIM_SPEED, OFF(operating.train_speed), "0", 0, 200, 0, NULL,
     "km/h", "railway axle box: vehicle speed; the shaft turns at train_speed/wheel_radius; 0 = use speed; "
     "not together with speed",
     "seed 002 runs 200-350 km/h", NULL},
    {"operating", "wheel_radius", D, SPALL_DIM_LENGTH, OFF(operating.wheel_radius), "0.46 m", 0, 10, MINO,
     NULL, NULL, "railway: wheel rolling radius (used with train_speed)", "seed 002: 0.46 m", NULL},

    /* ---- [ballbearing]: the seed 003 dynamic ball-bearing model (rotor.model = ballbearing) */
    {"ballbearing", "inner_mass", D, SPALL_DIM_MASS, OFF(ballbearing.inner_mass), "0.5 kg", 0, 1e4, MINO,
     NULL, NULL, "mass of the inner ring with the shaft share it carries",
     "chosen (seed 003 Table 1 is not in the seed); with pedestal_mass it sets f_el", NULL},
    {"ballbearing", "inner_inertia", D, NODIM, OFF(ballbearing.inner_inertia), "0", 0, 1e3, 0, NULL,
     NULL, "transverse moment of inertia of the inner ring, kg m^2; 0 = m r^2/2 at the inner groove",
     "chosen", NULL},
    {"ballbearing", "pedestal_mass", D, SPALL_DIM_MASS, OFF(ballbearing.pedestal_mass), "0.605 kg", 0, 1e4,
     MINO, NULL, NULL, "mass of the outer ring and pedestal",
     "fitted (with pedestal_damping) to seed 003 Table 3 f_el at 5e6 and 5e7 N/m; not in the seed", NULL},
    {"ballbearing", "pedestal_stiffness_x", D, SPALL_DIM_STIFFNESS, OFF(ballbearing.pedestal_stiffness_x),
     "15e6 N/m", 0, 1e13, MINO, NULL, NULL, "pedestal stiffness along x (the load direction at 0 deg)",
     "seed 003: k_py = k_pz = 15e6 N/m", NULL},
    {"ballbearing", "pedestal_stiffness_y", D, SPALL_DIM_STIFFNESS, OFF(ballbearing.pedestal_stiffness_y),
     "15e6 N/m", 0, 1e13, MINO, NULL, NULL, "pedestal stiffness along y", "seed 003", NULL},
    {"ballbearing", "pedestal_damping_x", D, SPALL_DIM_DAMPING, OFF(ballbearing.pedestal_damping_x),
     "1750 N*s/m", 0, 1e9, 0, NULL, NULL, "pedestal damping along x",
     "fitted (with pedestal_mass) to seed 003 Table 3 f_el at 5e6 and 5e7 N/m; not in the seed", NULL},
    {"ballbearing", "pedestal_damping_y", D, SPALL_DIM_DAMPING, OFF(ballbearing.pedestal_damping_y),
     "1750 N*s/m", 0, 1e9, 0, NULL, NULL, "pedestal damping along y", "fitted, as pedestal_damping_x", NULL},
    {"ballbearing", "contact_damping", D, SPALL_DIM_DAMPING, OFF(ballbearing.contact_damping), "800 N*s/m",
     0, 1e7, 0, NULL, NULL, "viscous damping along (and across) each loaded ball-race contact", "chosen: about 5e-6 s times the contact stiffness at the H7018C test load", NULL},
    {"ballbearing", "traction", S, NODIM, OFF(ballbearing.traction), "illustrative-a", 0, 0, 0, NULL, NULL,
     "traction curve mu(s) by name (illustrative-a, illustrative-b, none)",
     "constructed sets, chosen: NOT Niu's published coefficients", NULL},
    {"ballbearing", "entrainment_floor", D, SPALL_DIM_SPEED, OFF(ballbearing.entrainment_floor), "0.5 m/s",
     0, 1e3, MINO, NULL, NULL, "floor on the rolling (entrainment) speed in the slide-to-roll ratio",
     "chosen: keeps the traction finite at rest", NULL},
    {"ballbearing", "gyroscopic", B, NODIM, OFF(ballbearing.gyroscopic), "true", 0, 0, 0, NULL, NULL,
     "react each ball's gyroscopic moment by transverse traction at its contacts", NULL, NULL},
    {"ballbearing", "moment_x", D, NODIM, OFF(ballbearing.moment_x), "0", -1e6, 1e6, 0, NULL, NULL,
     "moment on the inner ring about x, N m", NULL, NULL},
    {"ballbearing", "moment_y", D, NODIM, OFF(ballbearing.moment_y), "0", -1e6, 1e6, 0, NULL, NULL,
     "moment on the inner ring about y, N m", NULL, NULL},
    {"ballbearing", "cage", B, NODIM, OFF(ballbearing.cage), "false", 0, 0, 0, NULL, NULL,
     "model the cage: a rigid ring with pockets (clearance, contact stiffness)", NULL, NULL},
    {"ballbearing", "cage_mass", D, SPALL_DIM_MASS, OFF(ballbearing.cage_mass), "0.1 kg", 0, 1e3, MINO,
     NULL, NULL, "cage mass (its inertia is m r_p^2)", "chosen", NULL},
    {"ballbearing", "cage_clearance", D, SPALL_DIM_LENGTH, OFF(ballbearing.cage_clearance), "0.1 mm", 0,
     0.01, 0, NULL, "mm", "pocket clearance along the pitch circle", "chosen", NULL},
    {"ballbearing", "cage_stiffness", D, SPALL_DIM_STIFFNESS, OFF(ballbearing.cage_stiffness), "1e7 N/m",
     0, 1e12, 0, NULL, NULL, "ball-pocket contact stiffness", "chosen", NULL},
    {"ballbearing", "cage_damping", D, SPALL_DIM_DAMPING, OFF(ballbearing.cage_damping), "20 N*s/m", 0,
     1e6, 0, NULL, NULL, "ball-pocket contact damping", "chosen", NULL},
    {"ballbearing", "ball_outputs", B, NODIM, OFF(ballbearing.ball_outputs), "false", 0, 0, 0, NULL, NULL,
     "per-ball channels (Qi, Qo, alpha_i, alpha_o, w_orb, slip_i, slip_o) for every ball, not only ball 1",
     NULL, NULL},

    {"ballbearing", "tilt_fixed", B, NODIM, OFF(ballbearing.tilt_fixed), "false", 0, 0, 0, NULL, NULL,
     "hold the inner-ring tilts at zero (a shaft on two bearings; the quasi-static solver's assumption)",
     NULL, NULL},

    /* ---- [defect] (repeatable; offsets into spall_case_defect) */
    {"defect", "race", E, NODIM, DOFF(race), "outer", 0, 0, 0, race_names, NULL,
     "where the defect is: inner race (rotates with the shaft), outer race, or a rolling element",
     NULL, NULL},
    {"defect", "width", D, SPALL_DIM_LENGTH, DOFF(width), NULL, 0, 0.5, MINO | SPALL_KEY_REQUIRED, NULL,
     "mm", "width W along the race (required)", "seed 000 uses 0.5, 1 and 2 mm", NULL},
    {"defect", "depth", D, SPALL_DIM_LENGTH, DOFF(depth), "inf", 0, INF, MINO | SPALL_KEY_ALLOW_INF,
     NULL, "mm", "depth H; inf = deeper than the element can reach (the seed 000 assumption)", NULL, NULL},
    {"defect", "angle", D, SPALL_DIM_ANGLE, DOFF(angle), "0 deg", -2 * PI, 2 * PI, 0, NULL, "deg",
     "angular position of the (first) defect from +x (inner race: at t = 0)",
     "seed 000 uses 0, 10, 30 and 90 deg", NULL},
    {"defect", "count", I, CNT, DOFF(count), "1", 1, SPALL_CASE_MAX_ANGLES, 0, NULL, NULL,
     "number of identical defects in this section", "seed 000 uses one to three", NULL},
    {"defect", "spacing", E, NODIM, DOFF(spacing), "uniform", 0, 0, 0, spacing_names, NULL,
     "placement of count > 1 defects: explicit (angles), uniform (360/count apart) or random (seed)",
     NULL, NULL},
    {"defect", "angles", A, SPALL_DIM_ANGLE, DOFF(angles), NULL, -2 * PI, 2 * PI, 0, NULL, "deg",
     "explicit spacing: offset of each defect from angle, comma-separated (seed 000's theta^n); "
     "a unit after the last entry applies to the bare ones",
     NULL, NULL},
    {"defect", "seed", I, CNT, DOFF(seed), "1", 0, 2147483647.0, 0, NULL, NULL,
     "random spacing: seed of the generator (same seed, same angles)", "chosen", NULL},
    {"defect", "profile", E, NODIM, DOFF(profile), "rectangular", 0, 0, 0, profile_names, NULL,
     "depth profile along the race (Moazen Ahmadi, Petersen & Howard 2015); other than rectangular needs drop = finite-size",
     NULL, NULL},
    {"defect", "drop", E, NODIM, DOFF(drop), "seed000", 0, 0, 0, drop_names, NULL,
     "how the element's drop is computed: seed000 = (D/2)(1-cos(W/D)) (eq. 15), chord = flat race, "
     "curvature = race-curvature corrected (geometry derived), finite-size = profile envelope (Moazen Ahmadi et al. 2015)",
     NULL, NULL},

    /* ---- [housing] (rotor.model = housing; the shaft is rotor.mass, rotor.damping is the
     *      bearing damping between shaft and housing, rotor.stiffness_x/y and damping_x/y
     *      a shaft support to ground; docs/parts/housing.md) */
    {"housing", "pedestal_mass", D, SPALL_DIM_MASS, OFF(housing.pedestal_mass), "0.41 kg", 0, 1e6, MINO,
     NULL, NULL, "mass m_p of the housing (pedestal) and outer ring",
     "inferred: fitted so that the linearised model (H7018C, F_r = 1000 N, rotor.mass = 0.6 kg) has seed 003 f_el = 593.1 Hz "
     "for k_p = 15e6 N/m (docs/parts/housing.md)", NULL},
    {"housing", "pedestal_stiffness_x", D, SPALL_DIM_STIFFNESS, OFF(housing.pedestal_stiffness_x),
     "15e6 N/m", 0, 1e13, MINO, NULL, NULL, "pedestal stiffness to ground k_p along x", "seed 003: k_py = 15e6 N/m", NULL},
    {"housing", "pedestal_stiffness_y", D, SPALL_DIM_STIFFNESS, OFF(housing.pedestal_stiffness_y),
     "15e6 N/m", 0, 1e13, MINO, NULL, NULL, "pedestal stiffness to ground k_p along y", "seed 003: k_pz = 15e6 N/m", NULL},
    {"housing", "pedestal_damping_ratio", D, NODIM, OFF(housing.pedestal_damping_ratio), "0.05", 0, 10, 0,
     NULL, NULL, "pedestal damping c_p = 2 zeta sqrt(k_p m_p)",
     "chosen (seed 003 gives no pedestal damping; a placeholder in the usual 2-5 % range)", NULL},
    {"housing", "sensor_frequency", D, SPALL_DIM_FREQUENCY, OFF(housing.sensor_frequency), "4624 Hz", 0,
     1e7, MINO, NULL, "kHz", "frequency of the high-frequency resonator (sensor/structure mode) on a rigid base",
     "chosen: the dominant line of seed 003's measured spectrum (4624 Hz)", NULL},
    {"housing", "sensor_mass", D, SPALL_DIM_MASS, OFF(housing.sensor_mass), "0.05 kg", 0, 1e6, MINO, NULL,
     NULL, "resonator mass m_r (k_r = m_r (2 pi f_r)^2)",
     "chosen (Sawalhi & Randall's unit mass was not retrieved; lighter keeps f_r near its nominal value)", NULL},
    {"housing", "sensor_damping_ratio", D, NODIM, OFF(housing.sensor_damping_ratio), "0.05", 0, 10, 0,
     NULL, NULL, "resonator damping ratio", "chosen (placeholder zeta = 0.05; Sawalhi & Randall 2008 give no value)", NULL},
    {"housing", "slip", D, NODIM, OFF(housing.slip), "0", 0, 0.2, 0, NULL, NULL,
     "random slip: standard deviation of each element's arrival, as a fraction of the element spacing "
     "(redrawn every cage revolution, uniform)",
     "Sawalhi & Randall 2008: about 0.01-0.02", NULL},
    {"housing", "slip_seed", I, CNT, OFF(housing.slip_seed), "1", 0, 2147483647.0, 0, NULL, NULL,
     "seed of the slip offsets (same seed, same offsets)", "chosen", NULL},
    {"housing", "speed_fluctuation", D, NODIM, OFF(housing.speed_fluctuation), "0", 0, 0.5, 0, NULL, NULL,
     "speed fluctuation amplitude A: speed = mean (1 + A sin(2 pi f t)); over 0 <= t <= 1/(4 f) a run-up "
     "from the mean to (1 + A) times it. The outputs shaft_angle (rev) and tach (1 over the first quarter of "
     "every revolution, else 0) give the angle to order tracking (spall analyze DIR --tach tach --ppr 1)",
     NULL, NULL},
    {"housing", "speed_fluctuation_frequency", D, SPALL_DIM_FREQUENCY, OFF(housing.speed_fluctuation_frequency),
     "0", 0, 1e5, 0, NULL, NULL, "speed fluctuation frequency f; 0 = none", NULL, NULL},
    {"housing", "noise_snr", D, NODIM, OFF(housing.noise_snr), "inf", -100, INF, SPALL_KEY_ALLOW_INF, NULL,
     NULL, "measurement noise on the sensor channel: signal-to-noise ratio in dB (white Gaussian); inf = none",
     NULL, NULL},
    {"housing", "noise_rms", D, SPALL_DIM_ACCELERATION, OFF(housing.noise_rms), "0", 0, 1e9, 0, NULL, NULL,
     "measurement noise as a fixed level: standard deviation of white Gaussian noise on the sensor channel "
     "(the same sensor on healthy and damaged bearings); 0 = use noise_snr; not together with noise_snr",
     NULL, NULL},
    {"housing", "noise_seed", I, CNT, OFF(housing.noise_seed), "1", 0, 2147483647.0, 0, NULL, NULL,
     "seed of the noise generator (GSL mt19937)", "chosen", NULL},
    {"housing", "sensor_sample_rate", D, SPALL_DIM_FREQUENCY, OFF(housing.sensor_sample_rate), "0", 0, 1e9, 0,
     NULL, "kHz", "sample rate of the sensor channel (decimated from solver.sample_rate); 0 = no decimation",
     NULL, NULL},
    {"housing", "antialias", E, NODIM, OFF(housing.antialias), "zero-phase", 0, 0, 0, antialias_names, NULL,
     "anti-alias filter before decimation: zero-phase (linear-phase FIR, delay removed), causal (same FIR, "
     "delay kept) or none",
     NULL, NULL},

    /* ---- [solver] */
    {"solver", "integrator", S, NODIM, OFF(solver.integrator), "rk4", 0, 0, 0, NULL, NULL,
     "integrator by name (from the integrator registry)", "seed 000: classic RK4", NULL},
    {"solver", "steps_per_period", I, CNT, OFF(solver.steps_per_period), "1000", 1, 1e9, 0, NULL, NULL,
     "fixed step = period / steps_per_period", "seed 000: h = T_vc/1000", NULL},
    {"solver", "step", D, SPALL_DIM_TIME, OFF(solver.step), "0", 0, 1, 0, NULL, "us",
     "fixed step (initial step for adaptive integrators); 0 = use steps_per_period", NULL, NULL},
    {"solver", "rtol", D, NODIM, OFF(solver.rtol), "1e-8", 0, 1, MINO | MAXO, NULL, NULL,
     "relative tolerance of adaptive integrators", "chosen", NULL},
    {"solver", "atol", D, SPALL_DIM_LENGTH, OFF(solver.atol), "1e-12", 0, 1, MINO, NULL, NULL,
     "absolute tolerance of adaptive integrators, on displacements (state units)", "chosen", NULL},
    {"solver", "periods", I, CNT, OFF(solver.periods), "500", 1, 1e9, 0, NULL, NULL,
     "periods integrated (seed 000's N_t)", "seed 000: N_t = 500", NULL},
    {"solver", "transient_periods", I, CNT, OFF(solver.transient_periods), "450", 0, 1e9, 0, NULL, NULL,
     "periods discarded as transient before results are kept", "seed 000 keeps periods 450-499", NULL},
    {"solver", "duration", D, SPALL_DIM_TIME, OFF(solver.duration), "0", 0, 1e6, 0, NULL, NULL,
     "simulated time, instead of periods; 0 = use periods", NULL, NULL},
    {"solver", "transient", D, SPALL_DIM_TIME, OFF(solver.transient), "0", 0, 1e6, 0, NULL, NULL,
     "time discarded as transient, instead of transient_periods; 0 = use transient_periods", NULL, NULL},
    {"solver", "sample_rate", D, SPALL_DIM_FREQUENCY, OFF(solver.sample_rate), "0", 0, 1e9, 0, NULL,
     "kHz", "output sample rate (dense output); 0 = one sample per step", NULL, NULL},
    {"solver", "period", E, NODIM, OFF(solver.period), "ballpass", 0, 0, 0, period_names, NULL,
     "what one period is: ballpass (T_vc = 1/(Z f_c)), shaft or cage", "seed 000: T_vc", NULL},
    {"solver", "max_steps", I, CNT, OFF(solver.max_steps), "0", 0, 2147483647.0, 0, NULL, NULL,
     "limit on integrator steps; 0 = none", NULL, NULL},
    {"solver", "stop_at_discontinuities", B, NODIM, OFF(solver.stop_at_discontinuities), "false", 0, 0,
     0, NULL, NULL,
     "fixed-step integrators also step onto defect edges (adaptive ones always do)",
     "seed 000 integrates across them", NULL},
    {"solver", "min_step", D, NODIM, OFF(solver.min_step), "1e-12", 0, 1e-3, MINO, NULL, NULL,
     "adaptive integrators: smallest step the controller may choose, as a fraction of solver.period; "
     "below it the run ends (exit 1)",
     "chosen: 3600x below the smallest step measured in converging runs (3.6e-9 periods)", NULL},
    {"solver", "max_steps_per_period", D, NODIM, OFF(solver.max_steps_per_period), "1e5", 1, 1e12, 0, NULL,
     NULL,
     "adaptive integrators: step budget (accepted + rejected) per period; at time t the run may have "
     "taken max_steps_per_period x (t / period + 10) steps, and ends (exit 1) when it has used them",
     "chosen: 50x the most steps per period of the examples (about 1700)", NULL},
    {"solver", "max_wall", D, SPALL_DIM_TIME, OFF(solver.max_wall), "0", 0, 1e9, 0, NULL, NULL,
     "wall-time budget of the integration; spent, the run ends (exit 1); 0 = none", NULL, NULL},
    {"solver", "kink_landing", B, NODIM, OFF(solver.kink_landing), "true", 0, 0, 0, NULL, NULL,
     "adaptive integrators end a step on the next contact onset the model predicts "
     "(ode.next_kink); false: they step across it (other steps, other bits)",
     "chosen: landing keeps the error within [0.1, 30] rtol (test_rotor2dof)", NULL},
    {"solver", "kink_memory", B, NODIM, OFF(solver.kink_memory), "true", 0, 0, 0, NULL, NULL,
     "adaptive integrators start the step after a contact onset or loss from the step that "
     "followed the last one of that kind; false: from the free-flight step (more rejections, "
     "other bits)",
     "chosen: under 60 % of the rejections without it (test_rotor2dof)", NULL},
    {"solver", "fused", B, NODIM, OFF(solver.fused), "true", 0, 0, 0, NULL, NULL,
     "use the model's fused kernel of the integrator when it has one (rotor2dof: rk4, dopri5); "
     "false: the generic stepper, the same bits, slower (for comparisons)", NULL, NULL},

    /* ---- [output] */
    {"output", "timeseries", B, NODIM, OFF(output.timeseries), "true", 0, 0, 0, NULL, NULL,
     "write the time series", NULL, NULL},
    {"output", "contact_forces", B, NODIM, OFF(output.contact_forces), "false", 0, 0, 0, NULL, NULL,
     "also write the contact force of every element", NULL, NULL},
    {"output", "mat", B, NODIM, OFF(output.mat), "true", 0, 0, 0, NULL, NULL,
     "write a MATLAB .mat file", NULL, NULL},
    {"output", "csv", B, NODIM, OFF(output.csv), "true", 0, 0, 0, NULL, NULL, "write CSV files", NULL, NULL},
    {"output", "plots", B, NODIM, OFF(output.plots), "false", 0, 0, 0, NULL, NULL,
     "draw plots", NULL, NULL},
    {"output", "poincare", E, NODIM, OFF(output.poincare), "auto", 0, 0, 0, poincare_names, NULL,
     "Poincaré sampling period; auto = solver.period", NULL, NULL},

    /* ---- [crb] (rotor.model = crb; include/spall/crb.h) */
    {"crb", "shaft_mass", D, SPALL_DIM_MASS, OFF(crb.shaft_mass), "2 kg", 0, 1e6, MINO, NULL, NULL,
     "mass of the shaft and inner ring", "chosen", NULL},
    {"crb", "housing_mass", D, SPALL_DIM_MASS, OFF(crb.housing_mass), "4 kg", 0, 1e6, MINO, NULL, NULL,
     "mass of the housing and outer ring", "chosen", NULL},
    {"crb", "housing_stiffness", D, SPALL_DIM_STIFFNESS, OFF(crb.housing_stiffness), "15e6 N/m", 0, 1e13, 0,
     NULL, NULL, "stiffness of the housing to ground (x and y)", "seed 003 pedestal k_py = k_pz = 15e6 N/m", NULL},
    {"crb", "housing_damping_ratio", D, NODIM, OFF(crb.housing_damping_ratio), "0.05", 0, 10, 0, NULL, NULL,
     "damping ratio of the housing on its ground spring", "chosen", NULL},
    {"crb", "resonator_mass", D, SPALL_DIM_MASS, OFF(crb.resonator_mass), "0.05 kg", 0, 1e6, MINO, NULL, NULL,
     "mass of the high-frequency resonator sprung from the housing (x and y)", "chosen", NULL},
    {"crb", "resonator_frequency", D, SPALL_DIM_FREQUENCY, OFF(crb.resonator_frequency), "6 kHz", 0, 1e6, MINO,
     NULL, "kHz", "natural frequency of the resonator on the fixed housing",
     "chosen (Sawalhi & Randall 2008 use a kHz-range mode)", NULL},
    {"crb", "resonator_damping_ratio", D, NODIM, OFF(crb.resonator_damping_ratio), "0.05", 0, 10, 0, NULL, NULL,
     "damping ratio of the resonator", "chosen", NULL},
    {"crb", "contact_damping", D, SPALL_DIM_DAMPING, OFF(crb.contact_damping), "200 N*s/m", 0, 1e8, 0, NULL, NULL,
     "normal damping of each roller-race contact while in contact (above contact_damping_ramp)", "chosen", NULL},
    {"crb", "contact_damping_ramp", D, SPALL_DIM_LENGTH, OFF(crb.contact_damping_ramp), "1 um", 0, 1e-3, 0, NULL,
     "um", "penetration over which the contact damping grows from 0 as (pen / ramp)^(10/9), so that the "
     "contact force starts from zero at first touch; 0 = viscous from first touch (a force step of "
     "contact_damping times the approach speed)",
     "Hunt & Crossley (1975) for the form; the 1 um (about a loaded roller's deflection) is chosen", NULL},
    {"crb", "traction", S, NODIM, OFF(crb.traction), "illustrative-a", 0, 0, 0, NULL, NULL,
     "traction curve mu(s) by name (traction.h; s = slide-to-roll ratio); none = frictionless",
     "the illustrative sets are constructed (chosen), not Niu's", NULL},
    {"crb", "traction_scale", D, NODIM, OFF(crb.traction_scale), "1", 0, 1e6, 0, NULL, NULL,
     "factor on mu (large = nearly infinite traction)", "chosen", NULL},
    {"crb", "cage", B, NODIM, OFF(crb.cage), "true", 0, 0, 0, NULL, NULL,
     "model the cage, driving the rollers through pocket contacts", NULL, NULL},
    {"crb", "cage_inertia", D, NODIM, OFF(crb.cage_inertia), "2e-5", 0, 1e3, MINO, NULL, NULL,
     "polar moment of inertia of the cage, kg m^2 (a bare SI number)", "chosen", NULL},
    {"crb", "pocket_clearance", D, SPALL_DIM_LENGTH, OFF(crb.pocket_clearance), "0.1 mm", 0, 0.1, 0, NULL, "mm",
     "circumferential gap between a roller and each side of its pocket", "chosen", NULL},
    {"crb", "pocket_stiffness", D, SPALL_DIM_STIFFNESS, OFF(crb.pocket_stiffness), "1e6 N/m", 0, 1e12, 0, NULL,
     NULL, "pocket contact stiffness", "chosen", NULL},
    {"crb", "pocket_damping", D, SPALL_DIM_DAMPING, OFF(crb.pocket_damping), "20 N*s/m", 0, 1e8, 0, NULL, NULL,
     "pocket contact damping", "chosen", NULL},
    {"crb", "finite_size", B, NODIM, OFF(crb.finite_size), "true", 0, 0, 0, NULL, NULL,
     "roller defect: search the contact on the roller surface (notch edges); false = line of centres only",
     "seed 001 (after Moazen Ahmadi et al. 2015)", NULL},
    {"crb", "force_direction", B, NODIM, OFF(crb.force_direction), "true", 0, 0, 0, NULL, NULL,
     "roller defect: the edge force acts along the race normal at the edge (tangential part and moment); "
     "false = along the line of centres", "seed 001", NULL},
    {"crb", "start_rolling", B, NODIM, OFF(crb.start_rolling), "true", 0, 0, 0, NULL, NULL,
     "start rollers and cage at the pure-rolling speeds; false = at rest", NULL, NULL},
    /* ---- [vehicle], [track], [wheel]: model trb-vehicle (seed 002) */
    {"vehicle", "detailed_box", I, CNT, OFF(vehicle.detailed_box), "1", 1, 8, 0, NULL, NULL,
     "axle box carrying the detailed TRB (1 = front wheelset, left; 2 = front right; ...)",
     "the other seven are simple bodies on linear bearing springs", NULL},
    {"vehicle", "roller_release", E, NODIM, OFF(vehicle.roller_release), "derived", 0, 0, 0, release_names,
     NULL, "roller-defect release: derived = roller sag +- race sag (geometry derived), ring = seed 002's ring sag",
     "derived geometry (seed 002 gives the ring form only)", NULL},
    {"track", "irregularity", E, NODIM, OFF(track.irregularity), "none", 0, 0, 0, irregularity_names, NULL,
     "track irregularity spectrum (vertical, alignment, cross-level, gauge; both rails)",
     "seed 002 uses german-high", NULL},
    {"track", "method", E, NODIM, OFF(track.method), "fft", 0, 0, 0, track_method_names, NULL,
     "synthesis: inverse FFT (FFTW) or random-phase cosine sum (Zhai, Vehicle-Track Coupled Dynamics)", NULL, NULL},
    {"track", "seed", I, CNT, OFF(track.seed), "1", 0, 2147483647.0, 0, NULL, NULL,
     "seed of the random phases (same seed, same track)", "chosen", NULL},
    {"track", "lambda_min", D, SPALL_DIM_LENGTH, OFF(track.lambda_min), "1 m", 0.01, 1000, 0, NULL, NULL,
     "shortest irregularity wavelength kept", "chosen (band 1-80 m)", NULL},
    {"track", "lambda_max", D, SPALL_DIM_LENGTH, OFF(track.lambda_max), "80 m", 0.02, 10000, 0, NULL, NULL,
     "longest irregularity wavelength kept", "chosen (band 1-80 m)", NULL},
    {"track", "dx", D, SPALL_DIM_LENGTH, OFF(track.dx), "0.05 m", 0.001, 10, 0, NULL, NULL,
     "spacing of the synthesised track grid (linear interpolation between points)", "chosen", NULL},
    {"track", "flexible", B, NODIM, OFF(track.flexible), "false", 0, 0, 0, NULL, NULL,
     "false: rigid track; true: a 200 kg rail mass on 1.5e8 N/m, 1.2e5 N s/m pad/ballast springs under each wheel",
     "chosen (no track data in seed 002)", NULL},
    {"wheel", "flat", E, NODIM, OFF(wheel.flat), "none", 0, 0, 0, flat_names, NULL,
     "wheel flat on the detailed box's wheel: none, new (chord), old (worn, cosine) (Wu & Thompson, J. Sound Vib. 251 (2002) 115)", NULL, NULL},
    {"wheel", "flat_depth", D, SPALL_DIM_LENGTH, OFF(wheel.flat_depth), "0.1 mm", 0, 0.01, MINO, NULL, "mm",
     "wheel-flat depth d", "seed 002: 0.1 mm", NULL},
    {"wheel", "flat_length", D, SPALL_DIM_LENGTH, OFF(wheel.flat_length), "90 mm", 0, 1, MINO, NULL, "mm",
     "old-flat length L (>= pi sqrt(2 R d)); a new flat's length is its chord", "seed 002: 90 mm", NULL},
    {"wheel", "conicity", D, NODIM, OFF(wheel.conicity), "0.1", 0, 1, 0, NULL, NULL,
     "equivalent conicity of the wheel profile (linear creep model)", "chosen (range 0.05-0.3)", NULL},
};
const size_t spall_case_n_keys_ = sizeof spall_case_keys_ / sizeof spall_case_keys_[0];

/* The built-in default case (spall_case_default). Every number is from seed 000
 * (Zhao, Yin & Wang 2019), Table 1, and its solver protocol. */
const char spall_case_default_text_[] =
    "; spall built-in default case: seed 000 (Zhao, Yin & Wang, J. Mech. Sci. Technol. 33 (2019))\n"
    "; SKF 6002 at 12000 rpm with one 1 mm defect on the outer race at 0 deg (in the load zone).\n"
    "; Parameters: seed 000 Table 1 (= Rafsanjani et al. 2009); see docs/case-format.md.\n"
    "\n"
    "[bearing]\n"
    "name = 6002                       ; Z = 9, D = 4.7625 mm, d_m = 23.5 mm\n"
    "clearance = 20 um                 ; u, Table 1\n"
    "contact_stiffness = 7.055e9 N/m^1.5 ; K, Table 1 (f = 0.52 gives 7.206e9 by Hertz theory)\n"
    "\n"
    "[rotor]\n"
    "mass = 0.6 kg                     ; M, Table 1\n"
    "damping = 200 N*s/m               ; C, Table 1\n"
    "\n"
    "[operating]\n"
    "speed = 12000 rpm                 ; inner ring, f_i = 200 Hz\n"
    "radial_load = 6 N                 ; F_r along +x, Table 1 (gravity absorbed)\n"
    "\n"
    "[defect]\n"
    "race = outer\n"
    "width = 1 mm                      ; W, seed 000 section 4 (0.5, 1, 2 mm)\n"
    "angle = 0 deg                     ; at the load line\n"
    "\n"
    "[solver]\n"
    "integrator = rk4                  ; seed 000: classic fourth-order Runge-Kutta\n"
    "steps_per_period = 1000           ; h = T_vc/1000\n"
    "periods = 500                     ; N_t\n"
    "transient_periods = 100           ; keep periods 100-499 (chosen): seed 000 keeps 450-499 (N_q)\n"
    "                                  ; for its plots; the diagnosis analyses the last 2^17 samples\n"
    "                                  ; (0.183 s): a 5.47 Hz envelope-spectrum bin\n";
