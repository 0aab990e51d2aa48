/*
 * check_law.c — nonlinear elements read through their law's schema
 * (runtime/laws/law.h, kinds.h): the place, the plain fields with their
 * units, defaults, constraints and ranges, the second port, the DOFs the
 * kind needs.  An element whose fields are all plain is checked here
 * alone (check_law_element); the others add their own rules to these
 * steps (check_element.c, check_axial.c).
 */
#include "compiler/sema.h"

#include <stdlib.h>
#include <string.h>

static unsigned field_flags(unsigned law)
{
    return (law & LAW_REQUIRED ? FLD_REQUIRED : 0u) | (law & LAW_POSITIVE ? FLD_POSITIVE : 0u) |
           (law & LAW_NONNEG ? FLD_NONNEG : 0u);
}

/* One of the words of a choice: its index + lo, into *p (unchanged if absent). */
static bool choice_field(fieldset *fs, const law_param *q, double *p)
{
    char words[256];
    const char *list[16];
    int n = 0;
    snprintf(words, sizeof words, "%s", q->words);
    for (char *w = words, *tok; n < 16 && (tok = strtok_r(w, " ", &w));) list[n++] = tok;
    int before = fs->c->diag->nerrors;
    int k = field_choice(fs->c, fs, q->name, list, n, -1, q->hint ? q->hint : q->words);
    if (k >= 0) *p = q->lo + k;
    return fs->c->diag->nerrors == before;
}

/* A number within [lo, hi] (a whole one for LAW_INT). */
static bool ranged_field(fieldset *fs, const law_param *q, unsigned flags, double *p)
{
    const ast_stmt *st = field_find(fs, q->name);
    if (q->flags & LAW_INT) {
        int n;
        if (!field_int(fs, q->name, (int)q->lo, (int)q->hi, field_flags(flags), &n))
            return !st && !(flags & LAW_REQUIRED);
        *p = n;
        return true;
    }
    double v = *p;
    if (!field_number(fs, q->name, q->unit, field_flags(flags), &v))
        return !st && !(flags & LAW_REQUIRED);
    if (!(v >= q->lo && v <= q->hi)) {
        CHK_ERROR(fs->c, st->value->loc, "'%s' must be from %g to %g%s%s%s, not %g", q->name, q->lo,
                  q->hi, q->hint ? " (" : "", q->hint ? q->hint : "", q->hint ? ")" : "", v);
        return false;
    }
    *p = v;
    return true;
}

bool law_field(fieldset *fs, const law_kind *k, int i, unsigned extra, double *p)
{
    const law_param *q = &k->params[i];
    unsigned flags = q->flags | extra;
    if (q->when.param != i && !law_holds(q->when, p)) return true; /* (on itself: when shown) */
    if (flags & LAW_PAIR) return field_pair(fs, q->name, q->unit, &p[i]);
    if (flags & LAW_CHOICE) return choice_field(fs, q, &p[i]);
    if (flags & (LAW_RANGE | LAW_INT)) return ranged_field(fs, q, flags, &p[i]);
    bool present = field_find(fs, q->name) != NULL;
    return field_number(fs, q->name, q->unit, field_flags(flags), &p[i]) ||
           (!present && !(flags & LAW_REQUIRED));
}

bool law_fields(fieldset *fs, const law_kind *k, double *p)
{
    bool ok = true;
    for (int i = 0; i < k->nparams; i++)
        if (k->params[i].flags & LAW_FIELD) ok &= law_field(fs, k, i, 0, p);
    return ok;
}

bool law_element_begin(chk *c, const ast_stmt *s, law_kind_id kind, m_element *e,
                       const ast_expr **where, fieldset *fs, char what[128])
{
    const law_kind *k = law_kind_of(kind);
    memset(e, 0, sizeof *e);
    e->name = s->value->path[0];
    e->loc = s->value->loc;
    e->kind = kind;
    for (int i = 0; i < k->nparams; i++) e->p[i] = k->params[i].dflt;
    return element_begin(c, s, k->word, k->label, &e->at, where, fs, what);
}

bool law_port2(chk *c, fieldset *fs, const law_kind *k, m_element *e)
{
    if (!k->port2) return true;
    const ast_stmt *st = field_stmt(fs, k->port2);
    if (!st) return true;
    if (!st->value || !check_place(c, st->value, k->port2, &e->port2)) return false;
    if (e->port2.rotor == e->at.rotor) {
        CHK_ERROR(c, st->value->loc, "%s", k->port2_same);
        return false;
    }
    e->has_port2 = 1;
    return true;
}

bool law_dofs(chk *c, src_loc loc, const law_kind *k, const char *what)
{
    return needs_dofs(c, loc, what, k->dofs);
}

bool needs_dofs(chk *c, src_loc loc, const char *what, int needs)
{
    ir_dofset d = c->m->dofset;
    if (needs == LAW_NEEDS_ALL && d != IR_DOFS_ALL) {
        CHK_ERROR(c, loc, "%s acts along the axis: it needs 'dofs all;' (axial and torsion DOFs)",
                  what);
        return false;
    }
    if (needs == LAW_NEEDS_TORSION && d == IR_DOFS_LATERAL) {
        CHK_ERROR(c, loc,
                  "%s acts about the axis: it needs 'dofs lateral + torsion;' or 'dofs all;'",
                  what);
        return false;
    }
    return true;
}

void add_element(chk *c, const m_element *e)
{
    model *m = c->m;
    m_element *grown = chk_realloc(c, m->elements, (size_t)m->nelements + 1, sizeof *grown);
    if (!grown) return;
    m->elements = grown;
    sym_find(c, e->name)->index = m->nelements;
    m->elements[m->nelements++] = *e;
}

void check_law_element(chk *c, const ast_stmt *s, law_kind_id kind)
{
    const law_kind *k = law_kind_of(kind);
    m_element e;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = law_element_begin(c, s, kind, &e, &where, &fs, what);
    ok &= law_fields(&fs, k, e.p);
    ok &= law_port2(c, &fs, k, &e);
    fields_end(&fs);
    ok = ok && law_dofs(c, s->head_loc, k, what);
    if (ok) add_element(c, &e);
}
