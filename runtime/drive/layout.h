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
 *
 * A run is all-or-nothing (docs/results.md, "One run, whole"): it writes
 * into a staging folder beside its folder, DIR.partial/, and swaps it in
 * when complete (DIR to DIR.old, DIR.partial to DIR, DIR.old removed), so
 * DIR never holds files of two runs.  A run that fails leaves DIR as it
 * was and its files in DIR.partial/ (a sweep resumes from there).  While
 * it runs it holds DIR.lock (an fcntl lock): a second run into DIR is
 * refused, "in use by pid N".  Only folders whirl wrote are replaced: DIR
 * (and DIR.partial) must hold regular files only, one of them a key file,
 * or nothing, and must not be symbolic links.
 */
#ifndef WHIRL_DV_LAYOUT_H
#define WHIRL_DV_LAYOUT_H

#include <stddef.h>

/* The results base of a run: out if given, else results/<model stem>, the
   stem sanitised (letters, digits, '_', '-', '+' and inner dots; others
   become '_').  malloc'ed; NULL with a message in err for an empty out, a
   model name that leaves no stem ("...rotor"), or out of memory. */
char *dv_layout_base(const char *out, const char *model_path, char *err, size_t errsize);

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

/* A run's hold on its results folder (above). */
typedef struct dv_run {
    char *dir;   /* the results folder, without trailing '/' */
    char *stage; /* DIR.partial: where the run writes */
    char *lock, *old;
    int fd;       /* DIR.lock, locked; −1 once released */
    int replaced; /* DIR held a run with another key */
    int resumed;  /* DIR.partial is an interrupted run's with this key, kept */
} dv_run;

/* Begin a run into dir whose fingerprint is key (stem: "transient"): lock
   it, check that dir and dir.partial are whirl's, and make dir.partial
   holding STEM.key.  With resume, a dir.partial of this key is kept
   (*resumed), one of another key refused, touching nothing.  0, or −1 with
   a message (the OS error's name and words) and nothing held. */
int dv_run_begin(dv_run *r, const char *dir, const char *stem, const char *key, int resume,
                 char *err, size_t errsize);
/* Swap the stage in as dir and release the lock.  0, or −1 with a message
   (dir then holds the previous run, or is restored at the next begin). */
int dv_run_commit(dv_run *r, char *err, size_t errsize);
/* A run that failed: release the lock, keep the stage for --resume and
   for reading (the previous results stay in dir).  Safe to call twice,
   and after a commit. */
void dv_run_release(dv_run *r);

#endif
