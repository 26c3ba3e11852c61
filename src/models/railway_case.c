/* spall: model trb-vehicle from a case: [operating] train_speed and wheel_radius, the
 * [vehicle], [track] and [wheel] sections, and the [defect] list (race inner/outer/element;
 * race defects on row 1; an element defect is roller 1 of row 1; angle = azimuth from the top
 * for outer/inner, spin phase for a roller). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "spall/case.h"
#include "spall/railway.h"

spall_status spall_railway_create_from_case(const struct spall_case *c, const spall_bearing *b,
                                            spall_model *m)
{
    spall_railway_params p;
    spall_status st = spall_railway_params_default(b, &p);
    if (st) return st;
    if (!(c->operating.train_speed > 0))
        return SPALL_ERROR(SPALL_EINVAL,
                           "model trb-vehicle needs operating.train_speed (e.g. 200 km/h); the shaft then "
                           "turns at train_speed / wheel_radius");
    p.speed = c->operating.train_speed;
    p.wheel_radius = c->operating.wheel_radius;
    p.hertz_g = 4.57e-8 * pow(p.wheel_radius, -0.149);
    if (c->operating.axial_load != 0.0)
        return SPALL_ERROR(SPALL_EINVAL,
                           "operating.axial_load = %g N: in trb-vehicle the axial load comes from the "
                           "wheel-rail contact; use 0", c->operating.axial_load);
    /* keys of the shared sections this model does not read, and the [housing] section, are
     * refused by spall_setup_model from the key table (read_by) */
    p.detailed_box = c->vehicle.detailed_box - 1;
    p.flat_wheel = p.detailed_box;
    p.release_mode = c->vehicle.roller_release;
    p.track.level = c->track.irregularity;
    p.track.method = c->track.method;
    p.track.seed = (unsigned long)c->track.seed;
    p.track.lambda_min = c->track.lambda_min;
    p.track.lambda_max = c->track.lambda_max;
    p.track.dx = c->track.dx;
    p.flexible_track = c->track.flexible;
    double T = c->solver.duration > 0 ? c->solver.duration : 10.0;
    p.track.length = p.speed * T + 50.0;
    p.flat = c->wheel.flat;
    p.flat_depth = c->wheel.flat_depth;
    p.flat_length = c->wheel.flat_length;
    p.conicity = c->wheel.conicity;
    p.roller_forces = c->output.contact_forces;
    for (int k = 0; k < c->defect_count; k++) {
        const spall_case_defect *d = &c->defects[k];
        if (d->count != 1 || p.n_defects >= SPALL_RAILWAY_MAX_DEFECTS)
            return SPALL_ERROR(SPALL_EINVAL,
                               "defect %d (line %d): trb-vehicle takes one defect per [defect] section and "
                               "at most %d in all", k + 1, d->header_line, SPALL_RAILWAY_MAX_DEFECTS);
        if (d->profile != SPALL_PROFILE_RECTANGULAR || d->drop != SPALL_CASE_DROP_SEED000)
            return SPALL_ERROR(SPALL_EINVAL,
                               "defect %d (line %d): trb-vehicle uses seed 002's narrow-defect release "
                               "(H_0 = min(H, H_max)); defect.profile and defect.drop do not apply", k + 1, d->header_line);
        spall_railway_defect *r = &p.defects[p.n_defects++];
        memset(r, 0, sizeof *r);
        r->race = d->race == SPALL_CASE_RACE_INNER ? 0 : d->race == SPALL_CASE_RACE_OUTER ? 1 : 2;
        r->width = d->width;
        r->depth = isfinite(d->depth) ? d->depth : 1.0;
        r->angle = d->angle;
        r->row = 0;
        r->roller = 0;
    }
    return spall_railway_create(&p, m);
}
