/*
 * test_ramp_order.c — the order of every time integrator while a speed law
 * accelerates, against a semi-analytic reference.
 *
 * A rigid rotor (m = 10 kg, cg between two bearings of k = 5e5 N/m and
 * c = 20 N·s/m each) carries U = 200 g·mm at its cg and runs up by
 * `speed ramp 0 rpm .. 3000 rpm over T1` from rest: ω = α t, θ = α t²/2,
 * α = 100π / T1.  Its translation decouples from the tilt (cg midway, the
 * unbalance at the cg), and
 *
 *   m ẍ + c_t ẋ + k_t x = U (ω² cos θ + α sin θ),   c_t = 40, k_t = 1e6,
 *   m ÿ + c_t ẏ + k_t y = U (ω² sin θ − α cos θ),   x = y = ẋ = ẏ = 0 at 0.
 *
 * Reference: Duhamel's integral x(T) = ∫₀ᵀ g(T − s) F_x(s) ds with the
 * impulse response g(τ) = e^{−ζω_n τ} sin(ω_d τ) / (m ω_d) (ẋ with g′),
 * summed by 400 panels of 8-point Gauss–Legendre (the integrand is smooth
 * and a few oscillations long: converged to round-off; 200 panels agree
 * to 1e-15 relative).  Nothing of the integrators is used.
 *
 * Checked: the error in (x, y) at T = 0.04 s at three steps h, h/2, h/4
 * falls with the observed order, for a ramp from rest at t = 0 (to T1 =
 * 0.05 s), one from 600 rpm whose ends fall inside steps, and one whose
 * ends fall on steps:
 *   RK4: 4 (3.7 .. 4.3),   Newmark average acceleration: 2 (1.9 .. 2.1;
 *   not checked with breakpoints inside its steps, which it does not cut),
 *   DP5(4): tolerance proportionality — the global error of an error-per-
 *   step controller with local extrapolation falls like rtol (slope 0.8 ..
 *   1.2 in log error against log rtol at rtol = 1e-6, 1e-7, 1e-8) and stays
 *   within 50 rtol of the amplitude.
 * Before the stages saw the speed law from their own side of a breakpoint
 * RK4's error fell only as h (slope 1.00) and Newmark's at 1.3–1.4.
 */
#include "tests/support/testlib.h"

#include "runtime/integ.h"

#include <stdlib.h>
#include <string.h>

static const char *model =
    "rigid R { speed ramp %g rpm .. 3000 rpm over %.17g s from %.17g s; mass 10 kg;\n"
    "  Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 mm; unbalance 200 g*mm at 0 deg;\n"
    "  station A at -100 mm; station B at 100 mm; }\n"
    "bearing BA at R.A { k 5e5 N/m; c 20 N*s/m; }\n"
    "bearing BB at R.B { k 5e5 N/m; c 20 N*s/m; }\n";

static const double m = 10, kt = 1e6, ct = 40, U = 2e-4, Wend = 100 * M_PI;
static const double Tend = 0.04;

/* The ramp: W0 until T0, linear to Wend at T1. */
typedef struct ramp {
    double rpm0, T0, T1;
} ramp;

/* ω, α, θ of the ramp at s (θ = 0 at 0). */
static void law(const ramp *r, double s, double *w, double *al, double *th)
{
    double W0 = r->rpm0 * M_PI / 30, a = (Wend - W0) / (r->T1 - r->T0);
    if (s < r->T0)
        *w = W0, *al = 0, *th = W0 * s;
    else if (s < r->T1)
        *w = W0 + a * (s - r->T0), *al = a, *th = W0 * s + 0.5 * a * (s - r->T0) * (s - r->T0);
    else
        *w = Wend, *al = 0,
        *th = W0 * r->T1 + 0.5 * (Wend - W0) * (r->T1 - r->T0) + Wend * (s - r->T1);
}

/* ∫ g(T − s) F(s) ds over [a, b] (F smooth there). */
static void duhamel(const ramp *r, double T, double a, double b, int panels, double xy[2])
{
    static const double gx[4] = {0.18343464249564980, 0.52553240991632899, 0.79666647741362674,
                                 0.96028985649753623};
    static const double gw[4] = {0.36268378337836198, 0.31370664587788729, 0.22238103445337447,
                                 0.10122853629037626};
    double wn = sqrt(kt / m), zeta = ct / (2 * m * wn), wd = wn * sqrt(1 - zeta * zeta);
    double hp = (b - a) / panels;
    for (int p = 0; p < panels; p++)
        for (int i = 0; i < 8; i++) {
            double xi = i < 4 ? -gx[3 - i] : gx[i - 4], wi = i < 4 ? gw[3 - i] : gw[i - 4];
            double s = a + (p + 0.5 + 0.5 * xi) * hp, tau = T - s, w, al, th;
            law(r, s, &w, &al, &th);
            double g = exp(-zeta * wn * tau) * sin(wd * tau) / (m * wd);
            double fx = U * (w * w * cos(th) + al * sin(th)),
                   fy = U * (w * w * sin(th) - al * cos(th));
            xy[0] += 0.5 * hp * wi * g * fx;
            xy[1] += 0.5 * hp * wi * g * fy;
        }
}

