/*
 * maneuver.h — a maneuver's terms on the assembled system (docs/physics.md
 * §9j): its damping and stiffness matrices per unit of their coefficient,
 * its loads, and the attitude's turn of gravity, built from the laws of
 * runtime/laws/maneuver.h for every disk, mass, rigid body, shaft element
 * and pedestal.  At time t, with the profile's s, ṡ and the rotors' Ω_r,
 *
 *     D_m = s D,   K_m = ṡ K1 + s² K2 + Σ_r s Ω_r K3_r,
 *     f_m = s f_a + ṡ f_α + s² f_c + Σ_r s Ω_r f_g,r + (g_B(t) − g_B(0)) · M u,
 *
 * added to the rotor equations M q̈ + D q̇ + K q = f.
 */
#ifndef WHIRL_MANEUVER_H
#define WHIRL_MANEUVER_H

#include "compiler/ir/ir.h"
#include "runtime/band.h"

#include <stddef.h>

typedef struct mv_system {
    const ir_maneuver *man;
    int n, nrot;
    band_mat *D;          /* per s */
    band_mat **K;         /* nk matrices: per ṡ, per s², then per s Ω_r (MAN_K_* order) */
    int nk;               /* 2, or 2 + nrot when the maneuver turns about z */
    double *fa, *fd, *fc; /* loads per s, ṡ, s² (n each) */
    double *fg;           /* per s Ω_r: nrot × n */
    double *gx, *gy, *gz; /* M u for a unit gravity along x, y, z (NULL: no mass matrix given) */
    double g0[3], axis[3], wnorm; /* the model's gravity; ω_0 / |ω_0|, |ω_0| */
    double rate_d, rate_k[2]; /* bounds of ‖M⁻¹ X‖ per unit coefficient (drift measure) */
} mv_system;

/* Build the maneuver's terms for model ir (M: its assembled mass matrix,
   for the turn of gravity, or NULL).  0, or −1 with a message. */
int mv_build(const ir_model *ir, const ir_maneuver *man, const band_mat *M, mv_system *s, char *err,
             size_t errsize);
void mv_free(mv_system *s);

/* s, ṡ and ∫₀ᵗ s at t (side as in runtime/laws/maneuver.h). */
void mv_profile(const mv_system *s, double t, int side, double *sc, double *sdot, double *integ);
/* The first kink of the profile after t, or 1e300. */
double mv_next_break(const mv_system *s, double t);

/* The coefficients of D (one) and of the K's (nk) from s, ṡ and the speeds
   Ω_r the gyroscopic matrices see. */
void mv_coefs(const mv_system *s, double sc, double sdot, const double *w, double *cd, double *ck);

/* f += the maneuver's loads at s, ṡ, ∫s and rotor speeds w. */
void mv_loads(const mv_system *s, double sc, double sdot, double integ, const double *w, double *f);

/* A += cd D + Σ ck_j K_j (A a band matrix of the system's shape). */
void mv_add_damping(const mv_system *s, double cd, band_mat *A);
void mv_add_stiffness(const mv_system *s, const double *ck, band_mat *A);

#endif
