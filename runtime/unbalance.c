/*
 * unbalance.c — frequency-domain unbalance response (banded complex solve).
 */
#include "runtime/unbalance.h"

#include "runtime/api684.h"
#include "runtime/assemble.h"
#include "runtime/base/json.h"
#include "runtime/dynamic.h"
#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/table.h"
#include "runtime/laws/bearing.h"
#include "runtime/laws/shaft.h"
#include "runtime/maneuver.h"
#include "runtime/modal.h"
#include "runtime/probe.h"

#include <complex.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The unbalances of the model, from its disks and stations (not from the
   time-domain system: with torsion DOFs an unbalance there is an element
   coupling lateral and torsional motion, whose coupling is of second order
   in the response and so not part of this linear analysis).  ub holds
   ir->ndisks entries; returns how many carry unbalance. */
static int unbalances(const ir_model *ir, ts_unbalance *ub)
{
    int n = 0;
    for (int d = 0; d < ir->ndisks; d++) {
        const ir_disk *dk = &ir->disks[d];
        if (dk->unbalance == 0) continue;
        ub[n++] = (ts_unbalance){.dx = ir->nodes[dk->node].dof[IR_UX],
                                 .dy = ir->nodes[dk->node].dof[IR_UY],
                                 .rotor = dk->rotor,
                                 .me = dk->unbalance,
                                 .phase = dk->phase};
    }
    return n;
}

/* The response X (n) to rotor e's unbalance, with the work space of the
   solve: ab (dyn_band_size) and ipiv (n).  0, or −1 if singular. */
static int solve(const ts_system *sys, const ts_unbalance *ub, int nub, const double *speeds, int e,
                 double complex *X, double complex *ab, int *ipiv)
{
    int n = sys->n;
    double w = speeds[e];
    memset(X, 0, (size_t)n * sizeof *X);
    for (int i = 0; i < nub; i++) {
        const ts_unbalance *u = &ub[i];
        if (u->rotor != e) continue;
        double complex F = u->me * w * w * cexp(I * u->phase);
        if (u->dx >= 0) X[u->dx] += F;
        if (u->dy >= 0) X[u->dy] += -I * F;
    }
    return dyn_solve(sys, speeds, w, X, ab, ipiv);
}

int ub_response(const ts_system *sys, const double *speeds, int e, double complex *X)
{
    int n = sys->n;
    double complex *ab = malloc(dyn_band_size(sys) * sizeof *ab);
    int *ipiv = malloc((size_t)(n ? n : 1) * sizeof *ipiv);
    ts_unbalance *ub = malloc((size_t)(sys->ir->ndisks + 1) * sizeof *ub);
    int rc =
        ab && ipiv && ub ? solve(sys, ub, unbalances(sys->ir, ub), speeds, e, X, ab, ipiv) : -2;
    free(ab);
    free(ipiv);
    free(ub);
    return rc;
}

/* Rotors whose disks carry unbalance. */
static int excitations(int nrot, const ts_unbalance *ub, int nub, int *rotors)
{
    int n = 0;
    for (int r = 0; r < nrot; r++)
        for (int i = 0; i < nub; i++)
            if (ub[i].rotor == r) {
                rotors[n++] = r;
                break;
            }
    return n;
}

static const char *const cols[] = {"x_amp", "x_phase_deg", "y_amp", "y_phase_deg", "major"};
static const char *const col_units[] = {"m", "deg", "m", "deg", "m"};
static const char *const bcol_units[] = {"N", "deg", "N", "deg", "N"};
static const char *const bcols[] = {"fx_amp", "fx_phase_deg", "fy_amp", "fy_phase_deg", "f_major"};
enum { NCOLS = 5 };

static void free_names(char **names, int n)
{
    for (int i = 0; names && i < n; i++) free(names[i]);
    free(names);
}

/* "WHO.COL[ROTOR 1X]", whole, malloc'ed (NULL when out of memory). */
static char *column_name(const char *who, const char *col, const char *rotor)
{
    size_t n = strlen(who) + strlen(col) + strlen(rotor) + 8;
    char *s = malloc(n);
    if (s) snprintf(s, n, "%s.%s[%s 1X]", who, col, rotor);
    return s;
}

/* The table's columns, every name allocated, or NULL: the speed, then per
   excitation the station probes' columns, then per excitation every
   bearing's load. */
