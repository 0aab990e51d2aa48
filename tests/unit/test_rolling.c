/*
 * test_rolling.c — the rolling-element bearing kernel
 * (runtime/laws/rolling.h) by hand: 4 balls, K = 1e9 N/m^1.5, races of
 * 20 and 30 mm, so the cage turns at 2/5 of the rotor's angle.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/kinds.h"
#include "runtime/laws/rolling.h"

/* The kernels with the motion spelled out. */
static int rolling_at(const double *p, const double *q, const double *v, double omega, double theta,
                      double *f, double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega, .theta = theta, .jacobian = 1};
    return rolling_force(p, &mo, f, J, Jv, NULL, out);
}

static int pair_at(const double *p, const double *q, const double *v, double omega, double theta_i,
                   double theta_o, double *f, double *J, double *Jv, double *out)
{
    law_motion mo = {
        .q = q, .v = v, .omega = omega, .theta = theta_i, .theta2 = theta_o, .jacobian = 1};
    return rolling_pair_force(p, &mo, f, J, Jv, NULL, out);
}

#include <string.h>

static void values(void)
{
    double p[ROLLING_NPARAM] = {0, 1e9, 1.5, 4, 0.02, 0.03, 0, 0}, f[2], J[4], Jv[4],
           o[ROLLING_NOUT];
    double q[2] = {1e-5, 0}, v[2] = {0, 0};
    /* rotor angle 0: balls at 0, 90, 180, 270 deg; only the first is compressed,
       by 10 um: F = 1e9 (1e-5)^1.5 = 31.6227766 N, dF/dx = 1.5e9 (1e-5)^0.5 = 4.74341649e6 */
    CHECK(rolling_at(p, q, v, 100, 0, f, J, Jv, o) == 1);
    CHECK_CLOSE(f[0], -31.6227766017, 1e-10);
    CHECK(fabs(f[1]) < 1e-20);
    CHECK_CLOSE(J[0], -4.74341649025e6, 1e-10);
    CHECK(o[2] >= 1 && o[2] <= 2); /* the balls at 90 deg: |x| cos(90 deg) ~ 1e-21 m */
    /* a clearance of 5 um: 5 um left, F = 1e9 (5e-6)^1.5 = 11.1803399 N */
    p[0] = 5e-6;
    rolling_at(p, q, v, 100, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], -11.1803398875, 1e-10);
    /* inside the clearance: nothing */
    double qs[2] = {4e-6, 0};
    CHECK(rolling_at(p, qs, v, 100, 0, f, J, Jv, o) == 0 && f[0] == 0 && f[1] == 0);
    /* rotor angle 1 rad: cage at 0.4 rad; along it, ball 0 carries all:
       |q| = 2e-5, δ = 2e-5 − 5e-6 = 1.5e-5, F = 1e9 (1.5e-5)^1.5 = 58.0947502 N */
    p[0] = 5e-6;
    double qa[2] = {2e-5 * cos(0.4), 2e-5 * sin(0.4)};
    CHECK(rolling_at(p, qa, v, 100, 1.0, f, J, Jv, o) == 1);
    CHECK_CLOSE(o[3], 0.4, 1e-15);
    CHECK_CLOSE(hypot(f[0], f[1]), 58.0947501931, 1e-9);
    CHECK_CLOSE(atan2(-f[1], -f[0]), 0.4, 1e-12);
    /* damping in parallel */
    p[7] = 200;
    double vv[2] = {0.01, -0.02};
    rolling_at(p, qs, vv, 100, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], -2.0, 1e-14);
    CHECK_CLOSE(f[1], 4.0, 1e-14);
    CHECK(Jv[0] == -200 && Jv[3] == -200 && Jv[1] == 0);
}

static void jacobian(void)
{
    double p[ROLLING_NPARAM] = {2e-6, 3e9, 10.0 / 9, 9, 0.02, 0.03, 0.3, 50};
    double q[2] = {1.2e-5, -0.7e-5}, v[2] = {0.01, 0.02}, f[2], J[4], Jv[4], o[ROLLING_NOUT];
    rolling_at(p, q, v, 100, 2.2, f, J, Jv, o);
    for (int j = 0; j < 2; j++) {
        double h = 1e-11, x[2] = {q[0], q[1]}, fp[2], fm[2], t1[4], t2[4], oo[ROLLING_NOUT];
        x[j] += h;
        rolling_at(p, x, v, 100, 2.2, fp, t1, t2, oo);
        x[j] -= 2 * h;
        rolling_at(p, x, v, 100, 2.2, fm, t1, t2, oo);
        for (int i = 0; i < 2; i++) CHECK_CLOSE(J[2 * i + j], (fp[i] - fm[i]) / (2 * h), 1e-5);
    }
}

