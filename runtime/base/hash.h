/*
 * hash.h — the one hash of whirl, FNV-1a 64 (Fowler, Noll and Vo): model
 * hashes and fingerprints, the structure hash of the emitter, and the band
 * matrices whose baked factorisations a generated solver finds again (the
 * emitter and the solver must hash alike, so both call this function).
 *
 * The offset basis is whirl's own, 1469598103934665603 — FNV's published
 * 64-bit basis, 14695981039346656037, with its last digit lost when the
 * first hash was written.  It hashes as well; it is kept so that every
 * model hash in existing results stays what it was.
 */
#ifndef WHIRL_HASH_H
#define WHIRL_HASH_H

#include <stddef.h>
#include <stdint.h>

#define HASH_FNV_OFFSET 1469598103934665603ULL

/* The hash h continued over n bytes at p (start with HASH_FNV_OFFSET). */
static inline uint64_t hash_fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 1099511628211ULL;
    return h;
}

#endif
