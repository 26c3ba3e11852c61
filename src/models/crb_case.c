/* spall: the crb model built from a case file (see include/spall/crb.h).
 * Geometry from the resolved bearing (bearing.type must be cylindrical-roller); bodies,
 * cage, traction and the defect switches from [crb]; the roller defect from a [defect]
 * section with race = element (roller 1; width = L along the roller surface, depth = H,
 * angle = the notch centre's angle on the roller at t = 0 from the roller's outward
 * radial line). Speeds: operating.speed on the inner ring (an outer-ring drive is not
 * modelled). */
#include <math.h>
#include <string.h>

#include "spall/case.h"
#include "spall/crb.h"

spall_status spall_crb_create_from_case(const struct spall_case *cc, const spall_bearing *b, spall_model *m)
{
    const spall_case *c = cc;
    const spall_case_crb *k = &c->crb;
    spall_crb_params p;
    if (c->operating.rotating_ring != SPALL_RING_INNER)
        return SPALL_ERROR(SPALL_EINVAL, "crb: operating.rotating_ring = outer is not modelled; use inner");
    if (c->operating.axial_load != 0.0)
        return SPALL_ERROR(SPALL_EINVAL, "crb: operating.axial_load = %g N: the crb model is radial only; use 0",
                           c->operating.axial_load);
    spall_status st = spall_crb_params_from_bearing(b, spall_case_shaft_speed(c), &p);
    if (st) return st;
    if (c->bearing.line_stiffness > 0) p.k_line = c->bearing.line_stiffness;
    if (c->bearing.contact_exponent > 0 && fabs(c->bearing.contact_exponent - 10.0 / 9.0) > 1e-9)
        return SPALL_ERROR(SPALL_EINVAL, "crb: bearing.contact_exponent = %g: the crb model uses Palmgren's 10/9",
                           c->bearing.contact_exponent);
    p.fr = c->operating.radial_load;
    p.load_angle = c->operating.load_angle;
    p.shaft_mass = k->shaft_mass;
    p.housing_mass = k->housing_mass;
    p.housing_k = k->housing_stiffness;
    p.housing_c = 2.0 * k->housing_damping_ratio * sqrt(k->housing_stiffness * k->housing_mass);
    p.res_mass = k->resonator_mass;
    double wr = 2.0 * M_PI * k->resonator_frequency;
    p.res_k = k->resonator_mass * wr * wr;
    p.res_c = 2.0 * k->resonator_damping_ratio * sqrt(p.res_k * p.res_mass);
    p.c_contact = k->contact_damping;
    p.c_ramp = k->contact_damping_ramp;
    const spall_traction_curve *tc = NULL;
    if ((st = spall_traction_find(k->traction, &tc))) return st;
    p.traction = *tc;
    p.traction_scale = k->traction_scale;
    p.cage = k->cage;
    p.cage_inertia = k->cage_inertia;
    p.pocket_clearance = k->pocket_clearance;
    p.pocket_k = k->pocket_stiffness;
    p.pocket_c = k->pocket_damping;
    p.finite_size = k->finite_size;
    p.force_direction = k->force_direction;
    p.start_rolling = k->start_rolling;
    p.all_rollers = c->output.contact_forces;
    for (int i = 0; i < c->defect_count; i++) {
        const spall_case_defect *d = &c->defects[i];
        if (d->race != SPALL_CASE_RACE_ELEMENT)
            return SPALL_ERROR(SPALL_EINVAL,
                               "crb: defect %d (line %d) is on the %s race; the crb model carries roller "
                               "defects only (race = element)", i + 1, d->header_line,
                               d->race == SPALL_CASE_RACE_INNER ? "inner" : "outer");
        if (p.defect || d->count != 1)
            return SPALL_ERROR(SPALL_EINVAL, "crb: one roller defect (on roller 1) is supported; got more (defect %d)",
                               i + 1);
        if (d->profile != SPALL_PROFILE_RECTANGULAR)
            return SPALL_ERROR(SPALL_EINVAL, "crb: defect %d: only the rectangular notch is modelled", i + 1);
        p.defect = 1;
        p.defect_width = d->width;
        p.defect_depth = d->depth;
        p.defect_phase = d->angle;
    }
    return spall_crb_create(&p, m);
}
