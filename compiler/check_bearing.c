/*
 * check_bearing.c — places on rotors (`LP:330 mm`, `LP.LPC`) and linear
 * bearings: to ground, through a pedestal, or between two rotors.
 */
#include "compiler/sema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const m_rotor *place_rotor(chk *c, const char *name, src_loc loc, int *index)
{
    sym *y = sym_find(c, name);
    if (y && y->dup) return NULL; /* defined twice: reported at the definition */
    if (!y || y->kind != SYM_ROTOR) {
        const char *near = sym_suggest(c, name, SYM_ROTOR);
        if (y)
            CHK_ERROR(c, loc, "'%s' is a %s, not a rotor", name, sym_kind_name(y->kind));
        else if (near)
            CHK_ERROR(c, loc, "unknown rotor '%s'; did you mean '%s'?", name, near);
        else
            CHK_ERROR(c, loc, "unknown rotor '%s'", name);
        return NULL;
    }
    if (y->index < 0) return NULL; /* the rotor itself failed to check */
    *index = y->index;
    return &c->m->rotors[y->index];
}

static bool place_named(chk *c, const ast_expr *e, m_place *out)
{
    int ri;
    const m_rotor *r = place_rotor(c, e->path[0], e->loc, &ri);
    if (!r) return false;
    const char *name = e->path[1];
    int i = names_get(&r->children, name);
    if (i >= 0) {
        out->rotor = ri;
        out->z = r->points[i].z;
        out->loc = e->loc;
        return true;
    }
    const char *cands[64];
    int nc = 0;
    for (int k = 0; k < r->npoints && nc < 64; k++) cands[nc++] = r->points[k].name;
    const char *near = suggest(name, cands, nc);
    if (near)
        CHK_ERROR(c, e->loc, "rotor '%s' has no station '%s'; did you mean '%s'?", r->name, name,
                  near);
    else
        CHK_ERROR(c, e->loc, "rotor '%s' has no disk, mass or station named '%s'", r->name, name);
    return false;
}

bool check_place(chk *c, const ast_expr *e, const char *what, m_place *out)
{
    if (e->kind == AST_PATH && e->npath == 2) return place_named(c, e, out);
    if (e->kind != AST_PLACE) {
        CHK_ERROR(c, e->loc, "'%s' expects a place on a rotor: ROTOR:POSITION or ROTOR.STATION",
                  what);
        return false;
    }
    int ri;
    const m_rotor *r = place_rotor(c, e->path[0], e->loc, &ri);
    double z;
    if (!eval_as(c, e->b, "m", what, &z) || !r) return false;
    if (!r->shaft_ok) return false; /* the shaft's own errors are reported */
    if (!r->rigid && (z < -1e-9 || z > r->length + 1e-9)) {
        CHK_ERROR(c, e->loc, "%g mm is not on rotor '%s': its shaft runs from 0 mm to %g mm",
                  z * 1e3, r->name, r->length * 1e3);
        return false;
    }
    out->rotor = ri;
    out->z = z;
    out->loc = e->loc;
    return true;
}

/* Stiffness or damping: `k` (isotropic) or the four terms xx, xy, yx, yy. */
static void coefficients(fieldset *fs, const char *iso, const char *unit, double out[4], int full)
{
    static const char *const kn[] = {"kxx", "kxy", "kyx", "kyy"}, *const cn[] = {"cxx", "cxy",
                                                                                 "cyx", "cyy"};
    const char *const *names = iso[0] == 'k' ? kn : cn;
    double v;
    const ast_stmt *s_iso = field_stmt(fs, iso);
    bool has_iso = s_iso && field_number(fs, iso, unit, FLD_NONNEG, &v);
    if (has_iso) out[0] = out[3] = v;
    for (int i = 0; i < 4; i++) {
        if (!full && (i == 1 || i == 2)) continue;
        const ast_stmt *s = field_stmt(fs, names[i]);
        if (!s) continue;
        if (s_iso && (i == 0 || i == 3)) {
            CHK_ERROR(fs->c, s->head_loc, "'%s' conflicts with '%s' (which sets %s and %s)",
                      names[i], iso, names[0], names[3]);
            continue;
        }
        unsigned flags = (i == 0 || i == 3) ? FLD_NONNEG : 0;
        field_number(fs, names[i], unit, flags, &out[i]);
    }
}

