/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall command-line tool: main() (the rest of the tool is in the other src/cli files,
 * which also build libspall-cli for the Python package and the MEX interface). */
#include <errno.h>
#include <malloc.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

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
#ifdef M_MMAP_THRESHOLD
    /* the analysis allocates and frees buffers of the record's size (1 MB for 10 s at 12
     * kHz) at every stage: kept in the heap for reuse instead of mapped and unmapped, each
     * page is faulted in once per process, not once per buffer (chosen: 256 MiB) */
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#ifdef MADV_HUGEPAGE
    /* and the first 64 MiB of the heap (chosen) in transparent huge pages where the system
     * allows them on request (madvise mode): a 2 MiB page is one fault where 512 small pages
     * are 512; the block goes back to the heap's free list, not to the system */
    {
        size_t sz = (size_t)64 << 20;
        char *blk = malloc(sz);
        if (blk) {
            uintptr_t lo = ((uintptr_t)blk + ((2u << 20) - 1)) & ~(uintptr_t)((2u << 20) - 1);
            uintptr_t hi = ((uintptr_t)blk + sz) & ~(uintptr_t)((2u << 20) - 1);
            if (hi > lo) (void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
            free(blk);
        }
    }
#endif
#endif
    return finish_stdout(cli_main(argc, argv));
}
