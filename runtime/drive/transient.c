/*
 * transient.c — time histories of the probes (transient.h).
 */
#include "runtime/drive/transient.h"

#include "runtime/drive/layout.h"
#include "runtime/drive/summary.h"
#include "runtime/io/npy.h"
#include "runtime/io/progress.h"
#include "runtime/io/rowpipe.h"
#include "runtime/io/runstats.h"
#include "runtime/io/table.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int row_columns(const dv_analysis *a)
{
    int n = 1;
    for (int p = 0; p < a->nprobes; p++) n += a->probe_ncols[p];
    return n;
}

/* The row at time t from the sampled state. */
static void fill_row(const dv_analysis *a, const dv_sim *sim, double t, double *row)
{
    sim->sample(sim->ctx, t);
    row[0] = t;
    for (int p = 0, c = 1; p < a->nprobes; c += a->probe_ncols[p], p++)
        sim->probe(sim->ctx, p, row + c);
}

/* Step to the end, a row to fn at every output time: every `every`-th
   step of a fixed-step method, or at multiples of the sample interval
   from the dense output of an adaptive one. */
static int integrate(const dv_analysis *a, const dv_sim *sim, double *row, int ncols, int progress,
                     dv_row_fn fn, void *ctx, char *err, size_t errsize)
{
    double T = a->duration, dt_out = dv_output_interval(a);
    int every = a->every > 0 ? a->every : 1;
    long nout = dv_output_rows(a) - 1, k = 1, step = 0;
    prog_bar *bar = prog_start(a->name, nout, progress);
    fill_row(a, sim, 0.0, row);
    int rc = fn(ctx, row, ncols) ? -2 : 0;
    while (rc == 0 && k <= nout) {
        double tk;
        if (a->dense) { /* step past the output time, then read it off the dense output */
            tk = k * dt_out;
            if (sim->time(sim->ctx) < tk - 1e-12 * tk) {
                rc = sim->step(sim->ctx, T, err, errsize);
                continue;
            }
        } else {
            if ((rc = sim->step(sim->ctx, T, err, errsize))) break;
            if (++step % every != 0) continue;
            tk = sim->time(sim->ctx);
        }
        fill_row(a, sim, tk, row);
        if (fn(ctx, row, ncols)) rc = -2;
        prog_update(bar, k);
        k++;
    }
    prog_finish(bar);
    if (rc == -2)
        snprintf(err, errsize, "cannot write the results at t = %.6g s: %s", sim->time(sim->ctx),
                 io_strerror(io_errno()));
    return rc ? -1 : 0;
}

/* The step against what it must resolve (analysis.h): 0, or −1 with the
   error (the warnings are dv_transient_run's). */
static int step_error(const dv_analysis *a, const dv_sim *sim, char *err, size_t errsize)
{
    double wmax[DV_MAX_ROTORS];
    char note[8];
    if (a->nrotors > DV_MAX_ROTORS) return 0; /* the checker refuses more */
    dv_max_speeds(a, sim, a->duration, wmax);
    double h = a->dense ? dv_output_interval(a) : a->step;
    return dv_step_check(a, wmax, h, a->dense ? "output interval" : "step", note, sizeof note, err,
                         errsize);
}

int dv_transient_rows(const dv_analysis *a, const dv_sim *sim, int progress, dv_row_fn fn,
                      void *ctx, dv_transient_result *res, char *err, size_t errsize)
{
    memset(res, 0, sizeof *res);
    if (dv_transient_plan(a, err, errsize)) return -1;
    int ncols = row_columns(a);
    double *row = calloc((size_t)ncols, sizeof *row);
    if (!row) {
        snprintf(err, errsize, "out of memory for a row of %d columns", ncols);
        return -1;
    }
    int rc = sim->start(sim->ctx, a->step, err, errsize), started = rc == 0;
    if (rc == 0) rc = step_error(a, sim, err, errsize); /* after start: RK4's limit is said first */
    if (rc == 0) {
        double t0 = now_s();
        rc = integrate(a, sim, row, ncols, progress, fn, ctx, err, errsize);
        res->wall_s = now_s() - t0;
        sim->stats(sim->ctx, &res->stats);
        res->steps_per_s = res->wall_s > 0 ? res->stats.steps / res->wall_s : 0;
        res->t_end = sim->time(sim->ctx);
        res->failed = rc != 0;
    }
    if (started) sim->finish(sim->ctx);
    free(row);
    return rc;
}

