/*
 * solver_rt.c — the model-specific half of a generated solver's runtime:
 * the model's Newmark integration as the shared drivers see it (its
 * system as one constant nmk_sys, its start, step, samples and probes),
 * and main, which hands the model to the model-independent half
 * (solver_main.c: the command line, --set, --sweep, MPI's sweeps,
 * --write-system) through a gen_desc.  `whirl emit` writes it after the
 * model section (struct gen_data, gen_base, the tables of
 * solver_types.h, gen_nl_eval).
 *
 * Everything else is whirl's own code: the transients, steady states,
 * sweeps, summaries and results folders are the drivers the interpreter
 * runs (runtime/drive/), the integration is runtime/numerics/newmark_core.h
 * or rk_core.h called with a system whose sizes are compile-time constants.
 * A solver that links the solver core compiles only this file's code, the
 * model's and the step's hot path (newmark_core.h's NMK_COLD functions and
 * solver_main.c are in the library).  So the numbers, files and messages
 * are the interpreter's; docs/codegen.md says what differs.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef WHIRL_LAPACK
#include <dlfcn.h>
#include <pthread.h>
#endif
#ifdef WHIRL_MPI
#include <mpi.h>
#endif

#include "compiler/emit/gen/solver_main.h"
#include "compiler/emit/gen/solver_step.h"
#include "runtime/drive/static_newton.h"
#include "runtime/numerics/hermite.h"
#include "runtime/numerics/rk_core.h"

/* --- factorisations ------------------------------------------------------------ */

#ifdef WHIRL_LAPACK
/* LAPACK's band LU (Fortran interface; what LAPACKE_dgbtrf calls for
   column-major storage), the one LAPACK routine a solver calls. */
typedef void gen_dgbtrf_fn(const int *m, const int *n, const int *kl, const int *ku, double *ab,
                           const int *ldab, int *ipiv, int *info);
/* The libraries tried in turn when WHIRL_LAPACK_LIBRARY names none: the
   reference LAPACK's soname (Debian's alternatives, Fedora, Arch), then
   FlexiBLAS (Fedora's default), OpenBLAS and MKL, which carry LAPACK too. */
static const char *const gen_lapack_names[] = {"liblapack.so.3", "libflexiblas.so.3",
                                               "libopenblas.so.0", "libmkl_rt.so.2"};
static gen_dgbtrf_fn *gen_dgbtrf;
static pthread_once_t gen_lapack_once = PTHREAD_ONCE_INIT;
/* One dgbtrf at a time: a library loaded here is not seen by the
   interpreter's check (runtime/la_guard.h), and an OpenBLAS built
   single-threaded without locking gives threads that call it at once
   each other's buffers (wrong numbers, silently).  A sweep's points
   factorise once each, not in their time loops, so this costs them
   nothing that shows. */
static pthread_mutex_t gen_lapack_lock = PTHREAD_MUTEX_INITIALIZER;

/* dgbtrf_ from the library name (a soname or a path), or NULL with why
   (dlerror's text, kept: the next dlerror overwrites it). */
static void *gen_lapack_from(const char *name, char *why, size_t whysize)
{
    void *lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    void *f = lib ? dlsym(lib, "dgbtrf_") : NULL;
    if (!f) {
        const char *e = dlerror();
        snprintf(why, whysize, "%s", e ? e : "not found");
    }
    if (lib && !f) dlclose(lib);
    return f;
}

/* LAPACK is loaded at the first factorisation the solver did not bake, not
   when it starts: binding OpenBLAS (15 000 relocations) was 8.5 M of the
   10.1 M instructions a run of jeffcott_rub's solver took before its first
   step (docs/codegen.md), and a small model's run at its settings
   factorises nothing that is not baked (emit.c's write_baked).
   WHIRL_LAPACK_LIBRARY names the library (a soname or a path); otherwise
   gen_lapack_names are tried in turn.  Where none loads, say why once (for
   the first name); the caller's message follows. */
static void gen_load_lapack(void)
{
    const char *name = getenv("WHIRL_LAPACK_LIBRARY");
    char why[512] = "", other[512];
    void *f = NULL;
    int nnames = (int)(sizeof gen_lapack_names / sizeof *gen_lapack_names), own = name && *name;
    if (own)
        f = gen_lapack_from(name, why, sizeof why);
    else
        for (int i = 0; !f && i < nnames; i++)
            f = gen_lapack_from(gen_lapack_names[i], i ? other : why,
                                i ? sizeof other : sizeof why);
    if (!f) {
        fprintf(stderr,
                "solver: cannot load LAPACK's dgbtrf_ from %s%s: %s (WHIRL_LAPACK_LIBRARY names "
                "another library)\n",
                own ? name : gen_lapack_names[0], own ? "" : " or the other libraries tried", why);
        return;
    }
    memcpy(&gen_dgbtrf, &f, sizeof f); /* ISO C has no cast from void * to a function */
}
#endif

/* Band LU of a (GEN_LD × GEN_N) in place: a factorisation baked at emit time
   if a is a matrix it was made for, else LAPACK's dgbtrf (if built with it
   and it loads: else NMK_NO_LAPACK_LOADED), else −1. */
static int gen_factor(void *ctx, double *a, int *ipiv)
{
    (void)ctx;
    unsigned long long h = hash_fnv1a(HASH_FNV_OFFSET, a, (size_t)GEN_LD * GEN_N * sizeof *a);
    for (int i = 0; i < GEN_NBAKED; i++)
        if (gen_baked_lu[i].hash == h) {
            memcpy(a, gen_baked_lu[i].lu, (size_t)GEN_LD * GEN_N * sizeof *a);
            memcpy(ipiv, gen_baked_lu[i].ipiv, (size_t)GEN_N * sizeof *ipiv);
            return gen_baked_lu[i].info;
        }
#ifdef WHIRL_LAPACK
    pthread_once(&gen_lapack_once, gen_load_lapack);
    if (!gen_dgbtrf) return NMK_NO_LAPACK_LOADED;
    int n = GEN_N, k = GEN_K, ld = GEN_LD, info = 0;
    pthread_mutex_lock(&gen_lapack_lock);
    gen_dgbtrf(&n, &n, &k, &k, a, &ld, ipiv, &info);
    pthread_mutex_unlock(&gen_lapack_lock);
    return info;
#else
    return -1;
#endif
}

