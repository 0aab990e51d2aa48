/*
 * steady.c — steady-state records and the measures of a sweep point
 * (steady.h).
 */
#include "runtime/drive/steady.h"

#include "runtime/laws/orbit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_PERIOD = 16 }; /* the longest period a Poincaré measure names */

int dv_steady_plan(const dv_analysis *a, const dv_sim *sim, double *T, int *per_rev, double *h,
                   char *err, size_t errsize)
{
    const char *varying = sim->unsteady(sim->ctx);
    if (varying) {
        snprintf(err, errsize,
                 "%s measures a steady state: rotor '%s' must run at a constant speed", a->name,
                 varying);
        return -1;
    }
    double W = fabs(sim->speed(sim->ctx, a->rev_rotor)); /* as integrated: a follower's too */
    if (!(W > 0)) {
        snprintf(err, errsize, "rotor '%s' does not turn, so it has no revolutions to count",
                 a->rev_rotor_name);
        return -1;
    }
    *T = 2 * M_PI / W;
    double spr = a->steps_per_rev > 0 ? a->steps_per_rev : ceil(*T / a->step - 1e-9);
    if (!(spr <= DV_MAX_PER_REV)) {
        snprintf(
            err, errsize,
            "a step of %g s gives %.3g steps a revolution of '%s' (at most %d): make it larger",
            a->step, spr, a->rev_rotor_name, DV_MAX_PER_REV);
        return -1;
    }
    *per_rev = (int)spr;
    if (*per_rev < 8) *per_rev = 8;
    *h = *T / *per_rev;
    return 0;
}

static int record_init(dv_record *r, const dv_analysis *a, const unsigned char *want)
{
    r->nprobes = a->nprobes;
    r->x = calloc((size_t)a->nprobes + 1, sizeof *r->x);
    r->y = calloc((size_t)a->nprobes + 1, sizeof *r->y);
    r->fmax = calloc((size_t)a->nprobes + 1, sizeof *r->fmax);
    if (!r->x || !r->y || !r->fmax) return -1;
    for (int p = 0; p < a->nprobes; p++) {
        if (a->probe_kind[p] != DV_PROBE_STATION || !want[p]) continue;
        r->x[p] = malloc((size_t)(r->n + 1) * sizeof **r->x);
        r->y[p] = malloc((size_t)(r->n + 1) * sizeof **r->y);
        if (!r->x[p] || !r->y[p]) return -1;
    }
    return 0;
}

void dv_record_free(dv_record *r)
{
    for (int p = 0; p < r->nprobes; p++) { /* either may be missing (out of memory) */
        if (r->x) free(r->x[p]);
        if (r->y) free(r->y[p]);
    }
    free(r->x), free(r->y), free(r->fmax);
    r->x = r->y = NULL;
    r->fmax = NULL;
}

static void record_sample(dv_record *r, const dv_analysis *a, const dv_sim *sim, int i)
{
    double vals[DV_MAX_PROBE_COLS];
    for (int p = 0; p < a->nprobes; p++) {
        int kind = a->probe_kind[p];
        if (kind == DV_PROBE_STATION && !r->x[p]) continue;
        sim->probe(sim->ctx, p, vals);
        if (kind == DV_PROBE_STATION) {
            r->x[p][i] = vals[0];
            r->y[p][i] = vals[1];
        } else {
            double f = kind == DV_PROBE_NORMAL ? fabs(vals[0]) : hypot(vals[0], vals[1]);
            if (isnan(f) || f > r->fmax[p]) r->fmax[p] = f; /* not computed (rigid): NaN */
        }
    }
}

/* Integrate to t (fixed-step methods: to the step that ends there). */
static int advance_to(const dv_sim *sim, double t, char *err, size_t errsize)
{
    while (sim->time(sim->ctx) < t - 1e-9 * (t > 0 ? t : 1))
        if (sim->step(sim->ctx, t, err, errsize)) return -1;
    return 0;
}

static int integrate_steady(const dv_analysis *a, const dv_sim *sim, double h, dv_record *r,
                            char *err, size_t errsize)
{
    if (sim->start(sim->ctx, h, err, errsize)) return -1;
    double t0 = floor(a->settle_rev + 0.5) * r->T;
    r->t_first = t0 + r->dt;
    int rc = advance_to(sim, t0, err, errsize);
    for (int i = 0; rc == 0 && i < r->n; i++) {
        double t = t0 + (i + 1) * r->dt;
        if ((rc = advance_to(sim, t, err, errsize))) break;
        sim->sample(sim->ctx, t);
        record_sample(r, a, sim, i);
    }
    dv_stats st;
    sim->stats(sim->ctx, &st);
    r->steps = st.steps;
    sim->finish(sim->ctx);
    return rc;
}

