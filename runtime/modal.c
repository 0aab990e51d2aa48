/*
 * modal.c — from eigenpairs to modes: selection, normalisation, whirl.
 */
#include "runtime/modal.h"

#include "runtime/arnoldi.h"

#include "runtime/eigen.h"
#include "runtime/stability.h"
#include "runtime/sturm.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* |λ| below this fraction of the largest |λ| counts as a rigid-body mode:
   round-off leaves free-body eigenvalues near sqrt(ε) |λ|max. */
#define RIGID_FRACTION 1e-6
/* |Re λ| / |Im λ| beyond which a decaying pair counts as non-oscillating */
#define OVERDAMPED 100.0

const char *modal_whirl_name(modal_whirl w)
{
    switch (w) {
    case WHIRL_FORWARD: return "forward";
    case WHIRL_BACKWARD: return "backward";
    case WHIRL_MIXED: return "mixed";
    case WHIRL_PLANAR: return "planar";
    case WHIRL_NONLATERAL: return "none";
    }
    return "?";
}

double modal_zeta_shown(double zeta, int decimals)
{
    return fabs(zeta) < 0.5 * pow(10.0, -decimals) ? 0.0 : zeta;
}

void modal_orbit(double complex X, double complex Y, double *rf, double *rb)
{
    *rf = 0.5 * cabs(X + I * Y);
    *rb = 0.5 * cabs(X - I * Y);
}

double modal_mac(int n, const double complex *a, const double complex *b)
{
    double complex ab = 0;
    double aa = 0, bb = 0;
    for (int i = 0; i < n; i++) {
        ab += conj(a[i]) * b[i];
        aa += creal(conj(a[i]) * a[i]);
        bb += creal(conj(b[i]) * b[i]);
    }
    if (aa == 0 || bb == 0) return 0;
    return creal(ab * conj(ab)) / (aa * bb);
}

/* Points whose orbits describe a mode: every node's (x, y), and on rigid
   rotors the stations and bearing seats off the centre of gravity (a tilt
   shows only there), or ± the radius of gyration if there are none.
   Point p moves as X = φ[x] + a φ[θy], Y = φ[y] − a φ[θx]. */
typedef struct mpoint {
    int node;
    double a;
} mpoint;

static int add_point(mpoint *pts, int n, int cap, int node, double a)
{
    for (int i = 0; i < n; i++)
        if (pts[i].node == node && fabs(pts[i].a - a) < 1e-12) return n;
    if (n < cap) pts[n].node = node, pts[n].a = a, n++;
    return n;
}

/* The points into *out; how many, or −1 when out of memory. */
static int mode_points(const ir_model *ir, mpoint **out)
{
    int cap = ir->nnodes + ir->nstations + 2 * ir->nbearings + 2 * ir->nrotors + 1, n = 0;
    mpoint *pts = malloc((size_t)cap * sizeof *pts);
    if (!pts) return -1;
    for (int k = 0; k < ir->nnodes; k++) n = add_point(pts, n, cap, k, 0.0);
    for (int s = 0; s < ir->nstations; s++)
        if (ir->stations[s].offset != 0.0)
            n = add_point(pts, n, cap, ir->stations[s].node, ir->stations[s].offset);
    for (int b = 0; b < ir->nbearings; b++) {
        const ir_bearing *br = &ir->bearings[b];
        if (br->offset_a != 0.0) n = add_point(pts, n, cap, br->node_a, br->offset_a);
        if (br->node_b >= 0 && br->offset_b != 0.0)
            n = add_point(pts, n, cap, br->node_b, br->offset_b);
    }
    for (int d = 0; d < ir->ndisks; d++) {
        const ir_rotor *r = &ir->rotors[ir->disks[d].rotor];
        const ir_disk *dk = &ir->disks[d];
        if (!r->rigid || dk->mass <= 0) continue;
        int has = 0;
        for (int i = 0; i < n; i++) has |= pts[i].node == dk->node && pts[i].a != 0.0;
        if (has) continue;
        double rg = sqrt(dk->Id / dk->mass);
        if (rg > 0) {
            n = add_point(pts, n, cap, dk->node, rg);
            n = add_point(pts, n, cap, dk->node, -rg);
        }
    }
    *out = pts;
    return n;
}

