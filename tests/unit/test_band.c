/*
 * test_band.c — band products and solves against their definition.
 *
 * A 37×37 matrix of half-bandwidth 4 with pseudo-random entries and a weak
 * diagonal, so that partial pivoting swaps rows: the product must equal
 * the dense sum Σ_j A(i,j) x_j (to rounding), and the solve after LU must
 * leave a residual |A x − b|∞ ≤ 1e-12 |b|∞ for each of three right-hand
 * sides.  Also the edge cases k = 0 (diagonal) and n = 1.
 */
#include "tests/support/testlib.h"

#include "runtime/band.h"

#include <stdlib.h>
#include <string.h>

static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffff) / 32768.0 - 1.0;
}

static void one_case(int n, int k, unsigned seed)
{
    double *A = calloc((size_t)n * n, sizeof *A);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            if (abs(i - j) <= k) A[(size_t)j * n + i] = i == j ? 0.05 * rnd(&seed) : rnd(&seed);
    band_mat *B = band_create(n, k);
    CHECK(band_from_dense(B, A) == 0);
    double *x = malloc((size_t)n * sizeof *x), *y = malloc((size_t)n * sizeof *y);
    double worst = 0;
    for (int i = 0; i < n; i++) x[i] = rnd(&seed), y[i] = rnd(&seed);
    double *y0 = malloc((size_t)n * sizeof *y0);
    memcpy(y0, y, (size_t)n * sizeof *y);
    band_matvec(B, 1.5, x, -0.5, y);
    for (int i = 0; i < n; i++) {
        double want = -0.5 * y0[i];
        for (int j = 0; j < n; j++) want += 1.5 * A[(size_t)j * n + i] * x[j];
        worst = fmax(worst, fabs(y[i] - want));
    }
    CHECK(worst < 1e-13);
    int nrhs = 3, *ipiv = malloc((size_t)n * sizeof *ipiv);
    double *b = malloc((size_t)n * nrhs * sizeof *b), *sol = malloc((size_t)n * nrhs * sizeof *b);
    for (int i = 0; i < n * nrhs; i++) b[i] = rnd(&seed);
    memcpy(sol, b, (size_t)n * nrhs * sizeof *b);
    CHECK(band_lu(B, ipiv) == 0);
    int swaps = 0;
    for (int i = 0; i < n; i++) swaps += ipiv[i] != i + 1;
    band_solve(B, ipiv, sol, nrhs);
    double res = 0, bmax = 0;
    for (int r = 0; r < nrhs; r++)
        for (int i = 0; i < n; i++) {
            double acc = -b[(size_t)r * n + i];
            for (int j = 0; j < n; j++) acc += A[(size_t)j * n + i] * sol[(size_t)r * n + j];
            res = fmax(res, fabs(acc));
            bmax = fmax(bmax, fabs(b[(size_t)r * n + i]));
        }
    printf("n = %d, k = %d: product error %.2e, %d row swaps, solve residual %.2e of |b|\n", n, k,
           worst, swaps, res / bmax);
    CHECK(res <= 1e-12 * bmax);
    if (n > 1 && k > 0) CHECK(swaps > 0); /* the case exercises pivoting */
    free(A), free(x), free(y), free(y0), free(ipiv), free(b), free(sol);
    band_free(B);
}

int main(void)
{
    one_case(37, 4, 1u);
    one_case(12, 0, 7u);
    one_case(1, 0, 3u);
    one_case(9, 8, 5u); /* full: k = n − 1 */
    return test_report("unit_band");
}
