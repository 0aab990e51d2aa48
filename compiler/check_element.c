/*
 * check_element.c — nonlinear force elements and external loads:
 *
 *   rub NAME at PLACE { clearance C; stiffness K; [friction μ;] [damping c;]
 *                       [radius R;] [offset DX, DY;] [friction_velocity V;] }
 *   force NAME at PLACE { amplitude F; frequency W; [phase P;]
 *                         [direction x | y | -x | -y | DX, DY;] [rotating;] }
 *   gravity G [direction -y];
 */
#include "compiler/sema.h"

#include "runtime/base/units.h"

#include "runtime/laws/rolling.h"
#include "runtime/laws/rub.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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
        const m_section *sec = &r->sections[s];
        if (p->z >= z0 - 1e-9 && p->z <= z1 + 1e-9) { /* a cone's, a layer's at z */
            double t = fmin(fmax((p->z - z0) / sec->length, 0.0), 1.0);
            best = fmax(best, (sec->od + (sec->od2 - sec->od) * t) / 2);
            for (int k = 0; k < sec->nlayers; k++)
                best = fmax(
                    best, (sec->layers[k].od1 + (sec->layers[k].od2 - sec->layers[k].od1) * t) / 2);
        }
        z0 = z1;
    }
    return best;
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

/* The place and the fields of an element statement `KIND NAME at PLACE
   { … }`: what (128 bytes, borrowed by fs) names it in messages ("rub 'R1'"). */
bool element_begin(chk *c, const ast_stmt *s, const char *kind, const char *label, m_place *at,
                   const ast_expr **where, fieldset *fs, char what[128])
{
    const char *name = s->value->path[0];
    bool ok = element_place(c, s, kind, at, where);
    snprintf(what, 128, "%s '%s'", label, name);
    fields_begin(fs, c, s, what);
    fs->owner = name;
    return ok;
}

/* `contact F at P;`: the force at one penetration, K = F / Pⁿ. */
static bool contact_point(chk *c, const ast_stmt *st, double n, double *K)
{
    double F, P = 0;
    if (!st->value || !eval_as(c, st->value, "N", "contact force", &F) ||
        !check_range(c, st->value->loc, "contact force", F, FLD_POSITIVE, "N"))
        return false;
    pairset ps;
    pairs_begin(&ps, c, st);
    bool ok = pair_number(&ps, "at", "m", FLD_REQUIRED | FLD_POSITIVE, &P);
    pairs_end(&ps);
    if (!ok) return false;
    *K = F / pow(P, n);
    return true;
}

/* A unit FORCE/LENGTH^p written with a fractional power (`N/m^1.5`,
   `kN/mm^1.5`): the factor of K to N/m^n (the length's to the power n,
   the contact's exponent, whatever p's rounding), or 0 if it is not one;
   *p the power written. */
static double hertz_unit(const char *text, double n, double *p)
{
    const char *slash = strchr(text, '/'), *caret = slash ? strchr(slash, '^') : NULL;
    if (!slash || !caret || strchr(slash + 1, '/') || strchr(slash + 1, '*')) return 0;
    double ff, lf;
    unit_dim fd, ld;
    size_t at, len;
    if (!units_parse(text, (size_t)(slash - text), &ff, &fd, &at, &len) ||
        !units_parse(slash + 1, (size_t)(caret - slash - 1), &lf, &ld, &at, &len) ||
        !dim_same(fd, dim_of("N")) || !dim_same(ld, dim_of("m")))
        return 0;
    *p = strtod(caret + 1, NULL);
    return ff / pow(lf, n);
}

/* `hertz_constant K;`: the contact's constant itself, F = K pⁿ, in N/mⁿ:
   written with that unit (`1.3e10 N/m^1.5`, or `N/mm^1.5`; the power
   must be the exponent), as a plain number (SI), or with a whole exponent
   in any unit of N/mⁿ. */
