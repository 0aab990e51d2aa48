/*
 * test_classify.c — classification of Poincaré points: period-1, -2 and -5
 * orbits with noise of 1e-6·R, quasi-periodic sections (an ellipse advanced
 * by the golden angle, a distorted closed curve traversed non-uniformly, a
 * clockwise one), chaotic data (Hénon attractor, logistic map r = 4 as
 * (x_i, x_{i+1})), each for n = 64, 128 and 512; too few points, the
 * tolerance argument, a noisy section, a thick band rotating in order and an
 * orbit longer than max_period.
 */
#include "tests/support/testlib.h"
#include "runtime/drive/classify.h"

#include <string.h>

#define NMAX       512
#define MAX_PERIOD 8

static double X[NMAX], Y[NMAX];
static unsigned long seed = 2024;

/* Uniform in [−1, 1). */
static double noise(void)
{
    seed = seed * 6364136223846793005ul + 1442695040888963407ul;
    return 2.0 * (double)(seed >> 11) / 9007199254740992.0 - 1.0;
}

/* Period-p orbit through p distinct places (scale ≈ 1) plus noise·R. */
static void periodic(int p, int n, double eps)
{
    for (int i = 0; i < n; i++) {
        int k = i % p;
        X[i] = 0.8 + (p > 1) * (1.0 + 0.2 * k) * cos(2.4 * k + 0.3) + eps * noise();
        Y[i] = -0.3 + (p > 1) * (0.7 + 0.1 * k) * sin(2.4 * k + 0.3) + eps * noise();
    }
}

/* Tilted ellipse, centre (1, −2), semi-axes 3 and 1, advanced by rho turns. */
static void ellipse(int n, double rho)
{
    for (int i = 0; i < n; i++) {
        double t = 2.0 * M_PI * rho * i, c = cos(0.4), s = sin(0.4);
        X[i] = 1.0 + 3.0 * cos(t) * c - sin(t) * s;
        Y[i] = -2.0 + 3.0 * cos(t) * s + sin(t) * c;
    }
}

/* A bumpy closed curve, points placed by h(t) = t + 0.5 sin t of a rotation
   by √2 − 1: a non-uniform circle map conjugate to a rotation. */
static void distorted(int n)
{
    for (int i = 0; i < n; i++) {
        double t = 2.0 * M_PI * (sqrt(2.0) - 1.0) * i;
        double th = t + 0.5 * sin(t);
        double r = 1.0 + 0.3 * cos(3.0 * th) + 0.15 * sin(2.0 * th + 0.5);
        X[i] = 0.5 + 1.5 * r * cos(th);
        Y[i] = r * sin(th);
    }
}

static void henon(int n)
{
    double x = 0.1, y = 0.1;
    for (int i = 0; i < 1000 + n; i++) {
        if (i >= 1000) {
            X[i - 1000] = x;
            Y[i - 1000] = y;
        }
        double xn = 1.0 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = xn;
    }
}

static void logistic(int n)
{
    double x = 0.123456789;
    for (int i = 0; i < 100; i++) x = 4.0 * x * (1.0 - x);
    for (int i = 0; i < n; i++) {
        X[i] = x;
        x = 4.0 * x * (1.0 - x);
        Y[i] = x;
    }
}

static void expect(const char *what, int n, cls_kind kind, int period)
{
    cls_result r = cls_classify(X, Y, n, MAX_PERIOD);
    int ok = r.kind == kind && r.period == period;
    CHECK(ok);
    if (!ok || n == 512)
        printf("  %-16s n=%3d: %s %d, measure %.4g\n", what, n, cls_name(r.kind), r.period,
               r.measure);
}

/* Quasi-periodic with rotation number rho (to 2/n). */
static void expect_qp(const char *what, int n, double rho)
{
    expect(what, n, CLS_QUASIPERIODIC, 0);
    CHECK_NEAR(cls_classify(X, Y, n, MAX_PERIOD).measure, rho, 2.0 / n);
}

static void sizes(int n)
{
    periodic(1, n, 1e-6);
    expect("period-1", n, CLS_PERIODIC, 1);
    periodic(2, n, 1e-6);
    expect("period-2", n, CLS_PERIODIC, 2);
    periodic(5, n, 1e-6);
    expect("period-5", n, CLS_PERIODIC, 5);
    double golden = 0.5 * (1.0 + sqrt(5.0));
    ellipse(n, golden);
    expect_qp("golden ellipse", n, golden - 1.0);
    ellipse(n, -sqrt(2.0));
    expect_qp("clockwise", n, 2.0 - sqrt(2.0));
    distorted(n);
    expect_qp("distorted curve", n, sqrt(2.0) - 1.0);
    henon(n);
    expect("Henon", n, CLS_CHAOTIC, 0);
    logistic(n);
    expect("logistic r=4", n, CLS_CHAOTIC, 0);
}

