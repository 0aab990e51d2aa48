/*
 * sweep.h — the interpreter's `sweep` and `bifurcation` analyses: for each
 * value of a param or field, the model a callback builds, its steady state
 * and measures, run by the driver all back ends share
 * (runtime/drive/sweep.h: the measures, the threads, the files, resuming).
 */
#ifndef WHIRL_SWEEP_H
#define WHIRL_SWEEP_H

#include "compiler/ir/ir.h"
#include "runtime/analysis.h"
#include "runtime/drive/sweep.h"

#include <stddef.h>

/* Build the model for one value of the swept quantity (SI).  Called from
   worker threads: it must be thread-safe.  NULL with a message. */
typedef ir_model *(*sw_model_fn)(void *ctx, double value, char *err, size_t errsize);

typedef dv_sweep_summary sw_summary; /* the drivers' summary, by its interpreter name */

/* Run analysis `index` of the model that `make` builds.  base is the model
   at the analysis's own settings (for the layout of probes and measures,
   and the fingerprint a resume must find).  0, or −1 with a message. */
int sw_run(const ir_model *base, int index, sw_model_fn make, void *ctx, const an_context *cx,
           sw_summary *out, char *err, size_t errsize);

/* One point, for tests: measures (as written to sweep.csv after the three
   leading columns) into values, and the Poincaré points of the first
   poincare measure into px, py (keep_rev entries, may be NULL).  0 or −1. */
int sw_point(const ir_model *ir, const ir_analysis *a, double *values, double *px, double *py,
             cls_result *cls, char *err, size_t errsize);

#endif
