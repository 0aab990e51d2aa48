/*
 * test_sweep.c — sweeps: the steady states they measure, and the run's
 * bookkeeping.
 *
 * 1. Below the rub's engagement, a linear Jeffcott rotor's RMS (eq. 18 of
 *    the synchronous-impact paper: sqrt(mean((x−x̄)² + (y−ȳ)²))) of its
 *    circular forward orbit equals the orbit radius: the unbalance
 *    response m e Ω² / |k − m Ω² + i c Ω| in closed form, within 0.5 %;
 *    the peak-to-peak is twice it; the Poincaré section is one point
 *    (period-1) and the rub force is zero.
 * 2. A sweep on two threads writes the same files, byte for byte, as on
 *    one thread.
 * 3. An interrupted sweep (its partial tables cut after 4 of 8 points, with
 *    Poincaré rows of a 5th point written before the crash) resumes to the
 *    same files as an uninterrupted run.
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/sweep.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *sweep_model =
    "rigid JR { speed 250 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  unbalance 200 g*mm; station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\nbearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; "
    "}\n"
    "rub R1 at JR.C { clearance 0.1 mm; stiffness 1e7 N/m; friction 0.1; radius 50 mm; }\n"
    "analysis sweep { vary JR.speed over 200 rad/s .. 340 rad/s step 20 rad/s;\n"
    "  settle 60 rev; keep 16 rev; steps_per_rev 128;\n"
    "  measure rms(JR.C), pp(JR.C), maxforce(R1), poincare(JR.C); }\n";

static ir_model *make(void *ctx, double value, char *err, size_t errsize)
{
    (void)ctx;
    param_override ov = {"JR.speed", value, {0, 0, -1, 1}, 0};
    front_unit u;
    ir_model *ir = front_compile(&u, "sweep.rotor", sweep_model, strlen(sweep_model), &ov, 1);
    if (!ir) snprintf(err, errsize, "%s", u.diag.n ? u.diag.entries[0].msg : "compile failed");
    front_unit_free(&u);
    return ir;
}

static void linear_points(void)
{
    const double m = 10, k = 1e6, c = 200, me = 2e-4;
    ir_model *ir = make(NULL, 0, NULL, 0);
    ir_analysis *a = &ir->analyses[0];
    double speeds[3] = {200, 240, 280}; /* 280 rad/s: radius 70 um, inside the 0.1 mm clearance */
    for (int i = 0; i < 3; i++) {
        ir_model *p = make(NULL, speeds[i], NULL, 0);
        double v[8], px[16], py[16];
        cls_result cls;
        char err[256];
        CHECK(sw_point(p, &p->analyses[0], v, px, py, &cls, err, sizeof err) == 0);
        double W = speeds[i], r = me * W * W / hypot(k - m * W * W, c * W);
        printf("%.0f rad/s: rms %.6e, closed form %.6e m, pp %.6e, rub %.3g N, %s\n", W, v[0], r,
               v[1], v[2], cls_name(cls.kind));
        CHECK_CLOSE(v[0], r, 0.005);
        CHECK_CLOSE(v[1], 2 * r, 0.01);
        CHECK(v[2] == 0);
        CHECK(cls.kind == CLS_PERIODIC && cls.period == 1);
        ir_free(p);
    }
    (void)a;
    ir_free(ir);
}

static char *slurp(const char *path)
{
    size_t n;
    char *s = front_read_file(path, &n);
    return s ? s : strdup("");
}

static int same_file(const char *a, const char *b)
{
    char *x = slurp(a), *y = slurp(b);
    int same = strcmp(x, y) == 0 && strlen(x) > 0;
    free(x);
    free(y);
    return same;
}

static int run_in(const char *dir, int threads, int resume, sw_summary *s)
{
    ir_model *ir = make(NULL, 0, NULL, 0);
    an_context cx = {dir, "sweep.rotor", 0, NULL, 0, threads, resume, NULL, 0};
    char err[256];
    int rc = sw_run(ir, 0, make, NULL, &cx, s, err, sizeof err);
    if (rc) fprintf(stderr, "sweep: %s\n", err);
    ir_free(ir);
    return rc;
}

/* Keep the first `rows` data lines of a CSV (plus the header). */
static void cut(const char *from, const char *to, int rows, const char *extra)
{
    FILE *in = fopen(from, "r"), *out = fopen(to, "w");
    char line[4096];
    int n = -1;
    while (in && out && fgets(line, sizeof line, in) && n < rows) {
        fputs(line, out);
        n++;
    }
    if (out && extra) fputs(extra, out); /* a later point's row, written before a crash */
    if (in) fclose(in);
    if (out) fclose(out);
}

static void bookkeeping(void)
{
    char base[] = "/tmp/whirl_sweep_XXXXXX";
    CHECK(mkdtemp(base) != NULL);
    char d1[256], d2[256], d3[256], p[512], q[512];
    snprintf(d1, sizeof d1, "%s/serial", base);
    snprintf(d2, sizeof d2, "%s/parallel", base);
    snprintf(d3, sizeof d3, "%s/resumed", base);
    sw_summary s1, s2, s3;
    CHECK(run_in(d1, 1, 0, &s1) == 0 && s1.failed == 0);
    CHECK(run_in(d2, 2, 0, &s2) == 0 && s2.failed == 0);
    static const char *files[] = {"sweep.csv", "poincare.csv"};
    for (int i = 0; i < 2; i++) {
        snprintf(p, sizeof p, "%s/%s", d1, files[i]);
        snprintf(q, sizeof q, "%s/%s", d2, files[i]);
        CHECK(same_file(p, q));
    }
    /* an interrupted run: 4 complete points, and Poincaré rows of the 5th */
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "mkdir -p %s", d3);
    CHECK(system(cmd) == 0);
    snprintf(p, sizeof p, "%s/sweep.csv", d1);
    snprintf(q, sizeof q, "%s/sweep.csv.partial", d3);
    cut(p, q, 4, NULL);
    snprintf(p, sizeof p, "%s/poincare.csv", d1);
    snprintf(q, sizeof q, "%s/poincare.csv.partial", d3);
    cut(p, q, 4 * 16, "4,280,0,1,1\n4,280,1,");
    /* without the interrupted run's key (model and settings) it is refused */
    CHECK(run_in(d3, 2, 1, &s3) != 0);
    snprintf(cmd, sizeof cmd, "cp %s/sweep.key %s/", d1, d3);
    CHECK(system(cmd) == 0);
    CHECK(run_in(d3, 2, 1, &s3) == 0);
    /* the resumed run counts the points it took over */
    CHECK(s3.resumed == 4 && s3.computed == s1.points - 4);
    for (int k = 0; k < 4; k++) CHECK(s3.classes[k] == s1.classes[k]);
    for (int i = 0; i < 2; i++) {
        snprintf(p, sizeof p, "%s/%s", d1, files[i]);
        snprintf(q, sizeof q, "%s/%s", d3, files[i]);
        CHECK(same_file(p, q));
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s", base);
    CHECK(system(cmd) == 0);
}

int main(void)
{
    linear_points();
    bookkeeping();
    return test_report("sweep");
}
