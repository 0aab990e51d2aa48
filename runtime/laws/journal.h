/*
 * journal.h — a plain journal bearing: the short-bearing (Ocvirk) oil film
 * around a journal that spins with its rotor, cavitated (π film, Gümbel's
 * condition) or full (2π), as a nonlinear force in time (docs/physics.md
 * §9i; Childs, *Turbomachinery Rotordynamics*, 1993, §3.3; San Andrés,
 * *Modern Lubrication Theory*, notes 4, the short-length bearing).
 *
 * With d = q − (cx, cy) the journal's offset in the bearing, n(θ) = (cos θ,
 * sin θ) and h(θ) = c − d·n, Reynolds' equation without the
 * circumferential pressure flow (L/D small),
 *
 *     ∂/∂z (h³ ∂p/∂z) = 6 μ Ω ∂h/∂θ + 12 μ ∂h/∂t,   p(±L/2) = 0,
 *
 * integrates along the axis to P(θ) = ∫ p dz = μ L³ (u·n) / h³ with the
 * squeeze velocity u = v − (Ω/2) ẑ × d: the film of a spinning journal is
 * the squeeze film of runtime/laws/sfd.h seen by a journal moving at u.
 * The film force on the journal is f = −(D/2) ∫ P n dθ = −μ (D/2) L³ M u,
 * M = ∫ n nᵀ / h³ dθ over u·n ≥ 0 (π film) or the whole circle (full),
 * and its Jacobians ∂f/∂v = −μ (D/2) L³ M and ∂f/∂d = −μ (D/2) L³ (A + M ∂u/∂d),
 * A = ∫ (u·n) n 3 nᵀ / h⁴ dθ, ∂u/∂d = (Ω/2) [[0, 1], [−1, 0]].
 *
 * At rest in its bearing under a load W the journal sits at ε = |d|/c with
 * W = μ Ω (D/2) L³ ε √(16 ε² + π² (1 − ε²)) / (4 c² (1 − ε²)²) and the
 * attitude tan φ = π √(1 − ε²) / (4 ε) (π film): the classical short-bearing
 * solution, against which tests/validation/test_journal.c checks a rotor
 * settling in its bearings.  The film model ends at ε = 0.99 (metal
 * contact is not modelled): beyond it the kernel gives the film at 0.99
 * and returns LAW_BEYOND, and a time integration that ends a step there
 * stops (JOURNAL_BEYOND says why).  The film's friction torque is left out.
 *
 * Linearised about that equilibrium (journal_linear, below), the film is a
 * speed-dependent linear bearing for the frequency-domain analyses.
 *
 * Parameters: JOURNAL_PARAMS below (SI).  Outputs: {f_x, f_y, f_r (along
 * d), f_t (across it, counter-clockwise), ε}.  Returns 1 (the film always
 * acts), or LAW_BEYOND past ε = 0.99.
 */
#ifndef WHIRL_KERNEL_JOURNAL_H
#define WHIRL_KERNEL_JOURNAL_H

#include "runtime/laws/law.h"
#include "runtime/laws/sfd.h"