static char **column_names(const ir_model *ir, const ir_analysis *a, const int *ex, int nex,
                           int *ncols)
{
    int stations = 0;
    for (int p = 0; p < a->nprobes; p++) stations += a->probes[p].kind == IR_PROBE_STATION;
    *ncols = 2 + nex * (stations + ir->nbearings) * NCOLS;
    char **names = calloc((size_t)*ncols, sizeof *names);
    if (!names) return NULL;
    names[0] = strdup("speed_rpm");
    names[1] = strdup("speed_rad_s");
    int c = 2;
    for (int e = 0; e < nex; e++)
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            for (int k = 0; k < NCOLS; k++)
                names[c++] = column_name(a->probes[p].name, cols[k], ir->rotors[ex[e]].name);
        }
    for (int e = 0; e < nex; e++)
        for (int b = 0; b < ir->nbearings; b++)
            for (int k = 0; k < NCOLS; k++)
                names[c++] = column_name(ir->bearings[b].name, bcols[k], ir->rotors[ex[e]].name);
    for (int i = 0; i < *ncols; i++)
        if (!names[i]) {
            free_names(names, *ncols);
            return NULL;
        }
    return names;
}

/* Amplitudes, phases (deg) and the semi-major axis of the ellipse traced
   by the complex pair (x, y). */
static void pair_row(double complex x, double complex y, double *row)
{
    double rf, rb;
    modal_orbit(x, y, &rf, &rb);
    row[0] = cabs(x);
    row[1] = carg(x) * 180 / M_PI;
    row[2] = cabs(y);
    row[3] = carg(y) * 180 / M_PI;
    row[4] = rf + rb;
}

/* The response of one station: amplitudes, phases, orbit semi-major axis. */
static void station_row(const ir_model *ir, const ir_probe *p, const double complex *X, double *row)
{
    double complex x, y;
    modal_point_xy(ir, X, p->at.node, p->at.offset, &x, &y);
    pair_row(x, y, row);
}

/* The dynamic force of spring bearing b on its rotor (the `at` side),
   f = −(k + iωc − ω²m) d, d the station's motion relative to the other
   side (ground, pedestal, other rotor); coefficients that vary with speed
   at the rotors' speeds (runtime/assemble.h). */
static void spring_force(const ir_model *ir, const ir_bearing *b, const double *speeds, double w,
                         const double complex *X, double complex f[2])
{
    double complex d[2], o[2] = {0, 0};
    double c[BEARING_NCOEF];
    asm_bearing_coefs(b, speeds, c);
    modal_point_xy(ir, X, b->node_a, b->offset_a, &d[0], &d[1]);
    if (b->node_b >= 0)
        modal_point_xy(ir, X, b->node_b, b->offset_b, &o[0], &o[1]);
    else if (b->pedestal_node >= 0)
        modal_point_xy(ir, X, b->pedestal_node, 0.0, &o[0], &o[1]);
    d[0] -= o[0], d[1] -= o[1];
    for (int r = 0; r < 2; r++) {
        double complex z[2];
        for (int j = 0; j < 2; j++)
            z[j] = c[BEARING_KXX + 2 * r + j] + I * w * c[BEARING_CXX + 2 * r + j] -
                   w * w * c[BEARING_MXX + 2 * r + j];
        f[r] = -(z[0] * d[0] + z[1] * d[1]);
    }
}

/* The x, y rows at `node` of a shaft element's dynamic stiffness times its
   response: (K + K_P − ω²M + iω(αM + βK + Ω G)) X_e, its Rayleigh damping and
   spin as assembled (runtime/assemble.c), added into r. */
static void element_rows(const ir_model *ir, const ir_shaft_element *e, const double *speeds,
                         double w, const double complex *X, int node, double complex r[2])
{
    const ir_rotor *ro = &ir->rotors[e->rotor];
    double alpha = e->damp_alpha + ro->damp_alpha, beta = e->damp_beta + ro->damp_beta;
    shaft_layer ly[SHAFT_MAX_LAYERS];
    int nly = ir_element_layers(e, ly);
    double M[64], G[64], K[64], Kg[64];
    shaft_layered_lateral(ly, nly, e->length, e->theory, M, G, K);
    shaft_layered_geometric(ly, nly, e->length, e->theory, e->axial_force, e->torque, Kg);
    const ir_node *a = &ir->nodes[e->node1], *b = &ir->nodes[e->node2];
    double complex xe[8];
    for (int i = 0; i < 4; i++) {
        xe[i] = a->dof[i] >= 0 ? X[a->dof[i]] : 0;
        xe[4 + i] = b->dof[i] >= 0 ? X[b->dof[i]] : 0;
    }
    int base = node == e->node1 ? 0 : 4;
    for (int d = 0; d < 2; d++)
        for (int j = 0; j < 8; j++) {
            int at = (base + d) * 8 + j;
            double complex z = K[at] + Kg[at] - w * w * M[at] +
                               I * w * (alpha * M[at] + beta * K[at] + speeds[e->rotor] * G[at]);
            r[d] += z * xe[j];
        }
}

