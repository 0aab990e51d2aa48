/*
 * newmark_core.h — the arithmetic of the Newmark-β step with Newton on the
 * nonlinear DOFs (runtime/newmark.h has the equations), written once for
 * the interpreter (runtime/newmark.c) and for generated solvers.
 *
 * The system is seen through nmk_sys: sizes, band arrays (band_ops.h
 * storage) and callbacks for the rotors' speeds, the external and the
 * nonlinear forces and the band factorisation.  Every function takes the
 * nmk_sys as its own argument: a generated solver passes a constant one,
 * so the C compiler folds the sizes, unrolls the loops and calls its
 * kernels directly — the same operations in the same order, hence the same
 * numbers as the interpreter.  The time loop does not allocate.
 */
#ifndef WHIRL_KERNEL_NEWMARK_CORE_H
#define WHIRL_KERNEL_NEWMARK_CORE_H

#include "runtime/numerics/band_ops.h"
#include "runtime/numerics/dense_lu.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct nmk_sys {
    int n, k, ld, ns, nrot, nel, nout; /* nout: outputs per element (NL_MAX_OUT) */
    const int *S;                      /* DOFs of the nonlinear elements, increasing */
    int mass_singular;                 /* massless DOFs: start from zero acceleration */
    /* the rotors' speed laws at t: side ≥ 0 from t on, side < 0 up to t
       (runtime/laws/speed_law.h); next_break: the first breakpoint of a
       law after t (where an acceleration jumps), 1e300 if none */
    void (*speeds)(void *ctx, double t, int side, double *w, double *alpha, double *theta);
    double (*next_break)(void *ctx, double t);
    void (*external)(void *ctx, double t, const double *w, const double *alpha, const double *theta,
                     double *f);
    /* forces on S at time t (overwritten), Jacobians with respect to q, v
       and a (ns × ns, column-major, if not NULL; Ja only when accel),
       outputs; the number of elements in contact, NMK_NOT_FINITE (*bad),
       or NMK_BEYOND (*bad: an element whose law the state is beyond, all
       forces and Jacobians filled) */
    int (*nonlinear)(void *ctx, double t, const double *q, const double *v, const double *a,
                     const double *w, const double *alpha, const double *theta, double *fS,
                     double *Jq, double *Jv, double *Ja, double *out, int *bad);
    int (*factor)(void *ctx, double *a, int *ipiv); /* band LU in place: 0, or a zero pivot */
    const char *const *el_name;                     /* for messages */
    const int *el_line;
    const char *const *el_beyond;   /* per element: what a state beyond its law is (may be NULL) */
    const char *const *el_diverges; /* per element: what unbounded growth there is (may be NULL) */
    const unsigned char *el_normal; /* per element: output 0 is its normal force, else (fx, fy)
                                       are outputs 0, 1 (may be NULL) */
    const int *el_penetration;      /* per element: the output of its penetration beyond its
                                       clearance, −1: none (may be NULL) */
    int accel;                      /* an element's force depends on accelerations */
    /* rotors whose spin is free (docs/physics.md §9h): the gyroscopic
       matrices see Ω_r + Σ wgt·φ̇ over these (rotor, θz DOF, weight) */
    int nspin;
    const int *spin_rotor, *spin_dof;
    const double *spin_wgt;
    /* the DOFs that are twist angles, n flags (NULL: none): the tolerance
       scales of Newton and of the drift iteration are lengths and leave
       them out; each is judged against its own size */
    const unsigned char *twist;
    /* matrices that change in time besides the gyroscopic ones (a
       maneuver's, docs/physics.md §9j): D = C + Σ w_r G_r + Σ cd_j XD_j,
       K = K + Σ ck_j XK_j, their coefficients from coefs() after each
       speeds() (which may leave the maneuver's profile in w[nrot],
       alpha[nrot], theta[nrot]); 0 and NULL: none */
    int nxd, nxk;
    /* the rotors' angular accelerations stiffen: K += Σ Ω̇_r Kst_r (the
       polar inertia's Ω̇ K_st, docs/physics.md §8; nmk_mats.Kst); 0: none */
    int kst;
    void (*coefs)(void *ctx, const double *w, const double *alpha, const double *theta,
                  const double *wg, double *cd, double *ck);
    /* linear terms that vary with the rotors' speeds (bearings with tables
       against speed or mass coefficients); NULL: none (generated solvers).
       vary_add adds their M, C, K at speeds w to band arrays (a NULL array
       is skipped); vary_force subtracts from r the force of their change,
       (K(w) − K(wf)) q + (C(w) − C(wf)) v + (M(w) − M(wf)) a; vary_drift
       is the drift iteration's contraction from w_f to w, about
       max_i Σ_j |ΔK + c1 ΔC + c0 ΔM|_ij / |A_ii| with A's diagonal d. */
    void (*vary_add)(void *ctx, const double *w, double *M, double *C, double *K);
    void (*vary_force)(void *ctx, const double *w, const double *wf, const double *q,
                       const double *v, const double *a, double *r);
    double (*vary_drift)(void *ctx, const double *w, const double *wf, double c0, double c1,
                         const double *d);
    /* a timeline of events (timeline.h; NULL: none): next_event is the
       first step of a value after t (1e300: none), and events sets the
       values at t (side as speeds), returning non-zero when the linear part
       changed.  A step lands on each step of a value exactly: the Newmark
       step across it is split there (nmk_step) */
    double (*next_event)(void *ctx, double t);
    int (*events)(void *ctx, double t, int side);
    /* conditional events: after each step, with its end time and the
       elements' outputs; returns the number of triggers that fired (their
       changes start there).  NULL: none */
    int (*watch)(void *ctx, double t, const double *out);
    /* a dense system (a reduced model, runtime/reduce.h; k = n − 1): the
       step's linear part is one dense product from matrices formed at the
       factorisation (nmk_dense_predictor) instead of two band products and
       a band solve.  0: the band path */
    int dense;
    /* a small model's band loops written out for its sizes (a generated
       solver, compiler/emit/emit_small.c; NULL: the loops here).
       band_rows: b[i] += Σ_c Mr[i][c] xm[i + c] + Dr[i][c] xd[i + c], row
       i's band_ops_dot2 (over the full width: the same sums as over the
       rows' extents); band_solve: band_ops_solve_split for
       factors whose U has band_ku superdiagonals (taken when F has them).
       The same operations in the same order, less terms that are exact
       zeros (0 × a finite value): the same numbers. */
    void (*band_rows)(const double *restrict Mr, const double *restrict xm,
                      const double *restrict Dr, const double *restrict xd, double *restrict b);
    void (*band_solve)(const band_ops_split *F, double *restrict b);
    int band_ku;
} nmk_sys;

/* The matrices of one integration and the callbacks' context: apart from
   nmk_sys so that a generated solver's nmk_sys is one constant, while
   every sweep point has its own values. */
typedef struct nmk_mats {
    const double *M, *C, *K; /* band arrays, ld × n */
    const double *const *G;  /* per rotor, per rad/s */
    void *ctx;               /* of the speeds, external and nonlinear callbacks */
    const double *el_length; /* per element: its clearance (length parameter), m (may be NULL) */
    void *factor_ctx;        /* of the factorisation */
    const double *const *XD, *const *XK; /* nxd, nxk band arrays (nmk_sys) */
    const double *xd_rate, *xk_rate;     /* bounds of ‖M⁻¹X‖ per unit coefficient */
    const double *const *Kst;            /* per rotor, per rad/s² (nmk_sys.kst) */
    const double *kst_rate;              /* per rotor: a bound of ‖M⁻¹Kst_r‖ */
    void *vary_ctx;                      /* of the varying terms' callbacks (nmk_sys.vary_add) */
} nmk_mats;

typedef struct nm_opts {
    double h, beta, gamma;
    double tol_inc, tol_res; /* relative to the state plus a length scale */
    int max_iter;
} nm_opts;

/* Average acceleration (β = 1/4, γ = 1/2), tolerances 1e-10, 30 iterations. */
static inline nm_opts nmk_defaults(double h)
{
    return (nm_opts){
        .h = h, .beta = 0.25, .gamma = 0.5, .tol_inc = 1e-10, .tol_res = 1e-10, .max_iter = 30};
}

typedef struct nm_stats {
    long steps, newton_iterations, factorisations;
    int max_iterations;    /* most iterations in one step */
    long contact_steps;    /* steps with an element in contact */
    long drift_iterations; /* corrections for speeds that moved since the factorisation */
    long cut_steps;        /* steps Newton failed on, taken again as sub-steps (nmk_cut) */
    long events;           /* steps of values the run went through (nmk_sys.next_event) */
    long split_steps;      /* of them, those between two steps: the step was split there */
    long triggers;         /* conditional events that fired, the first at trigger_t */
    double trigger_t;
} nm_stats;

