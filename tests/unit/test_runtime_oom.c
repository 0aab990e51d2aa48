/*
 * test_runtime_oom.c — running out of memory in the runtime (assembly, the
 * eigen-solvers, the integrators, the analyses and their result files) is
 * an error with a message, never an abort, a crash or a wrong result.
 *
 * Each case compiles a bundled model, its text edited to make the run
 * short, and runs one of its analyses through the runtime functions the
 * session runs it with (compiler/session/): once to count the allocations
 * the run makes, K, then for N = 1 .. K + 1 with the N-th allocation
 * refused — only that one, then that one and every later one.
 *
 * A run in which an allocation was refused must either fail with "out of
 * memory" in its message, leaving no result in its (emptied) folder that
 * looks complete — no summary without a failed status, no table without a
 * summary — or succeed with exactly the files of the first run (the C
 * library absorbs a few refusals: a stdio buffer, qsort's scratch).  A
 * run in which none was must give those files.  Every run must free all it
 * allocated.
 *
 * Not refused: allocations made inside FFTW and OpenBLAS (FFTW's planner
 * aborts when its malloc fails: a limit of the library; whirl's own
 * fftw_malloc calls are refused), and the front end's while a sweep point
 * compiles its model (test_front_oom covers the front end).
 *
 * The allocator is tests/support/fail_alloc.h's, with whirl's calls of
 * fftw_malloc refused too (below).  Where it cannot work (a sanitizer
 * build, a C library other than glibc) the test is skipped (exit 77, its
 * SKIP_RETURN_CODE), as test_front_oom is.
 */
#include "tests/support/fail_alloc.h"

#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/campbell.h"
#include "runtime/io/outfile.h"
#include "runtime/modal_io.h"
#include "runtime/statics_io.h"
#include "runtime/frf.h"
#include "runtime/hbm_run.h"
#include "runtime/level1.h"
#include "runtime/ucs.h"
#include "runtime/steady_spectrum.h"
#include "runtime/sweep.h"
#include "runtime/transient.h"
#include "runtime/unbalance.h"
#include "runtime/waterfall.h"

#include <stdlib.h>
#include <string.h>

#ifdef FAIL_ALLOC

#include <dirent.h>
#include <dlfcn.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

/* whirl's own buffers from FFTW may be refused (FFTW's memalign is not). */
static void *(*fftw_malloc_next)(size_t);

void *fftw_malloc(size_t n)
{
    return fail_refuse(FAIL_CALLER) ? NULL : fftw_malloc_next(n);
}

/* LAPACKE says on stdout that its work array found no memory; the message
   the run returns says it too. */
void LAPACKE_xerbla(const char *name, int info)
{
    (void)name, (void)info;
}

/* --- a crash names its run --------------------------------------------------- */

static char running[160]; /* "case, allocation N refused" */

static void on_crash(int sig)
{
    static const char what[] = "runtime_oom: crashed in ";
    if (write(STDERR_FILENO, what, sizeof what - 1) < 0 ||
        write(STDERR_FILENO, running, strlen(running)) < 0 || write(STDERR_FILENO, "\n", 1) < 0)
        _exit(3);
    signal(sig, SIG_DFL);
    raise(sig);
}

/* --- the results folder ------------------------------------------------------ */

enum { MAX_FILES = 16 };

typedef struct snapshot {
    int n;
    char *name[MAX_FILES];
    char *text[MAX_FILES];
    size_t len[MAX_FILES];
} snapshot;

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The names of the files in dir, sorted; n of them. */
static int list_dir(const char *dir, char **names)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d)) && n < MAX_FILES;)
        if (e->d_name[0] != '.') names[n++] = strdup(e->d_name);
    if (d) closedir(d);
    qsort(names, (size_t)n, sizeof *names, by_name);
    return n;
}

