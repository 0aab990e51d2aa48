/*
 * shaft.h — Timoshenko shaft element: mass, gyroscopic and stiffness matrices.
 *
 * Pure functions of the element's geometry and material; shared by the
 * interpreter's assembly and the emitter (docs/physics.md §2).
 *
 * Formulation: the "interdependent interpolation" Timoshenko beam element
 * (Friedman & Kosmatka 1993; Nelson 1980; Friswell et al. 2010, §5.4.3):
 * cubic displacement and quadratic rotation shape functions that satisfy the
 * homogeneous Timoshenko equations, so shear strain is constant along the
 * element.  φ = 12 EI / (κ G A L²).  The matrices are the exact integrals
 *     K  = ∫ EI Nβ'ᵀNβ' dz + ∫ κGA (Nw' − Nβ)ᵀ(Nw' − Nβ) dz
 *     Mt = ∫ ρA NwᵀNw dz,   Mr = ∫ ρI NβᵀNβ dz,
 *     G  = ∫ ρJ (RθᵀRψ − RψᵀRθ) dz      (J = 2I, per unit speed)
 * evaluated by 4-point Gauss–Legendre quadrature, exact for these
 * polynomials (degree ≤ 6).  Shear coefficient: Cowper (1966) for a
 * hollow circular section.
 *
 * Rayleigh and Euler–Bernoulli elements (shaft_with_theory) are the same
 * element with φ = 0 and, for Euler–Bernoulli, without ρI and ρJ.
 *
 * Sections of several layers (a sleeve, a mass-only layer), tapered
 * (conical) layers and the geometric stiffness of an axial force are at
 * the end (shaft_layer; docs/physics.md §2c, §2d).
 *
 * Element DOFs: (x1, y1, θx1, θy1, x2, y2, θx2, θy2) with θy = ∂x/∂z and
 * θx = −∂y/∂z.  The x–z plane uses planar DOFs (x, θy), the y–z plane
 * (y, −θx).  All matrices are row-major.
 */
#ifndef WHIRL_KERNEL_SHAFT_H
#define WHIRL_KERNEL_SHAFT_H

#include "runtime/laws/quadrature.h"

#include <math.h>
#include <string.h>

typedef struct shaft_props {
    double L;          /* length, m */
    double EI, kGA;    /* bending and shear rigidity */
    double rhoA, rhoI; /* mass and diametral inertia per length */
    double GJ, EA;     /* torsional and axial rigidity */
    double rhoJ;       /* polar inertia per length (= 2 ρI) */
    double phi;        /* shear parameter 12EI/(κGAL²) */
    double rotary;     /* 1: the rotary (and gyroscopic) inertia of the section; 0: none */
} shaft_props;

/* The beam theory of an element: Timoshenko (shear and rotary inertia, the
   default), Rayleigh (rotary inertia, no shear), Euler–Bernoulli (neither:
   textbook beams; the gyroscopic moments of the section go with its rotary
   inertia). */
typedef enum shaft_theory {
    SHAFT_TIMOSHENKO = 0,
    SHAFT_RAYLEIGH = 1,
    SHAFT_EULER_BERNOULLI = 2
} shaft_theory;

static inline double shaft_area(double od, double id)
{
    return M_PI / 4.0 * (od * od - id * id);
}

static inline double shaft_second_moment(double od, double id)
{
    return M_PI / 64.0 * (od * od * od * od - id * id * id * id);
}

/* Cowper (1966), hollow circular section, m = id/od:
   κ = 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²); solid: 6(1+ν)/(7+6ν). */
static inline double shaft_cowper_kappa(double od, double id, double nu)
{
    double m = id / od, m2 = m * m, a = (1.0 + m2) * (1.0 + m2);
    return 6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2);
}

