/* spall: helpers shared by the model plug-ins (see model_util_impl.h). */
#include <math.h>
#include <stdio.h>

#include "models/model_util_impl.h"
#include "spall/bearing.h"
#include "spall/case.h"
#include "spall/contact.h"

void spall_model_set_output(spall_output_info *o, const char *name, const char *unit,
                            const char *doc)
{
    snprintf(o->name, sizeof o->name, "%s", name);
    snprintf(o->unit, sizeof o->unit, "%s", unit);
    snprintf(o->doc, sizeof o->doc, "%s", doc);
}

spall_status spall_model_check_param(const char *model, const char *name, double v, double lo,
                                     int lo_open, double hi)
{
    if (!isfinite(v) || v < lo || (lo_open && v == lo) || v > hi)
        return SPALL_ERROR(SPALL_ERANGE, "%s: %s = %g is outside %s%g, %g]", model, name, v,
                           lo_open ? "(" : "[", lo, hi);
    return SPALL_OK;
}

spall_status spall_model_case_stiffness(const struct spall_case *c, const struct spall_bearing *b,
                                        double *K, double *n_law)
{
    *K = c->bearing.contact_stiffness;
    *n_law = 0.0;
    if (*K > 0.0 || !spall_case_is_set(c, "bearing.contact_law")) return SPALL_OK;
    spall_contact_stiffness ks;
    spall_status st = spall_contact_stiffness_compute(b, c->bearing.contact_law, b->alpha, &ks);
    if (st) return st; /* the law's registry names the key's value and the valid laws */
    *K = ks.k;
    *n_law = ks.n;
    return SPALL_OK;
}
