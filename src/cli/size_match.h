/* spall CLI: spall size --match housing (src/cli/size_match.c). */
#ifndef SPALL_CLI_SIZE_MATCH_H
#define SPALL_CLI_SIZE_MATCH_H

#include "spall/bearing.h"
#include "spall/kinematics.h"
#include "spall/sizing.h"

typedef struct cli_size_match_result {
    double initial_width;    /* the record's estimate (1 mm when it was refused), m       */
    double width;            /* fitted width, m                                           */
    double misfit;           /* mean squared difference of the normalised averages        */
    int evaluations;         /* simulations run                                           */
    double grid_lo, grid_hi; /* the coarse grid's span, m                                 */
    int at_grid_edge;        /* the best grid point was an end: the minimum may lie beyond */
    spall_size_result *sim;  /* the simulation's averaged pass at the fitted width (owned) */
} cli_size_match_result;

/* The misfit between two averaged passes (exits aligned at 0). */
double cli_size_misfit(const spall_size_result *rec, const spall_size_result *sim);

/* Fit the housing model's defect width to the record's averaged pass rec (its race, band
 * and low band). bearing: a catalogue name. record_s: the record's length, s. */
spall_status cli_size_match(const char *bearing, const spall_bearing *b, const spall_freqs *f,
                            double rpm, double fs, double record_s, const spall_size_result *rec,
                            cli_size_match_result *out);

#endif
