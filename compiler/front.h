/*
 * front.h — the front end in one call: read a .rotor file, parse it,
 * check it and lower it to the IR.
 */
#ifndef WHIRL_FRONT_H
#define WHIRL_FRONT_H

#include "compiler/check.h"
#include "runtime/base/diag.h"
#include "compiler/ir/ir.h"

/* Owns the source text and its diagnostics (which point into it). */
typedef struct front_unit {
    ast_file *ast;
    diag_ctx diag;
    char *path;
} front_unit;

/* Compile `path` (or the given text, if `text` is not NULL).  Returns the
   IR, or NULL when the file has errors, cannot be read or memory runs out
   (unit->diag.oom; printed "PATH: error: out of memory"); either way the
   diagnostics are in unit->diag (print with diag_print).  Free the unit
   with front_unit_free, the IR with ir_free. */
ir_model *front_compile(front_unit *unit, const char *path, const char *text, size_t len,
                        const param_override *ov, int nov);
void front_unit_free(front_unit *unit);

/* Read a whole file (NUL-terminated; caller frees).  NULL with errno. */
char *front_read_file(const char *path, size_t *len);

#endif
