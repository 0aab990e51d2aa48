/*
 * test_axial_rub.c — the axial (thrust-face) rub kernel
 * (runtime/laws/axial_rub.h) against hand calculations and an
 * independent fine integration over the annulus:
 *
 *   no contact; full contact without tilt, both sides and both spins
 *   (F_z = −s K (s z − g), T_z = −μ σ r_m |F_z|); full contact with a tilt
 *   (the restoring moments and the lateral friction it gives); partial
 *   contact, every contact share from 100 % down to a grazing crescent, with
 *   and without damping, against a 1000 × 1000 midpoint rule fitted to the
 *   overlap (box_force: written here, independent of the kernel);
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

/* f = (F_x, F_y, M_x, M_y, T_z, F_z) and the pressed share of the face straight
   from the model's integrals by an n × n midpoint rule in (r, ψ) over the
   angles [ψ0, ψ1], which must hold all of the contact — independent of the
   kernel's integration.  Along each ray the n cells in r span the overlap
   δ > 0 alone (δ is linear in r: its root is found from two values), so the
   jump of a damped pressure at δ = 0 falls on a cell boundary and the rule
   converges as 1/n². */
static void box_force(const double *p, const double *q, const double *v, double omega, double t,
                      int n, const double box[4], double f[6], double *share)
{
    const double R1 = p[AXR_R1], R2 = p[AXR_R2], s = p[AXR_SIDE], mu = p[AXR_MU];
    const double A = PI * (R2 * R2 - R1 * R1), ka = p[AXR_K] / A, ca = p[AXR_C] / A;
    double g = axial_rub_gap(p, t), Os = omega + v[4], dp = (box[1] - box[0]) / n;
    double sig = p[AXR_VF] > 0 ? tanh(Os * RM / p[AXR_VF]) : (Os > 0) - (Os < 0);
    double Ip = 0, Is = 0, Ic = 0, Ir = 0, Irs = 0, Irc = 0, area = 0;
    for (int j = 0; j < n; j++) {
        double psi = box[0] + (j + 0.5) * dp, sn = sin(psi), cs = cos(psi);
        double dA_ = s * (q[5] + R1 * (q[2] * sn - q[3] * cs)) - g; /* δ at R1 */
        double dB_ = s * (q[5] + R2 * (q[2] * sn - q[3] * cs)) - g; /* δ at R2 */
        double a = R1, b = R2;
        if (!(dA_ > 0) && !(dB_ > 0)) continue;
        if (!(dA_ > 0)) a = R1 + (R2 - R1) * dA_ / (dA_ - dB_);
        if (!(dB_ > 0)) b = R1 + (R2 - R1) * dA_ / (dA_ - dB_);
        double dr = (b - a) / n;
        for (int i = 0; i < n; i++) {
            double r = a + (i + 0.5) * dr, dA = r * dr * dp;
            double d = s * (q[5] + r * (q[2] * sn - q[3] * cs)) - g;
            double dd = s * (v[5] + r * (v[2] * sn - v[3] * cs));
            double pr = d > 0 ? fmax(ka * d + ca * dd, 0) : 0;
            Ip += pr * dA, Is += pr * sn * dA, Ic += pr * cs * dA;
            Ir += pr * r * dA, Irs += pr * r * sn * dA, Irc += pr * r * cs * dA;
            area += pr > 0 ? dA : 0;
        }
    }
    f[0] = mu * sig * Is, f[1] = -mu * sig * Ic, f[2] = -s * Irs, f[3] = s * Irc;
    f[4] = -mu * sig * Ir, f[5] = -s * Ip;
    *share = area / A;
}

/* A box around the overlap δ > 0.  With d0 = s z − g and the tilt written as
   s (θx sin ψ − θy cos ψ) = ρ cos(ψ − ψc) (ρ cos ψc = −s θy, ρ sin ψc = s θx),
   δ = d0 + r ρ cos(ψ − ψc) is positive where cos(ψ − ψc) > −d0 / (r ρ): for
   d0 < 0 only within acos(−d0 / (R2 ρ)) of ψc and for r > −d0 / ρ, for d0 ≥ 0
   everywhere outside acos(−d0 / (R1 ρ)) of ψc + π.  Widened by 1e-3 of its
   size (any box holding the overlap gives the same integrals). */
