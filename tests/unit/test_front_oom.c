/*
 * test_front_oom.c — running out of memory in the front end is an error,
 * not a crash.  Each model is compiled (front_compile, from its text) once
 * to count the allocations it makes, K; then again for N = 1 .. K + 1 with
 * the N-th allocation refused — only that one, and then that one and every
 * later one.  The models: a few with a value set from outside (below); one
 * longer than a block of the tree's arena, so that the scanner's copy of
 * the text needs a block of its own; and every one named on the command
 * line (tests/CMakeLists.txt: the bundled, golden and bad models).
 *
 * A run in which an allocation was refused must fail (no IR) with
 * "PATH: error: out of memory" among its diagnostics, printed while
 * allocations are still refused; one in which none was must end as the
 * first compile did.  Every run must free all it allocated.
 *
 * The allocator is tests/support/fail_alloc.h's.  Where it cannot work (a
 * sanitizer build, a C library other than glibc) the test is skipped
 * (exit 77, which tests/CMakeLists.txt declares as its SKIP_RETURN_CODE).
 */
#include "tests/support/fail_alloc.h"

#include "tests/support/testlib.h"

#include "compiler/front.h"

#include <stdlib.h>
#include <string.h>

#ifdef FAIL_ALLOC

/* --- the runs --------------------------------------------------------------- */

/* Models compiled with a value set from outside (`--set`), from the
   source folder; they must compile. */
static const struct {
    const char *model;
    param_override set;
} with_set[] = {
    {"models/rolling_rotor.rotor",
     {.name = "gap", .value = 5e-6, .dim = {1, 0, 0, 0}}}, /* a param */
    {"tests/codegen/params.rotor",
     {.name = "P.speed", .value = 2500 * 3.141592653589793 / 30, .dim = {0, 0, -1, 1}}},
    {"tests/codegen/params.rotor",
     {.name = "BA.k", .value = 5e5, .dim = {0, 0, 0, 0}, .si = 1}}, /* a field, in SI */
};

static char printed[1 << 16]; /* what one run's diag_print wrote */
static FILE *print_to;        /* opened once, unbuffered: printing allocates nothing */

typedef struct outcome {
    int compiled; /* an IR came back */
    long refused; /* allocations refused while compiling */
    long leaked;  /* blocks not freed by the end */
} outcome;

/* One compile with the allocator armed as set in `fail_al`; prints the
   diagnostics into `printed` before disarming it. */
static outcome compile_once(const char *path, const char *text, size_t len,
                            const param_override *set)
{
    outcome o;
    long live = fail_al.live;
    fail_al.calls = fail_al.refused = 0;
    fail_al.armed = 1;
    front_unit u;
    ir_model *ir = front_compile(&u, path, text, len, set, set ? 1 : 0);
    o.compiled = ir != NULL;
    o.refused = fail_al.refused;
    rewind(print_to);
    diag_print(&u.diag, print_to);
    fputc('\0', print_to);
    ir_free(ir);
    front_unit_free(&u);
    fail_al.armed = 0;
    o.leaked = fail_al.live - live;
    return o;
}

/* Every failure point of one model text (named path in messages); returns
   how many runs were made.  *compiled: whether it compiles with all the
   memory it asks for. */
static long run_text(const char *path, const char *text, size_t len, const param_override *set,
                     int *compiled)
{
    char want[1100];
    snprintf(want, sizeof want, "%s: error: out of memory\n", path);

    fail_al.fail_at = 0;
    outcome base = compile_once(path, text, len, set);
    long total = fail_al.calls;
    CHECK(base.refused == 0 && base.leaked == 0 && total > 0);
    *compiled = base.compiled;
    long runs = 0, failures_before = test_failures;
    for (int rest = 0; rest <= 1; rest++)
        for (long n = 1; n <= total + 1 && test_failures - failures_before < 5; n++) {
            fail_al.fail_at = n;
            fail_al.fail_rest = rest;
            outcome o = compile_once(path, text, len, set);
            runs++;
            int ok = o.refused > 0 ? !o.compiled && strstr(printed, want) != NULL
                                   : o.compiled == base.compiled && !strstr(printed, want);
            CHECK(ok && o.leaked == 0);
            if (!ok || o.leaked)
                fprintf(stderr, "%s, allocation %ld refused%s: %s, %ld blocks leaked:\n%s", path, n,
                        rest ? " and after" : "", o.compiled ? "compiled" : "failed", o.leaked,
                        printed);
        }
    fail_al.fail_at = 0;
    return runs;
}

/* run_text on the model in a file. */
static long run_model(const char *path, const param_override *set, int *compiled)
{
    size_t len;
    char *text = front_read_file(path, &len);
    CHECK(text != NULL);
    *compiled = 0;
    if (!text) return 0;
    long runs = run_text(path, text, len, set, compiled);
    free(text);
    return runs;
}

/* A model longer than one block of the tree's arena (64 KiB): the scanner's
   copy of the text, and the tree, then need blocks of their own. */
static long run_long_model(const char *src, int *compiled)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/models/jeffcott.rotor", src);
    size_t len;
    char *model = front_read_file(path, &len);
    CHECK(model != NULL);
    *compiled = 0;
    if (!model) return 0;
    enum { LINES = 2000 };
    static const char line[] = "param p%04d = %d mm; # and a comment to make the file longer\n";
    size_t cap = len + LINES * (sizeof line + 8), at = len; /* %04d, %d: 4 digits at most */
    char *text = malloc(cap);
    CHECK(text != NULL);
    if (text) {
        memcpy(text, model, len);
        for (int i = 0; i < LINES; i++) at += (size_t)snprintf(text + at, cap - at, line, i, i);
    }
    long runs = text ? run_text("long.rotor", text, at, NULL, compiled) : 0;
    free(text);
    free(model);
    return runs;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: test_front_oom SOURCE_FOLDER [MODEL.rotor]...\n");
        return 2;
    }
    print_to = fmemopen(printed, sizeof printed, "w");
    if (!print_to) return 2;
    setvbuf(print_to, NULL, _IONBF, 0);
    long runs = 0;
    int compiled, ncompiled = 0;
    for (size_t i = 0; i < sizeof with_set / sizeof with_set[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", argv[1], with_set[i].model);
        runs += run_model(path, &with_set[i].set, &compiled);
        CHECK(compiled);
    }
    runs += run_long_model(argv[1], &compiled);
    CHECK(compiled);
    for (int i = 2; i < argc; i++) {
        runs += run_model(argv[i], NULL, &compiled);
        ncompiled += compiled;
    }
    printf("front_oom: %d models (%d of them valid), %d with a value set and a long one: %ld runs "
           "with an allocation refused or not\n",
           argc - 2, ncompiled, (int)(sizeof with_set / sizeof with_set[0]), runs);
    fclose(print_to);
    return test_report("front_oom");
}

#else

int main(void)
{
    printf("front_oom: skipped: malloc cannot be interposed in this build (a sanitizer, or not "
           "glibc)\n");
    return 77;
}

#endif
