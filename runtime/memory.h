/*
 * memory.h — the memory an analysis will need, estimated from the model's
 * size before anything is allocated, and the limit it is held to.
 *
 * With n DOFs, half-bandwidth k, r rotors and s DOFs under nonlinear
 * elements, a band matrix is B = 8·(3k + 1)·n bytes (band.h: LAPACK's band
 * storage with the LU fill-in rows).  The estimates count what grows with
 * the model (docs/performance.md, "Memory"):
 *
 *   time domain (transient, sweep, bifurcation, spectrum, waterfall), per
 *   system integrated at once (a sweep runs one per worker thread):
 *     the system M, C, K, G_1..G_r          (3 + r)·B
 *     a band copy while it is built          B
 *     the integrator: its matrix and D       2·B
 *       M and D as padded rows               2·8·w·n,  w = 2k + 1 rounded up to 4
 *       the factors L and U                  8·(3k + 1)·n
 *       vectors and Newton's columns         about 8·(19 + s)·n
 *     (nmk_workspace_bytes, runtime/numerics/newmark_core.h, counts them
 *     exactly as nmk_alloc allocates them)
 *   unbalance, frf: the system, a band copy, and the complex band 2·B
 *   critical_map: the band system, and the dense complex pencil K, M − iG,
 *     its eigenvectors and a copy for zhegv, a real copy: (4·16 + 8)·n²
 *   modes, campbell, stability: the band system (3 + r)·B, and the dense eigen-solve
 *     (dense M, D and K, the Cholesky factor, the 2n×2n state matrices and
 *     eigenvectors, the complex mode shapes): 20·8·n² bytes.
 *   modes of m modes that take the lowest-modes path (runtime/modal.h:
 *     n > MODAL_WHOLE_MAX, n ≥ MODAL_ARNOLDI_MIN, 4m + 40 ≤ n), and a
 *     Campbell diagram's m = cb_candidates(modes) at each speed (the same
 *     path without the MODAL_WHOLE_MAX condition), as workspace
 *     instead of the dense solve: the count's bands M, D, K and its
 *     Hermitian factor 4·B; Arnoldi's operator M, D + σM, K, K_σ and its
 *     pivots 4·B + 12·n (while it is formed: the padded rows and split
 *     factors it keeps take less); ARPACK's arrays for nev = 2m + 4 wanted and
 *     ncv = nev + max(nev/2, 20) real vectors of 2n (arnoldi.c): resid,
 *     workd 4·2n, the basis V 2n·ncv, the Ritz vectors 2n·(nev + 2), workl
 *     3 ncv² + 6 ncv (dnaupd's documented lworkl); the eigenvectors found
 *     n·(nev + 2) complex, and the m shapes n complex each; for a Campbell
 *     diagram also the start vectors its sweep and its refinements keep
 *     (arnoldi.h), 2·8·2n.  The dense
 *     solve it falls back to when Arnoldi cannot prove its modes complete is
 *     `fallback`: refused then, not before (session_modal.c).
 *   whirl emit: the transient's, and 160 bytes per band entry of the system
 *     for the values written out and their text (20·(3 + r)·B).
 *
 * Not counted: the process itself (libraries, about 6 MB resident) and
 * records whose size the analysis's settings give, not the model's.
 */
#ifndef WHIRL_MEMORY_H
#define WHIRL_MEMORY_H

#include "compiler/ir/ir.h"
#include "runtime/drive/memlimit.h"

#include <stddef.h>

typedef struct mem_estimate {
    double total;     /* bytes */
    double matrices;  /* the band matrices of the systems (all copies) */
    double workspace; /* the solvers' band and vector workspace (all copies) */
    double dense;     /* the dense matrices of an eigen-solve */
    int copies;       /* systems at once (a sweep's worker threads) */
    double fallback;  /* the total if the solve must fall back to the dense
                         eigen-solver (0: the estimate is that path already) */
} mem_estimate;

/* The estimate for an analysis of this kind on ir; threads as given to a
   sweep (0: all cores).  No allocation. */
void mem_analysis(const ir_model *ir, ir_analysis_kind kind, int threads, mem_estimate *e);

/* The same for a modes or Campbell analysis of nmodes modes, as a command
   line's --modes or Lua's modes option asks (0: the model's analysis
   block's, else the command's default). */
void mem_analysis_modes(const ir_model *ir, ir_analysis_kind kind, int threads, int nmodes,
                        mem_estimate *e);

/* The dense eigen-solve's estimate of the modes of ir, the one a
   lowest-modes solve falls back to (e->fallback of mem_analysis). */
void mem_modes_dense(const ir_model *ir, mem_estimate *e);

/* The estimate for `whirl emit` of ir: the transient's system and
   workspace, and per entry of its band matrices the value it writes out
   and its C text (160 bytes, measured: docs/performance.md). */
void mem_emit(const ir_model *ir, mem_estimate *e);

/* 0 if e fits in limit (≤ 0: the default, runtime/drive/memlimit.h; sizes
   are read with dv_mem_parse); else −1 with the message: what
   needs it (an analysis's name), the model's size, the estimate and its parts, the limit and
   what to change (flag: how the limit is set, "--max-memory"). */
int mem_check(const ir_model *ir, const char *what, const mem_estimate *e, double limit,
              const char *flag, char *err, size_t errsize);

#endif
