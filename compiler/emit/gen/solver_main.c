/*
 * solver_main.c — the model-independent half of a generated solver's
 * runtime (solver_main.h): the command line, the parameters set at run
 * time (--set, --sweep), --write-system, the memory check, and running the
 * model's analyses with the shared drivers (runtime/drive/).  It reads the
 * model through its gen_desc, which the emitted half (solver_rt.c) fills,
 * so it is compiled once, into the solver core library; a standalone
 * solver pastes it.  It runs once per run or sweep point.
 */
#include "compiler/emit/gen/solver_main.h"

#include "runtime/base/dim.h"
#include "runtime/base/hash.h"
#include "runtime/base/units.h"
#include "runtime/drive/layout.h"
#include "runtime/drive/memlimit.h"
#include "runtime/drive/transient.h"
#include "runtime/io/outfile.h"
#include "runtime/laws/excite.h"
#include "runtime/laws/kinds.h"
#include "runtime/laws/rub.h"
#include "runtime/laws/speed_law.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Exit status of a sweep that ran every point, some of which failed (as
   whirl run's; docs/results.md). */
enum { GEN_EXIT_POINTS_FAILED = 4 };

static const char *gen_program = "solver"; /* argv[0], for messages */

typedef struct gen_set {
    int param;
    double value;
} gen_set;

static int gen_find_param(const gen_desc *m, const char *name)
{
    for (int i = 0; i < m->nparams; i++)
        if (strcmp(m->params[i].name, name) == 0) return i;
    return -1;
}

/* Apply one kind of map of parameter i = value (SI) to d: the moves by
   slope·(value − p₀) (exact = 0), or the values that are the parameter. */
static void gen_apply(const gen_desc *m, void *d, int i, double value, int exact)
{
    const gen_param *p = &m->params[i];
    for (int k = p->first_map; k < p->first_map + p->nmaps; k++) {
        if (m->maps[k].exact != exact) continue;
        double *x = (double *)((char *)d + m->maps[k].off);
        if (exact)
            *x = value;
        else
            *x += m->maps[k].slope * (value - p->value);
    }
}

/* The model with the --set values (the last of a name wins) and, if
   vary ≥ 0, parameter vary = value on top (a sweep's point replaces a
   --set of the same parameter).  As in the interpreter, a field set by
   its path (NAME.field) wins over the params its expression uses: moves
   first, then the params set exactly, then the paths. */
static int gen_model(const gen_desc *m, void *d, const gen_set *sets, int nsets, int vary,
                     double value)
{
    double *v = calloc((size_t)m->nparams + 1, sizeof *v);
    int *set = calloc((size_t)m->nparams + 1, sizeof *set);
    if (!v || !set) return free(v), free(set), -1;
    for (int i = 0; i < nsets; i++) v[sets[i].param] = sets[i].value, set[sets[i].param] = 1;
    if (vary >= 0) v[vary] = value, set[vary] = 1;
    memcpy(d, m->base, m->data_size);
    for (int i = 0; i < m->nparams; i++)
        if (set[i]) gen_apply(m, d, i, v[i], 0);
    for (int path = 0; path < 2; path++)
        for (int i = 0; i < m->nparams; i++)
            if (set[i] && (strchr(m->params[i].name, '.') != NULL) == path)
                gen_apply(m, d, i, v[i], 1);
    free(v), free(set);
    return 0;
}

static int gen_dim_same(const signed char *a, unit_dim b)
{
    return a[0] == b.m && a[1] == b.kg && a[2] == b.s; /* angles are dimensionless */
}

/* NAME=VALUE with a unit (opt: the option, for messages): the parameter
   and its SI value, or −1 with a message. */
