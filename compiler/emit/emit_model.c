/*
 * emit_model.c — the model section of a generated solver: struct gen_data
 * (every value a parameter can change, in one struct so a sweep point can
 * copy it), its emit-time contents gen_base, and the code that depends on
 * the model's structure: the nonlinear elements (gen_nl_eval) and the
 * probes of each analysis.  Numbers are written as C99 hex floats, so the
 * solver starts from exactly the interpreter's values.
 */
#include "compiler/emit/emit.h"
#include "compiler/emit/emit_rk.h"

#include "runtime/base/hash.h"
#include "runtime/laws/maneuver.h"
#include "runtime/laws/rolling.h"
#include "runtime/laws/rub.h"
#include "runtime/assemble.h"
#include "runtime/nlel.h"
#include "runtime/io/outfile.h"

#include <errno.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* --- the values ----------------------------------------------------------------- */

static int add(emit_values *ev, double x, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#include <stdarg.h>

static int add(emit_values *ev, double x, const char *fmt, ...)
{
    if (ev->n == ev->cap) {
        int cap = ev->cap ? 2 * ev->cap : 1024;
        emit_value *v = realloc(ev->v, (size_t)cap * sizeof *v);
        if (!v) return -1;
        ev->v = v, ev->cap = cap;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ev->v[ev->n].expr, sizeof ev->v[ev->n].expr, fmt, ap);
    va_end(ap);
    ev->v[ev->n++].x = x;
    return 0;
}

/* add with the expression "stem[i]", written without printf: the band
   matrices are most of a model's values, and emit_classify collects them
   once per parameter, so formatting each name with printf was most of
   `whirl emit`'s own time (docs/performance.md). */
static int add_at(emit_values *ev, double x, const char *stem, long i)
{
    if (ev->n == ev->cap && add(ev, x, "%s[%ld]", stem, i) == 0) return 0; /* grows */
    if (ev->n == ev->cap) return -1;
    char *e = ev->v[ev->n].expr, digits[24];
    size_t len = strlen(stem), nd = 0;
    unsigned long u = (unsigned long)(i < 0 ? -i : i);
    do digits[nd++] = (char)('0' + u % 10), u /= 10;
    while (u);
    if (i < 0) digits[nd++] = '-';
    if (len + nd + 3 > sizeof ev->v[ev->n].expr) return add(ev, x, "%s[%ld]", stem, i);
    memcpy(e, stem, len);
    e[len++] = '[';
    while (nd) e[len++] = digits[--nd];
    e[len++] = ']';
    e[len] = '\0';
    ev->v[ev->n++].x = x;
    return 0;
}

static int freeze(emit_values *ev, double x)
{
    if (ev->nfrozen == ev->capf) {
        int cap = ev->capf ? 2 * ev->capf : 256;
        double *f = realloc(ev->frozen, (size_t)cap * sizeof *f);
        if (!f) return -1;
        ev->frozen = f, ev->capf = cap;
    }
    ev->frozen[ev->nfrozen++] = x;
    return 0;
}

static void shape(emit_values *ev, long x)
{
    unsigned char b[8]; /* little-endian, whatever the machine */
    for (int i = 0; i < 8; i++) b[i] = (unsigned char)((unsigned long)x >> (8 * i));
    ev->shape = hash_fnv1a(ev->shape, b, sizeof b);
}

static int band(emit_values *ev, const char *name, const band_mat *m)
{
    int rc = 0;
    for (long i = 0; i < (long)m->ld * m->n; i++) rc |= add_at(ev, m->a[i], name, i);
    return rc;
}

static void collect_shape(const ir_model *ir, const ts_system *s, emit_values *ev)
{
    long head[] = {s->n,          s->k,           s->nl.ns,        s->nub,
                   s->nforces,    s->nrot,        s->nl.count,     ir->nbearings,
                   ir->nanalyses, s->has_gravity, s->mass_singular};
    for (size_t i = 0; i < sizeof head / sizeof head[0]; i++) shape(ev, head[i]);
    for (int j = 0; j < s->nl.ns; j++) shape(ev, s->nl.S[j]);
    for (int u = 0; u < s->nub; u++)
        shape(ev, s->ub[u].dx), shape(ev, s->ub[u].dy), shape(ev, s->ub[u].rotor);
    for (int f = 0; f < s->nforces; f++) {
        shape(ev, s->forces[f].ndof), shape(ev, s->forces[f].rotating);
        shape(ev, s->forces[f].blades), shape(ev, s->forces[f].rotor),
            shape(ev, s->forces[f].misalign);
        for (int j = 0; j < 4; j++) shape(ev, s->forces[f].dof[j]);
    }
    for (int r = 0; r < ir->nrotors; r++)
        shape(ev, ir->rotors[r].speed_of), shape(ev, ir->rotors[r].law),
            shape(ev, ir->rotors[r].ntable);
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *in = &s->nl.el[e];
        shape(ev, in->ndof), shape(ev, in->rotor), shape(ev, in->el->kind);
        for (int j = 0; j < in->ndof; j++) shape(ev, in->dof[j]), shape(ev, in->s[j]);
    }
    for (int b = 0; b < ir->nbearings; b++) {
        const ir_bearing *br = &ir->bearings[b];
        shape(ev, br->node_a), shape(ev, br->node_b), shape(ev, br->pedestal_node),
            shape(ev, br->rigid), shape(ev, br->speed_rotor);
        for (int i = 0; i < BEARING_NCOEF; i++) shape(ev, br->tab[i].n);
    }
    for (int k = 0; k < ir->nanalyses; k++) {
        const ir_analysis *a = &ir->analyses[k];
        shape(ev, a->kind), shape(ev, a->method), shape(ev, a->nprobes), shape(ev, a->nmeasures);
        shape(ev, a->vary_count), shape(ev, a->rev_rotor), shape(ev, a->every),
            shape(ev, a->steps_per_rev);
        for (int p = 0; p < a->nprobes; p++)
            shape(ev, a->probes[p].kind), shape(ev, a->probes[p].at.node),
                shape(ev, a->probes[p].index);
        for (int m = 0; m < a->nmeasures; m++)
            shape(ev, a->measures[m].kind), shape(ev, a->measures[m].probe);
    }
}

static int collect_frozen(const ir_model *ir, const ts_system *s, emit_values *ev)
{
    int rc = 0;
    for (int e = 0; e < s->nl.count; e++)
        for (int j = 0; j < NL_MAX_COORD * NL_MAX_ELDOF; j++) rc |= freeze(ev, s->nl.el[e].T[j]);
    for (int i = 0; i < s->nspin; i++) rc |= freeze(ev, s->spin_wgt[i]);
    for (int i = 0; i < s->nframe; i++) rc |= freeze(ev, s->frame[i].inertia);
    for (int r = 0; r < ir->nrotors; r++)
        for (int i = 0; i < ir->rotors[r].ntable; i++)
            rc |= freeze(ev, ir->rotors[r].table_t[i]) | freeze(ev, ir->rotors[r].table_w[i]);
    for (int b = 0; b < ir->nbearings; b++)
        rc |= freeze(ev, ir->bearings[b].offset_a) | freeze(ev, ir->bearings[b].offset_b);
    for (int b = 0; b < ir->nbearings; b++) { /* tables and their bearings' constants: baked */
        const ir_bearing *br = &ir->bearings[b];
        if (!asm_bearing_varies(br)) continue;
        const double *consts[BEARING_NCOEF]; /* the constants of its untabulated ones */
        for (int j = 0; j < 4; j++)
            consts[BEARING_KXX + j] = &br->k[j], consts[BEARING_CXX + j] = &br->c[j],
                                 consts[BEARING_MXX + j] = &br->m[j];
        consts[BEARING_KZZ] = &br->kzz, consts[BEARING_CZZ] = &br->czz;
        for (int i = 0; i < BEARING_NCOEF; i++) {
            if (br->tab[i].n == 0) rc |= freeze(ev, *consts[i]);
            for (int k = 0; k < br->tab[i].n; k++)
                rc |= freeze(ev, br->tab[i].speed[k]) | freeze(ev, br->tab[i].value[k]);
        }
    }
    for (int k = 0; k < ir->nanalyses; k++) {
        const ir_analysis *a = &ir->analyses[k];
        double x[] = {a->duration, a->step,      a->beta,    a->gamma,    a->settle_rev,
                      a->keep_rev, a->vary_from, a->vary_to, a->vary_step};
        for (size_t i = 0; i < sizeof x / sizeof x[0]; i++) rc |= freeze(ev, x[i]);
        for (int p = 0; p < a->nprobes; p++) rc |= freeze(ev, a->probes[p].at.offset);
        for (int i = 0; a->vary_values && i < a->vary_count; i++)
            rc |= freeze(ev, a->vary_values[i]);
    }
    for (int i = 0; i < ir->nevents; i++) /* the timeline is baked (write_events) */
        rc |= freeze(ev, ir->events[i].t) | freeze(ev, ir->events[i].dur) |
              freeze(ev, ir->events[i].value);
    for (int i = 0; i < ir->ntriggers; i++) rc |= freeze(ev, ir->triggers[i].value);
    return rc;
}

/* A maneuver's matrices and loads (runtime/maneuver.h), values of
   struct gen_data like the model's own; its shape and constants frozen. */
