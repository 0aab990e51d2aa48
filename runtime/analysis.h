/*
 * analysis.h — what every time-domain or frequency-domain analysis is
 * given by its caller (the CLI, Lua): where to write, and how to run.
 */
#ifndef WHIRL_ANALYSIS_H
#define WHIRL_ANALYSIS_H

#include "compiler/ir/ir.h"
#include "runtime/io/runinfo.h"

typedef struct an_context {
    const char *dir;        /* results folder (created) */
    const char *model_path; /* for the metadata */
    int argc;
    char *const *argv;
    int progress;         /* a progress bar on a terminal */
    int threads;          /* sweeps: worker threads (0: all cores) */
    int resume;           /* sweeps: continue an interrupted run */
    rwarn_list *warnings; /* the run's warnings (runtime/io/runwarn.h; NULL: none kept) */
    double max_output;    /* bytes of results a run may write (0: the default; inf: any) */
} an_context;

/* Run metadata for the summary of analysis a of ir: kind, command line,
   model path and hash, start (taken before the work) and, as solver, the
   integration method (callers that do not integrate set m->solver). */
void an_meta_init(run_meta *m, const an_context *cx, const ir_model *ir, const ir_analysis *a,
                  run_clock start);

#endif
