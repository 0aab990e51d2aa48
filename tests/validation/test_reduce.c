/*
 * test_reduce.c — model reduction for time integration (runtime/reduce.h).
 *
 * The rotor: a steel shaft of 800 mm, Ø 40 mm, ten elements, on two
 * bearings (2e6 N/m, 1000 N·s/m), a disk at mid-span with an unbalance of
 * 10 g × 50 mm and a second disk at 640 mm, at 3000 rpm: 44 DOFs, the
 * unbalance's two DOFs the boundary; first critical 52.4 Hz, just above
 * the speed.  Newmark (β = 1/4), h = 50 µs.
 *
 * 1. All modes kept (nb + nm = n, T square and regular): the reduced
 *    transient is the full one in other coordinates, so q = T p equals the
 *    full run to round-off, for Craig–Bampton and the pseudo-modal basis.
 * 2. Convergence: after 1 s the start transient has decayed (the full
 *    run's last revolution is one harmonic at 1X to 2e-3, and the harmonic
 *    solve through a square basis equals the full one to 1e-10) the reduced run's error
 *    over the last revolution, ‖q_r − q‖/‖q‖ summed over DOFs and samples
 *    (for a harmonic motion exactly the complex amplitudes' relative error),
 *    falls as modes are added, and stays within the stated estimate
 *    rd_harmonic_error (the steady error of the reduced harmonic solve)
 *    plus the start transient's remains and Newmark's discretisation.
 * 3. A rub at the mid-span disk (clearance 20 µm, 1e6 N/m, μ 0.1): the
 *    steady orbit is in contact (peak-to-peak above twice the clearance)
 *    and held inside the rub-free one; the reduced steady peak-to-peak at
 *    the disk (6 modes, 8 DOFs) within 1 % of the full model's.
 * 4. The reduced model's dense Newmark step equals the band step it
 *    replaced (the same equations, the sums in another order) to 1e-9 of
 *    the orbit after 20 000 steps of that rub.
 * 5. A sweep point reuses the declared model's basis only when its K and
 *    M are the declared ones (another speed: yes; another bearing: no).
 * 6. The basis' eigen-solves, done plane by plane when K and M leave the
 *    bending planes apart: the kept modes' frequencies and the first left
 *    out equal LAPACK's dsygvx on the whole interior (Craig–Bampton) or
 *    the whole model (modes), dense, solved here, to 1e-9 relative; each
 *    fixed-interface mode solves K_ii φ = ω² M_ii φ to 1e-9 and is M_ii-
 *    orthonormal; the same with a cross-coupled bearing (kxy = kyx, in the
 *    symmetric part), which couples the planes and takes the whole solve;
 *    both again by the fallback taken where MRRR fails (WHIRL_EIGEN=dsygvx).
 * 7. The dense step's product y = H x (newmark_dense.h) on its AVX path
 *    and its SSE2 path equals, bit for bit, the plain sum in the columns'
 *    order written out here, for the row counts its blocks split into
 *    (16, 8 and 4 rows, padding rows) and signs, magnitudes and zeros
 *    mixed: the claim that lets both back ends and every machine agree.
 */
#include "tests/support/testlib.h"

#include "runtime/band.h"
#include "runtime/newmark.h"
#include "runtime/reduce.h"

#include <lapacke.h>

#include <stdlib.h>
#include <string.h>

static const char *rotor =
    "material steel { density 7850 kg/m^3; E 210 GPa; poisson 0.3; }\n"
    "rotor R {\n  speed 3000 rpm;\n  shaft steel { section 800 mm od 40 mm elements 10; }\n"
    "  disk D at 400 mm { od 200 mm; width 30 mm; material steel; unbalance 10 g * 50 mm at 0 "
    "deg; }\n"
    "  disk E at 640 mm { od 150 mm; width 20 mm; material steel; }\n}\n"
    "bearing B1 at R:0 mm { k 2e6 N/m; c 1000 N*s/m; }\n"
    "bearing B2 at R:800 mm { k 2e6 N/m; c 1000 N*s/m; }\n";