static int collect_maneuver(const ts_system *s, emit_values *ev)
{
    const mv_system *m = s->man;
    int rc = band(ev, "MD", m->D), n = s->n;
    for (int j = 0; j < m->nk; j++) {
        char stem[24];
        snprintf(stem, sizeof stem, "MK[%d]", j);
        for (long i = 0; i < (long)m->K[j]->ld * n; i++) rc |= add_at(ev, m->K[j]->a[i], stem, i);
    }
    const double *vec[] = {m->fa, m->fd, m->fc, m->gx, m->gy, m->gz};
    static const char *const name[] = {"mfa", "mfd", "mfc", "mgx", "mgy", "mgz"};
    for (int v = 0; v < 6; v++)
        for (int i = 0; i < n; i++) rc |= add_at(ev, vec[v][i], name[v], i);
    for (long i = 0; i < (long)s->nrot * n; i++) rc |= add_at(ev, m->fg[i], "mfg", i);
    shape(ev, m->nk), shape(ev, m->man->nprofile);
    for (int i = 0; i < m->man->nprofile; i++)
        rc |= freeze(ev, m->man->profile_t[i]) | freeze(ev, m->man->profile_s[i]);
    for (int i = 0; i < 3; i++) rc |= freeze(ev, m->g0[i]) | freeze(ev, m->axis[i]);
    rc |= freeze(ev, m->wnorm) | freeze(ev, m->rate_d) | freeze(ev, m->rate_k[0]) |
          freeze(ev, m->rate_k[1]);
    return rc;
}

int emit_collect(const ir_model *ir, const ts_system *s, emit_values *ev)
{
    memset(ev, 0, sizeof *ev);
    ev->shape = HASH_FNV_OFFSET;
    int rc = band(ev, "M", s->M) | band(ev, "C", s->C) | band(ev, "K", s->K);
    for (int r = 0; r < s->nrot; r++) {
        char stem[24];
        snprintf(stem, sizeof stem, "G[%d]", r);
        for (long i = 0; i < (long)s->G[r]->ld * s->n; i++)
            rc |= add_at(ev, s->G[r]->a[i], stem, i);
    }
    for (int i = 0; i < s->n; i++) rc |= add_at(ev, s->has_gravity ? s->fgrav[i] : 0.0, "load", i);
    for (int u = 0; u < s->nub; u++)
        rc |= add(ev, s->ub[u].me, "ub[%d].me", u) | add(ev, s->ub[u].phase, "ub[%d].phase", u);
    for (int f = 0; f < s->nforces; f++) {
        const ts_force *h = &s->forces[f];
        rc |= add(ev, h->amplitude, "force[%d].amplitude", f) |
              add(ev, h->omega, "force[%d].omega", f) | add(ev, h->phase, "force[%d].phase", f) |
              add(ev, h->dir[0], "force[%d].dir[0]", f) | add(ev, h->dir[1], "force[%d].dir[1]", f);
        for (int j = 0; j < 8; j++) rc |= add(ev, h->T[j], "force[%d].T[%d]", f, j);
        for (int j = 0; j < 3; j++)
            rc |= add(ev, h->harm[j], "force[%d].harm[%d]", f, j) |
                  add(ev, h->hphase[j], "force[%d].hphase[%d]", f, j);
        for (int j = 0; j < 4; j++) rc |= add(ev, h->mis[j], "force[%d].mis[%d]", f, j);
    }
    for (int r = 0; r < ir->nrotors; r++) {
        const ir_rotor *ro = &ir->rotors[r];
        if (ro->speed_of >= 0) continue; /* a follower runs at ratio × leader + offset */
        rc |= add(ev, ro->speed, "law[%d].speed", r) | add(ev, ro->ramp_t0, "law[%d].ramp_t0", r) |
              add(ev, ro->ramp_t1, "law[%d].ramp_t1", r) |
              add(ev, ro->ramp_w0, "law[%d].ramp_w0", r) |
              add(ev, ro->ramp_w1, "law[%d].ramp_w1", r);
    }
    for (int r = 0; r < ir->nrotors; r++) rc |= add(ev, ir->rotors[r].speed_ratio, "ratio[%d]", r);
    for (int r = 0; r < ir->nrotors; r++)
        rc |= add(ev, ir->rotors[r].speed_offset, "offset[%d]", r);
    for (int e = 0; e < ir->nnl; e++) {
        const law_kind *k = law_kind_of(ir->nl[e].kind);
        for (int j = 0; j < k->nparams; j++)
            rc |= add(ev, ir->nl[e].param[j], "P[%d][%s]", e, k->params[j].id);
    }
    for (int b = 0; b < ir->nbearings; b++) { /* a bearing with tables: its own (write_vary) */
        const ir_bearing *br = &ir->bearings[b];
        int v = asm_bearing_varies(br);
        for (int j = 0; j < 4; j++)
            rc |= add(ev, v ? 0.0 : br->k[j], "bk[%d][%d]", b, j) |
                  add(ev, v ? 0.0 : br->c[j], "bc[%d][%d]", b, j) |
                  add(ev, v ? 0.0 : br->m[j], "bm[%d][%d]", b, j);
    }
    if (s->man) rc |= collect_maneuver(s, ev);
    collect_shape(ir, s, ev);
    rc |= collect_frozen(ir, s, ev);
    return rc ? -1 : 0;
}

void emit_values_free(emit_values *ev)
{
    free(ev->v);
    free(ev->frozen);
    memset(ev, 0, sizeof *ev);
}

/* --- writing C safely ---------------------------------------------------------------- */

void emit_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
            strchr(" _.,:;-+=()[]/#<>!@$%^&{}~|'", *p))
            fputc(*p, f);
        else
            fprintf(f, "\\%03o", *p); /* quotes, backslashes, '?', newlines, bytes */
    }
    fputc('"', f);
}

void emit_comment_text(FILE *f, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++)
        fputc((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
                      *p == '_' || *p == '.' || *p == '-'
                  ? *p
                  : '_',
              f);
}

/* --- the data section ------------------------------------------------------------- */

/* The maneuver's sizes and constants: its profile, gravity and attitude
   axis, the rates of its drift measure (runtime/maneuver.h). */
static void write_maneuver_tables(FILE *f, const emit_job *job)
{
    const mv_system *m = job->sys.man;
    const ir_maneuver *v = m ? m->man : NULL;
    int np = v ? v->nprofile : 0;
    fprintf(f, "static const double gen_man_t[%d] = {", np + 1);
    for (int i = 0; i < np; i++) fprintf(f, "%a, ", v->profile_t[i]);
    fprintf(f, "0};\nstatic const double gen_man_s[%d] = {", np + 1);
    for (int i = 0; i < np; i++) fprintf(f, "%a, ", v->profile_s[i]);
    fprintf(f, "0};\n");
    double z[3] = {0, 0, 0};
    const double *g0 = m ? m->g0 : z, *ax = m ? m->axis : z;
    fprintf(f, "static const double gen_man_g0[3] = {%a, %a, %a};\n", g0[0], g0[1], g0[2]);
    fprintf(f, "static const double gen_man_axis[3] = {%a, %a, %a};\n", ax[0], ax[1], ax[2]);
    fprintf(f, "static const double gen_man_wnorm = %a, gen_man_rate_d = %a;\n", m ? m->wnorm : 0.0,
            m ? m->rate_d : 0.0);
    fprintf(f, "static const double gen_man_rate_k[GEN_MAN_NK + 1] = {");
    for (int j = 0; m && j < m->nk; j++) fprintf(f, "%a, ", m->rate_k[j == MAN_K_SQUARE ? 1 : 0]);
    fprintf(f, "0};\n\n");
}

static void write_struct(FILE *f, const emit_job *job)
{
    const ir_model *ir = job->ir;
    fprintf(f,
            "struct gen_data {\n"
            "    double M[GEN_LD * GEN_N], C[GEN_LD * GEN_N], K[GEN_LD * GEN_N];\n"
            "    double G[GEN_NROT][GEN_LD * GEN_N];\n"
            "    double load[GEN_N];\n"
            "    ts_unbalance ub[GEN_NUB + 1];\n"
            "    ts_force force[GEN_NFORCE + 1];\n"
            "    speed_law law[GEN_NROT];\n"
            "    double ratio[GEN_NROT], offset[GEN_NROT];\n"
            "    double P[GEN_NEL + 1][%d];\n"
            "    double on[GEN_NEL + 1]; /* 1; 0 while an event disables the element */\n"
            "    double bk[GEN_NBEAR + 1][4], bc[GEN_NBEAR + 1][4], bm[GEN_NBEAR + 1][4];\n"
            "    /* the maneuver's matrices and loads (runtime/maneuver.h), if it flies one */\n"
            "    double MD[GEN_MLEN], MK[GEN_MAN_NK + 1][GEN_MLEN];\n"
            "    double mfa[GEN_MN], mfd[GEN_MN], mfc[GEN_MN], mgx[GEN_MN], mgy[GEN_MN],\n"
            "        mgz[GEN_MN];\n"
            "    double mfg[GEN_NROT * GEN_MN];\n"
            "    /* the event timeline: on in a transient, the values at its start */\n"
            "    int ev_on;\n"
            "    double ev_base[GEN_NSLOT + 1];\n"
            "    double ev_K0[GEN_EV_KLEN]; /* K at the start, when events change it */\n"
            "    tl_action ev_act[GEN_NEV + 1]; /* the timeline, as triggers time it */\n"
            "    tl_trigger ev_trig[GEN_NTRIG + 1];\n"
            "    /* the laws triggers switch (timeline.h's tl_switch): started, and\n"
            "       the lines in force per slot of the speed arrays */\n"
            "    unsigned char ev_sw_started[GEN_NSW + 1];\n"
            "    line_switch ev_sw_line[GEN_NSW + 1]; /* the line each started */\n"
            "    line_switch ev_line[GEN_NROT + 1];\n"
            "};\n\n",
            LAW_MAX_PARAMS);
    write_maneuver_tables(f, job);
    for (int r = 0; r < ir->nrotors; r++) {
        const ir_rotor *ro = &ir->rotors[r];
        if (ro->ntable == 0) continue;
        fprintf(f, "static const double gen_table_t%d[] = {", r);
        for (int i = 0; i < ro->ntable; i++) fprintf(f, "%s%a", i ? ", " : "", ro->table_t[i]);
        fprintf(f, "};\nstatic const double gen_table_w%d[] = {", r);
        for (int i = 0; i < ro->ntable; i++) fprintf(f, "%s%a", i ? ", " : "", ro->table_w[i]);
        fprintf(f, "};\n");
    }
}

