/*
 * eval.c — evaluating expressions: arithmetic with dimensions, names of
 * params, fields of named blocks (`LP.speed`, `steel.E`, `LP.LPC.mass`),
 * math functions.  Params and fields are evaluated once (memo); a value
 * that depends on itself is reported, not looped on.
 */
#include "compiler/sema.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { MEMO_NONE, MEMO_VISITING, MEMO_DONE, MEMO_FAILED };

static value bad(void)
{
    value v = {0.0, {0, 0, 0, 0}, false};
    return v;
}

static value num(double x, unit_dim d)
{
    value v = {x, d, true};
    return v;
}

/* --- memo table: open addressing on the expression pointer ------------- */

static uintptr_t memo_hash(const ast_expr *key, int cap)
{
    return ((uintptr_t)key >> 4) & (uintptr_t)(cap - 1);
}

/* The slot of key in t (added, MEMO_NONE, if new); NULL when out of memory. */
static memo *memo_slot(chk *c, memo_table *t, const ast_expr *key)
{
    if (t->n * 2 >= t->cap) {
        int cap = t->cap ? t->cap * 2 : 64;
        memo *slots = chk_calloc(c, (size_t)cap, sizeof *slots);
        if (!slots) return NULL;
        for (int i = 0; i < t->cap; i++) {
            if (!t->slots[i].key) continue;
            uintptr_t h = memo_hash(t->slots[i].key, cap);
            while (slots[h].key) h = (h + 1) & (uintptr_t)(cap - 1);
            slots[h] = t->slots[i];
        }
        free(t->slots);
        t->slots = slots;
        t->cap = cap;
    }
    uintptr_t h = memo_hash(key, t->cap);
    while (t->slots[h].key && t->slots[h].key != key) h = (h + 1) & (uintptr_t)(t->cap - 1);
    if (!t->slots[h].key) {
        t->slots[h].key = key;
        t->slots[h].state = MEMO_NONE;
        t->n++;
    }
    return &t->slots[h];
}

void memo_clear(memo_table *t)
{
    if (t->slots) memset(t->slots, 0, (size_t)t->cap * sizeof *t->slots);
    t->n = 0;
}

bool memo_failed(chk *c, const ast_expr *e)
{
    const memo *mo = memo_slot(c, &c->values, e);
    return mo && mo->state == MEMO_FAILED;
}

void memo_free(memo_table *t)
{
    free(t->slots);
    t->slots = NULL;
    t->n = t->cap = 0;
}

/* Evaluate the value of a param or field once.  `label` names it in the
   message if it turns out to depend on itself. */
static value eval_memo(chk *c, const ast_expr *e, const char *label, src_loc ref, int is_speed)
{
    if (c->override_expr && e == c->override_expr) return num(c->override_value, dim_of("rad/s"));
    memo *mo = memo_slot(c, c->memo, e);
    if (!mo) return bad();
    if (mo->state == MEMO_DONE) return num(mo->value, mo->dim);
    if (mo->state == MEMO_FAILED) return bad();
    if (mo->state == MEMO_VISITING) {
        if (is_speed)
            CHK_ERROR(c, ref,
                      "the speed of rotor '%s' refers to itself (a speed ratio must refer to "
                      "another rotor's speed)",
                      label);
        else
            CHK_ERROR(c, ref, "'%s' depends on itself (directly or through what it uses)", label);
        return bad();
    }
    mo->state = MEMO_VISITING;
    value v = eval_expr(c, e);
    mo = memo_slot(c, c->memo, e); /* the table may have moved */
    if (!mo) return bad();
    mo->state = v.ok ? MEMO_DONE : MEMO_FAILED;
    mo->value = v.v;
    mo->dim = v.dim;
    return v;
}

/* --- names and paths ---------------------------------------------------- */

