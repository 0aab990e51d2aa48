/*
 * cmd_modal.c — `whirl modes` and `whirl campbell`: run the modal analyses,
 * print a readable table, write the results folder.
 */
#include "compiler/cli/cli.h"

#include "runtime/assemble.h"
#include "runtime/campbell.h"
#include "runtime/modal_io.h"
#include "runtime/modal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RPM(w) ((w)*30.0 / M_PI)
#define HZ(w)  ((w) / (2.0 * M_PI))

static const char modes_help[] =
    "usage: whirl modes MODEL.rotor [--speed Q] [--reference ROTOR] [--modes N]\n"
    "                   [--about rest|equilibrium] [--out DIR] [--set NAME=VALUE]...\n"
    "                   [--max-memory SIZE] [--quiet]\n"
    "\n"
    "Damped natural frequencies, damping ratios, log decrements, whirl directions\n"
    "and mode shapes at one speed of the reference rotor (other rotors follow\n"
    "their speed relations).  Defaults come from the model's 'analysis modes'\n"
    "block, else the design speed and 10 modes.  Writes modes.json, modes.csv\n"
    "and mode_shapes.csv to DIR/modes/ (DIR defaults to results/<model>/), the folder\n"
    "of the model's modes analysis, as `whirl run` does.  The eigen-solver is dense:\n"
    "its memory (about 160 n^2 bytes for n DOFs) is estimated first, and refused above\n"
    "SIZE (default: half the physical memory).  --about equilibrium linearises about the\n"
    "static equilibrium with the nonlinear elements' tangents (as 'about equilibrium;'\n"
    "in the block, which it overrides; rest: the linear model).\n";

static const char campbell_help[] =
    "usage: whirl campbell MODEL.rotor [--speeds FROM:TO:STEP] [--reference ROTOR]\n"
    "                      [--modes N] [--about rest|equilibrium] [--out DIR]\n"
    "                      [--set NAME=VALUE]... [--max-memory SIZE] [--quiet]\n"
    "\n"
    "Campbell diagram over a range of reference-rotor speeds, modes tracked by\n"
    "mode-shape correlation, and the critical speeds where each rotor's 1X line\n"
    "crosses a mode (found by root-finding).  Speeds like 0:15000:250rpm.\n"
    "Defaults come from the model's 'analysis campbell' block.  Writes\n"
    "campbell.json, campbell.csv and critical_speeds.csv to DIR/campbell/.  Memory as\n"
    "for whirl modes (--max-memory); --about as for whirl modes (the equilibrium solved\n"
    "once, its tangents held at every speed).\n";

static const ir_analysis *find_analysis(const ir_model *ir, ir_analysis_kind kind)
{
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == kind) return &ir->analyses[i];
    return NULL;
}

/* Shared set-up: options, compile, assemble. */
typedef struct job {
    cli_opts o;
    session s;
    char who[64];
    front_unit unit;
    ir_model *ir;
    asm_system sys;
    char *dir;
    int ref;
} job;

static int job_start(job *j, int argc, char **argv, ir_analysis_kind kind)
{
    memset(j, 0, sizeof *j);
    int rc = cli_parse(argc, argv, "sSmorpqMb", &j->o);
    if (rc) return rc;
    j->s = cli_session(&j->o, j->who, sizeof j->who);
    j->ir = session_compile(&j->s, &j->unit);
    if (!j->ir) return EXIT_MODEL_ERROR;
    if ((rc = session_memory_modes(&j->s, j->ir, kind, j->o.modes))) return rc; /* --modes */
    if ((rc = asm_build(j->ir, &j->sys)) != 0) {
        fprintf(stderr, "whirl %s: %s assembling %d DOFs\n", j->o.command, asm_strerror(rc),
                j->ir->ndof);
        return EXIT_RUN_ERROR;
    }
    char err[512];
    j->dir = session_dir_of(&j->s, j->ir, kind, err, sizeof err);
    if (j->dir) return 0;
    fprintf(stderr, "whirl %s: %s\n", j->o.command, err);
    return EXIT_USAGE;
}

/* The maneuver the model's analysis flies, as the modes see it; and the
   equilibrium it is linearised about (--about, else the block's
   `about`), the reference rotor ref at w. */
static int job_maneuver(job *j, const ir_analysis *a, int ref, double w)
{
    char err[256];
    if (asm_set_maneuver(&j->sys, j->ir, ir_maneuver_of(j->ir, a), err, sizeof err)) {
        fprintf(stderr, "whirl %s: %s\n", j->o.command, err);
        return -1;
    }
    int about = j->o.about ? j->o.about == 2 : a && a->about_equilibrium;
    if (about && session_about_equilibrium(&j->s, j->ir, &j->sys, ref, w, j->o.command)) return -1;
    return 0;
}

static void job_end(job *j)
{
    asm_free(&j->sys);
    ir_free(j->ir);
    front_unit_free(&j->unit);
    cli_opts_free(&j->o);
    free(j->dir);
}

int cmd_modes(int argc, char **argv)
{
    if (cli_wants_help(argc, argv, modes_help)) return 0;
    job j;
    int rc = job_start(&j, argc, argv, IR_ANALYSIS_MODES);
    if (rc) {
        job_end(&j);
        return rc;
    }
    const ir_analysis *a = find_analysis(j.ir, IR_ANALYSIS_MODES);
    int ref = cli_reference(&j.o, j.ir, a ? a->reference : j.ir->reference);
    if (ref < 0) {
        job_end(&j);
        return EXIT_USAGE;
    }
    double w = j.o.has_speed              ? j.o.speed
               : a && ref == a->reference ? a->speed
                                          : j.ir->rotors[ref].speed;
    int nmodes = j.o.modes ? j.o.modes : a ? a->nmodes : 10;
    if (job_maneuver(&j, a, ref, w)) {
        job_end(&j);
        return EXIT_RUN_ERROR;
    }
    rc = session_modes(&j.s, j.ir, &j.sys, ref, w, nmodes, j.dir);
    job_end(&j);
    return rc;
}

int cmd_campbell(int argc, char **argv)
{
    if (cli_wants_help(argc, argv, campbell_help)) return 0;
    job j;
    int rc = job_start(&j, argc, argv, IR_ANALYSIS_CAMPBELL);
    if (rc) {
        job_end(&j);
        return rc;
    }
    const ir_analysis *a = find_analysis(j.ir, IR_ANALYSIS_CAMPBELL);
    int ref = cli_reference(&j.o, j.ir, a ? a->reference : j.ir->reference);
    if (ref < 0 || (!j.o.has_speeds && !a)) {
        if (ref >= 0)
            fprintf(stderr, "whirl campbell: give --speeds FROM:TO:STEP or an 'analysis campbell' "
                            "block in the model\n");
        job_end(&j);
        return EXIT_USAGE;
    }
    double from = j.o.has_speeds ? j.o.from : a->speed_from;
    double to = j.o.has_speeds ? j.o.to : a->speed_to;
    double step = j.o.has_speeds ? j.o.step : a->speed_step;
    int nmodes = j.o.modes ? j.o.modes : a ? a->nmodes : 8;
    if (cb_speed_count(from, to, step) > 10001) {
        fprintf(stderr, "whirl campbell: too many speeds; make the step larger\n");
        job_end(&j);
        return EXIT_USAGE;
    }
    if (job_maneuver(&j, a, ref, a && ref == a->reference ? a->speed : 0.0)) {
        job_end(&j);
        return EXIT_RUN_ERROR;
    }
    rc = session_campbell(&j.s, j.ir, &j.sys, ref, from, to, step, nmodes, j.dir);
    job_end(&j);
    return rc;
}
