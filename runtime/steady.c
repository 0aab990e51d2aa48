/*
 * steady.c — the steady-state record shared by sweeps and spectra (steady.h).
 */
#include "runtime/steady.h"

#include "runtime/integ.h"
#include "runtime/laws/orbit.h"
#include "runtime/probe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int st_plan(const ir_model *ir, const ir_analysis *a, double *T, int *per_rev, double *h, char *err,
            size_t errsize)
{
    for (int r = 0; r < ir->nrotors; r++)
        if (ir->rotors[r].speed_of < 0 && ir->rotors[r].law != IR_SPEED_CONSTANT) {
            snprintf(err, errsize,
                     "%s measures a steady state: rotor '%s' must run at a constant speed",
                     ir_analysis_name(a->kind), ir->rotors[r].name);
            return -1;
        }
    /* the speed the integration runs at (a follower: ratio × leader + offset) */
    double w[IR_MAX_ROTORS], al[IR_MAX_ROTORS], th[IR_MAX_ROTORS];
    if (ir->nrotors > IR_MAX_ROTORS) {
        snprintf(err, errsize, "too many rotors (%d) for a steady state", ir->nrotors);
        return -1;
    }
    ir_speeds_at(ir, 0.0, w, al, th);
    double W = fabs(w[a->rev_rotor]);
    if (!(W > 0)) {
        snprintf(err, errsize, "rotor '%s' does not turn, so it has no revolutions to count",
                 ir->rotors[a->rev_rotor].name);
        return -1;
    }
    *T = 2 * M_PI / W;
    double spr = a->steps_per_rev > 0 ? a->steps_per_rev : ceil(*T / a->step - 1e-9);
    if (!(spr <= ST_MAX_PER_REV)) {
        snprintf(
            err, errsize,
            "a step of %g s gives %.3g steps a revolution of '%s' (at most %d): make it larger",
            a->step, spr, ir->rotors[a->rev_rotor].name, ST_MAX_PER_REV);
        return -1;
    }
    *per_rev = (int)spr;
    if (*per_rev < 8) *per_rev = 8;
    *h = *T / *per_rev;
    return 0;
}

static int record_init(st_record *r, const ir_analysis *a, const unsigned char *want)
{
    r->nprobes = a->nprobes;
    r->x = calloc((size_t)a->nprobes + 1, sizeof *r->x);
    r->y = calloc((size_t)a->nprobes + 1, sizeof *r->y);
    r->fmax = calloc((size_t)a->nprobes + 1, sizeof *r->fmax);
    if (!r->x || !r->y || !r->fmax) return -1;
    for (int p = 0; p < a->nprobes; p++) {
        if (a->probes[p].kind != IR_PROBE_STATION || !want[p]) continue;
        r->x[p] = malloc((size_t)(r->n + 1) * sizeof **r->x);
        r->y[p] = malloc((size_t)(r->n + 1) * sizeof **r->y);
        if (!r->x[p] || !r->y[p]) return -1;
    }
    return 0;
}

void st_record_free(st_record *r)
{
    for (int p = 0; r->x && p < r->nprobes; p++) {
        free(r->x[p]);
        free(r->y[p]);
    }
    free(r->x), free(r->y), free(r->fmax);
    r->x = r->y = NULL;
    r->fmax = NULL;
}

static void record_sample(st_record *r, const ts_system *sys, const ir_analysis *a, integ *g, int i)
{
    double vals[PROBE_MAX_COLS];
    for (int p = 0; p < a->nprobes; p++) {
        const ir_probe *pr = &a->probes[p];
        if (pr->kind == IR_PROBE_STATION && !r->x[p]) continue;
        probe_values(sys, pr, g->qs, g->vs, g->out, vals);
        if (pr->kind == IR_PROBE_STATION) {
            r->x[p][i] = vals[0];
            r->y[p][i] = vals[1];
        } else {
            /* a rub's normal force; the magnitude of (fx, fy) of a bearing or another element */
            int normal = pr->kind == IR_PROBE_ELEMENT && sys->nl.el[pr->index].kind->normal_force;
            double f = normal ? fabs(vals[0]) : hypot(vals[0], vals[1]);
            if (isnan(f) || f > r->fmax[p]) r->fmax[p] = f; /* not computed (rigid): NaN */
        }
    }
}

/* Integrate to t (fixed-step methods: to the step that ends there). */
static int advance_to(integ *g, double t, char *err, size_t errsize)
{
    while (integ_time(g) < t - 1e-9 * (t > 0 ? t : 1))
        if (integ_step(g, t, err, errsize)) return -1;
    return 0;
}

static int integrate(const ts_system *sys, const ir_analysis *a, double h, st_record *r, char *err,
                     size_t errsize)
{
    double *q0 = calloc((size_t)sys->n + 1, sizeof *q0);
    if (!q0) return -1;
    integ_static_start(sys, q0);
    integ_settings st = integ_from_analysis(a, h);
    integ g;
    int rc = integ_init(&g, sys, &st, q0, NULL, 0.0, err, errsize);
    free(q0);
    if (rc) return -1;
    double t0 = floor(a->settle_rev + 0.5) * r->T;
    r->t_first = t0 + r->dt;
    rc = advance_to(&g, t0, err, errsize);
    for (int i = 0; rc == 0 && i < r->n; i++) {
        double t = t0 + (i + 1) * r->dt;
        if ((rc = advance_to(&g, t, err, errsize))) break;
        integ_sample(&g, t);
        record_sample(r, sys, a, &g, i);
    }
    long stats[5];
    integ_stats(&g, stats);
    r->steps = stats[0];
    integ_free(&g);
    return rc;
}

int st_run(const ir_model *ir, const ir_analysis *a, const unsigned char *want, st_record *r,
           char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    double h;
    if (st_plan(ir, a, &r->T, &r->per_rev, &h, err, errsize)) return -1;
    r->dt = r->T / r->per_rev;
    double n = floor(a->keep_rev + 1e-9) * r->per_rev;
    if (n > ST_MAX_SAMPLES) {
        snprintf(err, errsize,
                 "keeping %.0f revolutions at %d steps each is %.3g samples (at most %d): keep "
                 "fewer revolutions or take fewer steps a revolution",
                 floor(a->keep_rev + 1e-9), r->per_rev, n, ST_MAX_SAMPLES);
        return -1;
    }
    r->n = (int)n;
    if (record_init(r, a, want)) {
        snprintf(err, errsize, "out of memory keeping %d samples", r->n);
        return -1;
    }
    ts_system sys;
    if (ts_build(ir, &sys, err, errsize)) return -1;
    int rc = integrate(&sys, a, h, r, err, errsize);
    ts_free(&sys);
    return rc;
}

void st_rms_pp(const double *x, const double *y, int n, double *rms, double *pp)
{
    orbit_rms_pp(x, y, n, rms, pp);
}
