/*
 * maneuver.h — the loads, damping and stiffness a maneuvering frame puts on
 * every body of a rotor (docs/physics.md §9j, "Maneuvering flight").
 *
 * The engine frame B (the casing, every bearing's ground and pedestal) has
 * angular velocity ω_b(t) and angular acceleration ω̇_b(t); its point C (a
 * turn's centre, the aircraft's centre of gravity) has acceleration a_b(t);
 * the engine's origin sits at X from C.  All in engine axes.  A body of mass
 * m, diametral and polar inertia Id, Ip, whose node sits at r = X + z ẑ, with
 * lateral displacement u and tilts θx, θy (θy = ∂x/∂z, θx = −∂y/∂z), spinning
 * at Ω relative to B, obeys (Lin & Meng 2006; Dakel, Baguet & Dufour 2014)
 *
 *   m (ü + 2 ω_b×u̇ + ω̇_b×u + ω_b×(ω_b×u)) = F − m (a_b + ω̇_b×r + ω_b×(ω_b×r))
 *
 * on x, y, and, from Euler's equations in B linearised in θ (not in ω_b, Ω),
 *
 *   Id θ̈x + [Ip Ω + (Ip − 2Id) ωz] θ̇y + [ωz Λ − (Ip−Id) ωy²] θx
 *         + [Λ̇ + (Ip−Id) ωx ωy] θy = Mx − Id ω̇x − Ip Ω ωy − (Ip−Id) ωy ωz
 *   Id θ̈y − [Ip Ω + (Ip − 2Id) ωz] θ̇x + [ωz Λ − (Ip−Id) ωx²] θy
 *         − [Λ̇ − (Ip−Id) ωx ωy] θx = My − Id ω̇y + Ip Ω ωx + (Ip−Id) ωx ωz
 *
 * and, with torsion DOFs (twist φ = θz, the spin relative to B being Ω + φ̇),
 *
 *   Ip φ̈ + Ip (ωx θ̇y − ωy θ̇x) + (Ip−Id)(ω̇x θy − ω̇y θx) − Λ (ωx θx + ωy θy)
 *         = Mz − Ip ω̇z            (and + Ip ωy φ̇, − Ip ωx φ̇ on the tilts)
 *
 * with Λ = Ip Ω + (Ip − Id) ωz; the Ip Ω θ̇ terms are the rotor's own
 * gyroscopic matrix (disk.h), Ip Ω̇ θ belongs to the speed law and is not a
 * maneuver term, and Ip Ω ω_b is the maneuver gyroscopic moment.  A maneuver
 * is a constant shape (a_0, ω_0) scaled in time by its profile s(t):
 * a_b = s a_0, ω_b = s ω_0, ω̇_b = ṡ ω_0.  Every term is then one of
 *
 *   damping  s D                      loads  s f_a + ṡ f_α + s² f_c + s Ω f_g
 *   stiffness ṡ K1 + s² K2 + s Ω K3
 *
 * and this file gives the blocks D, K1, K2, K3 and the loads on the body's
 * coordinates (x, y, θx, θy, θz, z), per unit of their coefficient (MAN_NC).
 * The translational equation is the full 3-vector one: with axial DOFs
 * (`dofs all`) its z row and the x–z, y–z couplings of 2m[ω_b×],
 * m[ω̇_b×] and m[ω_b×]² act on them (models without axial DOFs drop the
 * z row and column, the thrust bearing's reaction).  Shaft elements
 * integrate the same blocks over their length (ρA, ρI, ρJ per metre).
 */
#ifndef WHIRL_KERNEL_MANEUVER_H
#define WHIRL_KERNEL_MANEUVER_H

#include <math.h>

/* The coefficients of the maneuver's matrices, in this order: D's (s), then
   K's (ṡ, s², and s Ω_r for each rotor r). */
enum { MAN_K_RATE, MAN_K_SQUARE, MAN_K_SPIN };
enum { MAN_NC = 6 }; /* a body's coordinates: x, y, θx, θy, θz, z (ir.h's order) */

/* The profile's scale s(t), its rate ṡ and its integral ∫₀ᵗ s from points
   (t_i, s_i), increasing t: piecewise linear, constant outside.  At a point,
   side ≥ 0 gives the rate after it, side < 0 the rate before (the kinks are
   steps of ṡ, hence of every ω̇_b term).  No points: s = 1. */