static void overlap_box(const double *p, const double *q, double t, double box[4])
{
    double s = p[AXR_SIDE], d0 = s * q[5] - axial_rub_gap(p, t), rho = hypot(q[2], q[3]);
    double R1 = p[AXR_R1], R2 = p[AXR_R2], pc = atan2(s * q[2], -s * q[3]);
    double c = !(rho > 0) ? -2 : d0 < 0 ? -d0 / (R2 * rho) : R1 > 0 ? -d0 / (R1 * rho) : -2;
    double half = c <= -1 ? PI : c >= 1 ? 0 : fmin(PI, 1.001 * acos(c) + 1e-9);
    box[0] = pc - half, box[1] = pc + half;
    box[2] = R1, box[3] = R2;
    if (d0 < 0 && rho > 0) {
        double rmin = fmin(R2, -d0 / rho);
        box[2] = fmax(R1, rmin - 1e-3 * (R2 - rmin));
    }
}

/* Largest |kernel − fine| over the components, forces relative to |F_z| and
   moments to |F_z| R2 of the fine rule (n × n over the overlap's box); the
   difference in the pressed share in *dshare. */
static double fine_error(const double *p, const double *q, const double *v, double omega, double t,
                         int n, double *dshare)
{
    double f[6], J[36], Jv[36], out[AXR_NOUT], fine[6], box[4], worst = 0;
    axial_at(p, q, v, omega, t, f, J, Jv, out);
    overlap_box(p, q, t, box);
    box_force(p, q, v, omega, t, n, box, fine, dshare);
    for (int i = 0; i < 6; i++) {
        double scale = fabs(fine[5]) * (i >= 2 && i <= 4 ? p[AXR_R2] : 1);
        worst = fmax(worst, fabs(f[i] - fine[i]) / scale);
    }
    *dshare = fabs(out[3] - *dshare);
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
   touches.  The mirror image on the other side gives the same magnitudes. */
static void partial(void)
{
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], v[6] = {0};
    params(p, 1, 0, 0, 0);
    double q[6] = {0, 0, 1.2e-5, -0.5e-5, 0, 2e-7};
    CHECK(axial_at(p, q, v, 300, 0, f, J, Jv, out) == 1);
    CHECK(out[3] > 0.2 && out[3] < 0.8);
    CHECK(f[5] < 0); /* pushed back toward −z */
    params(p, -1, 0, 0, 0);
    double qm[6] = {0, 0, -1.2e-5, 0.5e-5, 0, -2e-7}, fm[6];
    CHECK(axial_at(p, qm, v, 300, 0, fm, J, Jv, out) == 1);
    CHECK_CLOSE(fm[5], -f[5], 1e-12);
    CHECK_CLOSE(fm[4], f[4], 1e-12);
    CHECK_CLOSE(fm[2], -f[2], 1e-12); /* M_x = −s ∫ r sin ψ p: the same p, s flips */
    CHECK_CLOSE(fm[0], f[0], 1e-12);
}

/* Every contact share, from full contact down to a grazing touch, against the
   n × n midpoint rule over the overlap's box (fine_error): the tilt above, z
   from 6e-7 (full) down to −5.8499e-7 (the edge of the face at R2 enters by
   1e-11 m: a crescent 0.9 mrad wide, far thinner than the 10° between the
   old rule's angles, which gave no force at all there).  Also with damping
   and a tilt rate, whose pressure jumps at the edge δ = 0 and is clipped
   where the face separates, and for a solid face.  The rule's own error at
   n = 1000 is up to 1.1e-7 (undamped) and 1.8e-6 (damped; it falls as 1/n²
   onto the kernel: 3e-9 and 8e-9 at n = 8000), and sets the tolerances.
   (Not z = 0: there the edge δ = 0 runs along rays through the centre, and
   a damped pressure's jump across it falls inside the rule's cells in ψ.) */
