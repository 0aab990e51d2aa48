/*
 * emit.c — one self-contained C file for a model (emit.h): a header with
 * the whirl version and the model hash, the embedded shared sources
 * (kernels, result writers), the model section, the factorisations baked
 * at emit time, and the solver runtime.
 */
#include "compiler/emit/emit.h"

#include "runtime/base/hash.h"
#include "runtime/buckling.h"
#include "runtime/numerics/band_ops.h"

#include "compiler/emit/emit_sources.h"

#include "runtime/assemble.h"
#include "runtime/memory.h"
#include "runtime/newmark.h"
#include "runtime/statics_nl.h"

#include "runtime/la_guard.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* --- baked factorisations ------------------------------------------------------ */

typedef struct baked {
    unsigned long long hash;
    double *lu;
    int *ipiv;
    int info; /* dgbtrf's: > 0 singular, kept too (gen_baked) */
} baked;

typedef struct recorder {
    const ts_system *sys;
    baked *b;
    int n, cap;
    int failed;
    int ku; /* U's superdiagonals of the first Newmark matrix (band_ops_split), 0: none */
} recorder;

/* A factorisation callback that keeps what it factorises, singular or not
   (a singular one is as deterministic, and the solver asks for it too). */
static int record_factor(recorder *r, double *a, int *ipiv)
{
    const ts_system *s = r->sys;
    size_t len = (size_t)s->K->ld * s->n;
    unsigned long long h = hash_fnv1a(HASH_FNV_OFFSET, a, len * sizeof *a); /* as gen_factor */
    int info =
        (int)LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, s->n, s->n, s->K->k, s->K->k, a, s->K->ld, ipiv);
    if (info < 0) return info;
    for (int i = 0; i < r->n; i++)
        if (r->b[i].hash == h) return info;
    if (r->n == r->cap) {
        int cap = r->cap ? 2 * r->cap : 4;
        baked *nb = realloc(r->b, (size_t)cap * sizeof *nb);
        if (!nb) return r->failed = 1, info;
        r->b = nb, r->cap = cap;
    }
    baked *b = &r->b[r->n];
    b->lu = malloc(len * sizeof *b->lu);
    b->ipiv = malloc((size_t)s->n * sizeof *b->ipiv);
    if (!b->lu || !b->ipiv) {
        free(b->lu), free(b->ipiv);
        return r->failed = 1, info;
    }
    b->hash = h, b->info = info;
    memcpy(b->lu, a, len * sizeof *a);
    memcpy(b->ipiv, ipiv, (size_t)s->n * sizeof *ipiv);
    r->n++;
    return info;
}

static int record_cb(void *ctx, double *a, int *ipiv)
{
    return record_factor(ctx, a, ipiv);
}

/* The static start as the solver makes it (integ_static_start), keeping
   its factorisations: q0 the deflection, or 0 where there is none or it
   fails (the solver then starts at rest and says so). */
static void bake_static(const ts_system *sys, recorder *r, double *q0)
{
    int n = sys->n;
    double *K = calloc((size_t)sys->K->ld * n + 1, sizeof *K);
    int *ipiv = calloc((size_t)n + 1, sizeof *ipiv);
    double *Ks = calloc((size_t)sys->K->ld * n + 1, sizeof *Ks); /* K at t = 0 (tsys.h) */
    double *f0 = calloc((size_t)n + 1, sizeof *f0); /* the load, the couplings' means */
    memset(q0, 0, (size_t)n * sizeof *q0);
    if (K && ipiv && Ks && f0 && ts_static_stiffness(sys, Ks) == 0) {
        int moments = excite_mean_moments(sys->forces, sys->nforces, NULL);
        memcpy(f0, sys->fgrav, (size_t)n * sizeof *f0);
        excite_mean_moments(sys->forces, sys->nforces, f0);
        if ((sys->has_gravity || moments) &&
            band_ops_static(n, sys->k, sys->K->ld, Ks, f0, sys->hold, sys->nhold, record_cb, r, K,
                            ipiv, q0) != 0) {
            char why[320]; /* the nonlinear elements' start: its tangents kept (ts_build's) */
            if (sys->nl.count == 0 ||
                sta_start(sys, Ks, f0, q0, why, sizeof why, record_cb, r) != 0)
                memset(q0, 0, (size_t)n * sizeof *q0);
        }
    }
    free(K), free(ipiv), free(Ks), free(f0);
}

