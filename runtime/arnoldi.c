/*
 * arnoldi.c — shift-invert Arnoldi for the lowest damped modes of a banded
 * system (arnoldi.h), by ARPACK-ng's reverse-communication dnaupd/dneupd.
 */
#include "runtime/arnoldi.h"

#include "runtime/band.h"
#include "runtime/la_guard.h"
#include "runtime/numerics/band_ops.h"

#include <arpack.h>
#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Restarts before giving up: a well-separated set converges in a few; a
   multiple eigenvalue (the x and y modes of an axisymmetric rotor at rest)
   has one direction in a single-vector Krylov space and takes hundreds —
   then the caller's dense solver is cheaper. */
enum { ARN_MAX_RESTARTS = 20 };

/* ARPACK's routines keep their state in static storage between calls; they
   call BLAS and LAPACK themselves, so the loop also holds la_guard.h's lock
   (taken after this one, never before it). */
static pthread_mutex_t arpack_lock = PTHREAD_MUTEX_INITIALIZER;

/* The banded operands of OP and its work space: M and D + σM as padded
   rows, multiplied side by side over each row's extent, and K_σ = K + σD +
   σ²M factorised by dgbtrf, solved over each column's extent: the time
   loop's forms (runtime/numerics/band_ops.h), for a band wider than most
   of its rows and columns (the dual rotor's k = 11, set by the inter-shaft
   bearing). */
typedef struct arn_op {
    int n, k, w;
    double sigma;
    double *Mr, *Dr; /* n × w */
    int *rx;         /* 2n: band_ops_row_extents */
    band_ops_split F;
    double *x1, *x2; /* the halves of OP's argument, k zeros before, w after */
    double *rhs;     /* n */
} arn_op;

static void op_free(arn_op *o)
{
    free(o->Mr), free(o->Dr), free(o->rx), free(o->x1), free(o->x2), free(o->rhs);
    free(o->F.l), free(o->F.u), free(o->F.rd), free(o->F.piv), free(o->F.ext);
}

/* The padded rows of M and of D + σM from the bands (freed here, as soon
   as each is copied: the bands' memory is the estimate's, memory.c).
   0, or −1 out of memory. */
static int op_rows(arn_op *o, band_mat *M, band_mat *D)
{
    size_t nw = (size_t)o->n * o->w;
    o->Mr = malloc(nw * sizeof *o->Mr);
    if (o->Mr) band_ops_rows(o->n, o->k, M->ld, M->a, o->Mr);
    band_free(M);
    o->Dr = malloc(nw * sizeof *o->Dr);
    if (o->Dr) band_ops_rows(o->n, o->k, D->ld, D->a, o->Dr);
    band_free(D);
    o->rx = malloc(2 * (size_t)o->n * sizeof *o->rx);
    if (!o->Mr || !o->Dr || !o->rx) return -1;
    band_ops_row_extents(o->n, o->w, o->Mr, o->Dr, o->rx);
    return 0;
}

/* K_σ factorised (Ks freed here) into o->F.  0; −1 out of memory; −2 when
   K_σ is singular. */
static int op_factor(arn_op *o, band_mat *Ks)
{
    int n = o->n, k = o->k;
    int *ipiv = malloc((size_t)n * sizeof *ipiv);
    int rc = !ipiv ? -1 : band_lu(Ks, ipiv) ? -2 : 0;
    o->F = (band_ops_split){.n = n, .k = k};
    if (rc == 0) {
        o->F.l = malloc(((size_t)k * n + 1) * sizeof *o->F.l);
        o->F.u = malloc((size_t)(2 * k + 1) * n * sizeof *o->F.u);
        o->F.rd = malloc((size_t)n * sizeof *o->F.rd);
        o->F.piv = malloc((size_t)n * sizeof *o->F.piv);
        o->F.ext = malloc(2 * (size_t)n * sizeof *o->F.ext);
        rc = o->F.l && o->F.u && o->F.rd && o->F.piv && o->F.ext ? 0 : -1;
    }
    if (rc == 0) band_ops_split_lu(Ks->ld, Ks->a, ipiv, &o->F);
    free(ipiv);
    band_free(Ks);
    return rc;
}