ast_stmt *block_field(const ast_stmt *block, const char *name)
{
    for (int i = 0; i < block->nbody; i++) {
        ast_stmt *s = block->body[i];
        if (!s->is_param && s->value && !s->has_body && strcmp(s->head, name) == 0) return s;
    }
    return NULL;
}

static const ast_pair *header_pair(const ast_stmt *s, const char *key)
{
    for (int i = 0; i < s->npairs; i++)
        if (strcmp(s->pairs[i].key, key) == 0) return &s->pairs[i];
    return NULL;
}

/* The named child of a rotor block: `disk LPC ...`, `mass M1 ...`, `station S ...`. */
static const ast_stmt *rotor_child(const ast_stmt *rotor, const char *name)
{
    for (int i = 0; i < rotor->nbody; i++) {
        const ast_stmt *s = rotor->body[i];
        if (s->value && s->value->kind == AST_PATH && s->value->npath == 1 &&
            strcmp(s->value->path[0], name) == 0 &&
            (strcmp(s->head, "disk") == 0 || strcmp(s->head, "mass") == 0 ||
             strcmp(s->head, "station") == 0))
            return s;
    }
    return NULL;
}

static value eval_field(chk *c, const ast_stmt *block, const char *owner, const char *field,
                        const ast_expr *e)
{
    char label[160];
    snprintf(label, sizeof label, "%s.%s", owner, field);
    const ast_stmt *f = block_field(block, field);
    if (f) {
        int is_speed = strcmp(field, "speed") == 0 &&
                       (strcmp(block->head, "rotor") == 0 || strcmp(block->head, "rigid") == 0);
        if (c->override_expr && f->value == c->override_expr) /* probing a speed relation */
            return num(c->override_value, dim_of("rad/s"));
        check_override *o = override_find(c, owner, field);
        if (o && is_speed) return num(o->value, o->dim); /* a set speed stands alone */
        value v = eval_memo(c, f->value, is_speed ? owner : label, e->loc, is_speed);
        if (v.ok && o && !override_apply(c, o, v.dim, &v.v)) return bad();
        return v;
    }
    const ast_pair *p = header_pair(block, field);
    if (p) return eval_memo(c, p->value, label, e->loc, 0);
    CHK_ERROR(c, e->loc, "'%s' has no field '%s' with a value", owner, field);
    return bad();
}

check_override *override_find(chk *c, const char *owner, const char *field)
{
    char path[256];
    if (owner)
        snprintf(path, sizeof path, "%s.%s", owner, field);
    else
        snprintf(path, sizeof path, "%s", field);
    for (int i = c->noverrides - 1; i >= 0; i--) /* the last --set of a name wins */
        if (strcmp(c->overrides[i].name, path) == 0) {
            c->overrides[i].used = 1;
            return &c->overrides[i];
        }
    return NULL;
}

bool override_apply(chk *c, check_override *o, unit_dim dim, double *v)
{
    if (!o->si && !dim_same(o->dim, dim)) {
        char want[48], got[48];
        if (!o->reported && !c->quiet)
            diag_error(c->diag, diag_noloc(), "--set %s: expects %s but got %s", o->name,
                       dim_format(dim, want, sizeof want), dim_format(o->dim, got, sizeof got));
        o->reported = 1;
        return false;
    }
    *v = o->value;
    return true;
}

value eval_param(chk *c, sym *y)
{
    value v = eval_memo(c, y->stmt->value, y->name, y->stmt->param_name_loc, 0);
    check_override *o = override_find(c, NULL, y->name);
    if (v.ok && o && !override_apply(c, o, v.dim, &v.v)) return bad();
    return v;
}

