/*
 * session.c — compiling a session's model and running the analyses it
 * declares, each into its own results folder (session.h).
 */
#include "compiler/session/session.h"

#include "runtime/base/hash.h"
#include "runtime/frf.h"
#include "runtime/hbm_run.h"
#include "runtime/level1.h"
#include "runtime/linearise.h"
#include "runtime/ucs.h"
#include "runtime/buckling.h"
#include "runtime/campbell.h"
#include "runtime/drive/layout.h"
#include "runtime/io/outfile.h"
#include "runtime/memory.h"
#include "runtime/simulation.h"
#include "runtime/statics_io.h"
#include "runtime/steady_spectrum.h"
#include "runtime/transient.h"
#include "runtime/api684.h"
#include "runtime/tr_report.h"
#include "runtime/unbalance.h"
#include "runtime/waterfall.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

ir_model *session_compile(const session *s, front_unit *unit)
{
    ir_model *ir = front_compile(unit, s->path, s->text, s->len, s->sets, s->nsets);
    char err[256];
    int bk = ir ? bk_check(ir, &unit->diag, err, sizeof err) : 0; /* axial forces */
    if (bk < 0) fprintf(stderr, "%s: %s\n", s->who, err);
    if (bk != 0) ir_free(ir), ir = NULL;
    diag_print(&unit->diag, stderr);
    if (!ir && unit->diag.nerrors > 0)
        fprintf(stderr, "%d error%s in %s\n", unit->diag.nerrors,
                unit->diag.nerrors == 1 ? "" : "s", s->path);
    fflush(stderr);
    return ir;
}

char *session_base(const session *s, char *err, size_t errsize)
{
    return dv_layout_base(s->out, s->path, err, errsize);
}

/* The folder of the k-th analysis under base (runtime/drive/layout.h). */
static char *analysis_dir(const char *base, const ir_model *ir, int k)
{
    char name[96];
    sim_analysis_dir(ir, k, name, sizeof name);
    return path_join(base, name);
}

char *session_dir_of(const session *s, const ir_model *ir, ir_analysis_kind kind, char *err,
                     size_t errsize)
{
    char *base = session_base(s, err, errsize), *dir = NULL;
    for (int k = 0; base && !dir && k < ir->nanalyses; k++)
        if (ir->analyses[k].kind == kind) dir = analysis_dir(base, ir, k);
    if (base && !dir) dir = path_join(base, ir_analysis_name(kind));
    if (base && !dir) snprintf(err, errsize, "out of memory for the results folder's name");
    free(base);
    return dir;
}

static int selected(const char *which, const ir_model *ir, int k)
{
    if (!which) return 1;
    char *end;
    long idx = strtol(which, &end, 10);
    if (*end == '\0') return idx == k + 1;
    return strcmp(which, ir_analysis_name(ir->analyses[k].kind)) == 0;
}

int session_memory(const session *s, const ir_model *ir, ir_analysis_kind kind)
{
    return session_memory_modes(s, ir, kind, 0);
}

int session_memory_modes(const session *s, const ir_model *ir, ir_analysis_kind kind, int nmodes)
{
    mem_estimate e;
    mem_analysis_modes(ir, kind, s->threads, nmodes, &e);
    char err[768], what[64];
    snprintf(what, sizeof what, "the %s analysis", ir_analysis_name(kind));
    if (mem_check(ir, what, &e, s->max_memory, s->memory_flag ? s->memory_flag : "--max-memory",
                  err, sizeof err) == 0)
        return 0;
    fprintf(stderr, "%s: %s\n", s->who, err);
    return EXIT_RUN_ERROR;
}

int session_about_equilibrium(const session *s, const ir_model *ir, asm_system *sys, int ref,
                              double w, const char *what)
{
    char err[512] = "out of memory";
    double *sp = malloc((size_t)ir->nrotors * sizeof *sp + 1);
    int bad = !sp;
    if (sp) ir_rotor_speeds(ir, ref, w, sp);
    bad = bad || lin_about_equilibrium(ir, sys, sp, err, sizeof err);
    free(sp);
    if (!bad) return 0;
    fprintf(stderr, "%s: %s: about the equilibrium: %s\n", s->who, what, err);
    return EXIT_RUN_ERROR;
}

