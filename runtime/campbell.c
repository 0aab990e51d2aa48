/*
 * campbell.c — speed sweep, MAC tracking, crossing refinement.
 */
#include "runtime/campbell.h"

#include "runtime/api684.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The sweep's working state. */
typedef struct sweep {
    const ir_model *ir;
    const asm_system *sys;
    int ref, nmodes, ncand, n;
    double step;
    double *speeds;        /* rotor speeds, scratch */
    double complex *shape; /* ncurves × n: last shape of each curve */
    double complex *prev;  /* shapes at the previous speed */
    double *prev_freq;     /* per curve, previous speed */
    char *err;
    size_t errsize;
    const double *orders; /* the excitation orders, and the one being refined */
    int norders;
    double order;
    modal_warm warm;  /* what the last speed's solve leaves the next one (modal.h) */
    modal_warm local; /* the same for a crossing's refinement, from the speed after it */
    int banded_only;  /* never the dense eigen-solver (cb_request) */
    int needs_dense;  /* a solve would have needed it */
} sweep;

int cb_speed_count(double from, double to, double step)
{
    return (int)floor((to - from) / step + 1e-9) + 1;
}

/* The lowest `want` modes at reference speed w (at rest, degenerate pairs
   come split into backward and forward circular modes, the limit Ω → 0+:
   see modal.c). */
static int modes_at(sweep *s, double w, int want, modal_warm *warm, modal_result *mr)
{
    ir_rotor_speeds(s->ir, s->ref, w, s->speeds);
    double sign = w < 0 ? -1.0 : 1.0;
    if (!s->banded_only)
        return modal_solve_lowest(s->ir, s->sys, s->speeds, sign, want, warm, mr, s->err,
                                  s->errsize);
    int rc = modal_solve_banded(s->ir, s->sys, s->speeds, sign, want, warm, mr, s->err, s->errsize);
    if (rc == MODAL_NEEDS_DENSE) {
        s->needs_dense = 1;
        snprintf(s->err, s->errsize, "the modes at %g rpm need the dense eigen-solver",
                 w * 30 / M_PI);
        return -1;
    }
    return rc;
}

/* Candidate mode best matching shape `phi`; its MAC in *mac. */
static int best_match(const sweep *s, const modal_result *mr, const double complex *phi,
                      const char *taken, double *mac)
{
    int best = -1;
    double bm = -1;
    for (int j = 0; j < mr->nmodes; j++) {
        if (taken && taken[j]) continue;
        double m = modal_mac(s->n, phi, mr->modes[j].phi);
        if (m > bm) {
            bm = m;
            best = j;
        }
    }
    *mac = bm;
    return best;
}

/* Candidates whose eigenvalues coincide (to 1e-8) span one eigenspace: an
   isotropic rotor without gyroscopic coupling has such pairs, and the solver
   returns an arbitrary basis of each.  cluster[j] is the first member's index. */
static void clusters(const modal_result *mr, int *cluster)
{
    for (int j = 0; j < mr->nmodes; j++) {
        cluster[j] = j;
        for (int i = 0; i < j; i++)
            if (cabs(mr->modes[i].lambda - mr->modes[j].lambda) <=
                1e-8 * cabs(mr->modes[j].lambda)) {
                cluster[j] = cluster[i];
                break;
            }
    }
}

/* Orthonormal basis (Gram–Schmidt) of each cluster, in place of the shapes
   (B: n × nmodes). */
static void cluster_basis(const sweep *s, const modal_result *mr, const int *cluster,
                          double complex *B)
{
    int n = s->n, nc = mr->nmodes;
    for (int j = 0; j < nc; j++) {
        double complex *v = B + (size_t)j * n;
        memcpy(v, mr->modes[j].phi, (size_t)n * sizeof *v);
        for (int i = cluster[j]; i < j; i++) {
            if (cluster[i] != cluster[j]) continue;
            const double complex *u = B + (size_t)i * n;
            double complex dot = 0;
            for (int k = 0; k < n; k++) dot += conj(u[k]) * v[k];
            for (int k = 0; k < n; k++) v[k] -= dot * u[k];
        }
        double norm = 0;
        for (int k = 0; k < n; k++) norm += creal(conj(v[k]) * v[k]);
        norm = sqrt(norm);
        for (int k = 0; k < n; k++) v[k] = norm > 0 ? v[k] / norm : 0;
    }
}

