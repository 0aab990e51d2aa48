/*
 * sweep.h — `sweep` and `bifurcation` analyses: for each value of a param
 * or field, integrate to a steady state (settle N revolutions of a rotor),
 * keep M revolutions and measure them:
 *
 *   rms(P)       sqrt(mean((x − x̄)² + (y − ȳ)²)) over the kept samples
 *                (eq. (18) of the synchronous-impact paper)
 *   pp(P)        peak-to-peak, the larger of x and y
 *   maxforce(E)  the largest force of a rub (F_n) or a bearing (|f|)
 *   poincare(P)  the points once per revolution, and the motion's class
 *                (runtime/drive/classify.h)
 *   spectrum(P)  the strongest line of the Hann-windowed amplitude spectra
 *                of x and y: frequency and amplitude (the whole spectra of
 *                a steady state: the `spectrum` analysis)
 *
 * Points run on worker threads; each point's numbers depend only on its
 * value, and results are written in point order as they complete, so a
 * parallel run writes exactly what a serial one does, and an interrupted
 * run can be resumed from its last complete point.
 *
 * Files (docs/results.md): sweep.csv, poincare.csv (bifurcation.csv for a
 * bifurcation), sweep.json; while running, the
 * tables are *.partial and are renamed when the sweep completes.
 */
#ifndef WHIRL_SWEEP_H
#define WHIRL_SWEEP_H

#include "compiler/ir/ir.h"
#include "runtime/analysis.h"
#include "runtime/drive/classify.h"

#include <stddef.h>

/* Build the model for one value of the swept quantity (SI).  Called from
   worker threads: it must be thread-safe.  NULL with a message. */
typedef ir_model *(*sw_model_fn)(void *ctx, double value, char *err, size_t errsize);

typedef struct sw_summary {
    int points, computed, resumed, failed, threads;
    double wall_s;
    long steps;
    int classes[4]; /* periodic, quasi-periodic, chaotic, undetermined (first Poincaré measure) */
    int first_failed; /* the first point that failed, and why */
    char first_error[256];
} sw_summary;

/* Run analysis `index` of the model that `make` builds.  base is the model
   at the analysis's own settings (for the layout of probes and measures).
   0, or −1 with a message. */
int sw_run(const ir_model *base, int index, sw_model_fn make, void *ctx, const an_context *cx,
           sw_summary *out, char *err, size_t errsize);

/* One point, for tests: measures (as written to sweep.csv after the two
   leading columns) into values, and the Poincaré points of the first
   poincare measure into px, py (keep_rev entries, may be NULL).  0 or −1. */
int sw_point(const ir_model *ir, const ir_analysis *a, double *values, double *px, double *py,
             cls_result *cls, char *err, size_t errsize);

/* Number of measure columns sw_point writes. */
int sw_measure_columns(const ir_analysis *a);
/* The columns of sweep.csv: point, the varied value (SI and as written),
   then the measures.  Free each name and the array (tr_columns_free). */
char **sw_table_columns(const ir_analysis *a, int *ncols);

#endif
