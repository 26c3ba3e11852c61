/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: from a case to the objects that run it — the bearing (catalogue entry plus the
 * case's overrides), the model (from the registry) and the simulation options (the
 * seed 000 protocol: steps per period, N_t periods, transient N_q, Poincaré sections). */
#ifndef SPALL_SETUP_H
#define SPALL_SETUP_H

#include "bearing.h"
#include "case.h"
#include "export.h"
#include "model.h"
#include "sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Catalogue entry bearing.name with every explicitly set geometry/material key applied,
 * then validated (spall_bearing_validate). */
SPALL_API spall_status spall_setup_bearing(const spall_case *c, spall_bearing *b);

/* The model named by rotor.model, built from the case and bearing. */
SPALL_API spall_status spall_setup_model(const spall_case *c, const spall_bearing *b,
                                         spall_model *m);

/* The simulation options of the case for model m: integrator, step (a fraction of the
 * chosen period or seconds), duration and transient (periods or seconds), output rate,
 * and the Poincaré sections (the forcing periods, see docs/models.md). */
SPALL_API spall_status spall_setup_sim(const spall_case *c, const spall_model *m,
                                       spall_sim_opts *o);

/* The period that solver.period names, for model m (s). */
SPALL_API double spall_setup_period(const spall_case *c, const spall_model *m);

#ifdef __cplusplus
}
#endif

#endif
