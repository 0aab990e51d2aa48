/*
 * nlel.c — the element table and the mapping of ports to global DOFs.
 */
#include "runtime/nlel.h"

#include "runtime/base/invariant.h"
#include "runtime/laws/rolling.h"

#include "runtime/numerics/newmark_core.h"
#include "runtime/numerics/nl_port.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* DOFs of one port and the map of its coordinates (nl_coords): the
   station's x_s = x + a θy, y_s = y − a θx, then θz, or θx, θy, or θx, θy,
   θz, z. */
static void port_dofs(const ir_model *ir, ir_point p, nl_inst *e, int port)
{
    const int *d = ir->nodes[p.node].dof;
    int nc = e->kind->coords, row0 = nc * port;
    int local[6] = {d[IR_UX], d[IR_UY], d[IR_RX], d[IR_RY], d[IR_RZ], d[IR_UZ]};
    /* row of each coordinate in the local DOFs x, y, θx, θy, θz, z */
    double row[6][6] = {{1, 0, 0, p.offset, 0, 0}, {0, 1, -p.offset, 0, 0, 0}};
    if (nc == LAW_XYT) row[2][4] = 1;
    if (nc == LAW_BEND) row[2][2] = row[3][3] = 1;
    if (nc == LAW_ALL)
        for (int c = 2; c < 6; c++) row[c][c] = 1;
    for (int j = 0; j < 6; j++) {
        if (local[j] < 0) continue; /* held or absent DOF: does not move */
        int used = 0;
        for (int r = 0; r < nc; r++) used |= row[r][j] != 0.0;
        if (!used) continue;
        WHIRL_ASSERT(e->ndof < NL_MAX_ELDOF, "an element touches at most NL_MAX_ELDOF DOFs");
        int slot = e->ndof++;
        e->dof[slot] = local[j];
        for (int r = 0; r < nc; r++) e->T[(row0 + r) * NL_MAX_ELDOF + slot] = row[r][j];
    }
}

/* The shapes most elements have (nd DOFs, m coordinates: a station of a
   rigid rotor 4, 2; two of them 8, 4; nodes without tilt 2, 2 and 4, 4). */
#define NL_SHAPES(X)                X(4, 2, 2, 1) X(8, 4, 2, 1) X(2, 2, 1, 1) X(4, 4, 1, 1) X(4, 4, 2, 2)
#define NL_SHAPE_KEY(ND, M, KG, KS) ((((ND)*16 + (M)) * 16 + (KG)) * 16 + (KS))

/* The nonzero entries of nl lines of T of len entries each, entry i of
   line l at T[l * ls + i * is]: their indices into idx and values into
   coef (line l's from l * cap on); the most a line has. */
static int line_terms(const double *T, int nl, int len, int ls, int is, int cap, unsigned char *idx,
                      double *coef)
{
    int most = 0;
    for (int l = 0; l < nl; l++) {
        int k = 0;
        for (int i = 0; i < len; i++) {
            double t = T[l * ls + i * is];
            if (t == 0.0) continue;
            idx[l * cap + k] = (unsigned char)i;
            coef[l * cap + k++] = t;
        }
        most = k > most ? k : most;
    }
    return most;
}

/* T's nonzero entries by row and by column (nl_inst.kg ... scoef) in
   T's order, padded to kg (ks) with terms 0 · x_0 (0 · f_0): a term ±0
   leaves the sums unchanged for finite x (port_gather), as the dense
   products' zeros do. */