/* --- the system the Newmark core integrates -------------------------------------- */

/* speed_law_at_side with a constant law's arithmetic taken in line (its
   speed, no acceleration, θ = Ω t − Ω·0), the same operations: a call of
   speed_law_raw twice a rotor a step is most of a small model's speeds. */
static inline void gen_law_at(const speed_law *l, double t, int side, double *w, double *alpha,
                              double *theta)
{
    if (l->law == SPEED_LAW_RAMP || (l->law == SPEED_LAW_TABLE && l->ntable > 0)) {
        speed_law_at_side(l, t, side, w, alpha, theta);
        return;
    }
    double g0 = l->speed * 0.0, th = l->speed * t;
    *w = l->speed, *alpha = 0, *theta = th - g0;
}

/* The rotors' speeds at t, each independent one's law switched by line[r]
   when a trigger switched it (NULL: the model's laws; ir_speeds_switched). */
static void gen_law_side(const struct gen_data *d, const line_switch *line, double t, int side,
                         double *w, double *alpha, double *theta)
{
    for (int r = 0; r < GEN_NROT; r++)
        if (gen_speed_of[r] >= 0)
            continue;
        else if (GEN_NSW && line && line_switch_covers(&line[r], t, side))
            line_switch_at(&line[r], t, side, &w[r], &alpha[r], &theta[r]);
        else
            gen_law_at(&d->law[r], t, side, &w[r], &alpha[r], &theta[r]);
    for (int pass = 0; pass < GEN_NROT; pass++)
        for (int r = 0; r < GEN_NROT; r++) {
            int s = gen_speed_of[r];
            if (s < 0) continue;
            speed_law_follow(d->ratio[r], d->offset[r], t, w[s], alpha[s], theta[s], &w[r],
                             &alpha[r], &theta[r]);
        }
}

/* The speeds a run sees: its switched laws. */
static void gen_speeds_side(void *ctx, double t, int side, double *w, double *alpha, double *theta)
{
    const struct gen_data *d = ctx;
    gen_law_side(d, d->ev_line, t, side, w, alpha, theta);
}

/* The model's laws (before a run: its speeds, bounds, the static start). */
static void gen_speeds(void *ctx, double t, double *w, double *alpha, double *theta)
{
    gen_law_side(ctx, NULL, t, 1, w, alpha, theta);
}

/* The speeds the Newmark core sees: with the maneuver's profile s, ṡ, ∫s
   in slot GEN_NROT (the interpreter's ts_speeds_at). */
static void gen_core_speeds(void *ctx, double t, int side, double *w, double *alpha, double *theta)
{
    const struct gen_data *d = ctx;
    gen_speeds_side(ctx, t, side, w, alpha, theta);
    if (GEN_MAN && GEN_NSW && line_switch_covers(&d->ev_line[GEN_NROT], t, side))
        line_switch_at(&d->ev_line[GEN_NROT], t, side, &w[GEN_NROT], &alpha[GEN_NROT],
                       &theta[GEN_NROT]);
    else if (GEN_MAN)
        maneuver_profile(GEN_MAN_NP, gen_man_t, gen_man_s, t, side, &w[GEN_NROT], &alpha[GEN_NROT],
                         &theta[GEN_NROT]);
}

static double gen_next_break(void *ctx, double t)
{
    const struct gen_data *d = ctx;
    double next = 1e300;
    for (int r = 0; r < GEN_NROT; r++)
        if (gen_speed_of[r] < 0) {
            double b = speed_law_next_break(&d->law[r], t);
            next = fmin(next, GEN_NSW ? line_switch_break(&d->ev_line[r], b, t) : b);
        }
    if (!GEN_MAN) return next;
    double m = maneuver_break_after(GEN_MAN_NP, gen_man_t, t);
    return fmin(next, GEN_NSW ? line_switch_break(&d->ev_line[GEN_NROT], m, t) : m);
}

static void gen_external(void *ctx, double t, const double *w, const double *alpha,
                         const double *theta, double *f)
{
    const struct gen_data *d = ctx;
    excite_forces(GEN_N, GEN_HAS_LOAD ? d->load : NULL, d->ub, GEN_NUB, d->force, GEN_NFORCE, t, w,
                  alpha, theta, f);
    excite_frame(gen_frame, GEN_NFRAME, alpha, f);
    if (GEN_MAN)
        maneuver_add_loads(GEN_N, GEN_NROT, d->mfa, d->mfd, d->mfc, d->mfg, d->mgx, d->mgy, d->mgz,
                           gen_man_g0, gen_man_axis, gen_man_wnorm, w[GEN_NROT], alpha[GEN_NROT],
                           theta[GEN_NROT], w, f);
}

static void gen_coefs(void *ctx, const double *w, const double *alpha, const double *theta,
                      const double *wg, double *cd, double *ck)
{
    (void)ctx, (void)theta;
    maneuver_coefs(GEN_MAN_NK, w[GEN_NROT], alpha[GEN_NROT], wg, cd, ck);
}

/* The event timeline (runtime/numerics/timeline.h) over the run's values:
   on in a transient only (gen_start), as in the interpreter. */
static double gen_next_event(void *ctx, double t)
{
    const struct gen_data *d = ctx;
    return d->ev_on ? tl_next_step(d->ev_act, GEN_NEV, t) : 1e300;
}