/* An inner-race defect 3 um deep spanning ±0.1 rad at φ = 0 (it turns
   with the rotor), with a 5 N impact force: at rotor angle 0 ball 0 sits in
   it, compressed 10 − 3 = 7 um: F = 1e9 (7e-6)^1.5 = 18.5202592 N, plus 5 N
   away from the defect; half a turn later (rotor angle π, the defect at
   180 deg, the cage at 0.4π) no ball is in it. */
static void defect(void)
{
    double p[ROLLING_NPARAM] = {0, 1e9, 1.5, 4, 0.02, 0.03, 0, 0, ROLLING_INNER, 3e-6, 0.1, 0, 5};
    double q[2] = {1e-5, 0}, v[2] = {0, 0}, f[2], J[4], Jv[4], o[ROLLING_NOUT];
    rolling_at(p, q, v, 100, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], -18.5202591775 - 5, 1e-10);
    CHECK_CLOSE(J[0], -1.5e9 * sqrt(7e-6), 1e-10);
    rolling_at(p, q, v, 100, M_PI, f, J, Jv, o);
    /* cage at 0.4π: balls at 72°, 162°, 252°, 342°; those at 342° and 72° are
       compressed 1e-5 cos 18° and 1e-5 cos 72°, and the defect (at 180°) holds none */
    double c18 = cos(M_PI / 10), c72 = cos(0.4 * M_PI);
    CHECK_CLOSE(f[0], -1e9 * (pow(1e-5 * c18, 1.5) * c18 + pow(1e-5 * c72, 1.5) * c72), 1e-10);
    /* an outer-race defect stays put: at φ = 0 it holds ball 0 whatever the rotor angle */
    p[8] = ROLLING_OUTER;
    rolling_at(p, q, v, 100, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], -18.5202591775 - 5, 1e-10);
}

/* The inter-shaft form: with the outer ring still and at rest it is the
   ground bearing; both rings turning set the cage at (θ_i R_i + θ_o R_o) /
   (R_i + R_o); the outer ring takes −f; the 4×4 Jacobian by differences. */
static void pair(void)
{
    double p[ROLLING_NPARAM] = {2e-6, 1e9,           1.5,  7,    0.02, 0.03, 0.1,
                                20,   ROLLING_INNER, 1e-6, 0.05, 0.3,  3};
    double q[4] = {1.1e-5, -0.4e-5, 0, 0}, v[4] = {0.01, 0.02, 0, 0}, f[4], J[16], Jv[16],
           o[ROLLING_NOUT];
    double f1[2], J1[4], Jv1[4], o1[ROLLING_NOUT];
    pair_at(p, q, v, 100, 1.7, 0, f, J, Jv, o);
    rolling_at(p, q, v, 100, 1.7, f1, J1, Jv1, o1);
    CHECK(f[0] == f1[0] && f[1] == f1[1] && f[2] == -f1[0] && f[3] == -f1[1]);
    CHECK(J[0] == J1[0] && J[5] == J1[3] && J[2] == -J1[0] && Jv[0] == Jv1[0]);
    pair_at(p, q, v, 100, 1.7, 0.9, f, J, Jv, o);
    CHECK_CLOSE(o[3], (1.7 * 0.02 + 0.9 * 0.03) / 0.05 + 0.1, 1e-14);
    double x0[4] = {1.3e-5, 0.5e-5, 0.2e-5, -0.1e-5}, v0[4] = {0.01, -0.01, 0.002, 0.003};
    pair_at(p, x0, v0, 100, 2.1, -0.4, f, J, Jv, o);
    for (int j = 0; j < 4; j++) {
        double h = 1e-11, x[4] = {x0[0], x0[1], x0[2], x0[3]}, fp[4], fm[4], t1[16], t2[16],
               oo[ROLLING_NOUT];
        x[j] += h;
        pair_at(p, x, v0, 100, 2.1, -0.4, fp, t1, t2, oo);
        x[j] -= 2 * h;
        pair_at(p, x, v0, 100, 2.1, -0.4, fm, t1, t2, oo);
        for (int i = 0; i < 4; i++)
            if (fabs(J[4 * i + j]) > 1) CHECK_CLOSE(J[4 * i + j], (fp[i] - fm[i]) / (2 * h), 1e-5);
    }
}

