/*
 * transient.c — time histories of the probes.
 */
#include "transient.h"

#include "integ.h"
#include "io/json.h"
#include "io/npy.h"
#include "io/outfile.h"
#include "io/progress.h"
#include "io/runinfo.h"
#include "io/table.h"
#include "probe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The record: column names, and per-probe running statistics. */
typedef struct record {
    int ncols;
    char **names;
    double *row;
    double *mean, *m2, *lo, *hi; /* per column */
    long nrows;
} record;

static int record_init(record *r, const ts_system *sys, const ir_analysis *a)
{
    memset(r, 0, sizeof *r);
    r->ncols = 1;
    for (int p = 0; p < a->nprobes; p++) r->ncols += probe_ncols(sys, &a->probes[p]);
    r->names = calloc((size_t)r->ncols, sizeof *r->names);
    r->row = calloc((size_t)r->ncols, sizeof *r->row);
    r->mean = calloc((size_t)r->ncols, sizeof *r->mean);
    r->m2 = calloc((size_t)r->ncols, sizeof *r->m2);
    r->lo = malloc((size_t)r->ncols * sizeof *r->lo);
    r->hi = malloc((size_t)r->ncols * sizeof *r->hi);
    if (!r->names || !r->row || !r->mean || !r->m2 || !r->lo || !r->hi) return -1;
    r->names[0] = strdup("t");
    int c = 1;
    for (int p = 0; p < a->nprobes; p++)
        for (int k = 0; k < probe_ncols(sys, &a->probes[p]); k++, c++) {
            r->names[c] = malloc(PROBE_NAME);
            if (!r->names[c]) return -1;
            probe_col_name(sys, &a->probes[p], k, r->names[c], PROBE_NAME);
        }
    for (int i = 0; i < r->ncols; i++) r->lo[i] = INFINITY, r->hi[i] = -INFINITY;
    return r->names[0] ? 0 : -1;
}

static void record_free(record *r)
{
    for (int i = 0; r->names && i < r->ncols; i++) free(r->names[i]);
    free(r->names), free(r->row), free(r->mean), free(r->m2), free(r->lo), free(r->hi);
}

/* Fill the row at time t from the sampled state; update statistics (Welford). */
static void record_row(record *r, const ts_system *sys, const ir_analysis *a, integ *g, double t)
{
    r->row[0] = t;
    int c = 1;
    for (int p = 0; p < a->nprobes; p++) {
        probe_values(sys, &a->probes[p], g->qs, g->vs, g->out, r->row + c);
        c += probe_ncols(sys, &a->probes[p]);
    }
    r->nrows++;
    for (int i = 1; i < r->ncols; i++) {
        double x = r->row[i], d = x - r->mean[i];
        if (!isfinite(x)) continue;
        r->mean[i] += d / r->nrows;
        r->m2[i] += d * (x - r->mean[i]);
        r->lo[i] = fmin(r->lo[i], x);
        r->hi[i] = fmax(r->hi[i], x);
    }
}

typedef struct outputs {
    tab_writer *csv;
    npy_stream *npy;
} outputs;

static int open_outputs(outputs *o, const char *dir, const record *r, char *err, size_t errsize)
{
    char *csv = path_join(dir, "transient.csv"), *npy = path_join(dir, "transient.npy");
    o->csv = csv ? tab_open(csv, r->ncols, (const char *const *)r->names, err, errsize) : NULL;
    o->npy = o->csv && npy ? npy_stream_open(npy, r->ncols, err, errsize) : NULL;
    free(csv);
    free(npy);
    return o->csv && o->npy ? 0 : -1;
}

