/*
 * units.c — the unit table, unit-expression parsing and dimension algebra.
 */
#include "runtime/base/units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/*                          m  kg   s rad */
#define D(m, kg, s, rad)                                                                           \
    {                                                                                              \
        m, kg, s, rad                                                                              \
    }

static const unit_def unit_table[] = {
    /* length */
    {"m", 1.0, D(1, 0, 0, 0)},
    {"cm", 1e-2, D(1, 0, 0, 0)},
    {"mm", 1e-3, D(1, 0, 0, 0)},
    {"um", 1e-6, D(1, 0, 0, 0)},
    {"\xc2\xb5m", 1e-6, D(1, 0, 0, 0)}, /* µm */
    {"nm", 1e-9, D(1, 0, 0, 0)},
    /* mass */
    {"kg", 1.0, D(0, 1, 0, 0)},
    {"g", 1e-3, D(0, 1, 0, 0)},
    /* time */
    {"s", 1.0, D(0, 0, 1, 0)},
    {"ms", 1e-3, D(0, 0, 1, 0)},
    {"us", 1e-6, D(0, 0, 1, 0)},
    {"\xc2\xb5s", 1e-6, D(0, 0, 1, 0)}, /* µs */
    /* force, pressure, energy */
    {"N", 1.0, D(1, 1, -2, 0)},
    {"kN", 1e3, D(1, 1, -2, 0)},
    {"MN", 1e6, D(1, 1, -2, 0)},
    {"Pa", 1.0, D(-1, 1, -2, 0)},
    {"kPa", 1e3, D(-1, 1, -2, 0)},
    {"MPa", 1e6, D(-1, 1, -2, 0)},
    {"GPa", 1e9, D(-1, 1, -2, 0)},
    {"bar", 1e5, D(-1, 1, -2, 0)},
    {"J", 1.0, D(2, 1, -2, 0)},
    {"W", 1.0, D(2, 1, -3, 0)},
    {"kW", 1e3, D(2, 1, -3, 0)},
    /* angle and angular speed: 1 rev = 2π rad, 1 Hz = 1 rev/s */
    {"rad", 1.0, D(0, 0, 0, 1)},
    {"mrad", 1e-3, D(0, 0, 0, 1)},
    {"deg", M_PI / 180.0, D(0, 0, 0, 1)},
    {"rev", 2.0 * M_PI, D(0, 0, 0, 1)},
    {"rpm", 2.0 * M_PI / 60.0, D(0, 0, -1, 1)},
    {"Hz", 2.0 * M_PI, D(0, 0, -1, 1)},
    {"kHz", 2.0 * M_PI * 1e3, D(0, 0, -1, 1)},
    /* acceleration */
    {"gn", UNITS_STANDARD_GRAVITY, D(1, 0, -2, 0)},
};

enum { NUNITS = sizeof unit_table / sizeof unit_table[0] };

const unit_def *units_lookup(const char *name, size_t len)
{
    for (int i = 0; i < NUNITS; i++)
        if (strlen(unit_table[i].name) == len && memcmp(unit_table[i].name, name, len) == 0)
            return &unit_table[i];
    return NULL;
}

const unit_def *units_lookup_nocase(const char *name, size_t len)
{
    for (int i = 0; i < NUNITS; i++) {
        const char *u = unit_table[i].name;
        if (strlen(u) != len) continue;
        size_t k = 0;
        while (k < len && tolower((unsigned char)u[k]) == tolower((unsigned char)name[k])) k++;
        if (k == len) return &unit_table[i];
    }
    return NULL;
}

static bool name_char(unsigned char c, bool first)
{
    if (isalpha(c) || c == '_' || c >= 0x80) return true;
    return !first && isdigit(c);
}

