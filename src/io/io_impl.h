/* spall I/O internals shared by the src/io sources (never installed). */
#ifndef SPALL_IO_IMPL_H
#define SPALL_IO_IMPL_H

#include "spall/io.h"
#include "spall/record.h"

#include <stddef.h>

/* A growable array of doubles (amortised doubling). */
typedef struct spall_dvec {
    double *v;  /* owned */
    size_t n;   /* used */
    size_t cap; /* allocated */
} spall_dvec;

/* Append x; SPALL_ENOMEM on failure (reported). */
spall_status spall_dvec_push(spall_dvec *a, double x);
/* Free the storage and zero the struct. */
void spall_dvec_free(spall_dvec *a);

/* Route matio's log messages into a thread-local buffer instead of stderr (idempotent). */
void spall_matio_quiet(void);
/* The last matio message captured on this thread ("" when none); cleared by _reset. */
const char *spall_matio_last(void);
/* Forget the captured matio message. */
void spall_matio_reset(void);

/* Allocate a zeroed record (NULL on failure, reported as SPALL_ENOMEM). */
spall_record *spall_record_alloc(const char *kind, const char *channel, const char *unit);

/* Readers on a named file, used by the dispatcher (see record.h for the public ones). */
spall_status spall_result_dir_read(const char *dir, const char *channel, spall_record **out);

/* Temporary file under $TMPDIR (or /tmp) holding buf; *path_out is malloc'd. */
spall_status spall_tmpfile_from_buf(const void *buf, size_t len, const char *suffix,
                                    char **path_out);

/* A hidden binary temporary in d, opened "w+b" and registered for abort. */
spall_status spall_outdir_spool_open(spall_outdir *d, const char *name, FILE **fp, size_t *slot);
/* Remove a spool (or any registered temporary) by slot. */
void spall_outdir_spool_remove(spall_outdir *d, size_t slot);
/* Path of a registered temporary. */
const char *spall_outdir_temp_path(const spall_outdir *d, size_t slot);

/* Validate a MAT v5 file's element structure (sizes, dims against bytes present,
 * compressed elements inflated) before matio reads it; see src/io/mat5_check.c. */
spall_status spall_mat5_check(const char *path, long long fsize, int swap);

/* The shortest round-trip text of v (src/io/numfmt.c): what printf("%.*g", p, v) writes for
 * the smallest p of 15, 16, 17 that reads back as v; buf holds SPALL_FMT_DOUBLE_MAX bytes.
 * Returns the length. _printf is the same by printf and strtod (the reference). */
#define SPALL_FMT_DOUBLE_MAX 32
int spall_fmt_double(char *buf, double v);
int spall_fmt_double_printf(char *buf, double v);

#endif
