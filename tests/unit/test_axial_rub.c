/*
 * test_axial_rub.c — the axial (thrust-face) rub kernel
 * (runtime/laws/axial_rub.h) against hand calculations and an
 * independent fine integration over the annulus:
 *
 *   no contact; full contact without tilt, both sides and both spins
 *   (F_z = −s K (s z − g), T_z = −μ σ r_m |F_z|); full contact with a tilt
 *   (the restoring moments and the lateral friction it gives); partial
 *   contact of a strongly tilted face against a 2000 × 2000 midpoint rule;
 *   the clearance profile of the axial-rub paper; face damping and its
 *   no-pull limit; and the Jacobians against central differences.
 *
 * The face of the hand values: K = 5e9 N/m, μ = 0.3, R1 = 25 mm, R2 = 45 mm:
 *   R2² − R1² = 2.025e-3 − 6.25e-4 = 1.4e-3 m²,   A = π 1.4e-3 m²
 *   R2³ − R1³ = 9.1125e-5 − 1.5625e-5 = 7.55e-5 m³
 *   R2⁴ − R1⁴ = 4.100625e-6 − 3.90625e-7 = 3.71e-6 m⁴
 *   r_m = 2 · 7.55e-5 / (3 · 1.4e-3) = 1.51e-4 / 4.2e-3 = 0.0359523809524 m
 */
#include "tests/support/testlib.h"

#include "runtime/laws/axial_rub.h"

/* The kernel with the motion spelled out. */
static int axial_at(const double *p, const double *q, const double *v, double omega, double t,
                    double *f, double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega, .t = t};
    return axial_rub_force(p, &mo, f, J, Jv, NULL, out);
}

#include <string.h>

static const double PI = 3.141592653589793;
static const double RM = 1.51e-4 / 4.2e-3; /* r_m, by hand above */

/* The face above, side s, damping C, friction velocity vf, constant gap g. */
static void params(double *p, double s, double C, double vf, double g)
{
    memset(p, 0, AXR_NPARAM * sizeof *p);
    p[AXR_K] = 5e9, p[AXR_MU] = 0.3, p[AXR_R1] = 0.025, p[AXR_R2] = 0.045;
    p[AXR_SIDE] = s, p[AXR_C] = C, p[AXR_VF] = vf, p[AXR_NPTS] = 1, p[AXR_G0] = g;
}

/* f = (F_x, F_y, M_x, M_y, T_z, F_z) straight from the model's integrals by
   an n × n midpoint rule in (r, ψ) — independent of the kernel's quadrature. */
static void fine_force(const double *p, const double *q, const double *v, double omega, double t,
                       int n, double f[6])
{
    const double R1 = p[AXR_R1], R2 = p[AXR_R2], s = p[AXR_SIDE], mu = p[AXR_MU];
    const double A = PI * (R2 * R2 - R1 * R1), ka = p[AXR_K] / A, ca = p[AXR_C] / A;
    double g = axial_rub_gap(p, t), Os = omega + v[4], dr = (R2 - R1) / n, dp = 2 * PI / n;
    double sig = p[AXR_VF] > 0 ? tanh(Os * RM / p[AXR_VF]) : (Os > 0) - (Os < 0);
    double Ip = 0, Is = 0, Ic = 0, Ir = 0, Irs = 0, Irc = 0;
    for (int j = 0; j < n; j++) {
        double psi = (j + 0.5) * dp, sn = sin(psi), cs = cos(psi);
        for (int i = 0; i < n; i++) {
            double r = R1 + (i + 0.5) * dr, dA = r * dr * dp;
            double d = s * (q[5] + r * (q[2] * sn - q[3] * cs)) - g;
            double dd = s * (v[5] + r * (v[2] * sn - v[3] * cs));
            double pr = d > 0 ? fmax(ka * d + ca * dd, 0) : 0;
            Ip += pr * dA, Is += pr * sn * dA, Ic += pr * cs * dA;
            Ir += pr * r * dA, Irs += pr * r * sn * dA, Irc += pr * r * cs * dA;
        }
    }
    f[0] = mu * sig * Is, f[1] = -mu * sig * Ic, f[2] = -s * Irs, f[3] = s * Irc;
    f[4] = -mu * sig * Ir, f[5] = -s * Ip;
}

