/*
 * resume.h — what an interrupted sweep left, checked row by row before a
 * --resume trusts it (docs/results.md, `--resume`).
 *
 * The tables a sweep appends (sweep.csv, and poincare.csv or
 * bifurcation.csv) are kept up to the first point they do not hold whole
 * and right: its row in the sweep table must carry its point index and
 * the swept value (SI and in the range's unit) exactly as this sweep
 * computes them, and its Poincaré rows must follow in order — its index,
 * its value, revolutions 0, 1, 2, … — none for a failed point (NaN
 * period), at least one for the others.  Both tables are cut after the
 * last such point, so a torn, damaged or duplicated part is computed
 * again, never kept twice.
 */
#ifndef WHIRL_DV_RESUME_H
#define WHIRL_DV_RESUME_H

#include "runtime/drive/analysis.h"

#include <stddef.h>

/* Cut the tables at table and poinc (either may be missing) after the
   points they hold whole; *done: how many (0, 1, …).  0, or −1 with a
   message. */
int dv_resume_cut(const dv_analysis *a, const char *table, const char *poinc, int *done, char *err,
                  size_t errsize);

#endif