typedef struct nmk_state {
    nmk_mats mat;
    nm_opts o;
    double t, t0;
    double h_grid; /* the step: t = t0 + grid · h_grid between split steps */
    long grid;
    double *q, *v, *a;
    nm_stats stats;
    /* workspace, allocated once */
    double *A, *D;    /* band arrays: the factorised Newmark matrix; C + Σ w_r G_r */
    double *Mr, *Dr;  /* M and D as padded rows (band_ops.h), for the time loop */
    int *rx;          /* where each row of Mr and Dr is not zero (band_ops_row_extents) */
    int rx_on;        /* use rx: it leaves out an eighth of the rows' entries or more */
    double *xm, *xd;  /* the vectors M and D multiply, with k + W zeros of padding */
    band_ops_split F; /* A's factors for the time loop's solves */
    int *ipiv;
    double *Z, *W, *b, *qt, *vt, *tmp, *fext, *p;
    double *bf, *vk, *qk; /* speed-drift iterations */
    double *fS, *Jq, *Jv, *J, *g, *dS, *qS;
    int *piv_s;
    double *w, *alpha, *theta, *wfact; /* rotor speeds now and at the factorisation */
    double *alphaf;                    /* the accelerations at the factorisation (kst) */
    double *wg;                        /* the speeds the gyroscopic matrices see */
    double *an, *Ja;                   /* accelerations on S in Newton; their Jacobian */
    double *out;                       /* element outputs of the last step */
    double *Ke;                        /* K + Σ ck XK at the factorisation (nxk > 0) */
    double *cd, *ck, *cdf, *ckf;       /* coefficients now and at the factorisation */
    /* with varying terms (nmk_sys.vary_add): M, C, K with them at the
       factorisation's speeds, A's diagonal there, accelerations in drift */
    double *Mv, *Cv, *Kv, *Adiag, *ak;
    /* with a timeline (nmk_sys.next_event): K at the factorisation, its
       change since (K − Kf, once a ramp moved it), A's diagonal there and
       the change's drift contraction, max_i Σ_j |ΔK_ij| / |A_ii| */
    double *Kf, *Kd, *Adg, kdrift;
    int k_moved;
    /* the dense step (nmk_sys.dense): H = [A⁻¹ | A⁻¹M | A⁻¹D], 3n columns
       of nmk_dense_rows(n) (column-major, rows past n zero), and the vector
       it multiplies, [f | c0 q̃ | c1 q̃ − ṽ] */
    double *H, *x3;
    int factored;
    int newton_failed; /* the last step failed in Newton's iteration (not elsewhere) */
    int cannot_factor; /* the factorisation is not available (a solver without LAPACK) */
    double length_scale;
    nmk_sys view;            /* the interpreter's view of its system (runtime/newmark.c) */
    const void *sys;         /* the interpreter's ts_system */
    double brk_from, brk_at; /* nmk_next_break's last question and its answer */
    /* the Newmark coefficients of the step cf_h (nmk_coefs): c0 = 1/(βh²),
       c1 = γ/(βh), ha = h²(½ − β), va = (1 − γ)h, gh = γh */
    double cf_h, cf_c0, cf_c1, cf_ha, cf_va, cf_gh;
} nmk_state;

/* The coefficients of the step s->o.h, computed once a step length (the
   same expressions as written out before, so the same numbers): a step of
   a small model otherwise spent four divisions on them. */
static inline const nmk_state *nmk_coefs(nmk_state *s)
{
    if (s->cf_h != s->o.h) {
        double h = s->o.h, be = s->o.beta, ga = s->o.gamma;
        s->cf_c0 = 1.0 / (be * h * h), s->cf_c1 = ga / (be * h);
        s->cf_ha = h * h * (0.5 - be), s->cf_va = (1.0 - ga) * h, s->cf_gh = ga * h;
        s->cf_h = h;
    }
    return s;
}

/* The functions that run once per run or on rare paths (allocation, the
   factorisation, the initial acceleration, the messages of a divergence,
   step cuts) are NMK_COLD: static inline for the interpreter and a
   standalone generated solver, which compile everything here.  A generated
   solver that links the solver core (WHIRL_CORE_LINKED, docs/codegen.md)
   declares them only: newmark_cold.c defines them once in the core
   library (NMK_COLD_DEFINE), on the nmk_sys they are given, so only the
   step's hot path is compiled per model.  The arithmetic is the same
   either way (the same text, no contraction), so are the numbers. */
#if defined(NMK_COLD_DEFINE) || defined(WHIRL_CORE_LINKED)
#define NMK_COLD
#else
#define NMK_COLD static inline
#endif
#if defined(WHIRL_CORE_LINKED) && !defined(NMK_COLD_DEFINE)
#define NMK_COLD_BODY 0
#else
#define NMK_COLD_BODY 1
#endif

/* The step's helpers that run once a step (the speeds, their drift):
   inlined into a generated solver's step, where the system is a constant
   and a call's prologue and reloads of the state's pointers cost about
   as much as their work (gcc at -O2 keeps them as calls).  The
   interpreter's step keeps gcc's choice (nmk_speeds inlined there took 9
   instructions more a step; docs/performance.md).  The same text, so the
   same numbers. */
#if defined(__GNUC__) && defined(WHIRL_GENERATED)
#define NMK_HOT static inline __attribute__((always_inline))
#else
#define NMK_HOT static inline
#endif

/* Newton's forces and Jacobians: in a generated solver the model's own
   elements, gen_nl_body (compiler/emit/emit_model.c writes it, always
   inlined, after this header), which is the body of its y->nonlinear
   (gen_nl_eval): the same code, so the same numbers, without the call
   through the system and its NULL tests; elsewhere y->nonlinear. */
#ifdef WHIRL_GENERATED
static inline int gen_nl_body(void *ctx, double t, const double *q, const double *v,
                              const double *a, const double *w, const double *al, const double *th,
                              double *fS, double *Jq, double *Jv, double *Ja, double *out,
                              int *bad);
#define nmk_nonlinear(y, ...) gen_nl_body(__VA_ARGS__)
#else
#define nmk_nonlinear(y, ...) (y)->nonlinear(__VA_ARGS__)
#endif

NMK_COLD void nmk_free(nmk_state *s);
NMK_COLD int nmk_alloc(const nmk_sys *y, nmk_state *s);
NMK_COLD double nmk_workspace_bytes(const nmk_sys *y);
NMK_COLD int nmk_factorise(const nmk_sys *y, nmk_state *s, char *err, size_t errsize);
NMK_COLD void nmk_k_moved(const nmk_sys *y, nmk_state *s);
NMK_COLD int nmk_initial_acceleration(const nmk_sys *y, nmk_state *s, char *err, size_t errsize);
NMK_COLD int nmk_init(const nmk_sys *y, const nmk_mats *mat, nmk_state *s, const nm_opts *o,
                      const double *q0, const double *v0, double t0, double L, char *err,
                      size_t errsize);
NMK_COLD int nmk_divergence_text(char *err, size_t errsize, double t, double orbit,
                                 const char *what, double c, double f, const char *hint);
NMK_COLD int nmk_divergence(const nmk_sys *y, const nmk_state *s, int e, double orbit, char *err,
                            size_t errsize);
NMK_COLD int nmk_cut(const nmk_sys *y, nmk_state *s, double t_end, int depth, char *err,
                     size_t errsize);

/* What the nonlinear callback returns instead of a count (nlel.h). */
enum { NMK_NOT_FINITE = -1, NMK_BEYOND = -2 };

/* The response diverges when an element's orbit (its penetration plus its
   clearance) exceeds NMK_DIVERGE times its clearance: the step stops with
   "the response diverges", not with Newton's step advice. */
#define NMK_DIVERGE 100.0
/* nmk_sys.factor's answer where it was built with LAPACK but could not
   load it (a generated solver, compiler/emit/gen/solver_rt.c); −1: built
   without it */
#define NMK_NO_LAPACK_LOADED (-1000)

/* Refactorise when the drift iteration would converge slower than this. */
#define NMK_MAX_DRIFT 1e-4
enum { NMK_DRIFT_ITERATIONS = 12 };

static inline double *nmk_vec(size_t n)
{
    return calloc(n ? n : 1, sizeof(double));
}

/* The dense step's column length: n rounded up to a multiple of 4. */
static inline int nmk_dense_rows(int n)
{
    return (n + 3) & ~3;
}

#if NMK_COLD_BODY
NMK_COLD void nmk_free(nmk_state *s)
{
    double *bufs[] = {s->q,      s->v,   s->a,   s->b,     s->qt,    s->vt,    s->tmp,   s->fext,
                      s->p,      s->Z,   s->W,   s->Jq,    s->Jv,    s->J,     s->fS,    s->g,
                      s->dS,     s->qS,  s->w,   s->alpha, s->theta, s->wfact, s->out,   s->bf,
                      s->vk,     s->qk,  s->wg,  s->an,    s->Ja,    s->A,     s->D,     s->Mr,
                      s->Dr,     s->xm,  s->xd,  s->F.l,   s->F.u,   s->F.rd,  s->Ke,    s->cd,
                      s->ck,     s->cdf, s->ckf, s->Mv,    s->Cv,    s->Kv,    s->Adiag, s->ak,
                      s->alphaf, s->Kf,  s->Kd,  s->Adg,   s->H,     s->x3};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) free(bufs[i]);
    free(s->ipiv);
    free(s->piv_s);
    free(s->F.piv);
    free(s->F.ext);
    free(s->rx);
    memset(s, 0, sizeof *s);
}
#endif