/* Largest |kernel − fine| / |fine| over the components with |fine| above
   1e-6 of the largest. */
static double fine_error(const double *p, const double *q, const double *v, double omega, double t)
{
    double f[6], J[36], Jv[36], out[AXR_NOUT], fine[6], big = 0, worst = 0;
    axial_at(p, q, v, omega, t, f, J, Jv, out);
    fine_force(p, q, v, omega, t, 2000, fine);
    for (int i = 0; i < 6; i++) big = fmax(big, fabs(fine[i]));
    for (int i = 0; i < 6; i++)
        if (fabs(fine[i]) > 1e-6 * big) worst = fmax(worst, fabs(f[i] - fine[i]) / fabs(fine[i]));
    return worst;
}

static void no_contact(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT];
    /* gap 1 um, z = 0.5 um, a tilt of 1e-6 rad: s w − g ≤ 0.5e-6 + 0.045e-6 − 1e-6 < 0 */
    params(p, 1, 1e4, 0, 1e-6);
    double q[6] = {1e-5, -2e-5, 1e-6, -0.5e-6, 0.1, 0.5e-6}, v[6] = {0, 0, 0.01, 0, 0, 0.01};
    CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 0);
    int zero = 1;
    for (int i = 0; i < 6; i++) zero &= f[i] == 0;
    for (int i = 0; i < 36; i++) zero &= J[i] == 0 && Jv[i] == 0;
    CHECK(zero);
    CHECK(out[0] == 0 && out[1] == 0 && out[3] == 0 && out[4] == 0 && out[5] == 0);
    CHECK_CLOSE(out[2], -0.5e-6, 1e-12); /* s z − g */
    /* the other side: the face moving toward +z never reaches a −z stator */
    params(p, -1, 0, 0, 0);
    double q2[6] = {0, 0, 0, 0, 0, 1e-7};
    CHECK(axial_at(p, q2, v, 300, 0, f, J, Jv, out) == 0 && f[5] == 0 && out[3] == 0);
}

/* F_z = −s K (s z − g) = −s · 5e9 · 1e-7 = −s 500 N;
   T_z = −μ σ r_m |F_z| = −0.3 · 500 · 0.0359523809524 = −5.39285714286 N·m (Ω > 0). */
static void full_contact(double *Fz_shown, double *Tz_shown)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], v[6] = {0};
    double Tz = -0.3 * 500 * RM;
    CHECK_CLOSE(Tz, -5.39285714286, 1e-11);
    for (int side = 0; side < 2; side++)
        for (int spin = 0; spin < 2; spin++) {
            double s = side ? -1 : 1, w = spin ? -300 : 300;
            params(p, s, 0, 0, 0);
            double q[6] = {3e-5, -1e-5, 0, 0, 0.2, s * 1e-7}; /* x, y, θz play no part */
            CHECK(axial_at(p, q, v, w, 0, f, J, Jv, out) == 1);
            CHECK_CLOSE(f[5], -s * 500, 1e-12);
            CHECK_CLOSE(f[4], spin ? -Tz : Tz, 1e-12); /* the torque opposes the spin */
            CHECK(fabs(f[0]) < 1e-9 * 500 && fabs(f[1]) < 1e-9 * 500);
            CHECK(fabs(f[2]) < 1e-9 * 500 && fabs(f[3]) < 1e-9 * 500);
            CHECK(out[0] == f[5] && out[1] == f[4] && out[4] == f[0] && out[5] == f[1]);
            CHECK_CLOSE(out[2], 1e-7, 1e-12);
            CHECK_CLOSE(out[3], 1, 1e-14);
            /* axial stiffness ∂F_z/∂z = −s · s K = −K, either side */
            CHECK_CLOSE(J[6 * 5 + 5], -5e9, 1e-12);
            if (side == 0 && spin == 0) *Fz_shown = f[5], *Tz_shown = f[4];
        }
    /* a preload g < 0 with the face at z = 0: the same force, out[2] = −g */
    params(p, 1, 0, 0, -1e-7);
    double q0[6] = {0};
    CHECK(axial_at(p, q0, v, 300, 0, f, J, Jv, out) == 1);
    CHECK_CLOSE(f[5], -500, 1e-12);
    CHECK_CLOSE(out[2], 1e-7, 1e-12);
    /* at rest (Ω = 0, v_f = 0): sign(0) = 0, no friction */
    params(p, 1, 0, 0, 0);
    double q1[6] = {0, 0, 0, 0, 0, 1e-7};
    CHECK(axial_at(p, q1, v, 0, 0, f, J, Jv, out) == 1);
    CHECK(f[4] == 0 && f[0] == 0 && f[1] == 0);
    CHECK_CLOSE(f[5], -500, 1e-12);
}

