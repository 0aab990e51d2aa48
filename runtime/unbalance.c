/*
 * unbalance.c — frequency-domain unbalance response (banded complex solve).
 */
#include "runtime/unbalance.h"

#include "runtime/base/json.h"
#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/table.h"
#include "runtime/modal.h"
#include "runtime/probe.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Complex band storage for zgbsv: kl = ku = k, ld = 3k + 1. */
static void dynamic_stiffness(const ts_system *sys, const double *speeds, double w,
                              double complex *ab)
{
    int n = sys->n, k = sys->k, ld = 3 * k + 1;
    memset(ab, 0, (size_t)ld * n * sizeof *ab);
    for (int j = 0; j < n; j++)
        for (int i = j - k < 0 ? 0 : j - k; i <= j + k && i < n; i++) {
            size_t at = (size_t)(2 * k + i - j) + (size_t)j * sys->M->ld;
            double d = sys->C->a[at];
            for (int r = 0; r < sys->nrot; r++) d += speeds[r] * sys->G[r]->a[at];
            ab[(size_t)(2 * k + i - j) + (size_t)j * ld] =
                sys->K->a[at] - w * w * sys->M->a[at] + I * w * d;
        }
}

int ub_response(const ts_system *sys, const double *speeds, int e, double complex *X)
{
    int n = sys->n, k = sys->k, ld = 3 * k + 1;
    double w = speeds[e];
    memset(X, 0, (size_t)n * sizeof *X);
    for (int i = 0; i < sys->nub; i++) {
        const ts_unbalance *u = &sys->ub[i];
        if (u->rotor != e) continue;
        double complex F = u->me * w * w * cexp(I * u->phase);
        if (u->dx >= 0) X[u->dx] += F;
        if (u->dy >= 0) X[u->dy] += -I * F;
    }
    double complex *ab = malloc((size_t)ld * (n ? n : 1) * sizeof *ab);
    lapack_int *ipiv = malloc((size_t)(n ? n : 1) * sizeof *ipiv);
    int rc = -1;
    if (ab && ipiv) {
        dynamic_stiffness(sys, speeds, w, ab);
        rc = LAPACKE_zgbsv(LAPACK_COL_MAJOR, n, k, k, 1, (lapack_complex_double *)ab, ld, ipiv,
                           (lapack_complex_double *)X, n) == 0
                 ? 0
                 : -1;
    }
    free(ab);
    free(ipiv);
    return rc;
}

/* Rotors whose disks carry unbalance. */
static int excitations(const ts_system *sys, int *rotors)
{
    int n = 0;
    for (int r = 0; r < sys->nrot; r++)
        for (int i = 0; i < sys->nub; i++)
            if (sys->ub[i].rotor == r) {
                rotors[n++] = r;
                break;
            }
    return n;
}

static const char *const cols[] = {"x_amp", "x_phase_deg", "y_amp", "y_phase_deg", "major"};
enum { NCOLS = 5 };

static char **column_names(const ir_model *ir, const ir_analysis *a, const int *ex, int nex,
                           int *ncols)
{
    int stations = 0;
    for (int p = 0; p < a->nprobes; p++) stations += a->probes[p].kind == IR_PROBE_STATION;
    *ncols = 2 + nex * stations * NCOLS;
    char **names = calloc((size_t)*ncols, sizeof *names);
    if (!names) return NULL;
    names[0] = strdup("speed_rpm");
    names[1] = strdup("speed_rad_s");
    int c = 2;
    for (int e = 0; e < nex; e++)
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            for (int k = 0; k < NCOLS; k++) {
                names[c] = malloc(160);
                if (names[c])
                    snprintf(names[c], 160, "%s.%s[%s 1X]", a->probes[p].name, cols[k],
                             ir->rotors[ex[e]].name);
                c++;
            }
        }
    return names;
}

static void free_names(char **names, int n)
{
    for (int i = 0; names && i < n; i++) free(names[i]);
    free(names);
}

/* The response of one station: amplitudes, phases, orbit semi-major axis. */
static void station_row(const ir_model *ir, const ir_probe *p, const double complex *X, double *row)
{
    double complex x, y;
    modal_point_xy(ir, X, p->at.node, p->at.offset, &x, &y);
    double rf, rb;
    modal_orbit(x, y, &rf, &rb);
    row[0] = cabs(x);
    row[1] = carg(x) * 180 / M_PI;
    row[2] = cabs(y);
    row[3] = carg(y) * 180 / M_PI;
    row[4] = rf + rb;
}

