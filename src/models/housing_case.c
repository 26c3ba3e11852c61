/* spall: the housing model built from a case file (see include/spall/housing.h).
 * Geometry, contact stiffness and pure-rolling speeds come from the bearing (as in
 * rotor2dof); the shaft from [rotor]; pedestal, resonator, slip and speed fluctuation from
 * [housing]; defects from the [defect] sections through the shared expansion
 * (defect_case.c). The sensor-channel keys of [housing] (noise, sample rate, anti-alias)
 * are output-stage options: see spall_sensor_opts_from_case (sensor.h). */
#include <math.h>
#include <string.h>

#include "models/defect_windows_impl.h"
#include "models/model_util_impl.h"
#include "spall/case.h"
#include "spall/housing.h"

spall_status spall_housing_create_from_case(const struct spall_case *cc, const spall_bearing *b,
                                            spall_model *m)
{
    const spall_case *c = cc;
    spall_housing_params p;
    double w = spall_case_shaft_speed(c);
    double wi = c->operating.rotating_ring == SPALL_RING_OUTER ? 0.0 : w;
    double wo = c->operating.rotating_ring == SPALL_RING_OUTER ? w : 0.0;
    double K, n_law;
    spall_status sk = spall_model_case_stiffness(c, b, &K, &n_law);
    if (sk) return sk;
    spall_status st =
        spall_housing_params_from_bearing(b, wi, wo, K, &p);
    if (st) return st;
    if (n_law > 0) p.n = n_law;
    if (c->bearing.contact_exponent > 0) p.n = c->bearing.contact_exponent;
    if (c->rotor.friction != 0.0)
        return SPALL_ERROR(SPALL_EINVAL,
                           "rotor.friction = %g: the housing model has no friction; use 0 or the "
                           "rotor2dof model",
                           c->rotor.friction);
    if (c->operating.axial_load != 0.0)
        return SPALL_ERROR(SPALL_EINVAL,
                           "operating.axial_load = %g N: the housing model is radial only; use 0",
                           c->operating.axial_load);
    p.ms = c->rotor.mass;
    p.cb = c->rotor.damping;
    p.ks_x = c->rotor.stiffness_x;
    p.ks_y = c->rotor.stiffness_y;
    p.cs_x = c->rotor.damping_x;
    p.cs_y = c->rotor.damping_y;
    p.ecc = c->rotor.eccentricity;
    p.gravity = c->rotor.gravity;
    p.fr = c->operating.radial_load;
    p.load_angle = c->operating.load_angle;
    p.element_forces = c->output.contact_forces;
    const spall_case_housing *h = &c->housing;
    p.mp = h->pedestal_mass;
    p.kp_x = h->pedestal_stiffness_x;
    p.kp_y = h->pedestal_stiffness_y;
    p.zeta_p = h->pedestal_damping_ratio;
    p.f_res = h->sensor_frequency;
    p.mr = h->sensor_mass;
    p.zeta_r = h->sensor_damping_ratio;
    p.slip = h->slip;
    p.slip_seed = (unsigned long)h->slip_seed;
    p.speed_amp = h->speed_fluctuation;
    p.speed_freq = h->speed_fluctuation_frequency;
    if (p.speed_amp > 0 && p.speed_freq <= 0)
        return SPALL_ERROR(
            SPALL_EINVAL,
            "housing.speed_fluctuation = %g needs housing.speed_fluctuation_frequency > 0",
            p.speed_amp);
    st = spall_dwin_case_defects(c, p.d, p.r_inner, p.r_outer, p.defects, &p.n_defects);
    if (st) return st;
    return spall_housing_create(&p, b, m);
}
