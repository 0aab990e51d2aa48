/*
 * cli_sweep.c — sweeps for `whirl run`: the model of each point is the
 * model's text compiled again with the swept param or field set, so any
 * value that can be written in the file can be swept.
 */
#include "cli.h"

#include "../runtime/sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct sweep_ctx {
    const char *path, *text;
    size_t len;
    const cli_opts *o;
    const char *vary;
    unit_dim dim; /* of the swept quantity */
} sweep_ctx;

/* Thread-safe: the front end has no global state. */
static ir_model *point_model(void *arg, double value, char *err, size_t errsize)
{
    sweep_ctx *c = arg;
    int n = c->o->nsets;
    param_override *ov = malloc((size_t)(n + 1) * sizeof *ov);
    if (!ov) return NULL;
    memcpy(ov, c->o->sets, (size_t)n * sizeof *ov);
    ov[n].name = c->vary;
    ov[n].value = value;
    ov[n].dim = c->dim;
    ov[n].si = 0;
    front_unit u;
    ir_model *ir = front_compile(&u, c->path, c->text, c->len, ov, n + 1);
    if (!ir) {
        /* the first message says what is wrong with this value */
        snprintf(err, errsize, "%s", u.diag.n > 0 ? u.diag.entries[0].msg : "the model failed");
    }
    front_unit_free(&u);
    free(ov);
    return ir;
}

int sw_run_cli(const cli_opts *o, const ir_model *ir, const ir_analysis *a, const an_context *cx,
               sw_summary *s, char *err, size_t errsize)
{
    size_t len;
    char *text = front_read_file(o->file, &len);
    if (!text) {
        snprintf(err, errsize, "cannot read %s again", o->file);
        return -1;
    }
    sweep_ctx c = {o->file, text, len, o, a->vary, dim_none()};
    c.dim.m = a->vary_dim[0], c.dim.kg = a->vary_dim[1], c.dim.s = a->vary_dim[2];
    c.dim.rad = a->vary_dim[3];
    int index = (int)(a - ir->analyses);
    int rc = sw_run(ir, index, point_model, &c, cx, s, err, errsize);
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