/* Full contact with a tilt, z = s·1e-7, θ = 1e-6 rad (δ ≥ 1e-7 − 0.045e-6 > 0):
     p = k_a (δ0 + s r (θx sin ψ − θy cos ψ)),  δ0 = 1e-7, k_a = K / A
   θx:  M_x = −s ∫ r sin ψ p dA = −s · k_a s θx ∫∫ r sin²ψ · r · r dr dψ
            = −k_a θx π (R2⁴ − R1⁴)/4 = −K θx (R2⁴ − R1⁴) / (4 (R2² − R1²))
            = −5000 · 3.71e-6 / 5.6e-3 = −5000 · 6.625e-4 = −3.3125 N·m (either side:
            the face's tilt stiffness is restoring whichever side the stator is)
        F_x = μσ ∫ p sin ψ dA = μσ k_a s θx ∫∫ r sin²ψ r dr dψ = s μσ k_a θx π (R2³ − R1³)/3
            = s μ K θx (R2³ − R1³) / (3 (R2² − R1²)) = s · 0.3 · 5000 · 0.0179761904762
            = s · 26.9642857143 N,   F_y = 0 (∫ sin ψ cos ψ = 0), M_y = 0
   θy:  M_y = s ∫ r cos ψ p dA = s · (−k_a s θy) ∫∫ r³ cos²ψ dr dψ = −3.3125 N·m
        F_y = −μσ ∫ p cos ψ dA = −μσ (−k_a s θy) π (R2³ − R1³)/3 = s · 26.9642857143 N
   F_z = −s 500 N and T_z = −5.39285714286 N·m unchanged (∫ sin ψ = ∫ cos ψ = 0).
   (The brief's M = −s k_a θ π (R2⁴ − R1⁴)/4 and F_x without s agree for s = +1 only:
   M_x = −∂U/∂θx, U = ½ k_a ∫ δ², has s² = 1.) */
static void tilt(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], v[6] = {0};
    double M = -3.3125, F = 26.9642857143, Tz = -5.39285714286;
    CHECK_CLOSE(-5e9 * 1e-6 * 3.71e-6 / (4 * 1.4e-3), M, 1e-12);
    CHECK_CLOSE(0.3 * 5e9 * 1e-6 * RM / 2, F, 1e-11);
    for (int side = 0; side < 2; side++)
        for (int axis = 0; axis < 2; axis++) {
            double s = side ? -1 : 1;
            params(p, s, 0, 0, 0);
            double q[6] = {0, 0, axis ? 0 : 1e-6, axis ? 1e-6 : 0, 0, s * 1e-7};
            CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 1);
            CHECK_CLOSE(out[3], 1, 1e-14);
            CHECK_CLOSE(f[5], -s * 500, 1e-10);
            CHECK_CLOSE(f[4], Tz, 1e-10);
            CHECK_CLOSE(f[2 + axis], M, 1e-10);
            CHECK_NEAR(f[3 - axis], 0, 1e-9 * 500);
            CHECK_CLOSE(f[axis], s * F, 1e-10);
            CHECK_NEAR(f[1 - axis], 0, 1e-9 * 500);
        }
}