/* Take one Newmark step of transient a as the solver will, keeping the
   factorisations: the static start, M, and the Newmark matrix. */
static int bake_transient(const ts_system *sys, const ir_analysis *a, recorder *r)
{
    int n = sys->n;
    double *q0 = calloc((size_t)n + 1, sizeof *q0);
    if (!q0) return -1;
    bake_static(sys, r, q0);
    nm_state s;
    nm_opts o = nm_defaults(a->step);
    o.beta = a->beta, o.gamma = a->gamma;
    char err[256];
    int rc = -1;
    if (nm_init(&s, sys, &o, q0, NULL, 0.0, err, sizeof err) == 0) {
        s.view.factor = record_cb;
        s.mat.factor_ctx = r;
        /* the initial acceleration was factorised by LAPACK directly: once more, kept */
        memcpy(s.A, s.Mv ? s.Mv : sys->M->a, (size_t)sys->M->ld * n * sizeof *s.A);
        if (!sys->mass_singular) record_factor(r, s.A, s.ipiv);
        rc = nm_step(&s, err, sizeof err) == 0 ? 0 : -1;
        if (rc == 0 && r->ku == 0) r->ku = s.F.ku;
        nm_free(&s);
    }
    free(q0);
    return rc;
}

/* The static start's factorisations and M's, as a Runge-Kutta integration
   starts with (rk_core.h). */
static void bake_mass(const ts_system *sys, recorder *r)
{
    size_t len = (size_t)sys->M->ld * sys->n;
    double *q0 = calloc((size_t)sys->n + 1, sizeof *q0);
    if (q0) bake_static(sys, r, q0);
    free(q0);
    double *A = malloc(len * sizeof *A + 1);
    int *ipiv = malloc((size_t)sys->n * sizeof *ipiv + 1);
    if (A && ipiv && !sys->mass_singular) {
        memcpy(A, sys->M->a, len * sizeof *A);
        record_factor(r, A, ipiv);
    }
    free(A), free(ipiv);
}

/* The factorisations recorded, for a solver without LAPACK, where dgbtrf
   would compute exactly these; and for a small model's solver with it too:
   a run at the model's settings then never loads LAPACK (solver_rt.c
   loads it at the first factorisation not baked), which was 4 of the
   6.6 ms jeffcott_rub's solver took for 1 ms of transient.  A large
   model's would be megabytes of C text for the compiler to read. */
static void write_baked(FILE *f, const recorder *r, const ts_system *s)
{
    size_t len = (size_t)s->K->ld * s->n;
    if (s->n <= EMIT_SMALL_DOFS)
        fprintf(f, "#if 1 /* a small model's: also with LAPACK, whose dgbtrf computes these */\n");
    else
        fprintf(f, "#ifndef WHIRL_LAPACK /* with LAPACK, dgbtrf computes exactly these */\n");
    for (int i = 0; i < r->n; i++) {
        fprintf(f, "static const double gen_lu%d[] = {", i);
        for (size_t j = 0; j < len; j++)
            fprintf(f, "%s%a", j == 0 ? "\n    " : j % 6 ? ", " : ",\n    ", r->b[i].lu[j]);
        fprintf(f, "};\nstatic const int gen_piv%d[] = {", i);
        for (int j = 0; j < s->n; j++) fprintf(f, "%s%d", j ? ", " : "", r->b[i].ipiv[j]);
        fprintf(f, "};\n");
    }
    fprintf(f,
            "enum { GEN_NBAKED = %d };\nstatic const gen_baked gen_baked_lu[GEN_NBAKED + 1] = {\n",
            r->n);
    for (int i = 0; i < r->n; i++)
        fprintf(f, "    {0x%llxULL, gen_lu%d, gen_piv%d, %d},\n", r->b[i].hash, i, i, r->b[i].info);
    fprintf(f, "    {0, NULL, NULL, 0}};\n#else\nenum { GEN_NBAKED = 0 };\n"
               "static const gen_baked gen_baked_lu[1] = {{0, NULL, NULL, 0}};\n#endif\n\n");
}