static inline void maneuver_profile(int n, const double *pt, const double *ps, double t, int side,
                                    double *s, double *sdot, double *integral)
{
    if (n <= 0) {
        *s = 1.0, *sdot = 0.0, *integral = t;
        return;
    }
    double acc = 0.0, lo = t < 0 ? t : 0.0, hi = t < 0 ? 0.0 : t; /* ∫ over [lo, hi] */
    *s = ps[n - 1], *sdot = 0.0;
    if (t < pt[0] || (t == pt[0] && side < 0)) *s = ps[0];
    for (int i = 0; i + 1 < n; i++) {
        double a = pt[i], b = pt[i + 1], slope = (ps[i + 1] - ps[i]) / (b - a);
        int inside = (t > a && t < b) || (t == a && side >= 0) || (t == b && side < 0);
        if (inside) *s = ps[i] + slope * (t - a), *sdot = slope;
        double x0 = fmax(a, lo), x1 = fmin(b, hi); /* ∫ of the segment over [x0, x1] */
        if (x1 > x0) acc += (x1 - x0) * (ps[i] + slope * (0.5 * (x0 + x1) - a));
    }
    if (lo < pt[0]) acc += (fmin(pt[0], hi) - lo) * ps[0];
    if (hi > pt[n - 1]) acc += (hi - fmax(pt[n - 1], lo)) * ps[n - 1];
    *integral = t < 0 ? -acc : acc;
}

/* The first point of the profile after t, or 1e300. */
static inline double maneuver_break_after(int n, const double *pt, double t)
{
    for (int i = 0; i < n; i++)
        if (pt[i] > t) return pt[i];
    return 1e300;
}

/* Gravity in engine axes after the frame turned by φ about the unit axis e
   (Rodrigues: a vector fixed in the inertial frame turns by −φ in B). */
static inline void maneuver_attitude(const double g0[3], const double e[3], double phi, double g[3])
{
    double c = cos(phi), s = -sin(phi), d = e[0] * g0[0] + e[1] * g0[1] + e[2] * g0[2];
    double x[3] = {e[1] * g0[2] - e[2] * g0[1], e[2] * g0[0] - e[0] * g0[2],
                   e[0] * g0[1] - e[1] * g0[0]};
    for (int i = 0; i < 3; i++) g[i] = g0[i] * c + x[i] * s + e[i] * d * (1.0 - c);
}

/* The coefficients of the matrices at s, ṡ and the speeds w the gyroscopic
   matrices see: cd (one, of D), ck (nk: ṡ, s², then s w_r). */
static inline void maneuver_coefs(int nk, double s, double sdot, const double *w, double *cd,
                                  double *ck)
{
    cd[0] = s;
    ck[MAN_K_RATE] = sdot;
    ck[MAN_K_SQUARE] = s * s;
    for (int r = 0; r + MAN_K_SPIN < nk; r++) ck[MAN_K_SPIN + r] = s * w[r];
}

/* f += the loads of (9j.4) at s, ṡ, ∫s and speeds w: fa, fd, fc (n each),
   fg (nrot × n), and the attitude's turn of gravity g0 about the unit axis
   by wnorm ∫s on the unit-gravity loads gx, gy, gz (NULL: none; gz NULL
   without axial DOFs). */
static inline void maneuver_add_loads(int n, int nrot, const double *fa, const double *fd,
                                      const double *fc, const double *fg, const double *gx,
                                      const double *gy, const double *gz, const double g0[3],
                                      const double axis[3], double wnorm, double s, double sdot,
                                      double integral, const double *w, double *f)
{
    double s2 = s * s;
    for (int i = 0; i < n; i++) f[i] += s * fa[i] + sdot * fd[i] + s2 * fc[i];
    for (int r = 0; r < nrot; r++) {
        double c = s * w[r];
        if (c == 0.0) continue;
        const double *g = fg + (size_t)r * n;
        for (int i = 0; i < n; i++) f[i] += c * g[i];
    }
    if (!gx || wnorm == 0.0 || (g0[0] == 0 && g0[1] == 0 && g0[2] == 0)) return;
    double g[3]; /* the attitude turned gravity: the change from g_B(0) */
    maneuver_attitude(g0, axis, wnorm * integral, g);
    double dx = g[0] - g0[0], dy = g[1] - g0[1], dz = g[2] - g0[2];
    for (int i = 0; i < n; i++) f[i] += dx * gx[i] + dy * gy[i];
    if (gz && dz != 0.0)
        for (int i = 0; i < n; i++) f[i] += dz * gz[i];
}

