/*
 * reduce.c — the reduced system of a transient or sweep: basis, projected
 * matrices and loads, renumbered forces and elements (reduce.h).
 */
#include "runtime/reduce.h"

#include "runtime/assemble.h"
#include "runtime/laws/excite.h"
#include "runtime/numerics/band_ops.h"
#include "runtime/numerics/dense_product.h"

#include <cblas.h>
#include <complex.h>
#include "runtime/la_guard.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IDX(i, j, ld) ((size_t)(j) * (size_t)(ld) + (size_t)(i))

/* What the reduction does not cover, or NULL. */
static const char *not_covered(const ts_system *s)
{
    if (s->man) return "a maneuver";
    if (s->nspin > 0) return "a free spin (speed from torques)";
    if (s->nframe > 0 || s->nhold > 0)
        return "twist or axial DOFs that nothing holds (rigid-body motion)";
    if (s->ev.nact > 0) return "events";
    if (asm_model_varies(s->ir)) return "bearings whose coefficients vary with speed";
    return NULL;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* The boundary DOFs: the elements', the unbalances' and the forces'. */
static int boundary(const ts_system *s, int *bdof)
{
    int nb = 0;
    for (int i = 0; i < s->nl.ns; i++) bdof[nb++] = s->nl.S[i];
    for (int u = 0; u < s->nub; u++) {
        if (s->ub[u].dx >= 0) bdof[nb++] = s->ub[u].dx;
        if (s->ub[u].dy >= 0) bdof[nb++] = s->ub[u].dy;
    }
    for (int f = 0; f < s->nforces; f++)
        for (int j = 0; j < s->forces[f].ndof; j++)
            if (s->forces[f].dof[j] >= 0) bdof[nb++] = s->forces[f].dof[j];
    qsort(bdof, (size_t)nb, sizeof *bdof, cmp_int);
    int k = 0;
    for (int i = 0; i < nb; i++)
        if (k == 0 || bdof[i] != bdof[k - 1]) bdof[k++] = bdof[i];
    return k;
}

/* Symmetric part of a band matrix, dense column-major. */
static void sym_dense(const band_mat *m, double *A)
{
    int n = m->n;
    band_to_dense(m, A);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < j; i++) {
            double v = 0.5 * (A[IDX(i, j, n)] + A[IDX(j, i, n)]);
            A[IDX(i, j, n)] = A[IDX(j, i, n)] = v;
        }
}

/* The symmetric part of band matrix A's rows and columns idx (n of them),
   dense n × n column-major. */
static void sym_dense_at(const band_mat *A, const int *idx, int n, double *D)
{
    for (int j = 0; j < n; j++)
        for (int i = 0; i <= j; i++) {
            int r = idx[i], c = idx[j];
            double v = abs(r - c) <= A->k ? 0.5 * (band_get(A, r, c) + band_get(A, c, r)) : 0.0;
            D[IDX(i, j, n)] = D[IDX(j, i, n)] = v;
        }
}

/* The lowest m eigenpairs of the symmetric pencil (K, M), dense n × n
   column-major (both overwritten; only their upper triangles read), by
   LAPACK's steps of dsygvx with two of them replaced: M = UᵀU (dpotrf),
   C = U⁻ᵀ K U⁻¹ by two triangular solves (BLAS-3 dtrsm, where dsygvx's
   dsygst runs its level-2 dsygs2 at these sizes), C's tridiagonal form
   (dsytrd), the m lowest pairs of it by MRRR (dstemr, where dsygvx
   bisects and inverse-iterates: dstebz, dstein), back to C's and then to
   the pencil's vectors Z = U⁻¹ Y (dormtr, dtrsm), M-orthonormal; all
   under the LAPACK lock (runtime/la_guard.h: the BLAS calls too).  w: n
   entries; work: 3n.  0; −1 if M is not positive definite (dpotrf); −2
   if a later step failed (MRRR on a tight cluster: the caller retries). */
static int pencil_lowest(int n, int m, double *K, double *M, double *w, double *Z, double *work)
{
    double *d = work, *e = d + n, *tau = e + n;
    lapack_int found = 0, *isuppz = (lapack_int *)malloc(((size_t)2 * m + 1) * sizeof *isuppz);
    lapack_logical tryrac = 1;
    int rc = -1;
    la_enter();
    if (!isuppz || LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', n, M, n) != 0) goto done;
    rc = -2;
    cblas_dtrsm(CblasColMajor, CblasLeft, CblasUpper, CblasTrans, CblasNonUnit, n, n, 1.0, M, n, K,
                n);
    cblas_dtrsm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, n, n, 1.0, M, n,
                K, n);
    if (LAPACKE_dsytrd(LAPACK_COL_MAJOR, 'U', n, K, n, d, e, tau) != 0 ||
        LAPACKE_dstemr(LAPACK_COL_MAJOR, 'V', 'I', n, d, e, 0, 0, 1, m, &found, w, Z, n, m, isuppz,
                       &tryrac) != 0 ||
        found != m || LAPACKE_dormtr(LAPACK_COL_MAJOR, 'L', 'U', 'N', n, m, K, n, tau, Z, n) != 0)
        goto done;
    cblas_dtrsm(CblasColMajor, CblasLeft, CblasUpper, CblasNoTrans, CblasNonUnit, n, m, 1.0, M, n,
                Z, n);
    rc = 0;
done:
    la_leave();
    free(isuppz);
    return rc;
}

