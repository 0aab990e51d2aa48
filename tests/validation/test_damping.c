/*
 * test_damping.c — Rayleigh (proportional) damping, `damping rayleigh α, β;`,
 * against independent numbers.
 *
 * 1. A uniform simply supported beam (L/d = 50, 64 Timoshenko elements)
 *    whose material carries C = α M + β K.  Proportional damping leaves the
 *    undamped modes as they are, and each mode's damping ratio is exactly
 *        ζ_n = α/(2ω_n) + β ω_n/2
 *    (Rayleigh, The Theory of Sound, 1877, §97; Chopra, Dynamics of
 *    Structures, §11.4.1: Rayleigh damping).  At zero
 *    speed this holds to round-off against the FE model's own undamped
 *    ω_n, and to the mesh error (≤ 6.2e-6, test_beams.c) against the
 *    closed-form Timoshenko ω_n, for modes 1–3.  The same damping given at
 *    the rotor level gives the same ratios; a section's own
 *    `damping rayleigh 0 s^-1, 0 s` overrides its material's.
 * 2. Rotor-level damping on a Jeffcott rotor: a point mass m at midspan of
 *    a massless shaft on pinned supports, k from beam theory (1/k = L³/48EI
 *    + L/4κGA).  The shaft's DOFs carry no mass, so condensing them to the
 *    mass is exact and the unbalance response is the single-DOF one,
 *        |X| = m_u e Ω² / |k (1 + iΩβ) − m Ω² + iΩ α m|,
 *    at Ω = ω_n = sqrt(k/m): |X| = m_u e ω_n / (α m + β k) = (m_u e/m)/(2ζ).
 * 3. Free decay in the time domain: a rigid rotor (m = 10 kg on two springs
 *    of 5e5 N/m) with rotor-level α, released from x0, decays with
 *    ζ = α/(2ω); the logarithmic decrement between successive peaks is
 *    δ = 2πζ/√(1 − ζ²) (the peaks of e^{−ζωt} cos(ω_d t − φ) are exactly
 *    one damped period apart).  Measured over 10 periods with Newmark
 *    (average acceleration, 200 steps a period: its period and damping
 *    errors are O((ωh)²) ≈ 1e-4), RK4 and DP5(4) (dense output).
 */
#include "tests/support/testlib.h"

#include "runtime/integ.h"
#include "runtime/unbalance.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>

static const double L = 1.0, D = 0.02, RHO = 7850, E = 210e9, NU = 0.3;
static const double ALPHA = 5.0, BETA = 2e-5; /* 1/s, s */

/* Exact simply supported Timoshenko beam, mode n (as in test_beams.c). */
static double timoshenko_ss(int n)
{
    double A = M_PI * D * D / 4, Iz = M_PI * pow(D, 4) / 64;
    double G = E / (2 * (1 + NU)), kap = 6 * (1 + NU) / (7 + 6 * NU);
    double k = n * M_PI / L;
    double a = RHO * RHO * Iz / (kap * G);
    double bb = RHO * A + RHO * Iz * k * k + RHO * E * Iz * k * k / (kap * G);
    double c = E * Iz * pow(k, 4);
    return sqrt(2 * c / (bb + sqrt(bb * bb - 4 * a * c)));
}

/* Modes of the pinned beam; mat, sec, rot: the damping statements of the
   material, the section (a pair) and the rotor ("" for none). */
static void beam_modes(const char *mat, const char *sec, const char *rot, modal_result *mr)
{
    char text[1024];
    snprintf(text, sizeof text,
             "material mat { density %.17g kg/m^3; E %.17g Pa; poisson %.17g; %s }\n"
             "rotor R { speed 0 rpm; shaft mat { section %.17g m od %.17g m elements 64 %s; }\n"
             "  %s }\n"
             "bearing A at R:0 m { rigid; }\nbearing B at R:%.17g m { rigid; }\n",
             RHO, E, NU, mat, L, D, sec, rot, L);
    ir_model *ir = test_compile(text);
    test_modes(ir, 0.0, 6, mr);
    ir_free(ir);
}

