/* spall: internal helpers of the sweep module (point records, manifest, atomic files). */
#ifndef SPALL_SWEEP_IMPL_H
#define SPALL_SWEEP_IMPL_H

#include <stddef.h>
#include <stdint.h>

#include "spall/sweep.h"

/* FNV-1a 64 of len bytes, continuing from h (start with SPALL_FNV_INIT). */
#define SPALL_FNV_INIT 0xcbf29ce484222325ull
uint64_t spall_sweep_fnv(uint64_t h, const void *data, size_t len);

/* Size of the grid (product of the axis lengths). */
size_t spall_sweep_grid_size(const spall_sweep_opts *o);

/* Grid index and continuation coordinates of point `index`. */
void spall_sweep_locate(const spall_sweep_opts *o, uint64_t index, size_t *grid, int *branch,
                        int *direction, int *step);

/* The solver switches that are case keys (solver.kink_landing, solver.kink_memory,
 * solver.fused: bools of spall_case_solver): recorded in the manifest's "solver" object
 * (with the element kernel used, "kernel_used") and in summary.json; --resume under
 * another value is refused naming the key. */
#define SPALL_SWEEP_N_SWITCHES 3
typedef struct spall_sweep_switch {
    const char *key;  /* key in [solver] */
    size_t offset;    /* of its int in spall_case_solver */
} spall_sweep_switch;
extern const spall_sweep_switch spall_sweep_switches[SPALL_SWEEP_N_SWITCHES];
int spall_sweep_switch_value(const spall_case *c, size_t k);
struct cJSON;
struct cJSON *spall_sweep_solver_json(const spall_case *base, const char *kernel);

/* Write len bytes to dir/name atomically (the io module's temporary, fsync of the file,
 * rename). Thread-safe: only system calls. */
spall_status spall_sweep_write_atomic(const char *dir, const char *name, const void *data,
                                      size_t len);

/* Remove the top-level results of a sweep folder (summary.json, report.html, tables,
 * figures, temporaries), keeping manifest.json and the point records: a failed assembly
 * or report leaves a folder that --resume completes, never one that looks complete. */
void spall_sweep_remove_results(const char *dir);

/* "DIR/points/pNNNNNNNN.bin" for point index into buf. */
void spall_sweep_record_path(const char *dir, uint64_t index, char *buf, size_t n);

/* Serialise a point into a malloc'd buffer (*out, *len), with a checksum. */
spall_status spall_sweep_record_encode(const spall_sweep_point *p, unsigned char **out,
                                       size_t *len);

/* Read and check a point record; SPALL_ENOTFOUND when absent, SPALL_EFORMAT when it is
 * damaged (bad magic, size or checksum) or holds another index. */
spall_status spall_sweep_record_read(const char *path, uint64_t index, spall_sweep_point *p);

/* Commit point p into dir/points. */
spall_status spall_sweep_record_commit(const char *dir, const spall_sweep_point *p);

/* The manifest text (JSON) of a sweep: case echo, axes, options, outputs, hash. */
spall_status spall_sweep_manifest_text(const spall_case *base, const spall_sweep_opts *o,
                                       char **out);

#endif
