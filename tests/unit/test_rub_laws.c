/*
 * test_rub_laws.c — the contact laws of runtime/laws/rub.h against hand
 * calculations (docs/physics.md §9):
 *
 *   hertz   F = K pⁿ (1 + 3/2 α ṗ)           (Hunt–Crossley)
 *   impact  F = K pᵉ + c_max S(p/d) ṗ,  S(u) = u²(3 − 2u)  (IMPACT)
 *
 * at several states each: inside the clearance, on its boundary, in
 * contact, separating fast enough that the law would pull (it must not),
 * the friction direction for both spins, a local stator's sector (inside,
 * outside, across 360°), and every Jacobian against central differences.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/rub.h"

#include <string.h>

/* The kernels with the motion spelled out. */
static int casing_at(const double *p, const double *q, const double *v, double omega, double *f,
                     double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega};
    return rub_casing_force(p, &mo, f, J, Jv, NULL, out);
}

static int torsion_at(const double *p, const double *q, const double *v, double omega, double *f,
                      double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega};
    return rub_torsion_force(p, &mo, f, J, Jv, NULL, out);
}

/* clearance 0.1 mm, K, μ 0.1, c, R 50 mm, centred stator, v_ε 1 mm/s */
static void params(double *p, int law, double K, double n, double c, double alpha, double depth)
{
    memset(p, 0, RUB_NPARAM * sizeof *p);
    p[0] = 1e-4, p[1] = K, p[2] = 0.1, p[3] = c, p[4] = 0.05, p[7] = 1e-3;
    p[8] = law, p[9] = n, p[10] = alpha, p[11] = depth;
}

