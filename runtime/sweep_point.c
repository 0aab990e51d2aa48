/*
 * sweep_point.c — one point of a sweep: settle, keep, measure.
 */
#include "sweep.h"

#include "integ.h"
#include "io/table.h"
#include "probe.h"
#include "spectrum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_PERIOD = 16 };

static int measure_width(ir_measure_kind k)
{
    return k == IR_MEASURE_POINCARE ? 2 : k == IR_MEASURE_SPECTRUM ? 4 : 1;
}

int sw_measure_columns(const ir_analysis *a)
{
    int n = 0;
    for (int m = 0; m < a->nmeasures; m++) n += measure_width(a->measures[m].kind);
    return n;
}

/* The kept signals: x and y of every station probe a measure uses, and the
   largest force of every element or bearing probe. */
typedef struct signals {
    int n;           /* samples kept */
    double **x, **y; /* per probe, NULL if unused */
    double *fmax;    /* per probe */
} signals;

static int signals_init(signals *s, const ir_analysis *a, int n)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    s->x = calloc((size_t)a->nprobes + 1, sizeof *s->x);
    s->y = calloc((size_t)a->nprobes + 1, sizeof *s->y);
    s->fmax = calloc((size_t)a->nprobes + 1, sizeof *s->fmax);
    if (!s->x || !s->y || !s->fmax) return -1;
    for (int m = 0; m < a->nmeasures; m++) {
        int p = a->measures[m].probe;
        if (a->probes[p].kind != IR_PROBE_STATION || s->x[p]) continue;
        s->x[p] = malloc((size_t)(n + 1) * sizeof **s->x);
        s->y[p] = malloc((size_t)(n + 1) * sizeof **s->y);
        if (!s->x[p] || !s->y[p]) return -1;
    }
    return 0;
}

static void signals_free(signals *s, const ir_analysis *a)
{
    for (int p = 0; s->x && p < a->nprobes; p++) {
        free(s->x[p]);
        free(s->y[p]);
    }
    free(s->x), free(s->y), free(s->fmax);
}

static void signals_record(signals *s, const ts_system *sys, const ir_analysis *a, integ *g, int i)
{
    double vals[PROBE_MAX_COLS];
    for (int p = 0; p < a->nprobes; p++) {
        const ir_probe *pr = &a->probes[p];
        if (pr->kind == IR_PROBE_STATION) {
            if (!s->x[p]) continue;
            probe_values(sys, pr, g->qs, g->vs, g->out, vals);
            s->x[p][i] = vals[0];
            s->y[p][i] = vals[1];
        } else {
            probe_values(sys, pr, g->qs, g->vs, g->out, vals);
            double f = pr->kind == IR_PROBE_ELEMENT ? fabs(vals[0]) : hypot(vals[0], vals[1]);
            if (f > s->fmax[p]) s->fmax[p] = f;
        }
    }
}

/* Step size and steps per revolution: a whole number of steps fills one
   revolution of the counting rotor (the step is shortened if needed). */
static int plan_steps(const ir_model *ir, const ir_analysis *a, double *T, int *per_rev, double *h,
                      char *err, size_t errsize)
{
    for (int r = 0; r < ir->nrotors; r++)
        if (ir->rotors[r].speed_of < 0 && ir->rotors[r].law != IR_SPEED_CONSTANT) {
            snprintf(err, errsize,
                     "a sweep measures steady states: rotor '%s' must run at a constant speed",
                     ir->rotors[r].name);
            return -1;
        }
    double W = fabs(ir->rotors[a->rev_rotor].speed);
    if (!(W > 0)) {
        snprintf(err, errsize, "rotor '%s' does not turn, so it has no revolutions to count",
                 ir->rotors[a->rev_rotor].name);
        return -1;
    }
    *T = 2 * M_PI / W;
    *per_rev = a->steps_per_rev > 0 ? a->steps_per_rev : (int)ceil(*T / a->step - 1e-9);
    if (*per_rev < 8) *per_rev = 8;
    *h = *T / *per_rev;
    return 0;
}

/* Integrate to t (fixed-step methods: to the step that ends there). */
static int advance_to(integ *g, double t, char *err, size_t errsize)
{
    while (integ_time(g) < t - 1e-9 * (t > 0 ? t : 1))
        if (integ_step(g, t, err, errsize)) return -1;
    return 0;
}

static int simulate(const ts_system *sys, const ir_analysis *a, double T, int per_rev, double h,
                    signals *sg, char *err, size_t errsize)
{
    double *q0 = calloc((size_t)sys->n + 1, sizeof *q0);
    if (!q0) return -1;
    integ_static_start(sys, q0);
    integ_settings st = integ_from_analysis(a, h);
    integ g;
    int rc = integ_init(&g, sys, &st, q0, NULL, 0.0, err, errsize);
    free(q0);
    if (rc) return -1;
    double t0 = floor(a->settle_rev + 0.5) * T, dt = T / per_rev;
    rc = advance_to(&g, t0, err, errsize);
    for (int i = 0; rc == 0 && i < sg->n; i++) {
        double t = t0 + (i + 1) * dt;
        if ((rc = advance_to(&g, t, err, errsize))) break;
        integ_sample(&g, t);
        signals_record(sg, sys, a, &g, i);
    }
    integ_free(&g);
    return rc;
}

