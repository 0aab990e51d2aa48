/*
 * override.c — the text of a value set from outside the file (--set,
 * m:set): one quantity, a range "A .. B", a pair "A, B" or a table
 * "table { point T, V; ... }" (check.h).
 */
#include "compiler/check.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

/* Does the text hold a unit (a letter other than an exponent's e)? */
static bool has_unit(const char *s)
{
    for (const char *p = s; *p; p++)
        if (isalpha((unsigned char)*p) &&
            !((*p == 'e' || *p == 'E') && p > s && isdigit((unsigned char)p[-1]) &&
              (isdigit((unsigned char)p[1]) || p[1] == '-' || p[1] == '+')))
            return true;
    return false;
}

/* The unit part of a quantity's text: after its number. */
static const char *unit_part(const char *s)
{
    while (*s && strchr("0123456789.eE+- ", *s)) s++;
    return s;
}

/* s without the white space around it, in buf. */
static const char *trimmed(const char *s, size_t len, char *buf, size_t size)
{
    while (len > 0 && isspace((unsigned char)*s)) s++, len--;
    while (len > 0 && isspace((unsigned char)s[len - 1])) len--;
    if (len >= size) return NULL;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return buf;
}

/* Two parts, each a quantity; one without a unit takes the other's. */
static bool read_two(const char *a, const char *b, param_override *o)
{
    char qa[160], qb[160];
    int na = snprintf(qa, sizeof qa, "%s%s", a, has_unit(a) ? "" : unit_part(b));
    int nb = snprintf(qb, sizeof qb, "%s%s", b, has_unit(b) ? "" : unit_part(a));
    if (na >= (int)sizeof qa || nb >= (int)sizeof qb) return false;
    return units_quantity(qa, &o->value, &o->dim) && units_quantity(qb, &o->value2, &o->dim2);
}

bool override_parse(const char *text, param_override *o)
{
    o->form = OVR_ONE, o->value2 = 0, o->dim2 = dim_none(), o->text = NULL;
    const char *t = text;
    while (isspace((unsigned char)*t)) t++;
    if (!strncmp(t, "table", 5) && (t[5] == '{' || isspace((unsigned char)t[5]))) {
        o->form = OVR_TABLE, o->text = text, o->dim = dim_none();
        return true; /* read by the checker with the language's parser */
    }
    const char *dots = strstr(text, ".."), *comma = strchr(text, ',');
    if (!dots && !comma) return units_quantity(text, &o->value, &o->dim);
    if (dots && comma) return false;
    const char *sep = dots ? dots : comma;
    char abuf[160], bbuf[160];
    const char *rest = sep + (dots ? 2 : 1);
    const char *a = trimmed(text, (size_t)(sep - text), abuf, sizeof abuf),
               *b = trimmed(rest, strlen(rest), bbuf, sizeof bbuf);
    if (!a || !b || strstr(b, "..") || strchr(b, ',')) return false;
    o->form = dots ? OVR_RANGE : OVR_PAIR;
    return read_two(a, b, o);
}
