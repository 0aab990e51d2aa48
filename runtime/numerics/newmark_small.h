/*
 * newmark_small.h — the Newmark step of a small model in a generated
 * solver: newmark_core.h's nmk_step, the same operations in the same
 * order, with the two parts that loop over the band written out for the
 * model's sizes by the emitter (compiler/emit/emit_small.c): the rows of
 * M and D times the predictor's vectors (band_ops_dot2's sums, without
 * the terms outside the band) and the band solve (band_ops_solve_split,
 * unrolled).  A term outside the band is an exact zero, and a sum that
 * starts at +0 is never −0, so leaving it out changes no bit for finite
 * values; the numbers are the interpreter's (docs/codegen.md).
 *
 * Only the plain step is taken here: A factorised at the speeds of the
 * step (no drift), no breakpoint of a speed law at its start, the grid's
 * step length, no timeline, varying terms or dense step, U with the
 * superdiagonals the code was written for.  Anything else is nmk_step.
 * So is a step that fails: its state is put back as it was (the forces
 * Newton starts from, its counts) and nmk_step takes it again, with the
 * same numbers, to the same failure, its step cut and its message.
 */
#ifndef WHIRL_KERNEL_NEWMARK_SMALL_H
#define WHIRL_KERNEL_NEWMARK_SMALL_H

#include "runtime/numerics/newmark_core.h"

enum { NMK_SMALL_MAX_NS = 16 }; /* nonlinear DOFs the step takes (the emitter's limit) */

/* The written-out parts, for one band shape. */
typedef struct nmk_small {
    /* b[i] += Σ Mr[i][c] xm[i + c] + Dr[i][c] xd[i + c] (band_ops_dot2 of the rows) */
    void (*rows)(const double *restrict Mr, const double *restrict xm, const double *restrict Dr,
                 const double *restrict xd, double *restrict b);
    /* band_ops_solve_split for factors whose U has ku superdiagonals */
    void (*solve)(const band_ops_split *F, double *restrict b);
    int ku;
    int breaks; /* 0: the speed laws have no breakpoints (all constant): next_break is 1e300 */
} nmk_small;

/* Is this step the plain one (above) as far as it shows before the speeds? */
static inline int nmk_small_plain(const nmk_sys *y, const nmk_small *x, const nmk_state *s)
{
    if (y->next_event || y->events || y->watch || y->vary_add || y->dense) return 0;
    if (y->ns > NMK_SMALL_MAX_NS) return 0;
    if (!s->factored || s->o.h != s->h_grid || s->k_moved || s->F.ku != x->ku) return 0;
    if (!x->breaks || !y->next_break || y->mass_singular || s->stats.steps == 0) return 1;
    double tol = 1e-9 * s->o.h; /* nmk_restart_at_break: none at the start */
    return !(y->next_break(s->mat.ctx, s->t - tol) <= s->t + tol);
}

/* nmk_drift(y, s) != 0 in the plain step (no varying terms, K not moved),
   with compares for fmax where the speeds alone drift: the largest
   |Ω − Ω_f| never is NaN, and fmax(d h, 0) is not 0 exactly when d h > 0. */
static inline int nmk_small_drifts(const nmk_sys *y, const nmk_state *s)
{
    if (y->nxd || y->nxk || y->kst) return nmk_drift(y, s) != 0.0;
    double d = 0;
    for (int r = 0; r < y->nrot; r++) d = nmk_max(d, fabs(s->wg[r] - s->wfact[r]));
    return d * s->o.h > 0;
}

/* nmk_linear_predictor with the rows written out. */
static inline void nmk_small_predictor(const nmk_sys *y, const nmk_small *x, nmk_state *s)
{
    int n = y->n, k = y->k;
    double h = s->o.h, be = s->o.beta, ga = s->o.gamma;
    double c0 = 1.0 / (be * h * h), c1 = ga / (be * h);
    double *restrict xm = s->xm + k, *restrict xd = s->xd + k;
    for (int i = 0; i < n; i++) {
        s->qt[i] = s->q[i] + h * s->v[i] + h * h * (0.5 - be) * s->a[i];
        s->vt[i] = s->v[i] + (1.0 - ga) * h * s->a[i];
        xm[i] = c0 * s->qt[i];
        xd[i] = c1 * s->qt[i] - s->vt[i];
    }
    y->external(s->mat.ctx, s->t + h, s->w, s->alpha, s->theta, s->b);
    x->rows(s->Mr, s->xm, s->Dr, s->xd, s->b);
}

/* One step of the grid (nmk_step): 0, or −1 with nmk_step's message. */
static inline int nmk_small_step(const nmk_sys *y, const nmk_small *x, nmk_state *s, char *err,
                                 size_t errsize)
{
    if (!nmk_small_plain(y, x, s)) return nmk_step(y, s, err, errsize);
    int n = y->n, ns = y->ns;
    double h = s->o.h, ga = s->o.gamma, c0 = 1.0 / (s->o.beta * h * h);
    double t1 = s->t0 + (s->grid + 1) * s->h_grid;
    nmk_speeds(y, s, x->breaks ? nmk_snap_break(y, s, s->t + h, 1e-9 * h) : s->t + h, -1);
    if (nmk_small_drifts(y, s)) return nmk_step(y, s, err, errsize); /* as nmk_step_to */
    double fS[NMK_SMALL_MAX_NS]; /* what a step taken again starts from */
    long iterations = s->stats.newton_iterations;
    int most = s->stats.max_iterations;
    memcpy(fS, s->fS, (size_t)ns * sizeof *fS);
    s->newton_failed = 0;
    nmk_small_predictor(y, x, s);
    x->solve(&s->F, s->b);
    int rc = nmk_solve_nonlinear(y, s, err, errsize);
    double sum = 0, orbit;
    for (int i = 0; i < n; i++) sum += s->b[i];
    if (rc || !isfinite(sum) || nmk_diverging(y, s, &orbit) >= 0) { /* nmk_step says why */
        memcpy(s->fS, fS, (size_t)ns * sizeof *fS);
        s->stats.newton_iterations = iterations, s->stats.max_iterations = most;
        return nmk_step(y, s, err, errsize);
    }
    for (int i = 0; i < n; i++) {
        double q1 = s->b[i], a1 = c0 * (q1 - s->qt[i]);
        s->v[i] = s->vt[i] + ga * h * a1;
        s->a[i] = a1;
        s->q[i] = q1;
    }
    s->t = t1;
    for (int j = 0; j < ns; j++)
        if (s->fS[j] != 0.0) {
            s->stats.contact_steps++;
            break;
        }
    s->stats.steps++, s->grid++;
    return 0;
}

#endif
