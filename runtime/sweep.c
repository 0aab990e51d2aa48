/*
 * sweep.c — running a sweep's points on worker threads and writing their
 * results in point order (see sweep.h).
 */
#include "runtime/sweep.h"

#include "runtime/integ.h"
#include "runtime/base/json.h"
#include "runtime/io/outfile.h"
#include "runtime/io/progress.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/table.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* One computed point, waiting to be written in order. */
typedef struct point {
    int ready, ok;
    double value;
    double *values;  /* measure columns */
    double *px, *py; /* Poincaré points of the first poincare measure */
    int npoinc;
    cls_result cls;
    char err[256];
} point;

typedef struct sweep_run {
    const ir_model *base;
    int index;
    const ir_analysis *a;
    sw_model_fn make;
    void *ctx;
    int npoints, first, next; /* next: the next point to take */
    int ncols, nrev;
    point *pts;
    pthread_mutex_t lock;
    pthread_cond_t done;
    prog_bar *bar;
} sweep_run;

static double value_of(const ir_analysis *a, int i)
{
    return a->vary_from + i * a->vary_step;
}

static void compute(sweep_run *s, int i, point *p)
{
    p->value = value_of(s->a, i);
    ir_model *ir = s->make(s->ctx, p->value, p->err, sizeof p->err);
    if (!ir) return;
    p->ok = sw_point(ir, &ir->analyses[s->index], p->values, p->px, p->py, &p->cls, p->err,
                     sizeof p->err) == 0;
    ir_free(ir);
}

static void *worker(void *arg)
{
    sweep_run *s = arg;
    for (;;) {
        pthread_mutex_lock(&s->lock);
        int i = s->next < s->npoints ? s->next++ : -1;
        pthread_mutex_unlock(&s->lock);
        if (i < 0) return NULL;
        point *p = &s->pts[i];
        compute(s, i, p);
        pthread_mutex_lock(&s->lock);
        p->ready = 1;
        pthread_cond_broadcast(&s->done);
        pthread_mutex_unlock(&s->lock);
        prog_add(s->bar, 1);
    }
}

static int has_poincare(const ir_analysis *a)
{
    for (int m = 0; m < a->nmeasures; m++)
        if (a->measures[m].kind == IR_MEASURE_POINCARE) return 1;
    return 0;
}

/* --- result files ---------------------------------------------------------- */

typedef struct files {
    tab_writer *table, *poinc;
    char *table_path, *poinc_path, *table_final, *poinc_final;
} files;

char **sw_table_columns(const ir_analysis *a, int *ncols)
{
    int nm = sw_measure_columns(a);
    *ncols = 3 + nm;
    char **n = calloc((size_t)*ncols, sizeof *n);
    if (!n) return NULL;
    char vunit[64];
    snprintf(vunit, sizeof vunit, "%s [%s]", a->vary, a->vary_unit[0] ? a->vary_unit : "SI");
    n[0] = strdup("point");
    n[1] = strdup(a->vary);
    n[2] = strdup(vunit);
    int c = 3;
    static const char *const kinds[] = {"rms", "pp", "maxforce", "poincare", "spectrum"};
    for (int m = 0; m < a->nmeasures; m++) {
        const ir_measure *me = &a->measures[m];
        const char *pn = a->probes[me->probe].name;
        char buf[192];
        if (me->kind == IR_MEASURE_POINCARE) {
            snprintf(buf, sizeof buf, "poincare(%s).period", pn), n[c++] = strdup(buf);
            snprintf(buf, sizeof buf, "poincare(%s).measure", pn), n[c++] = strdup(buf);
        } else if (me->kind == IR_MEASURE_SPECTRUM) {
            static const char *const sp[] = {"x_peak_hz", "x_peak_amp", "y_peak_hz", "y_peak_amp"};
            for (int k = 0; k < 4; k++)
                snprintf(buf, sizeof buf, "spectrum(%s).%s", pn, sp[k]), n[c++] = strdup(buf);
        } else {
            snprintf(buf, sizeof buf, "%s(%s)", kinds[me->kind], pn), n[c++] = strdup(buf);
        }
    }
    return n;
}

static void free_names(char **n, int k)
{
    for (int i = 0; n && i < k; i++) free(n[i]);
    free(n);
}

/* Drop the rows of points ≥ keep from a partial Poincaré table (a crash
   may have written them before their point's row in the sweep table). */
