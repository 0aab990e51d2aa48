/*
 * simulation.c — the interpreter's analyses and integrations as the
 * drivers see them (simulation.h).
 */
#include "runtime/simulation.h"

#include "runtime/base/units.h"
#include "runtime/io/runwarn.h"
#include "runtime/drive/layout.h"
#include "runtime/laws/rub.h"
#include "runtime/probe.h"
#include "runtime/spectrum.h"
#include "runtime/transient.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ORDER IR_MEASURE: the drivers' measures are the IR's. */
_Static_assert((int)DV_RMS == (int)IR_MEASURE_RMS && (int)DV_PP == (int)IR_MEASURE_PP &&
                   (int)DV_MAXFORCE == (int)IR_MEASURE_MAXFORCE &&
                   (int)DV_POINCARE == (int)IR_MEASURE_POINCARE &&
                   (int)DV_SPECTRUM == (int)IR_MEASURE_SPECTRUM,
               "dv_measure_kind follows ir_measure_kind");
_Static_assert((int)DV_MAX_PROBE_COLS >= (int)PROBE_MAX_COLS, "a probe's values fit");

static int probe_kind(const ir_model *ir, const ir_probe *p)
{
    if (p->kind == IR_PROBE_STATION) return DV_PROBE_STATION;
    if (p->kind == IR_PROBE_SPEED) return DV_PROBE_SIGNAL;
    if (p->kind == IR_PROBE_ELEMENT && law_kind_of(ir->nl[p->index].kind)->normal_force)
        return DV_PROBE_NORMAL;
    return DV_PROBE_FORCE; /* a bearing, or an element whose outputs start with (f_x, f_y) */
}

void sim_excitation(const ir_model *ir, double *order, double *fixed_w, double *contact_w)
{
    *fixed_w = *contact_w = 0;
    for (int r = 0; r < ir->nrotors; r++) order[r] = 0;
    for (int i = 0; i < ir->ndisks; i++)
        if (ir->disks[i].unbalance != 0 && ir->disks[i].rotor >= 0)
            order[ir->disks[i].rotor] = fmax(order[ir->disks[i].rotor], 1);
    for (int i = 0; i < ir->nforces; i++) {
        const ir_force *f = &ir->forces[i];
        int r = f->at.rotor;
        if (f->blades > 0 && r >= 0) {
            int k = 0;
            for (int j = 0; j < 3; j++)
                if (f->harm[j] != 0) k = j + 1;
            order[r] = fmax(order[r], k ? (double)f->blades * k : 1);
        } else if (f->misalign && r >= 0) {
            order[r] = fmax(order[r], 2);
        } else if (!f->steady) {
            *fixed_w = fmax(*fixed_w, fabs(f->omega));
        }
    }
    for (int i = 0; i < ir->nnl; i++) {
        const ir_element *e = &ir->nl[i];
        int ip = law_param_of(law_kind_of(e->kind)->stiffness), r = e->at.rotor;
        double m = r >= 0 ? ir->rotors[r].mass : 0;
        if (ip >= 0 && m > 0 && e->param[ip] > 0)
            *contact_w = fmax(*contact_w, sqrt(e->param[ip] / m));
    }
}

enum { RUB_STATION_BYTES = 160 };

/* The rubs on a fixed stator, their stations and geometry (dv_analysis.rub_*). */
static int rubs_init(sim_analysis *s, const ir_model *ir)
{
    int n = 0;
    for (int i = 0; i < ir->nnl; i++)
        if (ir->nl[i].kind == LAW_RUB || ir->nl[i].kind == LAW_RUB_TORSION) n++;
    s->rub_names = calloc((size_t)n + 1, sizeof *s->rub_names);
    s->rub_stations = calloc((size_t)n + 1, sizeof *s->rub_stations);
    s->rub_text = calloc((size_t)n + 1, RUB_STATION_BYTES);
    s->rub_geom = calloc(3 * (size_t)n + 1, sizeof *s->rub_geom);
    s->rub_elements = calloc((size_t)n + 1, sizeof *s->rub_elements);
    if (!s->rub_names || !s->rub_stations || !s->rub_text || !s->rub_geom || !s->rub_elements)
        return -1;
    int k = 0;
    for (int i = 0; i < ir->nnl; i++) {
        const ir_element *e = &ir->nl[i];
        if (e->kind != LAW_RUB && e->kind != LAW_RUB_TORSION) continue;
        char *st = s->rub_text + (size_t)k * RUB_STATION_BYTES;
        for (int j = 0; j < ir->nstations && !st[0]; j++) {
            const ir_station *p = &ir->stations[j];
            if (p->rotor == e->at.rotor && p->node == e->at.node && p->offset == e->at.offset)
                snprintf(st, RUB_STATION_BYTES, "%s.%s", ir->rotors[p->rotor].name, p->name);
        }
        s->rub_names[k] = e->name, s->rub_stations[k] = st, s->rub_elements[k] = i;
        s->rub_geom[3 * k] = e->param[RUB_CLEARANCE];
        s->rub_geom[3 * k + 1] = e->param[RUB_STATOR_X];
        s->rub_geom[3 * k + 2] = e->param[RUB_STATOR_Y];
        k++;
    }
    s->a.nrubs = n;
    s->a.rub_names = s->rub_names, s->a.rub_stations = s->rub_stations;
    s->a.rub_elements = s->rub_elements, s->a.rub_geom = s->rub_geom;
    return 0;
}