static void beam_ratios(void)
{
    modal_result bare, mat, rot, off;
    beam_modes("", "", "", &bare);
    beam_modes("damping rayleigh 5 s^-1, 2e-5 s;", "", "", &mat);
    beam_modes("", "", "damping rayleigh 5 s^-1, 2e-5 s;", &rot);
    beam_modes("damping rayleigh 5 s^-1, 2e-5 s;", "damping rayleigh 0 s^-1, 0 s", "", &off);
    CHECK(bare.nmodes == 6 && mat.nmodes == 6 && rot.nmodes == 6 && off.nmodes == 6);
    for (int n = 1; n <= 3 && mat.nmodes == 6; n++) {
        const modal_mode *b = &bare.modes[2 * n - 1], *m = &mat.modes[2 * n - 1];
        double w = b->freq, exact = timoshenko_ss(n);
        double zeta = ALPHA / (2 * w) + BETA * w / 2;
        double zeta_exact = ALPHA / (2 * exact) + BETA * exact / 2;
        printf("mode %d: omega %.6f rad/s (exact %.6f), zeta %.9f, alpha/2w + beta w/2 = %.9f "
               "(exact omega: %.9f)\n",
               n, w, exact, m->zeta, zeta, zeta_exact);
        CHECK_CLOSE(m->wn, w, 1e-9); /* proportional damping keeps the undamped ω_n */
        CHECK_CLOSE(m->zeta, zeta, 1e-9);
        CHECK_CLOSE(m->zeta, zeta_exact, 1e-5);
        CHECK_CLOSE(m->freq, w * sqrt(1 - zeta * zeta), 1e-9);
        CHECK_CLOSE(mat.modes[2 * n - 2].zeta, zeta, 1e-9); /* the other plane */
        CHECK_CLOSE(rot.modes[2 * n - 1].zeta, m->zeta, 1e-12);
        CHECK(bare.modes[2 * n - 1].zeta < 1e-12);
        CHECK(fabs(off.modes[2 * n - 1].zeta) < 1e-12);
    }
    modal_free(&bare);
    modal_free(&mat);
    modal_free(&rot);
    modal_free(&off);
}

static void jeffcott_unbalance(void)
{
    const double d = 0.010, m = 1.0, ue = 1e-5, a = 3.0, b = 4e-5; /* m, kg, kg·m, 1/s, s */
    const char *text = "material steel { density 0 kg/m^3; E 211 GPa; poisson 0.3; }\n"
                       "rotor R { speed 0 rpm; damping rayleigh 3 s^-1, 4e-5 s;\n"
                       "  shaft steel { section 500 mm od 10 mm elements 6; }\n"
                       "  mass D at 250 mm { mass 1 kg; unbalance 10 g*mm; } }\n"
                       "bearing A at R:0 mm { rigid; }\nbearing B at R:500 mm { rigid; }\n";
    ir_model *ir = test_compile(text);
    double Ls = 0.5, Es = 211e9, G = Es / 2.6, Iz = M_PI * pow(d, 4) / 64, A = M_PI * d * d / 4;
    double kappa = 6 * 1.3 / (7 + 6 * 0.3);
    double k = 1.0 / (Ls * Ls * Ls / (48 * Es * Iz) + Ls / (4 * kappa * G * A));
    double wn = sqrt(k / m);
    ts_system sys;
    char err[256];
    CHECK(ts_build(ir, &sys, err, sizeof err) == 0);
    double complex *X = calloc((size_t)sys.n, sizeof *X);
    int dx = ir->nodes[ir->disks[0].node].dof[IR_UX], dy = ir->nodes[ir->disks[0].node].dof[IR_UY];
    static const double ratios[] = {0.5, 0.9, 1.0, 1.1, 2.0};
    for (int i = 0; i < 5; i++) {
        double W = ratios[i] * wn, speeds[1] = {W};
        CHECK(ub_response(&sys, speeds, 0, X) == 0);
        double want = ue * W * W / cabs(k * (1 + I * W * b) - m * W * W + I * W * a * m);
        printf("unbalance at %.2f wn: |X| %.9e m, single DOF %.9e m\n", ratios[i], cabs(X[dx]),
               want);
        CHECK_CLOSE(cabs(X[dx]), want, 1e-9);
        CHECK_CLOSE(cabs(X[dy]), want, 1e-9); /* a circular orbit */
        if (i == 2) CHECK_CLOSE(cabs(X[dx]), ue * wn / (a * m + b * k), 1e-9);
    }
    free(X);
    ts_free(&sys);
    ir_free(ir);
}

/* The rotor of tests/validation/test_integrators.c with rotor-level α. */
static const char *decay_model =
    "rigid R { speed 0 rpm; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
    "  damping rayleigh 12.649110640673518 s^-1, 0 s;\n"
    "  station A at -100 mm; station B at 100 mm; }\n"
    "bearing BA at R.A { k 5e5 N/m; }\nbearing BB at R.B { k 5e5 N/m; }\n";

/* Logarithmic decrement from the peaks of x over uniform samples: the
   first and the eleventh peak (each refined by a parabola through three
   samples). */
