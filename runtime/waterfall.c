/*
 * waterfall.c — short-time spectra along a transient (waterfall.h).
 */
#include "runtime/waterfall.h"

#include "runtime/integ.h"
#include "runtime/base/json.h"
#include "runtime/io/npy.h"
#include "runtime/io/outfile.h"
#include "runtime/io/runinfo.h"
#include "runtime/io/table.h"
#include "runtime/probe.h"
#include "runtime/spectrum.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { DEFAULT_ORDERS = 8 }; /* default fmax: this many orders of the fastest rotor */

/* Where probe p's in-plane pair starts among its columns: a station's
   (x, y), an element's or a bearing's lateral force (f_x, f_y). */
static int pair_column(const ir_model *ir, const ir_probe *p)
{
    if (p->kind != IR_PROBE_ELEMENT) return 0;
    int o = law_output_of(law_kind_of(ir->nl[p->index].kind)->fxy);
    return o > 0 ? o : 0;
}

/* The signals of every output row (two per probe), kept in memory; and
   for a rotor that spins free, the twist φ and its rate of a recorded
   station of it: its angle and speed are its law's plus those (§9h). */
typedef struct collector {
    int nsig;
    int *col;    /* per signal: its column in a row */
    double **x;  /* per signal: samples */
    long n, cap; /* samples kept, room */
    int nr;
    int *twist_col;       /* per rotor: the column of a station's twist (its rate next), or −1 */
    double **phi, **phid; /* per such rotor: samples of φ, φ̇ */
} collector;

static int collect_row(void *ctx, const double *row, int ncols)
{
    collector *c = ctx;
    (void)ncols;
    if (c->n >= c->cap) return 1; /* sized for the run: cannot happen */
    for (int s = 0; s < c->nsig; s++) c->x[s][c->n] = row[c->col[s]];
    for (int k = 0; k < c->nr; k++)
        if (c->twist_col[k] >= 0) {
            c->phi[k][c->n] = row[c->twist_col[k]];
            c->phid[k][c->n] = row[c->twist_col[k] + 1];
        }
    c->n++;
    return 0;
}

/* The column of probe p's twist (its rate follows), or −1. */
static int twist_column(const ir_model *ir, const ir_probe *p)
{
    char name[512];
    size_t len = strlen(p->name);
    for (int k = 0; p->kind == IR_PROBE_STATION && k < probe_ncols(ir, p); k++) {
        probe_col_name(ir, p, k, name, sizeof name);
        if (strlen(name) == len + 6 && !strcmp(name + len, ".twist")) return k;
    }
    return -1;
}

/* For each free-spinning rotor, a recorded station's twist columns; −1
   (with the rotor's index in *missing) when none is recorded. */
static int spin_columns(collector *c, const ir_model *ir, const ir_analysis *a, int *missing)
{
    c->nr = ir->nrotors;
    c->twist_col = malloc((size_t)c->nr * sizeof *c->twist_col);
    c->phi = calloc((size_t)c->nr, sizeof *c->phi);
    c->phid = calloc((size_t)c->nr, sizeof *c->phid);
    if (!c->twist_col || !c->phi || !c->phid) return -2;
    for (int k = 0; k < c->nr; k++) {
        c->twist_col[k] = -1;
        if (!ir->rotors[k].spin_free) continue;
        for (int p = 0, col = 1; p < a->nprobes && c->twist_col[k] < 0; p++) {
            int tw = twist_column(ir, &a->probes[p]);
            if (tw >= 0 && a->probes[p].at.rotor == k) c->twist_col[k] = col + tw;
            col += probe_ncols(ir, &a->probes[p]);
        }
        if (c->twist_col[k] < 0) return *missing = k, -1;
        c->phi[k] = malloc((size_t)c->cap * sizeof **c->phi);
        c->phid[k] = malloc((size_t)c->cap * sizeof **c->phid);
        if (!c->phi[k] || !c->phid[k]) return -2;
    }
    return 0;
}

static void spin_free_all(collector *c)
{
    for (int k = 0; k < c->nr; k++) {
        if (c->phi) free(c->phi[k]);
        if (c->phid) free(c->phid[k]);
    }
    free(c->twist_col), free(c->phi), free(c->phid);
}

