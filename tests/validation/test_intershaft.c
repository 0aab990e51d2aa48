/*
 * test_intershaft.c — two rigid rotors coupled by an inter-shaft bearing,
 * against a model assembled by hand in this file (independent of whirl's
 * assembly code) and solved with LAPACK.
 *
 * Rotor A (mA, IdA, IpA) has bearings k1 and k4 to ground at −a and +a
 * from its centre and the inter-shaft bearing k3 at +a; rotor B (mB, IdB,
 * IpB) carries the other race of k3 at −b and a bearing k2 to ground at +b.
 * In the x–z plane, with q = (xA, θyA, xB, θyB) and station displacement
 * x + s θy:
 *     k1 stretch  (1, −a, 0, 0)·q
 *     k4 stretch  (1,  a, 0, 0)·q
 *     k3 stretch  (1,  a, −1, b)·q
 *     k2 stretch  (0,  0, 1, b)·q
 * so K = Σ k v vᵀ and M = diag(mA, IdA, mB, IdB).  At rest each frequency
 * appears twice (x and y planes).  Spinning (ΩA, ΩB = 1.5 ΩA), the full
 * 8-DOF problem adds gyroscopic couplings Ω Ip between θx and θy of each
 * rotor; it is solved here in first-order form with dgeev.
 */
#include "tests/support/testlib.h"

#include <complex.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

static const double mA = 8, IdA = 0.3, IpA = 0.1, a = 0.15, mB = 3, IdB = 0.05, IpB = 0.08;
static const double b = 0.1, k1 = 2e6, k2 = 1e6, k3 = 5e6, k4 = 3e6;

static const char *text =
    "rigid A { speed 0 rpm; mass 8 kg; Id 0.3 kg*m^2; Ip 0.1 kg*m^2;\n"
    "  station L at -150 mm; station R at 150 mm; }\n"
    "rigid B { speed 1.5 * A.speed; mass 3 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  station L at -100 mm; station R at 100 mm; }\n"
    "bearing K1 at A.L { k 2e6 N/m; }\n"
    "bearing K4 at A.R { k 3e6 N/m; }\n"
    "bearing K3 at A.R to B.L { k 5e6 N/m; }\n"
    "bearing K2 at B.R { k 1e6 N/m; }\n";

static void planar_stiffness(double K[16])
{
    const double v[4][4] = {{1, -a, 0, 0}, {1, a, 0, 0}, {1, a, -1, b}, {0, 0, 1, b}};
    const double k[4] = {k1, k4, k3, k2};
    memset(K, 0, 16 * sizeof *K);
    for (int s = 0; s < 4; s++)
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) K[i * 4 + j] += k[s] * v[s][i] * v[s][j];
}

static int cmp(const void *x, const void *y)
{
    double p = *(const double *)x, q = *(const double *)y;
    return p < q ? -1 : p > q;
}

static void at_rest(const ir_model *ir)
{
    double K[16], M[16] = {0};
    planar_stiffness(K);
    M[0] = mA, M[5] = IdA, M[10] = mB, M[15] = IdB;
    double w[4];
    CHECK(LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, 'N', 'U', 4, K, 4, M, 4, w) == 0);
    modal_result mr;
    test_modes(ir, 0.0, 8, &mr);
    CHECK(mr.nmodes == 8);
    for (int i = 0; i < 4 && 2 * i + 1 < mr.nmodes; i++) {
        CHECK_CLOSE(mr.modes[2 * i].freq, sqrt(w[i]), 1e-10);
        CHECK_CLOSE(mr.modes[2 * i + 1].freq, sqrt(w[i]), 1e-10);
    }
    modal_free(&mr);
}

/* Hand-built 8-DOF gyroscopic system, q = (xA, yA, θxA, θyA, xB, yB, θxB, θyB). */
static void spinning(const ir_model *ir, double WA)
{
    const int n = 8, N = 16;
    double Kp[16], K[64] = {0}, G[64] = {0};
    planar_stiffness(Kp);
    /* x–z plane uses (x, θy); y–z plane uses (y, −θx): y_s = y − s θx */
    const int ix[4] = {0, 3, 4, 7}, iy[4] = {1, 2, 5, 6};
    const double sy[4] = {1, -1, 1, -1};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            K[ix[i] * n + ix[j]] += Kp[i * 4 + j];
            K[iy[i] * n + iy[j]] += sy[i] * sy[j] * Kp[i * 4 + j];
        }
    double mass[8] = {mA, mA, IdA, IdA, mB, mB, IdB, IdB};
    double WB = 1.5 * WA;
    G[2 * n + 3] = WA * IpA, G[3 * n + 2] = -WA * IpA; /* Id θ̈x + Ω Ip θ̇y = ... */
    G[6 * n + 7] = WB * IpB, G[7 * n + 6] = -WB * IpB;
    /* first-order form x' = A x, A = [0 I; −M⁻¹K −M⁻¹G] (M diagonal) */
    double A[256] = {0}, wr[16], wi[16];
    for (int i = 0; i < n; i++) {
        A[i * N + n + i] = 1;
        for (int j = 0; j < n; j++) {
            A[(n + i) * N + j] = -K[i * n + j] / mass[i];
            A[(n + i) * N + n + j] = -G[i * n + j] / mass[i];
        }
    }
    CHECK(LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', N, A, N, wr, wi, NULL, 1, NULL, 1) == 0);
    double f[16];
    int nf = 0;
    for (int i = 0; i < N; i++)
        if (wi[i] > 0) f[nf++] = wi[i];
    qsort(f, (size_t)nf, sizeof *f, cmp);
    modal_result mr;
    test_modes(ir, WA, 8, &mr);
    CHECK(mr.nmodes == nf);
    for (int i = 0; i < nf && i < mr.nmodes; i++) CHECK_CLOSE(mr.modes[i].freq, f[i], 1e-9);
    modal_free(&mr);
}

int main(void)
{
    ir_model *ir = test_compile(text);
    at_rest(ir);
    spinning(ir, 800.0);
    spinning(ir, 2500.0);
    ir_free(ir);
    return test_report("intershaft");
}
