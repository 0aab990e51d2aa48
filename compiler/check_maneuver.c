/*
 * check_maneuver.c — `maneuver NAME { ... }`: the motion of the engine's
 * frame, in its general form or as the sugar of the papers' cases (turn,
 * pull-up, roll, overload), lowered here to the general form
 * (acceleration, angular velocity, position from the centre), with a time
 * profile; and an analysis's `maneuver M;` (docs/language.md, Maneuvers).
 *
 * Flight is along +z.  A turn of radius R at rate w about the lateral axis
 * â has ω = w â and X = sign(w) R (ẑ × â), so that ω × X = |w| R ẑ; a pull-up
 * about the pitch axis â has "up" û ⟂ â against gravity, ω = w (ẑ × û) and
 * X = −sign(w) R û (positive rate: nose up, centre above).
 */
#include "compiler/sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_PROFILE = 256 };

/* What a maneuver's statements set, and where (for "given twice"). */
typedef struct man_slots {
    const ast_stmt *accel, *omega, *at; /* the statement that set each, or NULL */
} man_slots;

static bool claim(chk *c, const ast_stmt **slot, const ast_stmt *s, const char *what)
{
    if (*slot) {
        CHK_ERROR(c, s->head_loc, "%s is given twice (by '%s' and '%s')", what, (*slot)->head,
                  s->head);
        if (!c->quiet) diag_note(c->diag, (*slot)->head_loc, "first given here");
        return false;
    }
    *slot = s;
    return true;
}

/* `WORD a, b, c;` in unit, into out[3]. */
static bool vec3(chk *c, const ast_stmt *s, const char *unit, double out[3])
{
    if (!stmt_plain(c, s)) return false;
    const ast_expr *v = s->value;
    if (v->kind != AST_LIST || v->nitems != 3) {
        CHK_ERROR(c, v->loc, "'%s' expects three values along x, y, z: '%s 0 %s, 0 %s, 0 %s;'",
                  s->head, s->head, unit, unit, unit);
        return false;
    }
    for (int i = 0; i < 3; i++)
        if (!eval_as(c, v->items[i], unit, s->head, &out[i])) return false;
    return true;
}

/* A lateral axis word, x or y (with a sign when signed): its index and sign. */
static bool lateral_axis(chk *c, const ast_expr *e, int signed_ok, int *axis, double *sign)
{
    *sign = 1;
    if (signed_ok && e->kind == AST_NEG) *sign = -1, e = e->a;
    if (e->kind == AST_PATH && e->npath == 1 &&
        (!strcmp(e->path[0], "x") || !strcmp(e->path[0], "y"))) {
        *axis = e->path[0][0] == 'x' ? 0 : 1;
        return true;
    }
    CHK_ERROR(c, e->loc, "%s", signed_ok ? "a direction is x, y, -x or -y" : "an axis is x or y");
    return false;
}

/* The lateral axis gravity lies along (its sign in *sign), or −1. */
static int gravity_axis(const chk *c, double *sign)
{
    const double *g = c->m->gravity;
    *sign = 1;
    if (!c->m->has_gravity || (g[0] != 0) == (g[1] != 0)) return -1;
    int k = g[0] != 0 ? 0 : 1;
    *sign = g[k] > 0 ? 1 : -1;
    return k;
}

/* `rate w;` or `speed V;` (with `radius R`): the signed rate, into *w. */
static bool turn_rate(chk *c, fieldset *fs, double R, double *w)
{
    double rate = 0, V = 0;
    bool has_rate = field_number(fs, "rate", "rad/s", 0, &rate);
    bool has_speed = field_number(fs, "speed", "m/s", 0, &V);
    const ast_stmt *r = field_find(fs, "rate"), *v = field_find(fs, "speed");
    if (r && v) {
        CHK_ERROR(c, v->head_loc, "%s gives both 'rate' and 'speed'; give one of them", fs->what);
        return false;
    }
    if (!r && !v) {
        CHK_ERROR(c, fs->block->head_loc, "%s needs 'rate' (rad/s) or 'speed' (m/s)", fs->what);
        return false;
    }
    if (!has_rate && !has_speed) return false; /* reported */
    *w = has_rate ? rate : V / R;
    return true;
}

