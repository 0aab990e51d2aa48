/*
 * runstats.h — the statistics a time integration's JSON summary carries:
 * per recorded column its min, max, mean and std over the finite values
 * (Welford's running update), the row count, and the solver's counters.
 * Shared by the interpreter's transient (runtime/transient.c) and
 * generated solvers (compiler/emit/gen/solver_rt.c), so their summaries agree.
 */
#ifndef WHIRL_RUNSTATS_H
#define WHIRL_RUNSTATS_H

#include "runtime/base/json.h"

typedef struct rstat_cols {
    int ncols;
    long nrows;
    double *mean, *m2, *lo, *hi;
    long *count; /* finite values per column */
} rstat_cols;

/* Empty statistics of ncols columns (column 0, time, is not summarised).
   0, or −1 when out of memory (free with rstat_cols_free either way). */
int rstat_cols_init(rstat_cols *s, int ncols);
void rstat_cols_row(rstat_cols *s, const double *row);
/* rstat_cols_row on each of nrows rows (row-major). */
void rstat_cols_rows(rstat_cols *s, const double *rows, long nrows);
/* "columns": [{name, min, max, mean, std}, …] and "rows" into the object
   being written. */
void rstat_cols_write(jw *w, const rstat_cols *s, const char *const *names);
void rstat_cols_free(rstat_cols *s);

/* "statistics": {steps, rejected_steps, newton_iterations,
   max_newton_iterations_per_step, factorisations, steps_per_s}. */
void rstat_solver_write(jw *w, long steps, long rejected, long newton, int max_newton,
                        long factorisations, double steps_per_s);

#endif