/* The rotors' speeds at t = 0, where the reduction's harmonic error is
   taken (w: IR_MAX_ROTORS entries); 0, or −1 for more rotors (the checker
   refuses them). */
static int stats_speeds(const ir_model *ir, double *w)
{
    double al[IR_MAX_ROTORS], th[IR_MAX_ROTORS];
    if (ir->nrotors > IR_MAX_ROTORS) return -1;
    ir_speeds_at(ir, 0.0, w, al, th);
    return 0;
}

/* A reduced sweep's block: the model as declared, reduced as its points
   are (a model the reduction refuses leaves none: its points say why). */
static void declared_reduction(sim_analysis *s, const ir_model *ir, const ir_analysis *a)
{
    ts_system full, red;
    rd_basis b;
    char err[256];
    if (ts_build_maneuver(ir, ir_maneuver_of(ir, a), &full, err, sizeof err)) return;
    if (rd_build(&full, a->reduce, a->reduce_modes, &red, &b, err, sizeof err) == 0) {
        sim_reduction_stats(ir, &full, &red, &b, &s->reduction);
        s->a.reduction = &s->reduction;
        double w[IR_MAX_ROTORS];
        if (stats_speeds(ir, w) == 0) /* a point where this model is takes it (rd_build_like) */
            rd_remember_harmonic(&b, full.nrot, w, s->reduction.reduce_harmonic_error);
        s->declared = b, s->has_declared = 1; /* the points' basis, if theirs is the same */
        ts_free(&red);
    }
    ts_free(&full);
}

/* The events a transient's timeline runs: all but the folded records. */
static int sim_timeline_events(const ir_model *ir)
{
    int n = 0;
    for (int i = 0; i < ir->nevents; i++) n += !ir->events[i].folded;
    return n;
}

/* The timed speed and maneuver changes folded into the laws this analysis
   runs (the maneuver's only if it flies it), as dv_analysis.laws. */
static int laws_init(sim_analysis *s, const ir_model *ir, const ir_analysis *a)
{
    s->laws = calloc((size_t)ir->nevents + 1, sizeof *s->laws);
    if (!s->laws) return -1;
    int n = 0;
    for (int i = 0; i < ir->nevents; i++) {
        const ir_event *e = &ir->events[i];
        if (!e->folded || (e->target == IR_EVENT_MANEUVER && e->index != a->maneuver)) continue;
        s->laws[n++] = (dv_law){.slot = e->target == IR_EVENT_SPEED ? e->index : ir->nrotors,
                                .t = e->t,
                                .over = e->dur,
                                .from = e->from,
                                .to = e->value};
    }
    s->a.nlaws = n, s->a.laws = s->laws;
    return 0;
}

/* The analysis as plain data; declare: with a reduced sweep's block of the
   model as declared (a sweep point's own job leaves it out: only the
   sweep's summary writes it, and it costs a reduction). */
