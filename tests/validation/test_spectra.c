/*
 * test_spectra.c — the `spectrum` and `waterfall` analyses against the
 * analytic response of a rigid Jeffcott rotor.
 *
 * The rotor: 10 kg on two bearings of 5e5 N/m and 100 N·s/m at ±100 mm,
 * unbalance m·e = 200 g·mm at its centre of mass.  Translation and tilt do
 * not couple, so the centre moves as one degree of freedom per direction,
 *     m ẍ + c ẋ + k x = F(t),  m = 10 kg, k = 1e6 N/m, c = 200 N·s/m,
 * natural frequency sqrt(k/m) = 316.23 rad/s, damping ratio 0.0316.
 *
 * 1. spectrum at 2000 rpm (Ω = 209.44 rad/s), with a harmonic force of 5 N
 *    at 40.9 Hz (ω = 256.98 rad/s, half a bin off the grid) along x.  Steady amplitudes:
 *      unbalance  m e Ω² / sqrt((k − mΩ²)² + (cΩ)²)
 *                 = 2e-4·43865 / sqrt(561350² + 41888²) = 1.5585e-5 m (x and y)
 *      force      F / sqrt((k − mω²)² + (cω)²)
 *                 = 5 / sqrt(339610² + 51396²) = 1.4557e-5 m (x only)
 *    (computed in the test from these formulas).  The unbalance line lies on
 *    the bin of order 1 exactly (64 whole revolutions); the force line falls
 *    between bins, where the flat-top window reads within 0.11 %; Newmark at
 *    128 steps a revolution shifts frequencies by (ωh)²/12 = 2.9e-4, which the
 *    force's amplification, d ln A / d ln ω = 2(ω/ω_n)² / (1 − (ω/ω_n)²) = 3.4,
 *    turns into 0.1 % (the reason the force is not put nearer resonance).
 *    Tolerance 0.5 %, as the time-domain/frequency-domain test.
 * 2. waterfall of a slow run-up 0 → 2400 rpm over 12 s: at each segment's
 *    centre the ramp gives the speed 200 rpm/s · t, and the 1X order track
 *    equals the steady unbalance amplitude at that speed within 2 % (a
 *    segment of 0.5 s sweeps 100 rpm, 1.7 Hz, which the flat-top lobe
 *    holds within 1 %; the amplitude's curvature over the segment adds
 *    < 0.5 % below 2300 rpm).
 */
#include "tests/support/testlib.h"

#include "runtime/steady_spectrum.h"
#include "runtime/waterfall.h"

#include <stdlib.h>
#include <string.h>

static const char *rotor_text =
    "rigid JR { speed %s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2; cg 0 mm;\n"
    "  unbalance 200 g*mm at 0 deg; station A at -100 mm; station B at 100 mm;\n"
    "  station C at 0 mm; }\n"
    "bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }\n"
    "bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }\n"
    "%s\n";

static const double m = 10, k = 1e6, c = 200, me = 2e-4;

static double sdof_amplitude(double force, double w)
{
    return force / hypot(k - m * w * w, c * w);
}

static ir_model *compile(const char *speed, const char *rest)
{
    char text[2048];
    snprintf(text, sizeof text, rotor_text, speed, rest);
    ir_model *ir = test_compile(text);
    if (!ir) abort();
    return ir;
}

