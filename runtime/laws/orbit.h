/*
 * orbit.h — measures of a steady orbit x[0..n−1], y[0..n−1] (docs/physics.md
 * §12): the RMS deviation from the mean position
 *     sqrt(mean((x − x̄)² + (y − ȳ)²))   (eq. (18) of the synchronous-impact paper)
 * and the peak-to-peak, the larger of x's and y's.  Shared by the
 * interpreter's sweeps and spectra and by generated solvers.
 */
#ifndef WHIRL_KERNEL_ORBIT_H
#define WHIRL_KERNEL_ORBIT_H

#include <math.h>

static inline void orbit_rms_pp(const double *x, const double *y, int n, double *rms, double *pp)
{
    double mx = 0, my = 0, lox = INFINITY, hix = -INFINITY, loy = INFINITY, hiy = -INFINITY;
    for (int i = 0; i < n; i++) {
        mx += x[i], my += y[i];
        lox = fmin(lox, x[i]), hix = fmax(hix, x[i]), loy = fmin(loy, y[i]), hiy = fmax(hiy, y[i]);
    }
    mx /= n, my /= n;
    double s = 0;
    for (int i = 0; i < n; i++) s += (x[i] - mx) * (x[i] - mx) + (y[i] - my) * (y[i] - my);
    *rms = sqrt(s / n);
    *pp = fmax(hix - lox, hiy - loy);
}

#endif
