/* spall command-line tool: entry point, the subcommand table and shared helpers.
 * Exit codes: 0 success, 1 run-time failure, 2 bad input (docs: README "Exit codes"). */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "spall/record.h"
#include "spall/units.h"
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

/* The dimension of a flag's unit, so that a value may carry another unit of it
 * ("--rpm 30Hz", "--fs 12kHz"); SPALL_DIM_N when the unit is not one the units parser
 * knows (the value is then a bare number). */
static spall_dim flag_dim(const char *unit)
{
    static const struct { const char *u; spall_dim d; } map[] = {
        {"rpm", SPALL_DIM_ANGULAR_SPEED}, {"Hz", SPALL_DIM_FREQUENCY}, {"deg", SPALL_DIM_ANGLE},
        {"km/h", SPALL_DIM_SPEED},        {"m", SPALL_DIM_LENGTH},     {"um", SPALL_DIM_LENGTH},
        {"mm", SPALL_DIM_LENGTH},         {"N", SPALL_DIM_FORCE},      {"s", SPALL_DIM_TIME}};
    for (size_t i = 0; unit && i < sizeof map / sizeof map[0]; i++)
        if (strcmp(unit, map[i].u) == 0) return map[i].d;
    return SPALL_DIM_N;
}

spall_status cli_parse_double(const char *flag, const char *text, double lo, double hi,
                              const char *unit, double *out)
{
    char *end = NULL;
    if (!text || !*text) return SPALL_ERROR(SPALL_EINVAL, "%s needs a value (%s)", flag, unit);
    double v = strtod(text, &end);
    while (end && (*end == ' ')) end++;
    if (end == text)
        return SPALL_ERROR(SPALL_EPARSE, "%s: '%s' is not a number; expected a value in [%g, %g] %s",
                           flag, text, lo, hi, unit);
    if (end && *end && strcmp(end, unit) != 0) {
        /* another unit of the same dimension: convert (the flag's own unit needs none) */
        spall_dim dim = flag_dim(unit);
        double f_given = 0, f_flag = 0;
        if (dim == SPALL_DIM_N)
            return SPALL_ERROR(SPALL_EPARSE, "%s: '%s' is not a number; expected a value in [%g, %g] %s",
                               flag, text, lo, hi, unit);
        if (spall_units_factor(end, dim, &f_given) || spall_units_factor(unit, dim, &f_flag))
            return SPALL_ERROR(SPALL_EUNITS,
                               "%s: '%s': '%s' is not a unit of %s; expected a value in [%g, %g] %s "
                               "or another unit of %s (%s)",
                               flag, text, end, spall_dim_name(dim), lo, hi, unit, spall_dim_name(dim),
                               spall_dim_units(dim));
        v = v * f_given / f_flag;
    }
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

cJSON *cli_freqs_json(const spall_freqs *f)
{
    cJSON *o = cJSON_CreateObject();
    cli_json_num(o, "shaft_hz", f->shaft);
    cli_json_num(o, "ftf_hz", f->ftf);
    cli_json_num(o, "bpfo_hz", f->bpfo);
    cli_json_num(o, "bpfi_hz", f->bpfi);
    cli_json_num(o, "bsf_hz", f->bsf);
    cli_json_num(o, "bsf2_hz", f->bsf2);
    return o;
}

cJSON *cli_record_summary(const char *kind, const char *input, const struct spall_record *rec, double fs,
                          double rpm, cJSON **in)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "spall_result", kind);
    cJSON_AddStringToObject(root, "spall_version", SPALL_VERSION_STRING);
    cJSON_AddNumberToObject(root, "schema", SPALL_SCHEMA_VERSION);
    cJSON_AddBoolToObject(root, "partial", 0);
    cJSON *i = cJSON_AddObjectToObject(root, "input");
    cJSON_AddStringToObject(i, "path", input);
    cJSON_AddStringToObject(i, "kind", rec->kind);
    cJSON_AddStringToObject(i, "channel", rec->channel);
    cJSON_AddNumberToObject(i, "samples", (double)rec->n);
    cli_json_num(i, "sample_rate_hz", fs);
    cli_json_num(i, "rpm", rpm);
    if (in) *in = i;
    return root;
}

spall_status cli_bearing(const char *name, spall_bearing *b)
{
    return spall_catalogue_find(name, b);
}

int cli_bearing_opt(const char *a, const char *v, const char **name, const char **geometry,
                    const char **orders, const char **catalogue)
{
    const char **to = cli_is(a, "--bearing")      ? name
                      : cli_is(a, "--geometry")   ? geometry
                      : cli_is(a, "--orders")     ? orders
                      : cli_is(a, "--catalogue")  ? catalogue
                                                  : NULL;
    if (!to) return 0;
    *to = v;
    return 1;
}