/* The dynamic load of a `rigid;` support b (its station's x, y are not in
   the system): what the node's balance leaves, the elements' dynamic
   forces there less rotor e's unbalance at the node and the other
   bearings' forces on it.  The node does not move, so its disks' inertia
   does not enter. */
static void support_force(const ir_model *ir, int bi, const double *speeds, int e,
                          const double complex *X, double complex f[2])
{
    const ir_bearing *b = &ir->bearings[bi];
    int n = b->node_a;
    double w = speeds[e];
    f[0] = f[1] = 0;
    for (int i = 0; i < ir->nelements; i++)
        if (ir->elements[i].node1 == n || ir->elements[i].node2 == n)
            element_rows(ir, &ir->elements[i], speeds, w, X, n, f);
    for (int d = 0; d < ir->ndisks; d++) { /* the unbalance there */
        const ir_disk *dk = &ir->disks[d];
        if (dk->node != n || dk->rotor != e || dk->unbalance == 0) continue;
        double complex F = dk->unbalance * w * w * cexp(I * dk->phase);
        f[0] -= F, f[1] -= -I * F;
    }
    for (int k = 0; k < ir->nbearings; k++) { /* other bearings at the node */
        const ir_bearing *o = &ir->bearings[k];
        if (o->rigid || (o->node_a != n && o->node_b != n)) continue;
        double complex g[2];
        spring_force(ir, o, speeds, w, X, g);
        double s = o->node_a == n ? 1 : -1;
        f[0] -= s * g[0], f[1] -= s * g[1];
    }
}

/* Bearing bi's dynamic load under rotor e's unbalance (X the response),
   amplitudes, phases and its largest magnitude over a cycle (the
   semi-major axis of the force's ellipse) into row. */
static void bearing_row(const ir_model *ir, const double *speeds, int bi, int e,
                        const double complex *X, double *row)
{
    double complex f[2];
    if (ir->bearings[bi].rigid)
        support_force(ir, bi, speeds, e, X, f);
    else
        spring_force(ir, &ir->bearings[bi], speeds, speeds[e], X, f);
    pair_row(f[0], f[1], row);
}

/* What a run needs besides the system, allocated before it starts. */
typedef struct ub_data {
    ts_unbalance *ub; /* the model's unbalances */
    int nub;
    int *ex, nex; /* the rotors that excite */
    char **names;
    int ncols;
    double *row, *speeds, *peak, *peak_at; /* largest per series (stations, then bearings) */
    double complex *X, *ab;
    int *ipiv;
    long npts;               /* speeds of the grid */
    int nstations, nseries;  /* station probes; series: (stations + bearings) × excitations */
    double *grid_W, *grid_a; /* the grid, and major at [series · npts + point] */
    ub_peak *peaks;          /* the refined resonances of the stations */
    int npeaks;
    ub_peak *bpeaks; /* the refined maxima of the bearings' loads (probe: the bearing) */
    int nbpeaks;
} ub_data;

static void data_free(ub_data *d)
{
    free(d->ub), free(d->ex), free(d->row), free(d->speeds), free(d->peak), free(d->peak_at);
    free(d->X), free(d->ab), free(d->ipiv);
    free(d->grid_W), free(d->grid_a), free(d->peaks), free(d->bpeaks);
    free_names(d->names, d->ncols);
}

