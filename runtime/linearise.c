/*
 * linearise.c — the nonlinear elements' tangents at the static equilibrium,
 * into the assembled system (linearise.h).
 */
#include "runtime/linearise.h"

#include "runtime/nlel.h"
#include "runtime/numerics/nl_port.h"
#include "runtime/statics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a · X into band matrix B at (i, j); 0, or −1 outside its band. */
static int band_add(band_mat *B, int k, int i, int j, double x)
{
    if (i - j > k || j - i > k) return -1;
    B->a[(size_t)(2 * k + i - j) + (size_t)j * B->ld] += x;
    return 0;
}

/* Element e's Jacobians J (m × m, port coordinates) into B, −J mapped by T. */
static int scatter_tangent(const nl_inst *e, int m, const double *J, band_mat *B, int k)
{
    for (int a = 0; a < e->ndof; a++)
        for (int b = 0; b < e->ndof; b++) {
            double s = 0;
            for (int r = 0; r < m; r++)
                for (int c = 0; c < m; c++)
                    s += e->T[r * NL_MAX_ELDOF + a] * J[r * m + c] * e->T[c * NL_MAX_ELDOF + b];
            if (s != 0.0 && band_add(B, k, e->dof[a], e->dof[b], -s)) return -1;
        }
    return 0;
}

/* The half-bandwidth the elements' tangents need: the widest span of DOFs
   one element couples (a two-port element between two rotors may couple
   DOFs the ordering, which counts shafts and bearings only, put apart). */
static int tangent_span(const nl_set *set)
{
    int k = 0;
    for (int i = 0; i < set->count; i++) {
        const nl_inst *e = &set->el[i];
        if (e->kind->internal) continue;
        for (int a = 0; a < e->ndof; a++)
            for (int b = 0; b < e->ndof; b++)
                if (e->dof[a] >= 0 && e->dof[b] >= 0 && e->dof[a] - e->dof[b] > k)
                    k = e->dof[a] - e->dof[b];
    }
    return k;
}

/* The tangents dq, dv (m × m) of element e at the motion mo. */
typedef struct lin_tangent {
    const nl_inst *e;
    const law_motion *mo;
    int m, nv; /* nv = 2m²: dq then dv */
    double param[LAW_MAX_PARAMS];
} lin_tangent;

static void tangent_at_cage(lin_tangent *t, double cage, double *J)
{
    const law_kind *k = t->e->kind;
    double f[NL_MAX_COORD], da[NL_MAX_COORD * NL_MAX_COORD], o[NL_MAX_OUT];
    t->param[law_param_of(k->cage)] = cage;
    k->kernel(t->param, t->mo, f, J, J + t->m * t->m, k->inertia ? da : NULL, o);
}

enum { LIN_MAX_DEPTH = 30 }; /* a piece / 2³⁰: far below any kink that matters */

/* Adaptive Simpson of the tangent over the cage angle on [a, b], with the
   values at a, (a + b)/2, b given; the integral added to sum.  A roller
   entering or leaving the loaded zone makes the tangent kink there (δ^(n−1)
   with n − 1 = 1/9 for rollers, 1/2 for balls), so the interval is halved
   until Simpson's two estimates agree to tol (Lyness 1969). */
static void cage_simpson(lin_tangent *t, double a, double b, const double *fa, const double *fm,
                         const double *fb, double tol, int depth, double *sum)
{
    const int nv = t->nv;
    double fl[2 * NL_MAX_COORD * NL_MAX_COORD], fr[2 * NL_MAX_COORD * NL_MAX_COORD];
    double m = 0.5 * (a + b), h = b - a;
    tangent_at_cage(t, 0.5 * (a + m), fl);
    tangent_at_cage(t, 0.5 * (m + b), fr);
    double worst = 0;
    for (int i = 0; i < nv; i++) {
        double whole = h / 6 * (fa[i] + 4 * fm[i] + fb[i]);
        double halves = h / 12 * (fa[i] + 4 * fl[i] + 2 * fm[i] + 4 * fr[i] + fb[i]);
        worst = fmax(worst, fabs(halves - whole));
    }
    if (worst <= 15 * tol || depth >= LIN_MAX_DEPTH) {
        for (int i = 0; i < nv; i++)
            sum[i] += h / 12 * (fa[i] + 4 * fl[i] + 2 * fm[i] + 4 * fr[i] + fb[i]);
        return;
    }
    cage_simpson(t, a, m, fa, fl, fm, 0.5 * tol, depth + 1, sum);
    cage_simpson(t, m, b, fm, fr, fb, 0.5 * tol, depth + 1, sum);
}

