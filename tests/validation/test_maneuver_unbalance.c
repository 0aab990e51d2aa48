/*
 * test_maneuver_unbalance.c — the unbalance response under a steady
 * maneuver (docs/physics.md §9j, "Unbalance response"), against closed forms.
 *
 * The rotor of test_maneuver.c: a rigid body, m = 10 kg, Id = 0.5,
 * Ip = 0.2 kg·m², its centre C midway between two bearings k = 10⁶ N/m,
 * c = 200 N·s/m at ±0.2 m (translation and tilt decouple: k_t = 2k,
 * c_t = 2c on the centre), a static unbalance m_u e = 100 g·mm at C.
 *
 * 1. A frame rolling about the shaft axis at ω_r (ω_b = ω_r ẑ).  With
 *    z = x + iy, (9j.2) reads
 *        m z̈ + (c_t + 2i m ω_r) ż + (k_t − m ω_r²) z = m_u e Ω² e^{iΩt},
 *    Ω the spin relative to the frame (the unbalance force of §8 in the
 *    frame's axes).  For z = Z e^{iΩt}:
 *        Z = m_u e Ω² / (k_t − m (Ω + ω_r)² + i c_t Ω),
 *    a circular forward orbit of radius |Z|: the critical moves to
 *    Ω = √(k_t/m) − ω_r (the rotor's inertial spin Ω + ω_r meets its
 *    natural frequency).  The peak of |Z|² = (m_u e)² Ω⁴ / ((k_t −
 *    m(Ω + ω_r)²)² + c_t² Ω²) is found here by bisection on the sign of
 *    its derivative (computed from the closed form by hand), apart from
 *    whirl's peak finder.
 * 2. A steady turn about the vertical y (gravity −y, radius R, rate w):
 *    the static offset, reported apart from the response, is at C
 *        x = −m R w² / (k_t − m w²),   y = −m g / k_t
 *    (ω_b ∥ ŷ: no softening on y), the same at every spin, and at the
 *    bearing A (0.2 m before C) y_A = y + 0.2 θx with the gyroscopic tilt
 *    θx = −Ip Ω w / (2 k a² − (Ip − Id) w²) (test_maneuver.c): the
 *    vertical offset changes with the spin, the horizontal does not.
 * 3. A roll with gravity across it turns gravity in the frame (a load
 *    harmonic at ω_r, not static): refused with a message.
 */
#include "tests/support/testlib.h"

#include "runtime/unbalance.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const double m = 10, k2 = 2e6, c2 = 400, mue = 1e-4, wr = 40;

static const char *rotor =
    "rigid R { speed 3000 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  unbalance 100 g*mm at 0 deg;\n"
    "  station A at 0 mm; station B at 400 mm; station C at 200 mm; }\n"
    "bearing BA at R.A { k 1e6 N/m; c 200 N*s/m; }\n"
    "bearing BB at R.B { k 1e6 N/m; c 200 N*s/m; }\n";

static double amplitude(double W)
{
    double re = k2 - m * (W + wr) * (W + wr), im = c2 * W;
    return mue * W * W / sqrt(re * re + im * im);
}

/* d/dΩ of ln |Z|² = 4/Ω − (2 re re' + 2 im im')/(re² + im²), re' = −2m(Ω + ω_r), im' = c_t */
static double slope(double W)
{
    double re = k2 - m * (W + wr) * (W + wr), im = c2 * W;
    return 4 / W - (2 * re * (-2 * m * (W + wr)) + 2 * im * c2) / (re * re + im * im);
}

static double peak_speed(double lo, double hi)
{
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (slope(mid) > 0)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static char *run(const char *extra, ub_report *rep, char *dir, char *err, size_t errsize, int *rc)
{
    char text[4096];
    snprintf(text, sizeof text, "%s%s", rotor, extra);
    ir_model *ir = test_compile(text);
    if (!ir) exit(2);
    strcpy(dir, "/tmp/whirl_man_ubXXXXXX");
    if (!mkdtemp(dir)) exit(2);
    an_context cx = {.dir = dir, .model_path = "maneuver_unbalance.rotor", .threads = 1};
    *rc = ub_run_report(ir, &ir->analyses[0], &cx, rep, err, errsize);
    ir_free(ir);
    return dir;
}

static void clean(const char *dir)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
}

/* Rows of a results CSV (header skipped) into v (ncol per row); how many. */
static int read_csv(const char *path, int ncol, double *v, int cap)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char line[4096];
    int n = 0;
    if (!fgets(line, sizeof line, f)) n = -1;
    while (n >= 0 && n < cap && fgets(line, sizeof line, f)) {
        char *p = line;
        for (int c = 0; c < ncol; c++) {
            v[n * ncol + c] = strtod(p, &p);
            if (*p == ',') p++;
        }
        n++;
    }
    fclose(f);
    return n;
}