/* Partial contact: z = 2e-7, θx = 1.2e-5, θy = −0.5e-5 (tilt 1.3e-5 rad, which
   lifts 3.25e-7 to 5.85e-7 m across the face, more than z): only a crescent
   touches.  Against the 2000 × 2000 midpoint rule of fine_force (converged: it
   agrees with 4000 × 4000 to 2e-8).  Measured, kernel against it: F_z 7.3e-5,
   T_z 7.3e-5, F_x 4.3e-5, F_y 5.9e-4, M_x 6.8e-5, M_y 7.2e-4 (contact fraction
   0.648); the light touch below: F_z 2.9e-4, T_z 3.4e-4, largest M_y 1.6e-3
   (fraction 0.413).  The 36-angle rule is not exact across the kink δ = 0;
   checked to 5e-3 (the brief's ~1e-2 with margin). */
static double partial(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], v[6] = {0};
    params(p, 1, 0, 0, 0);
    double q[6] = {0, 0, 1.2e-5, -0.5e-5, 0, 2e-7};
    CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 1);
    CHECK(out[3] > 0.2 && out[3] < 0.8);
    CHECK(f[5] < 0); /* pushed back toward −z */
    double worst = fine_error(p, q, v, 300, 0);
    CHECK(worst < 5e-3);
    /* the other side, mirrored: the same magnitudes */
    params(p, -1, 0, 0, 0);
    double qm[6] = {0, 0, -1.2e-5, 0.5e-5, 0, -2e-7}, fm[6];
    CHECK(axial_at(p, qm, v, 300, 0, fm, J, Jv, out) == 1);
    CHECK_CLOSE(fm[5], -f[5], 1e-12);
    CHECK_CLOSE(fm[4], f[4], 1e-12);
    CHECK_CLOSE(fm[2], -f[2], 1e-12); /* M_x = −s ∫ r sin ψ p: the same p, s flips */
    CHECK_CLOSE(fm[0], f[0], 1e-12);
    worst = fmax(worst, fine_error(p, qm, v, 300, 0));
    CHECK(worst < 5e-3);
    /* a lighter touch: z = −1e-7, so only the edge of the face rubs */
    params(p, 1, 0, 0, 0);
    double q2[6] = {0, 0, 1.0e-5, 0.3e-5, 0, -1e-7};
    CHECK(axial_at(p, q2, v, 300, 0, f, J, Jv, out) == 1);
    CHECK(out[3] > 0 && out[3] < 0.5 && f[5] < 0);
    worst = fmax(worst, fine_error(p, q2, v, 300, 0));
    CHECK(worst < 5e-3);
    return worst;
}

/* The paper's profile: (0.06 s, 0) and (0.2 s, −0.11 um):
   g(0) = 0, g(0.06) = 0, g(0.13) = 0 + (−0.11e-6)(0.13 − 0.06)/(0.2 − 0.06) = −0.055e-6,
   g(0.2) = −0.11e-6, g(0.5) = −0.11e-6.  At 0.2 s with z = 0:
   F_z = −K (0 − (−0.11e-6)) = −5e9 · 0.11e-6 = −550 N. */
static void gap_profile(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], q[6] = {0}, v[6] = {0};
    params(p, 1, 0, 0, 0);
    p[AXR_NPTS] = 2, p[AXR_T0] = 0.06, p[AXR_G0] = 0, p[AXR_T1] = 0.2, p[AXR_G1] = -0.11e-6;
    CHECK(axial_rub_gap(p, 0) == 0);
    CHECK(axial_rub_gap(p, 0.06) == 0);
    CHECK_CLOSE(axial_rub_gap(p, 0.13), -0.055e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, 0.2), -0.11e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, 0.5), -0.11e-6, 1e-12);
    CHECK(axial_at(p, q, v, 300, 0.03, f, J, Jv, out) == 0); /* g = 0: just touching */
    CHECK(axial_at(p, q, v, 300, 0.2, f, J, Jv, out) == 1);
    CHECK_CLOSE(f[5], -550, 1e-12);
    CHECK_CLOSE(out[2], 0.11e-6, 1e-12);
    /* four points: (0, 1), (1, 3), (2, 3), (4, −1) (units of um):
       g(0.5) = 2, g(1.5) = 3, g(3) = 1, g(−1) = 1, g(9) = −1 */
    p[AXR_NPTS] = 4;
    double pts[8] = {0, 1e-6, 1, 3e-6, 2, 3e-6, 4, -1e-6};
    memcpy(p + AXR_T0, pts, sizeof pts);
    CHECK_CLOSE(axial_rub_gap(p, 0.5), 2e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, 1.5), 3e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, 3), 1e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, -1), 1e-6, 1e-12);
    CHECK_CLOSE(axial_rub_gap(p, 9), -1e-6, 1e-12);
    /* one point: a constant clearance */
    p[AXR_NPTS] = 1;
    CHECK(axial_rub_gap(p, -5) == 1e-6 && axial_rub_gap(p, 5) == 1e-6);
}

