/*
 * angle.h — sin and cos of one angle together, cheaply, for the laws that
 * turn a frame by a rotor's angle at every call (rolling.h's cage, from
 * the rotors' angles θ at each Runge–Kutta stage).  glibc's sincos takes
 * about 135 instructions at the angles a run reaches (hundreds of
 * radians); this takes about 60 inlined (docs/performance.md, "Runge–Kutta
 * in generated solvers and the RK4 step", 2026-12-17 night), within
 * ANGLE_ULPS of the exact sin x and cos x, in units of their last place
 * or of ½'s where they are smaller (an error against the unit vector
 * (cos x, sin x); 0.98 measured: tests/unit/test_angle.c, against sinl
 * and cosl).  The table comes from 60-digit values (a Python script with
 * the decimal module: cos and sin of 2πj/128 by their series, rounded to
 * the nearest double).
 *
 * x = j·2π/128 + d, j the nearest integer to x·128/(2π) and d by Cody and
 * Waite's reduction (2π/128 in three parts, the first two of 25 bits, so
 * j times them is exact for |x| ≤ 2²²): |d| ≤ π/128 + ε.  sin d and
 * 1 − cos d by their Taylor series to d⁷ and d⁸ (the next terms are below
 * 1e-20), then the angle sums
 *     cos x = c_j − (c_j (1 − cos d) + s_j sin d),
 *     sin x = s_j + (c_j sin d − s_j (1 − cos d))
 * with (c_j, s_j) = (cos, sin)(j·2π/128) from the table below (rounded to
 * nearest).  Beyond |x| = 2²² (or not finite): the C
 * library's sin and cos.
 */
#ifndef WHIRL_KERNEL_ANGLE_H
#define WHIRL_KERNEL_ANGLE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

enum { ANGLE_STEPS = 128 };
#define ANGLE_ULPS 1