/* The lowest m eigenpairs of the symmetric parts of K and M at DOFs idx
   (n of them): w[k] = √λ_k, M-orthonormal modes in Z (n × m), dense
   (pencil_lowest: 8.0 M instructions to dsygvx's 10.1 M for the two
   97-DOF planes of models/dual_rotor_rub.rotor's interior, callgrind;
   docs/performance.md, "Model reduction").  Measured against the band
   solver dsbgvx on the 194 interior DOFs of models/dual_rotor_rub.rotor: dsbgvx took 37 M
   instructions a solve to dsygvx's 18 M (callgrind; the band reduction's
   rotations update an n × n Q), and shift-invert Lanczos (ARPACK) sees a
   rotor's x and y modes as double eigenvalues, which one Krylov space
   finds one direction of (runtime/arnoldi.c).  Where a step after M's
   Cholesky factor fails (dstemr can on tight clusters), dsygvx (bisection
   and inverse iteration) solves it again from the matrices; WHIRL_EIGEN=
   dsygvx in the environment takes that path at once, for the test that
   checks it (validation_reduce).  w: n entries (dsygvx writes them all).
   0, or −1. */
static int lowest_modes_dense(const band_mat *K, const band_mat *M, const int *idx, int n, int m,
                              double *w, double *Z)
{
    if (m == 0) return 0;
    double *Kd = malloc((size_t)n * n * sizeof *Kd), *Md = malloc((size_t)n * n * sizeof *Md);
    double *work = malloc((3 * (size_t)n + 1) * sizeof *work);
    const char *e = getenv("WHIRL_EIGEN");
    int rc = -1;
    if (Kd && Md && work) {
        sym_dense_at(K, idx, n, Kd), sym_dense_at(M, idx, n, Md);
        rc = e && !strcmp(e, "dsygvx") ? -2 : pencil_lowest(n, m, Kd, Md, w, Z, work);
    }
    lapack_int found = 0, *ifail = rc == -2 ? malloc((size_t)n * sizeof *ifail) : NULL;
    if (ifail) { /* pencil_lowest overwrote Kd and Md */
        sym_dense_at(K, idx, n, Kd), sym_dense_at(M, idx, n, Md);
        rc = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', n, Kd, n, Md, n, 0, 0, 1, m, 0.0,
                            &found, w, Z, n, ifail) != 0 ||
                     found != m
                 ? -1
                 : 0;
    }
    free(ifail);
    free(Kd), free(Md), free(work);
    for (int j = 0; rc == 0 && j < m; j++) w[j] = sqrt(fmax(w[j], 0));
    return rc;
}

/* The bending plane of each DOF (n entries): 1 the x–z plane (u_x, θ_y),
   2 the y–z plane (u_y, θ_x), 0 the others (axial, twist). */
static void dof_planes(const ts_system *s, unsigned char *plane)
{
    memset(plane, 0, (size_t)s->n);
    for (int i = 0; i < s->ir->nnodes; i++) {
        const int *d = s->ir->nodes[i].dof;
        if (d[IR_UX] >= 0) plane[d[IR_UX]] = 1;
        if (d[IR_RY] >= 0) plane[d[IR_RY]] = 1;
        if (d[IR_UY] >= 0) plane[d[IR_UY]] = 2;
        if (d[IR_RX] >= 0) plane[d[IR_RX]] = 2;
    }
}

/* Do the symmetric parts of K and M (the basis' matrices) couple no two
   of DOFs idx (increasing) in different planes?  (A bearing's kxy = −kyx
   is all in the skew part.) */
static int planes_apart(const band_mat *K, const band_mat *M, const int *idx, int n,
                        const unsigned char *plane)
{
    int k = K->k > M->k ? K->k : M->k;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n && idx[j] - idx[i] <= k; j++) {
            int r = idx[i], c = idx[j];
            if (plane[r] == plane[c]) continue;
            if (c - r <= K->k && band_get(K, r, c) + band_get(K, c, r) != 0) return 0;
            if (c - r <= M->k && band_get(M, r, c) + band_get(M, c, r) != 0) return 0;
        }
    return 1;
}

/* lowest_modes_dense's pairs, by plane when K and M leave the planes apart
   (no cross-coupled bearing or seal, as a rotor usually is): then the
   pencil is block diagonal, its eigenpairs are the blocks', and each
   block is solved alone — three dense solves of about n/2 instead of one
   of n, a quarter of the work (dsygvx is O(n³)), and a rotor's x and y
   modes, equal in frequency when its supports are isotropic, come one
   from each plane instead of as an arbitrary pair of one double
   eigenvalue.  Merged by frequency, the x–z plane's first at a tie.
   plane: dof_planes's; 0, or −1. */
