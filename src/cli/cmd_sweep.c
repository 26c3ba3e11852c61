/* spall sweep / spall merge: parameter sweeps and bifurcation diagrams, and the merge of
 * shard folders (see include/spall/sweep.h and `spall sweep --help`).
 *
 * Order of work, so that bad input never leaves files: parse the flags, the case, every
 * --set and --param; spall_sweep_run then checks every point before it writes anything.
 * SIGINT/SIGTERM set the stop flag: no new point starts, the points in flight finish
 * and are committed, the partial result is assembled (exit 1). Progress (points done /
 * total, rate, ETA) is printed only when stderr is a terminal. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "spall/sweep.h"
#include "sweep/cli_impl.h"

static volatile int stop_flag = 0;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

typedef struct progress_state {
    double t_start, last_print;
} progress_state;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(size_t done, size_t total, size_t computed, void *user)
{
    progress_state *p = (progress_state *)user;
    double w = now_s(), el = w - p->t_start;
    if (w - p->last_print < 0.2 && done < total) return;
    p->last_print = w;
    double rate = el > 0 ? (double)computed / el : 0.0;
    double eta = rate > 0 ? (double)(total - done) / rate : 0.0;
    fprintf(stderr, "\r  sweep: %zu / %zu points  %.2f points/s  elapsed %.1f s  ETA %.1f s%s   ",
            done, total, rate, el, eta,
            stop_flag ? "  (stopping: finishing the points in flight)" : "");
    if (done >= total) fprintf(stderr, "\n");
}

static struct sigaction old_int, old_term;

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    stop_flag = 0; /* a fresh run (the tool can be embedded: libspall-cli) */
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
}

/* The handlers from before install_signals (for an embedding program). */
static void restore_signals(void)
{
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
}

static void print_regimes(const spall_sweep_summary *s)
{
    if (s->n_axes != 1 || !s->n_rows) return;
    size_t r0 = 0;
    for (size_t r = 1; r <= s->n_rows; r++) {
        if (r < s->n_rows && s->motion[r] == s->motion[r0] && s->period[r] == s->period[r0] &&
            s->direction[r] == s->direction[r0])
            continue;
        char m[48];
        if (s->motion[r0] == 1)
            snprintf(m, sizeof m, "period-%zu", s->period[r0]);
        else
            snprintf(m, sizeof m, "%s",
                     s->motion[r0] == 2   ? "quasi-periodic"
                     : s->motion[r0] == 3 ? "chaotic"
                     : s->motion[r0] == 4 ? "transient"
                     : s->motion[r0] == 5 ? "two forcings"
                     : s->motion[r0] == 6 ? "irregular (random forcing)"
                                          : "unresolved");
        printf("    %10.6g .. %-10.6g %s  %s%s\n", s->param0[r0], s->param0[r - 1], s->axis_unit[0],
               m, s->direction[r0] ? "  (down)" : "");
        r0 = r;
    }
}

