/*
 * emit.h — code generation: a .rotor model as one self-contained C file
 * that compiles into a standalone solver (docs/codegen.md).
 *
 *   emit.c         the file: header, embedded sources, model, runtime
 *   emit_model.c   the model section: values, tables, element and probe code
 *   emit_rk.c      a small model's Runge–Kutta right-hand side, written out
 *   emit_analysis.c  the analyses: probes as code, settings as the drivers' data
 *   emit_params.c  which parameters a solver can take at run time
 *   cmd_emit.c     `whirl emit` and `whirl build`
 */
#ifndef WHIRL_EMIT_H
#define WHIRL_EMIT_H

#include "compiler/front.h"
#include "compiler/ir/ir.h"

#include <stdio.h>

#include "runtime/reduce.h"
#include "runtime/simulation.h"
#include "runtime/tsys.h"

/* One value of the model section: the C lvalue inside struct gen_data
   ("K[12]", "ub[0].me") and its number. */
typedef struct emit_value {
    char expr[40];
    double x;
} emit_value;

/* The values a parameter can change (overridable part) in struct order,
   plus the numbers it must not change (frozen) and a hash of the structure. */
typedef struct emit_values {
    emit_value *v;
    int n, cap;
    double *frozen;
    int nfrozen, capf;
    unsigned long long shape;
} emit_values;

int emit_collect(const ir_model *ir, const ts_system *sys, emit_values *out);
void emit_values_free(emit_values *ev);

/* A parameter or path the solver knows, with what it changes. */
typedef struct emit_map {
    int index; /* into emit_values.v */
    int exact;
    double slope;
} emit_map;

typedef struct emit_param {
    char *name;
    char unit[32];
    unit_dim dim;
    double value;
    char refused[200]; /* empty: overridable */
    emit_map *maps;
    int nmaps;
} emit_param;

/* The model as emitted: IR, system, analyses kept, parameters. */
typedef struct emit_job {
    const char *path; /* .rotor as given */
    const char *text;
    size_t len;
    const param_override *sets; /* --set at emit time */
    int nsets;
    ir_model *ir;
    ts_system sys;
    emit_values values;
    emit_param *params;
    int nparams;
    int *analyses; /* indices of the analyses emitted */
    int nanalyses;
    int maneuver;     /* the maneuver they all fly (index in ir->maneuvers), −1: none */
    char *sets_text;  /* the emit-time --set options, as written, for the record */
    const char *core; /* the solver core library it links (emit_solver), NULL: standalone */
    /* a linked solver's band matrices and load (M, C, K, G, load), as the
       bytes of the file bands_path that the assembler includes (NULL: as
       C text, in gen_base); nbands doubles, the first values of values */
    char *bands_path;
    int nbands;
    double *scales; /* while classifying: each value's array magnitude */
    /* the reduction every emitted analysis integrates (`reduce`, IR_REDUCE_*;
       0: the full model): sys is then the reduced system, rb its basis
       with the probes' recovery rows, red_stats the summaries' block */
    int reduce, reduce_modes;
    /* U's superdiagonals in the split factors of the first Newmark
       transient's matrix, as emitting it found them (0: none taken) */
    int small_ku;
    rd_basis rb;
    dv_stats red_stats;
} emit_job;

enum { EMIT_MAX_SWEEP_POINTS = 100000 }; /* as the checker's limit (check_sim.c) */
/* From this many DOFs, a solver that links the solver core takes its
   Newmark step from the core (compiler/emit/gen/solver_step.h) instead of
   compiling one with the model's constant sizes: measured, the constant
   sizes gain little once the band solves dominate a step, and compiling
   the step is most of `whirl build` (docs/performance.md). */
enum { EMIT_STEP_ANY_DOFS = 64 };

/* Up to this many DOFs a solver's Newmark step has its band products and
   solve written out for the model's sizes (compiler/emit/emit_small.c,
   nmk_sys.band_rows, band_solve): for 4 DOFs they were a third of a
   step's instructions as loops (docs/performance.md). */
enum { EMIT_SMALL_DOFS = 16 };

/* Write the band matrices and the load of a linked solver into
   job->bands_path, the solver's file out_name with ".bands" for ".c" (an
   absolute path, for the assembler's .incbin), and set job->nbands; where
   the path cannot be written in the assembler's string, leave them as C
   text (bands_path NULL).  0, or −1 with a message. */
int emit_bands(emit_job *job, const char *out_name, char *err, size_t errsize);

/* Does the solver take its Newmark step from the core (EMIT_STEP_ANY_DOFS)?
   Its own code is then compiled at -O1: none of it is the step. */
int emit_step_any(const emit_job *job);

/* Does the solver take the small model's Newmark step (EMIT_SMALL_DOFS)? */
int emit_small_step(const emit_job *job);
/* Its written-out parts, or GEN_SMALL_STEP 0. */
void emit_small(FILE *f, const emit_job *job);

/* Classify the model's params, independent rotors' speeds and swept
   paths.  0, or −1 with a message. */
int emit_classify(emit_job *job, front_unit *unit, char *err, size_t errsize);

/* Write the model section; it ends with the analyses (emit_analysis.c). */
int emit_model(FILE *f, const emit_job *job, char *err, size_t errsize);
int emit_analyses(FILE *f, const emit_job *job, char *err, size_t errsize);

/* Write a C string literal of s (any bytes) / text safe inside a comment. */
void emit_string(FILE *f, const char *s);
void emit_comment_text(FILE *f, const char *s);

/* The whole solver for `path` into f, which is the file out_name (for the
   compiler's messages; NULL: "solver.c"); sets_text: the emit-time --set
   options as written, recorded in the file; notes about what is not
   emitted go to notes (may be NULL); max_memory: the bytes emitting may
   need (--max-memory; 0: the default, runtime/memory.h), checked before the
   system is built; core: the solver core library the file will be linked
   with (whirl build), whose sources it then leaves out, or NULL for one
   self-contained file (whirl emit, whirl build --standalone).  0, or −1
   with a message. */
int emit_solver(FILE *f, const char *path, const char *out_name, const param_override *sets,
                int nsets, const char *sets_text, const char *core, FILE *notes, double max_memory,
                char *err, size_t errsize);

/* The stamp of the embedded sources (FNV-1a over their texts, in order):
   the solver core library built from them defines the symbol
   whirl_solver_core_<stamp in 16 hex digits> (embed_tool --stamp), which a
   linked solver refers to, so a core from another whirl cannot link. */
unsigned long long emit_core_stamp(void);

#endif
