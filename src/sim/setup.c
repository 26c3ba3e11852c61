/* spall: case -> bearing, model, simulation options (see include/spall/setup.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "spall/integrator.h"
#include "spall/setup.h"

#define SPALL_BUDGET_WINDOW 10.0 /* chosen: periods of start-up allowance of the step budget */

/* Re-report an input error of the set-up with where its inputs came from: the keys of
 * the given sections ("bearing", "rotor,operating,defect") that were set, with their
 * origin, e.g. "[from run.ini: bearing.elements at run.ini:2]". The bearing, model and
 * integrator checks know the physics but not the case file; this names the lines. */
static spall_status with_origin(const spall_case *c, spall_status st, const char *sections)
{
    if (!st || !spall_status_is_input_error(st)) return st;
    char msg[1024], keys[640];
    size_t used = 0;
    int n = 0;
    snprintf(msg, sizeof msg, "%s", spall_last_error());
    if (c->source[0] && strstr(msg, c->source)) return st; /* the message names its lines already */
    keys[0] = '\0';
    for (size_t i = 0; i < spall_case_key_count(); i++) {
        const spall_case_key *k = spall_case_key_get(i);
        size_t sl = strlen(k->section);
        const char *hit = strstr(sections, k->section);
        if (!hit || (hit[sl] != '\0' && hit[sl] != ',')) continue;
        int nd = strcmp(k->section, "defect") == 0 ? c->defect_count : 1;
        for (int d = 0; d < nd; d++) {
            char dotted[96], where[320];
            if (strcmp(k->section, "defect") == 0)
                snprintf(dotted, sizeof dotted, "defect%d.%s", d + 1, k->key);
            else
                snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->key);
            if (!spall_case_is_set(c, dotted) || spall_case_where(c, dotted, where, sizeof where)) continue;
            if (used + strlen(dotted) + strlen(where) + 8 >= sizeof keys) continue;
            int w = snprintf(keys + used, sizeof keys - used, "%s%s at %s", n ? ", " : "", dotted, where);
            if (w > 0) used += (size_t)w;
            n++;
        }
    }
    return SPALL_ERROR(st, "%s [from %s: %s]", msg, c->source[0] ? c->source : "the case",
                       n ? keys : "no key of these sections set: the built-in defaults");
}

spall_status spall_setup_bearing(const spall_case *c, spall_bearing *b)
{
    spall_status st = with_origin(c, spall_catalogue_find(c->bearing.name, b), "bearing");
    if (st) return st;
    const spall_case_bearing *cb = &c->bearing;
#define OVR(key, field, value)                                                                     \
    if (spall_case_is_set(c, "bearing." key)) b->field = (value)
    OVR("type", kind, (spall_bearing_kind)cb->type);
    OVR("rows", rows, cb->rows);
    OVR("elements", z, cb->elements);
    OVR("element_diameter", d, cb->element_diameter);
    OVR("pitch_diameter", dm, cb->pitch_diameter);
    OVR("inner_conformity", fi, cb->inner_conformity);
    OVR("outer_conformity", fo, cb->outer_conformity);
    OVR("roller_length", length, cb->roller_length);
    OVR("clearance", clearance, cb->clearance);
    OVR("element_mass", element_mass, cb->element_mass);
    if (spall_case_is_set(c, "bearing.contact_angle")) {
        b->alpha = cb->contact_angle;
        if (b->kind != SPALL_BEARING_TAPERED_ROLLER) b->alpha_i = cb->contact_angle;
    }
    if (spall_case_is_set(c, "bearing.youngs_modulus")) b->element.E = b->ring.E = cb->youngs_modulus;
    if (spall_case_is_set(c, "bearing.poisson_ratio")) b->element.nu = b->ring.nu = cb->poisson_ratio;
    if (spall_case_is_set(c, "bearing.density")) b->element.rho = b->ring.rho = cb->density;
#undef OVR
    return with_origin(c, spall_bearing_validate(b), "bearing");
}

/* Case sections that belong to one model: a key set there for another model would be
 * silently ignored, so it is an error that names the key, its line and the model. */