/* 0, or −1 with a message; data_free either way. */
static int data_init(ub_data *d, const ir_model *ir, const ir_analysis *a, const ts_system *sys,
                     char *err, size_t errsize)
{
    memset(d, 0, sizeof *d);
    size_t n = (size_t)sys->n + 1, nab = dyn_band_size(sys);
    if (!(d->ub = malloc((size_t)(ir->ndisks + 1) * sizeof *d->ub))) goto oom;
    d->nub = unbalances(ir, d->ub);
    if (!(d->ex = malloc((size_t)(sys->nrot + 1) * sizeof *d->ex))) goto oom;
    d->nex = excitations(sys->nrot, d->ub, d->nub, d->ex);
    if (d->nex == 0) {
        snprintf(err, errsize,
                 "nothing carries an unbalance: give a disk, mass or station one "
                 "('unbalance 10 g*mm at 0 deg;')");
        return -1;
    }
    d->names = column_names(ir, a, d->ex, d->nex, &d->ncols);
    size_t nc = (size_t)d->ncols + 1;
    d->row = calloc(nc, sizeof *d->row);
    d->speeds = calloc((size_t)sys->nrot + 1, sizeof *d->speeds);
    d->peak = calloc(nc, sizeof *d->peak);
    d->peak_at = calloc(nc, sizeof *d->peak_at);
    d->X = malloc(n * sizeof *d->X);
    d->ab = malloc(nab * sizeof *d->ab);
    d->ipiv = malloc(n * sizeof *d->ipiv);
    d->npts = a->speed_values
                  ? a->speed_count
                  : (long)floor((a->speed_to - a->speed_from) / a->speed_step + 1e-9) + 1;
    for (int p = 0; p < a->nprobes; p++) d->nstations += a->probes[p].kind == IR_PROBE_STATION;
    d->nseries = d->nex * (d->nstations + ir->nbearings);
    size_t ng = (size_t)d->npts * (size_t)(d->nseries + 1);
    d->grid_W = malloc((size_t)d->npts * sizeof *d->grid_W);
    d->grid_a = malloc(ng * sizeof *d->grid_a);
    if (d->names && d->row && d->speeds && d->peak && d->peak_at && d->X && d->ab && d->ipiv &&
        d->grid_W && d->grid_a)
        return 0;
oom:
    snprintf(err, errsize, "out of memory for the unbalance response of %d DOFs", sys->n);
    return -1;
}

/* One series' value at grid point i: its largest value kept. */
static void keep(ub_data *d, int s, long i, double W, double v)
{
    if (v > d->peak[s]) d->peak[s] = v, d->peak_at[s] = W;
    d->grid_a[(size_t)s * d->npts + i] = v;
}

/* One speed W (grid point i) of the reference rotor into d->row, the grid
   and the largest values updated. */
static void speed_row(const ir_model *ir, const ir_analysis *a, const ts_system *sys, ub_data *d,
                      long i, double W)
{
    d->grid_W[i] = W;
    ir_rotor_speeds(ir, a->reference, W, d->speeds);
    d->row[0] = W * 30 / M_PI;
    d->row[1] = W;
    int c = 2, s = 0, cb = 2 + d->nex * d->nstations * NCOLS, sb = d->nex * d->nstations;
    for (int e = 0; e < d->nex; e++) {
        int ok = solve(sys, d->ub, d->nub, d->speeds, d->ex[e], d->X, d->ab, d->ipiv) == 0;
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            if (ok)
                station_row(ir, &a->probes[p], d->X, d->row + c);
            else
                for (int k = 0; k < NCOLS; k++)
                    d->row[c + k] = NAN; /* at a resonance of an undamped model */
            keep(d, s++, i, W, d->row[c + 4]);
            c += NCOLS;
        }
        for (int b = 0; b < ir->nbearings; b++) {
            if (ok)
                bearing_row(ir, d->speeds, b, d->ex[e], d->X, d->row + cb);
            else
                for (int k = 0; k < NCOLS; k++) d->row[cb + k] = NAN;
            keep(d, sb++, i, W, d->row[cb + 4]);
            cb += NCOLS;
        }
    }
}

/* --- peaks found, not sampled (runtime/peak.h) ------------------------------ */

typedef struct ub_probe_fn {
    const ir_model *ir;
    const ir_analysis *a;
    const ts_system *sys;
    ub_data *d;
    int e, probe; /* excitation (index into d->ex), probe */
    int bearing;  /* ≥ 0: the series is this bearing's load, not the probe's orbit */
    double row[NCOLS];
} ub_probe_fn;

/* The station's response (or the bearing's load) at reference speed W
   into q->row; its major. */
static double major_at(void *ctx, double W)
{
    ub_probe_fn *q = ctx;
    ir_rotor_speeds(q->ir, q->a->reference, W, q->d->speeds);
    int e = q->d->ex[q->e];
    if (solve(q->sys, q->d->ub, q->d->nub, q->d->speeds, e, q->d->X, q->d->ab, q->d->ipiv))
        return NAN;
    if (q->bearing >= 0)
        bearing_row(q->ir, q->d->speeds, q->bearing, e, q->d->X, q->row);
    else
        station_row(q->ir, &q->a->probes[q->probe], q->d->X, q->row);
    return q->row[4];
}

/* The local maxima of the grid series s refined into out (cap entries
   left), the series' largest value raised to the refined ones; how many. */
