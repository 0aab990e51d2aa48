/*
 * test_blade_force.c — aerodynamic blade excitation (synchronous-impact
 * paper, eqs. (10)–(11)): F_b = F₀ (1 + Σ_k a_k cos(k Z θ + φ_k)) along
 * the rotor's angle θ.
 *
 * 1. The kernel (runtime/laws/excite.h) against a hand calculation at
 *    one angle.
 * 2. A rigid rotor (10 kg, k = 1e6 N/m, c = 200 N s/m in translation) at
 *    Ω = 100 rad/s with a 6-blade force of F₀ = 100 N at its centre of
 *    gravity.  x(t) carries F₀ a_k / 2 at (kZ ± 1)Ω, so the steady response
 *    at (Z + 1)Ω = 700 rad/s is (F₀ a₁/2) / |k − mω² + icω| = 12.812 um and
 *    at (2Z − 1)Ω = 1100 rad/s (a₂ = 1/2) 2.2518 um; the 1X part
 *    is F₀ cos θ: 100 / |1e6 − 1e5 + 2e4 i| = 111.08 um.  Measured by
 *    projecting 10 whole revolutions (all lines are whole orders) after
 *    the transient has decayed (e^(−10·1.4) of it left).
 */
#include "tests/support/testlib.h"

#include "runtime/laws/excite.h"
#include "runtime/transient.h"

#include <stdlib.h>
#include <string.h>

static void kernel_value(void)
{
    ts_force h;
    memset(&h, 0, sizeof h);
    h.ndof = 2, h.dof[0] = 0, h.dof[1] = 1, h.T[0] = 1, h.T[5] = 1;
    h.amplitude = 10, h.blades = 3, h.rotor = 0, h.phase = 0.2;
    h.harm[0] = 1, h.harm[1] = 0.5, h.harm[2] = 1.0 / 3;
    h.hphase[1] = 0.1;
    double w = 50, a = 0, th = 0.3, f[2];
    excite_forces(2, NULL, NULL, 0, &h, 1, 0.0, &w, &a, &th, f);
    /* F_b = 10 (1 + cos 0.9 + 0.5 cos(1.8 + 0.1) + cos(2.7)/3)
             = 10 (1 + 0.6216100 − 0.1616448 − 0.3013574) = 11.5860780 */
    double fb = 10 * (1 + cos(0.9) + 0.5 * cos(1.9) + cos(2.7) / 3);
    CHECK_CLOSE(fb, 11.5860780, 1e-7);
    CHECK_CLOSE(f[0], fb * cos(0.5), 1e-14);
    CHECK_CLOSE(f[1], fb * sin(0.5), 1e-14);
}

/* The harmonics' phases all 0 (the default): cos 2z and cos 3z come from
   one sincos of z by the double- and triple-angle identities (excite.h).
   Against long double cosl of the same double z, k z formed exactly in
   long double: at θ = 0.3 and at θ = 1234.56789 rad (3.3 s at 3600 rpm,
   z = 3703.7 rad, where rounding 3z to a double alone costs 2·10⁻¹³, as
   the earlier angle_sincos((k + 1) z) did) the factor is within 4·10⁻¹⁵ of
   the exact one (a few ulps of its terms). */
static void kernel_zero_phases(void)
{
    ts_force h;
    memset(&h, 0, sizeof h);
    h.ndof = 2, h.dof[0] = 0, h.dof[1] = 1, h.T[0] = 1, h.T[5] = 1;
    h.amplitude = 1, h.blades = 3, h.rotor = 0;
    h.harm[0] = 1, h.harm[1] = 0.5, h.harm[2] = 1.0 / 3;
    const double angles[2] = {0.3, 1234.56789};
    for (int i = 0; i < 2; i++) {
        double z = h.blades * angles[i];
        long double zl = z;
        long double exact = 1 + cosl(zl) + 0.5L * cosl(2 * zl) + cosl(3 * zl) / 3;
        double fb = excite_blade_factor(&h, z);
        CHECK(fabsl((long double)fb - exact) < 4e-15L);
    }
    /* as the forces use it: F₀ fb along θ + phase */
    double w = 50, a = 0, th = 0.3, f[2];
    h.amplitude = 10, h.phase = 0.2;
    excite_forces(2, NULL, NULL, 0, &h, 1, 0.0, &w, &a, &th, f);
    double fb = 10 * (1 + cos(0.9) + 0.5 * cos(1.8) + cos(2.7) / 3);
    CHECK_CLOSE(f[0], fb * cos(0.5), 1e-14);
    CHECK_CLOSE(f[1], fb * sin(0.5), 1e-14);
}

typedef struct proj {
    double t0, t1, w[3], c[3], s[3];
    long n;
} proj;

static int row(void *ctx, const double *r, int ncols)
{
    proj *p = ctx;
    (void)ncols;
    if (r[0] < p->t0 - 1e-12 || r[0] >= p->t1 - 1e-12) return 0;
    for (int k = 0; k < 3; k++) {
        p->c[k] += r[1] * cos(p->w[k] * r[0]);
        p->s[k] += r[1] * sin(p->w[k] * r[0]);
    }
    p->n++;
    return 0;
}

static void response_lines(void)
{
    const char *text = "rigid JR { speed 100 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
                       "  station A at -100 mm; station B at 100 mm; station C at 0 mm; }\n"
                       "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"
                       "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"
                       "force FAN at JR.C { blades 6; amplitude 100 N; }\n"
                       "analysis transient { duration 2.1 s; step 10 us; method newmark; every 5; "
                       "record JR.C; }\n";
    ir_model *ir = test_compile(text);
    if (!ir) {
        CHECK(!"model compiles");
        return;
    }
    double T = 2 * M_PI / 100;
    proj p = {1.4, 1.4 + 10 * T, {100, 700, 1100}, {0}, {0}, 0};
    tr_summary s;
    char err[256];
    CHECK(tr_simulate(ir, &ir->analyses[0], 0, row, &p, &s, err, sizeof err) == 0);
    double want[3] = {100 / hypot(1e6 - 10 * 1e4, 200 * 100.0),
                      50 / hypot(1e6 - 10 * 4.9e5, 200 * 700.0),
                      25 / hypot(1e6 - 10 * 1.21e6, 200 * 1100.0)};
    for (int k = 0; k < 3; k++) {
        double amp = 2 * hypot(p.c[k], p.s[k]) / p.n;
        printf("line at %4.0f rad/s: %.5g um (forced response %.5g um)\n", p.w[k], amp * 1e6,
               want[k] * 1e6);
        CHECK_CLOSE(amp, want[k], 2e-3);
    }
    ir_free(ir);
}

int main(void)
{
    kernel_value();
    kernel_zero_phases();
    response_lines();
    return test_report("blade force");
}