/* clang-format off */
static const double angle_table[ANGLE_STEPS][2] = {
    {0x1.0000000000000p+0, 0x0.0p+0}, {0x1.ff621e3796d7ep-1, 0x1.91f65f10dd814p-5},
    {0x1.fd88da3d12526p-1, 0x1.917a6bc29b42cp-4}, {0x1.fa7557f08a517p-1, 0x1.2c8106e8e613ap-3},
    {0x1.f6297cff75cb0p-1, 0x1.8f8b83c69a60bp-3}, {0x1.f0a7efb9230d7p-1, 0x1.f19f97b215f1bp-3},
    {0x1.e9f4156c62ddap-1, 0x1.294062ed59f06p-2}, {0x1.e212104f686e5p-1, 0x1.58f9a75ab1fddp-2},
    {0x1.d906bcf328d46p-1, 0x1.87de2a6aea963p-2}, {0x1.ced7af43cc773p-1, 0x1.b5d1009e15cc0p-2},
    {0x1.c38b2f180bdb1p-1, 0x1.e2b5d3806f63bp-2}, {0x1.b728345196e3ep-1, 0x1.073879922ffeep-1},
    {0x1.a9b66290ea1a3p-1, 0x1.1c73b39ae68c8p-1}, {0x1.9b3e047f38741p-1, 0x1.30ff7fce17035p-1},
    {0x1.8bc806b151741p-1, 0x1.44cf325091dd6p-1}, {0x1.7b5df226aafafp-1, 0x1.57d69348ceca0p-1},
    {0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1}, {0x1.57d69348ceca0p-1, 0x1.7b5df226aafafp-1},
    {0x1.44cf325091dd6p-1, 0x1.8bc806b151741p-1}, {0x1.30ff7fce17035p-1, 0x1.9b3e047f38741p-1},
    {0x1.1c73b39ae68c8p-1, 0x1.a9b66290ea1a3p-1}, {0x1.073879922ffeep-1, 0x1.b728345196e3ep-1},
    {0x1.e2b5d3806f63bp-2, 0x1.c38b2f180bdb1p-1}, {0x1.b5d1009e15cc0p-2, 0x1.ced7af43cc773p-1},
    {0x1.87de2a6aea963p-2, 0x1.d906bcf328d46p-1}, {0x1.58f9a75ab1fddp-2, 0x1.e212104f686e5p-1},
    {0x1.294062ed59f06p-2, 0x1.e9f4156c62ddap-1}, {0x1.f19f97b215f1bp-3, 0x1.f0a7efb9230d7p-1},
    {0x1.8f8b83c69a60bp-3, 0x1.f6297cff75cb0p-1}, {0x1.2c8106e8e613ap-3, 0x1.fa7557f08a517p-1},
    {0x1.917a6bc29b42cp-4, 0x1.fd88da3d12526p-1}, {0x1.91f65f10dd814p-5, 0x1.ff621e3796d7ep-1},
    {0x0.0p+0, 0x1.0000000000000p+0}, {-0x1.91f65f10dd814p-5, 0x1.ff621e3796d7ep-1},
    {-0x1.917a6bc29b42cp-4, 0x1.fd88da3d12526p-1}, {-0x1.2c8106e8e613ap-3, 0x1.fa7557f08a517p-1},
    {-0x1.8f8b83c69a60bp-3, 0x1.f6297cff75cb0p-1}, {-0x1.f19f97b215f1bp-3, 0x1.f0a7efb9230d7p-1},
    {-0x1.294062ed59f06p-2, 0x1.e9f4156c62ddap-1}, {-0x1.58f9a75ab1fddp-2, 0x1.e212104f686e5p-1},
    {-0x1.87de2a6aea963p-2, 0x1.d906bcf328d46p-1}, {-0x1.b5d1009e15cc0p-2, 0x1.ced7af43cc773p-1},
    {-0x1.e2b5d3806f63bp-2, 0x1.c38b2f180bdb1p-1}, {-0x1.073879922ffeep-1, 0x1.b728345196e3ep-1},
    {-0x1.1c73b39ae68c8p-1, 0x1.a9b66290ea1a3p-1}, {-0x1.30ff7fce17035p-1, 0x1.9b3e047f38741p-1},
    {-0x1.44cf325091dd6p-1, 0x1.8bc806b151741p-1}, {-0x1.57d69348ceca0p-1, 0x1.7b5df226aafafp-1},
    {-0x1.6a09e667f3bcdp-1, 0x1.6a09e667f3bcdp-1}, {-0x1.7b5df226aafafp-1, 0x1.57d69348ceca0p-1},
    {-0x1.8bc806b151741p-1, 0x1.44cf325091dd6p-1}, {-0x1.9b3e047f38741p-1, 0x1.30ff7fce17035p-1},
    {-0x1.a9b66290ea1a3p-1, 0x1.1c73b39ae68c8p-1}, {-0x1.b728345196e3ep-1, 0x1.073879922ffeep-1},
    {-0x1.c38b2f180bdb1p-1, 0x1.e2b5d3806f63bp-2}, {-0x1.ced7af43cc773p-1, 0x1.b5d1009e15cc0p-2},
    {-0x1.d906bcf328d46p-1, 0x1.87de2a6aea963p-2}, {-0x1.e212104f686e5p-1, 0x1.58f9a75ab1fddp-2},
    {-0x1.e9f4156c62ddap-1, 0x1.294062ed59f06p-2}, {-0x1.f0a7efb9230d7p-1, 0x1.f19f97b215f1bp-3},
    {-0x1.f6297cff75cb0p-1, 0x1.8f8b83c69a60bp-3}, {-0x1.fa7557f08a517p-1, 0x1.2c8106e8e613ap-3},
    {-0x1.fd88da3d12526p-1, 0x1.917a6bc29b42cp-4}, {-0x1.ff621e3796d7ep-1, 0x1.91f65f10dd814p-5},
    {-0x1.0000000000000p+0, 0x0.0p+0}, {-0x1.ff621e3796d7ep-1, -0x1.91f65f10dd814p-5},
    {-0x1.fd88da3d12526p-1, -0x1.917a6bc29b42cp-4}, {-0x1.fa7557f08a517p-1, -0x1.2c8106e8e613ap-3},
    {-0x1.f6297cff75cb0p-1, -0x1.8f8b83c69a60bp-3}, {-0x1.f0a7efb9230d7p-1, -0x1.f19f97b215f1bp-3},
    {-0x1.e9f4156c62ddap-1, -0x1.294062ed59f06p-2}, {-0x1.e212104f686e5p-1, -0x1.58f9a75ab1fddp-2},
    {-0x1.d906bcf328d46p-1, -0x1.87de2a6aea963p-2}, {-0x1.ced7af43cc773p-1, -0x1.b5d1009e15cc0p-2},
    {-0x1.c38b2f180bdb1p-1, -0x1.e2b5d3806f63bp-2}, {-0x1.b728345196e3ep-1, -0x1.073879922ffeep-1},
    {-0x1.a9b66290ea1a3p-1, -0x1.1c73b39ae68c8p-1}, {-0x1.9b3e047f38741p-1, -0x1.30ff7fce17035p-1},
    {-0x1.8bc806b151741p-1, -0x1.44cf325091dd6p-1}, {-0x1.7b5df226aafafp-1, -0x1.57d69348ceca0p-1},
    {-0x1.6a09e667f3bcdp-1, -0x1.6a09e667f3bcdp-1}, {-0x1.57d69348ceca0p-1, -0x1.7b5df226aafafp-1},
    {-0x1.44cf325091dd6p-1, -0x1.8bc806b151741p-1}, {-0x1.30ff7fce17035p-1, -0x1.9b3e047f38741p-1},
    {-0x1.1c73b39ae68c8p-1, -0x1.a9b66290ea1a3p-1}, {-0x1.073879922ffeep-1, -0x1.b728345196e3ep-1},
    {-0x1.e2b5d3806f63bp-2, -0x1.c38b2f180bdb1p-1}, {-0x1.b5d1009e15cc0p-2, -0x1.ced7af43cc773p-1},
    {-0x1.87de2a6aea963p-2, -0x1.d906bcf328d46p-1}, {-0x1.58f9a75ab1fddp-2, -0x1.e212104f686e5p-1},
    {-0x1.294062ed59f06p-2, -0x1.e9f4156c62ddap-1}, {-0x1.f19f97b215f1bp-3, -0x1.f0a7efb9230d7p-1},
    {-0x1.8f8b83c69a60bp-3, -0x1.f6297cff75cb0p-1}, {-0x1.2c8106e8e613ap-3, -0x1.fa7557f08a517p-1},
    {-0x1.917a6bc29b42cp-4, -0x1.fd88da3d12526p-1}, {-0x1.91f65f10dd814p-5, -0x1.ff621e3796d7ep-1},
    {0x0.0p+0, -0x1.0000000000000p+0}, {0x1.91f65f10dd814p-5, -0x1.ff621e3796d7ep-1},
    {0x1.917a6bc29b42cp-4, -0x1.fd88da3d12526p-1}, {0x1.2c8106e8e613ap-3, -0x1.fa7557f08a517p-1},
    {0x1.8f8b83c69a60bp-3, -0x1.f6297cff75cb0p-1}, {0x1.f19f97b215f1bp-3, -0x1.f0a7efb9230d7p-1},
    {0x1.294062ed59f06p-2, -0x1.e9f4156c62ddap-1}, {0x1.58f9a75ab1fddp-2, -0x1.e212104f686e5p-1},
    {0x1.87de2a6aea963p-2, -0x1.d906bcf328d46p-1}, {0x1.b5d1009e15cc0p-2, -0x1.ced7af43cc773p-1},
    {0x1.e2b5d3806f63bp-2, -0x1.c38b2f180bdb1p-1}, {0x1.073879922ffeep-1, -0x1.b728345196e3ep-1},
    {0x1.1c73b39ae68c8p-1, -0x1.a9b66290ea1a3p-1}, {0x1.30ff7fce17035p-1, -0x1.9b3e047f38741p-1},
    {0x1.44cf325091dd6p-1, -0x1.8bc806b151741p-1}, {0x1.57d69348ceca0p-1, -0x1.7b5df226aafafp-1},
    {0x1.6a09e667f3bcdp-1, -0x1.6a09e667f3bcdp-1}, {0x1.7b5df226aafafp-1, -0x1.57d69348ceca0p-1},
    {0x1.8bc806b151741p-1, -0x1.44cf325091dd6p-1}, {0x1.9b3e047f38741p-1, -0x1.30ff7fce17035p-1},
    {0x1.a9b66290ea1a3p-1, -0x1.1c73b39ae68c8p-1}, {0x1.b728345196e3ep-1, -0x1.073879922ffeep-1},
    {0x1.c38b2f180bdb1p-1, -0x1.e2b5d3806f63bp-2}, {0x1.ced7af43cc773p-1, -0x1.b5d1009e15cc0p-2},
    {0x1.d906bcf328d46p-1, -0x1.87de2a6aea963p-2}, {0x1.e212104f686e5p-1, -0x1.58f9a75ab1fddp-2},
    {0x1.e9f4156c62ddap-1, -0x1.294062ed59f06p-2}, {0x1.f0a7efb9230d7p-1, -0x1.f19f97b215f1bp-3},
    {0x1.f6297cff75cb0p-1, -0x1.8f8b83c69a60bp-3}, {0x1.fa7557f08a517p-1, -0x1.2c8106e8e613ap-3},
    {0x1.fd88da3d12526p-1, -0x1.917a6bc29b42cp-4}, {0x1.ff621e3796d7ep-1, -0x1.91f65f10dd814p-5},
};
/* clang-format on */

static inline void angle_sincos(double x, double *s, double *c)
{
    if (!(fabs(x) <= 0x1p+22)) {
        *s = sin(x), *c = cos(x);
        return;
    }
    const double shift = 0x1.8p+52; /* x·128/(2π) + shift: the nearest integer in r's low bits */
    const double r = x * 0x1.45f306dc9c883p+4 + shift, j = r - shift;
    uint64_t bits;
    memcpy(&bits, &r, sizeof bits);
    const double *cs = angle_table[bits & (ANGLE_STEPS - 1)];
    const double d = ((x - j * 0x1.921fb5p-5) - j * 0x1.110b46p-31) - j * 0x1.1a62633145c07p-59;
    const double d2 = d * d;
    const double sd = d + d * d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040)));
    const double u = d2 * (0.5 + d2 * (-1.0 / 24 + d2 * (1.0 / 720 + d2 * (-1.0 / 40320))));
    *c = cs[0] - (cs[0] * u + cs[1] * sd);
    *s = cs[1] + (cs[0] * sd - cs[1] * u);
}

#endif