/* --- the band matrices as bytes --------------------------------------------------- */

/* The first values of emit_collect are M, C, K, each G and the load, which
   are adjacent in struct gen_data: how many doubles. */
static int band_values(const emit_job *job)
{
    const ts_system *s = &job->sys;
    return (3 + s->nrot) * s->K->ld * s->n + s->n;
}

/* Can the path stand in the assembler's string and the C string around it? */
static int plain_path(const char *p)
{
    for (; *p; p++)
        if (*p < 32 || *p > 126 || *p == '"' || *p == '\\') return 0;
    return 1;
}

int emit_bands(emit_job *job, const char *out_name, char *err, size_t errsize)
{
    size_t len = strlen(out_name);
    char *dir = strdup(out_name), *slash = dir ? strrchr(dir, '/') : NULL;
    if (!dir) return snprintf(err, errsize, "out of memory"), -1;
    const char *base = strrchr(out_name, '/') ? strrchr(out_name, '/') + 1 : out_name;
    if (slash) /* the folder: "/" for "/x.c", "a" for "a/x.c" */
        slash[slash == dir] = '\0';
    char *abs = realpath(slash ? dir : ".", NULL);
    free(dir);
    if (!abs) return 0; /* the compile will say why; the text form needs no path */
    size_t blen = strlen(base) - (len > 2 && !strcmp(out_name + len - 2, ".c") ? 2 : 0);
    size_t need = strlen(abs) + blen + 16;
    char *path = malloc(need);
    if (!path) return free(abs), snprintf(err, errsize, "out of memory"), -1;
    snprintf(path, need, "%s/%.*s.bands", strcmp(abs, "/") ? abs : "", (int)blen, base);
    free(abs);
    if (!plain_path(path)) return free(path), 0;
    int nb = band_values(job);
    double *x = malloc(((size_t)nb + 1) * sizeof *x);
    outfile o;
    if (!x || outfile_open(&o, path) != 0) {
        snprintf(err, errsize, "cannot write %s: %s", path,
                 x ? io_strerror(errno) : "out of memory");
        return free(x), free(path), -1;
    }
    x[0] = 1.0; /* the byte order's witness (gen_load_bands) */
    for (int i = 0; i < nb; i++) x[i + 1] = job->values.v[i].x;
    int ok = fwrite(x, sizeof *x, (size_t)nb + 1, o.f) == (size_t)nb + 1;
    free(x);
    if (outfile_close(&o, ok) != 0 || !ok) {
        snprintf(err, errsize, "cannot write %s: %s", path, io_strerror(errno));
        return free(path), -1;
    }
    job->bands_path = path, job->nbands = nb;
    return 0;
}

/* The band matrices from the file emit_bands wrote: the assembler includes
   its bytes (.incbin), so the C compiler parses none of the numbers that
   are most of a large model's file; the solver checks their byte order,
   size and hash (FNV-1a) before it runs (gen_load_bands in solver_rt.c). */
static void write_bands(FILE *f, const emit_job *job)
{
    if (!job->bands_path) {
        fprintf(f, "#define GEN_BANDS 0\n\n");
        return;
    }
    unsigned long long h = HASH_FNV_OFFSET;
    double one = 1.0;
    h = hash_fnv1a(h, &one, sizeof one);
    for (int i = 0; i < job->nbands; i++) h = hash_fnv1a(h, &job->values.v[i].x, sizeof(double));
    fprintf(
        f,
        "/* M, C, K, G and the load at emit time (%d doubles after the byte order's 1.0):\n"
        "   the bytes of the file below, which whirl build wrote with this one */\n"
        "#define GEN_BANDS 1\n#define GEN_BANDS_FILE \"%s\"\n"
        "enum { GEN_NBANDS = %d };\nstatic const unsigned long long gen_bands_hash = 0x%llxULL;\n"
        "__asm__(\".pushsection .rodata\\n.balign 8\\ngen_bands:\\n.incbin \\\"\" GEN_BANDS_FILE "
        "\"\\\"\\ngen_bands_end:\\n.popsection\");\n"
        "extern const unsigned char gen_bands[] __attribute__((visibility(\"hidden\")));\n"
        "extern const unsigned char gen_bands_end[] __attribute__((visibility(\"hidden\")));\n\n",
        job->nbands, job->bands_path, job->nbands, h);
}

static void write_base(FILE *f, const emit_job *job)
{
    const ir_model *ir = job->ir;
    const ts_system *s = &job->sys;
    write_bands(f, job);
    fprintf(f, "static const struct gen_data gen_base = {\n    .on = {");
    for (int e = 0; e <= s->nl.count; e++) fprintf(f, "%s1", e ? ", " : "");
    fprintf(f, "},\n");
    const emit_value *v = job->values.v;
    for (int i = job->bands_path ? job->nbands : 0; i < job->values.n;) {
        /* whole arrays (band matrices, the load) positionally: quicker to compile */
        const char *br = strrchr(v[i].expr, '[');
        size_t stem = br ? (size_t)(br - v[i].expr) : 0;
        int j = i;
        while (j < job->values.n && br && strncmp(v[j].expr, v[i].expr, stem) == 0 &&
               v[j].expr[stem] == '[' && atoi(v[j].expr + stem + 1) == j - i)
            j++;
        if (j - i > 16 && strchr("MCKGl", v[i].expr[0])) {
            fprintf(f, "    .%.*s = {", (int)stem, v[i].expr);
            for (int k = i; k < j; k++) {
                if (v[k].x == 0.0 && !signbit(v[k].x))
                    fprintf(f, "%s0", k > i ? "," : "");
                else
                    fprintf(f, "%s%a", k > i ? "," : "", v[k].x);
                if ((k - i) % 8 == 7) fputc('\n', f);
            }
            fprintf(f, "},\n");
            i = j;
            continue;
        }
        if (v[i].x != 0.0 || signbit(v[i].x)) fprintf(f, "    .%s = %a,\n", v[i].expr, v[i].x);
        i++;
    }
    for (int u = 0; u < s->nub; u++)
        fprintf(f, "    .ub[%d].dx = %d, .ub[%d].dy = %d, .ub[%d].rotor = %d,\n", u, s->ub[u].dx, u,
                s->ub[u].dy, u, s->ub[u].rotor);
    for (int k = 0; k < s->nforces; k++) {
        const ts_force *h = &s->forces[k];
        fprintf(f,
                "    .force[%d].ndof = %d, .force[%d].rotating = %d, .force[%d].blades = %d, "
                ".force[%d].rotor = %d, .force[%d].misalign = %d,",
                k, h->ndof, k, h->rotating, k, h->blades, k, h->rotor, k, h->misalign);
        for (int j = 0; j < 4; j++) fprintf(f, " .force[%d].dof[%d] = %d,", k, j, h->dof[j]);
        fprintf(f, "\n");
    }
    for (int r = 0; r < ir->nrotors; r++) {
        const ir_rotor *ro = &ir->rotors[r];
        fprintf(f, "    .law[%d].law = %d, .law[%d].ntable = %d,", r, (int)ro->law, r, ro->ntable);
        if (ro->ntable)
            fprintf(f, " .law[%d].table_t = gen_table_t%d, .law[%d].table_w = gen_table_w%d,", r, r,
                    r, r);
        fprintf(f, "\n");
    }
    fprintf(f, "};\n\n");
}

