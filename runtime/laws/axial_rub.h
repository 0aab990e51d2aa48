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
 * Integration.  Along a ray ψ, δ and p are linear in r, so the pressed span
 * (the part of [R1, R2] where δ > 0 and p > 0) and the radial integrals over
 * it are exact, in closed form.  The span's ends are smooth in ψ except at
 * breakpoints found in closed form (δ or p changing sign at R1 or R2, and
 * the edges δ = 0 and p = 0 crossing): the arcs between them are integrated
 * by 8-point Gauss–Legendre on pieces of at most π/4, graded geometrically
 * toward an end near a singularity of the span's ends (d1 = 0 or P1 = 0,
 * outside the arc); with no breakpoint the integrands are trigonometric
 * polynomials of degree ≤ 2 and 8 equal angles are exact.  So a thin
 * crescent of a grazing touch is integrated as well as a wide one: the
 * force and moments are within 1e-9 of |F_z| (forces) and |F_z| R2
 * (moments) at every contact share (docs/physics.md §9f gives the
 * measurements).  The Jacobians are the exact derivatives of the integrals
 * (including ∂σ/∂θ̇z, the damping and, where an approaching face's pressure
 * jumps at δ = 0, the moving edge's term ∮ φ p e r / |∂δ/∂r| dψ).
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
 * penetration), contact (the pressed share of the face's area: ∫dA where
 * p > 0, over A), F_x, F_y, M_x, M_y} (M: the tilting moments, f[2], f[3]).
 * Returns 1 if the face overlaps the stator anywhere (δ > 0; its pressure
 * may still be 0 where it separates faster than the spring pushes), else 0.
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
    X(AXR_NOPITCH, .name = "pitch", .json = "pitch_off", .dflt = 0)                                \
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
#define AXR_OUTPUTS      "fz", "torque", "penetration", "contact", "fx", "fy", "mx", "my"
#define AXR_OUTPUT_UNITS "N", "N*m", "m", "-", "N", "N", "N*m", "N*m"
enum { AXR_FX = 4, AXR_NOUT = 8, AXR_NANG = 36, AXR_MAX_POINTS = (AXR_NPARAM - AXR_T0) / 2 };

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

/* The face at one instant, as the rays ψ see it: along a ray
   δ(r) = d0 + d1 r and p(r) = P0 + P1 r (before the clip at 0), with
   d1 = s a(ψ), a = θx sin ψ − θy cos ψ, P1 = k_a d1 + c_a s b(ψ),
   b = θ̇x sin ψ − θ̇y cos ψ. */
typedef struct axr_face {
    double s, ka, ca, R1, R2, d0, P0, vz, q2, q3, v2, v3;
    int damped; /* c_a ≠ 0: p > 0 is a second constraint */
} axr_face;

/* Sums over the pressed region: mom_k = ∫ φ_k p dA, φ = (sin ψ, cos ψ, r,
   r sin ψ, r cos ψ, 1); N[k][j] = ∫ φ_k e_j dA, e = ∂w/∂q on (θx, θy, z)
   = (r sin ψ, −r cos ψ, 1); B[k][j] = ∮ φ_k p e_j r / |d1| dψ along the
   edge δ = 0 where p jumps there (the damping of an approaching face);
   area = ∫ dA. */
enum { AXR_MOM = 0, AXR_N = 6, AXR_B = 24, AXR_AREA = 42, AXR_NACC = 43 };

/* Where a ray is pressed: [*ra, *rb] ⊂ [R1, R2]; *lo, *hi = 1 if the end is
   on the edge δ = 0 inside the face.  0 if nowhere. */
static inline int axial_rub_span(const axr_face *F, double d1, double P1, double *ra, double *rb,
                                 int *lo, int *hi)
{
    double a = F->R1, b = F->R2;
    *lo = *hi = 0;
    for (int c = 0; c < 1 + F->damped; c++) { /* δ > 0, then p > 0 */
        double c0 = c ? F->P0 : F->d0, c1 = c ? P1 : d1;
        if (c1 > 0 && -c0 / c1 > a) a = -c0 / c1, *lo = !c;
        if (c1 < 0 && -c0 / c1 < b) b = -c0 / c1, *hi = !c;
        if (c1 == 0 && !(c0 > 0)) return 0;
    }
    *ra = a, *rb = b;
    return b > a;
}

