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

#include "runtime/base/invariant.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* Hold DOF d: its row and column become those of the identity. */
static inline void band_ops_hold(int n, int k, int ld, double *a, int d)
{
    WHIRL_ASSERT(d >= 0 && d < n, "a held DOF is one of the system's");
    for (int j = d - k < 0 ? 0 : d - k; j <= (d + k < n - 1 ? d + k : n - 1); j++) {
        a[(size_t)j * ld + 2 * k + d - j] = 0.0; /* A(d, j) */
        a[(size_t)d * ld + 2 * k + j - d] = 0.0; /* A(j, d) */
    }
    a[(size_t)d * ld + 2 * k] = 1.0;
}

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
    WHIRL_ASSERT(k >= 0 && ld >= 3 * k + 1, "LAPACK's band storage of an LU: ld >= 3k + 1");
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

/* Rows padded to a multiple of 4 entries, for the products of the time
   loop: row i holds A(i, i − k + c) at r[i·W + c], c < W, zero outside the
   band and the matrix, so the loop has no remainder and vectorises. */
static inline int band_ops_width(int k)
{
    return (2 * k + 1 + 3) & ~3;
}

static inline void band_ops_rows(int n, int k, int ld, const double *a, double *r)
{
    int w = band_ops_width(k);
    for (int i = 0; i < n; i++)
        for (int c = 0; c < w; c++) {
            int j = i - k + c;
            r[(size_t)i * w + c] =
                j >= 0 && j < n && c <= 2 * k ? a[(2 * k + i - j) + (size_t)j * ld] : 0.0;
        }
}

/* Σ a1[c] x1[c] + a2[c] x2[c] over c < w (w a multiple of 4) in four partial
   sums added pairwise: a fixed order, so every caller gets the same number. */
static inline double band_ops_dot2(int w, const double *restrict a1, const double *restrict x1,
                                   const double *restrict a2, const double *restrict x2)
{
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (int c = 0; c < w; c += 4) {
        s0 += a1[c] * x1[c] + a2[c] * x2[c];
        s1 += a1[c + 1] * x1[c + 1] + a2[c + 1] * x2[c + 1];
        s2 += a1[c + 2] * x1[c + 2] + a2[c + 2] * x2[c + 2];
        s3 += a1[c + 3] * x1[c + 3] + a2[c + 3] * x2[c + 3];
    }
    return (s0 + s1) + (s2 + s3);
}

/* Where rows i of the padded rows a1 and a2 (band_ops_rows, width w) are
   not both zero: ext[i] the first of its groups of 4 entries that is not
   (its offset, a multiple of 4), ext[n + i] the end of the last; 0 and 0
   for a row of zeros.  band_ops_dot2 over [ext[i], ext[n + i]) is the sum
   over the whole row: the groups left out add 0·x to each partial sum,
   which leaves every partial sum as it was (none is −0: each starts at
   +0, and x + y is −0 only for x = y = −0). */
static inline void band_ops_row_extents(int n, int w, const double *a1, const double *a2, int *ext)
{
    for (int i = 0; i < n; i++) {
        int lo = -1, hi = 0;
        for (int c = 0; c < w; c++)
            if (a1[(size_t)i * w + c] != 0.0 || a2[(size_t)i * w + c] != 0.0) {
                if (lo < 0) lo = c & ~3;
                hi = (c + 4) & ~3;
            }
        ext[i] = lo < 0 ? 0 : lo, ext[n + i] = hi;
    }
}

/* A dgbtrf factorisation rearranged for the solves of the time loop: L's
   k multipliers a column, U compact with its actual superdiagonals ku (k
   without row interchanges, up to 2k with), U's diagonal as reciprocals,
   0-based pivots.  l: k·n, u: (2k + 1)·n, rd, piv: n entries; ext: 2n,
   each column's extent: ext[j] the last of L's multipliers in column j
   that is not zero (1 … k, 0: none), ext[n + j] the highest of U's
   superdiagonals there that is not zero (0 … ku).  A band wider than most
   of its columns (a model of several rotors: the dual rotor's k = 11
   holds 41 % of U's entries and half of L's nonzero) is then solved over
   its columns' own extents. */
typedef struct band_ops_split {
    int n, k, ku, pivoted;
    double *l, *u, *rd;
    int *piv, *ext;
} band_ops_split;