static double shares(void)
{
    static const double zs[] = {6e-7,     3e-7,     -1e-7,     -3.5e-7,   -4.5e-7,
                                -5.55e-7, -5.72e-7, -5.835e-7, -5.8499e-7};
    double p[AXR_NPARAM], f[6], J[36], Jv[36], out[AXR_NOUT], worst = 0;
    for (int damped = 0; damped < 3; damped++) /* 2: damped, and a solid face (R1 = 0) */
        for (size_t i = 0; i < sizeof zs / sizeof zs[0]; i++) {
            params(p, 1, damped ? 2e4 : 0, 0.01, 0);
            if (damped == 2) p[AXR_R1] = 0;
            double q[6] = {0, 0, 1.2e-5, -0.5e-5, 0, zs[i]};
            double v[6] = {0, 0, damped ? 0.8 : 0, damped ? 0.3 : 0, 0, damped ? 2e-3 : 0};
            double ds, e = fine_error(p, q, v, 300, 0, 1000, &ds);
            axial_at(p, q, v, 300, 0, f, J, Jv, out);
            printf("  z %-10g share %-12.6g F_z %-12.6g N: off by %.2g, share by %.2g\n", zs[i],
                   out[3], f[5], e, ds);
            CHECK(f[5] < 0);
            CHECK(e < (damped ? 4e-6 : 2e-7));
            CHECK(ds < 1e-5);
            worst = fmax(worst, e);
        }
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
    /* the pressed share: at radius r the angles with sin ψ > −0.0125 / r, an arc of
       π + 2 asin(0.0125 / r), so share = ∫ r (π + 2 asin(0.0125 / r)) dr / (π (R2² − R1²))
       = 0.616519150345 (Simpson's rule, 2000 intervals; 200000 midpoints agree to 5e-15) */
    CHECK_CLOSE(out[3], 0.61651915034498, 1e-11);
    double ds, worst = fine_error(p, q, v, 300, 0, 1000, &ds);
    CHECK(worst < 1e-7);
    CHECK(ds < 1e-5);
    /* a crescent whose damping presses one side and lifts the other: the edges
       δ = 0 and p = 0 cross on the face (the midpoint rule's own error here:
       4.6e-6, 5.6e-7, 1.5e-7, 3.4e-8, 9.8e-9 at n = 1000 … 16000, falling as
       1/n² onto the kernel's value) */
    double qc[6] = {0, 0, 1.2e-5, -0.5e-5, 0, -2e-7}, vc[6] = {0, 0, 1.5, 3.6, 0, 1e-3};
    double e = fine_error(p, qc, vc, 300, 0, 1000, &ds);
    CHECK(e < 1e-5);
    CHECK(ds < 1e-5);
    return fmax(worst, e);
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
        /* a thin crescent (share 1.1e-4) approaching: the pressure jumps at δ = 0 */
        {1, 2e4, 0.01, 0.1, 0, {0, 0, 1.2e-5, -0.5e-5, 0, -5.835e-7}, {0, 0, 0.8, 0.3, 0, 2e-3}},
        /* the edges δ = 0 and p = 0 crossing on the face */
        {1, 2e4, 0.01, 0.1, 0, {0, 0, 1.2e-5, -0.5e-5, 0, -2e-7}, {0, 0, 1.5, 3.6, 0, 1e-3}},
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
        printf("  Jacobian case %zu: share %.4g, off by %.2g\n", k, out[3], worst);
    }
}

int main(void)
{
    double Fz = 0, Tz = 0;
    no_contact();
    full_contact(&Fz, &Tz);
    tilt();
    partial();
    double ep = shares(), ed = damping();
    gap_profile();
    jacobians();
    printf("full contact: F_z %.6g N (hand -500), T_z %.6g N m (hand %.6g); partial contact "
           "vs 1000x1000 midpoint: %.2g, clipped damping: %.2g\n",
           Fz, Tz, -0.3 * 500 * RM, ep, ed);
    return test_report("unit_axial_rub");
}