/* Add W times the radial integrals (exact: p is linear in r) of the ray ψ,
   sn = sin ψ, cs = cos ψ, to acc. */
static inline void axial_rub_ray(const axr_face *F, double sn, double cs, double W,
                                 double acc[AXR_NACC])
{
    double d1 = F->s * (F->q2 * sn - F->q3 * cs);
    double bv = F->v2 * sn - F->v3 * cs, P1 = F->ka * d1 + F->ca * F->s * bv, ra, rb;
    int lo, hi;
    if (!axial_rub_span(F, d1, P1, &ra, &rb, &lo, &hi)) return;
    /* p from the pressed span's inner end, p = pa + P1 x, x = r − ra ∈ [0, h]: no
       cancellation between P0 and P1 r on a thin crescent */
    double h = rb - ra, h2 = h * h, h3 = h2 * h, h4 = h3 * h;
    double pa = F->ca * F->s * (F->vz + ra * bv) + (lo ? 0 : F->ka * (F->d0 + d1 * ra));
    if (F->damped && !lo && ra > F->R1) pa = 0; /* the edge p = 0 */
    double J[4] = {0, ra * h + h2 / 2, ra * ra * h + ra * h2 + h3 / 3,
                   ra * ra * ra * h + 1.5 * ra * ra * h2 + ra * h3 + h4 / 4};
    double I1 = pa * J[1] + P1 * (ra * h2 / 2 + h3 / 3);
    double I2 = pa * J[2] + P1 * (ra * ra * h2 / 2 + 2 * ra * h3 / 3 + h4 / 4);
    const double tk[6] = {sn, cs, 1, sn, cs, 1}, tj[3] = {sn, -cs, 1};
    static const int pk[6] = {0, 0, 1, 1, 1, 0}, pj[3] = {1, 1, 0};
    for (int k = 0; k < 6; k++) {
        acc[AXR_MOM + k] += W * tk[k] * (pk[k] ? I2 : I1);
        for (int j = 0; j < 3; j++)
            acc[AXR_N + 3 * k + j] += W * tk[k] * tj[j] * J[1 + pk[k] + pj[j]];
    }
    acc[AXR_AREA] += W * J[1];
    for (int end = 0; end < 2; end++) { /* moving edges δ = 0 where p > 0 */
        double r = end ? rb : ra;
        if (!(end ? hi : lo)) continue;
        double pe = F->ca * F->s * (F->vz + r * bv);
        if (!(pe > 0)) continue;
        double rp[3] = {1, r, r * r}, c = W * pe * r / fabs(d1);
        for (int k = 0; k < 6; k++)
            for (int j = 0; j < 3; j++)
                acc[AXR_B + 3 * k + j] += c * tk[k] * tj[j] * rp[pk[k] + pj[j]];
    }
}

/* The angles ψ in [0, 2π) where α + β sin ψ + γ cos ψ = 0 (a sign change),
   appended to br. */
static inline int axial_rub_roots(double al, double be, double ga, double *br, int n)
{
    const double two_pi = 6.283185307179586;
    double rho = hypot(be, ga);
    if (!(rho > fabs(al))) return n;
    double ph = atan2(ga, be), u = asin(-al / rho), x[2] = {u - ph, 3.141592653589793 - u - ph};
    for (int i = 0; i < 2; i++) {
        double y = fmod(x[i], two_pi);
        br[n++] = y < 0 ? y + two_pi : y;
    }
    return n;
}

/* Angular distance from ψ to the nearest of the m angles sg (and sg + π). */
static inline double axial_rub_gapto(double psi, const double *sg, int m)
{
    double best = 1e300;
    for (int i = 0; i < m; i++) {
        double d = fmod(fabs(psi - sg[i]), 3.141592653589793);
        best = fmin(best, fmin(d, 3.141592653589793 - d));
    }
    return best;
}

/* The longest piece of arc and the grading threshold (ends nearer a
   singularity than AXR_GRADE times the arc are graded); overridable when
   compiling, to check the rule against a finer one (docs/physics.md §9f). */
#ifndef AXR_PIECE
#define AXR_PIECE 0.7853981633974483
#endif
#ifndef AXR_GRADE
#define AXR_GRADE 0.5
#endif
/* 8-point Gauss–Legendre over [a, b], split into pieces of at most
   AXR_PIECE; sin and cos of the nodes mid ± half x_i by the angle sums. */