static int lowest_modes(const band_mat *K, const band_mat *M, const unsigned char *plane,
                        const int *idx, int n, int m, double *w, double *Z)
{
    if (m == 0) return 0;
    if (!planes_apart(K, M, idx, n, plane)) return lowest_modes_dense(K, M, idx, n, m, w, Z);
    int *gidx = malloc(((size_t)n + 1) * sizeof *gidx),
        *pos = malloc(((size_t)n + 1) * sizeof *pos);
    double *gw = malloc(((size_t)n + 1) * sizeof *gw); /* dsygvx writes a group's ng */
    double *gz = malloc(((size_t)n * m + 1) * sizeof *gz);
    int rc = -1, ng[3] = {0, 0, 0}, want[3], at[3] = {0, 0, 0}, off[3];
    if (!gidx || !pos || !gw || !gz) goto done;
    for (int i = 0; i < n; i++) ng[plane[idx[i]] % 3]++;
    off[0] = 0, off[1] = ng[0], off[2] = ng[0] + ng[1];
    for (int g = 0, k = 0; g < 3; g++)
        for (int i = 0; i < n; i++)
            if (plane[idx[i]] % 3 == g) gidx[k] = idx[i], pos[k++] = i;
    size_t zoff[3], z = 0;
    for (int g = 0; g < 3; g++) {
        want[g] = ng[g] < m ? ng[g] : m;
        zoff[g] = z, z += (size_t)ng[g] * want[g];
        if (lowest_modes_dense(K, M, gidx + off[g], ng[g], want[g], gw + off[g], gz + zoff[g]))
            goto done;
    }
    memset(Z, 0, (size_t)n * m * sizeof *Z);
    for (int j = 0; j < m; j++) { /* the lowest left of the three, the x–z plane's at a tie */
        int best = -1;
        for (int g = 0; g < 3; g++)
            if (at[g] < want[g] && (best < 0 || gw[off[g] + at[g]] < gw[off[best] + at[best]] ||
                                    (gw[off[g] + at[g]] == gw[off[best] + at[best]] && g == 1)))
                best = g;
        if (best < 0) goto done;
        w[j] = gw[off[best] + at[best]];
        const double *v = gz + zoff[best] + (size_t)at[best] * ng[best];
        for (int i = 0; i < ng[best]; i++) Z[IDX(pos[off[best] + i], j, n)] = v[i];
        at[best]++;
    }
    rc = 0;
done:
    free(gidx), free(pos), free(gw), free(gz);
    return rc;
}

/* Dense Tᵀ A T (nr × nr) of a band matrix A: A T column by column (band
   products), then Tᵀ (A T) in one BLAS dgemm.  AT: n × nr. */
static int project(const band_mat *A, const double *T, int nr, double *out, double *AT)
{
    int n = A->n;
    for (int j = 0; j < nr; j++) band_matvec(A, 1.0, &T[IDX(0, j, n)], 0.0, &AT[IDX(0, j, n)]);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, nr, nr, n, 1.0, T, n, AT, n, 0.0, out, nr);
    return 0;
}

static band_mat *project_band(const band_mat *A, const double *T, int nr, double *dense,
                              double *col)
{
    band_mat *r = band_create(nr, nr > 1 ? nr - 1 : 0);
    if (!r) return NULL;
    project(A, T, nr, dense, col);
    band_from_dense(r, dense);
    return r;
}

/* X (n × m) → X Y with Yᵀ XᵀMX Y = I, Yᵀ XᵀKX Y diagonal (K, M the
   symmetric parts, dense n × n, kept): the same span, M-orthonormal, so
   that many modes stay well conditioned.  work: n·m.  0, or −1. */
static int conditioned(int n, int m, const double *K, const double *M, double *X, double *work)
{
    double *Kx = malloc(((size_t)m * m + 1) * sizeof *Kx),
           *Mx = malloc(((size_t)m * m + 1) * sizeof *Mx);
    double *lam = malloc(((size_t)m + 1) * sizeof *lam),
           *col = malloc(((size_t)n + 1) * sizeof *col);
    int rc = -1;
    if (!Kx || !Mx || !lam || !col) goto done;
    for (int pass = 0; pass < 2; pass++) {
        const double *A = pass ? M : K;
        double *out = pass ? Mx : Kx;
        for (int j = 0; j < m; j++) {
            for (int i = 0; i < n; i++) {
                double v = 0;
                for (int k = 0; k < n; k++) v += A[IDX(i, k, n)] * X[IDX(k, j, n)];
                col[i] = v;
            }
            for (int i = 0; i < m; i++) {
                double v = 0;
                for (int k = 0; k < n; k++) v += X[IDX(k, i, n)] * col[k];
                out[IDX(i, j, m)] = v;
            }
        }
    }
    if (LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'U', m, Kx, m, Mx, m, lam) != 0) goto done;
    for (int j = 0; j < m; j++)
        for (int i = 0; i < n; i++) {
            double v = 0;
            for (int k = 0; k < m; k++) v += X[IDX(i, k, n)] * Kx[IDX(k, j, m)];
            work[IDX(i, j, n)] = v;
        }
    memcpy(X, work, (size_t)n * m * sizeof *X);
    rc = 0;
done:
    free(Kx), free(Mx), free(lam), free(col);
    return rc;
}

/* The constraint modes Ψ (ni × nb): K_ii Ψ = −K_ib, the boundary's static
   responses, by one band LU of K_ii (its band within K's: the interior DOFs
   in is increasing).  0, or −1 (K_ii singular or out of memory). */
static int constraint_modes(const band_mat *K, const int *in, int ni, const int *bdof, int nb,
                            double *Psi)
{
    if (ni == 0 || nb == 0) return 0;
    int k = K->k < ni - 1 ? K->k : ni - 1, ld = 3 * k + 1;
    double *ab = calloc((size_t)ld * ni, sizeof *ab);
    lapack_int *ipiv = malloc((size_t)ni * sizeof *ipiv);
    int rc = -1;
    if (ab && ipiv) {
        for (int j = 0; j < ni; j++)
            for (int i = j - k < 0 ? 0 : j - k; i <= j + k && i < ni; i++)
                if (abs(in[i] - in[j]) <= K->k)
                    ab[(size_t)(2 * k + i - j) + (size_t)j * ld] = band_get(K, in[i], in[j]);
        for (int j = 0; j < nb; j++)
            for (int i = 0; i < ni; i++)
                Psi[IDX(i, j, ni)] =
                    abs(in[i] - bdof[j]) <= K->k ? -band_get(K, in[i], bdof[j]) : 0;
        rc = LAPACKE_dgbsv(LAPACK_COL_MAJOR, ni, k, k, nb, ab, ld, ipiv, Psi, ni) ? -1 : 0;
    }
    free(ab), free(ipiv);
    return rc;
}

