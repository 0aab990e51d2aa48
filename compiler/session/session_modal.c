/*
 * session_modal.c — the modal analyses of a session (session.h): modes at
 * one speed and the Campbell diagram over a range, printed as tables and
 * written to their results folder (runtime/modal_io.h).  `whirl modes`,
 * `whirl campbell` and the modes or campbell analyses of `whirl run` all
 * come here.
 */
#include "compiler/session/session.h"

#include "runtime/api684.h"
#include "runtime/campbell.h"
#include "runtime/memory.h"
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
        printf("  %4d  %12.4f  %13.4f   %13.5f  %8.5f   %s%s\n", k + 1, HZ(md->freq), md->freq,
               modal_zeta_shown(md->zeta, 5), modal_zeta_shown(md->zeta, 5) == 0 ? 0.0 : md->logdec,
               modal_whirl_name(md->whirl),
               md->zeta >= API684_ZETA_HEAVY ? "  (heavily damped)" : "");
    }
    for (int k = 0; k < mr->nmodes; k++)
        if (mr->modes[k].zeta >= API684_ZETA_HEAVY) {
            printf("  (heavily damped: zeta >= %.2g, AF = 1/(2 zeta) < %.2g; no critical speed in "
                   "API 684's sense)\n",
                   API684_ZETA_HEAVY, API684_AF_CRITICAL);
            break;
        }
    if (mr->nrigid)
        printf("  (%d rigid-body mode%s left out)\n", mr->nrigid, mr->nrigid > 1 ? "s" : "");
    if (mr->nreal)
        printf("  (%d non-oscillating eigenvalue%s left out)\n", mr->nreal,
               mr->nreal > 1 ? "s" : "");
}

/* The lowest modes, by the dense solver too when Arnoldi cannot prove them
   complete, unless the dense solve would not fit the session's memory
   limit: then without it, and refused with the limit's message (the dense
   estimate and the option) only if it must fall back. */
static int solve_lowest(const session *s, const ir_model *ir, const asm_system *sys,
                        const double *speeds, double sign, int nmodes, modal_result *mr, char *err,
                        size_t errsize)
{
    mem_estimate dense;
    mem_modes_dense(ir, &dense);
    const char *flag = s->memory_flag ? s->memory_flag : "--max-memory";
    if (mem_check(ir, "the modes analysis", &dense, s->max_memory, flag, err, errsize) == 0)
        return modal_solve_lowest(ir, sys, speeds, sign, nmodes, NULL, mr, err, errsize);
    int rc = modal_solve_banded(ir, sys, speeds, sign, nmodes, NULL, mr, err, errsize);
    if (rc == MODAL_NEEDS_DENSE) /* the limit's message again in err */
        rc = mem_check(ir, "the modes analysis", &dense, s->max_memory, flag, err, errsize);
    return rc;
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
    /* the whole spectrum (and with it the RK4 step limit) up to
       MODAL_WHOLE_MAX DOFs; above, only the lowest modes (runtime/modal.h) */
    int rc_modes =
        sys->n > MODAL_WHOLE_MAX
            ? solve_lowest(s, ir, sys, speeds, w < 0 ? -1 : 1, nmodes, &mr, err, sizeof err)
            : modal_solve(ir, sys, speeds, w < 0 ? -1 : 1, nmodes, &mr, err, sizeof err);
    if (rc_modes) {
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
    if (rows < cb->nspeeds)
        printf("  (%d of %d speeds shown; all of them are in campbell.csv)\n", rows, cb->nspeeds);
}

static void print_one_critical(const ir_model *ir, const cb_critical *c)
{
    char on[32];
    printf("  %-6s %-3s %4d  %-8s  %9.2f %9.2f %9.3f  %9.3f %8.4f  %8.3g  %s\n",
           ir->rotors[c->rotor].name, cb_order_name(c->order, on, sizeof on), c->curve + 1,
           modal_whirl_name(c->whirl), RPM(c->rotor_speed), c->rotor_speed, HZ(c->freq),
           RPM(c->ref_speed), modal_zeta_shown(c->zeta, 5), c->af, cb_unbalance_note(c));
}

static void print_margins(const ir_model *ir, const cb_result *cb)
{
    int any = 0;
    for (int i = 0; i < cb->ncrit; i++) {
        const cb_critical *c = &cb->crit[i];
        const ir_rotor *ro = &ir->rotors[c->rotor];
        if (c->heavily_damped || !ro->has_operating) continue;
        if (!any++) printf("separation margins (API 684) from the operating ranges:\n");
        printf("  %-6s mode %d at %.2f rpm, operating %.6g .. %.6g rpm: margin %.1f %%, "
               "required %.1f %%  %s\n",
               ro->name, c->curve + 1, RPM(fabs(c->rotor_speed)), RPM(ro->operating_lo),
               RPM(ro->operating_hi), c->margin, c->required,
               c->margin >= c->required ? "ok"
               : c->margin < 0          ? "INSIDE the range"
                                        : "TOO CLOSE");
    }
}

static void print_critical(const ir_model *ir, const cb_result *cb)
{
    int heavy = 0, crit = 0;
    for (int i = 0; i < cb->ncrit; i++) heavy += cb->crit[i].heavily_damped;
    crit = cb->ncrit - heavy;
    printf("critical speeds (excitation lines crossing the tracked modes):\n");
    if (crit == 0) printf("  none in the range\n");
    const char *head = "  excitation mode  whirl      rotor speed [rpm, rad/s]  freq [Hz]"
                       "  %s [rpm]  damping     AF  excited by unbalance\n";
    if (crit) printf(head, ir->rotors[cb->reference].name);
    for (int i = 0; i < cb->ncrit; i++)
        if (!cb->crit[i].heavily_damped) print_one_critical(ir, &cb->crit[i]);
    if (heavy) {
        printf("heavily damped crossings (zeta >= %.2g, AF < %.2g: critically damped, not critical "
               "speeds):\n",
               API684_ZETA_HEAVY, API684_AF_CRITICAL);
        printf(head, ir->rotors[cb->reference].name);
        for (int i = 0; i < cb->ncrit; i++)
            if (cb->crit[i].heavily_damped) print_one_critical(ir, &cb->crit[i]);
    }
    printf("  (an isotropic rotor's unbalance is a forward force: it excites forward modes; "
           "backward ones only through anisotropic supports)\n");
    print_margins(ir, cb);
}

int session_campbell(const session *s, const ir_model *ir, const asm_system *sys, int ref,
                     double from, double to, double step, int nmodes, const char *dir)
{
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == IR_ANALYSIS_CAMPBELL)
            return session_campbell_orders(s, ir, sys, ref, from, to, step, nmodes,
                                           ir->analyses[i].orders, ir->analyses[i].norders, dir);
    return session_campbell_orders(s, ir, sys, ref, from, to, step, nmodes, NULL, 0, dir);
}

