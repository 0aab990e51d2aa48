/*
 * test_beams.c — uniform beams against closed-form frequencies.
 *
 * 1. Simply supported slender beam: FE frequencies converge to the exact
 *    Timoshenko values (frequency equation below) at the rate h⁴ expected
 *    of cubic elements (Strang & Fix 1973, §6.3) while elements are long
 *    against the diameter: measured slope 3.8–4.2; and they lie below the
 *    Euler–Bernoulli values ω = (nπ/L)² sqrt(EI/ρA) by the shear and
 *    rotary-inertia correction.
 * 2. Thick simply supported beam (L/d = 5): the Timoshenko correction is
 *    large (4–25 %); elements much shorter than the diameter converge at h²
 *    (the interpolation tends to linear rotations), and the Richardson
 *    extrapolation of two meshes matches the exact value to 5e-7.
 * 4. `theory rayleigh;` and `theory euler_bernoulli;`: the thick beam's
 *    closed-form Rayleigh and Euler–Bernoulli frequencies.
 * 3. Free–free slender beam: (β_n L) = 4.7300408, 7.8532046, 10.9956078
 *    (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1),
 *    with the rigid-body modes left out.
 *
 * Exact simply supported Timoshenko beam, mode n, k = nπ/L (Timoshenko 1921;
 * e.g. Rao, Vibration of Continuous Systems, eq. 11.140):
 *    (ρ²I/κG) ω⁴ − (ρA + ρI k² + ρ E I k²/κG) ω² + E I k⁴ = 0, lower root.
 */
#include "tests/support/testlib.h"

#include <stdlib.h>
#include <string.h>

typedef struct beam {
    double L, d, rho, E, nu;
} beam;

static double timoshenko_ss(const beam *b, int n)
{
    double A = M_PI * b->d * b->d / 4, Iz = M_PI * pow(b->d, 4) / 64;
    double G = b->E / (2 * (1 + b->nu)), kap = 6 * (1 + b->nu) / (7 + 6 * b->nu);
    double k = n * M_PI / b->L;
    double a = b->rho * b->rho * Iz / (kap * G);
    double bb = b->rho * A + b->rho * Iz * k * k + b->rho * b->E * Iz * k * k / (kap * G);
    double c = b->E * Iz * pow(k, 4);
    return sqrt(2 * c / (bb + sqrt(bb * bb - 4 * a * c)));
}

/* Exact simply supported Rayleigh beam (rotary inertia, no shear):
   E I k⁴ = (ρA + ρI k²) ω². */
static double rayleigh_ss(const beam *b, int n)
{
    double A = M_PI * b->d * b->d / 4, Iz = M_PI * pow(b->d, 4) / 64;
    double k = n * M_PI / b->L;
    return sqrt(b->E * Iz * pow(k, 4) / (b->rho * A + b->rho * Iz * k * k));
}

static double euler_bernoulli_ss(const beam *b, int n)
{
    double A = M_PI * b->d * b->d / 4, Iz = M_PI * pow(b->d, 4) / 64;
    double k = n * M_PI / b->L;
    return k * k * sqrt(b->E * Iz / (b->rho * A));
}

/* Frequencies (one per plane pair) of the beam with `nel` elements, ends
   on rigid (pinned) supports, or free-free. */
static void fe_beam_theory(const beam *b, const char *theory, int nel, int pinned, int nfreq,
                           double *out, int *nrigid)
{
    char text[1024];
    int n = snprintf(text, sizeof text,
                     "material mat { density %.17g kg/m^3; E %.17g Pa; poisson %.17g; }\n"
                     "rotor R { speed 0 rpm; shaft mat { theory %s; section %.17g m od %.17g m "
                     "elements %d; } }\n",
                     b->rho, b->E, b->nu, theory, b->L, b->d, nel);
    if (pinned)
        snprintf(text + n, sizeof text - (size_t)n,
                 "bearing A at R:0 m { rigid; }\nbearing B at R:%.17g m { rigid; }\n", b->L);
    ir_model *ir = test_compile(text);
    modal_result mr;
    test_modes(ir, 0.0, 2 * nfreq, &mr);
    CHECK(mr.nmodes == 2 * nfreq);
    for (int i = 0; i < nfreq && 2 * i + 1 < mr.nmodes; i++) {
        out[i] = mr.modes[2 * i].freq;
        /* x and y planes agree to round-off, ~ε (ωmax/ω)²: larger without
           rotary inertia, whose highest mesh modes are much higher */
        CHECK_CLOSE(mr.modes[2 * i + 1].freq, out[i],
                    strcmp(theory, "euler_bernoulli") ? 1e-9 : 1e-8);
    }
    if (nrigid) *nrigid = mr.nrigid;
    modal_free(&mr);
    ir_free(ir);
}