/* A reduced model's Ω̇ K_st per rotor (docs/physics.md §8), the
   interpreter's: T^T K_st T of the full model's K_st, with the full
   model's bound of ‖M⁻¹K_st‖ (runtime/reduce.c).  The solver takes these
   instead of forming K_st from the reduced G (solver_rt.c's gen_start):
   a modal coordinate is in no bending plane, so the reduced G's entries
   are not the reduced K_st.  Empty for a full model, whose solver forms
   K_st from G as the interpreter does (runtime/tsys.c). */
static void write_reduced_kst(FILE *f, const emit_job *job)
{
    const ts_system *s = &job->sys;
    int on = job->reduce != 0 && s->Kst != NULL;
    fprintf(f, "enum { GEN_KST_BAKED = %d };\n", on);
    for (int r = 0; on && r < s->nrot; r++) {
        size_t len = (size_t)s->Kst[r]->ld * s->n;
        fprintf(f, "static const double gen_kst%d[GEN_LD * GEN_N] = {", r);
        for (size_t j = 0; j < len; j++)
            fprintf(f, "%s%a", j == 0 ? "\n    " : j % 6 ? ", " : ",\n    ", s->Kst[r]->a[j]);
        fprintf(f, "};\n");
    }
    fprintf(f, "static const double *const gen_kst_baked[GEN_NROT + 1] = {");
    for (int r = 0; on && r < s->nrot; r++) fprintf(f, "gen_kst%d, ", r);
    fprintf(f, "NULL};\nstatic const double gen_kst_rate_baked[GEN_NROT + 1] = {");
    for (int r = 0; on && r < s->nrot; r++) fprintf(f, "%a, ", s->kst_rate[r]);
    fprintf(f, "0};\n\n");
}

/* A reduced model's K_st is solver data held fixed (write_reduced_kst):
   a parameter that moves a gyroscopic matrix G_r (the values after M, C
   and K, emit_collect) would move T^T K_st T too, so it is fixed in the
   build instead of set at run time with G alone. */
static void fix_reduced_gyro_params(emit_job *job)
{
    const ts_system *s = &job->sys;
    if (!job->reduce || !s->Kst) return;
    long len = (long)s->K->ld * s->n, g0 = 3 * len, g1 = g0 + s->nrot * len;
    for (int i = 0; i < job->nparams; i++) {
        emit_param *p = &job->params[i];
        for (int k = 0; !p->refused[0] && k < p->nmaps; k++)
            if (p->maps[k].index >= g0 && p->maps[k].index < g1)
                snprintf(p->refused, sizeof p->refused,
                         "moves a gyroscopic matrix of the reduced model, whose "
                         "speed-change stiffness (T^T K_st T) the solver holds fixed");
    }
}

/* --- the embedded sources -------------------------------------------------------- */

/* Each embedded source starts with `#line 1 "its path"` (its #include lines
   are left blank, so its numbering holds), and the generated text after it
   with `#line N "the solver's file"`: a C compiler's message about a
   generated solver names the line of whirl's source or of the generated
   file it is about.  N is known only once the whole file is written, so
   a marker line stands for it until then (emit_solver). */
#define SELF_LINE "#line 0 \"@whirl-self@\""

/* The embedded sources, and which are in the file already. */
typedef struct pasting {
    FILE *f;
    unsigned char *done; /* per emit_sources entry */
    int linked;          /* the solver links the core library: its sources' bodies stay out */
} pasting;

/* Is the embedded source one of the solver core's (whirl_solver_core in
   CMakeLists.txt: every embedded .c but the solver runtime)? */
