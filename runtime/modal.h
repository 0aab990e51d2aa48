/*
 * modal.h — modal analysis at one set of rotor speeds: damped natural
 * frequencies, damping ratios, log decrements, whirl directions and
 * normalised mode shapes with orbit axes.  See docs/physics.md §4.
 */
#ifndef WHIRL_MODAL_H
#define WHIRL_MODAL_H

#include "compiler/ir/ir.h"
#include "runtime/arnoldi.h"
#include "runtime/assemble.h"

#include <complex.h>
#include <stddef.h>

/* Largest system the dense state-space solver is asked to handle. */
enum { MODAL_MAX_DOF = 4000 };

typedef enum modal_whirl {
    WHIRL_BACKWARD = -1,
    WHIRL_MIXED = 0,
    WHIRL_FORWARD = 1,
    WHIRL_PLANAR = 2,    /* straight-line orbits (no whirl sense) */
    WHIRL_NONLATERAL = 3 /* torsional or axial mode, no lateral motion */
} modal_whirl;

typedef struct modal_mode {
    double complex lambda; /* eigenvalue, 1/s */
    double freq;           /* damped natural frequency Im λ, rad/s */
    double wn;             /* |λ|, rad/s */
    double zeta;           /* damping ratio −Re λ/|λ| */
    double logdec;         /* logarithmic decrement −2π Re λ/Im λ */
    modal_whirl whirl;
    double forward_fraction; /* Σ r_f² / Σ (r_f² + r_b²) over rotor nodes */
    double complex *phi;     /* n DOFs; largest orbit semi-axis 1, its DOF real */
    int eig_index;           /* position among the solver's eigenpairs */
} modal_mode;

typedef struct modal_result {
    int n; /* DOFs */
    int nmodes;
    modal_mode *modes;     /* by increasing damped frequency */
    int nrigid;            /* rigid-body (zero-frequency) pairs left out */
    int nreal;             /* non-oscillating (overdamped) eigenvalues left out */
    int nunstable;         /* modes with growing amplitude (Re λ > 0) */
    double lambda_max;     /* largest |λ| of the system, 1/s */
    double rk4_step;       /* largest stable RK4 step, s (0 if not applicable) */
    double rk4_limit_freq; /* |λ| of the eigenvalue that sets it, rad/s */
    int singular_mass;
} modal_result;

/* Modes of the system at rotor speeds `speeds` (rad/s, one per rotor).
   `spin_sign` (+1/−1) is the sense of the reference rotor: forward whirl
   means the orbit turns the same way.  Keeps the lowest `max_modes`.
   Returns 0, or −1 with a message in err. */
int modal_solve(const ir_model *ir, const asm_system *sys, const double *speeds, double spin_sign,
                int max_modes, modal_result *out, char *err, size_t errsize);
/* The same lowest modes (shapes, frequencies, damping, whirl) for a
   speed sweep: by shift-invert Arnoldi on the banded system
   (runtime/arnoldi.h) when it has MODAL_ARNOLDI_MIN DOFs or more and few
   modes are asked for, else, or when Arnoldi cannot show it found them
   all, modal_solve.  The whole-spectrum figures (lambda_max, rk4_step) are
   then not computed (NaN, 0).  warm (NULL, or kept by a sweep between its
   speeds, zeroed at first, modal_warm_free after): what Arnoldi starts
   from; the result is checked for completeness whatever it holds. */
enum { MODAL_ARNOLDI_MIN = 120 };
typedef struct modal_warm {
    int modes;       /* the max_modes of the solve that set nev_hint (0: none) */
    int nev_hint;    /* the eigenvalue count that solve needed (docs/physics.md §4) */
    arn_start start; /* its Ritz vectors, the next solve's start (arnoldi.h) */
} modal_warm;
void modal_warm_free(modal_warm *w);
/* `whirl modes` solves the whole spectrum (dense: its RK4 step limit too)
   up to this many DOFs, above it the lowest modes only (a dense solve of
   2000 DOFs takes minutes). */
enum { MODAL_WHOLE_MAX = 400 };
int modal_solve_lowest(const ir_model *ir, const asm_system *sys, const double *speeds,
                       double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                       char *err, size_t errsize);
/* modal_solve_lowest without the dense solver: MODAL_NEEDS_DENSE (out
   empty) where that would fall back to it, for a caller whose memory
   limit the dense solve exceeds (docs/performance.md, "Memory"). */
enum { MODAL_NEEDS_DENSE = 2 };
int modal_solve_banded(const ir_model *ir, const asm_system *sys, const double *speeds,
                       double spin_sign, int max_modes, modal_warm *warm, modal_result *out,
                       char *err, size_t errsize);
void modal_free(modal_result *r);

/* Modal assurance criterion of two complex vectors, 0..1. */
double modal_mac(int n, const double complex *a, const double complex *b);

/* Orbit of one node in a mode: forward and backward circular components
   r_f = |X + iY|/2, r_b = |X − iY|/2; semi-axes r_f + r_b, |r_f − r_b|. */
void modal_orbit(double complex X, double complex Y, double *rf, double *rb);

const char *modal_whirl_name(modal_whirl w);

/* A damping ratio as printed with `decimals` digits after the point: a value
   that rounds to zero is 0, so an undamped mode never reads -0.0000. */
double modal_zeta_shown(double zeta, int decimals);

/* Lateral motion (X, Y) of a point at axial offset a from node `node` in the
   DOF vector phi: X = x + a θy, Y = y − a θx (held DOFs count as zero). */
void modal_point_xy(const ir_model *ir, const double complex *phi, int node, double a,
                    double complex *X, double complex *Y);

#endif
