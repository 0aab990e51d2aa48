/*
 * runstats.c — statistics of a time integration's summary (runstats.h).
 */
#include "runtime/io/runstats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int rstat_cols_init(rstat_cols *s, int ncols)
{
    memset(s, 0, sizeof *s);
    s->ncols = ncols;
    size_t n = (size_t)(ncols > 0 ? ncols : 1);
    s->mean = calloc(n, sizeof *s->mean);
    s->m2 = calloc(n, sizeof *s->m2);
    s->lo = malloc(n * sizeof *s->lo);
    s->hi = malloc(n * sizeof *s->hi);
    s->count = calloc(n, sizeof *s->count);
    if (!s->mean || !s->m2 || !s->lo || !s->hi || !s->count) return -1;
    for (int i = 0; i < ncols; i++) s->lo[i] = INFINITY, s->hi[i] = -INFINITY;
    return 0;
}

/* One row into the columns' sums.  lo < x ? lo : x and hi > x ? hi : x are
   what fmin and fmax give here (x finite, lo and hi never NaN): one
   instruction each, minsd and maxsd, as glibc's fmin and fmax use, instead
   of a call; the arrays are read through locals, which the stores cannot
   change. */
void rstat_cols_row(rstat_cols *s, const double *row)
{
    double *mean = s->mean, *m2 = s->m2, *lo = s->lo, *hi = s->hi;
    long *count = s->count;
    s->nrows++;
    for (int i = 1; i < s->ncols; i++) {
        double x = row[i];
        if (!isfinite(x)) continue;
        double d = x - mean[i];
        mean[i] += d / (double)++count[i];
        m2[i] += d * (x - mean[i]);
        lo[i] = lo[i] < x ? lo[i] : x;
        hi[i] = hi[i] > x ? hi[i] : x;
    }
}

void rstat_cols_rows(rstat_cols *s, const double *rows, long nrows)
{
    for (long r = 0; r < nrows; r++) rstat_cols_row(s, rows + r * s->ncols);
}

void rstat_cols_write(jw *w, const rstat_cols *s, const char *const *names)
{
    jw_array(w, "columns");
    for (int i = 0; i < s->ncols; i++) {
        jw_object(w, NULL);
        jw_string(w, "name", names[i]);
        if (i > 0 && s->count && s->count[i] > 0) { /* over the finite values */
            jw_number(w, "min", s->lo[i]);
            jw_number(w, "max", s->hi[i]);
            jw_number(w, "mean", s->mean[i]);
            jw_number(w, "std", sqrt(s->m2[i] / s->count[i]));
        }
        jw_end(w);
    }
    jw_end(w);
    jw_int(w, "rows", s->nrows);
}

void rstat_cols_free(rstat_cols *s)
{
    free(s->mean), free(s->m2), free(s->lo), free(s->hi), free(s->count);
    memset(s, 0, sizeof *s);
}

void rstat_solver_write(jw *w, long steps, long rejected, long newton, int max_newton,
                        long factorisations, double steps_per_s)
{
    jw_object(w, "statistics");
    jw_int(w, "steps", steps);
    jw_int(w, "rejected_steps", rejected);
    jw_int(w, "newton_iterations", newton);
    jw_int(w, "max_newton_iterations_per_step", max_newton);
    jw_int(w, "factorisations", factorisations);
    jw_number(w, "steps_per_s", steps_per_s);
    jw_end(w);
}
