/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: from a case to the objects that run it — the bearing (catalogue entry plus the
 * case's overrides), the model (from the registry) and the simulation options (the
 * seed 000 protocol: steps per period, N_t periods, transient N_q, Poincaré sections). */
#ifndef SPALL_SETUP_H
#define SPALL_SETUP_H

#include "bearing.h"
#include "case.h"
#include "export.h"
#include "kinematics.h"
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

/* ---- a bearing from outside the built-in catalogue (src/sim/bearing_input.c) */

/* Fault frequencies as multiples of the shaft speed, as bearing makers publish them
 * (2xBSF = 2 bsf). */
typedef struct spall_orders {
    double ftf, bpfo, bpfi, bsf;
} spall_orders;

/* Read the user catalogue file at path (INI: one [NAME] section per bearing holding the
 * case-file [bearing] keys type, elements, element_diameter, pitch_diameter, contact_angle,
 * ... with their units and ranges, plus source (required), description, notes and
 * aliases). Every entry is checked (spall_bearing_validate); an error names path:line.
 * When name (or one of an entry's aliases) matches an entry, *found = 1 and *out is it;
 * else *found = 0. */
SPALL_API spall_status spall_catalogue_file_find(const char *path, const char *name,
                                                 spall_bearing *out, int *found);

/* A bearing from "z=9,d=7.94mm,D=39.04mm,angle=0deg" (element count, element diameter,
 * pitch diameter, contact angle; units and ranges of the case-file keys elements,
 * element_diameter, pitch_diameter, contact_angle). Name "custom". */
SPALL_API spall_status spall_bearing_from_geometry(const char *spec, spall_bearing *out);

/* Parse "bpfo=3.5848,bpfi=5.4152,bsf=2.357,ftf=0.3983" (all four required). */
SPALL_API spall_status spall_orders_parse(const char *spec, spall_orders *o);

/* The frequencies of orders o at shaft frequency f_shaft (Hz), outer ring fixed. */
SPALL_API void spall_orders_freqs(const spall_orders *o, double f_shaft, spall_freqs *out);

#ifdef __cplusplus
}
#endif

#endif
