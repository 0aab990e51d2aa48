/*
 * newmark.c — Newmark-β with condensed Newton iterations (see newmark.h).
 */
#include "newmark.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "LAPACK integers must be C ints");

nm_opts nm_defaults(double h)
{
    nm_opts o = {h, 0.25, 0.5, 1e-10, 1e-10, 30};
    return o;
}

static double *vec(size_t n)
{
    return calloc(n ? n : 1, sizeof(double));
}

static int alloc_work(nm_state *s)
{
    int n = s->sys->n, ns = s->sys->nl.ns, nr = s->sys->nrot;
    int ne = s->sys->nl.count;
    s->A = band_create(n, s->sys->k);
    s->D = band_create(n, s->sys->k);
    s->ipiv = malloc((size_t)(n ? n : 1) * sizeof *s->ipiv);
    s->piv_s = malloc((size_t)(ns ? ns : 1) * sizeof *s->piv_s);
    double **v[] = {&s->q,   &s->v,    &s->a, &s->b,  &s->qt, &s->vt,
                    &s->tmp, &s->fext, &s->p, &s->bf, &s->vk, &s->qk};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) *v[i] = vec((size_t)n);
    s->Z = vec((size_t)n * ns);
    double **w[] = {&s->W, &s->Jq, &s->Jv, &s->J};
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++) *w[i] = vec((size_t)ns * ns);
    s->fS = vec((size_t)ns);
    s->g = vec((size_t)ns);
    s->dS = vec((size_t)ns);
    s->qS = vec((size_t)ns);
    s->w = vec((size_t)nr);
    s->alpha = vec((size_t)nr);
    s->theta = vec((size_t)nr);
    s->wfact = vec((size_t)nr);
    s->out = vec((size_t)ne * NL_MAX_OUT);
    int ok = s->A && s->D && s->ipiv && s->piv_s && s->Z && s->W && s->Jq && s->Jv && s->J &&
             s->fS && s->g && s->dS && s->qS && s->w && s->alpha && s->theta && s->wfact && s->out;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) ok = ok && *v[i];
    return ok ? 0 : -1;
}

/* D = C + Σ w_r G_r; A = K + c1 D + c0 M, factorised; Z = A⁻¹ P_S, W = P_Sᵀ Z. */
static int factorise(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    double h = s->o.h, c0 = 1.0 / (s->o.beta * h * h), c1 = s->o.gamma / (s->o.beta * h);
    ts_damping(sys, s->w, s->D);
    const band_mat *mats[3] = {sys->K, s->D, sys->M};
    const double coef[3] = {1.0, c1, c0};
    band_combine(s->A, 3, coef, mats);
    int info = band_lu(s->A, s->ipiv);
    if (info != 0) {
        snprintf(err, errsize,
                 "the Newmark matrix is singular at t = %g s (DOF %d): a part of the model is free "
                 "to move without stiffness or mass",
                 s->t, info - 1);
        return -1;
    }
    int n = sys->n, ns = sys->nl.ns;
    memset(s->Z, 0, (size_t)n * ns * sizeof *s->Z);
    for (int j = 0; j < ns; j++) s->Z[(size_t)j * n + sys->nl.S[j]] = 1.0;
    if (ns) band_solve(s->A, s->ipiv, s->Z, ns);
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++) s->W[(size_t)j * ns + i] = s->Z[(size_t)j * n + sys->nl.S[i]];
    memcpy(s->wfact, s->w, (size_t)sys->nrot * sizeof *s->w);
    s->factored = 1;
    s->stats.factorisations++;
    return 0;
}

/* How far the speeds moved since the factorisation, as h·max|Ω − Ω_f|: the
   contraction factor of the drift iteration (nm_step) is about this. */
static double speed_drift(const nm_state *s)
{
    double d = 0;
    for (int r = 0; r < s->sys->nrot; r++) d = fmax(d, fabs(s->w[r] - s->wfact[r]));
    return d * s->o.h;
}

/* Refactorise when the drift iteration would converge slower than this. */
#define NM_MAX_DRIFT 1e-4
enum { NM_DRIFT_ITERATIONS = 12 };

/* Scatter the elements' forces on S into a full vector (added). */
static void add_nl(const ts_system *sys, const double *fS, double *f)
{
    for (int j = 0; j < sys->nl.ns; j++) f[sys->nl.S[j]] += fS[j];
}