/* Drop the lines of a summary that differ from run to run (times). */
static void drop_volatile(char *text, size_t *len)
{
    static const char *const keys[] = {"\"duration_s\"", "\"started_utc\"", "\"steps_per_s\""};
    char *w = text;
    for (char *line = text, *nl; *line; line = nl) {
        nl = strchr(line, '\n');
        nl = nl ? nl + 1 : line + strlen(line);
        int drop = 0;
        for (size_t k = 0; k < sizeof keys / sizeof *keys; k++)
            drop |= memmem(line, (size_t)(nl - line), keys[k], strlen(keys[k])) != NULL;
        if (!drop) memmove(w, line, (size_t)(nl - line)), w += nl - line;
    }
    *w = '\0';
    *len = (size_t)(w - text);
}

static int ends_with(const char *s, const char *tail)
{
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && !strcmp(s + a - b, tail);
}

static void snapshot_take(snapshot *s, const char *dir)
{
    s->n = list_dir(dir, s->name);
    for (int i = 0; i < s->n; i++) {
        char *path = path_join(dir, s->name[i]);
        s->text[i] = front_read_file(path, &s->len[i]);
        free(path);
        if (s->text[i] && ends_with(s->name[i], ".json")) drop_volatile(s->text[i], &s->len[i]);
    }
}

static void snapshot_free(snapshot *s)
{
    for (int i = 0; i < s->n; i++) free(s->name[i]), free(s->text[i]);
    s->n = 0;
}

static int file_same(const snapshot *a, int i, const snapshot *b, int j)
{
    return a->text[i] && b->text[j] && a->len[i] == b->len[j] &&
           !memcmp(a->text[i], b->text[j], a->len[i]);
}

/* 1: the files of run b are those of a; 2: but for a key file b lacks;
   0: they differ. */
static int snapshot_same(const snapshot *a, const snapshot *b)
{
    int j = 0, keyless = 0;
    for (int i = 0; i < a->n; i++) {
        if (j < b->n && !strcmp(a->name[i], b->name[j])) {
            if (!file_same(a, i, b, j++)) return 0;
        } else if (ends_with(a->name[i], ".key")) {
            keyless = 1;
        } else {
            return 0;
        }
    }
    return j < b->n ? 0 : 1 + keyless;
}

/* A summary that does not say the run failed. */
static int summary_complete(const char *t)
{
    if (strstr(t, "\"status\": \"failed\"") || strstr(t, "\"status\": \"interrupted\"")) return 0;
    return !strstr(t, "\"failed_points\"") || strstr(t, "\"failed_points\": 0,");
}

/* Does the folder hold something a reader would take for a whole result? */
static int looks_complete(const snapshot *s)
{
    int tables = 0, summary = 0, complete = 0;
    for (int i = 0; i < s->n; i++) {
        if (ends_with(s->name[i], ".json")) {
            summary = 1;
            complete |= !s->text[i] || summary_complete(s->text[i]);
        } else {
            tables |= ends_with(s->name[i], ".csv") || ends_with(s->name[i], ".npy");
        }
    }
    return complete || (tables && !summary);
}

static void empty_dir(const char *dir)
{
    char *names[MAX_FILES];
    int n = list_dir(dir, names);
    for (int i = 0; i < n; i++) {
        char *path = path_join(dir, names[i]);
        unlink(path);
        free(path), free(names[i]);
    }
}

/* --- the cases ----------------------------------------------------------------- */

typedef struct oom_case {
    const char *name;  /* and its results folder */
    const char *model; /* from the source folder */
    ir_analysis_kind kind;
    const char *edit[4][2]; /* text replaced to make the run short */
} oom_case;

