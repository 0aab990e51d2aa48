/*
 * test_settled.c — steady means steady: a lightly damped linear rotor whose
 * free vibration has not died out is never classified (least of all
 * "chaotic"); it is "not settled", with the decay time constant, and once
 * settled it is period-1.
 *
 * Model: a rigid rotor (m = 10 kg) on two bearings of k = 5e5 N/m and
 * c = 3 N·s/m, no rub: linear.  Its translation mode has
 * ω_n = sqrt(2k/m) = 316.2 rad/s and ζ = 2c/(2 m ω_n) = 9.5e-4, so its free
 * vibration, started by the unbalance force switched on at t = 0, decays
 * with time constant τ = 1/(ζ ω_n) = 2 m/(2c) = 3.33 s (exactly m/c for
 * translation: the damping force 2c ẋ on the mass m).  At 250 rad/s one
 * revolution is 25.1 ms: 40 revolutions of settling leave e^{−1.0/3.33} =
 * 74 % of it, and over 64 kept revolutions it shrinks by a further 38 %.
 * The once-per-revolution points spiral in towards the synchronous orbit
 * (the free vibration at ω_d ≠ Ω), which the classifier, handed them as if
 * steady, calls chaotic.  The windows' spreads shrink monotonically: "not
 * settled", with τ measured from them (within 10 %: the tilting modes
 * decay too, faster).  With 2000 revolutions of settling (50 s, 15 τ) the
 * free vibration is e^{−15} = 3e-7 of the orbit: period-1.
 */
#include "tests/support/testlib.h"

#include "compiler/front.h"
#include "runtime/sweep.h"

#include <string.h>

static ir_model *compile(int settle)
{
    char text[1024];
    snprintf(text, sizeof text,
             "rigid JR { speed 250 rad/s; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;\n"
             "  unbalance 200 g*mm; station A at -100 mm; station B at 100 mm; station C at 0 "
             "mm; }\n"
             "bearing BA at JR.A { k 5e5 N/m; c 3 N*s/m; }\n"
             "bearing BB at JR.B { k 5e5 N/m; c 3 N*s/m; }\n"
             "analysis sweep { vary JR.speed over 240 rad/s .. 260 rad/s step 10 rad/s;\n"
             "  settle %d rev; keep 64 rev; steps_per_rev 64;\n"
             "  measure rms(JR.C), poincare(JR.C); }\n",
             settle);
    return test_compile(text);
}

int main(void)
{
    const double m = 10, c = 3, tau = m / c; /* m ẍ + 2c ẋ + 2k x = 0: τ = 2m/(2c) */
    ir_model *ir = compile(40);
    CHECK(ir != NULL);
    if (!ir) return test_report("settled");
    double v[8], px[64], py[64];
    cls_result cls;
    char err[256] = "";
    CHECK(sw_point(ir, &ir->analyses[0], v, px, py, &cls, err, sizeof err) == 0);
    printf("settle 40 rev: %s, measure %g; %s\n", cls_name(cls.kind), cls.measure, err);
    CHECK(cls.kind != CLS_CHAOTIC);
    CHECK(cls.kind == CLS_UNSETTLED);
    CHECK(v[1] == -3);
    CHECK(strstr(err, "not settled after") != NULL);
    CHECK_CLOSE(cls.measure, tau, 0.1);
    ir_free(ir);

    ir = compile(2000);
    CHECK(ir != NULL);
    if (!ir) return test_report("settled");
    CHECK(sw_point(ir, &ir->analyses[0], v, px, py, &cls, err, sizeof err) == 0);
    printf("settle 2000 rev: %s %d\n", cls_name(cls.kind), cls.period);
    CHECK(cls.kind == CLS_PERIODIC && cls.period == 1);
    ir_free(ir);
    return test_report("settled");
}
