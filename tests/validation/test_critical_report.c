/*
 * test_critical_report.c — critical speeds reported as API 684 asks:
 * forward and backward crossings labelled, whether the rotor's unbalance
 * excites them, heavily damped modes apart, and the separation margin from
 * a declared operating range beside the margin API 684 requires.
 *
 * Model: a rigid rotor (m = 10 kg, I_d = 0.5, I_p = 0.2 kg·m²) on two
 * 1 MN/m springs at ±a = ±0.2 m from its centre of mass, with a little
 * damping.  Its tilting modes obey I_d ω² ∓ I_p Ω ω = 2 k a² (Friswell et
 * al. §3.6), so the 1X line Ω = ω crosses the forward one at
 * ω_f = sqrt(2ka²/(I_d − I_p)) = 516.40 rad/s and the backward one at
 * ω_b = sqrt(2ka²/(I_d + I_p)) = 338.06 rad/s; the translation mode, not
 * gyroscopic, at sqrt(2k/m) = 447.21 rad/s.  The damping c = 20 N·s/m per
 * bearing shifts them by ζ² ≈ 1e-5 (checked to 1e-3).
 *
 * Asked for 2X as well (`orders 1, 2;`), the backward tilting mode meets
 * the 2X line ω = 2Ω where ω²(I_d + I_p/2) = 2ka²: ω = sqrt(8e4/0.6) =
 * 365.15 rad/s at Ω = 182.57 rad/s; not excited by unbalance (not
 * synchronous).
 *
 * Operating range 6000 .. 7000 rpm (628.3 .. 733.0 rad/s): every critical
 * lies below it, so SM = (N_min − N_c)/N_min and API 684 requires
 * min(16, 17 (1 − 1/(AF − 1.5))) % with AF = 1/(2ζ).
 */
#include "tests/support/testlib.h"

#include "runtime/api684.h"
#include "runtime/campbell.h"

#include <stdlib.h>

static const char text[] =
    "rigid R { speed 0 rpm; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  unbalance 10 g*mm; operating 6000 rpm .. 7000 rpm;\n"
    "  station A at 0 mm; station B at 400 mm; }\n"
    "bearing BA at R.A { k 1e6 N/m; c 20 N*s/m; }\n"
    "bearing BB at R.B { k 1e6 N/m; c 20 N*s/m; }\n"
    "analysis campbell { speeds 0 rpm .. 6000 rpm step 500 rpm; modes 4; }\n";

static void api_rules(void)
{
    /* API 684: AF < 2.5 needs no margin; AF = 10 below the range:
       17 (1 − 1/8.5) = 15.0 %; AF = 100: min(16, 16.83) = 16 %; above the
       range, AF = 10: min(26, 10 + 15.0) = 25.0 %; AF = 100: 26 % */
    CHECK(api684_required_margin(2.4, 0) == 0.0);
    CHECK_CLOSE(api684_required_margin(10, 0), 17 * (1 - 1 / 8.5), 1e-12);
    CHECK_CLOSE(api684_required_margin(100, 0), 16.0, 1e-12);
    CHECK_CLOSE(api684_required_margin(10, 1), 10 + 17 * (1 - 1 / 8.5), 1e-12);
    CHECK_CLOSE(api684_required_margin(100, 1), 26.0, 1e-12);
    int above;
    CHECK_CLOSE(api684_margin(9000, 10000, 12000, &above), 10.0, 1e-12);
    CHECK(!above);
    CHECK_CLOSE(api684_margin(-13200, 10000, 12000, &above), 10.0, 1e-12);
    CHECK(above);
    CHECK(api684_margin(11000, 10000, 12000, &above) < 0); /* inside */
    CHECK_CLOSE(api684_af_of_zeta(0.05), 10.0, 1e-12);
}

static const cb_critical *find(const cb_result *cb, double freq)
{
    const cb_critical *best = NULL;
    for (int i = 0; i < cb->ncrit; i++)
        if (!best || fabs(cb->crit[i].freq - freq) < fabs(best->freq - freq)) best = &cb->crit[i];
    return best;
}

int main(void)
{
    api_rules();
    ir_model *ir = test_compile(text);
    CHECK(ir != NULL);
    if (!ir) return test_report("critical_report");
    CHECK(ir->rotors[0].has_operating);
    CHECK_CLOSE(ir->rotors[0].operating_lo, 6000 * M_PI / 30, 1e-12);
    asm_system sys;
    CHECK(asm_build(ir, &sys) == 0);
    cb_result cb;
    char err[256];
    const ir_analysis *a = &ir->analyses[0];
    int rc = cb_run(ir, &sys, 0, a->speed_from, a->speed_to, a->speed_step, a->nmodes, NULL, NULL,
                    &cb, err, sizeof err);
    CHECK(rc == 0);
    if (rc) return test_report("critical_report");
    double wf = sqrt(2e6 * 0.04 / 0.3), wb = sqrt(2e6 * 0.04 / 0.7), lo = 6000 * M_PI / 30;
    const cb_critical *f = find(&cb, wf), *b = find(&cb, wb);
    CHECK(f && b && f != b);
    if (f && b) {
        CHECK_CLOSE(f->rotor_speed, wf, 1e-3);
        CHECK(f->whirl == WHIRL_FORWARD && f->by_unbalance && !f->heavily_damped);
        CHECK_CLOSE(b->rotor_speed, wb, 1e-3);
        CHECK(b->whirl == WHIRL_BACKWARD && !b->by_unbalance && !b->heavily_damped);
        CHECK(f->zeta > 0 && f->zeta < 0.01);
        CHECK_CLOSE(f->af, 1 / (2 * f->zeta), 1e-12);
        CHECK_CLOSE(f->margin, (lo - f->rotor_speed) / lo * 100, 1e-12);
        CHECK(!f->above);
        CHECK_CLOSE(f->required, fmin(16, 17 * (1 - 1 / (f->af - 1.5))), 1e-12);
    }
    /* the 2X line */
    const double orders[2] = {1, 2};
    cb_result c2;
    cb_request rq = {.from = a->speed_from,
                     .to = a->speed_to,
                     .step = a->speed_step,
                     .nmodes = a->nmodes,
                     .orders = orders,
                     .norders = 2};
    rc = cb_run_request(ir, &sys, &rq, &c2, err, sizeof err);
    CHECK(rc == 0);
    const cb_critical *b2 = NULL;
    for (int i = 0; rc == 0 && i < c2.ncrit; i++)
        if (c2.crit[i].order == 2 && c2.crit[i].whirl == WHIRL_BACKWARD &&
            fabs(c2.crit[i].freq - sqrt(8e4 / 0.6)) < 1)
            b2 = &c2.crit[i];
    CHECK(b2 != NULL);
    if (b2) {
        CHECK_CLOSE(b2->rotor_speed, sqrt(8e4 / 0.6) / 2, 1e-3);
        CHECK_CLOSE(b2->freq, 2 * fabs(b2->rotor_speed), 1e-9);
        CHECK(!b2->by_unbalance);
    }
    CHECK(c2.ncrit > cb.ncrit);
    if (rc == 0) cb_free(&c2);
    /* a heavily damped crossing is no critical speed */
    cb_critical h = *f;
    h.zeta = 0.25;
    cb_assess(ir, &h);
    CHECK(h.heavily_damped && h.af < API684_AF_CRITICAL && h.required == 0.0);
    h.zeta = 0.15;
    cb_assess(ir, &h);
    CHECK(!h.heavily_damped);
    cb_free(&cb);
    asm_free(&sys);
    ir_free(ir);
    return test_report("critical_report");
}
