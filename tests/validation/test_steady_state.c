/*
 * test_steady_state.c — the time domain against the frequency domain, and
 * a run-up through a critical speed.
 *
 * 1. The steady state of a transient unbalance response of a linear model
 *    equals the frequency-domain response (runtime/unbalance.c) within 0.5 %:
 *    the two-disk rotor of Friswell et al., Ex. 5.9.1, with damped bearings
 *    (2000 N·s/m, first modes ≈ 3–4 % damped), at 4000 rpm, integrated with
 *    Newmark at 128 steps a revolution for 3 s, the transient having decayed
 *    by e^−9; amplitude and phase of x at both disks over the last turn.
 * 2. A run-up through a critical speed peaks near it, late: a Jeffcott rotor
 *    (critical ω_c = sqrt(2k/m) = 316.2 rad/s, 1 % damping) accelerated
 *    through ω_c peaks above ω_c, and decelerated peaks below it, by more the
 *    faster the ramp (Lewis 1932; Genta, Dynamics of Rotating Systems,
 *    §4.9): the response lags the sweeping excitation.  The slow ramp's peak
 *    lies within 1 % of ω_c.
 */
#include "tests/support/testlib.h"

#include "runtime/integ.h"
#include "runtime/unbalance.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>

static const char *two_disk = "material steel { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }\n"
                              "rotor R { speed 4000 rpm;\n"
                              "  shaft steel { section 1500 mm od 50 mm elements 6; }\n"
                              "  disk D1 at 500 mm { od 280 mm; id 50 mm; width 70 mm; material "
                              "steel; unbalance 10 g*mm at 30 deg; }\n"
                              "  disk D2 at 1000 mm { od 350 mm; id 50 mm; width 70 mm; material "
                              "steel; unbalance 20 g*mm at 0 deg; } }\n"
                              "bearing B1 at R:0 mm { k 1e6 N/m; c 2000 N*s/m; }\n"
                              "bearing B2 at R:1500 mm { k 1e6 N/m; c 2000 N*s/m; }\n";

static void steady_state(void)
{
    ir_model *ir = test_compile(two_disk);
    ts_system sys;
    char err[256];
    CHECK(ts_build(ir, &sys, err, sizeof err) == 0);
    double W = 4000 * M_PI / 30, T = 2 * M_PI / W, speeds[1] = {W};
    double complex *X = malloc((size_t)sys.n * sizeof *X);
    CHECK(ub_response(&sys, speeds, 0, X) == 0);
    nm_opts o = nm_defaults(T / 128);
    nm_state nm;
    CHECK(nm_init(&nm, &sys, &o, NULL, NULL, 0.0, err, sizeof err) == 0);
    long nsteps = (long)(3.0 / T) * 128;
    for (long i = 0; i < nsteps - 128; i++) nm_step(&nm, err, sizeof err);
    /* the last revolution: fit x(t) = a cos Ωt + b sin Ωt at each disk */
    int disks[2] = {ir->disks[0].node, ir->disks[1].node};
    double ca[2] = {0}, sa[2] = {0};
    for (int i = 0; i < 128; i++) {
        nm_step(&nm, err, sizeof err);
        for (int d = 0; d < 2; d++) {
            double x = nm.q[ir->nodes[disks[d]].dof[IR_UX]];
            ca[d] += 2.0 / 128 * x * cos(W * nm.t);
            sa[d] += 2.0 / 128 * x * sin(W * nm.t);
        }
    }
    for (int d = 0; d < 2; d++) {
        double complex Xd =
            X[ir->nodes[disks[d]].dof[IR_UX]]; /* x = Re(X e^{iΩt}) = a cos − Im sin */
        double amp_t = hypot(ca[d], sa[d]), amp_f = cabs(Xd);
        double ph_t = atan2(-sa[d], ca[d]), ph_f = carg(Xd);
        printf("disk %d: transient %.6e m at %.3f deg, frequency domain %.6e m at %.3f deg\n",
               d + 1, amp_t, ph_t * 180 / M_PI, amp_f, ph_f * 180 / M_PI);
        CHECK_CLOSE(amp_t, amp_f, 0.005);
        CHECK(fabs(remainder(ph_t - ph_f, 2 * M_PI)) < 0.005);
    }
    nm_free(&nm);
    free(X);
    ts_free(&sys);
    ir_free(ir);
}

/* Speed of the reference rotor where the orbit radius peaks during a ramp. */
static double peak_speed(double w0, double w1, double duration)
{
    char text[1024];
    snprintf(text, sizeof text,
             "rigid JR { speed ramp %.17g rad/s .. %.17g rad/s over %.17g s;\n"
             "  mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; unbalance 200 g*mm;\n"
             "  station A at -100 mm; station B at 100 mm; }\n"
             "bearing BA at JR.A { k 5e5 N/m; c 31.6 N*s/m; }\n"
             "bearing BB at JR.B { k 5e5 N/m; c 31.6 N*s/m; }\n",
             w0, w1, duration);
    ir_model *ir = test_compile(text);
    ts_system sys;
    char err[256];
    CHECK(ts_build(ir, &sys, err, sizeof err) == 0);
    nm_opts o = nm_defaults(2e-5);
    nm_state nm;
    CHECK(nm_init(&nm, &sys, &o, NULL, NULL, 0.0, err, sizeof err) == 0);
    int dx = ir->nodes[0].dof[IR_UX], dy = ir->nodes[0].dof[IR_UY];
    double best = 0, at = 0;
    long n = (long)(duration / 2e-5);
    for (long i = 0; i < n; i++) {
        nm_step(&nm, err, sizeof err);
        double r = hypot(nm.q[dx], nm.q[dy]);
        if (r > best) best = r, at = nm.w[0];
    }
    nm_free(&nm);
    ts_free(&sys);
    ir_free(ir);
    return at;
}

static void run_up(void)
{
    double wc = sqrt(1e6 / 10.0);
    double up_slow = peak_speed(200, 450, 40.0), up_fast = peak_speed(200, 450, 2.0);
    double down_fast = peak_speed(450, 200, 2.0);
    printf("critical %.2f rad/s; run-up peaks at %.2f (slow) and %.2f (fast), run-down at %.2f\n",
           wc, up_slow, up_fast, down_fast);
    CHECK_CLOSE(up_slow, wc, 0.01);
    CHECK(up_slow > wc);
    CHECK(up_fast > up_slow);
    CHECK(down_fast < wc);
}

int main(void)
{
    steady_state();
    run_up();
    return test_report("steady_state");
}
