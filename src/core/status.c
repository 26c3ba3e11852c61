/* spall: status codes and the error funnel (see include/spall/status.h).
 * Modelled on SUNDIALS cvProcessError and GSL's GSL_ERROR with a replaceable handler. */
#include <errno.h>
#include "spall/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define SPALL_ERRBUF 2048

static _Thread_local char last_msg[SPALL_ERRBUF];
static _Thread_local spall_status last_code = SPALL_OK;
static spall_error_handler handler = NULL;
static void *handler_user = NULL;

const char *spall_status_str(spall_status s)
{
    switch (s) {
#define SPALL_X_STR(name, value, input, msg)                                                      \
    case name:                                                                                     \
        return msg;
        SPALL_STATUS_LIST(SPALL_X_STR)
#undef SPALL_X_STR
    }
    return "unknown status";
}

const char *spall_status_name(spall_status s)
{
    switch (s) {
#define SPALL_X_NAME(name, value, input, msg)                                                     \
    case name:                                                                                     \
        return #name;
        SPALL_STATUS_LIST(SPALL_X_NAME)
#undef SPALL_X_NAME
    }
    return "SPALL_UNKNOWN";
}

int spall_status_is_input_error(spall_status s)
{
    switch (s) {
#define SPALL_X_IN(name, value, input, msg)                                                       \
    case name:                                                                                     \
        return input;
        SPALL_STATUS_LIST(SPALL_X_IN)
#undef SPALL_X_IN
    }
    return 0;
}

int spall_status_exit_code(spall_status s)
{
    if (s == SPALL_OK) return 0;
    return spall_status_is_input_error(s) ? 2 : 1;
}

spall_status spall_status_from_errno(int e)
{
    switch (e) {
    case ENOENT:
    case ENOTDIR:
    case EISDIR:
    case EACCES:
    case EPERM:
    case EROFS:
    case ENAMETOOLONG:
    case ELOOP:
    case EEXIST:
    case ENOTEMPTY:
        return SPALL_EIO;
    default:
        return SPALL_ESYS;
    }
}

spall_error_handler spall_set_error_handler(spall_error_handler h, void *user)
{
    spall_error_handler old = handler;
    handler = h;
    handler_user = user;
    return old;
}

spall_status spall_error_report(spall_status status, const char *file, int line, const char *func,
                                const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last_msg, sizeof last_msg, fmt, ap);
    va_end(ap);
    last_code = status;
    if (handler) handler(status, file, line, func, last_msg, handler_user);
    return status;
}

const char *spall_last_error(void)
{
    return last_msg;
}

spall_status spall_last_status(void)
{
    return last_code;
}

void spall_clear_error(void)
{
    last_msg[0] = '\0';
    last_code = SPALL_OK;
}