/* The force split into the bearing load and the impact, and the rings an
   inter-shaft bearing's impact acts on.  defect()'s inner-race case at
   rotor angle 0: load −18.5202592 N (ball 0 in the defect), impact
   −5 N along x (the defect at 0 rad: −A (cos 0, sin 0)).  Between two
   rotors (outer ring at rest, θ_o = 0, so the same state): by default the
   inner ring takes load + impact and the outer −(load + impact); with the
   impact on the inner ring alone the outer takes only −load; on the outer
   alone the inner takes only the load, the outer −load − impact. */
static void impact_split(void)
{
    double p[ROLLING_NPARAM] = {0, 1e9, 1.5, 4, 0.02, 0.03, 0, 0, ROLLING_INNER, 3e-6, 0.1, 0, 5};
    double q[4] = {1e-5, 0, 0, 0}, v[4] = {0}, f[4], J[16], Jv[16], o[ROLLING_NOUT];
    const double load = -18.5202591775, A = -5;
    rolling_at(p, q, v, 100, 0, f, J, Jv, o);
    CHECK_CLOSE(o[4], load, 1e-10);
    CHECK_CLOSE(o[6], A, 1e-14);
    CHECK(fabs(o[5]) < 1e-12 && fabs(o[7]) < 1e-12);
    CHECK(o[0] == f[0] && o[1] == f[1]);
    CHECK_CLOSE(o[0], o[4] + o[6], 1e-15);
    pair_at(p, q, v, 100, 0, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], load + A, 1e-10);
    CHECK_CLOSE(f[2], -(load + A), 1e-10);
    p[ROLLING_IMPACT_ON] = ROLLING_IMPACT_INNER;
    pair_at(p, q, v, 100, 0, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], load + A, 1e-10);
    CHECK_CLOSE(f[2], -load, 1e-10);
    CHECK_CLOSE(o[6], A, 1e-14);
    p[ROLLING_IMPACT_ON] = ROLLING_IMPACT_OUTER;
    pair_at(p, q, v, 100, 0, 0, f, J, Jv, o);
    CHECK_CLOSE(f[0], load, 1e-10);
    CHECK_CLOSE(f[2], -load - A, 1e-10);
    CHECK(o[6] == 0 && o[0] == f[0]); /* none of it on the inner ring */
}

/* Distance in units in the last place between two positive doubles. */
static double ulps(double a, double b)
{
    return fabs(a - b) / (nextafter(fmax(a, b), INFINITY) - fmax(a, b));
}

/* Distance in ulps of a double from a long double reference. */
static double ulps_exact(double a, long double ref)
{
    double r = (double)ref;
    return (double)(fabsl((long double)a - ref) / (nextafter(fabs(r), INFINITY) - fabs(r)));
}

/* δⁿ as δ·δⁿ⁻¹ (one √, one ninth root or one pow,
   rolling_power_less_one) over the compressions a bearing sees, 1e-12 ..
   1e-3 m: balls and another exponent against libm's pow(δ, n), the
   rollers' 10/9 against the exact δ^(10/9) (powl with 10/9 in 64 bits: the
   double n is 10/9 rounded, and pow(δ, n) is up to 15 ulps from the exact
   power there); all within ROLLING_POW_ULPS. */
static void powers(void)
{
    const double ns[3] = {1.5, 10.0 / 9.0, 1.3};
    for (int e = 0; e < 3; e++) {
        double worst = 0;
        for (int i = 0; i <= 4000; i++) {
            double d = 1e-12 * pow(1e9, i / 4000.0) * (1 + 1e-3 * (i % 7));
            double got = d * rolling_power_less_one(d, ns[e]);
            worst = fmax(worst, e == 1 ? ulps_exact(got, powl(d, 10.0L / 9.0L))
                                       : ulps(got, pow(d, ns[e])));
        }
        printf("exponent %.6g: δ·δ^(n-1) within %.2f ulp of %s\n", ns[e], worst,
               e == 1 ? "the exact δ^(10/9)" : "pow(δ, n)");
        CHECK(worst <= ROLLING_POW_ULPS);
    }
}

/* The ninth root against powl's δ^(1/9) over 1e-300 .. 1e300 (every
   exponent's residue mod 9, both signs of the exponent) and beyond
   2^±1000, where pow takes over: subnormal, the largest double, infinity. */