/* The basis T = [Ψ X] (n × nr, boundary columns first); 0, or −1 with a
   message. */
static int make_basis(const ts_system *s, rd_basis *b, char *err, size_t errsize)
{
    int n = s->n, nb = b->nb, ni = n - nb, nm = b->nm;
    int *isb = calloc((size_t)n + 1, sizeof *isb), *in = malloc(((size_t)ni + 1) * sizeof *in);
    int *all = malloc(((size_t)n + 1) * sizeof *all);
    double *Psi = malloc(((size_t)ni * nb + 1) * sizeof *Psi);
    double *Z = malloc(((size_t)n * (nm + 1) + 1) * sizeof *Z);
    double *w = malloc(((size_t)n + 1) * sizeof *w);
    double *Ks = NULL, *Ms = NULL;
    unsigned char *plane = malloc((size_t)n + 1);
    int rc = -1;
    if (!isb || !in || !all || !Psi || !Z || !w || !plane) {
        snprintf(err, errsize, "out of memory for the reduced model");
        goto done;
    }
    dof_planes(s, plane);
    for (int k = 0; k < nb; k++) isb[b->bdof[k]] = 1;
    for (int i = 0, k = 0; i < n; i++) {
        all[i] = i;
        if (!isb[i]) in[k++] = i;
    }
    if (constraint_modes(s->K, in, ni, b->bdof, nb, Psi)) {
        snprintf(err, errsize,
                 "the reduction's constraint modes need a stiffness that holds the interior DOFs "
                 "with the boundary DOFs fixed (K_ii is singular)");
        goto done;
    }
    if (b->method == IR_REDUCE_CB) { /* fixed-interface modes */
        if (lowest_modes(s->K, s->M, plane, in, ni, nm < ni ? nm + 1 : nm, w, Z)) goto eig;
        b->w_next = nm < ni ? w[nm] : 0;
        for (int k = 0; k < nm; k++) {
            double *t = &b->T[IDX(0, nb + k, n)];
            for (int i = 0; i < ni; i++) t[in[i]] = Z[IDX(i, k, ni)];
        }
    } else { /* free modes, their boundary part taken out through Ψ */
        int want = nm < n ? nm + 1 : nm;
        if (lowest_modes(s->K, s->M, plane, all, n, want, w, Z)) goto eig;
        b->w_next = nm < n ? w[nm] : 0;
        for (int k = 0; k < nm; k++) {
            double *t = &b->T[IDX(0, nb + k, n)], *z = &Z[IDX(0, k, n)];
            for (int i = 0; i < ni; i++) {
                double v = z[in[i]];
                for (int j = 0; j < nb; j++) v -= Psi[IDX(i, j, ni)] * z[b->bdof[j]];
                t[in[i]] = v;
            }
        }
    }
    memcpy(b->w_modes, w, (size_t)nm * sizeof *w);
    if (b->method == IR_REDUCE_MODES) {
        Ks = malloc((size_t)n * n * sizeof *Ks), Ms = malloc((size_t)n * n * sizeof *Ms);
        if (!Ks || !Ms) {
            snprintf(err, errsize, "out of memory for the reduced model");
            goto done;
        }
        sym_dense(s->K, Ks), sym_dense(s->M, Ms);
        if (conditioned(n, nm, Ks, Ms, &b->T[IDX(0, nb, n)], Z)) {
            snprintf(err, errsize,
                     "the %d free modes kept are dependent once their boundary part is taken "
                     "out; keep fewer modes, or use 'reduce craig_bampton'",
                     nm);
            goto done;
        }
    }
    for (int j = 0; j < nb; j++) {
        double *t = &b->T[IDX(0, j, n)];
        t[b->bdof[j]] = 1;
        for (int i = 0; i < ni; i++) t[in[i]] = Psi[IDX(i, j, ni)];
    }
    rc = 0;
    goto done;
eig:
    snprintf(err, errsize,
             "the reduction's eigen-solve failed (a DOF without mass, or a mass matrix that is "
             "not positive definite)");
done:
    free(isb), free(in), free(all), free(Ks), free(Ms), free(Psi), free(Z), free(w), free(plane);
    return rc;
}

static int factor_lu(void *ctx, double *a, int *ipiv)
{
    const ts_system *r = ctx;
    band_mat m = {.n = r->n, .k = r->k, .ld = r->K->ld, .a = a};
    return band_lu(&m, ipiv);
}

/* The reduced gravity load, static state and its error against the full:
   K_r q = T^T f_g plus the couplings' mean moments, solved as ts_build and
   a generated solver's start solve it (band_ops_static), so that both back
   ends start from the same numbers.  After renumber (the forces' DOFs). */
