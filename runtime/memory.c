/*
 * memory.c — memory estimates of the analyses and the limit (memory.h).
 */
#include "runtime/memory.h"

#include "runtime/assemble.h"
#include "runtime/band.h"
#include "runtime/campbell.h"
#include "runtime/modal.h"
#include "runtime/nlel.h"
#include "runtime/numerics/newmark_core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Stands for Newmark's varying terms in an estimate (never called): with
   bearings that have tables its workspace holds three more band arrays. */
static void varying_terms(void *ctx, const double *w, double *M, double *C, double *K)
{
    (void)ctx, (void)w, (void)M, (void)C, (void)K;
}

/* The bytes of one time-domain integrator's workspace: Newmark's (the
   largest; RK4's and DP5(4)'s are two band matrices and 34 n doubles) and
   the integrator's own vectors. */
/* The most stiffness matrices a maneuver of the model has (maneuver.h:
   2, or 2 + one a rotor when it turns about z), 0 without maneuvers. */
static int maneuver_nk(const ir_model *ir)
{
    int nk = 0;
    for (int i = 0; i < ir->nmaneuvers; i++) {
        int k = 2 + (ir->maneuvers[i].omega[2] != 0.0 ? ir->nrotors : 0);
        if (k > nk) nk = k;
    }
    return nk;
}

/* A maneuver's matrices and loads (runtime/maneuver.h), the largest of the
   model's: counted whenever the model has one. */
static double maneuver_bytes(const ir_model *ir, double B, int n)
{
    int nk = maneuver_nk(ir);
    return nk ? (1.0 + nk) * B + 8.0 * (5.0 + ir->nrotors) * n : 0.0;
}

/* Does a rotor's speed change (then the system keeps each rotor's Ω̇ K_st)? */
static int speeds_change(const ir_model *ir)
{
    for (int r = 0; r < ir->nrotors; r++)
        if (ir->rotors[r].law != IR_SPEED_CONSTANT) return 1;
    return 0;
}

static double integrator_bytes(const ir_model *ir, int n, int k, int ns)
{
    if (k >= n) k = n > 0 ? n - 1 : 0;
    int nk = maneuver_nk(ir);
    nmk_sys y = {.n = n,
                 .k = k,
                 .ld = 3 * k + 1,
                 .ns = ns,
                 .nrot = ir->nrotors,
                 .nel = ir->nnl,
                 .nout = NL_MAX_OUT,
                 .nxd = nk ? 1 : 0,
                 .nxk = nk,
                 .kst = speeds_change(ir),
                 .vary_add = asm_model_varies(ir) ? varying_terms : NULL};
    return nmk_workspace_bytes(&y) + 8.0 * (2.0 * n + ns + (double)ir->nnl * NL_MAX_OUT);
}

/* The modes the model's analysis of this kind asks for (whirl modes: 10,
   whirl campbell: 8, their defaults in compiler/cli/cmd_modal.c). */
static int modes_wanted(const ir_model *ir, ir_analysis_kind kind)
{
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == kind && ir->analyses[i].nmodes > 0)
            return ir->analyses[i].nmodes;
    return kind == IR_ANALYSIS_CAMPBELL ? 8 : 10;
}

/* Arnoldi's workspace for the lowest m modes (memory.h), or 0 when they are
   solved densely (modal.c's choice, without WHIRL_EIGEN). */
static double arnoldi_bytes(int n, int k, int m)
{
    if (n < MODAL_ARNOLDI_MIN || 4 * m + 40 > n) return 0;
    double B = band_bytes(n, k), n2 = 2.0 * n;
    double nev = 2.0 * m + 4, ncv = nev + (nev / 2 > 20 ? nev / 2 : 20);
    if (ncv > n2) ncv = n2;
    double bands = 4 * B + 4 * B + 12.0 * n;
    double arpack = 8 * (4 * n2 + n2 * ncv + n2 * (nev + 2) + 3 * ncv * ncv + 9 * ncv);
    double found = 16.0 * n * (nev + 2), shapes = 16.0 * n * m;
    return bands + arpack + found + shapes;
}

/* The eigen-solve of the lowest m modes: Arnoldi's workspace, or the dense
   solve; with Arnoldi, the dense solve it falls back to as e->fallback. */
static void lowest_modes(mem_estimate *e, double system, int n, int k, int m, int arnoldi)
{
    double dense = 20.0 * 8.0 * (double)n * (double)n;
    e->matrices = system;
    e->workspace = arnoldi ? arnoldi_bytes(n, k, m) : 0;
    e->dense = e->workspace > 0 ? 0 : dense;
    e->fallback = e->workspace > 0 ? system + dense : 0;
}

void mem_modes_dense(const ir_model *ir, mem_estimate *e)
{
    mem_analysis(ir, IR_ANALYSIS_STABILITY, 1, e); /* the same dense solve */
}