/* Correlation of shape u with candidate j: the MAC, or for a cluster the
   fraction of u lying in the cluster's eigenspace. */
static double correlation(const sweep *s, const double complex *u, const double complex *B,
                          const int *cluster, int nc, int j)
{
    double uu = 0, proj = 0;
    for (int k = 0; k < s->n; k++) uu += creal(conj(u[k]) * u[k]);
    for (int i = 0; i < nc; i++) {
        if (cluster[i] != cluster[j]) continue;
        const double complex *e = B + (size_t)i * s->n;
        double complex dot = 0;
        for (int k = 0; k < s->n; k++) dot += conj(e[k]) * u[k];
        proj += creal(dot * conj(dot));
    }
    return uu > 0 ? proj / uu : 0;
}

/* Greedy assignment of candidates to curves by decreasing correlation.
   0, or −1 when out of memory. */
static int assign(const sweep *s, const modal_result *mr, int ncurves, int *match, double *macs)
{
    int nc = mr->nmodes, rc = -1;
    double *mac = malloc((size_t)(ncurves * nc + 1) * sizeof *mac);
    char *used = calloc((size_t)nc + 1, 1);
    int *cluster = malloc((size_t)(nc + 1) * sizeof *cluster);
    double complex *B = malloc((size_t)s->n * nc * sizeof *B + 1);
    if (!mac || !used || !cluster || !B) goto done;
    clusters(mr, cluster);
    cluster_basis(s, mr, cluster, B);
    for (int c = 0; c < ncurves; c++) {
        match[c] = -1;
        for (int j = 0; j < nc; j++)
            mac[c * nc + j] = correlation(s, s->shape + (size_t)c * s->n, B, cluster, nc, j);
    }
    for (int round = 0; round < ncurves && round < nc; round++) {
        int bc = -1, bj = -1;
        double bm = -1;
        for (int c = 0; c < ncurves; c++) {
            if (match[c] >= 0) continue;
            for (int j = 0; j < nc; j++)
                if (!used[j] && mac[c * nc + j] > bm) bm = mac[c * nc + j], bc = c, bj = j;
        }
        if (bc < 0) break;
        match[bc] = bj;
        macs[bc] = bm;
        used[bj] = 1;
    }
    rc = 0;
done:
    free(B);
    free(mac);
    free(used);
    free(cluster);
    return rc;
}

/* g(w) = ω_curve(w) − |speed of rotor r at w|, the curve followed by MAC
   among the lowest `want` modes (the curve's own and those near it, see
   refine_count); when the best match is the highest of them or weak, the
   sweep's full candidate set decides. */
static int crossing_gap(sweep *s, double w, int r, int want, const double complex *phi, double *g,
                        modal_result *mr)
{
    if (modes_at(s, w, want, &s->local, mr)) return -1;
    double mac;
    int j = best_match(s, mr, phi, NULL, &mac);
    if (want < s->ncand && (j < 0 || j >= mr->nmodes - 1 || mac < 0.8)) {
        modal_free(mr);
        if (modes_at(s, w, s->ncand, &s->local, mr)) return -1;
        j = best_match(s, mr, phi, NULL, &mac);
    }
    if (j < 0) {
        modal_free(mr);
        snprintf(s->err, s->errsize, "no mode found while refining a critical speed");
        return -1;
    }
    *g = mr->modes[j].freq - s->order * fabs(s->speeds[r]);
    /* keep only the matched mode in slot 0 for the caller */
    if (j != 0) {
        modal_mode t = mr->modes[0];
        mr->modes[0] = mr->modes[j];
        mr->modes[j] = t;
    }
    return 0;
}