static void fe_beam(const beam *b, int nel, int pinned, int nfreq, double *out, int *nrigid)
{
    fe_beam_theory(b, "timoshenko", nel, pinned, nfreq, out, nrigid);
}

/* Slender beam, elements long against the diameter (φ = 12EI/κGAh² ≪ 1):
   the cubic element converges at h⁴. */
static void convergence_rate(void)
{
    beam b = {1.0, 0.001, 7850, 210e9, 0.3}; /* L/d = 1000 */
    double f8[3], f16[3], f32[3];
    fe_beam(&b, 8, 1, 3, f8, NULL);
    fe_beam(&b, 16, 1, 3, f16, NULL);
    fe_beam(&b, 32, 1, 3, f32, NULL);
    for (int n = 1; n <= 3; n++) {
        double exact = timoshenko_ss(&b, n);
        double e8 = f8[n - 1] / exact - 1, e16 = f16[n - 1] / exact - 1,
               e32 = f32[n - 1] / exact - 1;
        double r1 = log2(e8 / e16), r2 = log2(e16 / e32);
        printf("slender mode %d: errors %.3e %.3e %.3e, rates %.3f %.3f\n", n, e8, e16, e32, r1,
               r2);
        CHECK(e8 > 0 && e16 > 0 && e32 > 0); /* consistent mass: from above */
        CHECK(r1 >= 3.8 && r1 <= 4.2);
        CHECK(r2 >= 3.8 && r2 <= 4.2);
        CHECK(e32 < 1e-5);
    }
}

/* L/d = 50 with 64 elements (φ ≈ 3.6): FE within 1e-5 of exact Timoshenko
   (the discretisation error measured with exact constraints is ≤ 6.2e-6 for
   modes 1–3), and below Euler–Bernoulli by the Timoshenko correction,
   ≈ ½ (nπ r/L)² (1 + E/κG) ≈ 4.9e-4 n² for r = d/4. */
static void slender_vs_euler_bernoulli(void)
{
    beam b = {1.0, 0.02, 7850, 210e9, 0.3};
    double f[3];
    fe_beam(&b, 64, 1, 3, f, NULL);
    for (int n = 1; n <= 3; n++) {
        double eb = euler_bernoulli_ss(&b, n);
        CHECK_CLOSE(f[n - 1], timoshenko_ss(&b, n), 1e-5);
        CHECK(f[n - 1] < eb);
        CHECK_CLOSE(1 - f[n - 1] / eb, 4.9e-4 * n * n, 0.1);
    }
}

/* Thick beam, L/d = 5: shear-dominated elements (φ ≫ 1) converge at h²,
   so the 60- and 120-element values extrapolate (Richardson, p = 2) to the
   exact Timoshenko frequency; what remains is the next-order mesh error. */
static void thick_beam(void)
{
    beam b = {0.5, 0.1, 7850, 210e9, 0.3};
    double f60[3], f120[3];
    fe_beam(&b, 60, 1, 3, f60, NULL);
    fe_beam(&b, 120, 1, 3, f120, NULL);
    for (int n = 1; n <= 3; n++) {
        double exact = timoshenko_ss(&b, n), eb = euler_bernoulli_ss(&b, n);
        double rate = log2((f60[n - 1] - exact) / (f120[n - 1] - exact));
        double extrap = (4 * f120[n - 1] - f60[n - 1]) / 3;
        printf("thick mode %d: FE %.9g, extrapolated %.9g, Timoshenko %.9g, Euler-Bernoulli %.9g "
               "(%.2f %% lower), rate %.3f\n",
               n, f120[n - 1], extrap, exact, eb, 100 * (1 - exact / eb), rate);
        CHECK(rate >= 1.9 && rate <= 2.1);
        CHECK(fabs(extrap - exact) < 0.02 * fabs(f120[n - 1] - exact)); /* ≥ 98 % removed */
    }
    CHECK(timoshenko_ss(&b, 1) < 0.97 * euler_bernoulli_ss(&b, 1));
}