static void ninth_root(void)
{
    double worst = 0;
    for (int i = 0; i <= 60000; i++) {
        double d = pow(10.0, -300 + 600.0 * i / 60000) * (1 + 1e-4 * (i % 13));
        worst = fmax(worst, ulps_exact(rolling_ninth_root(d), powl(d, 1.0L / 9.0L)));
    }
    printf("ninth root within %.3f ulp of powl(δ, 1/9)\n", worst);
    CHECK(worst <= ROLLING_ROOT9_ULPS);
    CHECK(rolling_ninth_root(512.0) == 2.0 && rolling_ninth_root(1.0) == 1.0);
    CHECK(rolling_ninth_root(0x1p-1074) == pow(0x1p-1074, 1.0 / 9.0));
    CHECK(rolling_ninth_root(INFINITY) == INFINITY);
    CHECK(rolling_ninth_root(0x1.fffffffffffffp+1023) == pow(0x1.fffffffffffffp+1023, 1.0 / 9.0));
    CHECK(ulps_exact(rolling_ninth_root(0x1.fp+999), powl(0x1.fp+999L, 1.0L / 9.0L)) <=
          ROLLING_ROOT9_ULPS);
}

/* The cage's unit vectors turned pitch by pitch against cos/sin of each
   element's angle: 200 rollers (the schema's most), the rotor at angles up
   to 1e4 rad, q pushing the race 6 um into half the rollers.  The force
   and stiffness summed with libm's cos, sin and pow per roller (the
   kernel's formula written out here) agree to 1e-12 of their size. */
static void cage_recurrence(void)
{
    const int nb = 200;
    double p[ROLLING_NPARAM] = {2e-6, 3e9, 10.0 / 9.0, nb, 0.02, 0.03, 0.3, 0};
    const double thetas[4] = {0, 1.234, 987.6, 1e4};
    for (int t = 0; t < 4; t++) {
        double q[2] = {8e-6 * cos(0.7), 8e-6 * sin(0.7)}, v[2] = {0, 0}, f[2], J[4], Jv[4],
               o[ROLLING_NOUT];
        rolling_at(p, q, v, 100, thetas[t], f, J, Jv, o);
        double tc = thetas[t] * 0.4 + 0.3, rf[2] = {0, 0}, rj[4] = {0, 0, 0, 0};
        int loaded = 0;
        for (int j = 0; j < nb; j++) {
            double th = tc + j * 6.283185307179586 / nb, c = cos(th), s = sin(th);
            double d = q[0] * c + q[1] * s - 2e-6;
            if (d <= 0) continue;
            double F = 3e9 * pow(d, 10.0 / 9.0), dF = 3e9 * (10.0 / 9.0) * pow(d, 1.0 / 9.0);
            rf[0] -= F * c, rf[1] -= F * s;
            rj[0] -= dF * c * c, rj[1] -= dF * c * s, rj[2] -= dF * s * c, rj[3] -= dF * s * s;
            loaded++;
        }
        CHECK(o[2] == loaded && loaded > 50 && loaded < 100);
        double fn = hypot(rf[0], rf[1]), jn = fabs(rj[0]) + fabs(rj[3]);
        for (int i = 0; i < 2; i++) CHECK(fabs(f[i] - rf[i]) <= 1e-12 * fn);
        for (int i = 0; i < 4; i++) CHECK(fabs(J[i] - rj[i]) <= 1e-12 * jn);
    }
}

/* The cage geometry an element keeps (law_motion.ctx, as runtime/nlel.c
   and generated solvers pass it) gives the kernel's numbers bit for bit:
   the same turned unit vectors as the kernel makes without one, over
   states in and out of contact, with an inner-race defect, between two
   rotors; and one made for another N_b is not used. */
