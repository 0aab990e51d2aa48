/*
 * numfmt.h — numbers as text, fast and exact: the characters printf's
 * "%.17g" gives, at a fraction of its cost.
 *
 * Results tables print every double with 17 significant digits, so that
 * each reads back to the same double.  glibc's printf gets those digits
 * with multi-precision arithmetic and costs more than a time step of a
 * small model; a transient that records every step spent most of its
 * time there.  nf_g17 computes the 17 digits in fixed-width integers with
 * a proven error bound and hands the rare case it cannot decide (a value
 * within 2^-62 of a rounding tie, a non-finite value) to snprintf, so its
 * text is printf's to the byte (tests/unit/test_numfmt.c compares them).
 */
#ifndef WHIRL_NUMFMT_H
#define WHIRL_NUMFMT_H

enum { NF_G17_MAX = 32 }; /* room for any result with its NUL */

/* Write v as snprintf(buf, NF_G17_MAX, "%.17g", v) would, in the default
   rounding mode (to nearest).  Returns the length, without the NUL.  Bytes of
   buf after the NUL, up to NF_G17_MAX, may be written too. */
int nf_g17(double v, char *buf);

/* The shortest of "%.15g", "%.16g" and "%.17g" that reads back to v ("0"
   for ±0), as snprintf and strtod would find it, byte for byte, into buf
   (at least NF_G17_MAX bytes): the 17 digits by nf_g17, the shorter ones
   rounded from them and read back by one exact floating-point operation
   (Clinger 1990) where that is exact, else by strtod; where the 17 digits
   end in a tie at 15 or 16 digits, or v is not finite, by snprintf. */
const char *nf_shortest(double v, char *buf);

#endif