#if NMK_COLD_BODY
NMK_COLD int nmk_alloc(const nmk_sys *y, nmk_state *s)
{
    size_t n = (size_t)y->n, ns = (size_t)y->ns, nr = (size_t)y->nrot;
    s->A = nmk_vec((size_t)y->ld * n);
    s->D = nmk_vec((size_t)y->ld * n);
    size_t W = (size_t)band_ops_width(y->k);
    s->Mr = nmk_vec(W * n);
    s->Dr = nmk_vec(W * n);
    s->xm = nmk_vec(n + W + (size_t)y->k);
    s->xd = nmk_vec(n + W + (size_t)y->k);
    s->F.n = y->n, s->F.k = y->k;
    s->F.l = nmk_vec((size_t)y->k * n);
    s->F.u = nmk_vec((size_t)(2 * y->k + 1) * n);
    s->F.rd = nmk_vec(n);
    s->F.piv = malloc((n ? n : 1) * sizeof *s->F.piv);
    s->F.ext = malloc((n ? 2 * n : 1) * sizeof *s->F.ext);
    s->rx = malloc((n ? 2 * n : 1) * sizeof *s->rx);
    s->ipiv = malloc((n ? n : 1) * sizeof *s->ipiv);
    s->piv_s = malloc((ns ? ns : 1) * sizeof *s->piv_s);
    double **v[] = {&s->q,    &s->v, &s->a,  &s->b,  &s->qt, &s->vt, &s->tmp,
                    &s->fext, &s->p, &s->bf, &s->vk, &s->qk, &s->an};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) *v[i] = nmk_vec(n);
    s->Z = nmk_vec(n * ns);
    double **w[] = {&s->W, &s->Jq, &s->Jv, &s->J, &s->Ja};
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++) *w[i] = nmk_vec(ns * ns);
    double **u[] = {&s->fS, &s->g, &s->dS, &s->qS};
    for (size_t i = 0; i < sizeof u / sizeof u[0]; i++) *u[i] = nmk_vec(ns);
    double **r[] = {&s->w, &s->alpha, &s->theta, &s->wfact, &s->wg, &s->alphaf};
    for (size_t i = 0; i < sizeof r / sizeof r[0]; i++) *r[i] = nmk_vec(nr + 1); /* + a profile */
    s->out = nmk_vec((size_t)y->nel * (size_t)y->nout);
    int ok = s->A && s->D && s->Mr && s->Dr && s->xm && s->xd && s->F.l && s->F.u && s->F.rd &&
             s->F.piv && s->F.ext && s->rx && s->ipiv && s->piv_s && s->Z && s->out;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) ok = ok && *v[i];
    for (size_t i = 0; i < 4; i++) ok = ok && *w[i] && *u[i] && *r[i];
    ok = ok && s->Ja && s->wg && s->alphaf;
    if (y->nxd > 0 || y->nxk > 0 || y->kst) {
        s->Ke = nmk_vec((size_t)y->ld * n);
        s->cd = nmk_vec((size_t)y->nxd), s->cdf = nmk_vec((size_t)y->nxd);
        s->ck = nmk_vec((size_t)y->nxk), s->ckf = nmk_vec((size_t)y->nxk);
        ok = ok && s->Ke && s->cd && s->cdf && s->ck && s->ckf;
    }
    if (ok && y->vary_add) {
        s->Mv = nmk_vec((size_t)y->ld * n);
        s->Cv = nmk_vec((size_t)y->ld * n);
        s->Kv = nmk_vec((size_t)y->ld * n);
        s->Adiag = nmk_vec(n);
        s->ak = nmk_vec(n);
        ok = s->Mv && s->Cv && s->Kv && s->Adiag && s->ak;
    }
    if (ok && y->dense) {
        s->H = nmk_vec(3 * n * (size_t)nmk_dense_rows(y->n));
        s->x3 = nmk_vec(3 * n);
        ok = s->H && s->x3;
    }
    if (ok && y->next_event) {
        s->Kf = nmk_vec((size_t)y->ld * n);
        s->Kd = nmk_vec((size_t)y->ld * n);
        s->Adg = nmk_vec(n);
        ok = s->Kf && s->Kd && s->Adg;
    }
    return ok ? 0 : -1;
}
#endif

/* The bytes nmk_alloc allocates for y: the memory estimates of both back
   ends (runtime/memory.h, a generated solver's --max-memory). */
#if NMK_COLD_BODY
NMK_COLD double nmk_workspace_bytes(const nmk_sys *y)
{
    double n = y->n, ns = y->ns, k = y->k, W = band_ops_width(y->k);
    double doubles = 2.0 * y->ld * n + 2 * W * n + 2 * (n + W + k) + k * n + (2 * k + 1) * n + n +
                     13 * n + n * ns + 5 * ns * ns + 4 * ns + 6.0 * (y->nrot + 1) +
                     (double)y->nel * y->nout;
    if (y->nxd > 0 || y->nxk > 0 || y->kst) doubles += (double)y->ld * n + 2.0 * (y->nxd + y->nxk);
    if (y->vary_add) doubles += 3.0 * y->ld * n + 2 * n;
    if (y->next_event) doubles += 2.0 * y->ld * n + n;
    if (y->dense) doubles += 3 * n * (nmk_dense_rows(y->n) + 1.0);
    return 8 * doubles + (double)sizeof(int) * (6 * n + ns);
}
#endif

/* M, C and K as the step sees them: with the varying terms at the
   factorisation's speeds, if there are any. */
static inline const double *nmk_mass(const nmk_sys *y, const nmk_state *s)
{
    return y->vary_add ? s->Mv : s->mat.M;
}

static inline const double *nmk_viscous(const nmk_sys *y, const nmk_state *s)
{
    return y->vary_add ? s->Cv : s->mat.C;
}

static inline const double *nmk_stiffness(const nmk_sys *y, const nmk_state *s)
{
    return y->vary_add ? s->Kv : s->mat.K;
}

/* The varying terms at speeds w: Mv, Cv, Kv = M, C, K + theirs. */
static inline void nmk_vary_at(const nmk_sys *y, nmk_state *s, const double *w)
{
    if (!y->vary_add) return;
    size_t size = (size_t)y->ld * y->n * sizeof *s->Mv;
    memcpy(s->Mv, s->mat.M, size);
    memcpy(s->Cv, s->mat.C, size);
    memcpy(s->Kv, s->mat.K, size);
    y->vary_add(s->mat.vary_ctx, w, s->Mv, s->Cv, s->Kv);
}

/* D = C + Σ_r w_r G_r (the rotors that turn). */
static inline void nmk_damping(const nmk_sys *y, const nmk_state *s, const double *w, double *D)
{
    band_ops_speed_damping((size_t)y->ld * y->n, nmk_viscous(y, s), y->nrot, s->mat.G, w, D);
}

/* D = C + Σ w_r G_r + Σ cd_j XD_j at the speeds the gyroscopic matrices
   see (C with the varying terms at them), and K's extra terms into s->Ke:
   the stiffness to use, returned. */
static inline const double *nmk_effective(const nmk_sys *y, nmk_state *s)
{
    nmk_vary_at(y, s, s->wg);
    nmk_damping(y, s, s->wg, s->D);
    size_t len = (size_t)y->ld * y->n;
    for (int j = 0; j < y->nxd; j++)
        if (s->cd[j] != 0.0)
            for (size_t i = 0; i < len; i++) s->D[i] += s->cd[j] * s->mat.XD[j][i];
    if (y->nxk == 0 && !y->kst) return nmk_stiffness(y, s);
    memcpy(s->Ke, nmk_stiffness(y, s), len * sizeof *s->Ke);
    for (int j = 0; j < y->nxk; j++)
        if (s->ck[j] != 0.0)
            for (size_t i = 0; i < len; i++) s->Ke[i] += s->ck[j] * s->mat.XK[j][i];
    for (int r = 0; y->kst && r < y->nrot; r++)
        if (s->alpha[r] != 0.0)
            for (size_t i = 0; i < len; i++) s->Ke[i] += s->alpha[r] * s->mat.Kst[r][i];
    return s->Ke;
}

/* The dense step's H = [A⁻¹ | A⁻¹M | A⁻¹D] (nmk_state.H) from A's split
   factors, M and D at the factorisation: a solve per column of I, M, D.
   Then y = A⁻¹ (f + M c0 q̃ + D (c1 q̃ − ṽ)) = H [f | c0 q̃ | c1 q̃ − ṽ]. */
#if NMK_COLD_BODY
static inline void nmk_dense_form(const nmk_sys *y, nmk_state *s)
{
    int n = y->n, k = y->k, ld = y->ld, np = nmk_dense_rows(n);
    const double *mats[2] = {nmk_mass(y, s), s->D};
    double *col = s->tmp;
    memset(s->H, 0, (size_t)3 * n * np * sizeof *s->H);
    for (int part = 0; part < 3; part++)
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++)
                col[i] = part == 0 ? (double)(i == j)
                         : i - j <= k && j - i <= k
                             ? mats[part - 1][(size_t)(2 * k + i - j) + (size_t)j * ld]
                             : 0.0;
            band_ops_solve_split(&s->F, col);
            for (int i = 0; i < n; i++) s->H[((size_t)part * n + j) * np + i] = col[i];
        }
}
#endif

