/*
 * names.h — a small hash table from names to indices, so that looking a
 * name up stays cheap however many a model defines; and the nearest name
 * to a misspelt one, for "did you mean" suggestions.
 */
#ifndef WHIRL_NAMES_H
#define WHIRL_NAMES_H

typedef struct name_slot {
    const char *key; /* not owned */
    int value;
} name_slot;

typedef struct name_table {
    name_slot *slots;
    int n, cap; /* cap is 0 or a power of two */
} name_table;

/* The value stored for key, or −1. */
int names_get(const name_table *t, const char *key);
/* Store key → value (replacing an earlier value): 1, or 0 when out of
   memory (the table is left as it was). */
int names_put(name_table *t, const char *key, int value);
void names_free(name_table *t);

/* The candidate nearest to word (by a word engineers use for it, else by
   edit distance: at most 1 for words of ≤ 3 letters, else 2), or NULL. */
const char *suggest(const char *word, const char *const *cands, int n);

#endif
