/*
 * check_speed.c — rotor speeds.
 *
 * A rotor's speed is one of
 *   speed EXPR;                                  a constant, or proportional to one
 *                                                other rotor's speed (a ratio:
 *                                                `speed 1.364 * LP.speed;`; negative:
 *                                                counter-rotating), plus a constant
 *   speed ramp W0 .. W1 over T [from T0];        linear run-up or run-down
 *   speed table { point T, W; ... }              piecewise linear in time
 * A relation is recorded as ratio and offset so analyses can move the
 * reference rotor's speed; a law's design speed is its final speed.
 * `--set LP.speed=...` replaces the whole statement by a constant.
 */
#include "compiler/sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SPEED_UNSEEN, SPEED_VISITING, SPEED_DONE };
enum { MAX_TABLE_POINTS = 100000 };

typedef struct speed_info {
    const ast_stmt *stmt; /* the `speed` statement, or NULL */
    int dep;              /* rotor index it follows, −1 none */
    int state;
    int bad;
    int done;            /* design speed known */
    check_override *set; /* `--set R.speed=…` */
} speed_info;

static const ast_stmt *rotor_stmt(chk *c, int r)
{
    sym *y = sym_find(c, c->m->rotors[r].name);
    return y ? y->stmt : NULL;
}

/* The rotor's `speed` statement in any form (the first; duplicates are
   reported by the rotor's own check). */
static const ast_stmt *speed_stmt(const ast_stmt *rs)
{
    for (int i = 0; rs && i < rs->nbody; i++)
        if (!rs->body[i]->is_param && !strcmp(rs->body[i]->head, "speed")) return rs->body[i];
    return NULL;
}

static int is_law(const ast_stmt *s)
{
    const ast_expr *v = s->value;
    return v &&
           ((v->kind == AST_TAG && !strcmp(v->path[0], "ramp")) ||
            (v->kind == AST_PATH && v->npath == 1 && !strcmp(v->path[0], "table") && s->has_body));
}

/* The loop of `follows` links that rotor r is on: reported, its rotors bad. */
static void report_loop(chk *c, speed_info *si, int r)
{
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
}

/* Follow the `follows` links from rotor r (without recursion: `chain`
   holds the rotors walked, room for all): report each loop once, and mark
   bad every rotor that follows a bad one. */
static void find_loops(chk *c, speed_info *si, int r, int *chain)
{
    int n = 0;
    while (si[r].state == SPEED_UNSEEN && si[r].dep >= 0) {
        si[r].state = SPEED_VISITING;
        chain[n++] = r;
        r = si[r].dep;
    }
    if (si[r].state == SPEED_VISITING)
        report_loop(c, si, r);
    else
        si[r].state = SPEED_DONE;
    while (n > 0) {
        int k = chain[--n];
        if (si[k].state == SPEED_DONE) continue; /* on the loop: reported */
        si[k].state = SPEED_DONE;
        if (si[si[k].dep].bad) si[k].bad = 1;
    }
}

/* Evaluate rotor r's speed expression with its reference rotor's speed set
   to x; quietly (for probing) or not (to report errors once). */
static bool speed_with(chk *c, speed_info *si, int r, double x, int quiet, double *out)
{
    const ast_stmt *ref = si[si[r].dep].stmt;
    memo_table *saved = c->memo;
    memo_clear(&c->scratch);
    c->memo = &c->scratch;
    c->quiet += quiet;
    c->override_expr = ref->value;
    c->override_value = x;
    double v = 0;
    bool ok = eval_as(c, si[r].stmt->value, "rad/s", "speed", &v);
    c->override_expr = NULL;
    c->quiet -= quiet;
    c->memo = saved;
    *out = v;
    return ok;
}

