/*
 * test_units.c — unit conversion to SI and dimension algebra, against
 * hand-computed factors (SI Brochure, 9th ed.; 1 rpm = 2π/60 rad/s,
 * 1 Hz = one revolution per second = 2π rad/s, gn = 9.80665 m/s²).
 */
#include "tests/support/testlib.h"

#include "runtime/base/units.h"

#include <string.h>

static double si(const char *u, unit_dim *d)
{
    double f;
    size_t at, n;
    unit_dim dd;
    if (!units_parse(u, strlen(u), &f, &dd, &at, &n)) return NAN;
    if (d) *d = dd;
    return f;
}

static const char *fmt(const char *u)
{
    static char buf[64];
    unit_dim d;
    si(u, &d);
    return dim_format(d, buf, sizeof buf);
}

int main(void)
{
    unit_dim d;
    CHECK_CLOSE(8800 * si("rpm", NULL), 921.5338449, 1e-9); /* 8800·2π/60 */
    CHECK_CLOSE(si("Hz", NULL), 6.283185307179586, 1e-15);
    CHECK_CLOSE(24.5 * si("g*mm", NULL), 2.45e-5, 1e-15);
    CHECK_CLOSE(si("kg/m^3", NULL), 1.0, 0);
    CHECK_CLOSE(si("g/mm^3", NULL), 1e6, 1e-15); /* 1e-3 kg / 1e-9 m³ */
    CHECK_CLOSE(196 * si("GPa", NULL), 1.96e11, 1e-15);
    CHECK_CLOSE(si("um", NULL), 1e-6, 0);
    CHECK_CLOSE(si("\xc2\xb5m", NULL), 1e-6, 0);
    CHECK_CLOSE(10 * si("gn", NULL), 98.0665, 1e-15);
    CHECK_CLOSE(si("deg", NULL), M_PI / 180, 1e-15);
    CHECK_CLOSE(655 * si("N*s/m", NULL), 655, 0);
    CHECK_CLOSE(si("kN/mm", NULL), 1e6, 1e-15);
    CHECK_CLOSE(si("ms", NULL), 1e-3, 0);
    CHECK(isnan(si("furlong", NULL)));
    CHECK(isnan(si("m^", NULL)));
    CHECK(isnan(si("m**2", NULL)));

    si("N/m", &d);
    CHECK(d.m == 0 && d.kg == 1 && d.s == -2);
    si("kg*m^2", &d);
    CHECK(d.m == 2 && d.kg == 1 && d.s == 0);
    si("rpm", &d);
    CHECK(dim_same(d, dim_of("rad/s")) && dim_same(d, dim_of("Hz")));
    CHECK(dim_is_none(dim_of("rad")) && dim_is_none(dim_of("deg")));

    CHECK(strcmp(fmt("N/m"), "N/m") == 0);
    CHECK(strcmp(fmt("kN/mm"), "N/m") == 0);
    CHECK(strcmp(fmt("g*mm"), "kg*m") == 0);
    CHECK(strcmp(fmt("rpm"), "rad/s") == 0);
    CHECK(strcmp(fmt("mm"), "m") == 0);
    CHECK(strcmp(fmt("kg/s^3"), "kg/s^3") == 0);

    CHECK(units_valid_prefix("mm*od", 5) == 2);
    CHECK(units_valid_prefix("N*s/m", 5) == 5);
    CHECK(units_valid_prefix("material", 8) == 0);
    CHECK(units_lookup_nocase("Gpa", 3) == units_lookup("GPa", 3));
    return test_report("units");
}
