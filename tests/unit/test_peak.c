/*
 * test_peak.c — peaks found, not sampled (runtime/peak.h), on closed forms:
 *
 * 1. One mode, a(W) = 1/sqrt((1 − W²)² + (2ζW)²), ζ = 0.01, on a grid of
 *    step 0.3: the maximum at W_p = sqrt(1 − 2ζ²), a_p = 1/(2ζ sqrt(1 − ζ²)),
 *    and the half-power points where a = a_p/√2, from
 *    (1 − W²)² + (2ζW)² = 2 (2ζ)² (1 − ζ²), i.e.
 *    W² = 1 − 2ζ² ± 2ζ sqrt(1 − ζ²)  (Friswell et al. §6.3 with r = W).
 * 2. The same peak with the grid ending between it and its upper
 *    half-power point: PK_BAND_RANGE, AF NaN.
 * 3. Two modes at 1 and 1.03 (ζ = 0.01): the dip between them stays
 *    above the half-power level, PK_BAND_MERGED.
 */
#include "tests/support/testlib.h"

#include "runtime/peak.h"

static double one_mode(void *ctx, double W)
{
    double z = *(const double *)ctx;
    return 1 / sqrt((1 - W * W) * (1 - W * W) + 4 * z * z * W * W);
}

static double two_modes(void *ctx, double W)
{
    (void)ctx;
    double z = 0.01, w2 = 1.03;
    double a = 1 / sqrt((1 - W * W) * (1 - W * W) + 4 * z * z * W * W);
    double r = W / w2, b = 1 / sqrt((1 - r * r) * (1 - r * r) + 4 * z * z * r * r);
    return a + b;
}

int main(void)
{
    double z = 0.01, W[16], a[16];
    int n = 0;
    for (double w = 0.1; w < 2.0; w += 0.3) W[n] = w, a[n] = one_mode(&z, w), n++;
    pk_peak p[4];
    CHECK(pk_find(one_mode, &z, W, a, n, p, 4) == 1);
    double s = 2 * z * sqrt(1 - z * z);
    CHECK_CLOSE(p[0].W, sqrt(1 - 2 * z * z), 1e-9);
    CHECK_CLOSE(p[0].a, 1 / s, 1e-12);
    CHECK(p[0].band == PK_BAND_OK);
    CHECK_CLOSE(p[0].n1, sqrt(1 - 2 * z * z - s), 1e-9);
    CHECK_CLOSE(p[0].n2, sqrt(1 - 2 * z * z + s), 1e-9);
    CHECK_CLOSE(p[0].af, p[0].W / (p[0].n2 - p[0].n1), 1e-12);
    CHECK_CLOSE(p[0].af, 1 / (2 * z), 0.01);

    /* 2: the grid ends at 1.005, below the upper half-power point 1.0099 */
    double W2[3] = {0.9, 1.0, 1.005}, a2[3];
    for (int i = 0; i < 3; i++) a2[i] = one_mode(&z, W2[i]);
    /* grid point 1 is a local maximum only if a(1.0) ≥ a(1.005): it is */
    CHECK(pk_find(one_mode, &z, W2, a2, 3, p, 4) == 1);
    CHECK(p[0].band == PK_BAND_RANGE && isnan(p[0].af));
    CHECK_CLOSE(p[0].W, sqrt(1 - 2 * z * z), 1e-9);

    /* 3: two modes 3 % apart with ζ = 0.01: the dip (≈ 58) above a_p/√2 (≈ 47): merged */
    double W3[64], a3[64];
    n = 0;
    for (double w = 0.8; w < 1.3; w += 0.01) W3[n] = w, a3[n] = two_modes(NULL, w), n++;
    int np = pk_find(two_modes, NULL, W3, a3, n, p, 4);
    CHECK(np >= 1);
    int merged = 0;
    for (int i = 0; i < np; i++) merged |= p[i].band == PK_BAND_MERGED;
    CHECK(merged);
    return test_report("peak");
}