static int refine_series(ub_probe_fn *q, int s, ub_peak *out, pk_peak *pk, int cap)
{
    ub_data *d = q->d;
    int n = pk_find(major_at, q, d->grid_W, d->grid_a + (size_t)s * d->npts, (int)d->npts, pk, cap);
    for (int k = 0; k < n; k++) {
        ub_peak *u = &out[k];
        u->probe = q->bearing >= 0 ? q->bearing : q->probe, u->excitation = d->ex[q->e];
        u->pk = pk[k];
        major_at(q, pk[k].W);
        u->x_amp = q->row[0], u->x_phase = q->row[1];
        u->y_amp = q->row[2], u->y_phase = q->row[3];
        if (pk[k].a > d->peak[s]) d->peak[s] = pk[k].a, d->peak_at[s] = pk[k].W;
    }
    return n;
}

/* Every local maximum of every series refined, into d->peaks (stations)
   and d->bpeaks (bearings); the largest values raised to the refined
   ones.  0, or −1 when out of memory. */
static int refine_peaks(const ir_model *ir, const ir_analysis *a, const ts_system *sys, ub_data *d)
{
    int cap = 0;
    for (int s = 0; s < d->nseries; s++)
        for (long i = 1; i + 1 < d->npts; i++) {
            const double *g = d->grid_a + (size_t)s * d->npts;
            cap += g[i] > g[i - 1] && g[i] >= g[i + 1];
        }
    d->peaks = malloc((size_t)(cap + 1) * sizeof *d->peaks);
    d->bpeaks = malloc((size_t)(cap + 1) * sizeof *d->bpeaks);
    pk_peak *pk = malloc((size_t)(cap + 1) * sizeof *pk);
    if (!d->peaks || !d->bpeaks || !pk) return free(pk), -1;
    int s = 0;
    for (int e = 0; e < d->nex; e++)
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            ub_probe_fn q = {ir, a, sys, d, e, p, -1, {0}};
            d->npeaks += refine_series(&q, s++, d->peaks + d->npeaks, pk, cap - d->npeaks);
        }
    for (int e = 0; e < d->nex; e++)
        for (int b = 0; b < ir->nbearings; b++) {
            ub_probe_fn q = {ir, a, sys, d, e, -1, b, {0}};
            int left = cap - d->npeaks - d->nbpeaks;
            d->nbpeaks += refine_series(&q, s++, d->bpeaks + d->nbpeaks, pk, left);
        }
    free(pk);
    return 0;
}

/* Every bearing's load at the reference speed W under rotor ex's
   unbalance, as an array "bearing_loads" of the current object. */
static void write_bearing_loads(jw *w, const ir_model *ir, const ir_analysis *a,
                                const ts_system *sys, ub_data *d, int ex, double W)
{
    double row[NCOLS];
    ir_rotor_speeds(ir, a->reference, W, d->speeds);
    int ok = solve(sys, d->ub, d->nub, d->speeds, ex, d->X, d->ab, d->ipiv) == 0;
    jw_array(w, "bearing_loads");
    for (int b = 0; b < ir->nbearings; b++) {
        if (ok)
            bearing_row(ir, d->speeds, b, ex, d->X, row);
        else
            for (int k = 0; k < NCOLS; k++) row[k] = NAN;
        jw_object(w, NULL);
        jw_string(w, "bearing", ir->bearings[b].name);
        jw_number(w, "f_major_N", row[4]);
        jw_number(w, "fx_amp_N", row[0]);
        jw_number(w, "fx_phase_deg", row[1]);
        jw_number(w, "fy_amp_N", row[2]);
        jw_number(w, "fy_phase_deg", row[3]);
        jw_end(w);
    }
    jw_end(w);
}

/* A refined peak's object opened, with its speed and excitation frequency. */
static void peak_head(jw *w, const ir_model *ir, const ir_analysis *a, const ub_peak *u)
{
    double sp[IR_MAX_ROTORS];
    jw_object(w, NULL);
    jw_number(w, "reference_rpm", u->pk.W * 30 / M_PI);
    jw_number(w, "reference_rad_s", u->pk.W);
    ir_rotor_speeds(ir, a->reference, u->pk.W, sp);
    jw_number(w, "excitation_hz", fabs(sp[u->excitation]) / (2 * M_PI));
}

