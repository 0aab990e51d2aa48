/*
 * campbell.h — Campbell diagram: modes tracked over a range of reference
 * rotor speeds by mode-shape correlation (MAC), and critical speeds where
 * a tracked mode's frequency meets a rotor's 1X excitation line, found by
 * root-finding on the crossing (not read off the grid).
 *
 * Each crossing is reported as an API 684 critical-speed list would:
 * forward or backward whirl, the excitation (1X of which rotor), whether
 * that rotor's synchronous unbalance can excite it, its amplification
 * factor AF ≈ 1/(2ζ), and — when the exciting rotor declares
 * `operating LO .. HI;` — its separation margin beside the margin API 684
 * requires (runtime/api684.h).  A mode with ζ ≥ API684_ZETA_HEAVY (AF <
 * 2.5, critically damped in API's terms) is heavily damped: listed apart,
 * not as a critical speed.
 */
#ifndef WHIRL_CAMPBELL_H
#define WHIRL_CAMPBELL_H

#include "compiler/ir/ir.h"
#include "runtime/assemble.h"
#include "runtime/modal.h"

typedef struct cb_critical {
    int rotor;          /* whose excitation line */
    double order;       /* which: frequency = order × |Ω_rotor| (1 for 1X) */
    int curve;          /* tracked mode (0-based) */
    double ref_speed;   /* reference rotor speed at the crossing, rad/s */
    double rotor_speed; /* the exciting rotor's speed there, rad/s (signed) */
    double freq;        /* natural frequency there, rad/s */
    double zeta;
    modal_whirl whirl;
    int iterations; /* eigen-solves spent refining */
    /* the API 684 report (cb_assess) */
    double af;          /* amplification factor 1/(2ζ) (infinite undamped) */
    int heavily_damped; /* ζ ≥ API684_ZETA_HEAVY: not a critical speed */
    int by_unbalance;   /* 1X of a rotor that carries unbalance, a forward or mixed mode */
    int has_unbalance;  /* the exciting rotor carries unbalance */
    double margin;      /* separation margin from the operating range, %; NaN: none declared */
    double required;    /* the margin API 684 requires, % (0: critically damped) */
    int above;          /* the critical lies above the operating range */
} cb_critical;

/* Fill the report fields of c (the exciting rotor's operating range and
   unbalance from ir). */
void cb_assess(const ir_model *ir, cb_critical *c);

/* "forward", "backward", ... with what excites it: whether the rotor's
   unbalance can ("yes"; "no (backward whirl)": an isotropic rotor's
   synchronous unbalance is a purely forward force, so only the supports'
   anisotropy couples it weakly into backward modes; "no unbalance
   declared"). */
const char *cb_unbalance_note(const cb_critical *c);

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
   `nmodes` modes, with the critical speeds on every rotor's 1X line.
   Returns 0, or −1 with a message in err. */
int cb_run(const ir_model *ir, const asm_system *sys, int ref, double from, double to, double step,
           int nmodes, cb_progress_fn progress, void *pctx, cb_result *out, char *err,
           size_t errsize);

/* What a Campbell diagram is asked for, by name. */
typedef struct cb_request {
    int reference;           /* the rotor whose speed is swept */
    double from, to, step;   /* its speeds, rad/s */
    int nmodes;              /* modes tracked (at most 128) */
    const double *orders;    /* the excitation lines' orders (NULL: 1X only), */
    int norders;             /* at most 8, e.g. {1, 2} for misalignment, or a blade count */
    int banded_only;         /* never the dense eigen-solver (a memory limit it exceeds) */
    cb_progress_fn progress; /* NULL, or called after each speed */
    void *pctx;
} cb_request;

/* The diagram rq asks for: 0, or −1 with a message in err, or with
   rq->banded_only MODAL_NEEDS_DENSE (err says at which speed) where a
   speed's modes would need the dense eigen-solver (runtime/modal.h). */
int cb_run_request(const ir_model *ir, const asm_system *sys, const cb_request *rq, cb_result *out,
                   char *err, size_t errsize);

/* The candidate modes solved at each speed to track nmodes curves
   (runtime/memory.c estimates their eigen-solve from it). */
int cb_candidates(int nmodes);

/* "1X", "2X", "0.5X", "23X" into buf. */
const char *cb_order_name(double order, char *buf, size_t size);
void cb_free(cb_result *r);

/* Number of grid points of a range (inclusive of `from`, not beyond `to`). */
int cb_speed_count(double from, double to, double step);

#endif
