/*
 * fields.c — reading the fields of a block (`density 7850 kg/m^3;`) and the
 * keyword pairs of a statement (`section 185 mm od 65 mm`), with the checks
 * every field shares: duplicates, missing required fields, unknown names
 * (with a suggestion), dimension and sign.
 */
#include "compiler/sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *unit_description(const char *unit)
{
    if (!unit) return "a plain number";
    if (strcmp(unit, "rad/s") == 0) return "an angular speed (rad/s, rpm or Hz)";
    if (strcmp(unit, "rad") == 0) return "an angle (deg or rad)";
    return unit;
}

bool check_range(chk *c, src_loc loc, const char *what, double v, unsigned flags, const char *unit)
{
    const char *u = unit ? unit : "";
    double shown = v;
    /* show the value in the unit the field is usually written in */
    if (unit && strcmp(unit, "m") == 0) {
        shown = v * 1e3;
        u = "mm";
    }
    if ((flags & FLD_POSITIVE) && !(v > 0)) {
        CHK_ERROR(c, loc, "'%s' must be positive (got %g%s%s)", what, shown, *u ? " " : "", u);
        return false;
    }
    if ((flags & FLD_NONNEG) && !(v >= 0)) {
        CHK_ERROR(c, loc, "'%s' must not be negative (got %g%s%s)", what, shown, *u ? " " : "", u);
        return false;
    }
    return true;
}

/* --- fields of a block -------------------------------------------------- */

void fields_begin(fieldset *fs, chk *c, const ast_stmt *block, const char *what)
{
    static const ast_stmt no_fields; /* no body: nothing to mark used */
    memset(fs, 0, sizeof *fs);
    fs->c = c;
    fs->block = block;
    fs->what = what;
    fs->used = chk_calloc(c, (size_t)(block->nbody ? block->nbody : 1), 1);
    if (!fs->used) fs->block = &no_fields; /* out of memory (reported): read as empty */
}

static void remember(fieldset *fs, const char *name)
{
    for (int i = 0; i < fs->nknown; i++)
        if (strcmp(fs->known[i], name) == 0) return;
    if (fs->nknown < (int)(sizeof fs->known / sizeof fs->known[0])) fs->known[fs->nknown++] = name;
}

void field_known(fieldset *fs, const char *name)
{
    remember(fs, name);
    for (int i = 0; i < fs->block->nbody; i++)
        if (strcmp(fs->block->body[i]->head, name) == 0) fs->used[i] = 1;
}

static void report_missing(fieldset *fs);

void fields_end(fieldset *fs)
{
    chk *c = fs->c;
    report_missing(fs);
    for (int i = 0; i < fs->block->nbody; i++) {
        if (fs->used[i]) continue;
        const ast_stmt *s = fs->block->body[i];
        const char *near = suggest(s->head, fs->known, fs->nknown);
        if (s->is_param)
            CHK_ERROR(c, s->head_loc, "'param' is only allowed at the top level of the file");
        else if (strcmp(s->head, "maneuver") == 0 && strncmp(fs->what, "analysis ", 9) == 0)
            CHK_ERROR(c, s->head_loc,
                      "%s does not fly a maneuver (transient, sweep, bifurcation, spectrum, "
                      "waterfall, modes, campbell and unbalance do)",
                      fs->what);
        else if (is_top_level_word(s->head))
            CHK_ERROR(c, s->head_loc, "'%s' belongs at the top level of the file, not in %s",
                      s->head, fs->what);
        else if (near)
            CHK_ERROR(c, s->head_loc, "unknown field '%s' in %s; did you mean '%s'?", s->head,
                      fs->what, near);
        else
            CHK_ERROR(c, s->head_loc, "unknown field '%s' in %s", s->head, fs->what);
    }
    free(fs->used);
    fs->used = NULL;
}

const ast_stmt *field_find(const fieldset *fs, const char *name)
{
    for (int i = 0; i < fs->block->nbody; i++) {
        const ast_stmt *s = fs->block->body[i];
        if (!s->is_param && strcmp(s->head, name) == 0) return s;
    }
    return NULL;
}