static int collector_init(collector *c, wf_result *r, const ir_model *ir, const ir_analysis *a)
{
    memset(c, 0, sizeof *c);
    int nsig = 0;
    for (int p = 0; p < a->nprobes; p++) nsig += a->probes[p].kind == IR_PROBE_SPEED ? 1 : 2;
    c->nsig = r->nsig = nsig;
    c->cap = tr_output_rows(a) + 1;
    c->col = calloc((size_t)nsig + 1, sizeof *c->col);
    c->x = calloc((size_t)nsig + 1, sizeof *c->x);
    r->sig_probe = calloc((size_t)nsig + 1, sizeof *r->sig_probe);
    r->sig_comp = calloc((size_t)nsig + 1, sizeof *r->sig_comp);
    if (!c->col || !c->x || !r->sig_probe || !r->sig_comp) return -1;
    for (int p = 0, col = 1, s = 0; p < a->nprobes; p++) {
        int speed = a->probes[p].kind == IR_PROBE_SPEED;
        for (int k = 0; k < (speed ? 1 : 2); k++, s++) {
            c->col[s] = col + (speed ? 0 : pair_column(ir, &a->probes[p]) + k);
            r->sig_probe[s] = p;
            r->sig_comp[s] = speed ? WF_SPEED : k ? WF_Y : WF_X;
            if (!(c->x[s] = malloc((size_t)c->cap * sizeof **c->x))) return -1;
        }
        col += probe_ncols(ir, &a->probes[p]);
    }
    return 0;
}

/* Segment times, speeds (a free spin's: its law's plus the twist rate at
   the centre) and the bins to keep. */
static int plan_segments(wf_result *r, const ir_model *ir, const ir_analysis *a, const collector *c,
                         long nsamples)
{
    r->dt = tr_output_interval(a);
    r->seglen = (int)floor(a->segment / r->dt + 0.5);
    r->hop = (int)fmax(1, fmin(floor(a->hop / r->dt + 0.5), (double)nsamples));
    if (r->seglen < 16 || nsamples < r->seglen) return -1;
    r->nseg = (int)((nsamples - r->seglen) / r->hop) + 1;
    r->stride = r->seglen / 2 + 1;
    r->df = 1.0 / (r->seglen * r->dt);
    r->t_mid = malloc((size_t)r->nseg * sizeof *r->t_mid);
    r->speed = malloc((size_t)r->nseg * (size_t)ir->nrotors * sizeof *r->speed);
    double *acc = malloc((size_t)ir->nrotors * sizeof *acc),
           *ang = malloc((size_t)ir->nrotors * sizeof *ang);
    int ok = r->t_mid && r->speed && acc && ang;
    double fastest = 0;
    for (int g = 0; ok && g < r->nseg; g++) {
        r->t_mid[g] = ((double)g * r->hop + 0.5 * (r->seglen - 1)) * r->dt;
        double *w = r->speed + (size_t)g * (size_t)ir->nrotors;
        ir_speeds_at(ir, r->t_mid[g], w, acc, ang);
        long i0 = (long)g * r->hop + (r->seglen - 1) / 2, i1 = (long)g * r->hop + r->seglen / 2;
        for (int k = 0; k < ir->nrotors; k++)
            if (c->twist_col[k] >= 0) w[k] += 0.5 * (c->phid[k][i0] + c->phid[k][i1]);
        for (int k = 0; k < ir->nrotors; k++) fastest = fmax(fastest, fabs(w[k]) / (2 * M_PI));
    }
    free(acc), free(ang);
    if (!ok) return -2;
    r->fmax = a->fmax > 0 ? a->fmax : fastest > 0 ? DEFAULT_ORDERS * fastest : 0.5 / r->dt;
    r->nbins = (int)fmin(r->stride, floor(r->fmax / r->df + 1e-9) + 1);
    return 0;
}

/* The angle of every rotor at every sample, from the speed laws (a free
   spin's plus its twist). */
