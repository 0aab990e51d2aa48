/*
 * test_rolling.c — the varying compliance of rolling-element bearings: a
 * balanced rigid rotor (10 kg) under gravity on two bearings of 8 balls,
 * races of 20 and 30 mm, at 300 rad/s.  The cage turns at ω R_i/(R_i +
 * R_o) = 120 rad/s, so the stiffness varies at N_b ω_c = 960 rad/s, and the
 * vertical motion about the sag carries that line (synchronous-impact
 * paper, sec. 2; its eq. (8) for a defect's passing frequency is the same
 * kinematics).  Scanned from 700 to 1240 rad/s in steps of 10 after the
 * fall onto the bearings has decayed, the response peaks at 960 rad/s and
 * stands 20 times above 900 and 1020 rad/s.  The static sag is checked
 * against the load the bearings carry, 49.03 N each: with one ball under
 * the load the sag is γ + (F/K)^(2/3) = 3.340 um, with two at ±22.5°
 * (γ + (F/(2K cos 22.5°))^(2/3)) / cos 22.5° = 3.128 um; as the cage turns
 * it moves between the two, so its mean lies strictly between.
 * With a 3 um deep defect on the inner race (it turns with the rotor), the
 * defect's passing frequency N_b (ω − ω_c) = 1440 rad/s (the paper's eq.
 * (8)) appears: ten times its level without the defect.
 * As an inter-shaft bearing (`outer BODY.STATION;`) whose outer ring sits on
 * a still housing held by 1e12 N/m, the same bearings give the same sag
 * (1e-4) and the same 960 rad/s line (1e-3).
 */
#include "tests/support/testlib.h"

#include "runtime/transient.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>

typedef struct rec {
    double *t, *y;
    long n, cap;
} rec;

static int row(void *ctx, const double *r, int ncols)
{
    rec *p = ctx;
    (void)ncols;
    if (r[0] < 0.5) return 0;
    if (p->n == p->cap) {
        p->cap = p->cap ? 2 * p->cap : 4096;
        p->t = realloc(p->t, (size_t)p->cap * sizeof *p->t);
        p->y = realloc(p->y, (size_t)p->cap * sizeof *p->y);
        if (!p->t || !p->y) return 1;
    }
    p->t[p->n] = r[0], p->y[p->n++] = r[2]; /* JR.C.y */
    return 0;
}

static const char *base_text =
    "rigid JR { speed 300 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
    "rolling RA at JR.A { elements 8; clearance 2 um; contact 1000 N at 10 um;\n"
    "  inner_radius 20 mm; outer_radius 30 mm; damping 200 N*s/m; }\n"
    "rolling RB at JR.B { elements 8; clearance 2 um; contact 1000 N at 10 um;\n"
    "  inner_radius 20 mm; outer_radius 30 mm; damping 200 N*s/m; }\n"
    "gravity 1 gn;\n"
    "analysis transient { duration 1 s; step 10 us; method newmark; every 2; record JR.C; }\n";

/* The amplitude of y about its mean at W rad/s. */
static double line(const rec *p, double mean, double W)
{
    double complex c = 0;
    for (long i = 0; i < p->n; i++) c += (p->y[i] - mean) * cexp(-I * W * p->t[i]);
    return 2 * cabs(c) / p->n;
}

/* Run a model, keeping y after the fall has decayed, and its mean. 0 or −1. */
static int simulate(const char *text, rec *p, double *mean)
{
    memset(p, 0, sizeof *p);
    ir_model *ir = test_compile(text);
    if (!ir) return -1;
    tr_summary s;
    char err[256];
    int rc = tr_simulate(ir, &ir->analyses[0], 0, row, p, &s, err, sizeof err);
    CHECK(rc == 0);
    ir_free(ir);
    *mean = 0;
    for (long i = 0; i < p->n; i++) *mean += p->y[i];
    *mean /= p->n > 0 ? p->n : 1;
    return rc;
}

/* Mean sag and the line at W rad/s of a model. */
static void sag_and_line(const char *text, double W, double *sag, double *amp)
{
    rec p;
    double mean;
    *sag = *amp = 0;
    if (simulate(text, &p, &mean) == 0) *sag = -mean, *amp = line(&p, mean, W);
    free(p.t), free(p.y);
}