static const struct {
    const char *section;
    const char *model;
} model_sections[] = {
    {"housing", "housing"},     {"crb", "crb"},           {"ballbearing", "ballbearing"},
    {"vehicle", "trb-vehicle"}, {"track", "trb-vehicle"}, {"wheel", "trb-vehicle"},
};

/* name is one of the comma-separated list */
static int model_in(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; *p;) {
        const char *e = strchr(p, ',');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        if (l == n && strncmp(p, name, n) == 0) return 1;
        if (!e) break;
        p = e + 1;
    }
    return 0;
}

spall_status spall_setup_model(const spall_case *c, const spall_bearing *b, spall_model *m)
{
    for (size_t i = 0; i < spall_case_key_count(); i++) {
        const spall_case_key *k = spall_case_key_get(i);
        for (size_t j = 0; j < sizeof model_sections / sizeof model_sections[0]; j++) {
            if (strcmp(k->section, model_sections[j].section) != 0) continue;
            if (strcmp(c->rotor.model, model_sections[j].model) == 0) continue;
            char dotted[96], where[96];
            snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->key);
            if (!spall_case_is_set(c, dotted)) continue;
            spall_case_where(c, dotted, where, sizeof where);
            return SPALL_ERROR(SPALL_EINVAL,
                               "%s (%s) is read by the %s model only, but rotor.model = %s: set "
                               "rotor.model = %s or remove the key",
                               dotted, where, model_sections[j].model, c->rotor.model,
                               model_sections[j].model);
        }
    }
    /* keys of the shared sections that only some models read (the table's read_by) */
    for (size_t i = 0; i < spall_case_key_count(); i++) {
        const spall_case_key *k = spall_case_key_get(i);
        if (!k->read_by || strcmp(k->section, "defect") == 0) continue;
        char dotted[96], where[96];
        snprintf(dotted, sizeof dotted, "%s.%s", k->section, k->key);
        if (!spall_case_is_set(c, dotted) || model_in(k->read_by, c->rotor.model)) continue;
        spall_case_where(c, dotted, where, sizeof where);
        if (!k->read_by[0])
            return SPALL_ERROR(SPALL_EINVAL, "%s (%s) is read by no model: remove it", dotted, where);
        return SPALL_ERROR(SPALL_EINVAL,
                           "%s (%s) is not read by model %s (it is read by %s): remove it, or set "
                           "rotor.model to one of those",
                           dotted, where, c->rotor.model, k->read_by);
    }
    return with_origin(c, spall_model_create(c->rotor.model, c, b, m),
                       "bearing,rotor,operating,defect,solver");
}

double spall_setup_period(const spall_case *c, const spall_model *m)
{
    switch (c->solver.period) {
    case SPALL_PERIOD_SHAFT:
        return m->period_shaft;
    case SPALL_PERIOD_CAGE:
        return m->period_cage;
    default:
        return m->period_ballpass;
    }
}

static void add_section(spall_sim_opts *o, const char *name, double T)
{
    if (!isfinite(T) || T <= 0 || o->n_sections >= SPALL_SIM_MAX_SECTIONS) return;
    for (size_t k = 0; k < o->n_sections; k++)
        if (strcmp(o->section_name[k], name) == 0) return;
    snprintf(o->section_name[o->n_sections], sizeof o->section_name[0], "%s", name);
    o->section_period[o->n_sections++] = T;
}

