/*
 * solver_types.h — the tables a generated solver's model section fills
 * (compiler/emit/emit_model.c and emit_analysis.c write them) and its
 * runtime (solver_rt.c) reads: the analyses — plain data the shared
 * drivers run (runtime/drive/analysis.h) — their probes, the overridable
 * parameters and the factorisations baked at emit time.  Part of every
 * generated solver.
 */
#ifndef WHIRL_GEN_SOLVER_TYPES_H
#define WHIRL_GEN_SOLVER_TYPES_H

#include "runtime/drive/analysis.h"

#include <stddef.h>

struct gen_data; /* the model's values (emitted) */

/* Probe p's values (station: x, y, vx, vy, ...; element: its outputs;
   bearing: fx, fy; speed: the spin speed) from q, v, a, the rotors' law
   speeds w and the element outputs. */
typedef void (*gen_probe_fn)(const struct gen_data *d, int p, const double *q, const double *v,
                             const double *a, const double *w, const double *out, double *vals);

typedef struct gen_analysis {
    dv_analysis a;   /* what the drivers run */
    int index;       /* its position among the model's analyses (0-based) */
    const char *dir; /* its results folder, as `whirl run` names it */
    int vary_param;  /* the swept parameter, into gen_params (−1: none) */
    gen_probe_fn probe;
    const char *key; /* the fingerprint of the model as emitted (a sweep's resume key) */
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
    double value;        /* SI, at emit time */
    const char *refused; /* NULL if it can be set at run time, else why not */
    int first_map, nmaps;
} gen_param;

/* A factorisation done at emit time: LAPACK's dgbtrf of the band matrix
   whose bytes hash to `hash` (FNV-1a 64), and its info (> 0: singular, as
   a static start on bearings alone has K = 0; the factors are dgbtrf's). */
typedef struct gen_baked {
    unsigned long long hash;
    const double *lu;
    const int *ipiv;
    int info;
} gen_baked;

/* A term of the nonlinear elements' stiffness diagonal (runtime/nlel.c's
   nl_add_stiffness_diagonal): element el's parameter param times weight
   w (its map's Σ T², emitted) on DOF dof — the static start's scale. */
typedef struct gen_kd_term {
    int el, param, dof;
    double w;
} gen_kd_term;

#endif
