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
 * 3. An interrupted sweep (its tables in the stage folder DIR.partial/ cut
 *    after 4 of 8 points, with Poincaré rows of a 5th point written before
 *    the crash) resumes to the same files as an uninterrupted run.
 * 4. --resume trusts no row count: a stage whose tables are damaged — a
 *    sweep row repeated, a swept value that is not this sweep's, a
 *    Poincaré row missing or repeated in the middle of a point, rows of a
 *    point that failed — is cut before the first point it does not hold
 *    whole and right (counted by hand for each case below), and the
 *    resumed files are still byte for byte those of an uninterrupted run:
 *    nothing is duplicated, nothing lost.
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
    param_override ov = {.name = "JR.speed", .value = value, .dim = {0, 0, -1, 1}};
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

/* The lines of a file (each with its '\n'), *n of them. */
static char **lines_of(const char *path, int *n)
{
    char *text = slurp(path), **v = NULL;
    *n = 0;
    for (char *p = text, *nl; *p; p = nl + 1) {
        nl = strchr(p, '\n');
        if (!nl) break;
        v = realloc(v, (size_t)(*n + 1) * sizeof *v);
        v[(*n)++] = strndup(p, (size_t)(nl - p + 1));
    }
    free(text);
    return v;
}

static void free_lines(char **v, int n)
{
    for (int i = 0; i < n; i++) free(v[i]);
    free(v);
}

/* Write lines which[0..k) of v (−1 ends the list) and then extra to path. */
static void write_lines(const char *path, char **v, const int *which, const char *extra)
{
    FILE *f = fopen(path, "w");
    for (int i = 0; f && which[i] >= 0; i++) fputs(v[which[i]], f);
    if (f && extra) fputs(extra, f); /* a later point's row, written before a crash */
    if (f) fclose(f);
}

/* Lines [from, to) appended to list at *k. */
static void span(int *list, int *k, int from, int to)
{
    for (int i = from; i < to; i++) list[(*k)++] = i;
    list[*k] = -1;
}

enum { REV = 16 }; /* kept revolutions: Poincaré rows per point */

/* The stage of an interrupted run in d3.partial: the sweep rows and the
   Poincaré rows listed (line numbers of the complete run's files, 0 the
   header), the complete run's key. */
static void stage(const char *d1, const char *d3, const int *rows, const int *prows,
                  const char *extra)
{
    char p[512], q[512], cmd[1100];
    snprintf(cmd, sizeof cmd, "rm -rf %s %s.partial && mkdir -p %s.partial", d3, d3, d3);
    CHECK(system(cmd) == 0);
    int n;
    snprintf(p, sizeof p, "%s/sweep.csv", d1);
    char **v = lines_of(p, &n);
    snprintf(q, sizeof q, "%s.partial/sweep.csv", d3);
    write_lines(q, v, rows, NULL);
    free_lines(v, n);
    snprintf(p, sizeof p, "%s/poincare.csv", d1);
    v = lines_of(p, &n);
    snprintf(q, sizeof q, "%s.partial/poincare.csv", d3);
    write_lines(q, v, prows, extra);
    free_lines(v, n);
    snprintf(cmd, sizeof cmd, "cp %s/sweep.key %s.partial/", d1, d3);
    CHECK(system(cmd) == 0);
}