static int gen_watch(void *ctx, double t, const double *out)
{
    struct gen_data *d = ctx;
    if (!d->ev_on) return 0;
    int fired = tl_watch(d->ev_act, GEN_NEV, d->ev_trig, GEN_NTRIG, GEN_OUT, out, t);
    if (!fired || !GEN_NSW) return fired;
    double w[GEN_NROT + 1], a[GEN_NROT + 1], th[GEN_NROT + 1]; /* where the lines start */
    gen_core_speeds(d, t, -1, w, a, th);
    for (int k = 0; (k = tl_switch_due(gen_ev_sw, GEN_NSW, d->ev_trig, d->ev_sw_started, k)) >= 0;
         k++) {
        int s = gen_ev_sw[k].slot; /* as runtime/events.c's ev_switch */
        d->ev_line[s] = line_switch_make(t, gen_ev_sw[k].dur, w[s], gen_ev_sw[k].value, th[s]);
        d->ev_sw_line[k] = d->ev_line[s];
    }
    return fired;
}

static int gen_events(void *ctx, double t, int side)
{
    struct gen_data *d = ctx;
    double *dst[GEN_NSLOT + 1];
    if (!d->ev_on) return 0;
    for (int k = 0; k < GEN_NSLOT; k++) dst[k] = (double *)((char *)d + gen_ev_off[k]);
    int changed = tl_apply(d->ev_act, GEN_NEV, GEN_NSLOT, d->ev_base, dst, gen_ev_linear, t, side);
    if (changed && GEN_EV_KLEN > 1) /* a bearing's stiffness: K rebuilt as the interpreter does */
        tl_stiffness(GEN_NSLOT, gen_ev_linear, d->ev_base, dst, gen_ev_kfirst, gen_ev_kidx,
                     gen_ev_kval, d->ev_K0, (size_t)GEN_LD * GEN_N, d->K);
    return changed;
}

/* Bearings with coefficient tables against speed (runtime/newmark.c's
   nm_vary): their matrices at the last two speed vectors asked for. */
typedef struct gen_vary_cache {
    bearing_stamp st[2][GEN_NVARY + 1];
    double w[2][GEN_NROT];
    int last;
} gen_vary_cache;

static const bearing_stamp *gen_vary_stamps(gen_vary_cache *v, const double *w)
{
    for (int k = 0; k < 2; k++)
        if (memcmp(v->w[k], w, sizeof v->w[k]) == 0) return v->st[k];
    int k = 1 - v->last;
    for (int i = 0; i < GEN_NVARY; i++) {
        double coef[BEARING_NCOEF];
        bearing_coefs_at(gen_vary_const[i], gen_vary_n[i], gen_vary_speed[i], gen_vary_value[i],
                         fabs(w[gen_vary_rotor[i]]), coef);
        bearing_stamp_make(&gen_vary_seat[i], coef, &v->st[k][i]);
    }
    memcpy(v->w[k], w, sizeof v->w[k]);
    v->last = k;
    return v->st[k];
}

static void gen_vary_add(void *ctx, const double *w, double *M, double *C, double *K)
{
    const bearing_stamp *st = gen_vary_stamps(ctx, w);
    for (int i = 0; i < GEN_NVARY; i++) bearing_stamp_add_band(&st[i], 1.0, GEN_K, GEN_LD, M, C, K);
}

static void gen_vary_force(void *ctx, const double *w, const double *wf, const double *q,
                           const double *v, const double *a, double *r)
{
    const bearing_stamp *now = gen_vary_stamps(ctx, w), *then = gen_vary_stamps(ctx, wf);
    for (int i = 0; i < GEN_NVARY; i++) bearing_stamp_change(&now[i], &then[i], q, v, a, r);
}

static double gen_vary_drift(void *ctx, const double *w, const double *wf, double c0, double c1,
                             const double *diag)
{
    const bearing_stamp *now = gen_vary_stamps(ctx, w), *then = gen_vary_stamps(ctx, wf);
    double rho = 0;
    for (int i = 0; i < GEN_NVARY; i++)
        rho = bearing_stamp_drift(&now[i], &then[i], c0, c1, diag, rho);
    return rho;
}

static void gen_vary_reset(gen_vary_cache *v)
{
    for (int k = 0; k < 2; k++)
        for (int r = 0; r < GEN_NROT; r++) v->w[k][r] = NAN;
    v->last = 0;
}

/* The system: one constant, so the compiler folds its sizes and calls the
   callbacks directly. */
static const nmk_sys gen_sys = {.n = GEN_N,
                                .k = GEN_K,
                                .ld = GEN_LD,
                                .ns = GEN_NS,
                                .nrot = GEN_NROT,
                                .nel = GEN_NEL,
                                .nout = GEN_OUT,
                                .S = gen_S,
                                .mass_singular = GEN_MASS_SINGULAR,
                                .speeds = gen_core_speeds,
                                .next_break = GEN_SPEED_BREAKS ? gen_next_break : NULL,
                                .external = gen_external,
                                .nonlinear = gen_nl_eval,
                                .factor = gen_factor,
                                .el_name = gen_el_name,
                                .el_line = gen_el_line,
                                .el_beyond = gen_el_beyond,
                                .el_diverges = gen_el_diverges,
                                .el_normal = gen_el_normal,
                                .el_penetration = gen_el_penetration,
                                .accel = GEN_ACCEL,
                                .nspin = GEN_NSPIN,
                                .spin_rotor = gen_spin_rotor,
                                .spin_dof = gen_spin_dof,
                                .spin_wgt = gen_spin_wgt,
                                .twist = GEN_HAS_TWIST ? gen_twist : NULL,
                                .nxd = GEN_MAN,
                                .nxk = GEN_MAN_NK,
                                .kst = GEN_KST,
                                .coefs = GEN_MAN ? gen_coefs : NULL,
                                .vary_add = GEN_NVARY ? gen_vary_add : NULL,
                                .vary_force = GEN_NVARY ? gen_vary_force : NULL,
                                .vary_drift = GEN_NVARY ? gen_vary_drift : NULL,

                                .dense = GEN_REDUCED, /* reduce.h: the dense step */
                                .next_event = GEN_NEV ? gen_next_event : NULL,
                                .events = GEN_NEV ? gen_events : NULL,
                                .watch = GEN_NTRIG ? gen_watch : NULL,
                                .band_rows = GEN_BAND_ROWS,
                                .band_solve = GEN_BAND_SOLVE,
                                .band_ku = GEN_BAND_KU};