/* A refinement's solves start from the sweep's last (that at the speed
   after the crossing): 0, or −1 when out of memory. */
static int start_local(sweep *s)
{
    const arn_start *from = &s->warm.start;
    arn_start *to = &s->local.start;
    if (to->n2 != from->n2) {
        arn_start_free(to);
        if (from->n2 == 0) return 0;
        to->v = malloc((size_t)from->n2 * sizeof *to->v);
        if (!to->v) return -1;
        to->n2 = from->n2;
    }
    if (from->n2) memcpy(to->v, from->v, (size_t)from->n2 * sizeof *to->v);
    return 0;
}

/* Illinois (modified regula falsi) on [a, b] where g changes sign. */
static int refine(sweep *s, int r, int c, int want, double a, double ga, double b, double gb,
                  const double complex *phi, cb_critical *out)
{
    modal_result mr = {0};
    if (start_local(s))
        return snprintf(s->err, s->errsize, "out of memory refining a critical speed"), -1;
    double w = a, gw = ga;
    int side = 0, it = 0;
    for (it = 0; it < 100; it++) {
        w = (a * gb - b * ga) / (gb - ga);
        if (!(w > fmin(a, b) && w < fmax(a, b))) w = 0.5 * (a + b);
        modal_free(&mr);
        if (crossing_gap(s, w, r, want, phi, &gw, &mr)) return -1;
        if (gw == 0.0 || fabs(b - a) <= 1e-12 * fmax(fabs(w), 1.0) ||
            fabs(gw) <= 1e-12 * mr.modes[0].freq)
            break;
        if ((gw > 0) == (gb > 0)) {
            b = w, gb = gw;
            if (side == -1) ga *= 0.5;
            side = -1;
        } else {
            a = w, ga = gw;
            if (side == 1) gb *= 0.5;
            side = 1;
        }
    }
    out->rotor = r;
    out->order = s->order;
    out->curve = c;
    out->ref_speed = w;
    out->rotor_speed = s->speeds[r];
    out->freq = mr.modes[0].freq;
    out->zeta = mr.modes[0].zeta;
    out->whirl = mr.modes[0].whirl;
    out->iterations = it + 1;
    modal_free(&mr);
    return 0;
}

void cb_assess(const ir_model *ir, cb_critical *c)
{
    c->af = api684_af_of_zeta(c->zeta);
    c->heavily_damped = c->zeta >= API684_ZETA_HEAVY;
    c->has_unbalance = 0;
    for (int i = 0; i < ir->ndisks; i++)
        if (ir->disks[i].rotor == c->rotor && ir->disks[i].unbalance != 0) c->has_unbalance = 1;
    c->by_unbalance = c->has_unbalance && c->whirl != WHIRL_BACKWARD && c->order == 1.0;
    c->margin = c->required = NAN;
    c->above = 0;
    const ir_rotor *ro = &ir->rotors[c->rotor];
    if (ro->has_operating) {
        c->margin = api684_margin(c->rotor_speed, ro->operating_lo, ro->operating_hi, &c->above);
        c->required = api684_required_margin(c->af, c->above);
    }
}

const char *cb_unbalance_note(const cb_critical *c)
{
    if (c->order != 1.0) return "no: not synchronous";
    if (!c->has_unbalance) return "no unbalance declared on the rotor";
    return c->whirl == WHIRL_BACKWARD ? "no: backward whirl" : "yes";
}

static int add_critical(cb_result *out, const cb_critical *c)
{
    cb_critical *p = realloc(out->crit, (size_t)(out->ncrit + 1) * sizeof *p);
    if (!p) return -1;
    out->crit = p;
    out->crit[out->ncrit++] = *c;
    return 0;
}

const char *cb_order_name(double order, char *buf, size_t size)
{
    snprintf(buf, size, "%.6gX", order);
    return buf;
}

/* How many of the lowest modes a refinement of curve c between speeds k−1
   and k asks for: those of speed k's candidates mr up to 1.25 times the
   curve's higher end, and two more (a crossing of the first curve needs a
   few modes, not the sweep's 2 × nmodes; the cost of a solve grows with
   the square of the modes asked for). */