static inline void band_ops_split_lu(int ld, const double *lu, const int *ipiv, band_ops_split *f)
{
    int n = f->n, k = f->k, kd = 2 * k, ku = 0;
    for (int j = 0; j < n; j++)
        for (int d = kd < j ? kd : j; d > ku; d--)
            if (lu[(kd - d) + (size_t)j * ld] != 0.0) { /* U(j − d, j) */
                ku = d;
                break;
            }
    f->ku = ku, f->pivoted = 0;
    for (int j = 0; j < n; j++) {
        f->piv[j] = ipiv[j] - 1;
        if (f->piv[j] != j) f->pivoted = 1;
        for (int i = 1; i <= k; i++)
            f->l[(i - 1) + (size_t)j * k] = j + i < n ? lu[(kd + i) + (size_t)j * ld] : 0.0;
        for (int d = 0; d <= ku; d++)
            f->u[(ku - d) + (size_t)j * (ku + 1)] = d <= j ? lu[(kd - d) + (size_t)j * ld] : 0.0;
        f->rd[j] = 1.0 / lu[kd + (size_t)j * ld];
    }
    for (int j = 0; j < n; j++) {
        int el = 0, eu = 0;
        for (int i = k < n - 1 - j ? k : n - 1 - j; i >= 1 && !el; i--)
            if (f->l[(i - 1) + (size_t)j * k] != 0.0) el = i;
        for (int d = ku < j ? ku : j; d >= 1 && !eu; d--)
            if (f->u[(ku - d) + (size_t)j * (ku + 1)] != 0.0) eu = d;
        f->ext[j] = el, f->ext[n + j] = eu;
    }
}

/* Solve A x = b in place with a split factorisation.  Both sweeps are
   chains (each unknown needs the one before), so their speed is the latency
   of a link: the next unknown is updated first and carried in a register,
   then the rest of the column; U's diagonal is applied as a product.  The
   column updates stay scalar: their window slides by one entry a column,
   so vector loads would straddle the last column's stores.  Each column
   is updated over its extent (band_ops_split.ext) only: the entries left
   out are exact zeros, whose update b − 0·t is b for every b but −0, and
   no entry is −0 before it is final (a right-hand side that has none
   gets none: x − y is −0 only for x = −0), so the numbers are those of
   the whole band's loops. */
static inline void band_ops_solve_split(const band_ops_split *f, double *restrict b)
{
    const int n = f->n, k = f->k, ku = f->ku;
    const double *restrict l = f->l, *restrict u = f->u, *restrict rd = f->rd;
    double bj = b[0];
    for (int j = 0; k > 0 && j < n - 1; j++) { /* L, with the interchanges */
        if (f->pivoted) {
            int p = f->piv[j];
            if (p != j) { /* p > j: b[p] in memory is current */
                double t = b[p];
                b[p] = bj, bj = t;
            }
        }
        b[j] = bj;
        const double *restrict col = l + (size_t)j * k; /* col[i − 1] = L(j + i, j) */
        int lm = f->ext[j];                             /* ≤ min(k, n − 1 − j) */
        double next = b[j + 1] - col[0] * bj;
        for (int i = 2; i <= lm; i++) b[j + i] -= col[i - 1] * bj;
        bj = next;
    }
    if (k > 0 && n > 0) b[n - 1] = bj;
    bj = n > 0 ? b[n - 1] : 0.0;
    for (int j = n - 1; j >= 0; j--) {                                  /* U */
        const double *restrict col = u + (size_t)j * (ku + 1) + ku - j; /* col[i] = U(i, j) */
        double t = bj * rd[j];
        b[j] = t;
        if (j == 0) break;
        if (ku == 0) {
            bj = b[j - 1];
            continue;
        }
        int lo = j - f->ext[n + j]; /* ≥ max(j − ku, 0) */
        bj = b[j - 1] - col[j - 1] * t;
        for (int i = lo; i < j - 1; i++) b[i] -= col[i] * t;
    }
}

/* m = Σ c_i x_i over band arrays of len entries (terms with c_i = 0 skipped). */
static inline void band_ops_combine(size_t len, double *m, int count, const double *c,
                                    const double *const *x)
{
    memset(m, 0, len * sizeof *m);
    for (int t = 0; t < count; t++) {
        if (c[t] == 0.0) continue;
        const double *src = x[t];
        double ct = c[t];
        for (size_t i = 0; i < len; i++) m[i] += ct * src[i];
    }
}