static bool hertz_constant(chk *c, fieldset *fs, const ast_stmt *st, double n, double *K)
{
    const ast_expr *v = st->value;
    if (!v || st->has_body) {
        CHK_ERROR(c, st->head_loc,
                  "'hertz_constant' expects a value: 'hertz_constant 1.3e10 N/m^%g;'", n);
        return false;
    }
    pairset ps; /* nothing follows the value */
    pairs_begin(&ps, c, st);
    pairs_end(&ps);
    if (v->kind == AST_NUM && v->unit_frac) {
        double p = 0, f = hertz_unit(v->unit_text, n, &p);
        if (!(f > 0)) {
            CHK_ERROR(c, v->loc,
                      "a Hertz constant is a force over a length to the power n: 'N/m^%g', not "
                      "'%s'",
                      n, v->unit_text);
            return false;
        }
        if (fabs(p - n) > 5e-4 * n) {
            CHK_ERROR(c, v->loc,
                      "this Hertz constant is in N/m^%g, but the contact's exponent is %g: the "
                      "unit's power must be the exponent",
                      p, n);
            return false;
        }
        *K = v->num * f;
    } else {
        value x = eval_expr(c, v);
        if (!x.ok) return false;
        unit_dim want = dim_div(dim_of("N"), dim_pow(dim_of("m"), (int)n));
        if (!dim_is_none(x.dim) && (n != floor(n) || !dim_same(x.dim, want))) {
            char got[64];
            CHK_ERROR(c, v->loc,
                      "a Hertz constant is in N/m^%g (the exponent), not %s: write "
                      "'hertz_constant %g N/m^%g;' or a plain number in SI",
                      n, dim_format(x.dim, got, sizeof got), x.v, n);
            return false;
        }
        *K = x.v;
    }
    /* --set E.hertz_constant=K: a plain number in SI (N/m^n) */
    check_override *o = fs->owner ? override_find(c, fs->owner, "hertz_constant") : NULL;
    if (o && !o->si && !dim_is_none(o->dim)) {
        if (!o->reported && !c->quiet)
            diag_error(c->diag, diag_noloc(),
                       "--set %s: a Hertz constant is set as a plain number in SI (N/m^%g)",
                       o->name, n);
        o->reported = 1;
        return false;
    }
    if (o && !override_apply(c, o, dim_none(), K)) return false;
    return check_range(c, v->loc, "hertz_constant", *K, FLD_POSITIVE, "N/m^n");
}

/* The contact stiffness K of F = K pⁿ, from `contact F at P;` or
   `hertz_constant K;` (one of them; *given: the one given, or NULL).
   false if reported. */
static bool contact_stiffness(chk *c, fieldset *fs, double n, double *K, const ast_stmt **given)
{
    const ast_stmt *cp = field_stmt(fs, "contact"), *hc = field_stmt(fs, "hertz_constant");
    *given = cp ? cp : hc;
    if (cp && hc) {
        CHK_ERROR(c, hc->head_loc, "give either 'contact F at P;' or 'hertz_constant', not both");
        return false;
    }
    return cp ? contact_point(c, cp, n, K) : hc ? hertz_constant(c, fs, hc, n, K) : true;
}

/* Hertz contact of the rotor (radius R) inside the stator's bore (R + δ):
   K = 4/3 E* sqrt(R*), 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂,
   R* = R (R + δ) / δ (internal contact; Johnson, Contact Mechanics, §4.2). */
