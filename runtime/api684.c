/*
 * api684.c — API 684 amplification factors and separation margins
 * (api684.h).
 */
#include "runtime/api684.h"

#include <math.h>

double api684_af_of_zeta(double zeta)
{
    return zeta > 0 ? 1.0 / (2.0 * zeta) : INFINITY;
}

double api684_required_margin(double af, int above)
{
    if (!(af >= API684_AF_CRITICAL)) return 0.0;
    double base = 17.0 * (1.0 - 1.0 / (af - 1.5));
    return above ? fmin(26.0, 10.0 + base) : fmin(16.0, base);
}

double api684_margin(double nc, double lo, double hi, int *above)
{
    nc = fabs(nc);
    double below = (lo - nc) / lo * 100, over = (nc - hi) / hi * 100;
    *above = over > below;
    return fmax(below, over);
}