static int analysis_init(sim_analysis *s, const ir_model *ir, const ir_analysis *a, int declare)
{
    memset(s, 0, sizeof *s);
    int np = a->nprobes;
    s->kind = calloc((size_t)np + 1, sizeof *s->kind);
    s->ncols = calloc((size_t)np + 1, sizeof *s->ncols);
    s->xy = calloc((size_t)np + 1, sizeof *s->xy);
    s->names = calloc((size_t)np + 1, sizeof *s->names);
    s->measures = calloc((size_t)a->nmeasures + 1, sizeof *s->measures);
    s->exc_order = calloc((size_t)ir->nrotors + 1, sizeof *s->exc_order);
    s->rotor_names = calloc((size_t)ir->nrotors + 1, sizeof *s->rotor_names);
    int ncols = 0;
    if (!s->kind || !s->ncols || !s->xy || !s->names || !s->measures || !s->exc_order ||
        !s->rotor_names || !(s->units = tr_column_units(ir, a)) ||
        tr_columns(ir, a, &s->cols, &ncols))
        return -1;
    unit_dim vd = {a->vary_dim[0], a->vary_dim[1], a->vary_dim[2], a->vary_dim[3]};
    if (vd.m == 0 && vd.kg == 0 && vd.s == 0 && vd.rad == 0)
        snprintf(s->vary_si_unit, sizeof s->vary_si_unit, "-");
    else
        dim_format(vd, s->vary_si_unit, sizeof s->vary_si_unit);
    double fixed_w, contact_w;
    sim_excitation(ir, s->exc_order, &fixed_w, &contact_w);
    for (int r = 0; r < ir->nrotors; r++) s->rotor_names[r] = ir->rotors[r].name;
    for (int p = 0; p < np; p++) {
        s->kind[p] = probe_kind(ir, &a->probes[p]);
        s->ncols[p] = probe_ncols(ir, &a->probes[p]);
        s->xy[p] = a->probes[p].kind == IR_PROBE_ELEMENT
                       ? law_output_of(law_kind_of(ir->nl[a->probes[p].index].kind)->fxy)
                       : 0;
        if (s->xy[p] < 0) s->xy[p] = 0; /* the outputs start with (f_x, f_y) */
        s->names[p] = a->probes[p].name;
    }
    for (int m = 0; m < a->nmeasures; m++)
        s->measures[m] =
            (dv_measure){.kind = (int)a->measures[m].kind, .probe = a->measures[m].probe};
    int sweep = a->kind == IR_ANALYSIS_SWEEP || a->kind == IR_ANALYSIS_BIFURCATION;
    s->a = (dv_analysis){.kind = a->kind == IR_ANALYSIS_BIFURCATION ? DV_BIFURCATION
                                 : sweep                            ? DV_SWEEP
                                                                    : DV_TRANSIENT,
                         .name = ir_analysis_name(a->kind),
                         .line = a->src.line,
                         .solver = ir_method_name(a->method),
                         .maneuver = a->maneuver >= 0 ? ir->maneuvers[a->maneuver].name : NULL,
                         .dense = a->method == IR_DP54,
                         .duration = a->duration,
                         .step = a->step,
                         .sample = a->sample,
                         .every = a->every,
                         .beta = a->beta,
                         .gamma = a->gamma,
                         .rtol = a->rtol,
                         .atol = a->atol,
                         .nprobes = np,
                         .probe_kind = s->kind,
                         .probe_ncols = s->ncols,
                         .probe_xy = s->xy,
                         .probe_names = s->names,
                         .ncols = ncols,
                         .cols = (const char *const *)s->cols,
                         .col_units = s->units,
                         .vary_si_unit = s->vary_si_unit,
                         .vary = a->vary ? a->vary : "",
                         .vary_unit = a->vary_unit,
                         .vary_from = a->vary_from,
                         .vary_to = a->vary_to,
                         .vary_step = a->vary_step,
                         .vary_unit_factor = a->vary_unit_factor,
                         .vary_count = a->vary_count,
                         .vary_values = a->vary_values,
                         .settle_rev = a->settle_rev,
                         .keep_rev = a->keep_rev,
                         .rev_rotor = a->rev_rotor,
                         .rev_rotor_name = ir->rotors[a->rev_rotor].name,
                         .steps_per_rev = a->steps_per_rev,
                         .nmeasures = a->nmeasures,
                         .measures = s->measures,
                         .nrotors = ir->nrotors,
                         .rotor_names = s->rotor_names,
                         .exc_order = s->exc_order,
                         .exc_fixed_w = fixed_w,
                         .contact_w = contact_w,
                         .nevents = sim_timeline_events(ir),
                         .ntriggers = ir->ntriggers,
                         .reduced = a->reduce != 0};
    if (declare && sweep && a->reduce) declared_reduction(s, ir, a);
    if (a->kind == IR_ANALYSIS_TRANSIENT && laws_init(s, ir, a)) return -1;
    return rubs_init(s, ir);
}