/* D at the speeds w; A = K + c1 D + c0 M, factorised; Z = A⁻¹ P_S, W = P_Sᵀ Z. */
#if NMK_COLD_BODY
NMK_COLD int nmk_factorise(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    double h = s->o.h, c0 = 1.0 / (s->o.beta * h * h), c1 = s->o.gamma / (s->o.beta * h);
    const double *K = nmk_effective(y, s);
    band_ops_rows(y->n, y->k, y->ld, s->D, s->Dr);
    const double *mats[3] = {K, s->D, nmk_mass(y, s)};
    const double coef[3] = {1.0, c1, c0};
    band_ops_combine((size_t)y->ld * y->n, s->A, 3, coef, mats);
    if (y->vary_add) { /* M moved too; A's diagonal, for the drift estimate */
        band_ops_rows(y->n, y->k, y->ld, s->Mv, s->Mr);
        for (int i = 0; i < y->n; i++) s->Adiag[i] = s->A[(size_t)2 * y->k + (size_t)i * y->ld];
    }
    int w = band_ops_width(y->k);
    band_ops_row_extents(y->n, w, s->Mr, s->Dr, s->rx);
    long kept = 0; /* where they leave out little, the loop's bounds cost more than they save */
    for (int i = 0; i < y->n; i++) kept += s->rx[y->n + i] - s->rx[i];
    s->rx_on = 8 * kept <= 7 * (long)w * y->n;
    if (s->Kf) { /* a timeline's stiffness ramps drift from here (nmk_k_moved) */
        memcpy(s->Kf, s->mat.K, (size_t)y->ld * y->n * sizeof *s->Kf);
        for (int i = 0; i < y->n; i++) s->Adg[i] = s->A[(size_t)2 * y->k + (size_t)i * y->ld];
        s->k_moved = 0, s->kdrift = 0;
    }
    int info = y->factor(s->mat.factor_ctx, s->A, s->ipiv);
    s->cannot_factor = info < 0;
    if (info != 0) {
        snprintf(err, errsize,
                 info == NMK_NO_LAPACK_LOADED
                     ? "the Newmark matrix must be factorised at t = %g s (new settings) and "
                       "LAPACK could not be loaded (the line above says why): install it, or "
                       "build the solver at these settings (whirl build --set)"
                 : info < 0 ? "the Newmark matrix must be factorised at t = %g s (new settings) "
                              "and this solver has no LAPACK: build it with whirl build, or cc "
                              "-DWHIRL_LAPACK ..."
                            : "the Newmark matrix is singular at t = %g s (DOF %d): a part of the "
                              "model is free to move without stiffness or mass",
                 s->t, info - 1);
        return -1;
    }
    int n = y->n, ns = y->ns;
    band_ops_split_lu(y->ld, s->A, s->ipiv, &s->F);
    if (y->dense) nmk_dense_form(y, s);
    memset(s->Z, 0, (size_t)n * ns * sizeof *s->Z);
    for (int j = 0; j < ns; j++) s->Z[(size_t)j * n + y->S[j]] = 1.0;
    for (int j = 0; j < ns; j++) band_ops_solve_split(&s->F, s->Z + (size_t)j * n);
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++) s->W[(size_t)j * ns + i] = s->Z[(size_t)j * n + y->S[i]];
    memcpy(s->wfact, s->wg, (size_t)y->nrot * sizeof *s->wg);
    memcpy(s->alphaf, s->alpha, (size_t)y->nrot * sizeof *s->alpha);
    if (y->nxd > 0) memcpy(s->cdf, s->cd, (size_t)y->nxd * sizeof *s->cd);
    if (y->nxk > 0) memcpy(s->ckf, s->ck, (size_t)y->nxk * sizeof *s->ck);
    s->factored = 1;
    s->stats.factorisations++;
    return 0;
}
#endif

/* fmax(m, a) for an m that is not NaN (a NaN a leaves m), as a compare:
   gcc calls libm's fmax at -O2, once per element of every norm. */
static inline double nmk_max(double m, double a)
{
    return a > m ? a : m;
}

/* fmax(a, b) as compares (a NaN gives the other), for the drift's and
   Newton's bounds once a step: libm's call costs more than the step's use. */
static inline double nmk_fmax(double a, double b)
{
    return a != a ? b : nmk_max(a, b);
}

/* The rotors' speeds at t from their laws, and the speeds the gyroscopic
   matrices see: a free spin adds its rotor's mean twist rate, from the
   last step's velocities (one step behind). */
NMK_HOT void nmk_speeds(const nmk_sys *y, nmk_state *s, double t, int side)
{
    y->speeds(s->mat.ctx, t, side, s->w, s->alpha, s->theta);
    memcpy(s->wg, s->w, (size_t)y->nrot * sizeof *s->w);
    for (int i = 0; i < y->nspin; i++)
        s->wg[y->spin_rotor[i]] += y->spin_wgt[i] * s->v[y->spin_dof[i]];
    if (y->coefs) y->coefs(s->mat.ctx, s->w, s->alpha, s->theta, s->wg, s->cd, s->ck);
}

/* How far the speeds moved since the factorisation, as h·max|Ω − Ω_f|: the
   contraction factor of the drift iteration (nmk_step) is about this. */
NMK_HOT double nmk_speed_drift(const nmk_sys *y, const nmk_state *s)
{
    double d = 0;
    for (int r = 0; r < y->nrot; r++) d = nmk_max(d, fabs(s->wg[r] - s->wfact[r]));
    if (y->nxd == 0 && y->nxk == 0 && !y->kst) return d * s->o.h;
    double h = s->o.h, x = 0; /* the extra matrices' share: h ‖M⁻¹ΔD‖ + h² ‖M⁻¹ΔK‖ */
    for (int r = 0; y->kst && r < y->nrot; r++)
        x += h * h * fabs(s->alpha[r] - s->alphaf[r]) * s->mat.kst_rate[r];
    for (int j = 0; j < y->nxd; j++) x += h * fabs(s->cd[j] - s->cdf[j]) * s->mat.xd_rate[j];
    for (int j = 0; j < y->nxk; j++) x += h * h * fabs(s->ck[j] - s->ckf[j]) * s->mat.xk_rate[j];
    return d * h + x;
}

/* K moved by a timeline's ramp since the factorisation: ΔK = K − Kf into
   Kd and its drift contraction max_i Σ_j |ΔK_ij| / |A_ii| (A's diagonal
   at the factorisation), as the varying bearings' (vary_drift).  The step
   then iterates on ΔK q (nmk_drift_solve) and factorises again only when
   that exceeds NMK_MAX_DRIFT, not at every step of the ramp. */
#if NMK_COLD_BODY
NMK_COLD void nmk_k_moved(const nmk_sys *y, nmk_state *s)
{
    int n = y->n, k = y->k, ld = y->ld;
    size_t len = (size_t)ld * n;
    int moved = 0;
    for (size_t i = 0; i < len; i++) {
        s->Kd[i] = s->mat.K[i] - s->Kf[i];
        moved |= s->Kd[i] != 0.0;
    }
    s->k_moved = moved, s->kdrift = 0;
    for (int i = 0; moved && i < n; i++) { /* row i: entries (i, j) at Kd[2k + i − j + j·ld] */
        double sum = 0;
        for (int j = i - k < 0 ? 0 : i - k; j <= i + k && j < n; j++)
            sum += fabs(s->Kd[(size_t)(2 * k + i - j) + (size_t)j * ld]);
        s->kdrift = fmax(s->kdrift, sum / fabs(s->Adg[i]));
    }
}
#endif

/* The drift's contraction: the speeds' (gyroscopic), with varying terms
   theirs, and a timeline's stiffness ramp's; the largest. */
NMK_HOT double nmk_drift(const nmk_sys *y, const nmk_state *s)
{
    double d = nmk_fmax(nmk_speed_drift(y, s), s->k_moved ? s->kdrift : 0.0);
    if (!y->vary_add || !s->factored) return d;
    double h = s->o.h, c0 = 1.0 / (s->o.beta * h * h), c1 = s->o.gamma / (s->o.beta * h);
    return fmax(d, y->vary_drift(s->mat.vary_ctx, s->wg, s->wfact, c0, c1, s->Adiag));
}

static inline void nmk_element_message(const nmk_sys *y, int e, char *buf, size_t size)
{
    snprintf(buf, size, "element '%s' (line %d)", y->el_name[e], y->el_line[e]);
}

/* The failure of a nonlinear callback's code at time t: 0 if it is none. */
static inline int nmk_element_failure(const nmk_sys *y, int code, int bad, double t, char *err,
                                      size_t errsize)
{
    if (code != NMK_NOT_FINITE && code != NMK_BEYOND) return 0;
    char what[160];
    nmk_element_message(y, bad, what, sizeof what);
    const char *why = y->el_beyond && y->el_beyond[bad] ? y->el_beyond[bad] : "its law ends there";
    if (code == NMK_NOT_FINITE)
        snprintf(err, errsize, "%s gives a force that is not finite at t = %.9g s", what, t);
    else
        snprintf(err, errsize, "%s leaves the range of its law at t = %.9g s: %s", what, t, why);
    return -1;
}

