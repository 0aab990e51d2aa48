/*
 * test_journal.c — the plain journal bearing kernel (runtime/laws/journal.h)
 * against the closed-form short-bearing (Ocvirk) forces of a journal at
 * rest in its bearing, spinning at Ω, at eccentricity ε (Ocvirk, NACA TN
 * 2808, 1952; Hamrock, Schmid & Jacobson, *Fundamentals of Fluid Film
 * Lubrication*, 2004, the short-width journal bearing):
 *
 *   π film:  F_r = −(μ Ω R L³ / c²) ε² / (1 − ε²)²         (along the offset)
 *            F_t =  (μ Ω R L³ / c²) π ε / (4 (1 − ε²)^{3/2})  (across it, ahead)
 *   so the load it carries, W = (μ Ω R L³ / (4 c²)) ε √(16 ε² + π² (1 − ε²)) / (1 − ε²)²,
 *   at the attitude tan φ = π √(1 − ε²) / (4 ε);
 *   full film: F_r = 0, F_t twice the π film's;
 *
 * at ε = 0.1, 0.5, 0.8, along +x and rotated by 130°.  Also: without spin
 * the journal is the squeeze-film damper of runtime/laws/sfd.h; a spinning
 * journal that whirls at Ω/2 with the spin carries nothing (the film only
 * moves with it); and the Jacobians against central differences.
 */
#include "tests/support/testlib.h"

#include "runtime/laws/journal.h"

#include <string.h>

static int journal_at(const double *p, const double *q, const double *v, double omega, double *f,
                      double *J, double *Jv, double *out)
{
    law_motion mo = {.q = q, .v = v, .omega = omega};
    return journal_force(p, &mo, f, J, Jv, NULL, out);
}

/* c 0.1 mm, D 80 mm, L 20 mm, μ 0.015 Pa s, centred bearing */
static void params(double *p, int film)
{
    memset(p, 0, JOURNAL_NPARAM * sizeof *p);
    p[JOURNAL_CLEARANCE] = 1e-4, p[JOURNAL_DIAMETER] = 0.08, p[JOURNAL_LENGTH] = 0.02;
    p[JOURNAL_VISCOSITY] = 0.015, p[JOURNAL_FILM] = film;
}

static void ocvirk(void)
{
    double p[JOURNAL_NPARAM], f[2], J[4], Jv[4], out[JOURNAL_NOUT], v[2] = {0, 0};
    double c = 1e-4, W = 400, K = 0.015 * 0.04 * 0.02 * 0.02 * 0.02, eps[] = {0.1, 0.5, 0.8};
    double tol[] = {1e-12, 1e-10, 1e-8}; /* quadrature error grows with the film's peak */
    for (int film = 0; film < 2; film++) {
        params(p, film);
        for (int i = 0; i < 3; i++) {
            double e = eps[i], s = K * W / (c * c);
            double fr = film ? 0 : -s * e * e / ((1 - e * e) * (1 - e * e));
            double ft = s * M_PI * e / (4 * pow(1 - e * e, 1.5)) * (film ? 2 : 1);
            for (int rot = 0; rot < 2; rot++) {
                double a = rot ? 130 * M_PI / 180 : 0, q[2] = {e * c * cos(a), e * c * sin(a)};
                CHECK(journal_at(p, q, v, W, f, J, Jv, out) == 1);
                if (film)
                    CHECK(fabs(out[2]) < 1e-9 * fabs(ft));
                else
                    CHECK_CLOSE(out[2], fr, tol[i]);
                CHECK_CLOSE(out[3], ft, tol[i]);
                CHECK_CLOSE(out[4], e, 1e-12);
                if (!film && !rot) { /* the load and its attitude */
                    double load = K * W / (4 * c * c) * e *
                                  sqrt(16 * e * e + M_PI * M_PI * (1 - e * e)) /
                                  ((1 - e * e) * (1 - e * e));
                    CHECK_CLOSE(hypot(f[0], f[1]), load, tol[i]);
                    CHECK_CLOSE(atan2(out[3], -out[2]), atan(M_PI * sqrt(1 - e * e) / (4 * e)),
                                tol[i]);
                }
                if (i == 1 && !rot && !film)
                    printf("eps 0.5: F_r %.6g N (closed form %.6g), F_t %.6g N (%.6g)\n", out[2],
                           fr, out[3], ft);
            }
        }
    }
}