static void cage_kept(void)
{
    double p[ROLLING_NPARAM] = {2e-6, 3e8,           10.0 / 9, 14,   0.02, 0.03, 0.2,
                                100,  ROLLING_INNER, 5e-6,     0.05, 0.1,  50};
    rolling_cage g, other;
    rolling_cage_make(14, &g);
    rolling_cage_make(13, &other);
    int same = 0, cases = 0, loaded = 0;
    for (int i = 0; i < 400; i++, cases++) {
        double r = 1e-6 * (i % 20), ph = 0.37 * i, th = 0.91 * i,
               q[4] = {r * cos(ph), r * sin(ph), 1e-7 * (i % 3), 0};
        double v[4] = {0.01, -0.02, 0, 0}, f[4], J[16], Jv[16], o[ROLLING_NOUT], f2[4], J2[16],
               Jv2[16], o2[ROLLING_NOUT];
        law_motion mo = {.q = q, .v = v, .theta = th, .theta2 = -0.4 * th, .jacobian = 1};
        rolling_pair_force(p, &mo, f, J, Jv, NULL, o);
        mo.ctx = i % 2 ? (void *)&g : (void *)&other;
        rolling_pair_force(p, &mo, f2, J2, Jv2, NULL, o2);
        same += !memcmp(f, f2, sizeof f) && !memcmp(J, J2, sizeof J) && !memcmp(o, o2, sizeof o);
        loaded += o[2] > 0;
    }
    CHECK(same == cases && loaded > 300);
}

/* The pitch table (rolling_pitch.h) holds what the kernel computed before
   it: cos and sin of the double 2π/N_b, bit for bit, for every N_b the
   checker accepts (glibc's cos and sin; the kernel's numbers did not
   change when the table replaced the call). */
static void pitch_table(void)
{
    int same = 0;
    for (int nb = 3; nb <= ROLLING_MAX_ELEMENTS; nb++) {
        volatile double step = 6.283185307179586 / nb; /* as the kernel divides */
        same += rolling_pitch[nb][0] == cos(step) && rolling_pitch[nb][1] == sin(step);
    }
    CHECK(same == ROLLING_MAX_ELEMENTS - 2);
    CHECK(law_kind_of(LAW_ROLLING)->params[ROLLING_ELEMENTS].hi == ROLLING_MAX_ELEMENTS);
}

/* The kernel against its arithmetic before angle_sincos (2026-12-17
   night): the same sums with the cage's turn by the C library's cos and
   sin, written out here.  cos θ_c and sin θ_c move by at most an ulp of ½
   (unit_angle), so the motion in the cage's frame by 2.2e-16 |q| and each
   element's force by n K |q|ⁿ⁻¹ times that: the force agrees within 1e-15
   N_b K |q|ⁿ (1.5e-16 measured), balls and rollers, 3 … 200 elements,
   cage angles to 1e4 rad.  The stiffness n K δⁿ⁻¹ of an element that
   barely touches has an unbounded slope in δ (n < 2): it agrees within
   1e-14 N_b K |q|ⁿ⁻¹ (5.1e-15 measured, 3 rollers, one grazing). */
static void old_turn(void)
{
    double worst_f = 0, worst_j = 0;
    for (int i = 0; i < 3000; i++) {
        const int nb = 3 + (i * 7) % 198;
        const double n = i % 2 ? 1.5 : 10.0 / 9.0, K = 1e9, r = 1e-6 * (1 + i % 17);
        double p[ROLLING_NPARAM] = {2e-6, K, n, nb, 0.02, 0.03, 0.1 * (i % 5), 50};
        double q[2] = {r * cos(0.37 * i), r * sin(0.37 * i)}, v[2] = {1e-3, -2e-3}, f[2], J[4],
               Jv[4], o[ROLLING_NOUT];
        const double theta = 1e4 * sin(0.013 * i);
        rolling_at(p, q, v, 100, theta, f, J, Jv, o);
        rolling_cage g;
        rolling_cage_make(nb, &g);
        const double tc = theta * p[4] / (p[4] + p[5]) + p[6], cs = cos(tc), sn = sin(tc);
        const double a = q[0] * cs + q[1] * sn, b = q[1] * cs - q[0] * sn;
        double fa = 0, fb = 0, jaa = 0, jab = 0, jbb = 0;
        for (int j = 0; j < nb; j++) {
            double d = a * g.c[j] + b * g.s[j] - 2e-6;
            if (!(d > 0)) continue;
            double rr = rolling_power_less_one(d, n), F = K * (d * rr), dF = K * n * rr;
            fa -= F * g.c[j], fb -= F * g.s[j];
            jaa -= dF * g.c[j] * g.c[j], jab -= dF * g.c[j] * g.s[j], jbb -= dF * g.s[j] * g.s[j];
        }
        double rf[2] = {-50 * v[0] + (fa * cs - fb * sn), -50 * v[1] + (fa * sn + fb * cs)};
        double rj0 = cs * cs * jaa - 2 * cs * sn * jab + sn * sn * jbb;
        double fs = nb * K * pow(r, n), js = nb * K * pow(r, n - 1);
        worst_f = fmax(worst_f, fmax(fabs(f[0] - rf[0]), fabs(f[1] - rf[1])) / fs);
        worst_j = fmax(worst_j, fabs(J[0] - rj0) / js);
    }
    printf("against the turn by cos and sin: force within %.2g N_b K |q|^n, stiffness within "
           "%.2g N_b K |q|^(n-1)\n",
           worst_f, worst_j);
    CHECK(worst_f <= 1e-15 && worst_j <= 1e-14);
}

