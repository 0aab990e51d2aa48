/*
 * stability.c — the RK4 stability region along rays from the origin.
 */
#include "runtime/stability.h"

#include <math.h>

static double rk4_gain(double complex z)
{
    return cabs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

double stab_rk4_reach(double complex u)
{
    const double dt = 0.01;
    double t = 0.0;
    while (t < 4.0 && rk4_gain((t + dt) * u) <= 1.0 + 1e-13) t += dt;
    if (t >= 4.0) return 4.0;
    double lo = t, hi = t + dt; /* gain ≤ 1 at lo, > 1 at hi */
    for (int i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        if (rk4_gain(mid * u) <= 1.0 + 1e-13)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double stab_rk4_step(const double complex *lambda, int n, int *limiting)
{
    double h = INFINITY;
    if (limiting) *limiting = -1;
    for (int i = 0; i < n; i++) {
        double mag = cabs(lambda[i]);
        if (mag == 0.0 || creal(lambda[i]) > 1e-8 * mag) continue; /* growing mode */
        double hi = stab_rk4_reach(lambda[i] / mag) / mag;
        if (hi < h) {
            h = hi;
            if (limiting) *limiting = i;
        }
    }
    return h;
}