/* `turn { ... }` and `pull_up { ... }`: ω and X. */
static void check_circle(chk *c, const ast_stmt *s, const char *name, int pull, double omega[3],
                         double at[3])
{
    char what[96];
    snprintf(what, sizeof what, "'%s' of maneuver '%s'", s->head, name);
    if (!s->has_body || s->value || s->npairs) {
        CHK_ERROR(c, s->head_loc, "'%s' takes a block: '%s { radius 2 km; rate 0.1 rad/s; }'",
                  s->head, s->head);
        return;
    }
    fieldset fs;
    fields_begin(&fs, c, s, what);
    fs.owner = name; /* --set M.rate=... */
    double R = 0, w = 0, gs;
    bool ok = field_number(&fs, "radius", "m", FLD_REQUIRED | FLD_POSITIVE, &R);
    ok = turn_rate(c, &fs, ok ? R : 1.0, &w) && ok; /* its fields are read either way */
    const ast_stmt *ax = field_stmt(&fs, "axis");
    int axis = -1, g = gravity_axis(c, &gs);
    double sign;
    if (ax && stmt_plain(c, ax)) {
        if (!lateral_axis(c, ax->value, 0, &axis, &sign)) ok = false;
    } else if (!ax) {
        axis = g < 0  ? -1
               : pull ? 1 - g
                      : g; /* a turn about the vertical, a pull-up about the other */
        if (axis < 0 && ok) {
            CHK_ERROR(c, s->head_loc,
                      "%s needs 'axis x;' or 'axis y;' (the model's gravity does not say which "
                      "lateral axis is vertical)",
                      what);
            ok = false;
        }
    } else
        ok = false;
    fields_end(&fs);
    if (!ok || axis < 0) return;
    double a[3] = {0, 0, 0}, zxa[3];
    a[axis] = 1;
    if (!pull) { /* ω = w â, X = sign(w) R (ẑ × â) */
        zxa[0] = -a[1], zxa[1] = a[0], zxa[2] = 0;
        for (int i = 0; i < 3; i++) omega[i] = w * a[i], at[i] = (w < 0 ? -R : R) * zxa[i];
        return;
    }
    double u[3] = {0, 0, 0}; /* up: the other lateral axis, against gravity */
    u[1 - axis] = g == 1 - axis ? -gs : 1;
    double zxu[3] = {-u[1], u[0], 0};
    for (int i = 0; i < 3; i++) omega[i] = w * zxu[i], at[i] = (w < 0 ? R : -R) * u[i];
}

/* `roll { rate w; }`: ω = w ẑ. */
static void check_roll(chk *c, const ast_stmt *s, const char *name, double omega[3])
{
    char what[96];
    snprintf(what, sizeof what, "'roll' of maneuver '%s'", name);
    if (!s->has_body || s->value || s->npairs) {
        CHK_ERROR(c, s->head_loc, "'roll' takes a block: 'roll { rate 1 rad/s; }'");
        return;
    }
    fieldset fs;
    fields_begin(&fs, c, s, what);
    fs.owner = name;
    double w = 0;
    bool ok = field_number(&fs, "rate", "rad/s", FLD_REQUIRED, &w);
    fields_end(&fs);
    if (ok) omega[0] = 0, omega[1] = 0, omega[2] = w;
}

/* `overload N gn [direction D];`: the frame accelerates at −N D, so that
   every mass feels N along D, as `gravity N direction D` would make it. */
static void check_overload(chk *c, const ast_stmt *s, const char *name, double accel[3])
{
    if (!s->value || s->has_body) {
        CHK_ERROR(c, s->head_loc, "'overload' needs a value: 'overload 10 gn direction -y;'");
        return;
    }
    double N;
    if (!eval_as(c, s->value, "m/s^2", "overload", &N)) return;
    check_override *o = override_find(c, name, "overload");
    if (o && !override_apply(c, o, dim_of("m/s^2"), &N)) return;
    pairset ps;
    pairs_begin(&ps, c, s);
    const ast_expr *d = pair_value(&ps, "direction");
    pairs_end(&ps);
    int axis = 1;
    double sign = -1, gs;
    int g = gravity_axis(c, &gs);
    if (d) {
        if (!lateral_axis(c, d, 1, &axis, &sign)) return;
    } else if (g >= 0)
        axis = g, sign = gs;
    accel[0] = accel[1] = accel[2] = 0;
    accel[axis] = -N * sign;
}

/* `profile { point T, S; ... }`: increasing times, plain scales. */
static void check_profile(chk *c, const ast_stmt *s, m_maneuver *v)
{
    if (!s->has_body || s->value || s->npairs) {
        CHK_ERROR(c, s->head_loc,
                  "'profile' takes a block: 'profile { point 0 s, 0; point 1 s, 1; }'");
        return;
    }
    double *t = chk_calloc(c, MAX_PROFILE, sizeof *t), *f = chk_calloc(c, MAX_PROFILE, sizeof *f);
    int n = 0, ok = t && f;
    for (int i = 0; i < s->nbody && ok; i++) {
        const ast_stmt *p = s->body[i];
        if (p->is_param || strcmp(p->head, "point") != 0) {
            CHK_ERROR(c, p->head_loc, "a profile holds only 'point TIME, SCALE;' statements");
            ok = 0;
        } else if (!stmt_plain(c, p)) {
            ok = 0;
        } else if (p->value->kind != AST_LIST || p->value->nitems != 2) {
            CHK_ERROR(c, p->value->loc, "'point' expects a time and a scale: 'point 2 s, 0.5;'");
            ok = 0;
        } else if (n == MAX_PROFILE) {
            CHK_ERROR(c, p->head_loc, "a profile holds at most %d points", MAX_PROFILE);
            ok = 0;
        } else if (eval_as(c, p->value->items[0], "s", "point", &t[n]) &&
                   eval_as(c, p->value->items[1], NULL, "point", &f[n])) {
            if (n > 0 && !(t[n] > t[n - 1])) {
                CHK_ERROR(c, p->value->items[0]->loc,
                          "the times of a profile must increase (%g s after %g s)", t[n], t[n - 1]);
                ok = 0;
            }
            n++;
        } else
            ok = 0;
    }
    if (ok && n == 0) {
        CHK_ERROR(c, s->head_loc, "a profile needs at least one 'point TIME, SCALE;'");
        ok = 0;
    }
    if (ok) {
        v->profile_t = t, v->profile_s = f, v->nprofile = n;
        return;
    }
    free(t), free(f);
}