static void element_message(const nm_state *s, int e, char *buf, size_t size)
{
    const ir_element *el = s->sys->nl.el[e].el;
    snprintf(buf, size, "element '%s' (line %d)", el->name, el->src.line);
}

/* Initial acceleration from M a = f − K q − D v (+ nonlinear forces). */
static int initial_acceleration(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    int n = sys->n, bad = -1;
    ts_external(sys, s->t, s->w, s->alpha, s->theta, s->fext);
    ts_damping(sys, s->w, s->D);
    ts_linear_force(sys, s->D, s->q, s->v, s->p);
    if (nl_eval(&sys->nl, s->q, s->v, s->w, s->fS, NULL, NULL, s->out, &bad) < 0) {
        char what[160];
        element_message(s, bad, what, sizeof what);
        snprintf(err, errsize, "%s gives a force that is not finite at t = %g s", what, s->t);
        return -1;
    }
    for (int i = 0; i < n; i++) s->a[i] = s->fext[i] - s->p[i];
    add_nl(sys, s->fS, s->a);
    if (sys->mass_singular) { /* massless DOFs: start from zero acceleration */
        memset(s->a, 0, (size_t)n * sizeof *s->a);
        return 0;
    }
    memcpy(s->A->a, sys->M->a, (size_t)s->A->ld * n * sizeof *s->A->a);
    if (band_lu(s->A, s->ipiv) != 0) {
        memset(s->a, 0, (size_t)n * sizeof *s->a);
        return 0;
    }
    band_solve(s->A, s->ipiv, s->a, 1);
    return 0;
}

int nm_init(nm_state *s, const ts_system *sys, const nm_opts *o, const double *q0, const double *v0,
            double t0, char *err, size_t errsize)
{
    memset(s, 0, sizeof *s);
    s->sys = sys;
    s->o = *o;
    s->t = s->t0 = t0;
    if (alloc_work(s)) {
        nm_free(s);
        snprintf(err, errsize, "out of memory for the Newmark integrator");
        return -1;
    }
    if (q0) memcpy(s->q, q0, (size_t)sys->n * sizeof *s->q);
    if (v0) memcpy(s->v, v0, (size_t)sys->n * sizeof *s->v);
    s->length_scale = 0;
    for (int e = 0; e < sys->nl.count; e++)
        s->length_scale = fmax(s->length_scale, sys->nl.el[e].el->param[0]);
    if (s->length_scale == 0) s->length_scale = 1e-6;
    ir_speeds_at(sys->ir, t0, s->w, s->alpha, s->theta);
    if (initial_acceleration(s, err, errsize)) {
        nm_free(s);
        return -1;
    }
    return 0;
}

/* b = f_ext + c0 M q̃ + D (c1 q̃ − ṽ) (in s->b), D at the factorisation. */
static void linear_predictor(nm_state *s)
{
    const ts_system *sys = s->sys;
    int n = sys->n;
    double h = s->o.h, be = s->o.beta, ga = s->o.gamma;
    double c0 = 1.0 / (be * h * h), c1 = ga / (be * h);
    for (int i = 0; i < n; i++) {
        s->qt[i] = s->q[i] + h * s->v[i] + h * h * (0.5 - be) * s->a[i];
        s->vt[i] = s->v[i] + (1.0 - ga) * h * s->a[i];
    }
    ts_external(sys, s->t + h, s->w, s->alpha, s->theta, s->b);
    band_matvec(sys->M, c0, s->qt, 1.0, s->b);
    for (int i = 0; i < n; i++) s->tmp[i] = c1 * s->qt[i] - s->vt[i];
    band_matvec(s->D, 1.0, s->tmp, 1.0, s->b);
}

static double inf_norm(const double *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = fmax(m, fabs(x[i]));
    return m;
}

/* Newton on q_S: g = q_S − y_S − W f_S(q_S, v_S).  q holds y with the S
   entries being iterated, v the matching velocities on S. */
