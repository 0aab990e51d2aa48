/*
 * test_sfd.c — a rigid rotor (10 kg) on two squeeze-film dampers with
 * centring springs (5e5 N/m each) and no other support, driven by a small
 * unbalance (2e-6 kg m) at 250 rad/s.  Its orbit is circular and centred
 * with ε ≈ 1e-3, where a full (uncavitated) short-bearing film is a
 * viscous damper of c_eq = π μ R L³ / c³ per damper (the small-ε limit of
 * F_t = −(μ R L³ ω / c²) π ε / (1 − ε²)^{3/2}; San Andrés, SFD notes).
 * With μ = 0.01 Pa s, R = 50 mm, L = 20 mm, c = 0.2 mm, c_eq = 1570.8 N s/m,
 * so the steady radius must be m e Ω² / |2k − m Ω² + i 2 c_eq Ω| = 0.14363 um
 * (to 1e-4: the film's O(ε²) terms).  With the π film the same rotor
 * whirls with the closed-form forces of a circular centred orbit, F_r =
 * −s 2ε²/(1 − ε²)², F_t = −s π ε / (2 (1 − ε²)^{3/2}), s = μ R L³ Ω / c²,
 * per damper: the steady radius X solves, here by bisection,
 *   (m Ω² X − 2 k X + 2 F_r(X))² + (2 F_t(X))² = (m e Ω²)².
 */
#include "tests/support/testlib.h"

#include "runtime/integ.h"
#include "runtime/transient.h"

#include <stdlib.h>
#include <string.h>

typedef struct orbit {
    double rmin, rmax;
} orbit;

static int row(void *ctx, const double *r, int ncols)
{
    orbit *o = ctx;
    (void)ncols;
    if (r[0] < 0.25) return 0; /* the start has decayed (ζ ≈ 0.5) */
    double rad = hypot(r[1], r[2]);
    o->rmin = fmin(o->rmin, rad), o->rmax = fmax(o->rmax, rad);
    return 0;
}

/* The steady radius of the π-film rotor from the closed-form forces. */
static double pi_film_radius(void)
{
    double m = 10, k = 5e5, me = 2e-6, W = 250, c = 2e-4, sc = 0.01 * 0.05 * 8e-6 * W / (c * c);
    double lo = 0, hi = 1e-5;
    for (int it = 0; it < 200; it++) {
        double X = 0.5 * (lo + hi), e = X / c;
        double Fr = -sc * 2 * e * e / ((1 - e * e) * (1 - e * e)),
               Ft = -sc * M_PI * e / (2 * pow(1 - e * e, 1.5));
        double g = hypot(m * W * W * X - 2 * k * X + 2 * Fr, 2 * Ft) - me * W * W;
        if (g > 0)
            hi = X;
        else
            lo = X;
    }
    return 0.5 * (lo + hi);
}

static void run(const char *film, double ceq)
{
    char text[2048];
    snprintf(text, sizeof text,
             "rigid JR { speed 250 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
             "  unbalance 2 g*mm; station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
             "sfd SA at JR.A { clearance 0.2 mm; radius 50 mm; length 20 mm; viscosity 0.01 Pa*s;\n"
             "  centring_stiffness 5e5 N/m; film %s; }\n"
             "sfd SB at JR.B { clearance 0.2 mm; radius 50 mm; length 20 mm; viscosity 0.01 Pa*s;\n"
             "  centring_stiffness 5e5 N/m; film %s; }\n"
             "analysis transient { duration 0.3 s; step 10 us; method newmark; record JR.C; }\n",
             film, film);
    ir_model *ir = test_compile(text);
    if (!ir) {
        CHECK(!"model compiles");
        return;
    }
    orbit o = {INFINITY, 0};
    tr_summary s;
    char err[256];
    int rc = tr_simulate(ir, &ir->analyses[0], 0, row, &o, &s, err, sizeof err);
    if (rc) printf("%s\n", err);
    CHECK(rc == 0);
    double W = 250, want = 2e-6 * W * W / hypot(1e6 - 10 * W * W, 2 * ceq * W);
    if (ceq == 0) want = pi_film_radius();
    printf("%s film: orbit radius %.6g .. %.6g um, expected %.6g um\n", film, o.rmin * 1e6,
           o.rmax * 1e6, want * 1e6);
    CHECK_CLOSE(o.rmax, want, 1e-4);
    CHECK_CLOSE(o.rmin, want, 1e-4);
    ir_free(ir);
}

/* The film's hold at ε = 0.99 is reported when it acts on a recorded sample:
   the journal of SA placed at ε = 1.1 (x = 0.22 mm, the cg 100 mm away with no
   tilt) and sampled there (as DP5(4)'s continuous extension may between two
   steps that end inside the film) counts one sample beyond, at t = 0, on SA;
   its output is the film at 0.99.  A sample inside the film counts none. */
static void hold_reported(void)
{
    const char *text =
        "rigid JR { speed 250 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
        "  station A at -100 mm; station B at 100 mm; }\n"
        "sfd SA at JR.A { clearance 0.2 mm; radius 50 mm; length 20 mm; viscosity 0.01 Pa*s;\n"
        "  centring_stiffness 5e5 N/m; }\n"
        "bearing BB at JR.B { k 5e5 N/m; }\n";
    ir_model *ir = test_compile(text);
    ts_system sys;
    char err[256];
    if (!ir || ts_build(ir, &sys, err, sizeof err)) {
        CHECK(!"model builds");
        return;
    }
    double q0[8] = {0};
    q0[ir->nodes[0].dof[IR_UX]] = 2.2e-4;
    integ_settings st = {IR_DP54, 1e-5, 0.25, 0.5, 1e-6, 1e-12};
    integ g;
    CHECK(integ_init(&g, &sys, &st, q0, NULL, 0.0, err, sizeof err) == 0);
    integ_sample(&g, 0.0);
    CHECK(g.beyond_samples == 1 && g.beyond_t == 0 && g.beyond_el == 0);
    CHECK_CLOSE(g.out[4], 0.99, 1e-12); /* the eccentricity the film was held at */
    integ_free(&g);
    q0[ir->nodes[0].dof[IR_UX]] = 1e-4; /* ε = 0.5 */
    CHECK(integ_init(&g, &sys, &st, q0, NULL, 0.0, err, sizeof err) == 0);
    integ_sample(&g, 0.0);
    CHECK(g.beyond_samples == 0);
    CHECK_CLOSE(g.out[4], 0.5, 1e-12);
    integ_free(&g);
    ts_free(&sys);
    ir_free(ir);
}

int main(void)
{
    hold_reported();
    double ceq = M_PI * 0.01 * 0.05 * pow(0.02, 3) / pow(2e-4, 3);
    CHECK_CLOSE(ceq, 1570.796, 1e-6);
    run("full", ceq);
    run("pi", 0);
    return test_report("squeeze-film damper in a rotor");
}