/* --- the results folder ------------------------------------------------------ */

/* Rows go to CSV and NPY, through a writer thread (rowpipe.h) so that the
   integration does not wait for their text; per-column statistics for
   the summary. */
typedef struct writer {
    tab_writer *csv;
    npy_stream *npy;
    rstat_cols stats;
    rp_pipe *pipe;
    double fail_t; /* the time of the first row that could not be written */
} writer;

static int write_row(void *ctx, const double *row, int ncols)
{
    writer *w = ctx;
    (void)ncols;
    return rp_push(w->pipe, row) ? 1 : 0;
}

/* A block of rows into the tables (on the writer thread). */
static int write_block(void *ctx, const double *rows, long nrows, int ncols)
{
    writer *w = ctx;
    long done = tab_write_rows(w->csv, rows, nrows);
    if (done < nrows) return w->fail_t = rows[(done > 0 ? done : 0) * ncols], 1;
    rstat_cols_rows(&w->stats, rows, nrows);
    if (npy_stream_rows(w->npy, rows, nrows)) return w->fail_t = rows[0], 1;
    return 0;
}

/* The tables, or none: what was opened is discarded on a failure. */
static int writer_open(writer *w, const dv_analysis *a, const char *dir, char *err, size_t errsize)
{
    memset(w, 0, sizeof *w);
    char *csv = path_join(dir, "transient.csv"), *npy = path_join(dir, "transient.npy");
    int rc = -1;
    if (rstat_cols_init(&w->stats, a->ncols) || !csv || !npy)
        snprintf(err, errsize, "out of memory for the tables of %d columns", a->ncols);
    else if ((w->csv = tab_open(csv, a->ncols, a->cols, a->col_units, err, errsize)) &&
             (w->npy = npy_stream_open(npy, a->ncols, err, errsize))) {
        if ((w->pipe = rp_open(a->ncols, write_block, w, 1)))
            rc = 0;
        else
            snprintf(err, errsize, "out of memory for the rows of %d columns", a->ncols);
    }
    free(csv);
    free(npy);
    if (rc && w->csv) tab_close(w->csv, 0, NULL, 0);
    if (rc && w->npy) npy_stream_close(w->npy, 0, NULL, 0);
    if (rc) w->csv = NULL, w->npy = NULL;
    return rc;
}

/* Close the tables: keep what was computed (ok), even after a failure,
   or discard them. */
static int writer_close(writer *w, int ok, char *err, size_t errsize)
{
    int rc = 0;
    char later[256];                          /* the tables' messages after the rows' */
    if (w->pipe && rp_close(w->pipe) && ok) { /* the rows still in it */
        snprintf(err, errsize, "cannot write the results at t = %.6g s: %s", w->fail_t,
                 io_strerror(io_errno()));
        rc = -1;
    }
    w->pipe = NULL;
    if (w->csv && tab_close(w->csv, ok, rc ? later : err, rc ? sizeof later : errsize)) rc = -1;
    if (w->npy && npy_stream_close(w->npy, ok, rc ? later : err, rc ? sizeof later : errsize))
        rc = -1;
    w->csv = NULL, w->npy = NULL;
    return rc;
}

static void summary_meta(const dv_analysis *a, const dv_context *cx, run_clock start, run_meta *m)
{
    dv_meta(m, cx, a, start);
    run_meta_number(m, "step", a->step, "s");
    run_meta_number(m, "duration", a->duration, "s");
    dv_describe(a, m);
}