static int reduced_statics(const ts_system *s, ts_system *r, rd_basis *b)
{
    int n = s->n, nr = b->nr;
    r->fgrav = calloc((size_t)nr + 1, sizeof *r->fgrav);
    r->q_static = calloc((size_t)nr + 1, sizeof *r->q_static);
    double *f0 = calloc((size_t)nr + 1, sizeof *f0);
    double *work = malloc(((size_t)r->K->ld * nr + 1) * sizeof *work);
    int *ipiv = malloc(((size_t)nr + 1) * sizeof *ipiv);
    int rc = -1;
    if (!r->fgrav || !r->q_static || !f0 || !work || !ipiv) goto done;
    for (int j = 0; j < nr; j++)
        for (int k = 0; k < n; k++) r->fgrav[j] += b->T[IDX(k, j, n)] * s->fgrav[k];
    r->has_gravity = s->has_gravity;
    r->static_singular = s->static_singular;
    rc = 0;
    b->static_residual = 0;
    if (s->static_nonlinear) { /* the elements' equilibrium is not reduced: from zero, said */
        r->static_singular = 1;
        snprintf(r->static_why, sizeof r->static_why,
                 "a reduced model ('reduce') does not start from the nonlinear equilibrium yet");
        goto done;
    }
    memcpy(f0, r->fgrav, (size_t)nr * sizeof *f0);
    int moments = excite_mean_moments(r->forces, r->nforces, f0);
    if (!r->has_gravity && !moments) goto done;
    if (band_ops_static(nr, r->k, r->K->ld, r->K->a, f0, NULL, 0, factor_lu, r, work, ipiv,
                        r->q_static) != 0)
        r->static_singular = 1;
    double *q = b->scratch, e = 0, a = 0;
    rd_recover(b, r->q_static, q);
    for (int k = 0; k < n; k++) {
        double d = q[k] - s->q_static[k];
        e += d * d, a += s->q_static[k] * s->q_static[k];
    }
    b->static_residual = a > 0 ? sqrt(e / a) : 0;
done:
    free(f0), free(work), free(ipiv);
    return rc;
}

/* Loads and elements on the renumbered boundary DOFs. */
static int renumber(const ts_system *s, ts_system *r, const rd_basis *b, char *err, size_t errsize)
{
    int *map = malloc(((size_t)s->n + 1) * sizeof *map);
    if (!map) return snprintf(err, errsize, "out of memory for the reduced model"), -1;
    for (int i = 0; i < s->n; i++) map[i] = -1;
    for (int k = 0; k < b->nb; k++) map[b->bdof[k]] = k;
    r->ub = malloc(((size_t)s->nub + 1) * sizeof *r->ub);
    r->forces = malloc(((size_t)s->nforces + 1) * sizeof *r->forces);
    r->plane = calloc((size_t)b->nr + 1, 1);
    if (s->twist) r->twist = calloc((size_t)b->nr + 1, 1);
    int rc = -1;
    if (!r->ub || !r->forces || !r->plane || (s->twist && !r->twist) ||
        nl_build(s->ir, &r->nl, err, errsize))
        goto done;
    r->nub = s->nub, r->nforces = s->nforces;
    for (int u = 0; u < s->nub; u++) {
        r->ub[u] = s->ub[u];
        r->ub[u].dx = s->ub[u].dx >= 0 ? map[s->ub[u].dx] : -1;
        r->ub[u].dy = s->ub[u].dy >= 0 ? map[s->ub[u].dy] : -1;
    }
    for (int f = 0; f < s->nforces; f++) {
        r->forces[f] = s->forces[f];
        for (int j = 0; j < s->forces[f].ndof; j++)
            if (s->forces[f].dof[j] >= 0) r->forces[f].dof[j] = map[s->forces[f].dof[j]];
    }
    for (int e = 0; e < r->nl.count; e++)
        for (int j = 0; j < r->nl.el[e].ndof; j++) r->nl.el[e].dof[j] = map[r->nl.el[e].dof[j]];
    for (int i = 0; i < r->nl.ns; i++) r->nl.S[i] = map[r->nl.S[i]];
    for (int k = 0; k < b->nb; k++) {
        r->plane[k] = s->plane ? s->plane[b->bdof[k]] : 0;
        if (r->twist) r->twist[k] = s->twist[b->bdof[k]];
    }
    rc = 0;
done:
    free(map);
    return rc;
}

static int project_all(const ts_system *s, ts_system *r, const rd_basis *b, double *dense,
                       double *col)
{
    int nr = b->nr;
    if (!(r->M = project_band(s->M, b->T, nr, dense, col)) ||
        !(r->C = project_band(s->C, b->T, nr, dense, col)) ||
        !(r->K = project_band(s->K, b->T, nr, dense, col)))
        return -1;
    r->G = calloc((size_t)s->nrot + 1, sizeof *r->G);
    if (!r->G) return -1;
    for (int k = 0; k < s->nrot; k++)
        if (!(r->G[k] = project_band(s->G[k], b->T, nr, dense, col))) return -1;
    if (s->Kst) {
        r->Kst = calloc((size_t)s->nrot + 1, sizeof *r->Kst);
        r->kst_rate = calloc((size_t)s->nrot + 1, sizeof *r->kst_rate);
        if (!r->Kst || !r->kst_rate) return -1;
        for (int k = 0; k < s->nrot; k++) {
            if (!(r->Kst[k] = project_band(s->Kst[k], b->T, nr, dense, col))) return -1;
            r->kst_rate[k] = s->kst_rate[k];
        }
    }
    return 0;
}

/* Keep K's and M's band arrays as the basis' key (rd_build_like). */
static int keep_key(const ts_system *s, rd_basis *b)
{
    size_t len = (size_t)s->K->ld * s->n;
    if (s->M->k != s->K->k || s->M->ld != s->K->ld) return 0; /* no key: never reused */
    b->K0 = malloc(len * sizeof *b->K0 + 1), b->M0 = malloc(len * sizeof *b->M0 + 1);
    if (!b->K0 || !b->M0) return -1;
    memcpy(b->K0, s->K->a, len * sizeof *b->K0);
    memcpy(b->M0, s->M->a, len * sizeof *b->M0);
    b->kk = s->K->k, b->ld = s->K->ld;
    return 0;
}