static void rms_pp(const double *x, const double *y, int n, double *rms, double *pp)
{
    double mx = 0, my = 0, lox = INFINITY, hix = -INFINITY, loy = INFINITY, hiy = -INFINITY;
    for (int i = 0; i < n; i++) {
        mx += x[i], my += y[i];
        lox = fmin(lox, x[i]), hix = fmax(hix, x[i]), loy = fmin(loy, y[i]), hiy = fmax(hiy, y[i]);
    }
    mx /= n, my /= n;
    double s = 0;
    for (int i = 0; i < n; i++) s += (x[i] - mx) * (x[i] - mx) + (y[i] - my) * (y[i] - my);
    *rms = sqrt(s / n);
    *pp = fmax(hix - lox, hiy - loy);
}

static double period_code(cls_result c)
{
    return c.kind == CLS_PERIODIC        ? c.period
           : c.kind == CLS_QUASIPERIODIC ? 0
           : c.kind == CLS_CHAOTIC       ? -1
                                         : -2;
}

/* Spectrum peaks of x and y (Hann window, interpolated peak). */
static int spectrum_peaks(const signals *sg, int p, double dt, double *out, char *err,
                          size_t errsize)
{
    sp_plan *plan = sp_plan_create(sg->n, SP_HANN, err, errsize);
    if (!plan) return -1;
    int nb = sg->n / 2 + 1;
    double *amp = malloc((size_t)nb * sizeof *amp);
    if (!amp) {
        sp_plan_free(plan);
        return -1;
    }
    const double *sig[2] = {sg->x[p], sg->y[p]};
    for (int c = 0; c < 2; c++) {
        sp_amplitude(plan, sig[c], amp);
        sp_peak(amp, nb, dt, sg->n, &out[2 * c], &out[2 * c + 1]);
    }
    free(amp);
    sp_plan_free(plan);
    return 0;
}

static int measures(const ir_analysis *a, const signals *sg, int per_rev, double dt, double *values,
                    double *px, double *py, cls_result *cls, char *err, size_t errsize)
{
    int c = 0, first_poincare = 1, nrev = sg->n / per_rev;
    double *xs = malloc((size_t)(nrev + 1) * sizeof *xs),
           *ys = malloc((size_t)(nrev + 1) * sizeof *ys);
    if (!xs || !ys) {
        free(xs), free(ys);
        return -1;
    }
    for (int m = 0; m < a->nmeasures; m++) {
        const ir_measure *me = &a->measures[m];
        int p = me->probe;
        double rms, pp;
        switch (me->kind) {
        case IR_MEASURE_RMS:
            rms_pp(sg->x[p], sg->y[p], sg->n, &rms, &pp);
            values[c] = rms;
            break;
        case IR_MEASURE_PP:
            rms_pp(sg->x[p], sg->y[p], sg->n, &rms, &pp);
            values[c] = pp;
            break;
        case IR_MEASURE_MAXFORCE: values[c] = sg->fmax[p]; break;
        case IR_MEASURE_POINCARE: {
            for (int k = 0; k < nrev; k++)
                xs[k] = sg->x[p][(k + 1) * per_rev - 1], ys[k] = sg->y[p][(k + 1) * per_rev - 1];
            /* a period needs two repetitions in the kept revolutions */
            int maxp = nrev / 2 < MAX_PERIOD ? nrev / 2 : MAX_PERIOD;
            cls_result r = cls_classify(xs, ys, nrev, maxp > 0 ? maxp : 1);
            values[c] = period_code(r);
            values[c + 1] = r.measure;
            if (first_poincare) {
                if (px) memcpy(px, xs, (size_t)nrev * sizeof *px);
                if (py) memcpy(py, ys, (size_t)nrev * sizeof *py);
                if (cls) *cls = r;
                first_poincare = 0;
            }
            break;
        }
        case IR_MEASURE_SPECTRUM:
            if (spectrum_peaks(sg, p, dt, values + c, err, errsize)) {
                free(xs), free(ys);
                return -1;
            }
            break;
        }
        c += measure_width(me->kind);
    }
    free(xs), free(ys);
    return 0;
}

int sw_point(const ir_model *ir, const ir_analysis *a, double *values, double *px, double *py,
             cls_result *cls, char *err, size_t errsize)
{
    double T, h;
    int per_rev;
    if (plan_steps(ir, a, &T, &per_rev, &h, err, errsize)) return -1;
    int nkeep = (int)floor(a->keep_rev + 1e-9) * per_rev;
    ts_system sys;
    if (ts_build(ir, &sys, err, errsize)) return -1;
    signals sg;
    int rc = signals_init(&sg, a, nkeep);
    if (rc == 0) rc = simulate(&sys, a, T, per_rev, h, &sg, err, errsize);
    if (rc == 0) rc = measures(a, &sg, per_rev, T / per_rev, values, px, py, cls, err, errsize);
    signals_free(&sg, a);
    ts_free(&sys);
    return rc;
}