static void write_law(jw *w, const dv_analysis *a, const dv_law *l)
{
    int man = l->slot >= a->nrotors;
    jw_object(w, NULL);
    jw_number(w, "t_s", l->t);
    jw_string_parts(w, "what", man ? (a->maneuver ? a->maneuver : "") : a->rotor_names[l->slot],
                    man ? "" : ".speed");
    jw_string(w, "by", l->when ? "when" : "at");
    jw_number(w, "from", l->from);
    jw_number(w, "to", l->to);
    jw_string(w, "unit", man ? "-" : "rad/s");
    jw_number(w, "over_s", l->over);
    jw_end(w);
}

/* The speed laws and the maneuver's profile as the run changed them, in
   time order: the timed changes (folded into the laws) up to a trigger's
   switch of the same law, which replaces the law from its time on, and the
   switches. */
static void write_laws(jw *w, const dv_analysis *a, const dv_stats *st)
{
    if (a->nlaws == 0 && st->nswitched == 0) return;
    jw_array(w, "law_changes");
    int i = 0, k = 0;
    while (i < a->nlaws || k < st->nswitched) {
        const dv_law *l = i < a->nlaws ? &a->laws[i] : NULL;
        const dv_law *g = k < st->nswitched ? &st->switched[k] : NULL;
        if (l && g && g->t <= l->t) l = NULL;
        if (!l) {
            write_law(w, a, g), k++;
            continue;
        }
        i++;
        int replaced = 0; /* a switch of its law before it */
        for (int j = 0; j < st->nswitched; j++)
            replaced |= st->switched[j].slot == l->slot && st->switched[j].t <= l->t;
        if (!replaced) write_law(w, a, l);
    }
    jw_end(w);
}

static void summary_body(jw *w, const dv_analysis *a, const writer *wr,
                         const dv_transient_result *r, const char *failure)
{
    jw_string(w, "status", failure ? "failed" : "completed");
    if (failure) jw_string(w, "error", failure);
    jw_number(w, "t_end_s", r->t_end);
    const dv_stats *st = &r->stats;
    rstat_solver_write(w, st->steps, st->rejected, st->newton_iterations, st->max_iterations,
                       st->factorisations, r->steps_per_s);
    if (a->nevents > 0) { /* the timeline as run: steps of values, those that split a step */
        jw_int(w, "events_run", st->events);
        jw_int(w, "split_steps", st->split_steps);
    }
    if (a->ntriggers > 0) { /* the conditional ones that fired, and when the first did */
        jw_int(w, "triggers_fired", st->triggers);
        if (st->triggers > 0) jw_number(w, "first_trigger_s", st->trigger_t);
    }
    write_laws(w, a, st);
    if (st->reduce_method[0]) dv_reduction_write(w, st);
    rstat_cols_write(w, &wr->stats, a->cols);
    if (a->nrubs > 0) { /* the clearance circles the orbit figures draw */
        jw_array(w, "rubs");
        for (int i = 0; i < a->nrubs; i++) {
            jw_object(w, NULL);
            jw_string(w, "name", a->rub_names[i]);
            jw_string(w, "station", a->rub_stations[i]);
            jw_number(w, "clearance_m", a->rub_geom[3 * i]);
            jw_array_inline(w, "offset_m");
            jw_number(w, NULL, a->rub_geom[3 * i + 1]);
            jw_number(w, NULL, a->rub_geom[3 * i + 2]);
            jw_end(w);
            jw_end(w);
        }
        jw_end(w);
    }
}

/* Put the tables and the summary into place in the stage (rc: how the run
   went; *whole: all three files were written, even for a failed
   integration, which they record).  The summary is opened first, so
   tables never stand without one. */