int session_campbell_orders(const session *s, const ir_model *ir, const asm_system *sys, int ref,
                            double from, double to, double step, int nmodes, const double *orders,
                            int norders, const char *dir)
{
    char settings[400];
    int at = snprintf(settings, sizeof settings, "campbell reference %d speeds %a %a %a modes %d",
                      ref, from, to, step, nmodes);
    for (int k = 0; k < norders && at > 0 && at < (int)sizeof settings - 40; k++)
        at += snprintf(settings + at, sizeof settings - (size_t)at, " order %a", orders[k]);
    dv_run run;
    char err[512];
    if (session_begin(s, ir, "campbell", settings, dir, &run, err, sizeof err)) {
        fprintf(stderr, "%s: campbell: %s\n", s->who, err);
        return EXIT_RUN_ERROR;
    }
    cb_result cb;
    int rc = 0, tty = !s->quiet && isatty(STDERR_FILENO);
    /* the dense eigen-solve only where it fits the memory limit: else the
       limit's message (its estimate, the option) when a speed needs it */
    mem_estimate dense;
    mem_modes_dense(ir, &dense);
    const char *flag = s->memory_flag ? s->memory_flag : "--max-memory";
    cb_request rq = {.reference = ref,
                     .from = from,
                     .to = to,
                     .step = step,
                     .nmodes = nmodes,
                     .orders = orders,
                     .norders = norders,
                     .banded_only = mem_check(ir, "the campbell analysis", &dense, s->max_memory,
                                              flag, err, sizeof err) != 0,
                     .progress = tty ? progress : NULL};
    int rc_cb = cb_run_request(ir, sys, &rq, &cb, err, sizeof err);
    if (rc_cb == MODAL_NEEDS_DENSE) {
        char why[sizeof err];
        snprintf(why, sizeof why, "%s", err);
        mem_check(ir, "the campbell analysis", &dense, s->max_memory, flag, err, sizeof err);
        fprintf(stderr, "%s: campbell: %s: %s\n", s->who, why, err);
    } else if (rc_cb)
        fprintf(stderr, "%s: campbell: %s\n", s->who, err);
    if (rc_cb) {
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
