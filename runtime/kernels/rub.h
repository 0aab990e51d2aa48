/*
 * rub.h — radial rub-impact between a rotor station and a rigid stator.
 *
 * Piecewise-linear normal force with Coulomb friction, the model of the
 * misalignment paper, sec. 2.2 (../shared/papers/misalignment-rub-impact-
 * power-turbine-rotor.txt; Ma et al. 2014 review), with optional contact
 * damping and a stator centre offset.  With d = (x − cx, y − cy), r = |d|,
 * n = d / r, t = (−n_y, n_x) (counter-clockwise), penetration p = r − δ:
 *
 *   no contact (r ≤ δ):   f = 0
 *   contact:              F_n = k p + c ṗ  (≥ 0: contact does not pull), ṗ = n·v
 *                         v_rel = Ω R + t·v   (surface speed of the rotor at the
 *                                              contact point, plus the whirl)
 *                         f = −F_n n − μ F_n s t,   s = tanh(v_rel / v_ε)
 *
 * s is Coulomb's sign(v_rel), regularised over v_ε so that Newton's method
 * sees a continuous tangent; with Ω R ≫ v_ε it is ±1.  For Ω > 0 and no
 * whirl this is the paper's F_x = −F_n (x − μ y)/r, F_y = −F_n (μ x + y)/r.
 * The friction torque on the rotor is −μ F_n s R (it opposes rotation).
 *
 * Parameters, SI, in this order (IR: ir_element.param):
 *   0 δ clearance, 1 k stiffness, 2 μ friction, 3 c contact damping,
 *   4 R rotor radius, 5 cx, 6 cy stator centre, 7 v_ε friction velocity.
 * Outputs: f (force on the rotor), df/dq and df/dv (2×2, row-major), and
 * out = {F_n, F_t (= μ F_n s), p, torque, f_x, f_y}.  Returns 1 in contact, else 0.
 */
#ifndef WHIRL_KERNEL_RUB_H
#define WHIRL_KERNEL_RUB_H

#include <math.h>

enum { RUB_NPARAM = 8, RUB_NOUT = 6 };

static inline int rub_force(const double *p, const double q[2], const double v[2], double omega,
                            double f[2], double dfdq[4], double dfdv[4], double out[RUB_NOUT])
{
    const double delta = p[0], k = p[1], mu = p[2], c = p[3], R = p[4], veps = p[7];
    double dx = q[0] - p[5], dy = q[1] - p[6];
    double r = sqrt(dx * dx + dy * dy);
    for (int i = 0; i < 4; i++) dfdq[i] = dfdv[i] = 0.0;
    f[0] = f[1] = 0.0;
    for (int i = 0; i < RUB_NOUT; i++) out[i] = 0.0;
    if (!(r > delta)) return 0;
    double n[2] = {dx / r, dy / r}, t[2] = {-n[1], n[0]};
    double pen = r - delta, pdot = n[0] * v[0] + n[1] * v[1];
    double Fn = k * pen + c * pdot;
    /* ∂n_i/∂q_j = (δ_ij − n_i n_j)/r ; t = (−n_y, n_x) */
    double dn[2][2] = {{(1 - n[0] * n[0]) / r, -n[0] * n[1] / r},
                       {-n[1] * n[0] / r, (1 - n[1] * n[1]) / r}};
    double dt[2][2] = {{-dn[1][0], -dn[1][1]}, {dn[0][0], dn[0][1]}};
    double dFn_q[2], dFn_v[2] = {c * n[0], c * n[1]};
    for (int j = 0; j < 2; j++) dFn_q[j] = k * n[j] + c * (v[0] * dn[0][j] + v[1] * dn[1][j]);
    if (Fn < 0) { /* separating faster than the spring pushes: no pull */
        Fn = 0;
        dFn_q[0] = dFn_q[1] = dFn_v[0] = dFn_v[1] = 0;
    }
    double vrel = omega * R + t[0] * v[0] + t[1] * v[1];
    double s = tanh(vrel / veps), ds = (1 - s * s) / veps;
    double ds_q[2], ds_v[2] = {ds * t[0], ds * t[1]};
    for (int j = 0; j < 2; j++) ds_q[j] = ds * (v[0] * dt[0][j] + v[1] * dt[1][j]);
    for (int i = 0; i < 2; i++) {
        double g = n[i] + mu * s * t[i];
        f[i] = -Fn * g;
        for (int j = 0; j < 2; j++) {
            double dg_q = dn[i][j] + mu * (ds_q[j] * t[i] + s * dt[i][j]);
            dfdq[2 * i + j] = -dFn_q[j] * g - Fn * dg_q;
            dfdv[2 * i + j] = -dFn_v[j] * g - Fn * mu * ds_v[j] * t[i];
        }
    }
    out[0] = Fn;
    out[1] = mu * Fn * s;
    out[2] = pen;
    out[3] = -mu * Fn * s * R;
    out[4] = f[0];
    out[5] = f[1];
    return 1;
}

#endif
