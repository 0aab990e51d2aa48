/*
 * test_shaft_element.c — the Timoshenko shaft element against closed forms.
 *
 * Stiffness with shear (Przemieniecki, Theory of Matrix Structural
 * Analysis, 1968, eq. 5.116), planar DOFs (w1, β1, w2, β2):
 *   K = EI/((1+φ)L³) [12 6L −12 6L; 6L (4+φ)L² −6L (2−φ)L²; ...]
 * Euler–Bernoulli limit (φ = 0): consistent mass ρAL/420 [156 22L 54 −13L ...]
 * and rotary inertia ρI/(30L) [36 3L −36 3L; 3L 4L² −3L −L²; ...] (Archer
 * 1963; Friswell et al. 2010, eqs. 5.61–5.63).  Cowper's shear coefficient:
 * 6(1+ν)/(7+6ν) for a solid circle, 2(1+ν)/(4+3ν) for a thin tube.
 * Plus structure: symmetry, skew G, rigid-body modes of K, total mass.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/shaft.h"

static const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
static const double sy[4] = {1, -1, 1, -1};

static void stiffness_with_shear(void)
{
    shaft_props p = shaft_properties(0.1, 0.05, 0.0, 7850, 210e9, 80.77e9);
    double M[64], G[64], K[64];
    shaft_lateral_matrices(&p, M, G, K);
    double L = p.L, f = p.phi, c = p.EI / ((1 + f) * L * L * L);
    double Kc[4][4] = {{12, 6 * L, -12, 6 * L},
                       {6 * L, (4 + f) * L * L, -6 * L, (2 - f) * L * L},
                       {-12, -6 * L, 12, -6 * L},
                       {6 * L, (2 - f) * L * L, -6 * L, (4 + f) * L * L}};
    CHECK(p.phi > 0.1); /* a short, thick element: shear matters */
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double want = c * Kc[i][j], scale = c * L * L;
            CHECK_NEAR(K[ix[i] * 8 + ix[j]], want, 1e-12 * scale);
            CHECK_NEAR(K[iy[i] * 8 + iy[j]], sy[i] * sy[j] * want, 1e-12 * scale);
        }
}

static void euler_bernoulli_limit(void)
{
    shaft_props p = shaft_properties(0.3, 0.04, 0.01, 7850, 210e9, 80.77e9);
    p.phi = 0;
    p.kGA = 0; /* with φ = 0 the rotation equals the slope: no shear strain */
    double M[64], G[64], K[64];
    shaft_lateral_matrices(&p, M, G, K);
    double L = p.L, cm = p.rhoA * L / 420, cr = p.rhoI / (30 * L), ck = p.EI / (L * L * L);
    double Mt[4][4] = {{156, 22 * L, 54, -13 * L},
                       {22 * L, 4 * L * L, 13 * L, -3 * L * L},
                       {54, 13 * L, 156, -22 * L},
                       {-13 * L, -3 * L * L, -22 * L, 4 * L * L}};
    double Mr[4][4] = {{36, 3 * L, -36, 3 * L},
                       {3 * L, 4 * L * L, -3 * L, -L * L},
                       {-36, -3 * L, 36, -3 * L},
                       {3 * L, -L * L, -3 * L, 4 * L * L}};
    double Ke[4][4] = {{12, 6 * L, -12, 6 * L},
                       {6 * L, 4 * L * L, -6 * L, 2 * L * L},
                       {-12, -6 * L, 12, -6 * L},
                       {6 * L, 2 * L * L, -6 * L, 4 * L * L}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double m = cm * Mt[i][j] + cr * Mr[i][j];
            CHECK_NEAR(M[ix[i] * 8 + ix[j]], m, 1e-12 * cm * 156);
            CHECK_NEAR(K[ix[i] * 8 + ix[j]], ck * Ke[i][j], 1e-12 * ck * 12);
            /* gyroscopic coupling: G[y-plane i][x-plane j] = −sy_i (ρJ/ρI) Mr_ij, ρJ = 2ρI */
            CHECK_NEAR(G[iy[i] * 8 + ix[j]], -sy[i] * 2 * cr * Mr[i][j], 1e-12 * cr * 36);
        }
}

static void structure(void)
{
    shaft_props p = shaft_properties(0.25, 0.08, 0.05, 7850, 210e9, 80.77e9);
    double M[64], G[64], K[64];
    shaft_lateral_matrices(&p, M, G, K);
    double kscale = p.EI / (p.L * p.L * p.L), mscale = p.rhoA * p.L;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            CHECK_NEAR(M[i * 8 + j], M[j * 8 + i], 1e-14 * mscale);
            CHECK_NEAR(K[i * 8 + j], K[j * 8 + i], 1e-12 * kscale);
            CHECK_NEAR(G[i * 8 + j], -G[j * 8 + i], 1e-14 * mscale);
        }
    /* rigid translation in x, and rigid rotation about y: x = z, θy = 1 */
    double tr[8] = {1, 0, 0, 0, 1, 0, 0, 0}, rot[8] = {0, 0, 0, 1, p.L, 0, 0, 1};
    double total = 0;
    for (int i = 0; i < 8; i++) {
        double kt = 0, kr = 0;
        for (int j = 0; j < 8; j++) {
            kt += K[i * 8 + j] * tr[j];
            kr += K[i * 8 + j] * rot[j];
            total += tr[i] * M[i * 8 + j] * tr[j];
        }
        CHECK_NEAR(kt, 0, 1e-9 * kscale);
        CHECK_NEAR(kr, 0, 1e-9 * kscale);
    }
    CHECK_CLOSE(total, p.rhoA * p.L, 1e-13);
}

static void shear_coefficient(void)
{
    CHECK_CLOSE(shaft_cowper_kappa(1.0, 0.0, 0.3), 6 * 1.3 / (7 + 1.8), 1e-15);
    CHECK_CLOSE(shaft_cowper_kappa(1.0, 0.999999, 0.3), 2 * 1.3 / (4 + 0.9), 1e-5);
    /* 80/90 mm tube, ν = 0.3 by hand: m = 0.888889, m² = 0.790123, (1+m²)² = 3.204540,
       κ = 6·1.3·3.204540 / (8.8·3.204540 + 23.6·0.790123)
         = 24.99541 / (28.19995 + 18.64691) = 24.99541 / 46.84686 = 0.533556 */
    CHECK_CLOSE(shaft_cowper_kappa(0.09, 0.08, 0.3), 0.533556, 2e-6);
}

int main(void)
{
    stiffness_with_shear();
    euler_bernoulli_limit();
    structure();
    shear_coefficient();
    return test_report("shaft_element");
}