static int core_source(const char *name)
{
    size_t n = strlen(name);
    return n > 2 && !strcmp(name + n - 2, ".c") && strcmp(name, "compiler/emit/gen/solver_rt.c");
}

unsigned long long emit_core_stamp(void)
{
    unsigned long long h = HASH_FNV_OFFSET; /* as embed_tool's stamp */
    for (int i = 0; emit_sources[i].name; i++)
        h = hash_fnv1a(h, emit_sources[i].text, strlen(emit_sources[i].text));
    return h;
}

static int source_index(const char *name, size_t len)
{
    for (int i = 0; emit_sources[i].name; i++)
        if (strlen(emit_sources[i].name) == len && !strncmp(emit_sources[i].name, name, len))
            return i;
    return -1;
}

/* Paste source i; each #include of an embedded source not yet pasted
   pastes that one first, at its include, as SQLite's amalgamation inlines
   a header at its first #include, so the order of WHIRL_EMBEDDED needs only
   put whole layers before the ones that use them. */
static void write_source(pasting *ps, int i)
{
    const emit_source *s = &emit_sources[i];
    FILE *f = ps->f;
    int body = !(ps->linked && core_source(s->name)); /* else only the headers it includes */
    ps->done[i] = 1;
    if (body)
        fprintf(f, "/* ==== %s (whirl sources) ==== */\n#line 1 \"%s\"\n", s->name, s->name);
    else
        fprintf(f, "/* ==== %s: compiled in the solver core library ==== */\n", s->name);
    const char *p = s->text;
    for (int line = 1; *p; line++) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        if (len > 10 && strncmp(p, "#include \"", 10) == 0) {
            const char *end = memchr(p + 10, '"', len - 10);
            int k = end ? source_index(p + 10, (size_t)(end - (p + 10))) : -1;
            if (k >= 0 && !ps->done[k]) {
                write_source(ps, k);
                if (body) fprintf(f, "#line %d \"%s\"\n", line, s->name); /* the include's */
            }
            if (body) fputc('\n', f); /* pasted: the line stays, empty */
        } else if (body) {
            fprintf(f, "%.*s\n", (int)len, p);
        }
        p += len + (nl ? 1 : 0);
    }
    if (body) fputs(SELF_LINE "\n", f);
}

/* Copy the text to f, each marker line made `#line N "name"`. */
static int copy_with_lines(FILE *f, const char *text, size_t len, const char *name)
{
    long line = 1;
    size_t mlen = strlen(SELF_LINE);
    for (size_t i = 0; i < len;) {
        const char *nl = memchr(text + i, '\n', len - i);
        size_t n = nl ? (size_t)(nl - (text + i)) + 1 : len - i;
        if (n == mlen + 1 && !strncmp(text + i, SELF_LINE, mlen)) {
            fprintf(f, "#line %ld ", line + 1);
            emit_string(f, name);
            fputc('\n', f);
        } else {
            fwrite(text + i, 1, n, f);
        }
        i += n;
        line++;
    }
    return ferror(f) ? -1 : 0;
}

/* The support code (units, result files, drivers) runs once per run or
   sweep point: it is compiled for size of work, not speed, which takes a
   third off the build; the laws, the numerics and the runtime keep -O2. */
static void write_sources(pasting *ps, int runtime)
{
    FILE *f = ps->f;
    int support = 0;
    for (int i = 0; emit_sources[i].name; i++) {
        const char *name = emit_sources[i].name;
        if ((strcmp(name, "compiler/emit/gen/solver_rt.c") == 0) != runtime || ps->done[i])
            continue;
        int hot = !strncmp(name, "runtime/laws/", 13) || !strncmp(name, "runtime/numerics/", 17) ||
                  (!strncmp(name, "compiler/emit/gen/", 18) && !strstr(name, "solver_main"));
        if (!hot && !support)
            fputs("#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC push_options\n"
                  "#pragma GCC optimize(\"O1\")\n#endif\n",
                  f);
        if (hot && support)
            fputs("#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC pop_options\n#endif\n",
                  f);
        support = !hot;
        write_source(ps, i);
    }
    if (support)
        fputs("#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC pop_options\n#endif\n", f);
}