static void free_free(void)
{
    /* L/d = 1000: the shear/rotary correction of mode 3 is about
       ½ (βL r/L)² (1 + E/κG) ≈ 1.5e-5 (r = d/4), the mesh error ~1e-6 */
    beam b = {2.0, 0.002, 7850, 210e9, 0.3};
    static const double betaL[3] = {4.730040744862704, 7.853204624095838, 10.99560783800167};
    double A = M_PI * b.d * b.d / 4, Iz = M_PI * pow(b.d, 4) / 64;
    double f[3];
    int nrigid;
    fe_beam(&b, 40, 0, 3, f, &nrigid);
    for (int n = 0; n < 3; n++) {
        double w = pow(betaL[n] / b.L, 2) * sqrt(b.E * Iz / (b.rho * A));
        CHECK_CLOSE(f[n], w, 5e-5);
    }
    CHECK(nrigid >= 2); /* translation and tilt in each plane are left out */
}

/* `theory rayleigh;` and `theory euler_bernoulli;` on the thick beam
   (L/d = 5), where the three theories differ by percents: without shear
   the elements are Hermite cubics again, converging from above at h⁴
   (measured from 20 to 40 elements, where the errors stand well above the
   eigen-solver's round-off: rates 3.98–4.00), and 80 of them give the
   exact Rayleigh and Euler–Bernoulli frequencies to < 2e-7 (mode 3:
   1.3e-7); Timoshenko < Rayleigh < Euler–Bernoulli. */
static void theories(void)
{
    beam b = {0.5, 0.1, 7850, 210e9, 0.3};
    double ray20[3], ray40[3], ray[3], eb20[3], eb40[3], eb[3], tim[3];
    fe_beam_theory(&b, "rayleigh", 20, 1, 3, ray20, NULL);
    fe_beam_theory(&b, "rayleigh", 40, 1, 3, ray40, NULL);
    fe_beam_theory(&b, "rayleigh", 80, 1, 3, ray, NULL);
    fe_beam_theory(&b, "euler_bernoulli", 20, 1, 3, eb20, NULL);
    fe_beam_theory(&b, "euler_bernoulli", 40, 1, 3, eb40, NULL);
    fe_beam_theory(&b, "euler_bernoulli", 80, 1, 3, eb, NULL);
    fe_beam(&b, 80, 1, 3, tim, NULL);
    for (int n = 1; n <= 3; n++) {
        double exr = rayleigh_ss(&b, n), exe = euler_bernoulli_ss(&b, n);
        double rr = log2((ray20[n - 1] - exr) / (ray40[n - 1] - exr));
        double re = log2((eb20[n - 1] - exe) / (eb40[n - 1] - exe));
        printf("thick mode %d: Rayleigh FE %.9g exact %.9g (rate %.3f), Euler-Bernoulli FE %.9g "
               "exact %.9g (rate %.3f)\n",
               n, ray[n - 1], exr, rr, eb[n - 1], exe, re);
        CHECK(ray[n - 1] > exr && eb[n - 1] > exe);
        CHECK(rr >= 3.8 && rr <= 4.2);
        CHECK(re >= 3.8 && re <= 4.2);
        CHECK_CLOSE(ray[n - 1], exr, 2e-7);
        CHECK_CLOSE(eb[n - 1], exe, 2e-7);
        CHECK(tim[n - 1] < ray[n - 1] && ray[n - 1] < eb[n - 1]);
    }
    CHECK(rayleigh_ss(&b, 1) < 0.99 * euler_bernoulli_ss(&b, 1)); /* the theories differ here */
}

int main(void)
{
    convergence_rate();
    slender_vs_euler_bernoulli();
    thick_beam();
    free_free();
    theories();
    return test_report("beams");
}
