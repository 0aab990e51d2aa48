/*
 * analysis.c — what every analysis's summary starts with (analysis.h).
 */
#include "runtime/analysis.h"

void an_meta_init(run_meta *m, const an_context *cx, const ir_model *ir, const ir_analysis *a,
                  run_clock start)
{
    run_meta_init(m, ir_analysis_name(a->kind), cx->argc, cx->argv);
    run_meta_started(m, start);
    m->model_path = cx->model_path;
    m->model_hash = ir->hash;
    m->solver = ir_method_name(a->method);
    m->warnings = cx->warnings;
}
