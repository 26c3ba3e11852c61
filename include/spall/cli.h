/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the command-line tool as a library (libspall-cli), for programs that embed it:
 * the Python package (python/) and the MATLAB/Octave MEX interface (matlab/).
 *
 * spall_cli_run runs one spall command line in-process exactly as the `spall` executable
 * does (same code, same numbers, same files, same exit codes), with what it prints to
 * stdout and stderr captured into memory. One run at a time per process: the capture
 * swaps the C library's stdout and stderr streams while it runs. Simulations and sweeps
 * install their own SIGINT/SIGTERM handlers for the run (a stop leaves a result marked
 * partial, exit code 1) and put the previous handlers back afterwards. */
#ifndef SPALL_CLI_LIB_H
#define SPALL_CLI_LIB_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define SPALL_CLI_API __attribute__((visibility("default")))
#else
#define SPALL_CLI_API
#endif

/* Run `spall argv[0] argv[1] ...` (argv[0] is the command name, e.g. "simulate").
 * *out and *err receive the captured stdout and stderr (NUL-terminated, free with
 * spall_cli_free; either pointer may be NULL to discard). Returns the exit code:
 * 0 success, 1 run-time failure, 2 bad input. */
SPALL_CLI_API int spall_cli_run(int argc, const char *const *argv, char **out, char **err);

SPALL_CLI_API void spall_cli_free(char *p);

/* Progress of `spall simulate` runs: fn(t, t_end, user) per integration chunk, from the
 * thread that called spall_cli_run; NULL to switch it off. */
SPALL_CLI_API void spall_cli_set_progress(void (*fn)(double t, double t_end, void *user), void *user);

/* The version string ("0.1.0"). */
SPALL_CLI_API const char *spall_cli_version(void);

#ifdef __cplusplus
}
#endif

#endif
