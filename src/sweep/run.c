/* spall: running a sweep into a folder, with resume, shards and OpenMP threads.
 *
 * Steps: 1. check every point's input (nothing is written on bad input); 2. prepare
 * DIR: a new sweep writes manifest.json; --resume reads it and refuses a different
 * sweep (hash of the case echo, the axes and the options); 3. find the points of this
 * shard that have a valid record; 4. compute the others, OpenMP across points
 * (dynamic schedule, one model per point), each committed atomically as its own
 * record as soon as it is done; with continuation the unit of parallel work is a
 * branch, computed in order from its first missing point, starting from the final
 * state stored in the record before it; 5. assemble the tables from the records.
 * A stop request (SIGINT/SIGTERM through opts.stop_flag) starts no new point; the
 * points in flight finish and are committed. Points are never computed differently on
 * resume: the record of a point holds the exact bits of its final state, so a resumed
 * continuation branch continues bit for bit. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cJSON.h>
#include <omp.h>

#include "spall/io.h"
#include "spall/json.h"
#include "sweep/sweep_impl.h"

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static spall_status mkdir_p(const char *path)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n >= sizeof buf) return SPALL_ERROR(SPALL_EIO, "path too long: %s", path);
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] == '/' || buf[i] == '\0') {
            char c = buf[i];
            buf[i] = '\0';
            if (mkdir(buf, 0755) != 0 && errno != EEXIST) {
                int e = errno;
                return SPALL_ERROR(spall_status_from_errno(e), "cannot create folder %s: %s", buf,
                                   strerror(e));
            }
            buf[i] = c;
        }
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        return SPALL_ERROR(SPALL_EIO, "%s exists and is not a folder", path);
    return SPALL_OK;
}

/* 1 when dir exists and holds anything. */
static int dir_nonempty(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    struct dirent *e;
    int ne = 0;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            ne = 1;
            break;
        }
    closedir(d);
    return ne;
}

static void unlink_path_in(const char *dir, const char *name)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    unlink(path);
}

/* Every top-level result file of a sweep folder and every spall temporary there
 * (spall_dir_remove_results: what --force removes from a simulation's folder too, so the
 * figures of any model's outputs go); manifest.json and points/ are kept. */
void spall_sweep_remove_results(const char *dir)
{
    spall_dir_remove_results(dir);
}

/* Remove what a sweep writes (records, temporaries, tables, figures, manifest), and
 * nothing else. */
static void clear_sweep(const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/points", dir);
    DIR *d = opendir(path);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d))) {
            const char *nm = e->d_name;
            size_t l = strlen(nm);
            if (nm[0] == 'p' && l > 4 && strcmp(nm + l - 4, ".bin") == 0) {
                char f[4400];
                snprintf(f, sizeof f, "%s/%s", path, nm);
                unlink(f);
            }
        }
        closedir(d);
    }
    spall_dir_remove_temps(path);
    unlink_path_in(dir, "manifest.json");
    spall_sweep_remove_results(dir);
}

/* Read DIR/manifest.json's hash. */
static spall_status manifest_hash(const char *dir, char *hash, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/manifest.json", dir);
    if (access(path, F_OK) != 0)
        return SPALL_ERROR(SPALL_ENOTFOUND,
                           "--resume: %s has no manifest.json: nothing to resume "
                           "(start the sweep without --resume)",
                           dir);
    cJSON *j = NULL;
    spall_status st = spall_json_read(path, &j);
    if (st) return st;
    const cJSON *h = cJSON_GetObjectItemCaseSensitive(j, "hash");
    if (!cJSON_IsString(h)) {
        cJSON_Delete(j);
        return SPALL_ERROR(SPALL_EFORMAT, "%s: no \"hash\"", path);
    }
    snprintf(hash, n, "%s", h->valuestring);
    cJSON_Delete(j);
    return SPALL_OK;
}

/* --resume under other solver switches (solver.kink_landing, ...): refused naming the
 * key. A manifest without a "solver" object was written with every switch on (true).
 * The element kernel (kernel_used) is not compared: every kernel gives the same bits. */
static spall_status resume_switches(const char *dir, const spall_case *base)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/manifest.json", dir);
    cJSON *j = NULL;
    if (spall_json_read(path, &j) != SPALL_OK) return SPALL_OK; /* manifest_hash said why */
    const cJSON *sv = cJSON_GetObjectItemCaseSensitive(j, "solver");
    spall_status st = SPALL_OK;
    for (size_t k = 0; k < SPALL_SWEEP_N_SWITCHES && st == SPALL_OK; k++) {
        const char *key = spall_sweep_switches[k].key;
        const cJSON *v = cJSON_IsObject(sv) ? cJSON_GetObjectItemCaseSensitive(sv, key) : NULL;
        int was = v ? cJSON_IsTrue(v) : 1, now = spall_sweep_switch_value(base, k);
        if (was != now)
            st = SPALL_ERROR(SPALL_EINVAL,
                             "--resume: the points in %s were computed with solver.%s = %s, this "
                             "sweep has solver.%s = %s (valid: true, false): resuming would mix "
                             "two settings; resume with --set solver.%s=%s, or use another --out "
                             "to start a new sweep",
                             dir, key, was ? "true" : "false", key, now ? "true" : "false", key,
                             was ? "true" : "false");
    }
    cJSON_Delete(j);
    return st;
}