/* Scan one component "name[^int]" at text[*pos]; returns false if malformed. */
static bool scan_component(const char *text, size_t len, size_t *pos, size_t *name_at,
                           size_t *name_len, int *power)
{
    size_t p = *pos;
    if (p >= len || !name_char((unsigned char)text[p], true)) return false;
    *name_at = p;
    while (p < len && name_char((unsigned char)text[p], false)) p++;
    *name_len = p - *name_at;
    *power = 1;
    if (p < len && text[p] == '^') {
        size_t q = p + 1;
        int sign = 1;
        if (q < len && text[q] == '-') {
            sign = -1;
            q++;
        }
        if (q >= len || !isdigit((unsigned char)text[q])) return false;
        int v = 0;
        while (q < len && isdigit((unsigned char)text[q])) {
            v = v * 10 + (text[q] - '0');
            if (v > 12) return false; /* no unit has a larger power */
            q++;
        }
        *power = sign * v;
        p = q;
    }
    *pos = p;
    return true;
}

bool units_parse(const char *text, size_t len, double *factor, unit_dim *dim, size_t *bad_at,
                 size_t *bad_len)
{
    double f = 1.0;
    unit_dim d = dim_none();
    size_t pos = 0;
    int op = '*';
    for (;;) {
        size_t at, n;
        int power;
        if (!scan_component(text, len, &pos, &at, &n, &power)) {
            *bad_at = pos;
            *bad_len = len > pos ? len - pos : 0;
            return false;
        }
        const unit_def *u = units_lookup(text + at, n);
        if (!u) {
            *bad_at = at;
            *bad_len = n;
            return false;
        }
        double uf = pow(u->factor, power);
        unit_dim ud = dim_pow(u->dim, power);
        if (op == '*') {
            f *= uf;
            d = dim_mul(d, ud);
        } else {
            f /= uf;
            d = dim_div(d, ud);
        }
        if (pos >= len) break;
        op = text[pos];
        if (op != '*' && op != '/') {
            *bad_at = pos;
            *bad_len = 1;
            return false;
        }
        pos++;
    }
    *factor = f;
    *dim = d;
    return true;
}

size_t units_valid_prefix(const char *text, size_t len)
{
    size_t pos = 0, good = 0;
    for (;;) {
        size_t at, n;
        int power;
        size_t p = pos;
        if (!scan_component(text, len, &p, &at, &n, &power)) break;
        if (!units_lookup(text + at, n)) break;
        good = pos = p;
        if (pos >= len || (text[pos] != '*' && text[pos] != '/')) break;
        pos++;
    }
    return good;
}

unit_dim dim_none(void)
{
    unit_dim d = {0, 0, 0, 0};
    return d;
}

/* Exponents saturate instead of wrapping (signed char): the evaluator
   refuses any beyond UNITS_MAX_POWER, so saturation is never a result. */
static signed char sat(int e)
{
    return (signed char)(e > 100 ? 100 : e < -100 ? -100 : e);
}

unit_dim dim_mul(unit_dim a, unit_dim b)
{
    unit_dim d = {sat(a.m + b.m), sat(a.kg + b.kg), sat(a.s + b.s), sat(a.rad + b.rad)};
    return d;
}

unit_dim dim_div(unit_dim a, unit_dim b)
{
    unit_dim d = {sat(a.m - b.m), sat(a.kg - b.kg), sat(a.s - b.s), sat(a.rad - b.rad)};
    return d;
}

unit_dim dim_pow(unit_dim a, int p)
{
    unit_dim d = {sat(a.m * p), sat(a.kg * p), sat(a.s * p), sat(a.rad * p)};
    return d;
}

bool dim_in_range(unit_dim a)
{
    return abs(a.m) <= UNITS_MAX_POWER && abs(a.kg) <= UNITS_MAX_POWER &&
           abs(a.s) <= UNITS_MAX_POWER && abs(a.rad) <= UNITS_MAX_POWER;
}

bool dim_is_none(unit_dim a)
{
    return a.m == 0 && a.kg == 0 && a.s == 0;
}