static int close_outputs(outputs *o, int ok, char *err, size_t errsize)
{
    int rc = 0;
    if (o->csv && tab_close(o->csv, ok, err, errsize)) rc = -1;
    if (o->npy && npy_stream_close(o->npy, ok, err, errsize)) rc = -1;
    return rc;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void write_summary(const char *dir, const ir_model *ir, const ir_analysis *a,
                          const an_context *cx, const record *r, const tr_summary *s,
                          const char *failure)
{
    char *path = path_join(dir, "transient.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    run_meta m;
    run_meta_init(&m, "transient", cx->argc, cx->argv);
    m.model_path = cx->model_path;
    m.model_hash = ir->hash;
    m.solver = ir_method_name(a->method);
    run_meta_number(&m, "step", a->step, "s");
    run_meta_number(&m, "duration", a->duration, "s");
    if (a->method == IR_NEWMARK) {
        run_meta_number(&m, "beta", a->beta, "1");
        run_meta_number(&m, "gamma", a->gamma, "1");
    } else if (a->method == IR_DP54) {
        run_meta_number(&m, "rtol", a->rtol, "1");
        run_meta_number(&m, "atol", a->atol, "m");
    }
    m.duration_s = s->wall_s;
    jw w;
    jw_init(&w, f.f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "status", failure ? "failed" : "completed");
    if (failure) jw_string(&w, "error", failure);
    jw_number(&w, "t_end_s", s->t_end);
    jw_object(&w, "statistics");
    jw_int(&w, "steps", s->steps);
    jw_int(&w, "rejected_steps", s->rejected);
    jw_int(&w, "newton_iterations", s->newton_iterations);
    jw_int(&w, "max_newton_iterations_per_step", s->max_iterations);
    jw_int(&w, "factorisations", s->factorisations);
    jw_number(&w, "steps_per_s", s->steps_per_s);
    jw_end(&w);
    jw_array(&w, "columns");
    for (int i = 0; i < r->ncols; i++) {
        jw_object(&w, NULL);
        jw_string(&w, "name", r->names[i]);
        if (i > 0 && r->nrows > 0) {
            jw_number(&w, "min", r->lo[i]);
            jw_number(&w, "max", r->hi[i]);
            jw_number(&w, "mean", r->mean[i]);
            jw_number(&w, "std", r->nrows > 1 ? sqrt(r->m2[i] / r->nrows) : 0);
        }
        jw_end(&w);
    }
    jw_end(&w);
    jw_int(&w, "rows", r->nrows);
    jw_end(&w);
    jw_finish(&w);
    outfile_close(&f, 1);
    free(path);
}

/* Step to the end, writing a row at every output time. */
static int integrate(const ts_system *sys, const ir_analysis *a, integ *g, record *r, outputs *o,
                     const an_context *cx, char *err, size_t errsize)
{
    double h = a->step, T = a->duration;
    long nsteps = (long)llround(T / h);
    int dense = a->method == IR_DP54;
    double dt_out = dense ? (a->sample > 0 ? a->sample : h) : h * (a->every > 0 ? a->every : 1);
    long nout = (long)floor(T / dt_out + 1e-9);
    prog_bar *bar = prog_start("transient", nout, cx->progress);
    integ_sample(g, 0.0);
    record_row(r, sys, a, g, 0.0);
    tab_row(o->csv, r->row);
    npy_stream_rows(o->npy, r->row, 1);
    int rc = 0;
    long k = 1, step = 0;
    while (k <= nout) {
        double tk = k * dt_out;
        if (!dense && step < nsteps) {
            if ((rc = integ_step(g, T, err, errsize))) break;
            step++;
            if (step % (a->every > 0 ? a->every : 1) != 0) continue;
            tk = integ_time(g);
        } else if (dense && integ_time(g) < tk - 1e-12 * tk) {
            if ((rc = integ_step(g, T, err, errsize))) break;
            continue;
        } else if (!dense) {
            break;
        }
        integ_sample(g, tk);
        record_row(r, sys, a, g, tk);
        if (tab_row(o->csv, r->row) || npy_stream_rows(o->npy, r->row, 1)) {
            snprintf(err, errsize, "cannot write the results");
            rc = -1;
            break;
        }
        prog_update(bar, k);
        k++;
    }
    prog_finish(bar);
    return rc;
}

int tr_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, tr_summary *sum,
           char *err, size_t errsize)
{
    memset(sum, 0, sizeof *sum);
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s", cx->dir);
        return -1;
    }
    ts_system sys;
    if (ts_build(ir, &sys, err, errsize)) return -1;
    double *q0 = calloc((size_t)sys.n + 1, sizeof *q0);
    record r;
    memset(&r, 0, sizeof r);
    outputs o = {NULL, NULL};
    char cerr[256];
    integ g;
    int rc = -1, started = 0;
    if (!q0 || record_init(&r, &sys, a)) {
        snprintf(err, errsize, "out of memory");
        goto done;
    }
    integ_static_start(&sys, q0);
    integ_settings st = integ_from_analysis(a, a->step);
    if (integ_init(&g, &sys, &st, q0, NULL, 0.0, err, errsize)) goto done;
    started = 1;
    if (open_outputs(&o, cx->dir, &r, err, errsize)) goto done;
    double t0 = now_s();
    rc = integrate(&sys, a, &g, &r, &o, cx, err, errsize);
    sum->wall_s = now_s() - t0;
    long st5[5];
    integ_stats(&g, st5);
    sum->steps = st5[0], sum->rejected = st5[1], sum->newton_iterations = st5[2];
    sum->max_iterations = (int)st5[3], sum->factorisations = st5[4];
    sum->steps_per_s = sum->wall_s > 0 ? sum->steps / sum->wall_s : 0;
    sum->t_end = integ_time(&g);
    sum->failed = rc != 0;
    if (close_outputs(&o, 1, cerr, sizeof cerr) && rc == 0) {
        snprintf(err, errsize, "%s", cerr);
        rc = -1;
    }
    o.csv = NULL, o.npy = NULL;
    write_summary(cx->dir, ir, a, cx, &r, sum, rc ? err : NULL);
done:
    if (o.csv || o.npy) close_outputs(&o, 0, cerr, sizeof cerr);
    if (started) integ_free(&g);
    record_free(&r);
    free(q0);
    ts_free(&sys);
    return rc;
}
