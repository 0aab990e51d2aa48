/*
 * newmark.h — Newmark-β time integration with Newton–Raphson on the
 * nonlinear elements, condensed onto the DOFs they touch.
 *
 * With q̃ = q + h v + h²(½ − β) a and ṽ = v + (1 − γ) h a, equilibrium at
 * t + h is A q = b + f_nl(q, v), A = K + γ/(βh) D + 1/(βh²) M (D = C +
 * Σ Ω_r G_r), b = f_ext + M q̃/(βh²) + D(γ q̃/(βh) − ṽ), v = ṽ + γ/(βh)(q − q̃).
 * A is factorised once per (speed, step) (band LU); with Z = A⁻¹ P_S and
 * y = A⁻¹ b the solution is q = y + Z f_S, so Newton iterates only on the
 * few DOFs S of the nonlinear elements:
 *     g(q_S) = q_S − y_S − W f_S(q_S, v_S(q_S)) = 0,   W = P_Sᵀ Z,
 * with the full tangent I − W (∂f/∂q + γ/(βh) ∂f/∂v) from the kernels.
 * Converged when |δq_S| ≤ tol_inc·(|q_S| + |δ|) and |g| ≤ tol_res·(|q_S| + |δ|) (∞-norms;
 * |δ| the nonlinear elements' length scale).  The time loop does not allocate.
 */
#ifndef WHIRL_NEWMARK_H
#define WHIRL_NEWMARK_H

#include "tsys.h"

typedef struct nm_opts {
    double h, beta, gamma;
    double tol_inc, tol_res; /* relative to the state plus a length scale */
    int max_iter;
} nm_opts;

/* Defaults: average acceleration (β = 1/4, γ = 1/2), tolerances 1e-10, 30 iterations. */
nm_opts nm_defaults(double h);

typedef struct nm_stats {
    long steps, newton_iterations, factorisations;
    int max_iterations;    /* most iterations in one step */
    long contact_steps;    /* steps with an element in contact */
    long drift_iterations; /* corrections for speeds that moved since the factorisation */
} nm_stats;

typedef struct nm_state {
    const ts_system *sys;
    nm_opts o;
    double t, t0;
    double *q, *v, *a;
    nm_stats stats;
    /* workspace, allocated once */
    band_mat *A;
    band_mat *D; /* C + Σ w_r G_r at the speeds of the factorisation */
    int *ipiv;
    double *Z, *W, *b, *qt, *vt, *tmp, *fext, *p;
    double *bf, *vk, *qk; /* speed-drift iterations: b_f, velocity and displacement iterates */
    double *fS, *Jq, *Jv, *J, *g, *dS, *qS;
    int *piv_s;
    double *w, *alpha, *theta, *wfact; /* rotor speeds now and at the factorisation */
    double *out;                       /* element outputs of the last step */
    int factored;
    double length_scale;
} nm_state;

/* Start at time t0 from q0, v0 (NULL: zero); the initial acceleration is
   solved from the equations (M must be invertible on the massive DOFs;
   massless ones start at zero acceleration).  0, or −1 with a message. */
int nm_init(nm_state *s, const ts_system *sys, const nm_opts *o, const double *q0, const double *v0,
            double t0, char *err, size_t errsize);

/* Advance one step.  0, or −1 with a message naming the time and element. */
int nm_step(nm_state *s, char *err, size_t errsize);

void nm_free(nm_state *s);

#endif
