/*
 * loc.h — a place in a source file: the span every syntax node, diagnostic
 * and checked value carries, so that a message can point at what the user
 * wrote.
 */
#ifndef WHIRL_LOC_H
#define WHIRL_LOC_H

/* A source span, 1-based lines and byte columns, end inclusive; line 0:
   no place (a whole-file message). */
typedef struct src_loc {
    int line, col;
    int end_line, end_col;
} src_loc;

#endif
