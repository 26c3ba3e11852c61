/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: safe output. A result folder (spall_outdir), atomic files inside it
 * (spall_afile), and streaming writers for time series and 2-D tables, to CSV and
 * MATLAB .mat (via matio).
 *
 * Atomicity: every file is written to a hidden temporary name in its final folder
 * (".NAME.tmp-XXXXXX"), flushed, fsync'ed and renamed onto NAME only when complete; the
 * folder is fsync'ed after the rename. A reader therefore sees either no NAME or a
 * complete NAME. spall_outdir_abort() removes every temporary and every file this run
 * committed, and removes the folder itself (and any parents) when this run created it.
 * A process killed with SIGKILL can leave hidden ".*.tmp-*" files, never a complete-
 * looking NAME. summary.json is, by convention, written last: its presence marks a
 * finished run, and its "partial" key marks a run stopped early (see docs/parts/io.md).
 *
 * Ownership: a spall_outdir owns the list of temporaries and committed names; afiles and
 * writers borrow their outdir, which must outlive them. */
#ifndef SPALL_IO_H
#define SPALL_IO_H

#include "export.h"
#include "status.h"

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- result folder */

typedef struct spall_outdir spall_outdir;

/* Prepare DIR: create it (and missing parents) and lock it (DIR/.spall-lock, flock): a
 * second writer is refused with SPALL_EEXIST naming the holder's process id, and the lock
 * is released (and its file removed) by close or abort. An existing non-empty DIR is
 * SPALL_EEXIST unless force; with force, every result file a spall run writes at the top
 * level (summary.json, report.html, *.csv, *.mat, *.png, *.svg, *.pdf) and every stale
 * temporary (".*.tmp-*", ".tmp-fig-*" of a killed run) is removed first, so the new
 * result never inherits an older run's files; other files and subfolders are kept; a
 * non-empty folder with no summary.json, manifest.json or spall temporary is not a spall
 * result and is SPALL_EEXIST even with force. A path
 * that is not a folder or cannot be created is SPALL_EIO (bad input) naming the path and
 * the errno text; a system failure (ENOSPC, EMFILE, EIO, ...) is SPALL_ESYS. */
SPALL_API spall_status spall_outdir_create(const char *dir, int force, spall_outdir **out);

/* The folder's path as given. */
SPALL_API const char *spall_outdir_path(const spall_outdir *d);

/* Mark the run partial (stopped early, e.g. by SIGINT); writers call it on a partial commit. */
SPALL_API void spall_outdir_set_partial(spall_outdir *d);

/* 1 when the run was marked partial: the caller writes this into summary.json. */
SPALL_API int spall_outdir_is_partial(const spall_outdir *d);

/* Number of files committed so far in this run. */
SPALL_API size_t spall_outdir_committed(const spall_outdir *d);

/* Undo the run: remove temporaries and committed files, and the folder if this run made
 * it (only when empty). Safe on NULL. Frees d. */
SPALL_API void spall_outdir_abort(spall_outdir *d);

/* Publish every committed file (see spall_afile_commit), release the lock and free d. If
 * a file or writer is still open it returns SPALL_EINTERNAL and frees nothing: free the
 * writers, then spall_outdir_abort(d). A failed publication (SPALL_ESYS) undoes the run
 * as spall_outdir_abort() does and frees d. */
SPALL_API spall_status spall_outdir_close(spall_outdir *d);

/* Deferred publication (on = 1): committed files keep their hidden names until
 * spall_outdir_close() renames them all onto their names in commit order (summary.json,
 * committed last, arrives last) and fsyncs DIR once, so a run killed at any point (SIGKILL
 * while plotting included) leaves no visible result file. The CLI's runs use it; the
 * default (0) renames at each commit, so a committed file can be read back at once. */
SPALL_API void spall_outdir_set_deferred(spall_outdir *d, int on);

/* ---------------------------------------------------------------- atomic file */

typedef struct spall_afile spall_afile;

/* Open DIR/NAME for writing under a temporary name. NAME is a plain file name (no '/'). */
SPALL_API spall_status spall_afile_open(spall_outdir *d, const char *name, spall_afile **out);

/* The stdio stream to write to (NULL after spall_afile_detach). */
SPALL_API FILE *spall_afile_fp(spall_afile *f);

/* The temporary path (for libraries such as matio that open files by name). */
SPALL_API const char *spall_afile_tmp_path(const spall_afile *f);

/* Close the stdio stream so that another library may write the temporary path by name. */
SPALL_API spall_status spall_afile_detach(spall_afile *f);

/* Flush, check for write errors, fsync, rename onto DIR/NAME, fsync DIR (deferred folder:
 * the file stays under its hidden name until spall_outdir_close() publishes it). Frees f
 * (also on failure, after removing the temporary). */
SPALL_API spall_status spall_afile_commit(spall_afile *f);

/* Close and remove the temporary. Safe on NULL. Frees f. */
SPALL_API void spall_afile_abort(spall_afile *f);

/* Write a whole buffer to DIR/NAME atomically. */
SPALL_API spall_status spall_outdir_write_file(spall_outdir *d, const char *name, const void *data,
                                               size_t len);

/* Write a whole buffer to PATH atomically without a folder object (used where many
 * threads commit files, and for the report): hidden temporary ".NAME.tmp-XXXXXX" next to
 * it, write, fsync, rename, fsync the folder. Every failure removes the temporary and is
 * SPALL_ESYS naming PATH and the errno text (SPALL_EIO when the temporary cannot be
 * created because the folder is missing or not writable). */