void modal_point_xy(const ir_model *ir, const double complex *phi, int node, double a,
                    double complex *X, double complex *Y)
{
    const int *dof = ir->nodes[node].dof;
    *X = dof[IR_UX] >= 0 ? phi[dof[IR_UX]] : 0; /* a held DOF does not move */
    *Y = dof[IR_UY] >= 0 ? phi[dof[IR_UY]] : 0;
    if (a != 0.0 && dof[IR_RX] >= 0) {
        *X += a * phi[dof[IR_RY]];
        *Y -= a * phi[dof[IR_RX]];
    }
}

static void point_xy(const ir_model *ir, const double complex *phi, mpoint p, double complex *X,
                     double complex *Y)
{
    modal_point_xy(ir, phi, p.node, p.a, X, Y);
}

/* Scale φ so the largest orbit semi-axis is 1 and that point's larger
   lateral component is real and positive.  A mode without lateral motion
   (torsion, axial) is scaled by its largest DOF. */
static void normalise(const ir_model *ir, const mpoint *pts, int npts, double complex *phi, int n)
{
    double best = 0, maxdof = 0;
    double complex ref = 0, refdof = 0;
    for (int i = 0; i < n; i++)
        if (cabs(phi[i]) > maxdof) maxdof = cabs(phi[i]), refdof = phi[i];
    for (int k = 0; k < npts; k++) {
        double complex X, Y;
        point_xy(ir, phi, pts[k], &X, &Y);
        double rf, rb;
        modal_orbit(X, Y, &rf, &rb);
        if (rf + rb > best * (1 + 1e-12)) {
            best = rf + rb;
            ref = cabs(X) >= cabs(Y) ? X : Y;
        }
    }
    if (best <= 1e-9 * maxdof) {
        ref = refdof;
        best = 1.0;
    }
    if (cabs(ref) == 0) return;
    double complex s = conj(ref) / cabs(ref) / best;
    for (int i = 0; i < n; i++) phi[i] *= s;
}

/* Whirl sense of a normalised mode, relative to +z times spin_sign. */
static void classify_whirl(const ir_model *ir, const mpoint *pts, int npts, modal_mode *md,
                           double spin_sign)
{
    double sf = 0, sb = 0, maxdof = 0;
    int nf = 0, nb = 0;
    for (int i = 0; i < ir->ndof; i++) maxdof = fmax(maxdof, cabs(md->phi[i]));
    for (int k = 0; k < npts; k++) {
        if (ir->nodes[pts[k].node].kind == IR_NODE_PEDESTAL) continue;
        double complex X, Y;
        point_xy(ir, md->phi, pts[k], &X, &Y);
        double rf, rb;
        modal_orbit(X, Y, &rf, &rb);
        if (spin_sign < 0) {
            double t = rf;
            rf = rb;
            rb = t;
        }
        sf += rf * rf;
        sb += rb * rb;
        if (rf + rb < 1e-3) continue;                    /* too small to say (largest is 1) */
        if (fabs(rf - rb) <= 1e-6 * (rf + rb)) continue; /* straight line */
        if (rf > rb)
            nf++;
        else
            nb++;
    }
    md->forward_fraction = sf + sb > 0 ? sf / (sf + sb) : 0.5;
    if (sqrt(sf + sb) <= 1e-9 * maxdof)
        md->whirl = WHIRL_NONLATERAL;
    else if (nf && !nb)
        md->whirl = WHIRL_FORWARD;
    else if (nb && !nf)
        md->whirl = WHIRL_BACKWARD;
    else if (!nf && !nb)
        md->whirl = WHIRL_PLANAR;
    else
        md->whirl = WHIRL_MIXED;
}

/* Forward (+1) or backward (−1) circular content of φ at every point:
   Σ_p |X_p ± i Y_p|², as a Hermitian form on a pair of vectors. */
