/*
 * axial_rub.c — the cost of one call of the axial rub kernel
 * (runtime/laws/axial_rub.h) in full contact, at half contact, at a 3 %
 * crescent and at half contact with damping and a tilt rate: the best of 7
 * runs of 50 000 calls each, in µs per call (docs/physics.md §9f).
 *
 *   cc -O2 -I. bench/axial_rub.c -lm -o /tmp/axial_rub && /tmp/axial_rub
 */
#include "runtime/laws/axial_rub.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(void)
{
    double p[AXR_NPARAM];
    memset(p, 0, sizeof p);
    p[AXR_K] = 5e9, p[AXR_MU] = 0.3, p[AXR_R1] = 0.025, p[AXR_R2] = 0.045, p[AXR_SIDE] = 1;
    p[AXR_VF] = 0.01, p[AXR_NPTS] = 1;
    const char *name[] = {"full contact", "half contact", "3 % contact", "half, damped"};
    const double zs[] = {6e-7, 0, -5.2e-7, 0};
    volatile double sink = 0;
    for (int c = 0; c < 4; c++) {
        p[AXR_C] = c == 3 ? 2e4 : 0;
        double q[6] = {0, 0, 1.2e-5, -0.5e-5, 0, zs[c]};
        double v[6] = {0, 0, c == 3 ? 0.8 : 0, c == 3 ? 0.3 : 0, 0, c == 3 ? 2e-3 : 0};
        double f[6], J[36], Jv[36], out[AXR_NOUT], best = 1e9;
        int N = 50000;
        for (int rep = 0; rep < 7; rep++) {
            double t0 = now();
            for (int i = 0; i < N; i++) {
                q[5] = zs[c] * (1 + 1e-9 * (i & 7));
                law_motion mo = {.q = q, .v = v, .omega = 300, .t = 0};
                axial_rub_force(p, &mo, f, J, Jv, NULL, out);
                sink += f[5];
            }
            double dt = (now() - t0) / N * 1e6;
            if (dt < best) best = dt;
        }
        printf("%-14s %.3f us/call (share %.3g)\n", name[c], best, out[3]);
    }
    return sink == 0;
}
