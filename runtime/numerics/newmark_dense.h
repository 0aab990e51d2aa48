/*
 * newmark_dense.h — the dense Newmark step's linear part (a reduced model,
 * runtime/reduce.h; nmk_sys.dense): y = H x with H = [A⁻¹ | A⁻¹M | A⁻¹D]
 * formed at the factorisation (nmk_dense_form) and x = [f | c0 q̃ | c1 q̃ − ṽ],
 * the product by dense_product.h (the same numbers on every path).
 *
 * Part of newmark_core.h, which includes it where these functions stand in
 * the step (after nmk_linear_predictor: it uses nmk_sys and nmk_state); not
 * a header of its own.
 */
#ifndef WHIRL_KERNEL_NEWMARK_DENSE_H
#define WHIRL_KERNEL_NEWMARK_DENSE_H

#include "runtime/numerics/dense_product.h"

/* The predictors q̃, ṽ (qt, vt) and x's last 2n entries, c0 q̃ and
   c1 q̃ − ṽ: nmk_predict's arithmetic, two DOFs a pass on restrict arrays
   (SSE2 pairs at -O2), written here so that the band path keeps its own
   inlined copy of nmk_predict. */
static inline void nmk_dense_x(int n, double h, double be, double ga, const double *restrict q,
                               const double *restrict v, const double *restrict a,
                               double *restrict qt, double *restrict vt, double *restrict x)
{
    double c0 = 1.0 / (be * h * h), c1 = ga / (be * h);
    double ha = h * h * (0.5 - be), va = (1.0 - ga) * h;
    double *restrict xm = x + n, *restrict xd = x + 2 * n;
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        double q0 = q[i] + h * v[i] + ha * a[i], q1 = q[i + 1] + h * v[i + 1] + ha * a[i + 1];
        double v0 = v[i] + va * a[i], v1 = v[i + 1] + va * a[i + 1];
        qt[i] = q0, qt[i + 1] = q1, vt[i] = v0, vt[i + 1] = v1;
        xm[i] = c0 * q0, xm[i + 1] = c0 * q1, xd[i] = c1 * q0 - v0, xd[i + 1] = c1 * q1 - v1;
    }
    for (; i < n; i++) {
        qt[i] = q[i] + h * v[i] + ha * a[i], vt[i] = v[i] + va * a[i];
        xm[i] = c0 * qt[i], xd[i] = c1 * qt[i] - vt[i];
    }
}

/* The dense step's linear part (nmk_sys.dense): y = A⁻¹ b of
   nmk_linear_predictor's b, as H [f | c0 q̃ | c1 q̃ − ṽ] (nmk_dense_form),
   into s->b: one n × 3n product in place of the band products and solve.
   The same y up to rounding. */
static inline void nmk_dense_predictor(const nmk_sys *y, nmk_state *s)
{
    int n = y->n;
    nmk_dense_x(n, s->o.h, s->o.beta, s->o.gamma, s->q, s->v, s->a, s->qt, s->vt, s->x3);
    y->external(s->mat.ctx, s->t + s->o.h, s->w, s->alpha, s->theta, s->x3);
    nmk_dense_product(n, nmk_dense_rows(n), 3 * n, s->H, s->x3, s->b);
}

#endif
