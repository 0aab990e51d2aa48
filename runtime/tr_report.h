/*
 * tr_report.h — what a transient's console summary shows first, per station
 * probe: the peak-to-peak of the last half of the record (the steady part,
 * if the run was long enough to settle) and its dominant frequencies, read
 * back from the transient.csv the run wrote.
 *
 *   pp         the larger of x's and y's (max − min) over the last half
 *   lines      the TR_LINES strongest local maxima of the Hann-windowed
 *              amplitude spectrum of x over the last half (sp_peak's
 *              interpolation around each), with their order of the
 *              reference rotor's speed when it runs at a constant speed
 */
#ifndef WHIRL_TR_REPORT_H
#define WHIRL_TR_REPORT_H

#include "compiler/ir/ir.h"

#include <stddef.h>

enum { TR_LINES = 3 };

typedef struct tr_station {
    int probe;
    double pp; /* m */
    int nlines;
    double hz[TR_LINES], amp[TR_LINES]; /* Hz, m; strongest first */
} tr_station;

typedef struct tr_report {
    double t0, t1;   /* the part measured, s */
    double order_hz; /* the reference rotor's 1X, Hz (0: its speed varies) */
    tr_station *st;
    int nst;
} tr_report;

/* The report of analysis a's transient in dir.  0, or −1 with a message;
   tr_report_free either way. */
int tr_report_read(const char *dir, const ir_model *ir, const ir_analysis *a, tr_report *r,
                   char *err, size_t errsize);
void tr_report_free(tr_report *r);

#endif
