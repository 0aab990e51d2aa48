/*
 * rub.h — radial rub-impact between a rotor station and a stator ring.
 *
 * With d = (x − cx, y − cy), r = |d|, n = d / r, t = (−n_y, n_x)
 * (counter-clockwise), penetration p = r − δ and ṗ = n·v:
 *
 *   no contact (r ≤ δ, or n outside a local stator's sector):   f = 0
 *   contact:    F_n = F(p, ṗ) ≥ 0 (contact does not pull), by the law:
 *     linear    F = k p + c ṗ                     misalignment paper §2.2
 *     hertz     F = K pⁿ (1 + 3/2 α ṗ)            Hertz with Hunt–Crossley dissipation
 *                                                 (maneuvering-flight paper §2.3, α in s/m)
 *     impact    F = K pᵉ + c(p) ṗ,  c(p) = c_max·S(p/d), S(u) = u²(3 − 2u)
 *               for u < 1, else 1                 (the IMPACT function of the dual-rotor
 *                                                 multibody paper, Table 3)
 *     v_rel = Ω R + t·v   (surface speed of the rotor at the contact, plus the whirl)
 *     f = −F_n n − μ F_n s t,   s = tanh(v_rel / v_ε)
 *
 * s is Coulomb's sign(v_rel), regularised over v_ε so that Newton's method
 * sees a continuous tangent; with Ω R ≫ v_ε it is ±1.  For Ω > 0 and no
 * whirl this is the paper's F_x = −F_n (x − μ y)/r, F_y = −F_n (μ x + y)/r.
 * The friction torque on the rotor is −μ F_n s R (it opposes rotation).
 * A local (fixed-point) rub: the stator is a segment spanning the angles
 * θ_a … θ_a + span (counter-clockwise from +x); contact needs n there.
 *
 * Parameters: RUB_PARAMS below (SI), each addressed by its name.
 * Outputs: f (force on the rotor), df/dq and df/dv (2×2, row-major), and
 * out = {F_n, F_t (= μ F_n s), p, torque, f_x, f_y}.  Returns 1 in contact, else 0.
 */
#ifndef WHIRL_KERNEL_RUB_H
#define WHIRL_KERNEL_RUB_H

#include "runtime/laws/law.h"

#include <math.h>

enum { RUB_LINEAR, RUB_HERTZ, RUB_IMPACT };

/* The parameters (runtime/laws/law.h).  The law's own fields (stiffness,
   damping, exponent, dissipation, damping depth), the sector and the
   casing are read by the checker's rub rule (compiler/check_element.c). */