/* --- choosing the analyses -------------------------------------------------------- */

static int choose(emit_job *job, FILE *notes, char *err, size_t errsize)
{
    const ir_model *ir = job->ir;
    job->analyses = calloc((size_t)ir->nanalyses + 1, sizeof *job->analyses);
    if (!job->analyses) return -1;
    for (int k = 0; k < ir->nanalyses; k++) {
        const ir_analysis *a = &ir->analyses[k];
        const char *name = ir_analysis_name(a->kind);
        int timed = a->kind == IR_ANALYSIS_TRANSIENT || a->kind == IR_ANALYSIS_SWEEP ||
                    a->kind == IR_ANALYSIS_BIFURCATION;
        const char *why =
            a->kind == IR_ANALYSIS_HBM
                ? "is harmonic balance with continuation (FFTW transforms, dense LAPACK solves): "
                  "it runs in the interpreter only (whirl run); generated solvers integrate in "
                  "time (use a sweep)"
            : !timed ? "runs in the interpreter only (whirl run)"
            : job->nanalyses > 0 &&
                    (a->reduce != job->reduce || a->reduce_modes != job->reduce_modes)
                ? "integrates another model than the solver's first analysis ('reduce': a solver "
                  "integrates one model, reduced or not)"
            : job->nanalyses > 0 && a->maneuver != job->maneuver
                ? "flies another maneuver than the solver's first analysis (a solver flies "
                  "one, or none)"
                : NULL;
        for (int m = 0; !why && m < a->nmeasures; m++)
            if (a->measures[m].kind == IR_MEASURE_SPECTRUM)
                why = "measures a spectrum (FFTW): generated solvers do not";
        if (why) {
            if (notes)
                fprintf(notes, "whirl emit: %s:%d: analysis %s %s; not in the solver\n", job->path,
                        a->src.line, name, why);
            continue;
        }
        if (job->nanalyses == 0)
            job->maneuver = a->maneuver, job->reduce = a->reduce,
            job->reduce_modes = a->reduce_modes;
        job->analyses[job->nanalyses++] = k;
    }
    if (job->nanalyses == 0) {
        snprintf(err, errsize,
                 "%s declares no analysis a generated solver runs (transient, sweep or "
                 "bifurcation)",
                 job->path);
        return -1;
    }
    return 0;
}

/* The reduced system in place of the full one, the emitted analyses'
   probes' recovery rows, and the summaries' block (as the interpreter's). */
static int reduce_job(emit_job *job, char *err, size_t errsize)
{
    ts_system full = job->sys, red;
    if (rd_build(&full, job->reduce, job->reduce_modes, &red, &job->rb, err, errsize)) return -1;
    unsigned char *flags = calloc((size_t)full.n + 1, 1);
    int rc = -1;
    if (flags) {
        for (int k = 0; k < job->nanalyses; k++)
            rd_flag_probes(job->ir, &job->ir->analyses[job->analyses[k]], flags);
        rc = rd_watch(&job->rb, flags);
    }
    free(flags);
    if (rc == 0) sim_reduction_stats(job->ir, &full, &red, &job->rb, &job->red_stats);
    ts_free(&full);
    job->sys = red;
    if (rc) snprintf(err, errsize, "out of memory for the reduced model");
    return rc;
}

static int check_sweeps(const emit_job *job, char *err, size_t errsize)
{
    for (int k = 0; k < job->nanalyses; k++) {
        const ir_analysis *a = &job->ir->analyses[job->analyses[k]];
        if (!a->vary) continue;
        for (int i = 0; i < job->nparams; i++)
            if (strcmp(job->params[i].name, a->vary) == 0 && job->params[i].refused[0]) {
                snprintf(err, errsize,
                         "%s:%d: the %s varies %s, which %s: a generated solver cannot sweep it "
                         "(run it with whirl run)",
                         job->path, a->src.line, ir_analysis_name(a->kind), a->vary,
                         job->params[i].refused);
                return -1;
            }
    }
    return 0;
}

