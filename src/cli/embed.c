/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libspall-cli: the tool's commands, callable in-process with their output captured
 * (include/spall/cli.h). */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "spall/cli.h"
#include "spall/version.h"

void (*cli_progress_hook)(double t, double t_end, void *user) = NULL;
void *cli_progress_user = NULL;

void spall_cli_set_progress(void (*fn)(double t, double t_end, void *user), void *user)
{
    cli_progress_hook = fn;
    cli_progress_user = user;
}

const char *spall_cli_version(void)
{
    return SPALL_VERSION_STRING;
}

void spall_cli_free(char *p)
{
    free(p);
}

int spall_cli_run(int argc, const char *const *argv, char **out, char **err)
{
    if (out) *out = NULL;
    if (err) *err = NULL;
    if (argc < 1 || !argv) return 2;
    /* argv for cli_main: "spall" then the caller's words (copied: commands may keep them) */
    char **v = calloc((size_t)argc + 2, sizeof *v);
    if (!v) return 1;
    v[0] = "spall";
    for (int i = 0; i < argc; i++) v[i + 1] = (char *)argv[i];
    char *obuf = NULL, *ebuf = NULL;
    size_t olen = 0, elen = 0;
    FILE *fo = open_memstream(&obuf, &olen), *fe = open_memstream(&ebuf, &elen);
    if (!fo || !fe) {
        if (fo) fclose(fo);
        if (fe) fclose(fe);
        free(obuf);
        free(ebuf);
        free(v);
        return 1;
    }
    fflush(stdout);
    fflush(stderr);
    FILE *so = stdout, *se = stderr;
    stdout = fo;
    stderr = fe;
    int rc = cli_main(argc + 1, v);
    fflush(fo);
    fflush(fe);
    stdout = so;
    stderr = se;
    fclose(fo);
    fclose(fe);
    free(v);
    if (out) *out = obuf; else free(obuf);
    if (err) *err = ebuf; else free(ebuf);
    return rc;
}