static void write_tables(FILE *f, const emit_job *job)
{
    const ir_model *ir = job->ir;
    const ts_system *s = &job->sys;
    fprintf(f, "static const int gen_S[GEN_NS + 1] = {");
    for (int j = 0; j < s->nl.ns; j++) fprintf(f, "%d, ", s->nl.S[j]);
    fprintf(f, "0};\nstatic const int gen_speed_of[GEN_NROT] = {");
    for (int r = 0; r < ir->nrotors; r++) fprintf(f, "%s%d", r ? ", " : "", ir->rotors[r].speed_of);
    fprintf(f, "};\nstatic const char *const gen_rotor_name[GEN_NROT] = {");
    for (int r = 0; r < ir->nrotors; r++) {
        if (r) fprintf(f, ", ");
        emit_string(f, ir->rotors[r].name);
    }
    fprintf(f, "};\nstatic const char *const gen_el_name[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) emit_string(f, ir->nl[e].name), fprintf(f, ", ");
    fprintf(f, "NULL};\nstatic const int gen_el_kind[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) fprintf(f, "%s, ", law_kind_of(ir->nl[e].kind)->ident);
    fprintf(f, "LAW_NONE};\nstatic const int gen_el_line[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) fprintf(f, "%d, ", ir->nl[e].src.line);
    fprintf(f, "0};\nstatic const char *const gen_el_beyond[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) {
        const char *why = law_kind_of(ir->nl[e].kind)->beyond;
        if (why)
            emit_string(f, why);
        else
            fputs("NULL", f);
        fputs(", ", f);
    }
    fprintf(f, "NULL};\nstatic const char *const gen_el_diverges[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) {
        const char *why = law_kind_of(ir->nl[e].kind)->diverges;
        if (why)
            emit_string(f, why);
        else
            fputs("NULL", f);
        fputs(", ", f);
    }
    fprintf(f, "NULL};\nstatic const unsigned char gen_el_normal[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++) fprintf(f, "%d, ", law_kind_of(ir->nl[e].kind)->normal_force);
    fprintf(f, "0};\nstatic const int gen_el_penetration[GEN_NEL + 1] = {");
    for (int e = 0; e < ir->nnl; e++)
        fprintf(f, "%d, ", law_output_of(law_kind_of(ir->nl[e].kind)->penetration));
    fprintf(f, "0};\nstatic const int gen_el_length[GEN_NEL + 1] = {");
    for (int e = 0; e < s->nl.count; e++)
        fprintf(f, "%d, ", law_param_of(s->nl.el[e].kind->length));
    fprintf(f, "0};\n");
    /* free spins: the weights of each rotor's mean twist rate */
    fprintf(f, "enum { GEN_ACCEL = %d, GEN_NSPIN = %d, GEN_NFRAME = %d };\n", s->nl.inertia,
            s->nspin, s->nframe);
    /* the polar inertia's Ω̇ K_st (docs/physics.md §8): from G at the start */
    fprintf(f, "enum { GEN_KST = %d };\nstatic const unsigned char gen_plane[GEN_N + 1] = {",
            s->Kst != NULL);
    for (int i = 0; s->Kst && i < s->n; i++) fprintf(f, "%d, ", s->plane[i]);
    fprintf(f, "0};\n");
    fprintf(f, "enum { GEN_HAS_TWIST = %d };\nstatic const unsigned char gen_twist[GEN_N + 1] = {",
            s->twist != NULL);
    for (int i = 0; s->twist && i < s->n; i++) fprintf(f, "%d, ", s->twist[i]);
    fprintf(f, "0};\n");
    fprintf(f, "enum { GEN_NHOLD = %d };\nstatic const int gen_hold[GEN_NHOLD + 1] = {", s->nhold);
    for (int i = 0; i < s->nhold; i++) fprintf(f, "%d, ", s->hold[i]);
    fprintf(f, "0};\n");
    fprintf(f, "static const ts_frame gen_frame[GEN_NFRAME + 1] = {");
    for (int i = 0; i < s->nframe; i++)
        fprintf(f, "{%d, %d, %a}, ", s->frame[i].dof, s->frame[i].rotor, s->frame[i].inertia);
    fprintf(f, "{0, 0, 0}};\n");
    fprintf(f, "static const int gen_spin_rotor[GEN_NSPIN + 1] = {");
    for (int i = 0; i < s->nspin; i++) fprintf(f, "%d, ", s->spin_rotor[i]);
    fprintf(f, "0};\nstatic const int gen_spin_dof[GEN_NSPIN + 1] = {");
    for (int i = 0; i < s->nspin; i++) fprintf(f, "%d, ", s->spin_dof[i]);
    fprintf(f, "0};\nstatic const double gen_spin_wgt[GEN_NSPIN + 1] = {");
    for (int i = 0; i < s->nspin; i++) fprintf(f, "%a, ", s->spin_wgt[i]);
    fprintf(f, "0};\n\n");
}

/* Code that runs once per run (the checks of --set values, writing the
   system): GCC compiles it without optimisation, as the solver runtime's
   command line (compiler/emit/gen/solver_rt.c); the numbers are the same. */
static void cold_code(FILE *f, int begin)
{
    fprintf(f, "#if defined(__GNUC__) && !defined(__clang__)\n%s\n#endif\n",
            begin ? "#pragma GCC push_options\n#pragma GCC optimize(\"O0\")"
                  : "#pragma GCC pop_options");
}

/* The port coordinates p = T x of element in (runtime/numerics/nl_port.h's
   nl_port_gather1) as sums of T's nonzero entries only, in its order:
   acc = 0 + Σ T_rj x_j skips terms 0·x_j = ±0, which leave a sum started
   at +0 unchanged (it is never −0), so the values are the loop's for
   finite x, without its multiplications by zero (docs/codegen.md). */
static void write_gather(FILE *f, const nl_inst *in, int m, const char *x, const char *p)
{
    for (int r = 0; r < m; r++) {
        fprintf(f, "        %s[%d] = 0.0", p, r);
        for (int j = 0; j < in->ndof; j++) {
            double t = in->T[r * NL_MAX_ELDOF + j];
            if (t == 1.0)
                fprintf(f, " + %s[%d]", x, in->dof[j]);
            else if (t != 0.0)
                fprintf(f, " + %a * %s[%d]", t, x, in->dof[j]);
        }
        fprintf(f, ";\n");
    }
}

/* Up to this many entries of S, gen_nl_eval sums the forces on them in
   locals fs0, fs1, … (stored into fS before it returns) rather than in
   fS, which the compiler must load and store at every term (fS may alias
   q and v): about 250 instructions of a 20-roller dual rotor's RK4 step. */
enum { EMIT_FS_LOCALS = 32 };

/* The sums' start: fS cleared, or its locals at +0. */
static void write_fs_start(FILE *f, int ns)
{
    if (ns > EMIT_FS_LOCALS || ns == 0) {
        fprintf(f, "    memset(fS, 0, (size_t)GEN_NS * sizeof *fS);\n");
        return;
    }
    fprintf(f, "    double ");
    for (int j = 0; j < ns; j++) fprintf(f, "%sfs%d = 0", j ? ", " : "", j);
    fprintf(f, ";\n");
}

/* The locals into fS (before a return: as nl_eval leaves fS), or nothing. */
static void write_fs_out(FILE *f, int ns, const char *indent)
{
    if (ns > EMIT_FS_LOCALS || ns == 0) return;
    fprintf(f, "%s", indent);
    for (int j = 0; j < ns; j++) fprintf(f, "%sfS[%d] = fs%d", j ? ", " : "", j, j);
    fprintf(f, ";\n");
}

/* fS += Tᵀ f over the element's positions in S (nl_port_scatter_force), its
   nonzero terms only, as write_gather: fS[s] += 0 + Σ t f_r, without the
   0 where the sum is in a local (it starts at +0 and adds, so it is never
   −0, and then fs + (0 + x) = fs + x for every x). */
static void write_scatter(FILE *f, const nl_inst *in, int m, int ns)
{
    const int local = ns <= EMIT_FS_LOCALS;
    for (int j = 0; j < in->ndof; j++) {
        int any = 0;
        for (int r = 0; r < m; r++) any |= in->T[r * NL_MAX_ELDOF + j] != 0.0;
        if (!any) continue;
        if (local)
            fprintf(f, "        fs%d +=", in->s[j]);
        else
            fprintf(f, "        fS[%d] += 0.0", in->s[j]);
        const char *plus = local ? " " : " + ";
        for (int r = 0; r < m; r++) {
            double t = in->T[r * NL_MAX_ELDOF + j];
            if (t == 1.0)
                fprintf(f, "%sf[%d]", plus, r), plus = " + ";
            else if (t != 0.0)
                fprintf(f, "%s%a * f[%d]", plus, t, r), plus = " + ";
        }
        fprintf(f, ";\n");
    }
}

/* A rolling bearing's cage geometry (rolling_cage_make) as a constant,
   its law's ctx, as runtime/nlel.c makes it for the interpreter, and
   whether the caller reads the Jacobians (law_motion.jacobian, as nl_eval
   sets it: the law skips them when not); "NULL" for other kinds. */
static const char *write_cage(FILE *f, const nl_inst *in)
{
    if (in->kind->id != LAW_ROLLING && in->kind->id != LAW_ROLLING_PAIR) return "NULL";
    rolling_cage g;
    rolling_cage_make((int)in->param[ROLLING_ELEMENTS], &g);
    fprintf(f, "        static const rolling_cage cage = {%d, {", g.nb);
    for (int j = 0; j < g.nb; j++) fprintf(f, "%s%a", j ? ", " : "", g.c[j]);
    fprintf(f, "}, {");
    for (int j = 0; j < g.nb; j++) fprintf(f, "%s%a", j ? ", " : "", g.s[j]);
    fprintf(f, "}};\n");
    return "(void *)&cage, .jacobian = Jq != NULL";
}

/* The slot of gen_turn (the cage turns kept, write_turns) that element e
   shares: the first rolling bearing of its kind on the same rotors with
   the same radii and cage angle at emit time, whose cage angle it
   computes with the same arithmetic; −1 for other kinds.  A slot is
   reused only when its angle is the one asked for, so sharing is a matter
   of how often it is, never of the values. */
static int turn_slot(const ts_system *s, int e)
{
    const nl_inst *in = &s->nl.el[e];
    law_kind_id id = in->kind->id;
    if (id != LAW_ROLLING && id != LAW_ROLLING_PAIR) return -1;
    for (int o = 0; o < e; o++) {
        const nl_inst *x = &s->nl.el[o];
        int same = x->kind->id == id && x->rotor == in->rotor &&
                   (id == LAW_ROLLING || x->rotor2 == in->rotor2);
        for (int j = ROLLING_INNER_RADIUS; same && j <= ROLLING_CAGE_ANGLE; j++)
            same = x->param[j] == in->param[j];
        if (same) return o;
    }
    return e;
}

/* The rolling bearings' cage turns as last computed, one slot per cage
   angle (turn_slot), per thread: RK4's stages 2 and 3 share θ_c, its
   stage 4 is the next step's stage 1, and bearings on one rotor with the
   same radii share it, so a step of three cages computes 6 turns rather
   than 4 a stage (docs/performance.md). */
static void write_turns(FILE *f, const ts_system *s)
{
    int any = 0;
    for (int e = 0; e < s->nl.count; e++) any |= turn_slot(s, e) >= 0;
    if (!any) return;
    fprintf(f, "static _Thread_local rolling_turn gen_turn[GEN_NEL] = {");
    for (int e = 0; e < s->nl.count; e++) fprintf(f, "%s{NAN, 0, 0}", e ? ", " : "");
    /* each slot's angle as bits, first a signalling NaN's, which no
       arithmetic returns (a quiet NaN angle is kept like any other) */
    fprintf(f, "};\nstatic _Thread_local uint64_t gen_turn_bits[GEN_NEL] = {");
    for (int e = 0; e < s->nl.count; e++) fprintf(f, "%s0x7ff4000000000000u", e ? ", " : "");
    fprintf(f, "};\n\n");
}

/* Can the solver change the value named expr ("P[0][RUB_CLEARANCE]") at
   run time: a parameter that is not refused maps onto it, or the model
   has a timeline (whose slots write the values)? */
static int value_settable(const emit_job *job, const char *expr)
{
    if (job->sys.ev.nslots > 0 || job->sys.ev.nsw > 0) return 1;
    for (int i = 0; i < job->nparams; i++) {
        const emit_param *p = &job->params[i];
        for (int m = 0; !p->refused[0] && m < p->nmaps; m++)
            if (!strcmp(job->values.v[p->maps[m].index].expr, expr)) return 1;
    }
    return 0;
}

/* An element's parameters as a local array `name` of `size` for its
   inlined kernel: those the solver cannot change as constants, the same
   numbers as gen_base holds, so that the C compiler folds the law's tests
   on them and their loads; the others from struct gen_data.  The same
   arithmetic as the interpreter's, so the same numbers.  Returns name. */
static const char *write_folded_params(FILE *f, const emit_job *job, int e, const law_kind *k,
                                       const char *name, const char *size)
{
    fprintf(f, "        const double %s[%s] = {", name, size);
    for (int j = 0; j < k->nparams; j++) {
        char expr[48];
        snprintf(expr, sizeof expr, "P[%d][%s]", e, k->params[j].id);
        int i = job->values.n - 1; /* gen_base's value: the element values are near the end */
        while (i >= 0 && strcmp(job->values.v[i].expr, expr)) i--;
        if (i < 0 || value_settable(job, expr))
            fprintf(f, "%sd->P[%d][%d]", j ? ", " : "", e, j);
        else
            fprintf(f, "%s%a", j ? ", " : "", job->values.v[i].x);
    }
    fprintf(f, "};\n");
    return name;
}

/* A rub's parameters (rub.h, small and inlined), folded: the law's
   branches (law, sector, stator offset).  Other kinds read d->P[e] (a
   kernel that is not inlined would copy the array at every call): NULL. */
static const char *write_element_params(FILE *f, const emit_job *job, int e, const law_kind *k)
{
    if (k->id != LAW_RUB && k->id != LAW_RUB_CASING && k->id != LAW_RUB_TORSION) return NULL;
    return write_folded_params(f, job, e, k, "Pk", "RUB_NPARAM");
}

/* A rolling bearing's parameters (rolling.h, its kernels inlined), folded:
   the exponent's root, the defect, the element count, hence the length of
   the loop over the elements.  NULL for other kinds. */
static const char *write_rolling_params(FILE *f, const emit_job *job, int e, const law_kind *k)
{
    if (k->id != LAW_ROLLING && k->id != LAW_ROLLING_PAIR) return NULL;
    return write_folded_params(f, job, e, k, "Pr", "ROLLING_NPARAM");
}

/* A non-finite force of element e (m values in f) stops the evaluation
   (nl_eval's test): for m ≥ 2 in one test, 0 f_0 + 0 f_1 + … is ±0 when
   all are finite and NaN when one is not. */
static void write_finite_check(FILE *f, int m, int e, int ns)
{
    if (m >= 2) {
        fprintf(f, "        if (!(0.0 * f[0]");
        for (int r = 1; r < m; r++) fprintf(f, " + 0.0 * f[%d]", r);
        fprintf(f, " == 0.0)) {\n");
    } else {
        fprintf(f, "        if (!isfinite(f[0])) {\n");
    }
    fprintf(f, "            if (bad) *bad = %d;\n", e);
    write_fs_out(f, ns, "            ");
    fprintf(f, "            return NMK_NOT_FINITE;\n        }\n");
}

/* gen_nl_eval, or (statics) gen_nl_static: the same without the
   unbalances' lateral–torsional couplings, as runtime/statics_nl.c's
   sta_static_elements. */
static void write_eval(FILE *f, const emit_job *job, int statics)
{
    const ts_system *s = &job->sys;
    if (!statics) /* the body, inlined into gen_nl_eval and RK's gen_rk_nonlinear */
        fprintf(f, "#if defined(__GNUC__) || defined(__clang__)\n"
                   "#define GEN_NL_INLINE __attribute__((always_inline)) inline\n#else\n"
                   "#define GEN_NL_INLINE inline\n#endif\n");
    fprintf(f,
            "/* The nonlinear elements (runtime/nlel.c's nl_eval, element by element)%s. */\n"
            "static %sint %s(void *ctx, double t, const double *q, const double *v,\n"
            "                       const double *a, const double *w, const double *al,\n"
            "                       const double *th, double *fS, double *Jq, double *Jv,\n"
            "                       double *Ja, double *out, int *bad)\n{\n"
            "    const struct gen_data *d = ctx;\n"
            "    int contacts = 0, beyond = -1;\n"
            "    (void)d, (void)t, (void)q, (void)v, (void)a, (void)w, (void)al, (void)th;\n"
            "    (void)out, (void)bad;\n"
            "    if (Jq) memset(Jq, 0, (size_t)GEN_NS * GEN_NS * sizeof *Jq);\n"
            "    if (Jv) memset(Jv, 0, (size_t)GEN_NS * GEN_NS * sizeof *Jv);\n"
            "    if (Ja) memset(Ja, 0, (size_t)GEN_NS * GEN_NS * sizeof *Ja);\n",
            statics ? ", for the static start: without the unbalances' couplings" : "",
            statics ? "" : "GEN_NL_INLINE ", statics ? "gen_nl_static" : "gen_nl_body");
    write_fs_start(f, s->nl.ns);
    int switched = 0; /* an event enables or disables an element */
    for (int i = 0; i < s->ir->nevents; i++) switched |= s->ir->events[i].target == IR_EVENT_ENABLE;
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *in = &s->nl.el[e];
        const law_kind *k = in->kind;
        int m = k->coords * law_ports(k), inertia = k->inertia;
        if (statics && in->el->kind == LAW_UNBALANCE) continue;
        if (switched) /* as nl_eval: a disabled element has no force and its outputs are 0 */
            fprintf(f,
                    "    if (d->on[%d] == 0.0) {\n        if (out) memset(out + %d * GEN_OUT, 0, "
                    "GEN_OUT * sizeof *out);\n    } else\n",
                    e, e);
        fprintf(f, "    { /* %s ", k->label);
        emit_comment_text(f, in->el->name);
        fprintf(f, ", ");
        emit_comment_text(f, job->path);
        fprintf(f, ":%d */\n        static const double T[%d] = {", in->el->src.line,
                NL_MAX_COORD * NL_MAX_ELDOF);
        for (int j = 0; j < NL_MAX_COORD * NL_MAX_ELDOF; j++)
            fprintf(f, "%s%a", j ? ", " : "", in->T[j]);
        fprintf(f, "};\n        static const int dof[%d] = {", in->ndof);
        for (int j = 0; j < in->ndof; j++) fprintf(f, "%s%d", j ? ", " : "", in->dof[j]);
        fprintf(f, "}, s[%d] = {", in->ndof);
        for (int j = 0; j < in->ndof; j++) fprintf(f, "%s%d", j ? ", " : "", in->s[j]);
        fprintf(f,
                "};\n"
                "        double pq[%d] = {0}, pv[%d] = {0}, f[%d], dq[%d], dv[%d], o[GEN_OUT];\n"
                "        (void)dof, (void)s;\n",
                m, m, m, m * m, m * m);
        write_gather(f, in, m, "q", "pq");
        write_gather(f, in, m, "v", "pv");
        if (inertia)
            fprintf(f,
                    "        double pa[%d] = {0}, da[%d] = {0};\n"
                    "        if (a) nl_port_gather1(T, dof, %d, %d, a, pa);\n",
                    m, m * m, in->ndof, m);
        const char *ctx = write_cage(f, in);
        const char *prm = write_element_params(f, job, e, k);
        if (!prm) prm = write_rolling_params(f, job, e, k);
        char dp[32];
        snprintf(dp, sizeof dp, "d->P[%d]", e);
        int clear = k->id == LAW_RUB && prm; /* rub_clear first: out of contact, its zeros */
        char call[768];
        int slot = turn_slot(s, e);
        if (slot >= 0) /* the cage's turn from gen_turn, or into it */
            snprintf(call, sizeof call,
                     "        const double tc = %s(%s, &mo);\n"
                     "        uint64_t tcb;\n"
                     "        memcpy(&tcb, &tc, sizeof tcb); /* the same bits: ±0 apart */\n"
                     "        if (tcb != gen_turn_bits[%d])\n"
                     "            gen_turn[%d] = rolling_turn_at(tc), gen_turn_bits[%d] = tcb;\n"
                     "        int c = %s_turned(%s, &mo, gen_turn[%d], f, dq, dv,\n"
                     "            out ? o : NULL);\n",
                     k->id == LAW_ROLLING ? "rolling_cage_angle" : "rolling_pair_cage_angle",
                     prm ? prm : dp, slot, slot, slot, k->kernel_name, prm ? prm : dp, slot);
        else
            snprintf(call, sizeof call, "        %s = %s(%s, &mo, f, dq, dv, %s, o);\n",
                     clear ? "    c" : "int c", k->kernel_name, prm ? prm : dp,
                     inertia ? "da" : "NULL");
        if (clear)
            fprintf(f,
                    "        int c = 0;\n"
                    "        if (rub_clear(%s, pq)) { /* rub_contact's f, o 0 and c 0, as set */\n"
                    "            f[0] = f[1] = 0.0;\n"
                    "            if (out) memset(out + %d * GEN_OUT, 0, %d * sizeof *out);\n"
                    "        } else {\n",
                    prm, e, k->nout);
        fprintf(
            f,
            "        %sconst law_motion mo = {.q = pq, .v = pv, .a = %s, .omega = w[%d], .alpha "
            "= al[%d],\n"
            "                               .theta = th[%d], .theta2 = th[%d], .t = t, .ctx "
            "= %s};\n"
            "%s",
            clear ? "    " : "", inertia ? "pa" : "NULL", in->rotor, in->rotor, in->rotor,
            in->rotor2, ctx, call);
        write_finite_check(f, m, e, s->nl.ns);
        fprintf(f,
                "        if (c == LAW_BEYOND && beyond < 0) beyond = %d;\n"
                "        if (c == LAW_BEYOND) c = 1;\n"
                "        if (out) memcpy(out + %d * GEN_OUT, o, %d * sizeof *o);\n"
                "        if (Jq && c) nl_port_scatter_jacobian(T, s, %d, %d, GEN_NS, dq, dv, Jq, "
                "Jv);\n",
                e, e, k->nout, in->ndof, m);
        if (clear) fprintf(f, "        }\n");
        write_scatter(f, in, m, s->nl.ns);
        if (inertia)
            fprintf(f, "        if (Ja && c) nl_port_scatter_one(T, s, %d, %d, GEN_NS, da, Ja);\n",
                    in->ndof, m);
        fprintf(f, "        contacts += c;\n    }\n");
    }
    write_fs_out(f, s->nl.ns, "    ");
    fprintf(f, "    if (beyond >= 0) {\n        if (bad) *bad = beyond;\n        return "
               "NMK_BEYOND;\n    }\n"
               "    return contacts;\n}\n\n");
    if (!statics)
        fprintf(f, "static int gen_nl_eval(void *ctx, double t, const double *q, const double *v,\n"
                   "                       const double *a, const double *w, const double *al,\n"
                   "                       const double *th, double *fS, double *Jq, double *Jv,\n"
                   "                       double *Ja, double *out, int *bad)\n{\n"
                   "    return gen_nl_body(ctx, t, q, v, a, w, al, th, fS, Jq, Jv, Ja, out, "
                   "bad);\n}\n\n");
}

/* What the static start's Newton needs where K alone is singular
   (runtime/drive/static_newton.h; the interpreter's runtime/statics_nl.c):
   the translations its step's cut applies to, the terms of the elements'
   stiffness diagonal (nl_add_stiffness_diagonal's, in its order), the
   elements' evaluation without the unbalances' couplings, and a reduced
   model's reason to start from zero. */
static void write_static_start(FILE *f, const emit_job *job)
{
    const ts_system *s = &job->sys;
    const ir_model *ir = job->ir;
    int nkd = 0, unbalances = 0;
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *el = &s->nl.el[e];
        unbalances |= el->el->kind == LAW_UNBALANCE;
        if (el->el->kind != LAW_UNBALANCE && law_param_of(el->kind->stiffness) >= 0)
            nkd += el->ndof;
    }
    fprintf(f, "static const unsigned char gen_lateral[GEN_N + 1] = {");
    unsigned char *lat = calloc((size_t)s->n + 1, 1);
    for (int k = 0; lat && !job->reduce && k < ir->nnodes; k++)
        for (int l = 0; l < 2; l++)
            if (ir->nodes[k].dof[l] >= 0) lat[ir->nodes[k].dof[l]] = 1;
    for (int i = 0; i < s->n; i++) fprintf(f, "%s%d,", i % 32 ? " " : "\n    ", lat ? lat[i] : 1);
    free(lat);
    fprintf(f, "0};\nenum { GEN_NKD = %d };\nstatic const gen_kd_term gen_kd[GEN_NKD + 1] = {",
            nkd);
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *el = &s->nl.el[e];
        int ip = law_param_of(el->kind->stiffness);
        if (el->el->kind == LAW_UNBALANCE || ip < 0) continue;
        for (int j = 0; j < el->ndof; j++) {
            double w = 0;
            for (int port = 0; port < law_ports(el->kind); port++)
                for (int r = port * el->kind->coords, c = 0; c < 2; c++, r++) {
                    double t = el->T[r * NL_MAX_ELDOF + j];
                    w += t * t;
                }
            fprintf(f, "\n    {%d, %d, %d, %a},", e, ip, el->dof[j], w);
        }
    }
    fprintf(f, "\n    {0, 0, 0, 0}};\nstatic const unsigned char gen_el_static[GEN_NEL + 1] = {");
    for (int e = 0; e < s->nl.count; e++) fprintf(f, "%d, ", s->nl.el[e].el->kind != LAW_UNBALANCE);
    fprintf(f, "0};\nstatic const char gen_start_why[] = ");
    emit_string(f, s->static_why);
    fprintf(f, ";\n");
    if (unbalances)
        write_eval(f, job, 1);
    else
        fprintf(f, "#define gen_nl_static gen_nl_eval\n\n");
}

static void write_elements(FILE *f, const emit_job *job)
{
    const ts_system *s = &job->sys;
    write_turns(f, s);
    write_eval(f, job, 0);
    write_static_start(f, job);
    /* the contacts' stiffness on the diagonal, for RK4's step limit (rk_core.h;
       runtime/nlel.c's nl_add_stiffness_diagonal, its weights summed here) */
    fprintf(f, "static void gen_contact_diagonal(const struct gen_data *d, double *kc)\n{\n"
               "    (void)d, (void)kc;\n");
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *el = &s->nl.el[e];
        int ip = law_param_of(el->kind->stiffness);
        if (ip < 0) continue;
        for (int j = 0; j < el->ndof; j++) {
            double w = 0;
            for (int port = 0; port < law_ports(el->kind); port++) /* the contact acts on x, y */
                for (int r = port * el->kind->coords, c = 0; c < 2; c++, r++) {
                    double t = el->T[r * NL_MAX_ELDOF + j];
                    w += t * t;
                }
            fprintf(f, "    kc[%d] += d->P[%d][%d] * %a;\n", el->dof[j], e, ip, w);
        }
    }
    fprintf(f, "}\n\n");
    /* the elements for --write-system */
    cold_code(f, 1);
    fprintf(f,
            "static void gen_write_elements(FILE *f, const struct gen_data *d)\n{\n"
            "    fprintf(f, \"rub %d\\n\");\n    (void)d;\n",
            s->nl.count);
    if (s->nl.count) /* each parameter by its key (bench/hand/hand_newmark.c) */
        fprintf(f, "    static const law_param gen_rub_schema[RUB_NPARAM] = "
                   "{RUB_PARAMS(LAW_ROW)};\n");
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *in = &s->nl.el[e];
        fprintf(f, "    fprintf(f, \"%d %d", in->rotor, in->ndof);
        for (int j = 0; j < in->ndof; j++) fprintf(f, " %d", in->dof[j]);
        for (int r = 0; r < 2; r++)
            for (int j = 0; j < in->ndof; j++) fprintf(f, " %.17g", in->T[r * NL_MAX_ELDOF + j]);
        fprintf(f,
                " params %%d\", RUB_NPARAM);\n"
                "    for (int j = 0; j < RUB_NPARAM; j++)\n"
                "        fprintf(f, \" %%s %%.17g\", gen_rub_schema[j].json, d->P[%d][j]);\n"
                "    fprintf(f, \"\\n\");\n",
                e);
    }
    fprintf(f, "}\n\n");
    cold_code(f, 0);
}

