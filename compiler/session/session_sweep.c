/*
 * session_sweep.c — sweeps whose points compile the model's text again
 * with the swept param or field set on top of the session's own values
 * (session.h).  Recompiling is what lets a sweep vary anything the file
 * can say, a section's length as well as a clearance.
 */
#include "compiler/session/session.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct text_ctx {
    const session *s;
    const char *vary;
    unit_dim dim; /* of the swept quantity */
} text_ctx;

/* The model of one point.  Thread-safe: the front end has no global state. */
static ir_model *point_model(void *arg, double value, char *err, size_t errsize)
{
    const text_ctx *c = arg;
    int n = c->s->nsets;
    param_override *ov = malloc((size_t)(n + 1) * sizeof *ov);
    if (!ov) {
        snprintf(err, errsize, "out of memory");
        return NULL;
    }
    if (n) memcpy(ov, c->s->sets, (size_t)n * sizeof *ov);
    int at = n; /* the swept value replaces one set to the same name */
    for (int i = 0; i < n; i++)
        if (!strcmp(ov[i].name, c->vary)) at = i;
    ov[at].name = c->vary;
    ov[at].value = value;
    ov[at].dim = c->dim;
    ov[at].si = 0;
    ov[at].form = OVR_ONE;
    front_unit u;
    ir_model *ir = front_compile(&u, c->s->path, c->s->text, c->s->len, ov, at == n ? n + 1 : n);
    if (!ir) /* out of memory, or the first message says what is wrong with this value */
        snprintf(err, errsize, "%s",
                 u.diag.oom     ? "out of memory"
                 : u.diag.n > 0 ? u.diag.entries[0].msg
                                : "the model failed");
    front_unit_free(&u);
    free(ov);
    return ir;
}

int session_sweep(const session *s, const ir_model *ir, const ir_analysis *a, const an_context *cx,
                  sw_summary *sum, char *err, size_t errsize)
{
    if (!s->text) {
        snprintf(err, errsize, "internal error: a sweep needs the model's text");
        return -1;
    }
    text_ctx c = {s, a->vary, {a->vary_dim[0], a->vary_dim[1], a->vary_dim[2], a->vary_dim[3]}};
    return sw_run(ir, (int)(a - ir->analyses), point_model, &c, cx, sum, err, errsize);
}
