/*
 * la_guard.h — LAPACK calls that are safe from several threads at once.
 *
 * OpenBLAS built single-threaded without USE_LOCKING (Debian's
 * libopenblas0-serial, for one) hands its BLAS work buffers out without a
 * lock: two threads in LAPACK at the same moment can be given the same
 * buffer and both get wrong numbers, silently — two whirl.map workers
 * computing modes got another model's frequencies, an empty mode list or
 * LAPACK's "info −5" (a NaN in dgeev's input after the Cholesky
 * congruence).  Every runtime file includes this header instead of
 * <lapacke.h>: each LAPACKE call it names then runs under one process-wide
 * recursive lock, taken only when the library needs it (la_serialised).
 * A file that includes <lapacke.h> directly is refused by the test
 * lint_lapack_guard.
 */
#ifndef WHIRL_LA_GUARD_H
#define WHIRL_LA_GUARD_H

#include <lapacke.h>

/* Enter / leave the LAPACK section (recursive: ARPACK's loop, which calls
   BLAS itself, holds it around the solves it asks for). */
void la_enter(void);
void la_leave(void);

/* 1 when LAPACK calls are serialised: the BLAS is OpenBLAS built
   single-threaded without locking, or WHIRL_LAPACK_LOCK=1; 0 for any other
   library or with WHIRL_LAPACK_LOCK=0.  Decided once, at the first call. */
int la_serialised(void);

static inline lapack_int la_left(lapack_int rc)
{
    la_leave();
    return rc;
}

/* the call between la_enter and la_leave, its value returned */
#define LA_GUARDED(call) (la_enter(), la_left(call))

#define LAPACKE_dgbsv(...)       LA_GUARDED(LAPACKE_dgbsv(__VA_ARGS__))
#define LAPACKE_dgbtrf_work(...) LA_GUARDED(LAPACKE_dgbtrf_work(__VA_ARGS__))
#define LAPACKE_dgeev(...)       LA_GUARDED(LAPACKE_dgeev(__VA_ARGS__))
#define LAPACKE_dgesv(...)       LA_GUARDED(LAPACKE_dgesv(__VA_ARGS__))
#define LAPACKE_dgetrf(...)      LA_GUARDED(LAPACKE_dgetrf(__VA_ARGS__))
#define LAPACKE_dgetrs(...)      LA_GUARDED(LAPACKE_dgetrs(__VA_ARGS__))
#define LAPACKE_dggev(...)       LA_GUARDED(LAPACKE_dggev(__VA_ARGS__))
#define LAPACKE_dormtr(...)      LA_GUARDED(LAPACKE_dormtr(__VA_ARGS__))
#define LAPACKE_dpotrf(...)      LA_GUARDED(LAPACKE_dpotrf(__VA_ARGS__))
#define LAPACKE_dstemr(...)      LA_GUARDED(LAPACKE_dstemr(__VA_ARGS__))
#define LAPACKE_dsyev(...)       LA_GUARDED(LAPACKE_dsyev(__VA_ARGS__))
#define LAPACKE_dsygst(...)      LA_GUARDED(LAPACKE_dsygst(__VA_ARGS__))
#define LAPACKE_dsygv(...)       LA_GUARDED(LAPACKE_dsygv(__VA_ARGS__))
#define LAPACKE_dsygvx(...)      LA_GUARDED(LAPACKE_dsygvx(__VA_ARGS__))
#define LAPACKE_dsytrd(...)      LA_GUARDED(LAPACKE_dsytrd(__VA_ARGS__))
#define LAPACKE_dtrtrs(...)      LA_GUARDED(LAPACKE_dtrtrs(__VA_ARGS__))
#define LAPACKE_zgbsv(...)       LA_GUARDED(LAPACKE_zgbsv(__VA_ARGS__))
#define LAPACKE_zgbtrf(...)      LA_GUARDED(LAPACKE_zgbtrf(__VA_ARGS__))
#define LAPACKE_zgbtrs(...)      LA_GUARDED(LAPACKE_zgbtrs(__VA_ARGS__))
#define LAPACKE_zgesv(...)       LA_GUARDED(LAPACKE_zgesv(__VA_ARGS__))
#define LAPACKE_zggev(...)       LA_GUARDED(LAPACKE_zggev(__VA_ARGS__))
#define LAPACKE_zhegv(...)       LA_GUARDED(LAPACKE_zhegv(__VA_ARGS__))

#endif