/* The elements read two at a time into a mask of those compressed
   (rolling_compressed, 2026-12-17 late) against the loop one element at a
   time that it replaced, written out here with the same turn by
   angle_sincos: the force, the Jacobian and the outputs bit for bit, for
   every N_b the checker accepts (odd ones read the cage's zero padding;
   more than 64 take two or more words of the mask), balls and rollers,
   with and without the Jacobian, motions from inside the clearance (no
   element loaded) to 8 clearances (most of a half loaded). */
static void compressed_pairs(void)
{
    int cases = 0, same = 0, none = 0, many = 0;
    for (int nb = 3; nb <= ROLLING_MAX_ELEMENTS; nb++)
        for (int i = 0; i < 12; i++, cases++) {
            const double n = i % 2 ? 1.5 : 10.0 / 9.0, K = 1e9, gap = 2e-6, r = 1.6e-6 * (i % 6);
            double p[ROLLING_NPARAM] = {gap, K, n, nb, 0.02, 0.03, 0.1 * i, 50};
            const double th = 3.7 * nb + 0.61 * i, ph = 0.29 * nb * i;
            double q[2] = {r * cos(ph), r * sin(ph)}, v[2] = {1e-3, -2e-3}, f[2], J[4] = {0}, Jv[4],
                   o[ROLLING_NOUT];
            law_motion mo = {.q = q, .v = v, .omega = 100, .theta = th, .jacobian = i % 3 != 0};
            rolling_force(p, &mo, f, J, Jv, NULL, o);
            rolling_cage g;
            rolling_cage_make(nb, &g);
            double cs, sn, tc = th * p[4] / (p[4] + p[5]) + p[6];
            angle_sincos(tc, &sn, &cs);
            const double a = q[0] * cs + q[1] * sn, b = q[1] * cs - q[0] * sn;
            double fa = 0, fb = 0, jaa = 0, jab = 0, jbb = 0;
            int loaded = 0;
            for (int j = 0; j < nb; j++) {
                double d = a * g.c[j] + b * g.s[j] - gap;
                if (!(d > 0)) continue;
                double rr = rolling_power_less_one(d, n), F = K * (d * rr), dF = K * n * rr,
                       dc = dF * g.c[j];
                fa -= F * g.c[j], fb -= F * g.s[j];
                jaa -= dc * g.c[j], jab -= dc * g.s[j], jbb -= dF * g.s[j] * g.s[j];
                loaded++;
            }
            double rf[2] = {-50 * v[0] + (fa * cs - fb * sn), -50 * v[1] + (fa * sn + fb * cs)};
            int ok = f[0] == rf[0] && f[1] == rf[1] && o[2] == loaded;
            if (mo.jacobian) {
                const double cc = cs * cs, ss = sn * sn, cn = cs * sn;
                ok = ok && J[0] == cc * jaa - 2 * cn * jab + ss * jbb &&
                     J[1] == cn * (jaa - jbb) + (cc - ss) * jab &&
                     J[3] == ss * jaa + 2 * cn * jab + cc * jbb;
            }
            same += ok;
            none += loaded == 0;
            many += loaded > 64;
        }
    CHECK(same == cases);
    CHECK(none > 100 && many > 10); /* both ends were reached */
}

/* A defect's elements (2026-12-18): the three nearest the defect found
   before the loop, and where the defect's half-angle h is below the pitch
   Δ only they tested for it (rolling_elements), against the loop one
   element at a time with each element's angle tested, written out here
   with the C library's floor and modulo: force, loaded count and impact
   bit for bit, for every N_b, h from Δ/50 to 3Δ (both branches), inner
   and outer defects, balls and rollers.  The _turned entry points with
   rolling_turn_at and no outputs give the same force; rolling_floor and
   rolling_wrap are floor and the double modulo. */
