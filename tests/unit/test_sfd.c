/*
 * test_sfd.c — the squeeze-film damper kernel (runtime/laws/sfd.h)
 * against the closed-form short-bearing forces of a circular centred orbit
 * (journal at eccentricity e = εc, whirling at ω; Vance, *Rotordynamics of
 * Turbomachinery*, 1988, §6; San Andrés' notes on SFDs):
 *
 *   π film:   F_r = −(μ R L³ ω / c²) 2ε² / (1 − ε²)²,
 *             F_t = −(μ R L³ ω / c²) π ε / (2 (1 − ε²)^{3/2})
 *   full film: F_r = 0, F_t twice the π film's,
 *
 * at ε = 0.1, 0.5, 0.8, 0.9, along +x and rotated by 130°; the centring
 * spring; a journal at rest (no film force); and the Jacobians against
 * central differences.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/sfd.h"

/* The kernel with the motion spelled out. */
static int sfd_at(const double *p, const double *q, const double *v, double omega, double *f,
                  double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega};
    return sfd_force(p, &mo, f, J, Jv, NULL, out);
}

#include <string.h>

/* c 0.2 mm, R 50 mm, L 20 mm, μ 0.02 Pa s, no spring */
static void params(double *p, int film, double ks)
{
    memset(p, 0, SFD_NPARAM * sizeof *p);
    p[0] = 2e-4, p[1] = 0.05, p[2] = 0.02, p[3] = 0.02, p[4] = ks, p[8] = film;
}

static void circular_orbits(void)
{
    double p[SFD_NPARAM], f[2], J[4], Jv[4], out[SFD_NOUT];
    double c = 2e-4, w = 500, K = 0.02 * 0.05 * 0.02 * 0.02 * 0.02, eps[] = {0.1, 0.5, 0.8, 0.9};
    double tol[] = {1e-12, 1e-10, 1e-8, 2e-6}; /* quadrature error grows with the film's peak */
    for (int film = 0; film < 2; film++) {
        params(p, film, 0);
        for (int i = 0; i < 4; i++) {
            double e = eps[i], s = K * w / (c * c);
            double fr = film ? 0 : -s * 2 * e * e / ((1 - e * e) * (1 - e * e));
            double ft = -s * M_PI * e / (2 * pow(1 - e * e, 1.5)) * (film ? 2 : 1);
            for (int rot = 0; rot < 2; rot++) {
                double a = rot ? 130 * M_PI / 180 : 0, ca = cos(a), sa = sin(a);
                double q[2] = {e * c * ca, e * c * sa}, v[2] = {-e * c * w * sa, e * c * w * ca};
                CHECK(sfd_at(p, q, v, 0, f, J, Jv, out) == 1);
                if (film)
                    CHECK(fabs(out[2]) < 1e-9 * fabs(ft));
                else
                    CHECK_CLOSE(out[2], fr, tol[i]);
                CHECK_CLOSE(out[3], ft, tol[i]); /* against the whirl (counter-clockwise) */
                CHECK_CLOSE(out[4], e, 1e-12);
                if (i == 1 && rot == 0 && film == 0)
                    printf("eps 0.5: F_r %.6g N (closed form %.6g), F_t %.6g N (%.6g)\n", out[2],
                           fr, out[3], ft);
            }
        }
    }
    /* at rest in the π film: no force, and the centring spring alone */
    params(p, SFD_PI, 5e5);
    double q[2] = {1e-4, -5e-5}, v0[2] = {0, 0};
    sfd_at(p, q, v0, 0, f, J, Jv, out);
    CHECK_CLOSE(f[0], -50, 1e-12);
    CHECK_CLOSE(f[1], 25, 1e-12);
}

static void jacobians(void)
{
    double p[SFD_NPARAM];
    double states[3][4] = {
        {5e-5, 2e-5, 0.02, -0.05}, {-1.2e-4, 0.6e-4, -0.01, -0.03}, {1e-6, 1.5e-4, 0.04, 0.001}};
    for (int film = 0; film < 2; film++) {
        params(p, film, 3e5);
        p[5] = 40;
        for (int s = 0; s < 3; s++) {
            double q[2] = {states[s][0], states[s][1]}, v[2] = {states[s][2], states[s][3]};
            double f[2], J[4], Jv[4], out[SFD_NOUT];
            sfd_at(p, q, v, 0, f, J, Jv, out);
            double worst = 0;
            for (int j = 0; j < 4; j++) {
                double x[4] = {q[0], q[1], v[0], v[1]}, h = j < 2 ? 1e-10 : 1e-7, fp[2], fm[2],
                       t1[4], t2[4], o[SFD_NOUT];
                x[j] += h;
                sfd_at(p, x, x + 2, 0, fp, t1, t2, o);
                x[j] -= 2 * h;
                sfd_at(p, x, x + 2, 0, fm, t1, t2, o);
                double an_scale = 0;
                for (int i = 0; i < 2; i++)
                    an_scale = fmax(an_scale, fabs(j < 2 ? J[2 * i + j] : Jv[2 * i + j - 2]));
                for (int i = 0; i < 2; i++) {
                    double fd = (fp[i] - fm[i]) / (2 * h),
                           an = j < 2 ? J[2 * i + j] : Jv[2 * i + j - 2];
                    worst = fmax(worst, fabs(fd - an) / an_scale);
                }
            }
            if (worst >= 1e-5) printf("film %d state %d: Jacobian off by %.3g\n", film, s, worst);
            CHECK(worst < 1e-5);
        }
    }
}

int main(void)
{
    circular_orbits();
    jacobians();
    return test_report("squeeze-film damper");
}