/* The matrices at the speeds and K_σ factorised.  0; −1 out of memory;
   −2 when K_σ is singular. */
static int op_init(arn_op *o, const asm_system *sys, const double *speeds, double sigma)
{
    int n = sys->n, k = sys->k;
    memset(o, 0, sizeof *o);
    o->n = n, o->k = k, o->w = band_ops_width(k), o->sigma = sigma;
    band_mat *M = band_create(n, k), *D = band_create(n, k), *K = band_create(n, k);
    band_mat *Ks = band_create(n, k);
    if (!M || !D || !K || !Ks) {
        band_free(M), band_free(D), band_free(K), band_free(Ks);
        return -1;
    }
    asm_band_at(sys, speeds, M, D, K);
    size_t len = (size_t)K->ld * n;
    for (size_t i = 0; i < len; i++) {
        Ks->a[i] = K->a[i] + sigma * D->a[i] + sigma * sigma * M->a[i];
        D->a[i] += sigma * M->a[i]; /* one product fewer per application */
    }
    band_free(K);
    int rc = op_rows(o, M, D);
    if (rc == 0)
        rc = op_factor(o, Ks);
    else
        band_free(Ks);
    size_t pad = (size_t)n + o->w + k;
    o->x1 = calloc(pad, sizeof *o->x1), o->x2 = calloc(pad, sizeof *o->x2);
    o->rhs = malloc((size_t)n * sizeof *o->rhs);
    return rc ? rc : o->x1 && o->x2 && o->rhs ? 0 : -1;
}

/* y = OP x (2n each, real: σ is): y₁ = −K_σ⁻¹ (M x₂ + (D + σM) x₁),
   y₂ = x₁ + σ y₁. */
static void op_apply(arn_op *o, const double *x, double *y)
{
    int n = o->n, w = o->w;
    double *r = o->rhs;
    memcpy(o->x1 + o->k, x, (size_t)n * sizeof *x);
    memcpy(o->x2 + o->k, x + n, (size_t)n * sizeof *x);
    for (int i = 0; i < n; i++) { /* over the row's extent */
        int lo = o->rx[i], hi = o->rx[n + i];
        const double *m = o->Mr + (size_t)i * w + lo, *d = o->Dr + (size_t)i * w + lo;
        r[i] = band_ops_dot2(hi - lo, m, o->x2 + i + lo, d, o->x1 + i + lo);
    }
    band_ops_solve_split(&o->F, r);
    for (int i = 0; i < n; i++) {
        y[i] = -r[i];
        y[n + i] = x[i] - o->sigma * r[i];
    }
}

/* ARPACK's arrays for a problem of size n2 with nev wanted and ncv basis
   vectors (dnaupd, dneupd). */
typedef struct arn_work {
    int n2, nev, ncv, lworkl;
    double tol; /* ARPACK's: 0 (machine epsilon), or ARN_WARM_TOL */
    double *resid, *v, *workd, *workl, *dr, *di, *z, *workev;
    int *select;
} arn_work;

static void work_free(arn_work *w)
{
    free(w->resid), free(w->v), free(w->workd), free(w->workl), free(w->dr), free(w->di);
    free(w->z), free(w->workev), free(w->select);
}

void arn_start_free(arn_start *s)
{
    free(s->v);
    s->v = NULL;
    s->n2 = 0;
}

static double norm2(int n, const double *x)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += x[i] * x[i];
    return sqrt(s);
}

/* The relative residual ARPACK accepts in a solve from a previous one's
   vectors, ≈ 9 ε; a cold solve asks for machine epsilon.  At rest a cold
   solve at 1e-15 left one copy of the dual rotor's double eigenvalues
   1.4e-9 off the dense solver's; from a warm start at speed (its pairs
   split by 2.4e-6 at 1 rpm, more above) the curves stay within 2.2e-11 of
   the dense solver's even at 1e-12, and the sweep needs a third fewer
   operator applications (docs/performance.md). */