static int newton(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    const nl_set *nl = &sys->nl;
    int n = sys->n, ns = nl->ns, bad = -1, it;
    double c1 = s->o.gamma / (s->o.beta * s->o.h), L = s->length_scale;
    double *q = s->p, *v = s->tmp; /* full-size scratch; only S entries are read */
    memcpy(q, s->b, (size_t)n * sizeof *q);
    /* predictor: last step's forces */
    for (int i = 0; i < ns; i++) {
        double acc = s->b[nl->S[i]];
        for (int j = 0; j < ns; j++) acc += s->W[(size_t)j * ns + i] * s->fS[j];
        s->qS[i] = acc;
    }
    double dnorm = INFINITY;
    for (it = 0; it <= s->o.max_iter; it++) {
        for (int i = 0; i < ns; i++) {
            int d = nl->S[i];
            q[d] = s->qS[i];
            v[d] = s->vt[d] + c1 * (s->qS[i] - s->qt[d]);
        }
        int contacts = nl_eval(nl, q, v, s->w, s->fS, s->Jq, s->Jv, s->out, &bad);
        if (contacts < 0) {
            char what[160];
            element_message(s, bad, what, sizeof what);
            snprintf(err, errsize, "%s gives a force that is not finite at t = %.9g s", what,
                     s->t + s->o.h);
            return -1;
        }
        for (int i = 0; i < ns; i++) {
            double acc = s->qS[i] - s->b[nl->S[i]];
            for (int j = 0; j < ns; j++) acc -= s->W[(size_t)j * ns + i] * s->fS[j];
            s->g[i] = acc;
        }
        double scale = inf_norm(s->qS, ns) + L, gn = inf_norm(s->g, ns);
        if (gn <= s->o.tol_res * scale &&
            (dnorm <= s->o.tol_inc * scale || (it == 0 && contacts == 0)))
            break; /* a step without contact is linear: the predictor is the solution */
        if (it == s->o.max_iter) break;
        /* J = I − W (Jq + c1 Jv), solve J δ = −g */
        for (int j = 0; j < ns; j++)
            for (int i = 0; i < ns; i++) {
                double acc = i == j ? 1.0 : 0.0;
                for (int k = 0; k < ns; k++)
                    acc -= s->W[(size_t)k * ns + i] *
                           (s->Jq[(size_t)j * ns + k] + c1 * s->Jv[(size_t)j * ns + k]);
                s->J[(size_t)j * ns + i] = acc;
            }
        for (int i = 0; i < ns; i++) s->dS[i] = -s->g[i];
        if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, ns, ns, s->J, ns, s->piv_s) != 0) break;
        LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', ns, 1, s->J, ns, s->piv_s, s->dS, ns);
        for (int i = 0; i < ns; i++) s->qS[i] += s->dS[i];
        dnorm = inf_norm(s->dS, ns);
        s->stats.newton_iterations++;
    }
    if (it > s->stats.max_iterations) s->stats.max_iterations = it;
    double scale = inf_norm(s->qS, ns) + L;
    if (!(inf_norm(s->g, ns) <= s->o.tol_res * scale)) {
        int e = nl->count > 0 ? 0 : -1;
        char what[160] = "the nonlinear elements";
        if (e >= 0 && nl->count == 1) element_message(s, 0, what, sizeof what);
        snprintf(err, errsize,
                 "Newton's method did not converge at t = %.9g s on %s (residual %.3g m after %d "
                 "iterations): reduce the step (now %g s)",
                 s->t + s->o.h, what, inf_norm(s->g, ns), it, s->o.h);
        return -1;
    }
    return 0;
}

/* q_{n+1} (into s->b) from the right-hand side in s->b: y = A⁻¹ b, Newton
   on S, q = y + Z f_S.  0 or −1. */
static int solve_step(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    int n = sys->n, ns = sys->nl.ns;
    band_solve(s->A, s->ipiv, s->b, 1);
    if (ns == 0) return 0;
    if (newton(s, err, errsize)) return -1;
    for (int j = 0; j < ns; j++) {
        double fj = s->fS[j];
        if (fj == 0.0) continue;
        const double *zj = s->Z + (size_t)j * n;
        for (int i = 0; i < n; i++) s->b[i] += zj[i] * fj;
    }
    return 0;
}