static void port_terms(nl_inst *e)
{
    memset(e->gcol, 0, sizeof e->gcol), memset(e->srow, 0, sizeof e->srow);
    memset(e->gcoef, 0, sizeof e->gcoef), memset(e->scoef, 0, sizeof e->scoef);
    e->kg = line_terms(e->T, e->m, e->ndof, NL_MAX_ELDOF, 1, NL_MAX_ELDOF, e->gcol, e->gcoef);
    e->ks = line_terms(e->T, e->ndof, e->m, 1, NL_MAX_ELDOF, NL_MAX_COORD, e->srow, e->scoef);
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

/* The cage geometry of each rolling bearing (rolling_cage_make), made
   once here rather than at every call of its law: the element's ctx. */
static int cage_geometry(nl_set *set, char *err, size_t errsize)
{
    int nr = 0;
    for (int i = 0; i < set->count; i++)
        nr += !set->el[i].ctx &&
              (set->el[i].kind->id == LAW_ROLLING || set->el[i].kind->id == LAW_ROLLING_PAIR);
    if (nr == 0) return 0;
    set->cage = malloc((size_t)nr * sizeof *set->cage);
    if (!set->cage) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    for (int i = 0, k = 0; i < set->count; i++) {
        nl_inst *e = &set->el[i];
        if (e->ctx || (e->kind->id != LAW_ROLLING && e->kind->id != LAW_ROLLING_PAIR)) continue;
        rolling_cage_make((int)e->param[ROLLING_ELEMENTS], &set->cage[k]);
        e->ctx = &set->cage[k++];
    }
    return 0;
}

int nl_build(const ir_model *ir, nl_set *set, char *err, size_t errsize)
{
    memset(set, 0, sizeof *set);
    int count = ir->nnl + ir->next;
    if (count == 0) return 0;
    set->el = calloc((size_t)count, sizeof *set->el);
    set->S = malloc((size_t)count * NL_MAX_ELDOF * sizeof *set->S);
    if (!set->el || !set->S) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    int nall = 0;
    for (int i = 0; i < count; i++) {
        nl_inst *e = &set->el[i];
        const ir_extern *x = i < ir->nnl ? NULL : &ir->ext[i - ir->nnl];
        e->el = x ? &x->el : &ir->nl[i];
        memcpy(e->param, e->el->param, sizeof e->param);
        e->on = 1;
        e->kind = x ? x->kind : law_kind_of(e->el->kind);
        e->ctx = x ? x->ctx : NULL;
        e->rotor = e->el->at.rotor;
        e->rotor2 = e->kind && law_ports(e->kind) == 2 ? e->el->at2.rotor : e->rotor;
        if (!e->kind) {
            snprintf(err, errsize, "internal error: no kernel for element '%s'", e->el->name);
            return -1;
        }
        set->inertia |= e->kind->inertia;
        port_dofs(ir, e->el->at, e, 0);
        if (law_ports(e->kind) == 2) port_dofs(ir, e->el->at2, e, 1);
        e->m = e->kind->coords * law_ports(e->kind);
        port_terms(e);
        e->shape = NL_SHAPE_KEY(e->ndof, e->m, e->kg, e->ks);
        for (int j = 0; j < e->ndof; j++) set->S[nall++] = e->dof[j];
    }
    set->count = count;
    if (cage_geometry(set, err, errsize)) return -1;
    qsort(set->S, (size_t)nall, sizeof *set->S, cmp_int);
    int w = 0;
    for (int i = 0; i < nall; i++)
        if (w == 0 || set->S[i] != set->S[w - 1]) set->S[w++] = set->S[i];
    set->ns = w;
    for (int i = 0; i < set->count; i++) {
        nl_inst *e = &set->el[i];
        for (int j = 0; j < e->ndof; j++) {
            int *hit = bsearch(&e->dof[j], set->S, (size_t)set->ns, sizeof *set->S, cmp_int);
            WHIRL_ASSERT(hit, "every DOF of an element is in S, the union of them all");
            e->s[j] = (int)(hit - set->S);
        }
    }
    return 0;
}

void nl_free(nl_set *set)
{
    free(set->el);
    free(set->S);
    free(set->cage);
    memset(set, 0, sizeof *set);
}

_Static_assert((int)NL_PORT_MAXDOF == (int)NL_MAX_ELDOF, "T's row stride");
_Static_assert((int)NL_NOT_FINITE == (int)NMK_NOT_FINITE && (int)NL_BEYOND == (int)NMK_BEYOND,
               "the Newmark core reads nl_eval's codes");

#if defined(__GNUC__)
#define NL_EVAL_INLINE static inline __attribute__((always_inline))
#else
#define NL_EVAL_INLINE static inline
#endif

/* Port motion pq = T q, pv = T v from T's kg terms a row (port_terms):
   nl_port_gather1's sums in its order without most of its terms 0 · x_j =
   ±0, which leave a sum started at +0 unchanged (it is never −0), so the
   same values for finite q, v, as a generated solver's gathers. */
NL_EVAL_INLINE void port_gather(const nl_inst *e, int m, int kg, const double *q, const double *v,
                                double *pq, double *pv)
{
    NL_PORT_UNROLL
    for (int r = 0; r < m; r++) {
        double aq = 0.0, av = 0.0;
        NL_PORT_UNROLL
        for (int k = 0; k < kg; k++) {
            const int d = e->dof[e->gcol[r * NL_MAX_ELDOF + k]];
            const double c = e->gcoef[r * NL_MAX_ELDOF + k];
            aq += c * q[d];
            av += c * v[d];
        }
        pq[r] = aq, pv[r] = av;
    }
}

/* fS += Tᵀ f from T's ks terms a column: nl_port_scatter_force's sums, as
   port_gather.  With one term, fS_j + t f_r without the sum's 0 + first:
   the two differ only where t f_r = −0 and fS_j = −0, and fS, zeroed
   (+0) by nl_eval and then only added to, is a sum started at +0. */
NL_EVAL_INLINE void port_scatter(const nl_inst *e, int nd, int ks, const double *f, double *fS)
{
    NL_PORT_UNROLL
    for (int j = 0; j < nd; j++) {
        if (ks == 1) {
            fS[e->s[j]] += e->scoef[j * NL_MAX_COORD] * f[e->srow[j * NL_MAX_COORD]];
            continue;
        }
        double acc = 0.0;
        NL_PORT_UNROLL
        for (int k = 0; k < ks; k++)
            acc += e->scoef[j * NL_MAX_COORD + k] * f[e->srow[j * NL_MAX_COORD + k]];
        fS[e->s[j]] += acc;
    }
}

/* Element i (e) of nd DOFs and m port coordinates: port motion from global
   q, v (a); force and Jacobians back onto S; outputs into oe if not NULL.
   1 or 0 (in contact or not), NL_NOT_FINITE or NL_BEYOND.  Inlined into
   eval_all's loop once for each shape of NL_SHAPES with nd, m, kg, ks
   constants, so that the loops unroll as in a generated solver; any other
   shape takes the general copy (kg = ks = 0: T's dense products). */
NL_EVAL_INLINE int eval_one(const nl_set *set, const nl_inst *e, int i, int nd, int m, int kg,
                            int ks, double t, const double *q, const double *v, const double *a,
                            const nl_rotors *rot, double *fS, double *Jq, double *Jv, double *Ja,
                            double *oe)
{
    enum { MC = NL_MAX_COORD };
    const int inertia = e->kind->inertia;
    double pq[MC], pv[MC], pa[MC] = {0};
    if (kg > 0)
        port_gather(e, m, kg, q, v, pq, pv);
    else
        nl_port_gather(e->T, e->dof, nd, m, q, v, pq, pv);
    if (inertia && a) nl_port_gather1(e->T, e->dof, nd, m, a, pa);
    const law_motion mo = {.q = pq,
                           .v = pv,
                           .a = pa,
                           .omega = rot->w[e->rotor],
                           .alpha = rot->alpha[e->rotor],
                           .theta = rot->theta_el ? rot->theta_el[2 * i] : rot->theta[e->rotor],
                           .theta2 =
                               rot->theta_el ? rot->theta_el[2 * i + 1] : rot->theta[e->rotor2],
                           .t = t,
                           .ctx = e->ctx,
                           .jacobian = Jq != NULL};
    double f[MC], dq[MC * MC], dv[MC * MC], da[MC * MC];
    double o[NL_MAX_OUT];
    if (inertia) memset(da, 0, sizeof da); /* read only for a kind with inertia */
    int k = e->kind->kernel(e->param, &mo, f, dq, dv, inertia ? da : NULL, o);
    for (int r = 0; r < m; r++)
        if (!isfinite(f[r])) return NL_NOT_FINITE;
    int contact = k == LAW_BEYOND ? 1 : k;
    if (oe) memcpy(oe, o, (size_t)e->kind->nout * sizeof *o);
    if (ks > 0)
        port_scatter(e, nd, ks, f, fS);
    else
        nl_port_scatter_force(e->T, e->s, nd, m, f, fS);
    if (Jq && contact) nl_port_scatter_jacobian(e->T, e->s, nd, m, set->ns, dq, dv, Jq, Jv);
    if (Ja && contact && inertia) nl_port_scatter_one(e->T, e->s, nd, m, set->ns, da, Ja);
    return k == LAW_BEYOND ? NL_BEYOND : contact;
}

enum { FORCE_NOT_FINITE = -3 }; /* force_one's: a kernel returns 1, 0 or LAW_BEYOND */

/* The work arrays of an element's evaluation, one set for all shapes. */
typedef struct nl_work {
    double pq[NL_MAX_COORD], pv[NL_MAX_COORD], f[NL_MAX_COORD], o[NL_MAX_OUT];
    double dq[NL_MAX_COORD * NL_MAX_COORD], dv[NL_MAX_COORD * NL_MAX_COORD],
        da[NL_MAX_COORD * NL_MAX_COORD];
} nl_work;

/* The accelerations of the ports when the caller gives none (a = NULL). */
static const double no_accel[NL_MAX_COORD];

/* Element e's force alone (no Jacobians, no accelerations: an explicit
   method's evaluation) at the motion mo (its rotors' speeds and angles
   set): eval_one's arithmetic with less to carry.  The kernel's value, or
   FORCE_NOT_FINITE. */
NL_EVAL_INLINE int force_one(const nl_inst *e, int nd, int m, int kg, int ks, law_motion *mo,
                             const double *q, const double *v, double *fS, double *oe, nl_work *w)
{
    if (kg > 0)
        port_gather(e, m, kg, q, v, w->pq, w->pv);
    else
        nl_port_gather(e->T, e->dof, nd, m, q, v, w->pq, w->pv);
    const law_kind *kind = e->kind;
    if (kind->inertia) memset(w->da, 0, sizeof w->da);
    int k = kind->kernel(e->param, mo, w->f, w->dq, w->dv, kind->inertia ? w->da : NULL, w->o);
    for (int r = 0; r < m; r++)
        if (!isfinite(w->f[r])) return FORCE_NOT_FINITE;
    if (oe)
        for (int r = 0; r < kind->nout; r++) oe[r] = w->o[r];
    if (ks > 0)
        port_scatter(e, nd, ks, w->f, fS);
    else
        nl_port_scatter_force(e->T, e->s, nd, m, w->f, fS);
    return k;
}

#if defined(__GNUC__)
#define NL_EVAL_NOINLINE __attribute__((noinline))
#else
#define NL_EVAL_NOINLINE
#endif

/* Is e disabled by an event (no force, and its outputs oe zeroed)? */
static inline int element_off(const nl_inst *e, double *oe)
{
    if (e->on != 0.0) return 0;
    if (oe) memset(oe, 0, NL_MAX_OUT * sizeof *oe);
    return 1;
}

/* nl_eval without Jacobians and accelerations (out of line: nl_eval's
   set-up for the other case is not paid here). */
NL_EVAL_NOINLINE static int eval_forces(const nl_set *set, double t, const double *q,
                                        const double *v, const nl_rotors *rot, double *fS,
                                        double *out, int *bad)
{
    int contacts = 0, beyond = -1;
    memset(fS, 0, (size_t)set->ns * sizeof *fS);
    nl_work w;
    law_motion mo = {.q = w.pq, .v = w.pv, .a = no_accel, .t = t, .jacobian = 0};
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        double *oe = out ? out + (size_t)i * NL_MAX_OUT : NULL;
        if (element_off(e, oe)) continue;
        mo.omega = rot->w[e->rotor], mo.alpha = rot->alpha[e->rotor];
        mo.theta = rot->theta_el ? rot->theta_el[2 * i] : rot->theta[e->rotor];
        mo.theta2 = rot->theta_el ? rot->theta_el[2 * i + 1] : rot->theta[e->rotor2];
        mo.ctx = e->ctx;
        int k;
        switch (e->shape) {
#define NL_FORCE_SHAPE(ND, M, KG, KS)                                                              \
    case NL_SHAPE_KEY(ND, M, KG, KS): k = force_one(e, ND, M, KG, KS, &mo, q, v, fS, oe, &w); break;
            NL_SHAPES(NL_FORCE_SHAPE)
#undef NL_FORCE_SHAPE
        default: k = force_one(e, e->ndof, e->m, 0, 0, &mo, q, v, fS, oe, &w);
        }
        if (k == FORCE_NOT_FINITE) {
            if (bad) *bad = i;
            return NL_NOT_FINITE;
        }
        if (k == LAW_BEYOND && beyond < 0) beyond = i;
        contacts += k == LAW_BEYOND ? 1 : k;
    }
    if (beyond >= 0) {
        if (bad) *bad = beyond;
        return NL_BEYOND;
    }
    return contacts;
}