static int hertz_materials(chk *c, fieldset *fs, const double *p, double *K)
{
    const ast_stmt *me = field_stmt(fs, "moduli"), *po = field_stmt(fs, "poisson");
    if (!me && !po) return 0;
    double E[2], nu[2];
    for (int k = 0; k < 2; k++) {
        const ast_stmt *st = k ? po : me;
        const char *name = k ? "poisson" : "moduli", *unit = k ? NULL : "Pa";
        double *out = k ? nu : E;
        if (!st || !st->value || st->value->kind != AST_LIST || st->value->nitems != 2) {
            CHK_ERROR(
                c, (st ? st : fs->block)->head_loc,
                "a Hertz contact from materials needs 'moduli E_ROTOR, E_STATOR;' and "
                "'poisson NU_ROTOR, NU_STATOR;' (two values each; '%s' is missing or not a pair)",
                name);
            return -1;
        }
        for (int i = 0; i < 2; i++)
            if (!eval_as(c, st->value->items[i], unit, name, &out[i]) ||
                !check_range(c, st->value->items[i]->loc, name, out[i],
                             k ? FLD_NONNEG : FLD_POSITIVE, unit))
                return -1;
        if (k && (nu[0] >= 0.5 || nu[1] >= 0.5)) {
            CHK_ERROR(c, st->value->loc, "Poisson's ratios must be below 0.5");
            return -1;
        }
    }
    const double R = p[RUB_RADIUS], delta = p[RUB_CLEARANCE];
    if (!(R > 0)) {
        CHK_ERROR(c, me->head_loc, "a Hertz contact from materials needs the rotor's 'radius'");
        return -1;
    }
    double Es = 1 / ((1 - nu[0] * nu[0]) / E[0] + (1 - nu[1] * nu[1]) / E[1]);
    double Rs = R * (R + delta) / delta;
    *K = 4.0 / 3.0 * Es * sqrt(Rs);
    return 1;
}

/* The contact law of a rub and its fields (docs/language.md, rub). */
static bool rub_law(chk *c, fieldset *fs, const law_kind *k, double *p)
{
    static const char *const law_fields[] = {
        "stiffness",   "damping", "contact", "hertz_constant", "exponent",
        "dissipation", "moduli",  "poisson", "max_damping",    "damping_depth"};
    int before = c->diag->nerrors;
    law_field(fs, k, RUB_LAW, 0, p);
    if (c->diag->nerrors > before) { /* an unknown law: its fields mean nothing yet */
        for (size_t i = 0; i < sizeof law_fields / sizeof law_fields[0]; i++)
            field_known(fs, law_fields[i]);
        return false;
    }
    const char *name = p[RUB_LAW] == RUB_HERTZ ? "hertz" : "impact";
    if (p[RUB_LAW] == RUB_LINEAR) {
        bool ok = law_field(fs, k, RUB_STIFFNESS, LAW_REQUIRED, p);
        law_field(fs, k, RUB_DAMPING, 0, p);
        return ok;
    }
    bool ok = law_field(fs, k, RUB_EXPONENT, 0, p), have = false;
    const ast_stmt *st = field_stmt(fs, "stiffness");
    if (st) {
        CHK_ERROR(c, st->head_loc,
                  "with law %s the stiffness is in N/m^n: give it as 'contact F at P;' (the force "
                  "at a penetration), as 'hertz_constant K;'%s",
                  name, p[RUB_LAW] == RUB_HERTZ ? " or from 'moduli' and 'poisson'" : "");
        ok = false, have = true; /* reported: no "needs its stiffness" as well */
    }
    const ast_stmt *cp = NULL; /* a contact or a Hertz constant (a bad one is reported) */
    ok &= contact_stiffness(c, fs, p[RUB_EXPONENT], &p[RUB_STIFFNESS], &cp);
    have |= cp != NULL;
    if (p[RUB_LAW] == RUB_HERTZ) {
        double K;
        int hm = hertz_materials(c, fs, p, &K);
        if (hm > 0) {
            if (cp) {
                CHK_ERROR(c, cp->head_loc, "give either '%s' or 'moduli' and 'poisson', not both",
                          cp->head);
                return false;
            }
            if (p[RUB_EXPONENT] != 1.5) {
                CHK_ERROR(c, field_stmt(fs, "moduli")->head_loc,
                          "a Hertz stiffness from materials has the exponent 3/2, not %g",
                          p[RUB_EXPONENT]);
                return false;
            }
            p[RUB_STIFFNESS] = K, have = true;
        } else if (hm < 0) {
            return false;
        }
        law_field(fs, k, RUB_DISSIPATION, 0, p);
    } else {
        /* the impact law calls its damping the largest one, reached at the depth */
        ok &= field_number(fs, "max_damping", k->params[RUB_DAMPING].unit,
                           FLD_REQUIRED | FLD_NONNEG, &p[RUB_DAMPING]);
        ok &= law_field(fs, k, RUB_DEPTH, 0, p);
    }
    if (ok && !have) {
        CHK_ERROR(c, fs->block->head_loc,
                  "rub with law %s needs its stiffness: 'contact F at P;', 'hertz_constant K;'%s",
                  name, p[RUB_LAW] == RUB_HERTZ ? " or 'moduli' and 'poisson'" : "");
        return false;
    }
    return ok;
}

