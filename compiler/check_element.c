/*
 * check_element.c — nonlinear force elements and external loads:
 *
 *   rub NAME at PLACE { clearance C; stiffness K; [friction μ;] [damping c;]
 *                       [radius R;] [offset DX, DY;] [friction_velocity V;] }
 *   force NAME at PLACE { amplitude F; frequency W; [phase P;]
 *                         [direction x | y | -x | -y | DX, DY;] [rotating;] }
 *   gravity G [direction -y];
 */
#include "sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Default regularisation of Coulomb friction's sign (runtime/kernels/rub.h). */
#define DEFAULT_FRICTION_VELOCITY 1e-3

/* The outer radius of the rotor at a place: a disk given by geometry, or
   the shaft section there; 0 if unknown (rigid rotors, disks by mass). */
static double rotor_radius_at(chk *c, const m_place *p, const ast_expr *at)
{
    const m_rotor *r = &c->m->rotors[p->rotor];
    if (at->kind == AST_PATH && at->npath == 2) {
        sym *y = sym_find(c, at->path[0]);
        const ast_stmt *rs = y ? y->stmt : NULL;
        for (int i = 0; rs && i < rs->nbody; i++) {
            const ast_stmt *d = rs->body[i];
            if (strcmp(d->head, "disk") || !d->value || d->value->kind != AST_PATH ||
                strcmp(d->value->path[0], at->path[1]))
                continue;
            const ast_stmt *od = block_field(d, "od");
            double v;
            c->quiet++; /* already checked with the disk */
            int ok = od && eval_as(c, od->value, "m", "od", &v);
            c->quiet--;
            if (ok) return v / 2;
        }
    }
    if (r->rigid) return 0;
    double z0 = 0, best = 0;
    for (int s = 0; s < r->nsections; s++) {
        double z1 = z0 + r->sections[s].length;
        if (p->z >= z0 - 1e-9 && p->z <= z1 + 1e-9) best = fmax(best, r->sections[s].od / 2);
        z0 = z1;
    }
    return best;
}

/* `offset DX, DY;` — two lengths. */
static bool pair_of_lengths(chk *c, const ast_stmt *s, const char *what, double out[2])
{
    if (!s) return true;
    if (!stmt_plain(c, s)) return false;
    const ast_expr *v = s->value;
    if (v->kind != AST_LIST || v->nitems != 2) {
        CHK_ERROR(c, v->loc, "'%s' expects two lengths: '%s 0.02 mm, 0 mm;'", what, what);
        return false;
    }
    return eval_as(c, v->items[0], "m", what, &out[0]) &&
           eval_as(c, v->items[1], "m", what, &out[1]);
}

/* Name and place of an element statement: `rub NAME at PLACE {`. */
static bool element_place(chk *c, const ast_stmt *s, const char *kind, m_place *at,
                          const ast_expr **where)
{
    pairset ps;
    pairs_begin(&ps, c, s);
    *where = pair_value(&ps, "at");
    pairs_end(&ps);
    if (!*where) {
        CHK_ERROR(c, s->value->loc, "%s '%s' needs a place: '%s %s at ROTOR.STATION { ... }'", kind,
                  s->value->path[0], kind, s->value->path[0]);
        return false;
    }
    return check_place(c, *where, "at", at);
}

void check_rub(chk *c, const ast_stmt *s)
{
    const char *name = s->value->path[0];
    m_rub rb;
    memset(&rb, 0, sizeof rb);
    rb.name = name;
    rb.loc = s->value->loc;
    rb.vfric = DEFAULT_FRICTION_VELOCITY;
    const ast_expr *where;
    bool ok = element_place(c, s, "rub", &rb.at, &where);
    char what[128];
    snprintf(what, sizeof what, "rub '%s'", name);
    fieldset fs;
    fields_begin(&fs, c, s, what);
    fs.owner = name;
    ok &= field_number(&fs, "clearance", "m", FLD_REQUIRED | FLD_POSITIVE, &rb.clearance);
    ok &= field_number(&fs, "stiffness", "N/m", FLD_REQUIRED | FLD_POSITIVE, &rb.stiffness);
    field_number(&fs, "friction", NULL, FLD_NONNEG, &rb.friction);
    field_number(&fs, "damping", "N*s/m", FLD_NONNEG, &rb.damping);
    field_number(&fs, "friction_velocity", "m/s", FLD_POSITIVE, &rb.vfric);
    bool has_radius = field_number(&fs, "radius", "m", FLD_POSITIVE, &rb.radius);
    ok &= pair_of_lengths(c, field_stmt(&fs, "offset"), "offset", rb.offset);
    fields_end(&fs);
    if (!ok) return;
    if (!has_radius) rb.radius = rotor_radius_at(c, &rb.at, where);
    if (!(rb.radius > 0) && rb.friction > 0) {
        CHK_ERROR(c, s->head_loc,
                  "rub '%s' needs the rotor's 'radius' at the contact (for the surface speed of "
                  "friction)",
                  name);
        return;
    }
    model *m = c->m;
    m->rubs = realloc(m->rubs, (size_t)(m->nrubs + 1) * sizeof *m->rubs);
    if (!m->rubs) abort();
    sym_find(c, name)->index = m->nrubs;
    m->rubs[m->nrubs++] = rb;
}