static int rotor_angles(wf_result *r, const ir_model *ir, const collector *c)
{
    int nr = ir->nrotors;
    r->theta = calloc((size_t)nr, sizeof *r->theta);
    double *w = malloc((size_t)nr * sizeof *w), *acc = malloc((size_t)nr * sizeof *acc),
           *ang = malloc((size_t)nr * sizeof *ang);
    int ok = r->theta && w && acc && ang;
    for (int k = 0; ok && k < nr; k++)
        ok = (r->theta[k] = malloc((size_t)r->nsamples * sizeof **r->theta)) != NULL;
    for (long i = 0; ok && i < r->nsamples; i++) {
        ir_speeds_at(ir, i * r->dt, w, acc, ang);
        for (int k = 0; k < nr; k++)
            r->theta[k][i] = ang[k] + (c->twist_col[k] >= 0 ? c->phi[k][i] : 0.0);
    }
    free(w), free(acc), free(ang);
    return ok ? 0 : -1;
}

static int spectra(wf_result *r, const ir_analysis *a, char *err, size_t errsize)
{
    sp_plan *plan = sp_plan_create(r->seglen, (sp_window)a->window, err, errsize);
    if (!plan) return -1;
    r->win = malloc((size_t)r->seglen * sizeof *r->win);
    r->amp = calloc((size_t)r->nsig + 1, sizeof *r->amp);
    int ok = r->win && r->amp;
    if (ok) memcpy(r->win, sp_plan_window(plan), (size_t)r->seglen * sizeof *r->win);
    for (int s = 0; ok && s < r->nsig; s++) {
        r->amp[s] = malloc((size_t)r->nseg * (size_t)r->stride * sizeof **r->amp);
        if (!(ok = r->amp[s] != NULL)) break;
        sp_waterfall(plan, r->x[s], (int)r->nsamples, r->hop, r->amp[s], r->nseg);
    }
    sp_plan_free(plan);
    if (!ok) snprintf(err, errsize, "out of memory for the spectra");
    return ok ? 0 : -1;
}

int wf_compute(const ir_model *ir, const ir_analysis *a, int progress, wf_result *r, char *err,
               size_t errsize)
{
    memset(r, 0, sizeof *r);
    collector c;
    int rc = collector_init(&c, r, ir, a), missing = -1;
    r->x = c.x; /* the result owns the signals from here */
    r->nir = ir->nrotors;
    if (rc == 0) rc = spin_columns(&c, ir, a, &missing);
    if (rc) {
        if (missing >= 0)
            snprintf(err, errsize,
                     "rotor '%s' spins free: record a station of it, whose twist gives the "
                     "rotor's actual speed and angle for the segments and order tracks",
                     ir->rotors[missing].name);
        else
            snprintf(err, errsize, "out of memory keeping the signals");
        free(c.col);
        spin_free_all(&c);
        return -1;
    }
    rc = tr_simulate(ir, a, progress, collect_row, &c, &r->sim, err, errsize);
    free(c.col);
    r->nsamples = c.n;
    int pl = rc ? 0 : plan_segments(r, ir, a, &c, c.n);
    if (rc)
        ;
    else if (pl == -1)
        snprintf(err, errsize, "the run gave %ld samples, too few for a segment of %g s", c.n,
                 a->segment);
    else if (pl == -2 || rotor_angles(r, ir, &c))
        snprintf(err, errsize, "out of memory for the segments of %ld samples", c.n);
    else
        rc = spectra(r, a, err, errsize) ? -1 : 1;
    spin_free_all(&c);
    return rc == 1 ? 0 : -1;
}

void wf_result_free(wf_result *r)
{
    for (int s = 0; r->amp && s < r->nsig; s++) free(r->amp[s]);
    for (int s = 0; r->x && s < r->nsig; s++) free(r->x[s]);
    for (int k = 0; r->theta && k < r->nir; k++) free(r->theta[k]);
    free(r->amp), free(r->x), free(r->theta), free(r->win);
    free(r->sig_probe), free(r->sig_comp), free(r->t_mid), free(r->speed);
    memset(r, 0, sizeof *r);
}

double wf_order_amplitude(const wf_result *r, int s, int g, int k, double order)
{
    long i0 = (long)g * r->hop;
    int n = r->seglen;
    const double *x = r->x[s] + i0, *th = r->theta[k] + i0, *w = r->win;
    double cycles = fabs(order * (th[n - 1] - th[0])) / (2 * M_PI);
    if (!(cycles >= 2)) return NAN;
    double mean = 0, re = 0, im = 0, sw = 0;
    for (int i = 0; i < n; i++) mean += x[i];
    mean /= n;
    for (int i = 0; i < n; i++) {
        double phase = order * th[i];
        re += w[i] * (x[i] - mean) * cos(phase);
        im -= w[i] * (x[i] - mean) * sin(phase);
        sw += w[i];
    }
    return 2 * hypot(re, im) / sw;
}

