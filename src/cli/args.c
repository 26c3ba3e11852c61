/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall CLI: the option conventions shared by every subcommand, from each command's
 * option list (cli_command.opts):
 *   --opt value and --opt=value are the same;
 *   an option the command does not have is an "unknown option" (with the nearest name);
 *   an option that takes a value and has none (end of the line, or the next word is an
 *   option: `--out --force`) "needs a value";
 *   an option that takes one value, given twice, is an error (only --set and --param
 *   repeat);
 *   a switch given a value (`--json=1`) is an error.
 * The same lists give the man page and the bash completion script (cli_write_man,
 * cli_write_bash_completion). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/units.h"
#include "spall/version.h"

/* One option of a command's list: its names ("--out", "-o"), value and repeat flags. */
typedef struct opt_spec {
    char names[4][32];
    int n_names;
    int value;  /* takes a value   */
    int repeat; /* may be repeated */
} opt_spec;

#define MAX_OPTS 48

/* Split cmd->opts into specs; returns the count. */
static int parse_specs(const char *opts, opt_spec *sp, int max)
{
    int n = 0;
    const char *p = opts ? opts : "";
    while (*p && n < max) {
        while (*p == ' ') p++;
        if (!*p) break;
        size_t len = strcspn(p, " ");
        char tok[128];
        snprintf(tok, sizeof tok, "%.*s", (int)(len < sizeof tok ? len : sizeof tok - 1), p);
        p += len;
        opt_spec *s = &sp[n++];
        memset(s, 0, sizeof *s);
        char *eq = strchr(tok, '=');
        if (eq) {
            s->value = 1;
            s->repeat = eq[1] == '*';
            *eq = '\0';
        }
        for (char *q = tok; *q && s->n_names < 4;) {
            size_t l = strcspn(q, "|");
            snprintf(s->names[s->n_names++], sizeof s->names[0], "%.*s", (int)l, q);
            q += l;
            if (*q == '|') q++;
        }
    }
    return n;
}

static int find_spec(const opt_spec *sp, int n, const char *name, size_t len)
{
    for (int k = 0; k < n; k++)
        for (int j = 0; j < sp[k].n_names; j++)
            if (strlen(sp[k].names[j]) == len && strncmp(sp[k].names[j], name, len) == 0) return k;
    return -1;
}

/* Does `a` look like an option (rather than a value such as "-3" or "-")? */
static int looks_like_option(const char *a, const opt_spec *sp, int n)
{
    if (a[0] != '-' || !a[1]) return 0;
    if (a[1] == '-') return 1;
    size_t len = strcspn(a, "=");
    return find_spec(sp, n, a, len) >= 0;
}

int cli_normalize_args(const cli_command *cmd, int argc, char **argv, char ***out)
{
    opt_spec sp[MAX_OPTS];
    int n = parse_specs(cmd->opts, sp, MAX_OPTS);
    const char *seen[MAX_OPTS] = {0};
    size_t strbytes = 0;
    for (int i = 0; i < argc; i++) strbytes += strlen(argv[i]) + 1;
    /* one block: the pointer array (at most 2 argc + 1), then the copies of option names */
    size_t nptr = 2 * (size_t)argc + 1;
    char **v = malloc(nptr * sizeof *v + strbytes);
    if (!v) {
        fprintf(stderr, "spall %s: error: out of memory\n", cmd->name);
        return 1;
    }
    char *store = (char *)(v + nptr);
    int m = 0;
    v[m++] = argv[0];
    for (int i = 1; i < argc; i++) {
        char *a = argv[i];
        if (!looks_like_option(a, sp, n)) {
            v[m++] = a;
            continue;
        }
        const char *eq = a[1] == '-' ? strchr(a, '=') : NULL;
        size_t len = eq ? (size_t)(eq - a) : strlen(a);
        int k = find_spec(sp, n, a, len);
        if (k < 0) {
            /* the nearest option name, when it is close */
            const char *best = NULL;
            size_t bd = (size_t)-1;
            char name[128];
            snprintf(name, sizeof name, "%.*s", (int)(len < sizeof name ? len : sizeof name - 1), a);
            for (int q = 0; q < n; q++)
                for (int j = 0; j < sp[q].n_names; j++) {
                    size_t d = spall_edit_distance(name, sp[q].names[j]);
                    if (d < bd) {
                        bd = d;
                        best = sp[q].names[j];
                    }
                }
            free(v);
            if (best && bd <= 3)
                return cli_usage_error(cmd->name, "unknown option '%s' (did you mean '%s'?)", name, best);
            return cli_usage_error(cmd->name, "unknown option '%s'", name);
        }
        const char *canon = sp[k].names[0];
        if (!sp[k].value) {
            if (eq) {
                free(v);
                return cli_usage_error(cmd->name, "option '%s' takes no value (got '%s')", canon, a);
            }
            v[m++] = a;
            continue;
        }
        char *val = NULL;
        if (eq)
            val = (char *)eq + 1;
        else if (i + 1 < argc && !looks_like_option(argv[i + 1], sp, n))
            val = argv[++i];
        if (!val || !*val) {
            free(v);
            if (!eq && i + 1 < argc)
                return cli_usage_error(cmd->name, "option '%s' needs a value (got the option '%s')", canon,
                                       argv[i + 1]);
            return cli_usage_error(cmd->name, "option '%s' needs a value", canon);
        }
        if (!sp[k].repeat && seen[k]) {
            const char *first = seen[k];
            free(v);
            return cli_usage_error(cmd->name, "option '%s' given twice ('%s' and '%s'); give it once", canon,
                                   first, val);
        }
        seen[k] = val;
        memcpy(store, a, len);
        store[len] = '\0';
        v[m++] = store;
        store += len + 1;
        v[m++] = val;
    }
    v[m] = NULL;
    *out = v;
    return m; /* the new argc (>= 1) */
}

