/*
 * test_arnoldi.c — the banded shift-invert Arnoldi modes (runtime/arnoldi.h)
 * against the dense state-space solver (runtime/eigen.h), the reference:
 * on bundled models at rest and at speed, the same lowest modes — damped
 * frequency and damping ratio to 1e-9, the same whirl, MAC above 1 − 1e-9.
 *
 * The dual rotor (200 DOFs) takes the Arnoldi path by its size; the smaller
 * models are forced onto it with WHIRL_EIGEN=arnoldi.  A Campbell diagram
 * (its sweep solves start from the last speed's eigenvalue count, its
 * crossing refinements ask for the modes near the curve only) gives the
 * dense solver's critical speeds and frequencies to 1e-9.
 *
 * The dual rotor is undamped: its solves are proved complete by the
 * inertia count (runtime/sturm.h), which is checked first against the
 * dense solver's frequencies (the count at the midpoint between the j-th
 * and (j+1)-th frequency is j, at rest and at speed).  Its Campbell
 * diagram on the default path (0 .. 15000 rpm step 1500 rpm, 4 curves
 * from 8 candidates) against dense solves at every speed: each curve's
 * frequency equals one of the dense solver's 8 there to 1e-10 (3.3e-11
 * measured; 2.5e-11 by the radius test the count replaced), and at every
 * critical speed the dense solver has a mode at the critical's frequency
 * to 1e-10 (7.3e-12 measured; 6e-12 before), on the exciting rotor's 1X
 * line.  Each speed's solve starts from the last one's Ritz vectors and
 * accepts ARPACK's residual 1e-15 (arnoldi.c): the same diagram from 0 to
 * 10 rpm in 1 rpm steps, where the gyroscopic split of each pair is only
 * 2.4e-6 of its frequency a rpm, against dense solves to 1e-10 too
 * (2.2e-11 measured).  The Jeffcott rotor's shaft nodes have no mass: most
 * of its eigenvalues are infinite, which shift-invert maps to Ritz
 * values near 0 that must not be taken for modes of 10⁸ Hz (they were,
 * at rest and at 4900 rpm, before arnoldi.c left them out); a solve
 * that reached them has found every finite eigenvalue, so its modes,
 * from Arnoldi alone, equal the dense solver's, and so does its Campbell
 * diagram forced onto Arnoldi.  Every forced model's modes are Arnoldi's
 * alone (modal_solve_banded: no dense fallback).
 * Usage: test_arnoldi MODELS_DIR.
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/campbell.h"
#include "runtime/modal.h"
#include "runtime/sturm.h"

#include <stdlib.h>
#include <string.h>

static ir_model *load(const char *dir, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    size_t len;
    char *text = front_read_file(path, &len);
    CHECK(text != NULL);
    if (!text) return NULL;
    front_unit u;
    ir_model *ir = front_compile(&u, path, text, len, NULL, 0);
    if (!ir) diag_print(&u.diag, stderr);
    front_unit_free(&u);
    free(text);
    CHECK(ir != NULL);
    return ir;
}

/* Both solvers at reference speed w (rad/s), the lowest `modes` compared. */
static void compare(const ir_model *ir, const asm_system *sys, double w, int modes)
{
    double speeds[IR_MAX_ROTORS];
    ir_rotor_speeds(ir, 0, w, speeds);
    modal_result d, a;
    char err[512] = "";
    int rd = modal_solve(ir, sys, speeds, 1.0, modes, &d, err, sizeof err);
    if (rd) fprintf(stderr, "dense: %s\n", err);
    /* Arnoldi alone: MODAL_NEEDS_DENSE where it would hand the solve to the
       dense solver, so that the comparison is never dense with dense */
    int ra = modal_solve_banded(ir, sys, speeds, 1.0, modes, NULL, &a, err, sizeof err);
    if (ra) fprintf(stderr, "arnoldi: %s\n", err);
    CHECK(rd == 0 && ra == 0);
    if (rd || ra) return;
    CHECK(a.nmodes == d.nmodes);
    for (int k = 0; k < a.nmodes && k < d.nmodes; k++) {
        const modal_mode *x = &a.modes[k], *y = &d.modes[k];
        CHECK_CLOSE(x->freq, y->freq, 1e-9);
        CHECK_NEAR(x->zeta, y->zeta, 1e-9);
        CHECK(x->whirl == y->whirl);
        /* a degenerate pair (at rest) spans one plane: its MAC is the pair's */
        int pair = (k + 1 < d.nmodes && fabs(d.modes[k + 1].freq - y->freq) <= 1e-8 * y->freq) ||
                   (k > 0 && fabs(d.modes[k - 1].freq - y->freq) <= 1e-8 * y->freq);
        if (!pair) CHECK(modal_mac(sys->n, x->phi, y->phi) > 1 - 1e-9);
    }
    modal_free(&d);
    modal_free(&a);
}