static const char *rub = "rub RB at R.D { clearance 20 um; stiffness 1e6 N/m; friction 0.1; }\n";

enum { STEPS = 20000, REV = 400 }; /* 1 s at 50 µs; 400 steps a revolution */
static const double H = 5e-5;

/* Run sys for STEPS steps; the last revolution's q (n × REV) into hist. */
static void run(const ts_system *sys, double *hist)
{
    nm_opts o = nm_defaults(H);
    nm_state nm;
    char err[256];
    double *q0 = calloc((size_t)sys->n, sizeof *q0);
    memcpy(q0, sys->q_static, (size_t)sys->n * sizeof *q0);
    if (nm_init(&nm, sys, &o, q0, NULL, 0.0, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    for (int i = 0; i < STEPS; i++) {
        if (nm_step(&nm, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            exit(2);
        }
        if (i >= STEPS - REV)
            memcpy(&hist[(size_t)(i - STEPS + REV) * sys->n], nm.q, (size_t)sys->n * sizeof *hist);
    }
    nm_free(&nm);
    free(q0);
}

/* The reduced run's recovered history against the full one. */
static double rel_error(const rd_basis *b, const double *hr, const double *hf)
{
    double e = 0, m = 0, *q = malloc((size_t)b->n * sizeof *q);
    for (int s = 0; s < REV; s++) {
        rd_recover(b, &hr[(size_t)s * b->nr], q);
        for (int i = 0; i < b->n; i++) {
            double d = q[i] - hf[(size_t)s * b->n + i];
            e += d * d, m += hf[(size_t)s * b->n + i] * hf[(size_t)s * b->n + i];
        }
    }
    free(q);
    return sqrt(e / m);
}

static void build(const char *text, ir_model **ir, ts_system *sys)
{
    char err[256];
    *ir = test_compile(text);
    if (ts_build(*ir, sys, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
}

static void reduce(const ts_system *full, int method, int m, ts_system *red, rd_basis *b)
{
    char err[256];
    if (rd_build(full, method, m, red, b, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
}

/* The full run's last revolution against Re(X e^{iΩt}) from the harmonic
   solve: rd_harmonic_error with T = I is 0, so use a basis of all modes'
   and compare the transient to the reduced harmonic solve's recovery. */
static void all_modes(void)
{
    ir_model *ir;
    ts_system full;
    build(rotor, &ir, &full);
    int n = full.n;
    double *hf = malloc((size_t)n * REV * sizeof *hf), *hr = malloc((size_t)n * REV * sizeof *hr);
    run(&full, hf);
    for (int method = IR_REDUCE_MODES; method <= IR_REDUCE_CB; method++) {
        ts_system red;
        rd_basis b;
        reduce(&full, method, 1000, &red, &b);
        CHECK(b.nb == 2 && b.nr == n);
        run(&red, hr);
        double e = rel_error(&b, hr, hf);
        printf("%s, all %d modes: transient error %.3g\n",
               method == IR_REDUCE_CB ? "craig_bampton" : "modes", b.nm, e);
        CHECK(e < 1e-10);
        ts_free(&red), rd_free(&b);
    }
    free(hf), free(hr);
    ts_free(&full), ir_free(ir);
}

/* The steady amplitudes of the last revolution, fitted: X_i from the
   samples' Fourier coefficient at one cycle per revolution. */
static double harmonic_fit_error(const ts_system *full, const double *hf)
{
    /* the full harmonic solve through a square basis (T = [Ψ X] regular) */
    ts_system red;
    rd_basis b;
    reduce(full, IR_REDUCE_CB, 1000, &red, &b);
    double w[1] = {3000 * M_PI / 30};
    CHECK(rd_harmonic_error(full, &red, &b, w) < 1e-10); /* the same solve in other coordinates */
    ts_free(&red), rd_free(&b);
    /* the transient's last revolution is harmonic at Ω: its one-per-rev
       Fourier part leaves a residual of the start transient only */
    int n = full->n;
    double e = 0, m = 0;
    for (int i = 0; i < n; i++) {
        double c = 0, s = 0;
        for (int k = 0; k < REV; k++) {
            double ph = 2 * M_PI * (k + 1) / REV; /* the samples at t = (STEPS − REV + k + 1) h */
            c += hf[(size_t)k * n + i] * cos(ph), s += hf[(size_t)k * n + i] * sin(ph);
        }
        c *= 2.0 / REV, s *= 2.0 / REV;
        for (int k = 0; k < REV; k++) {
            double ph = 2 * M_PI * (k + 1) / REV, x = hf[(size_t)k * n + i];
            double d = x - (c * cos(ph) + s * sin(ph));
            e += d * d, m += x * x;
        }
    }
    return sqrt(e / m);
}

static void convergence(void)
{
    ir_model *ir;
    ts_system full;
    build(rotor, &ir, &full);
    int n = full.n;
    double *hf = malloc((size_t)n * REV * sizeof *hf), *hr = malloc((size_t)n * REV * sizeof *hr);
    run(&full, hf);
    double fit = harmonic_fit_error(&full, hf);
    printf("full run's last revolution: %.3g from one harmonic at 1X\n", fit);
    CHECK(fit < 2e-3);
    double w[1] = {3000 * M_PI / 30};
    static const int modes[] = {1, 2, 4, 8};
    for (int method = IR_REDUCE_MODES; method <= IR_REDUCE_CB; method++) {
        double last = INFINITY, last_est = INFINITY;
        for (int k = 0; k < 4; k++) {
            ts_system red;
            rd_basis b;
            reduce(&full, method, modes[k], &red, &b);
            double est = rd_harmonic_error(&full, &red, &b, w);
            run(&red, hr);
            double e = rel_error(&b, hr, hf);
            printf("%-13s %d modes (kept up to %7.1f Hz, next %7.1f Hz): transient error %.3e, "
                   "estimate %.3e\n",
                   method == IR_REDUCE_CB ? "craig_bampton" : "modes", modes[k],
                   b.w_modes[b.nm - 1] / (2 * M_PI), b.w_next / (2 * M_PI), e, est);
            CHECK(e < last && est < last_est);      /* adding modes helps */
            CHECK(e <= 1.1 * est + 2 * fit + 1e-6); /* within the stated estimate */
            CHECK(e >= 0.5 * est - 2 * fit - 1e-6); /* and the estimate is not idle */
            last = e, last_est = est;
            ts_free(&red), rd_free(&b);
        }
    }
    free(hf), free(hr);
    ts_free(&full), ir_free(ir);
}

/* Peak-to-peak of x at DOF d over the last revolution. */
static double pp(const double *hist, int n, int d)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < REV; k++)
        lo = fmin(lo, hist[(size_t)k * n + d]), hi = fmax(hi, hist[(size_t)k * n + d]);
    return hi - lo;
}

/* The reduced model's dense step (newmark_core.h, nmk_dense_predictor:
   y = [A⁻¹ | A⁻¹M | A⁻¹D] [f | c0 q̃ | c1 q̃ − ṽ]) against the band step it
   replaced (b = f + M c0 q̃ + D (c1 q̃ − ṽ), then a band solve): the same
   equations in another order of the sums, so the last revolution (after
   20 000 steps in contact) agrees to 1e-9 of the orbit, far below the
   reduction's error (1e-3) and above the rounding seen (≈ 1e-12). */
static void same_step(ts_system *red, const double *hr)
{
    double *hb = malloc((size_t)red->n * REV * sizeof *hb), d = 0, m = 0;
    red->dense = 0;
    run(red, hb);
    red->dense = 1;
    for (size_t i = 0; i < (size_t)red->n * REV; i++)
        d = fmax(d, fabs(hb[i] - hr[i])), m = fmax(m, fabs(hr[i]));
    printf("dense step against the band step: %.3g of the largest coordinate\n", d / m);
    CHECK(m > 0 && d <= 1e-9 * m);
    free(hb);
}

static void rubbing(void)
{
    char text[2048];
    snprintf(text, sizeof text, "%s%s", rotor, rub);
    ir_model *ir;
    ts_system full;
    build(text, &ir, &full);
    int n = full.n, dx = -1;
    for (int k = 0; k < ir->nnodes; k++)
        if (ir->nodes[k].kind == IR_NODE_SHAFT && fabs(ir->nodes[k].z - 0.4) < 1e-9)
            dx = ir->nodes[k].dof[IR_UX];
    CHECK(dx >= 0);
    double *hf = malloc((size_t)n * REV * sizeof *hf), *hr = malloc((size_t)n * REV * sizeof *hr);
    double *q = malloc((size_t)n * sizeof *q);
    ir_model *ir0;
    ts_system free_rotor;
    build(rotor, &ir0, &free_rotor);
    run(&free_rotor, hf);
    double pp0 = pp(hf, n, dx);
    ts_free(&free_rotor), ir_free(ir0);
    run(&full, hf);
    double ppf = pp(hf, n, dx);
    printf("rub-free pp %.6e m, with the rub %.6e m\n", pp0, ppf);
    CHECK(ppf > 2 * 20e-6 && ppf < 0.9 * pp0); /* in contact, held inside the free orbit */
    for (int method = IR_REDUCE_MODES; method <= IR_REDUCE_CB; method++) {
        ts_system red;
        rd_basis b;
        reduce(&full, method, 6, &red, &b);
        run(&red, hr);
        double lo = INFINITY, hi = -INFINITY;
        for (int k = 0; k < REV; k++) { /* x at the disk, q = T p */
            rd_recover(&b, &hr[(size_t)k * b.nr], q);
            lo = fmin(lo, q[dx]), hi = fmax(hi, q[dx]);
        }
        printf("rub, %s 6 modes (%d DOFs): pp %.6e m, full %.6e m, error %.3g %%\n",
               method == IR_REDUCE_CB ? "craig_bampton" : "modes", b.nr, hi - lo, ppf,
               100 * fabs(hi - lo - ppf) / ppf);
        CHECK_CLOSE(hi - lo, ppf, 1e-2);
        same_step(&red, hr);
        ts_free(&red), rd_free(&b);
    }
    free(hf), free(hr), free(q);
    ts_free(&full), ir_free(ir);
}

/* Are the reduced M, C, K and G of a and b the same bits? */
static int same_projections(const ts_system *a, const ts_system *b)
{
    size_t len = (size_t)a->K->ld * a->n * sizeof *a->K->a;
    int same = a->n == b->n && a->K->ld == b->K->ld && !memcmp(a->M->a, b->M->a, len) &&
               !memcmp(a->C->a, b->C->a, len) && !memcmp(a->K->a, b->K->a, len);
    for (int r = 0; same && r < a->nrot; r++) same = !memcmp(a->G[r]->a, b->G[r]->a, len);
    return same;
}

/* A point's projections and harmonic error taken from the declared model
   (s0, reduced to r0 by b0) by rd_build_like are the bits that computing
   them afresh gives (rd_build): for the declared model again (s0) and for
   one at another speed (s1, r1 by rd_build_like from b0; its C, G and
   unbalances the same), and the remembered harmonic error is returned
   only at the speed it was taken at. */
static void reuse_projections(const ts_system *s0, const ts_system *r0, rd_basis *b0,
                              const ts_system *s1, const ts_system *r1, const rd_basis *b1)
{
    char err[256];
    double w0[1] = {3000 * M_PI / 30}, w1[1] = {2000 * M_PI / 30};
    double e0 = rd_harmonic_error(s0, r0, b0, w0), e1 = rd_harmonic_error(s0, r0, b0, w1);
    CHECK(rd_remember_harmonic(b0, 1, w0, e0) == 0);
    ts_system ra, rf;
    rd_basis ba, bf;
    CHECK(rd_build_like(s0, IR_REDUCE_CB, 6, b0, &ra, &ba, err, sizeof err) == 0);
    CHECK(ba.herr_known && same_projections(&ra, r0));
    CHECK(rd_harmonic_error(s0, &ra, &ba, w0) == e0 && rd_harmonic_error(s0, &ra, &ba, w1) == e1);
    printf("harmonic error of the declared model again: %.6e (remembered), at 2000 rpm %.6e\n", e0,
           e1);
    CHECK(e0 > 0 && e1 > 0 && e0 != e1);
    reduce(s1, IR_REDUCE_CB, 6, &rf, &bf);                   /* s1 without the declared model */
    CHECK(b1->herr_known == 0 && same_projections(r1, &rf)); /* b0 remembered nothing then */
    CHECK(rd_harmonic_error(s1, r1, b1, w1) == rd_harmonic_error(s1, &rf, &bf, w1));
    ts_free(&ra), ts_free(&rf), rd_free(&ba), rd_free(&bf);
}

/* A sweep point reuses the declared model's basis (rd_build_like) only
   when it was made from the same K and M: at another speed (the matrices
   the same) T is the declared one, bit for bit; with another bearing
   stiffness it is that model's own, as rd_build makes it, not the
   declared one. */
static void reuse(void)
{
    char text[2048];
    ir_model *ir0, *ir1, *ir2;
    ts_system s0, s1, s2, r0, r1, r2, rr;
    rd_basis b0, b1, b2, br;
    char err[256];
    build(rotor, &ir0, &s0);
    snprintf(text, sizeof text, "%s", rotor);
    char *at = strstr(text, "speed 3000 rpm");
    memcpy(at, "speed 2000 rpm", 14);
    build(text, &ir1, &s1);
    snprintf(text, sizeof text, "%s", rotor);
    at = strstr(text, "k 2e6 N/m");
    memcpy(at, "k 3e6 N/m", 9);
    build(text, &ir2, &s2);
    reduce(&s0, IR_REDUCE_CB, 6, &r0, &b0);
    CHECK(rd_build_like(&s1, IR_REDUCE_CB, 6, &b0, &r1, &b1, err, sizeof err) == 0);
    CHECK(memcmp(b1.T, b0.T, (size_t)b0.n * b0.nr * sizeof *b0.T) == 0);
    CHECK(rd_build_like(&s2, IR_REDUCE_CB, 6, &b0, &r2, &b2, err, sizeof err) == 0);
    reduce(&s2, IR_REDUCE_CB, 6, &rr, &br);
    double d = 0, d0 = 0;
    for (size_t i = 0; i < (size_t)br.n * br.nr; i++)
        d = fmax(d, fabs(b2.T[i] - br.T[i])), d0 = fmax(d0, fabs(b2.T[i] - b0.T[i]));
    printf("basis of a stiffer bearing: %.3g from its own, %.3g from the declared one\n", d, d0);
    CHECK(d == 0 && d0 > 1e-3);
    CHECK(b2.herr_known == 0); /* nothing of the declared model's taken along */
    reuse_projections(&s0, &r0, &b0, &s1, &r1, &b1);
    ts_free(&r0), ts_free(&r1), ts_free(&r2), ts_free(&rr);
    rd_free(&b0), rd_free(&b1), rd_free(&b2), rd_free(&br);
    ts_free(&s0), ts_free(&s1), ts_free(&s2);
    ir_free(ir0), ir_free(ir1), ir_free(ir2);
}

/* The symmetric part of band matrix A at (r, c). */
static double sym_at(const band_mat *A, int r, int c)
{
    return abs(r - c) <= A->k ? 0.5 * (band_get(A, r, c) + band_get(A, c, r)) : 0;
}

/* The symmetric parts of K and M at DOFs idx (n), dense, and their lowest
   m + 1 frequencies by dsygvx, into w (n entries: LAPACK's). */
static void dense_frequencies(const ts_system *s, const int *idx, int n, int m, double *w)
{
    double *K = malloc((size_t)n * n * sizeof *K), *M = malloc((size_t)n * n * sizeof *M);
    double *Z = malloc((size_t)n * (m + 1) * sizeof *Z);
    lapack_int found = 0, *ifail = malloc((size_t)n * sizeof *ifail);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int r = idx[i], c = idx[j];
            K[(size_t)j * n + i] = sym_at(s->K, r, c), M[(size_t)j * n + i] = sym_at(s->M, r, c);
        }
    CHECK(LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', n, K, n, M, n, 0, 0, 1, m + 1, 0.0,
                         &found, w, Z, n, ifail) == 0 &&
          found == m + 1);
    for (int k = 0; k <= m; k++) w[k] = sqrt(w[k]);
    free(K), free(M), free(Z), free(ifail);
}

/* A fixed-interface mode's residual ‖K_ii φ − ω² M_ii φ‖ / ‖K_ii φ‖ and
   |φᵀ M_ii φ − 1| (φ: column c of T, zero on the boundary; K, M their
   symmetric parts, which the basis is of). */
static void mode_check(const ts_system *s, const rd_basis *b, int c, double w, double *res,
                       double *norm)
{
    int n = s->n;
    const double *phi = &b->T[(size_t)c * n];
    unsigned char *isb = calloc((size_t)n, 1);
    for (int k = 0; k < b->nb; k++) isb[b->bdof[k]] = 1;
    double e = 0, a = 0, m = 0;
    for (int i = 0; i < n; i++) {
        if (isb[i]) continue;
        double kp = 0, mp = 0;
        for (int j = 0; j < n; j++)
            kp += sym_at(s->K, i, j) * phi[j], mp += sym_at(s->M, i, j) * phi[j];
        double d = kp - w * w * mp;
        e += d * d, a += kp * kp, m += phi[i] * mp;
    }
    *res = sqrt(e / a), *norm = fabs(m - 1);
    free(isb);
}

/* exact: the basis must be the test's own dsygvx solve, bit for bit (the
   fallback on a model whose planes couple: the same call on the same
   matrices, which shows the fallback ran). */
static void planes_one(const char *text, const char *what, int exact)
{
    ir_model *ir;
    ts_system full;
    build(text, &ir, &full);
    int n = full.n, m = 8;
    int *idx = malloc((size_t)n * sizeof *idx);
    double *w = malloc((size_t)n * sizeof *w); /* dsygvx writes n */
    for (int method = IR_REDUCE_MODES; method <= IR_REDUCE_CB; method++) {
        ts_system red;
        rd_basis b;
        reduce(&full, method, m, &red, &b);
        int ni = 0;
        for (int i = 0, k = 0; i < n; i++) {
            int bound = k < b.nb && b.bdof[k] == i;
            if (bound) k++;
            if (method == IR_REDUCE_MODES || !bound) idx[ni++] = i;
        }
        dense_frequencies(&full, idx, ni, m, w);
        double worst = fabs(b.w_next - w[m]) / w[m], res = 0, norm = 0;
        for (int k = 0; k < m; k++) {
            worst = fmax(worst, fabs(b.w_modes[k] - w[k]) / w[k]);
            if (method != IR_REDUCE_CB) continue;
            double r, o;
            mode_check(&full, &b, b.nb + k, b.w_modes[k], &r, &o);
            res = fmax(res, r), norm = fmax(norm, o);
        }
        printf("%s, %s %d modes: frequencies against a dense solve %.3g, first left out %.6g "
               "rad/s",
               what, method == IR_REDUCE_CB ? "craig_bampton" : "modes", m, worst, b.w_next);
        if (method == IR_REDUCE_CB) printf(", residual %.3g, M-norm %.3g", res, norm);
        printf("\n");
        CHECK(worst < 1e-9);
        CHECK(!exact || worst == 0);
        CHECK(res < 1e-9 && norm < 1e-9);
        ts_free(&red), rd_free(&b);
    }
    free(idx), free(w);
    ts_free(&full), ir_free(ir);
}

static void planes(void)
{
    planes_one(rotor, "isotropic bearings", 0);
    char text[2048];
    snprintf(text, sizeof text, "%s", rotor);
    char *at = strstr(text, "{ k 2e6 N/m; c 1000 N*s/m; }");
    char coupled[2048];
    snprintf(coupled, sizeof coupled,
             "%.*s{ k 2e6 N/m; kxy 5e5 N/m; kyx 5e5 N/m; c 1000 N*s/m; }%s", (int)(at - text), text,
             at + strlen("{ k 2e6 N/m; c 1000 N*s/m; }"));
    planes_one(coupled, "a cross-coupled bearing", 0);
    /* the fallback where MRRR (dstemr) fails, which no input here makes it
       do: dsygvx from the matrices again (runtime/reduce.c), taken at once
       under WHIRL_EIGEN=dsygvx, held to the same checks; with the planes
       coupled it is the whole solve, so it equals the test's own dsygvx */
    const char *was = getenv("WHIRL_EIGEN");
    char *saved = was ? strdup(was) : NULL; /* the environment's, put back below */
    setenv("WHIRL_EIGEN", "dsygvx", 1);
    planes_one(rotor, "isotropic bearings, the dsygvx fallback", 0);
    planes_one(coupled, "a cross-coupled bearing, the dsygvx fallback", 1);
    if (saved)
        setenv("WHIRL_EIGEN", saved, 1);
    else
        unsetenv("WHIRL_EIGEN");
    free(saved);
}

/* Test 7: b = H x three ways, bit for bit (the entries' sums in the
   columns' order: one rounding a product, one an addition). */
static void dense_paths(void)
{
    const int sizes[] = {1, 3, 4, 6, 14, 16, 17, 26, 28, 33, 40};
    unsigned seed = 12345;
    for (size_t t = 0; t < sizeof sizes / sizeof *sizes; t++) {
        int n = sizes[t], np = nmk_dense_rows(n), nc = 3 * n, same = 1;
        double *H = calloc((size_t)np * nc, sizeof *H), *x = malloc((size_t)nc * sizeof *x);
        double *b0 = malloc((size_t)n * sizeof *b0), *b1 = malloc((size_t)n * sizeof *b1);
        double *b2 = malloc((size_t)n * sizeof *b2);
        for (int c = 0; c < nc; c++) {
            for (int r = 0; r < n; r++) { /* |h| from 1e-6 to 1e6, a tenth of them 0 */
                seed = seed * 1103515245u + 12345u;
                double u = (double)(seed >> 8) / (1u << 24);
                H[(size_t)c * np + r] = (seed & 7) == 0 ? 0 : (u - 0.5) * pow(10, 12 * u - 6);
            }
            seed = seed * 1103515245u + 12345u;
            x[c] = ((double)(seed >> 8) / (1u << 24) - 0.3) * pow(10, (int)(seed % 7) - 3);
        }
        for (int r = 0; r < n; r++) {
            double acc = 0;
            for (int c = 0; c < nc; c++) acc += H[(size_t)c * np + r] * x[c];
            b0[r] = acc;
        }
        nmk_dense_product(n, np, nc, H, x, b1);
        nmk_dense_product_sse2(n, np, nc, H, x, b2);
        same = memcmp(b0, b1, (size_t)n * sizeof *b0) == 0 &&
               memcmp(b0, b2, (size_t)n * sizeof *b0) == 0;
        if (!same) printf("dense product, n = %d: the paths differ from the plain sum\n", n);
        CHECK(same);
        free(H), free(x), free(b0), free(b1), free(b2);
    }
#if NMK_DENSE_AVX
    printf("dense product: AVX %s on this machine\n",
           __builtin_cpu_supports("avx") ? "taken" : "not available");
#endif
}

int main(void)
{
    dense_paths();
    planes();
    reuse();
    all_modes();
    convergence();
    rubbing();
    return test_report("validation_reduce");
}
