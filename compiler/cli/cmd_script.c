/*
 * cmd_script.c — `whirl script FILE.lua [ARGS...]`: run a Lua 5.4 script
 * with the whirl module (compiler/lua/, docs/lua.md).
 */
#include "compiler/cli/cli.h"

#include "compiler/lua/lw.h"

#include <stdio.h>
#include <string.h>

static const char script_help[] =
    "usage: whirl script [--sandbox] SCRIPT.lua [ARGS...]\n"
    "\n"
    "Runs a Lua 5.4 script with the module 'whirl' loaded (also as require \"whirl\"):\n"
    "load models, set their params and fields, run analyses and get the results as\n"
    "Lua values.  ARGS are in the table 'arg'.  See docs/lua.md.\n"
    "\n"
    "  --sandbox   for a script from elsewhere: no io, os, package, debug, dofile,\n"
    "              loadfile; load takes text only; require gives 'whirl' alone.\n"
    "              The whirl module still reads models and writes results.\n";

int cmd_script(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        fputs(script_help, argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_USAGE : 0;
    }
    int sandbox = !strcmp(argv[1], "--sandbox");
    if (sandbox && argc < 3) {
        fputs(script_help, stderr);
        return EXIT_USAGE;
    }
    return lw_run_script(argv[1 + sandbox], argc - 2 - sandbox, argv + 2 + sandbox, sandbox);
}