static int gen_parse_set(const gen_desc *m, const char *opt, const char *text, gen_set *out)
{
    const char *eq = strchr(text, '=');
    char name[128];
    if (!eq || eq == text || (size_t)(eq - text) >= sizeof name) {
        fprintf(stderr, "%s: %s expects NAME=VALUE, e.g. %s %s=...\n", gen_program, opt, opt,
                m->nparams ? m->params[0].name : "c0");
        return -1;
    }
    memcpy(name, text, (size_t)(eq - text));
    name[eq - text] = '\0';
    int i = gen_find_param(m, name);
    if (i < 0) {
        fprintf(stderr,
                "%s: %s %s: not a parameter of this solver (see --help); to change "
                "another value, rebuild: whirl build MODEL --set %s=...\n",
                gen_program, opt, name, name);
        return -1;
    }
    if (m->params[i].refused) {
        fprintf(stderr, "%s: %s %s: %s; rebuild: whirl build MODEL --set %s\n", gen_program, opt,
                name, m->params[i].refused, text);
        return -1;
    }
    unit_dim dim;
    double v;
    if (!units_quantity(eq + 1, &v, &dim)) {
        fprintf(stderr, "%s: %s %s: cannot read '%s' (a number with a unit, e.g. 0.08mm)\n",
                gen_program, opt, name, eq + 1);
        return -1;
    }
    if (!gen_dim_same(m->params[i].dim, dim)) {
        char want[64], got[64];
        unit_dim w = {m->params[i].dim[0], m->params[i].dim[1], m->params[i].dim[2],
                      m->params[i].dim[3]};
        dim_format(w, want, sizeof want);
        if (dim_is_none(dim))
            fprintf(stderr, "%s: %s %s: '%s' is a plain number, but %s is %s (give its unit)\n",
                    gen_program, opt, name, eq + 1, name, want);
        else
            fprintf(stderr, "%s: %s %s: '%s' is %s, but %s is %s\n", gen_program, opt, name, eq + 1,
                    dim_format(dim, got, sizeof got), name, want);
        return -1;
    }
    out->param = i;
    out->value = v;
    return 0;
}

/* --- the command line ------------------------------------------------------------ */

typedef struct gen_opts {
    const char *out;
    double duration, step; /* 0: the model's */
    double max_memory;     /* --max-memory, bytes; 0: the default (runtime/drive/memlimit.h) */
    double max_output;     /* --max-output (bytes; 0: the default) */
    gen_set sets[64];
    int nsets;
    int threads, quiet, resume;
    int sweep_param;
    double sweep_from, sweep_to, sweep_step, sweep_factor;
    char sweep_unit[32];
    int only_index;        /* --analysis N: the model's N-th analysis (0-based), or −1 */
    const char *only_kind; /* --analysis KIND, or NULL */
    int argc;
    char **argv;
    const gen_desc *m; /* the model */
} gen_opts;

static void gen_help(const gen_desc *m)
{
    printf("usage: %s [--analysis N] [--out DIR] [--set NAME=VALUE]... [--duration T] [--step H]\n"
           "       %*s [--sweep NAME=FROM:TO:STEP] [--threads N] [--resume] [--quiet]\n"
           "       %*s [--max-memory SIZE] [--max-output SIZE] [--write-system FILE]\n\n"
           "A solver generated by whirl %s from %s (model hash %s).\n"
           "It runs the model's analyses into DIR/<analysis>/ (default results/%s/), with the\n"
           "files and numbers of `whirl run`; --resume continues an interrupted sweep.\n"
           "Their memory is estimated first and refused above SIZE (e.g. 200MB; default:\n"
           "half the physical memory); a run that would write more than the --max-output SIZE\n"
           "of tables (default 4G; 'none': no limit) is refused with its estimate.\n\n"
           "Analyses:\n",
           gen_program, (int)strlen(gen_program), "", (int)strlen(gen_program), "", m->version,
           m->model_path, m->model_hash, "<model>");
    for (int i = 0; i < m->nanalyses; i++)
        printf("  %d  %-12s line %d\n", m->analyses[i].index + 1, m->analyses[i].a.name,
               m->analyses[i].a.line);
    printf("\nParameters (--set NAME=VALUE, units accepted; --sweep NAME=FROM:TO:STEP):\n");
    for (int i = 0; i < m->nparams; i++) {
        const gen_param *p = &m->params[i];
        if (p->refused) continue;
        printf("  %-24s default %.10g %s (SI)%s\n", p->name, p->value, p->unit,
               p->nmaps == 0 ? "  [no effect on the declared analyses]" : "");
    }
    int header = 0;
    for (int i = 0; i < m->nparams; i++) {
        if (!m->params[i].refused) continue;
        if (!header) printf("\nFixed in this build (rebuild with whirl build --set NAME=VALUE):\n");
        header = 1;
        printf("  %-24s %s\n", m->params[i].name, m->params[i].refused);
    }
    if (m->lapack) /* the model's part says: this file is the solver core's, compiled once */
        printf("\nBuilt with LAPACK: overrides that change the linear part and sweeps "
               "refactorise.\n");
    else
        printf("\nBuilt without LAPACK: it runs the declared transients at their own settings;\n"
               "changing the step, a speed, a stiffness or sweeping needs a build with\n"
               "-DWHIRL_LAPACK (whirl build does this).\n");
}