static void rolling_frame(void)
{
    char dir[64], err[512] = "", path[128];
    ub_report rep;
    int rc;
    run("maneuver RL { roll { rate 40 rad/s; } }\n"
        "analysis unbalance { speeds 100 rad/s .. 600 rad/s step 10 rad/s; record R.C;\n"
        "  maneuver RL; }\n",
        &rep, dir, err, sizeof err, &rc);
    if (rc) fprintf(stderr, "%s\n", err);
    CHECK(rc == 0);
    /* unbalance.csv: speed_rpm, speed_rad_s, C.(x_amp, x_phase, y_amp, y_phase, major), bearings */
    snprintf(path, sizeof path, "%s/unbalance.csv", dir);
    static double v[64 * 17];
    int n = read_csv(path, 17, v, 64);
    CHECK(n == 51);
    double worst = 0;
    for (int i = 0; i < n; i++) {
        double W = v[i * 17 + 1], a = amplitude(W);
        worst = fmax(worst, fabs(v[i * 17 + 2] - a) / a);
        worst = fmax(worst, fabs(v[i * 17 + 4] - a) / a);
        worst = fmax(worst, fabs(v[i * 17 + 6] - a) / a);
    }
    printf("roll at 40 rad/s: largest relative error of |Z| over 51 speeds %.3g\n", worst);
    CHECK(worst < 1e-10);
    double Wp = peak_speed(300, 440);
    printf("roll: closed-form peak at %.10f rad/s (sqrt(k_t/m) - w_r = %.10f), |Z| %.6e m\n", Wp,
           sqrt(k2 / m) - wr, amplitude(Wp));
    CHECK(rep.npeaks == 1);
    if (rep.npeaks == 1) {
        printf("roll: whirl's refined peak at %.10f rad/s, %.6e m\n", rep.peaks[0].pk.W,
               rep.peaks[0].pk.a);
        CHECK_CLOSE(rep.peaks[0].pk.W, Wp, 1e-8);
        CHECK_CLOSE(rep.peaks[0].pk.a, amplitude(Wp), 1e-9);
        CHECK(fabs(rep.peaks[0].pk.W - sqrt(k2 / m)) > 30); /* not the ground's critical */
    }
    ub_report_free(&rep);
    /* no gravity, no translation: no static offset */
    snprintf(path, sizeof path, "%s/unbalance_static.csv", dir);
    n = read_csv(path, 4, v, 64);
    CHECK(n == 51);
    double big = 0;
    for (int i = 0; i < n * 4; i++)
        if (i % 4 >= 2) big = fmax(big, fabs(v[i]));
    CHECK(big == 0.0);
    clean(dir);
}

static void turn_offsets(void)
{
    const double R = 500, w = 0.2, g = 9.80665, Ip = 0.2, Id = 0.5, kt = 2e6 * 0.04;
    char dir[64], err[512] = "", path[128];
    ub_report rep;
    int rc;
    run("gravity 1 gn direction -y;\n"
        "maneuver T { turn { radius 500 m; rate 0.2 rad/s; axis y; } }\n"
        "analysis unbalance { speeds 0 rad/s .. 600 rad/s step 200 rad/s; record R.C, R.A;\n"
        "  maneuver T; }\n",
        &rep, dir, err, sizeof err, &rc);
    if (rc) fprintf(stderr, "%s\n", err);
    CHECK(rc == 0);
    ub_report_free(&rep);
    snprintf(path, sizeof path, "%s/unbalance_static.csv", dir);
    double v[8 * 6];
    int n = read_csv(path, 6, v, 8);
    CHECK(n == 4);
    double x = -m * R * w * w / (k2 - m * w * w), y = -m * g / k2;
    for (int i = 0; i < n; i++) {
        double W = v[i * 6 + 1], tilt = -Ip * W * w / (kt - (Ip - Id) * w * w);
        CHECK_CLOSE(v[i * 6 + 2], x, 1e-12); /* C.x_static */
        CHECK_CLOSE(v[i * 6 + 3], y, 1e-12); /* C.y_static */
        CHECK_CLOSE(v[i * 6 + 4], x, 1e-12); /* A.x_static: no yaw tilt */
        CHECK_CLOSE(v[i * 6 + 5], y + 0.2 * tilt, 1e-11);
        if (i == n - 1)
            printf("turn: static offset at C (%.6e, %.6e) m; at A, 600 rad/s, y %.6e m\n", x, y,
                   v[i * 6 + 5]);
    }
    clean(dir);
}

static void gravity_across_roll(void)
{
    char dir[64], err[512] = "";
    ub_report rep;
    int rc;
    run("gravity 1 gn direction -y;\n"
        "maneuver RL { roll { rate 1 rad/s; } }\n"
        "analysis unbalance { speeds 100 rad/s .. 200 rad/s step 50 rad/s; record R.C;\n"
        "  maneuver RL; }\n",
        &rep, dir, err, sizeof err, &rc);
    CHECK(rc != 0);
    CHECK(strstr(err, "turns gravity in the engine frame") != NULL);
    clean(dir);
}

int main(void)
{
    rolling_frame();
    turn_offsets();
    gravity_across_roll();
    return test_report("validation_maneuver_unbalance");
}