static void hertz_values(void)
{
    double p[RUB_NPARAM], f[2], J[4], Jv[4], out[RUB_NOUT];
    params(p, RUB_HERTZ, 1e9, 1.5, 0, 0.16, 0);
    double v0[2] = {0, 0}, v[2] = {0.01, 0};
    /* inside, and on the boundary: no force */
    double in[2] = {0.9e-4, 0}, at[2] = {1e-4, 0};
    CHECK(rub_contact(p, in, v, 100, f, J, Jv, out) == 0 && f[0] == 0 && f[1] == 0);
    CHECK(rub_contact(p, at, v, 100, f, J, Jv, out) == 0 && f[0] == 0);
    /* p = 10 um along +x, approaching at 10 mm/s:
       F = 1e9 (1e-5)^1.5 (1 + 1.5·0.16·0.01) = 31.6227766 · 1.0024 = 31.69867126 N */
    double q[2] = {1.1e-4, 0};
    CHECK(rub_contact(p, q, v, 100, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 31.69867126, 1e-9);
    CHECK_CLOSE(f[0], -31.69867126, 1e-9);
    /* spin Ω = +100 rad/s: surface speed +5 m/s along t = (0, 1), friction −μF t */
    CHECK_CLOSE(f[1], -3.169867126, 1e-9);
    CHECK_CLOSE(out[3], -0.1 * 31.69867126 * 0.05, 1e-9); /* torque opposes the spin */
    CHECK(rub_contact(p, q, v, -100, f, J, Jv, out) == 1);
    CHECK_CLOSE(f[1], 3.169867126, 1e-9); /* the other spin: the other way */
    /* at rest, no dissipation term: F = 31.6227766 N */
    CHECK(rub_contact(p, q, v0, 100, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 31.6227766017, 1e-10);
    /* separating at 10 m/s: 1 + 1.5·0.16·(−10) < 0, the contact does not pull */
    double away[2] = {-10, 0};
    rub_contact(p, q, away, 100, f, J, Jv, out);
    CHECK(out[0] == 0 && f[0] == 0 && f[1] == 0);
    /* along 45°: the force is along −n */
    double q45[2] = {1.1e-4 / sqrt(2), 1.1e-4 / sqrt(2)};
    CHECK(rub_contact(p, q45, v0, 0, f, J, Jv, out) == 1);
    CHECK_CLOSE(f[0], -31.6227766017 / sqrt(2), 1e-9);
    CHECK_CLOSE(f[1], -31.6227766017 / sqrt(2), 1e-9);
}

static void impact_values(void)
{
    double p[RUB_NPARAM], f[2], J[4], Jv[4], out[RUB_NOUT];
    /* K 1e9 N/m^1.5, e 1.5, c_max 100 N s/m reached at d = 10 um */
    params(p, RUB_IMPACT, 1e9, 1.5, 100, 0, 1e-5);
    double v[2] = {0.01, 0};
    /* p = 5 um: u = 1/2, S = 1/4 (3 − 1) = 1/2, c = 50 N s/m:
       F = 1e9 (5e-6)^1.5 + 50 · 0.01 = 11.18033989 + 0.5 = 11.68033989 N */
    double q[2] = {1.05e-4, 0};
    CHECK(rub_contact(p, q, v, 0, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 11.68033989, 1e-9);
    /* p = 20 um, beyond d: full damping: F = 1e9 (2e-5)^1.5 + 100 · 0.01 = 89.4427191 + 1 */
    double q2[2] = {1.2e-4, 0};
    CHECK(rub_contact(p, q2, v, 0, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 90.4427191, 1e-9);
    /* p = 1 nm: hardly any damping yet (S = 3e-4 − 2e-6) */
    double q3[2] = {1.00001e-4, 0};
    CHECK(rub_contact(p, q3, v, 0, f, J, Jv, out) == 1);
    CHECK_CLOSE(out[0], 1e9 * pow(1e-9, 1.5) + 100 * (3e-8 - 2e-12) * 0.01, 1e-6);
}

static void sector_values(void)
{
    double p[RUB_NPARAM], f[2], J[4], Jv[4], out[RUB_NOUT], v[2] = {0, 0};
    params(p, RUB_LINEAR, 1e7, 0, 0, 0, 0);
    p[12] = 350 * M_PI / 180, p[13] = 40 * M_PI / 180; /* 350° .. 390°: across +x */
    double angles[] = {0, 20, 29.9, 30.1, 180, 351, 349};
    int want[] = {1, 1, 1, 0, 0, 1, 0};
    for (int i = 0; i < 7; i++) {
        double a = angles[i] * M_PI / 180, q[2] = {2e-4 * cos(a), 2e-4 * sin(a)};
        int c = rub_contact(p, q, v, 0, f, J, Jv, out);
        CHECK(c == want[i]);
        if (c) CHECK_CLOSE(out[0], 1e7 * 1e-4, 1e-12); /* the ring's law inside the sector */
    }
}

/* Jacobians of every law against central differences. */
static void jacobians(void)
{
    double p[RUB_NPARAM];
    struct {
        int law;
        double K, n, c, alpha, depth;
    } cases[] = {{RUB_LINEAR, 1e7, 0, 300, 0, 0},
                 {RUB_HERTZ, 1e9, 1.5, 0, 0.16, 0},
                 {RUB_HERTZ, 3e8, 1.111, 0, 0.5, 0},
                 {RUB_IMPACT, 1e9, 1.5, 100, 0, 1e-5},
                 {RUB_IMPACT, 1e9, 2.0, 100, 0, 5e-5}};
    double states[3][4] = {{1.1e-4, 2e-5, 0.01, -0.02},
                           {-0.5e-4, 1.0e-4, 0.03, 0.01},
                           {1.04e-4, -1e-5, -0.001, 0.002}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        params(p, cases[k].law, cases[k].K, cases[k].n, cases[k].c, cases[k].alpha, cases[k].depth);
        for (int s = 0; s < 3; s++) {
            double q[2] = {states[s][0], states[s][1]}, v[2] = {states[s][2], states[s][3]};
            double f[2], J[4], Jv[4], out[RUB_NOUT];
            CHECK(rub_contact(p, q, v, 80, f, J, Jv, out) == 1);
            double worst = 0, scale = fabs(f[0]) + fabs(f[1]);
            for (int j = 0; j < 4; j++) {
                double x[4] = {q[0], q[1], v[0], v[1]}, h = j < 2 ? 1e-10 : 1e-7, fp[2], fm[2],
                       t1[4], t2[4], o[RUB_NOUT];
                x[j] += h;
                rub_contact(p, x, x + 2, 80, fp, t1, t2, o);
                x[j] -= 2 * h;
                rub_contact(p, x, x + 2, 80, fm, t1, t2, o);
                for (int i = 0; i < 2; i++) {
                    double fd = (fp[i] - fm[i]) / (2 * h),
                           an = j < 2 ? J[2 * i + j] : Jv[2 * i + j - 2];
                    double unit =
                        j < 2 ? scale / 1e-5 : scale / 0.01; /* force per typical change */
                    worst = fmax(worst, fabs(fd - an) / unit);
                }
            }
            CHECK(worst < 1e-6);
            if (worst >= 1e-6)
                printf("law %d state %d: Jacobian off by %.3g\n", cases[k].law, s, worst);
        }
    }
}

/* The casing rub: the ring law on the relative motion, −f on the casing,
   and its 4×4 Jacobian against central differences. */
static void casing(void)
{
    double p[RUB_NPARAM];
    params(p, RUB_HERTZ, 1e9, 1.5, 0, 0.16, 0);
    double q[4] = {1.3e-4, 0.2e-4, 0.1e-4, -0.05e-4}, v[4] = {0.01, -0.02, 0.003, 0.001};
    double f[4], J[16], Jv[16], out[RUB_NOUT], f1[2], J1[4], Jv1[4], o1[RUB_NOUT];
    double dq[2] = {q[0] - q[2], q[1] - q[3]}, dv[2] = {v[0] - v[2], v[1] - v[3]};
    CHECK(casing_at(p, q, v, 80, f, J, Jv, out) == 1);
    rub_contact(p, dq, dv, 80, f1, J1, Jv1, o1);
    CHECK(f[0] == f1[0] && f[1] == f1[1] && f[2] == -f1[0] && f[3] == -f1[1]);
    double worst = 0;
    for (int j = 0; j < 8; j++) {
        double x[8] = {q[0], q[1], q[2], q[3], v[0], v[1], v[2], v[3]}, h = j < 4 ? 1e-10 : 1e-7;
        double fp[4], fm[4], t1[16], t2[16], o[RUB_NOUT];
        x[j] += h;
        casing_at(p, x, x + 4, 80, fp, t1, t2, o);
        x[j] -= 2 * h;
        casing_at(p, x, x + 4, 80, fm, t1, t2, o);
        for (int i = 0; i < 4; i++) {
            double fd = (fp[i] - fm[i]) / (2 * h), an = j < 4 ? J[4 * i + j] : Jv[4 * i + j - 4];
            double unit = (fabs(f[0]) + fabs(f[1])) / (j < 4 ? 1e-5 : 0.01);
            worst = fmax(worst, fabs(fd - an) / unit);
        }
    }
    CHECK(worst < 1e-6);
}

/* With torsion DOFs (rub_torsion_force): the same force as the plain rub at
   the spin Ω + φ̇, the torque R (n × f) = −μ F_n s R (hand: the friction
   force μ F_n at the radius R = 50 mm, against the rotation), and its
   Jacobians against central differences, at a low sliding speed so that
   s = tanh(v_rel/v_ε) is not saturated and ∂/∂φ̇ matters. */
static void torsion(void)
{
    double p[RUB_NPARAM];
    params(p, RUB_LINEAR, 1e7, 1, 200, 0, 0);
    double q[3] = {0.8e-4, 0.9e-4, 0.3}, v[3] = {0.002, -0.001, 0.004};
    double f[3], J[9], Jv[9], out[RUB_NOUT], f1[2], J1[4], Jv1[4], o1[RUB_NOUT];
    double w = 0.01; /* v_rel = (w + φ̇) R + t·v ≈ 1e-3 m/s, of order v_ε */
    CHECK(torsion_at(p, q, v, w, f, J, Jv, out) == 1);
    rub_contact(p, q, v, w + v[2], f1, J1, Jv1, o1);
    CHECK(f[0] == f1[0] && f[1] == f1[1]);
    CHECK_CLOSE(f[2], -o1[1] * 0.05, 1e-12);
    double r = hypot(q[0], q[1]), n[2] = {q[0] / r, q[1] / r};
    CHECK_CLOSE(f[2], 0.05 * (n[0] * f[1] - n[1] * f[0]), 1e-12);
    double worst = 0;
    for (int j = 0; j < 6; j++) {
        double x[6] = {q[0], q[1], q[2], v[0], v[1], v[2]}, h = j < 3 ? 1e-11 : 1e-8;
        double fp[3], fm[3], t1[9], t2[9], o[RUB_NOUT];
        x[j] += h;
        torsion_at(p, x, x + 3, w, fp, t1, t2, o);
        x[j] -= 2 * h;
        torsion_at(p, x, x + 3, w, fm, t1, t2, o);
        for (int i = 0; i < 3; i++) {
            double fd = (fp[i] - fm[i]) / (2 * h), an = j < 3 ? J[3 * i + j] : Jv[3 * i + j - 3];
            double unit = (fabs(f[0]) + fabs(f[1])) * (i == 2 ? 0.05 : 1) / (j < 3 ? 1e-5 : 1e-3);
            worst = fmax(worst, fabs(fd - an) / unit);
        }
    }
    printf("rub torque %.6g N m (mu F_n s R %.6g); Jacobian error %.2g\n", f[2], -o1[1] * 0.05,
           worst);
    CHECK(worst < 1e-6);
}

int main(void)
{
    torsion();
    hertz_values();
    casing();
    impact_values();
    sector_values();
    jacobians();
    return test_report("rub laws");
}