static int gen_number(const char *opt, const char *text, double *v, int want_time)
{
    unit_dim d;
    if (!units_quantity(text, v, &d) || !(*v > 0) ||
        (want_time && !dim_is_none(d) && !(d.s == 1 && d.m == 0 && d.kg == 0))) {
        fprintf(stderr, "%s: %s: cannot read '%s' (a positive time, e.g. 0.5s)\n", gen_program, opt,
                text);
        return -1;
    }
    return 0;
}

static int gen_parse_sweep(const char *text, gen_opts *o)
{
    const gen_desc *m = o->m;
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
                gen_program, m->nparams ? m->params[0].name : "c0");
        return -1;
    }
    *c1 = *c2 = '\0';
    gen_set s[3];
    char part[600];
    const char *vals[3] = {eq + 1, c1 + 1, c2 + 1};
    *eq = '\0';
    for (int k = 0; k < 3; k++) {
        snprintf(part, sizeof part, "%s=%s", buf, vals[k]);
        if (gen_parse_set(m, "--sweep", part, &s[k])) return -1;
    }
    double n = s[2].value > 0 ? floor((s[1].value - s[0].value) / s[2].value + 1e-9) + 1 : -1;
    if (!(s[2].value > 0) || !(s[1].value >= s[0].value) || !(n <= m->max_sweep_points)) {
        fprintf(stderr, "%s: --sweep %s: needs FROM <= TO, a positive STEP and at most %d points\n",
                gen_program, text, m->max_sweep_points);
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
    snprintf(o->sweep_unit, sizeof o->sweep_unit, "%s", u);
    if (*u && !units_quantity(one, &o->sweep_factor, &d)) o->sweep_factor = 1;
    return 0;
}

/* One option with its value (i: at the option; moved past the value). */
static int gen_option(int argc, char **argv, int *i, gen_opts *o, const char **system_file)
{
    const gen_desc *m = o->m;
    const char *a = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    if (!v) {
        fprintf(stderr, "%s: unknown option or missing value: %s (see --help)\n", gen_program, a);
        return -1;
    }
    (*i)++;
    if (!strcmp(a, "--out"))
        o->out = v;
    else if (!strcmp(a, "--write-system"))
        *system_file = v;
    else if (!strcmp(a, "--duration"))
        return gen_number(a, v, &o->duration, 1);
    else if (!strcmp(a, "--step"))
        return gen_number(a, v, &o->step, 1);
    else if (!strcmp(a, "--max-memory")) {
        if (dv_mem_parse(v, &o->max_memory)) {
            fprintf(stderr, "%s: --max-memory expects a size, e.g. 200MB or 2GiB (got '%s')\n",
                    gen_program, v);
            return -1;
        }
    } else if (!strcmp(a, "--max-output")) {
        if (dv_parse_size(v, &o->max_output) == 0) return 0;
        fprintf(stderr, "%s: --max-output expects a size, e.g. 20G, 500MB or none\n", gen_program);
        return -1;
    } else if (!strcmp(a, "--threads")) {
        o->threads = atoi(v);
        if (o->threads < 1 || o->threads > 256) {
            fprintf(stderr, "%s: --threads: expected 1 to 256, got '%s'\n", gen_program, v);
            return -1;
        }
    } else if (!strcmp(a, "--analysis")) {
        int found = 0, num = atoi(v);
        for (int k = 0; k < m->nanalyses; k++)
            found |= !strcmp(m->analyses[k].a.name, v) || m->analyses[k].index + 1 == num;
        if (!found) {
            fprintf(stderr, "%s: --analysis %s: not one of this solver's analyses (see --help)\n",
                    gen_program, v);
            return -1;
        }
        if (num > 0)
            o->only_index = num - 1;
        else
            o->only_kind = v;
    } else if (!strcmp(a, "--set")) {
        if (o->nsets >= 64) {
            fprintf(stderr, "%s: too many --set options (at most 64)\n", gen_program);
            return -1;
        }
        return gen_parse_set(m, "--set", v, &o->sets[o->nsets++]);
    } else if (!strcmp(a, "--sweep")) {
        return gen_parse_sweep(v, o);
    } else {
        fprintf(stderr, "%s: unknown option %s (see --help)\n", gen_program, a);
        return -1;
    }
    return 0;
}