static void circular_form(const ir_model *ir, const mpoint *pts, int npts, const double complex *u,
                          const double complex *v, double sign, double complex F[4])
{
    F[0] = F[1] = F[2] = F[3] = 0;
    for (int k = 0; k < npts; k++) {
        double complex Xu, Yu, Xv, Yv;
        point_xy(ir, u, pts[k], &Xu, &Yu);
        point_xy(ir, v, pts[k], &Xv, &Yv);
        double complex a = Xu + sign * I * Yu, b = Xv + sign * I * Yv;
        F[0] += conj(a) * a;
        F[1] += conj(a) * b;
        F[2] += conj(b) * a;
        F[3] += conj(b) * b;
    }
}

/* A degenerate pair (isotropic supports, no gyroscopic split, e.g. at rest)
   has no preferred basis; present it as its backward and forward circular
   modes, the limit of Ω → 0+.  Solves the 2×2 Hermitian problem
   F c = μ (F + B) c; the largest μ is the most forward combination.
   0, or −1 when out of memory. */
static int split_pair(const ir_model *ir, const mpoint *pts, int npts, int n, double complex *u,
                      double complex *v)
{
    double complex F[4], B[4], T[4];
    circular_form(ir, pts, npts, u, v, 1.0, F);
    circular_form(ir, pts, npts, u, v, -1.0, B);
    for (int i = 0; i < 4; i++) T[i] = F[i] + B[i];
    /* det(F − μT) = 0: a μ² + b μ + c = 0 with real coefficients */
    double a = creal(T[0] * T[3] - T[1] * T[2]);
    double b = -creal(F[0] * T[3] + F[3] * T[0] - F[1] * T[2] - F[2] * T[1]);
    double c = creal(F[0] * F[3] - F[1] * F[2]);
    double scale = creal(T[0] + T[3]);
    if (!(scale > 0) || fabs(a) < 1e-12 * scale * scale) return 0; /* no lateral motion */
    double disc = sqrt(fmax(b * b - 4 * a * c, 0.0));
    double mu[2] = {(-b - disc) / (2 * a), (-b + disc) / (2 * a)}; /* backward, forward */
    double complex *w = malloc(2 * (size_t)n * sizeof *w);
    if (!w) return -1;
    for (int r = 0; r < 2; r++) {
        /* null vector of (F − μT): (−(F01 − μT01), F00 − μT00) or from row 2 */
        double complex m00 = F[0] - mu[r] * T[0], m01 = F[1] - mu[r] * T[1];
        double complex m10 = F[2] - mu[r] * T[2], m11 = F[3] - mu[r] * T[3];
        double complex c0 = -m01, c1 = m00;
        if (cabs(m10) + cabs(m11) > cabs(m00) + cabs(m01)) c0 = -m11, c1 = m10;
        if (cabs(c0) + cabs(c1) == 0) c0 = r == 0, c1 = r == 1;
        for (int i = 0; i < n; i++) w[r * (size_t)n + i] = c0 * u[i] + c1 * v[i];
    }
    memcpy(u, w, (size_t)n * sizeof *u);
    memcpy(v, w + n, (size_t)n * sizeof *v);
    free(w);
    return 0;
}

static int by_frequency(const void *a, const void *b)
{
    const modal_mode *x = a, *y = b;
    return x->freq < y->freq ? -1 : x->freq > y->freq;
}

static void rk4_limit(const eig_result *e, modal_result *out)
{
    if (e->singular_mass) {
        out->rk4_step = 0.0; /* massless DOFs: the first-order form has no M⁻¹ */
        return;
    }
    int lim;
    out->rk4_step = stab_rk4_step(e->lambda, e->count, &lim);
    out->rk4_limit_freq = lim >= 0 ? cabs(e->lambda[lim]) : 0.0;
}

/* Split degenerate pairs, normalise the shapes, classify their whirl.
   0, or −1 when out of memory. */
