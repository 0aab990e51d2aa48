/*
 * peak.c — local maxima of a sampled response refined by golden-section
 * search, their half-power points by bisection, and API 684's
 * amplification factor (peak.h).
 */
#include "runtime/peak.h"

#include <math.h>

const char *pk_band_note(pk_band b)
{
    return b == PK_BAND_RANGE      ? "half-power point outside the speed range"
           : b == PK_BAND_MERGED   ? "merged with a neighbouring peak"
           : b == PK_BAND_UNDAMPED ? "undamped resonance: the amplitude is unbounded"
                                   : "";
}

/* Golden-section search for the maximum of f on [lo, hi]. */
static void golden(pk_fn f, void *ctx, double lo, double hi, pk_peak *p)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
    double fc = f(ctx, c), fd = f(ctx, d);
    p->evals += 2;
    while (hi - lo > PK_REL_TOL * fabs(0.5 * (lo + hi)) && p->evals < 400) {
        if (fc >= fd || isnan(fd)) {
            hi = d, d = c, fd = fc;
            c = hi - g * (hi - lo), fc = f(ctx, c);
        } else {
            lo = c, c = d, fc = fd;
            d = lo + g * (hi - lo), fd = f(ctx, d);
        }
        p->evals++;
    }
    if (fc >= fd)
        p->W = c, p->a = fc;
    else
        p->W = d, p->a = fd;
}

/* The W in [lo, hi] where f crosses level, f(lo) and f(hi) on either side. */
static double crossing(pk_fn f, void *ctx, double lo, double hi, double level, pk_peak *p)
{
    int lo_above = f(ctx, lo) >= level;
    p->evals++;
    while (hi - lo > PK_REL_TOL * fabs(0.5 * (lo + hi)) && p->evals < 800) {
        double m = 0.5 * (lo + hi);
        int above = f(ctx, m) >= level;
        p->evals++;
        if (above == lo_above)
            lo = m;
        else
            hi = m;
    }
    return 0.5 * (lo + hi);
}

/* The half-power point on one side (dir −1 below, +1 above the peak): walk
   the grid outwards from the peak to the first point below the level, then
   bisect between it and the last point (or the peak) above it. */
static double half_power(pk_fn f, void *ctx, const double *W, const double *a, int n, int dir,
                         pk_peak *p)
{
    double level = p->a / sqrt(2.0), near = p->W;
    int j = p->grid;
    while (j >= 0 && j < n && (W[j] - p->W) * dir <= 0) j += dir;
    for (; j >= 0 && j < n; j += dir) {
        if (a[j] < level)
            return dir < 0 ? crossing(f, ctx, W[j], near, level, p)
                           : crossing(f, ctx, near, W[j], level, p);
        int k = j + dir;
        if (k >= 0 && k < n && a[k] > a[j]) {
            p->band = PK_BAND_MERGED; /* a dip above the level, then the next peak */
            return NAN;
        }
        near = W[j];
    }
    p->band = PK_BAND_RANGE;
    return NAN;
}

pk_peak pk_refine(pk_fn f, void *ctx, const double *W, const double *a, int n, int i)
{
    pk_peak p = {W[i], a[i], NAN, NAN, NAN, PK_BAND_OK, i, 0};
    golden(f, ctx, W[i - 1], W[i + 1], &p);
    if (!(p.a >= a[i])) p.W = W[i], p.a = a[i]; /* never worse than the grid */
    p.n1 = half_power(f, ctx, W, a, n, -1, &p);
    pk_band lower = p.band;
    p.band = PK_BAND_OK;
    p.n2 = half_power(f, ctx, W, a, n, +1, &p);
    if (p.band == PK_BAND_OK) p.band = lower;
    if (p.band == PK_BAND_OK) p.af = fabs(p.W) / (p.n2 - p.n1);
    if (p.band == PK_BAND_OK && p.n2 - p.n1 < PK_UNDAMPED_BAND * fabs(p.W))
        p.band = PK_BAND_UNDAMPED, p.af = INFINITY, p.a = INFINITY;
    return p;
}

int pk_find(pk_fn f, void *ctx, const double *W, const double *a, int n, pk_peak *out, int max)
{
    int found = 0;
    for (int i = 1; i + 1 < n && found < max; i++)
        if (a[i] > a[i - 1] && a[i] >= a[i + 1]) out[found++] = pk_refine(f, ctx, W, a, n, i);
    return found;
}