bool dim_same(unit_dim a, unit_dim b)
{
    return a.m == b.m && a.kg == b.kg && a.s == b.s;
}

bool dim_halvable(unit_dim a)
{
    return a.m % 2 == 0 && a.kg % 2 == 0 && a.s % 2 == 0 && a.rad % 2 == 0;
}

/* Names tried, in order, when printing a dimension. */
static const char *const display_names[] = {
    "m",      "kg",    "s",   "rad",   "N",    "Pa",  "N/m",     "N*s/m",     "kg*m^2",
    "kg/m^3", "rad/s", "m/s", "m/s^2", "kg*m", "N*m", "N*m/rad", "N*m*s/rad", "Pa*s",
    "kg/m",   "m^2",   "m^3", "m^4",   "s/m",  "W",   "rad/s^2",
};

static void append(char *buf, size_t size, size_t *at, const char *s)
{
    int n = snprintf(buf + *at, *at < size ? size - *at : 0, "%s", s);
    if (n > 0) *at += (size_t)n;
}

static void append_power(char *buf, size_t size, size_t *at, const char *name, int p, bool *first,
                         char sep)
{
    char part[32];
    if (!*first) {
        char s[2] = {sep, 0};
        append(buf, size, at, s);
    }
    if (p == 1)
        snprintf(part, sizeof part, "%s", name);
    else
        snprintf(part, sizeof part, "%s^%d", name, p);
    append(buf, size, at, part);
    *first = false;
}

const char *dim_format(unit_dim d, char *buf, size_t size)
{
    if (size == 0) return buf;
    if (dim_is_none(d) && d.rad == 0) {
        snprintf(buf, size, "a plain number");
        return buf;
    }
    for (size_t i = 0; i < sizeof display_names / sizeof display_names[0]; i++) {
        unit_dim n = dim_of(display_names[i]);
        if (n.m == d.m && n.kg == d.kg && n.s == d.s && n.rad == d.rad) {
            snprintf(buf, size, "%s", display_names[i]);
            return buf;
        }
    }
    /* Angle written or not, try again ignoring it. */
    if (d.rad != 0 && dim_is_none(d)) {
        snprintf(buf, size, "rad");
        return buf;
    }
    for (size_t i = 0; i < sizeof display_names / sizeof display_names[0]; i++) {
        unit_dim n = dim_of(display_names[i]);
        if (dim_same(n, d) && (n.rad == 0 || d.rad == 0)) {
            snprintf(buf, size, "%s", display_names[i]);
            return buf;
        }
    }
    /* SI base form: numerator then denominator. */
    const char *names[4] = {"kg", "m", "s", "rad"};
    int pw[4] = {d.kg, d.m, d.s, d.rad};
    size_t at = 0;
    bool first = true;
    buf[0] = '\0';
    for (int i = 0; i < 4; i++)
        if (pw[i] > 0) append_power(buf, size, &at, names[i], pw[i], &first, '*');
    if (first) append(buf, size, &at, "1"), first = false;
    for (int i = 0; i < 4; i++)
        if (pw[i] < 0) {
            bool f2 = false;
            append_power(buf, size, &at, names[i], -pw[i], &f2, '/');
        }
    return buf;
}

unit_dim dim_of(const char *unit_text)
{
    double f;
    unit_dim d;
    size_t at, n;
    if (!units_parse(unit_text, strlen(unit_text), &f, &d, &at, &n)) {
        fprintf(stderr, "whirl: internal error: bad unit '%s' in a schema\n", unit_text);
        abort();
    }
    return d;
}

bool units_quantity(const char *text, double *value, unit_dim *dim)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || errno == ERANGE) return false;
    while (*end == ' ' || *end == '\t') end++;
    double f = 1.0;
    unit_dim d = dim_none();
    size_t n = strlen(end), at, len;
    if (n > 0 && !units_parse(end, n, &f, &d, &at, &len)) return false;
    *value = v * f;
    *dim = d;
    return true;
}
