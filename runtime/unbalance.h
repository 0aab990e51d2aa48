/*
 * unbalance.h — the `unbalance` analysis: steady-state response of the
 * linear model to the disks' unbalance, in the frequency domain.
 *
 * For each speed of the reference rotor and each rotor e that carries
 * unbalance, the response at e's frequency ω = Ω_e (signed) solves
 *     (K − ω² M + i ω (C + Σ_r Ω_r G_r)) X = F_e,
 *     F_e: m e ω² e^{iφ} (1, −i) on the x, y DOFs of each of e's disks
 *     (masses, stations) with an unbalance, lateral DOFs only (torsion
 *     and axial motion are not excited in this linear response),
 * so x(t) = Re(X e^{iωt}).  Rotors at different speeds excite different
 * frequencies; their responses are given separately.  Nonlinear elements
 * are not part of this linear analysis (a note says so).  Under a steady
 * maneuver (the analysis' `maneuver M;`) the frame's terms join the solve
 * (runtime/dynamic.h) and its constant loads' static offset is written
 * apart (unbalance_static.csv); one that turns gravity is refused.
 *
 *   unbalance.csv   per speed: for each excitation and station probe, the
 *                   amplitudes and phases of x and y and the orbit's
 *                   semi-major axis; then for each excitation and bearing
 *                   its dynamic load −(k + iωc) d, amplitudes, phases and
 *                   the largest magnitude over a cycle
 *   unbalance.json  metadata and, per excitation and probe, the peak response
 *                   and every resonance peak refined (runtime/peak.h): its
 *                   speed, amplitude, phases, half-power band and API 684
 *                   amplification factor
 */
#ifndef WHIRL_UNBALANCE_H
#define WHIRL_UNBALANCE_H

#include "runtime/transient.h"

#include "runtime/peak.h"

/* A resonance peak of one station probe under one rotor's unbalance. */
typedef struct ub_peak {
    int probe;      /* index into the analysis' probes */
    int excitation; /* the rotor */
    pk_peak pk;     /* W: reference speed (rad/s), a: orbit semi-major axis (m) */
    double x_amp, x_phase, y_amp, y_phase; /* at the peak: m, deg */
} ub_peak;

typedef struct ub_report {
    ub_peak *peaks; /* by excitation, probe, speed */
    int npeaks;
} ub_report;

/* The reference rotor's speed at row i: the i-th listed speed, or
   speed_from + i · speed_step (rad/s). */
double ub_speed(const ir_analysis *a, long i);

int ub_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, char *err,
           size_t errsize);
/* The same, the refined peaks also into rep (ub_report_free it; may be
   NULL). */
int ub_run_report(const ir_model *ir, const ir_analysis *a, const an_context *cx, ub_report *rep,
                  char *err, size_t errsize);
void ub_report_free(ub_report *rep);

/* The complex response X (n) to rotor e's unbalance with all rotors at the
   given speeds; 0, −1 if the dynamic stiffness is singular, or −2 when out
   of memory.  Exposed for the tests that compare it with a transient's
   steady state. */
int ub_response(const ts_system *sys, const double *speeds, int e, double _Complex *X);

#endif