static const oom_case cases[] = {
    {"modes", "models/two_disk.rotor", IR_ANALYSIS_MODES, {{NULL, NULL}}},
    {"campbell",
     "models/two_disk.rotor",
     IR_ANALYSIS_CAMPBELL,
     {{"0 rpm .. 8000 rpm step 200 rpm; modes 6", "0 rpm .. 2000 rpm step 1000 rpm; modes 2"}}},
    {"unbalance",
     "models/two_disk.rotor",
     IR_ANALYSIS_UNBALANCE,
     {{"analysis modes", "analysis unbalance { speeds 1000 rpm .. 3000 rpm step 1000 rpm; }\n"
                         "analysis modes"}}},
    {"static",
     "models/two_disk.rotor",
     IR_ANALYSIS_STATIC,
     {{"analysis modes", "analysis static { supports rigid; }\n"
                         "analysis modes"}}},
    {"frf",
     "models/two_disk.rotor",
     IR_ANALYSIS_FRF,
     {{"analysis modes", "analysis frf { input x(R.D2); output x(R.D1), y(R.D2); "
                         "frequencies 10 Hz .. 60 Hz step 25 Hz; }\n"
                         "analysis modes"}}},
    {"critical_map",
     "models/two_disk.rotor",
     IR_ANALYSIS_CRITICAL_MAP,
     {{"analysis modes", "analysis critical_map { stiffness 1e6 N/m .. 1e8 N/m points 3; }\n"
                         "analysis modes"}}},
    {"stability",
     "models/two_disk.rotor",
     IR_ANALYSIS_STABILITY,
     {{"analysis modes", "analysis stability { cross_coupling 0 N/m .. 2e6 N/m step 1e6 N/m; "
                         "qa 5e5 N/m; modes 4; }\n"
                         "analysis modes"}}},
    {"transient",
     "models/jeffcott_rub.rotor",
     IR_ANALYSIS_TRANSIENT,
     {{"duration 0.5 s", "duration 1 ms"}}},
    {"sweep",
     "models/jeffcott_rub.rotor",
     IR_ANALYSIS_SWEEP,
     {{"200 rad/s .. 500 rad/s step 10 rad/s", "200 rad/s .. 500 rad/s step 150 rad/s"},
      {"settle 100 rev;\n    keep 32 rev;\n    steps_per_rev 128;",
       "settle 1 rev;\n    keep 4 rev;\n    steps_per_rev 16;"}}},
    {"spectrum",
     "models/jeffcott_rub.rotor",
     IR_ANALYSIS_SPECTRUM,
     {{"settle 200 rev;\n    keep 64 rev;\n    steps_per_rev 128;",
       "settle 1 rev;\n    keep 4 rev;\n    steps_per_rev 16;"}}},
    {"waterfall",
     "models/jeffcott_runup.rotor",
     IR_ANALYSIS_WATERFALL,
     {{"runup = 1.5 s", "runup = 10 ms"},
      {"segment 0.2 s", "segment 4 ms"},
      {"hop 0.05 s", "hop 2 ms"}}},
    /* harmonic balance: condensation, continuation, Floquet (runtime/hbm*.c) */
    {"hbm",
     "models/jeffcott_rub_hbm.rotor",
     IR_ANALYSIS_HBM,
     {{"200 rad/s .. 600 rad/s step 10 rad/s;\n    harmonics 5;",
       "280 rad/s .. 300 rad/s step 10 rad/s;\n    harmonics 2;"}}},
    /* a maneuver's matrices, loads and static start (runtime/maneuver.c) */
    {"maneuver",
     "models/maneuver_turn.rotor",
     IR_ANALYSIS_TRANSIENT,
     {{"duration 1.2 s; step 0.2 ms; every 10;", "duration 2 ms; step 0.2 ms; every 1;"}}},
    {"maneuver_modes", "models/maneuver_turn.rotor", IR_ANALYSIS_MODES, {{NULL, NULL}}},
};

/* A compiled case: its model text (the sweep's points compile it again). */
typedef struct prepared {
    const oom_case *c;
    char *path, *dir, *text;
    size_t len;
    ir_model *ir;
    const ir_analysis *a;
} prepared;

