/*
 * dense_product.h — b = H x for a dense column-major H (nc columns of np
 * rows, np a multiple of 4): the reduced Newmark step's product
 * (newmark_dense.h) and the reduced model's probe recovery q = T p
 * (runtime/reduce.c, rd_recover_rows).
 *
 * Every entry of b is summed in the columns' order, one product and one
 * addition a column (no fused multiply-add), whichever path takes it: the
 * same numbers in the interpreter and in a generated solver, on any
 * machine.  On x86-64 a processor with AVX takes the product four rows an
 * instruction (nmk_dense_product_avx, chosen at run time); the others take
 * SSE2's two (docs/performance.md, "Model reduction").
 */
#ifndef WHIRL_KERNEL_DENSE_PRODUCT_H
#define WHIRL_KERNEL_DENSE_PRODUCT_H

#include <stddef.h>
#include <string.h>

/* Two doubles as one SSE2 register (a GCC/Clang vector: plain scalar code
   on a machine without one). */
typedef double nmk_pair __attribute__((vector_size(16)));

static inline nmk_pair nmk_pair_at(const double *p)
{
    nmk_pair v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* Rows i .. i + 15 of b = H x (nmk_dense_product): the 16 sums in eight
   independent registers, so the columns' additions overlap instead of
   waiting on one another; each sum still in the columns' order.  H's
   entries are loaded straight into the registers the products use. */
static inline void nmk_dense_rows16(int n, int np, int nc, int i, const double *restrict H,
                                    const double *restrict x, double *restrict b)
{
    nmk_pair a0 = {0, 0}, a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
    for (int c = 0; c < nc; c++) {
        const double *h = H + (size_t)c * np + i;
        nmk_pair xc = {x[c], x[c]};
        a0 += nmk_pair_at(h) * xc, a1 += nmk_pair_at(h + 2) * xc;
        a2 += nmk_pair_at(h + 4) * xc, a3 += nmk_pair_at(h + 6) * xc;
        a4 += nmk_pair_at(h + 8) * xc, a5 += nmk_pair_at(h + 10) * xc;
        a6 += nmk_pair_at(h + 12) * xc, a7 += nmk_pair_at(h + 14) * xc;
    }
    nmk_pair out[8] = {a0, a1, a2, a3, a4, a5, a6, a7};
    int rows = n - i < 16 ? n - i : 16;
    memcpy(b + i, out, (size_t)rows * sizeof *b);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define NMK_DENSE_AVX 1
/* Four doubles as one AVX register. */
typedef double nmk_quad __attribute__((vector_size(32)));

__attribute__((target("avx"))) static inline nmk_quad nmk_quad_at(const double *p)
{
    nmk_quad v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* Rows i .. i + 4 wide − 1 of b = H x (wide: 4, 2 or 1 registers of four
   rows), the sums in registers from the first column to the last. */
__attribute__((target("avx"))) static inline void
nmk_dense_rows_avx(int n, int np, int nc, int i, int wide, const double *restrict H,
                   const double *restrict x, double *restrict b)
{
    nmk_quad a[4];
    a[0] = a[1] = a[2] = a[3] = (nmk_quad){0, 0, 0, 0};
    if (wide == 4) { /* two columns a pass (half the loop's own instructions), in order */
        int c = 0;
        for (; c + 2 <= nc; c += 2) {
            const double *h = H + (size_t)c * np + i, *g = h + np;
            nmk_quad xc = {x[c], x[c], x[c], x[c]}, xd = {x[c + 1], x[c + 1], x[c + 1], x[c + 1]};
            a[0] += nmk_quad_at(h) * xc, a[1] += nmk_quad_at(h + 4) * xc;
            a[2] += nmk_quad_at(h + 8) * xc, a[3] += nmk_quad_at(h + 12) * xc;
            a[0] += nmk_quad_at(g) * xd, a[1] += nmk_quad_at(g + 4) * xd;
            a[2] += nmk_quad_at(g + 8) * xd, a[3] += nmk_quad_at(g + 12) * xd;
        }
        for (; c < nc; c++) {
            const double *h = H + (size_t)c * np + i;
            nmk_quad xc = {x[c], x[c], x[c], x[c]};
            a[0] += nmk_quad_at(h) * xc, a[1] += nmk_quad_at(h + 4) * xc;
            a[2] += nmk_quad_at(h + 8) * xc, a[3] += nmk_quad_at(h + 12) * xc;
        }
    } else if (wide == 2)
        for (int c = 0; c < nc; c++) {
            const double *h = H + (size_t)c * np + i;
            nmk_quad xc = {x[c], x[c], x[c], x[c]};
            a[0] += nmk_quad_at(h) * xc, a[1] += nmk_quad_at(h + 4) * xc;
        }
    else
        for (int c = 0; c < nc; c++) {
            nmk_quad xc = {x[c], x[c], x[c], x[c]};
            a[0] += nmk_quad_at(H + (size_t)c * np + i) * xc;
        }
    int rows = n - i < 4 * wide ? n - i : 4 * wide;
    if (rows == 4 * wide) { /* a constant size once inlined with wide */
        memcpy(b + i, a, (size_t)wide * sizeof *a);
        return;
    }
    double t[16];
    memcpy(t, a, sizeof t);
    for (int r = 0; r < rows; r++) b[i + r] = t[r];
}

/* nmk_dense_product with AVX's four-wide products and additions (no FMA:
   the rounding of each product and each addition is SSE2's): sixteen rows
   at a time in four registers, then eight, then four. */
__attribute__((target("avx"))) static inline void nmk_dense_product_avx(int n, int np, int nc,
                                                                        const double *restrict H,
                                                                        const double *restrict x,
                                                                        double *restrict b)
{
    int i = 0;
    for (; i + 16 <= np; i += 16) nmk_dense_rows_avx(n, np, nc, i, 4, H, x, b);
    if (i + 8 <= np) nmk_dense_rows_avx(n, np, nc, i, 2, H, x, b), i += 8;
    if (i < np) nmk_dense_rows_avx(n, np, nc, i, 1, H, x, b);
}
#else
#define NMK_DENSE_AVX 0
#endif

/* b = H x (H: nc columns of np rows, np a multiple of 4; b: n ≤ np
   entries) in SSE2: sixteen rows at a time (nmk_dense_rows16), then four,
   in registers along H's contiguous columns. */
static inline void nmk_dense_product_sse2(int n, int np, int nc, const double *restrict H,
                                          const double *restrict x, double *restrict b)
{
    int i = 0;
    for (; i + 16 <= np; i += 16) nmk_dense_rows16(n, np, nc, i, H, x, b);
    for (; i < np; i += 4) {
        double a[4] = {0, 0, 0, 0}; /* gcc -O2 keeps these in two SSE2 registers */
        for (int c = 0; c < nc; c++) {
            const double *h = H + (size_t)c * np + i;
            double xc = x[c];
            for (int r = 0; r < 4; r++) a[r] += h[r] * xc;
        }
        for (int r = 0; r < 4 && i + r < n; r++) b[i + r] = a[r];
    }
}

/* b = H x: AVX's path where the processor has it, SSE2's otherwise; each
   entry summed in the columns' order, the same numbers either way and for
   every caller. */
static inline void nmk_dense_product(int n, int np, int nc, const double *restrict H,
                                     const double *restrict x, double *restrict b)
{
#if NMK_DENSE_AVX
    if (__builtin_cpu_supports("avx")) {
        nmk_dense_product_avx(n, np, nc, H, x, b);
        return;
    }
#endif
    nmk_dense_product_sse2(n, np, nc, H, x, b);
}

#endif
