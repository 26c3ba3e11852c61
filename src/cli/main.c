/* spall command-line tool: entry point, the subcommand table and shared helpers.
 * Exit codes: 0 success, 1 run-time failure, 2 bad input (docs: README "Exit codes"). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/version.h"



int cli_fail(const char *cmd, spall_status st)
{
    const char *msg = spall_last_error();
    fprintf(stderr, "spall %s: error: %s\n", cmd, msg && *msg ? msg : spall_status_str(st));
    return spall_status_exit_code(st);
}

int cli_usage_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "spall %s: error: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(see 'spall %s --help')\n", cmd);
    return 2;
}

spall_status cli_parse_double(const char *flag, const char *text, double lo, double hi,
                              const char *unit, double *out)
{
    char *end = NULL;
    if (!text || !*text) return SPALL_ERROR(SPALL_EINVAL, "%s needs a value (%s)", flag, unit);
    double v = strtod(text, &end);
    while (end && (*end == ' ')) end++;
    if (end == text || (end && *end))
        return SPALL_ERROR(SPALL_EPARSE, "%s: '%s' is not a number; expected a value in [%g, %g] %s",
                           flag, text, lo, hi, unit);
    if (!isfinite(v) || v < lo || v > hi)
        return SPALL_ERROR(SPALL_ERANGE, "%s: %g is outside the valid range [%g, %g] %s", flag, v,
                           lo, hi, unit);
    *out = v;
    return SPALL_OK;
}

int cli_is(const char *arg, const char *name)
{
    return arg && strcmp(arg, name) == 0;
}

int cli_wants_help(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (cli_is(argv[i], "--help") || cli_is(argv[i], "-h")) return 1;
    return 0;
}

int cli_print_json(cJSON *root)
{
    char *s = cJSON_Print(root);
    if (s) {
        puts(s);
        free(s);
    }
    cJSON_Delete(root);
    return 0;
}

void cli_json_num(cJSON *obj, const char *key, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(obj, key, v);
    else
        cJSON_AddNullToObject(obj, key);
}

spall_status cli_bearing(const char *name, spall_bearing *b)
{
    return spall_catalogue_find(name, b);
}

static void usage(FILE *f)
{
    fprintf(f, "spall %s — rolling-element bearing dynamics and vibration analysis\n\n"
               "usage: spall <command> [options]     (spall <command> --help for details)\n\n"
               "commands:\n", SPALL_VERSION_STRING);
    for (size_t i = 0; i < cli_n_commands; i++)
        fprintf(f, "  %-11s %s\n", cli_commands[i].name, cli_commands[i].summary);
    fprintf(f, "\noptions:\n  --version   print the version\n  --help      this text\n\n"
               "exit codes: 0 success, 1 run-time failure, 2 bad input\n"
               "docs: README.md, docs/ (architecture, models, case-format, validation, performance)\n");
}

/* Every byte written to standard output is checked, at the end included: a full disk or
 * /dev/full loses the output, which is a run-time failure (exit 1), never exit 0. */
static int finish_stdout(int rc)
{
    errno = 0;
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad) return rc;
    fprintf(stderr, "spall: error: writing to standard output failed: %s\n",
            e ? strerror(e) : "stream error");
    return rc ? rc : 1;
}

static int run_main(int argc, char **argv);

int main(int argc, char **argv)
{
    /* a file-size limit (ulimit -f) makes write(2) fail with EFBIG, reported with the
     * file's name, instead of killing the process with no message */
    signal(SIGXFSZ, SIG_IGN);
    return finish_stdout(run_main(argc, argv));
}

static int run_main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (cli_is(argv[1], "--version") || cli_is(argv[1], "version")) {
        printf("spall %s\n", SPALL_VERSION_STRING);
        return 0;
    }
    if (cli_is(argv[1], "--help") || cli_is(argv[1], "-h") || cli_is(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    for (size_t i = 0; i < cli_n_commands; i++) {
        if (strcmp(argv[1], cli_commands[i].name) == 0) {
            if (cli_wants_help(argc - 1, argv + 1)) {
                fputs(cli_commands[i].usage, stdout);
                return 0;
            }
            return cli_commands[i].run(argc - 1, argv + 1);
        }
    }
    fprintf(stderr, "spall: error: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return 2;
}
