/*
 * names.c — open-addressing hash table of names (FNV-1a).
 */
#include "compiler/names.h"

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

static int grow(name_table *t)
{
    name_table bigger = {NULL, 0, t->cap ? t->cap * 2 : 64};
    bigger.slots = calloc((size_t)bigger.cap, sizeof *bigger.slots);
    if (!bigger.slots) return 0;
    for (int i = 0; i < t->cap; i++)
        if (t->slots[i].key) {
            int j = find(&bigger, t->slots[i].key);
            bigger.slots[j] = t->slots[i];
            bigger.n++;
        }
    free(t->slots);
    *t = bigger;
    return 1;
}

int names_put(name_table *t, const char *key, int value)
{
    if (2 * (t->n + 1) > t->cap && !grow(t)) return 0;
    int i = find(t, key);
    if (!t->slots[i].key) {
        t->slots[i].key = key;
        t->n++;
    }
    t->slots[i].value = value;
    return 1;
}

void names_free(name_table *t)
{
    free(t->slots);
    t->slots = NULL;
    t->n = t->cap = 0;
}

/* Levenshtein distance, capped: enough to suggest a close name. */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 40 || lb > 40) return 99;
    int row[41];
    for (int j = 0; j <= lb; j++) row[j] = j;
    for (int i = 1; i <= la; i++) {
        int prev = row[0];
        row[0] = i;
        for (int j = 1; j <= lb; j++) {
            int cur = row[j];
            int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            int best = prev + cost;
            if (row[j] + 1 < best) best = row[j] + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            prev = cur;
        }
    }
    return row[lb];
}

/* Words rotor engineers write for whirl's field names. */
static const char *const synonyms[][2] = {
    {"thickness", "width"}, {"length", "section"}, {"diameter", "od"},   {"outer", "od"},
    {"inner", "id"},        {"bore", "id"},        {"stiffness", "k"},   {"damping", "c"},
    {"rho", "density"},     {"nu", "poisson"},     {"young", "E"},       {"shear", "G"},
    {"Ix", "Id"},           {"Iy", "Id"},          {"Iz", "Ip"},         {"Jp", "Ip"},
    {"Jd", "Id"},           {"rpm", "speed"},      {"omega", "speed"},   {"position", "at"},
    {"disc", "disk"},       {"nodes", "elements"}, {"mesh", "elements"},
};

const char *suggest(const char *word, const char *const *cands, int n)
{
    for (size_t s = 0; s < sizeof synonyms / sizeof synonyms[0]; s++)
        if (strcmp(word, synonyms[s][0]) == 0)
            for (int i = 0; i < n; i++)
                if (strcmp(cands[i], synonyms[s][1]) == 0) return cands[i];
    const char *best = NULL;
    int bestd = 99, bestprefix = 0;
    size_t wl = strlen(word);
    int limit = wl <= 3 ? 1 : 2;
    for (int i = 0; i < n; i++) {
        int d = edit_distance(word, cands[i]);
        int prefix = strncmp(cands[i], word, wl) == 0; /* `kx` → `kxx` before `k` */
        if (d < bestd || (d == bestd && prefix && !bestprefix)) {
            bestd = d;
            best = cands[i];
            bestprefix = prefix;
        }
    }
    /* a one-letter name "resembles" every other one: require something in common */
    return bestd <= limit && (size_t)bestd < wl ? best : NULL;
}
