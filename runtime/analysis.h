/*
 * analysis.h — what every time-domain or frequency-domain analysis is
 * given by its caller (the CLI, Lua): where to write, and how to run.
 */
#ifndef WHIRL_ANALYSIS_H
#define WHIRL_ANALYSIS_H

typedef struct an_context {
    const char *dir;        /* results folder (created) */
    const char *model_path; /* for the metadata */
    int argc;
    char *const *argv;
    int progress; /* a progress bar on a terminal */
    int threads;  /* sweeps: worker threads (0: all cores) */
    int resume;   /* sweeps: continue an interrupted run */
} an_context;

#endif