/* The step when the speeds moved since A was factorised, D = D_f + ΔD,
   ΔD = Σ (Ω_r − Ω_f,r) G_r: the step's equations are exactly
       A_f q = b_f − ΔD v,   v = ṽ + c₁ (q − q̃),
   solved by iterating on v from v_n + h a_n.  The iteration contracts by
   about c = h |ΔΩ| ‖M⁻¹G‖ ≤ 2 h |ΔΩ| (G/M ≤ Ip/Id ≤ 2), kept below 2·10⁻⁴
   by refactorising, so the error left in q after an iteration is at most
   about c times its change; it stops when that is within Newton's
   increment tolerance (o.tol_inc, relative to |q|∞ + L).
   0, −1 on failure, or 1 if it did not converge (the caller factorises). */
static int drift_solve(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    int n = sys->n;
    double h = s->o.h, c1 = s->o.gamma / (s->o.beta * h);
    double c = 2 * speed_drift(s);
    memcpy(s->bf, s->b, (size_t)n * sizeof *s->b);
    for (int i = 0; i < n; i++) {
        s->vk[i] = s->v[i] + h * s->a[i];
        s->qk[i] = s->qt[i] + (s->vk[i] - s->vt[i]) / c1; /* the q the guess implies */
    }
    for (int it = 0; it < NM_DRIFT_ITERATIONS; it++) {
        memcpy(s->b, s->bf, (size_t)n * sizeof *s->b);
        for (int r = 0; r < sys->nrot; r++) {
            double dw = s->w[r] - s->wfact[r];
            if (dw != 0.0) band_matvec(sys->G[r], -dw, s->vk, 1.0, s->b);
        }
        if (solve_step(s, err, errsize)) return -1;
        double dq = 0, scale = s->length_scale;
        for (int i = 0; i < n; i++) {
            dq = fmax(dq, fabs(s->b[i] - s->qk[i]));
            scale = fmax(scale, fabs(s->b[i]));
            s->qk[i] = s->b[i];
            s->vk[i] = s->vt[i] + c1 * (s->b[i] - s->qt[i]);
        }
        s->stats.drift_iterations++;
        if (c * dq <= s->o.tol_inc * scale) return 0;
    }
    return 1;
}

int nm_step(nm_state *s, char *err, size_t errsize)
{
    const ts_system *sys = s->sys;
    int n = sys->n, ns = sys->nl.ns;
    double h = s->o.h, be = s->o.beta, ga = s->o.gamma, c0 = 1.0 / (be * h * h);
    ir_speeds_at(sys->ir, s->t + h, s->w, s->alpha, s->theta);
    if ((!s->factored || speed_drift(s) > NM_MAX_DRIFT) && factorise(s, err, errsize)) return -1;
    linear_predictor(s);
    int rc = speed_drift(s) > 0 ? drift_solve(s, err, errsize) : solve_step(s, err, errsize);
    if (rc > 0) { /* the drift iteration stalled: factorise at these speeds */
        if (factorise(s, err, errsize)) return -1;
        linear_predictor(s);
        rc = solve_step(s, err, errsize);
    }
    if (rc) return -1;
    double sum = 0;
    for (int i = 0; i < n; i++) {
        double q1 = s->b[i], a1 = c0 * (q1 - s->qt[i]);
        s->v[i] = s->vt[i] + ga * h * a1;
        s->a[i] = a1;
        s->q[i] = q1;
        sum += q1;
    }
    s->stats.steps++;
    s->t = s->t0 + s->stats.steps * h; /* no drift from summing h */
    for (int j = 0; j < ns; j++)
        if (s->fS[j] != 0.0) {
            s->stats.contact_steps++;
            break;
        }
    if (!isfinite(sum)) {
        snprintf(err, errsize,
                 "the solution is not finite at t = %.9g s: the model diverged (check supports "
                 "and stiffnesses, or reduce the step, now %g s)",
                 s->t, h);
        return -1;
    }
    return 0;
}

void nm_free(nm_state *s)
{
    band_free(s->A);
    band_free(s->D);
    free(s->ipiv);
    free(s->piv_s);
    double *bufs[] = {s->q, s->v,     s->a,     s->b,     s->qt,  s->vt, s->tmp, s->fext, s->p,
                      s->Z, s->W,     s->Jq,    s->Jv,    s->J,   s->fS, s->g,   s->dS,   s->qS,
                      s->w, s->alpha, s->theta, s->wfact, s->out, s->bf, s->vk,  s->qk};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    memset(s, 0, sizeof *s);
}