/* The full C, G_r and K_st, the rest of the key, in order; their count
   (0 when one has another shape than K: no key). */
static int rest_mats(const ts_system *s, const band_mat **m)
{
    int n = 0;
    m[n++] = s->C;
    for (int r = 0; r < s->nrot; r++) m[n++] = s->G[r];
    for (int r = 0; s->Kst && r < s->nrot; r++) m[n++] = s->Kst[r];
    for (int i = 0; i < n; i++)
        if (!m[i] || m[i]->k != s->K->k || m[i]->ld != s->K->ld) return 0;
    return n;
}

/* The reduced M, C, K, G_r, K_st, in order (project_all's); their count. */
static int red_mats(const ts_system *r, band_mat **m)
{
    int n = 0;
    m[n++] = r->M, m[n++] = r->C, m[n++] = r->K;
    for (int k = 0; k < r->nrot; k++) m[n++] = r->G[k];
    for (int k = 0; r->Kst && k < r->nrot; k++) m[n++] = r->Kst[k];
    return n;
}

/* Keep the rest of the key (rest_mats, the unbalances) and r's projections
   (after keep_key).  0, or −1 when out of memory. */
static int keep_rest(const ts_system *s, const ts_system *r, rd_basis *b)
{
    const band_mat *m[2 * IR_MAX_ROTORS + 1];
    band_mat *p[2 * IR_MAX_ROTORS + 3];
    if (!b->K0 || s->nrot > IR_MAX_ROTORS) return 0;
    int nm = rest_mats(s, m), np = red_mats(r, p);
    if (nm == 0) return 0;
    size_t len = (size_t)b->ld * s->n, plen = (size_t)r->K->ld * r->n;
    b->rest0 = malloc((size_t)nm * len * sizeof *b->rest0 + 1);
    b->proj = malloc((size_t)np * plen * sizeof *b->proj + 1);
    b->ub0 = malloc(((size_t)s->nub + 1) * sizeof *b->ub0);
    if (!b->rest0 || !b->proj || !b->ub0) return -1;
    for (int i = 0; i < nm; i++) memcpy(b->rest0 + i * len, m[i]->a, len * sizeof *b->rest0);
    for (int i = 0; i < np; i++) memcpy(b->proj + i * plen, p[i]->a, plen * sizeof *b->proj);
    memcpy(b->ub0, s->ub, (size_t)s->nub * sizeof *b->ub0);
    b->nrest = nm, b->nub0 = s->nub, b->pld = r->K->ld;
    return 0;
}

/* Were like's projections made from the same C, G_r, K_st and unbalances
   as s has (like's basis the same: same_basis)? */
static int same_rest(const ts_system *s, const rd_basis *like)
{
    const band_mat *m[2 * IR_MAX_ROTORS + 1];
    if (!like->rest0 || s->nrot > IR_MAX_ROTORS || s->nub != like->nub0) return 0;
    int nm = rest_mats(s, m);
    if (nm != like->nrest) return 0;
    size_t len = (size_t)like->ld * s->n;
    for (int i = 0; i < nm; i++)
        if (memcmp(like->rest0 + i * len, m[i]->a, len * sizeof *like->rest0)) return 0;
    for (int u = 0; u < s->nub; u++) {
        const ts_unbalance *a = &s->ub[u], *c = &like->ub0[u];
        if (a->dx != c->dx || a->dy != c->dy || a->rotor != c->rotor || a->disk != c->disk ||
            memcmp(&a->me, &c->me, sizeof a->me) || memcmp(&a->phase, &c->phase, sizeof a->phase))
            return 0;
    }
    return 1;
}

/* project_all's matrices as like's projections (same_rest), and like's
   remembered harmonic error into b.  0, or −1 when out of memory. */
static int take_projections(const ts_system *s, ts_system *r, const rd_basis *like, rd_basis *b)
{
    int nr = b->nr, k = nr > 1 ? nr - 1 : 0;
    r->G = calloc((size_t)s->nrot + 1, sizeof *r->G);
    if (s->Kst) {
        r->Kst = calloc((size_t)s->nrot + 1, sizeof *r->Kst);
        r->kst_rate = calloc((size_t)s->nrot + 1, sizeof *r->kst_rate);
        if (!r->Kst || !r->kst_rate) return -1;
        for (int i = 0; i < s->nrot; i++) r->kst_rate[i] = s->kst_rate[i];
    }
    if (!r->G || !(r->M = band_create(nr, k)) || !(r->C = band_create(nr, k)) ||
        !(r->K = band_create(nr, k)))
        return -1;
    for (int i = 0; i < s->nrot; i++)
        if (!(r->G[i] = band_create(nr, k)) || (s->Kst && !(r->Kst[i] = band_create(nr, k))))
            return -1;
    band_mat *p[2 * IR_MAX_ROTORS + 3];
    int np = red_mats(r, p);
    size_t plen = (size_t)r->K->ld * nr;
    if (r->K->ld != like->pld) return -1;
    for (int i = 0; i < np; i++) memcpy(p[i]->a, like->proj + i * plen, plen * sizeof *like->proj);
    if (like->herr_known && rd_remember_harmonic(b, like->herr_nrot, like->herr_w, like->herr))
        return -1;
    return 0;
}

