/* spall CLI: run one case and write its result folder (shared by simulate and plot). */
#ifndef SPALL_CLI_RUN_OUTPUT_H
#define SPALL_CLI_RUN_OUTPUT_H

#include "spall/case.h"

typedef struct run_output_opts {
    const char *out_dir;     /* result folder                          */
    const char *case_label;  /* what to call the case in the report    */
    int force;               /* overwrite an existing folder           */
    int plots;               /* write plots and report.html            */
    int no_js;               /* report.html without scripts (--no-js)  */
    int quiet;               /* no summary on stdout                   */
    int json;                /* print summary.json on stdout           */
    volatile int *stop_flag; /* set by SIGINT/SIGTERM                  */
    void (*progress)(double t, double t_end, void *user);
    void *progress_user;
} run_output_opts;

/* Simulate case c and write the result folder; returns the exit code. */
int run_output_simulate(const spall_case *c, const run_output_opts *o);

#endif
