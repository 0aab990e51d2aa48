/*
 * rolling.h — a rolling-element bearing between a rotor (its inner ring)
 * and ground (the outer ring), with Hertz contact, radial clearance and the
 * varying compliance of its rolling elements (docs/physics.md §9e; the
 * synchronous-impact paper, eqs. (4)–(8); the maneuvering-flight paper,
 * sec. 2.2, ref. 41).
 *
 * N_b elements at the cage angles θ_j = θ_c + 2πj/N_b.  The cage turns at
 * ω_c = (ω_i R_i + ω_o R_o)/(R_i + R_o), here with ω_o = 0:
 * θ_c = θ R_i/(R_i + R_o) + θ₀ from the rotor's angle θ.  Element j is
 * compressed by δ_j = x cos θ_j + y sin θ_j − γ (γ the radial clearance)
 * and pushes back only when δ_j > 0:
 *
 *     f = −K Σ_j max(δ_j, 0)ⁿ (cos θ_j, sin θ_j),   n = 3/2 (balls), 10/9 (rollers)
 *
 * so the stiffness varies at the varying-compliance frequency N_b ω_c.
 * Parameters (SI): 0 γ, 1 K (N/mⁿ), 2 n, 3 N_b, 4 R_i, 5 R_o, 6 θ₀,
 * 7 c (viscous damping in parallel, N s/m).
 * Outputs: {f_x, f_y, elements loaded, cage angle}.  Returns 1 if an
 * element is loaded.
 */
#ifndef WHIRL_KERNEL_ROLLING_H
#define WHIRL_KERNEL_ROLLING_H

#include <math.h>

enum { ROLLING_NPARAM = 8, ROLLING_NOUT = 4 };

static inline int rolling_force(const double *p, const double q[2], const double v[2],
                                double omega, double theta, double f[2], double dfdq[4],
                                double dfdv[4], double out[ROLLING_NOUT])
{
    (void)omega;
    const double gap = p[0], K = p[1], n = p[2], c = p[7];
    const int nb = (int)p[3];
    const double tc = theta * p[4] / (p[4] + p[5]) + p[6], step = 6.283185307179586 / nb;
    f[0] = -c * v[0], f[1] = -c * v[1];
    for (int i = 0; i < 4; i++) dfdq[i] = 0, dfdv[i] = i == 0 || i == 3 ? -c : 0;
    int loaded = 0;
    for (int j = 0; j < nb; j++) {
        double th = tc + j * step, cs = cos(th), sn = sin(th);
        double d = q[0] * cs + q[1] * sn - gap;
        if (!(d > 0)) continue;
        double F = K * pow(d, n), dF = K * n * pow(d, n - 1);
        f[0] -= F * cs, f[1] -= F * sn;
        dfdq[0] -= dF * cs * cs, dfdq[1] -= dF * cs * sn;
        dfdq[2] -= dF * sn * cs, dfdq[3] -= dF * sn * sn;
        loaded++;
    }
    out[0] = f[0], out[1] = f[1], out[2] = loaded, out[3] = tc;
    return loaded > 0;
}

#endif