/* Element e's tangents at mo into dq, dv.  A kind with a cage (a rolling
   bearing): the tangent turns with the cage, period one pitch 2π/N_b, so
   the one of the linearised rotor is its mean over that pitch about the
   cage's angle at t = 0 (docs/physics.md §4), to 1e-10 of its largest
   entry. */
static void element_tangent(const nl_inst *e, const law_motion *mo, int m, double *dq, double *dv)
{
    const law_kind *k = e->kind;
    lin_tangent t = {.e = e, .mo = mo, .m = m, .nv = 2 * m * m};
    memcpy(t.param, e->el->param, sizeof t.param);
    double J0[2 * NL_MAX_COORD * NL_MAX_COORD];
    int nb = k->cage ? (int)t.param[law_param_of(k->cage_elements)] : 0;
    if (nb < 1) {
        double f[NL_MAX_COORD], da[NL_MAX_COORD * NL_MAX_COORD], o[NL_MAX_OUT];
        k->kernel(t.param, mo, f, dq, dv, k->inertia ? da : NULL, o);
        return;
    }
    double c0 = t.param[law_param_of(k->cage)], pitch = 2 * M_PI / nb;
    double fa[2 * NL_MAX_COORD * NL_MAX_COORD], fm[2 * NL_MAX_COORD * NL_MAX_COORD],
        fb[2 * NL_MAX_COORD * NL_MAX_COORD], sum[2 * NL_MAX_COORD * NL_MAX_COORD] = {0};
    /* the scale of the tolerance from samples a quarter piece apart over
       the whole pitch: the cage position of t = 0 may have no roller loaded
       (a zero tangent there) while others have */
    double scale = 0;
    for (int j = 0; j <= 4 * nb; j++) {
        tangent_at_cage(&t, c0 + pitch * j / (4.0 * nb), J0);
        for (int i = 0; i < t.nv; i++) scale = fmax(scale, fabs(J0[i]));
    }
    /* a pitch in nb pieces, so that no piece lies inside one roller's
       loaded arc by chance of the samples; no load anywhere: no tangent */
    for (int p = 0; p < nb && scale > 0; p++) {
        double a = c0 + pitch * p / nb, b = c0 + pitch * (p + 1) / nb;
        tangent_at_cage(&t, a, fa);
        tangent_at_cage(&t, 0.5 * (a + b), fm);
        tangent_at_cage(&t, b, fb);
        cage_simpson(&t, a, b, fa, fm, fb, 1e-10 * scale * (b - a) / nb, 0, sum);
    }
    for (int i = 0; i < m * m; i++) dq[i] = sum[i] / pitch, dv[i] = sum[m * m + i] / pitch;
}

int lin_about_equilibrium(const ir_model *ir, asm_system *sys, const double *speeds, char *err,
                          size_t errsize)
{
    sta_result r;
    if (sta_solve(ir, 0, 1, &r, err, errsize)) return -1;
    nl_set set;
    if (nl_build(ir, &set, err, errsize)) {
        sta_result_free(&r);
        return -1;
    }
    int rc = 0;
    if (tangent_span(&set) > sys->k && asm_widen(sys, tangent_span(&set)) != 0) {
        snprintf(err, errsize,
                 "out of memory widening the matrices' band to %d for the "
                 "tangents",
                 tangent_span(&set));
        rc = -1;
    }
    for (int i = 0; i < set.count && rc == 0; i++) {
        const nl_inst *e = &set.el[i];
        if (e->kind->internal) continue; /* a crack: its mean, asm_crack_stamp, at every speed */
        int m = e->kind->coords * law_ports(e->kind);
        double pq[NL_MAX_COORD] = {0}, pv[NL_MAX_COORD] = {0}, pa[NL_MAX_COORD] = {0};
        double qe[NL_MAX_ELDOF];
        for (int j = 0; j < e->ndof; j++) qe[j] = r.q[e->dof[j]];
        for (int c = 0; c < m; c++)
            for (int j = 0; j < e->ndof; j++) pq[c] += e->T[c * NL_MAX_ELDOF + j] * qe[j];
        law_motion mo = {.q = pq, .v = pv, .a = pa, .omega = speeds[e->rotor], .jacobian = 1};
        double dq[NL_MAX_COORD * NL_MAX_COORD], dv[NL_MAX_COORD * NL_MAX_COORD];
        element_tangent(e, &mo, m, dq, dv);
        if (scatter_tangent(e, m, dq, sys->K, sys->k) ||
            scatter_tangent(e, m, dv, sys->C, sys->k)) {
            snprintf(err, errsize,
                     "the tangent of element '%s' couples DOFs farther apart than the matrices' "
                     "band",
                     e->el->name);
            rc = -1;
        }
    }
    nl_free(&set);
    sta_result_free(&r);
    return rc;
}
