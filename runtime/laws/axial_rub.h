/*
 * axial_rub.h — axial rub between a rotor's thrust-disk face and a flat
 * stator face perpendicular to the rotor axis z: the full-annular rub of the
 * axial-rub paper (Hao et al., J. Low Freq. Noise Vib. Active Control 40(3),
 * 2021, eq. (1)), and the partial ("point") rub of a tilted face.
 *
 * Port q = (x, y, θx, θy, θz, z) of the disk's node, v its rates.  A small
 * tilt moves the face point at (r cos ψ, r sin ψ) axially, and the stator
 * sits on the side s = ±1 (+1: contact when the face moves toward +z):
 *
 *   w(r,ψ) = z + r (θx sin ψ − θy cos ψ),   δ = s w − g(t),   δ̇ = s ẇ
 *   p = k_a δ + c_a δ̇   where δ > 0, but never below 0 (contact does not pull)
 *   k_a = K / A,  c_a = C / A,  A = π (R2² − R1²),  R1 ≤ r ≤ R2
 *
 * Friction opposes the face's surface speed Ωs r e_ψ, Ωs = ω + θ̇z:
 * traction μ p σ (sin ψ, −cos ψ), σ = tanh(Ωs r_m / v_f) (sign(Ωs) if
 * v_f = 0, and 0 at Ωs = 0), r_m = 2 (R2³ − R1³) / (3 (R2² − R1²)) the
 * uniform-pressure moment arm.  With dA = r dr dψ the generalised forces on
 * the rotor are
 *
 *   F_x = μσ ∫ p sin ψ dA,     F_y = −μσ ∫ p cos ψ dA,
 *   M_x = −s ∫ r sin ψ p dA,   M_y = s ∫ r cos ψ p dA,
 *   T_z = −μσ ∫ r p dA,        F_z = −s ∫ p dA;
 *
 * F_z, M_x, M_y are −∂U/∂q of U = ½ k_a ∫ δ² dA (∂δ/∂z = s,
 * ∂δ/∂θx = s r sin ψ, ∂δ/∂θy = −s r cos ψ).  In full contact without tilt
 * F_z = −s K (s z − g) (the paper's F_A) and T_z = −μ σ r_m |F_z| (its M_Af);
 * a tilt adds the restoring moments M_x = −k_a θx π (R2⁴ − R1⁴)/4,
 * M_y = −k_a θy π (R2⁴ − R1⁴)/4 (either side) and the lateral friction
 * F_x = s μσ k_a θx π (R2³ − R1³)/3, F_y = s μσ k_a θy π (R2³ − R1³)/3.
 *
 * Quadrature: 4-point Gauss–Legendre in r over [R1, R2] times 36 equal
 * angles ψ_j = (j + ½) 2π/36.  In full contact the integrands are
 * polynomials of degree ≤ 3 in r and trigonometric polynomials of degree ≤ 2
 * in ψ, so the rule is exact; in partial contact (the kink δ = 0 crosses the
 * face) it is an approximation: against a fine integration, ~1e-4 relative
 * in F_z and T_z and up to ~2e-3 in the smaller lateral forces and moments
 * for the tilts of tests/unit/test_axial_rub.c.
 * A quadrature point is in contact when δ > 0; its pressure may still be 0
 * (separating faster than the spring pushes).  The Jacobians are the exact
 * derivatives of this discrete force (including ∂σ/∂θ̇z and the damping).
 *
 * The clearance g(t) is piecewise linear through npts points (t_i, g_i),
 * t increasing, constant before the first and after the last; g < 0 is a
 * preload.
 *
 * Parameters: AXR_PARAMS below (SI): the face stiffness K (N/m), the
 * friction μ, the inner and outer radii R1, R2, the side s (±1), the face
 * damping C (N·s/m), the friction velocity v_f (m/s; 0: plain sign), and
 * the clearance profile: npts (1..AXR_MAX_POINTS) points t_i, g_i.
 * Outputs: f (6, on the rotor in q's order), df/dq and df/dv (6×6,
 * row-major, [i*6 + j] = ∂f_i/∂q_j), and out = {F_z, T_z, s z − g (mean
 * penetration), contact fraction (share of ∫dA), F_x, F_y}.
 * Returns 1 if any quadrature point is in contact, else 0.
 */
