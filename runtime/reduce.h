/*
 * reduce.h — model reduction for time integration (docs/physics.md §10b).
 *
 * The full system's DOFs split into boundary DOFs b (the nonlinear
 * elements' DOFs and the DOFs the external forces act on) and interior
 * DOFs i.  Both methods write q = T p with p = (q_b, η): the boundary DOFs
 * stay physical coordinates, the interior moves with the boundary's
 * constraint modes Ψ = −K_ii⁻¹ K_ib and with m modal coordinates η:
 *
 *   craig_bampton: the lowest m fixed-interface modes (K_ii, M_ii)
 *                  (Craig & Bampton 1968);
 *   modes:         the lowest m free modes of (K, M) at rest with their
 *                  boundary part taken out through Ψ: the span of the free
 *                  modes and the boundary forces' static responses, the
 *                  pseudo-modal basis with static correction (Géradin &
 *                  Rixen 2015 §6.6; Friswell & Mottershead 1995).
 *
 * The reduced M, C, K, G_r and Ω̇ K_st are Tᵀ(·)T (dense, stored as a full
 * band), the gravity load Tᵀ f_g; forces on boundary DOFs project onto
 * their own coordinate exactly (T's boundary rows are [I 0]), so the
 * unbalances, forces and nonlinear elements act on renumbered DOFs with
 * their laws unchanged.  Results are recovered as q = T p.
 */
#ifndef WHIRL_REDUCE_H
#define WHIRL_REDUCE_H

#include "runtime/tsys.h"

#include <stddef.h>

typedef struct rd_basis {
    int method;        /* IR_REDUCE_MODES or IR_REDUCE_CB */
    int n, nr, nb, nm; /* full DOFs, reduced, boundary, modes kept */
    int asked;         /* modes asked for (nm ≤ asked: at most the interior's) */
    int *bdof;         /* nb boundary DOFs (global), increasing */
    double *T;         /* n × nr, column-major */
    double *w_modes;   /* nm: the kept modes' natural frequencies, rad/s */
    double w_next;     /* the first mode left out, rad/s (0: none left out) */
    /* the error of the reduced static response to gravity, ‖q − T p‖/‖q‖
       (0 without gravity: forces at boundary DOFs are exact statically) */
    double static_residual;
    double *scratch; /* 3 n: recovery of q, v, a */
    /* the rows the probes read (rd_watch): their DOFs and T's rows there,
       nrows × nr row-major */
    int nrows;
    int *rows;
    double *Trows;
    double *Tblk; /* the same rows column-major, each column padded to nmk_dense_rows(nrows) */
    double *rowq; /* nrows: the recovered rows before they are scattered to q */
    /* what T was made from: the full K's and M's band arrays (ld × n each,
       half-bandwidth kk), for rd_build_like */
    int kk, ld;
    double *K0, *M0;
    /* the rest of the key, for rd_build_like to take the projections as
       well: the full C, G_r and (if any) K_st band arrays, nrest of them
       (0: no key), ld × n each, and the unbalances; the projections they
       gave, the reduced M, C, K, G_r, K_st band arrays (pld × nr each) */
    int nrest, nub0, pld;
    double *rest0, *proj;
    ts_unbalance *ub0;
    /* the harmonic error at the speeds herr_w (nrot of them), when
       herr_known (rd_remember_harmonic; rd_build_like takes it along with
       the projections) */
    int herr_known, herr_nrot;
    double herr, *herr_w;
} rd_basis;

/* The reduced system red of full by method (IR_REDUCE_MODES, _CB) with
   nmodes modes, and its basis b.  0, or −1 with a message (a model the
   reduction does not cover says why).  red is freed with ts_free, b with
   rd_free. */
int rd_build(const ts_system *full, int method, int nmodes, ts_system *red, rd_basis *b, char *err,
             size_t errsize);
void rd_free(rd_basis *b);

/* rd_build, with the basis (T, its modes' frequencies) taken from like
   instead of its eigen-solves when like was made from the same K, M,
   boundary, method and mode count (a sweep over speed: every point's
   basis is the declared model's), and its projections Tᵀ(·)T and
   remembered harmonic error too when also C, the G_r, K_st and the
   unbalances are the same (a point where the declared model is); like
   may be NULL. */
int rd_build_like(const ts_system *full, int method, int nmodes, const rd_basis *like,
                  ts_system *red, rd_basis *b, char *err, size_t errsize);

/* q = T p (n entries from nr). */
void rd_recover(const rd_basis *b, const double *p, double *q);

/* Recover only the DOFs of the nodes listed (n flags; the probes' nodes'
   DOFs): rd_recover_rows then writes q at those DOFs alone.  0, or −1 when
   out of memory. */
int rd_watch(rd_basis *b, const unsigned char *dof_flags);
/* Flag (n flags) the DOFs analysis a's probes read: their nodes' (a
   bearing's both ends' and its pedestal's). */
void rd_flag_probes(const ir_model *ir, const ir_analysis *a, unsigned char *dof_flags);
void rd_recover_rows(const rd_basis *b, const double *p, double *q);

/* The relative error of the reduced steady response to the unbalances at
   the rotors' speeds w (harmonic solve at each rotor's speed, one rotor at
   a time, largest error): ‖x − T x_r‖ / ‖x‖ over all DOFs, where
   Z(Ω) x = f with Z = K − Ω²M + iΩ(C + Σ w_r G_r).  For a linear model it
   is the steady-state error of the reduced transient; −1 on failure, 0
   when the model has no unbalance. */
double rd_harmonic_error(const ts_system *full, const ts_system *red, const rd_basis *b,
                         const double *w);
/* Remember err as b's harmonic error at the nrot speeds w (rd_harmonic_error
   then returns it at the same speeds, bit for bit, without its solves).
   0, or −1 when out of memory (then nothing is remembered). */
int rd_remember_harmonic(rd_basis *b, int nrot, const double *w, double err);

#endif