/* Initial acceleration from M a = f − K q − D v (+ nonlinear forces). */
#if NMK_COLD_BODY
NMK_COLD int nmk_initial_acceleration(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    int n = y->n, bad = -1;
    y->external(s->mat.ctx, s->t, s->w, s->alpha, s->theta, s->fext);
    const double *K = nmk_effective(y, s);
    band_ops_matvec(n, y->k, y->ld, K, 1.0, s->q, 0.0, s->p);
    band_ops_matvec(n, y->k, y->ld, s->D, 1.0, s->v, 1.0, s->p);
    memcpy(s->A, nmk_mass(y, s), (size_t)y->ld * n * sizeof *s->A);
    int singular = y->mass_singular || y->factor(s->mat.factor_ctx, s->A, s->ipiv) != 0;
    /* forces that depend on accelerations: a few passes from a = 0 (their
       inertia is far below the masses', so each pass gains many digits) */
    int passes = y->accel && !singular ? 4 : 1;
    memset(s->a, 0, (size_t)n * sizeof *s->a);
    for (int pass = 0; pass < passes; pass++) {
        int code = y->nonlinear(s->mat.ctx, s->t, s->q, s->v, s->a, s->w, s->alpha, s->theta, s->fS,
                                NULL, NULL, NULL, s->out, &bad);
        if (nmk_element_failure(y, code, bad, s->t, err, errsize)) return -1; /* the start */
        for (int i = 0; i < n; i++) s->a[i] = s->fext[i] - s->p[i];
        for (int j = 0; j < y->ns; j++) s->a[y->S[j]] += s->fS[j];
        if (singular) {
            memset(s->a, 0, (size_t)n * sizeof *s->a);
            return 0;
        }
        band_ops_solve(n, y->k, y->ld, s->A, s->ipiv, s->a);
    }
    return 0;
}
#endif

/* Start at t0 from q0, v0 (NULL: zero); L is the elements' length scale. */
#if NMK_COLD_BODY
NMK_COLD int nmk_init(const nmk_sys *y, const nmk_mats *mat, nmk_state *s, const nm_opts *o,
                      const double *q0, const double *v0, double t0, double L, char *err,
                      size_t errsize)
{
    memset(s, 0, sizeof *s);
    s->mat = *mat;
    s->o = *o;
    s->t = s->t0 = t0;
    if (nmk_alloc(y, s)) {
        nmk_free(s);
        snprintf(err, errsize, "out of memory for the Newmark integrator");
        return -1;
    }
    if (q0) memcpy(s->q, q0, (size_t)y->n * sizeof *s->q);
    if (v0) memcpy(s->v, v0, (size_t)y->n * sizeof *s->v);
    s->length_scale = L > 0 ? L : 1e-6;
    s->h_grid = o->h;
    band_ops_rows(y->n, y->k, y->ld, s->mat.M, s->Mr);
    if (y->events) y->events(s->mat.ctx, t0, 1);
    nmk_speeds(y, s, t0, 1);
    if (nmk_initial_acceleration(y, s, err, errsize)) {
        nmk_free(s);
        return -1;
    }
    return 0;
}
#endif

/* The predictors q̃ = q + h v + h² (½ − β) a, ṽ = v + (1 − γ) h a and the
   vectors the linear part multiplies, c0 q̃ (xm) and c1 q̃ − ṽ (xd), two
   DOFs a pass: separate arrays (restrict), so gcc and clang pair each
   pass's two DOFs into SSE2 vectors at -O2 (a loop of run-time length
   stays scalar there).  Each entry is the same operations in the same
   order as one DOF at a time: the same numbers. */
static inline void nmk_predict(int n, const nmk_state *cf, const double *restrict q,
                               const double *restrict v, const double *restrict a,
                               double *restrict qt, double *restrict vt, double *restrict xm,
                               double *restrict xd)
{
    double h = cf->cf_h, c0 = cf->cf_c0, c1 = cf->cf_c1, ha = cf->cf_ha, va = cf->cf_va;
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        double q0 = q[i] + h * v[i] + ha * a[i], q1 = q[i + 1] + h * v[i + 1] + ha * a[i + 1];
        double v0 = v[i] + va * a[i], v1 = v[i + 1] + va * a[i + 1];
        qt[i] = q0, qt[i + 1] = q1, vt[i] = v0, vt[i + 1] = v1;
        xm[i] = c0 * q0, xm[i + 1] = c0 * q1;
        xd[i] = c1 * q0 - v0, xd[i + 1] = c1 * q1 - v1;
    }
    for (; i < n; i++) {
        qt[i] = q[i] + h * v[i] + ha * a[i];
        vt[i] = v[i] + va * a[i];
        xm[i] = c0 * qt[i];
        xd[i] = c1 * qt[i] - vt[i];
    }
}

/* b = f_ext + c0 M q̃ + D (c1 q̃ − ṽ) (in s->b), D at the factorisation:
   one pass over the rows of M and D side by side. */
static inline void nmk_linear_predictor(const nmk_sys *y, nmk_state *s)
{
    int n = y->n, k = y->k, w = band_ops_width(k);
    double h = s->o.h;
    nmk_predict(n, nmk_coefs(s), s->q, s->v, s->a, s->qt, s->vt, s->xm + k, s->xd + k);
    y->external(s->mat.ctx, s->t + h, s->w, s->alpha, s->theta, s->b);
    if (y->band_rows) { /* the same sums as over the rows' extents (band_ops_row_extents) */
        y->band_rows(s->Mr, s->xm, s->Dr, s->xd, s->b);
        return;
    }
    if (!s->rx_on) {
        for (int i = 0; i < n; i++)
            s->b[i] += band_ops_dot2(w, s->Mr + (size_t)i * w, s->xm + i, s->Dr + (size_t)i * w,
                                     s->xd + i);
        return;
    }
    for (int i = 0; i < n; i++) { /* over the row's extent (band_ops_row_extents) */
        int lo = s->rx[i], hi = s->rx[n + i];
        s->b[i] += band_ops_dot2(hi - lo, s->Mr + (size_t)i * w + lo, s->xm + i + lo,
                                 s->Dr + (size_t)i * w + lo, s->xd + i + lo);
    }
}

#include "runtime/numerics/newmark_dense.h" /* nmk_dense_predictor: the dense step */

static inline double nmk_inf_norm(const double *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = nmk_max(m, fabs(x[i]));
    return m;
}

/* Newton's functions take ns, the size of S, as their own argument (not
   y->ns): nmk_newton passes a constant for the common sizes, which gcc
   folds into their loops once they are inlined into it. */
#if defined(__GNUC__)
#define NMK_INLINE static inline __attribute__((always_inline))
#else
#define NMK_INLINE static inline
#endif

/* Newton's scale: |q_S|∞ over the lengths (twist angles left out) + L. */
NMK_INLINE double nmk_newton_scale(const nmk_sys *y, int ns, const double *qS, double L)
{
    if (!y->twist) return nmk_inf_norm(qS, ns) + L;
    double m = 0;
    for (int i = 0; i < ns; i++)
        if (!y->twist[y->S[i]]) m = nmk_max(m, fabs(qS[i]));
    return m + L;
}

/* Is x (a residual or an increment on S) within tol: |x_i| ≤ tol·scale on
   the lengths, ≤ tol·(scale + |q_i|) on twist angles? */
NMK_INLINE int nmk_newton_small(const nmk_sys *y, int ns, const double *x, const double *qS,
                                double tol, double scale)
{
    if (!y->twist) return nmk_inf_norm(x, ns) <= tol * scale;
    for (int i = 0; i < ns; i++)
        if (!(fabs(x[i]) <= tol * (scale + (y->twist[y->S[i]] ? fabs(qS[i]) : 0.0)))) return 0;
    return 1;
}

/* The residual Newton can reach, in metres: tol_res·scale, or its
   rounding floor when that is larger.  g is evaluated in floating point,
   so an iterate within one rounding of the solution (|Δq| ≈ ε·scale)
   leaves |g| ≈ ‖J‖∞·ε·scale; with a contact so stiff for the step that
   ‖J‖ = ‖I − W ∂f/∂q‖ exceeds about 10⁴, that is above tol_res·scale and
   no iterate could pass.  NMK_ROUNDING ulps of margin. */
#define NMK_ROUNDING 32.0
static inline double nmk_newton_reach(const nmk_state *s, double scale, double jnorm)
{
    return nmk_fmax(s->o.tol_res, NMK_ROUNDING * DBL_EPSILON * jnorm) * scale;
}

/* ‖J‖∞ of the ns × ns column-major J. */
static inline double nmk_row_norm(const double *J, int ns)
{
    double m = 0;
    for (int i = 0; i < ns; i++) {
        double r = 0;
        for (int j = 0; j < ns; j++) r += fabs(J[(size_t)j * ns + i]);
        m = nmk_max(m, r);
    }
    return m;
}

