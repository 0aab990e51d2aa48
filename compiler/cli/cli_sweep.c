/*
 * cli_sweep.c — sweeps for `whirl run`: the model's file read again and
 * swept (compiler/session/sweep_text.h), and the summary printed.
 */
#include "compiler/cli/cli.h"

#include "compiler/session/sweep_text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sw_run_cli(const cli_opts *o, const ir_model *ir, const ir_analysis *a, const an_context *cx,
               sw_summary *s, char *err, size_t errsize)
{
    size_t len;
    char *text = front_read_file(o->file, &len);
    if (!text) {
        snprintf(err, errsize, "cannot read %s again", o->file);
        return -1;
    }
    int rc = sw_run_text(o->file, text, len, o->sets, o->nsets, ir, a, cx, s, err, errsize);
    free(text);
    return rc;
}

void sw_print(const ir_model *ir, const ir_analysis *a, const sw_summary *s, const char *dir)
{
    printf("%s of %s: %d points (%d computed, %d resumed) on %d thread%s in %.3g s\n",
           ir_analysis_name(a->kind), a->vary, s->points, s->computed, s->resumed, s->threads,
           s->threads == 1 ? "" : "s", s->wall_s);
    if (s->classes[0] + s->classes[1] + s->classes[2] + s->classes[3] > 0)
        printf("  motion: %d periodic, %d quasi-periodic, %d chaotic, %d undetermined\n",
               s->classes[0], s->classes[1], s->classes[2], s->classes[3]);
    if (s->failed)
        printf("  %d point%s failed; the first (point %d): %s\n", s->failed,
               s->failed == 1 ? "" : "s", s->first_failed, s->first_error);
    printf("results: %s/sweep.csv, %s, sweep.json\n", dir,
           a->kind == IR_ANALYSIS_BIFURCATION ? "bifurcation.csv" : "poincare.csv");
    (void)ir;
}