static void write_peak(jw *w, const ir_model *ir, const ir_analysis *a, const ts_system *sys,
                       ub_data *d, const ub_peak *u)
{
    const pk_peak *p = &u->pk;
    peak_head(w, ir, a, u);
    jw_number(w, "major_m", p->a);
    jw_number(w, "x_amp_m", u->x_amp);
    jw_number(w, "x_phase_deg", u->x_phase);
    jw_number(w, "y_amp_m", u->y_amp);
    jw_number(w, "y_phase_deg", u->y_phase);
    jw_number(w, "n1_rpm", p->n1 * 30 / M_PI);
    jw_number(w, "n2_rpm", p->n2 * 30 / M_PI);
    jw_number(w, "amplification_factor", p->af);
    if (p->band != PK_BAND_OK) jw_string(w, "band_note", pk_band_note(p->band));
    jw_bool(w, "undamped", p->band == PK_BAND_UNDAMPED);
    jw_bool(w, "critically_damped", p->af < API684_AF_CRITICAL);
    jw_int(w, "grid_point", p->grid);
    if (ir->nbearings) write_bearing_loads(w, ir, a, sys, d, u->excitation, p->W);
    jw_end(w);
}

/* A refined maximum of a bearing's load. */
static void write_load_peak(jw *w, const ir_model *ir, const ir_analysis *a, const ub_peak *u)
{
    const pk_peak *p = &u->pk;
    peak_head(w, ir, a, u);
    jw_number(w, "f_major_N", p->a);
    jw_number(w, "fx_amp_N", u->x_amp);
    jw_number(w, "fx_phase_deg", u->x_phase);
    jw_number(w, "fy_amp_N", u->y_amp);
    jw_number(w, "fy_phase_deg", u->y_phase);
    jw_int(w, "grid_point", p->grid);
    jw_end(w);
}

/* Per excitation and bearing, the largest load and its refined maxima. */
static void write_bearing_peaks(jw *w, const ir_model *ir, const ir_analysis *a, const ub_data *d)
{
    jw_array(w, "bearing_peaks");
    int s = d->nex * d->nstations;
    for (int e = 0; e < d->nex; e++)
        for (int b = 0; b < ir->nbearings; b++, s++) {
            jw_object(w, NULL);
            jw_string(w, "bearing", ir->bearings[b].name);
            jw_string(w, "excitation", ir->rotors[d->ex[e]].name);
            jw_number(w, "f_major_N", d->peak[s]);
            jw_number(w, "at_reference_rpm", d->peak_at[s] * 30 / M_PI);
            jw_array(w, "maxima");
            for (int k = 0; k < d->nbpeaks; k++)
                if (d->bpeaks[k].probe == b && d->bpeaks[k].excitation == d->ex[e])
                    write_load_peak(w, ir, a, &d->bpeaks[k]);
            jw_end(w);
            jw_end(w);
        }
    jw_end(w);
}

/* Nonlinear elements other than the unbalances' own lateral–torsional
   couplings (which this analysis replaces by their linear force). */
static int nonlinear_elements(const ir_model *ir)
{
    int n = 0;
    for (int i = 0; i < ir->nnl; i++) n += ir->nl[i].kind != LAW_UNBALANCE;
    return n;
}

static void write_summary(FILE *f, const ir_model *ir, const ir_analysis *a, const an_context *cx,
                          run_clock start, const ts_system *sys, ub_data *d)
{
    run_meta m;
    an_meta_init(&m, cx, ir, a, start);
    m.solver = "banded complex LU (LAPACK zgbsv) per speed and excitation";
    run_meta_number(&m, "from", a->speed_from, "rad/s");
    run_meta_number(&m, "to", a->speed_to, "rad/s");
    if (a->speed_values)
        run_meta_number(&m, "speeds_listed", a->speed_count, "1");
    else
        run_meta_number(&m, "step", a->speed_step, "rad/s");
    run_meta_number(&m, "peak_rel_tol", PK_REL_TOL, "");
    jw w;
    jw_init(&w, f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_string(&w, "reference_rotor", ir->rotors[a->reference].name);
    if (nonlinear_elements(ir))
        jw_string(&w, "note", "linear model: the nonlinear elements are left out");
    if (sys->man) {
        jw_string(&w, "maneuver", sys->man->man->name);
        jw_string(&w, "maneuver_note",
                  "the steady maneuver's Coriolis, stiffness and gyroscopic terms are in the "
                  "response; its constant loads (with gravity) give a static offset, apart from "
                  "it, in unbalance_static.csv");
    } else if (ir->dofset != IR_DOFS_LATERAL)
        jw_string(&w, "torsion_note",
                  "lateral and torsional motion are uncoupled in the linear response: the "
                  "unbalance's coupling is of second order, so torsion is not excited");
    jw_array(&w, "peaks");
    int s = 0;
    for (int e = 0; e < d->nex; e++)
        for (int p = 0; p < a->nprobes; p++) {
            if (a->probes[p].kind != IR_PROBE_STATION) continue;
            jw_object(&w, NULL);
            jw_string(&w, "probe", a->probes[p].name);
            jw_string(&w, "excitation", ir->rotors[d->ex[e]].name);
            jw_number(&w, "major_m", d->peak[s]);
            jw_number(&w, "at_reference_rpm", d->peak_at[s] * 30 / M_PI);
            jw_array(&w, "resonances");
            for (int k = 0; k < d->npeaks; k++)
                if (d->peaks[k].probe == p && d->peaks[k].excitation == d->ex[e])
                    write_peak(&w, ir, a, sys, d, &d->peaks[k]);
            jw_end(&w);
            jw_end(&w);
            s++;
        }
    jw_end(&w);
    write_bearing_peaks(&w, ir, a, d);
    jw_end(&w);
    jw_finish(&w);
}
/* The table and the summary, both opened before anything is written, so
   that a run puts both into place or neither; under a maneuver also the
   static offsets' table. */
typedef struct ub_files {
    tab_writer *table, *statics;
    outfile json;
    int json_open;
} ub_files;

/* --- the steady maneuver's static offset, apart from the response ---------- */

/* Whether the maneuver turns gravity in the engine frame (its rotation not
   along gravity): gravity's load is then harmonic at |ω_b|, not static. */
static int gravity_turns(const ts_system *sys)
{
    const mv_system *m = sys->man;
    if (!sys->has_gravity || m->wnorm == 0.0) return 0;
    const double *g = m->g0, *e = m->axis;
    double c[3] = {e[1] * g[2] - e[2] * g[1], e[2] * g[0] - e[0] * g[2], e[0] * g[1] - e[1] * g[0]};
    double gn = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    return sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) > 1e-12 * gn;
}

