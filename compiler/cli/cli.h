/*
 * cli.h — the whirl command line: options shared by the commands, and
 * the commands themselves (cmd_*.c).
 */
#ifndef WHIRL_CLI_H
#define WHIRL_CLI_H

#include "runtime/assemble.h"
#include "compiler/front.h"
#include "runtime/base/units.h"

#include <stdbool.h>

enum { CLI_MAX_SETS = 64 };

/* Exit codes. */
enum { EXIT_MODEL_ERROR = 1, EXIT_USAGE = 2, EXIT_RUN_ERROR = 3 };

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
    int threads;          /* --threads N */
    const char *analysis; /* --analysis KIND or N */
    int argc;             /* the command line, for result metadata */
    char **argv;
} cli_opts;

/* Option letters a command accepts: s speed, S speeds, m modes, o out,
   r reference, p set, q quiet. */
int cli_parse(int argc, char **argv, const char *accepts, cli_opts *o);
void cli_opts_free(cli_opts *o);

/* Compile o->file; on errors print diagnostics and return NULL.  Warnings
   are printed either way.  Caller frees unit and IR. */
ir_model *cli_compile(const cli_opts *o, front_unit *unit);

/* Default results folder: results/<model stem>/ (caller frees). */
char *cli_results_dir(const cli_opts *o);

/* The reference rotor chosen by --reference, or the model's default; −1
   (message printed) if the name is unknown or not independent. */
int cli_reference(const cli_opts *o, const ir_model *ir, int fallback);

/* The modal analyses, shared by `whirl modes|campbell` and `whirl run`:
   print, write the results folder; an exit code. */
int run_modes(const ir_model *ir, const asm_system *sys, int ref, double w, int nmodes,
              const char *dir, const char *model, int quiet);
int run_campbell(const ir_model *ir, const asm_system *sys, int ref, double from, double to,
                 double step, int nmodes, const char *dir, const char *model, int quiet);

int cmd_check(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_emit(int argc, char **argv); /* emit and build (cmd_emit.c) */
int cmd_script(int argc, char **argv);
/* `whirl run` after its options: compile o->file and run the analyses
   selected, each into its results folder.  Returns an exit code. */
int cli_run_analyses(const cli_opts *o);

/* Sweeps from the command line (cli_sweep.c): each point recompiles the
   model's text with the swept value set. */
struct sw_summary;
struct an_context;
int sw_run_cli(const cli_opts *o, const ir_model *ir, const ir_analysis *a,
               const struct an_context *cx, struct sw_summary *s, char *err, size_t errsize);
void sw_print(const ir_model *ir, const ir_analysis *a, const struct sw_summary *s,
              const char *dir);
int cmd_ir(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_campbell(int argc, char **argv);

#endif