/* Does this shard own point index i (continuation: its branch)? */
static int owns(const spall_sweep_opts *o, uint64_t i)
{
    uint64_t unit = i;
    if (o->continuation) unit = i / (2 * o->axes[o->n_axes - 1].n);
    return (unit % o->shard_count) == o->shard_index;
}

typedef struct run_state {
    const spall_sweep_opts *o;
    size_t total, done, computed;
    volatile int fatal;
    spall_status fatal_status;
    char fatal_msg[512];
    omp_lock_t lock; /* progress counters and the first fatal error (an OpenMP lock, not a
                        named critical section, which would export a symbol) */
} run_state;

static void note_done(run_state *rs, int computed)
{
    omp_set_lock(&rs->lock);
    rs->done++;
    if (computed) rs->computed++;
    if (rs->o->progress) rs->o->progress(rs->done, rs->total, rs->computed, rs->o->progress_user);
    omp_unset_lock(&rs->lock);
}

static void note_fatal(run_state *rs, spall_status st)
{
    omp_set_lock(&rs->lock);
    if (!rs->fatal) {
        rs->fatal = 1;
        rs->fatal_status = st;
        snprintf(rs->fatal_msg, sizeof rs->fatal_msg, "%s", spall_last_error());
    }
    omp_unset_lock(&rs->lock);
}

static int stopping(const run_state *rs)
{
    return rs->fatal || (rs->o->stop_flag && *rs->o->stop_flag);
}

/* Compute one point and commit it. */
static void do_point(const spall_case *base, const char *dir, run_state *rs, uint64_t i,
                     const double *y0, spall_sweep_point *p)
{
    spall_status st = spall_sweep_point_run(base, rs->o, i, y0, p);
    if (!st) st = spall_sweep_record_commit(dir, p);
    if (st) {
        note_fatal(rs, st);
        return;
    }
    note_done(rs, 1);
}