static inline shaft_props shaft_properties(double L, double od, double id, double rho, double E,
                                           double G)
{
    shaft_props p;
    double A = shaft_area(od, id), Ixx = shaft_second_moment(od, id);
    double nu = E / (2.0 * G) - 1.0;
    p.L = L;
    p.EI = E * Ixx;
    p.kGA = shaft_cowper_kappa(od, id, nu) * G * A;
    p.rhoA = rho * A;
    p.rhoI = rho * Ixx;
    p.GJ = G * 2.0 * Ixx;
    p.EA = E * A;
    p.rhoJ = rho * 2.0 * Ixx;
    p.phi = 12.0 * p.EI / (p.kGA * L * L);
    p.rotary = 1.0;
    return p;
}

/* The element under another beam theory: without shear, φ = 0 (the shape
   functions become Hermite cubics, whose rotation is the slope) and no
   shear energy; Euler–Bernoulli drops the section's rotary inertia too.
   Torsion keeps its polar inertia. */
static inline shaft_props shaft_with_theory(shaft_props p, int theory)
{
    if (theory != SHAFT_TIMOSHENKO) p.phi = 0.0, p.kGA = 0.0;
    if (theory == SHAFT_EULER_BERNOULLI) p.rotary = 0.0;
    return p;
}

/* Shape functions at ξ = z/L: displacement Nw, rotation Nβ, and their
   z-derivatives, for planar DOFs (w1, β1, w2, β2). */
static inline void shaft_shape(double xi, double L, double phi, double Nw[4], double Nb[4],
                               double dNw[4], double dNb[4])
{
    double c = 1.0 / (1.0 + phi), x2 = xi * xi, x3 = x2 * xi;
    Nw[0] = c * (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - xi));
    Nw[1] = c * L * (xi - 2.0 * x2 + x3 + 0.5 * phi * (xi - x2));
    Nw[2] = c * (3.0 * x2 - 2.0 * x3 + phi * xi);
    Nw[3] = c * L * (-x2 + x3 + 0.5 * phi * (x2 - xi));
    Nb[0] = c * 6.0 * (x2 - xi) / L;
    Nb[1] = c * (1.0 - 4.0 * xi + 3.0 * x2 + phi * (1.0 - xi));
    Nb[2] = -Nb[0];
    Nb[3] = c * (-2.0 * xi + 3.0 * x2 + phi * xi);
    dNw[0] = c * (-6.0 * xi + 6.0 * x2 - phi) / L;
    dNw[1] = c * (1.0 - 4.0 * xi + 3.0 * x2 + 0.5 * phi * (1.0 - 2.0 * xi));
    dNw[2] = -dNw[0];
    dNw[3] = c * (-2.0 * xi + 3.0 * x2 + 0.5 * phi * (2.0 * xi - 1.0));
    dNb[0] = c * 6.0 * (2.0 * xi - 1.0) / (L * L);
    dNb[1] = c * (-4.0 + 6.0 * xi - phi) / L;
    dNb[2] = -dNb[0];
    dNb[3] = c * (-2.0 + 6.0 * xi + phi) / L;
}

/* Adds one quadrature point's share (weight w, in m) of the integrals
   (2.5) of docs/physics.md to M, G and K: the section's properties p at
   that point, and the shape functions there (shaft_add_shapes), or those
   of shear parameter phi at ξ = xi (shaft_add_point). */
static inline void shaft_add_shapes(const shaft_props *p, const double Nw[4], const double Nb[4],
                                    const double dNw[4], const double dNb[4], double w,
                                    double M[64], double G[64], double K[64])
{
    /* planar DOF j of the x–z plane is element DOF ix[j]; of the y–z plane iy[j], sign sy[j] */
    static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    static const double sy[4] = {1.0, -1.0, 1.0, -1.0};
    double gam[4];
    for (int j = 0; j < 4; j++) gam[j] = dNw[j] - Nb[j];
    double Rpsi[8] = {0}, Rtheta[8] = {0}; /* θy and θx as rows over element DOFs */
    for (int j = 0; j < 4; j++) {
        Rpsi[ix[j]] = Nb[j];
        Rtheta[iy[j]] = -sy[j] * Nb[j];
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double k = w * (p->EI * dNb[i] * dNb[j] + p->kGA * gam[i] * gam[j]);
            double m = w * (p->rhoA * Nw[i] * Nw[j] + p->rotary * p->rhoI * Nb[i] * Nb[j]);
            K[ix[i] * 8 + ix[j]] += k;
            M[ix[i] * 8 + ix[j]] += m;
            K[iy[i] * 8 + iy[j]] += sy[i] * sy[j] * k;
            M[iy[i] * 8 + iy[j]] += sy[i] * sy[j] * m;
        }
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++)
            G[i * 8 + j] += w * p->rotary * p->rhoJ * (Rtheta[i] * Rpsi[j] - Rpsi[i] * Rtheta[j]);
}

