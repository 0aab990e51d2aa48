/*
 * check_axial.c — what acts along and about the rotor axis:
 *
 *   axial_rub NAME at PLACE { stiffness K; friction μ; inner_radius R1;
 *                             outer_radius R2; clearance G | clearance table
 *                             { point T, G; … }; [side z | -z;] [damping C;]
 *                             [friction_velocity V;] }
 *   drive NAME at PLACE { stiffness K; [damping C;] }
 *   force NAME at PLACE { axial F; torque T; }       (constant loads)
 *   rotor R { spin free; … }
 *
 * and the rules that tie them to the DOF set and the integrators
 * (docs/physics.md §9f–9h).
 */
#include "compiler/sema.h"
#include "grammar/parse.h"

#include "runtime/laws/axial_rub.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* `clearance table { point 0.06 s, 0 um; point 0.2 s, -0.11 um; }` */
static bool clearance_table(chk *c, const ast_stmt *st, double *p)
{
    int n = 0;
    for (int i = 0; i < st->nbody; i++) {
        const ast_stmt *pt = st->body[i];
        const ast_expr *v = pt->value;
        if (strcmp(pt->head, "point") || !v || v->kind != AST_LIST || v->nitems != 2 ||
            pt->npairs || pt->has_body) {
            CHK_ERROR(c, pt->head_loc, "a clearance table holds points: 'point 0.06 s, 0 um;'");
            return false;
        }
        if (n == AXR_MAX_POINTS) {
            CHK_ERROR(c, pt->head_loc, "a clearance table has at most %d points", AXR_MAX_POINTS);
            return false;
        }
        double t, g;
        if (!eval_as(c, v->items[0], "s", "time", &t) ||
            !eval_as(c, v->items[1], "m", "clearance", &g))
            return false;
        if (n > 0 && !(t > p[AXR_T0 + 2 * (n - 1)])) {
            CHK_ERROR(c, v->items[0]->loc, "the times of a clearance table must increase");
            return false;
        }
        p[AXR_T0 + 2 * n] = t, p[AXR_G0 + 2 * n] = g;
        n++;
    }
    if (n == 0) {
        CHK_ERROR(c, st->head_loc, "the clearance table has no point");
        return false;
    }
    p[AXR_NPTS] = n;
    return true;
}

/* --set 'B2.clearance=table { point T, G; ... }': the text read by the
   language's parser as the statement `clearance table { ... }` and checked
   as one written in the file; its errors name --set and point into it. */
static bool set_clearance_table(chk *c, check_override *o, double *p)
{
    char path[200], *src = NULL;
    snprintf(path, sizeof path, "--set %s", o->name);
    size_t len = strlen("clearance ") + strlen(o->text);
    if (!(src = malloc(len + 1))) return false;
    snprintf(src, len + 1, "clearance %s", o->text);
    diag_ctx sub;
    diag_init(&sub, path, NULL, 0);
    ast_file *f = parse_source(path, src, len, &sub);
    bool ok = f && !f->syntax_errors && sub.nerrors == 0;
    const ast_stmt *st = ok && f->nstmts == 1 ? f->stmts[0] : NULL;
    if (ok && (!st || !st->has_body || !st->value || st->value->kind != AST_PATH ||
               strcmp(st->value->path[0], "table"))) {
        diag_error(&sub, diag_noloc(), "expects 'table { point T, G; ... }'");
        ok = false;
    }
    if (ok) {
        diag_ctx *main_diag = c->diag;
        c->diag = &sub; /* the points' errors point into the --set text */
        ok = clearance_table(c, st, p) && sub.nerrors == 0;
        c->diag = main_diag;
    }
    if (!ok && !c->quiet) {
        diag_print(&sub, stderr);
        diag_error(c->diag, diag_noloc(), "--set %s: the table given is refused (see above)",
                   o->name);
    }
    o->reported = 1;
    diag_free(&sub);
    if (f) ast_file_free(f);
    free(src);
    return ok;
}

