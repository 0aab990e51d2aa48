/*
 * parse.h — turn .rotor source text into a syntax tree.
 *
 * Syntax errors go to the diagnostics context; the parser recovers at
 * the next ';' or '}' so one run reports every error it can.  The tree
 * is returned even when errors occurred (callers check diag->nerrors).
 */
#ifndef WHIRL_PARSE_H
#define WHIRL_PARSE_H

#include "runtime/base/diag.h"
#include "grammar/ast.h"

/* Parse `text` (len bytes; need not be NUL-terminated).  `path` is the
   name used in messages.  Returns NULL only when out of memory.  The
   diagnostics context should be initialised with the returned file's
   text (diag_init(d, f->path, f->text, f->len)) — parse_source does it. */
ast_file *parse_source(const char *path, const char *text, size_t len, diag_ctx *diag);

enum { PARSE_MAX_BRACES = 64, PARSE_MAX_EXPR_DEPTH = 500 };

/* Internal: state shared by the scanner and the parser. */
typedef struct parse_state {
    ast_file *file;
    diag_ctx *diag;
    int line, col;                    /* position of the next character */
    int fatal;                        /* an error the checker cannot work around */
    src_loc cur_tok, prev_tok;        /* the last two tokens returned */
    src_loc braces[PARSE_MAX_BRACES]; /* '{' not yet closed, innermost last */
    int brace_depth;
    const char *pending_num; /* the number being scanned */
    char pending_unit[128];  /* its unit, canonical spelling */
    int pending_has_unit;
    ast_vec top; /* top-level statements */
} parse_state;

#endif
