/* spall simulate: run a case, stream the time series to CSV/.mat, write summary.json,
 * the analysis of the run, plots and report.html into the output folder.
 *
 * Order of work, so that bad input never leaves files behind: parse the case and every
 * --set, validate, build the bearing, the model and the simulation options; only then
 * create the output folder. Every file is committed atomically; summary.json is written
 * last and marks a finished (or, after SIGINT/SIGTERM, a partial) run. A run that fails
 * removes everything it wrote. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/run_output.h"
#include "spall/case.h"
#include "spall/io.h"
#include "spall/setup.h"
#include "spall/sim.h"

static volatile sig_atomic_t stop_requested = 0;
static volatile int stop_flag = 0;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
    stop_flag = 1;
}

typedef struct progress_state {
    double t_start;
    double last_print;
} progress_state;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void progress(double t, double t_end, void *user)
{
    progress_state *p = (progress_state *)user;
    double w = now_s();
    if (w - p->last_print < 0.2 && t < t_end) return;
    p->last_print = w;
    double frac = t / t_end, el = w - p->t_start;
    double eta = frac > 0 ? el * (1 - frac) / frac : 0;
    fprintf(stderr, "\r  simulating: %5.1f %%  t = %.4g / %.4g s  elapsed %.1f s  ETA %.1f s   ",
            100 * frac, t, t_end, el, eta);
    if (t >= t_end) fprintf(stderr, "\n");
}

int cmd_simulate(int argc, char **argv)
{
    const char *case_path = NULL, *out = "spall-out";
    int force = 0, no_plots = 0, no_js = 0, json = 0, quiet = 0;
    spall_case *c = calloc(1, sizeof *c);
    if (!c) return cli_fail("simulate", SPALL_ERROR(SPALL_ENOMEM, "out of memory"));
    char **sets = calloc((size_t)argc + 1, sizeof *sets);
    int nsets = 0, rc = 0;
    spall_status st = SPALL_OK;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_is(a, "--force")) force = 1;
        else if (cli_is(a, "--no-plots")) no_plots = 1;
        else if (cli_is(a, "--no-js")) no_js = 1;
        else if (cli_is(a, "--json")) json = 1;
        else if (cli_is(a, "--quiet") || cli_is(a, "-q")) quiet = 1;
        else if (cli_is(a, "--out") || cli_is(a, "-o") || cli_is(a, "--set")) {
            if (i + 1 >= argc) {
                rc = cli_usage_error("simulate", "option '%s' needs a value", a);
                goto done;
            }
            if (cli_is(a, "--set"))
                sets[nsets++] = argv[++i];
            else
                out = argv[++i];
        } else if (strncmp(a, "--set=", 6) == 0)
            sets[nsets++] = (char *)a + 6;
        else if (strncmp(a, "--out=", 6) == 0)
            out = a + 6;
        else if (a[0] == '-' && a[1]) {
            rc = cli_usage_error("simulate", "unknown option '%s'", a);
            goto done;
        } else if (!case_path)
            case_path = a;
        else {
            rc = cli_usage_error("simulate", "more than one case file ('%s' and '%s')", case_path, a);
            goto done;
        }
    }
    st = case_path ? spall_case_parse_file(c, case_path) : spall_case_default(c);
    for (int k = 0; !st && k < nsets; k++) st = spall_case_set_arg(c, sets[k], "--set");
    if (!st) st = spall_case_validate(c);
    if (st) {
        rc = cli_fail("simulate", st);
        goto done;
    }
    run_output_opts ro = {0};
    ro.out_dir = out;
    ro.force = force;
    ro.plots = !no_plots;
    ro.no_js = no_js;
    ro.quiet = quiet;
    ro.json = json;
    char label[1024];
    snprintf(label, sizeof label, "%s", case_path ? case_path : "<built-in default: seed 000 SKF 6002, 12000 rpm, 1 mm outer-race defect>");
    for (int k = 0; k < nsets; k++) {
        size_t L = strlen(label);
        snprintf(label + L, sizeof label - L, "%s%s", k ? ", " : " with --set ", sets[k]);
    }
    ro.case_label = label;
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    stop_requested = 0; /* a fresh run (the tool can be embedded: libspall-cli) */
    stop_flag = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    ro.stop_flag = &stop_flag;
    progress_state ps = {now_s(), 0};
    if (cli_progress_hook) {
        ro.progress = cli_progress_hook;
        ro.progress_user = cli_progress_user;
    } else if (!quiet && isatty(STDERR_FILENO)) {
        ro.progress = progress;
        ro.progress_user = &ps;
    }
    rc = run_output_simulate(c, &ro);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
done:
    free(sets);
    free(c);
    return rc;
}
