/*
 * test_divergence.c — a response that grows without bound is named, and a
 * real step failure keeps its step advice; the two are told apart.
 *
 * 1. Dry-friction whip (tests/codegen/rub_whip.rotor, which says why it is
 *    unstable): the orbit at the rub grows by about 1.4 every 2 ms.  The run
 *    must stop once a displacement at the rub passes NMK_DIVERGE = 100 × its
 *    0.05 mm clearance, saying "the response diverges", naming the rub and
 *    the whip, and not "reduce the step".  Halving the step must stop it at
 *    the same time, within the growth of one step or two (it is the motion,
 *    not the step, that fails).
 *    RK4 (the same 20 us step) and DP5(4) (its own steps, rtol 1e-6) must
 *    stop on the same bound, at the time Newmark does within 0.1 ms (the
 *    orbit grows by 1.4 in 2 ms: 0.1 ms is under 2 % of growth), with the
 *    same words; before, both ran to the end with "completed" and an orbit
 *    of 16.2 mm, 324 × the clearance.
 * 2. Too stiff a contact for the step (tests/codegen/newton_fails.rotor):
 *    Newton fails on the first step in contact, with the displacement at
 *    the clearance, far below the bound: "reduce the step", not
 *    "diverges".
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/transient.h"

#include <stdlib.h>
#include <string.h>

static int ignore(void *ctx, const double *row, int ncols)
{
    (void)ctx, (void)row, (void)ncols;
    return 0;
}

/* Run the model file's transient (step h if > 0); its message into err. */
static int run_with(const char *path, double h, int method, char *err, size_t errsize,
                    double *t_end)
{
    size_t n;
    char *text = front_read_file(path, &n);
    if (!text) return snprintf(err, errsize, "cannot read %s", path), -2;
    front_unit u;
    ir_model *ir = front_compile(&u, path, text, n, NULL, 0);
    int rc = -2;
    if (ir) {
        ir_analysis *a = &ir->analyses[0];
        if (h > 0) a->step = h;
        if (method >= 0) a->method = (ir_method)method;
        if (method == IR_DP54) a->rtol = 1e-6, a->atol = 1e-9;
        tr_summary sum;
        rc = tr_simulate(ir, a, 0, ignore, NULL, &sum, err, errsize);
        *t_end = sum.t_end;
    }
    front_unit_free(&u);
    ir_free(ir);
    free(text);
    return rc;
}

static int run(const char *path, double h, char *err, size_t errsize, double *t_end)
{
    return run_with(path, h, -1, err, errsize, t_end);
}

int main(int argc, char **argv)
{
    const char *src = argc > 1 ? argv[1] : ".";
    char path[512], err[1024];
    double t1 = 0, t2 = 0;
    snprintf(path, sizeof path, "%s/tests/codegen/rub_whip.rotor", src);
    CHECK(run(path, 0, err, sizeof err, &t1) == -1);
    printf("whip: %s\n", err);
    CHECK(strstr(err, "the response diverges at t = ") != NULL);
    CHECK(strstr(err, "the motion is unstable at this speed") != NULL);
    CHECK(strstr(err, "dry-friction whip") != NULL);
    CHECK(strstr(err, "element 'R1'") != NULL);
    CHECK(strstr(err, "reduce the step") == NULL);
    CHECK(run(path, 10e-6, err, sizeof err, &t2) == -1);
    CHECK(strstr(err, "the response diverges at t = ") != NULL);
    CHECK_NEAR(t2, t1, 40e-6);
    CHECK(t1 > 0.03 && t1 < 0.05);
    for (int m = IR_RK4; m <= IR_DP54; m++) {
        double tm = 0;
        CHECK(run_with(path, 0, m, err, sizeof err, &tm) == -1);
        printf("whip, %s: %s\n", ir_method_name((ir_method)m), err);
        CHECK(strstr(err, "the response diverges at t = ") != NULL);
        CHECK(strstr(err, "dry-friction whip") != NULL);
        CHECK(strstr(err, "element 'R1'") != NULL);
        CHECK(strstr(err, "reduce the step") == NULL);
        CHECK_NEAR(tm, t1, 100e-6);
    }

    snprintf(path, sizeof path, "%s/tests/codegen/newton_fails.rotor", src);
    CHECK(run(path, 0, err, sizeof err, &t1) == -1);
    printf("stiff contact: %s\n", err);
    CHECK(strstr(err, "Newton's method did not converge") != NULL);
    CHECK(strstr(err, "reduce the step") != NULL);
    CHECK(strstr(err, "diverges") == NULL);
    return test_report("divergence");
}