static double decrement(const double *x, int n)
{
    double peak[11];
    int np = 0;
    for (int i = 1; i + 1 < n && np < 11; i++) {
        if (!(x[i] > x[i - 1] && x[i] >= x[i + 1])) continue;
        double a = x[i - 1], b = x[i], c = x[i + 1], den = a - 2 * b + c;
        double s = 0.5 * (a - c) / den;
        peak[np++] = b - 0.25 * (a - c) * s;
    }
    CHECK(np == 11);
    return np == 11 ? log(peak[0] / peak[10]) / 10 : NAN;
}

static void free_decay(void)
{
    ir_model *ir = test_compile(decay_model);
    ts_system sys;
    char err[256];
    CHECK(ts_build(ir, &sys, err, sizeof err) == 0);
    const double m = 10, k = 1e6, x0 = 1e-3, alpha = 12.649110640673518;
    double w = sqrt(k / m), zeta = alpha / (2 * w), T = 2 * M_PI / w;
    double want = 2 * M_PI * zeta / sqrt(1 - zeta * zeta);
    int dx = ir->nodes[0].dof[IR_UX], nsamp = 200 * 12;
    double q0[4] = {0}, h = T / 200, *x = calloc((size_t)nsamp, sizeof *x);
    q0[dx] = x0;
    for (int method = 0; method < 3; method++) {
        integ g;
        integ_settings st = {
            method == 0 ? IR_NEWMARK : method == 1 ? IR_RK4 : IR_DP54, h, 0.25, 0.5, 1e-9, 1e-15};
        CHECK(integ_init(&g, &sys, &st, q0, NULL, 0.0, err, sizeof err) == 0);
        x[0] = x0;
        int failed = 0;
        for (int i = 1; i < nsamp && !failed; i++) {
            double t = i * h;
            while (!failed && integ_time(&g) < t - 1e-12 * T)
                failed = integ_step(&g, t, err, sizeof err) != 0;
            integ_sample(&g, t);
            x[i] = g.qs[dx];
        }
        CHECK(!failed);
        double got = decrement(x, nsamp);
        printf(
            "free decay, %s: log decrement %.9f, 2 pi zeta/sqrt(1 - zeta^2) = %.9f (zeta %.4f)\n",
            ir_method_name(st.method), got, want, zeta);
        CHECK_CLOSE(got, want, method == 0 ? 1e-3 : 1e-6);
        integ_free(&g);
    }
    free(x);
    ts_free(&sys);
    ir_free(ir);
}

/* With `dofs all;` the torsion and axial bars carry (2b.1) too: the
   free–free torsional and axial modes of the pinned beam (ω = nπ/L √(G/ρ),
   nπ/L √(E/ρ)) have ζ = α/(2ω) + βω/2 against their own |λ|. */
static void bar_ratios(void)
{
    char text[1024];
    snprintf(text, sizeof text,
             "dofs all;\nmaterial mat { density %.17g kg/m^3; E %.17g Pa; poisson %.17g;\n"
             "  damping rayleigh 5 s^-1, 2e-5 s; }\n"
             "rotor R { speed 0 rpm; shaft mat { section %.17g m od %.17g m elements 16; } }\n"
             "bearing A at R:0 m { rigid; }\nbearing B at R:%.17g m { rigid; }\n",
             RHO, E, NU, L, D, L);
    ir_model *ir = test_compile(text);
    modal_result mr;
    test_modes(ir, 0.0, 40, &mr);
    int nbar = 0;
    for (int k = 0; k < mr.nmodes; k++) {
        const modal_mode *md = &mr.modes[k];
        if (md->whirl != WHIRL_NONLATERAL) continue;
        nbar++;
        CHECK_CLOSE(md->zeta, ALPHA / (2 * md->wn) + BETA * md->wn / 2, 1e-9);
        if (nbar == 1) /* the first torsional mode, nearly the exact bar's */
            CHECK_CLOSE(md->wn, M_PI / L * sqrt(E / (2 * (1 + NU)) / RHO), 2e-2);
    }
    printf("bars: %d torsional and axial modes with zeta = alpha/2w + beta w/2\n", nbar);
    CHECK(nbar >= 2);
    modal_free(&mr);
    ir_free(ir);
}

/* Newmark free decay of the pinned beam of (1) with material damping,
   released in its first mode's shape: proportional damping keeps it in
   that mode, so the midspan decays with ζ₁ = α/(2ω₁) + βω₁/2 (ω₁ the
   mesh's).  Both α and β act in the time integration. */
