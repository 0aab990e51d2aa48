/*
 * statics_nl.c — the static equilibrium with the nonlinear elements
 * (statics.h, docs/physics.md §14): damped Newton on
 *
 *     R(q) = K q − f − P f_nl(q) = 0,   J = K − P (∂f_nl/∂q) Pᵀ
 *
 * at the rotors' design speeds, at rest otherwise (v = 0, t = 0: a rolling
 * bearing's cage at its `cage_angle`).  A rotor that only nonlinear
 * elements hold has a singular K and, inside a clearance, a singular J:
 * the step solves (J + μ s I) Δ = −R (s the largest entry of K or of the
 * elements' stiffness), its translation is cut to the elements' length
 * scale (a clearance), a step that raises the residual is refused and μ
 * grows tenfold, one that does not is taken and μ shrinks tenfold, to 0:
 * Newton's own quadratic convergence at the end.  The iteration is
 * runtime/drive/static_newton.c (one code for both back ends); here are
 * the interpreter's elements, factorisations and messages, and the
 * transient's start from the equilibrium (sta_start).
 */
#include "runtime/statics_nl.h"

#include "runtime/drive/static_newton.h"
#include "runtime/numerics/nl_port.h"

#include "runtime/la_guard.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sta_static_elements(const nl_set *all, nl_set *sub)
{
    *sub = *all;
    sub->count = 0;
    sub->el = malloc((size_t)(all->count + 1) * sizeof *sub->el);
    if (!sub->el) return -1;
    for (int i = 0; i < all->count; i++)
        if (all->el[i].el->kind != LAW_UNBALANCE) sub->el[sub->count++] = all->el[i];
    return 0;
}

/* The elements seen by the Newton (static_newton.h): nl_eval at v = 0,
   t = 0, the rotors at speeds w, α = θ = 0. */
typedef struct nl_eval_ctx {
    const nl_set *set;
    nl_rotors rot;
    double *zero, *Jv; /* zeros for v, α, θ; the kernels' ∂f/∂v, not used */
} nl_eval_ctx;

static int eval_elements(void *ctx, const double *q, double *fS, double *Jq, int *bad)
{
    nl_eval_ctx *c = ctx;
    int n = nl_eval(c->set, 0.0, q, c->zero, NULL, &c->rot, fS, Jq, c->Jv, NULL, NULL, bad);
    return n == NL_NOT_FINITE ? -1 : 0;
}

static int factor_band(void *ctx, double *a, int *ipiv)
{
    const ts_system *s = ctx;
    band_mat m = {.n = s->n, .k = s->k, .ld = s->K->ld, .a = a};
    return band_lu(&m, ipiv);
}

static int dense_factor(int n, double *a, int *ipiv)
{
    return LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, (lapack_int *)ipiv) == 0 ? 0 : -1;
}

static void dense_solve(int n, const double *lu, const int *ipiv, double *x)
{
    LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, 1, lu, n, (const lapack_int *)ipiv, x, n);
}

/* The elements' length scale (their smallest positive clearance), the
   largest step's translation; 0 (the core's 1 mm) if none has one. */
static double length_scale(const nl_set *set)
{
    double h = 0;
    for (int i = 0; i < set->count; i++) {
        int p = law_param_of(set->el[i].kind->length);
        double v = p >= 0 ? set->el[i].el->param[p] : 0;
        if (v > 0 && (h == 0 || v < h)) h = v;
    }
    return h;
}

/* The problem's own data: the translation flags and the elements'
   evaluation at speeds w (nrotors). */
typedef struct nl_problem {
    sn_problem p;
    nl_eval_ctx ec;
    unsigned char *lateral;
} nl_problem;

static void problem_free(nl_problem *np)
{
    free(np->lateral), free(np->ec.zero), free(np->ec.Jv);
}

/* The problem K q − f − P f_nl(q) over set (its ns DOFs) with the system
   s's band and holds; 0, or −1 out of memory. */
static int problem_init(nl_problem *np, const ts_system *s, const nl_set *set, const double *K,
                        const double *f, const double *w)
{
    const ir_model *ir = s->ir;
    memset(np, 0, sizeof *np);
    size_t n = (size_t)s->n + 1, ns = (size_t)set->ns + 1;
    np->lateral = calloc(n, 1);
    np->ec.zero = calloc(n + (size_t)ir->nrotors, sizeof *np->ec.zero);
    np->ec.Jv = calloc(ns * ns, sizeof *np->ec.Jv);
    double *kd = calloc(n, sizeof *kd);
    if (!np->lateral || !np->ec.zero || !np->ec.Jv || !kd) return free(kd), problem_free(np), -1;
    for (int k = 0; k < ir->nnodes; k++)
        for (int l = 0; l < 2; l++)
            if (ir->nodes[k].dof[l] >= 0) np->lateral[ir->nodes[k].dof[l]] = 1;
    nl_add_stiffness_diagonal(set, kd);
    double top = 0;
    for (int i = 0; i < s->n; i++) top = fmax(top, kd[i]);
    free(kd);
    np->ec.set = set;
    np->ec.rot = (nl_rotors){w, np->ec.zero, np->ec.zero, NULL};
    np->p = (sn_problem){.n = s->n,
                         .k = s->k,
                         .ld = s->K->ld,
                         .ns = set->ns,
                         .K = K,
                         .f = f,
                         .hold = s->hold,
                         .nhold = s->nhold,
                         .S = set->S,
                         .lateral = np->lateral,
                         .length = length_scale(set),
                         .kscale = top,
                         .eval = eval_elements,
                         .eval_ctx = &np->ec,
                         .factor = factor_band,
                         .factor_ctx = (void *)s,
                         .dense_max = SN_DENSE_MAX};
    return 0;
}