/* Without spin, the squeeze-film damper's force (with no centring spring);
   with spin, a whirl at Ω/2 that keeps the film's shape carries nothing. */
static void relations(void)
{
    double p[JOURNAL_NPARAM], s[SFD_NPARAM], f[2], g[2], J[4], Jv[4], out[JOURNAL_NOUT];
    params(p, 0);
    memset(s, 0, sizeof s);
    s[SFD_CLEARANCE] = p[JOURNAL_CLEARANCE], s[SFD_RADIUS] = 0.5 * p[JOURNAL_DIAMETER];
    s[SFD_LENGTH] = p[JOURNAL_LENGTH], s[SFD_VISCOSITY] = p[JOURNAL_VISCOSITY];
    double q[2] = {3e-5, -4e-5}, v[2] = {0.01, 0.004};
    law_motion mo = {.q = q, .v = v};
    journal_at(p, q, v, 0, f, J, Jv, out);
    sfd_force(s, &mo, g, J, Jv, NULL, out);
    CHECK_CLOSE(f[0], g[0], 1e-15);
    CHECK_CLOSE(f[1], g[1], 1e-15);
    double W = 300, vw[2] = {-0.5 * W * q[1], 0.5 * W * q[0]}; /* (Ω/2) ẑ × d */
    journal_at(p, q, vw, W, f, J, Jv, out);
    CHECK(f[0] == 0 && f[1] == 0);
}

/* Jacobians against central differences of the kernel's own force. */
static void jacobians(void)
{
    double p[JOURNAL_NPARAM], f[2], J[4], Jv[4], out[JOURNAL_NOUT];
    const double states[][5] = {{3e-5, -4e-5, 0.002, 0.001, 300},
                                {-6e-5, 2e-5, 0, 0, 500},
                                {1e-5, 7e-5, -0.01, 0.003, 200}};
    for (int film = 0; film < 2; film++) {
        params(p, film);
        for (size_t k = 0; k < sizeof states / sizeof states[0]; k++) {
            const double *st = states[k];
            journal_at(p, st, st + 2, st[4], f, J, Jv, out);
            for (int j = 0; j < 4; j++) {
                double x[4] = {st[0], st[1], st[2], st[3]}, h = j < 2 ? 1e-10 : 1e-7;
                double fp[2], fm[2], t1[4], t2[4], o[JOURNAL_NOUT];
                x[j] += h;
                journal_at(p, x, x + 2, st[4], fp, t1, t2, o);
                x[j] -= 2 * h;
                journal_at(p, x, x + 2, st[4], fm, t1, t2, o);
                for (int i = 0; i < 2; i++) {
                    double fd = (fp[i] - fm[i]) / (2 * h),
                           an = j < 2 ? J[2 * i + j] : Jv[2 * i + j - 2];
                    double scale = j < 2 ? fabs(J[0]) + fabs(J[3]) : fabs(Jv[0]) + fabs(Jv[3]);
                    CHECK_NEAR(an, fd, 1e-5 * scale);
                }
            }
        }
    }
}

/* The film model ends at ε = 0.99: inside it the kernel says 1; past it
   LAW_BEYOND, with the force of the journal held at 0.99 on its line. */
static void limit(void)
{
    double p[JOURNAL_NPARAM], f[2], g[2], J[4], Jv[4], out[JOURNAL_NOUT], v[2] = {0, 0};
    params(p, 0);
    double c = p[JOURNAL_CLEARANCE], a = 0.7, W = 400;
    double q98[2] = {0.98 * c * cos(a), 0.98 * c * sin(a)};
    double q99[2] = {0.99 * c * cos(a), 0.99 * c * sin(a)};
    double q12[2] = {1.2 * c * cos(a), 1.2 * c * sin(a)};
    CHECK(journal_at(p, q98, v, W, f, J, Jv, out) == 1);
    journal_at(p, q99, v, W, g, J, Jv, out);
    CHECK(journal_at(p, q12, v, W, f, J, Jv, out) == LAW_BEYOND);
    CHECK_CLOSE(f[0], g[0], 1e-12);
    CHECK_CLOSE(f[1], g[1], 1e-12);
    CHECK_CLOSE(out[4], 0.99, 1e-12);
}

int main(void)
{
    ocvirk();
    relations();
    jacobians();
    limit();
    return test_report("journal");
}