static void beam_decay(void)
{
    char text[1024];
    snprintf(text, sizeof text,
             "material mat { density %.17g kg/m^3; E %.17g Pa; poisson %.17g;\n"
             "  damping rayleigh 5 s^-1, 2e-5 s; }\n"
             "rotor R { speed 0 rpm; shaft mat { section %.17g m od %.17g m elements 16; } }\n"
             "bearing A at R:0 m { rigid; }\nbearing B at R:%.17g m { rigid; }\n",
             RHO, E, NU, L, D, L);
    ir_model *ir = test_compile(text);
    modal_result mr;
    test_modes(ir, 0.0, 2, &mr);
    ts_system sys;
    char err[256];
    CHECK(ts_build(ir, &sys, err, sizeof err) == 0);
    int n = sys.n, mid = -1;
    for (int i = 0; i < ir->nnodes; i++)
        if (fabs(ir->nodes[i].z - 0.5 * L) < 1e-9) mid = i;
    double *q0 = calloc((size_t)n, sizeof *q0);
    for (int i = 0; i < n; i++) q0[i] = 1e-3 * creal(mr.modes[0].phi[i]);
    int dx = ir->nodes[mid].dof[IR_UX], dy = ir->nodes[mid].dof[IR_UY];
    int d = fabs(q0[dx]) >= fabs(q0[dy]) ? dx : dy;
    double w = mr.modes[0].wn, zeta = ALPHA / (2 * w) + BETA * w / 2, T = 2 * M_PI / w;
    double want = 2 * M_PI * zeta / sqrt(1 - zeta * zeta), h = T / 200;
    int nsamp = 200 * 12, failed = 0;
    double *x = calloc((size_t)nsamp, sizeof *x);
    integ g;
    integ_settings st = {IR_NEWMARK, h, 0.25, 0.5, 0, 0};
    CHECK(integ_init(&g, &sys, &st, q0, NULL, 0.0, err, sizeof err) == 0);
    x[0] = q0[d];
    for (int i = 1; i < nsamp && !failed; i++) {
        failed = integ_step(&g, i * h, err, sizeof err) != 0;
        integ_sample(&g, integ_time(&g));
        x[i] = g.qs[d];
    }
    CHECK(!failed);
    double got = decrement(x, nsamp);
    printf("beam free decay, newmark: log decrement %.9f, 2 pi zeta/sqrt(1 - zeta^2) = %.9f "
           "(zeta %.6f)\n",
           got, want, zeta);
    CHECK_CLOSE(got, want, 1e-3);
    integ_free(&g);
    free(x);
    free(q0);
    ts_free(&sys);
    modal_free(&mr);
    ir_free(ir);
}

/* At speed, gyroscopic coupling turns the overdamped high modes of β
   damping into slowly turning pairs with ζ ≈ 1; they are not modes of the
   table (docs/physics.md §4).  The rotor of models/damped_rotor.rotor at
   6000 rpm: its first modes are its bending modes, as at rest (913 rad/s
   backward, 927 forward), not ζ = 1 pairs below 8 Hz. */
static void overdamped_left_out(void)
{
    const char *text =
        "material steel { density 7850 kg/m^3; E 210 GPa; poisson 0.3; damping rayleigh 0 s^-1, "
        "2e-5 s; }\n"
        "rotor R { speed 6000 rpm; damping rayleigh 1 s^-1, 0 s;\n"
        "  shaft steel { section 600 mm od 40 mm elements 8;\n"
        "    section 100 mm od 40 mm elements 2 damping rayleigh 4 s^-1, 1e-4 s; }\n"
        "  disk D1 at 200 mm { od 160 mm; width 20 mm; material steel; }\n"
        "  disk D2 at 700 mm { od 120 mm; width 20 mm; material steel; } }\n"
        "bearing B1 at R:0 mm { k 2e7 N/m; }\nbearing B2 at R:600 mm { k 2e7 N/m; }\n";
    ir_model *ir = test_compile(text);
    modal_result rest, run;
    test_modes(ir, 0.0, 6, &rest);
    test_modes(ir, 6000 * M_PI / 30, 6, &run);
    CHECK(run.nmodes == 6 && run.nreal > 0);
    for (int k = 0; k < run.nmodes; k++) CHECK(run.modes[k].zeta < 0.05);
    printf("damped rotor at 6000 rpm: first modes %.4f, %.4f rad/s (at rest %.4f); %d "
           "non-oscillating left out\n",
           run.modes[0].freq, run.modes[1].freq, rest.modes[0].freq, run.nreal);
    CHECK_CLOSE(run.modes[0].freq, rest.modes[0].freq, 0.02);
    modal_free(&rest);
    modal_free(&run);
    ir_free(ir);
}

int main(void)
{
    beam_ratios();
    jeffcott_unbalance();
    free_decay();
    bar_ratios();
    beam_decay();
    overdamped_left_out();
    return test_report("validation_damping");
}
