/* spall-sweep-mpi: `spall sweep` spread over MPI ranks (built with -DSPALL_MPI=ON).
 *
 *   mpirun -np 4 spall-sweep-mpi CASE.ini --param KEY=START:STOP:STEP --out DIR [flags]
 *
 * Same flags as `spall sweep` (src/sweep/cli.c), except --shard, which the ranks set:
 * rank r of N computes the points i with i % N == r (continuation: whole branches), on
 * its own OpenMP threads. Steps: 1. every rank parses the same arguments (bad input:
 * rank 0 reports it, all exit 2 before anything is written); 2. rank 0 prepares DIR
 * (checks, manifest.json; --resume / --force as for spall sweep) and broadcasts the
 * outcome; 3. every rank computes its share into DIR/points, one record per point, so
 * DIR must be on a file system all ranks see (a local folder on one node; NFS/Lustre on a
 * cluster); 4. barrier; rank 0 assembles the tables, figures and report.html. The tables
 * are byte-identical to a single-process run, since each point's record depends only on
 * the point. SIGINT/SIGTERM (mpirun forwards them) stop every rank after its points in
 * flight; the result is partial and --resume completes it. */
#include <mpi.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spall/sweep.h"
#include "sweep/cli_impl.h"

static volatile int stop_flag = 0;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    spall_sweep_cli a;
    spall_status st = spall_sweep_cli_parse(argc, argv, &a);
    if (!st && !a.help && a.o.shard_count != 1)
        st = SPALL_ERROR(SPALL_EINVAL, "--shard is set by the MPI ranks; run without it "
                                       "(or use spall sweep --shard I/N without MPI)");
    if (a.help || st) {
        if (rank == 0) {
            if (a.help)
                fputs("spall-sweep-mpi: `spall sweep` spread over MPI ranks (same flags, no "
                      "--shard)\n\n",
                      stdout),
                    fputs(spall_sweep_usage, stdout);
            else
                fprintf(stderr, "spall-sweep-mpi: error: %s\n", spall_last_error());
        }
        int rc = a.help ? 0 : spall_status_exit_code(st);
        spall_sweep_cli_free(&a);
        MPI_Finalize();
        return rc;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    a.o.stop_flag = &stop_flag;
    /* 2. rank 0 prepares */
    int code = 0;
    char msg[1024] = "";
    if (rank == 0) {
        a.o.phases = SPALL_SWEEP_PHASE_PREPARE;
        st = spall_sweep_run(a.c, &a.o, a.out, a.resume, a.force, NULL);
        code = st ? spall_status_exit_code(st) : 0;
        if (st) snprintf(msg, sizeof msg, "%s", spall_last_error());
    }
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (code) {
        if (rank == 0) fprintf(stderr, "spall-sweep-mpi: error: %s\n", msg);
        spall_sweep_cli_free(&a);
        MPI_Finalize();
        return code;
    }
    /* 3. every rank computes its share */
    a.o.phases = SPALL_SWEEP_PHASE_COMPUTE;
    a.o.shard_index = (size_t)rank;
    a.o.shard_count = (size_t)size;
    size_t computed = 0;
    st = spall_sweep_run(a.c, &a.o, a.out, 1, 0, &computed);
    int my = st ? spall_status_exit_code(st) : 0, worst = 0;
    if (st) fprintf(stderr, "spall-sweep-mpi: rank %d: error: %s\n", rank, spall_last_error());
    unsigned long long mine = computed, all = 0;
    MPI_Reduce(&mine, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    MPI_Allreduce(&my, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    /* 4. rank 0 assembles */
    int rc = worst;
    if (rank == 0 && !worst) {
        spall_sweep_summary s;
        char extra[160];
        snprintf(extra, sizeof extra, "{\"mpi_ranks\": %d, \"computed_points\": %llu}", size, all);
        st = spall_sweep_assemble(a.out, extra, &s);
        if (!st && a.plots)
            st = spall_sweep_figures_ex(a.out, &s, a.case_path ? a.case_path : "built-in case",
                                        !a.no_js);
        if (st) {
            fprintf(stderr, "spall-sweep-mpi: error: %s\n", spall_last_error());
            rc = spall_status_exit_code(st);
        } else {
            if (!a.quiet)
                printf("spall-sweep-mpi: %d ranks -> %s: %zu of %zu points (%llu computed now)%s\n",
                       size, a.out, s.n_done, s.n_total, all,
                       s.partial ? " (PARTIAL: --resume completes it)" : "");
            rc = s.partial ? 1 : 0;
            spall_sweep_summary_free(&s);
        }
    }
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
    spall_sweep_cli_free(&a);
    MPI_Finalize();
    return rc;
}
