/*
 * steady.h — integrate a model at constant speeds to a steady state and keep
 * a whole number of revolutions of one rotor, sampled at fixed angles.
 *
 * Sweeps, bifurcation diagrams and spectra all measure this record.  The
 * step is chosen so that a whole number of steps fills one revolution of the
 * counting rotor (a->rev_rotor): every sample has the same angle modulo
 * 2π/per_rev, the last sample of each revolution is a Poincaré point, and a
 * spectrum of the record has the rotor's orders on exact bins (order k is
 * bin k·keep_rev).
 */
#ifndef WHIRL_STEADY_H
#define WHIRL_STEADY_H

#include "compiler/ir/ir.h"

#include <stddef.h>

enum { ST_MAX_PER_REV = 1000000, ST_MAX_SAMPLES = 100000000 };

typedef struct st_record {
    int n;          /* samples kept: keep_rev · per_rev */
    int per_rev;    /* samples per revolution */
    double T, dt;   /* revolution period, sample interval (s) */
    double t_first; /* time of the first kept sample */
    int nprobes;
    double **x, **y; /* per station probe asked for, else NULL (m) */
    double *fmax;    /* per rub or bearing probe: the largest force (N) */
    long steps;      /* integrator steps taken */
} st_record;

/* Period, samples per revolution and step of analysis a on model ir.
   0, or −1 with a message (a rotor without a constant speed, or none turning). */
int st_plan(const ir_model *ir, const ir_analysis *a, double *T, int *per_rev, double *h, char *err,
            size_t errsize);

/* Integrate from the static equilibrium through settle_rev revolutions and
   keep keep_rev more.  want[p] != 0 keeps x, y of station probe p (rub and
   bearing probes always get their largest force).  0, or −1 with a message;
   free r with st_record_free either way. */
int st_run(const ir_model *ir, const ir_analysis *a, const unsigned char *want, st_record *r,
           char *err, size_t errsize);
void st_record_free(st_record *r);

/* Orbit measures of x[0..n−1], y[0..n−1]: the RMS deviation from the mean
   position sqrt(mean((x − x̄)² + (y − ȳ)²)) (eq. (18) of the synchronous-
   impact paper) and the peak-to-peak, the larger of x's and y's. */
void st_rms_pp(const double *x, const double *y, int n, double *rms, double *pp);

#endif