/* Which parameters the solver takes at run time, and why the others not. */
static void report_params(FILE *notes, const emit_job *job)
{
    int n = 0;
    for (int i = 0; i < job->nparams; i++)
        if (!job->params[i].refused[0])
            fprintf(notes, "%s %s [%s]",
                    n++ ? "," : "whirl emit: set at run time (--set):", job->params[i].name,
                    job->params[i].unit);
    if (n) fprintf(notes, "\n");
    for (int i = 0; i < job->nparams; i++)
        if (job->params[i].refused[0])
            fprintf(notes, "whirl emit: fixed in this build: %s: %s\n", job->params[i].name,
                    job->params[i].refused);
}

static void job_free(emit_job *job)
{
    for (int i = 0; i < job->nparams; i++) free(job->params[i].name), free(job->params[i].maps);
    free(job->params);
    free(job->analyses);
    free(job->bands_path);
    emit_values_free(&job->values);
    ts_free(&job->sys);
    rd_free(&job->rb);
    if (job->ir) ir_free(job->ir);
}

static void write_header(FILE *f, const emit_job *job)
{
    fprintf(f, "/*\n * A rotor-dynamics solver generated by whirl %s from ", WHIRL_VERSION);
    emit_comment_text(f, job->path);
    if (job->sets_text && *job->sets_text) {
        fprintf(f, "\n * built with ");
        emit_comment_text(f, job->sets_text);
    }
    fprintf(f,
            "\n * (model hash %s): %d DOFs, band %d, %d nonlinear element(s).\n"
            " *\n",
            job->ir->hash, job->sys.n, job->sys.k, job->sys.nl.count);
    if (job->core) {
        fprintf(f, " * It links whirl's solver core, compiled when whirl was built:\n *   cc -O2 "
                   "-std=c11 -DWHIRL_LAPACK solver.c ");
        emit_comment_text(f, job->core);
        fprintf(f, " -lm -lpthread -ldl\n");
        if (job->bands_path) {
            fprintf(f, " * with its band matrices from ");
            emit_comment_text(f, job->bands_path);
            fprintf(f, " (keep that file with this one)\n");
        }
    } else {
        fprintf(f,
                " *   cc -O2 solver.c -lm -lpthread                       declared analyses\n"
                " *   cc -O2 -DWHIRL_LAPACK solver.c -lm -lpthread -ldl            any settings\n"
                " * (with WHIRL_LAPACK it loads liblapack.so.3 at its first factorisation)\n");
    }
    fprintf(f,
            " *   ./solver --help\n *\n"
            " * Generated code: edit the model, not this file (docs/codegen.md).\n */\n"
            "#ifndef _XOPEN_SOURCE\n#define _XOPEN_SOURCE 700\n#endif\n"
            "#define WHIRL_VERSION \"%s\"\n#define WHIRL_GENERATED 1\n\n",
            WHIRL_VERSION);
    if (job->core) /* a core from another whirl fails to link, naming this symbol */
        fprintf(f,
                "#define WHIRL_CORE_LINKED 1 /* the once-per-run code is in the core library */\n"
                "extern const char whirl_solver_core_%016llx;\n"
                "__attribute__((used)) static const char *const gen_core_stamp = "
                "&whirl_solver_core_%016llx;\n\n",
                emit_core_stamp(), emit_core_stamp());
    if (emit_step_any(job)) /* the step is the core's: the rest runs per sample or per run */
        fprintf(f, "#if defined(__GNUC__) && !defined(__clang__) /* the step is the solver core's: "
                   "the rest is compiled for less work */\n#pragma GCC optimize(\"O1\")\n"
                   "#endif\n\n");
}

/* The solver into f (see emit.h), built in memory first for its #line directives. */
static int write_solver(FILE *f, emit_job *job, recorder *rec, char *err, size_t errsize)
{
    int n = 0;
    while (emit_sources[n].name) n++;
    pasting ps = {f, calloc((size_t)n + 1, 1), job->core != NULL};
    if (!ps.done) return snprintf(err, errsize, "out of memory"), -1;
    write_header(f, job);
    write_sources(&ps, 0);
    int rc = emit_model(f, job, err, errsize);
    if (rc == 0) {
        write_baked(f, rec, &job->sys);
        write_reduced_kst(f, job);
        write_sources(&ps, 1);
    }
    free(ps.done);
    return rc;
}