/* Where slot k of the timeline lives in struct gen_data, as the C text of
   a member designator ("P[0][RUB_CLEARANCE]", "ub[1].me"). */
static void slot_member(const ts_system *s, int k, char *buf, size_t size)
{
    const double *d = s->ev.dst[k];
    snprintf(buf, size, "ev_on"); /* not reached: every slot is one of these */
    for (int b = 0; s->ev.bk && b < s->ir->nbearings; b++)
        if (d >= s->ev.bk + 4 * b && d < s->ev.bk + 4 * b + 4)
            snprintf(buf, size, "bk[%d][%d]", b, (int)(d - s->ev.bk - 4 * b));
    for (int u = 0; u < s->nub; u++)
        if (d == &s->ub[u].me || d == &s->ub[u].phase)
            snprintf(buf, size, "ub[%d].%s", u, d == &s->ub[u].me ? "me" : "phase");
    for (int e = 0; e < s->nl.count; e++) {
        const nl_inst *in = &s->nl.el[e];
        if (d >= in->param && d < in->param + LAW_MAX_PARAMS)
            snprintf(buf, size, "P[%d][%s]", e, in->kind->params[d - in->param].id);
        if (d == &in->on) snprintf(buf, size, "on[%d]", e);
    }
}

/* The event timeline (runtime/numerics/timeline.h): its actions, its
   triggers and the laws they switch, and where each slot's value lives. */