/* 0, 1 after --help, or −1 on a usage error (said). */
static int gen_parse(const gen_desc *m, int argc, char **argv, gen_opts *o,
                     const char **system_file)
{
    memset(o, 0, sizeof *o);
    o->m = m;
    o->sweep_param = -1, o->only_index = -1, o->argc = argc, o->argv = argv;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            if (m->rank == 0) gen_help(m);
            return 1;
        }
        if (!strcmp(a, "--quiet") || !strcmp(a, "-q"))
            o->quiet = 1;
        else if (!strcmp(a, "--resume"))
            o->resume = 1;
        else if (gen_option(argc, argv, &i, o, system_file))
            return -1;
    }
    return 0;
}

/* --- running the analyses -------------------------------------------------------------- */

/* The analysis as run: with --duration, --step (transients) and --sweep. */
static dv_analysis gen_settings(const gen_analysis *g, const gen_opts *o)
{
    const gen_desc *m = o->m;
    dv_analysis a = g->a;
    if (a.kind == DV_TRANSIENT) {
        if (o->duration > 0) a.duration = o->duration;
        if (o->step > 0) a.step = o->step;
    } else if (o->sweep_param >= 0) {
        a.vary = m->params[o->sweep_param].name;
        a.vary_unit = o->sweep_unit;
        const char *si = m->params[o->sweep_param].unit; /* dim_format's */
        a.vary_si_unit = strcmp(si, "a plain number") ? si : "-";
        a.vary_from = o->sweep_from, a.vary_to = o->sweep_to, a.vary_step = o->sweep_step;
        a.vary_values = NULL;
        a.vary_count = (int)floor((o->sweep_to - o->sweep_from) / o->sweep_step + 1e-9) + 1;
        a.vary_unit_factor = o->sweep_factor;
    }
    return a;
}

/* The run's key (runtime/drive/layout.h): the emit-time fingerprint, and
   what this run sets on top of it. */
static void gen_key(const gen_analysis *g, const gen_opts *o, char key[24])
{
    unsigned long long h = hash_fnv1a(HASH_FNV_OFFSET, g->key, strlen(g->key));
    for (int i = 0; i < o->nsets; i++) {
        h = hash_fnv1a(h, &o->sets[i].param, sizeof o->sets[i].param);
        h = hash_fnv1a(h, &o->sets[i].value, sizeof o->sets[i].value);
    }
    double sweep[4] = {o->sweep_param, o->sweep_from, o->sweep_to, o->sweep_step};
    if (o->sweep_param >= 0) h = hash_fnv1a(h, sweep, sizeof sweep);
    double run[2] = {o->duration, o->step};
    if (o->duration > 0 || o->step > 0) h = hash_fnv1a(h, run, sizeof run);
    if (o->nsets == 0 && o->sweep_param < 0 && !(o->duration > 0) && !(o->step > 0))
        snprintf(key, 24, "%s", g->key); /* as the interpreter's, for the same model */
    else
        snprintf(key, 24, "%016llx", h);
}