static int shape_modes(const ir_model *ir, double spin_sign, modal_result *out)
{
    mpoint *pts;
    int npts = mode_points(ir, &pts), rc = npts < 0 ? -1 : 0;
    for (int k = 0; rc == 0 && k + 1 < out->nmodes; k++) {
        modal_mode *a = &out->modes[k], *b = &out->modes[k + 1];
        int triple = k + 2 < out->nmodes &&
                     cabs(out->modes[k + 2].lambda - b->lambda) <= 1e-8 * cabs(b->lambda);
        if (cabs(a->lambda - b->lambda) <= 1e-8 * cabs(a->lambda) && !triple) {
            rc = split_pair(ir, pts, npts, out->n, a->phi, b->phi);
            k++;
        }
    }
    for (int k = 0; rc == 0 && k < out->nmodes; k++) {
        normalise(ir, pts, npts, out->modes[k].phi, out->n);
        classify_whirl(ir, pts, npts, &out->modes[k], spin_sign);
    }
    if (npts >= 0) free(pts);
    return rc;
}

/* Keep oscillating modes (Im λ > 0), drop rigid-body and real ones.
   0, or −1 when out of memory. */
static int select_modes(const ir_model *ir, const eig_result *e, double spin_sign, int max_modes,
                        modal_result *out)
{
    int n = e->n;
    for (int j = 0; j < e->count; j++)
        if (cabs(e->lambda[j]) > out->lambda_max) out->lambda_max = cabs(e->lambda[j]);
    double rigid = RIGID_FRACTION * out->lambda_max;
    out->modes = calloc((size_t)(e->count ? e->count : 1), sizeof *out->modes);
    if (!out->modes) return -1;
    for (int j = 0; j < e->count; j++) {
        double complex l = e->lambda[j];
        if (cabs(l) <= rigid) {
            out->nrigid++; /* two eigenvalues (λ² = 0) per rigid-body mode */
            continue;
        }
        if (creal(l) > 1e-9 * cabs(l)) out->nunstable += cimag(l) >= 0;
        /* real, or overdamped in effect: a pair that decays by more than
           e^(−200π) a turn (|Re λ| > 100 |Im λ|, ζ > 0.99995) — at speed,
           gyroscopic coupling turns an overdamped pair (a high mode under
           stiffness-proportional damping) into such a slowly turning one */
        if (fabs(cimag(l)) <= 1e-9 * cabs(l) || -creal(l) > OVERDAMPED * fabs(cimag(l))) {
            out->nreal++;
            continue;
        }
        if (cimag(l) < 0) continue;
        if (fabs(creal(l)) <= 1e-10 * cabs(l)) l = I * cimag(l); /* round-off, not damping */
        modal_mode *md = &out->modes[out->nmodes++];
        md->lambda = l;
        md->freq = cimag(l);
        md->wn = cabs(l);
        md->zeta = -creal(l) / cabs(l);
        md->logdec = -2.0 * M_PI * creal(l) / cimag(l);
        md->eig_index = j;
    }
    out->nrigid = (out->nrigid + 1) / 2;
    qsort(out->modes, (size_t)out->nmodes, sizeof *out->modes, by_frequency);
    if (out->nmodes > max_modes) out->nmodes = max_modes;
    for (int k = 0; k < out->nmodes; k++) {
        modal_mode *md = &out->modes[k];
        md->phi = malloc((size_t)n * sizeof *md->phi);
        if (!md->phi) return -1;
        memcpy(md->phi, e->phi + (size_t)md->eig_index * n, (size_t)n * sizeof *md->phi);
    }
    return shape_modes(ir, spin_sign, out);
}