int sim_analysis_init(sim_analysis *s, const ir_model *ir, const ir_analysis *a)
{
    return analysis_init(s, ir, a, 1);
}

void sim_analysis_free(sim_analysis *s)
{
    free(s->kind), free(s->ncols), free(s->xy), free(s->names), free(s->measures);
    free(s->exc_order), free((void *)s->rotor_names);
    free((void *)s->rub_names), free((void *)s->rub_stations), free(s->rub_text), free(s->rub_geom);
    free(s->rub_elements), free(s->laws);
    if (s->has_declared) rd_free(&s->declared);
    tr_columns_free(s->cols, s->a.ncols);
    free((void *)s->units);
    memset(s, 0, sizeof *s);
}

/* --- the integration --------------------------------------------------------- */

/* The DOFs the probes read (rd_flag_probes). */
static int watch_probes(sim_run *s)
{
    unsigned char *f = calloc((size_t)s->sys.n + 1, 1);
    if (!f) return -1;
    rd_flag_probes(s->ir, s->a, f);
    int rc = rd_watch(&s->rb, f);
    free(f);
    return rc;
}

/* The reduced system and its error estimates (runtime/reduce.h). */
static int sim_reduce(sim_run *s, char *err, size_t errsize)
{
    const ir_model *ir = s->ir;
    if (rd_build_like(&s->sys, s->a->reduce, s->a->reduce_modes, s->like, &s->red, &s->rb, err,
                      errsize))
        return -1;
    s->reduced = 1;
    if (watch_probes(s)) return snprintf(err, errsize, "out of memory"), -1;
    sim_reduction_stats(ir, &s->sys, &s->red, &s->rb, &s->rstats);
    return 0;
}

void sim_reduction_stats(const ir_model *ir, const ts_system *full, const ts_system *red,
                         const rd_basis *b, dv_stats *r)
{
    snprintf(r->reduce_method, sizeof r->reduce_method, "%s",
             b->method == IR_REDUCE_CB ? "craig_bampton" : "modes");
    r->reduce_nb = b->nb, r->reduce_nm = b->nm, r->reduce_asked = b->asked, r->reduce_n = b->n;
    r->reduce_w_kept = b->nm > 0 ? b->w_modes[b->nm - 1] : 0;
    r->reduce_w_next = b->w_next;
    r->reduce_static_residual = b->static_residual;
    double order[IR_MAX_ROTORS], fixed_w, contact_w, w[IR_MAX_ROTORS];
    if (stats_speeds(ir, w)) return; /* the checker refuses more */
    sim_excitation(ir, order, &fixed_w, &contact_w);
    double we = fixed_w;
    for (int k = 0; k < ir->nrotors; k++) we = fmax(we, order[k] * ir_rotor_peak_speed(ir, k));
    r->reduce_w_excite = we, r->reduce_w_contact = contact_w;
    r->reduce_harmonic_error = rd_harmonic_error(full, red, b, w);
}

static int sim_start(void *ctx, double h, char *err, size_t errsize)
{
    sim_run *s = ctx;
    if (!s->built) {
        if (ts_build_maneuver(s->ir, ir_maneuver_of(s->ir, s->a), &s->sys, err, errsize)) return -1;
        s->built = 1;
        /* a transient runs the model's events; steady states ignore them */
        s->sys.ev.on =
            (s->sys.ev.nact > 0 || s->sys.ev.nsw > 0) && s->a->kind == IR_ANALYSIS_TRANSIENT;
        if (s->a->reduce && sim_reduce(s, err, errsize)) return -1;
    }
    ts_system *sys = s->reduced ? &s->red : &s->sys;
    double *q0 = calloc((size_t)sys->n + 1, sizeof *q0);
    if (!q0) return snprintf(err, errsize, "out of memory"), -1;
    if (integ_static_start(sys, q0) && s->warnings) {
        if (sys->static_why[0])
            rwarn_add(s->warnings, "start-at-zero", RWARN_START_AT_ZERO_WHY, sys->static_why);
        else
            rwarn_add(s->warnings, "start-at-zero", "%s", RWARN_START_AT_ZERO);
    }
    integ_settings st = integ_from_analysis(s->a, h);
    int rc = integ_init(&s->g, sys, &st, q0, NULL, 0.0, err, errsize);
    free(q0);
    s->started = rc == 0;
    return rc;
}

