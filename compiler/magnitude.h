/*
 * magnitude.h — values that the numerics cannot hold: the lowered model's
 * matrix entries and coefficients are checked, with the place in the
 * .rotor file that gave them, before any solver sees them.
 *
 * Every field is finite when the checker reads it, but what is derived
 * from it need not be: `od 1e300 mm` gives a second moment of area of
 * 1e1188, infinite in double precision, and LAPACK then reports only
 * "dggev failed, info = -5".  An entry beyond MAG_LIMIT (SI units) is
 * refused: no physical rotor comes near it (a steel shaft of 1 m diameter
 * cut into 1 mm elements reaches ~1e19 N/m), and below it the products
 * the solvers form (squares, norms) stay finite.
 */
#ifndef WHIRL_MAGNITUDE_H
#define WHIRL_MAGNITUDE_H

#include "compiler/ir/ir.h"
#include "runtime/base/diag.h"

#define MAG_LIMIT 1e100

/* Report every shaft section, disk, bearing, element and force of ir whose
   matrices or coefficients are not finite or exceed MAG_LIMIT, at its
   place.  Returns the number of errors. */
int mag_check(const ir_model *ir, diag_ctx *d);

#endif
