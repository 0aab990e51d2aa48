/*
 * diag.h — diagnostics: collect errors, warnings and notes with source
 * locations, then print them clang-style, in source order:
 *
 *     model.rotor:12:18: error: 'stiffness' expects N/m but got m
 *        12 |     rub R1 at HP.HPT { stiffness 1e6 m; }
 *           |                                  ^~~~~
 *
 * A note attaches to the diagnostic issued just before it.
 *
 * Out of memory is sticky, as in SQLite: diag_oom marks the context (one
 * error, printed as "PATH: error: out of memory"), and from then on
 * messages are neither kept nor counted — they are most likely its
 * consequences.  A message that cannot be stored marks it too.
 */
#ifndef WHIRL_DIAG_H
#define WHIRL_DIAG_H

#include "runtime/base/loc.h"

#include <stdarg.h>
#include <stdio.h>

typedef enum diag_level { DIAG_ERROR, DIAG_WARNING, DIAG_NOTE } diag_level;

typedef struct diag_entry {
    diag_level level;
    src_loc loc; /* line 0: no location */
    char *msg;
    int order;  /* issue order, for a stable sort */
    int parent; /* for a note: index of the entry it belongs to */
} diag_entry;

typedef struct diag_ctx {
    const char *path;
    const char *text;
    size_t len;
    diag_entry *entries;
    int n, cap;
    int nerrors, nwarnings;
    int max_errors;   /* stop recording errors, and warnings, beyond this many */
    int last_primary; /* index of the last error/warning, for notes */
    int oom;          /* out of memory (diag_oom) */
} diag_ctx;

void diag_init(diag_ctx *d, const char *path, const char *text, size_t len);
void diag_free(diag_ctx *d);

void diag_error(diag_ctx *d, src_loc loc, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void diag_warning(diag_ctx *d, src_loc loc, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void diag_note(diag_ctx *d, src_loc loc, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void diag_vadd(diag_ctx *d, diag_level level, src_loc loc, const char *fmt, va_list ap);

/* Out of memory: marks d (counted as one error, however often it is
   called).  Allocates nothing, so it works when malloc has failed. */
void diag_oom(diag_ctx *d);

/* Print everything collected, sorted by location (notes after their owner),
   then the out-of-memory error if there was one.  Works without memory
   (unsorted then). */
void diag_print(const diag_ctx *d, FILE *out);

/* A location with no position (whole-file messages). */
src_loc diag_noloc(void);

#endif
