/*
 * test_jeffcott.c — the Jeffcott rotor: a point-mass disk at midspan of a
 * massless shaft on two supports.  Independent value: the whirl frequency
 * ω = sqrt(k/m) with k the midspan stiffness from beam theory,
 *     1/k = L³/(48 E I) + L/(4 κ G A) + 1/(2 k_b)
 * (bending, Timoshenko shear deflection of a centrally loaded simply
 * supported beam — Timoshenko & Gere, Mechanics of Materials, §9.11 — and
 * the two supports in series, each carrying half the load).  The FE model
 * condenses a static point load exactly, so agreement is to round-off.
 * Also the rigid-body form: a rigid rotor on two springs, ω = sqrt(2k/m).
 */
#include "tests/support/testlib.h"

#include "runtime/laws/shaft.h"

#include <stdlib.h>

static void flexible_jeffcott(void)
{
    const double L = 0.5, d = 0.010, E = 211e9, nu = 0.3, m = 1.0, kb = 1e12;
    const char *text = "material steel { density 0 kg/m^3; E 211 GPa; poisson 0.3; }\n"
                       "rotor R { speed 0 rpm;\n"
                       "  shaft steel { section 250 mm od 10 mm elements 3; section 250 mm od 10 "
                       "mm elements 5; }\n"
                       "  disk D at 250 mm { mass 1 kg; } }\n"
                       "bearing A at R:0 mm { k 1e12 N/m; }\n"
                       "bearing B at R:500 mm { k 1e12 N/m; }\n";
    ir_model *ir = test_compile(text);
    double Iz = M_PI * pow(d, 4) / 64, A = M_PI * d * d / 4, G = E / (2 * (1 + nu));
    double kappa = 6 * (1 + nu) / (7 + 6 * nu); /* Cowper, solid circle */
    double k = 1.0 / (L * L * L / (48 * E * Iz) + L / (4 * kappa * G * A) + 1.0 / (2 * kb));
    double w = sqrt(k / m);
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    CHECK(mr.nmodes >= 2);
    CHECK_CLOSE(mr.modes[0].freq, w, 1e-9);
    CHECK_CLOSE(mr.modes[1].freq, w, 1e-9);
    CHECK(mr.singular_mass); /* massless shaft rotations: generalized solver path */
    /* pure Euler–Bernoulli would be 0.044 % stiffer: the shear term is really in */
    CHECK(mr.modes[0].freq < sqrt(48 * E * Iz / (L * L * L) / m) * (1 - 3e-4));
    modal_free(&mr);
    ir_free(ir);
}

static void rigid_jeffcott(void)
{
    /* m = 10 kg on two 1 MN/m springs at ±0.2 m from the centre of mass */
    const char *text =
        "rigid R { speed 0 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
        "  station A at 0 mm; station B at 400 mm; }\n"
        "bearing BA at R.A { k 1e6 N/m; }\n"
        "bearing BB at R.B { k 1e6 N/m; }\n";
    ir_model *ir = test_compile(text);
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    /* translation sqrt(2k/m) = 447.21 rad/s; tilting sqrt(2 k a²/Id) = 400 rad/s */
    CHECK(mr.nmodes == 4);
    CHECK_CLOSE(mr.modes[0].freq, sqrt(2e6 * 0.04 / 0.5), 1e-12);
    CHECK_CLOSE(mr.modes[2].freq, sqrt(2e6 / 10.0), 1e-12);
    CHECK_CLOSE(mr.modes[3].freq, sqrt(2e6 / 10.0), 1e-12);
    CHECK(!mr.singular_mass);
    modal_free(&mr);
    ir_free(ir);
}

int main(void)
{
    flexible_jeffcott();
    rigid_jeffcott();
    return test_report("jeffcott");
}