/* Column j of Newton's matrix, δ_ij − Σ_k W_ik Js_k (Js = column j of
   Jq + c1 Jv), each entry summed in k's order as a plain loop would: rows
   four at a time in registers along W's contiguous columns; a zero Js_k
   (no contact on that DOF) subtracts nothing. */
static inline void nmk_newton_column(const double *W, const double *Js, int j, int ns, double *Jj)
{
    int i = 0;
    for (; i + 4 <= ns; i += 4) {
        double a0 = i == j, a1 = i + 1 == j, a2 = i + 2 == j, a3 = i + 3 == j;
        for (int k = 0; k < ns; k++) {
            double jk = Js[k];
            if (jk == 0.0) continue;
            const double *w = W + (size_t)k * ns + i;
            a0 -= w[0] * jk, a1 -= w[1] * jk, a2 -= w[2] * jk, a3 -= w[3] * jk;
        }
        Jj[i] = a0, Jj[i + 1] = a1, Jj[i + 2] = a2, Jj[i + 3] = a3;
    }
    for (; i < ns; i++) {
        double a = i == j;
        for (int k = 0; k < ns; k++)
            if (Js[k] != 0.0) a -= W[(size_t)k * ns + i] * Js[k];
        Jj[i] = a;
    }
}

#define NMK_MAX_HALVINGS 8

/* Is the iterate within tol_inc of the solution, judged by increments
   scaled to the state (docs/physics.md §10)?  Yes when the last increment
   was, or when the simplified Newton correction −J⁻¹ g (J the last
   factorised matrix, g the residual here) is: the estimate of this
   iterate's own error that Deuflhard's error-oriented Newton tests
   (Newton Methods for Nonlinear Problems, 2004, §2.1.2), one solve with
   the factors Newton already has, no new evaluation of the elements.
   Overwrites s->dS with the correction when it tests it (the next
   increment is solved afresh). */
NMK_INLINE int nmk_newton_settled(const nmk_sys *y, nmk_state *s, int ns, double scale)
{
    if (nmk_newton_small(y, ns, s->dS, s->qS, s->o.tol_inc, scale)) return 1;
    for (int i = 0; i < ns; i++) s->dS[i] = -s->g[i];
    dense_lu_solve(ns, s->J, s->piv_s, s->dS);
    return nmk_newton_small(y, ns, s->dS, s->qS, s->o.tol_inc, scale);
}

/* Does Newton's first iterate pass its test because its residual is 0?
   With no force in the last step (rest: every f_S 0, the predictor
   q_S = y_S + W·0 finite, so W's entries are: W·0 would be NaN) and none
   at the predictor, each g_i = q_S,i − y_S,i − Σ W_ij·0 is ±0 exactly
   (x ± 0 = x), so |g| = 0 is within reach of any finite scale (tol_res ≥ 0:
   nmk_defaults sets it, nothing else), and a step without contact is
   done: the same answer as computing g, without its sums and norms. */
static inline int nmk_newton_rest(int ns, const double *fS, int rest)
{
    for (int j = 0; rest && j < ns; j++) rest = fS[j] == 0.0;
    return rest;
}

/* Newton on q_S: g = q_S − y_S − W f_S(q_S, v_S).  q holds y with the S
   entries being iterated, v the matching velocities on S.  Converged: the
   residual within reach (nmk_newton_reach) and the last increment or the
   next one's estimate within tol_inc (nmk_newton_settled); or, with no
   contact, the linear predictor.  The line search halves a step whose
   residual did not decrease, unless that residual is already within
   reach (at the rounding floor |g| is noise, and does not decrease).
   After max_iter iterations a residual within tol_res is taken (the
   increment is not).  ns is y->ns (nmk_newton). */
NMK_INLINE int nmk_newton_on(const nmk_sys *y, nmk_state *s, int ns, char *err, size_t errsize)
{
    int bad = -1, it, beyond = -1, done = 0;
    const int *S = y->S;
    double c1 = nmk_coefs(s)->cf_c1, L = s->length_scale, jnorm = 0;
    double g2_base = 0, lambda = 1; /* the line search: |g|² where the step began, its length */
    int halvings = 0;
    double c0 = s->cf_c0;
    double *q = s->p, *v = s->tmp, *a = s->an; /* full-size scratch; the elements read only S */
    int rest = 1; /* no force in the last step: the predictor is the linear step's q_S */
    for (int i = 0; i < ns; i++) { /* predictor: last step's forces */
        double acc = s->b[S[i]];
        for (int j = 0; j < ns; j++) acc += s->W[(size_t)j * ns + i] * s->fS[j];
        s->qS[i] = acc;
        rest &= s->fS[i] == 0.0 && isfinite(acc);
    }
    for (it = 0; it <= s->o.max_iter; it++) {
        for (int i = 0; i < ns; i++) {
            int d = S[i];
            q[d] = s->qS[i];
            v[d] = s->vt[d] + c1 * (s->qS[i] - s->qt[d]);
            if (y->accel) a[d] = c0 * (s->qS[i] - s->qt[d]);
        }
        int contacts =
            nmk_nonlinear(y, s->mat.ctx, s->t + s->o.h, q, v, a, s->w, s->alpha, s->theta, s->fS,
                          s->Jq, s->Jv, y->accel ? s->Ja : NULL, s->out, &bad);
        if (contacts == NMK_NOT_FINITE)
            return nmk_element_failure(y, contacts, bad, s->t + s->o.h, err, errsize);
        /* an iterate beyond an element's law may come back: only the step's end counts */
        beyond = contacts == NMK_BEYOND ? bad : -1;
        if (beyond >= 0) contacts = 1;
        if (it == 0 && contacts == 0 && nmk_newton_rest(ns, s->fS, rest)) {
            done = 1;
            break; /* the test below, whose residual is 0 here: the predictor is the solution */
        }
        for (int i = 0; i < ns; i++) {
            double acc = s->qS[i] - s->b[S[i]];
            for (int j = 0; j < ns; j++) acc -= s->W[(size_t)j * ns + i] * s->fS[j];
            s->g[i] = acc;
        }
        double g2 = 0;
        for (int i = 0; i < ns; i++) g2 += s->g[i] * s->g[i];
        double scale = nmk_newton_scale(y, ns, s->qS, L);
        int reached =
            nmk_newton_small(y, ns, s->g, s->qS, nmk_newton_reach(s, scale, jnorm) / scale, scale);
        /* no decrease, and not at the rounding floor (where |g| is noise): back along the step */
        if (it > 0 && !reached && halvings < NMK_MAX_HALVINGS && it < s->o.max_iter &&
            !(g2 <= (1 - 2e-4 * lambda) * g2_base)) {
            for (int i = 0; i < ns; i++) s->dS[i] *= 0.5, s->qS[i] -= s->dS[i];
            lambda *= 0.5, halvings++;
            s->stats.newton_iterations++;
            continue;
        }
        g2_base = g2, lambda = 1, halvings = 0;
        if (reached &&
            ((it > 0 && nmk_newton_settled(y, s, ns, scale)) || (it == 0 && contacts == 0))) {
            done = 1;
            break; /* a step without contact is linear: the predictor is the solution */
        }
        if (it == s->o.max_iter) break;
        /* J = I − W (Jq + c1 Jv + c0 Ja), solve J δ = −g */
        if (y->accel)
            for (size_t i = 0; i < (size_t)ns * ns; i++) s->Jq[i] += c0 * s->Ja[i];
        /* Jq + c1 Jv once (the same sums the product used to form per row) */
        for (size_t i = 0; i < (size_t)ns * ns; i++) s->Jq[i] += c1 * s->Jv[i];
        for (int j = 0; j < ns; j++)
            nmk_newton_column(s->W, s->Jq + (size_t)j * ns, j, ns, s->J + (size_t)j * ns);
        for (int i = 0; i < ns; i++) s->dS[i] = -s->g[i];
        jnorm = nmk_row_norm(s->J, ns);
        if (dense_lu_factor(ns, s->J, s->piv_s) != 0) break;
        dense_lu_solve(ns, s->J, s->piv_s, s->dS);
        for (int i = 0; i < ns; i++) s->qS[i] += s->dS[i];
        s->stats.newton_iterations++;
    }
    if (it > s->stats.max_iterations) s->stats.max_iterations = it;
    if (!done &&
        !nmk_newton_small(y, ns, s->g, s->qS, s->o.tol_res, nmk_newton_scale(y, ns, s->qS, L))) {
        char what[160] = "the nonlinear elements";
        if (y->nel == 1) nmk_element_message(y, 0, what, sizeof what);
        s->newton_failed = 1;
        snprintf(err, errsize,
                 "Newton's method did not converge at t = %.9g s on %s (residual %.3g m after %d "
                 "iterations): reduce the step (now %g s)",
                 s->t + s->o.h, what, nmk_inf_norm(s->g, ns), it, s->o.h);
        return -1;
    }
    if (beyond >= 0) return nmk_element_failure(y, NMK_BEYOND, beyond, s->t + s->o.h, err, errsize);
    return 0;
}

/* Newton on S, its loops on y->ns (a generated solver's constant). */
static inline int nmk_newton(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    return nmk_newton_on(y, s, y->ns, err, errsize);
}

