/*
 * dynamic.h — the dynamic stiffness of the linear model at one excitation
 * frequency, and the harmonic response it gives:
 *
 *     Z(ω) = K − ω² M + i ω (C + Σ_r Ω_r G_r),     Z(ω) X = F,
 *
 * for a force F e^{iωt} with the rotors at speeds Ω_r: x(t) = Re(X e^{iωt}),
 * bearings whose coefficients vary with speed and loaded journals taken at
 * those speeds (asm_frequency_stamps).  When the system flies a maneuver
 * (sys->man), its steady terms join: Z += K₂ + Σ Ω_r K₃,r + iω D
 * (docs/physics.md §9j, s = 1), and the solve keeps the twist and axial
 * DOFs, which the frame's Coriolis and stiffness terms couple to lateral
 * motion.
 * Z has the band of the system (half-bandwidth k); it is stored for
 * LAPACK's zgbsv (kl = ku = k, leading dimension 3k + 1) and solved there.
 * The unbalance response (runtime/unbalance.h) and the frequency response
 * functions (runtime/frf.h) both solve through here.
 */
#ifndef WHIRL_DYNAMIC_H
#define WHIRL_DYNAMIC_H

#include "runtime/tsys.h"

#include <complex.h>
#include <stddef.h>

/* Doubles complex of the band Z (3k + 1)·n, and its pivots n. */
size_t dyn_band_size(const ts_system *sys);

/* Z(w) at rotor speeds `speeds` into ab (dyn_band_size entries). */
void dyn_assemble(const ts_system *sys, const double *speeds, double w, double complex *ab);

/* Z's twist and axial rows and columns made the identity (lateral motion
   alone, as dyn_solve solves): exact, for no linear term couples them. */
void dyn_lateral_only(const ts_system *sys, double complex *ab);

/* X = Z(w)⁻¹ F of the lateral motion: X holds F on entry (n), the response
   on return (0 on twist and axial DOFs, which no linear term couples to
   lateral motion; under a maneuver, their coupled response); ab and ipiv (n) are the work space. 0,
   or −1 if Z(w) is singular (a resonance of an undamped model). */
int dyn_solve(const ts_system *sys, const double *speeds, double w, double complex *X,
              double complex *ab, int *ipiv);

/* The generalised force of a unit force at point p (n entries, zeroed
   first), with complex amplitudes fx, fy on x and y (1, 0: along x; 1, −i:
   rotating forward): the transpose of the map from q to the point's x, y
   (modal_point_xy), so a force off a rigid rotor's centre also carries its
   moment.  The number of DOFs it reaches (0: the point is held). */
int dyn_point_force(const ir_model *ir, ir_point p, double complex fx, double complex fy,
                    double complex *F, int n);

#endif