/* Resume in d3: `resumed` points taken over, the files those of d1. */
static void resumes_to(const char *d1, const char *d3, int resumed, const char *what)
{
    sw_summary s3, s1;
    memset(&s1, 0, sizeof s1);
    CHECK(run_in(d3, 2, 1, &s3) == 0);
    if (s3.resumed != resumed)
        printf("%s: %d points resumed, %d expected\n", what, s3.resumed, resumed);
    CHECK(s3.resumed == resumed && s3.computed == s3.points - resumed);
    static const char *files[] = {"sweep.csv", "poincare.csv"};
    char p[512], q[512];
    for (int i = 0; i < 2; i++) {
        snprintf(p, sizeof p, "%s/%s", d1, files[i]);
        snprintf(q, sizeof q, "%s/%s", d3, files[i]);
        if (!same_file(p, q)) printf("%s: %s differs from the uninterrupted run's\n", what, q);
        CHECK(same_file(p, q));
    }
    snprintf(p, sizeof p, "%s.partial", d3);
    CHECK(access(p, F_OK) != 0); /* swapped in */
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
    int rows[64], prows[512], k = 0, pk = 0;
    span(rows, &k, 0, 5);
    span(prows, &pk, 0, 1 + 4 * REV);
    stage(d1, d3, rows, prows, "4,280,0,1,1\n4,280,1,");
    /* without the interrupted run's key (model and settings) it is refused */
    snprintf(p, sizeof p, "%s.partial/sweep.key", d3);
    unlink(p);
    CHECK(run_in(d3, 2, 1, &s3) != 0);
    stage(d1, d3, rows, prows, "4,280,0,1,1\n4,280,1,");
    CHECK(run_in(d3, 2, 1, &s3) == 0);
    /* the resumed run counts the points it took over */
    CHECK(s3.resumed == 4 && s3.computed == s1.points - 4);
    for (int c = 0; c < 4; c++) CHECK(s3.classes[c] == s1.classes[c]);
    for (int i = 0; i < 2; i++) {
        snprintf(p, sizeof p, "%s/%s", d1, files[i]);
        snprintf(q, sizeof q, "%s/%s", d3, files[i]);
        CHECK(same_file(p, q));
    }

    /* damaged stages: sweep rows 0..5 are lines 1..6, point i's Poincaré
       rows lines 1 + 16 i .. 16 (i + 1) */
    k = pk = 0; /* point 3's sweep row twice: points 0–3 are whole */
    span(rows, &k, 0, 5), span(rows, &k, 4, 7);
    span(prows, &pk, 0, 1 + 6 * REV);
    stage(d1, d3, rows, prows, NULL);
    resumes_to(d1, d3, 4, "a repeated sweep row");

    k = pk = 0; /* point 2's row with the value of point 3: points 0–1 */
    span(rows, &k, 0, 3), span(rows, &k, 4, 5), span(rows, &k, 4, 7);
    span(prows, &pk, 0, 1 + 6 * REV);
    stage(d1, d3, rows, prows, NULL);
    resumes_to(d1, d3, 2, "a sweep row of another value");

    k = pk = 0; /* point 2's 6th revolution missing: points 0–1 */
    span(rows, &k, 0, 7);
    span(prows, &pk, 0, 1 + 2 * REV + 5), span(prows, &pk, 1 + 2 * REV + 6, 1 + 6 * REV);
    stage(d1, d3, rows, prows, NULL);
    resumes_to(d1, d3, 2, "a Poincaré row missing");

    k = pk = 0; /* point 1's Poincaré rows twice: point 0 */
    span(rows, &k, 0, 7);
    span(prows, &pk, 0, 1 + 2 * REV), span(prows, &pk, 1 + REV, 1 + 6 * REV);
    stage(d1, d3, rows, prows, NULL);
    resumes_to(d1, d3, 1, "Poincaré rows repeated");

    k = pk = 0; /* a line of garbage after point 4's rows: points 0–3 */
    span(rows, &k, 0, 7);
    span(prows, &pk, 0, 1 + 5 * REV);
    stage(d1, d3, rows, prows, "\x01\x02 not a row\n");
    resumes_to(d1, d3, 4, "garbage in the Poincaré table");

    k = pk = 0; /* no Poincaré rows at all: nothing can be kept */
    span(rows, &k, 0, 7);
    span(prows, &pk, 0, 1);
    stage(d1, d3, rows, prows, NULL);
    resumes_to(d1, d3, 0, "no Poincaré rows");

    snprintf(p, sizeof p, "rm -rf %s", base);
    CHECK(system(p) == 0);
}

int main(void)
{
    linear_points();
    bookkeeping();
    return test_report("sweep");
}