/* Damping C = 2e4 N·s/m, approaching at ż = s·1 mm/s (δ̇ = 1e-3):
   F_z = −s (K δ + C δ̇) = −s (500 + 20) = −s 520 N, T_z = −0.3 · 520 · r_m.
   Separating at 0.1 m/s: 500 − 2000 < 0 everywhere: no pull, f = 0 (the face
   still overlaps, so the kernel reports contact, with a zero tangent).
   A tilt rate θ̇x = 2 rad/s on a level face (z = 1e-7): p = k_a δ0 + c_a s r θ̇x sin ψ
   goes negative where sin ψ < −K δ0 / (2 C r) = −0.0125 / r (−0.28 at R2, −0.5 at R1):
   there the pressure is clipped, so |F_z| > K δ0 = 500 N (unclipped it is 500 N
   exactly); checked against the fine midpoint rule (measured 1.7e-4 in F_z,
   1.6e-4 in T_z, 1.0e-4 in F_x and M_x). */
static double damping(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT];
    for (int side = 0; side < 2; side++) {
        double s = side ? -1 : 1;
        params(p, s, 2e4, 0, 0);
        double q[6] = {0, 0, 0, 0, 0, s * 1e-7}, v[6] = {0, 0, 0, 0, 0, s * 1e-3};
        CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 1);
        CHECK_CLOSE(f[5], -s * 520, 1e-12);
        CHECK_CLOSE(f[4], -0.3 * 520 * RM, 1e-12);
        CHECK_CLOSE(Jv[6 * 5 + 5], -2e4, 1e-12); /* ∂F_z/∂ż = −s · s C */
        double away[6] = {0, 0, 0, 0, 0, -s * 0.1};
        CHECK(axial_at(p, q, away, 300, 0, f, J, Jv, out) == 1);
        int zero = 1;
        for (int i = 0; i < 6; i++) zero &= f[i] == 0;
        for (int i = 0; i < 36; i++) zero &= J[i] == 0 && Jv[i] == 0;
        CHECK(zero);
    }
    params(p, 1, 2e4, 0, 0);
    double q[6] = {0, 0, 0, 0, 0, 1e-7}, v[6] = {0, 0, 2, 0, 0, 0};
    CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 1);
    CHECK(f[5] < -500 * (1 + 1e-3));
    CHECK_CLOSE(out[3], 1, 1e-14);
    double worst = fine_error(p, q, v, 300, 0);
    CHECK(worst < 5e-3);
    return worst;
}

/* Central differences, step 1e-9 of each coordinate's scale: the length and
   tilt over which the contact force changes (1 um, 10 urad), the rates at which
   the damping matches the spring (0.1 m/s, 10 rad/s: C ż ~ K δ), and v_f / r_m
   for θ̇z (σ's width).  Per column, the worst error relative to the column's
   largest entry. */
