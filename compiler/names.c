/*
 * names.c — open-addressing hash table of names (FNV-1a).
 */
#include "names.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint32_t hash(const char *s)
{
    uint32_t h = 2166136261u;
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 16777619u;
    }
    return h;
}

static int find(const name_table *t, const char *key)
{
    uint32_t mask = (uint32_t)t->cap - 1, i = hash(key) & mask;
    while (t->slots[i].key && strcmp(t->slots[i].key, key) != 0) i = (i + 1) & mask;
    return (int)i;
}

int names_get(const name_table *t, const char *key)
{
    if (!t->cap) return -1;
    int i = find(t, key);
    return t->slots[i].key ? t->slots[i].value : -1;
}

static void grow(name_table *t)
{
    name_table bigger = {NULL, 0, t->cap ? t->cap * 2 : 64};
    bigger.slots = calloc((size_t)bigger.cap, sizeof *bigger.slots);
    if (!bigger.slots) abort();
    for (int i = 0; i < t->cap; i++)
        if (t->slots[i].key) {
            int j = find(&bigger, t->slots[i].key);
            bigger.slots[j] = t->slots[i];
            bigger.n++;
        }
    free(t->slots);
    *t = bigger;
}

void names_put(name_table *t, const char *key, int value)
{
    if (2 * (t->n + 1) > t->cap) grow(t);
    int i = find(t, key);
    if (!t->slots[i].key) {
        t->slots[i].key = key;
        t->n++;
    }
    t->slots[i].value = value;
}

void names_free(name_table *t)
{
    free(t->slots);
    t->slots = NULL;
    t->n = t->cap = 0;
}