/* `clearance G;` (may be negative: a preload) or a table in time. */
static bool axial_clearance(chk *c, fieldset *fs, double *p)
{
    const ast_stmt *st = field_stmt(fs, "clearance");
    if (!st) {
        CHK_ERROR(c, fs->block->head_loc,
                  "%s needs its axial clearance: 'clearance 20 um;' or 'clearance table { point "
                  "T, G; ... }'",
                  fs->what);
        return false;
    }
    check_override *o = fs->owner ? override_find(c, fs->owner, "clearance") : NULL;
    if (o && o->form == OVR_TABLE) return set_clearance_table(c, o, p);
    if (o) { /* --set B2.clearance=5um: a constant, in place of the table too */
        p[AXR_NPTS] = 1;
        return override_apply(c, o, dim_of("m"), &p[AXR_G0]);
    }
    if (st->has_body) {
        if (!st->value || st->value->kind != AST_PATH || strcmp(st->value->path[0], "table")) {
            CHK_ERROR(c, st->head_loc, "write 'clearance table { point T, G; ... }'");
            return false;
        }
        return clearance_table(c, st, p);
    }
    if (!stmt_plain(c, st) || !eval_as(c, st->value, "m", "clearance", &p[AXR_G0])) return false;
    p[AXR_NPTS] = 1;
    return true;
}

/* `side z;` (the stator faces the disk from +z, the default) or `side -z;`. */
static bool axial_side(chk *c, fieldset *fs, double *s)
{
    *s = 1;
    const ast_stmt *st = field_stmt(fs, "side");
    if (!st) return true;
    const ast_expr *v = st->value;
    int neg = v && v->kind == AST_NEG;
    if (neg) v = v->a;
    if (!v || v->kind != AST_PATH || v->npath != 1 || strcmp(v->path[0], "z")) {
        CHK_ERROR(c, st->value ? st->value->loc : st->head_loc,
                  "'side' says where the stator is: 'side z;' (toward +z) or 'side -z;'");
        return false;
    }
    *s = neg ? -1 : 1;
    return true;
}

/* `pitch on;` (the default: the face tilts with the disk) or `pitch off;`
   (the face stays normal to z, as in the axial-rub paper's model): 1 in
   the element's `pitch_off` parameter. */
static bool axial_pitch(chk *c, fieldset *fs, double *off)
{
    *off = 0;
    const ast_stmt *st = field_stmt(fs, "pitch");
    if (!st) return true;
    const ast_expr *v = st->value;
    int word = v && v->kind == AST_PATH && v->npath == 1;
    if (!word || (strcmp(v->path[0], "on") && strcmp(v->path[0], "off"))) {
        CHK_ERROR(c, v ? v->loc : st->head_loc,
                  "'pitch' says whether the face tilts with the disk: 'pitch on;' or 'pitch off;'");
        return false;
    }
    *off = strcmp(v->path[0], "off") == 0;
    return true;
}

void check_axial_rub(chk *c, const ast_stmt *s)
{
    const law_kind *k = law_kind_of(LAW_AXIAL_RUB);
    m_element e;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = law_element_begin(c, s, LAW_AXIAL_RUB, &e, &where, &fs, what);
    double *p = e.p;
    ok &= law_fields(&fs, k, p);
    ok &= axial_side(c, &fs, &p[AXR_SIDE]);
    ok &= axial_pitch(c, &fs, &p[AXR_NOPITCH]);
    ok &= axial_clearance(c, &fs, p);
    fields_end(&fs);
    if (ok && !(p[AXR_R2] > p[AXR_R1])) {
        CHK_ERROR(c, s->head_loc, "%s: the outer radius must exceed the inner", what);
        ok = false;
    }
    ok = ok && law_dofs(c, s->head_loc, k, what);
    if (ok) add_element(c, &e);
}

/* `drive NAME at PLACE { stiffness K; damping C; }`: the rotor's speed law
   drives it through a torsional coupling at the place. */
