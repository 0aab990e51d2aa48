/*
 * sweep_point.c — one point of a sweep: settle, keep, measure.
 */
#include "runtime/sweep.h"

#include "runtime/spectrum.h"
#include "runtime/steady.h"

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

static double period_code(cls_result c)
{
    return c.kind == CLS_PERIODIC        ? c.period
           : c.kind == CLS_QUASIPERIODIC ? 0
           : c.kind == CLS_CHAOTIC       ? -1
                                         : -2;
}

/* Spectrum peaks of x and y (Hann window, interpolated peak). */
static int spectrum_peaks(const st_record *sg, int p, double dt, double *out, char *err,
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
        if (sp_peak(amp, nb, dt, sg->n, &out[2 * c], &out[2 * c + 1]) != 0)
            out[2 * c] = out[2 * c + 1] = NAN; /* no motion: no line */
    }
    free(amp);
    sp_plan_free(plan);
    return 0;
}

static int measures(const ir_analysis *a, const st_record *sg, double *values, double *px,
                    double *py, cls_result *cls, char *err, size_t errsize)
{
    int c = 0, first_poincare = 1, per_rev = sg->per_rev, nrev = sg->n / per_rev;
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
            st_rms_pp(sg->x[p], sg->y[p], sg->n, &rms, &pp);
            values[c] = rms;
            break;
        case IR_MEASURE_PP:
            st_rms_pp(sg->x[p], sg->y[p], sg->n, &rms, &pp);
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
            if (spectrum_peaks(sg, p, sg->dt, values + c, err, errsize)) {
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
    unsigned char *want = calloc((size_t)a->nprobes + 1, 1);
    if (!want) return -1;
    for (int m = 0; m < a->nmeasures; m++) want[a->measures[m].probe] = 1;
    st_record r;
    int rc = st_run(ir, a, want, &r, err, errsize);
    if (rc == 0) rc = measures(a, &r, values, px, py, cls, err, errsize);
    st_record_free(&r);
    free(want);
    return rc;
}