static inline void shaft_add_point(const shaft_props *p, double phi, double xi, double w,
                                   double M[64], double G[64], double K[64])
{
    double Nw[4], Nb[4], dNw[4], dNb[4];
    shaft_shape(xi, p->L, phi, Nw, Nb, dNw, dNb);
    shaft_add_shapes(p, Nw, Nb, dNw, dNb, w, M, G, K);
}

/* Element matrices: M = Mt + Mr, G (gyroscopic, per rad/s of spin), K. */
static inline void shaft_lateral_matrices(const shaft_props *p, double M[64], double G[64],
                                          double K[64])
{
    const double *gx = quad_gl4_x, *gw = quad_gl4_w; /* runtime/laws/quadrature.h */
    memset(M, 0, 64 * sizeof *M);
    memset(G, 0, 64 * sizeof *G);
    memset(K, 0, 64 * sizeof *K);
    for (int q = 0; q < 4; q++)
        shaft_add_point(p, p->phi, 0.5 * (1.0 + gx[q]), 0.5 * gw[q] * p->L, M, G, K);
}

/* A two-node bar of length L, stiffness EA (or GJ) and inertia ρA (or ρJ)
   per length: K = (EA/L)[[1, −1], [−1, 1]], consistent mass
   M = (ρA L/6)[[2, 1], [1, 2]]. */
static inline void shaft_bar_matrices(double stiffness, double inertia, double L, double M[4],
                                      double K[4])
{
    double k = stiffness / L, m = inertia * L / 6.0;
    K[0] = K[3] = k;
    K[1] = K[2] = -k;
    M[0] = M[3] = 2.0 * m;
    M[1] = M[2] = m;
}

/* The element as a bar in torsion (θz1, θz2) and in tension (z1, z2). */
static inline void shaft_torsion_matrices(const shaft_props *p, double M[4], double K[4])
{
    shaft_bar_matrices(p->GJ, p->rhoJ, p->L, M, K);
}

static inline void shaft_axial_matrices(const shaft_props *p, double M[4], double K[4])
{
    shaft_bar_matrices(p->EA, p->rhoA, p->L, M, K);
}

/* --- sections of several layers, tapered (conical) elements, axial load ------- */

/* Layers of one section: the section's own tube and at most three more. */
enum { SHAFT_MAX_LAYERS = 4 };

/* One layer of an element: a tube of one material whose outer and inner
   diameters vary linearly from the element's left end (od1, id1) to its
   right end (od2, id2) — a cone when they differ.  A layer without
   stiffness (stiff = 0: a sleeve, a winding, a shrunk-on hub that does not
   carry bending) adds its mass and inertia only. */
typedef struct shaft_layer {
    double od1, id1, od2, id2; /* m */
    double rho, E, G;          /* kg/m^3, Pa, Pa */
    int stiff;                 /* 1: carries bending, shear, torsion and tension */
} shaft_layer;

/* 1 when no layer tapers: the uniform element (shaft_lateral_matrices). */
static inline int shaft_layers_uniform(const shaft_layer *ly, int n)
{
    for (int i = 0; i < n; i++)
        if (ly[i].od1 != ly[i].od2 || ly[i].id1 != ly[i].id2) return 0;
    return 1;
}

