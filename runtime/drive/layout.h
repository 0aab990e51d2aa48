/*
 * layout.h — where results go (docs/results.md), for every command, Lua,
 * the emitter and generated solvers alike:
 *
 *   BASE/ANALYSIS/   BASE = --out DIR, or results/<model stem>
 *                    ANALYSIS = the analysis's kind ("sweep"), numbered
 *                    by its place among the model's analyses of that kind
 *                    when the kind repeats ("sweep-2" for the second)
 *
 * A results folder holds one run.  Its key file, named like its other
 * files (transient.key, sweep.key, modes.key), holds the fingerprint of the
 * model and the settings that run had; a run into a folder whose key
 * differs replaces those results, and its caller says so — two runs with
 * other settings never overwrite each other silently.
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

/* Take dir for a run whose fingerprint is key: create it, record the key
   in dir/STEM.key (stem: "transient"), and set *replaced when the folder
   held a run with another key.  0, or −1 with a message. */
int dv_layout_claim(const char *dir, const char *stem, const char *key, int *replaced, char *err,
                    size_t errsize);

/* The key dir/STEM.key holds ("" if none) into old (size bytes): 0, or
   −1 when out of memory (old ""). */
int dv_layout_key(const char *dir, const char *stem, char *old, size_t size);

#endif
