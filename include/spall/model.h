/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the model plug-in interface and the model registry.
 *
 * A model is a const table of functions (spall_model_type), listed once in the registry
 * and chosen by name ("rotor2dof", later "housing5dof", "ballbearing", "crb", "trb-vehicle").
 * An instance (spall_model) carries what every layer above needs, whatever the model:
 *   - the state: size, names and units, the initial state;
 *   - the ODE (spall_ode from integrator.h): right-hand side with the three-way status,
 *     the defect-edge discontinuity times or state events, and physical bounds;
 *   - named outputs with units (displacements, velocities, accelerations, contact force
 *     per element, number of loaded elements, ...), evaluated at a sampled state;
 *   - the characteristic frequencies and forcing periods for Poincaré sampling.
 * The simulation driver (sim.h), sweeps, CLI and reports only ever see this interface. */
#ifndef SPALL_MODEL_H
#define SPALL_MODEL_H

#include <stddef.h>

#include "bearing.h"
#include "export.h"
#include "integrator.h"
#include "kinematics.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

struct spall_case;

/* One named output channel. */
typedef struct spall_output_info {
    char name[32]; /* "x", "ay", "Q3", ...           */
    char unit[16]; /* "m", "m/s^2", "N", "1"          */
    char doc[80];  /* one line                        */
} spall_output_info;

typedef struct spall_model spall_model;

typedef struct spall_model_type {
    const char *name; /* registry name                                  */
    const char *doc;  /* one line for `spall models` and --help         */
    /* Build an instance from a case and its resolved bearing: fills m (self, state,
     * ode, outputs, freqs, periods). Reports and returns an error on bad input. */
    spall_status (*create)(const struct spall_case *c, const spall_bearing *b, spall_model *m);
    /* Free m->self and whatever create allocated. */
    void (*destroy)(spall_model *m);
    /* Initial state into y[0..n_state-1]. */
    void (*initial_state)(const spall_model *m, double *y);
    /* Outputs at (t, y) into out[0..n_outputs-1]. Returns 0, or the rhs status. */
    int (*outputs)(spall_model *m, double t, const double *y, double *out);
} spall_model_type;

struct spall_model {
    const spall_model_type *type;  /* borrowed (registry)                             */
    void *self;                    /* owned by the model type                         */
    size_t n_state;                /* state size                                      */
    const char *const *state_names;/* borrowed from self, n_state entries             */
    const char *const *state_units;/* borrowed from self                              */
    spall_ode ode;                 /* bound to self                                   */
    size_t n_outputs;              /* number of output channels                       */
    const spall_output_info *outputs; /* borrowed from self                           */
    spall_freqs freqs;             /* characteristic frequencies at the operating speed */
    double period_shaft;           /* s, 1/f_shaft (INFINITY when the shaft is at rest) */
    double period_ballpass;        /* s, 1/BPFO (the varying-compliance period)       */
    double period_cage;            /* s, 1/FTF                                        */
    double forcing_periods[4];     /* periods of the external forcings acting (s)     */
    size_t n_forcings;             /* how many of forcing_periods are used            */
    int random_forcing;            /* 1 when a random forcing acts (housing: random slip):
                                      no deterministic motion type applies            */
    size_t analysis_output;        /* output analysed by default (spectra, diagnosis):
                                      e.g. displacement x for rotor2dof, the sensor
                                      acceleration for housing models              (0) */
    const char *kernel;            /* the element-loop kernel the model uses ("scalar",
                                      "sse2", "avx", "pow"; static), or NULL for none:
                                      summary.json solver.kernel_used            (NULL) */
};

SPALL_API size_t spall_model_count(void);
SPALL_API const spall_model_type *spall_model_get(size_t i);
/* Look a model type up by name; reports SPALL_ENOTFOUND listing the valid names. */
SPALL_API const spall_model_type *spall_model_find(const char *name);

/* Create an instance of the named model from a case. */
SPALL_API spall_status spall_model_create(const char *name, const struct spall_case *c,
                                          const spall_bearing *b, spall_model *m);
/* Destroy an instance (a zeroed spall_model is a no-op). */
SPALL_API void spall_model_destroy(spall_model *m);

#ifdef __cplusplus
}
#endif

#endif