/* The section of n layers at ξ = z/L of an element of length L: the sums
   of the layers' rigidities (of those with stiffness) and inertias — the
   layers bend as one section — and φ = 12 ΣEI / (ΣκGA L²).  Layer 0 is
   the section's own tube and always has stiffness.  One layer gives
   shaft_properties of its diameters exactly. */
static inline shaft_props shaft_layers_at(const shaft_layer *ly, int n, double L, double xi)
{
    shaft_props p = {0};
    for (int i = 0; i < n; i++) {
        double od = ly[i].od1 + (ly[i].od2 - ly[i].od1) * xi;
        double id = ly[i].id1 + (ly[i].id2 - ly[i].id1) * xi;
        shaft_props q = shaft_properties(L, od, id, ly[i].rho, ly[i].E, ly[i].G);
        if (!ly[i].stiff) q.EI = q.kGA = q.GJ = q.EA = 0.0;
        if (i == 0) {
            p = q;
            continue;
        }
        p.EI += q.EI, p.kGA += q.kGA, p.rhoA += q.rhoA, p.rhoI += q.rhoI;
        p.GJ += q.GJ, p.EA += q.EA, p.rhoJ += q.rhoJ;
    }
    p.phi = 12.0 * p.EI / (p.kGA * L * L);
    return p;
}

/* The lateral matrices of an element of n layers under a beam theory
   (docs/physics.md §2c), shaft_layered_lateral: uniform layers by
   shaft_lateral_matrices of the summed section, tapered ones by
   shaft_tapered_lateral (below). */

/* The 8-point Gauss–Legendre rule on [0, b]: node q and its weight. */
static inline void shaft_gl8_on(double b, int q, double *x, double *w)
{
    int k = q < 4 ? 3 - q : q - 4;
    *x = 0.5 * b * (1.0 + (q < 4 ? -quad_gl8_x[k] : quad_gl8_x[k]));
    *w = 0.5 * b * quad_gl8_w[k];
}

/* The section's integrals from 0 to z (8 points): c[0] = ∫ ds/EI,
   c[1] = ∫ s/EI, c[2] = ∫ (z−s)/EI, c[3] = ∫ s(z−s)/EI, c[4] = ∫ ds/κGA
   (0 without shear). */
static inline void shaft_tapered_integrals(const shaft_layer *ly, int n, double L, int theory,
                                           double z, double c[5])
{
    for (int k = 0; k < 5; k++) c[k] = 0.0;
    for (int q = 0; q < 8; q++) {
        double s, w;
        shaft_gl8_on(z, q, &s, &w);
        shaft_props p = shaft_with_theory(shaft_layers_at(ly, n, L, s / L), theory);
        c[0] += w / p.EI, c[1] += w * s / p.EI;
        c[2] += w * (z - s) / p.EI, c[3] += w * s * (z - s) / p.EI;
        if (p.kGA > 0) c[4] += w / p.kGA;
    }
}

/* A tapered element's shape functions: the exact static solutions of the
   Timoshenko equations with the section's EI(z), κGA(z) for each unit end
   displacement (planar w1, β1, w2, β2) — the construction that gives the
   interdependent functions (2.4) of a uniform element [FK].  With no load
   along the element the shear force Q is constant and the bending moment
   linear, Mb(z) = Mb₀ − Q z, so
       β(z) = β1 + Mb₀ ∫₀ᶻ ds/EI − Q ∫₀ᶻ s ds/EI,
       w(z) = w1 + z β1 + Mb₀ ∫₀ᶻ (z−s)/EI − Q ∫₀ᶻ s(z−s)/EI + Q ∫₀ᶻ ds/κGA,
   with Mb₀, Q fixed by w2, β2.  ends: the integrals at z = L. */
typedef struct shaft_tapered_basis {
    double Mb0[4], Q[4]; /* per unit DOF j */
} shaft_tapered_basis;