enum { BAND_OPS_MAX_ROTORS = 64 }; /* IR_MAX_ROTORS */

/* D = C + Σ_r w_r G_r over band arrays of len entries: the damping with the
   gyroscopic matrices (per rad/s) of the nrot rotors at their speeds w
   (those at rest skipped).  The interpreter's RK integrators
   (runtime/tsys.c) and the Newmark core both form it here. */
static inline void band_ops_speed_damping(size_t len, const double *C, int nrot,
                                          const double *const *G, const double *w, double *D)
{
    WHIRL_ASSERT(nrot >= 0 && nrot <= BAND_OPS_MAX_ROTORS, "at most IR_MAX_ROTORS rotors");
    double coef[BAND_OPS_MAX_ROTORS + 1];
    const double *mats[BAND_OPS_MAX_ROTORS + 1];
    int nt = 0;
    coef[nt] = 1.0, mats[nt++] = C;
    for (int r = 0; r < nrot && r < BAND_OPS_MAX_ROTORS; r++)
        if (w[r] != 0.0) coef[nt] = w[r], mats[nt++] = G[r];
    band_ops_combine(len, D, nt, coef, mats);
}

/* The stiffness Ω̇ K_st of a rotor's polar inertia when its speed changes
   (docs/physics.md §8), from its gyroscopic matrix G (per rad/s), into
   Kst (ld × n, per rad/s²): the entries of G whose row is a DOF of the
   y–z plane (y, θx: plane 2) and whose column one of the x–z plane (x,
   θy: plane 1), plane[i] saying which (0: neither).  Returns a bound of
   ‖M⁻¹Kst‖ (row sums over M's diagonal) for the drift estimate. */
static inline double band_ops_accel_stiffness(int n, int k, int ld, const double *G,
                                              const unsigned char *plane, const double *M,
                                              double *Kst)
{
    memset(Kst, 0, (size_t)ld * n * sizeof *Kst);
    double rate = 0;
    for (int i = 0; i < n; i++) {
        if (plane[i] != 2) continue;
        double row = 0;
        for (int j = i - k < 0 ? 0 : i - k; j <= i + k && j < n; j++) {
            if (plane[j] != 1) continue;
            size_t at = (size_t)(2 * k + i - j) + (size_t)j * ld;
            Kst[at] = G[at];
            row += fabs(G[at]);
        }
        double m = M[(size_t)2 * k + (size_t)i * ld];
        if (row > 0 && m > 0) rate = fmax(rate, row / m);
    }
    return rate;
}

/* The static deflection K q = f of a run's start, the DOFs hold[0..nhold)
   held at zero: K is copied into work (ld × n) and factorised there by
   factor(ctx, work, ipiv) (0: done), then q0 solved.  Returns 0, or −1
   when K is singular (q0 zero).  The interpreter factorises with LAPACK,
   a generated solver with its baked factorisations. */
static inline int band_ops_static(int n, int k, int ld, const double *K, const double *f,
                                  const int *hold, int nhold,
                                  int (*factor)(void *ctx, double *a, int *ipiv), void *ctx,
                                  double *work, int *ipiv, double *q0)
{
    memset(q0, 0, (size_t)n * sizeof *q0);
    memcpy(work, K, (size_t)ld * n * sizeof *work);
    for (int i = 0; i < nhold; i++) band_ops_hold(n, k, ld, work, hold[i]);
    double top = 0;
    for (size_t i = 0; i < (size_t)ld * n; i++) top = fmax(top, fabs(work[i]));
    if (factor(ctx, work, ipiv) != 0) return -1;
    /* a rotor that only nonlinear elements hold (a shaft in journal
       bearings): K is singular but for round-off, which would make a
       pivot of ~1e-16 ‖K‖ and a start of nonsense; no linear support is
       ever 1e-11 of the stiffest */
    for (int j = 0; j < n; j++)
        if (!(fabs(work[(size_t)j * ld + 2 * k]) > 1e-11 * top)) return -1;
    memcpy(q0, f, (size_t)n * sizeof *q0);
    for (int i = 0; i < nhold; i++) q0[hold[i]] = 0.0;
    band_ops_solve(n, k, ld, work, ipiv, q0);
    return 0;
}

#endif
