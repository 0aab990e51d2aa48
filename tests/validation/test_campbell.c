/*
 * test_campbell.c — critical speeds from the Campbell diagram against the
 * analytic crossings of the rigid rotor of test_gyroscopic.c.
 *
 * With ω = Ω in Id ω² ∓ Ip Ω ω − 2 k a² = 0 (Friswell et al. 2010, §3.5):
 *     forward tilt  Ω = sqrt(2 k a² / (Id − Ip))   (needs Id > Ip)
 *     backward tilt Ω = sqrt(2 k a² / (Id + Ip))
 *     translation   Ω = sqrt(2 k / m).
 * A second rotor B, uncoupled, runs at 1.5 times A's speed; its own 1X line
 * crosses its forward tilt mode where B's speed is sqrt(2 k_B a_B²/(Id_B − Ip_B)),
 * i.e. at A's speed divided by 1.5.  Crossings are root-found, so they must
 * match to ~1e-9 although the grid step (37 rad/s) is coarse and not aligned.
 */
#include "tests/support/testlib.h"

#include "runtime/campbell.h"

#include <stdlib.h>
#include <string.h>

static const char *text =
    "rigid A { speed 100 rad/s; mass 10 kg; Id 0.5 kg*m^2; Ip 0.2 kg*m^2; cg 200 mm;\n"
    "  station P at 0 mm; station Q at 400 mm; }\n"
    "rigid B { speed 1.5 * A.speed; mass 4 kg; Id 0.1 kg*m^2; Ip 0.05 kg*m^2;\n"
    "  station P at -100 mm; station Q at 100 mm; }\n"
    "bearing AP at A.P { k 1e6 N/m; }\nbearing AQ at A.Q { k 1e6 N/m; }\n"
    "bearing BP at B.P { k 2e6 N/m; }\nbearing BQ at B.Q { k 2e6 N/m; }\n"
    "analysis campbell { speeds 0 rad/s .. 1000 rad/s step 37 rad/s; modes 8; }\n";

/* The crossing of rotor r's line with a mode near `freq` and given whirl. */
static const cb_critical *find(const cb_result *cb, int rotor, double freq, modal_whirl whirl)
{
    const cb_critical *best = NULL;
    for (int i = 0; i < cb->ncrit; i++) {
        const cb_critical *c = &cb->crit[i];
        if (c->rotor != rotor || (whirl != WHIRL_MIXED && c->whirl != whirl)) continue;
        if (!best || fabs(c->freq - freq) < fabs(best->freq - freq)) best = c;
    }
    return best;
}

int main(void)
{
    ir_model *ir = test_compile(text);
    asm_system sys;
    CHECK(asm_build(ir, &sys) == 0);
    cb_result cb;
    char err[256];
    const ir_analysis *a = &ir->analyses[0];
    int rc = cb_run(ir, &sys, 0, a->speed_from, a->speed_to, a->speed_step, a->nmodes, NULL, NULL,
                    &cb, err, sizeof err);
    CHECK(rc == 0);
    if (rc) return test_report("campbell");
    double fwA = sqrt(2 * 1e6 * 0.04 / (0.5 - 0.2)), bwA = sqrt(2 * 1e6 * 0.04 / (0.5 + 0.2));
    double trA = sqrt(2 * 1e6 / 10.0);
    double fwB = sqrt(2 * 2e6 * 0.01 / (0.1 - 0.05));
    const cb_critical *c;
    c = find(&cb, 0, fwA, WHIRL_FORWARD);
    CHECK(c != NULL);
    if (c) CHECK_CLOSE(c->ref_speed, fwA, 1e-9);
    c = find(&cb, 0, bwA, WHIRL_BACKWARD);
    CHECK(c != NULL);
    if (c) CHECK_CLOSE(c->ref_speed, bwA, 1e-9);
    c = find(&cb, 0, trA, WHIRL_MIXED);
    CHECK(c != NULL);
    if (c) CHECK_CLOSE(c->ref_speed, trA, 1e-9);
    c = find(&cb, 1, fwB, WHIRL_FORWARD);
    CHECK(c != NULL);
    if (c) {
        CHECK_CLOSE(c->rotor_speed, fwB, 1e-9);
        CHECK_CLOSE(c->ref_speed, fwB / 1.5, 1e-9);
    }
    /* the same mode is crossed by A's line at a different (higher) A speed:
       LP- and HP-excited critical speeds differ */
    c = find(&cb, 0, fwB, WHIRL_FORWARD);
    if (c && fabs(c->freq - fwB) < 0.2 * fwB) CHECK(c->ref_speed > fwB / 1.5);
    /* every tracked curve stays well correlated between neighbouring speeds */
    for (int m = 0; m < cb.ncurves; m++) CHECK(cb.mac_min[m] > 0.9);
    cb_free(&cb);
    asm_free(&sys);
    ir_free(ir);
    return test_report("campbell");
}
