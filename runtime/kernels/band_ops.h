/*
 * band_ops.h — products and triangular solves with square band matrices in
 * LAPACK's general band storage (kl = ku = k, ld = 3k + 1, A(i, j) at
 * a[(2k + i − j) + j·ld]), for the interpreter (runtime/band.c) and for
 * generated solvers, which call them with constant sizes so the compiler
 * specialises the loops.  Factorisation stays LAPACK's dgbtrf; these follow
 * the reference dgbmv and dgbtrs (band.c says why they are loops).
 */
#ifndef WHIRL_KERNEL_BAND_OPS_H
#define WHIRL_KERNEL_BAND_OPS_H

#include <stddef.h>
#include <string.h>

/* y = alpha A x + beta y. */
static inline void band_ops_matvec(int n, int k, int ld, const double *a, double alpha,
                                   const double *x, double beta, double *y)
{
    if (beta == 0.0)
        memset(y, 0, (size_t)n * sizeof *y);
    else if (beta != 1.0)
        for (int i = 0; i < n; i++) y[i] *= beta;
    for (int j = 0; j < n; j++) {
        double xj = alpha * x[j];
        if (xj == 0.0) continue;
        const double *restrict col = a + (size_t)j * ld + 2 * k - j; /* A(i, j) */
        double *restrict out = y;
        int lo = j - k > 0 ? j - k : 0, hi = j + k < n - 1 ? j + k : n - 1;
        for (int i = lo; i <= hi; i++) out[i] += col[i] * xj;
    }
}

/* Solve A x = b with A = LU from dgbtrf (ipiv 1-based); b is overwritten. */
static inline void band_ops_solve(int n, int k, int ld, const double *lu, const int *ipiv,
                                  double *b)
{
    int kd = 2 * k; /* the diagonal's row in the storage */
    /* L: the row interchanges and unit lower factor, column by column */
    for (int j = 0; k > 0 && j < n - 1; j++) {
        int lm = k < n - 1 - j ? k : n - 1 - j, l = ipiv[j] - 1;
        if (l != j) {
            double t = b[l];
            b[l] = b[j], b[j] = t;
        }
        const double *restrict col = lu + (size_t)j * ld + kd;
        double *restrict below = b + j;
        double bj = b[j];
        if (bj != 0.0)
            for (int i = 1; i <= lm; i++) below[i] -= col[i] * bj;
    }
    /* U: upper triangular with 2k superdiagonals */
    for (int j = n - 1; j >= 0; j--) {
        const double *restrict col = lu + (size_t)j * ld + kd - j; /* U(i, j) */
        if (b[j] == 0.0) continue;
        double t = b[j] /= col[j];
        double *restrict above = b;
        for (int i = j - kd > 0 ? j - kd : 0; i < j; i++) above[i] -= col[i] * t;
    }
}

#endif
