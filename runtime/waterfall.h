/*
 * waterfall.h — the `waterfall` analysis: a transient (typically a run-up or
 * run-down under a speed law) cut into overlapping segments, the amplitude
 * spectrum of each, and the amplitudes that follow the orders of the rotors.
 *
 * Each segment of `segment` seconds starts `hop` seconds after the previous
 * one; its spectrum is labelled with the time and the rotor speeds at its
 * centre.  Windows and scaling are spectrum.h's (default Hann).
 *
 * Order tracks follow the rotor's angle, not a frequency bin: the amplitude
 * of order k of rotor R in a segment is
 *     A_k = 2 |Σ w_i (x_i − x̄) e^{−i k θ_R(t_i)}| / Σ w_i
 * with θ_R the angle the speed law gives (the angle-domain DFT of
 * computed order tracking), so a line that sweeps through several bins
 * within a segment is still read whole, and its amplitude is exact for a
 * steady line.  A segment holding fewer than 2 cycles of the order gives NaN.
 *
 * Files (docs/results.md):
 *   waterfall.csv   one row per (segment, bin): t_s, <ROTOR>_rpm per rotor,
 *                   f_Hz, order_<REF>, then x and y amplitudes of every
 *                   station (m)
 *   waterfall.npy   the same table as a float64 array
 *   tracks.csv      one row per segment: t_s, <ROTOR>_rpm, then the 1X
 *                   amplitude of each station signal for each turning rotor
 *   waterfall.json  metadata, settings, and the largest line of each signal
 */
#ifndef WHIRL_WATERFALL_H
#define WHIRL_WATERFALL_H

#include "compiler/ir/ir.h"
#include "runtime/analysis.h"
#include "runtime/transient.h"

#include <stddef.h>

enum { WF_X, WF_Y, WF_SPEED }; /* what a signal is of its probe */

typedef struct wf_result {
    int nseg;        /* segments */
    int seglen, hop; /* samples */
    int stride;      /* bins per segment row in amp (seglen/2 + 1) */
    int nbins;       /* bins written (up to fmax) */
    double dt, df, fmax;
    double *t_mid; /* per segment, s */
    double *speed; /* per segment × rotor, rad/s at the centre */
    int nsig;      /* 2 per probe: a station's x, y; an element's or a bearing's f_x, f_y;
                      1 for a speed probe */
    int *sig_probe;
    int *sig_comp;  /* per signal: WF_X, WF_Y or WF_SPEED */
    double **amp;   /* per signal: nseg × stride amplitudes (m; forces: N; speeds: rad/s) */
    long nsamples;  /* the signals, for order tracking */
    double **x;     /* per signal: nsamples values (m; forces: N; speeds: rad/s) */
    double **theta; /* per rotor: angle at every sample (rad) */
    int nir;        /* rotors (of theta) */
    double *win;    /* the window, seglen values */
    tr_summary sim;
} wf_result;

/* Integrate and compute the spectra.  0, or −1 with a message; free r with
   wf_result_free either way. */
int wf_compute(const ir_model *ir, const ir_analysis *a, int progress, wf_result *r, char *err,
               size_t errsize);
void wf_result_free(wf_result *r);

/* Order `order` of rotor k in signal s, segment g (above), in m (forces: N). */
double wf_order_amplitude(const wf_result *r, int s, int g, int k, double order);

/* Compute and write the results folder.  0, or −1 with a message. */
int wf_run(const ir_model *ir, const ir_analysis *a, const an_context *cx, wf_result *r, char *err,
           size_t errsize);

#endif