static spall_status setup_sim(const spall_case *c, const spall_model *m, spall_sim_opts *o)
{
    *o = spall_sim_opts_default();
    const spall_case_solver *s = &c->solver;
    const spall_integrator_type *it = spall_integrator_find(s->integrator);
    if (!it) return SPALL_ENOTFOUND; /* spall_integrator_find reported it, with the list */
    spall_status st = spall_case_validate_integrator(c, it->adaptive);
    if (st) return st;
    double T = spall_setup_period(c, m);
    static const char *const pname[] = {"ballpass", "shaft", "cage"};
    /* the period is needed only where a length is counted in periods: with the run length
     * (solver.duration) and the step (solver.step, or an adaptive integrator) in seconds,
     * a standing shaft (speed 0) is simulated */
    const int needs_period = !(s->duration > 0) || (!it->adaptive && !(s->step > 0));
    if (needs_period && !(isfinite(T) && T > 0))
        return SPALL_ERROR(SPALL_ERANGE,
                           "solver.period = %s: that period is infinite at this operating point "
                           "(is operating.speed 0?); choose another period, or give the run "
                           "length and the step in seconds: solver.duration, solver.transient "
                           "and solver.step, with solver.periods, solver.transient_periods and "
                           "solver.steps_per_period removed from the case file (a case gives "
                           "one kind or the other; --set cannot remove a key). A standing shaft "
                           "then runs with no Poincare section and no period-based outputs",
                           pname[s->period < 3 && s->period >= 0 ? s->period : 0]);
    o->integrator = it->name;
    double h = s->step > 0 ? s->step : T / s->steps_per_period;
    if (it->adaptive) {
        o->iopts.rtol = s->rtol;
        o->iopts.atol = s->atol;
        o->iopts.h = 0.0;
    } else {
        o->iopts.h = h;
    }
    o->iopts.max_steps = s->max_steps;
    /* the guard of long runs (docs/case-format.md): an adaptive controller that cannot
     * meet its tolerance ends the run (exit 1) instead of running for ever */
    if (it->adaptive) {
        o->iopts.h_min = s->min_step * T;
        /* max_steps_per_period over the run so far, and the same over a first window of
         * SPALL_BUDGET_WINDOW periods (the transient's start-up) */
        double budget = ceil(s->max_steps_per_period * SPALL_BUDGET_WINDOW);
        o->iopts.step_budget = budget < 9e18 ? (long)budget : 0;
        o->iopts.step_budget_rate = s->max_steps_per_period / T;
    }
    o->iopts.max_wall_s = s->max_wall;
    o->iopts.stop_at_discontinuities = s->stop_at_discontinuities;
    o->iopts.kink_landing_off = !s->kink_landing;
    o->iopts.kink_memory_off = !s->kink_memory;
    o->iopts.fused_off = !s->fused;
    o->t_end = s->duration > 0 ? s->duration : s->periods * T;
    /* time mode (duration given): the transient is solver.transient (default 0);
     * period mode: transient_periods periods */
    o->t_transient = s->duration > 0 ? s->transient : s->transient_periods * T;
    o->dt_out = s->sample_rate > 0 ? 1.0 / s->sample_rate : h;
    if (o->t_transient >= o->t_end)
        return SPALL_ERROR(SPALL_ERANGE,
                           "solver: the transient (%.6g s) must end before the run does (%.6g s); "
                           "reduce solver.transient_periods/transient or raise periods/duration",
                           o->t_transient, o->t_end);
    if (o->dt_out > o->t_end - o->t_transient)
        return SPALL_ERROR(SPALL_ERANGE,
                           "solver.sample_rate: one sample every %.6g s leaves no sample in the "
                           "kept %.6g s", o->dt_out, o->t_end - o->t_transient);
    /* Poincaré sections: the requested one first, then every forcing of the model */
    switch (c->output.poincare) {
    case SPALL_POINCARE_BALLPASS:
        add_section(o, "ballpass", m->period_ballpass);
        break;
    case SPALL_POINCARE_SHAFT:
        add_section(o, "shaft", m->period_shaft);
        break;
    case SPALL_POINCARE_CAGE:
        add_section(o, "cage", m->period_cage);
        break;
    default:
        add_section(o, pname[s->period >= 0 && s->period < 3 ? s->period : 0], T);
        break;
    }
    add_section(o, "ballpass", m->period_ballpass);
    add_section(o, "shaft", m->period_shaft);
    for (size_t k = 0; k < m->n_forcings; k++)
        if (fabs(m->forcing_periods[k] - m->period_cage) < 1e-12 * m->period_cage)
            add_section(o, "cage", m->period_cage);
    return SPALL_OK;
}

spall_status spall_setup_sim(const spall_case *c, const spall_model *m, spall_sim_opts *o)
{
    return with_origin(c, setup_sim(c, m, o), "solver,output,operating");
}