static void add_maneuver(chk *c, const m_maneuver *v)
{
    model *m = c->m;
    m_maneuver *grown = chk_realloc(c, m->maneuvers, (size_t)m->nmaneuvers + 1, sizeof *grown);
    if (!grown) {
        free(v->profile_t), free(v->profile_s);
        return;
    }
    m->maneuvers = grown;
    sym_find(c, v->name)->index = m->nmaneuvers;
    m->maneuvers[m->nmaneuvers++] = *v;
}

/* One statement of a maneuver's body. */
static void check_item(chk *c, const ast_stmt *s, m_maneuver *v, man_slots *sl, int *nprofiles)
{
    const char *h = s->head, *name = v->name;
    if (!strcmp(h, "acceleration")) {
        if (claim(c, &sl->accel, s, "the acceleration")) vec3(c, s, "m/s^2", v->accel);
    } else if (!strcmp(h, "angular_velocity")) {
        if (claim(c, &sl->omega, s, "the angular velocity")) vec3(c, s, "rad/s", v->omega);
    } else if (!strcmp(h, "at")) {
        if (claim(c, &sl->at, s, "the position 'at'")) vec3(c, s, "m", v->at);
    } else if (!strcmp(h, "turn") || !strcmp(h, "pull_up")) {
        if (claim(c, &sl->omega, s, "the angular velocity") &&
            claim(c, &sl->at, s, "the position 'at'"))
            check_circle(c, s, name, h[0] == 'p', v->omega, v->at);
    } else if (!strcmp(h, "roll")) {
        if (claim(c, &sl->omega, s, "the angular velocity")) check_roll(c, s, name, v->omega);
    } else if (!strcmp(h, "overload")) {
        if (claim(c, &sl->accel, s, "the acceleration")) check_overload(c, s, name, v->accel);
    } else if (!strcmp(h, "level")) {
        if (s->value || s->has_body || s->npairs)
            CHK_ERROR(c, s->head_loc, "'level' takes nothing: 'level;'");
    } else if (!strcmp(h, "profile")) {
        if ((*nprofiles)++)
            CHK_ERROR(c, s->head_loc, "'profile' is given twice in maneuver '%s'", name);
        else
            check_profile(c, s, v);
    } else {
        static const char *const words[] = {
            "acceleration", "angular_velocity", "at",    "turn",   "pull_up",
            "roll",         "overload",         "level", "profile"};
        const char *near = suggest(h, words, 9);
        if (s->is_param)
            CHK_ERROR(c, s->head_loc, "'param' is only allowed at the top level of the file");
        else if (near)
            CHK_ERROR(c, s->head_loc, "unknown field '%s' in maneuver '%s'; did you mean '%s'?", h,
                      name, near);
        else
            CHK_ERROR(c, s->head_loc,
                      "unknown field '%s' in maneuver '%s' (expected acceleration, "
                      "angular_velocity, at, turn, pull_up, roll, overload, level or profile)",
                      h, name);
    }
}

void check_maneuver(chk *c, const ast_stmt *s)
{
    m_maneuver v;
    memset(&v, 0, sizeof v);
    v.name = s->value->path[0];
    v.loc = s->value->loc;
    if (s->npairs)
        CHK_ERROR(c, s->pairs[0].key_loc, "unexpected '%s' in 'maneuver %s'", s->pairs[0].key,
                  v.name);
    man_slots sl = {NULL, NULL, NULL};
    int errors = c->diag->nerrors, nprofiles = 0;
    for (int i = 0; i < s->nbody && !c->diag->oom; i++)
        check_item(c, s->body[i], &v, &sl, &nprofiles);
    if (c->diag->nerrors > errors || c->diag->oom) {
        free(v.profile_t), free(v.profile_s);
        return;
    }
    add_maneuver(c, &v);
}

int check_maneuver_ref(chk *c, fieldset *fs, ir_analysis_kind kind)
{
    (void)kind; /* every analysis that asks takes one */
    src_loc loc;
    const char *name = field_name(fs, "maneuver", 0, &loc);
    if (!name) return -1;
    sym *y = sym_find(c, name);
    if (!y || y->kind != SYM_MANEUVER) {
        const char *near = sym_suggest(c, name, SYM_MANEUVER);
        CHK_ERROR(c, loc, "'maneuver' expects a maneuver, and '%s' is not one%s%s%s", name,
                  near ? "; did you mean '" : "", near ? near : "", near ? "'?" : "");
        return -1;
    }
    return y->index; /* −1 if the maneuver itself had errors (reported there) */
}