static void steady_spectrum(void)
{
    ir_model *ir = compile("2000 rpm", "force F at JR.C { amplitude 5 N; frequency 40.9 Hz; "
                                       "direction x; }\n"
                                       "analysis spectrum { settle 200 rev; keep 64 rev; "
                                       "steps_per_rev 128; record JR.C; }");
    ssp_result r;
    char err[256];
    CHECK(ssp_compute(ir, &ir->analyses[0], &r, err, sizeof err) == 0);
    double W = 2000 * M_PI / 30, w = 2 * M_PI * 40.9;
    double ub = sdof_amplitude(me * W * W, W), fo = sdof_amplitude(5, w);
    printf("unbalance line: x %.6e m, y %.6e m at %.6f Hz (analytic %.6e m at %.6f Hz)\n",
           r.peaks[0][0].amplitude, r.peaks[1][0].amplitude, r.peaks[1][0].freq_hz, ub,
           W / (2 * M_PI));
    CHECK(r.nsig == 2);
    /* x: the unbalance line (the larger) and the force line */
    CHECK(r.npeaks[0] >= 2);
    const ssp_line *lu = &r.peaks[0][0], *lf = &r.peaks[0][1];
    printf("force line: %.6e m at %.4f Hz (analytic %.6e m at 40.9 Hz)\n", lf->amplitude,
           lf->freq_hz, fo);
    CHECK_CLOSE(lu->amplitude, ub, 0.005);
    CHECK_NEAR(lu->freq_hz, W / (2 * M_PI), 1e-9);
    CHECK_CLOSE(lf->amplitude, fo, 0.005);
    CHECK(fabs(lf->freq_hz - 40.9) <= 0.5 * r.df);
    /* y: only the unbalance, on the bin of order 1 (64 revolutions: bin 64) */
    CHECK(r.npeaks[1] == 1);
    CHECK_CLOSE(r.peaks[1][0].amplitude, ub, 0.005);
    CHECK_NEAR(r.peaks[1][0].freq_hz / r.df, 64.0, 1e-9);
    CHECK_CLOSE(r.df, W / (2 * M_PI) / 64, 1e-12);
    /* the orbit of y alone is a sinusoid of that amplitude */
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < r.rec.n; i++) lo = fmin(lo, r.rec.y[0][i]), hi = fmax(hi, r.rec.y[0][i]);
    CHECK_CLOSE(0.5 * (hi - lo), ub, 0.005);
    ssp_result_free(&r);
    ir_free(ir);
    /* fmax cuts the bins at that frequency (in Hz): 40 Hz / 0.5208 Hz = bin 76 */
    ir = compile("2000 rpm", "analysis spectrum { settle 50 rev; keep 64 rev; steps_per_rev 128; "
                             "record JR.C; fmax 40 Hz; }");
    CHECK(ssp_compute(ir, &ir->analyses[0], &r, err, sizeof err) == 0);
    CHECK((r.nbins - 1) * r.df <= 40 && r.nbins * r.df > 40);
    ssp_result_free(&r);
    ir_free(ir);
}

static void runup_waterfall(void)
{
    ir_model *ir = compile("ramp 0 rpm .. 2400 rpm over 12 s",
                           "analysis waterfall { duration 12 s; step 100 us; every 2; "
                           "record JR.C; segment 0.5 s; hop 0.25 s; window flattop; }");
    wf_result r;
    char err[256];
    CHECK(wf_compute(ir, &ir->analyses[0], 0, &r, err, sizeof err) == 0);
    CHECK(r.seglen == 2500 && r.hop == 1250);
    /* (12 s − 0.5 s) / 0.25 s + 1 = 47 segments */
    CHECK(r.nseg == 47);
    double worst = 0;
    int checked = 0;
    for (int g = 0; g < r.nseg; g++) {
        double t = r.t_mid[g], W = r.speed[g];
        CHECK_CLOSE(W, 200 * t * M_PI / 30, 1e-9);
        if (t < 3 || W * 30 / M_PI > 2300) continue; /* start-up transient; near the end */
        double a = wf_order_amplitude(&r, 0, g, 0, 1.0), want = sdof_amplitude(me * W * W, W);
        worst = fmax(worst, fabs(a / want - 1));
        checked++;
    }
    printf("1X track: %d segments from 600 to 2300 rpm, largest deviation %.3f %%\n", checked,
           worst * 100);
    CHECK(checked >= 30);
    CHECK(worst < 0.02);
    wf_result_free(&r);
    ir_free(ir);
}

int main(void)
{
    steady_spectrum();
    runup_waterfall();
    return test_report("validation_spectra");
}