/* Replace the one occurrence of from in *text by to. */
static int replace(char **text, size_t *len, const char *from, const char *to)
{
    char *at = strstr(*text, from);
    if (!at || strstr(at + 1, from)) return -1;
    size_t a = (size_t)(at - *text), nf = strlen(from), nt = strlen(to);
    char *out = malloc(*len - nf + nt + 1);
    if (!out) return -1;
    memcpy(out, *text, a);
    memcpy(out + a, to, nt);
    memcpy(out + a + nt, at + nf, *len - a - nf + 1);
    free(*text);
    *text = out;
    *len = *len - nf + nt;
    return 0;
}

static int prepare(prepared *p, const oom_case *c, const char *src, const char *work)
{
    memset(p, 0, sizeof *p);
    p->c = c;
    p->path = path_join(src, c->model);
    p->dir = path_join(work, c->name);
    p->text = front_read_file(p->path, &p->len);
    if (!p->text || make_dirs(p->dir)) return -1;
    for (int i = 0; i < 4 && c->edit[i][0]; i++)
        if (replace(&p->text, &p->len, c->edit[i][0], c->edit[i][1])) {
            fprintf(stderr, "%s: no single '%s' in %s\n", c->name, c->edit[i][0], c->model);
            return -1;
        }
    front_unit u;
    p->ir = front_compile(&u, p->path, p->text, p->len, NULL, 0);
    if (!p->ir) diag_print(&u.diag, stderr);
    front_unit_free(&u);
    for (int k = 0; p->ir && k < p->ir->nanalyses; k++)
        if (p->ir->analyses[k].kind == c->kind) p->a = &p->ir->analyses[k];
    return p->a ? 0 : -1;
}

static void prepared_free(prepared *p)
{
    ir_free(p->ir);
    free(p->path), free(p->dir), free(p->text);
}

static int run_modes(const prepared *p, char *msg, size_t n)
{
    asm_system sys;
    if (asm_build(p->ir, &sys)) return snprintf(msg, n, "out of memory assembling"), -1;
    const ir_analysis *a = p->a;
    double speeds[IR_MAX_ROTORS];
    ir_rotor_speeds(p->ir, a->reference, a->speed, speeds);
    modal_result mr;
    run_info ri = {"modes", p->path, a->reference, NULL};
    int rc = modal_solve(p->ir, &sys, speeds, a->speed < 0 ? -1 : 1, a->nmodes, &mr, msg, n);
    if (rc == 0) rc = mio_write_modes(p->dir, &ri, p->ir, speeds, &mr, msg, n);
    modal_free(&mr);
    asm_free(&sys);
    return rc;
}

static int run_campbell(const prepared *p, char *msg, size_t n)
{
    asm_system sys;
    if (asm_build(p->ir, &sys)) return snprintf(msg, n, "out of memory assembling"), -1;
    const ir_analysis *a = p->a;
    cb_result cb;
    run_info ri = {"campbell", p->path, a->reference, NULL};
    int rc = cb_run(p->ir, &sys, a->reference, a->speed_from, a->speed_to, a->speed_step, a->nmodes,
                    NULL, NULL, &cb, msg, n);
    if (rc == 0) rc = mio_write_campbell(p->dir, &ri, p->ir, &cb, msg, n);
    cb_free(&cb);
    asm_free(&sys);
    return rc;
}

/* A sweep point's model: the case's text compiled with the value set, as
   compiler/session/session_sweep.c does; its allocations are the front
   end's, not refused. */
static ir_model *point_model(void *arg, double value, char *err, size_t errsize)
{
    const prepared *p = arg;
    const signed char *d = p->a->vary_dim;
    param_override ov = {.name = p->a->vary, .value = value, .dim = {d[0], d[1], d[2], d[3]}};
    fail_exempt = 1;
    front_unit u;
    ir_model *ir = front_compile(&u, p->path, p->text, p->len, &ov, 1);
    front_unit_free(&u);
    fail_exempt = 0;
    if (!ir) snprintf(err, errsize, "the point's model does not compile");
    return ir;
}