static dv_context gen_context(const gen_analysis *g, const gen_opts *o, const char *dir)
{
    const gen_desc *m = o->m;
    dv_context cx = {.dir = dir,
                     .model_path = m->model_path,
                     .model_hash = m->model_hash,
                     .built_with = m->build_sets,
                     .argc = o->argc,
                     .argv = o->argv,
                     .progress = !o->quiet && m->rank == 0 && isatty(STDERR_FILENO),
                     .threads = o->threads,
                     .resume = o->resume,
                     .max_output = o->max_output};
    gen_key(g, o, cx.key);
    return cx;
}

/* Results of another run were replaced: said, as the interpreter says it. */
static void gen_replaced(int replaced, const char *dir)
{
    if (replaced)
        fprintf(stderr,
                "%s: %s held the results of another model or other settings: replaced "
                "(a different --out DIR keeps both)\n",
                gen_program, dir);
}

/* The rubs' clearances and stator offsets as --set left them, three per
   rub (the transient's summary reports the orbit against them). */
static void gen_rub_geometry(const gen_desc *m, const void *d, const dv_analysis *a, double *geom)
{
    const double *P = (const double *)((const char *)d + m->off_P);
    for (int k = 0; k < a->nrubs && k <= m->nel; k++) {
        const double *p = P + (size_t)a->rub_elements[k] * m->p_stride;
        geom[3 * k] = p[RUB_CLEARANCE];
        geom[3 * k + 1] = p[RUB_STATOR_X], geom[3 * k + 2] = p[RUB_STATOR_Y];
    }
}

static int gen_transient(const gen_analysis *g, const gen_opts *o, const char *dir)
{
    const gen_desc *m = o->m;
    char err[512] = "";
    void *r = calloc(1, m->run_size);
    double *rub_geom = calloc(3 * ((size_t)m->nel + 1), sizeof *rub_geom);
    rwarn_list warn;
    rwarn_init(&warn);
    if (!r || !rub_geom || gen_model(m, r, o->sets, o->nsets, -1, 0.0)) {
        fprintf(stderr, "%s: out of memory\n", gen_program);
        free(r), free(rub_geom);
        return -1;
    }
    m->run_init(r, g, &warn);
    dv_analysis a = gen_settings(g, o);
    gen_rub_geometry(m, r, &a, rub_geom);
    a.rub_geom = rub_geom;
    dv_context cx = gen_context(g, o, dir);
    cx.warnings = &warn;
    dv_sim sim = m->sim(r);
    dv_transient_result res;
    int rc = dv_transient_run(&a, &sim, &cx, &res, err, sizeof err);
    gen_replaced(res.replaced, dir);
    rwarn_print(stderr, NULL, &warn);
    rwarn_free(&warn);
    if (rc)
        fprintf(stderr, "%s: %s: %s\n", gen_program, a.name, err);
    else if (!o->quiet)
        printf("%s: %ld steps in %.3g s (%.3g steps/s) -> %s\n", a.name, res.stats.steps,
               res.wall_s, res.steps_per_s, dir);
    free(r), free(rub_geom);
    return rc;
}

/* A sweep point: the model with its value, checked as the model's checker would. */
typedef struct gen_sweep_ctx {
    const gen_analysis *g;
    const gen_opts *o;
    int vary_param;
} gen_sweep_ctx;

static int gen_point_make(void *ctx, double value, dv_sim *sim, const dv_analysis **a, char *err,
                          size_t errsize)
{
    const gen_sweep_ctx *c = ctx;
    const gen_desc *m = c->o->m;
    (void)a; /* a point's settings are the sweep's: the emitter fixes analysis settings */
    void *r = calloc(1, m->run_size);
    if (!r || gen_model(m, r, c->o->sets, c->o->nsets, c->vary_param, value)) {
        free(r);
        return snprintf(err, errsize, "out of memory"), -1;
    }
    m->run_init(r, c->g, NULL);
    if (m->validate(r, err, errsize)) {
        free(r);
        return -1;
    }
    *sim = m->sim(r);
    return 0;
}

static void gen_point_release(void *ctx, dv_sim *sim)
{
    const gen_sweep_ctx *c = ctx;
    c->o->m->finish(sim->ctx);
    free(sim->ctx);
}

