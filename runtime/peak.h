/*
 * peak.h — the peaks of a frequency-domain response found, not sampled.
 *
 * A response amplitude a(W) (the unbalance response's orbit semi-major axis
 * against the reference speed, an FRF's magnitude against frequency) is
 * known on a grid W_0 < … < W_{n−1}.  Each interior grid point with
 * a_{i−1} < a_i ≥ a_{i+1} brackets a local maximum in [W_{i−1}, W_{i+1}];
 * golden-section search on a(W), evaluated anew (not interpolated), finds it
 * to a bracket of PK_REL_TOL · W.  A lightly damped peak (half-power width
 * 2ζW) far narrower than the grid step is still found: the bracket holds one
 * maximum as long as no two resonances share a grid interval.
 *
 * The half-power points N₁ < N_c < N₂ are where a = a_max/√2, found by
 * bisection (the same tolerance) between the peak and the first grid point
 * on each side below that level.  API 684's amplification factor is
 * AF = N_c/(N₂ − N₁) (≈ 1/(2ζ) for one mode).  A side whose level is not
 * reached inside the grid — the range ends first, or the response rises
 * again into another peak first — leaves N₁ or N₂ and AF undefined (NaN),
 * with the reason in `band`.  A band narrower than PK_UNDAMPED_BAND · W
 * (AF > 1e8, ζ < 5e-9) is an undamped resonance: its amplitude, bounded
 * only by the search's tolerance, is given as infinite, and so is AF.
 */
#ifndef WHIRL_PEAK_H
#define WHIRL_PEAK_H

#define PK_REL_TOL       1e-10 /* relative width of the final bracket, in W */
#define PK_UNDAMPED_BAND 1e-8  /* relative half-power width below which no damping is resolved */

/* The amplitude at W; NaN where it cannot be computed.  */
typedef double (*pk_fn)(void *ctx, double W);

typedef enum pk_band {
    PK_BAND_OK,      /* N₁ and N₂ found */
    PK_BAND_RANGE,   /* a half-power point lies outside the grid */
    PK_BAND_MERGED,  /* the response rises into a neighbouring peak first */
    PK_BAND_UNDAMPED /* N₂ − N₁ < PK_UNDAMPED_BAND · W: no damping resolved */
} pk_band;

typedef struct pk_peak {
    double W, a;   /* where the maximum is, and its amplitude */
    double n1, n2; /* half-power points (NaN: not found) */
    double af;     /* W / (n2 − n1), NaN without both */
    pk_band band;
    int grid;  /* the grid point that bracketed it */
    int evals; /* evaluations of f spent */
} pk_peak;

/* The local maxima of the grid (W[i], a[i]), i < n, each refined, into out
   (at most max); their number.  NaN grid values are never peaks. */
int pk_find(pk_fn f, void *ctx, const double *W, const double *a, int n, pk_peak *out, int max);

/* Refine the maximum bracketed by grid point i (0 < i < n−1). */
pk_peak pk_refine(pk_fn f, void *ctx, const double *W, const double *a, int n, int i);

/* "", "half-power point outside the speed range", "merged with a
   neighbouring peak", "undamped resonance: the amplitude is unbounded". */
const char *pk_band_note(pk_band b);

#endif