int cli_out_is_input_dir(const char *out, const char *input, int is_dir)
{
    char idir[4200];
    snprintf(idir, sizeof idir, "%s", input);
    if (!is_dir) {
        char *sl = strrchr(idir, '/');
        if (sl)
            *sl = '\0';
        else
            snprintf(idir, sizeof idir, ".");
    }
    struct stat so, si;
    return stat(out, &so) == 0 && stat(idir, &si) == 0 && so.st_dev == si.st_dev && so.st_ino == si.st_ino;
}

int cli_bearing_choice(const char *cmd, const char *name, const char *geometry, const char *orders,
                       const char *catalogue, const char *default_name, spall_bearing *b,
                       spall_orders *ord, int *use_orders)
{
    spall_status st;
    *use_orders = 0;
    if ((geometry != NULL) + (orders != NULL) + (name != NULL) > 1)
        return cli_usage_error(cmd, "give one of --bearing NAME, --geometry z=..,d=..,D=..,angle=.. and "
                                    "--orders bpfo=..,bpfi=..,bsf=..,ftf=.. (got %s%s%s)",
                               name ? "--bearing " : "", geometry ? "--geometry " : "", orders ? "--orders" : "");
    if (catalogue && (geometry || orders))
        return cli_usage_error(cmd, "--catalogue names bearings for --bearing; it does not go with %s",
                               geometry ? "--geometry" : "--orders");
    if (geometry) {
        if ((st = spall_bearing_from_geometry(geometry, b))) return cli_fail(cmd, st);
        return 0;
    }
    if (orders) {
        if ((st = spall_orders_parse(orders, ord))) return cli_fail(cmd, st);
        memset(b, 0, sizeof *b);
        snprintf(b->name, sizeof b->name, "orders");
        snprintf(b->description, sizeof b->description, "fault orders bpfo %g, bpfi %g, bsf %g, ftf %g",
                 ord->bpfo, ord->bpfi, ord->bsf, ord->ftf);
        snprintf(b->source, sizeof b->source, "--orders %.200s", orders);
        *use_orders = 1;
        return 0;
    }
    if (!name) name = default_name;
    if (!name) return cli_usage_error(cmd, "--bearing NAME is required, or --geometry or --orders (see 'spall bearings')");
    if (catalogue) {
        int found = 0;
        if ((st = spall_catalogue_file_find(catalogue, name, b, &found))) return cli_fail(cmd, st);
        if (found) return 0;
    }
    if ((st = spall_catalogue_find(name, b))) {
        if (catalogue) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", spall_last_error());
            st = SPALL_ERROR(st, "%s (nor in --catalogue %s)", msg, catalogue);
        }
        return cli_fail(cmd, st);
    }
    return 0;
}

static void usage(FILE *f)
{
    fprintf(f, "spall %s — rolling-element bearing dynamics and vibration analysis\n\n"
               "usage: spall <command> [options]     (spall <command> --help for details)\n\n"
               "commands:\n", SPALL_VERSION_STRING);
    for (size_t i = 0; i < cli_n_commands; i++)
        fprintf(f, "  %-11s %s\n", cli_commands[i].name, cli_commands[i].summary);
    fprintf(f, "\noptions:\n  --version   print the version\n  --help      this text\n"
               "  --man       the man page (roff; installed as spall.1)\n"
               "  --bash-completion  the bash completion script (installed by cmake --install)\n\n"
               "Every option takes its value as --opt value or --opt=value; numbers may carry units\n"
               "(--rpm 1797rpm, --fs 12kHz).\n\n"
               "exit codes: 0 success, 1 run-time failure, 2 bad input\n"
               "docs: README.md, docs/ (architecture, models, case-format, validation, performance, python, matlab)\n");
}

int cli_main(int argc, char **argv)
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
    if (cli_is(argv[1], "--man")) { /* the man page, spall.1 (installed by cmake --install) */
        cli_write_man(stdout);
        return 0;
    }
    if (cli_is(argv[1], "--bash-completion")) {
        cli_write_bash_completion(stdout);
        return 0;
    }
    for (size_t i = 0; i < cli_n_commands; i++) {
        if (strcmp(argv[1], cli_commands[i].name) == 0) {
            if (cli_wants_help(argc - 1, argv + 1)) {
                fputs(cli_commands[i].usage, stdout);
                return 0;
            }
            char **args = NULL;
            int n = cli_normalize_args(&cli_commands[i], argc - 1, argv + 1, &args);
            if (!args) return n;
            int rc = cli_commands[i].run(n, args);
            free(args);
            return rc;
        }
    }
    fprintf(stderr, "spall: error: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return 2;
}