/* The static table: the speed, then x and y of every station probe. */
static tab_writer *statics_open(const char *dir, const ir_analysis *a, int nstations, char *err,
                                size_t errsize)
{
    int nc = 2 + 2 * nstations;
    char **names = calloc((size_t)nc, sizeof *names);
    const char **units = calloc((size_t)nc, sizeof *units);
    char *path = path_join(dir, "unbalance_static.csv");
    tab_writer *t = NULL;
    int ok = names && units && path && (names[0] = strdup("speed_rpm")) &&
             (names[1] = strdup("speed_rad_s"));
    for (int p = 0, c = 2; ok && p < a->nprobes; p++) {
        if (a->probes[p].kind != IR_PROBE_STATION) continue;
        for (int k = 0; ok && k < 2; k++) {
            size_t len = strlen(a->probes[p].name) + 12;
            if (!(names[c] = malloc(len)))
                ok = 0;
            else
                snprintf(names[c++], len, "%s.%s_static", a->probes[p].name, k ? "y" : "x");
        }
    }
    for (int c = 0; units && c < nc; c++) units[c] = c == 0 ? "rpm" : c == 1 ? "rad/s" : "m";
    if (!ok)
        snprintf(err, errsize, "out of memory for the result files");
    else
        t = tab_open(path, nc, (const char *const *)names, units, err, errsize);
    free_names(names, nc), free(units), free(path);
    return t;
}

/* The static offset at the speeds of d (set by speed_row) into a row of
   the static table: the speed, then each station's x, y.  0, or −1: out
   of memory. */
static int statics_row(const ir_model *ir, const ir_analysis *a, const ts_system *sys, ub_data *d,
                       double W, double *q, double *row)
{
    int rc = ts_maneuver_steady(sys, d->speeds, q);
    if (rc < 0) return -1;
    for (int i = 0; i < sys->n; i++) d->X[i] = rc ? NAN : q[i];
    row[0] = W * 30 / M_PI, row[1] = W;
    for (int p = 0, c = 2; p < a->nprobes; p++) {
        if (a->probes[p].kind != IR_PROBE_STATION) continue;
        double complex x, y;
        modal_point_xy(ir, d->X, a->probes[p].at.node, a->probes[p].at.offset, &x, &y);
        row[c++] = creal(x), row[c++] = creal(y);
    }
    return 0;
}

static int files_open(ub_files *f, const char *dir, const ub_data *d, char *err, size_t errsize)
{
    memset(f, 0, sizeof *f);
    char *csv = path_join(dir, "unbalance.csv"), *json = path_join(dir, "unbalance.json");
    const char **units = calloc((size_t)d->ncols, sizeof *units);
    int nst = 2 + d->nex * d->nstations * NCOLS; /* then the bearings' columns */
    for (int c = 0; units && c < d->ncols; c++)
        units[c] = c == 0    ? "rpm"
                   : c == 1  ? "rad/s"
                   : c < nst ? col_units[(c - 2) % NCOLS]
                             : bcol_units[(c - nst) % NCOLS];
    if (!csv || !json || !units)
        snprintf(err, errsize, "out of memory for the result files");
    else if ((f->table =
                  tab_open(csv, d->ncols, (const char *const *)d->names, units, err, errsize)) &&
             !(f->json_open = outfile_open(&f->json, json) == 0))
        snprintf(err, errsize, "cannot write %s: %s", json, io_strerror(errno));
    free(csv), free(json), free(units);
    return f->table && f->json_open ? 0 : -1;
}

