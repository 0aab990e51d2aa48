/*
 * sweep_text.c — the model of each sweep point compiled from text
 * (sweep_text.h).
 */
#include "compiler/session/sweep_text.h"

#include "compiler/front.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct text_ctx {
    const char *path, *text;
    size_t len;
    const param_override *ov;
    int nov;
    const char *vary;
    unit_dim dim; /* of the swept quantity */
} text_ctx;

/* Thread-safe: the front end has no global state. */
static ir_model *point_model(void *arg, double value, char *err, size_t errsize)
{
    text_ctx *c = arg;
    int n = c->nov;
    param_override *ov = malloc((size_t)(n + 1) * sizeof *ov);
    if (!ov) return NULL;
    if (n) memcpy(ov, c->ov, (size_t)n * sizeof *ov);
    int at = n; /* the swept value replaces one set to the same name */
    for (int i = 0; i < n; i++)
        if (!strcmp(ov[i].name, c->vary)) at = i;
    ov[at].name = c->vary;
    ov[at].value = value;
    ov[at].dim = c->dim;
    ov[at].si = 0;
    front_unit u;
    ir_model *ir = front_compile(&u, c->path, c->text, c->len, ov, at == n ? n + 1 : n);
    if (!ir) /* the first message says what is wrong with this value */
        snprintf(err, errsize, "%s", u.diag.n > 0 ? u.diag.entries[0].msg : "the model failed");
    front_unit_free(&u);
    free(ov);
    return ir;
}

int sw_run_text(const char *path, const char *text, size_t len, const param_override *ov, int nov,
                const ir_model *ir, const ir_analysis *a, const an_context *cx, sw_summary *s,
                char *err, size_t errsize)
{
    text_ctx c = {path, text, len, ov, nov, a->vary, dim_none()};
    c.dim.m = a->vary_dim[0], c.dim.kg = a->vary_dim[1], c.dim.s = a->vary_dim[2];
    c.dim.rad = a->vary_dim[3];
    return sw_run(ir, (int)(a - ir->analyses), point_model, &c, cx, s, err, errsize);
}
