/* spall: the command line of a sweep, shared by `spall sweep` (src/cli/cmd_sweep.c) and
 * the MPI driver (src/mpi/), so that both accept the same flags and give the same
 * results; and the figures and report.html of a sweep folder. Internal (not installed). */
#ifndef SPALL_SWEEP_CLI_IMPL_H
#define SPALL_SWEEP_CLI_IMPL_H

#include "spall/sweep.h"

typedef struct spall_sweep_cli {
    spall_case *c;         /* owned: the case with every --set applied       */
    const char *case_path; /* borrowed from argv, NULL = built-in default     */
    spall_sweep_axis axes[SPALL_SWEEP_MAX_AXES];
    spall_sweep_opts o; /* o.axes points into axes                         */
    const char *out;    /* --out DIR                                      */
    int resume, force, plots, no_js, quiet, help;
} spall_sweep_cli;

/* Parse the arguments argv[1..argc-1] of `spall sweep`; errors are input errors with
 * the flag named (exit 2). With "--help" sets help and returns SPALL_OK. */
spall_status spall_sweep_cli_parse(int argc, char **argv, spall_sweep_cli *a);

/* Free what spall_sweep_cli_parse made. */
void spall_sweep_cli_free(spall_sweep_cli *a);

/* The usage text of `spall sweep`. */
extern const char spall_sweep_usage[];

/* bifurcation.png/svg (every Poincare point of output 0 against the first axis), rms.png/
 * svg (1-D sweeps), and report.html into dir, from an assembled summary. */
spall_status spall_sweep_figures(const char *dir, const spall_sweep_summary *s, const char *title);

/* The same; interactive = 0 leaves the report's figures static (no embedded data). */
spall_status spall_sweep_figures_ex(const char *dir, const spall_sweep_summary *s, const char *title,
                                    int interactive);

#endif