#define ARN_WARM_TOL 1e-15

/* ARPACK's start vector and tolerance: the previous solve's vector when
   start holds one of this size, else a fixed one (so that a solve does not
   depend on the ones before it).  The previous one alone: mixing in even
   1e-3 of the fixed one gives back most of what it saves. */
static void start_vector(arn_work *w, const arn_start *start)
{
    int n2 = w->n2;
    if (start && start->n2 == n2 && norm2(n2, start->v) > 0) {
        memcpy(w->resid, start->v, (size_t)n2 * sizeof *w->resid);
        w->tol = ARN_WARM_TOL;
        return;
    }
    for (int i = 0; i < n2; i++) w->resid[i] = 1.0 + 0.25 * sin(1.0 + i);
}

/* The sum of the found Ritz vectors into start (kept as it was when out of
   memory: only a slower next solve). */
static void keep_start(const arn_work *w, int found, arn_start *start)
{
    if (!start) return;
    if (start->n2 != w->n2) {
        double *v = realloc(start->v, (size_t)w->n2 * sizeof *v);
        if (!v) return;
        start->v = v, start->n2 = w->n2;
    }
    memset(start->v, 0, (size_t)w->n2 * sizeof *start->v);
    for (int j = 0; j < found; j++)
        for (int i = 0; i < w->n2; i++) start->v[i] += w->z[(size_t)j * w->n2 + i];
}

static int work_init(arn_work *w, int n2, int nev, const arn_start *start)
{
    memset(w, 0, sizeof *w);
    w->n2 = n2, w->nev = nev;
    w->ncv = nev + (nev / 2 > 20 ? nev / 2 : 20);
    if (w->ncv > n2) w->ncv = n2;
    w->lworkl = 3 * w->ncv * w->ncv + 6 * w->ncv;
    size_t d = sizeof(double);
    w->resid = malloc((size_t)n2 * d), w->v = malloc((size_t)n2 * w->ncv * d);
    w->workd = malloc(3 * (size_t)n2 * d), w->workl = malloc((size_t)w->lworkl * d);
    w->dr = malloc(((size_t)nev + 2) * d), w->di = malloc(((size_t)nev + 2) * d);
    w->z = malloc((size_t)n2 * (nev + 2) * d), w->workev = malloc(3 * (size_t)w->ncv * d);
    w->select = calloc((size_t)w->ncv, sizeof *w->select);
    if (!w->resid || !w->v || !w->workd || !w->workl || !w->dr || !w->di || !w->z || !w->workev ||
        !w->select)
        return -1;
    start_vector(w, start);
    return 0;
}

/* Arnoldi iterations and the Ritz pairs.  The converged count, or −1 with
   ARPACK's info in *info. */
static int iterate(arn_op *o, arn_work *w, int *info)
{
    int ido = 0, iparam[11] = {0}, ipntr[14] = {0};
    iparam[0] = 1; /* exact shifts */
    iparam[2] = ARN_MAX_RESTARTS;
    iparam[3] = 1;
    iparam[6] = 1; /* OP given: the shift-invert operator above */
    *info = 1;     /* start from resid */
    for (;;) {
        dnaupd_c(&ido, "I", w->n2, "LM", w->nev, w->tol, w->resid, w->ncv, w->v, w->n2, iparam,
                 ipntr, w->workd, w->workl, w->lworkl, info);
        if (ido != -1 && ido != 1) break;
        op_apply(o, w->workd + ipntr[0] - 1, w->workd + ipntr[1] - 1);
    }

    if (*info < 0) return -1;
    dneupd_c(1, "A", w->select, w->dr, w->di, w->z, w->n2, 0.0, 0.0, w->workev, "I", w->n2, "LM",
             w->nev, w->tol, w->resid, w->ncv, w->v, w->n2, iparam, ipntr, w->workd, w->workl,
             w->lworkl, info);
    return *info != 0 ? -1 : iparam[4];
}

