/*
 * test_angle.c — angle_sincos (runtime/laws/angle.h) against the exact
 * sin x and cos x (glibc's sinl and cosl, 64-bit long double): within
 * ANGLE_ULPS (of the value, or of ½ below it) over the angles runs reach (±2²² rad, the reduction's
 * range, with the table's nodes j·2π/128 and points half-way between them, where the reduced angle
 * is largest), and the C library's values beyond it.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/angle.h"

/* Distance of a from the exact value ref in units of ref's last place,
   and below ½ in units of 2⁻⁵³ (the last place of ½): an error against
   the unit vector (cos x, sin x) it turns a frame by, not a relative one
   near the zeros of sin and cos, where the reduction's absolute error
   (about j 2⁻¹¹⁴) is many ulps of a result of 1e-19. */
static double ulps(double a, long double ref)
{
    double r = fmax(fabs((double)ref), 0.5);
    return (double)(fabsl((long double)a - ref) / (nextafter(r, INFINITY) - r));
}

static void accuracy(void)
{
    double worst = 0;
    long n = 0;
    for (int i = 0; i <= 400000; i++) {
        /* logarithmically 1e-9 .. 4e6 rad, both signs, and near the nodes */
        double x = 1e-9 * pow(4e15, i / 400000.0) * (i % 2 ? -1 : 1);
        double node = nearbyint(x * 128 / 6.283185307179586) * (6.283185307179586 / 128);
        double xs[3] = {x, node, node + (i % 3 - 1) * (3.141592653589793 / 128)};
        for (int k = 0; k < 3; k++) {
            if (!(fabs(xs[k]) <= 0x1p+22)) continue;
            double s, c;
            angle_sincos(xs[k], &s, &c);
            worst = fmax(worst, fmax(ulps(s, sinl(xs[k])), ulps(c, cosl(xs[k]))));
            n++;
        }
    }
    printf("angle_sincos within %.3f ulp of sinl, cosl (%ld angles)\n", worst, n);
    CHECK(worst <= ANGLE_ULPS && n > 1000000);
}

/* The exact values at the table's nodes that are exact; beyond the range,
   and for infinity and NaN, the C library's. */
static void edges(void)
{
    double s, c;
    angle_sincos(0.0, &s, &c);
    CHECK(s == 0 && c == 1);
    angle_sincos(-0.0, &s, &c);
    CHECK(s == 0 && c == 1);
    const double beyond[3] = {0x1.0000000000001p+22, -1e300, INFINITY};
    for (int k = 0; k < 3; k++) {
        angle_sincos(beyond[k], &s, &c);
        CHECK((s == sin(beyond[k]) || (isnan(s) && isnan(sin(beyond[k])))) &&
              (c == cos(beyond[k]) || (isnan(c) && isnan(cos(beyond[k])))));
    }
    angle_sincos(NAN, &s, &c);
    CHECK(isnan(s) && isnan(c));
}

int main(void)
{
    accuracy();
    edges();
    return test_report("angle_sincos");
}