#define JOURNAL_PARAMS(X)                                                                          \
    X(JOURNAL_CLEARANCE, .name = "clearance", .unit = "m", .json = "clearance_m",                  \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(JOURNAL_DIAMETER, .name = "diameter", .unit = "m", .json = "diameter_m",                     \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(JOURNAL_LENGTH, .name = "length", .unit = "m", .json = "length_m",                           \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(JOURNAL_VISCOSITY, .name = "viscosity", .unit = "Pa*s", .json = "viscosity_Pa_s",            \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(JOURNAL_CENTRE_X, .name = "offset", .unit = "m", .json = "bearing_x_m",                      \
      .flags = LAW_FIELD | LAW_PAIR)                                                               \
    X(JOURNAL_CENTRE_Y, .name = "offset", .unit = "m", .json = "bearing_y_m")                      \
    X(JOURNAL_FILM, .name = "film", .json = "film", .flags = LAW_FIELD | LAW_CHOICE,               \
      .words = "pi full", .hint = "pi (cavitated) or full")                                        \
    X(JOURNAL_LOAD_X, .name = "load", .unit = "N", .json = "load_x_N",                             \
      .flags = LAW_FIELD | LAW_PAIR, .when = LAW_IF(JOURNAL_FILM, EQ, SFD_PI))                     \
    X(JOURNAL_LOAD_Y, .name = "load", .unit = "N", .json = "load_y_N",                             \
      .when = LAW_IF(JOURNAL_FILM, EQ, SFD_PI))                                                    \
    X(JOURNAL_MODEL, .name = "model", .json = "model", .flags = LAW_FIELD | LAW_CHOICE,            \
      .words = "short finite",                                                                     \
      .hint = "short (Ocvirk) or finite (a Reynolds solve on a grid, for the linearised film)")
enum { JOURNAL_PARAMS(LAW_ENUM) JOURNAL_NPARAM };
/* JOURNAL_MODEL: the film the linearised coefficients come from
   (runtime/journal_finite.h for the finite one); in time the film is short. */
enum { JOURNAL_SHORT, JOURNAL_FINITE };

/* The outputs a probe records, in out[]'s order. */
#define JOURNAL_OUTPUTS      "fx", "fy", "fr", "ft", "eccentricity"
#define JOURNAL_OUTPUT_UNITS "N", "N", "N", "N", "-"
enum { JOURNAL_NOUT = 5 };
/* An orbit that grows to the clearance: what it usually is. */
#define JOURNAL_DIVERGES                                                                           \
    "oil whip: a plain journal bearing's film destabilises the rotor's forward whirl at about "    \
    "half the running speed once that speed exceeds about twice the first critical speed; lower "  \
    "the speed, or stiffen or damp the support; a smaller step will not help"

#define JOURNAL_BEYOND                                                                             \
    "the journal touches its bearing (eccentricity 0.99), where the film model ends: the film "    \
    "does not carry this load at this speed (raise the speed, the viscosity or the length, or "    \
    "lower the clearance), or add a rub there for the metal contact; if the orbit grew to the "    \
    "clearance over many revolutions, it is " JOURNAL_DIVERGES

static inline int journal_force(const double *p, const law_motion *mo, double *f, double *dfdq,
                                double *dfdv, double *dfda, double *out)
{
    (void)dfda;
    const double *q = mo->q, *v = mo->v, W = 0.5 * mo->omega;
    const double c = p[JOURNAL_CLEARANCE], L = p[JOURNAL_LENGTH];
    const double K = p[JOURNAL_VISCOSITY] * 0.5 * p[JOURNAL_DIAMETER] * L * L * L;
    double d[2], r, M[4], A[4];
    double hold = sfd_offset(q, p[JOURNAL_CENTRE_X], p[JOURNAL_CENTRE_Y], c, d, &r);
    double u[2] = {v[0] + W * d[1], v[1] - W * d[0]}; /* v − (Ω/2) ẑ × d */
    sfd_film(c, d, r, u, p[JOURNAL_FILM] == SFD_FULL, M, A);
    for (int i = 0; i < 2; i++) {
        f[i] = -K * (M[2 * i] * u[0] + M[2 * i + 1] * u[1]);
        /* (M ∂u/∂d)_ij: ∂u_x/∂d_y = W, ∂u_y/∂d_x = −W */
        double Mu[2] = {-W * M[2 * i + 1], W * M[2 * i]};
        for (int j = 0; j < 2; j++) {
            dfdv[2 * i + j] = -K * M[2 * i + j];
            dfdq[2 * i + j] = -K * (A[2 * i + j] + Mu[j]) * hold;
        }
    }
    sfd_outputs(f, d, r, hold, c, out);
    return hold < 1 ? LAW_BEYOND : 1;
}

/* --- the linearised film (modes, Campbell, unbalance) ----------------------

   Under a static load W = |(load_x, load_y)| (the force the rotor puts on
   the film) the journal settles where the π film carries it (above):
       W = μ |Ω| (D/2) L³ S(ε) / (4 c²),   S(ε) = ε √(16 ε² + π² (1 − ε²)) / (1 − ε²)²,
   at the attitude φ, tan φ = π √(1 − ε²) / (4 ε), from the load's direction
   toward the spin.  Small motion about it sees k = −∂f/∂d, c = −∂f/∂ḋ, the
   short bearing's closed forms (Childs, *Turbomachinery Rotordynamics*,
   1993, §3, the short bearing; tabulated the same way in Friswell et al.,
   *Dynamics of Rotating Machines*, 2010, §5.5, and checked here against
   the Jacobian of journal_force at the equilibrium, tests/unit/
   test_journal.c), in a frame with the load along −y and the
   spin about +z (x, y = the book's u, v):
       h0 = 1/(π² (1 − ε²) + 16 ε²)^{3/2},  s = √(1 − ε²),
       a_xx = 4 h0 (π² (2 − ε²) + 16 ε²),
       a_xy = h0 π (π² s⁴ − 16 ε⁴) / (ε s),
       a_yx = −h0 π (π² s² (1 + 2ε²) + 32 ε² (1 + ε²)) / (ε s),
       a_yy = 4 h0 (π² (1 + 2ε²) + 32 ε² (1 + ε²) / s²),
       b_xx = 2 h0 π s (π² (1 + 2ε²) − 16 ε²) / ε,
       b_xy = b_yx = −8 h0 (π² (1 + 2ε²) − 16 ε²),
       b_yy = 2 h0 π (π² s⁴ + 48 ε²) / (ε s),
   k = (W/c) a, c = (W/(c|Ω|)) b; written as k = G |Ω| a, c = G b with
   G = μ (D/2) L³ S(ε) / (4 c³), which holds at Ω = 0 too (no stiffness, the
   squeeze film's damping).  A spin about −z mirrors the frame (x → −x), a
   load along another direction rotates it.  The film model ends at ε = 0.99
   (JOURNAL_EPS_MAX): where the load needs more — at low speed — ε is held
   there, as the kernel holds the film. */
#define JOURNAL_EPS_MAX 0.99

static inline double journal_sommerfeld(double e)
{
    const double pi = 3.141592653589793;
    return e * sqrt(16 * e * e + pi * pi * (1 - e * e)) / ((1 - e * e) * (1 - e * e));
}

/* The eccentricity at which the π film carries the load W at speed |Ω|
   (bisection on S, which increases with ε), at most JOURNAL_EPS_MAX. */
static inline double journal_eccentricity(const double *p, double W, double omega)
{
    const double c = p[JOURNAL_CLEARANCE], L = p[JOURNAL_LENGTH];
    double G = p[JOURNAL_VISCOSITY] * fabs(omega) * 0.5 * p[JOURNAL_DIAMETER] * L * L * L;
    if (!(W > 0)) return 0;
    if (!(G > 0) || journal_sommerfeld(JOURNAL_EPS_MAX) * G <= 4 * c * c * W)
        return JOURNAL_EPS_MAX;
    double lo = 0, hi = JOURNAL_EPS_MAX, want = 4 * c * c * W / G;
    for (int i = 0; i < 200 && hi - lo > 1e-16; i++) {
        double mid = 0.5 * (lo + hi);
        if (journal_sommerfeld(mid) < want)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* The attitude angle φ at eccentricity ε, rad. */
static inline double journal_attitude(double e)
{
    const double pi = 3.141592653589793;
    return atan2(pi * sqrt(1 - e * e), 4 * e);
}

/* The journal's static offset d (from the bearing's centre) under its load
   at speed omega; false when it has no load. */
static inline int journal_equilibrium(const double *p, double omega, double d[2])
{
    double lx = p[JOURNAL_LOAD_X], ly = p[JOURNAL_LOAD_Y], W = hypot(lx, ly);
    if (!(W > 0)) return 0;
    double e = journal_eccentricity(p, W, omega), phi = journal_attitude(e);
    double ang = atan2(ly, lx) + (omega < 0 ? -phi : phi);
    d[0] = e * p[JOURNAL_CLEARANCE] * cos(ang);
    d[1] = e * p[JOURNAL_CLEARANCE] * sin(ang);
    return 1;
}

/* The stiffness k and damping c of the journal (xx, xy, yx, yy) from those
   of its canonical frame, kc and cc (the load along −y, the spin about +z):
   mirrored for a spin about −z (x → −x), turned from −y to the load. */
static inline void journal_frame(const double *p, double omega, const double kc[4],
                                 const double cc[4], double k[4], double c[4])
{
    const double pi = 3.141592653589793;
    double m = omega < 0 ? -1 : 1, beta = atan2(p[JOURNAL_LOAD_Y], p[JOURNAL_LOAD_X]) + 0.5 * pi;
    double R[4] = {cos(beta), -sin(beta), sin(beta), cos(beta)};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            double sk = 0, sc = 0;
            for (int r = 0; r < 2; r++)
                for (int q = 0; q < 2; q++) {
                    double mir = (r == 0 ? m : 1) * (q == 0 ? m : 1); /* S a S, S = diag(m, 1) */
                    sk += R[2 * i + r] * mir * kc[2 * r + q] * R[2 * j + q];
                    sc += R[2 * i + r] * mir * cc[2 * r + q] * R[2 * j + q];
                }
            k[2 * i + j] = sk;
            c[2 * i + j] = sc;
        }
}

/* The linearised stiffness k and damping c (xx, xy, yx, yy, row-major; the
   force on the journal is −k δd − c δḋ) about the equilibrium under the
   load at speed omega, and its eccentricity; false when it has no load. */
static inline int journal_linear(const double *p, double omega, double k[4], double c[4],
                                 double *eps)
{
    const double pi = 3.141592653589793;
    double lx = p[JOURNAL_LOAD_X], ly = p[JOURNAL_LOAD_Y], W = hypot(lx, ly);
    if (!(W > 0)) return 0;
    const double e = journal_eccentricity(p, W, omega), cl = p[JOURNAL_CLEARANCE];
    const double L = p[JOURNAL_LENGTH], e2 = e * e, s2 = 1 - e2, s = sqrt(s2), pi2 = pi * pi;
    const double h0 = 1 / pow(pi2 * s2 + 16 * e2, 1.5);
    double a[4] = {4 * h0 * (pi2 * (2 - e2) + 16 * e2),
                   h0 * pi * (pi2 * s2 * s2 - 16 * e2 * e2) / (e * s),
                   -h0 * pi * (pi2 * s2 * (1 + 2 * e2) + 32 * e2 * (1 + e2)) / (e * s),
                   4 * h0 * (pi2 * (1 + 2 * e2) + 32 * e2 * (1 + e2) / s2)};
    double b[4] = {2 * h0 * pi * s * (pi2 * (1 + 2 * e2) - 16 * e2) / e,
                   -8 * h0 * (pi2 * (1 + 2 * e2) - 16 * e2), 0,
                   2 * h0 * pi * (pi2 * s2 * s2 + 48 * e2) / (e * s)};
    b[2] = b[1];
    double G = p[JOURNAL_VISCOSITY] * 0.5 * p[JOURNAL_DIAMETER] * L * L * L *
               journal_sommerfeld(e) / (4 * cl * cl * cl);
    for (int i = 0; i < 4; i++) a[i] *= G * fabs(omega), b[i] *= G;
    journal_frame(p, omega, a, b, k, c);
    *eps = e;
    return 1;
}

#endif