/* b += f z, two entries a pass on restrict arrays (gcc and clang pair them
   into SSE2 vectors at -O2; a loop of run-time length on arrays that may
   alias stays scalar): each entry the same product and sum as one at a
   time, so the same numbers. */
static inline void nmk_add_scaled(int n, double f, const double *restrict z, double *restrict b)
{
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        double b0 = b[i] + z[i] * f, b1 = b[i + 1] + z[i + 1] * f;
        b[i] = b0, b[i + 1] = b1;
    }
    for (; i < n; i++) b[i] += z[i] * f;
}

/* q_{n+1} (into s->b) from the linear step y = A⁻¹ b in s->b: Newton on S,
   q = y + Z f_S (a rank-ns update through the condensed compliance W).
   0 or −1. */
static inline int nmk_solve_nonlinear(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    int n = y->n, ns = y->ns;
    if (ns == 0) return 0;
    if (nmk_newton(y, s, err, errsize)) return -1;
    for (int j = 0; j < ns; j++) {
        double fj = s->fS[j];
        if (fj == 0.0) continue;
        const double *zj = s->Z + (size_t)j * n;
        for (int i = 0; i < n; i++) s->b[i] += zj[i] * fj;
    }
    return 0;
}

/* nmk_solve_nonlinear for the dense step (a reduced model): Newton's loops
   on a constant size for the elements of 2 DOFs (a rub, a bearing, a
   squeeze film: one element in the plane) and the update two entries a
   pass (nmk_add_scaled).  The same operations in the same order as
   nmk_solve_nonlinear, so the same numbers; the band path keeps its own
   (docs/performance.md, "Model reduction": on its small models the pairs
   cost more than they save). */
static inline int nmk_solve_nonlinear_dense(const nmk_sys *y, nmk_state *s, char *err,
                                            size_t errsize)
{
    int n = y->n, ns = y->ns;
    if (ns == 0) return 0;
    if (ns == 2 ? nmk_newton_on(y, s, 2, err, errsize) : nmk_newton(y, s, err, errsize)) return -1;
    for (int j = 0; j < ns; j++)
        if (s->fS[j] != 0.0) nmk_add_scaled(n, s->fS[j], s->Z + (size_t)j * n, s->b);
    return 0;
}

/* The same from the right-hand side b in s->b: y = A⁻¹ b by the band
   solve first. */
static inline int nmk_solve_step(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    if (y->band_solve && s->F.ku == y->band_ku)
        y->band_solve(&s->F, s->b);
    else
        band_ops_solve_split(&s->F, s->b);
    return nmk_solve_nonlinear(y, s, err, errsize);
}

/* The step when the speeds moved since A was factorised (newmark.c says
   why this converges): A_f q = b_f − ΔD v, v = ṽ + c₁ (q − q̃), iterated on v.
   0, −1 on failure, or 1 if it did not converge (the caller factorises). */
static inline int nmk_drift_solve(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    int n = y->n;
    double h = s->o.h, c1 = s->o.gamma / (s->o.beta * h);
    double c = 2 * nmk_drift(y, s), c0 = 1.0 / (s->o.beta * h * h);
    memcpy(s->bf, s->b, (size_t)n * sizeof *s->b);
    for (int i = 0; i < n; i++) {
        s->vk[i] = s->v[i] + h * s->a[i];
        s->qk[i] = s->qt[i] + (s->vk[i] - s->vt[i]) / c1; /* the q the guess implies */
    }
    for (int it = 0; it < NMK_DRIFT_ITERATIONS; it++) {
        memcpy(s->b, s->bf, (size_t)n * sizeof *s->b);
        for (int r = 0; r < y->nrot; r++) {
            double dw = s->wg[r] - s->wfact[r];
            if (dw != 0.0) band_ops_matvec(n, y->k, y->ld, s->mat.G[r], -dw, s->vk, 1.0, s->b);
        }
        for (int j = 0; j < y->nxd; j++) {
            double dc = s->cd[j] - s->cdf[j];
            if (dc != 0.0) band_ops_matvec(n, y->k, y->ld, s->mat.XD[j], -dc, s->vk, 1.0, s->b);
        }
        for (int j = 0; j < y->nxk; j++) {
            double dc = s->ck[j] - s->ckf[j];
            if (dc != 0.0) band_ops_matvec(n, y->k, y->ld, s->mat.XK[j], -dc, s->qk, 1.0, s->b);
        }
        for (int r = 0; y->kst && r < y->nrot; r++) {
            double da = s->alpha[r] - s->alphaf[r];
            if (da != 0.0) band_ops_matvec(n, y->k, y->ld, s->mat.Kst[r], -da, s->qk, 1.0, s->b);
        }
        if (s->k_moved) band_ops_matvec(n, y->k, y->ld, s->Kd, -1.0, s->qk, 1.0, s->b);
        if (y->vary_add) { /* the varying terms' change, at the guess */
            for (int i = 0; i < n; i++) s->ak[i] = c0 * (s->qk[i] - s->qt[i]);
            y->vary_force(s->mat.vary_ctx, s->wg, s->wfact, s->qk, s->vk, s->ak, s->b);
        }
        if (nmk_solve_step(y, s, err, errsize)) return -1;
        /* within c |Δq_i| ≤ tol (scale + |q_i| on twist angles), scale over the lengths */
        double dq = 0, scale = s->length_scale, twist = -INFINITY, tol = s->o.tol_inc;
        for (int i = 0; i < n; i++) {
            double d = fabs(s->b[i] - s->qk[i]);
            if (y->twist && y->twist[i]) {
                twist = fmax(twist, c * d - tol * fabs(s->b[i]));
            } else {
                dq = fmax(dq, d);
                scale = fmax(scale, fabs(s->b[i]));
            }
            s->qk[i] = s->b[i];
            s->vk[i] = s->vt[i] + c1 * (s->b[i] - s->qt[i]);
        }
        s->stats.drift_iterations++;
        if (c * dq <= tol * scale && twist <= tol * scale) return 0;
    }
    return 1;
}

/* The element whose orbit is beyond NMK_DIVERGE × its clearance, or −1;
 *orbit its orbit radius (penetration + clearance). */
static inline int nmk_diverging(const nmk_sys *y, const nmk_state *s, double *orbit)
{
    if (!y->el_penetration || !s->mat.el_length) return -1;
    for (int e = 0; e < y->nel; e++) {
        double c = s->mat.el_length[e];
        if (y->el_penetration[e] < 0 || !(c > 0)) continue;
        double r = s->out[(size_t)e * y->nout + y->el_penetration[e]] + c;
        if (r > NMK_DIVERGE * c) return *orbit = r, e;
    }
    return -1;
}

/* The message of a response beyond NMK_DIVERGE × an element's clearance c
   at t (orbit its radius, f its contact force, what the element, hint what
   such growth there usually is, or NULL), for every integrator: −1. */
#if NMK_COLD_BODY
NMK_COLD int nmk_divergence_text(char *err, size_t errsize, double t, double orbit,
                                 const char *what, double c, double f, const char *hint)
{
    snprintf(err, errsize,
             "the response diverges at t = %.6g s (orbit %.3g mm at %s, %.0f x its clearance "
             "%.3g mm, contact force %.3g N): the motion is unstable at this speed; %s",
             t, orbit * 1e3, what, orbit / c, c * 1e3, f,
             hint ? hint
                  : "a self-excited instability at this speed; a smaller step will not help");
    return -1;
}
#endif

/* "the response diverges at t = …": where, how far, its contact force, and
   what it usually is. */
#if NMK_COLD_BODY
NMK_COLD int nmk_divergence(const nmk_sys *y, const nmk_state *s, int e, double orbit, char *err,
                            size_t errsize)
{
    const double *o = s->out + (size_t)e * y->nout;
    double f = y->el_normal && y->el_normal[e] ? fabs(o[0]) : hypot(o[0], o[1]);
    char what[160];
    nmk_element_message(y, e, what, sizeof what);
    return nmk_divergence_text(err, errsize, s->t, orbit, what, s->mat.el_length[e], f,
                               y->el_diverges ? y->el_diverges[e] : NULL);
}
#endif

/* y->next_break(t), remembered on the dense step: the first breakpoint b
   after t_q (strictly after, speed_law_next_break) is the first after
   every t in [t_q, b) while the laws stay as they are, and only events
   change them (nmk_sys.events, .watch: with those it asks every time, as
   it does on the band path).  The step asks twice, at its start and at
   its end (nmk_restart_at_break, nmk_snap_break). */
static inline double nmk_next_break(const nmk_sys *y, nmk_state *s, double t)
{
    if (!y->dense || y->events || y->watch) return y->next_break(s->mat.ctx, t);
    if (!(t >= s->brk_from && t < s->brk_at))
        s->brk_from = t, s->brk_at = y->next_break(s->mat.ctx, t);
    return s->brk_at;
}

/* A breakpoint of a speed law within tol of t, or t. */
static inline double nmk_snap_break(const nmk_sys *y, nmk_state *s, double t, double tol)
{
    double b = y->next_break ? nmk_next_break(y, s, t - tol) : 1e300;
    return b <= t + tol ? b : t;
}