/* Was like made from the same K, M, boundary and modes as b is asked for? */
static int same_basis(const ts_system *s, const rd_basis *like, const rd_basis *b)
{
    if (!like || !like->K0 || like->method != b->method || like->asked != b->asked ||
        like->n != b->n || like->nb != b->nb || like->nm != b->nm || like->kk != s->K->k ||
        like->ld != s->K->ld || s->M->k != s->K->k || s->M->ld != s->K->ld)
        return 0;
    size_t len = (size_t)s->K->ld * s->n;
    return memcmp(like->bdof, b->bdof, (size_t)b->nb * sizeof *b->bdof) == 0 &&
           memcmp(like->K0, s->K->a, len * sizeof *like->K0) == 0 &&
           memcmp(like->M0, s->M->a, len * sizeof *like->M0) == 0;
}

int rd_build(const ts_system *s, int method, int nmodes, ts_system *r, rd_basis *b, char *err,
             size_t errsize)
{
    return rd_build_like(s, method, nmodes, NULL, r, b, err, errsize);
}

int rd_build_like(const ts_system *s, int method, int nmodes, const rd_basis *like, ts_system *r,
                  rd_basis *b, char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    memset(b, 0, sizeof *b);
    const char *why = not_covered(s);
    if (why) {
        snprintf(err, errsize, "'reduce' does not cover a model with %s; leave out 'reduce'", why);
        return -1;
    }
    int n = s->n;
    b->method = method, b->n = n, b->asked = nmodes;
    b->bdof = malloc(((size_t)n + 1) * sizeof *b->bdof);
    if (!b->bdof) return snprintf(err, errsize, "out of memory for the reduced model"), -1;
    b->nb = boundary(s, b->bdof);
    int room = n - b->nb; /* more modes than interior DOFs would be dependent */
    b->nm = nmodes < room ? nmodes : room;
    b->nr = b->nb + b->nm;
    int nr = b->nr;
    b->T = calloc((size_t)n * nr + 1, sizeof *b->T);
    b->w_modes = calloc((size_t)b->nm + 1, sizeof *b->w_modes);
    b->scratch = calloc(3 * (size_t)n + 1, sizeof *b->scratch);
    double *dense = malloc(((size_t)nr * nr + 1) * sizeof *dense);
    double *col = malloc(((size_t)n * nr + 1) * sizeof *col); /* A T, for the projections */
    int rc = -1;
    if (!b->T || !b->w_modes || !b->scratch || !dense || !col) {
        snprintf(err, errsize, "out of memory for the reduced model");
        goto done;
    }
    int same = same_basis(s, like, b), again = same && same_rest(s, like);
    if (same) { /* the eigen-solves' results, as they were */
        memcpy(b->T, like->T, (size_t)n * nr * sizeof *b->T);
        memcpy(b->w_modes, like->w_modes, (size_t)b->nm * sizeof *b->w_modes);
        b->w_next = like->w_next;
    } else if (make_basis(s, b, err, errsize)) {
        goto done;
    }
    r->ir = s->ir, r->n = nr, r->k = nr > 1 ? nr - 1 : 0, r->nrot = s->nrot;
    r->dense = 1; /* Tᵀ(·)T is dense: the Newmark step's dense path (newmark_core.h) */
    if (keep_key(s, b) ||
        (again ? take_projections(s, r, like, b) : project_all(s, r, b, dense, col)) ||
        keep_rest(s, r, b)) {
        snprintf(err, errsize, "out of memory for the reduced model");
        goto done;
    }
    if (renumber(s, r, b, err, errsize)) goto done;
    if (reduced_statics(s, r, b)) {
        snprintf(err, errsize, "out of memory for the reduced model");
        goto done;
    }
    rc = 0;
done:
    free(dense), free(col);
    if (rc) ts_free(r), rd_free(b);
    return rc;
}

static void flag_node(const ir_model *ir, int node, unsigned char *f)
{
    if (node < 0) return;
    for (int d = 0; d < IR_NLOCAL; d++)
        if (ir->nodes[node].dof[d] >= 0) f[ir->nodes[node].dof[d]] = 1;
}

void rd_flag_probes(const ir_model *ir, const ir_analysis *a, unsigned char *f)
{
    for (int p = 0; p < a->nprobes; p++) {
        const ir_probe *pr = &a->probes[p];
        if (pr->kind == IR_PROBE_STATION || pr->kind == IR_PROBE_SPEED) {
            flag_node(ir, pr->at.node, f);
        } else if (pr->kind == IR_PROBE_BEARING) {
            const ir_bearing *b = &ir->bearings[pr->index];
            flag_node(ir, b->node_a, f), flag_node(ir, b->node_b, f);
            flag_node(ir, b->pedestal_node, f);
        }
    }
}

/* The padded column length of the probes' rows: a multiple of 4. */
static int rows_padded(int nrows)
{
    return (nrows + 3) & ~3;
}

int rd_watch(rd_basis *b, const unsigned char *flags)
{
    int n = b->n, nr = b->nr, k = 0, np = rows_padded(n);
    free(b->rows), free(b->Trows), free(b->Tblk), free(b->rowq);
    b->rows = malloc(((size_t)n + 4) * sizeof *b->rows);
    b->Trows = malloc(((size_t)n * nr + 1) * sizeof *b->Trows);
    b->Tblk = calloc((size_t)np * nr + 1, sizeof *b->Tblk);
    b->rowq = malloc(((size_t)n + 1) * sizeof *b->rowq);
    if (!b->rows || !b->Trows || !b->Tblk || !b->rowq) return -1;
    for (int i = 0; i < n; i++)
        if (flags[i]) b->rows[k++] = i;
    b->nrows = k, np = rows_padded(k);
    for (int r = 0; r < k; r++)
        for (int j = 0; j < nr; j++) {
            double t = b->T[IDX(b->rows[r], j, n)];
            b->Trows[(size_t)r * nr + j] = t;
            b->Tblk[(size_t)j * np + r] = t;
        }
    return 0;
}