static int copies_of(int threads)
{
    long c = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
    return c < 1 ? 1 : (int)c;
}

void mem_analysis(const ir_model *ir, ir_analysis_kind kind, int threads, mem_estimate *e)
{
    mem_analysis_modes(ir, kind, threads, 0, e);
}

void mem_analysis_modes(const ir_model *ir, ir_analysis_kind kind, int threads, int nmodes,
                        mem_estimate *e)
{
    int m = nmodes > 0 ? nmodes : modes_wanted(ir, kind);
    int n = ir->ndof, k = ir->half_bandwidth;
    double B = band_bytes(n, k),
           system =
               (3.0 + ir->nrotors * (speeds_change(ir) ? 2.0 : 1.0)) * B + maneuver_bytes(ir, B, n);
    int ns = ir->nnl * NL_MAX_ELDOF;
    if (ns > n) ns = n;
    memset(e, 0, sizeof *e);
    e->copies = 1;
    switch (kind) {
    case IR_ANALYSIS_MODES: /* the whole spectrum up to MODAL_WHOLE_MAX DOFs */
        lowest_modes(e, system, n, k, m, n > MODAL_WHOLE_MAX);
        break;
    case IR_ANALYSIS_CAMPBELL: /* its candidates at every speed (campbell.c) */
        lowest_modes(e, system, n, k, cb_candidates(m), 1);
        if (e->workspace > 0) e->workspace += 2 * 8.0 * 2 * n; /* the start vectors */
        break;
    case IR_ANALYSIS_STABILITY:
        e->matrices = system;
        e->dense = 20.0 * 8.0 * (double)n * (double)n;
        break;
    case IR_ANALYSIS_CRITICAL_MAP: /* K, M − iG, eigenvectors, zhegv's copy; a real copy */
        e->matrices = system;
        e->dense = (4 * 16.0 + 8.0) * (double)n * (double)n;
        break;
    case IR_ANALYSIS_UNBALANCE:
    case IR_ANALYSIS_FRF:
        e->matrices = system;
        e->workspace = B + 2 * B + 8.0 * 4 * n;
        break;
    case IR_ANALYSIS_STATIC: /* a factorised copy of K, the support columns (runtime/statics.h) */
        e->matrices = system;
        e->workspace = B + 8.0 * (4.0 + 2.0 * ir->nbearings) * n;
        break;
    case IR_ANALYSIS_HBM: /* up to 32 harmonics' complex bands; the monodromy's dense state */
        e->matrices = system;
        e->workspace = 33 * 2 * B + 8.0 * 8 * n;
        e->dense = n <= 320 ? 7 * 8.0 * (2.0 * n) * (2.0 * n) : 0;
        break;
    case IR_ANALYSIS_SWEEP:
    case IR_ANALYSIS_BIFURCATION: e->copies = copies_of(threads); /* fall through */
    case IR_ANALYSIS_TRANSIENT:
    case IR_ANALYSIS_SPECTRUM:
    case IR_ANALYSIS_WATERFALL:
        e->matrices = e->copies * system;
        e->workspace = e->copies * (B + integrator_bytes(ir, n, k, ns));
        break;
    }
    e->total = e->matrices + e->workspace + e->dense;
}

void mem_emit(const ir_model *ir, mem_estimate *e)
{
    mem_analysis(ir, IR_ANALYSIS_TRANSIENT, 1, e);
    e->workspace += 20.0 * e->matrices;
    e->total = e->matrices + e->workspace + e->dense;
}

int mem_check(const ir_model *ir, const char *what, const mem_estimate *e, double limit,
              const char *flag, char *err, size_t errsize)
{
    char over[128], raise[96], tot[32], mat[32], ws[32], dn[32];
    if (dv_mem_over(e->total, limit, flag, over, sizeof over, raise, sizeof raise) == 0) return 0;
    dv_mem_format(e->total, tot, sizeof tot);
    dv_mem_format(e->matrices, mat, sizeof mat);
    dv_mem_format(e->workspace, ws, sizeof ws);
    dv_mem_format(e->dense, dn, sizeof dn);
    int dense = e->dense > 0;
    char copies[64] = "";
    if (e->copies > 1) snprintf(copies, sizeof copies, ", for %d systems at once", e->copies);
    snprintf(err, errsize,
             "the model has %d DOFs (half-bandwidth %d): %s needs about %s (band matrices %s, %s "
             "%s%s), more than %s: %s%s",
             ir->ndof, ir->half_bandwidth, what, tot, mat,
             dense ? "dense eigen-solve" : "workspace", dense ? dn : ws, copies, over,
             dense ? "use fewer elements (the eigen-solver is dense: its memory grows with the "
                     "square of the DOFs)"
             : e->copies > 1 ? "use fewer threads or fewer elements"
                             : "use fewer elements or a DOF set with fewer DOFs",
             raise);
    return -1;
}