#define RUB_PARAMS(X)                                                                              \
    X(RUB_CLEARANCE, .name = "clearance", .unit = "m", .json = "clearance_m",                      \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(RUB_STIFFNESS, .name = "stiffness", .unit = "N/m", .json = "stiffness_N_m",                  \
      .flags = LAW_POSITIVE, .json_alt = "stiffness_N_m^n",                                        \
      .alt = LAW_IF(RUB_LAW, NE, RUB_LINEAR))                                                      \
    X(RUB_FRICTION, .name = "friction", .json = "friction", .flags = LAW_FIELD | LAW_NONNEG)       \
    X(RUB_DAMPING, .name = "damping", .unit = "N*s/m", .json = "damping_N_s_m",                    \
      .flags = LAW_NONNEG, .json_alt = "max_damping_N_s_m",                                        \
      .alt = LAW_IF(RUB_LAW, EQ, RUB_IMPACT))                                                      \
    X(RUB_RADIUS, .name = "radius", .unit = "m", .json = "radius_m",                               \
      .flags = LAW_FIELD | LAW_POSITIVE)                                                           \
    X(RUB_STATOR_X, .name = "offset", .unit = "m", .json = "stator_x_m",                           \
      .flags = LAW_FIELD | LAW_PAIR)                                                               \
    X(RUB_STATOR_Y, .name = "offset", .unit = "m", .json = "stator_y_m")                           \
    X(RUB_FRICTION_VELOCITY, .name = "friction_velocity", .unit = "m/s",                           \
      .json = "friction_velocity_m_s", .flags = LAW_FIELD | LAW_POSITIVE, .dflt = 1e-3)            \
    X(RUB_LAW, .name = "law", .json = "law", .flags = LAW_CHOICE, .words = "linear hertz impact",  \
      .hint = "linear, hertz or impact", .when = LAW_IF(RUB_LAW, NE, RUB_LINEAR))                  \
    X(RUB_EXPONENT, .name = "exponent", .json = "exponent", .flags = LAW_RANGE, .lo = 1, .hi = 3,  \
      .dflt = 1.5, .hint = "3/2 for Hertz point contact", .when = LAW_IF(RUB_LAW, NE, RUB_LINEAR)) \
    X(RUB_DISSIPATION, .name = "dissipation", .unit = "s/m", .json = "dissipation_s_m",            \
      .flags = LAW_NONNEG, .when = LAW_IF(RUB_LAW, EQ, RUB_HERTZ))                                 \
    X(RUB_DEPTH, .name = "damping_depth", .unit = "m", .json = "damping_depth_m",                  \
      .flags = LAW_REQUIRED | LAW_POSITIVE, .when = LAW_IF(RUB_LAW, EQ, RUB_IMPACT))               \
    X(RUB_SECTOR_START, .name = "sector_start", .unit = "rad", .json = "sector_start_rad",         \
      .when = LAW_IF(RUB_SECTOR_SPAN, GT, 0))                                                      \
    X(RUB_SECTOR_SPAN, .name = "sector_span", .unit = "rad", .json = "sector_span_rad",            \
      .when = LAW_IF(RUB_SECTOR_SPAN, GT, 0))
enum { RUB_PARAMS(LAW_ENUM) RUB_NPARAM };
/* The outputs a probe records, in out[]'s order. */
#define RUB_OUTPUTS      "fn", "ft", "penetration", "torque", "fx", "fy"
#define RUB_OUTPUT_UNITS "N", "N", "m", "N*m", "N", "N"

/* A response growing without bound at a rub (the Newmark core's divergence
   check, runtime/numerics/newmark_core.h). */
#define RUB_DIVERGES                                                                               \
    "a rub in full-annular contact with friction drives dry-friction whip (backward whirl near "   \
    "the natural frequency of the rotor on the contact stiffness): lower the friction or the "     \
    "contact stiffness, open the clearance or damp the supports; a smaller step will not help"
enum { RUB_NOUT = 6, RUB_PENETRATION = 2, RUB_FX = 4 }; /* the outputs "penetration", "fx" */

/* The normal force of the contact law at penetration p > 0 and rate pd,
   with ∂F/∂p and ∂F/∂ṗ (before the no-pull limit). */
static inline double rub_normal(const double *prm, double p, double pd, double *Fp, double *Fv)
{
    const double k = prm[RUB_STIFFNESS], c = prm[RUB_DAMPING];
    if (prm[RUB_LAW] == RUB_HERTZ) {
        double n = prm[RUB_EXPONENT], a = 1.5 * prm[RUB_DISSIPATION], pn = pow(p, n);
        *Fp = k * n * pow(p, n - 1) * (1 + a * pd);
        *Fv = k * pn * a;
        return k * pn * (1 + a * pd);
    }
    if (prm[RUB_LAW] == RUB_IMPACT) {
        double e = prm[RUB_EXPONENT], d = prm[RUB_DEPTH], u = d > 0 ? p / d : 1, S = 1, dS = 0;
        if (u < 1) S = u * u * (3 - 2 * u), dS = 6 * u * (1 - u) / d;
        *Fp = k * e * pow(p, e - 1) + c * dS * pd;
        *Fv = c * S;
        return k * pow(p, e) + c * S * pd;
    }
    *Fp = k;
    *Fv = c;
    return k * p + c * pd;
}

/* Is direction n within a local stator's sector (always, for a ring)? */
static inline int rub_in_sector(const double *prm, const double n[2])
{
    double span = prm[RUB_SECTOR_SPAN];
    if (!(span > 0)) return 1;
    double a = atan2(n[1], n[0]) - prm[RUB_SECTOR_START], two_pi = 6.283185307179586;
    a -= two_pi * floor(a / two_pi);
    return a <= span;
}

/* The rotor's point q from the stator's centre: d, and its length. */
static inline double rub_offset(const double *p, const double q[2], double d[2])
{
    d[0] = q[0] - p[RUB_STATOR_X], d[1] = q[1] - p[RUB_STATOR_Y];
    return sqrt(d[0] * d[0] + d[1] * d[1]);
}

/* Is the rotor's point q clear of the stator: rub_contact's own test, so
   that out of contact (its force, Jacobians and outputs 0, no contact) a
   generated solver skips the call (compiler/emit/emit_model.c)? */
static inline int rub_clear(const double *p, const double q[2])
{
    double d[2];
    return !(rub_offset(p, q, d) > p[RUB_CLEARANCE]);
}

/* No contact: the force, Jacobians and outputs 0 (rub_contact writes
   every entry of each in contact, so only here). */
static inline int rub_apart(double f[2], double dfdq[4], double dfdv[4], double out[RUB_NOUT])
{
    for (int i = 0; i < 4; i++) dfdq[i] = dfdv[i] = 0.0;
    f[0] = f[1] = 0.0;
    for (int i = 0; i < RUB_NOUT; i++) out[i] = 0.0;
    return 0;
}

/* The contact of the rotor's point q (velocity v, spinning at omega) with
   the stator: the law of the header's comment. */
static inline int rub_contact(const double *p, const double q[2], const double v[2], double omega,
                              double f[2], double dfdq[4], double dfdv[4], double out[RUB_NOUT])
{
    const double delta = p[RUB_CLEARANCE], mu = p[RUB_FRICTION], R = p[RUB_RADIUS];
    const double veps = p[RUB_FRICTION_VELOCITY];
    double d[2], r = rub_offset(p, q, d);
    if (!(r > delta)) return rub_apart(f, dfdq, dfdv, out); /* rub_clear */
    double n[2] = {d[0] / r, d[1] / r}, t[2] = {-n[1], n[0]};
    if (!rub_in_sector(p, n)) return rub_apart(f, dfdq, dfdv, out);
    /* the sliding first: tanh is a call, and before it little is live */
    double vrel = omega * R + t[0] * v[0] + t[1] * v[1];
    double s = tanh(vrel / veps), ds = (1 - s * s) / veps;
    double pen = r - delta, pdot = n[0] * v[0] + n[1] * v[1], Fp, Fv;
    double Fn = rub_normal(p, pen, pdot, &Fp, &Fv);
    /* ∂n_i/∂q_j = (δ_ij − n_i n_j)/r ; t = (−n_y, n_x); the 2 × 2 entries
       one by one in scalars (the same expressions as loops over i, j:
       the same numbers, none of them through memory) */
    const double n0 = n[0], n1 = n[1], t0 = t[0], t1 = t[1], v0 = v[0], v1 = v[1];
    const double dn00 = (1 - n0 * n0) / r, dn01 = -n0 * n1 / r, dn10 = -n1 * n0 / r,
                 dn11 = (1 - n1 * n1) / r;
    const double dt00 = -dn10, dt01 = -dn11, dt10 = dn00, dt11 = dn01;
    double dFn_q0 = Fp * n0 + Fv * (v0 * dn00 + v1 * dn10),
           dFn_q1 = Fp * n1 + Fv * (v0 * dn01 + v1 * dn11), dFn_v0 = Fv * n0, dFn_v1 = Fv * n1;
    if (Fn < 0) { /* separating faster than the spring pushes: no pull */
        Fn = 0;
        dFn_q0 = dFn_q1 = dFn_v0 = dFn_v1 = 0;
    }
    const double ds_q0 = ds * (v0 * dt00 + v1 * dt10), ds_q1 = ds * (v0 * dt01 + v1 * dt11);
    const double ds_v0 = ds * t0, ds_v1 = ds * t1;
    const double g0 = n0 + mu * s * t0, g1 = n1 + mu * s * t1, Fmu = Fn * mu;
    f[0] = -Fn * g0, f[1] = -Fn * g1;
    dfdq[0] = -dFn_q0 * g0 - Fn * (dn00 + mu * (ds_q0 * t0 + s * dt00));
    dfdq[1] = -dFn_q1 * g0 - Fn * (dn01 + mu * (ds_q1 * t0 + s * dt01));
    dfdq[2] = -dFn_q0 * g1 - Fn * (dn10 + mu * (ds_q0 * t1 + s * dt10));
    dfdq[3] = -dFn_q1 * g1 - Fn * (dn11 + mu * (ds_q1 * t1 + s * dt11));
    dfdv[0] = -dFn_v0 * g0 - Fmu * ds_v0 * t0;
    dfdv[1] = -dFn_v1 * g0 - Fmu * ds_v1 * t0;
    dfdv[2] = -dFn_v0 * g1 - Fmu * ds_v0 * t1;
    dfdv[3] = -dFn_v1 * g1 - Fmu * ds_v1 * t1;
    out[0] = Fn;
    out[1] = mu * Fn * s;
    out[2] = pen;
    out[3] = -mu * Fn * s * R;
    out[4] = f[0];
    out[5] = f[1];
    return 1;
}

/* The kernel of a rub on a rotor point (x, y). */
static inline int rub_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                            double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    return rub_contact(p, mo->q, mo->v, mo->omega, f, dfdq, dfdv, out);
}

