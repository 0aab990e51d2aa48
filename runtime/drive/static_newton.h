/*
 * static_newton.h — the static equilibrium with the nonlinear elements,
 * once for both back ends (docs/physics.md §14): damped Newton on
 *
 *     R(q) = K q − f − P f_nl(q) = 0,   J = K − P (∂f_nl/∂q) Pᵀ
 *
 * over a band K (LAPACK's general band storage, band_ops.h), a constant
 * load f and an element evaluation at v = 0 given as a callback.  The
 * interpreter's static analysis and transient start (runtime/statics_nl.c)
 * and a generated solver's start (compiler/emit/gen/solver_rt.c) call it
 * with their own evaluation and factorisation, so the iteration — its
 * steps, cuts, damping and stopping rule — is the same code in both.
 */
#ifndef WHIRL_DRIVE_STATIC_NEWTON_H
#define WHIRL_DRIVE_STATIC_NEWTON_H

#include <stddef.h>

/* What sn_solve returns. */
enum {
    SN_OK = 0,
    SN_NOT_FINITE = -1,      /* an element's force is not finite (info.bad) */
    SN_NO_EQUILIBRIUM = -2,  /* no convergence in SN_MAX_ITER iterations */
    SN_DENSE_TOO_LARGE = -3, /* a coupling outside the band, n > dense_max */
    SN_NO_FACTOR = -5        /* the band factorisation failed, not singular (a */
                             /* generated solver whose LAPACK did not load) */
};
enum { SN_MAX_ITER = 300, SN_DENSE_MAX = 3000 }; /* iterations; DOFs of a dense tangent */

/* The elements' forces fS (ns, on the DOFs S) and their Jacobian
   Jq = ∂fS/∂q (ns × ns, column-major) at q, v = 0: ≥ 0, or < 0 when a
   force is not finite (the element's index in *bad). */
typedef int (*sn_eval_fn)(void *ctx, const double *q, double *fS, double *Jq, int *bad);

typedef struct sn_problem {
    int n, k, ld, ns;
    const double *K; /* ld × n band array */
    const double *f; /* the constant load, n */
    const int *hold; /* DOFs held at zero (their rows and columns the identity) */
    int nhold;
    const int *S;                 /* the elements' DOFs, increasing */
    const unsigned char *lateral; /* n flags: the translations a step's cut applies to */
    double length;                /* the step's largest translation (smallest clearance), m */
    double kscale;                /* the elements' largest stiffness diagonal (0: none), N/m */
    sn_eval_fn eval;
    void *eval_ctx;
    int (*factor)(void *ctx, double *a, int *ipiv); /* band LU in place (dgbtrf): 0 or not */
    void *factor_ctx;
    /* the dense tangent when an element couples DOFs outside the band:
       NULL for dense_lu.h's LU (the same in every back end) */
    int (*dense_factor)(int n, double *a, int *ipiv);
    void (*dense_solve)(int n, const double *lu, const int *ipiv, double *x);
    int dense_max; /* the largest n the dense tangent takes */
} sn_problem;

typedef struct sn_info {
    int iterations;
    double residual; /* |R|∞ at the end, N */
    double load;     /* |f|∞, N */
    int bad;         /* SN_NOT_FINITE: the element */
} sn_info;

typedef struct sn_work sn_work;

/* Work space for problems of n DOFs, ns element DOFs (the dense tangent is
   allocated when first needed); NULL when out of memory. */
sn_work *sn_work_create(int n, int k, int ns);
void sn_work_free(sn_work *w);

/* Newton from q (the linear deflection when linear_ok, else zeros: the
   damping then starts at 10⁻⁶ s) to |R|∞ ≤ 10⁻¹² |f|∞, into q.  SN_OK or
   one of the codes above (q then the last iterate); −4 out of memory. */
int sn_solve(const sn_problem *p, sn_work *w, double *q, int linear_ok, sn_info *info);

/* Why a transient's start is not the nonlinear equilibrium (code from
   sn_solve, element the bad element's name or NULL), in the words both
   back ends print. */
void sn_start_reason(int code, const sn_info *info, int n, const char *element, char *buf,
                     size_t size);

#endif
