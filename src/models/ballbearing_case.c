/* spall: the seed-003 ball-bearing model built from a case file (include/spall/ballbearing.h).
 * [bearing] gives the geometry, [operating] the speed and loads, [ballbearing] the rings,
 * pedestal, traction and cage, [defect] sections the race defects (inner or outer,
 * rectangular, finite ball size: the drop key is not used, the model always applies the
 * finite-size envelope of Moazen Ahmadi et al. 2015). */
#include <math.h>
#include <string.h>

#include "spall/ballbearing.h"
#include "spall/case.h"

spall_status spall_ballbearing_create_from_case(const struct spall_case *cc, const spall_bearing *b,
                                                spall_model *m);

spall_status spall_ballbearing_create_from_case(const struct spall_case *cc, const spall_bearing *b,
                                                spall_model *m)
{
    const spall_case *c = cc;
    const spall_case_ballbearing *k = &c->ballbearing;
    spall_ballbearing_params p;
    spall_ballbearing_params_default(&p);
    p.bearing = *b;
    /* [rotor] keys of the lumped models have no meaning here: refuse them rather than
     * silently ignoring them */
    /* the lumped-rotor keys ([rotor] mass, damping, ..., bearing.contact_exponent and
     * line_stiffness) are refused by spall_setup_model from the key table (read_by): the
     * masses, pedestal and damping are in [ballbearing], friction is ballbearing.traction */
    if (c->operating.rotating_ring != SPALL_RING_INNER)
        return SPALL_ERROR(
            SPALL_EINVAL,
            "operating.rotating_ring = outer: the ballbearing model drives the inner ring");
    p.omega_s = spall_case_shaft_speed(c);
    p.fr = c->operating.radial_load;
    p.load_angle = c->operating.load_angle;
    p.fa = c->operating.axial_load;
    p.mx = k->moment_x;
    p.my = k->moment_y;
    p.inner_mass = k->inner_mass;
    p.inner_inertia = k->inner_inertia;
    p.ped_mass = k->pedestal_mass;
    p.ped_kx = k->pedestal_stiffness_x;
    p.ped_ky = k->pedestal_stiffness_y;
    p.ped_cx = k->pedestal_damping_x;
    p.ped_cy = k->pedestal_damping_y;
    p.contact_damping = k->contact_damping;
    const spall_traction_curve *tc = NULL;
    spall_status st = spall_traction_find(k->traction, &tc);
    if (st) return st;
    p.traction = *tc;
    p.u_min = k->entrainment_floor;
    p.gyroscopic = k->gyroscopic;
    p.cage = k->cage;
    p.cage_mass = k->cage_mass;
    p.cage_clearance = k->cage_clearance;
    p.cage_stiffness = k->cage_stiffness;
    p.cage_damping = k->cage_damping;
    p.ball_outputs = k->ball_outputs || c->output.contact_forces;
    p.tilt_fixed = k->tilt_fixed;
    if (c->bearing.contact_stiffness > 0) {
        /* one K for both races: K_i = K_o = 2^1.5 K keeps the series constant at K */
        p.k_i = p.k_o = pow(2.0, 1.5) * c->bearing.contact_stiffness;
    }
    for (int i = 0; i < c->defect_count; i++) {
        const spall_case_defect *d = &c->defects[i];
        if (d->race == SPALL_CASE_RACE_ELEMENT)
            return SPALL_ERROR(SPALL_EINVAL,
                               "defect %d (line %d): the ballbearing model has race "
                               "defects only (inner, outer)",
                               i + 1, d->header_line);
        if (d->profile != SPALL_PROFILE_RECTANGULAR)
            return SPALL_ERROR(SPALL_EINVAL,
                               "defect %d (line %d): the ballbearing model takes a "
                               "rectangular profile only",
                               i + 1, d->header_line);
        for (int q = 0; q < d->count; q++) {
            if (p.n_defects >= SPALL_BB_MAX_DEFECTS)
                return SPALL_ERROR(SPALL_ERANGE, "ballbearing: at most %d defects",
                                   SPALL_BB_MAX_DEFECTS);
            spall_bb_defect *o = &p.defects[p.n_defects++];
            o->race = d->race == SPALL_CASE_RACE_INNER ? 0 : 1;
            o->width = d->width;
            o->depth = d->depth;
            double pos = d->angle;
            if (d->spacing == SPALL_SPACING_EXPLICIT && d->n_angles > q)
                pos += d->angles[q];
            else if (d->count > 1)
                pos += 2.0 * M_PI * q / d->count;
            o->centre = pos;
        }
    }
    return spall_ballbearing_create(&p, m);
}