static double jacobian_error(const double *p, const double *q, const double *v, double omega,
                             double t)
{
    static const double scale[12] = {1e-6, 1e-6, 1e-5, 1e-5, 1e-5, 1e-6, 0.1, 0.1, 10, 10, 0, 0.1};
    double f[6], J[36], Jv[36], out[AXR_NOUT], worst = 0;
    axial_at(p, q, v, omega, t, f, J, Jv, out);
    for (int j = 0; j < 12; j++) {
        double x[12], fp[6], fm[6], t1[36], t2[36], o[AXR_NOUT];
        double h = 1e-9 * (j == 10 ? fmax(p[AXR_VF], 1e-3) / RM : scale[j]);
        memcpy(x, q, 6 * sizeof *x), memcpy(x + 6, v, 6 * sizeof *x);
        x[j] += h;
        axial_at(p, x, x + 6, omega, t, fp, t1, t2, o);
        x[j] -= 2 * h;
        axial_at(p, x, x + 6, omega, t, fm, t1, t2, o);
        double col = 0, err = 0;
        for (int i = 0; i < 6; i++) {
            double an = j < 6 ? J[6 * i + j] : Jv[6 * i + j - 6];
            col = fmax(col, fabs(an));
            err = fmax(err, fabs((fp[i] - fm[i]) / (2 * h) - an));
        }
        worst = fmax(worst, col > 0 ? err / col : err); /* x, y, θz: exactly 0 */
    }
    return worst;
}

static void jacobians(void)
{
    double p[AXR_NPARAM];
    struct {
        double s, C, vf, omega, t, q[6], v[6];
    } cases[] = {
        /* full contact with tilt, plain sign */
        {1, 0, 0, 300, 0, {1e-5, 0, 1e-6, -0.7e-6, 0, 1.2e-7}, {0.01, 0, 0.003, 0.002, 0, 1e-3}},
        /* full contact, damping, v_f > 0 with Ω r_m / v_f = 0.36: σ unsaturated */
        {-1,
         2e4,
         0.01,
         0.1,
         0,
         {0, 0, 0.4e-6, 0.9e-6, 0, -1.5e-7},
         {0, 0, 0.01, -0.02, 0.05, -2e-4}},
        /* partial contact, damping, unsaturated σ */
        {1, 2e4, 0.01, -0.08, 0, {0, 0, 1.2e-5, -0.5e-5, 0, 2e-7}, {0, 0, 0.02, 0.01, 0.03, 1e-4}},
        /* partial contact, other side, on the paper's ramp (g(0.13) = −0.055 um) */
        {-1, 0, 0.01, 0.05, 0.13, {0, 0, -0.8e-5, 0.6e-5, 0, 1e-7}, {0, 0, 0, 0, -0.02, 0}},
        /* full overlap, damping clipped on part of the face */
        {1, 2e4, 0.01, 0.1, 0, {0, 0, 0, 0, 0, 1e-7}, {0, 0, 2, 0.5, 0, 0}},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        params(p, cases[k].s, cases[k].C, cases[k].vf, 0);
        p[AXR_NPTS] = 2, p[AXR_T0] = 0.06, p[AXR_G0] = 0, p[AXR_T1] = 0.2, p[AXR_G1] = -0.11e-6;
        double f[6], J[36], Jv[36], out[AXR_NOUT];
        CHECK(axial_at(p, cases[k].q, cases[k].v, cases[k].omega, cases[k].t, f, J, Jv, out) == 1);
        double worst = jacobian_error(p, cases[k].q, cases[k].v, cases[k].omega, cases[k].t);
        if (worst >= 1e-5) printf("case %zu: Jacobian off by %.3g\n", k, worst);
        CHECK(worst < 1e-5);
        if (cases[k].vf > 0) CHECK(Jv[6 * 4 + 4] != 0); /* ∂T_z/∂θ̇z through σ */
    }
}

int main(void)
{
    double Fz = 0, Tz = 0;
    no_contact();
    full_contact(&Fz, &Tz);
    tilt();
    double ep = partial(), ed = damping();
    gap_profile();
    jacobians();
    printf("full contact: F_z %.6g N (hand -500), T_z %.6g N m (hand %.6g); partial contact "
           "vs 2000x2000 midpoint: %.2g, clipped damping: %.2g\n",
           Fz, Tz, -0.3 * 500 * RM, ep, ed);
    return test_report("unit_axial_rub");
}