int dv_steady_run(const dv_analysis *a, const dv_sim *sim, const unsigned char *want, dv_record *r,
                  char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    double h;
    if (dv_steady_plan(a, sim, &r->T, &r->per_rev, &h, err, errsize)) return -1;
    double wmax[DV_MAX_ROTORS];
    char note[8]; /* warnings are the callers' (a sweep's point_step); errors stop here too */
    if (a->nrotors <= DV_MAX_ROTORS) {
        dv_max_speeds(a, sim, 0, wmax);
        if (dv_step_check(a, wmax, h, "step", note, sizeof note, err, errsize)) return -1;
    }
    r->dt = r->T / r->per_rev;
    double n = floor(a->keep_rev + 1e-9) * r->per_rev;
    if (n > DV_MAX_SAMPLES) {
        snprintf(err, errsize,
                 "keeping %.0f revolutions at %d steps each is %.3g samples (at most %d): keep "
                 "fewer revolutions or take fewer steps a revolution",
                 floor(a->keep_rev + 1e-9), r->per_rev, n, DV_MAX_SAMPLES);
        return -1;
    }
    r->n = (int)n;
    if (record_init(r, a, want)) {
        snprintf(err, errsize, "out of memory keeping %d samples", r->n);
        return -1;
    }
    return integrate_steady(a, sim, h, r, err, errsize);
}

/* --- the measures of a point ------------------------------------------------- */

static int measure_width(int kind)
{
    return kind == DV_POINCARE ? 2 : kind == DV_SPECTRUM ? 4 : 1;
}

int dv_measure_columns(const dv_analysis *a)
{
    int n = 0;
    for (int m = 0; m < a->nmeasures; m++) n += measure_width(a->measures[m].kind);
    return n;
}

/* The period of a class as sweep.csv codes it: n > 0 period-n, 0
   quasi-periodic, −1 chaotic, −2 undetermined. */
static double period_code(cls_result c)
{
    return c.kind == CLS_PERIODIC        ? c.period
           : c.kind == CLS_QUASIPERIODIC ? 0
           : c.kind == CLS_CHAOTIC       ? -1
                                         : -2;
}

static int measures(const dv_analysis *a, const dv_record *r, dv_spectrum_fn spectrum,
                    double *values, double *px, double *py, cls_result *cls, char *err,
                    size_t errsize)
{
    int c = 0, first_poincare = 1, per_rev = r->per_rev, nrev = r->n / per_rev;
    double *xs = malloc((size_t)(nrev + 1) * sizeof *xs),
           *ys = malloc((size_t)(nrev + 1) * sizeof *ys);
    if (!xs || !ys) {
        free(xs), free(ys);
        snprintf(err, errsize, "out of memory for %d revolutions", nrev);
        return -1;
    }
    int rc = 0;
    for (int m = 0; rc == 0 && m < a->nmeasures; m++) {
        const dv_measure *me = &a->measures[m];
        int p = me->probe;
        double rms, pp;
        switch (me->kind) {
        case DV_RMS:
            orbit_rms_pp(r->x[p], r->y[p], r->n, &rms, &pp);
            values[c] = rms;
            break;
        case DV_PP:
            orbit_rms_pp(r->x[p], r->y[p], r->n, &rms, &pp);
            values[c] = pp;
            break;
        case DV_MAXFORCE: values[c] = r->fmax[p]; break;
        case DV_POINCARE: {
            for (int k = 0; k < nrev; k++)
                xs[k] = r->x[p][(k + 1) * per_rev - 1], ys[k] = r->y[p][(k + 1) * per_rev - 1];
            /* a period needs two repetitions in the kept revolutions */
            int maxp = nrev / 2 < MAX_PERIOD ? nrev / 2 : MAX_PERIOD;
            cls_result cr = cls_classify(xs, ys, nrev, maxp > 0 ? maxp : 1);
            values[c] = period_code(cr);
            values[c + 1] = cr.measure;
            if (first_poincare) {
                if (px) memcpy(px, xs, (size_t)nrev * sizeof *px);
                if (py) memcpy(py, ys, (size_t)nrev * sizeof *py);
                if (cls) *cls = cr;
                first_poincare = 0;
            }
            break;
        }
        case DV_SPECTRUM:
            if (!spectrum) {
                snprintf(err, errsize, "this solver cannot measure spectra");
                rc = -1;
            } else {
                rc = spectrum(r->x[p], r->y[p], r->n, r->dt, values + c, err, errsize);
            }
            break;
        }
        c += measure_width(me->kind);
    }
    free(xs), free(ys);
    return rc;
}

int dv_steady_point(const dv_analysis *a, const dv_sim *sim, dv_spectrum_fn spectrum,
                    double *values, double *px, double *py, cls_result *cls, char *err,
                    size_t errsize)
{
    unsigned char *want = calloc((size_t)a->nprobes + 1, 1);
    if (!want) return snprintf(err, errsize, "out of memory"), -1;
    for (int m = 0; m < a->nmeasures; m++) want[a->measures[m].probe] = 1;
    dv_record r;
    int rc = dv_steady_run(a, sim, want, &r, err, errsize);
    if (rc == 0) rc = measures(a, &r, spectrum, values, px, py, cls, err, errsize);
    dv_record_free(&r);
    free(want);
    return rc;
}