static void check_pedestal(chk *c, m_bearing *b, const ast_stmt *s, const char *bname)
{
    if (!s) return;
    if (s->value || !s->has_body) {
        CHK_ERROR(c, s->head_loc,
                  "'pedestal' takes a block: 'pedestal { mass 20 kg; k 1e7 N/m; }'");
        return;
    }
    if (b->has_b) {
        CHK_ERROR(c, s->head_loc, "inter-shaft bearing '%s' cannot have a pedestal", bname);
        return;
    }
    char what[128];
    snprintf(what, sizeof what, "the pedestal of bearing '%s'", bname);
    fieldset fs;
    fields_begin(&fs, c, s, what);
    double k[4] = {0}, cc[4] = {0};
    b->has_pedestal = field_number(&fs, "mass", "kg", FLD_REQUIRED | FLD_POSITIVE, &b->ped_mass);
    coefficients(&fs, "k", "N/m", k, 0);
    coefficients(&fs, "c", "N*s/m", cc, 0);
    b->ped_k[0] = k[0];
    b->ped_k[1] = k[3];
    b->ped_c[0] = cc[0];
    b->ped_c[1] = cc[3];
    fields_end(&fs);
}

/* `rigid;` — the station is held (x = y = 0): a pinned support, exact where a
   very stiff spring would spoil the conditioning. */
static bool check_rigid_support(chk *c, m_bearing *b, const ast_stmt *s)
{
    if (!s) return true;
    if (s->value || s->has_body) {
        CHK_ERROR(c, s->head_loc, "'rigid' takes no value: write 'rigid;'");
        return false;
    }
    int coeffs = b->kzz != 0 || b->czz != 0;
    for (int i = 0; i < 4; i++) coeffs |= b->k[i] != 0 || b->c[i] != 0;
    if (b->has_b || b->has_pedestal || coeffs) {
        CHK_ERROR(c, s->head_loc, "a rigid bearing holds its station to ground: it takes no %s",
                  b->has_b          ? "second place ('to')"
                  : b->has_pedestal ? "pedestal"
                                    : "stiffness or damping");
        return false;
    }
    const m_rotor *r = &c->m->rotors[b->a.rotor];
    if (r->rigid && fabs(b->a.z - r->cg) > 1e-12) {
        CHK_ERROR(c, s->head_loc,
                  "on rigid rotor '%s' a rigid bearing must sit at the centre of gravity; use a "
                  "stiff bearing elsewhere",
                  r->name);
        return false;
    }
    b->rigid = 1;
    return true;
}

void check_bearing(chk *c, const ast_stmt *s)
{
    const char *name = s->value->path[0];
    int errors_before = c->diag->nerrors;
    m_bearing b;
    memset(&b, 0, sizeof b);
    b.name = name;
    b.loc = s->value->loc;
    pairset ps;
    pairs_begin(&ps, c, s);
    const ast_expr *at = pair_value(&ps, "at"), *to = pair_value(&ps, "to");
    pairs_end(&ps);
    bool ok = true;
    if (!at) {
        CHK_ERROR(c, s->value->loc, "bearing '%s' needs a place: 'bearing %s at ROTOR:POSITION'",
                  name, name);
        ok = false;
    } else {
        ok &= check_place(c, at, "at", &b.a);
    }
    if (to) {
        b.has_b = 1;
        ok &= check_place(c, to, "to", &b.b);
        if (ok && b.a.rotor == b.b.rotor) {
            CHK_ERROR(
                c, to->loc,
                "bearing '%s' joins rotor '%s' to itself; an inter-shaft bearing joins two rotors",
                name, c->m->rotors[b.a.rotor].name);
            ok = false;
        }
    }
    char what[128];
    snprintf(what, sizeof what, "bearing '%s'", name);
    fieldset fs;
    fields_begin(&fs, c, s, what);
    fs.owner = name;
    coefficients(&fs, "k", "N/m", b.k, 1);
    coefficients(&fs, "c", "N*s/m", b.c, 1);
    field_number(&fs, "kzz", "N/m", FLD_NONNEG, &b.kzz);
    field_number(&fs, "czz", "N*s/m", FLD_NONNEG, &b.czz);
    check_pedestal(c, &b, field_stmt(&fs, "pedestal"), name);
    const ast_stmt *rs = field_stmt(&fs, "rigid");
    if (ok) ok = check_rigid_support(c, &b, rs); /* needs a valid place */
    fields_end(&fs);
    int any = 0;
    for (int i = 0; i < 4; i++) any |= b.k[i] != 0 || b.c[i] != 0;
    if (c->diag->nerrors == errors_before && !any && b.kzz == 0 && b.czz == 0 && !b.rigid)
        diag_warning(c->diag, s->value->loc, "bearing '%s' has no stiffness and no damping", name);
    if (!ok) return;
    model *m = c->m;
    m_bearing *grown = chk_realloc(c, m->bearings, (size_t)m->nbearings + 1, sizeof *grown);
    if (!grown) return;
    m->bearings = grown;
    sym_find(c, name)->index = m->nbearings;
    m->bearings[m->nbearings++] = b;
}