static int run_modal(const session *s, const ir_model *ir, const ir_analysis *a, const char *dir)
{
    asm_system sys;
    int built = asm_build(ir, &sys);
    if (built != 0) {
        fprintf(stderr, "%s: %s assembling %d DOFs\n", s->who, asm_strerror(built), ir->ndof);
        return EXIT_RUN_ERROR;
    }
    char err[256];
    if (asm_set_maneuver(&sys, ir, ir_maneuver_of(ir, a), err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", s->who, err);
        asm_free(&sys);
        return EXIT_RUN_ERROR;
    }
    if (a->about_equilibrium &&
        session_about_equilibrium(s, ir, &sys, a->reference, a->speed, ir_analysis_name(a->kind))) {
        asm_free(&sys);
        return EXIT_RUN_ERROR;
    }
    int rc = a->kind == IR_ANALYSIS_MODES
                 ? session_modes(s, ir, &sys, a->reference, a->speed, a->nmodes, dir)
                 : session_campbell_orders(s, ir, &sys, a->reference, a->speed_from, a->speed_to,
                                           a->speed_step, a->nmodes, a->orders, a->norders, dir);
    asm_free(&sys);
    return rc;
}

void session_replaced(const session *s, int replaced, const char *dir)
{
    if (replaced) /* even when quiet: results were lost */
        fprintf(stderr,
                "%s: %s held the results of another model or other settings: replaced "
                "(a different --out DIR keeps both)\n",
                s->who, dir);
}

int session_begin(const session *s, const ir_model *ir, const char *stem, const char *settings,
                  const char *dir, dv_run *run, char *err, size_t errsize)
{
    char fp[17], key[24];
    memset(run, 0, sizeof *run);
    run->fd = -1;
    if (ir_fingerprint(ir, fp)) return snprintf(err, errsize, "out of memory"), -1;
    uint64_t h =
        hash_fnv1a(hash_fnv1a(HASH_FNV_OFFSET, fp, strlen(fp)), settings, strlen(settings));
    snprintf(key, sizeof key, "%016llx", (unsigned long long)h);
    if (dv_run_begin(run, dir, stem, key, 0, err, errsize)) return -1;
    session_replaced(s, run->replaced, dir);
    return 0;
}

int session_end(dv_run *run, int ok, char *err, size_t errsize)
{
    if (ok) return dv_run_commit(run, err, errsize);
    dv_run_release(run);
    return 0;
}

typedef int (*staged_fn)(const ir_model *, const ir_analysis *, const an_context *, void *, char *,
                         size_t);

/* Run an analysis that writes its folder through a stage: begin (its key
   the model's with these settings), fn into the stage, commit.  0, or −1
   with a message in err. */
static int staged_settings(const session *s, const ir_model *ir, const char *stem,
                           const char *settings, an_context *cx, staged_fn fn, const ir_analysis *a,
                           void *out, char *err, size_t errsize)
{
    dv_run run;
    if (session_begin(s, ir, stem, settings, cx->dir, &run, err, errsize)) return -1;
    const char *dir = cx->dir;
    cx->dir = run.stage;
    int rc = fn(ir, a, cx, out, err, errsize);
    cx->dir = dir;
    if (rc == 0) return session_end(&run, 1, err, errsize);
    session_end(&run, 0, NULL, 0);
    return -1;
}

/* Run an analysis that writes its folder through a stage: begin, fn into
   the stage, commit.  0, or −1 with a message in err. */
static int staged(const session *s, const ir_model *ir, const char *stem, an_context *cx,
                  staged_fn fn, const ir_analysis *a, void *out, char *err, size_t errsize)
{
    return staged_settings(s, ir, stem, "", cx, fn, a, out, err, errsize);
}

static int run_unbalance(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                         char *err, size_t errsize)
{
    return ub_run_report(ir, a, cx, out, err, errsize); /* out: the refined peaks */
}

static int run_frf(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                   char *err, size_t errsize)
{
    return frf_run(ir, a, cx, out, err, errsize); /* out: the refined peaks */
}

static int run_ucs(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                   char *err, size_t errsize)
{
    return ucs_run(ir, a, cx, out, err, errsize);
}

static int run_level1(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                      char *err, size_t errsize)
{
    return l1_run(ir, a, cx, out, err, errsize);
}

static int run_spectrum(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                        char *err, size_t errsize)
{
    return ssp_run(ir, a, cx, out, err, errsize);
}

static int run_hbm(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                   char *err, size_t errsize)
{
    return hbr_run(ir, a, cx, out, err, errsize); /* out: the branch's summary */
}

static int run_waterfall(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                         char *err, size_t errsize)
{
    return wf_run(ir, a, cx, out, err, errsize);
}

/* The last half's peak-to-peak and dominant frequencies per station
   (runtime/tr_report.h). */
static void print_stations(const char *dir, const ir_model *ir, const ir_analysis *a)
{
    tr_report r;
    char err[256];
    if (tr_report_read(dir, ir, a, &r, err, sizeof err) == 0 && r.nst > 0) {
        printf("  last half, t = %.4g .. %.4g s (steady if the motion settled by then):\n", r.t0,
               r.t1);
        for (int i = 0; i < r.nst; i++) {
            const tr_station *s = &r.st[i];
            printf("  %-16s pp %-10.4g m  dominant x:", a->probes[s->probe].name, s->pp);
            for (int k = 0; k < s->nlines; k++) {
                printf("%s %.4g Hz", k ? "," : "", s->hz[k]);
                if (r.order_hz > 0) printf(" (%.3gX)", s->hz[k] / r.order_hz);
                printf(" %.3g m", s->amp[k]);
            }
            printf("\n");
        }
    }
    tr_report_free(&r);
}

static void print_transient(const char *dir, const ir_model *ir, const ir_analysis *a,
                            const tr_summary *s)
{
    printf("transient: %ld steps in %.3g s (%.0f steps/s), t = %.6g s", s->steps, s->wall_s,
           s->steps_per_s, s->t_end);
    if (s->newton_iterations) printf(", %ld Newton iterations", s->newton_iterations);
    printf("\n");
    print_stations(dir, ir, a);
    printf("results: %s/transient.csv, transient.npy, transient.json\n", dir);
}

static void print_sweep(const ir_analysis *a, const sw_summary *s, const char *dir)
{
    printf("%s of %s: %d points (%d computed, %d resumed) on %d thread%s in %.3g s\n",
           ir_analysis_name(a->kind), a->vary, s->points, s->computed, s->resumed, s->threads,
           s->threads == 1 ? "" : "s", s->wall_s);
    if (s->classes[0] + s->classes[1] + s->classes[2] + s->classes[3] + s->classes[4] > 0)
        printf("  motion: %d periodic, %d quasi-periodic, %d chaotic, %d undetermined, %d not "
               "settled\n",
               s->classes[0], s->classes[1], s->classes[2], s->classes[3], s->classes[4]);
    if (s->unsettled)
        printf("  %d point%s not settled; the first (point %d): %s\n", s->unsettled,
               s->unsettled == 1 ? "" : "s", s->first_unsettled, s->first_unsettled_note);
    if (s->failed)
        printf("  %d point%s failed; the first (point %d): %s\n", s->failed,
               s->failed == 1 ? "" : "s", s->first_failed, s->first_error);
    printf("results: %s/sweep.csv, %s, sweep.json\n", dir,
           a->kind == IR_ANALYSIS_BIFURCATION ? "bifurcation.csv" : "poincare.csv");
}

/* The x lines after the strongest that sit on a combination of two or more
   rotors' speeds, or on a fraction of one (runtime/combination.h): "2HP-LP",
   "HP/4"; the orders of one rotor are left to spectrum.json. */
static void print_combinations(const ssp_result *r, int s, double scale, const char *unit)
{
    int shown = 0;
    for (int i = 1; i < r->npeaks[s]; i++) {
        const ssp_line *l = &r->peaks[s][i];
        int mixed = strpbrk(l->combination, "+-/") != NULL;
        if (!mixed) continue;
        printf("%s %s %.4g %s at %.5g Hz", shown++ ? "," : "    combinations:", l->combination,
               l->amplitude * scale, unit, l->freq_hz);
    }
    if (shown) printf("\n");
}

static void print_spectrum(const char *dir, const ir_model *ir, const ir_analysis *a,
                           const ssp_result *r)
{
    printf("spectrum: %d revolutions of %s, %d samples, resolution %.4g Hz, in %.3g s\n",
           r->rec.n / r->rec.per_rev, ir->rotors[a->rev_rotor].name, r->rec.n, r->df, r->wall_s);
    for (int s = 0; s < r->nsig; s++) {
        int p = r->sig_probe[s];
        if (r->sig_comp[s]) continue;
        if (a->probes[p].kind == IR_PROBE_SPEED) { /* one signal: its mean and range */
            double mean = 0, lo = INFINITY, hi = -INFINITY;
            for (int i = 0; i < r->rec.n; i++) {
                double v = r->rec.x[p][i];
                mean += v, lo = fmin(lo, v), hi = fmax(hi, v);
            }
            printf("  %-20s mean %.10g rad/s, pp %.4g rad/s", a->probes[p].name, mean / r->rec.n,
                   hi - lo);
            if (r->npeaks[s] > 0)
                printf(", strongest line %.4g rad/s at %.5g Hz", r->peaks[s][0].amplitude,
                       r->peaks[s][0].freq_hz);
            printf("\n");
            continue;
        }
        double rms, pp;
        st_rms_pp(r->rec.x[p], r->rec.y[p], r->rec.n, &rms, &pp);
        /* a station's displacement in um, an element's or a bearing's force in N */
        int station = a->probes[p].kind == IR_PROBE_STATION;
        double scale = station ? 1e6 : 1;
        const char *unit = station ? "um" : "N";
        printf("  %-20s rms %.4g %s", a->probes[p].name, rms * scale, unit);
        if (r->npeaks[s] > 0)
            printf(", strongest x line %.4g %s at %.5g Hz", r->peaks[s][0].amplitude * scale, unit,
                   r->peaks[s][0].freq_hz);
        if (r->npeaks[s] > 0 && r->peaks[s][0].combination[0])
            printf(" (%s)", r->peaks[s][0].combination);
        printf("\n");
        print_combinations(r, s, scale, unit);
    }
    if (!r->rec.settled)
        printf("  not settled after %.0f revolutions (trend time constant %.3g s): the spectrum "
               "holds a transient\n",
               r->rec.revs, r->rec.tau);
    printf("results: %s/spectrum.csv, orbit.csv, spectrum.json\n", dir);
}

/* The refined resonance peaks (runtime/peak.h), one line each. */
static void print_unbalance(const char *dir, const ir_model *ir, const ir_analysis *a,
                            const ub_report *r)
{
    printf("unbalance response: %d resonance peak%s (refined to %.0e in speed)\n", r->npeaks,
           r->npeaks == 1 ? "" : "s", PK_REL_TOL);
    for (int k = 0; k < r->npeaks; k++) {
        const ub_peak *u = &r->peaks[k];
        const pk_peak *p = &u->pk;
        printf("  %-16s [%s 1X] %10.2f rpm  ", a->probes[u->probe].name,
               ir->rotors[u->excitation].name, p->W * 30 / M_PI);
        if (p->band == PK_BAND_UNDAMPED) {
            printf("%s\n", pk_band_note(p->band));
            continue;
        }
        printf("major %-10.4g m  x %7.1f deg  ", p->a, u->x_phase);
        if (p->band == PK_BAND_OK)
            printf("N1..N2 %.2f..%.2f rpm  AF %.4g%s\n", p->n1 * 30 / M_PI, p->n2 * 30 / M_PI,
                   p->af, p->af < API684_AF_CRITICAL ? " (critically damped)" : "");
        else
            printf("AF -: %s\n", pk_band_note(p->band));
    }
    printf("results: %s/unbalance.csv, unbalance.json\n", dir);
}

static int run_static(const ir_model *ir, const ir_analysis *a, const an_context *cx, void *out,
                      char *err, size_t errsize)
{
    return sta_run(ir, a, cx, out, err, errsize);
}

/* The load, each bearing's reaction, each shaft's largest deflection and
   bending moment. */
static void print_static(const char *dir, const ir_model *ir, const ir_analysis *a,
                         const sta_result *r)
{
    printf("static deflection on %s: constant load %.4g N (x %.4g, y %.4g)%s\n",
           a->rigid_supports ? "rigid supports" : "the bearings", hypot(r->load[0], r->load[1]),
           r->load[0], r->load[1],
           r->included    ? "; with the nonlinear elements"
           : r->nonlinear ? "; nonlinear elements left out"
                          : "");
    for (int i = 0; i < r->nelements; i++) {
        const sta_element *e = &r->elements[i];
        printf("  %-12s force    fx %-11.4g fy %-11.4g |f| %.4g N, stiffness kxx %.4g kyy %.4g "
               "N/m\n",
               e->el->name, e->f[0] + 0.0, e->f[1] + 0.0, hypot(e->f[0], e->f[1]), e->k[0],
               e->k[3]);
    }
    for (int b = 0; b < ir->nbearings; b++) {
        const double *f = r->reaction[b];
        printf("  %-12s reaction fx %-11.4g fy %-11.4g |f| %.4g N\n", ir->bearings[b].name,
               f[0] + 0.0, f[1] + 0.0, hypot(f[0], f[1]));
    }
    for (int ro = 0; ro < ir->nrotors; ro++) {
        double d = 0, dz = 0, m = 0, mz = 0;
        const ir_rotor *rr = &ir->rotors[ro];
        for (int k = rr->first_node; k < rr->first_node + rr->nnodes; k++) {
            const int *dof = ir->nodes[k].dof;
            double x = dof[IR_UX] >= 0 ? r->q[dof[IR_UX]] : 0,
                   y = dof[IR_UY] >= 0 ? r->q[dof[IR_UY]] : 0;
            if (hypot(x, y) > d) d = hypot(x, y), dz = sta_node_z(ir, k);
        }
        for (int i = 0; i < ir->nelements; i++)
            for (int e = 0; ir->elements[i].rotor == ro && e < 2; e++) {
                const sta_end *s = &r->ends[i][e];
                if (hypot(s->moment[0], s->moment[1]) > m)
                    m = hypot(s->moment[0], s->moment[1]), mz = s->z;
            }
        printf("  rotor %-8s largest deflection %.4g m at z = %.4g m", rr->name, d, dz);
        if (!rr->rigid) printf(", bending moment %.4g N*m at z = %.4g m", m, mz);
        printf("\n");
    }
    bk_result b; /* the margin of the axial loads (docs/physics.md §2d, §2f) */
    char err[256], line[512];
    if (bk_solve(ir, &b, err, sizeof err) == 0) {
        bk_describe(ir, &b, line, sizeof line);
        if (line[0]) printf("  %s\n", line);
    }
    printf("results: %s/deflection.csv, shaft_loads.csv, reactions.csv, static.json\n", dir);
}

int session_static(const session *s, const ir_model *ir, const ir_analysis *a, const char *dir,
                   const char *settings, rwarn_list *warn)
{
    an_context cx = {.dir = dir,
                     .warnings = warn,
                     .model_path = s->path,
                     .argc = s->argc,
                     .argv = s->argv,
                     .max_output = s->max_output};
    char err[1024];
    int rc = session_memory(s, ir, IR_ANALYSIS_STATIC);
    if (rc) return rc;
    sta_result r;
    memset(&r, 0, sizeof r);
    rc = staged_settings(s, ir, "static", settings, &cx, run_static, a, &r, err, sizeof err);
    if (!rc && !s->quiet) print_static(dir, ir, a, &r);
    sta_result_free(&r);
    if (rc) fprintf(stderr, "%s: static: %s\n", s->who, err);
    return rc ? EXIT_RUN_ERROR : 0;
}

/* The refined peaks of |H|, one line each. */
static void print_frf(const char *dir, const ir_analysis *a, const frf_report *r)
{
    printf("frf: %ld points, %d peak%s of |H| (refined to %.0e)\n", r->rows, r->npeaks,
           r->npeaks == 1 ? "" : "s", PK_REL_TOL);
    for (int k = 0; k < r->npeaks; k++) {
        const frf_peak *p = &r->peaks[k];
        const ir_frf_end *o = &a->frf_outputs[p->output];
        printf("  %s.%s  %10.2f rpm  %10.4f Hz  ", a->probes[o->probe].name,
               ir_frf_dir_name(o->dir), p->speed * 30 / M_PI, p->freq / (2 * M_PI));
        if (p->pk.band == PK_BAND_UNDAMPED)
            printf("%s\n", pk_band_note(p->pk.band));
        else if (p->pk.band == PK_BAND_OK)
            printf("|H| %-10.4g m/N  zeta %.4g\n", p->pk.a, 1 / (2 * p->pk.af));
        else
            printf("|H| %-10.4g m/N  zeta -: %s\n", p->pk.a,
                   frf_band_note(p->pk.band, a->synchronous));
    }
    printf("results: %s/frf.csv, frf.json\n", dir);
}

/* The map's ends and the critical speeds with the actual bearings. */
static void print_ucs(const char *dir, const ucs_report *r)
{
    printf("critical speed map: %d stiffnesses from %.4g to %.4g N/m\n", r->points, r->k[0],
           r->k[r->points - 1]);
    const double *ends[2] = {r->crit, r->crit + (size_t)(r->points - 1) * r->ncrit};
    const char *what[2] = {"soft end ", "stiff end"};
    for (int e = 0; e < 2; e++) {
        printf("  %s:", what[e]);
        for (int j = 0; j < r->ncrit && !isnan(ends[e][j]); j++)
            printf(" %.2f", ends[e][j] * 30 / M_PI);
        printf(" rpm\n");
    }
    printf("  actual bearings (kxx, kyy):");
    for (int j = 0; j < r->nactual; j++) printf(" %.2f", r->actual[j] * 30 / M_PI);
    printf(" rpm\nresults: %s/critical_map.csv, bearings.csv, critical_map.json\n", dir);
}

static void print_level1(const char *dir, const ir_analysis *a, const l1_report *r)
{
    printf("stability (API 617 level I) at %.2f rpm, cross-coupling at %s: %ld points\n",
           a->speed * 30 / M_PI, a->probes[0].name, r->points);
    printf("  log decrement of the first forward mode: %.4g without cross-coupling\n", r->logdec0);
    if (isnan(r->q0))
        printf("  Q0 above the range (the log decrement stays positive)\n");
    else
        printf("  Q0 = %.6g N/m (log decrement 0)\n", r->q0);
    if (!isnan(r->qa))
        printf("  QA = %.6g N/m: log decrement %.4g, Q0/QA = %.3g: %s\n", r->qa, r->logdec_a,
               r->ratio,
               r->level2 == 1   ? "level II required"
               : r->level2 == 0 ? "passes level I"
                                : "undecided (widen the range)");
    printf("results: %s/stability.csv, stability.json\n", dir);
}

static void print_waterfall(const char *dir, const wf_result *r)
{
    printf("waterfall: %d segments of %d samples (%.4g Hz resolution, up to %.5g Hz), "
           "%ld steps in %.3g s\n",
           r->nseg, r->seglen, r->df, (r->nbins - 1) * r->df, r->sim.steps, r->sim.wall_s);
    printf("results: %s/waterfall.csv, waterfall.npy, tracks.csv, waterfall.json\n", dir);
}

/* The branch: its points, their stability, the folds and crossings. */
static void print_hbm(const char *dir, const ir_analysis *a, const hbr_report *r)
{
    printf("hbm: %d points from %.2f to %.2f rpm, H = %d, N = %d: %d stable, %d unstable",
           r->points, a->vary_from * 30 / M_PI, a->vary_to * 30 / M_PI, a->harmonics, a->samples,
           r->stable, r->unstable);
    if (r->unknown)
        printf(", %d without stability (%s)", r->unknown,
               r->stability_note ? r->stability_note : "");
    printf(" (%s)\n", r->end ? r->end : "");
    for (int e = 0; e < r->nevents; e++) {
        const hbr_event *v = &r->events[e];
        if (v->kind == HBC_FOLD)
            printf("  fold at %.4f rpm (%.6g rad/s), %s.rms %.6g m\n", v->speed * 30 / M_PI,
                   v->speed, a->probes[0].name, v->rms);
        else if (v->refined)
            printf("  %s at %.4f rpm (%.6g rad/s, |multiplier| 1, angle %.4g deg), %s.rms %.6g "
                   "m\n",
                   hbc_event_name(v->kind), v->speed * 30 / M_PI, v->speed,
                   carg(v->mu) * 180 / M_PI, a->probes[0].name, v->rms);
        else
            printf("  %s between %.4f and %.4f rpm\n", hbc_event_name(v->kind),
                   v->speed_prev * 30 / M_PI, v->speed * 30 / M_PI);
    }
    printf("results: %s/branch.csv, hbm.json\n", dir);
}

static int run_analysis(const session *s, const ir_model *ir, int k, const char *dir,
                        rwarn_list *warn)
{
    const ir_analysis *a = &ir->analyses[k];
    an_context cx = {.dir = dir,
                     .warnings = warn,
                     .model_path = s->path,
                     .argc = s->argc,
                     .argv = s->argv,
                     .progress = !s->quiet && isatty(STDERR_FILENO),
                     .threads = s->threads,
                     .resume = s->resume,
                     .max_output = s->max_output};
    const char *kind = ir_analysis_name(a->kind);
    char err[1024];
    int rc = session_memory(s, ir, a->kind);
    if (rc) return rc;
    switch (a->kind) {
    case IR_ANALYSIS_MODES:
    case IR_ANALYSIS_CAMPBELL: return run_modal(s, ir, a, dir);
    case IR_ANALYSIS_TRANSIENT: {
        tr_summary sum;
        rc = tr_run(ir, a, &cx, &sum, err, sizeof err);
        session_replaced(s, sum.replaced, dir);
        if (!rc && !s->quiet) print_transient(dir, ir, a, &sum);
        break;
    }
    case IR_ANALYSIS_UNBALANCE: {
        ub_report rep = {0};
        rc = staged(s, ir, kind, &cx, run_unbalance, a, &rep, err, sizeof err);
        if (!rc && !s->quiet) print_unbalance(dir, ir, a, &rep);
        ub_report_free(&rep);
        break;
    }
    case IR_ANALYSIS_SWEEP:
    case IR_ANALYSIS_BIFURCATION: {
        sw_summary sum;
        rc = session_sweep(s, ir, a, &cx, &sum, err, sizeof err);
        session_replaced(s, sum.replaced, dir);
        if (!rc && !s->quiet) print_sweep(a, &sum, dir);
        if (!rc && sum.failed) {
            fprintf(stderr,
                    "%s: %s: %d of %d points failed (their rows are NaN; every failure is in "
                    "%s/sweep.json); the first, point %d: %s\n",
                    s->who, kind, sum.failed, sum.points, dir, sum.first_failed, sum.first_error);
            return EXIT_POINTS_FAILED;
        }
        break;
    }
    case IR_ANALYSIS_SPECTRUM: {
        ssp_result r;
        memset(&r, 0, sizeof r);
        rc = staged(s, ir, kind, &cx, run_spectrum, a, &r, err, sizeof err);
        if (!rc && !s->quiet) print_spectrum(dir, ir, a, &r);
        ssp_result_free(&r);
        break;
    }
    case IR_ANALYSIS_STATIC: return session_static(s, ir, a, dir, "", warn);
    case IR_ANALYSIS_FRF: {
        frf_report rep = {0};
        rc = staged(s, ir, kind, &cx, run_frf, a, &rep, err, sizeof err);
        if (!rc && !s->quiet) print_frf(dir, a, &rep);
        frf_report_free(&rep);
        break;
    }
    case IR_ANALYSIS_CRITICAL_MAP: {
        ucs_report rep;
        memset(&rep, 0, sizeof rep);
        rc = staged(s, ir, kind, &cx, run_ucs, a, &rep, err, sizeof err);
        if (!rc && !s->quiet) print_ucs(dir, &rep);
        ucs_report_free(&rep);
        break;
    }
    case IR_ANALYSIS_STABILITY: {
        l1_report rep;
        rc = staged(s, ir, kind, &cx, run_level1, a, &rep, err, sizeof err);
        if (!rc && !s->quiet) print_level1(dir, a, &rep);
        break;
    }
    case IR_ANALYSIS_HBM: {
        hbr_report rep;
        memset(&rep, 0, sizeof rep);
        rc = staged(s, ir, kind, &cx, run_hbm, a, &rep, err, sizeof err);
        if (!rc && !s->quiet) print_hbm(dir, a, &rep);
        break;
    }
    case IR_ANALYSIS_WATERFALL: {
        wf_result r;
        memset(&r, 0, sizeof r);
        rc = staged(s, ir, kind, &cx, run_waterfall, a, &r, err, sizeof err);
        if (!rc && !s->quiet) print_waterfall(dir, &r);
        wf_result_free(&r);
        break;
    }
    }
    if (rc) fprintf(stderr, "%s: %s: %s\n", s->who, kind, err);
    return rc ? EXIT_RUN_ERROR : 0;
}

/* One analysis, and the warnings of its run said on stderr (even when
   quiet: they qualify the results). */
static int run_one(const session *s, const ir_model *ir, int k, const char *dir)
{
    rwarn_list warn;
    rwarn_init(&warn);
    int rc = run_analysis(s, ir, k, dir, &warn);
    rwarn_print(stderr, NULL, &warn);
    rwarn_free(&warn);
    return rc;
}

int session_run(const session *s, const char *which)
{
    front_unit unit;
    ir_model *ir = session_compile(s, &unit);
    if (!ir) {
        front_unit_free(&unit);
        return EXIT_MODEL_ERROR;
    }
    /* sweep points compile the text this run compiled (read once) */
    session run = *s;
    run.text = unit.ast->text, run.len = unit.ast->len;
    char err[512];
    char *base = session_base(s, err, sizeof err);
    int ran = 0, rc = 0;
    if (!base) {
        fprintf(stderr, "%s: %s\n", s->who, err);
        rc = EXIT_USAGE;
    }
    for (int k = 0; k < ir->nanalyses && rc == 0; k++) {
        if (!selected(which, ir, k)) continue;
        char *dir = analysis_dir(base, ir, k);
        if (!dir) fprintf(stderr, "%s: out of memory for the results folder's name\n", s->who);
        rc = dir ? run_one(&run, ir, k, dir) : EXIT_RUN_ERROR;
        free(dir);
        ran++;
    }
    if (ran == 0 && rc == 0) {
        if (which)
            fprintf(stderr, "%s: the model has no analysis '%s'\n", s->who, which);
        else
            fprintf(stderr,
                    "%s: the model declares no analysis (add 'analysis transient { ... }' or "
                    "another)\n",
                    s->who);
        rc = EXIT_USAGE;
    }
    free(base);
    ir_free(ir);
    front_unit_free(&unit);
    return rc;
}
