/*
 * steady.h — the interpreter's steady states: a model integrated at
 * constant speeds to a steady state, whole revolutions of one rotor kept
 * at fixed angles, by the driver all back ends share
 * (runtime/drive/steady.h, which says how the step and the samples are
 * chosen).  Spectra (runtime/steady_spectrum.h) and sweeps measure it.
 */
#ifndef WHIRL_STEADY_H
#define WHIRL_STEADY_H

#include "compiler/ir/ir.h"
#include "runtime/drive/steady.h"

#include <stddef.h>

typedef dv_record st_record; /* the drivers' record, by its interpreter name */

/* Integrate analysis a of ir from the static equilibrium through settle_rev
   revolutions and keep keep_rev more.  want[p] != 0 keeps x, y of station
   probe p (rub and bearing probes always get their largest force).  0, or
   −1 with a message; free r with st_record_free either way. */
int st_run(const ir_model *ir, const ir_analysis *a, const unsigned char *want, st_record *r,
           char *err, size_t errsize);
void st_record_free(st_record *r);

/* Orbit measures of x[0..n−1], y[0..n−1]: the RMS deviation from the mean
   position sqrt(mean((x − x̄)² + (y − ȳ)²)) (docs/physics.md [SI] eq. (18))
   and the peak-to-peak, the larger of x's and y's. */
void st_rms_pp(const double *x, const double *y, int n, double *rms, double *pp);

#endif