/* At a breakpoint of a speed law (an acceleration jumps) the step starts
   from the acceleration after it, solved again as at the start (the last
   step ended with the one before it); A is factorised again after. */
static inline int nmk_restart_at_break(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    if (!y->next_break || y->mass_singular || s->stats.steps == 0) return 0; /* massless: q̈ = 0 */
    double tol = 1e-9 * s->o.h, tb = nmk_next_break(y, s, s->t - tol);
    if (!(tb <= s->t + tol)) return 0;
    nmk_speeds(y, s, tb, 1);
    s->factored = 0;
    return nmk_initial_acceleration(y, s, err, errsize);
}

/* A step of a value at s->t (an event): the values after it, and the
   acceleration solved again from them (the step before ended with the
   values before it); A is factorised again only when the linear part
   changed.  A jump in a force changes the acceleration, not the
   displacement or the velocity. */
static inline int nmk_restart_at_event(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    if (!y->next_event) return 0;
    double tol = 1e-9 * s->h_grid, te = y->next_event(s->mat.ctx, s->t - tol);
    if (!(te <= s->t + tol)) return 0;
    if (y->events(s->mat.ctx, te, 1)) s->factored = 0;
    s->stats.events++;
    if (y->mass_singular) return 0; /* massless DOFs: q̈ = 0 */
    nmk_speeds(y, s, s->t, 1);
    return nmk_initial_acceleration(y, s, err, errsize);
}

/* The step's end from its displacements y (s->b): a = c0 (y − q̃),
   v = ṽ + γh a, q = y, two DOFs a pass as nmk_predict (the same numbers);
   returns the sum of the q in two partial sums, whose only use is to tell
   whether one is not finite. */
static inline double nmk_update(int n, double c0, double gh, const double *restrict y,
                                const double *restrict qt, const double *restrict vt,
                                double *restrict q, double *restrict v, double *restrict a)
{
    double s0 = 0, s1 = 0;
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        double y0 = y[i], y1 = y[i + 1];
        double a0 = c0 * (y0 - qt[i]), a1 = c0 * (y1 - qt[i + 1]);
        v[i] = vt[i] + gh * a0, v[i + 1] = vt[i + 1] + gh * a1;
        a[i] = a0, a[i + 1] = a1;
        q[i] = y0, q[i + 1] = y1;
        s0 += y0, s1 += y1;
    }
    for (; i < n; i++) {
        double a0 = c0 * (y[i] - qt[i]);
        v[i] = vt[i] + gh * a0;
        a[i] = a0;
        q[i] = y[i];
        s0 += y[i];
    }
    return s0 + s1;
}

/* Advance one step of s->o.h, to t_end.  0, or −1 with a message naming
   the time and element; on −1, q, v, a and t are still the step's start. */
static inline int nmk_step_to(const nmk_sys *y, nmk_state *s, double t_end, char *err,
                              size_t errsize)
{
    int n = y->n, ns = y->ns;
    double h = s->o.h;
    s->newton_failed = 0;
    if (nmk_restart_at_break(y, s, err, errsize)) return -1;
    if (y->events && y->events(s->mat.ctx, t_end, -1)) { /* the step's values: a ramp */
        if (s->Kf && s->factored)
            nmk_k_moved(y, s);
        else
            s->factored = 0;
    }
    nmk_speeds(y, s, nmk_snap_break(y, s, s->t + h, 1e-9 * h),
               -1); /* the step's end, from before */
    /* the drift once a step (a pure function: the same as evaluated twice) */
    double drift = nmk_drift(y, s);
    if (!s->factored || drift > NMK_MAX_DRIFT) {
        if (nmk_factorise(y, s, err, errsize)) return -1;
        drift = nmk_drift(y, s);
    }
    int rc, drifting = drift > 0;
    if (y->dense && !drifting) { /* y = A⁻¹ b in one product (nmk_dense_predictor) */
        nmk_dense_predictor(y, s);
        rc = nmk_solve_nonlinear_dense(y, s, err, errsize);
    } else {
        nmk_linear_predictor(y, s);
        rc = drifting ? nmk_drift_solve(y, s, err, errsize) : nmk_solve_step(y, s, err, errsize);
    }
    if (rc > 0) { /* the drift iteration stalled: factorise at these speeds */
        if (nmk_factorise(y, s, err, errsize)) return -1;
        nmk_linear_predictor(y, s);
        rc = nmk_solve_step(y, s, err, errsize);
    }
    if (rc) return -1;
    nmk_coefs(s); /* this step's h: its coefficients */
    double sum = nmk_update(n, s->cf_c0, s->cf_gh, s->b, s->qt, s->vt, s->q, s->v, s->a);
    s->t = t_end;
    int fired = y->watch ? y->watch(s->mat.ctx, s->t, s->out) : 0;
    if (fired && s->stats.triggers == 0) s->stats.trigger_t = s->t;
    s->stats.triggers += fired;
    for (int j = 0; j < ns; j++)
        if (s->fS[j] != 0.0) {
            s->stats.contact_steps++;
            break;
        }
    double orbit;
    int e = isfinite(sum) ? nmk_diverging(y, s, &orbit) : -1;
    if (e >= 0) return nmk_divergence(y, s, e, orbit, err, errsize);
    if (!isfinite(sum)) {
        snprintf(err, errsize,
                 "the solution is not finite at t = %.9g s: the model diverged (check supports "
                 "and stiffnesses, or reduce the step, now %g s)",
                 s->t, h);
        return -1;
    }
    return 0;
}

/* The step length s->o.h, refactorising at the next step when it changes. */
static inline void nmk_set_step(nmk_state *s, double h)
{
    if (s->o.h != h) s->o.h = h, s->factored = 0;
}

/* Step subdivision: a step Newton fails on is taken again as two halves,
   each halved again where it fails, down to 2^-NMK_MAX_CUTS of the step;
   the halves end on the step's end, so the rows stay on the output grid.
   A failed attempt leaves the state at its start (nmk_step_to), so the
   halves start from there.  Contact onset in a stiff contact is what
   needs it: a step far longer than the contact's period lands deep in
   the stator, where Newton's linearisations in and out of contact
   disagree; a step that resolves the impact converges. */
enum { NMK_MAX_CUTS = 10 }; /* the message below says 10 */

#if NMK_COLD_BODY
NMK_COLD int nmk_cut(const nmk_sys *y, nmk_state *s, double t_end, int depth, char *err,
                     size_t errsize)
{
    double t_start = s->t, t_mid = t_start + 0.5 * (t_end - t_start);
    double ends[2] = {t_mid, t_end};
    for (int half = 0; half < 2; half++) {
        nmk_set_step(s, ends[half] - s->t);
        int rc = nmk_step_to(y, s, ends[half], err, errsize);
        if (rc && s->newton_failed && depth < NMK_MAX_CUTS)
            rc = nmk_cut(y, s, ends[half], depth + 1, err, errsize);
        if (rc) return -1;
    }
    return 0;
}
#endif

/* A step to t_end of s->o.h, taken again as halves where Newton fails. */
static inline int nmk_part(const nmk_sys *y, nmk_state *s, double t_end, char *err, size_t errsize)
{
    double h = s->o.h;
    int rc = nmk_step_to(y, s, t_end, err, errsize);
    if (rc && s->newton_failed) {
        char first[512]; /* the message of the whole step, if the halves fail */
        snprintf(first, sizeof first, "%s", err);
        s->stats.cut_steps++;
        rc = nmk_cut(y, s, t_end, 1, err, errsize);
        nmk_set_step(s, h);
        if (rc && (s->newton_failed || s->cannot_factor)) /* not a failure of its own */
            snprintf(err, errsize, "%s%s", first,
                     s->cannot_factor ? "" : "; halving the step 10 times did not help");
    }
    return rc;
}

/* Advance one step of the grid, t0 + k·h (no drift from summing h).  A
   step of a value strictly inside it splits it there: a step to it, the
   values after it, a step on to the grid; A is factorised for each part
   and again for the steps after.  0, or −1 with a message naming the time
   and element. */
static inline int nmk_step(const nmk_sys *y, nmk_state *s, char *err, size_t errsize)
{
    double h = s->h_grid, t1 = s->t0 + (s->grid + 1) * h, tol = 1e-9 * h;
    if (nmk_restart_at_event(y, s, err, errsize)) return -1;
    double te = y->next_event ? y->next_event(s->mat.ctx, s->t + tol) : 1e300;
    int rc;
    if (!(te < t1 - tol)) {
        rc = nmk_part(y, s, t1, err, errsize);
    } else {
        nmk_set_step(s, te - s->t);
        rc = nmk_part(y, s, te, err, errsize);
        if (rc == 0) rc = nmk_restart_at_event(y, s, err, errsize);
        if (rc == 0) nmk_set_step(s, t1 - te);
        if (rc == 0) rc = nmk_part(y, s, t1, err, errsize);
        nmk_set_step(s, h);
        s->stats.split_steps++;
    }
    if (rc == 0) s->stats.steps++, s->grid++;
    return rc;
}

#endif