/* An unknown name: say what it might have been. */
static void unknown_name(chk *c, const ast_expr *e, const char *n0)
{
    size_t len = strlen(n0), k = len;
    while (k > 0 && n0[k - 1] >= '0' && n0[k - 1] <= '9') k--;
    const char *near = sym_suggest(c, n0, -1);
    if (units_lookup(n0, len))
        CHK_ERROR(c, e->loc,
                  "'%s' is a unit: write units right after a number, without spaces "
                  "(as 1e6 N/m)",
                  n0);
    else if (k > 0 && k < len && units_lookup(n0, k))
        CHK_ERROR(c, e->loc, "unknown name '%s'; for a power of a unit write %.*s^%s", n0, (int)k,
                  n0, n0 + k);
    else if (near)
        CHK_ERROR(c, e->loc, "unknown name '%s'; did you mean '%s'?", n0, near);
    else
        CHK_ERROR(c, e->loc, "unknown name '%s'", n0);
}

static value eval_path(chk *c, const ast_expr *e)
{
    const char *n0 = e->path[0];
    if (e->npath == 1 && strcmp(n0, "pi") == 0) return num(M_PI, dim_none());
    sym *y = sym_find(c, n0);
    if (!y) {
        unknown_name(c, e, n0);
        return bad();
    }
    if (y->dup) return bad(); /* defined twice: reported at the definition */
    if (e->npath == 1) {
        if (y->kind != SYM_PARAM) {
            CHK_ERROR(c, e->loc, "'%s' is a %s, not a number", n0, sym_kind_name(y->kind));
            return bad();
        }
        return eval_param(c, y);
    }
    if (y->kind == SYM_PARAM) {
        CHK_ERROR(c, e->loc, "'%s' is a parameter; it has no field '%s'", n0, e->path[1]);
        return bad();
    }
    if (e->npath == 2) {
        if (y->kind == SYM_ROTOR && rotor_child(y->stmt, e->path[1])) {
            char what[160];
            snprintf(what, sizeof what, "%s.%s", n0, e->path[1]);
            CHK_ERROR(c, e->loc,
                      "'%s' is an element, not a number; name one of its fields, as '%s.mass'",
                      what, what);
            return bad();
        }
        return eval_field(c, y->stmt, n0, e->path[1], e);
    }
    if (e->npath == 3 && y->kind == SYM_ROTOR) {
        const ast_stmt *child = rotor_child(y->stmt, e->path[1]);
        if (!child) {
            CHK_ERROR(c, e->loc, "rotor '%s' has no element '%s'", n0, e->path[1]);
            return bad();
        }
        char owner[160];
        snprintf(owner, sizeof owner, "%s.%s", n0, e->path[1]);
        return eval_field(c, child, owner, e->path[2], e);
    }
    CHK_ERROR(c, e->loc, "'%s' cannot be followed by more than %s", n0,
              y->kind == SYM_ROTOR ? "an element and a field name" : "a field name");
    return bad();
}

/* --- functions ------------------------------------------------------- */