static void check_model(const char *dir, const char *name, int modes, int forced)
{
    if (forced)
        setenv("WHIRL_EIGEN", "arnoldi", 1);
    else
        unsetenv("WHIRL_EIGEN");
    ir_model *ir = load(dir, name);
    if (!ir) return;
    asm_system sys;
    CHECK(asm_build(ir, &sys) == 0);
    CHECK(forced || sys.n >= MODAL_ARNOLDI_MIN);
    for (int i = 0; i < 3; i++) compare(ir, &sys, i * 600.0, modes);
    asm_free(&sys);
    ir_free(ir);
}

/* The Campbell diagram of `name` (0 .. 8000 rpm, `modes` modes) on both
   solvers, with at least `ncrit` critical speeds. */
static void check_campbell(const char *dir, const char *name, int modes, int ncrit)
{
    ir_model *ir = load(dir, name);
    if (!ir) return;
    asm_system sys;
    CHECK(asm_build(ir, &sys) == 0);
    cb_result r[2];
    const char *solver[2] = {"dense", "arnoldi"};
    char err[512];
    for (int k = 0; k < 2; k++) {
        setenv("WHIRL_EIGEN", solver[k], 1);
        int rc = cb_run(ir, &sys, 0, 0.0, 8000 * M_PI / 30, 200 * M_PI / 30, modes, NULL, NULL,
                        &r[k], err, sizeof err);
        if (rc) fprintf(stderr, "campbell (%s): %s\n", solver[k], err);
        CHECK(rc == 0);
        if (rc) return;
    }
    unsetenv("WHIRL_EIGEN");
    CHECK(r[0].ncrit >= ncrit && r[1].ncrit == r[0].ncrit);
    for (int i = 0; i < r[0].ncrit && i < r[1].ncrit; i++) {
        CHECK(r[1].crit[i].curve == r[0].crit[i].curve);
        CHECK_CLOSE(r[1].crit[i].ref_speed, r[0].crit[i].ref_speed, 1e-9);
        CHECK_CLOSE(r[1].crit[i].freq, r[0].crit[i].freq, 1e-9);
    }
    for (size_t i = 0; i < (size_t)r[0].nspeeds * r[0].ncurves; i++)
        CHECK_CLOSE(r[1].freq[i], r[0].freq[i], 1e-9);
    cb_free(&r[0]), cb_free(&r[1]);
    asm_free(&sys);
    ir_free(ir);
}

/* The inertia count of the dual rotor at reference speed w against the
   dense solver's frequencies: between the j-th and the next, j below. */
static void check_count(const ir_model *ir, const asm_system *sys, double w)
{
    double speeds[IR_MAX_ROTORS];
    ir_rotor_speeds(ir, 0, w, speeds);
    modal_result d;
    char err[512] = "";
    CHECK(modal_solve(ir, sys, speeds, 1.0, 24, &d, err, sizeof err) == 0);
    band_mat *M = band_create(sys->n, sys->k), *D = band_create(sys->n, sys->k),
             *K = band_create(sys->n, sys->k);
    CHECK(M && D && K);
    asm_band_at(sys, speeds, M, D, K);
    CHECK(sturm_conservative(M, D, K));
    int below = -1;
    CHECK(sturm_count(M, D, K, 0.0, &below) == 0 && below == 0);
    for (int j = 1; j < d.nmodes; j++) {
        double lo = d.modes[j - 1].freq, hi = d.modes[j].freq;
        if (hi - lo <= 1e-6 * hi) continue; /* a pair at rest: no cut between */
        below = -1;
        CHECK(sturm_count(M, D, K, 0.5 * (lo + hi), &below) == 0);
        CHECK(below == j);
    }
    /* damping makes it non-conservative */
    *band_at(D, 0, 0) = 1.0;
    CHECK(!sturm_conservative(M, D, K));
    band_free(M), band_free(D), band_free(K);
    modal_free(&d);
}