/* --- files ----------------------------------------------------------------- */

/* Names: t_s, <ROTOR>_rpm per rotor, then `tail`. */
typedef struct names {
    char **v;
    int n;
} names;

/* Add a name taken over (malloc'ed; NULL: out of memory). */
static int names_take(names *nm, char *s)
{
    char **v = s ? realloc(nm->v, (size_t)(nm->n + 1) * sizeof *v) : NULL;
    if (!v) return free(s), -1;
    nm->v = v;
    nm->v[nm->n++] = s;
    return 0;
}

static int names_add(names *nm, const char *s)
{
    return names_take(nm, strdup(s));
}

static void names_free(names *nm)
{
    for (int i = 0; i < nm->n; i++) free(nm->v[i]);
    free(nm->v);
}

static int names_lead(names *nm, const ir_model *ir)
{
    int rc = names_add(nm, "t_s");
    for (int k = 0; k < ir->nrotors; k++)
        rc |= names_take(nm, tab_name("%s_rpm", ir->rotors[k].name));
    return rc;
}

static int is_force(const ir_analysis *a, const wf_result *r, int s)
{
    int kind = a->probes[r->sig_probe[s]].kind;
    return kind != IR_PROBE_STATION && kind != IR_PROBE_SPEED;
}

/* After the probe's name: ".x" or ".y", a force's ".fx" or ".fy", a speed's ".speed". */
static const char *signal_suffix(const ir_analysis *a, const wf_result *r, int s)
{
    int comp = r->sig_comp[s];
    if (comp == WF_SPEED) return ".speed";
    if (is_force(a, r, s)) return comp == WF_Y ? ".fy" : ".fx";
    return comp == WF_Y ? ".y" : ".x";
}

/* The signal's column name (malloc'ed; NULL: out of memory). */
static char *signal_name(const ir_analysis *a, const wf_result *r, int s)
{
    return tab_name("%s%s", a->probes[r->sig_probe[s]].name, signal_suffix(a, r, s));
}

static int lead_values(const wf_result *r, const ir_model *ir, int g, double *v)
{
    v[0] = r->t_mid[g];
    for (int k = 0; k < ir->nrotors; k++)
        v[1 + k] = r->speed[(size_t)g * (size_t)ir->nrotors + (size_t)k] * 30 / M_PI;
    return 1 + ir->nrotors;
}

static int waterfall_names(names *nm, const ir_model *ir, const ir_analysis *a, const wf_result *r)
{
    int rc = names_lead(nm, ir) | names_add(nm, "f_Hz");
    rc |= names_take(nm, tab_name("order_%s", ir->rotors[a->reference].name));
    for (int s = 0; s < r->nsig; s++) rc |= names_take(nm, signal_name(a, r, s));
    return rc;
}

/* Whether rotor k turns in some segment (a run-down ends at rest). */
static int turns(const wf_result *r, const ir_model *ir, int k)
{
    for (int g = 0; g < r->nseg; g++)
        if (r->speed[(size_t)g * (size_t)ir->nrotors + (size_t)k] != 0) return 1;
    return 0;
}

static int track_names(names *nm, const ir_model *ir, const ir_analysis *a, const wf_result *r)
{
    int rc = names_lead(nm, ir);
    for (int k = 0; k < ir->nrotors; k++)
        for (int s = 0; turns(r, ir, k) && s < r->nsig; s++) {
            char *sig = signal_name(a, r, s);
            rc |= names_take(nm, sig ? tab_name("%s@1X_%s", sig, ir->rotors[k].name) : NULL);
            free(sig);
        }
    return rc;
}

/* The unit of column c named name: time, the rotors' speeds, then the
   frequency and the order (waterfall.csv), then amplitudes. */
static const char *column_unit(const char *name, int c, const ir_model *ir)
{
    const char *dot = strrchr(name, '.');
    return c == 0                                              ? "s"
           : c <= ir->nrotors                                  ? "rpm"
           : !strcmp(name, "f_Hz")                             ? "Hz"
           : !strncmp(name, "order_", 6) && !strchr(name, '.') ? "-"
           : dot && dot[1] == 'f'                              ? "N" /* ".fx", ".fy@1X_R" */
           : dot && !strncmp(dot, ".speed", 6)                 ? "rad/s"
                                                               : "m";
}