/* `sector FROM .. TO;` of a local stator segment (angles counter-clockwise from +x). */
static bool rub_sector(chk *c, fieldset *fs, double *p)
{
    const ast_stmt *st = field_stmt(fs, "sector");
    if (!st) return true;
    if (!st->value || st->value->kind != AST_RANGE) {
        CHK_ERROR(c, st->head_loc, "'sector' is a range of angles: 'sector 30 deg .. 120 deg;'");
        return false;
    }
    double v[2];
    if (!eval_as(c, st->value->a, "rad", "sector start", &v[0]) ||
        !eval_as(c, st->value->b, "rad", "sector end", &v[1]))
        return false;
    check_override *o = fs->owner ? override_find(c, fs->owner, "sector") : NULL;
    if (o && !override_apply2(c, o, OVR_RANGE, dim_of("rad"), v)) return false;
    double a = v[0], b = v[1];
    if (!(b > a) || b - a >= 2 * M_PI) {
        CHK_ERROR(c, st->value->loc,
                  "a sector runs counter-clockwise from its start to a larger end angle, less than "
                  "a full turn (the full ring: leave 'sector' out)%s",
                  o ? "; the sector is the one --set gave" : "");
        return false;
    }
    p[RUB_SECTOR_START] = a, p[RUB_SECTOR_SPAN] = b - a;
    return true;
}

void check_rub(chk *c, const ast_stmt *s)
{
    const law_kind *k = law_kind_of(LAW_RUB);
    m_element e;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = law_element_begin(c, s, LAW_RUB, &e, &where, &fs, what);
    double *p = e.p;
    ok &= law_field(&fs, k, RUB_CLEARANCE, 0, p);
    law_field(&fs, k, RUB_FRICTION, 0, p);
    law_field(&fs, k, RUB_FRICTION_VELOCITY, 0, p);
    bool has_radius = field_find(&fs, "radius") != NULL;
    law_field(&fs, k, RUB_RADIUS, 0, p);
    if (ok && !has_radius) p[RUB_RADIUS] = rotor_radius_at(c, &e.at, where);
    ok &= law_field(&fs, k, RUB_STATOR_X, 0, p);
    ok &= rub_law(c, &fs, k, p);
    ok &= rub_sector(c, &fs, p);
    ok &= law_port2(c, &fs, k, &e);
    fields_end(&fs);
    if (!ok) return;
    if (!(p[RUB_RADIUS] > 0) && p[RUB_FRICTION] > 0) {
        CHK_ERROR(c, s->head_loc,
                  "rub '%s' needs the rotor's 'radius' at the contact (for the surface speed of "
                  "friction)",
                  e.name);
        return;
    }
    add_element(c, &e);
}

/* A local race defect: `defect inner|outer; defect_depth D; defect_span L;
   [defect_angle A;] [defect_force F;]` (the span is the arc length on its race). */
static bool rolling_defect(chk *c, fieldset *fs, const law_kind *k, double *p)
{
    if (!field_find(fs, "defect")) {
        static const char *const others[] = {"defect_depth", "defect_span", "defect_angle",
                                             "defect_force", "defect_force_on"};
        for (int i = 0; i < 5; i++) {
            const ast_stmt *st = field_stmt(fs, others[i]);
            if (st) {
                CHK_ERROR(c, st->head_loc,
                          "'%s' describes a race defect: give 'defect inner;' or 'defect outer;'",
                          others[i]);
                return false;
            }
        }
        return true;
    }
    law_field(fs, k, ROLLING_DEFECT, 0, p);
    if (p[ROLLING_DEFECT] == 0) p[ROLLING_DEFECT] = ROLLING_INNER; /* a misspelt race, reported */
    double span = 0;
    bool ok = law_field(fs, k, ROLLING_DEFECT_DEPTH, 0, p);
    ok &= field_number(fs, "defect_span", "m", FLD_REQUIRED | FLD_POSITIVE, &span);
    law_field(fs, k, ROLLING_DEFECT_ANGLE, 0, p);
    law_field(fs, k, ROLLING_DEFECT_FORCE, 0, p);
    ok &= law_field(fs, k, ROLLING_IMPACT_ON, 0, p);
    double r =
        p[ROLLING_DEFECT] == ROLLING_INNER ? p[ROLLING_INNER_RADIUS] : p[ROLLING_OUTER_RADIUS];
    if (ok && r > 0) p[ROLLING_DEFECT_HALF_ANGLE] = 0.5 * span / r;
    return ok;
}