/* nl_eval with Jacobians or accelerations. */
NL_EVAL_NOINLINE static int eval_all(const nl_set *set, double t, const double *q, const double *v,
                                     const double *a, const nl_rotors *rot, double *fS, double *Jq,
                                     double *Jv, double *Ja, double *out, int *bad)
{
    int ns = set->ns, contacts = 0, beyond = -1;
    size_t nn = (size_t)ns * ns;
    memset(fS, 0, (size_t)ns * sizeof *fS);
    if (Jq) memset(Jq, 0, nn * sizeof *Jq);
    if (Jv) memset(Jv, 0, nn * sizeof *Jv);
    if (Ja) memset(Ja, 0, nn * sizeof *Ja);
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        double *oe = out ? out + (size_t)i * NL_MAX_OUT : NULL;
        if (element_off(e, oe)) continue;
        int c;
        switch (e->shape) {
#define NL_EVAL_SHAPE(ND, M, KG, KS)                                                               \
    case NL_SHAPE_KEY(ND, M, KG, KS):                                                              \
        c = eval_one(set, e, i, ND, M, KG, KS, t, q, v, a, rot, fS, Jq, Jv, Ja, oe);               \
        break;
            NL_SHAPES(NL_EVAL_SHAPE)
#undef NL_EVAL_SHAPE
        default: /* T's dense products */
            c = eval_one(set, e, i, e->ndof, e->m, 0, 0, t, q, v, a, rot, fS, Jq, Jv, Ja, oe);
        }
        if (c == NL_NOT_FINITE) {
            if (bad) *bad = i;
            return NL_NOT_FINITE;
        }
        if (c == NL_BEYOND) {
            if (beyond < 0) beyond = i;
            c = 1;
        }
        contacts += c;
    }
    if (beyond >= 0) {
        if (bad) *bad = beyond;
        return NL_BEYOND;
    }
    return contacts;
}

int nl_eval(const nl_set *set, double t, const double *q, const double *v, const double *a,
            const nl_rotors *rot, double *fS, double *Jq, double *Jv, double *Ja, double *out,
            int *bad)
{
    if (!a && !Jq && !Jv && !Ja) return eval_forces(set, t, q, v, rot, fS, out, bad);
    return eval_all(set, t, q, v, a, rot, fS, Jq, Jv, Ja, out, bad);
}

void nl_add_stiffness_diagonal(const nl_set *set, double *kdiag)
{
    for (int e = 0; e < set->count; e++) {
        const nl_inst *el = &set->el[e];
        int ip = law_param_of(el->kind->stiffness);
        if (ip < 0) continue;
        double k = el->el->param[ip];
        for (int j = 0; j < el->ndof; j++) {
            double s = 0;
            for (int port = 0; port < law_ports(el->kind); port++) /* the contact acts on x, y */
                for (int r = port * el->kind->coords, c = 0; c < 2; c++, r++) {
                    double t = el->T[r * NL_MAX_ELDOF + j];
                    s += t * t;
                }
            kdiag[el->dof[j]] += k * s;
        }
    }
}
