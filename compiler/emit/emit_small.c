/*
 * emit_small.c — the band loops of a small model's Newmark step, written
 * out for its sizes as nmk_step's hooks (runtime/numerics/newmark_core.h,
 * nmk_sys.band_rows and band_solve): the rows of M and D times the
 * predictor's vectors and the band solve as straight-line C, the same
 * operations in the same order as band_ops_dot2 and band_ops_solve_split
 * less the terms outside the band (exact zeros), so the numbers stay the
 * interpreter's (docs/codegen.md, "What is specialised").
 */
#include "compiler/emit/emit.h"

#include "runtime/assemble.h"
#include "runtime/numerics/band_ops.h"

#include <stdio.h>
#include <string.h>

int emit_small_step(const emit_job *job)
{
    const ts_system *s = &job->sys;
    int newmark = 0, vary = 0;
    for (int k = 0; k < job->nanalyses; k++)
        newmark |= job->ir->analyses[job->analyses[k]].method == IR_NEWMARK;
    for (int b = 0; b < job->ir->nbearings; b++) vary |= asm_bearing_varies(&job->ir->bearings[b]);
    return newmark && !emit_step_any(job) && s->n <= EMIT_SMALL_DOFS && s->k > 0 && !job->reduce &&
           !s->man && !vary && s->ev.nact == 0 && s->ev.ntrig == 0 && s->ev.nsw == 0 &&
           job->small_ku > 0;
}

/* Is entry (i, j) of the band matrix m (its values named stem[index] in
   struct gen_data: "M", "C", "G[0]") 0 in every run of the solver: 0 here,
   and no parameter it can set maps onto it (emit_params.c: a value moves
   only where one does; a small model's step has no timeline)? */
static int zero_always(const emit_job *job, const band_mat *m, const char *stem, int i, int j)
{
    long at = (2L * m->k + i - j) + (long)j * m->ld;
    if (m->a[at] != 0.0) return 0;
    if (job->sys.ev.nslots > 0) return 0;
    char expr[48];
    snprintf(expr, sizeof expr, "%s[%ld]", stem, at);
    for (int p = 0; p < job->nparams; p++)
        for (int k = 0; !job->params[p].refused[0] && k < job->params[p].nmaps; k++)
            if (!strcmp(job->values.v[job->params[p].maps[k].index].expr, expr)) return 0;
    return 1;
}

/* D = C + Σ Ω_r G_r at (i, j) is 0 in every run. */
static int damping_zero_always(const emit_job *job, int i, int j)
{
    const ts_system *s = &job->sys;
    if (!zero_always(job, s->C, "C", i, j)) return 0;
    for (int r = 0; r < s->nrot; r++) {
        char stem[24];
        snprintf(stem, sizeof stem, "G[%d]", r);
        if (!zero_always(job, s->G[r], stem, i, j)) return 0;
    }
    return 1;
}

/* b[i] += band_ops_dot2 of row i of Mr, Dr (width w) against xm, xd from
   i: its four partial sums over the columns in the band only, and of those
   the products whose matrix entry is 0 in every run left out.  A product
   0 · x (x finite) is ±0, and adding ±0 leaves each partial sum as it was
   (it starts at +0 and so is never −0): the same numbers. */
static void write_rows(FILE *f, const emit_job *job)
{
    int n = job->sys.n, k = job->sys.k, w = band_ops_width(k);
    fprintf(f, "static void gen_small_rows(const double *restrict Mr, const double *restrict xm,\n"
               "                           const double *restrict Dr, const double *restrict xd,\n"
               "                           double *restrict b)\n{\n");
    for (int i = 0; i < n; i++) {
        fprintf(f, "    { /* row %d */\n", i);
        for (int r = 0; r < 4; r++) {
            fprintf(f, "        double s%d = 0.0;\n", r);
            for (int c = r; c < w; c += 4) {
                int j = i - k + c;
                if (j < 0 || j >= n || c > 2 * k) continue; /* 0 in Mr and Dr */
                int mz = zero_always(job, job->sys.M, "M", i, j),
                    dz = damping_zero_always(job, i, j);
                if (!mz && !dz)
                    fprintf(f, "        s%d += Mr[%d] * xm[%d] + Dr[%d] * xd[%d];\n", r, i * w + c,
                            i + c, i * w + c, i + c);
                else if (!mz || !dz)
                    fprintf(f, "        s%d += %cr[%d] * x%c[%d];\n", r, mz ? 'D' : 'M', i * w + c,
                            mz ? 'd' : 'm', i + c);
            }
        }
        fprintf(f, "        b[%d] += (s0 + s1) + (s2 + s3);\n    }\n", i);
    }
    fprintf(f, "}\n\n");
}

