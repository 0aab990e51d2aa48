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

/* What a value set from outside is: one quantity, a range `A .. B` (a
   rub's sector) or a pair `A, B` (an offset). */
enum { OVR_ONE = 0, OVR_RANGE = 1, OVR_PAIR = 2, OVR_TABLE = 3 };

/* A parameter set from outside the file: `--set c0=0.08mm`,
   `--set R1.sector=0deg..90deg`, `--set R1.offset=1mm,0mm`. */
typedef struct param_override {
    const char *name;
    double value; /* SI */
    unit_dim dim;
    int si;        /* a bare SI number (scripts): takes the dimension of what it sets */
    int form;      /* OVR_ONE (value), OVR_RANGE or OVR_PAIR (value, value2) */
    double value2; /* SI: the range's end, the pair's second */
    unit_dim dim2;
    const char *text; /* OVR_TABLE: the text `table { point T, G; ... }` (not owned) */
} param_override;

/* Read the text of a set value: "0.08mm", "30deg .. 120deg", "1mm, 0mm",
   "table { point 0 s, 50 um; ... }" (OVR_TABLE: the text kept, read by the checker)
   (a part without a unit takes the other's).  The name is not touched.
   False if the text is none of these. */
bool override_parse(const char *text, param_override *o);

/* Returns 0 and a model (free with model_free) when the file is valid;
   returns 1 (errors reported) otherwise. */
int check_file(ast_file *f, diag_ctx *d, const param_override *ov, int nov, model **out);

/* The value of a param or field, by path ("c0", "R1.clearance",
   "LP.LPC.mass"), with overrides applied: 0, or 1 with errors reported. */
int check_eval_path(ast_file *f, diag_ctx *d, const param_override *ov, int nov, const char *path,
                    double *value, unit_dim *dim);

#endif
