/*
 * check_speed.c — rotor speeds: a constant, or a linear function of one
 * other rotor's speed (a speed ratio, `speed 1.364 * LP.speed;`; a minus
 * sign makes the rotor counter-rotate).  The relation is recorded as
 * ratio and offset so analyses can move the reference rotor's speed.
 */
#include "sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SPEED_UNSEEN, SPEED_VISITING, SPEED_DONE };

typedef struct speed_info {
    const ast_stmt *stmt; /* the `speed` statement, or NULL */
    int dep;              /* rotor index it follows, −1 none */
    int ndeps;
    int state;
    int bad;
} speed_info;

static const ast_stmt *rotor_stmt(chk *c, int r)
{
    sym *y = sym_find(c, c->m->rotors[r].name);
    return y ? y->stmt : NULL;
}

static int rotor_index(sym *y)
{
    return y && y->kind == SYM_ROTOR ? y->index : -1;
}

/* Find rotors on a loop of `follows` links; report each loop once. */
static void find_loops(chk *c, speed_info *si, int r)
{
    if (si[r].state == SPEED_DONE || si[r].dep < 0) {
        si[r].state = SPEED_DONE;
        return;
    }
    if (si[r].state == SPEED_VISITING) {
        /* r closes a loop: mark everything on it */
        const m_rotor *ro = &c->m->rotors[r];
        if (memo_failed(c, si[r].stmt->value))
            ; /* already reported while evaluating a param */
        else if (si[r].dep == r)
            CHK_ERROR(c, si[r].stmt->value->loc,
                      "the speed of rotor '%s' refers to itself (a speed ratio must refer to "
                      "another rotor's speed)",
                      ro->name);
        else
            CHK_ERROR(c, si[r].stmt->value->loc,
                      "the speeds of rotors '%s' and '%s' refer to each other in a loop", ro->name,
                      c->m->rotors[si[r].dep].name);
        int k = r;
        do {
            si[k].bad = 1;
            si[k].state = SPEED_DONE;
            k = si[k].dep;
        } while (k != r && k >= 0 && !si[k].bad);
        return;
    }
    si[r].state = SPEED_VISITING;
    find_loops(c, si, si[r].dep);
    si[r].state = SPEED_DONE;
    if (si[si[r].dep].bad) si[r].bad = 1;
}

/* Evaluate rotor r's speed with its reference rotor's speed set to x. */
static bool probe(chk *c, speed_info *si, int r, double x, double *out)
{
    const ast_stmt *ref = si[si[r].dep].stmt;
    memo_table *saved = c->memo;
    memo_clear(&c->scratch);
    c->memo = &c->scratch;
    c->quiet++;
    c->override_expr = ref->value;
    c->override_value = x;
    value v = eval_expr(c, si[r].stmt->value);
    c->override_expr = NULL;
    c->quiet--;
    c->memo = saved;
    *out = v.v;
    return v.ok;
}

static void speed_relation(chk *c, speed_info *si, int r)
{
    m_rotor *ro = &c->m->rotors[r];
    const ast_expr *e = si[r].stmt->value;
    if (!eval_as(c, e, "rad/s", "speed", &ro->speed)) {
        si[r].bad = 1;
        return;
    }
    if (si[r].dep < 0) return;
    double f0, f1, f2, x = 100.0;
    if (!probe(c, si, r, 0.0, &f0) || !probe(c, si, r, x, &f1) || !probe(c, si, r, 2 * x, &f2)) {
        CHK_ERROR(c, e->loc, "the speed of rotor '%s' cannot be evaluated at other speeds of '%s'",
                  ro->name, c->m->rotors[si[r].dep].name);
        si[r].bad = 1;
        return;
    }
    double ratio = (f1 - f0) / x;
    double scale = fabs(f0) + fabs(f1) + fabs(f2) + 1.0;
    if (fabs(f2 - (f0 + 2 * x * ratio)) > 1e-9 * scale) {
        CHK_ERROR(c, e->loc,
                  "the speed of rotor '%s' must be proportional to '%s.speed' (plus a constant)",
                  ro->name, c->m->rotors[si[r].dep].name);
        si[r].bad = 1;
        return;
    }
    ro->speed_of = si[r].dep;
    ro->speed_ratio = ratio;
    ro->speed_offset = f0;
}

static void find_dependency(chk *c, speed_info *si, int r)
{
    sym *deps[8];
    int n = speed_dependencies(c, si[r].stmt->value, deps, 8);
    si[r].ndeps = n;
    if (n > 1) {
        CHK_ERROR(c, si[r].stmt->value->loc,
                  "the speed of rotor '%s' may follow one other rotor, but refers to '%s' and '%s'",
                  c->m->rotors[r].name, deps[0]->name, deps[1]->name);
        si[r].bad = 1;
    } else if (n == 1) {
        si[r].dep = rotor_index(deps[0]);
        if (si[r].dep < 0) si[r].bad = 1; /* a rotor that failed its own checks */
    }
}

void check_rotor_speeds(chk *c)
{
    int n = c->m->nrotors;
    if (n == 0) return;
    speed_info *si = calloc((size_t)n, sizeof *si);
    if (!si) abort();
    for (int r = 0; r < n; r++) {
        si[r].dep = -1;
        const ast_stmt *rs = rotor_stmt(c, r);
        const ast_stmt *s = rs ? block_field(rs, "speed") : NULL;
        si[r].stmt = s;
        if (!s) {
            const ast_stmt *any = NULL;
            for (int i = 0; rs && i < rs->nbody; i++)
                if (!strcmp(rs->body[i]->head, "speed")) any = rs->body[i];
            if (any)
                stmt_plain(c, any);
            else
                CHK_ERROR(c, c->m->rotors[r].loc, "rotor '%s' needs a 'speed'",
                          c->m->rotors[r].name);
            si[r].bad = 1;
            continue;
        }
        stmt_plain(c, s);
        find_dependency(c, si, r);
    }
    for (int r = 0; r < n; r++)
        if (!si[r].bad && si[r].dep >= 0 && si[si[r].dep].stmt == NULL) si[r].bad = 1;
    for (int r = 0; r < n; r++)
        if (!si[r].bad) find_loops(c, si, r);
    for (int r = 0; r < n; r++)
        if (!si[r].bad) speed_relation(c, si, r);
    free(si);
}