const ast_stmt *field_stmt(fieldset *fs, const char *name)
{
    remember(fs, name);
    const ast_stmt *found = NULL;
    for (int i = 0; i < fs->block->nbody; i++) {
        const ast_stmt *s = fs->block->body[i];
        if (s->is_param || strcmp(s->head, name) != 0) continue;
        fs->used[i] = 1;
        if (!found) {
            found = s;
            continue;
        }
        CHK_ERROR(fs->c, s->head_loc, "'%s' is given twice in %s", name, fs->what);
        if (!fs->c->quiet) diag_note(fs->c->diag, found->head_loc, "first given here");
    }
    return found;
}

bool stmt_plain(chk *c, const ast_stmt *s)
{
    if (!s->value) {
        CHK_ERROR(c, s->head_loc, "'%s' needs a value", s->head);
        return false;
    }
    if (s->has_body) {
        CHK_ERROR(c, s->head_loc, "'%s' takes a value, not a block", s->head);
        return false;
    }
    if (s->npairs) {
        CHK_ERROR(c, s->pairs[0].key_loc, "unexpected '%s' after the value of '%s' (missing ';'?)",
                  s->pairs[0].key, s->head);
        return false;
    }
    return true;
}

bool stmt_pair(chk *c, const ast_stmt *s, const char *unit, const char *what, double out[2])
{
    if (!s) return true;
    if (!stmt_plain(c, s)) return false;
    const ast_expr *v = s->value;
    if (v->kind != AST_LIST || v->nitems != 2) {
        CHK_ERROR(c, v->loc, "'%s' expects two lengths: '%s 0.02 mm, 0 mm;'", what, what);
        return false;
    }
    return eval_as(c, v->items[0], unit, what, &out[0]) &&
           eval_as(c, v->items[1], unit, what, &out[1]);
}

/* A required field is absent: reported by fields_end(), unless an unknown
   field stands for it (a misspelling), whose error then says it all. */
static void missing(fieldset *fs, const char *name)
{
    if (fs->nmissing < (int)(sizeof fs->missing / sizeof fs->missing[0]))
        fs->missing[fs->nmissing++] = name;
}

static void report_missing(fieldset *fs)
{
    for (int m = 0; m < fs->nmissing; m++) {
        int replaced = 0;
        for (int i = 0; i < fs->block->nbody && !replaced; i++) {
            const ast_stmt *s = fs->block->body[i];
            const char *cand[1] = {fs->missing[m]};
            replaced = !fs->used[i] && !s->is_param && suggest(s->head, cand, 1) != NULL;
        }
        if (!replaced)
            CHK_ERROR(fs->c, fs->block->head_loc, "%s needs '%s'", fs->what, fs->missing[m]);
    }
}

bool field_pair(fieldset *fs, const char *name, const char *unit, double out[2])
{
    const ast_stmt *s = field_stmt(fs, name);
    if (!s) return true;
    double v[2];
    if (!stmt_pair(fs->c, s, unit, name, v)) return false;
    check_override *o = fs->owner ? override_find(fs->c, fs->owner, name) : NULL;
    if (o && !override_apply2(fs->c, o, OVR_PAIR, dim_of(unit), v)) return false;
    out[0] = v[0], out[1] = v[1];
    return true;
}

bool field_number(fieldset *fs, const char *name, const char *unit, unsigned flags, double *out)
{
    const ast_stmt *s = field_stmt(fs, name);
    if (!s) {
        if (flags & FLD_REQUIRED) missing(fs, name);
        return false;
    }
    if (!stmt_plain(fs->c, s)) return false;
    double v;
    if (!eval_as(fs->c, s->value, unit, name, &v)) return false;
    check_override *o = fs->owner ? override_find(fs->c, fs->owner, name) : NULL;
    if (o && !override_apply(fs->c, o, unit ? dim_of(unit) : dim_none(), &v)) return false;
    if (!check_range(fs->c, s->value->loc, name, v, flags, unit)) return false;
    *out = v;
    return true;
}