static int gen_sweep(const gen_analysis *g, const gen_opts *o, const char *dir)
{
    const gen_desc *m = o->m;
    if (!m->lapack) {
        fprintf(stderr,
                "%s: %s: every point factorises at its own speed and step, and this solver "
                "has no LAPACK: build it with whirl build, or cc -DWHIRL_LAPACK ...\n",
                gen_program, g->a.name);
        return -1;
    }
    dv_analysis a = gen_settings(g, o);
    dv_context cx = gen_context(g, o, dir);
    gen_sweep_ctx c = {g, o, o->sweep_param >= 0 ? o->sweep_param : g->vary_param};
    dv_points pts = {.ctx = &c, .make = gen_point_make, .release = gen_point_release};
    char err[512] = "";
    dv_ranks mpi;
    const dv_ranks *ranks = NULL;
    if (m->ranks) {
        mpi = *m->ranks;
        mpi.rank = m->rank, mpi.ranks = m->nranks;
        ranks = &mpi;
    }
    dv_sweep_summary sum;
    rwarn_list warn;
    rwarn_init(&warn);
    cx.warnings = &warn;
    int rc = dv_sweep_run(&a, &pts, &cx, ranks, &sum, err, sizeof err);
    if (m->rank == 0) rwarn_print(stderr, NULL, &warn);
    rwarn_free(&warn);
    if (m->rank != 0) return rc;
    gen_replaced(sum.replaced, dir);
    if (rc)
        fprintf(stderr, "%s: %s: %s\n", gen_program, a.name, err);
    else if (!o->quiet)
        printf(
            "%s: %d points (%d failed, %d resumed) in %.3g s on %d thread(s) x %d rank(s) -> %s\n",
            a.name, sum.points, sum.failed, sum.resumed, sum.wall_s, sum.threads, sum.ranks, dir);
    if (rc == 0 && sum.failed) {
        fprintf(stderr,
                "%s: %s: %d of %d points failed (their rows are NaN; every failure is in "
                "%s/sweep.json); the first, point %d: %s\n",
                gen_program, a.name, sum.failed, sum.points, dir, sum.first_failed,
                sum.first_error);
        return GEN_EXIT_POINTS_FAILED;
    }
    return rc;
}

/* --- the system for bench/hand/ --------------------------------------------------------- */

/* The version of the --write-system format (docs/codegen.md); bench/hand
   reads this one only. */
enum { GEN_SYSTEM_FORMAT = 2 };

/* Does the --write-system format hold the model: constant speeds, linear
   full-ring rubs, no harmonic forces? */
static int gen_plain(const gen_desc *m)
{
    const speed_law *law = (const speed_law *)((const char *)m->base + m->off_law);
    const double *P = (const double *)((const char *)m->base + m->off_P);
    int plain = m->nforce == 0;
    for (int r = 0; r < m->nrot; r++) plain = plain && law[r].law == SPEED_LAW_CONSTANT;
    for (int e = 0; e < m->nel; e++) {
        const double *p = P + (size_t)e * m->p_stride;
        plain = plain && m->el_kind[e] == LAW_RUB && p[RUB_LAW] == RUB_LINEAR &&
                !(p[RUB_SECTOR_SPAN] > 0);
    }
    return plain;
}

/* The model's matrices (M, C, K, G per rotor), its load and unbalances, as
   the format writes them, from the values d. */
static void gen_write_matrices(FILE *f, const gen_desc *m, const void *d)
{
    const char *base = d;
    size_t len = (size_t)m->ld * m->n;
    const double *mats[3] = {(const double *)(base + m->off_M), (const double *)(base + m->off_C),
                             (const double *)(base + m->off_K)};
    const char *names[3] = {"M", "C", "K"};
    for (int j = 0; j < 3 + m->nrot; j++) {
        const double *x = j < 3 ? mats[j] : (const double *)(base + m->off_G) + (j - 3) * len;
        fprintf(f, "%s", j < 3 ? names[j] : "G");
        for (size_t i = 0; i < len; i++) fprintf(f, "%s%.17g", i % 8 ? " " : "\n", x[i]);
        fprintf(f, "\n");
    }
    const double *load = (const double *)(base + m->off_load);
    fprintf(f, "gravity");
    for (int i = 0; i < m->n; i++) fprintf(f, " %.17g", m->has_load ? load[i] : 0.0);
    const ts_unbalance *ub = (const ts_unbalance *)(base + m->off_ub);
    fprintf(f, "\nunbalance %d\n", m->nub);
    for (int i = 0; i < m->nub; i++)
        fprintf(f, "%d %d %d %.17g %.17g\n", ub[i].dx, ub[i].dy, ub[i].rotor, ub[i].me,
                ub[i].phase);
}