static value eval_call(chk *c, const ast_expr *e)
{
    const char *f = e->path[0];
    static const char *const one[] = {"sqrt", "sin", "cos",   "tan",  "exp",
                                      "log",  "abs", "floor", "ceil", "round"};
    int n1 = -1;
    for (int i = 0; i < (int)(sizeof one / sizeof one[0]); i++)
        if (e->npath == 1 && strcmp(f, one[i]) == 0) n1 = i;
    int two = e->npath == 1 && (!strcmp(f, "min") || !strcmp(f, "max") || !strcmp(f, "atan2"));
    if (n1 < 0 && !two) {
        CHK_ERROR(c, e->loc,
                  "unknown function '%s' (known: sqrt sin cos tan exp log abs floor ceil round "
                  "min max atan2)",
                  f);
        return bad();
    }
    int want = two ? 2 : 1;
    if (e->nitems != want) {
        CHK_ERROR(c, e->loc, "'%s' takes %d argument%s", f, want, want == 1 ? "" : "s");
        return bad();
    }
    value a = eval_expr(c, e->items[0]);
    if (!a.ok) return bad();
    if (two) {
        value b = eval_expr(c, e->items[1]);
        if (!b.ok) return bad();
        if (!dim_same(a.dim, b.dim)) {
            CHK_ERROR(c, e->loc, "the arguments of '%s' must have the same dimension", f);
            return bad();
        }
        if (!strcmp(f, "atan2")) return num(atan2(a.v, b.v), dim_of("rad"));
        return num(!strcmp(f, "min") ? fmin(a.v, b.v) : fmax(a.v, b.v), a.dim);
    }
    if (n1 == 0) {
        if (!dim_halvable(a.dim)) {
            CHK_ERROR(c, e->loc, "cannot take the square root of a value in %s",
                      dim_format(a.dim, (char[48]){0}, 48));
            return bad();
        }
        if (a.v < 0) {
            CHK_ERROR(c, e->loc, "square root of a negative number");
            return bad();
        }
        unit_dim h = {(signed char)(a.dim.m / 2), (signed char)(a.dim.kg / 2),
                      (signed char)(a.dim.s / 2), (signed char)(a.dim.rad / 2)};
        return num(sqrt(a.v), h);
    }
    if (n1 == 6) return num(fabs(a.v), a.dim);
    if (n1 >= 7) { /* floor, ceil, round: of a plain number, or the result depends on the unit */
        if (!dim_is_none(a.dim) || a.dim.rad != 0) {
            CHK_ERROR(c, e->loc,
                      "'%s' needs a plain number: a value in %s would round differently in "
                      "another unit; divide it by one first, e.g. %s(L / 1 mm)",
                      f, dim_format(a.dim, (char[48]){0}, 48), f);
            return bad();
        }
        return num(n1 == 7 ? floor(a.v) : n1 == 8 ? ceil(a.v) : round(a.v), dim_none());
    }
    if (!dim_is_none(a.dim)) {
        CHK_ERROR(c, e->loc, "'%s' needs a plain number or an angle", f);
        return bad();
    }
    if (n1 == 5 && a.v <= 0) {
        CHK_ERROR(c, e->loc, "log of a number that is not positive");
        return bad();
    }
    double r = n1 == 1   ? sin(a.v)
               : n1 == 2 ? cos(a.v)
               : n1 == 3 ? tan(a.v)
               : n1 == 4 ? exp(a.v)
                         : log(a.v);
    return num(r, dim_none());
}

/* --- arithmetic -------------------------------------------------------- */

static value eval_pow(chk *c, const ast_expr *e, value a, value b)
{
    if (!dim_is_none(b.dim)) {
        CHK_ERROR(c, e->b->loc, "an exponent must be a plain number");
        return bad();
    }
    if (dim_is_none(a.dim) && a.dim.rad == 0) return num(pow(a.v, b.v), a.dim);
    double r = round(b.v);
    if (fabs(b.v - r) > 1e-12 || fabs(r) > 12) {
        CHK_ERROR(c, e->b->loc, "a value with units can only be raised to a whole power up to 12");
        return bad();
    }
    return num(pow(a.v, r), dim_pow(a.dim, (int)r));
}

static value eval_binary(chk *c, const ast_expr *e)
{
    value a = eval_expr(c, e->a), b = eval_expr(c, e->b);
    if (!a.ok || !b.ok) return bad();
    char da[48], db[48];
    switch (e->kind) {
    case AST_ADD:
    case AST_SUB:
        if (!dim_same(a.dim, b.dim)) {
            CHK_ERROR(c, e->loc, "cannot add or subtract %s and %s",
                      dim_format(a.dim, da, sizeof da), dim_format(b.dim, db, sizeof db));
            return bad();
        }
        return num(e->kind == AST_ADD ? a.v + b.v : a.v - b.v, a.dim.rad ? a.dim : b.dim);
    case AST_MUL: return num(a.v * b.v, dim_mul(a.dim, b.dim));
    case AST_DIV:
        if (b.v == 0.0) {
            CHK_ERROR(c, e->b->loc, "division by zero");
            return bad();
        }
        return num(a.v / b.v, dim_div(a.dim, b.dim));
    case AST_POW: return eval_pow(c, e, a, b);
    default: return bad();
    }
}

