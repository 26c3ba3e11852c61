/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall: the one list of status codes and the one error-reporting funnel.
 *
 * Every fallible public function returns a spall_status. Details (what, where, the
 * valid range) are reported once through spall_error_report(), which stores the
 * formatted message in a thread-local buffer (spall_last_error()) and passes it to a
 * replaceable handler. The library never prints, never calls abort() or exit().
 * The CLI maps statuses to exit codes with spall_status_exit_code(): 2 for bad input,
 * 1 for run-time failures. */
#ifndef SPALL_STATUS_H
#define SPALL_STATUS_H

#include "export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, value, input_error, message) */
#define SPALL_STATUS_LIST(X)                                                                      \
    X(SPALL_OK, 0, 0, "success")                                                                  \
    X(SPALL_EINVAL, 1, 1, "invalid argument")                                                     \
    X(SPALL_ERANGE, 2, 1, "value out of range")                                                   \
    X(SPALL_EPARSE, 3, 1, "parse error")                                                          \
    X(SPALL_EGEOM, 4, 1, "impossible geometry")                                                   \
    X(SPALL_ENOTFOUND, 5, 1, "not found")                                                         \
    X(SPALL_EFORMAT, 6, 1, "bad or unsupported file format")                                      \
    X(SPALL_EIO, 7, 1, "input/output error")                                                      \
    X(SPALL_EEXIST, 8, 1, "output already exists")                                                \
    X(SPALL_EUNITS, 9, 1, "wrong or unknown unit")                                                \
    X(SPALL_ENOMEM, 10, 0, "out of memory")                                                       \
    X(SPALL_ENOCONV, 11, 0, "no convergence")                                                     \
    X(SPALL_EDIVERGE, 12, 0, "simulation diverged")                                               \
    X(SPALL_ERHS, 13, 0, "right-hand side failed")                                                \
    X(SPALL_ESTEP, 14, 0, "step size too small or too many steps")                                \
    X(SPALL_EINTERRUPTED, 15, 0, "interrupted")                                                   \
    X(SPALL_EINTERNAL, 16, 0, "internal error")                                                   \
    X(SPALL_ESYS, 17, 0, "system or I/O failure (disk full, too many open files, I/O error)")

typedef enum spall_status {
#define SPALL_X_ENUM(name, value, input, msg) name = value,
    SPALL_STATUS_LIST(SPALL_X_ENUM)
#undef SPALL_X_ENUM
} spall_status;

/* Short, fixed description of a status code ("impossible geometry"). */
SPALL_API const char *spall_status_str(spall_status s);

/* Symbolic name of a status code ("SPALL_EGEOM"). */
SPALL_API const char *spall_status_name(spall_status s);

/* 1 when the status means the user's input was bad (exit code 2), else 0. */
SPALL_API int spall_status_is_input_error(spall_status s);

/* Exit code for a CLI: 0 success, 2 bad input, 1 run-time failure. */
SPALL_API int spall_status_exit_code(spall_status s);

/* The status for a failed system call with errno e: a path the user named that is
 * missing, not a folder, not permitted, read-only or too long is bad input (SPALL_EIO,
 * exit 2); anything else (ENOSPC, EDQUOT, EFBIG, EMFILE, ENFILE, EIO, ENOMEM, ...) is a
 * run-time failure (SPALL_ESYS, exit 1). */
SPALL_API spall_status spall_status_from_errno(int e);

/* Handler that receives every reported error. msg is the formatted message. */
typedef void (*spall_error_handler)(spall_status status, const char *file, int line,
                                    const char *func, const char *msg, void *user);

/* Replace the handler (NULL restores the default, which only records the message).
 * Returns the previous handler. Not thread-safe against concurrent reports. */
SPALL_API spall_error_handler spall_set_error_handler(spall_error_handler h, void *user);

/* Report an error; returns status so that `return SPALL_ERROR(...)` works. */
SPALL_API spall_status spall_error_report(spall_status status, const char *file, int line,
                                          const char *func, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* The last message reported on this thread ("" when none). */
SPALL_API const char *spall_last_error(void);

/* Status of the last report on this thread (SPALL_OK when none). */
SPALL_API spall_status spall_last_status(void);

/* Forget the last error on this thread. */
SPALL_API void spall_clear_error(void);

/* Report with the caller's location: return SPALL_ERROR(SPALL_ERANGE, "x = %g", x); */
#define SPALL_ERROR(status, ...) spall_error_report((status), __FILE__, __LINE__, __func__, __VA_ARGS__)

#ifdef __cplusplus
}
#endif

#endif
