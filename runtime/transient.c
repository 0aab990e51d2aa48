/*
 * transient.c — time histories of the probes.
 */
#include "runtime/transient.h"

#include "runtime/integ.h"
#include "runtime/base/json.h"
#include "runtime/io/npy.h"
#include "runtime/io/outfile.h"
#include "runtime/io/progress.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/runstats.h"
#include "runtime/io/table.h"
#include "runtime/probe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int tr_columns(const ir_model *ir, const ir_analysis *a, char ***names, int *ncols)
{
    int n = 1;
    for (int p = 0; p < a->nprobes; p++) n += probe_ncols(ir, &a->probes[p]);
    char **nm = calloc((size_t)n, sizeof *nm);
    if (!nm) return -1;
    nm[0] = strdup("t");
    int c = 1;
    for (int p = 0; p < a->nprobes; p++)
        for (int k = 0; k < probe_ncols(ir, &a->probes[p]); k++, c++) {
            nm[c] = malloc(PROBE_NAME);
            if (nm[c]) probe_col_name(ir, &a->probes[p], k, nm[c], PROBE_NAME);
        }
    for (int i = 0; i < n; i++)
        if (!nm[i]) {
            tr_columns_free(nm, n);
            return -1;
        }
    *names = nm;
    *ncols = n;
    return 0;
}

void tr_columns_free(char **names, int ncols)
{
    for (int i = 0; names && i < ncols; i++) free(names[i]);
    free(names);
}

double tr_output_interval(const ir_analysis *a)
{
    if (a->method == IR_DP54) return a->sample > 0 ? a->sample : a->step;
    return a->step * (a->every > 0 ? a->every : 1);
}