/* A direction in the x–y plane: a word (x, y, -x, -y) or two numbers. */
static bool direction(chk *c, const ast_expr *e, double dir[2])
{
    int neg = 0;
    if (e->kind == AST_NEG) neg = 1, e = e->a;
    if (e->kind == AST_PATH && e->npath == 1 &&
        (!strcmp(e->path[0], "x") || !strcmp(e->path[0], "y"))) {
        dir[0] = !strcmp(e->path[0], "x") ? (neg ? -1 : 1) : 0;
        dir[1] = !strcmp(e->path[0], "y") ? (neg ? -1 : 1) : 0;
        return true;
    }
    if (!neg && e->kind == AST_LIST && e->nitems == 2) {
        if (!eval_as(c, e->items[0], NULL, "direction", &dir[0]) ||
            !eval_as(c, e->items[1], NULL, "direction", &dir[1]))
            return false;
        double n = hypot(dir[0], dir[1]);
        if (n > 0) {
            dir[0] /= n, dir[1] /= n;
            return true;
        }
    }
    CHK_ERROR(c, e->loc, "a direction is x, y, -x, -y or two numbers (1, 1)");
    return false;
}

void check_force(chk *c, const ast_stmt *s)
{
    const char *name = s->value->path[0];
    m_force f;
    memset(&f, 0, sizeof f);
    f.name = name;
    f.loc = s->value->loc;
    f.dir[0] = 1;
    const ast_expr *where;
    bool ok = element_place(c, s, "force", &f.at, &where);
    char what[128];
    snprintf(what, sizeof what, "force '%s'", name);
    fieldset fs;
    fields_begin(&fs, c, s, what);
    fs.owner = name;
    ok &= field_number(&fs, "amplitude", "N", FLD_REQUIRED | FLD_NONNEG, &f.amplitude);
    ok &= field_number(&fs, "frequency", "rad/s", FLD_REQUIRED | FLD_NONNEG, &f.omega);
    const ast_stmt *ph = field_stmt(&fs, "phase");
    if (ph && stmt_plain(c, ph)) ok &= eval_as(c, ph->value, "rad", "phase", &f.phase);
    const ast_stmt *dir = field_stmt(&fs, "direction"), *rot = field_stmt(&fs, "rotating");
    if (dir && rot) {
        CHK_ERROR(c, dir->head_loc,
                  "a rotating force turns in the x-y plane: it has no 'direction'");
        ok = false;
    } else if (dir && stmt_plain(c, dir)) {
        ok &= direction(c, dir->value, f.dir);
    } else if (rot) {
        if (rot->value || rot->has_body) {
            CHK_ERROR(c, rot->head_loc, "'rotating' takes no value: write 'rotating;'");
            ok = false;
        }
        f.rotating = 1;
    }
    fields_end(&fs);
    if (!ok) return;
    model *m = c->m;
    m->forces = realloc(m->forces, (size_t)(m->nforces + 1) * sizeof *m->forces);
    if (!m->forces) abort();
    sym_find(c, name)->index = m->nforces;
    m->forces[m->nforces++] = f;
}

void check_gravity(chk *c, const ast_stmt *s)
{
    if (!s->value || s->has_body) {
        CHK_ERROR(c, s->head_loc, "'gravity' needs a value: 'gravity 1 gn direction -y;'");
        return;
    }
    double g, dir[2] = {0, -1};
    if (!eval_as(c, s->value, "m/s^2", "gravity", &g)) return;
    pairset ps;
    pairs_begin(&ps, c, s);
    const ast_expr *d = pair_value(&ps, "direction");
    pairs_end(&ps);
    if (d && !direction(c, d, dir)) return;
    if (c->m->has_gravity) {
        CHK_ERROR(c, s->head_loc, "'gravity' is given twice");
        return;
    }
    c->m->has_gravity = 1;
    c->m->gravity[0] = g * dir[0];
    c->m->gravity[1] = g * dir[1];
}
