/*
 * stability.h — explicit time-step limits from the system's eigenvalues.
 */
#ifndef WHIRL_STABILITY_H
#define WHIRL_STABILITY_H

#include <complex.h>

/* Largest step h for which classic RK4 is stable on every mode: for each
   eigenvalue λ (Re λ ≤ 0), the largest h with |R(hλ)| ≤ 1 along the ray,
   R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 (on the imaginary axis h|λ| ≤ 2√2).
   Growing modes (Re λ > 0) give no limit.  Returns +inf if nothing limits. */
double stab_rk4_step(const double complex *lambda, int n, int *limiting);

/* Distance to the RK4 stability boundary along direction u (|u| = 1). */
double stab_rk4_reach(double complex u);

#endif
