/*
 * api684.h — the separation-margin rules of API 684 (Tutorial on the API
 * standard paragraphs covering rotor dynamics; the rules of API 617 §2.6
 * it explains), as pure functions of a critical speed's amplification
 * factor, and whether a mode is a critical speed at all.
 *
 *   AF = N_c / (N₂ − N₁)    half-power bandwidth of a response peak; for
 *                           one mode of damping ratio ζ, AF ≈ 1/(2ζ)
 *   AF < 2.5                critically damped: no separation margin required
 *                           (a mode with ζ > 0.2, AF ≈ 1/(2ζ) < 2.5, is
 *                           reported as heavily damped, not as a critical)
 *   AF ≥ 2.5, N_c below the operating range:
 *       SM = min(16, 17 (1 − 1/(AF − 1.5))) %  of the minimum operating speed
 *   AF ≥ 2.5, N_c above the operating range:
 *       SM = min(26, 10 + 17 (1 − 1/(AF − 1.5))) %  of the maximum
 *       continuous speed
 *
 * The actual margin of a critical N_c from the range [N_min, N_max] is
 * (N_min − N_c)/N_min below it, (N_c − N_max)/N_max above it (in %), and
 * negative inside it.
 */
#ifndef WHIRL_API684_H
#define WHIRL_API684_H

#define API684_AF_CRITICAL 2.5 /* AF below this: critically damped */
#define API684_ZETA_HEAVY  0.2 /* ζ above this: AF ≈ 1/(2ζ) < 2.5 */

/* AF of one mode from its damping ratio: 1/(2ζ) (infinite if ζ ≤ 0). */
double api684_af_of_zeta(double zeta);

/* Margin API 684 requires of a critical with amplification factor af, below
   (above = 0) or above (above = 1) the operating range, in %; 0 when
   critically damped (AF < 2.5) or af is not a number. */
double api684_required_margin(double af, int above);

/* The actual margin of critical speed nc from [lo, hi] in % (negative
   inside it); *above says on which side. */
double api684_margin(double nc, double lo, double hi, int *above);

#endif