static void edge_cases(void)
{
    periodic(1, 5, 1e-6);
    CHECK(cls_classify(X, Y, 5, MAX_PERIOD).kind == CLS_UNDETERMINED);
    periodic(2, 15, 1e-6);
    CHECK(cls_classify(X, Y, 15, 1).kind == CLS_UNDETERMINED); /* < 16 points */
    periodic(2, 20, 1e-6);
    CHECK(cls_classify(X, Y, 20, 11).kind == CLS_UNDETERMINED); /* < 2·max_period */
    CHECK(cls_classify(X, Y, 20, 10).period == 2);
    CHECK(cls_classify(X, Y, 20, 0).kind == CLS_UNDETERMINED);
    CHECK(cls_classify(NULL, Y, 20, 4).kind == CLS_UNDETERMINED);
    X[7] = NAN;
    CHECK(cls_classify(X, Y, 20, 4).kind == CLS_UNDETERMINED);

    memset(X, 0, sizeof X);
    memset(Y, 0, sizeof Y);
    cls_result r = cls_classify(X, Y, 64, MAX_PERIOD); /* all at the origin */
    CHECK(r.kind == CLS_PERIODIC && r.period == 1 && r.measure == 0.0);

    periodic(3, 128, 1e-4); /* noise 1e-4: period-3 at tol 1e-3, not at 1e-5 */
    CHECK(cls_classify(X, Y, 128, MAX_PERIOD).period == 3);
    CHECK(cls_classify_tol(X, Y, 128, MAX_PERIOD, 1e-5).kind == CLS_CHAOTIC);
    CHECK(cls_classify_tol(X, Y, 128, MAX_PERIOD, 0.0).kind == CLS_UNDETERMINED);

    /* period 12 > max_period on a circle: rotation order, ρ = 5/12 */
    for (int i = 0; i < 256; i++) {
        X[i] = cos(2.0 * M_PI * 5.0 * i / 12.0) + 1e-6 * noise();
        Y[i] = sin(2.0 * M_PI * 5.0 * i / 12.0) + 1e-6 * noise();
    }
    r = cls_classify(X, Y, 256, MAX_PERIOD);
    CHECK(r.kind == CLS_QUASIPERIODIC);
    CHECK_NEAR(r.measure, 5.0 / 12.0, 1e-4);
    CHECK(cls_classify(X, Y, 256, 12).period == 12);

    /* a section (R = 2.24) with noise ±0.2% of R: pass tol ≈ 3× that */
    ellipse(128, 0.5 * (1.0 + sqrt(5.0)));
    for (int i = 0; i < 128; i++) {
        X[i] += 0.005 * noise();
        Y[i] += 0.005 * noise();
    }
    CHECK(cls_classify_tol(X, Y, 128, MAX_PERIOD, 1e-2).kind == CLS_QUASIPERIODIC);

    /* rotation in order, chaotic radius (logistic): a band 20% of R thick */
    double u = 0.3;
    for (int i = 0; i < 512; i++) {
        double t = 2.0 * M_PI * (sqrt(5.0) - 1.0) / 2.0 * i;
        X[i] = (1.0 + 0.2 * u) * cos(t);
        Y[i] = (1.0 + 0.2 * u) * sin(t);
        u = 4.0 * u * (1.0 - u);
    }
    r = cls_classify(X, Y, 512, MAX_PERIOD);
    CHECK(r.kind == CLS_CHAOTIC && r.measure < 0.01);

    CHECK(strcmp(cls_name(CLS_PERIODIC), "periodic") == 0);
    CHECK(strcmp(cls_name(CLS_QUASIPERIODIC), "quasi-periodic") == 0);
    CHECK(strcmp(cls_name(CLS_CHAOTIC), "chaotic") == 0);
    CHECK(strcmp(cls_name(CLS_UNDETERMINED), "undetermined") == 0);
}

int main(void)
{
    sizes(64);
    sizes(128);
    sizes(512);
    edge_cases();
    return test_report("unit_classify");
}
