/*
 * campbell.h — Campbell diagram: modes tracked over a range of reference
 * rotor speeds by mode-shape correlation (MAC), and critical speeds where
 * a tracked mode's frequency meets a rotor's 1X excitation line, found by
 * root-finding on the crossing (not read off the grid).
 */
#ifndef WHIRL_CAMPBELL_H
#define WHIRL_CAMPBELL_H

#include "compiler/ir/ir.h"
#include "runtime/assemble.h"
#include "runtime/modal.h"

typedef struct cb_critical {
    int rotor;          /* whose 1X excitation line */
    int curve;          /* tracked mode (0-based) */
    double ref_speed;   /* reference rotor speed at the crossing, rad/s */
    double rotor_speed; /* the exciting rotor's speed there, rad/s (signed) */
    double freq;        /* natural frequency there, rad/s */
    double zeta;
    modal_whirl whirl;
    int iterations; /* eigen-solves spent refining */
} cb_critical;

typedef struct cb_result {
    int reference;
    int nspeeds, ncurves;
    double *speeds; /* reference rotor speeds, rad/s */
    /* per curve c and speed k at [c * nspeeds + k] */
    double *freq, *zeta, *logdec, *fwd;
    int *whirl;
    double *mac_min; /* per curve: lowest MAC between neighbouring speeds */
    cb_critical *crit;
    int ncrit;
} cb_result;

typedef void (*cb_progress_fn)(void *ctx, int done, int total);

/* Run the diagram for speeds from..to step `step` of rotor `ref`, tracking
   `nmodes` modes.  Returns 0, or −1 with a message in err. */
int cb_run(const ir_model *ir, const asm_system *sys, int ref, double from, double to, double step,
           int nmodes, cb_progress_fn progress, void *pctx, cb_result *out, char *err,
           size_t errsize);
void cb_free(cb_result *r);

/* Number of grid points of a range (inclusive of `from`, not beyond `to`). */
int cb_speed_count(double from, double to, double step);

#endif
