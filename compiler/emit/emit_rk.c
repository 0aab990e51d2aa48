/*
 * emit_rk.c — the Runge–Kutta right-hand side of a small model written
 * out for a generated solver: gen_rk_accel, which runtime/numerics/
 * rk_core.h's rkc_rhs_small calls instead of its loops (r = f + f_nl
 * scattered through S, then v̇ = M⁻¹ r − (M⁻¹K) q − (M⁻¹D) v over run-time
 * index lists).  Here the sizes, S and the columns where M⁻¹, M⁻¹K, M⁻¹C
 * or an M⁻¹G_r may be nonzero are constants, found from the band matrices'
 * structure: M⁻¹ is nonzero only between DOFs that M connects, and M⁻¹X
 * at (i, j) only where X has an entry in column j on a row M connects to
 * i.  Entries a run-time setting or an event can change count as nonzero.
 * The values are still read from rk_core.h's arrays, so the arithmetic is
 * rkc_small_accel's, term for term in its order, less the products by
 * entries that are exact zeros (docs/codegen.md, "Same numbers").
 */
#include "compiler/emit/emit_rk.h"

#include "runtime/numerics/rk_core.h"

#include <stdlib.h>
#include <string.h>

/* Can a run-time setting or an event change a band matrix's entries? */
static int matrices_settable(const emit_job *job)
{
    if (job->sys.ev.nslots > 0 || job->sys.ev.nsw > 0) return 1;
    for (int i = 0; i < job->nparams; i++) {
        const emit_param *p = &job->params[i];
        for (int m = 0; !p->refused[0] && m < p->nmaps; m++) {
            const char *e = job->values.v[p->maps[m].index].expr;
            if (e[0] && strchr("MCKG", e[0]) && e[1] == '[') return 1;
        }
    }
    return 0;
}

/* Is band entry (i, j) of m possibly nonzero (any in the band if all)? */
static int band_nonzero(const band_mat *m, int i, int j, int all)
{
    if (i - j > m->k || j - i > m->k) return 0;
    return all || m->a[(size_t)j * m->ld + 2 * m->k + i - j] != 0.0;
}

/* Which terms row i, column j of rkc_small_accel has: bit 0 M⁻¹, bit 1
   M⁻¹K, bit 2 M⁻¹D (M⁻¹C or an M⁻¹G_r); comp: each DOF's group of DOFs
   that M connects. */
static int terms(const ts_system *s, const int *comp, int i, int j, int all)
{
    int t = comp[i] == comp[j];
    for (int l = 0; l < s->n; l++) {
        if (comp[l] != comp[i]) continue;
        if (band_nonzero(s->K, l, j, all)) t |= 2;
        if (band_nonzero(s->C, l, j, all)) t |= 4;
        for (int r = 0; r < s->nrot; r++)
            if (band_nonzero(s->G[r], l, j, all)) t |= 4;
    }
    return t;
}

/* comp[i]: the smallest DOF that M connects i to (through its entries). */
static void mass_groups(const ts_system *s, int *comp, int all)
{
    for (int i = 0; i < s->n; i++) comp[i] = i;
    for (int changed = 1; changed;) {
        changed = 0;
        for (int i = 0; i < s->n; i++)
            for (int j = 0; j < s->n; j++)
                if (comp[j] < comp[i] &&
                    (band_nonzero(s->M, i, j, all) || band_nonzero(s->M, j, i, all)))
                    comp[i] = comp[j], changed = 1;
    }
}

/* " - m[ij] * x[j]" after a product, "-(m[ij] * x[j])" first (sep ""). */
static void write_product(FILE *f, const char *sep, const char *m, int ij, char x, int j)
{
    if (*sep)
        fprintf(f, "%s%s[%d] * %c[%d]", sep, m, ij, x, j);
    else
        fprintf(f, "-(%s[%d] * %c[%d])", m, ij, x, j);
}

/* One term of row i's sum, (mi r − mk q) − md v with the products whose
   entries are exact zeros left out: those are ±0, and a sum started at
   +0 is never −0, so it comes out the same. */
static void write_term(FILE *f, int t, int ij, int j)
{
    const char *sep = "";
    fprintf(f, "    a += ");
    if (t & 1) fprintf(f, "mi[%d] * r%d", ij, j), sep = " - ";
    if (t & 2) write_product(f, sep, "mk", ij, 'q', j), sep = " - ";
    if (t & 4) write_product(f, sep, "md", ij, 'v', j);
    fprintf(f, ";\n");
}

void emit_rk_accel(FILE *f, const emit_job *job)
{
    const ts_system *s = &job->sys;
    int n = s->n, all = matrices_settable(job);
    fprintf(f,
            "/* rk_core.h's nonlinear forces of a small model: gen_nl_eval's body inlined\n"
            "   with no acceleration and no Jacobians (compiler/emit/emit_rk.c). */\n"
            "static GEN_NL_INLINE int gen_rk_nonlinear(void *ctx, double t, const double *q,\n"
            "                                   const double *v, const double *w,\n"
            "                                   const double *al, const double *th, double *fS,\n"
            "                                   double *out, int *bad)\n{\n"
            "    return gen_nl_body(ctx, t, q, v, NULL, w, al, th, fS, NULL, NULL, NULL, out, "
            "bad);\n}\n\n");
    fprintf(f, "/* rk_core.h's v̇ of a small model, written out (compiler/emit/emit_rk.c). */\n"
               "static inline int gen_rk_accel(const rkc_state *s, const double *q, const "
               "double *v,\n                               double *acc)\n{\n");
    int *comp = n <= RKC_SMALL ? malloc((size_t)n * sizeof *comp) : NULL;
    if (!comp) {
        fprintf(f,
                "    (void)s, (void)q, (void)v, (void)acc;\n    return 0; /* the loops */\n}\n\n");
        return;
    }
    mass_groups(s, comp, all);
    fprintf(f, "    const double *f = s->f, *mi = s->Mi, *mk = s->MK, *md = s->MD;\n"
               "    (void)f, (void)mi, (void)mk, (void)md, (void)q, (void)v;\n");
    for (int j = 0; j < n; j++) { /* r = f, then r[S[k]] += fS[k] */
        int k = -1;
        for (int m = 0; s->nl.count > 0 && m < s->nl.ns; m++)
            if (s->nl.S[m] == j) k = m;
        if (k >= 0)
            fprintf(f, "    const double r%d = f[%d] + s->fS[%d];\n", j, j, k);
        else
            fprintf(f, "    const double r%d = f[%d];\n", j, j);
        fprintf(f, "    (void)r%d;\n", j);
    }
    fprintf(f, "    double a;\n");
    for (int i = 0; i < n; i++) {
        fprintf(f, "    a = 0;\n");
        for (int j = 0; j < n; j++) {
            int t = terms(s, comp, i, j, all);
            if (t) write_term(f, t, i * n + j, j);
        }
        fprintf(f, "    acc[%d] = a;\n", i);
    }
    fprintf(f, "    return 1;\n}\n\n");
    free(comp);
}
