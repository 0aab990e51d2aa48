/*
 * test_rng.c — the Monte Carlo generator (runtime/base/rng.h): SplitMix64's
 * first outputs from state 0 as the reference code gives them
 * (prng.di.unimi.it/splitmix64.c: e220a8397b1dcdaf, 6e789e6aa1b965f4,
 * 06c45d188009454f); a sample's stream depends on (seed, index) alone; the
 * normal deviates of 200 000 draws have mean 0, variance 1, and the
 * fraction beyond 1.96 the normal law's 5 % (each within 4 standard errors:
 * 1/√N, √(2/N), √(p(1−p)/N)).
 */
#include "tests/support/testlib.h"

#include "runtime/base/rng.h"

#include <math.h>

int main(void)
{
    rng r = {.x = 0};
    CHECK(rng_next(&r) == UINT64_C(0xe220a8397b1dcdaf));
    CHECK(rng_next(&r) == UINT64_C(0x6e789e6aa1b965f4));
    CHECK(rng_next(&r) == UINT64_C(0x06c45d188009454f));

    rng a = rng_stream(7, 12), b = rng_stream(7, 12), c = rng_stream(7, 13), d = rng_stream(8, 12);
    uint64_t a1 = rng_next(&a);
    CHECK(a1 == rng_next(&b));
    CHECK(a1 != rng_next(&c));
    CHECK(a1 != rng_next(&d));

    enum { N = 200000 };
    double sum = 0, ss = 0, umin = 1, umax = 0;
    long beyond = 0;
    for (long i = 0; i < N; i++) {
        rng s = rng_stream(2026, (uint64_t)i); /* first draws of many streams */
        double z = rng_normal(&s);
        sum += z, ss += z * z;
        beyond += fabs(z) > 1.959963984540054;
        double u = rng_uniform(&s);
        umin = fmin(umin, u), umax = fmax(umax, u);
    }
    double mean = sum / N, var = ss / N - mean * mean, p = (double)beyond / N;
    CHECK_NEAR(mean, 0.0, 4 / sqrt(N));
    CHECK_NEAR(var, 1.0, 4 * sqrt(2.0 / N));
    CHECK_NEAR(p, 0.05, 4 * sqrt(0.05 * 0.95 / N));
    CHECK(umin >= 0 && umax < 1 && umin < 1e-3 && umax > 1 - 1e-3);
    printf("200000 normals: mean %.5f, variance %.5f, P(|z| > 1.96) %.5f\n", mean, var, p);
    return test_report("rng");
}
