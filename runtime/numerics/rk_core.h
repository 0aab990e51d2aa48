/*
 * rk_core.h — the arithmetic of the explicit Runge–Kutta methods on the
 * first-order form q̇ = v, M v̇ = f_ext + f_nl − K q − D(t) v (classic RK4
 * and Dormand–Prince 5(4) with dense output; runtime/rk.h has the
 * equations), written once for the interpreter (runtime/rk.c) and for
 * generated solvers (compiler/emit/gen/solver_rt.c).
 *
 * The system is the Newmark core's nmk_sys and nmk_mats (newmark_core.h):
 * sizes, band arrays and the callbacks for the rotors' speeds, the
 * external and the nonlinear forces and the band factorisation.  A
 * generated solver passes a constant nmk_sys, so the C compiler folds the
 * sizes and calls its kernels directly — the same operations in the same
 * order, hence the same numbers as the interpreter.  M is factorised once;
 * the time loop does not allocate.
 */
#ifndef WHIRL_KERNEL_RK_CORE_H
#define WHIRL_KERNEL_RK_CORE_H

#include "runtime/numerics/newmark_core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum rkc_method { RKC_RK4, RKC_DP54 } rkc_method;

typedef struct rkc_stats {
    long steps, rejected, evaluations;
    long triggers; /* conditional events that fired (y->watch), the first at trigger_t */
    double trigger_t;
} rkc_stats;

typedef struct rkc_state {
    nmk_mats mat;
    int method; /* rkc_method */
    double t, t0, h, rtol, atol, hmin;
    double vscale; /* the velocities' tolerance scale: the fastest rotor speed, at least 1 rad/s */
    int n2;        /* 2n */
    double *x;     /* [q; v] */
    rkc_stats stats;
    double t_last, h_last; /* the last accepted step, for dense output */
    /* workspace, allocated once */
    double *Mlu; /* M's band LU */
    int *ipiv;
    double *D, *wD; /* C + Σ w_r G_r at the speeds wD */
    int has_D;
    double *k[7], *xs, *xnew, *f, *fS, *rcont;
    double *w, *alpha, *theta, *ck;
    double *out; /* the elements' outputs at the last state checked for divergence */
    /* small models (rkc_small): M⁻¹, M⁻¹K, M⁻¹C, M⁻¹G_r and M⁻¹D at wD as
       dense n × n rows, and the right-hand side r = f + f_nl */
    int small;
    double *Mi, *MK, *MC, *MG, *MD, *r;
    /* the entries where M⁻¹, M⁻¹K or M⁻¹D may be nonzero, row by row: row i's
       are nzrow[i] … nzrow[i + 1] − 1, at column nz[k], index nzij[k] = i n + j */
    int *nz, *nzij, *nzrow;
    /* the speeds and f_ext at t_f from side_f (stages at the same time share them) */
    int has_f, side_f;
    double t_f;
    int fsal;   /* k[0] holds f(t, x) from the last step (DP54) */
    int beyond; /* the element whose law a stage went beyond */
} rkc_state;

