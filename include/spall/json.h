/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: thin helpers on cJSON for summary.json: write atomically into a result folder
 * (refusing NaN and Inf, which JSON cannot hold, naming the key), and read back. */
#ifndef SPALL_JSON_H
#define SPALL_JSON_H

#include "export.h"
#include "io.h"
#include "status.h"

#include <cJSON.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Check every number in root is finite; on failure SPALL_ERANGE naming the key path
 * ("summary.rms.x", "poincare[3]"). where names the document in the message. */
SPALL_API spall_status spall_json_check_finite(const cJSON *root, const char *where);

/* Write root pretty-printed to DIR/NAME atomically, after spall_json_check_finite. */
SPALL_API spall_status spall_json_write(spall_outdir *d, const char *name, const cJSON *root);

/* Add the result-folder status keys to root: "partial" (true/false) from the outdir. */
SPALL_API spall_status spall_json_add_run_state(cJSON *root, const spall_outdir *d);

/* Parse a JSON file (at most 64 MiB); *out owned by the caller (cJSON_Delete). */
SPALL_API spall_status spall_json_read(const char *path, cJSON **out);

/* Parse JSON from memory (len bytes); name is used in messages. */
SPALL_API spall_status spall_json_read_buf(const char *buf, size_t len, const char *name,
                                           cJSON **out);

/* The number at a dotted key path ("bearing.BPFO"); SPALL_ENOTFOUND or SPALL_EFORMAT. */
SPALL_API spall_status spall_json_get_number(const cJSON *root, const char *keypath, double *v);

#ifdef __cplusplus
}
#endif

#endif
