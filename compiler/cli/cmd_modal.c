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
    "                   [--out DIR] [--set NAME=VALUE]... [--quiet]\n"
    "\n"
    "Damped natural frequencies, damping ratios, log decrements, whirl directions\n"
    "and mode shapes at one speed of the reference rotor (other rotors follow\n"
    "their speed relations).  Defaults come from the model's 'analysis modes'\n"
    "block, else the design speed and 10 modes.  Writes modes.json, modes.csv\n"
    "and mode_shapes.csv to DIR (default results/<model>/).\n";

static const char campbell_help[] =
    "usage: whirl campbell MODEL.rotor [--speeds FROM:TO:STEP] [--reference ROTOR]\n"
    "                      [--modes N] [--out DIR] [--set NAME=VALUE]... [--quiet]\n"
    "\n"
    "Campbell diagram over a range of reference-rotor speeds, modes tracked by\n"
    "mode-shape correlation, and the critical speeds where each rotor's 1X line\n"
    "crosses a mode (found by root-finding).  Speeds like 0:15000:250rpm.\n"
    "Defaults come from the model's 'analysis campbell' block.  Writes\n"
    "campbell.json, campbell.csv and critical_speeds.csv to DIR.\n";

static int wants_help(int argc, char **argv, const char *text)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(text, stdout);
            return 1;
        }
    return 0;
}

static const ir_analysis *find_analysis(const ir_model *ir, ir_analysis_kind kind)
{
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == kind) return &ir->analyses[i];
    return NULL;
}

/* Shared set-up: options, compile, assemble. */
typedef struct job {
    cli_opts o;
    front_unit unit;
    ir_model *ir;
    asm_system sys;
    char *dir;
    int ref;
} job;

static int job_start(job *j, int argc, char **argv)
{
    memset(j, 0, sizeof *j);
    int rc = cli_parse(argc, argv, "sSmorpq", &j->o);
    if (rc) return rc;
    j->ir = cli_compile(&j->o, &j->unit);
    if (!j->ir) return EXIT_MODEL_ERROR;
    if (asm_build(j->ir, &j->sys) != 0) {
        fprintf(stderr, "whirl %s: out of memory assembling %d DOFs\n", j->o.command, j->ir->ndof);
        return EXIT_RUN_ERROR;
    }
    j->dir = j->o.out ? strdup(j->o.out) : cli_results_dir(&j->o);
    return j->dir ? 0 : EXIT_RUN_ERROR;
}

static void job_end(job *j)
{
    asm_free(&j->sys);
    ir_free(j->ir);
    front_unit_free(&j->unit);
    cli_opts_free(&j->o);
    free(j->dir);
}

static void print_speeds(const ir_model *ir, const double *speeds)
{
    for (int r = 0; r < ir->nrotors; r++)
        printf("%s%s %.6g rpm", r ? ", " : "", ir->rotors[r].name, RPM(speeds[r]));
}

static void print_mode_table(const ir_model *ir, const double *speeds, const modal_result *mr)
{
    printf("modes at ");
    print_speeds(ir, speeds);
    printf("  (%d DOFs)\n", ir->ndof);
    printf("  mode     freq [Hz]   freq [rad/s]   damping ratio   log dec   whirl\n");
    for (int k = 0; k < mr->nmodes; k++) {
        const modal_mode *md = &mr->modes[k];
        printf("  %4d  %12.4f  %13.4f   %13.5f  %8.5f   %s\n", k + 1, HZ(md->freq), md->freq,
               md->zeta, md->logdec, modal_whirl_name(md->whirl));
    }
    if (mr->nrigid)
        printf("  (%d rigid-body mode%s left out)\n", mr->nrigid, mr->nrigid > 1 ? "s" : "");
    if (mr->nreal)
        printf("  (%d non-oscillating eigenvalue%s left out)\n", mr->nreal,
               mr->nreal > 1 ? "s" : "");
}

int cmd_modes(int argc, char **argv)
{
    if (wants_help(argc, argv, modes_help)) return 0;
    job j;
    int rc = job_start(&j, argc, argv);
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
    rc = run_modes(j.ir, &j.sys, ref, w, nmodes, j.dir, j.o.file, j.o.quiet);
    job_end(&j);
    return rc;
}