/* band_ops_solve_split for n, k and U with ku superdiagonals (ku ≥ 1). */
static void write_solve(FILE *f, int n, int k, int ku)
{
    fprintf(f, "static void gen_small_solve(const band_ops_split *F, double *restrict b)\n{\n"
               "    const double *restrict l = F->l, *restrict u = F->u, *restrict rd = F->rd;\n"
               "    const int pivoted = F->pivoted;\n"
               "    double bj = b[0], next, t;\n");
    for (int j = 0; j < n - 1; j++) { /* L, with the interchanges */
        fprintf(f,
                "    if (pivoted && F->piv[%d] != %d) {\n"
                "        t = b[F->piv[%d]];\n        b[F->piv[%d]] = bj, bj = t;\n    }\n"
                "    b[%d] = bj;\n    next = b[%d] - l[%d] * bj;\n",
                j, j, j, j, j, j + 1, j * k);
        int lm = k < n - 1 - j ? k : n - 1 - j;
        for (int i = 2; i <= lm; i++)
            fprintf(f, "    b[%d] -= l[%d] * bj;\n", j + i, j * k + i - 1);
        fprintf(f, "    bj = next;\n");
    }
    fprintf(f, "    b[%d] = bj;\n    bj = b[%d];\n", n - 1, n - 1);
    for (int j = n - 1; j >= 0; j--) { /* U: col[i] = U(i, j) = u[j (ku + 1) + ku − j + i] */
        int col = j * (ku + 1) + ku - j;
        fprintf(f, "    t = bj * rd[%d];\n    b[%d] = t;\n", j, j);
        if (j == 0) break;
        int lo = j - ku > 0 ? j - ku : 0;
        fprintf(f, "    bj = b[%d] - u[%d] * t;\n", j - 1, col + j - 1);
        for (int i = lo; i < j - 1; i++) fprintf(f, "    b[%d] -= u[%d] * t;\n", i, col + i);
    }
    fprintf(f, "}\n\n");
}

/* Can a speed law have breakpoints (speed_law_next_break): one that is not
   constant, a maneuver's profile or a law an event switches? */
static int speed_breaks(const emit_job *job)
{
    int breaks = job->sys.man || job->sys.ev.nact > 0 || job->sys.ev.nsw > 0;
    for (int r = 0; r < job->ir->nrotors; r++)
        breaks |= job->ir->rotors[r].speed_of < 0 && job->ir->rotors[r].law != IR_SPEED_CONSTANT;
    return breaks;
}

void emit_small(FILE *f, const emit_job *job)
{
    if (!emit_small_step(job)) { /* GEN_SPEED_BREAKS 0 also spares RK4 its three calls a step */
        fprintf(f,
                "#define GEN_SMALL_STEP 0 /* the Newmark step's band loops are nmk_step's */\n"
                "#define GEN_BAND_ROWS NULL\n#define GEN_BAND_SOLVE NULL\n"
                "#define GEN_BAND_KU 0\n#define GEN_SPEED_BREAKS %d\n\n",
                speed_breaks(job));
        return;
    }
    const ts_system *s = &job->sys;
    int breaks = speed_breaks(job); /* a speed law with breakpoints */
    fprintf(f,
            "/* The Newmark step's band products and solve for %d DOFs, band %d, U with %d\n"
            "   superdiagonals, written out: nmk_step's hooks (nmk_sys.band_rows, band_solve). */\n"
            "#define GEN_SMALL_STEP 1\n#define GEN_BAND_ROWS gen_small_rows\n"
            "#define GEN_BAND_SOLVE gen_small_solve\n#define GEN_BAND_KU %d\n"
            "/* 0: every speed law is constant, no breakpoint (nmk_sys.next_break NULL) */\n"
            "#define GEN_SPEED_BREAKS %d\n",
            s->n, s->k, job->small_ku, job->small_ku, breaks);
    write_rows(f, job);
    write_solve(f, s->n, s->k, job->small_ku);
}
