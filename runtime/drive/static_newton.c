/*
 * static_newton.c — the static equilibrium with the nonlinear elements
 * (static_newton.h).  A rotor that only nonlinear elements hold has a
 * singular K and, inside a clearance, a singular J: the step solves
 * (J + μ s I) Δ = −R (s the largest entry of K or of the elements'
 * stiffness), its translation is cut to the elements' length scale (a
 * clearance), a step that raises the residual is refused and μ grows
 * tenfold, one that does not is taken and μ shrinks tenfold, to 0:
 * Newton's own quadratic convergence at the end.
 */
#include "runtime/drive/static_newton.h"

#include "runtime/numerics/band_ops.h"
#include "runtime/numerics/dense_lu.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sn_work {
    int n, k, ns;
    double *fS, *Jq, *R, *dq, *trial, *A, *D;
    int *ipiv, *dpiv;
    unsigned char *held;
    int dense; /* the tangent of this iteration is D */
};

sn_work *sn_work_create(int n, int k, int ns)
{
    sn_work *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    size_t m = (size_t)n + 1, ms = (size_t)ns + 1, ld = 3 * (size_t)k + 1;
    w->n = n, w->k = k, w->ns = ns;
    w->fS = calloc(ms, sizeof *w->fS);
    w->Jq = calloc(ms * ms, sizeof *w->Jq);
    w->R = calloc(m, sizeof *w->R);
    w->dq = calloc(m, sizeof *w->dq);
    w->trial = calloc(m, sizeof *w->trial);
    w->A = calloc(ld * m, sizeof *w->A);
    w->ipiv = calloc(m, sizeof *w->ipiv);
    w->dpiv = calloc(m, sizeof *w->dpiv);
    w->held = calloc(m, 1);
    if (!w->fS || !w->Jq || !w->R || !w->dq || !w->trial || !w->A || !w->ipiv || !w->dpiv ||
        !w->held) {
        sn_work_free(w);
        return NULL;
    }
    return w;
}

void sn_work_free(sn_work *w)
{
    if (!w) return;
    free(w->fS), free(w->Jq), free(w->R), free(w->dq), free(w->trial), free(w->A), free(w->D);
    free(w->ipiv), free(w->dpiv), free(w->held);
    free(w);
}

/* R = K q − f − P fS(q), the held DOFs' rows 0; |R|∞, or −1 (not finite). */
static double residual(const sn_problem *p, sn_work *w, const double *q, double *R, int *bad)
{
    if (p->eval(p->eval_ctx, q, w->fS, w->Jq, bad) < 0) return -1;
    band_ops_matvec(p->n, p->k, p->ld, p->K, 1.0, q, 0.0, R);
    for (int i = 0; i < p->n; i++) R[i] -= p->f[i];
    for (int i = 0; i < p->ns; i++) R[p->S[i]] -= w->fS[i];
    for (int i = 0; i < p->nhold; i++) R[p->hold[i]] = 0.0;
    double m = 0;
    for (int i = 0; i < p->n; i++) m = fmax(m, fabs(R[i]));
    return isfinite(m) ? m : -1;
}

/* Does the tangent couple DOFs outside K's band? */
static int outside_band(const sn_problem *p, const sn_work *w)
{
    for (int j = 0; j < p->ns; j++)
        for (int i = 0; i < p->ns; i++)
            if (w->Jq[(size_t)j * p->ns + i] != 0.0 && abs(p->S[i] - p->S[j]) > p->k) return 1;
    return 0;
}

/* K (band) into D (n × n, column-major). */
static void band_to_full(const sn_problem *p, double *D)
{
    int n = p->n, k = p->k;
    memset(D, 0, (size_t)n * n * sizeof *D);
    for (int j = 0; j < n; j++)
        for (int i = j - k < 0 ? 0 : j - k; i <= j + k && i < n; i++)
            D[(size_t)j * n + i] = p->K[(size_t)(2 * k + i - j) + (size_t)j * p->ld];
}

/* The dense tangent's holds: rows and columns of the identity. */
static void dense_hold(int n, double *D, int d)
{
    for (int j = 0; j < n; j++) D[(size_t)j * n + d] = D[(size_t)d * n + j] = 0.0;
    D[(size_t)d * n + d] = 1.0;
}

/* A = K − P Jq Pᵀ + μ I, the held DOFs the identity, factorised (band, or
   dense when a coupling lies outside the band): 0, −1 singular, −2 too
   large for the dense tangent, −3 out of memory, −5 the band factorisation
   failed without a pivot to blame (its status < 0). */
static int tangent(const sn_problem *p, sn_work *w, double mu)
{
    int ns = p->ns, n = p->n;
    w->dense = outside_band(p, w);
    if (w->dense && n > p->dense_max) return -2;
    if (w->dense && !w->D && !(w->D = malloc((size_t)n * n * sizeof *w->D))) return -3;
    if (w->dense)
        band_to_full(p, w->D);
    else
        memcpy(w->A, p->K, (size_t)p->ld * n * sizeof *w->A);
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++) {
            double v = w->Jq[(size_t)j * ns + i];
            int a = p->S[i], b = p->S[j];
            if (v == 0.0 || w->held[a] || w->held[b]) continue;
            if (w->dense)
                w->D[(size_t)b * n + a] -= v;
            else
                w->A[(size_t)(2 * p->k + a - b) + (size_t)b * p->ld] -= v;
        }
    for (int i = 0; i < n; i++) {
        if (w->dense)
            w->D[(size_t)i * n + i] += mu;
        else
            w->A[(size_t)2 * p->k + (size_t)i * p->ld] += mu;
    }
    for (int i = 0; i < p->nhold; i++) {
        if (w->dense)
            dense_hold(n, w->D, p->hold[i]);
        else
            band_ops_hold(n, p->k, p->ld, w->A, p->hold[i]);
    }
    if (!w->dense) {
        int info = p->factor(p->factor_ctx, w->A, w->ipiv);
        return info < 0 ? -5 : info > 0 ? -1 : 0;
    }
    if (p->dense_factor) return p->dense_factor(n, w->D, w->dpiv) ? -1 : 0;
    return dense_lu_factor(n, w->D, w->dpiv) ? -1 : 0;
}