/* The folder's files, all opened before any is written, so that a run puts
   them all into place or none. */
typedef struct wf_files {
    tab_writer *table, *tracks;
    npy_stream *npy;
    int table_cols, track_cols;
    double *v; /* a row of either table */
    outfile json;
    int json_open;
} wf_files;

/* dir/file with the columns that fill() names (their count in *ncols).
   NULL with a message. */
static tab_writer *open_table(const char *dir, const char *file,
                              int (*fill)(names *, const ir_model *, const ir_analysis *,
                                          const wf_result *),
                              const ir_model *ir, const ir_analysis *a, const wf_result *r,
                              int *ncols, char *err, size_t errsize)
{
    names nm = {0};
    char *path = fill(&nm, ir, a, r) == 0 ? path_join(dir, file) : NULL;
    const char **units = path ? calloc((size_t)nm.n, sizeof *units) : NULL;
    for (int c = 0; units && c < nm.n; c++) units[c] = column_unit(nm.v[c], c, ir);
    tab_writer *t =
        units ? tab_open(path, nm.n, (const char *const *)nm.v, units, err, errsize) : NULL;
    if (!units) snprintf(err, errsize, "out of memory for %s", file);
    free(units);
    *ncols = nm.n;
    free(path);
    names_free(&nm);
    return t;
}

static int files_open(wf_files *f, const char *dir, const ir_model *ir, const ir_analysis *a,
                      const wf_result *r, char *err, size_t errsize)
{
    memset(f, 0, sizeof *f);
    f->table =
        open_table(dir, "waterfall.csv", waterfall_names, ir, a, r, &f->table_cols, err, errsize);
    f->tracks = f->table ? open_table(dir, "tracks.csv", track_names, ir, a, r, &f->track_cols, err,
                                      errsize)
                         : NULL;
    if (!f->tracks) return -1;
    char *npy = path_join(dir, "waterfall.npy"), *json = path_join(dir, "waterfall.json");
    int n = f->table_cols > f->track_cols ? f->table_cols : f->track_cols;
    if (!npy || !json || !(f->v = malloc((size_t)n * sizeof *f->v)))
        snprintf(err, errsize, "out of memory for the result files");
    else if ((f->npy = npy_stream_open(npy, f->table_cols, err, errsize)) &&
             !(f->json_open = outfile_open(&f->json, json) == 0))
        snprintf(err, errsize, "cannot write %s: %s", json, io_strerror(errno));
    free(npy), free(json);
    return f->json_open ? 0 : -1;
}

/* Put them all into place (ok) or discard them all.  0, or −1 with a message. */
static int files_close(wf_files *f, const char *dir, int ok, char *err, size_t errsize)
{
    int rc = 0;
    if (f->table && tab_close(f->table, ok, err, errsize)) rc = -1, ok = 0;
    if (f->npy && npy_stream_close(f->npy, ok, err, errsize)) rc = -1, ok = 0;
    if (f->tracks && tab_close(f->tracks, ok, err, errsize)) rc = -1, ok = 0;
    if (f->json_open && outfile_close(&f->json, ok) && ok) {
        snprintf(err, errsize, "cannot write %s/waterfall.json: %s", dir, io_strerror(errno));
        rc = -1;
    }
    free(f->v);
    return rc;
}

static int write_waterfall(wf_files *f, const char *dir, const ir_model *ir, const ir_analysis *a,
                           const wf_result *r, char *err, size_t errsize)
{
    double *v = f->v;
    int ok = 1;
    for (int g = 0; ok && g < r->nseg; g++) {
        int c = lead_values(r, ir, g, v);
        double fref = fabs(v[1 + a->reference]) / 60;
        for (int b = 0; ok && b < r->nbins; b++) {
            v[c] = b * r->df;
            v[c + 1] = fref > 0 ? v[c] / fref : NAN;
            for (int s = 0; s < r->nsig; s++)
                v[c + 2 + s] = r->amp[s][(size_t)g * (size_t)r->stride + (size_t)b];
            ok = tab_row(f->table, v) == 0 && npy_stream_rows(f->npy, v, 1) == 0;
        }
    }
    if (ok) return 0;
    snprintf(err, errsize, "cannot write the waterfall into %s: %s", dir, io_strerror(errno));
    return -1;
}