SPALL_API spall_status spall_file_write_atomic(const char *path, const void *data, size_t len);

/* ---------------------------------------------------------------- temporaries
 * The one temporary-file convention of spall's outputs: DIR/NAME is written as the hidden
 * DIR/.NAME.tmp-XXXXXX (same folder, so the rename onto DIR/NAME is atomic) and removed
 * on failure; a run stopped by SIGINT/SIGTERM removes its temporaries (spall_outdir_abort
 * or spall_outdir_close), --force removes a killed run's. spall_afile, the spools,
 * spall_file_write_atomic and the two calls below all make their names this way. */

/* Reserve the temporary of PATH (an empty file DIR/.NAME.tmp-XXXXXX) for a file another
 * library writes by name (a figure); *tmp (malloc'd) receives its path. */
SPALL_API spall_status spall_temp_create(const char *path, char **tmp);

/* Finish a temporary from spall_temp_create: with st == SPALL_OK fsync it, rename it onto
 * PATH and fsync the folder; otherwise (or when that fails) remove it. Frees tmp (NULL:
 * nothing to do). Returns st, or SPALL_ESYS naming PATH when the publication fails. */
SPALL_API spall_status spall_temp_publish(char *tmp, const char *path, spall_status st);

/* 1 if NAME (an entry of a folder) is a spall temporary. */
SPALL_API int spall_temp_is(const char *name);

/* 1 if DIR holds a temporary of NAME (being written, or committed and waiting for
 * spall_outdir_close to publish it). */
SPALL_API int spall_temp_exists(const char *dir, const char *name);

/* Remove from DIR (top level, regular files only) every spall temporary and every file a
 * result folder holds: summary.json, report.html, tables (.csv, .mat) and figures (.png,
 * .svg, .pdf). What --force removes before a new run: no file of the old run stays. */
SPALL_API void spall_dir_remove_results(const char *dir);

/* Remove from DIR (top level) every spall temporary. */
SPALL_API void spall_dir_remove_temps(const char *dir);

/* ---------------------------------------------------------------- column writers */

/* One output column: a MATLAB identifier (letter, then letters, digits, '_'; at most 63)
 * and a unit ("m", "m/s^2", "N", "" for none). Both borrowed. */
typedef struct spall_column {
    const char *name; /* e.g. "x", MATLAB identifier */
    const char *unit; /* e.g. "m"; "" or NULL for dimensionless */
} spall_column;

/* Output formats (bit set). */
enum spall_out_format {
    SPALL_OUT_CSV = 1,  /* NAME.csv, header "name [unit],..." */
    SPALL_OUT_MAT = 2,  /* NAME.mat, MATLAB v5 (readable by MATLAB, Octave, scipy) */
    SPALL_OUT_MAT73 = 4 /* NAME.mat as MATLAB v7.3 (HDF5) instead of v5 */
};

typedef struct spall_table_writer spall_table_writer;

/* Snapshot of a writer's state. */
typedef struct spall_writer_info {
    size_t rows;     /* rows accepted so far */
    double last_key; /* first-column value of the last row (t in s for a time series) */
    int partial;     /* 1 after spall_table_writer_commit_partial */
    int committed;   /* 1 after a commit */
} spall_writer_info;

/* Streaming 2-D table writer: rows of ncols values, to DIR/BASE.csv and/or DIR/BASE.mat.
 * Memory is bounded: the CSV streams; for .mat each column spools to a hidden binary
 * temporary and the .mat is written one variable at a time at commit. Non-finite values
 * are SPALL_ERANGE naming column and row. cols is copied. */
SPALL_API spall_status spall_table_writer_create(spall_outdir *d, const char *base,
                                                 unsigned formats, size_t ncols,
                                                 const spall_column *cols,
                                                 spall_table_writer **out);

/* Append one row of ncols values; checks every value before writing any. A rejected row
 * leaves the writer valid (it can still commit what came before). */
SPALL_API spall_status spall_table_writer_row(spall_table_writer *w, const double *row);

/* Time-series writer: column "t [s]" then the nch channels. Non-finite values are
 * SPALL_EDIVERGE naming the channel and the time; t must be finite and increasing. */
SPALL_API spall_status spall_ts_writer_create(spall_outdir *d, const char *base, unsigned formats,
                                              size_t nch, const spall_column *channels,
                                              spall_table_writer **out);

/* Append one sample: the time t (s) and nch channel values. */
SPALL_API spall_status spall_ts_writer_append(spall_table_writer *w, double t,
                                              const double *values);

/* Current row count, last key and flags. */
SPALL_API spall_writer_info spall_table_writer_info(const spall_table_writer *w);

/* Finish and commit all files (CSV, then .mat). The writer stays allocated: free it. */
SPALL_API spall_status spall_table_writer_commit(spall_table_writer *w);

/* Commit what is there and mark the writer and its outdir partial. */
SPALL_API spall_status spall_table_writer_commit_partial(spall_table_writer *w);

/* Free the writer; removes its temporaries if not committed. Safe on NULL. */
SPALL_API void spall_table_writer_free(spall_table_writer *w);

/* One-shot table: ncols columns of nrows values each (cols_data[j][i]). */
SPALL_API spall_status spall_table_write(spall_outdir *d, const char *base, unsigned formats,
                                         size_t ncols, const spall_column *cols, size_t nrows,
                                         const double *const *cols_data);

/* 1 when name is a valid MATLAB identifier (the rule for spall column names). */
SPALL_API int spall_column_name_valid(const char *name);

#ifdef __cplusplus
}
#endif

#endif