/* x = A⁻¹ x (tangent's factors). */
static void tangent_solve(const sn_problem *p, sn_work *w, double *x)
{
    if (!w->dense)
        band_ops_solve(p->n, p->k, p->ld, w->A, w->ipiv, x);
    else if (p->dense_solve)
        p->dense_solve(p->n, w->D, w->dpiv, x);
    else
        dense_lu_solve(p->n, w->D, w->dpiv, x);
}

/* The stiffness scale s: the largest entry of K and of the elements'
   stiffness diagonal. */
static double stiffness_scale(const sn_problem *p)
{
    double top = p->kscale;
    for (size_t i = 0; i < (size_t)p->ld * p->n; i++) top = fmax(top, fabs(p->K[i]));
    return top > 0 ? top : 1.0;
}

/* Cut dq so that no translation exceeds h. */
static void limit_step(const sn_problem *p, double *dq, double h)
{
    double m = 0;
    for (int i = 0; i < p->n; i++)
        if (p->lateral[i]) m = fmax(m, fabs(dq[i]));
    if (m > h)
        for (int i = 0; i < p->n; i++) dq[i] *= h / m;
}

/* The step, or the first of its halves (a contact's kink) that does not
   raise the residual, into q: its residual, or −1 (none). */
static double line_search(const sn_problem *p, sn_work *w, double *q, double rn, int *whole,
                          int *bad)
{
    double frac = 1;
    for (int cut = 0; cut < 12; cut++, frac /= 2) {
        for (int i = 0; i < p->n; i++) w->trial[i] = q[i] + frac * w->dq[i];
        double rt = residual(p, w, w->trial, w->R, bad);
        if (rt >= 0 && (rt < rn || (cut == 0 && rt <= rn))) {
            memcpy(q, w->trial, (size_t)p->n * sizeof *q);
            *whole = cut == 0;
            return rt;
        }
    }
    return -1;
}

int sn_solve(const sn_problem *p, sn_work *w, double *q, int linear_ok, sn_info *info)
{
    int n = p->n;
    memset(info, 0, sizeof *info);
    info->bad = -1;
    memset(w->held, 0, (size_t)n + 1);
    for (int i = 0; i < p->nhold; i++) w->held[p->hold[i]] = 1;
    double s = stiffness_scale(p), h = p->length > 0 ? p->length : 1e-3;
    double mu = linear_ok ? 0.0 : 1e-6 * s, fmag = 0;
    for (int i = 0; i < n; i++) fmag = fmax(fmag, fabs(p->f[i]));
    info->load = fmag;
    double tol = 1e-12 * (fmag > 0 ? fmag : 1.0);
    double rn = residual(p, w, q, w->R, &info->bad);
    for (int it = 0; rn >= 0 && it < SN_MAX_ITER; it++) {
        info->iterations = it, info->residual = rn;
        if (rn <= tol) return SN_OK;
        int t = tangent(p, w, mu);
        if (t == -2) return SN_DENSE_TOO_LARGE;
        if (t == -3) return -4;
        if (t == -5) return SN_NO_FACTOR;
        if (t == -1) {
            mu = fmax(10 * mu, 1e-9 * s);
            continue;
        }
        for (int i = 0; i < n; i++) w->dq[i] = -w->R[i];
        tangent_solve(p, w, w->dq);
        limit_step(p, w->dq, h);
        int whole = 0;
        double rt = line_search(p, w, q, rn, &whole, &info->bad);
        if (rt >= 0) { /* taken */
            rn = rt;
            if (whole) mu = mu < 1e-12 * s ? 0.0 : mu / 10;
        } else { /* refused: q and its residual back */
            rn = residual(p, w, q, w->R, &info->bad);
            mu = fmax(10 * mu, 1e-9 * s);
        }
    }
    info->residual = rn;
    return rn < 0 ? SN_NOT_FINITE : SN_NO_EQUILIBRIUM;
}

void sn_start_reason(int code, const sn_info *info, int n, const char *element, char *buf,
                     size_t size)
{
    if (code == SN_NOT_FINITE)
        snprintf(buf, size, "element '%s' has no finite force at an iterate",
                 element ? element : "?");
    else if (code == SN_DENSE_TOO_LARGE)
        snprintf(buf, size,
                 "an element couples DOFs outside the band and the model has %d DOFs, too many for "
                 "the dense tangent",
                 n);
    else if (code == SN_NO_EQUILIBRIUM)
        snprintf(
            buf, size,
            "no equilibrium in %d iterations, residual %.3g N of a load of %.3g N; nothing may "
            "hold the rotor at the speeds of t = 0: a journal bearing carries no load at rest, "
            "start the run at the rotor's speed",
            SN_MAX_ITER, info->residual, info->load);
    else if (code == SN_NO_FACTOR)
        snprintf(buf, size,
                 "its tangent could not be factorised (the solver's LAPACK is missing or could not "
                 "be loaded)");
    else
        snprintf(buf, size, "out of memory for the Newton of %d DOFs", n);
}
