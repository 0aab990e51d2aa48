/*
 * units.h — units of measure and physical dimensions.
 *
 * Every literal in a .rotor file may carry a unit; the value is converted
 * to SI at once.  A dimension is a vector of exponents of m, kg, s and rad.
 * The radian is kept so messages can say "rad/s", but dimension checks
 * treat angle as dimensionless (a phase of `0` and of `0 deg` are both
 * angles; `Hz` and `rad/s` are both angular speeds; 1 Hz = 2π rad/s).
 */
#ifndef WHIRL_UNITS_H
#define WHIRL_UNITS_H

#include "runtime/base/dim.h"

#include <stdbool.h>
#include <stddef.h>

/* One named unit: SI factor and dimension. */
typedef struct unit_def {
    const char *name;
    double factor;
    unit_dim dim;
} unit_def;

/* Look a single unit name up (case-sensitive); NULL if unknown. */
const unit_def *units_lookup(const char *name, size_t len);

/* A unit name that differs from `name` only in letter case, or NULL.
   Used to suggest `GPa` for `Gpa`. */
const unit_def *units_lookup_nocase(const char *name, size_t len);

/* Parse a unit expression such as "kg/m^3", "N*s/m", "g*mm", "rpm".
   On success sets factor and dim and returns true.  On failure returns
   false and sets *bad_at / *bad_len to the offending component. */
bool units_parse(const char *text, size_t len, double *factor, unit_dim *dim, size_t *bad_at,
                 size_t *bad_len);

/* Length of the longest prefix of `text` that is a valid unit expression
   made of known unit names (0 if the first name is not a unit). */
size_t units_valid_prefix(const char *text, size_t len);

/* Dimension arithmetic. */
unit_dim dim_none(void);
unit_dim dim_mul(unit_dim a, unit_dim b);
unit_dim dim_div(unit_dim a, unit_dim b);
unit_dim dim_pow(unit_dim a, int p);
bool dim_is_none(unit_dim a);          /* dimensionless, angle ignored */
bool dim_same(unit_dim a, unit_dim b); /* equal, angle ignored */
bool dim_halvable(unit_dim a);         /* all exponents even (for sqrt) */
bool dim_in_range(unit_dim a);         /* no exponent beyond UNITS_MAX_POWER */

/* Largest power of a base unit a value may carry (m^24 is already absurd). */
#define UNITS_MAX_POWER 24

/* Write a readable form of a dimension ("N/m", "kg*m^2", "rad/s", or an
   SI base form) into buf; returns buf.  "a plain number" if none. */
const char *dim_format(unit_dim d, char *buf, size_t size);

/* The dimension of a unit expression the program itself writes (schemas).
   Aborts on a malformed string: that is a programming error. */
unit_dim dim_of(const char *unit_text);

/* Standard gravity, m/s^2 (CGPM 1901). */
#define UNITS_STANDARD_GRAVITY 9.80665

/* A number with an optional unit, "0.08mm", "3000 rpm", "12": its SI value
   and dimension.  False if the text is not one. */
bool units_quantity(const char *text, double *value, unit_dim *dim);

#endif