static void write_events(FILE *f, const emit_job *job)
{
    const ts_system *s = &job->sys;
    fprintf(f, "static const tl_action gen_ev_act[GEN_NEV + 1] = {");
    for (int i = 0; i < s->ev.nact; i++) {
        const tl_action *a = &s->ev.act[i];
        fprintf(f, "{%a, %a, %a, %d, %d}, ", a->t, a->dur, a->value, a->slot, a->trigger);
    }
    fprintf(f, "{0, 0, 0, 0, -1}};\nstatic const tl_trigger gen_ev_trig[GEN_NTRIG + 1] = {");
    for (int k = 0; k < s->ev.ntrig; k++) {
        const tl_trigger *g = &s->ev.trig[k];
        fprintf(f, "{%d, %d, %d, %a, 0, %d, %a}, ", g->el, g->out, g->above, g->value, g->rearm,
                g->rearm_value);
    }
    fprintf(f, "{0, 0, 0, 0, 0, 0, 0}};\nstatic const tl_switch gen_ev_sw[GEN_NSW + 1] = {");
    for (int k = 0; k < s->ev.nsw; k++) {
        const tl_switch *w = &s->ev.sw[k];
        fprintf(f, "{%d, %d, %a, %a}, ", w->trigger, w->slot, w->dur, w->value);
    }
    fprintf(f, "{0, 0, 0, 0}};\nstatic const size_t gen_ev_off[GEN_NSLOT + 1] = {");
    for (int k = 0; k < s->ev.nslots; k++) {
        char m[64];
        slot_member(s, k, m, sizeof m);
        fprintf(f, "offsetof(struct gen_data, %s), ", m);
    }
    const ev_timeline *t = &s->ev; /* the linear slots' patterns in K (tl_stiffness) */
    fprintf(f, "0};\nstatic const unsigned char gen_ev_linear[GEN_NSLOT + 1] = {");
    for (int k = 0; k < t->nslots; k++) fprintf(f, "%d, ", t->linear[k]);
    fprintf(f, "0};\nstatic const int gen_ev_kfirst[GEN_NSLOT + 1] = {");
    for (int k = 0; t->kfirst && k <= t->nslots; k++) fprintf(f, "%d, ", t->kfirst[k]);
    int nk = t->kfirst ? t->kfirst[t->nslots] : 0;
    fprintf(f, "%s};\nstatic const int gen_ev_kidx[%d] = {", t->kfirst ? "" : "0", nk + 1);
    for (int i = 0; i < nk; i++) fprintf(f, "%d, ", t->kidx[i]);
    fprintf(f, "0};\nstatic const double gen_ev_kval[%d] = {", nk + 1);
    for (int i = 0; i < nk; i++) fprintf(f, "%a, ", t->kval[i]);
    fprintf(f, "0};\n\n");
}

