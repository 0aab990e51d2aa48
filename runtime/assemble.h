/*
 * assemble.h — global matrices of a multi-rotor system from the IR.
 *
 * The equations of motion are
 *     M q̈ + (C + Σ_r Ω_r G_r) q̇ + K q = f(t)
 * with one gyroscopic matrix G_r per rotor (per rad/s of its own speed Ω_r).
 * Matrices are dense, column-major, n×n, in the IR's DOF numbering.
 */
#ifndef WHIRL_ASSEMBLE_H
#define WHIRL_ASSEMBLE_H

#include "compiler/ir/ir.h"

typedef struct asm_system {
    int n;
    int nrotors;
    double *M, *C, *K;
    double **G; /* G[r], one per rotor */
} asm_system;

/* Build M, C, K and G_r.  Returns 0, or −1 when out of memory. */
int asm_build(const ir_model *m, asm_system *s);
void asm_free(asm_system *s);

/* D = C + Σ_r speeds[r] G_r (D is n×n, caller's storage). */
void asm_damping(const asm_system *s, const double *speeds, double *D);

#endif