static int transient_finish(const dv_analysis *a, const dv_context *cx, const char *dir,
                            run_clock start, writer *wr, const dv_transient_result *r, int rc,
                            int *whole, char *err, size_t errsize)
{
    run_meta m;
    summary_meta(a, cx, start, &m);
    dv_summary s;
    *whole = 0;
    if (dv_summary_open(&s, dir, "transient.json", &m)) {
        int e = errno;
        writer_close(wr, 0, NULL, 0);
        if (rc == 0)
            snprintf(err, errsize, "cannot write %s/transient.json: %s", dir, io_strerror(e));
        return -1;
    }
    char cerr[256];
    int tables = writer_close(wr, 1, cerr, sizeof cerr) == 0;
    if (!tables && rc == 0) snprintf(err, errsize, "%s", cerr);
    if (!tables) rc = -1;
    summary_body(&s.w, a, wr, r, rc ? err : NULL);
    int summary = dv_summary_close(&s) == 0;
    if (!summary && rc == 0)
        snprintf(err, errsize, "cannot write %s/transient.json: %s", dir, io_strerror(errno));
    if (!summary) rc = -1;
    *whole = tables && summary && (rc == 0 || r->failed);
    return rc;
}

/* The step against what it must resolve (analysis.h): an error, or a
   warning for the summary. */
static int step_resolution(const dv_analysis *a, const dv_sim *sim, const dv_context *cx, char *err,
                           size_t errsize)
{
    double wmax[DV_MAX_ROTORS];
    char note[RWARN_LEN];
    if (a->nrotors > DV_MAX_ROTORS) return 0; /* the checker refuses more */
    dv_max_speeds(a, sim, a->duration, wmax);
    double h = a->dense ? dv_output_interval(a) : a->step;
    if (dv_step_check(a, wmax, h, a->dense ? "output interval" : "step", note, sizeof note, err,
                      errsize))
        return -1;
    if (note[0]) rwarn_add(cx->warnings, "step", "%s", note);
    return 0;
}

/* After a failure to write: where the previous and the partial results are. */
static void say_kept(const dv_run *run, char *err, size_t errsize)
{
    size_t n = strlen(err);
    if (n + 1 < errsize)
        snprintf(err + n, errsize - n,
                 "; the previous results in %s are kept, this run's partial ones are in %s",
                 run->dir, run->stage);
}

int dv_transient_run(const dv_analysis *a, const dv_sim *sim, const dv_context *cx,
                     dv_transient_result *res, char *err, size_t errsize)
{
    run_clock start = run_clock_now();
    memset(res, 0, sizeof *res);
    if (dv_transient_plan(a, err, errsize) ||
        dv_output_fits(dv_transient_bytes(a), cx->max_output, "transient.csv and transient.npy",
                       "shorten the duration or record less often ('every', 'sample')", err,
                       errsize) ||
        step_resolution(a, sim, cx, err, errsize))
        return -1; /* before the folder is touched */
    dv_run run;    /* the run writes run.stage, swapped in as cx->dir when whole */
    if (dv_run_begin(&run, cx->dir, "transient", cx->key, 0, err, errsize)) return -1;
    writer w;
    int rc = writer_open(&w, a, run.stage, err, errsize), whole = 0;
    if (rc == 0) rc = dv_transient_rows(a, sim, cx->progress, write_row, &w, res, err, errsize);
    if (res->stats.beyond_samples > 0) /* a law held at its edge at samples between steps */
        rwarn_add(cx->warnings, "beyond",
                  "%ld recorded samples, the first at t = %.9g s, lie beyond the law of %s; their "
                  "element outputs are the law held at its edge",
                  res->stats.beyond_samples, res->stats.beyond_t, res->stats.beyond_what);
    rc = transient_finish(a, cx, run.stage, start, &w, res, rc, &whole, err, errsize);
    rstat_cols_free(&w.stats);
    res->replaced = run.replaced;
    if (!whole) {
        say_kept(&run, err, errsize);
        dv_run_release(&run);
        return -1;
    }
    char cerr[512];
    if (dv_run_commit(&run, cerr, sizeof cerr) && rc == 0) {
        snprintf(err, errsize, "%s", cerr);
        rc = -1;
    }
    return rc;
}