/* A Ritz value ν of OP this small against the largest found is an
   infinite eigenvalue of the pencil (a DOF without mass: K_σ⁻¹M maps it to
   0), left by rounding at about sqrt(ε) |ν|max (its Jordan block is of
   size 2), not a mode; λ = σ + 1/ν would be a frequency of 10⁸ Hz. */
#define ARN_INFINITE 1e-6

/* The Ritz pairs into out: ν = dr + i di, λ = σ + 1/ν, those of infinite
   eigenvalues left out (above) and counted in out->infinite: ARPACK
   returns the largest |ν| first, so a solve that reached them has found
   every finite eigenvalue.  A complex pair
   sits in two columns, the first (di > 0) holding Re and Im of its vector,
   z_j + i z_{j+1} (dneupd's storage, which may use column `found` for the
   partner of the last); the displacement part is the first n rows. */
static void unpack(const arn_work *w, int found, int n, double sigma, eig_result *out)
{
    double numax = 0;
    for (int j = 0; j < found; j++) numax = fmax(numax, cabs(w->dr[j] + I * w->di[j]));
    int m = 0;
    for (int j = 0; j < found; j++) {
        const double *re = w->z + (size_t)j * w->n2, *im = re + w->n2;
        double complex *phi = out->phi + (size_t)m * n;
        if (cabs(w->dr[j] + I * w->di[j]) <= ARN_INFINITE * numax) { /* not a mode */
            int pair = w->di[j] != 0.0;
            out->infinite += 1 + pair, j += pair;
            continue;
        }
        out->lambda[m++] = sigma + 1.0 / (w->dr[j] + I * w->di[j]);
        if (w->di[j] == 0.0) {
            for (int i = 0; i < n; i++) phi[i] = re[i];
            continue;
        }
        for (int i = 0; i < n; i++) phi[i] = re[i] + I * im[i];
        double complex *c = out->phi + (size_t)m * n; /* its conjugate */
        out->lambda[m] = conj(out->lambda[m - 1]);
        m++;
        for (int i = 0; i < n; i++) c[i] = conj(phi[i]);
        j++;
    }
    out->count = m;
}

int arn_quadratic(const asm_system *sys, const double *speeds, int nev, double sigma,
                  arn_start *start, eig_result *out, char *err, size_t errsize)
{
    memset(out, 0, sizeof *out);
    int n = sys->n;
    if (nev > 2 * n - 2) nev = 2 * n - 2;
    if (nev < 1) return snprintf(err, errsize, "too few DOFs (%d) for Arnoldi", n), -1;
    out->n = n;
    arn_op o;
    arn_work w;
    memset(&w, 0, sizeof w);
    int rc = op_init(&o, sys, speeds, sigma), info = 0;
    if (rc == 0) rc = work_init(&w, 2 * n, nev, start);
    if (rc == 0) {
        out->lambda = malloc(((size_t)nev + 2) * sizeof *out->lambda);
        out->phi = malloc(((size_t)n * (nev + 2)) * sizeof *out->phi);
        rc = out->lambda && out->phi ? 0 : -1;
    }
    if (rc == 0) {
        pthread_mutex_lock(&arpack_lock);
        la_enter();
        int found = iterate(&o, &w, &info);
        la_leave();
        pthread_mutex_unlock(&arpack_lock);
        if (found >= 0) unpack(&w, found, n, sigma, out);
        if (found > 0) keep_start(&w, found, start);
        if (found < 0) rc = -3;
    }
    if (rc == -1)
        snprintf(err, errsize, "out of memory for the Arnoldi modes of %d DOFs", n);
    else if (rc == -2)
        snprintf(err, errsize, "the shift %g 1/s of the Arnoldi eigen-solver is an eigenvalue",
                 sigma);
    else if (rc == -3)
        snprintf(err, errsize, "the Arnoldi eigen-solver (ARPACK dnaupd/dneupd) failed: info %d",
                 info);
    work_free(&w);
    op_free(&o);
    if (rc) eig_free(out);
    return rc ? -1 : 0;
}