void check_drive(chk *c, const ast_stmt *s)
{
    m_place at;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = element_begin(c, s, "drive", "drive", &at, &where, &fs, what);
    double k = 0, cd = 0;
    ok &= field_number(&fs, "stiffness", "N*m/rad", FLD_REQUIRED | FLD_POSITIVE, &k);
    field_number(&fs, "damping", "N*m*s/rad", FLD_NONNEG, &cd);
    fields_end(&fs);
    if (!ok || !needs_dofs(c, s->head_loc, what, LAW_NEEDS_TORSION)) return;
    m_rotor *r = &c->m->rotors[at.rotor];
    if (r->has_drive) {
        CHK_ERROR(c, s->head_loc, "rotor '%s' has a drive already", r->name);
        return;
    }
    r->has_drive = 1, r->drive_at = at, r->drive_k = k, r->drive_c = cd, r->drive_loc = s->head_loc;
}

/* `force NAME at PLACE { axial F; torque T; }`: constant loads. */
bool check_steady_force(chk *c, fieldset *fs, m_force *f)
{
    const ast_stmt *ax = field_stmt(fs, "axial"), *tq = field_stmt(fs, "torque");
    bool ok = true;
    if (ax) {
        ok &= stmt_plain(c, ax) && eval_as(c, ax->value, "N", "axial", &f->axial);
        ok = ok && needs_dofs(c, ax->head_loc, "an axial load", LAW_NEEDS_ALL);
    }
    if (tq) {
        ok &= stmt_plain(c, tq) && eval_as(c, tq->value, "N*m", "torque", &f->torque);
        ok = ok && needs_dofs(c, tq->head_loc, "a torque", LAW_NEEDS_TORSION);
    }
    f->steady = 1;
    return ok;
}

/* Free spins: torsion DOFs, a constant speed, no followers either way. */
void check_spins(chk *c)
{
    model *m = c->m;
    for (int r = 0; r < m->nrotors; r++) {
        const m_rotor *ro = &m->rotors[r];
        if (!ro->spin_free) continue;
        const char *why = m->dofset == IR_DOFS_LATERAL
                              ? "needs torsion DOFs: write 'dofs lateral + torsion;' or 'dofs all;'"
                          : ro->speed_of >= 0 ? "cannot follow another rotor's speed"
                          : ro->law != IR_SPEED_CONSTANT
                              ? "needs a constant speed: its law gives only the initial speed"
                          : ro->has_drive ? "has a drive: a driven rotor's speed follows its law"
                                          : NULL;
        for (int o = 0; !why && o < m->nrotors; o++)
            if (m->rotors[o].speed_of == r)
                why = "is followed by another rotor; a free spin cannot lead";
        if (why) CHK_ERROR(c, ro->spin_loc, "rotor '%s' with 'spin free' %s", ro->name, why);
    }
}

/* Integrators: forces that depend on accelerations (an unbalance with
   torsion DOFs) and the axial rub run with Newmark. */
bool check_method_allowed(chk *c, src_loc loc, ir_method method)
{
    const model *m = c->m;
    if (method == IR_NEWMARK) return true;
    const char *what = NULL;
    for (int e = 0; !what && e < m->nelements; e++)
        what = law_kind_of(m->elements[e].kind)->newmark_only;
    for (int r = 0; !what && m->dofset != IR_DOFS_LATERAL && r < m->nrotors; r++) {
        const m_rotor *ro = &m->rotors[r];
        int ub = ro->unbalance != 0;
        for (int i = 0; i < ro->npoints; i++) ub |= ro->points[i].unbalance != 0;
        if (ub) what = law_kind_of(LAW_UNBALANCE)->newmark_only; /* lowering makes one each */
    }
    for (int b = 0; !what && b < m->nbearings; b++) /* followed by Newmark's drift iteration */
        if (m->bearings[b].speed_rotor >= 0)
            what = "bearings with coefficient tables against speed";
    if (!what) return true;
    CHK_ERROR(c, loc, "the model has %s, which runs with 'method newmark;'", what);
    return false;
}
