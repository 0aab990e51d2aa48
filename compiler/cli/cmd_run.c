/*
 * cmd_run.c — `whirl run`: the analyses a model declares, in order, each
 * into its own results folder results/<model>/<analysis>/.
 */
#include "compiler/cli/cli.h"

#include "runtime/assemble.h"
#include "runtime/campbell.h"
#include "runtime/steady_spectrum.h"
#include "runtime/sweep.h"
#include "runtime/transient.h"
#include "runtime/unbalance.h"
#include "runtime/waterfall.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char run_help[] =
    "usage: whirl run MODEL.rotor [--analysis KIND|N] [--out DIR] [--set NAME=VALUE]...\n"
    "                 [--threads N] [--resume] [--quiet]\n"
    "\n"
    "Runs the analyses the model declares ('analysis modes', 'campbell', 'transient',\n"
    "'unbalance', 'sweep', 'bifurcation', 'spectrum', 'waterfall'), in file order, each into\n"
    "DIR/<analysis>/ (DIR defaults to results/<model>/; a second analysis of the\n"
    "same kind goes to <analysis>-2/).  --analysis runs one of them, by kind or by\n"
    "position (1, 2, ...).  Sweeps use N threads (default: all cores) and give the\n"
    "same numbers as a serial run; --resume continues an interrupted sweep.\n";

/* The folder of the k-th analysis: its kind, numbered if the kind repeats. */
static char *analysis_dir(const char *base, const ir_model *ir, int k)
{
    int same = 0, total = 0;
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == ir->analyses[k].kind) {
            total++;
            if (i <= k) same++;
        }
    const char *kind = ir_analysis_name(ir->analyses[k].kind);
    size_t n = strlen(base) + strlen(kind) + 16;
    char *dir = malloc(n);
    if (!dir) return NULL;
    if (total > 1 && same > 1)
        snprintf(dir, n, "%s/%s-%d", base, kind, same);
    else
        snprintf(dir, n, "%s/%s", base, kind);
    return dir;
}

static int selected(const cli_opts *o, const ir_model *ir, int k)
{
    if (!o->analysis) return 1;
    char *end;
    long idx = strtol(o->analysis, &end, 10);
    if (*end == '\0') return idx == k + 1;
    return strcmp(o->analysis, ir_analysis_name(ir->analyses[k].kind)) == 0;
}

static int run_modal(const cli_opts *o, const ir_model *ir, const ir_analysis *a, const char *dir)
{
    asm_system sys;
    if (asm_build(ir, &sys) != 0) {
        fprintf(stderr, "whirl run: out of memory assembling %d DOFs\n", ir->ndof);
        return EXIT_RUN_ERROR;
    }
    int rc = a->kind == IR_ANALYSIS_MODES
                 ? run_modes(ir, &sys, a->reference, a->speed, a->nmodes, dir, o->file, o->quiet)
                 : run_campbell(ir, &sys, a->reference, a->speed_from, a->speed_to, a->speed_step,
                                a->nmodes, dir, o->file, o->quiet);
    asm_free(&sys);
    return rc;
}

static void print_transient(const char *dir, const tr_summary *s)
{
    printf("transient: %ld steps in %.3g s (%.0f steps/s), t = %.6g s", s->steps, s->wall_s,
           s->steps_per_s, s->t_end);
    if (s->newton_iterations) printf(", %ld Newton iterations", s->newton_iterations);
    printf("\nresults: %s/transient.csv, transient.npy, transient.json\n", dir);
}

static void print_spectrum(const char *dir, const ir_model *ir, const ir_analysis *a,
                           const ssp_result *r)
{
    printf("spectrum: %d revolutions of %s, %d samples, resolution %.4g Hz, in %.3g s\n",
           r->rec.n / r->rec.per_rev, ir->rotors[a->rev_rotor].name, r->rec.n, r->df, r->wall_s);
    for (int s = 0; s < r->nsig; s += 2) {
        int p = r->sig_probe[s];
        double rms, pp;
        st_rms_pp(r->rec.x[p], r->rec.y[p], r->rec.n, &rms, &pp);
        printf("  %-20s rms %.4g um", a->probes[p].name, rms * 1e6);
        if (r->npeaks[s] > 0)
            printf(", strongest x line %.4g um at %.5g Hz", r->peaks[s][0].amplitude * 1e6,
                   r->peaks[s][0].freq_hz);
        printf("\n");
    }
    printf("results: %s/spectrum.csv, orbit.csv, spectrum.json\n", dir);
}