/* A rub between the rotor (port 1) and a casing body (port 2) with its own
   mass, stiffness and damping: the law above on the relative motion
   d = q₁ − q₂ (the casing does not spin), the force f on the rotor and −f
   on the casing (law_two_port).  q, v: (x₁, y₁, x₂, y₂). */
static inline int rub_casing_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                                   double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    const double *q = mo->q, *v = mo->v;
    double dq[2] = {q[0] - q[2], q[1] - q[3]}, dv[2] = {v[0] - v[2], v[1] - v[3]};
    double f1[2], J[4], Jv[4];
    int c = rub_contact(p, dq, dv, mo->omega, f1, J, Jv, out);
    law_two_port(f1, J, Jv, f, dfdq, dfdv);
    return c;
}

/* A rub on a rotor with torsion DOFs: port (x, y, φ).  The rotor's surface
   slides at (Ω + φ̇) R + t·v, and the contact force at the contact point
   R n twists the rotor by T = R (n × f) = −μ F_n s R (docs/physics.md
   §9g).  f, dfdq, dfdv: 3 entries, 3×3 row-major. */
static inline int rub_torsion_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                                    double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    const double *q = mo->q, *v = mo->v;
    double f2[2], J[4], Jv[4];
    for (int i = 0; i < 9; i++) dfdq[i] = dfdv[i] = 0.0;
    int c = rub_contact(p, q, v, mo->omega + v[2], f2, J, Jv, out);
    f[0] = f2[0], f[1] = f2[1], f[2] = out[3];
    if (!c) return 0;
    const double R = p[RUB_RADIUS];
    double d[2], r = rub_offset(p, q, d);
    double n[2] = {d[0] / r, d[1] / r}, t[2] = {-n[1], n[0]};
    double dn[2][2] = {{(1 - n[0] * n[0]) / r, -n[0] * n[1] / r},
                       {-n[1] * n[0] / r, (1 - n[1] * n[1]) / r}};
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++) {
            dfdq[3 * i + j] = J[2 * i + j];
            dfdv[3 * i + j] = Jv[2 * i + j];
        }
        dfdv[3 * i + 2] =
            R * (Jv[2 * i] * t[0] + Jv[2 * i + 1] * t[1]); /* through the surface speed */
    }
    for (int j = 0; j < 3; j++) { /* T = R (n_x f_y − n_y f_x) */
        double dnx = j < 2 ? dn[0][j] : 0, dny = j < 2 ? dn[1][j] : 0;
        dfdq[6 + j] = R * (dnx * f2[1] + n[0] * dfdq[3 + j] - dny * f2[0] - n[1] * dfdq[j]);
        dfdv[6 + j] = R * (n[0] * dfdv[3 + j] - n[1] * dfdv[j]);
    }
    return 1;
}

#endif
