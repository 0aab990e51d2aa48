/*
 * test_supports.c — bearing variants against small closed forms.
 *
 * 1. Damping: a rigid rotor translating on two isotropic bearings (k, c
 *    each) is a one-DOF oscillator per direction: ωn = sqrt(2k/m),
 *    ζ = 2c / (2 sqrt(2k m)), damped ωd = ωn sqrt(1 − ζ²), and the log
 *    decrement δ = 2πζ/sqrt(1 − ζ²) (Rao, Mechanical Vibrations, §2.6).
 * 2. Anisotropy: kxx ≠ kyy splits translation into sqrt(2kxx/m) and
 *    sqrt(2kyy/m), both with straight-line (planar) orbits at rest.
 * 3. Pedestal: rotor mass m on a bearing k1 to a pedestal mass mp on k2 to
 *    ground (per direction): det([k1 −k1; −k1 k1+k2] − ω² diag(m, mp)) = 0,
 *    i.e. m mp ω⁴ − (k1 (m + mp) + k2 m) ω² + k1 k2 = 0.
 * 4. Cross-coupled stiffness kxy = −kyx = q on an isotropic k, no damping:
 *    the translational eigenvalues are λ² = −(2k ± 2iq)/m, so one of the
 *    pair grows: Re λ > 0 (the classic destabilising follower force).
 */
#include "tests/support/testlib.h"

#include <complex.h>

static void damped(void)
{
    const double m = 10, k = 1e6, c = 400;
    ir_model *ir =
        test_compile("rigid R { speed 0 rpm; mass 10 kg; Id 0.1 kg*m^2; Ip 0.05 kg*m^2;\n"
                     "  station A at -200 mm; station B at 200 mm; }\n"
                     "bearing BA at R.A { k 1e6 N/m; c 400 N*s/m; }\n"
                     "bearing BB at R.B { k 1e6 N/m; c 400 N*s/m; }\n");
    double wn = sqrt(2 * k / m), zeta = 2 * c / (2 * sqrt(2 * k * m));
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    /* tilt: Id θ̈ + 2c a² θ̇ + 2k a² θ = 0 → ωn = sqrt(2 k a²/Id) = 565.7 > 447.2 */
    CHECK(mr.nmodes == 4);
    CHECK_CLOSE(mr.modes[0].wn, wn, 1e-10);
    CHECK_CLOSE(mr.modes[0].zeta, zeta, 1e-10);
    CHECK_CLOSE(mr.modes[0].freq, wn * sqrt(1 - zeta * zeta), 1e-10);
    CHECK_CLOSE(mr.modes[0].logdec, 2 * M_PI * zeta / sqrt(1 - zeta * zeta), 1e-9);
    modal_free(&mr);
    ir_free(ir);
}

static void anisotropic(void)
{
    const double m = 10;
    ir_model *ir =
        test_compile("rigid R { speed 0 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.05 kg*m^2;\n"
                     "  station A at -200 mm; station B at 200 mm; }\n"
                     "bearing BA at R.A { kxx 1e6 N/m; kyy 4e5 N/m; }\n"
                     "bearing BB at R.B { kxx 1e6 N/m; kyy 4e5 N/m; }\n");
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    /* tilt: sqrt(2 k a²/Id) = 178.9 (y), 282.8 (x); translation 282.8 (y), 447.2 (x) */
    double want[4] = {sqrt(2 * 4e5 * 0.04 / 0.5), sqrt(2 * 4e5 / m), sqrt(2 * 1e6 * 0.04 / 0.5),
                      sqrt(2 * 1e6 / m)};
    CHECK(mr.nmodes == 4);
    CHECK_CLOSE(mr.modes[0].freq, want[0], 1e-10);
    CHECK_CLOSE(mr.modes[3].freq, want[3], 1e-10);
    /* 282.84 appears twice (y translation and x tilt, equal by construction) */
    CHECK_CLOSE(mr.modes[1].freq, want[1], 1e-10);
    CHECK_CLOSE(mr.modes[2].freq, want[2], 1e-10);
    CHECK(mr.modes[0].whirl == WHIRL_PLANAR && mr.modes[3].whirl == WHIRL_PLANAR);
    modal_free(&mr);
    ir_free(ir);
}

static void pedestal(void)
{
    const double m = 10, mp = 25, k1 = 2e6, k2 = 5e6;
    ir_model *ir =
        test_compile("rigid R { speed 0 rpm; mass 10 kg; Id 0 kg*m^2; Ip 0 kg*m^2; }\n"
                     "bearing B at R:0 mm { k 2e6 N/m; pedestal { mass 25 kg; k 5e6 N/m; } }\n");
    double a = m * mp, b = -(k1 * (m + mp) + k2 * m), c = k1 * k2;
    double w1 = sqrt((-b - sqrt(b * b - 4 * a * c)) / (2 * a));
    double w2 = sqrt((-b + sqrt(b * b - 4 * a * c)) / (2 * a));
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    CHECK(mr.nmodes == 4);
    CHECK(mr.singular_mass); /* Id = Ip = 0: the rotations are massless */
    CHECK_CLOSE(mr.modes[0].freq, w1, 1e-10);
    CHECK_CLOSE(mr.modes[1].freq, w1, 1e-10);
    CHECK_CLOSE(mr.modes[2].freq, w2, 1e-10);
    CHECK_CLOSE(mr.modes[3].freq, w2, 1e-10);
    modal_free(&mr);
    ir_free(ir);
}

static void cross_coupled(void)
{
    const double m = 10, k = 1e6, q = 2e5;
    ir_model *ir =
        test_compile("rigid R { speed 0 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.05 kg*m^2;\n"
                     "  station A at -200 mm; station B at 200 mm; }\n"
                     "bearing BA at R.A { k 1e6 N/m; kxy 2e5 N/m; kyx -2e5 N/m; }\n"
                     "bearing BB at R.B { k 1e6 N/m; kxy 2e5 N/m; kyx -2e5 N/m; }\n");
    modal_result mr;
    test_modes(ir, 0.0, 4, &mr);
    double complex l2 = -(2 * k + 2 * I * q) / m, lam = csqrt(l2);
    if (creal(lam) < 0) lam = -lam; /* the growing root */
    int found = 0;
    for (int i = 0; i < mr.nmodes; i++)
        if (cabs(mr.modes[i].lambda - lam) < 1e-9 * cabs(lam) ||
            cabs(mr.modes[i].lambda - conj(lam)) < 1e-9 * cabs(lam))
            found = 1;
    CHECK(found);
    CHECK(mr.nunstable >= 1);
    modal_free(&mr);
    ir_free(ir);
}

int main(void)
{
    damped();
    anisotropic();
    pedestal();
    cross_coupled();
    return test_report("supports");
}