static int refine_count(const sweep *s, const cb_result *out, const modal_result *mr, int c, int k)
{
    double top = 1.25 * fmax(s->prev_freq[c], out->freq[c * out->nspeeds + k]);
    int want = 2;
    for (int j = 0; j < mr->nmodes; j++) want += mr->modes[j].freq <= top;
    return want < s->ncand ? want : s->ncand;
}

/* Crossings of every curve with every rotor's lines between speeds k−1 and
   k (mr: the modes at speed k). */
static int find_crossings(sweep *s, cb_result *out, const modal_result *mr, int k)
{
    double a = out->speeds[k - 1], b = out->speeds[k];
    double *sa = malloc((size_t)s->ir->nrotors * 2 * sizeof *sa);
    if (!sa) return snprintf(s->err, s->errsize, "out of memory looking for critical speeds"), -1;
    double *sb = sa + s->ir->nrotors;
    ir_rotor_speeds(s->ir, s->ref, a, sa);
    ir_rotor_speeds(s->ir, s->ref, b, sb);
    int rc = 0;
    for (int o = 0; o < s->norders && rc == 0; o++)
        for (int c = 0; c < out->ncurves && rc == 0; c++)
            for (int r = 0; r < s->ir->nrotors && rc == 0; r++) {
                s->order = s->orders[o];
                double ga = s->prev_freq[c] - s->order * fabs(sa[r]);
                double gb = out->freq[c * out->nspeeds + k] - s->order * fabs(sb[r]);
                if ((ga >= 0) == (gb >= 0)) continue;
                cb_critical cr;
                rc = refine(s, r, c, refine_count(s, out, mr, c, k), a, ga, b, gb,
                            s->prev + (size_t)c * s->n, &cr);
                if (rc == 0) cb_assess(s->ir, &cr);
                if (rc == 0 && (rc = add_critical(out, &cr)))
                    snprintf(s->err, s->errsize, "out of memory for %d critical speeds",
                             out->ncrit + 1);
            }
    free(sa);
    return rc;
}

static int alloc_result(cb_result *out, int ns, int nc)
{
    size_t m = (size_t)ns * nc;
    out->nspeeds = ns;
    out->ncurves = nc;
    out->speeds = malloc((size_t)ns * sizeof *out->speeds);
    out->freq = malloc(m * sizeof *out->freq);
    out->zeta = malloc(m * sizeof *out->zeta);
    out->logdec = malloc(m * sizeof *out->logdec);
    out->fwd = malloc(m * sizeof *out->fwd);
    out->whirl = malloc(m * sizeof *out->whirl);
    out->mac_min = malloc((size_t)nc * sizeof *out->mac_min);
    if (!out->speeds || !out->freq || !out->zeta || !out->logdec || !out->fwd || !out->whirl ||
        !out->mac_min)
        return -1;
    for (int c = 0; c < nc; c++) out->mac_min[c] = 1.0;
    return 0;
}

static void store(cb_result *out, sweep *s, int k, int c, const modal_mode *md)
{
    size_t at = (size_t)c * out->nspeeds + k;
    out->freq[at] = md->freq;
    out->zeta[at] = md->zeta;
    out->logdec[at] = md->logdec;
    out->fwd[at] = md->forward_fraction;
    out->whirl[at] = md->whirl;
    memcpy(s->shape + (size_t)c * s->n, md->phi, (size_t)s->n * sizeof *md->phi);
}