/* (x, y) at T by Duhamel's integral, in pieces between the law's breakpoints. */
static void reference(const ramp *r, double T, int panels, double xy[2])
{
    double cut[4] = {0, fmin(r->T0, T), fmin(r->T1, T), T};
    xy[0] = xy[1] = 0;
    for (int i = 0; i < 3; i++)
        if (cut[i + 1] > cut[i]) duhamel(r, T, cut[i], cut[i + 1], panels, xy);
}

typedef struct setup {
    ir_model *ir;
    ts_system sys;
    int dx, dy;
    double ref[2];
} setup;

/* Largest |(x, y) − reference| at Tend. */
static double run_error(setup *s, ir_method method, double h, double rtol)
{
    integ g;
    char err[256];
    integ_settings st = {method, h, 0.25, 0.5, rtol, 1e-14};
    double *q0 = calloc((size_t)s->sys.n, sizeof *q0);
    CHECK(integ_init(&g, &s->sys, &st, q0, NULL, 0.0, err, sizeof err) == 0);
    if (method == IR_DP54) {
        while (integ_time(&g) < Tend * (1 - 1e-12))
            if (integ_step(&g, Tend, err, sizeof err)) break;
    } else {
        int steps = (int)lround(Tend / h);
        for (int n = 0; n < steps; n++)
            if (integ_step(&g, Tend, err, sizeof err)) break;
    }
    integ_sample(&g, Tend);
    double e = fmax(fabs(g.qs[s->dx] - s->ref[0]), fabs(g.qs[s->dy] - s->ref[1]));
    integ_free(&g);
    free(q0);
    return e;
}

static void order(setup *s, const char *name, ir_method method, double h, double lo, double hi)
{
    double e[3];
    for (int i = 0; i < 3; i++) e[i] = run_error(s, method, h / (1 << i), 0);
    double p1 = log2(e[0] / e[1]), p2 = log2(e[1] / e[2]);
    printf("%s under a ramp: errors %.3e %.3e %.3e m at h = %g, %g, %g s; observed order %.2f "
           "%.2f\n",
           name, e[0], e[1], e[2], h, h / 2, h / 4, p1, p2);
    CHECK(p1 >= lo && p1 <= hi);
    CHECK(p2 >= lo && p2 <= hi);
}

static void dp54_proportional(setup *s)
{
    double e[3], rtol[3] = {1e-6, 1e-7, 1e-8}, amp = hypot(s->ref[0], s->ref[1]);
    for (int i = 0; i < 3; i++) e[i] = run_error(s, IR_DP54, 1e-4, rtol[i]);
    double p1 = log10(e[0] / e[1]), p2 = log10(e[1] / e[2]);
    printf("dp54 under a ramp: errors %.3e %.3e %.3e m (amplitude %.3e m) at rtol 1e-6, 1e-7, "
           "1e-8; slopes %.2f %.2f\n",
           e[0], e[1], e[2], amp, p1, p2);
    for (int i = 0; i < 3; i++) CHECK(e[i] <= 50 * rtol[i] * amp);
    CHECK(p1 >= 0.8 && p1 <= 1.2);
    CHECK(p2 >= 0.8 && p2 <= 1.2);
}

static int setup_init(setup *s, const ramp *r)
{
    char text[1024], err[256];
    snprintf(text, sizeof text, model, r->rpm0, r->T1 - r->T0, r->T0);
    s->ir = test_compile(text);
    if (!s->ir || ts_build(s->ir, &s->sys, err, sizeof err)) {
        fprintf(stderr, "cannot build the model\n");
        return -1;
    }
    s->dx = s->ir->nodes[0].dof[IR_UX];
    s->dy = s->ir->nodes[0].dof[IR_UY];
    double coarse[2];
    reference(r, Tend, 400, s->ref);
    reference(r, Tend, 200, coarse);
    printf("reference: x = %.15e m, y = %.15e m (200 panels: differs by %.2g m)\n", s->ref[0],
           s->ref[1], fmax(fabs(coarse[0] - s->ref[0]), fabs(coarse[1] - s->ref[1])));
    CHECK(fabs(coarse[0] - s->ref[0]) + fabs(coarse[1] - s->ref[1]) < 1e-18);
    return 0;
}

static void setup_free(setup *s)
{
    ts_free(&s->sys);
    ir_free(s->ir);
}

int main(void)
{
    setup s;
    /* 1. from rest at t = 0: the law's breakpoint is the first step's start */
    ramp from_rest = {0, 0, 0.05};
    if (setup_init(&s, &from_rest)) return 2;
    order(&s, "rk4", IR_RK4, 2e-4, 3.7, 4.3);
    order(&s, "newmark", IR_NEWMARK, 1e-4, 1.9, 2.1);
    dp54_proportional(&s);
    setup_free(&s);
    /* 2. 600 rpm, then a ramp from 12.34 ms to 34.56 ms: both breakpoints
       fall inside steps (RK4 steps meet there; DP5(4) ends a step on them) */
    ramp inside = {600, 0.01234, 0.03456};
    if (setup_init(&s, &inside)) return 2;
    order(&s, "rk4", IR_RK4, 2e-4, 3.7, 4.3);
    dp54_proportional(&s);
    setup_free(&s);
    /* 3. a ramp from 10 ms to 30 ms: its ends fall on Newmark's steps, which
       start again from the acceleration after a breakpoint */
    ramp aligned = {600, 0.01, 0.03};
    if (setup_init(&s, &aligned)) return 2;
    order(&s, "newmark", IR_NEWMARK, 1e-4, 1.9, 2.1);
    setup_free(&s);
    return test_report("ramp_order");
}
