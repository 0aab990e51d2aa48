/*
 * excite.h — the external forces of a time integration (docs/physics.md §9):
 * a constant load (gravity), unbalances with the angular-acceleration term,
 * harmonic forces, fixed or rotating, and aerodynamic blade excitation.  Plain data, so the interpreter
 * (runtime/tsys.c) and generated solvers evaluate them with one definition.
 */
#ifndef WHIRL_KERNEL_EXCITE_H
#define WHIRL_KERNEL_EXCITE_H

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef struct ts_unbalance {
    int dx, dy; /* global DOFs of the disk's node */
    int rotor;
    double me, phase; /* kg·m, rad */
} ts_unbalance;

typedef struct ts_force {
    int ndof, dof[4];
    double T[8]; /* station (x, y) = T · q over dof */
    double amplitude, omega, phase, dir[2];
    int rotating;
    /* aerodynamic blade excitation (blades > 0): F₀ (1 + Σ_k a_k cos(k Z θ + φ_k))
       along the rotor's angle θ + phase (synchronous-impact paper, eqs. (10)–(11)) */
    int blades, rotor;
    double harm[3], hphase[3];
} ts_force;

/* f = load + unbalance + harmonic at time t, given the rotors' speeds w,
   accelerations alpha and angles theta (load NULL: none). */
static inline void excite_forces(int n, const double *load, const ts_unbalance *ub, int nub,
                                 const ts_force *forces, int nforces, double t, const double *w,
                                 const double *alpha, const double *theta, double *f)
{
    if (load)
        memcpy(f, load, (size_t)n * sizeof *f);
    else
        memset(f, 0, (size_t)n * sizeof *f);
    for (int i = 0; i < nub; i++) {
        /* mass m at e(cos φ, sin φ), φ = θ + phase: force on the shaft is −m × its
           acceleration: m e (Ω² cos φ + Ω̇ sin φ, Ω² sin φ − Ω̇ cos φ) */
        const ts_unbalance *u = &ub[i];
        double W = w[u->rotor], A = alpha[u->rotor], ph = theta[u->rotor] + u->phase;
        double c = cos(ph), sn = sin(ph);
        if (u->dx >= 0) f[u->dx] += u->me * (W * W * c + A * sn);
        if (u->dy >= 0) f[u->dy] += u->me * (W * W * sn - A * c);
    }
    for (int i = 0; i < nforces; i++) {
        const ts_force *h = &forces[i];
        double ph = h->omega * t + h->phase, fx, fy;
        if (h->blades > 0) {
            double th = theta[h->rotor], z = h->blades * th, fb = 1;
            for (int k = 0; k < 3; k++) fb += h->harm[k] * cos((k + 1) * z + h->hphase[k]);
            fb *= h->amplitude;
            fx = fb * cos(th + h->phase);
            fy = fb * sin(th + h->phase);
        } else if (h->rotating) {
            fx = h->amplitude * cos(ph);
            fy = h->amplitude * sin(ph);
        } else {
            fx = h->amplitude * cos(ph) * h->dir[0];
            fy = h->amplitude * cos(ph) * h->dir[1];
        }
        for (int j = 0; j < h->ndof; j++) f[h->dof[j]] += h->T[j] * fx + h->T[4 + j] * fy;
    }
}

#endif