long tr_output_rows(const ir_analysis *a)
{
    double n = floor(a->duration / tr_output_interval(a) + 1e-9) + 1;
    return n < 4e18 ? (long)n : -1; /* the checker keeps it far below */
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* One output row at time t from the sampled state. */
static void fill_row(const ts_system *sys, const ir_analysis *a, integ *g, double t, double *row)
{
    row[0] = t;
    int c = 1;
    for (int p = 0; p < a->nprobes; p++) {
        probe_values(sys, &a->probes[p], g->qs, g->vs, g->out, row + c);
        c += probe_ncols(sys->ir, &a->probes[p]);
    }
}

/* Step to the end, handing a row to fn at every output time. */
static int integrate(const ts_system *sys, const ir_analysis *a, integ *g, double *row, int ncols,
                     int progress, tr_row_fn fn, void *ctx, char *err, size_t errsize)
{
    double T = a->duration, dt_out = tr_output_interval(a);
    int every = a->every > 0 ? a->every : 1, dense = a->method == IR_DP54;
    long nout = tr_output_rows(a) - 1, k = 1, step = 0;
    prog_bar *bar = prog_start(ir_analysis_name(a->kind), nout, progress);
    integ_sample(g, 0.0);
    fill_row(sys, a, g, 0.0, row);
    int rc = fn(ctx, row, ncols) ? -2 : 0;
    while (rc == 0 && k <= nout) {
        double tk;
        if (dense) { /* step past the output time, then read it off the dense output */
            tk = k * dt_out;
            if (integ_time(g) < tk - 1e-12 * tk) {
                rc = integ_step(g, T, err, errsize);
                continue;
            }
        } else {
            if ((rc = integ_step(g, T, err, errsize))) break;
            if (++step % every != 0) continue;
            tk = integ_time(g);
        }
        integ_sample(g, tk);
        fill_row(sys, a, g, tk, row);
        if (fn(ctx, row, ncols)) rc = -2;
        prog_update(bar, k);
        k++;
    }
    prog_finish(bar);
    if (rc == -2) snprintf(err, errsize, "cannot keep the results");
    return rc ? -1 : 0;
}

int tr_simulate(const ir_model *ir, const ir_analysis *a, int progress, tr_row_fn fn, void *ctx,
                tr_summary *sum, char *err, size_t errsize)
{
    memset(sum, 0, sizeof *sum);
    ts_system sys;
    if (ts_build(ir, &sys, err, errsize)) return -1;
    int ncols = 1;
    for (int p = 0; p < a->nprobes; p++) ncols += probe_ncols(ir, &a->probes[p]);
    double *q0 = calloc((size_t)sys.n + 1, sizeof *q0), *row = calloc((size_t)ncols, sizeof *row);
    integ g;
    int rc = -1;
    if (!q0 || !row) {
        snprintf(err, errsize, "out of memory");
        goto done;
    }
    integ_static_start(&sys, q0);
    integ_settings st = integ_from_analysis(a, a->step);
    if (integ_init(&g, &sys, &st, q0, NULL, 0.0, err, errsize)) goto done;
    double t0 = now_s();
    rc = integrate(&sys, a, &g, row, ncols, progress, fn, ctx, err, errsize);
    sum->wall_s = now_s() - t0;
    long st5[5];
    integ_stats(&g, st5);
    sum->steps = st5[0], sum->rejected = st5[1], sum->newton_iterations = st5[2];
    sum->max_iterations = (int)st5[3], sum->factorisations = st5[4];
    sum->steps_per_s = sum->wall_s > 0 ? sum->steps / sum->wall_s : 0;
    sum->t_end = integ_time(&g);
    sum->failed = rc != 0;
    integ_free(&g);
done:
    free(q0);
    free(row);
    ts_free(&sys);
    return rc;
}

/* --- the results folder ------------------------------------------------------ */

/* Rows go to CSV and NPY; per-column statistics for the summary. */
typedef struct writer {
    tab_writer *csv;
    npy_stream *npy;
    int ncols, failed;
    rstat_cols stats;
} writer;

static int write_row(void *ctx, const double *row, int ncols)
{
    writer *w = ctx;
    (void)ncols;
    if (tab_row(w->csv, row) || npy_stream_rows(w->npy, row, 1)) return w->failed = 1;
    rstat_cols_row(&w->stats, row);
    return 0;
}

static int writer_open(writer *w, const char *dir, char **names, int ncols, char *err,
                       size_t errsize)
{
    memset(w, 0, sizeof *w);
    w->ncols = ncols;
    if (rstat_cols_init(&w->stats, ncols)) return -1;
    char *csv = path_join(dir, "transient.csv"), *npy = path_join(dir, "transient.npy");
    w->csv = csv ? tab_open(csv, ncols, (const char *const *)names, err, errsize) : NULL;
    w->npy = w->csv && npy ? npy_stream_open(npy, ncols, err, errsize) : NULL;
    free(csv);
    free(npy);
    return w->csv && w->npy ? 0 : -1;
}

/* Close the tables: keep what was computed, even after a failure. */
static int writer_close(writer *w, char *err, size_t errsize)
{
    int rc = 0;
    if (w->csv && tab_close(w->csv, 1, err, errsize)) rc = -1;
    if (w->npy && npy_stream_close(w->npy, 1, err, errsize)) rc = -1;
    w->csv = NULL, w->npy = NULL;
    return rc;
}

static void writer_free(writer *w)
{
    rstat_cols_free(&w->stats);
}

static void write_summary(const char *dir, const ir_model *ir, const ir_analysis *a,
                          const an_context *cx, run_clock start, char **names, const writer *wr,
                          const tr_summary *s, const char *failure)
{
    char *path = path_join(dir, "transient.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    run_meta m;
    an_meta_init(&m, cx, ir, a, start);
    run_meta_number(&m, "step", a->step, "s");
    run_meta_number(&m, "duration", a->duration, "s");
    integ_describe(a, &m);
    jw w;
    jw_init(&w, f.f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "status", failure ? "failed" : "completed");
    if (failure) jw_string(&w, "error", failure);
    jw_number(&w, "t_end_s", s->t_end);
    rstat_solver_write(&w, s->steps, s->rejected, s->newton_iterations, s->max_iterations,
                       s->factorisations, s->steps_per_s);
    rstat_cols_write(&w, &wr->stats, (const char *const *)names);
    jw_end(&w);
    jw_finish(&w);
    outfile_close(&f, 1);
    free(path);
}

int tr_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, tr_summary *sum,
           char *err, size_t errsize)
{
    run_clock start = run_clock_now();
    memset(sum, 0, sizeof *sum);
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s", cx->dir);
        return -1;
    }
    char **names;
    int ncols;
    if (tr_columns(ir, a, &names, &ncols)) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    writer w;
    int rc = writer_open(&w, cx->dir, names, ncols, err, errsize);
    if (rc == 0) rc = tr_simulate(ir, a, cx->progress, write_row, &w, sum, err, errsize);
    char cerr[256];
    if (writer_close(&w, cerr, sizeof cerr) && rc == 0) {
        snprintf(err, errsize, "%s", cerr);
        rc = -1;
    }
    write_summary(cx->dir, ir, a, cx, start, names, &w, sum, rc ? err : NULL);
    writer_free(&w);
    tr_columns_free(names, ncols);
    return rc;
}