int modal_solve(const ir_model *ir, const asm_system *sys, const double *speeds, double spin_sign,
                int max_modes, modal_result *out, char *err, size_t errsize)
{
    memset(out, 0, sizeof *out);
    int n = sys->n;
    out->n = n;
    if (n == 0) {
        snprintf(err, errsize, "the model has no free degree of freedom (everything is held)");
        return -1;
    }
    if (n > MODAL_MAX_DOF) {
        snprintf(err, errsize,
                 "the model has %d DOFs; the dense eigen-solver handles at most %d (it would need "
                 "about %.0f GB and time growing with the cube of the DOFs): use fewer elements",
                 n, MODAL_MAX_DOF, 20.0 * 8 * (double)n * n / 1e9);
        return -1;
    }
    /* the eigen-solver is dense: M, D and K as dense n×n matrices here */
    size_t nn = (size_t)n * n;
    double *M = malloc(nn * sizeof *M + 1), *D = malloc(nn * sizeof *D + 1),
           *K = malloc(nn * sizeof *K + 1);
    if (!M || !D || !K) {
        free(M), free(D), free(K);
        snprintf(err, errsize, "out of memory for the dense matrices of the modes of %d DOFs", n);
        return -1;
    }
    asm_dense(sys, speeds, M, D, K);
    eig_result e;
    int rc = eig_quadratic(n, M, D, K, &e, err, errsize);
    free(M), free(D), free(K);
    if (rc) return -1;
    out->singular_mass = e.singular_mass;
    rc = select_modes(ir, &e, spin_sign, max_modes, out);
    if (rc == 0) rk4_limit(&e, out);
    eig_free(&e);
    if (rc) {
        modal_free(out);
        snprintf(err, errsize, "out of memory for the modes of %d DOFs", n);
    }
    return rc;
}

/* Whether the lowest modes go to the banded Arnoldi solver: systems of at
   least MODAL_ARNOLDI_MIN DOFs asking for few of their modes, unless
   WHIRL_EIGEN says "dense" (or "arnoldi": every system of 4 DOFs or more,
   for the tests that compare the two). */
static int use_arnoldi(const asm_system *sys, int max_modes)
{
    const char *e = getenv("WHIRL_EIGEN");
    if (e && !strcmp(e, "dense")) return 0;
    if (e && !strcmp(e, "arnoldi")) return sys->n >= 4;
    return sys->n >= MODAL_ARNOLDI_MIN && 4 * max_modes + 40 <= sys->n;
}

/* A real shift below the lowest modes: 1e-4 of sqrt(max K_ii / max M_ii). */
static double arnoldi_shift(const asm_system *sys)
{
    double km = 0, mm = 0;
    for (int j = 0; j < sys->n; j++) {
        size_t at = (size_t)2 * sys->k + (size_t)j * sys->K->ld;
        km = fmax(km, fabs(sys->K->a[at])), mm = fmax(mm, fabs(sys->M->a[at]));
    }
    return km > 0 && mm > 0 ? -1e-4 * sqrt(km / mm) : -1e-3;
}

/* The eigenvalue count a solve like this one needs: those within the
   radius its completeness test asks for, 2 top − σ, widened by 10 % and
   four more, so that the next speed of a sweep, whose spectrum has moved a
   little, still passes the test (it is checked again there). */
static int nev_needed(const eig_result *e, double sigma, double top)
{
    int need = 4;
    for (int j = 0; j < e->count; j++)
        need += cabs(e->lambda[j] - sigma) <= 1.1 * (2 * top - sigma);
    return need;
}

static int lowest_by_test(const ir_model *ir, const asm_system *sys, const double *speeds,
                          double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                          int dense_ok, char *err, size_t errsize);

/* The banded matrices at the speeds, for the inertia count (sturm.h). */
typedef struct lowest_bands {
    band_mat *M, *D, *K;
} lowest_bands;

static void bands_free(lowest_bands *b)
{
    band_free(b->M), band_free(b->D), band_free(b->K);
}

/* Whether the system at these speeds is conservative and gyroscopic with
   K positive definite (sturm.h), its matrices then in b.  0 or 1; −1 out
   of memory. */