/* The system at the first transient's settings, for bench/hand/ (a text
   file: docs/codegen.md). */
static int gen_write_system(const char *path, const gen_opts *o)
{
    const gen_desc *m = o->m;
    if (!gen_plain(m)) {
        fprintf(stderr,
                "%s: --write-system: the format holds constant speeds, linear full-ring "
                "rubs and no harmonic forces; this model has more\n",
                gen_program);
        return -1;
    }
    void *d = calloc(1, m->data_size);
    double *q0 = calloc((size_t)m->n + 1, sizeof *q0);
    double *w = calloc(3 * ((size_t)m->nrot + 1), sizeof *w);
    outfile of; /* only over a regular file, never through a link (outfile.h) */
    FILE *f = d && q0 && w && outfile_open(&of, path) == 0 ? of.f : NULL;
    if (!f || gen_model(m, d, o->sets, o->nsets, -1, 0.0)) {
        fprintf(stderr, "%s: cannot write %s: %s\n", gen_program, path,
                io_strerror(d && q0 && w ? errno : ENOMEM));
        if (f) outfile_close(&of, 0);
        free(d), free(q0), free(w);
        return -1;
    }
    const gen_analysis *g = NULL;
    for (int i = 0; i < m->nanalyses && !g; i++)
        if (m->analyses[i].a.kind == DV_TRANSIENT) g = &m->analyses[i];
    m->speeds(d, 0.0, w, w + m->nrot + 1, w + 2 * (m->nrot + 1));
    fprintf(f, "whirl-system %d\nn %d k %d ld %d nrot %d\nspeeds", GEN_SYSTEM_FORMAT, m->n, m->k,
            m->ld, m->nrot);
    for (int r = 0; r < m->nrot; r++) fprintf(f, " %.17g", w[r]);
    fprintf(f, "\nstep %.17g beta %.17g gamma %.17g duration %.17g\n",
            g ? (o->step > 0 ? o->step : g->a.step) : 1e-5, g ? g->a.beta : 0.25,
            g ? g->a.gamma : 0.5, g ? (o->duration > 0 ? o->duration : g->a.duration) : 0.1);
    gen_write_matrices(f, m, d);
    m->write_elements(f, d);
    int rc = m->static_start(d, q0) < 0 ? -1 : 0;
    if (rc) {
        fprintf(stderr, "%s: out of memory for the static deflection\n", gen_program);
        outfile_close(&of, 0);
        free(d), free(q0), free(w);
        return -1;
    }
    fprintf(f, "q0");
    for (int i = 0; i < m->n; i++) fprintf(f, " %.17g", q0[i]);
    fprintf(f, "\nend\n");
    free(d), free(q0), free(w);
    if (outfile_close(&of, 1) == 0) return 0;
    fprintf(stderr, "%s: cannot write %s: %s\n", gen_program, path, io_strerror(errno));
    return -1;
}

/* --- main ------------------------------------------------------------------------- */

/* Would analysis g run under these options? */
static int gen_selected(const gen_analysis *g, const gen_opts *o)
{
    if (o->sweep_param >= 0 && g->a.kind == DV_TRANSIENT) return 0; /* --sweep: the sweeps */
    if (o->only_index >= 0) return g->index == o->only_index;
    if (o->only_kind) return strcmp(g->a.name, o->only_kind) == 0;
    return 1;
}

