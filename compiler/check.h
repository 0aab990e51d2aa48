/*
 * check.h — the checker: from a syntax tree to a checked model.
 *
 * Resolves names, evaluates expressions, converts to SI, checks
 * dimensions, ranges and cross-references.  Every problem found is
 * reported to the diagnostics context; the model is only returned when
 * there were no errors.
 */
#ifndef WHIRL_CHECK_H
#define WHIRL_CHECK_H

#include "grammar/ast.h"
#include "runtime/base/diag.h"
#include "compiler/model.h"
#include "runtime/base/units.h"

/* A parameter set from outside the file: `--set c0=0.08mm`. */
typedef struct param_override {
    const char *name;
    double value; /* SI */
    unit_dim dim;
    int si; /* a bare SI number (scripts): takes the dimension of what it sets */
} param_override;

/* Returns 0 and a model (free with model_free) when the file is valid;
   returns 1 (errors reported) otherwise. */
int check_file(ast_file *f, diag_ctx *d, const param_override *ov, int nov, model **out);

/* The value of a param or field, by path ("c0", "R1.clearance",
   "LP.LPC.mass"), with overrides applied: 0, or 1 with errors reported. */
int check_eval_path(ast_file *f, diag_ctx *d, const param_override *ov, int nov, const char *path,
                    double *value, unit_dim *dim);

#endif
