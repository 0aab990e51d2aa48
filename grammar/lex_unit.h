/*
 * lex_unit.h — the scanner's helpers for numbers, their units, and
 * characters that do not belong in a model (lex_unit.c).
 */
#ifndef WHIRL_LEX_UNIT_H
#define WHIRL_LEX_UNIT_H

#include "grammar/parse.h"
#include "grammar/parser.h"

/* Scan the number and unit at the start of text (len bytes: number,
   blanks, unit candidate).  Stores the pending number in ps and returns how
   many bytes belong to it; the caller then yyless()es to that length,
   steps the location and calls lex_finish_number. */
int lex_number_with_unit(parse_state *ps, WHIRL_YYSTYPE *lval, WHIRL_YYLTYPE *loc, const char *text,
                         int len);

/* Build the NUMBER token's expression from the pending number. */
void lex_finish_number(parse_state *ps, WHIRL_YYSTYPE *lval, WHIRL_YYLTYPE *loc);

/* A multi-byte UTF-8 character, or a stray byte, outside a comment. */
void lex_bad_utf8(parse_state *ps, src_loc loc, const char *text, int len);
void lex_bad_byte(parse_state *ps, src_loc loc, unsigned char c);

#endif