/* The dense solver's lowest `modes` at w into d. */
static int dense_at(const ir_model *ir, const asm_system *sys, double w, int modes, modal_result *d)
{
    double speeds[IR_MAX_ROTORS];
    ir_rotor_speeds(ir, 0, w, speeds);
    char err[512] = "";
    int rc = modal_solve(ir, sys, speeds, 1.0, modes, d, err, sizeof err);
    if (rc) fprintf(stderr, "dense: %s\n", err);
    CHECK(rc == 0);
    return rc;
}

/* The frequency among d's modes nearest f. */
static double nearest(const modal_result *d, double f)
{
    double best = NAN;
    for (int j = 0; j < d->nmodes; j++)
        if (!(fabs(d->modes[j].freq - f) >= fabs(best - f))) best = d->modes[j].freq;
    return best;
}

/* The dual rotor's Campbell diagram on the default (counted) path from 0
   to `to` rpm in steps of `step` rpm against dense solves at each of its
   speeds and at each critical speed (at least `ncrit`). */
static void check_dual_campbell(const char *dir, double to, double step, int ncrit)
{
    unsetenv("WHIRL_EIGEN");
    ir_model *ir = load(dir, "dual_rotor.rotor");
    if (!ir) return;
    asm_system sys;
    CHECK(asm_build(ir, &sys) == 0);
    if (ncrit > 0) {
        check_count(ir, &sys, 0.0);
        check_count(ir, &sys, 10000 * M_PI / 30);
    }
    cb_result r;
    char err[512];
    int rc = cb_run(ir, &sys, 0, 0.0, to * M_PI / 30, step * M_PI / 30, 4, NULL, NULL, &r, err,
                    sizeof err);
    if (rc) fprintf(stderr, "campbell: %s\n", err);
    CHECK(rc == 0);
    if (rc) return;
    double worst[2] = {0, 0};
    modal_result d;
    for (int k = 0; k < r.nspeeds; k++) {
        if (dense_at(ir, &sys, r.speeds[k], 8, &d)) continue;
        for (int c = 0; c < r.ncurves; c++) {
            double f = r.freq[c * r.nspeeds + k], fd = nearest(&d, f);
            CHECK_CLOSE(f, fd, 1e-10);
            worst[0] = fmax(worst[0], fabs(f - fd) / fd);
        }
        modal_free(&d);
    }
    CHECK(r.ncrit >= ncrit);
    for (int i = 0; i < r.ncrit; i++) {
        const cb_critical *c = &r.crit[i];
        if (dense_at(ir, &sys, c->ref_speed, 8, &d)) continue;
        double fd = nearest(&d, c->freq);
        CHECK_CLOSE(c->freq, fd, 1e-10);
        CHECK_CLOSE(c->freq, c->order * fabs(c->rotor_speed), 1e-10);
        worst[1] = fmax(worst[1], fabs(c->freq - fd) / fd);
        modal_free(&d);
    }
    printf("dual rotor campbell: %d speeds, %d criticals; worst relative difference from the "
           "dense solver %.2g (curves), %.2g (criticals)\n",
           r.nspeeds, r.ncrit, worst[0], worst[1]);
    cb_free(&r);
    asm_free(&sys);
    ir_free(ir);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "models";
    check_model(dir, "dual_rotor.rotor", 16, 0);
    check_model(dir, "two_disk.rotor", 6, 1);
    check_model(dir, "compressor_tables.rotor", 8, 1);
    check_model(dir, "tapered_spindle.rotor", 6, 1);
    check_model(dir, "jeffcott.rotor", 2, 1);
    check_campbell(dir, "two_disk.rotor", 6, 4);
    check_campbell(dir, "jeffcott.rotor", 2, 1);
    check_dual_campbell(dir, 15000, 1500, 6);
    check_dual_campbell(dir, 10, 1, 0);
    return test_report("arnoldi");
}