spall_status spall_sweep_run(const spall_case *base, const spall_sweep_opts *o, const char *dir,
                             int resume, int force, size_t *n_computed)
{
    if (n_computed) *n_computed = 0;
    if (!base || !o || !dir || !dir[0]) return SPALL_ERROR(SPALL_EINVAL, "sweep: NULL argument");
    spall_status st = spall_sweep_check(base, o);
    if (st) return st;
    unsigned ph =
        o->phases
            ? o->phases
            : (SPALL_SWEEP_PHASE_PREPARE | SPALL_SWEEP_PHASE_COMPUTE | SPALL_SWEEP_PHASE_ASSEMBLE);
    /* computing into a folder another process prepared is a resume of it */
    if (!(ph & SPALL_SWEEP_PHASE_PREPARE)) resume = 1;
    char *manifest = NULL;
    st = spall_sweep_manifest_text(base, o, &manifest);
    if (st) return st;
    char hx[24];
    snprintf(hx, sizeof hx, "%016llx", (unsigned long long)spall_sweep_hash(base, o));
    if (resume) {
        char old[64];
        st = manifest_hash(dir, old, sizeof old);
        if (!st) st = resume_switches(dir, base);
        if (!st && strcmp(old, hx) != 0)
            st = SPALL_ERROR(
                SPALL_EINVAL,
                "--resume: %s holds a different sweep (manifest hash %s, this "
                "sweep %s): same case file, --set, --param and analysis options are needed "
                "to resume; use another --out to start a new sweep",
                dir, old, hx);
        if (!st) st = mkdir_p(dir);
    } else {
        if (dir_nonempty(dir)) {
            if (!force)
                st = SPALL_ERROR(SPALL_EEXIST,
                                 "output folder %s exists and is not empty: choose another "
                                 "folder, --resume an interrupted sweep, or pass --force",
                                 dir);
            else
                clear_sweep(dir);
        }
        if (!st) st = mkdir_p(dir);
    }
    char pdir[4096];
    snprintf(pdir, sizeof pdir, "%s/points", dir);
    if (!st) st = mkdir_p(pdir);
    /* every shard writes the same manifest; writing it again on resume is harmless */
    if (!st && (ph & SPALL_SWEEP_PHASE_PREPARE))
        st = spall_sweep_write_atomic(dir, "manifest.json", manifest, strlen(manifest));
    /* a killed run can leave hidden temporaries of records, tables or figures it was
     * writing; only the preparing process removes them (in an MPI run the others are not
     * writing yet) */
    if (!st && resume && (ph & SPALL_SWEEP_PHASE_PREPARE)) {
        spall_dir_remove_temps(pdir);
        spall_dir_remove_temps(dir);
    }
    free(manifest);
    if (st) return st;

    if (!(ph & SPALL_SWEEP_PHASE_COMPUTE)) {
        if (ph & SPALL_SWEEP_PHASE_ASSEMBLE) return spall_sweep_assemble(dir, NULL, NULL);
        return SPALL_OK;
    }
    size_t total = spall_sweep_count(o);
    unsigned char *have = calloc(total ? total : 1, 1);
    uint64_t *todo = malloc((total ? total : 1) * sizeof *todo);
    if (!have || !todo) {
        free(have);
        free(todo);
        return SPALL_ERROR(SPALL_ENOMEM, "sweep: out of memory");
    }
    run_state rs;
    memset(&rs, 0, sizeof rs);
    rs.o = o;
    omp_init_lock(&rs.lock);
    size_t mine = 0;
    for (uint64_t i = 0; i < total; i++)
        if (owns(o, i)) mine++;
    rs.total = mine;
    /* 3. records already there (resume): valid ones count as done, damaged ones go */
    if (resume) {
        for (uint64_t i = 0; i < total; i++) {
            if (!owns(o, i)) continue;
            char path[4200];
            spall_sweep_record_path(dir, i, path, sizeof path);
            spall_sweep_point p;
            spall_status rst = spall_sweep_record_read(path, i, &p);
            if (rst == SPALL_OK) {
                have[i] = 1;
                spall_sweep_point_free(&p);
            } else if (rst == SPALL_EFORMAT) {
                unlink(path);
            }
        }
        for (uint64_t i = 0; i < total; i++)
            if (have[i]) rs.done++;
    }
    double t_start = wall_now();
    int nt = o->threads > 0 ? o->threads : omp_get_max_threads();
    if (!o->continuation) {
        size_t nt_todo = 0;
        for (uint64_t i = 0; i < total; i++)
            if (owns(o, i) && !have[i]) todo[nt_todo++] = i;
        if (o->progress && rs.done) o->progress(rs.done, rs.total, 0, o->progress_user);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
        for (size_t q = 0; q < nt_todo; q++) {
            if (stopping(&rs)) continue;
            spall_sweep_point p;
            do_point(base, dir, &rs, todo[q], NULL, &p);
            spall_sweep_point_free(&p);
        }
    } else {
        size_t n = o->axes[o->n_axes - 1].n, nbranch = total / (2 * n), nb_todo = 0;
        for (size_t b = 0; b < nbranch; b++)
            if (owns(o, (uint64_t)b * 2 * n)) todo[nb_todo++] = b;
        if (o->progress && rs.done) o->progress(rs.done, rs.total, 0, o->progress_user);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
        for (size_t q = 0; q < nb_todo; q++) {
            uint64_t first = (uint64_t)todo[q] * 2 * n;
            size_t s0 = 0;
            while (s0 < 2 * n && have[first + s0])
                s0++;
            /* later records after a gap are recomputed (they would be identical) */
            for (size_t s = s0 + 1; s < 2 * n; s++)
                if (have[first + s]) {
                    have[first + s] = 0;
                    omp_set_lock(&rs.lock);
                    rs.done--;
                    omp_unset_lock(&rs.lock);
                }
            double *y0 = NULL;
            if (s0 > 0) {
                char path[4200];
                spall_sweep_point prev;
                spall_sweep_record_path(dir, first + s0 - 1, path, sizeof path);
                if (spall_sweep_record_read(path, first + s0 - 1, &prev) == SPALL_OK) {
                    y0 = prev.y_final;
                    prev.y_final = NULL;
                    spall_sweep_point_free(&prev);
                }
            }
            for (size_t s = s0; s < 2 * n; s++) {
                if (stopping(&rs)) break;
                spall_sweep_point p;
                do_point(base, dir, &rs, first + s, y0, &p);
                free(y0);
                y0 = NULL;
                if (rs.fatal) {
                    spall_sweep_point_free(&p);
                    break;
                }
                if (!p.failed) {
                    y0 = p.y_final; /* the next point starts from this point's final state */
                    p.y_final = NULL;
                }
                spall_sweep_point_free(&p);
            }
            free(y0);
        }
    }
    double wall = wall_now() - t_start;
    omp_destroy_lock(&rs.lock);
    free(have);
    free(todo);
    if (n_computed) *n_computed = rs.computed;
    if (rs.fatal) return SPALL_ERROR(rs.fatal_status, "%s", rs.fatal_msg);
    char extra[512];
    snprintf(
        extra, sizeof extra,
        "{\"shard_index\": %zu, \"shard_count\": %zu, \"threads\": %d, \"computed_points\": %zu, "
        "\"wall_s\": %.6f, \"stopped\": %s}",
        o->shard_index, o->shard_count, nt, rs.computed, wall,
        (o->stop_flag && *o->stop_flag) ? "true" : "false");
    if (!(ph & SPALL_SWEEP_PHASE_ASSEMBLE)) return SPALL_OK;
    return spall_sweep_assemble(dir, extra, NULL);
}