static inline shaft_tapered_basis shaft_tapered_solve(double L, const double ends[5])
{
    /* [b0, −(b1 − fs); a0, −a1] [Mb₀; Q] = [w2 − w1 − L β1; β2 − β1] */
    double a0 = ends[0], a1 = ends[1], b0 = ends[2], b1 = ends[3] - ends[4];
    double det = -b0 * a1 + b1 * a0;
    static const double dw[4] = {-1.0, 0.0, 1.0, 0.0}, db[4] = {0.0, -1.0, 0.0, 1.0};
    shaft_tapered_basis t;
    for (int j = 0; j < 4; j++) {
        double rw = dw[j] - (j == 1 ? L : 0.0), rb = db[j];
        t.Mb0[j] = (-a1 * rw + b1 * rb) / det;
        t.Q[j] = (b0 * rb - a0 * rw) / det;
    }
    return t;
}

/* The shape functions at z (and their derivatives: dNb = Mb/EI, dNw = β + Q/κGA). */
static inline void shaft_tapered_shape(const shaft_layer *ly, int n, double L, int theory,
                                       const shaft_tapered_basis *t, double z, double Nw[4],
                                       double Nb[4], double dNw[4], double dNb[4])
{
    double c[5];
    shaft_tapered_integrals(ly, n, L, theory, z, c);
    shaft_props p = shaft_with_theory(shaft_layers_at(ly, n, L, z / L), theory);
    for (int j = 0; j < 4; j++) {
        double w1 = j == 0, b1 = j == 1, M0 = t->Mb0[j], Q = t->Q[j];
        Nb[j] = b1 + M0 * c[0] - Q * c[1];
        Nw[j] = w1 + z * b1 + M0 * c[2] - Q * c[3] + Q * c[4];
        dNb[j] = (M0 - Q * z) / p.EI;
        dNw[j] = Nb[j] + (p.kGA > 0 ? Q / p.kGA : 0.0);
    }
}

/* Tapered: the integrals (2.5) of those shape functions with the exact
   A(z), I(z), κ(z), by 8 points.  For a uniform element they are (2.4),
   and the matrices the uniform element's. */
static inline void shaft_tapered_lateral(const shaft_layer *ly, int n, double L, int theory,
                                         double M[64], double G[64], double K[64])
{
    double ends[5];
    shaft_tapered_integrals(ly, n, L, theory, L, ends);
    shaft_tapered_basis t = shaft_tapered_solve(L, ends);
    memset(M, 0, 64 * sizeof *M);
    memset(G, 0, 64 * sizeof *G);
    memset(K, 0, 64 * sizeof *K);
    for (int q = 0; q < 8; q++) {
        double z, w, Nw[4], Nb[4], dNw[4], dNb[4];
        shaft_gl8_on(L, q, &z, &w);
        shaft_props p = shaft_with_theory(shaft_layers_at(ly, n, L, z / L), theory);
        shaft_tapered_shape(ly, n, L, theory, &t, z, Nw, Nb, dNw, dNb);
        shaft_add_shapes(&p, Nw, Nb, dNw, dNb, w, M, G, K);
    }
}

/* The geometric stiffness of an axial force P over a tapered element:
   P ∫ Nw'ᵀ Nw' dz with its shape functions (shaft_axial_load_matrix's
   integral), by 8 points. */
static inline void shaft_tapered_axial_load(const shaft_layer *ly, int n, double L, int theory,
                                            double P, double Kg[64])
{
    static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    static const double sy[4] = {1.0, -1.0, 1.0, -1.0};
    memset(Kg, 0, 64 * sizeof *Kg);
    if (P == 0.0) return;
    double ends[5];
    shaft_tapered_integrals(ly, n, L, theory, L, ends);
    shaft_tapered_basis t = shaft_tapered_solve(L, ends);
    for (int q = 0; q < 8; q++) {
        double z, w, Nw[4], Nb[4], dNw[4], dNb[4];
        shaft_gl8_on(L, q, &z, &w);
        shaft_tapered_shape(ly, n, L, theory, &t, z, Nw, Nb, dNw, dNb);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double k = w * P * dNw[i] * dNw[j];
                Kg[ix[i] * 8 + ix[j]] += k;
                Kg[iy[i] * 8 + iy[j]] += sy[i] * sy[j] * k;
            }
    }
}

