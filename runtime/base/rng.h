/*
 * rng.h — the pseudo-random numbers of Monte Carlo runs (whirl.sample,
 * docs/lua.md): SplitMix64 (Steele, Lea & Flood, "Fast splittable
 * pseudorandom number generators", OOPSLA 2014; the reference code of
 * Vigna, prng.di.unimi.it/splitmix64.c), one stream per sample.
 *
 * The stream of sample i (0-based) under seed s starts at
 *     x0 = mix(s) XOR mix(γ·(i + 1)),   γ = 0x9E3779B97F4A7C15,
 * mix being SplitMix64's finaliser; its draws are SplitMix64's outputs
 * from x0.  A sample's numbers therefore depend on (seed, i) alone: not on
 * how many samples there are, nor on which thread runs which.
 *
 *   uniform on [0, 1):  the top 53 bits of one draw, times 2^-53
 *   standard normal:    Box–Muller's cosine branch, z = √(−2 ln(1 − u1))
 *                       cos(2π u2), from two uniforms (the sine branch is
 *                       not kept, so each normal costs two draws)
 *
 * Pure and without allocation.
 */
#ifndef WHIRL_RNG_H
#define WHIRL_RNG_H

#include <math.h>
#include <stdint.h>

#define RNG_GAMMA UINT64_C(0x9E3779B97F4A7C15)

typedef struct rng {
    uint64_t x;
} rng;

static inline uint64_t rng_mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* The next SplitMix64 output. */
static inline uint64_t rng_next(rng *r)
{
    r->x += RNG_GAMMA;
    return rng_mix(r->x);
}

/* The stream of sample i under seed. */
static inline rng rng_stream(uint64_t seed, uint64_t i)
{
    return (rng){.x = rng_mix(seed) ^ rng_mix(RNG_GAMMA * (i + 1))};
}

static inline double rng_uniform(rng *r)
{
    return (double)(rng_next(r) >> 11) * 0x1p-53;
}

static inline double rng_normal(rng *r)
{
    double u1 = rng_uniform(r), u2 = rng_uniform(r);
    return sqrt(-2.0 * log(1.0 - u1)) * cos(2.0 * 3.14159265358979323846 * u2);
}

#endif
