/*
 * testlib.h — tiny test helpers: checks that count failures, and compiling
 * a model from text for the validation tests.
 */
#ifndef WHIRL_TESTLIB_H
#define WHIRL_TESTLIB_H

#include "compiler/ir/ir.h"
#include "runtime/assemble.h"
#include "runtime/modal.h"

#include <math.h>
#include <stdio.h>

extern int test_failures;
extern int test_checks;

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        test_checks++;                                                                             \
        if (!(cond)) {                                                                             \
            test_failures++;                                                                       \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);               \
        }                                                                                          \
    } while (0)

/* |got − want| ≤ rel·|want| (+ abs), printing both on failure. */
#define CHECK_CLOSE(got, want, rel) test_close(__FILE__, __LINE__, #got, (got), (want), (rel), 0.0)
#define CHECK_NEAR(got, want, abs_tol)                                                             \
    test_close(__FILE__, __LINE__, #got, (got), (want), 0.0, (abs_tol))

void test_close(const char *file, int line, const char *what, double got, double want, double rel,
                double abs_tol);

/* Compile model text; on errors print them and return NULL. */
ir_model *test_compile(const char *text);
/* Compile model text expected to fail; returns the diagnostics printed. */
char *test_compile_errors(const char *text);

/* Modes of a compiled model with every rotor at `speeds` scaled from the
   reference: reference rotor at speed w (rad/s). Aborts on failure. */
void test_modes(const ir_model *ir, double w, int nmodes, modal_result *out);

/* Summary line and exit code for main(): 1 if a check failed or if no
   check ran at all, else 0. */
int test_report(const char *name);

#endif