static int bands_conservative(const asm_system *sys, const double *speeds, lowest_bands *b)
{
    b->M = band_create(sys->n, sys->k), b->D = band_create(sys->n, sys->k);
    b->K = band_create(sys->n, sys->k);
    if (!b->M || !b->D || !b->K) return -1;
    asm_band_at(sys, speeds, b->M, b->D, b->K);
    int below = -1;
    if (!sturm_conservative(b->M, b->D, b->K)) return 0;
    int rc = sturm_count(b->M, b->D, b->K, 0.0, &below);
    return rc == -2 ? -1 : rc == 0 && below == 0;
}

/* The lowest natural frequency found above `top` by more than 1e-6 of it
   (0: none), and how many found lie in (0, wc) for a cut wc. */
static double next_above(const eig_result *e, double top)
{
    double next = 0;
    for (int j = 0; j < e->count; j++) {
        double f = cimag(e->lambda[j]);
        if (f > top * (1 + 1e-6) && (next == 0 || f < next)) next = f;
    }
    return next;
}

static int found_below(const eig_result *e, double wc)
{
    int c = 0;
    for (int j = 0; j < e->count; j++) c += cimag(e->lambda[j]) > 0 && cimag(e->lambda[j]) < wc;
    return c;
}

/* The lowest max_modes of a conservative system by Arnoldi on 2 max_modes
   + 4 eigenvalues, proved complete by the inertia count at a frequency wc
   between the highest mode kept and the next one found: as many natural
   frequencies below wc as were found there (docs/physics.md §4).  0 with
   out filled; 1 when the count cannot decide (the caller's test then
   does); −1 with a message. */
static int lowest_by_count(const ir_model *ir, const asm_system *sys, const double *speeds,
                           double spin_sign, int max_modes, double sigma, const lowest_bands *b,
                           arn_start *start, modal_result *out, char *err, size_t errsize)
{
    int n = sys->n;
    for (int nev = 2 * max_modes + 4, tries = 0; tries < 3 && 2 * nev <= n; tries++) {
        eig_result e;
        if (arn_quadratic(sys, speeds, nev, sigma, start, &e, err, errsize)) return 1;
        memset(out, 0, sizeof *out);
        out->n = n;
        int rc = select_modes(ir, &e, spin_sign, max_modes, out), below = -1, cut = -1;
        if (rc == 0 && e.infinite > 0 && e.count + e.infinite >= nev) { /* every finite one */
            eig_free(&e);
            out->lambda_max = NAN, out->rk4_step = 0.0;
            return 0;
        }
        double top = rc == 0 && out->nmodes == max_modes ? out->modes[max_modes - 1].freq : 0;
        double next = top > 0 && e.count >= nev ? next_above(&e, top) : 0;
        if (next > 0) {
            int c = sturm_count(b->M, b->D, b->K, 0.5 * (top + next), &below);
            cut = found_below(&e, 0.5 * (top + next));
            if (c == -2) rc = -1;
            if (c == -1) below = -2; /* undecided */
        }
        eig_free(&e);
        if (rc) {
            modal_free(out);
            return snprintf(err, errsize, "out of memory for the modes of %d DOFs", n), -1;
        }
        if (below >= 0 && below == cut) {
            out->lambda_max = NAN; /* of the modes found only: not the system's */
            out->rk4_step = 0.0;
            return 0;
        }
        modal_free(out);
        if (below == -2 || (below >= 0 && below < cut)) return 1; /* the count disagrees */
        /* modes missing below the cut (below > cut), or too few found */
        nev = below > cut && 2 * below + 4 > 3 * nev / 2 ? 2 * below + 4 : 3 * nev / 2;
    }
    return 1;
}

static int solve_lowest(const ir_model *ir, const asm_system *sys, const double *speeds,
                        double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                        int dense_ok, char *err, size_t errsize)
{
    if (!use_arnoldi(sys, max_modes))
        return dense_ok ? modal_solve(ir, sys, speeds, spin_sign, max_modes, out, err, errsize)
                        : MODAL_NEEDS_DENSE;
    lowest_bands b = {0};
    int cons = bands_conservative(sys, speeds, &b), rc = 1;
    if (cons == 1)
        rc = lowest_by_count(ir, sys, speeds, spin_sign, max_modes, arnoldi_shift(sys), &b,
                             warm ? &warm->start : NULL, out, err, errsize);
    bands_free(&b);
    if (cons < 0)
        return snprintf(err, errsize, "out of memory for the modes of %d DOFs", sys->n), -1;
    if (rc <= 0) return rc;
    return lowest_by_test(ir, sys, speeds, spin_sign, max_modes, warm, out, dense_ok, err, errsize);
}