/* A follower: ratio and offset from three probes of the relation. */
static void follower(chk *c, speed_info *si, int r)
{
    m_rotor *ro = &c->m->rotors[r];
    const ast_expr *e = si[r].stmt->value;
    double wref = c->m->rotors[si[r].dep].speed, f0, f1, f2, x = 100.0;
    if (!speed_with(c, si, r, wref, 0, &ro->speed)) {
        si[r].bad = 1;
        return;
    }
    if (!speed_with(c, si, r, 0.0, 1, &f0) || !speed_with(c, si, r, x, 1, &f1) ||
        !speed_with(c, si, r, 2 * x, 1, &f2)) {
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
    ro->speed_offset = fabs(f0) < 1e-12 * scale ? 0.0 : f0;
}

/* `speed ramp W0 .. W1 over T [from T0];` */
static bool ramp_law(chk *c, const ast_stmt *s, m_rotor *ro)
{
    const ast_expr *range = s->value->a;
    if (range->kind != AST_RANGE) {
        CHK_ERROR(c, range->loc,
                  "a ramp runs between two speeds: 'speed ramp 0 rpm .. 12000 rpm "
                  "over 2 s;'");
        return false;
    }
    bool ok = eval_as(c, range->a, "rad/s", "speed", &ro->ramp_w0);
    ok &= eval_as(c, range->b, "rad/s", "speed", &ro->ramp_w1);
    double over = 0, from = 0;
    pairset ps;
    pairs_begin(&ps, c, s);
    ok &= pair_number(&ps, "over", "s", FLD_REQUIRED | FLD_POSITIVE, &over);
    pair_number(&ps, "from", "s", FLD_NONNEG, &from);
    pairs_end(&ps);
    if (!ok) return false;
    ro->law = IR_SPEED_RAMP;
    ro->ramp_t0 = from;
    ro->ramp_t1 = from + over;
    ro->speed = ro->ramp_w1;
    return true;
}

/* `speed table { point 0 s, 0 rpm; point 1 s, 3000 rpm; }` */
static bool table_law(chk *c, const ast_stmt *s, m_rotor *ro)
{
    int n = 0;
    bool ok = true;
    if (s->nbody > MAX_TABLE_POINTS) { /* said before the points are read */
        CHK_ERROR(c, s->body[MAX_TABLE_POINTS]->head_loc, "a speed table holds at most %d points",
                  MAX_TABLE_POINTS);
        return false;
    }
    ro->table_t = chk_calloc(c, (size_t)s->nbody + 1, sizeof *ro->table_t);
    ro->table_w = chk_calloc(c, (size_t)s->nbody + 1, sizeof *ro->table_w);
    if (!ro->table_t || !ro->table_w) return false; /* model_free frees either */
    for (int i = 0; i < s->nbody && n < MAX_TABLE_POINTS; i++) {
        const ast_stmt *p = s->body[i];
        const ast_expr *v = p->value;
        if (strcmp(p->head, "point") != 0 || !v || v->kind != AST_LIST || v->nitems != 2 ||
            p->npairs || p->has_body) {
            CHK_ERROR(c, p->head_loc, "a speed table holds points: 'point 1 s, 3000 rpm;'");
            ok = false;
            continue;
        }
        double t, w;
        if (!eval_as(c, v->items[0], "s", "time", &t) ||
            !eval_as(c, v->items[1], "rad/s", "speed", &w)) {
            ok = false;
            continue;
        }
        if (n > 0 && !(t > ro->table_t[n - 1])) {
            CHK_ERROR(c, v->items[0]->loc, "the times of a speed table must increase");
            ok = false;
            continue;
        }
        ro->table_t[n] = t;
        ro->table_w[n] = w;
        n++;
    }
    if (ok && n == 0) {
        CHK_ERROR(c, s->head_loc, "the speed table has no point");
        ok = false;
    }
    ro->ntable = n;
    if (!ok) return false;
    ro->law = IR_SPEED_TABLE;
    ro->speed = ro->table_w[n - 1];
    return true;
}

static void find_dependency(chk *c, speed_info *si, int r)
{
    if (si[r].set || is_law(si[r].stmt)) return; /* no relation to another rotor */
    sym *deps[8];
    int n = speed_dependencies(c, si[r].stmt->value, deps, 8);
    if (n > 1) {
        CHK_ERROR(c, si[r].stmt->value->loc,
                  "the speed of rotor '%s' may follow one other rotor, but refers to '%s' and '%s'",
                  c->m->rotors[r].name, deps[0]->name, deps[1]->name);
        si[r].bad = 1;
    } else if (n == 1) {
        si[r].dep = deps[0]->kind == SYM_ROTOR ? deps[0]->index : -1;
        if (si[r].dep < 0) si[r].bad = 1; /* a rotor that failed its own checks */
    }
}

/* An independent rotor: a set value, a law, or a constant expression. */
static void independent(chk *c, speed_info *si, int r)
{
    m_rotor *ro = &c->m->rotors[r];
    const ast_stmt *s = si[r].stmt;
    if (si[r].set) {
        if (!override_apply(c, si[r].set, dim_of("rad/s"), &ro->speed)) si[r].bad = 1;
        return;
    }
    bool ok;
    if (is_law(s)) {
        ok = s->value->kind == AST_TAG ? ramp_law(c, s, ro) : table_law(c, s, ro);
    } else {
        ok = stmt_plain(c, s) && eval_as(c, s->value, "rad/s", "speed", &ro->speed);
    }
    if (!ok) si[r].bad = 1;
}

static void collect(chk *c, speed_info *si, int n)
{
    for (int r = 0; r < n; r++) {
        si[r].dep = -1;
        const ast_stmt *s = speed_stmt(rotor_stmt(c, r));
        si[r].stmt = s;
        if (!s) {
            CHK_ERROR(c, c->m->rotors[r].loc, "rotor '%s' needs a 'speed'", c->m->rotors[r].name);
            si[r].bad = 1;
            continue;
        }
        si[r].set = override_find(c, c->m->rotors[r].name, "speed");
        if (!s->value) {
            CHK_ERROR(c, s->head_loc, "'speed' needs a value");
            si[r].bad = 1;
            continue;
        }
        find_dependency(c, si, r);
    }
}

void check_rotor_speeds(chk *c)
{
    int n = c->m->nrotors;
    if (n == 0) return;
    speed_info *si = chk_calloc(c, (size_t)n, sizeof *si);
    int *chain = chk_calloc(c, (size_t)n, sizeof *chain);
    if (!si || !chain) {
        free(si);
        free(chain);
        return;
    }
    collect(c, si, n);
    for (int r = 0; r < n; r++)
        if (!si[r].bad && si[r].dep >= 0 && si[si[r].dep].stmt == NULL) si[r].bad = 1;
    for (int r = 0; r < n; r++)
        if (!si[r].bad) find_loops(c, si, r, chain);
    /* in dependency order: a follower needs its reference's design speed */
    for (int r = 0; r < n; r++)
        if (!si[r].bad && si[r].dep < 0) {
            independent(c, si, r);
            si[r].done = 1;
        }
    for (int pass = 0, progress = 1; progress && pass < n; pass++) {
        progress = 0;
        for (int r = 0; r < n; r++) {
            if (si[r].bad || si[r].done || !si[si[r].dep].done) continue;
            if (si[si[r].dep].bad) {
                si[r].bad = 1;
                continue;
            }
            follower(c, si, r);
            si[r].done = progress = 1;
        }
    }
    free(chain);
    free(si);
}