int emit_solver(FILE *f, const char *path, const char *out_name, const param_override *sets,
                int nsets, const char *sets_text, const char *core, FILE *notes, double max_memory,
                char *err, size_t errsize)
{
    emit_job job;
    memset(&job, 0, sizeof job);
    job.core = core;
    job.maneuver = -1;
    job.path = path, job.sets = sets, job.nsets = nsets;
    job.sets_text = (char *)sets_text;
    size_t len;
    char *text = front_read_file(path, &len);
    if (!text) {
        snprintf(err, errsize, "cannot read %s", path);
        return -1;
    }
    job.text = text, job.len = len;
    front_unit unit;
    job.ir = front_compile(&unit, path, text, len, sets, nsets);
    if (job.ir && bk_check(job.ir, &unit.diag, err, errsize) != 0) { /* axial forces */
        ir_free(job.ir);
        job.ir = NULL;
    }
    int rc = -1;
    recorder rec = {0};
    char *buf = NULL;
    size_t buflen = 0;
    FILE *mem = NULL;
    if (!job.ir) {
        diag_print(&unit.diag, stderr);
        snprintf(err, errsize, "%s has errors", path);
        goto done;
    }
    if (job.ir->next > 0) { /* a .rotor file has none; kept so that no path ever emits one */
        snprintf(err, errsize, "%s: forces written in Lua run in the interpreter only", path);
        goto done;
    }
    if (choose(&job, notes, err, errsize)) goto done;
    mem_estimate need;
    mem_emit(job.ir, &need);
    if (mem_check(job.ir, "emitting the solver", &need, max_memory, "--max-memory", err, errsize))
        goto done;
    if (ts_build_maneuver(job.ir, job.maneuver >= 0 ? &job.ir->maneuvers[job.maneuver] : NULL,
                          &job.sys, err, errsize) ||
        (job.reduce && reduce_job(&job, err, errsize)))
        goto done;
    if (emit_collect(job.ir, &job.sys, &job.values)) {
        snprintf(err, errsize, "out of memory");
        goto done;
    }
    if (emit_classify(&job, &unit, err, errsize)) goto done;
    fix_reduced_gyro_params(&job);
    if (check_sweeps(&job, err, errsize)) goto done;
    if (core && out_name && emit_bands(&job, out_name, err, errsize)) goto done;
    if (notes) report_params(notes, &job);
    rec.sys = &job.sys;
    for (int k = 0; k < job.nanalyses; k++) {
        const ir_analysis *a = &job.ir->analyses[job.analyses[k]];
        if (a->kind == IR_ANALYSIS_TRANSIENT && !job.sys.man && a->method == IR_NEWMARK)
            bake_transient(&job.sys, a, &rec);
        else if (a->kind == IR_ANALYSIS_TRANSIENT && !job.sys.man)
            bake_mass(&job.sys, &rec);
    }
    job.small_ku = rec.ku;
    if (!(mem = open_memstream(&buf, &buflen))) {
        snprintf(err, errsize, "out of memory");
        goto done;
    }
    rc = write_solver(mem, &job, &rec, err, errsize);
    if (fclose(mem) != 0 && rc == 0) {
        snprintf(err, errsize, "out of memory writing the solver");
        rc = -1;
    }
    if (rc == 0 && copy_with_lines(f, buf, buflen, out_name ? out_name : "solver.c")) {
        snprintf(err, errsize, "cannot write the solver");
        rc = -1;
    }
done:
    free(buf);
    for (int i = 0; i < rec.n; i++) free(rec.b[i].lu), free(rec.b[i].ipiv);
    free(rec.b);
    job_free(&job);
    front_unit_free(&unit);
    free(text);
    return rc;
}
