/*
 * tr_report.c — the steady peak-to-peak and dominant frequencies of a
 * transient's station probes (tr_report.h).
 */
#include "runtime/tr_report.h"

#include "runtime/io/table.h"
#include "runtime/probe.h"
#include "runtime/spectrum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tr_report_free(tr_report *r)
{
    free(r->st);
    memset(r, 0, sizeof *r);
}

static double range(const double *x, long n)
{
    double lo = INFINITY, hi = -INFINITY;
    for (long i = 0; i < n; i++) lo = fmin(lo, x[i]), hi = fmax(hi, x[i]);
    return n ? hi - lo : 0;
}

/* The TR_LINES strongest local maxima of amp[2 .. nb−2], each refined by
   sp_peak on its three bins, into s (strongest first). */
static void lines(const double *amp, int nb, double dt, int n, tr_station *s)
{
    int best[TR_LINES], nbest = 0;
    for (int k = 2; k + 1 < nb; k++) {
        if (!(amp[k] > amp[k - 1] && amp[k] >= amp[k + 1])) continue;
        int j;
        if (nbest < TR_LINES)
            j = nbest++;
        else if (amp[k] > amp[best[TR_LINES - 1]])
            j = TR_LINES - 1;
        else
            continue;
        best[j] = k;
        for (; j > 0 && amp[best[j]] > amp[best[j - 1]]; j--) {
            int t = best[j];
            best[j] = best[j - 1], best[j - 1] = t;
        }
    }
    s->nlines = 0;
    for (int i = 0; i < nbest; i++) {
        double f, a;
        /* sp_peak takes the largest of bins 1.. of what it is given: bin k */
        if (sp_peak(amp + best[i] - 1, 3, dt, n, &f, &a)) continue;
        s->hz[s->nlines] = f + (best[i] - 1) / (n * dt);
        s->amp[s->nlines++] = a;
    }
}

/* Column name of probe p's coordinate k ("x", "y"). */
static void column(const ir_model *ir, const ir_probe *p, int k, char *buf, size_t size)
{
    probe_col_name(ir, p, k, buf, size);
}

/* One station: its x and y columns over the last half. */
static int station(const char *csv, const ir_model *ir, const ir_probe *p, long from, double dt,
                   tr_station *s, char *err, size_t errsize)
{
    char nx[PROBE_NAME], ny[PROBE_NAME];
    column(ir, p, 0, nx, sizeof nx);
    column(ir, p, 1, ny, sizeof ny);
    double *x = NULL, *y = NULL, *amp = NULL;
    long n1 = 0, n2 = 0;
    int rc = tab_read_column(csv, nx, &x, &n1, err, errsize);
    if (rc == 0) rc = tab_read_column(csv, ny, &y, &n2, err, errsize);
    long n = (n1 < n2 ? n1 : n2) - from;
    if (rc == 0 && n >= 16) {
        s->pp = fmax(range(x + from, n), range(y + from, n));
        sp_plan *pl = sp_plan_create((int)n, SP_HANN, err, errsize);
        amp = malloc(((size_t)n / 2 + 1) * sizeof *amp);
        if (!pl || !amp)
            rc = -1;
        else if (sp_amplitude(pl, x + from, amp) == 0)
            lines(amp, (int)n / 2 + 1, dt, (int)n, s);
        sp_plan_free(pl);
    }
    free(x), free(y), free(amp);
    return rc;
}

int tr_report_read(const char *dir, const ir_model *ir, const ir_analysis *a, tr_report *r,
                   char *err, size_t errsize)
{
    memset(r, 0, sizeof *r);
    char *csv = malloc(strlen(dir) + 32);
    if (!csv) return snprintf(err, errsize, "out of memory"), -1;
    sprintf(csv, "%s/transient.csv", dir);
    double *t = NULL;
    long nt = 0;
    int rc = tab_read_column(csv, "t", &t, &nt, err, errsize);
    r->st = calloc((size_t)a->nprobes + 1, sizeof *r->st);
    if (rc == 0 && !r->st) rc = -1, snprintf(err, errsize, "out of memory");
    long from = nt / 2;
    if (rc == 0 && nt >= 32) {
        double dt = (t[nt - 1] - t[from]) / (double)(nt - 1 - from);
        r->t0 = t[from], r->t1 = t[nt - 1];
        const ir_rotor *ro = &ir->rotors[a->reference];
        r->order_hz = ro->law == IR_SPEED_CONSTANT && ro->speed_of < 0 && !ro->spin_free
                          ? fabs(ro->speed) / (2 * M_PI)
                          : 0;
        for (int p = 0; rc == 0 && p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            tr_station *s = &r->st[r->nst++];
            s->probe = p;
            rc = station(csv, ir, &a->probes[p], from, dt, s, err, errsize);
        }
    }
    free(csv), free(t);
    return rc;
}