static void defect_elements(void)
{
    int cases = 0, same = 0, held = 0;
    for (int nb = 3; nb <= ROLLING_MAX_ELEMENTS; nb++)
        for (int i = 0; i < 10; i++, cases++) {
            const double n = i % 2 ? 1.5 : 10.0 / 9.0, K = 1e9, gap = 2e-6, r = 3e-6 + 1e-6 * i;
            const double step = 6.283185307179586 / nb,
                         half = step * (i < 5 ? 0.02 + 0.2 * i : i - 6);
            const double depth = 1e-6, A = 40;
            double p[ROLLING_NPARAM] = {gap, K,         n,     nb,   0.02,    0.03, 0.1 * i,
                                        50,  1 + i % 2, depth, half, 0.3 * i, A,    0};
            const double th = 3.7 * nb + 0.61 * i, ph = 0.29 * nb * i;
            double q[2] = {r * cos(ph), r * sin(ph)}, v[2] = {1e-3, -2e-3}, f[2], J[4], Jv[4],
                   o[ROLLING_NOUT], f2[2];
            law_motion mo = {.q = q, .v = v, .omega = 100, .theta = th, .jacobian = 0};
            rolling_force(p, &mo, f, J, Jv, NULL, o);
            rolling_force_turned(p, &mo, rolling_turn_at(rolling_cage_angle(p, &mo)), f2, J, Jv,
                                 NULL);
            rolling_cage g;
            rolling_cage_make(nb, &g);
            double cs, sn, tc = th * p[4] / (p[4] + p[5]) + p[6];
            const double te = p[8] == ROLLING_INNER ? th + p[11] : p[11];
            angle_sincos(tc, &sn, &cs);
            const double a = q[0] * cs + q[1] * sn, b = q[1] * cs - q[0] * sn;
            double dt0 = tc - te;
            dt0 -= 6.283185307179586 * floor(dt0 / 6.283185307179586 + 0.5);
            double fa = 0, fb = 0;
            int loaded = 0, in = 0;
            for (int j = 0; j < nb; j++) {
                double d = a * g.c[j] + b * g.s[j] - gap;
                if (!(d > 0)) continue;
                double dt = dt0 + j * step;
                if (dt >= 3.141592653589793) dt -= 6.283185307179586;
                if (fabs(dt) < half && !((d -= depth) > 0)) continue;
                double rr = rolling_power_less_one(d, n), F = K * (d * rr);
                fa -= F * g.c[j], fb -= F * g.s[j];
                loaded++;
            }
            int j0 = (int)floor(-dt0 / step + 0.5);
            for (int k = -1; k <= 1; k++) {
                double dt = dt0 + (((j0 + k) % nb + nb) % nb) * step;
                if (dt >= 3.141592653589793) dt -= 6.283185307179586;
                in |= fabs(dt) < half;
            }
            double rf[2] = {-50 * v[0] + (fa * cs - fb * sn), -50 * v[1] + (fa * sn + fb * cs)};
            double ce, se, ix = 0, iy = 0;
            angle_sincos(te, &se, &ce);
            if (in) ix = -A * ce, iy = -A * se;
            rf[0] += ix, rf[1] += iy;
            same += f[0] == rf[0] && f[1] == rf[1] && o[2] == loaded && o[6] == ix && o[7] == iy &&
                    f2[0] == f[0] && f2[1] == f[1];
            held += in;
        }
    CHECK(same == cases);
    CHECK(held > cases / 10); /* the defect held an element in many of them */
    int floors = 0, wraps = 0;
    for (int i = 0; i < 20000; i++) {
        const double x = (i - 10000) * 0.37 + 1e-9 * i;
        floors += rolling_floor(x) == floor(x) && rolling_floor(x + 0.5) == floor(x + 0.5);
        const int j = i % 1000 - 500, nb = 3 + i % 198;
        wraps += rolling_wrap(j, nb) == (j % nb + nb) % nb;
    }
    CHECK(floors == 20000 && wraps == 20000);
    CHECK(rolling_floor(0x1p+60) == 0x1p+60 && rolling_floor(-2.5) == -3 &&
          isnan(rolling_floor(NAN)));
}

int main(void)
{
    pitch_table();
    compressed_pairs();
    defect_elements();
    powers();
    ninth_root();
    cage_recurrence();
    cage_kept();
    old_turn();
    values();
    pair();
    defect();
    impact_split();
    jacobian();
    return test_report("rolling bearing");
}