/* One speed of the sweep: solve, track, store, look for crossings. */
static int sweep_point(sweep *s, cb_result *out, int k)
{
    modal_result mr;
    if (modes_at(s, out->speeds[k], s->ncand, &s->warm, &mr)) return -1;
    int rc = 0;
    if (k == 0) {
        if (mr.nmodes < out->ncurves) out->ncurves = mr.nmodes;
        for (int c = 0; c < out->ncurves; c++) store(out, s, 0, c, &mr.modes[c]);
    } else {
        int match[256];
        double macs[256];
        memcpy(s->prev, s->shape, (size_t)out->ncurves * s->n * sizeof *s->prev);
        for (int c = 0; c < out->ncurves; c++)
            s->prev_freq[c] = out->freq[c * out->nspeeds + k - 1];
        if (assign(s, &mr, out->ncurves, match, macs)) {
            snprintf(s->err, s->errsize, "out of memory tracking the modes");
            modal_free(&mr);
            return -1;
        }
        for (int c = 0; c < out->ncurves; c++) {
            if (match[c] < 0) {
                snprintf(s->err, s->errsize, "lost track of mode %d at %g rpm", c + 1,
                         out->speeds[k] * 30 / M_PI);
                rc = -1;
                break;
            }
            store(out, s, k, c, &mr.modes[match[c]]);
            if (macs[c] < out->mac_min[c]) out->mac_min[c] = macs[c];
        }
        if (rc == 0) rc = find_crossings(s, out, &mr, k);
    }
    modal_free(&mr);
    return rc;
}

int cb_run(const ir_model *ir, const asm_system *sys, int ref, double from, double to, double step,
           int nmodes, cb_progress_fn progress, void *pctx, cb_result *out, char *err,
           size_t errsize)
{
    cb_request rq = {.reference = ref,
                     .from = from,
                     .to = to,
                     .step = step,
                     .nmodes = nmodes,
                     .progress = progress,
                     .pctx = pctx};
    return cb_run_request(ir, sys, &rq, out, err, errsize);
}

int cb_run_request(const ir_model *ir, const asm_system *sys, const cb_request *rq, cb_result *out,
                   char *err, size_t errsize)
{
    static const double one = 1.0;
    memset(out, 0, sizeof *out);
    out->reference = rq->reference;
    int nmodes = rq->nmodes > 128 ? 128 : rq->nmodes;
    int ns = cb_speed_count(rq->from, rq->to, rq->step);
    sweep s = {.ir = ir,
               .sys = sys,
               .ref = rq->reference,
               .nmodes = nmodes,
               .ncand = cb_candidates(nmodes),
               .n = sys->n,
               .step = rq->step,
               .err = err,
               .errsize = errsize,
               .orders = rq->norders > 0 ? rq->orders : &one,
               .norders = rq->norders > 0 ? rq->norders : 1,
               .order = 1.0,
               .banded_only = rq->banded_only};
    s.speeds = malloc((size_t)(ir->nrotors + 1) * sizeof *s.speeds);
    s.shape = malloc((size_t)nmodes * s.n * sizeof *s.shape + 1);
    s.prev = malloc((size_t)nmodes * s.n * sizeof *s.prev + 1);
    s.prev_freq = malloc((size_t)nmodes * sizeof *s.prev_freq + 1);
    int rc = -1;
    if (!s.speeds || !s.shape || !s.prev || !s.prev_freq || alloc_result(out, ns, nmodes)) {
        snprintf(err, errsize, "out of memory for the Campbell diagram");
        goto done;
    }
    for (int k = 0; k < ns; k++) out->speeds[k] = rq->from + k * rq->step;
    for (int k = 0; k < ns; k++) {
        if (sweep_point(&s, out, k)) goto done;
        if (rq->progress) rq->progress(rq->pctx, k + 1, ns);
    }
    rc = 0;
done:
    free(s.speeds), free(s.shape), free(s.prev), free(s.prev_freq);
    modal_warm_free(&s.warm), modal_warm_free(&s.local);
    if (rc) cb_free(out);
    return rc && s.needs_dense ? MODAL_NEEDS_DENSE : rc;
}

int cb_candidates(int nmodes)
{
    if (nmodes > 128) nmodes = 128;
    return nmodes + (nmodes > 4 ? nmodes : 4);
}

void cb_free(cb_result *r)
{
    free(r->speeds), free(r->freq), free(r->zeta), free(r->logdec), free(r->fwd);
    free(r->whirl), free(r->mac_min), free(r->crit);
    memset(r, 0, sizeof *r);
}