int modal_solve_lowest(const ir_model *ir, const asm_system *sys, const double *speeds,
                       double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                       char *err, size_t errsize)
{
    return solve_lowest(ir, sys, speeds, spin_sign, max_modes, warm, out, 1, err, errsize);
}

int modal_solve_banded(const ir_model *ir, const asm_system *sys, const double *speeds,
                       double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                       char *err, size_t errsize)
{
    return solve_lowest(ir, sys, speeds, spin_sign, max_modes, warm, out, 0, err, errsize);
}

/* The lowest max_modes of any system, proved complete by the radius of the
   eigenvalues found (docs/physics.md §4), else by the dense solver. */
static int lowest_by_test(const ir_model *ir, const asm_system *sys, const double *speeds,
                          double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                          int dense_ok, char *err, size_t errsize)
{
    int n = sys->n, first = 3 * max_modes + 12;
    if (warm && warm->modes == max_modes && warm->nev_hint >= 2 * max_modes &&
        warm->nev_hint < first)
        first = warm->nev_hint;
    double sigma = arnoldi_shift(sys);
    for (int nev = first;; nev = 3 * nev / 2) {
        if (nev > 2 * n - 2) nev = 2 * n - 2;
        eig_result e;
        if (arn_quadratic(sys, speeds, nev, sigma, warm ? &warm->start : NULL, &e, err,
                          errsize)) /* the dense one decides */
            return dense_ok ? modal_solve(ir, sys, speeds, spin_sign, max_modes, out, err, errsize)
                            : MODAL_NEEDS_DENSE;
        double R = 0; /* every eigenvalue within R of σ was found */
        for (int j = 0; j < e.count; j++) R = fmax(R, cabs(e.lambda[j] - sigma));
        memset(out, 0, sizeof *out);
        out->n = n;
        int rc = select_modes(ir, &e, spin_sign, max_modes, out), found = e.count + e.infinite;
        /* complete when the highest mode kept lies within (R − |σ|)/2: a
           mode missed has |λ − σ| > R, so one below that frequency would
           need |Re λ| > √3 of it, ζ > 0.87 (a heavily damped mode, not a
           critical speed) */
        double top = rc == 0 && out->nmodes ? out->modes[out->nmodes - 1].freq : 0;
        int complete = found >= nev && (e.infinite > 0 || /* every finite one: above */
                                        (out->nmodes == max_modes && top <= (R + sigma) / 2));
        if (complete && warm) warm->modes = max_modes, warm->nev_hint = nev_needed(&e, sigma, top);
        eig_free(&e);
        if (rc) {
            modal_free(out);
            return snprintf(err, errsize, "out of memory for the modes of %d DOFs", n), -1;
        }
        if (complete) {
            out->lambda_max = NAN; /* of the modes found only: not the system's */
            out->rk4_step = 0.0;
            return 0;
        }
        modal_free(out);
        /* not converged (a multiple eigenvalue), or most of the spectrum
           wanted: the dense solver is cheaper */
        if (found < nev || nev >= 2 * n - 2 || 2 * nev > n)
            return dense_ok ? modal_solve(ir, sys, speeds, spin_sign, max_modes, out, err, errsize)
                            : MODAL_NEEDS_DENSE;
    }
}

void modal_warm_free(modal_warm *w)
{
    arn_start_free(&w->start);
    w->modes = w->nev_hint = 0;
}

void modal_free(modal_result *r)
{
    if (r->modes)
        for (int k = 0; k < r->nmodes; k++) free(r->modes[k].phi);
    free(r->modes);
    memset(r, 0, sizeof *r);
}
