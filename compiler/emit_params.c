/*
 * emit_params.c — which parameters a generated solver can take at run time.
 *
 * A candidate (each `param`, each independent rotor's speed, each swept
 * path) is moved twice, by δ and 2δ, and the model compiled again.  If the
 * structure (DOFs, band, elements, analyses) and the numbers the solver
 * holds fixed (element geometry, analysis settings) stay the same and every
 * value of struct gen_data moves on a straight line, the solver can set it:
 * a value that equals the parameter is set to it exactly, any other moves
 * by slope·(p − p₀).  Otherwise the parameter is refused at run time, with
 * the reason — the model must be built again with it (`whirl build --set`).
 */
#include "emit.h"

#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The model compiled with path = value on top of the job's overrides. */
static int values_at(const emit_job *job, const char *path, double value, unit_dim dim,
                     emit_values *ev)
{
    param_override ov[64];
    int n = 0;
    for (int i = 0; i < job->nsets && n < 63; i++)
        if (strcmp(job->sets[i].name, path) != 0) ov[n++] = job->sets[i];
    param_override mine = {path, value, dim, 1};
    ov[n++] = mine;
    front_unit u;
    ir_model *ir = front_compile(&u, job->path, job->text, job->len, ov, n);
    int rc = -1;
    ts_system s;
    char err[256];
    if (ir && ts_build(ir, &s, err, sizeof err) == 0) {
        rc = emit_collect(ir, &s, ev);
        ts_free(&s);
    }
    if (ir) ir_free(ir);
    front_unit_free(&u);
    return rc;
}

static int same_frozen(const emit_values *a, const emit_values *b)
{
    if (a->nfrozen != b->nfrozen || a->shape != b->shape || a->n != b->n) return 0;
    for (int i = 0; i < a->nfrozen; i++)
        if (a->frozen[i] != b->frozen[i]) return 0;
    return 1;
}

/* What a value of struct gen_data is, in words, for messages. */
static const char *what_value(const char *expr)
{
    static const struct {
        const char *prefix, *words;
    } names[] = {{"M[", "the mass matrix"},           {"C[", "the damping matrix"},
                 {"K[", "the stiffness matrix"},      {"G[", "the gyroscopic matrix"},
                 {"load[", "the gravity load"},       {"ub[", "an unbalance"},
                 {"force[", "a harmonic force"},      {"law[", "a speed law"},
                 {"ratio[", "a speed ratio"},         {"offset[", "a speed offset"},
                 {"rotor_speed[", "a rotor speed"},   {"P[", "a nonlinear element"},
                 {"bk[", "a bearing stiffness"},      {"bc[", "a bearing damping"}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (!strncmp(expr, names[i].prefix, strlen(names[i].prefix))) return names[i].words;
    return "the model";
}

/* Maps of parameter p from the values at p0, p0 + δ, p0 + 2δ. */
static int maps_from(emit_param *p, const emit_values *v0, const emit_values *v1,
                     const emit_values *v2, double p0, double p1, double p2)
{
    int n = 0;
    for (int i = 0; i < v0->n; i++)
        if (v0->v[i].x != v1->v[i].x || v0->v[i].x != v2->v[i].x) n++;
    p->maps = calloc((size_t)n + 1, sizeof *p->maps);
    if (!p->maps) return -1;
    for (int i = 0; i < v0->n; i++) {
        double x0 = v0->v[i].x, x1 = v1->v[i].x, x2 = v2->v[i].x;
        if (x0 == x1 && x0 == x2) continue;
        double scale = fmax(fabs(x0), fmax(fabs(x1), fabs(x2)));
        if (!(fabs(x2 - 2 * x1 + x0) <= 1e-9 * scale)) {
            snprintf(p->refused, sizeof p->refused,
                     "changes %s nonlinearly (as geometry does)", what_value(v0->v[i].expr));
            return 0;
        }
        emit_map *m = &p->maps[p->nmaps++];
        m->index = i;
        m->exact = x0 == p0 && x1 == p1 && x2 == p2;
        m->slope = (x2 - x0) / (p2 - p0);
    }
    return 0;
}

static int classify_one(emit_job *job, front_unit *unit, emit_param *p)
{
    if (check_eval_path(unit->ast, &unit->diag, job->sets, job->nsets, p->name, &p->value, &p->dim)) {
        snprintf(p->refused, sizeof p->refused, "cannot be evaluated");
        return 0;
    }
    dim_format(p->dim, p->unit, sizeof p->unit);
    double p0 = p->value, d = p0 != 0 ? 0.01 * fabs(p0) : 1e-3;
    emit_values v1, v2;
    memset(&v1, 0, sizeof v1), memset(&v2, 0, sizeof v2);
    int ok1 = values_at(job, p->name, p0 + d, p->dim, &v1) == 0,
        ok2 = ok1 && values_at(job, p->name, p0 + 2 * d, p->dim, &v2) == 0;
    int rc = 0;
    if (!ok2)
        snprintf(p->refused, sizeof p->refused, "the model does not compile when it changes");
    else if (!same_frozen(&job->values, &v1) || !same_frozen(&job->values, &v2))
        snprintf(p->refused, sizeof p->refused,
                 "changes the model's structure or geometry (mesh, DOFs, elements, analyses)");
    else
        rc = maps_from(p, &job->values, &v1, &v2, p0, p0 + d, p0 + 2 * d);
    emit_values_free(&v1);
    emit_values_free(&v2);
    return rc;
}

static int add_candidate(emit_job *job, const char *name)
{
    for (int i = 0; i < job->nparams; i++)
        if (strcmp(job->params[i].name, name) == 0) return 0;
    emit_param *np = realloc(job->params, (size_t)(job->nparams + 1) * sizeof *np);
    if (!np) return -1;
    job->params = np;
    emit_param *p = &np[job->nparams];
    memset(p, 0, sizeof *p);
    p->name = strdup(name);
    if (!p->name) return -1;
    job->nparams++;
    return 0;
}

int emit_classify(emit_job *job, front_unit *unit, char *err, size_t errsize)
{
    const ast_file *f = unit->ast;
    int rc = 0;
    for (int i = 0; rc == 0 && i < f->nstmts; i++)
        if (f->stmts[i]->is_param) rc = add_candidate(job, f->stmts[i]->param_name);
    for (int r = 0; rc == 0 && r < job->ir->nrotors; r++)
        if (job->ir->rotors[r].speed_of < 0 && job->ir->rotors[r].law == IR_SPEED_CONSTANT) {
            char path[160];
            snprintf(path, sizeof path, "%s.speed", job->ir->rotors[r].name);
            rc = add_candidate(job, path);
        }
    for (int k = 0; rc == 0 && k < job->nanalyses; k++) {
        const ir_analysis *a = &job->ir->analyses[job->analyses[k]];
        if (a->vary) rc = add_candidate(job, a->vary);
    }
    for (int i = 0; rc == 0 && i < job->nparams; i++) rc = classify_one(job, unit, &job->params[i]);
    if (rc) snprintf(err, errsize, "out of memory classifying the parameters");
    return rc;
}