/* The rows by the reduced step's dense product (dense_product.h: AVX four
   rows an instruction where the processor has it), each summed in the
   columns' order as one row's loop would (a generated solver's, so the
   recovered motion is the same to the bit), then scattered to q. */
void rd_recover_rows(const rd_basis *b, const double *p, double *q)
{
    nmk_dense_product(b->nrows, rows_padded(b->nrows), b->nr, b->Tblk, p, b->rowq);
    for (int r = 0; r < b->nrows; r++) q[b->rows[r]] = b->rowq[r];
}

void rd_free(rd_basis *b)
{
    free(b->bdof), free(b->T), free(b->w_modes), free(b->scratch);
    free(b->rows), free(b->Trows), free(b->Tblk), free(b->rowq), free(b->K0), free(b->M0);
    free(b->rest0), free(b->proj), free(b->ub0), free(b->herr_w);
    memset(b, 0, sizeof *b);
}

void rd_recover(const rd_basis *b, const double *p, double *q)
{
    int n = b->n;
    memset(q, 0, (size_t)n * sizeof *q);
    for (int j = 0; j < b->nr; j++) {
        double pj = p[j];
        if (pj == 0) continue;
        const double *t = &b->T[IDX(0, j, n)];
        for (int i = 0; i < n; i++) q[i] += t[i] * pj;
    }
}

/* Z(Ω) = K − Ω²M + iΩ(C + Σ w_r G_r) in LAPACK's general band storage
   (k = the system's, ld = 3k + 1). */
static void dynamic_band(const ts_system *s, double W, const double *w, double complex *ab)
{
    int n = s->n, k = s->k, ld = 3 * k + 1;
    for (int j = 0; j < n; j++)
        for (int i = j - k < 0 ? 0 : j - k; i <= j + k && i < n; i++) {
            double d = band_get(s->C, i, j);
            for (int r = 0; r < s->nrot; r++) d += w[r] * band_get(s->G[r], i, j);
            ab[(size_t)(2 * k + i - j) + (size_t)j * ld] =
                band_get(s->K, i, j) - W * W * band_get(s->M, i, j) + I * W * d;
        }
}

/* x = Z⁻¹ f for rotor rot's unbalances at its speed, by a band solve;
   0, 1 none, or −1. */
static int harmonic(const ts_system *s, int rot, const double *w, double complex *x)
{
    int n = s->n, k = s->k, any = 0;
    double W = w[rot];
    memset(x, 0, (size_t)n * sizeof *x);
    for (int u = 0; u < s->nub; u++) {
        const ts_unbalance *ub = &s->ub[u];
        if (ub->rotor != rot || ub->me == 0) continue;
        double complex a = ub->me * W * W * cexp(I * ub->phase);
        if (ub->dx >= 0) x[ub->dx] += a;
        if (ub->dy >= 0) x[ub->dy] += -I * a;
        any = 1;
    }
    if (!any || W == 0) return 1;
    double complex *ab = calloc((size_t)(3 * k + 1) * n, sizeof *ab);
    lapack_int *ipiv = malloc(((size_t)n + 1) * sizeof *ipiv);
    int rc = -1;
    if (ab && ipiv) {
        dynamic_band(s, W, w, ab);
        rc = LAPACKE_zgbsv(LAPACK_COL_MAJOR, n, k, k, 1, (lapack_complex_double *)ab, 3 * k + 1,
                           ipiv, (lapack_complex_double *)x, n)
                 ? -1
                 : 0;
    }
    free(ab), free(ipiv);
    return rc;
}

int rd_remember_harmonic(rd_basis *b, int nrot, const double *w, double err)
{
    double *hw = malloc(((size_t)nrot + 1) * sizeof *hw);
    if (!hw) return -1;
    memcpy(hw, w, (size_t)nrot * sizeof *hw);
    free(b->herr_w);
    b->herr_w = hw, b->herr_nrot = nrot, b->herr = err, b->herr_known = 1;
    return 0;
}

double rd_harmonic_error(const ts_system *s, const ts_system *r, const rd_basis *b, const double *w)
{
    if (b->herr_known && b->herr_nrot == s->nrot &&
        memcmp(b->herr_w, w, (size_t)s->nrot * sizeof *w) == 0)
        return b->herr; /* the same system and basis (rd_build_like), the same speeds */
    int n = s->n, nr = b->nr;
    double complex *x = malloc((size_t)n * sizeof *x), *p = malloc((size_t)nr * sizeof *p);
    double worst = 0;
    if (!x || !p) return free(x), free(p), -1;
    for (int rot = 0; rot < s->nrot && worst >= 0; rot++) {
        int a = harmonic(s, rot, w, x);
        if (a == 1) continue;
        if (a < 0 || harmonic(r, rot, w, p) < 0) {
            worst = -1;
            break;
        }
        double e = 0, m = 0;
        for (int i = 0; i < n; i++) {
            double complex q = 0;
            for (int j = 0; j < nr; j++) q += b->T[IDX(i, j, n)] * p[j];
            double complex d = q - x[i];
            e += creal(d * conj(d)), m += creal(x[i] * conj(x[i]));
        }
        if (m > 0) worst = fmax(worst, sqrt(e / m));
    }
    free(x), free(p);
    return worst;
}