/* Dormand & Prince (1980), RK5(4)7M. */
static const double rkc_C[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
static const double rkc_A[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
/* error: 5th-order minus embedded 4th-order weights */
static const double rkc_E[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                                -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
/* dense output (Hairer's DOPRI5) */
static const double rkc_D[7] = {-12715105075.0 / 11282082432.0,  0,
                                87487479700.0 / 32700410799.0,   -10690763975.0 / 1880347072.0,
                                701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0,
                                69997945.0 / 29380423.0};

/* Models of at most RKC_SMALL DOFs without a maneuver or the polar
   inertia's Ω̇ K_st take v̇ = M⁻¹(f + f_nl) − (M⁻¹K) q − (M⁻¹D) v from dense
   products formed once (M⁻¹D from M⁻¹C and M⁻¹G_r when the speeds move):
   three n-term dot products a row instead of two band products and a band
   solve (docs/performance.md).  The rounding differs from the band form's
   by a few ulps of each acceleration; both back ends take the same path. */
enum { RKC_SMALL = 24 };
static inline int rkc_small(const nmk_sys *y)
{
    return y->n <= RKC_SMALL && y->nxd == 0 && y->nxk == 0 && !y->kst;
}

static inline void rkc_free(rkc_state *s)
{
    double *bufs[] = {s->x,  s->Mlu,   s->D,  s->wD,    s->xs,    s->xnew, s->f,
                      s->fS, s->rcont, s->w,  s->alpha, s->theta, s->ck,   s->out,
                      s->Mi, s->MK,    s->MC, s->MG,    s->MD,    s->r};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    for (int i = 0; i < 7; i++) free(s->k[i]);
    free(s->ipiv);
    free(s->nz);
    free(s->nzij);
    free(s->nzrow);
    memset(s, 0, sizeof *s);
}

static inline int rkc_alloc(const nmk_sys *y, rkc_state *s)
{
    size_t n = (size_t)y->n, n2 = 2 * n, nr = (size_t)y->nrot + 1; /* + a maneuver's profile */
    s->x = nmk_vec(n2), s->xs = nmk_vec(n2), s->xnew = nmk_vec(n2), s->f = nmk_vec(n2);
    for (int i = 0; i < 7; i++) s->k[i] = nmk_vec(n2);
    s->Mlu = nmk_vec((size_t)y->ld * n), s->D = nmk_vec((size_t)y->ld * n);
    s->wD = nmk_vec(nr), s->w = nmk_vec(nr), s->alpha = nmk_vec(nr), s->theta = nmk_vec(nr);
    s->fS = nmk_vec((size_t)y->ns + 1), s->rcont = nmk_vec(5 * n2);
    s->ck = nmk_vec((size_t)y->nxk + 1);
    s->out = nmk_vec((size_t)y->nel * (size_t)y->nout + 1);
    s->ipiv = malloc((n ? n : 1) * sizeof *s->ipiv);
    int ok = s->x && s->xs && s->xnew && s->f && s->Mlu && s->D && s->wD && s->w && s->alpha &&
             s->theta && s->fS && s->rcont && s->ck && s->out && s->ipiv;
    for (int i = 0; i < 7; i++) ok = ok && s->k[i];
    if (ok && rkc_small(y)) {
        size_t nn = n * n;
        s->small = 1;
        s->Mi = nmk_vec(nn), s->MK = nmk_vec(nn), s->MC = nmk_vec(nn), s->MD = nmk_vec(nn);
        s->MG = nmk_vec(nn * (size_t)y->nrot), s->r = nmk_vec(n);
        s->nz = malloc((nn ? nn : 1) * sizeof *s->nz),
        s->nzij = malloc((nn ? nn : 1) * sizeof *s->nzij);
        s->nzrow = malloc((n + 1) * sizeof *s->nzrow);
        ok = s->Mi && s->MK && s->MC && s->MD && s->MG && s->r && s->nz && s->nzij && s->nzrow;
    }
    return ok ? 0 : -1;
}

/* X = M⁻¹ B into dense rows (n × n), B a band array (NULL: the identity),
   column by column through M's LU; col: n of scratch. */
static inline void rkc_solve_dense(const nmk_sys *y, const rkc_state *s, const double *B, double *X,
                                   double *col)
{
    int n = y->n, k = y->k, ld = y->ld;
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++)
            col[i] = !B                         ? (i == j)
                     : i - j <= k && j - i <= k ? B[(size_t)j * ld + 2 * k + i - j]
                                                : 0;
        band_ops_solve(n, k, ld, s->Mlu, s->ipiv, col);
        for (int i = 0; i < n; i++) X[(size_t)i * n + j] = col[i];
    }
}

/* The dense products of a small model, once M is factorised, and each
   row's columns where one of M⁻¹, M⁻¹K, M⁻¹C, M⁻¹G_r is nonzero (M⁻¹D's
   pattern whatever the speeds): the products skip the others, whose terms
   are 0 · x, so the sums are those of the full rows for finite motion. */
static inline void rkc_small_prepare(const nmk_sys *y, rkc_state *s)
{
    size_t n = (size_t)y->n, nn = n * n;
    rkc_solve_dense(y, s, NULL, s->Mi, s->r);
    rkc_solve_dense(y, s, s->mat.K, s->MK, s->r);
    rkc_solve_dense(y, s, s->mat.C, s->MC, s->r);
    for (int r = 0; r < y->nrot; r++) rkc_solve_dense(y, s, s->mat.G[r], s->MG + r * nn, s->r);
    int len = 0;
    for (size_t i = 0; i < n; i++) {
        s->nzrow[i] = len;
        for (size_t j = 0, ij = i * n + j; j < n; j++, ij++) {
            int any = s->Mi[ij] != 0 || s->MK[ij] != 0 || s->MC[ij] != 0;
            for (int r = 0; r < y->nrot; r++) any |= s->MG[r * nn + ij] != 0;
            if (any) s->nz[len] = (int)j, s->nzij[len++] = (int)ij;
        }
    }
    s->nzrow[n] = len;
}

/* M⁻¹D at the speeds w: M⁻¹C + Σ w_r M⁻¹G_r (rotors at rest skipped). */
static inline void rkc_small_damping(const nmk_sys *y, rkc_state *s, const double *w)
{
    size_t nn = (size_t)y->n * y->n;
    memcpy(s->MD, s->MC, nn * sizeof *s->MD);
    for (int r = 0; r < y->nrot; r++) {
        if (w[r] == 0.0) continue;
        const double *G = s->MG + r * nn;
        for (size_t i = 0; i < nn; i++) s->MD[i] += w[r] * G[i];
    }
}

/* v̇ of a small model from q, v and r = f + f_nl (rkc_small). */
static inline void rkc_small_accel(const nmk_sys *y, const rkc_state *s, const double *q,
                                   const double *v, double *acc)
{
    const double *mi = s->Mi, *mk = s->MK, *md = s->MD, *r = s->r;
    const int *nz = s->nz, *nzij = s->nzij, *nzrow = s->nzrow;
    for (int i = 0, k = 0; i < y->n; i++) {
        double a = 0;
        for (const int end = nzrow[i + 1]; k < end; k++) {
            const int j = nz[k], ij = nzij[k];
            a += mi[ij] * r[j] - mk[ij] * q[j] - md[ij] * v[j];
        }
        acc[i] = a;
    }
}

#ifdef WHIRL_GENERATED
/* A generated solver's v̇ of a small model, r = f + f_nl and the products
   of rkc_small_accel written out for its sizes and its matrices' nonzero
   pattern, reading s->f, s->fS, Mi, MK and MD (compiler/emit/emit_rk.c
   writes it in the model section, after this header): 1, or 0 where the
   model has none (the loops below).  The same sums in the same order,
   less terms that are exact zeros, so the same numbers for finite motion
   (docs/codegen.md). */
static inline int gen_rk_accel(const rkc_state *s, const double *q, const double *v, double *acc);
/* Its nonlinear forces: y->nonlinear's body inlined, without the
   acceleration and the Jacobians (the same code, so the same numbers). */
static inline int gen_rk_nonlinear(void *ctx, double t, const double *q, const double *v,
                                   const double *w, const double *al, const double *th, double *fS,
                                   double *out, int *bad);
#define rkc_written_accel(s, q, v, acc) gen_rk_accel(s, q, v, acc)
#define rkc_nonlinear(y, s, t, q, v, out, bad)                                                     \
    gen_rk_nonlinear((s)->mat.ctx, t, q, v, (s)->w, (s)->alpha, (s)->theta, (s)->fS, out, bad)
#else
#define rkc_written_accel(s, q, v, acc) 0
#define rkc_nonlinear(y, s, t, q, v, out, bad)                                                     \
    (y)->nonlinear((s)->mat.ctx, t, q, v, NULL, (s)->w, (s)->alpha, (s)->theta, (s)->fS, NULL,     \
                   NULL, NULL, out, bad)
#endif

/* The right-hand side of a small model (rkc_small) once the speeds and
   the external force are known: as rkc_rhs. */
static inline int rkc_rhs_small(const nmk_sys *y, rkc_state *s, double t, const double *q,
                                const double *v, double *dx, double *out)
{
    int n = y->n;
    if (!s->has_D || memcmp(s->wD, s->w, (size_t)y->nrot * sizeof *s->w) != 0) {
        rkc_small_damping(y, s, s->w);
        memcpy(s->wD, s->w, (size_t)y->nrot * sizeof *s->w);
        s->has_D = 1;
    }
    if (y->nel > 0) {
        int bad = 0, c = rkc_nonlinear(y, s, t, q, v, out, &bad);
        if (c == NMK_NOT_FINITE) return -1;
        if (c == NMK_BEYOND) return s->beyond = bad, -2;
    }
    if (!rkc_written_accel(s, q, v, dx + n)) {
        memcpy(s->r, s->f, (size_t)n * sizeof *s->r);
        for (int j = 0; y->nel > 0 && j < y->ns; j++) s->r[y->S[j]] += s->fS[j];
        rkc_small_accel(y, s, q, v, dx + n);
    }
    memcpy(dx, v, (size_t)n * sizeof *dx);
    s->stats.evaluations++;
    return 0;
}

/* dx = f(t, x): q̇ = v, v̇ = M⁻¹(f_ext + f_nl − K q − D v).  −1 if not
   finite, −2 if beyond an element's law (the element in s->beyond).  The
   speed laws are read at t from the side of the step the stage belongs to
   (side < 0: a stage at the step's end), so that a breakpoint of a law on a
   step boundary costs no order. */
static inline int rkc_rhs(const nmk_sys *y, rkc_state *s, double t, int side, const double *x,
                          double *dx, double *out)
{
    int n = y->n, k = y->k, ld = y->ld;
    const double *q = x, *v = x + n;
    void *ctx = s->mat.ctx;
    if (!s->has_f || t != s->t_f || side != s->side_f) { /* RK4's stages 2, 3 share their t */
        y->speeds(ctx, t, side, s->w, s->alpha, s->theta);
        y->external(ctx, t, s->w, s->alpha, s->theta, s->f);
        s->has_f = 1, s->t_f = t, s->side_f = side;
    }
    if (s->small) return rkc_rhs_small(y, s, t, q, v, dx, out);
    double *acc = dx + n;
    if (!s->has_D || memcmp(s->wD, s->w, (size_t)y->nrot * sizeof *s->w) != 0) {
        band_ops_speed_damping((size_t)ld * n, s->mat.C, y->nrot, s->mat.G, s->w, s->D);
        memcpy(s->wD, s->w, (size_t)y->nrot * sizeof *s->w);
        s->has_D = 1;
    }
    band_ops_matvec(n, k, ld, s->mat.K, 1.0, q, 0.0, acc);
    band_ops_matvec(n, k, ld, s->D, 1.0, v, 1.0, acc);
    if (y->nxd > 0) { /* a maneuver: its damping at s, its stiffnesses at their coefficients */
        double cd;
        band_ops_matvec(n, k, ld, s->mat.XD[0], s->w[y->nrot], v, 1.0, acc);
        y->coefs(ctx, s->w, s->alpha, s->theta, s->w, &cd, s->ck);
        for (int j = 0; j < y->nxk; j++)
            if (s->ck[j] != 0.0) band_ops_matvec(n, k, ld, s->mat.XK[j], s->ck[j], q, 1.0, acc);
    }
    for (int r = 0; y->kst && r < y->nrot; r++) /* the polar inertia's Ω̇ K_st */
        if (s->alpha[r] != 0.0) band_ops_matvec(n, k, ld, s->mat.Kst[r], s->alpha[r], q, 1.0, acc);
    for (int i = 0; i < n; i++) acc[i] = s->f[i] - acc[i];
    if (y->nel > 0) {
        int bad = 0, c = y->nonlinear(ctx, t, q, v, NULL, s->w, s->alpha, s->theta, s->fS, NULL,
                                      NULL, NULL, out, &bad);
        if (c == NMK_NOT_FINITE) return -1;
        if (c == NMK_BEYOND) return s->beyond = bad, -2;
        for (int j = 0; j < y->ns; j++) acc[y->S[j]] += s->fS[j];
    }
    band_ops_solve(n, k, ld, s->Mlu, s->ipiv, acc);
    memcpy(dx, v, (size_t)n * sizeof *dx);
    s->stats.evaluations++;
    return 0;
}

/* The highest natural frequency of M⁻¹(K + K_c), K_c the elements' largest
   contact stiffness on the diagonal (kc, n values; NULL: none), by power
   iteration with the Rayleigh quotient (a lower bound converging from
   below), for RK4's step limit. */
static inline double rkc_highest_frequency(const nmk_sys *y, rkc_state *s, const double *kc)
{
    int n = y->n, k = y->k, ld = y->ld;
    double *x = s->k[0], *yv = s->k[1], *mx = s->k[2], lambda = 0;
    for (int i = 0; i < n; i++) x[i] = 1.0 + 0.37 * sin(1.7 * i); /* not orthogonal to the top */
    for (int it = 0; it < 300; it++) {
        band_ops_matvec(n, k, ld, s->mat.K, 1.0, x, 0.0, yv);
        for (int i = 0; kc && i < n; i++) yv[i] += kc[i] * x[i];
        band_ops_matvec(n, k, ld, s->mat.M, 1.0, x, 0.0, mx);
        double xky = 0, xmx = 0;
        for (int i = 0; i < n; i++) xky += x[i] * yv[i], xmx += x[i] * mx[i];
        if (xmx > 0) lambda = fmax(lambda, xky / xmx);
        band_ops_solve(n, k, ld, s->Mlu, s->ipiv, yv); /* y = M⁻¹ (K + K_c) x */
        double norm = 0;
        for (int i = 0; i < n; i++) norm = fmax(norm, fabs(yv[i]));
        if (!(norm > 0) || !isfinite(norm)) break;
        for (int i = 0; i < n; i++) x[i] = yv[i] / norm;
    }
    return sqrt(fmax(lambda, 0));
}

/* Start at (q0, v0) (NULL: zero) at t0 with step h (DP54: the first step),
   tolerances rtol, atol (DP54), the velocities' scale vscale and the
   contact stiffness diagonal kc (NULL: none; RK4's stability limit):
   0, or −1 with a message (M singular, the step beyond RK4's limit). */
static inline int rkc_init(const nmk_sys *y, const nmk_mats *mat, rkc_state *s, rkc_method m,
                           double h, double rtol, double atol, double vscale, const double *kc,
                           const double *q0, const double *v0, double t0, char *err, size_t errsize)
{
    memset(s, 0, sizeof *s);
    if (y->mass_singular) {
        snprintf(err, errsize,
                 "explicit integration needs M⁻¹, and the model has DOFs without mass or "
                 "inertia (give the shaft a density, disks Id and Ip), or use 'method newmark'");
        return -1;
    }
    int n = y->n;
    if (rkc_alloc(y, s)) {
        rkc_free(s);
        snprintf(err, errsize, "out of memory for the Runge-Kutta integrator");
        return -1;
    }
    s->mat = *mat;
    s->method = m;
    s->t = s->t0 = t0;
    s->h = h;
    s->rtol = rtol;
    s->atol = atol;
    s->n2 = 2 * n;
    s->hmin = 1e-14 * (fabs(t0) + h);
    s->vscale = vscale;
    memcpy(s->Mlu, mat->M, (size_t)y->ld * n * sizeof *s->Mlu);
    if (y->factor(mat->factor_ctx, s->Mlu, s->ipiv) != 0) {
        rkc_free(s);
        snprintf(err, errsize, "the mass matrix is singular: explicit integration needs M⁻¹");
        return -1;
    }
    if (s->small) rkc_small_prepare(y, s);
    if (q0) memcpy(s->x, q0, (size_t)n * sizeof *s->x);
    if (v0) memcpy(s->x + n, v0, (size_t)n * sizeof *s->x);
    if (m == RKC_RK4) { /* stable for h ω ≤ 2√2 on the imaginary axis (docs/physics.md §6) */
        double w = rkc_highest_frequency(y, s, kc), hmax = 2 * M_SQRT2 / w;
        if (w > 0 && h > hmax) {
            snprintf(err, errsize,
                     "the step %g s is beyond RK4's stability limit for this model, about %.3g s "
                     "(highest natural frequency %.4g rad/s, contact stiffness included): use a "
                     "step of at most %.3g s, or 'method newmark'",
                     h, hmax, w, 0.9 * hmax);
            rkc_free(s);
            return -1;
        }
    }
    return 0;
}

/* A stage beyond an element's law: no step size helps, the model must change. */
static inline int rkc_beyond(const nmk_sys *y, const rkc_state *s, double t, char *err,
                             size_t errsize)
{
    int e = s->beyond;
    snprintf(err, errsize, "element '%s' (line %d) leaves the range of its law at t = %.9g s: %s",
             y->el_name[e], y->el_line[e], t,
             y->el_beyond && y->el_beyond[e] ? y->el_beyond[e] : "its law ends there");
    return -1;
}

static inline int rkc_fail(const rkc_state *s, double t, char *err, size_t errsize)
{
    snprintf(err, errsize,
             "the solution is not finite at t = %.9g s: reduce the step (now %g s) or use 'method "
             "newmark'",
             t, s->h);
    return -1;
}

/* The response diverges when an element's orbit (its penetration plus its
   clearance, from the outputs of the last state checked) is beyond
   NMK_DIVERGE times its clearance, the bound the Newmark core uses: the
   run stops with "the response diverges", not with step advice. */
static inline int rkc_diverging(const nmk_sys *y, const rkc_state *s, double t, char *err,
                                size_t errsize)
{
    if (!y->el_penetration || !s->mat.el_length) return 0;
    for (int e = 0; e < y->nel; e++) {
        int pen = y->el_penetration[e];
        double c = s->mat.el_length[e];
        if (pen < 0 || !(c > 0)) continue;
        const double *o = s->out + (size_t)e * y->nout;
        double orbit = o[pen] + c;
        if (!(orbit > NMK_DIVERGE * c)) continue;
        char what[160];
        nmk_element_message(y, e, what, sizeof what);
        double f = y->el_normal && y->el_normal[e] ? fabs(o[0]) : hypot(o[0], o[1]);
        return nmk_divergence_text(err, errsize, t, orbit, what, c, f,
                                   y->el_diverges ? y->el_diverges[e] : NULL);
    }
    return 0;
}

/* RK4's sums over the 2n state entries (2n is even) two at a time (GCC and
   Clang vectors; the compiler vectorises no loop here), the same
   operations per entry as one at a time, hence the same numbers. */
#if defined(__GNUC__) || defined(__clang__)
typedef double rkc_lanes __attribute__((vector_size(16)));
#endif

/* xs = x + c k: a stage's state. */
static inline void rkc_stage_sum(int n2, double *xs, const double *x, double c, const double *k)
{
#if defined(__GNUC__) || defined(__clang__)
    const rkc_lanes C = {c, c};
#pragma GCC unroll 12
    for (int i = 0; i < n2; i += 2) {
        rkc_lanes a, b;
        memcpy(&a, x + i, sizeof a);
        memcpy(&b, k + i, sizeof b);
        a = a + C * b;
        memcpy(xs + i, &a, sizeof a);
    }
#else
    for (int i = 0; i < n2; i++) xs[i] = x[i] + c * k[i];
#endif
}

/* x += h6 (k0 + 2 k1 + 2 k2 + k3): the step. */
static inline void rkc_rk4_sum(int n2, double *x, double h6, double *const k[])
{
#if defined(__GNUC__) || defined(__clang__)
    const rkc_lanes H = {h6, h6};
#pragma GCC unroll 12
    for (int i = 0; i < n2; i += 2) {
        rkc_lanes a, k0, k1, k2, k3;
        memcpy(&a, x + i, sizeof a);
        memcpy(&k0, k[0] + i, sizeof k0);
        memcpy(&k1, k[1] + i, sizeof k1);
        memcpy(&k2, k[2] + i, sizeof k2);
        memcpy(&k3, k[3] + i, sizeof k3);
        a += H * (k0 + 2 * k1 + 2 * k2 + k3);
        memcpy(x + i, &a, sizeof a);
    }
#else
    for (int i = 0; i < n2; i++) x[i] += h6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
#endif
}

/* One classic RK4 step from t to t_end on s->x, the last stage at t_end
   from the side end_side; the elements' outputs at its start are checked
   for divergence. */
static inline int rkc_rk4_advance(const nmk_sys *y, rkc_state *s, double t, double t_end,
                                  int end_side, char *err, size_t errsize)
{
    int n2 = 2 * y->n;
    const double h = t_end - t;
    static const double cw[4] = {0, 0.5, 0.5, 1};
    for (int st = 0; st < 4; st++) {
        const double *xin = s->x;
        if (st > 0) {
            rkc_stage_sum(n2, s->xs, s->x, cw[st] * h, s->k[st - 1]);
            xin = s->xs;
        }
        int rc = rkc_rhs(y, s, st == 3 ? t_end : t + cw[st] * h, st == 3 ? end_side : 1, xin,
                         s->k[st], st == 0 ? s->out : NULL);
        if (rc) return rc == -2 ? rkc_beyond(y, s, t, err, errsize) : rkc_fail(s, t, err, errsize);
        if (st == 0 && rkc_diverging(y, s, t, err, errsize)) return -1;
    }
    rkc_rk4_sum(n2, s->x, h / 6, s->k);
    return 0;
}

static inline double rkc_break_after(const nmk_sys *y, const rkc_state *s, double t)
{
    return y->next_break ? y->next_break(s->mat.ctx, t) : 1e300;
}

/* t, or the breakpoint of a speed law within tol of it. */
static inline double rkc_snap_to_break(const nmk_sys *y, const rkc_state *s, double t, double tol)
{
    double b = rkc_break_after(y, s, t - tol);
    return b <= t + tol ? b : t;
}

/* After a step that ended at s->t: the model's triggers on the elements'
   outputs out there (y->watch; each law a trigger switches breaks at s->t,
   where the next step starts). */
static inline void rkc_watch(const nmk_sys *y, rkc_state *s, const double *out)
{
    int fired = y->watch(s->mat.ctx, s->t, out);
    if (fired && s->stats.triggers == 0) s->stats.trigger_t = s->t;
    s->stats.triggers += fired;
    if (fired) s->fsal = 0; /* f(t) from the switched law's side */
}

/* With triggers: the elements' outputs at the step's end, then the watch
   (an evaluation more per step; RK4's stages end before it). */
static inline int rkc_rk4_watch(const nmk_sys *y, rkc_state *s, char *err, size_t errsize)
{
    if (!y->watch) return 0;
    int rc = rkc_rhs(y, s, s->t, -1, s->x, s->xs, s->out);
    if (rc)
        return rc == -2 ? rkc_beyond(y, s, s->t, err, errsize) : rkc_fail(s, s->t, err, errsize);
    rkc_watch(y, s, s->out);
    return 0;
}

/* A step of h, to the next step's time t₀ + (steps + 1) h; where a speed
   law has breakpoints inside it, steps that meet there (the law's
   acceleration jumps: a step across it would be only first-order
   accurate).  The last stage reads the speeds and f_ext at the step's end
   from the side the next step's first stage reads them (the same values
   where no law breaks there), so that stage takes them from rkc_rhs's
   cache instead of a second evaluation; with events or triggers (which
   may change f_ext between steps) from the step's side, as at a
   breakpoint. */
static inline int rkc_rk4_step(const nmk_sys *y, rkc_state *s, char *err, size_t errsize)
{
    int n2 = 2 * y->n;
    double h = s->h, t = s->t, tol = 1e-9 * h, t1 = s->t0 + (s->stats.steps + 1) * h;
    double a = rkc_snap_to_break(y, s, t, tol), b1 = rkc_break_after(y, s, t1 - tol);
    double end = b1 <= t1 + tol ? b1 : t1;
    int end_side = b1 <= t1 + tol || y->next_event || y->events || y->watch ? -1 : 1;
    for (double b; (b = rkc_break_after(y, s, a + tol)) < end - tol; a = b)
        if (rkc_rk4_advance(y, s, a, b, -1, err, errsize)) return -1;
    if (rkc_rk4_advance(y, s, a, end, end_side, err, errsize)) return -1;
    double sum = 0;
#pragma GCC unroll 16
    for (int i = 0; i < n2; i++) sum += s->x[i];
    s->t_last = t;
    s->h_last = h;
    s->stats.steps++;
    s->t = s->t0 + s->stats.steps * h;
    if (!isfinite(sum)) return rkc_fail(s, s->t, err, errsize);
    return rkc_rk4_watch(y, s, err, errsize);
}

/* The seven DP stages for a step of h; error norm returned. */
static inline double rkc_dp_try(const nmk_sys *y, rkc_state *s, double h, int *bad)
{
    int n = y->n, n2 = 2 * n;
    double t = s->t;
    int rc;
    if (!s->fsal && (rc = rkc_rhs(y, s, t, 1, s->x, s->k[0], NULL))) {
        *bad = rc == -2 ? 2 : 1;
        return INFINITY;
    }
    s->fsal = 1;
    for (int st = 1; st < 7; st++) {
        for (int i = 0; i < n2; i++) {
            double acc = s->x[i];
            for (int j = 0; j < st; j++) acc += h * rkc_A[st][j] * s->k[j][i];
            s->xs[i] = acc;
        }
        if ((rc = rkc_rhs(y, s, t + rkc_C[st] * h, rkc_C[st] == 1 ? -1 : 1, s->xs, s->k[st],
                          st == 6 ? s->out : NULL))) { /* stage 7: the new state's outputs */
            *bad = rc == -2 ? 2 : 1;
            return INFINITY;
        }
    }
    memcpy(s->xnew, s->xs, (size_t)n2 * sizeof *s->xnew); /* stage 7 is the new state */
    double e2 = 0;
    for (int i = 0; i < n2; i++) {
        double e = 0;
        for (int j = 0; j < 7; j++) e += rkc_E[j] * s->k[j][i];
        e *= h;
        double atol = i < n ? s->atol : s->atol * s->vscale;
        double sc = atol + s->rtol * fmax(fabs(s->x[i]), fabs(s->xnew[i]));
        e2 += (e / sc) * (e / sc);
    }
    return sqrt(e2 / n2);
}

/* Coefficients of the continuous extension for the accepted step. */
static inline void rkc_dense_prepare(const nmk_sys *y, rkc_state *s, double h)
{
    int n2 = 2 * y->n;
    double *r1 = s->rcont, *r2 = r1 + n2, *r3 = r2 + n2, *r4 = r3 + n2, *r5 = r4 + n2;
    for (int i = 0; i < n2; i++) {
        double y0 = s->x[i], y1 = s->xnew[i], dy = y1 - y0;
        double bsp = h * s->k[0][i] - dy;
        r1[i] = y0;
        r2[i] = dy;
        r3[i] = bsp;
        r4[i] = dy - h * s->k[6][i] - bsp;
        double d = 0;
        for (int j = 0; j < 7; j++) d += rkc_D[j] * s->k[j][i];
        r5[i] = h * d;
    }
}

/* One accepted DP5(4) step (rejections retried), of at most h_max (> 0). */
static inline int rkc_dp_step(const nmk_sys *y, rkc_state *s, double h_max, char *err,
                              size_t errsize)
{
    for (int tries = 0; tries < 100; tries++) {
        double h = s->h, tb = rkc_break_after(y, s, s->t);
        if (h_max > 0 && h > h_max) h = h_max;
        int at_break = s->t + h >= tb - 1e-9 * h; /* end the step on a law's breakpoint */
        if (at_break) h = tb - s->t;
        int bad = 0;
        double en = rkc_dp_try(y, s, h, &bad);
        if (bad == 2) return rkc_beyond(y, s, s->t, err, errsize);
        if (bad) {
            s->fsal = 0;
            s->h = 0.25 * h;
            s->stats.rejected++;
            if (s->h < s->hmin) return rkc_fail(s, s->t, err, errsize);
            continue;
        }
        double fac = en > 0 ? 0.9 * pow(en, -0.2) : 5.0;
        fac = fmin(5.0, fmax(0.2, fac));
        if (en <= 1.0) {
            rkc_dense_prepare(y, s, h);
            memcpy(s->x, s->xnew, (size_t)s->n2 * sizeof *s->x);
            double *tmp = s->k[0]; /* first same as last: f(t+h) is stage 7 */
            s->k[0] = s->k[6];
            s->k[6] = tmp;
            s->t_last = s->t;
            s->h_last = h;
            s->t = at_break ? tb : s->t + h;
            if (at_break) s->fsal = 0; /* f(t+h) from the other side of the breakpoint */
            s->h = h * fac;
            s->stats.steps++;
            if (y->watch) rkc_watch(y, s, s->out); /* stage 7's */
            return rkc_diverging(y, s, s->t, err, errsize);
        }
        s->h = h * fac;
        s->stats.rejected++;
        if (s->h < s->hmin) {
            snprintf(err, errsize,
                     "the step fell below %g s at t = %.9g s without meeting the tolerance "
                     "(rtol %g, atol %g m): the motion is too stiff for dp54, use 'method newmark'",
                     s->hmin, s->t, s->rtol, s->atol);
            return -1;
        }
    }
    snprintf(err, errsize, "dp54 rejected 100 steps in a row at t = %.9g s", s->t);
    return -1;
}

/* RK4: one step of h.  DP54: one accepted step of at most h_max (> 0) so
   that outputs are not skipped.  0 or −1 with a message. */
static inline int rkc_step(const nmk_sys *y, rkc_state *s, double h_max, char *err, size_t errsize)
{
    return s->method == RKC_RK4 ? rkc_rk4_step(y, s, err, errsize)
                                : rkc_dp_step(y, s, h_max, err, errsize);
}

/* DP54 only: the state at t in [t_last, t_last + h_last] into x (2n). */
static inline void rkc_dense(const rkc_state *s, double t, double *x)
{
    int n2 = s->n2;
    double th = s->h_last > 0 ? (t - s->t_last) / s->h_last : 1.0, th1 = 1.0 - th;
    const double *r1 = s->rcont, *r2 = r1 + n2, *r3 = r2 + n2, *r4 = r3 + n2, *r5 = r4 + n2;
    for (int i = 0; i < n2; i++)
        x[i] = r1[i] + th * (r2[i] + th1 * (r3[i] + th * (r4[i] + th1 * r5[i])));
}

#endif