static inline void shaft_layered_lateral(const shaft_layer *ly, int n, double L, int theory,
                                         double M[64], double G[64], double K[64])
{
    if (shaft_layers_uniform(ly, n)) {
        shaft_props p = shaft_with_theory(shaft_layers_at(ly, n, L, 0.0), theory);
        shaft_lateral_matrices(&p, M, G, K);
    } else {
        shaft_tapered_lateral(ly, n, L, theory, M, G, K);
    }
}

/* The element's torsion (θz1, θz2) and tension (z1, z2) bars
   (shaft_layered_bars): uniform layers as shaft_torsion_matrices and
   shaft_axial_matrices of the summed section; tapered (shaft_tapered_bars),
   K = ∫ GJ(z) N'ᵀN' dz and M = ∫ ρJ(z) NᵀN dz with
   N = (1 − ξ, ξ) (likewise EA, ρA), by the same 5 points (exact). */
static inline void shaft_tapered_bars(const shaft_layer *ly, int n, double L, double Mt[4],
                                      double Kt[4], double Ma[4], double Ka[4])
{
    memset(Mt, 0, 4 * sizeof *Mt), memset(Kt, 0, 4 * sizeof *Kt);
    memset(Ma, 0, 4 * sizeof *Ma), memset(Ka, 0, 4 * sizeof *Ka);
    for (int q = 0; q < 5; q++) {
        double xi = 0.5 * (1.0 + quad_gl5_x[q]), w = 0.5 * quad_gl5_w[q] * L;
        shaft_props p = shaft_layers_at(ly, n, L, xi);
        double N[2] = {1.0 - xi, xi}, dN[2] = {-1.0 / L, 1.0 / L};
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++) {
                Mt[i * 2 + j] += w * p.rhoJ * N[i] * N[j];
                Kt[i * 2 + j] += w * p.GJ * dN[i] * dN[j];
                Ma[i * 2 + j] += w * p.rhoA * N[i] * N[j];
                Ka[i * 2 + j] += w * p.EA * dN[i] * dN[j];
            }
    }
}

static inline void shaft_layered_bars(const shaft_layer *ly, int n, double L, double Mt[4],
                                      double Kt[4], double Ma[4], double Ka[4])
{
    if (shaft_layers_uniform(ly, n)) {
        shaft_props p = shaft_layers_at(ly, n, L, 0.0);
        shaft_torsion_matrices(&p, Mt, Kt);
        shaft_axial_matrices(&p, Ma, Ka);
    } else {
        shaft_tapered_bars(ly, n, L, Mt, Kt, Ma, Ka);
    }
}

/* Geometric stiffness of a constant axial force P (N, tension positive:
   stretching stiffens, compression softens) over the element, both planes:
       K_P = P ∫ Nw'ᵀ Nw' dz
   (the work of P through the shortening ½∫w'² dz: the geometric, or
   incremental, stiffness of Przemieniecki, Theory of Matrix Structural
   Analysis, 1968, ch. 15), with the element's shape functions
   of shear parameter phi, by the 4-point rule (exact: degree 4).  For
   φ = 0 it is P/(30L) [36 3L −36 3L; 3L 4L² −3L −L²; ...]. */
static inline void shaft_axial_load_matrix(double L, double phi, double P, double Kg[64])
{
    static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    static const double sy[4] = {1.0, -1.0, 1.0, -1.0};
    memset(Kg, 0, 64 * sizeof *Kg);
    if (P == 0.0) return;
    for (int q = 0; q < 4; q++) {
        double xi = 0.5 * (1.0 + quad_gl4_x[q]), w = 0.5 * quad_gl4_w[q] * L;
        double Nw[4], Nb[4], dNw[4], dNb[4];
        shaft_shape(xi, L, phi, Nw, Nb, dNw, dNb);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double k = w * P * dNw[i] * dNw[j];
                Kg[ix[i] * 8 + ix[j]] += k;
                Kg[iy[i] * 8 + iy[j]] += sy[i] * sy[j] * k;
            }
    }
}

