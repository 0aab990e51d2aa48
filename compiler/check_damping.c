/*
 * check_damping.c — `damping rayleigh ALPHA, BETA;`: proportional
 * (Rayleigh) damping of a material, a shaft section or a whole rotor,
 * C = α M + β K (docs/physics.md §2b).  α is a rate (1/s), β a time (s),
 * both ≥ 0.
 */
#include "compiler/sema.h"

#include <string.h>

static const char *const form = "'damping rayleigh 0.5 s^-1, 2e-5 s;' (alpha in 1/s, beta in s)";

/* α: a rate, 1/s — not an angular speed, whose 2π per revolution would
   silently multiply it (1 Hz is 2π rad/s here). */
static bool damping_alpha(chk *c, const ast_expr *e, double *out)
{
    value v = eval_expr(c, e);
    if (!v.ok) return false;
    char got[48];
    if (!dim_same(v.dim, dim_of("s^-1"))) {
        CHK_ERROR(c, e->loc, "the damping's alpha expects 1/s (write 's^-1') but got %s",
                  dim_format(v.dim, got, sizeof got));
        return false;
    }
    if (v.dim.rad != 0) {
        CHK_ERROR(c, e->loc,
                  "the damping's alpha is a rate in 1/s, not an angular speed: write it in "
                  "s^-1 (1 Hz or 1 rad/s would be read as 2*pi or 1 per second)");
        return false;
    }
    if (!check_range(c, e->loc, "alpha", v.v, FLD_NONNEG, "1/s")) return false;
    *out = v.v;
    return true;
}

/* `rayleigh -0.5 s^-1, …` reads as the difference `rayleigh − 0.5 s^-1`. */
static bool negative_alpha(chk *c, const ast_expr *e)
{
    if (!e || e->kind != AST_SUB || e->a->kind != AST_PATH || e->a->npath != 1 ||
        strcmp(e->a->path[0], "rayleigh") != 0)
        return false;
    value v = eval_expr(c, e->b);
    if (v.ok) CHK_ERROR(c, e->loc, "'alpha' must not be negative (got %g 1/s)", -v.v);
    return true;
}

bool check_damping_value(chk *c, const ast_expr *v, src_loc at, double *alpha, double *beta)
{
    const ast_expr *tag = v && v->kind == AST_LIST ? v->items[0] : v;
    if (negative_alpha(c, tag)) return false;
    if (!tag || tag->kind != AST_TAG) {
        const ast_expr *w = tag && tag->kind == AST_PATH && tag->npath == 1 ? tag : NULL;
        if (w && strcmp(w->path[0], "rayleigh") != 0)
            CHK_ERROR(c, w->loc, "unknown damping '%s': write %s", w->path[0], form);
        else
            CHK_ERROR(c, v ? v->loc : at, "the damping is written %s", form);
        return false;
    }
    if (strcmp(tag->path[0], "rayleigh") != 0) {
        CHK_ERROR(c, tag->loc, "unknown damping '%s': write %s", tag->path[0], form);
        return false;
    }
    if (v->kind != AST_LIST || v->nitems != 2) {
        CHK_ERROR(c, v->loc, "'damping rayleigh' takes two values, alpha and beta: %s", form);
        return false;
    }
    double a = 0, b = 0;
    bool ok = damping_alpha(c, tag->a, &a);
    if (eval_as(c, v->items[1], "s", "beta", &b) &&
        check_range(c, v->items[1]->loc, "beta", b, FLD_NONNEG, "s")) {
        *beta = b;
    } else {
        ok = false;
    }
    if (ok) *alpha = a;
    return ok;
}

bool check_damping_field(chk *c, fieldset *fs, double *alpha, double *beta)
{
    const ast_stmt *s = field_stmt(fs, "damping");
    if (!s) return true;
    if (!s->value) {
        CHK_ERROR(c, s->head_loc, "the damping is written %s", form);
        return false;
    }
    return stmt_plain(c, s) && check_damping_value(c, s->value, s->head_loc, alpha, beta);
}
