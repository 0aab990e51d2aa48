/*
 * test_torsion_axial.c — torsional and axial DOFs (`dofs lateral+torsion`,
 * `dofs all`) against closed forms.
 *
 * 1. Two disks (polar Ip1, Ip2) on a massless shaft of torsional stiffness
 *    kt = GJ/L: ω = sqrt(kt (Ip1 + Ip2) / (Ip1 Ip2)) (Rao, Mechanical
 *    Vibrations, §5.3); exact, the bar element is exact in statics.
 * 2. A uniform free–free shaft in torsion meshed by N equal two-node bars
 *    with consistent mass: the discrete frequencies are exactly
 *        ω_h² = (6 c²/h²) (1 − cos kh) / (2 + cos kh),   k = nπ/L, c² = G/ρ
 *    (the dispersion relation of the consistent linear element; Hughes,
 *    The Finite Element Method, §9.2), which tends to the continuum nπc/L.
 * 3. Axial: two masses on a massless shaft of stiffness EA/L,
 *    ω = sqrt(EA/L (m1 + m2)/(m1 m2)).
 * Torsional and axial modes have no lateral motion: whirl "none".
 */
#include "tests/support/testlib.h"

#include <stdlib.h>

/* The lowest nonzero frequency of a mode without lateral motion. */
static int nonlateral(const modal_result *mr, int which, double *w)
{
    int seen = 0;
    for (int i = 0; i < mr->nmodes; i++)
        if (mr->modes[i].whirl == WHIRL_NONLATERAL && seen++ == which) {
            *w = mr->modes[i].freq;
            return 1;
        }
    return 0;
}

static void two_disk_torsion(void)
{
    const double L = 0.4, d = 0.02, G = 80e9, Ip1 = 0.05, Ip2 = 0.02;
    ir_model *ir = test_compile(
        "dofs lateral + torsion;\n"
        "material m0 { density 0 kg/m^3; E 208 GPa; G 80 GPa; }\n"
        "rotor R { speed 0 rpm; shaft m0 { section 400 mm od 20 mm elements 3; }\n"
        "  disk A at 0 mm { mass 5 kg; Id 0.03 kg*m^2; Ip 0.05 kg*m^2; }\n"
        "  disk B at 400 mm { mass 2 kg; Id 0.012 kg*m^2; Ip 0.02 kg*m^2; } }\n"
        "bearing K1 at R:0 mm { k 1e7 N/m; }\nbearing K2 at R:400 mm { k 1e7 N/m; }\n");
    double kt = G * M_PI * pow(d, 4) / 32 / L;
    modal_result mr;
    test_modes(ir, 0.0, 12, &mr);
    double w = 0;
    CHECK(nonlateral(&mr, 0, &w));
    CHECK_CLOSE(w, sqrt(kt * (Ip1 + Ip2) / (Ip1 * Ip2)), 1e-10);
    CHECK(mr.nrigid == 1); /* free rotation about the axis */
    modal_free(&mr);
    ir_free(ir);
}

static void uniform_torsion(void)
{
    const double L = 1.0, rho = 7850, G = 80e9;
    const int N = 20;
    ir_model *ir =
        test_compile("dofs lateral + torsion;\n"
                     "material st { density 7850 kg/m^3; E 208 GPa; G 80 GPa; }\n"
                     "rotor R { speed 0 rpm; shaft st { section 1 m od 30 mm elements 20; } }\n"
                     "bearing K1 at R:0 m { rigid; }\nbearing K2 at R:1 m { rigid; }\n");
    modal_result mr;
    test_modes(ir, 0.0, 40, &mr);
    double c2 = G / rho, h = L / N;
    for (int n = 1; n <= 3; n++) {
        double k = n * M_PI / L, w = 0;
        double wh = sqrt(6 * c2 / (h * h) * (1 - cos(k * h)) / (2 + cos(k * h)));
        CHECK(nonlateral(&mr, n - 1, &w));
        CHECK_CLOSE(w, wh, 1e-10);
        CHECK(w > k * sqrt(c2)); /* consistent mass: above the continuum */
        CHECK_CLOSE(w, k * sqrt(c2), 0.01);
    }
    modal_free(&mr);
    ir_free(ir);
}

static void axial_pair(void)
{
    const double L = 0.3, d = 0.01, E = 200e9, m1 = 4, m2 = 1;
    ir_model *ir = test_compile(
        "dofs all;\n"
        "material m0 { density 0 kg/m^3; E 200 GPa; poisson 0.3; }\n"
        "rotor R { speed 0 rpm; shaft m0 { section 300 mm od 10 mm elements 2; }\n"
        "  disk A at 0 mm { mass 4 kg; Id 0.01 kg*m^2; Ip 0.02 kg*m^2; }\n"
        "  disk B at 300 mm { mass 1 kg; Id 0.002 kg*m^2; Ip 0.004 kg*m^2; } }\n"
        "bearing K1 at R:0 mm { k 1e7 N/m; }\nbearing K2 at R:300 mm { k 1e7 N/m; }\n");
    double ka = E * M_PI * d * d / 4 / L;
    modal_result mr;
    test_modes(ir, 0.0, 20, &mr);
    double want = sqrt(ka * (m1 + m2) / (m1 * m2)),
           tors = sqrt(200e9 / 2.6 * M_PI * pow(d, 4) / 32 / L * (0.024) / (0.02 * 0.004));
    int found = 0;
    for (int i = 0; i < mr.nmodes; i++) {
        const modal_mode *md = &mr.modes[i];
        if (md->whirl != WHIRL_NONLATERAL) continue;
        if (fabs(md->freq - want) < 1e-8 * want) found |= 1;
        if (fabs(md->freq - tors) < 1e-8 * tors) found |= 2;
    }
    CHECK(found == 3);     /* the axial and the torsional mode */
    CHECK(mr.nrigid == 2); /* free axial translation and free spin */
    modal_free(&mr);
    ir_free(ir);
}

int main(void)
{
    two_disk_torsion();
    uniform_torsion();
    axial_pair();
    return test_report("torsion_axial");
}