/* Whether the selected analyses fit --max-memory: per run the model's
   values and state (gen_run), Newmark's workspace and the static
   deflection's band; a sweep runs one per worker thread.  The baked
   matrices are the program's own data.  0, or −1 (said). */
static int gen_memory(const gen_opts *o)
{
    const gen_desc *m = o->m;
    int copies = 1;
    for (int i = 0; i < m->nanalyses; i++)
        if (gen_selected(&m->analyses[i], o) && m->analyses[i].a.kind != DV_TRANSIENT) {
            long t = o->threads > 0 ? o->threads : sysconf(_SC_NPROCESSORS_ONLN);
            if (t > copies) copies = (int)t;
        }
    double run = (double)m->run_size + m->workspace + 8.0 * m->ld * m->n;
    double need = (double)m->data_size + copies * run;
    char over[128], raise[96], tot[32], one[32], at_once[64] = "";
    if (dv_mem_over(need, o->max_memory, "--max-memory", over, sizeof over, raise, sizeof raise) ==
        0)
        return 0;
    dv_mem_format(need, tot, sizeof tot);
    dv_mem_format(run, one, sizeof one);
    if (copies > 1) snprintf(at_once, sizeof at_once, ", %d at once on the threads", copies);
    fprintf(stderr,
            "%s: the model has %d DOFs (half-bandwidth %d): its analyses need about %s (%s a "
            "run%s), more than %s: %s%s\n",
            gen_program, m->n, m->k, tot, one, at_once, over,
            copies > 1 ? "use fewer threads (--threads N)" : "emit a model with fewer elements",
            raise);
    return -1;
}

/* The model with the --set values, as the model's checker would see it:
   0, 1 out of memory, 2 refused (said). */
static int gen_check_sets(const gen_desc *m, const gen_opts *o)
{
    void *d = malloc(m->data_size);
    char err[256];
    if (!d || gen_model(m, d, o->sets, o->nsets, -1, 0.0)) return free(d), 1;
    int rc = m->validate(d, err, sizeof err);
    free(d);
    if (rc == 0) return 0;
    fprintf(stderr, "%s: --set: %s (the model's checker would refuse it)\n", gen_program, err);
    return 2;
}

/* The selected analyses into their folders under --out: the exit status. */
static int gen_run_all(const gen_opts *o)
{
    const gen_desc *m = o->m;
    char berr[512];
    int rc = 0;
    char *base = dv_layout_base(o->out, m->model_path, berr, sizeof berr);
    if (!base && m->rank == 0) fprintf(stderr, "%s: %s\n", gen_program, berr);
    for (int i = 0; base && rc == 0 && i < m->nanalyses; i++) {
        const gen_analysis *g = &m->analyses[i];
        if (!gen_selected(g, o)) continue;
        char *dir = path_join(base, g->dir);
        if (!dir)
            rc = 1;
        else if (g->a.kind == DV_TRANSIENT) {
            if (m->rank == 0 && gen_transient(g, o, dir)) rc = 1;
        } else if ((rc = gen_sweep(g, o, dir)) != 0 && rc != GEN_EXIT_POINTS_FAILED)
            rc = 1;
        free(dir);
    }
    if (!base) rc = 2;
    free(base);
    return rc;
}

int gen_main(const gen_desc *m, int argc, char **argv)
{
    gen_program = argc > 0 && argv[0] ? argv[0] : "solver";
    gen_opts o;
    const char *system_file = NULL;
    int rc = gen_parse(m, argc, argv, &o, &system_file);
    if (rc) return rc > 0 ? 0 : 2; /* --help, or a usage error */
    if ((rc = gen_check_sets(m, &o)) != 0) return rc;
    if (system_file) return gen_write_system(system_file, &o) ? 1 : 0;
    int found = 0;
    for (int i = 0; i < m->nanalyses; i++) found |= gen_selected(&m->analyses[i], &o);
    if (!found && o.sweep_param >= 0) {
        fprintf(stderr,
                "%s: --sweep needs a sweep or bifurcation analysis in the model "
                "(it says what to measure, how long to settle and keep)\n",
                gen_program);
        return 2;
    }
    if (gen_memory(&o)) return 1;
    return gen_run_all(&o);
}
