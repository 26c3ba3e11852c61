/* SPDX-License-Identifier: GPL-3.0-or-later */
/* spall command-line tool: main() (the rest of the tool is in the other src/cli files,
 * which also build libspall-cli for the Python package and the MEX interface). */
#include "cli/cli.h"

int main(int argc, char **argv)
{
    return cli_main(argc, argv);
}