value eval_expr(chk *c, const ast_expr *e)
{
    value v;
    switch (e->kind) {
    case AST_NUM: v = num(e->num * e->unit_factor, e->dim); break;
    case AST_PATH: v = eval_path(c, e); break;
    case AST_CALL: v = eval_call(c, e); break;
    case AST_NEG:
        v = eval_expr(c, e->a);
        v.v = -v.v;
        break;
    case AST_ADD:
    case AST_SUB:
    case AST_MUL:
    case AST_DIV:
    case AST_POW: v = eval_binary(c, e); break;
    default:
        if (e->kind == AST_LIST && e->nitems == 2 && e->items[0]->kind == AST_NUM &&
            e->items[1]->kind == AST_NUM)
            CHK_ERROR(c, e->loc,
                      "expected a number, not a list (the decimal mark is '.', not ',')");
        else
            CHK_ERROR(c, e->loc, "expected a number, not %s", ast_expr_kind_name(e->kind));
        return bad();
    }
    if (v.ok && !dim_in_range(v.dim)) {
        CHK_ERROR(c, e->loc, "the unit of this value has a power beyond %d", UNITS_MAX_POWER);
        return bad();
    }
    if (v.ok && !isfinite(v.v)) {
        CHK_ERROR(c, e->loc, "the value is not a finite number");
        return bad();
    }
    return v;
}

bool eval_as(chk *c, const ast_expr *e, const char *unit, const char *what, double *out)
{
    value v = eval_expr(c, e);
    if (!v.ok) return false;
    unit_dim want = unit ? dim_of(unit) : dim_none();
    if (!dim_same(v.dim, want)) {
        char got[48];
        CHK_ERROR(c, e->loc, "'%s' expects %s but got %s", what, unit_description(unit),
                  dim_format(v.dim, got, sizeof got));
        return false;
    }
    *out = v.v;
    return true;
}

/* --- speed dependencies ------------------------------------------------ */

typedef struct dep_walk {
    chk *c;
    sym **out;
    int n, max;
} dep_walk;

static void deps_of(dep_walk *w, const ast_expr *e);

/* Walk the value of a param or field once (scratch table marks it seen). */
static void deps_of_value(dep_walk *w, const ast_expr *e)
{
    memo *mo = memo_slot(w->c, &w->c->scratch, e);
    if (!mo || mo->state != MEMO_NONE) return;
    mo->state = MEMO_VISITING;
    deps_of(w, e);
}

static void add_dep(dep_walk *w, sym *r)
{
    for (int i = 0; i < w->n; i++)
        if (w->out[i] == r) return;
    if (w->n < w->max) w->out[w->n++] = r;
}

static void deps_of(dep_walk *w, const ast_expr *e)
{
    if (!e) return;
    if (e->kind == AST_PATH && e->npath > 0) {
        sym *y = sym_find(w->c, e->path[0]);
        if (!y) return;
        if (e->npath == 1 && y->kind == SYM_PARAM) deps_of_value(w, y->stmt->value);
        if (e->npath == 2 && y->kind == SYM_ROTOR && strcmp(e->path[1], "speed") == 0) {
            add_dep(w, y);
            return;
        }
        if (e->npath == 2 && y->kind != SYM_PARAM) {
            const ast_stmt *f = block_field(y->stmt, e->path[1]);
            if (f) deps_of_value(w, f->value);
        }
        return;
    }
    deps_of(w, e->a);
    deps_of(w, e->b);
    for (int i = 0; i < e->nitems; i++) deps_of(w, e->items[i]);
}

int speed_dependencies(chk *c, const ast_expr *e, sym **out, int max)
{
    dep_walk w = {c, out, 0, max};
    memo_clear(&c->scratch);
    deps_of(&w, e);
    memo_clear(&c->scratch);
    return w.n;
}
