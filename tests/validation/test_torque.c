/*
 * test_torque.c — the geometric stiffness of an axial torque (`torque T;`,
 * runtime/laws/shaft.h, shaft_torque_load_matrix; docs/physics.md §2e)
 * against Greenhill's critical torque.
 *
 * A pinned–pinned Euler–Bernoulli steel shaft (L = 1 m, d = 20 mm,
 * E = 200 GPa, ρ = 7800 kg/m³) at rest under an axial torque T.  The
 * torque's bending components EI x'' = T y', EI y'' = −T x' give, with
 * u = x + iy, EI u'''' + iT u''' = 0; pinned ends (u = 0, EI u'' + iT u' =
 * 0) admit u = D(e^{−iτz} − 1), τ = T/EI, only when τL = 2π: Greenhill's
 *     T_cr = 2π E I / L = 9869.6 N·m
 * (Greenhill 1883; Timoshenko & Gere, Theory of Elastic Stability, 1961).
 * The first bending pair's frequency falls to 0 there.
 *  1. The torque at which the pair's frequency reaches 0 (bisection, 24
 *     halvings of [0.99, 1.01] T_cr) lies within 1e-4 of T_cr with 20
 *     elements, and its error falls with the mesh (10 → 20 elements) by
 *     more than 8× (the cubic elements' h⁴ in the eigenvalue).
 *  2. At small T the shift is even in T and quadratic: ω(−T) = ω(T) to
 *     1e-11 (the eigen-solver's round-off), and (ω₀² − ω²(2T))/(ω₀² − ω²(T)) = 4 to 1e-3 at T =
 * 0.02 T_cr. With T = 0 the frequency is the textbook (π/L)² √(EI/ρA) to 1e-6 (40 elements, h⁴
 * convergence).
 */
#include "tests/support/testlib.h"

#include <stdio.h>

static const double L = 1.0, d = 0.020, E = 200e9, rho = 7800;

/* The first mode at torque T (its frequency; zeta and the second mode's
   frequency when asked). */
static double first(double T, int elements, double rpm, double *second, double *zeta)
{
    char text[1024];
    snprintf(text, sizeof text,
             "material steel { density 7800 kg/m^3; E 200 GPa; poisson 0.3; }\n"
             "rotor R { speed %g rpm; torque %.17g N*m;\n"
             "  shaft steel { theory euler_bernoulli; section 1 m od 20 mm elements %d; } }\n"
             "bearing A at R:0 mm { rigid; }\nbearing B at R:1 m { rigid; }\n",
             rpm, T, elements);
    ir_model *ir = test_compile(text);
    CHECK(ir != NULL);
    if (!ir) return NAN;
    modal_result mr;
    test_modes(ir, rpm * M_PI / 30, 2, &mr);
    double w = mr.nmodes > 0 ? mr.modes[0].freq : NAN;
    if (second) *second = mr.nmodes > 1 ? mr.modes[1].freq : NAN;
    if (zeta) *zeta = mr.nmodes > 0 ? mr.modes[0].zeta : NAN;
    modal_free(&mr);
    ir_free(ir);
    return w;
}

/* The torque at which the first pair's frequency reaches 0: bisection
   between 0.99 and 1.01 T_cr on "the pair is still there" (a positive
   frequency below half the unloaded one, not growing). */
static double zero_of(int elements, double Tcr, double w0)
{
    double lo = 0.99 * Tcr, hi = 1.01 * Tcr;
    for (int k = 0; k < 24; k++) {
        double mid = 0.5 * (lo + hi), z, w = first(mid, elements, 0, NULL, &z);
        if (w > 0 && w < 0.5 * w0 && z > -1e-9)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

int main(void)
{
    double Iz = M_PI * pow(d, 4) / 64, A = M_PI * d * d / 4, Tcr = 2 * M_PI * E * Iz / L;
    double w0 = pow(M_PI / L, 2) * sqrt(E * Iz / (rho * A));
    double f0 = first(0, 40, 0, NULL, NULL);
    printf("T = 0: %.10g rad/s, textbook %.10g rad/s\n", f0, w0);
    CHECK_CLOSE(f0, w0, 1e-6);
    double z10 = zero_of(10, Tcr, w0), z20 = zero_of(20, Tcr, w0);
    double e10 = fabs(z10 / Tcr - 1), e20 = fabs(z20 / Tcr - 1);
    printf("Greenhill T_cr %.8g N*m; frequency zero at %.8g (10 elements, %.2e), %.8g (20, %.2e), "
           "ratio %.1f\n",
           Tcr, z10, e10, z20, e20, e10 / e20);
    CHECK(e20 < 1e-4);
    CHECK(e10 / e20 > 8);
    double Ts = 0.02 * Tcr, wp = first(Ts, 40, 0, NULL, NULL), wm = first(-Ts, 40, 0, NULL, NULL);
    double w2 = first(2 * Ts, 40, 0, NULL, NULL);
    double ratio = (f0 * f0 - w2 * w2) / (f0 * f0 - wp * wp);
    printf("small T: w(+T) %.12g, w(-T) %.12g, shift ratio at 2T/T %.6f\n", wp, wm, ratio);
    CHECK_CLOSE(wm, wp, 1e-11);
    CHECK_CLOSE(ratio, 4.0, 1e-3);
    CHECK(wp < f0);
    return test_report("validation_torque");
}