static void defect_line(void)
{
    char text[2048];
    double a[2];
    for (int k = 0; k < 2; k++) {
        snprintf(text, sizeof text, "%s", base_text);
        if (k) {
            char *at = strstr(text, "damping 200 N*s/m; }");
            const char *d =
                "damping 200 N*s/m; defect inner; defect_depth 3 um; defect_span 2 mm; }";
            char rest[1024];
            snprintf(rest, sizeof rest, "%s", at + strlen("damping 200 N*s/m; }"));
            snprintf(at, sizeof text - (size_t)(at - text), "%s%s", d, rest);
        }
        double sag;
        sag_and_line(text, 1440, &sag, &a[k]);
    }
    printf("1440 rad/s: %.3g um without the defect, %.3g um with it\n", a[0] * 1e6, a[1] * 1e6);
    CHECK(a[1] > 10 * a[0]);
}

static void intershaft(void)
{
    const char *text =
        "rigid JR { speed 300 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
        "  station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
        "rigid H { speed 0 rpm; mass 1 kg; Id 0.01 kg*m^2; Ip 0.01 kg*m^2;\n"
        "  station A at -100 mm; station B at 100 mm; }\n"
        "bearing HA at H.A { k 1e12 N/m; }\nbearing HB at H.B { k 1e12 N/m; }\n"
        "rolling RA at JR.A { elements 8; clearance 2 um; contact 1000 N at 10 um;\n"
        "  inner_radius 20 mm; outer_radius 30 mm; damping 200 N*s/m; outer H.A; }\n"
        "rolling RB at JR.B { elements 8; clearance 2 um; contact 1000 N at 10 um;\n"
        "  inner_radius 20 mm; outer_radius 30 mm; damping 200 N*s/m; outer H.B; }\n"
        "gravity 1 gn;\n"
        "analysis transient { duration 1 s; step 10 us; method newmark; every 2; record JR.C; }\n";
    double s0, v0, s1, v1;
    sag_and_line(base_text, 960, &s0, &v0);
    sag_and_line(text, 960, &s1, &v1);
    printf("ground: sag %.6g um, line %.5g um; inter-shaft on a still housing: %.6g um, %.5g um\n",
           s0 * 1e6, v0 * 1e6, s1 * 1e6, v1 * 1e6);
    CHECK_CLOSE(s1, s0, 1e-4);
    CHECK_CLOSE(v1, v0, 1e-3);
}

int main(void)
{
    intershaft();
    rec p;
    double mean;
    if (simulate(base_text, &p, &mean)) return 1;
    double best_w = 0, best = 0, at[3] = {0};
    for (int W = 700; W <= 1240; W += 10) {
        double complex c = 0;
        for (long i = 0; i < p.n; i++) c += (p.y[i] - mean) * cexp(-I * W * p.t[i]);
        double a = 2 * cabs(c) / p.n;
        if (a > best) best = a, best_w = W;
        if (W == 900) at[0] = a;
        if (W == 960) at[1] = a;
        if (W == 1020) at[2] = a;
    }
    printf("mean sag %.4g um; line at %.0f rad/s: %.3g um (900: %.3g, 1020: %.3g um)\n", mean * 1e6,
           best_w, best * 1e6, at[0] * 1e6, at[2] * 1e6);
    CHECK(best_w == 960);
    CHECK(at[1] > 20 * at[0] && at[1] > 20 * at[2]);
    /* sag: one ball straight under the load, δ = (49.03/K)^(2/3) with K = 1000/(1e-5)^1.5;
       or two at ±22.5 deg; the mean lies between 2 um + those */
    double K = 1000 / pow(1e-5, 1.5), F = 10 * 9.80665 / 2;
    double c8 = cos(M_PI / 8);
    double one = 2e-6 + pow(F / K, 2.0 / 3), two = (2e-6 + pow(F / (2 * K * c8), 2.0 / 3)) / c8;
    printf("sag between %.4g and %.4g um\n", two * 1e6, one * 1e6);
    CHECK(-mean > two && -mean < one);
    free(p.t), free(p.y);
    defect_line();
    return test_report("rolling bearings in a rotor");
}
