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

#include "../grammar/ast.h"
#include "diag.h"
#include "model.h"
#include "units.h"

/* A parameter set from outside the file: `--set c0=0.08mm`. */
typedef struct param_override {
    const char *name;
    double value; /* SI */
    unit_dim dim;
} param_override;

/* Returns 0 and a model (free with model_free) when the file is valid;
   returns 1 (errors reported) otherwise. */
int check_file(ast_file *f, diag_ctx *d, const param_override *ov, int nov, model **out);

#endif
