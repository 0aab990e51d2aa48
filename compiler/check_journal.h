/*
 * check_journal.h — what a journal bearing's film model allows: the finite
 * film (`model finite;`, runtime/journal_finite.h) gives linearised
 * coefficients about a loaded equilibrium, so it needs its load and is
 * refused by the analyses that run the nonlinear film (in time, the
 * nonlinear static solve, modes about that equilibrium: there the film is
 * the short one, runtime/laws/journal.h).
 */
#ifndef WHIRL_CHECK_JOURNAL_H
#define WHIRL_CHECK_JOURNAL_H

#include "compiler/ir/ir.h"
#include "runtime/base/diag.h"

/* Errors at the journal's place; returns their number. */
int check_journal_models(const ir_model *ir, diag_ctx *d);

#endif
