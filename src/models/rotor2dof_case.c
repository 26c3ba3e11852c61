/* spall: the 2-DOF rotor built from a case file (see include/spall/rotor2dof.h).
 * Geometry and contact stiffness come from the bearing; speeds are pure-rolling
 * kinematics (seed 000 eq. 1); defects are expanded from their [defect] sections
 * (count, explicit/uniform/random spacing with a reproducible GSL generator). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "models/defect_windows_impl.h"
#include "models/model_util_impl.h"
#include "spall/case.h"
#include "spall/contact.h"
#include "spall/rotor2dof.h"

spall_status spall_rotor2dof_params_from_bearing(const spall_bearing *b, double omega_i,
                                                 double omega_o, double K_override,
                                                 spall_rotor2dof_params *p)
{
    spall_rotor2dof_params_seed000(p);
    if (b->kind != SPALL_BEARING_DEEP_GROOVE_BALL && b->kind != SPALL_BEARING_ANGULAR_CONTACT_BALL &&
        b->kind != SPALL_BEARING_CYLINDRICAL_ROLLER)
        return SPALL_ERROR(SPALL_EINVAL,
                           "rotor2dof models a single-row radial bearing; '%s' is a %s (use a "
                           "tapered-roller model)", b->name, spall_bearing_kind_str(b->kind));
    p->z = b->z;
    p->d = b->d;
    double gamma = b->d * cos(b->alpha) / b->dm;
    p->r_inner = 0.5 * (b->dm - b->d);
    p->r_outer = 0.5 * (b->dm + b->d);
    p->clearance = b->clearance;
    p->omega_i = omega_i;
    p->omega_o = omega_o;
    p->omega_c = 0.5 * (omega_i * (1.0 - gamma) + omega_o * (1.0 + gamma));
    p->omega_b = b->dm / (2.0 * b->d) * (1.0 - gamma * gamma) * fabs(omega_i - omega_o);
    if (K_override > 0) {
        p->K = K_override;
    } else {
        spall_contact_stiffness ks;
        spall_status st = spall_contact_stiffness_compute(b, NULL, b->alpha, &ks);
        if (st) return st;
        p->K = ks.k;
        p->n = ks.n;
    }
    return SPALL_OK;
}

spall_status spall_rotor2dof_create_from_case(const struct spall_case *cc, const spall_bearing *b,
                                              spall_model *m)
{
    const spall_case *c = cc;
    spall_rotor2dof_params p;
    double w = spall_case_shaft_speed(c); /* train_speed / wheel_radius when given */
    double wi = c->operating.rotating_ring == SPALL_RING_OUTER ? 0.0 : w;
    double wo = c->operating.rotating_ring == SPALL_RING_OUTER ? w : 0.0;
    double K, n_law;
    spall_status sk = spall_model_case_stiffness(c, b, &K, &n_law);
    if (sk) return sk;
    spall_status st = spall_rotor2dof_params_from_bearing(b, wi, wo, K, &p);
    if (st) return st;
    if (n_law > 0) p.n = n_law;
    if (c->bearing.contact_exponent > 0) p.n = c->bearing.contact_exponent;
    p.mass = c->rotor.mass;
    p.damping = c->rotor.damping;
    p.kx = c->rotor.stiffness_x;
    p.ky = c->rotor.stiffness_y;
    p.cx = c->rotor.damping_x;
    p.cy = c->rotor.damping_y;
    p.ecc = c->rotor.eccentricity;
    p.gravity = c->rotor.gravity;
    p.mu = c->rotor.friction;
    p.fr = c->operating.radial_load;
    p.load_angle = c->operating.load_angle;
    p.element_forces = c->output.contact_forces;
    if (c->operating.axial_load != 0.0)
        return SPALL_ERROR(SPALL_EINVAL,
                           "operating.axial_load = %g N: the rotor2dof model is radial only (seed "
                           "000); use 0, or a model with axial degrees of freedom", c->operating.axial_load);
    st = spall_dwin_case_defects(c, p.d, p.r_inner, p.r_outer, p.defects, &p.n_defects);
    if (st) return st;
    return spall_rotor2dof_create(&p, m);
}
