/*
 * arnoldi.h — the eigenvalues of M q̈ + D q̇ + K q = 0 nearest a shift, by
 * shift-invert Arnoldi on the banded matrices (ARPACK-ng's dnaupd/dneupd: σ real, OP is real).
 *
 * In the state form of eigen.h, A x = λ B x with x = [q; q̇],
 * A = [0 I; −K −D], B = [I 0; 0 M], the operator
 *
 *     OP = (A − σB)⁻¹ B,   OP x = ν x,   λ = σ + 1/ν,
 *
 * has its largest |ν| at the λ nearest σ.  Applying it needs one solve with
 * K_σ = K + σD + σ²M, banded like K and factorised once (LAPACK dgbtrf):
 *
 *     y₁ = −K_σ⁻¹ (M x₂ + (D + σM) x₁),   y₂ = x₁ + σ y₁.
 *
 * With σ real and small (below the lowest frequency) these are the lowest
 * modes by |λ|, and M may be singular: a massless DOF's infinite
 * eigenvalues have ν = 0 (left by rounding near sqrt(ε) |ν|max).  A solve
 * that asks for more than the finite ones reaches them; they are left
 * out and counted (eig_result.infinite), and such a solve has found every
 * finite eigenvalue.  The cost per speed is the factorisation
 * (n k²) and the Arnoldi iterations (n · ncv² with ncv ≈ 2 nev), not the
 * dense (2n)³.  ARPACK keeps state between its calls: solves are serialised.
 *
 * A sweep of neighbouring problems (the speeds of a Campbell diagram) may
 * start each solve from the last one's Ritz vectors (arn_start): their sum
 * lies close to the invariant subspace sought, so ARPACK needs fewer
 * restarts (docs/performance.md, "Campbell diagrams of large models").
 */
#ifndef WHIRL_ARNOLDI_H
#define WHIRL_ARNOLDI_H

#include "runtime/assemble.h"
#include "runtime/eigen.h"

/* The start vector of the next solve, kept by the caller between solves:
   n2 = 0 (none yet: ARPACK starts from a fixed vector) or the state size
   2n with v the sum of the last solve's converged Ritz vectors. */
typedef struct arn_start {
    int n2;
    double *v;
} arn_start;

void arn_start_free(arn_start *s);

/* The nev eigenvalues of sys at rotor speeds `speeds` nearest the real
   shift sigma (1/s), with their displacement parts, into out (eig_free;
   start: NULL, or the vector to start from, replaced by this solve's;
   count is below nev when they did not all converge within the restarts
   allowed: a multiple eigenvalue, which one Krylov sequence resolves
   slowly).  0, or −1 with a message
   (K_σ singular: sigma is an eigenvalue; ARPACK failed; out of memory). */
int arn_quadratic(const asm_system *sys, const double *speeds, int nev, double sigma,
                  arn_start *start, eig_result *out, char *err, size_t errsize);

#endif