/* The translational blocks m (2[ω×], [ω×], [ω×]²) over (x, y, z): the
   Coriolis, Euler and centripetal terms of (9j.2) on the body's
   coordinates i[3] (x, y, z) of an n-wide block. */
static inline void maneuver_translation_blocks(double m, const double w[3], const int i[3], int n,
                                               double *D, double *K1, double *K2)
{
    double W[3][3] = {{0, -w[2], w[1]}, {w[2], 0, -w[0]}, {-w[1], w[0], 0}}; /* [ω×] */
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            int at = i[a] * n + i[b], p = (a + 1) % 3, q = (a + 2) % 3;
            D[at] += 2.0 * m * W[a][b];
            K1[at] += m * W[a][b];
            /* ωωᵀ − |ω|² I: centrifugal softening on the diagonal */
            K2[at] += a == b ? -m * (w[p] * w[p] + w[q] * w[q]) : m * w[a] * w[b];
        }
}

/* The blocks of one body, row-major 6×6 over (x, y, θx, θy, θz, z), added
   to D, K1, K2, K3 (per s, ṡ, s², s Ω), for the maneuver's ω_0 = w. */
static inline void maneuver_body_blocks(double m, double Id, double Ip, const double w[3],
                                        double D[36], double K1[36], double K2[36], double K3[36])
{
    double wx = w[0], wy = w[1], wz = w[2], e = Ip - Id;
    enum { X, Y, TX, TY, TZ, Z, N = MAN_NC };
    static const int xyz[3] = {X, Y, Z};
    maneuver_translation_blocks(m, w, xyz, N, D, K1, K2); /* Coriolis, m ω̇×u, m ω×(ω×u) */
    D[TX * N + TY] += (Ip - 2.0 * Id) * wz;
    D[TY * N + TX] += -(Ip - 2.0 * Id) * wz;
    D[TX * N + TZ] += Ip * wy; /* the twist rate's spin momentum turned by ω_b */
    D[TY * N + TZ] += -Ip * wx;
    D[TZ * N + TX] += -Ip * wy;
    D[TZ * N + TY] += Ip * wx;
    K1[TX * N + TY] += e * wz;
    K1[TY * N + TX] += -e * wz;
    K1[TZ * N + TX] += -e * wy;
    K1[TZ * N + TY] += e * wx;
    K2[TX * N + TX] += e * (wz * wz - wy * wy);
    K2[TX * N + TY] += e * wx * wy;
    K2[TY * N + TX] += e * wx * wy;
    K2[TY * N + TY] += e * (wz * wz - wx * wx);
    K2[TZ * N + TX] += -e * wz * wx;
    K2[TZ * N + TY] += -e * wz * wy;
    K3[TX * N + TX] += Ip * wz; /* ωz Ip Ω */
    K3[TY * N + TY] += Ip * wz;
    K3[TZ * N + TX] += -Ip * wx;
    K3[TZ * N + TY] += -Ip * wy;
}

/* The loads on one body at r (from C), over (x, y, θx, θy, θz, z), added to
   fa, fd, fc, fg (per s, ṡ, s², s Ω), for the maneuver's a_0 = a and
   ω_0 = w; Jz is the inertia of its twist (Ip; a shaft's ρJ even where its
   lateral rotary inertia is left out). */
static inline void maneuver_body_loads(double m, double Id, double Ip, double Jz, const double a[3],
                                       const double w[3], const double r[3], double fa[6],
                                       double fd[6], double fc[6], double fg[6])
{
    double wr[3] = {w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2],
                    w[0] * r[1] - w[1] * r[0]};
    double wwr[3] = {w[1] * wr[2] - w[2] * wr[1], w[2] * wr[0] - w[0] * wr[2],
                     w[0] * wr[1] - w[1] * wr[0]};
    double e = Ip - Id;
    static const int at[3] = {0, 1, 5}; /* x, y, z */
    for (int i = 0; i < 3; i++) {
        fa[at[i]] += -m * a[i];
        fd[at[i]] += -m * wr[i];
        fc[at[i]] += -m * wwr[i];
    }
    fd[2] += -Id * w[0];
    fd[3] += -Id * w[1];
    fd[4] += -Jz * w[2]; /* Ip ω̇z on the twist */
    fc[2] += -e * w[1] * w[2];
    fc[3] += e * w[0] * w[2];
    fg[2] += -Ip * w[1];
    fg[3] += Ip * w[0];
}

#endif