int cmd_sweep(int argc, char **argv)
{
    spall_sweep_cli a;
    spall_status st = spall_sweep_cli_parse(argc, argv, &a);
    if (a.help) {
        fputs(spall_sweep_usage, stdout);
        spall_sweep_cli_free(&a);
        return 0;
    }
    if (st) {
        int rc = cli_fail("sweep", st);
        fprintf(stderr, "(see 'spall sweep --help')\n");
        spall_sweep_cli_free(&a);
        return rc;
    }
    install_signals();
    a.o.stop_flag = &stop_flag;
    progress_state ps = {now_s(), 0};
    if (!a.quiet && isatty(STDERR_FILENO)) {
        a.o.progress = progress;
        a.o.progress_user = &ps;
    }
    size_t computed = 0;
    st = spall_sweep_run(a.c, &a.o, a.out, a.resume, a.force, &computed);
    restore_signals();
    if (st) {
        int rc = cli_fail("sweep", st);
        spall_sweep_cli_free(&a);
        return rc;
    }
    /* the run assembled the tables; assemble again to get the data for the figures */
    spall_sweep_summary s;
    memset(&s, 0, sizeof s);
    char extra[256];
    snprintf(extra, sizeof extra,
             "{\"computed_points\": %zu, \"wall_s\": %.6f, \"threads\": %d, "
             "\"shard\": \"%zu/%zu\"}",
             computed, now_s() - ps.t_start, a.o.threads, a.o.shard_index, a.o.shard_count);
    st = spall_sweep_assemble(a.out, extra, &s);
    if (!st && a.plots)
        st = spall_sweep_figures_ex(a.out, &s, a.case_path ? a.case_path : "built-in case",
                                    !a.no_js);
    if (st) {
        int rc = cli_fail("sweep", st);
        spall_sweep_summary_free(&s);
        spall_sweep_cli_free(&a);
        return rc;
    }
    if (!a.quiet) {
        printf("spall sweep: %s -> %s%s\n", a.case_path ? a.case_path : "<built-in default case>",
               a.out, s.partial ? " (PARTIAL: points missing; --resume completes it)" : "");
        printf("  %zu of %zu points done (%zu computed now, %zu failed), %.2f s\n", s.n_done,
               s.n_total, computed, s.n_failed, now_s() - ps.t_start);
        print_regimes(&s);
    }
    int rc = s.partial ? 1 : 0;
    spall_sweep_summary_free(&s);
    spall_sweep_cli_free(&a);
    return rc;
}

int cmd_merge(int argc, char **argv)
{
    const char *out = NULL;
    int force = 0, plots = 1, quiet = 0, no_js = 0;
    const char **dirs = calloc((size_t)argc + 1, sizeof *dirs);
    size_t nd = 0;
    if (!dirs) return cli_fail("merge", SPALL_ERROR(SPALL_ENOMEM, "out of memory"));
    for (int i = 1; i < argc; i++) {
        const char *f = argv[i];
        if (cli_is(f, "--help") || cli_is(f, "-h")) {
            fputs(
                "usage: spall merge DIR1 DIR2 ... --out DIR [--force] [--no-plots] [--no-js]\n"
                "                   [--quiet]\n\n"
                "Combines the shard folders of one sweep (spall sweep --shard I/N, or MPI ranks)\n"
                "into DIR: the manifests must carry the same hash; the point records are copied\n"
                "and the tables assembled exactly as one run would (byte-identical CSV).\n"
                "--no-js writes report.html with the static figures only (no script).\n",
                stdout);
            free(dirs);
            return 0;
        } else if (cli_is(f, "--out") || cli_is(f, "-o")) {
            if (i + 1 >= argc) {
                free(dirs);
                return cli_usage_error("merge", "option '%s' needs a value", f);
            }
            out = argv[++i];
        } else if (strncmp(f, "--out=", 6) == 0)
            out = f + 6;
        else if (cli_is(f, "--force"))
            force = 1;
        else if (cli_is(f, "--no-plots"))
            plots = 0;
        else if (cli_is(f, "--no-js"))
            no_js = 1;
        else if (cli_is(f, "--quiet") || cli_is(f, "-q"))
            quiet = 1;
        else if (f[0] == '-' && f[1]) {
            free(dirs);
            return cli_usage_error("merge", "unknown option '%s'", f);
        } else
            dirs[nd++] = f;
    }
    if (!out || nd == 0) {
        free(dirs);
        return cli_usage_error("merge", "give the shard folders and --out DIR");
    }
    spall_sweep_summary s;
    memset(&s, 0, sizeof s);
    spall_status st = spall_sweep_merge(dirs, nd, out, force, &s);
    if (!st && plots) st = spall_sweep_figures_ex(out, &s, "merged shards", !no_js);
    free(dirs);
    if (st) {
        spall_sweep_summary_free(&s);
        return cli_fail("merge", st);
    }
    if (!quiet) {
        printf("spall merge: %zu shard folder(s) -> %s: %zu of %zu points%s\n", nd, out, s.n_done,
               s.n_total, s.partial ? " (PARTIAL: points missing)" : "");
        print_regimes(&s);
    }
    int rc = s.partial ? 1 : 0;
    spall_sweep_summary_free(&s);
    return rc;
}
