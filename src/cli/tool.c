/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall command-line tool: main() (the rest of the tool is in the other src/cli files,
 * which also build libspall-cli for the Python package and the MEX interface). */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"

/* Every byte written to standard output is checked, at the end included: a full disk or
 * /dev/full loses the output, which is a run-time failure (exit 1), never exit 0. (Here, not
 * in cli_main: libspall-cli runs command lines in-process and must not close stdout.) */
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

int main(int argc, char **argv)
{
    /* a file-size limit (ulimit -f) makes write(2) fail with EFBIG, reported with the
     * file's name, instead of killing the process with no message */
    signal(SIGXFSZ, SIG_IGN);
    return finish_stdout(cli_main(argc, argv));
}