static inline void axial_rub_gl8(const axr_face *F, double a, double b, double acc[AXR_NACC])
{
    int np = (int)ceil((b - a) / AXR_PIECE);
    double len = (b - a) / (np > 0 ? np : 1), half = 0.5 * len, sx[4], cx[4];
    for (int i = 0; i < 4 && np > 0; i++)
        sx[i] = sin(half * quad_gl8_x[i]), cx[i] = cos(half * quad_gl8_x[i]);
    for (int p = 0; p < np; p++) {
        double mid = a + (p + 0.5) * len, sm = sin(mid), cm = cos(mid);
        for (int i = 0; i < 4; i++) {
            double w = half * quad_gl8_w[i];
            axial_rub_ray(F, sm * cx[i] + cm * sx[i], cm * cx[i] - sm * sx[i], w, acc);
            axial_rub_ray(F, sm * cx[i] - cm * sx[i], cm * cx[i] + sm * sx[i], w, acc);
        }
    }
}

/* One arc between breakpoints, over which the span's ends are smooth in ψ.
   Their singularities lie where d1 = 0 (or P1 = 0) outside the arc; the
   halves of the arc are cut in pieces whose lengths double away from each
   end, starting at the end's distance to the nearest singularity, so every
   piece is at least its own length away from one (geometric grading). */
static inline void axial_rub_arc(const axr_face *F, double a, double b, double acc[AXR_NACC])
{
    double m = 0.5 * (a + b), sn = sin(m), cs = cos(m), d1 = F->s * (F->q2 * sn - F->q3 * cs);
    double P1 = F->ka * d1 + F->ca * F->s * (F->v2 * sn - F->v3 * cs), ra, rb, sg[2];
    int lo, hi, ns = 0;
    if (!axial_rub_span(F, d1, P1, &ra, &rb, &lo, &hi)) return;
    if (lo || hi) sg[ns++] = atan2(F->q3, F->q2); /* d1 = 0 */
    if (F->damped && ((!lo && ra > F->R1) || (!hi && rb < F->R2)))
        sg[ns++] = atan2(F->ka * F->q3 + F->ca * F->v3, F->ka * F->q2 + F->ca * F->v2); /* P1 = 0 */
    double ga = axial_rub_gapto(a, sg, ns), gb = axial_rub_gapto(b, sg, ns);
    if (fmin(ga, gb) >= AXR_GRADE * (b - a)) {
        axial_rub_gl8(F, a, b, acc);
        return;
    }
    for (int side = 0; side < 2; side++) {
        double e = side ? b : a, dir = side ? -1 : 1, g = side ? gb : ga, x = e;
        for (int lev = 0; lev < 60 && g < 0.5 * (b - a); lev++, g *= 2) {
            double y = e + dir * g;
            if (dir * (y - m) >= 0) break;
            axial_rub_gl8(F, fmin(x, y), fmax(x, y), acc);
            x = y;
        }
        axial_rub_gl8(F, fmin(x, m), fmax(x, m), acc);
    }
}

/* The integrals over the face: the breakpoints of the pressed span (δ or p
   changing sign at R1 or R2, the edges δ = 0 and p = 0 crossing) cut the
   circle into arcs, each integrated by axial_rub_arc; with none the
   integrands are trigonometric polynomials of degree ≤ 2 in ψ and 8 equal
   angles are exact. */
static inline void axial_rub_integrate(const axr_face *F, double acc[AXR_NACC])
{
    const double two_pi = 6.283185307179586;
    double br[10], Rs[2] = {F->R1, F->R2};
    int n = 0;
    for (int i = 0; i < AXR_NACC; i++) acc[i] = 0;
    for (int i = 0; i < 2; i++) {
        double R = Rs[i] * F->s;
        n = axial_rub_roots(F->d0, R * F->q2, -R * F->q3, br, n);
        if (F->damped)
            n = axial_rub_roots(F->P0, R * (F->ka * F->q2 + F->ca * F->v2),
                                -R * (F->ka * F->q3 + F->ca * F->v3), br, n);
    }
    if (F->damped) { /* d0 P1 − P0 d1 = 0, where the edges δ = 0 and p = 0 cross on the face */
        int n0 = n;
        n = axial_rub_roots(0, F->d0 * F->v2 - F->s * F->vz * F->q2,
                            F->s * F->vz * F->q3 - F->d0 * F->v3, br, n);
        for (int i = n0; i < n; i++) {
            double d1 = F->s * (F->q2 * sin(br[i]) - F->q3 * cos(br[i])), r = -F->d0 / d1;
            if (!(r > F->R1 && r < F->R2)) br[i--] = br[--n];
        }
    }
    if (n == 0) {
        for (int j = 0; j < 8; j++) {
            double psi = (j + 0.5) * two_pi / 8;
            axial_rub_ray(F, sin(psi), cos(psi), two_pi / 8, acc);
        }
        return;
    }
    for (int i = 1; i < n; i++) /* insertion sort */
        for (int j = i; j > 0 && br[j - 1] > br[j]; j--) {
            double t = br[j];
            br[j] = br[j - 1], br[j - 1] = t;
        }
    for (int i = 0; i < n; i++) {
        double a = br[i], b = i + 1 < n ? br[i + 1] : br[0] + two_pi;
        if (b > a) axial_rub_arc(F, a, b, acc);
    }
}

