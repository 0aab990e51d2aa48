/*
 * eigen.h — damped eigenvalues of M q̈ + D q̇ + K q = 0 (LAPACK via LAPACKE).
 *
 * The quadratic problem is solved in first-order (state) form
 *     x = [q; q̇],   [0 I; −K −D] x = λ [I 0; 0 M] x.
 * When M is positive definite (the usual case) it is reduced with the
 * Cholesky factor M = L Lᵀ to a standard problem for dgeev; otherwise
 * (massless DOFs) the generalized problem goes to dggev and the infinite
 * eigenvalues of the massless DOFs are dropped.
 */
#ifndef WHIRL_EIGEN_H
#define WHIRL_EIGEN_H

#include <complex.h>
#include <stddef.h>

typedef struct eig_result {
    int n;     /* DOFs */
    int count; /* finite eigenvalues found */
    double complex *lambda;
    double complex *phi; /* n × count, column-major: displacement part */
    int singular_mass;   /* 1 if the dggev path was taken */
    int infinite;        /* Arnoldi: infinite eigenvalues reached and left out (arnoldi.c) */
} eig_result;

/* Returns 0, or −1 with a message in err (solver failure, out of memory). */
int eig_quadratic(int n, const double *M, const double *D, const double *K, eig_result *out,
                  char *err, size_t errsize);
void eig_free(eig_result *r);

#endif
