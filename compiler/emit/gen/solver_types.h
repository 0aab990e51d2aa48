/*
 * solver_types.h — the tables a generated solver's model section fills
 * (compiler/emit/emit_model.c writes them) and its runtime (solver_rt.c) reads:
 * analyses, probes, measures, overridable parameters and the
 * factorisations baked at emit time.  Part of every generated solver.
 */
#ifndef WHIRL_GEN_SOLVER_TYPES_H
#define WHIRL_GEN_SOLVER_TYPES_H

#include <stddef.h>

enum { GEN_TRANSIENT, GEN_SWEEP, GEN_BIFURCATION };
enum { GEN_PROBE_STATION, GEN_PROBE_ELEMENT, GEN_PROBE_BEARING, GEN_PROBE_ELEMENT_XY };
/* GEN_PROBE_ELEMENT: a rub (maxforce reads its normal force); _XY: another
   element, whose first outputs are (f_x, f_y), as a bearing's. */
enum { GEN_RMS, GEN_PP, GEN_MAXFORCE, GEN_POINCARE };

typedef struct gen_measure {
    int kind;  /* GEN_RMS ... */
    int probe; /* index into the analysis's probes */
} gen_measure;

struct gen_data; /* the model's values (emitted) */

/* Probe p's values (station: x, y, vx, vy; element: its outputs; bearing:
   fx, fy) from q, v and the element outputs. */
typedef void (*gen_probe_fn)(const struct gen_data *d, int p, const double *q, const double *v,
                             const double *out, double *vals);

typedef struct gen_analysis {
    int kind;         /* GEN_TRANSIENT, GEN_SWEEP, GEN_BIFURCATION */
    int index;        /* its position among the model's analyses (0-based) */
    const char *name; /* "transient", "sweep", "bifurcation" */
    const char *dir;  /* results subfolder, as `whirl run` names it */
    int line;         /* in the .rotor file */
    double duration, step, beta, gamma;
    int every;
    int nprobes;
    const int *probe_kind, *probe_ncols;
    gen_probe_fn probe;
    int ncols; /* transient: t and the probe columns */
    const char *const *cols;
    /* sweeps */
    int vary_param; /* index into gen_params */
    const char *vary, *vary_unit;
    double vary_from, vary_to, vary_step, vary_unit_factor;
    int vary_count;
    double settle_rev, keep_rev;
    int rev_rotor, steps_per_rev;
    const char *rev_rotor_name;
    int nmeasures;
    const gen_measure *measures;
    int nmcols; /* measure columns */
    const char *const *mcols; /* sweep.csv columns: point, the varied value, ..., measures */
} gen_analysis;

/* How a value of the model follows a parameter p: exactly p, or its value
   at emit time plus slope·(p − p0). */
typedef struct gen_map {
    size_t off; /* byte offset of the double in struct gen_data */
    int exact;  /* 1: the value is p */
    double slope;
} gen_map;

typedef struct gen_param {
    const char *name; /* "clearance", "JR.speed" */
    const char *unit; /* as written in the model, for --help */
    signed char dim[4];
    double value; /* SI, at emit time */
    const char *refused; /* NULL if it can be set at run time, else why not */
    int first_map, nmaps;
} gen_param;

/* A factorisation done at emit time: LAPACK's dgbtrf of the band matrix
   whose bytes hash to `hash` (FNV-1a 64). */
typedef struct gen_baked {
    unsigned long long hash;
    const double *lu;
    const int *ipiv;
} gen_baked;

#endif