static int sim_step(void *ctx, double t_limit, char *err, size_t errsize)
{
    sim_run *s = ctx;
    return integ_step(&s->g, t_limit, err, errsize);
}

static double sim_time(void *ctx)
{
    sim_run *s = ctx;
    return integ_time(&s->g);
}

static void sim_sample(void *ctx, double t)
{
    sim_run *s = ctx;
    integ_sample(&s->g, t);
    if (s->reduced) { /* the physical motion at the probes' DOFs, q = T p */
        double *x = s->rb.scratch, *y = x + s->rb.n, *z = y + s->rb.n;
        rd_recover_rows(&s->rb, s->g.qs, x), rd_recover_rows(&s->rb, s->g.vs, y);
        if (s->g.a_sample) rd_recover_rows(&s->rb, s->g.a_sample, z);
    }
}

static void sim_probe(void *ctx, int p, double *vals)
{
    sim_run *s = ctx;
    /* the acceleration of the sample: a step's end, or inside the step */
    const double *q = s->g.qs, *v = s->g.vs, *a = s->g.a_sample;
    if (s->reduced) { /* recovered by sim_sample */
        double *x = s->rb.scratch, *y = x + s->rb.n, *z = y + s->rb.n;
        q = x, v = y, a = a ? z : NULL;
    }
    probe_values(&s->sys, &s->a->probes[p], q, v, a, s->g.w, s->g.out, vals);
}

static void sim_stats(void *ctx, dv_stats *out)
{
    sim_run *s = ctx;
    long st[5];
    integ_stats(&s->g, st);
    *out = (dv_stats){.steps = st[0],
                      .rejected = st[1],
                      .newton_iterations = st[2],
                      .max_iterations = (int)st[3],
                      .factorisations = st[4],
                      .beyond_samples = s->g.beyond_samples,
                      .beyond_t = s->g.beyond_t,
                      .events = s->g.method == IR_NEWMARK ? s->g.nm.stats.events : 0,
                      .split_steps = s->g.method == IR_NEWMARK ? s->g.nm.stats.split_steps : 0,
                      .triggers = s->g.method == IR_NEWMARK ? s->g.nm.stats.triggers
                                                            : s->g.rk.core.stats.triggers,
                      .trigger_t = s->g.method == IR_NEWMARK ? s->g.nm.stats.trigger_t
                                                             : s->g.rk.core.stats.trigger_t};
    const ev_timeline *ev = &s->sys.ev; /* the laws triggers switched */
    for (int k = 0; ev->sw && k < ev->nsw && out->nswitched < DV_MAX_SWITCHED; k++)
        if (ev->sw_started[k])
            out->switched[out->nswitched++] = (dv_law){.slot = ev->sw[k].slot,
                                                       .when = 1,
                                                       .t = ev->sw_line[k].t0,
                                                       .over = ev->sw_line[k].dur,
                                                       .from = ev->sw_line[k].v0,
                                                       .to = ev->sw_line[k].v1};
    if (s->reduced) { /* the reduction's block (sim_reduce) */
        dv_stats *r = &s->rstats;
        memcpy(out->reduce_method, r->reduce_method, sizeof out->reduce_method);
        out->reduce_nb = r->reduce_nb, out->reduce_nm = r->reduce_nm;
        out->reduce_asked = r->reduce_asked, out->reduce_n = r->reduce_n;
        out->reduce_w_kept = r->reduce_w_kept, out->reduce_w_next = r->reduce_w_next;
        out->reduce_w_excite = r->reduce_w_excite, out->reduce_w_contact = r->reduce_w_contact;
        out->reduce_static_residual = r->reduce_static_residual;
        out->reduce_harmonic_error = r->reduce_harmonic_error;
    }
    if (s->g.beyond_samples > 0) {
        const nl_inst *e = &s->sys.nl.el[s->g.beyond_el];
        snprintf(out->beyond_what, sizeof out->beyond_what, "element '%s' (line %d): %s",
                 e->el->name, e->el->src.line, e->kind->beyond ? e->kind->beyond : "");
    }
}

static double sim_speed(void *ctx, int rotor)
{
    sim_run *s = ctx;
    double w[IR_MAX_ROTORS], al[IR_MAX_ROTORS], th[IR_MAX_ROTORS];
    if (s->ir->nrotors > IR_MAX_ROTORS) return 0; /* the checker refuses more */
    ir_speeds_at(s->ir, 0.0, w, al, th);
    return w[rotor];
}