static int write_tracks(wf_files *f, const char *dir, const ir_model *ir, const wf_result *r,
                        char *err, size_t errsize)
{
    double *v = f->v;
    int ok = 1;
    for (int g = 0; ok && g < r->nseg; g++) {
        int c = lead_values(r, ir, g, v);
        for (int k = 0; k < ir->nrotors; k++)
            for (int s = 0; turns(r, ir, k) && s < r->nsig; s++)
                v[c++] = wf_order_amplitude(r, s, g, k, 1.0);
        ok = tab_row(f->tracks, v) == 0;
    }
    if (ok) return 0;
    snprintf(err, errsize, "cannot write %s/tracks.csv: %s", dir, io_strerror(errno));
    return -1;
}

/* The largest line of signal s: amplitude, segment and bin. */
static void strongest(const wf_result *r, int s, double *amp, int *seg, int *bin)
{
    *amp = -1, *seg = 0, *bin = 0;
    for (int g = 0; g < r->nseg; g++)
        for (int b = 1; b < r->nbins; b++) {
            double x = r->amp[s][(size_t)g * (size_t)r->stride + (size_t)b];
            if (x > *amp) *amp = x, *seg = g, *bin = b;
        }
}

static void write_summary(FILE *f, const ir_model *ir, const ir_analysis *a, const an_context *cx,
                          run_clock start, const wf_result *r)
{
    run_meta m;
    an_meta_init(&m, cx, ir, a, start);
    run_meta_number(&m, "step", a->step, "s");
    run_meta_number(&m, "duration", a->duration, "s");
    run_meta_number(&m, "segment", r->seglen * r->dt, "s");
    run_meta_number(&m, "hop", r->hop * r->dt, "s");
    run_meta_text(&m, "window", ir_window_name(a->window));
    integ_describe(a, &m);
    jw w;
    jw_init(&w, f);
    jw_object(&w, NULL);
    run_meta_write(&w, &m);
    jw_int(&w, "segments", r->nseg);
    jw_int(&w, "samples_per_segment", r->seglen);
    jw_number(&w, "sample_interval_s", r->dt);
    jw_number(&w, "resolution_hz", r->df);
    jw_number(&w, "fmax_hz", (r->nbins - 1) * r->df);
    jw_int(&w, "steps", r->sim.steps);
    jw_array(&w, "signals");
    for (int s = 0; s < r->nsig; s++) {
        double amp;
        int g, b;
        strongest(r, s, &amp, &g, &b);
        jw_object(&w, NULL);
        int force = is_force(a, r, s), speed = r->sig_comp[s] == WF_SPEED;
        jw_string_parts(&w, "name", a->probes[r->sig_probe[s]].name, signal_suffix(a, r, s));
        jw_number(&w,
                  speed   ? "largest_amplitude_rad_s"
                  : force ? "largest_amplitude_n"
                          : "largest_amplitude_m",
                  amp);
        jw_number(&w, "at_freq_hz", b * r->df);
        jw_number(&w, "at_t_s", r->t_mid[g]);
        jw_number(&w, "at_reference_rpm",
                  r->speed[(size_t)g * (size_t)ir->nrotors + (size_t)a->reference] * 30 / M_PI);
        jw_end(&w);
    }
    jw_end(&w);
    jw_end(&w);
    jw_finish(&w);
}

int wf_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, wf_result *r, char *err,
           size_t errsize)
{
    run_clock start = run_clock_now();
    memset(r, 0, sizeof *r); /* freed by the caller whatever happens */
    if (make_dirs(cx->dir) != 0) {
        snprintf(err, errsize, "cannot create the results folder %s: %s", cx->dir,
                 io_strerror(errno));
        return -1;
    }
    if (wf_compute(ir, a, cx->progress, r, err, errsize)) return -1;
    wf_files f;
    int rc = files_open(&f, cx->dir, ir, a, r, err, errsize);
    if (rc == 0) rc = write_waterfall(&f, cx->dir, ir, a, r, err, errsize);
    if (rc == 0) rc = write_tracks(&f, cx->dir, ir, r, err, errsize);
    if (rc == 0) write_summary(f.json.f, ir, a, cx, start, r);
    if (files_close(&f, cx->dir, rc == 0, err, errsize)) rc = -1;
    return rc;
}