static int trim_poincare(const char *path, int keep, char *err, size_t errsize)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    outfile o;
    if (outfile_open(&o, path) != 0) {
        fclose(f);
        snprintf(err, errsize, "cannot rewrite %s: %s", path, strerror(errno));
        return -1;
    }
    char line[4096];
    int header = 1;
    while (fgets(line, sizeof line, f)) {
        size_t len = strlen(line);
        if (len == 0 || line[len - 1] != '\n') break; /* torn last line */
        if (!header && atoi(line) >= keep) continue;
        fputs(line, o.f);
        header = 0;
    }
    fclose(f);
    return outfile_close(&o, 1) == 0 ? 0 : -1;
}

/* sweep.key holds the fingerprint of the model and settings a sweep runs
   (ir_fingerprint): a resume must find the same, or its rows would mix two
   different sweeps. */
static int check_key(const sweep_run *s, const an_context *cx, int resume, char *err,
                     size_t errsize)
{
    char key[17], old[64] = "";
    if (ir_fingerprint(s->base, key)) return snprintf(err, errsize, "out of memory"), -1;
    char *path = path_join(cx->dir, "sweep.key"), *part = path_join(cx->dir, "sweep.csv.partial");
    if (!path || !part) {
        free(path), free(part);
        return snprintf(err, errsize, "out of memory"), -1;
    }
    int rc = 0;
    FILE *f = resume ? fopen(path, "r") : NULL;
    if (f) {
        if (!fgets(old, sizeof old, f)) old[0] = '\0';
        fclose(f);
        old[strcspn(old, "\n")] = '\0';
    }
    int partial = access(part, F_OK) == 0;
    if (resume && partial && strcmp(old, key) != 0) {
        snprintf(err, errsize,
                 "cannot resume the sweep in %s: it was run with another model or other settings "
                 "(start it again without --resume, or give another --out)",
                 cx->dir);
        rc = -1;
    } else {
        outfile o;
        rc = outfile_open(&o, path) == 0 && fprintf(o.f, "%s\n", key) > 0 ? outfile_close(&o, 1)
                                                                          : -1;
        if (rc) snprintf(err, errsize, "cannot write %s", path);
    }
    free(path), free(part);
    return rc;
}

/* The class counts and failures of the points a resumed sweep takes over. */
static void tally_resumed(sw_summary *sum, const sweep_run *s, const char *table, int done)
{
    int ncols;
    char **names = sw_table_columns(s->a, &ncols), err[256];
    int period_col = -1;
    for (int c = 3; names && c < ncols && period_col < 0; c++)
        if (strstr(names[c], ").period") && !strncmp(names[c], "poincare(", 9)) period_col = c;
    double *first = NULL, *period = NULL;
    long n1 = 0, n2 = 0;
    if (names && ncols > 3) tab_read_column(table, names[3], &first, &n1, err, sizeof err);
    if (period_col >= 0) tab_read_column(table, names[period_col], &period, &n2, err, sizeof err);
    for (long i = 0; i < n1 && i < done; i++) {
        if (isnan(first[i])) {
            if (sum->failed++ == 0) {
                sum->first_failed = (int)i;
                snprintf(sum->first_error, sizeof sum->first_error, "(in the resumed part)");
            }
        } else if (period && i < n2) {
            double p = period[i];
            sum->classes[p > 0 ? 0 : p == 0 ? 1 : p == -1 ? 2 : 3]++;
        }
    }
    free(first), free(period);
    free_names(names, ncols);
}