#if defined(__GNUC__) && !defined(__clang__) /* once per run: compiled for less work */
#pragma GCC push_options
#pragma GCC optimize("O1")
#endif
/* Newton's length scale: the largest of the elements' length parameters
   (runtime/newmark.c's nm_length_scale, on the emitted values). */
static double gen_length_scale(const struct gen_data *d)
{
    double L = 0;
    for (int e = 0; e < GEN_NEL; e++)
        if (gen_el_length[e] >= 0) L = fmax(L, d->P[e][gen_el_length[e]]);
    return L;
}

/* The static deflection under the constant load (the interpreter's
   integ_static_start, with the baked factorisations): 0; 1 if K is
   singular there (q0 is zero); −1 out of memory.  Its band work space is
   on the heap: GEN_LD × GEN_N doubles outgrow a thread's stack. */
/* Under the maneuver, K and the constant load at t = 0 (the interpreter's
   maneuver_static, runtime/tsys.c): K0 + Σ ck K_j into Km, load + f_m into fm. */
static void gen_maneuver_static(const struct gen_data *d, const double *K0, double *Km, double *fm)
{
    double w[GEN_NROT + 1], al[GEN_NROT + 1], th[GEN_NROT + 1], ck[GEN_MAN_NK + 1], cd;
    size_t len = (size_t)GEN_LD * GEN_N;
    memcpy(Km, K0, len * sizeof *Km);
    if (GEN_HAS_LOAD)
        memcpy(fm, d->load, (size_t)GEN_N * sizeof *fm);
    else
        memset(fm, 0, (size_t)GEN_N * sizeof *fm);
    gen_core_speeds((void *)d, 0.0, 1, w, al, th);
    maneuver_coefs(GEN_MAN_NK, w[GEN_NROT], al[GEN_NROT], w, &cd, ck);
    for (int j = 0; j < GEN_MAN_NK; j++) {
        if (ck[j] == 0.0) continue;
        for (size_t i = 0; i < len; i++) Km[i] += ck[j] * d->MK[j][i];
    }
    maneuver_add_loads(GEN_N, GEN_NROT, d->mfa, d->mfd, d->mfc, d->mfg, d->mgx, d->mgy, d->mgz,
                       gen_man_g0, gen_man_axis, gen_man_wnorm, w[GEN_NROT], al[GEN_NROT],
                       th[GEN_NROT], w, fm);
}

/* The elements of the static start at q, v = 0, the speeds of t = 0,
   α = θ = 0 (runtime/statics_nl.c's sta_start). */
typedef struct gen_static_ctx {
    const struct gen_data *d;
    double w[GEN_NROT + 1], zero[GEN_N + GEN_NROT + 1], Jv[GEN_NS * GEN_NS + 1];
} gen_static_ctx;

static int gen_static_eval(void *ctx, const double *q, double *fS, double *Jq, int *bad)
{
    gen_static_ctx *c = ctx;
    int n = gen_nl_static((void *)c->d, 0.0, q, c->zero, NULL, c->w, c->zero, c->zero, fS, Jq,
                          c->Jv, NULL, NULL, bad);
    return n == NMK_NOT_FINITE ? -1 : 0;
}

/* Where K alone is singular under the load f: the equilibrium with the
   nonlinear elements (runtime/drive/static_newton.h, the interpreter's
   sta_start on the emitted values) from rest into q0.  0; 1 when there
   is none (q0 zero, why says why); −1 out of memory. */
static int gen_nonlinear_start(const struct gen_data *d, const double *K, const double *f,
                               double *q0, char *why, size_t whysize)
{
    snprintf(why, whysize, "%s", gen_start_why); /* a reduced model's reason, or none */
    int acts = 0;                                /* an element of a static problem */
    for (int e = 0; e < GEN_NEL; e++) acts |= gen_el_static[e];
    if (GEN_REDUCED || !acts) return 1;
    gen_static_ctx *c = calloc(1, sizeof *c);
    sn_work *w = sn_work_create(GEN_N, GEN_K, GEN_NS);
    double *kd = calloc((size_t)GEN_N + 1, sizeof *kd), wa[GEN_NROT + 1], wth[GEN_NROT + 1];
    int rc = -1;
    if (c && w && kd) {
        c->d = d;
        gen_speeds((void *)d, 0.0, c->w, wa, wth);
        double top = 0, h = 0;
        for (int i = 0; i < GEN_NKD; i++)
            kd[gen_kd[i].dof] += d->P[gen_kd[i].el][gen_kd[i].param] * gen_kd[i].w;
        for (int i = 0; i < GEN_N; i++) top = fmax(top, kd[i]);
        for (int e = 0; e < GEN_NEL; e++) {
            double v = gen_el_static[e] && gen_el_length[e] >= 0 ? d->P[e][gen_el_length[e]] : 0;
            if (v > 0 && (h == 0 || v < h)) h = v;
        }
        sn_problem p = {.n = GEN_N,
                        .k = GEN_K,
                        .ld = GEN_LD,
                        .ns = GEN_NS,
                        .K = K,
                        .f = f,
                        .hold = gen_hold,
                        .nhold = GEN_NHOLD,
                        .S = gen_S,
                        .lateral = gen_lateral,
                        .length = h,
                        .kscale = top,
                        .eval = gen_static_eval,
                        .eval_ctx = c,
                        .factor = gen_factor,
                        .dense_max = SN_DENSE_MAX};
        memset(q0, 0, (size_t)GEN_N * sizeof *q0);
        sn_info si;
        int code = sn_solve(&p, w, q0, 0, &si);
        if (code) {
            sn_start_reason(code, &si, GEN_N, si.bad >= 0 ? gen_el_name[si.bad] : NULL, why,
                            whysize);
            memset(q0, 0, (size_t)GEN_N * sizeof *q0);
        }
        rc = code ? 1 : 0;
    }
    free(c), free(kd);
    sn_work_free(w);
    return rc;
}