/* Put both into place (ok) or discard both.  0, or −1 with a message. */
static int files_close(ub_files *f, const char *dir, int ok, char *err, size_t errsize)
{
    int rc = 0;
    if (f->table && tab_close(f->table, ok, err, errsize)) rc = -1, ok = 0;
    if (f->statics && tab_close(f->statics, ok, err, errsize)) rc = -1, ok = 0;
    if (f->json_open && outfile_close(&f->json, ok) && ok) {
        snprintf(err, errsize, "cannot write %s/unbalance.json: %s", dir, io_strerror(errno));
        rc = -1;
    }
    return rc;
}

void ub_report_free(ub_report *rep)
{
    free(rep->peaks);
    memset(rep, 0, sizeof *rep);
}

double ub_speed(const ir_analysis *a, long i)
{
    return a->speed_values ? a->speed_values[i] : a->speed_from + (double)i * a->speed_step;
}

int ub_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, char *err,
           size_t errsize)
{
    return ub_run_report(ir, a, cx, NULL, err, errsize);
}

int ub_run_report(const ir_model *ir, const ir_analysis *a, const an_context *cx, ub_report *rep,
                  char *err, size_t errsize)
{
    if (rep) memset(rep, 0, sizeof *rep);
    run_clock start = run_clock_now();
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s: %s", cx->dir,
                 io_strerror(errno));
        return -1;
    }
    ts_system sys;
    const ir_maneuver *man = ir_maneuver_of(ir, a);
    if (ts_build_maneuver(ir, man, &sys, err, errsize)) return -1;
    if (man && gravity_turns(&sys)) {
        snprintf(err, errsize,
                 "maneuver '%s' turns gravity in the engine frame (its rotation is not along "
                 "gravity), so gravity's load is harmonic at %.6g rad/s, not static: the unbalance "
                 "analysis takes a steady maneuver whose rotation is along gravity, or a model "
                 "without gravity; use a transient or a sweep",
                 man->name, sys.man->wnorm);
        ts_free(&sys);
        return -1;
    }
    ub_data d;
    ub_files f = {0};
    double *qs = man ? calloc((size_t)sys.n + 1, sizeof *qs) : NULL, *srow = NULL;
    int rc = data_init(&d, ir, a, &sys, err, errsize);
    if (rc == 0) rc = files_open(&f, cx->dir, &d, err, errsize);
    if (rc == 0 && man) {
        srow = calloc((size_t)(2 + 2 * d.nstations), sizeof *srow);
        if (!qs || !srow)
            rc = -1, snprintf(err, errsize, "out of memory for the maneuver's static offsets");
        else if (!(f.statics = statics_open(cx->dir, a, d.nstations, err, errsize)))
            rc = -1;
    }
    for (long i = 0; rc == 0 && i < d.npts; i++) {
        speed_row(ir, a, &sys, &d, i, ub_speed(a, i));
        if (tab_row(f.table, d.row))
            rc = -1, snprintf(err, errsize, "cannot write %s/unbalance.csv: %s", cx->dir,
                              io_strerror(errno));
        if (rc == 0 && man && statics_row(ir, a, &sys, &d, ub_speed(a, i), qs, srow))
            rc = -1, snprintf(err, errsize, "out of memory for the maneuver's static offsets");
        if (rc == 0 && man && tab_row(f.statics, srow))
            rc = -1, snprintf(err, errsize, "cannot write %s/unbalance_static.csv: %s", cx->dir,
                              io_strerror(errno));
    }
    free(qs), free(srow);
    if (rc == 0 && refine_peaks(ir, a, &sys, &d))
        rc = -1, snprintf(err, errsize, "out of memory refining the unbalance response's peaks");
    if (rc == 0) write_summary(f.json.f, ir, a, cx, start, &sys, &d);
    if (rc == 0 && rep) {
        rep->peaks = d.peaks, rep->npeaks = d.npeaks;
        d.peaks = NULL;
    }
    if (files_close(&f, cx->dir, rc == 0, err, errsize)) rc = -1;
    data_free(&d);
    ts_free(&sys);
    return rc;
}
