/*
 * test_gyroscopic.c — speed-dependent whirl frequencies against analytic ones.
 *
 * 1. Rigid rotor (mass m, diametral Id, polar Ip) on two equal isotropic
 *    bearings k at ±a from its centre of mass: translation and tilt
 *    decouple (Friswell et al. 2010, §3.5, eq. 3.47).  Tilting whirl:
 *        Id ω² ∓ Ip Ω ω − 2 k a² = 0,
 *    forward  ω = ( Ip Ω + sqrt(Ip²Ω² + 8 Id k a²)) / (2 Id),
 *    backward ω = (−Ip Ω + sqrt(Ip²Ω² + 8 Id k a²)) / (2 Id);
 *    translation ω = sqrt(2k/m) at every speed.
 * 2. Spinning simply supported Timoshenko shaft: with the polar inertia
 *    ρJ = 2ρI per length, whirl at k = nπ/L satisfies
 *        (κGA k² − ρA ω²)(EI k² + κGA − ρI ω² ± ρJ Ω ω) − (κGA k)² = 0
 *    (+ for forward whirl; the gyroscopic moment stiffens forward whirl),
 *    solved here by Newton's method; the FE gyroscopic matrix must match.
 * 3. A counter-rotating rotor (negative speed): forward whirl follows its spin.
 */
#include "tests/support/testlib.h"

#include <stdlib.h>

static const char *rigid_text =
    "rigid R { speed 0 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  station A at 0 mm; station B at 400 mm; }\n"
    "bearing BA at R.A { k 1e6 N/m; }\n"
    "bearing BB at R.B { k 1e6 N/m; }\n";

static void rigid_rotor(void)
{
    const double m = 10, Id = 0.5, Ip = 0.2, k = 1e6, a = 0.2;
    ir_model *ir = test_compile(rigid_text);
    static const double speeds[] = {100.0, 500.0, 1000.0, 3000.0, -800.0};
    for (int s = 0; s < 5; s++) {
        double W = speeds[s], Wa = fabs(W);
        double root = sqrt(Ip * Ip * Wa * Wa + 8 * Id * k * a * a);
        double fw = (Ip * Wa + root) / (2 * Id), bw = (-Ip * Wa + root) / (2 * Id);
        double tr = sqrt(2 * k / m);
        modal_result mr;
        test_modes(ir, W, 4, &mr);
        CHECK(mr.nmodes == 4);
        /* find the modes by whirl and frequency */
        int got_fw = 0, got_bw = 0, got_tr = 0;
        for (int i = 0; i < mr.nmodes; i++) {
            const modal_mode *md = &mr.modes[i];
            if (fabs(md->freq - tr) < 1e-9 * tr)
                got_tr++;
            else if (fabs(md->freq - fw) < 1e-9 * fw)
                got_fw += md->whirl == WHIRL_FORWARD;
            else if (fabs(md->freq - bw) < 1e-9 * bw)
                got_bw += md->whirl == WHIRL_BACKWARD;
            else
                fprintf(stderr, "speed %g: unexpected mode at %.10g rad/s\n", W, md->freq);
        }
        CHECK(got_tr == 2);
        CHECK(got_fw == 1);
        CHECK(got_bw == 1);
        modal_free(&mr);
    }
    ir_free(ir);
}

/* Residual of the spinning-shaft whirl equation and its ω-derivative. */
static double whirl_residual(double w, double W, double k, double sgn, const double *p, double *dr)
{
    double rhoA = p[0], rhoI = p[1], EI = p[2], kGA = p[3], rhoJ = 2 * rhoI;
    double a = kGA * k * k - rhoA * w * w, da = -2 * rhoA * w;
    double b = EI * k * k + kGA - rhoI * w * w + sgn * rhoJ * W * w,
           db = -2 * rhoI * w + sgn * rhoJ * W;
    *dr = da * b + a * db;
    return a * b - kGA * kGA * k * k;
}

static double shaft_whirl(double w0, double W, double k, double sgn, const double *p)
{
    double w = w0;
    for (int i = 0; i < 100; i++) {
        double dr, r = whirl_residual(w, W, k, sgn, p, &dr);
        double step = r / dr;
        w -= step;
        if (fabs(step) < 1e-14 * w) break;
    }
    return w;
}

/* FE whirl frequencies (backward, forward) of the first mode at speed W. */
static void fe_shaft(int nel, double W, double *bw, double *fw, double *rest)
{
    char text[512];
    snprintf(text, sizeof text,
             "material mat { density 7850 kg/m^3; E 210 GPa; poisson 0.3; }\n"
             "rotor R { speed 0 rpm; shaft mat { section 600 mm od 60 mm elements %d; } }\n"
             "bearing A at R:0 mm { rigid; }\nbearing B at R:600 mm { rigid; }\n",
             nel);
    ir_model *ir = test_compile(text);
    modal_result m0, mr;
    test_modes(ir, 0.0, 2, &m0);
    test_modes(ir, W, 2, &mr);
    CHECK(mr.modes[0].whirl == WHIRL_BACKWARD);
    CHECK(mr.modes[1].whirl == WHIRL_FORWARD);
    *bw = mr.modes[0].freq;
    *fw = mr.modes[1].freq;
    *rest = m0.modes[0].freq;
    modal_free(&m0);
    modal_free(&mr);
    ir_free(ir);
}

/* L/d = 10 with 40 and 80 elements: shear-dominated (φ ≈ 35, 140), so the
   mesh error falls as h² and two meshes extrapolate (Richardson, p = 2). */
static void spinning_shaft(void)
{
    const double L = 0.6, d = 0.06, rho = 7850, E = 210e9, nu = 0.3, W = 3000.0;
    double A = M_PI * d * d / 4, Iz = M_PI * pow(d, 4) / 64, G = E / (2 * (1 + nu));
    double kap = 6 * (1 + nu) / (7 + 6 * nu);
    double p[4] = {rho * A, rho * Iz, E * Iz, kap * G * A};
    double k = M_PI / L;
    double rest = shaft_whirl(2000.0, 0.0, k, 1.0, p);
    double fw = shaft_whirl(rest, W, k, 1.0, p), bw = shaft_whirl(rest, W, k, -1.0, p);
    double bw1, fw1, r1, bw2, fw2, r2;
    fe_shaft(40, W, &bw1, &fw1, &r1);
    fe_shaft(80, W, &bw2, &fw2, &r2);
    double rate = log2((r1 - rest) / (r2 - rest));
    printf("spinning shaft at %g rad/s: exact forward %.10g, backward %.10g (rest %.10g); "
           "FE rate %.3f\n",
           W, fw, bw, rest, rate);
    CHECK(rate >= 1.9 && rate <= 2.1);
    CHECK(fw > rest && bw < rest);
    CHECK_CLOSE((4 * bw2 - bw1) / 3, bw, 1e-7);
    CHECK_CLOSE((4 * fw2 - fw1) / 3, fw, 1e-7);
    CHECK_CLOSE((4 * r2 - r1) / 3, rest, 1e-7);
}

int main(void)
{
    rigid_rotor();
    spinning_shaft();
    return test_report("gyroscopic");
}