static int gen_static_start(const struct gen_data *d, double *q0, char *why, size_t whysize)
{
    why[0] = 0;
    memset(q0, 0, (size_t)GEN_N * sizeof *q0);
    int moments = excite_mean_moments(d->force, GEN_NFORCE, NULL);
    if (!GEN_HAS_LOAD && !GEN_MAN && !moments) return 0;
    double *work = malloc((size_t)GEN_LD * GEN_N * sizeof *work);
    double *K = malloc((size_t)GEN_LD * GEN_N * sizeof *K); /* with the tables at t = 0 */
    int *ipiv = malloc((size_t)GEN_N * sizeof *ipiv), rc = -1;
    double *Km = GEN_MAN ? malloc((size_t)GEN_LD * GEN_N * sizeof *Km) : NULL,
           *fm = GEN_MAN ? malloc((size_t)GEN_N * sizeof *fm) : NULL;
    double *f0 = malloc((size_t)GEN_N * sizeof *f0); /* the load plus the couplings' means */
    if (work && ipiv && K && f0 && (!GEN_MAN || (Km && fm))) {
        memcpy(K, d->K, (size_t)GEN_LD * GEN_N * sizeof *K);
        if (GEN_NVARY) {             /* runtime/tsys.c's ts_static_stiffness */
            static gen_vary_cache v; /* before any run: one thread */
            double w[GEN_NROT + 1], wa[GEN_NROT + 1], wth[GEN_NROT + 1];
            gen_vary_reset(&v);
            gen_speeds((void *)d, 0.0, w, wa, wth);
            gen_vary_add(&v, w, NULL, NULL, K);
        }
        if (GEN_MAN) gen_maneuver_static(d, K, Km, fm);
        if (GEN_MAN)
            memcpy(f0, fm, (size_t)GEN_N * sizeof *f0);
        else if (GEN_HAS_LOAD)
            memcpy(f0, d->load, (size_t)GEN_N * sizeof *f0);
        else
            memset(f0, 0, (size_t)GEN_N * sizeof *f0);
        excite_mean_moments(d->force, GEN_NFORCE, f0);
        rc = band_ops_static(GEN_N, GEN_K, GEN_LD, GEN_MAN ? Km : K, f0, gen_hold, GEN_NHOLD,
                             gen_factor, NULL, work, ipiv, q0) != 0;
        if (rc) /* only the nonlinear elements may hold the rotor */
            rc = gen_nonlinear_start(d, GEN_MAN ? Km : K, f0, q0, why, whysize);
    }
    free(f0);
    free(work);
    free(K);
    free(ipiv);
    free(Km);
    free(fm);
    if (rc) memset(q0, 0, (size_t)GEN_N * sizeof *q0);
    return rc;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

/* --- the integration, as the drivers see it ---------------------------------------- */

typedef struct gen_run {
    struct gen_data d; /* the model's values with what was set */
    const gen_analysis *g;
    const double *Gp[GEN_NROT];
    const double *XD[1], *XK[GEN_MAN_NK + 1]; /* the maneuver's matrices, as the core sees them */
    /* the polar inertia's Ω̇ K_st per rotor, from G (band_ops_accel_stiffness) */
    double Kst[GEN_KST ? GEN_NROT : 1][GEN_KST ? GEN_LD * GEN_N : 1];
    const double *Kstp[GEN_NROT];
    double kst_rate[GEN_NROT];
    nmk_state s;
    rkc_state rk;
    int method; /* 0: Newmark; else 1 + rkc_method */
    int started;
    double qs[GEN_N], vs[GEN_N], as[GEN_N], w[GEN_NROT], wa[GEN_NROT], wth[GEN_NROT];
    double qf[GEN_NFULL], vf[GEN_NFULL], af[GEN_NFULL]; /* a reduced model's q = T p */
    double q0[GEN_N], v0[GEN_N], a0[GEN_N], t_prev;     /* the last step's start */
    int has_prev;
    const double *a_sample; /* the acceleration of the last sample */
    double fS[GEN_NS + 1], out[(GEN_NEL + 1) * GEN_OUT];
    double el_length[GEN_NEL + 1]; /* each element's clearance, for the divergence check */
    gen_vary_cache vary;
    rwarn_list *warnings; /* a transient's: where its start says it began at zero */
} gen_run;

/* Does the run integrate with Runge-Kutta?  A constant where the model's
   analyses use one integrator (GEN_NEWMARK, GEN_RK), so that the other's
   code is not compiled into the solver (a macro: folded at any -O). */
#define gen_is_rk(r) (GEN_RK && (!GEN_NEWMARK || (r)->method))

#if defined(__GNUC__) && !defined(__clang__) /* once per run: compiled for less work */
#pragma GCC push_options
#pragma GCC optimize("O1")
#endif
/* Which integrator an analysis names (dv_analysis.solver). */
static int gen_method(const char *solver)
{
    return !strcmp(solver, "rk4") ? 1 + RKC_RK4 : !strcmp(solver, "dp54") ? 1 + RKC_DP54 : 0;
}

/* A rotor's largest speed (compiler/ir/ir.c's ir_rotor_peak_speed). */
static double gen_peak_speed(const struct gen_data *d, int r, int depth)
{
    int s = gen_speed_of[r];
    if (s >= 0 && s != r && depth < GEN_NROT)
        return fabs(d->ratio[r]) * gen_peak_speed(d, s, depth + 1) + fabs(d->offset[r]);
    return speed_law_peak(&d->law[r]);
}

/* The Runge-Kutta integration from q0 (runtime/rk.c's rk_init). */
static int gen_rk_start(gen_run *r, const nmk_mats *mats, double h, const double *q0, char *err,
                        size_t errsize)
{
    double kc[GEN_N + 1], vscale = 1.0;
    memset(kc, 0, sizeof kc);
    gen_contact_diagonal(&r->d, kc);
    for (int i = 0; i < GEN_NROT; i++) vscale = fmax(vscale, gen_peak_speed(&r->d, i, 0));
    const dv_analysis *a = &r->g->a; /* runtime/integ.c's integ_from_analysis */
    double rtol = a->rtol > 0 ? a->rtol : 1e-6, atol = a->atol > 0 ? a->atol : 1e-9;
    int rc = rkc_init(&gen_sys, mats, &r->rk, (rkc_method)(r->method - 1), h, rtol, atol, vscale,
                      kc, q0, NULL, 0.0, err, errsize);
    r->started = rc == 0;
    return rc;
}

static int gen_start(void *ctx, double h, char *err, size_t errsize)
{
    gen_run *r = ctx;
    for (int i = 0; i < GEN_NROT; i++) r->Gp[i] = r->d.G[i];
    r->d.ev_on = (GEN_NEV > 0 || GEN_NSW > 0) && r->g->a.kind == DV_TRANSIENT;
    memset(r->d.ev_sw_started, 0, sizeof r->d.ev_sw_started); /* no law switched yet */
    memset(r->d.ev_line, 0, sizeof r->d.ev_line);
    for (int k = 0; k < GEN_NSLOT; k++)
        r->d.ev_base[k] = *(const double *)((const char *)&r->d + gen_ev_off[k]);
    if (GEN_EV_KLEN > 1) memcpy(r->d.ev_K0, r->d.K, sizeof r->d.ev_K0);
    memcpy(r->d.ev_act, gen_ev_act, sizeof r->d.ev_act); /* a trigger sets its actions' time */
    memcpy(r->d.ev_trig, gen_ev_trig, sizeof r->d.ev_trig);
    for (int i = 0; GEN_KST && i < GEN_NROT; i++) {
        if (GEN_KST_BAKED) { /* a reduced model's T^T K_st T (emit.c's write_reduced_kst) */
            memcpy(r->Kst[i], gen_kst_baked[i], sizeof r->Kst[i]);
            r->kst_rate[i] = gen_kst_rate_baked[i];
        } else {
            r->kst_rate[i] = band_ops_accel_stiffness(GEN_N, GEN_K, GEN_LD, r->d.G[i], gen_plane,
                                                      r->d.M, r->Kst[i]);
        }
        r->Kstp[i] = r->Kst[i];
    }
    for (int e = 0; e < GEN_NEL; e++)
        r->el_length[e] = gen_el_length[e] >= 0 ? r->d.P[e][gen_el_length[e]] : 0.0;
    r->XD[0] = r->d.MD;
    for (int j = 0; j < GEN_MAN_NK; j++) r->XK[j] = r->d.MK[j];
    gen_vary_reset(&r->vary);
    nmk_mats mats = {.M = r->d.M,
                     .C = r->d.C,
                     .K = r->d.K,
                     .G = r->Gp,
                     .ctx = &r->d,
                     .el_length = r->el_length,
                     .XD = r->XD,
                     .XK = r->XK,
                     .xd_rate = &gen_man_rate_d,
                     .xk_rate = gen_man_rate_k,
                     .Kst = r->Kstp,
                     .kst_rate = r->kst_rate,
                     .vary_ctx = &r->vary};
    double q0[GEN_N + 1];
    char why[320];
    int singular = gen_static_start(&r->d, q0, why, sizeof why);
    if (singular < 0)
        return snprintf(err, errsize, "out of memory for the static deflection of %d DOFs", GEN_N),
               -1;
    if (singular && r->warnings && why[0])
        rwarn_add(r->warnings, "start-at-zero", RWARN_START_AT_ZERO_WHY, why);
    else if (singular && r->warnings)
        rwarn_add(r->warnings, "start-at-zero", "%s", RWARN_START_AT_ZERO);
    r->method = gen_method(r->g->a.solver);
    r->has_prev = 0;
    if (gen_is_rk(r)) return gen_rk_start(r, &mats, h, q0, err, errsize);
    nm_opts o = nmk_defaults(h);
    o.beta = r->g->a.beta, o.gamma = r->g->a.gamma;
    int rc =
        nmk_init(&gen_sys, &mats, &r->s, &o, q0, NULL, 0.0, gen_length_scale(&r->d), err, errsize);
    r->started = rc == 0;
    return rc;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

static int gen_step(void *ctx, double t_limit, char *err, size_t errsize)
{
    gen_run *r = ctx;
    if (gen_is_rk(r)) { /* runtime/integ.c's integ_step */
        if (r->method != 1 + RKC_DP54) {
            memcpy(r->q0, r->rk.x, sizeof r->q0);
            memcpy(r->v0, r->rk.x + GEN_N, sizeof r->v0);
            r->t_prev = r->rk.t, r->has_prev = 1;
        }
        double hmax = r->method == 1 + RKC_DP54 && t_limit > r->rk.t ? t_limit - r->rk.t : 0;
        return rkc_step(&gen_sys, &r->rk, hmax, err, errsize);
    }
    memcpy(r->q0, r->s.q, sizeof r->q0); /* for samples inside the step (integ_sample) */
    memcpy(r->v0, r->s.v, sizeof r->v0);
    memcpy(r->a0, r->s.a, sizeof r->a0);
    r->t_prev = r->s.t, r->has_prev = 1;
#if GEN_STEP_LINKED /* a large model: the core's step, on this system */
    return gen_step_any(&gen_sys, &r->s, err, errsize);
#else /* with a small model's band loops written out (GEN_BAND_ROWS) */
    return nmk_step(&gen_sys, &r->s, err, errsize);
#endif
}

static double gen_time(void *ctx)
{
    const gen_run *r = ctx;
    return gen_is_rk(r) ? r->rk.t : r->s.t;
}

/* The state at t, with the element outputs (integ_sample): the current
   one, or inside the last step by Hermite interpolation. */
/* A Runge-Kutta sample (runtime/integ.c's integ_sample): inside the last
   fixed step by Hermite interpolation, DP5(4)'s dense output, or the
   state; no acceleration. */
static void gen_rk_sample(gen_run *r, double t)
{
    const rkc_state *k = &r->rk;
    r->a_sample = NULL;
    if (r->method != 1 + RKC_DP54 && r->has_prev && hermite_inside(t, r->t_prev, k->t)) {
        hermite_state(GEN_N, k->t - r->t_prev, t - r->t_prev, r->q0, r->v0, k->x, k->x + GEN_N,
                      r->qs, r->vs);
    } else if (r->method == 1 + RKC_DP54 && k->h_last > 0 && t < k->t) {
        rkc_dense(k, t, k->xs); /* scratch of 2n */
        memcpy(r->qs, k->xs, sizeof r->qs);
        memcpy(r->vs, k->xs + GEN_N, sizeof r->vs);
    } else {
        memcpy(r->qs, k->x, sizeof r->qs);
        memcpy(r->vs, k->x + GEN_N, sizeof r->vs);
    }
}

static void gen_sample(void *ctx, double t)
{
    gen_run *r = ctx;
    r->a_sample = r->s.a;
    if (gen_is_rk(r)) {
        gen_rk_sample(r, t);
    } else if (r->has_prev && hermite_inside(t, r->t_prev, r->s.t)) {
        double h = r->s.t - r->t_prev;
        hermite_state(GEN_N, h, t - r->t_prev, r->q0, r->v0, r->s.q, r->s.v, r->qs, r->vs);
        hermite_linear(GEN_N, h, t - r->t_prev, r->a0, r->s.a, r->as);
        r->a_sample = r->as;
    } else {
        memcpy(r->qs, r->s.q, sizeof r->qs);
        memcpy(r->vs, r->s.v, sizeof r->vs);
    }
    gen_speeds_side(&r->d, t, 1, r->w, r->wa, r->wth); /* the sample's speeds, for probes */
    if (GEN_REDUCED) { /* the physical motion at the probes' DOFs (reduce.h, rd_recover_rows) */
        const double *p[3] = {r->qs, r->vs, r->a_sample};
        double *x[3] = {r->qf, r->vf, r->af};
        for (int c = 0; c < (r->a_sample ? 3 : 2); c++)
            for (int k = 0; k < GEN_NREC; k++) {
                const double *t = &gen_rec_T[(size_t)k * GEN_N];
                double s = 0;
                for (int j = 0; j < GEN_N; j++) s += t[j] * p[c][j];
                x[c][gen_rec_row[k]] = s;
            }
    }
    if (GEN_NEL > 0) {
        gen_nl_eval(&r->d, t, r->qs, r->vs, r->a_sample, r->w, r->wa, r->wth, r->fS, NULL, NULL,
                    NULL, r->out, NULL);
    }
}

static void gen_probe(void *ctx, int p, double *vals)
{
    gen_run *r = ctx;
    if (GEN_REDUCED)
        r->g->probe(&r->d, p, r->qf, r->vf, r->a_sample ? r->af : NULL, r->w, r->out, vals);
    else
        r->g->probe(&r->d, p, r->qs, r->vs, r->a_sample, r->w, r->out, vals); /* the sample's */
}

#if defined(__GNUC__) && !defined(__clang__) /* once per run: compiled for less work */
#pragma GCC push_options
#pragma GCC optimize("O1")
#endif
static void gen_stats(void *ctx, dv_stats *out)
{
    const gen_run *r = ctx;
    const nm_stats *s = &r->s.stats;
    dv_stats d = gen_reduction; /* its reduction block (empty for the full model) */
    if (gen_is_rk(r)) {         /* runtime/integ.c's integ_stats */
        d.steps = r->rk.stats.steps;
        d.rejected = r->rk.stats.rejected;
        d.factorisations = 1;
        d.triggers = r->rk.stats.triggers;
        d.trigger_t = r->rk.stats.trigger_t;
    } else {
        d.steps = s->steps;
        d.rejected = s->cut_steps; /* taken again as sub-steps */
        d.newton_iterations = s->newton_iterations;
        d.factorisations = s->factorisations;
        d.max_iterations = s->max_iterations;
        d.events = s->events;
        d.split_steps = s->split_steps;
        d.triggers = s->triggers;
        d.trigger_t = s->trigger_t;
    }
    for (int k = 0; k < GEN_NSW && d.nswitched < DV_MAX_SWITCHED; k++) /* the switched laws */
        if (r->d.ev_sw_started[k])
            d.switched[d.nswitched++] = (dv_law){.slot = gen_ev_sw[k].slot,
                                                 .when = 1,
                                                 .t = r->d.ev_sw_line[k].t0,
                                                 .over = r->d.ev_sw_line[k].dur,
                                                 .from = r->d.ev_sw_line[k].v0,
                                                 .to = r->d.ev_sw_line[k].v1};
    *out = d;
}

static double gen_speed(void *ctx, int rotor)
{
    gen_run *r = ctx;
    double w[GEN_NROT], al[GEN_NROT], th[GEN_NROT]; /* as the integration runs */
    gen_speeds(&r->d, 0.0, w, al, th);
    return w[rotor];
}

static double gen_speed_at(void *ctx, int rotor, double t)
{
    gen_run *r = ctx;
    double w[GEN_NROT], al[GEN_NROT], th[GEN_NROT];
    gen_speeds(&r->d, t, w, al, th);
    return w[rotor];
}

static const char *gen_unsteady(void *ctx)
{
    gen_run *r = ctx;
    for (int i = 0; i < GEN_NROT; i++)
        if (gen_speed_of[i] < 0 && r->d.law[i].law != SPEED_LAW_CONSTANT) return gen_rotor_name[i];
    return NULL;
}

static void gen_finish(void *ctx)
{
    gen_run *r = ctx;
    if (r->started && gen_is_rk(r)) rkc_free(&r->rk);
    if (r->started && !gen_is_rk(r)) nmk_free(&r->s);
    r->started = 0;
}

static dv_sim gen_sim(gen_run *r)
{
    return (dv_sim){.ctx = r,
                    .start = gen_start,
                    .step = gen_step,
                    .time = gen_time,
                    .sample = gen_sample,
                    .probe = gen_probe,
                    .stats = gen_stats,
                    .speed = gen_speed,
                    .speed_at = gen_speed_at,
                    .unsteady = gen_unsteady,
                    .finish = gen_finish};
}

/* --- the runtime's view of the model (solver_main.h) --------------------------------- */

static void gen_run_init(void *run, const gen_analysis *g, rwarn_list *warnings)
{
    gen_run *r = run;
    r->g = g;
    r->warnings = warnings;
}

static dv_sim gen_run_sim(void *run)
{
    return gen_sim(run);
}

static int gen_check(const void *d, char *err, size_t size)
{
    return gen_validate(d, err, size);
}

static void gen_elements_out(FILE *f, const void *d)
{
    gen_write_elements(f, d);
}

static int gen_start_of(const void *d, double *q0)
{
    char why[320];
    return gen_static_start(d, q0, why, sizeof why);
}

/* --- MPI ----------------------------------------------------------------------------- */

#ifdef WHIRL_MPI
static int gen_mpi_send(void *ctx, int to, int tag, const void *buf, size_t n)
{
    (void)ctx;
    return MPI_Send((void *)buf, (int)n, MPI_BYTE, to, tag % 32768, MPI_COMM_WORLD) == MPI_SUCCESS
               ? 0
               : -1;
}

static int gen_mpi_recv(void *ctx, int from, int tag, void *buf, size_t n)
{
    (void)ctx;
    return MPI_Recv(buf, (int)n, MPI_BYTE, from, tag % 32768, MPI_COMM_WORLD, MPI_STATUS_IGNORE) ==
                   MPI_SUCCESS
               ? 0
               : -1;
}

static int gen_mpi_share(void *ctx, int *value)
{
    (void)ctx;
    return MPI_Bcast(value, 1, MPI_INT, 0, MPI_COMM_WORLD) == MPI_SUCCESS ? 0 : -1;
}

static const dv_ranks gen_mpi = {
    .send = gen_mpi_send, .recv = gen_mpi_recv, .share = gen_mpi_share};
#endif

/* --- the band matrices ---------------------------------------------------------------- */

/* The assembler includes the band matrices from GEN_BANDS_FILE, an absolute
   path; where the file is not there (the .c copied or moved without it,
   or the .bands deleted), the assembler's own message names neither what
   the file is nor what to do.  So the preprocessor looks first (gcc ≥ 5,
   clang: __has_include) and says both. */
#if GEN_BANDS && defined(__has_include)
#if !__has_include(GEN_BANDS_FILE)
#pragma message("the band matrices of this solver: " GEN_BANDS_FILE)
#error "this solver's .bands file is not at the path above: put it back there, or run whirl build"
#endif
#endif

#if GEN_BANDS
/* The model's values with its band matrices and load from the bytes the
   assembler included (emit_model.c's write_bands): 0, or 1 with a message
   if they are not the ones whirl build wrote for this solver. */
static int gen_load_bands(struct gen_data *d, const char *program)
{
    double one = 1.0;
    size_t n = (size_t)(gen_bands_end - gen_bands), want = (GEN_NBANDS + 1) * sizeof(double);
    const char *why = n != want ? "its size is not this solver's"
                      : memcmp(gen_bands, &one, sizeof one)
                          ? "it was written for another byte order"
                      : hash_fnv1a(HASH_FNV_OFFSET, gen_bands, n) != gen_bands_hash
                          ? "its contents are not this solver's"
                          : NULL;
    if (why) {
        fprintf(stderr,
                "%s: the band matrices compiled in from %s do not belong to this solver (%s): "
                "build it again with whirl build\n",
                program, GEN_BANDS_FILE, why);
        return 1;
    }
    memcpy(d, &gen_base, sizeof *d);
    memcpy(d->M, gen_bands + sizeof one, (size_t)GEN_NBANDS * sizeof(double)); /* M … load */
    return 0;
}
#endif

/* --- main ------------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    gen_desc m = {.version = WHIRL_VERSION,
                  .model_path = GEN_MODEL_PATH,
                  .model_hash = GEN_MODEL_HASH,
                  .build_sets = GEN_BUILD_SETS,
                  .n = GEN_N,
                  .k = GEN_K,
                  .ld = GEN_LD,
                  .nrot = GEN_NROT,
                  .nel = GEN_NEL,
                  .nub = GEN_NUB,
                  .nforce = GEN_NFORCE,
                  .has_load = GEN_HAS_LOAD,
                  .nparams = GEN_NPARAMS,
                  .nanalyses = GEN_NANALYSES,
                  .max_sweep_points = GEN_MAX_SWEEP_POINTS,
#ifdef WHIRL_LAPACK
                  .lapack = 1,
#endif
                  .params = gen_params,
                  .maps = gen_maps,
                  .analyses = gen_analyses,
                  .el_kind = gen_el_kind,
                  .base = &gen_base,
                  .data_size = sizeof(struct gen_data),
                  .run_size = sizeof(gen_run),
                  .workspace = nmk_workspace_bytes(&gen_sys),
                  .off_M = offsetof(struct gen_data, M),
                  .off_C = offsetof(struct gen_data, C),
                  .off_K = offsetof(struct gen_data, K),
                  .off_G = offsetof(struct gen_data, G),
                  .off_load = offsetof(struct gen_data, load),
                  .off_ub = offsetof(struct gen_data, ub),
                  .off_law = offsetof(struct gen_data, law),
                  .off_P = offsetof(struct gen_data, P),
                  .p_stride = (int)(sizeof gen_base.P[0] / sizeof gen_base.P[0][0]),
                  .validate = gen_check,
                  .write_elements = gen_elements_out,
                  .static_start = gen_start_of,
                  .speeds = gen_speeds,
                  .run_init = gen_run_init,
                  .sim = gen_run_sim,
                  .finish = gen_finish,
                  .nranks = 1};
#if GEN_BANDS
    static struct gen_data base; /* gen_base with its band matrices */
    if (gen_load_bands(&base, argc > 0 && argv[0] ? argv[0] : "solver")) return 1;
    m.base = &base;
#endif
#ifdef WHIRL_MPI
    int provided;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &m.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m.nranks);
    m.ranks = &gen_mpi;
#endif
    int rc = gen_main(&m, argc, argv);
#ifdef WHIRL_MPI
    MPI_Finalize();
#endif
    return rc;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif
