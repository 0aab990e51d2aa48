/*
 * invariant.h — WHIRL_ASSERT(cond, what): a promise one part of whirl makes
 * to another (a band's storage fits its width, a DOF index is inside the
 * system), as opposed to a check of what a user wrote or computed, which
 * is a diagnostic with a place and never an assertion.
 *
 * Invariants are checked where WHIRL_CHECK_INVARIANTS is defined: the
 * sanitizer build (cmake -DWHIRL_SANITIZE=ON, `make asan`, part of `make
 * test`) and a Debug build, and a generated solver compiled with
 * -DWHIRL_CHECK_INVARIANTS.  Elsewhere WHIRL_ASSERT compiles to nothing and
 * its condition is not evaluated, so it may sit in a time loop and must
 * have no side effect.  A broken invariant is a bug in whirl: it prints
 * file:line, the condition and what it protects, and aborts, so that the
 * sanitizer or a debugger shows the stack.
 */
#ifndef WHIRL_BASE_INVARIANT_H
#define WHIRL_BASE_INVARIANT_H

#ifdef WHIRL_CHECK_INVARIANTS
#include <stdio.h>
#include <stdlib.h>

static inline void whirl_invariant_broken(const char *file, int line, const char *cond,
                                          const char *what)
{
    fprintf(stderr, "%s:%d: internal error: invariant '%s' broken (%s); please report this\n", file,
            line, cond, what);
    abort();
}
#define WHIRL_ASSERT(cond, what)                                                                   \
    ((cond) ? (void)0 : whirl_invariant_broken(__FILE__, __LINE__, #cond, what))
#else
#define WHIRL_ASSERT(cond, what) ((void)0)
#endif

#endif