static int run_sweep(const prepared *p, const an_context *cx, char *msg, size_t n)
{
    sw_summary sum;
    int rc = sw_run(p->ir, (int)(p->a - p->ir->analyses), point_model, (void *)p, cx, &sum, msg, n);
    if (rc == 0 && sum.failed) snprintf(msg, n, "point %d: %s", sum.first_failed, sum.first_error);
    return rc || sum.failed ? -1 : 0;
}

/* The case's analysis, as the session runs it.  0, or −1 with a message. */
static int run_analysis(const prepared *p, char *msg, size_t n)
{
    an_context cx = {.dir = p->dir, .model_path = p->path, .threads = 1};
    tr_summary ts;
    ssp_result sr;
    wf_result wr;
    int rc = -1;
    switch (p->c->kind) {
    case IR_ANALYSIS_MODES: return run_modes(p, msg, n);
    case IR_ANALYSIS_CAMPBELL: return run_campbell(p, msg, n);
    case IR_ANALYSIS_UNBALANCE: return ub_run(p->ir, p->a, &cx, msg, n);
    case IR_ANALYSIS_STATIC: return sta_run(p->ir, p->a, &cx, NULL, msg, n);
    case IR_ANALYSIS_FRF: return frf_run(p->ir, p->a, &cx, NULL, msg, n);
    case IR_ANALYSIS_CRITICAL_MAP: return ucs_run(p->ir, p->a, &cx, NULL, msg, n);
    case IR_ANALYSIS_STABILITY: return l1_run(p->ir, p->a, &cx, NULL, msg, n);
    case IR_ANALYSIS_HBM: return hbr_run(p->ir, p->a, &cx, NULL, msg, n);
    case IR_ANALYSIS_TRANSIENT: return tr_run(p->ir, p->a, &cx, &ts, msg, n);
    case IR_ANALYSIS_SWEEP:
    case IR_ANALYSIS_BIFURCATION: return run_sweep(p, &cx, msg, n);
    case IR_ANALYSIS_SPECTRUM:
        rc = ssp_run(p->ir, p->a, &cx, &sr, msg, n);
        ssp_result_free(&sr);
        break;
    case IR_ANALYSIS_WATERFALL:
        rc = wf_run(p->ir, p->a, &cx, &wr, msg, n);
        wf_result_free(&wr);
        break;
    }
    return rc;
}

/* --- the runs ---------------------------------------------------------------------- */

typedef struct outcome {
    int failed;
    char msg[1024];
    long refused, leaked;
    snapshot files;
} outcome;

/* One run into an emptied folder with the allocator armed as set in `fail_al`. */
static void run_once(const prepared *p, outcome *o)
{
    empty_dir(p->dir);
    snprintf(running, sizeof running, "%s, allocation %ld refused%s", p->c->name, fail_al.fail_at,
             fail_al.fail_rest ? " and after" : "");
    o->msg[0] = '\0';
    long live = fail_al.live;
    fail_al.calls = fail_al.refused = 0;
    __atomic_store_n(&fail_al.armed, 1, __ATOMIC_SEQ_CST);
    o->failed = run_analysis(p, o->msg, sizeof o->msg) != 0;
    __atomic_store_n(&fail_al.armed, 0, __ATOMIC_SEQ_CST);
    o->refused = fail_al.refused;
    o->leaked = fail_al.live - live;
    snapshot_take(&o->files, p->dir);
}

/* Did the run end as it must (the header)?  A run that succeeded without
   its key file (snapshot_same 2) did not: its folder is unclaimed. */
static int as_it_must(const outcome *o, const outcome *base)
{
    if (o->refused > 0 && o->failed)
        return strstr(o->msg, "out of memory") && !looks_complete(&o->files);
    return o->failed ? 0 : snapshot_same(&base->files, &o->files) == 1;
}