/* The rub at time mo->t, spin mo->omega (q, v: the 6 port coordinates
   and rates).  f, dfdq, dfdv and out are always filled (zeros out of
   contact, but out[2] = s z − g). */
static inline int axial_rub_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                                  double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    const double *q = mo->q, *v = mo->v, omega = mo->omega, t = mo->t;
    const double K = p[AXR_K], C = p[AXR_C], mu = p[AXR_MU], s = p[AXR_SIDE];
    const double R1 = p[AXR_R1], R2 = p[AXR_R2];
    /* `pitch off`: the face stays normal to z (the paper's full-annular
       model): the tilt neither moves the face nor feels its moments */
    const int pitch = p[AXR_NOPITCH] == 0;
    const double tx = pitch ? q[2] : 0, ty = pitch ? q[3] : 0;
    const double vtx = pitch ? v[2] : 0, vty = pitch ? v[3] : 0;
    double g = axial_rub_gap(p, t);
    for (int i = 0; i < 6; i++) f[i] = 0;
    for (int i = 0; i < 36; i++) dfdq[i] = dfdv[i] = 0;
    for (int i = 0; i < AXR_NOUT; i++) out[i] = 0;
    out[2] = s * q[5] - g;
    if (!(R2 > R1)) return 0;
    if (!(s * q[5] - g + hypot(tx, ty) * R2 > 0)) return 0; /* nowhere δ > 0 */
    const double A = 3.141592653589793 * (R2 * R2 - R1 * R1), ka = K / A, ca = C / A;
    axr_face F = {s,    ka, ca, R1,  R2,  s * q[5] - g, ka * (s * q[5] - g) + ca * s * v[5],
                  v[5], tx, ty, vtx, vty, ca != 0};
    double acc[AXR_NACC];
    axial_rub_integrate(&F, acc);
    double rm = 2 * (R2 * R2 * R2 - R1 * R1 * R1) / (3 * (R2 * R2 - R1 * R1)), dsig;
    double sig = axial_rub_sigma(p[AXR_VF], rm, omega + v[4], &dsig);
    /* f_i = L_i mom_k(i): the friction rows scale with σ, the normal ones with s */
    static const int row[6] = {0, 1, 3, 4, 2, 5}, col[3] = {2, 3, 5};
    double L[6] = {mu * sig, -mu * sig, -s, s, -mu * sig, -s};
    double dL[6] = {mu * dsig, -mu * dsig, 0, 0, -mu * dsig, 0};
    for (int i = 0; i < 6; i++) {
        int k = row[i];
        if (!pitch && (i == 2 || i == 3)) continue; /* no tilt moments */
        f[i] = L[i] * acc[AXR_MOM + k];
        for (int j = pitch ? 0 : 2; j < 3; j++) {
            double Nkj = acc[AXR_N + 3 * k + j], Bkj = acc[AXR_B + 3 * k + j];
            dfdq[6 * i + col[j]] = L[i] * s * (ka * Nkj + Bkj);
            dfdv[6 * i + col[j]] = L[i] * ca * s * Nkj;
        }
        dfdv[6 * i + 4] += dL[i] * acc[AXR_MOM + k];
    }
    out[0] = f[5];
    out[1] = f[4];
    out[3] = acc[AXR_AREA] / A;
    out[4] = f[0];
    out[5] = f[1];
    out[6] = f[2];
    out[7] = f[3];
    return 1;
}

#endif
