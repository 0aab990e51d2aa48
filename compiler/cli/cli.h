/*
 * cli.h — the whirl command line: options shared by the commands, and
 * the commands themselves (cmd_*.c).
 */
#ifndef WHIRL_CLI_H
#define WHIRL_CLI_H

#include "compiler/session/session.h"
#include "runtime/base/units.h"

#include <stdbool.h>

enum { CLI_MAX_SETS = 64 };

typedef struct cli_opts {
    const char *command;
    const char *file;
    const char *out; /* --out DIR / -o FILE */
    bool has_speed;  /* --speed Q */
    double speed;
    bool has_speeds; /* --speeds FROM:TO:STEP */
    double from, to, step;
    int modes;             /* --modes N, 0: from the model */
    const char *reference; /* --reference ROTOR */
    param_override sets[CLI_MAX_SETS];
    int nsets;
    bool quiet;
    bool resume;          /* --resume */
    bool plot;            /* --plot (whirl run) */
    int threads;          /* --threads N */
    double max_output;    /* --max-output SIZE (bytes; 0: the default) */
    const char *analysis; /* --analysis KIND or N */
    double max_memory;    /* --max-memory SIZE, bytes; 0: the default */
    int about;            /* --about: 0 from the model, 1 rest, 2 equilibrium */
    int argc;             /* the command line, for result metadata */
    char **argv;
} cli_opts;

/* Option letters a command accepts: s speed, S speeds, m modes, o out,
   r reference, p set, q quiet, a analysis, t threads, R resume,
   M max-memory, b about. */
int cli_parse(int argc, char **argv, const char *accepts, cli_opts *o);
void cli_opts_free(cli_opts *o);

/* The session of a command: its model, values set, results base and how
   to run (prefix of messages: "whirl COMMAND"); it borrows o. */
session cli_session(const cli_opts *o, char *who, size_t whosize);

/* The reference rotor chosen by --reference, or the model's default; −1
   (message printed) if the name is unknown or not independent. */
int cli_reference(const cli_opts *o, const ir_model *ir, int fallback);

/* Is --help or -h among argv[1..argc)?  Then text is printed on stdout. */
int cli_wants_help(int argc, char **argv, const char *text);

int cmd_check(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_emit(int argc, char **argv); /* emit and build (cmd_emit.c) */
int cmd_script(int argc, char **argv);
int cmd_ir(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_campbell(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_static(int argc, char **argv);

/* whirl run --plot: the figures and report of the results base (cmd_plot.c);
   a failure is reported, and is not the run's. */
int cli_plot_after_run(const char *base, int quiet);

#endif