/* The iteration's message; the element's name for SN_NOT_FINITE. */
static void newton_message(int code, const sn_info *info, const nl_set *set, int n, char *err,
                           size_t errsize)
{
    if (code == SN_DENSE_TOO_LARGE)
        snprintf(err, errsize,
                 "a nonlinear element couples DOFs outside K's band and the model has %d DOFs, too "
                 "many for the dense tangent that then takes it: leave the nonlinear elements out "
                 "with 'nonlinear exclude;'",
                 n);
    else if (code == SN_NOT_FINITE)
        snprintf(err, errsize,
                 "a nonlinear element's force is not finite at an iterate of the static "
                 "equilibrium (element '%s')",
                 info->bad >= 0 ? set->el[info->bad].el->name : "?");
    else if (code == SN_NO_EQUILIBRIUM)
        snprintf(err, errsize,
                 "Newton's method found no static equilibrium with the nonlinear elements in %d "
                 "iterations (residual %.3g N of a load of %.3g N): nothing may hold the rotor (a "
                 "journal bearing carries no load at rest: give the rotor its speed), or leave "
                 "them out with 'nonlinear exclude;'",
                 SN_MAX_ITER, info->residual, info->load);
    else if (code == SN_NO_FACTOR)
        snprintf(err, errsize,
                 "the static equilibrium's tangent could not be factorised by LAPACK");
    else
        snprintf(err, errsize, "out of memory for the dense tangent of %d DOFs", n);
}

/* Each element's force on its rotor and tangent stiffness at q (port 1). */
static void element_states(const nl_set *set, const double *q, const nl_rotors *rot,
                           const double *zero, sta_element *out)
{
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        int m = e->kind->coords * law_ports(e->kind);
        double pq[NL_MAX_COORD] = {0}, pv[NL_MAX_COORD] = {0};
        nl_port_gather(e->T, e->dof, e->ndof, m, q, zero, pq, pv);
        law_motion mo = {.q = pq,
                         .v = pv,
                         .a = pv,
                         .omega = rot->w[e->rotor],
                         .theta = 0.0,
                         .theta2 = 0.0,
                         .t = 0.0,
                         .jacobian = 1};
        double f[NL_MAX_COORD], dq[NL_MAX_COORD * NL_MAX_COORD], dv[NL_MAX_COORD * NL_MAX_COORD],
            da[NL_MAX_COORD * NL_MAX_COORD], o[NL_MAX_OUT];
        int c = e->kind->kernel(e->el->param, &mo, f, dq, dv, e->kind->inertia ? da : NULL, o);
        sta_element *s = &out[i];
        s->el = e->el;
        s->contact = c != 0;
        s->f[0] = f[0], s->f[1] = f[1];
        s->k[0] = -dq[0], s->k[1] = -dq[1], s->k[2] = -dq[m], s->k[3] = -dq[m + 1];
    }
}

int sta_newton(const ir_model *ir, const ts_system *s, const nl_set *set, const double *f,
               double *q, int linear_ok, sta_newton_info *info, sta_element *els, char *err,
               size_t errsize)
{
    memset(info, 0, sizeof *info);
    double *w = calloc((size_t)ir->nrotors + 1, sizeof *w);
    nl_problem np;
    sn_work *wk = sn_work_create(s->n, s->k, set->ns);
    if (!w || !wk || problem_init(&np, s, set, s->K->a, f, w)) {
        free(w), sn_work_free(wk);
        snprintf(err, errsize, "out of memory for the static equilibrium of %d DOFs", s->n);
        return -1;
    }
    for (int r = 0; r < ir->nrotors; r++) w[r] = ir->rotors[r].speed;
    np.p.dense_factor = dense_factor, np.p.dense_solve = dense_solve; /* LAPACK's, for large n */
    sn_info si;
    int rc = sn_solve(&np.p, wk, q, linear_ok, &si);
    info->iterations = si.iterations, info->residual = si.residual;
    if (rc) newton_message(rc, &si, set, s->n, err, errsize);
    if (rc == 0) element_states(set, q, &np.ec.rot, np.ec.zero, els);
    problem_free(&np);
    sn_work_free(wk);
    free(w);
    return rc ? -1 : 0;
}

int sta_start(const ts_system *s, const double *K, const double *f, double *q, char *why,
              size_t whysize, int (*factor)(void *ctx, double *a, int *ipiv), void *factor_ctx)
{
    const ir_model *ir = s->ir;
    why[0] = 0;
    nl_set set;
    if (sta_static_elements(&s->nl, &set)) return -1;
    if (set.count == 0) return free(set.el), 1; /* nothing that could hold it */
    double *w = calloc((size_t)ir->nrotors + 1, sizeof *w), al[IR_MAX_ROTORS + 1],
           th[IR_MAX_ROTORS + 1];
    nl_problem np;
    sn_work *wk = sn_work_create(s->n, s->k, set.ns);
    int rc = -1;
    if (w && wk && ir->nrotors <= IR_MAX_ROTORS && problem_init(&np, s, &set, K, f, w) == 0) {
        ir_speeds_at(ir, 0.0, w, al, th); /* the speeds of t = 0; α = θ = 0 as in a static */
        if (factor) np.p.factor = factor, np.p.factor_ctx = factor_ctx;
        memset(q, 0, (size_t)s->n * sizeof *q);
        sn_info si;
        int code = sn_solve(&np.p, wk, q, 0, &si);
        if (code) {
            sn_start_reason(code, &si, s->n, si.bad >= 0 ? set.el[si.bad].el->name : NULL, why,
                            whysize);
            memset(q, 0, (size_t)s->n * sizeof *q);
        }
        rc = code ? 1 : 0;
        problem_free(&np);
    }
    sn_work_free(wk);
    free(w);
    free(set.el);
    return rc;
}