bool field_int(fieldset *fs, const char *name, int lo, int hi, unsigned flags, int *out)
{
    const ast_stmt *s = field_stmt(fs, name);
    if (!s) {
        if (flags & FLD_REQUIRED) missing(fs, name);
        return false;
    }
    if (!stmt_plain(fs->c, s)) return false;
    double v;
    if (!eval_as(fs->c, s->value, NULL, name, &v)) return false;
    check_override *o = fs->owner ? override_find(fs->c, fs->owner, name) : NULL;
    if (o && !override_apply(fs->c, o, dim_none(), &v)) return false;
    if (!(v >= lo && v <= hi) || v != floor(v)) { /* range first: no overflowing cast */
        CHK_ERROR(fs->c, s->value->loc, "'%s' must be a whole number from %d to %d (got %g%s)",
                  name, lo, hi, v, o ? ", from --set" : "");
        return false;
    }
    *out = (int)v;
    return true;
}

const char *field_name(fieldset *fs, const char *name, unsigned flags, src_loc *loc)
{
    const ast_stmt *s = field_stmt(fs, name);
    if (!s) {
        if (flags & FLD_REQUIRED) missing(fs, name);
        return NULL;
    }
    if (!stmt_plain(fs->c, s)) return NULL;
    const ast_expr *e = s->value;
    if (e->kind != AST_PATH || e->npath != 1) {
        CHK_ERROR(fs->c, e->loc, "'%s' expects a name, not %s", name, ast_expr_kind_name(e->kind));
        return NULL;
    }
    *loc = e->loc;
    return e->path[0];
}

/* --- pairs of one statement -------------------------------------------- */

void pairs_begin(pairset *ps, chk *c, const ast_stmt *s)
{
    memset(ps, 0, sizeof *ps);
    ps->c = c;
    ps->stmt = s;
}

void pairs_end(pairset *ps)
{
    for (int i = 0; i < ps->stmt->npairs; i++) {
        if (i < 32 && ps->used[i]) continue;
        const ast_pair *p = &ps->stmt->pairs[i];
        const char *near = suggest(p->key, ps->known, ps->nknown);
        if (near)
            CHK_ERROR(ps->c, p->key_loc, "unexpected '%s' in '%s'; did you mean '%s'?", p->key,
                      ps->stmt->head, near);
        else if (ps->nknown == 0)
            CHK_ERROR(ps->c, p->key_loc, "unexpected '%s' after the value of '%s' (missing ';'?)",
                      p->key, ps->stmt->head);
        else
            CHK_ERROR(ps->c, p->key_loc, "unexpected '%s' in '%s'", p->key, ps->stmt->head);
    }
}

const ast_expr *pair_value(pairset *ps, const char *key)
{
    if (ps->nknown < 16) ps->known[ps->nknown++] = key;
    const ast_pair *found = NULL;
    for (int i = 0; i < ps->stmt->npairs && i < 32; i++) {
        const ast_pair *p = &ps->stmt->pairs[i];
        if (strcmp(p->key, key) != 0) continue;
        ps->used[i] = 1;
        if (found) {
            CHK_ERROR(ps->c, p->key_loc, "'%s' is given twice in '%s'", key, ps->stmt->head);
            if (!ps->c->quiet) diag_note(ps->c->diag, found->key_loc, "first given here");
            continue;
        }
        found = p;
    }
    return found ? found->value : NULL;
}

bool pair_number(pairset *ps, const char *key, const char *unit, unsigned flags, double *out)
{
    const ast_expr *e = pair_value(ps, key);
    if (!e) {
        if (flags & FLD_REQUIRED)
            CHK_ERROR(ps->c, ps->stmt->head_loc, "'%s' needs '%s'", ps->stmt->head, key);
        return false;
    }
    double v;
    if (!eval_as(ps->c, e, unit, key, &v)) return false;
    if (!check_range(ps->c, e->loc, key, v, flags, unit)) return false;
    *out = v;
    return true;
}

int field_choice(chk *c, fieldset *fs, const char *key, const char *const *names, int n, int dflt,
                 const char *list)
{
    src_loc loc;
    const char *w = field_name(fs, key, 0, &loc);
    if (!w) return dflt;
    for (int i = 0; i < n; i++)
        if (!strcmp(w, names[i])) return i;
    const char *near = suggest(w, names, n);
    CHK_ERROR(c, loc, "unknown %s '%s'%s%s%s (%s)", key, w, near ? "; did you mean '" : "",
              near ? near : "", near ? "'?" : "", list);
    return dflt;
}