/* The geometric stiffness of an element of n layers under axial force P
   (tension positive): shaft_axial_load_matrix with the summed section's φ
   when no layer tapers, else shaft_tapered_axial_load (its own shapes). */
static inline void shaft_layered_axial_load(const shaft_layer *ly, int n, double L, int theory,
                                            double P, double Kg[64])
{
    if (shaft_layers_uniform(ly, n)) {
        double phi = shaft_with_theory(shaft_layers_at(ly, n, L, 0.0), theory).phi;
        shaft_axial_load_matrix(L, phi, P, Kg);
    } else {
        shaft_tapered_axial_load(ly, n, L, theory, P, Kg);
    }
}

/* Geometric stiffness of a constant axial torque T (N·m, its moment vector
   along +z and along the shaft's tangent) over the element.  The torque's
   bending components on the bent shaft, EI x'' = T y', EI y'' = −T x'
   (Greenhill 1883; Timoshenko & Gere, Theory of Elastic Stability, 1961,
   buckling of a shaft under torque), give EI x'''' − T y''' = 0 and
   EI y'''' + T x''' = 0, whose weak form
       a(δ, u) = T ∫ (δx' y'' − δy' x'') dz
   couples the planes only, and is not symmetric (a torque that follows
   the tangent is circulatory: it derives from no potential):
       K_T[x_i, y_j] = T ∫ Nw'_i Nb'_j dz,   K_T[y_j, x_i] = −T ∫ Nw'_j Nb'_i dz
   (with y's signs), slope × curvature with the element's shapes of shear
   parameter phi (Nb' = Nw'' for φ = 0), by the 4-point rule (exact:
   degree 3).  Its antisymmetric part is, assembled, only the end terms
   T[N'N'] (the jumps between elements cancel): they make the end moment
   EI x'' = T y' of the tangent torque, so a pinned–pinned shaft buckles
   at Greenhill's T_cr = 2π EI/L (docs/physics.md §2e). */
static inline void shaft_torque_load_matrix(double L, double phi, double T, double Kg[64])
{
    static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    static const double sy[4] = {1.0, -1.0, 1.0, -1.0};
    memset(Kg, 0, 64 * sizeof *Kg);
    if (T == 0.0) return;
    for (int q = 0; q < 4; q++) {
        double xi = 0.5 * (1.0 + quad_gl4_x[q]), w = 0.5 * quad_gl4_w[q] * L;
        double Nw[4], Nb[4], dNw[4], dNb[4];
        shaft_shape(xi, L, phi, Nw, Nb, dNw, dNb);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                Kg[ix[i] * 8 + iy[j]] += w * T * dNw[i] * dNb[j] * sy[j];
                Kg[iy[j] * 8 + ix[i]] -= w * T * sy[j] * dNw[j] * dNb[i];
            }
    }
}

/* The geometric stiffness of an element of n layers under axial torque T:
   shaft_torque_load_matrix with the summed section's φ (at mid-element
   when a layer tapers). */
static inline void shaft_layered_torque_load(const shaft_layer *ly, int n, double L, int theory,
                                             double T, double Kg[64])
{
    double xi = shaft_layers_uniform(ly, n) ? 0.0 : 0.5;
    double phi = shaft_with_theory(shaft_layers_at(ly, n, L, xi), theory).phi;
    shaft_torque_load_matrix(L, phi, T, Kg);
}

/* Both geometric stiffnesses of an element: of its axial force P and of
   its axial torque T (§2d, §2e), summed into Kg. */
static inline void shaft_layered_geometric(const shaft_layer *ly, int n, double L, int theory,
                                           double P, double T, double Kg[64])
{
    double KT[64];
    shaft_layered_axial_load(ly, n, L, theory, P, Kg);
    if (T == 0.0) return;
    shaft_layered_torque_load(ly, n, L, theory, T, KT);
    for (int i = 0; i < 64; i++) Kg[i] += KT[i];
}

#endif
