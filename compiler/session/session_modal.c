/*
 * session_modal.c — the modal analyses of a session (session.h): modes at
 * one speed and the Campbell diagram over a range, printed as tables and
 * written to their results folder (runtime/modal_io.h).  `whirl modes`,
 * `whirl campbell` and the modes or campbell analyses of `whirl run` all
 * come here.
 */
#include "compiler/session/session.h"

#include "runtime/campbell.h"
#include "runtime/modal.h"
#include "runtime/modal_io.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RPM(w) ((w)*30.0 / M_PI)
#define HZ(w)  ((w) / (2.0 * M_PI))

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

int session_modes(const session *s, const ir_model *ir, const asm_system *sys, int ref, double w,
                  int nmodes, const char *dir)
{
    char settings[160];
    snprintf(settings, sizeof settings, "modes reference %d speed %a modes %d", ref, w, nmodes);
    dv_run run;
    char err[512];
    if (session_begin(s, ir, "modes", settings, dir, &run, err, sizeof err)) {
        fprintf(stderr, "%s: modes: %s\n", s->who, err);
        return EXIT_RUN_ERROR;
    }
    double *speeds = malloc((size_t)ir->nrotors * sizeof *speeds);
    modal_result mr;
    if (!speeds) {
        fprintf(stderr, "%s: modes: out of memory\n", s->who);
        session_end(&run, 0, NULL, 0);
        return EXIT_RUN_ERROR;
    }
    ir_rotor_speeds(ir, ref, w, speeds);
    if (modal_solve(ir, sys, speeds, w < 0 ? -1 : 1, nmodes, &mr, err, sizeof err)) {
        fprintf(stderr, "%s: modes: %s\n", s->who, err);
        free(speeds);
        session_end(&run, 0, NULL, 0);
        return EXIT_RUN_ERROR;
    }
    if (!s->quiet) print_mode_table(ir, speeds, &mr);
    rwarn_list warn;
    rwarn_init(&warn);
    run_info ri = {"modes", s->path, ref, &warn};
    int rc = 0;
    if (mio_write_modes(run.stage, &ri, ir, speeds, &mr, err, sizeof err) ||
        session_end(&run, 1, err, sizeof err)) {
        session_end(&run, 0, NULL, 0);
        fprintf(stderr, "%s: modes: %s\n", s->who, err);
        rc = EXIT_RUN_ERROR;
    } else if (!s->quiet) {
        printf("results: %s/modes.json, modes.csv, mode_shapes.csv\n", dir);
    }
    rwarn_print(stderr, NULL, &warn);
    rwarn_free(&warn);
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

int session_campbell(const session *s, const ir_model *ir, const asm_system *sys, int ref,
                     double from, double to, double step, int nmodes, const char *dir)
{
    char settings[200];
    snprintf(settings, sizeof settings, "campbell reference %d speeds %a %a %a modes %d", ref, from,
             to, step, nmodes);
    dv_run run;
    char err[512];
    if (session_begin(s, ir, "campbell", settings, dir, &run, err, sizeof err)) {
        fprintf(stderr, "%s: campbell: %s\n", s->who, err);
        return EXIT_RUN_ERROR;
    }
    cb_result cb;
    int rc = 0, tty = !s->quiet && isatty(STDERR_FILENO);
    if (cb_run(ir, sys, ref, from, to, step, nmodes, tty ? progress : NULL, NULL, &cb, err,
               sizeof err)) {
        fprintf(stderr, "%s: campbell: %s\n", s->who, err);
        session_end(&run, 0, NULL, 0);
        return EXIT_RUN_ERROR;
    }
    if (!s->quiet) {
        print_campbell(ir, &cb);
        print_critical(ir, &cb);
    }
    rwarn_list warn;
    rwarn_init(&warn);
    run_info ri = {"campbell", s->path, ref, &warn};
    if (mio_write_campbell(run.stage, &ri, ir, &cb, err, sizeof err) ||
        session_end(&run, 1, err, sizeof err)) {
        session_end(&run, 0, NULL, 0);
        fprintf(stderr, "%s: campbell: %s\n", s->who, err);
        rc = EXIT_RUN_ERROR;
    } else if (!s->quiet) {
        printf("results: %s/campbell.json, campbell.csv, critical_speeds.csv\n", dir);
    }
    rwarn_print(stderr, NULL, &warn);
    rwarn_free(&warn);
    cb_free(&cb);
    return rc;
}