#ifndef WHIRL_KERNEL_AXIAL_RUB_H
#define WHIRL_KERNEL_AXIAL_RUB_H

#include "runtime/laws/law.h"
#include "runtime/laws/quadrature.h"

#include <math.h>

/* The side and the clearance (a value or a table in time) are read by the
   checker's rule (compiler/check_axial.c). */
/* the time, clearance pairs side by side */
/* clang-format off */
#define AXR_PARAMS(X)                                                                              \
    X(AXR_K, .name = "stiffness", .unit = "N/m", .json = "stiffness_N_m",                          \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(AXR_MU, .name = "friction", .json = "friction", .flags = LAW_FIELD | LAW_NONNEG)             \
    X(AXR_R1, .name = "inner_radius", .unit = "m", .json = "inner_radius_m",                       \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_NONNEG)                                              \
    X(AXR_R2, .name = "outer_radius", .unit = "m", .json = "outer_radius_m",                       \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(AXR_SIDE, .name = "side", .json = "side", .dflt = 1)                                         \
    X(AXR_C, .name = "damping", .unit = "N*s/m", .json = "damping_N_s_m",                          \
      .flags = LAW_FIELD | LAW_NONNEG)                                                             \
    X(AXR_VF, .name = "friction_velocity", .unit = "m/s", .json = "friction_velocity_m_s",         \
      .flags = LAW_FIELD | LAW_POSITIVE, .dflt = 1e-3)                                             \
    X(AXR_NPTS, .name = "clearance_points", .flags = LAW_HIDDEN)                                   \
    X(AXR_T0, .name = "clearance_time", .unit = "s", .json = "clearance_times_s",                  \
      .array = LAW_ARRAY_BY(AXR_NPTS), .stride = 2)                                                \
    X(AXR_G0, .name = "clearance", .unit = "m", .json = "clearances_m",                            \
      .array = LAW_ARRAY_BY(AXR_NPTS), .stride = 2)                                                \
    X(AXR_T1, .flags = LAW_HIDDEN) X(AXR_G1, .flags = LAW_HIDDEN)                                  \
    X(AXR_T2, .flags = LAW_HIDDEN) X(AXR_G2, .flags = LAW_HIDDEN)                                  \
    X(AXR_T3, .flags = LAW_HIDDEN) X(AXR_G3, .flags = LAW_HIDDEN)
/* clang-format on */
enum { AXR_PARAMS(LAW_ENUM) AXR_NPARAM };
/* The outputs a probe records, in out[]'s order. */
#define AXR_OUTPUTS "fz", "torque", "penetration", "contact", "fx", "fy"
enum { AXR_NOUT = 6, AXR_NANG = 36, AXR_MAX_POINTS = (AXR_NPARAM - AXR_T0) / 2 };

/* g(t): piecewise linear through the profile's points. */
static inline double axial_rub_gap(const double *p, double t)
{
    int n = (int)p[AXR_NPTS];
    if (n < 1) n = 1;
    if (n > AXR_MAX_POINTS) n = AXR_MAX_POINTS;
    const double *pt = p + AXR_T0;
    if (!(t > pt[0])) return pt[1];
    for (int i = 1; i < n; i++)
        if (t < pt[2 * i]) {
            double t0 = pt[2 * i - 2], g0 = pt[2 * i - 1], t1 = pt[2 * i], g1 = pt[2 * i + 1];
            return g0 + (g1 - g0) * (t - t0) / (t1 - t0);
        }
    return pt[2 * n - 1];
}

/* σ(Ωs) and dσ/dΩs. */
static inline double axial_rub_sigma(double vf, double rm, double Os, double *dsig)
{
    *dsig = 0;
    if (vf > 0) {
        double s = tanh(Os * rm / vf);
        *dsig = (1 - s * s) * rm / vf;
        return s;
    }
    return Os > 0 ? 1 : Os < 0 ? -1 : 0;
}

/* Add one quadrature point (radius r, sn = sin ψ, cs = cos ψ, weight
   W = w_r r dψ) to the pressure moments mom_k = ∫ φ_k p dA, φ = (sin ψ,
   cos ψ, r, r sin ψ, r cos ψ, 1), and to N[k*6 + j] = ∫ φ_k e_j dA over the
   pressed points, e = ∂w/∂q = (0, 0, r sin ψ, −r cos ψ, 0, 1); then
   ∂mom_k/∂q_j = k_a s N_kj and ∂mom_k/∂v_j = c_a s N_kj.  Returns 1 if δ > 0. */
static inline int axial_rub_point(const double *p, const double *q, const double *v, double g,
                                  double r, double sn, double cs, double W, double mom[6],
                                  double N[36])
{
    const double K = p[AXR_K], C = p[AXR_C], s = p[AXR_SIDE];
    const double A = 3.141592653589793 * (p[AXR_R2] * p[AXR_R2] - p[AXR_R1] * p[AXR_R1]);
    double e[6] = {0, 0, r * sn, -r * cs, 0, 1};
    double w = q[5] + r * (q[2] * sn - q[3] * cs), wd = v[5] + r * (v[2] * sn - v[3] * cs);
    double delta = s * w - g;
    if (!(delta > 0)) return 0;
    double pr = (K * delta + C * s * wd) / A;
    if (!(pr > 0)) return 1; /* separating: no pull, no tangent */
    double phi[6] = {sn, cs, r, r * sn, r * cs, 1};
    for (int k = 0; k < 6; k++) {
        mom[k] += W * phi[k] * pr;
        for (int j = 2; j < 6; j++) N[6 * k + j] += W * phi[k] * e[j];
    }
    return 1;
}

/* The rub at time mo->t, spin mo->omega (q, v: the 6 port coordinates
   and rates).  f, dfdq, dfdv and out are always filled (zeros out of
   contact, but out[2] = s z − g). */
static inline int axial_rub_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                                  double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    const double *q = mo->q, *v = mo->v, omega = mo->omega, t = mo->t;
    const double *gx = quad_gl4_x, *gw = quad_gl4_w; /* runtime/laws/quadrature.h */
    const double K = p[AXR_K], C = p[AXR_C], mu = p[AXR_MU], s = p[AXR_SIDE];
    const double R1 = p[AXR_R1], R2 = p[AXR_R2], two_pi = 6.283185307179586;
    double g = axial_rub_gap(p, t), mom[6] = {0}, N[36] = {0}, Wc = 0, Wall = 0;
    int touch = 0;
    for (int i = 0; i < 6; i++) f[i] = 0;
    for (int i = 0; i < 36; i++) dfdq[i] = dfdv[i] = 0;
    for (int i = 0; i < AXR_NOUT; i++) out[i] = 0;
    out[2] = s * q[5] - g;
    if (!(R2 > R1)) return 0;
    double mid = 0.5 * (R2 + R1), half = 0.5 * (R2 - R1), dpsi = two_pi / AXR_NANG;
    for (int j = 0; j < AXR_NANG; j++) {
        double sn = sin((j + 0.5) * dpsi), cs = cos((j + 0.5) * dpsi);
        for (int a = 0; a < 4; a++) {
            double r = mid + half * gx[a], W = half * gw[a] * r * dpsi;
            int c = axial_rub_point(p, q, v, g, r, sn, cs, W, mom, N);
            touch |= c;
            Wc += c * W;
            Wall += W;
        }
    }
    if (!touch) return 0;
    double rm = 2 * (R2 * R2 * R2 - R1 * R1 * R1) / (3 * (R2 * R2 - R1 * R1)), dsig;
    double sig = axial_rub_sigma(p[AXR_VF], rm, omega + v[4], &dsig);
    /* f_i = L_i mom_k(i): the friction rows scale with σ, the normal ones with s */
    static const int row[6] = {0, 1, 3, 4, 2, 5};
    double L[6] = {mu * sig, -mu * sig, -s, s, -mu * sig, -s};
    double dL[6] = {mu * dsig, -mu * dsig, 0, 0, -mu * dsig, 0};
    const double A = 3.141592653589793 * (R2 * R2 - R1 * R1), ka = K / A, ca = C / A;
    for (int i = 0; i < 6; i++) {
        int k = row[i];
        f[i] = L[i] * mom[k];
        for (int j = 0; j < 6; j++) {
            dfdq[6 * i + j] = L[i] * ka * s * N[6 * k + j];
            dfdv[6 * i + j] = L[i] * ca * s * N[6 * k + j];
        }
        dfdv[6 * i + 4] += dL[i] * mom[k];
    }
    out[0] = f[5];
    out[1] = f[4];
    out[3] = Wc / Wall;
    out[4] = f[0];
    out[5] = f[1];
    return 1;
}

#endif
