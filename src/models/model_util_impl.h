/* spall: small helpers shared by the model plug-ins (internal, not installed). */
#ifndef SPALL_MODEL_UTIL_IMPL_H
#define SPALL_MODEL_UTIL_IMPL_H

#include "spall/model.h"

/* Fill one output descriptor (name, unit, one-line doc; truncated to the fields' sizes). */
void spall_model_set_output(spall_output_info *o, const char *name, const char *unit,
                            const char *doc);

/* Range check of a model parameter: v finite and in [lo, hi] ((lo, hi] when lo_open);
 * reports "MODEL: NAME = V is outside [LO, HI]" as SPALL_ERANGE. */
spall_status spall_model_check_param(const char *model, const char *name, double v, double lo,
                                     int lo_open, double hi);

struct spall_case;
struct spall_bearing;

/* The contact stiffness a lumped model takes from its case: bearing.contact_stiffness when
 * given (*n_law = 0: the model's exponent), else, when bearing.contact_law is set, that law
 * on the bearing (*K and its exponent *n_law), else *K = 0 (the model's default law). */
spall_status spall_model_case_stiffness(const struct spall_case *c, const struct spall_bearing *b,
                                        double *K, double *n_law);

#endif
