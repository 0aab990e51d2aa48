/*
 * solver_rt.c — the runtime of a generated solver: the command line,
 * parameter overrides, the transient and sweep drivers and their result
 * files.  `whirl emit` writes it after the model section (struct gen_data,
 * gen_base, the tables of solver_types.h, gen_nl_eval); the integration
 * itself is runtime/numerics/newmark_core.h, called with a system whose sizes
 * are compile-time constants.  Every step the interpreter takes
 * (runtime/transient.c, steady.c, sweep.c) is taken here in the same
 * order, so the numbers are the same; docs/codegen.md says what differs.
 */
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef WHIRL_LAPACK
/* LAPACK's band LU (Fortran interface; what LAPACKE_dgbtrf calls for
   column-major storage, declared here so no LAPACKE header is needed). */
extern void dgbtrf_(const int *m, const int *n, const int *kl, const int *ku, double *ab,
                    const int *ldab, int *ipiv, int *info);
#endif
#ifdef WHIRL_MPI
#include <mpi.h>
#endif

/* --- factorisations ------------------------------------------------------------ */

static unsigned long long gen_hash(const double *a, size_t n)
{
    const unsigned char *p = (const unsigned char *)a;
    unsigned long long h = 1469598103934665603ULL;
    for (size_t i = 0; i < n * sizeof *a; i++) h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

/* Band LU of a (GEN_LD × GEN_N) in place: a factorisation baked at emit time
   if a is a matrix it was made for, else LAPACK's dgbtrf (if linked), else −1. */
static int gen_factor(void *ctx, double *a, int *ipiv)
{
    (void)ctx;
    unsigned long long h = gen_hash(a, (size_t)GEN_LD * GEN_N);
    for (int i = 0; i < GEN_NBAKED; i++)
        if (gen_baked_lu[i].hash == h) {
            memcpy(a, gen_baked_lu[i].lu, (size_t)GEN_LD * GEN_N * sizeof *a);
            memcpy(ipiv, gen_baked_lu[i].ipiv, (size_t)GEN_N * sizeof *ipiv);
            return 0;
        }
#ifdef WHIRL_LAPACK
    int n = GEN_N, k = GEN_K, ld = GEN_LD, info = 0;
    dgbtrf_(&n, &n, &k, &k, a, &ld, ipiv, &info);
    return info;
#else
    return -1;
#endif
}

/* --- the system the Newmark core integrates -------------------------------------- */

static void gen_speeds(void *ctx, double t, double *w, double *alpha, double *theta)
{
    const struct gen_data *d = ctx;
    for (int r = 0; r < GEN_NROT; r++)
        if (gen_speed_of[r] < 0) speed_law_at(&d->law[r], t, &w[r], &alpha[r], &theta[r]);
    for (int pass = 0; pass < GEN_NROT; pass++)
        for (int r = 0; r < GEN_NROT; r++) {
            int s = gen_speed_of[r];
            if (s < 0) continue;
            speed_law_follow(d->ratio[r], d->offset[r], t, w[s], alpha[s], theta[s], &w[r],
                             &alpha[r], &theta[r]);
        }
}

static void gen_external(void *ctx, double t, const double *w, const double *alpha,
                         const double *theta, double *f)
{
    const struct gen_data *d = ctx;
    excite_forces(GEN_N, GEN_HAS_LOAD ? d->load : NULL, d->ub, GEN_NUB, d->force, GEN_NFORCE, t, w,
                  alpha, theta, f);
    excite_frame(gen_frame, GEN_NFRAME, alpha, f);
}

static int gen_nonlinear(void *ctx, double t, const double *q, const double *v, const double *a,
                         const double *w, const double *alpha, const double *th, double *fS,
                         double *Jq, double *Jv, double *Ja, double *out, int *bad)
{
    return gen_nl_eval(ctx, t, q, v, a, w, alpha, th, fS, Jq, Jv, Ja, out, bad);
}

/* The system: one constant, so the compiler folds its sizes and calls the
   callbacks directly. */
static const nmk_sys gen_sys = {GEN_N,        GEN_K,        GEN_LD,        GEN_NS,     GEN_NROT,
                                GEN_NEL,      GEN_OUT,      gen_S,         GEN_MASS_SINGULAR,
                                gen_speeds,   gen_external, gen_nonlinear, gen_factor, gen_el_name,
                                gen_el_line,  GEN_ACCEL,    GEN_NSPIN,     gen_spin_rotor,
                                gen_spin_dof, gen_spin_wgt, GEN_HAS_TWIST ? gen_twist : NULL};

static double gen_length_scale(const struct gen_data *d)
{
    double L = 0;
    for (int e = 0; e < GEN_NEL; e++)
        if (gen_el_length[e] >= 0) L = fmax(L, d->P[e][gen_el_length[e]]);
    return L;
}

/* The static deflection under the constant load, K q = f (runtime/integ.c). */
static int gen_static_start(const struct gen_data *d, double *q0, double *work, int *ipiv)
{
    memset(q0, 0, (size_t)GEN_N * sizeof *q0);
    if (!GEN_HAS_LOAD) return 0;
    memcpy(work, d->K, (size_t)GEN_LD * GEN_N * sizeof *work);
    for (int i = 0; i < GEN_NHOLD; i++) band_ops_hold(GEN_N, GEN_K, GEN_LD, work, gen_hold[i]);
    if (gen_factor(NULL, work, ipiv) != 0) return -1;
    memcpy(q0, d->load, (size_t)GEN_N * sizeof *q0);
    for (int i = 0; i < GEN_NHOLD; i++) q0[gen_hold[i]] = 0.0;
    band_ops_solve(GEN_N, GEN_K, GEN_LD, work, ipiv, q0);
    return 0;
}

/* An integration: the model's values, the system view and the state. */
typedef struct gen_run {
    struct gen_data d;
    const double *Gp[GEN_NROT];
    nmk_state s;
    double qs[GEN_N], vs[GEN_N], w[GEN_NROT], wa[GEN_NROT], wth[GEN_NROT];
    double fS[GEN_NS + 1], out[(GEN_NEL + 1) * GEN_OUT];
} gen_run;

static int gen_start(gen_run *r, const gen_analysis *a, double h, char *err, size_t errsize)
{
    for (int i = 0; i < GEN_NROT; i++) r->Gp[i] = r->d.G[i];
    nmk_mats mats = {r->d.M, r->d.C, r->d.K, r->Gp, &r->d};
    double q0[GEN_N + 1], work[GEN_LD * GEN_N + 1];
    int ipiv[GEN_N + 1];
    if (gen_static_start(&r->d, q0, work, ipiv) != 0) memset(q0, 0, sizeof q0);
    nm_opts o = {h, a->beta, a->gamma, 1e-10, 1e-10, 30};
    return nmk_init(&gen_sys, &mats, &r->s, &o, q0, NULL, 0.0, gen_length_scale(&r->d), err,
                    errsize);
}

/* The state at the current time, with the element outputs (integ_sample). */
static void gen_sample(gen_run *r, double t)
{
    memcpy(r->qs, r->s.q, sizeof r->qs);
    memcpy(r->vs, r->s.v, sizeof r->vs);
    if (GEN_NEL > 0) {
        gen_speeds(&r->d, t, r->w, r->wa, r->wth);
        gen_nl_eval(&r->d, t, r->qs, r->vs, r->s.a, r->w, r->wa, r->wth, r->fS, NULL, NULL, NULL,
                    r->out, NULL);
    }
}

/* --- parameters ---------------------------------------------------------------------- */

typedef struct gen_set {
    int param;
    double value;
} gen_set;

static int gen_find_param(const char *name)
{
    for (int i = 0; i < GEN_NPARAMS; i++)
        if (strcmp(gen_params[i].name, name) == 0) return i;
    return -1;
}

/* Apply one kind of map of parameter i = value (SI) to d: the moves by
   slope·(value − p₀) (exact = 0), or the values that are the parameter. */
static void gen_apply(struct gen_data *d, int i, double value, int exact)
{
    const gen_param *p = &gen_params[i];
    for (int m = p->first_map; m < p->first_map + p->nmaps; m++) {
        if (gen_maps[m].exact != exact) continue;
        double *x = (double *)((char *)d + gen_maps[m].off);
        if (exact)
            *x = value;
        else
            *x += gen_maps[m].slope * (value - p->value);
    }
}

/* The model with the --set values (the last of a name wins) and, if
   vary ≥ 0, parameter vary = value on top (a sweep's point replaces a
   --set of the same parameter).  As in the interpreter, a field set by
   its path (NAME.field) wins over the params its expression uses: moves
   first, then the params set exactly, then the paths. */
static void gen_model(struct gen_data *d, const gen_set *sets, int nsets, int vary, double value)
{
    double v[GEN_NPARAMS + 1];
    int set[GEN_NPARAMS + 1];
    memset(set, 0, sizeof set);
    for (int i = 0; i < nsets; i++) v[sets[i].param] = sets[i].value, set[sets[i].param] = 1;
    if (vary >= 0) v[vary] = value, set[vary] = 1;
    memcpy(d, &gen_base, sizeof *d);
    for (int i = 0; i < GEN_NPARAMS; i++)
        if (set[i]) gen_apply(d, i, v[i], 0);
    for (int path = 0; path < 2; path++)
        for (int i = 0; i < GEN_NPARAMS; i++)
            if (set[i] && (strchr(gen_params[i].name, '.') != NULL) == path) gen_apply(d, i, v[i], 1);
}

static int gen_dim_same(const signed char *a, unit_dim b)
{
    return a[0] == b.m && a[1] == b.kg && a[2] == b.s; /* angles are dimensionless */
}

/* NAME=VALUE with a unit (opt: the option, for messages): the parameter
   and its SI value, or −1 with a message. */
static int gen_parse_set(const char *opt, const char *text, gen_set *out)
{
    const char *eq = strchr(text, '=');
    char name[128];
    if (!eq || eq == text || (size_t)(eq - text) >= sizeof name) {
        fprintf(stderr, "%s: %s expects NAME=VALUE, e.g. %s %s=...\n", gen_program, opt, opt,
                GEN_NPARAMS ? gen_params[0].name : "c0");
        return -1;
    }
    memcpy(name, text, (size_t)(eq - text));
    name[eq - text] = '\0';
    int i = gen_find_param(name);
    if (i < 0) {
        fprintf(stderr,
                "%s: %s %s: not a parameter of this solver (see --help); to change "
                "another value, rebuild: whirl build MODEL --set %s=...\n",
                gen_program, opt, name, name);
        return -1;
    }
    if (gen_params[i].refused) {
        fprintf(stderr, "%s: %s %s: %s; rebuild: whirl build MODEL --set %s\n", gen_program,
                opt, name, gen_params[i].refused, text);
        return -1;
    }
    unit_dim dim;
    double v;
    if (!units_quantity(eq + 1, &v, &dim)) {
        fprintf(stderr, "%s: %s %s: cannot read '%s' (a number with a unit, e.g. 0.08mm)\n",
                gen_program, opt, name, eq + 1);
        return -1;
    }
    if (!gen_dim_same(gen_params[i].dim, dim)) {
        char want[64], got[64];
        unit_dim w = {gen_params[i].dim[0], gen_params[i].dim[1], gen_params[i].dim[2],
                      gen_params[i].dim[3]};
        dim_format(w, want, sizeof want);
        if (dim_is_none(dim))
            fprintf(stderr, "%s: %s %s: '%s' is a plain number, but %s is %s (give its unit)\n",
                    gen_program, opt, name, eq + 1, name, want);
        else
            fprintf(stderr, "%s: %s %s: '%s' is %s, but %s is %s\n", gen_program, opt, name,
                    eq + 1, dim_format(dim, got, sizeof got), name, want);
        return -1;
    }
    out->param = i;
    out->value = v;
    return 0;
}

/* --- transient --------------------------------------------------------------------- */

static void gen_fill_row(const gen_analysis *a, gen_run *r, double t, double *row)
{
    row[0] = t;
    int c = 1;
    for (int p = 0; p < a->nprobes; p++) {
        a->probe(&r->d, p, r->qs, r->vs, r->out, row + c);
        c += a->probe_ncols[p];
    }
}

typedef struct gen_opts {
    const char *out;
    double duration, step; /* 0: the model's */
    gen_set sets[64];
    int nsets;
    int threads, quiet;
    int sweep_param;
    double sweep_from, sweep_to, sweep_step, sweep_factor;
    char sweep_unit[32], sweep_col[200];
    int only_index;       /* --analysis N: the model's N-th analysis (0-based), or −1 */
    const char *only_kind; /* --analysis KIND, or NULL */
    int argc;
    char **argv;
} gen_opts;

static void gen_meta(run_meta *m, const gen_opts *o, const gen_analysis *a, run_clock start)
{
    run_meta_init(m, a->name, o->argc, o->argv);
    run_meta_started(m, start);
    m->model_path = GEN_MODEL_PATH;
    m->model_hash = GEN_MODEL_HASH;
    m->solver = "newmark";
    if (GEN_BUILD_SETS[0]) run_meta_text(m, "built_with", GEN_BUILD_SETS);
}

static void gen_describe(run_meta *m, const gen_analysis *a)
{
    run_meta_number(m, "beta", a->beta, "1");
    run_meta_number(m, "gamma", a->gamma, "1");
    if (a->kind == GEN_TRANSIENT) run_meta_number(m, "every", a->every > 0 ? a->every : 1, "1");
}

typedef struct gen_tr_sum {
    long steps, newton, factorisations;
    int max_it;
    double wall, t_end;
} gen_tr_sum;

static void gen_transient_json(const char *dir, const gen_opts *o, const gen_analysis *a,
                               double duration, double step, run_clock start,
                               const rstat_cols *w, const gen_tr_sum *s, const char *failure)
{
    char *path = path_join(dir, "transient.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    run_meta m;
    gen_meta(&m, o, a, start);
    run_meta_number(&m, "step", step, "s");
    run_meta_number(&m, "duration", duration, "s");
    gen_describe(&m, a);
    jw j;
    jw_init(&j, f.f);
    jw_object(&j, NULL);
    run_meta_write(&j, &m);
    jw_string(&j, "status", failure ? "failed" : "completed");
    if (failure) jw_string(&j, "error", failure);
    jw_number(&j, "t_end_s", s->t_end);
    rstat_solver_write(&j, s->steps, 0, s->newton, s->max_it, s->factorisations,
                       s->wall > 0 ? s->steps / s->wall : 0);
    rstat_cols_write(&j, w, a->cols);
    jw_end(&j);
    jw_finish(&j);
    outfile_close(&f, 1);
    free(path);
}

static double gen_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Integrate and write rows (runtime/transient.c's integrate). */
static int gen_transient_loop(const gen_analysis *a, gen_run *r, double T, double h,
                              tab_writer *csv, npy_stream *npy, rstat_cols *w, char *err,
                              size_t errsize)
{
    int every = a->every > 0 ? a->every : 1, rc = 0;
    double dt_out = h * every, row[GEN_MAXCOLS];
    double rows = floor(T / dt_out + 1e-9) + 1;
    long nout = (long)rows - 1, step = 0;
    gen_sample(r, 0.0);
    gen_fill_row(a, r, 0.0, row);
    if (tab_row(csv, row) || npy_stream_rows(npy, row, 1)) rc = -2;
    if (!rc) rstat_cols_row(w, row);
    for (long k = 1; rc == 0 && k <= nout;) {
        if ((rc = nmk_step(&gen_sys, &r->s, err, errsize))) break;
        if (++step % every != 0) continue;
        double tk = r->s.t;
        gen_sample(r, tk);
        gen_fill_row(a, r, tk, row);
        if (tab_row(csv, row) || npy_stream_rows(npy, row, 1)) rc = -2;
        else rstat_cols_row(w, row);
        k++;
    }
    if (rc == -2) snprintf(err, errsize, "cannot keep the results");
    return rc ? -1 : 0;
}

static int gen_transient(const gen_analysis *a, const gen_opts *o, const char *dir)
{
    run_clock start = run_clock_now();
    char err[512] = "";
    double T = o->duration > 0 ? o->duration : a->duration, h = o->step > 0 ? o->step : a->step;
    if (make_dirs(dir) != 0) {
        fprintf(stderr, "%s: cannot create the results folder %s\n", gen_program, dir);
        return -1;
    }
    rstat_cols stats, *w = &stats;
    gen_run *r = calloc(1, sizeof *r);
    if (rstat_cols_init(w, a->ncols) || !r) {
        rstat_cols_free(w), free(r);
        fprintf(stderr, "%s: out of memory\n", gen_program);
        return -1;
    }
    gen_model(&r->d, o->sets, o->nsets, -1, 0.0);
    char *cp = path_join(dir, "transient.csv"), *np = path_join(dir, "transient.npy");
    tab_writer *csv = cp ? tab_open(cp, a->ncols, a->cols, err, sizeof err) : NULL;
    npy_stream *npy = csv && np ? npy_stream_open(np, a->ncols, err, sizeof err) : NULL;
    free(cp), free(np);
    int rc = csv && npy ? 0 : -1, started = 0;
    gen_tr_sum sum = {0};
    if (rc == 0 && (rc = gen_start(r, a, h, err, sizeof err)) == 0) {
        started = 1;
        double t0 = gen_now();
        rc = gen_transient_loop(a, r, T, h, csv, npy, w, err, sizeof err);
        sum.wall = gen_now() - t0;
        sum.steps = r->s.stats.steps, sum.newton = r->s.stats.newton_iterations;
        sum.max_it = r->s.stats.max_iterations, sum.factorisations = r->s.stats.factorisations;
        sum.t_end = r->s.t;
    }
    char cerr[256];
    if (csv && tab_close(csv, 1, cerr, sizeof cerr) && rc == 0) rc = -1, snprintf(err, sizeof err, "%s", cerr);
    if (npy && npy_stream_close(npy, 1, cerr, sizeof cerr) && rc == 0) rc = -1, snprintf(err, sizeof err, "%s", cerr);
    gen_transient_json(dir, o, a, T, h, start, w, &sum, rc ? err : NULL);
    if (started) nmk_free(&r->s);
    if (rc)
        fprintf(stderr, "%s: %s: %s\n", gen_program, a->name, err);
    else if (!o->quiet)
        printf("%s: %ld steps in %.3g s (%.3g steps/s) -> %s\n", a->name, sum.steps, sum.wall,
               sum.wall > 0 ? sum.steps / sum.wall : 0.0, dir);
    rstat_cols_free(w), free(r);
    return rc;
}

/* --- sweeps ----------------------------------------------------------------------- */

typedef struct gen_point {
    double value;
    int ok, ready, cls_kind;
    double values[GEN_MAXMCOLS + 1];
    double *px, *py;
    char err[256];
} gen_point;

typedef struct gen_sweep {
    const gen_analysis *a;
    const gen_opts *o;
    int vary_param, npoints, nrev, ncols;
    double from, step, unit_factor;
    gen_point *pts;
    int *mine, nmine, next; /* the points of this rank, and the next to take */
    pthread_mutex_t lock;
    pthread_cond_t done;
} gen_sweep;

/* st_plan: the revolution period, samples a revolution and the step. */
static int gen_plan(const gen_analysis *a, const struct gen_data *d, double *T, int *per_rev,
                    double *h, char *err, size_t errsize)
{
    for (int r = 0; r < GEN_NROT; r++)
        if (gen_speed_of[r] < 0 && d->law[r].law != SPEED_LAW_CONSTANT) {
            snprintf(err, errsize, "%s measures a steady state: rotor '%s' must run at a constant speed",
                     a->name, gen_rotor_name[r]);
            return -1;
        }
    double w[GEN_NROT], al[GEN_NROT], th[GEN_NROT]; /* as the integration runs */
    gen_speeds((void *)d, 0.0, w, al, th);
    double W = fabs(w[a->rev_rotor]);
    if (!(W > 0)) {
        snprintf(err, errsize, "rotor '%s' does not turn, so it has no revolutions to count",
                 a->rev_rotor_name);
        return -1;
    }
    *T = 2 * M_PI / W;
    double spr = a->steps_per_rev > 0 ? a->steps_per_rev : ceil(*T / a->step - 1e-9);
    if (!(spr <= GEN_ST_MAX_PER_REV)) {
        snprintf(err, errsize, "a step of %g s gives %.3g steps a revolution of '%s' (at most %d): make it larger",
                 a->step, spr, a->rev_rotor_name, GEN_ST_MAX_PER_REV);
        return -1;
    }
    *per_rev = (int)spr;
    if (*per_rev < 8) *per_rev = 8;
    *h = *T / *per_rev;
    return 0;
}

static double gen_period_code(cls_result c)
{
    return c.kind == CLS_PERIODIC        ? c.period
           : c.kind == CLS_QUASIPERIODIC ? 0
           : c.kind == CLS_CHAOTIC       ? -1
                                         : -2;
}

/* The samples of a steady state (runtime/steady.c): station orbits, the
   largest forces. */
typedef struct gen_record {
    int n, per_rev;
    double T, dt;
    double *x[GEN_MAXPROBES], *y[GEN_MAXPROBES], fmax[GEN_MAXPROBES];
} gen_record;

static void gen_record_sample(gen_record *rec, const gen_analysis *a, gen_run *r, int i)
{
    double vals[GEN_OUT + 4];
    for (int p = 0; p < a->nprobes; p++) {
        if (a->probe_kind[p] == GEN_PROBE_STATION && !rec->x[p]) continue;
        a->probe(&r->d, p, r->qs, r->vs, r->out, vals);
        if (a->probe_kind[p] == GEN_PROBE_STATION) {
            rec->x[p][i] = vals[0];
            rec->y[p][i] = vals[1];
        } else {
            double f = a->probe_kind[p] == GEN_PROBE_ELEMENT ? fabs(vals[0]) : hypot(vals[0], vals[1]);
            if (isnan(f) || f > rec->fmax[p]) rec->fmax[p] = f;
        }
    }
}

static int gen_advance_to(gen_run *r, double t, char *err, size_t errsize)
{
    while (r->s.t < t - 1e-9 * (t > 0 ? t : 1))
        if (nmk_step(&gen_sys, &r->s, err, errsize)) return -1;
    return 0;
}

static int gen_measures(const gen_analysis *a, const gen_record *rec, gen_point *pt)
{
    int c = 0, first = 1, per_rev = rec->per_rev, nrev = rec->n / per_rev;
    double *xs = malloc((size_t)(nrev + 1) * sizeof *xs), *ys = malloc((size_t)(nrev + 1) * sizeof *ys);
    if (!xs || !ys) {
        free(xs), free(ys);
        snprintf(pt->err, sizeof pt->err, "out of memory for %d revolutions", nrev);
        return -1;
    }
    for (int m = 0; m < a->nmeasures; m++) {
        int p = a->measures[m].probe;
        double rms, pp;
        switch (a->measures[m].kind) {
        case GEN_RMS:
            orbit_rms_pp(rec->x[p], rec->y[p], rec->n, &rms, &pp);
            pt->values[c++] = rms;
            break;
        case GEN_PP:
            orbit_rms_pp(rec->x[p], rec->y[p], rec->n, &rms, &pp);
            pt->values[c++] = pp;
            break;
        case GEN_MAXFORCE: pt->values[c++] = rec->fmax[p]; break;
        case GEN_POINCARE: {
            for (int k = 0; k < nrev; k++)
                xs[k] = rec->x[p][(k + 1) * per_rev - 1], ys[k] = rec->y[p][(k + 1) * per_rev - 1];
            int maxp = nrev / 2 < 16 ? nrev / 2 : 16;
            cls_result r = cls_classify(xs, ys, nrev, maxp > 0 ? maxp : 1);
            pt->values[c] = gen_period_code(r);
            pt->values[c + 1] = r.measure;
            c += 2;
            if (first) {
                memcpy(pt->px, xs, (size_t)nrev * sizeof *xs);
                memcpy(pt->py, ys, (size_t)nrev * sizeof *ys);
                pt->cls_kind = r.kind;
                first = 0;
            }
            break;
        }
        }
    }
    free(xs), free(ys);
    return 0;
}

static void gen_sweep_point(gen_sweep *sw, int i)
{
    const gen_analysis *a = sw->a;
    gen_point *pt = &sw->pts[i];
    pt->value = sw->from + i * sw->step;
    gen_run *r = calloc(1, sizeof *r);
    gen_record rec;
    memset(&rec, 0, sizeof rec);
    if (!r) {
        snprintf(pt->err, sizeof pt->err, "out of memory");
        return;
    }
    gen_model(&r->d, sw->o->sets, sw->o->nsets, sw->vary_param, pt->value);
    double h;
    int ok = gen_validate(&r->d, pt->err, sizeof pt->err) == 0 &&
             gen_plan(a, &r->d, &rec.T, &rec.per_rev, &h, pt->err, sizeof pt->err) == 0;
    double nsamp = floor(a->keep_rev + 1e-9) * rec.per_rev;
    if (ok && nsamp > GEN_ST_MAX_SAMPLES) {
        snprintf(pt->err, sizeof pt->err,
                 "keeping %.0f revolutions at %d steps each is %.3g samples (at most %d): keep "
                 "fewer revolutions or take fewer steps a revolution",
                 floor(a->keep_rev + 1e-9), rec.per_rev, nsamp, GEN_ST_MAX_SAMPLES);
        ok = 0;
    }
    if (ok) {
        rec.dt = rec.T / rec.per_rev;
        rec.n = (int)nsamp;
        for (int p = 0; p < a->nprobes; p++) {
            int want = 0;
            for (int m = 0; m < a->nmeasures; m++) want |= a->measures[m].probe == p;
            if (a->probe_kind[p] != GEN_PROBE_STATION || !want) continue;
            rec.x[p] = malloc((size_t)(rec.n + 1) * sizeof *rec.x[p]);
            rec.y[p] = malloc((size_t)(rec.n + 1) * sizeof *rec.y[p]);
            if (!rec.x[p] || !rec.y[p]) ok = 0, snprintf(pt->err, sizeof pt->err, "out of memory");
        }
    }
    int started = 0;
    if (ok) ok = started = gen_start(r, a, h, pt->err, sizeof pt->err) == 0;
    if (ok) {
        double t0 = floor(a->settle_rev + 0.5) * rec.T;
        ok = gen_advance_to(r, t0, pt->err, sizeof pt->err) == 0;
        for (int k = 0; ok && k < rec.n; k++) {
            double t = t0 + (k + 1) * rec.dt;
            if (gen_advance_to(r, t, pt->err, sizeof pt->err)) ok = 0;
            else {
                gen_sample(r, t);
                gen_record_sample(&rec, a, r, k);
            }
        }
    }
    if (ok) ok = gen_measures(a, &rec, pt) == 0;
    pt->ok = ok;
    if (started) nmk_free(&r->s);
    for (int p = 0; p < GEN_MAXPROBES; p++) free(rec.x[p]), free(rec.y[p]);
    free(r);
}

static void *gen_worker(void *arg)
{
    gen_sweep *sw = arg;
    for (;;) {
        pthread_mutex_lock(&sw->lock);
        int k = sw->next < sw->nmine ? sw->next++ : -1;
        pthread_mutex_unlock(&sw->lock);
        if (k < 0) return NULL;
        int i = sw->mine[k];
        gen_sweep_point(sw, i);
        pthread_mutex_lock(&sw->lock);
        sw->pts[i].ready = 1;
        pthread_cond_broadcast(&sw->done);
        pthread_mutex_unlock(&sw->lock);
    }
}

static int gen_write_point(tab_writer *table, tab_writer *poinc, const gen_sweep *sw, int i,
                           int has_poincare)
{
    const gen_point *p = &sw->pts[i];
    double row[GEN_MAXMCOLS + 4];
    row[0] = i;
    row[1] = p->value;
    row[2] = p->value / sw->unit_factor;
    for (int c = 0; c < sw->ncols; c++) row[3 + c] = p->ok ? p->values[c] : NAN;
    int rc = 0;
    for (int k = 0; p->ok && has_poincare && k < sw->nrev && rc == 0; k++) {
        double pr[5] = {i, p->value, k, p->px[k], p->py[k]};
        rc = tab_row(poinc, pr);
    }
    return rc ? rc : tab_row(table, row);
}

typedef struct gen_sw_sum {
    int points, computed, failed, first_failed, threads, ranks;
    int classes[4];
    char first_error[256];
} gen_sw_sum;

static void gen_sweep_json(const char *dir, const gen_sweep *sw, run_clock start,
                           const gen_sw_sum *s, const char *failure)
{
    const gen_analysis *a = sw->a;
    char *path = path_join(dir, "sweep.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    run_meta m;
    gen_meta(&m, sw->o, a, start);
    run_meta_number(&m, "settle", floor(a->settle_rev + 0.5), "rev");
    run_meta_number(&m, "keep", floor(a->keep_rev + 1e-9), "rev");
    if (a->steps_per_rev)
        run_meta_number(&m, "steps_per_rev", a->steps_per_rev, "1");
    else
        run_meta_number(&m, "step", a->step, "s");
    gen_describe(&m, a);
    jw w;
    jw_init(&w, f.f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "status", failure ? "interrupted" : "completed");
    if (failure) jw_string(&w, "error", failure);
    jw_string(&w, "vary", gen_params[sw->vary_param].name);
    jw_number(&w, "from", sw->from);
    jw_number(&w, "to", sw->from + (sw->npoints - 1) * sw->step);
    jw_number(&w, "step", sw->step);
    jw_int(&w, "points", s->points);
    jw_int(&w, "computed", s->computed);
    jw_int(&w, "resumed", 0);
    jw_int(&w, "failed_points", s->failed);
    if (s->failed) {
        jw_int(&w, "first_failed_point", s->first_failed);
        jw_string(&w, "first_failure", s->first_error);
    }
    jw_int(&w, "threads", s->threads);
    if (s->ranks > 1) jw_int(&w, "mpi_ranks", s->ranks);
    jw_string(&w, "revolutions_of", a->rev_rotor_name);
    jw_object(&w, "motion");
    static const char *const k[] = {"periodic", "quasi-periodic", "chaotic", "undetermined"};
    for (int i = 0; i < 4; i++) jw_int(&w, k[i], s->classes[i]);
    jw_end(&w);
    jw_string(&w, "period_code",
              "poincare(P).period: n > 0 period-n, 0 quasi-periodic, -1 chaotic, -2 undetermined");
    jw_end(&w);
    jw_finish(&w);
    outfile_close(&f, 1);
    free(path);
}

static int gen_rank = 0, gen_ranks = 1;

/* Compute this rank's points on threads. */
static int gen_compute_points(gen_sweep *sw, int threads)
{
    pthread_mutex_init(&sw->lock, NULL);
    pthread_cond_init(&sw->done, NULL);
    if (threads > sw->nmine) threads = sw->nmine > 0 ? sw->nmine : 1;
    pthread_t th[256];
    int started = 0;
    for (int t = 0; t < threads && t < 256; t++)
        if (pthread_create(&th[t], NULL, gen_worker, sw) == 0) started++;
    if (started == 0) gen_worker(sw); /* no threads: do them here */
    for (int t = 0; t < started; t++) pthread_join(th[t], NULL);
    pthread_mutex_destroy(&sw->lock);
    pthread_cond_destroy(&sw->done);
    return started > 0 ? started : 1;
}

#ifdef WHIRL_MPI
/* Send or receive point i between its rank and rank 0. */
static void gen_mpi_point(gen_sweep *sw, int i, int owner)
{
    gen_point *p = &sw->pts[i];
    int nd = 3 + sw->ncols + 2 * sw->nrev;
    double *buf = malloc((size_t)nd * sizeof *buf);
    if (!buf) MPI_Abort(MPI_COMM_WORLD, 1);
    if (gen_rank == owner) {
        buf[0] = p->ok, buf[1] = p->cls_kind, buf[2] = p->value;
        memcpy(buf + 3, p->values, (size_t)sw->ncols * sizeof *buf);
        memcpy(buf + 3 + sw->ncols, p->px, (size_t)sw->nrev * sizeof *buf);
        memcpy(buf + 3 + sw->ncols + sw->nrev, p->py, (size_t)sw->nrev * sizeof *buf);
        MPI_Send(buf, nd, MPI_DOUBLE, 0, i, MPI_COMM_WORLD);
        MPI_Send(p->err, (int)sizeof p->err, MPI_CHAR, 0, i, MPI_COMM_WORLD);
    } else if (gen_rank == 0) {
        MPI_Recv(buf, nd, MPI_DOUBLE, owner, i, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Recv(p->err, (int)sizeof p->err, MPI_CHAR, owner, i, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        p->ok = (int)buf[0], p->cls_kind = (int)buf[1], p->value = buf[2];
        memcpy(p->values, buf + 3, (size_t)sw->ncols * sizeof *buf);
        memcpy(p->px, buf + 3 + sw->ncols, (size_t)sw->nrev * sizeof *buf);
        memcpy(p->py, buf + 3 + sw->ncols + sw->nrev, (size_t)sw->nrev * sizeof *buf);
    }
    free(buf);
}
#endif

static int gen_sweep_files(const gen_sweep *sw, const char *dir, gen_sw_sum *sum, char *err,
                           size_t errsize)
{
    const gen_analysis *a = sw->a;
    int has_poincare = 0;
    for (int m = 0; m < a->nmeasures; m++) has_poincare |= a->measures[m].kind == GEN_POINCARE;
    const char *pname = a->kind == GEN_BIFURCATION ? "bifurcation.csv" : "poincare.csv";
    char *tp = path_join(dir, "sweep.csv"), *pp = path_join(dir, pname);
    static const char *const pnames[] = {"point", "value", "rev", "x", "y"};
    const char *cols[GEN_MAXMCOLS + 4];
    for (int c = 0; c < sw->ncols + 3; c++) cols[c] = a->mcols[c];
    if (sw->vary_param != a->vary_param || sw->o->sweep_param >= 0) {
        cols[1] = gen_params[sw->vary_param].name;
        cols[2] = sw->o->sweep_col;
    }
    tab_writer *table = tp ? tab_open(tp, sw->ncols + 3, cols, err, errsize) : NULL;
    tab_writer *poinc = table && pp ? tab_open(pp, 5, pnames, err, errsize) : NULL;
    free(tp), free(pp);
    int rc = table && poinc ? 0 : -1;
    for (int i = 0; rc == 0 && i < sw->npoints; i++) {
        const gen_point *p = &sw->pts[i];
        if (gen_write_point(table, poinc, sw, i, has_poincare)) {
            snprintf(err, errsize, "cannot write the sweep results");
            rc = -1;
        }
        sum->computed++;
        if (!p->ok) {
            if (sum->failed++ == 0) {
                sum->first_failed = i;
                snprintf(sum->first_error, sizeof sum->first_error, "%s", p->err);
            }
        } else if (has_poincare)
            sum->classes[p->cls_kind]++;
    }
    char cerr[256];
    if (poinc && tab_close(poinc, rc == 0, cerr, sizeof cerr) && rc == 0) rc = -1, snprintf(err, errsize, "%s", cerr);
    if (table && tab_close(table, rc == 0, cerr, sizeof cerr) && rc == 0) rc = -1, snprintf(err, errsize, "%s", cerr);
    return rc;
}

static int gen_sweep_run(const gen_analysis *a, const gen_opts *o, const char *dir)
{
    run_clock start = run_clock_now();
    char err[512] = "";
    gen_sweep sw;
    memset(&sw, 0, sizeof sw);
    sw.a = a, sw.o = o, sw.ncols = a->nmcols;
    sw.nrev = (int)floor(a->keep_rev + 1e-9);
    sw.vary_param = a->vary_param, sw.from = a->vary_from, sw.step = a->vary_step;
    sw.npoints = a->vary_count, sw.unit_factor = a->vary_unit_factor;
    if (o->sweep_param >= 0) {
        sw.vary_param = o->sweep_param, sw.from = o->sweep_from, sw.step = o->sweep_step;
        sw.npoints = (int)floor((o->sweep_to - o->sweep_from) / o->sweep_step + 1e-9) + 1;
        sw.unit_factor = o->sweep_factor;
    }
#ifndef WHIRL_LAPACK
    fprintf(stderr, "%s: %s: every point factorises at its own speed and step, and this solver "
                    "has no LAPACK: build it with whirl build, or cc -DWHIRL_LAPACK ... -llapack\n",
            gen_program, a->name);
    return -1;
#endif
    if (gen_rank == 0 && make_dirs(dir) != 0) {
        fprintf(stderr, "%s: cannot create the results folder %s\n", gen_program, dir);
        return -1;
    }
    sw.pts = calloc((size_t)sw.npoints + 1, sizeof *sw.pts);
    sw.mine = calloc((size_t)sw.npoints + 1, sizeof *sw.mine);
    int ok = sw.pts && sw.mine;
    for (int i = 0; ok && i < sw.npoints; i++) {
        sw.pts[i].px = calloc((size_t)sw.nrev + 1, sizeof(double));
        sw.pts[i].py = calloc((size_t)sw.nrev + 1, sizeof(double));
        ok = sw.pts[i].px && sw.pts[i].py;
        sw.pts[i].value = sw.from + i * sw.step;
        if (i % gen_ranks == gen_rank) sw.mine[sw.nmine++] = i;
    }
    int rc = ok ? 0 : -1;
    gen_sw_sum sum;
    memset(&sum, 0, sizeof sum);
    sum.points = sw.npoints, sum.ranks = gen_ranks;
    double t0 = gen_now();
    if (rc == 0) sum.threads = gen_compute_points(&sw, o->threads);
#ifdef WHIRL_MPI
    for (int i = 0; rc == 0 && gen_ranks > 1 && i < sw.npoints; i++)
        if (i % gen_ranks != 0) gen_mpi_point(&sw, i, i % gen_ranks);
#endif
    if (gen_rank == 0) {
        if (rc == 0) rc = gen_sweep_files(&sw, dir, &sum, err, sizeof err);
        else snprintf(err, sizeof err, "out of memory for %d points", sw.npoints);
        gen_sweep_json(dir, &sw, start, &sum, rc ? err : NULL);
        if (rc)
            fprintf(stderr, "%s: %s: %s\n", gen_program, a->name, err);
        else if (!o->quiet)
            printf("%s: %d points (%d failed) in %.3g s on %d thread(s) x %d rank(s) -> %s\n",
                   a->name, sum.points, sum.failed, gen_now() - t0, sum.threads, gen_ranks, dir);
    }
    for (int i = 0; sw.pts && i < sw.npoints; i++) free(sw.pts[i].px), free(sw.pts[i].py);
    free(sw.pts), free(sw.mine);
    return rc;
}

/* --- the command line ------------------------------------------------------------ */

static void gen_help(void)
{
    printf("usage: %s [--analysis N] [--out DIR] [--set NAME=VALUE]... [--duration T] [--step H]\n"
           "       %*s [--sweep NAME=FROM:TO:STEP] [--threads N] [--quiet] [--write-system FILE]\n\n"
           "A solver generated by whirl %s from %s (model hash %s).\n"
           "It runs the model's analyses into DIR/<analysis>/ (default results/%s/), with the\n"
           "files and numbers of `whirl run`.\n\nAnalyses:\n",
           gen_program, (int)strlen(gen_program), "", WHIRL_VERSION, GEN_MODEL_PATH,
           GEN_MODEL_HASH, "<model>");
    for (int i = 0; i < GEN_NANALYSES; i++)
        printf("  %d  %-12s line %d\n", gen_analyses[i].index + 1, gen_analyses[i].name,
               gen_analyses[i].line);
    printf("\nParameters (--set NAME=VALUE, units accepted; --sweep NAME=FROM:TO:STEP):\n");
    for (int i = 0; i < GEN_NPARAMS; i++) {
        const gen_param *p = &gen_params[i];
        if (p->refused) continue;
        printf("  %-24s default %.10g %s (SI)%s\n", p->name, p->value, p->unit,
               p->nmaps == 0 ? "  [no effect on the declared analyses]" : "");
    }
    int header = 0;
    for (int i = 0; i < GEN_NPARAMS; i++) {
        if (!gen_params[i].refused) continue;
        if (!header) printf("\nFixed in this build (rebuild with whirl build --set NAME=VALUE):\n");
        header = 1;
        printf("  %-24s %s\n", gen_params[i].name, gen_params[i].refused);
    }
#ifdef WHIRL_LAPACK
    printf("\nBuilt with LAPACK: overrides that change the linear part and sweeps refactorise.\n");
#else
    printf("\nBuilt without LAPACK: it runs the declared transients at their own settings;\n"
           "changing the step, a speed, a stiffness or sweeping needs a build with\n"
           "-DWHIRL_LAPACK ... -llapack (whirl build does this).\n");
#endif
}

static int gen_number(const char *opt, const char *text, double *v, int want_time)
{
    unit_dim d;
    if (!units_quantity(text, v, &d) || !(*v > 0) || (want_time && !dim_is_none(d) && !(d.s == 1 && d.m == 0 && d.kg == 0))) {
        fprintf(stderr, "%s: %s: cannot read '%s' (a positive time, e.g. 0.5s)\n", gen_program,
                opt, text);
        return -1;
    }
    return 0;
}

static int gen_parse_sweep(const char *text, gen_opts *o)
{
    char buf[512];
    if (strlen(text) >= sizeof buf) {
        fprintf(stderr, "%s: --sweep: the argument is too long\n", gen_program);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", text);
    char *eq = strchr(buf, '='), *c1 = eq ? strchr(eq + 1, ':') : NULL,
         *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c2) {
        fprintf(stderr, "%s: --sweep expects NAME=FROM:TO:STEP, e.g. --sweep %s=1:2:0.1\n",
                gen_program, GEN_NPARAMS ? gen_params[0].name : "c0");
        return -1;
    }
    *c1 = *c2 = '\0';
    gen_set s[3];
    char part[600];
    const char *vals[3] = {eq + 1, c1 + 1, c2 + 1};
    *eq = '\0';
    for (int k = 0; k < 3; k++) {
        snprintf(part, sizeof part, "%s=%s", buf, vals[k]);
        if (gen_parse_set("--sweep", part, &s[k])) return -1;
    }
    double n = s[2].value > 0 ? floor((s[1].value - s[0].value) / s[2].value + 1e-9) + 1 : -1;
    if (!(s[2].value > 0) || !(s[1].value >= s[0].value) || !(n <= GEN_MAX_SWEEP_POINTS)) {
        fprintf(stderr, "%s: --sweep %s: needs FROM <= TO, a positive STEP and at most %d points\n",
                gen_program, text, GEN_MAX_SWEEP_POINTS);
        return -1;
    }
    o->sweep_param = s[0].param;
    o->sweep_from = s[0].value, o->sweep_to = s[1].value, o->sweep_step = s[2].value;
    /* the unit FROM was written in, for the table's third column */
    const char *u = vals[0];
    strtod(u, (char **)&u);
    while (*u == ' ') u++;
    unit_dim d;
    char one[64];
    snprintf(one, sizeof one, "1 %s", u);
    o->sweep_factor = 1;
    snprintf(o->sweep_unit, sizeof o->sweep_unit, "%s", *u ? u : "SI");
    if (*u && !units_quantity(one, &o->sweep_factor, &d)) o->sweep_factor = 1;
    snprintf(o->sweep_col, sizeof o->sweep_col, "%s [%s]", gen_params[s[0].param].name, o->sweep_unit);
    return 0;
}

static int gen_parse(int argc, char **argv, gen_opts *o, const char **system_file)
{
    memset(o, 0, sizeof *o);
    o->sweep_param = -1, o->only_index = -1, o->argc = argc, o->argv = argv;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            if (gen_rank == 0) gen_help();
            return 1;
        }
        if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            o->quiet = 1;
            continue;
        }
        if (!v) {
            fprintf(stderr, "%s: unknown option or missing value: %s (see --help)\n", gen_program, a);
            return -1;
        }
        i++;
        if (!strcmp(a, "--out")) o->out = v;
        else if (!strcmp(a, "--write-system")) *system_file = v;
        else if (!strcmp(a, "--duration")) { if (gen_number(a, v, &o->duration, 1)) return -1; }
        else if (!strcmp(a, "--step")) { if (gen_number(a, v, &o->step, 1)) return -1; }
        else if (!strcmp(a, "--threads")) {
            o->threads = atoi(v);
            if (o->threads < 1 || o->threads > 256) {
                fprintf(stderr, "%s: --threads: expected 1 to 256, got '%s'\n", gen_program, v);
                return -1;
            }
        } else if (!strcmp(a, "--analysis")) {
            int found = 0, num = atoi(v);
            for (int k = 0; k < GEN_NANALYSES; k++)
                found |= !strcmp(gen_analyses[k].name, v) || gen_analyses[k].index + 1 == num;
            if (!found) {
                fprintf(stderr, "%s: --analysis %s: not one of this solver's analyses (see --help)\n", gen_program, v);
                return -1;
            }
            if (num > 0) o->only_index = num - 1;
            else o->only_kind = v;
        } else if (!strcmp(a, "--set")) {
            if (o->nsets >= 64) {
                fprintf(stderr, "%s: too many --set options (at most 64)\n", gen_program);
                return -1;
            }
            if (gen_parse_set("--set", v, &o->sets[o->nsets++])) return -1;
        } else if (!strcmp(a, "--sweep")) {
            if (gen_parse_sweep(v, o)) return -1;
        } else {
            fprintf(stderr, "%s: unknown option %s (see --help)\n", gen_program, a);
            return -1;
        }
    }
    if (o->threads == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        o->threads = n > 0 ? (int)n : 1;
    }
    return 0;
}

/* The system at the first transient's settings, for bench/hand/ (a text
   file: docs/codegen.md). */
static int gen_write_system(const char *path, const gen_opts *o)
{
    int plain = GEN_NFORCE == 0;
    for (int r = 0; r < GEN_NROT; r++) plain = plain && gen_base.law[r].law == SPEED_LAW_CONSTANT;
    for (int e = 0; e < GEN_NEL; e++)
        plain = plain && gen_el_kind[e] == LAW_RUB && gen_base.P[e][RUB_LAW] == RUB_LINEAR &&
                !(gen_base.P[e][RUB_SECTOR_SPAN] > 0);
    if (!plain) {
        fprintf(stderr, "%s: --write-system: the format holds constant speeds, linear full-ring "
                        "rubs and no harmonic forces; this model has more\n", gen_program);
        return -1;
    }
    struct gen_data *d = calloc(1, sizeof *d);
    FILE *f = fopen(path, "w");
    if (!d || !f) {
        fprintf(stderr, "%s: cannot write %s: %s\n", gen_program, path, strerror(errno));
        free(d);
        if (f) fclose(f);
        return -1;
    }
    gen_model(d, o->sets, o->nsets, -1, 0.0);
    const gen_analysis *a = NULL;
    for (int i = 0; i < GEN_NANALYSES && !a; i++)
        if (gen_analyses[i].kind == GEN_TRANSIENT) a = &gen_analyses[i];
    double w[GEN_NROT], al[GEN_NROT], th[GEN_NROT];
    gen_speeds(d, 0.0, w, al, th);
    fprintf(f, "whirl-system 1\nn %d k %d ld %d nrot %d\nspeeds", GEN_N, GEN_K, GEN_LD, GEN_NROT);
    for (int r = 0; r < GEN_NROT; r++) fprintf(f, " %.17g", w[r]);
    fprintf(f, "\nstep %.17g beta %.17g gamma %.17g duration %.17g\n", a ? (o->step > 0 ? o->step : a->step) : 1e-5,
            a ? a->beta : 0.25, a ? a->gamma : 0.5, a ? (o->duration > 0 ? o->duration : a->duration) : 0.1);
    const double *mats[3] = {d->M, d->C, d->K};
    const char *names[3] = {"M", "C", "K"};
    for (int m = 0; m < 3 + GEN_NROT; m++) {
        const double *x = m < 3 ? mats[m] : d->G[m - 3];
        fprintf(f, "%s", m < 3 ? names[m] : "G");
        for (int i = 0; i < GEN_LD * GEN_N; i++) fprintf(f, "%s%.17g", i % 8 ? " " : "\n", x[i]);
        fprintf(f, "\n");
    }
    fprintf(f, "gravity");
    for (int i = 0; i < GEN_N; i++) fprintf(f, " %.17g", GEN_HAS_LOAD ? d->load[i] : 0.0);
    fprintf(f, "\nunbalance %d\n", GEN_NUB);
    for (int i = 0; i < GEN_NUB; i++)
        fprintf(f, "%d %d %d %.17g %.17g\n", d->ub[i].dx, d->ub[i].dy, d->ub[i].rotor, d->ub[i].me,
                d->ub[i].phase);
    gen_write_elements(f, d);
    double q0[GEN_N + 1], work[GEN_LD * GEN_N + 1];
    int ipiv[GEN_N + 1];
    if (gen_static_start(d, q0, work, ipiv) != 0) memset(q0, 0, sizeof q0);
    fprintf(f, "q0");
    for (int i = 0; i < GEN_N; i++) fprintf(f, " %.17g", q0[i]);
    fprintf(f, "\nend\n");
    free(d);
    return fclose(f) == 0 ? 0 : -1;
}

/* Would analysis a run under these options? */
static int gen_selected(const gen_analysis *a, const gen_opts *o)
{
    if (o->only_index >= 0) return a->index == o->only_index;
    if (o->only_kind) return strcmp(a->name, o->only_kind) == 0;
    return o->sweep_param < 0 || a->kind != GEN_TRANSIENT; /* --sweep: the sweeps */
}

static int gen_main(int argc, char **argv)
{
    gen_opts o;
    const char *system_file = NULL;
    int rc = gen_parse(argc, argv, &o, &system_file);
    if (rc) return rc > 0 ? 0 : 2; /* --help, or a usage error */
    struct gen_data *d = malloc(sizeof *d);
    char err[256];
    if (!d) return 1;
    gen_model(d, o.sets, o.nsets, -1, 0.0);
    rc = gen_validate(d, err, sizeof err);
    free(d);
    if (rc) {
        fprintf(stderr, "%s: --set: %s (the model's checker would refuse it)\n", gen_program, err);
        return 2;
    }
    if (system_file) return gen_write_system(system_file, &o) ? 1 : 0;
    int found = 0;
    for (int i = 0; i < GEN_NANALYSES; i++)
        if (gen_selected(&gen_analyses[i], &o) && (o.sweep_param < 0 || gen_analyses[i].kind != GEN_TRANSIENT))
            found = 1;
    if (!found && o.sweep_param >= 0) {
        fprintf(stderr, "%s: --sweep needs a sweep or bifurcation analysis in the model "
                        "(it says what to measure, how long to settle and keep)\n", gen_program);
        return 2;
    }
    char stem[256], base[300];
    if (run_model_stem(GEN_MODEL_PATH, stem, sizeof stem) != 0) snprintf(stem, sizeof stem, "model");
    snprintf(base, sizeof base, "results/%s", stem);
    for (int i = 0; rc == 0 && i < GEN_NANALYSES; i++) {
        const gen_analysis *a = &gen_analyses[i];
        if (!gen_selected(a, &o) || (o.sweep_param >= 0 && a->kind == GEN_TRANSIENT)) continue;
        char *dir = path_join(o.out ? o.out : base, a->dir);
        if (!dir) rc = 1;
        else if (a->kind == GEN_TRANSIENT) {
            if (gen_rank == 0 && gen_transient(a, &o, dir)) rc = 1;
        } else if (gen_sweep_run(a, &o, dir))
            rc = 1;
        free(dir);
    }
    return rc;
}

int main(int argc, char **argv)
{
    gen_program = argc > 0 && argv[0] ? argv[0] : "solver";
#ifdef WHIRL_MPI
    int provided;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &gen_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &gen_ranks);
#endif
    int rc = gen_main(argc, argv);
#ifdef WHIRL_MPI
    MPI_Finalize();
#endif
    return rc;
}