/* `rolling NAME at PLACE { … }`: a rolling-element bearing to ground, or
   between two rotors, with Hertz contact and varying compliance
   (runtime/laws/rolling.h). */
void check_rolling(chk *c, const ast_stmt *s)
{
    const law_kind *k = law_kind_of(LAW_ROLLING);
    m_element e;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = law_element_begin(c, s, LAW_ROLLING, &e, &where, &fs, what);
    double *p = e.p;
    ok &= law_fields(&fs, k, p);
    const ast_stmt *given = NULL;
    ok &= contact_stiffness(c, &fs, p[ROLLING_EXPONENT], &p[ROLLING_STIFFNESS], &given);
    if (!given) {
        CHK_ERROR(c, s->head_loc,
                  "rolling bearing '%s' needs its contact stiffness: 'contact F at P;' (an "
                  "element's force at a compression) or 'hertz_constant K;' (in N/m^n)",
                  e.name);
        ok = false;
    }
    ok &= rolling_defect(c, &fs, k, p);
    ok &= law_port2(c, &fs, k, &e);
    const ast_stmt *on = field_stmt(&fs, "defect_force_on");
    if (ok && on && !e.has_port2 && p[ROLLING_IMPACT_ON] != ROLLING_IMPACT_BOTH) {
        CHK_ERROR(c, on->head_loc,
                  "'defect_force_on' chooses between the rings of an inter-shaft bearing "
                  "('outer ROTOR.STATION;'); this bearing's outer ring is the ground");
        ok = false;
    }
    fields_end(&fs);
    if (ok && !(p[ROLLING_OUTER_RADIUS] > p[ROLLING_INNER_RADIUS])) {
        CHK_ERROR(c, s->head_loc,
                  "rolling bearing '%s': the outer race radius must exceed the inner's", e.name);
        ok = false;
    }
    if (ok) add_element(c, &e);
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

static void add_force(chk *c, const char *name, const m_force *f)
{
    model *m = c->m;
    m_force *grown = chk_realloc(c, m->forces, (size_t)m->nforces + 1, sizeof *grown);
    if (!grown) return;
    m->forces = grown;
    sym_find(c, name)->index = m->nforces;
    m->forces[m->nforces++] = *f;
}

/* Three values of a list field (`harmonics 1, 0.5, 0.333;`), or its default. */
static bool three_values(chk *c, fieldset *fs, const char *key, const char *unit, double out[3])
{
    const ast_stmt *st = field_stmt(fs, key);
    if (!st) return true;
    const ast_expr *v = st->value;
    if (!v || v->kind != AST_LIST || v->nitems != 3 || st->has_body) {
        CHK_ERROR(c, st->head_loc, "'%s' takes three values, one for each harmonic: '%s %s;'", key,
                  key, unit ? "0 deg, 30 deg, 60 deg" : "1, 0.5, 0.333");
        return false;
    }
    for (int i = 0; i < 3; i++)
        if (!eval_as(c, v->items[i], unit, key, &out[i])) return false;
    return true;
}

/* `force NAME at PLACE { blades Z; amplitude F0; ... }`: the aerodynamic
   excitation of a bladed stage, F₀ (1 + Σ a_k cos(k Z θ + φ_k)) along the
   rotor's angle θ (+ phase); synchronous-impact paper, eqs. (10)–(11). */
static bool blade_force(chk *c, fieldset *fs, m_force *f)
{
    bool ok = field_int(fs, "blades", 1, 10000, FLD_REQUIRED, &f->blades);
    f->harm[0] = 1, f->harm[1] = 0.5, f->harm[2] = 1.0 / 3;
    ok &= three_values(c, fs, "harmonics", NULL, f->harm);
    ok &= three_values(c, fs, "phases", "rad", f->harm_phase);
    const ast_stmt *ph = field_stmt(fs, "phase");
    if (ph && stmt_plain(c, ph)) ok &= eval_as(c, ph->value, "rad", "phase", &f->phase);
    static const char *const not_here[] = {"frequency", "direction", "rotating"};
    for (int i = 0; i < 3; i++) {
        const ast_stmt *st = field_stmt(fs, not_here[i]);
        if (st) {
            CHK_ERROR(c, st->head_loc,
                      "a blade force turns with its rotor at the blade-passing frequency: it has "
                      "no '%s'",
                      not_here[i]);
            ok = false;
        }
    }
    return ok;
}

/* `misalignment NAME at PLACE { angle A; direction B; inertia J; torque T; }`
   or `{ offset DX, DY; span L; … }`: a misaligned coupling or bearing line
   (misalignment paper, sec. 2.1; docs/physics.md §9d). */
void check_misalignment(chk *c, const ast_stmt *s)
{
    const char *name = s->value->path[0];
    m_force f;
    memset(&f, 0, sizeof f);
    f.name = name;
    f.loc = s->value->loc;
    f.misalign = 1;
    const ast_expr *where;
    char what[128];
    fieldset fs;
    bool ok = element_begin(c, s, "misalignment", "misalignment", &f.at, &where, &fs, what);
    const ast_stmt *off = field_stmt(&fs, "offset"), *ang = field_stmt(&fs, "angle");
    if (off && ang) {
        CHK_ERROR(c, off->head_loc,
                  "give the misalignment as 'angle' (and 'direction') or as "
                  "'offset DX, DY;' with 'span L;', not both");
        field_known(&fs, "span");
        ok = false;
    } else if (off) {
        double d[2], L = 0;
        ok &= field_pair(&fs, "offset", "m", d);
        ok &= field_number(&fs, "span", "m", FLD_REQUIRED | FLD_POSITIVE, &L);
        if (ok) f.mis[0] = atan(hypot(d[0], d[1]) / L), f.mis[1] = atan2(d[0], d[1]);
    } else {
        ok &= field_number(&fs, "angle", "rad", FLD_REQUIRED | FLD_NONNEG, &f.mis[0]);
        field_number(&fs, "direction", "rad", 0, &f.mis[1]);
    }
    if (ok && !(f.mis[0] < M_PI / 4)) {
        CHK_ERROR(c, (ang ? ang : off)->value->loc,
                  "a misalignment angle is small (below 45 deg), not %g deg",
                  f.mis[0] * 180 / M_PI);
        ok = false;
    }
    ok &= field_number(&fs, "inertia", "kg*m^2", FLD_REQUIRED | FLD_NONNEG, &f.mis[2]);
    field_number(&fs, "torque", "N*m", 0, &f.mis[3]);
    fields_end(&fs);
    if (!ok) return;
    add_force(c, name, &f);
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
    char what[128];
    fieldset fs;
    bool ok = element_begin(c, s, "force", "force", &f.at, &where, &fs, what);
    if (!field_stmt(&fs, "amplitude") && (field_stmt(&fs, "axial") || field_stmt(&fs, "torque"))) {
        ok &= check_steady_force(c, &fs, &f);
        fields_end(&fs);
        if (ok) add_force(c, name, &f);
        return;
    }
    ok &= field_number(&fs, "amplitude", "N", FLD_REQUIRED | FLD_NONNEG, &f.amplitude);
    if (field_stmt(&fs, "blades")) {
        ok &= blade_force(c, &fs, &f);
        fields_end(&fs);
        if (!ok) return;
        add_force(c, name, &f);
        return;
    }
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
    add_force(c, name, &f);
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
