/*
 * eval.c — evaluating expressions: arithmetic with dimensions, names of
 * params, fields of named blocks (`LP.speed`, `steel.E`, `LP.LPC.mass`),
 * math functions.  Params and fields are evaluated once (memo); a value
 * that depends on itself is reported, not looped on.  The recursion is
 * bounded (CHECK_MAX_EVAL_DEPTH, CHECK_MAX_REF_DEPTH in sema.h): past the
 * bound the expression is an error at its place; the dependency walk of
 * speeds keeps its own stack on the heap.
 */
#include "compiler/sema.h"
#include "grammar/parse.h"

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

void memo_forget_failed(memo_table *t)
{
    for (int i = 0; i < t->cap; i++)
        if (t->slots[i].key && t->slots[i].state == MEMO_FAILED) t->slots[i].state = MEMO_NONE;
}

void memo_free(memo_table *t)
{
    free(t->slots);
    t->slots = NULL;
    t->n = t->cap = 0;
}

/* The name of a param or field, parts[0].parts[1]...: for messages. */
static const char *joined(const char *const *parts, int n, char *buf, size_t size)
{
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && at < size; i++)
        at += (size_t)snprintf(buf + at, size - at, "%s%s", i ? "." : "", parts[i]);
    return buf;
}

static value depends_on_itself(chk *c, const char *const *parts, int n, src_loc ref, int is_speed)
{
    char label[160];
    joined(parts, n, label, sizeof label);
    if (is_speed)
        CHK_ERROR(c, ref,
                  "the speed of rotor '%s' refers to itself (a speed ratio must refer to "
                  "another rotor's speed)",
                  label);
    else
        CHK_ERROR(c, ref, "'%s' depends on itself (directly or through what it uses)", label);
    return bad();
}

/* Evaluate the value of a param or field once.  Its name, parts[0..n),
   is in the message if it turns out to depend on itself.  (Frames on the
   path of the recursion stay small: what formats messages is apart.) */