int run_modes(const ir_model *ir, const asm_system *sys, int ref, double w, int nmodes,
              const char *dir, const char *model, int quiet)
{
    double *speeds = malloc((size_t)ir->nrotors * sizeof *speeds);
    modal_result mr;
    char err[512];
    if (!speeds) return EXIT_RUN_ERROR;
    ir_rotor_speeds(ir, ref, w, speeds);
    if (modal_solve(ir, sys, speeds, w < 0 ? -1 : 1, nmodes, &mr, err, sizeof err)) {
        fprintf(stderr, "whirl modes: %s\n", err);
        free(speeds);
        return EXIT_RUN_ERROR;
    }
    if (!quiet) print_mode_table(ir, speeds, &mr);
    run_info ri = {"modes", model, ref};
    int rc = 0;
    if (mio_write_modes(dir, &ri, ir, speeds, &mr, err, sizeof err)) {
        fprintf(stderr, "whirl modes: %s\n", err);
        rc = EXIT_RUN_ERROR;
    } else if (!quiet) {
        printf("results: %s/modes.json, modes.csv, mode_shapes.csv\n", dir);
    }
    modal_free(&mr);
    free(speeds);
    return rc;
}

static void progress(void *ctx, int done, int total)
{
    (void)ctx;
    fprintf(stderr, "\rcampbell: %d/%d speeds", done, total);
    if (done == total) fputs("\r\033[K", stderr);
    fflush(stderr);
}

static void print_campbell(const ir_model *ir, const cb_result *cb)
{
    int rows = cb->nspeeds < 12 ? cb->nspeeds : 12;
    printf("Campbell diagram, %s from %.6g to %.6g rpm (%d speeds), natural frequencies [Hz]:\n",
           ir->rotors[cb->reference].name, RPM(cb->speeds[0]), RPM(cb->speeds[cb->nspeeds - 1]),
           cb->nspeeds);
    printf("  %10s", "rpm");
    for (int m = 0; m < cb->ncurves; m++) printf("   mode %-3d", m + 1);
    printf("\n");
    for (int i = 0; i < rows; i++) {
        int k = rows > 1 ? (int)((long)i * (cb->nspeeds - 1) / (rows - 1)) : 0;
        printf("  %10.1f", RPM(cb->speeds[k]));
        for (int m = 0; m < cb->ncurves; m++) {
            size_t at = (size_t)m * cb->nspeeds + k;
            printf("  %8.2f%s", HZ(cb->freq[at]),
                   cb->whirl[at] == WHIRL_FORWARD    ? "F"
                   : cb->whirl[at] == WHIRL_BACKWARD ? "B"
                                                     : " ");
        }
        printf("\n");
    }
    printf("  (F forward, B backward whirl)\n");
}

static void print_critical(const ir_model *ir, const cb_result *cb)
{
    printf("critical speeds (1X excitation lines crossing the tracked modes):\n");
    if (cb->ncrit == 0) {
        printf("  none in the range\n");
        return;
    }
    printf("  excitation  mode  whirl      rotor speed [rpm]  %s speed [rpm]  freq [Hz]  damping\n",
           ir->rotors[cb->reference].name);
    for (int i = 0; i < cb->ncrit; i++) {
        const cb_critical *c = &cb->crit[i];
        printf("  %-6s 1X  %5d  %-9s  %17.2f  %14.2f  %9.3f  %7.4f\n", ir->rotors[c->rotor].name,
               c->curve + 1, modal_whirl_name(c->whirl), RPM(c->rotor_speed), RPM(c->ref_speed),
               HZ(c->freq), c->zeta);
    }
}

int cmd_campbell(int argc, char **argv)
{
    if (wants_help(argc, argv, campbell_help)) return 0;
    job j;
    int rc = job_start(&j, argc, argv);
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
    rc = run_campbell(j.ir, &j.sys, ref, from, to, step, nmodes, j.dir, j.o.file, j.o.quiet);
    job_end(&j);
    return rc;
}

int run_campbell(const ir_model *ir, const asm_system *sys, int ref, double from, double to,
                 double step, int nmodes, const char *dir, const char *model, int quiet)
{
    cb_result cb;
    char err[512];
    int rc = 0, tty = !quiet && isatty(STDERR_FILENO);
    if (cb_run(ir, sys, ref, from, to, step, nmodes, tty ? progress : NULL, NULL, &cb, err,
               sizeof err)) {
        fprintf(stderr, "whirl campbell: %s\n", err);
        return EXIT_RUN_ERROR;
    }
    if (!quiet) {
        print_campbell(ir, &cb);
        print_critical(ir, &cb);
    }
    run_info ri = {"campbell", model, ref};
    if (mio_write_campbell(dir, &ri, ir, &cb, err, sizeof err)) {
        fprintf(stderr, "whirl campbell: %s\n", err);
        rc = EXIT_RUN_ERROR;
    } else if (!quiet) {
        printf("results: %s/campbell.json, campbell.csv, critical_speeds.csv\n", dir);
    }
    cb_free(&cb);
    return rc;
}