static void print_waterfall(const char *dir, const wf_result *r)
{
    printf("waterfall: %d segments of %d samples (%.4g Hz resolution, up to %.5g Hz), "
           "%ld steps in %.3g s\n",
           r->nseg, r->seglen, r->df, (r->nbins - 1) * r->df, r->sim.steps, r->sim.wall_s);
    printf("results: %s/waterfall.csv, waterfall.npy, tracks.csv, waterfall.json\n", dir);
}

static int run_one(const cli_opts *o, const ir_model *ir, int k, const char *dir)
{
    const ir_analysis *a = &ir->analyses[k];
    an_context cx = {dir,        o->file,  o->argc, o->argv, !o->quiet && isatty(STDERR_FILENO),
                     o->threads, o->resume};
    char err[1024];
    switch (a->kind) {
    case IR_ANALYSIS_MODES:
    case IR_ANALYSIS_CAMPBELL: return run_modal(o, ir, a, dir);
    case IR_ANALYSIS_TRANSIENT: {
        tr_summary s;
        if (tr_run(ir, a, &cx, &s, err, sizeof err)) {
            fprintf(stderr, "whirl run: transient: %s\n", err);
            return EXIT_RUN_ERROR;
        }
        if (!o->quiet) print_transient(dir, &s);
        return 0;
    }
    case IR_ANALYSIS_UNBALANCE:
        if (ub_run(ir, a, &cx, err, sizeof err)) {
            fprintf(stderr, "whirl run: unbalance: %s\n", err);
            return EXIT_RUN_ERROR;
        }
        if (!o->quiet) printf("unbalance response: %s/unbalance.csv, unbalance.json\n", dir);
        return 0;
    case IR_ANALYSIS_SWEEP:
    case IR_ANALYSIS_BIFURCATION: {
        sw_summary s;
        if (sw_run_cli(o, ir, a, &cx, &s, err, sizeof err)) {
            fprintf(stderr, "whirl run: %s: %s\n", ir_analysis_name(a->kind), err);
            return EXIT_RUN_ERROR;
        }
        if (!o->quiet) sw_print(ir, a, &s, dir);
        return 0;
    }
    case IR_ANALYSIS_SPECTRUM: {
        ssp_result r;
        int rc = ssp_run(ir, a, &cx, &r, err, sizeof err);
        if (rc) fprintf(stderr, "whirl run: spectrum: %s\n", err);
        if (!rc && !o->quiet) print_spectrum(dir, ir, a, &r);
        ssp_result_free(&r);
        return rc ? EXIT_RUN_ERROR : 0;
    }
    case IR_ANALYSIS_WATERFALL: {
        wf_result r;
        int rc = wf_run(ir, a, &cx, &r, err, sizeof err);
        if (rc) fprintf(stderr, "whirl run: waterfall: %s\n", err);
        if (!rc && !o->quiet) print_waterfall(dir, &r);
        wf_result_free(&r);
        return rc ? EXIT_RUN_ERROR : 0;
    }
    }
    return 0;
}

int cli_run_analyses(const cli_opts *o)
{
    front_unit unit;
    ir_model *ir = cli_compile(o, &unit);
    if (!ir) {
        front_unit_free(&unit);
        return EXIT_MODEL_ERROR;
    }
    char *base = o->out ? strdup(o->out) : cli_results_dir(o);
    int ran = 0, rc = 0;
    for (int k = 0; k < ir->nanalyses && rc == 0; k++) {
        if (!selected(o, ir, k)) continue;
        char *dir = base ? analysis_dir(base, ir, k) : NULL;
        rc = dir ? run_one(o, ir, k, dir) : EXIT_RUN_ERROR;
        free(dir);
        ran++;
    }
    if (ran == 0 && rc == 0) {
        fprintf(stderr,
                o->analysis ? "whirl run: the model has no analysis '%s'\n"
                            : "whirl run: the model declares no analysis%s\n",
                o->analysis ? o->analysis : " (add 'analysis transient { ... }' or another)");
        rc = EXIT_USAGE;
    }
    free(base);
    ir_free(ir);
    front_unit_free(&unit);
    return rc;
}

int cmd_run(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(run_help, stdout);
            return 0;
        }
    cli_opts o;
    int rc = cli_parse(argc, argv, "oparRtq", &o);
    if (rc == 0) rc = cli_run_analyses(&o);
    cli_opts_free(&o);
    return rc;
}