static value eval_memo(chk *c, const ast_expr *e, const char *const *parts, int n, src_loc ref,
                       int is_speed)
{
    if (c->override_expr && e == c->override_expr) return num(c->override_value, dim_of("rad/s"));
    memo *mo = memo_slot(c, c->memo, e);
    if (!mo) return bad();
    if (mo->state == MEMO_DONE) return num(mo->value, mo->dim);
    if (mo->state == MEMO_FAILED) return bad();
    if (mo->state == MEMO_VISITING) return depends_on_itself(c, parts, n, ref, is_speed);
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
    if (strcmp(block->head, "maneuver") == 0) /* its sugar's fields are its own: M.rate */
        for (int i = 0; i < block->nbody; i++) {
            const ast_stmt *s = block->body[i];
            ast_stmt *f = s->has_body && !s->is_param && strcmp(s->head, "profile") != 0
                              ? block_field(s, name)
                              : NULL;
            if (f) return f;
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

/* The override of field path[nowner] of the block named path[0..nowner). */
static check_override *field_override(chk *c, const ast_expr *path, int nowner)
{
    char owner[160];
    return override_find(c, joined(path->path, nowner, owner, sizeof owner), path->path[nowner]);
}

static value no_field(chk *c, const ast_expr *path, int nowner)
{
    char owner[160];
    CHK_ERROR(c, path->loc, "'%s' has no field '%s' with a value",
              joined(path->path, nowner, owner, sizeof owner), path->path[nowner]);
    return bad();
}

/* Field path[nowner] of `block`, which path[0..nowner) names. */
static value eval_field(chk *c, const ast_stmt *block, const ast_expr *path, int nowner)
{
    const char *field = path->path[nowner];
    const ast_stmt *f = block_field(block, field);
    if (f) {
        int is_speed = strcmp(field, "speed") == 0 &&
                       (strcmp(block->head, "rotor") == 0 || strcmp(block->head, "rigid") == 0);
        if (c->override_expr && f->value == c->override_expr) /* probing a speed relation */
            return num(c->override_value, dim_of("rad/s"));
        check_override *o = field_override(c, path, nowner);
        if (o && is_speed) /* a set speed stands alone; a plain number is SI: rad/s */
            return num(o->value, o->si ? dim_of("rad/s") : o->dim);
        value v =
            eval_memo(c, f->value, path->path, is_speed ? nowner : nowner + 1, path->loc, is_speed);
        if (v.ok && o && !override_apply(c, o, v.dim, &v.v)) return bad();
        return v;
    }
    const ast_pair *p = header_pair(block, field);
    if (p) return eval_memo(c, p->value, path->path, nowner + 1, path->loc, 0);
    return no_field(c, path, nowner);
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

static const char *const form_words[] = {"one value", "a range 'A .. B'", "two values 'A, B'"};

/* A set value of another form than the field's: said once. */
static bool wrong_form(chk *c, check_override *o, int form)
{
    if (!o->reported && !c->quiet)
        diag_error(c->diag, diag_noloc(), "--set %s: expects %s, e.g. %s, but got %s", o->name,
                   form_words[form],
                   form == OVR_RANGE  ? "30deg..120deg"
                   : form == OVR_PAIR ? "1mm,0mm"
                                      : "0.08mm",
                   form_words[o->form]);
    o->reported = 1;
    return false;
}

bool override_apply2(chk *c, check_override *o, int form, unit_dim dim, double v[2])
{
    if (o->form != form) return wrong_form(c, o, form);
    unit_dim got = dim_same(o->dim, dim) ? o->dim2 : o->dim; /* the part that differs */
    if (!o->si && !dim_same(got, dim)) {
        char want[48], gotw[48];
        if (!o->reported && !c->quiet)
            diag_error(c->diag, diag_noloc(), "--set %s: expects %s but got %s", o->name,
                       dim_format(dim, want, sizeof want), dim_format(got, gotw, sizeof gotw));
        o->reported = 1;
        return false;
    }
    v[0] = o->value, v[1] = o->value2;
    return true;
}

bool override_apply(chk *c, check_override *o, unit_dim dim, double *v)
{
    if (o->form != OVR_ONE) return wrong_form(c, o, OVR_ONE);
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
    value v = eval_memo(c, y->stmt->value, &y->name, 1, y->stmt->param_name_loc, 0);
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

/* The deepest expression the parser accepts, with a reference at its
   deepest leaf to a param as deep, can be evaluated. */
_Static_assert(CHECK_MAX_EVAL_DEPTH >= 2 * PARSE_MAX_EXPR_DEPTH, "the bounds agree");

/* Past one of the bounds: an error at e, said once per file (the values
   that needed it fail quietly after that). */
static value too_deep(chk *c, const ast_expr *e, int refs)
{
    if (!c->quiet && !c->depth_reported) {
        char name[160];
        if (refs)
            diag_error(c->diag, e->loc,
                       "'%s' is reached through more than %d params and fields that each use "
                       "the next; shorten the chain, or define each param before those that "
                       "use it",
                       joined(e->path, e->npath, name, sizeof name), CHECK_MAX_REF_DEPTH);
        else
            diag_error(c->diag, e->loc,
                       "this value is nested too deeply to evaluate: more than %d operations "
                       "within one another, through the params and fields it uses",
                       CHECK_MAX_EVAL_DEPTH);
        c->depth_reported = 1;
    }
    return bad();
}

static value eval_reference(chk *c, const ast_expr *e);

/* `LP.LPC` as a number. */
static value not_a_number(chk *c, const ast_expr *e)
{
    char what[160];
    joined(e->path, 2, what, sizeof what);
    CHK_ERROR(c, e->loc, "'%s' is an element, not a number; name one of its fields, as '%s.mass'",
              what, what);
    return bad();
}

/* A name or path, as a reference nested in the ones being evaluated. */
static value eval_path(chk *c, const ast_expr *e)
{
    if (c->ref_depth >= CHECK_MAX_REF_DEPTH) return too_deep(c, e, 1);
    c->ref_depth++;
    value v = eval_reference(c, e);
    c->ref_depth--;
    return v;
}

static value eval_reference(chk *c, const ast_expr *e)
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
        if (y->kind == SYM_ROTOR && rotor_child(y->stmt, e->path[1])) return not_a_number(c, e);
        return eval_field(c, y->stmt, e, 1);
    }
    if (e->npath == 3 && y->kind == SYM_ROTOR) {
        const ast_stmt *child = rotor_child(y->stmt, e->path[1]);
        if (!child) {
            CHK_ERROR(c, e->loc, "rotor '%s' has no element '%s'", n0, e->path[1]);
            return bad();
        }
        return eval_field(c, child, e, 2);
    }
    CHK_ERROR(c, e->loc, "'%s' cannot be followed by more than %s", n0,
              y->kind == SYM_ROTOR ? "an element and a field name" : "a field name");
    return bad();
}

/* --- functions ------------------------------------------------------- */

enum {
    FN_SQRT,
    FN_SIN,
    FN_COS,
    FN_TAN,
    FN_EXP,
    FN_LOG,
    FN_ABS,
    FN_FLOOR,
    FN_CEIL,
    FN_ROUND,
    FN_MIN, /* two arguments from here */
    FN_MAX,
    FN_ATAN2,
    FN_N
};
static const char *const function_names[FN_N] = {"sqrt", "sin", "cos",   "tan",  "exp",
                                                 "log",  "abs", "floor", "ceil", "round",
                                                 "min",  "max", "atan2"};

/* The function a call names, with the right number of arguments; −1
   (reported) if not. */
static int call_function(chk *c, const ast_expr *e)
{
    const char *f = e->path[0];
    int fn = -1;
    for (int i = 0; i < FN_N; i++)
        if (e->npath == 1 && strcmp(f, function_names[i]) == 0) fn = i;
    if (fn < 0) {
        CHK_ERROR(c, e->loc,
                  "unknown function '%s' (known: sqrt sin cos tan exp log abs floor ceil round "
                  "min max atan2)",
                  f);
        return -1;
    }
    int want = fn >= FN_MIN ? 2 : 1;
    if (e->nitems != want) {
        CHK_ERROR(c, e->loc, "'%s' takes %d argument%s", f, want, want == 1 ? "" : "s");
        return -1;
    }
    return fn;
}

static value apply_two(chk *c, const ast_expr *e, int fn, value a, value b)
{
    if (!dim_same(a.dim, b.dim)) {
        CHK_ERROR(c, e->loc, "the arguments of '%s' must have the same dimension",
                  function_names[fn]);
        return bad();
    }
    if (fn == FN_ATAN2) return num(atan2(a.v, b.v), dim_of("rad"));
    return num(fn == FN_MIN ? fmin(a.v, b.v) : fmax(a.v, b.v), a.dim);
}

static value apply_sqrt(chk *c, const ast_expr *e, value a)
{
    if (!dim_halvable(a.dim)) {
        char d[48];
        CHK_ERROR(c, e->loc, "cannot take the square root of a value in %s",
                  dim_format(a.dim, d, sizeof d));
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

/* floor, ceil, round: of a plain number, or the result depends on the unit */
static value apply_rounding(chk *c, const ast_expr *e, int fn, value a)
{
    if (!dim_is_none(a.dim) || a.dim.rad != 0) {
        char d[48];
        const char *f = function_names[fn];
        CHK_ERROR(c, e->loc,
                  "'%s' needs a plain number: a value in %s would round differently in "
                  "another unit; divide it by one first, e.g. %s(L / 1 mm)",
                  f, dim_format(a.dim, d, sizeof d), f);
        return bad();
    }
    return num(fn == FN_FLOOR ? floor(a.v) : fn == FN_CEIL ? ceil(a.v) : round(a.v), dim_none());
}

static value apply_one(chk *c, const ast_expr *e, int fn, value a)
{
    if (fn == FN_SQRT) return apply_sqrt(c, e, a);
    if (fn == FN_ABS) return num(fabs(a.v), a.dim);
    if (fn >= FN_FLOOR) return apply_rounding(c, e, fn, a);
    if (!dim_is_none(a.dim)) {
        CHK_ERROR(c, e->loc, "'%s' needs a plain number or an angle", function_names[fn]);
        return bad();
    }
    if (fn == FN_LOG && a.v <= 0) {
        CHK_ERROR(c, e->loc, "log of a number that is not positive");
        return bad();
    }
    double r = fn == FN_SIN   ? sin(a.v)
               : fn == FN_COS ? cos(a.v)
               : fn == FN_TAN ? tan(a.v)
               : fn == FN_EXP ? exp(a.v)
                              : log(a.v);
    return num(r, dim_none());
}

/* (What recurses here only evaluates the arguments.) */
static value eval_call(chk *c, const ast_expr *e)
{
    int fn = call_function(c, e);
    if (fn < 0) return bad();
    value a = eval_expr(c, e->items[0]);
    if (!a.ok) return bad();
    if (fn < FN_MIN) return apply_one(c, e, fn, a);
    value b = eval_expr(c, e->items[1]);
    if (!b.ok) return bad();
    return apply_two(c, e, fn, a, b);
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

static value apply_binary(chk *c, const ast_expr *e, value a, value b)
{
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

static value eval_binary(chk *c, const ast_expr *e)
{
    value a = eval_expr(c, e->a), b = eval_expr(c, e->b);
    if (!a.ok || !b.ok) return bad();
    return apply_binary(c, e, a, b);
}

/* An expression that is not a number: a list, a range, a string... */
static value not_a_value(chk *c, const ast_expr *e)
{
    if (e->kind == AST_LIST && e->nitems == 2 && e->items[0]->kind == AST_NUM &&
        e->items[1]->kind == AST_NUM)
        CHK_ERROR(c, e->loc, "expected a number, not a list (the decimal mark is '.', not ',')");
    else
        CHK_ERROR(c, e->loc, "expected a number, not %s", ast_expr_kind_name(e->kind));
    return bad();
}

/* v, unless its unit or its value is out of range (reported at e). */
static value in_range(chk *c, const ast_expr *e, value v)
{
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

value eval_expr(chk *c, const ast_expr *e)
{
    if (c->eval_depth >= CHECK_MAX_EVAL_DEPTH) return too_deep(c, e, 0);
    value v;
    c->eval_depth++;
    switch (e->kind) {
    case AST_NUM:
        if (e->unit_frac) {
            CHK_ERROR(c, e->loc,
                      "a fractional unit power ('%s') is for a Hertz constant only: "
                      "'hertz_constant 1.3e10 N/m^1.5;'",
                      e->unit_text);
            v = bad();
            break;
        }
        v = num(e->num * e->unit_factor, e->dim);
        break;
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
    default: v = not_a_value(c, e); break;
    }
    c->eval_depth--;
    return in_range(c, e, v);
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

/* A depth-first walk with its stack on the heap: expressions and the
   values of the params and fields they name, each value once. */
typedef struct dep_walk {
    chk *c;
    sym **out;
    int n, max;
    const ast_expr **stack;
    int nstack, capstack;
    bool failed; /* out of memory (reported) */
} dep_walk;

static void push(dep_walk *w, const ast_expr *e)
{
    if (!e || w->failed) return;
    if (w->nstack == w->capstack) {
        int cap = w->capstack ? 2 * w->capstack : 64;
        const ast_expr **grown = chk_realloc(w->c, w->stack, (size_t)cap, sizeof *grown);
        if (!grown) {
            w->failed = true;
            return;
        }
        w->stack = grown;
        w->capstack = cap;
    }
    w->stack[w->nstack++] = e;
}

/* The value of a param or field, unless walked before (scratch table). */
static void push_value(dep_walk *w, const ast_expr *e)
{
    memo *mo = memo_slot(w->c, &w->c->scratch, e);
    if (!mo || mo->state != MEMO_NONE) return;
    mo->state = MEMO_VISITING;
    push(w, e);
}

static void add_dep(dep_walk *w, sym *r)
{
    for (int i = 0; i < w->n; i++)
        if (w->out[i] == r) return;
    if (w->n < w->max) w->out[w->n++] = r;
}

static void dep_path(dep_walk *w, const ast_expr *e)
{
    sym *y = sym_find(w->c, e->path[0]);
    if (!y) return;
    if (e->npath == 1 && y->kind == SYM_PARAM) push_value(w, y->stmt->value);
    if (e->npath == 2 && y->kind == SYM_ROTOR && strcmp(e->path[1], "speed") == 0) {
        add_dep(w, y);
        return;
    }
    if (e->npath == 2 && y->kind != SYM_PARAM) {
        const ast_stmt *f = block_field(y->stmt, e->path[1]);
        if (f) push_value(w, f->value);
    }
}

/* Operands are pushed last first, so they are walked left to right. */
static void deps_of(dep_walk *w, const ast_expr *root)
{
    push(w, root);
    while (w->nstack > 0 && !w->failed) {
        const ast_expr *e = w->stack[--w->nstack];
        if (e->kind == AST_PATH && e->npath > 0) {
            dep_path(w, e);
            continue;
        }
        for (int i = e->nitems - 1; i >= 0; i--) push(w, e->items[i]);
        push(w, e->b);
        push(w, e->a);
    }
}

int speed_dependencies(chk *c, const ast_expr *e, sym **out, int max)
{
    dep_walk w = {c, out, 0, max, NULL, 0, 0, false};
    memo_clear(&c->scratch);
    deps_of(&w, e);
    memo_clear(&c->scratch);
    free(w.stack);
    return w.n;
}
