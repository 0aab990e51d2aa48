/*
 * test_speed_laws.c — rotor speed laws: speed, acceleration and angle
 * against hand integration.
 *
 * Ramp 600 → 3000 rpm (62.832 → 314.159 rad/s) over 2 s from 0.5 s:
 *   t = 0.25 s  Ω = 62.832, θ = 62.832 · 0.25 = 15.708 rad
 *   t = 1.5 s   Ω = 62.832 + 125.664 · 1 = 188.496, Ω̇ = 125.664,
 *               θ = 62.832 · 1.5 + 125.664 · 1² / 2 = 157.080 rad
 *   t = 3 s     Ω = 314.159, θ = 62.832·0.5 + (62.832 + 314.159)·2/2
 *               + 314.159 · 0.5 = 565.487 rad
 * A table that starts before t = 0 — points (−1 s, 0), (1 s, 200 rad/s) —
 * is Ω = 100 + 100 t on [0, 1]: θ(0.5) = 100·0.5 + 50·0.25 = 62.5 rad
 * (θ counts from t = 0, whatever the table's first time).
 * A follower at −1.5 × plus 10 rad/s: Ω_f = −1.5 Ω + 10, θ_f = −1.5 θ + 10 t.
 */
#include "tests/support/testlib.h"

static void ramp(void)
{
    ir_model *ir = test_compile(
        "rigid A { speed ramp 600 rpm .. 3000 rpm over 2 s from 0.5 s; mass 1 kg; Id 0.01 kg*m^2;"
        " Ip 0.02 kg*m^2; station S at 0 mm; }\n"
        "rigid B { speed -1.5 * A.speed + 10 rad/s; mass 1 kg; Id 0.01 kg*m^2; Ip 0.02 kg*m^2;"
        " station S at 0 mm; }\n"
        "bearing K1 at A.S { k 1e6 N/m; }\nbearing K2 at B.S { k 1e6 N/m; }\n");
    CHECK(ir != NULL);
    if (!ir) return;
    double w[2], a[2], th[2];
    const double w0 = 600 * M_PI / 30, w1 = 3000 * M_PI / 30, slope = (w1 - w0) / 2;
    ir_speeds_at(ir, 0.25, w, a, th);
    CHECK_CLOSE(w[0], w0, 1e-14);
    CHECK_CLOSE(th[0], w0 * 0.25, 1e-14);
    CHECK(a[0] == 0);
    ir_speeds_at(ir, 1.5, w, a, th);
    CHECK_CLOSE(w[0], w0 + slope, 1e-14);
    CHECK_CLOSE(a[0], slope, 1e-14);
    CHECK_CLOSE(th[0], w0 * 1.5 + slope / 2, 1e-14);
    CHECK_CLOSE(w[1], -1.5 * w[0] + 10, 1e-14);
    CHECK_CLOSE(a[1], -1.5 * a[0], 1e-14);
    CHECK_CLOSE(th[1], -1.5 * th[0] + 10 * 1.5, 1e-14);
    ir_speeds_at(ir, 3.0, w, a, th);
    CHECK_CLOSE(w[0], w1, 1e-14);
    CHECK_CLOSE(th[0], w0 * 0.5 + (w0 + w1) + w1 * 0.5, 1e-14);
    CHECK_CLOSE(ir_rotor_peak_speed(ir, 0), w1, 1e-14);
    CHECK_CLOSE(ir_rotor_peak_speed(ir, 1), 1.5 * w1 + 10, 1e-14);
    ir_free(ir);
}

static void table_before_zero(void)
{
    ir_model *ir = test_compile(
        "rigid A { speed table { point -1 s, 0 rad/s; point 1 s, 200 rad/s; } mass 1 kg;"
        " Id 0.01 kg*m^2; Ip 0.02 kg*m^2; station S at 0 mm; }\n"
        "bearing K1 at A.S { k 1e6 N/m; }\n");
    CHECK(ir != NULL);
    if (!ir) return;
    double w, a, th;
    ir_speeds_at(ir, 0.0, &w, &a, &th);
    CHECK_CLOSE(w, 100, 1e-14);
    CHECK(th == 0);
    ir_speeds_at(ir, 0.5, &w, &a, &th);
    CHECK_CLOSE(w, 150, 1e-14);
    CHECK_CLOSE(a, 100, 1e-14);
    CHECK_CLOSE(th, 62.5, 1e-14);
    ir_speeds_at(ir, 2.0, &w, &a, &th);
    CHECK_CLOSE(th, 150 + 200, 1e-14); /* ∫0^1 (100 + 100t) dt = 150, then 200 · 1 */
    ir_free(ir);
}

int main(void)
{
    ramp();
    table_before_zero();
    return test_report("unit_speed_laws");
}