static void write_summary(const char *dir, const ir_model *ir, const ir_analysis *a,
                          const an_context *cx, run_clock start, const int *ex, int nex,
                          const double *peak, const double *peak_speed)
{
    char *path = path_join(dir, "unbalance.json");
    outfile f;
    if (!path || outfile_open(&f, path) != 0) {
        free(path);
        return;
    }
    run_meta m;
    an_meta_init(&m, cx, ir, a, start);
    m.solver = "banded complex LU (LAPACK zgbsv) per speed and excitation";
    run_meta_number(&m, "from", a->speed_from, "rad/s");
    run_meta_number(&m, "to", a->speed_to, "rad/s");
    run_meta_number(&m, "step", a->speed_step, "rad/s");
    jw w;
    jw_init(&w, f.f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "reference_rotor", ir->rotors[a->reference].name);
    if (ir->nnl) jw_string(&w, "note", "linear model: the nonlinear elements are left out");
    jw_array(&w, "peaks");
    int s = 0;
    for (int e = 0; e < nex; e++)
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            jw_object(&w, NULL);
            jw_string(&w, "probe", a->probes[p].name);
            jw_string(&w, "excitation", ir->rotors[ex[e]].name);
            jw_number(&w, "major_m", peak[s]);
            jw_number(&w, "at_reference_rpm", peak_speed[s] * 30 / M_PI);
            jw_end(&w);
            s++;
        }
    jw_end(&w);
    jw_end(&w);
    jw_finish(&w);
    outfile_close(&f, 1);
    free(path);
}

int ub_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, char *err,
           size_t errsize)
{
    run_clock start = run_clock_now();
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s", cx->dir);
        return -1;
    }
    ts_system sys;
    if (ts_build(ir, &sys, err, errsize)) return -1;
    int n = sys.n, *ex = malloc((size_t)(sys.nrot + 1) * sizeof *ex), nex = excitations(&sys, ex);
    int ncols = 0, rc = -1;
    char **names = column_names(ir, a, ex, nex, &ncols);
    double *row = calloc((size_t)ncols + 1, sizeof *row),
           *speeds = calloc((size_t)sys.nrot + 1, sizeof *speeds);
    double *peak = calloc((size_t)ncols + 1, sizeof *peak),
           *peak_at = calloc((size_t)ncols + 1, sizeof *peak_at);
    double complex *X = malloc((size_t)(n + 1) * sizeof *X);
    char *path = path_join(cx->dir, "unbalance.csv");
    tab_writer *t = names && row && speeds && X && path && peak && peak_at
                        ? tab_open(path, ncols, (const char *const *)names, err, errsize)
                        : NULL;
    if (!t) goto done;
    if (nex == 0) {
        snprintf(err, errsize, "no disk carries an unbalance ('unbalance 10 g*mm at 0 deg;')");
        goto done;
    }
    long npts = (long)floor((a->speed_to - a->speed_from) / a->speed_step + 1e-9) + 1;
    for (long i = 0; i < npts; i++) {
        double W = a->speed_from + i * a->speed_step;
        ir_rotor_speeds(ir, a->reference, W, speeds);
        row[0] = W * 30 / M_PI;
        row[1] = W;
        int c = 2, s = 0;
        for (int e = 0; e < nex; e++) {
            int ok = ub_response(&sys, speeds, ex[e], X) == 0;
            for (int p = 0; p < a->nprobes; p++) {
                if (a->probes[p].kind != IR_PROBE_STATION) continue;
                if (ok)
                    station_row(ir, &a->probes[p], X, row + c);
                else
                    for (int k = 0; k < NCOLS; k++)
                        row[c + k] = NAN; /* at a resonance of an undamped model */
                if (row[c + 4] > peak[s]) peak[s] = row[c + 4], peak_at[s] = W;
                c += NCOLS, s++;
            }
        }
        if (tab_row(t, row)) {
            snprintf(err, errsize, "cannot write %s", path);
            goto done;
        }
    }
    rc = tab_close(t, 1, err, errsize);
    t = NULL;
    if (rc == 0) write_summary(cx->dir, ir, a, cx, start, ex, nex, peak, peak_at);
done:
    if (t) tab_close(t, 0, err, errsize);
    free(path), free(X), free(row), free(speeds), free(peak), free(peak_at), free(ex);
    free_names(names, ncols);
    ts_free(&sys);
    return rc;
}
