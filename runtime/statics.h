/*
 * statics.h — the static solution of the linear model: its deflection under
 * the constant loads, the supports' reactions, and the section forces along
 * each shaft (docs/physics.md §14).
 *
 *     K q = f,   f = gravity (M times the rigid translation by g) + the
 *                    constant forces (`axial`, `torque`, and harmonic
 *                    forces of frequency 0)
 *
 * on the bearings as they are, or on rigid supports (each bearing to
 * ground, a pedestal's included, becomes a pinned support of its station:
 * the industry's simple check), solved exactly with Lagrange multipliers —
 * K + ρ TᵀT (band) factorised once, the multipliers from the small Schur
 * system T (K + ρTᵀT)⁻¹ Tᵀ λ = T (K + ρTᵀT)⁻¹ f — so the supports' forces
 * are the multipliers themselves.  A rotor's twist or axial motion that
 * nothing holds stays at zero, as at a transient's start.  On the bearings
 * the nonlinear elements take part (unless left out): Newton from the
 * linear deflection, or from rest where only they hold a rotor
 * (runtime/statics_nl.h); on rigid supports they are left out.
 *
 * Section forces come from each element's end forces F_e = K_e q_e − f_e
 * (f_e its consistent gravity load): just inside its left end the shear
 * force is F_e's force there and the bending moment its couple; just
 * inside its right end minus those.  So V(z) is the sum of the forces on
 * the part of the shaft left of z, M(z) the moment of those forces about
 * the section (a vector: M_x, M_y), T(z) the sum of the torques, and N(z)
 * the axial force, positive in tension.
 */
#ifndef WHIRL_STATICS_H
#define WHIRL_STATICS_H

#include "compiler/ir/ir.h"
#include "runtime/statics_nl.h"

#include <stddef.h>

/* The section forces just inside one end of a shaft element. */
typedef struct sta_end {
    double z;         /* global axial position, m */
    double shear[2];  /* V_x, V_y: N */
    double moment[2]; /* M_x, M_y: N·m (about the x and y axes) */
    double torque;    /* about +z, N·m */
    double axial;     /* N, positive in tension */
} sta_end;

typedef struct sta_result {
    int n;
    double *q;             /* the deflection, n DOFs */
    double (*reaction)[3]; /* per bearing: its force on the rotor at its `at` side, N */
    sta_end (*ends)[2];    /* per shaft element, its left and right ends */
    double load[2];        /* the constant lateral load on the rotors, N (x, y) */
    double support[2];     /* the sum of the ground supports' forces on the rotors, N */
    int nonlinear;         /* nonlinear elements (unbalance couplings not counted) */
    int included;          /* ... and they took part: Newton's equilibrium */
    sta_element *elements; /* then each one's force and tangent (nelements of them) */
    int nelements;
    sta_newton_info newton;
} sta_result;

/* Solve ir's static problem (rigid: on rigid supports; nonlinear: with the
   nonlinear elements, on the bearings).  0, or −1 with a message
   (singular stiffness: what is free and what to change; no equilibrium;
   out of memory).  sta_result_free either way. */
int sta_solve(const ir_model *ir, int rigid, int nonlinear, sta_result *r, char *err,
              size_t errsize);
/* The same with the seals (ir_bearing.seal) left out when no_seals: their
   coefficients taken as zero, their reactions zero (`seals exclude;`). */
int sta_solve_seals(const ir_model *ir, int rigid, int nonlinear, int no_seals, sta_result *r,
                    char *err, size_t errsize);
void sta_result_free(sta_result *r);

/* The global axial position of a node, m. */
double sta_node_z(const ir_model *ir, int node);

#endif
