/*
 * dense_lu.h — LU with partial pivoting of a small dense column-major
 * matrix and the matching solve, for the Newton systems on the DOFs of the
 * nonlinear elements (a few unknowns, every iteration of every step).  One
 * definition for the interpreter and generated solvers, so both take the
 * same arithmetic path; at these sizes a LAPACK call costs more than the
 * work, and the serial OpenBLAS we link locks around it (band.c).  The
 * algorithm is LAPACK's unblocked dgetf2 / dgetrs (right-looking, the first
 * largest pivot of a column), with the multipliers formed by division
 * rather than dgetf2's product with a reciprocal.
 */
#ifndef WHIRL_KERNEL_DENSE_LU_H
#define WHIRL_KERNEL_DENSE_LU_H

#include <math.h>

/* Factorise a (n × n, column-major) in place; piv gets 0-based pivot rows.
   Returns 0, or j + 1 if the pivot of column j is zero (singular). */
static inline int dense_lu_factor(int n, double *a, int *piv)
{
    int info = 0;
    for (int j = 0; j < n; j++) {
        int p = j;
        double big = fabs(a[j * n + j]);
        for (int i = j + 1; i < n; i++)
            if (fabs(a[j * n + i]) > big) big = fabs(a[j * n + i]), p = i;
        piv[j] = p;
        if (a[j * n + p] == 0.0) {
            if (!info) info = j + 1;
            continue;
        }
        if (p != j)
            for (int c = 0; c < n; c++) {
                double t = a[c * n + j];
                a[c * n + j] = a[c * n + p], a[c * n + p] = t;
            }
        double d = a[j * n + j];
        for (int i = j + 1; i < n; i++) a[j * n + i] /= d;
        for (int c = j + 1; c < n; c++) {
            double ajc = a[c * n + j];
            if (ajc != 0.0)
                for (int i = j + 1; i < n; i++) a[c * n + i] -= a[j * n + i] * ajc;
        }
    }
    return info;
}

/* Solve with the factors of dense_lu_factor: b (n) is overwritten. */
static inline void dense_lu_solve(int n, const double *lu, const int *piv, double *b)
{
    for (int j = 0; j < n; j++)
        if (piv[j] != j) {
            double t = b[j];
            b[j] = b[piv[j]], b[piv[j]] = t;
        }
    for (int j = 0; j < n; j++)
        for (int i = j + 1; i < n; i++) b[i] -= lu[j * n + i] * b[j];
    for (int j = n - 1; j >= 0; j--) {
        b[j] /= lu[j * n + j];
        for (int i = 0; i < j; i++) b[i] -= lu[j * n + i] * b[j];
    }
}

#endif
