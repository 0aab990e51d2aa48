/*
 * analysis.c — what every driver shares of an analysis (analysis.h).
 */
#include "runtime/drive/analysis.h"

#include <math.h>
#include <string.h>

double dv_output_interval(const dv_analysis *a)
{
    if (a->dense) return a->sample > 0 ? a->sample : a->step;
    return a->step * (a->every > 0 ? a->every : 1);
}

long dv_output_rows(const dv_analysis *a)
{
    double n = floor(a->duration / dv_output_interval(a) + 1e-9) + 1;
    return n < 4e18 ? (long)n : -1; /* the checker keeps it far below */
}

void dv_meta(run_meta *m, const dv_context *cx, const dv_analysis *a, run_clock start)
{
    run_meta_init(m, a->name, cx->argc, cx->argv);
    run_meta_started(m, start);
    m->model_path = cx->model_path;
    m->model_hash = cx->model_hash;
    m->solver = a->solver;
    m->warnings = cx->warnings;
    if (cx->built_with && *cx->built_with) run_meta_text(m, "built_with", cx->built_with);
}

void dv_describe(const dv_analysis *a, run_meta *m)
{
    if (!strcmp(a->solver, "newmark")) {
        run_meta_number(m, "beta", a->beta, "1");
        run_meta_number(m, "gamma", a->gamma, "1");
    } else if (a->dense) {
        run_meta_number(m, "rtol", a->rtol, "1");
        run_meta_number(m, "atol", a->atol, "m");
        if (a->sample > 0) run_meta_number(m, "sample", a->sample, "s");
    }
    if (a->kind == DV_TRANSIENT && !a->dense)
        run_meta_number(m, "every", a->every > 0 ? a->every : 1, "1");
}