/* One run-time check: C text of the condition on x that the value must
   meet, and the message's words for it (as the checker says them). */
static int param_rule(const law_param *q, char *cond, size_t n, char *words, size_t wn)
{
    if (q->flags & (LAW_RANGE | LAW_INT)) {
        snprintf(cond, n, "x >= %a && x <= %a%s", q->lo, q->hi,
                 q->flags & LAW_INT ? " && x == floor(x)" : "");
        snprintf(words, wn, "must be %sfrom %g to %g", q->flags & LAW_INT ? "a whole number " : "",
                 q->lo, q->hi);
        return 1;
    }
    if (q->flags & LAW_POSITIVE) {
        snprintf(cond, n, "x > 0");
        snprintf(words, wn, "must be positive");
        return 1;
    }
    if (q->flags & LAW_NONNEG) {
        snprintf(cond, n, "x >= 0");
        snprintf(words, wn, "must not be negative");
        return 1;
    }
    return 0;
}

/* The model's own constraints on the values a parameter can reach at run
   time, from the laws' schemas (runtime/laws/law.h) and the bearings'
   rules (compiler/check_bearing.c): 0, or −1 naming what.  A constraint
   the emit-time value does not meet was not the checker's for that value
   (a radius derived as 0 where the geometry gives none): it is left out. */
/* The bearings whose coefficients are tables against speed: their seats,
   constants and tables, for the varying terms of the Newmark core
   (compiler/emit/gen/solver_rt.c, gen_vary_*), as runtime/newmark.c reads
   them from the IR. */
static void write_vary(FILE *f, const emit_job *job)
{
    const ir_model *ir = job->ir;
    int nv = 0;
    for (int b = 0; b < ir->nbearings; b++) nv += asm_bearing_varies(&ir->bearings[b]);
    fprintf(f, "enum { GEN_NVARY = %d };\n", nv);
    for (int b = 0; b < ir->nbearings; b++) {
        const ir_bearing *br = &ir->bearings[b];
        if (!asm_bearing_varies(br)) continue;
        for (int i = 0; i < BEARING_NCOEF; i++) {
            const ir_coef_table *t = &br->tab[i];
            if (t->n == 0) continue;
            fprintf(f, "static const double gen_vary_s%d_%d[] = {", b, i);
            for (int k = 0; k < t->n; k++) fprintf(f, "%s%a", k ? ", " : "", t->speed[k]);
            fprintf(f, "};\nstatic const double gen_vary_v%d_%d[] = {", b, i);
            for (int k = 0; k < t->n; k++) fprintf(f, "%s%a", k ? ", " : "", t->value[k]);
            fprintf(f, "};\n");
        }
    }
    const char *names[] = {"seat", "bearing", "rotor", "const", "n", "speed", "value"};
    const char *types[] = {"bearing_seat", "int",           "int",          "double",
                           "int",          "double *const", "double *const"};
    for (int part = 0; part < 7; part++) {
        fprintf(f, "static const %s gen_vary_%s[GEN_NVARY + 1]%s = {", types[part], names[part],
                part >= 3 ? "[BEARING_NCOEF]" : "");
        for (int b = 0; b < ir->nbearings; b++) {
            const ir_bearing *br = &ir->bearings[b];
            if (!asm_bearing_varies(br)) continue;
            if (part == 0) {
                bearing_seat seat;
                asm_bearing_seat(ir, br, &seat);
                fprintf(f, "\n    {%d, {", seat.nsides);
                for (int i = 0; i < BEARING_STAMP_DOFS; i++)
                    fprintf(f, "%s%d", i ? ", " : "", seat.dof[i]);
                fprintf(f, "}, {");
                for (int p = 0; p < 2; p++) {
                    fprintf(f, "%s{", p ? ", " : "");
                    for (int i = 0; i < 8; i++) fprintf(f, "%s%a", i ? ", " : "", seat.T[p][i]);
                    fprintf(f, "}");
                }
                fprintf(f, "}},");
            } else if (part == 1 || part == 2) {
                fprintf(f, "%d, ", part == 1 ? b : br->speed_rotor);
            } else {
                double consts[BEARING_NCOEF];
                for (int i = 0; i < 4; i++)
                    consts[BEARING_KXX + i] = br->k[i], consts[BEARING_CXX + i] = br->c[i],
                                         consts[BEARING_MXX + i] = br->m[i];
                consts[BEARING_KZZ] = br->kzz, consts[BEARING_CZZ] = br->czz;
                fprintf(f, "\n    {");
                for (int i = 0; i < BEARING_NCOEF; i++) {
                    const ir_coef_table *t = &br->tab[i];
                    if (i) fprintf(f, ", ");
                    if (part == 3)
                        fprintf(f, "%a", consts[i]);
                    else if (part == 4)
                        fprintf(f, "%d", t->n);
                    else if (t->n == 0)
                        fprintf(f, "NULL");
                    else
                        fprintf(f, "gen_vary_%c%d_%d", part == 5 ? 's' : 'v', b, i);
                }
                fprintf(f, "},");
            }
        }
        fprintf(f, part == 0 ? "\n    {0, {0}, {{0}}}};\n" : part < 3 ? "0};\n" : "\n    {0}};\n");
    }
    fprintf(f, "\n");
}

