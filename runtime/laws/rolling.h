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
 *
 * A local race defect (synchronous-impact paper, eqs. (4)–(9)) of depth
 * δ_e spanning the half-angle h about θ_e — on the inner race θ_e = θ + φ
 * (it turns with the rotor), on the outer θ_e = φ: an element within
 * |θ_j − θ_e| < h loses δ_e of its compression, and while one is there the
 * rotor takes the rectangular impact force A (cos θ_e, sin θ_e) away from
 * the defect, −A (cos θ_e, sin θ_e).  Its passing frequency is N_b (ω − ω_c)
 * inner, N_b ω_c outer (the paper's eq. (8)).  Between two rotors the
 * impact acts on both rings (equal and opposite), or on one alone
 * (`defect_force_on inner|outer;`).
 * Between two rotors (an inter-shaft bearing, rolling_pair_force) the
 * outer ring turns too: ω_c = (ω_i R_i + ω_o R_o)/(R_i + R_o), and the
 * passing frequencies follow |ω_i − ω_o| (the paper's eq. (8)).
 * Parameters: ROLLING_PARAMS below (SI): γ, K (N/mⁿ), n, N_b, R_i, R_o,
 * θ₀, c (viscous damping in parallel, N s/m), the defect's race (0 none,
 * ROLLING_INNER, ROLLING_OUTER), δ_e, h, φ, A and the rings A acts on.
 * Outputs (ROLLING_OUTPUTS): the force on the inner ring, the elements
 * loaded, the cage angle, and that force split into the bearing load
 * (Hertz and damping) and the impact.  Returns 1 if an element is loaded.
 */
#ifndef WHIRL_KERNEL_ROLLING_H
#define WHIRL_KERNEL_ROLLING_H

#include "runtime/laws/angle.h"
#include "runtime/laws/law.h"

#include "runtime/laws/rolling_pitch.h"

#include <math.h>
#include <stdint.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

enum { ROLLING_INNER = 1, ROLLING_OUTER = 2 };

/* The kernels inlined into their callers (nl_eval's per-kind entry, a
   generated solver's element), so that the tests on parameters a caller
   holds as constants fold there (compiler/emit/emit_model.c). */
#if defined(__GNUC__) || defined(__clang__)
#define ROLLING_INLINE __attribute__((always_inline))
#else
#define ROLLING_INLINE
#endif

/* The contact stiffness (from `contact F at P;`), the defect's race and
   its span (an arc length, kept as the half-angle h) are read by the
   checker's rule (compiler/check_element.c). */
#define ROLLING_PARAMS(X)                                                                          \
    X(ROLLING_CLEARANCE, .name = "clearance", .unit = "m", .json = "clearance_m",                  \
      .flags = LAW_FIELD | LAW_NONNEG)                                                             \
    X(ROLLING_STIFFNESS, .name = "stiffness", .json = "stiffness_N_m^n", .flags = LAW_POSITIVE)    \
    X(ROLLING_EXPONENT, .name = "exponent", .json = "exponent", .flags = LAW_FIELD | LAW_RANGE,    \
      .lo = 1, .hi = 3, .dflt = 1.5, .hint = "3/2 for balls, 10/9 for rollers")                    \
    X(ROLLING_ELEMENTS, .name = "elements", .json = "elements",                                    \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_INT, .lo = 3, .hi = 200)                             \
    X(ROLLING_INNER_RADIUS, .name = "inner_radius", .unit = "m", .json = "inner_radius_m",         \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(ROLLING_OUTER_RADIUS, .name = "outer_radius", .unit = "m", .json = "outer_radius_m",         \
      .flags = LAW_FIELD | LAW_REQUIRED | LAW_POSITIVE)                                            \
    X(ROLLING_CAGE_ANGLE, .name = "cage_angle", .unit = "rad", .json = "cage_angle_rad",           \
      .flags = LAW_FIELD)                                                                          \
    X(ROLLING_DAMPING, .name = "damping", .unit = "N*s/m", .json = "damping_N_s_m",                \
      .flags = LAW_FIELD | LAW_NONNEG)                                                             \
    X(ROLLING_DEFECT, .name = "defect", .json = "defect", .flags = LAW_CHOICE, .lo = 1,            \
      .words = "inner outer", .hint = "inner or outer", .when = LAW_IF(ROLLING_DEFECT, NE, 0))     \
    X(ROLLING_DEFECT_DEPTH, .name = "defect_depth", .unit = "m", .json = "defect_depth_m",         \
      .flags = LAW_REQUIRED | LAW_POSITIVE, .when = LAW_IF(ROLLING_DEFECT, NE, 0))                 \
    X(ROLLING_DEFECT_HALF_ANGLE, .name = "defect_half_angle", .unit = "rad",                       \
      .json = "defect_half_angle_rad", .when = LAW_IF(ROLLING_DEFECT, NE, 0))                      \
    X(ROLLING_DEFECT_ANGLE, .name = "defect_angle", .unit = "rad", .json = "defect_angle_rad",     \
      .when = LAW_IF(ROLLING_DEFECT, NE, 0))                                                       \
    X(ROLLING_DEFECT_FORCE, .name = "defect_force", .unit = "N", .json = "defect_force_N",         \
      .flags = LAW_NONNEG, .when = LAW_IF(ROLLING_DEFECT, NE, 0))                                  \
    X(ROLLING_IMPACT_ON, .name = "defect_force_on", .json = "defect_force_on",                     \
      .flags = LAW_CHOICE, .lo = 0, .words = "both inner outer", .hint = "both, inner or outer",   \
      .when = LAW_IF(ROLLING_DEFECT, NE, 0))
enum { ROLLING_PARAMS(LAW_ENUM) ROLLING_NPARAM };
/* Which rings take a defect's impact force (ROLLING_IMPACT_ON). */
enum { ROLLING_IMPACT_BOTH = 0, ROLLING_IMPACT_INNER = 1, ROLLING_IMPACT_OUTER = 2 };
/* The outputs a probe records, in out[]'s order: the force on the inner
   ring, the elements loaded, the cage angle, the bearing load (Hertz and
   damping) and the defect's impact force, each on the inner ring. */
#define ROLLING_OUTPUTS                                                                            \
    "fx", "fy", "loaded", "cage_angle", "load_x", "load_y", "impact_x", "impact_y"
#define ROLLING_OUTPUT_UNITS "N", "N", "-", "rad", "N", "N", "N", "N"
enum { ROLLING_NOUT = 8 };

/* δ^(1/9) for the rollers' 10/9 (δ > 0): δ = m 2^(9k + r), m in [1, 2), is
   2^k 2^(r/9) m^(1/9), m^(1/9) from a quartic (within 6.3e-6, a least-
   squares fit on Chebyshev points), then two Newton steps on y⁹ = δ as
   corrections, y ← y + y (δ/y⁹ − 1)/9 (6.3e-6 → 1.6e-10 → 1e-19 before
   rounding).  Within ROLLING_ROOT9_ULPS of the exact δ^(1/9) (1 measured)
   where pow(δ, n − 1) is up to 14 ulps off it over 1e-14 … 1e-2 m (n − 1
   is 1/9 rounded, 5e-17 off, times |ln δ| up to 32), in 63 instructions
   a call against pow's 135 (tests/unit/test_rolling.c,
   docs/performance.md); δ outside
   [2⁻¹⁰⁰⁰, 2¹⁰⁰⁰] (where y⁹ would leave the normal range) goes to pow. */
#define ROLLING_ROOT9_ULPS 2
static inline double rolling_ninth_root(double d)
{
    static const double two_r9[9] = {0x1p+0,
                                     0x1.147ecb8844cd1p+0,
                                     0x1.2aa1a5aad04f5p+0,
                                     0x1.428a2f98d728bp+0,
                                     0x1.5c5cbbc379085p+0,
                                     0x1.7840850a207ap+0,
                                     0x1.965fea53d6e3cp+0,
                                     0x1.b6e8aeee17ed5p+0,
                                     0x1.da0c4012ef44cp+0};
    if (!(d >= 0x1p-1000 && d <= 0x1p+1000)) return pow(d, 1.0 / 9.0); /* y⁹ stays normal */
    uint64_t bits;
    memcpy(&bits, &d, sizeof bits);
    /* k = floor(e / 9) for e = eb − 1023, eb the biased exponent (in 23 … 2023
       here): (eb + 3) / 9 − 114, a division of a non-negative number */
    const unsigned eb = (unsigned)(bits >> 52);
    const int e = (int)eb - 1023, k = (int)((eb + 3) / 9) - 114, r = e - 9 * k;
    bits = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull;
    double m, scale;
    memcpy(&m, &bits, sizeof m);
    const uint64_t sb = (uint64_t)(k + 1023) << 52;
    memcpy(&scale, &sb, sizeof scale);
    const double t = m - 1;
    double y =
        0x1.0000693462446p+0 +
        t * (0x1.c5ba938c0ae2dp-4 +
             t * (-0x1.7bc9e761a7586p-5 + t * (0x1.55114ec4cc424p-6 + t * -0x1.538c473ec60b9p-8)));
    y *= two_r9[r] * scale;
    for (int i = 0; i < 2; i++) {
        const double y2 = y * y, y4 = y2 * y2, y9 = y4 * y4 * y;
        y += y * (d / y9 - 1) * (1.0 / 9.0);
    }
    return y;
}

/* δⁿ⁻¹ for δ > 0, from which δⁿ = δ·δⁿ⁻¹ and dδⁿ/dδ = n δⁿ⁻¹ follow with
   one root: √δ for balls (n = 3/2), the ninth root for rollers (n = 10/9,
   the double nearest), one pow otherwise (n − 1 is exact, Sterbenz).
   δ·δⁿ⁻¹ is within ROLLING_POW_ULPS of pow(δ, n) for n ≠ 10/9, and for
   10/9 of the exact δ^(10/9) (tests/unit/test_rolling.c measures both). */
#define ROLLING_POW_ULPS 3
static inline double rolling_power_less_one(double d, double n)
{
    return n == 1.5          ? sqrt(d)
           : n == 10.0 / 9.0 ? rolling_ninth_root(d)
           : n == 1.0        ? 1.0
                             : pow(d, n - 1.0);
}

/* The cage geometry: the unit vectors (c_j, s_j) = (cos jΔ, sin jΔ) of
   the elements' angles from element 0's, Δ = 2π/N_b, turned one pitch at a
   time, (c, s) ← (c cos Δ − s sin Δ, s cos Δ + c sin Δ), cos Δ and sin Δ
   from a table (rolling_pitch.h, the values glibc's cos and sin give).
   Each turn adds a few roundings, so element j is off cos jΔ, sin jΔ by at
   most about 2 j ε (≤ 1e-13 at N_b = 200; tests/unit/test_rolling.c).  It
   depends on N_b alone: an element that keeps one (law_motion.ctx, set by
   runtime/nlel.c and by generated solvers) is spared the turning at every
   call; without one the kernel turns its own, the same numbers.  Entry
   N_b (when N_b is odd) is 0, so that the elements can be read two at a
   time (rolling_compressed). */
typedef struct rolling_cage {
    int nb;
    double c[ROLLING_MAX_ELEMENTS], s[ROLLING_MAX_ELEMENTS];
} rolling_cage;

static inline void rolling_cage_make(int nb, rolling_cage *g)
{
    const int tab = nb >= 3 && nb <= ROLLING_MAX_ELEMENTS; /* the checker's range */
    const double step = 6.283185307179586 / nb;
    const double cstep = tab ? rolling_pitch[nb][0] : cos(step);
    const double sstep = tab ? rolling_pitch[nb][1] : sin(step);
    double c = 1, s = 0;
    g->nb = nb;
    if (nb >= 0 && nb < ROLLING_MAX_ELEMENTS) g->c[nb] = g->s[nb] = 0; /* an odd N_b's pair */
    for (int j = 0; j < nb && j < ROLLING_MAX_ELEMENTS; j++) {
        g->c[j] = c, g->s[j] = s;
        double cn = c * cstep - s * sstep;
        s = s * cstep + c * sstep, c = cn;
    }
}

/* The sums over the elements in the cage's frame (the axes turned by the
   cage angle θ_c: element j at angle jΔ there): force, Jacobian, loaded
   count, whether one is in the defect. */
typedef struct rolling_sums {
    double fa, fb, jaa, jab, jbb;
    int loaded, in_defect;
} rolling_sums;

/* floor(x) by a conversion where |x| < 2⁵² (the C library's call where
   not, or not finite): the same value, without the call, except +0 for
   −0 (the callers' arguments are sums with +0.5, never −0). */
static inline double rolling_floor(double x)
{
    if (!(fabs(x) < 0x1p+52)) return floor(x);
    const double t = (double)(long long)x;
    return t > x ? t - 1 : t;
}

/* ((j mod nb) + nb) mod nb, with a compare where j is within nb of
   [0, nb) (the elements nearest the defect are): the same index. */
static inline int rolling_wrap(int j, int nb)
{
    if (j >= 0 && j < nb) return j;
    if (j < 0 && j >= -nb) return j + nb;
    if (j >= nb && j < 2 * nb) return j - nb;
    return (j % nb + nb) % nb;
}

/* Element j's angle from the defect, dt0 + jΔ in [−π, π) (dt0, element
   0's, in [−π, π): one turn back at most), within h of it. */
static inline int rolling_in_defect(double dt0, double step, double half, int j)
{
    double dt = dt0 + j * step;
    if (dt >= 3.141592653589793) dt -= 6.283185307179586;
    return fabs(dt) < half;
}

/* Two doubles as one SSE2 register, and a comparison's lanes (GCC/Clang
   vectors: plain scalar code on a machine without them). */
typedef double rolling_lanes2 __attribute__((vector_size(16)));
typedef long long rolling_lanes __attribute__((vector_size(16)));

/* The elements j0 … j0 + m − 1 (m ≤ 64) that may be compressed, bit j − j0
   set where δ_j = a c_j + b s_j − γ has its sign bit clear (with SSE2:
   the sign bits are what movmskpd reads, with no compare; δ_j > 0 and
   also δ_j = +0 or a NaN, which the caller tests away; without SSE2
   δ_j > 0), and δ_j into d[j − j0]: two elements a pass, the same
   operations in the same order as one at a time, hence the same δ_j (an
   odd N_b's last pass reads the cage's zero entry N_b, whose bit is
   cleared).  Most elements are not compressed (the bearing's load is
   carried by an arc of them), so the loop over the loaded ones
   (rolling_elements) visits only those, in the order of j. */
static inline uint64_t rolling_compressed(const rolling_cage *g, int j0, int m, double a, double b,
                                          double gap, double *d)
{
    const rolling_lanes2 A = {a, a}, B = {b, b}, G = {gap, gap};
    uint64_t set = 0;
#pragma GCC unroll 32
    for (int j = 0; j < m; j += 2) {
        rolling_lanes2 c, s;
        memcpy(&c, g->c + j0 + j, sizeof c);
        memcpy(&s, g->s + j0 + j, sizeof s);
        const rolling_lanes2 dj = A * c + B * s - G;
        memcpy(d + j, &dj, sizeof dj);
#ifdef __SSE2__
        set |= (uint64_t)_mm_movemask_pd((__m128d)dj) << j; /* the negative ones */
#else
        const rolling_lanes2 Z = {0, 0};
        const rolling_lanes pos = dj > Z;
        set |= (uint64_t)((pos[0] & 1) | (pos[1] & 2)) << j;
#endif
    }
#ifdef __SSE2__
    set = ~set;
#endif
    return m < 64 ? set & ((UINT64_C(1) << m) - 1) : set;
}

/* The index of the lowest bit set in x (x ≠ 0). */
static inline int rolling_lowest_bit(uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(x);
#else
    int i = 0;
    while (!(x & 1)) x >>= 1, i++;
    return i;
#endif
}

/* The loop over the N_b elements with the motion (a, b) in the cage's
   frame: element j is compressed by δ_j = a c_j + b s_j − γ (x cos θ_j +
   y sin θ_j − γ with the cage's turn taken out once a call rather than
   once an element: two products an element), two elements at a time into
   a mask of those compressed (rolling_compressed); the loop then visits
   only those, in the order of j.  They lose a defect's depth δ_e if
   they are in it (dt0: element 0's angle from it) and, still compressed,
   push: the sums in the loop's order, and their count.  Whether the
   defect holds an element, loaded or not, is read from the three elements
   nearest it (the nearest is one of them).  defect and jac (the
   Jacobian's sums) are constants at each call site, so the compiler makes
   the code without the defect's tests for bearings without one, and
   without the Jacobian's sums where no caller reads them. */
ROLLING_INLINE static inline void rolling_elements(const double *p, const rolling_cage *g, double a,
                                                   double b, double dt0, double step,
                                                   const int defect, const int jac,
                                                   rolling_sums *sum)
{
    const double gap = p[ROLLING_CLEARANCE], half = p[ROLLING_DEFECT_HALF_ANGLE];
    const double K = p[ROLLING_STIFFNESS], n = p[ROLLING_EXPONENT], depth = p[ROLLING_DEFECT_DEPTH];
    const int nb = g->nb;
    double fa = 0, fb = 0, jaa = 0, jab = 0, jbb = 0, dd[64];
    int loaded = 0, in_defect = 0, held[3] = {-1, -1, -1};
    if (defect) { /* the three elements nearest the defect, those it holds */
        int j0 = (int)rolling_floor(-dt0 / step + 0.5);
        for (int k = -1; k <= 1; k++) {
            const int j = rolling_wrap(j0 + k, nb);
            if (rolling_in_defect(dt0, step, half, j)) held[k + 1] = j, in_defect = 1;
        }
    }
    /* with h < Δ only those can be in it (any other is 1.5 Δ or more away) */
    const int near = half < step;
    for (int j0 = 0; j0 < nb; j0 += 64) {
        const int m = nb - j0 < 64 ? nb - j0 : 64;
        for (uint64_t set = rolling_compressed(g, j0, m, a, b, gap, dd); set; set &= set - 1) {
            const int j = j0 + rolling_lowest_bit(set);
            const double c = g->c[j], s = g->s[j];
            double d = dd[j - j0];
            if (!(d > 0)) continue; /* +0 or a NaN (rolling_compressed) */
            if (defect &&
                (near ? (j == held[0]) | (j == held[1]) | (j == held[2])
                      : rolling_in_defect(dt0, step, half, j)) &&
                !((d -= depth) > 0))
                continue;
            double r = rolling_power_less_one(d, n), F = K * (d * r);
            fa -= F * c, fb -= F * s;
            if (jac) {
                double dF = K * n * r, dc = dF * c;
                jaa -= dc * c, jab -= dc * s, jbb -= dF * s * s;
            }
            loaded++;
        }
    }
    sum->fa = fa, sum->fb = fb, sum->jaa = jaa, sum->jab = jab, sum->jbb = jbb;
    sum->loaded = loaded;
    sum->in_defect = in_defect;
}

/* The cage's turn: its angle θ_c with cos θ_c and sin θ_c, which the
   kernels take from angle_sincos (angle.h).  A caller that evaluates a
   bearing at the same θ_c again (RK4's stages 2 and 3 share a time, its
   stage 4 is the next step's stage 1; bearings on one rotor with the same
   radii share θ_c) may keep the turn and pass it to the _turned entry
   points: the same values as the call it saves (rolling_turn_at is a
   function of θ_c alone), so the same numbers. */
typedef struct rolling_turn {
    double tc, cs, sn;
} rolling_turn;

static inline rolling_turn rolling_turn_at(double tc)
{
    rolling_turn r = {tc, 0, 0};
    angle_sincos(tc, &r.sn, &r.cs);
    return r;
}

/* The elements on the relative motion q, v of the inner ring in the outer,
   the cage at turn.tc and the defect at te, the cage geometry g (NULL, or
   one for another N_b: made here): force on the inner ring, the defect's
   impact imp (outputs 6 and 7), the outputs if out is not NULL, and the
   Jacobians if jac (law_motion.jacobian: otherwise dfdq and dfdv are not
   written).  The sums in the cage's frame turn back by θ_c: f = −c v +
   R (f_a, f_b), J = R J_c Rᵀ, with turn.cs, turn.sn. */
ROLLING_INLINE static inline int rolling_contact_turned(const double *p, const rolling_cage *g,
                                                        const double q[2], const double v[2],
                                                        rolling_turn turn, double te, int jac,
                                                        double f[2], double dfdq[4], double dfdv[4],
                                                        double out[ROLLING_NOUT], double imp[2])
{
    const double c = p[ROLLING_DAMPING];
    const int nb = (int)p[ROLLING_ELEMENTS], defect = p[ROLLING_DEFECT] != 0;
    const double two_pi = 6.283185307179586, step = two_pi / nb;
    rolling_cage own;
    if (!g || g->nb != nb) rolling_cage_make(nb, &own), g = &own;
    const double tc = turn.tc, cs = turn.cs, sn = turn.sn;
    const double a = q[0] * cs + q[1] * sn, b = q[1] * cs - q[0] * sn;
    rolling_sums sum;
    double dt0 = 0;
    if (defect) {
        dt0 = tc - te; /* element 0 from the defect, into [−π, π) */
        dt0 -= two_pi * rolling_floor(dt0 / two_pi + 0.5);
    }
    if (defect && jac)
        rolling_elements(p, g, a, b, dt0, step, 1, 1, &sum);
    else if (defect)
        rolling_elements(p, g, a, b, dt0, step, 1, 0, &sum);
    else if (jac)
        rolling_elements(p, g, a, b, 0.0, step, 0, 1, &sum);
    else
        rolling_elements(p, g, a, b, 0.0, step, 0, 0, &sum);
    f[0] = -c * v[0] + (sum.fa * cs - sum.fb * sn);
    f[1] = -c * v[1] + (sum.fa * sn + sum.fb * cs);
    if (jac) {
        const double cc = cs * cs, ss = sn * sn, cn = cs * sn;
        dfdq[0] = cc * sum.jaa - 2 * cn * sum.jab + ss * sum.jbb;
        dfdq[1] = dfdq[2] = cn * (sum.jaa - sum.jbb) + (cc - ss) * sum.jab;
        dfdq[3] = ss * sum.jaa + 2 * cn * sum.jab + cc * sum.jbb;
        dfdv[0] = dfdv[3] = -c, dfdv[1] = dfdv[2] = 0;
    }
    /* the impact, −A (cos θ_e, sin θ_e): away from the defect, as the
       loaded elements push */
    const double A = sum.in_defect ? p[ROLLING_DEFECT_FORCE] : 0;
    imp[0] = imp[1] = 0;
    if (A != 0) {
        double ce, se;
        angle_sincos(te, &se, &ce);
        imp[0] = -A * ce, imp[1] = -A * se;
    }
    if (out) {
        out[0] = f[0], out[1] = f[1], out[2] = sum.loaded, out[3] = tc;
        out[4] = f[0], out[5] = f[1];
        out[6] = imp[0], out[7] = imp[1];
    }
    return sum.loaded > 0;
}

/* rolling_contact_turned with the cage at tc: the kernel that turns it. */
ROLLING_INLINE static inline int rolling_contact(const double *p, const rolling_cage *g,
                                                 const double q[2], const double v[2], double tc,
                                                 double te, int jac, double f[2], double dfdq[4],
                                                 double dfdv[4], double out[ROLLING_NOUT])
{
    double imp[2];
    return rolling_contact_turned(p, g, q, v, rolling_turn_at(tc), te, jac, f, dfdq, dfdv, out,
                                  imp);
}

/* A bearing to ground: the cage angle θ_c from the rotor's θ. */
static inline double rolling_cage_angle(const double *p, const law_motion *mo)
{
    const double Ri = p[ROLLING_INNER_RADIUS], Ro = p[ROLLING_OUTER_RADIUS];
    return mo->theta * Ri / (Ri + Ro) + p[ROLLING_CAGE_ANGLE];
}

/* A bearing to ground, the outer ring still, with the cage's turn at
   rolling_cage_angle (rolling_force: the kernel that turns it); out may be
   NULL (no outputs asked for). */
ROLLING_INLINE static inline int rolling_force_turned(const double *p, const law_motion *mo,
                                                      rolling_turn turn, double *f, double *dfdq,
                                                      double *dfdv, double *out)
{
    const double theta = mo->theta;
    double te = p[ROLLING_DEFECT] == ROLLING_INNER ? theta + p[ROLLING_DEFECT_ANGLE]
                                                   : p[ROLLING_DEFECT_ANGLE];
    double imp[2];
    int c = rolling_contact_turned(p, mo->ctx, mo->q, mo->v, turn, te, mo->jacobian, f, dfdq, dfdv,
                                   out, imp);
    f[0] += imp[0], f[1] += imp[1]; /* the rotor takes the impact (the checker allows no other) */
    if (out) out[0] = f[0], out[1] = f[1];
    return c;
}

/* A bearing to ground: the outer ring still. */
ROLLING_INLINE static inline int rolling_force(const double *p, const law_motion *mo, double *f,
                                               double *dfdq, double *dfdv, double *dfda,
                                               double *out)
{
    (void)dfda;
    return rolling_force_turned(p, mo, rolling_turn_at(rolling_cage_angle(p, mo)), f, dfdq, dfdv,
                                out);
}

/* An inter-shaft bearing: the inner ring on rotor 1 (angle θ_i, port 1),
   the outer ring on rotor 2 (angle θ_o, port 2); the cage at
   (θ_i R_i + θ_o R_o)/(R_i + R_o) + θ₀ (rolling_pair_cage_angle), a
   defect turning with its ring; q, v = (x₁, y₁, x₂, y₂), −f on the outer
   ring, Jacobians 4×4 row-major [[J, −J], [−J, J]] (rolling_pair_force;
   rolling_pair_force_turned with the cage's turn given). */
static inline double rolling_pair_cage_angle(const double *p, const law_motion *mo)
{
    const double Ri = p[ROLLING_INNER_RADIUS], Ro = p[ROLLING_OUTER_RADIUS];
    return (mo->theta * Ri + mo->theta2 * Ro) / (Ri + Ro) + p[ROLLING_CAGE_ANGLE];
}

/* rolling_pair_force with the cage's turn at rolling_pair_cage_angle; out
   may be NULL (no outputs asked for). */
ROLLING_INLINE static inline int rolling_pair_force_turned(const double *p, const law_motion *mo,
                                                           rolling_turn turn, double *f,
                                                           double *dfdq, double *dfdv, double *out)
{
    const double *q = mo->q, *v = mo->v, theta_i = mo->theta, theta_o = mo->theta2;
    double dq[2] = {q[0] - q[2], q[1] - q[3]}, dv[2] = {v[0] - v[2], v[1] - v[3]};
    double te = (p[ROLLING_DEFECT] == ROLLING_INNER ? theta_i : theta_o) + p[ROLLING_DEFECT_ANGLE];
    double f1[2], J[4], Jv[4];
    double imp[2];
    int c = rolling_contact_turned(p, mo->ctx, dq, dv, turn, te, mo->jacobian, f1, J, Jv, out, imp);
    if (mo->jacobian)
        law_two_port(f1, J, Jv, f, dfdq, dfdv);
    else
        f[0] = f1[0], f[1] = f1[1], f[2] = -f1[0], f[3] = -f1[1];
    /* the impact on the rings asked for: both (equal and opposite, the
       default) or one alone (the synchronous-impact paper: the LP rotor) */
    const int on = (int)p[ROLLING_IMPACT_ON];
    if (on != ROLLING_IMPACT_OUTER) f[0] += imp[0], f[1] += imp[1];
    if (on != ROLLING_IMPACT_INNER) f[2] -= imp[0], f[3] -= imp[1];
    if (!out) return c;
    if (on == ROLLING_IMPACT_OUTER) out[6] = out[7] = 0; /* none on the inner ring */
    out[0] = f[0], out[1] = f[1];
    return c;
}

ROLLING_INLINE static inline int rolling_pair_force(const double *p, const law_motion *mo,
                                                    double *f, double *dfdq, double *dfdv,
                                                    double *dfda, double *out)
{
    (void)dfda;
    return rolling_pair_force_turned(p, mo, rolling_turn_at(rolling_pair_cage_angle(p, mo)), f,
                                     dfdq, dfdv, out);
}

#endif