static void report(const prepared *p, const outcome *o, int ok)
{
    const char *why = ok                                 ? ""
                      : !o->failed                       ? ", not the first run's files"
                      : !strstr(o->msg, "out of memory") ? ", no \"out of memory\" in the message"
                                                         : ", a result that looks complete";
    fprintf(stderr, "%s, allocation %ld refused%s: %s (%s), %ld blocks leaked, %d files%s\n",
            p->c->name, fail_al.fail_at, fail_al.fail_rest ? " and after" : "",
            o->failed ? "failed" : "succeeded", o->msg, o->leaked, o->files.n, why);
}

/* Every failure point of one case; returns how many runs were made. */
static long run_case(const prepared *p)
{
    outcome base, o;
    fail_al.fail_at = 0;
    run_once(p, &base); /* warm: the C library's and FFTW's first-use allocations */
    snapshot_free(&base.files);
    run_once(p, &base);
    long total = fail_al.calls;
    CHECK(!base.failed && base.refused == 0 && base.leaked == 0 && total > 0);
    if (base.failed) fprintf(stderr, "%s: %s\n", p->c->name, base.msg);
    long runs = 0, failures_before = test_failures;
    for (int rest = 0; rest <= 1; rest++)
        for (long n = 1; n <= total + 1 && test_failures - failures_before < 5; n++) {
            fail_al.fail_at = n;
            fail_al.fail_rest = rest;
            run_once(p, &o);
            runs++;
            int ok = as_it_must(&o, &base);
            CHECK(ok && o.leaked == 0);
            if (!ok || o.leaked) report(p, &o, ok);
            snapshot_free(&o.files);
        }
    fail_al.fail_at = 0;
    printf("  %-10s %5ld allocations, %ld runs\n", p->c->name, total, runs);
    snapshot_free(&base.files);
    return runs;
}

/* Is malloc this program's?  Not under valgrind unless it is told
   --soname-synonyms=somalloc=nouserintercepts. */
static int interposed(void)
{
    void *(*volatile alloc)(size_t) = malloc; /* not a malloc the compiler may drop */
    fail_al.calls = 0;
    fail_al.armed = 1;
    void *p = alloc(16);
    fail_al.armed = 0;
    free(p);
    return fail_al.calls == 1;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
    static char out[BUFSIZ]; /* stdout's buffer is not one of a run's blocks */
    setvbuf(stdout, out, _IOLBF, sizeof out);
    if (argc != 3) {
        fprintf(stderr, "usage: test_runtime_oom SOURCE_FOLDER WORK_FOLDER\n");
        return 2;
    }
    if (!interposed()) {
        printf("runtime_oom: skipped: malloc is not this program's (valgrind?)\n");
        return 77;
    }
    fail_alloc_exempt_libraries();
    fftw_malloc_next = (void *(*)(size_t))dlsym(RTLD_NEXT, "fftw_malloc");
    if (!fftw_malloc_next) return 2;
    signal(SIGSEGV, on_crash), signal(SIGABRT, on_crash), signal(SIGBUS, on_crash);
    double t0 = now_s();
    long runs = 0;
    int ncases = (int)(sizeof cases / sizeof cases[0]);
    for (int i = 0; i < ncases; i++) {
        prepared p;
        int ok = prepare(&p, &cases[i], argv[1], argv[2]) == 0;
        CHECK(ok);
        if (ok) runs += run_case(&p);
        prepared_free(&p);
    }
    printf("runtime_oom: %d analyses, %ld runs with an allocation refused or not, in %.1f s\n",
           ncases, runs, now_s() - t0);
    return test_report("runtime_oom");
}

#else

int main(void)
{
    printf("runtime_oom: skipped: malloc cannot be interposed in this build (a sanitizer, or not "
           "glibc)\n");
    return 77;
}

#endif
