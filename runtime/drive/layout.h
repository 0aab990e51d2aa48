/*
 * layout.h — where results go (docs/results.md), for every command, Lua,
 * the emitter and generated solvers alike:
 *
 *   BASE/ANALYSIS/   BASE = --out DIR, or results/<model stem>
 *                    ANALYSIS = the analysis's kind ("sweep"), numbered
 *                    by its place among the model's analyses of that kind
 *                    when the kind repeats ("sweep-2" for the second)
 */
#ifndef WHIRL_DV_LAYOUT_H
#define WHIRL_DV_LAYOUT_H

#include <stddef.h>

/* The results base of a run: out if given, else results/<model stem>
   (malloc'ed; NULL when out of memory). */
char *dv_layout_base(const char *out, const char *model_path);

/* The folder name of the k-th of n analyses whose kinds (names, in file
   order) are kinds, into buf. */
void dv_layout_analysis(const char *const *kinds, int n, int k, char *buf, size_t size);

#endif