static void write_validate(FILE *f, const emit_job *job)
{
    const ir_model *ir = job->ir;
    fprintf(f, "static int gen_validate(const struct gen_data *d, char *err, size_t size)\n{\n"
               "    (void)d, (void)err, (void)size;\n");
    for (int e = 0; e < ir->nnl; e++) {
        const law_kind *k = law_kind_of(ir->nl[e].kind);
        const double *p = ir->nl[e].param;
        for (int i = 0; i < k->nparams; i++) {
            const law_param *q = &k->params[i];
            char cond[160], words[80];
            if (!q->name || !law_holds(q->when, p) ||
                !param_rule(q, cond, sizeof cond, words, sizeof words))
                continue;
            if (!law_param_ok(q, p[i])) continue;
            fprintf(f,
                    "    { double x = d->P[%d][%s];\n      if (!(%s)) return snprintf(err, size, "
                    "\"%s '%%s': '%s' %s, not %%g\", ",
                    e, q->id, cond, k->label, q->name, words);
            emit_string(f, ir->nl[e].name);
            fprintf(f, ", x), -1; }\n");
        }
    }
    for (int b = 0; b < ir->nbearings; b++) {
        if (ir->bearings[b].rigid) continue;
        for (int j = 0; j < 4; j += 3) {
            const char *kn[] = {"kxx", "", "", "kyy"}, *cn[] = {"cxx", "", "", "cyy"};
            fprintf(f,
                    "    if (!(d->bk[%d][%d] >= 0)) return snprintf(err, size, \"bearing '%%s': "
                    "'%s' must not be negative, not %%g\", ",
                    b, j, kn[j]);
            emit_string(f, ir->bearings[b].name);
            fprintf(f, ", d->bk[%d][%d]), -1;\n", b, j);
            fprintf(f,
                    "    if (!(d->bc[%d][%d] >= 0)) return snprintf(err, size, \"bearing '%%s': "
                    "'%s' must not be negative, not %%g\", ",
                    b, j, cn[j]);
            emit_string(f, ir->bearings[b].name);
            fprintf(f, ", d->bc[%d][%d]), -1;\n", b, j);
            const char *mn[] = {"mxx", "", "", "myy"};
            fprintf(f,
                    "    if (!(d->bm[%d][%d] >= 0)) return snprintf(err, size, \"bearing '%%s': "
                    "'%s' must not be negative, not %%g\", ",
                    b, j, mn[j]);
            emit_string(f, ir->bearings[b].name);
            fprintf(f, ", d->bm[%d][%d]), -1;\n", b, j);
        }
    }
    fprintf(f, "    return 0;\n}\n\n");
}

static void write_params(FILE *f, const emit_job *job)
{
    int nm = 0;
    fprintf(f, "static const gen_map gen_maps[] = {\n");
    for (int i = 0; i < job->nparams; i++)
        for (int m = 0; m < job->params[i].nmaps; m++, nm++) {
            const emit_map *mp = &job->params[i].maps[m];
            fprintf(f, "    {offsetof(struct gen_data, %s), %d, %a},\n",
                    job->values.v[mp->index].expr, mp->exact, mp->slope);
        }
    fprintf(f, "    {0, 0, 0}};\nstatic const gen_param gen_params[GEN_NPARAMS + 1] = {\n");
    nm = 0;
    for (int i = 0; i < job->nparams; i++) {
        const emit_param *p = &job->params[i];
        fprintf(f, "    {");
        emit_string(f, p->name);
        fprintf(f, ", ");
        emit_string(f, p->unit);
        fprintf(f, ", {%d, %d, %d, %d}, %a, ", p->dim.m, p->dim.kg, p->dim.s, p->dim.rad, p->value);
        if (p->refused[0])
            emit_string(f, p->refused);
        else
            fprintf(f, "NULL");
        fprintf(f, ", %d, %d},\n", nm, p->nmaps);
        nm += p->nmaps;
    }
    fprintf(f, "    {NULL, NULL, {0, 0, 0, 0}, 0, NULL, 0, 0}};\n\n");
}

/* A reduced model (runtime/reduce.h): the full model's size, the rows of T
   the probes read (q = T p there), and the summaries' reduction block. */
static void write_reduction(FILE *f, const emit_job *job)
{
    const rd_basis *b = &job->rb;
    int nrec = job->reduce ? b->nrows : 0;
    fprintf(f, "enum { GEN_REDUCED = %d, GEN_NFULL = %d, GEN_NREC = %d };\n", job->reduce ? 1 : 0,
            job->reduce ? b->n : job->sys.n, nrec);
    fprintf(f, "static const int gen_rec_row[GEN_NREC + 1] = {");
    for (int k = 0; k < nrec; k++) fprintf(f, "%d, ", b->rows[k]);
    fprintf(f, "0};\nstatic const double gen_rec_T[GEN_NREC * GEN_N + 1] = {");
    for (int k = 0; k < nrec * b->nr; k++) fprintf(f, "%s%a,", k % 4 ? " " : "\n    ", b->Trows[k]);
    fprintf(f, "0};\n");
    const dv_stats *r = &job->red_stats;
    fprintf(f,
            "static const dv_stats gen_reduction = {.reduce_method = \"%s\", .reduce_nb = %d,\n"
            "    .reduce_nm = %d, .reduce_asked = %d, .reduce_n = %d, .reduce_w_kept = %a,\n"
            "    .reduce_w_next = %a, .reduce_w_excite = %a, .reduce_w_contact = %a,\n"
            "    .reduce_static_residual = %a, .reduce_harmonic_error = %a};\n",
            job->reduce ? r->reduce_method : "", r->reduce_nb, r->reduce_nm, r->reduce_asked,
            r->reduce_n, r->reduce_w_kept, r->reduce_w_next, r->reduce_w_excite,
            r->reduce_w_contact, r->reduce_static_residual, r->reduce_harmonic_error);
}

int emit_step_any(const emit_job *job)
{
    return job->core && job->sys.n >= EMIT_STEP_ANY_DOFS;
}

int emit_model(FILE *f, const emit_job *job, char *err, size_t errsize)
{
    const ir_model *ir = job->ir;
    const ts_system *s = &job->sys;
    fprintf(f,
            "/* ==== the model ==== */\n\n"
            "enum { GEN_N = %d, GEN_K = %d, GEN_LD = %d, GEN_NS = %d, GEN_NROT = %d, GEN_NEL = "
            "%d,\n"
            "       GEN_OUT = %d, GEN_NUB = %d, GEN_NFORCE = %d, GEN_NBEAR = %d, GEN_HAS_LOAD "
            "= %d,\n"
            "       GEN_MASS_SINGULAR = %d, GEN_NPARAMS = %d, GEN_NANALYSES = %d,\n"
            "       GEN_MAX_SWEEP_POINTS = %d, GEN_NEV = %d, GEN_NSLOT = %d,\n"
            "       GEN_EV_KLEN = %s, GEN_NTRIG = %d, GEN_NSW = %d };\n",
            s->n, s->K->k, s->K->ld, s->nl.ns, s->nrot, s->nl.count, NL_MAX_OUT, s->nub, s->nforces,
            ir->nbearings, s->has_gravity, s->mass_singular, job->nparams, job->nanalyses,
            EMIT_MAX_SWEEP_POINTS, s->ev.nact, s->ev.nslots, s->ev.K0 ? "GEN_LD * GEN_N" : "1",
            s->ev.ntrig, s->ev.nsw);
    fprintf(f,
            "enum { GEN_MAN = %d, GEN_MAN_NK = %d, GEN_MAN_NP = %d, /* the maneuver flown */\n"
            "       GEN_MLEN = GEN_MAN ? GEN_LD * GEN_N : 1, GEN_MN = GEN_MAN ? GEN_N : 1 };\n",
            s->man ? 1 : 0, s->man ? s->man->nk : 0, s->man ? s->man->man->nprofile : 0);
    int newmark = 0, rk = 0; /* the integrators the solver's analyses use */
    for (int k = 0; k < job->nanalyses; k++) {
        int m = ir->analyses[job->analyses[k]].method;
        newmark |= m == IR_NEWMARK, rk |= m != IR_NEWMARK;
    }
    fprintf(f,
            "enum { GEN_NEWMARK = %d, GEN_RK = %d }; /* the integrators its analyses use: the "
            "other is not compiled */\n",
            newmark, rk);
    fprintf(f,
            "#define GEN_STEP_LINKED %d /* 1: the solver core's Newmark step (solver_step.h) */\n",
            emit_step_any(job));
    write_reduction(f, job);
    fprintf(f, "#define GEN_MODEL_PATH ");
    emit_string(f, job->path);
    fprintf(f, "\n#define GEN_MODEL_HASH \"%s\"\n#define GEN_BUILD_SETS ", ir->hash);
    emit_string(f, job->sets_text ? job->sets_text : "");
    fprintf(f, "\n");
    write_struct(f, job);
    write_base(f, job);
    write_tables(f, job);
    write_vary(f, job);
    write_elements(f, job);
    emit_rk_accel(f, job);
    emit_small(f, job);
    write_events(f, job);
    cold_code(f, 1);
    write_validate(f, job);
    cold_code(f, 0);
    write_params(f, job);
    return emit_analyses(f, job, err, errsize);
}
