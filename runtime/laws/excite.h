/*
 * excite.h — the external forces of a time integration (docs/physics.md §9):
 * a constant load (gravity), unbalances with the angular-acceleration term,
 * harmonic forces, fixed or rotating, aerodynamic blade excitation, and
 * the bending moments of a misaligned coupling.  Plain data, so the interpreter
 * (runtime/tsys.c) and generated solvers evaluate them with one definition.
 */
#ifndef WHIRL_KERNEL_EXCITE_H
#define WHIRL_KERNEL_EXCITE_H

#include "runtime/laws/angle.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef struct ts_unbalance {
    int dx, dy; /* global DOFs of the disk's node */
    int rotor;
    double me, phase; /* kg·m, rad */
    int disk;         /* its disk in the IR (the events that change it) */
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
    /* coupling misalignment (misalign ≠ 0): moments on (θx, θy), see below */
    int misalign;
    double mis[4]; /* angle α, direction β (from +y), driven inertia J, mean torque T₀ */
} ts_force;

/* The bending moment of a misaligned coupling (misalignment paper, sec.
   2.1; Hooke's-joint kinematics): the driven side turns at
   ω_d = ω M / (1 − N cos 2θ), M = 4 cos α / (3 + cos 2α),
   N = (1 − cos 2α) / (3 + cos 2α); accelerating its inertia J takes
   T = T₀ + J dω_d/dt, and the part of T across the tilted shaft,
   T sin α, bends the rotor: (M_x, M_y) = T sin α (sin β, cos β). */
static inline void excite_misalignment(const double mis[4], double w, double wdot, double th,
                                       double m[2])
{
    double a = mis[0], c2 = cos(2 * a), M = 4 * cos(a) / (3 + c2), N = (1 - c2) / (3 + c2);
    double den = 1 - N * cos(2 * th);
    double eps = M * (wdot * den - 2 * N * w * w * sin(2 * th)) / (den * den);
    double T = (mis[3] + mis[2] * eps) * sin(a);
    m[0] = T * sin(mis[1]);
    m[1] = T * cos(mis[1]);
}

/* The misaligned couplings' moments averaged over a revolution at constant
   speed, T₀ sin α (sin β, cos β) (J dω_d/dt has mean zero: ω_d is periodic),
   added to f when f is not NULL: the constant part of the load, so that a
   run starts from the static tilt it causes (docs/physics.md §8, "Start").
   Returns the number of couplings with T₀ ≠ 0. */
static inline int excite_mean_moments(const ts_force *forces, int nforces, double *f)
{
    int count = 0;
    for (int i = 0; i < nforces; i++) {
        const ts_force *h = &forces[i];
        if (!h->misalign || h->mis[3] == 0.0) continue;
        count++;
        if (!f) continue;
        double T = h->mis[3] * sin(h->mis[0]), mx = T * sin(h->mis[1]), my = T * cos(h->mis[1]);
        for (int j = 0; j < h->ndof; j++) f[h->dof[j]] += h->T[j] * mx + h->T[4 + j] * my;
    }
    return count;
}

/* The torque on a rotor's twist DOFs when its law accelerates: the twist
   is measured from the law's rotation, so J(α + φ̈) + K φ = T puts −J α
   on each θz DOF, J = (M 1)_i over the rotor's θz DOFs. */
typedef struct ts_frame {
    int dof, rotor;
    double inertia; /* kg·m² */
} ts_frame;

static inline void excite_frame(const ts_frame *fr, int nfr, const double *alpha, double *f)
{
    for (int i = 0; i < nfr; i++)
        if (alpha[fr[i].rotor] != 0.0) f[fr[i].dof] -= fr[i].inertia * alpha[fr[i].rotor];
}

/* The blades' factor 1 + Σ_k a_k cos(k z + φ_k), k = 1, 2, 3, at z = Z θ,
   by angle_sincos (angle.h: a quarter of the C library's cost, within an
   ulp of ½; docs/performance.md).  With the harmonics' phases all 0 (the
   default) one sincos of z gives cos 2z = (c − s)(c + s), sin 2z = 2sc and
   cos 3z = cos 2z c − sin 2z s, within a few ulps of 1 in absolute terms,
   as the rounding of 2z and 3z themselves costs on a large angle
   (docs/physics.md §9b). */
static inline double excite_blade_factor(const ts_force *h, double z)
{
    double fb = 1, ck, sk;
    if (h->hphase[0] == 0 && h->hphase[1] == 0 && h->hphase[2] == 0) {
        angle_sincos(z, &sk, &ck);
        double c2 = (ck - sk) * (ck + sk), s2 = 2 * sk * ck;
        fb += h->harm[0] * ck;
        fb += h->harm[1] * c2;
        fb += h->harm[2] * (c2 * ck - s2 * sk);
        return fb;
    }
    for (int k = 0; k < 3; k++) {
        angle_sincos((k + 1) * z + h->hphase[k], &sk, &ck);
        fb += h->harm[k] * ck;
    }
    return fb;
}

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
        double W = w[u->rotor], A = alpha[u->rotor], ph = theta[u->rotor] + u->phase, c, sn;
        angle_sincos(ph, &sn, &c); /* within an ulp, as the blades' (below) */
        if (u->dx >= 0) f[u->dx] += u->me * (W * W * c + A * sn);
        if (u->dy >= 0) f[u->dy] += u->me * (W * W * sn - A * c);
    }
    for (int i = 0; i < nforces; i++) {
        const ts_force *h = &forces[i];
        double ph = h->omega * t + h->phase, fx, fy;
        if (h->misalign) {
            double m[2];
            excite_misalignment(h->mis, w[h->rotor], alpha[h->rotor], theta[h->rotor], m);
            fx = m[0], fy = m[1]; /* on the rotations: T maps them there */
        } else if (h->blades > 0) {
            double th = theta[h->rotor], fb = excite_blade_factor(h, h->blades * th), ck, sk;
            fb *= h->amplitude;
            angle_sincos(th + h->phase, &sk, &ck);
            fx = fb * ck;
            fy = fb * sk;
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