static double sim_speed_at(void *ctx, int rotor, double t)
{
    sim_run *s = ctx;
    double w[IR_MAX_ROTORS], al[IR_MAX_ROTORS], th[IR_MAX_ROTORS];
    if (s->ir->nrotors > IR_MAX_ROTORS) return 0;
    ir_speeds_at(s->ir, t, w, al, th);
    return w[rotor];
}

static const char *sim_unsteady(void *ctx)
{
    sim_run *s = ctx;
    for (int r = 0; r < s->ir->nrotors; r++)
        if (s->ir->rotors[r].speed_of < 0 && s->ir->rotors[r].law != IR_SPEED_CONSTANT)
            return s->ir->rotors[r].name;
    return NULL;
}

static void sim_finish(void *ctx)
{
    sim_run *s = ctx;
    if (s->started) integ_free(&s->g);
    s->started = 0;
}

void sim_run_init(sim_run *s, const ir_model *ir, const ir_analysis *a, dv_sim *sim)
{
    memset(s, 0, sizeof *s);
    s->ir = ir, s->a = a;
    *sim = (dv_sim){.ctx = s,
                    .start = sim_start,
                    .step = sim_step,
                    .time = sim_time,
                    .sample = sim_sample,
                    .probe = sim_probe,
                    .stats = sim_stats,
                    .speed = sim_speed,
                    .speed_at = sim_speed_at,
                    .unsteady = sim_unsteady,
                    .finish = sim_finish};
}

void sim_run_free(sim_run *s)
{
    sim_finish(s);
    if (s->built) ts_free(&s->sys);
    if (s->reduced) ts_free(&s->red), rd_free(&s->rb);
    s->built = 0, s->reduced = 0;
}

int sim_job_open(sim_job *j, const ir_model *ir, const ir_analysis *a, char *err, size_t errsize)
{
    sim_run_init(&j->run, ir, a, &j->sim);
    if (analysis_init(&j->sa, ir, a, 0) == 0) return 0;
    snprintf(err, errsize, "out of memory");
    return -1;
}

void sim_job_close(sim_job *j)
{
    sim_run_free(&j->run);
    sim_analysis_free(&j->sa);
}

void sim_analysis_dir(const ir_model *ir, int k, char *buf, size_t size)
{
    const char **kinds = calloc((size_t)ir->nanalyses + 1, sizeof *kinds);
    if (!kinds) { /* the plain kind: right unless the kind repeats */
        snprintf(buf, size, "%s", ir_analysis_name(ir->analyses[k].kind));
        return;
    }
    for (int i = 0; i < ir->nanalyses; i++) kinds[i] = ir_analysis_name(ir->analyses[i].kind);
    dv_layout_analysis(kinds, ir->nanalyses, k, buf, size);
    free(kinds);
}

int sim_context(const ir_model *ir, const an_context *cx, dv_context *out, char *err,
                size_t errsize)
{
    dv_context d = {.dir = cx->dir,
                    .model_path = cx->model_path,
                    .model_hash = ir->hash,
                    .argc = cx->argc,
                    .argv = cx->argv,
                    .progress = cx->progress,
                    .threads = cx->threads,
                    .resume = cx->resume,
                    .warnings = cx->warnings,
                    .max_output = cx->max_output};
    *out = d;
    if (ir_fingerprint(ir, out->key) == 0) return 0;
    snprintf(err, errsize, "out of memory for the model's fingerprint");
    return -1;
}

/* --- spectra ------------------------------------------------------------------ */

int sim_spectrum_peaks(const double *x, const double *y, int n, double dt, double out[4], char *err,
                       size_t errsize)
{
    sp_plan *plan = sp_plan_create(n, SP_HANN, err, errsize);
    if (!plan) return -1;
    int nb = n / 2 + 1;
    double *amp = malloc((size_t)nb * sizeof *amp);
    if (!amp) {
        sp_plan_free(plan);
        return snprintf(err, errsize, "out of memory"), -1;
    }
    const double *sig[2] = {x, y};
    for (int c = 0; c < 2; c++) {
        sp_amplitude(plan, sig[c], amp);
        if (sp_peak(amp, nb, dt, n, &out[2 * c], &out[2 * c + 1]) != 0)
            out[2 * c] = out[2 * c + 1] = NAN; /* no motion: no line */
    }
    free(amp);
    sp_plan_free(plan);
    return 0;
}
