/*
 * testlib.c — helpers for the test programs.
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"

#include <stdlib.h>
#include <string.h>

int test_failures = 0;
int test_checks = 0;

void test_close(const char *file, int line, const char *what, double got, double want, double rel,
                double abs_tol)
{
    test_checks++;
    double tol = rel * fabs(want) + abs_tol;
    if (!(fabs(got - want) <= tol)) {
        test_failures++;
        fprintf(stderr, "%s:%d: %s = %.12g, expected %.12g (tolerance %.3g, off by %.3g)\n", file,
                line, what, got, want, tol, fabs(got - want));
    }
}

ir_model *test_compile(const char *text)
{
    front_unit u;
    ir_model *ir = front_compile(&u, "test.rotor", text, strlen(text), NULL, 0);
    if (!ir || u.diag.nwarnings) diag_print(&u.diag, stderr);
    front_unit_free(&u);
    if (!ir) {
        fprintf(stderr, "test model failed to compile:\n%s\n", text);
        exit(2);
    }
    return ir;
}

char *test_compile_errors(const char *text)
{
    front_unit u;
    ir_model *ir = front_compile(&u, "test.rotor", text, strlen(text), NULL, 0);
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    diag_print(&u.diag, f);
    fclose(f);
    ir_free(ir);
    front_unit_free(&u);
    return buf;
}

void test_modes(const ir_model *ir, double w, int nmodes, modal_result *out)
{
    asm_system sys;
    if (asm_build(ir, &sys)) exit(2);
    double speeds[16];
    ir_rotor_speeds(ir, ir->reference, w, speeds);
    char err[256];
    if (modal_solve(ir, &sys, speeds, w < 0 ? -1 : 1, nmodes, out, err, sizeof err)) {
        fprintf(stderr, "modal analysis failed: %s\n", err);
        exit(2);
    }
    asm_free(&sys);
}

int test_report(const char *name)
{
    if (test_checks == 0) { /* a test that checked nothing proves nothing */
        fprintf(stderr, "%s: FAILED: no check was run\n", name);
        return 1;
    }
    if (test_failures)
        fprintf(stderr, "%s: %d of %d checks FAILED\n", name, test_failures, test_checks);
    else
        printf("%s: all %d checks passed\n", name, test_checks);
    return test_failures ? 1 : 0;
}
