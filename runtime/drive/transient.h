/*
 * transient.h — the `transient` analysis, in both back ends: integrate a
 * model through its duration and hand over a row — t, then each probe's
 * values — at every output time; or write those rows into a results
 * folder:
 *
 *   transient.csv   t and every probe column, one row per output time
 *   transient.npy   the same table as a float64 array (rows × columns)
 *   transient.json  run metadata, settings, solver statistics and a
 *                   summary per column (docs/results.md)
 *
 * A run that fails (divergence, Newton failure) keeps what it computed:
 * the tables hold the rows up to the failure and the summary says where.
 */
#ifndef WHIRL_DV_TRANSIENT_H
#define WHIRL_DV_TRANSIENT_H

#include "runtime/drive/analysis.h"

/* A row of ncols values (t first); non-zero stops the run. */
typedef int (*dv_row_fn)(void *ctx, const double *row, int ncols);

typedef struct dv_transient_result {
    dv_stats stats;
    double wall_s, steps_per_s; /* of the integration */
    double t_end;               /* how far it got */
    int failed;
    int replaced; /* the folder held the results of another run (runtime/drive/layout.h) */
} dv_transient_result;

/* Start sim and integrate analysis a, handing every row to fn.  0, or −1
   with a message; res is filled either way. */
int dv_transient_rows(const dv_analysis *a, const dv_sim *sim, int progress, dv_row_fn fn,
                      void *ctx, dv_transient_result *res, char *err, size_t errsize);

/* The same into cx->dir: the tables and the summary. */
int dv_transient_run(const dv_analysis *a, const dv_sim *sim, const dv_context *cx,
                     dv_transient_result *res, char *err, size_t errsize);

#endif
