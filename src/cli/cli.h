/* spall CLI: shared helpers for the subcommands (internal to the tool). */
#ifndef SPALL_CLI_H
#define SPALL_CLI_H

#include <stddef.h>
#include <stdio.h>

#include <cJSON.h>

#include "spall/bearing.h"
#include "spall/setup.h"
#include "spall/status.h"

/* A subcommand: name, one-line summary, usage text, entry point. */
typedef struct cli_command {
    const char *name;
    const char *summary;
    const char *usage; /* full --help text */
    /* The options, space-separated: "--out|-o=" is an option with a value and an alias,
     * "--set=*" one that may repeat, "--json" a switch. main() checks argv against it
     * (unknown option, missing value, value given twice) and splits --opt=value, so a
     * command sees only "--opt value". The man page and bash completion come from it. */
    const char *opts;
    int (*run)(int argc, char **argv);
} cli_command;

/* Print "spall CMD: error: MSG" for the last library error and return the exit code. */
int cli_fail(const char *cmd, spall_status st);

/* Report a usage/flag error (exit code 2). */
int cli_usage_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Parse a finite number for a flag, within [lo, hi]; reports with the flag name. */
spall_status cli_parse_double(const char *flag, const char *text, double lo, double hi,
                              const char *unit, double *out);

/* Is argv[i] equal to one of the names ("--json")? */
int cli_is(const char *arg, const char *name);

/* True when --help or -h appears anywhere in argv. */
int cli_wants_help(int argc, char **argv);

/* Print JSON to stdout and free it. Returns 0. */
int cli_print_json(cJSON *root);

/* Resolve --bearing NAME (catalogue) into b. */
spall_status cli_bearing(const char *name, spall_bearing *b);

/* spall analyze --batch MANIFEST --out DIR (src/cli/cmd_analyze_batch.c); pass[npass]: the
 * command line's options for every record; threads (0: OMP_NUM_THREADS or all cores) run
 * records in parallel; resume continues a stopped or killed batch in DIR. */
int cli_analyze_batch(const char *manifest, const char *out, int force, int quiet, int threads, int resume,
                      char **pass, int npass);
/* The stop request of spall analyze (SIGINT/SIGTERM, src/cli/cmd_analyze.c): install the
 * handlers, ask, and set it (a batch's test hook). */
void cli_analyze_stop_install(void);
int cli_analyze_stop_requested(void);
void cli_analyze_stop_request(void);

/* The bearing options shared by freq and analyze: when a is --bearing, --geometry,
 * --orders or --catalogue, store v in the matching pointer and return 1; else 0. */
int cli_bearing_opt(const char *a, const char *v, const char **name, const char **geometry,
                    const char **orders, const char **catalogue);

/* The bearing of --bearing NAME, --geometry SPEC, --orders SPEC and --catalogue FILE (any
 * may be NULL; default_name when none of the first three is given): --geometry, --orders
 * and --bearing exclude each other (usage error); --bearing looks in FILE first, then in
 * the built-in catalogue. With --orders, *use_orders = 1 and *ord holds them (b is then a
 * stand-in named "orders" with no geometry). Returns 0, or the exit code after reporting. */
/* 1 when the folder out is the folder of the input (the input itself when is_dir): a run
 * never writes there (--force would delete the input). */
int cli_out_is_input_dir(const char *out, const char *input, int is_dir);

int cli_bearing_choice(const char *cmd, const char *name, const char *geometry, const char *orders,
                       const char *catalogue, const char *default_name, spall_bearing *b,
                       spall_orders *ord, int *use_orders);

/* Add a number to a JSON object, rejecting non-finite values (JSON has no NaN). */
void cli_json_num(cJSON *obj, const char *key, double v);

/* The head of a record command's summary.json (analyze, size): spall_result = kind, version,
 * schema, partial false, and input {path, kind, channel, samples, sample_rate_hz, rpm};
 * *in (may be NULL) receives the input object. */
struct spall_record;

/* A result's "frequencies" object: shaft, ftf, bpfo, bpfi, bsf, bsf2 in Hz. */
cJSON *cli_freqs_json(const spall_freqs *f);
cJSON *cli_record_summary(const char *kind, const char *input, const struct spall_record *rec, double fs,
                          double rpm, cJSON **in);

/* The subcommands (one file each under src/cli/). */
int cmd_bearings(int argc, char **argv);
int cmd_freq(int argc, char **argv);
int cmd_stiffness(int argc, char **argv);
int cmd_static(int argc, char **argv);
int cmd_case(int argc, char **argv);
int cmd_simulate(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_size(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_merge(int argc, char **argv);
int cmd_list(int argc, char **argv);

/* Check argv (argv[0] = the command name) against cmd->opts and rewrite it into *out
 * (a new array, free with free(); the strings are argv's or point into them): every
 * "--opt=value" becomes "--opt" "value". Returns 0, or prints the error and returns 2. */
int cli_normalize_args(const cli_command *cmd, int argc, char **argv, char ***out);

/* Write the man page (roff) or the bash completion script for every subcommand. */
void cli_write_man(FILE *f);
void cli_write_bash_completion(FILE *f);

/* The tool's entry point (src/cli/tool.c calls it; libspall-cli's spall_cli_run too). */
int cli_main(int argc, char **argv);

/* Optional progress hook of an embedding program (spall_cli_set_progress): when set,
 * spall simulate reports its progress to it instead of the terminal. */
extern void (*cli_progress_hook)(double t, double t_end, void *user);
extern void *cli_progress_user;

/* The table of subcommands (src/cli/commands.c). */
extern const cli_command cli_commands[];
extern const size_t cli_n_commands;



#endif