/* ------------------------------------------------------------ man page, completion */

/* roff-escape a line: backslashes, and a leading '.' or '\''. */
static void roff_text(FILE *f, const char *s, size_t len)
{
    if (len && (s[0] == '.' || s[0] == '\'')) fputs("\\&", f);
    for (size_t i = 0; i < len; i++) {
        if (s[i] == '\\')
            fputs("\\e", f);
        else if (s[i] == '-')
            fputs("\\-", f);
        else
            fputc(s[i], f);
    }
}

static void roff_block(FILE *f, const char *text)
{
    fputs(".nf\n", f);
    for (const char *p = text; *p;) {
        size_t l = strcspn(p, "\n");
        roff_text(f, p, l);
        fputc('\n', f);
        p += l;
        if (*p == '\n') p++;
    }
    fputs(".fi\n", f);
}

void cli_write_man(FILE *f)
{
    fprintf(f, ".TH SPALL 1 \"\" \"spall %s\" \"User Commands\"\n", SPALL_VERSION_STRING);
    fputs(".SH NAME\nspall \\- rolling\\-element bearing dynamics and vibration analysis\n"
          ".SH SYNOPSIS\n.B spall\n.I command\n[\\fIoptions\\fR]\n"
          ".SH DESCRIPTION\n"
          "spall simulates the vibration of ball and roller bearings, healthy and with localized\n"
          "defects, and analyses vibration records (envelope analysis, fast kurtogram, fault\n"
          "diagnosis). Every option takes its value as \\fB\\-\\-opt value\\fR or "
          "\\fB\\-\\-opt=value\\fR; numbers given to options may carry units "
          "(\\fB\\-\\-rpm 1797rpm\\fR, \\fB\\-\\-fs 12kHz\\fR).\n"
          ".SH COMMANDS\n",
          f);
    for (size_t i = 0; i < cli_n_commands; i++) {
        const cli_command *c = &cli_commands[i];
        fputs(".SS ", f);
        roff_text(f, c->name, strlen(c->name));
        fputs("\n", f);
        roff_text(f, c->summary, strlen(c->summary));
        fputs(".\n.PP\n", f);
        roff_block(f, c->usage);
    }
    fputs(".SH EXIT STATUS\n0 success, 1 run\\-time failure (divergence, no convergence, interruption),\n"
          "2 bad input (the message names the file:line, flag or key, and the valid range).\n"
          ".SH SEE ALSO\nThe README and docs/ of the spall source (case\\-format.md, models.md, python.md).\n",
          f);
}

void cli_write_bash_completion(FILE *f)
{
    fputs("# bash completion for spall (generated by `spall --bash-completion`)\n"
          "_spall() {\n"
          "    local cur prev cmd opts\n"
          "    COMPREPLY=()\n"
          "    cur=\"${COMP_WORDS[COMP_CWORD]}\"\n"
          "    prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
          "    if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
          "        COMPREPLY=( $(compgen -W \"",
          f);
    for (size_t i = 0; i < cli_n_commands; i++) fprintf(f, "%s%s", i ? " " : "", cli_commands[i].name);
    fputs(" --help --version\" -- \"$cur\") )\n"
          "        return 0\n"
          "    fi\n"
          "    cmd=\"${COMP_WORDS[1]}\"\n"
          "    case \"$prev\" in\n"
          "        --bearing) COMPREPLY=( $(compgen -W \"$(spall bearings --json 2>/dev/null | "
          "sed -n 's/^[[:space:]]*\\\"name\\\":[[:space:]]*\\\"\\([^\\\"]*\\)\\\".*/\\1/p')\" -- \"$cur\") ); return 0 ;;\n"
          "        --out|-o|--check|--echo|--catalogue|--batch) COMPREPLY=( $(compgen -f -- \"$cur\") ); return 0 ;;\n",
          f);
    /* the other options with values: no word list */
    fputs("    esac\n    case \"$cmd\" in\n", f);
    for (size_t i = 0; i < cli_n_commands; i++) {
        opt_spec sp[MAX_OPTS];
        int n = parse_specs(cli_commands[i].opts, sp, MAX_OPTS);
        fprintf(f, "        %s) opts=\"", cli_commands[i].name);
        for (int k = 0; k < n; k++) fprintf(f, "%s%s", k ? " " : "", sp[k].names[0]);
        fputs(" --help\" ;;\n", f);
    }
    fputs("        *) opts=\"--help\" ;;\n"
          "    esac\n"
          "    if [[ \"$cur\" == -* ]]; then\n"
          "        COMPREPLY=( $(compgen -W \"$opts\" -- \"$cur\") )\n"
          "    else\n"
          "        COMPREPLY=( $(compgen -f -- \"$cur\") )\n"
          "    fi\n"
          "    return 0\n"
          "}\n"
          "complete -F _spall spall\n",
          f);
}