static int open_files(files *fl, const sweep_run *s, const an_context *cx, int *done, char *err,
                      size_t errsize)
{
    int bif = s->a->kind == IR_ANALYSIS_BIFURCATION, ncols;
    const char *pname = bif ? "bifurcation.csv" : "poincare.csv";
    char part[64];
    fl->table_final = path_join(cx->dir, "sweep.csv");
    fl->poinc_final = path_join(cx->dir, pname);
    fl->table_path = path_join(cx->dir, "sweep.csv.partial");
    snprintf(part, sizeof part, "%s.partial", pname);
    fl->poinc_path = path_join(cx->dir, part);
    char **names = sw_table_columns(s->a, &ncols);
    static const char *const pnames[] = {"point", "value", "rev", "x", "y"};
    long present = 0, pp;
    if (!fl->table_final || !fl->poinc_final || !fl->table_path || !fl->poinc_path || !names) {
        free_names(names, ncols);
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    if (check_key(s, cx, cx->resume, err, errsize)) {
        free_names(names, ncols);
        return -1;
    }
    if (!cx->resume) {
        unlink(fl->table_path);
        unlink(fl->poinc_path);
    }
    fl->table =
        tab_open_append(fl->table_path, ncols, (const char *const *)names, &present, err, errsize);
    free_names(names, ncols);
    if (!fl->table) return -1;
    *done = (int)present;
    if (trim_poincare(fl->poinc_path, *done, err, errsize)) return -1;
    fl->poinc = tab_open_append(fl->poinc_path, 5, pnames, &pp, err, errsize);
    return fl->poinc ? 0 : -1;
}

static int write_point(files *fl, const sweep_run *s, int i, const point *p)
{
    double *row = malloc((size_t)(s->ncols + 3) * sizeof *row);
    if (!row) return -1;
    row[0] = i;
    row[1] = p->value;
    row[2] = p->value / s->a->vary_unit_factor;
    for (int c = 0; c < s->ncols; c++) row[3 + c] = p->ok ? p->values[c] : NAN;
    int rc = 0;
    for (int k = 0; p->ok && has_poincare(s->a) && k < p->npoinc && rc == 0; k++) {
        double pr[5] = {i, p->value, k, p->px[k], p->py[k]};
        rc = tab_row(fl->poinc, pr);
    }
    if (rc == 0) rc = tab_row(fl->table, row); /* last: the point is complete */
    free(row);
    return rc;
}

static int close_files(files *fl, int complete, char *err, size_t errsize)
{
    int rc = 0;
    if (fl->poinc && tab_close(fl->poinc, 1, err, errsize)) rc = -1;
    if (fl->table && tab_close(fl->table, 1, err, errsize)) rc = -1;
    if (rc == 0 && complete) {
        if (rename(fl->poinc_path, fl->poinc_final) || rename(fl->table_path, fl->table_final)) {
            snprintf(err, errsize, "cannot rename the results into place: %s", strerror(errno));
            rc = -1;
        }
    }
    free(fl->table_path), free(fl->poinc_path), free(fl->table_final), free(fl->poinc_final);
    memset(fl, 0, sizeof *fl);
    return rc;
}

/* --- summary ---------------------------------------------------------------- */

static void write_json(const sweep_run *s, const an_context *cx, run_clock start,
                       const sw_summary *sum, const char *failure)
{
    char *path = path_join(cx->dir, "sweep.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    const ir_analysis *a = s->a;
    run_meta m;
    an_meta_init(&m, cx, s->base, a, start);
    run_meta_number(&m, "settle", floor(a->settle_rev + 0.5), "rev");
    run_meta_number(&m, "keep", floor(a->keep_rev + 1e-9), "rev");
    if (a->steps_per_rev)
        run_meta_number(&m, "steps_per_rev", a->steps_per_rev, "1");
    else
        run_meta_number(&m, "step", a->step, "s"); /* shortened to fill each revolution */
    integ_describe(a, &m);
    jw w;
    jw_init(&w, f.f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "status", failure ? "interrupted" : "completed");
    if (failure) jw_string(&w, "error", failure);
    jw_string(&w, "vary", a->vary);
    jw_number(&w, "from", a->vary_from);
    jw_number(&w, "to", a->vary_to);
    jw_number(&w, "step", a->vary_step);
    jw_int(&w, "points", sum->points);
    jw_int(&w, "computed", sum->computed);
    jw_int(&w, "resumed", sum->resumed);
    jw_int(&w, "failed_points", sum->failed);
    if (sum->failed) {
        jw_int(&w, "first_failed_point", sum->first_failed);
        jw_string(&w, "first_failure", sum->first_error);
    }
    jw_int(&w, "threads", sum->threads);
    jw_string(&w, "revolutions_of", s->base->rotors[a->rev_rotor].name);
    jw_object(&w, "motion");
    static const char *const k[] = {"periodic", "quasi-periodic", "chaotic", "undetermined"};
    for (int i = 0; i < 4; i++) jw_int(&w, k[i], sum->classes[i]);
    jw_end(&w);
    jw_string(&w, "period_code",
              "poincare(P).period: n > 0 period-n, 0 quasi-periodic, -1 chaotic, -2 undetermined");
    jw_end(&w);
    jw_finish(&w);
    outfile_close(&f, 1);
    free(path);
}

/* --- the run ------------------------------------------------------------------ */

static int alloc_points(sweep_run *s)
{
    s->pts = calloc((size_t)s->npoints + 1, sizeof *s->pts);
    if (!s->pts) return -1;
    for (int i = 0; i < s->npoints; i++) {
        point *p = &s->pts[i];
        p->values = calloc((size_t)s->ncols + 1, sizeof *p->values);
        p->px = calloc((size_t)s->nrev + 1, sizeof *p->px);
        p->py = calloc((size_t)s->nrev + 1, sizeof *p->py);
        if (!p->values || !p->px || !p->py) return -1;
        p->npoinc = s->nrev;
    }
    return 0;
}

static void free_points(sweep_run *s)
{
    for (int i = 0; s->pts && i < s->npoints; i++) {
        free(s->pts[i].values), free(s->pts[i].px), free(s->pts[i].py);
    }
    free(s->pts);
}

static int worker_count(int asked)
{
    if (asked > 0) return asked;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

static void tally(sw_summary *sum, const sweep_run *s, int i, const point *p)
{
    if (!p->ok) {
        if (sum->failed++ == 0) {
            sum->first_failed = i;
            snprintf(sum->first_error, sizeof sum->first_error, "%s", p->err);
        }
        return;
    }
    if (has_poincare(s->a)) sum->classes[p->cls.kind]++;
}

int sw_run(const ir_model *base, int index, sw_model_fn make, void *ctx, const an_context *cx,
           sw_summary *out, char *err, size_t errsize)
{
    run_clock start = run_clock_now();
    memset(out, 0, sizeof *out);
    sweep_run s;
    memset(&s, 0, sizeof s);
    s.base = base, s.index = index, s.a = &base->analyses[index], s.make = make, s.ctx = ctx;
    s.npoints = s.a->vary_count;
    s.ncols = sw_measure_columns(s.a);
    s.nrev = (int)floor(s.a->keep_rev + 1e-9);
    out->points = s.npoints;
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s", cx->dir);
        return -1;
    }
    files fl;
    memset(&fl, 0, sizeof fl);
    int done = 0, rc = -1, opened = 0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (alloc_points(&s) || open_files(&fl, &s, cx, &done, err, errsize)) goto finish;
    opened = 1;
    out->resumed = done;
    if (done > 0) tally_resumed(out, &s, fl.table_path, done);
    s.first = s.next = done;
    out->threads = worker_count(cx->threads);
    if (out->threads > s.npoints - done) out->threads = s.npoints - done > 0 ? s.npoints - done : 1;
    pthread_mutex_init(&s.lock, NULL);
    pthread_cond_init(&s.done, NULL);
    s.bar = prog_start(ir_analysis_name(s.a->kind), s.npoints - done, cx->progress);
    pthread_t *th = calloc((size_t)out->threads, sizeof *th);
    int started = 0;
    for (int t = 0; th && t < out->threads; t++)
        if (pthread_create(&th[t], NULL, worker, &s) == 0) started++;
    rc = started > 0 ? 0 : -1;
    if (rc) snprintf(err, errsize, "cannot start worker threads");
    /* write in order as points complete */
    for (int i = done; rc == 0 && i < s.npoints; i++) {
        pthread_mutex_lock(&s.lock);
        while (!s.pts[i].ready) pthread_cond_wait(&s.done, &s.lock);
        pthread_mutex_unlock(&s.lock);
        if (write_point(&fl, &s, i, &s.pts[i])) {
            snprintf(err, errsize, "cannot write the sweep results");
            rc = -1;
        }
        tally(out, &s, i, &s.pts[i]);
        out->computed++;
    }
    if (rc) { /* stop the workers early */
        pthread_mutex_lock(&s.lock);
        s.next = s.npoints;
        pthread_mutex_unlock(&s.lock);
    }
    for (int t = 0; t < started; t++) pthread_join(th[t], NULL);
    free(th);
    prog_finish(s.bar);
    pthread_mutex_destroy(&s.lock);
    pthread_cond_destroy(&s.done);
finish:;
    char cerr[256] = "";
    int crc = close_files(&fl, rc == 0, cerr, sizeof cerr);
    if (crc && rc == 0) {
        snprintf(err, errsize, "%s", cerr);
        rc = -1;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    out->wall_s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    if (opened) write_json(&s, cx, start, out, rc ? err : NULL); /* a refused resume leaves it */
    free_points(&s);
    return rc;
}
