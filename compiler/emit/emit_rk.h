/*
 * emit_rk.h — the parts of a generated solver's Runge–Kutta integration
 * written out for the model (compiler/emit/emit_rk.c).
 */
#ifndef WHIRL_EMIT_RK_H
#define WHIRL_EMIT_RK_H

#include "compiler/emit/emit.h"

#include <stdio.h>

/* gen_rk_accel, which runtime/numerics/rk_core.h's rkc_rhs_small calls in
   a generated solver: the small model's v̇ with its sizes, S and its
   matrices' nonzero pattern as constants (returning 1), or, for a model
   beyond RKC_SMALL DOFs, one returning 0 (rk_core.h's loops). */
void emit_rk_accel(FILE *f, const emit_job *job);

#endif
